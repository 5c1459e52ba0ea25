"""TEMPORARY shim (moves here from pyjsb_highalpha.fdm.convert)."""
from pyjsb_highalpha.fdm.convert import add_arguments, command  # noqa: F401
