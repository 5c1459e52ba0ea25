"""Flight metrics on synthetic histories whose answers are known in closed form."""
from __future__ import annotations

import math
import sys
import xml.etree.ElementTree as ET

import numpy as np
import pandas as pd
import pytest

from pyjsb_highalpha.analysis import metrics as mt
from pyjsb_highalpha.analysis.metrics import (DeepStallCriterion, NormalBand, SpinCriterion, flight_metrics,
                                              format_metrics, time_above)
from pyjsb_highalpha.core.csvio import write_csv
from pyjsb_highalpha.core.errors import DataError, InputError
from pyjsb_highalpha.core.paths import ROOT
from pyjsb_highalpha.core.tables import load_table
from pyjsb_highalpha.sim.result import Result


def base(t):
    n = t.size
    z = np.zeros(n)
    return {"simulation/sim-time-sec": t, "aero/alpha-deg": np.full(n, 5.0), "aero/beta-deg": z.copy(),
            "velocities/p-rad_sec": z.copy(), "velocities/q-rad_sec": z.copy(), "velocities/r-rad_sec": z.copy(),
            "velocities/vt-fps": np.full(n, 250.0), "position/h-sl-ft": 20000.0 - 100.0 * t,
            "attitude/phi-deg": z.copy(), "attitude/theta-deg": z.copy(), "attitude/psi-deg": np.full(n, 30.0),
            "accelerations/n-pilot-z-norm": np.full(n, -1.0)}


def spin_history(rate_deg_s=90.0, t_in=10.0, t_out=40.0, direction=1.0, dt=0.01, t_end=60.0):
    """Flat spin at constant rate on [t_in, t_out], normal flight elsewhere."""
    t = np.round(np.arange(0.0, t_end + dt / 2, dt), 10)
    d = base(t)
    spin = (t >= t_in) & (t <= t_out)
    d["aero/alpha-deg"][spin] = 70.0
    d["velocities/r-rad_sec"][spin] = direction * math.radians(rate_deg_s)
    psi = 30.0 + direction * rate_deg_s * (np.clip(t, t_in, t_out) - t_in)
    d["attitude/psi-deg"] = np.mod(psi, 360.0)          # as recorded: wrapped to [0, 360)
    return d


def test_constant_rate_spin_turns_rate_detection_and_recovery():
    d = spin_history()
    m = flight_metrics(d, recovery_start_s=35.0)
    assert m.spin_detected and m.spin_direction == "right"
    assert m.spin_detection_time_s == pytest.approx(13.0, abs=1e-9)          # 10 s + 3 s persistence
    assert m.spin_rate_deg_s == pytest.approx(90.0, rel=1e-12)
    assert m.spin_turn_rate_deg_s == pytest.approx(90.0, rel=1e-9)
    assert m.spin_turns == pytest.approx(30.0 * 90.0 / 360.0, rel=1e-9)       # 7.5 turns
    assert m.heading_change_deg == pytest.approx(2700.0, rel=1e-9)
    assert m.recovered is True
    assert m.recovered_at_s == pytest.approx(40.01, abs=1e-9)                 # first normal sample
    assert m.time_to_recover_s == pytest.approx(5.01, abs=1e-9)
    assert m.final_state == "normal"
    assert m.altitude_change_ft == pytest.approx(-6000.0)
    assert m.time_above_alpha_s == pytest.approx(30.0 + 0.01 * 2 * 40 / 65, abs=1e-9)  # linear edges


def test_left_spin_counts_positive_turns():
    m = flight_metrics(spin_history(rate_deg_s=120.0, direction=-1.0))
    assert m.spin_direction == "left"
    assert m.spin_turns == pytest.approx(30.0 * 120.0 / 360.0, rel=1e-9)
    assert m.heading_change_deg == pytest.approx(-3600.0, rel=1e-9)
    assert m.spin_turn_rate_deg_s == pytest.approx(-120.0, rel=1e-9)
    assert m.time_to_recover_s is None and m.recovery_start_s is None


def test_spin_shorter_than_persistence_is_not_detected():
    m = flight_metrics(spin_history(t_in=10.0, t_out=12.5))
    assert not m.spin_detected and m.spin_turns is None and m.spin_detection_time_s is None


def test_unrecovered_spin():
    d = spin_history(t_out=60.0)
    m = flight_metrics(d, recovery_start_s=30.0)
    assert m.recovered is False and m.time_to_recover_s is None
    assert m.final_state == "spin"
    line = next(ln for ln in format_metrics(m).splitlines() if "time to recover" in ln)
    assert line.split(None, 3)[3] == "not recovered within the record (from the recovery action at 30.00 s)"


def test_cobra_like_alpha_pulse():
    t = np.linspace(0.0, 10.0, 20001)
    d = base(t)
    pulse = (t >= 2.0) & (t <= 6.0)
    s = np.where(pulse, np.sin(np.pi * (t - 2.0) / 4.0), 0.0)
    d["aero/alpha-deg"] = 10.0 + 70.0 * s
    d["velocities/vt-fps"] = 550.0 - 250.0 * np.where(t > 4.0, 1.0, s)   # speed lost, not regained
    d["velocities/q-rad_sec"] = np.gradient(np.radians(d["aero/alpha-deg"]), t)
    m = flight_metrics(d, recovery_start_s=4.0)
    assert m.peak_alpha_deg == pytest.approx(80.0, abs=1e-6)
    assert m.time_of_peak_alpha_s == pytest.approx(4.0, abs=1e-3)
    exact = 4.0 * (1.0 - 2.0 * math.asin(20.0 / 70.0) / math.pi)
    assert m.time_above_alpha_s == pytest.approx(exact, abs=1e-5)
    assert m.speed_loss_fps == pytest.approx(250.0)
    assert m.heading_change_deg == 0.0 and not m.spin_detected
    assert m.deep_stall_detection_time_s is None               # far too quick for a deep stall
    # normal band re-entered when alpha <= 20 deg and |q| <= 0.35 rad/s on the way down
    a = d["aero/alpha-deg"]
    ok = (t >= 4.0) & (a <= 20.0) & (np.abs(d["velocities/q-rad_sec"]) <= 0.35)
    first = t[np.flatnonzero(ok)[0]]
    assert m.recovered_at_s == pytest.approx(first, abs=1e-9)
    assert m.time_to_recover_s == pytest.approx(first - 4.0, abs=1e-9)


def test_deep_stall_detection_and_inferred_recovery_start():
    t = np.round(np.arange(0.0, 30.0, 0.05), 10)
    d = base(t)
    stall = (t >= 5.0) & (t < 20.0)
    d["aero/alpha-deg"][stall] = 60.0
    d["velocities/vt-fps"][stall] = 200.0
    mode = np.zeros(t.size)
    mode[(t >= 8.0) & (t < 20.0)] = 2
    d["systems/sprs/mode"] = mode
    m = flight_metrics(d)
    assert m.deep_stall_detection_time_s == pytest.approx(8.0, abs=1e-9)
    assert m.recovery_start_s == pytest.approx(8.0)
    assert m.recovery_start_from == "recorded SPRS mode"
    assert m.time_to_recover_s == pytest.approx(12.0, abs=1e-9)


def test_time_above_is_exact_for_piecewise_linear():
    t = np.array([0.0, 1.0, 3.0, 4.0])
    x = np.array([0.0, 10.0, 10.0, 0.0])
    assert time_above(t, x, 5.0) == pytest.approx(0.5 + 2.0 + 0.5)
    assert time_above(t, x, 10.0) == 0.0
    assert time_above(t, -x, -20.0) == pytest.approx(4.0)


def test_sources_csv_dataframe_mapping_agree(tmp_path):
    d = spin_history(dt=0.05)
    path = write_csv(tmp_path / "spin.csv", d)
    from_csv = load_table(path)
    assert list(from_csv) == list(d)
    df = pd.DataFrame(d)
    m1, m2, m3 = flight_metrics(path), flight_metrics(df), flight_metrics(d)
    assert m1.to_dict() == m3.to_dict()                       # the CSV writes floats exactly (repr)
    assert m2.to_dict() == m3.to_dict()
    row = m3.to_pandas()
    assert row.shape == (1, len(m3.columns)) and row.loc[0, "spin_turns"] == pytest.approx(m3.spin_turns)
    text = format_metrics(m3, title="spin").splitlines()
    assert text[0] == "spin"
    assert "  spin turns              7.50" in text


def test_metrics_result_protocol(tmp_path):
    m = flight_metrics(spin_history(dt=0.05), recovery_start_s=35.0)
    tab = m.as_dict()
    assert m.columns[:3] == ["duration_s", "peak_alpha_deg", "time_of_peak_alpha_s"] and m.columns[-1] == "notes"
    assert all(len(v) == 1 for v in tab.values())
    out = m.to_csv(tmp_path / "m.csv")
    lines = out.read_text().splitlines()
    assert lines[0].split(",") == m.columns
    cells = dict(zip(lines[0].split(","), lines[1].split(",")))
    assert float(cells["spin_turns"]) == m.spin_turns and cells["spin_direction"] == "right"
    assert cells["recovered"] == "1" and cells["recovery_start_from"] == "given"


def test_flight_metrics_of_a_result_needs_no_pandas(monkeypatch):
    """flight_metrics(Result) used to go through Result.to_pandas() and fail without pandas."""
    d = spin_history(dt=0.05)
    res = Result(columns=list(d), data=np.column_stack(list(d.values())))
    monkeypatch.setitem(sys.modules, "pandas", None)
    m = flight_metrics(res, recovery_start_s=35.0)
    assert m.to_dict() == flight_metrics(d, recovery_start_s=35.0).to_dict()


def runway_history():
    """Take-off roll from rest: alpha is meaningless (about 90 deg) while V is near zero."""
    t = np.round(np.arange(0.0, 40.0, 0.02), 10)
    d = base(t)
    vt = np.minimum(10.0 * t, 350.0)
    d["velocities/vt-fps"] = vt
    d["aero/alpha-deg"] = np.where(vt < 5.0, 91.3, np.where(vt < 50.0, 40.0, 2.0))
    d["aero/alpha-deg"][(t > 25.0) & (t < 28.0)] = 12.0                    # rotation
    return d


def test_alpha_is_ignored_below_the_stated_airspeed():
    """``run takeoff`` reported "peak alpha 91.3 deg at 0.02 s": alpha on the runway at rest."""
    d = runway_history()
    m = flight_metrics(d)
    assert m.min_airspeed_fps == mt.MIN_AIRSPEED_FPS == 50.0
    assert m.peak_alpha_deg == 12.0 and 25.0 < m.time_of_peak_alpha_s < 25.03
    assert m.time_above_alpha_s == 0.0 and m.deep_stall_detection_time_s is None and not m.spin_detected
    assert m.notes == ["alpha ignored at 250 samples with V < 50 ft/s"]          # 0 <= t < 5 s
    text = format_metrics(m).splitlines()
    assert text[0] == f"  peak alpha              12.0 deg at {m.time_of_peak_alpha_s:.2f} s (alpha counted where " \
                      "V >= 50 ft/s)"
    # the limit is a parameter: 0 counts every sample (the old behaviour)
    m0 = flight_metrics(d, min_airspeed_fps=0.0)
    assert m0.peak_alpha_deg == 91.3 and m0.time_of_peak_alpha_s == 0.0
    assert m0.time_above_alpha_s == pytest.approx(5.0, abs=0.02)
    with pytest.raises(InputError, match=r"^flight_metrics: min_airspeed_fps = -1.0: must be >= 0 ft/s$"):
        flight_metrics(d, min_airspeed_fps=-1.0)


def test_no_sample_fast_enough_for_alpha():
    d = runway_history()
    d["velocities/vt-fps"] = np.zeros_like(d["velocities/vt-fps"])
    m = flight_metrics(d)
    assert m.peak_alpha_deg is None and m.min_alpha_deg is None and m.final_state == "low airspeed"
    assert format_metrics(m).splitlines()[0] == "  peak alpha              - (no sample with V >= 50 ft/s)"


def test_takeoff_script_peak_alpha_is_in_flight():
    from pyjsb_highalpha.sim.runner import Simulation

    res = Simulation.from_script("takeoff").run()
    m = flight_metrics(res)
    fast = res["velocities/vt-fps"] >= 50.0
    assert m.peak_alpha_deg == pytest.approx(res["aero/alpha-deg"][fast].max())
    assert m.peak_alpha_deg < 25.0 and m.time_of_peak_alpha_s > 5.0
    assert res["aero/alpha-deg"][~fast].max() > 60.0          # what used to be reported


def test_recovery_action_origin_is_stated_and_shared(tmp_path):
    """One origin: the recovery action (core.criteria).  flat_spin gave 29.8 s in the CLI (measured from the
    rocking at 60 s) but 59.8 s in the docs (from the recovery action at 30 s)."""
    d = spin_history(dt=0.05)
    d["systems/sprs/rocking-active"] = (d["simulation/sim-time-sec"] >= 38.0).astype(float)
    # without a declaration: the recorded rocking is the fallback
    m = flight_metrics(d)
    assert (m.recovery_start_s, m.recovery_start_from) == (38.0, "recorded rocking")
    # a recorded systems/pilot/recovery-start-s wins
    d2 = dict(d, **{mt.RECOVERY_PROP: np.full(d["simulation/sim-time-sec"].size, 30.0)})
    m = flight_metrics(d2)
    assert (m.recovery_start_s, m.recovery_start_from) == (30.0, "recorded systems/pilot/recovery-start-s")
    assert m.time_to_recover_s == pytest.approx(10.05, abs=1e-9)                  # band from 40.05 s
    # a Result knows its script: the script's declaration wins over the recorded SPRS state
    script = tmp_path / "decl.xml"
    script.write_text('<runscript><use aircraft="x" initialize="y"/><run start="0" end="60" dt="0.01">'
                      '<property value="30">systems/pilot/recovery-start-s</property></run></runscript>')
    res = Result(columns=list(d), data=np.column_stack(list(d.values())), source=str(script))
    m = flight_metrics(res)
    assert (m.recovery_start_s, m.recovery_start_from) == (30.0, "script decl.xml")
    line = next(ln for ln in format_metrics(m).splitlines() if "time to recover" in ln)
    assert line == ("  time to recover         10.05 s (from the recovery action at 30.00 s to the normal band "
                    "entered at 40.05 s and held)")
    assert next(ln for ln in format_metrics(m).splitlines() if "recovery action" in ln) == \
        "  recovery action at      30.00 s (script decl.xml)"


def test_bad_input_is_one_clear_error(tmp_path):
    d = spin_history(dt=0.5)
    del d["velocities/r-rad_sec"], d["attitude/psi-deg"]
    with pytest.raises(InputError, match="^flight_metrics: missing columns: velocities/r-rad_sec, attitude/psi-deg$"):
        flight_metrics(d)
    d = spin_history(dt=0.5)
    d["aero/alpha-deg"][3] = np.nan
    with pytest.raises(InputError, match=r"^flight_metrics: aero/alpha-deg is nan at t = 1.5 s$"):
        flight_metrics(d)
    d = spin_history(dt=0.5)
    d["simulation/sim-time-sec"][4] = 0.0
    with pytest.raises(InputError, match="^flight_metrics: simulation/sim-time-sec is not strictly increasing$"):
        flight_metrics(d)
    with pytest.raises(InputError, match=r"^flight_metrics: recovery_start_s = 100 s is outside the record "
                                         r"\[0, 60\] s$"):
        flight_metrics(spin_history(dt=0.5), recovery_start_s=100.0)
    with pytest.raises(DataError, match="no such file"):
        load_table(tmp_path / "nope.csv")
    bad = tmp_path / "bad.csv"
    bad.write_text("a,b\n1,2\n3\n")
    with pytest.raises(DataError, match="bad.csv: row 3 has 1 fields, the header has 2"):
        load_table(bad)
    with pytest.raises(InputError, match="cannot read a time history from a int"):
        load_table(3)


def _xml_defaults():
    tree = ET.parse(ROOT / "systems" / "spin-recovery.xml")
    return {p.text.strip(): float(p.get("value")) for p in tree.getroot().findall("property")}


def test_criteria_defaults_match_the_onboard_system():
    x = _xml_defaults()
    s, ds, nb = SpinCriterion(), DeepStallCriterion(), NormalBand()
    assert (s.alpha_min_deg, s.yaw_rate_min_rad_s, s.speed_max_fps, s.persist_s) == (
        x["systems/sprs/spin-alpha-deg"], x["systems/sprs/spin-yaw-rate-rad_sec"],
        x["systems/sprs/trapped-speed-fps"], x["systems/sprs/spin-persist-s"])
    assert (ds.alpha_min_deg, ds.yaw_rate_max_rad_s, ds.pitch_rate_max_rad_s, ds.speed_max_fps,
            ds.persist_s) == (x["systems/sprs/deep-stall-alpha-deg"], x["systems/sprs/spin-yaw-rate-rad_sec"],
                              x["systems/sprs/deep-stall-pitch-rate-rad_sec"], x["systems/sprs/trapped-speed-fps"],
                              x["systems/sprs/deep-stall-persist-s"])
    assert (nb.alpha_min_deg, nb.alpha_max_deg, nb.roll_rate_max_rad_s, nb.pitch_rate_max_rad_s,
            nb.yaw_rate_max_rad_s, nb.hold_s) == (
        x["systems/sprs/normal-alpha-min-deg"], x["systems/sprs/normal-alpha-max-deg"],
        x["systems/sprs/normal-roll-rate-rad_sec"], x["systems/sprs/normal-pitch-rate-rad_sec"],
        x["systems/sprs/normal-yaw-rate-rad_sec"], x["systems/sprs/recover-persist-s"])


def test_load_factor_metrics_on_a_synthetic_pull():
    """Peak and minimum Nz at the cg and the pilot's positive-up peak, with their times (issue 23)."""
    t = np.round(np.arange(0.0, 10.0 + 0.005, 0.01), 10)
    d = base(t)
    d["accelerations/Nz"] = 1.0 + 6.0 * np.exp(-((t - 3.0) / 0.5) ** 2) - 3.0 * np.exp(-((t - 6.0) / 0.5) ** 2)
    d["accelerations/n-pilot-z-norm"] = -(1.0 + 5.5 * np.exp(-((t - 3.1) / 0.5) ** 2))
    m = flight_metrics(d)
    assert m.peak_nz_cg_g == pytest.approx(7.0, abs=1e-9) and m.time_of_peak_nz_cg_s == pytest.approx(3.0)
    assert m.min_nz_cg_g == pytest.approx(-2.0, abs=1e-6)
    assert m.peak_nz_pilot_g == pytest.approx(6.5, abs=1e-9) and m.time_of_peak_nz_pilot_s == pytest.approx(3.1)
    assert m.peak_nz_g == pytest.approx(6.5, abs=1e-9)                 # the 1.0 field: max |n_z| at the pilot
    text = format_metrics(m)
    assert "peak Nz at the cg       7.00 g at 3.00 s" in text and "peak Nz at the pilot    6.50 g at 3.10 s" in text
    del d["accelerations/Nz"]
    assert flight_metrics(d).peak_nz_cg_g is None                       # not recorded: not applicable


#: g0, ft/s^2: JSBSim's standard gravity, the divisor of its load factors
G0 = 32.174


def test_cobra_nz_equals_the_body_acceleration_and_gravity_balance():
    """The recorded Nz at the cg (``accelerations/Nz``, what ``peak_nz_cg_g`` reads) agrees with two
    independent computations over the whole Cobra (issue 23):

    * kinematics: ``Nz = (q u - p v - wdot + g cos(theta) cos(phi)) / g0``, the body z equation of
      motion over a flat non-rotating Earth (the Earth-rate terms are below 0.003 g at 544 ft/s):
      within 0.005 g;
    * forces: ``-forces/fbz-total-lbs / inertia/weight-lbs`` (all forces but gravity over m g0):
      within 1e-5 g.

    Both are taken one row earlier: JSBSim's FGAuxiliary computes Nz before the force models of the
    frame, so the recorded Nz (and n-pilot) is the previous frame's (one 1/120 s frame; the peak's
    time is a frame late, its value unaffected: the test checks the peak too)."""
    from pyjsb_highalpha.sim.runner import Simulation

    rec = ["accelerations/wdot-ft_sec2", "velocities/u-fps", "velocities/v-fps", "accelerations/gravity-ft_sec2",
           "forces/fbz-total-lbs", "inertia/weight-lbs"]
    r = Simulation.from_script("cobra", record=rec).run()
    assert r.ok, r.error
    th, ph = np.radians(r["attitude/theta-deg"]), np.radians(r["attitude/phi-deg"])
    kin = (r["velocities/q-rad_sec"] * r["velocities/u-fps"] - r["velocities/p-rad_sec"] * r["velocities/v-fps"]
           - r["accelerations/wdot-ft_sec2"] + r["accelerations/gravity-ft_sec2"] * np.cos(th) * np.cos(ph)) / G0
    force = -r["forces/fbz-total-lbs"] / r["inertia/weight-lbs"]
    nz = r["accelerations/Nz"]
    assert np.ptp(kin) > 7.0                                            # a real manoeuvre (-0.3 ... 7.5 g)
    err = np.abs(kin[1:-1] - nz[2:])
    assert err.max() < 0.005, f"max |Nz - kinematic| = {err.max():.4f} g at {r.time[2:][np.argmax(err)]:.2f} s"
    assert np.abs(force[1:-1] - nz[2:]).max() < 1e-5
    m = flight_metrics(r)
    assert m.peak_nz_cg_g == pytest.approx(kin.max(), abs=0.005)
    assert m.peak_nz_pilot_g == pytest.approx(float(np.max(-r["accelerations/n-pilot-z-norm"])), abs=1e-12)
