"""TEMPORARY shim (moves here from pyjsb_highalpha.analysis.chute_size)."""
from pyjsb_highalpha.analysis.chute_size import add_arguments, command  # noqa: F401
