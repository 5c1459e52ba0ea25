"""Per-frame Python hooks: the protocol shared by the runner and the analysis.

A hook adds ordinary differential equations to a JSBSim model (unsteady
aerodynamics states, the parachute static line, ...).  It

1. **binds** once to a loaded model (:meth:`Hook.bind`), resolving the
   property nodes it reads and writes through
   :func:`pyjsb_highalpha.core.properties.bind` -- an unknown property fails loudly;
2. owns **named states** (:attr:`Hook.state_names`, each published as a
   JSBSim property so it is recorded and visible to the XML);
3. gives their **derivatives** ``dx/dt = f(x, u)`` from inputs ``u`` it reads
   from the current properties (:meth:`Hook.read_inputs`, :meth:`Hook.derivatives`);
4. **writes its outputs** (:meth:`Hook.write_outputs`) before each frame.

Integration scheme (used by :class:`pyjsb_highalpha.Simulation`)
-----------------------------------------------------------------
For a frame from ``t_n`` to ``t_n + dt`` the runner

* writes the outputs of ``x_n`` (held constant over the frame: zero-order hold),
* runs one JSBSim frame,
* reads the inputs ``u_{n+1}`` and advances the hook state with Heun's method
  (explicit trapezoid) using the inputs sampled at both ends of the frame::

      k1 = f(x_n, u_n)
      k2 = f(x_n + dt*k1, u_{n+1})
      x_{n+1} = x_n + dt/2 * (k1 + k2)

  This is second order in ``dt`` for the hook state driven by a given input
  history; the coupling back into the airframe through the held outputs is
  first order.  A hook may override :meth:`Hook.advance` with an exact or
  better-matched update (it must document it).

The same :meth:`Hook.derivatives` serves equilibrium analysis: the full-model
right-hand side is JSBSim's accelerations plus each hook's ``f(x, u)``.
"""
from __future__ import annotations

import math
from typing import Sequence

from pyjsb_highalpha.core.errors import DivergenceError

__all__ = ["Hook", "HOOK_TYPES", "register_hook", "default_hooks", "make_hooks"]


class Hook:
    """Base class of per-frame hooks.

    Subclasses set :attr:`name`, implement :meth:`bind`, :meth:`read_inputs`,
    :meth:`derivatives`, :meth:`write_outputs`, :meth:`initial_state` and
    (class method) :meth:`applies`.  State and input vectors are plain Python
    lists of floats: per-frame code avoids numpy overhead on tiny arrays.

    Attributes
    ----------
    name : str
        Short name used in messages and results (``"unsteady"``, ``"chute"``).
    state_names : tuple of str
        JSBSim property names under which the states are published.
    """

    name: str = "hook"
    state_names: tuple[str, ...] = ()
    #: True when :meth:`advance` itself raises :class:`DivergenceError` on NaN/inf
    #: states (then the runner does not call :meth:`check` every frame)
    checks_itself: bool = False

    # --- binding -----------------------------------------------------------
    @classmethod
    def applies(cls, fdm) -> bool:
        """Whether the loaded model declares what this hook needs (default hooks)."""
        return False

    def bind(self, fdm) -> None:
        """Resolve property nodes on ``fdm``; raise on unknown properties."""
        raise NotImplementedError

    # --- the ODE -----------------------------------------------------------
    def initial_state(self) -> list[float]:
        """State at the current model condition (called after bind and IC)."""
        raise NotImplementedError

    def read_inputs(self) -> list[float]:
        """Inputs ``u`` read from the current properties."""
        raise NotImplementedError

    def derivatives(self, x: Sequence[float], u: Sequence[float]) -> list[float]:
        """``dx/dt`` in units of state per second."""
        raise NotImplementedError

    def write_outputs(self, x: Sequence[float]) -> None:
        """Write the states (and derived outputs) to their properties."""
        raise NotImplementedError

    # --- stepping (runner side) -------------------------------------------
    def start(self) -> None:
        """Initialise ``self.x`` and ``self.u`` and publish them (runner calls once)."""
        self.u = self.read_inputs()
        self.x = list(self.initial_state())
        self.write_outputs(self.x)

    def advance(self, dt: float) -> None:
        """Advance ``self.x`` by one frame with Heun's method (see module doc)."""
        x0, u0 = self.x, self.u
        u1 = self.read_inputs()
        k1 = self.derivatives(x0, u0)
        xp = [a + dt * b for a, b in zip(x0, k1)]
        k2 = self.derivatives(xp, u1)
        self.x = [a + 0.5 * dt * (b + c) for a, b, c in zip(x0, k1, k2)]
        self.u = u1

    def check(self, t: float) -> None:
        """Raise :class:`DivergenceError` naming the state if any is NaN/inf."""
        for name, v in zip(self.state_names, self.x):
            if not math.isfinite(v):
                raise DivergenceError(
                    f"hook {self.name!r}: state {name} = {v} at t = {t:.4f} s",
                    where=f"{self.name}:{name}", time=t, value=v)


HOOK_TYPES: list[type[Hook]] = []


def register_hook(cls: type[Hook]) -> type[Hook]:
    """Class decorator: make ``cls`` one of the default hooks."""
    if cls not in HOOK_TYPES:
        HOOK_TYPES.append(cls)
    return cls


def _import_builtin_hooks() -> None:
    # Modules that define hooks register them on import.
    import importlib

    for mod in ("physics.unsteady", "physics.parachute"):
        try:
            importlib.import_module(f"pyjsb_highalpha.{mod}")
        except ModuleNotFoundError as exc:  # module not written yet
            if exc.name != f"pyjsb_highalpha.{mod}":
                raise


def default_hooks(fdm) -> list[Hook]:
    """Instances of every registered hook type that applies to ``fdm``."""
    _import_builtin_hooks()
    return [cls() for cls in HOOK_TYPES if cls.applies(fdm)]


def make_hooks(spec, fdm) -> list[Hook]:
    """Turn the ``hooks=`` argument of the runner into bound hook instances.

    ``"default"`` -> :func:`default_hooks`; ``None`` -> no hooks; a sequence of
    :class:`Hook` instances or classes -> those.
    """
    if spec is None:
        hooks = []
    elif isinstance(spec, str):
        if spec != "default":
            raise ValueError(f"hooks must be 'default', None or a list of hooks, not {spec!r}")
        hooks = default_hooks(fdm)
    else:
        hooks = [h() if isinstance(h, type) else h for h in spec]
    for h in hooks:
        h.bind(fdm)
    return hooks
