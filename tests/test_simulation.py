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
from pyjsb_highalpha.core.errors import ModelLoadError, UnknownPropertyError, UnknownScriptError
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
