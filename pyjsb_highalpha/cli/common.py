"""Arguments shared by the sub-commands: one spelling, one meaning, one default.

Every sub-command builds its parser from these helpers, so ``--set``,
``--out``, ``--plot``, ``--root``, ``--h-ft``, ``--xcg`` and the FlightGear
options read the same everywhere.  Renamed flags keep their old spelling as a
deprecated alias (:func:`add_deprecated_alias`), which still works and says
what to use instead.
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

__all__ = ["Formatter", "add_set", "add_out", "add_plot", "add_root", "add_aircraft", "add_deprecated_alias",
           "settings", "root", "out_path", "out_folder", "plot_path"]


class Formatter(argparse.ArgumentDefaultsHelpFormatter):
    """Help formatter of every sub-command: shows each option's default (not ``None`` or ``False``)."""

    def _get_help_string(self, action):
        if action.default in (None, False) or action.default is argparse.SUPPRESS:
            return action.help
        return super()._get_help_string(action)


def add_set(p) -> None:
    """``--set PROP=VALUE`` (repeatable): a property set after loading, before the run.

    Parameters
    ----------
    p : argparse.ArgumentParser
    """
    p.add_argument("--set", action="append", metavar="PROP=VALUE", default=None,
                   help="set a model property after loading (repeatable); the property must exist")


def add_out(p, *, default=None, help="output CSV file", required: bool = False) -> None:
    """``--out FILE``.

    Parameters
    ----------
    p : argparse.ArgumentParser
    default : str or None
        Default file (``None``: the command chooses or writes none).
    help : str
        Help text.
    required : bool
        Whether the option is required.
    """
    p.add_argument("--out", type=Path, default=default, required=required, metavar="FILE", help=help)


def add_plot(p, *, help="figure file (PNG, PDF, SVG, ...; .png added when no ending)") -> None:
    """``--plot FILE``.

    Parameters
    ----------
    p : argparse.ArgumentParser
    help : str
        Help text.
    """
    p.add_argument("--plot", type=Path, default=None, metavar="FILE", help=help)


def add_root(p) -> None:
    """``--root DIR``: the JSBSim root (aircraft/, systems/, scripts/, engine/).

    Parameters
    ----------
    p : argparse.ArgumentParser
    """
    p.add_argument("--root", type=Path, default=None, metavar="DIR",
                   help="JSBSim root holding aircraft/, systems/, scripts/ (default: the package's own)")


def add_aircraft(p, *, default="f16ha") -> None:
    """Positional ``aircraft`` name.

    Parameters
    ----------
    p : argparse.ArgumentParser
    default : str or None
        Default aircraft; ``None`` makes it required.
    """
    if default is None:
        p.add_argument("aircraft", help="aircraft name under ROOT/aircraft")
    else:
        p.add_argument("aircraft", nargs="?", default=default, help="aircraft name under ROOT/aircraft")


class _Deprecated(argparse.Action):
    def __init__(self, option_strings, dest, new=None, **kw):
        self.new = new
        super().__init__(option_strings, dest, **kw)

    def __call__(self, parser, namespace, values, option_string=None):
        print(f"{parser.prog}: warning: {option_string} is deprecated, use {self.new}", file=sys.stderr)
        setattr(namespace, self.dest, values)


def add_deprecated_alias(p, old: str, new: str, dest: str, **kw) -> None:
    """Accept ``old`` as a deprecated spelling of ``new`` (same ``dest``), hidden from ``--help``.

    Parameters
    ----------
    p : argparse.ArgumentParser
    old, new : str
        Old and new option strings.
    dest : str
        Destination attribute shared with ``new``.
    **kw
        ``type``, ``nargs`` ... as for ``new``.
    """
    p.add_argument(old, dest=dest, action=_Deprecated, new=new, help=argparse.SUPPRESS, default=argparse.SUPPRESS,
                   **kw)


def settings(args) -> dict:
    """The parsed ``--set`` items of ``args``.

    Parameters
    ----------
    args : argparse.Namespace

    Returns
    -------
    dict of str to float
    """
    from pyjsb_highalpha.core.settings import parse_set

    return parse_set(getattr(args, "set", None))


def root(args):
    """The ``--root`` of ``args`` resolved (the package's root when not given).

    Parameters
    ----------
    args : argparse.Namespace

    Returns
    -------
    pathlib.Path
    """
    from pyjsb_highalpha.core.paths import resolve_root

    return resolve_root(getattr(args, "root", None))


def out_path(path, what="--out", suffixes=(".csv",)):
    """Check an output file before computing (see :func:`pyjsb_highalpha.core.outputs.check_output`).

    Parameters
    ----------
    path : path-like or None
    what : str
    suffixes : sequence of str or None

    Returns
    -------
    pathlib.Path or None
    """
    if path is None:
        return None
    from pyjsb_highalpha.core.outputs import check_output

    return check_output(path, what=what, suffixes=suffixes)


def plot_path(path, what="--plot"):
    """Check a figure file before computing; ``.png`` added when it has no ending.

    Parameters
    ----------
    path : path-like or None
    what : str

    Returns
    -------
    pathlib.Path or None
        The file that will be written (report this one).
    """
    if path is None:
        return None
    from pyjsb_highalpha.core.outputs import plot_path as _pp

    return _pp(path, what=what)


def out_folder(path, what="--out"):
    """Check an output folder before computing (created later when absent; its parent must exist).

    Parameters
    ----------
    path : path-like
    what : str

    Returns
    -------
    pathlib.Path
    """
    from pyjsb_highalpha.core.outputs import check_folder

    return check_folder(path, what=what)
