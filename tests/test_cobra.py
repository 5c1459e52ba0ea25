"""The Cobra script: the physics it claims, with and without the hooks, and in stock JSBSim."""
from __future__ import annotations

import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest

from pyjsb_highalpha import ROOT
from pyjsb_highalpha.sim.runner import Simulation


@pytest.fixture(scope="module", params=["default", None], ids=["hooks", "no-hooks"])
def cobra(request):
    return Simulation.from_script("cobra", hooks=request.param).run()


def test_cobra_physics(cobra):
    r = cobra
    assert r.ok, r.error
    t, a, v = r.time, r["aero/alpha-deg"], r["velocities/vt-fps"]
    assert a.max() > 75.0                                  # well past 70 deg
    i_peak = int(np.argmax(a))
    back = np.nonzero((t > t[i_peak]) & (a < 15.0))[0]
    assert back.size and t[back[0]] - 2.0 < 4.5            # pull at 2 s, back below 15 deg within ~3 s
    assert (v[0] - v.min()) / v[0] > 0.4                   # large speed loss
    h = r["position/h-sl-ft"]
    assert abs(h.min() - h[0]) < 100.0 and h.max() - h[0] < 600.0
    psi = np.degrees(np.unwrap(np.radians(r["attitude/psi-deg"])))
    # heading at the end of the manoeuvre (Euler heading is meaningless near theta = 90 deg)
    assert abs(psi[-1] - psi[0]) < 25.0
    assert r["aero/alpha-deg"][-1] < 15.0 and abs(r["attitude/phi-deg"][-1]) < 30.0


def test_events_report_when_the_pilot_acted(cobra):
    ev = {e.name: e.time for e in cobra.events}
    assert ev["pull"] == pytest.approx(2.0, abs=0.02) and ev["push"] == pytest.approx(3.9, abs=0.02)
    # a state-triggered event: alpha back below 15 deg after the peak
    t, a = cobra.time, cobra["aero/alpha-deg"]
    i = np.searchsorted(t, ev["recovered"])
    assert 4.2 < ev["recovered"] < 7.0 and a[i - 2] <= 15.5
    assert [e.time for e in cobra.events] == sorted(e.time for e in cobra.events)


def _stock_jsbsim():
    import sys

    exe = Path(sys.executable).parent / "jsbsim"
    return str(exe) if exe.exists() else shutil.which("jsbsim")


@pytest.mark.skipif(_stock_jsbsim() is None, reason="stock jsbsim command not found")
def test_stock_jsbsim_runs_the_aircraft_and_script(tmp_path):
    """The wheel's own jsbsim command (no Python hooks) loads f16ha and flies the whole script."""
    r = subprocess.run([_stock_jsbsim(), f"--root={ROOT}", "--script=scripts/cobra.xml"],
                       capture_output=True, cwd=tmp_path, timeout=120)
    out = r.stdout.decode(errors="replace") + r.stderr.decode(errors="replace")
    assert r.returncode == 0, out[-2000:]
    for event in ("pull", "push", "recovered", "level"):
        assert f"{event}" in out
    assert out.count("executed at time") >= 6
