"""The batch path against the scalar core (issue 27): MSD-LS from angles
and from directions, CIS K=3 and MSD-WLS P=1 from angles, float64 and
float32, each timed with
``pyaoa.simd_path`` set to the scalar core and to the best path of the
CPU, passes alternated (timing.alternated) so that both see the same
machine load; hot (the first 1,000 cases, called repeatedly: in cache)
and streamed (the whole big batch once per pass).  The float64 angles
row also alternates vectorised NumPy (methods.numpy_msd_ls) on the
streamed batch: the target's ratio."""

from __future__ import annotations

from typing import Callable, List

import numpy as np

from .environment import loadavg
from .methods import numpy_msd_ls
from .settings import K_CIS, P_WLS, Config
from .timing import alternated

HOT = 1000


def _directions(az, el):
    ce = np.cos(el)
    return np.ascontiguousarray(
        np.stack([ce * np.cos(az), ce * np.sin(az), np.sin(el)], axis=-1))


def _call(path: str, est: str, pos, az, el, dirs,
          reps: int) -> Callable[[], object]:
    import pyaoa

    fn = getattr(pyaoa, est)
    kw = ({"iterations": K_CIS} if est == "cis" else
          {"passes": P_WLS} if est == "msd_wls" else {})

    def run():
        old = pyaoa.simd_path()
        pyaoa.simd_path(path)
        try:
            for _ in range(reps):
                if dirs is None:
                    out = fn(pos, az, el, on_error="nan", **kw).position
                else:
                    out = fn(pos, directions=dirs, on_error="nan",
                             **kw).position
        finally:
            pyaoa.simd_path(old)
        return out

    return run


def measure_simd(data, data32, m: int, cfg: Config,
                 log: Callable[[str], None]) -> List[dict]:
    """One dict per (form, dtype, hot/streamed): scalar and SIMD ns/solve
    (best pass), their ratio (best and median), NumPy's where timed."""
    import pyaoa

    best_path = pyaoa.simd_path("auto")
    rows = []
    for dt, (pos, az, el) in (("float64", data), ("float32", data32)):
        dirs_all = _directions(az, el).astype(az.dtype)
        for est, form in (("msd_ls", "angles"), ("msd_ls", "directions"),
                          ("cis", "angles"), ("msd_wls", "angles")):
            for kind in ("hot", "streamed"):
                n = min(HOT, az.shape[0]) if kind == "hot" else az.shape[0]
                reps = max(1, az.shape[0] // n // 10) if kind == "hot" else 1
                p, a, e = pos[:n], az[:n], el[:n]
                d = dirs_all[:n] if form == "directions" else None
                calls = [_call("scalar", est, p, a, e, d, reps),
                         _call(best_path, est, p, a, e, d, reps)]
                with_numpy = (kind == "streamed" and form == "angles"
                              and dt == "float64" and est == "msd_ls")
                if with_numpy:
                    calls.append(lambda p=p, a=a, e=e: numpy_msd_ls(p, a, e))
                log(f"M={m}: {est} {form} {dt} {kind}: scalar vs "
                    f"{best_path}, passes alternated")
                load = loadavg()
                best, med, nrep, outs = alternated(calls, cfg)
                same = bool(np.array_equal(
                    np.asarray(outs[0]).view(np.uint8),
                    np.asarray(outs[1]).view(np.uint8)))
                solves = n * reps
                row = dict(m=m, estimator={"cis": f"cis K={K_CIS}",
                                           "msd_wls": f"msd_wls P={P_WLS}"}
                           .get(est, est), form=form, dtype=dt, kind=kind, batch=n,
                           calls_per_pass=reps, path=best_path,
                           scalar_ns=best[0] / solves * 1e9,
                           simd_ns=best[1] / solves * 1e9,
                           ratio=best[0] / best[1],
                           median_ratio=med[0] / med[1], reps=nrep,
                           same_bits=same,
                           load=f"{load[0] if load else 'unknown'} -> "
                           f"{loadavg()[0] if load else 'unknown'}")
                if with_numpy:
                    row["numpy_ns"] = best[2] / n * 1e9
                    row["numpy_ratio"] = best[2] / best[1]
                rows.append(row)
    return rows


def simd_note(r: dict) -> str:
    """One line of the report for a row of :func:`measure_simd`."""
    s = (f"M={r['m']}: batch path {r['estimator']} {r['form']} {r['dtype']} "
         f"{r['kind']} ({r['batch']} cases x {r['calls_per_pass']} calls): "
         f"scalar {r['scalar_ns']:.0f} ns/solve, {r['path']} "
         f"{r['simd_ns']:.0f} ns/solve, {r['ratio']:.2f}x (median "
         f"{r['median_ratio']:.2f}x, {r['reps']} alternated passes, load "
         f"{r['load']}), same bits: {r['same_bits']}")
    if "numpy_ns" in r:
        s += (f"; vectorised NumPy {r['numpy_ns']:.0f} ns/solve, "
              f"{r['numpy_ratio']:.1f}x the {r['path']} path")
    return s


def main() -> None:
    """These rows alone, as the full run takes them (M = 20, 100,000
    cases): ``PYTHONPATH=bench:study python -m pyaoa_bench.simd`` from the
    checkout (the full ``python -m pyaoa bench`` has them in its notes)."""
    import sys

    from .measure import _inputs
    from .settings import default_config

    cfg = default_config()
    _, data, data32, _ = _inputs(cfg.headline_m, cfg.big[cfg.headline_m])
    for r in measure_simd(data, data32, cfg.headline_m, cfg,
                          lambda s: print(s, file=sys.stderr)):
        print(simd_note(r))


if __name__ == "__main__":
    main()
