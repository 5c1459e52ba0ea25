"""The run scripts: their header comments agree with their events, the settings rule, the hooks guide runs."""
from __future__ import annotations

import contextlib
import io
import math
import re
from pathlib import Path

import pytest
from lxml import etree

from pyjsb_highalpha.core.errors import InputError
from pyjsb_highalpha.core.paths import ROOT
from pyjsb_highalpha.fdm.scripts import read_script, settings_plan

SCRIPTS = sorted((ROOT / "scripts").rglob("*.xml"))


def _header(path: Path) -> str:
    """The comment before ``<runscript>``."""
    text = path.read_text()
    m = re.search(r"<!--(.*?)-->", text[: text.index("<runscript")], re.S)
    return m.group(1) if m else ""


def _run_properties(path: Path) -> dict:
    run = etree.parse(str(path)).getroot().find("run")
    return {(p.text or "").strip(): float(p.get("value")) for p in run.findall("property")}


@pytest.mark.parametrize("path", SCRIPTS, ids=lambda p: str(p.relative_to(ROOT / "scripts")))
def test_the_header_comment_agrees_with_the_script(path):
    """Every "t = N s" of the header is an event time (or a time property the events or systems use),
    every "PROP ... (X by default" is the run property's value, and the flight's length is the run's.

    The Molniya-1 header said push at 70 s, stick -0.55 and 90 s; the script does 85 s, -0.52, 100 s.
    """
    info = read_script(path)
    head = _header(path)
    props = _run_properties(path)
    times = {ev.time for ev in info.events if math.isfinite(ev.time)}
    times |= {v for k, v in props.items() if k.endswith("-s")}        # recovery-start-s, deploy-at-s, push-time-s
    for said in re.findall(r"\bt = (\d+(?:\.\d+)?) s\b", head):
        assert any(abs(float(said) - t) < 1e-9 for t in times), f"{path.name}: header says t = {said} s, " \
                                                               f"the events are at {sorted(times)}"
    for prop, said in re.findall(r"(systems/[\w/-]+)[\s,(]+(-?\d+(?:\.\d+)?) by default", head):
        assert props.get(prop) == float(said), f"{path.name}: header says {prop} {said} by default, " \
                                               f"the script {props.get(prop)}"
    first = head.strip().split("\n\n")[0]
    m = re.search(r"(?:\(|, |; )(\d+) s\)\.", first)            # "(100 s)." "(Fig. 17, 60 s)."
    if m:
        assert float(m.group(1)) == info.end, f"{path.name}: header says {m.group(1)} s, the run ends at {info.end}"


def test_the_settings_rule_on_the_cobra():
    info = read_script(ROOT / "scripts" / "cobra.xml")
    trim = next(ev for ev in info.events if ev.name == "trim")
    pull = next(ev for ev in info.events if ev.name == "pull")
    assert trim.initial and trim.time == 0.0 and "inertia/xcg-frac-cbar" in trim.set_properties
    assert not pull.initial and pull.time == 2.0 and "fcs/throttle-cmd-norm" in pull.set_properties
    assert settings_plan(info, {"aero/asymmetry/cn0": 0.1}).text is None          # nothing to replace: the file
    plan = settings_plan(info, {"inertia/xcg-frac-cbar": 0.3})
    assert plan.replaced == (("trim", "inertia/xcg-frac-cbar"),)
    copy = etree.fromstring(plan.text)
    sets = {s.get("name"): s.get("value") for s in copy.find("run").find("event").findall("set")}
    assert sets == {"inertia/xcg-frac-cbar": "0.3", "fcs/elevator/min-deg": "-20.0", "simulation/do_simple_trim": "0"}
    with pytest.raises(InputError, match="in its event 'pull'"):
        settings_plan(info, {"fcs/throttle-cmd-norm": 0.5})


def test_an_event_with_a_delay_or_a_flight_condition_is_not_an_initialisation_event(tmp_path):
    path = tmp_path / "s.xml"
    path.write_text('<?xml version="1.0"?><runscript name="s"><use aircraft="ball" initialize="reset00"/>'
                    '<run start="0" end="1" dt="0.01">'
                    '<event name="late"><condition>simulation/sim-time-sec ge 0</condition><delay>0.5</delay>'
                    '<set name="a/b" value="1"/></event>'
                    '<event name="when"><condition>position/h-sl-ft lt 100</condition><set name="a/c" value="1"/>'
                    '</event></run></runscript>')
    info = read_script(path)
    assert [(e.name, e.initial) for e in info.events] == [("late", False), ("when", False)]
    with pytest.raises(InputError, match="event 'late'"):
        settings_plan(info, {"a/b": 2.0})
    with pytest.raises(InputError, match="event 'when' .*on a flight condition"):
        settings_plan(info, {"a/c": 2.0})


@pytest.mark.slow
def test_the_hooks_guide_example_runs_and_prints_what_it_says():
    """docs/hooks.md: the worked example's code block runs and prints the figures the page quotes."""
    doc = (ROOT / "docs" / "hooks.md").read_text()
    code = re.search(r"## A worked example.*?```python\n(.*?)```", doc, re.S).group(1)
    quoted = re.search(r"prints `(.*?)`", doc).group(1)
    out = io.StringIO()
    with contextlib.redirect_stdout(out):
        exec(compile(code, "docs/hooks.md", "exec"), {"__name__": "hooks_example"})
    assert out.getvalue().strip() == quoted
