"""An ensemble of replicated flights per swept value: median and inter-quartile band, fraction recovered.

The Fig. 14 ensemble (:mod:`pyjsb_highalpha.batch.ensemble`): for each variant
the median time to recover against the swept value with the band between the
lower and upper quartiles (upper panel, the paper's axes 0-50 s), and the
fraction of the replicates that recovered (lower panel).  A quartile that
lies among the replicates that did not recover is infinite: the median line
has a gap there and the band reaches the top of the axes.

The table has one row per (variant, value) with the columns
:data:`ENSEMBLE_COLUMNS`.
"""
from __future__ import annotations

import math
from typing import Mapping

import numpy as np

from pyjsb_highalpha.core.errors import InputError
from pyjsb_highalpha.io.plots.style import checked_image_path, line_style, new_figure, paper_style, save

__all__ = ["ENSEMBLE_COLUMNS", "plot_ensemble"]

#: columns :func:`plot_ensemble` reads: times in s (inf = not recovered), fraction in 0..1
ENSEMBLE_COLUMNS = ("variant", "value", "q1_s", "median_s", "q3_s", "fraction_recovered")


def plot_ensemble(table, out=None, *, title: str | None = None, xlabel: str = "$C_{n0}$",
                  top_s: float = 50.0, xlim: tuple | None = (0.0, 0.15)):
    """Median and inter-quartile band of the time to recover, and the fraction recovered.

    Parameters
    ----------
    table : mapping or result object
        Columns :data:`ENSEMBLE_COLUMNS` (an object with ``as_dict()`` is read through it).
    out : str or pathlib.Path, optional
        Image file (``.png`` added when it has no ending), checked before drawing.
    title : str, optional
        Figure title.
    xlabel : str
        Label of the swept value.
    top_s : float
        Top of the time axis, s (the paper's 50 s).
    xlim : (float, float) or None
        Range of the swept value (the paper's 0-0.15); ``None``: automatic.

    Returns
    -------
    matplotlib.figure.Figure
        Two axes.  Upper: per variant ``j`` (table order) ``lines[j]`` is the
        median (x = values, y = median time, NaN where not recovered), and
        ``collections[j]`` the quartile band (infinite quartiles drawn at
        ``top_s``).  Lower: ``lines[j]`` the fraction recovered.

    Raises
    ------
    InputError
        A missing column, columns of different lengths, a non-positive ``top_s``, an unwritable ``out``.

    Examples
    --------
    >>> fig = plot_ensemble({"variant": ["a", "a"], "value": [0.0, 0.1], "q1_s": [10.0, 20.0],
    ...                      "median_s": [12.0, float("inf")], "q3_s": [14.0, float("inf")],
    ...                      "fraction_recovered": [1.0, 0.3]})
    >>> fig.axes[0].lines[0].get_ydata().tolist(), fig.axes[1].lines[0].get_ydata().tolist()
    ([12.0, nan], [1.0, 0.3])
    """
    out = None if out is None else checked_image_path(out)
    cols = table.as_dict() if hasattr(table, "as_dict") and not isinstance(table, Mapping) else table
    missing = [c for c in ENSEMBLE_COLUMNS if c not in cols]
    if missing:
        raise InputError(f"ensemble table: missing columns: {', '.join(missing)}")
    top = float(top_s)
    if not (math.isfinite(top) and top > 0):
        raise InputError(f"plot_ensemble: top_s = {top_s}: must be a positive number of seconds")
    variant = [str(v) for v in cols["variant"]]
    arr = {c: np.array([np.nan if v is None else float(v) for v in cols[c]], dtype=float)
           for c in ENSEMBLE_COLUMNS[1:]}
    if any(a.size != len(variant) for a in arr.values()):
        raise InputError("ensemble table: columns of different lengths")
    labels = list(dict.fromkeys(variant))
    with paper_style():
        fig = new_figure(2, 1, width_in=5.5, height_in=5.6, title=title, legend_below=True,
                         margins_in={"left": 0.7, "bottom": 0.55, "right": 0.15, "top": 0.3, "hspace": 0.25})
        ax, axf = fig.axes[0], fig.axes[1]
        for j, label in enumerate(labels):
            sel = np.array([v == label for v in variant])
            order = np.argsort(arr["value"][sel], kind="stable")
            x = arr["value"][sel][order]
            med = arr["median_s"][sel][order]
            q1 = arr["q1_s"][sel][order]
            q3 = arr["q3_s"][sel][order]
            frac = arr["fraction_recovered"][sel][order]
            color, ls = line_style(j)
            ax.plot(x, np.where(np.isfinite(med), med, np.nan), color=color, ls=ls, marker="o", ms=4,
                    label=f"{label}: median")
            lo = np.where(np.isfinite(q1), q1, np.where(np.isinf(q1), top, np.nan))
            hi = np.where(np.isfinite(q3), np.minimum(q3, top), np.where(np.isinf(q3), top, np.nan))
            ax.fill_between(x, lo, hi, color=color, alpha=0.18, lw=0, label=f"{label}: quartiles")
            axf.plot(x, frac, color=color, ls=ls, marker="o", ms=4, label=label)
        ax.set_ylabel("time to recover, s")
        ax.set_ylim(0.0, top)
        axf.set_ylabel("fraction recovered")
        axf.set_ylim(-0.03, 1.03)
        axf.set_xlabel(xlabel)
        if xlim is not None:
            ax.set_xlim(*xlim)
        fig.legend(*ax.get_legend_handles_labels(), loc="lower center", ncol=2, frameon=False,
                   bbox_to_anchor=(0.5, 0.0))
        if out is not None:
            save(fig, out)
    return fig
