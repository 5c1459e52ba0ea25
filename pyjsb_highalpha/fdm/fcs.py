"""Flight-control system properties (systems/fcs-highalpha.xml) and their limits.

The spin prevention and recovery system's user switches (``systems/spin-recovery.xml``) are
declared here too, so that every run checks their bounds, whatever else was imported.

The FCS itself is JSBSim XML (``systems/fcs-highalpha.xml`` with the aircraft
parameters in ``aircraft/f16ha/Systems/fcs-f16ha-params.xml``); this module
declares, once, the properties the Python side reads or writes (pilot inputs,
mode switches, auxiliary surface commands of the spin-recovery and
pitch-rocking systems, surface positions).  The surface limits are the
aircraft's: :class:`pyjsb_highalpha.aircraft.AircraftSpec` reads them from its XML.  See ``docs/fcs.md`` for the control laws and sign conventions.

Sign conventions (NASA TP-1538): positive horizontal tail = trailing edge
down = nose-down moment (+1 stick = full nose-down tail, aft stick negative); positive
aileron = left roll (dCl_a20 < 0); positive rudder = nose-left yaw
(dCn_r30 < 0).
"""
from __future__ import annotations

from pyjsb_highalpha.core.properties import declare

__all__ = [
    "ELEVATOR_CMD",
    "AILERON_CMD",
    "RUDDER_CMD",
    "THROTTLE_CMD",
    "ELEVATOR_AUX",
    "AILERON_AUX",
    "RUDDER_AUX",
    "DIRECT_MODE",
    "PITCH_OVERRIDE",
    "ELEVATOR_POS",
    "AILERON_POS",
    "RUDDER_POS",
    "LEF_POS",
    "ELEVATOR_CMD_DEG",
    "AILERON_CMD_DEG",
    "RUDDER_CMD_DEG",
    "LEF_CMD_DEG",
    "ALPHA_LIMIT",
    "NZ_LIMIT",
    "NZ_MIN",
    "PITCH_INTEGRATOR",
    "POWER_LEVEL",
    "ENGINE_THRUST",
    "GEAR_CMD",
    "GEAR_POS",
    "SPRS_ENABLED",
    "ROCK_INHIBIT",
    "ROCK_START",
]


def _d(name, unit, meaning, bounds=None):
    return declare(name, unit, meaning, bounds, owner="fcs")


# pilot inputs (JSBSim standard names)
ELEVATOR_CMD = _d("fcs/elevator-cmd-norm", "1", "pitch stick, +1 = full forward (full nose-down tail in DIRECT)", (-1.0, 1.0))
AILERON_CMD = _d("fcs/aileron-cmd-norm", "1", "roll stick, +1 = full positive aileron (left roll)", (-1.0, 1.0))
RUDDER_CMD = _d("fcs/rudder-cmd-norm", "1", "pedals, +1 = full positive rudder (nose left)", (-1.0, 1.0))
THROTTLE_CMD = _d("fcs/throttle-cmd-norm", "1", "throttle, 0 = idle, 0.77 = military, 1 = maximum afterburner", (0.0, 1.0))

# modes
DIRECT_MODE = _d("fcs/direct-mode", "1", "1 = DIRECT: inceptors straight to the surfaces, no feedback", (0.0, 1.0))
PITCH_OVERRIDE = _d("fcs/pitch-override", "1", "1 = manual pitch override: direct pitch, limiter bypassed", (0.0, 1.0))

# auxiliary commands (spin-recovery system, pitch rocking), summed before the actuators
ELEVATOR_AUX = _d("fcs/elevator-aux-cmd-deg", "deg", "additive tail command", (-50.0, 50.0))
AILERON_AUX = _d("fcs/aileron-aux-cmd-deg", "deg", "additive aileron command", (-43.0, 43.0))
RUDDER_AUX = _d("fcs/rudder-aux-cmd-deg", "deg", "additive rudder command", (-60.0, 60.0))

# surface commands (before the actuators) and positions (actuator outputs, read by the aero)
ELEVATOR_CMD_DEG = _d("fcs/elevator-cmd-deg", "deg", "tail command before the actuator (unclipped)")
AILERON_CMD_DEG = _d("fcs/aileron-cmd-deg", "deg", "aileron command before the actuator (unclipped)")
RUDDER_CMD_DEG = _d("fcs/rudder-cmd-deg", "deg", "rudder command before the actuator (unclipped)")
LEF_CMD_DEG = _d("fcs/lef-cmd-deg", "deg", "leading-edge-flap schedule output (within the flap limits)")
ELEVATOR_POS = _d("fcs/elevator-pos-deg", "deg", "horizontal tail position, + = trailing edge down")
AILERON_POS = _d("fcs/aileron-pos-deg", "deg", "aileron position, + = left roll")
RUDDER_POS = _d("fcs/rudder-pos-deg", "deg", "rudder position, + = nose left")
LEF_POS = _d("fcs/lef-pos-deg", "deg", "leading-edge flap position, + = down")

# limiter and pitch law
ALPHA_LIMIT = _d("fcs/limiter/alpha-limit-deg", "deg", "AoA limiter upper limit", (0.0, 90.0))
NZ_LIMIT = _d("fcs/limiter/nz-limit-g", "g", "g limiter positive limit", (1.0, 15.0))
NZ_MIN = _d("fcs/limiter/nz-min-g", "g", "g limiter negative limit", (-10.0, 1.0))
PITCH_INTEGRATOR = _d("fcs/pitch/integrator-deg", "deg", "integral part of the augmented pitch law")

# engine (aircraft/f16ha/Systems/f100-engine.xml)
POWER_LEVEL = _d("systems/engine/power-level-pct", "%", "engine power level P (S&L), 0..100", (0.0, 100.0))
ENGINE_THRUST = _d("propulsion/engine/thrust-lbs", "lbf", "engine thrust along body x")

# landing gear
GEAR_CMD = _d("gear/gear-cmd-norm", "1", "landing gear command, 1 = down", (0.0, 1.0))
GEAR_POS = _d("gear/gear-pos-norm", "1", "landing gear position, 1 = down and locked", (0.0, 1.0))

# spin prevention and recovery system (systems/spin-recovery.xml): the switches a run sets
SPRS_ENABLED = declare("systems/sprs/enabled", "1", "1: the automatic spin prevention/recovery system is on "
                       "(systems/spin-recovery.xml)", (0.0, 1.0), owner="sprs")
ROCK_INHIBIT = declare("systems/sprs/rocking-inhibit", "1", "1 = no pitch rocking at all (spin-recovery.xml)",
                       (0.0, 1.0), owner="sprs")
ROCK_START = declare("systems/sprs/rocking-start-s", "s",
                     "scheduled pitch rocking start time, -1 = none (spin-recovery.xml)", (-1.0, 1.0e6), owner="sprs")
