"""What "held for a duration" and "recovered" mean: one definition for the package.

Metrics (:mod:`pyjsb_highalpha.analysis.metrics`), chute sizing
(:mod:`pyjsb_highalpha.analysis.chute_size`), the figures and the plots use
these two functions and nothing else.

Held for a duration
    A condition sampled at times ``t_i`` *holds for T from t_j* when it is true
    at every sample of ``[t_j, t_j + T]`` and the record reaches ``t_j + T``
    (some sample at or after it, all true up to there).  Its *detection time*
    is ``t_j + T``: the moment an on-board timer started at ``t_j`` would
    reach ``T``, as the spin prevention/recovery system's persistence timers do.

Recovered
    After the *recovery action* at ``t_a`` (the pilot's or the automatic
    system's first recovery input, or the chute deployment), the aircraft has
    *recovered at t_r* when ``t_r >= t_a`` is the first sample time from which a
    normal-flight band holds for its hold time.  The *time to recover* is
    ``t_r - t_a``: always measured from the recovery action, never from the
    start of the run.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

__all__ = ["Held", "first_held", "held_intervals", "time_to_recover", "failing_from"]

_EPS = 1e-9


@dataclass(frozen=True)
class Held:
    """A run of samples over which a condition holds.

    Attributes
    ----------
    first : int
        Index of the first sample of the run.
    last : int
        Index of the last true sample of the run.
    start_s : float
        Time of the first sample, s.
    detected_s : float
        ``start_s + T``: when the hold time is reached, s.
    """

    first: int
    last: int
    start_s: float
    detected_s: float


def held_intervals(cond) -> list[tuple[int, int]]:
    """Runs of consecutive true samples of ``cond``.

    Parameters
    ----------
    cond : array_like of bool
        The condition at each sample.

    Returns
    -------
    list of (int, int)
        ``(first, last)`` index pairs, inclusive.

    Examples
    --------
    >>> held_intervals([0, 1, 1, 0, 1])
    [(1, 2), (4, 4)]
    """
    c = np.asarray(cond, dtype=bool)
    if c.size == 0:
        return []
    d = np.diff(np.concatenate(([0], c.view(np.int8), [0])))
    starts = np.flatnonzero(d == 1)
    ends = np.flatnonzero(d == -1) - 1
    return list(zip(starts.tolist(), ends.tolist()))


def first_held(time, cond, hold_s: float, *, after: float = -math.inf) -> Held | None:
    """The first run of ``cond`` that holds for ``hold_s``, starting at or after ``after``.

    Parameters
    ----------
    time : array_like
        Sample times, s, increasing.
    cond : array_like of bool
        The condition at each sample.
    hold_s : float
        Hold time T, s (>= 0).
    after : float
        Earliest start time, s; a run already true at ``after`` starts there.

    Returns
    -------
    Held or None
        The run, or ``None`` when no run holds long enough within the record.

    Examples
    --------
    >>> h = first_held([0.0, 1.0, 2.0, 3.0, 4.0], [0, 1, 1, 1, 0], 2.0)
    >>> h.start_s, h.detected_s
    (1.0, 3.0)
    >>> first_held([0.0, 1.0, 2.0], [0, 1, 1], 2.0) is None
    True
    """
    t = np.asarray(time, dtype=float)
    for i0, i1 in held_intervals(cond):
        if t[i1] < after:
            continue
        j0 = i0
        if t[j0] < after:
            j0 = int(np.searchsorted(t, after))
        if t[i1] - t[j0] >= hold_s - _EPS:
            return Held(j0, i1, float(t[j0]), float(t[j0] + hold_s))
    return None


def time_to_recover(time, in_band, action_s: float, hold_s: float) -> float:
    """Time from the recovery action to the entry into the band that is then held.

    Parameters
    ----------
    time : array_like
        Sample times, s, increasing.
    in_band : array_like of bool
        Whether the normal-flight band holds at each sample.
    action_s : float
        Time of the recovery action t_a, s.
    hold_s : float
        Hold time of the band, s.

    Returns
    -------
    float
        ``t_r - t_a``, s; ``nan`` when the band is not entered and held within the record.

    Examples
    --------
    >>> time_to_recover([0, 1, 2, 3, 4, 5], [0, 0, 1, 1, 1, 1], 1.0, 2.0)
    1.0
    """
    h = first_held(time, in_band, hold_s, after=action_s)
    return math.nan if h is None else h.start_s - float(action_s)


def failing_from(values, failed):
    """The smallest swept value from which every larger value fails too ("fails from X on").

    Parameters
    ----------
    values : sequence of float
        Swept values, increasing.
    failed : sequence of bool
        Whether the case (or most replicates) at each value failed.

    Returns
    -------
    float or None
        The first value of the trailing run of failures; ``None`` when the largest value does not fail.
        Isolated failures below that run do not count.

    Examples
    --------
    >>> failing_from([0.0, 0.03, 0.1, 0.12, 0.15], [False, True, False, True, True])
    0.12
    >>> failing_from([0.0, 0.1], [True, False]) is None
    True
    """
    start = None
    for v, f in zip(values, failed):
        start = (v if start is None else start) if f else None
    return start
