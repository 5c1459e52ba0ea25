"""Where the cases run: in this process, in local worker processes, or on a Dask cluster.

Every executor has the same two-call interface used by
:func:`pyjsb_highalpha.batch.run.run_study` (one code path):
``start()`` (connect / spawn; raises a one-line :class:`InputError` when the
cluster cannot be reached) and ``map_unordered(fn, items)`` yielding
``fn(item)`` results as they finish; ``close()`` releases the workers.

* :class:`SerialExecutor` -- this process, in order;
* :class:`LocalExecutor` -- ``N`` worker processes of this machine
  (:class:`concurrent.futures.ProcessPoolExecutor`, ``spawn``: every worker a
  fresh interpreter);
* :class:`DaskExecutor` -- ``dask.distributed``: a ``LocalCluster`` of ``N``
  single-threaded worker processes (``local[:N]``), or a running scheduler
  (``tcp://HOST:PORT``).

:func:`make_executor` builds one from the command-line words.

Examples
--------
>>> ex = make_executor()
>>> ex.start(); sorted(ex.map_unordered(abs, [-2, 1])); ex.close()
[1, 2]
>>> make_executor(dask="udp://x")
Traceback (most recent call last):
...
pyjsb_highalpha.core.errors.InputError: --dask udp://x: give local, local:N or tcp://HOST:PORT
"""
from __future__ import annotations

import os
from typing import Callable, Iterable, Iterator

from pyjsb_highalpha.core.errors import InputError

__all__ = ["WORKER_CONFIG", "Executor", "SerialExecutor", "LocalExecutor", "DaskExecutor", "make_executor",
           "executor_flags"]

#: dask configuration of the LocalCluster's workers (set the same on the workers of a cluster you start:
#: ``DASK_DISTRIBUTED__WORKER__PROFILE__ENABLED=False dask worker ...``)
WORKER_CONFIG = {"distributed.worker.profile.enabled": False,
                 "distributed.admin.system-monitor.interval": "2s",
                 "distributed.admin.tick.interval": "1s",
                 "distributed.worker.memory.monitor-interval": "1s"}


class Executor:
    """Base class: run a function over items, yielding results as they finish.

    Parameters
    ----------
    workers : int
        Number of parallel workers (1 for serial).
    """

    #: short description for summaries
    kind = "serial"

    def __init__(self, workers: int = 1):
        self.workers = int(workers)

    def describe(self) -> str:
        """One-line description (kind and workers).

        Returns
        -------
        str
        """
        return f"{self.kind} ({self.workers} worker{'s' if self.workers != 1 else ''})"

    def start(self) -> None:
        """Get the workers ready (no-op for serial)."""

    def map_unordered(self, fn: Callable, items: Iterable, on_error: Callable | None = None) -> Iterator:
        """Yield ``fn(item)`` for every item, in completion order.

        Parameters
        ----------
        fn : callable
            A module-level function (pickled to the workers by reference).
        items : iterable
            Its arguments, one call each.
        on_error : callable, optional
            ``on_error(item, exc)`` gives the result of an item whose call
            raised or whose worker died (default: the exception propagates).

        Yields
        ------
        object
            ``fn(item)``.
        """
        for it in items:
            try:
                r = fn(it)
            except Exception as exc:
                if on_error is None:
                    raise
                r = on_error(it, exc)
            yield r

    def close(self) -> None:
        """Release the workers."""

    def __enter__(self):
        self.start()
        return self

    def __exit__(self, *exc):
        self.close()


class SerialExecutor(Executor):
    """Run every case in this process, in order."""


class LocalExecutor(Executor):
    """Run the cases in ``workers`` local processes (``spawn`` start method).

    Parameters
    ----------
    workers : int
        Number of worker processes (default: the machine's cores).
    """

    kind = "local processes"

    def __init__(self, workers: int | None = None):
        n = (os.cpu_count() or 1) if workers is None else int(workers)
        if n < 1:
            raise InputError(f"--workers {workers}: must be at least 1")
        super().__init__(n)
        self._pool = None

    def start(self) -> None:
        """Start the process pool."""
        import multiprocessing as mp
        from concurrent.futures import ProcessPoolExecutor

        if self._pool is None:
            self._pool = ProcessPoolExecutor(self.workers, mp_context=mp.get_context("spawn"))

    def map_unordered(self, fn: Callable, items: Iterable, on_error: Callable | None = None) -> Iterator:
        """Yield ``fn(item)`` for every item as the processes finish them.

        Parameters
        ----------
        fn : callable
            Module-level function.
        items : iterable
            Its arguments.
        on_error : callable, optional
            ``on_error(item, exc)`` for an item whose call raised.

        Yields
        ------
        object

        Raises
        ------
        HighAlphaError
            A worker process died (the pool is unusable; finished results were yielded; rerun with resume).
        """
        from concurrent.futures import FIRST_COMPLETED, wait
        from concurrent.futures.process import BrokenProcessPool

        from pyjsb_highalpha.core.errors import HighAlphaError

        self.start()
        todo = iter(items)
        running = {}

        def fill():
            for it in todo:
                running[self._pool.submit(fn, it)] = it
                if len(running) >= 2 * self.workers:
                    break

        fill()
        while running:
            done, _ = wait(running, return_when=FIRST_COMPLETED)
            for f in done:
                it = running.pop(f)
                try:
                    r = f.result()
                except BrokenProcessPool:
                    raise HighAlphaError("a worker process died (crash or killed); the finished cases are "
                                         "recorded, rerun with --resume") from None
                except Exception as exc:
                    if on_error is None:
                        raise
                    r = on_error(it, exc)
                yield r
            fill()

    def close(self) -> None:
        """Shut the pool down (cancelling queued work)."""
        if self._pool is not None:
            self._pool.shutdown(wait=True, cancel_futures=True)
            self._pool = None


class DaskExecutor(Executor):
    """Run the cases on ``dask.distributed``.

    Parameters
    ----------
    address : str or None
        ``tcp://HOST:PORT`` of a running scheduler; ``None`` starts a
        ``LocalCluster`` of ``workers`` single-threaded processes.
    workers : int, optional
        LocalCluster size (default: the machine's cores).
    timeout_s : float
        How long to try to reach the scheduler, s.
    """

    kind = "dask"

    def __init__(self, address: str | None = None, workers: int | None = None, timeout_s: float = 10.0):
        n = (os.cpu_count() or 1) if workers is None else int(workers)
        if n < 1:
            raise InputError(f"--dask local:{workers}: must be at least 1 worker")
        super().__init__(n)
        self.address, self.timeout_s = address, float(timeout_s)
        self.client = None
        self.cluster = None

    def describe(self) -> str:
        """One-line description (scheduler or LocalCluster, workers).

        Returns
        -------
        str
        """
        where = self.address or "LocalCluster"
        return f"dask {where} ({self.workers} worker{'s' if self.workers != 1 else ''})"

    def start(self) -> None:
        """Start the LocalCluster or connect to the scheduler.

        Raises
        ------
        InputError
            dask.distributed not installed, or the scheduler not reachable within ``timeout_s``.
        """
        if self.client is not None:
            return
        try:
            from distributed import Client, LocalCluster
        except ImportError:
            raise InputError("--dask needs dask.distributed: pip install 'pyjsb-highalpha[sweep]'") from None
        if self.address is None:
            import dask

            # the workers' statistical profiler samples the running thread's stack every 10 ms: with a
            # CPU-bound, Python-driven flight loop it costs ~10 % of the case (measured, bench_sweep.py)
            with dask.config.set(WORKER_CONFIG):
                self.cluster = LocalCluster(n_workers=self.workers, threads_per_worker=1, processes=True,
                                            dashboard_address=None)
            self.client = Client(self.cluster)
        else:
            try:
                self.client = Client(self.address, timeout=f"{self.timeout_s}s")
            except (OSError, TimeoutError) as exc:
                msg = " ".join(str(exc).split())[:200]
                raise InputError(f"--dask {self.address}: cannot reach the scheduler within "
                                 f"{self.timeout_s:g} s ({type(exc).__name__}: {msg})") from None
            self.workers = max(1, len(self.client.scheduler_info().get("workers", {})))

    def map_unordered(self, fn: Callable, items: Iterable, on_error: Callable | None = None) -> Iterator:
        """Submit every item and yield the results as the workers finish them.

        Parameters
        ----------
        fn : callable
            Module-level function.
        items : iterable
            Its arguments.
        on_error : callable, optional
            ``on_error(item, exc)`` for an item whose call raised or whose workers died
            (``distributed.KilledWorker``).

        Yields
        ------
        object
        """
        from distributed import as_completed

        self.start()
        items = list(items)
        futures = [self.client.submit(fn, it, pure=False) for it in items]
        index = {f.key: i for i, f in enumerate(futures)}
        try:
            for f in as_completed(futures):
                try:
                    r = f.result()
                except Exception as exc:
                    if on_error is None:
                        raise
                    r = on_error(items[index[f.key]], exc)
                yield r
                f.release()
        finally:
            for f in futures:
                f.cancel()

    def close(self) -> None:
        """Close the client (and the LocalCluster it started)."""
        if self.client is not None:
            self.client.close()
            self.client = None
        if self.cluster is not None:
            self.cluster.close()
            self.cluster = None


def make_executor(workers: int | None = None, dask: str | None = None, *, timeout_s: float = 10.0) -> Executor:
    """The executor named by the command line.

    Parameters
    ----------
    workers : int, optional
        ``--workers N``: N local processes (1 still uses one worker process).
    dask : str, optional
        ``--dask local``, ``local:N`` or ``tcp://HOST:PORT``.
    timeout_s : float
        Scheduler connection timeout, s.

    Returns
    -------
    Executor
        :class:`SerialExecutor` when neither is given.

    Raises
    ------
    InputError
        Both given, or a ``--dask`` value of another form.
    """
    if workers is not None and dask is not None:
        raise InputError("give either --workers or --dask, not both")
    if dask is not None:
        d = str(dask).strip()
        if d == "local":
            return DaskExecutor(None, None, timeout_s)
        if d.startswith("local:"):
            try:
                n = int(d.split(":", 1)[1])
            except ValueError:
                raise InputError(f"--dask {d}: the worker count must be an integer") from None
            return DaskExecutor(None, n, timeout_s)
        if d.startswith("tcp://") and ":" in d[6:]:
            return DaskExecutor(d, None, timeout_s)
        raise InputError(f"--dask {d}: give local, local:N or tcp://HOST:PORT")
    if workers is not None:
        return LocalExecutor(workers)
    return SerialExecutor()


def executor_flags(text: str | None) -> tuple:
    """The ``--workers`` / ``--dask`` equivalent of an ``--executor`` text (the one reading of that vocabulary).

    ``basins --executor`` (deprecated) and
    :func:`pyjsb_highalpha.batch.basins.parse_executor` both go through this
    mapping onto the words of :func:`make_executor`, which every batch
    command shares.

    Parameters
    ----------
    text : str or None
        ``serial`` (or None), ``local`` / ``local:N`` (N local processes;
        ``local``: one per core), ``dask`` / ``dask:N`` (a Dask LocalCluster of
        N workers; ``dask``: one per core) or ``tcp://HOST:PORT`` (a running
        Dask scheduler).

    Returns
    -------
    tuple of (int or None, str or None)
        ``(workers, dask)``: ``(None, None)`` serial, ``(N, None)`` for
        ``--workers N``, ``(None, "local[:N]")`` or ``(None, "tcp://HOST:PORT")``
        for ``--dask``.

    Raises
    ------
    InputError
        Any other text, a worker count that is not a positive integer.

    Examples
    --------
    >>> executor_flags("local:2"), executor_flags("dask:4"), executor_flags("serial")
    ((2, None), (None, 'local:4'), (None, None))
    """
    if text is None or str(text).strip() == "serial":
        return None, None
    s = str(text).strip()
    if s.startswith("tcp://"):
        return None, s
    kind, _, n = s.partition(":")
    if kind in ("local", "dask") and (n == "" or n.isdigit() and int(n) >= 1):
        if kind == "local":
            return (int(n) if n else (os.cpu_count() or 1)), None
        return None, (f"local:{int(n)}" if n else "local")
    raise InputError(f"--executor {s}: give serial, local[:N], dask[:N] or tcp://HOST:PORT")
