"""The estimators of the study, by the names its tables use.

MSD-LS, CIS and MSD-WLS run in the C core through ``pyaoa`` (batched, GIL
released, ``on_error="nan"``); the conventional LS, BR-PLE and the MLE are
the NumPy baselines of :mod:`pyaoa_study.baselines`, vectorised over the
batch.  Every method returns positions with NaN where it failed: a failure
is never dropped silently (the statistics count it).
"""

from __future__ import annotations

import time
from typing import Callable, Dict, Sequence, Tuple

import numpy as np

import pyaoa

from . import baselines
from .crlb import crlb_trace
from .scenario import Scenario

__all__ = ["DEFAULT_METHODS", "MLE_MAX_ITER", "core_position", "sq_err",
           "method_fn", "run_methods"]

#: method names, in table order ("CRLB" is the bound, not an estimator)
DEFAULT_METHODS = ("CRLB", "LS", "MSD-LS", "CIS K=3", "CIS K=20", "BR-PLE",
                   "MLE", "MSD-WLS P=1", "MSD-WLS P=2")
#: Gauss-Newton iteration cap of the MLE (a case using all is "flagged")
MLE_MAX_ITER = 50

#: f(scenario) -> (positions with NaN for failures, flagged count)
MethodFn = Callable[[Scenario], Tuple[np.ndarray, int]]


def core_position(res) -> np.ndarray:
    """A core result's positions as float64, NaN where the status is not OK."""
    pos = np.array(res.position, dtype=np.float64, copy=True)
    pos[np.asarray(res.status) != pyaoa.OK] = np.nan
    return pos


def sq_err(pos, source) -> np.ndarray:
    """Per-trial squared error ||pos - source||^2, NaN where not finite."""
    e = np.sum((np.asarray(pos, dtype=np.float64) - source) ** 2, axis=-1)
    return np.where(np.isfinite(e), e, np.nan)


def _robust(fn, scen: Scenario):
    """Run a NumPy baseline on the batch; if a linear-algebra error aborts
    the batch, rerun case by case, ``None`` for the failing cases."""
    try:
        return fn(scen.positions, scen.azimuth, scen.elevation)
    except np.linalg.LinAlgError:
        outs = []
        for i in range(scen.positions.shape[0]):
            try:
                outs.append(fn(scen.positions[i:i + 1], scen.azimuth[i:i + 1],
                               scen.elevation[i:i + 1]))
            except np.linalg.LinAlgError:
                outs.append(None)
        return outs


def _position_or_nan(result):
    return np.full((1, 3), np.nan) if result is None else result.position


def _baseline(fn, flags: Callable) -> MethodFn:
    """A NumPy baseline as a method: ``fn(pos, az, el)`` returns a result
    with ``.position``; ``flags(result)`` counts its flagged cases."""
    def run(s: Scenario):
        with np.errstate(all="ignore"):
            r = _robust(fn, s)
        if isinstance(r, list):
            pos = np.concatenate([_position_or_nan(o) for o in r])
            return pos, int(sum(flags(o) for o in r if o is not None))
        return np.asarray(r.position, dtype=np.float64), int(flags(r))
    return run


class _Position:
    """Adapter giving a bare position array the ``.position`` of a result."""

    def __init__(self, position):
        self.position = position


def _conventional_ls(p, a, e):
    return _Position(baselines.conventional_ls(p, a, e))


def _mle(p, a, e):
    return baselines.mle(p, a, e, max_iter=MLE_MAX_ITER)


def _core(estimator: Callable, **options) -> MethodFn:
    return lambda s: (core_position(estimator(
        s.positions, s.azimuth, s.elevation, on_error="nan", **options)), 0)


def _option(name: str) -> int:
    return int(name.split("=", 1)[1])


def method_fn(name: str) -> MethodFn:
    """Estimator by table name; returns f(scenario) -> (positions with NaN
    for failures, flagged count).  ``flagged``: BR-PLE cases that fell
    back to the WLS stage; MLE cases that used all Gauss-Newton iterations;
    0 otherwise.  An MLE case whose status is MIXED or FAILED has a NaN
    position, so it counts as a failure (none occur on the paper's
    geometry: 0 in 32000 trials per configuration, measured)."""
    if name == "LS":
        return _baseline(_conventional_ls, lambda _r: 0)
    if name == "MSD-LS":
        return _core(pyaoa.msd_ls)
    if name.startswith("CIS K="):
        return _core(pyaoa.cis, iterations=_option(name))
    if name.startswith("MSD-WLS P="):
        return _core(pyaoa.msd_wls, passes=_option(name))
    if name == "BR-PLE":
        return _baseline(baselines.br_ple, lambda r: r.n_fallback)
    if name == "MLE":
        return _baseline(_mle, lambda r: np.sum(r.iterations >= MLE_MAX_ITER))
    raise ValueError(f"unknown method {name!r}")


def _crlb_sq(scen: Scenario) -> np.ndarray:
    with np.errstate(all="ignore"):
        sq = crlb_trace(scen.positions, scen.source, scen.sigma)
    return np.where(np.isfinite(sq) & (sq > 0), sq, np.nan)


def run_methods(scen: Scenario, methods: Sequence[str] = DEFAULT_METHODS) -> Dict:
    """Run every method on one batch of trials.

    Returns ``{method: {"sq": per-trial squared errors (NaN = failure),
    "flagged": int, "seconds": float}}``; for ``"CRLB"``, ``sq`` holds the
    per-trial trace of the CRLB (its mean is the bound on the MSE).
    """
    out = {}
    for name in methods:
        t0 = time.perf_counter()
        if name == "CRLB":
            sq, flagged = _crlb_sq(scen), 0
        else:
            pos, flagged = method_fn(name)(scen)
            sq = sq_err(pos, scen.source)
        out[name] = {"sq": sq, "flagged": int(flagged),
                     "seconds": time.perf_counter() - t0}
    return out
