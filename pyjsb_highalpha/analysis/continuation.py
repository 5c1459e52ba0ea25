"""Pseudo-arclength continuation of equilibria of ``dx/dt = f(x, p)`` in one parameter.

Generic numerics (no JSBSim); the method is described in ``docs/continuation.md``.

Unknowns and scaling
    The branch is a curve ``y(s) = (x, p)`` in R^(n+1) with ``F(y) = f(x, p) = 0``.
    Internally every coordinate is divided by a scale (``scale`` per state,
    default ``max(|x0_i|, 1)``; ``p_scale`` for the parameter, default the width
    of ``p_span``), so that the arclength ``s`` and every step are
    dimensionless.

One step (Keller's pseudo-arclength method)
    At a converged point ``y_k`` with ``A_k = [f_x | f_p]`` (finite differences,
    ``n + 1`` calls of ``f`` with the default forward scheme) the unit tangent
    ``t_k`` solves ``[A_k; t_(k-1)^T] t = e_(n+1)`` (normalised: oriented as the
    previous one).  Predictor ``y = y_k + h t_k``; corrector: chord Newton on
    ``F(y) = 0``, ``t_k . (y - y_pred) = 0`` with the bordered matrix
    ``[A_k; t_k^T]`` factorised once (one call of ``f`` per iteration).
    The corrector stops when the scaled Newton step, or its linear-convergence
    error estimate ``|dz| rho / (1 - rho)``, is below ``tol (1 + |z|)``.
    Adaptive step: ``h`` grows by 1.5 after a corrector converging in at most
    ``max_newton // 2 + 1`` iterations, shrinks by 0.7 after ``max_newton - 1``
    or more, halves after a failure (no
    convergence in ``max_newton`` iterations, divergence, non-finite ``f``,
    a turn of the tangent by more than 60 degrees); the branch stops when
    ``h < min_step``.  Cost per point: ``n + 1`` calls for the Jacobian (whose
    eigenvalues give the stability) plus the corrector iterations, typically
    3 or 4 (:attr:`EquilibriumBranch.n_f_calls`).

Test functions (between consecutive points)
    fold: the parameter component of the tangent changes sign;
    branch point: ``det [A; t^T]`` changes sign (it does not at a fold);
    Hopf: the number of unstable *complex* eigenvalues changes by two while
    the number of unstable *real* ones does not (so a neutral saddle, a real
    pair ``+-mu``, where the bialternate product vanishes, is not reported).
    Each is located by the Illinois (safeguarded regula falsi) method on the
    continuous test function (``t_p``, the determinant, or the real part of the
    crossing eigenvalue tracked by continuity) along the arclength, each
    evaluation a corrected point with a central-difference Jacobian, to
    ``|delta s| < 1e-11`` (about 1e-10 in p or better).

Corners of piecewise-linear tables
    A fold of a model built on linearly interpolated tables usually sits *on*
    a break-point: there the Jacobian jumps and the branch has a corner.  The
    located test function then does not go to zero but jumps (both one-sided
    values stay of the order of the values at the bracketing points): the
    special point is reported with ``note="at a table corner (...)"``.  When
    the branch turns back by 90 degrees or more at a corner, no point of the
    predictor's hyperplane lies on the returning branch: after three failed
    steps the tangent is recomputed from the Jacobian beyond the corner,
    oriented to keep the sign of ``det [A; t^T]``, and the step retried from
    the last point (the corner point itself is the crossing of the two
    straight pieces).

Examples
--------
>>> import numpy as np
>>> br = continue_equilibria(lambda x, p: np.array([p - x[0] ** 2]), [1.0], 1.0, (-1.0, 2.0),
...                          options=ContinuationOptions(direction=-1))
>>> [(sp.kind, abs(round(sp.p, 9))) for sp in br.special_points]
[('fold', 0.0)]
>>> br.status, br.message
('completed', 'reached p_max')
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
from scipy.linalg import lu_factor, lu_solve

from pyjsb_highalpha.analysis.continuation_options import (ContinuationOptions, _filled, _Guarded, _Outcome, _rows,
                                                           _system)
from pyjsb_highalpha.analysis.equilibria import classify, parameter_label, state_labels
from pyjsb_highalpha.analysis.finite_differences import jacobian as fd_jacobian
from pyjsb_highalpha.analysis.finite_differences import REL_CENTRAL, EvaluationError, evaluate_rhs, parameter_derivative
from pyjsb_highalpha.core.errors import InputError
from pyjsb_highalpha.core.results import TableResult

__all__ = ["SpecialPoint", "EquilibriumBranch", "continue_equilibria", "switch_branch", "DETECTABLE"]

#: special points continue_equilibria can detect
DETECTABLE = ("fold", "hopf", "branch")
#: the columns of a branch table besides the parameter and the states
_BRANCH_COLUMNS = ("stable", "n_unstable", "max_real_eigenvalue")
_COS_MAX_TURN = 0.5          # reject a step that turns the tangent by more than 60 deg
_LOCATE_XTOL = 1e-11         # arclength tolerance of the location (scaled units)


@dataclass
class SpecialPoint:
    """A fold, Hopf or branch point located on an equilibrium branch.

    Attributes
    ----------
    kind : str
        ``"fold"``, ``"hopf"`` or ``"branch"``.
    p : float
        Parameter value at the point.
    x : numpy.ndarray
        State at the point, (n,).
    index : int
        Index of the branch point just before it.
    omega : float or None
        Hopf points: angular frequency of the critical pair, rad per unit time
        (the cycle's period at birth is ``2 pi / omega``); else None.
    eigenvalues : numpy.ndarray
        Eigenvalues of ``df/dx`` at the point (complex, by decreasing real part).
    note : str
        Extra information, e.g. ``"at a table corner (...)"``.
    tangent : numpy.ndarray
        Unit tangent of the branch at the point in unscaled ``(x, p)``, (n + 1,).
    test_value : float
        Value of the test function at the located point (0 for a smooth zero).
    """

    kind: str
    p: float
    x: np.ndarray
    index: int
    omega: float | None = None
    eigenvalues: np.ndarray = field(default_factory=lambda: np.zeros(0, complex))
    note: str = ""
    tangent: np.ndarray = field(default_factory=lambda: np.zeros(0))
    test_value: float = 0.0

    @classmethod
    def from_row(cls, row) -> "SpecialPoint":
        """The point back from its row in :func:`~pyjsb_highalpha.analysis.branches.branch_tables`.

        Parameters
        ----------
        row : mapping
            A ``special_points`` entry of a branch table: ``kind``, ``param``, ``x``, ``omega_hopf``
            (rad per unit time; NaN for a point that is not a Hopf point), ``note``.

        Returns
        -------
        SpecialPoint
            With ``index`` 0 (the row does not keep the branch position), e.g. the start of
            :func:`~pyjsb_highalpha.analysis.cycles.continue_cycles` from a Hopf point.
        """
        w = float(row.get("omega_hopf", math.nan))
        return cls(kind=str(row["kind"]), p=float(row["param"]), x=np.asarray(row["x"], float), index=0,
                   omega=w if math.isfinite(w) else None, note=str(row.get("note", "")))

    def __repr__(self):
        om = f", omega={self.omega:.6g}" if self.omega is not None else ""
        note = f", note={self.note!r}" if self.note else ""
        return f"SpecialPoint({self.kind!r}, p={self.p:.10g}{om}, index={self.index}{note})"


@dataclass
class EquilibriumBranch(_Outcome, TableResult):
    """A branch of equilibria computed by :func:`continue_equilibria`.

    Attributes
    ----------
    p : numpy.ndarray
        Parameter at each point, (n_points,).
    x : numpy.ndarray
        States, (n_points, n).
    eigenvalues : numpy.ndarray
        Eigenvalues of ``df/dx`` per point, (n_points, n) complex, by decreasing
        real part, 1/time.
    stable : numpy.ndarray
        Asymptotically stable, bool (n_points,).
    n_unstable : numpy.ndarray
        Eigenvalues with positive real part, int (n_points,).
    special_points : list of SpecialPoint
        Folds, Hopf and branch points, in the order met.
    state_names : list of str
        Names of the states.
    parameter_name : str
        Name of the parameter (first column of the table; never a state's name).
    status : str
        Why the continuation stopped, one of
        :data:`~pyjsb_highalpha.analysis.continuation_options.STATUSES`: ``"completed"``
        (an end of ``p_span`` reached), ``"max_points"``, ``"left_bounds"``, ``"step_too_small"``,
        ``"f_failed"``, ``"non_finite"``, ``"singular_jacobian"``, ``"newton_failed"`` (the start
        did not converge: no point).
    message : str
        What happened, where: ``"reached p_max"``, ``"left bounds at p=... (state 0 = ...)"``,
        ``"f failed at p=...: StateRangeError: ..."``, ...
    success : bool
        ``status`` is a limit the caller set (``"completed"``, ``"max_points"``, ``"left_bounds"``).
    tangents : numpy.ndarray
        Unit tangents in unscaled ``(x, p)``, (n_points, n + 1).
    residual : numpy.ndarray
        ``max |f|`` at each point, unit of f.
    n_f_calls : int
        Calls of ``f`` made (including the location of the special points).
    scale : numpy.ndarray
        Scales of ``(x, p)`` used, (n + 1,).
    """

    p: np.ndarray
    x: np.ndarray
    eigenvalues: np.ndarray
    stable: np.ndarray
    n_unstable: np.ndarray
    special_points: list = field(default_factory=list)
    state_names: list = field(default_factory=list)
    parameter_name: str = "p"
    status: str = ""
    message: str = ""
    tangents: np.ndarray = field(default_factory=lambda: np.zeros((0, 0)))
    residual: np.ndarray = field(default_factory=lambda: np.zeros(0))
    n_f_calls: int = 0
    scale: np.ndarray = field(default_factory=lambda: np.zeros(0))

    def __len__(self):
        return len(self.p)

    def as_dict(self) -> dict[str, np.ndarray]:
        """Columns: the parameter (by :attr:`parameter_name`), the states by name, ``stable``,
        ``n_unstable``, ``max_real_eigenvalue`` (1/time).

        Returns
        -------
        dict of str to numpy.ndarray
        """
        out = {parameter_label(None, self.parameter_name, [*self.state_names, *_BRANCH_COLUMNS]):
               np.asarray(self.p, float)}
        X = _rows(self.x, len(self.p), len(self.state_names))
        for i, name in enumerate(self.state_names):
            out[name] = X[:, i]
        out["stable"] = np.asarray(self.stable, bool)
        out["n_unstable"] = np.asarray(self.n_unstable, int)
        ev = np.asarray(self.eigenvalues)
        out["max_real_eigenvalue"] = ev.real.max(axis=1) if ev.size else np.zeros(len(self.p))
        return out

    def stable_segments(self) -> list[tuple[int, int, bool]]:
        """Runs of consecutive points of equal stability.

        Returns
        -------
        list of (int, int, bool)
            ``(start, stop, stable)`` with ``stop`` exclusive; a diagram draws
            ``p[start:stop+1]`` (sharing the point at the change) solid when
            ``stable`` and dashed otherwise.
        """
        st = np.asarray(self.stable, bool)
        if st.size == 0:
            return []
        out, start = [], 0
        for i in range(1, st.size):
            if st[i] != st[start]:
                out.append((start, i, bool(st[start])))
                start = i
        out.append((start, st.size, bool(st[start])))
        return out

    def plot(self, out=None, *, quantities=None, cycles=None, **kw):
        """Draw the branch against its parameter (stable solid, unstable dashed, special points marked).

        Delegates to :func:`pyjsb_highalpha.io.plots.bifurcation.plot_branches`.

        Parameters
        ----------
        out : str or pathlib.Path, optional
            Image file to write.
        quantities : sequence of str, optional
            States to draw, one panel each (default all of :attr:`state_names`).
        cycles : CycleBranch or sequence of CycleBranch, optional
            Periodic-orbit branches drawn as the envelopes of their extremes.
        **kw
            Passed on to ``plot_branches`` (``title``, ``labels``, ``width_in``, ...);
            ``xlabel`` defaults to :attr:`parameter_name`.

        Returns
        -------
        matplotlib.figure.Figure
            Axis ``k`` shows quantity ``k``: one line per stability run, then the
            special-point markers.
        """
        from pyjsb_highalpha.io.plots.bifurcation import plot_branches

        quantities = list(self.state_names if quantities is None else quantities)
        key = "param"
        if cycles is not None and not isinstance(cycles, (list, tuple)):
            cycles = [cycles]
        cyc = [c._plot_mapping(key) for c in cycles] if cycles else None
        kw.setdefault("xlabel", self.parameter_name)
        return plot_branches([self._plot_mapping(key)], out, quantities=quantities, cycles=cyc, param=key, **kw)

    def _plot_mapping(self, key="param"):
        """The mapping plot_branches reads: parameter, states, stable, special points."""
        X = _rows(self.x, len(self.p), len(self.state_names))
        m = {key: np.asarray(self.p, float), "stable": np.asarray(self.stable, bool)}
        for i, name in enumerate(self.state_names):
            m[name] = X[:, i]
        m["special_points"] = [dict({"kind": sp.kind, key: float(sp.p)},
                                    **{name: float(sp.x[i]) for i, name in enumerate(self.state_names)})
                               for sp in self.special_points]
        return m

    def points_of(self, kind) -> list:
        """The special points of one kind.

        Parameters
        ----------
        kind : str
            ``"fold"``, ``"hopf"`` or ``"branch"``.

        Returns
        -------
        list of SpecialPoint
        """
        return [sp for sp in self.special_points if sp.kind == kind]


# --------------------------------------------------------------------- engine
class _Engine:
    """Evaluations of F in scaled coordinates z = y / w, with a call counter.

    ``f`` is guarded (:class:`~pyjsb_highalpha.analysis.continuation_options._Guarded`): where it raises a
    ``ValueError``/``HighAlphaError`` it is NaN, a rejected trial point, and ``failure`` keeps the error."""

    def __init__(self, f, n, w, jac, scheme, tol, max_newton):
        self.guard = _Guarded(f, n)
        self.f, self.n, self.w, self.jac = self.guard.call, n, w, jac
        self.scheme, self.tol, self.max_newton = scheme, tol, max_newton
        self.calls = 0

    @property
    def failure(self):
        """The last :class:`EvaluationError` of ``f`` since :meth:`clear`, or None."""
        return self.guard.failure

    def clear(self):
        """Forget the last failure of ``f``."""
        self.guard.failure = None

    def F(self, z):
        y = z * self.w
        self.calls += 1
        v = evaluate_rhs(self.f, y[:-1], float(y[-1]))
        if v.size != self.n:
            raise InputError(f"f returned {v.size} values for a state of {self.n}")
        return v

    def _fy(self, x, p):
        self.calls += 1
        return evaluate_rhs(self.f, x, p)

    def A(self, z, f0=None, scheme=None):
        """(A_z (n, n+1), J_x unscaled (n, n), f0)."""
        scheme = scheme or self.scheme
        rel = None
        if scheme == "sharp":              # one-sided with a tiny step: straddles a corner only within 1e-9
            scheme, rel = "forward", 1e-9
        y = z * self.w
        x, p = y[:-1], float(y[-1])
        if scheme == "forward" and f0 is None:
            f0 = self._fy(x, p)
        if self.jac is not None:
            Jfull = evaluate_rhs(self.jac, x, p).reshape(self.n, -1)
            if Jfull.shape == (self.n, self.n + 1):
                Jx, Jp = Jfull[:, :-1], Jfull[:, -1]
            else:
                Jx = Jfull.reshape(self.n, self.n)
                Jp = parameter_derivative(self._fy, x, p, scheme="forward" if f0 is not None else "central",
                                          f0=f0, scale=self.w[-1])
        else:
            Jx = fd_jacobian(self._fy, x, p, scheme=scheme, f0=f0, scale=self.w[:-1], rel=rel)
            Jp = parameter_derivative(self._fy, x, p, scheme="forward" if scheme == "forward" else "central",
                                      f0=f0, scale=self.w[-1], rel=rel)
        if f0 is None:
            f0 = self._fy(x, p)
        A = np.hstack([Jx * self.w[:-1], (Jp * self.w[-1])[:, None]])
        return A, Jx, f0

    def correct(self, z_pred, t, lu, *, max_it=None, full=False):
        """Chord (or full) Newton on F(z) = 0, t.(z - z_pred) = 0. Returns (z, iterations, reason)."""
        z = z_pred.copy()
        prev = np.inf
        max_it = max_it or self.max_newton
        for it in range(1, max_it + 1):
            Fz = self.F(z)
            if not np.all(np.isfinite(Fz)):
                return None, it, "non-finite f"
            if full:
                A, _, _ = self.A(z, f0=Fz)
                M = np.vstack([A, t])
                try:
                    dz = np.linalg.solve(M, np.append(Fz, t @ (z - z_pred)))
                except np.linalg.LinAlgError:
                    return None, it, "singular Jacobian"
            else:
                dz = lu_solve(lu, np.append(Fz, t @ (z - z_pred)))
            z = z - dz
            nd = float(np.max(np.abs(dz)))
            if not np.isfinite(nd):
                return None, it, "non-finite f"
            lim = self.tol * (1.0 + float(np.max(np.abs(z))))
            rho = nd / prev if it > 1 else 0.0
            if nd <= lim or (0.0 < rho < 0.5 and nd * rho / (1.0 - rho) <= lim):
                return z, it, ""
            if it > 1 and rho > 0.9:
                return None, it, "diverging corrector"
            prev = nd
        return None, max_it, "no convergence"


@dataclass
class _Pt:
    z: np.ndarray
    A: np.ndarray
    Jx: np.ndarray
    f0: np.ndarray
    t: np.ndarray
    lu: tuple
    det: float
    eig: np.ndarray
    n_u: int
    n_c: int


def _tangent(A, t_prev=None, direction=1.0):
    n1 = A.shape[1]
    if t_prev is None:
        _, _, Vt = np.linalg.svd(A)
        t = Vt[-1]
        if t[-1] * direction < 0 or (t[-1] == 0 and t[0] < 0):
            t = -t
        return t / np.linalg.norm(t)
    M = np.vstack([A, t_prev])
    e = np.zeros(n1)
    e[-1] = 1.0
    t = np.linalg.solve(M, e)
    if not np.all(np.isfinite(t)):
        raise np.linalg.LinAlgError("tangent")
    return t / np.linalg.norm(t)


def _counts(eig, tol=1e-9):
    thr = tol * (1.0 + float(np.max(np.abs(eig)))) if eig.size else 0.0
    unstable = eig.real > thr
    cplx = np.abs(eig.imag) > thr
    return int(unstable.sum()), int((unstable & cplx).sum())


def _make_point(eng, z, f0=None, t_prev=None, direction=1.0, scheme=None, allow_singular=False):
    A, Jx, f0 = eng.A(z, f0=f0, scheme=scheme)
    if not (np.all(np.isfinite(A)) and np.all(np.isfinite(f0))):
        raise FloatingPointError("non-finite f")
    try:
        t = _tangent(A, t_prev, direction)
        M = np.vstack([A, t])
        sign, logdet = np.linalg.slogdet(M)
        if sign == 0 or not np.isfinite(logdet):
            raise np.linalg.LinAlgError("singular Jacobian")
        lu = lu_factor(M)
    except np.linalg.LinAlgError:
        if not allow_singular or t_prev is None:
            raise
        # exactly on a singular point (a located branch point): keep the previous tangent, det = 0
        t, sign, logdet, lu = t_prev.copy(), 0.0, 0.0, None
    eig = np.linalg.eigvals(Jx)
    eig = eig[np.argsort(-eig.real, kind="stable")]
    n_u, n_c = _counts(eig)
    return _Pt(z=z, A=A, Jx=Jx, f0=f0, t=t, lu=lu, det=float(sign * np.exp(logdet)), eig=eig, n_u=n_u, n_c=n_c)


def _illinois(g, a, ga, b, gb, xtol=_LOCATE_XTOL, maxit=80):
    """Root of g in [a, b] (ga gb < 0). Returns (s, g(s), (a, ga_true), (b, gb_true)) or None."""
    fa, fb = ga, gb            # modified values used by the secant
    ta, tb = ga, gb            # true values at the ends
    width = abs(b - a)
    stall = 0
    for _ in range(maxit):
        if abs(b - a) <= xtol:
            break
        if stall >= 2:
            c = 0.5 * (a + b)
            stall = 0
        else:
            c = b - fb * (b - a) / (fb - fa) if fb != fa else 0.5 * (a + b)
            lo, hi = min(a, b), max(a, b)
            if not (lo < c < hi):
                c = 0.5 * (a + b)
        gc = g(c)
        if gc is None:
            return None
        if gc == 0.0:
            return c, 0.0, (c, 0.0), (c, 0.0)
        if np.sign(gc) == np.sign(fb):
            fa *= 0.5
        else:
            a, fa, ta = b, fb, tb
        b, fb, tb = c, gc, gc
        if abs(b - a) > 0.5 * width:
            stall += 1
        else:
            stall = 0
            width = abs(b - a)
    s, gs = (a, ta) if abs(ta) < abs(tb) else (b, tb)
    return s, gs, (a, ta), (b, tb)


class _Locator:
    """Points between two branch points k and k+1, parametrised by the arclength s from k."""

    def __init__(self, eng, pk, ds, scheme="central"):
        self.eng, self.pk, self.ds = eng, pk, ds
        self.scheme = scheme
        self.cache = {}

    def point(self, s):
        if s in self.cache:
            return self.cache[s]
        eng, pk = self.eng, self.pk
        zp = pk.z + s * pk.t
        z, _, why = eng.correct(zp, pk.t, pk.lu, max_it=4 * eng.max_newton)
        if z is None:
            z, _, why = eng.correct(zp, pk.t, None, max_it=2 * eng.max_newton, full=True)
        if z is None:
            self.cache[s] = None
            return None
        try:
            pt = _make_point(eng, z, t_prev=pk.t, scheme=self.scheme, allow_singular=True)
        except (np.linalg.LinAlgError, FloatingPointError):
            pt = None
        self.cache[s] = pt
        return pt


def _to_special(eng, kind, pt, index, note="", test_value=0.0, omega=None):
    w = eng.w
    y = pt.z * w
    ty = pt.t * w
    ty = ty / np.linalg.norm(ty)
    return SpecialPoint(kind=kind, p=float(y[-1]), x=y[:-1].copy(), index=index, omega=omega,
                        eigenvalues=pt.eig.copy(), note=note, tangent=ty, test_value=float(test_value))


def _upper(eig, tol=1e-9):
    thr = tol * (1.0 + float(np.max(np.abs(eig))))
    return eig[eig.imag > thr]


def _kink_at(eng, z, floor=1e-8, rel_dev=0.05):
    """True when a corner (a jump of a derivative) lies within the central-difference step of z.

    For a smooth f the difference of the one-sided slopes ``D(h) = f'(+h) - f'(-h)`` is ``h f'' + O(h^3)``:
    linear in h.  A jump of the slope at a distance d < h from z breaks that linearity; it is detected by
    comparing D at h, h/2 and h/4 (h the step of the location's central differences), column by column
    (states and the parameter).
    """
    y = z * eng.w
    x, p = y[:-1], float(y[-1])
    n = eng.n
    f0 = eng._fy(x, p)
    for j in range(n + 1):
        base = p if j == n else x[j]
        h = REL_CENTRAL * max(abs(base), eng.w[j])
        D = []
        for hh in (h, h / 2, h / 4):
            if j == n:
                fp, fm = eng._fy(x, p + hh), eng._fy(x, p - hh)
            else:
                e = np.zeros(n)
                e[j] = hh
                fp, fm = eng._fy(x + e, p), eng._fy(x - e, p)
            D.append(((fp - f0) - (f0 - fm)) / hh)
        D1, D2, D4 = D
        slope = np.abs((fp - fm) / (2 * hh))
        lim = floor * (1.0 + slope)
        dev = np.maximum(np.abs(D1 - 2 * D2), np.abs(D2 - 2 * D4))
        if np.any((np.abs(D1) > lim) & (dev > rel_dev * np.abs(D1) + lim)):
            return True
    return False


def _test_function(kind, loc, pk, pk1, ds):
    """(g, g(0), g(ds)) for the location of ``kind`` between pk and pk1, or None."""
    if kind == "fold":
        def g(s):
            pt = loc.point(s)
            return None if pt is None else float(pt.t[-1])
        return g, float(pk.t[-1]), float(pk1.t[-1])
    if kind == "branch":
        def g(s):
            pt = loc.point(s)
            return None if pt is None else pt.det
        return g, pk.det, pk1.det
    # Hopf: the crossing pair, on the unstable side the complex eigenvalue with Re > 0 nearest the axis,
    # tracked by continuity (nearest upper-half-plane eigenvalue to the interpolated one)
    up0, up1 = _upper(pk.eig), _upper(pk1.eig)
    if up0.size == 0 or up1.size == 0:
        return None
    gaining = pk1.n_c > pk.n_c
    unstable_end, other = (up1, up0) if gaining else (up0, up1)
    cand = unstable_end[unstable_end.real > 0]
    if cand.size == 0:
        return None
    lam_u = cand[np.argmin(cand.real)]
    lam_o = other[np.argmin(np.abs(other - lam_u))]
    track = {0.0: lam_o, ds: lam_u} if gaining else {0.0: lam_u, ds: lam_o}

    def g(s):
        pt = loc.point(s)
        if pt is None:
            return None
        up = _upper(pt.eig)
        if up.size == 0:
            return None
        keys = sorted(track)
        i = int(np.searchsorted(keys, s))
        a, b = keys[max(i - 1, 0)], keys[min(i, len(keys) - 1)]
        ref = track[a] if a == b else track[a] + (track[b] - track[a]) * (s - a) / (b - a)
        lam = up[np.argmin(np.abs(up - ref))]
        track[s] = lam
        return float(lam.real)
    return g, float(track[0.0].real), float(track[ds].real)


def _locate(eng, kind, pk, pk1, ds, index):
    """Locate a special point of ``kind`` between pk (s=0) and pk1 (s=ds).

    Illinois on the test function with central-difference Jacobians; when the
    located point sits on a corner (one-sided Jacobians differ) the location is
    repeated with sharp one-sided differences (step 1e-9 relative), which
    straddle the corner only within 1e-9 of it, and the jump of the test
    function is reported in the note.
    """
    note = ""
    for scheme in ("central", "sharp"):
        loc = _Locator(eng, pk, ds, scheme=scheme)
        loc.cache[0.0] = pk
        loc.cache[ds] = pk1
        tf = _test_function(kind, loc, pk, pk1, ds)
        if tf is None:
            return None
        g, g0, g1 = tf
        if not (np.isfinite(g0) and np.isfinite(g1)) or g0 * g1 > 0:
            return None
        res = _illinois(g, 0.0, g0, ds, g1)
        if res is None:
            return None
        s, gs, (a, ga), (b, gb) = res
        pt = loc.point(s)
        if pt is None:
            return None
        big = max(abs(g0), abs(g1))
        jump = abs(a - b) < 1e-7 and min(abs(ga), abs(gb)) > 1e-3 * big
        if scheme == "central" and not jump and not _kink_at(eng, pt.z):
            break
        if scheme == "sharp" or jump:
            note = f"at a table corner (test function jumps from {ga:.3g} to {gb:.3g})" if jump else \
                "at a table corner (one-sided Jacobians differ)"
            if jump:
                break
    omega = None
    if kind == "hopf":
        up = _upper(pt.eig)
        lam = up[np.argmin(np.abs(up.real))] if up.size else complex("nan")
        omega = float(abs(lam.imag))
        if note:
            # near a corner: when a complex pair crosses on the segment of the one-sided Jacobians (the
            # sides taken a little off the corner, sharp differences) the Hopf point is *on* the corner,
            # omega at that crossing; otherwise it is kept as located (the count test between the two
            # branch points found a complex pair crossing; a jump of the tracked eigenvalue may also come
            # from the tracking switching pairs)
            sharp = _Locator(eng, pk, ds, scheme="sharp")
            dlt = max(1e-4 * abs(ds), 10.0 * abs(a - b), 1e-7)
            pa, pb = sharp.point(max(s - dlt, 0.0)), sharp.point(min(s + dlt, ds))
            if pa is not None and pb is not None:
                events = _corner_crossings(pa.Jx, pb.Jx)
                cplx = [e for e in events if e[0] == "complex"]
            else:
                cplx = []
            if cplx:
                _, th, omega, ev = cplx[0]
                pt = _Pt(z=pt.z, A=pt.A, Jx=pt.Jx, f0=pt.f0, t=pt.t, lu=pt.lu, det=pt.det, eig=ev, n_u=pt.n_u,
                         n_c=pt.n_c)
                note = (f"at a table corner (a complex pair jumps across the imaginary axis: {_fmt_eig(pa.eig)} "
                        f"on one side, {_fmt_eig(pb.eig)} on the other; omega at the crossing on the segment "
                        f"of one-sided Jacobians, theta = {th:.4g})")
    return _to_special(eng, kind, pt, index, note=note, test_value=gs, omega=omega)


def _corner_crossings(J0, J1, n_theta=64):
    """Eigenvalue crossings of the imaginary axis on the segment ``J(th) = (1 - th) J0 + th J1``, th in [0, 1].

    At a corner of a piecewise-linear model the Jacobian is set-valued: the two one-sided Jacobians and
    the segment between them (Clarke's generalized Jacobian; a central difference straddling the corner
    returns one of its members).  A bifurcation at the corner is classified by what crosses the
    imaginary axis along this segment: a real eigenvalue through 0 (``det J`` changes sign: a fold when
    the branch turns back) or a complex pair (a Hopf point, with ``omega = |Im lambda|`` at the
    crossing).  Returns a list of ``(kind, theta, omega, eigenvalues)``, kind ``"real"`` or ``"complex"``.
    """
    def counts(th):
        ev = np.linalg.eigvals((1.0 - th) * J0 + th * J1)
        thr = 1e-9 * (1.0 + float(np.max(np.abs(ev))))
        un = ev.real > 0
        return int(np.sum(un & (np.abs(ev.imag) <= thr))), int(np.sum(un & (np.abs(ev.imag) > thr))), ev

    out = []
    ths = np.linspace(0.0, 1.0, n_theta + 1)
    prev = counts(0.0)
    for a, b in zip(ths[:-1], ths[1:]):
        cur = counts(b)
        if cur[:2] != prev[:2]:
            lo, hi, clo = a, b, prev
            for _ in range(45):                      # bisection on th to ~1e-15
                mid = 0.5 * (lo + hi)
                cm = counts(mid)
                if cm[:2] == clo[:2]:
                    lo, clo = mid, cm
                else:
                    hi = mid
            th = 0.5 * (lo + hi)
            ev = np.linalg.eigvals((1.0 - th) * J0 + th * J1)
            ev = ev[np.argsort(-ev.real, kind="stable")]
            lam = ev[np.argmin(np.abs(ev.real))]
            thr = 1e-6 * (1.0 + float(np.max(np.abs(ev))))
            if abs(lam.imag) > thr:
                out.append(("complex", th, float(abs(lam.imag)), ev))
            else:
                out.append(("real", th, None, ev))
        prev = cur
    return out


def _fmt_eig(ev):
    """The eigenvalue nearest the imaginary axis, as text."""
    if ev.size == 0 or not np.all(np.isfinite(ev)):
        return "nan"
    lam = ev[np.argmin(np.abs(ev.real))]
    if abs(lam.imag) > 1e-9 * (1 + abs(lam)):
        return f"{lam.real:.4g} +- {abs(lam.imag):.4g}i"
    return f"{lam.real:.4g}"


def _corner_specials(eng, pk, new, index, detect, turning):
    """Special points at a sharp corner between the straight pieces through pk and new (see _corner_crossings)."""
    n = eng.n
    zc = _corner_point(pk, new)
    out = []
    events = _corner_crossings(pk.Jx, new.Jx)
    sides = f"{_fmt_eig(pk.eig)} on one side, {_fmt_eig(new.eig)} on the other"
    if turning and "fold" in detect:
        real = [e for e in events if e[0] == "real"]
        ev = real[0][3] if real else np.full(n, complex("nan"))
        sp_pt = _Pt(z=zc, A=pk.A, Jx=pk.Jx, f0=pk.f0, t=new.t, lu=pk.lu, det=pk.det, eig=ev, n_u=pk.n_u,
                    n_c=pk.n_c)
        out.append(_to_special(eng, "fold", sp_pt, index, note="at a table corner (the branch turns back there)",
                               test_value=float(pk.t[-1])))
    if "hopf" in detect:
        for kind, th, omega, ev in events:
            if kind != "complex":
                continue
            sp_pt = _Pt(z=zc, A=pk.A, Jx=pk.Jx, f0=pk.f0, t=new.t, lu=pk.lu, det=pk.det, eig=ev, n_u=pk.n_u,
                        n_c=pk.n_c)
            bend = "the branch turns back there" if turning else "a sharp bend of the branch"
            out.append(_to_special(eng, "hopf", sp_pt, index, omega=omega,
                                   note=f"at a table corner ({bend}; a complex pair jumps across the imaginary "
                                        f"axis: {sides}; omega at the crossing on the segment of one-sided "
                                        f"Jacobians, theta = {th:.4g})"))
    return out


def _corner_point(pk, pk1):
    """Closest point of the two tangent lines through pk (t_k) and pk1 (t_k+1), scaled."""
    d1, d2 = pk.t, pk1.t
    M = np.column_stack([d1, -d2])
    ab, *_ = np.linalg.lstsq(M, pk1.z - pk.z, rcond=None)
    return 0.5 * (pk.z + ab[0] * d1 + pk1.z + ab[1] * d2)


def _fmt(eng, z):
    y = z * eng.w
    return f"p={y[-1]:.10g}"


def _check_inputs(f, x0, p0, p_span, n=None):
    x0 = np.asarray(x0, dtype=float).ravel()
    if x0.size == 0 or not np.all(np.isfinite(x0)):
        raise InputError(f"x0 must be a non-empty finite state vector, got {x0!r}")
    try:
        lo, hi = (float(v) for v in p_span)
    except (TypeError, ValueError):
        raise InputError(f"p_span must be (p_min, p_max), got {p_span!r}") from None
    if not (np.isfinite(lo) and np.isfinite(hi) and lo < hi):
        raise InputError(f"p_span must be finite with p_min < p_max, got {p_span!r}")
    p0 = float(p0)
    if not (lo <= p0 <= hi):
        raise InputError(f"p0 = {p0:g} is outside p_span = ({lo:g}, {hi:g})")
    if not callable(f):
        raise InputError("f must be callable as f(x, p)")
    return x0, p0, lo, hi


def _correct_start(eng, z0, max_it):
    """Newton in x at fixed p (full Jacobian each iteration); falls back to least squares."""
    n = eng.n
    z = z0.copy()
    for _ in range(max_it):
        Fz = eng.F(z)
        if not np.all(np.isfinite(Fz)):
            return None, "non-finite f"
        A, _, _ = eng.A(z, f0=Fz)
        if not np.all(np.isfinite(A)):
            return None, "non-finite f"
        try:
            dz, *_ = np.linalg.lstsq(A[:, :n], Fz, rcond=None)
        except np.linalg.LinAlgError:
            return None, "singular Jacobian"
        z = z.copy()
        z[:n] -= dz
        if np.max(np.abs(dz)) <= eng.tol * (1.0 + np.max(np.abs(z))):
            return z, ""
    Fz = eng.F(z)
    return None, f"no convergence (max |f| = {np.max(np.abs(Fz)):.3g})"


def _run(eng, first, p_lo, p_hi, opts, bounds):
    """March from the converged point ``first``; returns (points, special points, status, message).

    ``f`` raising where the step cannot be shortened around it ends the branch with status
    ``"f_failed"`` (also an :class:`EvaluationError` of an analytic Jacobian, or one raised from
    ``progress``); the points accepted so far are kept.
    """
    pts, sps = [first], []
    try:
        status, message = _march(eng, pts, sps, p_lo, p_hi, opts, bounds)
    except EvaluationError as exc:
        status, message = "f_failed", exc.status()
    return pts, sps, status, message


def _march(eng, pts, sps, p_lo, p_hi, opts, bounds):
    """The loop of :func:`_run`: appends to ``pts`` and ``sps`` (a step's special points only with its
    point), returns ``(status, message)``."""
    step, min_step, max_step, max_points = opts.step, opts.min_step, opts.max_step, opts.max_points
    detect, locate, progress = tuple(opts.detect), opts.locate, opts.progress
    n = eng.n
    w = eng.w
    zlo, zhi = p_lo / w[-1], p_hi / w[-1]
    first = pts[0]
    h = step
    status, message = "max_points", ""
    fails = 0
    corner_tried = False
    last_reason = ""
    last_failure = None
    if progress is not None:
        progress(1, float(first.z[-1] * w[-1]))
    while len(pts) < max_points:
        pk = pts[-1]
        zk = pk.z
        if (zk[-1] >= zhi and pk.t[-1] > 0) or (zk[-1] <= zlo and pk.t[-1] < 0):
            status, message = "completed", "reached p_max" if zk[-1] >= zhi else "reached p_min"
            break
        t = pk.t
        corner = False
        zp = zk + h * t
        lu = pk.lu
        if fails >= 3 and not corner_tried:
            # maybe a corner of a piecewise-linear table: the tangent on the far side
            corner_tried = True
            try:
                Af, _, _ = eng.A(zk + 2.0 * h * t)
                _, _, Vt = np.linalg.svd(Af)
                tf = Vt[-1]
                sgn0 = np.sign(pk.det)
                Mf = np.vstack([Af, tf])
                if np.sign(np.linalg.det(Mf)) != sgn0:
                    tf = -tf
                if np.max(np.abs(Af - pk.A)) > 1e-6 * (1.0 + np.max(np.abs(pk.A))):
                    t = tf / np.linalg.norm(tf)
                    corner = True
                    zp = zk + h * t
                    lu = lu_factor(np.vstack([Af, t]))
            except (np.linalg.LinAlgError, FloatingPointError, ValueError):
                pass
        eng.clear()
        z, its, why = eng.correct(zp, t, lu)
        new = None
        if z is not None:
            # crossing the end of p_span: land exactly on it (Newton in x at fixed p)
            zend = zhi if z[-1] > zhi else zlo if z[-1] < zlo else None
            if zend is not None:
                th = (zend - zk[-1]) / (z[-1] - zk[-1]) if z[-1] != zk[-1] else 1.0
                ze = zk + th * (z - zk)
                ze[-1] = zend
                zc, why2 = _correct_start(eng, ze, 2 * eng.max_newton)
                if zc is not None:
                    z = zc
            try:
                new = _make_point(eng, z, t_prev=t)
            except FloatingPointError:
                why = "non-finite f"
            except np.linalg.LinAlgError:
                status, message = "singular_jacobian", f"singular Jacobian at {_fmt(eng, z)}"
                break
            if new is not None and not corner and float(new.t @ pk.t) < _COS_MAX_TURN:
                new, why = None, "tangent turned"
        if new is None:
            if why == "non-finite f" and eng.failure is not None:      # f raised there (out of its range)
                why, last_failure = "f failed", eng.failure
            last_reason = why
            fails += 1
            h *= 0.5
            if h < min_step:
                if last_reason == "f failed":
                    status, message = "f_failed", last_failure.status()
                elif last_reason == "non-finite f":
                    status, message = "non_finite", f"non-finite f at {_fmt(eng, zk)} (next step)"
                else:
                    status, message = "step_too_small", f"step below min_step at {_fmt(eng, zk)} ({last_reason})"
                break
            continue
        y = new.z * w
        if bounds is not None:
            out = np.flatnonzero((y[:n] < bounds[:, 0]) | (y[:n] > bounds[:, 1]))
            if out.size:
                i = int(out[0])
                status, message = "left_bounds", f"left bounds at {_fmt(eng, new.z)} (state {i} = {y[i]:.6g})"
                break
        # detection between pk and new
        hk = float(t @ (new.z - zk)) if not corner else h
        index = len(pts) - 1
        found = []
        new_sps = []
        if "fold" in detect and np.sign(new.t[-1]) != np.sign(pk.t[-1]) and pk.t[-1] != 0:
            found.append("fold")
        if "branch" in detect and np.sign(new.det) != np.sign(pk.det) and not corner:
            found.append("branch")
        if "hopf" in detect and abs(new.n_c - pk.n_c) == 2 and (new.n_u - new.n_c) == (pk.n_u - pk.n_c):
            found.append("hopf")
        if corner and (found or abs(new.n_u - pk.n_u) > 0):
            # a sharp corner: classify by the crossings on the segment of one-sided Jacobians
            turning = bool(np.sign(new.t[-1]) != np.sign(pk.t[-1]) and pk.t[-1] != 0)
            new_sps.extend(_corner_specials(eng, pk, new, index, detect, turning))
            found = []
        for kind in found:
            sp = None
            if locate:
                sp = _locate(eng, kind, pk, new, hk, index)
            if sp is None:
                # not located (e.g. corrector failure): report at the nearer of the two points
                pt = new if kind == "fold" and abs(new.t[-1]) < abs(pk.t[-1]) else pk
                sp = _to_special(eng, kind, pt, index, note="not located (nearest computed point)" if locate
                                 else "not located (locate=False)")
                if kind == "hopf":
                    up = _upper(pt.eig)
                    sp.omega = float(abs(up[np.argmin(np.abs(up.real))].imag)) if up.size else None
            new_sps.append(sp)
        sps.extend(new_sps)
        pts.append(new)
        fails = 0
        corner_tried = False
        if progress is not None:
            progress(len(pts), float(y[-1]))
        if not corner:
            if its <= max(2, eng.max_newton // 2 + 1):
                h = min(h * 1.5, max_step)
            elif its >= eng.max_newton - 1:
                h = max(h * 0.7, min_step)
    if status == "max_points":
        message = f"max_points = {max_points} reached at {_fmt(eng, pts[-1].z)}"
    return status, message


def _assemble(eng, pts, sps, status, message, names, parameter_name):
    w = eng.w
    n = eng.n
    Z = np.array([pt.z for pt in pts]).reshape(len(pts), n + 1) * w
    T = np.array([pt.t * w / np.linalg.norm(pt.t * w) for pt in pts]).reshape(len(pts), n + 1)
    E = np.array([pt.eig for pt in pts], dtype=complex).reshape(len(pts), n)
    stab = np.array([classify(e).stable for e in E], dtype=bool)
    nu = np.array([_counts(e)[0] for e in E], dtype=int)
    res = np.array([float(np.max(np.abs(pt.f0))) for pt in pts])
    return EquilibriumBranch(p=Z[:, -1].copy(), x=Z[:, :-1].copy(), eigenvalues=E, stable=stab, n_unstable=nu,
                             special_points=sps, state_names=names, parameter_name=parameter_name, status=status,
                             message=message, tangents=T, residual=res, n_f_calls=eng.calls, scale=w.copy())


def _setup(where, sys, x0, p0, p_span, options, jacobian, scale=None, p_scale=None):
    """Checked inputs of a continuation: (engine, x0, p0, p_min, p_max, names, parameter name, options, bounds).

    ``options`` comes back with every default filled (:func:`_filled`); ``scale``/``p_scale`` (a branch's
    own, for :func:`switch_branch`) are used when neither the system nor the options give them."""
    x0, p0, lo, hi = _check_inputs(sys.f, x0, p0, p_span)
    n = x0.size
    opts = _filled(options, where, step=0.02, max_points=500, tol=1e-9, max_newton=8, min_step_rel=1e-7,
                   max_step_floor=0.1, scheme="forward", detect=DETECTABLE, known=DETECTABLE)
    names = state_labels(n, sys.state_names)
    pname = parameter_label(sys.f, sys.parameter_name, [*names, *_BRANCH_COLUMNS])
    scale = sys.scale if sys.scale is not None else scale
    sx = np.maximum(np.abs(x0), 1.0) if scale is None else np.broadcast_to(np.asarray(scale, float), (n,)).copy()
    sp = opts.p_scale if opts.p_scale is not None else (hi - lo) if p_scale is None else float(p_scale)
    w = np.append(sx, sp)
    if not (np.all(np.isfinite(w)) and np.all(w > 0)):
        raise InputError(f"{where}: scale and p_scale must be positive and finite")
    if not opts.min_step <= opts.step <= opts.max_step:
        raise InputError(f"{where}: need 0 < min_step <= step <= max_step, got {opts.min_step}, {opts.step}, "
                         f"{opts.max_step}")
    b = None
    if sys.bounds is not None:
        b = np.array([(-np.inf, np.inf) if bb is None else (
            -np.inf if bb[0] is None else float(bb[0]), np.inf if bb[1] is None else float(bb[1]))
            for bb in sys.bounds], dtype=float)
        if b.shape != (n, 2) or np.any(b[:, 1] < b[:, 0]):
            raise InputError(f"{where}: bounds must be {n} (lo, hi) pairs (None for unbounded) with lo <= hi")
    eng = _Engine(sys.f, n, w, jacobian, opts.scheme, opts.tol, opts.max_newton)
    return eng, x0, p0, lo, hi, names, pname, opts, b


def _empty(eng, names, parameter_name, status, message):
    """A branch without points (the start could not be corrected)."""
    n = eng.n
    return EquilibriumBranch(p=np.zeros(0), x=np.zeros((0, n)), eigenvalues=np.zeros((0, n), complex),
                             stable=np.zeros(0, bool), n_unstable=np.zeros(0, int), special_points=[],
                             state_names=names, parameter_name=parameter_name, status=status, message=message,
                             tangents=np.zeros((0, n + 1)), residual=np.zeros(0), n_f_calls=eng.calls,
                             scale=eng.w.copy())


def _start_failure(eng, why, p0):
    """(status, message) of a start that did not converge, from the corrector's reason."""
    if eng.failure is not None:
        return "f_failed", f"at the start, {eng.failure.status()}"
    if why == "non-finite f":
        return "non_finite", f"non-finite f near x0 at p0 = {p0:g}"
    return "newton_failed", f"Newton from x0 at p0 = {p0:g} failed: {why}"


def continue_equilibria(model, x0, p0, p_span, *, options: ContinuationOptions | None = None, bounds=None,
                        jacobian=None, state_names=None, scale=None, parameter_name=None) -> EquilibriumBranch:
    """Continue a branch of equilibria ``f(x, p) = 0`` in ``p`` by pseudo-arclength.

    Parameters
    ----------
    model : ContinuationModel or callable
        The system: a :class:`~pyjsb_highalpha.analysis.continuation_options.ContinuationModel`
        (e.g. :class:`~pyjsb_highalpha.analysis.model.AircraftModel`: its ``rhs``, ``state_names``,
        ``scale`` and ``bounds()`` are used), or ``f(x, p) -> dx/dt`` (1-D arrays of length n,
        ``p`` a float).
    x0 : array_like
        Approximate equilibrium at ``p0`` (corrected first by Newton at fixed ``p0``).
    p0 : float
        Starting parameter, inside ``p_span``.
    p_span : (float, float)
        ``(p_min, p_max)``: the branch stops when it reaches either end (the
        last point is placed exactly on it).
    options : ContinuationOptions, optional
        Step controls, detection, progress (defaults: step 0.02, max_points 500, tol 1e-9,
        max_newton 8, forward differences, all of :data:`DETECTABLE`).
    bounds : sequence of (float, float), optional
        ``(lo, hi)`` per state (``None`` for unbounded): the branch stops when
        it leaves this box.  Default the model's ``bounds()``; unbounded for a callable.
    jacobian : callable, optional
        ``jacobian(x, p)`` returning ``df/dx`` (n, n) or ``[df/dx | df/dp]``
        (n, n + 1); default finite differences.
    state_names : sequence of str, optional
        Names of the states (table columns); default the model's, else ``x0, x1, ...``.
    scale : array_like, optional
        Typical magnitude of each state (arclength scaling, finite-difference
        steps); default the model's, else ``max(|x0_i|, 1)``.
    parameter_name : str, optional
        Name of the parameter (first table column).  Default: the model's parameter
        (``AircraftModel``: e.g. ``"fcs/elevator-cmd-norm"``), else ``"p"``
        (``"parameter"`` when a state is named ``p``).  A name that is a state's
        (or another column's) is refused: the table would lose one of them.

    Returns
    -------
    EquilibriumBranch
        The points, their stability, the special points; why the continuation stopped in
        :attr:`~EquilibriumBranch.status` and :attr:`~EquilibriumBranch.message` (numerical
        trouble is reported there, not raised: a start that does not converge gives a branch
        without points and status ``"newton_failed"``).

    Raises
    ------
    InputError
        Malformed arguments (a bad ``p_span``, ``x0``, ``bounds`` or option, a
        ``parameter_name`` that is a state's name).
    """
    sys = _system(model, "continue_equilibria", state_names=state_names, scale=scale, bounds=bounds,
                  parameter_name=parameter_name)
    eng, x0, p0, lo, hi, names, parameter_name, opts, b = _setup("continue_equilibria", sys, x0, p0, p_span,
                                                                 options, jacobian)
    direction = float(opts.direction)
    z0 = np.append(x0, p0) / eng.w
    try:
        z, why = _correct_start(eng, z0, 4 * eng.max_newton)
    except EvaluationError as exc:                      # an analytic jacobian raising
        return _empty(eng, names, parameter_name, "f_failed", f"at the start, {exc.status()}")
    if z is None:
        return _empty(eng, names, parameter_name, *_start_failure(eng, why, p0))
    try:
        first = _make_point(eng, z, direction=direction)
    except EvaluationError as exc:
        return _empty(eng, names, parameter_name, "f_failed", f"at the start, {exc.status()}")
    except FloatingPointError:
        return _empty(eng, names, parameter_name, *_start_failure(eng, "non-finite f", p0))
    except np.linalg.LinAlgError:
        return _empty_singular(eng, z, names, parameter_name, p0)
    if b is not None:
        y = z * eng.w
        out = np.flatnonzero((y[:-1] < b[:, 0]) | (y[:-1] > b[:, 1]))
        if out.size:
            i = int(out[0])
            return _empty(eng, names, parameter_name, "left_bounds",
                          f"the starting equilibrium is outside bounds (state {i} = {y[i]:.6g})")
    pts, sps, status, message = _run(eng, first, lo, hi, opts, b)
    return _assemble(eng, pts, sps, status, message, names, parameter_name)


def _empty_singular(eng, z, names, parameter_name, p0):
    """A one-point branch at the start when the bordered Jacobian is singular there."""
    n = eng.n
    y = z * eng.w
    A, Jx, f0 = eng.A(z)
    eig = np.linalg.eigvals(Jx) if np.all(np.isfinite(Jx)) else np.full(n, complex("nan"))
    eig = eig[np.argsort(-eig.real, kind="stable")]
    return EquilibriumBranch(p=np.array([y[-1]]), x=y[None, :-1].copy(), eigenvalues=eig[None, :],
                             stable=np.array([classify(eig).stable]), n_unstable=np.array([_counts(eig)[0]]),
                             special_points=[], state_names=names, parameter_name=parameter_name,
                             status="singular_jacobian", message=f"singular Jacobian at p={p0:.10g}",
                             tangents=np.full((1, n + 1), np.nan), residual=np.array([float(np.max(np.abs(f0)))]),
                             n_f_calls=eng.calls, scale=eng.w.copy())


def _branch_tangents(eng, z):
    """The two directions of the branches crossing at a simple branch point z (scaled), from the
    algebraic branching equation; returns (phi1, phi2, roots as unit vectors)."""
    A, _, _ = eng.A(z, scheme="central")
    U, S, Vt = np.linalg.svd(A)
    phi = Vt[-2:]                    # null space basis (2, n+1)
    psi = U[:, -1]                   # left null vector
    eps = 1e-4

    def d2(u, v):
        return (eng.F(z + eps * (u + v)) - eng.F(z + eps * (u - v)) - eng.F(z - eps * (u - v))
                + eng.F(z - eps * (u + v))) / (4 * eps * eps)

    c11 = psi @ d2(phi[0], phi[0])
    c12 = psi @ d2(phi[0], phi[1])
    c22 = psi @ d2(phi[1], phi[1])
    # c11 a^2 + 2 c12 a b + c22 b^2 = 0 on the unit circle (a, b) = (cos th, sin th)
    dirs = []
    if abs(c22) > 1e-12 * (abs(c11) + abs(c12) + 1e-300):
        disc = c12 * c12 - c11 * c22
        if disc >= 0:
            for r in ((-c12 + np.sqrt(disc)) / c22, (-c12 - np.sqrt(disc)) / c22):   # b/a... (a=1, b=r)
                v = phi[0] + r * phi[1]
                dirs.append(v / np.linalg.norm(v))
    else:
        # c22 = 0: roots a = 0 (phi2 direction) and c11 a + 2 c12 b = 0
        dirs.append(phi[1].copy())
        v = 2 * c12 * phi[0] - c11 * phi[1]
        if np.linalg.norm(v) > 0:
            dirs.append(v / np.linalg.norm(v))
    return A, dirs


def switch_branch(model, branch, point, *, p_span=None, options: ContinuationOptions | None = None,
                  sides="both", bounds=None, jacobian=None) -> EquilibriumBranch:
    """Continue the other branch through a branch point of ``branch``.

    The tangents of the two branches crossing at a simple branch point solve
    the algebraic branching equation ``c11 a^2 + 2 c12 a b + c22 b^2 = 0``,
    ``c_ij = psi . D^2F[phi_i, phi_j]`` (``phi_1, phi_2`` the null space of
    ``[f_x | f_p]``, ``psi`` its left null vector, second derivatives by
    central differences).  The root farther from the old branch's tangent is
    followed: a predictor step from the branch point along it, then the
    ordinary continuation.

    Parameters
    ----------
    model : ContinuationModel or callable
        The system of ``branch`` (a model or ``f(x, p)``, as for :func:`continue_equilibria`).
    branch : EquilibriumBranch
        The branch on which the branch point was found (its state names, parameter name and
        scales are kept).
    point : SpecialPoint or int
        The branch point (``kind == "branch"``) or its index in
        ``branch.special_points``.
    p_span : (float, float), optional
        Range of the new branch; default the range of ``branch`` widened to
        include the point.
    options : ContinuationOptions, optional
        Step controls as for :func:`continue_equilibria` (``max_points`` per side;
        ``direction`` is not used: ``sides`` says which way).
    sides : {"both", "+", "-"}
        Follow the new branch on both sides of the branch point (one branch
        through it, the ``-`` side reversed first) or one side only.
    bounds : sequence of (float, float), optional
        Box of the states, as for :func:`continue_equilibria` (default the model's).
    jacobian : callable, optional
        Analytic Jacobian, as for :func:`continue_equilibria`.

    Returns
    -------
    EquilibriumBranch
        The new branch; the branch point itself is included (and listed as a
        special point ``"branch"``) where the two sides meet.  ``message`` gives each
        side's end (``"- side: reached p_max; + side: reached p_max"``), ``status`` the first
        side's status that is not ``"completed"`` (else ``"completed"``).

    Raises
    ------
    InputError
        ``point`` is not a branch point, no second direction exists, malformed arguments.
    """
    if isinstance(point, (int, np.integer)):
        point = branch.special_points[int(point)]
    if not isinstance(point, SpecialPoint) or point.kind != "branch":
        raise InputError("switch_branch needs a SpecialPoint of kind 'branch'")
    if sides not in ("both", "+", "-"):
        raise InputError(f"sides must be 'both', '+' or '-', got {sides!r}")
    if p_span is None:
        p_span = (min(float(np.min(branch.p)), point.p), max(float(np.max(branch.p)), point.p))
        if p_span[0] == p_span[1]:
            p_span = (p_span[0] - 1.0, p_span[1] + 1.0)
    n = point.x.size
    sx = branch.scale[:-1] if branch.scale.size == n + 1 else None
    psc = float(branch.scale[-1]) if branch.scale.size == n + 1 else None
    sys = _system(model, "switch_branch", state_names=branch.state_names, bounds=bounds,
                  parameter_name=branch.parameter_name)
    eng, x0, p0, lo, hi, names, _, opts, b = _setup("switch_branch", sys, point.x, point.p, p_span, options,
                                                    jacobian, scale=sx, p_scale=psc)
    step, min_step = opts.step, opts.min_step
    zb = np.append(point.x, point.p) / eng.w
    eng.clear()
    try:
        A, dirs = _branch_tangents(eng, zb)
    except (EvaluationError, np.linalg.LinAlgError) as exc:
        fail = eng.failure or (exc if isinstance(exc, EvaluationError) else None)
        if fail is None:
            return _empty(eng, names, branch.parameter_name, "singular_jacobian",
                          f"at the branch point p = {point.p:g}: {exc}")
        return _empty(eng, names, branch.parameter_name, "f_failed", f"at the branch point, {fail.status()}")
    if not dirs:
        raise InputError(f"switch_branch: no second branch direction at p = {point.p:g} (not a simple branch point)")
    t_old = point.tangent / eng.w if point.tangent.size == n + 1 else None
    if t_old is not None:
        t_old = t_old / np.linalg.norm(t_old)
        t_new = min(dirs, key=lambda d: abs(float(d @ t_old)))
    else:
        t_new = dirs[-1]
    halves = []
    for sgn in ((+1.0, -1.0) if sides == "both" else ((+1.0,) if sides == "+" else (-1.0,))):
        d = sgn * t_new
        h0 = step
        first = None
        failed = ""
        while h0 >= min_step and first is None:
            zp = zb + h0 * d
            eng.clear()
            try:
                z, _, _ = eng.correct(zp, d, None, max_it=2 * eng.max_newton, full=True)
                if z is not None:
                    try:
                        first = _make_point(eng, z, t_prev=d)
                    except (np.linalg.LinAlgError, FloatingPointError):
                        first = None
            except EvaluationError as exc:            # an analytic jacobian raising
                failed = exc.status()
                z = None
            if first is None:
                if eng.failure is not None:
                    failed = eng.failure.status()
                h0 *= 0.5
        if first is None:
            side = "+" if sgn > 0 else "-"
            halves.append(([], [], "f_failed" if failed else "newton_failed",
                           failed or f"no point found off the branch point on side {side}"))
            continue
        zf = first.z * eng.w
        if not (lo <= zf[-1] <= hi):
            halves.append(([first], [], "completed", "reached p_max" if zf[-1] > hi else "reached p_min"))
            continue
        halves.append(_run(eng, first, lo, hi, opts, b))
    # the branch point itself as a point of the new branch
    try:
        bp = _make_point(eng, zb, t_prev=t_new, scheme="central")
    except (np.linalg.LinAlgError, FloatingPointError, EvaluationError):
        bp = _Pt(z=zb, A=A, Jx=A[:, :-1] / eng.w[:-1], f0=eng.F(zb), t=t_new, lu=None, det=0.0,
                 eig=np.sort_complex(np.linalg.eigvals(A[:, :-1] / eng.w[:-1]))[::-1], n_u=0, n_c=0)
    if sides == "both":
        (pp, sp_p, st_p, msg_p), (pm, sp_m, st_m, msg_m) = halves
        pts = list(reversed(pm)) + [bp] + pp
        k = len(pm)
        sps = []
        for s in sp_m:                     # index i (before, on the - side) -> reversed position
            s.index = k - 2 - s.index if s.index <= k - 2 else 0
            s.index = max(s.index, 0)
            sps.append(s)
        sps.reverse()
        bsp = _to_special(eng, "branch", bp, k, note="the branch point switched at")
        sps.append(bsp)
        for s in sp_p:
            s.index += k + 1
            sps.append(s)
        status = next((st for st in (st_m, st_p) if st != "completed"), "completed")
        message = f"- side: {msg_m}; + side: {msg_p}"
    else:
        pp, sp_p, status, message = halves[0]
        pts = [bp] + pp
        sps = [_to_special(eng, "branch", bp, 0, note="the branch point switched at")]
        for s in sp_p:
            s.index += 1
            sps.append(s)
    return _assemble(eng, pts, sps, status, message, names, branch.parameter_name)
