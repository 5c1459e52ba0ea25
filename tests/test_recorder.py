"""The recorder keeps every value bit for bit (it packs floats into its buffer with ``struct``)."""
from __future__ import annotations

import math

import numpy as np

from pyjsb_highalpha.sim.recorder import BLOCK, Recorder


def _rows(n, ncol, seed=0):
    rng = np.random.default_rng(seed)
    a = rng.standard_normal((n, ncol)) * 10.0 ** rng.integers(-300, 300, size=(n, ncol))
    a[3, 1], a[5, 0], a[7, 2] = math.nan, math.inf, -0.0          # special values survive too
    return a


def _fill(rec, rows):
    for r in rows:
        rec.pending.extend(r.tolist())
        if len(rec.pending) >= rec.flush_at:
            rec.flush()


def test_values_and_growth_are_exact():
    """Several blocks, a partial last block, growth past the first allocation: the same bits back."""
    rows = _rows(3 * BLOCK + 17, 3)
    rec = Recorder(3)
    _fill(rec, rows)
    out = rec.array()
    assert out.shape == rows.shape and len(rec) == rows.shape[0]
    assert out.tobytes() == rows.tobytes()


def test_reserve_then_append_keeps_earlier_views():
    """A view handed out by an earlier run keeps its values when later rows make the buffer grow."""
    rows = _rows(2 * BLOCK + 5, 4, seed=1)
    rec = Recorder(4)
    _fill(rec, rows[:BLOCK + 3])
    first = rec.array()
    kept = first.copy()
    rec.reserve(10)                      # less than what comes: flush must still grow the buffer
    _fill(rec, rows[BLOCK + 3:])
    assert first.tobytes() == kept.tobytes()
    assert rec.array().tobytes() == rows.tobytes()
