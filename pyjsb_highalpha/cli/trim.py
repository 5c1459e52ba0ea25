"""TEMPORARY shim (moves here from pyjsb_highalpha.analysis.trim)."""
from pyjsb_highalpha.analysis.trim import add_arguments, command  # noqa: F401
