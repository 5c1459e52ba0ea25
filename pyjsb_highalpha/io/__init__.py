"""Layer 3, output: figures (:mod:`~.plots`) and FlightGear (:mod:`~.flightgear`).

Draws and sends tables of named columns; knows nothing of runs, hooks or analyses
(it imports only ``core``, ``fdm`` and ``aircraft``).
"""

from __future__ import annotations

__all__: list[str] = []
