"""The figures of the study (PNG, matplotlib's Agg backend).

matplotlib is optional (the ``plot`` extra): without it no figure is drawn
and the report says so.  Each ``_plot_*`` draws one file from the plain
data the experiments return.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Dict, List, Optional

__all__ = ["write_figures"]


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


def _plot_fig3(plt, f3, path):
    p = f3["params"]
    _plot_methods(plt, f3["rows"], "sigma2_db", path, "sigma^2 (dB)",
                  f"Fig. 3: MSE vs noise, M = {p['m']}, {p['trials']} trials "
                  "(bars: 95% MC interval)")


def _plot_fig4(plt, f4, path):
    p = f4["params"]
    _plot_methods(plt, f4["rows"], "m", path, "number of UAVs M",
                  f"Fig. 4: MSE vs M, sigma^2 = {p['sigma2_db']:g} dB, "
                  f"{p['trials']} trials")


#: experiment -> (file, drawing function), in report order
_FIGURES = (("fig3", "fig3.png", _plot_fig3), ("fig4", "fig4.png", _plot_fig4),
            ("fig5", "fig5.png", _plot_fig5), ("noise", "noise.png", _plot_noise),
            ("wls", "wls_nees.png", _plot_nees))


def write_figures(res: Dict, figdir: Path) -> Optional[List[str]]:
    """Draw the figures of the experiments in ``res`` into ``figdir``;
    returns the file names, or None when matplotlib is not importable."""
    plt = _mpl()
    if plt is None:
        return None
    figdir.mkdir(parents=True, exist_ok=True)
    made = []
    for exp, name, draw in _FIGURES:
        if exp in res:
            draw(plt, res[exp], figdir / name)
            made.append(name)
    return made
