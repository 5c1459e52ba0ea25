"""``pyjsb-highalpha chute-size``: the smallest anti-spin chute that recovers a script's spin.

Bisects the canopy area with :func:`pyjsb_highalpha.analysis.chute_size.size_chute`
(every run simulated with the chute fitted), prints every run, the smallest
recovering area and the steady-state estimate beside it, and writes the runs
table with ``--out``.  Recovery times are measured from the deployment (the
recovery action, :mod:`pyjsb_highalpha.core.criteria`).

Example (README)::

    pyjsb-highalpha chute-size flat_spin_chute --cd 0.55 --line-length-ft 45 --recover-within-s 10
"""
from __future__ import annotations

import math

from pyjsb_highalpha.cli.common import add_out, add_root, add_set, count, out_path, root, settings
from pyjsb_highalpha.core.errors import HighAlphaError, InputError

__all__ = ["add_arguments", "command"]


def add_arguments(p) -> None:
    """Arguments of ``pyjsb-highalpha chute-size``.

    Parameters
    ----------
    p : argparse.ArgumentParser
        The sub-command's parser.
    """
    p.add_argument("script", help="JSBSim run script with a developed spin (path or name in scripts/)")
    p.add_argument("--cd", type=float, required=True, help="canopy drag coefficient in free stream (systems/chute/cd0)")
    p.add_argument("--line-length-ft", type=float, required=True, help="static-line length, ft")
    p.add_argument("--recover-within-s", type=float, required=True,
                   help="stated recovery time, s, measured from the deployment")
    p.add_argument("--area-min-ft2", type=float, default=20.0, help="smallest canopy area tried, ft^2")
    p.add_argument("--area-max-ft2", type=float, default=2000.0, help="largest canopy area tried, ft^2")
    p.add_argument("--tol-ft2", type=float, default=5.0, help="bisection tolerance on the area, ft^2")
    p.add_argument("--deploy-at-s", type=float, default=None,
                   help="deployment time, s; when not given, the script's own deployment")
    p.add_argument("--alpha-max-deg", type=float, default=30.0, help="recovered: |alpha| at most this, deg")
    p.add_argument("--r-max-deg-s", type=float, default=10.0, help="recovered: |yaw rate| at most this, deg/s")
    p.add_argument("--hold-s", type=float, default=2.0, help="recovered: both held in the band this long, s")
    p.add_argument("--estimate-window-s", type=float, default=5.0,
                   help="steady-state estimate: average the spin over this long before deployment, s")
    add_set(p)
    add_root(p)
    add_out(p, help="CSV of every run (area_ft2, recovered, recovery_time_s from the deployment, ...)")


def _positive(args, name, flag):
    v = getattr(args, name)
    if not (math.isfinite(v) and v > 0):
        raise InputError(f"{flag} = {v:g}: must be a positive number")


def command(args) -> int:
    """Run ``pyjsb-highalpha chute-size``.

    Parameters
    ----------
    args : argparse.Namespace
        Parsed arguments.

    Returns
    -------
    int
        0 when an area in the range recovers, 1 when none does.
    """
    from pyjsb_highalpha.analysis import chute_size as cs

    for name, flag in (("cd", "--cd"), ("line_length_ft", "--line-length-ft"),
                       ("recover_within_s", "--recover-within-s"), ("tol_ft2", "--tol-ft2"),
                       ("r_max_deg_s", "--r-max-deg-s"), ("alpha_max_deg", "--alpha-max-deg"),
                       ("hold_s", "--hold-s"), ("estimate_window_s", "--estimate-window-s")):
        _positive(args, name, flag)
    if args.deploy_at_s is not None and not (math.isfinite(args.deploy_at_s) and args.deploy_at_s >= 0):
        raise InputError(f"--deploy-at-s = {args.deploy_at_s:g}: must be >= 0")
    if not (math.isfinite(args.area_min_ft2) and math.isfinite(args.area_max_ft2)
            and 0 < args.area_min_ft2 < args.area_max_ft2):
        raise InputError(f"--area-min-ft2 {args.area_min_ft2:g} / --area-max-ft2 {args.area_max_ft2:g}: "
                         "need 0 < min < max")
    out = out_path(args.out)                     # checked before any simulation
    props = settings(args)
    jroot = root(args)
    crit = cs.RecoveryCriteria(args.alpha_max_deg, math.radians(args.r_max_deg_s), args.hold_s)
    run_case = cs.make_run_case(args.script, cd0=args.cd, line_length_ft=args.line_length_ft,
                                recover_within_s=args.recover_within_s, deploy_at_s=args.deploy_at_s,
                                criteria=crit, settings=props, root=jroot)
    deploy = args.deploy_at_s if args.deploy_at_s is not None else cs.script_deploy_time(args.script, props, jroot)
    res = cs.size_chute(run_case, area_min_ft2=args.area_min_ft2, area_max_ft2=args.area_max_ft2, tol_ft2=args.tol_ft2)
    note = None
    if deploy is None:
        note = ("steady-state estimate not available: the script sets no deployment time "
                "(systems/chute/deploy-at-s); give one with --deploy-at-s")
    else:
        try:
            spin, n_aero, izz, arm = cs.baseline_spin(args.script, deploy, props, jroot, args.estimate_window_s)
            res.estimate = cs.steady_state_estimate(spin, cd0=args.cd, line_length_ft=args.line_length_ft,
                                                    recover_within_s=args.recover_within_s, izz_slugft2=izz,
                                                    aero_yaw_moment_lbfft=n_aero, r_p_ft=arm, root=jroot)
        except HighAlphaError as exc:
            note = f"steady-state estimate not available: {exc}"
    if out is not None:
        res.to_csv(out)
    for r in res.runs:
        rt = (f"{r.recovery_time_s:6.2f} s after the deployment at {r.deploy_time_s:.2f} s"
              if math.isfinite(r.recovery_time_s) else f"never (deployed at {r.deploy_time_s:.2f} s)")
        print(f"  S = {r.area_ft2:8.1f} ft^2  {'recovers' if r.recovered else 'fails   '}  recovery {rt}"
              f"  ({r.status})")
    if res.found:
        d = 2.0 * math.sqrt(res.area_ft2 / math.pi)
        print(f"smallest recovering area: {res.area_ft2:.1f} ft^2 (nominal diameter {d:.1f} ft), "
              f"within {args.recover_within_s:g} s of the deployment; "
              + ("the smallest area tried recovers" if not math.isfinite(res.not_recovering_ft2)
                 else f"not recovering at {res.not_recovering_ft2:.1f} ft^2"))
    else:
        print(f"no area up to {args.area_max_ft2:g} ft^2 recovers within {args.recover_within_s:g} s "
              "of the deployment")
    if note:
        print(note)
    elif res.estimate is not None and not math.isfinite(res.estimate.area_ft2):
        print("steady-state estimate: the chute gives no anti-spin yawing moment in the mean spin state")
    elif res.estimate is not None:
        e = res.estimate
        print(f"steady-state estimate: {e.area_ft2:.1f} ft^2 (chute yaw moment {e.yaw_moment_per_ft2:.1f} "
              f"lbf*ft per ft^2, aero yaw moment {e.aero_yaw_moment_lbfft:.0f} lbf*ft, "
              f"deceleration moment {e.decel_moment_lbfft:.0f} lbf*ft at alpha {e.spin['alpha_deg']:.1f} deg, "
              f"r {math.degrees(e.spin['r_rad_s']):.1f} deg/s)")
    if out is not None:
        print(f"wrote {out}: {count(len(res.runs), 'run')}")
    return 0 if res.found else 1
