"""What the measurements say: linear scaling with M and the speed targets,
each with its verdict (met / missed / n/a), computed apart from the prose."""

from __future__ import annotations

from typing import List, Optional, Tuple

import numpy as np

from .records import Results
from .settings import Config

#: keys whose time per solve is fitted as a + b M
SCALING_KEYS = ("pyaoa.msd_ls.f64", "pyaoa.cis.f64", "pyaoa.msd_ls.f32",
                "pyaoa.cis.f32")
#: scaling fits that are targets (per-UAV cost within 20 %)
SCALING_TARGETS = ("pyaoa.msd_ls.f64", "pyaoa.cis.f64", "core.msd_ls.f64",
                   "core.cis.f64")


def linear_fit(ms, t_ns) -> Tuple[float, float]:
    """Least-squares fit t = a + b M; returns (a, b) in ns."""
    b, a = np.polyfit(np.asarray(ms, float), np.asarray(t_ns, float), 1)
    return float(a), float(b)


def _scaling(res: Results, cfg: Config, keys: List[str]) -> List[dict]:
    ms = list(cfg.ms)
    m_lo = 20 if 20 in ms else ms[0]
    m_hi = 256 if 256 in ms else ms[-1]
    out = []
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
        out.append(dict(key=key, a_ns=a, b_ns=b, t_ns=t, m_lo=m_lo,
                        m_hi=m_hi, per_uav_lo=c_lo, per_uav_hi=c_hi,
                        ratio=ratio, met=bool(abs(ratio - 1.0) <= 0.2)))
    return out


def _target(name: str, value: str, goal: str, met: Optional[bool],
            detail: str = "") -> dict:
    return dict(target=name, value=value, goal=goal, met=met, detail=detail)


def _numpy_target(t, m0: int, nb: int, paired: dict) -> List[dict]:
    """pyaoa over vectorised NumPy: the alternated passes when measured
    (measure._paired_numpy), else the two table rows."""
    p64, tn = t("pyaoa.msd_ls.f64"), t("numpy.msd_ls")
    rows = f"{tn / p64:.1f}x" if p64 and tn else "-"
    name = (f"MSD-LS f64, M={m0}, batch {nb:,}: speed-up over vectorised "
            "NumPy")
    if paired:
        r = paired["ratio"]
        return [_target(name, f"{r:.1f}x", ">= 10x", r >= 10,
                        f"passes alternated: pyaoa {paired['pyaoa_ns']:.0f} "
                        f"ns, NumPy {paired['numpy_ns']:.0f} ns per solve, "
                        f"median ratio {paired['median_ratio']:.1f}x, load "
                        f"(1 min) {paired['load']}; table rows: {rows}")]
    if p64 and tn:
        return [_target(name, rows, ">= 10x", tn / p64 >= 10)]
    return []


def _speed_targets(t, m0: int, nb: int, have_scipy: bool,
                   paired: dict) -> List[dict]:
    out = _numpy_target(t, m0, nb, paired)
    p64, ts = t("pyaoa.msd_ls.f64"), t("scipy.least_squares")
    if p64 and ts:
        out.append(_target(f"MSD-LS f64, M={m0}, batch {nb:,}: speed-up over "
                           "SciPy least_squares per case", f"{ts / p64:,.0f}x",
                           ">= 1,000x", ts / p64 >= 1000))
    elif not have_scipy:
        out.append(_target("speed-up over SciPy least_squares", "n/a",
                           ">= 1,000x", None, "SciPy not installed"))
    return out


def _core_targets(t, m0: int, nb: int) -> List[dict]:
    tc = t("core.msd_ls.f64")
    if not tc:
        return [_target("C core MSD-LS < 500 ns; batch-of-1 overhead <= 3 us",
                        "n/a", "", None, "C core not measured")]
    tc1 = t("core.msd_ls.f64", 1)
    out = [_target(f"C core MSD-LS f64, M={m0}, batch {nb:,}: time per solve",
                   f"{tc:.0f} ns", "< 500 ns", tc < 500,
                   f"batch 1 (fresh case per call): {tc1:.0f} ns"
                   if tc1 else "")]
    p1 = t("pyaoa.msd_ls.f64", 1)
    if p1 and tc1:
        out.append(_target(f"batch-of-1 overhead, MSD-LS f64, M={m0}: pyaoa "
                           "call minus C call", f"{(p1 - tc1) / 1000:.2f} us",
                           "<= 3 us", p1 - tc1 <= 3000,
                           f"pyaoa {p1 / 1000:.2f} us, C {tc1 / 1000:.2f} us"))
    return out


def _workers_targets(res: Results) -> List[dict]:
    """workers= (threads.py): identical bits, the speed-ups as measured."""
    if not res.workers:
        return []
    w0, ws = res.workers[0], res.workers[0]["workers"]
    names = " / ".join(w["label"].split(".", 1)[1] for w in res.workers)
    return [_target(
        f"workers={ws[-1]} vs workers={ws[0]}, {names} f64, M={w0['m']}, "
        f"batch {w0['batch']:,}: speed-up",
        " / ".join(f"{w['speedup']:.2f}x" for w in res.workers),
        "same bits", all(w["same_bits"] for w in res.workers),
        f"{res.env.get('cores_usable')} usable cores, load (1 min) "
        + ", ".join(w["load"] for w in res.workers))]


#: issue 27's targets on this machine: (estimator, form, dtype, ns/solve)
SIMD_NS_TARGETS = (("msd_ls", "angles", "float64", 120.0),
                   ("msd_ls", "directions", "float32", 50.0))
SIMD_NUMPY_TARGET = 35.0


def _simd_row(res: Results, est: str, form: str, dt: str, kind: str):
    return next((r for r in res.simd if (r["estimator"], r["form"],
                 r["dtype"], r["kind"]) == (est, form, dt, kind)), None)


def _simd_targets(res: Results) -> List[dict]:
    """The batch path's speed targets (issue 27), on the streamed big batch
    (a user's one call on a large array); the in-cache figure beside it."""
    if not res.simd:
        return []
    out = []
    for est, form, dt, goal in SIMD_NS_TARGETS:
        r = _simd_row(res, est, form, dt, "streamed")
        h = _simd_row(res, est, form, dt, "hot")
        if r is None:
            continue
        out.append(_target(
            f"batch path ({r['path']}) MSD-LS {form} {dt[5:]}-bit, M={r['m']}, "
            f"batch {r['batch']:,}: time per solve", f"{r['simd_ns']:.0f} ns",
            f"<= {goal:.0f} ns", r["simd_ns"] <= goal,
            f"scalar core {r['scalar_ns']:.0f} ns ({r['ratio']:.2f}x); in "
            f"cache (batch {h['batch']:,}): {h['simd_ns']:.0f} ns"
            if h else f"scalar core {r['scalar_ns']:.0f} ns"))
    r = _simd_row(res, "msd_ls", "angles", "float64", "streamed")
    if r is not None and "numpy_ratio" in r:
        out.append(_target(
            f"batch path ({r['path']}) MSD-LS angles 64-bit, M={r['m']}, "
            f"batch {r['batch']:,}: speed-up over vectorised NumPy",
            f"{r['numpy_ratio']:.1f}x", f">= {SIMD_NUMPY_TARGET:.0f}x",
            r["numpy_ratio"] >= SIMD_NUMPY_TARGET,
            f"passes alternated: NumPy {r['numpy_ns']:.0f} ns, batch path "
            f"{r['simd_ns']:.0f} ns per solve"))
    out.append(_target(
        "batch path: same bits as the scalar core, every row",
        f"{sum(x['same_bits'] for x in res.simd)} of {len(res.simd)}",
        "all", all(x["same_bits"] for x in res.simd)))
    out += [_target(
        "AVX-512 kernels", "not built", "where present", None,
        "no AVX-512 CPU here (AMD Zen 3) and QEMU 7.2 cannot emulate "
        "AVX-512, so their bits could not be proven: not shipped untested"),
        _target(
        "NEON kernels: time per solve", "not measured", "-", None,
        "bits proven under qemu-user (tests/simd/run_cross.sh); an emulator's "
        "time says nothing of an Arm core's, and no AArch64 machine is here")]
    return out


def analyse(res: Results, cfg: Config, have_c: bool, have_scipy: bool) -> None:
    """Fill ``res.scaling`` and ``res.targets`` from the records."""
    keys = list(SCALING_KEYS)
    if have_c:
        keys += [k.replace("pyaoa.", "core.") for k in SCALING_KEYS]
    res.scaling = _scaling(res, cfg, keys)
    ms = list(cfg.ms)
    m0 = cfg.headline_m if cfg.headline_m in ms else ms[len(ms) // 2]
    nb = cfg.big[m0]

    def t(key, batch=nb):
        r = res.find(m0, key, batch)
        return None if r is None else r.best_ns

    res.targets = (_speed_targets(t, m0, nb, have_scipy, res.paired)
                   + _core_targets(t, m0, nb) + _workers_targets(res)
                   + _simd_targets(res))
    for s in res.scaling:
        if s["key"] in SCALING_TARGETS:
            res.targets.append(_target(
                f"linear scaling, {s['key']}: per-UAV cost at M={s['m_hi']} "
                f"vs M={s['m_lo']}", f"{s['ratio']:.2f}", "within 20%",
                s["met"], f"b = {s['b_ns']:.1f} ns/UAV"))
