"""Identification of Goman-Khrabrov time constants and gains (scipy least squares).

Two kinds of data:

Forced oscillation at several reduced frequencies (:func:`fit_harmonic`, :func:`fit_rig_files`)
    The in-phase and out-of-phase derivatives (:mod:`pyjsb_highalpha.analysis.rig`)
    of a linear(ised) channel follow the closed-form frequency response of
    eqs. 4-5 (TsAGI 2001) with ``s = i k`` (k = w cbar/2V)::

        "gk":  H(ik) = p + b/(1 + i k tau) + i k c_adot
        "lag": H(ik) = p + a (1 - i k tau2)/(1 + i k tau1)

        in-phase derivative = Re H,   out-of-phase derivative = Im H / k

    ``p`` is the slope of C_pt, ``b`` that of C_vb0 (1/rad), ``tau`` the time
    constant in cbar/2V units; parameters not fitted are held at given values.
    Identifiability: the lag form's response is ``p + a - a (tau1 + tau2) i k
    /(1 + i k tau1)``, so small-amplitude data fix only ``p + a``, ``tau1``
    and ``a (tau1 + tau2)``; hold ``a`` (the static slope of x0) at its value
    from static tests to estimate ``p`` and ``tau2`` (an unidentifiable
    direction shows up as a huge confidence interval).

A recorded time history (:func:`fit_time_history`)
    ``C(t) = C_pt(t) + x(t)``, ``dx/dt = (g C_vb0(t) - x)/(tau T(t))`` with the
    attached and static parts known along the record (static tests), the time
    scale ``T = cbar/2V`` per sample, and ``x(0) = g C_vb0(0)`` (steady start);
    ``tau`` and the gain ``g`` are fitted.  The model is integrated with the
    same exponential first-order-hold scheme as the hook.

Confidence intervals come from the Jacobian at the optimum: ``cov = s^2
(J^T J)^-1`` with ``s^2 = SSR/(n - n_par)`` and Student-t quantiles.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from pyjsb_highalpha.core.errors import InputError

__all__ = ["FitResult", "harmonic_response", "fit_harmonic", "fit_time_history", "simulate_channel",
           "harmonics_from_rig_csv", "fit_rig_files", "add_arguments", "command"]

_MODELS = {"gk": ("p", "b", "tau", "cadot"), "lag": ("p", "a", "tau1", "tau2")}


@dataclass
class FitResult:
    """Least-squares estimates with confidence intervals.

    Attributes
    ----------
    names : tuple of str
        Fitted parameters.
    estimates, stderr, ci_low, ci_high : ndarray
        Estimates, standard errors and the ``confidence`` interval bounds.
    confidence : float
        Level of the intervals (0.95 default).
    fixed : dict
        Parameters held at given values.
    residual_rms : float
        RMS of the residuals at the optimum (units of the data).
    n_obs : int
        Number of residuals.
    cov : ndarray
        Covariance of the estimates.
    model : str
    success : bool
    message : str
    """

    names: tuple
    estimates: np.ndarray
    stderr: np.ndarray
    ci_low: np.ndarray
    ci_high: np.ndarray
    confidence: float
    fixed: dict
    residual_rms: float
    n_obs: int
    cov: np.ndarray
    model: str = ""
    success: bool = True
    message: str = ""
    extra: dict = field(default_factory=dict)

    def __getitem__(self, name: str) -> float:
        """Estimate of ``name`` (fitted or fixed)."""
        if name in self.names:
            return float(self.estimates[self.names.index(name)])
        if name in self.fixed:
            return float(self.fixed[name])
        raise KeyError(f"no parameter {name!r} (fitted: {', '.join(self.names)})")

    def interval(self, name: str) -> tuple[float, float]:
        i = self.names.index(name)
        return float(self.ci_low[i]), float(self.ci_high[i])

    def columns(self) -> dict:
        return {"parameter": list(self.names), "estimate": self.estimates, "stderr": self.stderr,
                "ci_low": self.ci_low, "ci_high": self.ci_high}

    def to_pandas(self):
        import pandas as pd

        return pd.DataFrame(self.columns())

    def to_csv(self, path) -> Path:
        path = Path(path)
        with path.open("w") as f:
            f.write("parameter,estimate,stderr,ci_low,ci_high\n")
            for i, n in enumerate(self.names):
                f.write(f"{n},{self.estimates[i]:.10g},{self.stderr[i]:.10g},{self.ci_low[i]:.10g},{self.ci_high[i]:.10g}\n")
        return path

    def report(self) -> str:
        pct = f"{100 * self.confidence:g} %"
        lines = [f"{self.model}: {self.n_obs} residuals, rms {self.residual_rms:.3g}; {pct} confidence intervals"]
        for i, n in enumerate(self.names):
            lines.append(f"  {n:>6} = {self.estimates[i]:+.5g}  +- {self.stderr[i]:.2g}   [{self.ci_low[i]:+.5g}, {self.ci_high[i]:+.5g}]")
        for n, v in self.fixed.items():
            lines.append(f"  {n:>6} = {v:+.5g}  (fixed)")
        return "\n".join(lines)


def harmonic_response(k, params: dict, model: str = "gk") -> np.ndarray:
    """Complex frequency response H(ik) of a linear channel (module docstring)."""
    k = np.asarray(k, float)
    s = 1j * k
    if model == "gk":
        return params["p"] + params["b"] / (1 + s * params["tau"]) + s * params.get("cadot", 0.0)
    if model == "lag":
        return params["p"] + params["a"] * (1 - s * params["tau2"]) / (1 + s * params["tau1"])
    raise InputError(f"identify: unknown model {model!r} (gk, lag)")


def _finish(res, names, fixed, n, confidence, model, extra=None) -> FitResult:
    from scipy import stats

    J = res.jac
    dof = max(1, n - len(names))
    s2 = float(np.sum(res.fun ** 2)) / dof
    try:
        cov = np.linalg.inv(J.T @ J) * s2
    except np.linalg.LinAlgError:
        cov = np.linalg.pinv(J.T @ J) * s2
    se = np.sqrt(np.clip(np.diag(cov), 0.0, None))
    q = stats.t.ppf(0.5 + 0.5 * confidence, dof)
    est = np.asarray(res.x, float)
    return FitResult(tuple(names), est, se, est - q * se, est + q * se, confidence, dict(fixed),
                     float(np.sqrt(np.mean(res.fun ** 2))), n, cov, model, bool(res.success), str(res.message),
                     extra or {})


def _check_conf(confidence):
    if not (0.0 < confidence < 1.0):
        raise InputError(f"identify: confidence = {confidence}: must be in (0, 1)")


def fit_harmonic(k, in_phase, out_phase, *, model: str = "gk", fit=None, fixed=None, x0=None,
                 confidence: float = 0.95) -> FitResult:
    """Fit the frequency response to in/out-of-phase derivatives at several k.

    Parameters
    ----------
    k : array_like
        Reduced frequencies w cbar/(2V) (> 0).
    in_phase, out_phase : array_like
        In-phase derivative C_in/DA and out-of-phase derivative C_out/(k DA), 1/rad.
    model : {"gk", "lag"}
    fit : sequence of str, optional
        Parameters to fit (default ``p, b, tau`` for gk, ``p, a, tau1, tau2`` for lag).
    fixed : dict, optional
        Values of the remaining parameters (default 0).
    x0 : dict, optional
        Starting values (default: ``tau`` 5, slopes from the data).
    confidence : float

    Returns
    -------
    FitResult
    """
    from scipy.optimize import least_squares

    _check_conf(confidence)
    if model not in _MODELS:
        raise InputError(f"identify: unknown model {model!r} (gk, lag)")
    k = np.asarray(k, float)
    yi = np.asarray(in_phase, float)
    yo = np.asarray(out_phase, float)
    if not (k.shape == yi.shape == yo.shape) or k.ndim != 1:
        raise InputError("identify: k, in_phase, out_phase must be 1-D arrays of equal length")
    if not (np.all(np.isfinite(k)) and np.all(k > 0) and np.all(np.isfinite(yi)) and np.all(np.isfinite(yo))):
        raise InputError("identify: k must be positive and all data finite")
    names = list(fit or [n for n in _MODELS[model] if n != "cadot"])
    unknown = [n for n in names if n not in _MODELS[model]]
    if unknown:
        raise InputError(f"identify: unknown parameter(s) {', '.join(unknown)} for model {model} ({', '.join(_MODELS[model])})")
    if 2 * len(k) < len(names):
        raise InputError(f"identify: {len(k)} frequencies cannot determine {len(names)} parameters")
    fixed = {n: 0.0 for n in _MODELS[model] if n not in names} | dict(fixed or {})
    guess = {"p": float(yi[np.argmax(k)]), "b": float(yi[np.argmin(k)] - yi[np.argmax(k)]),
             "a": float(yi[np.argmin(k)] - yi[np.argmax(k)]), "tau": 5.0, "tau1": 5.0, "tau2": 1.0, "cadot": 0.0}
    guess |= dict(x0 or {})
    p0 = np.array([guess[n] for n in names], float)
    lo = np.array([1e-6 if n.startswith("tau") and n != "tau2" else -np.inf for n in names])
    p0 = np.maximum(p0, lo + 1e-9)

    def resid(theta):
        par = dict(fixed)
        par.update(zip(names, theta))
        H = harmonic_response(k, par, model)
        return np.concatenate([H.real - yi, H.imag / k - yo])

    res = least_squares(resid, p0, bounds=(lo, np.inf), x_scale="jac")
    return _finish(res, names, fixed, 2 * len(k), confidence, f"harmonic {model}")


def simulate_channel(t, c_pt, c_vb0, time_scale, tau: float, gain: float = 1.0) -> np.ndarray:
    """C(t) = C_pt + x, ``tau T dx/dt = g C_vb0 - x``, x(0) = g C_vb0(0) (hook's exponential scheme)."""
    t = np.asarray(t, float)
    u = gain * np.asarray(c_vb0, float)
    T = np.broadcast_to(np.asarray(time_scale, float), t.shape)
    x = np.empty_like(u)
    x[0] = u[0]
    lam = 1.0 / (tau * T)
    dt = np.diff(t)
    h = 0.5 * (lam[1:] + lam[:-1]) * dt
    e = np.exp(-h)
    with np.errstate(invalid="ignore", divide="ignore"):
        phi = np.where(h > 1e-6, (1.0 - e) / np.where(h > 1e-6, h, 1.0), 1.0 - 0.5 * h)
    xi = x[0]
    for n in range(len(dt)):
        a, b = u[n], u[n + 1]
        xi = b + (xi - a) * e[n] - (b - a) * phi[n]
        x[n + 1] = xi
    return np.asarray(c_pt, float) + x


def fit_time_history(t, c, c_pt, c_st, time_scale, *, fit=("tau", "gain"), x0=None,
                     confidence: float = 0.95) -> FitResult:
    """Fit ``tau`` (cbar/2V units) and the gain ``g`` of one channel to a time history.

    Parameters
    ----------
    t : array_like
        Time, s (increasing).
    c : array_like
        Measured coefficient.
    c_pt, c_st : array_like
        Attached-flow and static coefficient along the record (C_vb0 = C_st - C_pt).
    time_scale : float or array_like
        cbar/(2V), s.
    fit : sequence of {"tau", "gain"}
        Parameters to fit; the other is held at 1 (gain) or ``x0["tau"]``.
    x0 : dict, optional
        Starting values (default tau 5, gain 1).
    """
    from scipy.optimize import least_squares

    _check_conf(confidence)
    t = np.asarray(t, float)
    arrays = [np.asarray(a, float) for a in (c, c_pt, c_st)]
    if t.ndim != 1 or len(t) < 3 or any(a.shape != t.shape for a in arrays):
        raise InputError("identify: t, c, c_pt, c_st must be 1-D arrays of equal length >= 3")
    if not (np.all(np.diff(t) > 0) and all(np.all(np.isfinite(a)) for a in arrays)):
        raise InputError("identify: time must increase and every sample be finite")
    T = np.broadcast_to(np.asarray(time_scale, float), t.shape)
    if not np.all(T > 0):
        raise InputError("identify: time_scale must be positive")
    names = list(fit)
    bad = [n for n in names if n not in ("tau", "gain")]
    if bad or not names:
        raise InputError(f"identify: time-history fit parameters are tau and gain, not {', '.join(bad) or '(none)'}")
    c, c_pt, c_st = arrays
    vb0 = c_st - c_pt
    guess = {"tau": 5.0, "gain": 1.0} | dict(x0 or {})
    fixed = {n: guess[n] for n in ("tau", "gain") if n not in names}
    p0 = np.array([guess[n] for n in names])
    lo = np.array([1e-6 if n == "tau" else -np.inf for n in names])

    def resid(theta):
        par = dict(fixed)
        par.update(zip(names, theta))
        return simulate_channel(t, c_pt, vb0, T, par["tau"], par["gain"]) - c

    res = least_squares(resid, p0, bounds=(lo, np.inf), x_scale="jac")
    return _finish(res, names, fixed, len(t), confidence, "time history gk")


def harmonics_from_rig_csv(path, coef: str) -> dict:
    """k, amplitude, in/out-of-phase derivatives of ``coef`` from a rig CSV (whole analysed cycles).

    The CSV is the one ``pyjsb-highalpha rig`` writes (columns ``time-sec``,
    ``alpha-deg``, the coefficient, ``k``, ``time-scale-sec``).
    """
    path = Path(path)
    if not path.is_file():
        raise InputError(f"identify: no file {path}")
    with path.open() as f:
        header = f.readline().strip().split(",")
    need = ["time-sec", "alpha-deg", coef, "k", "time-scale-sec"]
    missing = [n for n in need if n not in header]
    if missing:
        raise InputError(f"identify: {path}: missing column(s) {', '.join(missing)} (is it a rig CSV?)")
    data = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    col = {n: data[:, header.index(n)] for n in need}
    k = float(col["k"][0])
    w = k / float(col["time-scale-sec"][0])
    t = col["time-sec"]
    s, co = np.sin(w * t), np.cos(w * t)
    da = 2.0 * np.mean(np.radians(col["alpha-deg"]) * s)
    if not da > 0:
        raise InputError(f"identify: {path}: alpha has no sin(wt) component")
    c = col[coef]
    return {"k": k, "amp_rad": da, "in_phase": 2.0 * np.mean(c * s) / da, "out_phase": 2.0 * np.mean(c * co) / (k * da)}


def fit_rig_files(paths, coef: str, *, model: str = "gk", fit=None, fixed=None, confidence: float = 0.95) -> FitResult:
    """:func:`fit_harmonic` on rig CSVs recorded at several reduced frequencies."""
    hs = [harmonics_from_rig_csv(p, coef) for p in paths]
    r = fit_harmonic([h["k"] for h in hs], [h["in_phase"] for h in hs], [h["out_phase"] for h in hs],
                     model=model, fit=fit, fixed=fixed, confidence=confidence)
    r.extra["harmonics"] = hs
    return r


# ------------------------------------------------------------------ CLI
def add_arguments(parser) -> None:
    parser.add_argument("files", nargs="+", help="rig CSVs at several k (harmonic fit), or one time-history CSV with --history")
    parser.add_argument("--coef", required=True, help="coefficient column (Cm, CZ, ...)")
    parser.add_argument("--model", choices=sorted(_MODELS), default="gk", help="frequency-response model (harmonic fit)")
    parser.add_argument("--fit", nargs="+", default=None, metavar="PAR", help="parameters to fit (default: all but cadot)")
    parser.add_argument("--fix", action="append", default=[], metavar="PAR=VALUE", help="hold a parameter at a value")
    parser.add_argument("--history", action="store_true",
                        help="time-history fit: columns time-sec, COEF, --pt COL, --static COL, --time-scale COL|VALUE")
    parser.add_argument("--pt", default=None, help="column of C_pt along the record (--history)")
    parser.add_argument("--static", default=None, help="column of C_st along the record (--history)")
    parser.add_argument("--time-scale", default="time-scale-sec", help="column or value of cbar/(2V), s (--history)")
    parser.add_argument("--confidence", type=float, default=0.95)
    parser.add_argument("--out", default=None, help="CSV of the estimates")


def command(args) -> int:
    from pyjsb_highalpha.core.settings import parse_set

    fixed = parse_set(args.fix)
    if args.history:
        if len(args.files) != 1 or not args.pt or not args.static:
            raise InputError("identify --history needs exactly one CSV and --pt COL --static COL")
        path = Path(args.files[0])
        if not path.is_file():
            raise InputError(f"identify: no file {path}")
        header = path.open().readline().strip().split(",")
        data = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)

        def col(name):
            if name not in header:
                raise InputError(f"identify: {path}: no column {name!r}")
            return data[:, header.index(name)]

        try:
            ts = float(args.time_scale)
        except ValueError:
            ts = col(args.time_scale)
        res = fit_time_history(col("time-sec"), col(args.coef), col(args.pt), col(args.static), ts,
                               fit=args.fit or ("tau", "gain"), x0=fixed or None, confidence=args.confidence)
    else:
        if len(args.files) < 2:
            raise InputError("identify: a harmonic fit needs rig CSVs at two or more reduced frequencies")
        res = fit_rig_files(args.files, args.coef, model=args.model, fit=args.fit, fixed=fixed, confidence=args.confidence)
    print(res.report())
    if args.out:
        res.to_csv(args.out)
        print(f"wrote {args.out}")
    return 0
