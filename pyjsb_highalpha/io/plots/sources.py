"""What a figure is drawn from: tables loaded and checked before drawing.

Every plotting function of :mod:`pyjsb_highalpha.io.plots` takes its data
as a CSV path, a mapping ``name -> sequence``, a :class:`pandas.DataFrame`
or a result object of the package (read through
:func:`pyjsb_highalpha.core.tables.load_table`), or a list of them.
:func:`load_sources` makes :class:`Source` objects of them, and
:meth:`Source.check` refuses, in one line naming the file (or run), the row
and the column, what cannot be drawn faithfully: a missing column, or a NaN
or infinite cell in a plotted column -- the same cells ``aero`` and
``replay`` reject.  An *optional* column that is NaN in every row counts as
absent (the runner records a standard property the model lacks as NaN).
"""
from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Iterable, Sequence

import numpy as np

from pyjsb_highalpha.core.errors import DataError, InputError
from pyjsb_highalpha.core.tables import load_table, require_columns

__all__ = ["Source", "load_sources"]


@dataclass
class Source:
    """One table a figure draws, with the names used in messages and legends.

    Attributes
    ----------
    name : str
        Where the data came from, for error messages: the CSV path, or the
        run's label (``run 1``, ...) for in-memory data.
    label : str
        Legend name of the run (the CSV file's stem by default).
    table : dict of str to numpy.ndarray
        The columns (see :func:`pyjsb_highalpha.core.tables.load_table`).
    path : pathlib.Path or None
        The CSV file, when read from one (rows are then named by file line).
    """

    name: str
    label: str
    table: dict = field(repr=False)
    path: Path | None = None

    def has(self, column: str) -> bool:
        """Whether ``column`` is present and not NaN in every row.

        Parameters
        ----------
        column : str
            Column (JSBSim property) name.

        Returns
        -------
        bool
        """
        if column not in self.table:
            return False
        return not bool(np.all(np.isnan(self.table[column])))

    def row_name(self, i: int) -> str:
        """How row ``i`` (0-based sample index) is named in messages.

        Parameters
        ----------
        i : int
            Sample index.

        Returns
        -------
        str
            ``row L`` with ``L`` the line of the CSV file holding the sample
            (the header is line 1 of a file without comments), or ``row i+1``
            for in-memory data.
        """
        if self.path is not None:
            from pyjsb_highalpha.core.csvio import read_table

            return f"row {read_table(self.path, error=DataError).lines[i]}"
        return f"row {i + 1}"

    def check(self, required: Iterable[str], optional: Iterable[str] = (), *, check_finite: bool = True) -> None:
        """Refuse a table that lacks a required column or has a non-finite plotted cell.

        Parameters
        ----------
        required : iterable of str
            Columns that must be present (all missing ones are named).
        optional : iterable of str
            Columns drawn when present (see :meth:`has`).
        check_finite : bool
            Also require every cell of the required and the present optional
            columns to be a finite number (``False`` draws NaN as gaps, e.g.
            for the last row of a diverged run).

        Raises
        ------
        pyjsb_highalpha.core.errors.InputError
            Missing required columns.
        pyjsb_highalpha.core.errors.DataError
            A NaN or infinite cell: the first one in row order, named as
            ``FILE: row L, column NAME: nan is not a finite number``.
        """
        required = list(required)
        require_columns(self.table, required, self.name)
        if not check_finite:
            return
        wanted = set(required) | {c for c in optional if self.has(c)}
        cols = [c for c in self.table if c in wanted]              # file (CSV column) order
        if not cols:
            return
        bad = ~np.isfinite(np.column_stack([self.table[c] for c in cols]))
        if bad.any():
            i = int(np.flatnonzero(bad.any(axis=1))[0])
            j = int(np.flatnonzero(bad[i])[0])
            value = float(self.table[cols[j]][i])
            raise DataError(f"{self.name}: {self.row_name(i)}, column {cols[j]}: {value:g} is not a finite number")


def load_sources(sources, labels: Sequence[str] | None = None) -> list[Source]:
    """Load one table or several for a figure.

    Parameters
    ----------
    sources : str, pathlib.Path, Mapping, pandas.DataFrame, result object, or a list or tuple of them
        The data (see :func:`pyjsb_highalpha.core.tables.load_table`).
    labels : sequence of str, optional
        Legend names, one per source (default: a CSV file's stem, else
        ``run 1``, ``run 2``, ...).

    Returns
    -------
    list of Source
        One per source, in order.

    Raises
    ------
    pyjsb_highalpha.core.errors.InputError
        No source, or not one label per source.
    pyjsb_highalpha.core.errors.DataError
        A source that cannot be read (named).

    Examples
    --------
    >>> [s.label for s in load_sources([{"t": [0.0, 1.0]}, {"t": [0.0]}])]
    ['run 1', 'run 2']
    """
    srcs = list(sources) if isinstance(sources, (list, tuple)) else [sources]
    if not srcs:
        raise InputError("nothing to plot: no time history given")
    if labels is not None:
        labels = [str(x) for x in labels]
        if len(labels) != len(srcs):
            raise InputError(f"{len(labels)} labels for {len(srcs)} runs")
    out = []
    for i, s in enumerate(srcs):
        path = Path(s) if isinstance(s, (str, Path)) else None
        default = path.stem if path is not None else f"run {i + 1}"
        label = labels[i] if labels is not None else default
        name = str(path) if path is not None else label
        out.append(Source(name, label, load_table(s), path))
    return out
