"""The single registry of JSBSim properties this package reads or writes.

Every property the Python side touches is declared once with :func:`declare`
(name, unit, meaning, optional bounds).  Modules declare their own properties
at import time; declaring a name twice with a different unit or meaning is an
error, so the registry stays the one source of truth.  :func:`bind` resolves
declared properties on a loaded model and raises
:class:`~pyjsb_highalpha.core.errors.UnknownPropertyError` if any is missing, so a
typo fails loudly instead of silently creating a property.

Hot code (the per-frame hooks) keeps the :class:`jsbsim.FGPropertyNode`
objects returned by :func:`bind` and calls ``get_double_value`` /
``set_double_value`` on them; it never builds property strings per frame.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Iterable

from pyjsb_highalpha.core.errors import UnknownPropertyError

__all__ = ["Prop", "declare", "reset_registry", "get", "registry", "bind", "node", "check_bounds", "CORE"]


@dataclass(frozen=True)
class Prop:
    """A declared JSBSim property.

    Attributes
    ----------
    name : str
        JSBSim property path, e.g. ``"aero/alpha-deg"``.
    unit : str
        Physical unit (``"deg"``, ``"rad/s"``, ``"ft/s"``, ``"1"`` for none).
    meaning : str
        One-line description.
    bounds : tuple of float or None
        Valid range ``(lo, hi)`` for user-set values and divergence checks.
    owner : str
        Module that declared it.
    """

    name: str
    unit: str
    meaning: str
    bounds: tuple[float, float] | None = None
    owner: str = ""

    def __str__(self):
        return self.name


_REGISTRY: dict[str, Prop] = {}


def declare(name: str, unit: str, meaning: str, bounds=None, owner: str = "") -> Prop:
    """Declare a property once and return its :class:`Prop`.

    Parameters
    ----------
    name : str
        JSBSim property path.
    unit : str
        Physical unit (``"1"`` for none).
    meaning : str
        One-line description.
    bounds : (float, float), optional
        Valid range of user-set values.
    owner : str
        Declaring module or system.

    Returns
    -------
    Prop
        The registered property (the existing one when re-declared identically).

    Raises
    ------
    ValueError
        ``name`` already declared with another unit, meaning or bounds.
    """
    b = tuple(bounds) if bounds is not None else None
    if name in _REGISTRY:
        old = _REGISTRY[name]
        for what, a, c in (("unit", old.unit, unit), ("meaning", old.meaning, meaning), ("bounds", old.bounds, b)):
            if a != c:
                raise ValueError(f"property {name!r} declared twice with different {what}: {a!r} "
                                 f"({old.owner or 'unknown'}) and {c!r} ({owner or 'unknown'})")
        return old
    p = Prop(name, unit, meaning, b, owner)
    _REGISTRY[name] = p
    return p


def reset_registry(keep_core: bool = True) -> None:
    """Forget the declared properties (tests): all of them, or all but the standard JSBSim ones.

    Parameters
    ----------
    keep_core : bool
        Keep the properties of :class:`CORE` (owner ``"jsbsim"``).

    Notes
    -----
    Modules declare their properties on import; after a full reset, re-import
    (``importlib.reload``) the modules whose declarations a test needs.
    """
    for k in [k for k, p in _REGISTRY.items() if not (keep_core and p.owner == "jsbsim")]:
        del _REGISTRY[k]


def get(name: str) -> Prop:
    """The declared :class:`Prop` of ``name`` (``KeyError`` with a hint if undeclared).

    Parameters
    ----------
    name : str
        Property path.

    Returns
    -------
    Prop
    """
    try:
        return _REGISTRY[name]
    except KeyError:
        raise KeyError(f"property {name!r} is not declared in pyjsb_highalpha.core.properties") from None


def registry() -> dict[str, Prop]:
    """A copy of the whole registry.

    Returns
    -------
    dict of str to Prop
    """
    return dict(_REGISTRY)


def node(fdm, prop, *, who: str = ""):
    """Resolve one declared property to its node on ``fdm``; fail loudly if absent.

    Parameters
    ----------
    fdm : jsbsim.FGFDMExec
        A loaded model.
    prop : Prop or str
        A declared property.
    who : str
        Who needs it, for the message.

    Returns
    -------
    jsbsim.FGPropertyNode

    Raises
    ------
    UnknownPropertyError
        The model does not have it (a typo would otherwise create it).
    KeyError
        ``prop`` was never declared.
    """
    name = str(prop)
    if name not in _REGISTRY:
        raise KeyError(f"property {name!r} is not declared in pyjsb_highalpha.core.properties")
    pm = fdm.get_property_manager()
    n = pm.get_node(name, False) if pm.hasNode(name) else None
    if n is None:
        src = f" (needed by {who})" if who else ""
        raise UnknownPropertyError(f"property {name!r}{src} does not exist in the loaded model {fdm.get_model_name()!r}")
    return n


def bind(fdm, props: Iterable, *, who: str = "") -> list:
    """Resolve several declared properties; report every missing one at once.

    Parameters
    ----------
    fdm : jsbsim.FGFDMExec
        A loaded model.
    props : iterable of Prop or str
        Declared properties.
    who : str
        Who needs them, for the message.

    Returns
    -------
    list of jsbsim.FGPropertyNode
        In the order of ``props``.

    Raises
    ------
    UnknownPropertyError
        Naming every property the model lacks.
    """
    nodes, missing = [], []
    pm = fdm.get_property_manager()
    for p in props:
        name = str(p)
        if name not in _REGISTRY:
            raise KeyError(f"property {name!r} is not declared in pyjsb_highalpha.core.properties")
        n = pm.get_node(name, False) if pm.hasNode(name) else None
        if n is None:
            missing.append(name)
        nodes.append(n)
    if missing:
        src = f" needed by {who}" if who else ""
        raise UnknownPropertyError(
            f"properties{src} missing from model {fdm.get_model_name()!r}: {', '.join(missing)}")
    return nodes


def check_bounds(name: str, value: float) -> None:
    """Raise :class:`~pyjsb_highalpha.core.errors.InputError` if ``value`` is outside the declared bounds.

    Parameters
    ----------
    name : str
        Property path.
    value : float
        Value, in the property's unit.
    """
    import math

    from pyjsb_highalpha.core.errors import InputError

    p = _REGISTRY.get(name)
    if not math.isfinite(value):
        raise InputError(f"{name} = {value}: not a finite number")
    if p is not None and p.bounds is not None:
        lo, hi = p.bounds
        if not (lo <= value <= hi):
            unit = "" if p.unit in ("1", "") else f" {p.unit}"
            if " " in p.unit:            # a phrase ("fraction of cbar"): said once, after the range
                raise InputError(f"{name} = {value:g} is outside its valid range [{lo:g}, {hi:g}] ({p.unit})")
            raise InputError(f"{name} = {value:g}{unit} is outside its valid range [{lo:g}, {hi:g}]{unit}")


def _core(name, unit, meaning, bounds=None):
    return declare(name, unit, meaning, bounds, owner="jsbsim")


class CORE:
    """Standard JSBSim properties used across the package (all read-only here)."""

    TIME = _core("simulation/sim-time-sec", "s", "simulation time")
    DT = _core("simulation/dt", "s", "integration time step")
    ALPHA_DEG = _core("aero/alpha-deg", "deg", "angle of attack")
    BETA_DEG = _core("aero/beta-deg", "deg", "sideslip angle")
    ALPHA_RAD = _core("aero/alpha-rad", "rad", "angle of attack")
    BETA_RAD = _core("aero/beta-rad", "rad", "sideslip angle")
    ALPHADOT = _core("aero/alphadot-rad_sec", "rad/s", "rate of change of angle of attack")
    QBAR = _core("aero/qbar-psf", "lbf/ft^2", "dynamic pressure")
    P = _core("velocities/p-rad_sec", "rad/s", "body roll rate")
    Q = _core("velocities/q-rad_sec", "rad/s", "body pitch rate")
    R = _core("velocities/r-rad_sec", "rad/s", "body yaw rate")
    U = _core("velocities/u-fps", "ft/s", "body x velocity (relative to ground)")
    V = _core("velocities/v-fps", "ft/s", "body y velocity")
    W = _core("velocities/w-fps", "ft/s", "body z velocity")
    U_AERO = _core("velocities/u-aero-fps", "ft/s", "body x airspeed component")
    V_AERO = _core("velocities/v-aero-fps", "ft/s", "body y airspeed component")
    W_AERO = _core("velocities/w-aero-fps", "ft/s", "body z airspeed component")
    VT = _core("velocities/vt-fps", "ft/s", "true airspeed", (0.0, 5000.0))
    MACH = _core("velocities/mach", "1", "Mach number")
    H = _core("position/h-sl-ft", "ft", "altitude above sea level", (-1000.0, 100000.0))
    H_AGL = _core("position/h-agl-ft", "ft", "altitude above ground")
    LAT = _core("position/lat-geod-deg", "deg", "geodetic latitude")
    LON = _core("position/long-gc-deg", "deg", "longitude")
    PHI = _core("attitude/phi-deg", "deg", "bank angle")
    THETA = _core("attitude/theta-deg", "deg", "pitch attitude")
    PSI = _core("attitude/psi-deg", "deg", "heading")
    NZ = _core("accelerations/n-pilot-z-norm", "g", "pilot-station normal load factor (positive down)")
    NX = _core("accelerations/n-pilot-x-norm", "g", "pilot-station longitudinal load factor")
    NY = _core("accelerations/n-pilot-y-norm", "g", "pilot-station lateral load factor")
    RHO = _core("atmosphere/rho-slugs_ft3", "slug/ft^3", "air density")
    MASS = _core("inertia/mass-slugs", "slug", "aircraft mass")
    WEIGHT = _core("inertia/weight-lbs", "lbf", "aircraft weight")
    SW = _core("metrics/Sw-sqft", "ft^2", "reference wing area")
    BW = _core("metrics/bw-ft", "ft", "reference span")
    CBAR = _core("metrics/cbarw-ft", "ft", "reference chord")
    FX_AERO = _core("forces/fbx-aero-lbs", "lbf", "aerodynamic force, body x")
    FY_AERO = _core("forces/fby-aero-lbs", "lbf", "aerodynamic force, body y")
    FZ_AERO = _core("forces/fbz-aero-lbs", "lbf", "aerodynamic force, body z")
    L_AERO = _core("moments/l-aero-lbsft", "lbf*ft", "aerodynamic rolling moment about the cg")
    M_AERO = _core("moments/m-aero-lbsft", "lbf*ft", "aerodynamic pitching moment about the cg")
    N_AERO = _core("moments/n-aero-lbsft", "lbf*ft", "aerodynamic yawing moment about the cg")
