"""Goman-Khrabrov unsteady channels, yaw asymmetry and rotational-flow terms of f16ha.

``aircraft/f16ha/generate_aero.py`` imports this file and calls
:func:`aero_elements`; the returned elements are spliced into
``f16ha-aero.xml`` (``"functions"`` after the static top-level functions,
``"axes"`` at the end of each axis).  The hook that integrates the states is
``pyjsb_highalpha.physics.unsteady.UnsteadyAero``; the full reasoning and the
source of every number is in ``docs/unsteady.md``.  All names below are the
JSBSim properties created.

Model (Goman, Khramtsovsky & Shapiro, TsAGI 2001, eqs. 4-5)
----------------------------------------------------------
For every channel ``C`` in (CZ, Cm, Cl, Cn)::

    C = C_st + s * (C_pt + C_alphadot * alphadot_hat + C_dyn - C_st),  s = enabled * hook-active
      = C_st + s * (C_alphadot * alphadot_hat + C_dyn - C_vb0)
    dC_dyn/dt_hat = k1(alpha) D + k2 D^2 + k3 D^3,   D = C_vb0 - C_dyn,   k1 = 1/tau(alpha)
    C_vb0 = C_st - C_pt,   t_hat = t 2V/cbar

``C_st`` is the static NASA TP-1538 part that depends on the flow
(``aero/static/<c>-basic + aero/static/<c>-lef``: alpha, beta, tail and flap);
control-power, damping and CG-transfer terms stay as in the static build-up
(the CG transfer of Cm includes the unsteady CZ, which is a Z-axis function).

Attached / vortex-intact flow ``C_pt`` (no F-16 unsteady data exist here;
the curves are continuations of the low-alpha NASA data)::

    C_vb0 = W(alpha) (C_st0(alpha) - C_att(alpha))    (CZ, Cm)
    C_vb0 = W(alpha) (C_st - C_att(beta))             (Cl, Cn)
    C_pt  = C_st - C_vb0

* ``C_st0`` for CZ and Cm: the NASA basic table at beta = 0, dh = 0
  (:data:`STATIC0`), so that only the alpha-driven vortex-breakdown /
  separation increment lags; tail, flap and sideslip effects on CZ and Cm
  act at once (quasi-steady), as control power should.  For Cl and Cn the
  sideslip dependence is the dynamic part.
* ``C_att`` for CZ and Cm: Polhamus-type form ``c0 + c1 sin(a)cos(a) + c2 sin(a)^2``
  least-squares fitted to the NASA basic tables (beta = 0, dh = 0) over
  alpha = 0..25 deg, where the LEX vortices are intact (:data:`ATT_FIT`;
  ``tests/test_unsteady.py`` re-derives the numbers from the raw data).
* ``C_att`` for Cl and Cn: ``C_beta_att * sin(beta)`` with the attached
  derivative held at its NASA mean over alpha = 15..25 deg (per rad).
* ``W(alpha)`` (:data:`WINDOW`): 0 below 15 deg (exact static model in
  attached flow), rising smoothly (cosine) to 1 at 25 deg (onset of LEX-vortex
  breakdown over the wing), 1 up to 90 deg -- across the whole flat-spin range,
  where separated-flow and forebody-vortex states still lag (the NASA
  forced-oscillation CMq turns positive at 70 deg, the signature of a lag) --
  and a cosine fall to 0 at 110 deg,
  beyond the measured tables, whose extension is a synthetic flat-plate
  construction without a vortex-breakdown part.

Characteristic times (Goman, Greenwell & Khrabrov, ICAS 2000)
------------------------------------------------------------
``tau(alpha) = tau-scale * tau_0(alpha)`` (cbar/2V units; :data:`TAU_NODES`,
linear between nodes, held outside): the relaxation time of the separated
flow follows the distance the separation / breakdown point has to travel over
the wing, longest where breakdown sweeps the wing (25-45 deg: 15 for CZ and
Cm, middle of the 10-20 range reported by the TsAGI group), shorter once the
wing is fully separated and only the wake re-forms (4 at 90 deg: a few
convective times of the chord).  Lateral channels (forebody / LEX vortex
asymmetry) 10 falling to 4.  ``aero/unsteady/<ch>/tau-scale`` (1) scales the
whole curve per run.

Nonlinear gains (eq. 5): ``aero/unsteady/<ch>/k2``, ``k3`` (:data:`K_GAINS`).
CZ and Cm: ``k2 < 0`` makes separation (C_dyn moving towards a larger
separated-flow magnitude, D < 0) faster than reattachment (D > 0), ``k3 > 0``
limits the loop width in large-amplitude motion; ``k2^2 < 4 k1 k3`` keeps the
rate ``k1 + k2 D + k3 D^2`` positive for every D.  Cl and Cn: ``k2 = 0`` (the
lateral parts are odd in beta, so eq. 5 must be odd in D), ``k3 > 0``.

``C_alphadot = 0`` (``aero/unsteady/<ch>/cadot``): the NASA q-damping
derivatives come from forced-oscillation tests (q and alphadot together) and
already contain the attached-flow alphadot effect; TP-1538 has no plunging or
rotary data that would separate it.  The alphadot term the data do justify is
the lag argument ``alpha - tau2 alphadot_hat`` of the yaw asymmetry.

Pitch damping where the lag is modelled: ``aero/unsteady/cm/cmq-corr`` replaces
the single positive NASA CMq node (+6.82 at alpha 70 deg, between -7.73 at 60 and
-5.60 at 80) by the interpolated -6.7 while the hook runs: a forced-oscillation
derivative at high alpha contains the lag of the separated flow at the test
frequency, which the cm channel now models (its own out-of-phase part at 70 deg
is antidamping, -b tau = +3.4 per rad); kept, it would be counted twice.
The correction is faded in with the spin coefficient over ``|w|`` = 0.03..0.06
(:data:`CMQ_SPIN`; identified against the deep stall and the flat spin, see
``docs/unsteady.md`` section 8).  Without the hook the NASA value is used unchanged.

Yaw asymmetry (the paper's Figs. 9-11)
--------------------------------------
Forebody-vortex asymmetry ``Cn_asym = cn0 * x_a`` with ``cn0 =
aero/asymmetry/cn0`` (0 default, 0..0.2; the paper sweeps 0..0.15, a Monte-Carlo scales it by up to 1.1) and the shape ``S(alpha)`` chosen
per run by ``aero/asymmetry/shape`` (:data:`ASYM_SHAPES`: 0 the original
shape, 1 "Su-27-like", 2 "X-31-like"; points and sources in the XML header).
``x_a`` obeys the *lag form* of the original model, ``tau1 dx_a/dt_hat + x_a =
S(alpha - tau2 alphadot_hat)``, ``tau1 = 10``, ``tau2 = 4``: on pitch-up the
asymmetric vortex pattern appears and switches sign later than on pitch-down,
a dynamic hysteresis.  Static (hook absent or disabled): ``Cn_asym = cn0 S(alpha)``.

Rotational flow (rotary balance)
--------------------------------
Spin rate about the velocity vector ``Omega = p cos(a) cos(b) + q sin(b) + r
sin(a) cos(b)``, ``w = Omega b/(2 max(V, Vmin))`` clipped to +-0.3 (the
rotary-balance range).  The NASA build-up already applies its forced-oscillation
derivatives to the rotation (``C_r sin(a) + C_p cos(a)`` per unit ``w``); the
rotary-balance increments :data:`ROTARY` add only the *nonlinear* part of the
rotary curves (Bihrle & Barnhart), so nothing is counted twice::

    dCn = Wr(alpha) (an1 w + an3 w^3),   dCl = Wr(alpha) (al1 w + al3 w^3),   dCm = Wr(alpha) am2 w^2

``Wr`` 0 below 35 deg, 1 on 50..90 deg, 0 from 110 deg.  They are named
operations inside the ``*_unsteady`` contributions and, like the GK increments,
multiplied by ``aero/unsteady/switch``: without the hook (stock JSBSim) the
aircraft is the NASA quasi-steady build-up.

Frame cost: the window, alphadot_hat, the lagged alpha and the targets are
evaluated only while :data:`EVALUATE` = 1 (a hook integrates the states, or
dt = 0: run_ic, trim) and read 0 otherwise; the increments and ``Cn_asym`` are
skipped while their switch (``aero/unsteady/switch``, ``aero/asymmetry/cn0``)
is 0.  S(alpha) of the asymmetry is computed once a frame (a top-level function, read twice by
``Cn_asym``) and the 221-row attached-flow tables are split at :data:`ATT_SPLIT` so that JSBSim's
linear row search is short at flat-spin alpha -- both give the very same doubles
(``tests/test_frame_cost.py``; cost figures in ``benchmarks/README.md``).

alphadot: ``systems/air-data/alphadot-rad_sec`` (systems/air-data.xml: the kinematic alphadot
with the body accelerations extrapolated to the frame's state; JSBSim's ``aero/alphadot-rad_sec``
lags one frame in them, a first-order error, docs/numerics.md) is used unless ``aero/unsteady/alphadot-override`` = 1 (the
virtual rig), then ``aero/unsteady/alphadot-cmd-rad_sec``; the dimensionless
``alphadot_hat = alphadot cbar/(2 max(V, Vmin))`` is clipped to +-0.1 so
that acceleration spikes (gear contact, V -> 0) cannot shift the lagged
alpha by more than 23 deg.
"""
from __future__ import annotations

import math


from pyjsb_highalpha.fdm.xmlbuild import Reference, document, element, function, named, prop, stored_function, value

__all__ = ["aero_elements", "CHANNELS", "ATT_FIT", "STATIC0", "NASA_ALPHA", "LAT_ATT", "WINDOW", "ASYM_SHAPE",
           "ASYM_SHAPES", "ASYM_TAU", "TAU_NODES", "K_GAINS", "CMQ_CORR", "CMQ_SPIN", "ROTARY", "ROTARY_WINDOW",
           "ATT_SPLIT", "REFERENCES", "NOTE", "DECLARATIONS", "STATE_DECLARATIONS", "window", "asym_shape", "tau0", "rotary_window"]

#: sources of the spliced elements, cited in the ``<fileheader>`` of ``f16ha-aero.xml``
#: ((key of pyjsb_highalpha.fdm.xmlbuild.REFERENCES or a Reference, what is taken from it))
REFERENCES = [
    ("tsagi-2001", "Goman-Khrabrov unsteady channels, eqs. 4-5; yaw asymmetry, Figs. 9-11; Su-27-like shape "
                   "after Fig. 9; flat-spin and rocking envelopes of Figs. 13 and 18 used as reference flights"),
    ("gk-1994", "lag form of the asymmetry state"),
    (Reference("ICAS 2000", "M. G. Goman, D. I. Greenwell, A. N. Khrabrov",
               "The characteristic time constant approach for mathematical modelling of high angle of attack "
               "aerodynamics, 22nd ICAS Congress, Harrogate", "2000"),
     "alpha-dependent characteristic times tau(alpha)"),
    (Reference("NASA Dryden 1994 (X-31)", "B. R. Cobleigh, M. A. Croom, E. A. Tormat",
               "Comparison of X-31 Flight, Wind-Tunnel, and Water-Tunnel Yawing Moment Asymmetries at High "
               "Angles of Attack, NASA Dryden Flight Research Center", "1994"),
     "X-31-like asymmetry shape"),
    (Reference("J. Aircraft 20(2)", "W. Bihrle Jr., B. Barnhart", "Spin Prediction Techniques", "1983"),
     "rotary-balance data for the rotation, oscillatory derivatives for the rest"),
    (Reference("NASA CR-132521", "W. Bihrle Jr., B. Barnhart",
               "Effects of Several Factors on Theoretical Predictions of Airplane Spin Characteristics", "1974"),
     "rotary derivatives limited to the oscillatory component of the rates"),
]

#: channel -> (static inputs, axis, reference length, declares cadot)
CHANNELS = {
    "cz": ("cz", "Z", None, True),
    "cm": ("cm", "PITCH", "metrics/cbarw-ft", True),
    "cl": ("cl", "ROLL", "metrics/bw-ft", False),
    "cn": ("cn", "YAW", "metrics/bw-ft", False),
}

#: characteristic times tau_0(alpha), cbar/2V units: (alpha deg, tau) nodes, linear, held outside
TAU_NODES = {
    "cz": ((15.0, 10.0), (25.0, 15.0), (60.0, 15.0), (75.0, 9.0), (90.0, 6.0)),
    "cm": ((15.0, 10.0), (25.0, 15.0), (45.0, 15.0), (60.0, 10.0), (75.0, 6.0), (90.0, 4.0)),
    "cl": ((15.0, 8.0), (30.0, 10.0), (50.0, 10.0), (65.0, 6.0), (90.0, 4.0)),
    "cn": ((15.0, 8.0), (30.0, 10.0), (50.0, 10.0), (65.0, 6.0), (90.0, 4.0)),
}

#: nonlinear gains (k2, k3) of eq. 5 per channel (dimensionless, D in coefficient units)
K_GAINS = {"cz": (-0.1, 0.5), "cm": (-0.25, 5.0), "cl": (0.0, 20.0), "cn": (0.0, 20.0)}

#: C_att = c0 + c1 sin(a) cos(a) + c2 sin(a)^2, least squares on NASA basic (beta 0, dh 0), alpha 0..25 deg
ATT_FIT = {
    "cz": (-0.0104, -4.3821, 0.1107),
    "cm": (-0.0611, 0.1610, -0.2690),
}
#: NASA TP-1538 basic CZ (CZ0120) and Cm (CM0120) at beta = 0, dh = 0 on the ALPHA1 nodes: the
#: alpha-driven part of C_st whose vortex-breakdown / separation increment lags (linear interpolation)
NASA_ALPHA = (-20, -15, -10, -5, 0, 5, 10, 15, 20, 25, 30, 35, 40, 45, 50, 55, 60, 70, 80, 90)
STATIC0 = {
    "cz": (1.116, 0.959, 0.692, 0.287, -0.025, -0.367, -0.75, -1.112, -1.418, -1.658, -2.008, -2.2,
           -2.328, -2.311, -2.326, -2.252, -2.208, -2.134, -2.004, -2.14),
    "cm": (0.0127, -0.0755, -0.1025, -0.0744, -0.0598, -0.0498, -0.0437, -0.0407, -0.0342, -0.0507,
           -0.0459, -0.0605, -0.0835, -0.0923, -0.0826, -0.0738, -0.1414, -0.3216, -0.4678, -0.6184),
}
#: attached derivatives per rad of sin(beta): NASA (C(beta 10) - C(beta -10))/(2 sin 10 deg), mean over alpha 15..25 deg
LAT_ATT = {"cl": -0.2456, "cn": 0.1805}

#: (alpha_on0, alpha_on1, alpha_off0, alpha_off1), deg: W = 0 .. cosine up .. 1 .. cosine down .. 0
WINDOW = (15.0, 25.0, 90.0, 110.0)

#: CMq correction while the cm channel runs: (alpha deg, dCMq per rad) nodes, 0 outside (NASA CMq(70) = +6.82 -> -6.7)
CMQ_CORR = ((60.0, 0.0), (70.0, -13.52), (80.0, 0.0))

#: |w| (spin coefficient) over which the CMq correction is faded in: 0 up to the first value, 1 from the second
CMQ_SPIN = (0.03, 0.06)

#: shape 0 (the original shape, kept as the default): (alpha deg, S) nodes, linear interpolation, 0 outside
ASYM_SHAPE = [(-180.0, 0.0), (30.0, 0.0), (33.0, 0.3), (36.0, 0.7), (40.0, 1.0), (44.0, 0.8),
              (50.0, 0.0), (54.0, -0.7), (58.0, -1.0), (63.0, -0.7), (68.0, -0.25), (72.0, 0.0), (180.0, 0.0)]
#: selectable shapes, aero/asymmetry/shape -> (name, source, nodes); normalised to max |S| = 1 (amplitude = cn0)
ASYM_SHAPES = {
    0: ("original", "project design (issue 5): slender-nose pattern with one sign change at 50 deg", ASYM_SHAPE),
    1: ("Su-27-like",
        "after the flight-identified asymmetry of the paper's Fig. 9 (TsAGI 2001): onset above 30 deg, one sign "
        "over 35..55 deg, sign change near 55 deg, the opposite sign over the flat-spin range 60..85 deg, decaying "
        "towards 100 deg; nodes read as the shape of the curve, not digitised values",
        [(-180.0, 0.0), (30.0, 0.0), (35.0, 0.35), (42.0, 0.8), (47.0, 0.8), (55.0, 0.0), (60.0, -0.6),
         (66.0, -1.0), (74.0, -1.0), (82.0, -0.7), (90.0, -0.4), (100.0, 0.0), (180.0, 0.0)]),
    2: ("X-31-like",
        "after the X-31 flight asymmetries of Cobleigh, Croom & Tormat (NASA Dryden 1994) and the paper's Fig. 10: "
        "nothing below 45 deg, a nose-left peak near 54 deg, sign change near 59.5 deg, a smaller opposite peak "
        "near 64 deg, small by 70 deg (the X-31 flight envelope) and faded to 0 at 80 deg; nodes read as the "
        "shape of the curves, not digitised values",
        [(-180.0, 0.0), (40.0, 0.0), (45.0, -0.25), (50.0, -0.75), (54.0, -1.0), (58.0, -0.5), (61.0, 0.2),
         (64.0, 0.6), (67.0, 0.4), (70.0, 0.1), (80.0, 0.0), (180.0, 0.0)]),
}
#: lag-form time constants of the asymmetry state (tau1, tau2), cbar/2V units
ASYM_TAU = (10.0, 4.0)

#: rotary-balance increments (nonlinear part of the rotary curves), per unit w = Omega b/2V
ROTARY = {"cn": {"a1": 0.0, "a3": -60.0}, "cl": {"a1": 0.0, "a3": -5.0}, "cm": {"a2": 1.0}}
#: (on0, on1, off0, off1) deg of the rotary window Wr(alpha); |w| is clipped to OMEGA_HAT_MAX
ROTARY_WINDOW = (35.0, 50.0, 90.0, 110.0)
OMEGA_HAT_MAX = 0.3

#: the ``<note>`` of the file header: every asymmetry shape's points and source
NOTE = ("Yaw asymmetry shapes S(alpha) (aero/asymmetry/shape; Cn_asym = cn0*S, docs/unsteady.md section 4): "
        + "; ".join(f"{k} = {name} ({src}): " + ", ".join(f"({a:g}, {s:g})" for a, s in pts if -180 < a < 180)
                    for k, (name, src, pts) in ASYM_SHAPES.items())
        + ". Rotary-balance increments and characteristic times: docs/unsteady.md sections 3 and 7.")

ALPHADOT_HAT_MAX = 0.1

ALPHA = "aero/alpha-deg"
ALPHA_RAD = "aero/alpha-rad"
BETA_RAD = "aero/beta-rad"
SWITCH = "aero/unsteady/switch"
#: 1 while the unsteady chain is evaluated (a hook integrates it, or dt = 0); see :func:`aero_elements`
EVALUATE = "aero/unsteady/evaluate"
ADOT_HAT = "aero/unsteady/alphadot-hat"
SHAPE = "aero/asymmetry/shape"
OMEGA_HAT = "aero/rotary/omega-hat"
OMEGA_HAT_ABS = "aero/rotary/omega-hat-abs"
#: JSBSim's qbar*S (set by FGAerodynamics before the axes; equal to qbar-psf * Sw-sqft to the last bit)
QA = "aero/qbar-area"
#: the static build-up's stored products qbar*S*ref (generate_aero.py: ``aero/scale/...``, each computed as
#: ((qbar*S)*ref), the very double of qbar-area*ref), read once instead of the two factors
QA_REF = {"metrics/bw-ft": "aero/scale/qbar-area-bw", "metrics/cbarw-ft": "aero/scale/qbar-area-cbar"}


def _qa(ref=None):
    """The left factors qbar*S(*ref) of an unsteady contribution: one stored property (bit-identical)."""
    return [_p(QA_REF[ref])] if ref else [_p(QA)]


def _neg(name):
    """``-name``: JSBSim reads the property negated, the very double of ``(-1)*x`` without the product."""
    return _p("-" + name)


def _cos_window(alpha_deg, nodes):
    a0, a1, b0, b1 = nodes
    a = alpha_deg
    if a <= a0 or a >= b1:
        return 0.0
    if a < a1:
        return 0.5 * (1.0 - math.cos(math.pi * (a - a0) / (a1 - a0)))
    if a <= b0:
        return 1.0
    return 0.5 * (1.0 + math.cos(math.pi * (a - b0) / (b1 - b0)))


def window(alpha_deg: float) -> float:
    """W(alpha) of the module docstring (the XML tabulates it every 1 deg).

    Parameters
    ----------
    alpha_deg : float
        Angle of attack, deg.

    Returns
    -------
    float
        Window value in [0, 1].
    """
    return _cos_window(alpha_deg, WINDOW)


def rotary_window(alpha_deg: float) -> float:
    """Wr(alpha) of the rotary-balance increments (the XML tabulates it every 1 deg).

    Parameters
    ----------
    alpha_deg : float
        Angle of attack, deg.

    Returns
    -------
    float
        Window value in [0, 1].
    """
    return _cos_window(alpha_deg, ROTARY_WINDOW)


def _interp(pts, x):
    if x <= pts[0][0]:
        return pts[0][1]
    for (x0, y0), (x1, y1) in zip(pts, pts[1:]):
        if x0 <= x <= x1:
            return y0 + (y1 - y0) * (x - x0) / (x1 - x0)
    return pts[-1][1]


def tau0(ch: str, alpha_deg: float) -> float:
    """tau_0(alpha) of channel ``ch``, cbar/2V units (linear between :data:`TAU_NODES`, held outside).

    Parameters
    ----------
    ch : str
        Channel (``"cz"``, ``"cm"``, ``"cl"``, ``"cn"``).
    alpha_deg : float
        Angle of attack, deg.

    Returns
    -------
    float
    """
    return _interp(TAU_NODES[ch], alpha_deg)


def asym_shape(alpha_deg: float, shape: int = 0) -> float:
    """S(alpha) of shape ``shape``, linear between its :data:`ASYM_SHAPES` nodes, 0 outside.

    Parameters
    ----------
    alpha_deg : float
        Angle of attack, deg.
    shape : int
        ``aero/asymmetry/shape`` (0, 1 or 2).

    Returns
    -------
    float
    """
    pts = ASYM_SHAPES[shape][2]
    for (x0, y0), (x1, y1) in zip(pts, pts[1:]):
        if x0 <= alpha_deg <= x1:
            return y0 + (y1 - y0) * (alpha_deg - x0) / (x1 - x0)
    return 0.0


#: the declarations (docs/properties.md) of the properties the Python side reads or writes:
#: the unsteady hook's interface and the states it integrates, the rig's alphadot command, the
#: user's switches and the asymmetry.  Property -> (unit, meaning[, (min, max)]).
DECLARATIONS = {
    "aero/unsteady/enabled": ("1", "unsteady aerodynamics on (1) or exact static model (0)", (0, 1)),
    "aero/unsteady/alphadot-override": ("1", "1: the unsteady terms use alphadot-cmd-rad_sec (virtual rig) instead "
                                             "of JSBSim's alphadot", (0, 1)),
    "aero/unsteady/alphadot-cmd-rad_sec": ("rad/s", "prescribed alphadot (virtual rig)"),
    "aero/unsteady/alpha-min-deg": ("deg", "lowest angle of attack of the unsteady tables", (-180, 180)),
    "aero/unsteady/alpha-max-deg": ("deg", "highest angle of attack of the unsteady tables", (-180, 180)),
    "aero/asymmetry/cn0": ("1", "amplitude of the yaw asymmetry Cn_asym = cn0 * S(alpha)", (0, 0.2)),
    SHAPE: ("1", "yaw-asymmetry shape S(alpha): " + ", ".join(f"{k} {v[0]}" for k, v in ASYM_SHAPES.items()),
            (min(ASYM_SHAPES), max(ASYM_SHAPES))),
    SWITCH: ("1", "enabled * hook-active: multiplies every unsteady increment", (0, 1)),
    EVALUATE: ("1", "1 while the unsteady chain is evaluated (a hook integrates the states, or dt = 0)", (0, 1)),
    "aero/unsteady/time-scale-sec": ("s", "aerodynamic time unit cbar/(2 max(V, V_min))"),
    ADOT_HAT: ("1", "dimensionless alphadot * cbar/(2V), clipped"),
    OMEGA_HAT: ("1", "spin coefficient w = Omega b/(2V) about the velocity vector, clipped to +-0.3 (0 while the "
                     "unsteady chain is not evaluated)", (-0.3, 0.3)),
    "aero/unsteady/alphadot-rad_sec": ("rad/s", "alphadot used by the unsteady terms"),
    **{k: v for ch in CHANNELS for k, v in {
        f"aero/unsteady/{ch}/tau": ("cbar/2V", f"GK channel {ch}: time constant tau = 1/k1 (dimensionless)"),
        f"aero/unsteady/{ch}/k2": ("1", f"GK channel {ch}: quadratic gain k2 of eq. 5"),
        f"aero/unsteady/{ch}/k3": ("1", f"GK channel {ch}: cubic gain k3 of eq. 5"),
        f"aero/unsteady/{ch}/target": ("1", f"GK channel {ch}: target C_vb0(alpha) of the dynamic state"),
    }.items()},
    "aero/unsteady/cn-asym/tau": ("cbar/2V", "GK channel cn-asym: time constant tau1 of the lag form", (0, 10000)),
    "aero/unsteady/cn-asym/target": ("1", "GK channel cn-asym: target x0 = S(alpha - tau2*alphadot_hat)"),
}


#: the declarations of the properties both back ends write (the Python hook and the native system
#: ``Systems/unsteady-native.xml``): the states and the switch ``hook-active``.  They are declared in the
#: native system's file, which both back ends load before the aerodynamics (a JSBSim system creates its
#: outputs when it loads: declared again in the aerodynamics they would be a second definition);
#: ``generate_unsteady_native.py`` writes them.  Property -> (unit, meaning[, (min, max)]).
STATE_DECLARATIONS = {
    "aero/unsteady/hook-active": ("1", "1 while a back end integrates the unsteady states (set by the Python hook's "
                                       "bind or the native back end); 0 in stock JSBSim without the native back end",
                                  (0, 1)),
    **{f"aero/unsteady/{ch}-dyn": ("1", f"GK channel {ch}: dynamic state C_dyn, integrated by the unsteady hook or "
                                        f"the native back end") for ch in CHANNELS},
    "aero/unsteady/cn-asym-dyn": ("1", "GK channel cn-asym: dynamic state x of the asymmetry lag, integrated by the "
                                       "unsteady hook or the native back end"),
}


# ---------------------------------------------------------------- builders
_el, _p, _fn, _named = element, prop, function, named


def _v(x):
    return value(x, 10)


def _decl(name, value):
    return _el("property", text=name, value=f"{value:g}")


def _table1(var, pts):
    rows = "\n".join(f"        {x:9.3f} {y: .8f}" for x, y in pts)
    return _el("table", _el("independentVar", text=var, lookup="row"), _el("tableData", text="\n" + rows + "\n      "))


#: alpha nodes, deg, at which the 221-row attached-flow tables are split (see :func:`_split_table1`)
ATT_SPLIT = (55.0, 27.5, 82.5)


def _split_table1(var, pts, at):
    """The 1-D table of ``pts`` as ``<ifthen>`` over row slices: the very same doubles, found sooner.

    JSBSim's ``FGTable::GetValue(key)`` returns the end values outside the
    nodes and otherwise interpolates between rows ``r-1`` and ``r``, ``r`` the
    first row (from the second) with ``x_r >= key``: a linear search, about 5
    instructions a row.  A table of the nodes ``i..j`` finds the same bracket,
    hence the same double, for every key strictly between ``x_i`` and ``x_j``,
    and for keys beyond an end it shares with the full table.  Split at node
    ``m``: ``key <= x_m`` reads the nodes ``0..m+1`` (a key equal to ``x_m``
    still interpolates between ``m-1`` and ``m`` with factor 1, as the full
    table does), anything else (``key > x_m``, or NaN, which gives NaN either
    way) the nodes ``m..``.  A split (one ``<le>``, one property read) costs
    about as much as 10 rows, so it is placed where it skips many: at 55 deg
    the flat spin (alpha 60-90 deg) searches 10-70 rows instead of 120-180; 27.5 and 82.5 deg halve
    the pieces again (at most 56 rows, fewer cache lines of table data a frame).
    ``tests/test_frame_cost.py`` checks the flights are unchanged to the bit.
    """
    xs = [x for x, _ in pts]
    cuts = [m for m in (xs.index(a) for a in at if a in xs) if 0 < m < len(pts) - 2]
    if not cuts:
        return _table1(var, pts)
    m = cuts[0]
    rest = [a for a in at if a != pts[m][0]]
    return _el("ifthen", _el("le", _p(var), _el("value", text=f"{pts[m][0]:.3f}")),
               _split_table1(var, pts[:m + 2], rest), _split_table1(var, pts[m:], rest))


def _cos_table(nodes):
    a0, a1, b0, b1 = nodes
    grid = sorted({-180.0, 180.0} | {float(a) for a in range(int(a0), int(a1) + 1)}
                  | {float(a) for a in range(int(b0), int(b1) + 1)})
    return _table1(ALPHA, [(a, _cos_window(a, nodes)) for a in grid])


def _att_table(c):
    c0, c1, c2 = ATT_FIT[c]
    pts = []
    hi = int(2 * WINDOW[3])
    for a in [x * 0.5 for x in range(0, hi + 1)]:   # 0..110 deg every 0.5 deg (W = 0 outside 15..110)
        r = math.radians(a)
        pts.append((a, c0 + c1 * math.sin(r) * math.cos(r) + c2 * math.sin(r) ** 2))
    return _split_table1(ALPHA, pts, ATT_SPLIT)


def _gated(body):
    """``body`` while the unsteady chain is evaluated (:data:`EVALUATE` = 1), else 0 (nothing computed)."""
    return _el("ifthen", _p(EVALUATE), body, _v(0))


def _unless_zero(gain, body):
    """``body`` when ``gain`` is not 0, else 0 without computing it (``body`` is a product with ``gain``)."""
    return _el("ifthen", _el("nq", _p(gain), _v(0)), body, _v(0))


def _common():
    out = [
        _decl("aero/unsteady/enabled", 1),
        _decl("aero/unsteady/alphadot-override", 0),
        _decl("aero/unsteady/alphadot-cmd-rad_sec", 0),
        _decl("aero/unsteady/alpha-min-deg", -180),
        _decl("aero/unsteady/alpha-max-deg", 180),
        _decl("aero/asymmetry/cn0", 0),
        _decl(SHAPE, 0),
        # the two switches are read by several functions: stored in plain properties (stored_function)
        *stored_function(SWITCH, "1 when the GK hook integrates the states and aero/unsteady/enabled = 1, else 0: "
                                 "every unsteady increment is multiplied by it (0 = exact static model, stock JSBSim)",
                         _el("product", _p("aero/unsteady/enabled"), _p("aero/unsteady/hook-active"))),
        *stored_function(EVALUATE, "1 while the unsteady chain (window, targets, alphadot_hat) is evaluated: a hook "
                                   "integrates the states (aero/unsteady/hook-active = 1) or the integration is "
                                   "suspended (simulation/dt = 0: run_ic, trim, so that a hook bound after run_ic "
                                   "starts from the right targets); 0 in a stock-JSBSim run, where those properties "
                                   "then read 0 and cost nothing",
                         _el("max", _p("aero/unsteady/hook-active"), _el("eq", _p("simulation/dt"), _v(0)))),
        _fn("aero/unsteady/time-scale-sec", "aerodynamic time unit cbar/(2 max(V, Vmin)), s (= aero/guard/ci2vel): "
                                            "dimensionless time constants are multiples of it",
            _p("aero/guard/ci2vel")),
        _fn(ADOT_HAT, f"dimensionless alphadot*cbar/(2 max(V, Vmin)), clipped to +-{ALPHADOT_HAT_MAX:g} "
                      f"(0 while {EVALUATE} = 0)",
            _gated(_el("max", _v(-ALPHADOT_HAT_MAX), _el("min", _v(ALPHADOT_HAT_MAX), _el(
                "product",
                _named("aero/unsteady/alphadot-rad_sec",
                       "alphadot of the unsteady terms, rad/s: the rig command when aero/unsteady/alphadot-override "
                       "= 1, else the current frame's systems/air-data/alphadot-rad_sec",
                       _el("ifthen", _p("aero/unsteady/alphadot-override"), _p("aero/unsteady/alphadot-cmd-rad_sec"),
                           _p("systems/air-data/alphadot-rad_sec"))),
                _p("aero/unsteady/time-scale-sec")))))),
        _fn("aero/unsteady/window", f"W(alpha): degree of vortex breakdown / separation development, 0 below "
                                    f"{WINDOW[0]:g} deg, 1 on {WINDOW[1]:g}..{WINDOW[2]:g} deg (the flat-spin range "
                                    f"included), 0 above {WINDOW[3]:g} deg (cosine blends); C_vb0 = W (C_st - C_att) "
                                    f"(0 while {EVALUATE} = 0)",
            _gated(_cos_table(WINDOW))),
    ]
    return out


def _channel(ch, extra=()):
    stat, axis, ref, cadot = CHANNELS[ch]
    base = f"aero/unsteady/{ch}"
    k2, k3 = K_GAINS[ch]
    decls = [_decl(f"{base}/tau-scale", 1), _decl(f"{base}/k2", k2), _decl(f"{base}/k3", k3)]
    if cadot:
        decls.append(_decl(f"{base}/cadot", 0))
    nodes = TAU_NODES[ch]
    funcs = [_fn(f"{base}/tau", f"characteristic time tau(alpha) = tau-scale * tau_0(alpha), cbar/2V units "
                                f"(Goman, Greenwell & Khrabrov 2000): " + ", ".join(f"{t:g} at {a:g}" for a, t in nodes)
                                + f" deg, linear between, held outside (0 while {EVALUATE} = 0: read by the hook only)",
                 _gated(_el("product", _p(f"{base}/tau-scale"), _table1(ALPHA, nodes))))]
    if ch in ATT_FIT:
        c0, c1, c2 = ATT_FIT[ch]
        att = _named(f"{base}/att", f"attached / vortex-intact continuation of {ch.upper()}: {c0:g} + {c1:g} "
                                    f"sin(a)cos(a) + {c2:g} sin(a)^2 (fit to NASA basic, beta 0, dh 0, alpha 0..25 deg)",
                     _att_table(ch))
    else:
        att = _named(f"{base}/att", f"attached-flow {ch.capitalize()} = {LAT_ATT[ch]:g} sin(beta) (NASA C_beta, "
                                    f"mean over alpha 15..25 deg)",
                     _el("product", _v(LAT_ATT[ch]), _el("sin", _p(BETA_RAD))))
    if ch in STATIC0:
        # alpha-driven increment only: tail, flap and sideslip effects stay quasi-steady
        st = _named(f"{base}/static0", f"NASA basic {ch.upper()}(alpha) at beta = 0, dh = 0 "
                                       f"({'CZ0120' if ch == 'cz' else 'CM0120'}): the alpha-driven static part",
                    _table1(ALPHA, list(zip(NASA_ALPHA, STATIC0[ch]))))
        what = "C_st0(alpha) - C_att(alpha)"
    else:
        st = _named(f"{base}/static", f"static flow part C_st = aero/static/{stat}-basic + aero/static/{stat}-lef",
                    _el("sum", _p(f"aero/static/{stat}-basic"), _p(f"aero/static/{stat}-lef")))
        what = "C_st - C_att"
    funcs.append(_fn(f"{base}/target", f"C_vb0 = W(alpha) ({what}): target of {base}-dyn (GK eq. 5); "
                                       f"C_pt = C_st - C_vb0 (GK eq. 4); 0 while {EVALUATE} = 0",
                     _gated(_el("product", _p("aero/unsteady/window"), _el("difference", st, att)))))
    inc_terms = [_p(f"{base}-dyn"), _neg(f"{base}/target")]
    if cadot:
        inc_terms.insert(0, _el("product", _p(f"{base}/cadot"), _p(ADOT_HAT)))
    inc = _named(f"{base}/increment", "unsteady increment switch*(C_pt + C_alphadot*alphadot_hat + C_dyn - C_st): "
                                      "exactly 0 without the hook or with aero/unsteady/enabled = 0",
                 _el("product", _p(SWITCH), _el("sum", *inc_terms)))
    coef = {"Z": "CZ", "PITCH": "Cm", "ROLL": "Cl", "YAW": "Cn"}[axis]
    factors = _qa(ref) + [inc]
    unit = "qbar*S" + ("*" + ref.split("/")[-1].replace("w-ft", "").replace("-ft", "") if ref else "")
    terms = list(extra)
    if ch == "cm":
        decls.append(_decl(f"{base}/cmq-corr-gain", 1))
        terms.insert(0, _named(
            "aero/coefficient/Cm_q_corr",
            "CMq where the cm channel models the lag: qbar*S*cbar*kc*q*switch*cmq-corr-gain*f(|w|)*dCMq(alpha), "
            "dCMq = -13.52 at 70 deg (NASA CM1120 +6.82 -> -6.7, the mean of its 60 and 80 deg neighbours), "
            "0 outside 60..80 deg, faded in with the spin coefficient |w|",
            _el("product", *_qa("metrics/cbarw-ft"), _p("aero/guard/ci2vel"), _p("velocities/q-aero-rad_sec"),
                _p(SWITCH), _p(f"{base}/cmq-corr-gain"),
                _named(f"{base}/cmq-corr-spin", "rotation factor f(|w|) of the CMq correction: "
                       f"0 for |w| <= {CMQ_SPIN[0]:g}, 1 for |w| >= {CMQ_SPIN[1]:g} (w = {OMEGA_HAT}), linear between",
                       _table1(OMEGA_HAT_ABS, [(0.0, 0.0), (CMQ_SPIN[0], 0.0), (CMQ_SPIN[1], 1.0), (1.0, 1.0)])),
                _named(f"{base}/cmq-corr", "dCMq(alpha), per rad",
                       _table1(ALPHA, [(-180.0, 0.0), *CMQ_CORR, (180.0, 0.0)])))))
    body = _el("product", *factors)
    if terms:
        body = _el("sum", body, *terms)
    what_else = (" plus " + ", ".join(t.get("name").split("/")[-1] for t in terms)) if terms else ""
    ax = [_fn(f"aero/coefficient/{coef}_unsteady", f"Goman-Khrabrov unsteady increment of {coef}: {unit}*"
                                                   f"{base}/increment (TsAGI 2001 eqs. 4-5){what_else}; not computed "
                                                   f"(0) while {SWITCH} = 0", _unless_zero(SWITCH, body))]
    return decls, funcs, axis, ax


def _shape_select(var):
    """S(var) of the shape chosen by :data:`SHAPE` (nested ifthen over the shape tables)."""
    body = _table1(var, ASYM_SHAPES[0][2])
    for k in sorted(ASYM_SHAPES, reverse=True):
        if k == 0:
            continue
        body = _el("ifthen", _el("eq", _p(SHAPE), _v(k)), _table1(var, ASYM_SHAPES[k][2]), body)
    return body


def _asymmetry():
    base = "aero/unsteady/cn-asym"
    t1, t2 = ASYM_TAU
    decls = [_decl(f"{base}/tau", t1), _decl(f"{base}/tau2", t2)]
    names = ", ".join(f"{k} {v[0]}" for k, v in ASYM_SHAPES.items())
    funcs = [
        _fn(f"{base}/alpha-lag-deg", f"lagged argument alpha - tau2*alphadot_hat of the lag form, deg "
                                     f"(0 while {EVALUATE} = 0)",
            _gated(_el("difference", _p(ALPHA), _el("product", _v(180.0 / math.pi), _p(f"{base}/tau2"),
                                                     _p(ADOT_HAT))))),
        _fn(f"{base}/target", f"x0 = S(alpha - tau2*alphadot_hat), S the shape aero/asymmetry/shape ({names}): "
                              f"target of the lag form tau1 dx/dt_hat + x = x0 (Goman-Khrabrov 1994); "
                              f"0 while {EVALUATE} = 0",
            _gated(_shape_select(f"{base}/alpha-lag-deg"))),
    ]
    # S(alpha) is read twice by Cn_asym: a top-level function, computed once a frame (JSBSim caches it)
    funcs.append(_fn(f"{base}/shape", f"static asymmetry shape S(alpha) of aero/asymmetry/shape ({names}; points "
                                      f"and sources in the file header); 0 while aero/asymmetry/cn0 = 0 (not used)",
                     _unless_zero("aero/asymmetry/cn0", _shape_select(ALPHA))))
    ax = _fn("aero/coefficient/Cn_asym",
             "yaw asymmetry qbar*S*b*cn0*(S(alpha) + switch*(x_a - S(alpha))), cn0 = aero/asymmetry/cn0, "
             f"S(alpha) = {base}/shape; static cn0*S(alpha) without the hook; not computed (0) while cn0 = 0",
             _unless_zero("aero/asymmetry/cn0", _el(
                 "product", *_qa("metrics/bw-ft"), _p("aero/asymmetry/cn0"),
                 _el("sum", _p(f"{base}/shape"),
                     _el("product", _p(SWITCH), _el("difference", _p(f"{base}-dyn"), _p(f"{base}/shape")))))))
    return decls, funcs, ax


def _rotary():
    decls = [_decl(f"aero/rotary/{c}-{k}", v) for c, ks in ROTARY.items() for k, v in ks.items()]
    decls.append(_decl("aero/rotary/enabled", 1))
    w = OMEGA_HAT_MAX
    # w is read eleven times a frame (|w| and the three increments): stored in a plain property (stored_function)
    omega = stored_function(
        OMEGA_HAT, f"spin coefficient w = Omega*b/(2 max(V, Vmin)), Omega = p cos(a) cos(b) + q sin(b) + r sin(a) "
                   f"cos(b) (rotation about the velocity vector, rad/s), clipped to +-{w:g} "
                   f"(0 while {EVALUATE} = 0: only the hooked model uses it)",
            _gated(_el("max", _v(-w), _el("min", _v(w), _el(
                "quotient",
                _el("product", _p("metrics/bw-ft"), _el(
                    "sum",
                    _el("product", _p("velocities/p-aero-rad_sec"), _el("cos", _p(ALPHA_RAD)), _el("cos", _p(BETA_RAD))),
                    _el("product", _p("velocities/q-aero-rad_sec"), _el("sin", _p(BETA_RAD))),
                    _el("product", _p("velocities/r-aero-rad_sec"), _el("sin", _p(ALPHA_RAD)), _el("cos", _p(BETA_RAD))))),
                _el("product", _v(2), _el("max", _p("velocities/vt-fps"), _p("aero/guard/vt-min-fps"))))))))
    decls.append(omega[0])
    funcs = [
        omega[1],
        _fn(OMEGA_HAT_ABS, f"|w|, the magnitude of the spin coefficient (0 while {EVALUATE} = 0)",
            _gated(_el("abs", _p(OMEGA_HAT)))),
        _fn("aero/rotary/window", f"Wr(alpha) of the rotary-balance increments: 0 below {ROTARY_WINDOW[0]:g} deg, 1 on "
                                  f"{ROTARY_WINDOW[1]:g}..{ROTARY_WINDOW[2]:g} deg, 0 above {ROTARY_WINDOW[3]:g} deg "
                                  f"(cosine blends), times aero/rotary/enabled (0 while {EVALUATE} = 0)",
            _gated(_el("product", _p("aero/rotary/enabled"), _cos_table(ROTARY_WINDOW)))),
    ]

    def W():
        return _p("aero/rotary/window")


    def odd(c):
        return _el("sum", _el("product", _p(f"aero/rotary/{c}-a1"), _p(OMEGA_HAT)),
                   _el("product", _p(f"aero/rotary/{c}-a3"), _p(OMEGA_HAT), _p(OMEGA_HAT), _p(OMEGA_HAT)))

    axes = {
        "cn": _named("aero/coefficient/Cn_rot", "rotary-balance increment of Cn (nonlinear part of the rotary curve, "
                                                "the linear part is the NASA Cn_r sin(a) + Cn_p cos(a)): "
                                                "qbar*S*b*switch*Wr(alpha)*(cn-a1 w + cn-a3 w^3); not computed (0) while switch = 0",
                     _unless_zero(SWITCH, _el("product", *_qa("metrics/bw-ft"), _p(SWITCH), W(), odd("cn")))),
        "cl": _named("aero/coefficient/Cl_rot", "rotary-balance increment of Cl (nonlinear part of the rotary curve): "
                                                "qbar*S*b*switch*Wr(alpha)*(cl-a1 w + cl-a3 w^3); not computed (0) while switch = 0",
                     _unless_zero(SWITCH, _el("product", *_qa("metrics/bw-ft"), _p(SWITCH), W(), odd("cl")))),
        "cm": _named("aero/coefficient/Cm_rot", "rotary-balance increment of Cm (even in the spin rate): "
                                                "qbar*S*cbar*switch*Wr(alpha)*cm-a2*w^2; not computed (0) while switch = 0",
                     _unless_zero(SWITCH, _el("product", *_qa("metrics/cbarw-ft"), _p(SWITCH), W(),
                                              _p("aero/rotary/cm-a2"), _p(OMEGA_HAT), _p(OMEGA_HAT)))),
    }
    return decls, funcs, axes


def aero_elements(E=None) -> dict:
    """The unsteady-aerodynamics elements for ``f16ha-aero.xml``.

    Parameters
    ----------
    E : callable, optional
        Accepted for the converter's calling convention and ignored: the
        elements are built with :mod:`lxml.etree` directly.

    Returns
    -------
    dict
        ``{"functions": [...], "axes": {"Z": [...], "PITCH": [...], "ROLL": [...], "YAW": [...]}}``;
        ``"functions"`` holds the ``<property>`` declarations (hook
        interface, states, parameters -- JSBSim reads them wherever they stand
        in ``<aerodynamics>``) followed by the top-level ``<function>``
        elements, in evaluation order, declared (:data:`DECLARATIONS`, docs/properties.md).
        Every element is parent-less.
    """
    decls, funcs = [], []
    axes = {"Z": [], "PITCH": [], "ROLL": [], "YAW": []}
    common = _common()
    decls += [e for e in common if e.tag == "property"]
    funcs += [e for e in common if e.tag == "function"]
    rd, rf, rot = _rotary()
    for ch in CHANNELS:
        d, f, axis, ax = _channel(ch, [rot[ch]] if ch in rot else [])
        decls += d
        funcs += f
        axes[axis] += ax
    d, f, ax = _asymmetry()
    decls += d
    funcs += f
    axes["YAW"].append(ax)
    decls += rd
    funcs += rf
    document(decls + funcs, DECLARATIONS)
    return {"functions": decls + funcs, "axes": axes}
