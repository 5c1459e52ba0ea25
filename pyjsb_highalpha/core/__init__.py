"""Layer 0, the base: errors, paths, the property registry, CSV and TOML I/O, tables, settings, criteria, results,
progress, version.

Imports nothing else of the package.  Modules: :mod:`~.errors`, :mod:`~.paths`,
:mod:`~.properties`, :mod:`~.csvio`, :mod:`~.tomlio`, :mod:`~.tables`, :mod:`~.settings`,
:mod:`~.criteria`, :mod:`~.results`, :mod:`~.outputs`, :mod:`~.progress`, :mod:`~.version`.
"""

from __future__ import annotations

__all__: list[str] = []
