"""Flight metrics of a recorded run: the figures the paper quotes for its flights.

:func:`flight_metrics` measures, from a time history (a CSV written by
``pyjsb-highalpha run``, a :class:`pandas.DataFrame`, a mapping name -> array,
or the runner's ``Result``), the peak angle of attack, the time spent above
30 deg alpha, the speed loss, the altitude and (unwrapped) heading changes, the
spin detection time, the spin rate and number of turns, the time to recover and
the final state.  :func:`format_metrics` prints them as text.

Criteria
--------
The spin and deep-stall criteria and the normal band default to the thresholds
of the automatic spin prevention/recovery system, ``systems/spin-recovery.xml``
(its ``systems/sprs/...`` properties; ``tests/test_metrics.py`` checks that the
two agree), so that "spin detected" means the same thing in a recorded flight
and in the on-board logic:

* spin: alpha > 35 deg, |r| > 0.5 rad/s and V < 400 ft/s, held 3 s;
* deep stall: alpha > 45 deg, |r| < 0.5 rad/s, |q| < 0.35 rad/s, V < 400 ft/s, held 3 s;
* normal band: -10 <= alpha <= 20 deg, |p| <= 0.35, |q| <= 0.35, |r| <= 0.175 rad/s,
  held 2 s.

A criterion "holds for T" on sampled data when it is true at every sample of
an interval of duration at least T; the detection time is the end of the first
such interval (the time the on-board timer reaches T).  Time spent above an
alpha threshold is integrated exactly on the piecewise-linear interpolant of the
samples.  Heading is unwrapped (``numpy.unwrap``) before differencing, so a
spin's heading change counts whole turns.
"""
from __future__ import annotations

import csv
import math
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Mapping

import numpy as np

from pyjsb_highalpha.core.errors import DataError, InputError

__all__ = [
    "TIME",
    "SpinCriterion",
    "DeepStallCriterion",
    "NormalBand",
    "FlightMetrics",
    "load_table",
    "require_columns",
    "held_intervals",
    "time_above",
    "flight_metrics",
    "format_metrics",
]

TIME = "simulation/sim-time-sec"
ALPHA = "aero/alpha-deg"
BETA = "aero/beta-deg"
P, Q, R = "velocities/p-rad_sec", "velocities/q-rad_sec", "velocities/r-rad_sec"
VT = "velocities/vt-fps"
H = "position/h-sl-ft"
PHI, THETA, PSI = "attitude/phi-deg", "attitude/theta-deg", "attitude/psi-deg"
NZ = "accelerations/n-pilot-z-norm"

_RAD2DEG = 180.0 / math.pi


# --------------------------------------------------------------------------- tables
def load_table(source) -> dict[str, np.ndarray]:
    """Read a time history into a dict ``name -> 1-D float array``.

    Parameters
    ----------
    source : str, pathlib.Path, pandas.DataFrame, Mapping or Result
        A CSV file with a header row of JSBSim property names (as written by
        ``pyjsb-highalpha run``), a DataFrame, a mapping name -> sequence, or
        any object with ``to_pandas()`` (the runner's ``Result``).

    Returns
    -------
    dict of str to numpy.ndarray
        All columns, of equal length.

    Raises
    ------
    DataError
        Unreadable or empty file, ragged or non-numeric columns.
    """
    if isinstance(source, (str, Path)):
        return _read_csv(Path(source))
    if hasattr(source, "to_pandas") and not isinstance(source, Mapping):
        source = source.to_pandas()
    if hasattr(source, "columns") and hasattr(source, "to_numpy"):      # DataFrame
        cols = {str(c): np.asarray(source[c].to_numpy(), dtype=float) for c in source.columns}
        if hasattr(source, "index") and TIME not in cols and getattr(source.index, "name", None) == TIME:
            cols[TIME] = np.asarray(source.index, dtype=float)
        return _check_lengths(cols, "DataFrame")
    if isinstance(source, Mapping):
        try:
            cols = {str(k): np.asarray(v, dtype=float).ravel() for k, v in source.items()}
        except (TypeError, ValueError) as exc:
            raise DataError(f"time-history mapping: non-numeric column ({exc})") from None
        return _check_lengths(cols, "mapping")
    raise InputError(f"cannot read a time history from a {type(source).__name__} "
                     "(give a CSV path, a DataFrame, a mapping or a Result)")


def _read_csv(path: Path) -> dict[str, np.ndarray]:
    from pyjsb_highalpha.core.csvio import read_columns

    return read_columns(path, error=DataError)


def _check_lengths(cols, what):
    lengths = {len(v) for v in cols.values()}
    if len(lengths) > 1:
        raise DataError(f"{what}: columns of different lengths {sorted(lengths)}")
    if not cols or lengths == {0}:
        raise DataError(f"{what}: no data")
    return cols


def require_columns(table: Mapping[str, np.ndarray], names, where: str = "time history") -> None:
    """Raise :class:`InputError` naming every column of ``names`` absent from ``table``."""
    missing = [n for n in names if n not in table]
    if missing:
        raise InputError(f"{where}: missing columns: {', '.join(missing)}")


# --------------------------------------------------------------------------- criteria
@dataclass(frozen=True)
class SpinCriterion:
    """Spin: alpha, yaw rate and airspeed limits held for a persistence time.

    Defaults are those of ``systems/spin-recovery.xml`` (``systems/sprs/spin-*``,
    ``systems/sprs/trapped-speed-fps``).
    """

    alpha_min_deg: float = 35.0
    yaw_rate_min_rad_sec: float = 0.5
    speed_max_fps: float = 400.0
    persist_s: float = 3.0

    def holds(self, t: Mapping[str, np.ndarray]) -> np.ndarray:
        return (t[ALPHA] > self.alpha_min_deg) & (np.abs(t[R]) > self.yaw_rate_min_rad_sec) \
            & (t[VT] < self.speed_max_fps)


@dataclass(frozen=True)
class DeepStallCriterion:
    """Deep stall: high alpha with low yaw and pitch rates and low speed, held.

    Defaults are those of ``systems/spin-recovery.xml`` (``systems/sprs/deep-stall-*``).
    """

    alpha_min_deg: float = 45.0
    yaw_rate_max_rad_sec: float = 0.5
    pitch_rate_max_rad_sec: float = 0.35
    speed_max_fps: float = 400.0
    persist_s: float = 3.0

    def holds(self, t: Mapping[str, np.ndarray]) -> np.ndarray:
        return (t[ALPHA] > self.alpha_min_deg) & (np.abs(t[R]) < self.yaw_rate_max_rad_sec) \
            & (np.abs(t[Q]) < self.pitch_rate_max_rad_sec) & (t[VT] < self.speed_max_fps)


@dataclass(frozen=True)
class NormalBand:
    """Normal flight: alpha and body rates inside limits, held for ``hold_s``.

    Defaults are those of ``systems/spin-recovery.xml`` (``systems/sprs/normal-*``,
    ``systems/sprs/recover-persist-s``).
    """

    alpha_min_deg: float = -10.0
    alpha_max_deg: float = 20.0
    roll_rate_max_rad_sec: float = 0.35
    pitch_rate_max_rad_sec: float = 0.35
    yaw_rate_max_rad_sec: float = 0.175
    hold_s: float = 2.0

    def holds(self, t: Mapping[str, np.ndarray]) -> np.ndarray:
        a = t[ALPHA]
        return (a >= self.alpha_min_deg) & (a <= self.alpha_max_deg) \
            & (np.abs(t[P]) <= self.roll_rate_max_rad_sec) & (np.abs(t[Q]) <= self.pitch_rate_max_rad_sec) \
            & (np.abs(t[R]) <= self.yaw_rate_max_rad_sec)


def held_intervals(time: np.ndarray, cond: np.ndarray) -> list[tuple[int, int]]:
    """Runs of consecutive true samples of ``cond`` as ``(first, last)`` index pairs."""
    c = np.asarray(cond, dtype=bool)
    if c.size == 0:
        return []
    d = np.diff(np.concatenate(([0], c.view(np.int8), [0])))
    starts = np.flatnonzero(d == 1)
    ends = np.flatnonzero(d == -1) - 1
    return list(zip(starts.tolist(), ends.tolist()))


def _first_held(time, cond, persist, after=-math.inf):
    """First run (starting at or after ``after``) lasting >= persist: (first, last, t_detect)."""
    for i0, i1 in held_intervals(time, cond):
        if time[i1] < after:
            continue
        j0 = i0
        if time[j0] < after:
            j0 = int(np.searchsorted(time, after))
        if time[i1] - time[j0] >= persist - 1e-9:
            t_det = time[j0] + persist
            return j0, i1, t_det
    return None


def time_above(time: np.ndarray, x: np.ndarray, threshold: float) -> float:
    """Time during which the piecewise-linear interpolant of ``x(t)`` exceeds ``threshold``, s."""
    t = np.asarray(time, dtype=float)
    y = np.asarray(x, dtype=float) - threshold
    if t.size < 2:
        return 0.0
    y0, y1, dt = y[:-1], y[1:], np.diff(t)
    both = (y0 > 0) & (y1 > 0)
    cross = (y0 > 0) != (y1 > 0)
    total = float(np.sum(dt[both]))
    if np.any(cross):
        a, b, h = y0[cross], y1[cross], dt[cross]
        frac = np.where(a > 0, a / (a - b), b / (b - a))          # share of the segment above
        total += float(np.sum(h * frac))
    return total


# --------------------------------------------------------------------------- result
@dataclass
class FlightMetrics:
    """Metrics of one flight.  Angles in deg, rates in deg/s, speeds ft/s, heights ft, times s.

    Fields that do not apply (no spin, no recovery action) are ``None``.
    """

    duration_s: float
    peak_alpha_deg: float
    time_of_peak_alpha_s: float
    min_alpha_deg: float
    time_above_alpha_s: float
    alpha_threshold_deg: float
    initial_speed_fps: float
    min_speed_fps: float
    speed_loss_fps: float
    initial_altitude_ft: float
    final_altitude_ft: float
    altitude_change_ft: float
    altitude_loss_ft: float
    heading_change_deg: float
    peak_nz_g: float | None
    spin_detected: bool
    spin_detection_time_s: float | None
    spin_direction: str | None
    spin_rate_deg_s: float | None
    spin_turn_rate_deg_s: float | None
    spin_turns: float | None
    deep_stall_detection_time_s: float | None
    recovery_start_s: float | None
    recovered: bool | None
    recovered_at_s: float | None
    time_to_recover_s: float | None
    final_state: str
    final_alpha_deg: float
    final_speed_fps: float
    final_yaw_rate_deg_s: float
    notes: list[str] = field(default_factory=list)

    def to_dict(self) -> dict:
        """Plain dict of the fields (``notes`` joined into one string)."""
        d = asdict(self)
        d["notes"] = "; ".join(self.notes)
        return d

    def to_pandas(self):
        """One-row :class:`pandas.DataFrame` of :meth:`to_dict`."""
        import pandas as pd

        return pd.DataFrame([self.to_dict()])

    def to_csv(self, path) -> None:
        """Write :meth:`to_dict` as a two-line CSV (header, values)."""
        d = self.to_dict()
        with open(path, "w", newline="") as fh:
            w = csv.writer(fh)
            w.writerow(d.keys())
            w.writerow(["" if v is None else v for v in d.values()])


def flight_metrics(source, *, recovery_start_s=None, normal_band: NormalBand = NormalBand(),
                   spin: SpinCriterion = SpinCriterion(),
                   deep_stall: DeepStallCriterion = DeepStallCriterion(),
                   alpha_threshold_deg: float = 30.0) -> FlightMetrics:
    """Measure a flight.

    Parameters
    ----------
    source : path, DataFrame, mapping or Result
        Time history with at least ``simulation/sim-time-sec``, ``aero/alpha-deg``,
        ``velocities/p-rad_sec``, ``q``, ``r``, ``velocities/vt-fps``,
        ``position/h-sl-ft`` and ``attitude/psi-deg`` (see :func:`load_table`).
    recovery_start_s : float, optional
        Time of the recovery action, s.  If ``None``, the first entry of the
        recorded ``systems/sprs/mode`` into 2 or 3 (automatic recovery) is used
        when that column exists, else the first time ``systems/sprs/rocking-active``
        becomes 1; if neither exists, the time to recover is not measured.
    normal_band : NormalBand
        Band (and hold time) that declares recovery.
    spin, deep_stall : SpinCriterion, DeepStallCriterion
        Detection criteria.
    alpha_threshold_deg : float
        Threshold of the "time above alpha" metric, deg (30 in the paper's discussion).

    Returns
    -------
    FlightMetrics

    Notes
    -----
    * speed loss = V(0) - min V; altitude change = h(end) - h(0); altitude loss =
      h(0) - min h; heading change = unwrapped psi(end) - psi(0).
    * The spin interval runs from the start of the first held spin run to its
      last sample; the spin rate is the mean |r| over it, the turn rate the mean
      of d(psi)/dt (unwrapped), and the turns |delta psi| / 360 deg over it.
    * The time to recover is from ``recovery_start_s`` to the entry into the
      normal band that is then held for ``normal_band.hold_s`` (the on-board
      system declares mode 5 ``hold_s`` later, at the end of that hold).
    """
    t = load_table(source)
    require_columns(t, [TIME, ALPHA, P, Q, R, VT, H, PSI], "flight_metrics")
    time = t[TIME]
    if time.size < 2:
        raise InputError("flight_metrics: need at least two samples")
    if np.any(np.diff(time) <= 0):
        raise InputError("flight_metrics: simulation/sim-time-sec is not strictly increasing")
    for name in (TIME, ALPHA, P, Q, R, VT, H, PSI):
        bad = ~np.isfinite(t[name])
        if np.any(bad):
            i = int(np.flatnonzero(bad)[0])
            raise InputError(f"flight_metrics: {name} is {t[name][i]} at t = {time[i]:g} s")
    notes: list[str] = []
    alpha, vt, h = t[ALPHA], t[VT], t[H]
    psi_u = np.degrees(np.unwrap(np.radians(t[PSI])))

    ipk = int(np.argmax(alpha))
    # ---- recovery
    if recovery_start_s is None:
        recovery_start_s = _infer_recovery_start(t)
        if recovery_start_s is not None:
            notes.append(f"recovery start {recovery_start_s:g} s taken from the recorded SPRS state")
    recovered = recovered_at = ttr = None
    if recovery_start_s is not None:
        if not (time[0] <= recovery_start_s <= time[-1]):
            raise InputError(f"flight_metrics: recovery_start_s = {recovery_start_s:g} s is outside "
                             f"the record [{time[0]:g}, {time[-1]:g}] s")
        hit = _first_held(time, normal_band.holds(t), normal_band.hold_s, after=recovery_start_s)
        recovered = hit is not None
        if hit is not None:
            recovered_at = float(time[hit[0]])
            ttr = recovered_at - float(recovery_start_s)

    # ---- spin (after the recovery, which bounds the spin interval)
    spin_ok = spin.holds(t)
    spin_hit = _first_held(time, spin_ok, spin.persist_s)
    spin_fields = dict(spin_detected=False, spin_detection_time_s=None, spin_direction=None,
                       spin_rate_deg_s=None, spin_turn_rate_deg_s=None, spin_turns=None)
    if spin_hit is not None:
        i0, _, t_det = spin_hit
        t_end = recovered_at if recovered_at is not None and recovered_at > time[i0] else time[-1]
        idx = np.flatnonzero(spin_ok & (time <= t_end))
        i1 = int(idx[-1])
        seg = slice(i0, i1 + 1)
        dpsi = psi_u[i1] - psi_u[i0]
        span = time[i1] - time[i0]
        spin_fields = dict(
            spin_detected=True, spin_detection_time_s=float(t_det),
            spin_direction="right" if np.mean(t[R][seg]) > 0 else "left",
            spin_rate_deg_s=float(np.mean(np.abs(t[R][seg])) * _RAD2DEG),
            spin_turn_rate_deg_s=float(dpsi / span) if span > 0 else None,
            spin_turns=float(abs(dpsi) / 360.0))
    ds_hit = _first_held(time, deep_stall.holds(t), deep_stall.persist_s)

    # ---- final state
    last = {k: v[-1:] for k, v in t.items()}
    in_tail = time >= time[-1] - normal_band.hold_s
    tail = {k: v[in_tail] for k, v in t.items()}
    if bool(np.all(normal_band.holds(tail))):
        final = "normal"
    elif bool(spin.holds(last)[0]):
        final = "spin"
    elif bool(deep_stall.holds(last)[0]):
        final = "deep stall"
    elif alpha[-1] > alpha_threshold_deg:
        final = "high alpha"
    else:
        final = "recovering"
    nz = t.get(NZ)
    return FlightMetrics(
        duration_s=float(time[-1] - time[0]),
        peak_alpha_deg=float(alpha[ipk]), time_of_peak_alpha_s=float(time[ipk]),
        min_alpha_deg=float(np.min(alpha)),
        time_above_alpha_s=time_above(time, alpha, alpha_threshold_deg),
        alpha_threshold_deg=float(alpha_threshold_deg),
        initial_speed_fps=float(vt[0]), min_speed_fps=float(np.min(vt)),
        speed_loss_fps=float(vt[0] - np.min(vt)),
        initial_altitude_ft=float(h[0]), final_altitude_ft=float(h[-1]),
        altitude_change_ft=float(h[-1] - h[0]), altitude_loss_ft=float(h[0] - np.min(h)),
        heading_change_deg=float(psi_u[-1] - psi_u[0]),
        peak_nz_g=float(np.max(np.abs(nz))) if nz is not None else None,
        **spin_fields,
        deep_stall_detection_time_s=float(ds_hit[2]) if ds_hit is not None else None,
        recovery_start_s=None if recovery_start_s is None else float(recovery_start_s),
        recovered=recovered, recovered_at_s=recovered_at, time_to_recover_s=ttr,
        final_state=final, final_alpha_deg=float(alpha[-1]), final_speed_fps=float(vt[-1]),
        final_yaw_rate_deg_s=float(t[R][-1] * _RAD2DEG), notes=notes)


def _infer_recovery_start(t):
    time = t[TIME]
    mode = t.get("systems/sprs/mode")
    if mode is not None:
        idx = np.flatnonzero((mode == 2) | (mode == 3))
        if idx.size:
            return float(time[idx[0]])
    rock = t.get("systems/sprs/rocking-active")
    if rock is not None:
        idx = np.flatnonzero(rock > 0.5)
        if idx.size:
            return float(time[idx[0]])
    return None


# --------------------------------------------------------------------------- text
_LINES = [
    ("peak alpha", "peak_alpha_deg", "{:.1f} deg", "time_of_peak_alpha_s", " at {:.2f} s"),
    ("time above alpha", "time_above_alpha_s", "{:.2f} s", "alpha_threshold_deg", " (alpha > {:g} deg)"),
    ("speed loss", "speed_loss_fps", "{:.0f} ft/s", "min_speed_fps", " (min {:.0f} ft/s)"),
    ("altitude change", "altitude_change_ft", "{:+.0f} ft", "altitude_loss_ft", " (max loss {:.0f} ft)"),
    ("heading change", "heading_change_deg", "{:+.1f} deg", None, ""),
    ("peak |nz|", "peak_nz_g", "{:.2f} g", None, ""),
    ("spin detected at", "spin_detection_time_s", "{:.2f} s", "spin_direction", " ({})"),
    ("spin rate", "spin_rate_deg_s", "{:.1f} deg/s", "spin_turn_rate_deg_s", " (heading rate {:+.1f} deg/s)"),
    ("spin turns", "spin_turns", "{:.2f}", None, ""),
    ("deep stall detected at", "deep_stall_detection_time_s", "{:.2f} s", None, ""),
    ("recovery action at", "recovery_start_s", "{:.2f} s", None, ""),
    ("time to recover", "time_to_recover_s", "{:.2f} s", "recovered_at_s", " (normal band from {:.2f} s)"),
    ("final state", "final_state", "{}", "final_alpha_deg", " (alpha {:.1f} deg)"),
]


def format_metrics(m: FlightMetrics, title: str | None = None) -> str:
    """Aligned text lines of the metrics (inapplicable ones shown as ``-``)."""
    out = [title] if title else []
    for label, key, fmt, key2, fmt2 in _LINES:
        v = getattr(m, key)
        if v is None:
            text = "-"
            if key == "time_to_recover_s" and m.recovered is False:
                text = "not recovered within the record"
        else:
            text = fmt.format(v)
            v2 = getattr(m, key2) if key2 else None
            if v2 is not None:
                text += fmt2.format(v2)
        out.append(f"  {label:<24}{text}")
    for n in m.notes:
        out.append(f"  note: {n}")
    return "\n".join(out)

