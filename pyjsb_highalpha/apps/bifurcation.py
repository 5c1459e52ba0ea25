"""Bifurcation analysis of an aircraft from a TOML spec: equilibria, continuation, cycles, two-parameter curves.

A spec names the model (:class:`~pyjsb_highalpha.analysis.model.AircraftModel`) and a list of runs; each
run writes CSV tables and a paper-style diagram into the output folder.  Command line:
:mod:`pyjsb_highalpha.cli.bifurcation` (``pyjsb-highalpha bifurcation SPEC.toml --out DIR``); guide:
``docs/bifurcation.md``; built-in specs in ``pyjsb_highalpha/apps/bifurcations/``.  The analyses are
those of :mod:`pyjsb_highalpha.analysis` (:mod:`~pyjsb_highalpha.analysis.branches`,
:mod:`~pyjsb_highalpha.analysis.cycles`, :mod:`~pyjsb_highalpha.analysis.closed_loop`); this module
reads the spec, runs them and writes their tables and diagrams.

Spec (every key optional unless marked)::

    name = "fig6"                        # output file prefix (default: the file's stem)
    [model]
    aircraft = "f16ha"
    scenario = "flat_spin"               # the flight it explains: inherit the script's configuration
    event = "anti-spin"                  #   from this event of the script on (default: its start)
    h_ft = 25000.0                       # frozen altitude, ft (default: the scenario's initial altitude)
    fcs = "direct"                       # or "closed"
    hooks = "default"                    # or "none"
    settings = { "inertia/xcg-frac-cbar" = 0.40 }   # set on top of the scenario's (deliberate differences)

    [[run]]
    kind = "continuation"                # required: equilibria | continuation | cycles | two_parameter
                                         #   | straight_flight (wings-level equilibria, lateral states held)
    name = "elevator"                    # required: file stem of this run's outputs
    parameter = "fcs/elevator-cmd-norm"  # required (two_parameter: parameters = [p1, p2])
    span = [-1.0, 1.0]                   # continuation range (continuation, cycles, two_parameter: of p1)
    start = 1.0                          # parameter value where the start equilibria are searched
    alphas_deg = [5.0, 10.0, ...]        # start grid of the equilibrium search (default: data range / 5 deg)
    omegas = [-2.0, 0.0, 2.0]            # spin rates of the start grid, rad/s
    max_points = 300                     # per direction (two_parameter: per curve; its one-parameter scan >= 200)
    step = 0.02                          # first arclength step (scaled units)
    span2 = [0.25, 0.45]                 # two_parameter: range of p2
    value2 = 0.40                        # two_parameter: p2 at the start (default: the model's value)
    period_guess_s = 4.0                 # cycles: not needed from a Hopf point

Outputs per run ``<name>``: ``<name>.csv`` (every branch point: ``branch``, ``direction``, the
parameter, the states, ``alpha_deg`` ... ``omega_deg_s``, ``stable``, ``n_unstable``),
``<name>-special.csv`` (folds, Hopf and branch points with the same columns plus ``kind``,
``omega_hopf``, ``note``), ``<name>-status.csv`` (why each branch stopped) and ``<name>.png``.
Equilibria runs write ``<name>.csv`` (one row per equilibrium with its classification);
``straight_flight`` runs (:func:`~pyjsb_highalpha.analysis.closed_loop.closed_loop_equilibria`:
``max_points`` parameter values over ``span``, the longitudinal states and the pitch integrator of
``fcs = "closed"`` solved, the lateral ones held) write ``<name>.csv`` with ``stick``, ``alpha_deg``, ``V_fps``, ``theta_deg``, ``tail_deg``,
``integrator_deg`` and ``stable``.

With ``scenario``, the model is
:meth:`AircraftModel.from_scenario <pyjsb_highalpha.analysis.model.AircraftModel.from_scenario>`: the
script's asymmetry, cg, switches and held controls (:func:`pyjsb_highalpha.fdm.scripts.scenario_settings`),
``settings`` on top, the run's parameter swept; ``aircraft`` defaults to the script's.

Errors in the spec (unknown key, missing key, wrong type, unknown property) are one line naming the
file, the run and the key; nothing is computed before the whole spec is checked.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Sequence

import numpy as np

from pyjsb_highalpha.analysis.branches import (ANALYSIS_COLUMNS, branch_tables, find_all_equilibria,
                                               trace_branches, trace_special_curves)
from pyjsb_highalpha.analysis.closed_loop import closed_loop_equilibria
from pyjsb_highalpha.core.errors import HighAlphaError, InputError
from pyjsb_highalpha.core.results import TableResult

__all__ = ["RUN_KINDS", "ModelSpec", "RunSpec", "BifurcationSpec", "BifurcationOutput", "SPEC_DIR", "builtin_specs",
           "load_spec", "parse_spec", "make_model", "branch_columns", "run_spec", "EmptyAnalysisError"]

#: the kinds of run a spec may contain
RUN_KINDS = ("equilibria", "continuation", "cycles", "two_parameter", "straight_flight")
#: folder of the built-in specs
SPEC_DIR = Path(__file__).parent / "bifurcations"

_MODEL_KEYS = {"aircraft": str, "h_ft": float, "fcs": str, "hooks": str, "settings": dict, "scenario": str,
               "event": str}
_RUN_KEYS = {"kind": str, "name": str, "parameter": str, "parameters": list, "span": list, "start": float,
             "alphas_deg": list, "omegas": list, "max_points": int, "step": float, "span2": list, "value2": float,
             "period_guess_s": float, "value": float, "title": str}
_TOP_KEYS = {"name", "model", "run", "title"}
#: columns of the summary table (:meth:`BifurcationOutput.as_dict`) and their types
_SUMMARY = {"run": object, "branch": int, "points": int, "status": object, "n_fold": int, "n_hopf": int,
            "n_branch": int, "f_calls": int, "wall_time_s": float}


class EmptyAnalysisError(HighAlphaError):
    """A run of a spec found nothing (no equilibrium, no curve): the command line's error, exit status 2.

    Constructed like :class:`~pyjsb_highalpha.core.errors.HighAlphaError`: the message, and the
    keywords ``parameter`` and ``value``.
    """


@dataclass
class ModelSpec:
    """The ``[model]`` table of a spec.

    Attributes
    ----------
    aircraft : str
        Aircraft name.
    h_ft : float
        Frozen altitude, ft.
    fcs : str
        ``"direct"`` or ``"closed"``.
    hooks : str
        ``"default"`` or ``"none"``.
    settings : dict
        Properties set on the model (on top of the scenario's configuration).
    scenario : str
        The scenario (script) whose configuration the model inherits ('' for none).
    event : str
        The script event from which on the scenario's configuration is taken ('' for its start).
    """

    aircraft: str = "f16ha"
    h_ft: float = 25000.0
    fcs: str = "direct"
    hooks: str = "default"
    settings: dict = field(default_factory=dict)
    scenario: str = ""
    event: str = ""

    def inherited(self, root=None) -> dict:
        """The scenario's settings the model inherits (:func:`~pyjsb_highalpha.fdm.scripts.scenario_settings`).

        Parameters
        ----------
        root : path-like, optional
            JSBSim root.

        Returns
        -------
        dict of str to float
            Empty without a scenario.
        """
        if not self.scenario:
            return {}
        from pyjsb_highalpha.fdm.scripts import scenario_settings

        return scenario_settings(self.scenario, root, event=self.event or None)[1]

    def configuration(self, root=None) -> dict:
        """Every setting of the model: the scenario's, then :attr:`settings` over them.

        Parameters
        ----------
        root : path-like, optional
            JSBSim root.

        Returns
        -------
        dict of str to float
        """
        return {**self.inherited(root), **self.settings}


@dataclass
class RunSpec:
    """One ``[[run]]`` of a spec (keys in the module doc).

    Attributes
    ----------
    kind : str
        One of :data:`RUN_KINDS`.
    name : str
        File stem of the run's outputs.
    parameters : tuple of str
        The parameter(s) (two for ``two_parameter``).
    span : tuple of float or None
        Range of the (first) parameter.
    start : float or None
        Parameter value of the start search (default: the middle of ``span``, or ``value``).
    alphas_deg : tuple of float or None
        Start grid in alpha, deg.
    omegas : tuple of float
        Start grid in spin rate, rad/s.
    max_points : int
        Largest number of points per direction.
    step : float or None
        First arclength step.
    span2 : tuple of float or None
        Range of the second parameter.
    value2 : float or None
        Second parameter at the start.
    period_guess_s : float or None
        Period guess of a cycle, s.
    title : str
        Figure title.
    """

    kind: str
    name: str
    parameters: tuple
    span: tuple | None = None
    start: float | None = None
    alphas_deg: tuple | None = None
    omegas: tuple = (0.0,)
    max_points: int = 300
    step: float | None = None
    span2: tuple | None = None
    value2: float | None = None
    period_guess_s: float | None = None
    title: str = ""

    def options(self, **changes):
        """The run's step controls (the spec's ``step`` and ``max_points``) as ContinuationOptions.

        The one place where the spec's keys become
        :class:`~pyjsb_highalpha.analysis.continuation_options.ContinuationOptions`.

        Parameters
        ----------
        **changes
            Fields to set instead (``step=None``: the entry point's default step).

        Returns
        -------
        ContinuationOptions
        """
        from pyjsb_highalpha.analysis.continuation_options import ContinuationOptions

        return ContinuationOptions(**{"step": self.step, "max_points": self.max_points, **changes})


@dataclass
class BifurcationSpec:
    """A parsed spec.

    Attributes
    ----------
    name : str
        Prefix of the outputs.
    model : ModelSpec
        The model.
    runs : list of RunSpec
        The runs, in order.
    source : str
        Where the spec came from (for messages).
    title : str
        Title of the whole analysis.
    """

    name: str
    model: ModelSpec
    runs: list
    source: str = ""
    title: str = ""


@dataclass
class BifurcationOutput(TableResult):
    """What :func:`run_spec` produced: one row per branch (or equilibrium set) computed.

    Attributes
    ----------
    spec : BifurcationSpec
        The spec run.
    rows : list of dict
        ``run``, ``branch``, ``points``, ``status``, ``n_fold``, ``n_hopf``, ``n_branch``,
        ``f_calls``, ``seconds`` per branch.
    files : list of pathlib.Path
        CSV and image files written.
    branches : dict
        Run name -> list of branch tables (dicts of columns, with ``special_points``).
    figures : list
        The figures drawn.
    """

    spec: BifurcationSpec
    rows: list = field(default_factory=list)
    files: list = field(default_factory=list)
    branches: dict = field(default_factory=dict)
    figures: list = field(default_factory=list, repr=False)

    def as_dict(self) -> dict:
        """One row per branch computed.

        Returns
        -------
        dict of str to numpy.ndarray
        """
        return {k: np.array([r.get(k) for r in self.rows], dtype=t) for k, t in _SUMMARY.items()}

    @property
    def empty_runs(self) -> list[str]:
        """Runs that found nothing (no equilibrium, no straight-flight solution, no curve), in spec order.

        Returns
        -------
        list of str
        """
        found = {r["run"] for r in self.rows if r.get("points", 0) > 0}
        return [run.name for run in self.spec.runs if run.name not in found]


# ---------------------------------------------------------------------------------------------- spec
def builtin_specs() -> dict[str, Path]:
    """The built-in specs by name.

    Returns
    -------
    dict of str to pathlib.Path
    """
    return {p.stem: p for p in sorted(SPEC_DIR.glob("*.toml"))}


def _typed(where, key, value, want):
    if want is float and isinstance(value, int) and not isinstance(value, bool):
        value = float(value)
    if want is list and isinstance(value, (list, tuple)):
        return list(value)
    if not isinstance(value, want) or isinstance(value, bool) and want is not bool:
        raise InputError(f"{where}: {key} = {value!r} must be a {want.__name__}")
    return value


def _floats(where, key, value, n=None):
    try:
        out = tuple(float(v) for v in value)
    except (TypeError, ValueError):
        raise InputError(f"{where}: {key} = {value!r} must be a list of numbers") from None
    if not all(math.isfinite(v) for v in out):
        raise InputError(f"{where}: {key} = {value!r} has a non-finite value")
    if n is not None and len(out) != n:
        raise InputError(f"{where}: {key} = {value!r} must have {n} values")
    return out


def parse_spec(data: dict, source: str = "spec", default_name: str = "bifurcation") -> BifurcationSpec:
    """Check and parse a spec given as a dict (the TOML's content).

    Parameters
    ----------
    data : dict
        The spec.
    source : str
        Its origin, for messages.
    default_name : str
        Name when the spec has none.

    Returns
    -------
    BifurcationSpec

    Raises
    ------
    InputError
        Unknown, missing or mistyped key (one line naming the file, the run and the key).
    """
    unknown = sorted(set(data) - _TOP_KEYS)
    if unknown:
        raise InputError(f"{source}: unknown key {unknown[0]!r} (expected: {', '.join(sorted(_TOP_KEYS))})")
    m = data.get("model", {})
    if not isinstance(m, dict):
        raise InputError(f"{source}: [model] must be a table")
    bad = sorted(set(m) - set(_MODEL_KEYS))
    if bad:
        raise InputError(f"{source}: [model]: unknown key {bad[0]!r} (expected: {', '.join(_MODEL_KEYS)})")
    mk = {k: _typed(f"{source}: [model]", k, v, _MODEL_KEYS[k]) for k, v in m.items()}
    if "settings" in mk:
        mk["settings"] = {str(k): float(_typed(f"{source}: [model] settings", k, v, float))
                          for k, v in mk["settings"].items()}
    if "scenario" in mk:
        from pyjsb_highalpha.fdm.scripts import scenario_settings

        try:
            ac, _, h0 = scenario_settings(mk["scenario"], event=mk.get("event") or None)
        except HighAlphaError as exc:
            raise InputError(f"{source}: [model] scenario = {mk['scenario']!r}: {exc}") from None
        if mk.setdefault("aircraft", ac) != ac:
            raise InputError(f"{source}: [model] aircraft = {mk['aircraft']!r}, but scenario {mk['scenario']!r} "
                             f"flies {ac!r}")
        if "h_ft" not in mk and h0 is not None:
            mk["h_ft"] = float(h0)
    elif "event" in mk:
        raise InputError(f"{source}: [model] event = {mk['event']!r} needs scenario = NAME")
    model = ModelSpec(**mk)
    if model.fcs not in ("direct", "closed"):
        raise InputError(f"{source}: [model]: fcs = {model.fcs!r} must be 'direct' or 'closed'")
    if model.hooks not in ("default", "none"):
        raise InputError(f"{source}: [model]: hooks = {model.hooks!r} must be 'default' or 'none'")
    runs_in = data.get("run", [])
    if not isinstance(runs_in, list) or not runs_in:
        raise InputError(f"{source}: no [[run]] tables")
    runs = []
    names = set()
    for i, r in enumerate(runs_in, 1):
        where = f"{source}: [[run]] {i}"
        if not isinstance(r, dict):
            raise InputError(f"{where}: must be a table")
        bad = sorted(set(r) - set(_RUN_KEYS))
        if bad:
            raise InputError(f"{where}: unknown key {bad[0]!r} (expected: {', '.join(_RUN_KEYS)})")
        for req in ("kind", "name"):
            if req not in r:
                raise InputError(f"{where}: missing key {req!r}")
        v = {k: _typed(where, k, val, _RUN_KEYS[k]) for k, val in r.items()}
        kind = v["kind"]
        if kind not in RUN_KINDS:
            raise InputError(f"{where}: kind = {kind!r} (expected one of {', '.join(RUN_KINDS)})")
        if v["name"] in names or not v["name"] or "/" in v["name"]:
            raise InputError(f"{where}: name = {v['name']!r} must be unique and a plain file stem")
        names.add(v["name"])
        if kind == "two_parameter":
            if "parameters" not in v or len(v["parameters"]) != 2:
                raise InputError(f"{where}: two_parameter needs parameters = [p1, p2]")
            params = tuple(str(p) for p in v["parameters"])
        else:
            if "parameter" not in v:
                raise InputError(f"{where}: missing key 'parameter'")
            params = (v["parameter"],)
        span = _floats(where, "span", v["span"], 2) if "span" in v else None
        if span is not None and not span[0] < span[1]:
            raise InputError(f"{where}: span = {list(span)} must be increasing")
        if kind in ("continuation", "cycles", "two_parameter", "straight_flight") and span is None:
            raise InputError(f"{where}: missing key 'span'")
        span2 = _floats(where, "span2", v["span2"], 2) if "span2" in v else None
        if kind == "two_parameter" and span2 is None:
            raise InputError(f"{where}: missing key 'span2'")
        start = v.get("start", v.get("value"))
        if start is None:
            if span is None:
                raise InputError(f"{where}: missing key 'value' (the parameter value)")
            start = 0.5 * (span[0] + span[1])
        mp = v.get("max_points", 300)
        if mp < 1:
            raise InputError(f"{where}: max_points = {mp} must be >= 1")
        runs.append(RunSpec(kind=kind, name=v["name"], parameters=params, span=span, start=float(start),
                            alphas_deg=_floats(where, "alphas_deg", v["alphas_deg"]) if "alphas_deg" in v else None,
                            omegas=_floats(where, "omegas", v["omegas"]) if "omegas" in v else (0.0,),
                            max_points=int(mp), step=v.get("step"), span2=span2, value2=v.get("value2"),
                            period_guess_s=v.get("period_guess_s"), title=v.get("title", "")))
        try:
            runs[-1].options()                  # step, max_points as the numerics take them
        except InputError as exc:
            raise InputError(f"{where}: {str(exc).replace('ContinuationOptions: ', '')}") from None
    return BifurcationSpec(name=data.get("name", default_name), model=model, runs=runs, source=source,
                           title=data.get("title", ""))


def load_spec(spec) -> BifurcationSpec:
    """Read a spec: a TOML file, the name of a built-in spec, or a dict.

    Parameters
    ----------
    spec : str, pathlib.Path or dict
        The spec.

    Returns
    -------
    BifurcationSpec

    Raises
    ------
    InputError
        File missing, not text or not TOML, or a spec error (:func:`parse_spec`).
    """
    if isinstance(spec, dict):
        return parse_spec(spec)
    if isinstance(spec, BifurcationSpec):
        return spec
    path = Path(spec)
    if not path.exists() and str(spec) in builtin_specs():
        path = builtin_specs()[str(spec)]
    if not path.is_file():
        raise InputError(f"bifurcation spec {str(spec)!r} not found (built-in: {', '.join(builtin_specs())})")
    from pyjsb_highalpha.core.tomlio import read_toml

    return parse_spec(read_toml(path), str(path), path.stem)      # binary / invalid TOML: one line


def make_model(model: ModelSpec, parameters: Sequence[str], *, root=None):
    """The :class:`~pyjsb_highalpha.analysis.model.AircraftModel` of a ``[model]`` table with the given parameters.

    Parameters
    ----------
    model : ModelSpec
        The model table.
    parameters : sequence of str
        Parameter properties.
    root : path-like, optional
        JSBSim root.

    Returns
    -------
    AircraftModel
    """
    from pyjsb_highalpha.analysis.model import AircraftModel

    hooks = None if model.hooks == "none" else "default"
    if model.scenario:
        return AircraftModel.from_scenario(model.scenario, event=model.event or None, settings=model.settings,
                                           parameters=tuple(parameters), hooks=hooks, fcs=model.fcs, root=root,
                                           h_ft=model.h_ft)
    return AircraftModel(model.aircraft, settings=model.settings, parameters=tuple(parameters), hooks=hooks,
                         fcs=model.fcs, root=root, h_ft=model.h_ft)


# ---------------------------------------------------------------------------------------------- tables
def _column(values) -> np.ndarray:
    """A table column with its type: integers as int, flags as bool, numbers as float, else objects."""
    a = np.asarray(values)
    if a.dtype.kind in "biuf":
        return a
    out = np.empty(len(values), dtype=object)
    out[:] = list(values)
    return out


def _table(cols: dict) -> dict[str, np.ndarray]:
    return {k: _column(v) for k, v in cols.items()}


def branch_columns(tabs, model, pname: str) -> tuple[dict, dict, dict]:
    """The three CSV tables of a continuation run, typed (integer columns are int arrays).

    Parameters
    ----------
    tabs : list of dict
        From :func:`~pyjsb_highalpha.analysis.branches.branch_tables`.
    model : AircraftModel
        The model (its state names).
    pname : str
        Name of the parameter column.

    Returns
    -------
    (dict, dict, dict)
        The branch points (``branch``, ``direction``, the parameter, the states,
        :data:`~pyjsb_highalpha.analysis.branches.ANALYSIS_COLUMNS`, ``stable``, ``n_unstable``), the
        special points and the
        status table (``branch``, ``direction``, ``points``, ``status``); each column a
        numpy array (``branch``, ``direction``, ``points``, ``n_unstable`` of integers).
    """
    cols: dict[str, list] = {}
    sp_cols: dict[str, list] = {}
    st_cols: dict[str, list] = {"branch": [], "direction": [], "points": [], "status": []}
    keys = ["param", *model.state_names, *ANALYSIS_COLUMNS, "stable", "n_unstable"]
    for b, t in enumerate(tabs):
        n = len(t["param"])
        cols.setdefault("branch", []).extend([b] * n)
        cols.setdefault("direction", []).extend([t["direction"]] * n)
        for k in keys:
            cols.setdefault(pname if k == "param" else k, []).extend(np.asarray(t[k]).tolist())
        for sp in t["special_points"]:
            sp_cols.setdefault("branch", []).append(b)
            for k in ("kind", "param", *ANALYSIS_COLUMNS, "omega_hopf", "note"):
                sp_cols.setdefault(pname if k == "param" else k, []).append(sp[k])
        st_cols["branch"].append(b)
        st_cols["direction"].append(t["direction"])
        st_cols["points"].append(n)
        st_cols["status"].append(t["status"])
    return _table(cols), _table(sp_cols), _table(st_cols)


def _write_branches(tabs, model, out_dir: Path, name: str, pname: str) -> list[Path]:
    from pyjsb_highalpha.core.csvio import write_csv

    files = []
    for suffix, c in zip(("", "-special", "-status"), branch_columns(tabs, model, pname)):
        path = out_dir / f"{name}{suffix}.csv"
        if c:
            write_csv(path, c)
            files.append(path)
    return files


def _label(name: str) -> str:
    return {"fcs/elevator-cmd-norm": "elevator command (+1 = full nose-down tail)",
            "inertia/xcg-frac-cbar": "cg, fraction of cbar", "aero/asymmetry/cn0": "yaw asymmetry $C_{n0}$",
            "fcs/aileron-cmd-norm": "aileron command", "fcs/rudder-cmd-norm": "rudder command"}.get(name, name)


def _run_continuation(model, run: RunSpec, out_dir: Path, prefix: str, progress, result: BifurcationOutput):
    import time

    from pyjsb_highalpha.io.plots.bifurcation import plot_branches

    t0 = time.perf_counter()
    calls0 = model.n_calls
    eqs = find_all_equilibria(model, run.start, alphas_deg=run.alphas_deg, omegas=run.omegas)
    traced = trace_branches(model, run.start, run.span, [e.x for e in eqs], options=run.options(),
                            progress=progress)
    tabs = branch_tables(model, traced)
    name = f"{prefix}{run.name}"
    result.files += _write_branches(tabs, model, out_dir, name, run.parameters[0])
    if tabs:                                    # no diagram of nothing: the run is reported empty
        fig = plot_branches(tabs, out_dir / f"{name}.png", xlabel=_label(run.parameters[0]),
                            title=run.title or f"{model.aircraft}: equilibria against {run.parameters[0]}",
                            labels=[f"branch {b}" for b in range(len(tabs))])       # as in the CSVs
        result.files.append(out_dir / f"{name}.png")
        result.figures.append(fig)
    result.branches[run.name] = tabs
    dt = time.perf_counter() - t0
    for b, t in enumerate(tabs):
        kinds = [s["kind"] for s in t["special_points"]]
        result.rows.append({"run": run.name, "branch": b, "points": len(t["param"]), "status": t["status"],
                            "n_fold": kinds.count("fold"), "n_hopf": kinds.count("hopf"),
                            "n_branch": kinds.count("branch"), "f_calls": t["f_calls"],
                            "wall_time_s": dt / max(len(tabs), 1)})
    if not tabs:
        why = (f"no equilibrium found at {run.parameters[0]} = {run.start:g} from {len(eqs.equilibria)} start(s)"
               if not eqs.equilibria else "no branch of two or more points")
        result.rows.append({"run": run.name, "branch": -1, "points": 0, "status": why,
                            "n_fold": 0, "n_hopf": 0, "n_branch": 0, "f_calls": model.n_calls - calls0,
                            "wall_time_s": dt})
    return tabs


def _run_equilibria(model, run: RunSpec, out_dir: Path, prefix: str, result: BifurcationOutput):
    from pyjsb_highalpha.core.csvio import write_csv

    res = find_all_equilibria(model, run.start, alphas_deg=run.alphas_deg, omegas=run.omegas)
    cols = res.as_dict()
    if res.equilibria:
        X = np.array([e.x for e in res.equilibria]).reshape(len(res.equilibria), model.n)
        o = model.outputs(X)
        cols.update({k: np.atleast_1d(o[k]) for k in ANALYSIS_COLUMNS})
        path = out_dir / f"{prefix}{run.name}.csv"
        write_csv(path, _table(cols))
        result.files.append(path)
    result.branches[run.name] = [cols]
    result.rows.append({"run": run.name, "branch": 0 if res.equilibria else -1, "points": len(res),
                        "status": "equilibria" if res.equilibria else
                        f"no equilibrium found at {run.parameters[0]} = {run.start:g} from {res.n_starts} start(s)",
                        "n_fold": 0, "n_hopf": 0, "n_branch": 0, "f_calls": res.n_f_calls, "wall_time_s": 0.0})
    return res


def _run_straight_flight(model, run: RunSpec, out_dir: Path, prefix: str, result: BifurcationOutput):
    from pyjsb_highalpha.core.csvio import write_csv

    values = np.linspace(run.span[0], run.span[1], max(2, run.max_points))
    alphas = run.alphas_deg or (5.0, 10.0, 15.0, 20.0, 25.0, 30.0, 40.0, 50.0, 60.0, 70.0)
    d = closed_loop_equilibria(model, values, alphas)
    if len(d["stick"]):
        path = out_dir / f"{prefix}{run.name}.csv"
        write_csv(path, d)
        result.files.append(path)
    result.branches[run.name] = [d]
    result.rows.append({"run": run.name, "branch": 0 if len(d["stick"]) else -1, "points": len(d["stick"]),
                        "status": "straight flight" if len(d["stick"]) else
                        "no straight-flight equilibrium found", "n_fold": 0, "n_hopf": 0, "n_branch": 0,
                        "f_calls": 0, "wall_time_s": 0.0})
    return d


def _run_cycles(model, run: RunSpec, out_dir: Path, prefix: str, progress, result: BifurcationOutput):
    from pyjsb_highalpha.core.csvio import write_csv

    try:
        from pyjsb_highalpha.analysis.cycles import continue_cycles
    except ImportError:
        result.rows.append({"run": run.name, "branch": -1, "points": 0,
                            "status": "cycles not available (pyjsb_highalpha.analysis.cycles missing)",
                            "n_fold": 0, "n_hopf": 0, "n_branch": 0, "f_calls": 0, "wall_time_s": 0.0})
        return []
    tabs = _run_continuation(model, run, out_dir, prefix, progress, result)
    cyc_tabs = []
    for t in tabs:
        for sp in t["special_points"]:
            if sp["kind"] != "hopf":
                continue
            from pyjsb_highalpha.analysis.continuation import SpecialPoint

            hp = SpecialPoint.from_row(sp)
            try:                        # the spec's step is that of the equilibria: cycles keep their own
                cb = continue_cycles(model, hp, run.span, options=run.options(step=None,
                                                                             max_points=min(run.max_points, 60)),
                                     parameter_name=run.parameters[0])
            except (InputError, np.linalg.LinAlgError) as exc:
                if progress:
                    progress(f"cycle from Hopf at {sp['param']:.4g} failed: {exc}")
                continue
            if not len(cb):
                if progress:
                    progress(f"cycle from Hopf at {sp['param']:.4g} failed: {cb.message}")
                continue
            if progress:
                progress(f"cycles from the Hopf point at {sp['param']:.6g}: {len(cb)} points, {cb.message}")
            cyc_tabs.append({"param": np.asarray(cb.p), "period_s": np.asarray(cb.period),
                             "amplitude": np.asarray(cb.amplitude), "stable": np.asarray(cb.stable),
                             "hopf_p": np.full(len(cb.p), sp["param"]), "status": cb.message})
    if cyc_tabs:
        pname = run.parameters[0]
        c = {"cycle": np.concatenate([np.full(len(t["param"]), i) for i, t in enumerate(cyc_tabs)]),
             "hopf_" + pname: np.concatenate([t["hopf_p"] for t in cyc_tabs]),
             pname: np.concatenate([t["param"] for t in cyc_tabs]),
             "period_s": np.concatenate([t["period_s"] for t in cyc_tabs])}
        amp = np.concatenate([t["amplitude"] for t in cyc_tabs])
        for i, nm in enumerate(model.state_names):
            c[f"amplitude_{nm}"] = amp[:, i]
        c["stable"] = np.concatenate([t["stable"] for t in cyc_tabs]).astype(bool)
        path = out_dir / f"{prefix}{run.name}-cycles.csv"
        write_csv(path, c)
        result.files.append(path)
    result.branches[run.name + "-cycles"] = cyc_tabs
    return cyc_tabs


def _run_two_parameter(model, run: RunSpec, out_dir: Path, prefix: str, progress, result: BifurcationOutput):
    from pyjsb_highalpha.core.csvio import write_csv

    p2 = run.value2 if run.value2 is not None else float(model.fdm[run.parameters[1]])
    found = trace_special_curves(model, run.start, run.span, p2, run.span2, alphas_deg=run.alphas_deg,
                                 omegas=run.omegas, options=run.options(step=None), progress=progress,
                                 p1_name=run.parameters[0], p2_name=run.parameters[1])
    curves = found.curves
    rows: dict[str, list] = {}
    for i, (kind, cv) in enumerate(curves):
        d = cv.as_dict()
        n = len(next(iter(d.values())))
        rows.setdefault("curve", []).extend([i] * n)
        rows.setdefault("kind", []).extend([kind] * n)
        for k in ("p1", "p2"):
            rows.setdefault(k, []).extend(np.asarray(getattr(cv, k)).tolist())
    if rows:
        path = out_dir / f"{prefix}{run.name}.csv"
        write_csv(path, _table(rows))
        result.files.append(path)
        from pyjsb_highalpha.io.plots.bifurcation import plot_two_parameter

        png = out_dir / f"{prefix}{run.name}.png"
        plot_two_parameter([{"kind": k, "p1": c.p1, "p2": c.p2, "start": (c.p1[0], c.p2[0])} for k, c in curves],
                           png, xlabel=_label(run.parameters[0]), ylabel=_label(run.parameters[1]),
                           title=f"{prefix}{run.name}: fold and Hopf curves")
        result.files.append(png)
    status = (f"{len(curves)} curves: " + "; ".join(f"{k} {len(c.p1)} points, {c.message}" for k, c in curves)
              if curves else f"no fold or Hopf curve found ({found.n_equilibria} start equilibria, "
                             f"{len(found.followed)} special points followed)")
    result.rows.append({"run": run.name, "branch": 0 if curves else -1, "points": sum(len(c.p1) for _, c in curves),
                        "status": status, "n_fold": 0, "n_hopf": 0, "n_branch": 0, "f_calls": 0, "wall_time_s": 0.0})
    return curves


def _check_set(settings, where, aircraft, root=None):
    """Every setting within the bounds the aircraft's XML declares (the runner's check), one line naming ``where``."""
    from pyjsb_highalpha.fdm.declarations import Declarations

    declared = Declarations.for_aircraft(aircraft, root)
    for name, value in settings.items():
        try:
            declared.check(name, float(value))
        except InputError as exc:
            prop = declared.find(name)
            param = where if where.isidentifier() else None          # the parameter it names (settings)
            if prop is None or prop.bounds is None:
                raise InputError(f"{where} {name}={value:g}: {exc}", parameter=param, value=value) from None
            note = [prop.unit] if prop.unit not in ("1", "") else []
            if prop.owner != "jsbsim":
                note.append(f"declared in {prop.where}")
            note = f" ({'; '.join(note)})" if note else ""
            raise InputError(f"{where} {name}={value:g}: outside the valid range [{prop.bounds[0]:g}, "
                             f"{prop.bounds[1]:g}]{note}", parameter=param, value=value) from None


def run_spec(spec, out_dir, *, settings=None, root=None, progress=None, echo=None,
             prefix: str | None = None) -> BifurcationOutput:
    """Run every run of a spec; write its CSV tables and diagrams into ``out_dir``.

    Everything is checked before ``out_dir`` is created: the spec, every ``settings`` value against
    its declared bounds (the cg within 0..1 cbar, surface commands within -1..1, ...) and every
    property against the loaded models.  A run that finds nothing (no equilibrium from its start
    grid, no curve) writes its ``-status.csv`` (why) and no diagram, and is listed in
    :attr:`BifurcationOutput.empty_runs` (the command line then exits with an error).

    Parameters
    ----------
    spec : str, pathlib.Path, dict or BifurcationSpec
        The spec (:func:`load_spec`).
    out_dir : str or pathlib.Path
        Output folder (created after the checks).
    settings : mapping of str to float, optional
        Properties set on the model on top of the spec's ``[model] settings`` (``--set``).
    root : path-like, optional
        JSBSim root.
    progress : callable, optional
        ``progress(message)`` for each branch.
    echo : file, optional
        Where to print a summary line per branch.
    prefix : str, optional
        Prefix of the file names (default ``"<spec name>-"``).

    Returns
    -------
    BifurcationOutput

    Raises
    ------
    InputError, UnknownPropertyError
        A bad spec or setting (one line naming it); nothing is written then.
    """
    import dataclasses

    spec = load_spec(spec)
    _check_set(spec.model.settings, f"{spec.source}: [model] settings" if spec.source else "settings",
               spec.model.aircraft, root)
    extra = {str(k): float(v) for k, v in dict(settings or {}).items()}
    _check_set(extra, "settings", spec.model.aircraft, root)
    if extra:
        spec = dataclasses.replace(spec, model=dataclasses.replace(spec.model, settings={**spec.model.settings, **extra}))
    out_dir = Path(out_dir)
    prefix = f"{spec.name}-" if prefix is None else prefix
    models = {}
    for run in spec.runs:                       # every model is built (and every property checked) first
        key = run.parameters
        if key not in models:
            models[key] = make_model(spec.model, run.parameters, root=root)
    out_dir.mkdir(parents=True, exist_ok=True)  # only once everything is known to be valid
    result = BifurcationOutput(spec=spec)
    for run in spec.runs:
        model = models[run.parameters]
        if run.kind == "equilibria":
            _run_equilibria(model, run, out_dir, prefix, result)
        elif run.kind == "continuation":
            _run_continuation(model, run, out_dir, prefix, progress, result)
        elif run.kind == "cycles":
            _run_cycles(model, run, out_dir, prefix, progress, result)
        elif run.kind == "straight_flight":
            _run_straight_flight(model, run, out_dir, prefix, result)
        else:
            _run_two_parameter(model, run, out_dir, prefix, progress, result)
        if echo is not None:
            for r in result.rows:
                if r["run"] != run.name:
                    continue
                if r["points"] == 0:
                    print(f"{run.name}: nothing found: {r['status']}", file=echo)
                else:
                    print(f"{run.name} branch {r['branch']}: {r['points']} points, {r['n_fold']} folds, "
                          f"{r['n_hopf']} Hopf, {r['status']}", file=echo)
    return result

