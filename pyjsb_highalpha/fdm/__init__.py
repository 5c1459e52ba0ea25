"""Layer 1, JSBSim itself: loading models and scripts, the property declarations of a model's XML, reading
scripts, XML builders, converters.

Modules: :mod:`~.loading`, :mod:`~.declarations`, :mod:`~.scripts`, :mod:`~.xmlbuild`, :mod:`~.convert`.
"""

from __future__ import annotations

__all__: list[str] = []
