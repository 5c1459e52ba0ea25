"""Qualitative analysis of f16ha checked against time simulation, plus the bifurcation spec and diagrams.

Self-consistent: the equilibria are computed on the current model and the simulations fly the
same model; no number of the tables is copied here.  The simulations hold the altitude (a hook
that writes ``position/h-sl-ft`` back every frame), so they fly exactly the reduced system whose
equilibria the analysis computes -- a spin loses some 250 ft/s and the equilibrium moves with the
air density otherwise.
"""
from __future__ import annotations

import math

import numpy as np
import pytest

from pyjsb_highalpha import Simulation
from pyjsb_highalpha.analysis.branches import branch_tables, find_all_equilibria, trace_branches
from pyjsb_highalpha.analysis.continuation_options import ContinuationOptions
from pyjsb_highalpha.analysis.model import AircraftModel
from pyjsb_highalpha.analysis.settling import simulation_state
from pyjsb_highalpha.analysis.steady_spin import spin_balance
from pyjsb_highalpha.apps.bifurcation import load_spec, parse_spec, run_spec
from pyjsb_highalpha.core.errors import InputError, UnknownPropertyError
from pyjsb_highalpha.physics.altitude_hold import AltitudeHold
from pyjsb_highalpha.physics.unsteady import UnsteadyAero

H_FT = 25000.0
ANTI_SPIN = {"fcs/elevator-cmd-norm": 1.0, "fcs/rudder-cmd-norm": -1.0, "fcs/aileron-cmd-norm": 1.0}

#: the cases searched for stable equilibria: (controls, parameter, value, start alphas, start spin rates)
CASES = (
    ({"fcs/elevator-cmd-norm": 1.0}, "inertia/xcg-frac-cbar", 0.285, (55.0, 60.0), (-1.0, 0.0)),   # nose-down tail
    ({"fcs/elevator-cmd-norm": 1.0}, "inertia/xcg-frac-cbar", 0.40, (60.0, 65.0, 70.0), (-0.5, 0.0)),  # deep stall
    (ANTI_SPIN, "aero/asymmetry/cn0", 0.12, (55.0, 65.0, 80.0), (-1.5, -1.0, 3.0)),                 # flat spin
)


def _simulate(model, x, settings, until):
    d = model.ic(x)
    sim = Simulation("f16ha", ic=d["ic"], settings={**settings, "fcs/direct-mode": 1.0},
                     hooks=[UnsteadyAero(), AltitudeHold(model.h_ft)])
    return sim.run(until=until)


def _spin_rate_deg_s(res):
    ph, th = np.radians(res["attitude/phi-deg"]), np.radians(res["attitude/theta-deg"])
    return np.degrees((res["velocities/q-rad_sec"] * np.sin(ph) + res["velocities/r-rad_sec"] * np.cos(ph))
                      / np.cos(th))


@pytest.fixture(scope="module")
def predicted():
    """Every equilibrium found in :data:`CASES`, with its model and settings."""
    out = []
    for controls, param, value, alphas, omegas in CASES:
        m = AircraftModel("f16ha", settings=controls, parameters=(param,), h_ft=H_FT)
        res = find_all_equilibria(m, value, alphas_deg=alphas, omegas=omegas)
        m.set_parameters(value)
        out += [(m, {**controls, param: value}, e) for e in res.equilibria]
    return out


@pytest.mark.slow
def test_every_predicted_stable_equilibrium_is_reached_by_simulation(predicted):
    """Start 2 deg of alpha and 5 % of yaw rate off each stable equilibrium; fly 60 s; compare the last 10 s.

    Tolerance from the analysis itself: the leading eigenvalue's real part sigma < 0 shrinks the
    initial 2-deg offset to 2 exp(sigma t) deg by the start of the window (t = 50 s); 0.05 deg is
    added for the residual oscillation's mean over a window that is not a whole number of periods.
    Omega gets the same relative tolerance plus 0.5 deg/s.
    """
    stable = [(m, s, e) for m, s, e in predicted if e.stable]
    assert stable, "the analysis predicts no stable equilibrium in any case: nothing to compare"
    for m, settings, e in stable:
        x = e.x.copy()
        x[1] += math.radians(2.0)
        x[5] *= 1.05
        res = _simulate(m, x, settings, 60.0)
        assert res.status == "completed", res.error
        t = res["simulation/sim-time-sec"]
        win = t > 50.0
        sigma = float(np.max(e.eigenvalues.real))
        tol_a = 2.0 * math.exp(sigma * 50.0) + 0.05
        want = m.outputs(e.x)
        assert np.mean(res["aero/alpha-deg"][win]) == pytest.approx(float(want["alpha_deg"]), abs=tol_a)
        om = _spin_rate_deg_s(res)[win]
        tol_o = abs(float(want["omega_deg_s"])) * tol_a / max(float(want["alpha_deg"]), 1.0) + 0.5
        assert np.mean(om) == pytest.approx(float(want["omega_deg_s"]), abs=tol_o)


@pytest.mark.slow
def test_predicted_unstable_focus_is_left_by_simulation(predicted):
    """The deep-stall and flat-spin foci the analysis calls unstable are not where the flight settles."""
    unstable = [(m, s, e) for m, s, e in predicted if not e.stable and e.oscillatory and e.n_unstable == 2
                and m.outputs(e.x)["alpha_deg"] > 45.0][:2]
    assert unstable
    for m, settings, e in unstable:
        x = e.x.copy()
        x[1] += math.radians(0.2)
        res = _simulate(m, x, settings, 40.0)
        a = res["aero/alpha-deg"]
        dev = np.abs(a - float(m.outputs(e.x)["alpha_deg"]))
        assert np.max(dev[res["simulation/sim-time-sec"] > 20.0]) > 2.0   # grew from 0.2 deg


def test_spin_equilibria_lie_on_both_balance_curves():
    """A spin equilibrium of the full model zeroes both balance residuals of the reduced steady-spin problem."""
    full = AircraftModel("f16ha", settings=ANTI_SPIN, parameters=("aero/asymmetry/cn0",), h_ft=H_FT)
    res = find_all_equilibria(full, 0.12, alphas_deg=(55.0, 65.0), omegas=(-1.5, -1.0))
    spins = [e for e in res.equilibria if full.spin_rate(e.x) < -0.5]
    assert spins
    o = full.outputs(spins[0].x)
    a0, w0 = float(o["alpha_deg"]), float(o["omega_deg_s"])
    y0 = spins[0].x[[0, 2, 6, 7]]                      # V, beta, phi, theta of the equilibrium
    bal = spin_balance(full, [a0], [w0], 0.12, start=y0 + [5.0, 0.01, 0.01, 0.01])
    # residuals at the equilibrium's (alpha, Omega) vanish (rad/s^2) ...
    assert abs(bal["pitch"][0, 0]) < 1e-6 and abs(bal["rollyaw"][0, 0]) < 1e-6
    assert bal["V_fps"][0, 0] == pytest.approx(float(o["V_fps"]), rel=1e-6)   # solved back from a 5-ft/s offset
    # ... and change sign across it in alpha or Omega
    bal2 = spin_balance(full, [a0 - 2.0, a0 + 2.0], [w0 - 5.0, w0 + 5.0], 0.12, start=y0)
    signs = {float(np.sign(v)) for v in bal2["pitch"].ravel() if np.isfinite(v)}
    assert signs == {-1.0, 1.0}


@pytest.mark.slow
def test_continuation_in_cg_finds_the_stable_spin_and_its_ends():
    """The slow-spin branch at full nose-down tail: stable between a fold and a Hopf point (or corner)."""
    m = AircraftModel("f16ha", settings={"fcs/elevator-cmd-norm": 1.0}, parameters=("inertia/xcg-frac-cbar",),
                      h_ft=H_FT)
    res = find_all_equilibria(m, 0.285, alphas_deg=(55.0, 60.0), omegas=(-1.0,))
    st = [e for e in res.equilibria if e.stable]
    if not st:
        pytest.skip("no stable spin at cg 0.285 on the current model")
    tr = trace_branches(m, 0.285, (0.24, 0.32), [st[0].x], options=ContinuationOptions(max_points=120))
    tabs = branch_tables(m, tr)
    kinds = {sp["kind"] for t in tabs for sp in t["special_points"]}
    assert "fold" in kinds or "hopf" in kinds
    for t in tabs:                                   # stability changes only at a special point
        changes = np.flatnonzero(np.diff(t["stable"].astype(int)))
        for i in changes:
            p_lo, p_hi = sorted((t["param"][i], t["param"][i + 1]))
            assert any(p_lo - 1e-3 <= sp["param"] <= p_hi + 1e-3 for sp in t["special_points"]), (p_lo, p_hi)


def _cycles_in_sim(res, t0):
    """Mean period (s), per-cycle alpha amplitudes (deg) of the simulated oscillation after ``t0``."""
    t = res["simulation/sim-time-sec"]
    a = res["aero/alpha-deg"][t > t0]
    tt = t[t > t0]
    up = np.flatnonzero((a[:-1] < a.mean()) & (a[1:] >= a.mean()))
    amps = np.array([(a[i:j].max() - a[i:j].min()) / 2.0 for i, j in zip(up[:-1], up[1:])])
    return float(np.mean(np.diff(tt[up]))), amps


@pytest.mark.slow
def test_limit_cycle_matches_simulation():
    """The cycle born at the Hopf point that ends the stable slow spin: shooting against simulation.

    The Hopf point is located by continuation in the cg on the current model; 0.006 cbar beyond it
    (the side where the equilibrium is unstable) a simulation with altitude hold, AB3 integrators
    and dt = 1/480 s settles on the cycle; single shooting from its last state (rk4, 100 steps per
    period) gives the predicted period and alpha amplitude (half the peak-to-peak).

    The simulation is not exactly periodic: the Earth's rotation adds Coriolis and Euler-equation
    terms that depend on the heading, which turns with the spin (``AircraftModel`` removes them, its
    ``earth_rate="mean"``: their average over the heading).  At this small amplitude they modulate
    the per-cycle amplitude by about +-2 %; the shooting cycle is the mean one, so the mean of the
    per-cycle amplitudes over 14 cycles is compared (within 2 %), and every single cycle must lie
    within 4 %.  With JSBSim's heading-0 terms held fixed (``earth_rate="jsbsim"``, the model
    before this fix) the cycle is smaller still (a constant Coriolis bias shifts the Hopf point).
    """
    from pyjsb_highalpha.analysis.cycles import find_cycle
    from scipy.optimize import root

    m = AircraftModel("f16ha", settings={"fcs/elevator-cmd-norm": 1.0}, parameters=("inertia/xcg-frac-cbar",),
                      h_ft=H_FT)
    res = find_all_equilibria(m, 0.285, alphas_deg=(55.0, 60.0), omegas=(-1.0,))
    st = [e for e in res.equilibria if e.stable]
    if not st:
        pytest.skip("no stable slow spin on the current model: no cycle to compare")
    tabs = branch_tables(m, trace_branches(m, 0.285, (0.24, 0.285), [st[0].x],
                                           options=ContinuationOptions(max_points=150)))
    hopf = [sp for t in tabs for sp in t["special_points"] if sp["kind"] == "hopf"]
    if not hopf:
        pytest.skip("no Hopf point on the slow-spin branch of the current model")
    h = max(hopf, key=lambda sp: sp["param"])
    pv = h["param"] - 0.006
    xe = root(lambda x: m.f(x, pv), h["x"]).x
    x = xe.copy()
    x[1] += math.radians(0.5)
    ab3 = {f"simulation/integrator/{k}": 4.0 for k in ("rate/rotational", "rate/translational",
                                                         "position/rotational", "position/translational")}
    d = m.ic(x)
    sim = Simulation("f16ha", ic=d["ic"], dt=1 / 480, settings={"fcs/elevator-cmd-norm": 1.0, "fcs/direct-mode": 1.0,
                                                           "inertia/xcg-frac-cbar": pv, **ab3},
                     hooks=[UnsteadyAero(), AltitudeHold(H_FT)])
    r = sim.run(until=120.0)
    period_sim, amps = _cycles_in_sim(r, 60.0)
    assert len(amps) >= 12 and np.min(amps) > 0.05          # a cycle, not the equilibrium
    xs = simulation_state(sim)
    cy = find_cycle(m, xs, pv, period_sim, method="rk4", steps=100, monodromy="broyden",
                    options=ContinuationOptions(max_newton=10, tol=1e-7))
    assert cy.success, cy.message
    assert cy.stable
    assert abs(cy.floquet[0] - 1.0) < 1e-3           # steps land on the table corners (issue 22, item 3)
    assert cy.period == pytest.approx(period_sim, rel=0.01)
    a_cy = math.degrees(cy.amplitude[1])
    assert a_cy == pytest.approx(float(np.mean(amps)), rel=0.02)
    np.testing.assert_allclose(amps, a_cy, rtol=0.04)


@pytest.mark.slow
def test_deep_stall_is_a_stable_cycle_found_from_the_simulated_attractor(predicted):
    """The trapped deep stall (cg 0.40, full nose-down tail) is a stable periodic orbit, not an equilibrium.

    The simulation (altitude held, AB3, dt = 1/960 s) leaves the unstable high-alpha focus and
    settles on a large pitch oscillation; its Poincare section ``q = 0`` (upwards) converges to a
    fixed point (a periodic attractor, checked on the return map); single shooting on
    ``AircraftModel`` from the simulation's last state finds the cycle, whose period and
    half peak-to-peak amplitudes of alpha, p, q, r match the simulation within 2 %, and whose
    non-trivial Floquet multipliers lie inside the unit circle.
    """
    from pyjsb_highalpha.analysis.cycles import find_cycle
    from pyjsb_highalpha.analysis.poincare import poincare_section

    cand = [(m, s, e) for m, s, e in predicted if s.get("inertia/xcg-frac-cbar") == 0.40 and not e.stable
            and e.oscillatory and m.outputs(e.x)["alpha_deg"] > 45.0]
    assert cand, "no unstable deep-stall focus at cg 0.40"
    m, settings, e = cand[0]
    x = e.x.copy()
    x[1] += math.radians(0.2)
    ab3 = {f"simulation/integrator/{k}": 4.0 for k in ("rate/rotational", "rate/translational",
                                                         "position/rotational", "position/translational")}
    sim = Simulation("f16ha", ic=m.ic(x)["ic"], dt=1 / 960, settings={**settings, "fcs/direct-mode": 1.0, **ab3},
                     hooks=[UnsteadyAero(), AltitudeHold(m.h_ft)])
    r = sim.run(until=100.0)
    assert r.status == "completed", r.error
    t = r["simulation/sim-time-sec"]
    w = t > 50.0
    cols = ("velocities/vt-fps", "aero/alpha-deg", "velocities/p-rad_sec", "velocities/q-rad_sec",
            "velocities/r-rad_sec")
    X = np.column_stack([r[c][w] for c in cols])
    ps = poincare_section(t[w], X, index=3, value=0.0, direction=+1)
    a_k, a_next = ps.return_map(1)
    assert len(a_k) >= 8
    np.testing.assert_allclose(a_next, a_k, atol=0.05)                 # a fixed point of the return map
    period_sim = float(np.mean(ps.return_times()))
    assert np.ptp(ps.return_times()) < 1e-3 * period_sim
    xs = simulation_state(sim)
    pv = settings["inertia/xcg-frac-cbar"]
    cy = find_cycle(m, xs, pv, period_sim, method="rk4", steps=200, monodromy="broyden",
                    options=ContinuationOptions(max_newton=10, tol=1e-7))
    assert cy.success, cy.message
    assert cy.stable and np.all(np.abs(cy.floquet[1:]) < 0.9)
    assert abs(cy.floquet[0] - 1.0) < 1e-3      # was 0.97 with steps across the table corners (issue 22)
    assert cy.period == pytest.approx(period_sim, rel=0.01)
    amp_sim = (np.max(X, axis=0) - np.min(X, axis=0)) / 2.0
    assert math.degrees(cy.amplitude[1]) == pytest.approx(amp_sim[1], rel=0.01)
    assert math.degrees(cy.amplitude[1]) > 10.0                            # O(10 deg): far from any Hopf point
    np.testing.assert_allclose(cy.amplitude[3:6], amp_sim[2:5], rtol=0.01)  # p, q, r


@pytest.fixture(scope="module")
def slow_spin_hopf():
    """The Hopf point that ends the stable slow spin (cg ~0.268, full nose-down elevator command, 25,000 ft):
    the model in the cg and the point, from the stable spin at cg 0.285 continued down in the cg."""
    from pyjsb_highalpha.analysis.continuation import SpecialPoint

    m = AircraftModel("f16ha", settings={"fcs/elevator-cmd-norm": 1.0}, parameters=("inertia/xcg-frac-cbar",),
                      h_ft=H_FT)
    st = [e for e in find_all_equilibria(m, 0.285, alphas_deg=(55.0, 60.0), omegas=(-1.0,)).equilibria if e.stable]
    tabs = branch_tables(m, trace_branches(m, 0.285, (0.24, 0.285), [st[0].x],
                                           options=ContinuationOptions(max_points=150)))
    h = max((sp for t in tabs for sp in t["special_points"] if sp["kind"] == "hopf"), key=lambda sp: sp["param"])
    hp = SpecialPoint.from_row(h)
    return m, hp


@pytest.mark.slow
def test_cycle_branch_from_the_slow_spin_hopf_point_is_at_autos_standard(slow_spin_hopf):
    """The cycles born at the Hopf point that ends the stable slow spin (cg ~0.268), continued in the cg
    (``continue_cycles``, ``monodromy="fd"``, rk4 landing on the table corners): the trivial Floquet
    multiplier within 1e-3 of 1 at every point (issue 22, item 3; 9e-5 at most over 50 points with "fd",
    3.1e-5 with "magnus", benchmarks/bench_cycles.py).  The Hopf point lies on a table corner: the branch first wiggles in the cg
    about it (two folds of cycles within 1e-4 of it) before it grows below."""
    from pyjsb_highalpha.analysis.cycles import continue_cycles

    m, hp = slow_spin_hopf
    br = continue_cycles(m, hp, (0.24, 0.285), method="rk4", steps=60, monodromy="fd", samples=60,
                         options=ContinuationOptions(max_points=8, step=0.2, max_step=0.4, tol=1e-7, max_newton=6))
    assert len(br) == 8, br.message
    assert np.max(np.abs(br.floquet[:, 0] - 1.0)) < 1e-3
    assert np.all(np.abs(br.p - hp.p) < 1e-4)
    np.testing.assert_allclose(br.period, 2 * math.pi / hp.omega, rtol=0.01)     # born at the Hopf frequency


@pytest.mark.slow
def test_magnus_cycle_branch_is_periodic_and_flies_as_computed(slow_spin_hopf):
    """The branch from the slow-spin Hopf point with ``monodromy="magnus"`` (issue 22, item 3): the
    trivial multiplier within 1e-3 of 1 at every point; its last point is a periodic orbit (single shooting
    from it returns it); and JSBSim, started on three of its orbits (the largest, 0.4-0.7 deg of alpha, a
    stable and unstable mix near the Hopf point's corner) and flown for three periods, repeats the computed
    period and alpha amplitude within 1 % (``analysis.settling.flown_cycle``)."""
    from pyjsb_highalpha.analysis.cycles import continue_cycles, find_cycle
    from pyjsb_highalpha.analysis.settling import flown_cycle

    m, hp = slow_spin_hopf
    br = continue_cycles(m, hp, (0.24, 0.285), method="rk4", steps=60, monodromy="magnus", samples=60,
                         options=ContinuationOptions(max_points=8, step=0.05, max_step=0.2, tol=1e-7, max_newton=6))
    assert len(br) == 8, br.message
    assert np.max(np.abs(br.floquet[:, 0] - 1.0)) < 1e-3
    amp = np.degrees(br.amplitude[:, 1])
    assert np.all(np.diff(amp) > 0) and amp[-1] > 0.4             # leaving the Hopf point
    again = find_cycle(m, br.x0[-1], br.p[-1], br.period[-1], method="rk4", steps=60, monodromy="magnus",
                       options=ContinuationOptions(tol=1e-8, max_newton=8))
    assert again.success, again.message
    assert again.period == pytest.approx(br.period[-1], abs=1e-5)
    np.testing.assert_allclose(again.x0, br.x0[-1], atol=1e-5 * np.max(np.abs(br.x0[-1])))
    for i in np.argsort(amp)[-3:]:
        r = flown_cycle(m, br.cycle(int(i)), {"fcs/elevator-cmd-norm": 1.0}, periods=3.0)
        assert r["n_cycles"] >= 2
        assert abs(r["period_error"]) < 0.01, (i, r["period_error"])
        assert abs(r["amplitude_error"]) < 0.01, (i, r["amplitude_error"])


# ------------------------------------------------------------------------------------------ spec and CLI
def test_spec_unknown_key_one_line(tmp_path):
    p = tmp_path / "s.toml"
    p.write_text('[model]\naircraft = "f16ha"\n[[run]]\nkind = "continuation"\nname = "a"\n'
                 'parameter = "fcs/elevator-cmd-norm"\nspn = [0, 1]\n')
    with pytest.raises(InputError) as e:
        load_spec(p)
    msg = str(e.value)
    assert "[[run]] 1" in msg and "'spn'" in msg and "\n" not in msg


def test_spec_missing_span_and_bad_kind():
    with pytest.raises(InputError, match="missing key 'span'"):
        parse_spec({"run": [{"kind": "continuation", "name": "a", "parameter": "fcs/elevator-cmd-norm"}]})
    with pytest.raises(InputError, match="kind = 'sweep'"):
        parse_spec({"run": [{"kind": "sweep", "name": "a", "parameter": "x"}]})


def test_spec_unknown_property_fails_before_computing(tmp_path):
    spec = {"model": {"aircraft": "f16ha"},
            "run": [{"kind": "equilibria", "name": "ok", "parameter": "fcs/elevator-cmd-norm", "value": 0.0},
                    {"kind": "equilibria", "name": "bad", "parameter": "aero/asymetry/cn0", "value": 0.0}]}
    with pytest.raises(UnknownPropertyError) as e:
        run_spec(spec, tmp_path / "out")
    assert "aero/asymetry/cn0" in str(e.value) and "\n" not in str(e.value)
    assert not list((tmp_path / "out").glob("*.csv"))          # nothing computed before the check


def test_builtin_specs_parse():
    from pyjsb_highalpha.apps.bifurcation import builtin_specs

    names = builtin_specs()
    assert {"fig6", "deep_stall_cg", "spin_cn0"} <= set(names)
    for p in names.values():
        assert load_spec(p).runs


@pytest.mark.slow
def test_cli_runs_a_small_spec(tmp_path):
    from pyjsb_highalpha.cli import main

    p = tmp_path / "small.toml"
    p.write_text('name = "small"\n[model]\naircraft = "f16ha"\nsettings = { "fcs/elevator-cmd-norm" = 1.0 }\n'
                 '[[run]]\nkind = "continuation"\nname = "cg"\nparameter = "inertia/xcg-frac-cbar"\n'
                 'span = [0.27, 0.30]\nstart = 0.285\nalphas_deg = [55.0, 60.0]\nomegas = [-1.0]\nmax_points = 40\n')
    out = tmp_path / "out"
    assert main(["bifurcation", str(p), "--out", str(out), "--quiet"]) == 0
    from pyjsb_highalpha.core.csvio import read_table

    t = read_table(out / "small-cg.csv")
    assert "inertia/xcg-frac-cbar" in t.header and "omega_deg_s" in t.header and "stable" in t.header
    assert (out / "small-cg.png").is_file() and (out / "small-cg-status.csv").is_file()


def test_cli_straight_flight_run_holds_the_limiter_alpha(tmp_path):
    """`bifurcation` with a straight_flight run (fcs closed): aft-stick equilibria at the limiter's alpha."""
    from pyjsb_highalpha.cli import main
    from pyjsb_highalpha.core.csvio import read_table

    p = tmp_path / "cl.toml"
    p.write_text('name = "cl"\n[model]\naircraft = "f16ha"\nfcs = "closed"\nhooks = "none"\n'
                 '[[run]]\nkind = "straight_flight"\nname = "stick"\nparameter = "fcs/elevator-cmd-norm"\n'
                 'span = [-1.0, -0.5]\nmax_points = 2\nalphas_deg = [20.0, 30.0]\n')
    assert main(["bifurcation", str(p), "--out", str(tmp_path / "o"), "--quiet"]) == 0
    t = read_table(tmp_path / "o" / "cl-stick.csv")
    m = AircraftModel("f16ha", fcs="closed", hooks=None)
    limit = m.fdm["fcs/limiter/alpha-limit-deg"]
    alpha = t.floats()[:, t.header.index("alpha_deg")]
    assert len(alpha) >= 2 and np.allclose(alpha, limit, atol=1e-6)


def test_branch_plot_draws_stable_solid_unstable_dashed():
    from pyjsb_highalpha.io.plots.bifurcation import plot_branches

    br = {"param": np.array([0.0, 1.0, 2.0, 3.0]), "alpha_deg": np.array([1.0, 2.0, 3.0, 4.0]),
          "stable": np.array([True, True, False, False]),
          "special_points": [{"kind": "hopf", "param": 1.5, "alpha_deg": 2.5}]}
    fig = plot_branches([br], quantities=("alpha_deg",))
    ax = fig.axes[0]
    assert [ln.get_linestyle() for ln in ax.lines[:2]] == ["-", "--"]
    np.testing.assert_array_equal(ax.lines[0].get_xdata(), [0.0, 1.0, 2.0])     # shares the boundary point
    np.testing.assert_array_equal(ax.lines[1].get_ydata(), [3.0, 4.0])
    assert ax.lines[2].get_marker() == "o" and ax.lines[2].get_xdata()[0] == 1.5


@pytest.mark.slow
def test_two_parameter_curves_start_on_the_one_parameter_points(tmp_path):
    """Fold and Hopf curves in (cg, elevator) start where the cg continuation at full tail found them."""
    from pyjsb_highalpha.core.csvio import read_table

    spec = {"name": "two", "model": {"aircraft": "f16ha", "settings": {"fcs/elevator-cmd-norm": 1.0}},
            "run": [{"kind": "two_parameter", "name": "cg-el",
                     "parameters": ["inertia/xcg-frac-cbar", "fcs/elevator-cmd-norm"], "span": [0.26, 0.30],
                     "start": 0.285, "value2": 1.0, "span2": [0.5, 1.0], "alphas_deg": [55.0, 60.0],
                     "omegas": [-1.0], "max_points": 8}]}
    res = run_spec(spec, tmp_path)
    t = read_table(tmp_path / "two-cg-el.csv")
    cols = {h: [row[i] for row in t.rows] for i, h in enumerate(t.header)}
    assert set(cols["kind"]) <= {"fold", "hopf"} and cols["kind"]
    p2 = np.array(cols["p2"], float)
    assert np.min(p2) < 1.0 - 1e-3                     # the curves leave the full-tail line
    m = AircraftModel("f16ha", settings={"fcs/elevator-cmd-norm": 1.0}, parameters=("inertia/xcg-frac-cbar",),
                      h_ft=H_FT)
    st = [e for e in find_all_equilibria(m, 0.285, alphas_deg=(55.0, 60.0), omegas=(-1.0,)).equilibria]
    sps = [sp["param"] for t_ in branch_tables(m, trace_branches(m, 0.285, (0.26, 0.30), [e.x for e in st],
                                                                  options=ContinuationOptions(max_points=200)))
           for sp in t_["special_points"]]
    first = [float(p1) for p1, q2, c, c0 in zip(cols["p1"], p2, cols["curve"], [None] + cols["curve"][:-1])
             if c != c0]
    for p1 in first:                                   # each curve's first point is a special point at p2 = 1
        assert min(abs(p1 - s) for s in sps) < 2e-3
    assert res.rows[0]["points"] == len(p2)
    assert (tmp_path / "two-cg-el.png") in res.files                     # the departure-boundary figure


def test_two_parameter_plot_draws_each_curve_in_the_plane():
    from pyjsb_highalpha.io.plots.bifurcation import plot_two_parameter

    curves = [{"kind": "fold", "p1": [0.30, 0.31, 0.33], "p2": [1.0, 0.9, 0.8], "start": (0.30, 1.0)},
              {"kind": "hopf", "p1": [0.27, 0.26], "p2": [1.0, 0.7], "start": (0.27, 1.0)}]
    fig = plot_two_parameter(curves, xlabel="cg", ylabel="elevator")
    ax = fig.axes[0]
    np.testing.assert_array_equal(ax.lines[0].get_xdata(), [0.30, 0.31, 0.33])
    np.testing.assert_array_equal(ax.lines[1].get_ydata(), [1.0, 0.7])
    assert [ln.get_linestyle() for ln in ax.lines[:2]] == ["-", "--"]
    assert ax.lines[2].get_marker() == "s" and ax.lines[3].get_marker() == "o"    # fold, Hopf start points
    assert ax.get_xlabel() == "cg" and ax.get_ylabel() == "elevator"


def test_cycle_plot_draws_simulation_orbit_and_return_map():
    from pyjsb_highalpha.io.plots.bifurcation import plot_cycles

    pnl = {"label": "x", "t_sim": [0.0, 1.0, 2.0], "alpha_sim": [40.0, 60.0, 41.0], "t_cycle": [0.0, 1.0],
           "alpha_cycle": [40.5, 59.5], "map_k": [45.0, 45.1], "map_next": [45.1, 45.05], "fixed": 45.07}
    fig = plot_cycles([pnl, pnl])
    assert len(fig.axes) == 4
    a0, a1 = fig.axes[0], fig.axes[1]
    np.testing.assert_array_equal(a0.lines[0].get_ydata(), [40.0, 60.0, 41.0])       # simulation
    np.testing.assert_array_equal(a0.lines[1].get_ydata(), [40.5, 59.5])             # shooting orbit
    np.testing.assert_array_equal(a1.lines[0].get_xdata(), [45.0, 45.1])             # return map
    np.testing.assert_array_equal(a1.lines[0].get_ydata(), [45.1, 45.05])
    assert a1.lines[2].get_xdata()[0] == 45.07 == a1.lines[2].get_ydata()[0]        # the fixed point


@pytest.mark.slow
def test_closed_loop_figure_limiter_on_off_and_override(tmp_path, monkeypatch):
    """The "closed-loop" figure: aft-stick equilibria at the limiter's alpha with it on, full aft tail off.

    Limiter on: every equilibrium at stick <= -0.5 sits at ``fcs/limiter/alpha-limit-deg``.  Limiter off
    (g-command law only): the g command cannot be met in straight flight, the integrator sits on its
    anti-windup bound and the tail on its nose-up limit, so at full aft stick the equilibrium is that of
    the manual pitch override (direct full aft tail).  The plotted points are the computed ones.
    """
    from pyjsb_highalpha.apps import bifurcation_figures
    from pyjsb_highalpha.apps.bifurcation_figures import CLOSED_LOOP_VARIANTS
    from pyjsb_highalpha.apps.reproduce import run_figure

    monkeypatch.setattr(bifurcation_figures, "CLOSED_LOOP_STICKS", 3)
    out = run_figure("closed-loop", tmp_path)
    m = AircraftModel("f16ha", fcs="closed", hooks=None)
    lim = m.fdm["fcs/limiter/alpha-limit-deg"]
    tail_min = m.fdm["fcs/elevator/min-deg"]
    on = out.metrics["alpha_deg_full_aft[limiter on]"]
    off = out.metrics["alpha_deg_full_aft[limiter off]"]
    mpo = out.metrics["alpha_deg_full_aft[manual pitch override]"]
    assert on and all(abs(a - lim) < 1e-3 for a in on)
    assert off and all(abs(a - lim) > 5.0 for a in off)
    assert any(abs(a - b) < 1e-3 for a in off for b in mpo)
    import pandas as pd
    d_on = pd.read_csv(tmp_path / "closed-loop-limiter-on.csv")
    aft = d_on[d_on["stick"] <= -0.5]
    assert len(aft) >= 2 and np.allclose(aft["alpha_deg"], lim, atol=1e-3)
    d_off = pd.read_csv(tmp_path / "closed-loop-limiter-off.csv")
    assert np.allclose(d_off[d_off["stick"] == -1.0]["tail_deg"], tail_min, atol=1e-6)
    ax = out.figures[0].axes[0]
    pts = sorted(zip(np.concatenate([ln.get_xdata() for ln in ax.lines[:2]]),
                     np.concatenate([ln.get_ydata() for ln in ax.lines[:2]])))       # the limiter-on series
    assert np.allclose(np.array(pts), np.array(sorted(zip(d_on["stick"], d_on["alpha_deg"]))))
    assert list(CLOSED_LOOP_VARIANTS) == ["limiter on", "limiter off", "manual pitch override"]


# ------------------------------------------------------------------ bad input and empty results (issue 20)
def test_cli_refuses_an_out_of_range_setting_before_creating_anything(tmp_path, capsys):
    from pyjsb_highalpha.cli import main

    out = tmp_path / "b9"
    assert main(["bifurcation", "fig6", "--set", "inertia/xcg-frac-cbar=9", "--out", str(out)]) == 2
    err = capsys.readouterr().err
    assert err.startswith("pyjsb-highalpha bifurcation: error: --set inertia/xcg-frac-cbar=9: outside the valid "
                          "range [0, 1] (fraction of cbar; declared in aircraft/f16ha/Systems/f16ha-config.xml:")
    assert err.count("\n") == 1
    assert not out.exists()
    spec = {"model": {"settings": {"inertia/xcg-frac-cbar": 1.5}},
            "run": [{"kind": "equilibria", "name": "a", "parameter": "fcs/elevator-cmd-norm", "value": 0.0}]}
    with pytest.raises(InputError, match=r"settings inertia/xcg-frac-cbar=1.5: outside the valid range \[0, 1\]"):
        run_spec(spec, tmp_path / "py")
    assert not (tmp_path / "py").exists()


def test_cli_unknown_property_leaves_no_folder(tmp_path, capsys):
    from pyjsb_highalpha.cli import main

    out = tmp_path / "b5"
    assert main(["bifurcation", "fig6", "--set", "no/such=1", "--out", f"{out}/"]) == 2
    assert capsys.readouterr().err == ("pyjsb-highalpha bifurcation: error: --set no/such=1: property 'no/such' "
                                       "does not exist in model 'f16ha'\n")
    assert not out.exists()


def test_cli_binary_spec_is_one_line(tmp_path, capsys):
    from pyjsb_highalpha.cli import main

    binary = tmp_path / "ls"
    binary.write_bytes(b"\x7fELF\x02\x01\x01\x00" + bytes(range(128, 256)))
    assert main(["bifurcation", str(binary), "--out", str(tmp_path / "o")]) == 2
    err = capsys.readouterr().err
    assert err == f"pyjsb-highalpha bifurcation: error: {binary}: not a TOML text file (binary or not UTF-8: " \
                  f"byte 0x80 at offset 8)\n"
    assert not (tmp_path / "o").exists()


def test_a_run_that_finds_nothing_says_so_and_exits_non_zero(tmp_path, capsys):
    """An equilibrium search with nothing at its starts: no empty table or diagram, an error line, exit 2."""
    from pyjsb_highalpha.cli import main

    p = tmp_path / "none.toml"
    p.write_text('name = "none"\n[model]\naircraft = "f16ha"\n[[run]]\nkind = "equilibria"\nname = "eq"\n'
                 'parameter = "fcs/elevator-cmd-norm"\nvalue = 1.0\nalphas_deg = [89.0]\nomegas = [9.0]\n')
    out = tmp_path / "o"
    assert main(["bifurcation", str(p), "--out", str(out), "--quiet"]) == 2
    cap = capsys.readouterr()
    assert "eq: nothing found: no equilibrium found at fcs/elevator-cmd-norm = 1 from 1 start(s)" in cap.out
    assert cap.out.splitlines()[-1] == f"wrote 0 files to {out}"
    assert cap.err.startswith("pyjsb-highalpha bifurcation: error: 1 of 1 run found nothing: eq (no equilibrium")
    assert cap.err.count("\n") == 1
    assert list(out.iterdir()) == []
    res = run_spec(p, tmp_path / "py")
    assert res.empty_runs == ["eq"] and res.rows[0]["points"] == 0


def test_tables_carry_integer_columns_as_integers():
    """Issue 20: `branch 0.0`, `points 43.0` in the CSVs -- the tables hand the CSV writer int arrays."""
    from types import SimpleNamespace

    from pyjsb_highalpha.analysis.branches import ANALYSIS_COLUMNS
    from pyjsb_highalpha.apps.bifurcation import BifurcationOutput, branch_columns, parse_spec

    n = 3
    tab = {"param": np.linspace(0.0, 1.0, n), "V": np.ones(n), **{c: np.zeros(n) for c in ANALYSIS_COLUMNS},
           "stable": np.array([True, False, False]), "n_unstable": np.array([0, 1, 1]), "direction": -1,
           "status": "reached p_max", "f_calls": 12,
           "special_points": [{"kind": "fold", "param": 0.5, **{c: 0.0 for c in ANALYSIS_COLUMNS},
                               "omega_hopf": float("nan"), "note": ""}]}
    cols, sps, status = branch_columns([tab, tab], SimpleNamespace(state_names=("V",)), "fcs/elevator-cmd-norm")
    for c in ("branch", "direction", "n_unstable"):
        assert cols[c].dtype.kind == "i", c
    assert cols["stable"].dtype == bool and cols["fcs/elevator-cmd-norm"].dtype.kind == "f"
    assert sps["branch"].dtype.kind == "i" and sps["kind"].dtype == object
    assert [status[c].dtype.kind for c in ("branch", "direction", "points")] == ["i", "i", "i"]
    assert status["points"].tolist() == [3, 3] and status["status"].dtype == object
    spec = parse_spec({"run": [{"kind": "equilibria", "name": "a", "parameter": "fcs/elevator-cmd-norm",
                                "value": 0.0}]})
    out = BifurcationOutput(spec=spec, rows=[{"run": "a", "branch": 0, "points": 43, "status": "ok", "n_fold": 1,
                                              "n_hopf": 0, "n_branch": 0, "f_calls": 900, "wall_time_s": 1.5}])
    d = out.as_dict()
    assert [d[c].dtype.kind for c in ("branch", "points", "n_fold", "f_calls")] == ["i"] * 4
    assert d["wall_time_s"].dtype.kind == "f" and d["points"][0] == 43


def test_cycles_run_writes_one_amplitude_column_per_state(tmp_path, monkeypatch):
    """The cycles CSV of a `kind = "cycles"` run: typed columns, one amplitude per state (the 2-D amplitude
    column of before could not be written).  The continuation and the cycle branch are stand-ins: this
    checks the table, the numerics are tests/test_cycles.py's."""
    from types import SimpleNamespace

    from pyjsb_highalpha.analysis import cycles as cyc_mod
    from pyjsb_highalpha.apps import bifurcation as bif
    from pyjsb_highalpha.core.csvio import read_table

    model = SimpleNamespace(state_names=("V", "alpha"), rhs=lambda x, p: x)
    hopf = {"kind": "hopf", "param": 0.5, "x": np.array([300.0, 0.5]), "omega_hopf": 2.0}
    monkeypatch.setattr(bif, "_run_continuation", lambda *a, **k: [{"special_points": [hopf]}])
    seen = {}

    def fake_cycles(system, hp, span, **kw):
        seen.update(kw, p=hp.p, system=system)
        return cyc_mod.CycleBranch(p=np.array([0.5, 0.6]), period=np.array([3.0, 3.1]),
                                   amplitude=np.array([[1.0, 0.1], [2.0, 0.2]]), floquet=np.ones((2, 2)),
                                   stable=np.array([False, True]))

    monkeypatch.setattr(cyc_mod, "continue_cycles", fake_cycles)
    run = bif.RunSpec(kind="cycles", name="c", parameters=("fcs/elevator-cmd-norm",), span=(0.0, 1.0), start=0.5)
    res = bif.BifurcationOutput(spec=bif.parse_spec({"run": [{"kind": "cycles", "name": "c", "span": [0, 1],
                                                               "parameter": "fcs/elevator-cmd-norm"}]}))
    bif._run_cycles(model, run, tmp_path, "s-", None, res)
    assert seen["system"] is model and seen["parameter_name"] == "fcs/elevator-cmd-norm"
    assert seen["options"].max_points == 60 and seen["options"].step is None     # the spec's 300, capped
    t = read_table(tmp_path / "s-c-cycles.csv")
    assert t.header == ["cycle", "hopf_fcs/elevator-cmd-norm", "fcs/elevator-cmd-norm", "period_s", "amplitude_V",
                        "amplitude_alpha", "stable"]
    np.testing.assert_allclose(t.floats()[:, 4], [1.0, 2.0])
    assert [float(r[-1]) for r in t.rows] == [0.0, 1.0]                         # stable: False, True
