"""Reading JSBSim run scripts: run window and time-triggered events.

Events that carry ``<notify/>`` are reported by JSBSim itself when they fire
(the runner collects them from its logger, with the exact time).  For events
without ``<notify/>`` the runner falls back to this reader: those whose
condition is a plain time test (``simulation/sim-time-sec ge T``) fire at the
first frame with ``t >= T`` and are reported with that time; events triggered
by other conditions and not notified are listed with ``time = nan`` in
:func:`script_events` and do not appear in a result.
"""
from __future__ import annotations

import math
import re
from dataclasses import dataclass
from pathlib import Path

from lxml import etree

from pyjsb_highalpha.core.errors import ModelLoadError

__all__ = ["ScriptInfo", "read_script", "script_end_time", "script_events"]

_TIME_TEST = re.compile(r"^\s*simulation/sim-time-sec\s+(ge|gt|GE|GT|>=|>)\s+([-+0-9.eE]+)\s*$")


@dataclass(frozen=True)
class ScriptInfo:
    """What a run script declares.

    Attributes
    ----------
    path : pathlib.Path
        The script file.
    name : str
        ``<runscript name=...>``.
    aircraft : str
        ``<use aircraft=...>``.
    start, end, dt : float
        Run window and step, s.
    description : str
        ``<description>``, white space folded.
    events : list of (name, time)
        Events with their trigger time when it is a plain time test, else nan.
    """

    path: Path
    name: str
    aircraft: str
    start: float
    end: float
    dt: float
    description: str
    events: tuple


def read_script(path) -> ScriptInfo:
    """Read a run script's aircraft, run window and events.

    Parameters
    ----------
    path : str or pathlib.Path
        The script file.

    Returns
    -------
    ScriptInfo

    Raises
    ------
    ModelLoadError
        Unreadable or malformed XML, or not a run script.
    """
    path = Path(path)
    try:
        doc = etree.parse(str(path))
    except (OSError, etree.XMLSyntaxError) as exc:
        raise ModelLoadError(f"cannot read script {path}: {exc}") from None
    root = doc.getroot()
    run = root.find("run")
    use = root.find("use")
    if run is None or use is None:
        raise ModelLoadError(f"{path}: not a JSBSim run script (needs <use> and <run>)")
    events = []
    for ev in run.iter("event"):
        t = math.nan
        cond = ev.find("condition")
        if cond is not None and cond.text and len(cond) == 0:
            lines = [ln for ln in cond.text.strip().splitlines() if ln.strip()]
            if len(lines) == 1:
                m = _TIME_TEST.match(lines[0])
                if m:
                    t = float(m.group(2))
        events.append((ev.get("name", ""), t))
    desc = root.findtext("description") or ""
    return ScriptInfo(path=path, name=root.get("name", path.stem), aircraft=use.get("aircraft", ""),
                      start=float(run.get("start", 0.0)), end=float(run.get("end", "nan")),
                      dt=float(run.get("dt", "nan")), description=" ".join(desc.split()), events=tuple(events))


def script_end_time(path) -> float:
    """End time of the script's ``<run>``, s.

    Parameters
    ----------
    path : str or pathlib.Path
        The script file.

    Returns
    -------
    float
    """
    return read_script(path).end


def script_events(path) -> tuple:
    """``(name, time)`` of every event (time nan when not a plain time test).

    Parameters
    ----------
    path : str or pathlib.Path
        The script file.

    Returns
    -------
    tuple of (str, float)
    """
    return read_script(path).events
