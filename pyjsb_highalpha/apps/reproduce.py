"""Regenerate the paper's figures from the project's scripts.

A registry (:data:`FIGURES`) maps each figure of Goman, Khramtsovsky & Shapiro
(TsAGI 2001) within the project's scope to the script(s) that fly it, the plot
layout, a caption template and the metrics it quotes.  ``pyjsb-highalpha
reproduce FIGURE|all --out DIR`` (:mod:`pyjsb_highalpha.cli.reproduce`) runs
the scripts, writes the image(s) ``DIR/<id>*.png``, a caption ``DIR/<id>.md``
that states what the figure shows with the figures measured from the runs
(:mod:`pyjsb_highalpha.analysis.metrics`, computed from the runs in memory),
and the recorded CSVs.

Registered figures
------------------
* ``fig13`` -- flat spin (``flat_spin``) at one yaw asymmetry, recovery attempted
  with conventional anti-spin controls only (rocking inhibited) and with pitch
  rocking from the recovery action: overlaid time histories.
* ``fig14`` -- time to recover against the yaw-asymmetry amplitude
  ``aero/asymmetry/cn0`` = 0 ... 0.15, with and without pitch rocking
  (:func:`sweep_recovery_time` on ``flat_spin``); the caption lists, from the
  sweep's own rows, the values at which each variant fails.
* ``fig14-ensemble`` -- Fig. 14 as an ensemble (study ``fig14_ensemble`` of
  :mod:`pyjsb_highalpha.batch`): Cn0 = 0 ... 0.15 x {conventional, rocking} x 8
  replicates whose recovery action is drawn in 28-32 s from each case's seed;
  median and inter-quartile band of the time to recover and the fraction
  recovered (:func:`run_ensemble`; 256 flights, about 50 s on two cores).
* ``chute-map``, ``departure-map``, ``cobra-turbulence`` -- ``study`` figures
  (:func:`run_study_figure`, drawn by :mod:`pyjsb_highalpha.io.plots.maps`):
  the chute-sizing map (study ``chute_map``: canopy area x line length ->
  recovered or not and time to recover), the departure map (study
  ``departure_map``: cg x entry elevator stick -> attractor reached) and the
  turbulence Monte-Carlo of the Cobra (study ``cobra_turbulence``: spread of
  peak alpha, heading change and speed loss over 32 gust sequences).
* ``fig16`` -- 3-D tracks of the deep-stall and flat-spin flights of the
  training database (``scripts/training/td09_deep_stall_stick_forward`` with a
  marker every 5 s, ``td08_flat_spin_stick_forward`` every 10 s): ``fig16a.png``,
  ``fig16b.png``.
* ``fig17`` -- deep-stall departure and recovery by rocking (``deep_stall``).
* ``fig18`` -- flat-spin departure, failed conventional recovery, recovery by
  rocking (``flat_spin``).
* ``fig19`` -- the Cobra (``cobra``): time histories (``fig19.png``) and the
  3-D track with attitude glyphs (``fig19-track.png``).

Times to recover
----------------
Every time to recover is :func:`pyjsb_highalpha.core.criteria.time_to_recover`:
from the recovery action to the entry into the normal band that is then held
(:class:`~pyjsb_highalpha.analysis.metrics.NormalBand`).  The captions say from
which time.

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

Runs go through a *runner*, ``runner(script_path, settings) -> source``
returning anything :func:`pyjsb_highalpha.core.tables.load_table` reads; the
default runs ``pyjsb_highalpha.Simulation.from_script(path).run()`` with the
settings applied before the run.  Tests inject their own.
"""
from __future__ import annotations

import math
import string
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable, Mapping, Sequence

import numpy as np

from pyjsb_highalpha.analysis.metrics import (RECOVERY_PROP, FlightMetrics, NormalBand, flight_metrics,
                                              format_metrics, recovery_start_from_script)
from pyjsb_highalpha.core.criteria import failing_from
from pyjsb_highalpha.core.errors import HighAlphaError, InputError
from pyjsb_highalpha.core.paths import find_script, portable_root, resolve_root
from pyjsb_highalpha.core.progress import STDERR, Progress
from pyjsb_highalpha.core.results import TableResult, column
from pyjsb_highalpha.core.tables import load_table
from pyjsb_highalpha.fdm.scripts import read_script

__all__ = [
    "RECOVERY_PROP",
    "ROCK_INHIBIT",
    "ROCK_START",
    "CN0",
    "AT_RECOVERY",
    "KINDS",
    "FigureSpec",
    "FigureOutput",
    "SweepResult",
    "FIGURES",
    "register_figure",
    "reset_figures",
    "recovery_start_from_script",
    "default_runner",
    "describe_failures",
    "run_figure",
    "write_function_figure",
    "run_ensemble",
    "STUDY_LAYOUTS",
    "run_study_figure",
    "sweep_recovery_time",
    "reproduce",
]

#: properties of systems/spin-recovery.xml that the variants set (the XML declares their bounds: every run checks them)
ROCK_INHIBIT = "systems/sprs/rocking-inhibit"
ROCK_START = "systems/sprs/rocking-start-s"
#: the yaw-asymmetry amplitude swept by Fig. 14
CN0 = "aero/asymmetry/cn0"
#: symbolic override value: replaced by the figure's recovery action time, s
AT_RECOVERY = "recovery-start"
#: figure kinds :func:`run_figure` knows
KINDS = ("time-history", "trajectory", "compare", "sweep", "tracks", "ensemble", "study", "function")
#: layouts of ``study`` figures (:func:`run_study_figure`): recovery map, attractor map, Monte-Carlo spread
STUDY_LAYOUTS = ("recovery-map", "attractor-map", "distributions")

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
        Script name in ``scripts/`` (or a path); for ``tracks``, unused (see ``runs``).
    kind : {"time-history", "trajectory", "compare", "sweep", "tracks", "ensemble", "study", "function"}
        What is drawn: one run's time histories, one run's 3-D track, variants
        overlaid, a sweep of the time to recover, or the 3-D tracks of several
        scripts (one image each, ``<id>a.png``, ``<id>b.png``, ...).
    layout : str
        Time-history layout of :mod:`pyjsb_highalpha.io.plots` (time-history and compare kinds).
    caption : str
        Caption template; ``{field}`` of :class:`FlightMetrics` of the first run,
        ``{a.field}``, ``{b.field}``... of each run (variants, tracks), and
        for sweeps ``{values}``, ``{fail_0}``, ``{fail_1}`` (:func:`describe_failures`
        of each variant), ``{hold_s}``; ``None`` values print as ``n/a``.
    metrics : tuple of str
        :class:`FlightMetrics` fields tabulated under the caption.
    settings : mapping
        Properties set before the run (all variants).
    variants : tuple of (label, mapping)
        For ``compare`` and ``sweep``: the runs to overlay / the curves.
        A value :data:`AT_RECOVERY` stands for the recovery action time.
    sweep_property : str
        Property swept (``sweep``).
    sweep_values : tuple of float
        Its values.
    recovery_start_s : float, optional
        Overrides the script's declared recovery time, s.
    runs : tuple of (label, script, markers_every_s)
        For ``tracks``: the flights and the time between their markers, s.
    track : bool
        Also draw the run's 3-D track (``<id>-track.png``), time-history kind.
    markers_every_s : float
        Time between the markers of that track, s.
    study : str
        For ``ensemble``: the study (a built-in name of :mod:`pyjsb_highalpha.batch.spec`
        or a TOML path) whose replicates are summarised; its first grid property is the x axis.
    make : str
        For ``function``: ``"package.module:function"``, imported when the figure runs and
        called as ``function(spec, out_dir, *, runner=..., progress=..., root=..., echo=...)``
        (and ``executor=...`` when it takes that keyword: it runs a batch);
        it returns a :class:`FigureOutput` (figures that are not flights: bifurcation
        diagrams, rig loops, aerodynamic curves).
    """

    id: str
    title: str
    script: str
    kind: str
    layout: str
    caption: str
    metrics: tuple[str, ...] = ()
    settings: Mapping[str, float] = field(default_factory=dict)
    variants: tuple[tuple[str, Mapping[str, object]], ...] = ()
    sweep_property: str = CN0
    sweep_values: tuple[float, ...] = ()
    recovery_start_s: float | None = None
    runs: tuple[tuple[str, str, float], ...] = ()
    track: bool = False
    markers_every_s: float = 1.0
    study: str = ""
    make: str = ""


# --------------------------------------------------------------------------- results
@dataclass
class SweepResult(TableResult):
    """Time to recover over a property sweep, one row per (variant, value).

    Attributes
    ----------
    property : str
        The swept property.
    rows : list of dict
        Keys ``variant``, ``value``, ``recovered``, ``time_to_recover_s`` (s from
        the recovery action, ``None`` when not recovered), ``spin_rate_deg_s``,
        ``final_state``, ``error`` (one-line message of a failed run, else '').
    recovery_start_s : float or None
        The recovery action the times are measured from, s.
    """

    property: str
    rows: list
    recovery_start_s: float | None = None

    #: the table's columns, in CSV order
    COLUMNS = ("variant", "value", "recovered", "time_to_recover_s", "spin_rate_deg_s", "final_state", "error")

    def as_dict(self) -> dict[str, np.ndarray]:
        """The rows as columns (:attr:`COLUMNS`; times NaN where not recovered).

        Returns
        -------
        dict of str to numpy.ndarray
        """
        out = {}
        for k in self.COLUMNS:
            vals = [r.get(k) for r in self.rows]
            if k in ("value", "time_to_recover_s", "spin_rate_deg_s"):
                out[k] = np.array([np.nan if v is None else float(v) for v in vals], dtype=float)
            else:
                a = np.empty(len(vals), dtype=object)
                a[:] = vals
                out[k] = a
        return out

    def variants(self) -> list[str]:
        """The variant labels, in order of first appearance.

        Returns
        -------
        list of str
        """
        return list(dict.fromkeys(r["variant"] for r in self.rows))

    def _rows(self, variant):
        rs = [r for r in self.rows if r["variant"] == variant]
        if not rs:
            raise InputError(f"sweep: no variant {variant!r} (variants: {', '.join(self.variants())})")
        return sorted(rs, key=lambda r: r["value"])

    def curve(self, variant: str) -> tuple[np.ndarray, np.ndarray]:
        """Values and times to recover of one variant, in row order.

        Parameters
        ----------
        variant : str
            Variant label.

        Returns
        -------
        (numpy.ndarray, numpy.ndarray)
            Swept values and times to recover, s (NaN where not recovered or failed).
        """
        rs = self._rows(variant)
        x = np.array([r["value"] for r in rs], dtype=float)
        y = np.array([r["time_to_recover_s"] if r["time_to_recover_s"] is not None else np.nan for r in rs])
        return x, y

    def failures(self, variant: str) -> list[float]:
        """Swept values at which ``variant`` ran to the end without recovering (failed runs excluded).

        Parameters
        ----------
        variant : str
            Variant label.

        Returns
        -------
        list of float
            Increasing.
        """
        return [r["value"] for r in self._rows(variant) if not r["error"] and not r["recovered"]]

    def errors(self, variant: str) -> list[float]:
        """Swept values at which the run of ``variant`` failed (diverged or raised).

        Parameters
        ----------
        variant : str
            Variant label.

        Returns
        -------
        list of float
        """
        return [r["value"] for r in self._rows(variant) if r["error"]]

    def failed_from(self, variant: str) -> float | None:
        """Smallest swept value from which every (completed) run of ``variant`` fails to recover.

        Parameters
        ----------
        variant : str
            Variant label.

        Returns
        -------
        float or None
            ``None`` when the largest value recovers.  Isolated failures below
            it are not included: see :meth:`failures`.
        """
        rows = [r for r in self._rows(variant) if not r["error"]]
        return failing_from([r["value"] for r in rows], [not r["recovered"] for r in rows])

    def describe(self, variant: str, name: str = "Cn0") -> str:
        """:func:`describe_failures` of one variant.

        Parameters
        ----------
        variant : str
            Variant label.
        name : str
            Name of the swept value in the text.

        Returns
        -------
        str
        """
        rs = self._rows(variant)
        return describe_failures([r["value"] for r in rs], [not r["recovered"] and not r["error"] for r in rs],
                                 name, errors=[bool(r["error"]) for r in rs])

    def plot(self, out=None, **kwargs):
        """Time to recover against the swept value (:func:`pyjsb_highalpha.io.plots.sweep.plot_sweep`).

        Parameters
        ----------
        out : str or pathlib.Path, optional
            Image file to write.
        **kwargs
            ``title``, ``xlabel``, ``ylabel``, ``top_s`` of ``plot_sweep``.

        Returns
        -------
        matplotlib.figure.Figure
        """
        from pyjsb_highalpha.io.plots.sweep import plot_sweep as _plot

        return _plot(self.as_dict(), out, **kwargs)


@dataclass
class FigureOutput(TableResult):
    """What :func:`run_figure` produced: files and measured metrics.

    Its table is the measured metrics, one row per run (column ``run`` the
    run's label, then the :class:`FlightMetrics` fields), or for a sweep the
    sweep's rows.

    Attributes
    ----------
    id : str
        Figure id.
    images : list of pathlib.Path
        Images written, main one first.
    caption_file : pathlib.Path
        The caption (``<id>.md``).
    caption : str
        The caption text.
    metrics : dict of str to FlightMetrics
        Metrics by run label.
    csv_files : list of pathlib.Path
        Recorded CSVs (and the sweep table).
    sweep : SweepResult or EnsembleResult or None
        The sweep, for ``sweep`` figures; the ensemble statistics
        (:class:`pyjsb_highalpha.batch.ensemble.EnsembleResult`) for ``ensemble`` figures.
    figures : list of matplotlib.figure.Figure
        The figures drawn, in the order of ``images`` (their artists hold the plotted data).
    """

    id: str
    images: list
    caption_file: Path
    caption: str
    metrics: dict
    csv_files: list
    sweep: SweepResult | None = None
    figures: list = field(default_factory=list, repr=False)

    @property
    def image(self) -> Path:
        """The main image file."""
        return self.images[0]

    def as_dict(self) -> dict[str, np.ndarray]:
        """The metrics table (or the sweep's, for a sweep figure).

        Returns
        -------
        dict of str to numpy.ndarray
        """
        if self.sweep is not None:
            return self.sweep.as_dict()
        labels = list(self.metrics)
        out = {"run": np.array(labels, dtype=object)}
        for lab in labels:
            for k, v in self.metrics[lab].as_dict().items():
                out.setdefault(k, []).append(v[0])
        for k, v in list(out.items())[1:]:
            out[k] = column(v)
        return out


# --------------------------------------------------------------------------- registry
FIGURES: dict[str, FigureSpec] = {}


def register_figure(spec: FigureSpec) -> FigureSpec:
    """Add (or replace) a figure in :data:`FIGURES`.

    Parameters
    ----------
    spec : FigureSpec
        The figure.

    Returns
    -------
    FigureSpec
        ``spec``.

    Raises
    ------
    InputError
        An unknown kind, a ``tracks`` figure without runs, an ``ensemble`` figure without a study.
    """
    if spec.kind not in KINDS:
        raise InputError(f"figure {spec.id}: unknown kind {spec.kind!r} (kinds: {', '.join(KINDS)})")
    if spec.kind == "tracks" and not spec.runs:
        raise InputError(f"figure {spec.id}: a tracks figure needs runs")
    if spec.kind == "ensemble" and not spec.study:
        raise InputError(f"figure {spec.id}: an ensemble figure needs a study")
    if spec.kind == "function" and spec.make.count(":") != 1:
        raise InputError(f"figure {spec.id}: a function figure needs make='package.module:function' "
                         f"(make {spec.make!r})")
    if spec.kind == "study" and (not spec.study or spec.layout not in STUDY_LAYOUTS):
        raise InputError(f"figure {spec.id}: a study figure needs a study and a layout in "
                         f"{', '.join(STUDY_LAYOUTS)} (layout {spec.layout!r})")
    FIGURES[spec.id] = spec
    return spec


_NO_ROCK = {ROCK_INHIBIT: 1.0}
_ROCK = {ROCK_START: AT_RECOVERY}


def _builtin_figures() -> list[FigureSpec]:
    return [
        FigureSpec(
            "fig13", "Flat spin (Su-27-like asymmetry, Cn0 = 0.07): conventional recovery vs pitch rocking", "flat_spin", "compare",
            "compare",
            "Flat spin of f16ha with the Su-27-like yaw asymmetry at Cn0 = 0.07 (script flat_spin). From the recovery action at "
            "{recovery_start_s:.1f} s the anti-spin controls are applied alone (rocking inhibited) or with pitch "
            "rocking, the tail driven in phase with the pitch rate. Time to recover, from the recovery action: "
            "{ttr_by_variant}.",
            ("spin_rate_deg_s", "spin_turns", "time_to_recover_s", "altitude_loss_ft", "final_state"),
            settings={CN0: 0.07, "aero/asymmetry/shape": 1.0},
            variants=(("conventional only", _NO_ROCK), ("with pitch rocking", _ROCK))),
        FigureSpec(
            "fig14", "Time to recover from the flat spin against yaw asymmetry", "flat_spin", "sweep", "",
            "Time from the recovery action at {recovery_start_s:.0f} s to the entry into the normal band (then "
            "held {hold_s:g} s) against the yaw-asymmetry amplitude Cn0 (aero/asymmetry/cn0 = {values}) on the "
            "flat_spin script, with conventional anti-spin controls only (rocking inhibited) and with pitch "
            "rocking from the recovery action. Conventional recovery: {fail_0}. With pitch rocking: {fail_1}.",
            variants=(("conventional only", _NO_ROCK), ("with pitch rocking", _ROCK)),
            sweep_values=tuple(np.round(np.linspace(0.0, 0.15, 16), 4).tolist())),
        FigureSpec(
            "fig14-ensemble", "Flat-spin recovery time against yaw asymmetry (ensemble)",
            "flat_spin", "ensemble", "",
            "Time to recover from the flat spin (script flat_spin) against the yaw-asymmetry amplitude Cn0 "
            "(aero/asymmetry/cn0 = {values}), {replicates} replicates per point and variant whose recovery "
            "action (systems/pilot/recovery-start-s) is drawn uniformly in {perturb} from each case's own seed "
            "(study {study}, {n_cases} flights). Times are measured from each replicate's recovery action to the "
            "entry into the normal band (then held {hold_s:g} s); a replicate that does not recover within the "
            "record counts as infinitely slow. Upper panel: median and inter-quartile band; lower panel: "
            "fraction recovered. Conventional anti-spin controls only (rocking inhibited): {conventional}. With "
            "pitch rocking from the recovery action: {rocking}.",
            study="fig14_ensemble"),
        FigureSpec(
            "chute-map", "Anti-spin chute sizing map: canopy area x line length", "flat_spin_chute", "study",
            "recovery-map",
            "Flat spin with the anti-spin chute deployed at {recovery_start_s:g} s (script flat_spin_chute, study "
            "{study}, {n_cases} flights): canopy area systems/chute/area-sqft = {x_values} ft2 against line length "
            "systems/chute/line-length-ft = {y_values} ft. Circles: recovered, coloured and labelled with the time "
            "to recover from the deployment (entry into the normal band, then held {hold_s:g} s); crosses: not "
            "recovered (final states: {not_recovered}). {n_recovered} of {n_cases} recover. Smallest recovering canopy per "
            "line length: {smallest}. Times to recover {t_range}.",
            study="chute_map"),
        FigureSpec(
            "departure-map", "Departure map of the deep-stall entry: cg x elevator", "deep_stall", "study",
            "attractor-map",
            "Attractor reached at the end of the deep_stall script (aft-stick entry at 2 s, full forward stick from "
            "12 s, pitch rocking from the recovery action at 40 s, 60 s record) over cg inertia/xcg-frac-cbar = "
            "{x_range} cbar and the entry's elevator stick systems/pilot/entry-stick-norm = {y_range} (-1 = full "
            "aft, full nose-up tail) (Latin hypercube of {n_cases} flights, study {study}, seed {seed}); "
            "the attractor is the final state of the flight metrics (normal: inside the normal band for the "
            "last {hold_s:g} s; otherwise spin, deep stall, high alpha or recovering at the last row). Cases per "
            "attractor: {counts}. By cg band: {bands}.",
            study="departure_map"),
        FigureSpec(
            "cobra-turbulence", "Cobra in moderate Dryden turbulence: Monte-Carlo spread", "cobra_turbulence",
            "study", "distributions",
            "The Cobra of Fig. 19 (script cobra_turbulence: same entry, trim and pilot events) flown {n_cases} "
            "times in moderate low-altitude Dryden turbulence (Tustin, 30 ft/s at 20 ft AGL, severity 4, on from "
            "0.5 s), each with its own gust sequence (atmosphere/randomseed = the case's seed; study {study}, "
            "seed {seed}). Peak alpha: {peak_alpha_deg}. Heading change: {heading_change_deg}. Speed loss: "
            "{speed_loss_fps}. (Median, quartiles and range over the replicates.) Final states: {counts}.",
            study="cobra_turbulence"),
        FigureSpec(
            "fig16", "Training database: 3-D tracks of the deep-stall and flat-spin flights", "", "tracks", "",
            "3-D tracks of two flights of the training database (scripts/training/, with ground track and "
            "attitude glyphs). (a) {a_name}: deep stall at cg 0.40 cbar from H0 = {a.initial_altitude_ft:.0f} ft, "
            "full forward stick held from {a.recovery_start_s:.0f} s; the deep-stall criterion holds from "
            "{a.deep_stall_detection_time_s:.1f} s, alpha stays above 30 deg for {a.time_above_alpha_s:.0f} s, "
            "heading change {a.heading_change_deg:+.0f} deg, altitude lost {a.altitude_loss_ft:.0f} ft, final "
            "state {a.final_state}; a marker every {a_markers:g} s. (b) {b_name}: flat spin (Su-27-like asymmetry, Cn0 = 0.07) from "
            "H0 = {b.initial_altitude_ft:.0f} ft, {b.spin_direction} spin detected at "
            "{b.spin_detection_time_s:.1f} s, {b.spin_turns:.1f} turns at {b.spin_rate_deg_s:.0f} deg/s mean yaw "
            "rate against full forward stick from {b.recovery_start_s:.0f} s, altitude lost "
            "{b.altitude_loss_ft:.0f} ft, final state {b.final_state}; a marker every {b_markers:g} s.",
            ("peak_alpha_deg", "time_above_alpha_s", "deep_stall_detection_time_s", "spin_detection_time_s",
             "spin_rate_deg_s", "spin_turns", "heading_change_deg", "altitude_loss_ft", "final_state"),
            runs=(("deep stall", "training/td09_deep_stall_stick_forward.xml", 5.0),
                  ("flat spin", "training/td08_flat_spin_stick_forward.xml", 10.0))),
        FigureSpec(
            "fig17", "Deep stall with aft cg and its recovery by pitch rocking", "deep_stall", "time-history",
            "paper",
            "Departure into a locked-in deep stall with the cg aft (script deep_stall): alpha reaches "
            "{peak_alpha_deg:.1f} deg, the deep-stall criterion holds from {deep_stall_detection_time_s:.1f} s "
            "with the tail at full nose-down; pitch rocking from the recovery action at {recovery_start_s:.1f} s "
            "recovers: time to recover {time_to_recover_s:.1f} s from the recovery action (normal band entered at "
            "{recovered_at_s:.1f} s and held), altitude loss {altitude_loss_ft:.0f} ft. Final state: "
            "{final_state}.",
            ("peak_alpha_deg", "deep_stall_detection_time_s", "time_above_alpha_s", "time_to_recover_s",
             "altitude_loss_ft", "final_state")),
        FigureSpec(
            "fig18", "Flat spin with yaw asymmetry, failed conventional recovery, recovery by rocking", "flat_spin",
            "time-history", "paper",
            "Flat-spin departure with yaw asymmetry (script flat_spin): the spin criterion holds from "
            "{spin_detection_time_s:.1f} s, {spin_direction} spin at {spin_rate_deg_s:.0f} deg/s mean yaw rate, "
            "{spin_turns:.1f} turns; conventional anti-spin controls from the recovery action at "
            "{recovery_start_s:.1f} s fail, pitch rocking from {rocking_time_s:g} s follows: time to recover "
            "{time_to_recover_s:.1f} s from the recovery action (normal band entered at {recovered_at_s:.1f} s "
            "and held), altitude lost {altitude_loss_ft:.0f} ft. Final state: {final_state}.",
            ("spin_detection_time_s", "spin_rate_deg_s", "spin_turns", "time_to_recover_s", "altitude_loss_ft",
             "final_state")),
        FigureSpec(
            "fig19", "Cobra manoeuvre", "cobra", "time-history", "paper",
            "Cobra from H0 = {initial_altitude_ft:.0f} ft, V0 = {initial_speed_fps:.0f} ft/s (script cobra), "
            "limiter overridden: full aft stick then forward. Alpha peaks at {peak_alpha_deg:.1f} deg at "
            "{time_of_peak_alpha_s:.2f} s and stays above 30 deg for {time_above_alpha_s:.2f} s; speed loss "
            "{speed_loss_fps:.0f} ft/s; heading change {heading_change_deg:+.1f} deg; altitude change "
            "{altitude_change_ft:+.0f} ft. Final state: {final_state}. Time histories in {id}.png, the 3-D track "
            "(a marker and attitude glyph every {markers_every_s:g} s) in {id}-track.png.",
            ("peak_alpha_deg", "time_above_alpha_s", "speed_loss_fps", "heading_change_deg", "altitude_change_ft",
             "final_state"),
            track=True, markers_every_s=1.0),
        # --- issue 10 figures (bifurcation analysis)
        FigureSpec("closed-loop", "Closed-loop equilibria against the stick, limiter on and off", "", "function", "",
                   "closed-loop straight-flight equilibria", make="pyjsb_highalpha.apps.bifurcation_figures:closed_loop"),
        FigureSpec("fig6", "Equilibria of f16ha against the elevator (Fig. 6)", "", "function", "",
                   "equilibrium branches against the elevator command",
                   make="pyjsb_highalpha.apps.bifurcation_figures:fig6"),
        FigureSpec("fig11", "Steady-spin balance curves and spin equilibria against Cn0 (Fig. 11)", "", "function", "",
                   "balance curves for three asymmetry levels", make="pyjsb_highalpha.apps.bifurcation_figures:fig11"),
        FigureSpec("fig12", "Pitch-moment potential at full nose-down tail (Fig. 12)", "", "function", "",
                   "potential wells and rocking energy", make="pyjsb_highalpha.apps.bifurcation_figures:fig12"),
        FigureSpec("deep-stall-cg", "Deep-stall equilibria at full nose-down tail against the cg", "", "function", "",
                   "equilibria against the cg", make="pyjsb_highalpha.apps.bifurcation_figures:deep_stall_cg"),
        FigureSpec("osc-regimes", "Oscillatory deep stall and oscillatory spin as stable periodic orbits", "",
                   "function", "", "periodic orbits against simulation",
                   make="pyjsb_highalpha.apps.bifurcation_figures:oscillatory_regimes"),
        FigureSpec("basins-deep-stall", "Deep-stall lock-in region at aft cg, tail full nose-down", "", "function", "",
                   "basin map basins_deep_stall", make="pyjsb_highalpha.apps.basin_figures:basins_deep_stall"),
        FigureSpec("basins-spin", "Flat-spin regions under anti-spin controls with yaw asymmetry", "", "function", "",
                   "basin map basins_spin", make="pyjsb_highalpha.apps.basin_figures:basins_spin"),
        # --- issue 12 figures (asymmetry shapes)
        FigureSpec("fig9", "Su-27-like yaw asymmetry: pitch-up and pitch-down", "", "function", "",
                   "asymmetry loop, shape 1", make="pyjsb_highalpha.apps.asymmetry_figures:fig9"),
        FigureSpec("fig10", "X-31-like yaw asymmetry: pitch-up and pitch-down", "", "function", "",
                   "asymmetry loop, shape 2", make="pyjsb_highalpha.apps.asymmetry_figures:fig10"),
        # --- issue 13 figures (Molniya-1)
        FigureSpec("fig22", "molniya1 rig: Cm loops below and above alpha_sens (Fig. 22)", "", "function", "",
                   "canard-separation anti-damping on the forced-oscillation rig",
                   make="pyjsb_highalpha.apps.molniya_figures:fig22"),
        FigureSpec("fig23", "molniya1: self-sustained pitch oscillation and recovery by pushing (Fig. 23)", "",
                   "function", "", "pitch-oscillation flight", make="pyjsb_highalpha.apps.molniya_figures:fig23"),
        FigureSpec("molniya-bifurcation", "molniya1 equilibria, Hopf point and limit cycles against the elevator",
                   "", "function", "", "Hopf bifurcation of the canard-separation model",
                   make="pyjsb_highalpha.apps.molniya_figures:molniya_bifurcation"),
    ]


def reset_figures() -> None:
    """Restore :data:`FIGURES` to the built-in figures (tests that register their own call it)."""
    FIGURES.clear()
    for spec in _builtin_figures():
        register_figure(spec)


reset_figures()


# --------------------------------------------------------------------------- running
def default_runner(script: Path, settings: Mapping[str, float]):
    """Run ``script`` through :class:`pyjsb_highalpha.sim.runner.Simulation` with ``settings`` set before the run.

    Parameters
    ----------
    script : pathlib.Path
        JSBSim run script.
    settings : mapping of str to float
        Properties set after loading (checked like ``--set``).

    Returns
    -------
    pyjsb_highalpha.sim.result.Result
        A diverged run is returned too, with ``status == "diverged"``
        (:func:`sweep_recovery_time` counts it as failed).
    """
    from pyjsb_highalpha.sim.runner import Simulation

    return Simulation.from_script(script, settings=dict(settings)).run(warn=False)


def _diverged(res) -> str:
    """The error message of a diverged ``Result`` ('' for completed runs and plain tables)."""
    if getattr(res, "ok", True) is False:
        return str(getattr(res, "error", "") or getattr(res, "status", "diverged"))
    return ""


def _resolve(settings: Mapping[str, object], t_rec: float | None, fig_id: str) -> dict[str, float]:
    out = {}
    for k, v in settings.items():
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


def _fmt_values(vals: Sequence[float]) -> str:
    return ", ".join(f"{v:g}" for v in vals)


def describe_failures(values: Sequence[float], failed: Sequence[bool], name: str = "Cn0", *,
                      errors: Sequence[bool] | None = None) -> str:
    """Say in words at which swept values a variant fails, from the rows themselves.

    A trailing run of two or more failing values is "from X on"; other
    failing values are listed; runs that failed (diverged, raised) are named
    separately.

    Parameters
    ----------
    values : sequence of float
        Swept values, increasing.
    failed : sequence of bool
        Whether the run at each value completed without recovering.
    name : str
        Name of the swept value.
    errors : sequence of bool, optional
        Whether the run at each value failed (counted neither as recovered nor as failing to recover).

    Returns
    -------
    str

    Examples
    --------
    >>> v = [0.0, 0.03, 0.06, 0.09, 0.12, 0.15]
    >>> describe_failures(v, [0, 1, 0, 0, 1, 1])
    'fails at Cn0 = 0.03 and from Cn0 = 0.12 on (3 of 6 values)'
    >>> describe_failures(v, [0] * 6)
    'no failure in the range Cn0 = 0 to 0.15'
    """
    vals = [float(v) for v in values]
    bad = [bool(f) for f in failed]
    err = [bool(e) for e in (errors or [False] * len(vals))]
    if not (len(vals) == len(bad) == len(err)):
        raise InputError("describe_failures: values, failed and errors differ in length")
    done = [(v, b) for v, b, e in zip(vals, bad, err) if not e]
    tail = []
    for v, b in reversed(done):
        if not b:
            break
        tail.insert(0, v)
    if len(tail) < 2:
        tail = []
    isolated = [v for v, b in done if b and v not in tail]
    parts = []
    if isolated:
        parts.append(f"at {name} = {_fmt_values(isolated)}")
    if tail:
        parts.append(f"from {name} = {tail[0]:g} on")
    n_fail = len(isolated) + len(tail)
    if parts:
        text = f"fails {' and '.join(parts)} ({n_fail} of {len(vals)} values)"
    elif vals:
        text = f"no failure in the range {name} = {min(vals):g} to {max(vals):g}"
    else:
        text = "no values"
    bad_runs = [v for v, e in zip(vals, err) if e]
    if bad_runs:
        text += f"; the run failed (diverged or raised) at {name} = {_fmt_values(bad_runs)}"
    return text


def sweep_recovery_time(script, values: Sequence[float], variants, *, prop: str = CN0,
                        runner: Runner | None = None, recovery_start_s: float | None = None,
                        settings: Mapping[str, float] | None = None, progress=STDERR,
                        root=None, csv_dir: Path | None = None) -> SweepResult:
    """Time to recover for each value of ``prop`` and each variant.

    Parameters
    ----------
    script : str or path
        Scenario script (``flat_spin`` for the paper's Fig. 14).
    values : sequence of float
        Values of ``prop`` (e.g. Cn0 from 0 to 0.15).
    variants : sequence of (label, settings)
        One curve each; an override value :data:`AT_RECOVERY` is replaced by
        the recovery time.
    prop : str
        Swept property.
    runner : callable, optional
        ``runner(script_path, settings) -> source`` (default :func:`default_runner`).
    recovery_start_s : float, optional
        Recovery action time, s (default: declared by the script).
    settings : mapping, optional
        Properties set in every run.
    progress : file or None
        Progress bar stream (:class:`pyjsb_highalpha.core.progress.Progress`;
        the default standard error shows it on a terminal only, an explicit
        stream always; ``None`` for silence).
    root : path-like, optional
        JSBSim root whose ``scripts/`` holds the script (default: the package's).
    csv_dir : path, optional
        Write each run's record there (when the source has ``to_csv``).

    Returns
    -------
    SweepResult
        Times to recover from the recovery action, measured from each run in
        memory.  A run that raises is recorded with its one-line error and the
        sweep goes on.
    """
    runner = runner or default_runner
    path = find_script(script, resolve_root(root))
    t_rec = recovery_start_s if recovery_start_s is not None else recovery_start_from_script(path)
    vals = [float(v) for v in values]
    if not vals:
        raise InputError("sweep: no values to sweep")
    jobs = [(label, ov, v) for label, ov in variants for v in vals]
    rows = []
    bar = None
    if progress is not None:
        bar = Progress(len(jobs), f"sweep {prop}", unit="cases", stream=progress,
                       enabled=None if progress is STDERR else True, updates=len(jobs))
    for i, (label, ov, v) in enumerate(jobs):
        row = dict(variant=label, value=v, recovered=False, time_to_recover_s=None, spin_rate_deg_s=None,
                   final_state="", error="")
        try:
            res = runner(path, {**(settings or {}), **_resolve(ov, t_rec, "sweep"), prop: v})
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
        if bar is not None:
            bar.update(i + 1)
    if bar is not None:
        bar.close()
    return SweepResult(prop, rows, t_rec)


def _cell(v) -> str:
    if v is None:
        return "n/a"
    if isinstance(v, bool):
        return str(v)
    if isinstance(v, float):
        return "n/a" if math.isnan(v) else f"{v:.4g}"
    return str(v)


def _metrics_table(metrics: Mapping[str, FlightMetrics], names: Sequence[str]) -> str:
    if not names:
        return ""
    labels = list(metrics)
    lines = ["| metric | " + " | ".join(labels) + " |", "|---|" + "---|" * len(labels)]
    for n in names:
        lines.append(f"| {n} | " + " | ".join(_cell(getattr(metrics[lab], n)) for lab in labels) + " |")
    return "\n".join(lines)


def _write_run(res, path: Path) -> Path:
    """Write a run's record: the result's own ``to_csv``, or the table through the one CSV writer."""
    if hasattr(res, "to_csv"):
        return res.to_csv(path) or path
    from pyjsb_highalpha.core.csvio import write_csv

    return write_csv(path, load_table(res))


def _run_one(runner, path, settings, fig_id):
    try:
        return runner(path, settings)
    except (HighAlphaError, KeyboardInterrupt):
        raise
    except Exception as exc:                   # JSBSim errors (trim failure, ...): one line
        msg = " ".join(str(exc).split())
        raise HighAlphaError(f"{fig_id}: running {path.name} failed: {type(exc).__name__}: {msg}") from None


def _letter(i: int) -> str:
    return "abcdefghijklmnopqrstuvwxyz"[i]


def write_function_figure(spec: FigureSpec, out_dir, image, caption: str, *, details: str = "",
                          csv_files: Sequence[Path] = (), figures: Sequence = (),
                          metrics: Mapping | None = None) -> FigureOutput:
    """Write a ``function`` figure's caption file ``<id>.md`` and return its :class:`FigureOutput`.

    The file is ``# <id>: <title>``, the image links, the caption and, when
    given, ``details`` (a table, the spec it came from) after a blank line;
    written atomically.  Every ``function`` figure (bifurcation diagrams, rig
    loops, basin maps, asymmetry loops) writes its caption through here.

    Parameters
    ----------
    spec : FigureSpec
        The figure (id, title).
    out_dir : path-like
        Output folder (exists).
    image : pathlib.Path or sequence of pathlib.Path
        The figure's image(s), in ``out_dir``, main one first.
    caption : str
        The caption text.
    details : str, optional
        Markdown after the caption (no trailing newline).
    csv_files : sequence of pathlib.Path, optional
        Tables written.
    figures : sequence of matplotlib.figure.Figure, optional
        The figures drawn, in the order of the images.
    metrics : mapping, optional
        Measured values quoted by the caption (default none).

    Returns
    -------
    FigureOutput
        No sweep.
    """
    images = [image] if isinstance(image, (str, Path)) else list(image)
    images = [Path(p) for p in images]
    pics = "\n\n".join(f"![{p.stem}]({p.name})" for p in images)
    text = f"# {spec.id}: {spec.title}\n\n{pics}\n\n{caption}\n"
    if details:
        text += f"\n{details}\n"
    cap = Path(out_dir) / f"{spec.id}.md"
    _write_text(cap, text)
    return FigureOutput(spec.id, images, cap, caption, dict(metrics or {}), list(csv_files), None, list(figures))


def run_figure(spec: FigureSpec | str, out_dir, *, runner: Runner | None = None, progress=STDERR,
               root=None, sweep_values: Sequence[float] | None = None, echo=None, executor=None) -> FigureOutput:
    """Run one registered figure: image(s), caption (``.md``) and CSV records in ``out_dir``.

    Parameters
    ----------
    spec : FigureSpec or str
        The figure or its id in :data:`FIGURES`.
    out_dir : path
        Output folder (created if needed).
    runner : callable, optional
        See :func:`default_runner`.
    progress : file or None
        Progress stream of sweeps.
    root : path-like, optional
        JSBSim root whose ``scripts/`` holds the script (default: the package's).
    sweep_values : sequence of float, optional
        Replace the figure's sweep values (quicker previews).
    echo : file, optional
        Where to print the metrics text (``format_metrics``).
    executor : pyjsb_highalpha.batch.executors.Executor, optional
        Where the cases of a batch figure run: ``ensemble`` and ``study`` figures
        (:func:`run_ensemble`, :func:`run_study_figure`) and the ``function``
        figures whose function takes an ``executor`` keyword (the basin maps of
        :mod:`pyjsb_highalpha.apps.basin_figures`).  ``None`` (default): each
        figure's own default (local processes, one per core; serial with
        ``runner``).  The other figures fly in this process and ignore it.

    Returns
    -------
    FigureOutput
    """
    from pyjsb_highalpha.io.plots import plot_compare, plot_time_history, plot_trajectory_3d

    if isinstance(spec, str):
        if spec not in FIGURES:
            raise InputError(f"unknown figure {spec!r} (registered: {', '.join(FIGURES)})")
        spec = FIGURES[spec]
    if spec.kind == "ensemble":
        return run_ensemble(spec, out_dir, runner=runner, progress=progress, root=root, sweep_values=sweep_values,
                            echo=echo, executor=executor)
    if spec.kind == "study":
        return run_study_figure(spec, out_dir, runner=runner, progress=progress, root=root, echo=echo,
                                executor=executor)
    if spec.kind == "function":
        import importlib

        module, name = spec.make.split(":")
        func = getattr(importlib.import_module(module), name)
        Path(out_dir).mkdir(parents=True, exist_ok=True)
        extra = {"executor": executor} if _takes_executor(func) else {}
        return func(spec, Path(out_dir), runner=runner, progress=progress, root=root, echo=echo, **extra)
    root = resolve_root(root)
    runner = runner or default_runner
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    metrics: dict[str, FlightMetrics] = {}
    csvs: list[Path] = []
    images: list[Path] = []
    figs: list = []
    sweep = None
    values: dict = {"id": spec.id, "markers_every_s": spec.markers_every_s}
    if spec.kind == "tracks":
        paths = [find_script(s, root) for _, s, _ in spec.runs]
        t_rec = None
        for i, ((label, _, every), path) in enumerate(zip(spec.runs, paths)):
            t_run = recovery_start_from_script(path)
            res = _run_one(runner, path, dict(spec.settings), spec.id)
            m = flight_metrics(res, recovery_start_s=t_run)
            if _diverged(res):
                m.notes.append(f"run stopped early: {_diverged(res)}")
            metrics[label] = m
            csvs.append(_write_run(res, out_dir / f"{spec.id}{_letter(i)}-{path.stem}.csv"))
            img = out_dir / f"{spec.id}{_letter(i)}.png"
            figs.append(plot_trajectory_3d(res, img, markers_every_s=every,
                                           title=f"({_letter(i)}) {path.stem}: {label}, marker every {every:g} s"))
            images.append(img)
            values.update({_letter(i): m, f"{_letter(i)}_name": path.stem, f"{_letter(i)}_markers": every})
            if echo is not None:
                print(format_metrics(m, title=f"{spec.id}{_letter(i)} {label} ({path.name})"), file=echo)
        values.update(metrics[spec.runs[0][0]].to_dict())
        table = _metrics_table(metrics, spec.metrics)
        script_text = ", ".join(f"`{p.relative_to(root / 'scripts') if p.is_relative_to(root / 'scripts') else p.name}`"
                                for p in paths)
        rec_text = "; ".join(f"{lab}: {_cell(m.recovery_start_s)} s" for lab, m in metrics.items())
    else:
        path = find_script(spec.script, root)
        t_rec = spec.recovery_start_s if spec.recovery_start_s is not None else recovery_start_from_script(path)
        script_text = f"`{path.name}`"
        rec_text = "n/a" if t_rec is None else f"{t_rec:g} s"
        image = out_dir / f"{spec.id}.png"
        images.append(image)
        values["recovery_start_s"] = t_rec
        values["rocking_time_s"] = read_script(path).value("systems/pilot/rocking-time-s")
        if spec.kind == "sweep":
            sweep = sweep_recovery_time(path, sweep_values if sweep_values is not None else spec.sweep_values,
                                        spec.variants, prop=spec.sweep_property, runner=runner,
                                        recovery_start_s=t_rec, settings=spec.settings, progress=progress,
                                        root=root)
            figs.append(sweep.plot(image, title=spec.title))
            csvs.append(sweep.to_csv(out_dir / f"{spec.id}-sweep.csv"))
            name = "Cn0" if spec.sweep_property == CN0 else spec.sweep_property
            values.update(values=_fmt_values(sorted({r["value"] for r in sweep.rows})), hold_s=NormalBand().hold_s)
            for j, lab in enumerate(sweep.variants()):
                values[f"fail_{j}"] = sweep.describe(lab, name)
            table = ("| variant | value | recovered | time to recover from the recovery action, s | error |\n"
                     "|---|---|---|---|---|\n" + "\n".join(
                         f"| {r['variant']} | {r['value']:g} | {r['recovered']} | "
                         f"{'n/a' if r['time_to_recover_s'] is None else format(r['time_to_recover_s'], '.2f')} | "
                         f"{r['error']} |" for r in sweep.rows))
        else:
            runs = spec.variants if spec.kind == "compare" else (("run", {}),)
            results = []
            for i, (label, ov) in enumerate(runs):
                res = _run_one(runner, path, {**spec.settings, **_resolve(ov, t_rec, spec.id)}, spec.id)
                m = flight_metrics(res, recovery_start_s=t_rec)
                if _diverged(res):
                    m.notes.append(f"run stopped early: {_diverged(res)}")
                metrics[label] = m
                results.append(res)
                values[_letter(i)] = m
                name = f"{spec.id}.csv" if len(runs) == 1 else f"{spec.id}-{label.replace(' ', '-')}.csv"
                csvs.append(_write_run(res, out_dir / name))
                if echo is not None:
                    print(format_metrics(m, title=f"{spec.id} {label} ({path.name})"), file=echo)
            if spec.kind == "trajectory":
                figs.append(plot_trajectory_3d(results[0], image, markers_every_s=spec.markers_every_s,
                                               title=spec.title))
            elif spec.kind == "compare":
                figs.append(plot_compare(results, image, labels=list(metrics), title=spec.title, layout=spec.layout))
            else:
                figs.append(plot_time_history(results[0], layout=spec.layout, out=image,
                                              title=f"{spec.title}: time histories" if spec.track else spec.title))
                if spec.track:
                    track = out_dir / f"{spec.id}-track.png"
                    figs.append(plot_trajectory_3d(
                        results[0], track, markers_every_s=spec.markers_every_s,
                        title=f"{spec.title}: 3-D track, a marker every {spec.markers_every_s:g} s"))
                    images.append(track)
            first = next(iter(metrics.values()))
            values = {**values, **first.to_dict()}
            values["ttr_by_variant"] = "; ".join(
                f"{lab}: {'not recovered within the record' if m.time_to_recover_s is None else f'{m.time_to_recover_s:.1f} s'}"
                for lab, m in metrics.items())
            table = _metrics_table(metrics, spec.metrics)
    caption = _caption(spec.caption, values)
    for lab, m in metrics.items():
        caption += "".join(f" ({lab}: {n}.)" for n in m.notes if n.startswith("run stopped"))
    over = ", ".join(f"{k} = {v:g}" for k, v in spec.settings.items()) or "none"
    pics = "\n\n".join(f"![{p.stem}]({p.name})" for p in images)
    text = (f"# {spec.id}: {spec.title}\n\n{pics}\n\n{caption}\n\n{table}\n\n"
            f"Script{'s' if spec.kind == 'tracks' else ''}: {script_text}; overrides: {over}; "
            f"recovery action (times to recover are measured from it): {rec_text}.\n")
    cap_file = out_dir / f"{spec.id}.md"
    _write_text(cap_file, text)
    return FigureOutput(spec.id, images, cap_file, caption, metrics, csvs, sweep, figs)


def _takes_executor(func) -> bool:
    """Whether the ``function`` figure ``func`` takes an ``executor`` keyword (it runs a batch)."""
    import inspect

    try:
        params = inspect.signature(func).parameters
    except (TypeError, ValueError):           # no signature to read: call it the plain way
        return False
    p = params.get("executor")
    return p is not None and p.kind in (p.POSITIONAL_OR_KEYWORD, p.KEYWORD_ONLY)


class _CaseRunner:
    """Adapts a figure runner ``runner(script_path, settings)`` to a study runner ``runner(case)``."""

    def __init__(self, runner, path):
        self.runner, self.path = runner, path

    def __call__(self, case):
        return self.runner(self.path, dict(case.params))


def _describe_ensemble(ens, variant: str, name: str = "Cn0") -> str:
    rows = [r for r in ens.rows if r["variant"] == variant]
    if not rows:
        return "no runs"
    worst = min(rows, key=lambda r: (r["fraction_recovered"], -r["value"]))
    fails = ens.fails_from(variant)
    meds = [r["median_s"] for r in rows if math.isfinite(r["median_s"])]
    text = (f"median time to recover {min(meds):.1f} to {max(meds):.1f} s where more than half recover"
            if meds else "no value where more than half recover")
    text += (f"; fails in more than half the replicates from {name} = {fails:g} on" if fails is not None
             else "; recovers in at least half the replicates up to the largest value")
    text += f"; lowest fraction recovered {worst['fraction_recovered']:.2f} (at {name} = {worst['value']:g})"
    failed = sum(r["n_failed"] for r in rows)
    if failed:
        text += f"; {failed} run(s) failed (diverged or raised)"
    return text


def _fly_study(spec, study, changes: dict, out_dir, *, runner, executor, root, progress):
    """Apply a figure's changes to its study and fly it into ``out_dir/<id>-study`` (regenerated from scratch).

    Returns ``(study, StudyResult, out_dir as a Path)``.
    """
    import shutil
    from dataclasses import replace

    from pyjsb_highalpha.batch.executors import LocalExecutor, SerialExecutor
    from pyjsb_highalpha.batch.run import run_study

    changes = dict(changes)
    if root is not None and portable_root(root) is not None:    # the package's own root stays None (same hash)
        changes["root"] = portable_root(root)
    if spec.script and spec.script != study.script:
        changes["script"] = spec.script
    if runner is not None:
        changes["runner"] = _CaseRunner(runner, find_script(changes.get("script", study.script), resolve_root(root)))
    if changes:
        study = replace(study, **changes)
    if executor is None:
        executor = SerialExecutor() if runner is not None else LocalExecutor()
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    work = out_dir / f"{spec.id}-study"
    if work.exists():
        shutil.rmtree(work)
    return study, run_study(study, executor=executor, out=work, progress=progress), out_dir


def run_ensemble(spec: FigureSpec | str, out_dir, *, runner: Runner | None = None, progress=STDERR, root=None,
                 sweep_values: Sequence[float] | None = None, echo=None, executor=None) -> FigureOutput:
    """Run an ``ensemble`` figure through :mod:`pyjsb_highalpha.batch`: image, caption, tables.

    Parameters
    ----------
    spec : FigureSpec or str
        The figure or its id.
    out_dir : path
        Output folder: ``<id>.png``, ``<id>.md``, ``<id>-cases.csv`` (every
        case's record), ``<id>-stats.csv`` (median, quartiles, fraction per
        variant and value), and the study's results folder ``<id>-study/``.
    runner : callable, optional
        ``runner(script_path, settings) -> source`` (tests); given, the cases run serially in this process.
    progress : file or None
        Progress stream.
    root : path-like, optional
        JSBSim root (default: the package's, resolved by each worker).
    sweep_values : sequence of float, optional
        Replace the study's values of its first grid property (quicker previews).
    echo : file, optional
        Where to print the statistics table.
    executor : pyjsb_highalpha.batch.executors.Executor, optional
        Where the cases run (default: local processes, one per core; serial with ``runner``).

    Returns
    -------
    FigureOutput
        ``sweep`` holds the :class:`~pyjsb_highalpha.batch.ensemble.EnsembleResult`.
    """
    from pyjsb_highalpha.batch.ensemble import ensemble_stats
    from pyjsb_highalpha.batch.spec import load_study

    if isinstance(spec, str):
        if spec not in FIGURES:
            raise InputError(f"unknown figure {spec!r} (registered: {', '.join(FIGURES)})")
        spec = FIGURES[spec]
    study = load_study(spec.study)
    if not study.grid:
        raise InputError(f"figure {spec.id}: study {study.name} has no grid property to plot against")
    prop = next(iter(study.grid))
    changes = {}
    if sweep_values is not None:
        changes["grid"] = {**study.grid, prop: [float(v) for v in sweep_values]}
    study, res, out_dir = _fly_study(spec, study, changes, out_dir, runner=runner, executor=executor, root=root,
                                     progress=progress)
    ens = ensemble_stats(res.records, prop)
    image = out_dir / f"{spec.id}.png"
    name = "Cn0" if prop == CN0 else prop
    fig = ens.plot(image, title=spec.title, xlabel="$C_{n0}$" if prop == CN0 else prop)
    csvs = [res.to_csv(out_dir / f"{spec.id}-cases.csv"), ens.to_csv(out_dir / f"{spec.id}-stats.csv")]
    labels = ens.variants()
    perturb = "; ".join(f"{k} {d} [{a:g}, {b:g}]" for k, (d, a, b) in study.perturb.items()) or "none"
    perturb_s = ", ".join(f"{a:g}-{b:g} s" for k, (d, a, b) in study.perturb.items() if d == "uniform") or perturb
    values = dict(values=_fmt_values(sorted({r["value"] for r in ens.rows})), replicates=study.replicates,
                  perturb=perturb_s, study=study.name, n_cases=len(res.records), hold_s=NormalBand().hold_s)
    for lab in labels:
        values[lab] = _describe_ensemble(ens, lab, name)
    caption = _caption(spec.caption, values)
    table = ens.table_md()
    if echo is not None:
        print(table, file=echo)
    text = (f"# {spec.id}: {spec.title}\n\n![{spec.id}]({image.name})\n\n{caption}\n\n{table}\n\n"
            f"Study: `{spec.study}` ({study.spec_hash()}); perturbation: {perturb}; {res.summary()}.\n")
    cap_file = out_dir / f"{spec.id}.md"
    _write_text(cap_file, text)
    return FigureOutput(spec.id, [image], cap_file, caption, {}, csvs, ens, [fig])


#: per-metric units and axis labels of ``distributions`` figures
_DIST_LABELS = {"peak_alpha_deg": ("peak alpha, deg", "deg"), "heading_change_deg": ("heading change, deg", "deg"),
                "speed_loss_fps": ("speed loss, ft/s", "ft/s"), "altitude_change_ft": ("altitude change, ft", "ft")}
#: axis labels of the map properties
_MAP_LABELS = {"systems/chute/area-sqft": "canopy area, ft$^2$", "systems/chute/line-length-ft": "line length, ft",
               "inertia/xcg-frac-cbar": "cg, fraction of $\\bar c$", CN0: "$C_{n0}$",
               "systems/pilot/entry-stick-norm": "entry stick (elevator), -1 = full aft"}


def _counts(labels) -> str:
    n: dict = {}
    for v in labels:
        v = "failed" if v in (None, "") or (isinstance(v, float) and math.isnan(v)) else str(v)
        n[v] = n.get(v, 0) + 1
    return ", ".join(f"{k} {c}" for k, c in sorted(n.items(), key=lambda kv: (-kv[1], kv[0]))) or "none"


def _spread(values, unit: str) -> str:
    from pyjsb_highalpha.io.plots.maps import quartiles

    v = np.array([np.nan if x is None else float(x) for x in values], dtype=float)
    v = v[np.isfinite(v)]
    if v.size == 0:
        return "no completed replicate"
    q1, med, q3 = quartiles(v)
    return (f"median {med:.1f} {unit}, quartiles {q1:.1f} to {q3:.1f} {unit} (IQR {q3 - q1:.1f}), range "
            f"{v.min():.1f} to {v.max():.1f} {unit}")


def _study_stats(layout: str, records: list, props: list[str], metrics: Sequence[str]) -> tuple[dict, dict]:
    """Caption values and a statistics table (columns) of a study figure's records."""
    ok = [r for r in records if r.get("status") == "ok"]
    vals: dict = {"counts": _counts([r.get("final_state", r.get("attractor")) for r in ok])}
    if layout == "distributions":
        rows = {"metric": [], "n": [], "q1": [], "median": [], "q3": [], "min": [], "max": []}
        from pyjsb_highalpha.io.plots.maps import quartiles

        for m in metrics:
            if m not in _DIST_LABELS:
                continue
            x = np.array([np.nan if r.get(m) is None else float(r[m]) for r in ok], dtype=float)
            x = x[np.isfinite(x)]
            vals[m] = _spread(x, _DIST_LABELS[m][1])
            q1, med, q3 = quartiles(x)
            for k, v in zip(rows, (m, int(x.size), q1, med, q3, float(x.min()) if x.size else math.nan,
                                   float(x.max()) if x.size else math.nan)):
                rows[k].append(v)
        return vals, rows
    px, py = props[0], props[1]
    xs = sorted({float(r[px]) for r in records})
    ys = sorted({float(r[py]) for r in records})
    vals.update(x_values=_fmt_values(xs), y_values=_fmt_values(ys), x_range=f"{min(xs):.3g} to {max(xs):.3g}",
                y_range=f"{min(ys):.3g} to {max(ys):.3g}")
    if layout == "recovery-map":
        rec = [r for r in ok if bool(r.get("recovered"))]
        vals["n_recovered"] = len(rec)
        vals["not_recovered"] = _counts([r.get("final_state") for r in ok if not bool(r.get("recovered"))])
        rows = {"line_value": [], "smallest_recovering": [], "time_to_recover_s": [], "n_recovered": [], "n": []}
        parts = []
        for y in ys:
            ry = sorted((r for r in rec if float(r[py]) == y), key=lambda r: float(r[px]))
            n_y = sum(1 for r in ok if float(r[py]) == y)
            small = float(ry[0][px]) if ry else math.nan
            t = float(ry[0]["time_to_recover_s"]) if ry and ry[0].get("time_to_recover_s") is not None else math.nan
            parts.append(f"{small:g} ({t:.1f} s) at {y:g}" if ry else f"none at {y:g}")
            for k, v in zip(rows, (y, small, t, len(ry), n_y)):
                rows[k].append(v)
        vals["smallest"] = "; ".join(parts)
        ts = [float(r["time_to_recover_s"]) for r in rec if r.get("time_to_recover_s") is not None]
        vals["t_range"] = f"{min(ts):.1f} to {max(ts):.1f} s" if ts else "(none recovered)"
        return vals, rows
    # attractor map: attractors per band of the first property (quarters of its range)
    lo, hi = min(xs), max(xs)
    edges = np.linspace(lo, hi, 5)
    rows = {"band_low": [], "band_high": [], "attractor": [], "n": []}
    parts = []
    for a, b in zip(edges[:-1], edges[1:]):
        inband = [r for r in ok if a <= float(r[px]) <= b and (float(r[px]) < b or b == hi)]
        txt = _counts([r.get("attractor") for r in inband])
        parts.append(f"{a:.3f}-{b:.3f}: {txt}")
        for lab in sorted({str(r.get("attractor")) for r in inband}):
            for k, v in zip(rows, (float(a), float(b), lab, sum(1 for r in inband if str(r.get("attractor")) == lab))):
                rows[k].append(v)
    vals["bands"] = "; ".join(parts)
    return vals, rows


def _md_table(rows: dict) -> str:
    keys = list(rows)
    if not keys:
        return ""
    lines = ["| " + " | ".join(keys) + " |", "|" + "---|" * len(keys)]
    for i in range(len(rows[keys[0]])):
        lines.append("| " + " | ".join(_cell(rows[k][i]) for k in keys) + " |")
    return "\n".join(lines)


def run_study_figure(spec: FigureSpec | str, out_dir, *, runner: Runner | None = None, progress=STDERR, root=None,
                     echo=None, executor=None, replicates: int | None = None,
                     until: float | None = None) -> FigureOutput:
    """Run a ``study`` figure through :mod:`pyjsb_highalpha.batch`: map or Monte-Carlo spread, caption, tables.

    The study's records are drawn by :mod:`pyjsb_highalpha.io.plots.maps`
    according to ``spec.layout`` (:data:`STUDY_LAYOUTS`): ``recovery-map`` and
    ``attractor-map`` over the study's first two design properties,
    ``distributions`` of its metrics over the replicates.

    Parameters
    ----------
    spec : FigureSpec or str
        The figure or its id.
    out_dir : path
        Output folder: ``<id>.png``, ``<id>.md``, ``<id>-cases.csv`` (every
        case's record), ``<id>-stats.csv`` (the caption's numbers as a table)
        and the study's results folder ``<id>-study/`` (regenerated).
    runner : callable, optional
        ``runner(script_path, settings) -> source`` (tests); given, the cases run serially in this process.
    progress : file or None
        Progress stream.
    root : path-like, optional
        JSBSim root (default: the package's, resolved by each worker).
    echo : file, optional
        Where to print the statistics table.
    executor : pyjsb_highalpha.batch.executors.Executor, optional
        Where the cases run (default: local processes, one per core; serial with ``runner``).
    replicates : int, optional
        Replace the study's replicates (quicker previews, tests).
    until : float, optional
        Replace the study's end time, s (quicker previews, tests).

    Returns
    -------
    FigureOutput
        ``sweep`` is None; ``figures`` holds the figure drawn.

    Raises
    ------
    InputError
        An unknown figure id, a map study with fewer than two design properties.
    """
    from pyjsb_highalpha.batch.spec import load_study
    from pyjsb_highalpha.io.plots.maps import plot_attractor_map, plot_distributions, plot_recovery_map

    if isinstance(spec, str):
        if spec not in FIGURES:
            raise InputError(f"unknown figure {spec!r} (registered: {', '.join(FIGURES)})")
        spec = FIGURES[spec]
    study = load_study(spec.study)
    props = list(study.grid) or list(study.ranges)
    if spec.layout != "distributions" and len(props) < 2:
        raise InputError(f"figure {spec.id}: study {study.name} needs two design properties for a map "
                         f"(has {len(props)})")
    changes: dict = {}
    if replicates is not None:
        changes["replicates"] = int(replicates)
    if until is not None:
        changes["until"] = float(until)
    study, res, out_dir = _fly_study(spec, study, changes, out_dir, runner=runner, executor=executor, root=root,
                                     progress=progress)
    records = res.records
    ok = [r for r in records if r.get("status") == "ok"]
    table = {k: [r.get(k) for r in ok] for k in dict.fromkeys(k for r in records for k in r)}
    image = out_dir / f"{spec.id}.png"
    if spec.layout == "recovery-map":
        fig = plot_recovery_map(table, props[0], props[1], image, title=spec.title,
                                xlabel=_MAP_LABELS.get(props[0]), ylabel=_MAP_LABELS.get(props[1]))
    elif spec.layout == "attractor-map":
        fig = plot_attractor_map(table, props[0], props[1], image, title=spec.title,
                                 xlabel=_MAP_LABELS.get(props[0]), ylabel=_MAP_LABELS.get(props[1]),
                                 order=("normal", "recovering", "high alpha", "deep stall", "spin"))
    else:
        cols = [m for m in study.metrics if m in _DIST_LABELS]
        fig = plot_distributions(table, cols, image, title=spec.title, labels=[_DIST_LABELS[m][0] for m in cols])
    vals, stats = _study_stats(spec.layout, records, props, study.metrics)
    t_rec = study.recovery_start_s
    vals.update(study=study.name, n_cases=len(records), seed=study.seed, hold_s=NormalBand().hold_s,
                recovery_start_s=t_rec if t_rec is not None else math.nan)
    caption = _caption(spec.caption, vals)
    from pyjsb_highalpha.core.csvio import write_csv

    stats_csv = out_dir / f"{spec.id}-stats.csv"
    write_csv(stats_csv, stats)
    csvs = [res.to_csv(out_dir / f"{spec.id}-cases.csv"), stats_csv]
    md = _md_table(stats)
    if echo is not None:
        print(md, file=echo)
    failed = len(records) - len(ok)
    text = (f"# {spec.id}: {spec.title}\n\n![{spec.id}]({image.name})\n\n{caption}\n\n{md}\n\n"
            f"Study: `{spec.study}` ({study.spec_hash()}); {failed} case(s) failed; {res.summary()}.\n")
    cap_file = out_dir / f"{spec.id}.md"
    _write_text(cap_file, text)
    return FigureOutput(spec.id, [image], cap_file, caption, {}, csvs, None, [fig])


def _write_text(path: Path, text: str) -> None:
    import os
    import tempfile

    from pyjsb_highalpha.core.outputs import file_mode

    fd, tmp = tempfile.mkstemp(prefix=path.name + ".", suffix=".tmp", dir=path.parent)
    try:
        with os.fdopen(fd, "w") as fh:
            fh.write(text)
        os.chmod(tmp, file_mode())        # mkstemp makes 0600: the one output mode, 0666 less the umask
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise


def reproduce(figures: Sequence[str], out_dir, *, runner: Runner | None = None, progress=STDERR,
              root=None, echo=None, executor=None) -> list[FigureOutput]:
    """Run several figures (``["all"]`` for every registered one), collecting outputs.

    Parameters
    ----------
    figures : sequence of str
        Figure ids, or ``["all"]``.
    out_dir : path
        Output folder.
    runner : callable, optional
        See :func:`default_runner`.
    progress : file or None
        Progress stream of sweeps.
    root : path-like, optional
        JSBSim root (default: the package's).
    echo : file, optional
        Where to print the metrics text.
    executor : pyjsb_highalpha.batch.executors.Executor, optional
        Where the cases of the batch figures run (:func:`run_figure`; started and
        closed by each figure's batch, so one executor serves them all).  ``None``
        (default): each figure's own default.

    Returns
    -------
    list of FigureOutput

    Raises
    ------
    InputError
        An unknown figure id (checked before anything runs).
    """
    ids = list(FIGURES) if list(figures) == ["all"] else list(figures)
    unknown = [f for f in ids if f not in FIGURES]
    if unknown:
        raise InputError(f"unknown figure(s) {', '.join(unknown)} (registered: {', '.join(FIGURES)})")
    return [run_figure(f, out_dir, runner=runner, progress=progress, root=root, echo=echo, executor=executor)
            for f in ids]
