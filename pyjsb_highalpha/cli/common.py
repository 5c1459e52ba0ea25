"""Arguments shared by the sub-commands: one spelling, one meaning, one default.

Every sub-command builds its parser from these helpers, so ``--set``,
``--out``, ``--plot``, ``--root``, ``--h-ft``, ``--xcg``, the FlightGear
options and the executor flags of the batch commands (``--workers N`` |
``--dask local[:N]|tcp://HOST:PORT``, :func:`add_executor`) read the same
everywhere.
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

__all__ = ["Formatter", "shown_default", "count", "aligned", "add_set", "end_item_lists",
           "add_out", "add_plot", "add_root", "add_aircraft", "add_executor",
           "settings", "root", "executor", "out_path", "out_folder", "plot_path"]


def shown_default(value) -> str | None:
    """A default as a user would type it on the command line, or ``None`` when there is nothing to show.

    Parameters
    ----------
    value : object
        The ``default`` of an argparse action.

    Returns
    -------
    str or None
        ``None`` for ``None``, booleans (flags), :data:`argparse.SUPPRESS`, an
        empty string or an empty list; a list as its items separated by spaces
        (``["Cm", "CZ"]`` -> ``Cm CZ``); a float in its shortest exact form
        (``20.0`` -> ``20``, ``0.95``); anything else as ``str``.

    Examples
    --------
    >>> shown_default(["Cm"]), shown_default([]), shown_default(2000.0), shown_default([0.25, 0.5])
    ('Cm', None, '2000', '0.25 0.5')
    """
    if value is None or value is argparse.SUPPRESS or isinstance(value, bool):
        return None
    if isinstance(value, (list, tuple)):
        items = [shown_default(v) for v in value]
        return " ".join(items) if items and None not in items else None
    if isinstance(value, float):
        short = format(value, "g")
        return short if float(short) == value else repr(value)
    text = str(value)
    return text or None


class Formatter(argparse.HelpFormatter):
    """Help formatter of every sub-command: each option's default, as a user would type it.

    ``(default: X)`` is appended to an option's help with X from
    :func:`shown_default`: nothing for ``None``, flags and empty lists, and
    nothing when the help text already says what the default is (it contains
    ``default``).  Positional arguments show theirs when they may be left out.

    Parameters
    ----------
    prog : str
        The program name, as for :class:`argparse.HelpFormatter`.
    indent_increment, max_help_position : int
        Indentation of nested sections and the column where help text starts, characters.
    width : int, optional
        Line width, characters (default: the terminal's).
    """

    def _get_help_string(self, action):
        text = action.help or ""
        if "default" in text.lower():
            return text
        if not action.option_strings and action.nargs not in (argparse.OPTIONAL, argparse.ZERO_OR_MORE):
            return text
        shown = shown_default(action.default)
        if shown is None:
            return text
        return f"{text} (default: {shown.replace('%', '%%')})"


class _Items(argparse.Action):
    """``--opt ITEM [ITEM ...]`` (``nargs="+"``), also repeatable, extending one list of ``KEY=VALUE`` items.

    :func:`end_item_lists` ends such a list at the first word without ``=``,
    so that a positional argument may follow it; a word without ``=`` right
    after the option is kept, and the command's parser of the items
    (:func:`pyjsb_highalpha.core.settings.parse_set`) reports it in one line.
    """

    def __init__(self, option_strings, dest, **kw):
        kw.setdefault("nargs", "+")
        super().__init__(option_strings, dest, **kw)

    def __call__(self, parser, namespace, values, option_string=None):
        setattr(namespace, self.dest, list(getattr(namespace, self.dest, None) or []) + list(values))


def add_set(p) -> None:
    """``--set PROP=VALUE [PROP=VALUE ...]`` (also repeatable): properties set after loading, before the run.

    ``--set a=1 b=2`` and ``--set a=1 --set b=2`` are the same; the list
    ends at the first word without ``=`` (a positional argument:
    ``run --set a=1 cobra`` runs ``cobra``), see :func:`end_item_lists`.

    Parameters
    ----------
    p : argparse.ArgumentParser
        The parser to add the option to.
    """
    p.add_argument("--set", action=_Items, metavar="PROP=VALUE", default=None,
                   help="set model properties after loading (several after one --set, or --set repeated); "
                        "each property must exist")


def end_item_lists(parser, argv) -> list:
    """``argv`` with every ``--set``-like list (:func:`add_set`) ended at its first word without ``=``.

    argparse gives an option of ``nargs="+"`` every following word that is
    not an option, positional arguments included; this rewrites
    ``--set a=1 b=2 cobra`` as ``--set=a=1 --set=b=2 cobra``, so that
    ``cobra`` stays the positional argument.  A ``--set`` whose first word
    has no ``=`` is left as it is (``run --set cobra`` then fails in one
    line: ``--set 'cobra': expected PROP=VALUE``).  Nothing after ``--`` is
    touched.

    Parameters
    ----------
    parser : argparse.ArgumentParser
        The sub-command's parser (its :func:`add_set`-like options are looked up).
    argv : sequence of str
        The arguments.

    Returns
    -------
    list of str

    Examples
    --------
    >>> p = argparse.ArgumentParser(); add_set(p)
    >>> end_item_lists(p, ["--set", "a=1", "b=2", "cobra", "--set=c=3", "d=4"])
    ['--set=a=1', '--set=b=2', 'cobra', '--set=c=3', '--set=d=4']
    """
    options = {s for a in parser._actions if isinstance(a, _Items) for s in a.option_strings}
    argv, out, i = list(argv), [], 0
    while i < len(argv):
        word = argv[i]
        if word == "--":
            out.extend(argv[i:])
            break
        name, eq, first = word.partition("=")
        if name not in options:
            out.append(word)
            i += 1
            continue
        items = [first] if eq else []
        j = i + 1
        while j < len(argv) and "=" in argv[j] and not argv[j].startswith("-"):
            items.append(argv[j])
            j += 1
        if not items:                       # `--set cobra`: kept, parse_set reports it
            out.append(word)
            i += 1
            continue
        out.extend(f"{name}={item}" for item in items)
        i = j
    return out


def count(n, noun: str, plural: str | None = None) -> str:
    """``n`` and ``noun`` in the number it needs: ``1 file``, ``2 files``, ``0 files``.

    Parameters
    ----------
    n : int
        The count (a whole number; a float holding one is written without ``.0``).
    noun : str
        The singular.
    plural : str, optional
        The plural (default ``noun + "s"``).

    Returns
    -------
    str

    Examples
    --------
    >>> count(1, "file"), count(3, "file"), count(2.0, "pass", "passes")
    ('1 file', '3 files', '2 passes')
    """
    if n != int(n):
        raise ValueError(f"count({n!r}): not a whole number")
    n = int(n)
    return f"{n} {noun if n == 1 else (plural or noun + 's')}"


def aligned(rows, *, gap: int = 2, right=()) -> list[str]:
    """Rows of text cells as lines whose columns line up: each column but the last padded to its widest cell.

    Parameters
    ----------
    rows : sequence of sequence of str
        The cells, row by row (rows may have different lengths).
    gap : int
        Spaces between columns.
    right : collection of int
        Columns aligned to the right (numbers); the others to the left.

    Returns
    -------
    list of str
        One line per row, without trailing spaces.

    Examples
    --------
    >>> aligned([["fig6", "function", "Equilibria"], ["fig14-ensemble", "ensemble", "Recovery"]])
    ['fig6            function  Equilibria', 'fig14-ensemble  ensemble  Recovery']
    """
    rows = [[str(c) for c in r] for r in rows]
    n = max((len(r) for r in rows), default=0)
    widths = [max((len(r[i]) for r in rows if i < len(r)), default=0) for i in range(n)]
    sep = " " * gap
    return [sep.join(c.rjust(widths[i]) if i in right else c.ljust(widths[i]) for i, c in enumerate(r)).rstrip()
            for r in rows]


def add_out(p, *, default=None, help="output CSV file", required: bool = False) -> None:
    """``--out FILE``.

    Parameters
    ----------
    p : argparse.ArgumentParser
        The parser to add the option to.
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
        The parser to add the option to.
    help : str
        Help text.
    """
    p.add_argument("--plot", type=Path, default=None, metavar="FILE", help=help)


def add_root(p) -> None:
    """``--root DIR``: the JSBSim root (aircraft/, systems/, scripts/, engine/).

    Parameters
    ----------
    p : argparse.ArgumentParser
        The parser to add the option to.
    """
    p.add_argument("--root", type=Path, default=None, metavar="DIR",
                   help="JSBSim root holding aircraft/, systems/, scripts/ (default: the package's own)")


def add_aircraft(p, *, default="f16ha") -> None:
    """Positional ``aircraft`` name.

    Parameters
    ----------
    p : argparse.ArgumentParser
        The parser to add the argument to.
    default : str or None
        Default aircraft; ``None`` makes it required.
    """
    if default is None:
        p.add_argument("aircraft", help="aircraft name under ROOT/aircraft")
    else:
        p.add_argument("aircraft", nargs="?", default=default, help="aircraft name under ROOT/aircraft")


def add_executor(p):
    """Where a batch of cases runs: ``--workers N`` | ``--dask local[:N]|tcp://HOST:PORT`` (neither: this process).

    The one executor vocabulary of the batch commands (``sweep``, ``basins``,
    ``reproduce``) and of :func:`pyjsb_highalpha.batch.executors.make_executor`:
    ``--workers N`` is N local processes, ``--dask local[:N]`` a Dask
    LocalCluster (``--scheduler-port P`` / ``--dashboard-port Q`` name its ports),
    ``--dask tcp://HOST:PORT`` a running scheduler, reached within ``--timeout-s S``
    (s; default 10).  :func:`executor` turns the parsed flags into the executor.

    Parameters
    ----------
    p : argparse.ArgumentParser
        The sub-command's parser.

    Returns
    -------
    argparse._MutuallyExclusiveGroup
        The group of ``--workers`` and ``--dask``.
    """
    where = p.add_mutually_exclusive_group()
    where.add_argument("--workers", type=int, metavar="N", help="run on N local worker processes")
    where.add_argument("--dask", metavar="local[:N]|tcp://HOST:PORT",
                       help="run on dask.distributed: a LocalCluster of N processes, or a running scheduler")
    p.add_argument("--scheduler-port", type=int, metavar="P",
                   help="--dask local[:N]: the port of its scheduler on 127.0.0.1 (default: any free port)")
    p.add_argument("--dashboard-port", type=int, metavar="Q",
                   help="--dask local[:N]: serve the Dask dashboard on http://127.0.0.1:Q/status (needs bokeh)")
    p.add_argument("--timeout-s", type=float, default=10.0, metavar="S",
                   help="how long to try to reach a Dask scheduler, s")
    return where


def settings(args) -> dict:
    """The parsed ``--set`` items of ``args``.

    Parameters
    ----------
    args : argparse.Namespace
        Parsed arguments (``set``: the ``--set`` items, absent or ``None`` for none).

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
        Parsed arguments (``root``: the ``--root`` given, absent or ``None`` for none).

    Returns
    -------
    pathlib.Path
    """
    from pyjsb_highalpha.core.paths import resolve_root

    return resolve_root(getattr(args, "root", None))


def executor(args):
    """The executor named by ``args``' :func:`add_executor` flags (serial when none is given).

    Parameters
    ----------
    args : argparse.Namespace
        ``workers``, ``dask``, ``scheduler_port``, ``dashboard_port`` and
        ``timeout_s`` (scheduler connection timeout, s; default 10 s).

    Returns
    -------
    pyjsb_highalpha.batch.executors.Executor
        Not started yet.

    Raises
    ------
    InputError
        A flag of no meaning, a port without ``--dask local[:N]``, or a
        ``--timeout-s`` that is not positive.
    """
    from pyjsb_highalpha.batch.executors import make_executor
    from pyjsb_highalpha.core.errors import InputError

    timeout = getattr(args, "timeout_s", 10.0)
    if not timeout > 0:
        raise InputError(f"--timeout-s {timeout:g}: must be positive")
    return make_executor(getattr(args, "workers", None), getattr(args, "dask", None), timeout_s=timeout,
                         scheduler_port=getattr(args, "scheduler_port", None),
                         dashboard_port=getattr(args, "dashboard_port", None))


def out_path(path, what="--out", suffixes=(".csv",)):
    """Check an output file before computing (see :func:`pyjsb_highalpha.core.outputs.check_output`).

    Parameters
    ----------
    path : path-like or None
        The file given (``None``: none given, nothing to check).
    what : str
        The option's name in the error message.
    suffixes : sequence of str or None
        Accepted file endings (``None``: any).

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
        The file given (``None``: none given, nothing to check).
    what : str
        The option's name in the error message.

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
        The folder given.
    what : str
        The option's name in the error message.

    Returns
    -------
    pathlib.Path
    """
    from pyjsb_highalpha.core.outputs import check_folder

    return check_folder(path, what=what)
