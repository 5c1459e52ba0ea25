"""Live FlightGear output of a running FDM, through JSBSim's own ``FLIGHTGEAR`` output type.

JSBSim encodes the FGNetFDM v24 packets itself (``FGOutputFG``).  The package
ships the output directive ``pyjsb_highalpha/io/flightgear/data/flightgear_output.xml``
(:data:`TEMPLATE`, a valid stand-alone directive for stock JSBSim);
:func:`live_output_directive` writes a copy with the host, port and rate
filled in, and :func:`attach_live_output` loads it into an FDM.  Pacing a run
to the wall clock is the runner's job
(:class:`pyjsb_highalpha.sim.pacing.RealtimePacer`).

Sending never stops or slows the simulation: JSBSim reports a failed send
(receiver gone, ``ECONNREFUSED``) through its logger and carries on.
"""
from __future__ import annotations

import math
import os
import tempfile
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from importlib import resources
from pathlib import Path

from pyjsb_highalpha.core.errors import InputError, ModelLoadError
from pyjsb_highalpha.io.flightgear.target import DEFAULT_RATE_HZ, JSBSIM_MAX_RATE_HZ, check_rate, parse_target

__all__ = ["TEMPLATE", "live_output_directive", "LiveOutput", "attach_live_output"]

#: Output-directive template shipped with the package (host 127.0.0.1, port 5550, 30 Hz).
TEMPLATE: Path = Path(str(resources.files("pyjsb_highalpha.io.flightgear") / "data" / "flightgear_output.xml"))


def live_output_directive(host: str, port: int, rate_hz: float = DEFAULT_RATE_HZ, *,
                          directory: str | os.PathLike | None = None) -> Path:
    """Write a filled-in copy of the FlightGear output-directive template.

    Parameters
    ----------
    host : str
        Receiver address, as returned by :func:`~pyjsb_highalpha.io.flightgear.target.parse_target`.
    port : int
        Receiver UDP port, 1..65535.
    rate_hz : float
        Packets per second of simulation time, Hz (JSBSim rounds it to a whole
        number of frames and clips it to 1000 Hz).
    directory : path-like, optional
        Where to write the file (default: the system temporary folder).

    Returns
    -------
    pathlib.Path
        The new directive file (the caller deletes it once JSBSim has read it,
        i.e. after ``fdm.set_output_directive(str(path))``).

    Raises
    ------
    InputError
        Port out of range, rate not a finite number > 0 Hz.
    ModelLoadError
        The shipped template is not a JSBSim ``FLIGHTGEAR`` output directive.

    Examples
    --------
    >>> path = live_output_directive("127.0.0.1", 6000, 25.0)
    >>> ET.parse(path).getroot().get("port")
    '6000'
    >>> path.unlink()
    """
    port = int(port)
    if not 1 <= port <= 65535:
        raise InputError(f"FlightGear port {port} is out of range 1..65535")
    rate = check_rate(rate_hz)
    tree = ET.parse(TEMPLATE)
    out = tree.getroot()
    if out.tag != "output" or out.get("type") != "FLIGHTGEAR":
        raise ModelLoadError(f"{TEMPLATE}: not a JSBSim FLIGHTGEAR output directive")
    out.set("name", str(host))
    out.set("port", str(port))
    out.set("protocol", "UDP")
    out.set("rate", repr(min(rate, JSBSIM_MAX_RATE_HZ)))
    fd, name = tempfile.mkstemp(prefix="pyjsb-highalpha-fg-", suffix=".xml", dir=directory)
    with os.fdopen(fd, "wb") as fh:
        tree.write(fh, encoding="utf-8", xml_declaration=True)
    return Path(name)


@dataclass(frozen=True)
class LiveOutput:
    """A FlightGear live output attached to an FDM (returned by :func:`attach_live_output`).

    Attributes
    ----------
    host : str
        Receiver IPv4 address.
    port : int
        Receiver UDP port.
    rate_hz : float
        Requested rate, packets per second of simulation time, Hz.
    effective_rate_hz : float
        Rate JSBSim actually uses, Hz: ``1 / (dt * n)`` with ``n`` the whole
        number of frames between packets (``FGOutputType::SetRateHz``).
    dt : float
        Integration time step at attachment, s.
    """

    host: str
    port: int
    rate_hz: float
    effective_rate_hz: float
    dt: float

    @property
    def target(self) -> str:
        """The receiver as ``"HOST:PORT"``."""
        return f"{self.host}:{self.port}"


def attach_live_output(fdm, target, rate_hz: float = DEFAULT_RATE_HZ) -> LiveOutput:
    """Make a loaded FDM stream FGNetFDM v24 packets to FlightGear.

    Call after the model or script is loaded and the time step is set (JSBSim
    turns the rate into a frame count with the current ``dt``), before
    ``fdm.run_ic()``; the first packet goes out at ``run_ic``.  The target and
    rate are checked before anything is attached.

    Parameters
    ----------
    fdm : jsbsim.FGFDMExec
        Loaded FDM.
    target : str or (str, int)
        ``"HOST:PORT"`` of the receiver (see
        :func:`~pyjsb_highalpha.io.flightgear.target.parse_target`).
    rate_hz : float
        Packets per second of simulation time, Hz (at most one per frame).

    Returns
    -------
    LiveOutput
        Receiver, requested and effective rate.

    Raises
    ------
    InputError
        Bad target or rate.
    ModelLoadError
        JSBSim refused the directive, or the FDM has no valid time step.
    """
    host, port = parse_target(target)
    rate = check_rate(rate_hz)
    dt = float(fdm.get_delta_t())
    if not (math.isfinite(dt) and dt > 0):
        raise ModelLoadError(f"cannot attach FlightGear output: the FDM time step is {dt!r} s")
    rate = min(rate, JSBSIM_MAX_RATE_HZ, 1.0 / dt)
    frames = max(1, int(0.5 + 1.0 / (dt * rate)))
    path = live_output_directive(host, port, rate)
    try:
        ok = fdm.set_output_directive(str(path))
    finally:
        path.unlink(missing_ok=True)
    if not ok:
        raise ModelLoadError(f"JSBSim refused the FlightGear output directive for {host}:{port}")
    return LiveOutput(host, port, float(rate_hz), 1.0 / (dt * frames), dt)
