"""``pyjsb-highalpha run``: run a JSBSim script with the Python hooks, write its CSV and plot.

::

    pyjsb-highalpha run [SCRIPT] [--out FILE.csv] [--plot FILE.png] [--no-hooks]
                        [--set PROP=VALUE ...] [--until S] [--record PROP ...]
                        [--fg HOST:PORT] [--fg-rate-hz HZ] [--realtime] [--quiet]

Every output is checked before the run starts; the CSV and the figure are
written before the report is printed.  Exit status 3 when the run diverged
(the data up to there are written).
"""
from __future__ import annotations

import sys
from pathlib import Path

from pyjsb_highalpha.cli import common

__all__ = ["add_arguments", "command"]


def add_arguments(p) -> None:
    """Arguments of ``run``.

    Parameters
    ----------
    p : argparse.ArgumentParser
    """
    p.add_argument("script", nargs="?", default="cobra",
                   help="JSBSim run script: a path or a name in the package's scripts/")
    common.add_out(p, help="CSV of the recorded time histories (default: SCRIPT.csv in the current folder)")
    common.add_plot(p, help="figure of the paper-style time-history panels (.png added when no ending)")
    p.add_argument("--no-hooks", action="store_true",
                   help="plain JSBSim: quasi-steady aerodynamics, no chute line dynamics")
    common.add_set(p)
    p.add_argument("--until", type=float, metavar="S", help="stop at this simulation time, s (default: script end)")
    p.add_argument("--record", action="append", metavar="PROP", help="record an extra property (repeatable)")
    from pyjsb_highalpha.cli.replay import add_live_arguments

    add_live_arguments(p)           # --fg HOST:PORT, --fg-rate-hz HZ (--fg-rate deprecated), --realtime
    p.add_argument("--quiet", action="store_true", help="no progress bar, no metrics")
    common.add_root(p)


def command(args) -> int:
    """Run ``run``.

    Parameters
    ----------
    args : argparse.Namespace

    Returns
    -------
    int
        0, or 3 when the run diverged.
    """
    from pyjsb_highalpha.core.errors import InputError
    from pyjsb_highalpha.core.paths import find_script
    from pyjsb_highalpha.sim.runner import Simulation

    settings = common.settings(args)
    root = common.root(args)
    script = find_script(args.script, root)            # unknown script: one line, before anything else
    out = common.out_path(args.out if args.out is not None else Path(script.stem + ".csv"))
    plot = common.plot_path(args.plot)
    if args.until is not None and not args.until > 0:
        raise InputError(f"--until {args.until:g}: must be a positive time, s")
    from pyjsb_highalpha.io.flightgear.target import check_rate, parse_target

    check_rate(args.fg_rate_hz, "--fg-rate-hz")
    if args.fg:
        parse_target(args.fg)
    from pyjsb_highalpha.fdm.loading import logger

    sim = Simulation.from_script(script, root=root, hooks=None if args.no_hooks else "default", set=settings,
                                 record=args.record, flightgear=args.fg, fg_rate_hz=args.fg_rate_hz,
                                 realtime=args.realtime)
    fg_errors = logger().socket_errors        # JSBSim's FlightGear output counts its refused sends (load resets it)
    res = sim.run(until=args.until, progress=not args.quiet and sys.stderr.isatty())
    refused = logger().socket_errors - fg_errors
    if args.fg and refused > 0:
        from pyjsb_highalpha.io.flightgear.target import receiver_hint

        print(f"pyjsb-highalpha run: warning: FlightGear target {args.fg} refused {refused} packet(s): nothing "
              f"listened there ({receiver_hint(args.fg)} first); the run itself is complete", file=sys.stderr)
    res.to_csv(out)
    if plot is not None:                      # every file first, then the report
        res.plot(plot, check_finite=res.ok)     # a diverged run is drawn up to the divergence
    print(f"wrote {out}: {common.count(len(res), 'sample')} x "
          f"{common.count(len(res.columns), 'property', 'properties')}, "
          f"t = {res.time[0]:.2f}..{res.time[-1]:.2f} s, hooks: {', '.join(h.name for h in sim.hooks) or 'none'}")
    if plot is not None:
        print(f"wrote {plot}")
    for ev in res.events:
        print(f"  event t = {ev.time:8.3f} s  {ev.name}")
    if not args.quiet and len(res) >= 2:
        from pyjsb_highalpha.analysis.metrics import flight_metrics, format_metrics

        print(format_metrics(flight_metrics(res)))
    if not res.ok:
        print(f"pyjsb-highalpha run: error: {res.error} (recorded data up to there written to {out})",
              file=sys.stderr)
        return 3
    return 0
