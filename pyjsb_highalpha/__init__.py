"""pyjsb-highalpha: high-angle-of-attack flight dynamics on JSBSim.

The package carries a JSBSim root directory (``aircraft/``, ``systems/``,
``scripts/``, ``engine/``, ``data/``).  :data:`ROOT` points at it: the top of
the checkout when running from a source tree, or the copy installed inside the
package (``pyjsb_highalpha/jsbsim_root``) when running from a wheel.

Subpackages, by layer (lowest first; imports only run downwards, see
``docs/architecture.md``): ``core``, ``fdm``, ``aircraft``, ``io``, ``sim``,
``physics``, ``analysis``, ``apps``, ``cli``.
"""
from __future__ import annotations

from importlib import import_module

from pyjsb_highalpha.core.paths import DATA_DIR, ROOT, find_aircraft, find_script
from pyjsb_highalpha.core.version import __version__

__all__ = [
    "ROOT",
    "DATA_DIR",
    "find_aircraft",
    "find_script",
    "Simulation",
    "Result",
    "AircraftSpec",
    "__version__",
]

_LAZY = {"Simulation": "sim.runner", "Result": "sim.result", "AircraftSpec": "aircraft.spec"}


def __getattr__(name):  # lazy: importing the package must not load JSBSim
    if name in _LAZY:
        return getattr(import_module(f".{_LAZY[name]}", __name__), name)
    raise AttributeError(f"module 'pyjsb_highalpha' has no attribute {name!r}")
