"""TEMPORARY shim (moves here from pyjsb_highalpha.analysis.rig)."""
from pyjsb_highalpha.analysis.rig import add_arguments, command  # noqa: F401
