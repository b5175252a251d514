"""Integrity for real swarms, the evidence: per-UAV noise, GPS error of the
UAV positions, and faulty bearings detected and excluded (FDE).

Monte Carlo on the paper's geometry (M = 20 UAVs uniform in a 50-cube
around the source, sigma^2 = -30 dB on both angles unless stated); every
point runs in chunks (:mod:`pyaoa_study.engine`), chunk c of point index
i drawing from ``SeedSequence(seed, spawn_key=(9, i, c))``.

* ``hetero``: each UAV's {sigma_az, sigma_el} log-uniform over a decade and
  a half around sigma (10^(+-0.75) sigma, independently per angle).
  MSD-WLS with ``uav_sigma`` vs the CRLB with those sigmas; MSD-WLS told
  one common sigma (the geometric mean) for contrast.
* ``gps``: the bearings are measured from the true UAV positions, the
  estimator gets positions with N(0, s^2) errors per axis (s = 0.5).
  MSD-WLS with and without ``position_sigma = s`` vs the CRLB with the UAV
  positions as Gaussian nuisance parameters (each UAV's 2x2 angle block
  R + s^2 J J^T: J J^T is diagonal, 1/h^2 and 1/d^2).
* ``faults``: a fraction of the UAVs (the first ones: positions are iid)
  with bearing errors uniform in [a, b] rad, random sign, in both angles.
  FDE (pfa, at most ``max_exclusions``) vs the clairvoyant CRLB (healthy
  UAVs alone), MSD-WLS alone for contrast; fault-free trials give the
  false-exclusion rate; a sweep of the fault size gives the detection
  probability.
* ``limits`` (:func:`fde_limits`): where FDE misses faults of the same
  0.2-0.5 rad: by the leverage of the faulty UAV (:func:`uav_leverage`),
  for faults on one angle only, and on the UAV nearest the source.
"""

from __future__ import annotations

import math
from typing import Callable, Dict, List, Optional

import numpy as np

import pyaoa

from . import engine
from .crlb import angles_jacobian, crlb_uav_trace
from .scenario import _within_limit, true_angles, wrap_angle
from .stats import db, error_stats, paired_db_diff

__all__ = ["integrity", "INTEGRITY_M", "INTEGRITY_TRIAL_FACTOR", "GPS_SIGMA",
           "FAULT_FRACTIONS", "FAULT_SIZES", "PFA", "MAX_EXCLUSIONS",
           "LEVERAGE_BINS", "LIMIT_CASES", "LIMITS_TRIAL_DIVISOR", "fde_limits",
           "uav_leverage"]

INTEGRITY_M = 20
#: the integrity section runs this many times the other sections' trials:
#: its per-UAV sigma point lies within 0.05-0.1 dB of its 0.3 dB target,
#: which 8000 trials (SE ~0.05 dB) cannot resolve; 200,000 can (~0.01 dB)
INTEGRITY_TRIAL_FACTOR = 25
SIGMA2_DB = -30.0
SPREAD_DECADES = 1.5   # per-UAV sigmas: log-uniform over this many decades
GPS_SIGMA = 0.5        # UAV position error per axis (length unit)
FAULT_FRACTIONS = (0.1, 0.2, 0.3)
FAULT_RANGE = (0.2, 0.5)  # rad, both angles
#: fault sizes (rad, both angles, one value per point) of the detection sweep
FAULT_SIZES = (0.03, 0.05, 0.08, 0.1, 0.15, 0.2, 0.3)
PFA = 1e-3
MAX_EXCLUSIONS = 8  # pyaoa.FDE_MAX_EXCLUSIONS: 30 % of 20 UAVs is 6
#: :func:`fde_limits` runs trials / LIMITS_TRIAL_DIVISOR per case (40,000
#: at the default 200,000): its rates are far from 0 and 1, so that gives
#: SEs below 1 % in every leverage bin, at a fifth of the time (8 cases of
#: 200,000 took 36 s and 0.9 GB)
LIMITS_TRIAL_DIVISOR = 5
#: leverage bin edges of :func:`fde_limits` (the mean leverage is 3 / M)
LEVERAGE_BINS = (0.3, 0.5)
#: the cases of :func:`fde_limits`: (name, which UAVs, which angles, fault
#: size range in rad)
LIMIT_CASES = (
    ("both angles, 10 % random UAVs", "random", "both", FAULT_RANGE),
    ("azimuth only, 10 % random UAVs", "random", "az", FAULT_RANGE),
    ("elevation only, 10 % random UAVs", "random", "el", FAULT_RANGE),
    ("az, el or both at random, 10 % random UAVs", "random", "any", FAULT_RANGE),
    ("both angles, the UAV nearest the source", "nearest", "both", FAULT_RANGE),
    ("azimuth only, the UAV horizontally nearest", "nearest_h", "az",
     FAULT_RANGE),
    ("both angles, 10 % random UAVs", "random", "both", (0.2, 0.2)),
    ("both angles, the UAV nearest the source", "nearest", "both", (0.2, 0.2)),
)
_EXP = 9
_NAN = float("nan")


def _noop(*_a, **_k):
    return None


def _draw(rng, trials: int, m: int, sigma, cube=50.0):
    """Positions around the source at the origin and noisy bearings with
    per-UAV sigmas (trials, m, 2)."""
    pos = rng.uniform(-0.5 * cube, 0.5 * cube, (trials, m, 3))
    src = np.zeros((trials, 3))
    az, el = true_angles(pos, src)
    az = az + sigma[..., 0] * rng.standard_normal((trials, m))
    el = el + sigma[..., 1] * rng.standard_normal((trials, m))
    return pos, src, az, el


def _finish(az, el):
    """Azimuths wrapped to (-pi, pi] (the same bearing); elevations as drawn,
    not clipped: one past the pole (|el| > pi/2) is a valid bearing, the
    same as (az + pi, pi - el), and the core accepts |angle| <= 2 pi (the
    scenario's rule: wrapped by whole turns only beyond that, which the
    section's noise and fault sizes never reach)."""
    return wrap_angle(az), _within_limit(el)[0]


def _nees(res, src):
    """Squared errors and NEES per trial (NaN where the case failed)."""
    err = np.asarray(res.position, np.float64) - src
    cov = np.asarray(res.covariance, np.float64)
    bad = ~np.isfinite(err).all(-1) | ~np.isfinite(cov).all((-2, -1))
    e0 = np.where(bad[:, None], 0.0, err)
    c0 = np.where(bad[:, None, None], np.eye(3), cov)
    nees = np.einsum("bi,bi->b", e0, np.linalg.solve(c0, e0[..., None])[..., 0])
    sq = np.einsum("bi,bi->b", e0, e0)
    return np.where(bad, np.nan, sq), np.where(bad, np.nan, nees)


def _row(point: str, method: str, sq, nees, bound) -> Dict:
    """One method at one point: MSE, gap to the bound, mean NEES (SEs)."""
    st = error_stats(sq)
    gap, gap_se = paired_db_diff(sq, bound)
    ok = np.isfinite(nees)
    n = int(ok.sum())
    return dict(point=point, method=method, trials=int(np.size(sq)), n=st["n"],
                n_fail=st["n_fail"], mse_db=st["mse_db"],
                mse_se_db=st["mse_se_db"], median_db=st["median_db"],
                bound_db=db(np.mean(bound)), gap_db=gap, gap_se_db=gap_se,
                nees_mean=float(np.mean(nees[ok])) if n else _NAN,
                nees_se=float(np.std(nees[ok], ddof=1) / math.sqrt(n))
                if n > 1 else _NAN)


def _hetero(rng, trials: int, m: int, sigma: float) -> Dict:
    """One chunk of the per-UAV sigma point: the bound and each method's
    (squared error, NEES) per trial."""
    half = 0.5 * SPREAD_DECADES
    sig = sigma * 10.0 ** rng.uniform(-half, half, (trials, m, 2))
    pos, src, az, el = _draw(rng, trials, m, sig)
    az, el = _finish(az, el)
    out = {"bound": crlb_uav_trace(pos, src, sig)}
    for name, kw in (("MSD-WLS, per-UAV sigma", {"uav_sigma": sig}),
                     ("MSD-WLS, one common sigma", {"sigma": sigma})):
        r = pyaoa.msd_wls(pos, az, el, 1, on_error="nan", **kw)
        out[name] = _nees(r, src)
    return out


def _gps(rng, trials: int, m: int, sigma: float) -> Dict:
    """One chunk of the UAV position error point (as :func:`_hetero`)."""
    sig = np.full((trials, m, 2), sigma)
    pos, src, az, el = _draw(rng, trials, m, sig)
    az, el = _finish(az, el)
    told = pos + GPS_SIGMA * rng.standard_normal(pos.shape)
    out = {"bound": crlb_uav_trace(pos, src, sig,
                                   np.full((trials, m), GPS_SIGMA))}
    for name, kw in (("MSD-WLS, position_sigma", {"position_sigma": GPS_SIGMA}),
                     ("MSD-WLS, positions taken as exact", {})):
        r = pyaoa.msd_wls(told, az, el, 1, sigma=sigma, on_error="nan", **kw)
        out[name] = _nees(r, src)
    return out


def _method_rows(point: str, got: Dict) -> List[Dict]:
    """The rows of a merged :func:`_hetero` / :func:`_gps` point."""
    return [_row(point, name, *v, got["bound"])
            for name, v in got.items() if name != "bound"]


def _faulty(rng, trials, m, sigma, n_faulty, size):
    """Trials with the first ``n_faulty`` UAVs off by ``size`` = (a, b) rad."""
    sig = np.full((trials, m, 2), sigma)
    pos, src, az, el = _draw(rng, trials, m, sig)
    for ang in (az, el):
        ang[:, :n_faulty] += (rng.choice([-1.0, 1.0], (trials, n_faulty))
                              * rng.uniform(*size, (trials, n_faulty)))
    az, el = _finish(az, el)
    keep = np.ones((trials, m))
    keep[:, :n_faulty] = 0.0
    return pos, src, az, el, crlb_uav_trace(pos, src, sig, keep=keep)


def _fde_stats(r, n_faulty: int) -> Dict:
    """Exclusion counts of an FDE batch (``r["status"]``, ``["excluded"]``,
    ``["n_excluded"]``): ok, all faulty excluded, any healthy excluded, any
    exclusion; fractions of all trials with SEs."""
    status, excluded = r["status"], r["excluded"]
    t = status.size
    ok = status == 0
    caught = ok & excluded[:, :n_faulty].all(axis=1)
    false = ok & excluded[:, n_faulty:].any(axis=1)
    anyx = ok & (r["n_excluded"] > 0)
    out = {"trials": t, "untrusted": int(np.sum(status == pyaoa.ERR_UNTRUSTED)),
           "other_fail": int(np.sum(~ok & (status != pyaoa.ERR_UNTRUSTED)))}
    for k, v in (("caught", caught), ("false_excl", false), ("any_excl", anyx)):
        p = float(np.mean(v))
        out[k] = p
        out[k + "_se"] = math.sqrt(max(p * (1 - p), 1.0 / t) / t)
    return out


def _faults(rng, trials, m, sigma, frac, size=FAULT_RANGE) -> Dict:
    """One chunk of a faults point: the bound, FDE's and MSD-WLS's
    (squared error, NEES) and FDE's status and exclusions per trial."""
    n_faulty = int(round(frac * m))
    pos, src, az, el, bound = _faulty(rng, trials, m, sigma, n_faulty, size)
    f = pyaoa.fde(pos, az, el, sigma=sigma, pfa=PFA,
                  max_exclusions=MAX_EXCLUSIONS, on_error="nan")
    w = pyaoa.msd_wls(pos, az, el, 1, sigma=sigma, on_error="nan")
    return {"bound": bound, "fde": _nees(f, src), "wls": _nees(w, src),
            "status": np.asarray(f.status), "excluded": np.asarray(f.excluded),
            "n_excluded": np.asarray(f.n_excluded)}


def _faults_rows(got: Dict, m: int, frac: float, label=None) -> List[Dict]:
    """The rows of a merged :func:`_faults` point."""
    n_faulty = int(round(frac * m))
    point = label or f"faults {100 * frac:g} %"
    return [dict(_row(point, "FDE", *got["fde"], got["bound"]),
                 **_fde_stats(got, n_faulty), n_faulty=n_faulty),
            dict(_row(point, "MSD-WLS alone", *got["wls"], got["bound"]),
                 n_faulty=n_faulty)]


def uav_leverage(pos, src):
    """Leverage of each UAV (trials, M): the trace of its 2x2 block of the
    hat matrix H = J (J^T J)^-1 J^T of the linearised angle model (J the
    2M x 3 Jacobian of the true angles, equal sigmas as in the faults
    points).  The leverages of a trial sum to 3, mean 3 / M (0.15 at
    M = 20); a UAV near the source has large angle derivatives and so a
    large leverage: the fit follows its bearings, and a fault on them
    leaves a small residual for the chi-square test to see."""
    jac = angles_jacobian(pos, src)                       # (T, M, 2, 3)
    a = jac.reshape(jac.shape[0], -1, 3)                  # (T, 2M, 3)
    inv = np.linalg.inv(np.einsum("tki,tkj->tij", a, a))
    h = np.einsum("tki,tij,tkj->tk", a, inv, a)           # diag of H
    return h.reshape(jac.shape[:2] + (2,)).sum(-1)


def _limit_trial(rng, trials, m, sigma, who, angles, size):
    """Trials with faults uniform in ``size`` rad, random sign, on ``who`` ("random": the first
    10 % of the UAVs, positions being iid; "nearest" / "nearest_h": the one
    nearest the source in 3-D / horizontally) and ``angles`` ("both",
    "az", "el", "any": each faulty UAV az, el or both with equal odds)."""
    sig = np.full((trials, m, 2), sigma)
    pos, src, az, el = _draw(rng, trials, m, sig)
    faulty = np.zeros((trials, m), bool)
    if who == "random":
        faulty[:, :int(round(FAULT_FRACTIONS[0] * m))] = True
    else:
        d = pos if who == "nearest" else pos[..., :2]
        faulty[np.arange(trials), np.argmin(np.linalg.norm(d, axis=-1), -1)] = True
    k = {"both": 3, "az": 1, "el": 2}.get(angles)
    which = rng.integers(1, 4, (trials, m)) if k is None else np.full((trials, m), k)
    for bit, ang in ((1, az), (2, el)):
        on = faulty & (which & bit > 0)
        ang += np.where(on, rng.choice([-1.0, 1.0], (trials, m))
                        * rng.uniform(*size, (trials, m)), 0.0)
    az, el = _finish(az, el)
    return pos, src, az, el, faulty


def _rate(x) -> Dict:
    n = int(np.size(x))
    p = float(np.mean(x)) if n else _NAN
    se = math.sqrt(max(p * (1 - p), 1.0 / n) / n) if n else _NAN
    return {"rate": p, "se": se, "n": n}


def _limit_chunk(rng, trials, m, sigma, who, angles, size) -> Dict:
    """One chunk of a :func:`fde_limits` case: per trial and UAV, excluded
    by a successful FDE, leverage, faulty."""
    pos, src, az, el, faulty = _limit_trial(rng, trials, m, sigma, who,
                                            angles, size)
    r = pyaoa.fde(pos, az, el, sigma=sigma, pfa=PFA,
                  max_exclusions=MAX_EXCLUSIONS, on_error="nan")
    ok = (np.asarray(r.status) == 0)[:, None]
    return {"excl": ok & np.asarray(r.excluded),
            "lev": uav_leverage(pos, src), "faulty": faulty}


def fde_limits(run_cases: Callable, trials: int, m: int, sigma: float,
               cases=LIMIT_CASES) -> List[Dict]:
    """FDE's exclusion of faulty UAVs (faults uniform in the case's size
    range, random sign) case by case (:data:`LIMIT_CASES`; ``rng_of(i)``
    runs the chunked cases, :func:`pyaoa_study.engine.run_points` with
the seed and the cases' point indices).  One row per case: ``caught`` (trials where FDE
    succeeded and excluded every faulty UAV, with ``caught_se``), and the
    fraction of faulty UAVs excluded with the faulty UAV's leverage
    (:func:`uav_leverage`) below 0.3, in [0.3, 0.5) and at 0.5 or more
    (``excl_lev_*``, ``*_se`` and ``n_lev_*`` the faulty UAVs in the bin);
    ``faulty_lev_mean``.  FDE as in the faults points (pfa, at most
    MAX_EXCLUSIONS).  SEs binomial (the faulty UAVs of a trial counted as
    independent)."""
    lo, hi = LEVERAGE_BINS
    bins = (("lt_0p3", lambda h: h < lo), ("0p3_0p5", lambda h: (h >= lo) & (h < hi)),
            ("ge_0p5", lambda h: h >= hi))
    rows = []
    merged = run_cases([(_limit_chunk, (m, sigma, who, angles, tuple(size)))
                        for _name, who, angles, size in cases], trials)
    for (name, who, angles, size), got in zip(cases, merged):
        excl, lev, faulty = got["excl"], got["lev"], got["faulty"]
        c = _rate(np.all(excl | ~faulty, axis=1))
        row = {"case": name, "faulty": who, "angles": angles,
               "size": "{:g}-{:g}".format(*size) if size[0] != size[1]
               else f"{size[0]:g}", "trials": trials,
               "caught": c["rate"], "caught_se": c["se"],
               "faulty_lev_mean": float(np.mean(lev[faulty]))}
        for tag, sel in bins:
            b = _rate(excl[faulty & sel(lev)])
            row.update({f"excl_lev_{tag}": b["rate"], f"excl_lev_{tag}_se": b["se"],
                        f"n_lev_{tag}": b["n"]})
        rows.append(row)
    return rows


def integrity(trials: int = 2000, seed: int = 1, m: int = INTEGRITY_M,
              sigma2_db: float = SIGMA2_DB, progress: Callable = _noop,
              sizes=FAULT_SIZES) -> Dict:
    """Every point of the evidence; ``rows`` (one per method and point),
    ``detect`` (FDE against the fault size, 10 % faulty UAVs) and
    ``limits`` (:func:`fde_limits`, ``trials // LIMITS_TRIAL_DIVISOR`` per
    case)."""
    sigma = math.sqrt(10.0 ** (sigma2_db / 10.0))
    fracs = (0.0,) + tuple(FAULT_FRACTIONS)
    points = [(_hetero, (m, sigma)), (_gps, (m, sigma))]
    points += [(_faults, (m, sigma, fr)) for fr in fracs]
    points += [(_faults, (m, sigma, FAULT_FRACTIONS[0], (s, s))) for s in sizes]
    idx = list(range(2 + len(fracs))) + [100 + j for j in range(len(sizes))]
    progress(f"integrity: {len(points)} points, {trials} trials each")
    merged = engine.run_points(points, trials, seed, _EXP, "integrity",
                               progress, indices=idx)
    rows = _method_rows("hetero", merged[0]) + _method_rows("gps", merged[1])
    for fr, got in zip(fracs, merged[2:2 + len(fracs)]):
        rows += _faults_rows(got, m, fr, "no faults" if fr == 0.0 else None)
    detect = [dict(size=s, size_sigma=s / sigma,
                   **_faults_rows(got, m, FAULT_FRACTIONS[0], f"size {s:g}")[0])
              for s, got in zip(sizes, merged[2 + len(fracs):])]
    progress("integrity: FDE's limits (leverage, one angle, nearest UAV)")

    def run_cases(cases, n):
        return engine.run_points(cases, n, seed, _EXP, "integrity limits",
                                 progress, first_index=200)
    limits = fde_limits(run_cases, max(trials // LIMITS_TRIAL_DIVISOR, 2),
                        m, sigma)
    return {"rows": rows, "detect": detect, "limits": limits,
            "params": {"trials": trials, "m": m, "sigma2_db": sigma2_db,
                       "sigma": sigma, "spread_decades": SPREAD_DECADES,
                       "gps_sigma": GPS_SIGMA, "pfa": PFA,
                       "max_exclusions": MAX_EXCLUSIONS,
                       "fault_range": FAULT_RANGE}}
