"""Virtual wind-tunnel rigs: forced pitch oscillation and steady rotation.

The rig prescribes the kinematic state of an aircraft loaded in JSBSim and
reads the aerodynamic coefficients that JSBSim *plus the unsteady hook*
produce -- the same XML and hook that fly the aircraft.

Forced oscillation (``mode="oscillation"``)
    Pitch oscillation about the centre of gravity at constant airspeed ``V``
    with the flight path fixed, so that ``q = alphadot``::

        alpha(t) = A0 + DA sin(w t),   k = w cbar/(2V)   (reduced frequency)

    Each step sets ``ic/u-fps = V cos(alpha)``, ``ic/w-fps = V sin(alpha)``,
    ``ic/q-rad_sec = alphadot`` and the rig command of alphadot (JSBSim's own
    ``aero/alphadot-rad_sec`` is computed from accelerations and cannot be set:
    the aircraft XML uses ``aero/unsteady/alphadot-rad_sec``, which equals
    ``aero/unsteady/alphadot-cmd-rad_sec`` while ``aero/unsteady/alphadot-override``
    = 1), evaluates the model with ``fdm.run_ic()``, advances the hook with the
    prescribed inputs, writes its states and evaluates again to read
    ``forces/fb?-aero-lbs`` and ``moments/?-aero-lbsft``.  Coefficients are
    forces / (qbar S) and moments / (qbar S cbar) (pitch) or / (qbar S b)
    (roll, yaw), body axes; ``CL`` and ``CD`` are the wind-axis forces for
    beta = 0.

    The step is ``period / m`` with an integer ``m`` (>= 200 and >= 120 per
    second), so that the first-harmonic Fourier sums over whole cycles are
    exact for a trigonometric signal.  Before the analysed ``cycles`` the rig
    runs enough settling cycles for the hook transient to decay below 1e-4
    (8 of the largest ``tau * cbar/2V``).  Components::

        C(t) ~ C0 + C_in sin(w t) + C_out cos(w t)
        in-phase derivative     C_in / DA,           1/rad
        out-of-phase derivative C_out / (k DA),      1/rad (= C_q + C_alphadot)

Steady rotation (``mode="rotary"``)
    Rotation rate ``W`` about the velocity vector at fixed alpha, beta
    (rotary balance): ``p = W cos(alpha) cos(beta)``, ``q = W sin(beta)``,
    ``r = W sin(alpha) cos(beta)``, ``W_hat = W b/(2V)``.  The unsteady
    states are at their steady values (alpha is constant).

Control surfaces are held through the aircraft's override properties
(``aero/surface-override`` = 1 and ``aero/override/*-deg``), bypassing the
FCS, when the aircraft has them.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from pyjsb_highalpha.core.errors import InputError
from pyjsb_highalpha.fdm.loading import load_aircraft
from pyjsb_highalpha.core.paths import ROOT
from pyjsb_highalpha.core.properties import CORE, bind, check_bounds
from pyjsb_highalpha.physics.unsteady import ALPHADOT_CMD, ALPHADOT_OVERRIDE, UnsteadyAero, discover_channels

__all__ = ["Rig", "OscillationResult", "RotaryResult", "Harmonic", "first_harmonic",
           "COEFFICIENTS", "add_arguments", "command"]

#: coefficient name -> (force/moment property, reference length: None, "cbar" or "b")
COEFFICIENTS = {
    "CX": (CORE.FX_AERO, None), "CY": (CORE.FY_AERO, None), "CZ": (CORE.FZ_AERO, None),
    "Cl": (CORE.L_AERO, "b"), "Cm": (CORE.M_AERO, "cbar"), "Cn": (CORE.N_AERO, "b"),
    "CL": (None, None), "CD": (None, None),
}

_OWN = "rig"
# declared once, by the aerodynamics evaluator
from pyjsb_highalpha.analysis.aero import IC as _IC, SURFACE_OVERRIDE, SURFACE_OVERRIDES as OVERRIDES  # noqa: E402


@dataclass
class Harmonic:
    """First-harmonic Fourier components of one coefficient over whole cycles.

    Attributes
    ----------
    mean : float
        C0.
    in_phase, out_phase : float
        C_in, C_out of ``C0 + C_in sin(wt) + C_out cos(wt)``.
    in_phase_deriv : float
        C_in / DA, 1/rad.
    out_phase_deriv : float
        C_out / (k DA), 1/rad.
    """

    mean: float
    in_phase: float
    out_phase: float
    in_phase_deriv: float
    out_phase_deriv: float


def first_harmonic(t, c, omega: float, amp_rad: float, k: float) -> Harmonic:
    """First harmonic of ``c(t)`` sampled uniformly over whole periods (end point excluded)."""
    t = np.asarray(t, float)
    c = np.asarray(c, float)
    s, co = np.sin(omega * t), np.cos(omega * t)
    a = 2.0 * np.mean(c * s)
    b = 2.0 * np.mean(c * co)
    return Harmonic(float(np.mean(c)), float(a), float(b), float(a / amp_rad), float(b / (k * amp_rad)))


@dataclass
class OscillationResult:
    """Forced-oscillation record (analysed cycles only) and its harmonics.

    Attributes
    ----------
    aircraft : str
    coefs : tuple of str
    alpha0_deg, amp_deg, k : float
        Mean angle of attack, amplitude (deg) and reduced frequency.
    vt_fps, time_scale_sec, omega_rad_sec : float
        Airspeed, cbar/(2V) and circular frequency.
    time, alpha_deg, q_rad_sec : ndarray
    values : dict of str -> ndarray
        Coefficient time histories.
    harmonics : dict of str -> Harmonic
    """

    aircraft: str
    coefs: tuple
    alpha0_deg: float
    amp_deg: float
    k: float
    vt_fps: float
    time_scale_sec: float
    omega_rad_sec: float
    time: np.ndarray
    alpha_deg: np.ndarray
    q_rad_sec: np.ndarray
    values: dict = field(default_factory=dict)
    harmonics: dict = field(default_factory=dict)

    def columns(self) -> dict:
        cols = {"time-sec": self.time, "alpha-deg": self.alpha_deg, "q-rad_sec": self.q_rad_sec}
        cols.update(self.values)
        n = len(self.time)
        cols["k"] = np.full(n, self.k)
        cols["vt-fps"] = np.full(n, self.vt_fps)
        cols["time-scale-sec"] = np.full(n, self.time_scale_sec)
        return cols

    def to_pandas(self):
        import pandas as pd

        return pd.DataFrame(self.columns())

    def to_csv(self, path) -> Path:
        return _write_csv(path, self.columns())

    def loop_area(self, coef: str) -> float:
        """Area enclosed by the loop C(alpha) over the analysed cycles per cycle, 1*rad (>0 counter-clockwise)."""
        a = np.radians(self.alpha_deg)
        c = self.values[coef]
        a2 = np.append(a, a[0])
        c2 = np.append(c, c[0])
        n_cyc = max(1, round(self.omega_rad_sec * (len(a) * (self.time[1] - self.time[0])) / (2 * math.pi)))
        return float(0.5 * np.sum(a2[:-1] * c2[1:] - a2[1:] * c2[:-1]) / n_cyc)

    def report(self) -> str:
        lines = [f"{self.aircraft}: alpha = {self.alpha0_deg:g} + {self.amp_deg:g} sin(wt) deg, k = {self.k:g}, "
                 f"V = {self.vt_fps:g} ft/s, w = {self.omega_rad_sec:.4g} rad/s"]
        for c in self.coefs:
            h = self.harmonics[c]
            lines.append(f"  {c}: mean {h.mean:+.5f}  in-phase {h.in_phase:+.5f} ({h.in_phase_deriv:+.4f}/rad)  "
                         f"out-of-phase {h.out_phase:+.5f} ({h.out_phase_deriv:+.4f}/rad)")
        return "\n".join(lines)


@dataclass
class RotaryResult:
    """Steady-rotation (rotary balance) coefficients.

    Attributes
    ----------
    aircraft : str
    coefs : tuple of str
    alpha_deg, beta_deg, vt_fps : float
    omega_rad_sec, omega_hat : ndarray
        Rotation rate about the velocity vector and W b/(2V).
    values : dict of str -> ndarray
    """

    aircraft: str
    coefs: tuple
    alpha_deg: float
    beta_deg: float
    vt_fps: float
    omega_rad_sec: np.ndarray
    omega_hat: np.ndarray
    values: dict = field(default_factory=dict)

    def columns(self) -> dict:
        n = len(self.omega_rad_sec)
        a, b = math.radians(self.alpha_deg), math.radians(self.beta_deg)
        w = self.omega_rad_sec
        cols = {"omega-rad_sec": w, "omega-hat": self.omega_hat,
                "alpha-deg": np.full(n, self.alpha_deg), "beta-deg": np.full(n, self.beta_deg),
                "p-rad_sec": w * math.cos(a) * math.cos(b), "q-rad_sec": w * math.sin(b),
                "r-rad_sec": w * math.sin(a) * math.cos(b)}
        cols.update(self.values)
        return cols

    def to_pandas(self):
        import pandas as pd

        return pd.DataFrame(self.columns())

    def to_csv(self, path) -> Path:
        return _write_csv(path, self.columns())

    def report(self) -> str:
        lines = [f"{self.aircraft}: rotary, alpha = {self.alpha_deg:g} deg, beta = {self.beta_deg:g} deg, V = {self.vt_fps:g} ft/s"]
        for i, w in enumerate(self.omega_rad_sec):
            vals = "  ".join(f"{c} {self.values[c][i]:+.5f}" for c in self.coefs)
            lines.append(f"  W = {w:+.4f} rad/s (W b/2V = {self.omega_hat[i]:+.4f}): {vals}")
        return "\n".join(lines)


def _write_csv(path, cols: dict) -> Path:
    from pyjsb_highalpha.core.csvio import write_csv       # one CSV writer for the package (atomic)

    return write_csv(path, cols)


class Rig:
    """An aircraft held on a virtual rig.

    Parameters
    ----------
    aircraft : str
        Aircraft name under ``root/aircraft``.
    root : path, optional
        JSBSim root.
    vt_fps : float
        Airspeed, ft/s (> 0).
    altitude_ft : float
        Altitude (sets density and qbar only).
    sets : dict, optional
        ``PROP: value`` applied after loading (``--set``); each must exist.
    surfaces : dict, optional
        ``elevator``, ``aileron``, ``rudder``, ``lef`` positions, deg
        (default 0), used through the surface override when the aircraft
        has it.  Setting a non-zero surface on an aircraft without the
        override raises :class:`InputError`.
    hooks : bool
        Drive the unsteady hook (default) or evaluate the model as stock
        JSBSim would (static coefficients).
    """

    def __init__(self, aircraft: str, *, root=ROOT, vt_fps: float = 300.0, altitude_ft: float = 10000.0,
                 sets: dict | None = None, surfaces: dict | None = None, hooks: bool = True):
        if not (vt_fps > 0.0 and math.isfinite(vt_fps)):
            raise InputError(f"rig: airspeed V = {vt_fps} ft/s must be positive")
        check_bounds(CORE.H.name, altitude_ft)
        self.aircraft = aircraft
        self.V = float(vt_fps)
        self.fdm = fdm = load_aircraft(aircraft, root, dt=1.0 / 120.0)
        pm = fdm.get_property_manager()
        for k, v in (sets or {}).items():
            if not pm.hasNode(k):
                raise InputError(f"--set {k}={v:g}: property {k!r} does not exist in model {aircraft!r}")
            fdm[k] = v
        surfaces = dict(surfaces or {})
        unknown = set(surfaces) - set(OVERRIDES)
        if unknown:
            raise InputError(f"rig: unknown surface(s) {', '.join(sorted(unknown))} (known: {', '.join(OVERRIDES)})")
        if pm.hasNode(SURFACE_OVERRIDE.name):
            fdm[SURFACE_OVERRIDE.name] = 1.0
            for s, prop in OVERRIDES.items():
                val = float(surfaces.get(s, 0.0))
                check_bounds(prop.name, val)
                bind(fdm, [prop], who="rig")
                fdm[prop.name] = val
        elif any(v != 0.0 for v in surfaces.values()):
            raise InputError(f"rig: aircraft {aircraft!r} has no {SURFACE_OVERRIDE.name}: surfaces cannot be held")
        self._ic = dict(zip(_IC, bind(fdm, list(_IC.values()), who="rig")))
        self._ic["h-sl-ft"].set_double_value(altitude_ft)
        for n in ("theta-deg", "phi-deg", "psi-true-deg"):
            self._ic[n].set_double_value(0.0)
        self.has_unsteady = bool(discover_channels(fdm))
        if self.has_unsteady:
            self._adot_ovr, self._adot_cmd = bind(fdm, [ALPHADOT_OVERRIDE, ALPHADOT_CMD], who="rig")
            self._adot_ovr.set_double_value(1.0)
        self.hook = None
        if hooks and self.has_unsteady:
            self.hook = UnsteadyAero()
            self.hook.bind(fdm)
        self._out = {n: bind(fdm, [p])[0] for n, (p, _) in COEFFICIENTS.items() if p is not None}
        self._qbar, self._S, self._b, self._c, self._alpha = bind(
            fdm, [CORE.QBAR, CORE.SW, CORE.BW, CORE.CBAR, CORE.ALPHA_RAD], who="rig")
        self.cbar = self._c.get_double_value()
        self.span = self._b.get_double_value()
        self.time_scale = self.cbar / (2.0 * self.V)

    # ---------------------------------------------------------------- state
    def set_state(self, alpha_rad: float, alphadot: float = 0.0, *, beta_rad: float = 0.0,
                  p: float = 0.0, q: float = 0.0, r: float = 0.0) -> None:
        """Set the kinematic state and evaluate the model (``run_ic``)."""
        V = self.V
        ic = self._ic
        ca = math.cos(alpha_rad)
        cb = math.cos(beta_rad)
        ic["u-fps"].set_double_value(V * ca * cb)
        ic["v-fps"].set_double_value(V * math.sin(beta_rad))
        ic["w-fps"].set_double_value(V * math.sin(alpha_rad) * cb)
        ic["p-rad_sec"].set_double_value(p)
        ic["q-rad_sec"].set_double_value(q)
        ic["r-rad_sec"].set_double_value(r)
        if self.has_unsteady:
            self._adot_cmd.set_double_value(alphadot)
        self.fdm.run_ic()

    def coefficients(self, names) -> list[float]:
        """Current coefficients ``names`` (see :data:`COEFFICIENTS`)."""
        qs = self._qbar.get_double_value() * self._S.get_double_value()
        out = []
        for n in names:
            if n in ("CL", "CD"):
                a = self._alpha.get_double_value()
                cx = self._out["CX"].get_double_value() / qs
                cz = self._out["CZ"].get_double_value() / qs
                out.append(-cz * math.cos(a) + cx * math.sin(a) if n == "CL" else -cx * math.cos(a) - cz * math.sin(a))
                continue
            prop, ref = COEFFICIENTS[n]
            L = 1.0 if ref is None else (self.cbar if ref == "cbar" else self.span)
            out.append(self._out[n].get_double_value() / (qs * L))
        return out

    def _settle_time(self) -> float:
        if self.hook is None:
            return 0.0
        taus = [g() for g in self.hook._get_tau]
        return 8.0 * max(taus) * self.time_scale * 1.25  # 1.25: time-scale uses V, tau may rise with alpha

    # ---------------------------------------------------------- oscillation
    def oscillate(self, coefs, alpha0_deg: float, amp_deg: float, k: float, cycles: int = 3,
                  steps_per_cycle: int | None = None, settle_cycles: int | None = None) -> OscillationResult:
        """Forced pitch oscillation; see the module docstring.

        Parameters
        ----------
        coefs : sequence of str
            Coefficients to record.
        alpha0_deg, amp_deg : float
            Mean and amplitude of alpha, deg (amplitude > 0).
        k : float
            Reduced frequency w cbar/(2V), > 0.
        cycles : int
            Analysed cycles (after settling).
        steps_per_cycle : int, optional
            Steps per period (default: >= 200 and >= 120 per second).
        settle_cycles : int, optional
            Cycles discarded first (default from the largest time constant).
        """
        coefs = _check_coefs(coefs)
        for name, v, lo, hi in (("--alpha0-deg", alpha0_deg, -180, 180), ("--amp-deg", amp_deg, 1e-9, 180), ("--k", k, 1e-6, 10)):
            if not (math.isfinite(v) and lo <= v <= hi):
                raise InputError(f"rig: {name} = {v}: must be within [{lo:g}, {hi:g}]")
        if int(cycles) < 1:
            raise InputError(f"rig: --cycles = {cycles}: at least 1")
        w = 2.0 * self.V * k / self.cbar
        period = 2.0 * math.pi / w
        m = steps_per_cycle or max(200, math.ceil(120.0 * period))
        dt = period / m
        n_settle = settle_cycles if settle_cycles is not None else math.ceil(self._settle_time() / period)
        n_total = (n_settle + int(cycles)) * m
        a0, da = math.radians(alpha0_deg), math.radians(amp_deg)

        def kin(t):
            return a0 + da * math.sin(w * t), da * w * math.cos(w * t)

        keep = int(cycles) * m
        T = np.empty(keep)
        A = np.empty(keep)
        Q = np.empty(keep)
        C = np.empty((keep, len(coefs)))
        hook = self.hook
        a, ad = kin(0.0)
        self.set_state(a, ad, q=ad)
        if hook is not None:
            hook.start()
            self.fdm.run_ic()
        for n in range(n_total):
            if n > 0:
                a, ad = kin(n * dt)
                self.set_state(a, ad, q=ad)
                if hook is not None:
                    hook.advance(dt)
                    hook.write_outputs(hook.x)
                    self.fdm.run_ic()
            i = n - (n_total - keep)
            if i >= 0:
                T[i] = i * dt
                A[i] = math.degrees(a)
                Q[i] = ad
                C[i] = self.coefficients(coefs)
        t_rec = T
        res = OscillationResult(self.aircraft, tuple(coefs), alpha0_deg, amp_deg, k, self.V, self.time_scale, w,
                                t_rec, A, Q, {c: C[:, i].copy() for i, c in enumerate(coefs)})
        for i, c in enumerate(coefs):
            res.harmonics[c] = first_harmonic(t_rec, C[:, i], w, da, k)
        return res

    # --------------------------------------------------------------- rotary
    def rotary(self, coefs, alpha_deg: float, omegas, beta_deg: float = 0.0) -> RotaryResult:
        """Steady rotation about the velocity vector at each rate in ``omegas`` (rad/s)."""
        coefs = _check_coefs(coefs)
        om = np.atleast_1d(np.asarray(omegas, float))
        if not np.all(np.isfinite(om)):
            raise InputError("rig: --omega-rad-sec values must be finite")
        if not (-180 <= alpha_deg <= 180 and -90 <= beta_deg <= 90):
            raise InputError(f"rig: alpha = {alpha_deg} deg / beta = {beta_deg} deg outside (-180, 180] / [-90, 90]")
        a, b = math.radians(alpha_deg), math.radians(beta_deg)
        vals = np.empty((len(om), len(coefs)))
        for i, W in enumerate(om):
            self.set_state(a, 0.0, beta_rad=b, p=W * math.cos(a) * math.cos(b), q=W * math.sin(b),
                           r=W * math.sin(a) * math.cos(b))
            if self.hook is not None:
                self.hook.start()
                self.fdm.run_ic()
            vals[i] = self.coefficients(coefs)
        return RotaryResult(self.aircraft, tuple(coefs), alpha_deg, beta_deg, self.V, om, om * self.span / (2 * self.V),
                            {c: vals[:, i].copy() for i, c in enumerate(coefs)})


def _check_coefs(coefs) -> list[str]:
    coefs = [coefs] if isinstance(coefs, str) else list(coefs)
    bad = [c for c in coefs if c not in COEFFICIENTS]
    if bad or not coefs:
        raise InputError(f"rig: unknown coefficient(s) {', '.join(bad) or '(none)'} (known: {', '.join(COEFFICIENTS)})")
    return coefs


# ------------------------------------------------------------------- CLI
def add_arguments(parser) -> None:
    parser.add_argument("aircraft", help="aircraft name (aircraft/<name>/<name>.xml)")
    parser.add_argument("--mode", choices=("oscillation", "rotary"), default="oscillation",
                        help="forced pitch oscillation (default) or steady rotation about the velocity vector")
    parser.add_argument("--coef", nargs="+", default=["Cm"], metavar="C",
                        help=f"coefficients to record ({', '.join(COEFFICIENTS)}); default Cm")
    parser.add_argument("--alpha0-deg", type=float, default=30.0, help="mean angle of attack, deg (rotary: the angle of attack)")
    parser.add_argument("--amp-deg", type=float, default=5.0, help="oscillation amplitude, deg")
    parser.add_argument("--k", type=float, default=0.1, help="reduced frequency w cbar/(2V)")
    parser.add_argument("--cycles", type=int, default=3, help="analysed cycles (after automatic settling)")
    parser.add_argument("--omega-rad-sec", type=float, nargs="+", default=None, metavar="W",
                        help="rotary mode: rotation rates about the velocity vector, rad/s")
    parser.add_argument("--beta-deg", type=float, default=0.0, help="rotary mode: sideslip, deg")
    parser.add_argument("--vt-fps", type=float, default=300.0, help="airspeed, ft/s")
    parser.add_argument("--altitude-ft", type=float, default=10000.0, help="altitude, ft")
    for s in OVERRIDES:
        parser.add_argument(f"--{s}-deg", type=float, default=0.0, help=f"{s} position held by the rig, deg")
    parser.add_argument("--no-hooks", action="store_true", help="static model (as stock JSBSim)")
    parser.add_argument("--root", default=None, help="JSBSim root (default: the package's)")
    parser.add_argument("--out", default=None, help="CSV file to write")
    parser.add_argument("--plot", default=None, help="PNG of the hysteresis loop (oscillation) or C(W_hat) (rotary)")
    parser.add_argument("--set", action="append", default=[], metavar="PROP=VALUE", help="set a property after loading")


def command(args) -> int:
    from pyjsb_highalpha.core.settings import parse_set

    rig = Rig(args.aircraft, root=args.root or ROOT, vt_fps=args.vt_fps, altitude_ft=args.altitude_ft,
              sets=parse_set(args.set), surfaces={s: getattr(args, f"{s}_deg") for s in OVERRIDES},
              hooks=not args.no_hooks)
    if args.mode == "rotary":
        if not args.omega_rad_sec:
            raise InputError("rig --mode rotary needs --omega-rad-sec W [W ...]")
        res = rig.rotary(args.coef, args.alpha0_deg, args.omega_rad_sec, args.beta_deg)
    else:
        res = rig.oscillate(args.coef, args.alpha0_deg, args.amp_deg, args.k, args.cycles)
    print(res.report())
    if args.out:
        res.to_csv(args.out)
        print(f"wrote {args.out}")
    if args.plot:
        _plot(res, args.plot)
        print(f"wrote {args.plot}")
    return 0


def _plot(res, path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axs = plt.subplots(1, len(res.coefs), figsize=(4.5 * len(res.coefs), 4), squeeze=False)
    for ax, c in zip(axs[0], res.coefs):
        if isinstance(res, OscillationResult):
            ax.plot(res.alpha_deg, res.values[c], lw=1.2)
            ax.set_xlabel("alpha, deg")
            ax.set_title(f"{c}: k = {res.k:g}")
        else:
            ax.plot(res.omega_hat, res.values[c], "o-")
            ax.set_xlabel("W b/2V")
            ax.set_title(f"{c}: alpha = {res.alpha_deg:g} deg")
        ax.set_ylabel(c)
        ax.grid(True, alpha=0.3)
    fig.suptitle(res.aircraft)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
