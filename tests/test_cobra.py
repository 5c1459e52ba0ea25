"""The Cobra script: the physics it claims, with and without the hooks, and in stock JSBSim."""
from __future__ import annotations

import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest

from pyjsb_highalpha import ROOT
from pyjsb_highalpha.analysis.metrics import flight_metrics
from pyjsb_highalpha.sim.runner import Simulation

#: the F-16's positive load-factor limit, g; the paper's Fig. 19 elevator axis, deg (+ = trailing edge down)
NZ_LIMIT_G = 9.0
TAIL_AXIS_DEG = (-20.0, 0.0)


@pytest.fixture(scope="module", params=["default", None], ids=["hooks", "no-hooks"])
def cobra(request):
    return Simulation.from_script("cobra", hooks=request.param).run()


def _window(r, start, end):
    """Samples with start <= t < end (times of the run's events, s)."""
    return (r.time >= start) & (r.time < end)


def test_cobra_physics(cobra):
    r = cobra
    assert r.ok, r.error
    t, a, v = r.time, r["aero/alpha-deg"], r["velocities/vt-fps"]
    assert a.max() > 85.0                                  # past 85 deg (88.1 with the hooks, 86.9 without)
    i_peak = int(np.argmax(a))
    back = np.nonzero((t > t[i_peak]) & (a < 15.0))[0]
    assert back.size and t[back[0]] - 2.0 < 4.5            # pull at 2 s, back below 15 deg within ~4 s
    assert (v[0] - v.min()) / v[0] > 0.4                   # large speed loss (444 -> 195-198 ft/s)
    h = r["position/h-sl-ft"]
    assert abs(h.min() - h[0]) < 100.0 and h.max() - h[0] < 600.0
    psi = np.degrees(np.unwrap(np.radians(r["attitude/psi-deg"])))
    # heading at the end of the manoeuvre (Euler heading is meaningless near theta = 90 deg)
    assert abs(psi[-1] - psi[0]) < 25.0
    assert r["aero/alpha-deg"][-1] < 15.0 and abs(r["attitude/phi-deg"][-1]) < 30.0


def test_events_report_when_the_pilot_acted(cobra):
    """The pull at 2 s; the push when the pitch rate reverses (state-triggered, about 4.2 s); the
    recovery when alpha is back below 15 deg."""
    ev = {e.name: e.time for e in cobra.events}
    assert list(ev) == ["trim", "pull", "push", "recovered", "wings-level"]
    assert ev["pull"] == pytest.approx(2.0, abs=0.02) and 3.9 < ev["push"] < 4.6
    t, q, a = cobra.time, cobra["velocities/q-rad_sec"], cobra["aero/alpha-deg"]
    i = np.searchsorted(t, ev["push"])
    assert q[i - 1] <= 0.0 < q[i - 3]                      # the nose had just stopped rising (event a frame late)
    # a state-triggered event: alpha back below 15 deg after the peak
    i = np.searchsorted(t, ev["recovered"])
    assert 4.2 < ev["recovered"] < 7.0 and a[i - 2] <= 15.5
    assert [e.time for e in cobra.events] == sorted(e.time for e in cobra.events)


def test_cobra_reports_its_load_factors(cobra):
    """The metrics carry the pull's load factor at the cg and at the pilot (issue 23): the recorded
    peaks, during the pull (2.0 s to the push), positive up, the pilot's within 1.5 g of the cg's."""
    m = flight_metrics(cobra)
    nz, n_pilot = cobra["accelerations/Nz"], -cobra["accelerations/n-pilot-z-norm"]
    push = next(e.time for e in cobra.events if e.name == "push")
    assert m.peak_nz_cg_g == pytest.approx(nz.max(), abs=1e-12) and m.min_nz_cg_g == pytest.approx(nz.min(), abs=1e-12)
    assert m.peak_nz_pilot_g == pytest.approx(n_pilot.max(), abs=1e-12)
    assert 2.0 < m.time_of_peak_nz_cg_s < push and 2.0 < m.time_of_peak_nz_pilot_s < push
    assert nz[0] == pytest.approx(1.0, abs=0.01) and m.peak_nz_cg_g > 5.0      # 1 g trimmed, then the pull
    assert abs(m.peak_nz_pilot_g - m.peak_nz_cg_g) < 1.5


def test_cobra_within_the_f16_limits(cobra):
    """Issue 23 item 4: the Cobra (alpha >= 85 deg) at <= 9 g at the cg and at the pilot, the tail within
    the paper's Fig. 19 axis (-20 ... 0 deg, + = trailing edge down) through the manoeuvre -- the trim,
    the pull against the -20 deg stop and the nose-down push back to the trim tail, until the augmented
    FCS is back (alpha < 15 deg) -- and never beyond the -20 deg stop.  After that the FCS flies the
    pull-out at 200-300 ft/s: at cg 0.36 trimming alpha above ~9.5 deg takes the tail trailing edge down,
    measured up to +1.6 deg (the pilot's push used to take it to +22 deg).  Before the redesign:
    11.25 g, tail -25 ... +22 deg."""
    r = cobra
    m = flight_metrics(r)
    de = r["fcs/elevator-pos-deg"]
    ev = {e.name: e.time for e in r.events}
    assert m.peak_nz_cg_g <= NZ_LIMIT_G - 1.0 and m.peak_nz_pilot_g <= NZ_LIMIT_G - 1.0     # 7.5-7.7 g
    assert m.peak_alpha_deg >= 86.5                                                         # 86.9-88.1 deg
    manoeuvre = de[_window(r, 0.0, ev["recovered"])]
    assert TAIL_AXIS_DEG[0] - 1e-9 <= manoeuvre.min() and manoeuvre.max() <= TAIL_AXIS_DEG[1]
    assert manoeuvre.min() == pytest.approx(TAIL_AXIS_DEG[0], abs=1e-6)                     # the pull uses the stop
    assert de.min() >= TAIL_AXIS_DEG[0] - 1e-9 and de.max() < 2.0                         # the FCS's pull-out


def _fly_limit(settings):
    r = Simulation.from_script("cobra", settings=settings).run(until=8.0)
    assert r.ok, r.error
    return r, flight_metrics(r)


@pytest.mark.slow
def test_cobra_tail_limit_caps_alpha():
    """The limit analysis of docs/scenarios.md that sets the design: the script's pilot (full aft stick
    against the tail stop, held until the pitch rate reverses: the most nose-up admissible programme)
    at the paper's entry (Mach 0.49, cg 0.35) with the stop at the paper's -20 deg peaks below 85 deg --
    and above 9 g; with the full -25 deg the same pilot passes 85 deg.  From the script's own entry
    (Mach 0.40) at cg 0.35 the -20 deg stop still caps alpha below 85 deg (the reason for cg 0.36).
    Fails if the model changes so that the tail alone could reach 85 deg at cg 0.35."""
    paper = {"ic/mach": 0.49, "inertia/xcg-frac-cbar": 0.35}
    peaks = {}
    for stop in (-20.0, -25.0):
        r, m = _fly_limit({**paper, "fcs/elevator/min-deg": stop})
        assert r["velocities/vt-fps"][0] == pytest.approx(544.0, abs=2.0)
        assert r["fcs/elevator-pos-deg"].min() == pytest.approx(stop, abs=0.01)
        peaks[stop] = (m.peak_alpha_deg, m.peak_nz_cg_g)
    assert peaks[-20.0][0] < 83.0 and peaks[-20.0][1] > NZ_LIMIT_G          # 82.1 deg, 10.9 g
    assert peaks[-25.0][0] > 85.0
    _, m = _fly_limit({"inertia/xcg-frac-cbar": 0.35})
    assert m.peak_alpha_deg < 84.0 and m.peak_nz_cg_g < NZ_LIMIT_G           # 82.4 deg, 7.4 g: 0.35 is not enough


@pytest.mark.slow
def test_cobra_within_the_limits_in_turbulence():
    """Robustness: the cobra_turbulence flight (the same design in moderate Dryden turbulence) stays
    within 9 g and past 85 deg over a few gust sequences (the 32-flight study: 7.2-8.0 g, 86.7-90.8 deg)."""
    for seed in (3, 11, 19, 27):
        r = Simulation.from_script("cobra_turbulence", settings={"atmosphere/randomseed": seed}).run()
        assert r.ok, r.error
        m = flight_metrics(r)
        assert m.peak_nz_cg_g < NZ_LIMIT_G - 0.5 and m.peak_alpha_deg > 85.0, (seed, m.peak_nz_cg_g, m.peak_alpha_deg)
        assert r["fcs/elevator-pos-deg"].min() >= TAIL_AXIS_DEG[0] - 1e-9 and m.final_state == "normal"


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
    for event in ("pull", "push", "recovered", "wings-level"):
        assert f"{event}" in out
    assert out.count("executed at time") == 4              # every notifying event, once
