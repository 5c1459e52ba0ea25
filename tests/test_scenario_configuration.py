"""One configuration per scenario (issue 22 item 1): an analysis inherits the configuration of the flight it
explains, and a walk over every built-in spec and figure fails where the two differ."""
from __future__ import annotations

import numpy as np
import pytest

from pyjsb_highalpha.apps.bifurcation import builtin_specs, load_spec, parse_spec
from pyjsb_highalpha.apps.reproduce import figures
from pyjsb_highalpha.batch.basins import basin_from_dict, builtin_basins, load_basin
from pyjsb_highalpha.core.errors import InputError
from pyjsb_highalpha.fdm.scripts import (CONFIGURATION_KINDS, configuration_kind, scenario_configuration,
                                         scenario_differences, scenario_settings)

#: the flight each built-in analysis explains (scenario, phase): a spec listed here must name it
EXPLAINS = {
    "fig6": ("flat_spin", ""),
    "spin_cn0": ("flat_spin", "anti-spin"),
    "basins_spin": ("flat_spin", "anti-spin"),
    "deep_stall_cg": ("deep_stall", "full forward"),
    "two_parameter_cg": ("deep_stall", "full forward"),
    "basins_deep_stall": ("deep_stall", "full forward"),
}

#: spin_cn0 as it was before issue 22 (no scenario: the asymmetry shape left at the aircraft's default 0)
OLD_SPIN_CN0 = {
    "name": "spin-cn0",
    "model": {"aircraft": "f16ha", "h_ft": 25000.0,
              "settings": {"fcs/elevator-cmd-norm": 1.0, "fcs/rudder-cmd-norm": -1.0, "fcs/aileron-cmd-norm": 1.0}},
    "run": [{"kind": "continuation", "name": "cn0", "parameter": "aero/asymmetry/cn0", "span": [0.0, 0.15],
             "start": 0.12}],
}


def _bifurcation_mismatches(name, spec):
    """(spec, property, analysis, flight) of every difference between a bifurcation spec and its flight."""
    scenario, event = EXPLAINS.get(name, (spec.model.scenario, spec.model.event))
    if not scenario:
        return []
    out = []
    if spec.model.scenario != scenario or (spec.model.event or None) != (event or None):
        out.append((name, "[model] scenario", f"{spec.model.scenario!r}/{spec.model.event!r}",
                    f"{scenario!r}/{event!r}"))
    swept = {p for run in spec.runs for p in run.parameters}
    out += [(name, *d) for d in scenario_differences(spec.model.configuration(), scenario, event=event or None,
                                                     swept=swept)]
    return out


def _basin_mismatches(name, basin):
    scenario, event = EXPLAINS.get(name, (basin.scenario, basin.event))
    if not scenario:
        return []
    out = []
    if basin.scenario != scenario or (basin.event or None) != (event or None):
        out.append((name, "scenario", f"{basin.scenario!r}/{basin.event!r}", f"{scenario!r}/{event!r}"))
    out += [(name, *d) for d in scenario_differences(basin.settings, scenario, event=event or None,
                                                     swept={basin.x.prop, basin.y.prop})]
    return out


def _spec_mismatches(name):
    if name in builtin_specs():
        return _bifurcation_mismatches(name, load_spec(name))
    if name in builtin_basins():
        return _basin_mismatches(name, load_basin(name))
    return [(name, "spec", "missing", "a built-in bifurcation or basin spec")]


def test_scenario_configuration_reads_the_script():
    start = scenario_configuration("flat_spin")
    assert start["aero/asymmetry/shape"] == 1.0 and start["aero/asymmetry/cn0"] == 0.07
    assert start["inertia/xcg-frac-cbar"] == 0.30 and start["ic/h-sl-ft"] == 40000.0
    assert not [k for k in start if k.startswith("systems/sprs/rocking-") and k != "systems/sprs/rocking-start-s"]
    assert "fcs/rudder-cmd-norm" not in start                      # set only from t = 2 s
    anti = scenario_configuration("flat_spin", event="anti-spin")
    # the anti-spin stick is a <function> of systems/sprs/rocking-start-s (declared -1: forward stick)
    assert (anti["fcs/elevator-cmd-norm"], anti["fcs/rudder-cmd-norm"], anti["fcs/aileron-cmd-norm"]) == (1.0, -1.0, 1.0)
    assert anti["fcs/pitch-override"] == 1.0 and anti["fcs/throttle-cmd-norm"] == 0.0
    assert anti["fcs/direct-mode"] == 0.0                          # the augmented event at 0.1 s came before
    assert "systems/sprs/rocking-cmd" not in anti                  # the rocking event comes after
    pro = scenario_configuration("deep_stall", event="pull")       # <function><property> of a run property
    assert pro["fcs/elevator-cmd-norm"] == -0.5
    aircraft, settings, h = scenario_settings("flat_spin", event="anti-spin")
    assert aircraft == "f16ha" and h == 40000.0
    assert not any(k.startswith(("ic/", "simulation/", "systems/pilot/", "systems/scenario/")) for k in settings)
    assert [configuration_kind(k) for k in ("aero/asymmetry/cn0", "inertia/xcg-frac-cbar", "fcs/elevator-cmd-norm",
                                            "fcs/pitch-override")] == ["asymmetry", "cg", "control", "switch"]


def test_unknown_event_is_one_line():
    with pytest.raises(InputError, match=r"no event 'spin' in flat_spin.xml \(events: trim, augmented, turbulence, pro-spin"):
        scenario_configuration("flat_spin", event="spin")
    with pytest.raises(InputError, match=r"x.toml: \[model\] scenario = 'flat_spin': .*no event 'nope'"):
        parse_spec({"model": {"scenario": "flat_spin", "event": "nope"}, "run": OLD_SPIN_CN0["run"]}, "x.toml")
    with pytest.raises(InputError, match="event = 'anti-spin' needs scenario"):
        parse_spec({"model": {"event": "anti-spin"}, "run": OLD_SPIN_CN0["run"]}, "x.toml")


def test_old_spin_cn0_differs_from_the_flat_spin():
    """The spec of before issue 22 is reported: asymmetry shape 0 against the flight's shape 1."""
    spec = parse_spec(OLD_SPIN_CN0, "old spin_cn0")
    assert _bifurcation_mismatches("spin_cn0", spec) == [
        ("spin_cn0", "[model] scenario", "''/''", "'flat_spin'/'anti-spin'"),
        ("spin_cn0", "aero/asymmetry/shape", 0.0, 1.0)]
    new = load_spec("spin_cn0").model.configuration()
    assert new["aero/asymmetry/shape"] == 1.0 and new["fcs/rudder-cmd-norm"] == -1.0


def test_every_analysis_shares_the_configuration_of_its_flight():
    """Every built-in bifurcation and basin spec, and every spec of a registered figure, against its flight."""
    bad = []
    for name in builtin_specs():
        bad += _spec_mismatches(name)
    for name in builtin_basins():
        bad += _spec_mismatches(name)
    for fid, fig in figures().items():
        for name in fig.specs:
            found = _spec_mismatches(name)
            bad += [(f"figure {fid}: {m[0]}", *m[1:]) for m in found if m not in bad]
            spec_scenario = (load_spec(name).model.scenario if name in builtin_specs()
                             else load_basin(name).scenario if name in builtin_basins() else None)
            if fig.scenario and spec_scenario not in (fig.scenario, None):
                bad.append((f"figure {fid}", name, spec_scenario, fig.scenario))
    assert not bad, "analyses that differ from the flight they explain:\n" + "\n".join(map(str, bad))
    assert figures()["fig11"].specs == ("spin_cn0",) and figures()["fig11"].scenario == "flat_spin"
    assert set(EXPLAINS) <= set(builtin_specs()) | set(builtin_basins())
    assert CONFIGURATION_KINDS == ("asymmetry", "cg", "control")


def test_basin_scenario_inherits_and_overrides():
    axes = {"x": {"state": "alpha", "values": [30.0, 60.0]}, "y": {"state": "r", "values": [-1.0, 0.0]}}
    b = basin_from_dict({"scenario": "flat_spin", "event": "anti-spin", **axes,
                         "settings": {"aero/asymmetry/cn0": 0.12, "fcs/direct-mode": 1.0}}, "b.toml")
    assert b.aircraft == "f16ha" and b.settings["aero/asymmetry/shape"] == 1.0
    assert b.settings["aero/asymmetry/cn0"] == 0.12 and b.settings["fcs/direct-mode"] == 1.0   # overrides
    assert _basin_mismatches("b", b) == [("b", "aero/asymmetry/cn0", 0.12, 0.07)]
    plain = basin_from_dict({"aircraft": "f16ha", **axes}, "p.toml")
    assert "scenario" not in plain.to_dict()                   # specs without a scenario keep their hash
    with pytest.raises(InputError, match="aircraft = 'molniya1', but scenario 'flat_spin' flies 'f16ha'"):
        basin_from_dict({"scenario": "flat_spin", "aircraft": "molniya1", **axes}, "b.toml")


def test_from_scenario_model_is_the_flights_aircraft():
    """from_scenario sets the script's configuration; for the deep stall it equals the settings it replaced."""
    from pyjsb_highalpha.analysis.model import AircraftModel

    m = AircraftModel.from_scenario("flat_spin", event="anti-spin", parameters=("aero/asymmetry/cn0",),
                                    settings={"inertia/xcg-frac-cbar": 0.31}, h_ft=25000.0)
    assert m.scenario == "flat_spin" and m.scenario_event == "anti-spin" and m.h_ft == 25000.0
    assert m.fdm["aero/asymmetry/shape"] == 1.0 and m.fdm["inertia/xcg-frac-cbar"] == pytest.approx(0.31)
    assert m.fdm["fcs/rudder-cmd-norm"] == -1.0 and m.fdm["fcs/aileron-cmd-norm"] == 1.0
    # deep_stall_cg before and after inheriting: the same vector field (pitch override, throttle, direct-mode
    # of the script change nothing in the direct-surface model)
    new = AircraftModel.from_scenario("deep_stall", event="full forward", parameters=("inertia/xcg-frac-cbar",))
    old = AircraftModel("f16ha", settings={"fcs/elevator-cmd-norm": 1.0}, parameters=("inertia/xcg-frac-cbar",),
                        h_ft=25000.0)
    assert new.h_ft == 25000.0
    x = old.guess(60.0, -0.4)
    assert np.allclose(new.f(x, 0.40), old.f(x, 0.40), rtol=0, atol=1e-12)
