"""Simulation runner: JSBSim plus per-frame Python hooks, and its results.

>>> sim = Simulation.from_script("cobra")            # doctest: +SKIP
>>> res = sim.run()                                   # doctest: +SKIP
>>> res["aero/alpha-deg"].max(), res.final["velocities/vt-fps"]   # doctest: +SKIP

Frame scheme (see :mod:`pyjsb_highalpha.sim.hooks`): the hook outputs of the
current state are held over the frame, JSBSim advances one step ``dt``, each
hook advances its states over the same step with inputs sampled at both ends
(Heun, second order in the hook state; the airframe/hook coupling is first
order), publishes them, and the recorder samples every recorded property.

Command line::

    pyjsb-highalpha run SCRIPT [--out FILE.csv] [--plot FILE.png] [--no-hooks]
                        [--set PROP=VALUE ...] [--until SECONDS]
                        [--fg HOST:PORT] [--fg-rate HZ] [--realtime]
"""
from __future__ import annotations

import math
import operator
import sys
import time as _time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Mapping, Sequence

import numpy as np

from pyjsb_highalpha.core import properties as P
from pyjsb_highalpha.core.errors import DivergenceError, HighAlphaError, InputError, UnknownPropertyError
from pyjsb_highalpha.sim.hooks import Hook, make_hooks
from pyjsb_highalpha.fdm.loading import load_aircraft, load_script, logger
from pyjsb_highalpha.core.settings import apply_settings
from pyjsb_highalpha.core.paths import ROOT

__all__ = ["RECORDED", "Event", "Result", "Simulation", "apply_settings", "add_arguments", "command"]

C = P.CORE
#: properties every run records, in this order (then hook states, then extras)
RECORDED: tuple[str, ...] = (
    "simulation/sim-time-sec", "aero/alpha-deg", "aero/beta-deg", "velocities/p-rad_sec",
    "velocities/q-rad_sec", "velocities/r-rad_sec", "velocities/vt-fps", "position/h-sl-ft",
    "attitude/phi-deg", "attitude/theta-deg", "attitude/psi-deg", "position/lat-geod-deg",
    "position/long-gc-deg", "accelerations/n-pilot-z-norm", "fcs/elevator-pos-deg", "fcs/aileron-pos-deg",
    "fcs/rudder-pos-deg", "fcs/throttle-cmd-norm",
)
#: recorded when the model has them (used by replay, plots and metrics)
OPTIONAL_RECORDED: tuple[str, ...] = (
    "position/h-agl-ft", "accelerations/n-pilot-x-norm", "accelerations/n-pilot-y-norm", "fcs/lef-pos-deg",
    "propulsion/engine/thrust-lbs", "systems/sprs/mode", "systems/sprs/rocking-active",
)


@dataclass(frozen=True)
class Event:
    """Something that happened during a run.

    Attributes
    ----------
    time : float
        Simulation time, s.
    name : str
        Script event name, or ``"diverged"``, ``"end"``.
    detail : str
        Free text (JSBSim's notification or the error message).
    """

    time: float
    name: str
    detail: str = ""


@dataclass
class Result:
    """Time histories of a run.

    Attributes
    ----------
    columns : list of str
        Recorded JSBSim property names (the CSV header).
    data : ndarray, shape (n_samples, n_columns)
    events : list of Event
    status : str
        ``"completed"`` or ``"diverged"``.
    error : str
        The divergence message ('' when completed).
    source : str
        Script path or aircraft name.
    settings : dict
        Properties set for this run (``--set``).
    """

    columns: list
    data: np.ndarray
    events: list = field(default_factory=list)
    status: str = "completed"
    error: str = ""
    source: str = ""
    settings: dict = field(default_factory=dict)

    def __post_init__(self):
        self._index = {c: i for i, c in enumerate(self.columns)}

    def __getitem__(self, name: str) -> np.ndarray:
        try:
            return self.data[:, self._index[name]]
        except KeyError:
            raise KeyError(f"{name!r} was not recorded (recorded: {', '.join(self.columns)})") from None

    def __contains__(self, name) -> bool:
        return name in self._index

    def __len__(self):
        return self.data.shape[0]

    @property
    def time(self) -> np.ndarray:
        """Simulation time, s."""
        return self["simulation/sim-time-sec"]

    @property
    def final(self) -> dict:
        """Last recorded value of every column."""
        if not len(self):
            return {}
        return dict(zip(self.columns, self.data[-1].tolist()))

    @property
    def ok(self) -> bool:
        return self.status == "completed"

    def as_dict(self) -> dict[str, np.ndarray]:
        """Columns as a mapping name -> array (what plotting and metrics accept)."""
        return {c: self.data[:, i] for i, c in enumerate(self.columns)}

    def to_pandas(self):
        """The time histories as a :class:`pandas.DataFrame` (one column per property)."""
        import pandas as pd

        return pd.DataFrame(self.data, columns=self.columns)

    def to_csv(self, path) -> Path:
        """Write the CSV (header = property names), atomically."""
        from pyjsb_highalpha.core.csvio import write_csv

        return write_csv(path, self.as_dict())

    @classmethod
    def from_csv(cls, path) -> "Result":
        """Read a CSV written by :meth:`to_csv` (errors name the file and row)."""
        from pyjsb_highalpha.analysis.metrics import load_table

        cols = load_table(Path(path))
        data = np.column_stack([cols[c] for c in cols]) if cols else np.empty((0, 0))
        return cls(columns=list(cols), data=data, source=str(path))


def _old_apply_settings(fdm, settings: Mapping[str, float], *, where="--set") -> None:
    """Set properties that must already exist in the model (a typo fails loudly)."""
    pm = fdm.get_property_manager()
    for name, value in settings.items():
        if not pm.hasNode(name):
            raise UnknownPropertyError(f"{where} {name}={value}: property {name!r} does not exist in model "
                                       f"{fdm.get_model_name()!r}")
        if name in P.registry():
            P.check_bounds(name, float(value))
        elif not math.isfinite(float(value)):
            raise InputError(f"{where} {name}={value}: not a finite number")
        fdm[name] = float(value)


class _Progress:
    def __init__(self, total, label, enabled):
        self.total, self.label, self.enabled = total, label, enabled and total and math.isfinite(total)
        self.next = 0.0
        self.t0 = _time.perf_counter()

    def update(self, t):
        if self.enabled and t >= self.next:
            frac = min(1.0, t / self.total)
            bar = "#" * int(30 * frac)
            print(f"\r{self.label} [{bar:<30}] {t:7.1f}/{self.total:.1f} s", end="", file=sys.stderr, flush=True)
            self.next = t + self.total / 50

    def close(self):
        if self.enabled:
            self.update(self.total + 1)
            print(f"  ({_time.perf_counter() - self.t0:.1f} s wall)", file=sys.stderr)


class Simulation:
    """A JSBSim model (aircraft or run script) with its Python hooks.

    Parameters
    ----------
    aircraft : str
        Aircraft name under ``root/aircraft`` (ignored when built with
        :meth:`from_script`).
    root : path-like
        JSBSim root (default :data:`pyjsb_highalpha.ROOT`).
    dt : float
        Time step, s (default 1/120).  Scripts give their own ``dt``; this
        overrides it when given to :meth:`from_script`.
    hooks : "default", None or sequence of Hook
        ``"default"``: every registered hook that applies to the model;
        ``None``: plain JSBSim (quasi-steady aerodynamics).
    set : mapping, optional
        Properties set after loading, before the initial condition is run.
    ic : mapping, optional
        ``ic/...`` properties (aircraft mode), e.g. ``{"ic/vt-fps": 500}``.
    record : sequence of str, optional
        Extra properties to record.
    flightgear : str, optional
        ``"HOST:PORT"``: stream FGNetFDM v24 packets to FlightGear while running.
    fg_rate : float
        FlightGear packet rate, Hz.
    realtime : bool
        Pace the run to the wall clock.
    """

    def __init__(self, aircraft: str = "f16ha", *, root=ROOT, dt: float | None = 1 / 120, hooks="default",
                 set: Mapping[str, float] | None = None, ic: Mapping[str, float] | None = None,
                 record: Sequence[str] | None = None, flightgear: str | None = None, fg_rate: float = 30.0,
                 realtime: bool = False, _script: Path | None = None, **kwargs):
        if kwargs:
            raise TypeError(f"Simulation() got unexpected keyword argument(s): {', '.join(kwargs)}")
        if dt is None and _script is None:
            dt = 1 / 120
        if dt is not None and not (0 < dt <= 0.1):
            raise InputError(f"dt = {dt} s: must be in (0, 0.1]")
        self.root = Path(root)
        self.script = _script
        self.settings = dict(set or {})
        if _script is not None:
            self.fdm, self.script = load_script(_script, self.root, dt)
            self.source = str(self.script)
        else:
            self.fdm = load_aircraft(aircraft, self.root, dt)
            self.source = aircraft
        self.dt = self.fdm.get_delta_t()
        self._fg = None
        if flightgear:
            from pyjsb_highalpha.io.flightgear import _all as fg

            self._fg = fg.attach_live_output(self.fdm, flightgear, fg_rate)   # after dt is set
        self._pacer = None
        if realtime:
            from pyjsb_highalpha.io.flightgear._all import RealtimePacer

            self._pacer = RealtimePacer(1.0)
        apply_settings(self.fdm, self.settings)
        if _script is None:
            apply_settings(self.fdm, dict(ic or {}), where="ic")
        elif ic:
            raise InputError("ic= is for aircraft mode; a script sets its own initial conditions")
        try:
            ok = self.fdm.run_ic()
        except Exception as exc:
            raise HighAlphaError(f"{self.source}: initial condition failed: {exc}") from None
        if ok is False:
            raise HighAlphaError(f"{self.source}: initial condition failed")
        self.hooks: list[Hook] = make_hooks(hooks, self.fdm)
        for h in self.hooks:
            h.start()
        names = list(RECORDED)
        for h in self.hooks:
            names += [s for s in h.state_names if s not in names]
        pm = self.fdm.get_property_manager()
        names += [n for n in OPTIONAL_RECORDED if n not in names and pm.hasNode(n)]
        for n in record or ():
            if n not in names:
                names.append(n)
        missing = [n for n in names if not pm.hasNode(n) and n not in RECORDED]
        if missing:
            raise UnknownPropertyError(f"cannot record {', '.join(missing)}: not in model {self.fdm.get_model_name()!r}")
        self.columns = names
        # a standard column the model lacks (another aircraft) is recorded as NaN
        self._nan = pm.get_node("simulation/pyjsb-highalpha/nan", True)
        self._nan.set_double_value(math.nan)
        self._nodes = [pm.get_node(n, False) if pm.hasNode(n) else self._nan for n in names]
        self._time = pm.get_node("simulation/sim-time-sec", False)
        self._alpha = pm.get_node("aero/alpha-deg", False)
        self._vt = pm.get_node("velocities/vt-fps", False)
        self._buf: list[float] = []
        self._events: list[Event] = []
        self._record()

    @classmethod
    def from_script(cls, path, *, root=ROOT, hooks="default", dt: float | None = None, **kwargs) -> "Simulation":
        """Load a JSBSim run script (path, or name in ``root/scripts``).

        ``dt=None`` keeps the script's own time step.
        """
        return cls(root=root, hooks=hooks, dt=dt, _script=Path(path), **kwargs)

    # ------------------------------------------------------------------
    def __getitem__(self, name):
        return self.fdm[name]

    def __setitem__(self, name, value):
        apply_settings(self.fdm, {name: value})

    @property
    def time(self) -> float:
        return self._time.get_double_value()

    def _record(self):
        self._buf.extend([n.get_double_value() for n in self._nodes])

    def _diagnose(self, row):
        """A recorded value is NaN/inf: raise :class:`DivergenceError` naming it (hooks first)."""
        t = row[0]
        for h in self.hooks:
            h.check(t)
        self._check(t)
        for name, v in zip(self.columns, row):
            if not math.isfinite(v) and self._nodes[self.columns.index(name)] is not self._nan:
                raise DivergenceError(f"{self.source}: {name} = {v} at t = {t:.4f} s", where=name, time=t, value=v)

    def _check(self, t):
        a, v = self._alpha.get_double_value(), self._vt.get_double_value()
        if not (math.isfinite(a) and math.isfinite(v)):
            bad, val = ("aero/alpha-deg", a) if not math.isfinite(a) else ("velocities/vt-fps", v)
            raise DivergenceError(f"{self.source}: {bad} = {val} at t = {t:.4f} s", where=bad, time=t, value=val)

    def run(self, until: float | None = None, *, progress: bool = False) -> Result:
        """Run to the script's end (or ``until`` seconds of simulation time).

        Returns a :class:`Result`; on divergence (NaN, a hook error) the run
        stops and the result holds what was recorded so far with
        ``status == "diverged"`` and the message in ``error``.
        """
        if until is not None and not (until >= 0 and math.isfinite(until)):
            raise InputError(f"until = {until}: must be a non-negative number of seconds")
        fdm, hooks, dt = self.fdm, self.hooks, self.dt
        run = fdm.run
        lg = logger()
        n_ev = len(lg.events)
        t = self.time
        end = until if until is not None else (self._script_end() if self.script else math.inf)
        if not math.isfinite(end):
            raise InputError(f"{self.source}: give until= (seconds): an aircraft run has no end time")
        bar = _Progress(end, Path(self.source).stem, progress)
        pacer = self._pacer
        status, error = "completed", ""
        getters = [n.get_double_value for n in self._nodes]   # column 0 is the time
        buf = self._buf
        extend = buf.extend
        ncol = len(self.columns)
        i_t, i_a, i_v = -ncol, -ncol + 1, -ncol + 6      # time, alpha, airspeed of the last row
        isfinite = math.isfinite
        call = operator.call
        steps = [(h.advance, h.write_outputs, h) for h in hooks]
        checked = [h for h in hooks if not h.checks_itself]
        show = bar.update if bar.enabled else None
        stop = end - 0.5 * dt
        try:
            while t < stop:
                if not run():
                    break
                for advance, write, h in steps:
                    advance(dt)
                    write(h.x)
                extend(map(call, getters))
                t = buf[i_t]
                if not isfinite(buf[i_a] + buf[i_v]):   # alpha, airspeed: the airframe diverged
                    self._diagnose(buf[i_t:len(buf) + i_t + ncol])
                for h in checked:                   # hooks that do not check their states themselves
                    h.check(t)
                if pacer is not None:
                    pacer.wait(t)
                if show is not None:
                    show(t)
        except HighAlphaError as exc:                # DivergenceError, or a hook's own error
            status, error = "diverged", str(exc)
            et = exc.time if isinstance(exc, DivergenceError) and math.isfinite(exc.time) else t
            self._events.append(Event(et, "diverged", error))
        finally:
            bar.close()
        for et, name in lg.events[n_ev:]:
            self._events.append(Event(et, name, "script event"))
        if self.script is not None:
            from pyjsb_highalpha.fdm.scripts import script_events

            for name, et in script_events(self.script):
                if math.isfinite(et) and et <= t + 1e-9 and not any(e.name == name for e in self._events):
                    self._events.append(Event(et, name, "time-triggered script event (no notify)"))
        self._events.sort(key=lambda e: e.time)
        data = np.asarray(self._buf, dtype=float).reshape(-1, len(self.columns))
        return Result(columns=list(self.columns), data=data, events=list(self._events), status=status,
                      error=error, source=self.source, settings=dict(self.settings))

    def _script_end(self) -> float:
        from pyjsb_highalpha.fdm.scripts import script_end_time

        return script_end_time(self.script)


# ----------------------------------------------------------------------------
# command line
# ----------------------------------------------------------------------------
def add_arguments(p):
    p.add_argument("script", nargs="?", default="cobra",
                   help="JSBSim run script: a path or a name in the package's scripts/ (default: cobra)")
    p.add_argument("--out", type=Path, help="CSV of the recorded time histories (default: SCRIPT.csv)")
    p.add_argument("--plot", type=Path, help="PNG of the paper-style time-history panels")
    p.add_argument("--no-hooks", action="store_true", help="plain JSBSim: quasi-steady aerodynamics, no chute line dynamics")
    p.add_argument("--set", action="append", metavar="PROP=VALUE", help="set a property after loading (repeatable)")
    p.add_argument("--until", type=float, help="stop after this many seconds of simulation time")
    p.add_argument("--record", action="append", metavar="PROP", help="record an extra property (repeatable)")
    p.add_argument("--fg", metavar="HOST:PORT", help="stream FGNetFDM v24 packets to FlightGear")
    p.add_argument("--fg-rate", type=float, default=30.0, metavar="HZ", help="FlightGear packet rate (default 30)")
    p.add_argument("--realtime", action="store_true", help="pace the run to the wall clock")
    p.add_argument("--quiet", action="store_true", help="no progress bar, no metrics")


def command(args) -> int:
    from pyjsb_highalpha.core.settings import parse_set

    settings = parse_set(args.set)
    sim = Simulation.from_script(args.script, hooks=None if args.no_hooks else "default", set=settings,
                                 record=args.record, flightgear=args.fg, fg_rate=args.fg_rate,
                                 realtime=args.realtime)
    res = sim.run(until=args.until, progress=not args.quiet and sys.stderr.isatty())
    out = args.out or Path(Path(sim.source).stem + ".csv")
    res.to_csv(out)
    if args.plot:                      # every file first, then the report
        from pyjsb_highalpha.io.plots._all import plot_time_history

        plot_time_history(res.as_dict(), layout="paper", out=args.plot, title=Path(sim.source).stem)
    print(f"wrote {out}: {len(res)} samples x {len(res.columns)} properties, "
          f"t = {res.time[0]:.2f}..{res.time[-1]:.2f} s, hooks: {', '.join(h.name for h in sim.hooks) or 'none'}")
    if args.plot:
        print(f"wrote {args.plot}")
    for ev in res.events:
        print(f"  event t = {ev.time:8.3f} s  {ev.name}")
    if not args.quiet:
        from pyjsb_highalpha.analysis.metrics import flight_metrics, format_metrics

        print(format_metrics(flight_metrics(res.as_dict())))
    if not res.ok:
        print(f"pyjsb-highalpha run: error: {res.error} (recorded data up to there written to {out})",
              file=sys.stderr)
        return 3
    return 0
