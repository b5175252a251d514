"""Rare events: FDE's false-alarm rate at pfa 1e-4, 1e-5 and 1e-6.

No faults, the integrity section's geometry (M UAVs uniform in a 50-cube
around the source at the origin, sigma^2 = -30 dB on both angles, FDE
with the true sigma, one MSD-WLS pass, at most min(8, M - 2) exclusions).
A false alarm is a trial that FDE flags: it excluded a UAV, or returned
``AOA_ERR_UNTRUSTED`` (its first test failed and no exclusion fixed it).
The rate is counted per M and pfa with its exact binomial
(Clopper-Pearson) 95 % interval.

The first test of FDE compares the statistic of the fit to all M UAVs with
the chi-square threshold of ``pfa``, which grows as pfa falls: a trial not
flagged at 1e-4 is not flagged at 1e-5 or 1e-6 (same statistic, higher
threshold).  So every trial runs FDE at 1e-4, and only the trials flagged
there run again at 1e-5, and those flagged at 1e-5 at 1e-6: the counts are
those of running every pfa on every trial (``tests/python/test_rare.py``
checks it), at the cost of about one FDE per trial.

Chunks (:mod:`pyaoa_study.engine`) of :data:`RARE_CHUNK` trials, chunk c
of M's point drawing from ``SeedSequence(seed, spawn_key=(10, i_M, c))``;
a chunk returns counts only, so a run of 10^9 trials needs no memory.
"""

from __future__ import annotations

import math
from typing import Callable, Dict, List, Sequence, Tuple

import numpy as np

import pyaoa

from . import engine
from .integrity import MAX_EXCLUSIONS, SIGMA2_DB, _draw, _finish

__all__ = ["RARE_M", "RARE_PFA", "RARE_TRIAL_FACTOR", "RARE_CHUNK",
           "clopper_pearson", "rare", "fde_alarms"]

RARE_M = (5, 10, 20)
RARE_PFA = (1e-4, 1e-5, 1e-6)
#: trials per M = this times the run's trials per point (10^7 at the
#: default 8000; ``--trials 800000`` gives 10^9, the long form)
RARE_TRIAL_FACTOR = 1250
#: trials per chunk (counts only; about 0.5 s of one core at M = 20)
RARE_CHUNK = 100_000
_EXP = 10
_CUBE = 50.0


def _noop(*_a, **_k):
    return None


def fde_alarms(pos, az, el, sigma: float, m: int, pfa: float):
    """Per trial: flagged (excluded a UAV or UNTRUSTED), excluded, untrusted,
    failed otherwise, of FDE at ``pfa``."""
    r = pyaoa.fde(pos, az, el, sigma=sigma, pfa=pfa,
                  max_exclusions=min(MAX_EXCLUSIONS, m - 2), on_error="nan")
    st = np.asarray(r.status)
    excl = (st == 0) & (np.asarray(r.n_excluded) > 0)
    untr = st == pyaoa.ERR_UNTRUSTED
    other = (st != 0) & ~untr
    return excl | untr, excl, untr, other


def _rare_chunk(rng, n: int, m: int, sigma: float, pfas: Tuple[float, ...]):
    """One chunk: counts per pfa (decreasing), FDE run only on the trials
    flagged at the previous pfa."""
    pos, _src, az, el = _draw(rng, n, m, np.full((n, m, 2), sigma), _CUBE)
    az, el = _finish(az, el)
    out = {}
    for p in pfas:
        flag, excl, untr, other = fde_alarms(pos, az, el, sigma, m, p)
        out[repr(p)] = {"alarms": int(flag.sum()), "excluded": int(excl.sum()),
                        "untrusted": int(untr.sum()),
                        "other_fail": int(other.sum()), "tested": int(flag.size)}
        pos, az, el = pos[flag], az[flag], el[flag]
    return out


# --------------------------------------------------------------------------
# Clopper-Pearson without SciPy

def _log_binom_cdf(k: int, n: int, p: float) -> float:
    """log P(X <= k), X ~ Binomial(n, p), 0 <= k < n, 0 < p < 1: the terms
    summed in log space (log C(n, j) as running sums of logs)."""
    j = np.arange(k + 1, dtype=np.float64)
    logc = np.concatenate(([0.0], np.cumsum(np.log(n - j[:-1]) - np.log(j[1:]))))
    t = logc + j * math.log(p) + (n - j) * math.log1p(-p)
    top = float(np.max(t))
    return top + math.log(float(np.sum(np.exp(t - top))))


def _solve(f: Callable[[float], float], lo: float, hi: float) -> float:
    """The root of a decreasing f on (lo, hi), bisected in log p (fixed
    200 steps: the same bits everywhere)."""
    a, b = math.log(lo), math.log(hi)
    for _ in range(200):
        c = 0.5 * (a + b)
        if f(math.exp(c)) > 0:
            a = c
        else:
            b = c
    return math.exp(0.5 * (a + b))


def clopper_pearson(k: int, n: int, conf: float = 0.95) -> Tuple[float, float]:
    """Exact binomial interval of k successes in n trials: (lower, upper)
    with P(X >= k | lower) = P(X <= k | upper) = (1 - conf) / 2."""
    k, n = int(k), int(n)
    if n <= 0 or not 0 <= k <= n:
        raise ValueError(f"clopper_pearson: need 0 <= k <= n, n > 0 ({k}, {n})")
    a = 0.5 * (1.0 - conf)
    la = math.log(a)
    if k == 0:
        lower = 0.0
    elif k == n:
        lower = a ** (1.0 / n)
    else:
        # P(X >= k | p) = 1 - P(X <= k - 1 | p) increases with p
        lower = _solve(lambda p: a + math.expm1(_log_binom_cdf(k - 1, n, p)),
                       1e-300, 1.0 - 1e-16)
    if k == n:
        upper = 1.0
    elif k == 0:
        upper = -math.expm1(math.log(a) / n)
    else:
        upper = _solve(lambda p: _log_binom_cdf(k, n, p) - la, 1e-300,
                       1.0 - 1e-16)
    return lower, upper


# --------------------------------------------------------------------------

def rare(trials: int = 10**7, seed: int = 1, m_values: Sequence[int] = RARE_M,
         pfas: Sequence[float] = RARE_PFA, sigma2_db: float = SIGMA2_DB,
         progress: Callable = _noop, chunk: int = RARE_CHUNK) -> Dict:
    """FDE's false-alarm rate, no faults, ``trials`` per M.  Returns
    ``{"rows", "params"}``; row columns ``m, pfa, trials, alarms, rate,
    ci_lo, ci_hi`` (Clopper-Pearson 95 %), ``ratio`` (rate / pfa),
    ``ratio_lo, ratio_hi``, ``excluded``, ``untrusted``, ``other_fail``
    (trials that failed otherwise: expected 0)."""
    sigma = math.sqrt(10.0 ** (sigma2_db / 10.0))
    pfas = tuple(sorted((float(p) for p in pfas), reverse=True))
    m_values = [int(m) for m in m_values]
    progress(f"rare: FDE false alarms, M = {m_values}, pfa = "
             f"{', '.join(f'{p:g}' for p in pfas)}; {trials} trials per M")
    merged = engine.run_points([(_rare_chunk, (m, sigma, pfas))
                                for m in m_values], trials, seed, _EXP,
                               "rare", progress, chunk=chunk)
    rows: List[Dict] = []
    for m, got in zip(m_values, merged):
        for p in pfas:
            c = got[repr(p)]
            k = c["alarms"]
            lo, hi = clopper_pearson(k, trials)
            rows.append({"m": m, "pfa": p, "trials": trials, "alarms": k,
                         "rate": k / trials, "ci_lo": lo, "ci_hi": hi,
                         "ratio": k / trials / p, "ratio_lo": lo / p,
                         "ratio_hi": hi / p, "excluded": c["excluded"],
                         "untrusted": c["untrusted"],
                         "other_fail": c["other_fail"]})
    return {"rows": rows,
            "params": {"trials": trials, "seed": seed, "m_values": m_values,
                       "pfa": list(pfas), "sigma2_db": sigma2_db,
                       "sigma": sigma, "cube": _CUBE, "chunk": chunk,
                       "max_exclusions": MAX_EXCLUSIONS}}
