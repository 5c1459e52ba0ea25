#!/usr/bin/env python3
"""Cost of the per-frame Python hooks on one f16ha flight at 120 Hz (a thin wrapper of ``run.py``).

    python benchmarks/bench_hooks.py [--script benchmark_60s] [--repeat 5] [--until S]

Times, paired and interleaved (see ``benchmarks/run.py``): a bare
``FGFDMExec.run()`` loop, :class:`pyjsb_highalpha.Simulation` with
``hooks=None`` and with all default hooks, the trim outside the timed loop, and
prints the median paired ratios to the bare loop, the best-of-N times and
real-time factors, and the hooks' own cost per frame.  ``benchmarks/run.py`` runs
the whole suite (stock f16, Cobra, flat spin, memory, whole processes).
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

import run as bench  # noqa: E402  (benchmarks/run.py, next to this file)

from pyjsb_highalpha import Simulation  # noqa: E402


def main(argv=None) -> int:
    """Command line: time one script, print the ratios.

    Parameters
    ----------
    argv : sequence of str, optional
        Arguments (default: ``sys.argv[1:]``).

    Returns
    -------
    int
        0.
    """
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--script", default="benchmark_60s", help="script name in the package's scripts/")
    ap.add_argument("--repeat", type=int, default=5, help="pairs per comparison")
    ap.add_argument("--until", type=float, metavar="S", help="end of the timed run, s (default: 60 or the script end)")
    args = ap.parse_args(argv)
    end = args.until or min(60.0, Simulation.from_script(args.script, hooks=None).end_time)
    name = next((k for k, (s, _) in bench.FLIGHTS.items() if s == args.script), args.script)
    part = bench.group_flight(name, args.repeat, end_s=end, script=args.script)
    print(bench.render({"machine": bench.machine(), "rounds": args.repeat, **part}))
    return 0


if __name__ == "__main__":
    sys.exit(main())
