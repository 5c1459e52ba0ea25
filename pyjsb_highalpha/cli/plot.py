"""TEMPORARY shim (moves here from pyjsb_highalpha.io.plots._all)."""
from pyjsb_highalpha.io.plots._all import add_arguments, command  # noqa: F401
