"""CSV files of named columns: one reader and one writer for the package.

Columns are named by their header (JSBSim property names for time
histories, ``alpha-deg`` etc. for state tables).  The files written are plain
CSV: the header row first, no comment lines, so that any CSV reader
(``pandas.read_csv``, ``csv.DictReader``, a spreadsheet) reads them as they
are.  Reading tolerates ``#`` comment lines (skipped: files from elsewhere may
have them) and reports the file and line of every problem; writing goes
through a temporary file renamed into place, so an interrupted or failed
write never leaves half a file.
"""
from __future__ import annotations

import csv
import os
import tempfile
from dataclasses import dataclass
from pathlib import Path
from typing import Iterable, Mapping

import numpy as np

from pyjsb_highalpha.core.errors import InputError

__all__ = ["CsvTable", "read_table", "read_columns", "write_csv"]


@dataclass
class CsvTable:
    """The cells of a CSV file as text.

    Attributes
    ----------
    path : pathlib.Path
        The file.
    header : list of str
        Column names (stripped).
    rows : list of list of str
        Data rows, blank lines and ``#`` comment lines skipped.
    lines : list of int
        The file line number of each row (1 is the header line of a file
        without comment or blank lines before it).
    """

    path: Path
    header: list
    rows: list
    lines: list

    def floats(self, error=InputError) -> np.ndarray:
        """All cells as floats; a bad cell names its line and column.

        Parameters
        ----------
        error : type
            Exception type raised for a bad cell.

        Returns
        -------
        numpy.ndarray, shape (n_rows, n_columns)
        """
        out = np.empty((len(self.rows), len(self.header)))
        for i, (row, line) in enumerate(zip(self.rows, self.lines)):
            for j, cell in enumerate(row):
                try:
                    out[i, j] = float(cell)
                except ValueError:
                    raise error(f"{self.path}: row {line}, column {self.header[j]}: {cell!r} is not a number") \
                        from None
        return out


def read_table(path, *, error=InputError) -> CsvTable:
    """Read a CSV's header and rows.

    Parameters
    ----------
    path : str or pathlib.Path
        The file.
    error : type
        Exception type raised, with a one-line message naming the file and
        line, for every problem: missing, unreadable or binary file, empty
        file, ragged rows.

    Returns
    -------
    CsvTable
    """
    path = Path(path)
    if not path.is_file():
        raise error(f"{path}: no such file")
    header, rows, lines = None, [], []
    try:
        with open(path, newline="") as fh:
            for line, row in enumerate(csv.reader(fh), start=1):
                if row and row[0].lstrip().startswith("#"):   # another program's comment line: skipped
                    continue
                if not row or all(not c.strip() for c in row):
                    continue
                if header is None:
                    header = [c.strip() for c in row]
                    continue
                if len(row) != len(header):
                    raise error(f"{path}: row {line} has {len(row)} fields, the header has {len(header)}")
                rows.append(row)
                lines.append(line)
    except OSError as exc:
        raise error(f"{path}: cannot read ({exc.strerror or exc})") from None
    except (UnicodeDecodeError, csv.Error) as exc:
        raise error(f"{path}: not a CSV text file ({exc})") from None
    if header is None:
        raise error(f"{path}: empty file")
    if not rows:
        raise error(f"{path}: header but no data rows")
    return CsvTable(path, header, rows, lines)


def read_columns(path, *, error=InputError) -> dict[str, np.ndarray]:
    """A numeric CSV as ``{column name: array}``.

    Parameters
    ----------
    path : str or pathlib.Path
        The file.
    error : type
        Exception type raised for every problem (see :func:`read_table`).

    Returns
    -------
    dict of str to numpy.ndarray
    """
    table = read_table(path, error=error)
    data = table.floats(error)
    return {name: data[:, i] for i, name in enumerate(table.header)}


def _column(values):
    a = np.asarray(values)
    if a.ndim == 0:
        a = a.reshape(1)
    if a.dtype.kind in "biu":
        return a                       # integers and booleans keep their type (written 58030, 1/0)
    if a.dtype.kind == "f":
        return a.astype(float)
    return np.asarray(values, dtype=object).reshape(-1)


def _cell(v) -> str:
    if v is None:
        return ""
    if isinstance(v, (bool, np.bool_)):
        return "1" if v else "0"
    if isinstance(v, (int, np.integer)):
        return str(int(v))
    if isinstance(v, (float, np.floating)):
        return repr(float(v))
    return str(v)


def write_csv(path, columns: Mapping[str, Iterable]) -> Path:
    """Write named columns as plain CSV via a temporary file (nothing half-written).

    The header row comes first and nothing else precedes it (no comment
    lines): every CSV reader reads the file as it is.

    Parameters
    ----------
    path : str or pathlib.Path
        Output file; its folder must exist.
    columns : mapping of str to sequence
        Column name -> values, all of one length.  The column's type decides
        the text: integers (an integer array, or ``int`` cells of an object
        column) as integers (``58030``), floats with ``repr`` (shortest exact
        float text, ``58030.0``: a float column stays one even when its values
        are whole numbers, so that its type never depends on its values),
        booleans as 1/0, ``None`` as an empty cell, anything else as ``str``.
        A table whose column means a count or an index carries integer dtype
        (:func:`pyjsb_highalpha.core.results.column` gives one for all-``int``
        cells).

    Returns
    -------
    pathlib.Path
        The file written.
    """
    path = Path(path)
    names = list(columns)
    cols = [_column(columns[n]) for n in names]
    lengths = {len(c) for c in cols}
    if len(lengths) > 1:
        raise ValueError(f"write_csv {path}: columns of different lengths {sorted(lengths)}")
    fd, tmp = tempfile.mkstemp(prefix=path.name + ".", suffix=".tmp", dir=path.parent if str(path.parent) else ".")
    try:
        with os.fdopen(fd, "w", newline="") as fh:
            w = csv.writer(fh)
            w.writerow(names)
            for row in zip(*cols):
                w.writerow([_cell(v) for v in row])
        from pyjsb_highalpha.core.outputs import file_mode

        os.chmod(tmp, file_mode())        # mkstemp makes 0600; a CSV is an ordinary file
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise
    return path
