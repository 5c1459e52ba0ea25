"""Layer 7, applications built on the analyses: the paper's figures and the training database.

Modules: :mod:`~.reproduce`, :mod:`~.training`.
"""

from __future__ import annotations

__all__: list[str] = []
