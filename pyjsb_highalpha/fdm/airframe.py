"""Airframe configuration properties a run sets: the cg position and the yaw asymmetry.

Declared here, in the layer every run imports, so that ``--set`` / ``settings=``
checks their bounds whatever else was imported (the runner imports this
module).  The aircraft XML defines them (``aircraft/<name>/<name>.xml``,
``<name>-aero.xml``); the aerodynamic moments are taken about the cg at
``inertia/xcg-frac-cbar``.
"""
from __future__ import annotations

from pyjsb_highalpha.core.properties import declare

__all__ = ["XCG", "ASYM_CN0", "ASYM_SHAPE"]

#: cg position aft of the mean aerodynamic chord's leading edge (the aerodynamic moment reference)
XCG = declare("inertia/xcg-frac-cbar", "fraction of cbar",
              "centre of gravity aft of the MAC leading edge (aero moment reference)", (0.0, 1.0), "aero")
#: amplitude of the yaw asymmetry at high alpha
ASYM_CN0 = declare("aero/asymmetry/cn0", "1", "amplitude of the yaw asymmetry Cn_asym = cn0 * x_a", (0.0, 0.15),
                   "aero")
#: the yaw-asymmetry shape selector the aircraft declares
ASYM_SHAPE = declare("aero/asymmetry/shape", "1", "yaw-asymmetry shape selector of the aircraft (f16ha: 0 original, "
                     "1 Su-27-like, 2 X-31-like)", (0.0, 2.0), "aero")
