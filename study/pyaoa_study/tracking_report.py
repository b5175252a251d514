"""The tracking section of REPRODUCTION.md: tables, verdicts per target,
the reading's numbers and the figure, from
:func:`pyaoa_study.tracking.tracking`'s data.

A target is *met* if its whole 95 % bootstrap interval is inside it, *not
met* if the whole interval is outside, *unresolved* otherwise (the study's
convention); the fraction of time steps inside the NEES band is decided
by its value.
"""

from __future__ import annotations

import math
from typing import Dict, List

from .paths import mdrender
from .textfmt import f as _f

__all__ = ["tracking_facts", "draw_tracking"]

_CASE_WORDS = {"static": "(a) static", "cv": "(b) constant velocity",
               "turn": "(c) turn"}


def _iv(r: Dict, q: str, nd: int = 3, scale: float = 1.0) -> str:
    lo, hi = r.get(f"{q}_lo"), r.get(f"{q}_hi")
    v = r[q]
    if lo is None or not math.isfinite(lo):
        return f"{scale * v:.{nd}f}"
    return f"{scale * v:.{nd}f} [{scale * lo:.{nd}f}, {scale * hi:.{nd}f}]"


def _target_value(t: Dict) -> str:
    q = t["quantity"]
    if q == "nees_in_band":
        return f"{100 * t['value']:.1f} % of the time steps"
    if q == "gated":
        return (f"{100 * t['value']:.2f} % [{100 * t['lo']:.2f}, "
                f"{100 * t['hi']:.2f}]")
    nd = 2 if q.endswith("_db") else 3
    unit = " dB" if q.endswith("_db") else ""
    return f"{t['value']:.{nd}f} [{t['lo']:.{nd}f}, {t['hi']:.{nd}f}]{unit}"


def _targets_table(targets: List[Dict]) -> str:
    body = [[t["what"], _target_value(t), f"**{t['verdict'].upper()}**"]
            for t in targets]
    return mdrender.table(["target", "measured [95 % interval]", "verdict"],
                          body)


def _summary_table(summary: List[Dict]) -> str:
    body = []
    for r in summary:
        gated = "-"
        if "gated" in r:
            gated = f"{100 * r['gated']:.2f} %"
        body.append([
            _CASE_WORDS[r["case"]], r["tracker"],
            f"{r['pos_rmse_late']:.2f} / {r['pos_bound_late']:.2f}",
            _iv(r, "pos_ratio"),
            ("-" if r["case"] == "static" else
             f"{r['vel_rmse_late']:.3f} / {r['vel_bound_late']:.3f}"),
            f"{_iv(r, 'nees_mean', 2)} ({r['nees_dim']})",
            f"{100 * r['nees_in_band']:.1f} %",
            f"{100 * r['bias2_frac']:.1f} %",
            f"{r['final_mse_db']:.2f} / {r['final_bound_db']:.2f}",
            gated, f"{100 * r['gated_good']:.3f} %", r["n_fail"]])
    return mdrender.table(
        ["case", "tracker", "position RMSE / bound root, m (t > 10 s)",
         "ratio [95 %]", "velocity RMSE / bound root, m/s",
         "mean NEES [95 %] (dim.)", "steps in NEES band", "bias share of MSE",
         "final MSE / bound, dB", "outliers gated", "good bearings gated",
         "failed runs"], body)


def _find(summary, case, prefix):
    return next((r for r in summary if r["case"] == case
                 and r["tracker"].startswith(prefix)), None)


def tracking_facts(tk: Dict, figs, figure_facts) -> Dict:
    """The template's tracking facts; ``figure_facts`` is the report's
    figure helper."""
    p = tk["params"]
    s = tk["summary"]
    cases = tk["cases"]
    cv = _find(s, "cv", "q matched") or {}
    dg = _find(s, "cv", "q matched, sigma") or {}
    st = _find(s, "static", "q=0") or {}
    tc = _find(s, "turn", "q=%g (" % p["q_cv"]) or {}
    tq = _find(s, "turn", "q=%g" % p["q_turn"]) or {}
    k = {c: v["K"] for c, v in cases.items()}
    rates = sorted(r for v in cases.values() for r in v["rates"])
    fx = {
        **figure_facts(figs, "tracking", "tracking", "tracking"),
        "tk_runs": p["runs"], "tk_n_uav": p["n_uav"],
        "tk_duration": f"{p['duration']:g}", "tk_sigma": f"{p['sigma']:g}",
        "tk_pfa": f"{p['pfa']:g}", "tk_q_cv": f"{p['q_cv']:g}",
        "tk_q_turn": f"{p['q_turn']:g}", "tk_late": f"{p['late']:g}",
        "tk_bin": f"{p['bin']:g}", "tk_window": f"{p['start_window']:g}",
        "tk_vel_sigma": f"{p['vel_sigma']:g}",
        "tk_vel_sigma_static": f"{p['vel_sigma_static']:g}",
        "tk_outlier_pct": f"{100 * p['outlier_frac']:g}",
        "tk_max_dt": f"{p['max_dt']:g}", "tk_boot": p["boot"],
        "tk_k_min": min(k.values()), "tk_k_max": max(k.values()),
        "tk_start_min": min(v["n_start"] for v in cases.values()),
        "tk_start_max": max(v["n_start"] for v in cases.values()),
        "tk_rate_min": f"{rates[0]:.1f}", "tk_rate_max": f"{rates[-1]:.1f}",
        "tk_targets_table": _targets_table(tk["targets"]),
        "tk_summary_table": _summary_table(s),
        "tk_caption": (
            f"Tracking, {p['n_uav']} UAVs, sigma = {p['sigma']:g} rad, "
            f"{p['runs']} runs per case, curves binned by {p['bin']:g} s. "
            "Top: position RMSE of each tracker and the root of the "
            "PCRLB's position trace (for the turn, the NCV model's bound "
            "along the true path: a reference, not a bound); middle: the "
            "same for the velocity; bottom: the mean NEES over the runs "
            "(3-D for the static emitter, 6-D otherwise) and its 95 % band "
            "for the run count (shaded). The static column's square marks "
            "MSD-WLS over all bearings as one snapshot, at the end."),
    }
    num = {"cv_ratio": cv.get("pos_ratio"), "cv_nees": cv.get("nees_mean"),
           "cv_band": cv.get("nees_in_band"), "cv_bias": cv.get("bias2_frac"),
           "dg_sigma": dg.get("sigma"), "dg_ratio": dg.get("pos_ratio"),
           "dg_nees": dg.get("nees_mean"), "dg_band": dg.get("nees_in_band"),
           "dg_bias": dg.get("bias2_frac"),
           "st_final": st.get("final_mse_db"),
           "st_bound": st.get("final_bound_db"),
           "st_wls": st.get("wls_mse_db"), "st_bias": st.get("bias2_frac"),
           "tc_ratio": tc.get("pos_ratio"), "tc_nees": tc.get("nees_mean"),
           "tc_gated": tc.get("gated_good"), "tc_rmse": tc.get("pos_rmse_late"),
           "tq_ratio": tq.get("pos_ratio"), "tq_nees": tq.get("nees_mean"),
           "tq_rmse": tq.get("pos_rmse_late"),
           "cv_rmse": cv.get("pos_rmse_late")}
    fx["tk_reading"] = all(v is not None for v in num.values())
    missed = [t for t in tk["targets"] if t["case"] == "cv"
              and t["verdict"] != "met"]
    words = {"cv_ratio": "the RMSE ratio", "cv_nees": "the mean NEES",
             "cv_band": "the NEES band"}
    # the diagnostic meets (b)'s targets itself? (same criteria)
    dg_ok = bool(dg) and dg.get("pos_ratio_hi", 9) <= 1.1 and \
        dg.get("pos_ratio_lo", 0) >= 0.9 and \
        5.4 <= dg.get("nees_mean_lo", 0) and dg.get("nees_mean_hi", 9) <= 6.6 \
        and dg.get("nees_in_band", 0) >= 0.9
    fx["tk_cv_missed_text"] = "" if not missed else (
        f"; at sigma {p['sigma']:g} rad it is what keeps "
        + " and ".join(f"{words.get(t['target'], t['target'])} "
                       f"({t['verdict']})" for t in missed)
        + " of (b) from being met" + (
            ": the diagnostic meets all three targets, so the filter's "
            "linear-Gaussian part is at the bound" if dg_ok else
            " (the diagnostic does not meet all three targets either: "
            "not all of the gap is this bias)"))
    if fx["tk_reading"]:
        fx.update({
            "tk_cv_ratio": f"{num['cv_ratio']:.3f}",
            "tk_cv_nees": f"{num['cv_nees']:.2f}",
            "tk_cv_band": f"{100 * num['cv_band']:.0f} %",
            "tk_cv_bias": f"{100 * num['cv_bias']:.1f} %",
            "tk_dg_sigma": f"{num['dg_sigma']:g}",
            "tk_dg_ratio": f"{num['dg_ratio']:.3f}",
            "tk_dg_nees": f"{num['dg_nees']:.2f}",
            "tk_dg_band": f"{100 * num['dg_band']:.0f} %",
            "tk_dg_bias": f"{100 * num['dg_bias']:.1f} %",
            "tk_st_final": _f(num["st_final"]), "tk_st_wls": _f(num["st_wls"]),
            "tk_st_bound": _f(num["st_bound"]),
            "tk_st_gap": _f(num["st_final"] - num["st_bound"]),
            "tk_st_wls_gap": _f(num["st_wls"] - num["st_bound"]),
            "tk_st_bias": f"{100 * num['st_bias']:.1f} %",
            "tk_tc_ratio": f"{num['tc_ratio']:.1f}",
            "tk_tc_rmse": f"{num['tc_rmse']:.1f}",
            "tk_tc_nees": f"{num['tc_nees']:.0f}",
            "tk_tc_gated": f"{100 * num['tc_gated']:.1f} %",
            "tk_tq_ratio": f"{num['tq_ratio']:.2f}",
            "tk_tq_rmse": f"{num['tq_rmse']:.1f}",
            "tk_tq_nees": f"{num['tq_nees']:.2f}",
            "tk_cv_rmse": f"{num['cv_rmse']:.1f}",
        })
    return fx


# --------------------------------------------------------------------------
# the figure

_COLUMN_WORDS = {"static": "static emitter", "cv": "constant velocity",
                 "turn": "turn"}
_STYLES = (("o", "-"), ("s", "--"), ("^", "-."), ("D", ":"))


def _series(rows, case, tracker):
    rs = [r for r in rows if r["case"] == case and r["tracker"] == tracker]
    t = [0.5 * (r["t_lo"] + r["t_hi"]) for r in rs]
    return t, rs


def _trackers(rows, case):
    out = []
    for r in rows:
        if r["case"] == case and r["tracker"] not in out:
            out.append(r["tracker"])
    return out


def _label(case, name):
    if case == "cv" and "diagnostic" in name:
        return name.split(", ", 1)[1].replace(" (diagnostic)", " (diag.)")
    return name


def _log_labels(ax) -> None:
    """Plain numbers on a log axis, the minor ticks at 2 and 5 labelled
    too (the curves span about a decade)."""
    from matplotlib.ticker import FuncFormatter

    def fmt(v, _pos):
        if v <= 0:
            return ""
        mant = v / 10 ** math.floor(math.log10(v) + 1e-9)
        return f"{v:g}" if round(mant, 6) in (1.0, 2.0, 5.0) else ""
    ax.yaxis.set_major_formatter(FuncFormatter(fmt))
    ax.yaxis.set_minor_formatter(FuncFormatter(fmt))


def draw_tracking(plt, tk):
    """3 x 3 panels: rows position RMSE, velocity RMSE, NEES; columns the
    cases.  A page wide."""
    from .figstyle import PAGE, panel_tag

    rows = tk["rows"]
    cases = [c for c in ("static", "cv", "turn")
             if any(r["case"] == c for r in rows)]
    fig, axes = plt.subplots(3, len(cases), figsize=(PAGE, 6.2),
                             layout="constrained", squeeze=False,
                             sharex=True)
    wls = {r["case"]: r for r in tk["summary"] if "wls_mse_db" in r}
    tags = iter("abcdefghi")
    for j, case in enumerate(cases):
        ax_p, ax_v, ax_n = axes[:, j]
        names = _trackers(rows, case)
        style_i = 0
        bounds_drawn = set()
        band_drawn = set()
        for name in names:
            t, rs = _series(rows, case, name)
            if not rs:
                continue
            lab = _label(case, name)
            m, ls = _STYLES[style_i % len(_STYLES)]
            style_i += 1
            kw = dict(marker=m, ls=ls, ms=2.5, markevery=12, lw=0.9)
            ax_p.plot(t, [r["pos_rmse"] for r in rs], label=lab, **kw)
            ax_v.plot(t, [r["vel_rmse"] for r in rs], label=lab, **kw)
            ax_n.plot(t, [r["nees_mean"] for r in rs], label=lab, **kw)
            key = tuple(round(r["pos_bound"], 9) for r in rs[:5])
            if key not in bounds_drawn:
                bounds_drawn.add(key)
                word = "NCV bound root" if case == "turn" else "PCRLB root"
                blab = word + ("" if len(bounds_drawn) == 1 else f" ({lab})")
                bls = (0, (1, 1.5)) if len(bounds_drawn) == 1 else (0, (4, 1, 1, 1))
                ax_p.plot(t, [r["pos_bound"] for r in rs], color="k", lw=0.8,
                          ls=bls, label=blab)
                ax_v.plot(t, [r["vel_bound"] for r in rs], color="k", lw=0.8,
                          ls=bls, label=blab)
            bkey = (rs[0]["band_lo"], rs[0]["band_hi"])
            if bkey not in band_drawn:
                band_drawn.add(bkey)
                ax_n.axhspan(*bkey, color="0.85", lw=0,
                             label="95 % band" if len(band_drawn) == 1 else "_b")
        if case in wls:
            w = wls[case]
            ax_p.plot([tk["params"]["duration"]],
                      [10 ** (w["wls_mse_db"] / 20)], ls="none", marker="s",
                      mfc="none", mec="k", ms=4, label="MSD-WLS, all bearings")
        for ax in (ax_p, ax_v) + ((ax_n,) if case == "turn" else ()):
            ax.set_yscale("log")
            _log_labels(ax)
        if case == "static":
            ax_v.cla()
            ax_v.text(0.5, 0.5, "velocity pinned at 0\n(q = 0, prior "
                      f"{tk['params']['vel_sigma_static']:g} m/s)",
                      ha="center", va="center", fontsize=7,
                      transform=ax_v.transAxes)
            ax_v.set_yticks([])
        ax_p.set_ylabel("position RMSE (m)")
        ax_v.set_ylabel("velocity RMSE (m/s)")
        ax_n.set_ylabel("mean NEES")
        ax_n.set_xlabel("time (s)")
        for ax in (ax_p, ax_v, ax_n):
            ax.grid(True, alpha=0.3)
            panel_tag(ax, next(tags))
        # the case in words: the top panel's legend title (no axes titles:
        # the caption says what each panel is)
        ax_p.legend(fontsize=6.5, title=_COLUMN_WORDS[case],
                    title_fontproperties={"size": 7, "weight": "bold"},
                    handlelength=2.2, loc="best", framealpha=0.8)
        ax_n.legend(fontsize=6.5, handlelength=2.2, loc="best",
                    framealpha=0.8)
    return fig
