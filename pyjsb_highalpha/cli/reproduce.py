"""TEMPORARY shim (moves here from pyjsb_highalpha.apps.reproduce)."""
from pyjsb_highalpha.apps.reproduce import add_arguments, command  # noqa: F401
