"""``pyjsb-highalpha cues``: motion-platform cues of a recorded flight (classical washout + hexapod).

::

    pyjsb-highalpha cues FLIGHT.csv [--plot FILE] [--out FILE.csv] [--udp HOST:PORT]
                         [--udp-rate-hz HZ] [--speed X] [--quiet]

Runs the classical washout (Reid & Nahon 1985,
:mod:`pyjsb_highalpha.physics.washout`) over the specific force and the body
rates at the pilot's seat of a recorded run, solves the inverse kinematics of
the default hexapod (:mod:`pyjsb_highalpha.physics.stewart`), and prints the
largest excursion per axis against its limit and the actuator lengths
against the stroke.  ``--out`` writes the cue table, ``--plot`` the figure,
``--udp`` streams the commands as motion packets
(:mod:`pyjsb_highalpha.io.motion`) paced to the wall clock.  Every output
and option is checked before the flight is read.  A ``--udp`` receiver that
refuses the packets (nothing listens on the port) is an error, as for
``replay``: the stream stops once it has refused them for 2 s, and the
command ends with one line saying how many were refused (exit status 2).
"""
from __future__ import annotations

__all__ = ["add_arguments", "command"]

#: default packet rate of ``--udp``, Hz
_DEFAULT_UDP_RATE_HZ = 60.0
#: the stream stops when the receiver has refused the packets this long, wall s
_GIVE_UP_S = 2.0
#: a motion target shown in messages
_EXAMPLE = "127.0.0.1:5700"


def add_arguments(p) -> None:
    """Arguments of ``cues``.

    Parameters
    ----------
    p : argparse.ArgumentParser
        The ``cues`` parser.
    """
    from pyjsb_highalpha.cli import common

    p.add_argument("csv", metavar="FLIGHT.csv", help="recorded run (needs the n-pilot load factors and p, q, r)")
    common.add_plot(p)
    common.add_out(p, help="CSV of the cues (seat inputs, platform pose and cue, actuator lengths per frame)")
    p.add_argument("--udp", metavar="HOST:PORT", default=None,
                   help="stream the platform commands over UDP (116-byte little-endian packets, docs/motion.md)")
    p.add_argument("--udp-rate-hz", metavar="HZ", type=float, default=_DEFAULT_UDP_RATE_HZ, dest="udp_rate_hz",
                   help="at most HZ packets per second of flight time, Hz")
    p.add_argument("--speed", metavar="X", type=float, default=1.0,
                   help="with --udp: recorded seconds per wall second, > 0 (1 = real time)")
    p.add_argument("--quiet", action="store_true", help="print nothing on success")


def _stream(cues, host, port, rate_hz, speed, *, clock=None, sleep=None):
    """Send the cues paced to the wall clock; (packets sent, send errors, refused, last error, gave up)."""
    import time

    import numpy as np

    from pyjsb_highalpha.io.flightgear.target import RefusalWatch
    from pyjsb_highalpha.io.motion import FLAG_EXCURSION, FLAG_STROKE, MotionCommand, MotionSender
    from pyjsb_highalpha.sim.pacing import RealtimePacer

    clock = clock or time.perf_counter
    t = cues.data["t_s"]
    pose, legs = cues.pose(), cues.legs()
    lim = cues.limits.as_array()
    pl = cues.platform
    pacer = RealtimePacer(speed, clock=clock, sleep=sleep or time.sleep)
    watch = RefusalWatch(_GIVE_UP_S)
    next_t = -np.inf
    frame = 0
    gave_up = False
    with MotionSender(host, port) as sender:
        for k in range(len(t)):
            if t[k] + 1e-9 < next_t:
                continue
            next_t = t[k] + 1.0 / rate_hz
            flags = (FLAG_EXCURSION if np.any(np.abs(pose[k]) > lim) else 0) | \
                    (FLAG_STROKE if np.any((legs[k] < pl.stroke_min_m) | (legs[k] > pl.stroke_max_m)) else 0)
            pacer.wait(float(t[k]))
            refused = sender.refused
            sender.send(MotionCommand(frame=frame, time_s=float(t[k]), pose=tuple(pose[k]), legs_m=tuple(legs[k]),
                                      flags=flags))
            frame += 1
            if sender.refused > refused and watch.refused(clock()):
                gave_up = True
                break
        return sender.packets_sent, sender.send_errors, sender.refused, sender.last_error, gave_up


def command(args) -> int:
    """Run ``cues``; print the excursions and the stroke check.

    Parameters
    ----------
    args : argparse.Namespace
        Parsed :func:`add_arguments` options.

    Returns
    -------
    int
        0 (errors are raised as :class:`~pyjsb_highalpha.core.errors.HighAlphaError`,
        a ``--udp`` receiver that refused packets included).
    """
    from pyjsb_highalpha.cli import common
    from pyjsb_highalpha.core.errors import HighAlphaError
    from pyjsb_highalpha.io.flightgear.target import check_rate, check_speed, parse_target
    from pyjsb_highalpha.physics.washout import motion_cues
    from pyjsb_highalpha.sim.result import Result

    out = common.out_path(args.out)
    plot = common.plot_path(args.plot)
    target = None
    if args.udp is not None:
        rate = check_rate(args.udp_rate_hz, "--udp-rate-hz")
        speed = check_speed(args.speed, "--speed")
        target = parse_target(args.udp, "--udp", example=_EXAMPLE)
    run = Result.from_csv(args.csv)
    cues = motion_cues(run, source=str(args.csv))
    if out is not None:
        cues.to_csv(out)
    if plot is not None:
        cues.plot(plot)
    if target is not None:
        sent, errors, refused, last, gave_up = _stream(cues, target[0], target[1], rate, speed)
        if refused:
            where = f"--udp {target[0]}:{target[1]}"
            if gave_up:
                raise HighAlphaError(f"{where} refused the motion packets for {_GIVE_UP_S:g} s ({last}): nothing "
                                     f"listens there (is the platform's receiver running?); stopped after {sent} "
                                     f"packets" + _wrote(out, plot))
            raise HighAlphaError(f"{where} refused {refused} of the {sent + errors} motion packets ({last}): nothing "
                                 f"listened there for all or part of the stream (is the platform's receiver "
                                 f"running?)" + _wrote(out, plot))
    if not args.quiet:
        peak, ratio = cues.max_excursion(), cues.excursion_ratio()
        units = {"surge_m": "m", "sway_m": "m", "heave_m": "m", "roll_deg": "deg", "pitch_deg": "deg",
                 "yaw_deg": "deg"}
        parts = [f"{k.rsplit('_', 1)[0]} {peak[k]:.3g} {units[k]} ({100 * ratio[k]:.0f} %)" for k in peak]
        st = cues.stroke()
        print(f"cues of {args.csv}: {common.count(len(cues), 'frame')}, largest excursion (of its limit): "
              + ", ".join(parts))
        print(f"actuators {st.min_length_m:.3f}..{st.max_length_m:.3f} m in stroke "
              f"{cues.platform.stroke_min_m:.3f}..{cues.platform.stroke_max_m:.3f} m"
              + ("" if st.ok else
                 f", {common.count(st.frames_out, 'frame')} OUT OF STROKE (actuator {st.worst_actuator})")
              + ("; within every limit" if cues.within_limits else "; LIMITS EXCEEDED"))
        if target is not None:
            err = f", {common.count(errors, 'send error')} ({last})" if errors else ""   # transient errors only (refusals fail)
            print(f"sent {common.count(sent, 'motion packet')} to {target[0]}:{target[1]}{err}")
        for path in (out, plot):
            if path is not None:
                print(f"wrote {path}")
    return 0


def _wrote(out, plot) -> str:
    files = [str(p) for p in (out, plot) if p is not None]
    return f"; wrote {', '.join(files)}" if files else ""
