"""Layer 6, analyses on the JSBSim model: aero evaluation, trim, rig, identification, metrics, chute sizing.

Modules: :mod:`~.aero`, :mod:`~.trim`, :mod:`~.rig`, :mod:`~.harmonics`,
:mod:`~.identify`, :mod:`~.metrics`, :mod:`~.chute_size`.
"""

from __future__ import annotations

__all__: list[str] = []
