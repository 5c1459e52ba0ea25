"""Command line ``pyjsb-highalpha`` (also ``python -m pyjsb_highalpha``).

Each sub-command lives in the module of its concept, which provides two
functions: ``add_arguments(parser)`` and ``command(args) -> int``.  Errors
derived from :class:`~pyjsb_highalpha.core.errors.HighAlphaError` are printed as
one line ``pyjsb-highalpha <cmd>: error: ...`` with exit status 2.
"""
from __future__ import annotations

import argparse
import importlib
import sys

from pyjsb_highalpha.core.errors import HighAlphaError

__all__ = ["main", "COMMANDS", "parse_set"]

#: sub-command -> (module, one-line help)
COMMANDS: dict[str, tuple[str, str]] = {
    "run": ("sim.runner", "run a JSBSim script with the Python hooks, write CSV / plot"),
    "aero": ("analysis.aero", "evaluate aerodynamic coefficients through JSBSim at given states"),
    "trim": ("analysis.trim", "wings-level trimmed flight"),
    "rig": ("analysis.rig", "virtual forced-oscillation / rotary rig"),
    "identify": ("analysis.identify", "fit unsteady-aero time constants to rig or flight data"),
    "chute-size": ("analysis.chute_size", "smallest anti-spin chute that recovers a script's spin"),
    "replay": ("io.flightgear._all", "replay a recorded CSV to FlightGear (FGNetFDM v24)"),
    "plot": ("io.plots._all", "paper-style figures from a recorded CSV"),
    "reproduce": ("apps.reproduce", "regenerate the paper's figures from scripts"),
    "convert": ("fdm.convert", "regenerate the aircraft/engine XML from the raw data"),
    "training": ("apps.training", "regenerate the training database's recorded CSVs"),
}


def parse_set(items) -> dict[str, float]:
    """Parse ``--set PROP=VALUE`` items into a dict (values as floats)."""
    from pyjsb_highalpha.core.errors import InputError

    out: dict[str, float] = {}
    for item in items or []:
        if "=" not in item:
            raise InputError(f"--set {item!r}: expected PROP=VALUE")
        k, v = item.split("=", 1)
        k = k.strip()
        try:
            out[k] = float(v)
        except ValueError:
            raise InputError(f"--set {item!r}: value {v!r} is not a number") from None
    return out


def _build_parser(available) -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="pyjsb-highalpha",
        description="High-angle-of-attack flight dynamics on JSBSim (Goman, Khramtsovsky & Shapiro, TsAGI 2001).")
    from pyjsb_highalpha import __version__

    parser.add_argument("--version", action="version", version=f"pyjsb-highalpha {__version__}")
    sub = parser.add_subparsers(dest="cmd", metavar="COMMAND")
    for name, (mod, help_) in COMMANDS.items():
        if name in available:
            p = sub.add_parser(name, help=help_, description=help_)
            available[name].add_arguments(p)
    return parser


def main(argv=None) -> int:
    argv = sys.argv[1:] if argv is None else list(argv)
    available = {}
    for name, (mod, _) in COMMANDS.items():
        try:
            m = importlib.import_module(f"pyjsb_highalpha.{mod}")
        except ModuleNotFoundError as exc:
            if exc.name == f"pyjsb_highalpha.{mod}":
                continue
            raise
        if hasattr(m, "add_arguments") and hasattr(m, "command"):
            available[name] = m
    parser = _build_parser(available)
    args = parser.parse_args(argv)
    if not args.cmd:
        parser.print_help()
        return 1
    try:
        return int(available[args.cmd].command(args) or 0)
    except HighAlphaError as exc:
        msg = " ".join(str(exc).split())
        print(f"pyjsb-highalpha {args.cmd}: error: {msg}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print(f"pyjsb-highalpha {args.cmd}: interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:            # output piped into `head` etc.: stop quietly
        import os

        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return 0


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
