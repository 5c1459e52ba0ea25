"""TEMPORARY shim (moves here from pyjsb_highalpha.analysis.identify)."""
from pyjsb_highalpha.analysis.identify import add_arguments, command  # noqa: F401
