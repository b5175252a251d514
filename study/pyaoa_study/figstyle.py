"""The one look of the study's figures: sizes, fonts and series styles.

Sized for print: a figure with one panel (or panels stacked on one
column) is :data:`COLUMN` wide, the width of an IEEE column; one with
panels side by side is :data:`PAGE` wide, the full text width of a
two-column page.  Fonts are 7-8 pt at that size (:data:`RC`), and the PDF
and PS files embed them as TrueType (Type 42, ``pdf.fonttype`` /
``ps.fonttype``), never Type 3 (which IEEE PDF eXpress rejects).  No title
is drawn: the caption is in REPRODUCTION.md; panels are tagged (a), (b),
... (:func:`panel_tag`).

Every series of an axis differs from the others in its (marker, line
style) pair, so that the figures read in greyscale: colour is a second
cue, never the only one (:func:`series_styles` lists them, for the tests).
"""

from __future__ import annotations

from typing import Dict, List, Tuple

__all__ = ["COLUMN", "PAGE", "DPI", "RC", "PANEL_TAG", "LEVEL_MARKERS", "LEVEL_LINES",
           "panel_tag", "series_styles"]

#: width of one IEEE column, inches
COLUMN = 3.5
#: full text width of a two-column IEEE page, inches
PAGE = 7.16
#: PNG resolution
DPI = 300

#: matplotlib rcParams of every figure
RC = {
    "font.size": 8,
    "axes.labelsize": 8,
    "axes.titlesize": 8,
    "xtick.labelsize": 7.5,
    "ytick.labelsize": 7.5,
    "legend.fontsize": 7,
    "legend.title_fontsize": 7,
    "lines.linewidth": 1.0,
    "lines.markersize": 4,
    "axes.linewidth": 0.6,
    "grid.linewidth": 0.4,
    "xtick.major.width": 0.6,
    "ytick.major.width": 0.6,
    "errorbar.capsize": 1.5,
    "pdf.fonttype": 42,
    "ps.fonttype": 42,
    "svg.fonttype": "path",
    "svg.hashsalt": "pyaoa",
    "savefig.dpi": DPI,
    "figure.dpi": 100,
}

#: markers and line styles of the series of a sweep (noise levels, ...):
#: index i gets (LEVEL_MARKERS[i], LEVEL_LINES[i]), unique for i < 6
LEVEL_MARKERS = ("o", "s", "^", "D", "v", "x")
LEVEL_LINES = ("-", "--", "-.", ":", (0, (5, 1, 1, 1, 1, 1)), (0, (1, 3)))


#: gid of the panel tags (:func:`panel_tag`), to tell them from notes
PANEL_TAG = "panel-tag"


def panel_tag(ax, tag: str) -> None:
    """``(a)``, ``(b)``, ... just outside the upper-left corner of ``ax``
    (not a title: the caption says what the panel is)."""
    ax.text(0.0, 1.0, f"({tag})", fontsize=8, fontweight="bold", ha="right",
            va="bottom", transform=ax.transAxes + _offset(ax, -3, 2),
            clip_on=False, gid=PANEL_TAG)


def _offset(ax, dx_pt: float, dy_pt: float):
    from matplotlib.transforms import ScaledTranslation
    return ScaledTranslation(dx_pt / 72, dy_pt / 72, ax.figure.dpi_scale_trans)


def _norm_ls(artist) -> str:
    """The line style of a line or patch as a comparable string: "none",
    "solid" or its dash pattern (``get_linestyle`` says "--" for any custom
    dash tuple, so the pattern itself is read)."""
    ls = artist.get_linestyle()
    if ls in ("None", "none", " ", "", None):
        return "none"
    pattern = getattr(artist, "_unscaled_dash_pattern", None)
    if pattern is None:
        from matplotlib.lines import _get_dash_pattern  # type: ignore
        pattern = _get_dash_pattern(ls)
    dashes = pattern[1]
    return "solid" if not dashes else str(tuple(round(d, 2) for d in dashes))


def series_styles(ax) -> Dict[str, Tuple[str, str, bool]]:
    """label -> (marker, line style, filled marker) of every labelled
    series of ``ax`` (lines, error bars and step histograms); what tells
    the series apart in greyscale."""
    out: Dict[str, Tuple[str, str, bool]] = {}
    seen: List = []
    for c in ax.containers:
        line = getattr(c, "lines", None)
        if line is not None and line[0] is not None:  # ErrorbarContainer
            seen.append(line[0])
            lab = c.get_label()
            if lab and not lab.startswith("_"):
                out[lab] = _line_style(line[0])
    for ln in ax.get_lines():
        lab = ln.get_label()
        if ln in seen or not lab or lab.startswith("_"):
            continue
        out[lab] = _line_style(ln)
    for p in ax.patches:
        lab = p.get_label()
        if lab and not lab.startswith("_"):
            out[lab] = ("", _norm_ls(p), False)
    return out


def _line_style(ln) -> Tuple[str, str, bool]:
    m = ln.get_marker()
    m = "" if m in (None, "None", "none", "", " ") else str(m)
    fc = ln.get_markerfacecolor()
    filled = bool(m) and fc not in ("none", "None") and not (
        isinstance(fc, tuple) and len(fc) == 4 and fc[3] == 0)
    return (m, _norm_ls(ln), filled)
