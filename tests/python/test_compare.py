"""``pyaoa reproduce`` tells whether it reproduced the committed results:
pyaoa_study.compare, and the run that ends with its verdict.

The comparison must flag a difference beyond Monte Carlo error and pass
an identical or a re-seeded run of the same size.
"""

import copy
import csv
import math

import pytest

from pyaoa_study import cli as CLI
from pyaoa_study import compare as C
from pyaoa_study import figures as FIG
from pyaoa_study import reproduce as R


def _write(res, out):
    meta = {"command": "pyaoa reproduce", "seed": 1, "trials": 0,
            "quick": True, "figures": [k for k in res if k[0] != "_"],
            "date": "today", "machine": "test", "versions": {}, "wall": 0.0}
    return R.write_outputs(res, out, meta)


@pytest.fixture(scope="module")
def runs(tmp_path_factory, request):
    """Fig. 3 and the noise estimate (C1-C4, C7) at 200 trials, seeds 1
    and 2, written as a run writes them (CSVs read back from disk)."""
    mp = pytest.MonkeyPatch()
    mp.setattr(FIG, "_mpl", lambda: None)  # figures: not the point
    out = {}
    try:
        for seed in (1, 2):
            d = tmp_path_factory.mktemp(f"seed{seed}")
            _write(R.run_experiments(["fig3", "noise"], trials=200, seed=seed),
                   d)
            out[seed] = C.load_tables(d / "data")
    finally:
        mp.undo()
    return out


NAMES = ["fig3", "noise"]


def _row(tables, method, level):
    return next(r for r in tables["fig3.csv"] if r["method"] == method
                and float(r["sigma2_db"]) == level)


def test_identical_run_is_reproduced(runs):
    res = C.compare(runs[1], copy.deepcopy(runs[1]), NAMES)
    assert res["reproduced"] is True
    assert [f["status"] for f in res["figures"]] == ["reproduced"] * 2
    assert [c["status"] for c in res["claims"]] == \
        ["reproduced"] * 4 + ["not compared"] * 2 + ["reproduced"]
    assert "REPRODUCED" in C.final_line(res, "ref")


def test_reseeded_run_is_reproduced(runs):
    """Another seed, same size: independent runs agree within 4 SE."""
    res = C.compare(runs[2], runs[1], NAMES)
    lines = C.report_lines(res)
    assert res["reproduced"] is True, lines
    zs = [float(ln.split(" SE")[-2].rsplit(" ", 1)[-1])
          for ln in lines if ln.startswith(("fig3", "noise"))]
    assert all(0 < z <= C.Z_MAX for z in zs), lines  # measured, not zero


def test_planted_difference_beyond_mc_error_is_flagged(runs):
    """MSD-LS's MSE at -20 dB moved by 5 combined SE: Fig. 3 not
    reproduced, the line names the point and its interval; by 2 SE:
    reproduced."""
    for shift, ok in ((5.0, False), (2.0, True)):
        new = copy.deepcopy(runs[1])
        r, ref = _row(new, "MSD-LS", -20.0), _row(runs[1], "MSD-LS", -20.0)
        se = math.hypot(float(r["mse_se_db"]), float(ref["mse_se_db"]))
        r["mse_db"] = repr(float(r["mse_db"]) + shift * se)
        res = C.compare(new, runs[1], NAMES)
        fig3 = res["figures"][0]
        assert (fig3["status"] == "reproduced") is ok, fig3["line"]
        assert res["reproduced"] is ok
        if not ok:
            assert "NOT reproduced: 1 of" in fig3["line"]
            assert "mse_db [sigma2_db=-20.0, method=MSD-LS]" in fig3["line"]
            assert "allowed +-" in fig3["line"] and "5.0 SE" in fig3["line"]
            assert "NOT reproduced: fig3" in C.final_line(res, "ref")
            assert res["figures"][1]["status"] == "reproduced"  # noise


def test_counts_compared_as_binomial_rates(runs):
    """The MLE's runs at its iteration cap: 0 against 3 agrees, 0 against
    40 of 200 does not."""
    for k, ok in ((3, True), (40, False)):
        new, ref = copy.deepcopy(runs[1]), copy.deepcopy(runs[1])
        _row(new, "MLE", -40.0)["flagged"] = "0"
        _row(ref, "MLE", -40.0)["flagged"] = str(k)
        st = C.compare_figure("fig3", new, ref)
        assert (st["status"] == "reproduced") is ok, st["line"]


def test_a_missing_point_or_unequal_count_is_flagged(runs):
    new = copy.deepcopy(runs[1])
    new["fig3.csv"] = new["fig3.csv"][:-1]
    st = C.compare_figure("fig3", new, runs[1])
    assert st["status"] == "not reproduced"
    assert any("not in this run" in d for d in st["details"])


def test_claim_verdict_flip_is_flagged(runs):
    new = copy.deepcopy(runs[1])
    c4 = next(c for c in new["claims.csv"] if c["claim"] == "C4")
    c4["verdict"] = "holds" if c4["verdict"] != "holds" else "partly"
    res = C.compare(new, runs[1], NAMES)
    line = next(c["line"] for c in res["claims"] if c["claim"] == "C4")
    assert line.startswith("C4 (MLE is almost identical to the CRLB): "
                           "NOT reproduced"), line
    assert "its values agree" in line  # a verdict at its criterion's edge
    assert res["reproduced"] is False


def test_claim_value_beyond_mc_error_is_flagged(runs):
    new = copy.deepcopy(runs[1])
    c7 = next(c for c in new["claims.csv"] if c["claim"] == "C7")
    a, b = C._quoted(c7["measured"]).popitem()[1][:2]
    c7["measured"] = c7["measured"].replace(f"{a:.3f} ± {b:.3f}",
                                            f"{a + 10 * b + 0.01:.3f} ± {b:.3f}")
    assert c7["measured"] != next(c for c in runs[1]["claims.csv"]
                                  if c["claim"] == "C7")["measured"]
    res = C.compare(new, runs[1], NAMES)
    st = next(c for c in res["claims"] if c["claim"] == "C7")
    assert st["status"] == "not reproduced", st["line"]


def test_other_trial_count_is_not_compared(runs):
    new = copy.deepcopy(runs[1])
    for r in new["fig3.csv"]:
        r["trials"] = "8000"
    res = C.compare(new, runs[1], ["fig3"])
    assert res["figures"][0]["status"] == "not compared"
    assert "8000 trials per point, the committed results 200" in \
        res["figures"][0]["line"]
    assert all(c["status"] == "not compared" for c in res["claims"])
    assert res["reproduced"] is None
    assert "not compared" in C.final_line(res, "ref")


def test_committed_docs_compare_equal_to_themselves():
    """The committed docs/data parse, and every figure and claim of them
    is compared (none skipped for want of a column)."""
    ref = C.load_tables(C.default_reference() / "data")
    res = C.compare(ref, copy.deepcopy(ref), list(R.FIGURES))
    assert res["reproduced"] is True and not res["partial"], \
        C.report_lines(res)
    assert len(res["figures"]) == 8 and len(res["claims"]) == 7
    n = sum(int(f["line"].split(": reproduced: ")[1].split()[0])
            for f in res["figures"])
    assert n > 1000  # every curve's points, not a sample


def test_update_docs_refuses_non_canonical_runs(capsys, tmp_path):
    for argv in (["--update-docs", "--quick"],
                 ["--update-docs", "--seed", "2"],
                 ["--update-docs", "--figure", "fig3"],
                 ["--update-docs", "--out", str(tmp_path)]):
        assert CLI.main(argv) == 2, argv
        err = capsys.readouterr().err
        assert err.startswith("pyaoa: error: --update-docs") and \
            err.count("\n") == 1, err
    assert list(tmp_path.iterdir()) == []


@pytest.mark.slow
def test_default_run_writes_its_folder_and_update_docs_the_docs(
        tmp_path, monkeypatch, capsys):
    """The canonical run (here shrunk to 20 trials) from a checkout writes
    build/reproduction and compares with the committed docs/; only
    --update-docs writes docs/.  Its last line is the verdict."""
    import pyaoa_study.experiments as E

    monkeypatch.setattr(FIG, "_mpl", lambda: None)
    monkeypatch.setattr(CLI, "DEFAULT_TRIALS", 20)
    monkeypatch.setattr(E, "DEFAULT_TRIALS", 20)
    docs = tmp_path / "docs"
    docs.mkdir()
    (tmp_path / "pyproject.toml").write_text("")
    monkeypatch.setattr(C, "default_reference", lambda: docs)
    monkeypatch.chdir(tmp_path)
    # nothing committed yet: written, not compared
    assert CLI.main(["--update-docs"]) == 0
    out = capsys.readouterr().out.splitlines()
    assert (docs / "REPRODUCTION.md").is_file()
    assert "not compared" in out[-1]
    before = {f.name: f.read_bytes() for f in (docs / "data").iterdir()}
    # the default run: its own folder, docs/ untouched, reproduced
    assert CLI.main([]) == 0
    out = capsys.readouterr().out.splitlines()
    own = tmp_path / "build" / "reproduction"
    assert (own / "REPRODUCTION.md").is_file()
    assert {f.name: f.read_bytes() for f in (docs / "data").iterdir()} == \
        before
    assert out[-1].startswith(f"Committed results ({docs / 'data'}) "
                              "REPRODUCED"), out[-1]
    assert sum(ln.startswith(("fig", "noise", "wls", "integrity", "tracking"))
               and ": reproduced: " in ln for ln in out) == 7
    with open(own / "data" / "claims.csv", newline="") as fh:
        assert len(list(csv.DictReader(fh))) == 7
    md = (own / "REPRODUCTION.md").read_text()
    assert "python -m pyaoa reproduce" in md
