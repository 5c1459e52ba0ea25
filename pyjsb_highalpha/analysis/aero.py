"""Aerodynamic coefficients evaluated through JSBSim from the aircraft XML.

There is no second copy of the tables in Python: :class:`AeroEvaluator` puts
the loaded JSBSim model in the requested state (``ic/...`` properties, the
surfaces through the aerodynamics' override inputs so the actuators are
bypassed), lets JSBSim evaluate every model once (``run_ic``, no integration)
and divides the body-axis aerodynamic forces and moments about the cg by
``qbar*S`` (``*cbar`` for pitch, ``*b`` for roll and yaw).

Conventions (NASA TP-1538): body axes x forward, y right, z down; CZ is
negative for positive lift; Cm positive nose up; Cl positive right wing down;
Cn positive nose right; angles in degrees, rates in rad/s, airspeed in ft/s,
xcg in fractions of the mean aerodynamic chord.

Command line::

    pyjsb-highalpha aero f16ha --states IN.csv --out OUT.csv [--plot CM.png]
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Iterable, Mapping

import numpy as np

from pyjsb_highalpha.core import properties as P
from pyjsb_highalpha.core.errors import InputError
from pyjsb_highalpha.core.csvio import read_table, write_csv
from pyjsb_highalpha.fdm.loading import load_aircraft
from pyjsb_highalpha.core.paths import ROOT

__all__ = ["STATE_COLUMNS", "COEFFICIENTS", "SURFACE_OVERRIDE", "SURFACE_OVERRIDES", "XCG", "IC", "AeroEvaluator", "AeroTable", "evaluate",
           "read_states_csv", "cm_alpha_family", "plot_cm_alpha", "plot_extension", "add_arguments", "command"]

#: input columns: name -> (unit, default or None if required, (lo, hi))
STATE_COLUMNS: dict[str, tuple[str, float | None, tuple[float, float]]] = {
    "alpha-deg": ("deg", None, (-180.0, 180.0)),
    "beta-deg": ("deg", None, (-90.0, 90.0)),
    "p-rad_sec": ("rad/s", None, (-20.0, 20.0)),
    "q-rad_sec": ("rad/s", None, (-20.0, 20.0)),
    "r-rad_sec": ("rad/s", None, (-20.0, 20.0)),
    "vt-fps": ("ft/s", None, (1.0, 3000.0)),
    "elevator-deg": ("deg", None, (-25.0, 25.0)),
    "aileron-deg": ("deg", None, (-21.5, 21.5)),
    "rudder-deg": ("deg", None, (-30.0, 30.0)),
    "lef-deg": ("deg", None, (0.0, 25.0)),
    "xcg": ("fraction of cbar", None, (0.0, 1.0)),
    "h-ft": ("ft", 10000.0, (-1000.0, 80000.0)),
}
COEFFICIENTS = ("CX", "CY", "CZ", "Cl", "Cm", "Cn")

SURFACE_OVERRIDE = P.declare("aero/surface-override", "1", "1: aerodynamics use aero/override/* surfaces", (0, 1), "aero")
SURFACE_OVERRIDES = {s: P.declare(f"aero/override/{s}-deg", "deg", f"{s} position used when aero/surface-override = 1",
                    owner="aero") for s in ("elevator", "aileron", "rudder", "lef")}
XCG = P.declare("inertia/xcg-frac-cbar", "fraction of cbar",
                "centre of gravity aft of the MAC leading edge (aero moment reference)", (0.0, 1.0), "aero")
IC = {name: P.declare(f"ic/{name}", unit, f"initial condition {name}", owner="jsbsim")
       for name, unit in (("vt-fps", "ft/s"), ("alpha-deg", "deg"), ("beta-deg", "deg"), ("p-rad_sec", "rad/s"),
                          ("q-rad_sec", "rad/s"), ("r-rad_sec", "rad/s"), ("h-sl-ft", "ft"), ("u-fps", "ft/s"), ("v-fps", "ft/s"), ("w-fps", "ft/s"),
                          ("phi-deg", "deg"), ("theta-deg", "deg"), ("psi-true-deg", "deg"),
                          ("gamma-deg", "deg"))}


@dataclass
class AeroTable:
    """States and the coefficients evaluated at them.

    Attributes
    ----------
    states : dict of str -> ndarray
        Input columns (see :data:`STATE_COLUMNS`).
    coefficients : dict of str -> ndarray
        ``CX, CY, CZ, Cl, Cm, Cn`` (dimensionless, body axes, about xcg).
    used : dict of str -> ndarray
        What JSBSim actually used: ``qbar-psf``, ``vt-fps``, ``alpha-deg``,
        ``beta-deg``, ``p-aero-rad_sec``, ``q-aero-rad_sec``, ``r-aero-rad_sec``.
    terms : dict of str -> ndarray
        Every ``aero/coefficient/...`` function value (force lbf or moment
        lbf*ft) when requested with ``terms=True``.
    """

    states: dict
    coefficients: dict
    used: dict = field(default_factory=dict)
    terms: dict = field(default_factory=dict)

    def __len__(self):
        return len(next(iter(self.coefficients.values()))) if self.coefficients else 0

    def __getitem__(self, name):
        for d in (self.coefficients, self.states, self.used, self.terms):
            if name in d:
                return d[name]
        raise KeyError(name)

    def columns(self) -> dict:
        """Input columns followed by the coefficients (the CSV layout)."""
        return {**self.states, **self.coefficients}

    def to_pandas(self):
        """The CSV layout as a :class:`pandas.DataFrame`."""
        import pandas as pd

        return pd.DataFrame(self.columns())

    def to_csv(self, path) -> Path:
        """Write the CSV atomically (a temp file renamed into place)."""
        return write_csv(path, self.columns())


def _check_value(name, value, where):
    unit, _, (lo, hi) = STATE_COLUMNS[name]
    if not math.isfinite(value):
        raise InputError(f"{where}: {name} = {value} is not a finite number")
    if not (lo <= value <= hi):
        raise InputError(f"{where}: {name} = {value:g} {unit} is outside [{lo:g}, {hi:g}]")
    if name == "alpha-deg" and value == -180.0:
        return 180.0
    return value


def read_states_csv(path) -> dict[str, np.ndarray]:
    """Read and validate a states CSV; errors name the file, row and column."""
    table = read_table(path)
    unknown = [h for h in table.header if h not in STATE_COLUMNS]
    if unknown:
        raise InputError(f"{table.path}: unknown column(s) {', '.join(unknown)} "
                         f"(expected {', '.join(STATE_COLUMNS)})")
    missing = [c for c, (_, d, _) in STATE_COLUMNS.items() if d is None and c not in table.header]
    if missing:
        raise InputError(f"{table.path}: missing column(s) {', '.join(missing)}")
    data = table.floats()
    out = {}
    for c, (_, default, _) in STATE_COLUMNS.items():
        if c in table.header:
            j = table.header.index(c)
            out[c] = np.array([_check_value(c, float(v), f"{table.path}: row {line}")
                               for v, line in zip(data[:, j], table.lines)])
        else:
            out[c] = np.full(len(table.rows), default, dtype=float)
    return out


class AeroEvaluator:
    """Evaluate an aircraft's aerodynamic coefficients through JSBSim.

    Parameters
    ----------
    aircraft : str
        Aircraft name under ``root/aircraft``.
    root : path-like
        JSBSim root (default :data:`pyjsb_highalpha.ROOT`).
    set : mapping, optional
        Extra properties to set before every evaluation (e.g.
        ``{"aero/unsteady/enabled": 0}``).
    """

    def __init__(self, aircraft: str = "f16ha", *, root=ROOT, set: Mapping[str, float] | None = None):
        self.aircraft = aircraft
        self.fdm = load_aircraft(aircraft, root)
        self.extra = dict(set or {})
        nodes = P.bind(self.fdm, [SURFACE_OVERRIDE, XCG, *SURFACE_OVERRIDES.values()], who=f"aero evaluation of {aircraft}")
        self._override, self._xcg, *ov = nodes
        self._ov = dict(zip(SURFACE_OVERRIDES, ov))
        c = P.CORE
        (self._qbar, self._sw, self._bw, self._cbar, self._vt, self._alpha, self._beta,
         *self._fm) = P.bind(self.fdm, [c.QBAR, c.SW, c.BW, c.CBAR, c.VT, c.ALPHA_DEG, c.BETA_DEG,
                                        c.FX_AERO, c.FY_AERO, c.FZ_AERO, c.L_AERO, c.M_AERO, c.N_AERO],
                             who="aero evaluation")
        pm = self.fdm.get_property_manager()
        self._rates = [pm.get_node(f"velocities/{a}-aero-rad_sec", False) for a in "pqr"]
        self._terms = self._find_terms()

    def _find_terms(self):
        cat = self.fdm.query_property_catalog("aero/coefficient/")
        names = [line.split(" ")[0] for line in cat.splitlines() if line.startswith("aero/coefficient/")]
        pm = self.fdm.get_property_manager()
        return {n.split("/")[-1]: pm.get_node(n, False) for n in names}

    def set_state(self, *, alpha_deg, beta_deg=0.0, p_rad_sec=0.0, q_rad_sec=0.0, r_rad_sec=0.0,
                  vt_fps=500.0, elevator_deg=0.0, aileron_deg=0.0, rudder_deg=0.0, lef_deg=0.0,
                  xcg=0.35, h_ft=10000.0) -> None:
        """Put the model in a state and evaluate every JSBSim model once."""
        f = self.fdm
        for k, v in self.extra.items():
            f[k] = v
        f["ic/h-sl-ft"] = h_ft
        # body-axis airspeed components (no wind): exact for any alpha, beta
        a, b = math.radians(alpha_deg), math.radians(beta_deg)
        f["ic/phi-deg"] = 0.0
        f["ic/psi-true-deg"] = 0.0
        f["ic/theta-deg"] = 0.0
        f["ic/u-fps"] = vt_fps * math.cos(a) * math.cos(b)
        f["ic/v-fps"] = vt_fps * math.sin(b)
        f["ic/w-fps"] = vt_fps * math.sin(a) * math.cos(b)
        f["ic/p-rad_sec"] = p_rad_sec
        f["ic/q-rad_sec"] = q_rad_sec
        f["ic/r-rad_sec"] = r_rad_sec
        self._override.set_double_value(1.0)
        for name, v in (("elevator", elevator_deg), ("aileron", aileron_deg), ("rudder", rudder_deg),
                        ("lef", lef_deg)):
            self._ov[name].set_double_value(v)
        self._xcg.set_double_value(xcg)
        f.run_ic()

    def coefficients(self) -> dict[str, float]:
        """Coefficients at the current state (after :meth:`set_state`)."""
        qs = self._qbar.get_double_value() * self._sw.get_double_value()
        if qs <= 0.0:
            raise InputError("dynamic pressure is zero: cannot form coefficients")
        b, c = self._bw.get_double_value(), self._cbar.get_double_value()
        fx, fy, fz, ml, mm, mn = (n.get_double_value() for n in self._fm)
        return {"CX": fx / qs, "CY": fy / qs, "CZ": fz / qs, "Cl": ml / (qs * b), "Cm": mm / (qs * c),
                "Cn": mn / (qs * b)}

    def used(self) -> dict[str, float]:
        """The flow quantities JSBSim actually used at the current state."""
        p, q, r = (n.get_double_value() for n in self._rates)
        return {"qbar-psf": self._qbar.get_double_value(), "vt-fps": self._vt.get_double_value(),
                "alpha-deg": self._alpha.get_double_value(), "beta-deg": self._beta.get_double_value(),
                "p-aero-rad_sec": p, "q-aero-rad_sec": q, "r-aero-rad_sec": r}

    def terms(self) -> dict[str, float]:
        """Every ``aero/coefficient/<name>`` function value (lbf or lbf*ft)."""
        return {k: n.get_double_value() for k, n in self._terms.items()}

    def evaluate(self, states: Mapping[str, Iterable[float]], *, terms: bool = False) -> AeroTable:
        """Evaluate at every row of ``states`` (columns of :data:`STATE_COLUMNS`)."""
        cols = {}
        n = None
        for c, (_, default, _) in STATE_COLUMNS.items():
            if c in states:
                cols[c] = np.atleast_1d(np.asarray(states[c], dtype=float))
            elif default is not None:
                cols[c] = None
            else:
                raise InputError(f"state column {c!r} missing")
            if cols[c] is not None:
                if n is None:
                    n = cols[c].size
                elif cols[c].size != n:
                    raise InputError(f"state column {c!r} has {cols[c].size} values, expected {n}")
        for c, (_, default, _) in STATE_COLUMNS.items():
            if cols[c] is None:
                cols[c] = np.full(n, default)
        out = {k: np.empty(n) for k in COEFFICIENTS}
        used: dict[str, np.ndarray] = {}
        term_vals: dict[str, np.ndarray] = {}
        for i in range(n):
            row = {c: _check_value(c, float(cols[c][i]), f"row {i + 1}") for c in STATE_COLUMNS}
            self.set_state(alpha_deg=row["alpha-deg"], beta_deg=row["beta-deg"], p_rad_sec=row["p-rad_sec"],
                           q_rad_sec=row["q-rad_sec"], r_rad_sec=row["r-rad_sec"], vt_fps=row["vt-fps"],
                           elevator_deg=row["elevator-deg"], aileron_deg=row["aileron-deg"],
                           rudder_deg=row["rudder-deg"], lef_deg=row["lef-deg"], xcg=row["xcg"],
                           h_ft=row["h-ft"])
            for k, v in self.coefficients().items():
                out[k][i] = v
            for k, v in self.used().items():
                used.setdefault(k, np.empty(n))[i] = v
            if terms:
                for k, v in self.terms().items():
                    term_vals.setdefault(k, np.empty(n))[i] = v
        return AeroTable(states=cols, coefficients=out, used=used, terms=term_vals)


def evaluate(aircraft: str, states, *, root=ROOT, terms: bool = False, set=None) -> AeroTable:
    """Evaluate coefficients of ``aircraft`` at ``states`` (mapping or CSV path)."""
    if isinstance(states, (str, Path)):
        states = read_states_csv(states)
    return AeroEvaluator(aircraft, root=root, set=set).evaluate(states, terms=terms)


def cm_alpha_family(aircraft="f16ha", *, xcg=0.35, elevators=(-25.0, -10.0, 0.0, 10.0, 25.0),
                    alpha=None, lef_deg=None, root=ROOT, set=None) -> AeroTable:
    """Static Cm(alpha) for a family of tail deflections (beta = 0, no rates).

    ``lef_deg=None`` puts the leading-edge flap on its static schedule
    (1.38*alpha + 1.45 deg at low Mach, limited to 0..25 deg).
    """
    alpha = np.arange(-20.0, 90.01, 1.0) if alpha is None else np.asarray(alpha, float)
    n = alpha.size
    states = {k: [] for k in STATE_COLUMNS if k != "h-ft"}
    for dh in elevators:
        lef = np.clip(1.38 * alpha + 1.45, 0, 25) if lef_deg is None else np.full(n, lef_deg)
        for k, v in (("alpha-deg", alpha), ("beta-deg", 0.0), ("p-rad_sec", 0.0), ("q-rad_sec", 0.0),
                     ("r-rad_sec", 0.0), ("vt-fps", 300.0), ("elevator-deg", dh), ("aileron-deg", 0.0),
                     ("rudder-deg", 0.0), ("lef-deg", lef), ("xcg", xcg)):
            states[k].append(np.broadcast_to(v, (n,)))
    states = {k: np.concatenate(v) for k, v in states.items()}
    return evaluate(aircraft, states, root=root, set=set)


def plot_cm_alpha(table: AeroTable, out, *, title=None):
    """Plot Cm(alpha) families (one curve per tail deflection) to ``out``."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(7.5, 5))
    dh = table.states["elevator-deg"]
    xcgs = np.unique(table.states["xcg"])
    for d in np.unique(dh):
        m = dh == d
        ax.plot(table.states["alpha-deg"][m], table.coefficients["Cm"][m], label=f"$\\delta_h$ = {d:+.0f} deg")
    ax.axhline(0, color="k", lw=0.8)
    ax.set_xlabel("angle of attack $\\alpha$, deg")
    ax.set_ylabel("pitching moment coefficient $C_m$")
    ax.grid(True, alpha=0.4)
    ax.legend()
    ax.set_title(title or f"Static pitching moment, xcg = {', '.join(f'{x:.2f}' for x in xcgs)} cbar, beta = 0")
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    plt.close(fig)
    return Path(out)


def plot_extension(out, aircraft="f16ha", *, root=ROOT, betas=(0.0, 20.0, 60.0)):
    """Plot the six static coefficients over alpha -180..180 deg (and beta -90..90 deg).

    The measured range (alpha -20..90 deg, beta -30..30 deg) is shaded; outside
    it the curves are the model's documented extension.
    """
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    ev = AeroEvaluator(aircraft, root=root)
    alpha = np.arange(-180.0, 180.01, 1.0)
    beta = np.arange(-90.0, 90.01, 1.0)
    alphas_b = (0.0, 30.0, 60.0, 150.0)

    def sweep(pairs):
        """Coefficients at each (alpha, beta), every state evaluated once for all six."""
        rows = []
        for a, b in pairs:
            ev.set_state(alpha_deg=a, beta_deg=b, vt_fps=300.0, lef_deg=0.0, xcg=0.35)
            rows.append(ev.coefficients())
        return {n: np.array([r[n] for r in rows]) for n in COEFFICIENTS}

    over_alpha = {b: sweep((a, b) for a in alpha) for b in betas}
    over_beta = {a: sweep((a, b) for b in beta) for a in alphas_b}
    fig, axes = plt.subplots(3, 4, figsize=(15, 9.5))
    for j, name in enumerate(COEFFICIENTS):
        ax = axes[j % 3, 2 * (j // 3)]
        for b in betas:
            ax.plot(alpha, over_alpha[b][name], label=f"beta = {b:g} deg")
        ax.axvspan(-20, 90, color="0.9", zorder=0)
        ax.set_xlim(-180, 180)
        ax.set_xticks(range(-180, 181, 60))
        ax.set_xlabel("alpha, deg")
        ax.set_ylabel(name)
        ax.grid(True, alpha=0.4)
        axb = axes[j % 3, 2 * (j // 3) + 1]
        for a in alphas_b:
            axb.plot(beta, over_beta[a][name], label=f"alpha = {a:g} deg")
        axb.axvspan(-30, 30, color="0.9", zorder=0)
        axb.set_xlim(-90, 90)
        axb.set_xlabel("beta, deg")
        axb.set_ylabel(name)
        axb.grid(True, alpha=0.4)
    axes[0, 0].legend(fontsize=8)
    axes[0, 1].legend(fontsize=8)
    fig.suptitle(f"{aircraft}: static coefficients over the whole attitude range (tail, flap, rates zero; "
                 "xcg 0.35; shaded = NASA TP-1538 measured range)")
    fig.tight_layout()
    fig.savefig(out, dpi=90)
    plt.close(fig)
    return Path(out)


def add_arguments(p):
    p.add_argument("aircraft", help="aircraft name (aircraft/<name>/<name>.xml)")
    p.add_argument("--states", type=Path, help="input CSV with columns " + ", ".join(STATE_COLUMNS))
    p.add_argument("--out", type=Path, help="output CSV: the input columns plus CX, CY, CZ, Cl, Cm, Cn")
    p.add_argument("--plot", type=Path, help="PNG of Cm(alpha) families over tail deflections")
    p.add_argument("--plot-extension", type=Path, metavar="FILE.png",
                   help="PNG of the static coefficients over alpha -180..180 and beta -90..90 deg")
    p.add_argument("--xcg", type=float, default=None, help="cg for --plot (default: first row's xcg or 0.35)")
    p.add_argument("--set", action="append", metavar="PROP=VALUE", help="set a property before evaluating")


def command(args) -> int:
    from pyjsb_highalpha.core.settings import parse_set

    if not args.states and not args.plot and not args.plot_extension:
        raise InputError("nothing to do: give --states IN.csv --out OUT.csv, --plot FILE.png or --plot-extension")
    if args.plot_extension:
        plot_extension(args.plot_extension, args.aircraft)
        print(f"wrote {args.plot_extension}")
    extra = parse_set(args.set)
    xcg = args.xcg
    if args.states:
        if not args.out:
            raise InputError("--states needs --out OUT.csv")
        states = read_states_csv(args.states)
        table = evaluate(args.aircraft, states, set=extra)
        table.to_csv(args.out)
        print(f"wrote {args.out}: {len(table)} states, coefficients {', '.join(COEFFICIENTS)}")
        if xcg is None:
            xcg = float(states["xcg"][0])
    if args.plot:
        fam = cm_alpha_family(args.aircraft, xcg=0.35 if xcg is None else xcg, set=extra)
        plot_cm_alpha(fam, args.plot)
        print(f"wrote {args.plot}")
    return 0
