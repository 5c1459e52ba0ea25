"""Exception types of pyjsb-highalpha.

Every error a user can provoke with bad input derives from
:class:`HighAlphaError`; the command line prints its message on one line and
exits with status 2.  A run that stops early returns its result with the
reason in ``status``/``error`` and warns with a :class:`RunWarning`
(:class:`DivergenceWarning` when it diverged).
"""
from __future__ import annotations

__all__ = [
    "HighAlphaError",
    "UnknownAircraftError",
    "UnknownScriptError",
    "ModelLoadError",
    "UnknownPropertyError",
    "InputError",
    "DataError",
    "HookError",
    "DivergenceError",
    "TrimError",
    "RunWarning",
    "DivergenceWarning",
]


class HighAlphaError(Exception):
    """Base class of all errors raised for bad input or failed runs."""


class UnknownAircraftError(HighAlphaError):
    """The aircraft name does not match ``aircraft/<name>/<name>.xml``."""


class UnknownScriptError(HighAlphaError):
    """The script path or name does not exist."""


class ModelLoadError(HighAlphaError):
    """JSBSim refused to load an aircraft or a script (malformed XML, ...)."""


class UnknownPropertyError(HighAlphaError):
    """A property the package needs is not in the loaded model's catalogue."""


class InputError(HighAlphaError, ValueError):
    """A user-supplied value is malformed or out of its physical range."""


class DataError(HighAlphaError):
    """Raw source data (NASA tables, engine tables) is missing or malformed."""


class HookError(HighAlphaError):
    """A per-frame Python hook could not bind to the model."""


class DivergenceError(HighAlphaError):
    """A run diverged: NaN/inf in a state, or a variable left its valid range.

    Parameters
    ----------
    message : str
        One-line description.
    where : str
        Which hook/state or property diverged.
    time : float
        Simulation time of the detection, s.
    value : float
        The offending value.

    Attributes
    ----------
    where : str
        Which hook/state or property diverged.
    time : float
        Simulation time of the detection, s.
    value : float
        The offending value.
    """

    def __init__(self, message, *, where="", time=float("nan"), value=float("nan")):
        super().__init__(message)
        self.where = where
        self.time = time
        self.value = value


class TrimError(HighAlphaError):
    """No trimmed flight condition was found."""


class RunWarning(RuntimeWarning):
    """A run ended before its end time: ``Result.status`` is not ``"completed"`` (the message is ``Result.error``)."""


class DivergenceWarning(RunWarning):
    """A run diverged (``Result.status == "diverged"``): NaN/inf in a state, or a hook's error."""
