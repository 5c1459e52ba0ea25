"""TEMPORARY shim (moves here from pyjsb_highalpha.sim.runner)."""
from pyjsb_highalpha.sim.runner import add_arguments, command  # noqa: F401
