"""Layer 4, the runner: hook protocol and registry, :class:`~.runner.Simulation`, :class:`~.result.Result`, pacing.

Modules: :mod:`~.hooks`, :mod:`~.runner`, :mod:`~.result`, :mod:`~.pacing`.
"""

from __future__ import annotations

__all__: list[str] = []
