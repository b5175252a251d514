"""Monte Carlo statistics of the study: errors in dB with their standard
errors, paired differences, and the chi-square / F references of the NEES.

Errors in dB: ``mse_db = 10 log10(mean ||u_hat - u_0||^2)``.  Its Monte
Carlo uncertainty ``mse_se_db`` is the standard error of the mean of the
squared errors, converted to dB by the delta method (10/ln 10 * se / mean);
``median_db`` is 10 log10 of the median squared error.  At high noise the
squared errors are heavy-tailed and the mean is dominated by a few outliers
(then ``mse_se_db`` is large and the median is far below the mean): read
both.  Non-finite entries are failures: counted, never averaged.
"""

from __future__ import annotations

import math
from typing import Dict, Tuple

import numpy as np

__all__ = ["CHI2_3_Q95", "db", "error_stats", "paired_db_diff", "ratio_stats",
           "chi2_3_cdf", "chi2_3_quantile", "f_tail", "nees_reference"]

#: 95% quantile of chi-square with 3 degrees of freedom
CHI2_3_Q95 = 7.814727903251178

_DB = 10.0 / math.log(10.0)  # d(10 log10 x)/dx * x
_NAN = float("nan")


def db(x) -> float:
    """10 log10 x; -inf for 0, NaN for a negative or non-finite x."""
    x = float(x)
    if x > 0 and math.isfinite(x):
        return 10.0 * math.log10(x)
    return float("-inf") if x == 0 else _NAN


def error_stats(sq) -> Dict[str, float]:
    """Summary of per-trial squared errors (non-finite entries = failures).

    Returns a dict with ``n`` (finite trials used), ``n_fail``, ``mse``,
    ``mse_db``, ``mse_se_db`` (standard error of the mean, in dB),
    ``median_db`` and ``p99_db`` (99th percentile).
    """
    sq = np.asarray(sq, dtype=np.float64).reshape(-1)
    e = sq[np.isfinite(sq)]
    n = int(e.size)
    out = {"n": n, "n_fail": int(sq.size - n)}
    if n == 0:
        out.update(mse=_NAN, mse_db=_NAN, mse_se_db=_NAN, median_db=_NAN,
                   p99_db=_NAN)
        return out
    mean = float(np.mean(e))
    se = float(np.std(e, ddof=1) / math.sqrt(n)) if n > 1 else _NAN
    out.update(mse=mean, mse_db=db(mean),
               mse_se_db=_DB * se / mean if mean > 0 else _NAN,
               median_db=db(np.median(e)),
               p99_db=db(np.quantile(e, 0.99)))
    return out


def paired_db_diff(sq_a, sq_b) -> Tuple[float, float]:
    """``mse_db(a) - mse_db(b)`` on the trials where both are finite, and its
    Monte Carlo standard error (delta method on the paired trials:
    se = 10/ln10 * std(e_a/mean_a - e_b/mean_b) / sqrt(n)).  Pairing
    removes the geometry-to-geometry spread both methods share, so the
    uncertainty of a difference is smaller than either MSE's."""
    a = np.asarray(sq_a, dtype=np.float64).reshape(-1)
    b = np.asarray(sq_b, dtype=np.float64).reshape(-1)
    ok = np.isfinite(a) & np.isfinite(b)
    a, b = a[ok], b[ok]
    n = a.size
    if n < 2:
        return _NAN, _NAN
    ma, mb = float(np.mean(a)), float(np.mean(b))
    d = a / ma - b / mb
    return db(ma) - db(mb), _DB * float(np.std(d, ddof=1)) / math.sqrt(n)


def ratio_stats(est, truth: float) -> Dict:
    """Statistics of ``est / truth`` over the finite estimates: ``n``,
    ``n_fail``, ``mean_ratio`` with ``mean_ratio_se``, ``median_ratio``,
    ``std_ratio``."""
    est = np.asarray(est, dtype=np.float64).reshape(-1)
    r = est[np.isfinite(est)] / truth
    n = int(r.size)
    if n == 0:
        return {"n": 0, "n_fail": int(est.size), "mean_ratio": _NAN,
                "mean_ratio_se": _NAN, "median_ratio": _NAN, "std_ratio": _NAN}
    return {"n": n, "n_fail": int(est.size - n),
            "mean_ratio": float(np.mean(r)),
            "mean_ratio_se": float(np.std(r, ddof=1) / math.sqrt(n))
            if n > 1 else _NAN,
            "median_ratio": float(np.median(r)),
            "std_ratio": float(np.std(r, ddof=1)) if n > 1 else _NAN}


def chi2_3_cdf(x):
    """CDF of chi-square with 3 degrees of freedom (closed form)."""
    x = np.maximum(np.asarray(x, dtype=np.float64), 0.0)
    erf_v = np.vectorize(math.erf, otypes=[np.float64])
    return erf_v(np.sqrt(x / 2.0)) - np.sqrt(2.0 * x / math.pi) * np.exp(-x / 2.0)


def chi2_3_quantile(p: float) -> float:
    """Quantile of chi-square(3) by bisection on :func:`chi2_3_cdf`."""
    lo, hi = 0.0, 100.0
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if float(chi2_3_cdf(mid)) < p:
            lo = mid
        else:
            hi = mid
    return 0.5 * (lo + hi)


def f_tail(x: float, d1: int, d2: int, n: int = 20001) -> float:
    """P(F > x) for the F(d1, d2) distribution (d1 >= 2), without SciPy:
    1 - I_t(d1/2, d2/2) at t = d1 x / (d1 x + d2), the regularised
    incomplete beta function by Simpson's rule on the beta density."""
    a, b = 0.5 * d1, 0.5 * d2
    t = d1 * x / (d1 * x + d2)
    if t <= 0:
        return 1.0
    # integrate the Beta(a, b) density over [t, 1] (the tail) in log space
    lg = math.lgamma(a + b) - math.lgamma(a) - math.lgamma(b)
    g = np.linspace(t, 1.0, n)
    with np.errstate(divide="ignore"):
        f = np.exp(lg + (a - 1) * np.log(g) + (b - 1) * np.log1p(-g))
    f[~np.isfinite(f)] = 0.0
    h = (1.0 - t) / (n - 1)
    return float(h / 3 * (f[0] + f[-1] + 4 * f[1:-1:2].sum() + 2 * f[2:-1:2].sum()))


def nees_reference(m: int, estimated: bool) -> Tuple[float, float]:
    """Reference mean NEES and fraction above :data:`CHI2_3_Q95` for a
    calibrated 3-D estimate with M UAVs (2M planes).

    With the noise level given the NEES is chi2(3): (3, 0.05).  With it
    estimated from the residuals (2M - 3 degrees of freedom, independent of
    the estimate in the linear model) NEES / 3 is F(3, 2M - 3): mean
    3 (2M - 3) / (2M - 5) and a heavier tail."""
    if not estimated:
        return 3.0, 0.05
    d2 = 2 * int(m) - 3
    mean = 3.0 * d2 / (d2 - 2) if d2 > 2 else float("inf")
    return mean, f_tail(CHI2_3_Q95 / 3.0, 3, d2)
