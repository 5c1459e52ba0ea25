"""The runway script: the landing gear carries the aircraft to a clean take-off."""
from __future__ import annotations

import numpy as np
import pytest

from pyjsb_highalpha.sim.runner import Simulation

R_EARTH_FT = 20925646.0


@pytest.fixture(scope="module")
def takeoff():
    return Simulation.from_script("takeoff", hooks="default",
                                  record=["gear/wow", "gear/gear-pos-norm", "velocities/h-dot-fps"]).run()


def test_takeoff_roll_lift_off_and_climb(takeoff):
    r = takeoff
    assert r.ok, r.error
    t, wow, h = r.time, r["gear/wow"], r["position/h-agl-ft"]
    assert wow[0] == 1.0 and h[0] == pytest.approx(4.7, abs=0.5)
    i_lo = int(np.argmax(wow < 0.5))
    assert 10.0 < t[i_lo] < 20.0                       # lift-off after 10-20 s at full afterburner
    lat, lon = np.radians(r["position/lat-geod-deg"]), np.radians(r["position/long-gc-deg"])
    roll_ft = R_EARTH_FT * np.hypot(lat[i_lo] - lat[0], (lon[i_lo] - lon[0]) * np.cos(lat[0]))
    assert 900.0 < roll_ft < 3000.0                    # light F-16, max AB: about 1,200-1,500 ft
    assert 220.0 < r["velocities/vt-fps"][i_lo] < 330.0
    # the pitch attitude on the ground never reaches the tail-strike angle (~12 deg)
    assert r["attitude/theta-deg"][wow > 0.5].max() < 12.0
    assert np.all(wow[i_lo + 240:] == 0.0)             # no bounce
    assert r["gear/gear-pos-norm"][-1] == 0.0          # retracted
    assert h[-1] > 4000.0 and r["velocities/h-dot-fps"][-1] > 100.0
