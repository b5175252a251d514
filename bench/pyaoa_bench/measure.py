"""The run: for every M, the same inputs through every method, then the
accuracy of each on the big batch; :func:`run_benchmark` is the entry."""

from __future__ import annotations

import datetime as _dt
import shutil
import subprocess
import sys
import tempfile
import time
from dataclasses import asdict
from pathlib import Path
from typing import Callable, Dict, List, Optional, Tuple

import numpy as np

from . import core
from .analysis import analyse
from .environment import environment, loadavg
from .methods import other_methods, pyaoa_methods
from .records import Results, mse
from .settings import K_CIS, P_WLS, SEED, SIGMA2_DB, Config
from .threads import measure_workers
from .timing import alternated, measure_batch_method, measure_loop_method


def check_statuses(data, data32) -> Tuple[Dict[str, str], List[str]]:
    """Which estimators fail on some case: run those with on_error='nan'."""
    import pyaoa

    counts = {"msd_ls": (), "cis": (K_CIS,), "msd_wls": (P_WLS,)}
    on_error, notes = {}, []
    for dt, (p, a, e) in (("f32", data32), ("f64", data)):
        for name, args in counts.items():
            res = getattr(pyaoa, name)(p, a, e, *args, on_error="nan")
            bad = int(np.count_nonzero(res.status))
            if bad:
                on_error[f"{name}.{dt}"] = "nan"
                notes.append(f"{name} {dt}: {bad} case(s) fail (status != 0); "
                             "timed with on_error='nan'")
    return on_error, notes


def _inputs(m: int, nbig: int):
    """(scenario, float64 data, float32 data, mean CRB trace) for M = m."""
    from ._study import crlb_trace, paper_scenario

    sc = paper_scenario(nbig, m=m, sigma2_db=SIGMA2_DB, rng=SEED + m)
    data = (np.ascontiguousarray(sc.positions),
            np.ascontiguousarray(sc.azimuth),
            np.ascontiguousarray(sc.elevation))
    data32 = tuple(x.astype(np.float32) for x in data)
    crb = float(np.mean(crlb_trace(sc.positions, sc.source, sigma=sc.sigma)))
    return sc, data, data32, crb


def _measure_core(exe: Path, tmp: Path, data, m: int, nbig: int, cfg: Config,
                  outputs: dict, res: Results) -> None:
    infile = tmp / f"input_m{m}.bin"
    core.write_input(infile, *data)
    try:
        found = core.run_core_bench(exe, infile, cfg.small, cfg.c_min_time, 25)
        found += core.run_core_bench(exe, infile, (nbig,),
                                     1.5 * cfg.big_min_time, 25)
    except (RuntimeError, OSError, subprocess.SubprocessError) as e:
        res.notes.append(f"M={m}: C core failed: {e}")
        found = []
    finally:
        infile.unlink(missing_ok=True)
    res.records += core.core_records(found, m, outputs)


def _accuracy(res: Results, m: int, nbig: int, outputs: dict, src) -> None:
    """MSE, MSE / MLE's and same-bits of every big-batch record of M."""
    u_mle = outputs.get("mle.gn")
    for r in res.records:
        if r.m != m or r.batch != nbig or r.key not in outputs:
            continue
        u = outputs[r.key]
        n = len(u)
        r.mse, r.nfail = mse(u, src[:n])
        if u_mle is not None:
            k = min(n, len(u_mle))
            r.mse_vs_mle = mse(u[:k], src[:k])[0] / mse(u_mle[:k], src[:k])[0]
        if r.group == "reference":
            tw = outputs[r.twin][:n]
            r.same_bits = bool(np.array_equal(
                np.ascontiguousarray(u).view(np.uint8),
                np.ascontiguousarray(tw).view(np.uint8)))
    for r in res.records:  # the C core: same bits, hence the same MSE
        if r.m == m and r.group == "core" and r.same_bits and r.batch == nbig:
            tw = res.find(m, r.twin, r.batch)
            if tw is not None:
                r.mse, r.mse_vs_mle = tw.mse, tw.mse_vs_mle


def _scipy_note(outputs: dict, m: int) -> Optional[str]:
    us, u_mle = outputs.get("scipy.least_squares"), outputs.get("mle.gn")
    if us is None or u_mle is None:
        return None
    dev = np.linalg.norm(us - u_mle[:len(us)], axis=-1)
    far = int(np.count_nonzero(dev > 1e-3))
    return (f"M={m}: SciPy least_squares vs baselines.mle on the same "
            f"{len(us)} cases: distance between the two estimates median "
            f"{np.median(dev):.1e}, largest {dev.max():.1e}; {far} case(s) "
            "above 1e-3 (cube side 50)")


def _paired_numpy(data, m: int, cfg: Config, log: Callable) -> dict:
    """pyaoa MSD-LS float64 and vectorised NumPy on the whole big batch,
    passes alternated (timing.alternated): the ratio of the speed target,
    which a load change between two separately timed rows would skew."""
    import pyaoa

    from .methods import numpy_msd_ls

    log(f"M={m}: pyaoa.msd_ls and NumPy, passes alternated")
    pos, az, el = data
    calls = [lambda: pyaoa.msd_ls(pos, az, el, on_error="nan").position,
             lambda: numpy_msd_ls(pos, az, el)]
    load = loadavg()
    best, med, reps, _ = alternated(calls, cfg)
    n = az.shape[0]
    return dict(m=m, batch=n, pyaoa_ns=best[0] / n * 1e9,
                numpy_ns=best[1] / n * 1e9, ratio=best[1] / best[0],
                median_ratio=med[1] / med[0], reps=reps,
                load=f"{load[0] if load else 'unknown'} -> "
                f"{loadavg()[0] if load else 'unknown'}")


def _measure_m(m: int, cfg: Config, exe: Optional[Path], tmp: Path,
               have_scipy: bool, res: Results, log: Callable) -> None:
    nbig = cfg.big[m]
    log(f"M={m}: scenario of {nbig} cases")
    sc, data, data32, res.crb[m] = _inputs(m, nbig)
    on_error, notes = check_statuses(data, data32)
    res.notes += [f"M={m}: {s}" for s in notes]
    outputs: dict = {}
    for meth in pyaoa_methods(on_error):
        log(f"M={m}: {meth.label} {meth.dtype}")
        d = data32 if meth.dtype == "float32" else data
        res.records += measure_batch_method(meth, d, nbig, m, cfg, outputs)
    if exe is not None:
        log(f"M={m}: C core (bench_core)")
        _measure_core(exe, tmp, data, m, nbig, cfg, outputs, res)
    for meth in other_methods(on_error, have_scipy):
        log(f"M={m}: {meth.label} {meth.dtype}")
        d = data32 if meth.dtype == "float32" else data
        how = measure_loop_method if meth.case_fn else measure_batch_method
        res.records += how(meth, d, nbig, m, cfg, outputs)
    _accuracy(res, m, nbig, outputs, sc.source)
    if m == cfg.headline_m:
        res.workers += measure_workers(data, m, cfg, log)
        res.paired = _paired_numpy(data, m, cfg, log)
        from .simd import measure_simd, simd_note
        res.simd = measure_simd(data, data32, m, cfg, log)
        res.notes += [simd_note(r) for r in res.simd]
        res.fpunits = _fpunits(cfg, res.simd, log)
    note = _scipy_note(outputs, m)
    if note:
        res.notes.append(note)


def _fpunits(cfg: Config, simd_rows, log: Callable) -> dict:
    """The FP units' limit of the SIMD rows (fpunits.py; full runs only:
    callgrind takes ~20 s)."""
    if cfg.quick:
        return {"skipped": "quick run"}
    from . import fpunits

    try:
        fp = fpunits.profile_all(log=log)
    except (OSError, RuntimeError, subprocess.SubprocessError) as e:
        return {"skipped": f"profiling failed: {e}"}
    fp["joined"] = fpunits.join(fp, simd_rows)
    return fp


def _have_scipy() -> bool:
    try:
        import scipy.optimize  # noqa: F401
    except ImportError:
        return False
    return True


def run_benchmark(cfg: Config, src: Optional[str] = None,
                  core_bench: Optional[str] = None, use_c: bool = True,
                  command: str = "python -m pyaoa bench",
                  verbose: bool = True) -> Results:
    """Run every measurement; returns :class:`Results`.  ``core_bench``, if
    given, must be an executable (ValueError otherwise, before any work)."""
    import pyaoa

    def log(msg: str) -> None:
        if verbose:
            print(f"[bench] {msg}", file=sys.stderr, flush=True)

    t_start = time.perf_counter()
    have_scipy = _have_scipy()
    tmp = Path(tempfile.mkdtemp(prefix="pyaoa-bench-"))
    try:
        exe, c_note, cc = core.prepare(src, core_bench, use_c, tmp,
                                       int(pyaoa.MAX_UAVS), log)
        res = Results(env=environment(cc), config=asdict(cfg),
                      command=command,
                      date=_dt.datetime.now(_dt.timezone.utc)
                      .strftime("%Y-%m-%d %H:%M UTC"))
        res.env["loadavg_start"] = loadavg()
        res.notes.append(c_note)
        if not have_scipy:
            res.notes.append("SciPy least_squares: skipped (SciPy not "
                             "installed)")
        for m in cfg.ms:
            _measure_m(m, cfg, exe, tmp, have_scipy, res, log)
        from .engine_scaling import measure_engine
        res.engine = measure_engine(cfg, log)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    res.env["loadavg_end"] = loadavg()
    analyse(res, cfg, exe is not None, have_scipy)
    res.seconds = time.perf_counter() - t_start
    return res
