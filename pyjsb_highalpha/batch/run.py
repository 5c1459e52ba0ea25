"""Run a study: check it, fly every missing case on an executor, store each record as it arrives.

:func:`run_study` is the one code path of every executor (serial, local
processes, Dask): the cases are checked against the model once, here, before
any case runs; each case is flown by :func:`run_case` on a worker, which
resolves the JSBSim root *on the worker* (the installed package's
:data:`pyjsb_highalpha.ROOT` unless the study names a root), never from a path
of the submitting machine; the record comes back and is written at once
(:class:`~pyjsb_highalpha.batch.store.ResultStore`).

A case record holds ``case_id``, ``index``, ``variant``, ``replicate``,
``seed``, every property set (its name as the column), the metrics,
``status`` (``"ok"``, ``"diverged"``, ``"error"``), ``error`` (one line),
``wall_s`` (s) and ``worker`` (``host:pid``).
"""
from __future__ import annotations

import os
import socket
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from pyjsb_highalpha.analysis.metrics import RECOVERY_PROP, flight_metrics, recovery_start_from_script
from pyjsb_highalpha.batch.executors import Executor, SerialExecutor
from pyjsb_highalpha.batch.metrics import check_metrics, evaluate
from pyjsb_highalpha.batch.store import ResultStore
from pyjsb_highalpha.batch.study import Case, Study
from pyjsb_highalpha.core.errors import InputError
from pyjsb_highalpha.core.progress import STDERR, Progress
from pyjsb_highalpha.core.results import TableResult, column

__all__ = ["STATUSES", "run_case", "check_study", "StudyResult", "run_study"]

#: values of a record's ``status``
STATUSES = ("ok", "diverged", "error")


def _fly(case: Case):
    from pyjsb_highalpha.sim.runner import Simulation

    if case.script:
        sim = Simulation.from_script(case.script, root=case.root, dt=case.dt, set=dict(case.params))
    else:
        sim = Simulation(case.aircraft, root=case.root, dt=case.dt or 1 / 120, set=dict(case.params),
                         ic=dict(case.ic))
    return sim.run(until=case.until, warn=False)        # the record carries the status


def _one_line(exc: BaseException) -> str:
    return " ".join(f"{type(exc).__name__}: {exc}".split())[:500]


def run_case(case: Case) -> dict:
    """Fly one case and measure it (runs on the worker).

    Parameters
    ----------
    case : Case
        The case; its script is found in the worker's JSBSim root.

    Returns
    -------
    dict
        The case's record (see the module docstring); a case that raises is
        recorded with ``status = "error"`` and its message, a diverged run with
        ``status = "diverged"`` (metrics of what was flown).
    """
    t0 = time.perf_counter()
    rec = {"case_id": case.id, "index": case.index, "variant": case.variant, "replicate": case.replicate,
           "seed": case.seed, **case.params}
    rec.update({m: None for m in case.metrics})
    status, error = "ok", ""
    try:
        res = case.runner(case) if case.runner is not None else _fly(case)
        if getattr(res, "ok", True) is False:
            status, error = "diverged", " ".join(str(getattr(res, "error", "") or "diverged").split())[:500]
        t_rec = case.params.get(RECOVERY_PROP, case.recovery_start_s)
        if t_rec is None and case.script:
            from pyjsb_highalpha.core.paths import find_script, resolve_root

            t_rec = recovery_start_from_script(find_script(case.script, resolve_root(case.root)))
        fm = flight_metrics(res, recovery_start_s=t_rec)
        rec.update(evaluate(case.metrics, res, fm))
    except KeyboardInterrupt:
        raise
    except Exception as exc:                     # a failing case is recorded, the sweep goes on
        status, error = "error", _one_line(exc)
    rec.update(status=status, error=error, wall_s=time.perf_counter() - t0,
               worker=f"{socket.gethostname()}:{os.getpid()}")
    return rec


def _lost(case: Case, exc: BaseException) -> dict:
    """The record of a case whose worker raised outside :func:`run_case` (a worker died...)."""
    rec = {"case_id": case.id, "index": case.index, "variant": case.variant, "replicate": case.replicate,
           "seed": case.seed, **case.params}
    rec.update({m: None for m in case.metrics})
    rec.update(status="error", error=f"worker lost: {_one_line(exc)}", wall_s=None, worker="")
    return rec


def check_study(study: Study, cases=None) -> list[Case]:
    """Check a study against its model before anything runs.

    Loads the script (or aircraft) once in this process and checks every
    property every case sets: it must exist in the model and its value be
    within the property's declared bounds; the metrics must be known.

    Parameters
    ----------
    study : Study
        The study.
    cases : list of Case, optional
        Its cases (default ``study.cases()``).

    Returns
    -------
    list of Case

    Raises
    ------
    InputError
        An unknown metric or property, an out-of-bounds value (one line naming it).
    """
    check_metrics(study.metrics, f"{study.name}: ")
    cases = study.cases() if cases is None else cases
    if not cases:
        raise InputError(f"{study.name}: empty design")
    if study.runner is not None and not study.script and not study.aircraft:
        return cases
    from pyjsb_highalpha.core.settings import check_settings
    from pyjsb_highalpha.fdm.loading import load_aircraft, load_script
    from pyjsb_highalpha.fdm.scripts import check_script_settings, read_script
    from pyjsb_highalpha.sim.hooks import builtin_hook_types

    builtin_hook_types()             # their modules declare the chute's and the unsteady model's bounds
    info = None
    if study.script:
        fdm, path = load_script(study.script, study.root, study.dt)
        info = read_script(path)     # a property a later script event sets is refused, as by Simulation
    else:
        fdm = load_aircraft(study.aircraft, study.root, study.dt or 1 / 120)
    try:
        seen = set()
        for c in cases:
            key = tuple(sorted(c.params.items()))
            if key in seen:
                continue
            seen.add(key)
            check_settings(fdm, c.params, where=f"{study.name}:")
            if info is not None:
                check_script_settings(info, c.params, where=f"{study.name}:")
        if study.ic:
            check_settings(fdm, study.ic, where=f"{study.name}: ic")
        pm = fdm.get_property_manager()
        for name in study.properties():
            if not pm.hasNode(name):
                raise InputError(f"{study.name}: property {name!r} does not exist in the model")
    finally:
        del fdm
    return cases


@dataclass
class StudyResult(TableResult):
    """The records of a study run, and what happened.

    Attributes
    ----------
    study : Study
        The study.
    records : list of dict
        Every case's record, in case order (earlier runs' records included on resume).
    ran : int
        Cases flown by this call.
    skipped : int
        Cases already recorded (resume).
    wall_s : float
        Wall time of this call, s.
    executor : str
        Executor description.
    out : pathlib.Path or None
        Results folder.
    table : pathlib.Path or None
        The consolidated table written.
    """

    study: Study
    records: list
    ran: int = 0
    skipped: int = 0
    wall_s: float = 0.0
    executor: str = ""
    out: Path | None = None
    table: Path | None = None

    def as_dict(self) -> dict[str, np.ndarray]:
        """The records as columns (the union of the records' keys, in first-seen order).

        Returns
        -------
        dict of str to numpy.ndarray
        """
        keys: dict[str, None] = {}
        for r in self.records:
            keys.update(dict.fromkeys(r))
        return {k: column([r.get(k) for r in self.records]) for k in keys}

    @property
    def failed(self) -> int:
        """Number of records whose status is not ``"ok"``."""
        return sum(1 for r in self.records if r.get("status") != "ok")

    @property
    def rate(self) -> float:
        """Cases flown per second of wall time by this call, 1/s."""
        return self.ran / self.wall_s if self.wall_s > 0 else float("nan")

    def summary(self) -> str:
        """One line: cases done, failed, flown now, rate, executor.

        Returns
        -------
        str
        """
        total = len(self.study.cases())
        failed = [r for r in self.records if r.get("status") != "ok"]
        kinds = {}
        for r in failed:
            kinds[r["status"]] = kinds.get(r["status"], 0) + 1
        fail_txt = ", ".join(f"{n} {k}" for k, n in kinds.items()) or "none"
        where = f"; results in {self.table or self.out}" if self.out else ""
        return (f"study {self.study.name}: {len(self.records)}/{total} cases done, failed {len(failed)} "
                f"({fail_txt}); flown now {self.ran} in {self.wall_s:.1f} s ({self.rate:.3g} cases/s) on "
                f"{self.executor}, {self.skipped} already done{where}")


def run_study(study: Study, executor: Executor | None = None, out=None, resume: bool = False,
              progress=STDERR) -> StudyResult:
    """Run every (missing) case of a study.

    Parameters
    ----------
    study : Study
        The study.
    executor : Executor, optional
        Where to run (default :class:`~pyjsb_highalpha.batch.executors.SerialExecutor`).
    out : str or pathlib.Path, optional
        Results folder: each record written as its case finishes, the table at the end.
    resume : bool
        Run only the cases without a record in ``out``.
    progress : file or None
        Progress bar stream (rate and ETA; the default standard error shows it
        on a terminal only, an explicit stream always; ``None``: silent).

    Returns
    -------
    StudyResult

    Raises
    ------
    InputError
        A bad study, an unusable or foreign results folder, an unreachable
        scheduler -- all before any case runs.
    """
    t0 = time.perf_counter()
    executor = executor or SerialExecutor()
    cases = check_study(study)
    store = None
    if out is not None:
        store = ResultStore(out, study)
        store.check(resume)
    elif resume:
        raise InputError("--resume needs --out DIR")
    executor.start()                        # an unreachable scheduler fails here, before any case
    try:
        done = store.open(resume) if store is not None else 0
        have = store.done_ids() if store is not None else set()
        todo = [c for c in cases if c.id not in have]
        records = {}
        if store is not None:
            records = {r["case_id"]: r for r in store.records()}
        bar = None
        if progress is not None and todo:
            bar = Progress(len(todo), study.name, unit="cases", stream=progress,
                           enabled=None if progress is STDERR else True, updates=min(len(todo), 200))
        n = 0
        for rec in executor.map_unordered(run_case, todo, on_error=_lost):
            if store is not None:
                store.write(rec)
            records[rec["case_id"]] = rec
            n += 1
            if bar is not None:
                bar.update(n)
        if bar is not None:
            bar.close()
        table = store.consolidate() if store is not None else None
    finally:
        executor.close()
    ordered = sorted(records.values(), key=lambda r: r["index"])
    return StudyResult(study, ordered, ran=len(todo), skipped=done, wall_s=time.perf_counter() - t0,
                       executor=executor.describe(), out=None if out is None else Path(out), table=table)
