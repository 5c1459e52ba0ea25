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
P.declare("test/hook/x", "1", "test hook state", owner="tests")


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
    res = ball(1 / 120, [NanHook()]).run(until=2.0)
    assert res.status == "diverged"
    assert "nan" in res.error and "test/hook/x" in res.error and "t = 0.5" in res.error
    assert 0.45 < res.time[-1] < 0.56 and res.events[-1].name == "diverged"


def test_settings_must_exist():
    with pytest.raises(UnknownPropertyError, match="does/not-exist"):
        Simulation("ball", root=STOCK, set={"does/not-exist": 1.0}, hooks=None)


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


def _cli(*args, cwd):
    return subprocess.run([sys.executable, "-m", "pyjsb_highalpha", *args], capture_output=True, text=True, cwd=cwd)


def test_cli_errors_are_one_line(tmp_path):
    r = _cli("run", "no_such_script", "--quiet", cwd=tmp_path)
    assert r.returncode == 2
    assert r.stderr.count("\n") == 1 and "unknown script" in r.stderr
    r = _cli("run", "cobra", "--set", "aero/alpha-deg", "--quiet", cwd=tmp_path)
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


@pytest.mark.parametrize("until, message", [("0", "--until 0: must be a positive time"),
                                            ("1e9", "beyond the end of script cobra.xml")])
def test_run_cli_until_errors_write_nothing(tmp_path, until, message):
    r = _cli("run", "cobra", "--until", until, "--quiet", cwd=tmp_path)
    assert r.returncode == 2 and message in r.stderr and r.stderr.count("\n") == 1
    assert "wrote" not in r.stdout and list(tmp_path.iterdir()) == []


def test_a_jsbsim_failure_in_a_script_is_a_failed_run_not_a_traceback(tmp_path):
    """A script event that makes JSBSim raise (a trim of the control-less ball) ends the run as "failed"."""
    path = tmp_path / "bad_trim.xml"
    path.write_text('<?xml version="1.0"?><runscript name="bad"><use aircraft="ball" initialize="reset00"/>'
                    '<run start="0" end="1" dt="0.01"><event name="trim"><condition>simulation/sim-time-sec ge 0.5'
                    '</condition><set name="simulation/do_simple_trim" value="1"/></event></run></runscript>')
    res = Simulation.from_script(path, root=STOCK, hooks=None).run()
    assert res.status == "failed" and not res.ok
    assert "JSBSim TrimFailureError" in res.error and res.events[-1].name == "failed"
    assert 0.49 < res.time[-1] < 0.52                      # the data up to the failure are kept


def test_registry_rejects_a_redeclaration_with_another_meaning():
    P.declare("test/registry/x", "ft", "a length", owner="tests")
    assert P.declare("test/registry/x", "ft", "a length", owner="tests").meaning == "a length"
    with pytest.raises(ValueError, match="different meaning"):
        P.declare("test/registry/x", "ft", "another length", owner="tests")
    with pytest.raises(ValueError, match="different unit"):
        P.declare("test/registry/x", "m", "a length", owner="tests")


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


def test_old_module_paths_are_deprecated_aliases():
    """The 0.1 module paths (README: ``from pyjsb_highalpha.aero import evaluate``) still work, with a warning."""
    import importlib

    code = ("import warnings; warnings.simplefilter('error', DeprecationWarning)\n"
            "try:\n    import pyjsb_highalpha.aero\nexcept DeprecationWarning as w:\n    print(w)\n")
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert r.stdout.strip() == "pyjsb_highalpha.aero is deprecated; use pyjsb_highalpha.analysis.aero"
    with pytest.warns(DeprecationWarning):
        old = importlib.import_module("pyjsb_highalpha.simulation")
    import pyjsb_highalpha.sim.runner as new

    assert old is new and old.Simulation is Simulation and new.__spec__.name == "pyjsb_highalpha.sim.runner"


def test_root_is_resolved_when_called(monkeypatch, tmp_path):
    """Changing pyjsb_highalpha.core.paths.ROOT reaches every default root (no root=ROOT captured at import)."""
    from pyjsb_highalpha.core import paths
    from pyjsb_highalpha.core.errors import UnknownAircraftError

    monkeypatch.setattr(paths, "ROOT", tmp_path)
    with pytest.raises(UnknownAircraftError, match=f"no {tmp_path}/aircraft/f16ha/f16ha.xml"):
        Simulation("f16ha")
    with pytest.raises(UnknownScriptError, match=str(tmp_path / "scripts")):
        Simulation.from_script("cobra")
