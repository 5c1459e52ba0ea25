"""``pyjsb-highalpha aero``: aerodynamic coefficients evaluated by JSBSim at given states.

::

    pyjsb-highalpha aero [AIRCRAFT] --states IN.csv --out OUT.csv [--plot CM.png]
                         [--plot-extension FILE.png] [--xcg X] [--set PROP=VALUE ...]
"""
from __future__ import annotations

from pyjsb_highalpha.cli import common

__all__ = ["add_arguments", "command"]


def add_arguments(p) -> None:
    """Arguments of ``aero``.

    Parameters
    ----------
    p : argparse.ArgumentParser
        The sub-command's parser.
    """
    common.add_aircraft(p)
    p.add_argument("--states", metavar="IN.csv",
                   help="input CSV: alpha-deg, beta-deg, p/q/r-rad_sec, vt-fps, one <surface>-deg per surface, "
                        "optional xcg and h-ft")
    common.add_out(p, help="output CSV: the input columns plus CX, CY, CZ, Cl, Cm, Cn")
    common.add_plot(p, help="figure of Cm(alpha) families over tail deflections")
    p.add_argument("--plot-extension", metavar="FILE",
                   help="figure of the static coefficients over alpha -180..180 and beta -90..90 deg")
    p.add_argument("--xcg", type=float, default=None,
                   help="cg for --plot, fraction of cbar (default: the states' first xcg, else the aircraft's)")
    common.add_set(p)
    common.add_root(p)


def command(args) -> int:
    """Run ``aero``.

    Parameters
    ----------
    args : argparse.Namespace
        Parsed arguments.

    Returns
    -------
    int
    """
    from pyjsb_highalpha.analysis.aero import COEFFICIENTS, AeroEvaluator, cm_alpha_family, extension_sweep, \
        read_states_csv
    from pyjsb_highalpha.core.errors import InputError
    from pyjsb_highalpha.io.plots.aero import plot_cm_alpha, plot_extension

    if not args.states and not args.plot and not args.plot_extension:
        raise InputError("nothing to do: give --states IN.csv --out OUT.csv, --plot FILE.png or --plot-extension")
    if args.states and not args.out:
        raise InputError("--states needs --out OUT.csv")
    root = common.root(args)
    extra = common.settings(args)
    out = common.out_path(args.out)
    plot = common.plot_path(args.plot)
    ext = common.plot_path(args.plot_extension, "--plot-extension")
    if args.xcg is not None and not 0.0 <= args.xcg <= 1.0:
        raise InputError(f"--xcg {args.xcg:g}: must be a fraction of cbar in [0, 1]")
    ev = AeroEvaluator(args.aircraft, root=root, settings=extra)      # unknown aircraft or --set property: fails here
    xcg = args.xcg
    if args.states:
        states = read_states_csv(args.states, args.aircraft, root=root)
        table = ev.evaluate(states)
        table.to_csv(out)
        print(f"wrote {out}: {common.count(len(table), 'state')}, coefficients {', '.join(COEFFICIENTS)}")
        if xcg is None:
            xcg = float(states["xcg"][0])
    if plot is not None:
        fam = cm_alpha_family(args.aircraft, xcg=xcg, settings=extra, root=root)
        plot_cm_alpha(fam.as_dict(), plot)
        print(f"wrote {plot}")
    if ext is not None:
        plot_extension(extension_sweep(args.aircraft, root=root), ext)
        print(f"wrote {ext}")
    return 0
