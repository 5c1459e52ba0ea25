"""FlightGear output: a live FGNetFDM stream from a run, and the replay of a recorded CSV.

FlightGear's ``native-fdm`` input reads FGNetFDM packets over UDP: one
fixed-layout, big-endian C structure per frame (protocol version 24, 408
bytes).  The package is split by concept:

:mod:`~pyjsb_highalpha.io.flightgear.target`
    The receiver ``HOST:PORT`` (:func:`parse_target`), packet rate and replay
    speed checks (:func:`check_rate`, :func:`check_speed`), defaults; a
    receiver that refuses the packets (:class:`RefusalWatch`).
:mod:`~pyjsb_highalpha.io.flightgear.packet`
    The FGNetFDM v24 fields and units: :func:`fdm_fields` converts recorded
    states (JSBSim properties) to them, surfaces normalised by the aircraft's
    travel (:func:`surface_travels`); :func:`encode_fdm` builds a packet.
:mod:`~pyjsb_highalpha.io.flightgear.live`
    JSBSim's own ``FLIGHTGEAR`` output: :func:`attach_live_output` loads the
    shipped directive (:data:`TEMPLATE`, filled in by
    :func:`live_output_directive`) into an FDM.
:mod:`~pyjsb_highalpha.io.flightgear.recording`
    :func:`read_recording`: the replay columns of a recorded CSV, checked;
    :func:`infer_aircraft`: the aircraft that flew it, told by its columns
    (:func:`aircraft_signature`: the extras every run of an aircraft records).
:mod:`~pyjsb_highalpha.io.flightgear.player`
    :func:`replay`: one packet per row at the recorded times divided by
    ``speed``; :class:`ReplayStats`.

Pacing a *run* to the wall clock is the simulation's business
(:class:`pyjsb_highalpha.sim.pacing.RealtimePacer`); the command line is
``pyjsb-highalpha replay`` (:mod:`pyjsb_highalpha.cli.replay`) and
``pyjsb-highalpha run --fg HOST:PORT``.  See ``docs/flightgear.md``.
"""
from __future__ import annotations

_LAZY = {
    "TEMPLATE": "live",
    "LiveOutput": "live",
    "attach_live_output": "live",
    "live_output_directive": "live",
    "DEG": "packet",
    "FG_NET_FDM_VERSION": "packet",
    "FPS_TO_KT": "packet",
    "FT_TO_M": "packet",
    "G0_FPS2": "packet",
    "PACKET_SIZE": "packet",
    "REPLAY_OPTIONAL_COLUMNS": "packet",
    "REPLAY_REQUIRED_COLUMNS": "packet",
    "SURFACE_ROLES": "packet",
    "check_encoder": "packet",
    "encode_fdm": "packet",
    "fdm_fields": "packet",
    "surface_columns": "packet",
    "surface_travels": "packet",
    "Recording": "recording",
    "read_recording": "recording",
    "recorded_columns": "recording",
    "aircraft_signature": "recording",
    "infer_aircraft": "recording",
    "AircraftMatch": "recording",
    "ReplayStats": "player",
    "replay": "player",
    "DEFAULT_HOST": "target",
    "DEFAULT_PORT": "target",
    "DEFAULT_RATE_HZ": "target",
    "DEFAULT_TARGET": "target",
    "JSBSIM_MAX_RATE_HZ": "target",
    "check_rate": "target",
    "check_speed": "target",
    "parse_target": "target",
    "REFUSAL_ERRNOS": "target",
    "is_refusal": "target",
    "RefusalWatch": "target",
    "receiver_hint": "target",
}


def __getattr__(name):
    # lazy re-exports: importing the package (e.g. for its target checks) loads no packet code
    mod = _LAZY.get(name)
    if mod is None:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    from importlib import import_module

    return getattr(import_module(f"{__name__}.{mod}"), name)


#: the public API: every re-exported name
__all__ = list(_LAZY)
