"""Where the FlightGear packets go and how often: receiver address, rates, defaults.

A receiver is given as ``"HOST:PORT"`` (FlightGear's ``native-fdm`` UDP
input).  :func:`parse_target` resolves and checks it, :func:`check_rate`
and :func:`check_speed` check the packet rate (Hz) and the replay speed
factor (recorded seconds per wall second) -- all before any packet is sent,
each with a one-line :class:`~pyjsb_highalpha.core.errors.InputError`.

>>> parse_target("127.0.0.1:5550")
('127.0.0.1', 5550)
>>> check_rate(30)
30.0
"""
from __future__ import annotations

import math
import socket

from pyjsb_highalpha.core.errors import InputError

__all__ = [
    "DEFAULT_HOST",
    "DEFAULT_PORT",
    "DEFAULT_TARGET",
    "DEFAULT_RATE_HZ",
    "JSBSIM_MAX_RATE_HZ",
    "parse_target",
    "check_rate",
    "check_speed",
]

#: Default receiver host: FlightGear on the same machine.
DEFAULT_HOST = "127.0.0.1"
#: Default receiver UDP port (the one of JSBSim's examples).
DEFAULT_PORT = 5550
#: ``DEFAULT_HOST:DEFAULT_PORT``.
DEFAULT_TARGET = f"{DEFAULT_HOST}:{DEFAULT_PORT}"
#: Default live output rate, packets per second of simulation time, Hz.
DEFAULT_RATE_HZ = 30.0
#: JSBSim's ``FGOutputType::SetRateHz`` clips an output rate to this, Hz.
JSBSIM_MAX_RATE_HZ = 1000.0


def parse_target(target) -> tuple[str, int]:
    """Validate a FlightGear receiver ``"HOST:PORT"`` and resolve the host.

    Parameters
    ----------
    target : str or (str, int)
        ``"HOST:PORT"`` (``HOST`` a name or IPv4 address, ``PORT`` 1..65535),
        or a ``(host, port)`` pair.

    Returns
    -------
    host : str
        The numeric IPv4 address the host resolves to (JSBSim's socket and
        FlightGear's native-fdm input are IPv4).
    port : int
        UDP port, 1..65535.

    Raises
    ------
    InputError
        Malformed target, port not an integer in 1..65535, host that does not
        resolve to an IPv4 address, or an address no UDP socket can be
        connected to (e.g. the broadcast address, an unroutable network).

    Examples
    --------
    >>> parse_target(("localhost", "6000"))
    ('127.0.0.1', 6000)
    """
    if isinstance(target, (tuple, list)) and len(target) == 2:
        host, port_s = str(target[0]), str(target[1])
        shown = f"{host}:{port_s}"
    else:
        shown = str(target).strip()
        if ":" not in shown:
            raise InputError(f"FlightGear target {shown!r}: expected HOST:PORT, e.g. {DEFAULT_TARGET}")
        host, port_s = shown.rsplit(":", 1)
        if host.startswith("[") and host.endswith("]"):
            host = host[1:-1]
    host = host.strip()
    if not host:
        raise InputError(f"FlightGear target {shown!r}: empty host (use {DEFAULT_HOST} for this machine)")
    try:
        port = int(port_s.strip())
    except ValueError:
        raise InputError(f"FlightGear target {shown!r}: port {port_s.strip()!r} is not an integer") from None
    if not 1 <= port <= 65535:
        raise InputError(f"FlightGear target {shown!r}: port {port} is out of range 1..65535")
    try:
        infos = socket.getaddrinfo(host, port, socket.AF_INET, socket.SOCK_DGRAM)
    except (socket.gaierror, UnicodeError) as exc:
        reason = getattr(exc, "strerror", None) or str(exc)
        raise InputError(f"FlightGear target {shown!r}: host {host!r} does not resolve to an IPv4 address "
                         f"({reason})") from None
    addr = infos[0][4][0]
    probe = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    try:
        probe.connect((addr, port))  # UDP connect sends nothing; checks routing and permissions
    except OSError as exc:
        raise InputError(f"FlightGear target {shown!r}: cannot send UDP to {addr}:{port} "
                         f"({exc.strerror or exc})") from None
    finally:
        probe.close()
    return addr, port


def _positive(value, what: str, unit: str, meaning: str) -> float:
    try:
        x = float(value)
    except (TypeError, ValueError):
        raise InputError(f"{what} {value!r} is not a number") from None
    if not math.isfinite(x) or x <= 0.0:
        shown = f"{x:g} {unit}" if unit else f"{x:g}"
        raise InputError(f"{what} {shown}: must be a finite number > 0 ({meaning})")
    return x


def check_rate(rate_hz, what: str = "FlightGear packet rate") -> float:
    """Return a packet rate as a float if it is finite and > 0 Hz.

    Parameters
    ----------
    rate_hz : float
        Packets per second, Hz.
    what : str
        What the value is (an option name such as ``"--fg-rate-hz"``), for the message.

    Returns
    -------
    float
        ``rate_hz``, Hz.

    Raises
    ------
    InputError
        Not a number, not finite, or <= 0, e.g.
        ``--fg-rate-hz 0 Hz: must be a finite number > 0 (packets per second)``.

    Examples
    --------
    >>> check_rate("60", "--fg-rate-hz")
    60.0
    """
    return _positive(rate_hz, what, "Hz", "packets per second")


def check_speed(speed, what: str = "replay speed") -> float:
    """Return a replay speed factor as a float if it is finite and > 0.

    Parameters
    ----------
    speed : float
        Recorded (simulation) seconds per wall second, dimensionless (1 = real
        time, 2 = twice as fast, 0.5 = half speed).
    what : str
        What the value is (``"--speed"`` on the command line), for the message.

    Returns
    -------
    float
        ``speed``.

    Raises
    ------
    InputError
        Not a number, not finite, or <= 0, e.g.
        ``--speed 0: must be a finite number > 0 (recorded seconds per wall second, 1 = real time)``.

    Examples
    --------
    >>> check_speed(0.5)
    0.5
    """
    return _positive(speed, what, "", "recorded seconds per wall second, 1 = real time")
