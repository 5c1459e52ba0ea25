"""Layer 1, JSBSim itself: loading models and scripts, reading scripts, XML builders, converters, FCS properties.

Modules: :mod:`~.loading`, :mod:`~.scripts`, :mod:`~.xmlbuild`, :mod:`~.convert`, :mod:`~.fcs`.
"""

from __future__ import annotations

__all__: list[str] = []
