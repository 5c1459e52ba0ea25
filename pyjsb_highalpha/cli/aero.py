"""TEMPORARY shim (moves here from pyjsb_highalpha.analysis.aero)."""
from pyjsb_highalpha.analysis.aero import add_arguments, command  # noqa: F401
