"""Where things are: the JSBSim root, aircraft, scripts and the raw data.

No absolute path is hard-coded: the JSBSim root is found relative to this
file, the raw NASA/engine data through ``$PYJSB_HIGHALPHA_DATA`` or the
``shared/data`` folder beside the checkout.
"""
from __future__ import annotations

import os
from pathlib import Path

from pyjsb_highalpha.core.errors import UnknownAircraftError, UnknownScriptError

__all__ = ["ROOT", "DATA_DIR", "find_aircraft", "find_script", "find_data", "list_aircraft", "list_scripts"]

_PKG = Path(__file__).resolve().parent.parent


def _find_root() -> Path:
    checkout = _PKG.parent
    if (checkout / "aircraft").is_dir() and (checkout / "pyproject.toml").is_file():
        return checkout
    return _PKG / "jsbsim_root"


#: JSBSim root directory holding ``aircraft/``, ``systems/``, ``scripts/``, ``engine/``.
ROOT: Path = _find_root()


def _find_data_dir() -> Path:
    env = os.environ.get("PYJSB_HIGHALPHA_DATA")
    if env:
        return Path(env)
    return ROOT.parent / "shared" / "data"


#: Folder holding the raw reference data (``f16-nasa-tp1538/``, ``f16-engine/``).
DATA_DIR: Path = _find_data_dir()


def list_aircraft(root: Path = ROOT) -> list[str]:
    """Names of the aircraft available under ``root/aircraft``."""
    base = Path(root) / "aircraft"
    return sorted(p.name for p in base.iterdir() if (p / f"{p.name}.xml").is_file()) if base.is_dir() else []


def list_scripts(root: Path = ROOT) -> list[str]:
    """Names (without ``.xml``) of the scripts under ``root/scripts``."""
    base = Path(root) / "scripts"
    return sorted(p.stem for p in base.glob("*.xml")) if base.is_dir() else []


def find_aircraft(name: str, root: Path = ROOT) -> Path:
    """Path of ``aircraft/<name>/<name>.xml`` or :class:`UnknownAircraftError`."""
    path = Path(root) / "aircraft" / name / f"{name}.xml"
    if not path.is_file():
        known = ", ".join(list_aircraft(root)) or "none"
        raise UnknownAircraftError(f"unknown aircraft {name!r}: no {path} (available: {known})")
    return path


def find_script(name_or_path, root: Path = ROOT) -> Path:
    """Resolve a script given as a path or as a name in ``root/scripts``."""
    p = Path(name_or_path)
    candidates = [p, Path(root) / "scripts" / p, Path(root) / "scripts" / f"{p.name}.xml", Path(root) / p]
    for c in candidates:
        if c.is_file():
            return c.resolve()
    known = ", ".join(list_scripts(root)) or "none"
    raise UnknownScriptError(f"unknown script {str(name_or_path)!r} (scripts in {Path(root) / 'scripts'}: {known})")


def find_data(subdir: str, data_dir: Path | None = None) -> Path:
    """Path of a raw-data folder, or :class:`~pyjsb_highalpha.core.errors.DataError`."""
    from pyjsb_highalpha.core.errors import DataError

    base = Path(data_dir) if data_dir is not None else DATA_DIR
    path = base / subdir if base.name != subdir else base
    if not path.is_dir():
        raise DataError(f"data folder {path} not found (set $PYJSB_HIGHALPHA_DATA or pass the folder)")
    return path
