"""Identification (pyjsb_highalpha.analysis.identify): known parameters from noisy synthetic data."""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from pyjsb_highalpha.cli import main
from pyjsb_highalpha.core.errors import InputError
from pyjsb_highalpha.analysis.identify import (fit_harmonic, fit_rig_files, fit_time_history, harmonic_response,
                                      simulate_channel)

TROOT = Path(__file__).resolve().parent
KS = np.array([0.01, 0.02, 0.05, 0.1, 0.15, 0.2, 0.3, 0.5])


def _noisy_harmonic(par, model, rel_noise, seed):
    rng = np.random.default_rng(seed)
    H = harmonic_response(KS, par, model)
    scale = np.max(np.abs(H))
    yi = H.real + rel_noise * scale * rng.standard_normal(len(KS))
    yo = H.imag / KS + rel_noise * scale * rng.standard_normal(len(KS))
    return yi, yo


@pytest.mark.parametrize("seed", [1, 2, 3])
def test_gk_frequency_response_recovered_within_5_percent(seed):
    true = {"p": 2.0, "b": -1.2, "tau": 12.0}
    yi, yo = _noisy_harmonic(true, "gk", 0.01, seed)
    r = fit_harmonic(KS, yi, yo, model="gk")
    for n, v in true.items():
        assert r[n] == pytest.approx(v, rel=0.05), r.report()
        lo, hi = r.interval(n)
        assert lo < r[n] < hi and hi - lo > 0
    assert r.residual_rms < 0.05


def test_confidence_interval_coverage_is_about_nominal():
    true = {"p": 2.0, "b": -1.2, "tau": 12.0}
    inside = 0
    n = 60
    for seed in range(n):
        yi, yo = _noisy_harmonic(true, "gk", 0.02, 100 + seed)
        r = fit_harmonic(KS, yi, yo, model="gk")
        lo, hi = r.interval("tau")
        inside += lo <= true["tau"] <= hi
    assert 0.8 * n <= inside <= n            # 95 % nominal


def test_lag_model_recovered_with_static_slope_fixed():
    # small-amplitude data determine only p + a, tau1 and a (tau1 + tau2) of the lag form
    # (docs/unsteady.md): the static x0 slope a is fixed from static tests
    true = {"p": 0.5, "a": -1.0, "tau1": 10.0, "tau2": 4.0}
    yi, yo = _noisy_harmonic(true, "lag", 0.005, 7)
    r = fit_harmonic(KS, yi, yo, model="lag", fit=["p", "tau1", "tau2"], fixed={"a": -1.0},
                     x0={"tau1": 5.0, "tau2": 1.0})
    for n, v in true.items():
        assert r[n] == pytest.approx(v, rel=0.05), r.report()
    # all four free: the redundant direction shows up as a huge interval, not as a false estimate
    r4 = fit_harmonic(KS, yi, yo, model="lag")
    assert r4["tau1"] == pytest.approx(10.0, rel=0.05)
    assert r4["p"] + r4["a"] == pytest.approx(-0.5, rel=0.05)
    lo, hi = r4.interval("tau2")
    assert hi - lo > 10.0


def test_time_history_fit_recovers_tau_and_gain():
    rng = np.random.default_rng(11)
    t = np.arange(0.0, 6.0, 1 / 120)
    alpha = np.radians(25 + 10 * np.sin(1.3 * t) + 6 * np.sin(4.1 * t + 0.5) + 3 * np.sin(9.0 * t + 1.0))
    c_pt = -4.0 * np.sin(alpha) * np.cos(alpha)
    c_st = c_pt * (1 + np.sqrt(1 / (1 + np.exp(15 * (alpha - 0.45))))) ** 2 / 4
    T = 11.32 / (2 * (300 + 30 * np.sin(0.7 * t)))           # varying airspeed
    c_true = simulate_channel(t, c_pt, c_st - c_pt, T, tau=14.0, gain=0.9)
    c = c_true + 0.004 * rng.standard_normal(len(t))
    r = fit_time_history(t, c, c_pt, c_st, T)
    assert r["tau"] == pytest.approx(14.0, rel=0.05), r.report()
    assert r["gain"] == pytest.approx(0.9, rel=0.05), r.report()
    assert r.residual_rms == pytest.approx(0.004, rel=0.1)
    df = r.to_pandas()
    assert list(df["parameter"]) == ["tau", "gain"]


def test_simulate_channel_matches_analytic_step():
    t = np.linspace(0, 1, 241)
    vb0 = np.where(t > 0, 1.0, 0.0)
    vb0[0] = 1.0                                   # steady at the new value from the start
    c = simulate_channel(t, np.zeros_like(t), vb0, 0.01, tau=5.0)
    np.testing.assert_allclose(c, 1.0, atol=1e-12)
    u = 0.3 * t                                      # ramp: exact solution
    lam = 1 / (5.0 * 0.01)
    c = simulate_channel(t, np.zeros_like(t), u, 0.01, tau=5.0)
    exact = 0.3 * t - 0.3 / lam * (1 - np.exp(-lam * t))
    np.testing.assert_allclose(c, exact, atol=1e-12)


def test_rig_csvs_through_jsbsim_identify_cli(tmp_path, capsys):
    files = []
    for k in (0.02, 0.05, 0.1, 0.2, 0.4):
        out = tmp_path / f"rig_{k}.csv"
        assert main(["rig", "gk-tripod", "--root", str(TROOT), "--coef", "Cm", "--alpha0-deg", "10",
                     "--amp-deg", "2", "--k", str(k), "--cycles", "2", "--out", str(out)]) == 0
        files.append(out)
    capsys.readouterr()
    est = tmp_path / "est.csv"
    assert main(["identify", *map(str, files), "--coef", "Cm", "--out", str(est)]) == 0
    text = capsys.readouterr().out
    assert "tau" in text
    r = fit_rig_files(files, "Cm")
    assert r["tau"] == pytest.approx(10.0, rel=0.01)
    assert r["b"] == pytest.approx(-1.0, rel=0.01)
    assert r["p"] == pytest.approx(2.0, rel=0.01)
    lines = est.read_text().splitlines()
    assert lines[0] == "parameter,estimate,stderr,ci_low,ci_high" and len(lines) == 4


def test_bad_input(tmp_path, capsys):
    with pytest.raises(InputError, match="positive"):
        fit_harmonic([0.1, -0.2], [1, 2], [1, 2])
    with pytest.raises(InputError, match="unknown parameter"):
        fit_harmonic(KS, KS, KS, fit=["tau", "zeta"])
    bad = tmp_path / "x.csv"
    bad.write_text("a,b\n1,2\n3,4\n")
    assert main(["identify", str(bad), str(bad), "--coef", "Cm"]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "missing column" in err and "x.csv" in err
