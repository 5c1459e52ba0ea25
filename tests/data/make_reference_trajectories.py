#!/usr/bin/env python3
"""Record the reference trajectories that ``tests/test_frame_cost.py`` compares against.

    python tests/data/make_reference_trajectories.py

Runs the Cobra and the flat spin with all hooks and stores every 10th recorded
frame of every column in ``tests/data/reference_trajectories.npz``.  The frame-cost
work (issue 15) must leave these trajectories unchanged to 1e-9 relative; re-run
this only when a change is *meant* to change the flights (and say so in the commit).
"""
from __future__ import annotations

from pathlib import Path

import numpy as np

from pyjsb_highalpha import Simulation

HERE = Path(__file__).resolve().parent
#: script -> simulated seconds recorded
FLIGHTS = {"cobra": None, "flat_spin": 90.0}
EVERY = 10


def record(script, until):
    """Run ``script`` with the default hooks and return (columns, every 10th row)."""
    res = Simulation.from_script(script).run(until=until)
    assert res.ok, res.error
    return res.columns, res.data[::EVERY]


def main() -> None:
    """Write the reference file."""
    out = {}
    for script, until in FLIGHTS.items():
        cols, data = record(script, until)
        out[f"{script}/columns"] = np.array(cols)
        out[f"{script}/data"] = data
    np.savez_compressed(HERE / "reference_trajectories.npz", **out)
    print(f"wrote {HERE / 'reference_trajectories.npz'}")


if __name__ == "__main__":
    main()
