"""The whole-attitude-range extension of the f16ha tables: continuity and symmetry."""
from __future__ import annotations

import numpy as np
import pytest

from pyjsb_highalpha import ROOT
from pyjsb_highalpha.analysis.aero import AeroEvaluator

EPS = 1e-4          # deg either side of a seam
JUMP = 2e-3         # allowed change across 2*EPS (slopes are < 0.1 per deg)


@pytest.fixture(scope="module")
def ev(root):
    return AeroEvaluator("f16ha", root=root)


def static(ev, a, b, dh=0.0):
    ev.set_state(alpha_deg=a, beta_deg=b, vt_fps=300.0, elevator_deg=dh, lef_deg=0.0, xcg=0.35)
    return np.array(list(ev.coefficients().values()))


@pytest.mark.parametrize("beta", [0.0, 12.0, -25.0, 50.0, -80.0])
@pytest.mark.parametrize("seam", [-20.0, 90.0, 45.0])
def test_continuous_at_alpha_seams(ev, seam, beta):
    lo, hi = static(ev, seam - EPS, beta), static(ev, seam + EPS, beta)
    assert np.max(np.abs(hi - lo)) < JUMP


@pytest.mark.parametrize("beta", [0.0, 20.0, -60.0])
def test_periodic_at_180(ev, beta):
    assert np.max(np.abs(static(ev, 180.0, beta) - static(ev, -180.0 + EPS, beta))) < JUMP


@pytest.mark.parametrize("alpha", [-150.0, -45.0, 0.0, 30.0, 60.0, 85.0, 120.0])
@pytest.mark.parametrize("seam", [30.0, -30.0])
def test_continuous_at_beta_seams(ev, alpha, seam):
    lo, hi = static(ev, alpha, seam - EPS), static(ev, alpha, seam + EPS)
    assert np.max(np.abs(hi - lo)) < JUMP


def test_single_valued_at_sideways_pole(ev):
    """At beta = +-90 deg every alpha is the same flow: the coefficients must not depend on alpha."""
    for b in (90.0 - EPS, -90.0 + EPS):
        vals = np.array([static(ev, a, b) for a in (-170.0, -60.0, 0.0, 40.0, 88.0, 150.0)])
        assert np.max(np.ptp(vals, axis=0)) < 5e-3


def test_pole_symmetry(ev):
    """CX, CZ, Cm even and CY, Cl, Cn odd in beta at the pole (exact by construction)."""
    p, m = static(ev, 0.0, 90.0), static(ev, 0.0, -90.0)
    even = np.array([1, 0, 1, 0, 1, 0], bool)   # CX CY CZ Cl Cm Cn
    assert np.allclose(p[even], m[even], atol=1e-12)
    assert np.allclose(p[~even], -m[~even], atol=1e-12)
    assert p[1] == pytest.approx(-1.0) and p[5] == pytest.approx(0.05) and p[3] == pytest.approx(-0.03)


def test_no_clamping_anywhere(ev):
    """Sweeps over the whole range stay finite and vary (no flat clamped edges)."""
    alphas = np.arange(-180.0, 180.01, 5.0)
    cz = np.array([static(ev, a, 0.0)[2] for a in alphas])
    assert np.all(np.isfinite(cz))
    # flat-plate normal force: CZ < 0 for 0 < alpha < 180, > 0 for alpha < 0 (outside the data)
    assert np.all(cz[(alphas > 95) & (alphas < 175)] < 0)
    assert np.all(cz[(alphas < -35) & (alphas > -175)] > 0)
    assert np.abs(np.diff(cz)).min() > 1e-3      # no flat stretch: JSBSim never clamps at a table edge


def _converter():
    from pyjsb_highalpha.fdm.convert import load_converter

    return load_converter("aero", ROOT)


def test_extension_preserves_beta_symmetry_of_symmetric_data():
    """Fed data that is exactly odd/even in beta, the extension is exactly odd/even too."""
    g = _converter()
    rng = np.random.default_rng(0)
    beta = np.array([-30, -25, -20, -15, -10, -8, -6, -4, -2, 0, 2, 4, 6, 8, 10, 15, 20, 25, 30.0])
    alpha = np.array([-20, -15, -10, -5, 0, 5, 10, 15, 20, 25, 30, 35, 40, 45, 50, 55, 60, 70, 80, 90.0])
    half = rng.normal(size=(beta.size, alpha.size))
    odd = half - half[::-1]
    even = half + half[::-1]
    for coef, data, sign in (("CY", odd, -1), ("CN", odd, -1), ("CX", even, 1), ("CZ", even, 1)):
        kind = {"CY": "blend", "CN": "blend", "CX": "axial", "CZ": "normal"}[coef]
        _, ea = g.extend_alpha(data, alpha, kind)
        B, eb = g.extend_beta(ea, beta, coef, "pole")
        assert np.allclose(eb, sign * eb[::-1], atol=1e-12), coef
        assert np.allclose(B, -B[::-1])
