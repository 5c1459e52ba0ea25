"""``pyjsb-highalpha convert``: re-run the committed converters.

The converters live beside the XML they generate and read the raw data from
``../shared/data`` (or ``--data DIR``):

* ``aircraft/f16ha/generate_aero.py``  NASA TP-1538 tables -> ``aircraft/f16ha/f16ha-aero.xml``
* ``engine/generate_f100.py``          F-16 engine tables  -> ``engine/f100-f16ha.xml``,
  ``aircraft/f16ha/Systems/f100-engine.xml``

``--check`` regenerates the aerodynamics in memory and fails if the committed
file differs.
"""
from __future__ import annotations

import subprocess
import sys
from pathlib import Path

from pyjsb_highalpha.core.errors import DataError
from pyjsb_highalpha.core.paths import DATA_DIR, ROOT

__all__ = ["CONVERTERS", "run_converters", "add_arguments", "command"]

#: name -> (script relative to ROOT, raw-data sub-folder)
CONVERTERS = {
    "aero": ("aircraft/f16ha/generate_aero.py", "nasa-tp1538"),
    "engine": ("engine/generate_f100.py", "f16-engine"),
}


def run_converters(which=("aero", "engine"), *, data_dir: Path | None = None, check: bool = False) -> None:
    """Run the converters; raise :class:`DataError` with the converter's message on failure."""
    base = Path(data_dir) if data_dir else DATA_DIR
    for name in which:
        script, sub = CONVERTERS[name]
        folder = base / sub
        if not folder.is_dir():
            raise DataError(f"{name}: raw data folder {folder} not found (give --data DIR)")
        args = [sys.executable, str(ROOT / script), str(folder)]
        if check:
            if name != "aero":
                continue
            args.append("--check")
        r = subprocess.run(args, capture_output=True, text=True)
        out = (r.stdout + r.stderr).strip()
        if r.returncode != 0:
            raise DataError(f"{script}: {out.splitlines()[-1] if out else 'failed'}")
        if out:
            print(out)


def add_arguments(p):
    p.add_argument("which", nargs="*", metavar="NAME", help=f"converters to run: {', '.join(CONVERTERS)} (default: all)")
    p.add_argument("--data", type=Path, help=f"raw data folder holding {', '.join(s for _, s in CONVERTERS.values())}")
    p.add_argument("--check", action="store_true", help="only check that the committed aero XML is current")


def command(args) -> int:
    from pyjsb_highalpha.core.errors import InputError

    unknown = [w for w in args.which if w not in CONVERTERS]
    if unknown:
        raise InputError(f"unknown converter(s) {', '.join(unknown)} (known: {', '.join(CONVERTERS)})")
    run_converters(args.which or list(CONVERTERS), data_dir=args.data, check=args.check)
    return 0
