"""Loading JSBSim models and scripts with clear errors and quiet output.

JSBSim prints its start-up banner and configuration through a logger; this
module installs :class:`CollectingLogger`, which keeps warnings and errors so
that a failure can be reported in one line naming the file and the reason.
"""
from __future__ import annotations

import re
import threading
from pathlib import Path

import jsbsim

from pyjsb_highalpha.core.errors import ModelLoadError
from pyjsb_highalpha.core.paths import ROOT, find_aircraft, find_script

__all__ = ["CollectingLogger", "new_fdm", "load_aircraft", "load_script", "logger", "quiet_after_load"]


_EVENT = re.compile(r"^\s*(.*?) \(Event \d+\) executed at time: ([-+0-9.eE]+)")


class CollectingLogger(jsbsim.FGLogger):
    """JSBSim logger that keeps WARN and above, and prints nothing.

    Script events with ``<notify/>`` that fire are kept in :attr:`events` as
    ``(time, name)`` (JSBSim reports them at INFO level).

    Attributes
    ----------
    records : list of (jsbsim.LogLevel, str)
        Messages of level WARN or higher, oldest first (bounded to 200).
    echo : bool
        Also print records of level WARN and above to stderr.
    """

    def __init__(self, echo: bool = False):
        super().__init__()
        self.records: list = []
        self._cur: list[str] = []
        self._lvl = jsbsim.LogLevel.BULK
        self.echo = echo
        #: "Socket error in Send" messages of JSBSim's network output (receiver absent)
        self.socket_errors = 0
        #: (time, name) of notified script events that fired, oldest first
        self.events: list[tuple[float, str]] = []

    def set_level(self, level):
        self._lvl = level
        self._cur = []

    def file_location(self, filename, line):
        self._cur.append(f"{filename}:{line}: ")

    def message(self, message):
        self._cur.append(message)

    def format(self, fmt):
        pass

    def flush(self):
        if self._lvl == jsbsim.LogLevel.INFO and self._cur:
            m = _EVENT.match("".join(self._cur))
            if m:
                self.events.append((float(m.group(2)), m.group(1)))
                del self.events[:-1000]
        if self._lvl >= jsbsim.LogLevel.WARN and self._lvl != jsbsim.LogLevel.STDOUT:
            text = "".join(self._cur).strip()
            if text.startswith("Socket error"):   # a FlightGear receiver gone away: counted, not kept
                self.socket_errors += 1
            elif text:
                self.records.append((self._lvl, text))
                del self.records[:-200]
                if self.echo:
                    import sys

                    print(f"jsbsim: {text}", file=sys.stderr)
        self._cur = []

    def errors(self) -> list[str]:
        """Messages of level ERROR and FATAL."""
        return [t for lvl, t in self.records if lvl >= jsbsim.LogLevel.ERROR]

    def clear(self):
        self.records.clear()
        self.socket_errors = 0


_local = threading.local()


def logger() -> CollectingLogger:
    """The collecting logger of this thread (installed on first use)."""
    lg = getattr(_local, "logger", None)
    if lg is None:
        lg = _local.logger = CollectingLogger()
        jsbsim.set_logger(lg)
    return lg


def new_fdm(root: Path | str = ROOT, dt: float | None = None) -> jsbsim.FGFDMExec:
    """A fresh, quiet :class:`jsbsim.FGFDMExec` on ``root``."""
    logger()
    fdm = jsbsim.FGFDMExec(str(root))
    # Loaded at JSBSim's default debug level 1 (its messages go to the collecting
    # logger, nothing is printed; a script's <notify/> flags are kept), then run
    # at level 0 (quiet, and 7 % faster per frame): see quiet_after_load.
    if dt is not None:
        fdm.set_dt(dt)
    return fdm


def quiet_after_load(fdm) -> None:
    """Debug level 0 for running; notified script events are still reported."""
    fdm.set_debug_level(0)


def _fail(what: str, lg: CollectingLogger, exc: Exception | None = None) -> ModelLoadError:
    reasons = lg.errors()
    reason = (str(exc).strip() if exc else "") or (reasons[-1] if reasons else "JSBSim reported no reason")
    return ModelLoadError(f"{what}: {' '.join(reason.split())}")


def load_aircraft(name: str, root: Path | str = ROOT, dt: float | None = None) -> jsbsim.FGFDMExec:
    """Load ``aircraft/<name>/<name>.xml`` into a new FDM.

    Raises
    ------
    UnknownAircraftError
        No such aircraft under ``root``.
    ModelLoadError
        JSBSim failed to parse or build the model (message names file and reason).
    """
    path = find_aircraft(name, Path(root))
    lg = logger()
    lg.clear()
    fdm = new_fdm(root, dt)
    try:
        ok = fdm.load_model(name)
    except Exception as exc:  # jsbsim.BaseError and friends
        raise _fail(f"cannot load aircraft {name!r} ({path})", lg, exc) from None
    if not ok:
        raise _fail(f"cannot load aircraft {name!r} ({path})", lg)
    quiet_after_load(fdm)
    return fdm


def load_script(script, root: Path | str = ROOT, dt: float | None = None) -> tuple[jsbsim.FGFDMExec, Path]:
    """Load a JSBSim run script (path or name in ``root/scripts``) into a new FDM."""
    path = find_script(script, Path(root))
    lg = logger()
    lg.clear()
    fdm = new_fdm(root)
    try:
        ok = fdm.load_script(str(path), 0.0 if dt is None else dt)
    except Exception as exc:
        raise _fail(f"cannot load script {path}", lg, exc) from None
    if not ok:
        raise _fail(f"cannot load script {path}", lg)
    quiet_after_load(fdm)
    return fdm, path
