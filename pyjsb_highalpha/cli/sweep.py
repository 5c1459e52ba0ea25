"""``pyjsb-highalpha sweep``: run a study (TOML) on local cores or a Dask cluster, resumable.

Every case's record is written to ``--out DIR`` as it finishes; the
consolidated table (``results.parquet``, or ``results.csv`` without pyarrow)
at the end; ``--resume`` runs only the cases without a record.  The spec,
the output folder and the cluster are checked before any case runs.
Guide: docs/sweeps.md.

Examples (README)::

    pyjsb-highalpha sweep fig14_ensemble --workers 2 --out fig14-ensemble/
    pyjsb-highalpha sweep my_study.toml --dask local:4 --out runs/
    pyjsb-highalpha sweep my_study.toml --dask tcp://scheduler:8786 --out runs/ --resume
"""
from __future__ import annotations

from pathlib import Path

from pyjsb_highalpha.cli import common

__all__ = ["add_arguments", "command"]


def add_arguments(parser) -> None:
    """Arguments of ``pyjsb-highalpha sweep``.

    Parameters
    ----------
    parser : argparse.ArgumentParser
        The sub-command's parser.
    """
    parser.add_argument("spec", nargs="?", metavar="SPEC.toml",
                        help="study file, or the name of a built-in study (--list)")
    common.add_executor(parser)
    parser.add_argument("--out", type=Path, metavar="DIR",
                        help="results folder (default: ./sweep-<study name>)")
    parser.add_argument("--resume", action="store_true", help="run only the cases without a record in --out")
    parser.add_argument("--list", action="store_true", help="list the built-in studies and exit")


def command(args) -> int:
    """Run ``pyjsb-highalpha sweep``.

    Parameters
    ----------
    args : argparse.Namespace
        Parsed arguments.

    Returns
    -------
    int
        0 (failed cases are recorded and counted in the summary).
    """
    from pyjsb_highalpha.batch.spec import builtin_studies, load_study
    from pyjsb_highalpha.batch.run import run_study
    from pyjsb_highalpha.core.errors import InputError

    if args.list:
        rows = []
        for name in builtin_studies():
            s = load_study(name)
            n = len(s.cases())
            rows.append([name, str(n), f"{'case' if n == 1 else 'cases'}  script {s.script or s.aircraft}"])
        print("\n".join(common.aligned(rows, gap=1, right={1})))
        return 0
    if not args.spec:
        raise InputError("give a study file SPEC.toml (or --list)")
    study = load_study(args.spec)
    out = common.out_folder(args.out if args.out is not None else Path(f"sweep-{study.name}"))
    executor = common.executor(args)
    res = run_study(study, executor=executor, out=out, resume=args.resume)
    print(res.summary())
    return 0
