"""Layer 5, models the Python hooks integrate: unsteady aerodynamics and the anti-spin parachute.

Modules: :mod:`~.unsteady` (Goman-Khrabrov state-space model, eqs. 4-5 of Goman,
Khramtsovsky & Shapiro 2001), :mod:`~.parachute` (static-line dynamics and
steady-line theory).  Their hooks register through the ``pyjsb_highalpha.hooks``
entry points.
"""

from __future__ import annotations

__all__: list[str] = []
