"""The paper's qualitative-analysis figures on f16ha (``reproduce fig6 fig11 fig12 deep-stall-cg``).

Each function is a figure of :mod:`pyjsb_highalpha.apps.reproduce` (kind ``function``, registered by
:data:`FIGURES`), called as ``func(ctx)`` with a :class:`~pyjsb_highalpha.apps.reproduce.FigureContext`;
it runs the analysis (the built-in specs of ``pyjsb_highalpha/apps/bifurcations/`` through
:func:`pyjsb_highalpha.apps.bifurcation.run_spec`), draws the diagram, writes the CSV tables and a caption
``<id>.md`` whose numbers are measured from this run, and returns a
:class:`~pyjsb_highalpha.apps.reproduce.FigureOutput` (``metrics`` holds the measured figures by name).

* :func:`fig6` -- equilibria and periodic orbits against the elevator command (the flat_spin aircraft):
  normal flight, the spin branches, folds and Hopf points, and the cycle branches (oscillatory spin,
  wing rock, roll coupling as the model has them) born at the Hopf points or through flown attractors;
* :func:`deep_stall_cg` -- equilibria at full nose-down tail against the cg;
* :func:`fig11` -- steady-spin balance curves in the alpha-Omega plane at the paper's three asymmetry
  levels in the flat_spin scenario's anti-spin configuration, the spin equilibria marked stable,
  aperiodically or oscillatorily unstable, and the spin equilibria continued in Cn0;
* :func:`fig12` -- the pitch-moment potential at full nose-down (and nose-up) tail with its wells and
  the energy of one rocking cycle.
"""
from __future__ import annotations

import math

import numpy as np

from pyjsb_highalpha.analysis.branches import find_all_equilibria, summarise_branches
from pyjsb_highalpha.analysis.cycles import continue_cycles
from pyjsb_highalpha.apps.reproduce import Figure, FigureContext, FigureOutput

__all__ = ["fig6", "cycle_regime", "CYCLE_REGIMES", "FIG6_CYCLE_POINTS", "FIG6_MAX_HOPF_PERIOD_S",
           "FIG6_FLIGHTS", "FIG6_SWEEP_STEP", "FIG6_SWEEP_POINTS", "deep_stall_cg", "fig11", "fig12",
           "FIG11_CN0", "oscillatory_regimes", "closed_loop",
           "CLOSED_LOOP_VARIANTS", "CLOSED_LOOP_STICKS"]

#: the three asymmetry levels of the paper's Fig. 11 (Goman, Khramtsovsky & Shapiro 2001): Cn0 = 0, 0.02, 0.035
FIG11_CN0 = (0.0, 0.02, 0.035)


def _tail_max(root=None) -> float:
    """Full nose-down tail deflection of f16ha, deg (read from its spec)."""
    from pyjsb_highalpha.aircraft import AircraftSpec

    return AircraftSpec.load("f16ha", root).surface("elevator").max_deg


def _fmt(v, f=".3g"):
    return "n/a" if v is None or (isinstance(v, float) and not math.isfinite(v)) else format(v, f)


def _describe(summary, pname, unit=""):
    st = "; ".join(f"{pname} {s['param_min']:.3f}..{s['param_max']:.3f}{unit}: alpha {s['alpha_min']:.1f}.."
                   f"{s['alpha_max']:.1f} deg, Omega {s['omega_min']:.0f}..{s['omega_max']:.0f} deg/s"
                   for s in summary["stable"]) or "none"
    hp = "; ".join(f"{pname} = {h['param']:.4f}{unit} (alpha {h['alpha_deg']:.1f} deg, Omega {h['omega_deg_s']:.0f} "
                   f"deg/s, period {_fmt(h.get('period_s'), '.2f')} s{', ' + h['note'] if h['note'] else ''})"
                   for h in summary["hopf"]) or "none"
    fd = ", ".join(f"{f['param']:.4f}{unit} (alpha {f['alpha_deg']:.1f})" for f in summary["folds"]) or "none"
    return st, hp, fd


def _branch_body(result, run_name):
    lines = ["| branch | direction | points | stopped |", "|---|---|---|---|"]
    for b, t in enumerate(result.branches.get(run_name, [])):
        lines.append(f"| {b} | {t['direction']:+d} | {len(t['param'])} | {t['status']} |")
    return "\n".join(lines) + "\n"


def _spec_branches(ctx, name, runs, image, **plot):
    """Run the built-in bifurcation spec ``name``, draw the branches of its ``runs`` into ``image``.

    Returns ``(tables, figure, summarise_branches(tables), the run's CSV files, its branch tables in
    markdown)``; ``plot``: keywords of :func:`~pyjsb_highalpha.io.plots.bifurcation.plot_branches`.
    """
    from pyjsb_highalpha.apps.bifurcation import run_spec
    from pyjsb_highalpha.io.plots.bifurcation import plot_branches

    res = run_spec(name, ctx.out_dir, root=ctx.root, prefix=f"{ctx.id}-")
    tabs = [t for run in runs for t in res.branches.get(run, [])]
    fig = plot_branches(tabs, image, **plot)
    return (tabs, fig, summarise_branches(tabs), [p for p in res.files if p.suffix == ".csv"],
            "\n".join(_branch_body(res, run) for run in runs))


#: periodic-orbit points per branch of Fig. 6 (each costs about 5-10 s of CPU on f16ha)
FIG6_CYCLE_POINTS = 8
#: Hopf points of Fig. 6 whose cycles are continued: period ``2 pi / omega`` at most this, s (the slower
#: crossings are the long-period lateral modes near folds, at table corners)
FIG6_MAX_HOPF_PERIOD_S = 10.0
#: where Fig. 6 flies from an unstable equilibrium to the attractor: (elevator command, alpha deg, spin rate
#: Omega deg/s of the equilibrium on the branches, alpha offset of the start deg; p is offset by 0.02 rad/s): the flat spin between the Hopf points that bound its
#: stable parts (-0.12) and beyond the last one (+0.8), the alpha-53 deg equilibrium past its Hopf point
#: (-0.84) and the right-rolling equilibrium at alpha 40 deg (-0.46)
FIG6_FLIGHTS = ((-0.12, 70.0, -90.0, 0.5), (0.8, 73.0, -93.0, 0.5), (-0.84, 52.9, 0.0, 0.5), (-0.46, 40.0, 42.0, 0.0))
#: elevator step and largest number of further flights of the sweeps from each flown orbit (each direction):
#: each flies 80 s from the previous attractor at the next elevator and shoots the orbit it settles on
FIG6_SWEEP_STEP = 0.05
FIG6_SWEEP_POINTS = 2
#: how Fig. 6 integrates its cycles: RK4 landing on the table corners, 60 steps per period, monodromy
#: by differences of the flow map (issue 22 item 3)
_FIG6_SHOOTING = {"method": "rk4", "steps": 60, "monodromy": "fd", "samples": 60}
#: the regimes :func:`cycle_regime` tells apart
CYCLE_REGIMES = ("oscillatory spin", "roll coupling", "wing rock", "pitch oscillation")


def cycle_regime(x_min, x_max, state_names=("V", "alpha", "beta", "p", "q", "r")) -> str:
    """The character of a periodic orbit of an aircraft, as the paper names the regimes of its Fig. 6.

    From the orbit's mid-range ``(min + max) / 2`` (its mean, for a near-harmonic orbit) and
    half-range of alpha, p, q and r, in this order:

    * ``"oscillatory spin"``: mean alpha above 35 deg and mean yaw rate ``|r|`` above 0.5 rad/s
      (the spin criterion of :class:`~pyjsb_highalpha.analysis.metrics.SpinCriterion`);
    * ``"roll coupling"``: mean roll rate ``|p|`` above 0.5 rad/s, or a roll-rate half-range above
      1 rad/s (fast rolling, not a spin by its yaw rate);
    * ``"wing rock"``: a lateral oscillation (roll-rate half-range at least the pitch-rate one) at
      moderate alpha, mean alpha 15-60 deg, with small mean p and r;
    * ``"pitch oscillation"``: the pitch rate dominates (a longitudinal, deep-stall-like cycle);
    * ``"other oscillation"``: anything else.

    Parameters
    ----------
    x_min, x_max : array_like
        Minimum and maximum of each state over the orbit (rad, rad/s as the model's states).
    state_names : sequence of str
        Names of the states (``"alpha"``, ``"p"``, ``"q"``, ``"r"`` among them).

    Returns
    -------
    str
        One of :data:`CYCLE_REGIMES` or ``"other oscillation"``.

    Examples
    --------
    >>> cycle_regime([0, 1.2, 0, -0.6, -0.02, -1.5], [0, 1.23, 0, -0.5, 0.02, -1.4])
    'oscillatory spin'
    >>> cycle_regime([0, 0.6, -0.1, -0.4, -0.05, -0.1], [0, 0.65, 0.1, 0.4, 0.05, 0.1])
    'wing rock'
    """
    lo, hi = np.asarray(x_min, float), np.asarray(x_max, float)
    k = {n: i for i, n in enumerate(state_names)}
    mid, half = (lo + hi) / 2.0, (hi - lo) / 2.0
    alpha = math.degrees(mid[k["alpha"]])
    p, r = mid[k["p"]], mid[k["r"]]
    if alpha > 35.0 and abs(r) > 0.5:
        return "oscillatory spin"
    if abs(p) > 0.5 or half[k["p"]] > 1.0:
        return "roll coupling"
    if half[k["p"]] >= half[k["q"]]:
        return "wing rock" if 15.0 <= alpha <= 60.0 and abs(r) <= 0.5 else "other oscillation"
    return "pitch oscillation"


def _hopf_clusters(tabs, max_period_s):
    """One Hopf point per cluster (within 0.01 of the elevator and 1 deg of alpha), period <= ``max_period_s``."""
    found = []
    for t in tabs:
        for sp in t["special_points"]:
            w = sp.get("omega_hopf")
            if sp["kind"] != "hopf" or not (w and math.isfinite(w) and w > 0) or 2 * math.pi / w > max_period_s:
                continue
            if not any(abs(sp["param"] - o["param"]) < 0.01 and abs(sp["alpha_deg"] - o["alpha_deg"]) < 1.0
                       for o in found):
                found.append(sp)
    return sorted(found, key=lambda sp: sp["param"])


def _cycle_table(cb, names, source, start, period0):
    """The plotting and CSV mapping of a CycleBranch (min/max of alpha deg, p, r rad/s; regime per orbit).

    Only proper orbits are kept: finite, of period above a quarter of ``period0`` (the Hopf or flown
    period) and of non-zero amplitude (a corrector that slid onto the equilibrium returns T = 0).
    None when no orbit is left.
    """
    k = {n: i for i, n in enumerate(names)}
    per = np.asarray(cb.period, float)
    amp = np.asarray(cb.amplitude, float).reshape(len(cb), len(names))
    ok = np.isfinite(per) & (per > 0.25 * period0) & (np.max(amp, axis=1) > 0.0) if len(cb) else \
        np.zeros(0, bool)
    if not ok.any():
        return None
    lo, hi = np.asarray(cb.x_min, float)[ok], np.asarray(cb.x_max, float)[ok]
    mu = np.asarray(cb.floquet)[ok]
    regimes = [cycle_regime(lo[i], hi[i], names) for i in range(len(lo))]
    regime = max(set(regimes), key=regimes.count)
    t = {"param": np.asarray(cb.p, float)[ok], "stable": np.asarray(cb.stable, bool)[ok], "regime": regime,
         "regimes": regimes, "period_s": per[ok], "source": source, "start": start,
         "alpha_deg_min": np.degrees(lo[:, k["alpha"]]), "alpha_deg_max": np.degrees(hi[:, k["alpha"]]),
         "alpha_amp_deg": np.degrees(amp[ok, k["alpha"]]), "x0": np.asarray(cb.x0, float)[ok],
         "residual_trivial": np.abs(mu[:, 0] - 1.0), "max_floquet": np.abs(mu[:, 1:]).max(axis=1),
         "status": cb.message, "special_points": [], "dropped": int(np.sum(~ok))}
    for q in ("p", "r"):
        t[f"{q}_rad_s_min"], t[f"{q}_rad_s_max"] = lo[:, k[q]], hi[:, k[q]]
        t[f"{q}_mid"] = (lo[:, k[q]] + hi[:, k[q]]) / 2.0
    kept = np.flatnonzero(ok)
    for sp in cb.special_points:
        if not ok[min(max(int(sp.index), 0), len(cb) - 1)]:
            continue
        i = int(np.searchsorted(kept, min(max(int(sp.index), 0), len(cb) - 1)))
        t["special_points"].append({"kind": sp.kind, "param": float(sp.p), "alpha_deg_max": t["alpha_deg_max"][i],
                                    "p_rad_s_max": t["p_rad_s_max"][i], "r_rad_s_max": t["r_rad_s_max"][i]})
    return t


def _fig6_cycles(ctx, model, settings, tabs, span):
    """Fig. 6's periodic-orbit branches: from its Hopf points and from the flown flat spins.

    ``settings``: the model's configuration (the flights' properties).  Returns ``(cycle tables, notes)``:
    one table per branch with at least one orbit, and one line per Hopf point or flight that gave none.
    """
    from pyjsb_highalpha.analysis.continuation import SpecialPoint
    from pyjsb_highalpha.analysis.continuation_options import ContinuationOptions
    names = list(model.state_names)
    opts = {"step": 0.1, "max_step": 0.4, "tol": 1e-7, "max_newton": 6}
    out, notes = [], []
    for sp in _hopf_clusters(tabs, FIG6_MAX_HOPF_PERIOD_S):
        hp = SpecialPoint.from_row(sp)
        cb = continue_cycles(model, hp, span, options=ContinuationOptions(max_points=FIG6_CYCLE_POINTS, **opts),
                             **_FIG6_SHOOTING)
        where = (f"Hopf point at elevator {hp.p:.4f} (alpha {sp['alpha_deg']:.1f} deg, Omega "
                 f"{sp['omega_deg_s']:.0f} deg/s, period {2 * math.pi / hp.omega:.2f} s)")
        t = _cycle_table(cb, names, "hopf", hp.p, 2 * math.pi / hp.omega)
        if t is not None:
            t.update(hopf_period_s=2 * math.pi / hp.omega, hopf_alpha_deg=float(sp["alpha_deg"]),
                     hopf_omega_deg_s=float(sp["omega_deg_s"]))
            out.append(t)
        else:
            notes.append(f"{where}: {cb.message if not len(cb) else 'only a degenerate orbit (period 0)'}")
        if ctx.echo:
            print(f"fig6: cycles from the {where}: {len(cb)} orbits ({cb.message})", file=ctx.echo, flush=True)
    for e0, a0, o0, da in FIG6_FLIGHTS:
        start = _equilibrium_near(tabs, names, e0, a0, o0)
        if start is None:
            notes.append(f"flight at elevator {e0:+g}: no unstable equilibrium near alpha {a0:g} deg, Omega "
                         f"{o0:g} deg/s")
            continue
        e, x = start
        x[names.index("alpha")] += math.radians(da)
        x[names.index("p")] += 0.02
        first = _flown_cycle(ctx, model, settings, x, e, 150.0)
        if first is None:
            notes.append(f"flight at elevator {e:+.3f} from alpha {a0:g} deg: no periodic attractor")
            continue
        for d in (+1, -1):
            flown = [first]
            while len(flown) <= FIG6_SWEEP_POINTS:
                p = flown[-1][0].p + d * FIG6_SWEEP_STEP
                if not span[0] - 1e-9 <= p <= span[1] + 1e-9:
                    break
                nxt = _flown_cycle(ctx, model, settings, flown[-1][0].x0, p, 80.0)
                if nxt is None:
                    break
                flown.append(nxt)
            if len(flown) == 1 and d < 0 and out and out[-1]["source"] == "flight" and out[-1]["start"] == e:
                continue                       # only the start orbit, already in the table going up
            t = _cycle_table(_branch_of([c for c, _ in flown], model), names, "flight", e, first[0].period)
            if t is None:
                continue
            t.update(period_sim_s=np.array([r["period_sim"] for _, r in flown]),
                     alpha_amp_sim_deg=np.array([float(r["amp_sim"][0]) for _, r in flown]), direction=d)
            out.append(t)
    return out, notes


def _equilibrium_near(tabs, names, param, alpha_deg, omega_deg_s):
    """``(parameter, state)`` of the unstable equilibrium-branch point nearest ``(param, alpha, Omega)``.

    Distance ``|dp| / 0.02 + |dalpha| / 3 deg + |dOmega| / 20 deg/s`` over the unstable points within
    0.02 of ``param``; None when there is none within 3 deg of alpha and 20 deg/s of Omega.
    """
    best, dist = None, math.inf
    for t in tabs:
        p, a = np.asarray(t["param"], float), np.asarray(t["alpha_deg"], float)
        o = np.asarray(t["omega_deg_s"], float)
        d = np.abs(p - param) / 0.02 + np.abs(a - alpha_deg) / 3.0 + np.abs(o - omega_deg_s) / 20.0
        d[(np.abs(p - param) >= 0.02) | (np.abs(a - alpha_deg) >= 3.0) | (np.abs(o - omega_deg_s) >= 20.0)
          | np.asarray(t["stable"], bool)] = math.inf
        i = int(np.argmin(d)) if d.size else 0
        if d.size and d[i] < dist:
            best, dist = (float(p[i]), np.array([t[n][i] for n in names], float)), float(d[i])
    return best

def _flown_cycle(ctx, model, settings, x, p, until):
    """The periodic attractor flown from ``x`` at elevator ``p`` (altitude held), and its shooting orbit.

    :func:`~pyjsb_highalpha.analysis.settling.simulated_cycle` for ``until`` s at dt = 1/240 s, its last
    40 s sectioned at q = 0 (when the shooting from the last state fails, 60 s more are flown from there
    and shot once more); ``(Cycle, simulation result)`` when the section's return times agree within
    1 % (a settled oscillation), alpha swings by more than 0.02 deg and the shooting converges, else None
    (the motion left the regime, or damped onto a stable equilibrium).
    """
    from pyjsb_highalpha.analysis.settling import simulated_cycle

    sim = simulated_cycle(model, x, p, {**settings, model.parameter_name: p}, until=until, dt=1 / 240,
                          window=40.0, steps=_FIG6_SHOOTING["steps"], root=ctx.root)
    if sim["cycle"] is None and "x_last" in sim:       # oscillating, but the shooting failed: settle 60 s more
        sim = simulated_cycle(model, sim["x_last"], p, {**settings, model.parameter_name: p}, until=60.0,
                              dt=1 / 240, window=40.0, steps=_FIG6_SHOOTING["steps"], root=ctx.root)
    rt = sim["section"].return_times() if len(sim["section"]) >= 3 else np.zeros(0)
    cy = sim["cycle"]
    ok = (cy is not None and rt.size >= 2 and np.ptp(rt) < 0.01 * np.mean(rt) and sim["amp_sim"][0] > 0.02)
    if ctx.echo:
        print(f"fig6: flown at elevator {p:+.3f}: " + (f"periodic attractor, period {cy.period:.3f} s (simulation "
                                                       f"{sim['period_sim']:.3f} s)" if ok else
                                                       f"no settled oscillation ({sim['error'] or 'not periodic'})"),
              file=ctx.echo, flush=True)
    return (cy, sim) if ok else None


def _branch_of(cycles, model):
    """A :class:`~pyjsb_highalpha.analysis.cycles.CycleBranch` of separately found orbits, in their order."""
    from pyjsb_highalpha.analysis.cycles import CycleBranch

    n = len(cycles[0].x0)
    return CycleBranch(p=np.array([c.p for c in cycles]), period=np.array([c.period for c in cycles]),
                       amplitude=np.array([c.amplitude for c in cycles]).reshape(-1, n),
                       floquet=np.array([c.floquet for c in cycles], dtype=complex).reshape(-1, n),
                       stable=np.array([c.stable for c in cycles], bool), status="completed",
                       message=f"{len(cycles)} flown orbits", x0=np.array([c.x0 for c in cycles]),
                       x_min=np.array([c.x_min for c in cycles]).reshape(-1, n),
                       x_max=np.array([c.x_max for c in cycles]).reshape(-1, n), state_names=list(model.state_names),
                       parameter_name=model.parameter_name or "p")

def _cycle_rows(cycles):
    """The CSV columns of Fig. 6's cycle branches (one row per orbit)."""
    cols = {k: [] for k in ("cycle", "source", "start", "regime", "elevator", "period_s", "alpha_min_deg",
                            "alpha_max_deg", "alpha_amp_deg", "p_min_rad_s", "p_max_rad_s", "p_mid_rad_s",
                            "r_min_rad_s", "r_max_rad_s", "r_mid_rad_s", "stable", "max_floquet_modulus",
                            "trivial_multiplier_error")}
    for j, t in enumerate(cycles):
        n = len(t["param"])
        for key, v in (("cycle", [j] * n), ("source", [t["source"]] * n), ("start", [t["start"]] * n),
                       ("regime", t["regimes"]), ("elevator", t["param"]), ("period_s", t["period_s"]),
                       ("alpha_min_deg", t["alpha_deg_min"]), ("alpha_max_deg", t["alpha_deg_max"]),
                       ("alpha_amp_deg", t["alpha_amp_deg"]), ("p_min_rad_s", t["p_rad_s_min"]),
                       ("p_max_rad_s", t["p_rad_s_max"]), ("p_mid_rad_s", t["p_mid"]),
                       ("r_min_rad_s", t["r_rad_s_min"]), ("r_max_rad_s", t["r_rad_s_max"]),
                       ("r_mid_rad_s", t["r_mid"]), ("stable", t["stable"]),
                       ("max_floquet_modulus", t["max_floquet"]), ("trivial_multiplier_error", t["residual_trivial"])):
            cols[key].extend(list(v))
    return {k: np.asarray(v, dtype=object if k in ("source", "regime") else None) for k, v in cols.items()}


def _describe_cycle(t):
    st = np.asarray(t["stable"], bool)
    stab = "stable" if st.all() else "unstable" if not st.any() else f"stable at {int(st.sum())} of {st.size} orbits"
    start = (f"born at the Hopf point elevator {t['start']:.4f} (period there {t['hopf_period_s']:.2f} s)"
             if t["source"] == "hopf" else
             f"flown {'up' if t['direction'] > 0 else 'down'} from elevator {t['start']:+.3f} in steps of "
             f"{FIG6_SWEEP_STEP:g} (simulated periods {np.min(t['period_sim_s']):.3f}..{np.max(t['period_sim_s']):.3f} s, "
             f"orbit/simulation period within {np.max(np.abs(t['period_s'] / t['period_sim_s'] - 1)) * 100:.2f} %)")
    sps = ", ".join(f"{sp['kind'].replace('_', ' ')} at {sp['param']:.4f}" for sp in t["special_points"])
    n = len(t["param"])
    return (f"{t['regime']} {start}: {n} orbit{'s' if n != 1 else ''} over elevator {np.min(t['param']):.4f}.."
            f"{np.max(t['param']):.4f}, period {np.min(t['period_s']):.3f}..{np.max(t['period_s']):.3f} s, "
            f"half peak-to-peak alpha {np.min(t['alpha_amp_deg']):.3f}..{np.max(t['alpha_amp_deg']):.3f} deg, "
            f"mean alpha {np.mean((t['alpha_deg_min'] + t['alpha_deg_max']) / 2):.1f} deg, mean p "
            f"{np.mean(t['p_mid']):+.2f}, r {np.mean(t['r_mid']):+.2f} rad/s; {stab}"
            f" (largest non-trivial |mu| {np.min(t['max_floquet']):.4f}..{np.max(t['max_floquet']):.4f})"
            + (f"; {sps}" if sps else ""))


def fig6(ctx: FigureContext) -> FigureOutput:
    """Fig. 6: equilibria and periodic orbits of the flat_spin aircraft against the elevator (spec ``fig6``).

    The equilibria of the built-in spec ``fig6`` (the flat_spin scenario's aircraft, inherited: cg 0.30,
    Su-27-like asymmetry at Cn0 = 0.07, lateral controls neutral, idle; 25,000 ft); the periodic orbits
    born at their Hopf points of period up to :data:`FIG6_MAX_HOPF_PERIOD_S`, continued in the elevator
    for :data:`FIG6_CYCLE_POINTS` orbits (:func:`~pyjsb_highalpha.analysis.cycles.continue_cycles`, RK4
    on the table corners, monodromy by flow-map differences), and the attractors flown (altitude held)
    from the unstable flat spin at :data:`FIG6_FLIGHTS` and from each flown attractor at the next
    elevator (:data:`FIG6_SWEEP_STEP`, up to :data:`FIG6_SWEEP_POINTS` each way), each shot to its
    periodic orbit (:func:`~pyjsb_highalpha.analysis.settling.simulated_cycle`); every orbit
    classified by :func:`cycle_regime` and drawn as its min and max of alpha, p and r, solid where stable.

    Parameters
    ----------
    ctx : pyjsb_highalpha.apps.reproduce.FigureContext
        Output folder, JSBSim root and echo stream (the caption is printed; the flights run in this process).

    Returns
    -------
    pyjsb_highalpha.apps.reproduce.FigureOutput
        The images, caption, CSV files, figures and measured metrics: ``n_branches``, ``stable``,
        ``hopf``, ``folds`` of the equilibria; ``cycles`` (one mapping per cycle branch: ``source``
        ``"hopf"`` or ``"flight"``, ``start`` (elevator), ``regime``, ``n``, ``param``, ``period_s``,
        ``alpha_amp_deg``, ``stable``, ``max_floquet``, ``trivial_error`` (the largest
        ``|mu_trivial - 1|``), ``special_points``); ``no_cycle`` (why a start gave none).
    """
    from pyjsb_highalpha.apps.bifurcation import load_spec, make_model
    from pyjsb_highalpha.core.csvio import write_csv
    from pyjsb_highalpha.io.plots.bifurcation import plot_regimes

    root = ctx.root
    spec = load_spec("fig6")
    runs = ("elevator-down", "elevator-neutral", "elevator-up", "elevator-normal")
    img = ctx.out_dir / f"{ctx.id}.png"
    img_eq = ctx.out_dir / f"{ctx.id}-equilibria.png"
    cfg = spec.model.configuration(root)
    xcg, cn0, shape = (cfg.get(k, math.nan) for k in ("inertia/xcg-frac-cbar", "aero/asymmetry/cn0",
                                                        "aero/asymmetry/shape"))
    xlabel = f"elevator command (+1 = full nose-down tail {_tail_max(root):+g} deg)"
    tabs, fig_eq, s, csvs, body = _spec_branches(ctx, "fig6", runs, img_eq, xlabel=xlabel,
                                                 title=f"f16ha, the {spec.model.scenario} aircraft (Cn0 {cn0:g}): "
                                                       f"equilibria")
    model = make_model(spec.model, spec.runs[0].parameters, root=root)
    cycles, no_cycle = _fig6_cycles(ctx, model, cfg, tabs, tuple(spec.runs[0].span))
    fig = plot_regimes(tabs, cycles, img, xlabel=xlabel, quantities=("alpha_deg", "p_rad_s", "r_rad_s"),
                       title=f"f16ha, the {spec.model.scenario} aircraft (Cn0 {cn0:g}): equilibria and cycles")
    if cycles:
        path = ctx.out_dir / f"{ctx.id}-cycles.csv"
        write_csv(path, _cycle_rows(cycles))
        csvs.append(path)
    st, hp, fd = _describe(s, "elevator")
    by_regime = {}
    for t in cycles:
        by_regime.setdefault(t["regime"], []).append(t)
    cyc_text = "; ".join(_describe_cycle(t) for t in cycles) or "none"
    missing = [r for r in ("wing rock", "roll coupling", "oscillatory spin") if r not in by_regime]
    caption = (
        f"Equilibria and periodic orbits of f16ha against the elevator command, in the configuration of the "
        f"aircraft that flies the {spec.model.scenario} scenario (inherited from scripts/{spec.model.scenario}.xml "
        f"before its pro-spin event: cg {xcg:g}, Su-27-like yaw asymmetry shape {shape:g} at Cn0 = {cn0:g}, rudder "
        f"and aileron neutral, idle; altitude frozen at {spec.model.h_ft:,.0f} ft; unsteady states in). Black: "
        f"{len(tabs)} equilibrium branches from starts at commands +1, 0, -0.5 and -0.2 (solid stable, dashed "
        f"unstable, squares folds, circles Hopf points); colour: the periodic-orbit branches, drawn as the minimum "
        f"and maximum of alpha, p and r over each orbit (solid stable, dashed unstable by the Floquet multipliers), "
        f"coloured by regime (oscillatory spin: mean alpha > 35 deg and |mean r| > 0.5 rad/s; roll coupling: "
        f"|mean p| > 0.5 rad/s; wing rock: a rolling oscillation at moderate alpha with small mean p and r). "
        f"The cycles are continued from the Hopf points of period up to {FIG6_MAX_HOPF_PERIOD_S:g} s "
        f"({FIG6_CYCLE_POINTS} orbits per branch, pseudo-arclength) and found through the attractors flown "
        f"(altitude held, dt 1/240 s, 150 s) from the unstable equilibria at elevator "
        f"{', '.join(f'{e:+g} (alpha {a:g} deg, Omega {o:+g} deg/s)' for e, a, o, _ in FIG6_FLIGHTS)} and from each flown attractor at the next "
        f"elevator {FIG6_SWEEP_STEP:g} on (80 s, up to {FIG6_SWEEP_POINTS} each way), every one shot to its "
        f"periodic orbit (RK4 landing on the table corners, 60 steps per period). Cycle branches: {cyc_text}. "
        + (f"No cycle: {'; '.join(no_cycle)}. " if no_cycle else "")
        + f"Stable equilibria: {st}. Hopf points: {hp}. Folds at elevator {fd}. "
        f"Where the paper differs: its Fig. 6 draws normal flight, roll coupling, wing rock and the oscillatory "
        f"spin; this model has {', '.join(sorted(by_regime)) or 'no periodic regime'} among its cycles"
        + (f" and no {' or '.join(missing)} branch" if missing else "")
        + " (docs/bifurcation.md: the regimes, and why a table-corner Hopf point often gives no cycle near it). "
          f"The equilibria alone: {img_eq.name}.")
    metrics = {"n_branches": len(tabs), "stable": s["stable"], "hopf": s["hopf"], "folds": s["folds"],
               "cycles": [{"source": t["source"], "start": t["start"], "regime": t["regime"], "n": len(t["param"]),
                           "param": [float(np.min(t["param"])), float(np.max(t["param"]))],
                           "period_s": [float(np.min(t["period_s"])), float(np.max(t["period_s"]))],
                           "alpha_amp_deg": [float(np.min(t["alpha_amp_deg"])), float(np.max(t["alpha_amp_deg"]))],
                           "stable": int(np.sum(t["stable"])), "max_floquet": [float(np.min(t["max_floquet"])),
                                                                                float(np.max(t["max_floquet"]))],
                           "trivial_error": float(np.max(t["residual_trivial"])),
                           "special_points": [(sp["kind"], sp["param"]) for sp in t["special_points"]]}
                          for t in cycles],
               "no_cycle": no_cycle}
    return ctx.finish([img, img_eq], caption, csv_files=csvs, figures=[fig, fig_eq], metrics=metrics,
                      details=body, echo=True)


def deep_stall_cg(ctx: FigureContext) -> FigureOutput:
    """Equilibria of f16ha at full nose-down tail against the cg (built-in spec ``deep_stall_cg``).

    Parameters
    ----------
    ctx : pyjsb_highalpha.apps.reproduce.FigureContext
        Output folder, JSBSim root and echo stream (the caption is printed; no simulation).

    Returns
    -------
    pyjsb_highalpha.apps.reproduce.FigureOutput
        The images, caption, CSV files, figures and measured metrics.
    """
    root = ctx.root
    img = ctx.out_dir / f"{ctx.id}.png"
    tabs, fig, s, csvs, body = _spec_branches(
        ctx, "deep_stall_cg", ("cg",), img, xlabel="cg, fraction of cbar",
        quantities=("alpha_deg", "omega_deg_s", "V_fps"),
        title=f"f16ha: equilibria at full nose-down tail ({_tail_max(root):+g} deg) against the cg")
    st, hp, fd = _describe(s, "cg")
    hi = [t for t in tabs if np.max(t["alpha_deg"]) > 45.0]
    caption = (f"Equilibria of f16ha at full nose-down tail ({_tail_max(root):+g} deg, idle, 25,000 ft, unsteady states in) "
               f"against the cg, {len(tabs)} branches from the equilibria found at cg 0.40 "
               f"({len(hi)} reach alpha > 45 deg). Stable segments: {st}. Hopf points: {hp}. Folds at cg "
               f"{fd}. Every high-alpha equilibrium turns slowly (Omega != 0): the trapped deep stall of the "
               f"deep_stall scenario is not a stable steady state where no stable segment is listed, but an "
               f"oscillatory motion about an unstable focus.")
    metrics = {"stable": s["stable"], "hopf": s["hopf"], "folds": s["folds"]}
    return ctx.finish([img], caption, csv_files=csvs, figures=[fig], metrics=metrics, details=body, echo=True)


def _branch_at(tabs, c, alpha_deg, omega_deg_s):
    """The branch point nearest to ``(alpha, Omega)`` at ``Cn0 = c`` (linear between the traced points).

    Returns ``(branch index, alpha difference deg, Omega difference deg/s)`` of the nearest crossing of
    ``c`` by any branch (scaled distance ``|dalpha| + |dOmega| / 2``), or ``(None, inf, inf)``.
    """
    best = (None, math.inf, math.inf)
    for j, t in enumerate(tabs):
        p = np.asarray(t["param"], float)
        for i in np.flatnonzero((p[:-1] - c) * (p[1:] - c) <= 0.0):
            w = 0.0 if p[i + 1] == p[i] else (c - p[i]) / (p[i + 1] - p[i])
            da = (1 - w) * t["alpha_deg"][i] + w * t["alpha_deg"][i + 1] - alpha_deg
            do = (1 - w) * t["omega_deg_s"][i] + w * t["omega_deg_s"][i + 1] - omega_deg_s
            if abs(da) + abs(do) / 2.0 < abs(best[1]) + abs(best[2]) / 2.0:
                best = (j, float(da), float(do))
    return best


def _distinct_branches(runs):
    """The branch tables of several runs, without those of a later run that repeat an earlier run's.

    ``runs``: one list of tables per run.  A table of a later run repeats one of an earlier run when its
    first point (its start) lies on it: within 0.05 deg of alpha and 0.1 deg/s of Omega at the same Cn0
    (the corrector's tolerance is far below); the two directions from one start are both kept.
    """
    kept = []
    for tabs in runs:
        earlier = list(kept)
        for t in tabs:
            j, da, do = _branch_at(earlier, float(t["param"][0]), float(t["alpha_deg"][0]),
                                   float(t["omega_deg_s"][0]))
            if j is None or abs(da) > 0.05 or abs(do) > 0.1:
                kept.append(t)
    return kept


def _crossings(tabs, c, names):
    """The states where the branch tables cross ``Cn0 = c`` (linear between the traced points)."""
    out = []
    for t in tabs:
        p = np.asarray(t["param"], float)
        X = np.column_stack([np.asarray(t[k], float) for k in names])
        for i in np.flatnonzero((p[:-1] - c) * (p[1:] - c) <= 0.0):
            w = 0.0 if p[i + 1] == p[i] else (c - p[i]) / (p[i + 1] - p[i])
            out.append((1 - w) * X[i] + w * X[i + 1])
    return out


def fig11(ctx: FigureContext) -> FigureOutput:
    """Fig. 11: spin balance curves at the paper's three asymmetry levels and the spin equilibria against Cn0.

    In the flat_spin scenario's anti-spin configuration, inherited through the built-in spec
    ``spin_cn0`` (asymmetry shape 1, cg 0.30, elevator command +1 = full nose-down tail, rudder -1,
    aileron +1, idle; 25,000 ft).  The balance curves
    (:func:`~pyjsb_highalpha.analysis.steady_spin.spin_balance`, hook states on their steady values)
    on alpha 20..88 deg by 2 x Omega -240..240 deg/s by 10 at the levels :data:`FIG11_CN0`; the spin
    equilibria of the full model at each level
    (:func:`~pyjsb_highalpha.analysis.steady_spin.spin_equilibria`) marked stable, aperiodically
    unstable or oscillatorily unstable from the eigenvalues of the full model's Jacobian; the spin
    equilibria continued in Cn0 0..0.15 (the spec's runs from Cn0 = 0.035 and 0), each marked
    equilibrium placed on its branch.

    Parameters
    ----------
    ctx : pyjsb_highalpha.apps.reproduce.FigureContext
        Output folder, JSBSim root and echo stream (the caption is printed; no simulation).

    Returns
    -------
    pyjsb_highalpha.apps.reproduce.FigureOutput
        The images, caption, CSV files, figures and measured metrics: ``levels`` (the Cn0 levels),
        ``equilibria`` (one mapping per spin equilibrium drawn: ``cn0``, alpha, Omega, ``stability``,
        ``max_re`` 1/s, ``leading_im`` rad/s, the residuals, ``x``, and ``branch``, ``branch_dalpha_deg``,
        ``branch_domega_deg_s``: the continuation branch through it and its distance), ``folds``,
        ``hopf``, ``stable`` (the stable segments of the continuation), ``left_spin_births``,
        ``stable_left``, ``n_branches``.
    """
    from pyjsb_highalpha.analysis.steady_spin import SPIN_STABILITY, spin_balance, spin_equilibria
    from pyjsb_highalpha.apps.bifurcation import load_spec, make_model, run_spec
    from pyjsb_highalpha.core.csvio import write_csv
    from pyjsb_highalpha.fdm.scripts import scenario_configuration
    from pyjsb_highalpha.io.plots.bifurcation import plot_balance_curves, plot_spin_continuation

    out_dir, root, cn0_levels = ctx.out_dir, ctx.root, FIG11_CN0
    a_grid = np.arange(20.0, 88.1, 2.0)
    o_grid = np.arange(-240.0, 240.1, 10.0)
    spec = load_spec("spin_cn0")                 # the flat_spin scenario's anti-spin configuration, Cn0 swept
    full = make_model(spec.model, ("aero/asymmetry/cn0",), root=root)
    fdm = full.fdm
    shape, xcg = float(fdm["aero/asymmetry/shape"]), float(fdm["inertia/xcg-frac-cbar"])
    cmds = {k: float(fdm[f"fcs/{k}-cmd-norm"]) for k in ("elevator", "rudder", "aileron")}
    config = (f"elevator {cmds['elevator']:+g}, rudder {cmds['rudder']:+g}, aileron {cmds['aileron']:+g}")
    tail = _tail_max(root)
    res = run_spec("spin_cn0", out_dir, root=root, prefix=f"{ctx.id}-")
    runs = [r.name for r in spec.runs]
    tabs = _distinct_branches([res.branches.get(run, []) for run in runs])
    csvs = [p for p in res.files if p.suffix == ".csv"]
    body = "\n".join(f"Run `{r.name}` (continued from Cn0 = {r.start:g}):\n\n" + _branch_body(res, r.name)
                     for r in spec.runs)
    flight_cn0 = float(scenario_configuration(spec.model.scenario, root, event=spec.model.event or None)
                       .get("aero/asymmetry/cn0", math.nan))
    panels, eq_rows = [], []
    for c in cn0_levels:
        bal = spin_balance(full, a_grid, o_grid, c)
        rows = spin_equilibria(full, c, alphas_deg=np.arange(30.0, 86.0, 5.0),
                               starts=_crossings(tabs, c, full.state_names))
        eq_rows += [{"cn0": c, **r} for r in rows]
        panels.append({"label": f"$C_{{n0}}$ = {c:g}", "alpha_deg": a_grid, "omega_deg_s": o_grid,
                       "pitch": bal["pitch"], "rollyaw": bal["rollyaw"],
                       "equilibria": {"alpha_deg": [r["alpha_deg"] for r in rows],
                                      "omega_deg_s": [r["omega_deg_s"] for r in rows],
                                      "stability": [r["stability"] for r in rows]}})
        A, O = np.meshgrid(a_grid, o_grid)
        path = out_dir / f"{ctx.id}-balance-cn0-{c:g}.csv"
        write_csv(path, {"alpha_deg": A.ravel(), "omega_deg_s": O.ravel(), "qdot_rad_s2": bal["pitch"].ravel(),
                         "rdot_rad_s2": bal["rollyaw"].ravel(), "V_fps": bal["V_fps"].ravel(),
                         "theta_deg": bal["theta_deg"].ravel(), "phi_deg": bal["phi_deg"].ravel(),
                         "beta_deg": bal["beta_deg"].ravel()})
        csvs.append(path)
    s = summarise_branches(tabs)
    for r in eq_rows:
        j, da, do = _branch_at(tabs, r["cn0"], r["alpha_deg"], r["omega_deg_s"])
        r.update(branch=j, branch_dalpha_deg=da, branch_domega_deg_s=do)
        r["x"] = [float(v) for v in r["x"]]
    cols = ("cn0", "alpha_deg", "omega_deg_s", "V_fps", "beta_deg", "phi_deg", "theta_deg", "stability", "max_re",
            "leading_im", "n_unstable", "label", "residual", "pitch_residual", "rollyaw_residual", "branch",
            "branch_dalpha_deg", "branch_domega_deg_s")
    if eq_rows:
        path = out_dir / f"{ctx.id}-spin-equilibria.csv"
        write_csv(path, {k: np.asarray([r[k] for r in eq_rows], dtype=object) for k in cols})
        csvs.append(path)

    img = out_dir / f"{ctx.id}.png"
    fig = plot_balance_curves(panels, img, title=f"f16ha steady spins, flat-spin anti-spin configuration ({config}): "
                                                 f"balance curves")
    img2 = out_dir / f"{ctx.id}-cn0.png"
    marks = {"param": [r["cn0"] for r in eq_rows], "alpha_deg": [r["alpha_deg"] for r in eq_rows],
             "omega_deg_s": [r["omega_deg_s"] for r in eq_rows], "stability": [r["stability"] for r in eq_rows]}
    fig2 = plot_spin_continuation(tabs, img2, levels=cn0_levels, marks=marks, xlabel="yaw asymmetry $C_{n0}$",
                                  title=f"f16ha spin equilibria against $C_{{n0}}$ ({config})",
                                  reference=None if not math.isfinite(flight_cn0) else
                                  (flight_cn0, f"the flight's $C_{{n0}}$ = {flight_cn0:g} ({spec.model.scenario})"))

    left = [t for t in tabs if np.min(t["omega_deg_s"]) < -20.0]
    births = sorted({round(f["param"], 4) for f in s["folds"] if f["omega_deg_s"] < -20.0
                     and f["alpha_deg"] > 55.0})
    stable_left = [x for x in s["stable"] if x["omega_max"] < -20.0]
    st, hp, fd = _describe(s, "Cn0")
    stable_text = "; ".join(f"Cn0 {x['param_min']:.3f}..{x['param_max']:.3f} (alpha {x['alpha_min']:.1f}.."
                            f"{x['alpha_max']:.1f} deg)" for x in stable_left) or "none"

    def _eq(r):
        return (f"alpha {r['alpha_deg']:.1f} deg, Omega {r['omega_deg_s']:+.0f} deg/s, {r['stability']} "
                f"(largest real part {r['max_re']:+.3f} 1/s)")

    per_level = "; ".join(f"Cn0 = {c:g}: " + (", ".join(_eq(r) for r in eq_rows if r["cn0"] == c)
                                               or "no spin equilibrium") for c in cn0_levels)
    counts = {k: sum(r["stability"] == k for r in eq_rows) for k in SPIN_STABILITY}
    worst = max((max(abs(r["pitch_residual"]), abs(r["rollyaw_residual"])) for r in eq_rows), default=0.0)
    off = max((max(abs(r["branch_dalpha_deg"]), abs(r["branch_domega_deg_s"]) / 2.0) for r in eq_rows), default=0.0)
    caption = (
        f"Steady spins of f16ha in the flat_spin scenario's anti-spin configuration (scripts/flat_spin.xml from its "
        f"event 'anti-spin', inherited through the spin_cn0 spec: asymmetry shape {shape:g} (Su-27-like), cg {xcg:g}, "
        f"{config} = full anti-spin commands for a left spin, tail {tail:+g} deg, idle; {full.h_ft:,.0f} ft, "
        f"unsteady states on their steady values), at the paper's asymmetry levels Cn0 = "
        f"{', '.join(f'{c:g}' for c in cn0_levels)}. First image: balance curves in the alpha-Omega plane (solid: "
        f"pitch-moment balance, qdot = 0; dashed: roll-yaw balance, rdot = 0; V, beta, bank and pitch attitude "
        f"solved from the forces and the rolling moment at each point) and the spin equilibria of the full model, "
        f"marked as in the paper's legend from the eigenvalues of the full model's Jacobian (filled circle: "
        f"stable; open square: aperiodically unstable, a positive real eigenvalue; open circle: oscillatorily "
        f"unstable, only a complex pair unstable): {per_level}. Every equilibrium lies on both curves (balance "
        f"residuals at most {worst:.1e} rad/s^2); {counts['stable']} stable, {counts['aperiodically unstable']} "
        f"aperiodically and {counts['oscillatorily unstable']} oscillatorily unstable. Second image: the spin "
        f"equilibria continued in Cn0 0..0.15 ({len(tabs)} branches from the equilibria at Cn0 = 0.035 and 0; solid "
        f"stable, dashed unstable, squares folds, circles Hopf points), the three levels dotted, the flight's "
        f"Cn0 = {flight_cn0:g} dash-dotted, and the levels' "
        f"equilibria marked on the branches (each within {off:.2g} deg of alpha of a branch point). Flat left "
        f"spins (alpha > 55 deg, Omega < -20 deg/s) are born at the fold(s) Cn0 = "
        f"{', '.join(f'{b:.4f}' for b in births) or 'none found'}; stable left-spin segments: {stable_text}. "
        f"Hopf points: {hp}. Folds at Cn0 {fd}. Where the paper differs: its Fig. 11 is computed for its own "
        f"aircraft's aerodynamics; f16ha is the NASA TP-1538 F-16 data with the project's post-stall terms "
        f"(rotary balance, unsteady channels, the asymmetry shape), so the levels at which the spins are born and "
        f"lose stability are this model's, not the paper's (docs/bifurcation.md).")
    metrics = {"levels": tuple(cn0_levels), "flight_cn0": flight_cn0, "equilibria": eq_rows, "left_spin_births": births,
               "stable_left": stable_left, "stable": s["stable"], "hopf": s["hopf"], "folds": s["folds"],
               "n_left_branches": len(left), "n_branches": len(tabs), "configuration": {"shape": shape, "xcg": xcg,
                                                                                      **cmds}}
    return ctx.finish([img, img2], caption, csv_files=csvs, figures=[fig, fig2], metrics=metrics, details=body,
                      echo=True)


def fig12(ctx: FigureContext) -> FigureOutput:
    """Fig. 12: the pitch-moment potential at full nose-down and nose-up tail, wells and rocking energy.

    At the deep-stall scenario's cg, 0.40 cbar.

    Parameters
    ----------
    ctx : pyjsb_highalpha.apps.reproduce.FigureContext
        Output folder, JSBSim root and echo stream (the caption is printed; no simulation).

    Returns
    -------
    pyjsb_highalpha.apps.reproduce.FigureOutput
        The images, caption, CSV files, figures and measured metrics.
    """
    from pyjsb_highalpha.analysis.potential import pitch_potential
    from pyjsb_highalpha.core.csvio import write_csv
    from pyjsb_highalpha.io.plots.bifurcation import plot_potential

    from pyjsb_highalpha.fdm.scripts import scenario_configuration

    out_dir = ctx.out_dir
    xcg = scenario_configuration("deep_stall", ctx.root)["inertia/xcg-frac-cbar"]     # the scenario's cg (0.40)
    pot = pitch_potential("f16ha", xcg=xcg, root=ctx.root)
    d0, d1 = pot["elevators_deg"]
    marks = []
    for w in pot["wells"][d0]:
        marks.append({"alpha_deg": w[0], "U": w[1], "kind": "well", "label": f"well {w[0]:.1f} deg"})
    for b in pot["barriers"][d0]:
        marks.append({"alpha_deg": b[0], "U": b[1], "kind": "barrier", "label": f"barrier {b[0]:.1f} deg"})
    note = (f"deep-stall well depth {_fmt(pot['depth'], '.4f')}; one rocking cycle pumps in "
            f"{_fmt(pot['rocking_energy'], '.4f')} (~{_fmt(pot['cycles'], '.2f')} cycles)")
    img = out_dir / f"{ctx.id}.png"
    fig = plot_potential(pot["alpha_deg"], {f"tail {d0:+g} deg (full nose-down)": pot["U"][d0],
                                            f"tail {d1:+g} deg (full nose-up)": pot["U"][d1]}, img, marks=marks,
                         note=note, title=f"f16ha pitch-moment potential, cg {xcg:g}")
    path = out_dir / f"{ctx.id}-potential.csv"
    write_csv(path, {"alpha_deg": pot["alpha_deg"], f"cm_tail_{d0:g}": pot["cm"][d0], f"U_tail_{d0:g}": pot["U"][d0],
                     f"cm_tail_{d1:g}": pot["cm"][d1], f"U_tail_{d1:g}": pot["U"][d1]})
    wells = ", ".join(f"{w[0]:.1f} deg" for w in pot["wells"][d0])
    u0 = pot["U"][d0]
    if u0.size > 1 and u0[1] > u0[0]:                 # U rising from the first alpha: a well at or below it
        edge = float(pot["alpha_deg"][0])
        wells = (f"{wells}, " if wells else "") + f"the normal-flight well at or below {edge:g} deg (U rises from there)"
        marks.append({"alpha_deg": edge, "U": float(u0[0]), "kind": "well", "label": f"normal well <= {edge:g} deg"})
    bars = ", ".join(f"{b[0]:.1f} deg" for b in pot["barriers"][d0])
    caption = (f"Pitch-moment potential U(alpha) = -integral of Cm dalpha (alpha in rad; static Cm at beta = 0, no "
               f"rates, flap on schedule, cg {xcg:g}) of f16ha at full nose-down tail ({d0:+g} deg) and full "
               f"nose-up tail ({d1:+g} deg). At full nose-down tail the wells (stable zeros of Cm) lie at "
               f"{wells or 'none'} and the barrier(s) at {bars or 'none'}: the deep-stall well at "
               f"{_fmt(pot['deep_well'][0] if pot['deep_well'] else None, '.1f')} deg is "
               f"{_fmt(pot['depth'], '.4f')} deep. Rocking the tail (nose-up while alpha grows, nose-down "
               f"while it falls) between the barrier and the well pumps in {_fmt(pot['rocking_energy'], '.4f')} "
               f"per cycle, so about {_fmt(pot['cycles'], '.2f')} cycles lift the motion over the barrier "
               f"(static estimate, damping and unsteady lags not counted).")
    metrics = {"wells_deg": [w[0] for w in pot["wells"][d0]], "barriers_deg": [b[0] for b in pot["barriers"][d0]],
               "depth": pot["depth"], "rocking_energy": pot["rocking_energy"], "cycles": pot["cycles"]}
    return ctx.finish([img], caption, csv_files=[path], figures=[fig], metrics=metrics, echo=True)


# ------------------------------------------------------------------ oscillatory deep stall and spin
def _cycle_panel(label, res):
    ps, cy = res["section"], res["cycle"]
    t0 = ps.times[-2] if len(ps) >= 2 else res["t"][0]
    per = res["period_sim"]
    w = (res["t"] >= t0) & (res["t"] <= t0 + 1.05 * per)
    pnl = {"label": label, "t_sim": res["t"][w] - t0, "alpha_sim": res["alpha"][w],
           "map_k": ps.return_map(0)[0], "map_next": ps.return_map(0)[1], "t_cycle": [], "alpha_cycle": [],
           "fixed": None}
    if cy is not None:
        orb = np.degrees(cy.orbit[:, 1])
        q = cy.orbit[:, 4]
        # shift the orbit so that it starts at its own q = 0 upward crossing (the section)
        up = np.flatnonzero((q[:-1] < 0.0) & (q[1:] >= 0.0))
        k = int(up[0]) if up.size else 0
        tt = np.concatenate([cy.t[k:] - cy.t[k], cy.t[1:k + 1] + cy.t[-1] - cy.t[k]])
        aa = np.concatenate([orb[k:], orb[1:k + 1]])
        fixed = float(orb[k])
        if up.size:                                   # alpha at the crossing, linear between the samples
            th = -q[k] / (q[k + 1] - q[k])
            fixed = float(orb[k] + th * (orb[k + 1] - orb[k]))
        pnl.update(t_cycle=tt, alpha_cycle=aa, fixed=fixed)
    return pnl


def oscillatory_regimes(ctx: FigureContext) -> FigureOutput:
    """The trapped deep stall and the flat spin under anti-spin controls as stable periodic orbits.

    Deep stall: cg 0.40, full nose-down tail, idle, 25,000 ft; the simulation leaves the unstable
    high-alpha focus and settles on a cycle.  Flat spin: ``scripts/flat_spin.xml`` (rocking
    inhibited) is flown to 50 s (the anti-spin phase) and its state continued at that altitude
    (held) with the same controls as direct surface commands.  Each: return map of the section
    ``q = 0`` and the shooting cycle (:func:`~pyjsb_highalpha.analysis.settling.simulated_cycle`).

    Parameters
    ----------
    ctx : pyjsb_highalpha.apps.reproduce.FigureContext
        Output folder, JSBSim root and echo stream (the caption is printed; the flights run in this process).

    Returns
    -------
    pyjsb_highalpha.apps.reproduce.FigureOutput
        The images, caption, CSV files, figures and measured metrics.
    """
    from pyjsb_highalpha import Simulation
    from pyjsb_highalpha.analysis.model import AircraftModel
    from pyjsb_highalpha.analysis.settling import simulated_cycle, simulation_state
    from pyjsb_highalpha.core.csvio import write_csv
    from pyjsb_highalpha.core.paths import resolve_root
    from pyjsb_highalpha.io.plots.bifurcation import plot_cycles

    out_dir, root = ctx.out_dir, ctx.root
    results = []
    # deep stall
    ds_set = {"fcs/elevator-cmd-norm": 1.0}
    m = AircraftModel("f16ha", settings=ds_set, parameters=("inertia/xcg-frac-cbar",), h_ft=25000.0, root=root)
    eqs = find_all_equilibria(m, 0.40, alphas_deg=(60.0, 65.0, 70.0), omegas=(-0.5, 0.0)).equilibria
    foci = [e for e in eqs if not e.stable and m.outputs(e.x)["alpha_deg"] > 45.0]
    if foci:
        x = foci[0].x.copy()
        x[1] += math.radians(0.2)
        results.append(("deep stall, cg 0.40, full nose-down tail, 25,000 ft",
                        simulated_cycle(m, x, 0.40, {**ds_set, "inertia/xcg-frac-cbar": 0.40}, until=100.0,
                                        dt=1 / 960, window=50.0, root=root)))
    # flat spin: the scripted anti-spin phase, continued at frozen altitude
    script = resolve_root(root) / "scripts" / "flat_spin.xml"
    sim = Simulation.from_script(script, root=root, settings={"systems/sprs/rocking-inhibit": 1.0})
    sim.run(until=50.0)
    f = sim.fdm
    from pyjsb_highalpha.aircraft import AircraftSpec

    ms_spec = AircraftSpec.load("f16ha", root)
    tail = float(f["fcs/elevator-pos-deg"])            # the scripted forward stick (full travel less the trim)
    el = ms_spec.surface("elevator")
    fs_set = {"inertia/xcg-frac-cbar": f["inertia/xcg-frac-cbar"], "aero/asymmetry/shape": f["aero/asymmetry/shape"],
              el.command: tail / el.max_deg if tail >= 0 else -tail / el.min_deg,
              "fcs/rudder-cmd-norm": f["fcs/rudder-cmd-norm"], "fcs/aileron-cmd-norm": f["fcs/aileron-cmd-norm"]}
    cn0 = float(f["aero/asymmetry/cn0"])
    ms = AircraftModel("f16ha", settings=fs_set, parameters=("aero/asymmetry/cn0",), h_ft=float(f["position/h-sl-ft"]),
                       root=root)
    x = simulation_state(sim)
    results.append((f"flat spin, anti-spin controls, Cn0 {cn0:g}, {ms.h_ft:,.0f} ft held",
                    simulated_cycle(ms, x, cn0, {**fs_set, "aero/asymmetry/cn0": cn0}, until=900.0, dt=1 / 240,
                                    window=60.0, steps=100, root=root)))
    img = out_dir / f"{ctx.id}.png"
    fig = plot_cycles([_cycle_panel(lab, r) for lab, r in results], img,
                      title="f16ha: oscillatory deep stall and oscillatory spin (simulation vs periodic orbit)")
    rows = {k: [] for k in ("regime", "period_sim_s", "period_cycle_s", "alpha_amp_sim_deg", "alpha_amp_cycle_deg",
                            "p_amp_sim", "p_amp_cycle", "q_amp_sim", "q_amp_cycle", "r_amp_sim", "r_amp_cycle",
                            "max_nontrivial_floquet", "stable")}
    parts, metrics = [], {}
    for lab, r in results:
        key = "deep_stall" if lab.startswith("deep") else "flat_spin"
        cy = r["cycle"]
        a_s = r["amp_sim"]
        if cy is None:
            parts.append(f"{lab}: no periodic orbit found ({r['error']}); section return times "
                         f"{np.round(r['section'].return_times(), 3).tolist()}")
            continue
        a_c = [math.degrees(cy.amplitude[1]), *cy.amplitude[3:6]]
        mu = float(np.max(np.abs(cy.floquet[1:])))
        vals = [lab, r["period_sim"], cy.period, a_s[0], a_c[0], a_s[1], a_c[1], a_s[2], a_c[2], a_s[3], a_c[3], mu,
                bool(cy.stable)]
        for k, v in zip(rows, vals):
            rows[k].append(v)
        metrics[key] = {"period_sim": r["period_sim"], "period": cy.period, "amp_sim": a_s.tolist(), "amp": a_c,
                        "floquet_max": mu, "stable": bool(cy.stable)}
        parts.append(f"{lab}: periodic orbit of period {cy.period:.3f} s (simulation {r['period_sim']:.3f} s), "
                     f"half peak-to-peak alpha {a_c[0]:.2f} deg (simulation {a_s[0]:.2f}), p {a_c[1]:.3f}, "
                     f"q {a_c[2]:.3f}, r {a_c[3]:.3f} rad/s (simulation {a_s[1]:.3f}, {a_s[2]:.3f}, "
                     f"{a_s[3]:.3f}); {'stable' if cy.stable else 'unstable'}, largest non-trivial Floquet "
                     f"multiplier |mu| = {mu:.3f}")
    csv = out_dir / f"{ctx.id}.csv"
    write_csv(csv, {k: np.asarray(v, dtype=object) for k, v in rows.items()})
    caption = ("The sustained oscillatory regimes of the flights are stable periodic orbits of the model around "
               "unstable equilibria (left: alpha over one period, simulation solid, shooting orbit dashed; right: "
               "return map of alpha at the section q = 0, the orbit's fixed point circled). " + "; ".join(parts)
               + ". Altitude held in both simulations (the reduced system of the analysis).")
    return ctx.finish([img], caption, csv_files=[csv], figures=[fig], metrics=metrics, echo=True)


# ------------------------------------------------------------------ closed-loop assessment (item 6)
#: the FCS variants of the closed-loop diagram: label -> settings (``None``: the limiter's upper bound)
CLOSED_LOOP_VARIANTS = {"limiter on": {}, "limiter off": {"fcs/limiter/alpha-limit-deg": None},
                        "manual pitch override": {"fcs/pitch-override": 1.0}}
#: stick values of the closed-loop diagram, from -1 (full aft) to 0
CLOSED_LOOP_STICKS = 21


def closed_loop(ctx: FigureContext) -> FigureOutput:
    """Closed-loop assessment: straight-flight equilibria against the stick, limiter on, off and bypassed.

    Reads the built-in spec ``closed_loop`` (model and start alphas), builds one ``fcs="closed"``
    model per :data:`CLOSED_LOOP_VARIANTS` (the pitch integrator an explicit state) and solves the
    equilibria at :data:`CLOSED_LOOP_STICKS` stick values from -1 (full aft) to 0
    (:func:`~pyjsb_highalpha.analysis.closed_loop.closed_loop_equilibria`).

    Parameters
    ----------
    ctx : pyjsb_highalpha.apps.reproduce.FigureContext
        Output folder, JSBSim root and echo stream (the caption is printed; no simulation).

    Returns
    -------
    pyjsb_highalpha.apps.reproduce.FigureOutput
        The images, caption, CSV files, figures and measured metrics.
    """
    from pyjsb_highalpha.analysis.model import AircraftModel
    from pyjsb_highalpha.analysis.closed_loop import closed_loop_equilibria
    from pyjsb_highalpha.apps.bifurcation import load_spec
    from pyjsb_highalpha.core.csvio import write_csv
    from pyjsb_highalpha.fdm.declarations import Declarations
    from pyjsb_highalpha.io.plots.bifurcation import plot_closed_loop

    out_dir, root = ctx.out_dir, ctx.root
    bs = load_spec("closed_loop")
    run = bs.runs[0]
    sticks = np.linspace(-1.0, 0.0, int(CLOSED_LOOP_STICKS))
    hooks = None if bs.model.hooks == "none" else bs.model.hooks
    res, csvs = {}, []
    declared = Declarations.for_aircraft(bs.model.aircraft, root)
    for label, settings in CLOSED_LOOP_VARIANTS.items():
        st = dict(bs.model.settings)
        for k, v in settings.items():
            st[k] = declared.find(k).bounds[1] if v is None else v      # None: the declared maximum (off)
        m = AircraftModel(bs.model.aircraft, fcs=bs.model.fcs, hooks=hooks, settings=st, h_ft=bs.model.h_ft,
                          parameters=run.parameters, root=root)
        res[label] = d = closed_loop_equilibria(m, sticks, run.alphas_deg)
        path = out_dir / f"{ctx.id}-{label.replace(' ', '-')}.csv"
        write_csv(path, d)
        csvs.append(path)
    img = out_dir / f"{ctx.id}.png"
    fig = plot_closed_loop(res, img, title=bs.title or "closed-loop equilibria")
    lim = res["limiter on"]
    aft = lim["stick"] <= -0.5
    metrics = {}
    for label, d in res.items():
        w = d["stick"] == -1.0
        metrics[f"alpha_deg_full_aft[{label}]"] = [round(float(a), 4) for a in d["alpha_deg"][w]]
    caption = (f"Wings-level straight-flight equilibria of {bs.model.aircraft} at {bs.model.h_ft:g} ft with the "
               f"FCS in the loop (fcs=\"closed\": the pitch integrator an explicit state, docs/bifurcation.md) "
               f"against the pilot's pitch stick; filled markers stable, open unstable (longitudinal "
               f"eigenvalues). With the AoA limiter on, every aft-stick equilibrium sits at alpha "
               f"{_fmt(float(np.min(lim['alpha_deg'][aft])) if np.any(aft) else None, '.4f')}.."
               f"{_fmt(float(np.max(lim['alpha_deg'][aft])) if np.any(aft) else None, '.4f')} deg (stick <= -0.5), "
               f"the limiter's alpha; with it off (g-command law only) the g command exceeds what straight flight "
               f"gives, the integrator winds to the tail limit and the equilibria are those of full aft tail; "
               f"the manual pitch override gives the direct (open-loop) equilibria. Full aft stick: "
               + "; ".join(f"{k} alpha {', '.join(f'{a:.2f}' for a in v) or 'none'} deg"
                           for k, v in ((k[len('alpha_deg_full_aft['):-1], v) for k, v in metrics.items())) + ".")
    return ctx.finish([img], caption, csv_files=csvs, figures=[fig], metrics=metrics, echo=True)


#: this module's figures, in registry order (:func:`pyjsb_highalpha.apps.reproduce.figures`)
FIGURES = (
    Figure("closed-loop", "Closed-loop equilibria against the stick, limiter on and off", "function", closed_loop,
           specs=("closed_loop",)),
    Figure("fig6", "Equilibria and periodic orbits of f16ha against the elevator (Fig. 6)", "function", fig6,
           specs=("fig6",), scenario="flat_spin"),
    Figure("fig11", "Steady-spin balance curves and spin equilibria against Cn0 (Fig. 11)", "function", fig11,
           specs=("spin_cn0",), scenario="flat_spin"),
    Figure("fig12", "Pitch-moment potential at full nose-down tail (Fig. 12)", "function", fig12,
           scenario="deep_stall"),
    Figure("deep-stall-cg", "Deep-stall equilibria at full nose-down tail against the cg", "function",
           deep_stall_cg, specs=("deep_stall_cg",), scenario="deep_stall"),
    Figure("osc-regimes", "Oscillatory deep stall and oscillatory spin as stable periodic orbits", "function",
           oscillatory_regimes),
)
