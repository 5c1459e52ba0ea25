"""Attractors found by letting the motion settle, then refined: equilibria and limit cycles.

Where a continuation has nothing to start from -- a stable equilibrium shifted by a small asymmetry, a
large limit cycle far from any Hopf point, the sustained oscillation a flight ends in -- the attractor
is found the way the aircraft finds it, by integrating the motion until it settles, and the result is
then made exact:

* :func:`settle_equilibrium` -- integrate ``dx/dt = f(x, p)`` of a model for a while, then solve
  ``f(x, p) = 0`` by least squares from there (a propeller's torque tilts the equilibria of a
  propeller aircraft into a little sideslip and bank that no symmetric start has);
* :func:`settle_cycle` -- integrate the model to its attractor and cut the final window into cycles
  (:func:`~pyjsb_highalpha.analysis.signals.cycle_stats` of alpha): a :class:`SettledCycle`;
* :func:`refine_cycle` -- the periodic orbit through a settled cycle by single shooting
  (:func:`~pyjsb_highalpha.analysis.cycles.find_cycle`), with its Floquet multipliers;
* :func:`simulated_cycle` -- the same from a JSBSim simulation of the aircraft at frozen altitude
  (:class:`~pyjsb_highalpha.physics.altitude_hold.AltitudeHold`): the Poincare section ``q = 0`` of its
  final window (:func:`~pyjsb_highalpha.analysis.poincare.poincare_section`) and shooting on the model
  from its last state (:func:`simulation_state`).

The oscillatory deep stall and the oscillatory spin of ``reproduce osc-regimes`` and the limit cycles
of the canard aircraft's pitch oscillation (the bifurcation figure of Figs. 22-23) are found this way.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from pyjsb_highalpha.analysis.signals import CycleStats, cycle_stats
from pyjsb_highalpha.core.results import TableResult

__all__ = ["settle_equilibrium", "SettledCycle", "settle_cycle", "refine_cycle", "simulation_state",
           "simulated_cycle", "flown_cycle"]

#: the rigid-body states of an AircraftModel as JSBSim properties (ft/s, rad, rad/s), in its order
_RIGID_PROPS = ("velocities/vt-fps", "aero/alpha-rad", "aero/beta-rad", "velocities/p-rad_sec",
                "velocities/q-rad_sec", "velocities/r-rad_sec", "attitude/phi-rad", "attitude/theta-rad")
#: JSBSim's third-order Adams-Bashforth integrators (value 4) for every rate and position
_AB3 = {f"simulation/integrator/{k}": 4.0 for k in ("rate/rotational", "rate/translational", "position/rotational",
                                                     "position/translational")}


def settle_equilibrium(model, x0, p, *, tol: float = 1e-9, settle_s: float = 30.0, tries: int = 4) -> np.ndarray:
    """An equilibrium of ``model`` at ``p`` near ``x0``: integrate a while, then least squares; repeat.

    Each try integrates ``dx/dt = f(x, p)`` for ``settle_s`` seconds (:func:`scipy.integrate.solve_ivp`,
    RK45, rtol 1e-6, atol 1e-8, steps of at most 0.5 s) and then minimises ``|f(x, p) / scale|``
    (:func:`scipy.optimize.least_squares`, states scaled by ``model.scale``) from where it got; it
    stops when ``max |f| < tol``.  A stable equilibrium is approached by the integration wherever
    its basin is entered; the least squares make it exact.

    Parameters
    ----------
    model : pyjsb_highalpha.analysis.model.AircraftModel
        The model (anything with ``f(x, p)`` and ``scale``).
    x0 : array_like
        Start state, units of the model's states.
    p : float or sequence of float
        Parameter value(s), passed to ``model.f`` as given.
    tol : float
        Largest ``|f|`` accepted, units of the state derivatives.
    settle_s : float
        Integration time of each try, s.
    tries : int
        Number of tries.

    Returns
    -------
    numpy.ndarray
        The equilibrium, or the last integrated state when no try reached ``tol``.
    """
    from scipy.integrate import solve_ivp
    from scipy.optimize import least_squares

    x = np.asarray(x0, float)
    for _ in range(tries):
        x = solve_ivp(lambda t, y: model.f(y, p), (0.0, settle_s), x, rtol=1e-6, atol=1e-8, max_step=0.5).y[:, -1]
        try:
            sol = least_squares(lambda y: model.f(y, p) / model.scale, x, x_scale=model.scale, xtol=1e-15,
                                ftol=1e-15, gtol=1e-15, max_nfev=200)
        except ValueError:            # a trial state outside the data range
            continue
        if np.abs(model.f(sol.x, p)).max() < tol:
            return sol.x
    return x


@dataclass
class SettledCycle(TableResult):
    """A stable limit cycle of a model at one parameter value, by integration to its attractor.

    Attributes
    ----------
    p : float or sequence of float
        The parameter value(s).
    t : numpy.ndarray
        Time over the analysed window, s.
    alpha_deg : numpy.ndarray
        Angle of attack there, deg.
    stats : CycleStats
        Its cycles (:func:`~pyjsb_highalpha.analysis.signals.cycle_stats` of alpha, deg).
    x_start : numpy.ndarray
        The model state at the start of the last whole cycle (a point on the orbit), or the final
        state when there is no whole cycle.
    """

    p: object
    t: np.ndarray
    alpha_deg: np.ndarray
    stats: CycleStats = field(repr=False, default=None)
    x_start: np.ndarray = field(repr=False, default=None)

    def as_dict(self) -> dict:
        """Columns ``time-s, alpha-deg``.

        Returns
        -------
        dict of str to numpy.ndarray
        """
        return {"time-s": self.t, "alpha-deg": self.alpha_deg}


def settle_cycle(model, x0, p, *, until: float = 160.0, window: float = 30.0, rate_hz: float = 200.0) -> SettledCycle:
    """Integrate ``dx/dt = f(x, p)`` from ``x0`` to its attractor and cut the final window into cycles.

    :func:`scipy.integrate.solve_ivp` (RK45, rtol 1e-7, atol 1e-9, steps of at most 0.05 s, dense
    output) to ``until``; alpha (state 1 of an AircraftModel, rad) is sampled at ``rate_hz`` over the
    last ``window`` seconds and cut at the upward crossings of its mean
    (:func:`~pyjsb_highalpha.analysis.signals.cycle_stats`).

    Parameters
    ----------
    model : pyjsb_highalpha.analysis.model.AircraftModel
        The model.
    x0 : array_like
        Start state.
    p : float or sequence of float
        Parameter value(s), passed to ``model.f`` as given.
    until : float
        Integration time, s.
    window : float
        Final part analysed, s.
    rate_hz : float
        Sampling rate of the window, Hz.

    Returns
    -------
    SettledCycle
        ``stats.n == 0`` when the motion settled on an equilibrium (no whole cycle).
    """
    from scipy.integrate import solve_ivp

    sol = solve_ivp(lambda t, x: model.f(x, p), (0.0, until), np.asarray(x0, float), rtol=1e-7, atol=1e-9,
                    max_step=0.05, dense_output=True)
    t = np.linspace(until - window, until, int(window * rate_hz) + 1)
    alpha = np.degrees(sol.sol(t)[1])
    st = cycle_stats(t, alpha, t[0], t[-1])
    x_start = sol.sol(st.start_s[-1]) if st.n else sol.y[:, -1]
    return SettledCycle(p, t, alpha, st, np.asarray(x_start))


def refine_cycle(model, cycle: SettledCycle, *, steps: int = 250, tol: float = 1e-7, max_newton: int = 8,
                 samples: int = 100):
    """The periodic orbit through a settled cycle by single shooting (:func:`~pyjsb_highalpha.analysis.cycles.find_cycle`).

    Fixed-step RK4 (``steps`` per period), Broyden updates of the monodromy matrix, Newton tolerance
    ``tol`` (scaled), started from the cycle's ``x_start`` with its mean period.  The defaults close
    the orbit of the second aircraft's pitch oscillation to ~1e-7 of the state scales (a looser 1e-6
    leaves residuals up to ~2e-6, depending on the Broyden path) in about 10 s, with the Floquet
    multipliers of the cycle.

    Parameters
    ----------
    model : pyjsb_highalpha.analysis.model.AircraftModel
        The model of :func:`settle_cycle`.
    cycle : SettledCycle
        An orbit from :func:`settle_cycle` (its start point and period seed the Newton iteration).
    steps : int
        Runge-Kutta steps per period.
    tol : float
        Newton tolerance on the step, relative.
    max_newton : int
        Largest number of Newton iterations.
    samples : int
        Points of the returned orbit.

    Returns
    -------
    pyjsb_highalpha.analysis.cycles.Cycle
        ``success`` False (the reason in ``message``) when the shooting does not converge.
    """
    from pyjsb_highalpha.analysis.continuation_options import ContinuationOptions
    from pyjsb_highalpha.analysis.cycles import find_cycle

    return find_cycle(model, cycle.x_start, cycle.p, cycle.stats.period, method="rk4", steps=steps,
                      monodromy="broyden", options=ContinuationOptions(tol=tol, max_newton=max_newton),
                      samples=samples)


def simulation_state(sim) -> np.ndarray:
    """The AircraftModel state of a running simulation: the rigid body, then the first hook's states.

    Parameters
    ----------
    sim : pyjsb_highalpha.sim.runner.Simulation
        A simulation whose first hook is the unsteady hook (the hook states an AircraftModel with
        the default hooks carries, in its order).

    Returns
    -------
    numpy.ndarray
        ``(V ft/s, alpha, beta, p, q, r, phi, theta (rad, rad/s), hook states...)``.
    """
    f = sim.fdm
    return np.array([f[n] for n in _RIGID_PROPS] + list(sim.hooks[0].x))


def _held_altitude_flight(model, ic, settings, dt, root):
    """The simulation both cycle checks fly: ``model``'s aircraft from ``ic`` with the unsteady hook and
    :class:`~pyjsb_highalpha.physics.altitude_hold.AltitudeHold` at ``model.h_ft``, direct surface commands,
    ``settings`` and JSBSim's AB3 integrators when ``dt < 1/300`` s."""
    from pyjsb_highalpha.physics.altitude_hold import AltitudeHold
    from pyjsb_highalpha.physics.unsteady import UnsteadyAero
    from pyjsb_highalpha.sim.runner import Simulation

    integ = _AB3 if dt < 1.0 / 300.0 else {}
    return Simulation(model.aircraft, ic=ic, dt=dt, root=root, settings={**settings, "fcs/direct-mode": 1.0, **integ},
                      hooks=[UnsteadyAero(), AltitudeHold(model.h_ft)])


def simulated_cycle(model, x0, p, settings, *, until, dt, window, steps=200, root=None) -> dict:
    """Fly ``model``'s aircraft from ``x0`` at frozen altitude; section its attractor; refine it by shooting.

    The simulation (the unsteady hook and :class:`~pyjsb_highalpha.physics.altitude_hold.AltitudeHold`
    at ``model.h_ft``, direct surface commands, JSBSim's AB3 integrators when ``dt < 1/300`` s) runs to
    ``until``; the Poincare section ``q = 0`` (upwards) of its last ``window`` seconds gives the
    return map; :func:`~pyjsb_highalpha.analysis.cycles.find_cycle` (rk4, ``steps`` per period,
    Broyden monodromy, at most 25 Newton iterations to 1e-6) starts from the last simulated state
    (:func:`simulation_state`) with the mean return time.

    Parameters
    ----------
    model : pyjsb_highalpha.analysis.model.AircraftModel
        The model (one parameter), ``fcs="direct"``.
    x0 : array_like
        Initial state.
    p : float
        Parameter value.
    settings : mapping
        Properties of the simulation (controls, the parameter).
    until, dt, window : float
        End time, frame and analysed final window, s.
    steps : int
        Runge-Kutta steps per period of the shooting.
    root : path-like, optional
        JSBSim root.

    Returns
    -------
    dict
        ``section`` (PoincareSection of alpha deg, p, q, r), ``period_sim`` (s), ``amp_sim`` (alpha deg,
        p, q, r: half peak-to-peak over the window), ``cycle`` (Cycle or None), ``error`` (why no cycle),
        ``t``, ``alpha`` (the window's time history), ``status`` (the run's), ``x_last``.
    """
    from pyjsb_highalpha.analysis.continuation_options import ContinuationOptions
    from pyjsb_highalpha.analysis.cycles import find_cycle
    from pyjsb_highalpha.analysis.poincare import poincare_section
    from pyjsb_highalpha.core.errors import InputError

    sim = _held_altitude_flight(model, model.ic(x0)["ic"], settings, dt, root)
    r = sim.run(until=until)
    t = np.asarray(r["simulation/sim-time-sec"], float)
    w = t > t[-1] - window
    X = np.column_stack([r["aero/alpha-deg"][w], r["velocities/p-rad_sec"][w], r["velocities/q-rad_sec"][w],
                         r["velocities/r-rad_sec"][w]])
    ps = poincare_section(t[w], X, index=2, value=0.0, direction=+1, state_names=["alpha_deg", "p", "q", "r"])
    out = {"section": ps, "t": t[w], "alpha": X[:, 0], "status": r.status,
           "amp_sim": (X.max(axis=0) - X.min(axis=0)) / 2.0, "cycle": None, "error": ""}
    if len(ps) < 3:
        out.update(period_sim=float("nan"), error="fewer than 3 section crossings: no oscillation")
        return out
    out["period_sim"] = float(np.mean(ps.return_times()))
    out["x_last"] = xs = simulation_state(sim)
    try:
        cyc = find_cycle(model, xs, p, out["period_sim"], options=ContinuationOptions(max_newton=25, tol=1e-6),
                         method="rk4", steps=steps, monodromy="broyden")
    except InputError as exc:
        out["error"] = str(exc)
        return out
    if cyc.success:
        out["cycle"] = cyc
    else:
        out["error"] = cyc.message
    return out


def flown_cycle(model, cycle, settings, *, periods: float = 3.0, dt: float = 1.0 / 480.0, root=None) -> dict:
    """Fly ``model``'s aircraft from a point of a computed periodic orbit; its period and alpha amplitude.

    The check of a cycle against the simulation that the analysis claims to describe: JSBSim (the
    unsteady hook and :class:`~pyjsb_highalpha.physics.altitude_hold.AltitudeHold` at ``model.h_ft``,
    direct surface commands, JSBSim's AB3 integrators when ``dt < 1/300`` s) starts at ``cycle.x0`` --
    the rigid-body state and the hook's dynamic states -- and flies ``periods`` periods.  The flight is
    cut at the upward crossings of alpha through the orbit's mid-range ``(alpha_min + alpha_max) / 2``
    (interpolated linearly between frames); each whole cycle gives a period and a half peak-to-peak
    alpha amplitude.  An unstable orbit is left at the rate of its largest multiplier (``|mu|^k`` after
    ``k`` periods), so a few periods compare it too.  The simulation keeps the Earth's rotation, whose
    heading-dependent terms ``model`` averages out (``earth_rate="mean"``): a small periodic forcing.

    Parameters
    ----------
    model : pyjsb_highalpha.analysis.model.AircraftModel
        The model the cycle is of (one parameter), ``fcs="direct"``.
    cycle : pyjsb_highalpha.analysis.cycles.Cycle
        The orbit (``x0``, ``period``, ``p``, ``x_min``/``x_max``, ``amplitude``), e.g.
        ``CycleBranch.cycle(i)``.
    settings : mapping
        Properties of the simulation besides the parameter (the model's held controls, cg,
        asymmetry); the parameter is set to ``cycle.p``.
    periods : float
        Flight time in periods of the orbit.
    dt : float
        Frame, s.
    root : path-like, optional
        JSBSim root.

    Returns
    -------
    dict
        ``period_sim`` (s) and ``amp_sim`` (alpha, deg): means over the whole cycles flown;
        ``periods``, ``amplitudes`` per cycle; ``period_error``, ``amplitude_error``: relative
        differences ``sim / orbit - 1``; ``t``, ``alpha`` (deg) of the flight; ``status`` (the run's);
        ``n_cycles``.  With fewer than two crossings the figures are NaN.
    """
    import math

    d = model.ic(cycle.x0)
    par = dict(zip(model.parameter_names, np.atleast_1d(np.asarray(cycle.p, float)).tolist()))
    sim = _held_altitude_flight(model, d["ic"], {**dict(settings), **par}, dt, root)
    hs = d["hook_states"]
    for h in sim.hooks:                      # the orbit's dynamic states, not the hook's rest state
        if h.state_names and all(n in hs for n in h.state_names):
            h.x = [hs[n] for n in h.state_names]
            h.write_outputs(list(h.x))
    sim.fdm.run_ic()
    for h in sim.hooks:
        if h.state_names and all(n in hs for n in h.state_names):
            h.u = h.read_inputs()
            if hasattr(h, "resample"):
                h.resample()
    r = sim.run(until=float(periods) * float(cycle.period) + 2.0 * dt)
    t = np.asarray(r["simulation/sim-time-sec"], float)
    a = np.asarray(r["aero/alpha-deg"], float)
    mid = math.degrees(0.5 * (float(cycle.x_min[1]) + float(cycle.x_max[1])))
    up = np.flatnonzero((a[:-1] < mid) & (a[1:] >= mid))
    tc = t[up] + (mid - a[up]) / (a[up + 1] - a[up]) * (t[up + 1] - t[up])
    per = np.diff(tc)
    amps = np.array([(a[i:j + 2].max() - a[i:j + 2].min()) / 2.0 for i, j in zip(up[:-1], up[1:])])
    out = {"t": t, "alpha": a, "status": r.status, "n_cycles": int(per.size), "periods": per, "amplitudes": amps}
    if per.size == 0:
        out.update(period_sim=float("nan"), amp_sim=float("nan"), period_error=float("nan"),
                   amplitude_error=float("nan"))
        return out
    amp_orbit = math.degrees(float(cycle.amplitude[1]))
    out["period_sim"] = float(np.mean(per))
    out["amp_sim"] = float(np.mean(amps))
    out["period_error"] = out["period_sim"] / float(cycle.period) - 1.0
    out["amplitude_error"] = out["amp_sim"] / amp_orbit - 1.0
    return out
