"""A recorded run read for a replay: the columns FGNetFDM packets are built from, checked.

The CSV is read through the package's one CSV reader
(:func:`pyjsb_highalpha.core.csvio.read_table`), so a missing, empty, ragged
or binary file is a one-line :class:`~pyjsb_highalpha.core.errors.InputError`
naming the file (and row); then only the columns a replay uses are converted
to numbers, each bad cell named by file, row and column.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Iterable

import numpy as np

from pyjsb_highalpha.core.csvio import read_table
from pyjsb_highalpha.core.errors import InputError
from pyjsb_highalpha.core.properties import CORE
from pyjsb_highalpha.core.results import require_pandas
from pyjsb_highalpha.io.flightgear.packet import REPLAY_OPTIONAL_COLUMNS, REPLAY_REQUIRED_COLUMNS

__all__ = ["Recording", "read_recording", "recorded_aircraft"]


@dataclass
class Recording:
    """Columns of a recorded CSV needed for a replay.

    Attributes
    ----------
    path : pathlib.Path
        The CSV file.
    columns : dict of str to numpy.ndarray
        Required and available optional columns (JSBSim property names ->
        float64 arrays in the properties' units, one value per row), all finite.
    aircraft : str
        The aircraft the file names in its ``# aircraft: NAME`` line ('' when none).
    """

    path: Path
    columns: dict[str, np.ndarray] = field(default_factory=dict)
    aircraft: str = ""

    @property
    def time(self) -> np.ndarray:
        """``simulation/sim-time-sec`` of every row, s."""
        return self.columns[str(CORE.TIME)]

    def __len__(self) -> int:
        return len(self.time)

    def to_pandas(self):
        """The columns as a :class:`pandas.DataFrame`.

        Returns
        -------
        pandas.DataFrame
            One column per entry of :attr:`columns`, in the same order.
        """
        return require_pandas().DataFrame(self.columns)


def recorded_aircraft(path) -> str:
    """The aircraft a recorded CSV names in its ``# aircraft: NAME`` line before the header.

    Every run (:meth:`pyjsb_highalpha.sim.result.Result.to_csv`) and trainer
    recording writes that line.  Only the leading comment lines are read; a
    file that cannot be read gives '' here (:func:`read_recording` reports it).

    Parameters
    ----------
    path : path-like
        The CSV file.

    Returns
    -------
    str
        The aircraft name, or '' when the file names none.
    """
    try:
        with open(path, newline="") as fh:
            for line in fh:
                text = line.strip()
                if not text:
                    continue
                if not text.startswith("#"):
                    return ""
                key, sep, value = text.lstrip("#").partition(":")
                if sep and key.strip() == "aircraft":
                    return value.strip()
    except (OSError, UnicodeDecodeError):
        return ""
    return ""


def read_recording(path, *, extra_columns: Iterable[str] = ()) -> Recording:
    """Read and check the replay columns of a recorded CSV.

    The first non-comment line (lines starting with ``#`` are skipped; a
    ``# aircraft: NAME`` line before it names the aircraft) holds the column
    names (JSBSim property names); every later line one frame.
    Columns other than :data:`~pyjsb_highalpha.io.flightgear.packet.REPLAY_REQUIRED_COLUMNS`,
    :data:`~pyjsb_highalpha.io.flightgear.packet.REPLAY_OPTIONAL_COLUMNS` and
    ``extra_columns`` are ignored (they may hold text); an optional column
    that is NaN in every row (the runner writes a standard column the model
    lacks as NaN) counts as absent.

    Parameters
    ----------
    path : path-like
        The CSV file.
    extra_columns : iterable of str
        More optional columns to keep when present (e.g. an aircraft's surface
        position properties, :func:`~pyjsb_highalpha.io.flightgear.packet.surface_columns`).

    Returns
    -------
    Recording
        The kept columns, as float64 arrays.

    Raises
    ------
    InputError
        Missing, unreadable, binary or empty file, no header or no data row,
        missing required columns (all named), a wrong field count, a
        non-numeric or non-finite value (file, row and column named), time
        going backwards, or a latitude outside [-90, 90] deg.
    """
    table = read_table(path, error=InputError)
    path = table.path
    index = {name: i for i, name in enumerate(table.header)}
    missing = [c for c in REPLAY_REQUIRED_COLUMNS if c not in index]
    if missing:
        raise InputError(f"{path}: cannot replay, missing column(s) {', '.join(missing)} "
                         f"({len(missing)} of the {len(REPLAY_REQUIRED_COLUMNS)} required, "
                         f"see pyjsb_highalpha.io.flightgear.REPLAY_REQUIRED_COLUMNS)")
    wanted = list(dict.fromkeys(c for c in (*REPLAY_REQUIRED_COLUMNS, *REPLAY_OPTIONAL_COLUMNS, *extra_columns)
                                if c in index))
    required = set(REPLAY_REQUIRED_COLUMNS)
    arr = np.empty((len(table.rows), len(wanted)))
    for j, name in enumerate(wanted):
        k = index[name]
        for i, (row, line) in enumerate(zip(table.rows, table.lines)):
            s = row[k].strip()
            try:
                v = float(s)
            except ValueError:
                raise InputError(f"{path}: row {line}, column {name}: {s!r} is not a number") from None
            if math.isinf(v) or (math.isnan(v) and name in required):
                raise InputError(f"{path}: row {line}, column {name}: value {s} is not finite")
            arr[i, j] = v
    columns = {}
    for j, name in enumerate(wanted):
        nan = np.isnan(arr[:, j])
        if nan.all():  # an optional column the recorded model did not have (written as NaN): absent
            continue
        if nan.any():
            k = int(np.argmax(nan))
            raise InputError(f"{path}: row {table.lines[k]}, column {name}: value nan is not finite")
        columns[name] = arr[:, j].copy()
    t = columns[str(CORE.TIME)]
    back = np.nonzero(np.diff(t) < 0.0)[0]
    if back.size:
        k = int(back[0]) + 1
        raise InputError(f"{path}: row {table.lines[k]}, column {CORE.TIME}: time goes backwards "
                         f"({t[k - 1]:g} s -> {t[k]:g} s)")
    lat = columns[str(CORE.LAT)]
    bad = np.nonzero(np.abs(lat) > 90.0)[0]
    if bad.size:
        k = int(bad[0])
        raise InputError(f"{path}: row {table.lines[k]}, column {CORE.LAT}: {lat[k]:g} deg is outside [-90, 90]")
    return Recording(path, columns, table.metadata().get("aircraft", ""))
