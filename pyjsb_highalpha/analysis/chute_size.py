"""Anti-spin chute sizing: the smallest canopy that recovers a script's spin.

Command line::

    pyjsb-highalpha chute-size SCRIPT --cd CD --line-length-ft L --recover-within-s T
                    [--area-min A0] [--area-max A1] [--tol-sqft DA] [--deploy-at-s TD]
                    [--alpha-max-deg A] [--r-max-dps R] [--hold-s H] [--set PROP=VALUE ...]

Method
------
For a canopy area S the script is simulated with the chute fitted
(``systems/chute/fitted = 1``, ``area-sqft = S``, ``cd0 = CD``,
``line-length-ft = L``), deployed at ``TD`` (``--deploy-at-s``, through
``systems/chute/deploy-at-s``; without it, the script's own deployment, read
from ``systems/chute/deploy-time-s``).

*Recovered* means: at some time ``t_r`` after deployment, the angle of attack
and the yaw rate enter the band ``|alpha| <= alpha_max`` and
``|r| <= r_max`` and stay in it for ``hold`` seconds; the recovery time is
``t_r - TD`` and it must not exceed ``T``.  (Defaults: 30 deg, 10 deg/s, 2 s.)
Each run lasts ``TD + T + hold``.

Recovery is taken as monotonic in S (a larger canopy gives larger anti-spin
moments); the area is found by bisection between ``--area-min`` and
``--area-max`` to ``--tol-sqft``: the reported area recovers, the area
``tol`` smaller does not.

Steady-state estimate (reported beside): in the spin just before deployment
(alpha, beta, V, omega, rho and the aerodynamic yawing moment averaged over
``--estimate-window-s`` seconds before ``TD`` of a baseline run without the
chute: a developed spin oscillates),
the chute loads of :func:`pyjsb_highalpha.physics.parachute.steady_spin_chute_moments`
are linear in S.  The estimate is the area whose anti-spin yawing moment
equals the aerodynamic yawing moment in the spin direction plus the moment
that stops the yaw rate within T at constant deceleration::

    S_est = S_ref * (max(0, N_aero sgn r) + I_zz |r| / T) / (-N_chute(S_ref) sgn r)

with ``C_D = CD * wake_factor(alpha)`` as in the simulation.  It neglects the
change of the spin while it decays (aerodynamic damping helps, the chute
pitching moment changes alpha), so it is an order-of-magnitude check of the
bisection, not a substitute.
"""
from __future__ import annotations

import math
from dataclasses import asdict, dataclass, field
from typing import Callable, Mapping

import numpy as np

from pyjsb_highalpha.core.errors import HighAlphaError, InputError

__all__ = [
    "RecoveryCriteria",
    "RecoveryOutcome",
    "SteadyEstimate",
    "SizingResult",
    "recovery_time",
    "size_chute",
    "steady_state_estimate",
    "spin_state_before",
    "make_run_case",
    "add_arguments",
    "command",
]


@dataclass(frozen=True)
class RecoveryCriteria:
    """What "recovered" means.

    Attributes
    ----------
    alpha_max_deg : float
        Band on the angle of attack, deg.
    r_max_rps : float
        Band on the body yaw rate, rad/s.
    hold_s : float
        Time both must stay in the band, s.
    """

    alpha_max_deg: float = 30.0
    r_max_rps: float = math.radians(10.0)
    hold_s: float = 2.0

    def __post_init__(self):
        for name in ("alpha_max_deg", "r_max_rps", "hold_s"):
            v = getattr(self, name)
            if not (math.isfinite(v) and v > 0):
                raise InputError(f"recovery criterion {name} = {v}: must be a positive number")


@dataclass(frozen=True)
class RecoveryOutcome:
    """One simulated deployment.

    Attributes
    ----------
    area_sqft : float
        Canopy area, ft^2.
    recovered : bool
        Recovered within the stated time.
    recovery_time_s : float
        Time from deployment to entering the band for good, s (``nan`` if never).
    deploy_time_s : float
        Deployment time, s.
    status : str
        Run status (``"completed"`` / ``"diverged"``).
    """

    area_sqft: float
    recovered: bool
    recovery_time_s: float
    deploy_time_s: float
    status: str = "completed"


@dataclass(frozen=True)
class SteadyEstimate:
    """Steady-state sizing estimate at the spin state before deployment.

    Attributes
    ----------
    area_sqft : float
        Estimated area, ft^2 (``nan`` if the chute gives no anti-spin yaw).
    yaw_moment_per_sqft : float
        Chute yawing moment per ft^2 of canopy, lbf*ft/ft^2 (signed).
    aero_yaw_moment_lbfft : float
        Aerodynamic yawing moment in the spin, lbf*ft.
    decel_moment_lbfft : float
        ``I_zz |r| / T``, lbf*ft.
    spin : dict
        The spin state used (alpha_deg, beta_deg, vt_fps, p, q, r rad/s, rho).
    """

    area_sqft: float
    yaw_moment_per_sqft: float
    aero_yaw_moment_lbfft: float
    decel_moment_lbfft: float
    spin: dict = field(default_factory=dict)


@dataclass
class SizingResult:
    """Outcome of the bisection.

    Attributes
    ----------
    area_sqft : float
        Smallest recovering area found (``nan`` if even ``area_max`` fails).
    not_recovering_sqft : float
        Largest area known not to recover (``nan`` if ``area_min`` recovers).
    runs : list of RecoveryOutcome
        Every simulation, in order.
    estimate : SteadyEstimate or None
        The steady-state estimate, when computed.
    """

    area_sqft: float
    not_recovering_sqft: float
    runs: list
    estimate: SteadyEstimate | None = None

    @property
    def found(self) -> bool:
        return math.isfinite(self.area_sqft)

    def to_pandas(self):
        """The runs as a :class:`pandas.DataFrame`."""
        import pandas as pd

        return pd.DataFrame([asdict(r) for r in self.runs])

    def to_csv(self, path):
        """Write the runs as CSV."""
        self.to_pandas().to_csv(path, index=False)
        return path


def recovery_time(time, alpha_deg, r_rps, deploy_time_s, criteria: RecoveryCriteria = RecoveryCriteria()) -> float:
    """Time from deployment until alpha and r enter the band for good (``hold_s``).

    Parameters
    ----------
    time, alpha_deg, r_rps : array_like
        Time histories (s, deg, rad/s), same length, time increasing.
    deploy_time_s : float
        Deployment time, s.
    criteria : RecoveryCriteria

    Returns
    -------
    float
        ``t_r - deploy_time_s`` for the first sample time ``t_r >= deploy_time_s``
        from which every sample up to ``t_r + hold_s`` is in the band (the
        history must extend that far); ``nan`` if there is none.
    """
    t = np.asarray(time, dtype=float)
    a = np.asarray(alpha_deg, dtype=float)
    r = np.asarray(r_rps, dtype=float)
    if not (t.shape == a.shape == r.shape) or t.ndim != 1:
        raise InputError("recovery_time: time, alpha and r must be 1-D arrays of the same length")
    ok = (np.abs(a) <= criteria.alpha_max_deg) & (np.abs(r) <= criteria.r_max_rps) & np.isfinite(a) & np.isfinite(r)
    # index of the next out-of-band sample at or after i
    n = len(t)
    nxt_bad = np.full(n + 1, n)
    for i in range(n - 1, -1, -1):
        nxt_bad[i] = i if not ok[i] else nxt_bad[i + 1]
    for i in np.nonzero((t >= deploy_time_s - 1e-9) & ok)[0]:
        t_end = t[i] + criteria.hold_s
        if t[-1] < t_end - 1e-9:
            break
        j = nxt_bad[i]
        if j == n or t[j] > t_end + 1e-9:
            return float(t[i] - deploy_time_s)
    return math.nan


def size_chute(run_case: Callable[[float], RecoveryOutcome], *, area_min: float, area_max: float,
               tol_sqft: float = 5.0, max_runs: int = 30) -> SizingResult:
    """Smallest recovering area by bisection.

    Parameters
    ----------
    run_case : callable
        ``run_case(area_sqft) -> RecoveryOutcome``.
    area_min, area_max : float
        Search interval, ft^2 (``0 < area_min < area_max``).
    tol_sqft : float
        Stop when the bracket is narrower than this, ft^2.
    max_runs : int
        Safety limit on the number of simulations.

    Returns
    -------
    SizingResult
        ``area_sqft`` is the smallest area known to recover; ``nan`` if
        ``area_max`` does not (then ``not_recovering_sqft = area_max``).
    """
    if not (math.isfinite(area_min) and math.isfinite(area_max) and 0 < area_min < area_max):
        raise InputError(f"area range [{area_min}, {area_max}] ft^2: need 0 < area-min < area-max")
    if not (math.isfinite(tol_sqft) and tol_sqft > 0):
        raise InputError(f"tol_sqft = {tol_sqft}: must be > 0")
    runs: list[RecoveryOutcome] = []

    def run(a):
        out = run_case(a)
        runs.append(out)
        return out.recovered

    if not run(area_max):
        return SizingResult(math.nan, area_max, runs)
    if run(area_min):
        return SizingResult(area_min, math.nan, runs)
    lo, hi = area_min, area_max
    while hi - lo > tol_sqft and len(runs) < max_runs:
        mid = 0.5 * (lo + hi)
        if run(mid):
            hi = mid
        else:
            lo = mid
    return SizingResult(hi, lo, runs)


def steady_state_estimate(spin: Mapping[str, float], *, cd0: float, line_length_ft: float, recover_within_s: float,
                          izz_slugft2: float, aero_yaw_moment_lbfft: float, r_p_ft=None, root=None) -> SteadyEstimate:
    """Steady-state area estimate (module docstring) at a spin state.

    Parameters
    ----------
    spin : mapping
        ``alpha_deg, beta_deg, vt_fps, p_rps, q_rps, r_rps, rho_slug_ft3``.
    cd0 : float
        Free-stream canopy drag coefficient (the wake factor of the chute
        system is applied at the spin alpha).
    line_length_ft, recover_within_s, izz_slugft2 : float
        Line length (ft), stated recovery time (s), yaw inertia (slug ft^2).
    aero_yaw_moment_lbfft : float
        Aerodynamic yawing moment in the spin, lbf*ft.
    r_p_ft : array_like (3,), optional
        Attachment arm (default f16ha).
    """
    from pyjsb_highalpha.physics.parachute import steady_spin_chute_moments, wake_factor

    t = float(recover_within_s)
    if not (math.isfinite(t) and t > 0):
        raise InputError(f"recover_within_s = {t}: must be > 0")
    r = float(spin["r_rps"])
    cd = float(cd0) * float(wake_factor(spin["alpha_deg"], root=root))
    loads = steady_spin_chute_moments(spin["alpha_deg"], spin["beta_deg"], spin["vt_fps"],
                                      (spin["p_rps"], spin["q_rps"], r), spin["rho_slug_ft3"], 1.0, cd,
                                      line_length_ft, r_p_ft)
    n1 = loads.yaw_moment_lbfft
    sgn = 1.0 if r >= 0 else -1.0
    decel = float(izz_slugft2) * abs(r) / t
    need = max(0.0, float(aero_yaw_moment_lbfft) * sgn) + decel
    anti = -n1 * sgn
    area = need / anti if anti > 0 else math.nan
    return SteadyEstimate(area, n1, float(aero_yaw_moment_lbfft), decel, dict(spin))


_SPIN_PROPS = {
    "alpha_deg": "aero/alpha-deg", "beta_deg": "aero/beta-deg", "vt_fps": "velocities/vt-fps",
    "p_rps": "velocities/p-rad_sec", "q_rps": "velocities/q-rad_sec", "r_rps": "velocities/r-rad_sec",
    "rho_slug_ft3": "atmosphere/rho-slugs_ft3",
}
_EXTRA = ["atmosphere/rho-slugs_ft3", "moments/n-aero-lbsft", "inertia/izz-slugs_ft2", "systems/chute/state",
          "systems/chute/deploy-time-s", "systems/chute/arm-x-ft", "systems/chute/arm-y-ft", "systems/chute/arm-z-ft"]


def make_run_case(script, *, cd0: float, line_length_ft: float, recover_within_s: float,
                  deploy_at_s: float | None = None, criteria: RecoveryCriteria = RecoveryCriteria(),
                  settings: Mapping[str, float] | None = None, root=None) -> Callable[[float], RecoveryOutcome]:
    """A ``run_case(area)`` that simulates ``script`` with :class:`pyjsb_highalpha.Simulation`."""
    from pyjsb_highalpha.core.paths import ROOT
    from pyjsb_highalpha.sim.runner import Simulation

    root = ROOT if root is None else root
    base = dict(settings or {})
    base.update({"systems/chute/fitted": 1.0, "systems/chute/cd0": float(cd0),
                 "systems/chute/line-length-ft": float(line_length_ft)})
    if deploy_at_s is not None:
        base["systems/chute/deploy-at-s"] = float(deploy_at_s)

    def run_case(area: float) -> RecoveryOutcome:
        s = dict(base)
        s["systems/chute/area-sqft"] = float(area)
        sim = Simulation.from_script(script, root=root, set=s, record=_EXTRA)
        until = None if deploy_at_s is None else deploy_at_s + recover_within_s + criteria.hold_s
        res = sim.run(until=until)
        st = res["systems/chute/state"]
        if not np.any(st >= 0.5):
            raise InputError(f"{script}: the chute is never deployed (give --deploy-at-s)")
        td = float(res["systems/chute/deploy-time-s"][np.argmax(st >= 0.5)]) if deploy_at_s is None else deploy_at_s
        tr = recovery_time(res.time, res["aero/alpha-deg"], res["velocities/r-rad_sec"], td, criteria)
        ok = res.ok and math.isfinite(tr) and tr <= recover_within_s + 1e-9
        return RecoveryOutcome(float(area), bool(ok), tr, td, res.status)

    return run_case


def spin_state_before(result, deploy_time_s: float, window_s: float = 5.0):
    """Mean spin state over ``window_s`` seconds before deployment in a recorded run.

    A developed spin oscillates (the f16ha flat spin by +-10 deg in alpha and
    +-1 rad/s in p within a turn), so the steady-state estimate uses the mean
    over the last ``window_s`` seconds (about two turns) rather than one
    instant.

    Returns
    -------
    spin : dict
        ``alpha_deg, beta_deg, vt_fps, p_rps, q_rps, r_rps, rho_slug_ft3``.
    n_aero : float
        Mean aerodynamic yawing moment, lbf*ft.
    """
    t = result.time
    sel = (t > deploy_time_s - window_s - 1e-9) & (t <= deploy_time_s + 1e-9)
    if not np.any(sel):
        raise InputError(f"no recorded samples in the {window_s:g} s before deployment at {deploy_time_s:g} s")
    spin = {k: float(np.mean(result[v][sel])) for k, v in _SPIN_PROPS.items()}
    return spin, float(np.mean(result["moments/n-aero-lbsft"][sel]))


def _spin_before(script, deploy_at_s, settings, root, window_s):
    """Spin state and aero yaw moment before deployment, from a run without the chute."""
    from pyjsb_highalpha.core.paths import ROOT
    from pyjsb_highalpha.sim.runner import Simulation

    s = dict(settings or {})
    s["systems/chute/fitted"] = 0.0
    sim = Simulation.from_script(script, root=ROOT if root is None else root, set=s, record=_EXTRA)
    res = sim.run(until=deploy_at_s)
    fin = res.final
    spin, n_aero = spin_state_before(res, deploy_at_s, window_s)
    arm = (fin["systems/chute/arm-x-ft"], fin["systems/chute/arm-y-ft"], fin["systems/chute/arm-z-ft"])
    return spin, n_aero, fin["inertia/izz-slugs_ft2"], arm


# ---------------------------------------------------------------------------
# command line
# ---------------------------------------------------------------------------

def _script_deploy_time(script, settings):
    """The script's own deployment time (``systems/chute/deploy-at-s`` >= 0), or None."""
    from pyjsb_highalpha.fdm.loading import load_script
    from pyjsb_highalpha.sim.runner import apply_settings

    fdm, _ = load_script(script)
    apply_settings(fdm, settings)
    pm = fdm.get_property_manager()
    name = "systems/chute/deploy-at-s"
    t = fdm[name] if pm.hasNode(name) else -1.0
    return t if math.isfinite(t) and t >= 0 else None


def add_arguments(p):
    p.add_argument("script", help="JSBSim run script with a developed spin (path or name in scripts/)")
    p.add_argument("--cd", type=float, required=True, help="canopy drag coefficient in free stream (systems/chute/cd0)")
    p.add_argument("--line-length-ft", type=float, required=True, help="static-line length, ft")
    p.add_argument("--recover-within-s", type=float, required=True, help="stated recovery time after deployment, s")
    p.add_argument("--area-min", type=float, default=20.0, help="smallest area tried, ft^2 (default 20)")
    p.add_argument("--area-max", type=float, default=2000.0, help="largest area tried, ft^2 (default 2000)")
    p.add_argument("--tol-sqft", type=float, default=5.0, help="bisection tolerance, ft^2 (default 5)")
    p.add_argument("--deploy-at-s", type=float, default=None,
                   help="deployment time, s (default: the script's own deployment; needed for the estimate)")
    p.add_argument("--alpha-max-deg", type=float, default=30.0, help="recovered: |alpha| below this, deg (30)")
    p.add_argument("--r-max-dps", type=float, default=10.0, help="recovered: |yaw rate| below this, deg/s (10)")
    p.add_argument("--hold-s", type=float, default=2.0, help="recovered: for this long, s (2)")
    p.add_argument("--estimate-window-s", type=float, default=5.0,
                   help="steady-state estimate: average the spin over this long before deployment, s (5)")
    p.add_argument("--set", action="append", default=[], metavar="PROP=VALUE", help="extra property settings")
    p.add_argument("--out", default=None, help="CSV of every run (area, recovered, recovery time)")


def command(args) -> int:
    from pyjsb_highalpha.core.settings import parse_set

    for name in ("cd", "line_length_ft", "recover_within_s"):
        v = getattr(args, name)
        if not (math.isfinite(v) and v > 0):
            raise InputError(f"--{name.replace('_', '-')} = {v:g}: must be a positive number")
    if args.deploy_at_s is not None and not (math.isfinite(args.deploy_at_s) and args.deploy_at_s >= 0):
        raise InputError(f"--deploy-at-s = {args.deploy_at_s:g}: must be >= 0")
    crit = RecoveryCriteria(args.alpha_max_deg, math.radians(args.r_max_dps), args.hold_s)
    if not (0 < args.area_min < args.area_max):
        raise InputError(f"--area-min {args.area_min:g} / --area-max {args.area_max:g}: need 0 < min < max")
    settings = parse_set(args.set)
    run_case = make_run_case(args.script, cd0=args.cd, line_length_ft=args.line_length_ft,
                             recover_within_s=args.recover_within_s, deploy_at_s=args.deploy_at_s,
                             criteria=crit, settings=settings)
    res = size_chute(run_case, area_min=args.area_min, area_max=args.area_max, tol_sqft=args.tol_sqft)
    if args.deploy_at_s is None:
        args.deploy_at_s = _script_deploy_time(args.script, settings)
    if args.deploy_at_s is not None:
        try:
            spin, n_aero, izz, arm = _spin_before(args.script, args.deploy_at_s, settings, None,
                                                  args.estimate_window_s)
            res.estimate = steady_state_estimate(spin, cd0=args.cd, line_length_ft=args.line_length_ft,
                                                 recover_within_s=args.recover_within_s, izz_slugft2=izz,
                                                 aero_yaw_moment_lbfft=n_aero, r_p_ft=arm)
        except HighAlphaError as exc:
            print(f"steady-state estimate not available: {exc}")
    for r in res.runs:
        rt = f"{r.recovery_time_s:6.2f} s" if math.isfinite(r.recovery_time_s) else "   never"
        print(f"  S = {r.area_sqft:8.1f} ft^2  {'recovers' if r.recovered else 'fails   '}  recovery {rt}"
              f"  ({r.status})")
    if res.found:
        d = 2.0 * math.sqrt(res.area_sqft / math.pi)
        print(f"smallest recovering area: {res.area_sqft:.1f} ft^2 (nominal diameter {d:.1f} ft), "
              f"within {args.recover_within_s:g} s; not recovering at {res.not_recovering_sqft:.1f} ft^2")
    else:
        print(f"no area up to {args.area_max:g} ft^2 recovers within {args.recover_within_s:g} s")
    if res.estimate is not None and not math.isfinite(res.estimate.area_sqft):
        print("steady-state estimate: the chute gives no anti-spin yawing moment in the mean spin state")
    elif res.estimate is not None:
        e = res.estimate
        print(f"steady-state estimate: {e.area_sqft:.1f} ft^2 (chute yaw moment {e.yaw_moment_per_sqft:.1f} "
              f"lbf*ft per ft^2, aero yaw moment {e.aero_yaw_moment_lbfft:.0f} lbf*ft, "
              f"deceleration moment {e.decel_moment_lbfft:.0f} lbf*ft at alpha {e.spin['alpha_deg']:.1f} deg, "
              f"r {math.degrees(e.spin['r_rps']):.1f} deg/s)")
    if args.out:
        res.to_csv(args.out)
    return 0 if res.found else 1
