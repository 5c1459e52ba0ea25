"""Wings-level trimmed flight through JSBSim.

Unknowns: angle of attack, horizontal-tail deflection and throttle; the pitch
attitude follows from theta = alpha + gamma (wings level, beta = 0, no rates).
For each guess the model is put in the state (body velocities from V and alpha,
surfaces through the aerodynamics' override inputs, leading-edge flap on its
schedule, engine power level at its steady value for the throttle) and JSBSim
evaluates every model once; the residuals are JSBSim's own body accelerations
``udot``, ``wdot`` (ft/s^2) and ``qdot`` (rad/s^2), driven to zero by
``scipy.optimize.least_squares`` within the surface and throttle limits.

Command line::

    pyjsb-highalpha trim f16ha --vt-fps 500 --h-ft 15000 [--gamma-deg 0] [--xcg 0.35] [--json]
"""
from __future__ import annotations

import json
import math
from dataclasses import asdict, dataclass

import numpy as np

from pyjsb_highalpha.fdm import fcs
from pyjsb_highalpha.core import properties as P
from pyjsb_highalpha.analysis.aero import XCG
from pyjsb_highalpha.core.errors import InputError, TrimError
from pyjsb_highalpha.fdm.loading import load_aircraft
from pyjsb_highalpha.core.paths import ROOT

__all__ = ["TrimResult", "trim", "add_arguments", "command", "RESIDUAL_TOL"]

#: residual tolerance: ft/s^2 for udot, wdot; rad/s^2 for qdot
RESIDUAL_TOL = 1e-3

_UDOT = P.declare("accelerations/udot-ft_sec2", "ft/s^2", "body x acceleration", owner="jsbsim")
_WDOT = P.declare("accelerations/wdot-ft_sec2", "ft/s^2", "body z acceleration", owner="jsbsim")
_QDOT = P.declare("accelerations/qdot-rad_sec2", "rad/s^2", "pitch acceleration", owner="jsbsim")
_PS = P.declare("atmosphere/P-psf", "lbf/ft^2", "static pressure", owner="jsbsim")
_THR, _THRUST = fcs.THROTTLE_CMD, fcs.ENGINE_THRUST

ALPHA_RANGE = (-10.0, 50.0)
DH_RANGE = (-25.0, 25.0)


@dataclass
class TrimResult:
    """A trimmed wings-level flight condition.

    Attributes
    ----------
    aircraft : str
    vt_fps, h_ft, gamma_deg, xcg : float
        The requested condition (xcg in fractions of cbar).
    alpha_deg, theta_deg, elevator_deg, lef_deg : float
    throttle : float
        0..1.
    thrust_lbs : float
    udot_ft_s2, wdot_ft_s2, qdot_rad_s2 : float
        Residual accelerations at the trim.
    """

    aircraft: str
    vt_fps: float
    h_ft: float
    gamma_deg: float
    xcg: float
    alpha_deg: float
    theta_deg: float
    elevator_deg: float
    lef_deg: float
    throttle: float
    thrust_lbs: float
    udot_ft_s2: float
    wdot_ft_s2: float
    qdot_rad_s2: float

    @property
    def max_residual(self) -> float:
        return max(abs(self.udot_ft_s2), abs(self.wdot_ft_s2), abs(self.qdot_rad_s2))

    def to_dict(self) -> dict:
        return asdict(self)

    def to_json(self) -> str:
        return json.dumps(self.to_dict(), indent=2)

    def __str__(self):
        return (f"trim {self.aircraft}: V = {self.vt_fps:.1f} ft/s, h = {self.h_ft:.0f} ft, gamma = "
                f"{self.gamma_deg:.2f} deg, xcg = {self.xcg:.3f} cbar\n"
                f"  alpha    = {self.alpha_deg:9.4f} deg\n  theta    = {self.theta_deg:9.4f} deg\n"
                f"  elevator = {self.elevator_deg:9.4f} deg\n  lef      = {self.lef_deg:9.4f} deg\n"
                f"  throttle = {self.throttle:9.5f}   (thrust {self.thrust_lbs:.0f} lbf)\n"
                f"  residuals: udot {self.udot_ft_s2:.2e} ft/s^2, wdot {self.wdot_ft_s2:.2e} ft/s^2, "
                f"qdot {self.qdot_rad_s2:.2e} rad/s^2")


def lef_schedule_deg(alpha_deg: float, qbar_psf: float, ps_psf: float) -> float:
    """Leading-edge-flap schedule of the data README, limited to 0..25 deg."""
    return min(25.0, max(0.0, 1.38 * alpha_deg - 9.05 * qbar_psf / ps_psf + 1.45))


def trim(aircraft: str = "f16ha", *, vt_fps: float, h_ft: float, gamma_deg: float = 0.0, xcg: float = 0.35,
         root=ROOT, set=None) -> TrimResult:
    """Trim wings-level flight; :class:`TrimError` when no trim exists.

    Parameters
    ----------
    vt_fps : float
        True airspeed, ft/s.
    h_ft : float
        Altitude above sea level, ft.
    gamma_deg : float
        Flight-path angle, deg (positive climbing).
    xcg : float
        Centre of gravity, fraction of cbar.
    """
    from scipy.optimize import least_squares

    for name, v, lo, hi in (("vt-fps", vt_fps, 50.0, 3000.0), ("h-ft", h_ft, -1000.0, 60000.0),
                            ("gamma-deg", gamma_deg, -60.0, 60.0), ("xcg", xcg, 0.0, 1.0)):
        if not (math.isfinite(v) and lo <= v <= hi):
            raise InputError(f"trim: {name} = {v} is outside [{lo:g}, {hi:g}]")
    fdm = load_aircraft(aircraft, root)
    from pyjsb_highalpha.sim.runner import apply_settings

    apply_settings(fdm, dict(set or {}))
    pm = fdm.get_property_manager()
    udot, wdot, qdot, ps, thrust = P.bind(fdm, [_UDOT, _WDOT, _QDOT, _PS, _THRUST], who="trim")
    qbar = P.node(fdm, P.CORE.QBAR)
    fdm[str(XCG)] = xcg
    fdm["aero/surface-override"] = 1.0
    for s in ("aileron", "rudder"):
        fdm[f"aero/override/{s}-deg"] = 0.0
    has_direct = pm.hasNode("fcs/direct-mode")
    if has_direct:
        fdm["fcs/direct-mode"] = 1.0
    fdm["ic/h-sl-ft"] = h_ft

    def evaluate(x):
        a, dh, thr = (float(v) for v in x)
        ar = math.radians(a)
        fdm["ic/u-fps"] = vt_fps * math.cos(ar)
        fdm["ic/v-fps"] = 0.0
        fdm["ic/w-fps"] = vt_fps * math.sin(ar)
        fdm["ic/theta-deg"] = a + gamma_deg
        fdm["ic/phi-deg"] = 0.0
        fdm["ic/psi-true-deg"] = 0.0
        fdm["ic/p-rad_sec"] = fdm["ic/q-rad_sec"] = fdm["ic/r-rad_sec"] = 0.0
        fdm["aero/override/elevator-deg"] = dh
        fdm["fcs/elevator-cmd-norm"] = dh / 25.0
        fdm[str(_THR)] = thr
        lef = evaluate.lef
        fdm["aero/override/lef-deg"] = lef
        fdm.run_ic()
        # the flap schedule depends on qbar/ps at this state: one fixed-point pass
        lef_new = lef_schedule_deg(a, qbar.get_double_value(), ps.get_double_value())
        if abs(lef_new - lef) > 1e-10:
            evaluate.lef = lef_new
            fdm["aero/override/lef-deg"] = lef_new
            fdm.run_ic()
        return np.array([udot.get_double_value(), wdot.get_double_value(), qdot.get_double_value() * 100.0])

    evaluate.lef = 0.0
    lo = [ALPHA_RANGE[0], DH_RANGE[0], 0.0]
    hi = [ALPHA_RANGE[1], DH_RANGE[1], 1.0]
    best = None
    for x0 in ([3.0, -2.0, 0.3], [8.0, -5.0, 0.5], [15.0, 0.0, 0.8], [1.0, 2.0, 0.1]):
        try:
            sol = least_squares(evaluate, x0, bounds=(lo, hi), x_scale=[5.0, 5.0, 0.3], xtol=1e-14, ftol=1e-14,
                                gtol=1e-14, max_nfev=300)
        except Exception as exc:  # a JSBSim failure in some corner
            raise TrimError(f"trim of {aircraft} failed inside JSBSim: {exc}") from None
        r = evaluate(sol.x)
        if best is None or np.max(np.abs(r)) < best[1]:
            best = (sol.x.copy(), float(np.max(np.abs(r))))
        if best[1] < RESIDUAL_TOL * 0.01:
            break
    x, _ = best
    r = evaluate(x)
    a, dh, thr = (float(v) for v in x)
    res = TrimResult(aircraft=aircraft, vt_fps=vt_fps, h_ft=h_ft, gamma_deg=gamma_deg, xcg=xcg, alpha_deg=a,
                     theta_deg=a + gamma_deg, elevator_deg=dh, lef_deg=evaluate.lef, throttle=thr,
                     thrust_lbs=thrust.get_double_value(), udot_ft_s2=float(r[0]), wdot_ft_s2=float(r[1]),
                     qdot_rad_s2=float(r[2]) / 100.0)
    if res.max_residual > RESIDUAL_TOL:
        limits = []
        if thr >= 1.0 - 1e-6:
            limits.append("throttle at maximum afterburner (not enough thrust)")
        if thr <= 1e-6:
            limits.append("throttle at idle (too much thrust for this descent)")
        if abs(dh) >= 25.0 - 1e-6:
            limits.append("tail at its 25 deg limit (not enough pitch authority)")
        if a >= ALPHA_RANGE[1] - 1e-6:
            limits.append(f"alpha at {ALPHA_RANGE[1]:g} deg (beyond maximum lift)")
        why = "; ".join(limits) or "no combination of alpha, tail and throttle balances the forces"
        raise TrimError(f"no trim for {aircraft} at V = {vt_fps:g} ft/s, h = {h_ft:g} ft, gamma = {gamma_deg:g} deg, "
                        f"xcg = {xcg:g}: {why} (best residual {res.max_residual:.3g})")
    return res


def add_arguments(p):
    p.add_argument("aircraft")
    p.add_argument("--vt-fps", type=float, required=True, help="true airspeed, ft/s")
    p.add_argument("--h-ft", type=float, required=True, help="altitude, ft")
    p.add_argument("--gamma-deg", type=float, default=0.0, help="flight-path angle, deg (default 0)")
    p.add_argument("--xcg", type=float, default=0.35, help="cg, fraction of cbar (default 0.35)")
    p.add_argument("--json", action="store_true", help="print the result as JSON")
    p.add_argument("--set", action="append", metavar="PROP=VALUE")


def command(args) -> int:
    from pyjsb_highalpha.core.settings import parse_set

    res = trim(args.aircraft, vt_fps=args.vt_fps, h_ft=args.h_ft, gamma_deg=args.gamma_deg, xcg=args.xcg,
               set=parse_set(args.set))
    print(res.to_json() if args.json else res)
    return 0
