"""What the Python side needs to know about an aircraft, read from the aircraft's own files.

:class:`AircraftSpec` gathers, for one aircraft of a JSBSim root,

* the actuated surfaces with their pilot command, position, aerodynamic
  override input, position and rate limits and actuator lag;
* the leading-edge-flap schedule (when the aircraft has one);
* the reference lengths of ``<metrics>`` (S, b, cbar);
* the default centre of gravity, the chute attachment point and the mass CG;
* the extra properties every run records.

Which property plays which role is said by the aircraft's small parameter file
``aircraft/<name>/highalpha.xml``; the numbers themselves are read from the
``<property value="...">`` declarations of the files JSBSim loads for that
aircraft (its own ``Systems/`` and the shared ``systems/``) and from its
``<metrics>`` and ``<mass_balance>``, so the XML stays the one source of truth.
No Python module outside this package names an aircraft's number.

>>> from pyjsb_highalpha.aircraft import AircraftSpec
>>> spec = AircraftSpec.load("f16ha")
>>> spec.surfaces["elevator"].max_deg
25.0
"""
from __future__ import annotations

import functools
import math
from dataclasses import dataclass, field
from pathlib import Path

from lxml import etree

from pyjsb_highalpha.core import paths
from pyjsb_highalpha.core.errors import InputError, ModelLoadError
from pyjsb_highalpha.fdm.declarations import Declarations

__all__ = ["AircraftSpec", "Surface", "FlapSchedule", "ChuteAttachment", "clear_cache"]

#: name of the aircraft-side parameter file, beside ``<name>.xml``
SPEC_FILE = "highalpha.xml"

_IN_TO_FT = 1.0 / 12.0
_UNITS_FT = {"FT": 1.0, "IN": 1.0 / 12.0, "M": 1.0 / 0.3048}
_UNITS_FT2 = {"FT2": 1.0, "M2": 1.0 / 0.3048 ** 2}


@dataclass(frozen=True)
class Surface:
    """One actuated control surface.

    Attributes
    ----------
    name : str
        Role name (``"elevator"``, ``"aileron"``, ``"rudder"``, ``"lef"``, ...).
    position : str
        Property of the actuator output the aerodynamics read, deg.
    override : str
        Property of the surface position used when ``aero/surface-override`` is 1, deg.
    min_deg, max_deg : float
        Position limits, deg.
    rate_deg_s : float
        Rate limit, deg/s.
    tau_s : float
        First-order actuator lag, s.
    command : str or None
        Pilot command property, -1..1 (``None`` for a scheduled surface).
    """

    name: str
    position: str
    override: str
    min_deg: float
    max_deg: float
    rate_deg_s: float
    tau_s: float
    command: str | None = None

    @property
    def travel_deg(self) -> float:
        """Largest deflection magnitude, deg (normalises the position to -1..1 for FlightGear)."""
        return max(abs(self.min_deg), abs(self.max_deg))

    def check(self, value_deg: float, where: str = "") -> float:
        """Return ``value_deg`` if within the limits, else raise a one-line :class:`InputError`.

        Parameters
        ----------
        value_deg : float
            Deflection, deg.
        where : str
            Where the value came from, for the message.

        Returns
        -------
        float
            The value.
        """
        pre = f"{where}: " if where else ""
        if not math.isfinite(value_deg):
            raise InputError(f"{pre}{self.name} = {value_deg} deg is not a finite number")
        if not (self.min_deg <= value_deg <= self.max_deg):
            raise InputError(f"{pre}{self.name} = {value_deg:g} deg is outside its limits "
                             f"[{self.min_deg:g}, {self.max_deg:g}] deg")
        return float(value_deg)


@dataclass(frozen=True)
class FlapSchedule:
    """A flap scheduled on alpha and qbar/ps.

    ``delta = clip(k_alpha * clip(alpha, alpha_min, alpha_max) + k_qbar_ps * qbar/ps + bias, min, max)``.

    Attributes
    ----------
    k_alpha : float
        deg per deg of alpha.
    k_qbar_ps : float
        deg per unit qbar/ps.
    bias_deg : float
        deg.
    alpha_min_deg, alpha_max_deg : float
        Range of the scheduling alpha, deg.
    min_deg, max_deg : float
        Flap limits, deg.
    """

    k_alpha: float
    k_qbar_ps: float
    bias_deg: float
    alpha_min_deg: float
    alpha_max_deg: float
    min_deg: float
    max_deg: float

    def __call__(self, alpha_deg, qbar_psf=0.0, ps_psf=1.0):
        """Flap deflection, deg, at ``alpha_deg`` and ``qbar_psf / ps_psf`` (arrays broadcast).

        Parameters
        ----------
        alpha_deg : float or array_like
            Angle of attack, deg.
        qbar_psf, ps_psf : float or array_like
            Dynamic and static pressure, lbf/ft^2 (only their ratio matters).

        Returns
        -------
        float or numpy.ndarray
            Deflection, deg.
        """
        if isinstance(alpha_deg, float) and isinstance(qbar_psf, float) and isinstance(ps_psf, float):
            # scalar fast path (AircraftModel.f calls this per evaluation; np.clip on scalars costs ~30 us)
            a = min(max(alpha_deg, self.alpha_min_deg), self.alpha_max_deg)
            d = self.k_alpha * a + self.k_qbar_ps * (qbar_psf / ps_psf) + self.bias_deg
            return float(min(max(d, self.min_deg), self.max_deg))
        import numpy as np

        a = np.clip(alpha_deg, self.alpha_min_deg, self.alpha_max_deg)
        d = self.k_alpha * a + self.k_qbar_ps * np.divide(qbar_psf, ps_psf) + self.bias_deg
        out = np.clip(d, self.min_deg, self.max_deg)
        return float(out) if np.ndim(out) == 0 else out


@dataclass(frozen=True)
class ChuteAttachment:
    """Anti-spin chute attachment.

    Attributes
    ----------
    location_in : tuple of float
        Structural x (aft), y (right), z (up), in.
    cg_in : tuple of float
        JSBSim's mass CG, structural, in.
    xcg_ref : float
        cg (fraction of cbar) at which the effective cg is the mass CG.
    """

    location_in: tuple
    cg_in: tuple
    xcg_ref: float

    def arm_ft(self):
        """Attachment point from the mass CG in body axes (x forward, y right, z down), ft.

        Returns
        -------
        numpy.ndarray, shape (3,)
        """
        import numpy as np

        d = np.asarray(self.location_in, float) - np.asarray(self.cg_in, float)
        return np.array([-d[0], d[1], -d[2]]) * _IN_TO_FT


@dataclass(frozen=True)
class AircraftSpec:
    """An aircraft as the Python side sees it (read by :meth:`AircraftSpec.load`).

    Attributes
    ----------
    name : str
        Aircraft name (``aircraft/<name>/<name>.xml``).
    path : pathlib.Path
        The aircraft's top-level XML file.
    wing_area_ft2, span_ft, chord_ft : float
        Reference area S, span b and mean aerodynamic chord cbar of ``<metrics>``.
    surfaces : dict of str to Surface
        Actuated surfaces by role name, in the parameter file's order.
    flap_schedule : FlapSchedule or None
        Schedule of the scheduled surface (``lef``), if any.
    scheduled_surface : str or None
        Name of the surface that follows :attr:`flap_schedule`.
    cg_property : str or None
        Per-run cg property (fraction of cbar).
    default_xcg : float or None
        Its value in the aircraft XML.
    throttle : str or None
        Throttle command property, 0..1.
    thrust : str or None
        Engine thrust property, lbf.
    chute : ChuteAttachment or None
        Chute attachment, if the aircraft carries one.
    record : tuple of str
        Extra properties every run records when present.
    data_alpha_deg, data_beta_deg : tuple of float or None
        Alpha and beta range covered by the source data, deg (``<data_range>``).
    values : dict of str to float
        The initial value of every ``<property>`` the aircraft's files declare (read by
        :mod:`pyjsb_highalpha.fdm.declarations`: the first declaration of a name wins, as in JSBSim).
    """

    name: str
    path: Path
    wing_area_ft2: float
    span_ft: float
    chord_ft: float
    surfaces: dict = field(default_factory=dict)
    flap_schedule: FlapSchedule | None = None
    scheduled_surface: str | None = None
    cg_property: str | None = None
    default_xcg: float | None = None
    throttle: str | None = None
    thrust: str | None = None
    chute: ChuteAttachment | None = None
    record: tuple = ()
    data_alpha_deg: tuple | None = None
    data_beta_deg: tuple | None = None
    values: dict = field(default_factory=dict, repr=False)

    @classmethod
    def load(cls, aircraft: str, root=None) -> "AircraftSpec":
        """Read the spec of ``aircraft`` under ``root`` (cached per file set).

        Parameters
        ----------
        aircraft : str
            Aircraft name.
        root : path-like, optional
            JSBSim root (default :data:`pyjsb_highalpha.ROOT`).

        Returns
        -------
        AircraftSpec

        Raises
        ------
        UnknownAircraftError
            No ``aircraft/<name>/<name>.xml`` under ``root``.
        ModelLoadError
            Malformed XML, or a role naming a property the aircraft does not declare.
        """
        path = paths.find_aircraft(aircraft, paths.resolve_root(root))
        return _load(str(path), str(paths.resolve_root(root)), _mtimes(path))

    def surface(self, name: str) -> Surface:
        """The surface called ``name``, or a one-line :class:`InputError` listing the known ones.

        Parameters
        ----------
        name : str
            Role name.

        Returns
        -------
        Surface
        """
        try:
            return self.surfaces[name]
        except KeyError:
            raise InputError(f"aircraft {self.name!r} has no surface {name!r} "
                             f"(surfaces: {', '.join(self.surfaces)})") from None

    @property
    def commanded_surfaces(self) -> dict:
        """Surfaces with a pilot command, by name."""
        return {k: s for k, s in self.surfaces.items() if s.command}


def _mtimes(path: Path) -> float:
    d = path.parent
    return max((p.stat().st_mtime for p in d.rglob("*.xml")), default=0.0)


def clear_cache() -> None:
    """Forget every spec read so far (tests that edit aircraft files call it)."""
    _load.cache_clear()


def _parse(path: Path):
    try:
        return etree.parse(str(path)).getroot()
    except (OSError, etree.XMLSyntaxError) as exc:
        raise ModelLoadError(f"{path}: {' '.join(str(exc).split())}") from None


def _length(el, tag, table, what, path) -> float:
    node = el.find(tag) if el is not None else None
    if node is None or not (node.text or "").strip():
        raise ModelLoadError(f"{path}: <metrics> has no <{tag}> ({what})")
    unit = (node.get("unit") or next(iter(table))).upper()
    if unit not in table:
        raise ModelLoadError(f"{path}: <{tag} unit={unit!r}>: unit not understood")
    return float(node.text) * table[unit]


@functools.lru_cache(maxsize=32)
def _load(path_s: str, root_s: str, _stamp: float) -> AircraftSpec:
    path, root = Path(path_s), Path(root_s)
    acdir = path.parent
    top = _parse(path)
    # the values the aircraft's files declare, read as JSBSim does (pyjsb_highalpha.fdm.declarations)
    values: dict[str, float] = Declarations.for_aircraft(path.stem, root).initial_values
    metrics = top.find("metrics")
    S = _length(metrics, "wingarea", _UNITS_FT2, "reference area", path)
    b = _length(metrics, "wingspan", _UNITS_FT, "span", path)
    c = _length(metrics, "chord", _UNITS_FT, "mean aerodynamic chord", path)
    cg_in = (0.0, 0.0, 0.0)
    loc = top.find("mass_balance/location[@name='CG']")
    if loc is not None:
        unit = (loc.get("unit") or "IN").upper()
        k = 12.0 * _UNITS_FT.get(unit, 1.0 / 12.0)
        cg_in = tuple(float(loc.findtext(a, "0")) * k for a in "xyz")

    spec_path = acdir / SPEC_FILE
    roles = _parse(spec_path) if spec_path.is_file() else None

    def val(prop, what):
        if prop not in values:
            raise ModelLoadError(f"{spec_path}: {what} names property {prop!r}, which no file of aircraft "
                                 f"{path.stem!r} declares with a value")
        return values[prop]

    surfaces, schedule, scheduled = {}, None, None
    cg_prop = default_xcg = throttle = thrust = None
    chute = None
    record: list[str] = []
    data_alpha = data_beta = None
    if roles is not None:
        for s in roles.iter("surface"):
            n = s.get("name")
            lim = {k: val(s.get(k), f"surface {n} {k}") for k in ("min", "max", "rate", "tau")}
            surfaces[n] = Surface(n, s.get("position"), s.get("override"), lim["min"], lim["max"], lim["rate"],
                                  lim["tau"], s.get("command"))
            sch = s.find("schedule")
            if sch is not None:
                g = {k: val(sch.get(k), f"surface {n} schedule {k}")
                     for k in ("k-alpha", "k-qbar-ps", "bias", "alpha-min", "alpha-max")}
                schedule = FlapSchedule(g["k-alpha"], g["k-qbar-ps"], g["bias"], g["alpha-min"], g["alpha-max"],
                                        lim["min"], lim["max"])
                scheduled = n
        cg = roles.find("cg")
        if cg is not None:
            cg_prop = cg.get("property")
            default_xcg = val(cg_prop, "cg")
        th = roles.find("throttle")
        if th is not None:
            throttle, thrust = th.get("command"), th.get("thrust")
        ch = roles.find("chute")
        if ch is not None:
            chute = ChuteAttachment(tuple(val(ch.get(f"attach-{a}"), f"chute attach-{a}") for a in "xyz"),
                                    cg_in, val(ch.get("xcg-ref"), "chute xcg-ref"))
        record = [(r.text or "").strip() for r in roles.iter("record") if (r.text or "").strip()]
        dr = roles.find("data_range")
        if dr is not None:
            try:
                data_alpha = (float(dr.get("alpha-min")), float(dr.get("alpha-max")))
                data_beta = (float(dr.get("beta-min")), float(dr.get("beta-max")))
            except (TypeError, ValueError):
                raise ModelLoadError(f"{spec_path}: <data_range> needs numeric alpha-min, alpha-max, beta-min, "
                                     f"beta-max") from None
    return AircraftSpec(name=path.stem, path=path, wing_area_ft2=S, span_ft=b, chord_ft=c, surfaces=surfaces,
                        flap_schedule=schedule, scheduled_surface=scheduled, cg_property=cg_prop,
                        default_xcg=default_xcg, throttle=throttle, thrust=thrust, chute=chute,
                        record=tuple(record), data_alpha_deg=data_alpha, data_beta_deg=data_beta, values=values)
