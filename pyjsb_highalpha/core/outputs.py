"""Output files checked before any computation starts.

A sub-command that will write ``--out``/``--plot`` checks them first, so a
mistyped folder or an unsupported image type fails in one line *before* a
minute of simulation, not with a traceback after it.
"""
from __future__ import annotations

import os
from pathlib import Path

from pyjsb_highalpha.core.errors import InputError

__all__ = ["IMAGE_SUFFIXES", "check_output", "check_folder", "plot_path"]

#: image types matplotlib writes without extra packages
IMAGE_SUFFIXES = (".png", ".pdf", ".svg", ".svgz", ".jpg", ".jpeg", ".tif", ".tiff", ".eps", ".ps", ".webp",
                  ".pgf", ".raw", ".rgba")


def check_output(path, *, what: str = "--out", suffixes=None) -> Path:
    """Check that ``path`` can be written as a file, without writing it.

    Parameters
    ----------
    path : str or pathlib.Path
        The intended output file.
    what : str
        The option or argument it came from, for the message.
    suffixes : sequence of str, optional
        Allowed file endings (lower case, with the dot).

    Returns
    -------
    pathlib.Path
        ``path``.

    Raises
    ------
    InputError
        ``path`` is a folder, its folder does not exist or is not writable,
        the file exists and is not writable, or its ending is not allowed.
    """
    p = Path(path)
    if p.is_dir():
        raise InputError(f"{what} {p}: is a folder, give a file name")
    parent = p.parent if str(p.parent) else Path(".")
    if not parent.is_dir():
        raise InputError(f"{what} {p}: folder {parent} does not exist")
    if suffixes is not None and p.suffix.lower() not in suffixes:
        raise InputError(f"{what} {p}: file type {p.suffix or '(none)'!r} not supported "
                         f"(use {', '.join(suffixes)})")
    if p.exists() and not os.access(p, os.W_OK):
        raise InputError(f"{what} {p}: file is not writable")
    if not os.access(parent, os.W_OK | os.X_OK) or _is_pseudo(parent):
        raise InputError(f"{what} {p}: folder {parent} is not writable")
    return p


def _is_pseudo(folder: Path) -> bool:
    # /proc and /sys look writable to root but take no new files
    try:
        r = folder.resolve()
    except OSError:
        return True
    return r.parts[:2] in (("/", "proc"), ("/", "sys"))


def plot_path(path, *, what: str = "--plot") -> Path:
    """The image file a plot will be written to: ``.png`` added when ``path`` has no ending.

    Parameters
    ----------
    path : str or pathlib.Path
        As given by the user.
    what : str
        The option it came from, for the message.

    Returns
    -------
    pathlib.Path
        The checked path that will be written (and should be reported).

    Raises
    ------
    InputError
        As :func:`check_output`, or an ending matplotlib cannot write.

    Examples
    --------
    >>> str(plot_path("cobra"))
    'cobra.png'
    """
    p = Path(path)
    if p.is_dir():
        raise InputError(f"{what} {p}: is a folder, give a file name")
    if not p.suffix:
        p = p.with_name(p.name + ".png")
    return check_output(p, what=what, suffixes=IMAGE_SUFFIXES)


def check_folder(path, what: str = "--out") -> Path:
    """Check that ``path`` is a writable folder, or can be created in an existing one, without creating it.

    Parameters
    ----------
    path : str or pathlib.Path
        The output folder (created by the command when absent; its parent must exist).
    what : str
        The option it came from, for the message.

    Returns
    -------
    pathlib.Path
        ``path``.

    Raises
    ------
    InputError
        ``path`` is a file, its parent folder does not exist (or is a file),
        or the folder that would receive the files is not writable.
    """
    p = Path(path)
    if p.exists() and not p.is_dir():
        raise InputError(f"{what} {p}: is a file, give a folder")
    target = p if p.exists() else (p.parent if str(p.parent) else Path("."))
    if not p.exists():
        if target.exists() and not target.is_dir():
            raise InputError(f"{what} {p}: {target} is a file, not a folder")
        if not target.is_dir():
            raise InputError(f"{what} {p}: folder {target} does not exist")
    if _is_pseudo(target) or not os.access(target, os.W_OK | os.X_OK):
        raise InputError(f"{what} {p}: folder {target} is not writable")
    return p
