"""The trainer's real-time loop: pacing, overruns, controls in, FlightGear out, cues on screen.

Each pass of :func:`fly`:

1. reads the control source (:mod:`pyjsb_highalpha.io.controls`: every waiting
   FGNetCtrls packet, the joystick, the keys) and puts the cockpit inceptors
   there (:meth:`TrainerSession.apply_inputs <pyjsb_highalpha.apps.trainer.session.TrainerSession.apply_inputs>`);
2. steps the session one frame (queued instructor commands first; JSBSim's
   ``FLIGHTGEAR`` output sends the FGNetFDM packet inside the frame);
3. waits until the frame is due on the wall clock
   (:class:`~pyjsb_highalpha.sim.pacing.RealtimePacer`, one anchor per segment,
   so sleep overshoots never add up).  A frame that is finished after its due
   time is an *overrun* (counted; the pacer catches up without sleeping, and
   re-anchors after falling more than 1 s behind);
4. when the cue text changes, shows it on FlightGear's screen through its
   property server (:class:`FGScreenMessages`).

While frozen the loop idles one frame time per pass and the schedule is
re-anchored on resume; a reset (simulation time going back) starts a new
segment.  The pacing error is measured over the flown segments:
``wall time / (simulation time / speed) - 1``.

A frame of f16ha with all hooks costs ~0.05-0.3 ms on this machine against a
budget of dt = 8.3 ms, so the loop sleeps most of the time.
"""
from __future__ import annotations

import math
import socket
import threading
import time
from dataclasses import dataclass
from typing import Callable

import numpy as np

from pyjsb_highalpha.core.errors import InputError
from pyjsb_highalpha.core.results import TableResult
from pyjsb_highalpha.sim.pacing import RealtimePacer

__all__ = ["FlyStats", "FGScreenMessages", "fly"]


@dataclass
class FlyStats(TableResult):
    """What a real-time flight achieved (a one-row result table).

    Attributes
    ----------
    frames : int
        Frames flown.
    sim_s : float
        Simulation time flown (frozen time excluded), s.
    wall_s : float
        Wall time of the flown segments, s.
    pacing_error : float
        ``wall_s / (sim_s / speed) - 1`` (0 = exact real time; 0.01 = 1 % slow).
    overruns : int
        Frames finished after their due wall time.
    resyncs : int
        Re-anchorings after falling more than 1 s behind.
    max_lag_s : float
        Largest lag behind the schedule, s.
    controls_received : int
        Control readings accepted.
    controls_malformed : int
        Control readings rejected (malformed packets, unmapped keys).
    speed : float
        Simulation seconds per wall second asked for.
    """

    frames: int = 0
    sim_s: float = 0.0
    wall_s: float = 0.0
    pacing_error: float = math.nan
    overruns: int = 0
    resyncs: int = 0
    max_lag_s: float = 0.0
    controls_received: int = 0
    controls_malformed: int = 0
    speed: float = 1.0

    def as_dict(self) -> dict[str, np.ndarray]:
        """One row: every attribute.

        Returns
        -------
        dict of str to numpy.ndarray
        """
        return {k: np.array([getattr(self, k)]) for k in self.__dataclass_fields__}

    def summary(self) -> str:
        """One line for the terminal.

        Returns
        -------
        str
        """
        return (f"flew {self.frames} frames, {self.sim_s:.1f} s simulated in {self.wall_s:.1f} s wall "
                f"(pacing error {100 * self.pacing_error:+.3f} %), {self.overruns} overrun(s), "
                f"{self.resyncs} resync(s), max lag {1e3 * self.max_lag_s:.1f} ms, controls "
                f"{self.controls_received} received / {self.controls_malformed} malformed")


class FGScreenMessages:
    """Show text on FlightGear's screen through its telnet property server (``fgfs --props=PORT``).

    Sets ``/sim/messages/copilot`` (FlightGear's screen shows and speaks it)
    with the property server's ``set`` command.  A server that is not there,
    or goes away, is reported once in one line and messages stop; the flight
    goes on.

    Parameters
    ----------
    host : str
        FlightGear's address.
    port : int
        Its ``--props`` port.
    timeout_s : float
        Connection timeout, s.
    property : str
        The property to set.

    Attributes
    ----------
    sent : int
        Messages sent.
    error : str
        Why messages stopped ('' while they work).
    """

    def __init__(self, host: str, port: int, *, timeout_s: float = 0.5, property: str = "/sim/messages/copilot"):
        self.host, self.port, self.prop = host, int(port), property
        self.sent = 0
        self.error = ""
        self._sock = None
        self._timeout = timeout_s

    def send(self, text: str) -> bool:
        """Show one line.

        Parameters
        ----------
        text : str
            The message (newlines folded).

        Returns
        -------
        bool
            False once the server could not be reached (then never retried).
        """
        if self.error:
            return False
        line = " ".join(str(text).split()) or " "
        try:
            if self._sock is None:
                self._sock = socket.create_connection((self.host, self.port), timeout=self._timeout)
            self._sock.sendall(f"set {self.prop} {line}\r\n".encode("utf-8", "replace"))
            self.sent += 1
            return True
        except OSError as exc:
            self.error = f"FlightGear property server {self.host}:{self.port}: {exc.strerror or exc}"
            self.close()
            return False

    def close(self) -> None:
        """Close the connection."""
        if self._sock is not None:
            try:
                self._sock.close()
            finally:
                self._sock = None


def fly(session, *, controls=None, duration_s: float | None = None, speed: float = 1.0, messages=None,
        stop: threading.Event | None = None, on_frame: Callable | None = None, stream=None,
        end_on_divergence: bool = True,
        clock: Callable[[], float] = time.perf_counter, sleep: Callable[[float], None] = time.sleep) -> FlyStats:
    """Fly a session in real time until ``duration_s`` of simulation time, ``stop``, or Ctrl-C.

    Parameters
    ----------
    session : TrainerSession
        The flight.
    controls : ControlSource, optional
        Where the pilot's inceptors come from (``None``: the scenario flies itself).
    duration_s : float, optional
        Simulation time to fly, s (``None``: until ``stop`` or Ctrl-C).
    speed : float
        Simulation seconds per wall second (1 = real time).
    messages : FGScreenMessages, optional
        Where the cues go on FlightGear's screen.
    stop : threading.Event, optional
        Set it to end the loop (from another thread).
    on_frame : callable, optional
        Called after every flown frame with the session (tests, measurements).
    stream : file, optional
        Where a changed cue and the notices are printed (``None``: silent).
    end_on_divergence : bool
        End the loop when the flight diverges (else it idles, frozen, until
        the instructor resets or loads a flight).
    clock : callable
        Monotonic clock, s (injectable for tests).
    sleep : callable
        Sleep function, s (injectable for tests).

    Returns
    -------
    FlyStats

    Raises
    ------
    InputError
        ``duration_s`` not a finite number > 0, or a bad ``speed``.
    """
    if duration_s is not None and not (math.isfinite(duration_s) and duration_s > 0):
        raise InputError(f"--duration {duration_s!r} s: must be a finite number > 0")
    pacer = RealtimePacer(speed, clock=clock, sleep=sleep)
    st = FlyStats(speed=pacer.speed)
    if controls is not None and controls.name != "none":
        session.set_piloted(True)
    dt = session.dt_s
    seg = None                      # (wall, sim) at the first frame of the segment
    last = None                     # (wall, sim) of the last flown frame
    flown = 0.0
    cue = None

    def close_segment():
        nonlocal seg, last
        if seg is not None and last is not None:
            st.wall_s += last[0] - seg[0]
            st.sim_s += last[1] - seg[1]
        seg = last = None

    try:
        while stop is None or not stop.is_set():
            if controls is not None:
                inp = controls.poll()
                if inp is not None:
                    session.apply_inputs(inp)
            t_before = session.t_s
            if not session.step():
                if end_on_divergence and session.diverged:
                    break
                close_segment()
                pacer.reset()
                sleep(dt / pacer.speed)
                continue
            t = session.t_s
            if t < t_before:                       # reset / load: a new segment
                close_segment()
                pacer.reset()
            st.frames += 1
            if t > t_before:
                flown += t - t_before
            due = pacer.target(t)
            pacer.wait(t)
            now = clock()
            if due is not None and now - due > 0.0 and pacer.lag > 0.0:
                st.overruns += 1
                session.overruns = st.overruns
                st.max_lag_s = max(st.max_lag_s, pacer.lag)
            if seg is None:                # from the schedule's anchor (the pacer's own clock reading),
                seg = (pacer.target(t), t)  # so that a stall before `now` cannot shorten the segment
            last = (now, t)
            snap_cue = session.cues.cues
            text = snap_cue.guidance or snap_cue.regime
            if text != cue:
                cue = text
                if messages is not None:
                    messages.send(text)
                if stream is not None:
                    print(f"[{t:7.2f} s] {text}", file=stream, flush=True)
            if on_frame is not None:
                on_frame(session)
            if duration_s is not None and flown >= duration_s - 0.5 * dt:
                break
    except KeyboardInterrupt:
        pass
    finally:
        close_segment()
        st.resyncs = pacer.resyncs
        if controls is not None:
            st.controls_received = controls.received
            st.controls_malformed = controls.malformed
        if st.sim_s > 0:
            st.pacing_error = st.wall_s / (st.sim_s / pacer.speed) - 1.0
    return st
