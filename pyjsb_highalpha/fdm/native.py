"""The native back end of the Goman-Khrabrov hook: eq. 5 integrated by a JSBSim system.

:class:`pyjsb_highalpha.physics.unsteady.UnsteadyAero` (the Python hook, the reference) integrates every
channel ``<ch>`` an aircraft's aerodynamics declare (``aero/unsteady/<ch>/target``, ``.../tau``, optional
``.../k2``, ``.../k3``, state ``aero/unsteady/<ch>-dyn``).  :func:`native_system` writes a JSBSim
``<system>`` that integrates the same states with the same scheme, frame by frame inside JSBSim, so that
stock JSBSim (and FlightGear) fly the full model without Python in the loop.

One source
----------
The generated system holds **no aerodynamic number**: it reads the very properties the hook reads -- the
targets ``C_vb0(alpha)`` (window, attached-flow fits, static tables, the asymmetry's lagged argument),
``tau(alpha)``, ``k2``, ``k3`` and the time scale are the aerodynamics' own functions, generated from the
design source (``aircraft/f16ha/unsteady_design.py``, the other aircraft's own generator) -- and
writes the states the hook writes.  The rotary increments, the CMq correction and the asymmetry are
functions of the aerodynamics gated by ``aero/unsteady/switch``: the native back end switches them on by
setting ``aero/unsteady/hook-active`` = 1, as the hook does.  The aerodynamics XML is unchanged; the
channel list is read from it (:func:`channels_of`), so a new channel gets its native integration when the
converter runs again (``pyjsb-highalpha convert``; ``convert --check`` finds a stale system).

Selection
---------
The system runs only while ``systems/unsteady/backend-native`` = 1 (its channels' ``execute``): 0 by
default, so that the Python hook (or, in stock JSBSim, the exact static model) is what runs unless a run
asks for the native back end (``Simulation(..., backend="native")``, ``--backend native``, a script's
``<property value="1">systems/unsteady/backend-native</property>``).

The scheme (frame ``m`` from ``t_{m-1}`` to ``t_m``)
-----------------------------------------------------
JSBSim integrates the airframe first, then runs the systems, then the aerodynamics.  When the system runs
in frame ``m`` the aerodynamic properties still hold their values of ``t_{m-1}`` (the end of the last
frame): the target ``u_{m-1}``, the rate ``lambda_{m-1} = 1/(tau T)``.  With the stored ``x_{m-2}``,
``u_{m-2}``, ``lambda_{m-2}`` and the last frame's ``dt`` it

1. completes the hook's step over frame ``m - 1`` (:meth:`~pyjsb_highalpha.physics.unsteady.UnsteadyAero.advance`: exponential integrator,
   first-order hold of the target, the rate at the mean of its end values, with the predictor of the rate
   for the nonlinear gains)::

       h = Lambda dt,  E = exp(-h),  phi = (1 - E)/h      (series below h = 1e-6)
       x_{m-1} = u_{m-1} + (x_{m-2} - u_{m-2}) E - (u_{m-1} - u_{m-2}) phi

2. publishes the hook's prediction for the end of frame ``m`` (:meth:`~pyjsb_highalpha.physics.unsteady.UnsteadyAero.predict`: the target
   extrapolated linearly, the same ``E``, ``phi``)::

       x^p_m = 2 u_{m-1} - u_{m-2} + (x_{m-1} - u_{m-1}) E - (u_{m-1} - u_{m-2}) phi

   which the aerodynamics of frame ``m`` read as ``aero/unsteady/<ch>-dyn``.

These are the Python hook's equations and coupling (the airframe sees the predicted state, a scheme of
second order), only the corrected state is known one frame later: the back ends agree to the round-off
of their different order of operations (``tests/test_native_backend.py``).  The corrected state is
``systems/unsteady/<ch>/x`` (recorded by a native run in place of the hook state).

Start: until the first frame with ``dt > 0`` (``run_ic`` and trim run with ``dt = 0``) every state is set
to its target (steady motion, as :meth:`~pyjsb_highalpha.physics.unsteady.UnsteadyAero.start`); later frames with ``dt = 0`` hold the
states.  The hook's checks (tau <= 0, NaN, alpha outside the tables) have no native form: a diverging
state shows in the forces, where the runner's own check of alpha and airspeed stops the run.
"""
from __future__ import annotations

import re
from pathlib import Path
from xml.sax.saxutils import escape

from lxml import etree

from pyjsb_highalpha.core.errors import DataError

__all__ = ["channels_of", "native_system", "NativeChannel", "BACKEND_NATIVE", "STATE", "SYSTEM_FILE",
           "state_property", "render_for"]

#: the switch of the native back end (declared, bounds 0..1, in the generated system)
BACKEND_NATIVE = "systems/unsteady/backend-native"
#: the system's file name in ``aircraft/<name>/Systems/`` (without ``.xml``)
SYSTEM_FILE = "unsteady-native"
#: the corrected state of channel ``<ch>`` (``STATE.format(ch=...)``)
STATE = "systems/unsteady/{ch}/x"

_TARGET = re.compile(r"^aero/unsteady/([^/\s]+)/target$")


def state_property(ch: str) -> str:
    """The native back end's corrected state of channel ``ch``.

    Parameters
    ----------
    ch : str
        Channel name (``"cm"``).

    Returns
    -------
    str
        ``systems/unsteady/<ch>/x``.
    """
    return STATE.format(ch=ch)


class NativeChannel:
    """A channel of the aerodynamics: its name and whether it declares the nonlinear gains.

    Parameters
    ----------
    name : str
        ``<ch>`` of ``aero/unsteady/<ch>/target``.
    k2, k3 : bool
        The aerodynamics declare ``aero/unsteady/<ch>/k2`` (``k3``).
    """

    def __init__(self, name: str, k2: bool, k3: bool):
        self.name, self.k2, self.k3 = name, k2, k3

    def __repr__(self):
        return f"NativeChannel({self.name!r}, k2={self.k2}, k3={self.k3})"


def channels_of(aero_xml) -> list[NativeChannel]:
    """The unsteady channels an aerodynamics file declares, in document order.

    Parameters
    ----------
    aero_xml : path-like or bytes
        The aircraft's aerodynamics XML (``<name>-aero.xml``) or its content.

    Returns
    -------
    list of NativeChannel

    Raises
    ------
    DataError
        The file cannot be read or parsed, or declares no channel.
    """
    where = "aerodynamics XML"
    try:
        if isinstance(aero_xml, (bytes, bytearray)):
            root = etree.fromstring(bytes(aero_xml))
        else:
            where = str(aero_xml)
            root = etree.parse(str(aero_xml)).getroot()
    except (OSError, etree.XMLSyntaxError) as exc:
        raise DataError(f"{where}: cannot read the unsteady channels: {exc}") from None
    names, declared = [], set()
    for el in root.iter("function", "property"):
        name = el.get("name") if el.tag == "function" else (el.text or "").strip()
        if not name:
            continue
        if el.tag == "property" and el.get("value") is None:
            continue                              # a reference, not a declaration
        declared.add(name)
        m = _TARGET.match(name)
        if m and m.group(1) not in names:
            names.append(m.group(1))
    if not names:
        raise DataError(f"{where}: no unsteady channel (aero/unsteady/<ch>/target)")
    for ch in names:
        for what in ("tau",):
            if f"aero/unsteady/{ch}/{what}" not in declared:
                raise DataError(f"{where}: channel {ch!r} has a target but no aero/unsteady/{ch}/{what}")
    return [NativeChannel(ch, f"aero/unsteady/{ch}/k2" in declared, f"aero/unsteady/{ch}/k3" in declared)
            for ch in names]


# ------------------------------------------------------------------ XML text
def _p(name: str) -> str:
    return f"<property>{name}</property>"


def _v(x) -> str:
    return f"<value>{x}</value>"


def _el(tag: str, *children: str) -> str:
    return f"<{tag}>{' '.join(children)}</{tag}>"


def _fn(name: str, meaning: str, body: str, output=None, unit: str = "1", ind: str = "    ") -> str:
    """An ``<fcs_function>`` declared with its unit and meaning (docs/properties.md), writing ``output`` (str or list)."""
    outs = [output] if isinstance(output, str) else list(output or ())
    out = "".join(f"\n{ind} <output>{o}</output>" for o in outs)
    return (f'{ind}<fcs_function name="{name}" unit="{unit}" meaning="{escape(meaning, {chr(34): "&quot;"})}">\n'
            f"{ind} <function>{body}</function>{out}\n{ind}</fcs_function>")


def _decl(name: str, value, unit: str, meaning: str, bounds=None) -> str:
    b = f' min="{bounds[0]}" max="{bounds[1]}"' if bounds else ""
    return f'  <property value="{value}" unit="{unit}"{b} meaning="{escape(meaning)}">{name}</property>'


#: the aerodynamics' time scale cbar/(2V), s (read by the hook and the system)
TIME_SCALE = "aero/unsteady/time-scale-sec"
#: the step's copy of the time scale (a plain property: read twice a channel)
TIME_SCALE_COPY = "systems/unsteady/time-scale-sec"


#: the two slots of the stored target and rate: the step of slot ``a`` writes ``u-a``, ``g-a`` and reads the
#: last frame's ``u-b``, ``g-b`` as its stored values, and the other way round (systems/unsteady/parity)
SLOTS = ("a", "b")


def _target_copy(ch: str, slot: str) -> str:
    """Slot ``slot``'s copy of channel ``ch``'s target (a plain property: read eight times a step)."""
    return f"systems/unsteady/{ch}/u-{slot}"


def _rate_slot(ch: str, slot: str) -> str:
    """Slot ``slot``'s rate of channel ``ch`` (the component that computes it)."""
    return f"systems/unsteady/{ch}/g-{slot}"


def _rate(ch: NativeChannel, d: str | None, T: str = TIME_SCALE) -> str:
    """The rate ``1/(tau T) + (k2 d + k3 d^2)/T`` of eq. 5 in physical time, 1/s (``d = None``: linear part).

    ``T`` names the time scale to read: the aerodynamics' own, or the step's copy of it.
    """
    a = f"aero/unsteady/{ch.name}"
    lin = _el("quotient", _v(1), _el("product", _p(f"{a}/tau"), _p(T)))
    if d is None or not (ch.k2 or ch.k3):
        return lin
    if ch.k2 and ch.k3:                     # (k2 + k3 d) d / T
        gain = _el("sum", _p(f"{a}/k2"), _el("product", _p(f"{a}/k3"), d))
    elif ch.k2:
        gain = _p(f"{a}/k2")
    else:
        gain = _el("product", _p(f"{a}/k3"), d)
    return _el("sum", lin, _el("quotient", _el("product", gain, d), _p(T)))


def _neg(name: str) -> str:
    """``-name``: JSBSim reads the property negated (exactly ``-x``, one operation less than ``(-1) x``)."""
    return f"<property>-{name}</property>"


def _distributor(name: str, meaning: str, pairs, ind: str = "    ") -> str:
    """A ``<distributor>`` that sets every ``(target, value)`` of ``pairs`` (value: a property or a number).

    One component for all the copies of a frame: it writes only its targets (an ``<fcs_function>`` also
    writes its own node), and its entries cost a read and a write each.  Its own property (``name``,
    declared by ``unit`` and ``meaning``) stays 0.
    """
    rows = "".join(f"\n{ind}   <property value=\"{v}\">{t}</property>" for t, v in pairs)
    return (f'{ind}<distributor name="{name}" type="inclusive" unit="1" meaning="{_attr(meaning)}">\n'
            f"{ind} <case>{rows}\n{ind} </case>\n{ind}</distributor>")


def _attr(text: str) -> str:
    """``text`` escaped for an XML attribute."""
    return escape(text, {chr(34): "&quot;"})


def _integrate(ch: NativeChannel, dyn_decl, slot: str, other: str) -> str:
    """The components of one channel's step (frame ``m``: completes ``m - 1``, predicts ``m``).

    Five components, each one value of the step (the rate, ``h``, ``E``, the corrected and the predicted
    state; ``h`` written out in ``E`` and ``phi`` instead costs more reads than its component saves); the
    corrected state and the prediction are components named after the properties they set
    (``systems/unsteady/<ch>/x``, ``aero/unsteady/<ch>-dyn``), so that each is written once; they carry
    the declarations of those properties (``dyn_decl``: unit, meaning of the state) and say what they
    compute in a comment.  The target and rate of the frame are slot ``slot``'s, the stored ones (of the
    frame before) slot ``other``'s: the two steps alternate (:func:`native_system`), so nothing is copied
    to the next frame.
    """
    c = ch.name
    a = f"aero/unsteady/{c}"
    s = f"systems/unsteady/{c}"
    u, x, u0, dyn = _target_copy(c, slot), state_property(c), _target_copy(c, other), f"{a}-dyn"
    g, g0 = _rate_slot(c, slot), _rate_slot(c, other)
    dtp = "systems/unsteady/dt-prev"
    d = _el("difference", _p(u), _p(dyn))           # D at t_{m-1}: the target less the state the airframe saw
    phi = _el("quotient", _el("difference", _v(1), _p(f"{s}/e")), _p(f"{s}/h"))
    return "\n".join([
        _fn(g, f"slot {slot}: rate of eq. 5 at the end of the last frame, 1/s: 1/(tau T) + (k2 D + k3 D^2)/T with "
               f"D = target - the state the last frame's aerodynamics used", _rate(ch, d, TIME_SCALE_COPY),
            unit="1/s"),
        _fn(f"{s}/h", "step of the last frame in time constants: the rate at the mean of its end values times dt",
            _el("product", _v(0.5), _el("sum", _p(g0), _p(g)), _p(dtp))),
        _fn(f"{s}/e", "E = exp(-h)", _el("exp", _neg(f"{s}/h"))),
        "    <!-- the state at the end of the last frame (the hook's advance): u + (x - u0) E - (u - u0) phi, "
        "phi = (1 - E)/h -->",
        _fn(x, _x_meaning(c),
            _el("sum", _p(u), _el("product", _el("difference", _p(x), _p(u0)), _p(f"{s}/e")),
                _el("product", _el("difference", _p(u0), _p(u)), phi))),
        f"    <!-- the state predicted for the end of this frame (the hook's predict): 2u - u0 + (x - u) E - "
        f"(u - u0) phi, the {dyn} this frame's aerodynamics read -->",
        _fn(dyn, dyn_decl[1],
            _el("sum", _el("product", _v(2), _p(u)), _neg(u0),
                _el("product", _el("difference", _p(x), _p(u)), _p(f"{s}/e")),
                _el("product", _el("difference", _p(u0), _p(u)), phi)), unit=dyn_decl[0]),
    ])


def _x_meaning(ch: str) -> str:
    """The declared meaning of the native corrected state of channel ``ch``."""
    return f"native back end, channel {ch}: the state C_dyn at the end of the last frame"


def _reset(ch: NativeChannel) -> str:
    """Steady start of one channel's rate: the stored rate at 1/(tau T) (as :meth:`~pyjsb_highalpha.physics.unsteady.UnsteadyAero.start`)."""
    s = f"systems/unsteady/{ch.name}"
    return _fn(f"{s}/start-rate", "steady start: the stored rate 1/(tau T)", _rate(ch, None),
               output=_rate_slot(ch.name, SLOTS[1]), unit="1/s")


def native_system(aircraft: str, channels, *, source: str, declarations) -> str:
    """The text of ``aircraft/<aircraft>/Systems/unsteady-native.xml``.

    Parameters
    ----------
    aircraft : str
        Aircraft name (for the header).
    channels : sequence of NativeChannel
        The channels to integrate (:func:`channels_of` of the aircraft's aerodynamics).
    source : str
        The converter script that writes the file, relative to the JSBSim root (named in the header).
    declarations : mapping of str to tuple
        The design's declarations of the properties both back ends write (``aero/unsteady/hook-active``
        and every channel's ``aero/unsteady/<ch>-dyn``): name -> ``(unit, meaning[, (min, max)])``.  The
        system declares them (it creates them when it loads, before the aerodynamics).

    Returns
    -------
    str
        The system's XML.

    Raises
    ------
    DataError
        A state or ``hook-active`` missing from ``declarations``.

    Notes
    -----
    Frame cost (``docs/backends.md``): with the back end off, four channel tests and nothing else; on, a
    distributor that sets the switches, then one of two alternating steps (slots ``a`` and ``b``, by
    ``systems/unsteady/parity``): a distributor that copies the inputs (targets into the step's slot, the
    time scale), five components per channel, and a distributor that stores ``dt``, flips the parity and
    clears the step's flag (so that setting ``systems/unsteady/backend-native`` to 0 stops the system at
    once).  The stored target and rate of a step are the other slot's, written by the last frame's step:
    nothing is copied to the next frame.
    """
    need = ["aero/unsteady/hook-active", *(f"aero/unsteady/{c.name}-dyn" for c in channels)]
    missing = [n for n in need if n not in declarations]
    if missing:
        raise DataError(f"{source}: no declaration (unit, meaning) of {', '.join(missing)} in the design")
    names = ", ".join(c.name for c in channels)
    N, INIT, DT = BACKEND_NATIVE, "systems/unsteady/initialized", "simulation/dt"
    RESET, DTP, PARITY = "systems/unsteady/reset-now", "systems/unsteady/dt-prev", "systems/unsteady/parity"
    A, B = SLOTS
    STEP = {k: f"systems/unsteady/step-{k}" for k in SLOTS}
    decls = ["  <!-- written by both back ends (the Python hook and this system): declared here, where JSBSim creates "
             "them -->"]
    for n in need:
        d = declarations[n]
        decls.append(_decl(n, 0, d[0], d[1], d[2] if len(d) > 2 else None))
    decls += [
        "  <!-- the native back end -->",
        _decl(N, 0, "1", "1: this system integrates the Goman-Khrabrov states (native back end) and the Python "
                         "unsteady hook is not run; 0: it does nothing", (0, 1)),
        _decl(INIT, 0, "1", "1 once the native back end flew a frame with dt > 0 (its states started at their "
                            "targets)"),
        _decl(DTP, 0, "s", "dt of the last frame the native back end integrated"),
        _decl(TIME_SCALE_COPY, 0, "s", f"native back end: {TIME_SCALE} of the last frame's end, copied at the "
                                       f"start of the step"),
        _decl(PARITY, 0, "1", f"native back end: which step runs in the next integrating frame, 0 slot {A}, 1 slot "
                              f"{B} (the two alternate, each reading the other's target and rate as the stored ones)",
              (0, 1)),
        _decl(RESET, 0, "1", "1 while the native back end runs and has not flown a frame with dt > 0: every state "
                             "is set to its target (steady start); set by the switches, cleared by the start",
              (0, 1)),
        *[_decl(STEP[k], 0, "1", f"1 while the native back end runs, has started, dt > 0 and the parity is slot "
                                 f"{k}'s: slot {k}'s step integrates the channels (dt = 0, run_ic and trim, holds the "
                                 f"states); set by the switches, cleared at the end of the step", (0, 1))
          for k in SLOTS],
    ]
    for c in channels:
        decls.append(_decl(state_property(c.name), 0, "1", _x_meaning(c.name)))
        decls += [_decl(_target_copy(c.name, k), 0, "1", f"native back end, channel {c.name}: the target of the "
                                                         f"last frame's end, copied at the start of slot {k}'s step "
                                                         f"(the stored target of the other slot's)")
                  for k in SLOTS]
    cond = f"        {INIT} ne 0\n        {DT} gt 0\n"
    switches = (f'    <distributor name="systems/unsteady/switches" type="inclusive" unit="1" meaning="'
                + _attr(f"sets {RESET} before the first frame with dt > 0, after it while dt > 0 the flag of the "
                        f"step of the parity's slot (each flag is cleared by the channel it runs); its own property "
                        f"is not written") + '">\n'
                f"     <case>\n      <test>{INIT} eq 0</test>\n      <property value=\"1\">{RESET}</property>\n"
                f"     </case>\n"
                f"     <case>\n      <test logic=\"AND\">\n{cond}        {PARITY} eq 0\n      </test>\n"
                f"      <property value=\"1\">{STEP[A]}</property>\n     </case>\n"
                f"     <case>\n      <test logic=\"AND\">\n{cond}        {PARITY} ne 0\n      </test>\n"
                f"      <property value=\"1\">{STEP[B]}</property>\n     </case>\n    </distributor>")
    start_copies = [("aero/unsteady/hook-active", 1)]
    for c in channels:
        u = f"aero/unsteady/{c.name}/target"
        start_copies += [(f"aero/unsteady/{c.name}-dyn", u), (state_property(c.name), u), (_target_copy(c.name, B), u)]
    start_copies += [(DTP, DT), (PARITY, 0), (RESET, 0)]
    body = [
        "  <!-- the switches: evaluated only while the back end is on (with it off the system costs four channel "
        "tests);\n       the start and the steps clear their own flag, so that setting the back end to 0 stops "
        "the system -->",
        f'  <channel name="unsteady-native switches" execute="{N}">',
        switches,
        "  </channel>",
        f'  <channel name="unsteady-native start" execute="{RESET}">',
        *[_reset(c) for c in channels],
        _fn("systems/unsteady/started", "1 from the first frame with dt > 0 (then the channels integrate)",
            _el("gt", _p(DT), _v(0)), output=INIT),
        _distributor("systems/unsteady/start", f"steady start: the unsteady increments switched on (as by the Python "
                                               f"hook's bind), every state and its prediction at the target, the "
                                               f"stored target and rate (slot {B}'s) and dt of the starting frame "
                                               f"stored, slot {A}'s step next; clears the start flag", start_copies),
        "  </channel>",
    ]
    for k, o in ((A, B), (B, A)):
        snapshot = [(_target_copy(c.name, k), f"aero/unsteady/{c.name}/target") for c in channels]
        snapshot.append((TIME_SCALE_COPY, TIME_SCALE))
        body += [
            f"  <!-- slot {k}'s step: this frame's target and rate in slot {k}, the stored ones read from slot {o} -->",
            f'  <channel name="unsteady-native step {k}" execute="{STEP[k]}">',
            _distributor(f"systems/unsteady/inputs-{k}", f"the targets (into slot {k}) and the time scale of the last "
                                                         f"frame's end copied into plain properties (each is read "
                                                         f"several times a step; a function's property is read "
                                                         f"through its binding)", snapshot),
            *[_integrate(c, declarations[f"aero/unsteady/{c.name}-dyn"], k, o) for c in channels],
            _distributor(f"systems/unsteady/end-{k}", f"dt of this frame stored for the next, slot {o}'s step next; "
                                                      f"clears the step flag",
                         [(DTP, DT), (PARITY, 1 if k == A else 0), (STEP[k], 0)]),
            "  </channel>",
        ]
    head = f"""<?xml version="1.0"?>
<!--
  GENERATED by {source} (pyjsb-highalpha convert); do not edit: change the
  aerodynamics' design source and run the converters again.

  Native back end of the Goman-Khrabrov unsteady aerodynamics of {aircraft}: the
  states aero/unsteady/<ch>-dyn of the channels {names}
  integrated inside JSBSim with the scheme of the Python hook
  (pyjsb_highalpha.physics.unsteady.UnsteadyAero; pyjsb_highalpha.fdm.native;
  docs/backends.md).  Every aerodynamic input (targets, tau(alpha), k2, k3, the
  time scale) is read from the aerodynamics' own functions: no number of the
  model is repeated here.  Runs only while {N} = 1.
-->
<system name="{SYSTEM_FILE}">
 <fileheader>
  <author>pyjsb-highalpha developers</author>
  <license licenseName="MIT" licenseURL="https://opensource.org/licenses/MIT"/>
  <description>{aircraft}: native back end of the Goman-Khrabrov states (eq. 5, exponential integrator, second-order predicted coupling), selected by {N}</description>
  <reference refID="TsAGI 2001" author="M. G. Goman, A. V. Khramtsovsky, N. B. Shapiro" title="Aerodynamics Modeling and Dynamics Simulation at High Angles of Attack" date="2001"/>
 </fileheader>
"""
    return head + "\n".join(decls) + "\n\n" + "\n".join(body) + "\n</system>\n"


def render_for(root, aircraft: str, source: str, design: str) -> dict[str, bytes]:
    """The converter output of an aircraft's native back end: ``{relative path: bytes}``.

    Parameters
    ----------
    root : path-like
        The JSBSim root.
    aircraft : str
        Aircraft folder name; its aerodynamics are ``aircraft/<name>/<name>-aero.xml``.
    source : str
        The converter script, relative to the root.
    design : str
        The file beside the converter (in ``aircraft/<name>/``) whose ``STATE_DECLARATIONS`` declare
        the states (as for :func:`native_system`).

    Returns
    -------
    dict of str to bytes
    """
    from pyjsb_highalpha.fdm.convert import load_module

    declarations = load_module(Path(root) / "aircraft" / aircraft / design,
                               f"_pyjsb_native_design_{aircraft}").STATE_DECLARATIONS
    aero = Path(root) / "aircraft" / aircraft / f"{aircraft}-aero.xml"
    rel = f"aircraft/{aircraft}/Systems/{SYSTEM_FILE}.xml"
    return {rel: native_system(aircraft, channels_of(aero), source=source, declarations=declarations).encode("utf-8")}
