"""Paper-style figures of recorded flights (matplotlib, Agg, no display needed).

Layouts
-------
``paper``
    The time-history panels of Goman, Khramtsovsky & Shapiro (2001), Figs. 17-18:
    angle of attack, sideslip, airspeed, altitude, the body rates p, q, r beside
    the attitude angles phi, theta, psi (psi unwrapped, so a spin's turns add up),
    the load factors and the control-surface positions, against time.
``compact``
    Six panels: alpha and beta, p q r, airspeed, altitude, theta and phi, controls.
``compare``
    Several runs overlaid (alpha, beta, V, h, q, r, theta, psi), one line style
    per run, for with/without comparisons.
``trajectory``
    The 3-D flight path of Fig. 16 in north/east/altitude feet, from the
    recorded geodetic latitude, longitude and altitude, with time markers and
    small body-axis glyphs showing the attitude.

Angles are plotted in degrees, rates in deg/s (the CSV holds rad/s), speeds in
ft/s, heights in ft, load factors in g.  When the record carries the spin
prevention/recovery system's state, the time-history panels shade the
intervals where it was commanding a recovery (``systems/sprs/mode`` 1-4) and
where pitch rocking was on (``systems/sprs/rocking-active``), and mark the
chute deployment command (``systems/chute/deploy-cmd``).

Command line: ``pyjsb-highalpha plot FILE.csv [FILE.csv ...] --layout
paper|compact|compare|trajectory --out FILE.png``.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path
from typing import Sequence

import numpy as np

from pyjsb_highalpha.core.errors import InputError
from pyjsb_highalpha.analysis.metrics import TIME, load_table, require_columns

__all__ = [
    "Series",
    "Panel",
    "LAYOUTS",
    "plot_time_history",
    "plot_compare",
    "plot_trajectory_3d",
    "geodetic_to_local_ft",
    "required_columns",
    "add_arguments",
    "command",
]

_R2D = 180.0 / math.pi


@dataclass(frozen=True)
class Series:
    """One plotted line: recorded column, legend label, conversion (``"1"``, ``"rad->deg"``, ``"unwrap-deg"``)."""

    column: str
    label: str
    convert: str = "1"
    optional: bool = False

    def values(self, table):
        y = np.asarray(table[self.column], dtype=float)
        if self.convert == "rad->deg":
            return y * _R2D
        if self.convert == "unwrap-deg":
            return np.degrees(np.unwrap(np.radians(y)))
        return y


@dataclass(frozen=True)
class Panel:
    """One axes: its y label (with unit) and its series."""

    ylabel: str
    series: tuple[Series, ...]


A = Series("aero/alpha-deg", r"$\alpha$")
B = Series("aero/beta-deg", r"$\beta$")
V = Series("velocities/vt-fps", "V")
H = Series("position/h-sl-ft", "H")
P = Series("velocities/p-rad_sec", "p", "rad->deg")
Q = Series("velocities/q-rad_sec", "q", "rad->deg")
R = Series("velocities/r-rad_sec", "r", "rad->deg")
PHI = Series("attitude/phi-deg", r"$\phi$")
THETA = Series("attitude/theta-deg", r"$\theta$")
PSI = Series("attitude/psi-deg", r"$\psi$", "unwrap-deg")
NX = Series("accelerations/n-pilot-x-norm", "$n_x$", optional=True)
NY = Series("accelerations/n-pilot-y-norm", "$n_y$", optional=True)
NZ = Series("accelerations/n-pilot-z-norm", "$n_z$")
DE = Series("fcs/elevator-pos-deg", r"$\delta_h$")
DA = Series("fcs/aileron-pos-deg", r"$\delta_a$")
DR = Series("fcs/rudder-pos-deg", r"$\delta_r$")

#: layout name -> (rows, columns, panels in row-major order)
LAYOUTS: dict[str, tuple[int, int, tuple[Panel, ...]]] = {
    "paper": (6, 2, (
        Panel(r"$\alpha$, deg", (A,)), Panel(r"$\beta$, deg", (B,)),
        Panel("V, ft/s", (V,)), Panel("H, ft", (H,)),
        Panel("p, deg/s", (P,)), Panel(r"$\phi$, deg", (PHI,)),
        Panel("q, deg/s", (Q,)), Panel(r"$\theta$, deg", (THETA,)),
        Panel("r, deg/s", (R,)), Panel(r"$\psi$, deg", (PSI,)),
        Panel("load factor, g", (NX, NY, NZ)), Panel("controls, deg", (DE, DA, DR)),
    )),
    "compact": (3, 2, (
        Panel(r"$\alpha$, $\beta$, deg", (A, B)), Panel("p, q, r, deg/s", (P, Q, R)),
        Panel("V, ft/s", (V,)), Panel("H, ft", (H,)),
        Panel(r"$\theta$, $\phi$, deg", (THETA, PHI)), Panel("controls, deg", (DE, DA, DR)),
    )),
    "compare": (4, 2, (
        Panel(r"$\alpha$, deg", (A,)), Panel(r"$\beta$, deg", (B,)),
        Panel("V, ft/s", (V,)), Panel("H, ft", (H,)),
        Panel("q, deg/s", (Q,)), Panel("r, deg/s", (R,)),
        Panel(r"$\theta$, deg", (THETA,)), Panel(r"$\psi$, deg", (PSI,)),
    )),
}

TRAJECTORY_COLUMNS = (TIME, "position/lat-geod-deg", "position/long-gc-deg", "position/h-sl-ft")

_STYLE = {
    "font.size": 8, "axes.titlesize": 8, "axes.labelsize": 8, "legend.fontsize": 7,
    "xtick.labelsize": 7, "ytick.labelsize": 7, "axes.grid": True, "grid.linestyle": ":",
    "grid.color": "0.6", "grid.linewidth": 0.6, "lines.linewidth": 1.1, "axes.linewidth": 0.8,
    "figure.facecolor": "white", "axes.facecolor": "white", "savefig.facecolor": "white",
}
_LINE_STYLES = [("k", "-"), ("tab:blue", "--"), ("tab:red", "-."), ("tab:green", ":"),
                ("tab:purple", "-"), ("tab:orange", "--")]


def required_columns(layout: str) -> list[str]:
    """Columns a layout cannot do without (optional series excluded)."""
    if layout == "trajectory":
        return list(TRAJECTORY_COLUMNS)
    if layout not in LAYOUTS:
        raise InputError(f"unknown plot layout {layout!r} (choose from {', '.join([*LAYOUTS, 'trajectory'])})")
    cols = [TIME]
    for panel in LAYOUTS[layout][2]:
        cols += [s.column for s in panel.series if not s.optional and s.column not in cols]
    return cols


def _as_tables(sources, where=None):
    if isinstance(sources, (list, tuple)):
        srcs = list(sources)
    else:
        srcs = [sources]
    if not srcs:
        raise InputError("nothing to plot: no time history given")
    tables = []
    for i, s in enumerate(srcs):
        name = str(s) if isinstance(s, (str, Path)) else (where[i] if where else f"run {i + 1}")
        tables.append((name, load_table(s)))
    return tables


def _figure(rows, cols, width=7.5, height_per_row=1.45):
    from matplotlib.figure import Figure

    fig = Figure(figsize=(width, 0.7 + height_per_row * rows), dpi=120)
    axes = fig.subplots(rows, cols, sharex=True, squeeze=False)
    return fig, axes


_SHADES = (("systems/sprs/mode", "#f6d7a7", "SPRS recovery (mode 1-4)", lambda m: (m >= 1) & (m <= 4)),
           ("systems/sprs/rocking-active", "#b9d7f0", "pitch rocking", lambda m: m > 0.5))


def _shade_legend(fig, table):
    from matplotlib.lines import Line2D
    from matplotlib.patches import Patch

    handles = [Patch(color=c, alpha=0.6, label=lab) for col, c, lab, test in _SHADES
               if col in table and np.any(test(np.asarray(table[col])))]
    if "systems/chute/deploy-cmd" in table and np.any(np.asarray(table["systems/chute/deploy-cmd"]) > 0.5):
        handles.append(Line2D([], [], color="tab:red", ls="--", lw=0.8, label="chute deploy command"))
    if handles:
        fig.legend(handles=handles, loc="lower center", ncol=len(handles), frameon=False)
    return bool(handles)


def _shade_sprs(ax, table):
    t = table[TIME]
    for col, color, _, test in _SHADES:
        if col in table:
            on = test(np.asarray(table[col]))
            d = np.diff(np.concatenate(([0], on.astype(np.int8), [0])))
            for i0, i1 in zip(np.flatnonzero(d == 1), np.flatnonzero(d == -1) - 1):
                ax.axvspan(t[i0], t[i1], color=color, alpha=0.6, lw=0, zorder=0)
    if "systems/chute/deploy-cmd" in table:
        up = np.flatnonzero(np.diff((np.asarray(table["systems/chute/deploy-cmd"]) > 0.5).astype(np.int8)) == 1)
        for i in up:
            ax.axvline(t[i + 1], color="tab:red", lw=0.8, ls="--", zorder=1)


def plot_time_history(source, layout: str = "paper", out=None, *, labels: Sequence[str] | None = None,
                      title: str | None = None):
    """Time-history figure of one run (or several overlaid).

    Parameters
    ----------
    source : path, DataFrame, mapping, Result, or a list of them
        The recorded run(s); see :func:`pyjsb_highalpha.analysis.metrics.load_table`.
        With several runs, each gets one line style (``labels`` name them).
    layout : {"paper", "compact", "compare"}
        Panel layout (see the module docstring).
    out : path, optional
        PNG (or any matplotlib format) to write.
    labels : sequence of str, optional
        Legend names of the runs (default: file names or ``run 1``, ...).
    title : str, optional
        Figure title.

    Returns
    -------
    matplotlib.figure.Figure
        ``fig.axes`` holds one axes per panel, row by row.

    Raises
    ------
    InputError
        Unknown layout, or a run lacks a required column (named with its source).
    """
    import matplotlib

    needed = required_columns(layout)
    if layout == "trajectory":
        return plot_trajectory_3d(source, out, title=title)
    tables = _as_tables(source)
    for name, tab in tables:
        require_columns(tab, needed, name)
    if labels is None:
        labels = [Path(n).stem if n.endswith(".csv") else n for n, _ in tables]
    elif len(labels) != len(tables):
        raise InputError(f"{len(labels)} labels for {len(tables)} runs")
    rows, cols, panels = LAYOUTS[layout]
    multi = len(tables) > 1
    with matplotlib.rc_context(_STYLE):
        fig, axes = _figure(rows, cols)
        for k, panel in enumerate(panels):
            ax = axes[k // cols][k % cols]
            for j, (name, tab) in enumerate(tables):
                t = tab[TIME]
                if not multi:
                    _shade_sprs(ax, tab)
                for s_i, s in enumerate(panel.series):
                    if s.column not in tab:
                        continue
                    color, ls = _LINE_STYLES[(j if multi else s_i) % len(_LINE_STYLES)]
                    lab = labels[j] if multi else s.label
                    if multi and len(panel.series) > 1:
                        lab = f"{labels[j]}: {s.label}"
                    ax.plot(t, s.values(tab), color=color, ls=ls, label=lab)
            ax.set_ylabel(panel.ylabel)
            if len(panel.series) > 1 or (multi and k == 0):
                ax.legend(loc="best", frameon=True, framealpha=0.8, handlelength=2.2)
            if k // cols == rows - 1:
                ax.set_xlabel("t, s")
            ax.margins(x=0)
        if title:
            fig.suptitle(title)
        shaded = not multi and _shade_legend(fig, tables[0][1])
        fig.tight_layout(h_pad=0.3, w_pad=1.0, rect=(0, 0.03 if shaded else 0, 1, 1))
        if out is not None:
            fig.savefig(out)
    return fig


def plot_compare(sources, out=None, *, labels=None, title=None, layout: str = "compare"):
    """Several runs overlaid (``layout="compare"`` panels by default); see :func:`plot_time_history`."""
    return plot_time_history(list(sources), layout=layout, out=out, labels=labels, title=title)


# WGS-84 ellipsoid, feet
_A_FT = 6378137.0 / 0.3048
_E2 = 6.69437999014e-3


def geodetic_to_local_ft(lat_deg, lon_deg, h_ft, lat0_deg=None, lon0_deg=None):
    """North, east, up of geodetic positions relative to a reference point, ft.

    Local tangent-plane approximation with the WGS-84 radii of curvature at the
    reference latitude phi0 (meridian M = a(1-e^2)/(1-e^2 sin^2 phi0)^1.5,
    prime vertical N = a/sqrt(1-e^2 sin^2 phi0)): north = (phi - phi0)(M + h0),
    east = (lambda - lambda0)(N + h0) cos phi0, up = h (altitude kept absolute).
    The error is of the order of the squared distance over the Earth radius,
    below 1 ft for the few-mile extent of a high-alpha manoeuvre.

    Parameters
    ----------
    lat_deg, lon_deg : array_like
        Geodetic latitude and longitude, deg.
    h_ft : array_like
        Altitude above sea level, ft.
    lat0_deg, lon0_deg : float, optional
        Reference point (default: the first sample).

    Returns
    -------
    north, east, up : numpy.ndarray
        ft.
    """
    lat = np.radians(np.asarray(lat_deg, dtype=float))
    lon = np.radians(np.asarray(lon_deg, dtype=float))
    h = np.asarray(h_ft, dtype=float)
    lat0 = lat[0] if lat0_deg is None else math.radians(lat0_deg)
    lon0 = lon[0] if lon0_deg is None else math.radians(lon0_deg)
    s2 = math.sin(lat0) ** 2
    m = _A_FT * (1 - _E2) / (1 - _E2 * s2) ** 1.5
    n = _A_FT / math.sqrt(1 - _E2 * s2)
    dlon = (lon - lon0 + math.pi) % (2 * math.pi) - math.pi
    return (lat - lat0) * (m + h[0]), dlon * (n + h[0]) * math.cos(lat0), h.copy()


def _body_axes_ned(phi, theta, psi):
    """Body x (nose) and y (right wing) unit vectors in north-east-down, angles in rad."""
    cph, sph, cth, sth, cps, sps = np.cos(phi), np.sin(phi), np.cos(theta), np.sin(theta), np.cos(psi), np.sin(psi)
    x = np.array([cth * cps, cth * sps, -sth])
    y = np.array([sph * sth * cps - cph * sps, sph * sth * sps + cph * cps, sph * cth])
    return x, y


def plot_trajectory_3d(source, out=None, *, markers_every_s: float = 5.0, title: str | None = None,
                       glyphs: bool = True):
    """3-D flight path (the paper's Fig. 16) with time markers.

    Parameters
    ----------
    source : path, DataFrame, mapping or Result
        Needs ``simulation/sim-time-sec``, ``position/lat-geod-deg``,
        ``position/long-gc-deg``, ``position/h-sl-ft``; with the attitude
        angles too, each marker carries a small aircraft glyph (nose line and
        wing line along the body x and y axes).
    out : path, optional
        File to write.
    markers_every_s : float
        Time between markers, s (> 0).
    title : str, optional
    glyphs : bool
        Draw the attitude glyphs at the markers.

    Returns
    -------
    matplotlib.figure.Figure
    """
    import matplotlib

    if not (markers_every_s > 0 and math.isfinite(markers_every_s)):
        raise InputError(f"markers_every_s = {markers_every_s}: must be a positive number of seconds")
    (name, tab), = _as_tables(source)
    require_columns(tab, TRAJECTORY_COLUMNS, name)
    t = tab[TIME]
    north, east, up = geodetic_to_local_ft(tab["position/lat-geod-deg"], tab["position/long-gc-deg"],
                                           tab["position/h-sl-ft"])
    marks = np.unique(np.searchsorted(t, np.arange(t[0], t[-1] + 1e-9, markers_every_s)).clip(0, t.size - 1))
    with matplotlib.rc_context(_STYLE):
        from matplotlib.figure import Figure

        fig = Figure(figsize=(7.0, 6.0), dpi=120)
        ax = fig.add_subplot(projection="3d")
        ax.plot(east, north, up, color="k", lw=1.3, label="flight path")
        ax.scatter(east[marks], north[marks], up[marks], color="tab:red", s=10, depthshade=False)
        # axis limits: equal horizontal scale; the vertical extent at least a fifth of
        # the horizontal one, so that a nearly level path is not exaggerated
        cx, cy = (east.max() + east.min()) / 2, (north.max() + north.min()) / 2
        half = max(np.ptp(east), np.ptp(north), 1.0) / 2 * 1.1
        cz, hz = (up.max() + up.min()) / 2, max(np.ptp(up) / 2 * 1.1, 0.2 * half)
        lims = np.array([[cx - half, cx + half], [cy - half, cy + half], [cz - hz, cz + hz]])
        for i in marks:
            ax.text(east[i], north[i], up[i], f" {t[i]:.0f} s", fontsize=7, color="tab:red")
        have_att = all(c in tab for c in ("attitude/phi-deg", "attitude/theta-deg", "attitude/psi-deg"))
        if glyphs and have_att:
            # glyphs drawn in the same (axis-normalised) scaling as the path: 5 % of each axis range
            scale = 0.05 * (lims[:, 1] - lims[:, 0])
            phi, theta, psi = (np.radians(tab[c][marks]) for c in
                               ("attitude/phi-deg", "attitude/theta-deg", "attitude/psi-deg"))
            bx, by = _body_axes_ned(phi, theta, psi)
            for k, i in enumerate(marks):
                # NED -> (east, north, up) plotting coordinates
                nose = np.array([bx[1][k], bx[0][k], -bx[2][k]]) * scale
                wing = np.array([by[1][k], by[0][k], -by[2][k]]) * scale * 0.6
                c = np.array([east[i], north[i], up[i]])
                seg = np.array([c - 0.4 * nose, c + nose])
                ax.plot(seg[:, 0], seg[:, 1], seg[:, 2], color="tab:blue", lw=1.2)
                seg = np.array([c - wing, c + wing])
                ax.plot(seg[:, 0], seg[:, 1], seg[:, 2], color="tab:blue", lw=1.2)
        ax.set_xlabel("east, ft")
        ax.set_ylabel("north, ft")
        ax.set_zlabel("altitude, ft")
        ax.plot(east, north, np.full_like(up, lims[2][0]), color="0.6", lw=0.8, ls="--", label="ground track")
        ax.legend(loc="upper left")
        ax.set_xlim(*lims[0])
        ax.set_ylim(*lims[1])
        ax.set_zlim(*lims[2])
        if title:
            ax.set_title(title)
        fig.tight_layout()
        if out is not None:
            fig.savefig(out)
    return fig


# --------------------------------------------------------------------------- CLI
def add_arguments(parser) -> None:
    """Arguments of ``pyjsb-highalpha plot``."""
    parser.add_argument("files", nargs="+", metavar="FILE.csv", help="recorded run(s); several are overlaid")
    parser.add_argument("--layout", default="paper", choices=[*LAYOUTS, "trajectory"],
                        help="panel layout (default: paper)")
    parser.add_argument("--out", metavar="FILE.png", help="output image (default: first CSV with .png)")
    parser.add_argument("--labels", nargs="+", metavar="NAME", help="legend names of the runs")
    parser.add_argument("--title", help="figure title")
    parser.add_argument("--markers-every-s", type=float, default=5.0, metavar="S",
                        help="trajectory time-marker spacing, s (default 5)")


def command(args) -> int:
    """Run ``pyjsb-highalpha plot``: write the figure, print its path."""
    files = [Path(f) for f in args.files]
    out = Path(args.out) if args.out else files[0].with_suffix(f".{args.layout}.png")
    if args.layout == "trajectory":
        if len(files) > 1:
            raise InputError("--layout trajectory takes one CSV file")
        fig = plot_trajectory_3d(files[0], out, markers_every_s=args.markers_every_s, title=args.title)
    else:
        fig = plot_time_history([str(f) for f in files] if len(files) > 1 else str(files[0]),
                                layout=args.layout, out=out, labels=args.labels, title=args.title)
    del fig
    print(out)
    return 0
