"""Command-line front ends of issue 2: aero, trim; packaging of the JSBSim root."""
from __future__ import annotations

import csv
import json
import subprocess
import sys
import zipfile

import pytest

from pyjsb_highalpha import ROOT
from pyjsb_highalpha.analysis.aero import STATE_COLUMNS, evaluate

COLS = [c for c in STATE_COLUMNS if c != "h-ft"]


def cli(*args, cwd):
    return subprocess.run([sys.executable, "-m", "pyjsb_highalpha", *map(str, args)], capture_output=True,
                          text=True, cwd=cwd, timeout=300)


def write_states(path, rows, cols=COLS):
    with open(path, "w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(cols)
        w.writerows(rows)


def test_aero_cli_matches_python_and_keeps_inputs(tmp_path):
    rows = [[5, 0, 0, 0.1, 0, 500, -3, 0, 0, 5, 0.3], [60, 10, 0.2, 0, -0.3, 250, 10, 5, -8, 25, 0.38],
            [-150, -45, 0, 0, 0, 150, 0, 0, 0, 0, 0.35]]
    write_states(tmp_path / "in.csv", rows)
    r = cli("aero", "f16ha", "--states", "in.csv", "--out", "out.csv", "--plot", "cm.png", cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    with open(tmp_path / "out.csv") as fh:
        out = list(csv.DictReader(fh))
    assert list(out[0])[:len(COLS)] == COLS and list(out[0])[-6:] == ["CX", "CY", "CZ", "Cl", "Cm", "Cn"]
    ref = evaluate("f16ha", tmp_path / "in.csv")
    for i, row in enumerate(out):
        for c in ("CX", "CY", "CZ", "Cl", "Cm", "Cn"):
            assert float(row[c]) == pytest.approx(ref[c][i], abs=1e-12)
    # positive lift shows as negative CZ at positive alpha
    assert float(out[0]["CZ"]) < 0 < float(out[2]["CZ"]) or float(out[0]["CZ"]) < 0
    assert (tmp_path / "cm.png").stat().st_size > 10000


@pytest.mark.parametrize("rows, cols, message", [
    ([[5, 0, 0, 0, 0, 500, 0, 0, 0, 0]], COLS[:-1], "missing column"),
    ([[5, 0, 0, 0, 0, 500, 0, 0, 0, 0, "abc"]], COLS, "row 2, column xcg"),
    ([[5, 0, 0, 0, 0, 500, 40, 0, 0, 0, 0.3]], COLS, "elevator-deg = 40"),
    ([[5, 95, 0, 0, 0, 500, 0, 0, 0, 0, 0.3]], COLS, "beta-deg = 95"),
    ([[5, 0, 0, 0, 0, "nan", 0, 0, 0, 0, 0.3]], COLS, "not a finite number"),
], ids=["missing-column", "not-a-number", "tail-range", "beta-range", "nan"])
def test_aero_cli_bad_input_is_one_line_and_writes_nothing(tmp_path, rows, cols, message):
    write_states(tmp_path / "in.csv", rows, [c for c in cols])
    r = cli("aero", "f16ha", "--states", "in.csv", "--out", "out.csv", cwd=tmp_path)
    assert r.returncode == 2
    assert message in r.stderr and r.stderr.count("\n") == 1
    assert not (tmp_path / "out.csv").exists()


def test_aero_cli_unknown_aircraft(tmp_path):
    write_states(tmp_path / "in.csv", [[5, 0, 0, 0, 0, 500, 0, 0, 0, 0, 0.3]])
    r = cli("aero", "f17", "--states", "in.csv", "--out", "o.csv", cwd=tmp_path)
    assert r.returncode == 2 and "unknown aircraft 'f17'" in r.stderr


def test_trim_cli_json(tmp_path):
    r = cli("trim", "f16ha", "--vt-fps", 500, "--h-ft", 15000, "--xcg", 0.30, "--json", cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    res = json.loads(r.stdout)
    assert max(abs(res["udot_ft_s2"]), abs(res["wdot_ft_s2"]), abs(res["qdot_rad_s2"])) < 1e-3
    r = cli("trim", "f16ha", "--vt-fps", 100, "--h-ft", 45000, cwd=tmp_path)
    assert r.returncode == 2 and "no trim" in r.stderr


def test_wheel_carries_the_jsbsim_root(tmp_path):
    """A wheel holds aircraft/, systems/, scripts/, engine/ inside the package (pyjsb_highalpha/jsbsim_root)."""
    r = subprocess.run([sys.executable, "-m", "pip", "wheel", "--no-deps", "--no-build-isolation", "-q",
                        "-w", str(tmp_path), str(ROOT)], capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr[-2000:]
    whl = next(tmp_path.glob("*.whl"))
    names = set(zipfile.ZipFile(whl).namelist())
    for f in ("aircraft/f16ha/f16ha.xml", "aircraft/f16ha/f16ha-aero.xml", "aircraft/f16ha/Systems/f100-engine.xml",
              "systems/fcs-highalpha.xml", "engine/f100-f16ha.xml", "engine/direct.xml", "scripts/cobra.xml"):
        assert f"pyjsb_highalpha/jsbsim_root/{f}" in names, f


def test_convert_reproduces_the_committed_xml(tmp_path, nasa_dir):
    """Re-running every converter into a copy of the root changes nothing."""
    import filecmp
    import shutil

    for sub in ("aircraft", "engine"):
        shutil.copytree(ROOT / sub, tmp_path / sub, symlinks=True)
    r = subprocess.run([sys.executable, str(tmp_path / "aircraft/f16ha/generate_aero.py"), str(nasa_dir)],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    r = subprocess.run([sys.executable, str(tmp_path / "engine/generate_f100.py"), str(nasa_dir.parent / "f16-engine"),
                        "--out-root", str(tmp_path)], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    for f in ("aircraft/f16ha/f16ha-aero.xml", "engine/f100-f16ha.xml", "aircraft/f16ha/Systems/f100-engine.xml"):
        assert filecmp.cmp(ROOT / f, tmp_path / f, shallow=False), f


def test_convert_cli_errors(tmp_path):
    r = cli("convert", "bogus", cwd=tmp_path)
    assert r.returncode == 2 and "unknown converter" in r.stderr
    r = cli("convert", "--data", tmp_path / "none", cwd=tmp_path)
    assert r.returncode == 2 and "not found" in r.stderr
