"""pyjsb-highalpha: high-angle-of-attack flight dynamics on JSBSim.

The package carries a JSBSim root directory (``aircraft/``, ``systems/``,
``scripts/``, ``engine/``).  :data:`ROOT` points at it: the top of the
checkout when running from a source tree, or the copy installed inside the
package (``pyjsb_highalpha/jsbsim_root``) when running from a wheel.
"""
from __future__ import annotations

from importlib import import_module

from pyjsb_highalpha.core.paths import ROOT, DATA_DIR, find_aircraft, find_script

__version__ = "0.1.0"

__all__ = [
    "ROOT",
    "DATA_DIR",
    "find_aircraft",
    "find_script",
    "Simulation",
    "Result",
    "__version__",
]

_LAZY = {"Simulation": "sim.runner", "Result": "sim.runner"}


def __getattr__(name):  # lazy: importing the package must not load JSBSim
    if name in _LAZY:
        return getattr(import_module(f".{_LAZY[name]}", __name__), name)
    raise AttributeError(f"module 'pyjsb_highalpha' has no attribute {name!r}")
