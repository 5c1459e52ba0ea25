"""The runner: recording, hook integration order, divergence handling, CLI."""
from __future__ import annotations

import math
import subprocess
import sys
from pathlib import Path

import jsbsim
import numpy as np
import pytest

from pyjsb_highalpha.core import properties as P
from pyjsb_highalpha.core.errors import InputError, ModelLoadError, UnknownPropertyError, UnknownScriptError
from pyjsb_highalpha.sim.hooks import Hook
from pyjsb_highalpha.sim.runner import RECORDED, Result, Simulation

STOCK = Path(jsbsim.get_default_root_dir())


class SineHook(Hook):
    """dx/dt = cos(t) with t read from the model: x(t) = sin(t) exactly."""

    name = "sine"
    state_names = ("test/hook/x",)

    def bind(self, fdm):
        pm = fdm.get_property_manager()
        self._t = P.node(fdm, P.CORE.TIME, who=self.name)
        self._out = pm.get_node("test/hook/x", True)

    def initial_state(self):
        return [math.sin(self._t.get_double_value())]

    def read_inputs(self):
        return [self._t.get_double_value()]

    def derivatives(self, x, u):
        return [math.cos(u[0])]

    def write_outputs(self, x):
        self._out.set_double_value(x[0])


class NanHook(SineHook):
    name = "nan"

    def derivatives(self, x, u):
        return [math.nan if u[0] > 0.5 else 0.0]


def ball(dt, hooks):
    return Simulation("ball", root=STOCK, dt=dt, hooks=hooks,
                      ic={"ic/h-sl-ft": 10000.0, "ic/vt-fps": 200.0})


def test_plain_run_records_the_standard_columns(tmp_path):
    sim = ball(1 / 120, None)
    res = sim.run(until=1.0)
    assert res.ok and res.columns[:len(RECORDED)] == list(RECORDED)
    assert len(res) == 121 and res.time[-1] == pytest.approx(1.0, abs=1e-9)
    # falling ball: altitude drops
    assert res["position/h-sl-ft"][-1] < res["position/h-sl-ft"][0]
    path = res.to_csv(tmp_path / "ball.csv")
    back = Result.from_csv(path)
    assert back.columns == res.columns and np.allclose(back.data, res.data, equal_nan=True)
    df = res.to_pandas()
    assert list(df.columns) == res.columns and len(df) == len(res)


def test_hook_state_is_recorded_and_second_order():
    errs = []
    for dt in (1 / 60, 1 / 120, 1 / 240, 1 / 480):
        res = ball(dt, [SineHook()]).run(until=2.0)
        assert "test/hook/x" in res.columns
        errs.append(np.max(np.abs(res["test/hook/x"] - np.sin(res.time))))
    orders = np.log2(np.array(errs[:-1]) / np.array(errs[1:]))
    assert np.all(orders > 1.8), orders            # Heun with inputs at both frame ends


def test_divergence_stops_the_run_and_keeps_the_data():
    from pyjsb_highalpha.core.errors import DivergenceWarning

    with pytest.warns(DivergenceWarning, match="ball: hook 'nan'"):
        res = ball(1 / 120, [NanHook()]).run(until=2.0)
    assert res.status == "diverged"
    assert "nan" in res.error and "test/hook/x" in res.error and "t = 0.5" in res.error
    assert 0.45 < res.time[-1] < 0.56 and res.events[-1].name == "diverged"


def test_settings_must_exist():
    with pytest.raises(UnknownPropertyError, match="does/not-exist"):
        Simulation("ball", root=STOCK, settings={"does/not-exist": 1.0}, hooks=None)


def test_unknown_and_malformed_scripts(tmp_path):
    with pytest.raises(UnknownScriptError, match="nope"):
        Simulation.from_script("nope", root=STOCK)
    bad = tmp_path / "bad.xml"
    bad.write_text("<runscript><use aircraft='ball'/><run start='0' end='1' dt='0.01'></runscript>")
    with pytest.raises(ModelLoadError):
        Simulation.from_script(bad, root=STOCK)


def test_unknown_keyword_is_rejected():
    with pytest.raises(TypeError, match="bogus"):
        Simulation("ball", root=STOCK, bogus=1)


@pytest.fixture
def cli(run_cli):
    """``cli(*args, cwd=DIR)``: the command line run in this process (conftest's ``run_cli``)."""
    return run_cli


def test_cli_errors_are_one_line(cli, tmp_path):
    r = cli("run", "no_such_script", "--quiet", cwd=tmp_path)
    assert r.returncode == 2
    assert r.stderr.count("\n") == 1 and "unknown script" in r.stderr
    r = cli("run", "cobra", "--set", "aero/alpha-deg", "--quiet", cwd=tmp_path)
    assert r.returncode == 2 and "PROP=VALUE" in r.stderr


# ---------------------------------------------------------------------------
# review defects (issue 9)
# ---------------------------------------------------------------------------
def _event_script(tmp_path, n_events):
    """A stock-ball script whose ``n_events`` notified events fire at 0.01 s, 0.02 s, ..."""
    events = "\n".join(
        f'<event name="e{i}"><notify/><condition>simulation/sim-time-sec ge {0.01 * (i + 1):.2f}</condition>'
        f'<set name="fcs/elevator-cmd-norm" value="0"/></event>' for i in range(n_events))
    path = tmp_path / "many_events.xml"
    path.write_text(f'<?xml version="1.0"?><runscript name="many"><use aircraft="ball" initialize="reset00"/>'
                    f'<run start="0" end="{0.01 * (n_events + 1):.2f}" dt="0.005">{events}</run></runscript>')
    return path


def test_events_are_collected_per_run_however_many_runs_came_before(tmp_path):
    """After more than 1,000 events in one process, a run still reports every one of its own events.

    The logger used to keep only the last 1,000 events and the runner sliced it: a Cobra run after
    a sweep reported 3 events instead of 7.
    """
    script = _event_script(tmp_path, 1200)
    res = Simulation.from_script(script, root=STOCK, hooks=None).run()
    names = [e.name for e in res.events]
    assert names == [f"e{i}" for i in range(1200)]
    np.testing.assert_allclose([e.time for e in res.events], 0.01 * np.arange(1, 1201), atol=0.0051)
    again = Simulation.from_script(script, root=STOCK, hooks=None).run()
    assert [e.name for e in again.events] == names                 # nothing leaks from the first run


def test_cobra_reports_its_seven_events_after_a_thousand_others(tmp_path):
    Simulation.from_script(_event_script(tmp_path, 1100), root=STOCK, hooks=None).run()
    res = Simulation.from_script("cobra", hooks=None).run(until=8.0)
    cobra = Simulation.from_script("cobra", hooks=None).run(until=8.0)
    assert [e.name for e in res.events] == [e.name for e in cobra.events] and len(res.events) >= 3


@pytest.mark.parametrize("until, message", [(0.0, "must be a time after the current 0 s"),
                                            (-1.0, "must be a time after"),
                                            (1e9, "beyond the end of script cobra.xml")])
def test_until_out_of_range_is_rejected_before_running(until, message):
    sim = Simulation.from_script("cobra", hooks=None)
    with pytest.raises(InputError, match=message):
        sim.run(until=until)
    assert sim.time == 0.0


@pytest.mark.parametrize("until, message", [("0", "--until 0 s: must be a time after the current 0 s"),
                                            ("1e9", "beyond the end of script cobra.xml")])
def test_run_cli_until_errors_write_nothing(cli, tmp_path, until, message):
    r = cli("run", "cobra", "--until", until, "--quiet", cwd=tmp_path)
    assert r.returncode == 2 and message in r.stderr and r.stderr.count("\n") == 1
    assert "wrote" not in r.stdout and list(tmp_path.iterdir()) == []


def test_a_jsbsim_failure_in_a_script_is_a_failed_run_not_a_traceback(tmp_path):
    """A script event that makes JSBSim raise (a trim of the control-less ball) ends the run as "failed"."""
    path = tmp_path / "bad_trim.xml"
    path.write_text('<?xml version="1.0"?><runscript name="bad"><use aircraft="ball" initialize="reset00"/>'
                    '<run start="0" end="1" dt="0.01"><event name="trim"><condition>simulation/sim-time-sec ge 0.5'
                    '</condition><set name="simulation/do_simple_trim" value="1"/></event></run></runscript>')
    from pyjsb_highalpha.core.errors import DivergenceWarning, RunWarning

    with pytest.warns(RunWarning, match="run failed: .*TrimFailureError") as w:
        res = Simulation.from_script(path, root=STOCK, hooks=None).run()
    assert not any(issubclass(x.category, DivergenceWarning) for x in w)    # failed, not diverged
    assert res.status == "failed" and not res.ok
    assert "JSBSim TrimFailureError" in res.error and res.events[-1].name == "failed"
    assert res.time[-1] == pytest.approx(0.49, abs=1e-12)  # the data up to the failure (the frame ending at 0.5 s) are kept


def test_hooks_come_from_a_registry_that_entry_points_extend(monkeypatch):
    """Built-in hooks and a second package's entry points both reach default_hooks()."""
    from importlib import metadata

    from pyjsb_highalpha.sim import hooks as H

    class EP:
        name, value = "sine", "tests_sine_hook:SineHook"

    fake = type(sys)("tests_sine_hook")
    fake.SineHook = SineHook
    monkeypatch.setitem(sys.modules, "tests_sine_hook", fake)
    real = metadata.entry_points
    monkeypatch.setattr(metadata, "entry_points",
                        lambda group=None: [EP()] if group == H.ENTRY_POINT_GROUP else real(group=group))
    H.reset_registry()
    try:
        names = [c.__name__ for c in H.hook_types()]
        assert names[:2] == ["UnsteadyAero", "ChuteHook"] and "SineHook" in names
    finally:
        H.reset_registry()
    monkeypatch.undo()
    assert [c.__name__ for c in H.hook_types()] == ["UnsteadyAero", "ChuteHook"]


def test_a_bad_hook_entry_point_is_a_clear_error(monkeypatch):
    from importlib import metadata

    from pyjsb_highalpha.core.errors import HookError
    from pyjsb_highalpha.sim import hooks as H

    class EP:
        name, value = "broken", "no_such_module_xyz:Hook"

    real = metadata.entry_points
    monkeypatch.setattr(metadata, "entry_points",
                        lambda group=None: [EP()] if group == H.ENTRY_POINT_GROUP else real(group=group))
    H.reset_registry()
    try:
        with pytest.raises(HookError, match="hook entry point broken = 'no_such_module_xyz:Hook' cannot be loaded"):
            H.hook_types()
    finally:
        H.reset_registry()


def test_root_is_resolved_when_called(monkeypatch, tmp_path):
    """Changing pyjsb_highalpha.core.paths.ROOT reaches every default root (no root=ROOT captured at import)."""
    from pyjsb_highalpha.core import paths
    from pyjsb_highalpha.core.errors import UnknownAircraftError

    monkeypatch.setattr(paths, "ROOT", tmp_path)
    with pytest.raises(UnknownAircraftError, match=f"no {tmp_path}/aircraft/f16ha/f16ha.xml"):
        Simulation("f16ha")
    with pytest.raises(UnknownScriptError, match=str(tmp_path / "scripts")):
        Simulation.from_script("cobra")


# ---------------------------------------------------------------------------
# issue 20: settings win over the script, the first row is the trimmed state, loud divergence,
# hooks=["default", ...], bounds that do not depend on imports, run --quiet/--list/Ctrl-C
# ---------------------------------------------------------------------------
XCG = "inertia/xcg-frac-cbar"


def _cobra_peak(**set_):
    sim = Simulation.from_script("cobra", settings=set_)
    res = sim.run()
    return float(np.max(res["aero/alpha-deg"])), res, sim


def _separate_trim(xcg, init="init_cobra_9g", settings=None):
    """An entry trimmed on its own: f16ha, ``init``, cg ``xcg``, JSBSim's longitudinal trim, no hooks."""
    from pyjsb_highalpha.core.paths import ROOT
    from pyjsb_highalpha.fdm.loading import load_aircraft

    fdm = load_aircraft("f16ha", ROOT, 1 / 120)
    fdm.load_ic(init, True)
    fdm[XCG] = xcg
    for k, v in (settings or {}).items():
        fdm[k] = v
    fdm.run_ic()
    fdm["simulation/do_simple_trim"] = 0
    return fdm


@pytest.mark.slow
def test_a_setting_wins_over_the_scripts_initialisation_event():
    """cobra.xml sets the cg to 0.36 in its t = 0 trim event: the user's cg replaces it there (issue 20).

    Before, every cg gave the script's own flight.  With the tail stopped at -20 deg (issue 23) only the
    script's 0.36 passes 85 deg (88.1); 0.35 peaks at 82.3, 0.33 at 67.1, 0.30 at 76.1 deg.
    """
    script = Path(Simulation.from_script("cobra", hooks=None).script)
    before = script.read_bytes()
    p30, r30, s30 = _cobra_peak(**{XCG: 0.30})
    p33, _, _ = _cobra_peak(**{XCG: 0.33})
    p35, _, _ = _cobra_peak(**{XCG: 0.35})
    p36, r36, _ = _cobra_peak(**{XCG: 0.36})
    plain, r0, _ = _cobra_peak()
    assert s30.replaced == (("trim", XCG),) and r30.settings == {XCG: 0.30}
    assert p36 == plain and np.array_equal(r36.data, r0.data)       # the script's own value: the same flight
    assert max(p30, p33) < p35 < 85.0 < p36                             # each cg its own flight
    assert script.read_bytes() == before                               # a copy was loaded, the file is as it was
    # the trim was done at the user's cg: the first row is the trim at 0.30
    trim30 = _separate_trim(0.30, settings={"fcs/elevator/min-deg": -20.0})      # as the script's trim event
    assert r30["aero/alpha-deg"][0] == pytest.approx(trim30["aero/alpha-deg"], abs=1e-9)
    with pytest.raises(InputError, match=r"inertia/xcg-frac-cbar = 5 is outside its valid range \[0, 1\]"):
        Simulation.from_script("cobra", settings={XCG: 5.0})


def test_run_set_reaches_the_cobra(cli, tmp_path):
    r = cli("run", "cobra", "--set", f"{XCG}=0.30", "--out", "c30.csv", cwd=tmp_path)
    assert r.returncode == 0 and f"--set {XCG}=0.3 replaces the script's value in its event 'trim'" in r.stdout
    res = Result.from_csv(tmp_path / "c30.csv")
    # at cg 0.30 the -20 deg tail stalls the pull out near alpha 48 deg (the script's cg 0.36: 88 deg by 4.3 s)
    assert float(np.max(res["aero/alpha-deg"][res.time < 6.0])) < 60.0


def test_a_setting_that_a_later_event_overrides_is_refused(cli, tmp_path):
    with pytest.raises(InputError, match=r"fcs/throttle-cmd-norm=0\.5: script cobra.xml sets fcs/throttle-cmd-norm "
                                         r"in its event 'pull' \(line \d+, at t = 2 s\), which would override"):
        Simulation.from_script("cobra", settings={"fcs/throttle-cmd-norm": 0.5})
    r = cli("run", "cobra", "--set", "fcs/throttle-cmd-norm=0.5", "--quiet", cwd=tmp_path)
    assert r.returncode == 2 and r.stderr.count("\n") == 1 and "event 'pull'" in r.stderr
    assert list(tmp_path.iterdir()) == []


def test_a_batch_case_gets_the_same_settings_rule():
    """Sweep cases go through Simulation: a cg grid on the Cobra is not flat, and check_study refuses a conflict."""
    from pyjsb_highalpha.batch.run import check_study, run_case
    from pyjsb_highalpha.batch.study import Case
    from pyjsb_highalpha.batch.spec import study_from_dict

    peaks = [run_case(Case(index=i, id=f"c{i:05d}", seed=0, variant="", replicate=0, params={XCG: x},
                           script="cobra", metrics=("peak_alpha_deg",)))["peak_alpha_deg"]
             for i, x in enumerate((0.33, 0.36))]
    assert peaks[0] < 70.0 < 85.0 < peaks[1]           # 67.1 and 88.1 deg: the -20 deg tail needs the aft cg
    study = study_from_dict({"name": "s", "script": "cobra", "metrics": ["peak_alpha_deg"],
                             "design": {"kind": "grid", "grid": {"fcs/throttle-cmd-norm": [0.5]}}})
    with pytest.raises(InputError, match="s: fcs/throttle-cmd-norm=0.5: script cobra.xml sets"):
        check_study(study)


def test_the_first_row_is_the_state_after_the_initialisation_events():
    """Row 0 is the trimmed state (it was the initialisation file's alpha 4.0, then 1.73 at the first step)."""
    res = Simulation.from_script("cobra").run(until=0.5)
    a = res["aero/alpha-deg"]
    trim = _separate_trim(0.36, settings={"fcs/elevator/min-deg": -20.0})
    assert res.time[0] == 0.0 and res.time[1] == pytest.approx(1 / 120, abs=1e-9)
    assert a[0] == pytest.approx(trim["aero/alpha-deg"], abs=1e-9)
    assert res["fcs/elevator-pos-deg"][0] == pytest.approx(trim["fcs/elevator-pos-deg"], abs=1e-8)
    assert abs(a[1] - a[0]) < 1e-5                       # trimmed: one 1/120 s step moves alpha by < 1e-5 deg
    assert res["velocities/vt-fps"][0] == pytest.approx(trim["velocities/vt-fps"], rel=1e-12)
    assert [(e.time, e.name) for e in res.events][:1] == [(0.0, "trim")]


def test_the_first_row_of_the_flat_spin_is_an_equilibrium_with_the_hooks():
    """The flat spin's entry trims at alpha 16.9 deg, where the unsteady states are not zero: the trim runs before
    the hooks start (static model = the full model's steady state), so the run starts in equilibrium.

    Before, row 0 was the initialisation file's alpha 7.0 and the trim held the hook states of alpha 7 (a
    spurious increment): alpha 16.953 after the trim, then drifting.
    """
    res = Simulation.from_script("flat_spin").run(until=0.5)
    a = res["aero/alpha-deg"]
    trim = _separate_trim(0.30, "init_flat_spin", {"fcs/direct-mode": 1.0, "aero/asymmetry/cn0": 0.07,
                                                   "aero/asymmetry/shape": 1.0})
    assert 16.0 < a[0] == pytest.approx(trim["aero/alpha-deg"], abs=1e-9)
    assert abs(res["aero/unsteady/cz-dyn"][0]) > 1e-4           # the hook starts at its (non-zero) target
    assert np.max(np.abs(np.diff(a[:13]))) < 1e-4          # steady until the FCS switches to augmented at 0.1 s


def test_a_failing_initialisation_event_is_one_line(tmp_path):
    path = tmp_path / "bad_trim0.xml"
    path.write_text('<?xml version="1.0"?><runscript name="bad"><use aircraft="ball" initialize="reset00"/>'
                    '<run start="0" end="1" dt="0.01"><event name="trim"><condition>simulation/sim-time-sec ge 0'
                    '</condition><set name="simulation/do_simple_trim" value="1"/></event></run></runscript>')
    from pyjsb_highalpha.core.errors import HighAlphaError

    with pytest.raises(HighAlphaError, match="events at its start time 0 s failed: JSBSim TrimFailureError"):
        Simulation.from_script(path, root=STOCK, hooks=None)


class CobraNan(SineHook):
    name = "bad"

    def derivatives(self, x, u):
        return [math.nan]


def test_a_diverged_run_warns_and_can_raise():
    from pyjsb_highalpha.core.errors import DivergenceError, DivergenceWarning

    assert issubclass(DivergenceWarning, RuntimeWarning)
    with pytest.warns(DivergenceWarning, match=r"run diverged: .*cobra.xml: hook 'bad': state test/hook/x = nan"):
        res = Simulation.from_script("cobra", hooks=[CobraNan()]).run()
    assert res.status == "diverged" and "test/hook/x = nan" in res.error and len(res) == 2
    with pytest.raises(DivergenceError, match="test/hook/x = nan"):
        res.raise_for_status()
    ok = Simulation.from_script("cobra", hooks=None).run(until=0.1)
    assert ok.raise_for_status() is ok
    import warnings

    with warnings.catch_warnings():
        warnings.simplefilter("error")
        quiet = Simulation.from_script("cobra", hooks=[CobraNan()]).run(warn=False)     # a sweep reads status
    assert quiet.status == "diverged"


def test_run_cli_reports_a_failed_run_in_one_line_and_exit_3(cli, tmp_path):
    path = tmp_path / "late_trim.xml"
    path.write_text('<?xml version="1.0"?><runscript name="late"><use aircraft="ball" initialize="reset00"/>'
                    '<run start="0" end="1" dt="0.01"><event name="trim"><condition>simulation/sim-time-sec ge 0.5'
                    '</condition><set name="simulation/do_simple_trim" value="1"/></event></run></runscript>')
    r = cli("run", str(path), "--root", str(STOCK), "--no-hooks", "--quiet", "--out", "late.csv", cwd=tmp_path)
    assert r.returncode == 3 and r.stderr.count("\n") == 1, r.stderr      # no warning line besides the error
    assert "error:" in r.stderr and "TrimFailureError" in r.stderr and (tmp_path / "late.csv").is_file()


def test_hooks_default_plus_mine():
    """hooks=["default", Mine()] keeps the unsteady hook (a list without "default" replaces the defaults)."""
    plain = Simulation.from_script("cobra")
    both = Simulation.from_script("cobra", hooks=["default", SineHook()])
    mine = Simulation.from_script("cobra", hooks=[SineHook])
    assert [h.name for h in both.hooks] == ["unsteady", "sine"] and [h.name for h in mine.hooks] == ["sine"]
    peak = {k: float(np.max(s.run()["aero/alpha-deg"])) for k, s in (("plain", plain), ("both", both),
                                                                       ("mine", mine))}
    assert peak["both"] == peak["plain"] > 87.5 > peak["mine"]          # 88.1 and 86.9 deg
    from pyjsb_highalpha.physics.unsteady import UnsteadyAero

    own = Simulation.from_script("cobra", hooks=["default", UnsteadyAero(channels=["cm"])])
    assert [(h.name, h.channels) for h in own.hooks] == [("unsteady", ("cm",))]
    for bad, msg in ((["defualt"], "item 0 is 'defualt'"), (["default", 3], "item 1 is 3"), ("all", "'all'")):
        with pytest.raises(InputError, match=msg):
            Simulation.from_script("cobra", hooks=bad)


def test_a_registered_hook_applies_by_default():
    from pyjsb_highalpha.core.errors import HookError
    from pyjsb_highalpha.sim import hooks as H

    class Registered(SineHook):
        name = "registered"

    H.register_hook(Registered)
    try:
        sim = Simulation.from_script("cobra")
        assert [h.name for h in sim.hooks] == ["unsteady", "registered"]
        assert "test/hook/x" in sim.columns
    finally:
        H.HOOK_TYPES.remove(Registered)
    with pytest.raises(HookError, match="not a Hook subclass"):
        H.register_hook(object)


#: out-of-range settings a user can give flat_spin; the XML file of the model that declares each property's bounds
_BAD_SETTINGS = {"systems/sprs/rocking-inhibit": 5.0, "systems/sprs/rocking-start-s": -5.0,
                 "systems/sprs/enabled": 2.0, XCG: 5.0, "aero/asymmetry/cn0": 5.0, "aero/asymmetry/shape": 7.0,
                 "systems/chute/cd0": 9.0, "aero/unsteady/enabled": 3.0,
                 # declared, before issue 21, only by modules the runner does not import (apps.trainer.session,
                 # analysis.aero, analysis.model, apps.training) or not at all (the script's own properties)
                 "cockpit/input/pedal-norm": 3.0, "aero/surface-override": 2.0, "fcs/pitch/state-hold": 4.0,
                 "systems/scenario/pullout-armed": 2.0, "systems/pilot/recovery-start-s": -5.0,
                 "fcs/limiter/alpha-limit-deg": 120.0, "systems/engine/power-level-pct": 150.0,
                 "fcs/elevator-cmd-norm": 1.5}
_OWNERS = {"systems/sprs/rocking-inhibit": "systems/spin-recovery.xml", XCG: "aircraft/f16ha/Systems/f16ha-config.xml",
           "aero/asymmetry/cn0": "aircraft/f16ha/f16ha-aero.xml", "systems/chute/cd0": "systems/antispin-chute.xml",
           "cockpit/input/pedal-norm": "systems/cockpit.xml", "systems/pilot/recovery-start-s": "scripts/flat_spin.xml",
           "fcs/limiter/alpha-limit-deg": "aircraft/f16ha/Systems/fcs-f16ha-params.xml"}
_PROBE = """
import sys
{imports}
from pyjsb_highalpha import Simulation
from pyjsb_highalpha.core.settings import apply_settings
from pyjsb_highalpha.fdm.declarations import Declarations
from pyjsb_highalpha.fdm.loading import load_script
fdm, _ = load_script("flat_spin")
declared = Declarations.for_script("flat_spin")
for name, value in {bad!r}.items():
    for how in ("Simulation", "apply_settings", "Declarations"):
        try:
            if how == "Simulation":
                Simulation.from_script("flat_spin", settings={{name: value}}, hooks=None)
            elif how == "apply_settings":
                apply_settings(fdm, {{name: value}})
            else:
                declared.check(name, value)
            print(how, name, "ACCEPTED")
        except Exception as exc:
            print(how, name, type(exc).__name__, exc)
"""


@pytest.mark.slow
def test_bounds_do_not_depend_on_what_was_imported():
    """In fresh processes every setting is checked against the bounds the model's XML declares (issues 20, 21).

    The same answer with or without the modules that used to declare properties as an import side effect,
    through the runner, the settings of a loaded model and the declarations of a script read without JSBSim.
    """
    outs = []
    for imports in ("", "import pyjsb_highalpha.apps.reproduce, pyjsb_highalpha.apps.training, "
                        "pyjsb_highalpha.apps.trainer.session, pyjsb_highalpha.analysis.aero, "
                        "pyjsb_highalpha.analysis.model, pyjsb_highalpha.batch.run"):
        r = subprocess.run([sys.executable, "-c", _PROBE.format(imports=imports, bad=_BAD_SETTINGS)],
                           capture_output=True, text=True)
        assert r.returncode == 0, r.stderr
        outs.append(r.stdout.splitlines())
    assert outs[0] == outs[1]
    assert len(outs[0]) == 3 * len(_BAD_SETTINGS)
    for line in outs[0]:
        assert " InputError " in line and "is outside its valid range" in line, line
        how, name = line.split()[:2]
        if name in _OWNERS:
            assert f"declared in {_OWNERS[name]}:" in line, line
    from pyjsb_highalpha.apps import flight_figures
    from pyjsb_highalpha.fdm.declarations import Declarations

    d = Declarations.for_script("flat_spin")[flight_figures.ROCK_INHIBIT]
    assert d.owner == "systems/spin-recovery.xml" and d.bounds == (0.0, 1.0) and d.unit == "1"


@pytest.mark.parametrize("setting", ["systems/sprs/rocking-inhibit=5", "inertia/xcg-frac-cbar=5"])
def test_run_refuses_an_out_of_range_switch_or_cg(cli, tmp_path, setting):
    r = cli("run", "flat_spin", "--set", setting, "--quiet", cwd=tmp_path)
    assert r.returncode == 2 and r.stderr.count("\n") == 1 and "is outside its valid range [0, 1]" in r.stderr
    assert list(tmp_path.iterdir()) == []


def test_run_quiet_prints_only_what_it_wrote(cli, tmp_path):
    r = cli("run", "cobra", "--until", "3", "--quiet", cwd=tmp_path)
    assert r.returncode == 0 and r.stderr == ""
    assert r.stdout.splitlines() == [r.stdout.splitlines()[0]] and r.stdout.startswith("wrote cobra.csv: 361 samples")
    loud = cli("run", "cobra", "--until", "3", cwd=tmp_path)
    assert "event t =    2.008 s  pull" in loud.stdout


def test_run_list_shows_every_script_with_its_description(cli, tmp_path):
    from pyjsb_highalpha.core.paths import ROOT
    from pyjsb_highalpha.fdm.scripts import read_script

    r = cli("run", "--list", cwd=tmp_path)
    assert r.returncode == 0 and r.stderr == ""
    rows = {ln.split()[0]: ln for ln in r.stdout.splitlines()}
    assert {"cobra", "flat_spin", "molniya_pitch_oscillation", "training/td01_spin_correct_recovery.xml"} <= set(rows)
    assert read_script(ROOT / "scripts" / "cobra.xml").description[:40] in rows["cobra"]
    assert list(tmp_path.iterdir()) == []


def test_ctrl_c_keeps_what_was_flown(tmp_path, monkeypatch, capsys):
    """Ctrl-C on run --realtime writes the CSV of what was flown (atomically), says so, exits 130."""
    from pyjsb_highalpha.cli import main
    from pyjsb_highalpha.sim import pacing

    def wait(self, t):
        if t >= 1.0 - 1e-6:                 # a Ctrl-C one simulated second into the flight
            raise KeyboardInterrupt

    monkeypatch.setattr(pacing.RealtimePacer, "wait", wait)
    out = tmp_path / "cobra.csv"
    rc = main(["run", "cobra", "--realtime", "--out", str(out), "--quiet"])
    err = capsys.readouterr().err
    assert rc == 130
    assert err.count("\n") == 1 and "interrupted at t = 1.00 s: wrote what was flown to" in err
    back = Result.from_csv(out)
    assert back.time[0] == 0.0 and back.time[-1] == pytest.approx(1.0, abs=1 / 120)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["cobra.csv"]          # no temporary file left


def test_run_out_in_a_missing_folder_is_refused_clearly(cli, tmp_path):
    r = cli("run", "cobra", "--out", "no/such/cobra.csv", cwd=tmp_path)
    assert r.returncode == 2 and r.stderr.count("\n") == 1
    assert "folder no/such does not exist (run creates no folders" in r.stderr
    assert list(tmp_path.iterdir()) == []
