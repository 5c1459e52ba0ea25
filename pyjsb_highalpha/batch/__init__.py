"""Batch studies: families of flights on local cores or a Dask cluster, resumable.

* :class:`~pyjsb_highalpha.batch.study.Study` -- scenario, design (grid,
  random, Latin hypercube), variants, replicates with per-case seeds, metrics;
* :func:`~pyjsb_highalpha.batch.spec.load_study` -- the same from a TOML file;
* :func:`~pyjsb_highalpha.batch.run.run_study` -- one code path for every
  executor (:mod:`pyjsb_highalpha.batch.executors`: serial, local processes,
  ``dask.distributed``), records written as each case finishes
  (:mod:`pyjsb_highalpha.batch.store`);
* :mod:`pyjsb_highalpha.batch.ensemble` -- median, quartiles and fraction
  recovered of replicated studies (the Fig. 14 ensemble).

Command line: ``pyjsb-highalpha sweep SPEC.toml`` (:mod:`pyjsb_highalpha.cli.sweep`).
"""
from __future__ import annotations

from pyjsb_highalpha.batch.executors import DaskExecutor, LocalExecutor, SerialExecutor, WorkerLost, make_executor
from pyjsb_highalpha.batch.run import StudyInterrupted, StudyResult, run_case, run_study
from pyjsb_highalpha.batch.spec import load_study
from pyjsb_highalpha.batch.store import read_results
from pyjsb_highalpha.batch.study import Case, Study

__all__ = ["Study", "Case", "load_study", "run_study", "run_case", "StudyResult", "read_results",
           "SerialExecutor", "LocalExecutor", "DaskExecutor", "make_executor", "WorkerLost", "StudyInterrupted"]
