#!/usr/bin/env python3
"""Throughput of batch sweeps: one local worker, two local workers, a two-worker Dask LocalCluster.

    python benchmarks/bench_sweep.py [--cases 20] [--dt-s 0.0013889] [--repeat 1]

The study flies ``--cases`` full flat spins (120 s, Cn0 varied) at a fine
time step so that each case takes about 2 s, through
:func:`pyjsb_highalpha.batch.run_study` on each executor.  The wall time of a
sweep includes starting the workers (spawned processes, or the LocalCluster)
and writing every record (a results folder in a temporary directory), i.e.
what a user waits for.  Prints the throughputs and the two ratios of issue
11 with ``met`` / ``NOT met``:

* two local workers / one local worker >= 1.8 (throughput);
* Dask overhead over local processes (two workers each) <= 10 %.

With ``--repeat N`` the executors are run in rotating order N times; the
targets use the best (shortest) wall time of each executor -- the least
disturbed by other load on a shared machine, as ``timeit`` does -- and the
medians are printed too.  The per-case times tell the machine apart from the
engine: on a machine whose second core is slower while the first is busy
(shared or hyper-threaded virtual CPUs) the throughput ratio is bounded by
``2 x case time (one busy) / case time (two busy)``; the "engine efficiency"
printed is the measured ratio over that bound.
"""
from __future__ import annotations

import argparse
import statistics
import tempfile
import time
from pathlib import Path


def _study(n: int, dt: float):
    import numpy as np

    from pyjsb_highalpha.batch import Study

    return Study("bench-sweep", script="flat_spin", dt=dt, seed=11,
                 grid={"aero/asymmetry/cn0": [float(x) for x in np.round(np.linspace(0.0, 0.15, n), 6)]},
                 metrics=("recovered", "time_to_recover_s", "peak_alpha_deg"))


def _time(study, make, tmp: Path, tag: str) -> tuple[float, list]:
    from pyjsb_highalpha.batch import run_study

    out = tmp / f"{tag}-{time.perf_counter_ns()}"
    t0 = time.perf_counter()
    res = run_study(study, executor=make(), out=out, progress=None)
    wall = time.perf_counter() - t0
    assert res.failed == 0, res.summary()
    return wall, res.records


def main(argv=None) -> int:
    """Command line: run the three sweeps, print throughputs and ratios.

    Parameters
    ----------
    argv : sequence of str, optional
        Arguments (default: ``sys.argv[1:]``).

    Returns
    -------
    int
        0 when both targets are met, 1 otherwise.
    """
    from pyjsb_highalpha.batch import DaskExecutor, LocalExecutor

    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--cases", type=int, default=20, help="number of cases")
    ap.add_argument("--dt-s", type=float, default=1 / 720, help="time step, s (sets the cost of a case)")
    ap.add_argument("--repeat", type=int, default=1, help="rounds over the three executors")
    args = ap.parse_args(argv)
    study = _study(args.cases, args.dt_s)
    execs = {"local x1": lambda: LocalExecutor(1), "local x2": lambda: LocalExecutor(2),
             "dask x2": lambda: DaskExecutor(None, 2)}
    walls: dict[str, list[float]] = {k: [] for k in execs}
    cases: dict[str, list[float]] = {k: [] for k in execs}
    ref = None
    with tempfile.TemporaryDirectory() as tmp:
        names = list(execs)
        for r in range(args.repeat):
            order = names[r % len(names):] + names[:r % len(names)]
            for name in order:
                wall, recs = _time(study, execs[name], Path(tmp), name.replace(" ", ""))
                walls[name].append(wall)
                stable = [{k: v for k, v in x.items() if k not in ("wall_s", "worker")} for x in recs]
                if ref is None:
                    ref = stable
                assert stable == ref, f"{name}: results differ from the first executor's"
                per_case = statistics.median(x["wall_s"] for x in recs)
                cases[name].append(per_case)
                print(f"{name:9s} {wall:7.2f} s wall  {args.cases / wall:6.3f} cases/s  "
                      f"(median case {per_case:.2f} s)", flush=True)
    med = {k: statistics.median(v) for k, v in walls.items()}
    best = {k: min(v) for k, v in walls.items()}
    at_best = {k: cases[k][walls[k].index(best[k])] for k in walls}
    speedup = best["local x1"] / best["local x2"]
    overhead = best["dask x2"] / best["local x2"] - 1.0
    ok1, ok2 = speedup >= 1.8, overhead <= 0.10
    bound = 2.0 * at_best["local x1"] / at_best["local x2"]
    print("wall, s (best / median of %d): " % args.repeat
          + ", ".join(f"{k} {best[k]:.2f} / {med[k]:.2f}" for k in walls))
    print(f"median case with one busy core {at_best['local x1']:.2f} s, with two {at_best['local x2']:.2f} s: "
          f"the machine allows x{bound:.2f}; engine efficiency {100 * speedup / bound:.0f} %")
    print(f"medians: two local / one x{med['local x1'] / med['local x2']:.2f}, "
          f"dask over local {100 * (med['dask x2'] / med['local x2'] - 1):+.1f} %")
    print(f"two local workers / one: throughput x{speedup:.2f} (target >= 1.8: {'met' if ok1 else 'NOT met'})")
    print(f"dask x2 over local x2: {100 * overhead:+.1f} % wall (target <= +10 %: {'met' if ok2 else 'NOT met'})")
    print("results identical on every executor")
    return 0 if ok1 and ok2 else 1


if __name__ == "__main__":
    raise SystemExit(main())
