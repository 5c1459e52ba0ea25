"""Numerics of the frame (issue 25): the airframe's integrators, the hook coupling, their order in dt.

Every flight is compared with the same flight at dt/8 (1/960 s) at the common frame times; the
error is the largest difference over a window (phi wrapped to +-180 deg).  Against a dt/8
reference an error of order k shrinks per halving 1/120 -> 1/240 -> 1/480 by
``(1 - 8^-k)/(2^-k - 8^-k)`` then ``(2^-k - 8^-k)/(4^-k - 8^-k)``: 2.33 then 3.00 for first
order, 4.20 then 5.00 for second order.

**The order, shown where the frame's own numerics are all there is** (test_*_second_order_*):
f16ha from a post-stall state (alpha 30 deg, rates 0.2-0.5 rad/s) with the controls held and
the FCS inactive (DIRECT, leading-edge flap held), 5 s, hooks off and on: the attitude and
pitch-rate errors shrink >= 3.5 times per halving (measured 4.0-4.2 then 4.1-4.9), with
JSBSim's default integrators 2.3 then 3.0 (first order, and 100-400 times larger).

**The scripted flights** (docs/numerics.md, "The systems' side of the frame"): JSBSim runs the
systems before FGAuxiliary and FGAccelerations, so the FCS and the engine read the previous
frame's air data, alphadot and load factor; the actuators held their frame-end input; a script's
throttle step acted a frame early.  These first-order sources are removed in the XML
(systems/air-data.xml, first-order-hold actuators, the throttle of the frame's start), and the
multistep history starts with derivatives of the flown model (the runner's history frames): the
flat spin with the hooks converges at second order in every state, the Cobra in its rates and
airspeed; the Cobra's alpha and theta and the flat spin without hooks have second-order errors
whose ratios scatter (the tail's rate-limit entry and exit inside a frame, the stick's clip, the
kinks of the linearly interpolated tables under AB3: docs/numerics.md, "What limits it, measured");
molniya1 stays first order through JSBSim's propeller (FGPropeller advances the rotor speed by
explicit Euler; with the rotor frozen it converges at second order).  On every
flight the tests also assert what the frame's numerics deliver: the integrators cut the error,
the hook coupling adds no error of its own (it did: ten times the airframe's alpha error on the
Molniya-1 flight), the Molniya-1 limit cycle is converged at the script's step, and time events
fire on the time grid.
"""
from __future__ import annotations

import re
import shutil
import warnings

import numpy as np
import pytest

from pyjsb_highalpha import Simulation
from pyjsb_highalpha.analysis.signals import cycle_stats
from pyjsb_highalpha.sim.runner import INTEGRATORS

STATES = ("aero/alpha-deg", "velocities/q-rad_sec", "attitude/theta-deg", "attitude/phi-deg",
          "velocities/p-rad_sec", "velocities/r-rad_sec", "velocities/vt-fps")
#: JSBSim's own defaults: Euler rates and attitude, AB2 velocity, AB3 position (first order overall)
JSBSIM_DEFAULT = dict(zip(INTEGRATORS, (1.0, 3.0, 1.0, 4.0)))
#: the windows: before the first state-triggered event of each flight (the Cobra's push when the pitch
#: rate reverses, 4.21-4.25 s), through the manoeuvre's time-triggered events
WINDOWS = {"cobra": 4.1, "flat_spin": 20.0, "molniya_pitch_oscillation": 40.0}
#: the open-loop post-stall flight of the order tests: initial condition, settings, length (s)
OPEN_IC = {"ic/h-sl-ft": 20000.0, "ic/vt-fps": 450.0, "ic/alpha-deg": 30.0, "ic/beta-deg": 5.0,
           "ic/q-rad_sec": 0.3, "ic/p-rad_sec": 0.5, "ic/r-rad_sec": 0.2}
OPEN_SETTINGS = {"fcs/direct-mode": 1.0, "fcs/lef/max-deg": 0.0, "fcs/elevator-cmd-norm": -0.5,
                 "fcs/throttle-cmd-norm": 0.5}
OPEN_UNTIL = 5.0
#: the states whose order the open-loop test asserts: alpha, q, theta, phi, V (alpha and V were first order,
#: 2.7 per halving, while the engine read the previous frame's Mach)
ORDER_STATES = (0, 1, 2, 3, 6)


def _fly(script, dt, hooks, settings, until, root=None):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        h = "default" if hooks else None
        if script is None:            # the open-loop flight
            sim = Simulation("f16ha", dt=dt, hooks=h, ic=OPEN_IC, settings={**OPEN_SETTINGS, **settings})
        else:
            sim = Simulation.from_script(script, dt=dt, hooks=h, settings=settings, root=root)
        res = sim.run(until=until, warn=False)
    assert res.status == "completed", res.error
    return np.column_stack([res[c] for c in STATES])


def errors(script, hooks, settings=None, levels=(1, 2, 4), until=None, root=None):
    """Largest error of every state over the window at dt = 1/(120 k), against dt = 1/960.

    ``script`` None: the open-loop flight (module doc); ``root`` another JSBSim root (a modified copy).

    Returns
    -------
    numpy.ndarray, shape (len(levels), 7)
    """
    until = until or (OPEN_UNTIL if script is None else WINDOWS[script])
    ref = _fly(script, 1 / 960, hooks, settings or {}, until, root)
    out = []
    for k in levels:
        y = _fly(script, 1 / (120 * k), hooks, settings or {}, until, root)
        r = ref[:: 8 // k]
        n = min(len(y), len(r))
        d = y[:n] - r[:n]
        d[:, 3] = (d[:, 3] + 180.0) % 360.0 - 180.0
        out.append(np.max(np.abs(d), axis=0))
    return np.array(out)


def _ratios(e):
    return e[0] / e[1], e[1] / e[2]


@pytest.mark.slow
def test_airframe_and_hook_coupling_are_second_order_open_loop():
    """f16ha post-stall, controls held, FCS inactive: alpha, q, theta, phi, V errors shrink >= 3.5 times per
    halving, hooks off and on (second order: 4.2 then 5.0 against the dt/8 flight; measured 3.95-4.04, 4.03-4.14
    with the hooks)."""
    for hooks in (False, True):
        e = errors(None, hooks)
        for j in ORDER_STATES:
            r1, r2 = _ratios(e[:, j])
            assert r1 > 3.5 and r2 > 3.5, (hooks, STATES[j], e[:, j], r1, r2)


@pytest.mark.slow
def test_first_order_settings_converge_at_first_order():
    """The same flight with JSBSim's default integrators: 2.33 then 3.00 (first order), errors >= 30 times larger.

    The check that the measurement tells first from second order.
    """
    e = errors(None, True, JSBSIM_DEFAULT)
    mine = errors(None, True, levels=(1,))[0]
    for j in ORDER_STATES:
        r1, r2 = _ratios(e[:, j])
        assert 2.0 < r1 < 2.8 and 2.7 < r2 < 3.4, (STATES[j], r1, r2)
        assert mine[j] < e[0, j] / 30.0, (STATES[j], mine[j], e[0, j])


@pytest.mark.slow
def test_default_integrators_cut_the_airframe_error():
    """With the hooks, the run's own integrators (the scripts' AB3) fly alpha and q at least twice as close
    to the dt/8 flight than JSBSim's default ones at the scripts' 1/120 s."""
    for script in WINDOWS:
        mine = errors(script, True, levels=(1,))[0]
        stock = errors(script, True, JSBSIM_DEFAULT, levels=(1,))[0]
        for j in (0, 1):
            assert mine[j] < stock[j] / 2.0, (script, STATES[j], mine[j], stock[j])


@pytest.mark.slow
def test_hook_coupling_adds_no_error_of_its_own():
    """The error at 1/120 s with the hooks is that of the airframe without them (within 50 %).

    The hook outputs the airframe sees are those predicted at the frame's end (second order);
    holding the outputs of the frame's start instead (first order) made the hooks-on alpha error
    on the Molniya-1 flight ten times the hooks-off one (0.045 against 0.0044 deg, AB3 both).
    """
    for script in WINDOWS:
        on = errors(script, True, levels=(1,))[0]
        off = errors(script, False, levels=(1,))[0]
        for j in (0, 1):
            assert on[j] < 1.5 * off[j] + 1e-9, (script, STATES[j], on[j], off[j])


@pytest.mark.slow
def test_molniya_cycle_amplitude_converged_at_the_script_step():
    """The Molniya-1 limit cycle (60-85 s, before the push) at 1/120 s is within 2 % of its 1/960-s amplitude.

    It was 13 % larger with the first-order coupling: near a Hopf point the amplitude is sensitive to any
    error in the net damping, and a one-frame lag of the canard's dynamic state is one.
    """
    amp = {}
    for k in (1, 8):
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            r = Simulation.from_script("molniya_pitch_oscillation", dt=1 / (120 * k)).run(until=85.0, warn=False)
        c = cycle_stats(r["simulation/sim-time-sec"], r["aero/alpha-deg"], 60.0, 85.0)
        assert c.n >= 5
        amp[k] = c.amplitude
    assert amp[1] == pytest.approx(amp[8], rel=0.02), amp


def test_time_events_fire_on_the_time_grid():
    """A time condition at a grid time fires in the frame that ends there, whatever dt (frame times on the grid).

    JSBSim's own running sum of dt drifts by ulps: the Cobra's pull at t >= 2.0 s fired a frame late at
    1/120 and 1/960 s and on time at 1/480 s -- an error of first order in the flight.
    """
    for k in (1, 2, 4, 8):
        dt = 1 / (120 * k)
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            res = Simulation.from_script("cobra", dt=dt, hooks=None).run(until=2.1, warn=False)
        pull = [e.time for e in res.events if e.name == "pull"]
        assert pull and abs(pull[0] - 2.0) < 1e-9, (k, pull)
        t = res["simulation/sim-time-sec"]
        assert np.max(np.abs(t - np.arange(len(t)) * dt)) < 1e-12


def test_runner_and_scripts_fly_the_same_integrators():
    """Every f16ha and molniya1 script sets the runner's integrators in its <run>, so stock jsbsim flies them."""
    from pathlib import Path

    from pyjsb_highalpha.fdm.scripts import read_script

    root = Path(__file__).resolve().parents[1] / "scripts"
    scripts = sorted(root.glob("*.xml")) + sorted(root.glob("training/*.xml"))
    assert len(scripts) >= 20
    for path in scripts:
        info = read_script(path)
        assert {k: info.value(k) for k in INTEGRATORS} == INTEGRATORS, path.name
    sim = Simulation("f16ha")
    assert {k: sim[k] for k in INTEGRATORS} == INTEGRATORS


def test_multistep_history_starts_at_the_trimmed_state():
    """AB3's derivative history after the 1-ns initialisation frames holds the trimmed state's derivatives.

    JSBSim's trim re-initialises the history (FGTrim: InitializeDerivatives) and the runner's two
    1-ns frames push derivatives at the same state (a constant history, as stock JSBSim's run_ic
    leaves it): the trimmed Cobra entry flies level without a kick from a stale derivative (pre-trim
    accelerations in the history would pitch it at once).
    """
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        r = Simulation.from_script("cobra").run(until=1.9)
    a, q = r["aero/alpha-deg"], r["velocities/q-rad_sec"]
    assert np.ptp(a[:20]) < 2e-4 and np.max(np.abs(q)) < 1e-4 and np.ptp(a) < 3e-3


def test_multistep_history_holds_the_flown_derivatives_without_a_trim():
    """Molniya-1 (no trim at its start): the first frames fly the start state's own acceleration.

    ``run_ic`` fills AB3's history with derivatives evaluated with the integration suspended, where
    molniya1's trim thrust balance adds the engine's steady thrust (the propeller is not at its steady
    speed at t = 0: the flown acceleration is 1.43 ft/s^2).  The runner's history frames
    (``HISTORY_FRAMES``) replace them: the airspeed's first increments agree to 1e-3, at 1/120 s as at
    1/960 s (they were -0.002, 2.74 and 0.82 ft/s^2: a kick of first order in dt).
    """
    for k in (1, 8):
        dt = 1 / (120 * k)
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            r = Simulation.from_script("molniya_pitch_oscillation", dt=dt).run(until=4 * dt, warn=False)
        acc = np.diff(r["velocities/vt-fps"][:4]) / dt
        assert acc[0] == pytest.approx(acc[1], rel=1e-3) and acc[1] == pytest.approx(acc[2], rel=2e-2), (k, acc)
        assert 1.0 < acc[0] < 2.0, (k, acc)


def test_systems_read_the_frames_own_air_data():
    """systems/air-data.xml gives the systems FGAuxiliary's alpha, beta, qbar, airspeed and Mach of the same frame.

    JSBSim runs the systems before FGAuxiliary, so aero/alpha-deg etc. read in a system are the previous
    frame's (a one-frame lag in every feedback: first order in dt).  The air-data system recomputes them
    from Propagate's velocity and attitude and FGWinds' total wind of the frame; after the frame they
    equal FGAuxiliary's values to rounding, with a wind blowing too (the rotation of the wind into body axes).
    """
    pairs = (("systems/air-data/alpha-deg", "aero/alpha-deg", 1e-9), ("systems/air-data/beta-rad", "aero/beta-rad", 1e-9),
             ("systems/air-data/qbar-psf", "aero/qbar-psf", 1e-9), ("systems/air-data/vt-fps", "velocities/vt-fps", 1e-9),
             ("systems/air-data/mach", "velocities/mach", 1e-9))
    wind = {"atmosphere/wind-north-fps": 30.0, "atmosphere/wind-east-fps": -20.0, "atmosphere/wind-down-fps": 8.0}
    for settings in ({}, wind):
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            sim = Simulation.from_script("cobra", dt=1 / 120, hooks=None)
            sim.step()
            for name, value in settings.items():    # after the start (the script's initialisation resets the wind)
                sim[name] = value
            for _ in range(400):                     # through the pull: alpha 2 -> 60 deg, heading 92 deg
                sim.step()
                for mine, jsb, tol in pairs:
                    assert abs(sim[mine] - sim[jsb]) <= tol * max(1.0, abs(sim[jsb])), (settings, mine, sim[mine], sim[jsb])
        assert sim["aero/alpha-deg"] > 30.0
        assert sim["atmosphere/total-wind-north-fps"] == pytest.approx(settings.get("atmosphere/wind-north-fps", 0.0))


@pytest.mark.slow
def test_flat_spin_converges_at_second_order_with_hooks():
    """The flat spin's entry (0-20 s: trim, augmented FCS, pro-spin controls, spin-up), hooks on: alpha, q, theta,
    p, r and V errors shrink >= 3.5 times per halving (measured 3.78-4.47 then 5.7-8.1; 2.3 then 3.0, first order,
    with the systems reading the previous frame's air data and JSBSim's alphadot, frame-end-held actuator inputs)."""
    e = errors("flat_spin", True)
    for j in (0, 1, 2, 4, 5, 6):
        r1, r2 = _ratios(e[:, j])
        assert r1 > 3.5 and r2 > 3.5, (STATES[j], e[:, j], r1, r2)


@pytest.mark.slow
def test_cobra_rates_and_airspeed_converge_at_second_order():
    """The Cobra (0-4.1 s: the pull against the -20 deg tail stop), hooks off: q, p and V errors shrink
    >= 3.5 times per halving (measured 3.9/5.5, 3.6/4.6, 10.3/4.4); r's error (7e-6 rad/s at 1/480 s), which
    starts with the lateral asymmetry of the data at alpha 45-60 deg (table kinks inside a frame), shrinks
    18.6 times over the two halvings (6.0 then 3.1; second order: 16, first order: 4); the alpha error at
    1/120 s is below 0.03 deg with the hooks off and on (0.0036 and 0.0038 deg measured; 0.29 deg with the
    previous frame's air data and frame-end-held actuator inputs)."""
    e = errors("cobra", False)
    for j in (1, 4, 6):
        r1, r2 = _ratios(e[:, j])
        assert r1 > 3.5 and r2 > 3.5, (STATES[j], e[:, j], r1, r2)
    r1, r2 = _ratios(e[:, 5])
    assert r1 * r2 > 12.0 and min(r1, r2) > 2.5, (STATES[5], e[:, 5], r1, r2)
    assert e[0, 0] < 0.03, e[:, 0]
    on = errors("cobra", True, levels=(1,))[0]
    assert on[0] < 0.03 and on[1] < 3e-3, on


@pytest.mark.xfail(strict=True, reason="JSBSim's FGPropeller advances the rotor speed by explicit Euler and computes "
                                       "the thrust from the speed before the step (first order; not removable in "
                                       "stock JSBSim): docs/numerics.md")
def test_molniya_propeller_spin_down_limits_the_order():
    """Molniya-1, 0-4 s, hooks off, no control input: the propeller slows down towards its equilibrium, and
    alpha, theta and V converge at first order (2.34 then 3.00; errors at 1/120 s 3.0e-4 deg, 3.4e-4 deg,
    3.4e-3 ft/s).  The rotor speed is a JSBSim state (FGPropeller::Calculate: RPM += ExcessTorque/Ixx/(2 pi) dt,
    the thrust from the speed before the step), outside the systems, the hooks and the airframe's integrators;
    with it frozen the flight converges at second order
    (test_molniya_converges_at_second_order_with_the_rotor_speed_frozen).  Strict: this fails loudly when it
    converges."""
    e = errors("molniya_pitch_oscillation", False, until=4.0)
    for j in (0, 2, 6):
        r1, r2 = _ratios(e[:, j])
        assert r1 > 3.5 and r2 > 3.5, (STATES[j], e[:, j], r1, r2)


@pytest.mark.slow
def test_molniya_converges_at_second_order_with_the_rotor_speed_frozen(tmp_path):
    """The same flight on a copy of molniya1 whose propeller has 10^6 times its inertia (the rotor speed stays
    within 2e-6 rpm of its start) and no gyroscopic moment (``propulsion/engine/propeller-sense`` = 0, else
    the huge angular momentum would couple pitch and yaw): alpha and theta converge at second order
    (measured 3.99 then 4.09, 4.02 then 4.13; errors at 1/120 s 9.3e-5 and 8.8e-5 deg, against 3.0e-4 and
    3.4e-4 deg with the rotor turning down).

    The measurement that the propeller's rotor is the flight's first-order source: with it frozen nothing
    else of first order is left in alpha and theta (the airspeed keeps a first-order residual 240 times
    smaller than with the rotor, 1.4e-5 ft/s at 1/120 s).
    """
    from pyjsb_highalpha.core.paths import ROOT

    for sub in ("engine", "systems", "scripts", "aircraft/molniya1"):
        shutil.copytree(ROOT / sub, tmp_path / sub, ignore=shutil.ignore_patterns("*.py", "__pycache__"))
    prop = tmp_path / "aircraft" / "molniya1" / "Engines" / "molniya1-prop.xml"
    text, n = re.subn(r'(<ixx unit="SLUG\*FT2">)\s*([0-9.eE+-]+)\s*(</ixx>)',
                      lambda m: f"{m[1]} {float(m[2]) * 1e6!r} {m[3]}", prop.read_text())
    assert n == 1
    prop.write_text(text)
    e = errors("molniya_pitch_oscillation", False, {"propulsion/engine/propeller-sense": 0.0}, until=4.0,
               root=tmp_path)
    for j in (0, 2):
        r1, r2 = _ratios(e[:, j])
        assert r1 > 3.5 and r2 > 3.5, (STATES[j], e[:, j], r1, r2)
    assert e[0, 0] < 1.5e-4 and e[0, 6] < 1e-4, e[0]
