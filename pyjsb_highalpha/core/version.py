"""The version of pyjsb-highalpha: the one place it is written.

``pyproject.toml`` reads it (``[tool.setuptools.dynamic] version``, without
importing the package) for the distribution's metadata, and
:data:`pyjsb_highalpha.__version__` is this value, so
``importlib.metadata.version("pyjsb-highalpha")`` and ``__version__`` agree.
"""

__all__ = ["__version__"]

__version__ = "1.0.0"
