"""Tracking a moving emitter, the evidence (issue 24, item 3): the C
tracker through the batched :func:`pyaoa.track` (float64) against the
posterior CRLB, Monte Carlo.

The swarm and the emitter: :mod:`pyaoa_study.track_scenario` (6 UAVs on
orbits and lines at 10-20 m/s, each reporting at its own 5-10 Hz,
sigma = 0.02 rad on both angles, 60 s).  One geometry per case (the swarm's
paths, report times and the emitter's start), drawn from
``default_rng([GEOMETRY_SEED, 10, case_index])`` (fixed: a re-seeded run
keeps the trajectories, so the bound is the same); run r of the case draws the
emitter's motion noise, the bearings' noise and the outliers from its own
``default_rng([seed, 10, case_index, r])``, so runs are independent and the
experiment is a function of (seed, run indices): :func:`run_chunk` runs any
subset of runs, :func:`merge_chunks` joins them, :func:`summarise` turns
the merged sums into the curves, the targets and the verdicts.

The trackers (:data:`TRACKERS`): every one starts from the MSD-WLS fix of
the bearings of the first :data:`~pyaoa_study.track_scenario.START_WINDOW`
s (``start=n_start``, ``passes=2``), gate ``pfa = 1e-4``, ``max_dt = 2 s``:

* ``static``: q = 0, vel_sigma = 1e-6 m/s (the header's advice for a static
  emitter: it then accumulates every bearing); run on clean bearings and,
  paired (the same Gaussian noise), with 5 % of them replaced by 0.2-0.5
  rad outliers (none in the bootstrap window, which has no gate);
* ``cv``: q matched to the truth's (``Q_CV``), vel_sigma = 20 m/s; and the
  same with sigma = ``SIGMA_DIAG`` = 0.005 rad, a diagnostic (the bias of
  the pseudo-linear planes is of order sigma^2: its share of the MSE falls
  16-fold there);
* ``turn``: the same tracker as ``cv`` (q = Q_CV, a model mismatched to the
  turn), and one with q = ``Q_TURN`` sized for the manoeuvre (dv^2 / tau
  with dv ~ 20 m/s over tau ~ 15 s is ~ 27; 1 m^2/s^3 already follows it).

The bound: :func:`pyaoa_study.track_crlb.pcrlb` with the tracker's q and
J_0 (the bootstrap bearings' information, the velocity prior), the
measurement information averaged over the runs' true paths.  For ``turn``
it is the NCV model's bound along the true path: not a bound for the turn
(the model is wrong there), a reference.

The snapshot of (a): MSD-WLS over all K ~ 2800 bearings of a run with the
same sigmas and passes, by :func:`msd_wls_all` (the core's algorithm in
NumPy: the core holds at most AOA_MAX_UAVS = 256 bearings per snapshot).

Quantities over time (per bearing, over the runs): position and velocity
RMSE, the root of the bound's position and velocity trace, the mean 6-D
NEES e^T P^-1 e (P the tracker's covariance; of the position alone, 3-D,
for the static emitter, whose velocity is pinned at the true 0) and its
95 % band for the run count (the mean of N chi2(d) is chi2(dN)/N); the
bias's share of the MSE (|mean error over runs|^2 / MSE).  The CSV bins them by 0.5 s.
"""

from __future__ import annotations

import dataclasses
import math
from typing import Callable, Dict, List, NamedTuple, Optional, Sequence

import numpy as np

import pyaoa

from .track_crlb import bearing_information, pcrlb_from_info
from .track_scenario import (CASES, Q_CV, START_WINDOW, make_scenario,
                             measure, redraw_truth)

__all__ = ["TRACKING_TRIAL_DIVISOR", "TRACKERS", "TARGETS", "SIGMA", "N_UAV",
           "DURATION", "PFA", "Q_TURN", "LATE", "BIN", "GEOMETRY_SEED", "tracking",
           "run_chunk", "merge_chunks", "summarise", "chi2_mean_band",
           "verdict"]

#: runs per case = trials per point // this (500 at the default 8000)
TRACKING_TRIAL_DIVISOR = 16
#: fewest runs of a case (a --quick or test run)
MIN_RUNS = 4
_EXP = 10
SIGMA = 0.02
N_UAV = 6
DURATION = 60.0
PFA = 1e-4
MAX_DT = 2.0
PASSES = 2
VEL_SIGMA = 20.0
VEL_SIGMA_STATIC = 1e-6
#: the turn-sized process noise of the second turn tracker, m^2/s^3
Q_TURN = 1.0
OUTLIER_FRAC = 0.05
#: the targets' averages start here, s
LATE = 10.0
#: the CSV's time bins, s
BIN = 0.5
#: runs per call of pyaoa.track (memory: 50 x 2700 x 6 x 6 doubles, 39 MB)
CHUNK = 50
#: bootstrap resamples of the intervals
BOOT = 2000

#: the diagnostic's smaller sigma (rad): the cv case again with bearings
#: four times better.  The planes' bias is of order sigma^2, the noise's
#: error of order sigma, so the bias's share of the MSE is 16 times smaller
#: there: what it changes tells how much of (b)'s gap to the bound is bias
SIGMA_DIAG = 0.005


class Trk(NamedTuple):
    """One tracker of a case: its name, q, vel_sigma, the fraction of
    outliers in its bearings, the bearings' sigma (rad) and the NEES's
    dimension (3 for the static emitter: its velocity is pinned by a prior
    of 1e-6 m/s at the true 0, so the velocity part of the error is not a
    draw from that prior and the 6-D NEES is not chi2(6))."""
    case: str
    name: str
    q: float
    vel_sigma: float
    outlier_frac: float
    sigma: float
    nees_dim: int


TRACKERS = (
    Trk("static", "q=0", 0.0, VEL_SIGMA_STATIC, 0.0, SIGMA, 3),
    Trk("static", "q=0, 5 % outliers", 0.0, VEL_SIGMA_STATIC, OUTLIER_FRAC,
        SIGMA, 3),
    Trk("cv", "q matched", Q_CV, VEL_SIGMA, 0.0, SIGMA, 6),
    Trk("cv", "q matched, sigma %g (diagnostic)" % SIGMA_DIAG, Q_CV,
        VEL_SIGMA, 0.0, SIGMA_DIAG, 6),
    Trk("turn", "q=%g (cv's)" % Q_CV, Q_CV, VEL_SIGMA, 0.0, SIGMA, 6),
    Trk("turn", "q=%g" % Q_TURN, Q_TURN, VEL_SIGMA, 0.0, SIGMA, 6),
)

#: the issue's targets: (key, case, tracker, quantity, lower, upper, what)
TARGETS = (
    ("cv_ratio", "cv", "q matched", "pos_ratio", 0.9, 1.1,
     "(b) after the first 10 s, time-averaged position RMSE within 10 % "
     "of the PCRLB's root"),
    ("cv_nees", "cv", "q matched", "nees_mean", 5.4, 6.6,
     "(b) mean NEES (t > 10 s) within 10 % of 6"),
    ("cv_band", "cv", "q matched", "nees_in_band", 0.9, 1.0,
     "(b) >= 90 % of the time steps (t > 10 s) with the mean NEES inside "
     "its 95 % band"),
    ("static_wls", "static", "q=0", "vs_wls_db", -0.1, 0.1,
     "(a) tracker over all bearings within 0.1 dB MSE of MSD-WLS over the "
     "same bearings as one snapshot"),
    ("static_gated", "static", "q=0, 5 % outliers", "gated", 0.95, 1.0,
     "(a) 5 % outliers of 0.2-0.5 rad: >= 95 % of them gated"),
    ("static_outl", "static", "q=0, 5 % outliers", "vs_clean_db",
     -math.inf, 1.0,
     "(a) with the outliers, MSE within 1 dB of the clean run"),
)


def _noop(*_a, **_k):
    return None


def n_runs(trials: int) -> int:
    """Runs per case for ``trials`` per point (``--trials``)."""
    return max(MIN_RUNS, int(trials) // TRACKING_TRIAL_DIVISOR)


def _case_index(case: str) -> int:
    return CASES.index(case)


#: the seed of the cases' geometries: fixed, not the run's --seed, so that
#: a re-seeded run draws new motion and bearing noise on the same swarm and
#: trajectories, and its curves compare with the committed ones within
#: Monte Carlo error (a new geometry would be another experiment)
GEOMETRY_SEED = 1


def geometry(case: str, seed: int = GEOMETRY_SEED):
    """The case's swarm, report times and emitter start (one per case),
    from ``default_rng([GEOMETRY_SEED, 10, case_index])`` unless ``seed``
    says otherwise."""
    rng = np.random.default_rng([int(seed), _EXP, _case_index(case)])
    return make_scenario(case, rng, n_uav=N_UAV, duration=DURATION,
                         sigma=SIGMA)


def _run_rng(case: str, seed: int, r: int):
    return np.random.default_rng([int(seed), _EXP, _case_index(case), int(r)])


def chi2_mean_band(n: int, dof: int = 6, p: float = 0.95):
    """The central ``p`` interval of the mean of ``n`` chi2(dof) draws
    (chi2(n dof) / n), by the Wilson-Hilferty cube-root approximation
    (relative error below 1e-3 for n dof >= 24)."""
    k = n * dof
    z = _norm_ppf(0.5 + 0.5 * p)
    c = 2.0 / (9.0 * k)
    lo = k * (1 - c - z * math.sqrt(c)) ** 3 / n
    hi = k * (1 - c + z * math.sqrt(c)) ** 3 / n
    return lo, hi


def _norm_ppf(p: float) -> float:
    """The standard normal quantile (bisection on erf: no scipy)."""
    lo, hi = -10.0, 10.0
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if 0.5 * (1 + math.erf(mid / math.sqrt(2))) < p:
            lo = mid
        else:
            hi = mid
    return 0.5 * (lo + hi)


def _nees(err, cov, dim=6):
    """e^T P^-1 e over the leading dims (NaN where P is NaN), of the
    first ``dim`` state components."""
    err, cov = err[..., :dim], cov[..., :dim, :dim]
    ok = np.isfinite(cov).all(axis=(-1, -2)) & np.isfinite(err).all(axis=-1)
    out = np.full(err.shape[:-1], np.nan)
    if ok.any():
        c = cov[ok]
        e = err[ok]
        L = np.linalg.cholesky(c)
        y = np.linalg.solve(L, e[..., None])[..., 0]
        out[ok] = np.einsum("...i,...i->...", y, y)
    return out


def _tracker_chunk(geo, truths, az, el, trk: Trk):
    """pyaoa.track over n runs of one geometry: state errors, NEES,
    statuses."""
    n, K = az.shape
    t = np.broadcast_to(geo.times, (n, K))
    pos = np.broadcast_to(geo.uav_pos, (n, K, 3))
    r = pyaoa.track(t, pos, az, el, sigma=trk.sigma, q=trk.q,
                    vel_sigma=trk.vel_sigma, max_dt=MAX_DT, pfa=PFA,
                    start=geo.n_start, passes=PASSES, on_error="nan")
    err = r.state - truths
    return err, _nees(err, r.covariance, trk.nees_dim), r.status


def msd_wls_all(pos, az, el, sigma, passes=PASSES):
    """MSD-WLS over any number of bearings as one snapshot, in NumPy:
    the core's algorithm (``include/aoa3d.h``, aoa_solve_msd_wls: MSD-LS,
    then ``passes`` solves with the planes weighted by 1 / (sigma^2 h^2)
    and 1 / (sigma^2 d^2) at the previous estimate, h^2 floored at 1e-4
    d^2), for the K ~ 2700 bearings of a run that the core's
    AOA_MAX_UAVS = 256 cannot hold.  Equal to :func:`pyaoa.msd_wls` to
    rounding where both apply (tests/python/test_tracking.py).

    ``pos (K, 3)``, ``az, el (N, K)``; returns ``(N, 3)``."""
    st, ct = np.sin(az), np.cos(az)
    sp, cp = np.sin(el), np.cos(el)
    a_az = np.stack([st, -ct, np.zeros_like(st)], axis=-1)      # (N, K, 3)
    a_el = np.stack([sp * ct, sp * st, -cp], axis=-1)
    b_az = np.einsum("nki,ki->nk", a_az, pos)
    b_el = np.einsum("nki,ki->nk", a_el, pos)

    def solve(w_az, w_el):
        N = (np.einsum("nk,nki,nkj->nij", w_az, a_az, a_az)
             + np.einsum("nk,nki,nkj->nij", w_el, a_el, a_el))
        r = (np.einsum("nk,nki,nk->ni", w_az, a_az, b_az)
             + np.einsum("nk,nki,nk->ni", w_el, a_el, b_el))
        return np.linalg.solve(N, r[..., None])[..., 0]

    one = np.ones(az.shape)
    u = solve(one, one)
    for _ in range(passes):
        d = u[:, None, :] - pos[None]
        d2 = np.sum(d * d, axis=-1)
        h2 = np.maximum(d[..., 0] ** 2 + d[..., 1] ** 2, 1e-4 * d2)
        u = solve(1.0 / (sigma ** 2 * h2), 1.0 / (sigma ** 2 * d2))
    return u


def run_chunk(case: str, seed: int, runs: Sequence[int]) -> Dict:
    """Runs ``runs`` (indices) of ``case``: for each of the case's
    trackers, per run and bearing the squared position and velocity error,
    the NEES, the mean error (for the bias) and the status; the truths'
    measurement information at sigma = 1, summed (for the bound); the
    static case's MSD-WLS snapshot error."""
    geo = geometry(case)
    K = geo.K
    out: Dict = {"case": case, "runs": list(int(r) for r in runs),
                 "info_sum": np.zeros((K, 3, 3)), "trackers": {}}
    trks = [t for t in TRACKERS if t.case == case]
    acc = {t.name: {"pos_sq": [], "vel_sq": [], "nees": [], "status": [],
                    "outlier": [], "err_sum": np.zeros((K, 6))} for t in trks}
    wls_sq = []
    for lo in range(0, len(runs), CHUNK):
        idx = list(runs[lo:lo + CHUNK])
        truths, meas = [], {}
        for r in idx:
            rng = _run_rng(case, seed, r)
            scn = redraw_truth(geo, rng)
            truths.append(scn.truth)
            # the same Gaussian noise (in units of sigma) for every tracker
            # of the run: each measurement starts from the same generator
            # state
            state = rng.bit_generator.state
            for t in trks:
                rng.bit_generator.state = state
                sc = scn if t.sigma == SIGMA else dataclasses.replace(
                    scn, sigma=np.full(K, t.sigma))
                meas.setdefault(t.name, []).append(
                    measure(sc, rng, outlier_frac=t.outlier_frac,
                            clean_first=geo.n_start))
        truths = np.stack(truths)
        out["info_sum"] += bearing_information(
            geo.uav_pos[None], truths[..., :3], 1.0).sum(axis=0)
        for t in trks:
            az = np.stack([m[0] for m in meas[t.name]])
            el = np.stack([m[1] for m in meas[t.name]])
            err, nees, status = _tracker_chunk(geo, truths, az, el, t)
            a = acc[t.name]
            a["pos_sq"].append(np.sum(err[..., :3] ** 2, axis=-1))
            a["vel_sq"].append(np.sum(err[..., 3:] ** 2, axis=-1))
            a["nees"].append(nees)
            a["status"].append(status.astype(np.int8))
            a["outlier"].append(np.stack([m[2] for m in meas[t.name]]))
            a["err_sum"] += np.nansum(err, axis=0)
            if case == "static" and t.outlier_frac == 0.0:
                fix = msd_wls_all(geo.uav_pos, az, el, t.sigma)
                wls_sq.append(np.sum((fix - truths[:, -1, :3]) ** 2, axis=-1))
    for name, a in acc.items():
        out["trackers"][name] = {k: (v if k == "err_sum" else np.concatenate(v))
                                 for k, v in a.items()}
    if case == "static":
        out["wls_sq"] = np.concatenate(wls_sq)
    return out


def merge_chunks(chunks: List[Dict]) -> Dict:
    """Join :func:`run_chunk` results of one case (disjoint run sets)."""
    first = chunks[0]
    out = {"case": first["case"],
           "runs": sum((c["runs"] for c in chunks), []),
           "info_sum": sum(c["info_sum"] for c in chunks), "trackers": {}}
    for name in first["trackers"]:
        out["trackers"][name] = {
            k: (sum(c["trackers"][name][k] for c in chunks) if k == "err_sum"
                else np.concatenate([c["trackers"][name][k] for c in chunks]))
            for k in first["trackers"][name]}
    if "wls_sq" in first:
        out["wls_sq"] = np.concatenate([c["wls_sq"] for c in chunks])
    if len(set(out["runs"])) != len(out["runs"]):
        raise ValueError("merge_chunks: overlapping run sets")
    return out


# --------------------------------------------------------------------------
# statistics

def _boot_idx(seed: int, case: str, n: int) -> np.ndarray:
    rng = np.random.default_rng([int(seed), _EXP, _case_index(case), 10**9])
    return rng.integers(0, n, size=(BOOT, n))


def _interval(values: np.ndarray) -> Dict:
    """95 % percentile interval and SE (std) of bootstrap replicates."""
    v = values[np.isfinite(values)]
    if v.size < 2:
        return {"lo": math.nan, "hi": math.nan, "se": math.nan}
    return {"lo": float(np.percentile(v, 2.5)),
            "hi": float(np.percentile(v, 97.5)),
            "se": float(np.std(v, ddof=1))}


def verdict(lo: float, hi: float, lower: float, upper: float) -> str:
    """``met`` if the whole interval [lo, hi] is inside [lower, upper],
    ``not met`` if it is wholly outside, ``unresolved`` otherwise (the
    study's convention)."""
    if not (math.isfinite(lo) and math.isfinite(hi)):
        return "not measured"
    if lo >= lower and hi <= upper:
        return "met"
    if hi < lower or lo > upper:
        return "not met"
    return "unresolved"


def _db(x):
    return 10.0 * np.log10(x)


def _bins(times):
    edges = np.arange(0.0, DURATION + BIN / 2, BIN)
    which = np.clip(np.searchsorted(edges, times, side="right") - 1, 0,
                    edges.size - 2)
    return edges, which


def _binned(x, which, nb):
    """Per-run means over each time bin of ``x (N, K)`` (NaN-free)."""
    s = np.zeros((x.shape[0], nb))
    c = np.bincount(which, minlength=nb).astype(float)
    for b in range(nb):
        sel = which == b
        if sel.any():
            s[:, b] = x[:, sel].mean(axis=1)
    return s, c


def _boot(x: np.ndarray, idx: np.ndarray) -> np.ndarray:
    """Bootstrap replicates of the mean of ``x (n,)`` (or of its rows'
    means over the runs axis 0) for resampled run indices ``idx``."""
    return x[idx].mean(axis=1)


def summarise(merged: Dict, seed: int) -> Dict:
    """Curves, the target quantities with intervals, and counts, from the
    merged runs of one case."""
    case = merged["case"]
    geo = geometry(case)
    N = len(merged["runs"])
    info1 = merged["info_sum"] / N                # at sigma = 1
    late = geo.times > LATE
    edges, which = _bins(geo.times)
    nb = edges.size - 1
    rows, summ = [], []
    for t in (t for t in TRACKERS if t.case == case):
        tr = merged["trackers"][t.name]
        P = pcrlb_from_info(geo.times, info1 / t.sigma ** 2, q=t.q,
                            vel_sigma=t.vel_sigma, n_start=geo.n_start)
        pos_b = np.trace(P[:, :3, :3], axis1=1, axis2=2)
        vel_b = np.trace(P[:, 3:, 3:], axis1=1, axis2=2)
        status = tr["status"]
        # a run whose track failed (a start that failed, a gap): its
        # errors are NaN from there; counted, not averaged
        fail = ~np.isfinite(tr["pos_sq"][:, geo.n_start - 1:]).all(axis=1) | \
            ~np.isfinite(tr["nees"][:, geo.n_start - 1:]).all(axis=1)
        ok = ~fail
        n = int(ok.sum())
        ps, vsq, ne = tr["pos_sq"][ok], tr["vel_sq"][ok], tr["nees"][ok]
        bi = _boot_idx(seed, case, n)
        band = chi2_mean_band(max(n, 1), t.nees_dim)
        # per bearing, over the runs
        nees_k = ne.mean(axis=0)
        inside = (nees_k >= band[0]) & (nees_k <= band[1])
        mse_k = ps.mean(axis=0)
        # the bias: |mean error|^2 (less its own noise, MSE / n) over MSE
        bias2 = np.sum((tr["err_sum"][:, :3] / n) ** 2, axis=-1) - mse_k / n
        # per run, the averages over t > LATE
        s_pos = ps[:, late].mean(axis=1)
        s_vel = vsq[:, late].mean(axis=1)
        s_nees = ne[:, late].mean(axis=1)
        bpos, bvel = pos_b[late].mean(), vel_b[late].mean()
        fin = ps[:, -1]
        row = {"case": case, "tracker": t.name, "trials": N, "n": n,
               "n_fail": int(fail.sum()), "q": t.q,
               "vel_sigma": t.vel_sigma, "sigma": t.sigma,
               "nees_dim": t.nees_dim,
               "pos_rmse_late": math.sqrt(s_pos.mean()),
               "pos_bound_late": math.sqrt(bpos),
               "vel_rmse_late": math.sqrt(s_vel.mean()),
               "vel_bound_late": math.sqrt(bvel),
               "pos_ratio": math.sqrt(s_pos.mean() / bpos),
               **_pref("pos_ratio", _interval(np.sqrt(_boot(s_pos, bi) / bpos))),
               "vel_ratio": math.sqrt(s_vel.mean() / bvel),
               **_pref("vel_ratio", _interval(np.sqrt(_boot(s_vel, bi) / bvel))),
               "nees_mean": float(s_nees.mean()),
               **_pref("nees_mean", _interval(_boot(s_nees, bi))),
               "nees_in_band": float(inside[late].mean()),
               "band_lo": band[0], "band_hi": band[1],
               "bias2_frac": float(bias2[late].mean() / mse_k[late].mean()),
               "final_mse_db": float(_db(fin.mean())),
               **_pref("final_mse_db", _interval(_db(_boot(fin, bi)))),
               "final_bound_db": float(_db(pos_b[-1])),
               "gated_good": float(np.mean((status == -19)[~tr["outlier"]])),
               "statuses": _status_counts(status)}
        if t.outlier_frac > 0:
            out_m = tr["outlier"][ok]
            g = ((status[ok] == -19) & out_m).sum(axis=1).astype(float)
            no = out_m.sum(axis=1).astype(float)
            row["gated"] = float(g.sum() / no.sum())
            row.update(_pref("gated", _interval(_boot(g, bi) / _boot(no, bi))))
            clean = merged["trackers"][_clean_of(t).name]["pos_sq"][ok][:, -1]
            row["vs_clean_db"] = float(_db(fin.mean() / clean.mean()))
            row.update(_pref("vs_clean_db", _interval(
                _db(_boot(fin, bi) / _boot(clean, bi)))))
        if "wls_sq" in merged and t.outlier_frac == 0.0:
            w = merged["wls_sq"][ok]
            row["wls_mse_db"] = float(_db(w.mean()))
            row["vs_wls_db"] = float(_db(fin.mean() / w.mean()))
            row.update(_pref("vs_wls_db", _interval(
                _db(_boot(fin, bi) / _boot(w, bi)))))
        summ.append(row)
        # the curves, binned by BIN s, for the CSV and the figure
        bp, cnt = _binned(ps, which, nb)
        bv, _ = _binned(vsq, which, nb)
        bn, _ = _binned(ne, which, nb)
        for b in range(nb):
            sel = which == b
            if not cnt[b] or not np.isfinite(pos_b[sel]).all():
                continue
            mse, vm = bp[:, b].mean(), bv[:, b].mean()
            rows.append({
                "case": case, "tracker": t.name, "trials": N,
                "t_lo": float(edges[b]), "t_hi": float(edges[b + 1]),
                "bearings": int(cnt[b]),
                "pos_rmse": math.sqrt(mse),
                "pos_rmse_se": _rms_se(bp[:, b]),
                "pos_bound": math.sqrt(pos_b[sel].mean()),
                "vel_rmse": math.sqrt(vm),
                "vel_rmse_se": _rms_se(bv[:, b]),
                "vel_bound": math.sqrt(vel_b[sel].mean()),
                "nees_mean": float(bn[:, b].mean()),
                "nees_se": float(bn[:, b].std(ddof=1) / math.sqrt(n)),
                "band_lo": band[0], "band_hi": band[1],
                "in_band": float(inside[sel].mean())})
    return {"case": case, "rows": rows, "summary": summ, "n_uav": geo.n_uav,
            "K": geo.K, "n_start": geo.n_start, "rates": geo.rates.tolist()}


def _rms_se(x: np.ndarray) -> float:
    """SE of sqrt(mean(x)) over runs (the delta method)."""
    m = x.mean()
    return float(x.std(ddof=1) / math.sqrt(x.size) / (2 * math.sqrt(m)))


def _clean_of(t: Trk) -> Trk:
    """The clean-bearing tracker an outlier tracker is paired with."""
    return next(c for c in TRACKERS if c.case == t.case and c.q == t.q
                and c.sigma == t.sigma and c.outlier_frac == 0.0)


def _pref(name: str, iv: Dict) -> Dict:
    return {f"{name}_lo": iv["lo"], f"{name}_hi": iv["hi"],
            f"{name}_se": iv["se"]}


def _status_counts(status: np.ndarray) -> str:
    vals, cnt = np.unique(status, return_counts=True)
    return " ".join(f"{pyaoa.Status(int(v)).name}:{int(c)}"
                    for v, c in zip(vals, cnt))


def targets(summary: List[Dict]) -> List[Dict]:
    """One row per target of :data:`TARGETS`: value, interval, verdict."""
    out = []
    for key, case, name, qty, lo, hi, what in TARGETS:
        r = next((s for s in summary if s["case"] == case
                  and s["tracker"] == name), None)
        if r is None or qty not in r:
            continue
        v = r[qty]
        if qty == "nees_in_band":          # a fraction of time steps: the
            a = b = v                        # value itself decides
        else:
            a, b = r[f"{qty}_lo"], r[f"{qty}_hi"]
        out.append({"target": key, "case": case, "tracker": name,
                    "quantity": qty, "value": v, "lo": a, "hi": b,
                    "se": r.get(f"{qty}_se", math.nan),
                    "lower": lo, "upper": hi, "what": what,
                    "verdict": verdict(a, b, lo, hi), "trials": r["trials"]})
    return out


def tracking(trials: int, seed: int, progress: Callable = _noop,
             runs: Optional[int] = None) -> Dict:
    """The experiment: ``runs`` (default :func:`n_runs` of ``trials``)
    independent runs of each case; returns ``{"params", "rows" (binned
    curves), "summary" (per tracker), "targets", "cases"}``."""
    n = n_runs(trials) if runs is None else int(runs)
    rows, summ, cases = [], [], {}
    for case in CASES:
        progress(f"tracking: {case}, {n} runs")
        ch = [run_chunk(case, seed, list(range(lo, min(lo + CHUNK, n))))
              for lo in range(0, n, CHUNK)]
        s = summarise(merge_chunks(ch), seed)
        rows += s["rows"]
        summ += s["summary"]
        cases[case] = {k: s[k] for k in ("n_uav", "K", "n_start", "rates")}
    return {"params": {"runs": n, "trials": n, "seed": seed, "sigma": SIGMA,
                       "n_uav": N_UAV, "duration": DURATION, "pfa": PFA,
                       "q_cv": Q_CV, "q_turn": Q_TURN, "late": LATE,
                       "bin": BIN, "start_window": START_WINDOW,
                       "vel_sigma": VEL_SIGMA,
                       "vel_sigma_static": VEL_SIGMA_STATIC,
                       "outlier_frac": OUTLIER_FRAC, "max_dt": MAX_DT,
                       "boot": BOOT},
            "rows": rows, "summary": summ, "targets": targets(summ),
            "cases": cases}
