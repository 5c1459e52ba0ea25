"""AircraftSpec (read with lxml from the aircraft's XML) agrees with the model JSBSim loads, and fails clearly.

Two independent readers of the same files: :class:`pyjsb_highalpha.aircraft.AircraftSpec`
parses ``aircraft/<name>/highalpha.xml`` and the ``<property value>``
declarations of the files the aircraft loads; JSBSim builds its property tree
from the same files.  Every number the Python side takes from the spec must be
the one JSBSim flies with.  Error cases use a temporary copy of the aircraft.
"""
from __future__ import annotations

import shutil
from pathlib import Path

import pytest

from pyjsb_highalpha.aircraft import AircraftSpec
from pyjsb_highalpha.aircraft.spec import SPEC_FILE, clear_cache
from pyjsb_highalpha.core.errors import InputError, ModelLoadError, UnknownAircraftError
from pyjsb_highalpha.core.paths import ROOT
from pyjsb_highalpha.fdm.loading import load_aircraft

TESTS = Path(__file__).parent


@pytest.fixture(scope="module")
def spec(root):
    return AircraftSpec.load("f16ha", root)


@pytest.fixture(scope="module")
def fdm(root):
    return load_aircraft("f16ha", root)          # loaded, run_ic not called


def test_every_declared_value_is_the_one_jsbsim_loaded(spec, fdm):
    pm = fdm.get_property_manager()
    present = {k: v for k, v in spec.values.items() if pm.hasNode(k)}
    assert len(present) >= 150 and len(present) >= 0.95 * len(spec.values)
    wrong = {k: (v, fdm[k]) for k, v in present.items() if fdm[k] != v}
    assert not wrong, wrong


def test_metrics_are_jsbsims(spec, fdm):
    assert spec.wing_area_ft2 == fdm["metrics/Sw-sqft"]
    assert spec.span_ft == fdm["metrics/bw-ft"]
    assert spec.chord_ft == fdm["metrics/cbarw-ft"]


def test_roles_name_properties_of_the_loaded_model(spec, fdm):
    pm = fdm.get_property_manager()
    props = [spec.cg_property, spec.throttle, spec.thrust]
    for s in spec.surfaces.values():
        props += [s.position, s.override] + ([s.command] if s.command else [])
    missing = [p for p in props if not pm.hasNode(p)]
    assert not missing
    assert spec.default_xcg == fdm[spec.cg_property]
    assert spec.scheduled_surface == "lef" and spec.surfaces["lef"].command is None
    assert set(spec.commanded_surfaces) == {"elevator", "aileron", "rudder"}


def test_chute_arm_from_the_attachment_and_the_mass_cg(spec, root):
    fdm = load_aircraft("f16ha", root)
    fdm.run_ic()
    loc = tuple(fdm[f"systems/chute/attach-{a}-in"] for a in "xyz")
    cg = tuple(fdm[f"inertia/cg-{a}-in"] for a in "xyz")
    assert spec.chute.location_in == loc and spec.chute.cg_in == cg
    arm = spec.chute.arm_ft()
    assert arm[0] == pytest.approx(-(loc[0] - cg[0]) / 12.0) and arm[0] < 0      # aft of the cg
    assert arm[2] == pytest.approx(-(loc[2] - cg[2]) / 12.0) and arm[2] < 0      # above the body axis


def test_surface_check_uses_the_limits(spec):
    el = spec.surface("elevator")
    assert el.check(el.max_deg) == el.max_deg
    with pytest.raises(InputError, match=rf"rig: elevator = {el.max_deg + 1:g} deg is outside its limits "
                                         rf"\[{el.min_deg:g}, {el.max_deg:g}\] deg"):
        el.check(el.max_deg + 1.0, "rig")
    with pytest.raises(InputError, match="elevator = nan deg is not a finite number"):
        el.check(float("nan"))
    with pytest.raises(InputError, match=r"aircraft 'f16ha' has no surface 'canard' \(surfaces: elevator, "):
        spec.surface("canard")


# --------------------------------------------------------------------------- error cases
def _copy(dest: Path) -> Path:
    """A JSBSim root holding a copy of f16ha (and the shared systems/, engine/)."""
    for sub in ("systems", "engine"):
        shutil.copytree(ROOT / sub, dest / sub, ignore=shutil.ignore_patterns("*.py", "__pycache__"))
    shutil.copytree(ROOT / "aircraft" / "f16ha", dest / "aircraft" / "f16ha",
                    ignore=shutil.ignore_patterns("*.py", "__pycache__"))
    clear_cache()
    return dest


def test_unknown_aircraft(tmp_path):
    root = _copy(tmp_path)
    with pytest.raises(UnknownAircraftError, match=r"unknown aircraft 'f17': no .*aircraft/f17/f17\.xml "
                                                   r"\(available: f16ha\)"):
        AircraftSpec.load("f17", root)


def test_the_copy_loads_like_the_original(tmp_path, spec):
    copy = AircraftSpec.load("f16ha", _copy(tmp_path))
    assert copy.values == spec.values and copy.surfaces == spec.surfaces
    assert copy.flap_schedule == spec.flap_schedule


def test_malformed_parameter_file_names_the_file(tmp_path):
    root = _copy(tmp_path)
    path = root / "aircraft" / "f16ha" / SPEC_FILE
    path.write_text(path.read_text().replace("</highalpha_spec>", ""))
    with pytest.raises(ModelLoadError, match=rf"{path}: .*line \d+"):
        AircraftSpec.load("f16ha", root)


def test_malformed_system_file_names_the_file(tmp_path):
    root = _copy(tmp_path)
    path = root / "aircraft" / "f16ha" / "Systems" / "fcs-f16ha-params.xml"
    path.write_text(path.read_text().replace("</system>", "</sistem>"))
    with pytest.raises(ModelLoadError, match=rf"{path}: "):
        AircraftSpec.load("f16ha", root)


def test_role_naming_a_missing_property_names_it(tmp_path):
    root = _copy(tmp_path)
    path = root / "aircraft" / "f16ha" / SPEC_FILE
    path.write_text(path.read_text().replace('rate="fcs/rudder/rate-max-deg_s"', 'rate="fcs/rudder/rate-typo"'))
    with pytest.raises(ModelLoadError, match=r"surface rudder rate names property 'fcs/rudder/rate-typo', which no "
                                             r"file of aircraft 'f16ha' declares"):
        AircraftSpec.load("f16ha", root)


def test_edited_value_is_read_after_the_edit(tmp_path):
    """The spec follows the XML: change a limit in the parameter file, the spec (and JSBSim) see it."""
    root = _copy(tmp_path)
    assert AircraftSpec.load("f16ha", root).surfaces["rudder"].max_deg == load_aircraft("f16ha", root)[
        "fcs/rudder/max-deg"]
    path = root / "aircraft" / "f16ha" / "Systems" / "fcs-f16ha-params.xml"
    text = path.read_text()
    old = next(line for line in text.splitlines() if "fcs/rudder/max-deg" in line)
    path.write_text(text.replace(old, '<property value="27.5">fcs/rudder/max-deg</property>'))
    clear_cache()
    assert AircraftSpec.load("f16ha", root).surfaces["rudder"].max_deg == 27.5
    assert load_aircraft("f16ha", root)["fcs/rudder/max-deg"] == 27.5


@pytest.mark.parametrize("name", ["gk-tripod", "sprs-tripod"])
def test_test_aircraft_without_parameter_file(name):
    """An aircraft without highalpha.xml has metrics and values but no roles."""
    s = AircraftSpec.load(name, TESTS)
    assert s.surfaces == {} and s.flap_schedule is None and s.chute is None
    assert s.wing_area_ft2 > 0 and s.chord_ft > 0
