"""TEMPORARY shim (moves here from pyjsb_highalpha.apps.training)."""
from pyjsb_highalpha.apps.training import add_arguments, command  # noqa: F401
