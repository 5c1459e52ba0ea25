"""Reading a TOML spec file: one reader, one-line errors.

Every spec the package reads (studies, basin maps, bifurcation specs) goes
through :func:`read_toml`, so a missing, unreadable, binary or malformed file
fails the same way everywhere: an :class:`~pyjsb_highalpha.core.errors.InputError`
naming the file, never a ``UnicodeDecodeError`` traceback.

Examples
--------
>>> import os, tempfile
>>> d = tempfile.mkdtemp()
>>> p = os.path.join(d, "bin.toml")
>>> _ = open(p, "wb").write(bytes([0x7f, 0x45, 0x4c, 0x46, 0xff, 0xfe, 0x00]))
>>> read_toml(p)
Traceback (most recent call last):
...
pyjsb_highalpha.core.errors.InputError: ...bin.toml: not a TOML text file (binary or not UTF-8: byte 0xff at offset 4)
"""
from __future__ import annotations

from pathlib import Path

from pyjsb_highalpha.core.errors import InputError

__all__ = ["read_toml"]


def read_toml(path) -> dict:
    """Parse a TOML file.

    Parameters
    ----------
    path : str or pathlib.Path
        The file.

    Returns
    -------
    dict
        Its tables.

    Raises
    ------
    InputError
        One line naming the file: no such file, a folder, unreadable, binary /
        not UTF-8, NUL bytes, or invalid TOML (with the parser's line and column).
    """
    try:
        import tomllib
    except ImportError:                                # Python 3.10
        import tomli as tomllib                        # type: ignore[no-redef]

    p = Path(path)
    if not p.exists():
        raise InputError(f"{p}: no such file")
    if not p.is_file():
        raise InputError(f"{p}: is not a file")
    try:
        raw = p.read_bytes()
    except OSError as exc:
        raise InputError(f"{p}: cannot read ({exc.strerror or exc})") from None
    try:
        text = raw.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise InputError(f"{p}: not a TOML text file (binary or not UTF-8: byte 0x{raw[exc.start]:02x} at offset "
                         f"{exc.start})") from None
    if "\x00" in text:
        raise InputError(f"{p}: not a TOML text file (binary: NUL byte at offset {text.index(chr(0))})")
    try:
        return tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise InputError(f"{p}: invalid TOML: {' '.join(str(exc).split())}") from None
