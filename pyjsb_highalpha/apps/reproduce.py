"""Regenerate the paper's figures from the project's scripts.

A registry (:data:`FIGURES`) maps each figure of Goman, Khramtsovsky & Shapiro
(TsAGI 2001) within the project's scope to the script that flies it, the plot
layout, a caption template and the metrics it quotes.  ``pyjsb-highalpha
reproduce FIGURE|all --out DIR`` runs the scripts, writes ``DIR/<id>.png``, a
caption ``DIR/<id>.md`` that states what the figure shows with the figures
measured from the run (:mod:`pyjsb_highalpha.analysis.metrics`), and the recorded CSVs.

Registered figures
------------------
* ``fig13`` -- flat spin (``flat_spin``) at one yaw asymmetry, recovery attempted
  with conventional anti-spin controls only (rocking inhibited) and with pitch
  rocking from the recovery time: overlaid time histories.
* ``fig14`` -- time to recover against the yaw-asymmetry amplitude
  ``aero/asymmetry/cn0`` = 0 ... 0.15, with and without pitch rocking
  (:func:`sweep_recovery_time` on ``flat_spin``); the caption gives the
  asymmetry beyond which conventional recovery fails.
* ``fig16`` -- 3-D trajectory of the Cobra (``cobra``) with time markers.
* ``fig17`` -- deep-stall departure and recovery by rocking (``deep_stall``).
* ``fig18`` -- flat-spin departure, failed conventional recovery, recovery by
  rocking (``flat_spin``).
* ``fig19`` -- Cobra time history (``cobra``).

Contract with the scripts
-------------------------
A scenario script states when its recovery action starts by declaring
``<property value="T">systems/pilot/recovery-start-s</property>`` in its
``<run>`` section (and may use it in its event conditions); the time to recover
is measured from there.  Without it, the first entry of the recorded SPRS mode
into 2 or 3 is used (:func:`pyjsb_highalpha.analysis.metrics.flight_metrics`).
Variants switch pitch rocking through the spin-recovery system's properties:
``systems/sprs/rocking-inhibit`` = 1 (no rocking, whatever the script does) and
``systems/sprs/rocking-start-s`` = T (rocking from T until alpha falls below
``systems/sprs/exit-alpha-deg``).

Runs go through a *runner*, ``runner(script_path, overrides) -> source``
returning anything :func:`pyjsb_highalpha.analysis.metrics.load_table` reads; the
default runs ``pyjsb_highalpha.Simulation.from_script(path).run()`` with the
overrides applied before the run.  Tests inject their own.
"""
from __future__ import annotations

import csv
import math
import string
import sys
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable, Mapping, Sequence

import numpy as np

from pyjsb_highalpha.core.progress import STDERR
from pyjsb_highalpha.core.errors import HighAlphaError, InputError, ModelLoadError
from pyjsb_highalpha.analysis.metrics import FlightMetrics, NormalBand, flight_metrics, format_metrics, load_table
from pyjsb_highalpha.core.paths import ROOT, find_script
from pyjsb_highalpha.core.properties import declare

__all__ = [
    "FigureSpec",
    "FigureOutput",
    "SweepResult",
    "FIGURES",
    "register_figure",
    "recovery_start_from_script",
    "default_runner",
    "run_figure",
    "sweep_recovery_time",
    "plot_sweep",
    "reproduce",
    "add_arguments",
    "command",
]

RECOVERY_PROP = "systems/pilot/recovery-start-s"
#: properties of systems/spin-recovery.xml that the variants set (bounds checked by the runner's --set)
ROCK_INHIBIT = str(declare("systems/sprs/rocking-inhibit", "1", "1 = no pitch rocking at all (spin-recovery.xml)",
                           (0.0, 1.0), owner="reproduce"))
ROCK_START = str(declare("systems/sprs/rocking-start-s", "s",
                         "scheduled pitch rocking start time, -1 = none (spin-recovery.xml)", (-1.0, 1.0e6),
                         owner="reproduce"))
CN0 = "aero/asymmetry/cn0"
#: symbolic override value: replaced by the figure's recovery start time, s
AT_RECOVERY = "recovery-start"

Runner = Callable[[Path, Mapping[str, float]], object]


@dataclass(frozen=True)
class FigureSpec:
    """One reproducible figure.

    Attributes
    ----------
    id : str
        Registry key, e.g. ``"fig19"``.
    title : str
        Figure title.
    script : str
        Script name in ``scripts/`` (or a path).
    kind : {"time-history", "trajectory", "compare", "sweep"}
    layout : str
        Plot layout of :mod:`pyjsb_highalpha.io.plots._all` (not used by sweeps).
    caption : str
        Caption template; ``{field}`` of :class:`FlightMetrics` (or, for sweeps,
        ``{cn0_fail}``, ``{values}``) are filled from the measured run; ``None``
        values print as ``n/a``.
    metrics : tuple of str
        :class:`FlightMetrics` fields tabulated under the caption.
    overrides : mapping
        Properties set before the run (all variants).
    variants : tuple of (label, mapping)
        For ``compare`` and ``sweep``: the runs to overlay / the curves.
        A value :data:`AT_RECOVERY` stands for the recovery start time.
    sweep_property : str
        Property swept (``sweep``).
    sweep_values : tuple of float
    recovery_start_s : float, optional
        Overrides the script's declared recovery time.
    """

    id: str
    title: str
    script: str
    kind: str
    layout: str
    caption: str
    metrics: tuple[str, ...] = ()
    overrides: Mapping[str, float] = field(default_factory=dict)
    variants: tuple[tuple[str, Mapping[str, object]], ...] = ()
    sweep_property: str = CN0
    sweep_values: tuple[float, ...] = ()
    recovery_start_s: float | None = None


@dataclass
class FigureOutput:
    """What :func:`run_figure` produced: files and measured metrics."""

    id: str
    image: Path
    caption_file: Path
    caption: str
    metrics: dict[str, FlightMetrics]
    csv_files: list[Path]
    sweep: "SweepResult | None" = None


@dataclass
class SweepResult:
    """Time to recover over a property sweep, one row per (variant, value).

    Attributes
    ----------
    property : str
    rows : list of dict
        Keys ``variant``, ``value``, ``recovered``, ``time_to_recover_s``,
        ``spin_rate_deg_s``, ``final_state``, ``error`` (message of a failed run).
    """

    property: str
    rows: list[dict]

    def variants(self) -> list[str]:
        return list(dict.fromkeys(r["variant"] for r in self.rows))

    def curve(self, variant: str) -> tuple[np.ndarray, np.ndarray]:
        """Values and times to recover (NaN where not recovered or failed) of one variant."""
        rs = [r for r in self.rows if r["variant"] == variant]
        x = np.array([r["value"] for r in rs], dtype=float)
        y = np.array([r["time_to_recover_s"] if r["time_to_recover_s"] is not None else np.nan for r in rs])
        return x, y

    def first_failure(self, variant: str) -> float | None:
        """Smallest swept value beyond which every run of ``variant`` failed to recover."""
        rs = sorted((r for r in self.rows if r["variant"] == variant and not r["error"]), key=lambda r: r["value"])
        fail = None
        for r in reversed(rs):
            if r["recovered"]:
                break
            fail = r["value"]
        return fail

    def to_pandas(self):
        import pandas as pd

        return pd.DataFrame(self.rows)

    def to_csv(self, path) -> None:
        keys = ["variant", "value", "recovered", "time_to_recover_s", "spin_rate_deg_s", "final_state", "error"]
        with open(path, "w", newline="") as fh:
            w = csv.DictWriter(fh, fieldnames=keys)
            w.writeheader()
            for r in self.rows:
                w.writerow({k: ("" if r.get(k) is None else r.get(k)) for k in keys})


FIGURES: dict[str, FigureSpec] = {}


def register_figure(spec: FigureSpec) -> FigureSpec:
    """Add (or replace) a figure in :data:`FIGURES`."""
    if spec.kind not in ("time-history", "trajectory", "compare", "sweep"):
        raise ValueError(f"figure {spec.id}: unknown kind {spec.kind!r}")
    FIGURES[spec.id] = spec
    return spec


_NO_ROCK = {ROCK_INHIBIT: 1.0}
_ROCK = {ROCK_START: AT_RECOVERY}

register_figure(FigureSpec(
    "fig13", "Flat spin at Cn0 = 0.12: conventional recovery vs pitch rocking", "flat_spin", "compare", "compare",
    "Flat spin of f16ha with yaw asymmetry Cn0 = 0.12 (script flat_spin). From the recovery time "
    "{recovery_start_s:.1f} s the anti-spin controls are applied alone (rocking inhibited) or with pitch "
    "rocking, the tail driven in phase with the pitch rate. Times to recover: {ttr_by_variant}.",
    ("spin_rate_deg_s", "spin_turns", "time_to_recover_s", "altitude_loss_ft", "final_state"),
    overrides={CN0: 0.12},
    variants=(("conventional only", _NO_ROCK), ("with pitch rocking", _ROCK))))
register_figure(FigureSpec(
    "fig14", "Time to recover from the flat spin against yaw asymmetry", "flat_spin", "sweep", "",
    "Time from the recovery action to the normal band (held {hold_s:g} s) against the yaw-asymmetry amplitude "
    "Cn0 (aero/asymmetry/cn0 = {values}) on the flat_spin script, with conventional anti-spin controls only "
    "and with pitch rocking. Conventional recovery fails from Cn0 = {cn0_fail} on; with rocking the first "
    "failure is at Cn0 = {cn0_fail_rocking}.",
    variants=(("conventional only", _NO_ROCK), ("with pitch rocking", _ROCK)),
    sweep_values=tuple(np.round(np.linspace(0.0, 0.15, 16), 4).tolist())))
register_figure(FigureSpec(
    "fig16", "Cobra manoeuvre: 3-D trajectory", "cobra", "trajectory", "trajectory",
    "Trajectory of the Cobra (script cobra) from H0 = {initial_altitude_ft:.0f} ft with time markers and "
    "attitude glyphs: alpha peaks at {peak_alpha_deg:.1f} deg, the speed drops by {speed_loss_fps:.0f} ft/s "
    "and the heading changes by only {heading_change_deg:+.1f} deg; altitude change {altitude_change_ft:+.0f} ft.",
    ("peak_alpha_deg", "speed_loss_fps", "heading_change_deg", "altitude_change_ft")))
register_figure(FigureSpec(
    "fig17", "Deep stall with aft cg and its recovery by pitch rocking", "deep_stall", "time-history", "paper",
    "Departure into a locked-in deep stall with the cg aft (script deep_stall): alpha reaches "
    "{peak_alpha_deg:.1f} deg, the deep-stall criterion holds from {deep_stall_detection_time_s:.1f} s with the "
    "tail at full nose-down; pitch rocking from {recovery_start_s:.1f} s recovers in {time_to_recover_s:.1f} s "
    "with an altitude loss of {altitude_loss_ft:.0f} ft. Final state: {final_state}.",
    ("peak_alpha_deg", "deep_stall_detection_time_s", "time_above_alpha_s", "time_to_recover_s",
     "altitude_loss_ft", "final_state")))
register_figure(FigureSpec(
    "fig18", "Flat spin with yaw asymmetry, failed conventional recovery, recovery by rocking", "flat_spin",
    "time-history", "paper",
    "Flat-spin departure with yaw asymmetry (script flat_spin): the spin criterion holds from "
    "{spin_detection_time_s:.1f} s, {spin_direction} spin at {spin_rate_deg_s:.0f} deg/s mean yaw rate, "
    "{spin_turns:.1f} turns; from {recovery_start_s:.1f} s the recovery takes {time_to_recover_s:.1f} s, "
    "altitude lost {altitude_loss_ft:.0f} ft. Final state: {final_state}.",
    ("spin_detection_time_s", "spin_rate_deg_s", "spin_turns", "time_to_recover_s", "altitude_loss_ft",
     "final_state")))
register_figure(FigureSpec(
    "fig19", "Cobra manoeuvre: time history", "cobra", "time-history", "paper",
    "Cobra from H0 = {initial_altitude_ft:.0f} ft, V0 = {initial_speed_fps:.0f} ft/s (script cobra), limiter "
    "overridden: full aft stick then forward. Alpha peaks at {peak_alpha_deg:.1f} deg at "
    "{time_of_peak_alpha_s:.2f} s and stays above 30 deg for {time_above_alpha_s:.2f} s; speed loss "
    "{speed_loss_fps:.0f} ft/s; heading change {heading_change_deg:+.1f} deg. Final state: {final_state}.",
    ("peak_alpha_deg", "time_above_alpha_s", "speed_loss_fps", "heading_change_deg", "altitude_change_ft",
     "final_state")))


# --------------------------------------------------------------------------- running
def recovery_start_from_script(path) -> float | None:
    """The value the script declares for ``systems/pilot/recovery-start-s``, s (``None`` if absent)."""
    try:
        tree = ET.parse(path)
    except ET.ParseError as exc:
        raise ModelLoadError(f"script {path}: {exc}") from None
    for p in tree.getroot().iter("property"):
        if (p.text or "").strip() == RECOVERY_PROP:
            try:
                return float(p.get("value", "nan"))
            except ValueError:
                raise InputError(f"script {path}: {RECOVERY_PROP} value {p.get('value')!r} is not a number") from None
    return None


def default_runner(script: Path, overrides: Mapping[str, float]):
    """Run ``script`` through :class:`pyjsb_highalpha.Simulation` with ``overrides`` set before the run.

    Returns the runner's ``Result`` (a diverged run is returned too, with
    ``status == "diverged"``; :func:`sweep_recovery_time` counts it as failed).
    """
    from pyjsb_highalpha import Simulation

    return Simulation.from_script(script, set=dict(overrides)).run()


def _diverged(res) -> str:
    """The error message of a diverged ``Result`` ('' for completed runs and plain tables)."""
    if getattr(res, "ok", True) is False:
        return str(getattr(res, "error", "") or getattr(res, "status", "diverged"))
    return ""


def _resolve(overrides: Mapping[str, object], t_rec: float | None, fig_id: str) -> dict[str, float]:
    out = {}
    for k, v in overrides.items():
        if v == AT_RECOVERY:
            if t_rec is None:
                raise InputError(f"{fig_id}: variant needs the recovery time, but the script declares no "
                                 f"{RECOVERY_PROP}")
            v = t_rec
        out[k] = float(v)
    return out


class _SafeFormatter(string.Formatter):
    def format_field(self, value, format_spec):
        if value is None or (isinstance(value, float) and math.isnan(value)):
            return "n/a"
        return super().format_field(value, format_spec)


def _caption(template: str, values: Mapping) -> str:
    return _SafeFormatter().vformat(template, (), dict(values))


def _progress(i: int, n: int, label: str, stream) -> None:
    if stream is None:
        return
    width = 24
    done = int(width * i / n) if n else width
    bar = "#" * done + "." * (width - done)
    end = "\n" if (i == n or not getattr(stream, "isatty", lambda: False)()) else ""
    stream.write(f"\r[{bar}] {i}/{n} {label}"[:120] + end)
    stream.flush()


def sweep_recovery_time(script, values: Sequence[float], variants, *, prop: str = CN0,
                        runner: Runner | None = None, recovery_start_s: float | None = None,
                        overrides: Mapping[str, float] | None = None, progress=STDERR,
                        root: Path = ROOT, csv_dir: Path | None = None) -> SweepResult:
    """Time to recover for each value of ``prop`` and each variant.

    Parameters
    ----------
    script : str or path
        Scenario script (``flat_spin`` for the paper's Fig. 14).
    values : sequence of float
        Values of ``prop`` (e.g. Cn0 from 0 to 0.15).
    variants : sequence of (label, overrides)
        One curve each; an override value :data:`AT_RECOVERY` is replaced by
        the recovery time.
    prop : str
        Swept property.
    runner : callable, optional
        ``runner(script_path, overrides) -> source`` (default :func:`default_runner`).
    recovery_start_s : float, optional
        Recovery action time, s (default: declared by the script).
    overrides : mapping, optional
        Properties set in every run.
    progress : file or None
        Progress bar stream (stderr by default; ``None`` for silence).
    csv_dir : path, optional
        Write each run's record there (when the source has ``to_csv``).

    Returns
    -------
    SweepResult
        A run that raises is recorded with its one-line error and the sweep goes on.
    """
    runner = runner or default_runner
    path = find_script(script, root)
    t_rec = recovery_start_s if recovery_start_s is not None else recovery_start_from_script(path)
    vals = [float(v) for v in values]
    if not vals:
        raise InputError("sweep: no values to sweep")
    jobs = [(label, ov, v) for label, ov in variants for v in vals]
    rows = []
    for i, (label, ov, v) in enumerate(jobs):
        _progress(i, len(jobs), f"{prop} = {v:g} {label}", progress)
        row = dict(variant=label, value=v, recovered=False, time_to_recover_s=None, spin_rate_deg_s=None,
                   final_state="", error="")
        try:
            res = runner(path, {**(overrides or {}), **_resolve(ov, t_rec, "sweep"), prop: v})
            if _diverged(res):
                raise HighAlphaError(_diverged(res))
            m = flight_metrics(res, recovery_start_s=t_rec)
            row.update(recovered=bool(m.recovered), time_to_recover_s=m.time_to_recover_s,
                       spin_rate_deg_s=m.spin_rate_deg_s, final_state=m.final_state)
            if csv_dir is not None and hasattr(res, "to_csv"):
                safe = label.replace(" ", "-")
                res.to_csv(Path(csv_dir) / f"{path.stem}-{safe}-{prop.split('/')[-1]}-{v:g}.csv")
        except KeyboardInterrupt:
            raise
        except Exception as exc:                       # a failing case must not end the sweep
            row["error"] = " ".join(f"{type(exc).__name__}: {exc}".split())[:300]
        rows.append(row)
    _progress(len(jobs), len(jobs), "done", progress)
    return SweepResult(prop, rows)


def plot_sweep(sweep: SweepResult, out=None, *, title: str | None = None, xlabel: str = "$C_{n0}$",
               record_s: float | None = None):
    """Time to recover against the swept value, one curve per variant; failures marked with x."""
    import matplotlib

    from pyjsb_highalpha.io.plots._all import _LINE_STYLES, _STYLE

    with matplotlib.rc_context(_STYLE):
        from matplotlib.figure import Figure

        fig = Figure(figsize=(5.5, 3.8), dpi=120)
        ax = fig.add_subplot()
        ymax = 1.0
        curves = {v: sweep.curve(v) for v in sweep.variants()}
        for x, y in curves.values():
            if np.any(np.isfinite(y)):
                ymax = max(ymax, float(np.nanmax(y)))
        top = record_s if record_s is not None else 1.15 * ymax
        for j, (label, (x, y)) in enumerate(curves.items()):
            color, ls = _LINE_STYLES[j % len(_LINE_STYLES)]
            ax.plot(x, y, color=color, ls=ls, marker="o", ms=4, label=label)
            err = np.array([bool(r["error"]) for r in sweep.rows if r["variant"] == label])
            fail = ~np.isfinite(y) & ~err
            if np.any(fail):
                ax.plot(x[fail], np.full(int(fail.sum()), top), color=color, ls="none", marker="x", ms=7,
                        label=f"{label}: not recovered")
            if np.any(err):
                ax.plot(x[err], np.full(int(err.sum()), top), color=color, ls="none", marker="s", ms=6,
                        mfc="none", label=f"{label}: run failed")
        ax.set_xlabel(xlabel)
        ax.set_ylabel("time to recover, s")
        ax.set_ylim(bottom=0)
        ax.legend(loc="best")
        if title:
            ax.set_title(title)
        fig.tight_layout()
        if out is not None:
            fig.savefig(out)
    return fig


def _metrics_table(metrics: Mapping[str, FlightMetrics], names: Sequence[str]) -> str:
    if not names:
        return ""
    labels = list(metrics)
    lines = ["| metric | " + " | ".join(labels) + " |", "|---|" + "---|" * len(labels)]
    for n in names:
        cells = []
        for lab in labels:
            v = getattr(metrics[lab], n)
            cells.append("n/a" if v is None else (f"{v:.4g}" if isinstance(v, float) else str(v)))
        lines.append(f"| {n} | " + " | ".join(cells) + " |")
    return "\n".join(lines)


def run_figure(spec: FigureSpec | str, out_dir, *, runner: Runner | None = None, progress=STDERR,
               root: Path = ROOT, sweep_values: Sequence[float] | None = None, echo=None) -> FigureOutput:
    """Run one registered figure: image, caption (``.md``) and CSV records in ``out_dir``.

    Parameters
    ----------
    spec : FigureSpec or str
        The figure or its id in :data:`FIGURES`.
    out_dir : path
        Created if needed.
    runner : callable, optional
        See :func:`default_runner`.
    progress : file or None
        Progress stream of sweeps.
    root : path
        JSBSim root whose ``scripts/`` holds the script.
    sweep_values : sequence of float, optional
        Replace the figure's sweep values (quicker previews).
    echo : file, optional
        Where to print the metrics text (``format_metrics``).
    """
    from pyjsb_highalpha.io.plots._all import plot_compare, plot_time_history, plot_trajectory_3d

    if isinstance(spec, str):
        if spec not in FIGURES:
            raise InputError(f"unknown figure {spec!r} (registered: {', '.join(FIGURES)})")
        spec = FIGURES[spec]
    runner = runner or default_runner
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    path = find_script(spec.script, root)
    t_rec = spec.recovery_start_s if spec.recovery_start_s is not None else recovery_start_from_script(path)
    image = out_dir / f"{spec.id}.png"
    metrics: dict[str, FlightMetrics] = {}
    csvs: list[Path] = []
    sweep = None
    values: dict = {}
    if spec.kind == "sweep":
        sweep = sweep_recovery_time(path, sweep_values if sweep_values is not None else spec.sweep_values,
                                    spec.variants, prop=spec.sweep_property, runner=runner,
                                    recovery_start_s=t_rec, overrides=spec.overrides, progress=progress,
                                    root=root)
        plot_sweep(sweep, image, title=spec.title)
        sweep_csv = out_dir / f"{spec.id}-sweep.csv"
        sweep.to_csv(sweep_csv)
        csvs.append(sweep_csv)
        labels = sweep.variants()
        fails = [sweep.first_failure(v) for v in labels]
        values.update(values=", ".join(f"{v:g}" for v in sorted({r["value"] for r in sweep.rows})),
                      cn0_fail=_none_or(fails[0], "none in the range"),
                      cn0_fail_rocking=_none_or(fails[1] if len(fails) > 1 else None, "none in the range"),
                      hold_s=NormalBand().hold_s)
        table = "| variant | value | recovered | time to recover, s | error |\n|---|---|---|---|---|\n" + "\n".join(
            f"| {r['variant']} | {r['value']:g} | {r['recovered']} | "
            f"{'n/a' if r['time_to_recover_s'] is None else format(r['time_to_recover_s'], '.2f')} | {r['error']} |"
            for r in sweep.rows)
    else:
        runs = spec.variants if spec.kind == "compare" else (("run", {}),)
        sources = []
        for label, ov in runs:
            try:
                res = runner(path, {**spec.overrides, **_resolve(ov, t_rec, spec.id)})
            except (HighAlphaError, KeyboardInterrupt):
                raise
            except Exception as exc:                   # JSBSim errors (trim failure, ...): one line
                msg = " ".join(str(exc).split())
                raise HighAlphaError(f"{spec.id}: running {path.name} failed: {type(exc).__name__}: {msg}") from None
            tab = load_table(res)
            m = flight_metrics(tab, recovery_start_s=t_rec)
            if _diverged(res):
                m.notes.append(f"run stopped early: {_diverged(res)}")
            metrics[label] = m
            sources.append(tab)
            csv_path = out_dir / (f"{spec.id}.csv" if len(runs) == 1 else f"{spec.id}-{label.replace(' ', '-')}.csv")
            _write_table(tab, csv_path)
            csvs.append(csv_path)
            if echo is not None:
                print(format_metrics(m, title=f"{spec.id} {label} ({path.name})"), file=echo)
        if spec.kind == "trajectory":
            plot_trajectory_3d(sources[0], image, title=spec.title)
        elif spec.kind == "compare":
            plot_compare(sources, image, labels=list(metrics), title=spec.title, layout=spec.layout)
        else:
            plot_time_history(sources[0], layout=spec.layout, out=image, title=spec.title)
        first = next(iter(metrics.values()))
        values.update(first.to_dict())
        values["ttr_by_variant"] = "; ".join(
            f"{lab}: {'not recovered' if m.time_to_recover_s is None else f'{m.time_to_recover_s:.1f} s'}"
            for lab, m in metrics.items())
        table = _metrics_table(metrics, spec.metrics)
    caption = _caption(spec.caption, values)
    for lab, m in metrics.items():
        caption += "".join(f" ({lab}: {n}.)" for n in m.notes if n.startswith("run stopped"))
    over = ", ".join(f"{k} = {v:g}" for k, v in spec.overrides.items()) or "none"
    text = (f"# {spec.id}: {spec.title}\n\n{caption}\n\n{table}\n\n"
            f"Script: `{path.name}`; overrides: {over}; recovery start: "
            f"{'n/a' if t_rec is None else f'{t_rec:g} s'}.\n")
    cap_file = out_dir / f"{spec.id}.md"
    cap_file.write_text(text)
    return FigureOutput(spec.id, image, cap_file, caption, metrics, csvs, sweep)


def _none_or(v, text):
    return text if v is None else f"{v:g}"


def _write_table(tab: Mapping[str, np.ndarray], path: Path) -> None:
    names = list(tab)
    np.savetxt(path, np.column_stack([tab[n] for n in names]), delimiter=",", header=",".join(names),
               comments="", fmt="%.10g")


def reproduce(figures: Sequence[str], out_dir, *, runner: Runner | None = None, progress=STDERR,
              root: Path = ROOT, echo=None) -> list[FigureOutput]:
    """Run several figures (``["all"]`` for every registered one), collecting outputs."""
    ids = list(FIGURES) if list(figures) == ["all"] else list(figures)
    unknown = [f for f in ids if f not in FIGURES]
    if unknown:
        raise InputError(f"unknown figure(s) {', '.join(unknown)} (registered: {', '.join(FIGURES)})")
    return [run_figure(f, out_dir, runner=runner, progress=progress, root=root, echo=echo) for f in ids]


# --------------------------------------------------------------------------- CLI
def add_arguments(parser) -> None:
    """Arguments of ``pyjsb-highalpha reproduce``."""
    parser.add_argument("figures", nargs="*", default=["all"], metavar="FIGURE",
                        help=f"figure ids ({', '.join(FIGURES)}) or 'all' (default)")
    parser.add_argument("--out", default="figures", metavar="DIR", help="output folder (default: figures)")
    parser.add_argument("--list", action="store_true", help="list the registered figures and exit")


def command(args) -> int:
    """Run ``pyjsb-highalpha reproduce``."""
    if args.list:
        for f in FIGURES.values():
            print(f"{f.id:7s} {f.kind:13s} {f.script:12s} {f.title}")
        return 0
    outs = reproduce(args.figures or ["all"], args.out, echo=sys.stdout)
    for o in outs:
        print(f"{o.id}: {o.image} ({o.caption_file.name})")
        print(f"  {o.caption}")
    return 0
