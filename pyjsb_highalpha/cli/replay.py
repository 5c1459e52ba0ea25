"""TEMPORARY shim (moves here from pyjsb_highalpha.io.flightgear._all)."""
from pyjsb_highalpha.io.flightgear._all import add_arguments, command  # noqa: F401
