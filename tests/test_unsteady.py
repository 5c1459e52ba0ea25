"""Goman-Khrabrov hook (pyjsb_highalpha.physics.unsteady) on the gk-tripod test aircraft.

Every expectation is an analytic solution or an independent numpy
recomputation; the model is evaluated through JSBSim plus the hook by the
virtual rig.
"""
from __future__ import annotations

import math
import re
from pathlib import Path

import numpy as np
import pytest

from pyjsb_highalpha.core.errors import DivergenceError, HookError, InputError
from pyjsb_highalpha.sim.hooks import default_hooks
from pyjsb_highalpha.fdm.loading import load_aircraft
from pyjsb_highalpha.analysis.rig import Rig
from pyjsb_highalpha.physics.unsteady import UnsteadyAero, discover_channels, exp_step

TROOT = Path(__file__).resolve().parent          # tests/ holds aircraft/gk-tripod
V = 300.0
CBAR = 5.0
T_AERO = CBAR / (2 * V)                           # cbar/2V of the tripod at V = 300 ft/s


def rig(**sets):
    return Rig("gk-tripod", root=TROOT, vt_fps=V, settings=sets)


# ------------------------------------------------------------------ discovery
def test_channels_discovered_and_registered_as_default_hook():
    fdm = load_aircraft("gk-tripod", TROOT)
    assert discover_channels(fdm) == ["lin", "lag", "cz"]
    hooks = default_hooks(fdm)
    assert [type(h) for h in hooks] == [UnsteadyAero]
    h = hooks[0]
    h.bind(fdm)
    assert h.state_names == ("aero/unsteady/lin-dyn", "aero/unsteady/lag-dyn", "aero/unsteady/cz-dyn")
    assert fdm["aero/unsteady/hook-active"] == 1.0
    h.unbind()
    assert fdm["aero/unsteady/hook-active"] == 0.0


# ------------------------------------------------------------- step response
@pytest.mark.parametrize("tau", [2.0, 10.0, 40.0])
def test_linear_step_response_is_exponential(tau):
    r = rig(**{"aero/unsteady/lin/tau": tau})
    a0, a1 = math.radians(5.0), math.radians(15.0)
    b, p = -1.0, 2.0
    r.set_state(a0)
    r.hook.start()
    r.set_state(a1)                 # step in alpha at t = 0
    r.hook.resample()
    dt = 1.0 / 120.0
    ts, cm = [], []
    for n in range(1, 400):
        r.hook.advance(dt)
        r.hook.write_outputs(r.hook.x)
        r.fdm.run_ic()
        ts.append(n * dt)
        cm.append(r.coefficients(["Cm"])[0])
    ts, cm = np.array(ts), np.array(cm)
    # C(t) = C_st(a1) + (C_vb0(a0) - C_vb0(a1)) exp(-t / (tau cbar/2V))
    expected = (p + b) * a1 + (b * a0 - b * a1) * np.exp(-ts / (tau * T_AERO))
    np.testing.assert_allclose(cm, expected, rtol=0, atol=1e-12)
    x_dyn = r.fdm["aero/unsteady/lin-dyn"]
    assert x_dyn == pytest.approx(b * a1 + b * (a0 - a1) * math.exp(-ts[-1] / (tau * T_AERO)), abs=1e-12)


# --------------------------------------------------------- harmonic motion
KS = [0.01, 0.02, 0.05, 0.1, 0.2, 0.5]


@pytest.mark.parametrize("k", KS)
def test_harmonic_components_match_closed_form(k):
    p, b, tau, cadot = 2.0, -1.0, 10.0, 0.7
    r = rig(**{"tripod/lin/cadot": cadot})
    res = r.oscillate(["Cm", "Cl"], 10.0, 2.0, k, cycles=2)
    H = p + b / (1 + 1j * k * tau) + 1j * k * cadot          # paper form
    h = res.harmonics["Cm"]
    assert h.in_phase_deriv == pytest.approx(H.real, rel=0.01)
    assert h.out_phase_deriv == pytest.approx(H.imag / k, rel=0.01)
    assert h.mean == pytest.approx((p + b) * math.radians(10.0), rel=1e-6)
    pl, a, t1, t2 = 0.5, -1.0, 10.0, 4.0                      # lag form
    H2 = pl + a * (1 - 1j * k * t2) / (1 + 1j * k * t1)
    h2 = res.harmonics["Cl"]
    assert h2.in_phase_deriv == pytest.approx(H2.real, rel=0.01)
    assert h2.out_phase_deriv == pytest.approx(H2.imag / k, rel=0.01)


@pytest.mark.parametrize("k", [0.02, 0.1, 0.4])
def test_lag_form_and_gk_form_agree_in_linear_limit(k):
    # lag: tau1 x' + x = a (alpha - tau2 alphadot), C = p_l alpha + x  <=>  paper form with
    # tau = tau1, b = a (1 + tau2/tau1), p = p_l - a tau2/tau1, C_alphadot = 0 (docs/unsteady.md)
    pl, a, t1, t2 = 0.3, -1.2, 12.0, 3.0
    r = rig(**{"tripod/lag/p": pl, "tripod/lag/a": a, "aero/unsteady/lag/tau": t1, "tripod/lag/tau2": t2,
               "tripod/lin/p": pl - a * t2 / t1, "tripod/lin/b": a * (1 + t2 / t1),
               "aero/unsteady/lin/tau": t1, "tripod/lin/cadot": 0.0})
    res = r.oscillate(["Cm", "Cl"], 5.0, 1.0, k, cycles=1, settle_cycles=20)
    # equal up to the O(dt^2) integration error (dt = period/200)
    np.testing.assert_allclose(res.values["Cm"], res.values["Cl"], rtol=0, atol=1e-4 * np.ptp(res.values["Cl"]))
    hm, hl = res.harmonics["Cm"], res.harmonics["Cl"]
    tol = 1e-4 * np.ptp(res.values["Cl"])
    assert hm.in_phase == pytest.approx(hl.in_phase, abs=tol)
    assert hm.out_phase == pytest.approx(hl.out_phase, abs=tol)


# ------------------------------------------------------ large-amplitude loop
def _cz_static(alpha_deg):
    """Independent numpy recomputation of the tripod static CZ (table nodes, linear interpolation)."""
    nodes = np.arange(-30, 91, 2.0)
    r_ = np.radians(nodes)
    x0 = 1 / (1 + np.exp(0.25 * (nodes - 20.0)))
    cst = -2 * np.pi * np.sin(r_) * np.cos(r_) * (1 + np.sqrt(x0)) ** 2 / 4
    return np.interp(alpha_deg, nodes, cst)


def test_loop_area_vanishes_as_k_goes_to_zero():
    areas = []
    ks = [0.2, 0.05, 0.01, 0.002, 0.0005]
    for k in ks:
        res = rig().oscillate(["CZ"], 20.0, 15.0, k, cycles=1)
        areas.append(abs(res.loop_area("CZ")))
    assert areas[0] > 0.1                        # a real hysteresis loop
    assert all(a2 < a1 for a1, a2 in zip(areas, areas[1:]))
    # quasi-steady limit: area proportional to k
    assert areas[-1] / areas[-2] == pytest.approx(ks[-1] / ks[-2], rel=0.1)
    assert areas[-1] < 0.01 * areas[0]


def test_loop_collapses_onto_static_curve_as_tau_goes_to_zero():
    dev, areas = [], []
    for tau in [8.0, 1.0, 0.1, 0.01]:
        res = rig(**{"aero/unsteady/cz/tau": tau}).oscillate(["CZ"], 20.0, 15.0, 0.1, cycles=1)
        areas.append(abs(res.loop_area("CZ")))
        dev.append(np.max(np.abs(res.values["CZ"] - _cz_static(res.alpha_deg))))
    assert all(b_ < a_ for a_, b_ in zip(areas, areas[1:])) and areas[-1] < 0.01 * areas[0]
    assert all(b_ < a_ for a_, b_ in zip(dev, dev[1:]))
    assert dev[0] > 0.05 and dev[-1] < 2e-3


# -------------------------------------------------------- convergence order
def _run_dt(m, **sets):
    # period 1 s (k = 2 pi cbar/(2V)), m steps per cycle -> dt = 1/m
    k = 2 * math.pi * T_AERO
    res = rig(**sets).oscillate(["Cm", "CZ"], 15.0, 10.0, k, cycles=1, steps_per_cycle=m, settle_cycles=0)
    step = m // 60
    return res.values["Cm"][::step], res.values["CZ"][::step], res.time[::step]


def test_integration_converges_at_second_order():
    sets = {"aero/unsteady/lin/tau": 3.0, "aero/unsteady/cz/tau": 3.0,
            "aero/unsteady/cz/k2": 2.0, "aero/unsteady/cz/k3": 5.0}
    runs = {m: _run_dt(m, **sets) for m in (60, 120, 240, 480, 1920)}
    # linear channel: analytic solution of x' = lam (b alpha(t) - x), x(0) = b alpha(0)
    lam = 1 / (3.0 * T_AERO)
    w = 2 * math.pi
    a0, da, b, p = math.radians(15), math.radians(10), -1.0, 2.0
    t = runs[60][2]
    G = lam / (lam + 1j * w)
    xs = b * a0 + (b * da * G * np.exp(1j * w * t)).imag                 # forced response
    x_h0 = b * a0 - (b * a0 + (b * da * G).imag)                          # x(0) = u(0)
    x = xs + x_h0 * np.exp(-lam * t)
    alpha = a0 + da * np.sin(w * t)
    cm_exact = p * alpha + x
    err_lin = [np.max(np.abs(runs[m][0] - cm_exact)) for m in (60, 120, 240, 480)]
    err_nl = [np.max(np.abs(runs[m][1] - runs[1920][1])) for m in (60, 120, 240, 480)]
    for err in (err_lin, err_nl):
        orders = [math.log2(e1 / e2) for e1, e2 in zip(err, err[1:])]
        assert all(1.8 < o < 2.3 for o in orders), (err, orders)
    assert err_lin[-1] < 1e-5


def test_exp_step_exact_for_ramp():
    lam, dt, x0, u0, u1 = 7.0, 0.3, 0.2, -0.5, 1.5
    beta = (u1 - u0) / dt
    exact = u1 - beta / lam + (x0 - u0 + beta / lam) * math.exp(-lam * dt)
    assert exp_step(x0, u0, u1, lam * dt) == pytest.approx(exact, abs=1e-14)
    assert exp_step(x0, u0, u1, 1e-9) == pytest.approx(x0, abs=1e-8)


def test_stiff_channel_stays_stable_at_60_hz():
    # lam dt = 1/(tau T) dt = 20 >> 2 (explicit methods unstable): state follows the target
    r = rig(**{"aero/unsteady/lin/tau": 1.0 / (20 * 60 * T_AERO)})
    res = r.oscillate(["Cm"], 10.0, 5.0, 0.01, cycles=1, steps_per_cycle=60 * 5, settle_cycles=1)
    static = 1.0 * np.radians(res.alpha_deg)
    assert np.max(np.abs(res.values["Cm"] - static)) < 0.01 * np.ptp(static)


# ------------------------------------------------------------ static fallback
def test_disabled_or_absent_hook_gives_exact_static_model():
    on = rig().oscillate(["Cm", "CZ", "Cl"], 20.0, 10.0, 0.2, cycles=1)
    off = rig(**{"aero/unsteady/enabled": 0.0}).oscillate(["Cm", "CZ", "Cl"], 20.0, 10.0, 0.2, cycles=1)
    stock = Rig("gk-tripod", root=TROOT, vt_fps=V, hooks=False).oscillate(["Cm", "CZ", "Cl"], 20.0, 10.0, 0.2, cycles=1)
    a = np.radians(off.alpha_deg)
    np.testing.assert_allclose(off.values["Cm"], (2.0 - 1.0) * a, rtol=0, atol=1e-12)
    np.testing.assert_allclose(off.values["Cl"], (0.5 - 1.0) * a, rtol=0, atol=1e-12)
    np.testing.assert_allclose(off.values["CZ"], _cz_static(off.alpha_deg), rtol=0, atol=2e-6)
    for c in ("Cm", "CZ", "Cl"):
        np.testing.assert_allclose(off.values[c], stock.values[c], rtol=1e-13, atol=0)
        assert np.max(np.abs(on.values[c] - off.values[c])) > 1e-3      # the switch does something


# --------------------------------------------------------------- bad input
def test_zero_time_constant_fails_at_start():
    r = rig(**{"aero/unsteady/lin/tau": 0.0})
    r.set_state(0.1)
    with pytest.raises(HookError, match=r"unsteady.*lin-dyn.*tau.*'lin'.*= 0\.0 at t ="):
        r.hook.start()


def test_negative_time_constant_mid_run_is_divergence():
    r = rig()
    r.set_state(0.1)
    r.hook.start()
    r.fdm["aero/unsteady/cz/tau"] = -2.0
    r.set_state(0.1)
    with pytest.raises(DivergenceError, match=r"cz-dyn.*tau.*= -2\.0 at t =") as ei:
        r.hook.advance(0.01)
    assert ei.value.where == "unsteady:aero/unsteady/cz-dyn" and ei.value.value == -2.0


def test_nan_target_is_divergence():
    r = rig()
    r.set_state(0.1)
    r.hook.start()
    r.fdm["tripod/lin/b"] = float("nan")
    r.set_state(0.1)
    with pytest.raises(DivergenceError, match=r"lin-dyn"):
        r.hook.advance(0.01)


def test_alpha_outside_table_range_is_divergence():
    r = rig()
    with pytest.raises(DivergenceError, match=r"alpha-deg outside \[-30, 90\].*= 9[0-9.]+ at t ="):
        r.oscillate(["Cm"], 80.0, 15.0, 0.1, cycles=1)


def test_unknown_channel_and_missing_declaration(tmp_path):
    fdm = load_aircraft("gk-tripod", TROOT)
    with pytest.raises(HookError, match="channel.*'nope'|nope"):
        UnsteadyAero(channels=["nope"]).bind(fdm)
    # a model whose channel lacks its time constant
    d = tmp_path / "aircraft" / "gk-tripod"
    d.mkdir(parents=True)
    text = (TROOT / "aircraft" / "gk-tripod" / "gk-tripod.xml").read_text()
    text, n = re.subn(r'<property value="10.0"[^>]*>aero/unsteady/lin/tau</property>', "", text)
    assert n == 1
    (d / "gk-tripod.xml").write_text(text)
    fdm2 = load_aircraft("gk-tripod", tmp_path)
    with pytest.raises(HookError, match=r"aero/unsteady/lin/tau"):
        UnsteadyAero().bind(fdm2)


def test_low_speed_guard_keeps_states_finite():
    # tail slide: V = 1 ft/s < V_min = 10 ft/s of the tripod guard -> rate 1/(tau cbar/(2 V_min))
    r = Rig("gk-tripod", root=TROOT, vt_fps=1.0)
    r.set_state(math.radians(5))
    r.hook.start()
    assert r.fdm["aero/unsteady/time-scale-sec"] == pytest.approx(CBAR / 20.0)
    r.set_state(math.radians(40))
    r.hook.resample()
    for _ in range(100):
        r.hook.advance(1 / 120)
    lam = 1 / (10.0 * CBAR / 20.0)
    b = -1.0
    expected = b * math.radians(40) + b * (math.radians(5) - math.radians(40)) * math.exp(-lam * 100 / 120)
    assert r.hook.x[0] == pytest.approx(expected, abs=1e-12)


# =================================================================== f16ha design
# aircraft/f16ha/unsteady_design.py spliced into a small test aircraft whose static
# parts (aero/static/*) are simple tables, so the design is tested independently of
# the full f16ha build-up.
import importlib.util

from lxml import etree

from pyjsb_highalpha.core.paths import DATA_DIR, ROOT

_spec = importlib.util.spec_from_file_location("f16ha_unsteady_design", ROOT / "aircraft" / "f16ha" / "unsteady_design.py")
design = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(design)

NASA_A = list(design.NASA_ALPHA)
NASA_CZ = list(design.STATIC0["cz"])      # checked against the raw data below
NASA_CM = list(design.STATIC0["cm"])
CLB, CNB = -0.12, 0.15          # static lateral derivatives of the test aircraft, per rad of sin(beta)


def _el(tag, *children, text=None, **attrib):
    e = etree.Element(tag, {k: str(v) for k, v in attrib.items()})
    e.text = text
    for c in children:
        e.append(c)
    return e


def _fn(name, body):
    return _el("function", _el("description", text=name), body, name=name)


def _tab(var, xs, ys):
    rows = "\n".join(f"{x} {y}" for x, y in zip(xs, ys))
    return _el("table", _el("independentVar", text=var, lookup="row"), _el("tableData", text=rows))


@pytest.fixture(scope="module")
def design_root(tmp_path_factory):
    """A JSBSim root with aircraft gk-design: tripod gear + metrics of f16ha + design elements."""
    root = tmp_path_factory.mktemp("design_root")
    tripod = etree.parse(str(TROOT / "aircraft" / "gk-tripod" / "gk-tripod.xml")).getroot()
    fdm = _el("fdm_config", name="gk-design", version="2.0", release="BETA")
    fdm.append(_el("fileheader", _el("author", text="tests"), _el("description", text="design test aircraft")))
    metrics = etree.fromstring("""<metrics>
      <wingarea unit="FT2"> 300.0 </wingarea> <wingspan unit="FT"> 30.0 </wingspan> <chord unit="FT"> 11.32 </chord>
      <htailarea unit="FT2"> 0 </htailarea> <htailarm unit="FT"> 0 </htailarm>
      <vtailarea unit="FT2"> 0 </vtailarea> <vtailarm unit="FT"> 0 </vtailarm>
      <location name="AERORP" unit="IN"> <x> 0 </x> <y> 0 </y> <z> 0 </z> </location>
      <location name="EYEPOINT" unit="IN"> <x> 0 </x> <y> 0 </y> <z> 0 </z> </location>
      <location name="VRP" unit="IN"> <x> 0 </x> <y> 0 </y> <z> 0 </z> </location></metrics>""")
    fdm.append(metrics)
    fdm.append(tripod.find("mass_balance"))
    fdm.append(tripod.find("ground_reactions"))
    aero = _el("aerodynamics")
    aero.append(_el("property", text="aero/guard/vt-min-fps", value="30"))
    aero.append(_fn("aero/guard/ci2vel", _el("quotient", _el("property", text="metrics/cbarw-ft"),
                    _el("product", _el("value", text="2"), _el("max", _el("property", text="velocities/vt-fps"),
                                                            _el("property", text="aero/guard/vt-min-fps"))))))
    from pyjsb_highalpha.fdm.xmlbuild import stored_function

    for ref, name in design.QA_REF.items():                  # the static build-up's stored qbar*S*ref
        aero.extend(stored_function(name, f"qbar*S*{ref}", _el("product", _el("property", text="aero/qbar-psf"),
                                                                 _el("property", text="metrics/Sw-sqft"),
                                                                 _el("property", text=ref))))
    aero.append(_fn("aero/static/cz-basic", _tab("aero/alpha-deg", NASA_A, NASA_CZ)))
    aero.append(_fn("aero/static/cm-basic", _tab("aero/alpha-deg", NASA_A, NASA_CM)))
    for c, d in (("cl", CLB), ("cn", CNB)):
        aero.append(_fn(f"aero/static/{c}-basic", _el("product", _el("value", text=str(d)),
                                                      _el("sin", _el("property", text="aero/beta-rad")))))
    for c in ("cz", "cm", "cl", "cn"):
        aero.append(_fn(f"aero/static/{c}-lef", _el("value", text="0")))
    from pyjsb_highalpha.fdm.xmlbuild import declaration

    for name, d in design.STATE_DECLARATIONS.items():       # the states (the native system declares them)
        aero.append(declaration(name, 0, *d))
    extra = design.aero_elements()
    for e in extra["functions"]:
        aero.append(e)
    refs = {"Z": (None, "cz"), "PITCH": ("metrics/cbarw-ft", "cm"), "ROLL": ("metrics/bw-ft", "cl"), "YAW": ("metrics/bw-ft", "cn")}
    for axis, (ref, c) in refs.items():
        ax = _el("axis", name=axis)
        factors = [_el("property", text="aero/qbar-psf"), _el("property", text="metrics/Sw-sqft")]
        if ref:
            factors.append(_el("property", text=ref))
        ax.append(_el("function", _el("description", text="static"),
                      _el("product", *factors, _el("property", text=f"aero/static/{c}-basic")),
                      name=f"aero/coefficient/{c}_static"))
        for e in extra["axes"][axis]:
            ax.append(e)
        aero.append(ax)
    fdm.append(_el("system", file="air-data"))     # the current frame's alphadot the design's terms read
    fdm.append(aero)
    d = root / "aircraft" / "gk-design"
    (d / "Systems").mkdir(parents=True)
    (d / "Systems" / "air-data.xml").write_bytes((ROOT / "systems" / "air-data.xml").read_bytes())
    (d / "gk-design.xml").write_bytes(etree.tostring(fdm, xml_declaration=True, encoding="utf-8", pretty_print=True))
    return root


def drig(root, hooks=True, **sets):
    return Rig("gk-design", root=root, vt_fps=300.0, settings=sets, hooks=hooks)


def test_design_declares_channels_and_elements_are_parentless(design_root):
    extra = design.aero_elements()
    assert all(e.getparent() is None for e in extra["functions"])
    assert set(extra["axes"]) == {"Z", "PITCH", "ROLL", "YAW"}
    for ax in extra["axes"].values():
        for f in ax:
            assert f.tag == "function" and f.get("name").startswith("aero/coefficient/")
            assert f.find("description").text
    fdm = load_aircraft("gk-design", design_root)
    assert discover_channels(fdm) == ["cz", "cm", "cl", "cn", "cn-asym"]
    assert fdm["aero/unsteady/enabled"] == 1.0 and fdm["aero/asymmetry/cn0"] == 0.0


def _static_ref(alpha_deg, beta_deg=0.0):
    return {"CZ": np.interp(alpha_deg, NASA_A, NASA_CZ), "Cm": np.interp(alpha_deg, NASA_A, NASA_CM),
            "Cl": CLB * np.sin(np.radians(beta_deg)), "Cn": CNB * np.sin(np.radians(beta_deg))}


def test_design_disabled_and_stock_are_exactly_static(design_root):
    coefs = ["CZ", "Cm", "Cl", "Cn"]
    on = drig(design_root).oscillate(coefs, 35.0, 15.0, 0.1, cycles=1)
    off = drig(design_root, **{"aero/unsteady/enabled": 0}).oscillate(coefs, 35.0, 15.0, 0.1, cycles=1)
    stock = drig(design_root, hooks=False).oscillate(coefs, 35.0, 15.0, 0.1, cycles=1)
    ref = _static_ref(off.alpha_deg)
    for c in coefs:
        np.testing.assert_allclose(off.values[c], ref[c], rtol=0, atol=1e-12)
        np.testing.assert_allclose(stock.values[c], ref[c], rtol=0, atol=1e-12)
    assert np.max(np.abs(on.values["CZ"] - ref["CZ"])) > 0.02


def test_design_attached_flow_has_no_unsteady_effect(design_root):
    # W(alpha) = 0 below 15 deg: C_vb0 = 0, the GK increments vanish exactly
    res = drig(design_root).oscillate(["CZ", "Cm"], 5.0, 8.0, 0.3, cycles=1)
    ref = _static_ref(res.alpha_deg)
    np.testing.assert_allclose(res.values["CZ"], ref["CZ"], rtol=0, atol=1e-12)
    np.testing.assert_allclose(res.values["Cm"], ref["Cm"], rtol=0, atol=1e-12)


def test_design_small_amplitude_matches_linear_gk_response(design_root):
    # at alpha0 = 40 deg (W = 1): CZ = C_st + (C_dyn - C_vb0), C_vb0 = C_st - C_att
    a0, k, tau = 40.0, 0.1, 15.0
    res = drig(design_root).oscillate(["CZ"], a0, 0.5, k, cycles=2)
    h = 1e-3
    c0, c1, c2 = design.ATT_FIT["cz"]
    def att(a):
        r_ = math.radians(a)
        return c0 + c1 * math.sin(r_) * math.cos(r_) + c2 * math.sin(r_) ** 2
    s_st = (np.interp(a0 + h, NASA_A, NASA_CZ) - np.interp(a0 - h, NASA_A, NASA_CZ)) / math.radians(2 * h)
    s_att = (att(a0 + h) - att(a0 - h)) / math.radians(2 * h)
    b, p = s_st - s_att, s_att
    H = p + b / (1 + 1j * k * tau)
    hz = res.harmonics["CZ"]
    assert hz.in_phase_deriv == pytest.approx(H.real, rel=0.02)
    assert hz.out_phase_deriv == pytest.approx(H.imag / k, rel=0.02)


def test_design_window_and_asymmetry_shape():
    assert design.window(10) == 0 and design.window(15) == 0 and design.window(20) == pytest.approx(0.5)
    # issue 12: the window stays 1 across the flat-spin range (was 0 from 70 deg) and falls to 0 at 110 deg
    assert design.window(40) == 1 and design.window(70) == 1 and design.window(90) == 1
    assert design.window(100) == pytest.approx(0.5) and design.window(110) == 0 and design.window(-30) == 0
    assert design.asym_shape(40) == 1.0 and design.asym_shape(58) == -1.0 and design.asym_shape(50) == pytest.approx(0, abs=1e-12)


def test_design_attached_fits_rederived_from_nasa_data():
    d = DATA_DIR / "nasa-tp1538"
    A = np.loadtxt(d / "ALPHA1.dat").ravel()
    B = list(np.loadtxt(d / "BETA1.dat").ravel())
    cz = np.loadtxt(d / "CZ0120_ALPHA1_BETA1_DH1_301.dat").ravel().reshape(5, 19, 20)[2, B.index(0)]
    cm = np.loadtxt(d / "CM0120_ALPHA1_BETA1_DH1_101.dat").ravel().reshape(5, 19, 20)[2, B.index(0)]
    r_ = np.radians(A)
    m = (A >= 0) & (A <= 25)
    X = np.column_stack([np.ones_like(r_), np.sin(r_) * np.cos(r_), np.sin(r_) ** 2])
    for name, y in (("cz", cz), ("cm", cm)):
        c = np.linalg.lstsq(X[m], y[m], rcond=None)[0]
        np.testing.assert_allclose(design.ATT_FIT[name], c, atol=1e-4)
    np.testing.assert_allclose(design.STATIC0["cz"], cz, atol=1e-12)
    np.testing.assert_allclose(design.STATIC0["cm"], cm, atol=1e-12)
    np.testing.assert_allclose(design.NASA_ALPHA, A, atol=0)
    s10 = 2 * math.sin(math.radians(10))
    w = (A >= 15) & (A <= 25)
    for name, f, shape in (("cl", "CL0120_ALPHA1_BETA1_DH2_601.dat", (3, 19, 20)), ("cn", "CN0120_ALPHA1_BETA1_DH2_501.dat", (3, 19, 20))):
        t = np.loadtxt(d / f).ravel().reshape(shape)[1]
        deriv = (t[B.index(10)] - t[B.index(-10)]) / s10
        assert design.LAT_ATT[name] == pytest.approx(deriv[w].mean(), abs=1e-4)


def test_asymmetry_static_sign_change(design_root):
    for cn0 in (0.0, 0.1):
        r = drig(design_root, hooks=False, **{"aero/asymmetry/cn0": cn0})
        for a, s in ((20, 0.0), (40, 1.0), (50, 0.0), (58, -1.0), (80, 0.0)):
            r.set_state(math.radians(a))
            assert r.coefficients(["Cn"])[0] == pytest.approx(cn0 * s, abs=1e-12)


def test_asymmetry_dynamic_hysteresis(design_root):
    cn0 = 0.1
    res = drig(design_root, **{"aero/asymmetry/cn0": cn0}).oscillate(["Cn"], 50.0, 20.0, 0.05, cycles=1)
    a, cn, q = res.alpha_deg, res.values["Cn"], res.q_rad_s
    assert abs(res.loop_area("Cn")) > 0.01
    up, down = q > 0, q < 0
    # the zero crossing from + to - (pattern switch) happens later on pitch-up than on pitch-down
    def crossing(mask):
        idx = np.where(mask[:-1] & mask[1:] & (np.sign(cn[:-1]) != np.sign(cn[1:])) & (a[:-1] > 35) & (a[:-1] < 65))[0]
        assert len(idx) >= 1
        i = idx[0]
        return a[i] + (a[i + 1] - a[i]) * cn[i] / (cn[i] - cn[i + 1])
    a_up, a_down = crossing(up), crossing(down)
    assert a_up > 50.0 > a_down and a_up - a_down > 5.0
    # no asymmetry at all when cn0 = 0, with or without the hook
    res0 = drig(design_root).oscillate(["Cn"], 50.0, 20.0, 0.05, cycles=1)
    np.testing.assert_allclose(res0.values["Cn"], 0.0, atol=1e-12)


def test_asymmetry_amplitude_out_of_range(design_root):
    # a setting outside the declared range is refused before anything runs ...
    with pytest.raises(InputError, match=r"aero/asymmetry/cn0 = 0\.25 is outside its valid range \[0, 0\.2\]"):
        drig(design_root, **{"aero/asymmetry/cn0": 0.25})
    # ... and the hook itself refuses a value written behind the settings' back (a script's <set>)
    r = drig(design_root)
    r.fdm["aero/asymmetry/cn0"] = 0.25
    r.set_state(0.5)
    with pytest.raises(HookError, match=r"aero/asymmetry/cn0 = 0\.25 outside \[0, 0\.2\]"):
        r.hook.start()


def test_f16ha_carries_the_design():
    """The committed f16ha-aero.xml includes the design (after the converter ran)."""
    text = (ROOT / "aircraft" / "f16ha" / "f16ha-aero.xml").read_text()
    for ch in ("cz", "cm", "cl", "cn", "cn-asym"):
        assert f"aero/unsteady/{ch}/target" in text and f"aero/unsteady/{ch}-dyn" in text
    assert "aero/coefficient/Cn_asym" in text and "aero/coefficient/CZ_unsteady" in text
