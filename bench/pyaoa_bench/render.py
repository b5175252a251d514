"""The report: the measured facts of a run as a dict, poured into
``docs/templates/BENCHMARKS.md.in`` by the project's one renderer
(``docs/mdrender.py``); and the JSON output."""

from __future__ import annotations

import importlib.util
import json
import math
from pathlib import Path
from typing import List, Optional

from .records import Record, Results
from .settings import K_CIS, P_WLS, SIGMA2_DB

_DOCS = Path(__file__).resolve().parents[2] / "docs"


def _mdrender():
    """docs/mdrender.py of the checkout, imported by path (it is not a
    package of its own: standard library only)."""
    spec = importlib.util.spec_from_file_location("mdrender",
                                                  _DOCS / "mdrender.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def fmt_rate(r: float) -> str:
    """Solves per second, 3 significant digits with k / M."""
    if not math.isfinite(r):
        return "-"
    for div, suf in ((1e6, "M"), (1e3, "k")):
        if r >= div:
            return f"{r / div:.3g}{suf}"
    return f"{r:.3g}"


def fmt_ratio(x: Optional[float]) -> str:
    if x is None or not math.isfinite(x):
        return "-"
    return f"{x:,.0f}" if x >= 1000 else f"{x:.3g}"


def _big(cfg: dict, m: int) -> int:
    # asdict() keeps int keys; a config read back from JSON has str keys
    return cfg["big"][m] if m in cfg["big"] else cfg["big"][str(m)]


def _marks(r: Record) -> str:
    mark = " †" if r.note.startswith("per-case") else (
        " ‡" if r.extrapolated else "")
    return mark + (" §" if r.contended else "")


def _method_row(recs: List[Record], key: str, batches: List[int],
                nbig: int) -> Optional[List[str]]:
    big = next((x for x in recs if x.key == key and x.batch == nbig), None)
    if big is None:
        return None
    row = [big.label, big.dtype]
    for b in batches:
        r = next((x for x in recs if x.key == key and x.batch == b), None)
        if r is None:
            row += ["-", "-"]
            continue
        tw = next((x for x in recs if x.key == r.twin and x.batch == b), None)
        row += [fmt_rate(r.rate) + _marks(r),
                fmt_ratio(r.best_ns / tw.best_ns) if tw else "-"]
    return row + [f"{big.timed_cases:,}",
                  f"{big.mse:.4g}" if big.mse is not None else "-",
                  fmt_ratio(big.mse_vs_mle),
                  {True: "yes", False: "NO", None: ""}[big.same_bits]]


def _m_section(md, res: Results, m: int) -> str:
    nbig = _big(res.config, m)
    recs = [r for r in res.records if r.m == m]
    keys = list(dict.fromkeys(r.key for r in recs))
    batches = list(res.config["small"]) + [nbig]
    hdr = ["method", "dtype"]
    for b in batches:
        hdr += [f"b={b:,} solves/s", "x pyaoa"]
    hdr += ["timed", "MSE", "/MLE", "bits"]
    rows = [r for r in (_method_row(recs, k, batches, nbig) for k in keys)
            if r is not None]
    table = md.table(hdr, rows, "ll" + "rr" * len(batches) + "rrrl")
    crb = res.crb.get(m, res.crb.get(str(m), float("nan")))
    return md.render("BENCHMARKS_m.md.in", dict(
        m=m, table=table, crb=f"{crb:.4g}", nbig=f"{nbig:,}")).strip()


def _scaling_table(md, res: Results) -> str:
    ms = res.config["ms"]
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
    return md.table(hdr, rows, "l" + "r" * (len(hdr) - 1))


def _targets_table(md, res: Results) -> str:
    verdict = {True: "met", False: "MISSED", None: "n/a"}
    rows = [[t["target"], t["value"], t["goal"], verdict[t["met"]],
             t["detail"]] for t in res.targets]
    return md.table(["target", "measured", "goal", "", "detail"], rows,
                    "lrrll")


def _workers_table(md, res: Results) -> str:
    """workers= scaling (threads.py): time per solve and rate per thread
    count, the speed-up, same bits, the load around the measurement."""
    if not res.workers:
        return "(not measured)"
    ws = res.workers[0]["workers"]
    hdr = ["method", "M", "batch"] + [f"workers={w} ns/solve" for w in ws]
    hdr += ["threads used"]
    hdr += [f"speed-up {ws[-1]} vs {ws[0]}", "bits", "passes",
            "load (1 min) before -> after"]
    rows = [[w["label"], w["m"], f"{w['batch']:,}"]
            + [f"{t:.0f} ({fmt_rate(1e9 / t)}/s)" for t in w["best_ns"]]
            + [" / ".join(map(str, w["threads"]))]
            + [f"{w['speedup']:.2f}x",
               "yes" if w["same_bits"] else "NO", w["reps"], w["load"]]
            for w in res.workers]
    return md.table(hdr, rows, "lrr" + "r" * len(ws) + "rrlrl")


def _simd_table(md, res: Results) -> str:
    """The batch path against the scalar core (simd.py), with the FP
    units' limit of each row (fpunits.py) where profiled."""
    if not res.simd:
        return "(not measured)"
    joined = {(j["estimator"], j["form"], j["dtype"], j["kind"]): j
              for j in res.fpunits.get("joined", [])}
    rows = []
    for r in res.simd:
        j = joined.get((r["estimator"], r["form"], r["dtype"], r["kind"]))
        lim = ("-", "-", "-") if j is None else (
            f"{j['fp_ops']:,.0f}",
            f"{j['scalar_limit_ns']:.0f} / {j['simd_limit_ns']:.0f} "
            f"({j['simd_unit']})",
            f"{j['scalar_fraction']:.2f} / {j['simd_fraction']:.2f}")
        rows.append([r["estimator"], r["form"], r["dtype"][5:], r["kind"],
                     f"{r['batch']:,}", f"{r['scalar_ns']:.0f}",
                     f"{r['simd_ns']:.0f}",
                     f"{r['ratio']:.2f}x ({r['median_ratio']:.2f}x)",
                     *lim, f"{r['numpy_ratio']:.1f}x" if "numpy_ratio" in r
                     else "-", "yes" if r["same_bits"] else "NO"])
    path = res.simd[0]["path"]
    return md.table(
        ["estimator", "input", "bits", "batch", "cases", "scalar ns",
         f"{path} ns", "speed-up (median)", "FP ops / solve",
         f"limit ns scalar / {path}", "fraction of limit", "vs NumPy",
         "same bits"], rows, "llllrrrrrrrrl")


def _fp_facts(res: Results) -> dict:
    """The measured clock and rates the limit uses, as prose."""
    fp = res.fpunits
    if "rows" not in fp:
        why = fp.get("skipped", "not run")
        return dict(fp_clause=f"The FP-unit limit was not measured in this "
                    f"run ({why}).", fp_command="")
    rt = fp["rates"]
    simd = fp["rows"][0]["simd"]
    return dict(fp_clause=(
        f"Measured in this run: clock {fp['clock_ghz']:.2f} GHz; cycles per "
        f"instruction, 64-bit lanes: add {rt['add pd256']:g}, multiply "
        f"{rt['mul pd256']:g}, divide {rt['div pd256']:g}, square root "
        f"{rt['sqrt pd256']:g} (256-bit; scalar: add {rt['add sd']:g}, "
        f"divide {rt['div sd']:g}, square root {rt['sqrt sd']:g}); 32-bit "
        f"lanes: divide {rt['div ps256']:g}, square root "
        f"{rt['sqrt ps256']:g}.  FP operations counted over "
        f"{fp['cases']} cases (the kernels solved {simd['solved']} of the "
        f"first row's)."), fp_command=fp["command"])
def _engine_table(md, res: Results) -> str:
    """The study engine against its workers (engine_scaling.py)."""
    if not res.engine:
        return "(not measured)"
    rows = [[e["scheduler"], e["workers"], f"{e['trials']:,}", e["chunks"],
             f"{e['best_s']:.2f}", f"{fmt_rate(e['rate'])}/s",
             f"{e['speedup']:.2f}x", f"{e['task_s'] * 1e3:.2f}",
             "yes" if e["same"] else "NO", e["reps"], e["load"]]
            for e in res.engine]
    return md.table(["scheduler", "workers", "trials", "chunks",
                     "best s", "trials/s", "vs serial", "ms per task",
                     "same results", "passes", "load (1 min) before -> after"],
                    rows, "lrrrrrrrlrl")


def _numpy_slowdown(res: Results, p, n) -> str:
    """NumPy's time over pyaoa's: passes alternated where measured."""
    if res.paired:
        return f"{res.paired['ratio']:.1f}x (passes alternated)"
    return f"{n.best_ns / p.best_ns:.1f}x" if p and n else "(not measured)"


def _headline(res: Results) -> dict:
    """The figures the prose quotes: NumPy's slowdown, batch-of-1 cost."""
    ms = res.config["ms"]
    m0 = res.config["headline_m"]
    m0 = m0 if m0 in ms else ms[len(ms) // 2]
    nb = _big(res.config, m0)
    p, n = res.find(m0, "pyaoa.msd_ls.f64", nb), res.find(m0, "numpy.msd_ls", nb)
    p1, c1 = res.find(m0, "pyaoa.msd_ls.f64", 1), res.find(m0, "core.msd_ls.f64", 1)
    return dict(
        headline_m=m0, headline_batch=f"{nb:,}",
        numpy_slowdown=_numpy_slowdown(res, p, n),
        overhead=f"{(p1.best_ns - c1.best_ns) / 1000:.1f} us" if p1 and c1
        else "(not measured: no C core)")


def facts(res: Results, md) -> dict:
    """Every value the template names, formatted."""
    e, cfg = res.env, res.config
    ms = cfg["ms"]
    f = dict(command=res.command, date=res.date, seconds=f"{res.seconds:.0f}",
             cpu=e["cpu"], cores=e["cores"], cores_usable=e["cores_usable"],
             os=e["os"], loadavg_start=e.get("loadavg_start"),
             loadavg_end=e.get("loadavg_end"), python=e["python"],
             numpy=e["numpy"], scipy=e["scipy"] or "not installed",
             pyaoa=e["pyaoa"], max_uavs=e["max_uavs"],
             cc_clause=f", C compiler: {e['cc']}" if e.get("cc") else "",
             sigma2_db=f"{SIGMA2_DB:g}", k_cis=K_CIS, p_wls=P_WLS,
             m_sections="\n\n".join(_m_section(md, res, m) for m in ms),
             scaling_table=_scaling_table(md, res),
             scaling_ms=", ".join(map(str, ms)),
             big_batches=", ".join(f"{_big(cfg, m):,} at M={m}" for m in ms),
             targets_table=_targets_table(md, res),
             workers_table=_workers_table(md, res),
             simd_table=_simd_table(md, res), **_fp_facts(res),
             engine_table=_engine_table(md, res),
             notes="\n".join(f"- {n}" for n in res.notes))
    s0 = res.scaling[0] if res.scaling else {"m_lo": "-", "m_hi": "-"}
    f.update(scaling_lo=s0["m_lo"], scaling_hi=s0["m_hi"], **_headline(res))
    return f


def render_markdown(res: Results) -> str:
    """The whole docs/BENCHMARKS.md of a run."""
    md = _mdrender()
    return md.render("BENCHMARKS.md.in", facts(res, md)).rstrip("\n")


def write_json(res: Results, path: str) -> None:
    """Every measurement of the run, as JSON."""
    with open(path, "w", encoding="utf-8") as f:
        json.dump(res.to_json(), f, indent=1, default=str)
