"""The tracker against its peers on the same bearings (issue 24, item 4).

``python -m pyaoa reproduce peers [--runs N] [--out DIR] [--seed S]``
(or ``python -m pyaoa_study.track_compare``) runs, on the scenarios of
:mod:`pyaoa_study.track_scenario`, case ``cv`` (nearly constant velocity,
``q`` matched) and case ``static`` (``q = 0``):

* ``ours``: :func:`pyaoa.track` (the C core), bootstrap from the first
  ``n_start`` bearings, no gate (Stone Soup's filters have none);
* ``ss_ekf``, ``ss_ukf``: Stone Soup's EKF and UKF started from the state,
  covariance and time ``ours`` has after its bootstrap, fed the same later
  bearings (:func:`pyaoa_study.track_peers.stonesoup_track`);
* ``window_kf``: an MSD-WLS fix per 1 s window fed to a linear KF
  (:func:`pyaoa_study.track_peers.window_kf`), the baseline a user would
  write today.

It writes ``DIR/track_peers.csv`` (per case and method: time-averaged
position and velocity RMSE and mean 6-D NEES after 10 s, with bootstrap
intervals over runs), ``DIR/track_peers_time.csv`` (the same per 1 s bin),
``DIR/track_peers_timing.csv`` (time per update) and ``DIR/TRACK_PEERS.md``
(the tables and the verdicts of :func:`verdicts`).  Without Stone Soup the
Stone Soup rows are skipped with one message; the run does not fail.
"""

from __future__ import annotations

import argparse
import math
import sys
import time
from pathlib import Path
from typing import Dict, List, Optional, Sequence

import numpy as np

from . import track_peers as TP
from .reproduce import write_csv

__all__ = ["METHODS", "CASES", "T_AFTER", "run_case", "summarize",
           "time_per_update", "verdicts", "main", "VEL_SIGMA"]

METHODS = ("ours", "ss_ekf", "ss_ukf", "window_kf")
LABELS = {"ours": "pyaoa.track (C)", "ss_ekf": "Stone Soup EKF",
          "ss_ukf": "Stone Soup UKF", "window_kf": "MSD-WLS 1 s window + KF"}
CASES = ("cv", "static", "cv_outliers")
#: the cases the issue's goal is judged on (clean bearings: Stone Soup's
#: filters have no gate)
GOAL_CASES = ("cv", "static")
#: the outlier case: this fraction of the bearings after the bootstrap
#: replaced by 0.2-0.5 rad outliers; ours gates at PFA, the peers cannot
OUTLIER_FRAC = 0.05
PFA = 1e-3
#: the time after which errors are averaged, s
T_AFTER = 10.0
#: the velocity prior of every filter's start, m/s per axis
VEL_SIGMA = 20.0
#: the speed goal: at least this many times faster than Stone Soup
SPEED_GOAL = 100.0
#: RMSE "equal": ours at most this factor above the peer's
RMSE_TOL = 1.01
#: NEES: ours as close to 6 as the peer's, or within this fraction of 6
NEES_TOL = 0.10
BOOT = 2000


def _nees(err: np.ndarray, cov: np.ndarray) -> np.ndarray:
    out = np.full(err.shape[0], np.nan)
    ok = np.isfinite(err).all(-1) & np.isfinite(cov).all((-1, -2))
    if ok.any():
        out[ok] = np.einsum("ki,ki->k", err[ok],
                            np.linalg.solve(cov[ok], err[ok][..., None])[..., 0])
    return out


def run_case(case: str, runs: int, seed: int, *, methods: Sequence[str],
             scenario_kw: Optional[dict] = None, progress=None,
             make=None) -> Dict:
    """``runs`` independent runs of ``case``; per method and run the
    bearing times and the squared position / velocity errors and NEES of
    the estimate after each bearing from the first one after the
    bootstrap.  ``make(case, rng) -> (scenario, az, el)`` replaces the
    scenario module (tests)."""
    import pyaoa
    progress = progress or (lambda m: None)
    if make is None:
        from . import track_scenario as S

        def make(case, rng):
            out = case == "cv_outliers"
            scn = S.make_scenario("cv" if out else case, rng,
                                  **(scenario_kw or {}))
            az, el, _ = S.measure(scn, rng,
                                  outlier_frac=OUTLIER_FRAC if out else 0.0,
                                  clean_first=scn.n_start)
            return scn, az, el
    rng = np.random.default_rng([seed, CASES.index(case) if case in CASES
                                 else 99])
    pfa = PFA if case == "cv_outliers" else 0.0
    out = {m: {"t": [], "e2p": [], "e2v": [], "nees": [], "fail": 0}
           for m in methods}
    ss_time = {m: [] for m in methods if m.startswith("ss_")}
    t0 = time.perf_counter()
    gated = n_later = 0
    for r in range(runs):
        scn, az, el = make(case, rng)
        q = float(scn.q_true)
        sig = float(scn.sigma[0])
        n0 = int(scn.n_start)
        times, uav, truth = scn.times, scn.uav_pos, scn.truth
        res = pyaoa.track(times, uav, az, el, sigma=sig, q=q,
                          vel_sigma=VEL_SIGMA, max_dt=5.0, start=n0,
                          pfa=pfa, on_error="nan")
        x0, p0, ts = TP.bootstrap_start(res, n0)
        gated += int(np.count_nonzero(res.status == pyaoa.ERR_GATED))
        n_later += times.size - n0
        later = slice(n0, None)
        for m in methods:
            try:
                if m == "ours":
                    xs, ps = res.state[later], res.covariance[later]
                elif m.startswith("ss_"):
                    xs, ps = TP.stonesoup_track(
                        m[3:], times[later], uav[later], az[later], el[later],
                        sig, x0, p0, ts, q, out_time=ss_time[m])
                else:
                    xs, ps = TP.window_kf(times, uav, az, el, sig, q,
                                          VEL_SIGMA)
                    xs, ps = xs[later], ps[later]
            except Exception:  # a diverged peer (e.g. a non-PD sigma set)
                out[m]["fail"] += 1
                continue
            e = xs - truth[later]
            out[m]["t"].append(times[later])
            out[m]["e2p"].append(np.sum(e[:, :3] ** 2, -1))
            out[m]["e2v"].append(np.sum(e[:, 3:] ** 2, -1))
            out[m]["nees"].append(_nees(e, ps))
        if (r + 1) % max(1, runs // 10) == 0 or r + 1 == runs:
            progress(f"peers {case}: run {r + 1}/{runs} "
                     f"({time.perf_counter() - t0:.0f} s)")
    return {"case": case, "runs": runs, "data": out, "ss_time": ss_time,
            "gated_frac": gated / max(n_later, 1), "pfa": pfa}


def _per_run_sums(d: Dict, t_after: float):
    """Per run: sums of e2p, e2v, nees over bearings after ``t_after`` and
    their count (NEES over its finite values)."""
    rows = []
    for t, a, b, n in zip(d["t"], d["e2p"], d["e2v"], d["nees"]):
        sel = (t > t_after) & np.isfinite(a)
        fin = sel & np.isfinite(n)
        rows.append((a[sel].sum(), b[sel].sum(), sel.sum(), n[fin].sum(),
                     fin.sum()))
    return np.array(rows, np.float64).reshape(-1, 5)


def _stats(s: np.ndarray):
    """(pos RMSE, vel RMSE, mean NEES) of per-run sums ``s (..., R, 5)``."""
    tot = s.sum(-2)
    return (np.sqrt(tot[..., 0] / tot[..., 2]),
            np.sqrt(tot[..., 1] / tot[..., 2]), tot[..., 3] / tot[..., 4])


def summarize(res: Dict, *, t_after: float = T_AFTER, seed: int = 0,
              boot: int = BOOT) -> List[Dict]:
    """Rows per method: time-averaged position / velocity RMSE and mean
    NEES after ``t_after`` with 95 % bootstrap intervals over runs, and
    each peer's ratio to ``ours`` (paired: the same resampled runs)."""
    data = res["data"]
    rng = np.random.default_rng(seed)
    sums = {m: _per_run_sums(d, t_after) for m, d in data.items()}
    n_runs = {m: s.shape[0] for m, s in sums.items()}
    rows = []
    base = sums.get("ours")
    for m, s in sums.items():
        row = {"case": res["case"], "method": m, "runs": n_runs[m],
               "failed": data[m]["fail"],
               "gated_frac": res.get("gated_frac", 0.0) if m == "ours" else 0.0}
        if s.shape[0] == 0:
            rows.append(row)
            continue
        idx = rng.integers(0, s.shape[0], (boot, s.shape[0]))
        pr, vr, ne = _stats(s)
        bp, bv, bn = _stats(s[idx])
        row.update(pos_rmse=float(pr), pos_lo=float(np.percentile(bp, 2.5)),
                   pos_hi=float(np.percentile(bp, 97.5)), vel_rmse=float(vr),
                   vel_lo=float(np.percentile(bv, 2.5)),
                   vel_hi=float(np.percentile(bv, 97.5)), nees=float(ne),
                   nees_lo=float(np.percentile(bn, 2.5)),
                   nees_hi=float(np.percentile(bn, 97.5)))
        if m != "ours" and base is not None and base.shape == s.shape:
            rb = _stats(base[idx])[0] / bp
            row.update(ours_over_pos=float(_stats(base)[0] / pr),
                       ours_over_pos_lo=float(np.percentile(rb, 2.5)),
                       ours_over_pos_hi=float(np.percentile(rb, 97.5)))
        rows.append(row)
    return rows


def over_time(res: Dict, *, step: float = 1.0) -> List[Dict]:
    """Per method and ``step`` s bin: position / velocity RMSE and mean
    NEES over the runs' bearings in the bin."""
    rows = []
    for m, d in res["data"].items():
        if not d["t"]:
            continue
        t = np.concatenate(d["t"])
        a = np.concatenate(d["e2p"])
        b = np.concatenate(d["e2v"])
        n = np.concatenate(d["nees"])
        k = np.floor(t / step).astype(int)
        for j in np.unique(k):
            sel = (k == j) & np.isfinite(a)
            if not sel.any():
                continue
            fin = sel & np.isfinite(n)
            rows.append({"case": res["case"], "method": m,
                         "t_mid": float((j + 0.5) * step),
                         "pos_rmse": float(np.sqrt(a[sel].mean())),
                         "vel_rmse": float(np.sqrt(b[sel].mean())),
                         "nees": float(n[fin].mean()) if fin.any() else math.nan,
                         "n": int(sel.sum())})
    return rows


def time_per_update(repeats: int = 5, *, batch: int = 200,
                    ss_bearings: int = 300, seed: int = 7, make=None,
                    kinds: Sequence[str] = ("ekf", "ukf")) -> Dict:
    """Seconds per bearing: ``pyaoa.track`` over ``batch`` tracks of one
    run's bearings (wall time of the call / bearings) and Stone Soup per
    update (model, detection, predict, update) over ``ss_bearings``
    bearings, alternated in this process, ``repeats`` times.  Returns
    per repeat the times and the ratios."""
    import pyaoa
    if make is None:
        from . import track_scenario as S

        def make(case, rng):
            scn = S.make_scenario(case, rng)
            az, el, _ = S.measure(scn, rng)
            return scn, az, el
    rng = np.random.default_rng(seed)
    scn, az, el = make("cv", rng)
    k = scn.K
    q, sig, n0 = float(scn.q_true), float(scn.sigma[0]), int(scn.n_start)
    noise = rng.standard_normal((2, batch, k)) * sig
    azb, elb = scn.az_true + noise[0], scn.el_true + noise[1]
    tb = np.broadcast_to(scn.times, (batch, k))
    ub = np.broadcast_to(scn.uav_pos, (batch, k, 3))
    kw = dict(sigma=sig, q=q, vel_sigma=VEL_SIGMA, max_dt=5.0, start=n0,
              on_error="nan")
    res = pyaoa.track(scn.times, scn.uav_pos, az, el, **kw)
    x0, p0, ts = TP.bootstrap_start(res, n0)
    sl = slice(n0, n0 + ss_bearings)
    have = TP.have_stonesoup()
    out = {"ours": [], **({k_: [] for k_ in kinds} if have else {}),
           "bearings_ours": batch * k, "bearings_ss": min(ss_bearings, k - n0)}
    pyaoa.track(tb, ub, azb, elb, **kw)                    # warm up
    for _ in range(repeats):
        c = time.perf_counter()
        pyaoa.track(tb, ub, azb, elb, **kw)
        out["ours"].append((time.perf_counter() - c) / (batch * k))
        if have:
            for kind in kinds:
                per: List[float] = []
                TP.stonesoup_track(kind, scn.times[sl], scn.uav_pos[sl],
                                   az[sl], el[sl], sig, x0, p0, ts, q,
                                   out_time=per)
                out[kind].append(float(np.mean(per)))
    return out


def timing_rows(tm: Dict) -> List[Dict]:
    """Per Stone Soup filter: the per-repeat ratio's median and range."""
    rows = [{"method": "ours", "s_per_update": float(np.median(tm["ours"])),
             "min": float(np.min(tm["ours"])), "max": float(np.max(tm["ours"])),
             "repeats": len(tm["ours"]), "bearings": tm["bearings_ours"]}]
    for kind in ("ekf", "ukf"):
        if kind not in tm:
            continue
        ratio = np.array(tm[kind]) / np.array(tm["ours"])
        rows.append({"method": f"ss_{kind}",
                     "s_per_update": float(np.median(tm[kind])),
                     "min": float(np.min(tm[kind])),
                     "max": float(np.max(tm[kind])),
                     "repeats": len(tm[kind]), "bearings": tm["bearings_ss"],
                     "speedup": float(np.median(ratio)),
                     "speedup_lo": float(np.min(ratio)),
                     "speedup_hi": float(np.max(ratio))})
    return rows


def verdicts(summary: Sequence[Dict], timing: Sequence[Dict]) -> List[Dict]:
    """The issue's goal against each Stone Soup filter, per case: RMSE
    equal or better (ours / peer position RMSE <= RMSE_TOL), consistency
    equal or better (``|NEES_ours / 6 - 1|`` at most the peer's, or at
    most NEES_TOL), speed (the smallest per-repeat ratio >= SPEED_GOAL).
    Each a dict ``goal, peer, case, figure, verdict`` (MET / NOT MET)."""
    out = []
    by = {(r["case"], r["method"]): r for r in summary}
    for (case, m), r in sorted(by.items()):
        if (case not in GOAL_CASES or not m.startswith("ss_")
                or "pos_rmse" not in r):
            continue
        o = by.get((case, "ours"))
        if o is None or "pos_rmse" not in o:
            continue
        ratio = o["pos_rmse"] / r["pos_rmse"]
        out.append({"goal": "position RMSE equal or better", "peer": m,
                    "case": case,
                    "figure": f"ours/peer {ratio:.3f} (ours {o['pos_rmse']:.3g} m,"
                              f" peer {r['pos_rmse']:.3g} m)",
                    "verdict": "MET" if ratio <= RMSE_TOL else "NOT MET"})
        do, dp = abs(o["nees"] / 6 - 1), abs(r["nees"] / 6 - 1)
        out.append({"goal": "consistency equal or better", "peer": m,
                    "case": case,
                    "figure": f"mean NEES ours {o['nees']:.2f}, peer {r['nees']:.2f}",
                    "verdict": "MET" if (do <= dp or do <= NEES_TOL)
                    else "NOT MET"})
    for t in timing:
        if "speedup" not in t:
            continue
        out.append({"goal": f"at least {SPEED_GOAL:g}x faster",
                    "peer": t["method"], "case": "cv",
                    "figure": f"{t['speedup']:.0f}x ({t['speedup_lo']:.0f}-"
                              f"{t['speedup_hi']:.0f}x over {t['repeats']} repeats)",
                    "verdict": "MET" if t["speedup_lo"] >= SPEED_GOAL
                    else "NOT MET"})
    return out


# --------------------------------------------------------------------------
# output

def _g(r, k, fmt):
    v = r.get(k)
    return "–" if v is None or (isinstance(v, float) and not math.isfinite(v)) \
        else format(v, fmt)


def markdown(summary, timing, verd, meta) -> str:
    lines = [f"# The tracker against its peers ({meta['command']})", "",
             f"{meta['runs']} runs per case, seed {meta['seed']}, "
             f"{meta['date']}; {meta['machine']}; Stone Soup "
             f"{meta['stonesoup']}.  Same bearings, same NCV model and q, "
             "same start (the state and covariance `pyaoa.track` has after "
             "its bootstrap); no gate (Stone Soup's filters have none), "
             f"except in case cv_outliers ({OUTLIER_FRAC:.0%} of the bearings "
             f"0.2-0.5 rad off), where ours gates at pfa {PFA:g}.  "
             f"After {T_AFTER:g} s; [95 % bootstrap interval over runs].", "",
             "| case | method | pos RMSE (m) | vel RMSE (m/s) | mean NEES (6) "
             "| ours / method, pos RMSE | failed runs | gated |",
             "|---|---|---|---|---|---|---|---|"]
    for r in summary:
        if "pos_rmse" not in r:
            lines.append(f"| {r['case']} | {LABELS[r['method']]} | – | – | – "
                         f"| – | {r['failed']} | – |")
            continue
        rat = (f"{r['ours_over_pos']:.3f} [{r['ours_over_pos_lo']:.3f}, "
               f"{r['ours_over_pos_hi']:.3f}]" if "ours_over_pos" in r else "–")
        lines.append(
            f"| {r['case']} | {LABELS[r['method']]} | {r['pos_rmse']:.3f} "
            f"[{r['pos_lo']:.3f}, {r['pos_hi']:.3f}] | {r['vel_rmse']:.3f} "
            f"[{r['vel_lo']:.3f}, {r['vel_hi']:.3f}] | {r['nees']:.2f} "
            f"[{r['nees_lo']:.2f}, {r['nees_hi']:.2f}] | {rat} | {r['failed']} "
            f"| {100 * r.get('gated_frac', 0.0):.2f} % |")
    lines += ["", "Time per update (median of the repeats, alternated in one "
              "process; ours: `pyaoa.track` over a batch / bearings; Stone "
              "Soup: model, detection, predict and update per bearing):", "",
              "| method | s per update | speed-up (range over repeats) |",
              "|---|---|---|"]
    for t in timing:
        sp = (f"{t['speedup']:.0f}x ({t['speedup_lo']:.0f}-{t['speedup_hi']:.0f})"
              if "speedup" in t else "–")
        lines.append(f"| {LABELS[t['method']]} | {t['s_per_update']:.3g} | {sp} |")
    lines += ["", "| goal | peer | case | figure | verdict |", "|---|---|---|---|---|"]
    for v in verd:
        lines.append(f"| {v['goal']} | {LABELS[v['peer']]} | {v['case']} | "
                     f"{v['figure']} | {v['verdict']} |")
    if meta.get("skipped"):
        lines += ["", meta["skipped"]]
    return "\n".join(lines) + "\n"


def build_parser(prog="pyaoa reproduce peers"):
    p = argparse.ArgumentParser(prog=prog, description=(
        "the tracker (pyaoa.track) against Stone Soup's EKF and UKF and an "
        "MSD-WLS-window Kalman filter on the same bearings (issue 24 item "
        "4); Stone Soup is optional (the study's 'peers' extra): without "
        "it its rows are skipped"))
    p.add_argument("--runs", type=int, default=100,
                   help="Monte Carlo runs per case (default 100)")
    p.add_argument("--cases", nargs="+", choices=CASES,
                   default=list(GOAL_CASES),
                   help="default: cv static (the goal's cases); cv_outliers: "
                   f"{OUTLIER_FRAC:.0%} outliers, ours gated at pfa {PFA:g}, "
                   "the peers without a gate".replace("%", "%%"))
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--sigma", type=float, default=None,
                   help="bearing noise sigma, rad (default: the scenario's, "
                   "0.02)")
    p.add_argument("--repeats", type=int, default=5,
                   help="timing repeats (default 5)")
    p.add_argument("--out", default="build/track-peers",
                   help="output directory (default build/track-peers)")
    p.add_argument("--quick", action="store_true",
                   help="4 runs of 20 s per case, 2 timing repeats: checks "
                   "the pipeline, not for conclusions")
    return p


def main(argv: Optional[List[str]] = None, *, make=None) -> int:
    """``pyaoa reproduce peers`` with ``argv``; ``make`` replaces the
    scenario module (tests).  Returns the exit code."""
    import datetime
    import platform

    args = build_parser().parse_args(argv)
    if args.runs < 2:
        print("pyaoa: error: --runs must be >= 2", file=sys.stderr)
        return 2
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    have = TP.have_stonesoup()
    methods = list(METHODS) if have else ["ours", "window_kf"]
    skipped = None
    if not have:
        skipped = ("Stone Soup is not installed (pip install stonesoup, or "
                   "the 'peers' extra): its EKF and UKF rows are skipped.")
        print(f"peers: {skipped}", file=sys.stderr)
    runs = 4 if args.quick else args.runs
    kw = {"duration": 20.0} if args.quick else {}
    if args.sigma is not None:
        kw["sigma"] = args.sigma
    repeats = 2 if args.quick else args.repeats

    def progress(m):
        print(m, file=sys.stderr, flush=True)

    summary, rows_t = [], []
    for case in args.cases:
        res = run_case(case, runs, args.seed, methods=methods,
                       scenario_kw=kw, progress=progress, make=make)
        summary += summarize(res, seed=args.seed)
        rows_t += over_time(res)
    tm = time_per_update(repeats, seed=args.seed, make=make,
                         batch=4 if make is not None else 200)
    timing = timing_rows(tm)
    verd = verdicts(summary, timing)
    cmd = "python -m pyaoa reproduce peers " + " ".join(argv or sys.argv[1:])
    meta = {"command": cmd.strip(), "runs": runs, "seed": args.seed,
            "date": datetime.datetime.now(datetime.timezone.utc)
            .strftime("%Y-%m-%d %H:%M UTC"),
            "machine": f"{platform.machine()}, Python {platform.python_version()}",
            "stonesoup": _ss_version(), "skipped": skipped}
    write_csv(out / "track_peers.csv", summary)
    write_csv(out / "track_peers_time.csv", rows_t)
    write_csv(out / "track_peers_timing.csv", timing)
    (out / "TRACK_PEERS.md").write_text(markdown(summary, timing, verd, meta),
                                        encoding="utf-8")
    for v in verd:
        print(f"{v['goal']} vs {v['peer']} ({v['case']}): {v['verdict']}: "
              f"{v['figure']}")
    print(f"outputs in {out}")
    return 0


def _ss_version() -> str:
    if not TP.have_stonesoup():
        return "not installed"
    from importlib.metadata import version
    return version("stonesoup")


if __name__ == "__main__":
    sys.exit(main())
