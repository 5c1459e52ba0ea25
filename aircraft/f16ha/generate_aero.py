#!/usr/bin/env python3
"""Generate ``f16ha-aero.xml`` from the NASA TP-1538 F-16 wind-tunnel tables.

Usage::

    python aircraft/f16ha/generate_aero.py [DATA_DIR] [--out FILE] [--check]
    pyjsb-highalpha convert aero [--data DIR] [--check]        # the same, from the package

``DATA_DIR`` is the folder holding the ``*.dat`` tables, or its parent
(default: ``nasa-tp1538`` in :data:`pyjsb_highalpha.core.paths.DATA_DIR`, i.e.
the repository's ``data/nasa-tp1538``, or ``$PYJSB_HIGHALPHA_DATA/nasa-tp1538``;
layout and sources in ``data/README.md``).  ``--check`` regenerates into
memory and exits 1 if the committed XML differs (the tests use it to prove the
file is current).  Importable: :func:`render` returns the XML bytes,
:func:`outputs` the files this converter writes (``pyjsb_highalpha.fdm.convert``
runs it that way).

What it writes
--------------
The JSBSim ``<aerodynamics>`` section of ``f16ha``: body axes X, Y, Z, ROLL,
PITCH, YAW, each ONE function ``aero/axis/...``, the ``<sum>`` of the
contributions of the build-up given in the data README (basic tables,
leading-edge flap, aileron, rudder, q/p/r damping with their flap increments,
dCn_beta, dCl_beta, dCm, eta, and the moment transfer from the reference
0.35 cbar to the per-run cg ``inertia/xcg-frac-cbar``), each a named operation
``aero/coefficient/<term>`` inside the sum: computed once a frame there and
readable by name (``docs/aero-extension.md``, "How the file is organised": the
same doubles as one function per contribution, at a fraction of the frame
cost).  The increments ``dC_...`` are written as single difference tables on
the common grid, which equals the difference of the two multilinear
interpolants exactly.

Whole attitude range
--------------------
The measured data (alpha -20..90 deg, beta -30..30 deg) are used unchanged at
their nodes; extra nodes extend every table to alpha [-180, 180] and beta
[-90, 90] so JSBSim never clamps at a table edge.  Between the last measured
node and the first extension node JSBSim interpolates linearly, so the model is
continuous by construction.  Extension rules (``docs/aero-extension.md``):

* CZ, Cm (basic): flat-plate normal force, ``C(alpha) = C(90 deg)*sin(alpha)``
  outside the measured range (exact at 90 deg; ``sin`` changes sign for
  negative alpha and vanishes at +-180 deg, flow along the body axis).
* CX (basic): ``-CA0*cos(alpha) + CX(90 deg)*sin(alpha)**2`` with
  ``CA0 = -CX(0 deg)``: forward-flight axial drag reversed in tail-first flow.
* Lateral statics, damping derivatives, dCn_beta, dCl_beta, dCm: a smooth
  periodic blend through the unmeasured gap (90 -> 180 = -180 -> -20 deg)
  between the two measured edge values, ``(1-h)*C(90) + h*C(-20)`` with
  ``h = (1 - cos(pi*s))/2``; dCn_beta, dCl_beta and dCm also fade to zero
  over beta 30..90 deg so that the static model is single-valued at the
  beta = +-90 deg pole.
* Control and flap increments: held from the flap-table edge 45 to 90 deg (the
  README's rule), then faded to zero over 30 deg beyond the measured alpha range
  and over beta 30..90 deg.
* Beta beyond +-30 deg: blend to sideways-flow values at beta = +-90 deg that
  do not depend on alpha (at beta = +-90 deg every alpha is the same flow):
  CX = CZ = Cm = 0, CY = -1.0*sign(beta), Cn = +0.05*sign(beta),
  Cl = -0.03*sign(beta) (cross-flow drag coefficient ~1.1 on ~275 ft^2 of side
  area, centre of pressure ~2 ft aft and ~1 ft above the cg).

Low-speed guard
---------------
The rate terms use ``kc = cbar/(2*max(V, Vmin))`` and
``kb = b/(2*max(V, Vmin))`` with ``Vmin = aero/guard/vt-min-fps`` (default
30 ft/s): the data's ``q*cbar/(2V)`` is unbounded as V -> 0 in a tail slide or
Cobra, while the guarded form keeps the nondimensional rate finite and makes the
damping moment vanish with qbar.  Above Vmin the NASA build-up is unchanged.

Unsteady aerodynamics
---------------------
If ``unsteady_design.py`` exists beside this file, its
``aero_elements()`` returns extra top-level and per-axis functions (the
Goman-Khrabrov channels with alpha-dependent characteristic times and
nonlinear gains, the CMq correction, the selectable yaw-asymmetry shapes and
the rotary-balance increments) that are spliced in after the static
functions; the moment transfer includes their Z and Y forces.  Its
``REFERENCES`` are added to the ``<fileheader>`` and its ``NOTE`` (the
asymmetry shapes' points and sources) becomes the header's ``<note>``.
"""
from __future__ import annotations

import argparse
import copy
import importlib.util
import sys
from pathlib import Path

import numpy as np
from lxml import etree

from pyjsb_highalpha.core.errors import DataError, HighAlphaError
from pyjsb_highalpha.core.paths import find_data
from pyjsb_highalpha.fdm.xmlbuild import (as_named, document, element, fileheader, fmt, function, named, prop,
                                          stored_function, value)

__all__ = ["DATA_SUBDIR", "OUTPUT", "RawData", "Tables", "build", "render", "outputs", "default_data_dir", "main"]

#: what ``pyjsb-highalpha convert`` finds this converter as (pyjsb_highalpha.fdm.convert.converters)
CONVERTER = {"name": "aero", "data": "nasa-tp1538",
             "description": "NASA TP-1538 wind-tunnel tables -> f16ha aerodynamics"}

HERE = Path(__file__).resolve().parent
#: the JSBSim root this converter belongs to (``aircraft/f16ha/..``)
JSBSIM_ROOT = HERE.parents[1]
#: raw-data sub-folder read (``data/nasa-tp1538``)
DATA_SUBDIR = "nasa-tp1538"
#: the file written, relative to the JSBSim root
OUTPUT = "aircraft/f16ha/f16ha-aero.xml"
OUT = JSBSIM_ROOT / OUTPUT

# ----------------------------------------------------------------------------
# raw data
# ----------------------------------------------------------------------------
XREF = 0.35          # moment reference of the data, fraction of cbar
DA_MAX, DR_MAX, DLEF_MAX = 21.5, 30.0, 25.0

EXT_ALPHA_LO = [-180.0, -165.0, -150.0, -135.0, -120.0, -105.0, -90.0, -75.0, -60.0, -45.0, -30.0]
EXT_ALPHA_HI = [100.0, 110.0, 120.0, 135.0, 150.0, 165.0, 180.0]
EXT_BETA = [45.0, 60.0, 75.0, 90.0]
FADE_DEG = 30.0      # fade width of increments beyond the measured range

# sideways-flow values at beta = +90 deg (odd in beta); see module docstring
POLE = {"CX": 0.0, "CZ": 0.0, "CM": 0.0, "CY": -1.0, "CN": 0.05, "CL": -0.03}
ODD_IN_BETA = {"CY", "CN", "CL"}


def default_data_dir(data=None) -> Path:
    """The NASA TP-1538 folder: ``data`` (the folder or its parent), else ``DATA_DIR/nasa-tp1538``.

    Parameters
    ----------
    data : path-like, optional
        Raw-data folder or the ``nasa-tp1538`` folder itself.

    Returns
    -------
    pathlib.Path

    Raises
    ------
    DataError
        The folder does not exist.
    """
    return find_data(DATA_SUBDIR, data)


class RawData:
    """The NASA tables as numpy arrays, shaped (n_dh, n_beta, n_alpha).

    Parameters
    ----------
    folder : path-like, optional
        The ``nasa-tp1538`` folder or its parent (default :func:`default_data_dir`).

    Raises
    ------
    DataError
        Folder, axis or table missing, unreadable or of the wrong size.
    """

    def __init__(self, folder=None):
        folder = default_data_dir(folder)
        self.folder = folder
        self.alpha1 = self._axis("ALPHA1", 20)
        self.alpha2 = self._axis("ALPHA2", 14)
        self.beta = self._axis("BETA1", 19)
        self.dh1 = self._axis("DH1", 5)
        self.dh2 = self._axis("DH2", 3)
        self.files = {p.name.split("_")[0]: p for p in folder.glob("*.dat")}

    def _axis(self, name, n):
        v = self._load(self.folder / f"{name}.dat")
        if v.size != n:
            raise DataError(f"{self.folder / name}.dat has {v.size} values, expected {n}")
        return v

    @staticmethod
    def _load(path: Path) -> np.ndarray:
        try:
            return np.loadtxt(path).ravel()
        except (OSError, ValueError) as exc:
            raise DataError(f"cannot read {path}: {' '.join(str(exc).split())}") from None

    def table(self, coef_id: str) -> np.ndarray:
        """Table ``coef_id`` (e.g. 'CX0120') reshaped to its axes, alpha last."""
        try:
            path = self.files[coef_id]
        except KeyError:
            raise DataError(f"table {coef_id} (file {coef_id}_*.dat) missing in {self.folder}") from None
        v = self._load(path)
        axes = path.stem.split("_")[1:-1]
        sizes = {"ALPHA1": self.alpha1.size, "ALPHA2": self.alpha2.size, "BETA1": self.beta.size,
                 "DH1": self.dh1.size, "DH2": self.dh2.size}
        unknown = [ax for ax in axes if ax not in sizes]
        if unknown:
            raise DataError(f"{path}: unknown axis {unknown[0]!r} in the file name (axes: {', '.join(sizes)})")
        shape = [sizes[ax] for ax in reversed(axes)]  # file name lists alpha first; alpha varies fastest
        if v.size != int(np.prod(shape)):
            raise DataError(f"{path} has {v.size} values, expected {' x '.join(map(str, shape))}")
        return v.reshape(shape)


# ----------------------------------------------------------------------------
# extension over the whole attitude range
# ----------------------------------------------------------------------------
def ext_alpha(alpha_data):
    return np.array(EXT_ALPHA_LO + list(alpha_data) + EXT_ALPHA_HI)


def ext_beta(beta_data):
    return np.array([-b for b in reversed(EXT_BETA)] + list(beta_data) + EXT_BETA)


def _gap_weight(alpha, lo=-20.0, hi=90.0):
    """Blend weight h in [0, 1] through the gap hi -> 180 = -180 -> lo."""
    gap = 360.0 - (hi - lo)
    s = ((alpha - hi) % 360.0) / gap
    return 0.5 * (1.0 - np.cos(np.pi * s))


def _beta_weight(beta, edge=30.0):
    g = np.clip((np.abs(beta) - edge) / (90.0 - edge), 0.0, 1.0)
    return 0.5 * (1.0 - np.cos(np.pi * g))


def _fade(alpha, lo=-20.0, hi=90.0, width=FADE_DEG):
    """1 inside [lo, hi], cosine fade to 0 within ``width`` outside (periodic gap)."""
    d = np.where(alpha > hi, alpha - hi, np.where(alpha < lo, lo - alpha, 0.0))
    x = np.clip(d / width, 0.0, 1.0)
    return 0.5 * (1.0 + np.cos(np.pi * x))


def extend_alpha(values, alpha_data, kind, name=""):
    """Extend ``values[..., n_alpha]`` over the extended alpha grid.

    kind: 'normal' (flat-plate sin), 'axial', 'blend', 'fade'.
    """
    A = ext_alpha(alpha_data)
    n_lo = len(EXT_ALPHA_LO)
    out = np.empty(values.shape[:-1] + (A.size,))
    out[..., n_lo:n_lo + len(alpha_data)] = values
    v90 = values[..., -1:]
    vlo = values[..., :1]
    idx = np.r_[0:n_lo, n_lo + len(alpha_data):A.size]
    a = A[idx]
    rad = np.radians(a)
    if kind == "normal":
        out[..., idx] = v90 * np.sin(rad)
    elif kind == "axial":
        v0 = values[..., list(alpha_data).index(0.0)][..., None]
        out[..., idx] = v0 * np.cos(rad) + v90 * np.sin(rad) ** 2
    elif kind == "blend":
        h = _gap_weight(a, alpha_data[0], alpha_data[-1])
        out[..., idx] = (1 - h) * v90 + h * vlo
    elif kind == "fade":
        # nearest edge value times the fade factor
        f = _fade(a, alpha_data[0], alpha_data[-1])
        edge = np.where(a > alpha_data[-1], 1.0, 0.0)
        out[..., idx] = f * (edge * v90 + (1 - edge) * vlo)
    else:  # pragma: no cover
        raise ValueError(kind)
    return A, out


def extend_beta(values, beta_data, coef, kind):
    """Extend ``values[..., n_beta, n_alpha]`` in beta (axis -2)."""
    B = ext_beta(beta_data)
    n = len(EXT_BETA)
    out = np.empty(values.shape[:-2] + (B.size, values.shape[-1]))
    out[..., n:n + len(beta_data), :] = values
    for j, b in enumerate(B):
        if abs(b) <= beta_data[-1]:
            continue
        edge = values[..., -1, :] if b > 0 else values[..., 0, :]
        w = _beta_weight(b, beta_data[-1])
        if kind == "fade":
            pole = 0.0
        else:
            pole = POLE[coef] * (np.sign(b) if coef in ODD_IN_BETA else 1.0)
        out[..., j, :] = (1 - w) * edge + w * pole
    return B, out


def hold_flap_alpha(values, alpha2, alpha1):
    """Map an ALPHA2 (-20..45) table onto ALPHA1, held at 45 deg above (README rule)."""
    idx = [list(alpha2).index(a) if a <= alpha2[-1] else len(alpha2) - 1 for a in alpha1]
    return values[..., idx]


# ----------------------------------------------------------------------------
# the build-up: every contribution with its table and extension
# ----------------------------------------------------------------------------
class Tables:
    """All tables of the build-up on their extended grids.

    Parameters
    ----------
    raw : RawData
        The NASA tables.
    """

    def __init__(self, raw: RawData):
        self.raw = raw
        a1, a2, b = raw.alpha1, raw.alpha2, raw.beta
        self.alpha = ext_alpha(a1)
        self.beta = ext_beta(b)
        self.dh1, self.dh2 = raw.dh1, raw.dh2
        t = raw.table
        i0_dh1 = list(raw.dh1).index(0.0)
        i0_dh2 = list(raw.dh2).index(0.0)

        def static3(cid, coef, kind):
            v = t(cid)                                   # (dh, beta, alpha)
            _, v = extend_alpha(v, a1, kind)
            _, v = extend_beta(v, b, coef, "pole")
            return v

        def static2(cid, coef, kind):
            v = t(cid)
            _, v = extend_alpha(v, a1, kind)
            _, v = extend_beta(v, b, coef, "pole")
            return v

        # basic tables (dh, beta, alpha) / (beta, alpha)
        self.basic = {
            "CX": static3("CX0120", "CX", "axial"),
            "CZ": static3("CZ0120", "CZ", "normal"),
            "CM": static3("CM0120", "CM", "normal"),
            "CN": static3("CN0120", "CN", "blend"),
            "CL": static3("CL0120", "CL", "blend"),
            "CY": static2("CY0320", "CY", "blend"),
        }
        self.basic_dh = {"CX": raw.dh1, "CZ": raw.dh1, "CM": raw.dh1, "CN": raw.dh2, "CL": raw.dh2}

        def incr(values):
            """Extend an increment table (beta, alpha on ALPHA1) by fading."""
            _, v = extend_alpha(values, a1, "fade")
            _, v = extend_beta(v, b, None, "fade")
            return v

        def base0(cid, i0):
            return t(cid)[i0]                             # basic at dh = 0: (beta, alpha1)

        # leading-edge flap increments: C0820(a2, b) - C0120(a, b, 0), held above 45 deg
        lef = {}
        for c, cid_lef, cid_base, i0 in [("CX", "CX0820", "CX0120", i0_dh1), ("CZ", "CZ0820", "CZ0120", i0_dh1),
                                          ("CM", "CM0820", "CM0120", i0_dh1), ("CN", "CN0820", "CN0120", i0_dh2),
                                          ("CL", "CL0820", "CL0120", i0_dh2)]:
            d = t(cid_lef) - base0(cid_base, i0)[..., :len(a2)]
            lef[c] = incr(hold_flap_alpha(d, a2, a1))
        d = t("CY0820") - t("CY0320")[..., :len(a2)]
        lef["CY"] = incr(hold_flap_alpha(d, a2, a1))
        self.lef = lef

        # aileron increments (flap 0) and their flap-25 corrections
        ail, ail_lef, rud = {}, {}, {}
        for c, base in [("CY", t("CY0320")), ("CN", base0("CN0120", i0_dh2)), ("CL", base0("CL0120", i0_dh2))]:
            d_a20 = t(f"{c}0620") - base
            ail[c] = incr(d_a20)
            # dC_a20_lef = C0920 - C0820 - dC_a20, all at alpha2, held above 45 (README)
            d_lef = t(f"{c}0920") - t(f"{c}0820") - d_a20[..., :len(a2)]
            ail_lef[c] = incr(hold_flap_alpha(d_lef, a2, a1))
            rud[c] = incr(t(f"{c}0720") - base)
        self.ail, self.ail_lef, self.rud = ail, ail_lef, rud

        # damping derivatives (alpha) and their flap increments (alpha2, held)
        def blend1(v):
            return extend_alpha(v, a1, "blend")[1]

        def fade1_flap(v):
            return extend_alpha(hold_flap_alpha(v, a2, a1), a1, "fade")[1]

        self.damp = {
            "CXq": blend1(t("CX1120")), "CZq": blend1(t("CZ1120")), "CMq": blend1(t("CM1120")),
            "CYp": blend1(t("CY1220")), "CLp": blend1(t("CL1220")), "CNp": blend1(t("CN1220")),
            "CYr": blend1(t("CY1320")), "CLr": blend1(t("CL1320")), "CNr": blend1(t("CN1320")),
        }
        self.damp_lef = {
            "CXq": fade1_flap(t("CX1420")), "CZq": fade1_flap(t("CZ1420")), "CMq": fade1_flap(t("CM1420")),
            "CYp": fade1_flap(t("CY1520")), "CLp": fade1_flap(t("CL1520")), "CNp": fade1_flap(t("CN1520")),
            "CYr": fade1_flap(t("CY1620")), "CLr": fade1_flap(t("CL1620")), "CNr": fade1_flap(t("CN1620")),
        }
        def beta_faded(v):
            """alpha-only increment as an (beta, alpha) table faded to 0 at beta +-90."""
            v2 = np.broadcast_to(blend1(v), (len(b), self.alpha.size))
            return extend_beta(v2, b, None, "fade")[1]

        self.dcn_beta = beta_faded(t("CN9999"))
        self.dcl_beta = beta_faded(t("CL9999"))
        self.dcm = beta_faded(t("CM9999"))
        self.eta = t("ETA")
        self.eta_dh = raw.dh1


# ----------------------------------------------------------------------------
# XML writing
# ----------------------------------------------------------------------------
E = element   # short name for the many nested builders below

#: the declarations (docs/properties.md) of the inputs the Python side writes: the surface
#: override of aero evaluation and trim.  Property -> (unit, meaning[, (min, max)]).
DECLARATIONS = {
    "aero/surface-override": ("1", "1: the aerodynamics use the aero/override/* surface positions (actuators "
                                   "bypassed)", (0, 1)),
    **{f"aero/override/{s}-deg": ("deg", f"{what} position the aerodynamics use when aero/surface-override = 1")
       for s, what in (("elevator", "horizontal tail"), ("aileron", "aileron"), ("rudder", "rudder"),
                       ("lef", "leading-edge flap"))},
}


def table1(var, x, y):
    rows = "\n".join(f"            {fmt(a):>8} {fmt(b):>12}" for a, b in zip(x, y))
    return E("table", E("independentVar", text=var), E("tableData", text="\n" + rows + "\n          "))


def _grid(row_vals, col_vals, data, indent="            "):
    head = indent + " " * 9 + " ".join(f"{fmt(c):>10}" for c in col_vals)
    lines = [head]
    for i, r in enumerate(row_vals):
        lines.append(indent + f"{fmt(r):>8} " + " ".join(f"{fmt(v):>10}" for v in data[i]))
    return "\n" + "\n".join(lines) + "\n          "


def table2(row_var, col_var, rows, cols, data):
    """data[i_row, j_col]."""
    return E("table",
             E("independentVar", text=row_var, lookup="row"),
             E("independentVar", text=col_var, lookup="column"),
             E("tableData", text=_grid(rows, cols, data)))


def table3(row_var, col_var, tab_var, rows, cols, tabs, data):
    """data[k_tab, i_row, j_col]."""
    el = E("table",
           E("independentVar", text=row_var, lookup="row"),
           E("independentVar", text=col_var, lookup="column"),
           E("independentVar", text=tab_var, lookup="table"))
    for k, bp in enumerate(tabs):
        td = E("tableData", text=_grid(rows, cols, data[k]))
        td.set("breakPoint", fmt(bp))
        el.append(td)
    return el


def product(*items):
    return E("product", *items)


#: table inputs: aero/alpha-deg and aero/beta-deg stored once a frame in plain properties
ALPHA = "aero/table/alpha-deg"
BETA = "aero/table/beta-deg"
DH = "aero/surface/elevator-deg"
DA = "aero/surface/aileron-deg"
DR = "aero/surface/rudder-deg"
LEF = "aero/surface/lef-deg"
DLEF = "aero/surface/dlef-norm"
DAIL = "aero/surface/dail-norm"
DRUD = "aero/surface/drud-norm"
KC = "aero/guard/ci2vel"
KB = "aero/guard/bi2vel"
XCG = "inertia/xcg-frac-cbar"


#: JSBSim's own qbar*S (``FGAerodynamics``: wing area times qbar, set after the top-level
#: functions and before the axes): equal to the product qbar-psf * Sw-sqft to the last bit
QA = "aero/qbar-area"
#: qbar*S*b and qbar*S*cbar, lbf*ft: left prefixes of every moment contribution, computed once a frame
QSB = "aero/scale/qbar-area-bw"
QSC = "aero/scale/qbar-area-cbar"
#: qbar*S*kc*q and qbar*S*b*kb*p, qbar*S*b*kb*r: left prefixes of the X/Z q-damping and the roll/yaw p-, r-damping
QKCQ = "aero/scale/qbar-area-kc-q"
QBKB = {"p": "aero/scale/qbar-area-bw-kb-p", "r": "aero/scale/qbar-area-bw-kb-r"}
RATE = {"q": "velocities/q-aero-rad_sec", "p": "velocities/p-aero-rad_sec", "r": "velocities/r-aero-rad_sec"}
CBAR = "metrics/cbarw-ft"
BSPAN = "metrics/bw-ft"
#: the per-axis functions (forces lbf, moments lbf*ft): the sum of the axis' contributions
AXIS_TOTAL = {"X": "aero/axis/x-lbs", "Y": "aero/axis/y-lbs", "Z": "aero/axis/z-lbs",
              "ROLL": "aero/axis/roll-lbsft", "PITCH": "aero/axis/pitch-lbsft", "YAW": "aero/axis/yaw-lbsft"}


#: sources of the static build-up, (reference key of pyjsb_highalpha.fdm.xmlbuild.REFERENCES, use)
SOURCES = [("nasa-tp1538", "wind-tunnel tables and aerodynamic build-up"),
           ("umn-f16", "table layout of the data files")]


def build(raw: RawData, splice=None) -> etree._Element:
    """The ``<aerodynamics>`` element of ``f16ha-aero.xml``.

    Every axis is ONE function, ``aero/axis/...`` = ``<sum>`` of its
    contributions in build-up order; each contribution is a named nested
    operation ``aero/coefficient/<term>`` (:func:`pyjsb_highalpha.fdm.xmlbuild.named`),
    computed once a frame inside the sum and readable by name (the ``aero``
    command's terms).  The sum adds the contributions from 0 in the same
    order as JSBSim's ``FGAerodynamics`` adds one function per contribution,
    and every contribution is the same left-folded product, so the forces and
    moments are those of the one-function-per-term build to the last bit.

    Parameters
    ----------
    raw : RawData
        The NASA tables.
    splice : module, optional
        ``unsteady_design`` (its ``aero_elements()`` and ``REFERENCES``), or ``None``.

    Returns
    -------
    lxml.etree._Element
    """
    T = Tables(raw)
    A, B = T.alpha, T.beta
    root = E("aerodynamics")
    root.append(etree.Comment(
        " GENERATED by aircraft/f16ha/generate_aero.py from the NASA TP-1538 tables in data/nasa-tp1538 "
        "(sources and layout: data/README.md); do not edit by hand, re-run the converter. "))
    root.append(fileheader(
        "f16ha aerodynamics: the NASA TP-1538 build-up extended over alpha -180..180 deg and beta -90..90 deg "
        "(docs/aero-extension.md), low-speed guard on the rate terms"
        + (", Goman-Khrabrov unsteady channels (eq. 5 with alpha-dependent characteristic times), selectable "
           "forebody yaw-asymmetry shapes and rotary-balance increments (docs/unsteady.md)" if splice else ""),
        SOURCES + list(getattr(splice, "REFERENCES", [])), note=getattr(splice, "NOTE", None)))

    # --- inputs ---------------------------------------------------------------
    root.append(E("property", text="aero/surface-override", value="0"))
    for s in ("elevator", "aileron", "rudder", "lef"):
        root.append(E("property", text=f"aero/override/{s}-deg", value="0"))
    root.append(E("property", text="aero/guard/vt-min-fps", value="30"))

    def surface(name, fcs):
        desc = (f"{name} position used by the aerodynamics, deg: fcs/{fcs}-pos-deg, or "
                f"aero/override/{name}-deg when aero/surface-override is not 0 (= 1: actuators bypassed)")
        body = E("ifthen", E("nq", prop("aero/surface-override"), value(0)),
                 prop(f"aero/override/{name}-deg"), prop(f"fcs/{fcs}-pos-deg"))
        return desc, body

    # Values read several times a frame are stored in plain properties (stored_function: the
    # same double, cheaper to read than the property JSBSim ties to a named function): the
    # table inputs alpha, beta and the tail (every table reads its inputs), the control and
    # flap factors, the rate scalings and the left factors shared by several contributions.
    # The aileron, rudder and flap positions are read once, by dail, drud and dlef: named
    # inside them (readable by name, computed there).
    stored = []
    stored += stored_function(ALPHA, "aero/alpha-deg for the tables, deg (read by every table)", prop("aero/alpha-deg"))
    stored += stored_function(BETA, "aero/beta-deg for the tables and the beta terms, deg", prop("aero/beta-deg"))
    stored += stored_function(DH, *surface("elevator", "elevator"))
    stored += stored_function(DLEF, "dlef = 1 - lef/25 (1 = flap up, 0 = fully down), NASA build-up",
                              E("difference", value(1), product(named(LEF, *surface("lef", "lef")), value(1 / DLEF_MAX))))
    stored += stored_function(DAIL, "dail = aileron/21.5 deg",
                              product(named(DA, *surface("aileron", "aileron")), value(1 / DA_MAX)))
    stored += stored_function(DRUD, "drud = rudder/30 deg",
                              product(named(DR, *surface("rudder", "rudder")), value(1 / DR_MAX)))
    for name, ref, sym in ((KC, CBAR, "cbar"), (KB, BSPAN, "b")):
        stored += stored_function(
            name, f"{sym}/(2*max(V, Vmin)), s: the rate scaling of the NASA build-up, guarded at low airspeed "
                  f"(Vmin = aero/guard/vt-min-fps) so that tail slides and Cobras keep finite rate terms",
            E("quotient", prop(ref),
              product(value(2), E("max", prop("velocities/vt-fps"), prop("aero/guard/vt-min-fps")))))
    # left prefixes shared by several contributions: each is the same left-folded product as
    # inside every contribution that starts with it, so the contributions are unchanged to the bit
    def qs():
        return prop("aero/qbar-psf"), prop("metrics/Sw-sqft")

    stored += stored_function(QSB, "qbar*S*b, lbf*ft: the common left factor of every rolling- and yawing-moment "
                                   "contribution", product(*qs(), prop(BSPAN)))
    stored += stored_function(QSC, "qbar*S*cbar, lbf*ft: the common left factor of the pitching-moment "
                                   "contributions", product(*qs(), prop(CBAR)))
    stored += stored_function(QKCQ, "qbar*S*kc*q, lbf: the common left factor of CX_q, CX_q_lef, CZ_q, CZ_q_lef",
                              product(*qs(), prop(KC), prop(RATE["q"])))
    for r in ("p", "r"):
        stored += stored_function(QBKB[r], f"qbar*S*b*kb*{r}, lbf*ft: the common left factor of Cl_{r}, Cl_{r}_lef, "
                                           f"Cn_{r}, Cn_{r}_lef", product(prop(QSB), prop(KB), prop(RATE[r])))
    for e in stored:
        root.append(e)

    # --- static parts (dimensionless), top level -------------------------------
    labels = {"CX": "cx", "CY": "cy", "CZ": "cz", "CL": "cl", "CM": "cm", "CN": "cn"}
    nasa_id = {"CX": "CX0120", "CZ": "CZ0120", "CM": "CM0120", "CY": "CY0320", "CN": "CN0120", "CL": "CL0120"}
    # The static parts of CX, CZ, Cm and CY are read by their contribution only: they are named
    # inside it (computed there, readable by name).  Those of Cl and Cn also feed the unsteady
    # channels' targets: top-level functions, computed once a frame.
    static = {}
    for c in ("CX", "CZ", "CM"):
        data = T.basic[c]  # (dh, beta, alpha) -> tables[dh][alpha row][beta col]
        tab = table3(ALPHA, BETA, DH, A, B, T.basic_dh[c], np.transpose(data, (0, 2, 1)))
        body = product(tab, table1(DH, T.eta_dh, T.eta)) if c == "CM" else tab
        desc = (f"basic {c}(alpha, beta, dh) from NASA {nasa_id[c]}, extended over the whole attitude range"
                + (", times the tail-effectiveness factor eta(dh) (ETA_DH1)" if c == "CM" else ""))
        static[f"{labels[c]}-basic"] = (desc, body)
    for c in ("CN", "CL"):
        tab = table3(ALPHA, BETA, DH, A, B, T.basic_dh[c], np.transpose(T.basic[c], (0, 2, 1)))
        static[f"{labels[c]}-basic"] = (f"basic {c}(alpha, beta, dh) from NASA {nasa_id[c]}, extended", tab)
    static["cy-basic"] = ("basic CY(alpha, beta) from NASA CY0320, extended", table2(ALPHA, BETA, A, B, T.basic["CY"].T))
    for c in ("CX", "CZ", "CM", "CY", "CN", "CL"):
        static[f"{labels[c]}-lef"] = (
            f"leading-edge-flap increment d{c}_lef*dlef = ({c}0820 - basic at dh 0)*dlef, "
            f"held at alpha 45 deg above the flap tables",
            product(table2(ALPHA, BETA, A, B, T.lef[c].T), prop(DLEF)))
    for key in ("cn-basic", "cl-basic", "cn-lef", "cl-lef"):
        root.append(function(f"aero/static/{key}", *static.pop(key)))

    def st(key):
        """The static part ``aero/static/<key>``: its property, or the named operation itself."""
        if key in static:
            return named(f"aero/static/{key}", *static.pop(key))
        return prop(f"aero/static/{key}")

    extra = splice.aero_elements() if splice else {"functions": [], "axes": {}}
    for f in extra.get("functions", []):
        root.append(f)

    # --- axes: one function each, the contributions named inside ----------------
    def coef(name, desc, *factors):
        return named(f"aero/coefficient/{name}", desc, product(*factors))

    PREFIX = {(QA, "q"): QKCQ, (QSB, "p"): QBKB["p"], (QSB, "r"): QBKB["r"]}

    def damping(axis_c, deriv, rate, scale, lead, unit):
        """Rate term lead*kc*(C + dC_lef*dlef)*rate as its two contributions."""
        tab = table1(ALPHA, A, T.damp[deriv])
        tab_lef = table1(ALPHA, A, T.damp_lef[deriv])
        k = scale.split("/")[-1]
        if (lead, rate) in PREFIX:          # the left factor lead*scale*rate, computed once a frame
            head = [prop(PREFIX[(lead, rate)])]
        else:
            head = [prop(lead), prop(scale), prop(RATE[rate])]
        base = coef(f"{axis_c}_{rate}", f"{rate}-damping: {unit}*{k}*{rate}*{deriv}(alpha) (NASA {deriv})",
                    *head, tab)
        lef = coef(f"{axis_c}_{rate}_lef", f"flap-25 increment of {deriv}: {unit}*{k}*{rate}*dlef*d{deriv}_lef(alpha)",
                   *[copy.deepcopy(h) for h in head], prop(DLEF), tab_lef)
        return [base, lef]

    def spliced(ax):
        return [as_named(f) for f in extra.get("axes", {}).get(ax, [])]

    x_terms = [
        coef("CX_basic", "basic CX(alpha, beta, dh): qbar*S*cx-basic", prop(QA), st("cx-basic")),
        coef("CX_lef", "leading-edge-flap increment of CX: qbar*S*cx-lef", prop(QA), st("cx-lef")),
        *damping("CX", "CXq", "q", KC, QA, "qbar*S"),
        *spliced("X"),
    ]
    z_terms = [
        coef("CZ_basic", "basic CZ(alpha, beta, dh): qbar*S*cz-basic", prop(QA), st("cz-basic")),
        coef("CZ_lef", "leading-edge-flap increment of CZ: qbar*S*cz-lef", prop(QA), st("cz-lef")),
        *damping("CZ", "CZq", "q", KC, QA, "qbar*S"),
        *spliced("Z"),
    ]
    y_terms = [
        coef("CY_basic", "basic CY(alpha, beta): qbar*S*cy-basic", prop(QA), st("cy-basic")),
        coef("CY_lef", "leading-edge-flap increment of CY: qbar*S*cy-lef", prop(QA), st("cy-lef")),
        coef("CY_da", "aileron: qbar*S*dail*dCY_a20(alpha, beta), dCY_a20 = CY0620 - CY0320",
             prop(QA), prop(DAIL), table2(ALPHA, BETA, A, B, T.ail["CY"].T)),
        coef("CY_da_lef", "flap-25 aileron correction qbar*S*dail*dlef*dCY_a20_lef",
             prop(QA), prop(DAIL), prop(DLEF), table2(ALPHA, BETA, A, B, T.ail_lef["CY"].T)),
        coef("CY_dr", "rudder: qbar*S*drud*dCY_r30(alpha, beta), dCY_r30 = CY0720 - CY0320",
             prop(QA), prop(DRUD), table2(ALPHA, BETA, A, B, T.rud["CY"].T)),
        *damping("CY", "CYr", "r", KB, QA, "qbar*S"),
        *damping("CY", "CYp", "p", KB, QA, "qbar*S"),
        *spliced("Y"),
    ]

    def arm():
        return E("difference", value(XREF), prop(XCG))

    pitch_terms = [
        coef("Cm_basic", "basic Cm(alpha, beta, dh)*eta(dh): qbar*S*cbar*cm-basic", prop(QSC),
             st("cm-basic")),
        coef("Cm_lef", "leading-edge-flap increment of Cm: qbar*S*cbar*cm-lef", prop(QSC), st("cm-lef")),
        *damping("Cm", "CMq", "q", KC, QSC, "qbar*S*cbar"),
        coef("Cm_delta", "pitching-moment increment qbar*S*cbar*dCm(alpha) (NASA CM9999), faded to 0 at beta +-90 deg",
             prop(QSC), table2(ALPHA, BETA, A, B, T.dcm.T)),
        coef("Cm_xcg", f"moment transfer from the reference 0.35 cbar to the cg: (sum of all Z-axis forces, "
                       f"{AXIS_TOTAL['Z']})*cbar*(0.35 - xcg), i.e. CZ*(0.35 - xcg)",
             prop(AXIS_TOTAL["Z"]), prop(CBAR), arm()),
        *spliced("PITCH"),
    ]

    def lat(c, axis_c):
        lc = labels[c]
        return [
            coef(f"{axis_c}_basic", f"basic {c}(alpha, beta, dh): qbar*S*b*{lc}-basic", prop(QSB), st(f"{lc}-basic")),
            coef(f"{axis_c}_lef", f"leading-edge-flap increment of {c}: qbar*S*b*{lc}-lef", prop(QSB), st(f"{lc}-lef")),
            coef(f"{axis_c}_da", f"aileron: qbar*S*b*dail*d{c}_a20(alpha, beta), d{c}_a20 = {c}0620 - {c}0120(dh 0)",
                 prop(QSB), prop(DAIL), table2(ALPHA, BETA, A, B, T.ail[c].T)),
            coef(f"{axis_c}_da_lef", f"flap-25 aileron correction qbar*S*b*dail*dlef*d{c}_a20_lef",
                 prop(QSB), prop(DAIL), prop(DLEF), table2(ALPHA, BETA, A, B, T.ail_lef[c].T)),
            coef(f"{axis_c}_dr", f"rudder: qbar*S*b*drud*d{c}_r30(alpha, beta), d{c}_r30 = {c}0720 - {c}0120(dh 0)",
                 prop(QSB), prop(DRUD), table2(ALPHA, BETA, A, B, T.rud[c].T)),
            *damping(axis_c, f"{c}r", "r", KB, QSB, "qbar*S*b"),
            *damping(axis_c, f"{c}p", "p", KB, QSB, "qbar*S*b"),
        ]

    yaw_terms = lat("CN", "Cn") + [
        coef("Cn_beta", "qbar*S*b*beta_deg*dCn_beta(alpha) (NASA CN9999), faded to 0 at beta +-90 deg",
             prop(QSB), prop(BETA), table2(ALPHA, BETA, A, B, T.dcn_beta.T)),
        coef("Cn_xcg", f"moment transfer from 0.35 cbar to the cg: -(sum of all Y-axis forces, {AXIS_TOTAL['Y']})"
                       f"*cbar*(0.35 - xcg), i.e. -CY*(0.35 - xcg)*cbar/b",
             value(-1), prop(AXIS_TOTAL["Y"]), prop(CBAR), arm()),
        *spliced("YAW"),
    ]
    roll_terms = lat("CL", "Cl") + [
        coef("Cl_beta", "qbar*S*b*beta_deg*dCl_beta(alpha) (NASA CL9999), faded to 0 at beta +-90 deg",
             prop(QSB), prop(BETA), table2(ALPHA, BETA, A, B, T.dcl_beta.T)),
        *spliced("ROLL"),
    ]
    what = {"X": "body X force, lbf", "Y": "body Y force, lbf", "Z": "body Z force, lbf",
            "ROLL": "rolling moment, lbf*ft", "PITCH": "pitching moment about the cg, lbf*ft",
            "YAW": "yawing moment about the cg, lbf*ft"}
    for name, terms in (("X", x_terms), ("Y", y_terms), ("Z", z_terms),
                        ("ROLL", roll_terms), ("PITCH", pitch_terms), ("YAW", yaw_terms)):
        listing = ", ".join(t.get("name") for t in terms)
        root.append(E("axis", function(AXIS_TOTAL[name], f"{what[name]}: the sum, in this order, of {listing}",
                                       E("sum", *terms)), name=name))
    assert not static, f"static parts not used: {sorted(static)}"
    document(root, DECLARATIONS)            # the splice's elements come declared (its DECLARATIONS)
    return root


def load_splice():
    """The unsteady-aerodynamics module ``unsteady_design.py`` beside this file, or ``None``.

    Returns
    -------
    module or None
    """
    path = HERE / "unsteady_design.py"
    if not path.is_file():
        return None
    spec = importlib.util.spec_from_file_location(f"_f16ha_unsteady_design_{abs(hash(str(path)))}", path)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def render(data_dir=None) -> bytes:
    """The complete ``f16ha-aero.xml`` generated from the raw tables.

    Parameters
    ----------
    data_dir : path-like, optional
        The ``nasa-tp1538`` folder or its parent (default: ``DATA_DIR/nasa-tp1538``).

    Returns
    -------
    bytes
        UTF-8 XML with declaration.

    Raises
    ------
    DataError
        Missing or malformed raw data.
    """
    raw = RawData(data_dir)
    tree = build(raw, load_splice())
    etree.indent(tree, space=" ")
    return etree.tostring(tree, xml_declaration=True, encoding="utf-8", pretty_print=True)


def outputs(data_dir=None) -> dict:
    """Every file this converter writes, relative to the JSBSim root, with its content.

    Parameters
    ----------
    data_dir : path-like, optional
        The ``nasa-tp1538`` folder or its parent.

    Returns
    -------
    dict of str to bytes
    """
    return {OUTPUT: render(data_dir)}


def main(argv=None) -> int:
    """Command line of the script; returns the exit status (0 done/current, 1 stale, 2 error).

    Parameters
    ----------
    argv : sequence of str, optional
        Arguments (default ``sys.argv[1:]``).

    Returns
    -------
    int
    """
    from pyjsb_highalpha.core.outputs import check_output
    from pyjsb_highalpha.fdm.convert import write_atomic

    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                 formatter_class=argparse.ArgumentDefaultsHelpFormatter)
    ap.add_argument("data_dir", nargs="?", type=Path, default=None,
                    help="folder with the NASA TP-1538 .dat tables, or its parent (default: DATA_DIR/nasa-tp1538)")
    ap.add_argument("--out", type=Path, default=OUT, help="output XML")
    ap.add_argument("--check", action="store_true", help="exit 1 if the output file is not up to date")
    args = ap.parse_args(argv)
    try:
        if not args.check:
            check_output(args.out, what="--out", suffixes=(".xml",))
        folder = default_data_dir(args.data_dir)
        text = render(folder)
        if args.check:
            current = args.out.read_bytes() if args.out.is_file() else b""
            if current != text:
                print(f"{args.out} is out of date: re-run {Path(__file__).name}", file=sys.stderr)
                return 1
            print(f"{args.out} is up to date")
            return 0
        write_atomic(args.out, text)   # nothing half-written
    except HighAlphaError as exc:
        print(f"generate_aero: error: {' '.join(str(exc).split())}", file=sys.stderr)
        return 2
    print(f"wrote {args.out} ({len(text) / 1024:.0f} KiB) from {folder}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
