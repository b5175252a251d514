"""``python -m pyaoa reproduce``: rerun the paper's simulations and check its claims.

Runs the experiments of :mod:`pyaoa.experiments` (Fig. 3, Fig. 4, Fig. 5,
the noise estimate, the MSD-WLS evidence, timing), shows progress on stderr,
and writes into ``--out DIR``:

* ``DIR/data/*.csv``: every number behind every figure and table;
* ``DIR/figures/*.png``: the figures, when matplotlib is importable (an
  optional extra: ``pip install pyaoa[plot]``); otherwise a note;
* ``DIR/REPRODUCTION.md``: how it was produced, the figures, and the claims
  table C1-C7 with verdicts computed from the measurements by the criteria
  stated in it (:func:`evaluate_claims`).

Default ``DIR``: ``docs`` when run from the repository root (a ``docs/``
directory and a ``pyproject.toml`` in the working directory), else
``./aoa-reproduction``.  ``REPRODUCTION.md`` is generated: never edit it by
hand, rerun the command.
"""

from __future__ import annotations

import argparse
import csv
import datetime
import math
import os
import platform
import sys
import time
from pathlib import Path
from typing import Dict, List, Optional, Sequence

from . import experiments as E
from .cli import CLIError, add_subcommand

__all__ = ["FIGURES", "run_experiments", "evaluate_claims", "write_outputs",
           "default_out_dir", "CLAIM_CRITERIA"]

#: experiment names accepted by ``--figure`` (besides ``all``)
FIGURES = ("fig3", "fig4", "fig5", "noise", "wls", "timing")
#: trials per point with ``--quick`` (unless ``--trials`` is given)
QUICK_TRIALS = 300
#: trials of the timing batch (at most)
TIMING_TRIALS = 2000

# Claim criteria.  Fixed here, printed in REPRODUCTION.md, never adjusted
# toward the paper's numbers.
PAPER_RANGE = (-30.0, 0.0)  # the paper's Fig. 3 noise range, dB
C1_TARGET, C1_TOL = 8.0, 2.0  # "about 8 dB": 8 +- 2 dB
C2_TOL = 1.0  # "approach the CRLB": MSE at most 1 dB above the bound
C3_TOL = 1.0  # "about the same / similar": within 1 dB
C4_TOL = 0.5  # "almost identical to the CRLB": within 0.5 dB
C5_RATE, C5_RATE_TOL = 16.5, 4.0  # "about 16.5 dB per iteration"
C5_CONV_TOL = 0.5  # converged: random start within 0.5 dB of LS start
C6_K, C6_TOL = 3, 0.1  # "two or three iterations are enough"
C7_TOL, C7_MAX_DB = 0.10, -10.0  # mean ratio within 10 %, sigma^2 <= -10 dB
WLS_GAP_TARGET = 0.1  # MSD-WLS: MSE within 0.1 dB of the CRLB (P <= 2)
WLS_NEES_TOL, WLS_NEES_MAX_DB = 0.10, -20.0  # mean NEES within 10 % of 3

CLAIM_CRITERIA = {
    "C1": f"gain of MSD-LS and of CIS (K=3) over conventional LS within "
          f"{C1_TARGET:g} +- {C1_TOL:g} dB at every Fig. 3 level in "
          f"[{PAPER_RANGE[0]:g}, {PAPER_RANGE[1]:g}] dB: holds if at all, "
          "partly if at some (method, level) points",
    "C2": f"MSE of MSD-LS and of CIS (K=3) at most {C2_TOL:g} dB above the "
          "mean CRLB trace at every level in the paper's range (being below "
          "the bound counts as approaching it): holds / partly / does not",
    "C3": f"|CIS K=3 - MSD-LS|, |MSD-LS - BR-PLE| and |CIS K=3 - BR-PLE| all "
          f"<= {C3_TOL:g} dB at every level: holds / partly / does not",
    "C4": f"|MLE - CRLB| <= {C4_TOL:g} dB at every level: holds / partly / "
          "does not",
    "C5": f"(i) from the random start, CIS at the last K within "
          f"{C5_CONV_TOL:g} dB of CIS from the LS start, and (ii) initial "
          f"rate MSE_dB(K=0) - MSE_dB(K=1) within {C5_RATE:g} +- "
          f"{C5_RATE_TOL:g} dB/iteration, at every Fig. 5 level: holds if "
          "both, partly if some, does not if neither",
    "C6": f"from the MSD-LS start, CIS within {C6_TOL:g} dB of its last-K "
          f"MSE after at most {C6_K} iterations, at every Fig. 5 level",
    "C7": f"the paper's estimator (eq. sigma2, CIS K=3): mean ratio to the "
          f"true sigma^2 within 1 +- {C7_TOL:g} at every level <= "
          f"{C7_MAX_DB:g} dB: holds; partly if only the consistent estimator "
          "from the same residuals is; does not hold if neither",
}

CLAIM_TEXT = {
    "C1": "MSD-LS and CIS are about 8 dB better than conventional LS.",
    "C2": "Both approach the CRLB at all noise levels shown.",
    "C3": "CIS and MSD-LS perform about the same; both are similar to BR-PLE.",
    "C4": "MLE is almost identical to the CRLB.",
    "C5": "CIS converges from any initial value, at about 16.5 dB per "
          "iteration.",
    "C6": "With an LS initial value, two or three CIS iterations are enough.",
    "C7": "CIS estimates the angle-noise level along with the position.",
}


# --------------------------------------------------------------------------
# running

def _progress_printer(t0: float):
    def progress(msg: str) -> None:
        print(f"[{time.perf_counter() - t0:7.1f} s] {msg}", file=sys.stderr,
              flush=True)
    return progress


def run_experiments(figures: Sequence[str], trials: int, seed: int,
                    progress=None) -> Dict:
    """Run the named experiments; returns ``{name: result}`` plus
    ``"_seconds": {name: wall seconds}``."""
    progress = progress or (lambda _m: None)
    out, secs = {}, {}
    calls = {
        "fig3": lambda: E.fig3(trials=trials, seed=seed, progress=progress),
        "fig4": lambda: E.fig4(trials=trials, seed=seed, progress=progress),
        "fig5": lambda: E.fig5(trials=trials, seed=seed, progress=progress),
        "noise": lambda: E.noise(trials=trials, seed=seed, progress=progress),
        "wls": lambda: E.wls(trials=trials, seed=seed, progress=progress),
        "timing": lambda: E.timing(trials=min(trials, TIMING_TRIALS),
                                   seed=seed, progress=progress),
    }
    for name in FIGURES:
        if name in figures:
            t = time.perf_counter()
            out[name] = calls[name]()
            secs[name] = time.perf_counter() - t
    out["_seconds"] = secs
    return out


# --------------------------------------------------------------------------
# formatting helpers

def _f(v, nd=2) -> str:
    if v is None:
        return "-"
    try:
        v = float(v)
    except (TypeError, ValueError):
        return str(v)
    if math.isnan(v):
        return "nan"
    if math.isinf(v):
        return "inf" if v > 0 else "-inf"
    return f"{v:.{nd}f}"


def _pm(v, se, nd=2) -> str:
    return f"{_f(v, nd)} ± {_f(se, nd)}"


def _lvl(s) -> str:
    return f"{float(s):g}"


def _verdict(flags: List[bool]) -> str:
    if not flags:
        return "not measured"
    if all(flags):
        return "holds"
    if any(flags):
        return "partly"
    return "does not hold"


def _where(items) -> str:
    if not items:
        return ""
    return " (at: " + ", ".join(items) + " dB)"


def _show_levels(levels):
    shown = [s for s in levels if s in (-30.0, -20.0, -10.0, 0.0)]
    return shown or list(levels)


# --------------------------------------------------------------------------
# claims

def _fig3_index(f3):
    return {(r["sigma2_db"], r["method"]): r for r in f3["rows"]}


def _paper_levels(f3):
    return [s for s in f3["params"]["sigma2_db"]
            if PAPER_RANGE[0] <= s <= PAPER_RANGE[1]]


def _pair(f3, s, a, b):
    err = f3["errors"]
    if (s, a) not in err or (s, b) not in err:
        return float("nan"), float("nan")
    return E.paired_db_diff(err[(s, a)], err[(s, b)])


def _claim(cid, measured, flags, extra_verdict=None):
    return {"claim": cid, "statement": CLAIM_TEXT[cid],
            "measured": measured, "criterion": CLAIM_CRITERIA[cid],
            "verdict": extra_verdict or _verdict(flags)}


def _missing(cid, what):
    return {"claim": cid, "statement": CLAIM_TEXT[cid],
            "measured": f"not measured in this run (needs --figure {what})",
            "criterion": CLAIM_CRITERIA[cid], "verdict": "not measured"}


def evaluate_claims(res: Dict) -> List[Dict]:
    """The claims table: one dict per claim C1..C7 with ``claim``,
    ``statement``, ``measured`` (text, +- one Monte Carlo standard error),
    ``criterion`` and ``verdict`` (holds / partly / does not hold / not
    measured), computed from the results of :func:`run_experiments`."""
    rows = []
    f3 = res.get("fig3")
    if f3 is None:
        rows += [_missing(c, "fig3") for c in ("C1", "C2", "C3", "C4")]
    else:
        lv = _paper_levels(f3)
        show = _show_levels(lv)
        # C1
        flags, parts, where = [], [], []
        for meth in ("MSD-LS", "CIS K=3"):
            cells = []
            for s in lv:
                g, se = _pair(f3, s, "LS", meth)
                flags.append(abs(g - C1_TARGET) <= C1_TOL)
                if flags[-1]:
                    where.append(f"{meth} {_lvl(s)}")
                if s in show:
                    cells.append(f"{_lvl(s)} dB: {_pm(g, se, 1)}")
            parts.append(f"{meth} gain over LS: " + "; ".join(cells))
        parts.append(f"within {C1_TARGET:g} ± {C1_TOL:g} dB at "
                     f"{sum(flags)}/{len(flags)} (method, level) points"
                     + _where(where))
        rows.append(_claim("C1", ". ".join(parts), flags))
        # C2
        flags, parts, where = [], [], []
        for meth in ("MSD-LS", "CIS K=3"):
            cells = []
            for s in lv:
                g, se = _pair(f3, s, meth, "CRLB")
                flags.append(g <= C2_TOL)
                if flags[-1]:
                    where.append(f"{meth} {_lvl(s)}")
                if s in show:
                    cells.append(f"{_lvl(s)} dB: {_pm(g, se)}")
            parts.append(f"{meth} minus CRLB: " + "; ".join(cells))
        parts.append(f"at most {C2_TOL:g} dB above at {sum(flags)}/"
                     f"{len(flags)} points" + _where(where))
        rows.append(_claim("C2", ". ".join(parts), flags))
        # C3
        flags, parts, where = [], [], []
        for a, b in (("CIS K=3", "MSD-LS"), ("MSD-LS", "BR-PLE"),
                     ("CIS K=3", "BR-PLE")):
            cells = []
            for s in lv:
                g, se = _pair(f3, s, a, b)
                flags.append(abs(g) <= C3_TOL)
                if flags[-1]:
                    where.append(f"{a} vs {b} {_lvl(s)}")
                if s in show:
                    cells.append(f"{_lvl(s)} dB: {_pm(g, se)}")
            parts.append(f"{a} minus {b}: " + "; ".join(cells))
        parts.append(f"within {C3_TOL:g} dB at {sum(flags)}/{len(flags)} "
                     "(pair, level) points" + _where(where))
        rows.append(_claim("C3", ". ".join(parts), flags))
        # C4
        flags, cells, where = [], [], []
        for s in lv:
            g, se = _pair(f3, s, "MLE", "CRLB")
            flags.append(abs(g) <= C4_TOL)
            if not flags[-1]:
                where.append(f"{_lvl(s)} ({_pm(g, se)})")
            if s in show:
                cells.append(f"{_lvl(s)} dB: {_pm(g, se)}")
        rows.append(_claim("C4", "MLE minus CRLB: " + "; ".join(cells)
                           + f". Within {C4_TOL:g} dB at {sum(flags)}/"
                           f"{len(flags)} levels"
                           + (f" (not at {', '.join(where)} dB)" if where else ""),
                           flags))
    f5 = res.get("fig5")
    if f5 is None:
        rows += [_missing(c, "fig5") for c in ("C5", "C6")]
    else:
        summ = f5["summary"]
        klast = f5["params"]["iterations"]
        conv = [abs(s["random_gap_db"]) <= C5_CONV_TOL for s in summ]
        rate = [abs(s["slope_initial_db"] - C5_RATE) <= C5_RATE_TOL
                for s in summ]
        txt = ("initial rate (random start): " + "; ".join(
            f"{_lvl(s['sigma2_db'])} dB: {_pm(s['slope_initial_db'], s['slope_initial_se_db'])}"
            for s in summ) + " dB/iteration. After K = "
            f"{klast}, random start minus LS start: " + "; ".join(
            f"{_lvl(s['sigma2_db'])} dB: {_pm(s['random_gap_db'], s['random_gap_se_db'])}"
            f" dB ({100 * s['converged_fraction']:.1f} % of trials at the same point)"
            for s in summ))
        rows.append(_claim("C5", txt, conv + rate))
        flags = [s["ls_k_within_0p1"] is not None and s["ls_k_within_0p1"] <= C6_K
                 for s in summ]
        txt = ("iterations needed (MSD-LS start) to stay within "
               f"{C6_TOL:g} dB of K = {klast}: " + "; ".join(
                   f"{_lvl(s['sigma2_db'])} dB: "
                   f"{s['ls_k_within_0p1'] if s['ls_k_within_0p1'] is not None else f'>{klast}'}"
                   for s in summ)
               + ". But iterating makes CIS worse than its start: K = 0 "
               f"(= MSD-LS) minus K = {klast}: " + "; ".join(
                   f"{_lvl(s['sigma2_db'])} dB: {_pm(s['ls_gain_db'], s['ls_gain_se_db'])}"
                   for s in summ) + " dB")
        if any(s.get("convls_k_within_0p1") is not None or
               math.isfinite(s.get("convls_klast_db", float("nan"))) for s in summ):
            txt += (". From the conventional-LS start (the paper's text): "
                    + "; ".join(
                        f"{_lvl(s['sigma2_db'])} dB: "
                        f"{s['convls_k_within_0p1'] if s['convls_k_within_0p1'] is not None else f'>{klast}'}"
                        for s in summ) + " iterations")
        rows.append(_claim("C6", txt, flags))
    nz = res.get("noise")
    if nz is None:
        rows.append(_missing("C7", "noise"))
    else:
        sel = [r for r in nz["rows"] if r["sweep"] == "sigma2"
               and r["sigma2_db"] <= C7_MAX_DB]
        paper = [r for r in sel if r["estimator"] == "CIS sigma2_paper"]
        cons = [r for r in sel if r["estimator"] == "CIS sigma2"]
        pf = [abs(r["mean_ratio"] - 1) <= C7_TOL for r in paper]
        cf = [abs(r["mean_ratio"] - 1) <= C7_TOL for r in cons]

        def rng_txt(rs):
            lo = min(rs, key=lambda r: r["mean_ratio"])
            hi = max(rs, key=lambda r: r["mean_ratio"])
            return (f"{_pm(lo['mean_ratio'], lo['mean_ratio_se'], 3)} .. "
                    f"{_pm(hi['mean_ratio'], hi['mean_ratio_se'], 3)}")
        txt = (f"mean estimate / true sigma^2 over sigma^2 <= {C7_MAX_DB:g} dB "
               f"(M = {nz['params']['m']}): paper's eq. sigma2 {rng_txt(paper)}; "
               f"consistent estimator {rng_txt(cons)}") if paper and cons else "no data"
        if pf and all(pf):
            v = "holds"
        elif cf and all(cf):
            v = "partly"
        else:
            v = "does not hold"
        if pf and not all(pf):
            txt += " (the printed formula does not estimate sigma^2)"
        rows.append(_claim("C7", txt, pf, v if paper else "not measured"))
    order = {f"C{i}": i for i in range(1, 8)}
    return sorted(rows, key=lambda r: order[r["claim"]])


# --------------------------------------------------------------------------
# CSV

def _csv_value(v):
    if v is None:
        return ""
    if isinstance(v, float):
        return repr(v) if math.isfinite(v) else str(v)
    return v


def _write_csv(path: Path, rows: List[Dict], columns: Optional[Sequence[str]] = None):
    if not rows:
        return
    cols = list(columns or rows[0].keys())
    for r in rows:
        for k in r:
            if k not in cols:
                cols.append(k)
    with open(path, "w", newline="", encoding="utf-8") as f:
        w = csv.DictWriter(f, fieldnames=cols, lineterminator="\n")
        w.writeheader()
        for r in rows:
            w.writerow({k: _csv_value(r.get(k)) for k in cols})


def _csv_tables(res: Dict, claims: List[Dict]) -> Dict[str, List[Dict]]:
    t = {}
    if "fig3" in res:
        t["fig3.csv"] = res["fig3"]["rows"]
        t["fig3_clipping.csv"] = res["fig3"]["clip"]
    if "fig4" in res:
        t["fig4.csv"] = res["fig4"]["rows"]
    if "fig5" in res:
        t["fig5.csv"] = res["fig5"]["rows"]
        t["fig5_summary.csv"] = res["fig5"]["summary"]
    if "noise" in res:
        t["noise.csv"] = res["noise"]["rows"]
    if "wls" in res:
        t["wls.csv"] = res["wls"]["rows"]
        t["wls_nees_hist.csv"] = res["wls"]["hist"]
    if "timing" in res:
        t["timing.csv"] = res["timing"]["rows"]
    t["claims.csv"] = claims
    return t


# --------------------------------------------------------------------------
# figures

def _mpl():
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        return plt
    except Exception:  # ImportError, or a broken backend
        return None


_STYLE = {"CRLB": ("k", "-", ""), "LS": ("tab:gray", "--", "x"),
          "MSD-LS": ("tab:blue", "-", "o"), "CIS K=3": ("tab:orange", "-", "s"),
          "CIS K=20": ("tab:orange", ":", "s"), "BR-PLE": ("tab:green", "-", "^"),
          "MLE": ("tab:red", "-", "v"), "MSD-WLS P=1": ("tab:purple", "-", "D"),
          "MSD-WLS P=2": ("tab:purple", ":", "d")}


def _plot_methods(plt, rows, xkey, path, xlabel, title):
    methods = []
    for r in rows:
        if r["method"] not in methods:
            methods.append(r["method"])
    fig, ax = plt.subplots(figsize=(7.5, 5.2))
    finite = [r["mse_db"] for r in rows if r["method"] != "LS"
              and math.isfinite(r["mse_db"])]
    top = max(finite) + 12 if finite else None
    off = False
    for mth in methods:
        rs = [r for r in rows if r["method"] == mth]
        x = [r[xkey] for r in rs]
        y = [r["mse_db"] for r in rs]
        e = [1.96 * r["mse_se_db"] if math.isfinite(r["mse_se_db"]) else 0
             for r in rs]
        c, ls, mk = _STYLE.get(mth, (None, "-", "."))
        ax.errorbar(x, y, yerr=e, color=c, linestyle=ls, marker=mk,
                    markersize=4, capsize=2, label=mth)
        if top is not None and any(v > top for v in y if math.isfinite(v)):
            off = True
    if top is not None:
        lo = min(finite) - 3
        ax.set_ylim(lo, top)
    ax.set_xlabel(xlabel)
    ax.set_ylabel("MSE (dB, 10 log10 mean ||u - u0||^2)")
    ax.set_title(title + ("\n(LS off-scale at high noise: clipped elevations)"
                          if off else ""), fontsize=10)
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8, ncol=2)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def _plot_fig5(plt, f5, path):
    inits = f5["params"].get("inits", ["random", "ls"])
    names = {"random": "(a) random start in the cube",
             "ls": "(b) MSD-LS start",
             "conv-ls": "(c) conventional-LS start"}
    # own y scale per panel: the conventional-LS start is off by ~300 dB
    # at -10 dB (clipped elevations), which would flatten the other panels
    fig, axes = plt.subplots(1, len(inits), figsize=(4.3 * len(inits), 4.3),
                             squeeze=False)
    axes = axes[0]
    for ax, init in zip(axes, inits):
        for sd in f5["params"]["sigma2_db"]:
            rs = [r for r in f5["rows"] if r["init"] == init
                  and r["sigma2_db"] == sd]
            ax.plot([r["k"] for r in rs], [r["mse_db"] for r in rs],
                    marker="o", markersize=3,
                    label=f"sigma^2 = {sd:g} dB")
        ax.set_title(names.get(init, init), fontsize=10)
        ax.set_xlabel("CIS iterations K")
        ax.set_ylabel("MSE (dB)")
        ax.grid(True, alpha=0.3)
    axes[0].legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def _plot_noise(plt, nz, path):
    fig, ax = plt.subplots(figsize=(6.5, 4.5))
    for est in ("CIS sigma2_paper", "CIS sigma2", "MSD-WLS sigma2"):
        rs = [r for r in nz["rows"] if r["sweep"] == "sigma2"
              and r["estimator"] == est]
        (ln,) = ax.plot([r["sigma2_db"] for r in rs],
                        [r["mean_ratio"] for r in rs], marker="o",
                        label=f"{est} (mean)")
        ax.plot([r["sigma2_db"] for r in rs], [r["median_ratio"] for r in rs],
                marker=".", linestyle=":", color=ln.get_color(),
                label=f"{est} (median)")
    ax.axhline(1.0, color="k", linewidth=0.8)
    ax.set_yscale("log")
    ax.set_xlabel("true sigma^2 (dB)")
    ax.set_ylabel("estimate / true sigma^2")
    ax.set_title(f"Noise-level estimates, M = {nz['params']['m']}", fontsize=10)
    ax.grid(True, alpha=0.3, which="both")
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def _plot_nees(plt, wl, path):
    import numpy as np

    keys = [k for k in wl["nees"] if k[1] in (1, 2)]
    sds = sorted({k[0] for k in keys})
    fig, axes = plt.subplots(1, len(sds), figsize=(4.3 * len(sds), 4.0),
                             sharey=True, squeeze=False)
    x = np.linspace(0.01, 16, 300)
    pdf = np.sqrt(x / (2 * np.pi)) * np.exp(-x / 2)  # chi2(3) density
    for ax, sd in zip(axes[0], sds):
        for (s, p, mode), ne in wl["nees"].items():
            if s != sd or p != 1:
                continue
            ne = ne[np.isfinite(ne)]
            ax.hist(np.minimum(ne, 16), bins=40, range=(0, 16), density=True,
                    histtype="step", label=f"P=1, sigma {mode}")
        ax.plot(x, pdf, "k-", linewidth=1, label="chi2(3)")
        ax.set_title(f"MSD-WLS NEES, sigma^2 = {sd:g} dB", fontsize=10)
        ax.set_xlabel("NEES e^T C^-1 e (clipped at 16)")
        ax.grid(True, alpha=0.3)
    axes[0][0].legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def _write_figures(res: Dict, figdir: Path) -> Optional[List[str]]:
    plt = _mpl()
    if plt is None:
        return None
    figdir.mkdir(parents=True, exist_ok=True)
    made = []
    if "fig3" in res:
        p = res["fig3"]["params"]
        _plot_methods(plt, res["fig3"]["rows"], "sigma2_db", figdir / "fig3.png",
                      "sigma^2 (dB)", f"Fig. 3: MSE vs noise, M = {p['m']}, "
                      f"{p['trials']} trials (bars: 95% MC interval)")
        made.append("fig3.png")
    if "fig4" in res:
        p = res["fig4"]["params"]
        _plot_methods(plt, res["fig4"]["rows"], "m", figdir / "fig4.png",
                      "number of UAVs M", f"Fig. 4: MSE vs M, sigma^2 = "
                      f"{p['sigma2_db']:g} dB, {p['trials']} trials")
        made.append("fig4.png")
    if "fig5" in res:
        _plot_fig5(plt, res["fig5"], figdir / "fig5.png")
        made.append("fig5.png")
    if "noise" in res:
        _plot_noise(plt, res["noise"], figdir / "noise.png")
        made.append("noise.png")
    if "wls" in res:
        _plot_nees(plt, res["wls"], figdir / "wls_nees.png")
        made.append("wls_nees.png")
    return made


# --------------------------------------------------------------------------
# markdown

def _md_table(header: Sequence[str], rows: Sequence[Sequence]) -> str:
    def esc(c):
        return str(c).replace("|", "\\|").replace("\n", " ")
    out = ["| " + " | ".join(esc(h) for h in header) + " |",
           "|" + "|".join("---" for _ in header) + "|"]
    out += ["| " + " | ".join(esc(c) for c in r) + " |" for r in rows]
    return "\n".join(out)


def _versions() -> Dict[str, str]:
    import numpy

    import pyaoa
    v = {"python": platform.python_version(), "numpy": numpy.__version__,
         "pyaoa": getattr(pyaoa, "__version__", "unknown")}
    try:
        import scipy
        v["scipy"] = scipy.__version__
    except ImportError:
        v["scipy"] = "not installed (not needed)"
    try:
        import matplotlib
        v["matplotlib"] = matplotlib.__version__
    except ImportError:
        v["matplotlib"] = "not installed (figures skipped)"
    return v


def _machine() -> str:
    cpu = platform.processor() or platform.machine()
    try:
        with open("/proc/cpuinfo", encoding="utf-8") as f:
            for line in f:
                if line.startswith("model name"):
                    cpu = line.split(":", 1)[1].strip()
                    break
    except OSError:
        pass
    try:
        n = len(os.sched_getaffinity(0))
    except AttributeError:
        n = os.cpu_count()
    return f"{platform.system()} {platform.release()} {platform.machine()}, {cpu}, {n} usable cores"


def _methods_table(rows, xkey, xs, methods):
    idx = {(r[xkey], r["method"]): r for r in rows}
    body = []
    for mth in methods:
        cells = [mth]
        for x in xs:
            r = idx.get((x, mth))
            if r is None:
                cells.append("-")
                continue
            c = f"{_pm(r['mse_db'], r['mse_se_db'])} ({_f(r['median_db'])})"
            if r["n_fail"]:
                c += f" [{r['n_fail']} failed]"
            cells.append(c)
        body.append(cells)
    return body


def _render_md(res: Dict, claims: List[Dict], meta: Dict,
               figs: Optional[List[str]]) -> str:
    L = []
    add = L.append
    add("# Reproduction of Shi et al., 3-D AOA geometric-centre localisation")
    add("")
    add("*Generated by `pyaoa reproduce`: do not edit by hand, rerun the "
        "command. Every number below is computed by the run described in "
        "the next section; the CSVs in `data/` hold all of them.*")
    add("")
    add("## How it was produced")
    add("")
    add(f"- command: `{meta['command']}`")
    add(f"- seed: {meta['seed']}; Monte Carlo trials per point: "
        f"{meta['trials']}{' (--quick)' if meta['quick'] else ''}; "
        f"experiments: {', '.join(meta['figures'])}")
    add(f"- date (UTC): {meta['date']}")
    add(f"- machine: {meta['machine']}")
    add("- versions: " + ", ".join(f"{k} {v}" for k, v in meta["versions"].items()))
    add(f"- wall time: {meta['wall']:.1f} s in total ("
        + ", ".join(f"{k} {v:.1f} s" for k, v in res["_seconds"].items()) + ")")
    add("- every method runs on every trial (no subsampling): the slow "
        "NumPy baselines (BR-PLE, MLE) are vectorised over the batch and "
        "fit in the time budget.")
    add("- geometry (the paper's Section V): source at the origin, M UAVs "
        "uniform in a 50 x 50 x 50 cube centred on it, drawn afresh for "
        "every trial; independent real Gaussian noise of variance sigma^2 "
        "(rad^2, quoted in dB) on azimuth and elevation; noisy elevations "
        "clipped to [-pi/2, pi/2] (the core rejects |el| > pi/2). Each "
        "point has its own seeded generator "
        "`numpy.random.default_rng([seed, experiment, point])`; all methods "
        "at a point see the same trials, so differences are paired.")
    add("- MSE (dB) = 10 log10 of the mean over trials of ||u_hat - u_0||^2. "
        "`a ± b` is the estimate ± one Monte Carlo standard error (of the mean "
        "of squared errors, by the delta method in dB; for differences, of "
        "the paired difference). Values in parentheses are medians (dB). At "
        "high noise the squared errors are heavy-tailed: the means are "
        "dominated by a few outliers and the medians tell the typical case.")
    add("- methods: MSD-LS, CIS (K iterations, MSD-LS start) and MSD-WLS "
        "(P reweighting passes, noise level estimated) run in the C core. "
        "LS is the conventional *tan-form* least squares (the paper's "
        "`plane1`/`plane2` read literally; NOTES point 5). BR-PLE and the "
        "MLE (Gauss-Newton on the angle residuals, MSD-LS start) are our "
        "reconstructions of the cited works (`pyaoa/baselines.py`). CRLB = "
        "mean over trials of the trace of the bound derived from the "
        "measurement model (`pyaoa/crlb.py`, not the paper's misprinted "
        "matrix).")
    if figs is None:
        add("- figures: **not drawn** (matplotlib is not importable; "
            "`pip install matplotlib` and rerun). The data are in `data/`.")
    add("")

    add("## Claims")
    add("")
    add(_md_table(["claim", "paper", "measured", "verdict"],
                  [[c["claim"], c["statement"], c["measured"],
                    f"**{c['verdict']}**"] for c in claims]))
    add("")
    add("Criteria (fixed in `pyaoa/reproduce.py` before the measurements, "
        "never tuned toward the paper):")
    add("")
    for c in claims:
        add(f"- {c['claim']}: {c['criterion']}.")
    add("")

    f3 = res.get("fig3")
    if f3:
        p = f3["params"]
        add("## Fig. 3: MSE vs noise level")
        add("")
        if figs and "fig3.png" in figs:
            add("![Fig. 3](figures/fig3.png)")
            add("")
        add(f"M = {p['m']}, {p['trials']} trials per level; MSE dB ± SE "
            "(median). Data: `data/fig3.csv`.")
        add("")
        xs = p["sigma2_db"]
        add(_md_table(["method"] + [f"{_lvl(s)} dB" for s in xs],
                      _methods_table(f3["rows"], "sigma2_db", xs, p["methods"])))
        add("")
        idx = _fig3_index(f3)
        cr = {s: idx[(s, "CRLB")]["mse_db"] for s in xs if (s, "CRLB") in idx}
        below = [s for s in xs if (s, "MSD-LS") in idx and s in cr
                 and idx[(s, "MSD-LS")]["mse_db"] < cr[s]]
        if below:
            add(f"At sigma^2 >= {_lvl(min(below))} dB some estimators are "
                "*below* the CRLB: the bound holds for unbiased estimators "
                "under the unclipped Gaussian model, and at these noise levels "
                "(sigma up to 1 rad) the estimators are biased toward the "
                "middle of the UAV cloud and elevations are clipped, so the "
                "bound is only a reference there.")
            add("")
        add("### Conventional LS outliers: clipped elevations")
        add("")
        add("The tan-form rows carry tan(phi_m): a noisy elevation clipped to "
            "exactly +-pi/2 gives tan = 1.6e16, a row that swamps all others "
            "and throws the estimate far away (and tan(theta) near theta = "
            "+-pi/2 does the same, less extremely, on unclipped trials, which "
            "is why LS's SE is large even at low noise). Trials with at least "
            "one clipped elevation, and LS / MSD-LS MSE on them and on the "
            "others (`data/fig3_clipping.csv`):")
        add("")
        add(_md_table(["sigma^2", "trials with a clipped el", "LS MSE clipped",
                       "LS MSE unclipped (median)", "MSD-LS MSE clipped",
                       "MSD-LS MSE unclipped"],
                      [[f"{_lvl(c['sigma2_db'])} dB",
                        f"{c['clipped_trials']} / {p['trials']}",
                        _f(c.get("ls_mse_db_clipped")),
                        f"{_f(c.get('ls_mse_db_unclipped'))} "
                        f"({_f(c.get('ls_median_db_unclipped'))})",
                        _f(c.get("msd_ls_mse_db_clipped")),
                        _f(c.get("msd_ls_mse_db_unclipped"))]
                       for c in f3["clip"]]))
        add("")
        blown = [s for s in xs if (s, "LS") in idx and (s, "MSD-LS") in idx
                 and idx[(s, "LS")]["mse_db"] - idx[(s, "MSD-LS")]["mse_db"] > 50]
        add("The unit-normal planes of MSD-LS are unaffected (with a unit "
            "normal, a clipped elevation is just a plane through the UAV a "
            "bounded angle away from the true one)"
            + (f", so the huge LS MSE at sigma^2 >= {_lvl(min(blown))} dB "
               "(more than 50 dB above MSD-LS) is a property of the literal "
               "tan form, not of the data; it makes the C1 gain meaningless "
               "there" if blown else "")
            + ". The method is not patched: it is the literal baseline.")
        add("")

    f4 = res.get("fig4")
    if f4:
        p = f4["params"]
        add("## Fig. 4: MSE vs number of UAVs")
        add("")
        if figs and "fig4.png" in figs:
            add("![Fig. 4](figures/fig4.png)")
            add("")
        add(f"sigma^2 = {p['sigma2_db']:g} dB, {p['trials']} trials per M. "
            "Data: `data/fig4.csv`.")
        add("")
        xs = p["m_values"]
        add(_md_table(["method"] + [f"M={m}" for m in xs],
                      _methods_table(f4["rows"], "m", xs, p["methods"])))
        add("")

    f5 = res.get("fig5")
    if f5:
        p = f5["params"]
        add("## Fig. 5: CIS convergence")
        add("")
        if figs and "fig5.png" in figs:
            add("![Fig. 5](figures/fig5.png)")
            add("")
        add(f"M = {p['m']}, {p['trials']} trials, K = 0..{p['iterations']}; "
            "(a) start uniform in the cube, (b) MSD-LS start (the NOTES' "
            "\"LS init\"), (c) conventional-LS start (what the paper's text "
            "names for Fig. 5(b)). Data: `data/fig5.csv`, "
            "`data/fig5_summary.csv`.")
        add("")
        kl = p["iterations"]
        add(_md_table(
            ["sigma^2", "(a) rate K0->K1 (dB/it)",
             f"(a) mean rate K0->K{p['slope_points']}",
             f"(a) - (b) at K={kl} (dB)", "(a) trials converged",
             f"(b) K to within {C6_TOL:g} dB", "(b) K=0 (MSD-LS)",
             f"(b) K={kl}", f"(c) K to within {C6_TOL:g} dB", "failures"],
            [[f"{_lvl(s['sigma2_db'])} dB",
              _pm(s["slope_initial_db"], s["slope_initial_se_db"]),
              _f(s["slope_mean_db"]),
              _pm(s["random_gap_db"], s["random_gap_se_db"]),
              f"{100 * s['converged_fraction']:.1f} %",
              s["ls_k_within_0p1"] if s["ls_k_within_0p1"] is not None else f">{kl}",
              _f(s["ls_k0_db"]), _f(s["ls_klast_db"]),
              s["convls_k_within_0p1"] if s.get("convls_k_within_0p1") is not None else f">{kl}",
              s["n_fail"]] for s in f5["summary"]]))
        add("")
        summ = f5["summary"]
        worse = [s for s in summ if s["ls_gain_db"] < 0]
        if worse:
            add("**Finding.** The CIS iteration does not improve on its MSD-LS "
                "start: the MSE *grows* with K and settles "
                + ", ".join(f"{_f(-s['ls_gain_db'])} dB" for s in worse)
                + " above MSD-LS (at "
                + ", ".join(f"{_lvl(s['sigma2_db'])}" for s in worse)
                + " dB). Eliminating r (its optimum is the mean of the |a.u - "
                "b|) shows what CIS minimises: sum (|a.u - b| - mean)^2, the "
                "*spread* of the absolute plane distances, not their size "
                "(MSD-LS). At the source the distances are the angle errors "
                "times each UAV's range, which are far from equal, so the "
                "point equidistant from all planes is a worse estimate than "
                "the point closest to them.")
            add("")
        rates = [s["slope_initial_db"] for s in summ
                 if math.isfinite(s["slope_initial_db"])]
        if rates:
            r = sum(rates) / len(rates)
            add(f"From the random start the MSE falls by {_f(r)} dB per "
                f"iteration at first (mean over the levels; the paper says "
                f"{C5_RATE:g}), i.e. the error distance shrinks by a factor "
                f"{10 ** (-r / 20):.2f} per iteration, about the same at every "
                f"noise level; after K = {kl} the random start is still "
                + ", ".join(f"{_f(s['random_gap_db'])}" for s in summ)
                + " dB above the LS start, with "
                + ", ".join(f"{100 * s['converged_fraction']:.0f} %" for s in summ)
                + " of the trials at the same point.")
            add("")

    nz = res.get("noise")
    if nz:
        p = nz["params"]
        add("## Noise-level estimate (C7)")
        add("")
        if figs and "noise.png" in figs:
            add("![noise](figures/noise.png)")
            add("")
        add(f"Ratio estimate / true sigma^2, M = {p['m']}, {p['trials']} "
            f"trials per level; CIS with K = {p['cis_iterations']}, MSD-WLS "
            f"with P = {p['wls_passes']}. Mean ± SE (median). Data: "
            "`data/noise.csv`.")
        add("")
        rs = [r for r in nz["rows"] if r["sweep"] == "sigma2"]
        ests = ["CIS sigma2_paper", "CIS sigma2", "MSD-WLS sigma2"]
        idx = {(r["sigma2_db"], r["estimator"]): r for r in rs}
        xs = p["sigma2_db"]
        add(_md_table(["estimator"] + [f"{_lvl(s)} dB" for s in xs],
                      [[e] + [f"{_pm(idx[(s, e)]['mean_ratio'], idx[(s, e)]['mean_ratio_se'], 3)}"
                              f" ({_f(idx[(s, e)]['median_ratio'], 3)})"
                              + (f" [{idx[(s, e)]['n_fail']} failed]" if idx[(s, e)]['n_fail'] else "")
                              for s in xs] for e in ests]))
        add("")
        ms = [r for r in nz["rows"] if r["sweep"] == "m"
              and r["estimator"] == "CIS sigma2_paper"]
        if ms:
            add(f"The paper's estimator against M (sigma^2 = "
                f"{p['m_sigma2_db']:g} dB): "
                + "; ".join(f"M = {r['m']}: {_pm(r['mean_ratio'], r['mean_ratio_se'], 2)}"
                            f" (ratio / M = {r['mean_ratio'] / r['m']:.2f})"
                            for r in ms) + ".")
            add("")
        add("**Finding.** The paper's `sigma2`, implemented as printed, is not "
            "an estimate of sigma^2: it divides the square of a sum of "
            "absolute plane distances by a sum of squared ranges, so it "
            "grows with the number of planes (the ratio above, roughly "
            "proportional to M) and also drops the sqrt(2/pi) of E|n| "
            "(NOTES point 2). The consistent estimator (`CISResult.sigma2`, "
            "from the MSD-LS residuals with each plane's distance scaled by "
            "its range) is within a few per cent of the truth at low noise; "
            "MSD-WLS's `sigma2` (weighted residual variance, 2M - 3 degrees "
            "of freedom) likewise. Both fall below the truth at high noise "
            "(sigma^2 >= -10 dB: clipping and the small-angle model break "
            "down). For a user: read `sigma2`, never `sigma2_paper`.")
        add("")

    wl = res.get("wls")
    if wl:
        p = wl["params"]
        add("## MSD-WLS: efficiency and covariance calibration")
        add("")
        add(f"M = {p['m']}, {p['trials']} trials per level; the same trials "
            "for every P and both sigma modes (\"estimated\": `sigma=None`, "
            "noise level from the residuals; \"true\": `sigma=(s, s)` given; "
            "the position is the same, only the covariance differs). P = 0 "
            "is MSD-LS with its sandwich covariance. Data: `data/wls.csv`, "
            "`data/wls_nees_hist.csv`.")
        add("")
        add(f"Targets: MSE within {WLS_GAP_TARGET:g} dB of the CRLB with "
            f"P <= 2; mean NEES within {100 * WLS_NEES_TOL:g} % of 3 at "
            f"sigma^2 <= {WLS_NEES_MAX_DB:g} dB; the fraction of NEES above "
            f"the chi2(3) 95 % quantile {E.CHI2_3_Q95:.3f} near 0.05. A "
            "target is *met* if the whole 95 % Monte Carlo interval "
            "(± 1.96 SE) is inside it, *not met* if the whole interval is "
            "outside, and *unresolved* (at this trial count) otherwise.")
        add("")

        def status(lo, hi, a, b):
            if lo >= a and hi <= b:
                return "met"
            if hi < a or lo > b:
                return "not met"
            return "unresolved"
        body = []
        for r in wl["rows"]:
            if r["sigma_mode"] != "estimated":
                continue
            g, se = r["gap_db"], r["gap_se_db"]
            if r["passes"] >= 1:
                pt = "yes" if g <= WLS_GAP_TARGET else "no"
                t = status(g - 1.96 * se, g + 1.96 * se, -math.inf,
                           WLS_GAP_TARGET)
            else:
                pt, t = "-", "-"
            body.append([f"{_lvl(r['sigma2_db'])} dB", r["passes"],
                         f"{_pm(r['mse_db'], r['mse_se_db'])} "
                         f"({_f(r['median_db'])})", _f(r["crlb_db"]),
                         _pm(g, se, 3), pt, t, r["n_fail"]])
        add(_md_table(["sigma^2", "P", "MSE dB (median)", "CRLB dB",
                       "MSE - CRLB (dB)", f"point <= {WLS_GAP_TARGET:g} dB",
                       "95 % interval", "failures"], body))
        add("")
        body = []
        for r in wl["rows"]:
            m, se = r["nees_mean"], r["nees_se"]
            if r["sigma2_db"] <= WLS_NEES_MAX_DB:
                lo, hi = 3 * (1 - WLS_NEES_TOL), 3 * (1 + WLS_NEES_TOL)
                pt = "yes" if lo <= m <= hi else "no"
                t = status(m - 1.96 * se, m + 1.96 * se, lo, hi)
            else:
                pt, t = "-", "-"
            body.append([f"{_lvl(r['sigma2_db'])} dB", r["passes"],
                         r["sigma_mode"], _f(r["trace_db"]),
                         _f(r["mse_db"]), _f(r["trace_ratio"], 3),
                         _pm(m, se, 3), _f(r["nees_ref_mean"], 3), pt, t,
                         _f(r["nees_median"], 2),
                         _pm(r["nees_frac_q95"], r["nees_frac_q95_se"], 3),
                         _f(r["nees_ref_frac_q95"], 3)])
        add(_md_table(["sigma^2", "P", "sigma", "mean trace C (dB)",
                       "empirical MSE (dB)", "trace / MSE", "mean NEES",
                       "calibrated ref.", "point within 10 % of 3",
                       "95 % interval", "median NEES (chi2(3): 2.37)",
                       f"frac NEES > {E.CHI2_3_Q95:.3f}", "calibrated ref."],
                      body))
        add("")
        d2 = 2 * p["m"] - 3
        add("\"Calibrated ref.\" is what an exactly calibrated estimator "
            "gives: with sigma given, NEES ~ chi2(3) (mean 3, 5 % above "
            f"{E.CHI2_3_Q95:.3f}); with sigma estimated from the {d2} residual "
            f"degrees of freedom, NEES / 3 ~ F(3, {d2}) (mean "
            f"{3 * d2 / (d2 - 2):.3f}), so part of the excess over 3 in the "
            "\"estimated\" rows is the price of not knowing sigma, not a "
            "miscalibration. P = 0 is MSD-LS with its sandwich covariance "
            "(the covariance of an unweighted fit); with sigma estimated, "
            "its weighted residual variance is evaluated at the unweighted "
            "MSD-LS point, not at the weighted minimiser, so it overestimates "
            "sigma^2 (trace / MSE > 1) and its NEES is below the reference.")
        add("")
        if figs and "wls_nees.png" in figs:
            add("![NEES](figures/wls_nees.png)")
            add("")
        hs = [h for h in wl["hist"] if h["passes"] == 1]
        keys = []
        for h in hs:
            k = (h["sigma2_db"], h["sigma_mode"])
            if k not in keys:
                keys.append(k)
        if keys:
            bins = [h for h in hs if (h["sigma2_db"], h["sigma_mode"]) == keys[0]]
            add("NEES distribution, P = 1: fraction of trials per bin; the "
                "bins are chi2(3) quantiles, so the expected fractions are "
                "the chi2(3) probabilities in the first row.")
            add("")
            head = ["sigma^2, sigma"] + [
                f"[{_f(b['bin_lo'])}, {_f(b['bin_hi'])})" for b in bins]
            body = [["chi2(3)"] + [_f(b["expected"], 3) for b in bins]]
            for k in keys:
                bs = [h for h in hs if (h["sigma2_db"], h["sigma_mode"]) == k]
                body.append([f"{_lvl(k[0])} dB, {k[1]}"]
                            + [_f(b["fraction"], 3) for b in bs])
            add(_md_table(head, body))
            add("")

    tm = res.get("timing")
    if tm:
        p = tm["params"]
        add("## Timing (same run)")
        add("")
        add(f"Wall time per 1000 solves, best of {p['repeats']} runs of one "
            f"batch of {p['trials']} cases, M = {p['m']}, sigma^2 = "
            f"{p['sigma2_db']:g} dB, on the machine above. MSD-LS, CIS and "
            "MSD-WLS are the C core (one call for the batch); LS, BR-PLE and "
            "the MLE are vectorised NumPy, so the ratios mix implementations "
            "and indicate complexity only. Benchmarks proper: "
            "`python -m pyaoa bench`. Data: `data/timing.csv`.")
        add("")
        add(_md_table(["method", "ms per 1000 solves", "MSE dB (same batch)",
                       "failures"],
                      [[r["method"], _f(1000 * r["seconds_per_1000"], 2),
                        _pm(r["mse_db"], r["mse_se_db"]), r["n_fail"]]
                       for r in tm["rows"]]))
        add("")
        by = {r["method"]: r for r in tm["rows"]}
        if "MLE" in by and "MSD-WLS P=1" in by:
            a, b = by["MLE"], by["MSD-WLS P=1"]
            add(f"MSD-WLS (P=1) vs MLE at equal accuracy: MSE "
                f"{_f(b['mse_db'])} vs {_f(a['mse_db'])} dB on the same "
                f"trials (difference {_f(b['mse_db'] - a['mse_db'])} dB), "
                f"MSD-WLS {a['seconds_per_1000'] / b['seconds_per_1000']:.0f}"
                " times faster.")
            add("")

    add(_recommendation(res))
    add(_failures(res))
    return "\n".join(L).rstrip() + "\n"


def _recommendation(res: Dict) -> str:
    L = ["## Recommendation per use case", ""]
    f3, tm = res.get("fig3"), res.get("timing")
    if not f3:
        L += ["(needs --figure fig3 for the evidence)", ""]
        return "\n".join(L)
    lv = f3["params"]["sigma2_db"]
    idx = _fig3_index(f3)
    have = all((s, m) in idx for s in lv for m in
               ("CRLB", "MSD-LS", "MLE", "MSD-WLS P=1", "MSD-WLS P=2"))
    if not have:
        L += ["(needs the MSD-LS, MLE and MSD-WLS rows of Fig. 3)", ""]
        return "\n".join(L)
    gap = {m: {s: _pair(f3, s, m, "CRLB") for s in lv}
           for m in ("MSD-LS", "MLE", "MSD-WLS P=1", "MSD-WLS P=2")}
    L.append("Evidence, MSE minus CRLB (dB, Fig. 3 trials, ± SE):")
    L.append("")
    L.append(_md_table(["method"] + [f"{_lvl(s)} dB" for s in lv],
                       [[m] + [_pm(*gap[m][s]) for s in lv] for m in gap]))
    L.append("")
    low = [s for s in lv if s <= -20]
    high = [s for s in lv if s >= -10]
    txt = []
    if low:
        w = max(gap["MSD-WLS P=1"][s][0] for s in low)
        ls_ = [gap["MSD-LS"][s][0] for s in low]
        txt.append(f"at sigma^2 <= -20 dB MSD-WLS P=1 is at most {_f(w)} dB "
                   f"above the CRLB, where MSD-LS is {_f(min(ls_))} to "
                   f"{_f(max(ls_))} dB above it")
        d12 = [_pair(f3, s, "MSD-WLS P=2", "MSD-WLS P=1")[0] for s in low]
        txt.append(f"P = 2 changes the MSE by {_f(min(d12))} to "
                   f"{_f(max(d12))} dB there")
    if high:
        d12h = {s: _pair(f3, s, "MSD-WLS P=2", "MSD-WLS P=1") for s in high}
        txt.append("and by " + ", ".join(
            f"{_pm(*d12h[s])} dB at {_lvl(s)} dB" for s in high))
        dm = {s: _pair(f3, s, "MSD-WLS P=1", "MLE") for s in high}
        txt.append("MSD-WLS P=1 minus MLE at high noise: " + ", ".join(
            f"{_pm(*dm[s])} dB at {_lvl(s)} dB" for s in high))
    cost = ""
    if tm:
        by = {r["method"]: r["seconds_per_1000"] for r in tm["rows"]}
        names = [m for m in ("MSD-LS", "MSD-WLS P=1", "CIS K=3", "MLE")
                 if m in by]
        cost = ("Cost per solve (timing section): " + ", ".join(
            f"{m} {1000 * by[m]:.2f} us" for m in names) + ".")
    L.append("Measured: " + "; ".join(txt) + ". " + cost)
    L.append("")
    L += [
        "- **Firmware (on a UAV or a small ground node, float32, fixed "
        "cost):** MSD-WLS with P = 1: one MSD-LS solve plus one reweighted "
        "3x3 solve, O(M), no data-dependent iteration count, and it also "
        "returns a covariance and a noise-level estimate. At low noise it "
        "removes MSD-LS's excess over the bound (above). CIS is not "
        "recommended: it costs more than MSD-LS and is worse than its own "
        "MSD-LS start (Fig. 5). P = 2 is not worth its cost (the P=2 vs "
        "P=1 figures above).",
        "- **Ground station (tracking filter, CPU to spare):** MSD-WLS P = 1 "
        "as the measurement and its `covariance` as the measurement-noise "
        "matrix of the filter update (calibration: the NEES table; pass the "
        "known `sigma` when the sensors are calibrated, since the estimated "
        "noise level makes the NEES F-distributed, slightly heavier-tailed "
        "than chi2(3)). If the bearing noise is large (sigma^2 >= -10 dB), "
        "Gauss-Newton MLE iterations started from MSD-WLS buy the "
        "difference shown above (MSD-WLS P=1 minus MLE) at the MLE's cost; "
        "at the highest noise, where all methods are biased, check the "
        "table before assuming the MLE is better.",
        "- Never use the paper's `sigma2_paper` as a noise level "
        "(`CISResult.sigma2` or `WLSResult.sigma2` instead).",
        "",
    ]
    return "\n".join(L)


def _failures(res: Dict) -> str:
    L = ["## Failures and flagged cases", "",
         "A failure is a trial whose estimate is not finite (non-zero core "
         "status with `on_error=\"nan\"`, or NaN/inf from a baseline); it is "
         "excluded from that method's statistics and counted here. Flagged: "
         "BR-PLE trials whose bias-reduction step was rejected (the WLS stage "
         "is returned), MLE trials that used all 50 Gauss-Newton iterations.",
         ""]
    body = []
    for exp in ("fig3", "fig4"):
        r = res.get(exp)
        if not r:
            continue
        agg = {}
        for row in r["rows"]:
            a = agg.setdefault(row["method"], [0, 0, 0])
            a[0] += row["trials"]
            a[1] += row["n_fail"]
            a[2] += row["flagged"]
        for mth, (n, fl, fg) in agg.items():
            body.append([exp, mth, n, fl, fg])
    for exp, key in (("fig5", "n_fail"),):
        r = res.get(exp)
        if r:
            n = sum(row["trials"] for row in r["rows"])
            body.append([exp, "CIS (all K, all starts)", n,
                         sum(row["n_fail"] for row in r["rows"]), 0])
    if res.get("noise"):
        r = res["noise"]
        for e in ("CIS sigma2_paper", "MSD-WLS sigma2"):
            rs = [x for x in r["rows"] if x["estimator"] == e]
            body.append(["noise", e.split()[0], sum(x["trials"] for x in rs),
                         sum(x["n_fail"] for x in rs), 0])
    if res.get("wls"):
        rs = res["wls"]["rows"]
        body.append(["wls", "MSD-WLS (all P, both modes)",
                     sum(x["trials"] for x in rs),
                     sum(x["n_fail"] for x in rs), 0])
    if body:
        L.append(_md_table(["experiment", "method", "trials", "failures",
                            "flagged"], body))
        L.append("")
    return "\n".join(L)


# --------------------------------------------------------------------------
# the subcommand

def default_out_dir(cwd: Optional[Path] = None) -> Path:
    """``docs`` inside the repository root (a ``docs/`` directory and a
    ``pyproject.toml`` in ``cwd``), else ``./aoa-reproduction``."""
    cwd = Path.cwd() if cwd is None else Path(cwd)
    if (cwd / "docs").is_dir() and (cwd / "pyproject.toml").is_file():
        return cwd / "docs"
    return cwd / "aoa-reproduction"


def write_outputs(res: Dict, out: Path, meta: Dict,
                  progress=None) -> Dict[str, object]:
    """Write CSVs, figures and REPRODUCTION.md into ``out``; returns
    ``{"claims", "csv": [names], "figures": [names] or None, "markdown"}``."""
    progress = progress or (lambda _m: None)
    out = Path(out)
    data = out / "data"
    data.mkdir(parents=True, exist_ok=True)
    claims = evaluate_claims(res)
    tables = _csv_tables(res, claims)
    for name, rows in tables.items():
        _write_csv(data / name, rows)
    progress(f"wrote {len(tables)} CSV files into {data}")
    figs = _write_figures(res, out / "figures")
    progress("figures: " + (f"{len(figs)} PNG files into {out / 'figures'}"
                            if figs is not None else
                            "skipped (matplotlib not importable)"))
    md = _render_md(res, claims, meta, figs)
    # A partial run (--figure X) must not replace the full report.
    figures = meta.get("figures", list(FIGURES))
    name = ("REPRODUCTION.md" if set(figures) >= set(FIGURES)
            else "REPRODUCTION-" + "-".join(figures) + ".md")
    (out / name).write_text(md, encoding="utf-8")
    progress(f"wrote {out / name}")
    return {"claims": claims, "csv": sorted(tables), "figures": figs,
            "markdown": out / name}


def _positive_int(s: str) -> int:
    try:
        v = int(s)
    except ValueError:
        raise argparse.ArgumentTypeError(f"not an integer: {s!r}") from None
    if v < 2:
        raise argparse.ArgumentTypeError(f"must be >= 2, got {v}")
    return v


def _setup(p: argparse.ArgumentParser) -> None:
    p.add_argument("--trials", type=_positive_int, default=None, metavar="N",
                   help=f"Monte Carlo trials per point (default "
                   f"{E.DEFAULT_TRIALS}, the paper's; {QUICK_TRIALS} with "
                   "--quick)")
    p.add_argument("--figure", choices=FIGURES + ("all",), default="all",
                   help="which experiment to run (default all)")
    p.add_argument("--out", metavar="DIR", default=None,
                   help="output directory (default: docs when run from the "
                   "repository root, else ./aoa-reproduction)")
    p.add_argument("--seed", type=int, default=1, metavar="S",
                   help="base seed of every experiment's generators "
                   "(default 1)")
    p.add_argument("--quick", action="store_true",
                   help=f"small run ({QUICK_TRIALS} trials per point) to "
                   "check the pipeline; not for conclusions")


def _check_core() -> None:
    import pyaoa

    if getattr(pyaoa, "_CORE_IMPORT_ERROR", None) is not None:
        raise CLIError(
            "pyaoa was imported without its compiled extension (from "
            f"{Path(pyaoa.__file__).parent}); install it first: 'pip install .'",
            1)


def _run(args: argparse.Namespace) -> int:
    _check_core()
    t0 = time.perf_counter()
    progress = _progress_printer(t0)
    trials = args.trials if args.trials is not None else (
        QUICK_TRIALS if args.quick else E.DEFAULT_TRIALS)
    figures = list(FIGURES) if args.figure == "all" else [args.figure]
    out = Path(args.out) if args.out else default_out_dir()
    cmd = ["python -m pyaoa", "reproduce"]
    if args.trials is not None:
        cmd += ["--trials", str(args.trials)]
    if args.figure != "all":
        cmd += ["--figure", args.figure]
    if args.out:
        cmd += ["--out", args.out]
    if args.seed != 1:
        cmd += ["--seed", str(args.seed)]
    if args.quick:
        cmd += ["--quick"]
    progress(f"reproduce: {', '.join(figures)}; {trials} trials per point; "
             f"seed {args.seed}; output {out}")
    res = run_experiments(figures, trials, args.seed, progress)
    meta = {"command": " ".join(cmd), "seed": args.seed, "trials": trials,
            "quick": bool(args.quick), "figures": figures,
            "date": datetime.datetime.now(datetime.timezone.utc)
            .strftime("%Y-%m-%d %H:%M UTC"),
            "machine": _machine(), "versions": _versions(),
            "wall": time.perf_counter() - t0}
    written = write_outputs(res, out, meta, progress)
    for c in written["claims"]:
        print(f"{c['claim']}: {c['verdict']}")
    progress(f"done in {time.perf_counter() - t0:.1f} s")
    return 0


add_subcommand("reproduce", "rerun the paper's simulations (Figs. 3-5, noise "
               "estimate, MSD-WLS evidence) and write CSVs, figures and "
               "REPRODUCTION.md with the claims table", _setup, _run)
