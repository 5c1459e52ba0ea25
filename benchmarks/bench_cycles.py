#!/usr/bin/env python3
"""Periodic orbits of f16ha at AUTO's standard (issue 22, item 3): trivial Floquet multiplier and branch cost.

    python benchmarks/bench_cycles.py [--points 50] [--steps 100] [--skip-orbits]

The method: single shooting on the fixed-step RK4 flow map whose steps land on every table corner
(:func:`pyjsb_highalpha.analysis.cycles.find_cycle`, ``method="rk4"``, ``corners="auto"``), the
monodromy from the variational equations along that orbit (``monodromy="magnus"``: fourth-order Magnus
at the Gauss points of each sub-step), the branch by pseudo-arclength continuation with a Broyden
corrector (:func:`~pyjsb_highalpha.analysis.cycles.continue_cycles`, ``monodromy="magnus"``; ``--monodromy
fd`` for the flow-map differences).  Printed, each against its target:

* the branch of cycles born at the Hopf point that ends the stable slow spin (cg ~0.268, full nose-down
  tail, 25,000 ft), continued in the cg for ``--points`` points: CPU time (process time, the target
  120 s: the machine is shared) and wall-clock time, calls of f, and the largest ``|mu_trivial - 1|``
  along it (target 1e-3);
* ``--fly`` points of that branch (the largest-amplitude ones, spread along it) flown by JSBSim from the
  orbit's point for three periods (:func:`~pyjsb_highalpha.analysis.settling.flown_cycle`): period and
  alpha amplitude against the orbit (target 1 %);
* the deep-stall orbit (cg 0.40) and the oscillatory flat spin (anti-spin controls, Cn0 0.07) found
  from their simulated attractors (:func:`~pyjsb_highalpha.analysis.settling.simulated_cycle`): the
  trivial multiplier's error, calls of f and time per cycle, period and alpha amplitude against the
  simulation (target 1 %).

The machine's load average is printed: the wall-clock figures are the shared machine's.
"""
from __future__ import annotations

import argparse
import math
import os
import sys
import time

TARGET_BRANCH_S = 120.0
TARGET_TRIVIAL = 1e-3
TARGET_SIM_REL = 0.01


def _met(ok) -> str:
    return "met" if ok else "NOT met"


def hopf_branch(points: int, steps: int, monodromy: str = "magnus") -> tuple:
    """The slow-spin Hopf point and the cycle branch from it: (branch, wall s, cpu s, calls, model)."""
    from pyjsb_highalpha.analysis.branches import branch_tables, find_all_equilibria, trace_branches
    from pyjsb_highalpha.analysis.continuation import SpecialPoint
    from pyjsb_highalpha.analysis.continuation_options import ContinuationOptions
    from pyjsb_highalpha.analysis.cycles import continue_cycles
    from pyjsb_highalpha.analysis.model import AircraftModel

    m = AircraftModel("f16ha", settings={"fcs/elevator-cmd-norm": 1.0}, parameters=("inertia/xcg-frac-cbar",),
                      h_ft=25000.0)
    st = [e for e in find_all_equilibria(m, 0.285, alphas_deg=(55.0, 60.0), omegas=(-1.0,)).equilibria if e.stable]
    tabs = branch_tables(m, trace_branches(m, 0.285, (0.24, 0.285), [st[0].x],
                                           options=ContinuationOptions(max_points=150)))
    h = max((sp for t in tabs for sp in t["special_points"] if sp["kind"] == "hopf"), key=lambda sp: sp["param"])
    hp = SpecialPoint.from_row(h)
    c0 = m.n_calls
    w0, p0 = time.perf_counter(), time.process_time()
    br = continue_cycles(m, hp, (0.24, 0.285), method="rk4", steps=steps, monodromy=monodromy, samples=steps,
                         options=ContinuationOptions(max_points=points, step=0.05, max_step=0.2, tol=1e-7,
                                                     max_newton=6))
    return br, time.perf_counter() - w0, time.process_time() - p0, m.n_calls - c0, m, hp


def main(argv=None) -> int:
    """Command line: compute, print the figures against their targets.

    Parameters
    ----------
    argv : sequence of str, optional
        Arguments (default: ``sys.argv[1:]``).

    Returns
    -------
    int
        0 when every target is met, 1 otherwise.
    """
    import numpy as np

    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--points", type=int, default=50, help="points of the cycle branch")
    ap.add_argument("--steps", type=int, default=60, help="RK4 steps per period")
    ap.add_argument("--skip-orbits", action="store_true", help="only the branch (no simulated attractors)")
    ap.add_argument("--monodromy", choices=("magnus", "fd"), default="magnus", help="monodromy of the branch")
    ap.add_argument("--fly", type=int, default=4, help="branch points flown by JSBSim (0: none)")
    args = ap.parse_args(argv)
    ok = True
    print(f"load average at start: {', '.join(f'{v:.1f}' for v in os.getloadavg())} ({os.cpu_count()} CPUs)")
    br, wall, cpu, calls, m, hp = hopf_branch(args.points, args.steps, args.monodromy)
    triv = np.abs(br.floquet[:, 0] - 1.0) if len(br) else np.array([np.inf])
    print(f"cycle branch from the Hopf point at cg {hp.p:.5f} (period {2 * math.pi / hp.omega:.3f} s), "
          f"{args.steps} RK4 steps per period, monodromy {args.monodromy!r}")
    print(f"  points {len(br)} (status {br.status}: {br.message}); cg {br.p.min():.5f}..{br.p.max():.5f}; "
          f"alpha amplitude up to {math.degrees(br.amplitude[:, 1].max()):.3f} deg; stable {int(br.stable.sum())}; "
          f"special points {[(sp.kind, round(sp.p, 5)) for sp in br.special_points]}")
    ok_t = cpu <= TARGET_BRANCH_S and len(br) >= args.points
    ok &= ok_t
    print(f"  time {cpu:.1f} s CPU ({wall:.1f} s wall); target {TARGET_BRANCH_S:g} s CPU for {args.points} points: "
          f"ratio {cpu / TARGET_BRANCH_S:.2f} ({_met(ok_t)}); calls of f {calls} ({calls / max(len(br), 1):.0f} per "
          f"point, {cpu / max(calls, 1) * 1e6:.0f} us CPU per call)")
    ok_m = float(triv.max()) <= TARGET_TRIVIAL
    ok &= ok_m
    print(f"  trivial multiplier: max |mu - 1| {triv.max():.2e} (median {np.median(triv):.2e}); "
          f"target {TARGET_TRIVIAL:g} ({_met(ok_m)})")
    if args.fly:
        ok &= fly_branch(br, m, args.fly)
    if not args.skip_orbits:
        ok &= orbits(args.steps)
    return 0 if ok else 1


def fly_branch(br, m, k: int) -> bool:
    """``k`` points of the branch flown by JSBSim from the orbit's point: period and alpha amplitude."""
    import numpy as np

    from pyjsb_highalpha.analysis.settling import flown_cycle

    amp = np.degrees(br.amplitude[:, 1])
    # the points of the upper part of the amplitude range, spread along the branch (near the Hopf point
    # the orbit is a few hundredths of a degree: the Earth-rate forcing the simulation keeps is 1e-2 deg)
    cand = np.flatnonzero(amp >= 0.5 * amp.max())
    idx = sorted({int(cand[j]) for j in np.linspace(0, cand.size - 1, min(k, cand.size)).round().astype(int)})
    ok = True
    worst_t = worst_a = 0.0
    w0, c0 = time.perf_counter(), time.process_time()
    for i in idx:
        c = br.cycle(i)
        r = flown_cycle(m, c, {"fcs/elevator-cmd-norm": 1.0}, periods=3.0)
        eT, eA = abs(r["period_error"]), abs(r["amplitude_error"])
        good = eT <= TARGET_SIM_REL and eA <= TARGET_SIM_REL
        ok &= bool(good)
        worst_t, worst_a = max(worst_t, eT), max(worst_a, eA)
        print(f"  flown from point {i} (cg {c.p:.5f}, {'stable' if c.stable else 'unstable'}, largest other |mu| "
              f"{np.abs(c.floquet[1:]).max():.4f}): period {c.period:.4f} s (simulation {r['period_sim']:.4f}, "
              f"{r['period_error']:+.2%}), alpha amplitude {amp[i]:.4f} deg (simulation {r['amp_sim']:.4f}, "
              f"{r['amplitude_error']:+.2%}), {r['n_cycles']} cycles ({_met(good)})")
    print(f"  along the branch, simulation against orbit: max period error {worst_t:.2%}, max amplitude error "
          f"{worst_a:.2%} over {len(idx)} points; target {TARGET_SIM_REL:.0%} ({_met(ok)}); "
          f"{time.process_time() - c0:.1f} s CPU ({time.perf_counter() - w0:.1f} s wall)")
    return ok


def orbits(steps: int) -> bool:
    """The deep-stall orbit and the oscillatory flat spin from their simulated attractors."""
    import numpy as np

    from pyjsb_highalpha import Simulation
    from pyjsb_highalpha.analysis.branches import find_all_equilibria
    from pyjsb_highalpha.analysis.continuation_options import ContinuationOptions
    from pyjsb_highalpha.analysis.cycles import find_cycle
    from pyjsb_highalpha.analysis.model import AircraftModel
    from pyjsb_highalpha.analysis.settling import simulated_cycle, simulation_state

    ok = True
    cases = []
    m = AircraftModel("f16ha", settings={"fcs/elevator-cmd-norm": 1.0}, parameters=("inertia/xcg-frac-cbar",),
                      h_ft=25000.0)
    foci = [e for e in find_all_equilibria(m, 0.40, alphas_deg=(60.0, 65.0, 70.0), omegas=(-0.5, 0.0)).equilibria
            if not e.stable and m.outputs(e.x)["alpha_deg"] > 45.0]
    x = foci[0].x.copy()
    x[1] += math.radians(0.2)
    r = simulated_cycle(m, x, 0.40, {"fcs/elevator-cmd-norm": 1.0, "inertia/xcg-frac-cbar": 0.40}, until=100.0,
                        dt=1 / 960, window=50.0, steps=steps)
    cases.append(("deep stall, cg 0.40", m, 0.40, r))
    from pyjsb_highalpha.aircraft import AircraftSpec
    from pyjsb_highalpha.core.paths import resolve_root

    sim = Simulation.from_script(resolve_root() / "scripts" / "flat_spin.xml",
                                 settings={"systems/sprs/rocking-inhibit": 1.0})
    sim.run(until=50.0)
    f = sim.fdm
    tail = float(f["fcs/elevator-pos-deg"])            # the scripted forward stick, as a direct command
    el = AircraftSpec.load("f16ha").surface("elevator")
    fs = {"inertia/xcg-frac-cbar": f["inertia/xcg-frac-cbar"], "aero/asymmetry/shape": f["aero/asymmetry/shape"],
          el.command: tail / el.max_deg if tail >= 0 else -tail / el.min_deg, "fcs/rudder-cmd-norm": f["fcs/rudder-cmd-norm"],
          "fcs/aileron-cmd-norm": f["fcs/aileron-cmd-norm"]}
    cn0 = float(f["aero/asymmetry/cn0"])
    ms = AircraftModel("f16ha", settings=fs, parameters=("aero/asymmetry/cn0",), h_ft=float(f["position/h-sl-ft"]))
    r = simulated_cycle(ms, simulation_state(sim), cn0, {**fs, "aero/asymmetry/cn0": cn0}, until=900.0, dt=1 / 240,
                        window=60.0, steps=steps)
    cases.append((f"oscillatory flat spin, Cn0 {cn0:g}", ms, cn0, r))
    for label, model, p, r in cases:
        cy0 = r["cycle"]
        if cy0 is None:
            print(f"{label}: no orbit ({r['error']})")
            ok = False
            continue
        w0, c0 = time.perf_counter(), time.process_time()
        cy = find_cycle(model, cy0.x0, p, cy0.period, method="rk4", steps=steps, monodromy="broyden",
                        options=ContinuationOptions(tol=1e-9, max_newton=10))
        wall, cpu = time.perf_counter() - w0, time.process_time() - c0
        e = abs(cy.floquet[0] - 1.0)
        dT = abs(cy.period / r["period_sim"] - 1.0)
        dA = abs(math.degrees(cy.amplitude[1]) / r["amp_sim"][0] - 1.0)
        good = e <= TARGET_TRIVIAL and dT <= TARGET_SIM_REL and dA <= TARGET_SIM_REL
        ok &= good
        print(f"{label}: period {cy.period:.4f} s (simulation {r['period_sim']:.4f}, {dT:.2%}), alpha amplitude "
              f"{math.degrees(cy.amplitude[1]):.3f} deg (simulation {r['amp_sim'][0]:.3f}, {dA:.2%}); "
              f"|mu_trivial - 1| {e:.2e}, largest other |mu| {np.abs(cy.floquet[1:]).max():.4f}; "
              f"{cy.n_f_calls} calls of f, {wall:.1f} s wall, {cpu:.1f} s CPU ({_met(good)})")
    return ok


if __name__ == "__main__":
    sys.exit(main())
