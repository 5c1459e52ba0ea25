"""Statistics of replicated flights: median, quartiles and fraction recovered per (variant, value).

A replicate that did not recover has an infinite time to recover: the
quartiles are taken over all completed replicates with those as ``+inf``, so
a median is finite only when more than half the replicates recovered
(``numpy.quantile``, ``method="inverted_cdf"``: every quartile is the time
of one replicate).  Replicates whose run failed (status other than ``ok``)
are counted apart and left out.

Examples
--------
>>> recs = [{"variant": "a", "v": 0.1, "status": "ok", "recovered": r, "time_to_recover_s": t}
...         for r, t in [(True, 10.0), (True, 20.0), (True, 30.0), (False, None)]]
>>> e = ensemble_stats(recs, "v")
>>> e.rows[0]["median_s"], e.rows[0]["q3_s"], e.rows[0]["fraction_recovered"]
(20.0, 30.0, 0.75)
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from pyjsb_highalpha.core.criteria import failing_from
from pyjsb_highalpha.core.errors import InputError
from pyjsb_highalpha.core.results import TableResult, column

__all__ = ["EnsembleResult", "ensemble_stats"]


@dataclass
class EnsembleResult(TableResult):
    """One row per (variant, value): replicate counts, quartiles of the time to recover, fraction recovered.

    Attributes
    ----------
    property : str
        The swept property (the ``value`` column).
    rows : list of dict
        Keys ``variant``, ``value``, ``n`` (completed replicates), ``n_failed``
        (runs that failed), ``n_recovered``, ``fraction_recovered`` (0..1),
        ``q1_s``, ``median_s``, ``q3_s`` (s from the recovery action; ``inf``
        when that quartile did not recover).
    """

    property: str
    rows: list

    #: columns in CSV order
    COLUMNS = ("variant", "value", "n", "n_failed", "n_recovered", "fraction_recovered", "q1_s", "median_s", "q3_s")

    def as_dict(self) -> dict[str, np.ndarray]:
        """The rows as columns (:attr:`COLUMNS`).

        Returns
        -------
        dict of str to numpy.ndarray
        """
        return {c: column([r[c] for r in self.rows]) for c in self.COLUMNS}

    def variants(self) -> list[str]:
        """Variant labels in order of first appearance.

        Returns
        -------
        list of str
        """
        return list(dict.fromkeys(r["variant"] for r in self.rows))

    def row(self, variant: str, value: float) -> dict:
        """The row of one variant at one value.

        Parameters
        ----------
        variant : str
            Variant label.
        value : float
            Swept value.

        Returns
        -------
        dict
        """
        for r in self.rows:
            if r["variant"] == variant and math.isclose(r["value"], value, abs_tol=1e-12):
                return r
        raise InputError(f"ensemble: no row for {variant!r} at {value:g}")

    def fails_from(self, variant: str) -> float | None:
        """The smallest value from which the variant fails in more than half the replicates, at every larger value too.

        Failing in more than half means a fraction recovered below 0.5.

        Parameters
        ----------
        variant : str
            Variant label.

        Returns
        -------
        float or None
            ``None`` when it recovers in at least half the replicates at the largest value.
        """
        rows = sorted((r for r in self.rows if r["variant"] == variant), key=lambda r: r["value"])
        return failing_from([r["value"] for r in rows], [bool(r["n"]) and r["fraction_recovered"] < 0.5 for r in rows])

    def table_md(self) -> str:
        """A Markdown table of the rows (times in s, 1 decimal; ``n/r`` for a quartile not recovered).

        Returns
        -------
        str
        """
        def fmt(v):
            return "n/r" if math.isinf(v) else ("n/a" if math.isnan(v) else f"{v:.1f}")

        lines = ["| variant | Cn0 | n | recovered | fraction | q1, s | median, s | q3, s | failed runs |",
                 "|---|---|---|---|---|---|---|---|---|"]
        for r in self.rows:
            lines.append(f"| {r['variant']} | {r['value']:g} | {r['n']} | {r['n_recovered']} | "
                         f"{r['fraction_recovered']:.2f} | {fmt(r['q1_s'])} | {fmt(r['median_s'])} | "
                         f"{fmt(r['q3_s'])} | {r['n_failed']} |")
        return "\n".join(lines)

    def plot(self, out=None, **kwargs):
        """Draw the ensemble (:func:`pyjsb_highalpha.io.plots.ensemble.plot_ensemble`).

        Parameters
        ----------
        out : str or pathlib.Path, optional
            Image file.
        **kwargs
            ``title``, ``xlabel``, ``top_s``, ``xlim`` of :func:`~pyjsb_highalpha.io.plots.ensemble.plot_ensemble`.

        Returns
        -------
        matplotlib.figure.Figure
        """
        from pyjsb_highalpha.io.plots.ensemble import plot_ensemble

        return plot_ensemble(self.as_dict(), out, **kwargs)


def _quartiles(times: list[float]) -> tuple[float, float, float]:
    if not times:
        return math.nan, math.nan, math.nan
    a = np.array(times, dtype=float)
    q = np.quantile(a, [0.25, 0.5, 0.75], method="inverted_cdf")
    return float(q[0]), float(q[1]), float(q[2])


def ensemble_stats(records, prop: str, *, variant_key: str = "variant") -> EnsembleResult:
    """Group case records by (variant, ``prop``) and take the replicate statistics.

    Parameters
    ----------
    records : iterable of dict
        Case records (:func:`pyjsb_highalpha.batch.run.run_case`) with
        ``status``, ``recovered`` and ``time_to_recover_s`` (s).
    prop : str
        The swept property (a key of the records).
    variant_key : str
        Key of the variant label.

    Returns
    -------
    EnsembleResult
        Rows in order of first appearance of the variant, then increasing value.
    """
    groups: dict = {}
    for r in records:
        if prop not in r:
            raise InputError(f"ensemble: record {r.get('case_id', '?')} has no {prop!r}")
        groups.setdefault((r[variant_key], float(r[prop])), []).append(r)
    rows = []
    for label in dict.fromkeys(k[0] for k in groups):
        for value in sorted(v for lab, v in groups if lab == label):
            rs = groups[(label, value)]
            ok = [r for r in rs if r.get("status") == "ok"]
            times = [float(r["time_to_recover_s"]) if r.get("recovered") and r.get("time_to_recover_s") is not None
                     else math.inf for r in ok]
            q1, med, q3 = _quartiles(times)
            n_rec = sum(1 for t in times if math.isfinite(t))
            rows.append(dict(variant=label, value=value, n=len(ok), n_failed=len(rs) - len(ok), n_recovered=n_rec,
                             fraction_recovered=n_rec / len(ok) if ok else math.nan, q1_s=q1, median_s=med, q3_s=q3))
    return EnsembleResult(prop, rows)
