"""Periodic orbits of ``dx/dt = f(x, p)``: shooting, Floquet multipliers, continuation from Hopf points.

Generic numerics (no JSBSim); see ``docs/continuation.md``.

Shooting (:func:`find_cycle`)
    Single shooting on ``(x0, T)``: ``phi(x0, T; p) - x0 = 0`` with the
    Poincare phase condition ``f(x_ref, p) . (x0 - x_ref) = 0`` (the orbit
    point is on the hyperplane through the reference point orthogonal to the
    flow there), solved by Newton.  The flow ``phi`` and its derivatives come
    from one integration of the variational equations
    ``Phi' = f_x Phi``, ``psi' = f_x psi + f_p`` (``Phi(0) = I``, ``psi(0) = 0``)
    with :func:`scipy.integrate.solve_ivp` (``method="DOP853"``, ``rtol`` 1e-10,
    ``atol`` 1e-12 by default), ``f_x`` and ``f_p`` by central differences at
    every stage (``2n + 3`` calls of ``f`` per right-hand side, ``n + 2`` with
    ``scheme="forward"``; an analytic ``jacobian`` saves them), or with a
    fixed-step classical Runge-Kutta
    (``method="rk4"``, ``steps`` per period: cheaper and deterministic for an
    expensive ``f``, error O((T/steps)^4)).  The monodromy matrix
    ``M = Phi(T)``: its eigenvalues are the Floquet multipliers; the one
    nearest 1 is the trivial one (the flow direction), the cycle is stable
    when all the others are inside the unit circle.

Continuation (:func:`continue_cycles`)
    Pseudo-arclength in ``Y = (x0, T, p)`` (scaled), one phase condition with
    the previous point as reference, full Newton (one variational integration
    per iteration).  From a Hopf point (``x_H, p_H, omega``) the first cycle
    is ``x0 = x_H + eps Re(q)``, ``T = 2 pi / omega``, ``p = p_H`` corrected
    with the amplitude component ``Re(q) . (x0 - x_H)`` held at ``eps``
    (``q`` the critical eigenvector, ``Re q . Im q = 0``): the branch leaves
    the Hopf point along its tangent whichever side (super- or subcritical)
    it bifurcates to, with ``p - p_H = O(eps^2)``.
    Test functions: fold of cycles = sign change of the tangent's ``p``
    component; period doubling = sign change of ``prod(mu_i + 1)`` over the
    non-trivial multipliers (a real multiplier through -1); torus
    (Neimark-Sacker) = the number of complex multipliers outside the unit
    circle changes by two (reported at the nearer computed point).  Folds and
    period doublings are located by the Illinois method on the arclength
    (with the flow-map engines a fold as the extremum of ``p`` along the branch).

Landed fixed-step orbits (``method="rk4"``, ``corners``)
    For a table-driven ``f`` the RK4 steps land on every table corner; the
    monodromy then comes from differences of that flow map (``monodromy="fd"``)
    or from the variational equations along it, fourth-order Magnus at the
    Gauss points of each sub-step (``"magnus"``), with a Broyden corrector
    between computed points (docs/continuation.md).
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from pyjsb_highalpha.analysis.continuation_options import (ContinuationOptions, _filled, _Guarded, _Outcome, _rows,
                                                           _system)
from pyjsb_highalpha.analysis.equilibria import parameter_label, state_labels
from pyjsb_highalpha.analysis.finite_differences import REL_CENTRAL, REL_FORWARD, EvaluationError, evaluate_rhs, \
    parameter_derivative
from pyjsb_highalpha.core.errors import InputError
from pyjsb_highalpha.core.results import TableResult

__all__ = ["Cycle", "CycleBranch", "find_cycle", "continue_cycles", "integrate_variational", "CYCLE_KINDS",
           "METHODS", "MONODROMY", "BRANCH_MONODROMY"]

#: special points continue_cycles can detect
CYCLE_KINDS = ("fold_cycle", "period_doubling", "torus")
#: secant iterations that land a fixed RK4 step on a table corner (find_cycle's ``corners``)
_CORNER_ITERATIONS = 3
#: sub-steps shorter than this fraction of the full step get the one-point (midpoint) Magnus rule
_MAGNUS_SHORT = 0.2
#: integration methods: solve_ivp's, or the fixed-step classical Runge-Kutta "rk4"
METHODS = ("DOP853", "RK45", "Radau", "LSODA", "rk4")


@dataclass
class Cycle(_Outcome):
    """A periodic orbit (or, with ``success`` False, the reason none was found).

    Attributes
    ----------
    p : float
        Parameter value.
    period : float
        Period, unit of time of ``f``.
    x0 : numpy.ndarray
        A point on the orbit, (n,).
    amplitude : numpy.ndarray
        Half the peak-to-peak excursion of each state, ``(max - min) / 2``, (n,).
    floquet : numpy.ndarray
        Floquet multipliers (eigenvalues of the monodromy matrix), (n,) complex,
        the trivial one (nearest 1) first.
    stable : bool
        All non-trivial multipliers inside the unit circle.
    x_min : numpy.ndarray
        Minimum of each state over the orbit, (n,).
    x_max : numpy.ndarray
        Maximum of each state over the orbit, (n,).
    residual : float
        ``max |phi(x0, T) - x0|`` at the solution, unit of the states.
    monodromy : numpy.ndarray
        The monodromy matrix, (n, n).
    t : numpy.ndarray
        Sample times over one period, (m,).
    orbit : numpy.ndarray
        States at ``t``, (m, n).
    n_f_calls : int
        Calls of ``f`` made.
    status : str
        ``"completed"`` (the shooting converged), ``"newton_failed"`` (no periodic orbit found:
        ``x0`` and ``period`` are then the start, the other fields NaN or empty) or
        ``"f_failed"`` (``f`` raised at the start point).
    message : str
        What happened, e.g. ``"no periodic orbit found from x0 at p = -0.2 (...)"``.
    success : bool
        ``status == "completed"``.
    """

    p: float
    period: float
    x0: np.ndarray
    amplitude: np.ndarray
    floquet: np.ndarray
    stable: bool
    x_min: np.ndarray = field(default_factory=lambda: np.zeros(0))
    x_max: np.ndarray = field(default_factory=lambda: np.zeros(0))
    residual: float = 0.0
    monodromy: np.ndarray = field(default_factory=lambda: np.zeros((0, 0)))
    t: np.ndarray = field(default_factory=lambda: np.zeros(0))
    orbit: np.ndarray = field(default_factory=lambda: np.zeros((0, 0)))
    n_f_calls: int = 0
    status: str = "completed"
    message: str = ""

    @property
    def nontrivial_floquet(self) -> np.ndarray:
        """The Floquet multipliers without the trivial one, (n - 1,) complex."""
        return np.asarray(self.floquet)[1:]


class _Flow:
    """Integration of f and its variational equations, with a call counter."""

    def __init__(self, f, n, jac, method, rtol, atol, steps, p_scale=1.0, scale=None, scheme="central",
                 corners=None):
        if scheme not in ("central", "forward"):
            raise InputError(f"scheme must be 'central' or 'forward', got {scheme!r}")
        self.scheme = scheme
        if method not in METHODS:
            raise InputError(f"unknown integration method {method!r} (use one of {', '.join(METHODS)})")
        self.guard = _Guarded(f, n)              # f's range errors: NaN (a rejected trial), the last one kept
        self.f, self.n, self.jac, self.method = self.guard.call, n, jac, method
        self.rtol, self.atol, self.steps = rtol, atol, int(steps)
        self.p_scale = p_scale
        self.scale = np.ones(n) if scale is None else np.broadcast_to(np.asarray(scale, float), (n,))
        self.calls = 0
        self.corners = corners                   # (g(x) -> values, [breakpoints]) or None
        self.n_corners = 0                       # corner crossings located by the last run
        self.corner_iterations = _CORNER_ITERATIONS
        # flow-map differences: sqrt(eps) for the fixed-step rk4 (a smooth map), sqrt(rtol) for adaptive steps
        self.fd_rel = REL_FORWARD if method == "rk4" else max(REL_FORWARD, float(np.sqrt(rtol)))

    def fy(self, x, p):
        self.calls += 1
        return evaluate_rhs(self.f, x, p)

    def derivs(self, x, p, fx=None):
        if self.jac is not None:
            J = evaluate_rhs(self.jac, x, p).reshape(self.n, -1)
            if J.shape == (self.n, self.n + 1):
                return J[:, :-1], J[:, -1]
            return J.reshape(self.n, self.n), parameter_derivative(self.fy, x, p, scale=self.p_scale)
        # finite differences inline (the same steps as analysis.finite_differences.jacobian, without its checks)
        n = self.n
        J = np.empty((n, n))
        if self.scheme == "forward" and fx is not None:
            h = REL_FORWARD * np.maximum(np.abs(x), self.scale)
            for j in range(n):
                e = np.zeros(n)
                e[j] = h[j]
                J[:, j] = (self.fy(x + e, p) - fx) / h[j]
            hp = REL_FORWARD * max(abs(p), self.p_scale)
            return J, (self.fy(x, p + hp) - fx) / hp
        h = REL_CENTRAL * np.maximum(np.abs(x), self.scale)
        for j in range(n):
            e = np.zeros(n)
            e[j] = h[j]
            J[:, j] = (self.fy(x + e, p) - self.fy(x - e, p)) / (2.0 * h[j])
        hp = REL_CENTRAL * max(abs(p), self.p_scale)
        return J, (self.fy(x, p + hp) - self.fy(x, p - hp)) / (2.0 * hp)

    def rhs(self, p, with_p):
        n = self.n

        def g(t, y):
            x = y[:n]
            fx = self.fy(x, p)
            J, fp = self.derivs(x, p, fx)
            Phi = y[n:n + n * n].reshape(n, n)
            out = [fx, (J @ Phi).ravel()]
            if with_p:
                out.append(J @ y[n + n * n:] + fp)
            return np.concatenate(out)
        return g

    def run(self, x0, T, p, *, with_p=True, samples=0, variational=True):
        """(x(T), M, dphi/dp, f(x(T)), (t, X) samples or None); raises FloatingPointError on failure.

        ``variational=False`` integrates ``f`` alone (M and dphi/dp are then None)."""
        from scipy.integrate import solve_ivp

        n = self.n
        if variational:
            y0 = np.concatenate([x0, np.eye(n).ravel()] + ([np.zeros(n)] if with_p else []))
            g = self.rhs(p, with_p)
        else:
            y0 = np.array(x0, dtype=float)
            with_p = False

            def g(t, y):
                return self.fy(y, p)
        if not (np.isfinite(T) and T > 0):
            raise FloatingPointError("non-positive period")
        ts = np.linspace(0.0, T, samples + 1) if samples else None
        if self.method == "rk4" and not variational and self.corners is not None:
            yT, fT, smp = self._rk4_cornered(y0, T, p, samples)
            return yT, None, None, fT, smp
        if self.method == "rk4":
            m = self.steps
            dt = T / m
            y = y0.copy()
            X = [y[:n].copy()] if samples else None
            every = max(1, m // samples) if samples else 0
            tt = [0.0] if samples else None
            with np.errstate(all="ignore"):
                for k in range(m):
                    t = k * dt
                    k1 = g(t, y)
                    k2 = g(t + dt / 2, y + dt / 2 * k1)
                    k3 = g(t + dt / 2, y + dt / 2 * k2)
                    k4 = g(t + dt, y + dt * k3)
                    y = y + dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
                    if not np.all(np.isfinite(y)):
                        raise FloatingPointError("non-finite state")
                    if samples and (k + 1) % every == 0:
                        X.append(y[:n].copy())
                        tt.append((k + 1) * dt)
            yT = y
            smp = (np.array(tt), np.array(X)) if samples else None
        else:
            def g_finite(t, y):               # solve_ivp's step control never ends on a NaN: stop there
                v = g(t, y)
                if not np.all(np.isfinite(v)):
                    raise FloatingPointError("non-finite f")
                return v

            with np.errstate(all="ignore"):
                sol = solve_ivp(g_finite, (0.0, T), y0, method=self.method, rtol=self.rtol, atol=self.atol,
                                dense_output=bool(samples))
            if sol.status != 0 or not np.all(np.isfinite(sol.y[:, -1])):
                raise FloatingPointError(f"integration failed: {sol.message}")
            yT = sol.y[:, -1]
            smp = (ts, sol.sol(ts)[:n].T) if samples else None
        xT = yT[:n]
        M = yT[n:n + n * n].reshape(n, n) if variational else None
        dp = yT[n + n * n:] if with_p else None
        return xT, M, dp, self.fy(xT, p), smp

    def _rk4_cornered(self, x0, T, p, samples, nodes=None):
        """Fixed-step RK4 over ``[0, T]`` whose steps end on every table corner crossed.

        The grid ``k T / steps`` is kept; a step in which a corner value (``corners[0](x)``, read right
        after ``f(x)``) crosses one of its breakpoints is split where it does: the sub-step length
        ``tau`` with ``g_i(RK4(x, tau)) = b`` is found by the secant method (the RK4 stage ``k1``
        reused, to ``|g_i - b| <= 1e-12 (1 + |b|)``), the step lands on the corner, and the rest of the
        step follows from there.  No stage of any step straddles a corner, so the discrete flow map is
        as smooth in ``x0`` as each linear piece of ``f``: its finite-difference derivatives (the
        monodromy) keep the RK4 accuracy instead of the O(dt) error of a step across a corner.
        ``nodes``, a list, receives every sub-step as ``(y, f(y), y_end, f(y_end), length)`` (what
        :meth:`magnus_monodromy` integrates the variational equations along).
        Returns ``(x(T), f(x(T)), samples or None)``."""
        g, bps = self.corners
        fy = self.fy
        m = self.steps
        dt = T / m
        y = np.array(x0, dtype=float)
        with np.errstate(all="ignore"):
            k1 = fy(y, p)
            v = np.asarray(g(y), float)
        bins = [int(np.searchsorted(b, vi, side="right")) for b, vi in zip(bps, v)]
        X = [y.copy()] if samples else None
        tt = [0.0] if samples else None
        every = max(1, m // samples) if samples else 0
        crossings = 0

        def rk4(y, k1, dt_sub):
            k2 = fy(y + dt_sub / 2 * k1, p)
            k3 = fy(y + dt_sub / 2 * k2, p)
            k4 = fy(y + dt_sub * k3, p)
            yn = y + dt_sub / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
            fn = fy(yn, p)
            return yn, fn, np.asarray(g(yn), float)

        with np.errstate(all="ignore"):
            for k in range(m):
                left = dt
                splits = 0
                while True:
                    yn, fn, vn = rk4(y, k1, left)
                    if not (np.all(np.isfinite(yn)) and np.all(np.isfinite(fn))):
                        raise FloatingPointError("non-finite state")
                    nb = [int(np.searchsorted(b, vi, side="right")) for b, vi in zip(bps, vn)]
                    changed = [i for i in range(len(bps)) if nb[i] != bins[i]]
                    if not changed or splits >= 64:
                        break
                    # the corner crossed first (linear estimate), then its crossing by the secant method
                    best = None
                    for i in changed:
                        up = vn[i] > v[i]
                        j = bins[i] if up else bins[i] - 1
                        if not 0 <= j < len(bps[i]) or vn[i] == v[i]:
                            continue
                        b = bps[i][j]
                        tau = left * (b - v[i]) / (vn[i] - v[i])
                        if best is None or tau < best[0]:
                            best = (tau, i, b, up)
                    if best is None:
                        break
                    tau, i, b, up = best
                    ta, sa, tb, sb = 0.0, v[i] - b, left, vn[i] - b
                    yc = fc = vc = None
                    # a fixed number of secant iterations (no tolerance test): the landing time is then a
                    # smooth function of the step's start, and so is the flow map
                    for _ in range(self.corner_iterations):
                        tau = ta - sa * (tb - ta) / (sb - sa) if sb != sa else 0.5 * (ta + tb)
                        if not (0.0 < tau < left):
                            tau = 0.5 * left
                        yc, fc, vc = rk4(y, k1, tau)
                        sc = vc[i] - b
                        if sc == 0.0:
                            break
                        ta, sa, tb, sb = tb, sb, tau, sc     # secant on the newest two points
                    if tau <= 1e-9 * dt or tau >= left * (1.0 - 1e-9) or not np.all(np.isfinite(yc)):
                        bins[i] = nb[i]                      # grazing the corner: no split for it
                        continue
                    nbc = [int(np.searchsorted(bb, vi, side="right")) for bb, vi in zip(bps, vc)]
                    for c in range(len(bps)):                # every corner landed on: the side it moves to
                        bc = bps[c]
                        jc = int(np.argmin(np.abs(bc - vc[c]))) if len(bc) else 0
                        if len(bc) and abs(vc[c] - bc[jc]) <= 1e-9 * (1.0 + abs(bc[jc])) and vn[c] != v[c]:
                            nbc[c] = jc + 1 if vn[c] > v[c] else jc
                    if nodes is not None:
                        nodes.append((y, k1, yc, fc, tau))
                    y, k1, v, bins = yc, fc, vc, nbc
                    left -= tau
                    splits += 1
                    crossings += 1
                if nodes is not None:
                    nodes.append((y, k1, yn, fn, left))
                y, k1, v, bins = yn, fn, vn, nb
                if samples and (k + 1) % every == 0:
                    X.append(y.copy())
                    tt.append((k + 1) * dt)
        self.n_corners = crossings
        smp = (np.array(tt), np.array(X)) if samples else None
        return y, k1, smp

    def landed_run(self, x0, T, p, samples=0):
        """The fixed-step RK4 orbit with its sub-steps recorded: ``(x(T), f(x(T)), samples, nodes)``.

        The steps land on the corners when there are corners (:meth:`_rk4_cornered`), else plain steps."""
        if not (np.isfinite(T) and T > 0):
            raise FloatingPointError("non-positive period")
        nodes = []
        saved = self.corners
        if saved is None:
            self.corners = (lambda x: (), [])
        try:
            yT, fT, smp = self._rk4_cornered(np.asarray(x0, float), T, p, samples, nodes=nodes)
        finally:
            self.corners = saved
        return yT, fT, smp, nodes

    def _jacobian_at(self, x, p, with_p):
        """``[f_x | f_p]`` at ``x`` by forward differences about ``f(x)`` (``n + 2`` calls; ``n + 1`` without
        ``f_p``), the steps of :meth:`derivs`'s forward scheme."""
        n = self.n
        f0 = self.fy(x, p)
        A = np.empty((n, n + 1 if with_p else n))
        h = REL_FORWARD * np.maximum(np.abs(x), self.scale)
        for j in range(n):
            e = np.zeros(n)
            e[j] = h[j]
            A[:, j] = (self.fy(x + e, p) - f0) / h[j]
        if with_p:
            hp = REL_FORWARD * max(abs(p), self.p_scale)
            A[:, n] = (self.fy(x, p + hp) - f0) / hp
        if not np.all(np.isfinite(A)):
            raise FloatingPointError("non-finite Jacobian along the orbit")
        return A

    def magnus_monodromy(self, nodes, p, with_p=True):
        """The monodromy (and ``d phi / d p``) from the variational equations along a landed RK4 orbit.

        On each sub-step ``[t, t + h]`` of ``nodes`` (:meth:`landed_run`, which never straddles a table
        corner) the variational equations ``Phi' = f_x Phi``, ``psi' = f_x psi + f_p`` are advanced by
        the fourth-order Magnus integrator at the two Gauss points ``c = 1/2 -+ sqrt(3)/6``:
        ``Omega = h/2 (A1 + A2) + sqrt(3) h^2 / 12 [A2, A1]``, ``[Phi psi; 0 1] <- exp(Omega) [Phi psi; 0 1]``
        with ``A = [[f_x, f_p], [0, 0]]``.  The state at a Gauss point is the cubic Hermite interpolant
        of the sub-step's ends and their ``f`` (error O(h^4), the same order); ``f_x`` and ``f_p`` there by
        forward differences, ``n + 2`` calls of ``f`` per Gauss point.  Inside a sub-step ``f`` is smooth,
        and since ``f`` is continuous across a corner the variational solution needs no jump there (the
        saltation matrix of a continuous vector field is the identity).  Returns ``(M, dphi/dp or None)``."""
        n = self.n
        m = n + 1 if with_p else n
        P = np.eye(m)
        r3 = np.sqrt(3.0)
        c1, c2 = 0.5 - r3 / 6.0, 0.5 + r3 / 6.0

        def hermite(s, y0, f0, y1, f1, dt):
            s2, s3 = s * s, s * s * s
            return ((2 * s3 - 3 * s2 + 1) * y0 + (s3 - 2 * s2 + s) * dt * f0 + (3 * s2 - 2 * s3) * y1
                    + (s3 - s2) * dt * f1)

        h_full = max((nd[4] for nd in nodes), default=0.0)
        for y0, f0, y1, f1, h in nodes:
            if h <= _MAGNUS_SHORT * h_full:
                # a short piece of a step split at a corner: the midpoint rule, local error O(h^3) below
                # the O(h_full^5) of the full steps' fourth-order rule
                A = self._jacobian_at(hermite(0.5, y0, f0, y1, f1, h), p, with_p)
                if with_p:
                    A = np.vstack([A, np.zeros(m)])
                P = _expm_small(h * A) @ P
                continue
            A1 = self._jacobian_at(hermite(c1, y0, f0, y1, f1, h), p, with_p)
            A2 = self._jacobian_at(hermite(c2, y0, f0, y1, f1, h), p, with_p)
            if with_p:
                A1 = np.vstack([A1, np.zeros(m)])
                A2 = np.vstack([A2, np.zeros(m)])
            Om = 0.5 * h * (A1 + A2) + (r3 / 12.0) * h * h * (A2 @ A1 - A1 @ A2)
            P = _expm_small(Om) @ P
        if not np.all(np.isfinite(P)):
            raise FloatingPointError("non-finite monodromy")
        return (P[:n, :n], P[:n, n]) if with_p else (P, None)

    def fd_monodromy(self, x0, T, p, xT):
        """``d phi(x0, T) / d x0`` by forward differences of the flow map (n integrations of f alone)."""
        n = self.n
        M = np.empty((n, n))
        h = self.fd_rel * np.maximum(np.abs(x0), self.scale)
        for j in range(n):
            e = np.zeros(n)
            e[j] = h[j]
            M[:, j] = (self.run(x0 + e, T, p, with_p=False, variational=False)[0] - xT) / h[j]
        return M


def _expm_small(A):
    """``exp(A)`` of a small matrix: Taylor polynomial of degree 12 after scaling to norm <= 1/2, then squaring.

    Truncation error below ``0.5**13 / 13! ~ 2e-14`` relative; about 15 products of (n, n) matrices, some
    50 times cheaper than :func:`scipy.linalg.expm` on the 14 x 14 matrices of the Magnus steps."""
    nrm = float(np.max(np.sum(np.abs(A), axis=1)))
    if not np.isfinite(nrm):
        return np.full_like(A, np.nan)
    s = max(0, int(np.ceil(np.log2(nrm / 0.5)))) if nrm > 0.5 else 0
    X = A / (2.0 ** s)
    E = np.eye(A.shape[0])
    for k in range(12, 0, -1):                  # Horner: I + X/1 (I + X/2 (I + ... X/12))
        E = np.eye(A.shape[0]) + (X @ E) / k
    for _ in range(s):
        E = E @ E
    return E


def integrate_variational(f, x0, T, p, *, jacobian=None, method="DOP853", rtol=1e-10, atol=1e-12, steps=2000):
    """Integrate ``f`` and its variational equations over ``[0, T]``.

    Parameters
    ----------
    f : callable
        ``f(x, p) -> dx/dt``.
    x0 : array_like
        Initial state, (n,).
    T : float
        Duration, > 0.
    p : float
        Parameter.
    jacobian : callable, optional
        ``jacobian(x, p)``: ``df/dx`` (n, n) or ``[df/dx | df/dp]`` (n, n + 1).
    method : str
        One of :data:`METHODS`.
    rtol : float
        Relative tolerance (solve_ivp methods).
    atol : float
        Absolute tolerance (solve_ivp methods).
    steps : int
        Steps over ``T`` of the fixed-step ``"rk4"``.

    Returns
    -------
    x_T : numpy.ndarray
        ``phi(x0, T)``, (n,).
    monodromy : numpy.ndarray
        ``d phi / d x0``, (n, n).
    dphi_dp : numpy.ndarray
        ``d phi / d p``, (n,).

    Raises
    ------
    InputError
        Unknown method.
    FloatingPointError
        The integration failed or became non-finite.
    """
    x0 = np.asarray(x0, dtype=float).ravel()
    fl = _Flow(f, x0.size, jacobian, method, rtol, atol, steps)
    xT, M, dp, _, _ = fl.run(x0, float(T), float(p))
    return xT, M, dp


def _resolve_corners(corners, sys, method):
    """The ``(g, breakpoints)`` pair of a ``corners`` argument (module doc), or None."""
    if corners is None or method != "rk4":
        return None
    if isinstance(corners, str):
        if corners != "auto":
            raise InputError(f"corners = {corners!r}: use 'auto', None or (g, breakpoints)")
        model = sys.model
        if model is None or not hasattr(model, "table_corners") or not hasattr(model, "corner_values"):
            return None
        tc = model.table_corners
        if not tc:
            return None
        return (lambda x: model.corner_values()), [np.asarray(b, float) for _, b in tc]
    try:
        g, bps = corners
        bps = [np.sort(np.asarray(b, float).ravel()) for b in bps]
    except (TypeError, ValueError):
        raise InputError("corners must be 'auto', None or a pair (g(x) -> values, [breakpoints per value])") \
            from None
    if not callable(g):
        raise InputError("corners: g must be callable, g(x) -> one value per breakpoint array")
    return g, bps


def _sort_floquet(mu):
    mu = np.asarray(mu, dtype=complex)
    i = int(np.argmin(np.abs(mu - 1.0)))
    rest = np.delete(mu, i)
    rest = rest[np.argsort(-np.abs(rest), kind="stable")]
    return np.concatenate([[mu[i]], rest])


def _extrema(t, X):
    """Max and min of each column, refined by a parabola through the extreme sample and its neighbours
    (periodic samples: the last sample repeats the first)."""
    Y = X[:-1] if X.shape[0] > 2 else X
    m = Y.shape[0]
    out_max, out_min = np.empty(Y.shape[1]), np.empty(Y.shape[1])
    for j in range(Y.shape[1]):
        y = Y[:, j]
        for sign, out in ((1.0, out_max), (-1.0, out_min)):
            k = int(np.argmax(sign * y))
            y0, y1, y2 = y[(k - 1) % m], y[k], y[(k + 1) % m]
            den = y0 - 2 * y1 + y2
            if den != 0 and m >= 3:
                d = 0.5 * (y0 - y2) / den
                v = y1 - 0.25 * (y0 - y2) * d
                out[j] = v if sign * v >= sign * y1 else y1
            else:
                out[j] = y1
    return out_max, out_min


def _newton_cycle(fl, x0, T, p, x_ref, f_ref, tol, max_newton):
    n = fl.n
    for it in range(1, max_newton + 1):
        xT, M, _, fT, _ = fl.run(x0, T, p, with_p=False)
        G = np.append(xT - x0, f_ref @ (x0 - x_ref))
        D = np.zeros((n + 1, n + 1))
        D[:n, :n] = M - np.eye(n)
        D[:n, n] = fT
        D[n, :n] = f_ref
        try:
            d = np.linalg.solve(D, G)
        except np.linalg.LinAlgError:
            raise FloatingPointError("singular shooting matrix") from None
        x0 = x0 - d[:n]
        T = T - d[n]
        if not (np.all(np.isfinite(x0)) and np.isfinite(T) and T > 0):
            raise FloatingPointError("Newton left the admissible region")
        if np.max(np.abs(d)) <= tol * (1.0 + max(np.max(np.abs(x0)), T)):
            return x0, T, it
    raise FloatingPointError("shooting Newton did not converge")


def _newton_cycle_fd(fl, x0, T, p, x_ref, f_ref, tol, max_newton, broyden):
    """Shooting Newton with the monodromy by forward differences of the flow map (n + 1 integrations of f
    alone per iteration), or, with ``broyden``, only at the first iterate and then rank-one (good Broyden)
    updates of the shooting matrix (one integration per iteration).  Returns (x0, T, iterations, xT)."""
    n = fl.n
    D = None
    G_old = u_old = None
    for it in range(1, max_newton + 1):
        xT, _, _, fT, _ = fl.run(x0, T, p, with_p=False, variational=False)
        G = np.append(xT - x0, f_ref @ (x0 - x_ref))
        u = np.append(x0, T)
        if D is None or not broyden:
            D = np.zeros((n + 1, n + 1))
            D[:n, :n] = fl.fd_monodromy(x0, T, p, xT) - np.eye(n)
            D[n, :n] = f_ref
        else:
            du, dG = u - u_old, G - G_old
            D[:n] += np.outer(dG[:n] - D[:n] @ du, du) / float(du @ du)
        D[:n, n] = fT                           # d(xT)/dT is exact: f at the end point
        try:
            d = np.linalg.solve(D, G)
        except np.linalg.LinAlgError:
            raise FloatingPointError("singular shooting matrix") from None
        G_old, u_old = G, u
        x0 = x0 - d[:n]
        T = T - d[n]
        if not (np.all(np.isfinite(x0)) and np.isfinite(T) and T > 0):
            raise FloatingPointError("Newton left the admissible region")
        if np.max(np.abs(d)) <= tol * (1.0 + max(np.max(np.abs(x0)), T)):
            return x0, T, it
    raise FloatingPointError("shooting Newton did not converge")


def _newton_cycle_magnus(fl, x0, T, p, x_ref, f_ref, tol, max_newton):
    """Shooting with the monodromy from the variational equations along the landed RK4 orbit
    (:meth:`_Flow.magnus_monodromy`) at the first iterate, good-Broyden rank-one updates after (one
    integration of ``f`` per iteration; the ``d/dT`` column ``f(x(T))`` exact), a fresh monodromy where
    the updates stall.  Returns (x0, T, iterations)."""
    n = fl.n
    D = None
    G_old = u_old = None
    prev = np.inf
    for it in range(1, max_newton + 1):
        xT, fT, _, nodes = fl.landed_run(x0, T, p)
        G = np.append(xT - x0, f_ref @ (x0 - x_ref))
        if not np.all(np.isfinite(G)):
            raise FloatingPointError("non-finite flow")
        u = np.append(x0, T)
        if D is None:
            D = np.zeros((n + 1, n + 1))
            D[:n, :n] = fl.magnus_monodromy(nodes, p, with_p=False)[0] - np.eye(n)
            D[n, :n] = f_ref
        else:
            du, dG = u - u_old, G - G_old
            D[:n] += np.outer(dG[:n] - D[:n] @ du, du) / float(du @ du)
        D[:n, n] = fT
        try:
            d = np.linalg.solve(D, G)
        except np.linalg.LinAlgError:
            raise FloatingPointError("singular shooting matrix") from None
        nd = float(np.max(np.abs(d)))
        if it > 2 and nd > 0.5 * prev:                  # the rank-one updates stall: a fresh monodromy
            D = None
            prev = np.inf
            continue
        G_old, u_old = G, u
        x0 = x0 - d[:n]
        T = T - d[n]
        if not (np.all(np.isfinite(x0)) and np.isfinite(T) and T > 0):
            raise FloatingPointError("Newton left the admissible region")
        if nd <= tol * (1.0 + max(np.max(np.abs(x0)), T)):
            return x0, T, it
        prev = nd
    raise FloatingPointError("shooting Newton did not converge")


def _finish_magnus(fl, x0, T, p, samples):
    """The Cycle at a converged (x0, T): one sampled landed integration and its Magnus monodromy."""
    xT, _, (t, X), nodes = fl.landed_run(x0, T, p, samples=samples)
    M = fl.magnus_monodromy(nodes, p, with_p=False)[0]
    mu = _sort_floquet(np.linalg.eigvals(M))
    xmax, xmin = _extrema(t, X)
    return Cycle(p=float(p), period=float(T), x0=x0.copy(), amplitude=0.5 * (xmax - xmin), floquet=mu,
                 stable=bool(np.all(np.abs(mu[1:]) < 1.0)), x_min=xmin, x_max=xmax,
                 residual=float(np.max(np.abs(xT - x0))), monodromy=M, t=t, orbit=X, n_f_calls=fl.calls)


def _finish_fd(fl, x0, T, p, samples):
    """The Cycle at a converged (x0, T): one sampled integration of f and the monodromy by forward
    differences of the flow map (n more integrations)."""
    xT, _, _, _, (t, X) = fl.run(x0, T, p, with_p=False, samples=samples, variational=False)
    M = fl.fd_monodromy(x0, T, p, xT)
    mu = _sort_floquet(np.linalg.eigvals(M))
    xmax, xmin = _extrema(t, X)
    return Cycle(p=float(p), period=float(T), x0=x0.copy(), amplitude=0.5 * (xmax - xmin), floquet=mu,
                 stable=bool(np.all(np.abs(mu[1:]) < 1.0)), x_min=xmin, x_max=xmax,
                 residual=float(np.max(np.abs(xT - x0))), monodromy=M, t=t, orbit=X, n_f_calls=fl.calls)


#: how find_cycle obtains the monodromy matrix
MONODROMY = ("variational", "fd", "broyden", "magnus")
#: how continue_cycles obtains the shooting Jacobian
BRANCH_MONODROMY = ("variational", "fd", "magnus")


def _finish(fl, x0, T, p, samples):
    xT, M, _, _, (t, X) = fl.run(x0, T, p, with_p=False, samples=samples)
    mu = _sort_floquet(np.linalg.eigvals(M))
    xmax, xmin = _extrema(t, X)
    stable = bool(np.all(np.abs(mu[1:]) < 1.0))
    return Cycle(p=float(p), period=float(T), x0=x0.copy(), amplitude=0.5 * (xmax - xmin), floquet=mu,
                 stable=stable, x_min=xmin, x_max=xmax, residual=float(np.max(np.abs(xT - x0))), monodromy=M,
                 t=t, orbit=X, n_f_calls=fl.calls)


def find_cycle(model, x0, p, period_guess, *, options: ContinuationOptions | None = None, jacobian=None,
               method="DOP853", rtol=1e-10, atol=1e-12, steps=2000, samples=400, scale=None,
               monodromy="variational", corners="auto") -> Cycle:
    """A periodic orbit near ``x0`` with period near ``period_guess``, by single shooting.

    Parameters
    ----------
    model : ContinuationModel or callable
        The system (a model: its ``rhs`` and ``scale`` are used) or ``f(x, p) -> dx/dt``.
    x0 : array_like
        A point near the orbit, (n,); also the reference of the phase condition.
    p : float
        Parameter.
    period_guess : float
        Approximate period, > 0.
    options : ContinuationOptions, optional
        ``tol`` (Newton tolerance on the step, relative; default 1e-9), ``max_newton`` (Newton
        iterations, default 20) and ``scheme`` (finite differences of ``f_x``, ``f_p`` in the
        variational equations, default ``"central"``: ``2n + 3`` calls per right-hand side,
        error O(h^2); ``"forward"``: ``n + 2`` calls, error O(h), about 1e-8 relative, enough
        for diagrams at half the cost).
    jacobian : callable, optional
        ``jacobian(x, p)``: ``df/dx`` or ``[df/dx | df/dp]``; default finite differences.
    method : str
        One of :data:`METHODS`.
    rtol : float
        Relative tolerance of solve_ivp.
    atol : float
        Absolute tolerance of solve_ivp.
    steps : int
        Steps per period of ``method="rk4"``.
    samples : int
        Samples of the orbit kept (amplitudes are refined by parabolic interpolation).
    scale : array_like, optional
        Typical magnitude of each state (finite-difference steps); default the model's, else 1.
    monodromy : {"variational", "fd", "broyden", "magnus"}
        How the Newton iteration and the Floquet multipliers get the monodromy
        matrix.  ``"variational"`` (default): the variational equations
        (``f_x`` by finite differences at every stage, ``2n + 3`` calls per
        right-hand side).  ``"fd"``: forward differences of the flow map, ``n + 1``
        integrations of ``f`` alone per Newton iteration.  ``"broyden"``: the
        flow-map differences only at the first iterate, then good-Broyden
        rank-one updates of the shooting matrix (one integration of ``f`` per
        iteration, its ``d/dT`` column exact), and once more at the solution for
        the Floquet multipliers: about ``(2 (n + 1) + k) m`` calls in all for
        ``k`` iterations and ``m`` calls per integration (``4 steps`` with
        ``"rk4"``), against ``k (2n + 3) m`` for ``"variational"``.  The
        difference steps are ``sqrt(eps)`` relative with ``method="rk4"`` (a
        smooth map: multipliers good to about 1e-7) and ``sqrt(rtol)`` with the
        adaptive methods (whose step selection makes the map rough: prefer
        ``"rk4"`` here).  ``"magnus"`` (``method="rk4"`` only): the variational
        equations integrated along the landed RK4 orbit by the fourth-order
        Magnus rule at the two Gauss points of each sub-step (``f_x``, ``f_p`` by
        forward differences there, ``2 (n + 1)`` calls per sub-step: about half
        the ``n`` integrations of ``"fd"`` on a smooth orbit, a quarter on one
        crossing many table corners, whose landing sub-steps the flow-map
        differences repeat per integration), at the first iterate and at the
        solution, good-Broyden updates in between; multipliers good to
        O((T/steps)^4) (the trivial one within 1e-5 of 1 on the f16ha Hopf cycles at
        60 steps).  ``jacobian`` and ``scheme`` are not used by these paths.
    corners : {"auto", None} or (callable, sequence of array_like)
        Corners of a piecewise-smooth ``f`` (linear table interpolation) that the
        fixed-step ``"rk4"`` of the flow-map paths lands its steps on: a pair
        ``(g, breakpoints)``, ``g(x)`` returning one value per breakpoint array
        (called right after ``f(x, p)``), the derivatives of ``f`` jumping where a
        value crosses one of its breakpoints.  ``"auto"`` (default): the model's
        :attr:`~pyjsb_highalpha.analysis.model.AircraftModel.table_corners` and
        ``corner_values`` when it has them; None: plain fixed steps.  A step across a
        corner makes the flow map's derivative O(dt) wrong per crossing (the
        trivial Floquet multiplier of a table-driven model comes out 0.92-0.98 at
        100-200 steps per period); landing on the corners restores the RK4
        accuracy.  Each crossing costs a few secant RK4 sub-steps (4 calls each).

    Returns
    -------
    Cycle
        The orbit (``status == "completed"``), or, when the shooting fails, a :class:`Cycle`
        with ``success`` False, the reason in ``status``/``message``.

    Raises
    ------
    InputError
        Bad arguments (``x0`` an equilibrium or not finite, ``period_guess <= 0``, an unknown
        method, scheme or monodromy).
    """
    x0 = np.asarray(x0, dtype=float).ravel()
    if not np.all(np.isfinite(x0)) or not (np.isfinite(period_guess) and period_guess > 0):
        raise InputError("find_cycle: x0 must be finite and period_guess > 0")
    if monodromy not in MONODROMY:
        raise InputError(f"find_cycle: unknown monodromy {monodromy!r} (use one of {', '.join(MONODROMY)})")
    if monodromy == "magnus" and method != "rk4":
        raise InputError(f"find_cycle: monodromy='magnus' integrates along the fixed-step orbit: method must be "
                         f"'rk4', got {method!r}")
    sys = _system(model, "find_cycle", scale=scale)
    opts = _filled(options, "find_cycle", step=0.05, max_points=1, tol=1e-9, max_newton=20, scheme="central")
    p = float(p)
    fl = _Flow(sys.f, x0.size, jacobian, method, rtol, atol, steps, scale=sys.scale, scheme=opts.scheme,
               corners=_resolve_corners(corners, sys, method))

    def failed(status, message):
        n = x0.size
        return Cycle(p=p, period=float(period_guess), x0=x0.copy(), amplitude=np.full(n, np.nan),
                     floquet=np.zeros(0, complex), stable=False, x_min=np.full(n, np.nan), x_max=np.full(n, np.nan),
                     residual=np.nan, n_f_calls=fl.calls, status=status, message=f"find_cycle: {message}")

    f_ref = fl.fy(x0, p)
    if fl.guard.failure is not None:
        return failed("f_failed", fl.guard.failure.status())
    if not np.all(np.isfinite(f_ref)) or np.max(np.abs(f_ref)) == 0:
        raise InputError("find_cycle: f(x0, p) must be finite and non-zero (x0 is an equilibrium)")
    try:
        if monodromy == "variational":
            x, T, its = _newton_cycle(fl, x0.copy(), float(period_guess), p, x0.copy(), f_ref, opts.tol,
                                      opts.max_newton)
            cyc = _finish(fl, x, T, p, samples)
        elif monodromy == "magnus":
            x, T, its = _newton_cycle_magnus(fl, x0.copy(), float(period_guess), p, x0.copy(), f_ref, opts.tol,
                                             opts.max_newton)
            cyc = _finish_magnus(fl, x, T, p, samples)
        else:
            x, T, its = _newton_cycle_fd(fl, x0.copy(), float(period_guess), p, x0.copy(), f_ref, opts.tol,
                                         opts.max_newton, monodromy == "broyden")
            cyc = _finish_fd(fl, x, T, p, samples)
        cyc.message = f"periodic orbit found in {its} Newton iterations (residual {cyc.residual:.3g})"
        return cyc
    except FloatingPointError as exc:
        why = f"{exc}; {fl.guard.failure.status()}" if fl.guard.failure is not None else str(exc)
        return failed("newton_failed", f"no periodic orbit found from x0 at p = {p:g} ({why})")
    except EvaluationError as exc:                  # an analytic jacobian raising
        return failed("f_failed", exc.status())


@dataclass
class CycleBranch(_Outcome, TableResult):
    """A branch of periodic orbits computed by :func:`continue_cycles`.

    Attributes
    ----------
    p : numpy.ndarray
        Parameter, (n_points,).
    period : numpy.ndarray
        Period, (n_points,).
    amplitude : numpy.ndarray
        ``(max - min) / 2`` of each state, (n_points, n).
    floquet : numpy.ndarray
        Floquet multipliers, (n_points, n) complex, trivial one first.
    stable : numpy.ndarray
        Orbital stability, bool (n_points,).
    special_points : list of SpecialPoint
        Kinds ``"fold_cycle"``, ``"period_doubling"``, ``"torus"``; ``omega`` is None,
        ``eigenvalues`` holds the Floquet multipliers, ``x`` a point on the orbit.
    status : str
        Why the continuation stopped (as for equilibrium branches, plus ``"max_period"``).
    message : str
        What happened, where (``"reached p_max"``, ``"f failed at p=...: ..."``, ...).
    success : bool
        ``status`` is a limit the caller set (``"completed"``, ``"max_points"``, ``"max_period"``).
    x0 : numpy.ndarray
        A point on each orbit, (n_points, n).
    x_min : numpy.ndarray
        Minimum of each state over each orbit, (n_points, n).
    x_max : numpy.ndarray
        Maximum of each state over each orbit, (n_points, n).
    state_names : list of str
        Names of the states.
    parameter_name : str
        Name of the parameter.
    n_f_calls : int
        Calls of ``f`` made.
    """

    p: np.ndarray
    period: np.ndarray
    amplitude: np.ndarray
    floquet: np.ndarray
    stable: np.ndarray
    special_points: list = field(default_factory=list)
    status: str = ""
    message: str = ""
    x0: np.ndarray = field(default_factory=lambda: np.zeros((0, 0)))
    x_min: np.ndarray = field(default_factory=lambda: np.zeros((0, 0)))
    x_max: np.ndarray = field(default_factory=lambda: np.zeros((0, 0)))
    state_names: list = field(default_factory=list)
    parameter_name: str = "p"
    n_f_calls: int = 0

    def __len__(self):
        return len(self.p)

    def as_dict(self) -> dict[str, np.ndarray]:
        """Columns: parameter, ``period``, ``amplitude_<state>`` per state, ``stable``,
        ``max_floquet_modulus`` (largest non-trivial ``|mu|``).

        Returns
        -------
        dict of str to numpy.ndarray
        """
        pname = parameter_label(None, self.parameter_name, _cycle_columns(self.state_names))
        out = {pname: np.asarray(self.p, float), "period": np.asarray(self.period, float)}
        A = _rows(self.amplitude, len(self.p), len(self.state_names))
        for i, name in enumerate(self.state_names):
            out[f"amplitude_{name}"] = A[:, i]
        out["stable"] = np.asarray(self.stable, bool)
        fl = np.asarray(self.floquet)
        out["max_floquet_modulus"] = np.abs(fl[:, 1:]).max(axis=1) if fl.ndim == 2 and fl.shape[1] > 1 \
            else np.zeros(len(self.p))
        return out

    def plot(self, out=None, *, quantities=None, equilibria=None, **kw):
        """Draw the cycles' extremes against the parameter (dotted envelopes, stable orbits dotted black).

        Delegates to :func:`pyjsb_highalpha.io.plots.bifurcation.plot_branches` (its ``cycles``).

        Parameters
        ----------
        out : str or pathlib.Path, optional
            Image file to write.
        quantities : sequence of str, optional
            States to draw, one panel each (default all of :attr:`state_names`).
        equilibria : EquilibriumBranch or sequence of EquilibriumBranch, optional
            Equilibrium branches drawn under the cycles (e.g. the one with the Hopf point).
        **kw
            Passed on to ``plot_branches``; ``xlabel`` defaults to :attr:`parameter_name`.

        Returns
        -------
        matplotlib.figure.Figure
            Axis ``k`` shows quantity ``k``: the equilibrium lines first, then per
            extreme (min, max) a dotted envelope and the stable orbits' dots.
        """
        from pyjsb_highalpha.io.plots.bifurcation import plot_branches

        key = "param"
        quantities = list(self.state_names if quantities is None else quantities)
        if equilibria is not None and not isinstance(equilibria, (list, tuple)):
            equilibria = [equilibria]
        eq = [b._plot_mapping(key) for b in equilibria] if equilibria else []
        kw.setdefault("xlabel", self.parameter_name)
        return plot_branches(eq, out, quantities=quantities, cycles=[self._plot_mapping(key)], param=key, **kw)

    def _plot_mapping(self, key="param"):
        """The mapping plot_branches reads for a cycle branch: parameter, stable, <state>_min/_max."""
        m = {key: np.asarray(self.p, float), "stable": np.asarray(self.stable, bool)}
        lo = _rows(self.x_min, len(self.p), len(self.state_names))
        hi = _rows(self.x_max, len(self.p), len(self.state_names))
        for i, name in enumerate(self.state_names):
            m[f"{name}_min"] = lo[:, i]
            m[f"{name}_max"] = hi[:, i]
        return m

    def cycle(self, i) -> Cycle:
        """The orbit at point ``i`` as a :class:`Cycle` (without samples).

        Parameters
        ----------
        i : int
            Point index.

        Returns
        -------
        Cycle
        """
        return Cycle(p=float(self.p[i]), period=float(self.period[i]), x0=np.asarray(self.x0[i]).copy(),
                     amplitude=np.asarray(self.amplitude[i]).copy(), floquet=np.asarray(self.floquet[i]).copy(),
                     stable=bool(self.stable[i]), x_min=np.asarray(self.x_min[i]).copy(),
                     x_max=np.asarray(self.x_max[i]).copy())


def _cycle_columns(state_names):
    """The columns of a cycle-branch table besides the parameter."""
    return ["period", *(f"amplitude_{n}" for n in state_names), "stable", "max_floquet_modulus"]


# ------------------------------------------------------------ continuation engine
class _CPt:
    __slots__ = ("Y", "t", "D", "mu", "cyc", "ref", "fref")

    def __init__(self, Y, t, D, mu, cyc, ref, fref):
        self.Y, self.t, self.D, self.mu, self.cyc, self.ref, self.fref = Y, t, D, mu, cyc, ref, fref


class _CEngine:
    def __init__(self, fl, n, w, tol, max_newton, samples):
        self.fl, self.n, self.w, self.tol, self.max_newton, self.samples = fl, n, w, tol, max_newton, samples

    def unpack(self, Y):
        y = Y * self.w
        return y[:self.n], float(y[self.n]), float(y[self.n + 1])

    def system(self, Y, ref, fref):
        """(G (n+1), DG scaled (n+1, n+2), M); keeps the integration's orbit samples in self.last."""
        n = self.n
        x0, T, p = self.unpack(Y)
        xT, M, dp, fT, smp = self.fl.run(x0, T, p, with_p=True, samples=self.samples)
        self.last = (x0, T, p, xT, M, smp)
        G = np.append(xT - x0, fref @ (x0 - ref))
        D = np.zeros((n + 1, n + 2))
        D[:n, :n] = M - np.eye(n)
        D[:n, n] = fT
        D[:n, n + 1] = dp
        D[n, :n] = fref
        return G, D * self.w, M

    def correct(self, Yp, t, ref, fref, max_it=None):
        """Full Newton on G = 0, t.(Y - Yp) = 0. Returns (Y, D, M, its) or raises FloatingPointError."""
        Y = Yp.copy()
        prev = np.inf
        for it in range(1, (max_it or self.max_newton) + 1):
            G, D, M = self.system(Y, ref, fref)
            if not np.all(np.isfinite(G)):
                raise FloatingPointError("non-finite flow")
            try:
                d = np.linalg.solve(np.vstack([D, t]), np.append(G, t @ (Y - Yp)))
            except np.linalg.LinAlgError:
                raise FloatingPointError("singular Jacobian") from None
            Y = Y - d
            nd = float(np.max(np.abs(d)))
            if not np.isfinite(nd) or Y[self.n] <= 0:
                raise FloatingPointError("Newton left the admissible region")
            if nd <= self.tol * (1.0 + float(np.max(np.abs(Y)))):
                return Y, D, M, it
            if it > 2 and nd > 0.9 * prev:
                raise FloatingPointError("diverging corrector")
            prev = nd
        raise FloatingPointError("no convergence")

    def point(self, Y, D, t_prev, direction=None):
        n = self.n
        x0, T, p = self.unpack(Y)
        # Floquet multipliers and extrema from the last Newton iteration's integration (at most a
        # corrector step, <= tol, away from Y); a fresh integration only if there is none
        last = getattr(self, "last", None)
        if last is None or np.max(np.abs(last[0] - x0)) > 1e3 * self.tol * (1 + np.max(np.abs(x0))):
            cyc = _finish(self.fl, x0, T, p, self.samples)
        else:
            _, _, _, xT, M, (t, X) = last
            mu = _sort_floquet(np.linalg.eigvals(M))
            xmax, xmin = _extrema(t, X)
            cyc = Cycle(p=float(p), period=float(T), x0=x0.copy(), amplitude=0.5 * (xmax - xmin), floquet=mu,
                        stable=bool(np.all(np.abs(mu[1:]) < 1.0)), x_min=xmin, x_max=xmax,
                        residual=float(np.max(np.abs(xT - last[0]))), monodromy=M, t=t, orbit=X)
        # tangent: null vector of D oriented along t_prev
        if t_prev is not None:
            e = np.zeros(n + 2)
            e[-1] = 1.0
            t = np.linalg.solve(np.vstack([D, t_prev]), e)
        else:
            t = np.linalg.svd(D)[2][-1]
            if direction is not None and t[-1] * direction < 0:
                t = -t
        t = t / np.linalg.norm(t)
        return _CPt(Y=Y, t=t, D=D, mu=cyc.floquet, cyc=cyc, ref=x0.copy(), fref=self.fl.fy(x0, p))


def _bordered_jacobian(M, fT, dp, fref, w):
    """The corrector's bordered Jacobian of the periodic-orbit system ``(x(T) - x0, fref . (x0 - ref))``
    in ``(x0, T, p)``: ``[[M - I, f(x(T)), dx(T)/dp], [fref, 0, 0]]``, scaled column-wise by ``w``."""
    n = M.shape[0]
    D = np.zeros((n + 1, n + 2))
    D[:n, :n] = M - np.eye(n)
    D[:n, n] = fT
    D[:n, n + 1] = dp
    D[n, :n] = fref
    return D * w


class _CEngineFD(_CEngine):
    """The continuation engine with flow-map differences (``monodromy="fd"``): Broyden corrector.

    The corrector starts from the Jacobian of the last computed point and updates it by good-Broyden
    rank-one corrections (the exact ``d x(T)/dT = f(x(T))`` column and the linear phase row refreshed),
    one integration of ``f`` per iteration; where that stalls (or does not converge in ``max_newton``
    iterations) the Jacobian is recomputed at the iterate (``n + 1`` integrations: forward differences
    of the flow map in each state and in ``p``) and the iteration continues.  At the converged point
    the Jacobian is computed afresh: its monodromy gives the Floquet multipliers and its null vector
    the tangent.  (Before issue 22 the corrector was a chord iteration without the rank-one updates.)"""

    D_chord = None

    def system(self, Y, ref, fref, jac=True):
        x0, T, p = self.unpack(Y)
        fl = self.fl
        xT, _, _, fT, smp = fl.run(x0, T, p, with_p=False, samples=self.samples, variational=False)
        G = np.append(xT - x0, fref @ (x0 - ref))
        if not jac:
            return G, None, None, fT
        M = fl.fd_monodromy(x0, T, p, xT)
        hp = fl.fd_rel * max(abs(p), fl.p_scale)
        dp = (fl.run(x0, T, p + hp, with_p=False, variational=False)[0] - xT) / hp
        self.last = (x0, T, p, xT, M, smp)
        D = _bordered_jacobian(M, fT, dp, fref, self.w)
        self.D_chord = D
        return G, D, M

    def final_system(self, Y, ref, fref):
        """``system`` at a converged ``Y`` (the point's own Jacobian and monodromy)."""
        return self.system(Y, ref, fref)

    def correct(self, Yp, t, ref, fref, max_it=None, final_jacobian=True):
        n = self.n
        Y = Yp.copy()
        D = self.D_chord
        fresh = D is None
        if fresh:
            G, D, _ = self.system(Y, ref, fref)
        else:
            G, _, _, fT = self.system(Y, ref, fref, jac=False)
            D = D.copy()
            D[:n, n] = fT * self.w[n]
        D[n] = np.append(fref, [0.0, 0.0]) * self.w     # the phase row: exact (linear)
        prev = np.inf
        limit = max_it or self.max_newton
        it = 0
        while it < 2 * limit:
            it += 1
            if not np.all(np.isfinite(G)):
                raise FloatingPointError("non-finite flow")
            try:
                d = np.linalg.solve(np.vstack([D, t]), np.append(G, t @ (Y - Yp)))
            except np.linalg.LinAlgError:
                raise FloatingPointError("singular Jacobian") from None
            nd = float(np.max(np.abs(d)))
            if not np.isfinite(nd):
                raise FloatingPointError("Newton left the admissible region")
            if (it > 2 and nd > 0.5 * prev) or it == limit:
                if fresh:
                    raise FloatingPointError("diverging corrector" if nd > 0.5 * prev else "no convergence")
                G, D, _ = self.system(Y, ref, fref)          # a fresh Jacobian at the iterate
                D = D.copy()
                fresh = True
                prev = np.inf
                continue
            Y = Y - d
            if Y[self.n] <= 0:
                raise FloatingPointError("Newton left the admissible region")
            if nd <= self.tol * (1.0 + float(np.max(np.abs(Y)))):
                if not final_jacobian:
                    return Y, D
                _, D, M = self.final_system(Y, ref, fref)    # the point's own Jacobian and monodromy
                return Y, D, M, it
            G_new, _, _, fT = self.system(Y, ref, fref, jac=False)
            # good Broyden on the flow rows (the step was -d); the d/dT column and the phase row stay exact
            dG = G_new - G
            D[:n] += np.outer(dG[:n] + D[:n] @ d, -d) / float(d @ d)
            D[:n, n] = fT * self.w[n]
            G = G_new
            prev = nd
        raise FloatingPointError("no convergence")


class _CEngineMagnus(_CEngineFD):
    """The continuation engine of ``monodromy="magnus"``: Broyden corrector, Magnus monodromy at each point.

    The shooting Jacobian ``[M - I, f(x(T)), d phi/dp]`` comes from the variational equations along the
    landed RK4 orbit (:meth:`_Flow.magnus_monodromy`, ``2 (n + 2)`` calls of ``f`` per sub-step) at every
    computed point: its monodromy gives the Floquet multipliers, its null vector the tangent.  The corrector
    starts from the last point's Jacobian and updates it by good-Broyden rank-one corrections (one
    integration of ``f`` per iteration, the exact ``d x(T)/dT = f(x(T))`` column refreshed); where that
    stalls the Jacobian is recomputed at the iterate once."""

    _run = None                               # (Y, x(T), f(x(T)), samples, sub-steps) of the last integration

    def system(self, Y, ref, fref, jac=True):
        x0, T, p = self.unpack(Y)
        xT, fT, smp, nodes = self.fl.landed_run(x0, T, p, samples=self.samples)
        self._run = (Y.copy(), xT, fT, smp, nodes)
        G = np.append(xT - x0, fref @ (x0 - ref))
        if not jac:
            return G, None, None, fT
        if not np.all(np.isfinite(G)):
            raise FloatingPointError("non-finite flow")
        D, M = self._jacobian(x0, T, p, xT, fT, smp, nodes, fref)
        self.G_last = G
        return G, D, M

    def _jacobian(self, x0, T, p, xT, fT, smp, nodes, fref):
        M, dp = self.fl.magnus_monodromy(nodes, p, with_p=True)
        self.last = (x0, T, p, xT, M, smp)
        D = _bordered_jacobian(M, fT, dp, fref, self.w)
        self.D_chord = D
        return D, M

    def final_system(self, Y, ref, fref):
        """The Jacobian along the last iteration's orbit (a corrector step, <= tol, from ``Y``): no new
        integration of the orbit itself."""
        run = self._run
        if run is None or np.max(np.abs(run[0] - Y)) > 1e3 * self.tol * (1.0 + float(np.max(np.abs(Y)))):
            return self.system(Y, ref, fref)
        Yr, xT, fT, smp, nodes = run
        x0, T, p = self.unpack(Yr)
        D, M = self._jacobian(x0, T, p, xT, fT, smp, nodes, fref)
        return np.append(xT - x0, fref @ (x0 - ref)), D, M


def _pd_test(mu):
    return float(np.real(np.prod(mu[1:] + 1.0)))


def _torus_count(mu, tol=1e-9):
    m = mu[1:]
    return int(np.sum((np.abs(m.imag) > tol) & (np.abs(m) > 1.0)))


def _cycle_special(eng, kind, pt, index, note=""):
    from pyjsb_highalpha.analysis.continuation import SpecialPoint

    x0, T, p = eng.unpack(pt.Y)
    ty = pt.t * eng.w
    return SpecialPoint(kind=kind, p=p, x=x0.copy(), index=index, omega=None, eigenvalues=pt.mu.copy(), note=note,
                        tangent=ty / np.linalg.norm(ty))


#: evaluations of the test function when locating a special point of cycles (Illinois; the bisection
#: steps it falls back to at a table corner, where the test function jumps, halve the bracket)
_CYCLE_LOCATE_MAXIT = 14
#: relative width (of the arclength step) to which a special point of cycles is located
_CYCLE_LOCATE_XTOL = 1e-6
#: relative width (of the arclength step) to which a fold of cycles is located by Brent's method, and its
#: evaluations at most (a fold at a table corner, where p(s) has a kink, takes golden sections: 0.618 each)
_FOLD_XTOL = 1e-3
_FOLD_MAXIT = 10


def _locate_fold_light(eng, pk, pk1, ds, index):
    """The fold of cycles between pk and pk1 as the extremum of ``p`` along the branch (flow-map engines).

    A fold is where the branch's tangent has no ``p`` component, i.e. where ``p(s)`` (the cycle on the
    hyperplane ``pk.t . (Y - pk.Y) = s``) is extremal; the extremum is a maximum when ``dp/ds`` goes from
    positive to negative.  Brent's method (:func:`scipy.optimize.minimize_scalar`, bounded: parabolic
    steps, golden sections at a table corner where ``p(s)`` has a kink) needs only ``p`` at corrected
    cycles, i.e. a Broyden corrector per evaluation and no monodromy; the located cycle alone gets its
    own.  Returns the SpecialPoint or None."""
    from scipy.optimize import minimize_scalar

    sign = 1.0 if pk.t[-1] > 0 else -1.0          # +1: p increases from pk, a maximum between
    base = pk.Y
    known = {0.0: pk.Y, ds: pk1.Y}

    def corrected(s):
        ss = np.array(sorted(known))
        off = np.array([known[v] - (base + v * pk.t) for v in ss])
        guess = base + s * pk.t + np.array([np.interp(s, ss, off[:, j]) for j in range(base.size)])
        Y, _ = eng.correct(guess, pk.t, pk.ref, pk.fref, max_it=2 * eng.max_newton, final_jacobian=False)
        known[s] = Y
        return Y

    def obj(s):
        try:
            return -sign * float(corrected(float(s))[-1])
        except (FloatingPointError, np.linalg.LinAlgError):
            return np.inf

    res = minimize_scalar(obj, bounds=(0.0, ds) if ds > 0 else (ds, 0.0), method="bounded",
                          options={"xatol": _FOLD_XTOL * abs(ds), "maxiter": _FOLD_MAXIT})
    s_at = float(res.x)
    if not np.isfinite(res.fun):
        return None
    Y0 = known.get(s_at, base + s_at * pk.t)
    try:
        Y, D, M, _ = eng.correct(Y0, pk.t, pk.ref, pk.fref, max_it=2 * eng.max_newton)
        pt = eng.point(Y, D, pk.t)
    except (FloatingPointError, np.linalg.LinAlgError):
        return None
    note = "" if res.success else (f"located to {_FOLD_MAXIT} evaluations of p (not to {_FOLD_XTOL:g} of the step: "
                                   f"p(s) has a kink there, a table corner)")
    return _cycle_special(eng, "fold_cycle", pt, index, note=note)


def _locate_cycle(eng, kind, pk, pk1, ds, index):
    """The special point between pk and pk1 (``ds`` apart on pk's tangent).

    A fold of cycles with a flow-map engine (``monodromy="fd"``/``"magnus"``): :func:`_locate_fold_light`.
    Otherwise the Illinois method on the test function, each evaluation a corrected cycle with its own
    monodromy.  The engine's chord is restored afterwards, so that the branch does not depend on
    whether special points are located."""
    from pyjsb_highalpha.analysis.continuation import _illinois

    saved = getattr(eng, "D_chord", None)
    try:
        if kind == "fold_cycle" and isinstance(eng, _CEngineFD):
            return _locate_fold_light(eng, pk, pk1, ds, index)
        cache = {0.0: pk, ds: pk1}

        def pt_at(s):
            if s not in cache:
                try:
                    Y, D, M, _ = eng.correct(pk.Y + s * pk.t, pk.t, pk.ref, pk.fref, max_it=2 * eng.max_newton)
                    cache[s] = eng.point(Y, D, pk.t)
                except (FloatingPointError, np.linalg.LinAlgError):
                    cache[s] = None
            return cache[s]

        def g(s):
            pt = pt_at(s)
            if pt is None:
                return None
            return float(pt.t[-1]) if kind == "fold_cycle" else _pd_test(pt.mu)

        g0, g1 = g(0.0), g(ds)
        if g0 is None or g1 is None or g0 * g1 > 0:
            return None
        xtol = 1e-10 if not isinstance(eng, _CEngineFD) else _CYCLE_LOCATE_XTOL * abs(ds)
        res = _illinois(g, 0.0, g0, ds, g1, xtol=xtol, maxit=40 if xtol == 1e-10 else _CYCLE_LOCATE_MAXIT)
        if res is None:
            return None
        pt = pt_at(res[0])
        return None if pt is None else _cycle_special(eng, kind, pt, index)
    finally:
        if saved is not None:
            eng.D_chord = saved


def _hopf_start(fl, hopf, eps, w, jacobian):
    """First cycle near a Hopf point: (Y_pred, t0, ref, fref) in scaled coordinates."""
    x_h, p_h = np.asarray(hopf.x, float), float(hopf.p)
    n = x_h.size
    J = fl.derivs(x_h, p_h)[0]
    lam, V = np.linalg.eig(J)
    omega = hopf.omega if hopf.omega else float(np.max(np.abs(lam.imag)))
    if not (omega and omega > 0):
        raise InputError("continue_cycles: the Hopf point has no positive omega")
    k = int(np.argmin(np.abs(lam - 1j * omega)))
    q = V[:, k] / w[:n]                                  # in scaled coordinates
    # rotate q so that Re q . Im q = 0 and |Re q| >= |Im q|
    a, b = q.real, q.imag
    th = 0.5 * np.arctan2(2 * a @ b, a @ a - b @ b)
    q = q * np.exp(-1j * th)
    if np.linalg.norm(q.real) < np.linalg.norm(q.imag):
        q = q * 1j
    u = q.real / np.linalg.norm(q.real)
    T0 = 2 * np.pi / omega
    Y_h = np.concatenate([x_h / w[:n], [T0 / w[n], p_h / w[n + 1]]])
    t0 = np.concatenate([u, [0.0, 0.0]])
    return Y_h, t0, omega


def continue_cycles(model, start, p_span, *, options: ContinuationOptions | None = None, amplitude0=None,
                    max_period=None, jacobian=None, method="DOP853", rtol=1e-10, atol=1e-12, steps=2000,
                    samples=200, state_names=None, scale=None, parameter_name=None, monodromy="variational",
                    corners="auto") -> CycleBranch:
    """Continue a branch of periodic orbits in ``p``, from a Hopf point or from a known cycle.

    Parameters
    ----------
    model : ContinuationModel or callable
        The system (a model: its ``rhs``, ``state_names`` and ``scale`` are used) or
        ``f(x, p) -> dx/dt``.
    start : SpecialPoint or Cycle
        A Hopf point (``kind == "hopf"``, from
        :func:`~pyjsb_highalpha.analysis.continuation.continue_equilibria`) or a
        :class:`Cycle` (from :func:`find_cycle`).
    p_span : (float, float)
        ``(p_min, p_max)``: the branch stops when it reaches either end.
    options : ContinuationOptions, optional
        Step controls (defaults for cycles: step 0.05, ``min_step = 1e-6 step``,
        ``max_step = max(0.2, step)``, max_points 200, tol 1e-8, max_newton 10, central
        differences in the variational equations, all of :data:`CYCLE_KINDS`; ``direction``
        only when starting from a :class:`Cycle`).
    amplitude0 : float, optional
        Size of the first cycle from a Hopf point along the critical eigenvector,
        in scaled state units (default 0.02, i.e. 2 % of the state scales).
    max_period : float, optional
        Stop when the period exceeds this (approach to a homoclinic orbit; status
        ``"max_period"``); default 50 times the first period.
    jacobian : callable, optional
        ``jacobian(x, p)``: ``df/dx`` or ``[df/dx | df/dp]``.
    method, rtol, atol, steps : optional
        Integration of the orbits, as for :func:`find_cycle`.
    samples : int
        Samples per orbit for the amplitudes.
    state_names : sequence of str, optional
        Names of the states; default the model's, else ``x0, x1, ...``.
    scale : array_like, optional
        Typical magnitude of each state; default the model's, else ``max(|x|, 1)`` at the start.
    parameter_name : str, optional
        Name of the parameter column; default the model's parameter, else ``"p"``; a name
        that is another column of the table is refused
        (:func:`~pyjsb_highalpha.analysis.equilibria.parameter_label`).
    monodromy : {"variational", "fd", "magnus"}
        ``"variational"`` (default): full Newton on the variational equations at every
        iteration.  ``"fd"``: the monodromy and ``d phi / d p`` by forward differences of
        the flow map (``n + 1`` integrations of ``f`` alone, at every computed point), a
        Broyden corrector from the last point's Jacobian in between (one integration per
        iteration).  ``"magnus"`` (``method="rk4"``): the monodromy and ``d phi / d p`` from
        the variational equations along the landed orbit (fourth-order Magnus at the Gauss
        points of each sub-step, ``2 (n + 2)`` calls of ``f`` per sub-step) at every
        computed point, the same Broyden corrector: with ``corners`` the method for an
        expensive, table-driven ``f`` (f16ha: 50 points in about 100 s of CPU, 5,100 calls
        of ``f`` per point, instead of 376 s and 18,000 before; :data:`BRANCH_MONODROMY`).  With ``"fd"`` and ``"magnus"`` a fold
        of cycles is located as the extremum of ``p`` along the branch (Brent's method,
        a corrector per evaluation, no monodromy), the located cycle alone getting its own.
    corners : {"auto", None} or (callable, sequence of array_like)
        Table corners the fixed-step ``"rk4"`` lands on (flow-map paths), as for
        :func:`find_cycle`.

    Returns
    -------
    CycleBranch
        Why it stopped in ``status``/``message``; no first cycle near the Hopf point gives a
        branch without points and status ``"newton_failed"``.

    Raises
    ------
    InputError
        Bad arguments (a span, options, a start that is neither a Hopf point nor a converged
        :class:`Cycle` of ``f``).
    """
    from pyjsb_highalpha.analysis.continuation import SpecialPoint

    sys = _system(model, "continue_cycles", state_names=state_names, scale=scale, parameter_name=parameter_name)
    f = sys.f
    try:
        lo, hi = (float(v) for v in p_span)
    except (TypeError, ValueError):
        raise InputError(f"p_span must be (p_min, p_max), got {p_span!r}") from None
    if not (np.isfinite(lo) and np.isfinite(hi) and lo < hi):
        raise InputError(f"p_span must be finite with p_min < p_max, got {p_span!r}")
    opts = _filled(options, "continue_cycles", step=0.05, max_points=200, tol=1e-8, max_newton=10,
                   min_step_rel=1e-6, max_step_floor=0.2, scheme="central", detect=CYCLE_KINDS, known=CYCLE_KINDS)
    step, min_step, max_step, max_points = opts.step, opts.min_step, opts.max_step, opts.max_points
    detect, locate, progress = opts.detect, opts.locate, opts.progress
    if isinstance(start, SpecialPoint):
        if start.kind != "hopf":
            raise InputError(f"continue_cycles starts from a Hopf point or a Cycle, not a {start.kind!r} point")
        x_start, p_start = np.asarray(start.x, float), float(start.p)
        T_start = 2 * np.pi / start.omega if start.omega else 1.0
    elif isinstance(start, Cycle):
        if not start.success:
            raise InputError(f"continue_cycles: the start Cycle did not converge ({start.message})")
        x_start, p_start, T_start = np.asarray(start.x0, float), float(start.p), float(start.period)
    else:
        raise InputError("continue_cycles: start must be a SpecialPoint of kind 'hopf' or a Cycle")
    if not (lo <= p_start <= hi):
        raise InputError(f"the start p = {p_start:g} is outside p_span = ({lo:g}, {hi:g})")
    n = x_start.size
    names = state_labels(n, sys.state_names)
    parameter_name = parameter_label(f, sys.parameter_name, _cycle_columns(names))
    sx = np.maximum(np.abs(x_start), 1.0) if sys.scale is None else \
        np.broadcast_to(np.asarray(sys.scale, float), (n,))
    w = np.concatenate([sx, [T_start, (hi - lo) if opts.p_scale is None else opts.p_scale]])
    if not opts.min_step <= opts.step <= opts.max_step:
        raise InputError(f"continue_cycles: need 0 < min_step <= step <= max_step, got {min_step}, {step}, "
                         f"{max_step}")
    max_period = 50.0 * T_start if max_period is None else float(max_period)
    if monodromy not in BRANCH_MONODROMY:
        raise InputError(f"continue_cycles: unknown monodromy {monodromy!r} (use one of {', '.join(BRANCH_MONODROMY)})")
    if monodromy == "magnus" and method != "rk4":
        raise InputError(f"continue_cycles: monodromy='magnus' integrates along the fixed-step orbit: method must "
                         f"be 'rk4', got {method!r}")
    fl = _Flow(f, n, jacobian, method, rtol, atol, steps, p_scale=w[-1], scale=sx, scheme=opts.scheme,
               corners=_resolve_corners(corners, sys, method) if monodromy != "variational" else None)
    eng = {"fd": _CEngineFD, "magnus": _CEngineMagnus, "variational": _CEngine}[monodromy](
        fl, n, w, opts.tol, opts.max_newton, int(samples))

    def branch(pts, sps, status, message):
        cyc = [pt.cyc for pt in pts]
        m = len(cyc)
        return CycleBranch(p=np.clip(np.array([c.p for c in cyc], float), lo, hi),
                           period=np.array([c.period for c in cyc], float),
                           amplitude=np.array([c.amplitude for c in cyc], float).reshape(m, n),
                           floquet=np.array([c.floquet for c in cyc], dtype=complex).reshape(m, n),
                           stable=np.array([c.stable for c in cyc], dtype=bool), special_points=sps, status=status,
                           message=message, x0=np.array([c.x0 for c in cyc], float).reshape(m, n),
                           x_min=np.array([c.x_min for c in cyc], float).reshape(m, n),
                           x_max=np.array([c.x_max for c in cyc], float).reshape(m, n), state_names=names,
                           parameter_name=parameter_name, n_f_calls=fl.calls)

    # ---- first point
    try:
        first = None
        if isinstance(start, SpecialPoint):
            Y_h, t0, omega = _hopf_start(fl, start, None, w, jacobian)
            eps = 0.02 if amplitude0 is None else float(amplitude0)
            why = ""
            for _ in range(6):
                Yp = Y_h + eps * t0
                ref = Yp[:n] * w[:n]
                fref = fl.fy(ref, p_start)
                try:
                    Y, D, M, _ = eng.correct(Yp, t0, ref, fref, max_it=3 * eng.max_newton)
                    first = eng.point(Y, D, None)
                    # orient: moving away from the Hopf point (growing amplitude)
                    if first.t[:n] @ t0[:n] < 0:
                        first.t = -first.t
                    break
                except (FloatingPointError, np.linalg.LinAlgError) as exc:
                    why = str(exc)
                    eps *= 0.5
            if first is None:
                if fl.guard.failure is not None:
                    return branch([], [], "f_failed",
                                  f"at the first cycle, {fl.guard.failure.status(parameter_name)}")
                return branch([], [], "newton_failed",
                              f"no cycle found near the Hopf point at p = {p_start:g} ({why})")
        else:
            Y0 = np.concatenate([x_start, [T_start, p_start]]) / w
            G, D, M = eng.system(Y0, x_start, fl.fy(x_start, p_start))
            if np.max(np.abs(G)) > 1e-6 * (1 + np.max(np.abs(x_start))):
                raise InputError("continue_cycles: the given Cycle is not a periodic orbit of f at its p")
            first = eng.point(Y0, D, None, direction=float(opts.direction))
    except EvaluationError as exc:                        # an analytic jacobian raising
        return branch([], [], "f_failed", f"at the first cycle, {exc.status(parameter_name)}")

    pts = [first]
    sps = []
    h = step
    status, message = "max_points", ""
    fails = 0
    why = ""
    last_failure = None
    if progress is not None:
        progress(1, eng.unpack(first.Y)[2])
    zlo, zhi = lo / w[-1], hi / w[-1]           # the ends of p_span, scaled
    e_p = np.zeros(n + 2)
    e_p[-1] = 1.0
    try:
        while len(pts) < max_points:
            pk = pts[-1]
            _, Tk, pk_p = eng.unpack(pk.Y)
            if (pk.Y[-1] >= zhi and pk.t[-1] > 0) or (pk.Y[-1] <= zlo and pk.t[-1] < 0):
                status, message = "completed", "reached p_max" if pk.Y[-1] >= zhi else "reached p_min"
                break
            if Tk > max_period:
                status, message = "max_period", f"period above max_period at p={pk_p:.10g} (T = {Tk:.6g})"
                break
            fl.guard.clear()
            try:
                Y, D, M, its = eng.correct(pk.Y + h * pk.t, pk.t, pk.ref, pk.fref)
                if Y[-1] > zhi or Y[-1] < zlo:
                    # crossing the end of p_span: land exactly on it, Newton at fixed p from the secant
                    # point (a shortened arclength step would only approach the end, ever more slowly)
                    zend = zhi if Y[-1] > zhi else zlo
                    Ye = pk.Y + (zend - pk.Y[-1]) / (Y[-1] - pk.Y[-1]) * (Y - pk.Y)
                    Ye[-1] = zend
                    Y, D, M, its = eng.correct(Ye, e_p, pk.ref, pk.fref, max_it=2 * eng.max_newton)
                    Y[-1] = zend
                new = eng.point(Y, D, pk.t)
                if float(new.t @ pk.t) < 0.5:
                    raise FloatingPointError("tangent turned")
            except (FloatingPointError, np.linalg.LinAlgError) as exc:
                why = str(exc)
                last_failure = fl.guard.failure
                fails += 1
                h *= 0.5
                if h < min_step:
                    if last_failure is not None:                # f raised there (out of its range)
                        status, message = "f_failed", last_failure.status(parameter_name)
                    else:
                        status, message = "step_too_small", f"step below min_step at p={pk_p:.10g} ({why})"
                    break
                continue
            fails = 0
            hk = float(pk.t @ (new.Y - pk.Y))
            index = len(pts) - 1
            found = []
            if "fold_cycle" in detect and np.sign(new.t[-1]) != np.sign(pk.t[-1]) and pk.t[-1] != 0:
                found.append("fold_cycle")
            if "period_doubling" in detect and np.sign(_pd_test(new.mu)) != np.sign(_pd_test(pk.mu)):
                found.append("period_doubling")
            if "torus" in detect and abs(_torus_count(new.mu) - _torus_count(pk.mu)) == 2:
                found.append("torus")
            new_sps = []
            for kind in found:
                sp = _locate_cycle(eng, kind, pk, new, hk, index) if (locate and kind != "torus") else None
                if sp is None:
                    near = new if kind == "fold_cycle" and abs(new.t[-1]) < abs(pk.t[-1]) else pk
                    sp = _cycle_special(eng, kind, near, index, note="not located (nearest computed point)")
                new_sps.append(sp)
            sps.extend(new_sps)
            pts.append(new)
            if progress is not None:
                progress(len(pts), eng.unpack(new.Y)[2])
            if its <= 3:
                h = min(1.5 * h, max_step)
            elif its >= eng.max_newton - 1:
                h = max(0.7 * h, min_step)
    except EvaluationError as exc:                         # an analytic jacobian (or progress) raising
        status, message = "f_failed", exc.status(parameter_name)
    if status == "max_points":
        message = f"max_points = {max_points} reached at p={eng.unpack(pts[-1].Y)[2]:.10g}"
    return branch(pts, sps, status, message)
