"""The one CSV writer: a column's type decides its text (issue 20: `port 58030.0`, `branch 0.0`, `points 43.0`)."""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from pyjsb_highalpha.core.csvio import read_columns, read_table, write_csv
from pyjsb_highalpha.core.results import TableResult, column


def test_integer_columns_are_written_as_integers(tmp_path):
    path = write_csv(tmp_path / "t.csv", {
        "port": np.array([58030, 5550]),                       # integer dtype
        "branch": np.array([0, 1], dtype=object),              # int cells of an object column (a mixed table)
        "points": [43, 7],                                     # a plain list of ints
        "count32": np.array([1, 2], dtype=np.uint32),
        "alpha": np.array([4.0, 1.73]),                        # a float column stays one, whole numbers included
        "ok": np.array([True, False]),
        "name": ["a", None],
    })
    table = read_table(path)
    assert table.header == ["port", "branch", "points", "count32", "alpha", "ok", "name"]
    assert table.rows == [["58030", "0", "43", "1", "4.0", "1", "a"], ["5550", "1", "7", "2", "1.73", "0", ""]]


def test_integer_columns_round_trip(tmp_path):
    pd = pytest.importorskip("pandas")
    cols = {"port": np.array([58030, 1]), "branch": column([0, 2]), "x": np.array([0.5, 2.0])}
    path = write_csv(tmp_path / "t.csv", cols)
    back = read_columns(path)
    for k, v in cols.items():
        assert np.array_equal(back[k], v)
    frame = pd.read_csv(path)
    assert [str(frame[k].dtype) for k in cols] == ["int64", "int64", "float64"]


def test_the_replay_statistics_write_the_port_as_an_integer(tmp_path):
    from pyjsb_highalpha.io.flightgear.player import ReplayStats

    stats = ReplayStats(Path("run.csv"), "127.0.0.1", 58030, 1.0, 43, packets_sent=43, loops=1, sim_time_s=0.35,
                        wall_time_s=0.35)
    table = read_table(stats.to_csv(tmp_path / "stats.csv"))
    row = dict(zip(table.header, table.rows[0]))
    assert (row["port"], row["rows"], row["packets_sent"], row["loops"], row["send_errors"]) == \
        ("58030", "43", "43", "1", "0")
    assert row["interrupted"] == "0" and row["speed"] == "1.0" and row["sim_time_s"] == "0.35"


def test_column_keeps_integers():
    assert column([1, 2]).dtype == np.int64 and column([1, 2.5]).dtype == float
    assert column([1, None]).dtype == object and column([True, 1]).dtype == object
    big = column([2**70, 1])
    assert big.dtype == object and big.tolist() == [2**70, 1]


def test_a_table_result_of_integer_cells_writes_integers(tmp_path):
    class Counts(TableResult):
        def as_dict(self):
            return {"case": column([0, 1, 2]), "turns": column([0, 1.5, 2])}

    assert read_table(Counts().to_csv(tmp_path / "c.csv")).rows == [["0", "0.0"], ["1", "1.5"], ["2", "2.0"]]
    assert str(Counts().to_pandas()["case"].dtype) == "int64"


def test_comment_lines_are_read_past_and_never_written(tmp_path):
    """Run CSVs are plain CSV (the header first: pandas, csv.DictReader, spreadsheets read them as they are);
    a file from elsewhere with '#' comment lines before or among the rows still reads."""
    from pyjsb_highalpha.sim.result import Result

    res = Result(columns=["simulation/sim-time-sec", "aero/alpha-deg"], data=np.array([[0.0, 4.0], [0.5, 5.0]]),
                 aircraft="molniya1")
    path = res.to_csv(tmp_path / "run.csv")
    assert path.read_text().splitlines() == ["simulation/sim-time-sec,aero/alpha-deg", "0.0,4.0", "0.5,5.0"]
    other = tmp_path / "other.csv"
    other.write_text("# exported by another program\n# aircraft: molniya1\n\nt,x\n0,1\n# a note\n1,2\n")
    table = read_table(other)
    assert table.header == ["t", "x"] and table.rows == [["0", "1"], ["1", "2"]] and table.lines == [5, 7]
    assert list(read_columns(other)["x"]) == [1.0, 2.0]
