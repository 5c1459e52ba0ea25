"""Flight metrics on synthetic histories whose answers are known in closed form."""
from __future__ import annotations

import math
import xml.etree.ElementTree as ET

import numpy as np
import pytest

from pyjsb_highalpha.core.errors import DataError, InputError
from pyjsb_highalpha.analysis.metrics import (DeepStallCriterion, NormalBand, SpinCriterion, flight_metrics,
                                     format_metrics, load_table, time_above)
from pyjsb_highalpha.core.paths import ROOT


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
    assert "not recovered" in format_metrics(m)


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
    assert m.time_to_recover_s == pytest.approx(12.0, abs=1e-9)
    assert m.notes and "SPRS" in m.notes[0]


def test_time_above_is_exact_for_piecewise_linear():
    t = np.array([0.0, 1.0, 3.0, 4.0])
    x = np.array([0.0, 10.0, 10.0, 0.0])
    assert time_above(t, x, 5.0) == pytest.approx(0.5 + 2.0 + 0.5)
    assert time_above(t, x, 10.0) == 0.0
    assert time_above(t, -x, -20.0) == pytest.approx(4.0)


def test_sources_csv_dataframe_mapping_agree(tmp_path):
    d = spin_history(dt=0.05)
    path = tmp_path / "spin.csv"
    names = list(d)
    np.savetxt(path, np.column_stack([d[n] for n in names]), delimiter=",", header=",".join(names),
               comments="", fmt="%.10g")
    from_csv = load_table(path)
    assert set(from_csv) == set(names)
    pd = pytest.importorskip("pandas")
    df = pd.DataFrame(d)
    m1, m2, m3 = flight_metrics(path), flight_metrics(df), flight_metrics(d)
    assert m1.spin_turns == pytest.approx(m3.spin_turns, rel=1e-8)
    assert m2.to_dict() == m3.to_dict()
    row = m3.to_pandas()
    assert row.shape[0] == 1 and row.loc[0, "spin_turns"] == pytest.approx(m3.spin_turns)
    text = format_metrics(m3, title="spin")
    assert text.splitlines()[0] == "spin" and "spin turns" in text and "7.50" in text


def test_bad_input_is_one_clear_error(tmp_path):
    d = spin_history(dt=0.5)
    del d["velocities/r-rad_sec"], d["attitude/psi-deg"]
    with pytest.raises(InputError, match="missing columns: velocities/r-rad_sec, attitude/psi-deg"):
        flight_metrics(d)
    d = spin_history(dt=0.5)
    d["aero/alpha-deg"][3] = np.nan
    with pytest.raises(InputError, match=r"aero/alpha-deg is nan at t = 1.5 s"):
        flight_metrics(d)
    d = spin_history(dt=0.5)
    d["simulation/sim-time-sec"][4] = 0.0
    with pytest.raises(InputError, match="not strictly increasing"):
        flight_metrics(d)
    with pytest.raises(InputError, match="outside the record"):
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
    assert (s.alpha_min_deg, s.yaw_rate_min_rad_sec, s.speed_max_fps, s.persist_s) == (
        x["systems/sprs/spin-alpha-deg"], x["systems/sprs/spin-yaw-rate-rad_sec"],
        x["systems/sprs/trapped-speed-fps"], x["systems/sprs/spin-persist-s"])
    assert (ds.alpha_min_deg, ds.yaw_rate_max_rad_sec, ds.pitch_rate_max_rad_sec, ds.speed_max_fps,
            ds.persist_s) == (x["systems/sprs/deep-stall-alpha-deg"], x["systems/sprs/spin-yaw-rate-rad_sec"],
                              x["systems/sprs/deep-stall-pitch-rate-rad_sec"], x["systems/sprs/trapped-speed-fps"],
                              x["systems/sprs/deep-stall-persist-s"])
    assert (nb.alpha_min_deg, nb.alpha_max_deg, nb.roll_rate_max_rad_sec, nb.pitch_rate_max_rad_sec,
            nb.yaw_rate_max_rad_sec, nb.hold_s) == (
        x["systems/sprs/normal-alpha-min-deg"], x["systems/sprs/normal-alpha-max-deg"],
        x["systems/sprs/normal-roll-rate-rad_sec"], x["systems/sprs/normal-pitch-rate-rad_sec"],
        x["systems/sprs/normal-yaw-rate-rad_sec"], x["systems/sprs/recover-persist-s"])
