"""``workers=`` scaling: pyaoa's estimators on the big batch with one and
two threads, passes alternated so that both see the same machine load,
and the outputs compared bit for bit."""

from __future__ import annotations

from typing import Callable, List

import numpy as np

from .environment import loadavg
from .methods import estimator_label
from .settings import K_CIS, P_WLS, Config
from .timing import alternated

#: the estimators timed, with their count argument (float64)
ESTIMATORS = (("msd_ls", ()), ("cis", (K_CIS,)), ("msd_wls", (P_WLS,)))
#: thread counts compared (the first is the baseline of the ratio)
WORKERS = (1, 2)


def _cpu_load() -> str:
    """The 1-minute load average, or "unknown"."""
    la = loadavg()
    return "unknown" if la is None else f"{la[0]:.2f}"


def _same_bits(a, b) -> bool:
    """Every field of two results (position, status, ...) bit for bit."""
    return all(np.array_equal(np.ascontiguousarray(x).view(np.uint8),
                              np.ascontiguousarray(y).view(np.uint8))
               for x, y in zip(a, b))


def measure_workers(data, m: int, cfg: Config, log: Callable) -> List[dict]:
    """One dict per estimator: time per solve with each of WORKERS (and
    the threads pyaoa used for it: a small batch stays on one), the
    speed-up of the last over the first, same bits, the load around it."""
    import pyaoa

    pos, az, el = data
    n = az.shape[0]
    out = []
    for name, args in ESTIMATORS:
        log(f"M={m}: workers= scaling, {name} float64")
        fn = getattr(pyaoa, name)
        calls = [lambda w=w: fn(pos, az, el, *args, on_error="nan",
                                workers=w) for w in WORKERS]
        used = [pyaoa._core.plan_threads(name, n, m, args[0] if args else 0, w)
                for w in WORKERS]
        load_before = _cpu_load()
        best, med, reps, outs = alternated(calls, cfg)
        out.append(dict(
            estimator=name, label=estimator_label("pyaoa", name), m=m,
            batch=n, workers=list(WORKERS), threads=used,
            best_ns=[b / n * 1e9 for b in best],
            median_ns=[x / n * 1e9 for x in med], reps=reps,
            speedup=best[0] / best[-1],
            same_bits=all(_same_bits(outs[0], o) for o in outs[1:]),
            load=f"{load_before} -> {_cpu_load()}"))
    return out
