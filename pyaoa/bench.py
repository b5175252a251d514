"""Speed benchmark of pyaoa against what a user would write instead.

``python -m pyaoa bench [--quick] [--json FILE] [--markdown FILE]`` (see
:mod:`pyaoa.cli_bench`) runs everything below in ONE process, on the SAME
inputs (the paper's Section V geometry, :func:`pyaoa.scenario.paper_scenario`,
sigma^2 = -20 dB, one fixed seed per UAV count M), and reports solves per
second with the ratio to pyaoa measured in the same run:

* ``pyaoa.msd_ls``, ``pyaoa.cis`` (K = 3), ``pyaoa.msd_wls`` (P = 1), float32
  and float64 (batch calls, the C core under the Cython wrapper);
* the C core called directly by ``bench/bench_core.c`` (no Python), built
  with the system C compiler when the C sources are at hand (a source
  checkout: ``--src DIR``, ``$AOA3D_SOURCE_DIR``, or the current directory
  or one of its parents), or a prebuilt binary (``--core-bench PATH``, e.g.
  the meson target ``bench/bench_core``); skipped with a note otherwise
  (the installed package ships no C sources);
* ``pyaoa.reference`` (the bit-exact NumPy reference) on the same batch;
* what a user would write instead: a vectorised NumPy MSD-LS (plane rows
  from np.sin/np.cos, A^T A and A^T b by np.einsum, np.linalg.solve over
  the batch), and a per-case ``np.linalg.lstsq`` loop;
* the Gauss-Newton MLE (:func:`pyaoa.baselines.mle`, vectorised) and
  ``scipy.optimize.least_squares`` on the angle residuals, per case
  (skipped with a note without SciPy).

Batch sizes 1, 100 and 100,000 (10,000 at M = 256), M = 4, 8, 20, 64, 256.

How the figures are taken
-------------------------
* Best of several timed passes (``time.perf_counter``); a pass lasts at
  least ~10 ms (many calls for small batches) and passes are repeated until
  ``min_time`` seconds (0.25 s; 1 s for the big batch of pyaoa, 1.5 s for
  that of the C core, whose figures the targets use) or ``max_reps``
  passes (at least 3; 2 when one pass takes over a second).  A warm-up
  call precedes the timing.  Best-of filters out most of the time stolen
  by other processes; on a loaded machine, compare rows of one run only.
* Small batches rotate through the input: each call gets the next 1 or 100
  cases, never the same case twice in a row, so that neither the caches nor
  the branch predictor flatter the figure (``bench_core`` does the same).
  Batch 1 passes one unbatched case, ``positions`` of shape (M, 3).
* Per-case loops (lstsq, least_squares) are timed on the first few cases
  and the time per solve is extrapolated: it does not depend on the batch,
  so the one figure is shown in every batch column, marked.  Slow
  vectorised methods (reference, NumPy, MLE) whose full big batch would
  take more than ``budget`` seconds per pass are timed on the first part of
  it; the table says on how many cases.
* Accuracy: the MSE ``mean ||u - u_0||^2`` of each method on the cases it
  was timed on (big batch), its ratio to the MLE's MSE on the same cases,
  and the mean trace of the CRB.  ``same bits``: the outputs equal pyaoa's
  bit for bit (C core: the 64-bit sum of the output bit patterns, computed
  by both sides; reference: array comparison).
"""

from __future__ import annotations

import datetime as _dt
import json
import math
import os
import platform
import shutil
import subprocess
import sys
import tempfile
import time
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Callable, Dict, List, Optional, Tuple

import numpy as np

__all__ = ["Config", "default_config", "quick_config", "run_benchmark",
           "render_markdown", "find_source", "build_core_bench",
           "numpy_msd_ls", "lstsq_msd_ls", "scipy_mle", "linear_fit"]

SIGMA2_DB = -20.0
K_CIS = 3
P_WLS = 1
SEED = 20240611
PASS_TARGET = 0.01      # seconds: a pass of small calls lasts at least this
SLOW_PASS = 1.0         # seconds: passes slower than this: best of 2

#: compiler flags of the C benchmark: those of the meson release build that
#: makes the wheel (buildtype=release is -O3) plus the core's fp flags.
C_FLAGS = ["-O3", "-ffp-contract=off", "-fno-math-errno", "-std=c99"]
C_SOURCES = ["csrc/aoa_f32.c", "csrc/aoa_f64.c", "csrc/sincos.c",
             "csrc/status.c", "bench/bench_core.c"]


# ----------------------------------------------------------------------
# configuration

@dataclass
class Config:
    ms: Tuple[int, ...]
    big: Dict[int, int]            # M -> largest batch
    small: Tuple[int, ...] = (1, 100)
    min_time: float = 0.25         # s of timed passes per measurement
    big_min_time: float = 1.0      # the same, big batch of pyaoa / C core
    max_reps: int = 15
    budget: float = 1.5            # s per pass for slow vectorised methods
    headline_m: int = 20           # M whose slow methods get headline_budget
    headline_budget: float = 8.0
    loop_time: float = 0.4         # s per pass for per-case loops
    loop_min_cases: int = 10
    c_min_time: float = 0.2
    quick: bool = False


def default_config() -> Config:
    ms = (4, 8, 20, 64, 256)
    return Config(ms=ms, big={m: (100_000 if m <= 64 else 10_000) for m in ms})


def quick_config() -> Config:
    ms = (4, 20, 64)
    return Config(ms=ms, big={m: 1000 for m in ms}, min_time=0.01,
                  big_min_time=0.01, max_reps=3, budget=0.05, headline_budget=0.05,
                  loop_time=0.01, loop_min_cases=3, c_min_time=0.005,
                  quick=True)


# ----------------------------------------------------------------------
# what a user would write instead

def numpy_msd_ls(positions, azimuth, elevation):
    """MSD-LS in plain vectorised NumPy: the 2M unit-normal plane rows
    (azimuth plane (sin az, -cos az, 0), elevation plane (sin el cos az,
    sin el sin az, -cos el)), b = a . p, the normal equations by np.einsum
    and one np.linalg.solve over the batch.  Any leading batch shape."""
    pos = np.asarray(positions, dtype=np.float64)
    az = np.asarray(azimuth, dtype=np.float64)
    el = np.asarray(elevation, dtype=np.float64)
    sa, ca, se, ce = np.sin(az), np.cos(az), np.sin(el), np.cos(el)
    a_az = np.stack([sa, -ca, np.zeros_like(sa)], axis=-1)     # (..., M, 3)
    a_el = np.stack([se * ca, se * sa, -ce], axis=-1)
    a = np.concatenate([a_az, a_el], axis=-2)                  # (..., 2M, 3)
    p2 = np.concatenate([pos, pos], axis=-2)
    b = np.einsum("...ki,...ki->...k", a, p2)
    ata = np.einsum("...ki,...kj->...ij", a, a)
    atb = np.einsum("...ki,...k->...i", a, b)
    return np.linalg.solve(ata, atb[..., None])[..., 0]


def lstsq_msd_ls(pos, az, el):
    """MSD-LS of ONE case by np.linalg.lstsq (what a per-case loop does)."""
    sa, ca, se, ce = np.sin(az), np.cos(az), np.sin(el), np.cos(el)
    m = az.shape[0]
    a = np.empty((2 * m, 3))
    a[:m, 0], a[:m, 1], a[:m, 2] = sa, -ca, 0.0
    a[m:, 0], a[m:, 1], a[m:, 2] = se * ca, se * sa, -ce
    b = np.einsum("ki,ki->k", a, np.concatenate([pos, pos]))
    return np.linalg.lstsq(a, b, rcond=None)[0]


def _angle_residuals(u, pos, az, el):
    d = pos - u
    th = np.arctan2(d[:, 1], d[:, 0])
    ph = np.arctan2(d[:, 2], np.hypot(d[:, 0], d[:, 1]))
    r_az = (az - th + np.pi) % (2.0 * np.pi) - np.pi
    return np.concatenate([r_az, el - ph])


def scipy_mle(pos, az, el, _ls=None):
    """MLE of ONE case by scipy.optimize.least_squares on the 2M angle
    residuals (azimuth wrapped), started at the UAV centroid, SciPy's
    defaults (method 'trf', 2-point Jacobian, tolerances 1e-8)."""
    if _ls is None:
        from scipy.optimize import least_squares as _ls
    return _ls(_angle_residuals, pos.mean(axis=0), args=(pos, az, el)).x


# ----------------------------------------------------------------------
# environment

def _cpu_model() -> str:
    try:
        with open("/proc/cpuinfo", encoding="utf-8", errors="replace") as f:
            for line in f:
                if line.lower().startswith(("model name", "hardware", "cpu model")):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or platform.machine() or "unknown"


def _loadavg() -> Optional[Tuple[float, float, float]]:
    try:
        return tuple(round(x, 2) for x in os.getloadavg())
    except (OSError, AttributeError):
        return None


def environment(cc: Optional[str] = None) -> dict:
    import pyaoa

    try:
        import scipy
        scipy_v = scipy.__version__
    except ImportError:
        scipy_v = None
    try:
        ncpu = len(os.sched_getaffinity(0))
    except (AttributeError, OSError):
        ncpu = os.cpu_count()
    env = {
        "cpu": _cpu_model(),
        "cores": os.cpu_count(),
        "cores_usable": ncpu,
        "machine": platform.machine(),
        "os": platform.platform(),
        "python": platform.python_version(),
        "numpy": np.__version__,
        "scipy": scipy_v,
        "pyaoa": getattr(pyaoa, "__version__", "unknown"),
        "max_uavs": int(pyaoa.MAX_UAVS),
    }
    if cc:
        try:
            out = subprocess.run([cc, "--version"], capture_output=True,
                                 text=True, timeout=30).stdout
            env["cc"] = out.splitlines()[0].strip() if out else cc
        except (OSError, subprocess.SubprocessError):
            env["cc"] = cc
    return env


# ----------------------------------------------------------------------
# the C benchmark

def find_source(explicit: Optional[str] = None) -> Optional[Path]:
    """The root of a source checkout with the C sources and bench_core.c:
    ``explicit``, ``$AOA3D_SOURCE_DIR``, this file's grandparent (the
    package run from a checkout), or the current directory or a parent."""
    def ok(p: Path) -> bool:
        return all((p / s).is_file() for s in C_SOURCES + ["include/aoa3d.h"])

    if explicit:
        p = Path(explicit).resolve()
        return p if ok(p) else None
    cands = []
    if os.environ.get("AOA3D_SOURCE_DIR"):
        cands.append(Path(os.environ["AOA3D_SOURCE_DIR"]))
    cands.append(Path(__file__).resolve().parents[1])
    cwd = Path.cwd().resolve()
    cands += [cwd, *cwd.parents]
    for p in cands:
        if ok(p.resolve()):
            return p.resolve()
    return None


def build_core_bench(src: Path, outdir: Path, max_uavs: int,
                     cc: Optional[str] = None) -> Tuple[Optional[Path], str]:
    """Compile bench_core with the system C compiler; (path, command) or
    (None, reason)."""
    cc = cc or os.environ.get("CC") or "cc"
    if shutil.which(cc) is None:
        return None, f"no C compiler ({cc!r} not found)"
    exe = outdir / "bench_core"
    cmd = [cc, *C_FLAGS, f"-DAOA_MAX_UAVS={max_uavs}",
           f"-I{src / 'include'}", *[str(src / s) for s in C_SOURCES],
           "-lm", "-o", str(exe)]
    try:
        r = subprocess.run(cmd, capture_output=True, text=True, timeout=300)
    except (OSError, subprocess.SubprocessError) as e:
        return None, f"compiling bench_core failed: {e}"
    if r.returncode != 0:
        msg = " ".join((r.stderr or r.stdout).split())[:300]
        return None, f"compiling bench_core failed: {msg}"
    shown = [cc, *C_FLAGS, f"-DAOA_MAX_UAVS={max_uavs}", "-Iinclude",
             *C_SOURCES, "-lm"]
    return exe, " ".join(shown)


def _write_input(path: Path, pos, az, el) -> None:
    n, m = az.shape
    with open(path, "wb") as f:
        f.write(b"AOABENCH")
        np.array([n, m], dtype=np.uint64).tofile(f)
        np.ascontiguousarray(pos, dtype=np.float64).tofile(f)
        np.ascontiguousarray(az, dtype=np.float64).tofile(f)
        np.ascontiguousarray(el, dtype=np.float64).tofile(f)


def _run_core_bench(exe: Path, infile: Path, batches, min_time: float,
                    max_reps: int):
    cmd = [str(exe), "--batch", ",".join(str(b) for b in batches),
           "--iterations", str(K_CIS), "--passes", str(P_WLS),
           "--min-time", repr(min_time), "--max-reps", str(max_reps),
           str(infile)]
    r = subprocess.run(cmd, capture_output=True, text=True, timeout=3600)
    if r.returncode != 0:
        raise RuntimeError(f"bench_core failed ({r.returncode}): "
                           + " ".join(r.stderr.split())[:300])
    out = []
    for line in r.stdout.splitlines():
        f = line.split()
        if f and f[0] == "result":
            out.append(dict(method=f[1], dtype=f[2], m=int(f[3]),
                            batch=int(f[4]), reps=int(f[5]),
                            best_ns=float(f[6]), median_ns=float(f[7]),
                            checksum=int(f[8], 16), nfail=int(f[9]),
                            cpu_ns=float(f[10]) if len(f) > 10 else None))
    return out


def bit_checksum(position) -> int:
    """Wrapping 64-bit sum of the bit patterns of an (n, 3) float array (the
    CHECKSUM of bench_core)."""
    a = np.ascontiguousarray(position)
    bits = a.view(np.uint32 if a.dtype == np.float32 else np.uint64)
    return int(bits.astype(np.uint64).sum(dtype=np.uint64))


# ----------------------------------------------------------------------
# timing

def _best_of(run_pass: Callable[[], object], solves: int, cfg: Config,
             warmup: bool = True, min_time: Optional[float] = None):
    """(best s/solve, median s/solve, passes, best CPU s/solve).  The CPU
    time (time.process_time) excludes what other processes took: wall >>
    CPU flags a measurement disturbed by a loaded machine."""
    min_time = cfg.min_time if min_time is None else min_time
    if warmup:
        run_pass()
    times: List[float] = []
    cpu = float("inf")
    total = 0.0
    while True:
        c0 = time.process_time()
        t0 = time.perf_counter()
        run_pass()
        t = time.perf_counter() - t0
        cpu = min(cpu, time.process_time() - c0)
        times.append(t)
        total += t
        if len(times) >= cfg.max_reps:
            break
        need = 2 if times[0] > SLOW_PASS else 3
        if cfg.quick:
            need = 1 if times[0] > 0.05 else 2
        if len(times) >= need and total >= min_time:
            break
    times.sort()
    return (times[0] / solves, times[len(times) // 2] / solves, len(times),
            cpu / solves)


def _small_batch_pass(fn, data, n: int, nbig: int):
    """A pass function for batch size n: calls of fn, each on the next n
    cases; calibrated to last about PASS_TARGET.  Returns (pass, solves)."""
    pos, az, el = data
    nviews = max(1, min(nbig // n, 4096))
    if n == 1:
        views = [(pos[i], az[i], el[i]) for i in range(nviews)]
    else:
        views = [(pos[i * n:(i + 1) * n], az[i * n:(i + 1) * n],
                  el[i * n:(i + 1) * n]) for i in range(nviews)]
    fn(*views[0])  # warm-up
    t0 = time.perf_counter()
    fn(*views[1 % nviews])
    once = max(time.perf_counter() - t0, 1e-7)
    calls = max(1, int(math.ceil(PASS_TARGET / once)))
    state = {"i": 0}

    def run():
        i = state["i"]
        for _ in range(calls):
            fn(*views[i])
            i += 1
            if i == nviews:
                i = 0
        state["i"] = i

    return run, calls * n


# ----------------------------------------------------------------------
# methods

@dataclass
class Method:
    key: str
    label: str
    dtype: str                    # "float32" / "float64"
    twin: str                     # key of the pyaoa row it is compared with
    group: str                    # pyaoa / core / reference / numpy / mle
    batch_fn: Optional[Callable] = None   # (pos, az, el) -> (n, 3)
    case_fn: Optional[Callable] = None    # one case -> (3,)
    slow: bool = False            # may be timed on part of the big batch


def _pyaoa_methods(on_error: Dict[str, str]) -> List[Method]:
    import pyaoa

    out = []
    for dt in ("float32", "float64"):
        sfx = "f32" if dt == "float32" else "f64"
        oe = on_error
        out += [
            Method(f"pyaoa.msd_ls.{sfx}", "pyaoa.msd_ls", dt,
                   f"pyaoa.msd_ls.{sfx}", "pyaoa",
                   batch_fn=lambda p, a, e, k=f"msd_ls.{sfx}": pyaoa.msd_ls(
                       p, a, e, on_error=oe.get(k, "raise")).position),
            Method(f"pyaoa.cis.{sfx}", f"pyaoa.cis K={K_CIS}", dt,
                   f"pyaoa.cis.{sfx}", "pyaoa",
                   batch_fn=lambda p, a, e, k=f"cis.{sfx}": pyaoa.cis(
                       p, a, e, K_CIS, on_error=oe.get(k, "raise")).position),
            Method(f"pyaoa.msd_wls.{sfx}", f"pyaoa.msd_wls P={P_WLS}", dt,
                   f"pyaoa.msd_wls.{sfx}", "pyaoa",
                   batch_fn=lambda p, a, e, k=f"msd_wls.{sfx}": pyaoa.msd_wls(
                       p, a, e, P_WLS, on_error=oe.get(k, "raise")).position),
        ]
    return out


def _other_methods(on_error: Dict[str, str], have_scipy: bool) -> List[Method]:
    from . import reference

    out = []
    for dt in ("float32", "float64"):
        sfx = "f32" if dt == "float32" else "f64"
        oe = on_error
        out += [
            Method(f"reference.msd_ls.{sfx}", "reference.msd_ls", dt,
                   f"pyaoa.msd_ls.{sfx}", "reference", slow=True,
                   batch_fn=lambda p, a, e, k=f"msd_ls.{sfx}": reference.msd_ls(
                       p, a, e, on_error=oe.get(k, "raise")).position),
            Method(f"reference.cis.{sfx}", f"reference.cis K={K_CIS}", dt,
                   f"pyaoa.cis.{sfx}", "reference", slow=True,
                   batch_fn=lambda p, a, e, k=f"cis.{sfx}": reference.cis(
                       p, a, e, K_CIS, on_error=oe.get(k, "raise")).position),
            Method(f"reference.msd_wls.{sfx}", f"reference.msd_wls P={P_WLS}",
                   dt, f"pyaoa.msd_wls.{sfx}", "reference", slow=True,
                   batch_fn=lambda p, a, e, k=f"msd_wls.{sfx}": reference.msd_wls(
                       p, a, e, P_WLS, on_error=oe.get(k, "raise")).position),
        ]
    out += [
        Method("numpy.msd_ls", "NumPy einsum+solve MSD-LS", "float64",
               "pyaoa.msd_ls.f64", "numpy", batch_fn=numpy_msd_ls, slow=True),
        Method("numpy.lstsq", "NumPy lstsq loop MSD-LS", "float64",
               "pyaoa.msd_ls.f64", "numpy", case_fn=lstsq_msd_ls),
        Method("mle.gn", "baselines.mle (Gauss-Newton)", "float64",
               "pyaoa.msd_ls.f64", "mle", slow=True,
               batch_fn=lambda p, a, e: _mle(p, a, e)),
    ]
    if have_scipy:
        from scipy.optimize import least_squares

        out.append(Method("scipy.least_squares", "SciPy least_squares loop",
                          "float64", "pyaoa.msd_ls.f64", "mle",
                          case_fn=lambda p, a, e: scipy_mle(p, a, e,
                                                            least_squares)))
    return out


def _mle(p, a, e):
    from .baselines import mle

    return mle(p, a, e).position


_CORE_KEYS = {"msd_ls": "msd_ls", "cis": "cis", "msd_wls": "msd_wls"}


# ----------------------------------------------------------------------
# records

@dataclass
class Record:
    m: int
    key: str
    label: str
    group: str
    dtype: str
    twin: str
    batch: int
    timed_cases: int              # cases per call timed (or loop length)
    best_ns: float                # per solve
    median_ns: float
    reps: int
    extrapolated: bool = False    # per-case loop or partial big batch
    mse: Optional[float] = None
    mse_vs_mle: Optional[float] = None
    same_bits: Optional[bool] = None
    nfail: int = 0
    note: str = ""
    cpu_ns: Optional[float] = None  # best pass in process CPU time

    @property
    def contended(self) -> bool:
        """Wall time > 1.1 x CPU time: other processes took the CPU."""
        return self.cpu_ns is not None and self.best_ns > 1.1 * self.cpu_ns

    @property
    def rate(self) -> float:
        return 1e9 / self.best_ns if self.best_ns > 0 else float("inf")


@dataclass
class Results:
    env: dict
    config: dict
    command: str
    date: str
    records: List[Record] = field(default_factory=list)
    crb: Dict[int, float] = field(default_factory=dict)
    notes: List[str] = field(default_factory=list)
    scaling: List[dict] = field(default_factory=list)
    targets: List[dict] = field(default_factory=list)
    seconds: float = 0.0

    def find(self, m, key, batch) -> Optional[Record]:
        for r in self.records:
            if r.m == m and r.key == key and r.batch == batch:
                return r
        return None

    def to_json(self) -> dict:
        d = asdict(self)
        d["records"] = [dict(asdict(r), solves_per_s=r.rate,
                             contended=r.contended) for r in self.records]
        return d


def _log(msg: str, verbose: bool) -> None:
    if verbose:
        print(f"[bench] {msg}", file=sys.stderr, flush=True)


def _mse(u, src) -> Tuple[float, int]:
    err = np.sum((np.asarray(u, dtype=np.float64) - src) ** 2, axis=-1)
    ok = np.isfinite(err)
    return (float(np.mean(err[ok])) if ok.any() else float("nan"),
            int((~ok).sum()))


# ----------------------------------------------------------------------
# the run

def _measure_batch_method(meth: Method, data, nbig: int, m: int,
                          cfg: Config, outputs: dict) -> List[Record]:
    """Small batches and the big batch of a vectorised method."""
    recs = []
    for n in cfg.small:
        run, solves = _small_batch_pass(meth.batch_fn, data, n, nbig)
        best, med, reps, cpu = _best_of(run, solves, cfg, warmup=False)
        recs.append(Record(m, meth.key, meth.label, meth.group, meth.dtype,
                           meth.twin, n, n, best * 1e9, med * 1e9, reps,
                           cpu_ns=cpu * 1e9))
    pos, az, el = data
    budget = cfg.headline_budget if m == cfg.headline_m else cfg.budget
    n_eff = nbig
    if meth.slow:
        probe = min(nbig, 1000)
        t0 = time.perf_counter()
        meth.batch_fn(pos[:probe], az[:probe], el[:probe])
        per = (time.perf_counter() - t0) / probe
        if per * nbig > budget:
            n_eff = int(min(nbig, max(probe, budget / per)))
    box = {}

    def run_big():
        box["u"] = meth.batch_fn(pos[:n_eff], az[:n_eff], el[:n_eff])

    best, med, reps, cpu = _best_of(
        run_big, n_eff, cfg, warmup=not meth.slow,
        min_time=cfg.min_time if meth.slow else cfg.big_min_time)
    outputs[meth.key] = box["u"]
    recs.append(Record(m, meth.key, meth.label, meth.group, meth.dtype,
                       meth.twin, nbig, n_eff, best * 1e9, med * 1e9, reps,
                       extrapolated=n_eff < nbig, cpu_ns=cpu * 1e9))
    return recs


def _measure_loop_method(meth: Method, data, nbig: int, m: int, cfg: Config,
                         outputs: dict) -> List[Record]:
    pos, az, el = data
    t0 = time.perf_counter()
    meth.case_fn(pos[0], az[0], el[0])
    meth.case_fn(pos[1 % nbig], az[1 % nbig], el[1 % nbig])
    per = max((time.perf_counter() - t0) / 2, 1e-7)
    n_loop = int(min(nbig, max(cfg.loop_min_cases, cfg.loop_time / per)))
    box = {}

    def run():
        box["u"] = np.array([meth.case_fn(pos[i], az[i], el[i])
                             for i in range(n_loop)])

    best, med, reps, cpu = _best_of(run, n_loop, cfg, warmup=False)
    outputs[meth.key] = box["u"]
    recs = []
    for n in tuple(cfg.small) + (nbig,):
        recs.append(Record(m, meth.key, meth.label, meth.group, meth.dtype,
                           meth.twin, n, n_loop, best * 1e9, med * 1e9, reps,
                           extrapolated=n > n_loop, cpu_ns=cpu * 1e9,
                           note=f"per-case loop over {n_loop} cases"))
    return recs


def _check_statuses(data, data32) -> Tuple[Dict[str, str], List[str]]:
    """Which estimators fail on some case: run those with on_error='nan'."""
    import pyaoa

    on_error, notes = {}, []
    for dt, (p, a, e) in (("f32", data32), ("f64", data)):
        for name, call in (("msd_ls", lambda: pyaoa.msd_ls(p, a, e, on_error="nan")),
                           ("cis", lambda: pyaoa.cis(p, a, e, K_CIS, on_error="nan")),
                           ("msd_wls", lambda: pyaoa.msd_wls(p, a, e, P_WLS,
                                                             on_error="nan"))):
            bad = int(np.count_nonzero(call().status))
            if bad:
                on_error[f"{name}.{dt}"] = "nan"
                notes.append(f"{name} {dt}: {bad} case(s) fail (status != 0); "
                             "timed with on_error='nan'")
    return on_error, notes


def run_benchmark(cfg: Config, src: Optional[str] = None,
                  core_bench: Optional[str] = None, use_c: bool = True,
                  command: str = "python -m pyaoa bench",
                  verbose: bool = True) -> Results:
    """Run every measurement; returns :class:`Results`."""
    import pyaoa
    from .crlb import crlb_trace
    from .scenario import paper_scenario

    t_start = time.perf_counter()
    try:
        import scipy.optimize  # noqa: F401
        have_scipy = True
    except ImportError:
        have_scipy = False

    tmp = Path(tempfile.mkdtemp(prefix="pyaoa-bench-"))
    exe, c_note, cc = None, "", None
    if use_c:
        if core_bench:
            p = Path(core_bench)
            if p.is_file() and os.access(p, os.X_OK):
                exe, c_note = p, f"C core: prebuilt {p}"
            else:
                c_note = f"C core: skipped ({core_bench} is not an executable)"
        else:
            root = find_source(src)
            if root is None:
                c_note = ("C core: skipped (no source checkout found: the "
                          "installed package has no C sources; give --src "
                          "DIR or --core-bench PATH)")
            else:
                cc = os.environ.get("CC") or "cc"
                _log(f"compiling bench_core from {root}", verbose)
                exe, how = build_core_bench(root, tmp, int(pyaoa.MAX_UAVS), cc)
                c_note = (f"C core: bench/bench_core.c built from {root} with "
                          f"`{how}`" if exe else f"C core: skipped ({how})")
    else:
        c_note = "C core: skipped (--no-c)"

    res = Results(env=environment(cc), config=asdict(cfg), command=command,
                  date=_dt.datetime.now(_dt.timezone.utc)
                  .strftime("%Y-%m-%d %H:%M UTC"))
    res.env["loadavg_start"] = _loadavg()
    res.notes.append(c_note)
    if not have_scipy:
        res.notes.append("SciPy least_squares: skipped (SciPy not installed)")

    try:
        for m in cfg.ms:
            nbig = cfg.big[m]
            _log(f"M={m}: scenario of {nbig} cases", verbose)
            sc = paper_scenario(nbig, m=m, sigma2_db=SIGMA2_DB, rng=SEED + m)
            data = (np.ascontiguousarray(sc.positions),
                    np.ascontiguousarray(sc.azimuth),
                    np.ascontiguousarray(sc.elevation))
            data32 = tuple(x.astype(np.float32) for x in data)
            src_pos = sc.source
            res.crb[m] = float(np.mean(crlb_trace(sc.positions, sc.source,
                                                  sc.sigma_az, sc.sigma_el)))
            on_error, notes = _check_statuses(data, data32)
            res.notes += [f"M={m}: {s}" for s in notes]
            outputs: dict = {}

            for meth in _pyaoa_methods(on_error):
                _log(f"M={m}: {meth.label} {meth.dtype}", verbose)
                d = data32 if meth.dtype == "float32" else data
                res.records += _measure_batch_method(meth, d, nbig, m, cfg,
                                                     outputs)

            if exe is not None:
                _log(f"M={m}: C core (bench_core)", verbose)
                infile = tmp / f"input_m{m}.bin"
                _write_input(infile, *data)
                try:
                    core = _run_core_bench(exe, infile, cfg.small,
                                           cfg.c_min_time, 25)
                    core += _run_core_bench(exe, infile, (nbig,),
                                            1.5 * cfg.big_min_time, 25)
                except (RuntimeError, OSError, subprocess.SubprocessError) as e:
                    res.notes.append(f"M={m}: C core failed: {e}")
                    core = []
                finally:
                    infile.unlink(missing_ok=True)
                for c in core:
                    sfx = c["dtype"]
                    dt = "float32" if sfx == "f32" else "float64"
                    twin = f"pyaoa.{c['method']}.{sfx}"
                    label = {"msd_ls": "C core aoa_msd_ls",
                             "cis": f"C core aoa_cis K={K_CIS}",
                             "msd_wls": f"C core aoa_msd_wls P={P_WLS}"}[c["method"]]
                    u = outputs[twin][:c["batch"]]
                    res.records.append(Record(
                        m, f"core.{c['method']}.{sfx}", label, "core", dt,
                        twin, c["batch"], c["batch"], c["best_ns"],
                        c["median_ns"], c["reps"],
                        same_bits=bit_checksum(u) == c["checksum"],
                        nfail=c["nfail"], cpu_ns=c["cpu_ns"]))

            for meth in _other_methods(on_error, have_scipy):
                _log(f"M={m}: {meth.label} {meth.dtype}", verbose)
                d = data32 if meth.dtype == "float32" else data
                if meth.case_fn is not None:
                    res.records += _measure_loop_method(meth, d, nbig, m, cfg,
                                                        outputs)
                else:
                    res.records += _measure_batch_method(meth, d, nbig, m,
                                                         cfg, outputs)

            # accuracy on the big batch
            u_mle = outputs.get("mle.gn")
            for r in res.records:
                if r.m != m or r.batch != nbig or r.key not in outputs:
                    continue
                u = outputs[r.key]
                n = len(u)
                r.mse, r.nfail = _mse(u, src_pos[:n])
                if u_mle is not None:
                    k = min(n, len(u_mle))
                    r.mse_vs_mle = (_mse(u[:k], src_pos[:k])[0]
                                    / _mse(u_mle[:k], src_pos[:k])[0])
                if r.group == "reference":
                    tw = outputs[r.twin][:n]
                    r.same_bits = bool(np.array_equal(
                        np.ascontiguousarray(u).view(np.uint8),
                        np.ascontiguousarray(tw).view(np.uint8)))
            if "scipy.least_squares" in outputs and u_mle is not None:
                us = outputs["scipy.least_squares"]
                dev = np.linalg.norm(us - u_mle[:len(us)], axis=-1)
                far = int(np.count_nonzero(dev > 1e-3))
                res.notes.append(
                    f"M={m}: SciPy least_squares vs baselines.mle on the same "
                    f"{len(us)} cases: distance between the two estimates "
                    f"median {np.median(dev):.1e}, largest {dev.max():.1e}; "
                    f"{far} case(s) above 1e-3 (cube side 50)")
            for r in res.records:  # the C core: same bits, same MSE
                if r.m == m and r.group == "core" and r.same_bits:
                    tw = res.find(m, r.twin, r.batch)
                    if tw is not None and r.batch == nbig:
                        r.mse, r.mse_vs_mle = tw.mse, tw.mse_vs_mle
            del outputs, data, data32, sc
    finally:
        shutil.rmtree(tmp, ignore_errors=True)

    res.env["loadavg_end"] = _loadavg()
    _analyse(res, cfg, exe is not None, have_scipy)
    res.seconds = time.perf_counter() - t_start
    return res


# ----------------------------------------------------------------------
# analysis: scaling and targets

def linear_fit(ms, t_ns) -> Tuple[float, float]:
    """Least-squares fit t = a + b M; returns (a, b) in ns."""
    b, a = np.polyfit(np.asarray(ms, float), np.asarray(t_ns, float), 1)
    return float(a), float(b)


def _analyse(res: Results, cfg: Config, have_c: bool, have_scipy: bool) -> None:
    ms = list(cfg.ms)
    m_lo = 20 if 20 in ms else ms[0]
    m_hi = 256 if 256 in ms else ms[-1]
    keys = ["pyaoa.msd_ls.f64", "pyaoa.cis.f64", "pyaoa.msd_ls.f32",
            "pyaoa.cis.f32"]
    if have_c:
        keys += ["core.msd_ls.f64", "core.cis.f64", "core.msd_ls.f32",
                 "core.cis.f32"]
    for key in keys:
        pts = [(m, res.find(m, key, cfg.big[m])) for m in ms]
        pts = [(m, r.best_ns) for m, r in pts if r is not None]
        if len(pts) < 2:
            continue
        a, b = linear_fit([p[0] for p in pts], [p[1] for p in pts])
        t = dict(pts)
        c_lo = (t[m_lo] - a) / m_lo if m_lo in t else float("nan")
        c_hi = (t[m_hi] - a) / m_hi if m_hi in t else float("nan")
        ratio = c_hi / c_lo if c_lo else float("nan")
        res.scaling.append(dict(key=key, a_ns=a, b_ns=b, t_ns=t,
                                m_lo=m_lo, m_hi=m_hi, per_uav_lo=c_lo,
                                per_uav_hi=c_hi, ratio=ratio,
                                met=bool(abs(ratio - 1.0) <= 0.2)))

    m0 = cfg.headline_m if cfg.headline_m in ms else ms[len(ms) // 2]
    nb = cfg.big[m0]

    def t(key, batch=nb):
        r = res.find(m0, key, batch)
        return None if r is None else r.best_ns

    def add(name, value, goal, met, detail=""):
        res.targets.append(dict(target=name, value=value, goal=goal,
                                met=met, detail=detail))

    p64 = t("pyaoa.msd_ls.f64")
    tn = t("numpy.msd_ls")
    if p64 and tn:
        add(f"MSD-LS f64, M={m0}, batch {nb:,}: speed-up over vectorised "
            "NumPy", f"{tn / p64:.1f}x", ">= 10x", tn / p64 >= 10)
    ts = t("scipy.least_squares")
    if p64 and ts:
        add(f"MSD-LS f64, M={m0}, batch {nb:,}: speed-up over SciPy "
            "least_squares per case", f"{ts / p64:,.0f}x", ">= 1,000x",
            ts / p64 >= 1000)
    elif not have_scipy:
        add("speed-up over SciPy least_squares", "n/a", ">= 1,000x", None,
            "SciPy not installed")
    tc = t("core.msd_ls.f64")
    if tc:
        tc1 = t("core.msd_ls.f64", 1)
        add(f"C core MSD-LS f64, M={m0}, batch {nb:,}: time per solve",
            f"{tc:.0f} ns", "< 500 ns", tc < 500,
            f"batch 1 (fresh case per call): {tc1:.0f} ns" if tc1 else "")
        p1 = t("pyaoa.msd_ls.f64", 1)
        if p1 and tc1:
            add(f"batch-of-1 overhead, MSD-LS f64, M={m0}: pyaoa call minus "
                "C call", f"{(p1 - tc1) / 1000:.2f} us", "<= 3 us",
                p1 - tc1 <= 3000,
                f"pyaoa {p1 / 1000:.2f} us, C {tc1 / 1000:.2f} us")
    else:
        add("C core MSD-LS < 500 ns; batch-of-1 overhead <= 3 us", "n/a",
            "", None, "C core not measured")
    for s in res.scaling:
        if s["key"] in ("pyaoa.msd_ls.f64", "pyaoa.cis.f64",
                        "core.msd_ls.f64", "core.cis.f64"):
            add(f"linear scaling, {s['key']}: per-UAV cost at M={s['m_hi']} "
                f"vs M={s['m_lo']}", f"{s['ratio']:.2f}", "within 20%",
                s["met"], f"b = {s['b_ns']:.1f} ns/UAV")


# ----------------------------------------------------------------------
# rendering

def _fmt_rate(r: float) -> str:
    if not math.isfinite(r):
        return "-"
    for div, suf in ((1e6, "M"), (1e3, "k")):
        if r >= div:
            return f"{r / div:.3g}{suf}"
    return f"{r:.3g}"


def _fmt_ratio(x: Optional[float]) -> str:
    if x is None or not math.isfinite(x):
        return "-"
    if x >= 1000:
        return f"{x:,.0f}"
    return f"{x:.3g}"


def _fmt_count(n: int) -> str:
    return f"{n:,}"


def _table(header: List[str], rows: List[List[str]], align: str) -> List[str]:
    w = [max(len(h), *(len(r[i]) for r in rows)) if rows else len(h)
         for i, h in enumerate(header)]

    def line(cells):
        out = []
        for i, c in enumerate(cells):
            out.append(c.ljust(w[i]) if align[i] == "l" else c.rjust(w[i]))
        return "| " + " | ".join(out) + " |"

    sep = "|" + "|".join(("-" * (w[i] + 1) + ":") if align[i] == "r"
                         else (":" + "-" * (w[i] + 1))
                         for i in range(len(header))) + "|"
    return [line(header), sep] + [line(r) for r in rows]


def render_markdown(res: Results) -> str:
    cfg = res.config
    e = res.env
    out = ["# pyaoa benchmark", ""]
    out.append(f"Command: `{res.command}`, {res.date}, "
               f"{res.seconds:.0f} s.")
    out.append("")
    out.append(f"Machine: {e['cpu']}, {e['cores']} cores "
               f"({e['cores_usable']} usable), {e['os']}; load average "
               f"{e.get('loadavg_start')} at start, {e.get('loadavg_end')} at "
               "end.  ")
    out.append(f"Python {e['python']}, NumPy {e['numpy']}, SciPy "
               f"{e['scipy'] or 'not installed'}, pyaoa {e['pyaoa']} "
               f"(AOA_MAX_UAVS {e['max_uavs']})"
               + (f", C compiler: {e['cc']}" if e.get("cc") else "") + ".")
    out.append("")
    out.append(f"Inputs: `paper_scenario` (UAVs uniform in a 50-unit cube "
               f"around the source), sigma^2 = {SIGMA2_DB:g} dB, the same "
               f"cases for every method; CIS K = {K_CIS}, MSD-WLS P = {P_WLS}. "
               "Best of several passes (`time.perf_counter`); small batches "
               "take the next cases of the input at every call.  "
               "`x pyaoa`: time per solve divided by that of the pyaoa row of "
               "the same estimator and dtype (rows that are not pyaoa "
               "estimators: pyaoa.msd_ls float64), in the same batch column; "
               "above 1 = slower than pyaoa.  `MSE`: mean ||u - u0||^2 over "
               "the cases timed in the big batch; `/MLE`: divided by the "
               "MLE's MSE on the same cases.  `bits`: outputs identical to "
               "pyaoa's.  † per-case loop timed on the cases given in "
               "`timed`, per-solve time extrapolated (shown in every batch "
               "column); ‡ timed on the first `timed` cases of the big batch; § wall "
               "time of the best pass more than 1.1 x its CPU time: other "
               "processes took the CPU, the figure is pessimistic (CPU times "
               "in the JSON output).")
    out.append("")
    for m in cfg["ms"]:
        nbig = cfg["big"][str(m)] if str(m) in cfg["big"] else cfg["big"][m]
        recs = [r for r in res.records if r.m == m]
        keys = []
        for r in recs:
            if r.key not in keys:
                keys.append(r.key)
        out.append(f"## M = {m}")
        out.append("")
        batches = list(cfg["small"]) + [nbig]
        hdr = ["method", "dtype"]
        for b in batches:
            hdr += [f"b={_fmt_count(b)} solves/s", "x pyaoa"]
        hdr += ["timed", "MSE", "/MLE", "bits"]
        rows = []
        for k in keys:
            row = None
            for b in batches:
                r = next((x for x in recs if x.key == k and x.batch == b), None)
                if row is None:
                    if r is None:
                        continue
                    row = [r.label, r.dtype]
                if r is None:
                    row += ["-", "-"]
                    continue
                tw = next((x for x in recs if x.key == r.twin and x.batch == b),
                          None)
                mark = ""
                if r.note.startswith("per-case"):
                    mark = " †"
                elif r.extrapolated:
                    mark = " ‡"
                if r.contended:
                    mark += " §"
                row += [_fmt_rate(r.rate) + mark,
                        _fmt_ratio(r.best_ns / tw.best_ns) if tw else "-"]
            big = next((x for x in recs if x.key == k and x.batch == nbig), None)
            if big is None:
                continue
            row += [_fmt_count(big.timed_cases),
                    f"{big.mse:.4g}" if big.mse is not None else "-",
                    _fmt_ratio(big.mse_vs_mle),
                    {True: "yes", False: "NO", None: ""}[big.same_bits]]
            rows.append(row)
        out += _table(hdr, rows, "ll" + "rr" * len(batches) + "rrrl")
        out.append("")
        out.append(f"CRB: mean trace {res.crb.get(m, float('nan')):.4g} "
                   f"over the {nbig:,} cases.")
        out.append("")

    if res.scaling:
        out.append("## Scaling with M (big batch)")
        out.append("")
        ms = cfg["ms"]
        hdr = ["method"] + [f"M={m} ns" for m in ms] + [
            "a ns", "b ns/UAV", "per-UAV lo", "per-UAV hi", "hi/lo"]
        rows = []
        for s in res.scaling:
            tt = {int(k): v for k, v in s["t_ns"].items()}
            rows.append([s["key"]] + [f"{tt[m]:.0f}" if m in tt else "-"
                                      for m in ms]
                        + [f"{s['a_ns']:.0f}", f"{s['b_ns']:.1f}",
                           f"{s['per_uav_lo']:.1f}", f"{s['per_uav_hi']:.1f}",
                           f"{s['ratio']:.2f}"])
        out += _table(hdr, rows, "l" + "r" * (len(hdr) - 1))
        out.append("")
        s0 = res.scaling[0]
        out.append(f"Time per solve t(M) fitted as a + b M (least squares "
                   f"over M = {', '.join(map(str, ms))}); per-UAV cost at M "
                   f"= (t(M) - a) / M, lo = M {s0['m_lo']}, hi = M "
                   f"{s0['m_hi']}.  Big batch: "
                   + ", ".join(f"{cfg['big'].get(m, cfg['big'].get(str(m))):,}"
                               f" at M={m}" for m in ms) + ".")
        out.append("")

    if res.targets:
        out.append("## Targets")
        out.append("")
        rows = [[t["target"], t["value"], t["goal"],
                 {True: "met", False: "MISSED", None: "n/a"}[t["met"]],
                 t["detail"]] for t in res.targets]
        out += _table(["target", "measured", "goal", "", "detail"], rows,
                      "lrrll")
        out.append("")
    if res.notes:
        out.append("## Notes")
        out.append("")
        out += [f"- {n}" for n in res.notes]
        out.append("")
    return "\n".join(out)


def write_json(res: Results, path: str) -> None:
    with open(path, "w", encoding="utf-8") as f:
        json.dump(res.to_json(), f, indent=1, default=str)
