"""The study's figures are ready for a paper: print sizes, TrueType fonts,
no titles, series told apart in greyscale, the integrity figure in words
on a linear dB axis (pyaoa_study.figstyle, figplots, integrity_report).

Drawn from small runs: the layout does not depend on the trial count.
"""

import re

import pytest

from pyaoa_study import figures as FIG

pytestmark = pytest.mark.skipif(not FIG.available(),
                                reason="matplotlib not installed")

#: the /Subtype of every font object of a PDF
_FONT = re.compile(rb"/Subtype /(Type3|Type1C?|MMType1|TrueType|Type0|"
                   rb"CIDFontType[02])\b")

DRAWN = ("fig3", "fig4", "fig5", "noise", "wls", "integrity", "tracking")


@pytest.fixture(scope="module")
def res():
    from pyaoa_study import reproduce as R
    return R.run_experiments(list(DRAWN), trials=24, seed=3)


@pytest.fixture(scope="module")
def figs(res):
    from pyaoa_study import figplots, figstyle
    plt = FIG._mpl()
    out = {}
    with plt.rc_context(figstyle.RC):
        for exp in DRAWN:
            fig = figplots.DRAW[exp](plt, res[exp])
            fig.canvas.draw()  # lay out, as when saved
            out[exp] = fig
    yield out
    for fig in out.values():
        plt.close(fig)


def _axes(fig):
    """The data axes (not colour bars or legends)."""
    return [ax for ax in fig.axes if ax.get_lines() or ax.patches
            or ax.containers]


def test_sizes_column_or_page(figs):
    """One column (3.5 in) unless panels sit side by side (7.16 in); at
    most a page tall."""
    from pyaoa_study.figstyle import COLUMN, PAGE
    for exp, fig in figs.items():
        w, h = fig.get_size_inches()
        cols = len({round(ax.get_position().x0, 2) for ax in _axes(fig)})
        assert w == pytest.approx(PAGE if cols > 1 else COLUMN), (exp, w, cols)
        assert h <= 9.0, exp
    assert figs["fig3"].get_size_inches()[0] == pytest.approx(3.5)
    assert figs["fig5"].get_size_inches()[0] == pytest.approx(7.16)


def test_no_titles(figs):
    for exp, fig in figs.items():
        sup = getattr(fig, "_suptitle", None)
        assert sup is None or not sup.get_text(), exp
        for ax in fig.axes:
            for loc in ("left", "center", "right"):
                assert ax.get_title(loc=loc) == "", (exp, loc)


def test_fonts_legible_at_print_size(figs):
    """Every visible text 6.5 pt or more (axis labels 8, ticks 7.5,
    legends 6.5-7) and at most 9 pt."""
    for exp, fig in figs.items():
        for t in fig.findobj(lambda a: hasattr(a, "get_fontsize")
                             and hasattr(a, "get_text")):
            if t.get_visible() and t.get_text().strip():
                assert 6.5 <= t.get_fontsize() <= 9.0, (exp, t.get_text(),
                                                        t.get_fontsize())


def test_series_distinct_in_greyscale(figs):
    """On every axis, each labelled series has its own (marker, line
    style) pair: the figure reads without colour."""
    from pyaoa_study.figstyle import series_styles
    counted = {}
    for exp, fig in figs.items():
        for i, ax in enumerate(_axes(fig)):
            st = series_styles(ax)
            pairs = [(m, ls) for m, ls, _ in st.values()]
            assert len(set(pairs)) == len(pairs), (exp, i, st)
            counted[(exp, i)] = len(st)
    # the nine methods of Figs. 3 and 4, on both panels (the CRLB is the
    # zero line of the lower one)
    assert counted[("fig3", 0)] == 9 and counted[("fig3", 1)] == 8
    assert counted[("fig4", 0)] == 9
    assert counted[("noise", 0)] == 6  # three estimators, mean and median
    assert counted[("wls", 0)] == 4  # two histograms, two reference curves


def test_series_styles_sees_a_clash():
    """The helper of the test above does tell two series apart only by
    marker and line style: two colours alone are a clash."""
    from pyaoa_study.figstyle import series_styles
    plt = FIG._mpl()
    fig, ax = plt.subplots()
    ax.plot([0, 1], [0, 1], "o-", color="r", label="a")
    ax.plot([0, 1], [1, 2], "o-", color="b", label="b")
    ax.errorbar([0, 1], [2, 3], yerr=[0.1, 0.1], fmt="s--", label="c")
    st = series_styles(ax)
    plt.close(fig)
    assert st["a"][:2] == st["b"][:2] and st["c"][:2] == ("s", "(3.7, 1.6)")


def test_integrity_in_words_on_a_linear_db_axis(figs, res):
    from pyaoa_study.integrity_report import row_label
    a = figs["integrity"].axes[0]
    assert a.get_xscale() == "linear"
    labels = [t.get_text() for t in a.get_yticklabels()]
    assert labels == [row_label(r) for r in res["integrity"]["rows"]]
    assert len(labels) == len(res["integrity"]["rows"])
    for lab in labels:
        low = lab.lower()
        assert not re.search(r"hetero|gps|position_sigma|_", low), lab
        assert ":" in lab  # case: method
    assert any("unequal UAV noise" in t for t in labels)
    assert any("UAV position error" in t for t in labels)
    assert "dB" in a.get_xlabel()


def test_pdf_fonts_are_truetype_not_type3(res, tmp_path):
    """--format pdf embeds TrueType (Type 42) fonts, never Type 3, even
    when the caller's rcParams ask for Type 3."""
    import matplotlib
    with matplotlib.rc_context({"pdf.fonttype": 3}):
        made = FIG.write_figures({"fig3": res["fig3"],
                                  "integrity": res["integrity"]},
                                 tmp_path, ["pdf"])
    assert made == ["fig3.pdf", "integrity.pdf"]
    for name in made:
        pdf = (tmp_path / name).read_bytes()
        assert pdf.startswith(b"%PDF")
        kinds = set(_FONT.findall(pdf))
        # Type 42: TrueType outlines (FontFile2), as simple TrueType fonts
        # or CID-keyed (Type0 over CIDFontType2)
        assert kinds and kinds <= {b"TrueType", b"Type0", b"CIDFontType2"}, \
            (name, kinds)
        assert b"/Type3" not in pdf and b"/FontFile2" in pdf, name


def test_pdf_type3_check_can_fail(res, tmp_path):
    """The check above sees a Type 3 font when one is there."""
    plt = FIG._mpl()
    fig, ax = plt.subplots()
    ax.set_xlabel("x")
    with plt.rc_context({"pdf.fonttype": 3}):
        fig.savefig(tmp_path / "t3.pdf")
    plt.close(fig)
    pdf = (tmp_path / "t3.pdf").read_bytes()
    assert b"Type3" in set(_FONT.findall(pdf))


def test_png_at_300_dpi(res, tmp_path):
    import struct
    made = FIG.write_figures({"fig5": res["fig5"]}, tmp_path, ["png"])
    png = (tmp_path / made[0]).read_bytes()
    i = png.index(b"pHYs")
    ppm = struct.unpack(">I", png[i + 4:i + 8])[0]
    assert ppm * 0.0254 == pytest.approx(300, abs=0.5)
    w = struct.unpack(">I", png[16:20])[0]
    assert w == pytest.approx(7.16 * 300, abs=2)  # the page width
