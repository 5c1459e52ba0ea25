"""Time histories as tables of named columns, from any of the package's sources.

A *table* is a ``dict`` of column name (JSBSim property name) -> 1-D float
array, all of one length.  :func:`load_table` makes one from a CSV file
written by the package, a :class:`pandas.DataFrame`, a mapping, or any result
object of the package (:class:`~pyjsb_highalpha.core.results.TableResult`).
Metrics, plots and FlightGear replay all read their input through it.
"""
from __future__ import annotations

from pathlib import Path
from typing import Mapping

import numpy as np

from pyjsb_highalpha.core.errors import DataError, InputError

__all__ = ["TIME", "load_table", "require_columns"]

#: the time column of every recorded run, s
TIME = "simulation/sim-time-sec"


def load_table(source) -> dict[str, np.ndarray]:
    """Read a time history into a dict ``name -> 1-D float array``.

    Parameters
    ----------
    source : str, pathlib.Path, pandas.DataFrame, Mapping or result object
        A CSV file with a header row of JSBSim property names (as written by
        ``pyjsb-highalpha run``), a DataFrame, a mapping name -> sequence, or
        any object with ``as_dict()`` (the runner's ``Result`` and every other
        result of the package).

    Returns
    -------
    dict of str to numpy.ndarray
        All columns, of equal length.

    Raises
    ------
    DataError
        Unreadable, binary or empty file, ragged or non-numeric columns.
    InputError
        A source of another type.
    """
    if isinstance(source, (str, Path)):
        from pyjsb_highalpha.core.csvio import read_columns

        return read_columns(Path(source), error=DataError)
    if hasattr(source, "as_dict") and not isinstance(source, Mapping):
        source = source.as_dict()
    if hasattr(source, "columns") and hasattr(source, "to_numpy"):      # DataFrame
        cols = {str(c): np.asarray(source[c].to_numpy(), dtype=float) for c in source.columns}
        if TIME not in cols and getattr(getattr(source, "index", None), "name", None) == TIME:
            cols[TIME] = np.asarray(source.index, dtype=float)
        return _check_lengths(cols, "DataFrame")
    if isinstance(source, Mapping):
        try:
            cols = {str(k): np.asarray(v, dtype=float).ravel() for k, v in source.items()}
        except (TypeError, ValueError) as exc:
            raise DataError(f"time-history mapping: non-numeric column ({exc})") from None
        return _check_lengths(cols, "mapping")
    raise InputError(f"cannot read a time history from a {type(source).__name__} "
                     "(give a CSV path, a DataFrame, a mapping or a result object)")


def _check_lengths(cols, what):
    lengths = {len(v) for v in cols.values()}
    if len(lengths) > 1:
        raise DataError(f"{what}: columns of different lengths {sorted(lengths)}")
    if not cols or lengths == {0}:
        raise DataError(f"{what}: no data")
    return cols


def require_columns(table: Mapping[str, np.ndarray], names, where: str = "time history") -> None:
    """Raise :class:`~pyjsb_highalpha.core.errors.InputError` naming every absent column.

    Parameters
    ----------
    table : mapping of str to array
        The table.
    names : iterable of str
        Required column names.
    where : str
        What needs them, for the message.
    """
    missing = [n for n in names if n not in table]
    if missing:
        raise InputError(f"{where}: missing columns: {', '.join(missing)}")
