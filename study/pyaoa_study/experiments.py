"""Monte Carlo experiments of the paper's Section V, and the evidence for MSD-WLS.

One function per experiment; each returns plain data (dicts holding lists of
row dicts and NumPy arrays), prints nothing and writes nothing.  The
``reproduce`` subcommand (:mod:`pyaoa_study.cli`) runs them, writes the CSVs,
figures and ``REPRODUCTION.md``, and computes the claims table.

Conventions
-----------
* Geometry and noise: :func:`pyaoa_study.scenario.paper_scenario` (source at
  the origin, M UAVs uniform in a 50-cube centred on it, real Gaussian angle
  noise of variance sigma^2 = 10**(dB/10) rad^2 on both angles, added to
  the true angles unclipped: a noisy elevation may be past the pole).
* Seeds and chunks (:mod:`pyaoa_study.engine`): every Monte Carlo point
  is split into chunks of :data:`~pyaoa_study.engine.CHUNK_TRIALS` trials,
  chunk c of point p drawing from
  ``default_rng(SeedSequence(seed, spawn_key=(experiment_id, p, c)))``;
  the chunks' per-trial arrays are concatenated in chunk order and the
  statistics computed on them as on one batch.  So a point does not depend
  on which other experiments or points were run, nor on the scheduler,
  the number of workers or machines that ran the chunks.  All methods at
  a point see the same trials (paired comparisons).
* Estimators: :mod:`pyaoa_study.methods`.  A trial whose estimate is not
  finite is counted in ``n_fail`` and excluded from that method's
  statistics; ``n`` counts the trials used (:mod:`pyaoa_study.stats`).
"""

from __future__ import annotations

import math
import time
from typing import Callable, Dict, Iterable, List, Sequence

import numpy as np

import pyaoa

from . import engine
from .baselines import conventional_ls
from .crlb import crlb_trace
from .methods import DEFAULT_METHODS, core_position, method_fn, run_methods, sq_err
from .scenario import Scenario, paper_scenario
from .stats import (CHI2_3_Q95, chi2_3_quantile, db, error_stats,
                    nees_reference, paired_db_diff, ratio_stats)

__all__ = [
    "DEFAULT_TRIALS", "FIG3_SIGMA2_DB", "FIG4_M", "FIG5_SIGMA2_DB",
    "WLS_SIGMA2_DB", "ROW_COLUMNS", "TIMING_COLUMNS", "NEES_PROBS", "TIMING_TRIALS",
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
#: columns of a method row (besides the sweep's own key)
ROW_COLUMNS = ("method", "trials", "n", "n_fail", "mse", "mse_db",
               "mse_se_db", "median_db", "p99_db", "tail_index", "flagged")
#: columns of a wall-clock row (``"timings"`` of Fig. 3 / Fig. 4): kept out
#: of the measurement rows so that those are a function of the seed alone
TIMING_COLUMNS = ("method", "trials", "seconds")

#: chi-square(3) probabilities at the NEES histogram's bin edges
NEES_PROBS = (0.05, 0.25, 0.5, 0.75, 0.9, 0.95, 0.99, 0.999)
#: trials of the timing batch (at most)
TIMING_TRIALS = 2000

_EXP_ID = {"fig3": 3, "fig4": 4, "fig5": 5, "noise": 6, "wls": 7, "timing": 8}
_NAN = float("nan")


def _noop(*_a, **_k):
    return None


# --------------------------------------------------------------------------
# Fig. 3 and Fig. 4: every method on one sweep

def _method_rows(key: Dict, runs, trials: int):
    """Measurement rows and wall-clock rows of one sweep point."""
    rows, times = [], []
    for name, r in runs.items():
        row = dict(key, method=name, trials=trials)
        row.update(error_stats(r["sq"]))
        row.update(flagged=r["flagged"])
        rows.append(row)
        times.append(dict(key, method=name, trials=trials,
                          seconds=r["seconds"]))
    return rows, times


def _past_pole_info(scen: Scenario, runs) -> Dict:
    """Elevations past the pole (|el| > pi/2, valid bearings since the
    noise is not clipped), and the conventional LS and MSD-LS error on the
    trials with at least one of them vs the others.

    ``max_abs_el`` shows how far from the core's 2 pi bound the draws stay;
    ``max_abs_tan_el`` is the largest tan-form row factor tan(phi) (finite:
    no elevation is exactly +-pi/2 any more); ``wrapped_elevations`` counts
    draws beyond +-2 pi that the scenario wrapped (expected 0).
    """
    el = scen.elevation
    past = np.abs(el) > 0.5 * np.pi
    trials = np.any(past, axis=-1)
    info = {"past_pole_trials": int(np.count_nonzero(trials)),
            "past_pole_elevations": int(np.count_nonzero(past)),
            "max_abs_el": float(np.max(np.abs(el))),
            "max_abs_tan_el": float(np.max(np.abs(np.tan(el)))),
            "wrapped_elevations": scen.wrapped_elevations}
    for name in ("LS", "MSD-LS"):
        if name in runs:
            sq = runs[name]["sq"]
            tag = name.lower().replace("-", "_")
            for part, sel in (("past_pole", trials), ("other", ~trials)):
                st = error_stats(sq[sel])
                info[f"{tag}_mse_db_{part}"] = st["mse_db"]
                info[f"{tag}_median_db_{part}"] = st["median_db"]
    return info


def _sweep_chunk(rng, n: int, m: int, sigma2_db: float, cube: float,
                 methods) -> Dict:
    """One chunk of a Fig. 3 / Fig. 4 point: its scenario and every
    method's per-trial results."""
    scen = paper_scenario(n, m=m, sigma2_db=sigma2_db, cube=cube, rng=rng)
    return {"scen": scen, "runs": run_methods(scen, methods)}


def _method_sweep(experiment: str, key: str, points, seed, scenario: Callable,
                  methods, trials: int, progress: Callable, label: Callable):
    """Run ``methods`` at each point of a sweep; ``scenario(x)`` gives the
    (m, sigma2_db, cube) of point x.  Returns rows, errors {(x, method):
    sq}, the past-pole info per point and the wall-clock rows."""
    rows, errors, pole, times = [], {}, [], []
    progress(f"{experiment}: {len(points)} points, {trials} trials each")
    merged = engine.run_points(
        [(_sweep_chunk, (*scenario(x), tuple(methods))) for x in points],
        trials, seed, _EXP_ID[experiment], experiment, progress)
    for x, got in zip(points, merged):
        scen, runs = got["scen"], got["runs"]
        point_rows, point_times = _method_rows({key: x}, runs, trials)
        rows += point_rows
        times += point_times
        errors.update({(x, k): v["sq"] for k, v in runs.items()})
        pole.append({key: x, **_past_pole_info(scen, runs)})
    return rows, errors, pole, times


def fig3(trials: int = DEFAULT_TRIALS, sigma2_db: Iterable[float] = FIG3_SIGMA2_DB,
         m: int = 20, methods: Sequence[str] = DEFAULT_METHODS, seed: int = 1,
         cube: float = 50.0, progress: Callable = _noop) -> Dict:
    """Fig. 3: MSE vs noise level sigma^2 at M UAVs.

    Returns ``{"rows": [...], "errors": {(sigma2_db, method): sq},
    "past_pole": [...], "timings": [...], "params": {...}}``.  Row columns:
    ``sigma2_db`` and :data:`ROW_COLUMNS` (``n_fail`` failures, ``flagged``
    as in :func:`pyaoa_study.methods.method_fn`); ``timings`` rows:
    ``sigma2_db`` and :data:`TIMING_COLUMNS` (wall time of that method on
    the batch).  ``past_pole`` rows: ``sigma2_db``, ``past_pole_trials``
    (trials with an elevation past the pole, |el| > pi/2),
    ``past_pole_elevations``, ``max_abs_el``, ``max_abs_tan_el``,
    ``wrapped_elevations`` and the LS / MSD-LS MSE and median on those and
    on the other trials (:func:`_past_pole_info`).
    """
    sigma2_db = [float(s) for s in sigma2_db]
    rows, errors, pole, times = _method_sweep(
        "fig3", "sigma2_db", sigma2_db, seed,
        lambda sd: (m, sd, cube),
        methods, trials, progress, lambda sd: f"sigma^2 = {sd:g} dB")
    return {"rows": rows, "errors": errors, "past_pole": pole,
            "timings": times,
            "params": {"trials": trials, "m": m, "seed": seed, "cube": cube,
                       "sigma2_db": sigma2_db, "methods": list(methods)}}


def fig4(trials: int = DEFAULT_TRIALS, m_values: Iterable[int] = FIG4_M,
         sigma2_db: float = -20.0, methods: Sequence[str] = DEFAULT_METHODS,
         seed: int = 1, cube: float = 50.0, progress: Callable = _noop) -> Dict:
    """Fig. 4: MSE vs number of UAVs M at one noise level.

    Returns ``{"rows", "errors": {(m, method): sq}, "timings", "params"}``;
    row columns ``m`` and :data:`ROW_COLUMNS`, ``timings`` as in
    :func:`fig3`.
    """
    m_values = [int(v) for v in m_values]
    rows, errors, _pole, times = _method_sweep(
        "fig4", "m", m_values, seed,
        lambda m: (m, float(sigma2_db), cube),
        methods, trials, progress, lambda m: f"M = {m}")
    return {"rows": rows, "errors": errors, "timings": times,
            "params": {"trials": trials, "sigma2_db": float(sigma2_db),
                       "seed": seed, "cube": cube, "m_values": m_values,
                       "methods": list(methods)}}


# --------------------------------------------------------------------------
# Fig. 5: CIS against its iteration count

def _first_within(mse_db: Sequence[float], target: float, tol: float):
    """Smallest k from which every later value is within tol of target."""
    k_ok = None
    for k in range(len(mse_db) - 1, -1, -1):
        if abs(mse_db[k] - target) <= tol:
            k_ok = k
        else:
            break
    return k_ok


def _cis_curve(scen: Scenario, start, ks):
    """CIS from ``start`` for every K in ``ks``: squared errors per K, and
    the positions at the last K."""
    sqs, pos = [], None
    for k in ks:
        r = pyaoa.cis(scen.positions, scen.azimuth, scen.elevation,
                      iterations=k, init=start, on_error="nan")
        pos = core_position(r)
        sqs.append(sq_err(pos, scen.source))
    return sqs, pos


def _fig5_chunk(rng, n: int, m: int, sd: float, cube: float, ks,
                conventional_init: bool) -> Dict:
    """One chunk of a Fig. 5 level: every start's curve and last positions."""
    scen = paper_scenario(n, m=m, sigma2_db=sd, cube=cube, rng=rng)
    curves, last_pos = {}, {}
    for label, start in _fig5_starts(scen, rng, cube, n, conventional_init):
        curves[label], last_pos[label] = _cis_curve(scen, start, ks)
    return {"curves": curves, "last_pos": last_pos}


def _fig5_starts(scen: Scenario, rng, cube: float, trials: int,
                 conventional_init: bool):
    init = scen.source + rng.uniform(-0.5 * cube, 0.5 * cube, size=(trials, 3))
    starts = [("random", init), ("ls", None)]
    if conventional_init:
        with np.errstate(all="ignore"):
            starts.append(("conv-ls", conventional_ls(
                scen.positions, scen.azimuth, scen.elevation)))
    return starts


def _mse_curve(sqs) -> List[float]:
    return [error_stats(s)["mse_db"] for s in sqs]


def _fig5_summary(sd: float, curves: Dict, last_pos: Dict, ks,
                  slope_points: int, cube: float) -> Dict:
    """The per-level summary of :func:`fig5` (keys documented there)."""
    ra, lb = _mse_curve(curves["random"]), _mse_curve(curves["ls"])
    cv = _mse_curve(curves.get("conv-ls", []))
    sp = min(int(slope_points), len(ks) - 1)
    d0, d0_se = paired_db_diff(curves["random"][0], curves["random"][1]) \
        if len(ks) > 1 else (_NAN, _NAN)
    gap, gap_se = paired_db_diff(curves["random"][-1], curves["ls"][-1])
    gain, gain_se = paired_db_diff(curves["ls"][0], curves["ls"][-1])
    diff = np.linalg.norm(last_pos["random"] - last_pos["ls"], axis=-1)
    fin = np.isfinite(diff)
    return {
        "sigma2_db": sd,
        "slope_initial_db": d0, "slope_initial_se_db": d0_se,
        "slope_mean_db": (ra[0] - ra[sp]) / sp if sp > 0 else _NAN,
        "random_gap_db": gap, "random_gap_se_db": gap_se,
        "converged_fraction": float(np.mean(diff[fin] <= 1e-3 * cube))
        if fin.any() else _NAN,
        "ls_k_within_0p1": _first_within(lb, lb[-1], 0.1),
        "ls_k0_db": lb[0], "ls_klast_db": lb[-1],
        "ls_gain_db": gain, "ls_gain_se_db": gain_se,
        "convls_k_within_0p1": _first_within(cv, cv[-1], 0.1) if cv else None,
        "convls_k0_db": cv[0] if cv else _NAN,
        "convls_klast_db": cv[-1] if cv else _NAN,
        "k_last": ks[-1],
        "n_fail": int(sum(np.count_nonzero(~np.isfinite(s))
                          for c in curves.values() for s in c)),
    }


def fig5(trials: int = DEFAULT_TRIALS, sigma2_db: Iterable[float] = FIG5_SIGMA2_DB,
         iterations: int = 20, m: int = 20, seed: int = 1, cube: float = 50.0,
         slope_points: int = 3, conventional_init: bool = True,
         progress: Callable = _noop) -> Dict:
    """Fig. 5: CIS MSE vs iteration count K = 0..iterations.

    (a) ``init="random"``: start uniform in the cube (side ``cube``, centred
    on the source); (b) ``init="ls"``: the MSD-LS start (the paper's own
    closed form, our reading of its "LS initial value"); and, with
    ``conventional_init``, (c) ``init="conv-ls"``: the conventional
    (tan-form) LS start, which is what the paper's text for Fig. 5(b) names.
    Same trials for all.  A non-finite start (conventional LS can overflow)
    makes CIS fail: counted in ``n_fail``.
    Returns ``{"rows", "summary", "params"}``.

    Row columns: ``sigma2_db, init, k, trials`` and the
    :func:`~pyaoa_study.stats.error_stats` keys.  ``summary`` (one per
    sigma^2):

    * ``slope_initial_db``: (a) MSE_dB(K=0) - MSE_dB(K=1), dB per iteration
      (C5's "16.5 dB per iteration"), with ``slope_initial_se_db``;
    * ``slope_mean_db``: (a) mean dB drop per iteration over the first
      ``slope_points`` iterations;
    * ``random_gap_db``: (a) - (b) at the last K (0 if (a) has converged to
      the same points), with its SE ``random_gap_se_db``;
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
    sigma2_db = [float(s) for s in sigma2_db]
    ks = list(range(int(iterations) + 1))
    rows, summary, inits = [], [], []
    progress(f"fig5: {len(sigma2_db)} levels, {trials} trials each")
    merged = engine.run_points(
        [(_fig5_chunk, (m, sd, cube, tuple(ks), bool(conventional_init)))
         for sd in sigma2_db], trials, seed, _EXP_ID["fig5"], "fig5", progress)
    for sd, got in zip(sigma2_db, merged):
        curves, last_pos = got["curves"], got["last_pos"]
        inits = list(curves)
        for label in inits:
            rows += [{"sigma2_db": sd, "init": label, "k": k, "trials": trials,
                      **error_stats(sq)} for k, sq in zip(ks, curves[label])]
        summary.append(_fig5_summary(sd, curves, last_pos, ks, slope_points,
                                     cube))
    return {"rows": rows, "summary": summary,
            "params": {"trials": trials, "m": m, "seed": seed, "cube": cube,
                       "iterations": ks[-1], "sigma2_db": sigma2_db,
                       "slope_points": slope_points,
                       "inits": inits}}


# --------------------------------------------------------------------------
# the noise-level estimates

def _noise_chunk(rng, n: int, m: int, sd: float, cube: float,
                 cis_iterations: int, wls_passes: int) -> Dict:
    """One chunk of a noise point: each estimator's per-trial estimate
    (NaN where the solve failed)."""
    scen = paper_scenario(n, m=m, sigma2_db=sd, cube=cube, rng=rng)
    c = pyaoa.cis(scen.positions, scen.azimuth, scen.elevation,
                  iterations=cis_iterations, on_error="nan")
    w = pyaoa.msd_wls(scen.positions, scen.azimuth, scen.elevation,
                      passes=wls_passes, on_error="nan")
    out = {}
    for label, res, est in (("CIS sigma2_paper", c, c.sigma2_paper),
                            ("CIS sigma2", c, c.sigma2),
                            ("MSD-WLS sigma2", w, w.sigma2)):
        out[label] = np.where(np.asarray(res.status) != pyaoa.OK, np.nan,
                              np.asarray(est, dtype=np.float64))
    return out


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
    points = [("sigma2", float(s), int(m)) for s in sigma2_db]
    points += [("m", float(m_sigma2_db), int(mv)) for mv in m_values]
    rows = []
    progress(f"noise: {len(points)} points, {trials} trials each")
    merged = engine.run_points(
        [(_noise_chunk, (mm, sd, cube, cis_iterations, wls_passes))
         for _sweep, sd, mm in points], trials, seed, _EXP_ID["noise"],
        "noise", progress)
    for (sweep, sd, mm), got in zip(points, merged):
        for label, est in got.items():
            rows.append({"sweep": sweep, "sigma2_db": sd, "m": mm,
                         "estimator": label, "trials": trials,
                         **ratio_stats(est, 10.0 ** (sd / 10.0))})
    return {"rows": rows,
            "params": {"trials": trials, "m": m, "seed": seed, "cube": cube,
                       "sigma2_db": [p[1] for p in points if p[0] == "sigma2"],
                       "m_values": [p[2] for p in points if p[0] == "m"],
                       "m_sigma2_db": float(m_sigma2_db),
                       "cis_iterations": cis_iterations,
                       "wls_passes": wls_passes}}


# --------------------------------------------------------------------------
# MSD-WLS: efficiency and calibration of its covariance

def _nees(r, source):
    """Squared errors, NEES e^T C^-1 e and trace C per trial of an MSD-WLS
    result, NaN where the position or the covariance is not finite."""
    pos = core_position(r)
    err = pos - source
    sq = sq_err(pos, source)
    cov = np.asarray(r.covariance, dtype=np.float64)
    bad = ~np.isfinite(sq) | ~np.isfinite(cov).all(axis=(-2, -1))
    sq = np.where(bad, np.nan, sq)
    with np.errstate(all="ignore"):
        safe = np.where(bad[:, None, None], np.eye(3), cov)
        e0 = np.where(bad[:, None], 0.0, err)
        sol = np.linalg.solve(safe, e0[..., None])[..., 0]
        nees = np.einsum("bi,bi->b", e0, sol)
        trace = np.trace(safe, axis1=-2, axis2=-1)
    return sq, np.where(bad, np.nan, nees), np.where(bad, np.nan, trace)


def _nees_row(sq, nees, trace, m: int, estimated: bool) -> Dict:
    """The covariance-calibration columns of a :func:`wls` row."""
    ok = np.isfinite(nees)
    ne = nees[ok]
    n = ne.size
    if n == 0:
        frac = _NAN
    else:
        frac = float(np.mean(ne > CHI2_3_Q95))
    ref_mean, ref_frac = nees_reference(m, estimated)
    return dict(
        trace_db=db(np.mean(trace[ok])) if n else _NAN,
        trace_ratio=float(np.mean(trace[ok]) / np.mean(sq[ok])) if n else _NAN,
        nees_mean=float(np.mean(ne)) if n else _NAN,
        nees_se=float(np.std(ne, ddof=1) / math.sqrt(n)) if n > 1 else _NAN,
        nees_median=float(np.median(ne)) if n else _NAN,
        nees_ref_mean=ref_mean, nees_ref_frac_q95=ref_frac,
        nees_frac_q95=frac,
        nees_frac_q95_se=math.sqrt(max(frac * (1 - frac), 0.05 * 0.95) / n)
        if n else _NAN)


def _nees_hist(key: Dict, nees, edges, probs) -> List[Dict]:
    ne = nees[np.isfinite(nees)]
    n = ne.size
    counts, _ = np.histogram(ne, bins=edges)
    return [{**key, "bin_lo": edges[j], "bin_hi": edges[j + 1],
             "count": int(counts[j]),
             "fraction": float(counts[j] / n) if n else _NAN,
             "expected": float(probs[j])} for j in range(len(counts))]


def _wls_chunk(rng, n: int, m: int, sd: float, cube: float, passes) -> Dict:
    """One chunk of a wls level: the CRLB trace and, per pass count and
    sigma mode, (squared error, NEES, trace) per trial."""
    scen = paper_scenario(n, m=m, sigma2_db=sd, cube=cube, rng=rng)
    with np.errstate(all="ignore"):
        out = {"crlb": crlb_trace(scen.positions, scen.source, scen.sigma)}
    for p in passes:
        for mode, sig in (("estimated", None), ("true", scen.sigma)):
            r = pyaoa.msd_wls(scen.positions, scen.azimuth, scen.elevation,
                              passes=p, sigma=sig, on_error="nan")
            out[f"{p} {mode}"] = _nees(r, scen.source)
    return out


def wls(trials: int = DEFAULT_TRIALS, sigma2_db: Iterable[float] = WLS_SIGMA2_DB,
        passes: Iterable[int] = (0, 1, 2), m: int = 20, seed: int = 1,
        cube: float = 50.0, progress: Callable = _noop) -> Dict:
    """MSD-WLS: MSE vs the CRLB, and calibration of its covariance.

    For each sigma^2 and pass count P, on the same trials, with the noise
    sigma estimated (``sigma_mode="estimated"``, ``sigma=None``) and given
    (``"true"``, ``sigma=(s, s)``; the position is the same, only the
    covariance changes).

    Returns ``{"rows", "hist", "nees", "params"}``.  Row columns:
    ``sigma2_db, passes, sigma_mode, trials`` + error_stats keys,
    ``crlb_db`` (10 log10 mean CRLB trace), ``gap_db`` = mse_db - crlb_db
    and ``gap_se_db`` (paired), ``trace_db`` (10 log10 mean reported
    trace), ``trace_ratio`` (mean trace / empirical MSE), ``nees_mean``,
    ``nees_se``, ``nees_median``, ``nees_frac_q95`` (fraction above the
    chi2(3) 95% quantile 7.815; 0.05 if calibrated) with ``nees_frac_q95_se``,
    and ``nees_ref_mean``, ``nees_ref_frac_q95`` from
    :func:`~pyaoa_study.stats.nees_reference` (what a calibrated estimator
    gives in that sigma mode).
    ``hist`` rows: ``sigma2_db, passes, sigma_mode, bin_lo, bin_hi, count,
    fraction, expected`` (bins are chi2(3) quantiles at
    :data:`NEES_PROBS`, so ``expected`` is the chi2(3) probability).
    ``nees``: {(sigma2_db, passes, sigma_mode): per-trial NEES}.
    """
    sigma2_db = [float(s) for s in sigma2_db]
    passes = [int(p) for p in passes]
    edges = [0.0] + [chi2_3_quantile(p) for p in NEES_PROBS] + [float("inf")]
    probs = np.diff([0.0, *NEES_PROBS, 1.0])
    rows, hist, nees_all = [], [], {}
    progress(f"wls: {len(sigma2_db)} levels, {trials} trials each")
    merged = engine.run_points(
        [(_wls_chunk, (m, sd, cube, tuple(passes))) for sd in sigma2_db],
        trials, seed, _EXP_ID["wls"], "wls", progress)
    for sd, got in zip(sigma2_db, merged):
        tr = got["crlb"]
        crlb_db = db(np.mean(tr[np.isfinite(tr)]))
        for p in passes:
            for mode in ("estimated", "true"):
                sq, nees, trace = got[f"{p} {mode}"]
                key = {"sigma2_db": sd, "passes": p, "sigma_mode": mode}
                gap, gap_se = paired_db_diff(sq, tr)
                rows.append({**key, "trials": trials, **error_stats(sq),
                             "crlb_db": crlb_db, "gap_db": gap,
                             "gap_se_db": gap_se,
                             **_nees_row(sq, nees, trace, m, mode == "estimated")})
                hist += _nees_hist(key, nees, edges, probs)
                nees_all[(sd, p, mode)] = nees
    return {"rows": rows, "hist": hist, "nees": nees_all,
            "params": {"trials": trials, "m": m, "seed": seed, "cube": cube,
                       "sigma2_db": sigma2_db, "passes": passes}}


# --------------------------------------------------------------------------
# timing

def timing(trials: int = TIMING_TRIALS, sigma2_db: float = -20.0, m: int = 20,
           methods: Sequence[str] = DEFAULT_METHODS[1:], repeats: int = 3,
           seed: int = 1, cube: float = 50.0, progress: Callable = _noop) -> Dict:
    """Seconds per 1000 solves of each method, measured on one batch.

    Best of ``repeats`` wall-clock runs of the whole batch (so the figure
    includes NumPy/Cython call overhead amortised over ``trials`` cases).
    MSD-LS, CIS and MSD-WLS run in the C core; LS, BR-PLE and the MLE are
    vectorised NumPy, so the ratios mix implementation technologies: they
    are indicative of complexity, not a benchmark (``python -m pyaoa
    bench`` is).  Returns ``{"rows", "params"}``; row columns ``method,
    trials, seconds, seconds_per_1000, mse_db, mse_se_db, n_fail``
    (``seconds``: the best wall time of the batch).
    """
    progress(f"timing: {len(methods)} methods x {repeats} repeats, "
             f"{trials} trials")
    scen = paper_scenario(trials, m=m, sigma2_db=sigma2_db, cube=cube,
                          rng=engine.chunk_rng(seed, (_EXP_ID["timing"], 0, 0)))
    rows = []
    for name in methods:
        fn = method_fn(name)
        best = float("inf")
        for _ in range(max(int(repeats), 1)):
            t0 = time.perf_counter()
            pos, _fl = fn(scen)
            best = min(best, time.perf_counter() - t0)
        st = error_stats(sq_err(pos, scen.source))
        rows.append({"method": name, "trials": trials, "seconds": best,
                     "seconds_per_1000": best * 1000.0 / trials,
                     "mse_db": st["mse_db"], "mse_se_db": st["mse_se_db"],
                     "n_fail": st["n_fail"]})
    return {"rows": rows,
            "params": {"trials": trials, "m": m, "sigma2_db": float(sigma2_db),
                       "repeats": repeats, "seed": seed, "cube": cube}}
