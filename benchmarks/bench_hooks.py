#!/usr/bin/env python3
"""Cost of the per-frame Python hooks on a 60 s f16ha run at 120 Hz.

    python benchmarks/bench_hooks.py [--script cobra] [--repeat 5]

Prints the wall time of

* ``bare``: a plain ``FGFDMExec.run()`` loop (no Python per frame at all),
* ``runner, hooks off``: :class:`pyjsb_highalpha.Simulation` with ``hooks=None``
  (recording every frame),
* ``runner, hooks on``: the same with all default hooks,

the ratios, and the real-time factor (simulated seconds per wall second).
Targets (issue 3): hooks on <= 1.3 x the bare JSBSim run, >= 400 x real time.
The best of ``--repeat`` runs is reported (least disturbed by other load).
"""
from __future__ import annotations

import argparse
import time

from pyjsb_highalpha.fdm.loading import load_script
from pyjsb_highalpha.sim.runner import Simulation

DURATION = 60.0


def bare(script):
    fdm, _ = load_script(script, dt=1 / 120)
    fdm.run_ic()
    t0 = time.perf_counter()
    n = int(round(DURATION * 120))
    for _ in range(n):
        fdm.run()
    return time.perf_counter() - t0


def runner(script, hooks):
    sim = Simulation.from_script(script, hooks=hooks, dt=1 / 120)
    t0 = time.perf_counter()
    res = sim.run(until=DURATION)
    dt = time.perf_counter() - t0
    return dt, [h.name for h in sim.hooks], res


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--script", default="benchmark_60s")
    ap.add_argument("--repeat", type=int, default=5)
    args = ap.parse_args(argv)
    tb = min(bare(args.script) for _ in range(args.repeat))
    off = min(runner(args.script, None)[0] for _ in range(args.repeat))
    ons = [runner(args.script, "default") for _ in range(args.repeat)]
    on = min(t for t, _, _ in ons)
    names = ons[0][1]
    print(f"60 s of {args.script} at 120 Hz (best of {args.repeat}):")
    print(f"  bare JSBSim loop      {tb * 1e3:8.1f} ms   {DURATION / tb:7.0f} x real time")
    print(f"  runner, hooks off     {off * 1e3:8.1f} ms   {DURATION / off:7.0f} x real time   ratio to bare {off / tb:5.2f}")
    print(f"  runner, hooks on      {on * 1e3:8.1f} ms   {DURATION / on:7.0f} x real time   ratio to bare {on / tb:5.2f}"
          f"   ratio to hooks off {on / off:5.2f}")
    print(f"  hooks: {', '.join(names) or 'none'}")
    print(f"  target: hooks on / bare <= 1.30 -> {'met' if on / tb <= 1.3 else 'NOT met'}; "
          f"real-time factor >= 400 -> {'met' if DURATION / on >= 400 else 'NOT met'}")


if __name__ == "__main__":
    main()
