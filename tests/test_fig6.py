"""Fig. 6 with its periodic-orbit branches (issue 22, item 4).

The spec ``fig6`` speaks about the aircraft of the flat_spin scenario and inherits its configuration;
the cycle branches of the figure are periodic orbits of that model (the flow over one period returns
to the start, integrated here by scipy, not by the shooting under test), a branch born at a Hopf
point starts there with zero amplitude and the Hopf frequency, its stability marks are those of its
Floquet multipliers, and a stable orbit is reached by a simulation started on it.
"""
from __future__ import annotations

import math

import numpy as np
import pytest

from pyjsb_highalpha.analysis.branches import branch_tables, find_all_equilibria, trace_branches
from pyjsb_highalpha.analysis.continuation import SpecialPoint
from pyjsb_highalpha.analysis.continuation_options import ContinuationOptions
from pyjsb_highalpha.analysis.cycles import continue_cycles
from pyjsb_highalpha.apps.bifurcation import load_spec, make_model
from pyjsb_highalpha.apps.bifurcation_figures import CYCLE_REGIMES, cycle_regime

NAMES = ("V", "alpha", "beta", "p", "q", "r")


def _orbit(alpha_deg, p, q, r, d_alpha_deg=0.0, dp=0.0, dq=0.0, dr=0.0):
    mid = np.array([250.0, math.radians(alpha_deg), 0.0, p, q, r])
    half = np.array([1.0, math.radians(d_alpha_deg), 0.01, dp, dq, dr])
    return mid - half, mid + half


@pytest.mark.parametrize("orbit, want", [
    (_orbit(70.0, -0.53, 0.0, -1.46, 0.6, 0.02, 0.02, 0.007), "oscillatory spin"),   # the flown flat spin
    (_orbit(30.0, 0.0, 0.0, 0.05, 1.0, 0.4, 0.05, 0.1), "wing rock"),                 # rolling, small means
    (_orbit(25.0, 0.9, 0.1, 0.2, 2.0, 0.3, 0.1, 0.1), "roll coupling"),               # fast mean roll
    (_orbit(20.0, 0.0, 0.0, 0.0, 1.0, 1.5, 0.3, 0.1), "roll coupling"),               # roll swings > 1 rad/s
    (_orbit(60.0, 0.0, 0.0, 0.0, 15.0, 0.02, 0.5, 0.02), "pitch oscillation"),        # deep-stall-like
    (_orbit(75.0, 0.0, 0.0, 0.1, 1.0, 0.3, 0.1, 0.1), "other oscillation"),           # rolling at 75 deg, no spin
])
def test_cycle_regime_names_the_papers_regimes(orbit, want):
    assert cycle_regime(*orbit, NAMES) == want
    assert want in CYCLE_REGIMES or want == "other oscillation"


def test_fig6_spec_inherits_the_flat_spin_aircraft():
    """The spec names its scenario and takes the flight's asymmetry, cg and (neutral) lateral controls from
    scripts/flat_spin.xml; the figure is registered with that scenario (the old spec, without it, had the
    symmetric aircraft: Cn0 = 0)."""
    from pyjsb_highalpha.apps.reproduce import figures
    from pyjsb_highalpha.fdm.scripts import scenario_configuration, scenario_differences

    spec = load_spec("fig6")
    assert spec.model.scenario == "flat_spin" and not spec.model.event
    cfg = spec.model.configuration()
    flight = scenario_configuration("flat_spin")
    for k in ("aero/asymmetry/cn0", "aero/asymmetry/shape", "inertia/xcg-frac-cbar"):
        assert cfg[k] == flight[k]
    assert cfg["aero/asymmetry/cn0"] == 0.07 and cfg["aero/asymmetry/shape"] == 1.0
    assert scenario_differences(cfg, "flat_spin", swept={"fcs/elevator-cmd-norm"}) == []
    assert {r.parameters[0] for r in spec.runs} == {"fcs/elevator-cmd-norm"}
    assert figures()["fig6"].specs == ("fig6",) and figures()["fig6"].scenario == "flat_spin"


def test_plot_regimes_draws_cycles_solid_where_stable_in_their_regime_colour():
    from pyjsb_highalpha.io.plots.bifurcation import REGIME_COLORS, plot_regimes

    eq = [{"param": np.array([0.0, 0.5, 1.0]), "alpha_deg": np.array([60.0, 65.0, 70.0]),
           "p_rad_s": np.zeros(3), "stable": np.array([True, False, False]),
           "special_points": [{"kind": "hopf", "param": 0.5, "alpha_deg": 65.0, "p_rad_s": 0.0}]}]
    cy = [{"param": np.array([0.5, 0.6, 0.7]), "stable": np.array([False, True, True]), "regime": "oscillatory spin",
           "alpha_deg_min": np.array([65.0, 64.0, 63.0]), "alpha_deg_max": np.array([65.0, 66.0, 67.0]),
           "special_points": [{"kind": "fold_cycle", "param": 0.6, "alpha_deg_max": 66.0}]}]
    fig = plot_regimes(eq, cy, quantities=("alpha_deg", "p_rad_s"))
    lines = [ln for ln in fig.axes[0].lines if ln.get_label().startswith("oscillatory spin 0")]
    assert len(lines) == 4                                          # (min, max) x (unstable run, stable run)
    for ln in lines:
        assert ln.get_color() == REGIME_COLORS["oscillatory spin"]
        x = list(ln.get_xdata())
        assert ln.get_linestyle() == ("-" if x == [0.6, 0.7] else "--") and x in ([0.5, 0.6], [0.6, 0.7])
    assert not [ln for ln in fig.axes[1].lines if ln.get_label().startswith("oscillatory")]   # no p columns
    texts = [t.get_text() for t in fig.legends[0].get_texts()]
    assert "oscillatory spin (cycle min, max)" in texts and "fold of cycles" in texts and "Hopf point" in texts


def _residual(model, x0, T, p):
    """max |phi(x0, T) - x0| / scale, the flow integrated by scipy (adaptive, tight)."""
    from scipy.integrate import solve_ivp

    sol = solve_ivp(lambda t, x: model.f(x, p), (0.0, T), np.asarray(x0, float), rtol=1e-9, atol=1e-11,
                    method="DOP853")
    return float(np.max(np.abs(sol.y[:, -1] - x0) / np.asarray(model.scale, float)))


@pytest.fixture(scope="module")
def flat_spin_hopf():
    """The model of spec fig6 and the Hopf point where the flat spin (alpha ~70 deg) loses its stability
    near elevator 0 (continued over elevator -0.03..0.05 from the stable spin at 0.04)."""
    model = make_model(load_spec("fig6").model, ("fcs/elevator-cmd-norm",))
    eqs = find_all_equilibria(model, 0.04, alphas_deg=(70.0,), omegas=(-1.6,)).equilibria
    spin = [e for e in eqs if e.stable and model.outputs(e.x)["alpha_deg"] > 65.0]
    assert spin, "no stable flat spin at elevator 0.04"
    tabs = branch_tables(model, trace_branches(model, 0.04, (-0.03, 0.05), [spin[0].x],
                                               options=ContinuationOptions(max_points=80)))
    hs = [sp for t in tabs for sp in t["special_points"] if sp["kind"] == "hopf"]
    assert hs, "no Hopf point on the flat spin near elevator 0"
    h = min(hs, key=lambda sp: abs(sp["param"]))
    return model, SpecialPoint.from_row(h)


@pytest.mark.slow
def test_cycles_born_at_the_flat_spin_hopf_point(flat_spin_hopf):
    """The figure's shooting (RK4 on the table corners, 60 steps per period, flow-map monodromy) from the
    Hopf point: the first orbit is at the Hopf point (elevator within 1e-3, amplitude below 0.5 deg of
    alpha) with the Hopf period 2 pi / omega (1 %); every orbit is periodic (the flow, integrated by
    scipy, returns within 1e-4 of the state scales); the trivial multiplier is within 1e-3 of 1; the
    stability mark is that of the multipliers; the regime is an oscillatory spin."""
    from pyjsb_highalpha.apps.bifurcation_figures import _FIG6_SHOOTING

    model, hp = flat_spin_hopf
    cb = continue_cycles(model, hp, (-1.0, 1.0), options=ContinuationOptions(max_points=3, step=0.1, max_step=0.4,
                                                                              tol=1e-7, max_newton=6),
                         **_FIG6_SHOOTING)
    assert len(cb) == 3, cb.message
    assert abs(cb.p[0] - hp.p) < 1e-3
    assert math.degrees(cb.amplitude[0, 1]) < 0.5 and cb.amplitude[0, 1] > 0.0
    assert cb.period[0] == pytest.approx(2 * math.pi / hp.omega, rel=0.01)
    assert np.all(np.abs(cb.floquet[:, 0] - 1.0) < 1e-3)
    np.testing.assert_array_equal(cb.stable, np.all(np.abs(cb.floquet[:, 1:]) < 1.0, axis=1))
    for i in (0, len(cb) - 1):
        assert _residual(model, cb.x0[i], cb.period[i], cb.p[i]) < 1e-4
        assert cycle_regime(cb.x_min[i], cb.x_max[i], model.state_names) == "oscillatory spin"


@pytest.mark.slow
def test_the_flown_oscillatory_spin_is_a_stable_orbit_reached_by_a_simulation_started_on_it():
    """Fig. 6's flight at elevator FIG6_FLIGHTS[0][0]: the flat spin left from its unstable equilibrium
    settles on a periodic attractor; the shooting orbit through it is stable (multipliers inside the unit
    circle, trivial one within 1e-3 of 1), periodic, with the simulation's period (1 %), and a second
    simulation started on the orbit stays on it (alpha within 0.1 deg of the orbit's range, same period)."""
    from pyjsb_highalpha.analysis.settling import simulated_cycle
    from pyjsb_highalpha.apps.bifurcation_figures import FIG6_FLIGHTS

    spec = load_spec("fig6")
    model = make_model(spec.model, ("fcs/elevator-cmd-norm",))
    e = FIG6_FLIGHTS[0][0]
    eqs = find_all_equilibria(model, e, alphas_deg=(65.0, 70.0, 75.0), omegas=(-1.6,)).equilibria
    spins = [q for q in eqs if model.outputs(q.x)["alpha_deg"] > 55.0]
    assert spins and not any(q.stable for q in spins)            # the flat spin is unstable there
    x = max(spins, key=lambda q: model.outputs(q.x)["alpha_deg"]).x.copy()      # as the figure flies it
    x[1] += math.radians(0.5)
    settings = {**spec.model.configuration(), "fcs/elevator-cmd-norm": e}
    sim = simulated_cycle(model, x, e, settings, until=150.0, dt=1 / 240, window=40.0, steps=60)
    cy = sim["cycle"]
    assert cy is not None, sim["error"]
    assert cy.stable and np.all(np.abs(cy.floquet[1:]) < 1.0) and abs(cy.floquet[0] - 1.0) < 1e-3
    assert cy.period == pytest.approx(sim["period_sim"], rel=0.01)
    assert _residual(model, cy.x0, cy.period, e) < 1e-4
    assert cycle_regime(cy.x_min, cy.x_max, model.state_names) == "oscillatory spin"
    again = simulated_cycle(model, cy.x0, e, settings, until=30.0, dt=1 / 240, window=25.0, steps=60)
    a_lo, a_hi = math.degrees(cy.x_min[1]), math.degrees(cy.x_max[1])
    a = again["alpha"]
    assert np.min(a) > a_lo - 0.1 and np.max(a) < a_hi + 0.1
    assert again["period_sim"] == pytest.approx(cy.period, rel=0.01)
