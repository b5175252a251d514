"""How a figure is taken: best of timed passes, rotating small batches,
partial big batches for slow methods, extrapolated per-case loops."""

from __future__ import annotations

import math
import time
from typing import Callable, List, Optional

import numpy as np

from .methods import Method
from .records import Record
from .settings import PASS_TARGET, SLOW_PASS, Config


def best_of(run_pass: Callable[[], object], solves: int, cfg: Config,
            warmup: bool = True, min_time: Optional[float] = None):
    """(best s/solve, median s/solve, passes, best CPU s/solve).  The CPU
    time (time.process_time) excludes what other processes took: wall >>
    CPU flags a measurement disturbed by a loaded machine."""
    min_time = cfg.min_time if min_time is None else min_time
    if warmup:
        run_pass()
    times: List[float] = []
    cpu = float("inf")
    total = 0.0
    while True:
        c0 = time.process_time()
        t0 = time.perf_counter()
        run_pass()
        t = time.perf_counter() - t0
        cpu = min(cpu, time.process_time() - c0)
        times.append(t)
        total += t
        if len(times) >= cfg.max_reps:
            break
        need = 2 if times[0] > SLOW_PASS else 3
        if cfg.quick:
            need = 1 if times[0] > 0.05 else 2
        if len(times) >= need and total >= min_time:
            break
    times.sort()
    return (times[0] / solves, times[len(times) // 2] / solves, len(times),
            cpu / solves)


def small_batch_pass(fn, data, n: int, nbig: int):
    """A pass function for batch size n: calls of fn, each on the next n
    cases; calibrated to last about PASS_TARGET.  Returns (pass, solves)."""
    pos, az, el = data
    nviews = max(1, min(nbig // n, 4096))
    if n == 1:
        views = [(pos[i], az[i], el[i]) for i in range(nviews)]
    else:
        views = [(pos[i * n:(i + 1) * n], az[i * n:(i + 1) * n],
                  el[i * n:(i + 1) * n]) for i in range(nviews)]
    fn(*views[0])  # warm-up
    t0 = time.perf_counter()
    fn(*views[1 % nviews])
    once = max(time.perf_counter() - t0, 1e-7)
    calls = max(1, int(math.ceil(PASS_TARGET / once)))
    state = {"i": 0}

    def run():
        i = state["i"]
        for _ in range(calls):
            fn(*views[i])
            i += 1
            if i == nviews:
                i = 0
        state["i"] = i

    return run, calls * n


def alternated(calls: List[Callable[[], object]], cfg: Config):
    """Best and median wall seconds of each call, passes taken in turn
    (first, second, first, ...) after one warm-up each, so that a change
    of the machine's load hits all of them alike (their ratio is what a
    loaded shared machine can still measure); returns (best, median,
    reps, last outputs) lists."""
    outs = [c() for c in calls]
    times: List[List[float]] = [[] for _ in calls]
    t_end = time.perf_counter() + cfg.big_min_time * len(calls)
    while True:
        for i, c in enumerate(calls):
            t0 = time.perf_counter()
            outs[i] = c()
            times[i].append(time.perf_counter() - t0)
        n = len(times[0])
        if n >= cfg.max_reps or (n >= (2 if cfg.quick else 3)
                                 and time.perf_counter() >= t_end):
            break
    best = [min(t) for t in times]
    med = [sorted(t)[len(t) // 2] for t in times]
    return best, med, len(times[0]), outs


def _record(meth: Method, m: int, batch: int, timed: int, figures,
            **kw) -> Record:
    best, med, reps, cpu = figures
    return Record(m, meth.key, meth.label, meth.group, meth.dtype, meth.twin,
                  batch, timed, best * 1e9, med * 1e9, reps,
                  cpu_ns=cpu * 1e9, **kw)


def _cases_within_budget(meth: Method, data, nbig: int, budget: float) -> int:
    """How many cases of the big batch a slow method is timed on."""
    if not meth.slow:
        return nbig
    pos, az, el = data
    probe = min(nbig, 1000)
    t0 = time.perf_counter()
    meth.batch_fn(pos[:probe], az[:probe], el[:probe])
    per = (time.perf_counter() - t0) / probe
    if per * nbig > budget:
        return int(min(nbig, max(probe, budget / per)))
    return nbig


def measure_batch_method(meth: Method, data, nbig: int, m: int,
                         cfg: Config, outputs: dict) -> List[Record]:
    """Small batches and the big batch of a vectorised method; its
    big-batch output goes to ``outputs[meth.key]``."""
    recs = []
    for n in cfg.small:
        run, solves = small_batch_pass(meth.batch_fn, data, n, nbig)
        recs.append(_record(meth, m, n, n,
                            best_of(run, solves, cfg, warmup=False)))
    pos, az, el = data
    budget = cfg.headline_budget if m == cfg.headline_m else cfg.budget
    n_eff = _cases_within_budget(meth, data, nbig, budget)
    box = {}

    def run_big():
        box["u"] = meth.batch_fn(pos[:n_eff], az[:n_eff], el[:n_eff])

    figures = best_of(run_big, n_eff, cfg, warmup=not meth.slow,
                      min_time=cfg.min_time if meth.slow else cfg.big_min_time)
    outputs[meth.key] = box["u"]
    recs.append(_record(meth, m, nbig, n_eff, figures,
                        extrapolated=n_eff < nbig))
    return recs


def measure_loop_method(meth: Method, data, nbig: int, m: int, cfg: Config,
                        outputs: dict) -> List[Record]:
    """A per-case loop, timed on its first cases; the one figure is shown
    for every batch size."""
    pos, az, el = data
    t0 = time.perf_counter()
    meth.case_fn(pos[0], az[0], el[0])
    meth.case_fn(pos[1 % nbig], az[1 % nbig], el[1 % nbig])
    per = max((time.perf_counter() - t0) / 2, 1e-7)
    n_loop = int(min(nbig, max(cfg.loop_min_cases, cfg.loop_time / per)))
    box = {}

    def run():
        box["u"] = np.array([meth.case_fn(pos[i], az[i], el[i])
                             for i in range(n_loop)])

    figures = best_of(run, n_loop, cfg, warmup=False)
    outputs[meth.key] = box["u"]
    return [_record(meth, m, n, n_loop, figures, extrapolated=n > n_loop,
                    note=f"per-case loop over {n_loop} cases")
            for n in tuple(cfg.small) + (nbig,)]
