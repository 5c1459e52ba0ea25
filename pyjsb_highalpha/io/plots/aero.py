"""Figures of aerodynamic coefficients: Cm(alpha) families and the whole-attitude-range extension.

Drawing only: the numbers come from :mod:`pyjsb_highalpha.analysis.aero`
(evaluated by JSBSim from the aircraft XML) as tables of named columns.
"""
from __future__ import annotations

import numpy as np
from matplotlib.figure import Figure

from pyjsb_highalpha.io.plots.style import save

__all__ = ["plot_cm_alpha", "plot_extension"]

_COEFS = ("CX", "CY", "CZ", "Cl", "Cm", "Cn")


def _save(fig, out):
    if out is not None:
        save(fig, out)
    return fig


def plot_cm_alpha(table, out=None, *, title=None) -> Figure:
    """Cm(alpha), one curve per elevator (tail) deflection.

    Parameters
    ----------
    table : mapping of str to array
        Columns ``alpha-deg``, ``elevator-deg``, ``xcg`` and ``Cm`` (an
        :meth:`~pyjsb_highalpha.analysis.aero.AeroTable.as_dict`).
    out : str or pathlib.Path, optional
        Image file to write.
    title : str, optional
        Figure title.

    Returns
    -------
    matplotlib.figure.Figure
        One axes; line ``i`` is the ``i``-th distinct deflection in increasing order.
    """
    fig = Figure(figsize=(7.5, 5), dpi=120)
    ax = fig.add_axes((0.11, 0.11, 0.85, 0.80))
    dh = np.asarray(table["elevator-deg"])
    alpha, cm = np.asarray(table["alpha-deg"]), np.asarray(table["Cm"])
    xcgs = np.unique(table["xcg"])
    for d in np.unique(dh):
        m = dh == d
        ax.plot(alpha[m], cm[m], label=f"$\\delta_h$ = {d:+.0f} deg")
    ax.axhline(0, color="k", lw=0.8)
    ax.set_xlabel("angle of attack $\\alpha$, deg")
    ax.set_ylabel("pitching moment coefficient $C_m$")
    ax.grid(True, alpha=0.4)
    ax.legend()
    ax.set_title(title or f"Static pitching moment, xcg = {', '.join(f'{x:.2f}' for x in xcgs)} cbar, beta = 0")
    return _save(fig, out)


def plot_extension(sweep, out=None) -> Figure:
    """The six static coefficients over alpha -180..180 deg and beta -90..90 deg.

    Parameters
    ----------
    sweep : dict
        As returned by :func:`pyjsb_highalpha.analysis.aero.extension_sweep`.
    out : str or pathlib.Path, optional
        Image file to write.

    Returns
    -------
    matplotlib.figure.Figure
        3 x 4 axes: for each coefficient, against alpha (one line per beta) and
        against beta (one line per alpha); the source data's range shaded.
    """
    fig = Figure(figsize=(15, 9.5), dpi=90)
    axes = fig.subplots(3, 4)
    fig.subplots_adjust(left=0.05, right=0.985, bottom=0.06, top=0.93, wspace=0.28, hspace=0.33)
    alpha, beta = sweep["alpha"], sweep["beta"]
    ra, rb = sweep.get("data_alpha_deg"), sweep.get("data_beta_deg")
    for j, name in enumerate(_COEFS):
        ax = axes[j % 3, 2 * (j // 3)]
        for b, coefs in sweep["over_alpha"].items():
            ax.plot(alpha, coefs[name], label=f"beta = {b:g} deg")
        if ra:
            ax.axvspan(*ra, color="0.9", zorder=0)
        ax.set_xlim(-180, 180)
        ax.set_xticks(range(-180, 181, 60))
        ax.set_xlabel("alpha, deg")
        ax.set_ylabel(name)
        ax.grid(True, alpha=0.4)
        axb = axes[j % 3, 2 * (j // 3) + 1]
        for a, coefs in sweep["over_beta"].items():
            axb.plot(beta, coefs[name], label=f"alpha = {a:g} deg")
        if rb:
            axb.axvspan(*rb, color="0.9", zorder=0)
        axb.set_xlim(-90, 90)
        axb.set_xlabel("beta, deg")
        axb.set_ylabel(name)
        axb.grid(True, alpha=0.4)
    axes[0, 0].legend(fontsize=8)
    axes[0, 1].legend(fontsize=8)
    fig.suptitle(f"{sweep.get('aircraft', '')}: static coefficients over the whole attitude range (surfaces, "
                 f"rates zero; xcg {sweep.get('xcg', float('nan')):.2f}; shaded = range of the source data)")
    return _save(fig, out)
