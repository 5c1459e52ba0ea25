"""``pyjsb-highalpha fly``: piloted real-time flight with all hooks (the desktop trainer).

Examples (README)::

    pyjsb-highalpha fly f16ha --fg 127.0.0.1:5550 --controls fg:5600
    pyjsb-highalpha fly td01_spin_correct_recovery --fg 127.0.0.1:5550 --controls joystick:my_stick.toml \\
        --instructor 8080 --record training-flights/
    pyjsb-highalpha fly cobra --controls none --duration 20          # the script flies itself, in real time
    pyjsb-highalpha fly flat_spin --motion 127.0.0.1:5700            # motion-platform cues, live

Starts from a script's initial state (running its events) or from an
aircraft's trimmed initial condition, paces the frames to the wall clock,
counts overruns, streams FGNetFDM to FlightGear, reads the pilot's controls
and shows the warning cues.  Guide: docs/trainer.md.
"""
from __future__ import annotations

import sys
from pathlib import Path

from pyjsb_highalpha.cli import common

__all__ = ["add_arguments", "command"]


def add_arguments(p) -> None:
    """Arguments of ``pyjsb-highalpha fly``.

    Parameters
    ----------
    p : argparse.ArgumentParser
        The sub-command's parser.
    """
    from pyjsb_highalpha.io.flightgear.target import DEFAULT_RATE_HZ

    p.add_argument("target", metavar="SCRIPT|AIRCRAFT",
                   help="script (path or name), training-database flight (scripts/training/), or aircraft")
    p.add_argument("--fg", metavar="HOST:PORT", default=None, help="FlightGear visual: stream FGNetFDM packets there")
    p.add_argument("--fg-rate-hz", metavar="HZ", type=float, default=DEFAULT_RATE_HZ, dest="fg_rate_hz",
                   help="FGNetFDM packets per second of simulation time")
    p.add_argument("--fg-props", metavar="HOST:PORT", default=None,
                   help="FlightGear's telnet property server (fgfs --props=PORT): show the cues on its screen")
    p.add_argument("--controls", metavar="SOURCE", default="none",
                   help="pilot controls: fg:PORT (FlightGear --native-ctrls), joystick[:MAPPING.toml], keyboard, "
                        "or none (the scenario flies itself)")
    p.add_argument("--instructor", metavar="PORT", type=int, default=None,
                   help="serve the instructor station (web page) on this local port")
    p.add_argument("--record", metavar="DIR", type=Path, default=None,
                   help="record the flight from the start into DIR (CSV + description; also the instructor's "
                        "recording folder; created when absent, its parent must exist)")
    p.add_argument("--motion", metavar="HOST:PORT", default=None,
                   help="motion platform: stream washout cues and actuator lengths there every frame (docs/motion.md)")
    p.add_argument("--duration", metavar="S", type=float, default=None,
                   help="simulation seconds to fly (default: to a script's end; an aircraft until Ctrl-C)")
    common.add_set(p)
    common.add_root(p)


def command(args) -> int:
    """Run ``pyjsb-highalpha fly``.

    Parameters
    ----------
    args : argparse.Namespace
        Parsed arguments.

    Returns
    -------
    int
        0 when the flight ended normally (duration reached, Ctrl-C, or a
        divergence, which is reported).
    """
    from pyjsb_highalpha.apps.trainer.fly import FGScreenMessages, fly
    from pyjsb_highalpha.apps.trainer.session import TrainerSession
    from pyjsb_highalpha.core.errors import InputError
    from pyjsb_highalpha.io.controls import open_controls, parse_controls
    from pyjsb_highalpha.io.flightgear.target import check_rate, parse_target

    parse_controls(args.controls)                                     # bad spec: one line, nothing started
    if args.fg is not None:
        parse_target(args.fg)
        check_rate(args.fg_rate_hz, "--fg-rate-hz")
    props = (parse_target(args.fg_props, "FlightGear property server", example="127.0.0.1:5501")
             if args.fg_props is not None else None)
    motion_to = (parse_target(args.motion, "motion target", example="127.0.0.1:5700")
                 if args.motion is not None else None)
    if args.record is not None:                                       # as run --out: the parent must exist
        common.out_folder(args.record, "--record")
    if args.duration is not None and not (args.duration > 0 and args.duration < float("inf")):
        raise InputError(f"--duration {args.duration:g}: must be a finite number of seconds > 0")
    if args.instructor is not None and not 1 <= args.instructor <= 65535:
        raise InputError(f"--instructor {args.instructor}: port out of range 1..65535")
    controls = open_controls(args.controls, stream=sys.stderr)     # a port in use, no joystick: nothing made yet
    try:
        session = TrainerSession(args.target, root=common.root(args), settings=common.settings(args),
                                 record_dir=args.record, flightgear=args.fg, fg_rate_hz=args.fg_rate_hz,
                                 stream=sys.stderr)
    except BaseException:
        controls.close()
        raise
    duration = args.duration
    if duration is None and session.script is not None:
        duration = max(session.sim.end_time - session.t_s, session.dt_s)
    server = None
    try:
        if args.instructor is not None:
            from pyjsb_highalpha.apps.trainer.instructor import InstructorServer

            try:
                server = InstructorServer(session, args.instructor)
                server.start()
            except InputError as exc:                                    # a port in use: one line, fly on
                print(f"{exc}; flying without the instructor station", file=sys.stderr, flush=True)
                server = None
            except OSError as exc:
                print(f"instructor station on port {args.instructor}: {exc.strerror or exc}; flying without it",
                      file=sys.stderr, flush=True)
                server = None
        messages = FGScreenMessages(*props) if props is not None else None
        motion = None
        if motion_to is not None:
            from pyjsb_highalpha.apps.trainer.motion_out import LiveMotionOutput

            motion = LiveMotionOutput(session, *motion_to)
        print(f"flying {session.flight} ({'until Ctrl-C' if duration is None else f'{duration:g} s'}), "
              f"controls {controls.name}" + (f", FlightGear {args.fg}" if args.fg else "")
              + (f", instructor http://127.0.0.1:{args.instructor}/" if server is not None else ""),
              file=sys.stderr, flush=True)
        stats = fly(session, controls=controls, duration_s=duration, messages=messages, stream=sys.stderr,
                    end_on_divergence=server is None, on_frame=motion)
        if motion is not None:
            print(motion.summary(), file=sys.stderr)
        if messages is not None and messages.error:
            print(f"{messages.error}; cues were not shown in FlightGear", file=sys.stderr)
    finally:
        session.close()
        controls.close()
        if server is not None:
            stop = getattr(server, "stop", None)
            if stop is not None:
                stop()
    print(stats.summary(), file=sys.stderr)
    return 0
