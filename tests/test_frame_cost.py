"""Frame-cost work keeps the flights: the Cobra and the flat spin as recorded before it (issue 15).

``tests/data/reference_trajectories.npz`` holds every 10th frame of both
flights, recorded with all hooks before any frame-cost change
(``tests/data/make_reference_trajectories.py``).  A cheaper frame must fly
them to 1e-9 relative, column by column.
"""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from pyjsb_highalpha import Simulation

REF = Path(__file__).parent / "data" / "reference_trajectories.npz"
FLIGHTS = {"cobra": None, "flat_spin": 90.0}


@pytest.fixture(scope="module")
def reference():
    return np.load(REF)


@pytest.mark.parametrize("script", list(FLIGHTS))
def test_trajectory_unchanged(reference, script):
    cols = list(reference[f"{script}/columns"])
    ref = reference[f"{script}/data"]
    res = Simulation.from_script(script).run(until=FLIGHTS[script])
    assert res.ok, res.error
    new = np.column_stack([res[c] for c in cols])[::10]
    assert new.shape == ref.shape
    scale = np.maximum(np.max(np.abs(ref), axis=0), 1e-300)
    err = np.max(np.abs(new - ref), axis=0) / scale
    worst = int(np.argmax(err))
    assert err[worst] <= 1e-9, f"{script}: {cols[worst]} differs by {err[worst]:.3g} (relative to its range)"


def test_the_comparison_can_fail(reference):
    """A 1e-6 change of the cg (a real change of the flight) is caught."""
    cols = list(reference["cobra/columns"])
    ref = reference["cobra/data"]
    res = Simulation.from_script("cobra", settings={"inertia/xcg-frac-cbar": 0.350001}).run()   # the script's cg + 1e-6
    new = np.column_stack([res[c] for c in cols])[::10]
    scale = np.maximum(np.max(np.abs(ref), axis=0), 1e-300)
    assert np.max(np.abs(new - ref) / scale) > 1e-9
