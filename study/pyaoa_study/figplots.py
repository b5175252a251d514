"""One drawing function per figure of the study: ``DRAW[experiment](plt,
result) -> Figure``, from the plain data the experiments return.

Sizes, fonts and the rule that tells series apart in greyscale are those
of :mod:`pyaoa_study.figstyle`: a figure with panels side by side is a
page wide, any other a column wide; no title (the caption is in the
report); every series of an axis has its own (marker, line style) pair.

The overlapping curves of the efficient methods (CRLB, MLE, BR-PLE,
MSD-WLS) differ by hundredths of a dB at low noise: each gets its own
marker shape, size, fill and line style, and Figs. 3 and 4 have a lower
panel with each method's paired difference to the CRLB, where they
separate.
"""

from __future__ import annotations

import math
from typing import Dict

from matplotlib.ticker import MaxNLocator

from .claims import paired
from .integrity_report import draw_integrity
from .tracking_report import draw_tracking
from .figures import (MSE_LABEL, SIGMA2_LABEL, _mark_off_scale, minus)
from .figstyle import COLUMN, LEVEL_LINES, LEVEL_MARKERS, PAGE, panel_tag

__all__ = ["DRAW", "STYLE"]

#: method -> line and marker style; hollow markers of decreasing size
#: keep every curve visible where they coincide
#: (every marker differs, and so does every (marker, line style) pair)
STYLE = {
    "CRLB": dict(color="k", ls="-", lw=1.8, marker="", zorder=1),
    "LS": dict(color="tab:gray", ls="--", marker="x", ms=4.5),
    "MSD-LS": dict(color="tab:blue", ls="-", marker="o", ms=3),
    "CIS K=3": dict(color="tab:orange", ls="-", marker="s", ms=3),
    "CIS K=20": dict(color="tab:orange", ls=":", marker="v", ms=4, mfc="none"),
    "BR-PLE": dict(color="tab:green", ls="-.", marker="h", ms=7, mfc="none"),
    "MLE": dict(color="tab:red", ls=(0, (5, 2)), marker="^", ms=5.5, mfc="none"),
    "MSD-WLS P=1": dict(color="tab:purple", ls=(0, (1, 1)), marker="D", ms=2.5),
    "MSD-WLS P=2": dict(color="tab:purple", ls=(0, (3, 1, 1, 1)), marker="+",
                        ms=6),
}
_LEVEL_MARKERS = LEVEL_MARKERS
_LEVEL_LINES = LEVEL_LINES


def _style(name: str) -> Dict:
    s = dict(STYLE.get(name, dict(color=None, ls="-", marker=".")))
    return {"color": s.pop("color"), "linestyle": s.pop("ls"),
            "marker": s.pop("marker"), "markersize": s.pop("ms", 4),
            "markerfacecolor": s.pop("mfc", None), "linewidth": s.pop("lw", 0.9),
            "zorder": s.pop("zorder", 2)}


def _colors() -> Dict[str, str]:
    return {k: v["color"] for k, v in STYLE.items()}


def _methods(rows):
    return list(dict.fromkeys(r["method"] for r in rows))


def _errorbar(ax, x, y, e, name):
    st = _style(name)
    if st["markerfacecolor"] is None:
        st.pop("markerfacecolor")
    ax.errorbar(x, y, yerr=e, capsize=1.5, elinewidth=0.6, label=name, **st)


# --------------------------------------------------------------------------
# Figs. 3 and 4: every method on a sweep; lower panel: minus the CRLB

def _mse_panel(ax, res, xkey, xfmt) -> None:
    rows = res["rows"]
    series = {}
    for mth in _methods(rows):
        rs = [r for r in rows if r["method"] == mth]
        x = [r[xkey] for r in rs]
        y = [r["mse_db"] for r in rs]
        e = [1.96 * r["mse_se_db"] if math.isfinite(r["mse_se_db"]) else 0.0
             for r in rs]
        _errorbar(ax, x, y, e, mth)
        series[mth] = dict(zip(x, y))
    _mark_off_scale(ax, series, xfmt, _colors())
    ax.set_ylabel(MSE_LABEL)


def _gap_panel(ax, res, xkey, xfmt) -> None:
    xs = list(dict.fromkeys(r[xkey] for r in res["rows"]))
    series = {}
    for mth in _methods(res["rows"]):
        if mth == "CRLB":
            continue
        d = [paired(res, x, mth, "CRLB") for x in xs]
        _errorbar(ax, xs, [v for v, _ in d],
                  [1.96 * se if math.isfinite(se) else 0.0 for _, se in d], mth)
        series[mth] = {x: v for x, (v, _) in zip(xs, d)}
    ax.axhline(0.0, color="k", lw=1.8, zorder=1)
    _mark_off_scale(ax, series, xfmt, _colors())
    ax.set_ylabel("MSE $-$ CRLB (dB)")


def _sweep_figure(plt, res, xkey, xlabel, xfmt):
    """A column wide: MSE on top, the paired gap to the CRLB below, the
    legend under both."""
    fig, (top, low) = plt.subplots(
        2, 1, figsize=(COLUMN, 5.0), sharex=True, layout="constrained",
        gridspec_kw={"height_ratios": [3, 2]})
    _mse_panel(top, res, xkey, xfmt)
    _gap_panel(low, res, xkey, xfmt)
    low.set_xlabel(xlabel)
    for ax in (top, low):
        ax.grid(True, alpha=0.3)
    panel_tag(top, "a")
    panel_tag(low, "b")
    h, lab = top.get_legend_handles_labels()
    fig.legend(h, lab, loc="outside lower center", ncol=3,
               handlelength=2.6, columnspacing=1.0, frameon=False)
    return fig


def draw_fig3(plt, f3):
    return _sweep_figure(plt, f3, "sigma2_db", SIGMA2_LABEL,
                         lambda s: rf"$\sigma^2$ = {minus(s)} dB")


def draw_fig4(plt, f4):
    return _sweep_figure(plt, f4, "m", "number of UAVs $M$",
                         lambda m: f"M = {m}")


# --------------------------------------------------------------------------
# Fig. 5: CIS against its iteration count, three starts

#: start -> panel tag, in the report's caption's order
_FIG5_PANELS = {"random": "a", "ls": "b", "conv-ls": "c"}


def _fig5_panel(ax, f5, init) -> None:
    series = {}
    for i, sd in enumerate(f5["params"]["sigma2_db"]):
        rs = [r for r in f5["rows"] if r["init"] == init and r["sigma2_db"] == sd]
        label = rf"$\sigma^2$ = {minus(sd)} dB"
        ax.plot([r["k"] for r in rs], [r["mse_db"] for r in rs],
                marker=_LEVEL_MARKERS[i % 6], linestyle=_LEVEL_LINES[i % 6],
                markersize=3, markerfacecolor="none" if i % 2 else None,
                label=label)
        series[label] = {r["k"]: r["mse_db"] for r in rs}
    colors = {ln.get_label(): ln.get_color() for ln in ax.get_lines()}
    _mark_off_scale(ax, series, lambda k: f"K = {k}", colors)
    panel_tag(ax, _FIG5_PANELS.get(init, init))
    ax.set_xlabel("CIS iterations $K$")
    ax.xaxis.set_major_locator(MaxNLocator(integer=True, steps=[1, 2, 5, 10]))
    ax.set_ylabel(MSE_LABEL)
    ax.grid(True, alpha=0.3)


def draw_fig5(plt, f5):
    p = f5["params"]
    inits = p.get("inits", ["random", "ls"])
    # own y scale per panel: the conventional-LS start sits higher than the
    # others (and was ~300 dB off at -10 dB while the study clipped
    # elevations); a curve off the scale gets an arrow, not the scale
    fig, axes = plt.subplots(1, len(inits), figsize=(PAGE, 2.5),
                             squeeze=False, layout="constrained")
    for ax, init in zip(axes[0], inits):
        _fig5_panel(ax, f5, init)
    for ax in axes[0][1:]:
        ax.set_ylabel("")
    axes[0][0].legend(loc="upper right")
    return fig


# --------------------------------------------------------------------------
# noise-level estimates

_NOISE = (("CIS sigma2_paper", "paper's formula (CIS)"),
          ("CIS sigma2", "consistent (CIS residuals)"),
          ("MSD-WLS sigma2", "MSD-WLS"))


def _ratio_panel(ax, nz, sweep, xkey) -> None:
    for i, (est, label) in enumerate(_NOISE):
        rs = [r for r in nz["rows"] if r["sweep"] == sweep
              and r["estimator"] == est]
        x = [r[xkey] for r in rs]
        (ln,) = ax.plot(x, [r["mean_ratio"] for r in rs],
                        marker=_LEVEL_MARKERS[i], markersize=3.5,
                        linestyle=_LEVEL_LINES[i], label=f"{label}: mean")
        ax.plot(x, [r["median_ratio"] for r in rs], marker=_LEVEL_MARKERS[i],
                markersize=3.5, markerfacecolor="none", linestyle=(0, (1, 2)),
                linewidth=0.8, color=ln.get_color(), label=f"{label}: median")
    ax.axhline(1.0, color="k", linewidth=0.8)
    ax.set_yscale("log")
    ax.set_ylabel(r"estimate / true $\sigma^2$ (ratio)")
    ax.grid(True, alpha=0.3, which="both")


def draw_noise(plt, nz):
    p = nz["params"]
    with_m = any(r["sweep"] == "m" for r in nz["rows"])
    fig, axes = plt.subplots(1, 2 if with_m else 1,
                             figsize=(PAGE if with_m else COLUMN, 3.2),
                             squeeze=False, layout="constrained")
    a = axes[0][0]
    _ratio_panel(a, nz, "sigma2", "sigma2_db")
    a.set_xlabel(r"true " + SIGMA2_LABEL)
    if with_m:
        panel_tag(a, "a")
        b = axes[0][1]
        _ratio_panel(b, nz, "m", "m")
        b.set_xlabel("number of UAVs $M$")
        panel_tag(b, "b")
    h, lab = a.get_legend_handles_labels()
    fig.legend(h, lab, loc="outside lower center", ncol=3 if with_m else 1,
               handlelength=2.6, frameon=False)
    return fig


# --------------------------------------------------------------------------
# MSD-WLS NEES histograms

_NEES_MAX = 16.0
_MODE = {"true": "given", "estimated": "estimated"}


def _nees_refs(m: int, x):
    """Reference densities of the NEES: chi2(3) (sigma given) and
    3 F(3, 2M - 3) (sigma estimated from the residuals)."""
    import numpy as np

    chi2 = np.sqrt(x / (2 * np.pi)) * np.exp(-x / 2)
    d2 = 2 * m - 3
    y = x / 3.0
    logc = (math.lgamma((3 + d2) / 2) - math.lgamma(1.5) - math.lgamma(d2 / 2)
            + 1.5 * math.log(3.0 / d2))
    f = np.exp(logc + 0.5 * np.log(y) - (3 + d2) / 2 * np.log1p(3 * y / d2))
    return chi2, f / 3.0, d2


def _nees_panel(ax, wl, sd, x) -> None:
    import numpy as np

    chi2, f3, d2 = _nees_refs(wl["params"]["m"], x)
    width = _NEES_MAX / 40
    hist_ls = {"true": "-", "estimated": "-."}
    for (s, p, mode), ne in wl["nees"].items():
        if s != sd or p != 1:
            continue
        ne = ne[np.isfinite(ne)]
        above = 100.0 * np.count_nonzero(ne > _NEES_MAX) / max(ne.size, 1)
        # density of the whole sample: the mass above 16 is left out, not
        # piled into the last bin
        ax.hist(ne[ne <= _NEES_MAX], bins=40, range=(0, _NEES_MAX),
                weights=np.full(np.count_nonzero(ne <= _NEES_MAX),
                                1.0 / (max(ne.size, 1) * width)),
                histtype="step", linewidth=1.1, linestyle=hist_ls.get(mode, ":"),
                label=rf"$\sigma$ {_MODE.get(mode, mode)}: {above:.1f} % "
                f"> {_NEES_MAX:g}")
    ax.plot(x, chi2, "k:", linewidth=1, label=r"$\chi^2(3)$")
    ax.plot(x, f3, "k--", linewidth=1, label=rf"$3\,F(3, {d2})$")
    ax.set_xlabel(r"NEES $e^{\mathsf{T}} C^{-1} e$")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=6.5, loc="upper right")


def draw_nees(plt, wl):
    import numpy as np

    sds = sorted({k[0] for k in wl["nees"] if k[1] == 1})
    fig, axes = plt.subplots(1, len(sds), figsize=(
        PAGE if len(sds) > 1 else COLUMN, 2.6), sharey=True, squeeze=False,
        layout="constrained")
    x = np.linspace(0.01, _NEES_MAX, 400)
    for i, (ax, sd) in enumerate(zip(axes[0], sds)):
        _nees_panel(ax, wl, sd, x)
        if len(sds) > 1:
            panel_tag(ax, "abcdefgh"[i % 8])
    axes[0][0].set_ylabel("probability density")
    lo, hi = axes[0][0].get_ylim()
    axes[0][0].set_ylim(0.0, 1.3 * hi)  # room for the legends
    return fig


#: experiment -> drawing function
DRAW = {"fig3": draw_fig3, "fig4": draw_fig4, "fig5": draw_fig5,
        "noise": draw_noise, "wls": draw_nees, "integrity": draw_integrity,
        "tracking": draw_tracking}
