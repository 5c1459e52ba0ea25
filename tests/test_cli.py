"""Command-line front ends of issue 2: aero, trim; packaging of the JSBSim root."""
from __future__ import annotations

import csv
import json
import subprocess
import sys
import zipfile
from pathlib import Path

import pytest

from pyjsb_highalpha import ROOT
from pyjsb_highalpha.analysis.aero import evaluate, state_columns

COLS = [c for c in state_columns("f16ha") if c != "h-ft"]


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
    # positive lift shows as negative CZ at positive alpha; at alpha = -150 deg the flow comes from
    # behind and below the wing: the normal force points down again (CZ > 0, flat-plate sin(alpha))
    assert float(out[0]["CZ"]) < 0 < float(out[2]["CZ"])
    assert (tmp_path / "cm.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert r.stdout.splitlines()[-1] == "wrote cm.png"


@pytest.mark.parametrize("rows, cols, message", [
    ([[5, 0, 0, 0, 0, 500, 0, 0, 0, 0.3]], [c for c in COLS if c != "lef-deg"], "missing column(s) lef-deg"),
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


def test_aero_cli_xcg_defaults_to_the_aircraft_cg(tmp_path):
    """Without an xcg column the aircraft's own default cg (f16ha-config.xml: 0.30) is used."""
    write_states(tmp_path / "in.csv", [[20, 0, 0, 0, 0, 400, 0, 0, 0, 0]], COLS[:-1])
    r = cli("aero", "f16ha", "--states", "in.csv", "--out", "out.csv", cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    with open(tmp_path / "out.csv") as fh:
        row = next(csv.DictReader(fh))
    assert float(row["xcg"]) == 0.30
    ref = evaluate("f16ha", {c: [float(row[c])] for c in COLS})
    assert float(row["Cm"]) == pytest.approx(ref["Cm"][0], abs=1e-12)


def test_aero_set_rejects_a_misspelled_property(tmp_path):
    """aero --set with a property the model lacks fails before evaluating (run --set always did)."""
    write_states(tmp_path / "in.csv", [[5, 0, 0, 0, 0, 500, 0, 0, 0, 0, 0.3]])
    r = cli("aero", "f16ha", "--states", "in.csv", "--out", "out.csv", "--set", "aero/unsteady/enabeld=0",
            cwd=tmp_path)
    assert r.returncode == 2 and r.stderr.count("\n") == 1
    assert "property 'aero/unsteady/enabeld' does not exist in model 'f16ha'" in r.stderr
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


def test_trim_default_cg_is_the_aircraft_cg(tmp_path):
    """trim without --xcg trims at the aircraft's default cg (0.30 for f16ha), as the README says."""
    r = cli("trim", "f16ha", "--vt-fps", 500, "--h-ft", 15000, "--json", cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    assert json.loads(r.stdout)["xcg"] == 0.30


def test_error_messages_have_one_prefix(tmp_path):
    """No doubled prefix ("trim: error: trim: ...") and no unit "1" printed after a number."""
    r = cli("trim", "f16ha", "--vt-fps", 1e6, "--h-ft", 15000, cwd=tmp_path)
    assert r.returncode == 2
    assert r.stderr == "pyjsb-highalpha trim: error: vt-fps = 1e+06 is outside [50, 3000]\n"
    r = cli("run", "cobra", "--set", "fcs/elevator-cmd-norm=1e6", "--quiet", cwd=tmp_path)
    assert r.returncode == 2
    assert r.stderr == ("pyjsb-highalpha run: error: fcs/elevator-cmd-norm = 1e+06 is outside its valid range "
                        "[-1, 1]\n")


def test_wheel_carries_the_jsbsim_root(wheel):
    """A wheel holds aircraft/, systems/, scripts/, engine/ inside the package (pyjsb_highalpha/jsbsim_root)."""
    names = set(zipfile.ZipFile(wheel).namelist())
    for f in ("aircraft/f16ha/f16ha.xml", "aircraft/f16ha/f16ha-aero.xml", "aircraft/f16ha/Systems/f100-engine.xml",
              "aircraft/f16ha/highalpha.xml", "systems/fcs-highalpha.xml", "engine/f100-f16ha.xml",
              "engine/direct.xml", "scripts/cobra.xml"):
        assert f"pyjsb_highalpha/jsbsim_root/{f}" in names, f
    assert "pyjsb_highalpha/io/flightgear/data/flightgear_output.xml" in names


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


# ---------------------------------------------------------------------------
# outputs checked before computing, in every sub-command that writes
# ---------------------------------------------------------------------------
#: (sub-command and arguments without the output, the output option)
_WRITERS = [
    (["run", "cobra", "--quiet"], "--out"),
    (["run", "cobra", "--quiet"], "--plot"),
    (["aero", "f16ha", "--plot", "cm.png"], "--plot-extension"),
    (["aero", "f16ha"], "--plot"),
    (["trim", "f16ha", "--vt-fps", "500", "--h-ft", "15000"], "--out"),
    (["rig", "f16ha", "--coef", "Cm", "--alpha0-deg", "45", "--amp-deg", "20", "--k", "0.1"], "--out"),
    (["rig", "f16ha", "--coef", "Cm", "--alpha0-deg", "45", "--amp-deg", "20", "--k", "0.1"], "--plot"),
    (["chute-size", "flat_spin_chute", "--cd", "0.55", "--line-length-ft", "45", "--recover-within-s", "10"],
     "--out"),
    (["reproduce", "fig19"], "--out"),
]


@pytest.mark.parametrize("args, opt", _WRITERS, ids=[f"{a[0]}{o}" for a, o in _WRITERS])
@pytest.mark.parametrize("bad, why", [
    ("{tmp}/missing/x.csv", "does not exist"),
    ("/proc/x.csv", "not writable"),
], ids=["missing-folder", "proc"])
def test_unwritable_output_fails_before_computing(tmp_path, args, opt, bad, why):
    cwd = tmp_path / "cwd"
    cwd.mkdir()
    bad = bad.format(tmp=tmp_path)
    if opt in ("--plot", "--plot-extension"):
        bad = bad.replace(".csv", ".png")
    if args[0] == "reproduce":
        bad = str(Path(bad).parent)          # reproduce writes into a folder, which it may create
        if bad.startswith(str(tmp_path)):
            bad = f"{tmp_path}/missing/x.csv/sub"
            (tmp_path / "missing").mkdir()
            (tmp_path / "missing" / "x.csv").write_text("a file where the folder's parent should be")
            why = "not a folder"
    r = cli(*args, opt, bad, cwd=cwd)
    assert r.returncode == 2, r.stdout + r.stderr
    assert r.stderr.count("\n") == 1 and why in r.stderr and opt in r.stderr, r.stderr
    assert "wrote" not in r.stdout                       # nothing computed, nothing written
    assert list(cwd.iterdir()) == []
    assert sorted(p.name for p in tmp_path.iterdir()) in (["cwd"], ["cwd", "missing"])


@pytest.mark.parametrize("args, opt", [a for a in _WRITERS if a[1] in ("--plot", "--plot-extension")],
                         ids=lambda x: str(x))
def test_plot_to_a_folder_or_an_unknown_type_fails_first(tmp_path, args, opt):
    (tmp_path / "adir").mkdir()
    for bad, why in (("adir", "is a folder"), ("x.xyz", "not supported")):
        r = cli(*args, opt, bad, cwd=tmp_path)
        assert r.returncode == 2 and why in r.stderr and r.stderr.count("\n") == 1, r.stderr
        assert "wrote" not in r.stdout
    assert sorted(p.name for p in tmp_path.iterdir()) == ["adir"]


def test_plot_without_ending_writes_and_reports_png(tmp_path):
    r = cli("aero", "f16ha", "--plot", "cm", cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    assert (tmp_path / "cm.png").is_file() and not (tmp_path / "cm").exists()
    assert r.stdout.strip() == "wrote cm.png"


@pytest.mark.parametrize("cmd", ["run", "aero", "trim", "rig", "identify", "chute-size", "replay", "plot",
                                 "reproduce", "convert", "training"])
def test_help_shows_every_default(cmd):
    """Every option with a default says it in --help (one vocabulary, defaults visible)."""
    import argparse

    from pyjsb_highalpha.cli import _build_parser

    parser, _ = _build_parser(cmd)
    sub = next(a for a in parser._actions if isinstance(a, argparse._SubParsersAction)).choices[cmd]
    text = sub.format_help()
    for act in sub._actions:
        if act.help in (None, argparse.SUPPRESS) or not act.option_strings:
            continue
        if act.default not in (None, False, argparse.SUPPRESS) and not isinstance(act, argparse._HelpAction):
            assert f"(default: {act.default})" in " ".join(text.split()), (cmd, act.option_strings)


def test_help_is_quick_and_imports_no_subcommand():
    """`pyjsb-highalpha --help` imports no sub-command module, JSBSim, numpy or matplotlib."""
    code = ("import sys; from pyjsb_highalpha.cli import main\n"
            "try:\n    main(['--help'])\nexcept SystemExit:\n    pass\n"
            "bad = [m for m in sys.modules if m.startswith(('pyjsb_highalpha.cli.run', 'pyjsb_highalpha.analysis',"
            " 'jsbsim', 'numpy', 'matplotlib'))]\nprint(bad)")
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert r.stdout.strip().splitlines()[-1] == "[]"


def test_batch_commands_share_one_executor_flag_set():
    """``sweep`` and ``basins`` name executors the same way: ``--workers N`` | ``--dask ...``, exclusive."""
    import argparse

    from pyjsb_highalpha.cli import _build_parser

    seen = {}
    for cmd in ("sweep", "basins"):
        parser, _ = _build_parser(cmd)
        sub = next(a for a in parser._actions if isinstance(a, argparse._SubParsersAction)).choices[cmd]
        acts = {s: a for a in sub._actions for s in a.option_strings}
        seen[cmd] = [(acts[f].dest, acts[f].type, acts[f].metavar, acts[f].help, acts[f].default)
                     for f in ("--workers", "--dask")]
        group = next(g for g in sub._mutually_exclusive_groups if acts["--workers"] in g._group_actions)
        assert acts["--dask"] in group._group_actions
        assert "--executor" not in acts                              # one vocabulary: basins' old spelling is gone
    assert seen["sweep"] == seen["basins"] == [
        ("workers", int, "N", "run on N local worker processes", None),
        ("dask", None, "local[:N]|tcp://HOST:PORT",
         "run on dask.distributed: a LocalCluster of N processes, or a running scheduler", None)]
