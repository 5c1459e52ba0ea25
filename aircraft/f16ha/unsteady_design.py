"""Goman-Khrabrov unsteady channels and the yaw asymmetry of f16ha.

``aircraft/f16ha/generate_aero.py`` imports this file and calls
:func:`aero_elements`; the returned elements are spliced into
``f16ha-aero.xml`` (``"functions"`` after the static top-level functions,
``"axes"`` at the end of each axis).  The hook that integrates the states is
``pyjsb_highalpha.physics.unsteady.UnsteadyAero``; the full reasoning is in
``docs/unsteady.md``.  All names below are the JSBSim properties created.

Model (Goman, Khramtsovsky & Shapiro, TsAGI 2001, eqs. 4-5)
----------------------------------------------------------
For every channel ``C`` in (CZ, Cm, Cl, Cn)::

    C = C_st + s * (C_pt + C_alphadot * alphadot_hat + C_dyn - C_st),  s = enabled * hook-active
      = C_st + s * (C_alphadot * alphadot_hat + C_dyn - C_vb0)
    tau dC_dyn/dt_hat = C_vb0 - C_dyn,   C_vb0 = C_st - C_pt,   t_hat = t 2V/cbar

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
* ``W(alpha)``: 0 below 15 deg (exact static model in attached flow), rising
  smoothly (cosine) to 1 at 25 deg (onset of LEX-vortex breakdown over the
  wing), 1 up to 55 deg, falling back to 0 at 70 deg (fully separated,
  quasi-steady bluff-body flow, where the GK separation variable has reached
  its end value and has no dynamics), 0 at negative alpha and beyond.

Time constants (cbar/2V units; settable per run through the properties):
``tau`` = 15 for CZ and Cm (flow separation / vortex breakdown, middle of the
10-20 range reported for fighter configurations by the TsAGI group), 10 for
Cl and Cn (sideslip-driven vortex asymmetry).  ``C_alphadot = 0`` by default
(``aero/unsteady/<ch>/cadot``): the NASA q-damping derivatives come from
forced-oscillation tests and already contain the attached-flow alphadot
effect.  Nonlinear gains ``aero/unsteady/cz/k2``, ``k3`` (eq. 5) default 0.

Yaw asymmetry (the paper's Figs. 9-11)
--------------------------------------
Forebody-vortex asymmetry ``Cn_asym = cn0 * x_a`` with ``cn0 =
aero/asymmetry/cn0`` (0 default, 0..0.15) and the shape ``S(alpha)``
(:data:`ASYM_SHAPE`: zero below 30 deg, +1 at 40 deg, sign change at 50 deg,
-1 at 58 deg, zero again from 72 deg).  ``x_a`` obeys the *lag form* of the
original model, ``tau1 dx_a/dt_hat + x_a = S(alpha - tau2 alphadot_hat)``,
``tau1 = 10``, ``tau2 = 4``: on pitch-up the asymmetric vortex pattern
appears and switches sign later than on pitch-down, a dynamic hysteresis.
Static (hook absent or disabled): ``Cn_asym = cn0 S(alpha)``.

Frame cost: the axis contributions are ``<function>`` elements (the converter
turns them into named operations of its per-axis sums); the window, alphadot_hat,
the lagged alpha and the targets are evaluated only while :data:`EVALUATE` = 1
(a hook integrates the states, or dt = 0: run_ic, trim) and read 0 otherwise;
the increments and ``Cn_asym`` are skipped while their switch (``aero/unsteady/switch``,
``aero/asymmetry/cn0``) is 0; the attached-flow curves, static parts and the
asymmetry shape are named operations inside the functions that use them.
``C_pt = C_st - C_vb0`` is the static part minus the target.

alphadot: JSBSim's ``aero/alphadot-rad_sec`` (computed from the body
accelerations) is used unless ``aero/unsteady/alphadot-override`` = 1 (the
virtual rig), then ``aero/unsteady/alphadot-cmd-rad_sec``; the dimensionless
``alphadot_hat = alphadot cbar/(2 max(V, Vmin))`` is clipped to +-0.1 so
that acceleration spikes (gear contact, V -> 0) cannot shift the lagged
alpha by more than 23 deg.
"""
from __future__ import annotations

import math


from pyjsb_highalpha.fdm.xmlbuild import element, function, named, prop, stored_function, value

__all__ = ["aero_elements", "CHANNELS", "ATT_FIT", "STATIC0", "NASA_ALPHA", "LAT_ATT", "WINDOW", "ASYM_SHAPE",
           "ASYM_TAU", "REFERENCES", "window", "asym_shape"]

#: sources of the spliced elements, cited in the ``<fileheader>`` of ``f16ha-aero.xml``
#: ((key of pyjsb_highalpha.fdm.xmlbuild.REFERENCES, what is taken from it))
REFERENCES = [("tsagi-2001", "Goman-Khrabrov unsteady channels, eqs. 4-5; yaw asymmetry, Figs. 9-11"),
              ("gk-1994", "lag form of the asymmetry state")]

#: channel -> (static inputs, default tau [cbar/2V], axis, reference length, declares cadot, declares k2/k3)
CHANNELS = {
    "cz": ("cz", 15.0, "Z", None, True, True),
    "cm": ("cm", 15.0, "PITCH", "metrics/cbarw-ft", True, False),
    "cl": ("cl", 10.0, "ROLL", "metrics/bw-ft", False, False),
    "cn": ("cn", 10.0, "YAW", "metrics/bw-ft", False, False),
}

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
WINDOW = (15.0, 25.0, 55.0, 70.0)

#: asymmetry shape S(alpha): (alpha deg, S) nodes, linear interpolation, 0 outside
ASYM_SHAPE = [(-180.0, 0.0), (30.0, 0.0), (33.0, 0.3), (36.0, 0.7), (40.0, 1.0), (44.0, 0.8),
              (50.0, 0.0), (54.0, -0.7), (58.0, -1.0), (63.0, -0.7), (68.0, -0.25), (72.0, 0.0), (180.0, 0.0)]
#: lag-form time constants of the asymmetry state (tau1, tau2), cbar/2V units
ASYM_TAU = (10.0, 4.0)

ALPHADOT_HAT_MAX = 0.1

ALPHA = "aero/alpha-deg"
ALPHA_RAD = "aero/alpha-rad"
BETA_RAD = "aero/beta-rad"
SWITCH = "aero/unsteady/switch"
#: 1 while the unsteady chain is evaluated (a hook integrates it, or dt = 0); see :func:`aero_elements`
EVALUATE = "aero/unsteady/evaluate"
ADOT_HAT = "aero/unsteady/alphadot-hat"
#: JSBSim's qbar*S (set by FGAerodynamics before the axes; equal to qbar-psf * Sw-sqft to the last bit)
QA = "aero/qbar-area"


def window(alpha_deg: float) -> float:
    """W(alpha) of the module docstring (the XML tabulates it every 1 deg)."""
    a0, a1, b0, b1 = WINDOW
    a = alpha_deg
    if a <= a0 or a >= b1:
        return 0.0
    if a < a1:
        return 0.5 * (1.0 - math.cos(math.pi * (a - a0) / (a1 - a0)))
    if a <= b0:
        return 1.0
    return 0.5 * (1.0 + math.cos(math.pi * (a - b0) / (b1 - b0)))


def asym_shape(alpha_deg: float) -> float:
    """S(alpha), linear between the :data:`ASYM_SHAPE` nodes."""
    for (x0, y0), (x1, y1) in zip(ASYM_SHAPE, ASYM_SHAPE[1:]):
        if x0 <= alpha_deg <= x1:
            return y0 + (y1 - y0) * (alpha_deg - x0) / (x1 - x0)
    return 0.0


# ---------------------------------------------------------------- builders
_el, _p, _fn, _named = element, prop, function, named


def _v(x):
    return value(x, 10)


def _decl(name, value):
    return _el("property", text=name, value=f"{value:g}")


def _table1(var, pts):
    rows = "\n".join(f"        {x:9.3f} {y: .8f}" for x, y in pts)
    return _el("table", _el("independentVar", text=var, lookup="row"), _el("tableData", text="\n" + rows + "\n      "))


def _window_table():
    a0, a1, b0, b1 = WINDOW
    nodes = sorted({-180.0, a0, b1, 180.0} | {float(a) for a in range(int(a0), int(b1) + 1)})
    return _table1(ALPHA, [(a, window(a)) for a in nodes])


def _att_table(c):
    c0, c1, c2 = ATT_FIT[c]
    pts = []
    for a in [x * 0.5 for x in range(0, 181)]:          # 0..90 deg every 0.5 deg (W = 0 outside 15..70)
        r = math.radians(a)
        pts.append((a, c0 + c1 * math.sin(r) * math.cos(r) + c2 * math.sin(r) ** 2))
    return _table1(ALPHA, pts)


def _gated(body):
    """``body`` while the unsteady chain is evaluated (:data:`EVALUATE` = 1), else 0 (nothing computed)."""
    return _el("ifthen", _p(EVALUATE), body, _v(0))


def _unless_zero(gain, body):
    """``body`` when ``gain`` is not 0, else 0 without computing it (``body`` is a product with ``gain``)."""
    return _el("ifthen", _el("nq", _p(gain), _v(0)), body, _v(0))


def _common():
    out = [
        _decl("aero/unsteady/enabled", 1),
        _decl("aero/unsteady/hook-active", 0),
        _decl("aero/unsteady/alphadot-override", 0),
        _decl("aero/unsteady/alphadot-cmd-rad_sec", 0),
        _decl("aero/unsteady/alpha-min-deg", -180),
        _decl("aero/unsteady/alpha-max-deg", 180),
        _decl("aero/asymmetry/cn0", 0),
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
                       "= 1, else JSBSim's aero/alphadot-rad_sec",
                       _el("ifthen", _p("aero/unsteady/alphadot-override"), _p("aero/unsteady/alphadot-cmd-rad_sec"),
                           _p("aero/alphadot-rad_sec"))),
                _p("aero/unsteady/time-scale-sec")))))),
        _fn("aero/unsteady/window", f"W(alpha): degree of vortex breakdown / separation development, 0 below "
                                    f"{WINDOW[0]:g} deg, 1 on {WINDOW[1]:g}..{WINDOW[2]:g} deg, 0 above {WINDOW[3]:g} deg "
                                    f"(cosine blends); C_vb0 = W (C_st - C_att) (0 while {EVALUATE} = 0)",
            _gated(_window_table())),
    ]
    return out


def _channel(ch):
    stat, tau, axis, ref, cadot, nonlin = CHANNELS[ch]
    base = f"aero/unsteady/{ch}"
    decls = [_decl(f"{base}-dyn", 0), _decl(f"{base}/tau", tau)]
    if cadot:
        decls.append(_decl(f"{base}/cadot", 0))
    if nonlin:
        decls += [_decl(f"{base}/k2", 0), _decl(f"{base}/k3", 0)]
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
    funcs = [_fn(f"{base}/target", f"C_vb0 = W(alpha) ({what}): target of {base}-dyn (GK eq. 5); "
                                   f"C_pt = C_st - C_vb0 (GK eq. 4); 0 while {EVALUATE} = 0",
                 _gated(_el("product", _p("aero/unsteady/window"), _el("difference", st, att))))]
    inc_terms = [_p(f"{base}-dyn"), _el("product", _v(-1.0), _p(f"{base}/target"))]
    if cadot:
        inc_terms.insert(0, _el("product", _p(f"{base}/cadot"), _p(ADOT_HAT)))
    inc = _named(f"{base}/increment", "unsteady increment switch*(C_pt + C_alphadot*alphadot_hat + C_dyn - C_st): "
                                      "exactly 0 without the hook or with aero/unsteady/enabled = 0",
                 _el("product", _p(SWITCH), _el("sum", *inc_terms)))
    coef = {"Z": "CZ", "PITCH": "Cm", "ROLL": "Cl", "YAW": "Cn"}[axis]
    factors = [_p(QA)] + ([_p(ref)] if ref else []) + [inc]
    unit = "qbar*S" + ("*" + ref.split("/")[-1].replace("w-ft", "").replace("-ft", "") if ref else "")
    ax = _fn(f"aero/coefficient/{coef}_unsteady", f"Goman-Khrabrov unsteady increment of {coef}: {unit}*"
                                                  f"{base}/increment (TsAGI 2001 eqs. 4-5); not computed (0) while "
                                                  f"{SWITCH} = 0", _unless_zero(SWITCH, _el("product", *factors)))
    return decls, funcs, axis, ax


def _asymmetry():
    base = "aero/unsteady/cn-asym"
    t1, t2 = ASYM_TAU
    decls = [_decl(f"{base}-dyn", 0), _decl(f"{base}/tau", t1), _decl(f"{base}/tau2", t2)]
    funcs = [
        _fn(f"{base}/alpha-lag-deg", f"lagged argument alpha - tau2*alphadot_hat of the lag form, deg "
                                     f"(0 while {EVALUATE} = 0)",
            _gated(_el("difference", _p(ALPHA), _el("product", _v(180.0 / math.pi), _p(f"{base}/tau2"),
                                                     _p(ADOT_HAT))))),
        _fn(f"{base}/target", "x0 = S(alpha - tau2*alphadot_hat): target of the lag form "
                              f"tau1 dx/dt_hat + x = x0 (Goman-Khrabrov 1994); 0 while {EVALUATE} = 0",
            _gated(_table1(f"{base}/alpha-lag-deg", ASYM_SHAPE))),
    ]
    shape = _named(f"{base}/shape", "static asymmetry shape S(alpha): sign change at 50 deg "
                                    "(forebody vortex pattern switch)", _table1(ALPHA, ASYM_SHAPE))
    ax = _fn("aero/coefficient/Cn_asym",
             "yaw asymmetry qbar*S*b*cn0*(S(alpha) + switch*(x_a - S(alpha))), cn0 = aero/asymmetry/cn0; "
             "static cn0*S(alpha) without the hook; not computed (0) while cn0 = 0",
             _unless_zero("aero/asymmetry/cn0", _el(
                 "product", _p(QA), _p("metrics/bw-ft"), _p("aero/asymmetry/cn0"),
                 _el("sum", shape,
                     _el("product", _p(SWITCH), _el("difference", _p(f"{base}-dyn"), _table1(ALPHA, ASYM_SHAPE)))))))
    return decls, funcs, ax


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
        elements, in evaluation order.  Every element is parent-less.
    """
    decls, funcs = [], []
    axes = {"Z": [], "PITCH": [], "ROLL": [], "YAW": []}
    common = _common()
    decls += [e for e in common if e.tag == "property"]
    funcs += [e for e in common if e.tag == "function"]
    for ch in CHANNELS:
        d, f, axis, ax = _channel(ch)
        decls += d
        funcs += f
        axes[axis].append(ax)
    d, f, ax = _asymmetry()
    decls += d
    funcs += f
    axes["YAW"].append(ax)
    return {"functions": decls + funcs, "axes": axes}
