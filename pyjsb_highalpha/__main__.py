"""``python -m pyjsb_highalpha`` -> :func:`pyjsb_highalpha.cli.main`."""
import sys

from pyjsb_highalpha.cli import main

sys.exit(main())
