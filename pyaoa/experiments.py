"""Monte Carlo experiments of the paper's Section V, and the evidence for MSD-WLS.

One function per experiment; each returns plain data (dicts holding lists of
row dicts and NumPy arrays), prints nothing and writes nothing.  The
``reproduce`` subcommand (:mod:`pyaoa.reproduce`) runs them, writes the CSVs,
figures and ``REPRODUCTION.md``, and computes the claims table.

Conventions
-----------
* Geometry and noise: :func:`pyaoa.scenario.paper_scenario` (source at the
  origin, M UAVs uniform in a 50-cube centred on it, real Gaussian angle
  noise of variance sigma^2 = 10**(dB/10) rad^2 on both angles, noisy
  elevations clipped to [-pi/2, pi/2]).
* Seeds: every Monte Carlo point draws from its own generator
  ``numpy.random.default_rng([seed, experiment_id, point_index])``, so a
  point does not depend on which other experiments or points were run.
  All methods at a point see the same trials (paired comparisons).
* Estimators: MSD-LS, CIS and MSD-WLS through the C core (batched, GIL
  released) with ``on_error="nan"``; conventional LS, BR-PLE and the MLE from
  :mod:`pyaoa.baselines` (NumPy, vectorised over the batch).
* Failures are never dropped silently: a trial whose estimate is not finite
  (non-zero core status, or a NaN/inf from a baseline) is counted in
  ``n_fail`` and excluded from that method's statistics; ``n`` counts the
  trials used.
* Errors in dB: ``mse_db = 10 log10(mean ||u_hat - u_0||^2)``.  Its Monte
  Carlo uncertainty ``mse_se_db`` is the standard error of the mean of the
  squared errors, converted to dB by the delta method
  (10/ln 10 * se / mean); ``median_db`` is 10 log10 of the median squared
  error.  At high noise the squared errors are heavy-tailed and the mean is
  dominated by a few outliers (then ``mse_se_db`` is large and the median is
  far below the mean): read both.
"""

from __future__ import annotations

import math
import time
from typing import Callable, Dict, Iterable, List, Sequence, Tuple

import numpy as np

from .scenario import Scenario, paper_scenario

__all__ = [
    "DEFAULT_TRIALS", "FIG3_SIGMA2_DB", "FIG4_M", "FIG5_SIGMA2_DB",
    "WLS_SIGMA2_DB", "DEFAULT_METHODS", "CHI2_3_Q95",
    "error_stats", "paired_db_diff", "chi2_3_cdf", "chi2_3_quantile",
    "f_tail", "nees_reference",
    "msd_wls", "run_methods",
    "fig3", "fig4", "fig5", "noise", "wls", "timing",
]

#: the paper's Monte Carlo trial count
DEFAULT_TRIALS = 8000
#: Fig. 3 noise levels (dB of rad^2): the paper's -30..0, plus -40
FIG3_SIGMA2_DB = (-40.0, -30.0, -25.0, -20.0, -15.0, -10.0, -5.0, 0.0)
#: Fig. 4 UAV counts
FIG4_M = (4, 6, 8, 10, 15, 20, 30, 40)
#: Fig. 5 noise levels
FIG5_SIGMA2_DB = (-30.0, -20.0, -10.0)
#: MSD-WLS evidence noise levels
WLS_SIGMA2_DB = (-40.0, -30.0, -20.0)
#: method names, in table order ("CRLB" is the bound, not an estimator)
DEFAULT_METHODS = ("CRLB", "LS", "MSD-LS", "CIS K=3", "CIS K=20", "BR-PLE",
                   "MLE", "MSD-WLS P=1", "MSD-WLS P=2")
#: 95% quantile of chi-square with 3 degrees of freedom
CHI2_3_Q95 = 7.814727903251178

_DB = 10.0 / math.log(10.0)  # d(10 log10 x)/dx * x
_EXP_ID = {"fig3": 3, "fig4": 4, "fig5": 5, "noise": 6, "wls": 7, "timing": 8}


# --------------------------------------------------------------------------
# statistics helpers

def _db(x):
    x = float(x)
    return 10.0 * math.log10(x) if x > 0 and math.isfinite(x) else (
        float("-inf") if x == 0 else float("nan"))


def error_stats(sq) -> Dict[str, float]:
    """Summary of per-trial squared errors (non-finite entries = failures).

    Returns a dict with ``n`` (finite trials used), ``n_fail``, ``mse``,
    ``mse_db``, ``mse_se_db`` (standard error of the mean, in dB),
    ``median_db`` and ``p99_db`` (99th percentile).
    """
    sq = np.asarray(sq, dtype=np.float64).reshape(-1)
    ok = np.isfinite(sq)
    e = sq[ok]
    n = int(e.size)
    out = {"n": n, "n_fail": int(sq.size - n)}
    if n == 0:
        out.update(mse=float("nan"), mse_db=float("nan"),
                   mse_se_db=float("nan"), median_db=float("nan"),
                   p99_db=float("nan"))
        return out
    mean = float(np.mean(e))
    se = float(np.std(e, ddof=1) / math.sqrt(n)) if n > 1 else float("nan")
    out.update(mse=mean, mse_db=_db(mean),
               mse_se_db=_DB * se / mean if mean > 0 else float("nan"),
               median_db=_db(np.median(e)),
               p99_db=_db(np.quantile(e, 0.99)))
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
        return float("nan"), float("nan")
    ma, mb = float(np.mean(a)), float(np.mean(b))
    d = a / ma - b / mb
    return _db(ma) - _db(mb), _DB * float(np.std(d, ddof=1)) / math.sqrt(n)


def chi2_3_cdf(x):
    """CDF of chi-square with 3 degrees of freedom (closed form)."""
    x = np.maximum(np.asarray(x, dtype=np.float64), 0.0)
    from math import erf
    erf_v = np.vectorize(erf, otypes=[np.float64])
    return erf_v(np.sqrt(x / 2.0)) - np.sqrt(2.0 * x / math.pi) * np.exp(-x / 2.0)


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


# --------------------------------------------------------------------------
# estimators

def msd_wls(positions, azimuth, elevation, passes=1, sigma=None, *,
            on_error="nan"):
    """The one call site of MSD-WLS: ``pyaoa.msd_wls`` (the C core).

    Falls back to ``pyaoa.reference.msd_wls`` only if the public function is
    missing (a build without it); raises ``ImportError`` if neither exists.
    """
    import pyaoa

    fn = getattr(pyaoa, "msd_wls", None)
    if fn is None:
        fn = getattr(pyaoa.reference, "msd_wls", None)
    if fn is None:
        raise ImportError("pyaoa.msd_wls is not available in this build")
    return fn(positions, azimuth, elevation, passes=passes, sigma=sigma,
              on_error=on_error)


def _core_pos(res):
    pos = np.array(res.position, dtype=np.float64, copy=True)
    pos[np.asarray(res.status) != 0] = np.nan
    return pos


def _robust(fn, scen: Scenario):
    """Run a NumPy baseline on the batch; if a linear-algebra error aborts
    the batch, rerun case by case and mark the failing cases NaN."""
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


def _method_fn(name: str) -> Callable[[Scenario], Tuple[np.ndarray, int]]:
    """Estimator by table name; returns f(scenario) -> (positions with NaN
    for failures, flagged count).  ``flagged``: BR-PLE cases that fell
    back to the WLS stage; MLE cases that used all Gauss-Newton iterations;
    0 otherwise."""
    import pyaoa
    from . import baselines

    if name == "LS":
        def f(s):
            with np.errstate(all="ignore"):
                out = _robust(baselines.conventional_ls, s)
            if isinstance(out, list):
                out = np.concatenate([o if o is not None else
                                      np.full((1, 3), np.nan) for o in out])
            return np.asarray(out, dtype=np.float64), 0
        return f
    if name == "MSD-LS":
        return lambda s: (_core_pos(pyaoa.msd_ls(
            s.positions, s.azimuth, s.elevation, on_error="nan")), 0)
    if name.startswith("CIS K="):
        k = int(name.split("=", 1)[1])
        return lambda s: (_core_pos(pyaoa.cis(
            s.positions, s.azimuth, s.elevation, iterations=k,
            on_error="nan")), 0)
    if name.startswith("MSD-WLS P="):
        p = int(name.split("=", 1)[1])
        return lambda s: (_core_pos(msd_wls(
            s.positions, s.azimuth, s.elevation, passes=p,
            on_error="nan")), 0)
    if name == "BR-PLE":
        def f(s):
            with np.errstate(all="ignore"):
                r = _robust(baselines.br_ple, s)
            if isinstance(r, list):
                pos = np.concatenate([o.position if o is not None else
                                      np.full((1, 3), np.nan) for o in r])
                fb = sum(o.n_fallback for o in r if o is not None)
                return pos, int(fb)
            return np.asarray(r.position, dtype=np.float64), r.n_fallback
        return f
    if name == "MLE":
        max_iter = 50

        def f(s):
            with np.errstate(all="ignore"):
                r = _robust(lambda p, a, e: baselines.mle(p, a, e,
                                                          max_iter=max_iter), s)
            if isinstance(r, list):
                pos = np.concatenate([o.position if o is not None else
                                      np.full((1, 3), np.nan) for o in r])
                it = sum(int(np.sum(o.iterations >= max_iter))
                         for o in r if o is not None)
                return pos, it
            return (np.asarray(r.position, dtype=np.float64),
                    int(np.sum(r.iterations >= max_iter)))
        return f
    raise ValueError(f"unknown method {name!r}")


def _sq_err(pos, source):
    e = np.sum((np.asarray(pos, dtype=np.float64) - source) ** 2, axis=-1)
    return np.where(np.isfinite(e), e, np.nan)


def run_methods(scen: Scenario, methods: Sequence[str] = DEFAULT_METHODS):
    """Run every method on one batch of trials.

    Returns ``{method: {"sq": per-trial squared errors (NaN = failure),
    "flagged": int, "seconds": float}}``; for ``"CRLB"``, ``sq`` holds the
    per-trial trace of the CRLB (its mean is the bound on the MSE).
    """
    from .crlb import crlb_trace

    out = {}
    for name in methods:
        t0 = time.perf_counter()
        if name == "CRLB":
            with np.errstate(all="ignore"):
                sq = crlb_trace(scen.positions, scen.source, scen.sigma_az,
                                scen.sigma_el)
            sq = np.where(np.isfinite(sq) & (sq > 0), sq, np.nan)
            flagged = 0
        else:
            pos, flagged = _method_fn(name)(scen)
            sq = _sq_err(pos, scen.source)
        out[name] = {"sq": sq, "flagged": int(flagged),
                     "seconds": time.perf_counter() - t0}
    return out


def _rng(seed, experiment: str, index: int):
    return np.random.default_rng([int(seed), _EXP_ID[experiment], int(index)])


def _noop(*_a, **_k):
    return None


def _method_rows(key: Dict, runs, trials: int) -> List[Dict]:
    rows = []
    for name, r in runs.items():
        row = dict(key)
        row["method"] = name
        row["trials"] = trials
        row.update(error_stats(r["sq"]))
        row["flagged"] = r["flagged"]
        row["seconds"] = r["seconds"]
        rows.append(row)
    return rows


def _clip_info(scen: Scenario, runs) -> Dict:
    """Trials with at least one clipped (|el| = pi/2) elevation, and the
    conventional LS error on those vs the others."""
    clipped = np.any(np.abs(scen.elevation) >= 0.5 * np.pi, axis=-1)
    info = {"clipped_trials": int(np.count_nonzero(clipped))}
    for name in ("LS", "MSD-LS"):
        if name in runs:
            sq = runs[name]["sq"]
            tag = name.lower().replace("-", "_")
            info[f"{tag}_mse_db_clipped"] = error_stats(sq[clipped])["mse_db"]
            info[f"{tag}_mse_db_unclipped"] = error_stats(sq[~clipped])["mse_db"]
            info[f"{tag}_median_db_unclipped"] = error_stats(sq[~clipped])["median_db"]
    return info


# --------------------------------------------------------------------------
# the experiments

ROW_COLUMNS = ("method", "trials", "n", "n_fail", "mse", "mse_db",
               "mse_se_db", "median_db", "p99_db", "flagged", "seconds")


def fig3(trials: int = DEFAULT_TRIALS, sigma2_db: Iterable[float] = FIG3_SIGMA2_DB,
         m: int = 20, methods: Sequence[str] = DEFAULT_METHODS, seed: int = 1,
         cube: float = 50.0, progress: Callable = _noop) -> Dict:
    """Fig. 3: MSE vs noise level sigma^2 at M UAVs.

    Returns ``{"rows": [...], "errors": {(sigma2_db, method): sq}, "clip":
    [...], "params": {...}}``.  Row columns: ``sigma2_db`` and
    :data:`ROW_COLUMNS` (``n_fail`` failures, ``flagged`` as in
    :func:`run_methods`, ``seconds`` wall time of that method on the batch).
    ``clip`` rows: ``sigma2_db``, ``clipped_trials`` (trials with an
    elevation clipped to +-pi/2) and the LS / MSD-LS MSE on the clipped and
    the other trials.
    """
    sigma2_db = [float(s) for s in sigma2_db]
    rows, errors, clip = [], {}, []
    for i, sd in enumerate(sigma2_db):
        progress(f"fig3: sigma^2 = {sd:g} dB ({i + 1}/{len(sigma2_db)})")
        scen = paper_scenario(trials, m=m, sigma2_db=sd, cube=cube,
                              rng=_rng(seed, "fig3", i))
        runs = run_methods(scen, methods)
        rows += _method_rows({"sigma2_db": sd}, runs, trials)
        errors.update({(sd, k): v["sq"] for k, v in runs.items()})
        clip.append({"sigma2_db": sd, **_clip_info(scen, runs)})
    return {"rows": rows, "errors": errors, "clip": clip,
            "params": {"trials": trials, "m": m, "seed": seed, "cube": cube,
                       "sigma2_db": sigma2_db, "methods": list(methods)}}


def fig4(trials: int = DEFAULT_TRIALS, m_values: Iterable[int] = FIG4_M,
         sigma2_db: float = -20.0, methods: Sequence[str] = DEFAULT_METHODS,
         seed: int = 1, cube: float = 50.0, progress: Callable = _noop) -> Dict:
    """Fig. 4: MSE vs number of UAVs M at one noise level.

    Returns ``{"rows", "errors": {(m, method): sq}, "params"}``; row
    columns ``m`` and :data:`ROW_COLUMNS`.
    """
    m_values = [int(v) for v in m_values]
    rows, errors = [], {}
    for i, m in enumerate(m_values):
        progress(f"fig4: M = {m} ({i + 1}/{len(m_values)})")
        scen = paper_scenario(trials, m=m, sigma2_db=sigma2_db, cube=cube,
                              rng=_rng(seed, "fig4", i))
        runs = run_methods(scen, methods)
        rows += _method_rows({"m": m}, runs, trials)
        errors.update({(m, k): v["sq"] for k, v in runs.items()})
    return {"rows": rows, "errors": errors,
            "params": {"trials": trials, "sigma2_db": float(sigma2_db),
                       "seed": seed, "cube": cube, "m_values": m_values,
                       "methods": list(methods)}}


def _first_within(mse_db: Sequence[float], target: float, tol: float):
    """Smallest k from which every later value is within tol of target."""
    k_ok = None
    for k in range(len(mse_db) - 1, -1, -1):
        if abs(mse_db[k] - target) <= tol:
            k_ok = k
        else:
            break
    return k_ok


def fig5(trials: int = DEFAULT_TRIALS, sigma2_db: Iterable[float] = FIG5_SIGMA2_DB,
         iterations: int = 20, m: int = 20, seed: int = 1, cube: float = 50.0,
         slope_points: int = 3, conventional_init: bool = True,
         progress: Callable = _noop) -> Dict:
    """Fig. 5: CIS MSE vs iteration count K = 0..iterations.

    (a) ``init="random"``: start uniform in the cube (side ``cube``, centred
    on the source); (b) ``init="ls"``: the MSD-LS start (the NOTES' "LS
    init"); and, with ``conventional_init``, (c) ``init="conv-ls"``: the
    conventional (tan-form) LS start, which is what the paper's text for
    Fig. 5(b) names.  Same trials for all.  A non-finite start (conventional
    LS can overflow) makes CIS fail: counted in ``n_fail``.
    Returns ``{"rows", "summary", "params"}``.

    Row columns: ``sigma2_db, init, k, trials`` and the :func:`error_stats`
    keys.  ``summary`` (one per sigma^2):

    * ``slope_initial_db``: (a) MSE_dB(K=0) - MSE_dB(K=1), dB per iteration
      (C5's "16.5 dB per iteration"), with ``slope_initial_se_db``;
    * ``slope_mean_db``: (a) mean dB drop per iteration over the first
      ``slope_points`` iterations;
    * ``random_k{K}_minus_ls_k{K}_db`` as ``random_gap_db``: (a) - (b) at the
      last K (0 if (a) has converged to the same points), with its SE;
    * ``converged_fraction``: trials where (a) and (b) at the last K agree to
      1e-3 * cube;
    * ``ls_k_within_0p1``: smallest K from which (b) stays within 0.1 dB of
      its last-K value (C6), ``None`` if never;
    * ``ls_k0_db`` (= MSD-LS), ``ls_klast_db`` and ``ls_gain_db`` = K=0 minus
      last K (negative: iterating makes the MSE worse), with SE;
    * ``convls_k_within_0p1``, ``convls_k0_db``, ``convls_klast_db``: the
      same for (c);
    * ``n_fail``: failed CIS runs, summed over all curves and K.
    """
    import pyaoa

    sigma2_db = [float(s) for s in sigma2_db]
    ks = list(range(int(iterations) + 1))
    rows, summary = [], []
    for i, sd in enumerate(sigma2_db):
        progress(f"fig5: sigma^2 = {sd:g} dB ({i + 1}/{len(sigma2_db)})")
        rng = _rng(seed, "fig5", i)
        scen = paper_scenario(trials, m=m, sigma2_db=sd, cube=cube, rng=rng)
        init = scen.source + rng.uniform(-0.5 * cube, 0.5 * cube,
                                         size=(trials, 3))
        starts = [("random", init), ("ls", None)]
        if conventional_init:
            from .baselines import conventional_ls
            with np.errstate(all="ignore"):
                starts.append(("conv-ls", conventional_ls(
                    scen.positions, scen.azimuth, scen.elevation)))
        curves = {}
        last_pos = {}
        for label, start in starts:
            sqs = []
            for k in ks:
                r = pyaoa.cis(scen.positions, scen.azimuth, scen.elevation,
                              iterations=k, init=start, on_error="nan")
                pos = _core_pos(r)
                sq = _sq_err(pos, scen.source)
                sqs.append(sq)
                row = {"sigma2_db": sd, "init": label, "k": k,
                       "trials": trials}
                row.update(error_stats(sq))
                rows.append(row)
            last_pos[label] = pos
            curves[label] = sqs
        ra = [error_stats(s)["mse_db"] for s in curves["random"]]
        lb = [error_stats(s)["mse_db"] for s in curves["ls"]]
        cv = [error_stats(s)["mse_db"] for s in curves.get("conv-ls", [])]
        sp = min(int(slope_points), len(ks) - 1)
        d0, d0_se = paired_db_diff(curves["random"][0], curves["random"][1]) \
            if len(ks) > 1 else (float("nan"), float("nan"))
        gap, gap_se = paired_db_diff(curves["random"][-1], curves["ls"][-1])
        gain, gain_se = paired_db_diff(curves["ls"][0], curves["ls"][-1])
        diff = np.linalg.norm(last_pos["random"] - last_pos["ls"], axis=-1)
        fin = np.isfinite(diff)
        summary.append({
            "sigma2_db": sd,
            "slope_initial_db": d0, "slope_initial_se_db": d0_se,
            "slope_mean_db": (ra[0] - ra[sp]) / sp if sp > 0 else float("nan"),
            "random_gap_db": gap, "random_gap_se_db": gap_se,
            "converged_fraction": float(np.mean(diff[fin] <= 1e-3 * cube))
            if fin.any() else float("nan"),
            "ls_k_within_0p1": _first_within(lb, lb[-1], 0.1),
            "ls_k0_db": lb[0], "ls_klast_db": lb[-1],
            "ls_gain_db": gain, "ls_gain_se_db": gain_se,
            "convls_k_within_0p1": _first_within(cv, cv[-1], 0.1)
            if cv else None,
            "convls_k0_db": cv[0] if cv else float("nan"),
            "convls_klast_db": cv[-1] if cv else float("nan"),
            "k_last": ks[-1],
            "n_fail": int(sum(np.count_nonzero(~np.isfinite(s))
                              for c in curves.values() for s in c)),
        })
    return {"rows": rows, "summary": summary,
            "params": {"trials": trials, "m": m, "seed": seed, "cube": cube,
                       "iterations": ks[-1], "sigma2_db": sigma2_db,
                       "slope_points": slope_points,
                       "inits": [lab for lab, _ in starts]}}


def _ratio_stats(est, truth) -> Dict:
    est = np.asarray(est, dtype=np.float64).reshape(-1)
    ok = np.isfinite(est)
    r = est[ok] / truth
    n = int(r.size)
    if n == 0:
        nan = float("nan")
        return {"n": 0, "n_fail": int(est.size), "mean_ratio": nan,
                "mean_ratio_se": nan, "median_ratio": nan, "std_ratio": nan}
    return {"n": n, "n_fail": int(est.size - n),
            "mean_ratio": float(np.mean(r)),
            "mean_ratio_se": float(np.std(r, ddof=1) / math.sqrt(n))
            if n > 1 else float("nan"),
            "median_ratio": float(np.median(r)),
            "std_ratio": float(np.std(r, ddof=1)) if n > 1 else float("nan")}


def noise(trials: int = DEFAULT_TRIALS, sigma2_db: Iterable[float] = FIG3_SIGMA2_DB,
          m: int = 20, cis_iterations: int = 3, wls_passes: int = 1,
          m_values: Iterable[int] = (5, 10, 20, 40), m_sigma2_db: float = -20.0,
          seed: int = 1, cube: float = 50.0, progress: Callable = _noop) -> Dict:
    """Noise-level estimates vs the true sigma^2 (C7).

    Estimators: ``"CIS sigma2_paper"`` (the paper's eq. ``sigma2`` as
    printed, from CIS with ``cis_iterations``), ``"CIS sigma2"`` (the
    consistent estimator from the MSD-LS residuals) and ``"MSD-WLS sigma2"``
    (weighted residual variance of MSD-WLS, ``wls_passes``).

    Two sweeps: over ``sigma2_db`` at ``m`` UAVs (``sweep="sigma2"``), and
    over ``m_values`` at ``m_sigma2_db`` (``sweep="m"``; how the paper's
    estimator's bias scales with M).

    Returns ``{"rows", "params"}``; row columns ``sweep, sigma2_db, m,
    estimator, trials, n, n_fail, mean_ratio, mean_ratio_se, median_ratio,
    std_ratio`` (ratio = estimate / true sigma^2).
    """
    import pyaoa

    points = [("sigma2", float(s), int(m)) for s in sigma2_db]
    points += [("m", float(m_sigma2_db), int(mv)) for mv in m_values]
    rows = []
    for i, (sweep, sd, mm) in enumerate(points):
        progress(f"noise: sigma^2 = {sd:g} dB, M = {mm} ({i + 1}/{len(points)})")
        scen = paper_scenario(trials, m=mm, sigma2_db=sd, cube=cube,
                              rng=_rng(seed, "noise", i))
        truth = 10.0 ** (sd / 10.0)
        c = pyaoa.cis(scen.positions, scen.azimuth, scen.elevation,
                      iterations=cis_iterations, on_error="nan")
        w = msd_wls(scen.positions, scen.azimuth, scen.elevation,
                    passes=wls_passes, on_error="nan")
        cbad = np.asarray(c.status) != 0
        wbad = np.asarray(w.status) != 0
        for label, est, bad in (
                ("CIS sigma2_paper", c.sigma2_paper, cbad),
                ("CIS sigma2", c.sigma2, cbad),
                ("MSD-WLS sigma2", w.sigma2, wbad)):
            est = np.where(bad, np.nan, np.asarray(est, dtype=np.float64))
            row = {"sweep": sweep, "sigma2_db": sd, "m": mm,
                   "estimator": label, "trials": trials}
            row.update(_ratio_stats(est, truth))
            rows.append(row)
    return {"rows": rows,
            "params": {"trials": trials, "m": m, "seed": seed, "cube": cube,
                       "sigma2_db": [p[1] for p in points if p[0] == "sigma2"],
                       "m_values": [p[2] for p in points if p[0] == "m"],
                       "m_sigma2_db": float(m_sigma2_db),
                       "cis_iterations": cis_iterations,
                       "wls_passes": wls_passes}}


#: chi-square(3) probabilities at the NEES histogram's bin edges
NEES_PROBS = (0.05, 0.25, 0.5, 0.75, 0.9, 0.95, 0.99, 0.999)


def wls(trials: int = DEFAULT_TRIALS, sigma2_db: Iterable[float] = WLS_SIGMA2_DB,
        passes: Iterable[int] = (0, 1, 2), m: int = 20, seed: int = 1,
        cube: float = 50.0, progress: Callable = _noop) -> Dict:
    """MSD-WLS: MSE vs the CRLB, and calibration of its covariance.

    For each sigma^2 and pass count P, on the same trials, with the noise
    sigma estimated (``sigma_mode="estimated"``, ``sigma=None``) and given
    (``"true"``, ``sigma=(s, s)``; the position is the same, only the
    covariance changes).

    Returns ``{"rows", "hist", "nees", "params"}``.  Row columns:
    ``sigma2_db, passes, sigma_mode, trials`` + :func:`error_stats` keys,
    ``crlb_db`` (10 log10 mean CRLB trace), ``gap_db`` = mse_db - crlb_db
    and ``gap_se_db`` (paired), ``trace_db`` (10 log10 mean reported
    trace), ``trace_ratio`` (mean trace / empirical MSE), ``nees_mean``,
    ``nees_se``, ``nees_median``, ``nees_frac_q95`` (fraction above the
    chi2(3) 95% quantile 7.815; 0.05 if calibrated) with ``nees_frac_q95_se``,
    and ``nees_ref_mean``, ``nees_ref_frac_q95`` from :func:`nees_reference`
    (what a calibrated estimator gives in that sigma mode).
    ``hist`` rows: ``sigma2_db, passes, sigma_mode, bin_lo, bin_hi, count,
    fraction, expected`` (bins are chi2(3) quantiles at
    :data:`NEES_PROBS`, so ``expected`` is the chi2(3) probability).
    ``nees``: {(sigma2_db, passes, sigma_mode): per-trial NEES}.
    """
    from .crlb import crlb_trace

    sigma2_db = [float(s) for s in sigma2_db]
    passes = [int(p) for p in passes]
    edges = [0.0] + [chi2_3_quantile(p) for p in NEES_PROBS] + [float("inf")]
    probs = np.diff([0.0, *NEES_PROBS, 1.0])
    rows, hist, nees_all = [], [], {}
    for i, sd in enumerate(sigma2_db):
        progress(f"wls: sigma^2 = {sd:g} dB ({i + 1}/{len(sigma2_db)})")
        scen = paper_scenario(trials, m=m, sigma2_db=sd, cube=cube,
                              rng=_rng(seed, "wls", i))
        with np.errstate(all="ignore"):
            tr = crlb_trace(scen.positions, scen.source, scen.sigma_az,
                            scen.sigma_el)
        crlb_db = _db(np.mean(tr[np.isfinite(tr)]))
        for p in passes:
            for mode, sig in (("estimated", None),
                              ("true", (scen.sigma_az, scen.sigma_el))):
                r = msd_wls(scen.positions, scen.azimuth, scen.elevation,
                            passes=p, sigma=sig, on_error="nan")
                pos = _core_pos(r)
                err = pos - scen.source
                sq = _sq_err(pos, scen.source)
                cov = np.asarray(r.covariance, dtype=np.float64)
                bad = ~np.isfinite(sq) | ~np.isfinite(cov).all(axis=(-2, -1))
                sq = np.where(bad, np.nan, sq)
                with np.errstate(all="ignore"):
                    safe = np.where(bad[:, None, None], np.eye(3), cov)
                    sol = np.linalg.solve(safe, np.where(bad[:, None], 0.0,
                                                         err)[..., None])[..., 0]
                    nees = np.einsum("bi,bi->b", np.where(bad[:, None], 0.0, err), sol)
                    trace = np.trace(safe, axis1=-2, axis2=-1)
                nees = np.where(bad, np.nan, nees)
                trace = np.where(bad, np.nan, trace)
                ok = np.isfinite(nees)
                row = {"sigma2_db": sd, "passes": p, "sigma_mode": mode,
                       "trials": trials}
                row.update(error_stats(sq))
                gap, gap_se = paired_db_diff(sq, tr)
                row.update(crlb_db=crlb_db, gap_db=gap, gap_se_db=gap_se)
                ref_mean, ref_frac = nees_reference(m, mode == "estimated")
                ne = nees[ok]
                n = ne.size
                frac = float(np.mean(ne > CHI2_3_Q95)) if n else float("nan")
                row.update(
                    trace_db=_db(np.mean(trace[ok])) if n else float("nan"),
                    trace_ratio=float(np.mean(trace[ok]) / np.mean(sq[ok]))
                    if n else float("nan"),
                    nees_mean=float(np.mean(ne)) if n else float("nan"),
                    nees_se=float(np.std(ne, ddof=1) / math.sqrt(n))
                    if n > 1 else float("nan"),
                    nees_median=float(np.median(ne)) if n else float("nan"),
                    nees_ref_mean=ref_mean, nees_ref_frac_q95=ref_frac,
                    nees_frac_q95=frac,
                    nees_frac_q95_se=math.sqrt(max(frac * (1 - frac), 0.05 * 0.95) / n)
                    if n else float("nan"))
                rows.append(row)
                counts, _ = np.histogram(ne, bins=edges)
                for j in range(len(counts)):
                    hist.append({"sigma2_db": sd, "passes": p,
                                 "sigma_mode": mode, "bin_lo": edges[j],
                                 "bin_hi": edges[j + 1],
                                 "count": int(counts[j]),
                                 "fraction": float(counts[j] / n) if n else float("nan"),
                                 "expected": float(probs[j])})
                nees_all[(sd, p, mode)] = nees
    return {"rows": rows, "hist": hist, "nees": nees_all,
            "params": {"trials": trials, "m": m, "seed": seed, "cube": cube,
                       "sigma2_db": sigma2_db, "passes": passes}}


def timing(trials: int = 2000, sigma2_db: float = -20.0, m: int = 20,
           methods: Sequence[str] = DEFAULT_METHODS[1:], repeats: int = 3,
           seed: int = 1, cube: float = 50.0, progress: Callable = _noop) -> Dict:
    """Seconds per 1000 solves of each method, measured on one batch.

    Best of ``repeats`` wall-clock runs of the whole batch (so the figure
    includes NumPy/Cython call overhead amortised over ``trials`` cases).
    MSD-LS, CIS and MSD-WLS run in the C core; LS, BR-PLE and the MLE are
    vectorised NumPy, so the ratios mix implementation technologies: they
    are indicative of complexity, not a benchmark (``python -m pyaoa
    bench`` is).  Returns ``{"rows", "params"}``; row columns ``method,
    trials, seconds_per_1000, mse_db, mse_se_db, n_fail``.
    """
    progress(f"timing: {len(methods)} methods x {repeats} repeats, "
             f"{trials} trials")
    scen = paper_scenario(trials, m=m, sigma2_db=sigma2_db, cube=cube,
                          rng=_rng(seed, "timing", 0))
    rows = []
    for name in methods:
        fn = _method_fn(name)
        best = float("inf")
        for _ in range(max(int(repeats), 1)):
            t0 = time.perf_counter()
            pos, _fl = fn(scen)
            best = min(best, time.perf_counter() - t0)
        st = error_stats(_sq_err(pos, scen.source))
        rows.append({"method": name, "trials": trials,
                     "seconds_per_1000": best * 1000.0 / trials,
                     "mse_db": st["mse_db"], "mse_se_db": st["mse_se_db"],
                     "n_fail": st["n_fail"]})
    return {"rows": rows,
            "params": {"trials": trials, "m": m, "sigma2_db": float(sigma2_db),
                       "repeats": repeats, "seed": seed, "cube": cube}}
