"""The native back end (JSBSim systems generated from the design) against the Python hook (issue 26).

Both integrate the same Goman-Khrabrov states with the same scheme; the native system reads the
aerodynamics' own targets, so the back ends can only differ by their numerics (the native corrected
step is known one frame later; its nonlinear rate at the frame's end uses the last prediction instead
of a predictor step).  Agreement, as the issue sets it:

* the rig's CZ, Cm, Cn loops within 1 % of their height;
* the scenario metrics within 2 %, or within the change of the same metric between 1/120 and 1/240 s
  (Python back end), whichever is larger;
* stock ``jsbsim`` (the wheel's command) running the native back end of a script: the same metric.

A native system with one perturbed coefficient fails the rig check (the checks can fail), and a
hand-edited system is stale for ``convert --check``.
"""
from __future__ import annotations

import math
import shutil
import subprocess
import sys
import warnings
from pathlib import Path

import numpy as np
import pytest

from pyjsb_highalpha import ROOT, Simulation
from pyjsb_highalpha.analysis.rig import run_rig
from pyjsb_highalpha.analysis.signals import cycle_stats
from pyjsb_highalpha.core.errors import InputError
from pyjsb_highalpha.fdm.native import BACKEND_NATIVE, channels_of

A, R = "aero/alpha-deg", "velocities/r-rad_sec"
NATIVE_XML = "aircraft/f16ha/Systems/unsteady-native.xml"

_cache: dict = {}


def flight(script: str, backend: str, rate: int = 120, until=None):
    """A script flown once per (script, back end, rate) for the module."""
    key = (script, backend, rate, until)
    if key not in _cache:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            res = Simulation.from_script(script, backend=backend, dt=1 / rate).run(until=until, warn=False)
        assert res.ok, res.error
        assert res.backend == backend
        _cache[key] = res
    return _cache[key]


def _window(res, t0, t1):
    t = res.time
    return (t >= t0) & (t < t1)


# ----------------------------------------------------------------- the scenario metrics
def cobra_metrics(res) -> dict:
    a = res[A]
    i = int(np.argmax(a))
    return {"peak alpha, deg": float(a[i]), "time of the peak, s": float(res.time[i])}


def deep_stall_metrics(res) -> dict:
    w = _window(res, 13.0, 40.0)
    a = res[A]
    t = res.time
    out = (a < 20.0) & (t >= 40.0)
    return {"trapped mean alpha, deg": float(a[w].mean()), "trapped min alpha, deg": float(a[w].min()),
            "trapped max alpha, deg": float(a[w].max()),
            "recovery time after the rocking, s": float(t[out][0] - 40.0) if out.any() else math.nan}


def flat_spin_metrics(res) -> dict:
    w = _window(res, 40.0, 60.0)
    return {"mean alpha 40-60 s, deg": float(res[A][w].mean()), "mean r 40-60 s, rad/s": float(res[R][w].mean())}


def molniya_metrics(res) -> dict:
    c = cycle_stats(res.time, res[A], 60.0, 85.0)
    assert c.n >= 5
    return {"cycle amplitude, deg": float(c.amplitude), "cycle period, s": float(c.period)}


SCENARIOS = {
    "cobra": (cobra_metrics, None),
    "deep_stall": (deep_stall_metrics, None),
    "flat_spin": (flat_spin_metrics, 60.0),
    "molniya_pitch_oscillation": (molniya_metrics, 85.0),
}


def agreement(script: str) -> list[tuple]:
    """Per metric: (name, python, native, tolerance) with the issue's tolerance."""
    metrics, until = SCENARIOS[script]
    py, nat = metrics(flight(script, "python", until=until)), metrics(flight(script, "native", until=until))
    fine = metrics(flight(script, "python", 240, until=until))
    return [(k, py[k], nat[k], max(0.02 * abs(py[k]), abs(py[k] - fine[k]))) for k in py]


@pytest.mark.slow
@pytest.mark.parametrize("script", list(SCENARIOS))
def test_scenario_metrics_agree_between_back_ends(script):
    rows = agreement(script)
    for name, py, nat, tol in rows:
        assert math.isfinite(py) and math.isfinite(nat), (script, name, py, nat)
        assert abs(nat - py) <= tol, (script, name, py, nat, tol)


def test_native_runs_without_the_python_hook_and_says_so():
    sim = Simulation.from_script("cobra", backend="native")
    assert "unsteady" not in [h.name for h in sim.hooks]
    res = sim.run(until=0.5)
    assert res.backend == "native" and res[BACKEND_NATIVE][-1] == 1.0
    # the native states are recorded under the hook's names, and they move (the pull starts at 2 s: held)
    for c in ("aero/unsteady/cz-dyn", "aero/unsteady/cm-dyn", "aero/unsteady/cn-asym-dyn"):
        assert c in res.columns
    assert Simulation.from_script("cobra").run(until=0.5).backend == "python"


def test_a_model_without_a_native_back_end_is_refused_and_a_bad_name_too():
    with pytest.raises(InputError, match="backend = 'nat'"):
        Simulation("f16ha", backend="nat")
    from pyjsb_highalpha.physics.unsteady import UnsteadyAero

    with pytest.raises(InputError, match="native back end"):
        Simulation.from_script("cobra", backend="native", hooks=[UnsteadyAero()])


# ----------------------------------------------------------------- the rig
def _loops(backend, root=None, alpha0=50.0, amp=20.0, k=0.1):
    r = run_rig("f16ha", coefs=("CZ", "Cm", "Cn"), alpha0_deg=alpha0, amp_deg=amp, k=k, cycles=2, backend=backend,
                settings={"aero/asymmetry/cn0": 0.1}, root=root)
    return r.values


def _worst(py, nat) -> dict:
    return {c: float(np.abs(nat[c] - py[c]).max() / (py[c].max() - py[c].min())) for c in py}


@pytest.mark.parametrize("alpha0, amp, k", [(30.0, 10.0, 0.05), (50.0, 20.0, 0.1)])
def test_rig_loops_agree_within_one_percent_of_their_height(alpha0, amp, k):
    py, nat = _loops("python", alpha0=alpha0, amp=amp, k=k), _loops("native", alpha0=alpha0, amp=amp, k=k)
    for c in ("CZ", "Cm", "Cn"):
        assert py[c].max() - py[c].min() > 1e-3, c           # a loop, not a constant
    worst = _worst(py, nat)
    assert max(worst.values()) < 0.01, worst


@pytest.fixture(scope="module")
def perturbed_root(tmp_path_factory):
    """A copy of the JSBSim root whose native cm channel relaxes twice as fast as the design's (tau halved)."""
    root = tmp_path_factory.mktemp("root")
    for sub in ("aircraft", "systems", "engine", "scripts"):
        shutil.copytree(ROOT / sub, root / sub, ignore=shutil.ignore_patterns("__pycache__"))
    p = root / NATIVE_XML
    text = p.read_text()
    old = "<quotient><value>1</value> <product><property>aero/unsteady/cm/tau</property> "
    assert text.count(old) == 3                                 # the start and the two steps: 1/(tau T)
    p.write_text(text.replace(old, old.replace("<value>1</value>", "<value>2</value>")))
    return root


def test_a_perturbed_native_channel_fails_the_rig_check(perturbed_root):
    py, nat = _loops("python"), _loops("native", root=perturbed_root)
    worst = _worst(py, nat)
    assert worst["Cm"] > 0.01, worst                          # detected
    assert worst["Cn"] < 0.01, worst                          # only that channel


def test_a_hand_edited_native_system_is_stale_for_convert_check(perturbed_root):
    from pyjsb_highalpha.fdm.convert import run_converters

    out = run_converters(["unsteady-native-f16ha"], check=True, root=perturbed_root)
    assert [c.status for c in out] == ["stale"]
    assert [c.status for c in run_converters(["unsteady-native-f16ha", "unsteady-native-molniya1"], check=True)] \
        == ["current", "current"]


def test_the_system_integrates_every_channel_the_aerodynamics_declare():
    for ac, want in (("f16ha", {"cz", "cm", "cl", "cn", "cn-asym"}), ("molniya1", {"canard"})):
        chans = channels_of(ROOT / "aircraft" / ac / f"{ac}-aero.xml")
        assert {c.name for c in chans} == want
        text = (ROOT / "aircraft" / ac / "Systems" / "unsteady-native.xml").read_text()
        for c in want:
            assert f'<fcs_function name="aero/unsteady/{c}-dyn"' in text      # the step's prediction
            assert f'<property value="aero/unsteady/{c}/target">aero/unsteady/{c}-dyn</property>' in text  # start
        # no number of the model: every aerodynamic input is a property of the aerodynamics
        assert "<table" not in text


# ----------------------------------------------------------------- stock JSBSim
def _stock_script(tmp: Path, csv: Path) -> Path:
    """The Molniya-1 script with the native back end switched on at t = 0 and its alpha written to ``csv``."""
    text = (ROOT / "scripts" / "molniya_pitch_oscillation.xml").read_text()
    text = text.replace("  </run>", f"""    <event name="native back end">
      <condition>simulation/sim-time-sec ge 0</condition>
      <set name="{BACKEND_NATIVE}" value="1"/>
    </event>
  </run>""", 1)
    text = text.replace("</runscript>", f"""  <output name="{csv}" type="CSV" rate="120">
    <property>aero/alpha-deg</property>
    <property>aero/unsteady/canard-dyn</property>
  </output>
</runscript>""", 1)
    p = tmp / "molniya_native.xml"
    p.write_text(text)
    return p


@pytest.mark.slow
def test_stock_jsbsim_flies_the_native_back_end_to_the_same_cycle(tmp_path):
    exe = Path(sys.executable).with_name("jsbsim")
    csv = tmp_path / "out.csv"
    script = _stock_script(tmp_path, csv)
    out = subprocess.run([str(exe), f"--root={ROOT}", f"--script={script}", "--end=85"], capture_output=True,
                         text=True, timeout=300, cwd=tmp_path)
    assert out.returncode == 0, (out.stdout + out.stderr)[-3000:]
    data = np.genfromtxt(csv, delimiter=",", names=True)
    t, alpha, x = data[data.dtype.names[0]], data[data.dtype.names[1]], data[data.dtype.names[2]]
    assert np.ptp(x[t > 60.0]) > 0.05                          # the canard state moves: the back end runs
    c = cycle_stats(t, alpha, 60.0, 85.0)
    stock = {"cycle amplitude, deg": c.amplitude, "cycle period, s": c.period}
    rows = agreement("molniya_pitch_oscillation")
    for name, py, nat, tol in rows:
        assert abs(stock[name] - py) <= tol, (name, py, stock[name], tol)


def test_switching_the_native_system_on_under_the_python_back_end_is_refused():
    with pytest.raises(InputError, match="both back ends would integrate"):
        Simulation.from_script("cobra", settings={BACKEND_NATIVE: 1.0})
