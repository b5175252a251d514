"""The study's Monte Carlo engine (``pyaoa_study.engine``, ``reproduce
--scheduler``) against its workers: throughput of one fixed workload
(the rare-event experiment's chunks: FDE on fault-free trials at M = 20)
serially, on a local process pool and on a Dask LocalCluster of 1 and 2
workers, and the overhead per task (chunks of one trial).

Every runner is started (and warmed up: one pass) before any timing, and
the passes of all of them are taken in turn (serial, processes:1,
processes:2, local-dask:1, ...) so that the load of the other processes
on a shared machine hits them alike; best pass of each.  The outputs of
every runner are compared with the serial one's (the engine's promise:
the same numbers whatever ran them)."""

from __future__ import annotations

import math
from typing import Callable, List

from .environment import loadavg
from .settings import Config
from .timing import alternated

#: trials and chunks of the timed workload (full run; quick: a sliver)
WORK = {"full": (24, 50_000), "quick": (4, 2_000)}
#: tasks of the overhead measurement (one trial each)
OVERHEAD_TASKS = {"full": 200, "quick": 20}


def _tiny(_rng, n):
    """A task that does (almost) nothing: the runner's own cost per task."""
    return int(n)


def _have_dask() -> bool:
    try:
        import distributed  # noqa: F401
    except ImportError:
        return False
    return True


def measure_engine(cfg: Config, log: Callable) -> List[dict]:
    """One dict per (scheduler, workers): trials/s of the workload, the
    speed-up over serial, seconds per task of the overhead batch, same
    results as serial."""
    from pyaoa_study import engine
    from pyaoa_study.rare import RARE_PFA, _rare_chunk

    size = "quick" if cfg.quick else "full"
    n_chunks, per = WORK[size]
    sigma = math.sqrt(1e-3)
    work = [(_rare_chunk, (20, sigma, tuple(RARE_PFA)), 1, (10, 20, c), per)
            for c in range(n_chunks)]
    tiny = [(_tiny, (), 1, (0, 0, c), 1) for c in range(OVERHEAD_TASKS[size])]
    # quick (a smoke run, seconds): serial and one pool of 2
    specs = [("serial", 1), ("processes", 2)] if cfg.quick else [
        ("serial", 1), ("processes", 1), ("processes", 2)]
    if not cfg.quick and _have_dask():
        specs += [("local-dask", 1), ("local-dask", 2)]
    runners = []
    try:
        for name, w in specs:
            log(f"engine: starting {name} ({w} workers)")
            runners.append(engine.make_runner(name, w))

        def noop(_msg):
            return None

        def call(r, tasks):
            return lambda: r.map(tasks, noop, "")

        log(f"engine: {n_chunks} chunks of {per:,} trials, passes in turn")
        la0 = loadavg()
        best, med, reps, outs = alternated([call(r, work) for r in runners],
                                           cfg)
        log(f"engine: overhead, {len(tiny)} one-trial tasks")
        tbest, _tmed, _treps, _ = alternated([call(r, tiny) for r in runners],
                                             cfg)
        la1 = loadavg()
    finally:
        for r in runners:
            r.close()
    trials = n_chunks * per
    load = (f"{la0[0]:.2f} -> {la1[0]:.2f}" if la0 and la1 else "unknown")
    return [dict(scheduler=name, workers=w, trials=trials, chunks=n_chunks,
                 best_s=b, median_s=md, reps=reps, rate=trials / b,
                 speedup=best[0] / b, task_s=tb / len(tiny),
                 same=outs[i] == outs[0], load=load)
            for i, ((name, w), b, md, tb) in enumerate(zip(specs, best, med,
                                                             tbest))]
