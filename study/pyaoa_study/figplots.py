"""One drawing function per figure of the study: ``DRAW[experiment](plt,
result) -> Figure``, from the plain data the experiments return.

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
from .figures import (MSE_LABEL, SIGMA2_LABEL, _mark_off_scale, minus)

__all__ = ["DRAW", "STYLE"]

#: method -> line and marker style; hollow markers of decreasing size
#: keep every curve visible where they coincide
STYLE = {
    "CRLB": dict(color="k", ls="-", lw=2.4, marker="", zorder=1),
    "LS": dict(color="tab:gray", ls="--", marker="x", ms=6),
    "MSD-LS": dict(color="tab:blue", ls="-", marker="o", ms=4),
    "CIS K=3": dict(color="tab:orange", ls="-", marker="s", ms=4),
    "CIS K=20": dict(color="tab:orange", ls=":", marker="s", ms=5, mfc="none"),
    "BR-PLE": dict(color="tab:green", ls="-.", marker="o", ms=10, mfc="none"),
    "MLE": dict(color="tab:red", ls=(0, (5, 2)), marker="^", ms=7, mfc="none"),
    "MSD-WLS P=1": dict(color="tab:purple", ls="-", marker="D", ms=3.5),
    "MSD-WLS P=2": dict(color="tab:purple", ls=":", marker="+", ms=8),
}
_LEVEL_MARKERS = ("o", "s", "^", "D", "v")
_LEVEL_LINES = ("-", "--", "-.", ":", "-")


def _style(name: str) -> Dict:
    s = dict(STYLE.get(name, dict(color=None, ls="-", marker=".")))
    return {"color": s.pop("color"), "linestyle": s.pop("ls"),
            "marker": s.pop("marker"), "markersize": s.pop("ms", 4),
            "markerfacecolor": s.pop("mfc", None), "linewidth": s.pop("lw", 1.3),
            "zorder": s.pop("zorder", 2)}


def _colors() -> Dict[str, str]:
    return {k: v["color"] for k, v in STYLE.items()}


def _methods(rows):
    return list(dict.fromkeys(r["method"] for r in rows))


def _errorbar(ax, x, y, e, name):
    st = _style(name)
    if st["markerfacecolor"] is None:
        st.pop("markerfacecolor")
    ax.errorbar(x, y, yerr=e, capsize=2, elinewidth=0.8, label=name, **st)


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
    ax.axhline(0.0, color="k", lw=2.4, zorder=1)
    _mark_off_scale(ax, series, xfmt, _colors())
    ax.set_ylabel("MSE $-$ CRLB (dB, paired)")


def _sweep_figure(plt, res, xkey, xlabel, xfmt, title):
    fig, (top, low) = plt.subplots(
        2, 1, figsize=(9.0, 7.4), sharex=True,
        gridspec_kw={"height_ratios": [3, 2]})
    _mse_panel(top, res, xkey, xfmt)
    _gap_panel(low, res, xkey, xfmt)
    low.set_xlabel(xlabel)
    for ax in (top, low):
        ax.grid(True, alpha=0.3)
    top.set_title(title, fontsize=10)
    top.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=8,
               title="bars: 95 % MC interval", title_fontsize=7.5)
    fig.tight_layout()
    return fig


def draw_fig3(plt, f3):
    p = f3["params"]
    return _sweep_figure(
        plt, f3, "sigma2_db", SIGMA2_LABEL,
        lambda s: rf"$\sigma^2$ = {minus(s)} dB",
        f"Fig. 3: MSE vs noise level, M = {p['m']} UAVs, {p['trials']} "
        "trials per level")


def draw_fig4(plt, f4):
    p = f4["params"]
    fig = _sweep_figure(
        plt, f4, "m", "number of UAVs $M$", lambda m: f"M = {m}",
        f"Fig. 4: MSE vs number of UAVs, noise fixed at "
        rf"$\sigma^2$ = {minus(p['sigma2_db'])} dB re 1 rad$^2$, "
        f"{p['trials']} trials per M")
    return fig


# --------------------------------------------------------------------------
# Fig. 5: CIS against its iteration count, three starts

_FIG5_PANELS = {"random": "(a) random start in the cube",
                "ls": "(b) MSD-LS start",
                "conv-ls": "(c) conventional-LS start"}


def _fig5_panel(ax, f5, init) -> None:
    series = {}
    for i, sd in enumerate(f5["params"]["sigma2_db"]):
        rs = [r for r in f5["rows"] if r["init"] == init and r["sigma2_db"] == sd]
        label = rf"$\sigma^2$ = {minus(sd)} dB"
        ax.plot([r["k"] for r in rs], [r["mse_db"] for r in rs],
                marker=_LEVEL_MARKERS[i % 5], linestyle=_LEVEL_LINES[i % 5],
                markersize=3.5, label=label)
        series[label] = {r["k"]: r["mse_db"] for r in rs}
    colors = {ln.get_label(): ln.get_color() for ln in ax.get_lines()}
    _mark_off_scale(ax, series, lambda k: f"K = {k}", colors)
    ax.set_title(_FIG5_PANELS.get(init, init), fontsize=10)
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
    fig, axes = plt.subplots(1, len(inits), figsize=(4.4 * len(inits), 4.6),
                             squeeze=False)
    for ax, init in zip(axes[0], inits):
        _fig5_panel(ax, f5, init)
    axes[0][0].legend(fontsize=8, loc="upper right")
    fig.suptitle(f"Fig. 5: CIS convergence, M = {p['m']} UAVs, {p['trials']} "
                 "trials per level (K = 0 is the start)", fontsize=10)
    fig.tight_layout()
    return fig


# --------------------------------------------------------------------------
# noise-level estimates

_NOISE = (("CIS sigma2_paper", "paper's formula (CIS, sigma2_paper)"),
          ("CIS sigma2", "consistent, CIS residuals (sigma2)"),
          ("MSD-WLS sigma2", "MSD-WLS (sigma2)"))


def _ratio_panel(ax, nz, sweep, xkey) -> None:
    for i, (est, label) in enumerate(_NOISE):
        rs = [r for r in nz["rows"] if r["sweep"] == sweep
              and r["estimator"] == est]
        x = [r[xkey] for r in rs]
        (ln,) = ax.plot(x, [r["mean_ratio"] for r in rs],
                        marker=_LEVEL_MARKERS[i], label=f"{label}: mean")
        ax.plot(x, [r["median_ratio"] for r in rs], marker=".",
                linestyle=":", color=ln.get_color(), label="median")
    ax.axhline(1.0, color="k", linewidth=0.8)
    ax.set_yscale("log")
    ax.set_ylabel(r"estimate / true $\sigma^2$ (ratio)")
    ax.grid(True, alpha=0.3, which="both")


def draw_noise(plt, nz):
    p = nz["params"]
    with_m = any(r["sweep"] == "m" for r in nz["rows"])
    fig, axes = plt.subplots(1, 2 if with_m else 1,
                             figsize=(11.0 if with_m else 6.5, 4.6),
                             squeeze=False)
    a = axes[0][0]
    _ratio_panel(a, nz, "sigma2", "sigma2_db")
    a.set_xlabel(r"true " + SIGMA2_LABEL)
    a.set_title(f"(a) against the noise level, M = {p['m']} UAVs", fontsize=10)
    a.legend(fontsize=7)
    if with_m:
        b = axes[0][1]
        _ratio_panel(b, nz, "m", "m")
        b.set_xlabel("number of UAVs $M$")
        b.set_title(rf"(b) against M, $\sigma^2$ = "
                    f"{minus(p['m_sigma2_db'])} dB re 1 rad$^2$", fontsize=10)
    fig.suptitle(rf"Noise-level estimates $\hat{{\sigma}}^2$, {p['trials']} "
                 "trials per point", fontsize=10)
    fig.tight_layout()
    return fig


# --------------------------------------------------------------------------
# MSD-WLS NEES histograms

_NEES_MAX = 16.0
_MODE = {"true": "given (true)", "estimated": "estimated"}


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
                histtype="step", linewidth=1.2,
                label=rf"$\sigma$ {_MODE.get(mode, mode)} "
                f"({above:.1f} % > {_NEES_MAX:g}, not shown)")
    ax.plot(x, chi2, "k-", linewidth=1, label=r"$\chi^2(3)$ ($\sigma$ given)")
    ax.plot(x, f3, "k--", linewidth=1,
            label=rf"$3\,F(3, {d2})$ ($\sigma$ estimated)")
    ax.set_title(rf"$\sigma^2$ = {minus(sd)} dB re 1 rad$^2$", fontsize=10)
    ax.set_xlabel(r"NEES $e^{\mathsf{T}} C^{-1} e$, $e = \hat{u}-u_0$")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=7)


def draw_nees(plt, wl):
    import numpy as np

    sds = sorted({k[0] for k in wl["nees"] if k[1] == 1})
    fig, axes = plt.subplots(1, len(sds), figsize=(4.4 * len(sds), 4.4),
                             sharey=True, squeeze=False)
    x = np.linspace(0.01, _NEES_MAX, 400)
    for ax, sd in zip(axes[0], sds):
        _nees_panel(ax, wl, sd, x)
    axes[0][0].set_ylabel("probability density")
    fig.suptitle(f"MSD-WLS covariance calibration (P = 1): NEES, M = "
                 f"{wl['params']['m']} UAVs, {wl['params']['trials']} trials "
                 "per level", fontsize=10)
    fig.tight_layout()
    return fig


#: experiment -> drawing function
DRAW = {"fig3": draw_fig3, "fig4": draw_fig4, "fig5": draw_fig5,
        "noise": draw_noise, "wls": draw_nees, "integrity": draw_integrity}
