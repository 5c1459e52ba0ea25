"""FlightGear output: live FGNetFDM stream from a run, replay of a recorded CSV.

FlightGear's ``native-fdm`` input reads FGNetFDM packets over UDP: one
fixed-layout, big-endian C structure per frame (protocol version 24, 408
bytes; layout in FlightGear's ``src/Network/net_fdm.hxx``, sent by JSBSim's
``FGOutputFG``).  Two ways of producing them are provided here.

Live output
    JSBSim's own ``FLIGHTGEAR`` output type does the encoding.  The package
    ships the output directive ``pyjsb_highalpha/data/flightgear_output.xml``
    (a valid stand-alone directive for stock JSBSim); :func:`live_output_directive`
    writes a copy with the host, port and rate filled in, and
    :func:`attach_live_output` loads it into an FDM.  :class:`RealtimePacer`
    slows a run down to the wall clock so that the picture moves at true speed.

Replay
    :func:`replay` reads a recorded CSV (columns named by JSBSim properties,
    as written by ``pyjsb-highalpha run``), converts the states to FGNetFDM
    units (:func:`fdm_fields`) and sends one packet per row at the recorded
    times divided by ``speed``.  Packets are built by :func:`encode_fdm` with
    the FGNetFDM v24 structure of the ``flightgear-python`` package
    (``flightgear_python.fdm_v24.fdm_struct``, a maintained ``construct``
    description of the same header).

Units on the wire (``net_fdm.hxx`` and JSBSim ``FGOutputFG::SocketDataFill``):
longitude and geodetic latitude in rad (float64), altitude above sea level
in m (float64), height above ground in m, Euler angles phi/theta/psi, alpha
and beta in rad, Euler angle *rates* (not body rates) in rad/s, calibrated
airspeed in kt, climb rate and the NED and body velocities in ft/s, pilot
accelerations in ft/s^2, sideslip ball in deg, control surfaces normalised
to -1..1, and ``cur_time`` (uint32) which both the live output and the
replay fill with the simulation time in ms.

Sending never stops or slows the simulation: UDP send errors (for example
``ECONNREFUSED`` after the receiver went away, or a full socket buffer) are
counted and otherwise ignored.  All user input (target, speed, rate, CSV
columns and values) is checked before the first packet leaves.
"""
from __future__ import annotations

import argparse
import csv
import math
import os
import socket
import tempfile
import time
import xml.etree.ElementTree as ET
from dataclasses import asdict, dataclass, field
from importlib import resources
from pathlib import Path
from typing import Callable, Mapping

import numpy as np

from pyjsb_highalpha.core import properties as P
from pyjsb_highalpha.core.errors import InputError, ModelLoadError
from pyjsb_highalpha.core.properties import CORE

__all__ = [
    "FG_NET_FDM_VERSION",
    "PACKET_SIZE",
    "DEFAULT_HOST",
    "DEFAULT_PORT",
    "DEFAULT_RATE_HZ",
    "SURFACE_LIMITS_DEG",
    "REPLAY_REQUIRED_COLUMNS",
    "REPLAY_OPTIONAL_COLUMNS",
    "TEMPLATE",
    "parse_target",
    "check_rate",
    "live_output_directive",
    "LiveOutput",
    "attach_live_output",
    "RealtimePacer",
    "Recording",
    "read_recording",
    "fdm_fields",
    "encode_fdm",
    "ReplayStats",
    "replay",
    "add_live_arguments",
    "add_arguments",
    "command",
]

#: FGNetFDM protocol version sent by JSBSim's FLIGHTGEAR output and by :func:`replay`.
FG_NET_FDM_VERSION = 24
#: Size of one FGNetFDM v24 packet, bytes (FlightGear drops packets of any other length).
PACKET_SIZE = 408
#: Default receiver (FlightGear on the same machine, the port used in JSBSim's examples).
DEFAULT_HOST = "127.0.0.1"
DEFAULT_PORT = 5550
#: Default live output rate, packets per second of simulation time.
DEFAULT_RATE_HZ = 30.0
#: JSBSim's ``FGOutputType::SetRateHz`` clips the output rate to this.
_JSBSIM_MAX_RATE_HZ = 1000.0

#: Output-directive template shipped with the package.
TEMPLATE: Path = Path(str(resources.files("pyjsb_highalpha.io.flightgear") / "data" / "flightgear_output.xml"))

#: Surface travel used to normalise recorded deflections (deg) to FGNetFDM's
#: -1..1 when the CSV has no ``*-pos-norm`` column: stabilator +-25, aileron
#: +-21.5, rudder +-30, leading-edge flap 0..25 deg (UMN/NASA TP-1538 F-16
#: limits, see the README of the raw data folder, pyjsb_highalpha.core.paths.DATA_DIR).
SURFACE_LIMITS_DEG: dict[str, float] = {"elevator": 25.0, "aileron": 21.5, "rudder": 30.0, "lef": 25.0}

FT_TO_M = 0.3048  #: exact, international foot
FPS_TO_KT = 3600.0 / (1852.0 / FT_TO_M)  #: ft/s -> kt (1 kt = 1852 m/h)
G0_FPS2 = 9.80665 / FT_TO_M  #: standard gravity, ft/s^2 (JSBSim's StandardGravity)
DEG = math.pi / 180.0

# --------------------------------------------------------------------------
# properties read from recorded CSV columns (declared once; CORE ones reused)


from pyjsb_highalpha.fdm import fcs  # noqa: E402  (the FCS module declares the surface, throttle, thrust and gear properties)

def _d(name, unit, meaning, bounds=None):
    return P.declare(name, unit, meaning, bounds, owner="flightgear")


_H_DOT = _d("velocities/h-dot-fps", "ft/s", "rate of climb")
_V_NORTH = _d("velocities/v-north-fps", "ft/s", "velocity north, local NED frame")
_V_EAST = _d("velocities/v-east-fps", "ft/s", "velocity east, local NED frame")
_V_DOWN = _d("velocities/v-down-fps", "ft/s", "velocity down, local NED frame")
_VC = _d("velocities/vc-kts", "kt", "calibrated airspeed")
_PHIDOT = _d("velocities/phidot-rad_sec", "rad/s", "Euler roll-angle rate")
_THETADOT = _d("velocities/thetadot-rad_sec", "rad/s", "Euler pitch-angle rate")
_PSIDOT = _d("velocities/psidot-rad_sec", "rad/s", "Euler heading rate")
_AX = _d("accelerations/a-pilot-x-ft_sec2", "ft/s^2", "pilot-station acceleration, body x")
_AY = _d("accelerations/a-pilot-y-ft_sec2", "ft/s^2", "pilot-station acceleration, body y")
_AZ = _d("accelerations/a-pilot-z-ft_sec2", "ft/s^2", "pilot-station acceleration, body z")
_DE_DEG = fcs.ELEVATOR_POS
_DA_DEG = fcs.AILERON_POS
_DR_DEG = fcs.RUDDER_POS
_LEF_DEG = fcs.LEF_POS
_DE_NORM = _d("fcs/elevator-pos-norm", "1", "elevator deflection normalised to its travel")
_DAL_NORM = _d("fcs/left-aileron-pos-norm", "1", "left aileron deflection normalised")
_DAR_NORM = _d("fcs/right-aileron-pos-norm", "1", "right aileron deflection normalised")
_DR_NORM = _d("fcs/rudder-pos-norm", "1", "rudder deflection normalised")
_DF_NORM = _d("fcs/flap-pos-norm", "1", "trailing-edge flap deflection normalised")
_DSB_NORM = _d("fcs/speedbrake-pos-norm", "1", "speed brake deflection normalised")
_DSP_NORM = _d("fcs/spoiler-pos-norm", "1", "spoiler deflection normalised")
_TRIM = _d("fcs/pitch-trim-cmd-norm", "1", "pitch trim command")
_THROTTLE = fcs.THROTTLE_CMD
_N2 = _d("propulsion/engine/n2", "%", "engine high-pressure spool speed")
_THRUST = fcs.ENGINE_THRUST
_RUNNING = _d("propulsion/engine/set-running", "1", "engine running flag")
_FUEL_FLOW = _d("propulsion/engine/fuel-flow-rate-gph", "gal/h", "engine fuel flow")
_GEAR = fcs.GEAR_POS

#: Columns a CSV must have to be replayed (JSBSim property names).
REPLAY_REQUIRED_COLUMNS: tuple[str, ...] = tuple(str(p) for p in (
    CORE.TIME, CORE.LAT, CORE.LON, CORE.H, CORE.PHI, CORE.THETA, CORE.PSI,
    CORE.ALPHA_DEG, CORE.BETA_DEG, CORE.P, CORE.Q, CORE.R, CORE.VT))

#: Columns used when present (otherwise derived, or sent as FlightGear's "unknown").
REPLAY_OPTIONAL_COLUMNS: tuple[str, ...] = tuple(str(p) for p in (
    CORE.H_AGL, CORE.U, CORE.V, CORE.W, _V_NORTH, _V_EAST, _V_DOWN, _H_DOT, _VC,
    _PHIDOT, _THETADOT, _PSIDOT, _AX, _AY, _AZ, CORE.NX, CORE.NY, CORE.NZ,
    _DE_NORM, _DE_DEG, _DAL_NORM, _DAR_NORM, _DA_DEG, _DR_NORM, _DR_DEG, _DF_NORM, _LEF_DEG,
    _DSB_NORM, _DSP_NORM, _TRIM, _N2, _THRUST, _RUNNING, _FUEL_FLOW, _GEAR))


# --------------------------------------------------------------------------
# target, rate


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
        connected to (e.g. an unroutable network).
    """
    if isinstance(target, (tuple, list)) and len(target) == 2:
        host, port_s = str(target[0]), str(target[1])
        shown = f"{host}:{port_s}"
    else:
        shown = str(target).strip()
        if ":" not in shown:
            raise InputError(f"FlightGear target {shown!r}: expected HOST:PORT, e.g. 127.0.0.1:{DEFAULT_PORT}")
        host, port_s = shown.rsplit(":", 1)
        if host.startswith("[") and host.endswith("]"):
            host = host[1:-1]
    host = host.strip()
    if not host:
        raise InputError(f"FlightGear target {shown!r}: empty host (use 127.0.0.1 for this machine)")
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
        raise InputError(f"FlightGear target {shown!r}: host {host!r} does not resolve to an IPv4 address ({reason})") from None
    addr = infos[0][4][0]
    probe = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    try:
        probe.connect((addr, port))  # UDP connect sends nothing; checks routing and permissions
    except OSError as exc:
        raise InputError(f"FlightGear target {shown!r}: cannot send UDP to {addr}:{port} ({exc.strerror or exc})") from None
    finally:
        probe.close()
    return addr, port


def check_rate(rate_hz, what: str = "FlightGear output rate") -> float:
    """Return ``rate_hz`` as a float if it is a finite rate > 0 Hz, else :class:`InputError`."""
    try:
        r = float(rate_hz)
    except (TypeError, ValueError):
        raise InputError(f"{what} {rate_hz!r} is not a number") from None
    if not math.isfinite(r) or r <= 0.0:
        raise InputError(f"{what} {rate_hz!r} Hz: must be a finite number > 0")
    return r


# --------------------------------------------------------------------------
# live output through JSBSim's FLIGHTGEAR output type


def live_output_directive(host: str, port: int, rate_hz: float = DEFAULT_RATE_HZ, *,
                          directory: str | os.PathLike | None = None) -> Path:
    """Write a filled-in copy of the FlightGear output-directive template.

    Parameters
    ----------
    host : str
        Receiver address, as returned by :func:`parse_target`.
    port : int
        Receiver UDP port, 1..65535.
    rate_hz : float
        Packets per second of simulation time (JSBSim rounds it to a whole
        number of frames and clips it to 1000 Hz).
    directory : path-like, optional
        Where to write the file (default: the system temporary folder).

    Returns
    -------
    pathlib.Path
        The new directive file (the caller deletes it once JSBSim has read it,
        i.e. after ``fdm.set_output_directive(str(path))``).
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
    out.set("rate", repr(min(rate, _JSBSIM_MAX_RATE_HZ)))
    fd, name = tempfile.mkstemp(prefix="pyjsb-highalpha-fg-", suffix=".xml", dir=directory)
    with os.fdopen(fd, "wb") as fh:
        tree.write(fh, encoding="utf-8", xml_declaration=True)
    return Path(name)


@dataclass(frozen=True)
class LiveOutput:
    """A FlightGear live output attached to an FDM.

    Attributes
    ----------
    host : str
        Receiver IPv4 address.
    port : int
        Receiver UDP port.
    rate_hz : float
        Requested rate, packets per second of simulation time.
    effective_rate_hz : float
        Rate JSBSim actually uses: ``1 / (dt * n)`` with ``n`` the whole number
        of frames between packets (``FGOutputType::SetRateHz``).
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
        """``"HOST:PORT"``."""
        return f"{self.host}:{self.port}"


def attach_live_output(fdm, target, rate_hz: float = DEFAULT_RATE_HZ) -> LiveOutput:
    """Make a loaded FDM stream FGNetFDM v24 packets to FlightGear.

    Call after the model or script is loaded and the time step is set (JSBSim
    turns the rate into a frame count with the current ``dt``), before
    ``fdm.run_ic()``; the first packet goes out at ``run_ic``.

    Parameters
    ----------
    fdm : jsbsim.FGFDMExec
        Loaded FDM.
    target : str or (str, int)
        ``"HOST:PORT"`` of the receiver (see :func:`parse_target`).
    rate_hz : float
        Packets per second of simulation time.

    Returns
    -------
    LiveOutput

    Raises
    ------
    InputError
        Bad target or rate.
    ModelLoadError
        JSBSim refused the directive.
    """
    host, port = parse_target(target)
    rate = check_rate(rate_hz)
    dt = float(fdm.get_delta_t())
    if not (math.isfinite(dt) and dt > 0):
        raise ModelLoadError(f"cannot attach FlightGear output: the FDM time step is {dt!r} s")
    rate = min(rate, _JSBSIM_MAX_RATE_HZ, 1.0 / dt)
    frames = max(1, int(0.5 + 1.0 / (dt * rate)))
    path = live_output_directive(host, port, rate)
    try:
        ok = fdm.set_output_directive(str(path))
    finally:
        path.unlink(missing_ok=True)
    if not ok:
        raise ModelLoadError(f"JSBSim refused the FlightGear output directive for {host}:{port}")
    return LiveOutput(host, port, float(rate_hz), 1.0 / (dt * frames), dt)


class RealtimePacer:
    """Pace a loop so that simulation time tracks the wall clock.

    ``wait(t)`` sleeps until the wall time ``T0 + (t - t0) / speed``, where
    ``(t0, T0)`` is the anchor taken at the first call.  Every target is
    computed from the anchor, so sleep overshoots and slow frames never
    accumulate into a drift.  A loop that falls behind (slower than real
    time) runs unpaced; if it falls more than ``max_lag`` seconds behind, the
    anchor is moved to now instead of racing to catch up.

    Parameters
    ----------
    speed : float
        Simulation seconds per wall second (1 = real time), > 0.
    max_lag : float or None
        Re-anchor when behind by more than this many wall seconds (None: never).
    clock, sleep : callable
        Monotonic clock (s) and sleep function; injectable for tests.

    Attributes
    ----------
    lag : float
        How far behind the schedule the last call was, s (0 when on time).
    resyncs : int
        Number of re-anchorings after falling behind by more than ``max_lag``.
    slept : float
        Total time slept, s.
    """

    def __init__(self, speed: float = 1.0, *, max_lag: float | None = 1.0,
                 clock: Callable[[], float] = time.perf_counter, sleep: Callable[[float], None] = time.sleep):
        self.speed = check_rate(speed, "real-time speed factor")
        if max_lag is not None and not (math.isfinite(max_lag) and max_lag > 0):
            raise InputError(f"max_lag {max_lag!r} s: must be > 0 or None")
        self.max_lag = max_lag
        self._clock = clock
        self._sleep = sleep
        self._t0: float | None = None
        self._w0 = 0.0
        self.lag = 0.0
        self.resyncs = 0
        self.slept = 0.0

    def reset(self) -> None:
        """Forget the anchor; the next :meth:`wait` starts a new schedule."""
        self._t0 = None
        self.lag = 0.0

    def target(self, sim_time: float) -> float | None:
        """Wall-clock time (of ``clock``) at which ``sim_time`` is due, or None before the first call."""
        if self._t0 is None:
            return None
        return self._w0 + (sim_time - self._t0) / self.speed

    def wait(self, sim_time: float) -> float:
        """Sleep until ``sim_time`` is due; return the time slept, s."""
        now = self._clock()
        if self._t0 is None or sim_time < self._t0:
            self._t0, self._w0 = float(sim_time), now
            self.lag = 0.0
            return 0.0
        delay = self._w0 + (sim_time - self._t0) / self.speed - now
        if delay > 0.0:
            self._sleep(delay)
            self.slept += delay
            self.lag = 0.0
            return delay
        self.lag = -delay
        if self.max_lag is not None and self.lag > self.max_lag:
            self._t0, self._w0 = float(sim_time), now
            self.resyncs += 1
        return 0.0


# --------------------------------------------------------------------------
# recorded CSV


@dataclass
class Recording:
    """Columns of a recorded CSV needed for a replay.

    Attributes
    ----------
    path : pathlib.Path
        The CSV file.
    columns : dict of str to numpy.ndarray
        Required and available optional columns (JSBSim property names ->
        float64 arrays, one value per row), all finite.
    """

    path: Path
    columns: dict[str, np.ndarray] = field(default_factory=dict)

    @property
    def time(self) -> np.ndarray:
        """``simulation/sim-time-sec`` of every row, s."""
        return self.columns[str(CORE.TIME)]

    def __len__(self) -> int:
        return len(self.time)

    def to_pandas(self):
        """The columns as a :class:`pandas.DataFrame`."""
        import pandas as pd

        return pd.DataFrame(self.columns)


def read_recording(path) -> Recording:
    """Read and check the replay columns of a recorded CSV.

    The first non-comment line (lines starting with ``#`` are skipped) holds
    the column names (JSBSim property names); every later line one frame.
    Columns other than :data:`REPLAY_REQUIRED_COLUMNS` and
    :data:`REPLAY_OPTIONAL_COLUMNS` are ignored; an optional column that is
    NaN in every row (the runner writes a standard column the model lacks as
    NaN) counts as absent.

    Raises
    ------
    InputError
        Missing file, no header, missing required columns (all named), a
        non-numeric or non-finite value or wrong field count (file:line and
        column named), no data row, time going backwards, or a latitude
        outside [-90, 90] deg.
    """
    path = Path(path)
    if not path.is_file():
        raise InputError(f"replay: no such CSV file {str(path)!r}")
    try:
        fh = open(path, newline="", encoding="utf-8")
    except OSError as exc:
        raise InputError(f"replay: cannot read {path}: {exc.strerror or exc}") from None
    with fh:
        reader = csv.reader(fh)
        header = None
        for row in reader:
            if row and not row[0].lstrip().startswith("#") and any(c.strip() for c in row):
                header = [c.strip() for c in row]
                break
        if header is None:
            raise InputError(f"{path}: empty CSV, expected a header line of JSBSim property names")
        index = {name: i for i, name in enumerate(header)}
        missing = [c for c in REPLAY_REQUIRED_COLUMNS if c not in index]
        if missing:
            raise InputError(f"{path}: cannot replay, missing column(s) {', '.join(missing)} "
                             f"({len(missing)} of the {len(REPLAY_REQUIRED_COLUMNS)} required, "
                             f"see pyjsb_highalpha.io.flightgear._all.REPLAY_REQUIRED_COLUMNS)")
        wanted = [c for c in REPLAY_REQUIRED_COLUMNS + REPLAY_OPTIONAL_COLUMNS if c in index]
        cols = [index[c] for c in wanted]
        required = [c in REPLAY_REQUIRED_COLUMNS for c in wanted]
        ncol = len(header)
        data: list[list[float]] = []
        lines: list[int] = []
        for row in reader:
            line = reader.line_num
            if not row or (len(row) == 1 and not row[0].strip()) or row[0].lstrip().startswith("#"):
                continue
            if len(row) != ncol:
                raise InputError(f"{path}:{line}: {len(row)} fields, the header has {ncol}")
            vals = []
            for name, i, req in zip(wanted, cols, required):
                s = row[i].strip()
                try:
                    v = float(s)
                except ValueError:
                    raise InputError(f"{path}:{line}: column {name}: {s!r} is not a number") from None
                if math.isinf(v) or (req and math.isnan(v)):
                    raise InputError(f"{path}:{line}: column {name}: value {s} is not finite")
                vals.append(v)
            data.append(vals)
            lines.append(line)
    if not data:
        raise InputError(f"{path}: no data rows after the header")
    arr = np.asarray(data, dtype=float)
    columns = {}
    for j, name in enumerate(wanted):
        nan = np.isnan(arr[:, j])
        if nan.all():  # an optional column the recorded model did not have (written as NaN): absent
            continue
        if nan.any():
            k = int(np.argmax(nan))
            raise InputError(f"{path}:{lines[k]}: column {name}: value nan is not finite")
        columns[name] = arr[:, j].copy()
    t = columns[str(CORE.TIME)]
    back = np.nonzero(np.diff(t) < 0.0)[0]
    if back.size:
        k = int(back[0]) + 1
        raise InputError(f"{path}: {CORE.TIME} goes backwards at data row {k + 1} "
                         f"({t[k - 1]:g} s -> {t[k]:g} s)")
    lat = columns[str(CORE.LAT)]
    bad = np.nonzero(np.abs(lat) > 90.0)[0]
    if bad.size:
        k = int(bad[0])
        raise InputError(f"{path}: {CORE.LAT} = {lat[k]:g} deg at data row {k + 1} is outside [-90, 90]")
    return Recording(path, columns)


def _isa_sigma(h_ft: np.ndarray) -> np.ndarray:
    """Density ratio rho/rho0 of the 1976 US Standard Atmosphere below 65,617 ft.

    Troposphere: sigma = (T/T0)^(g0/(L R) - 1) with T = 518.67 - 0.00356616 h
    (deg R, h in ft), exponent 4.2559; isothermal layer above 36,089.24 ft:
    sigma = 0.297076 exp(-(h - 36089.24)/20806).  Altitudes are clipped to
    [-1000, 65617] ft.
    """
    h = np.clip(h_ft, -1000.0, 65617.0)
    tropo = (1.0 - 6.8755856e-6 * h) ** 4.2558797
    strato = 0.2970756 * np.exp(-(h - 36089.24) / 20806.0)
    return np.where(h <= 36089.24, tropo, strato)


def fdm_fields(columns: Mapping[str, np.ndarray], *, surface_limits_deg: Mapping[str, float] | None = None,
               num_engines: int = 1, lef_as_flaps: bool = False) -> dict[str, np.ndarray]:
    """Convert recorded states (JSBSim names and units) to FGNetFDM v24 fields.

    Parameters
    ----------
    columns : mapping of str to array
        At least :data:`REPLAY_REQUIRED_COLUMNS`; :data:`REPLAY_OPTIONAL_COLUMNS`
        are used when present.
    surface_limits_deg : mapping, optional
        Travel (deg) of ``elevator``, ``aileron``, ``rudder`` and ``lef`` used
        to normalise ``*-pos-deg`` columns when no ``*-pos-norm`` column is
        present (default :data:`SURFACE_LIMITS_DEG`).
    num_engines : int
        Engines to report (0..4); the recorded engine columns describe engine 0
        and are copied to all of them.
    lef_as_flaps : bool
        Send the leading-edge flap (``fcs/lef-pos-deg`` / its travel) in the
        flap fields when there is no ``fcs/flap-pos-norm`` column.  FGNetFDM v24
        has no leading-edge-flap field and JSBSim's live output sends the
        trailing-edge flap there (0 for ``f16ha``), so this is off by default
        to make replay and live output look the same.

    Returns
    -------
    dict of str to numpy.ndarray
        One array per field of ``flightgear_python.fdm_v24.fdm_struct`` that is
        not constant, keyed by that structure's field names; per-engine and
        per-wheel fields have shape ``(n, 4)`` / ``(n, 3)``.

    Notes
    -----
    Conversions (JSBSim ``FGOutputFG::SocketDataFill`` fills the same fields):

    * ``lat_rad``, ``lon_rad`` = deg * pi/180; ``alt_m`` = ``h-sl-ft`` * 0.3048;
      ``agl_m`` = ``h-agl-ft`` * 0.3048, or -9999 (FlightGear then computes the
      height above its own terrain) when the column is absent.
    * Euler rates (``velocities/phidot-rad_sec`` ... when recorded, else from
      the body rates, Stevens & Lewis eq. 1.4-4):
      thetadot = q cos(phi) - r sin(phi), psidot = (q sin(phi) + r cos(phi)) / cos(theta),
      phidot = p + psidot sin(theta); at cos(theta) = 0 the previous row's
      psidot/phidot are kept (as JSBSim's FGAuxiliary does).
    * Body velocities u, v, w: recorded ``velocities/u-fps``... or, without
      wind, u = V cos(alpha) cos(beta), v = V sin(beta), w = V sin(alpha) cos(beta).
      NED velocities: recorded ``velocities/v-north-fps``... or the body
      velocities rotated by the transpose of the 3-2-1 direction cosine matrix
      (Stevens & Lewis eq. 1.3-20).  Climb rate: ``velocities/h-dot-fps`` or
      -v_down.
    * Calibrated airspeed: ``velocities/vc-kts``, or the equivalent airspeed
      V sqrt(sigma) with the standard-atmosphere density ratio (compressibility
      ignored: an approximation, used only by FlightGear's airspeed indicator).
    * Pilot accelerations: ``accelerations/a-pilot-?-ft_sec2``, or
      ``accelerations/n-pilot-?-norm`` * g0 (g0 = 9.80665 m/s^2, JSBSim's
      ``n-pilot`` is the pilot acceleration divided by g0), else 0.
    * Surfaces, normalised to -1..1: the ``*-pos-norm`` columns, else deflection
      in deg / travel; left aileron = +da, right aileron = -da (antisymmetric);
      flaps = ``fcs/flap-pos-norm`` (or, with ``lef_as_flaps``, leading-edge
      flap / its travel), else 0.  With
      the NASA TP-1538 signs of ``f16ha`` (positive aileron = left roll) this is
      the normalisation of the model's own ``fcs/left-aileron-pos-norm`` and
      ``fcs/right-aileron-pos-norm`` (``systems/fcs-highalpha.xml``).
    * Engine: state running (2) from ``propulsion/engine/set-running``, or when
      N2 > 0 or thrust > 0, or (no engine column at all) assumed running;
      ``rpm`` carries N2 in % (FGNetFDM has no spool-speed field; JSBSim sends
      0 for turbines); fuel flow in gal/h.
    * Wheels: with ``gear/gear-pos-norm``, three wheels at that position;
      otherwise none (FlightGear keeps its own gear state).
    """
    lim = dict(SURFACE_LIMITS_DEG)
    if surface_limits_deg:
        lim.update({k: float(v) for k, v in surface_limits_deg.items()})
    for k, v in lim.items():
        if not (math.isfinite(v) and v > 0):
            raise InputError(f"surface travel {k} = {v!r} deg: must be > 0")
    if not 0 <= int(num_engines) <= 4:
        raise InputError(f"num_engines = {num_engines!r}: FGNetFDM v24 carries 0..4 engines")
    missing = [c for c in REPLAY_REQUIRED_COLUMNS if c not in columns]
    if missing:
        raise InputError(f"cannot build FGNetFDM packets: missing column(s) {', '.join(missing)}")
    c = {k: np.asarray(v, dtype=float) for k, v in columns.items()}
    n = len(c[str(CORE.TIME)])

    def has(p):
        return str(p) in c

    def col(p, default=None):
        if has(p):
            return c[str(p)]
        return None if default is None else np.full(n, float(default))

    phi, theta, psi = (col(CORE.PHI) * DEG, col(CORE.THETA) * DEG, col(CORE.PSI) * DEG)
    alpha, beta = col(CORE.ALPHA_DEG) * DEG, col(CORE.BETA_DEG) * DEG
    p, q, r = col(CORE.P), col(CORE.Q), col(CORE.R)
    vt = col(CORE.VT)
    sphi, cphi, sth, cth = np.sin(phi), np.cos(phi), np.sin(theta), np.cos(theta)
    spsi, cpsi = np.sin(psi), np.cos(psi)
    f: dict[str, np.ndarray] = {}
    f["lon_rad"] = col(CORE.LON) * DEG
    f["lat_rad"] = col(CORE.LAT) * DEG
    f["alt_m"] = col(CORE.H) * FT_TO_M
    f["agl_m"] = col(CORE.H_AGL) * FT_TO_M if has(CORE.H_AGL) else np.full(n, -9999.0)
    f["phi_rad"], f["theta_rad"], f["psi_rad"] = phi, theta, psi
    f["alpha_rad"], f["beta_rad"] = alpha, beta

    # Euler angle rates
    if has(_PHIDOT) and has(_THETADOT) and has(_PSIDOT):
        f["phidot_rad_per_s"], f["thetadot_rad_per_s"], f["psidot_rad_per_s"] = col(_PHIDOT), col(_THETADOT), col(_PSIDOT)
    else:
        thetadot = q * cphi - r * sphi
        ok = np.abs(cth) > 1e-12
        psidot = np.where(ok, (q * sphi + r * cphi) / np.where(ok, cth, 1.0), np.nan)
        phidot = np.where(ok, p + psidot * sth, np.nan)
        if not ok.all():  # hold the previous row's value at the singularity (0 before any)
            idx = np.maximum.accumulate(np.where(ok, np.arange(n), -1))
            for a in (psidot, phidot):
                a[:] = np.where(idx >= 0, a[np.maximum(idx, 0)], 0.0)
        f["phidot_rad_per_s"], f["thetadot_rad_per_s"], f["psidot_rad_per_s"] = phidot, thetadot, psidot

    # velocities
    if has(CORE.U) and has(CORE.V) and has(CORE.W):
        u, v, w = col(CORE.U), col(CORE.V), col(CORE.W)
    else:
        u = vt * np.cos(alpha) * np.cos(beta)
        v = vt * np.sin(beta)
        w = vt * np.sin(alpha) * np.cos(beta)
    if has(_V_NORTH) and has(_V_EAST) and has(_V_DOWN):
        vn, ve, vd = col(_V_NORTH), col(_V_EAST), col(_V_DOWN)
    else:  # body -> NED: transpose of the 3-2-1 DCM
        vn = cth * cpsi * u + (sphi * sth * cpsi - cphi * spsi) * v + (cphi * sth * cpsi + sphi * spsi) * w
        ve = cth * spsi * u + (sphi * sth * spsi + cphi * cpsi) * v + (cphi * sth * spsi - sphi * cpsi) * w
        vd = -sth * u + sphi * cth * v + cphi * cth * w
    f["vcas"] = col(_VC) if has(_VC) else vt * np.sqrt(_isa_sigma(col(CORE.H))) * FPS_TO_KT
    f["climb_rate_ft_per_s"] = col(_H_DOT) if has(_H_DOT) else -vd
    f["v_north_ft_per_s"], f["v_east_ft_per_s"], f["v_down_ft_per_s"] = vn, ve, vd
    f["v_body_u"], f["v_body_v"], f["v_body_w"] = u, v, w

    # pilot accelerations
    for name, a_prop, n_prop in (("A_X_pilot_ft_per_s_per_s", _AX, CORE.NX),
                                 ("A_Y_pilot_ft_per_s_per_s", _AY, CORE.NY),
                                 ("A_Z_pilot_ft_per_s_per_s", _AZ, CORE.NZ)):
        if has(a_prop):
            f[name] = col(a_prop)
        elif has(n_prop):
            f[name] = col(n_prop) * G0_FPS2
        else:
            f[name] = np.zeros(n)
    f["slip_deg"] = col(CORE.BETA_DEG)

    # engines
    ne = int(num_engines)
    if has(_RUNNING):
        running = col(_RUNNING) > 0.5
    elif has(_N2) or has(_THRUST):
        running = (col(_N2, 0.0) > 0.0) | (col(_THRUST, 0.0) > 0.0)
    else:
        running = np.ones(n, dtype=bool)
    eng = np.zeros((n, 4))
    eng[:, :ne] = np.where(running, 2.0, 0.0)[:, None]
    rpm = np.zeros((n, 4))
    rpm[:, :ne] = col(_N2, 0.0)[:, None]
    ff = np.zeros((n, 4))
    ff[:, :ne] = col(_FUEL_FLOW, 0.0)[:, None]
    f["num_engines"] = np.full(n, float(ne))
    f["eng_state"], f["rpm"], f["fuel_flow_gal_per_hr"] = eng, rpm, ff

    # wheels
    if has(_GEAR):
        f["num_wheels"] = np.full(n, 3.0)
        f["gear_pos"] = np.repeat(col(_GEAR)[:, None], 3, axis=1)
    else:
        f["num_wheels"] = np.zeros(n)
        f["gear_pos"] = np.zeros((n, 3))

    # surfaces (normalised)
    f["elevator"] = col(_DE_NORM) if has(_DE_NORM) else col(_DE_DEG, 0.0) / lim["elevator"]
    f["elevator_trim_tab"] = col(_TRIM, 0.0)
    if has(_DAL_NORM) and has(_DAR_NORM):
        f["left_aileron"], f["right_aileron"] = col(_DAL_NORM), col(_DAR_NORM)
    else:
        da = col(_DA_DEG, 0.0) / lim["aileron"]
        f["left_aileron"], f["right_aileron"] = da, -da
    f["rudder"] = col(_DR_NORM) if has(_DR_NORM) else col(_DR_DEG, 0.0) / lim["rudder"]
    f["nose_wheel"] = f["rudder"]  # as JSBSim: nose-wheel steering follows the rudder
    if has(_DF_NORM):
        flap = col(_DF_NORM)
    else:
        flap = col(_LEF_DEG, 0.0) / lim["lef"] if lef_as_flaps else np.zeros(n)
    f["left_flap"] = f["right_flap"] = flap
    f["speedbrake"] = col(_DSB_NORM, 0.0)
    f["spoilers"] = col(_DSP_NORM, 0.0)

    # time stamp: simulation time in ms, as the live output's <time type="simulation" resolution="0.001"/>
    f["cur_time_s"] = np.floor(np.round(col(CORE.TIME) * 1000.0, 6))
    return f


# --------------------------------------------------------------------------
# packet encoder (flightgear-python's FGNetFDM v24 construct structure)

_STRUCT = None
_DEFAULTS: dict | None = None
_ARRAYS = {"eng_state": 4, "rpm": 4, "fuel_flow_gal_per_hr": 4, "fuel_px_psi": 4, "egt_deg_F": 4,
           "cht_deg_F": 4, "mp_osi": 4, "tit": 4, "oil_temp_deg_F": 4, "oil_px_psi": 4,
           "fuel_quantity": 4, "wow": 3, "gear_pos": 3, "gear_steer": 3, "gear_compression": 3}
_INTS = {"num_engines", "num_tanks", "num_wheels", "cur_time_s", "warp_s"}


def _struct():
    global _STRUCT, _DEFAULTS
    if _STRUCT is None:
        try:
            from flightgear_python.fdm_v24 import fdm_struct
        except ImportError:
            raise InputError("FGNetFDM packets need the flightgear-python package: "
                             "pip install 'pyjsb-highalpha[flightgear]'") from None
        names = [sc.name for sc in fdm_struct.subcons if sc.name and sc.name != "version"]
        defaults = {}
        for name in names:
            if name == "_padding":
                defaults[name] = b"\0\0\0\0"
            elif name in _ARRAYS:
                defaults[name] = [0] * _ARRAYS[name]
            else:
                defaults[name] = 0 if name in _INTS else 0.0
        defaults["visibility_m"] = 25000.0  # as JSBSim
        defaults["agl_m"] = -9999.0  # FlightGear: "unknown, use my terrain"
        try:
            built = fdm_struct.compile()
            built.build(defaults)
        except Exception:  # construct compiler unavailable: the interpreted struct is the same layout
            built = fdm_struct
        if fdm_struct.sizeof() != PACKET_SIZE:
            raise ModelLoadError(f"flightgear-python's FGNetFDM v24 structure is {fdm_struct.sizeof()} bytes, "
                                 f"expected {PACKET_SIZE}")
        _STRUCT, _DEFAULTS = built, defaults
    return _STRUCT, _DEFAULTS


def encode_fdm(**fields) -> bytes:
    """Build one FGNetFDM v24 packet (408 bytes, network byte order).

    Parameters
    ----------
    **fields
        Field values by the names of ``flightgear_python.fdm_v24.fdm_struct``
        (``lon_rad``, ``lat_rad``, ``alt_m``, ``phi_rad``, ..., ``spoilers``),
        in the units of the FGNetFDM definition (see the module docstring).
        Per-engine (4) and per-wheel (3) fields take sequences, padded with
        zeros; ``eng_state`` takes 0 off, 1 cranking, 2 running.  Omitted
        fields are 0, except ``visibility_m`` (25000, as JSBSim sends) and
        ``agl_m`` (-9999: FlightGear computes the height above its terrain).

    Returns
    -------
    bytes

    Raises
    ------
    TypeError
        Unknown field name.
    InputError
        Non-finite value (no NaN or inf is ever put on the wire).
    """
    st, defaults = _struct()
    d = dict(defaults)
    for name, value in fields.items():
        if name not in d:
            raise TypeError(f"encode_fdm: unknown FGNetFDM v24 field {name!r}")
        if name in _ARRAYS:
            vals = [float(x) for x in np.ravel(value)]
            if len(vals) > _ARRAYS[name]:
                raise InputError(f"FGNetFDM field {name}: {len(vals)} values, at most {_ARRAYS[name]}")
            if not all(math.isfinite(x) for x in vals):
                raise InputError(f"FGNetFDM field {name}: non-finite value in {vals}")
            vals += [0.0] * (_ARRAYS[name] - len(vals))
            if name in ("eng_state", "wow"):
                vals = [int(round(x)) for x in vals]
            d[name] = vals
        elif name == "_padding":
            continue
        else:
            x = float(value)
            if not math.isfinite(x):
                raise InputError(f"FGNetFDM field {name} = {x}: not finite")
            d[name] = int(x) if name in _INTS else x
    return st.build(d)


def _row(fields: Mapping[str, np.ndarray], i: int) -> dict:
    return {k: v[i] for k, v in fields.items()}


# --------------------------------------------------------------------------
# replay


@dataclass
class ReplayStats:
    """What a :func:`replay` did.

    Attributes
    ----------
    path : pathlib.Path
        Replayed CSV.
    host, port : str, int
        Receiver.
    speed : float
        Requested speed factor (recorded seconds per wall second).
    rows : int
        Data rows in the CSV.
    packets_sent : int
        Packets handed to the network (including those whose send failed).
    send_errors : int
        Sends that failed (receiver gone, buffer full, ...), ignored.
    loops : int
        Passes over the recording (started).
    sim_span_s : float
        Recorded time covered by one pass, s.
    sim_time_s : float
        Recorded time covered by all packets sent (passes chained), s.
    wall_time_s : float
        Wall time from the first to the last packet, s.
    resyncs : int
        Times the pacer fell more than ``max_lag`` behind and re-anchored.
    last_error : str
        Message of the last failed send ("" if none).
    interrupted : bool
        An endless loop (``loop=True``, no ``max_loops``) was stopped by
        KeyboardInterrupt, its normal end.
    """

    path: Path
    host: str
    port: int
    speed: float
    rows: int
    packets_sent: int = 0
    send_errors: int = 0
    loops: int = 0
    sim_span_s: float = 0.0
    sim_time_s: float = 0.0
    wall_time_s: float = 0.0
    resyncs: int = 0
    last_error: str = ""
    interrupted: bool = False

    @property
    def achieved_speed(self) -> float:
        """Recorded seconds sent per wall second (NaN for a single packet)."""
        return self.sim_time_s / self.wall_time_s if self.wall_time_s > 0 else float("nan")

    def to_dict(self) -> dict:
        """Fields (and ``achieved_speed``) as a plain dict."""
        d = asdict(self)
        d["path"] = str(self.path)
        d["achieved_speed"] = self.achieved_speed
        return d

    def to_pandas(self):
        """One-row :class:`pandas.DataFrame` of :meth:`to_dict`."""
        import pandas as pd

        return pd.DataFrame([self.to_dict()])


def replay(csv_path, host: str, port: int, speed: float = 1.0, loop: bool = False, *,
           rate_hz: float | None = None, max_loops: int | None = None,
           surface_limits_deg: Mapping[str, float] | None = None, num_engines: int = 1,
           lef_as_flaps: bool = False, max_lag: float | None = 1.0, on_packet: Callable[[int, float], None] | None = None) -> ReplayStats:
    """Send a recorded CSV to FlightGear as FGNetFDM v24 packets, paced to the wall clock.

    Row ``i`` is sent at wall time ``(t_i - t_0) / speed`` after the first;
    with ``loop`` the recording restarts one median row interval after its
    last row, on the same schedule (no drift between passes).

    Parameters
    ----------
    csv_path : path-like
        Recorded CSV (see :func:`read_recording` and :data:`REPLAY_REQUIRED_COLUMNS`).
    host : str
        Receiver host name or IPv4 address (resolved and checked first).
    port : int
        Receiver UDP port, 1..65535.
    speed : float
        Recorded seconds per wall second, > 0 (2 = twice as fast).
    loop : bool
        Replay over and over, until ``max_loops`` passes or, without
        ``max_loops``, until KeyboardInterrupt (then the statistics are
        returned with ``interrupted`` set).
    rate_hz : float, optional
        At most this many packets per wall second (rows are skipped, the last
        row of a pass is always sent); default: every row.
    max_loops : int, optional
        Number of passes when ``loop`` is true (default: unlimited).
    surface_limits_deg, num_engines, lef_as_flaps
        See :func:`fdm_fields`.
    max_lag : float or None
        See :class:`RealtimePacer`.
    on_packet : callable(row_index, recorded_time), optional
        Called after each packet is sent.

    Returns
    -------
    ReplayStats

    Raises
    ------
    InputError
        Bad target, speed, rate or CSV; raised before any packet is sent.
    """
    speed = check_rate(speed, "replay speed")
    if rate_hz is not None:
        rate_hz = check_rate(rate_hz, "replay packet rate")
    if max_loops is not None and int(max_loops) < 1:
        raise InputError(f"max_loops = {max_loops!r}: must be >= 1")
    addr, port = parse_target((host, port))
    rec = read_recording(csv_path)
    fields = fdm_fields(rec.columns, surface_limits_deg=surface_limits_deg, num_engines=num_engines,
                        lef_as_flaps=lef_as_flaps)
    _struct()  # fail on a missing encoder before sending
    t = rec.time
    n = len(t)
    span = float(t[-1] - t[0])
    step = float(np.median(np.diff(t))) if n > 1 else 0.0
    period = span + (step if step > 0 else 1.0 / (rate_hz or 30.0))
    passes = (None if max_loops is None else int(max_loops)) if loop else 1

    stats = ReplayStats(Path(csv_path), addr, port, speed, n, sim_span_s=span)
    pacer = RealtimePacer(speed, max_lag=max_lag)
    sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    sock.setblocking(False)  # a full buffer drops the packet, never stalls the replay
    min_gap = None if rate_hz is None else 1.0 / rate_hz * speed  # in recorded seconds
    first_wall = last_wall = None
    first_t = last_t = None
    try:
        sock.connect((addr, port))
        k = 0
        while passes is None or k < passes:
            stats.loops += 1
            offset = k * period
            last_sent = -math.inf
            for i in range(n):
                te = float(t[i] - t[0]) + offset  # chained recorded time
                if min_gap is not None and i != n - 1 and te - last_sent < min_gap:
                    continue
                pacer.wait(te)
                pkt = encode_fdm(**_row(fields, i))
                try:
                    sock.send(pkt)
                except OSError as exc:  # ECONNREFUSED, EAGAIN, ENETUNREACH...: count, carry on
                    stats.send_errors += 1
                    stats.last_error = exc.strerror or str(exc)
                stats.packets_sent += 1
                last_sent = te
                now = time.perf_counter()
                if first_wall is None:
                    first_wall, first_t = now, te
                last_wall, last_t = now, te
                if on_packet is not None:
                    on_packet(i, float(t[i]))
            k += 1
    except KeyboardInterrupt:
        if passes is not None:
            raise
        stats.interrupted = True  # the normal end of an endless loop
    finally:
        sock.close()
        if first_wall is not None:
            stats.wall_time_s = last_wall - first_wall
            stats.sim_time_s = last_t - first_t
        stats.resyncs = pacer.resyncs
    return stats


# --------------------------------------------------------------------------
# command line


def add_live_arguments(parser: argparse.ArgumentParser) -> None:
    """Add ``--fg HOST:PORT``, ``--fg-rate HZ`` and ``--realtime`` (for ``run``)."""
    g = parser.add_argument_group("FlightGear live output")
    g.add_argument("--fg", metavar="HOST:PORT", default=None,
                   help="stream FGNetFDM v24 packets over UDP to FlightGear at HOST:PORT "
                        "(FlightGear: --fdm=null --native-fdm=socket,in,30,,PORT,udp)")
    g.add_argument("--fg-rate", metavar="HZ", type=float, default=DEFAULT_RATE_HZ,
                   help=f"packets per second of simulation time (default {DEFAULT_RATE_HZ:g})")
    g.add_argument("--realtime", action="store_true",
                   help="pace the run to the wall clock (true speed in FlightGear)")


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """Arguments of ``pyjsb-highalpha replay``."""
    parser.add_argument("csv", metavar="FILE.csv", help="recorded run (CSV with JSBSim property columns)")
    parser.add_argument("--fg", metavar="HOST:PORT", default=f"{DEFAULT_HOST}:{DEFAULT_PORT}",
                        help=f"FlightGear receiver (default {DEFAULT_HOST}:{DEFAULT_PORT}); start FlightGear with "
                             "--fdm=null --native-fdm=socket,in,30,,PORT,udp")
    parser.add_argument("--speed", metavar="X", type=float, default=1.0,
                        help="recorded seconds per wall second (default 1 = real time)")
    parser.add_argument("--loop", action="store_true", help="replay over and over until interrupted")
    parser.add_argument("--rate", metavar="HZ", type=float, default=None,
                        help="at most HZ packets per wall second (default: every recorded row)")
    parser.add_argument("--lef-as-flaps", action="store_true",
                        help="show the leading-edge flap in FlightGear's flap channel (FGNetFDM has no LEF field)")
    parser.add_argument("--quiet", action="store_true", help="print nothing on success")


def command(args) -> int:
    """Run ``pyjsb-highalpha replay``; print a one-line summary."""
    host, port = parse_target(args.fg)
    stats = replay(args.csv, host, port, speed=args.speed, loop=args.loop, rate_hz=args.rate,
                   lef_as_flaps=args.lef_as_flaps)
    if not args.quiet:
        err = f", {stats.send_errors} send errors ({stats.last_error})" if stats.send_errors else ""
        stop = ", stopped by interrupt" if stats.interrupted else ""
        print(f"replayed {stats.packets_sent} packets ({stats.rows} rows, {stats.loops} pass(es){stop}, "
              f"{stats.sim_time_s:.2f} s recorded) of {stats.path} to {stats.host}:{stats.port} "
              f"in {stats.wall_time_s:.2f} s, speed {stats.achieved_speed:.3f}{err}")
    return 0
