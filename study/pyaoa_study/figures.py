"""The figures of the study (matplotlib's Agg backend; PNG, SVG or PDF).

matplotlib is optional (the ``plot`` extra): without it no figure is drawn,
the progress stream says so in one line (:data:`MISSING`) and the report
has a note.  Labels are matplotlib mathtext (no LaTeX install needed).
Units: the MSE in dB re 1 m^2 (10 log10 of the mean squared distance in
metres), the noise variance sigma^2 in dB re 1 rad^2.

Where one method leaves the scale (as conventional LS did, hundreds of dB
above the rest, while the study clipped elevations to +-pi/2), the axis keeps the range of the others and
an arrow at the upper edge says where the method went and how far: see
:func:`_y_range` and :func:`_mark_off_scale`.  The drawing functions of
each figure are in :mod:`pyaoa_study.figplots`.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Callable, Dict, List, Optional, Sequence

from . import figstyle

__all__ = ["FORMATS", "DPI", "MISSING", "available", "file_names",
           "write_figures"]

#: file formats of ``--format``
FORMATS = ("png", "svg", "pdf")
#: PNG resolution (print: 300 dpi; the figures are print-sized, see
#: :mod:`pyaoa_study.figstyle`)
DPI = figstyle.DPI
#: the one line of the progress stream when matplotlib is missing
MISSING = ("not drawn: matplotlib is not installed (pip install matplotlib, "
           "or the plot extra: pip install '.[plot]')")

#: y label of every MSE axis (the report defines the MSE)
MSE_LABEL = r"MSE (dB re 1 m$^2$)"
#: x label of every noise-level axis
SIGMA2_LABEL = r"$\sigma^2$ (dB re 1 rad$^2$)"
#: a value this many dB above the median of the series at the same x is
#: off the scale of the others (it would flatten them)
OFF_SCALE_DB = 30.0


def _mpl():
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        return plt
    except Exception:  # ImportError, or a broken backend
        return None


def available() -> bool:
    """True when matplotlib can draw (the figures will be written)."""
    return _mpl() is not None


def minus(v: float, fmt: str = "g") -> str:
    """A number with a typographic minus sign, for titles and labels."""
    return format(v, fmt).replace("-", "\u2212")


# --------------------------------------------------------------------------
# y range and off-scale arrows

def _y_range(series: Dict[str, Dict], pad: float = 0.08):
    """(lo, hi) that shows every value not off the scale of the others.

    ``series``: name -> {x: y}.  A value more than :data:`OFF_SCALE_DB`
    above the (lower) median of all series at its x is off the scale; the range is
    that of the remaining finite values, padded by ``pad`` of its span."""
    keep = []
    xs = {x for s in series.values() for x in s}
    for x in xs:
        col = [s[x] for s in series.values() if x in s and math.isfinite(s[x])]
        if not col:
            continue
        med = sorted(col)[(len(col) - 1) // 2]  # lower median: 2 series too
        keep += [v for v in col if v <= med + OFF_SCALE_DB]
    if not keep:
        return None
    lo, hi = min(keep), max(keep)
    span = max(hi - lo, 1.0)
    return lo - pad * span, hi + pad * span


def _off_scale(series: Dict[str, Dict], hi: float) -> Dict[str, List]:
    """name -> [(x, y), ...] of the finite values above ``hi``."""
    out = {}
    for name, s in series.items():
        pts = [(x, y) for x, y in sorted(s.items())
               if math.isfinite(y) and y > hi]
        if pts:
            out[name] = pts
    return out


def _curve_points(ax):
    """Points along every line of ``ax`` (10 per segment), in axes
    fraction coordinates."""
    import numpy as np

    to_axes = ax.transData + ax.transAxes.inverted()
    pts = []
    for ln in ax.get_lines():
        xy = np.column_stack([np.asarray(ln.get_xdata(), float),
                              np.asarray(ln.get_ydata(), float)])
        xy = xy[np.all(np.isfinite(xy), axis=1)]
        if len(xy) == 0:
            continue
        t = np.linspace(0.0, 1.0, 10)[:, None, None]
        seg = xy[:-1] + t * (xy[1:] - xy[:-1]) if len(xy) > 1 else xy[None]
        pts.append(to_axes.transform(seg.reshape(-1, 2)))
    return np.concatenate(pts) if pts else np.zeros((0, 2))


def _free_spot(ax, pts, lines: List[str]):
    """Axes-fraction (x centre, y top) of a text box of ``lines`` (8 pt)
    where the fewest curve points ``pts`` fall; the top centre first."""
    import numpy as np

    w_pt = ax.bbox.width / ax.figure.dpi * 72
    h_pt = ax.bbox.height / ax.figure.dpi * 72
    w = min(0.95, max(len(t) for t in lines) * 4.0 / w_pt + 0.02)
    h = len(lines) * 9.5 / h_pt + 0.03
    best = None
    for top in (0.96, 0.80, 0.64):
        for cx in (0.5, 0.27, 0.73):
            cx = min(max(cx, 0.5 * w + 0.01), 0.99 - 0.5 * w)
            inside = np.count_nonzero((np.abs(pts[:, 0] - cx) <= 0.5 * w)
                                      & (pts[:, 1] <= top)
                                      & (pts[:, 1] >= top - h))
            if best is None or inside < best[0]:
                best = (inside, cx, top, w, h)
    return best[1:]


def _mark_off_scale(ax, series: Dict[str, Dict], xfmt: Callable,
                    colors: Dict[str, str]) -> None:
    """Clip ``ax`` to :func:`_y_range` of ``series`` and, for each series
    that leaves it, a note (on a white box, where it hides the fewest curve
    points) with an arrow to the point where it leaves the scale, saying
    how far it went."""
    import numpy as np

    rng = _y_range(series)
    if rng is None:
        return
    ax.set_ylim(*rng)
    pts = _curve_points(ax)
    for name, off in _off_scale(series, rng[1]).items():
        (x, y), (xl, yl) = off[0], off[-1]
        lines = [f"{name} off scale:", f"{y:.0f} dB at {xfmt(x)}"]
        if len(off) > 1:
            lines[-1] += f" to {yl:.0f} dB at {xfmt(xl)}"
        cx, top, w, h = _free_spot(ax, pts, lines)
        color = colors.get(name, "k")
        ax.annotate("\n".join(lines), xy=(x, rng[1]), xycoords="data",
                    xytext=(cx, top), textcoords="axes fraction",
                    fontsize=7, ha="center", va="top", color=color,
                    bbox={"boxstyle": "round,pad=0.25", "fc": "white",
                          "ec": color, "lw": 0.6, "alpha": 0.9},
                    arrowprops={"arrowstyle": "->", "color": color, "lw": 1.0})
        # the next note avoids this one
        box = np.column_stack([np.linspace(cx - w / 2, cx + w / 2, 20),
                               np.full(20, top - h / 2)])
        pts = np.concatenate([pts, np.repeat(box, 5, axis=0)])


# --------------------------------------------------------------------------
# files

#: experiment -> file stem, in report order
STEMS = (("fig3", "fig3"), ("fig4", "fig4"), ("fig5", "fig5"),
         ("noise", "noise"), ("wls", "wls_nees"), ("integrity", "integrity"),
         ("tracking", "tracking"))


def file_names(names: Sequence[str], formats: Sequence[str] = ("png",)) -> List[str]:
    """The figure files that a run of the experiments ``names`` draws."""
    return [f"{stem}.{fmt}" for exp, stem in STEMS if exp in names
            for fmt in formats]


def save(plt, fig, figdir: Path, stem: str, formats: Sequence[str]) -> List[str]:
    """Write ``fig`` as ``stem.<fmt>`` for each format; the file names.
    Fixed metadata (no creation date) so that a rerun with the same data
    writes the same SVG and PDF bytes; fonts as TrueType (Type 42) in PDF
    and PS whatever the caller's rcParams."""
    made = []
    for fmt in formats:
        meta = {"png": {"Software": None}, "svg": {"Date": None},
                "pdf": {"CreationDate": None}}[fmt]
        with plt.rc_context({"pdf.fonttype": 42, "ps.fonttype": 42,
                             "svg.hashsalt": "pyaoa"}):
            fig.savefig(figdir / f"{stem}.{fmt}", dpi=DPI, format=fmt,
                        metadata=meta)
        made.append(f"{stem}.{fmt}")
    plt.close(fig)
    return made


def write_figures(res: Dict, figdir: Path,
                  formats: Sequence[str] = ("png",)) -> Optional[List[str]]:
    """Draw the figures of the experiments in ``res`` into ``figdir``, in
    each of ``formats``; returns the file names, or None when matplotlib is
    not importable."""
    plt = _mpl()
    if plt is None:
        return None
    from . import figplots  # imports matplotlib: only once it is there
    bad = [f for f in formats if f not in FORMATS]
    if bad:
        raise ValueError(f"figure format {bad[0]!r}: not one of {FORMATS}")
    figdir.mkdir(parents=True, exist_ok=True)
    made = []
    with plt.rc_context(figstyle.RC):
        for exp, stem in STEMS:
            if exp in res:
                fig = figplots.DRAW[exp](plt, res[exp])
                made += save(plt, fig, figdir, stem, formats)
    return made
