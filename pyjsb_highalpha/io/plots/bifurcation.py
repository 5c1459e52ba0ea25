"""Bifurcation diagrams in the paper's style (Goman, Khramtsovsky & Shapiro 2001, Figs. 6, 11, 12).

* :func:`plot_branches` -- equilibrium branches against a parameter (Fig. 6):
  one panel per quantity (alpha, p, r, spin rate Omega = psi-dot), stable parts
  solid, unstable parts dashed, folds as filled squares, Hopf points as open
  circles, branch points as crosses; periodic-orbit branches (optional) as
  the envelope of their extremes with dots.
* :func:`plot_regimes` -- equilibria and periodic-orbit branches against a
  parameter in the paper's Fig. 6 style: the equilibria in black, each
  cycle branch as the minimum and maximum of each quantity over the orbit in
  the colour of its regime (:data:`REGIME_COLORS`), solid where the orbit is
  stable, dashed where not, its Hopf origin, folds of cycles and period
  doublings marked.
* :func:`plot_balance_curves` -- the steady-spin balance curves in the
  alpha-Omega plane (Fig. 11): the zero level of the pitch-moment residual
  (solid) and of the roll-yaw residual (dashed), one panel per asymmetry
  level; spin equilibria at their intersections in the paper's legend
  (:data:`SPIN_MARKERS`: stable filled circles, aperiodically unstable open
  squares, oscillatorily unstable open circles).
* :func:`plot_spin_continuation` -- the spin equilibria continued in the
  asymmetry (alpha and Omega against it), the levels of the balance-curve
  panels as vertical lines and their equilibria marked as there.
* :func:`plot_potential` -- the pitch-moment potential ``U(alpha) = -int Cm
  dalpha`` (Fig. 12) for one or more tail settings, with the wells and the
  barrier marked.

The data come as plain mappings of 1-D arrays (generic: this layer does not
import the analysis), e.g. the tables of
:mod:`pyjsb_highalpha.apps.bifurcation`.  Line ``j`` of a panel is
``ax.lines[j]``: tests read the plotted data back with ``get_xdata()`` and
``get_ydata()``.
"""
from __future__ import annotations

from typing import Mapping, Sequence

import numpy as np

from pyjsb_highalpha.io.plots.style import MARGINS_IN, checked_image_path, line_style, new_figure, paper_style, save

__all__ = ["plot_branches", "plot_regimes", "REGIME_COLORS", "plot_balance_curves", "plot_spin_continuation",
           "plot_potential", "plot_two_parameter", "plot_cycles", "plot_closed_loop", "SPIN_MARKERS"]

#: axis labels of the quantities a branch table may hold
QUANTITY_LABELS = {"alpha_deg": r"$\alpha$, deg", "beta_deg": r"$\beta$, deg", "p_rad_s": "p, rad/s",
                   "q_rad_s": "q, rad/s", "r_rad_s": "r, rad/s", "omega_rad_s": r"$\Omega$, rad/s",
                   "omega_deg_s": r"$\Omega = \dot\psi$, deg/s", "V_fps": "V, ft/s", "theta_deg": r"$\theta$, deg",
                   "phi_deg": r"$\phi$, deg"}

#: marker of each special-point kind: (marker, filled)
MARKERS = {"fold": ("s", True), "hopf": ("o", False), "branch": ("x", True), "fold_cycle": ("D", False),
           "period_doubling": ("^", False)}
#: legend text of each special-point kind
MARKER_LABELS = {"fold": "fold", "hopf": "Hopf point", "branch": "branch point", "fold_cycle": "fold of cycles",
                 "period_doubling": "period doubling"}
#: marker of each spin type of the paper's Fig. 11 legend: type -> (marker, filled, legend text)
SPIN_MARKERS = {"stable": ("o", True, "stable spin"),
                "aperiodically unstable": ("s", False, "aperiodically unstable spin"),
                "oscillatorily unstable": ("o", False, "oscillatorily unstable spin")}
#: colour of each periodic-orbit regime of :func:`plot_regimes` (any other regime: grey)
REGIME_COLORS = {"wing rock": "tab:blue", "roll coupling": "tab:green", "oscillatory spin": "tab:red",
                 "pitch oscillation": "tab:purple"}
#: colour of the spin-equilibrium markers
_SPIN_COLOR = "tab:red"
#: height of one more row of a figure legend below the axes, in
_LEGEND_ROW_IN = 0.17


def _key(kinds=(), *, stability=True, cycles=False, color="k"):
    """Proxy artists and texts of the line-style and marker key (not drawn in any axes).

    Parameters
    ----------
    kinds : iterable of str
        Special-point kinds present (in :data:`MARKERS` order in the key).
    stability : bool
        Include "stable" (solid) and "unstable" (dashed).
    cycles : bool
        Include the periodic-orbit envelopes (dotted, grey dots) and stable orbits (black dots).
    color : str
        Colour of the proxies.

    Returns
    -------
    (list, list)
        Handles (:class:`matplotlib.lines.Line2D`) and their texts.
    """
    from matplotlib.lines import Line2D

    handles, texts = [], []
    if stability:
        handles += [Line2D([], [], color=color, ls="-", lw=1.3), Line2D([], [], color=color, ls="--", lw=0.9)]
        texts += ["stable", "unstable"]
    present = set(kinds)
    for kind in [k for k in MARKERS if k in present] + sorted(present - set(MARKERS)):
        mk, filled = MARKERS.get(kind, ("*", True))
        handles.append(Line2D([], [], ls="none", marker=mk, ms=5, color=color, mfc=color if filled else "white",
                              mec=color))
        texts.append(MARKER_LABELS.get(kind, kind))
    if cycles:
        handles += [Line2D([], [], ls=":", color="tab:gray", marker=".", ms=3),
                    Line2D([], [], ls="none", marker="o", ms=3, color="k")]
        texts += ["periodic orbits (min, max)", "stable orbit"]
    return handles, texts


def _legend_rows(n, ncol):
    return max(1, -(-n // ncol))


def stability_runs(stable) -> list[tuple[int, int, bool]]:
    """Split a branch into runs of equal stability.

    Consecutive runs share their boundary point, so the drawn line is continuous.

    Parameters
    ----------
    stable : array_like of bool
        Stability of each branch point.

    Returns
    -------
    list of (int, int, bool)
        ``(start, stop, stable)``: points ``start .. stop - 1`` (inclusive of the shared boundary).

    Examples
    --------
    >>> stability_runs([True, True, False, False, True])
    [(0, 3, True), (2, 5, False), (4, 5, True)]
    """
    s = np.asarray(stable, dtype=bool)
    runs = []
    i = 0
    n = s.size
    while i < n:
        j = i
        while j + 1 < n and s[j + 1] == s[i]:
            j += 1
        runs.append((i, min(j + 2, n), bool(s[i])))
        i = j + 1
    return runs


def _stacked_figure(n_rows, n_key, ncol, *, width_in, row_height_in, title):
    """A column of ``n_rows`` axes with room below for a legend of ``n_key`` entries in ``ncol`` columns."""
    extra = (_legend_rows(n_key, ncol) - 1) * _LEGEND_ROW_IN
    return new_figure(n_rows, 1, width_in=width_in, row_height_in=row_height_in, title=title,
                      legend_below=n_key > 0, margins_in={"bottom": MARGINS_IN["bottom"] + extra})


def _draw_stability_runs(fig, branches, param, quantities, lw):
    """Each branch's quantity ``k`` on axis ``k`` in black, solid where stable (line width ``lw[0]``),
    dashed where unstable (``lw[1]``)."""
    for br in branches:
        p = np.asarray(br[param], dtype=float)
        st = np.asarray(br["stable"], dtype=bool)
        for k, q in enumerate(quantities):
            y = np.asarray(br[q], dtype=float)
            for a, b, s in stability_runs(st):
                fig.axes[k].plot(p[a:b], y[a:b], color="k", ls="-" if s else "--", lw=lw[0] if s else lw[1])


def _draw_special_points(fig, branches, param, quantities, ms):
    """Each branch's special points (folds, Hopf points, ...) on every axis whose quantity they carry, with the
    marker of :data:`MARKERS` (open or filled) in black, above the lines."""
    for br in branches:
        for sp in br.get("special_points", ()) or ():
            mk, filled = MARKERS.get(sp["kind"], ("*", True))
            for k, q in enumerate(quantities):
                if q in sp:
                    fig.axes[k].plot([sp[param]], [sp[q]], ls="none", marker=mk, ms=ms, color="k",
                                     mfc="k" if filled else "white", mec="k", zorder=5)


def plot_branches(branches: Sequence[Mapping], out=None, *, quantities: Sequence[str] = ("alpha_deg", "p_rad_s",
                  "r_rad_s", "omega_deg_s"), xlabel: str = "p", title: str | None = None,
                  labels: Sequence[str] | None = None, cycles: Sequence[Mapping] | None = None,
                  width_in: float = 5.5, row_height_in: float = 1.5, param: str = "param"):
    """Equilibrium branches against the parameter, one panel per quantity (Fig. 6 style).

    Parameters
    ----------
    branches : sequence of mapping
        Each with the parameter values (key ``param``), the ``quantities`` (1-D arrays of the
        same length), ``"stable"`` (bool array) and optionally ``"special_points"``: a list of
        mappings with ``"kind"`` (``fold``, ``hopf``, ``branch``...), the parameter and the quantities.
    out : str or pathlib.Path, optional
        Image file.
    quantities : sequence of str
        Columns to draw, one panel each (labels from :data:`QUANTITY_LABELS`).
    xlabel : str
        Label of the parameter axis.
    title : str, optional
        Figure title.
    labels : sequence of str, optional
        Legend label per branch.
    cycles : sequence of mapping, optional
        Periodic-orbit branches: the parameter, ``"stable"`` and ``"<q>_min"``/``"<q>_max"`` per
        quantity (drawn as dotted envelopes with dots).
    width_in, row_height_in : float
        Figure size, in.
    param : str
        Key of the parameter in the branch, special-point and cycle mappings.

    Returns
    -------
    matplotlib.figure.Figure
        Axis ``k`` shows quantity ``k``; every stability run of every branch is one line
        (solid = stable, dashed = unstable), followed by the special-point markers.  The figure
        legend below the axes (``fig.legends[0]``) has the branch labels (when given), then the
        key of the line styles and of the markers drawn (stable, unstable, fold, Hopf point, ...,
        periodic orbits).
    """
    if out is not None:
        checked_image_path(out)
    quantities = list(quantities)
    kinds = [sp["kind"] for br in branches for sp in (br.get("special_points", ()) or ())
             if any(q in sp for q in quantities)]
    n_key = 2 * bool(branches) + len(set(kinds)) + 2 * bool(cycles) + (len(labels) if labels else 0)
    ncol = 4
    fig = _stacked_figure(len(quantities), n_key, ncol, width_in=width_in, row_height_in=row_height_in, title=title)
    with paper_style():
        handles = []
        for j, br in enumerate(branches):
            color, _ = line_style(j)
            p = np.asarray(br[param], dtype=float)
            st = np.asarray(br["stable"], dtype=bool)
            for k, q in enumerate(quantities):
                ax = fig.axes[k]
                y = np.asarray(br[q], dtype=float)
                for a, b, s in stability_runs(st):
                    (ln,) = ax.plot(p[a:b], y[a:b], color=color, ls="-" if s else "--",
                                    lw=1.3 if s else 0.9)
                    if k == 0 and a == 0 and labels:
                        handles.append((ln, labels[j]))
            for sp in br.get("special_points", ()) or ():
                mk, filled = MARKERS.get(sp["kind"], ("*", True))
                for k, q in enumerate(quantities):
                    if q in sp:
                        fig.axes[k].plot([sp[param]], [sp[q]], ls="none", marker=mk, ms=5, color=color,
                                         mfc=color if filled else "white", mec=color, zorder=5)
        for j, cy in enumerate(cycles or ()):
            p = np.asarray(cy[param], dtype=float)
            st = np.asarray(cy["stable"], dtype=bool)
            for k, q in enumerate(quantities):
                for side in ("min", "max"):
                    key = f"{q}_{side}"
                    if key in cy:
                        y = np.asarray(cy[key], dtype=float)
                        fig.axes[k].plot(p, y, ls=":", color="tab:gray", marker=".", ms=3)
                        fig.axes[k].plot(p[st], y[st], ls="none", marker="o", ms=3, color="k")
        for k, q in enumerate(quantities):
            fig.axes[k].set_ylabel(QUANTITY_LABELS.get(q, q))
        fig.axes[-1].set_xlabel(xlabel)
        key_h, key_t = _key(kinds, stability=bool(branches), cycles=bool(cycles), color="k")
        hs = [h for h, _ in handles] + key_h
        ts = [t for _, t in handles] + key_t
        if hs:
            fig.legend(hs, ts, loc="lower center", ncol=min(ncol, len(hs)), frameon=False,
                       bbox_to_anchor=(0.5, 0.0), borderaxespad=0.2)
    if out is not None:
        save(fig, out)
    return fig


def plot_regimes(branches: Sequence[Mapping], cycles: Sequence[Mapping], out=None, *,
                 quantities: Sequence[str] = ("alpha_deg", "p_rad_s", "r_rad_s", "omega_deg_s"), xlabel: str = "p",
                 title: str | None = None, width_in: float = 6.0, row_height_in: float = 1.6, param: str = "param"):
    """Equilibria and periodic-orbit branches against the parameter, as the paper's Fig. 6 draws them.

    Parameters
    ----------
    branches : sequence of mapping
        Equilibrium branches as for :func:`plot_branches` (the parameter, the ``quantities``,
        ``"stable"``, optional ``"special_points"``); drawn in black, solid stable, dashed unstable,
        folds as filled squares and Hopf points as open circles.
    cycles : sequence of mapping
        Periodic-orbit branches: the parameter, ``"stable"`` (bool per orbit), ``"regime"`` (str, the
        legend entry and, through :data:`REGIME_COLORS`, the colour), ``"<q>_min"`` and ``"<q>_max"``
        (the extremes over each orbit, unit of ``q``) for the quantities that have them, and optionally
        ``"special_points"`` (mappings with ``"kind"``: ``fold_cycle`` or ``period_doubling``, the
        parameter and ``"<q>_max"``).
    out : str or pathlib.Path, optional
        Image file.
    quantities : sequence of str
        One panel each (labels from :data:`QUANTITY_LABELS`).
    xlabel : str
        Label of the parameter axis.
    title : str, optional
        Figure title.
    width_in, row_height_in : float
        Figure size, in.
    param : str
        Key of the parameter in every mapping.

    Returns
    -------
    matplotlib.figure.Figure
        Axis ``k`` shows quantity ``k``: first the equilibrium lines (one per stability run), then per
        cycle branch and extreme (min, max) one line per stability run in the regime's colour with a dot
        per orbit (filled where stable; its ``get_label()`` is ``"<regime> <branch index> <min|max>"``),
        then the markers.  The legend below
        the axes lists stable/unstable, the markers drawn and the regimes.
    """
    from matplotlib.lines import Line2D

    if out is not None:
        checked_image_path(out)
    quantities = list(quantities)
    kinds = [sp["kind"] for br in branches for sp in (br.get("special_points", ()) or ())
             if any(q in sp for q in quantities)]
    kinds += [sp["kind"] for cy in cycles for sp in (cy.get("special_points", ()) or ())]
    regimes = list(dict.fromkeys(str(cy.get("regime", "periodic orbits")) for cy in cycles))
    n_key = 2 + len(set(kinds)) + len(regimes)
    ncol = 4
    fig = _stacked_figure(len(quantities), n_key, ncol, width_in=width_in, row_height_in=row_height_in, title=title)
    with paper_style():
        _draw_stability_runs(fig, branches, param, quantities, lw=(1.2, 0.7))
        for j, cy in enumerate(cycles):
            regime = str(cy.get("regime", "periodic orbits"))
            color = REGIME_COLORS.get(regime, "tab:gray")
            p = np.asarray(cy[param], dtype=float)
            st = np.asarray(cy["stable"], dtype=bool)
            for k, q in enumerate(quantities):
                for side in ("min", "max"):
                    if f"{q}_{side}" not in cy:
                        continue
                    y = np.asarray(cy[f"{q}_{side}"], dtype=float)
                    for a, b, s in stability_runs(st):
                        fig.axes[k].plot(p[a:b], y[a:b], color=color, ls="-" if s else "--", lw=1.6 if s else 1.0,
                                         marker="o", ms=2.5, mfc=color if s else "white", mec=color,
                                         label=f"{regime} {j} {side}")
        _draw_special_points(fig, branches, param, quantities, ms=4)
        for cy in cycles:
            color = REGIME_COLORS.get(str(cy.get("regime", "")), "tab:gray")
            for sp in cy.get("special_points", ()) or ():
                mk, filled = MARKERS.get(sp["kind"], ("*", True))
                for k, q in enumerate(quantities):
                    if f"{q}_max" in sp:
                        fig.axes[k].plot([sp[param]], [sp[f"{q}_max"]], ls="none", marker=mk, ms=5, color=color,
                                         mfc=color if filled else "white", mec=color, zorder=6)
        for k, q in enumerate(quantities):
            fig.axes[k].set_ylabel(QUANTITY_LABELS.get(q, q))
        fig.axes[-1].set_xlabel(xlabel)
        hs, ts = _key(kinds, stability=True, color="k")
        for regime in regimes:
            hs.append(Line2D([], [], color=REGIME_COLORS.get(regime, "tab:gray"), lw=1.6))
            ts.append(f"{regime} (cycle min, max)")
        fig.legend(hs, ts, loc="lower center", ncol=min(ncol, len(hs)), frameon=False, bbox_to_anchor=(0.5, 0.0),
                   borderaxespad=0.2)
    if out is not None:
        save(fig, out)
    return fig


def zero_contours(x, y, z) -> list[np.ndarray]:
    """The zero level of a field sampled on a grid, as polylines.

    Parameters
    ----------
    x : array_like, shape (nx,)
        Abscissae of the grid columns.
    y : array_like, shape (ny,)
        Ordinates of the grid rows.
    z : array_like, shape (ny, nx)
        Field values (NaN where undefined: no line there).

    Returns
    -------
    list of numpy.ndarray
        Each of shape (m, 2): points ``(x, y)`` of one polyline of ``z = 0``.

    Examples
    --------
    >>> xs = np.linspace(-1, 1, 21); ys = np.linspace(-1, 1, 21)
    >>> lines = zero_contours(xs, ys, xs[None, :] - 0.25 + 0 * ys[:, None])
    >>> bool(np.allclose(lines[0][:, 0], 0.25))
    True
    """
    import contourpy

    z = np.ma.masked_invalid(np.asarray(z, dtype=float))
    gen = contourpy.contour_generator(np.asarray(x, float), np.asarray(y, float), z)
    return [np.asarray(seg) for seg in gen.lines(0.0) if len(seg) > 1]


def _spin_types(eq) -> np.ndarray:
    """The type of each equilibrium of a mapping: its ``"stability"`` or, without one, from ``"stable"``."""
    if "stability" in eq:
        return np.asarray([str(t) for t in eq["stability"]], dtype=object)
    st = np.asarray(eq.get("stable", []), bool)
    return np.asarray(["stable" if s else "unstable" for s in st], dtype=object)


def _spin_marks(ax, xs, ys, types, ms=6):
    """One marker line per type of :data:`SPIN_MARKERS` (in its order, possibly empty), then the untyped."""
    xs, ys = np.asarray(xs, float), np.asarray(ys, float)
    for kind, (mk, filled, _) in SPIN_MARKERS.items():
        sel = types == kind
        ax.plot(xs[sel], ys[sel], ls="none", marker=mk, ms=ms, color=_SPIN_COLOR,
                mfc=_SPIN_COLOR if filled else "white", mec=_SPIN_COLOR, zorder=6, label=f"_{kind}")
    rest = ~np.isin(types, list(SPIN_MARKERS))
    if np.any(rest):
        ax.plot(xs[rest], ys[rest], ls="none", marker="x", ms=ms, color=_SPIN_COLOR, zorder=6, label="_unstable")


def _spin_key():
    from matplotlib.lines import Line2D

    return ([Line2D([], [], ls="none", marker=mk, ms=6, color=_SPIN_COLOR, mfc=_SPIN_COLOR if filled else "white",
                    mec=_SPIN_COLOR) for mk, filled, _ in SPIN_MARKERS.values()],
            [t for _, _, t in SPIN_MARKERS.values()])


def plot_balance_curves(panels: Sequence[Mapping], out=None, *, title: str | None = None,
                        width_in: float = 7.5, height_in: float = 2.8):
    """Steady-spin balance curves in the alpha-Omega plane, one panel per asymmetry level (Fig. 11 style).

    Parameters
    ----------
    panels : sequence of mapping
        Each with ``"label"`` (panel title, e.g. ``"Cn0 = 0.06"``), ``"alpha_deg"`` (nx,),
        ``"omega_deg_s"`` (ny,), ``"pitch"`` and ``"rollyaw"`` (ny, nx residual fields whose
        zero levels are drawn), and ``"equilibria"``: a mapping with ``"alpha_deg"`` and
        ``"omega_deg_s"`` arrays and ``"stability"`` (a key of :data:`SPIN_MARKERS` per equilibrium)
        or, without it, ``"stable"`` (bool; the unstable ones are then drawn as crosses).
    out : str or pathlib.Path, optional
        Image file.
    title : str, optional
        Figure title.
    width_in, height_in : float
        Figure size, in.

    Returns
    -------
    matplotlib.figure.Figure
        In each axis the pitch-balance polylines come first (solid black), then the roll-yaw
        ones (dashed blue), then one marker line per type of :data:`SPIN_MARKERS` (in its order,
        possibly empty) and, for equilibria given by ``"stable"`` only, one line of the unstable ones.
    """
    if out is not None:
        checked_image_path(out)
    fig = new_figure(1, len(panels), width_in=width_in, height_in=height_in, title=title, sharex=False,
                     legend_below=True, margins_in={"wspace": 0.45, "bottom": MARGINS_IN["bottom"] + _LEGEND_ROW_IN})
    with paper_style():
        for ax, pn in zip(fig.axes, panels):
            a, om = pn["alpha_deg"], pn["omega_deg_s"]
            for seg in zero_contours(a, om, pn["pitch"]):
                ax.plot(seg[:, 0], seg[:, 1], color="k", ls="-", lw=1.2, label="_pitch")
            for seg in zero_contours(a, om, pn["rollyaw"]):
                ax.plot(seg[:, 0], seg[:, 1], color="tab:blue", ls="--", lw=1.0, label="_rollyaw")
            eq = pn.get("equilibria") or {}
            _spin_marks(ax, eq.get("alpha_deg", []), eq.get("omega_deg_s", []), _spin_types(eq))
            ax.set_title(pn.get("label", ""))
            ax.set_xlabel(r"$\alpha$, deg")
            ax.set_xlim(float(np.min(a)), float(np.max(a)))
            ax.set_ylim(float(np.min(om)), float(np.max(om)))
        fig.axes[0].set_ylabel(r"$\Omega = \dot\psi$, deg/s")
        from matplotlib.lines import Line2D

        hs, ts = _spin_key()
        fig.legend([Line2D([], [], color="k"), Line2D([], [], color="tab:blue", ls="--")] + hs,
                   ["pitch-moment balance", "roll-yaw balance"] + ts, loc="lower center", ncol=3, frameon=False,
                   bbox_to_anchor=(0.5, 0.0), borderaxespad=0.2)
    if out is not None:
        save(fig, out)
    return fig


def plot_spin_continuation(branches: Sequence[Mapping], out=None, *, levels: Sequence[float] = (),
                           marks: Mapping | None = None, quantities: Sequence[str] = ("alpha_deg", "omega_deg_s"),
                           xlabel: str = "p", title: str | None = None, param: str = "param",
                           reference: tuple | None = None, width_in: float = 5.5, row_height_in: float = 1.9):
    """Spin equilibria continued in a parameter, with the levels of the balance-curve panels (Fig. 11 style).

    Every branch is drawn in black (stable solid, unstable dashed, folds and Hopf points as in
    :func:`plot_branches`); each of ``levels`` is a dotted vertical line, and the equilibria found
    there (``marks``) are drawn over the branches with the markers of :data:`SPIN_MARKERS`.

    Parameters
    ----------
    branches : sequence of mapping
        As in :func:`plot_branches`: the parameter (key ``param``), the ``quantities``, ``"stable"``
        and optionally ``"special_points"``.
    out : str or pathlib.Path, optional
        Image file.
    levels : sequence of float
        Parameter values of the balance-curve panels, unit of the parameter.
    marks : mapping, optional
        The equilibria at the levels: ``param``, the ``quantities`` and ``"stability"`` (a key of
        :data:`SPIN_MARKERS`) per equilibrium.
    quantities : sequence of str
        Columns to draw, one panel each (labels from :data:`QUANTITY_LABELS`).
    xlabel : str
        Label of the parameter axis.
    title : str, optional
        Figure title.
    param : str
        Key of the parameter.
    reference : (float, str), optional
        A further parameter value drawn as a dash-dotted vertical line with its legend text (e.g. the
        value a flight flies), unit of the parameter.
    width_in, row_height_in : float
        Figure size, in.

    Returns
    -------
    matplotlib.figure.Figure
        Axis ``k`` shows quantity ``k``: first the branches' stability runs, then the special
        points, then one vertical line per level (and the reference line), then one marker line per
        type of :data:`SPIN_MARKERS` (in its order, possibly empty).
    """
    if out is not None:
        checked_image_path(out)
    quantities = list(quantities)
    kinds = sorted({sp["kind"] for br in branches for sp in (br.get("special_points", ()) or ())},
                   key=lambda k: (list(MARKERS).index(k) if k in MARKERS else len(MARKERS), k))
    n_key = 2 + len(kinds) + len(SPIN_MARKERS) + (reference is not None)
    ncol = 3
    fig = _stacked_figure(len(quantities), n_key, ncol, width_in=width_in, row_height_in=row_height_in, title=title)
    with paper_style():
        _draw_stability_runs(fig, branches, param, quantities, lw=(1.3, 0.9))
        _draw_special_points(fig, branches, param, quantities, ms=5)
        marks = marks or {}
        types = np.asarray([str(t) for t in marks.get("stability", [])], dtype=object)
        for k, q in enumerate(quantities):
            ax = fig.axes[k]
            for c in levels:
                ax.axvline(float(c), color="tab:gray", ls=":", lw=0.9)
            if reference is not None:
                ax.axvline(float(reference[0]), color="tab:gray", ls="-.", lw=0.9)
            _spin_marks(ax, marks.get(param, []), marks.get(q, []), types, ms=5)
            ax.set_ylabel(QUANTITY_LABELS.get(q, q))
        fig.axes[-1].set_xlabel(xlabel)
        key_h, key_t = _key(kinds, stability=True, color="k")
        hs, ts = _spin_key()
        if reference is not None:
            from matplotlib.lines import Line2D

            hs, ts = hs + [Line2D([], [], color="tab:gray", ls="-.", lw=0.9)], ts + [str(reference[1])]
        fig.legend(key_h + hs, key_t + ts, loc="lower center", ncol=ncol, frameon=False,
                   bbox_to_anchor=(0.5, 0.0), borderaxespad=0.2)
    if out is not None:
        save(fig, out)
    return fig


def plot_potential(alpha_deg, potentials: Mapping[str, np.ndarray], out=None, *, marks: Sequence[Mapping] = (),
                   title: str | None = None, note: str | None = None, width_in: float = 5.0,
                   row_height_in: float = 2.6):
    """Pitch-moment potential ``U(alpha)`` for one or more tail settings (Fig. 12 style).

    Parameters
    ----------
    alpha_deg : array_like
        Angle of attack, deg.
    potentials : mapping of str to array_like
        Label -> ``U(alpha)`` (same length as ``alpha_deg``), drawn in order (line ``j``).
    out : str or pathlib.Path, optional
        Image file.
    marks : sequence of mapping
        Points to mark after the curves: ``"alpha_deg"``, ``"U"``, ``"label"`` and ``"kind"``
        (``"well"`` filled circle, ``"barrier"`` open triangle).
    title : str, optional
        Figure title.
    note : str, optional
        Text written in the upper left corner (e.g. the energy per rocking cycle).
    width_in, row_height_in : float
        Figure size, in.

    Returns
    -------
    matplotlib.figure.Figure
        ``ax.lines[j]`` is potential ``j``; the marks follow.
    """
    if out is not None:
        checked_image_path(out)
    fig = new_figure(1, 1, width_in=width_in, row_height_in=row_height_in, title=title, legend_below=True)
    a = np.asarray(alpha_deg, dtype=float)
    with paper_style():
        ax = fig.axes[0]
        for j, (lab, u) in enumerate(potentials.items()):
            color, ls = line_style(j)
            ax.plot(a, np.asarray(u, float), color=color, ls=ls, label=lab)
        for m in marks:
            well = m.get("kind") == "well"
            ax.plot([m["alpha_deg"]], [m["U"]], ls="none", marker="o" if well else "^", ms=6,
                    color="tab:red", mfc="tab:red" if well else "white")
            ax.annotate(m.get("label", ""), (m["alpha_deg"], m["U"]), textcoords="offset points",
                        xytext=(4, -10 if well else 6), fontsize=7)
        if note:
            ax.text(0.02, 0.96, note, transform=ax.transAxes, va="top", fontsize=7)
        ax.set_xlabel(r"$\alpha$, deg")
        ax.set_ylabel(r"$U(\alpha) = -\int C_m\,d\alpha$")
        fig.legend(loc="lower center", ncol=max(1, len(potentials)), frameon=False)
    if out is not None:
        save(fig, out)
    return fig


#: colour of each two-parameter curve kind
CURVE_COLORS = {"fold": "tab:blue", "hopf": "tab:red"}


def plot_two_parameter(curves: Sequence[Mapping], out=None, *, xlabel: str = "p1", ylabel: str = "p2",
                       title: str | None = None, width_in: float = 5.0, row_height_in: float = 3.2):
    """Fold and Hopf curves in a parameter plane: the departure boundaries.

    Parameters
    ----------
    curves : sequence of mapping
        One per curve: ``"kind"`` (``"fold"`` solid blue, ``"hopf"`` dashed red), ``"p1"``, ``"p2"``
        (arrays, parameter units) and optionally ``"start"`` = ``(p1, p2)`` of the special point it was
        continued from (drawn as that kind's marker, :data:`MARKERS`).
    out : str or pathlib.Path, optional
        Image file.
    xlabel, ylabel : str
        Axis labels (the two parameters, with units).
    title : str, optional
        Figure title.
    width_in, row_height_in : float
        Figure size, in.

    Returns
    -------
    matplotlib.figure.Figure
        ``ax.lines[j]`` is curve ``j`` (x = p1, y = p2), in order; the start markers follow.  The
        figure legend names each curve kind and each kind of start point.
    """
    if out is not None:
        checked_image_path(out)
    fig = new_figure(1, 1, width_in=width_in, row_height_in=row_height_in, title=title, legend_below=True)
    with paper_style():
        ax = fig.axes[0]
        seen = set()
        for c in curves:
            kind = c["kind"]
            lab = None if kind in seen else {"fold": "fold curve", "hopf": "Hopf curve"}.get(kind, kind)
            seen.add(kind)
            ax.plot(np.asarray(c["p1"], float), np.asarray(c["p2"], float), color=CURVE_COLORS.get(kind, "k"),
                    ls="-" if kind == "fold" else "--", lw=1.2, label=lab)
        starts = []
        for c in curves:
            if c.get("start") is not None:
                mk, filled = MARKERS.get(c["kind"], ("x", True))
                col = CURVE_COLORS.get(c["kind"], "k")
                lab = None if c["kind"] in starts else f"{MARKER_LABELS.get(c['kind'], c['kind'])} (start)"
                starts.append(c["kind"])
                ax.plot([c["start"][0]], [c["start"][1]], ls="none", marker=mk, ms=5, color=col,
                        mfc=col if filled else "white", label=lab)
        ax.set_xlabel(xlabel)
        ax.set_ylabel(ylabel)
        if curves:
            fig.legend(loc="lower center", ncol=max(1, len(seen) + len(set(starts))), frameon=False)
    if out is not None:
        save(fig, out)
    return fig


def plot_cycles(panels: Sequence[Mapping], out=None, *, title: str | None = None, width_in: float = 7.0,
                row_height_in: float = 2.4):
    """Periodic orbits against the simulation: alpha over one period, and the Poincare return map.

    Parameters
    ----------
    panels : sequence of mapping
        One row each: ``"label"``; ``"t_sim"``, ``"alpha_sim"`` (s, deg: the simulation over about one
        period, time from its section crossing); ``"t_cycle"``, ``"alpha_cycle"`` (the shooting
        orbit, same origin); ``"map_k"``, ``"map_next"`` (deg: the section's alpha at crossings
        ``k`` and ``k + 1``); ``"fixed"`` (deg: the cycle's alpha at the section, or None).
    out : str or pathlib.Path, optional
        Image file.
    title : str, optional
        Figure title.
    width_in, row_height_in : float
        Figure size, in.

    Returns
    -------
    matplotlib.figure.Figure
        Row ``i``: ``fig.axes[2 i]`` the time histories (``lines[0]`` simulation, ``lines[1]`` cycle),
        ``fig.axes[2 i + 1]`` the return map (``lines[0]`` the points, ``lines[1]`` the diagonal,
        ``lines[2]`` the cycle's fixed point when given).
    """
    from matplotlib.figure import Figure

    if out is not None:
        checked_image_path(out)
    n = max(1, len(panels))
    fig = Figure(figsize=(width_in, row_height_in * n + (0.4 if title else 0.0)), dpi=120)
    with paper_style():
        axs = fig.subplots(n, 2, squeeze=False, gridspec_kw={"width_ratios": [2.2, 1.0]})
        for i, pnl in enumerate(panels):
            a0, a1 = axs[i]
            a0.plot(np.asarray(pnl["t_sim"], float), np.asarray(pnl["alpha_sim"], float), color="k", lw=1.2,
                    label="simulation")
            a0.plot(np.asarray(pnl["t_cycle"], float), np.asarray(pnl["alpha_cycle"], float), color="tab:red",
                    ls="--", lw=1.2, label="periodic orbit (shooting)")
            a0.set_ylabel(r"$\alpha$, deg")
            a0.set_title(pnl.get("label", ""), fontsize=8, loc="left")
            xk, xn = np.asarray(pnl["map_k"], float), np.asarray(pnl["map_next"], float)
            a1.plot(xk, xn, ls="none", marker=".", ms=4, color="k")
            pts = np.concatenate([xk, xn] + ([np.atleast_1d(float(pnl["fixed"]))] if pnl.get("fixed") is not None
                                            else []))
            lo = float(np.min(pts)) if pts.size else 0.0
            hi = float(np.max(pts)) if pts.size else 1.0
            pad = 0.1 * (hi - lo) + 1e-3
            a1.plot([lo - pad, hi + pad], [lo - pad, hi + pad], color="0.6", lw=0.8)
            if pnl.get("fixed") is not None:
                a1.plot([pnl["fixed"]], [pnl["fixed"]], ls="none", marker="o", mfc="white", color="tab:red", ms=6)
            a1.set_xlabel(r"$\alpha_k$ at the section, deg")
            a1.set_ylabel(r"$\alpha_{k+1}$, deg")
            if i == n - 1:
                a0.set_xlabel("time from the section, s")
        if panels:
            axs[0][0].legend(loc="upper right", fontsize=7, frameon=False)
        if title:
            fig.suptitle(title, fontsize=9)
        fig.subplots_adjust(left=0.09, right=0.98, bottom=0.12 if n == 1 else 0.08, top=0.9 if title else 0.95,
                            wspace=0.35, hspace=0.45)
    if out is not None:
        save(fig, out)
    return fig


def plot_closed_loop(variants: Mapping[str, Mapping], out=None, *, title: str = "closed-loop equilibria"):
    """Straight-flight equilibria against the pitch stick for several FCS variants (closed-loop assessment).

    Parameters
    ----------
    variants : mapping of str to mapping
        Label -> table with ``stick`` (-1..1, negative = aft), ``alpha_deg``, ``tail_deg`` (deg) and
        ``stable`` (bool), one entry per equilibrium
        (:func:`pyjsb_highalpha.analysis.closed_loop.closed_loop_equilibria`).
    out : str or pathlib.Path, optional
        Image file to write.
    title : str
        Figure title.

    Returns
    -------
    matplotlib.figure.Figure
        Left axes alpha, right axes tail position; per variant two marker lines (stable filled,
        unstable open) on each, in the order of ``variants``.
    """
    if out is not None:
        checked_image_path(out)
    fig = new_figure(1, 2, width_in=10.0, row_height_in=3.4, title=title)
    with paper_style():
        axes = fig.axes
        for (label, d), mk in zip(variants.items(), ("o", "s", "^", "v", "D")):
            st = np.asarray(d["stable"], dtype=bool)
            for ax, col in zip(axes, ("alpha_deg", "tail_deg")):
                for stable, face in ((True, None), (False, "none")):
                    w = st == stable
                    ax.plot(np.asarray(d["stick"], float)[w], np.asarray(d[col], float)[w], mk, ms=4, mfc=face,
                            linestyle="none", label=f"{label} ({'stable' if stable else 'unstable'})")
        axes[0].set_ylabel(r"$\alpha$, deg")
        axes[1].set_ylabel("tail position, deg")
        for ax in axes:
            ax.set_xlabel("pitch stick fcs/elevator-cmd-norm (negative = aft)")
        axes[0].legend(fontsize=6, loc="best")
    if out is not None:
        save(fig, out)
    return fig
