"""The figure-reproduction framework, with stand-in scripts and injected runners.

The project's scenario scripts are flown by their own tests; here the framework
is checked on (a) a tiny script on the stock JSBSim Cessna 172 flown by plain
JSBSim, and (b) a synthetic runner whose recovery times are known exactly, so
the sweep, its failure handling and the captions can be checked against them.
"""
from __future__ import annotations

import io
import math
from dataclasses import replace
from pathlib import Path

import jsbsim
import numpy as np
import pytest

from pyjsb_highalpha.cli import main
from pyjsb_highalpha.apps.reproduce import (FIGURES, ROCK_INHIBIT, ROCK_START, SweepResult, recovery_start_from_script,
                                       run_figure, sweep_recovery_time)

STOCK_ROOT = Path(jsbsim.get_default_root_dir())
REC = ["simulation/sim-time-sec", "aero/alpha-deg", "aero/beta-deg", "velocities/p-rad_sec",
       "velocities/q-rad_sec", "velocities/r-rad_sec", "velocities/vt-fps", "position/h-sl-ft",
       "attitude/phi-deg", "attitude/theta-deg", "attitude/psi-deg", "position/lat-geod-deg",
       "position/long-gc-deg", "accelerations/n-pilot-z-norm", "fcs/elevator-pos-deg",
       "fcs/left-aileron-pos-deg", "fcs/rudder-pos-deg", "fcs/throttle-cmd-norm"]

C172_SCRIPT = """<?xml version="1.0"?>
<runscript name="stand-in pull-up">
  <use aircraft="c172x" initialize="reset01"/>
  <run start="0.0" end="{end}" dt="0.008333333333333333">
    <property value="2.0">systems/pilot/recovery-start-s</property>
    <event name="pull"><condition>simulation/sim-time-sec ge 0.5</condition>
      <set name="fcs/elevator-cmd-norm" value="-0.8"/></event>
    <event name="release"><condition>simulation/sim-time-sec ge systems/pilot/recovery-start-s</condition>
      <set name="fcs/elevator-cmd-norm" value="0"/></event>
  </run>
</runscript>
"""


@pytest.fixture
def c172_script(tmp_path):
    p = tmp_path / "standin.xml"
    p.write_text(C172_SCRIPT.format(end=6.0))
    return p


class JSBSimRunner:
    """Plain-JSBSim runner on the stock root; records the core columns and the overrides it got."""

    def __init__(self):
        self.calls = []

    def __call__(self, script, overrides):
        self.calls.append(dict(overrides))
        fdm = jsbsim.FGFDMExec(str(STOCK_ROOT))
        fdm.set_debug_level(0)
        assert fdm.load_script(str(script))
        for k, v in overrides.items():
            fdm[k] = v
        fdm.run_ic()
        rows = []
        while fdm.run():
            rows.append([fdm[c] for c in REC])
        data = np.array(rows)
        out = {c: data[:, i] for i, c in enumerate(REC)}
        out["fcs/aileron-pos-deg"] = out.pop("fcs/left-aileron-pos-deg")
        return out


def test_time_history_figure_from_a_real_jsbsim_run(tmp_path, c172_script):
    runner = JSBSimRunner()
    spec = replace(FIGURES["fig19"], script=str(c172_script), overrides={"atmosphere/delta-T": 5.0})
    out = run_figure(spec, tmp_path / "figs", runner=runner)
    assert runner.calls == [{"atmosphere/delta-T": 5.0}]
    assert out.image.stat().st_size > 20000 and out.csv_files[0].is_file()
    rec = np.genfromtxt(out.csv_files[0], delimiter=",", names=True)
    alpha = rec["aeroalphadeg"]
    m = out.metrics["run"]
    assert m.peak_alpha_deg == pytest.approx(alpha.max())
    assert m.recovery_start_s == 2.0                        # declared by the script
    text = out.caption_file.read_text()
    assert f"Alpha peaks at {alpha.max():.1f} deg" in text
    assert "| peak_alpha_deg |" in text and "standin.xml" in text
    assert "{" not in out.caption


def test_trajectory_and_compare_figures(tmp_path, c172_script):
    runner = JSBSimRunner()
    out = run_figure(replace(FIGURES["fig16"], script=str(c172_script)), tmp_path, runner=runner)
    assert out.image.is_file() and "Trajectory of the Cobra" in out.caption
    out = run_figure(replace(FIGURES["fig13"], script=str(c172_script)), tmp_path, runner=runner)
    assert runner.calls[-2:] == [{"aero/asymmetry/cn0": 0.12, ROCK_INHIBIT: 1.0},
                                 {"aero/asymmetry/cn0": 0.12, ROCK_START: 2.0}]   # rocking from recovery start
    assert set(out.metrics) == {"conventional only", "with pitch rocking"}
    assert len(out.csv_files) == 2 and all(p.is_file() for p in out.csv_files)


def synthetic_runner(fail_at=None):
    """Flat spin from 5 s; recovery starts at 20 s (the script's declaration).

    Without rocking the normal band is reached 100*cn0 s after 20 s when cn0 < 0.08, never
    beyond; with rocking 3 + 20*cn0 s after.  ``fail_at`` = (rocking?, cn0) raises.
    """
    def run(script, ov):
        cn0, rock = ov["aero/asymmetry/cn0"], ROCK_START in ov
        assert ov.get(ROCK_INHIBIT, 0.0) == (0.0 if rock else 1.0)
        if fail_at == (rock, cn0):
            raise RuntimeError("diverged\nat t = 33 s")
        t = np.round(np.arange(0.0, 60.0, 0.05), 10)
        ttr = 3.0 + 20.0 * cn0 if rock else (100.0 * cn0 if cn0 < 0.08 else math.inf)
        spin = (t >= 5.0) & (t < 20.0 + ttr)
        n = t.size
        return {"simulation/sim-time-sec": t, "aero/alpha-deg": np.where(spin, 75.0, 5.0),
                "velocities/p-rad_sec": np.zeros(n), "velocities/q-rad_sec": np.zeros(n),
                "velocities/r-rad_sec": np.where(spin, 1.5, 0.0), "velocities/vt-fps": np.full(n, 250.0),
                "position/h-sl-ft": 30000.0 - 150 * t, "attitude/psi-deg": np.mod(np.degrees(1.5) * t, 360)}
    return run


VALUES = [0.0, 0.025, 0.05, 0.075, 0.1, 0.125, 0.15]
VARIANTS = FIGURES["fig14"].variants


def expected_ttr(rock, cn0):
    v = 3.0 + 20.0 * cn0 if rock else (100.0 * cn0 if cn0 < 0.08 else None)
    return None if v is None else round(v / 0.05) * 0.05      # sampled at 0.05 s


def test_sweep_measures_known_recovery_times_and_survives_a_failure(c172_script):
    stream = io.StringIO()
    res = sweep_recovery_time(c172_script, VALUES, VARIANTS, runner=synthetic_runner(fail_at=(True, 0.1)),
                              progress=stream, recovery_start_s=20.0)
    assert isinstance(res, SweepResult) and len(res.rows) == 14
    for r in res.rows:
        rock = r["variant"] == "with pitch rocking"
        if rock and r["value"] == 0.1:
            assert r["error"] == "RuntimeError: diverged at t = 33 s" and r["time_to_recover_s"] is None
            continue
        exp = expected_ttr(rock, r["value"])
        assert r["recovered"] == (exp is not None) and not r["error"]
        if exp is not None:
            assert r["time_to_recover_s"] == pytest.approx(exp, abs=1e-9)
    assert res.first_failure("conventional only") == pytest.approx(0.1)
    assert res.first_failure("with pitch rocking") is None
    x, y = res.curve("with pitch rocking")
    assert list(x) == VALUES and np.isnan(y[4])
    assert "14/14" in stream.getvalue()


def test_sweep_figure_and_caption(tmp_path, c172_script):
    spec = replace(FIGURES["fig14"], script=str(c172_script), recovery_start_s=20.0)
    out = run_figure(spec, tmp_path, runner=synthetic_runner(), progress=None, sweep_values=VALUES)
    assert out.image.stat().st_size > 10000
    assert "Conventional recovery fails from Cn0 = 0.1 on" in out.caption
    assert "with rocking the first failure is at Cn0 = none in the range" in out.caption
    rows = (tmp_path / "fig14-sweep.csv").read_text().splitlines()
    assert len(rows) == 15 and rows[0].startswith("variant,value,recovered,time_to_recover_s")


def test_registry_covers_the_paper_figures():
    assert {"fig13", "fig14", "fig16", "fig17", "fig18", "fig19"} <= set(FIGURES)
    assert FIGURES["fig19"].script == FIGURES["fig16"].script == "cobra"
    assert FIGURES["fig17"].script == "deep_stall" and FIGURES["fig18"].script == "flat_spin"
    sw = FIGURES["fig14"]
    assert sw.kind == "sweep" and sw.sweep_property == "aero/asymmetry/cn0"
    assert sw.sweep_values[0] == 0.0 and sw.sweep_values[-1] == pytest.approx(0.15)


def test_recovery_start_from_script(tmp_path, c172_script):
    assert recovery_start_from_script(c172_script) == 2.0
    p = tmp_path / "none.xml"
    p.write_text("<runscript><run start='0' end='1' dt='0.01'/></runscript>")
    assert recovery_start_from_script(p) is None


def test_cli_list_and_unknown_figure(capsys, tmp_path):
    assert main(["reproduce", "--list"]) == 0
    listing = capsys.readouterr().out
    assert "fig14" in listing and "flat_spin" in listing
    assert main(["reproduce", "fig99", "--out", str(tmp_path)]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "unknown figure(s) fig99" in err


def test_diverged_run_counts_as_failed_case(c172_script):
    from pyjsb_highalpha.sim.runner import Result

    good = synthetic_runner()

    def runner(script, ov):
        tab = good(script, ov)
        if ov["aero/asymmetry/cn0"] == 0.05:
            cols = list(tab)
            return Result(columns=cols, data=np.column_stack([tab[c] for c in cols])[:100], status="diverged",
                          error="hook 'unsteady': state x = nan at t = 4.95 s")
        return tab

    res = sweep_recovery_time(c172_script, [0.0, 0.05], VARIANTS[:1], runner=runner, progress=None,
                              recovery_start_s=20.0)
    assert [bool(r["error"]) for r in res.rows] == [False, True]
    assert "state x = nan at t = 4.95 s" in res.rows[1]["error"]


def test_runner_exception_becomes_one_line_error(tmp_path, c172_script):
    from pyjsb_highalpha.core.errors import HighAlphaError

    def runner(script, ov):
        raise RuntimeError("Trim\nFailed")

    with pytest.raises(HighAlphaError, match=r"fig19: running standin.xml failed: RuntimeError: Trim Failed"):
        run_figure(replace(FIGURES["fig19"], script=str(c172_script)), tmp_path, runner=runner)


def test_default_runner_runs_the_project_simulation(tmp_path):
    from pyjsb_highalpha.analysis.metrics import flight_metrics
    from pyjsb_highalpha.core.paths import ROOT
    from pyjsb_highalpha.apps.reproduce import default_runner

    if not (ROOT / "aircraft" / "f16ha" / "init_cobra.xml").is_file():
        pytest.skip("f16ha initial condition init_cobra not available")
    p = tmp_path / "short.xml"
    p.write_text('<?xml version="1.0"?><runscript name="short"><use aircraft="f16ha" initialize="init_cobra"/>'
                 '<run start="0" end="0.5" dt="0.008333333333333333"/></runscript>')
    res = default_runner(p, {"inertia/xcg-frac-cbar": 0.33})
    assert res.ok and res.settings == {"inertia/xcg-frac-cbar": 0.33}
    assert res.time[-1] == pytest.approx(0.5, abs=0.01)
    m = flight_metrics(res)
    assert m.duration_s == pytest.approx(0.5, abs=0.01) and m.initial_altitude_ft == pytest.approx(1423.0, abs=1.0)
