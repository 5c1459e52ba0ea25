"""Virtual rigs (pyjsb_highalpha.analysis.rig) on the gk-tripod test aircraft."""
from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from pyjsb_highalpha.cli import main
from pyjsb_highalpha.core.errors import InputError
from pyjsb_highalpha.analysis.rig import Rig, first_harmonic

TROOT = Path(__file__).resolve().parent
CBAR, SPAN, V = 5.0, 10.0, 300.0


def test_first_harmonic_exact_on_whole_cycles():
    w, m = 3.0, 64
    t = np.arange(2 * m) * (2 * math.pi / w) / m
    c = 0.7 + 0.3 * np.sin(w * t) - 0.2 * np.cos(w * t) + 0.05 * np.sin(2 * w * t)
    h = first_harmonic(t, c, w, 0.1, 0.2)
    assert (h.mean, h.in_phase, h.out_phase) == pytest.approx((0.7, 0.3, -0.2), abs=1e-13)
    assert h.in_phase_deriv == pytest.approx(3.0) and h.out_phase_deriv == pytest.approx(-10.0)


def test_cli_oscillation_csv_and_plot(tmp_path, capsys):
    out, png = tmp_path / "r.csv", tmp_path / "r.png"
    rc = main(["rig", "gk-tripod", "--root", str(TROOT), "--coef", "Cm", "CZ", "--alpha0-deg", "20",
               "--amp-deg", "10", "--k", "0.1", "--cycles", "2", "--out", str(out), "--plot", str(png)])
    assert rc == 0
    text = capsys.readouterr().out
    assert "in-phase" in text and "out-of-phase" in text and "Cm:" in text and "CZ:" in text
    assert png.stat().st_size > 5000
    header = out.read_text().splitlines()[0].split(",")
    assert header[:5] == ["time-sec", "alpha-deg", "q-rad_sec", "Cm", "CZ"]
    data = np.loadtxt(out, delimiter=",", skiprows=1)
    t, a, q = data[:, 0], data[:, 1], data[:, 2]
    w = 2 * V * 0.1 / CBAR
    np.testing.assert_allclose(a, 20 + 10 * np.sin(w * t), atol=1e-8)
    np.testing.assert_allclose(q, math.radians(10) * w * np.cos(w * t), atol=1e-8)   # q = alphadot
    assert len(t) == 2 * 200 and t[1] - t[0] == pytest.approx(2 * math.pi / w / 200)


def test_kinematics_and_coefficients_read_back_through_jsbsim():
    r = Rig("gk-tripod", root=TROOT, vt_fps=V, hooks=False)
    a = math.radians(25.0)
    r.set_state(a, 0.3, q=0.3)
    fdm = r.fdm
    assert fdm["aero/alpha-deg"] == pytest.approx(25.0, abs=1e-9)
    assert fdm["velocities/vt-fps"] == pytest.approx(V, rel=1e-12)
    assert fdm["velocities/q-rad_sec"] == pytest.approx(0.3, abs=1e-12)
    assert fdm["aero/unsteady/alphadot-rad_sec"] == pytest.approx(0.3, abs=1e-12)
    cz, cm, cl, cx, cL, cD = r.coefficients(["CZ", "Cm", "Cl", "CX", "CL", "CD"])
    assert cm == pytest.approx(1.0 * a, rel=1e-12)              # static (p + b) alpha
    assert cl == pytest.approx(-0.5 * a, rel=1e-12)
    assert cx == pytest.approx(0.0, abs=1e-12)
    assert cL == pytest.approx(-cz * math.cos(a), rel=1e-12)
    assert cD == pytest.approx(-cz * math.sin(a), rel=1e-12)


def test_rotary_mode_body_rates(tmp_path, capsys):
    out = tmp_path / "rot.csv"
    rc = main(["rig", "gk-tripod", "--root", str(TROOT), "--mode", "rotary", "--coef", "Cm", "Cl",
               "--alpha0-deg", "30", "--beta-deg", "5", "--omega-rad-sec", "-0.5", "0", "0.5", "1.0", "--out", str(out)])
    assert rc == 0
    assert "W b/2V" in capsys.readouterr().out
    header = out.read_text().splitlines()[0].split(",")
    d = np.loadtxt(out, delimiter=",", skiprows=1)
    col = {n: d[:, i] for i, n in enumerate(header)}
    W = col["omega-rad_sec"]
    a, b = math.radians(30), math.radians(5)
    np.testing.assert_allclose(col["p-rad_sec"], W * math.cos(a) * math.cos(b), atol=1e-12)
    np.testing.assert_allclose(col["q-rad_sec"], W * math.sin(b), atol=1e-12)
    np.testing.assert_allclose(col["r-rad_sec"], W * math.sin(a) * math.cos(b), atol=1e-12)
    np.testing.assert_allclose(col["omega-hat"], W * SPAN / (2 * V), atol=1e-12)
    # the rotation is about the velocity vector: body rates parallel to (u, v, w)/V
    r = Rig("gk-tripod", root=TROOT, vt_fps=V)
    res = r.rotary(["Cm"], 30.0, [0.7], beta_deg=5.0)
    fdm = r.fdm
    uvw = np.array([fdm["velocities/u-aero-fps"], fdm["velocities/v-aero-fps"], fdm["velocities/w-aero-fps"]])
    pqr = np.array([fdm["velocities/p-rad_sec"], fdm["velocities/q-rad_sec"], fdm["velocities/r-rad_sec"]])
    np.testing.assert_allclose(np.cross(uvw, pqr), 0.0, atol=1e-9)
    np.testing.assert_allclose(np.linalg.norm(pqr), 0.7, rtol=1e-12)
    # steady rotation at constant alpha: unsteady states at their targets, tripod has no rate terms
    np.testing.assert_allclose(col["Cm"], 1.0 * a, rtol=1e-12)
    assert res.values["Cm"][0] == pytest.approx(1.0 * a, rel=1e-12)


def test_set_and_no_hooks(tmp_path):
    a = Rig("gk-tripod", root=TROOT, vt_fps=V, sets={"aero/unsteady/lin/tau": 3.0}).oscillate(["Cm"], 10, 2, 0.2, cycles=1)
    b = Rig("gk-tripod", root=TROOT, vt_fps=V).oscillate(["Cm"], 10, 2, 0.2, cycles=1)
    s = Rig("gk-tripod", root=TROOT, vt_fps=V, hooks=False).oscillate(["Cm"], 10, 2, 0.2, cycles=1)
    assert a.harmonics["Cm"].out_phase != pytest.approx(b.harmonics["Cm"].out_phase, rel=0.05)
    assert s.harmonics["Cm"].out_phase == pytest.approx(0.0, abs=1e-12)      # static: no loop
    assert abs(s.loop_area("Cm")) < 1e-12 < abs(b.loop_area("Cm"))


@pytest.mark.parametrize("argv, msg", [
    (["--coef", "Cq"], "unknown coefficient"),
    (["--set", "tripod/nope=1"], "tripod/nope"),
    (["--k", "-1"], "--k"),
    (["--mode", "rotary"], "--omega-rad-sec"),
    (["--vt-fps", "0"], "airspeed"),
    (["--elevator-deg", "5"], "surface-override"),
])
def test_cli_bad_input_one_line(argv, msg, capsys):
    rc = main(["rig", "gk-tripod", "--root", str(TROOT), *argv])
    err = capsys.readouterr().err
    assert rc == 2 and err.count("\n") == 1 and msg in err and err.startswith("pyjsb-highalpha rig: error:")


def test_unknown_aircraft():
    with pytest.raises(Exception, match="unknown aircraft"):
        Rig("no-such-plane", root=TROOT)
    with pytest.raises(InputError):
        Rig("gk-tripod", root=TROOT, altitude_ft=1e7)
