"""REPRODUCTION.md: the measured facts of a run, poured into its template.

The prose lives in ``docs/templates/REPRODUCTION.md.in``; this module only
computes what the prose refers to (numbers, tables, which paragraphs
apply) and renders it with ``docs/mdrender.py``.

The template is :class:`string.Template` text plus conditional blocks, one
marker per line::

    <!-- if NAME -->        kept when facts[NAME] is true
    <!-- if not NAME -->    kept when facts[NAME] is false
    <!-- endif -->

Blocks nest.  A block's ``$placeholders`` need facts only when it is kept,
so a partial run (``--figure noise``) renders without the other sections'
numbers.  A name missing from the facts is an error, never a silent gap.
"""

from __future__ import annotations

import math
import re
from typing import Dict, List, Optional

from . import claims as C
from .engine import CHUNK_TRIALS
from .integrity_report import integrity_facts
from .tracking_report import tracking_facts
from .rare_report import rare_facts
from .methods import MLE_MAX_ITER
from .paths import mdrender
from .stats import CHI2_3_Q95
from .textfmt import f as _f, lvl as _lvl, pm as _pm

__all__ = ["TEMPLATE", "facts", "render", "strip_blocks",
           "WLS_GAP_TARGET", "WLS_NEES_TOL", "WLS_NEES_MAX_DB"]

#: the template file, under docs/templates/
TEMPLATE = "REPRODUCTION.md.in"

WLS_GAP_TARGET = 0.1  # MSD-WLS: MSE within 0.1 dB of the CRLB (P <= 2)
WLS_NEES_TOL, WLS_NEES_MAX_DB = 0.10, -20.0  # mean NEES within 10 % of 3

_MARK = re.compile(r"^<!-- (if|if not|endif)(?: (\w+))? -->$")


def strip_blocks(text: str, flags: Dict) -> str:
    """Drop the conditional blocks whose condition is false, and the marker
    lines; see the module docstring for the syntax."""
    out, stack = [], []
    for n, line in enumerate(text.split("\n"), start=1):
        m = _MARK.match(line)
        if m is None:
            if all(stack):
                out.append(line)
            continue
        kind, name = m.groups()
        if kind == "endif":
            if not stack:
                raise ValueError(f"template line {n}: endif without if")
            stack.pop()
            continue
        if not all(stack):  # inside a dropped block: its facts may be absent
            stack.append(False)
            continue
        if name not in flags:
            raise KeyError(f"template line {n}: no fact {name!r}")
        stack.append(bool(flags[name]) == (kind == "if"))
    if stack:
        raise ValueError("template: an if block is not closed")
    return "\n".join(out)


# --------------------------------------------------------------------------
# the facts of each section

def _meta_facts(res: Dict, claims: List[Dict], meta: Dict,
                figs: Optional[List[str]]) -> Dict:
    return {
        "command": meta["command"], "seed": meta["seed"],
        "trials": meta["trials"],
        "quick_tag": " (--quick)" if meta["quick"] else "",
        "experiments": ", ".join(meta["figures"]),
        "date": meta["date"], "machine": meta["machine"],
        "versions": ", ".join(f"{k} {v}" for k, v in meta["versions"].items()),
        "wall_total": f"{meta['wall']:.1f}",
        "scheduler": meta.get("scheduler", "serial (1 worker)"),
        "chunk_trials": CHUNK_TRIALS,
        "wall_parts": ", ".join(f"{k} {v:.1f} s"
                                for k, v in res["_seconds"].items()),
        "no_figures": figs is None,
        "claims_table": mdrender.table(
            ["claim", "paper", "measured", "verdict"],
            [[c["claim"], c["statement"], c["measured"], f"**{c['verdict']}**"]
             for c in claims]),
        "criteria": "\n".join(f"- {c['claim']}: {c['criterion']}."
                              for c in claims),
        "chi2_q95": f"{CHI2_3_Q95:.3f}", "mle_max_iter": MLE_MAX_ITER,
    }


def _figure_facts(figs: Optional[List[str]], exp: str, stem: str,
                  alt: str) -> Dict:
    """``<exp>_drawn`` and ``<exp>_figure``: the figure as a markdown image
    (PNG, else SVG) or, drawn only as PDF, a link to it."""
    drawn = [f for f in figs or [] if f.rsplit(".", 1)[0] == stem]
    img = [f for ext in ("png", "svg") for f in drawn if f.endswith("." + ext)]
    if img:
        md = f"![{alt}](figures/{img[0]})"
    else:
        md = ", ".join(f"[{alt} ({f.rsplit('.', 1)[1].upper()})](figures/{f})"
                       for f in drawn)
    return {f"{exp}_drawn": bool(drawn), f"{exp}_figure": md}


def _methods_table(rows, xkey, xs, methods, head) -> str:
    """MSE dB ± SE (median) of each method at each x, failures noted."""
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
    return mdrender.table(["method"] + [head(x) for x in xs], body)


def _past_pole_table(f3) -> str:
    return mdrender.table(
        ["sigma^2", "trials with an el past the pole",
         "elevations past the pole", "max abs(el) (rad)",
         "max abs(tan el)", "LS MSE past-pole trials (median)",
         "LS MSE other trials (median)", "MSD-LS MSE past-pole trials",
         "MSD-LS MSE other trials"],
        [[f"{_lvl(c['sigma2_db'])} dB",
          f"{c['past_pole_trials']} / {f3['params']['trials']}",
          f"{c['past_pole_elevations']} / "
          f"{f3['params']['trials'] * f3['params']['m']}",
          f"{c['max_abs_el']:.3f}", f"{c['max_abs_tan_el']:.3g}",
          f"{_f(c.get('ls_mse_db_past_pole'))} "
          f"({_f(c.get('ls_median_db_past_pole'))})",
          f"{_f(c.get('ls_mse_db_other'))} "
          f"({_f(c.get('ls_median_db_other'))})",
          _f(c.get("msd_ls_mse_db_past_pole")),
          _f(c.get("msd_ls_mse_db_other"))] for c in f3["past_pole"]])


def _pole_gap(f3, tag: str) -> str:
    """Range over the levels of (MSE on the trials with a past-pole
    elevation) - (MSE on the others), dB, for ``tag`` ("ls", "msd_ls")."""
    d = [c[f"{tag}_mse_db_past_pole"] - c[f"{tag}_mse_db_other"]
         for c in f3["past_pole"] if f"{tag}_mse_db_other" in c]
    d = [x for x in d if math.isfinite(x)]
    if not d:
        return "-"
    return f"{min(d):+.1f} to {max(d):+.1f}" if len(d) > 1 else f"{d[0]:+.1f}"


def _fig3_facts(f3, figs) -> Dict:
    p = f3["params"]
    xs = p["sigma2_db"]
    idx = {(r["sigma2_db"], r["method"]): r["mse_db"] for r in f3["rows"]}
    below = [s for s in xs if (s, "MSD-LS") in idx and (s, "CRLB") in idx
             and idx[(s, "MSD-LS")] < idx[(s, "CRLB")]]
    blown = [s for s in xs if (s, "LS") in idx and (s, "MSD-LS") in idx
             and idx[(s, "LS")] - idx[(s, "MSD-LS")] > 50]
    return {
        **_figure_facts(figs, "fig3", "fig3", "Fig. 3"),
        "fig3_m": p["m"], "fig3_trials": p["trials"],
        "fig3_table": _methods_table(f3["rows"], "sigma2_db", xs,
                                     p["methods"], lambda s: f"{_lvl(s)} dB"),
        "fig3_below": bool(below),
        "fig3_below_from": _lvl(min(below)) if below else "",
        "fig3_past_pole_table": _past_pole_table(f3),
        "fig3_wrapped": sum(c["wrapped_elevations"] for c in f3["past_pole"]),
        "fig3_max_el": f"{max(c['max_abs_el'] for c in f3['past_pole']):.2f}",
        "fig3_ls_pole_gap": _pole_gap(f3, "ls"),
        "fig3_msd_pole_gap": _pole_gap(f3, "msd_ls"),
        "fig3_blown": bool(blown),
        "fig3_blown_from": _lvl(min(blown)) if blown else "",
    }


def _fig4_facts(f4, figs) -> Dict:
    p = f4["params"]
    return {
        **_figure_facts(figs, "fig4", "fig4", "Fig. 4"),
        "fig4_sigma2_db": f"{p['sigma2_db']:g}", "fig4_trials": p["trials"],
        "fig4_table": _methods_table(f4["rows"], "m", p["m_values"],
                                     p["methods"], lambda m: f"M={m}"),
    }


def _fig5_table(f5) -> str:
    p = f5["params"]
    kl = p["iterations"]
    return mdrender.table(
        ["sigma^2", "(a) rate K0->K1 (dB/it)",
         f"(a) mean rate K0->K{p['slope_points']}",
         f"(a) - (b) at K={kl} (dB)", "(a) trials converged",
         f"(b) K to within {C.C6_TOL:g} dB", "(b) K=0 (MSD-LS)",
         f"(b) K={kl}", f"(c) K to within {C.C6_TOL:g} dB", "failures"],
        [[f"{_lvl(s['sigma2_db'])} dB",
          _pm(s["slope_initial_db"], s["slope_initial_se_db"]),
          _f(s["slope_mean_db"]),
          _pm(s["random_gap_db"], s["random_gap_se_db"]),
          f"{100 * s['converged_fraction']:.1f} %",
          C.k_needed(s["ls_k_within_0p1"], kl),
          _f(s["ls_k0_db"]), _f(s["ls_klast_db"]),
          C.k_needed(s.get("convls_k_within_0p1"), kl),
          s["n_fail"]] for s in f5["summary"]])


def _fig5_facts(f5, figs) -> Dict:
    p, summ = f5["params"], f5["summary"]
    worse = [s for s in summ if s["ls_gain_db"] < 0]
    rates = [s["slope_initial_db"] for s in summ
             if math.isfinite(s["slope_initial_db"])]
    r = sum(rates) / len(rates) if rates else float("nan")
    return {
        **_figure_facts(figs, "fig5", "fig5", "Fig. 5"),
        "fig5_m": p["m"], "fig5_trials": p["trials"],
        "fig5_klast": p["iterations"], "fig5_table": _fig5_table(f5),
        "fig5_worse": bool(worse),
        "fig5_worse_db": ", ".join(f"{_f(-s['ls_gain_db'])} dB" for s in worse),
        "fig5_worse_levels": ", ".join(_lvl(s["sigma2_db"]) for s in worse),
        "fig5_rates": bool(rates), "fig5_rate": _f(r),
        "fig5_paper_rate": f"{C.C5_RATE:g}",
        "fig5_shrink": f"{10 ** (-r / 20):.2f}" if rates else "",
        "fig5_random_gaps": ", ".join(_f(s["random_gap_db"]) for s in summ),
        "fig5_converged": ", ".join(f"{100 * s['converged_fraction']:.0f} %"
                                    for s in summ),
    }


_NOISE_ESTIMATORS = ("CIS sigma2_paper", "CIS sigma2", "MSD-WLS sigma2")


def _ratio_cell(r) -> str:
    c = (f"{_pm(r['mean_ratio'], r['mean_ratio_se'], 3)}"
         f" ({_f(r['median_ratio'], 3)})")
    return c + (f" [{r['n_fail']} failed]" if r["n_fail"] else "")


def _noise_facts(nz, figs) -> Dict:
    p = nz["params"]
    xs = p["sigma2_db"]
    idx = {(r["sigma2_db"], r["estimator"]): r for r in nz["rows"]
           if r["sweep"] == "sigma2"}
    ms = [r for r in nz["rows"] if r["sweep"] == "m"
          and r["estimator"] == "CIS sigma2_paper"]
    return {
        **_figure_facts(figs, "noise", "noise", "noise"),
        "noise_m": p["m"], "noise_trials": p["trials"],
        "noise_cis_iterations": p["cis_iterations"],
        "noise_wls_passes": p["wls_passes"],
        "noise_table": mdrender.table(
            ["estimator"] + [f"{_lvl(s)} dB" for s in xs],
            [[e] + [_ratio_cell(idx[(s, e)]) for s in xs]
             for e in _NOISE_ESTIMATORS]),
        "noise_m_sigma2_db": f"{p['m_sigma2_db']:g}",
        "noise_caption": _noise_caption(nz),
        "noise_m_sweep": "; ".join(
            f"M = {r['m']}: {_pm(r['mean_ratio'], r['mean_ratio_se'], 2)}"
            f" (ratio / M = {r['mean_ratio'] / r['m']:.2f})" for r in ms),
    }


def _noise_caption(nz) -> str:
    p = nz["params"]
    with_m = any(r["sweep"] == "m" for r in nz["rows"])
    where = (f"(a) against the noise level at M = {p['m']} UAVs, (b) against "
             f"the number of UAVs M at sigma^2 = {p['m_sigma2_db']:g} dB re 1 "
             "rad^2" if with_m else
             f"against the noise level at M = {p['m']} UAVs")
    return (f"Noise-level estimates over the true sigma^2 (log scale), {where}"
            f"; {p['trials']} trials per point. Filled markers: the mean; "
            "hollow markers on a dotted line: the median. The line at 1 is "
            "a calibrated estimator.")


def _wls_caption(wl) -> str:
    sds = sorted({k[0] for k in wl["nees"] if k[1] == 1})
    panels = ", ".join(f"({'abcdefgh'[i % 8]}) {_lvl(sd)} dB"
                       for i, sd in enumerate(sds)) if len(sds) > 1 else \
        ", ".join(f"{_lvl(sd)} dB" for sd in sds)
    return (f"MSD-WLS covariance calibration (P = 1): density of the NEES "
            f"over {wl['params']['trials']} trials, M = {wl['params']['m']} "
            f"UAVs, at sigma^2 = {panels} re 1 rad^2. Solid step: sigma "
            "given; dash-dot step: sigma estimated from the residuals; "
            "dotted: the chi2(3) density, dashed: 3 F(3, 2M - 3). The "
            "legend gives the share of trials above 16, left out.")


def _interval(lo, hi, a, b) -> str:
    """met / not met / unresolved: the 95 % interval [lo, hi] against the
    target [a, b]."""
    if lo >= a and hi <= b:
        return "met"
    if hi < a or lo > b:
        return "not met"
    return "unresolved"


def _wls_gap_table(wl) -> str:
    body = []
    for r in wl["rows"]:
        if r["sigma_mode"] != "estimated":
            continue
        g, se = r["gap_db"], r["gap_se_db"]
        if r["passes"] >= 1:
            pt = "yes" if g <= WLS_GAP_TARGET else "no"
            t = _interval(g - 1.96 * se, g + 1.96 * se, -math.inf,
                          WLS_GAP_TARGET)
        else:
            pt, t = "-", "-"
        body.append([f"{_lvl(r['sigma2_db'])} dB", r["passes"],
                     f"{_pm(r['mse_db'], r['mse_se_db'])} "
                     f"({_f(r['median_db'])})", _f(r["crlb_db"]),
                     _pm(g, se, 3), pt, t, r["n_fail"]])
    return mdrender.table(["sigma^2", "P", "MSE dB (median)", "CRLB dB",
                           "MSE - CRLB (dB)", f"point <= {WLS_GAP_TARGET:g} dB",
                           "95 % interval", "failures"], body)


def _wls_nees_table(wl) -> str:
    body = []
    lo, hi = 3 * (1 - WLS_NEES_TOL), 3 * (1 + WLS_NEES_TOL)
    for r in wl["rows"]:
        m, se = r["nees_mean"], r["nees_se"]
        if r["sigma2_db"] <= WLS_NEES_MAX_DB:
            pt = "yes" if lo <= m <= hi else "no"
            t = _interval(m - 1.96 * se, m + 1.96 * se, lo, hi)
        else:
            pt, t = "-", "-"
        body.append([f"{_lvl(r['sigma2_db'])} dB", r["passes"],
                     r["sigma_mode"], _f(r["trace_db"]),
                     _f(r["mse_db"]), _f(r["trace_ratio"], 3),
                     _pm(m, se, 3), _f(r["nees_ref_mean"], 3), pt, t,
                     _f(r["nees_median"], 2),
                     _pm(r["nees_frac_q95"], r["nees_frac_q95_se"], 3),
                     _f(r["nees_ref_frac_q95"], 3)])
    return mdrender.table(
        ["sigma^2", "P", "sigma", "mean trace C (dB)", "empirical MSE (dB)",
         "trace / MSE", "mean NEES", "calibrated ref.",
         "point within 10 % of 3", "95 % interval",
         "median NEES (chi2(3): 2.37)", f"frac NEES > {CHI2_3_Q95:.3f}",
         "calibrated ref."], body)


def _wls_hist_table(wl) -> str:
    """NEES histogram at P = 1, one row per (level, sigma mode); '' if none."""
    hs = [h for h in wl["hist"] if h["passes"] == 1]
    keys = list(dict.fromkeys((h["sigma2_db"], h["sigma_mode"]) for h in hs))
    if not keys:
        return ""
    bins = [h for h in hs if (h["sigma2_db"], h["sigma_mode"]) == keys[0]]
    head = ["sigma^2, sigma"] + [f"[{_f(b['bin_lo'])}, {_f(b['bin_hi'])})"
                                 for b in bins]
    body = [["chi2(3)"] + [_f(b["expected"], 3) for b in bins]]
    for k in keys:
        body.append([f"{_lvl(k[0])} dB, {k[1]}"]
                    + [_f(h["fraction"], 3) for h in hs
                       if (h["sigma2_db"], h["sigma_mode"]) == k])
    return mdrender.table(head, body)


def _wls_facts(wl, figs) -> Dict:
    p = wl["params"]
    d2 = 2 * p["m"] - 3
    hist = _wls_hist_table(wl)
    return {
        **_figure_facts(figs, "wls", "wls_nees", "NEES"),
        "wls_m": p["m"], "wls_trials": p["trials"],
        "wls_gap_target": f"{WLS_GAP_TARGET:g}",
        "wls_nees_tol_pct": f"{100 * WLS_NEES_TOL:g}",
        "wls_nees_max_db": f"{WLS_NEES_MAX_DB:g}",
        "wls_gap_table": _wls_gap_table(wl),
        "wls_nees_table": _wls_nees_table(wl),
        "wls_dof": d2, "wls_f_mean": f"{3 * d2 / (d2 - 2):.3f}",
        "wls_hist": bool(hist), "wls_hist_table": hist,
        "wls_caption": _wls_caption(wl),
    }


def _integrity_facts(it, figs) -> Dict:
    return integrity_facts(it, figs, _figure_facts)


def _tracking_facts(tk, figs) -> Dict:
    return tracking_facts(tk, figs, _figure_facts)


def _timing_facts(tm, figs) -> Dict:
    p = tm["params"]
    by = {r["method"]: r for r in tm["rows"]}
    fx = {
        "timing_repeats": p["repeats"], "timing_trials": p["trials"],
        "timing_m": p["m"], "timing_sigma2_db": f"{p['sigma2_db']:g}",
        "timing_table": mdrender.table(
            ["method", "ms per 1000 solves", "MSE dB (same batch)", "failures"],
            [[r["method"], _f(1000 * r["seconds_per_1000"], 2),
              _pm(r["mse_db"], r["mse_se_db"]), r["n_fail"]]
             for r in tm["rows"]]),
        "timing_vs_mle": "MLE" in by and "MSD-WLS P=1" in by,
    }
    if fx["timing_vs_mle"]:
        a, b = by["MLE"], by["MSD-WLS P=1"]
        fx.update(timing_wls_mse=_f(b["mse_db"]), timing_mle_mse=_f(a["mse_db"]),
                  timing_mse_diff=_f(b["mse_db"] - a["mse_db"]),
                  timing_speedup=f"{a['seconds_per_1000'] / b['seconds_per_1000']:.0f}")
    return fx


_REC_METHODS = ("MSD-LS", "MLE", "MSD-WLS P=1", "MSD-WLS P=2")


def _rec_measured(f3, gap) -> str:
    """The recommendation's evidence in one sentence of clauses."""
    lv = f3["params"]["sigma2_db"]
    low = [s for s in lv if s <= -20]
    high = [s for s in lv if s >= -10]
    txt = []
    if low:
        w = max(gap["MSD-WLS P=1"][s][0] for s in low)
        ls_ = [gap["MSD-LS"][s][0] for s in low]
        txt.append(f"at sigma^2 <= -20 dB MSD-WLS P=1 is at most {_f(w)} dB "
                   f"above the CRLB, where MSD-LS is {_f(min(ls_))} to "
                   f"{_f(max(ls_))} dB above it")
        d12 = [C.paired(f3, s, "MSD-WLS P=2", "MSD-WLS P=1")[0] for s in low]
        txt.append(f"P = 2 changes the MSE by {_f(min(d12))} to "
                   f"{_f(max(d12))} dB there")
    if high:
        txt.append("and by " + ", ".join(
            f"{_pm(*C.paired(f3, s, 'MSD-WLS P=2', 'MSD-WLS P=1'))} dB at "
            f"{_lvl(s)} dB" for s in high))
        txt.append("MSD-WLS P=1 minus MLE at high noise: " + ", ".join(
            f"{_pm(*C.paired(f3, s, 'MSD-WLS P=1', 'MLE'))} dB at {_lvl(s)} dB"
            for s in high))
    return "; ".join(txt)


def _rec_cost(tm) -> str:
    if not tm:
        return ""
    by = {r["method"]: r["seconds_per_1000"] for r in tm["rows"]}
    names = [m for m in ("MSD-LS", "MSD-WLS P=1", "CIS K=3", "MLE") if m in by]
    return ("Cost per solve (timing section): " + ", ".join(
        f"{m} {1000 * by[m]:.2f} us" for m in names) + ".")


def _recommendation_facts(res: Dict) -> Dict:
    f3 = res.get("fig3")
    if not f3:
        return {"rec": False, "rec_missing": False}
    lv = f3["params"]["sigma2_db"]
    have = {(r["sigma2_db"], r["method"]) for r in f3["rows"]}
    if not all((s, m) in have for s in lv for m in ("CRLB",) + _REC_METHODS):
        return {"rec": False, "rec_missing": True}
    gap = {m: {s: C.paired(f3, s, m, "CRLB") for s in lv} for m in _REC_METHODS}
    return {
        "rec": True, "rec_missing": False,
        "rec_table": mdrender.table(
            ["method"] + [f"{_lvl(s)} dB" for s in lv],
            [[m] + [_pm(*gap[m][s]) for s in lv] for m in gap]),
        "rec_measured": _rec_measured(f3, gap),
        "rec_cost": _rec_cost(res.get("timing")),
    }

def render(res: Dict, claims: List[Dict], meta: Dict,
           figs: Optional[List[str]]) -> str:
    """REPRODUCTION.md of a run: its facts rendered through the template."""
    fx = facts(res, claims, meta, figs)
    text = (mdrender.TEMPLATES / TEMPLATE).read_text(encoding="utf-8")
    return mdrender.render_text(strip_blocks(text, fx), fx).rstrip() + "\n"


def facts(res: Dict, claims: List[Dict], meta: Dict,
          figs: Optional[List[str]]) -> Dict:
    """Every fact the template refers to, for the experiments in ``res``;
    ``facts[name]`` is true for each experiment that ran."""
    fx = _meta_facts(res, claims, meta, figs)
    sections = (("fig3", _fig3_facts), ("fig4", _fig4_facts),
                ("fig5", _fig5_facts), ("noise", _noise_facts),
                ("wls", _wls_facts), ("integrity", _integrity_facts),
                ("tracking", _tracking_facts),
                ("rare", rare_facts),
                ("timing", _timing_facts))
    for name, section in sections:
        fx[name] = bool(res.get(name))
        if fx[name]:
            fx.update(section(res[name], figs))
    fx.update(_recommendation_facts(res))
    fx["failures_table"] = failures_table(res)
    return fx


def _failure_rows(res: Dict) -> List[List]:
    body = []
    for exp in ("fig3", "fig4"):
        agg = {}
        for row in (res.get(exp) or {}).get("rows", []):
            a = agg.setdefault(row["method"], [0, 0, 0])
            a[0] += row["trials"]
            a[1] += row["n_fail"]
            a[2] += row["flagged"]
        body += [[exp, mth, n, fl, fg] for mth, (n, fl, fg) in agg.items()]
    if res.get("fig5"):
        rows = res["fig5"]["rows"]
        body.append(["fig5", "CIS (all K, all starts)",
                     sum(r["trials"] for r in rows),
                     sum(r["n_fail"] for r in rows), 0])
    if res.get("noise"):
        for e in ("CIS sigma2_paper", "MSD-WLS sigma2"):
            rs = [x for x in res["noise"]["rows"] if x["estimator"] == e]
            body.append(["noise", e.split()[0], sum(x["trials"] for x in rs),
                         sum(x["n_fail"] for x in rs), 0])
    if res.get("wls"):
        rs = res["wls"]["rows"]
        body.append(["wls", "MSD-WLS (all P, both modes)",
                     sum(x["trials"] for x in rs),
                     sum(x["n_fail"] for x in rs), 0])
    if res.get("tracking"):
        for r in res["tracking"]["summary"]:
            body.append(["tracking", f"{r['case']}: {r['tracker']}",
                         r["trials"], r["n_fail"], 0])
    return body


def failures_table(res: Dict) -> str:
    """Trials, failures and flagged cases per experiment and method."""
    body = _failure_rows(res)
    if not body:
        return ""
    return mdrender.table(["experiment", "method", "trials", "failures",
                           "flagged"], body)
