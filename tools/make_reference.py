#!/usr/bin/env python3
"""Regenerate the golden trajectories that ``tests/test_frame_cost.py`` compares against.

    python tools/make_reference.py            # rewrites tests/data/reference_trajectories.npz
    python tools/make_reference.py --check    # flies them, compares with the file, writes nothing
    python tools/make_reference.py --force    # writes even with a JSBSim outside the pinned minor

What it flies
-------------
``scripts/cobra.xml`` to the script's end (15 s) and ``scripts/flat_spin.xml`` for the first
90 s, each with the default hooks (``Simulation.from_script(script)``: the unsteady
aerodynamics and whatever else applies to the f16ha), at the scripts' own time step
(1/120 s).  Every 10th recorded frame of every recorded column is stored.

What the file holds
-------------------
``<script>/columns`` (the column names), ``<script>/data`` (the rows), ``<script>/until``
(the simulated seconds flown; NaN for the script's end), ``<script>/every`` (the stride),
``jsbsim_version`` (the JSBSim it was made with, ``jsbsim.__version__``) and ``made_by``.

JSBSim version
--------------
The trajectories are JSBSim's numbers, so they hold for one JSBSim minor version: the one
pinned in ``pyproject.toml`` (``jsbsim>=1.3.3,<1.4``: 1.3).  The script refuses to write
(exit 2, nothing written) when the installed JSBSim is another minor version, unless
``--force``; ``tests/test_frame_cost.py`` fails, saying to run this script, when the file's
JSBSim minor is not the installed one's.  Moving to a new JSBSim minor: change the pin,
install it, run this script, and say in the commit that the flights changed with JSBSim.

When to regenerate
------------------
Only when a change is *meant* to change the flights (say so in the commit, with the
size of the change ``--check`` reports before), or with a new JSBSim minor.  A change
that is meant to keep the flights (frame-cost work, refactoring) must pass
``tests/test_frame_cost.py`` (1e-9 of each column's range) against the file as it is.
The file is written whole or not at all (a temporary file, then a rename).
"""
from __future__ import annotations

import argparse
import math
import os
import re
import sys
import tempfile
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
#: the file tests/test_frame_cost.py reads
REFERENCE = ROOT / "tests" / "data" / "reference_trajectories.npz"
PYPROJECT = ROOT / "pyproject.toml"
#: script -> simulated seconds recorded (None: the script's end)
FLIGHTS = {"cobra": None, "flat_spin": 90.0}
#: every EVERY-th recorded frame is stored
EVERY = 10
#: largest difference --check accepts, relative to each column's range (the test's tolerance)
CHECK_TOL = 1e-9

__all__ = ["CHECK_TOL", "EVERY", "FLIGHTS", "REFERENCE", "compare", "installed_jsbsim", "main", "minor",
           "pinned_minor", "record", "write"]


def minor(version: str) -> str:
    """``"1.3"`` for ``"1.3.3"`` (or ``"1.3.3.dev1"``): the major.minor part of a version string."""
    m = re.match(r"\s*(\d+)\.(\d+)", str(version))
    if m is None:
        raise ValueError(f"not a version: {version!r}")
    return f"{m.group(1)}.{m.group(2)}"


def pinned_minor(pyproject: Path = PYPROJECT) -> str:
    """The JSBSim minor version ``pyproject.toml`` pins (``"jsbsim>=1.3.3,<1.4"`` gives ``"1.3"``).

    Raises
    ------
    ValueError
        When the dependency is missing or does not pin one minor version (a lower bound
        ``>=X.Y[.Z]`` and the upper bound ``<X.(Y+1)``).
    """
    text = Path(pyproject).read_text(encoding="utf-8")
    m = re.search(r'"jsbsim\s*([^"]*)"', text)
    if m is None:
        raise ValueError(f"{pyproject}: no jsbsim dependency")
    spec = m.group(1).replace(" ", "")
    low = re.search(r">=(\d+)\.(\d+)", spec)
    high = re.search(r"<(\d+)\.(\d+)(?![\d.])", spec)
    if low is None or high is None or (int(high.group(1)), int(high.group(2))) != (int(low.group(1)),
                                                                                   int(low.group(2)) + 1):
        raise ValueError(f"{pyproject}: jsbsim{spec} does not pin one minor version (want >=X.Y.Z,<X.Y+1)")
    return f"{low.group(1)}.{low.group(2)}"


def installed_jsbsim() -> str:
    """The installed JSBSim's version (``jsbsim.__version__``)."""
    import jsbsim

    return str(jsbsim.__version__)


def record(script: str, until: float | None) -> tuple[list[str], np.ndarray]:
    """Fly ``script`` with the default hooks; its column names and every :data:`EVERY`-th row.

    Parameters
    ----------
    script : str
        Script name (``scripts/<script>.xml``).
    until : float or None
        Simulated seconds to fly, s (``None``: the script's end).
    """
    from pyjsb_highalpha import Simulation

    res = Simulation.from_script(script).run(until=until)
    if not res.ok:
        raise RuntimeError(f"{script}: the flight failed: {res.error}")
    return list(res.columns), np.asarray(res.data)[::EVERY]


def fly_all() -> dict[str, np.ndarray]:
    """Every flight of :data:`FLIGHTS`, as the arrays the reference file holds."""
    out: dict[str, np.ndarray] = {}
    for script, until in FLIGHTS.items():
        cols, data = record(script, until)
        out[f"{script}/columns"] = np.array(cols)
        out[f"{script}/data"] = data
        out[f"{script}/until"] = np.array(math.nan if until is None else float(until))
        out[f"{script}/every"] = np.array(EVERY)
    out["jsbsim_version"] = np.array(installed_jsbsim())
    out["made_by"] = np.array("tools/make_reference.py")
    return out


def compare(new: dict, ref) -> dict[str, tuple[str, float]]:
    """Per flight, the column that differs most between ``new`` and ``ref`` and by how much.

    The difference is the largest absolute difference of the column relative to its range
    in ``ref`` (as ``tests/test_frame_cost.py`` measures it); ``inf`` when the columns or
    the number of rows differ.
    """
    worst = {}
    for script in FLIGHTS:
        cols, ref_cols = list(new[f"{script}/columns"]), list(ref[f"{script}/columns"])
        a, b = new[f"{script}/data"], ref[f"{script}/data"]
        if cols != ref_cols or a.shape != b.shape:
            worst[script] = ("columns or rows differ", math.inf)
            continue
        scale = np.maximum(np.max(np.abs(b), axis=0), 1e-300)
        err = np.max(np.abs(a - b), axis=0) / scale
        i = int(np.argmax(err))
        worst[script] = (cols[i], float(err[i]))
    return worst


def write(arrays: dict, path: Path) -> None:
    """Write ``arrays`` to ``path`` (compressed npz) whole or not at all."""
    path = Path(path)
    fd, tmp = tempfile.mkstemp(prefix=path.name + ".", suffix=".tmp", dir=path.parent)
    try:
        with os.fdopen(fd, "wb") as f:
            np.savez_compressed(f, **arrays)
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(tmp, 0o666 & ~umask)          # mkstemp makes 0600: the mode of any other file written
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def main(argv=None) -> int:
    """The command line (see the module docstring); the exit status."""
    ap = argparse.ArgumentParser(prog="tools/make_reference.py",
                                 description="Regenerate tests/data/reference_trajectories.npz "
                                             "(the Cobra and the flat spin, every 10th frame).")
    ap.add_argument("--out", type=Path, default=REFERENCE, help=f"file to write (default {REFERENCE})")
    ap.add_argument("--check", action="store_true",
                    help="fly and compare with --out (the committed file), write nothing; exit 1 if they differ "
                         f"by more than {CHECK_TOL:g} of a column's range")
    ap.add_argument("--force", action="store_true",
                    help="write even when the installed JSBSim is not the minor version pyproject.toml pins")
    args = ap.parse_args(argv)
    installed, pinned = installed_jsbsim(), pinned_minor()
    if minor(installed) != pinned and not (args.force or args.check):
        print(f"tools/make_reference.py: installed JSBSim {installed} is not the pinned {pinned}.x "
              f"(pyproject.toml); nothing written (--force writes anyway)", file=sys.stderr)
        return 2
    if not args.out.parent.is_dir():
        print(f"tools/make_reference.py: --out {args.out}: no such directory {args.out.parent}", file=sys.stderr)
        return 2
    if args.check and not args.out.is_file():
        print(f"tools/make_reference.py: --out {args.out}: no such file to check against", file=sys.stderr)
        return 2
    arrays = fly_all()
    if args.check:
        with np.load(args.out) as ref:
            made = str(ref["jsbsim_version"]) if "jsbsim_version" in ref.files else "unknown"
            worst = compare(arrays, ref)
        print(f"{args.out} (JSBSim {made}) against JSBSim {installed}:")
        for script, (col, err) in worst.items():
            print(f"  {script}: identical" if err == 0 else
                  f"  {script}: largest difference {err:.3g} of its range ({col})")
        return 0 if all(err <= CHECK_TOL for _, err in worst.values()) else 1
    write(arrays, args.out)
    print(f"wrote {args.out} (JSBSim {installed})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
