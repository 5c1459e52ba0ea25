"""Simulation runner: JSBSim plus per-frame Python hooks.

>>> from pyjsb_highalpha import Simulation
>>> sim = Simulation.from_script("cobra")            # doctest: +SKIP
>>> res = sim.run()                                   # doctest: +SKIP
>>> res["aero/alpha-deg"].max(), res.final["velocities/vt-fps"]   # doctest: +SKIP

Frame scheme (see :mod:`pyjsb_highalpha.sim.hooks` and ``docs/numerics.md``):
the frame's time is set on the grid ``t_0 + n dt`` (JSBSim's own sum of the
steps drifts by ulps, so that a time condition would fire a frame late at
some ``dt``), each hook writes the outputs of its state predicted at the
frame's end, JSBSim advances one step ``dt`` (third-order Adams-Bashforth,
:data:`INTEGRATORS`) and evaluates the models there, each hook advances its
states over the same step with inputs sampled at both ends and publishes
them, and the recorder samples every recorded property.  Airframe, hooks and
their coupling are second order in ``dt`` or better.

Start of a script run: the settings (``settings=``) are applied after loading (the
settings rule of :mod:`pyjsb_highalpha.fdm.scripts`: a setting replaces the
script's value in its initialisation events and is refused when a later event
sets the same property), the initial condition is run, and, when the script has
**initialisation events** (a plain time test at its start time: Cobra's trim),
JSBSim executes them (with any other event whose condition holds) in a frame of
:data:`INIT_STEP` (1 ns, so the airframe does not move) that ends at the start
time.  Then the hooks are bound, a second such
frame evaluates the properties they start from (the unsteady targets; it is run
without hooks too, so that every run starts the same way), the hooks are
started, in steady motion at that state, and :data:`HISTORY_FRAMES` more such
frames fill the airframe's multistep history with derivatives of the flown model
at the start state.  A trim there is thus done
without the hooks, on the static model, which is the full model's steady state
(a Goman-Khrabrov state at its target adds nothing).  (A frame with the
integration suspended would do the evaluation too, but the XML's ``dt = 0``
conventions set the engine and the actuators to their commands: a take-off
would start at full thrust.)  The first recorded
row is that state: the one the run starts from (a trim's result, not the
initialisation file's guess).  Stock JSBSim runs those events in its first
frame, at ``t = dt``.  A script without initialisation events starts as an
aircraft does: from the initial condition, the hooks bound after ``run_ic``, then
the second frame and the history frames.

The result is a :class:`~pyjsb_highalpha.sim.result.Result`; the command line
is :mod:`pyjsb_highalpha.cli.run`.
"""
from __future__ import annotations

import math
import warnings
from pathlib import Path
from typing import Mapping, Sequence


from pyjsb_highalpha.core import properties as P
from pyjsb_highalpha.core.errors import DivergenceError, DivergenceWarning, HighAlphaError, InputError, \
    RunWarning, UnknownAircraftError, UnknownPropertyError
from pyjsb_highalpha.core.paths import find_script, resolve_root
from pyjsb_highalpha.core.progress import Progress
from pyjsb_highalpha.core.settings import apply_settings
# settings are checked against the declarations of the files of the model they apply to
# (pyjsb_highalpha.fdm.declarations), whatever was imported
from pyjsb_highalpha.fdm.declarations import Declarations
from pyjsb_highalpha.fdm.loading import load_aircraft, load_script, logger
from pyjsb_highalpha.fdm.scripts import read_script, settings_plan
from pyjsb_highalpha.sim.hooks import Hook, make_hooks
from pyjsb_highalpha.sim.recorder import Recorder
from pyjsb_highalpha.sim.result import Event, Result

__all__ = ["Simulation", "RECORDED", "INTEGRATORS", "BACKENDS"]

#: the back ends of the hooks that have a native form (``backend=`` of :class:`Simulation`,
#: ``docs/backends.md``): ``"python"`` the Python hooks (the reference, default), ``"native"`` the JSBSim
#: systems generated from the same design (each hook type's :attr:`~pyjsb_highalpha.sim.hooks.Hook.native_switch`)
BACKENDS = ("python", "native")

#: length of the frame in which a script's initialisation events run before the first recorded row, s
INIT_STEP = 1e-9

#: length of the history frames (:data:`HISTORY_FRAMES`), s: short enough that they leave the state the run
#: starts from (a replay from a recorded first row, ``analysis.flight_identification``) unchanged to round-off
HISTORY_STEP = 1e-12

#: frames of :data:`HISTORY_STEP` flown after the hooks are started, before the first recorded row: after
#: them every derivative that third-order Adams-Bashforth uses in the first frame was evaluated with the
#: integration running and the hooks' steady outputs (``docs/numerics.md``, "Multistep start").  The history
#: that ``run_ic`` or a trim leaves holds the derivative of the models evaluated with ``dt = 0``, where the
#: XML's conventions may apply other forces (a trim thrust balance that gives a propeller engine its
#: steady thrust while dt = 0, when the propeller is not at its steady speed at the start)
HISTORY_FRAMES = 3

#: JSBSim's integration schemes of a run (``docs/numerics.md``, issue 25): third-order Adams-Bashforth
#: (4) for the body rates, the velocity, the attitude and the position, instead of JSBSim's default
#: rectangular Euler for the rates and the attitude (first order).  Applied after loading unless the
#: script's ``<run>`` or ``settings=`` gives its own value (the package's scripts give these).
INTEGRATORS: dict[str, float] = {f"simulation/integrator/{k}": 4.0 for k in (
    "rate/rotational", "rate/translational", "position/rotational", "position/translational")}

C = P.CORE
#: properties every run records, in this order (then hook states, then the aircraft's
#: :attr:`~pyjsb_highalpha.aircraft.AircraftSpec.record` extras, then ``record=``)
RECORDED: tuple[str, ...] = (
    "simulation/sim-time-sec", "aero/alpha-deg", "aero/beta-deg", "velocities/p-rad_sec",
    "velocities/q-rad_sec", "velocities/r-rad_sec", "velocities/vt-fps", "position/h-sl-ft",
    "attitude/phi-deg", "attitude/theta-deg", "attitude/psi-deg", "position/lat-geod-deg",
    "position/long-gc-deg", "accelerations/n-pilot-z-norm", "fcs/elevator-pos-deg", "fcs/aileron-pos-deg",
    "fcs/rudder-pos-deg", "fcs/throttle-cmd-norm", "accelerations/Nz",
)


def _spec_record(aircraft: str, root) -> tuple:
    from pyjsb_highalpha.aircraft import AircraftSpec
    from pyjsb_highalpha.core.errors import ModelLoadError

    try:
        return AircraftSpec.load(aircraft, root).record
    except (UnknownAircraftError, ModelLoadError):    # a stock aircraft without a spec
        return ()


class Simulation:
    """A JSBSim model (aircraft or run script) with its Python hooks.

    Parameters
    ----------
    aircraft : str
        Aircraft name under ``root/aircraft`` (ignored when built with
        :meth:`from_script`).
    root : path-like, optional
        JSBSim root (default :data:`pyjsb_highalpha.ROOT`, resolved when called).
    dt : float
        Time step, s (default 1/120).  Scripts give their own ``dt``; this
        overrides it when given to :meth:`from_script`.
    hooks : "default", None or sequence of Hook, Hook classes and "default"
        ``"default"``: every registered hook that applies to the model;
        ``None``: plain JSBSim (quasi-steady aerodynamics); a list: those hooks,
        ``"default"`` in it standing for the default hooks (``["default", Mine()]``);
        a list without ``"default"`` replaces the defaults (``docs/hooks.md``).
    settings : mapping, optional
        Properties set after loading, before the initial condition is run.  For
        a script, a property that the script's initialisation events set gets
        your value there too (so e.g. a trim at t = 0 is done at your cg); one
        that a later event sets is refused (:class:`InputError` naming the event).
    ic : mapping, optional
        ``ic/...`` properties (aircraft mode), e.g. ``{"ic/vt-fps": 500}``.
    record : sequence of str, optional
        Extra properties to record.
    flightgear : str, optional
        ``"HOST:PORT"``: stream FGNetFDM v24 packets to FlightGear while running.
    fg_rate_hz : float
        FlightGear packet rate, Hz.
    realtime : bool
        Pace the run to the wall clock.
    backend : {"python", "native"}
        Who integrates the states of the hooks that have a native form (the Goman-Khrabrov unsteady
        aerodynamics): ``"python"`` (default) the Python hooks; ``"native"`` the JSBSim system the
        aircraft's converter generated from the same design (``docs/backends.md``), switched on by its
        property (``systems/unsteady/backend-native`` = 1) before the initial condition, and those hooks
        are not run (not even with ``hooks=None``, which leaves only the Python hooks out).  A hook without
        a native form (the chute's static line) stays in Python.  Recorded in :attr:`Result.backend`.
    **kwargs
        Any other keyword is rejected with ``TypeError``.

    Attributes
    ----------
    replaced : tuple of (str, str)
        ``(event, property)`` of the script's initialisation-event ``<set>``
        elements whose value ``settings=`` replaced.
    """

    def __init__(self, aircraft: str = "f16ha", *, root=None, dt: float | None = 1 / 120, hooks="default",
                 settings: Mapping[str, float] | None = None, ic: Mapping[str, float] | None = None,
                 record: Sequence[str] | None = None, flightgear: str | None = None, fg_rate_hz: float = 30.0,
                 realtime: bool = False, backend: str = "python", **kwargs):
        _script = kwargs.pop("_script", None)      # from_script's: the script file (not a public parameter)
        if backend not in BACKENDS:
            raise InputError(f"backend = {backend!r}: give one of {', '.join(BACKENDS)}", parameter="backend",
                             value=backend)
        self.backend = backend
        if kwargs:
            raise TypeError(f"Simulation() got unexpected keyword argument(s): {', '.join(kwargs)}")
        if dt is None and _script is None:
            dt = 1 / 120
        if dt is not None and not (0 < dt <= 0.1):
            raise InputError(f"dt = {dt} s: must be in (0, 0.1]", parameter="dt", value=dt)
        if flightgear:                  # the FlightGear target and rate before anything is loaded
            from pyjsb_highalpha.io.flightgear.target import check_rate, parse_target

            parse_target(flightgear, "flightgear")
            check_rate(fg_rate_hz, "fg_rate_hz")
        self.root = resolve_root(root)
        self.script = _script
        self.settings = dict(settings or {})
        self.replaced: tuple = ()
        self._events: list[Event] = []
        self._status, self._error = "completed", ""
        if _script is not None:
            path = find_script(_script, self.root)
            self._info = read_script(path)
            declared = Declarations.for_script(path, self.root)
            for name, value in self.settings.items():     # a value out of range first: the plainer error
                declared.check(name, float(value))
            plan = settings_plan(self._info, self.settings)     # a conflict with a later event: refused now
            self.fdm, self.script = load_script(path, self.root, dt, text=plan.text)
            self.replaced = plan.replaced
            self.source = str(self.script)
            self.aircraft = self._info.aircraft
        else:
            self.fdm = load_aircraft(aircraft, self.root, dt)
            self.source = aircraft
            self._info = None
            self.aircraft = aircraft
        self.dt = self.fdm.get_delta_t()
        self._fg = None
        if flightgear:
            from pyjsb_highalpha.io.flightgear import attach_live_output

            self._fg = attach_live_output(self.fdm, flightgear, fg_rate_hz)   # after dt is set
        self._pacer = None
        if realtime:
            from pyjsb_highalpha.sim.pacing import RealtimePacer

            self._pacer = RealtimePacer(1.0)
        own = self._info.properties if self._info is not None else {}
        apply_settings(self.fdm, {k: v for k, v in INTEGRATORS.items() if k not in self.settings and k not in own})
        apply_settings(self.fdm, self.settings)
        self._native = self._switch_native() if backend == "native" else self._python_only()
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
        init = self._info is not None and any(ev.initial for ev in self._info.events)
        if init:
            self._init_frame()           # the script's initialisation events (a trim: without the hooks)
        self.hooks: list[Hook] = make_hooks(hooks, self.fdm, exclude=self._native)
        # with the hooks bound: evaluates what they start from (their targets); run without hooks too, so that
        # hooks=None starts the same way (a script without initialisation events: as short as the history frames)
        self._init_frame(INIT_STEP if init else HISTORY_STEP)
        for h in self.hooks:            # steady motion at the state the run starts from
            h.start()
        for _ in range(HISTORY_FRAMES):  # the multistep history: derivatives of the flown model, hooks started
            self._init_frame(HISTORY_STEP)
        names = list(RECORDED)
        for h in self.hooks:
            names += [s for s in h.state_names if s not in names]
        for cls in self._native:                 # the states the native back end publishes, same names
            names += [s for s in (cls.native_switch, *cls.native_state_names(self.fdm)) if s not in names]
        pm = self.fdm.get_property_manager()
        names += [n for n in _spec_record(self.aircraft, self.root) if n not in names and pm.hasNode(n)]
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
        self._rec = Recorder(len(names))
        self._record()
        #: time of the first row and frames flown since: frame n ends at ``_t_start + n dt`` (run())
        self._t_start, self._frames = self.time, 0

    def _python_only(self) -> tuple:
        """``backend="python"``: refuse settings that switch a native back end on (both would integrate).

        Returns
        -------
        tuple
            Empty: no hook type is left to a native back end.

        Raises
        ------
        InputError
            ``settings=`` sets a hook's native switch to a non-zero value.
        """
        from pyjsb_highalpha.sim.hooks import hook_types

        for cls in hook_types():
            if cls.native_switch and float(self.settings.get(cls.native_switch, 0.0)) != 0.0:
                raise InputError(f"{self.source}: {cls.native_switch} = {self.settings[cls.native_switch]:g} with "
                                 f"backend = 'python': both back ends would integrate hook {cls.name!r}'s states; "
                                 f"give backend='native' instead", parameter="backend",
                                 value="python")
        return ()

    def _switch_native(self) -> tuple:
        """Switch on the native back end of every hook type that has one for this model (``backend="native"``).

        Returns
        -------
        tuple of type
            The hook types whose states the model now integrates itself (left out of the hooks).

        Raises
        ------
        InputError
            The model has no native back end (no hook type's switch is declared by its XML).
        """
        from pyjsb_highalpha.sim.hooks import hook_types

        pm = self.fdm.get_property_manager()
        native = []
        for cls in hook_types():
            switch = cls.native_switch
            if switch and pm.hasNode(switch) and cls.applies(self.fdm):
                apply_settings(self.fdm, {switch: 1.0})
                native.append(cls)
        if not native:
            raise InputError(f"{self.source}: backend = 'native': model {self.fdm.get_model_name()!r} has no native "
                             f"back end (its XML declares no hook's switch, e.g. systems/unsteady/backend-native; "
                             f"docs/backends.md)", parameter="backend", value="native")
        return tuple(native)

    def _init_frame(self, step: float = INIT_STEP) -> None:
        """One JSBSim frame of ``step`` (s, :data:`INIT_STEP`) that ends at the run's start time (module docstring).

        The script's events whose condition holds fire in it (the first call: the
        initialisation events); the airframe moves by ``step`` of flight.

        Parameters
        ----------
        step : float
            Length of the frame, s (:data:`INIT_STEP`, or :data:`HISTORY_STEP` for the history frames).

        Raises
        ------
        HighAlphaError
            JSBSim failed in them (a trim that finds no trimmed state, ...).
        """
        fdm = self.fdm
        start = self._info.start if self._info is not None else fdm.get_sim_time()
        t0 = start - step
        while t0 + step < start:                 # the frame ends exactly at the start time
            t0 = math.nextafter(t0, math.inf)
        lg = logger()
        fired = lg.collect_events()
        fdm.set_sim_time(t0)
        fdm.set_dt(step)
        try:
            fdm.run()
        except RuntimeError as exc:              # JSBSim's own failures (the trim event, ...)
            if not type(exc).__module__.startswith(("jsbsim", "_jsbsim")):
                raise
            raise HighAlphaError(f"{self.source}: the script's events at its start time {start:g} s failed: "
                                 f"JSBSim {type(exc).__name__}: {' '.join(str(exc).split())}") from None
        finally:
            fdm.set_dt(self.dt)
            fdm.set_sim_time(start)
            lg.stop_events()
        self._events += [Event(start, name, "script event") for _, name in fired]

    def _grid_start(self, n: int) -> float:
        """The time to give JSBSim before frame ``n`` so that the frame ends on the grid ``t_0 + n dt``.

        A few ulps above the grid time, so that a time condition at a grid time fires in that frame
        whatever ``dt`` (JSBSim adds ``dt`` to the time itself; its own running sum drifts by ulps);
        after the frame the time is set to the grid time itself (:meth:`_grid_time`).
        """
        dt = self.dt
        tn = self._t_start + n * dt
        tn += 4.0 * math.ulp(tn)
        t0 = tn - dt
        while t0 + dt < tn:
            t0 = math.nextafter(t0, math.inf)
        return t0

    def _grid_time(self, n: int) -> float:
        """The grid time ``t_0 + n dt`` at which frame ``n`` ends, s."""
        return self._t_start + n * self.dt

    def step(self) -> bool:
        """Fly one frame exactly as :meth:`run` does, for a caller that steps the flight itself (the trainer).

        The frame's time on the grid, the hooks' predicted outputs written, one JSBSim frame, the
        hooks advanced and their states published.  Nothing is recorded or checked.

        Returns
        -------
        bool
            JSBSim's ``run()``: False once a script's end time is passed.
        """
        self._frames += 1
        self.fdm.set_sim_time(self._grid_start(self._frames))
        dt = self.dt
        seen = [h.predict(dt) for h in self.hooks]
        for h, x in zip(self.hooks, seen):
            h.write_outputs(x)
        self._seen = seen            # the hook outputs this frame's accelerations saw (a trainer's rewind)
        ok = self.fdm.run()
        self.fdm.set_sim_time(self._grid_time(self._frames))
        for h in self.hooks:
            h.advance(dt)
            h.write_outputs(h.x)
        return ok

    @classmethod
    def from_script(cls, path, *, root=None, hooks="default", dt: float | None = None, **kwargs) -> "Simulation":
        """Load a JSBSim run script (path, or name in ``root/scripts``).

        Parameters
        ----------
        path : str or path-like
            Script path, or a name in ``root/scripts`` (``"cobra"``).
        root : path-like, optional
            JSBSim root (default :data:`pyjsb_highalpha.ROOT`).
        hooks : "default", None or sequence of Hook, Hook classes and "default"
            As for :class:`Simulation` (``["default", Mine()]``: the defaults plus yours).
        dt : float, optional
            Time step, s; ``None`` keeps the script's own.
        **kwargs
            Any other :class:`Simulation` keyword (``settings``, ``record``, ``flightgear``, ``realtime``...).

        Returns
        -------
        Simulation
        """
        return cls(root=root, hooks=hooks, dt=dt, _script=Path(path), **kwargs)

    # ------------------------------------------------------------------
    def __getitem__(self, name):
        return self.fdm[name]

    def __setitem__(self, name, value):
        apply_settings(self.fdm, {name: value})

    @property
    def time(self) -> float:
        """Current simulation time, s."""
        return self._time.get_double_value()

    @property
    def end_time(self) -> float:
        """End time of the script's ``<run>``, s (``inf`` in aircraft mode)."""
        return self._info.end if self._info is not None else math.inf

    def _record(self):
        self._rec.pending.extend([n.get_double_value() for n in self._nodes])

    def _diagnose(self, row):
        """A recorded value is NaN/inf: raise :class:`DivergenceError` naming it (hooks first)."""
        t = row[0]
        for h in self.hooks:
            h.check(t)
        for name, v, node in zip(self.columns, row, self._nodes):
            if not math.isfinite(v) and node is not self._nan:
                raise DivergenceError(f"{self.source}: {name} = {v} at t = {t:.4f} s", where=name, time=t, value=v)

    def run(self, until: float | None = None, *, progress: bool = False, warn: bool = True) -> Result:
        """Run to the script's end (or to ``until`` seconds of simulation time).

        Parameters
        ----------
        until : float, optional
            Simulation time to stop at, s: after the current time, and not
            beyond a script's end time.  Required in aircraft mode.
        progress : bool
            Draw a progress bar on standard error.
        warn : bool
            Warn when the run does not complete (default); ``False`` for a
            caller that reads ``status`` itself (a sweep).

        Returns
        -------
        Result
            Everything recorded since the start (earlier runs of this
            simulation included) and the script events.  A run that stops early
            returns too, with ``status`` ``"diverged"`` (NaN/inf, a hook's
            error) or ``"failed"`` (JSBSim stopped it, e.g. a trim event
            failed), the message in ``error`` and the record up to there
            (:meth:`Result.raise_for_status` turns it into an exception).

        Raises
        ------
        InputError
            ``until`` not after the current time, beyond the script's end, or missing in aircraft mode.
        KeyboardInterrupt
            Re-raised after the record is closed: :meth:`result` holds what was
            flown (``status == "interrupted"``).

        Warns
        -----
        DivergenceWarning
            The run diverged (``status == "diverged"``), naming the error.
        RunWarning
            JSBSim stopped the run (``status == "failed"``).
        """
        now = self.time
        if until is not None:
            if not math.isfinite(until) or until <= now:
                raise InputError(f"until = {until:g} s: must be a time after the current {now:g} s",
                                 parameter="until", value=until)
            if until > self.end_time + 1e-9:
                raise InputError(f"until = {until:g} s: beyond the end of script {Path(self.source).name} "
                                 f"at {self.end_time:g} s", parameter="until", value=until)
        fdm, hooks, dt = self.fdm, self.hooks, self.dt
        run = fdm.run
        lg = logger()
        fired = lg.collect_events()          # this run's notified script events, however many runs came before
        t = now
        end = until if until is not None else self.end_time
        if not math.isfinite(end):
            raise InputError(f"{self.source}: give until= (seconds): an aircraft run has no end time",
                             parameter="until")
        bar = Progress(end, Path(self.source).stem, enabled=progress)
        pacer = self._pacer
        status, error = "completed", ""
        nodes = self._nodes                                   # column 0 is the time
        get = type(nodes[0]).get_double_value                 # the unbound getter: 25 % cheaper per column
        rec = self._rec
        buf = rec.pending
        extend = buf.extend
        flush_at = rec.flush_at
        flush = rec.flush
        ncol = len(self.columns)
        # time, alpha and airspeed of the last row (standard columns, in RECORDED order)
        i_t, i_a, i_v = (RECORDED.index(c) - ncol for c in (C.TIME.name, C.ALPHA_DEG.name, C.VT.name))
        isfinite = math.isfinite
        steps = [(h.advance, h.write_outputs, h) for h in hooks]
        predictions = [(h.predict, h.write_outputs) for h in hooks]
        set_time = fdm.set_sim_time
        t_start, n = self._t_start, self._frames
        ulp, nextafter, inf = math.ulp, math.nextafter, math.inf
        checked = [h for h in hooks if not h.checks_itself]
        show = bar.update if bar.enabled else None
        stop = end - 0.5 * dt
        self._rec.reserve(int((end - t) / dt) + 2)       # the whole run's rows, allocated once
        try:
            while t < stop:
                # the frame ends on the time grid start + n dt (a few ulps above it, so that a time
                # condition at a grid time fires in that frame whatever dt; JSBSim adds dt itself)
                n += 1                                 # as _grid_start(n), inlined (hot path)
                tg = t_start + n * dt
                tn = tg + 4.0 * ulp(tg)
                t0 = tn - dt
                while t0 + dt < tn:
                    t0 = nextafter(t0, inf)
                set_time(t0)
                for predict, write in predictions:     # the outputs the airframe sees at the frame's end
                    write(predict(dt))
                if not run():
                    break
                set_time(tg)                           # the frame's time is the grid time
                for advance, write, h in steps:
                    advance(dt)
                    write(h.x)
                extend(map(get, nodes))
                t = buf[i_t]
                if not isfinite(buf[i_a] + buf[i_v]):   # alpha, airspeed: the airframe diverged
                    self._diagnose(buf[i_t:len(buf) + i_t + ncol])
                if len(buf) >= flush_at:
                    flush()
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
        except RuntimeError as exc:                  # JSBSim's own failures (a script's trim event, ...)
            if not type(exc).__module__.startswith(("jsbsim", "_jsbsim")):
                raise
            status, error = "failed", f"{self.source}: JSBSim {type(exc).__name__}: {exc} at t = {t:.4f} s"
            self._events.append(Event(t, "failed", error))
        except KeyboardInterrupt:                    # kept: Simulation.result() holds what was flown
            rows = self._rec.array()
            t = float(rows[-1, 0]) if len(rows) else now
            status, error = "interrupted", f"{self.source}: interrupted at t = {t:.4f} s"
            self._events.append(Event(t, "interrupted", error))
        finally:
            self._frames = n
            bar.close()
            lg.stop_events()
        for et, name in fired:
            self._events.append(Event(et, name, "script event"))
        if self.script is not None:
            for ev in self._info.events:          # read once, when the script was loaded
                et = ev.time
                if math.isfinite(et) and now - 1e-9 < et <= t + 1e-9 and not any(e.name == ev.name
                                                                                 for e in self._events):
                    self._events.append(Event(et, ev.name, "time-triggered script event (no notify)"))
        self._events.sort(key=lambda e: e.time)
        self._status, self._error = status, error
        if status == "interrupted":
            raise KeyboardInterrupt
        if status != "completed" and warn:
            cls = DivergenceWarning if status == "diverged" else RunWarning
            what = error if error.startswith(self.source) else f"{self.source}: {error}"
            warnings.warn(f"run {status}: {what} (the result holds the record up to there; see Result.status, "
                          f"Result.error)", cls, stacklevel=2)
        return self.result()

    def result(self) -> Result:
        """Everything recorded so far, as returned by the last :meth:`run`.

        After a :class:`KeyboardInterrupt` in :meth:`run` this is what was flown
        up to the interruption, with ``status == "interrupted"``.

        Returns
        -------
        Result
            ``status`` and ``error`` of the last run (``"completed"`` before any run).
        """
        data = self._rec.array()          # a view: rows already recorded never change, later runs append
        return Result(columns=list(self.columns), data=data, events=list(self._events), status=self._status,
                      error=self._error, source=self.source, settings=dict(self.settings), aircraft=self.aircraft,
                      backend=self.backend)

