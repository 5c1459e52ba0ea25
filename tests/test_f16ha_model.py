"""f16ha as a whole: mass properties, the Ixz coupling, trim, loading errors."""
from __future__ import annotations


import numpy as np
import pytest

from pyjsb_highalpha.core.errors import InputError, ModelLoadError, TrimError, UnknownAircraftError
from pyjsb_highalpha.fdm.loading import load_aircraft
from pyjsb_highalpha.analysis.trim import RESIDUAL_TOL, trim

IXX, IYY, IZZ, IXZ = 9496.0, 55814.0, 63100.0, 982.0


@pytest.fixture(scope="module")
def fdm(root):
    return load_aircraft("f16ha", root)


def test_mass_properties_from_the_data_readme(fdm):
    fdm.run_ic()
    assert fdm["inertia/weight-lbs"] == pytest.approx(20500.0, rel=1e-9)
    for k, v in (("ixx", IXX), ("iyy", IYY), ("izz", IZZ)):
        assert fdm[f"inertia/{k}-slugs_ft2"] == pytest.approx(v, rel=1e-9)
    assert abs(fdm["inertia/ixz-slugs_ft2"]) == pytest.approx(IXZ, rel=1e-9)
    assert fdm["inertia/xcg-frac-cbar"] == pytest.approx(0.30)


def test_ixz_coupling_matches_textbook_moment_equations(fdm):
    """Euler's equations with the textbook Ixz (= integral x z dm > 0 for the F-16, body axes x fwd, z down)."""
    p, q, r = 0.9, -0.6, 0.7
    fdm["ic/h-sl-ft"] = 20000.0
    fdm["ic/u-fps"], fdm["ic/v-fps"], fdm["ic/w-fps"] = 400.0, 30.0, 120.0
    fdm["ic/theta-deg"] = fdm["ic/phi-deg"] = fdm["ic/psi-true-deg"] = 0.0
    fdm["ic/p-rad_sec"], fdm["ic/q-rad_sec"], fdm["ic/r-rad_sec"] = p, q, r
    fdm.run_ic()
    # (JSBSim's rates are relative to the Earth; the Earth rate, 7.3e-5 rad/s, changes the
    # gyroscopic terms by less than 1e-4 relative and is ignored here)
    P_, Q_, R_ = fdm["velocities/p-rad_sec"], fdm["velocities/q-rad_sec"], fdm["velocities/r-rad_sec"]
    L, M, N = (fdm[f"moments/{a}-total-lbsft"] for a in "lmn")
    # textbook (Stevens & Lewis eq. 1.7-x): solve for pdot, rdot, qdot
    A = np.array([[IXX, -IXZ], [-IXZ, IZZ]])
    rhs = np.array([L - (IZZ - IYY) * Q_ * R_ + IXZ * P_ * Q_, N - (IYY - IXX) * P_ * Q_ - IXZ * Q_ * R_])
    pdot, rdot = np.linalg.solve(A, rhs)
    qdot = (M - (IXX - IZZ) * P_ * R_ - IXZ * (P_ ** 2 - R_ ** 2)) / IYY
    got = np.array([fdm["accelerations/pdot-rad_sec2"], fdm["accelerations/qdot-rad_sec2"],
                    fdm["accelerations/rdot-rad_sec2"]])
    want = np.array([pdot, qdot, rdot])
    assert np.allclose(got, want, rtol=1e-3, atol=1e-4), (got, want)
    # the wrong sign of Ixz would be far off
    A_bad = np.array([[IXX, IXZ], [IXZ, IZZ]])
    rhs_bad = np.array([L - (IZZ - IYY) * Q_ * R_ - IXZ * P_ * Q_, N - (IYY - IXX) * P_ * Q_ + IXZ * Q_ * R_])
    assert not np.allclose(got[[0, 2]], np.linalg.solve(A_bad, rhs_bad), rtol=1e-2)


@pytest.mark.parametrize("xcg", [0.30, 0.35])
def test_trim_500fps_15000ft(root, xcg):
    res = trim("f16ha", vt_fps=500.0, h_ft=15000.0, xcg=xcg, root=root)
    assert res.max_residual < RESIDUAL_TOL
    assert 2.0 < res.alpha_deg < 8.0 and res.theta_deg == pytest.approx(res.alpha_deg)
    assert 0.0 < res.throttle < 0.77
    # steady level flight: lift ~ weight, thrust ~ drag
    assert res.thrust_lbs > 0


def test_trim_aft_cg_needs_less_nose_up_tail(root):
    fwd = trim("f16ha", vt_fps=500.0, h_ft=15000.0, xcg=0.30, root=root)
    aft = trim("f16ha", vt_fps=500.0, h_ft=15000.0, xcg=0.35, root=root)
    assert aft.elevator_deg > fwd.elevator_deg   # less trailing-edge-up tail with the cg aft


def test_trim_climb_needs_more_thrust(root):
    lvl = trim("f16ha", vt_fps=600.0, h_ft=10000.0, root=root)
    clb = trim("f16ha", vt_fps=600.0, h_ft=10000.0, gamma_deg=5.0, root=root)
    assert clb.throttle > lvl.throttle
    assert clb.theta_deg == pytest.approx(clb.alpha_deg + 5.0)


def test_no_trim_is_a_clear_error(root):
    with pytest.raises(TrimError, match="no trim"):
        trim("f16ha", vt_fps=120.0, h_ft=40000.0, root=root)


def test_bad_input(root, tmp_path):
    with pytest.raises(InputError):
        trim("f16ha", vt_fps=float("nan"), h_ft=1000.0, root=root)
    with pytest.raises(UnknownAircraftError, match="unknown aircraft 'nope'"):
        load_aircraft("nope", root)
    bad = tmp_path / "aircraft" / "bad"
    bad.mkdir(parents=True)
    (bad / "bad.xml").write_text("<fdm_config name='bad'><metrics></fdm_config>")
    with pytest.raises(ModelLoadError, match="bad.xml"):
        load_aircraft("bad", tmp_path)
