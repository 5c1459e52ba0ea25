"""pyjsb-highalpha: high-angle-of-attack flight dynamics on JSBSim.

The package carries a JSBSim root directory (``aircraft/``, ``systems/``,
``scripts/``, ``engine/``, ``data/``).  :data:`ROOT` points at it: the top of
the checkout when running from a source tree, or the copy installed inside the
package (``pyjsb_highalpha/jsbsim_root``) when running from a wheel.

Subpackages, by layer (lowest first; imports only run downwards, see
``docs/architecture.md``): ``core``, ``fdm``, ``aircraft``, ``io``, ``sim``,
``physics``, ``analysis``, ``apps``, ``cli``.

The module paths of version 0.1 (``pyjsb_highalpha.aero``,
``pyjsb_highalpha.simulation``, ...) still import, as deprecated aliases of
their new homes.
"""
from __future__ import annotations

import importlib
import importlib.abc
import importlib.util
import sys
import warnings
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

#: module paths of version 0.1 -> their new homes (deprecated aliases)
MOVED: dict[str, str] = {
    "errors": "core.errors", "paths": "core.paths", "properties": "core.properties", "csvio": "core.csvio",
    "progress": "core.progress", "model": "fdm.loading", "scripts": "fdm.scripts", "jsbsim_xml": "fdm.xmlbuild",
    "convert": "fdm.convert", "fcs": "fdm.fcs", "hooks": "sim.hooks", "simulation": "sim.runner",
    "unsteady": "physics.unsteady", "parachute": "physics.parachute", "aero": "analysis.aero",
    "trim": "analysis.trim", "rig": "analysis.rig", "identify": "analysis.identify",
    "metrics": "analysis.metrics", "chute_size": "analysis.chute_size", "flightgear": "io.flightgear",
    "plotting": "io.plots", "reproduce": "apps.reproduce", "training": "apps.training",
}


class _MovedModuleFinder(importlib.abc.MetaPathFinder, importlib.abc.Loader):
    """Import ``pyjsb_highalpha.<old>`` as its new module, with a :class:`DeprecationWarning`."""

    def find_spec(self, fullname, path=None, target=None):
        head, _, leaf = fullname.rpartition(".")
        if head == __name__ and leaf in MOVED:
            return importlib.util.spec_from_loader(fullname, self)
        return None

    def create_module(self, spec):
        new = f"{__name__}.{MOVED[spec.name.rpartition('.')[2]]}"
        warnings.warn(f"{spec.name} is deprecated; use {new}", DeprecationWarning, stacklevel=3)
        module = import_module(new)
        self._spec = module.__spec__          # importlib re-labels the module: put its own spec back
        return module

    def exec_module(self, module):
        module.__spec__ = self._spec


if not any(isinstance(f, _MovedModuleFinder) for f in sys.meta_path):
    sys.meta_path.append(_MovedModuleFinder())


def __getattr__(name):  # lazy: importing the package must not load JSBSim
    if name in _LAZY:
        return getattr(import_module(f".{_LAZY[name]}", __name__), name)
    if name in MOVED:
        return importlib.import_module(f"{__name__}.{name}")
    raise AttributeError(f"module 'pyjsb_highalpha' has no attribute {name!r}")
