"""Chunked, seeded Monte Carlo: results that do not depend on where, or in
how many pieces, the trials ran.

Every Monte Carlo point of the study is split into fixed-size chunks of
:data:`CHUNK_TRIALS` trials (the last one shorter).  Chunk ``c`` of point
``p`` of experiment ``e`` draws from its own generator::

    default_rng(SeedSequence(seed, spawn_key=(e, p, c)))

which is ``SeedSequence(seed).spawn(...)[e].spawn(...)[p].spawn(...)[c]``:
a function of (seed, experiment, point, chunk index) alone, never of the
number of chunks in flight, of workers or of machines.  A chunk function
returns per-trial arrays (and integer counts); :func:`merge` combines the
chunks of a point in chunk order (arrays concatenated, counts summed), and
the experiment then computes its statistics on the merged arrays exactly as
on one batch.  So the CSVs are byte-identical whatever runs the chunks.

Runners (:func:`make_runner`): ``serial`` (in this process, the default:
nothing but NumPy), ``processes`` (a local process pool of ``workers``),
``local-dask[:N]`` (a Dask LocalCluster) and a Dask scheduler address
(``tcp://host:port``).  Dask is imported only by the last two.  An
experiment submits all the chunks of all its points at once
(:func:`run_points`) through the current runner (:func:`using`).
"""

from __future__ import annotations

import contextlib
import dataclasses
import math
import os
import time
from typing import Any, Callable, Dict, List, Optional, Sequence, Tuple

import numpy as np

__all__ = ["CHUNK_TRIALS", "Chunk", "chunk_sizes", "chunk_rng", "merge",
           "run_points", "using", "current", "make_runner", "SchedulerError",
           "SerialRunner", "ProcessRunner", "DaskRunner",
           "CONNECT_TIMEOUT"]

#: trials per chunk: part of what a result depends on (with the seed and
#: the trial count), so fixed, never derived from the number of workers
CHUNK_TRIALS = 2000
#: seconds to wait for a Dask scheduler before giving up (exit 2)
CONNECT_TIMEOUT = 10.0


def _cores() -> int:
    """The cores this process may use."""
    try:
        return len(os.sched_getaffinity(0))
    except AttributeError:  # not on Linux
        return os.cpu_count() or 1


class SchedulerError(Exception):
    """The scheduler cannot be used (unreachable, Dask not installed)."""


def chunk_sizes(trials: int, chunk: int = CHUNK_TRIALS) -> List[int]:
    """Sizes of the chunks of a point of ``trials`` trials."""
    trials, chunk = int(trials), int(chunk)
    full, rest = divmod(trials, chunk)
    return [chunk] * full + ([rest] if rest else [])


def chunk_rng(seed: int, key: Sequence[int]) -> np.random.Generator:
    """The generator of the chunk ``key`` = (experiment, point, chunk)."""
    return np.random.default_rng(np.random.SeedSequence(
        int(seed), spawn_key=tuple(int(k) for k in key)))


#: one chunk: (function, args, seed, key, trials); run as
#: ``fn(chunk_rng(seed, key), trials, *args)``
Chunk = Tuple[Callable, tuple, int, Tuple[int, ...], int]


def run_chunk(task: Chunk):
    """Run one chunk (module-level: picklable for a pool or Dask)."""
    fn, args, seed, key, n = task
    return fn(chunk_rng(seed, key), n, *args)


def merge(parts: Sequence[Any]):
    """Combine the results of a point's chunks, in chunk order: arrays
    concatenated along the trial axis, integers summed, floats summed in
    order (wall-clock seconds), dicts / lists / tuples element by element;
    anything else must be equal in every chunk (kept once)."""
    first = parts[0]
    if dataclasses.is_dataclass(first) and not isinstance(first, type):
        # a dataclass (a Scenario): arrays and counts merged, any other
        # field (a sigma) a constant of the point
        kw = {}
        for f in dataclasses.fields(first):
            vals = [getattr(p, f.name) for p in parts]
            if isinstance(vals[0], (np.ndarray, int, np.integer)):
                kw[f.name] = merge(vals)
            else:
                kw[f.name] = _same(vals)
        return dataclasses.replace(first, **kw)
    if isinstance(first, np.ndarray):
        return np.concatenate(parts, axis=0)
    if isinstance(first, dict):
        return {k: merge([p[k] for p in parts]) for k in first}
    if isinstance(first, (list, tuple)):
        out = [merge([p[i] for p in parts]) for i in range(len(first))]
        return type(first)(out) if isinstance(first, tuple) else out
    if isinstance(first, (bool, np.bool_)) or first is None or isinstance(first, str):
        return _same(parts)
    if isinstance(first, (int, np.integer)):
        return int(sum(int(p) for p in parts))
    if isinstance(first, (float, np.floating)):
        total = 0.0
        for p in parts:
            total += float(p)
        return total
    raise TypeError(f"cannot merge chunks of type {type(first).__name__}")


def _same(vals):
    if any(v != vals[0] for v in vals):
        raise ValueError(f"chunks disagree on a constant: {vals!r}")
    return vals[0]


# --------------------------------------------------------------------------
# runners

class _Progress:
    """Chunks done out of the total, reported at most every few seconds."""

    def __init__(self, progress: Callable, label: str, total: int,
                 every: float = 5.0):
        self.progress, self.label, self.total = progress, label, total
        self.every, self.done = every, 0
        self.t0 = self.last = time.perf_counter()

    def step(self) -> None:
        self.done += 1
        now = time.perf_counter()
        if self.done == self.total or now - self.last >= self.every:
            self.last = now
            rate = self.done / max(now - self.t0, 1e-9)
            left = (self.total - self.done) / rate if rate > 0 else math.inf
            self.progress(f"{self.label}: {self.done}/{self.total} chunks"
                          + (f", ~{left:.0f} s left" if self.done < self.total
                             else ""))


class SerialRunner:
    """Every chunk in this process, in order."""

    name = "serial"
    workers = 1

    def map(self, tasks: List[Chunk], progress: Callable, label: str) -> List:
        bar = _Progress(progress, label, len(tasks))
        out = []
        for t in tasks:
            out.append(run_chunk(t))
            bar.step()
        return out

    def close(self) -> None:
        return None


class ProcessRunner:
    """A local process pool of ``workers`` (concurrent.futures)."""

    name = "processes"

    def __init__(self, workers: Optional[int] = None):
        from concurrent.futures import ProcessPoolExecutor
        import multiprocessing as mp
        self.workers = int(workers or _cores())
        # spawn: a fresh interpreter per worker (no forked threads or
        # state); sys.path (the checkout's study/) is passed on by spawn
        self.pool = ProcessPoolExecutor(self.workers,
                                        mp_context=mp.get_context("spawn"))

    def map(self, tasks: List[Chunk], progress: Callable, label: str) -> List:
        from concurrent.futures import as_completed
        bar = _Progress(progress, label, len(tasks))
        futs = {self.pool.submit(run_chunk, t): i for i, t in enumerate(tasks)}
        out: List[Any] = [None] * len(tasks)
        for f in as_completed(futs):
            out[futs[f]] = f.result()
            bar.step()
        return out

    def close(self) -> None:
        self.pool.shutdown()


class DaskRunner:
    """A Dask cluster: ``address`` (``tcp://host:port``) or a LocalCluster
    of ``workers`` single-threaded worker processes (address None)."""

    name = "dask"

    def __init__(self, address: Optional[str] = None,
                 workers: Optional[int] = None,
                 timeout: float = CONNECT_TIMEOUT):
        try:
            import dask  # noqa: F401
            from distributed import Client, LocalCluster
        except ImportError as e:
            raise SchedulerError(
                f"the Dask scheduler needs dask[distributed] ({e}): pip "
                "install 'aoa3d[dask]' or 'dask[distributed]'") from None
        self.cluster = None
        if address is None:
            n = int(workers or _cores())
            self.cluster = LocalCluster(n_workers=n, threads_per_worker=1,
                                        processes=True, dashboard_address=":0")
            self.client = Client(self.cluster)
            self.name = f"local-dask:{n}"
        else:
            try:
                self.client = Client(address, timeout=timeout)
            except Exception as e:  # refused, timed out, a bad address
                raise SchedulerError(
                    f"Dask scheduler {address} unreachable within "
                    f"{timeout:g} s ({type(e).__name__})") from None
            self.name = address
        self._path_to_workers()
        self.workers = len(self.client.scheduler_info().get("workers", {}))

    def _path_to_workers(self) -> None:
        """The checkout's study/ on the workers' sys.path (so that they
        import this package as the client does; a worker without it must
        have aoa3d and the study installed)."""
        import sys
        here = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

        def add(p=here):
            if os.path.isdir(p) and p not in sys.path:
                sys.path.insert(0, p)
        self.client.run(add)

    def map(self, tasks: List[Chunk], progress: Callable, label: str) -> List:
        from distributed import as_completed
        bar = _Progress(progress, label, len(tasks))
        futs = self.client.map(run_chunk, tasks, pure=False)
        index = {f.key: i for i, f in enumerate(futs)}
        out: List[Any] = [None] * len(tasks)
        # the finished futures in batches, each gathered in one call
        # (as_completed(with_results=True) tracked every future from the
        # client's loop and once hung a run in tornado's write buffer)
        for batch in as_completed(futs).batches():
            for f, r in zip(batch, self.client.gather(batch)):
                out[index[f.key]] = r
                bar.step()
        return out

    def close(self) -> None:
        self.client.close()
        if self.cluster is not None:
            self.cluster.close()


def make_runner(scheduler: str = "serial", workers: Optional[int] = None,
                timeout: float = CONNECT_TIMEOUT):
    """The runner a ``--scheduler`` value names: ``serial``,
    ``processes``, ``local-dask`` / ``local-dask:N`` or a Dask scheduler
    address (``tcp://host:port``, ``tls://...``).  SchedulerError if it
    cannot be used."""
    s = scheduler.strip()
    if s == "serial":
        return SerialRunner()
    if s == "processes":
        return ProcessRunner(workers)
    if s == "local-dask" or s.startswith("local-dask:"):
        n = workers
        if ":" in s:
            try:
                n = int(s.split(":", 1)[1])
            except ValueError:
                raise SchedulerError(f"{s}: N must be an "
                                     "integer") from None
        return DaskRunner(None, n, timeout)
    if "://" in s:
        return DaskRunner(s, workers, timeout)
    raise SchedulerError(f"{s!r}: not serial, processes, "
                         "local-dask[:N] or a Dask address tcp://host:port")


_CURRENT: List[Any] = [SerialRunner()]


def current():
    """The runner the experiments use now (serial unless :func:`using`)."""
    return _CURRENT[-1]


@contextlib.contextmanager
def using(runner):
    """Run the experiments of the ``with`` block through ``runner``."""
    _CURRENT.append(runner)
    try:
        yield runner
    finally:
        _CURRENT.pop()


def _noop(*_a, **_k):
    return None


def run_points(points: Sequence[Tuple[Callable, tuple]], trials: int,
               seed: int, experiment: int, label: str = "",
               progress: Callable = _noop, chunk: int = CHUNK_TRIALS,
               first_index: int = 0, indices: Optional[Sequence[int]] = None
               ) -> List:
    """Run ``points`` = [(fn, args)], each ``trials`` trials in chunks,
    through the current runner; point i's chunk c draws from
    ``chunk_rng(seed, (experiment, index_i, c))`` (index_i =
    ``indices[i]`` or ``first_index + i``) and runs ``fn(rng, n, *args)``.
    Returns the merged result of each point, in order."""
    idx = list(indices) if indices is not None else [
        first_index + i for i in range(len(points))]
    tasks, owner = [], []
    sizes = chunk_sizes(trials, chunk)
    for i, (fn, args) in enumerate(points):
        for c, n in enumerate(sizes):
            tasks.append((fn, tuple(args), int(seed),
                          (int(experiment), idx[i], c), n))
            owner.append(i)
    res = current().map(tasks, progress, label or f"experiment {experiment}")
    parts: List[List] = [[] for _ in points]
    for i, r in zip(owner, res):
        parts[i].append(r)
    return [merge(p) for p in parts]
