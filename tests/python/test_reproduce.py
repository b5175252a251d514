"""Tests of the study (pyaoa_study: experiments, claims, report) and of
``pyaoa reproduce``.

Small trial counts; every statistical assertion states its margin in units
of the Monte Carlo standard error measured in the same run, and the trial
count is chosen so that the margin can resolve the tolerance.
"""

import csv
import math
import os
import re
import subprocess
import sys
from dataclasses import replace

import numpy as np
import pytest

import pyaoa
from pyaoa_study import claims as CL
from pyaoa_study import engine
from pyaoa_study import cli as CLI
from pyaoa_study import experiments as E
from pyaoa_study import figures as FIG
from pyaoa_study import methods as MT
from pyaoa_study import report as REP
from pyaoa_study import reproduce as R
from pyaoa_study import stats as S
from pyaoa_study.scenario import paper_scenario

STATS = {"n", "n_fail", "mse", "mse_db", "mse_se_db", "median_db", "p99_db"}


def _cols(rows):
    return set().union(*(r.keys() for r in rows))


# --------------------------------------------------------------------------
# helpers

def test_error_stats_counts_failures():
    st = S.error_stats([1.0, 2.0, np.nan, np.inf, 3.0])
    assert st["n"] == 3 and st["n_fail"] == 2
    assert st["mse"] == pytest.approx(2.0)
    assert st["mse_db"] == pytest.approx(10 * math.log10(2.0))
    assert st["median_db"] == pytest.approx(10 * math.log10(2.0))


def test_paired_difference_and_its_error():
    rng = np.random.default_rng(0)
    a = rng.chisquare(3, 4000)
    d, se = S.paired_db_diff(2.0 * a, a)  # exactly 3.01 dB, no spread
    assert d == pytest.approx(10 * math.log10(2.0))
    assert se == pytest.approx(0.0, abs=1e-12)
    d, se = S.paired_db_diff(a, rng.chisquare(3, 4000))
    assert abs(d) <= 4 * se and 0 < se < 0.3


def test_chi2_and_f_helpers():
    assert S.chi2_3_quantile(0.95) == pytest.approx(S.CHI2_3_Q95, rel=1e-9)
    assert float(S.chi2_3_cdf(S.CHI2_3_Q95)) == pytest.approx(0.95, abs=1e-12)
    # reference values from scipy.stats.f.sf (F(3, d2) -> chi2(3)/3)
    assert S.f_tail(S.CHI2_3_Q95 / 3, 3, 37) == pytest.approx(0.0662846807, abs=1e-8)
    assert S.f_tail(S.CHI2_3_Q95 / 3, 3, 1000) == pytest.approx(0.0505970252, abs=1e-8)
    assert S.f_tail(1.0, 3, 10) == pytest.approx(0.4323372030, abs=1e-8)
    mean, frac = S.nees_reference(20, estimated=True)
    assert mean == pytest.approx(3 * 37 / 35) and 0.05 < frac < 0.08
    assert S.nees_reference(20, estimated=False) == (3.0, 0.05)


def test_run_methods_counts_failures_never_drops():
    scen = paper_scenario(6, m=8, sigma2_db=-30, rng=3)
    az = scen.azimuth.copy()
    az[2, 0] = np.nan  # one broken trial: the core must report it
    scen = replace(scen, azimuth=az)
    runs = MT.run_methods(scen, ["MSD-LS", "CIS K=3", "MSD-WLS P=1", "MLE"])
    for name in ("MSD-LS", "CIS K=3", "MSD-WLS P=1"):
        sq = runs[name]["sq"]
        assert sq.shape == (6,)
        assert np.isnan(sq[2]) and np.isfinite(np.delete(sq, 2)).all(), name
        st = S.error_stats(sq)
        assert (st["n"], st["n_fail"]) == (5, 1), name


def test_core_methods_are_the_public_functions():
    scen = paper_scenario(4, m=10, sigma2_db=-30, rng=1)
    pos, flagged = MT.method_fn("MSD-WLS P=1")(scen)
    b = pyaoa.msd_wls(scen.positions, scen.azimuth, scen.elevation, passes=1,
                      on_error="nan")
    np.testing.assert_array_equal(pos, b.position)
    assert flagged == 0
    pos, _ = MT.method_fn("CIS K=3")(scen)
    c = pyaoa.cis(scen.positions, scen.azimuth, scen.elevation, iterations=3)
    np.testing.assert_array_equal(pos, c.position)
    with pytest.raises(ValueError, match="unknown method"):
        MT.method_fn("CIS")


# --------------------------------------------------------------------------
# the paper's noise model: not clipped

def test_scenario_does_not_clip_elevations():
    """At 0 dB (sigma = 1 rad) many noisy elevations are past the pole; they
    are the true angle plus the drawn noise, bit for bit (no clip, no fold),
    and none comes near the core's 2 pi bound."""
    s = paper_scenario(2000, m=20, sigma2_db=0.0, rng=11)
    past = np.abs(s.elevation) > np.pi / 2
    assert np.count_nonzero(past) > 1000         # about 1 in 5 at 0 dB
    assert not np.any(np.abs(s.elevation) == np.pi / 2)
    rng = np.random.default_rng(11)
    rng.uniform(size=(2000, 20, 3))              # the positions' draw
    rng.standard_normal((2000, 20))              # the azimuth noise
    expect = s.true_elevation + rng.standard_normal((2000, 20))
    np.testing.assert_array_equal(s.elevation, expect)
    assert s.wrapped_elevations == 0
    assert np.max(np.abs(s.elevation)) < 2 * np.pi


def test_scenario_wraps_only_beyond_two_pi():
    """Far above the study's noise (sigma^2 = 20 dB, sigma = 10 rad) an
    elevation can pass 2 pi: wrapped by whole turns (the same angle),
    counted; every other one as drawn, bit for bit."""
    from pyaoa_study.scenario import wrap_angle

    s = paper_scenario(200, m=20, sigma2_db=20.0, rng=5)
    rng = np.random.default_rng(5)
    rng.uniform(size=(200, 20, 3))
    rng.standard_normal((200, 20))
    drawn = s.true_elevation + 10.0 * rng.standard_normal((200, 20))
    beyond = np.abs(drawn) > 2 * np.pi
    assert s.wrapped_elevations == np.count_nonzero(beyond) > 0
    np.testing.assert_array_equal(s.elevation[~beyond], drawn[~beyond])
    np.testing.assert_array_equal(s.elevation[beyond], wrap_angle(drawn[beyond]))
    assert np.max(np.abs(s.elevation)) <= 2 * np.pi
    r = pyaoa.msd_ls(s.positions, s.azimuth, s.elevation, on_error="nan")
    assert np.all(np.asarray(r.status) != pyaoa.ERR_RANGE)


def _fold(s):
    """The scenario's bearings with every past-pole elevation folded:
    (az, el) -> (az + pi, +-pi - el), the same bearing inside the poles."""
    past = np.abs(s.elevation) > np.pi / 2
    el = np.where(past, np.sign(s.elevation) * np.pi - s.elevation, s.elevation)
    return np.where(past, s.azimuth + np.pi, s.azimuth), el


@pytest.mark.parametrize("fn", [
    lambda s: pyaoa.msd_ls(s.positions, s.azimuth, s.elevation),
    lambda s: pyaoa.cis(s.positions, s.azimuth, s.elevation, iterations=3),
    lambda s: pyaoa.msd_wls(s.positions, s.azimuth, s.elevation, passes=1),
], ids=["msd_ls", "cis", "msd_wls"])
def test_estimators_accept_the_unclipped_batch(fn):
    """The unclipped 0 dB batch, past-pole elevations included, is accepted
    (default on_error raises on any bad case) and gives the estimate of the
    same bearings folded to (az + pi, pi - el)."""
    s = paper_scenario(500, m=20, sigma2_db=0.0, rng=12)
    assert np.any(np.abs(s.elevation) > np.pi / 2)
    r = fn(s)
    assert np.all(np.asarray(r.status) == pyaoa.OK)
    az, el = _fold(s)
    folded = fn(replace(s, azimuth=az, elevation=el))
    np.testing.assert_allclose(folded.position, r.position,
                               rtol=1e-9, atol=1e-9)


def test_tan_form_rows_of_a_past_pole_bearing_are_those_of_its_fold():
    """The conventional LS's rows at (az, el) past the pole and at the
    folded (az + pi, pi - el) agree: tan has period pi, so the tan form
    keeps meaning the same two planes past the pole."""
    from pyaoa_study.baselines import conventional_ls

    s = paper_scenario(300, m=20, sigma2_db=0.0, rng=13)
    assert np.any(np.abs(s.elevation) > np.pi / 2)
    az, el = _fold(s)
    given = conventional_ls(s.positions, s.azimuth, s.elevation)
    folded = conventional_ls(s.positions, az, el)
    ok = np.all(np.isfinite(given), axis=-1)
    assert ok.mean() > 0.99
    np.testing.assert_allclose(folded[ok], given[ok], rtol=1e-6,
                               atol=1e-6 * 50.0)


def test_past_pole_info_counts_and_splits():
    """fig3's past_pole rows: the counts and the largest |el| are those of
    the scenario the point drew, and both groups of trials have an MSE."""
    r = E.fig3(trials=200, sigma2_db=(0.0,), methods=("LS", "MSD-LS"))
    info = r["past_pole"][0]
    s = paper_scenario(200, m=20, sigma2_db=0.0, rng=engine.chunk_rng(1, (E._EXP_ID["fig3"], 0, 0)))
    past = np.abs(s.elevation) > np.pi / 2
    assert info["past_pole_elevations"] == np.count_nonzero(past) > 0
    assert info["past_pole_trials"] == np.count_nonzero(past.any(axis=-1))
    assert info["max_abs_el"] == np.max(np.abs(s.elevation)) > np.pi / 2
    assert info["wrapped_elevations"] == 0
    assert math.isfinite(info["max_abs_tan_el"])
    for tag in ("ls", "msd_ls"):
        assert math.isfinite(info[f"{tag}_mse_db_past_pole"])
        assert math.isfinite(info[f"{tag}_mse_db_other"])


# --------------------------------------------------------------------------
# each experiment: tiny run, documented columns

def test_fig3_columns():
    r = E.fig3(trials=30, sigma2_db=(-30.0, -10.0))
    assert len(r["rows"]) == 2 * len(E.DEFAULT_METHODS)
    assert {"sigma2_db", *E.ROW_COLUMNS} <= _cols(r["rows"])
    assert {(s, m) for s in (-30.0, -10.0) for m in E.DEFAULT_METHODS} == set(r["errors"])
    assert all(v.shape == (30,) for v in r["errors"].values())
    assert {"sigma2_db", "past_pole_trials", "past_pole_elevations",
            "max_abs_el", "max_abs_tan_el", "wrapped_elevations",
            "ls_mse_db_past_pole", "ls_mse_db_other",
            "msd_ls_mse_db_past_pole", "msd_ls_mse_db_other"} \
        <= _cols(r["past_pole"])
    for row in r["rows"]:
        assert row["n"] + row["n_fail"] == 30


def test_fig4_columns():
    r = E.fig4(trials=20, m_values=(4, 10), methods=("CRLB", "MSD-LS", "MLE"))
    assert len(r["rows"]) == 6
    assert {"m", *E.ROW_COLUMNS} <= _cols(r["rows"])


def test_fig5_columns_and_summary():
    r = E.fig5(trials=40, sigma2_db=(-20.0,), iterations=4)
    assert {"sigma2_db", "init", "k", "trials", *STATS} <= _cols(r["rows"])
    assert len(r["rows"]) == 3 * 5  # random, ls, conv-ls x K = 0..4
    s = r["summary"][0]
    for k in ("slope_initial_db", "slope_initial_se_db", "slope_mean_db",
              "random_gap_db", "converged_fraction", "ls_k_within_0p1",
              "ls_k0_db", "ls_klast_db", "ls_gain_db", "convls_k_within_0p1",
              "n_fail"):
        assert k in s
    # K = 0 from the MSD-LS start is MSD-LS, bit for bit
    scen = paper_scenario(40, m=20, sigma2_db=-20.0, rng=engine.chunk_rng(1, (E._EXP_ID["fig5"], 0, 0)))
    m = pyaoa.msd_ls(scen.positions, scen.azimuth, scen.elevation)
    want = S.error_stats(np.sum((m.position - scen.source) ** 2, -1))["mse_db"]
    assert s["ls_k0_db"] == want


def test_noise_columns():
    r = E.noise(trials=30, sigma2_db=(-20.0,), m_values=(10,))
    assert {"sweep", "sigma2_db", "m", "estimator", "trials", "n", "n_fail",
            "mean_ratio", "mean_ratio_se", "median_ratio",
            "std_ratio"} <= _cols(r["rows"])
    assert len(r["rows"]) == 6
    assert {r_["estimator"] for r_ in r["rows"]} == {
        "CIS sigma2_paper", "CIS sigma2", "MSD-WLS sigma2"}


def test_wls_columns():
    r = E.wls(trials=30, sigma2_db=(-30.0,), passes=(1,))
    assert len(r["rows"]) == 2  # estimated and true sigma
    assert {"sigma2_db", "passes", "sigma_mode", "crlb_db", "gap_db",
            "gap_se_db", "trace_db", "trace_ratio", "nees_mean", "nees_se",
            "nees_median", "nees_frac_q95", "nees_ref_mean",
            *STATS} <= _cols(r["rows"])
    assert len(r["hist"]) == 2 * (len(E.NEES_PROBS) + 1)
    for mode in ("estimated", "true"):
        h = [x for x in r["hist"] if x["sigma_mode"] == mode]
        assert sum(x["count"] for x in h) == 30
        assert sum(x["expected"] for x in h) == pytest.approx(1.0)


def test_timing_columns():
    r = E.timing(trials=20, repeats=1, methods=("MSD-LS", "MSD-WLS P=1"))
    assert [x["method"] for x in r["rows"]] == ["MSD-LS", "MSD-WLS P=1"]
    assert all(x["seconds_per_1000"] > 0 for x in r["rows"])


# --------------------------------------------------------------------------
# statistical checks with honest margins

def test_consistent_noise_estimators_within_10_percent():
    """Mean ratio to the truth within +-10 % at sigma^2 <= -20 dB: the whole
    3-SE interval must lie inside, so a lucky seed cannot pass it."""
    r = E.noise(trials=1000, sigma2_db=(-30.0, -20.0), m_values=(), seed=7)
    for row in r["rows"]:
        if row["estimator"] == "CIS sigma2_paper":
            # the paper's formula: far off (about M times too large)
            assert row["mean_ratio"] - 3 * row["mean_ratio_se"] > 5
            continue
        assert row["n_fail"] == 0
        assert 3 * row["mean_ratio_se"] < 0.05  # resolves the tolerance
        assert abs(row["mean_ratio"] - 1) + 3 * row["mean_ratio_se"] <= 0.10, row


def test_msd_wls_near_crlb_at_minus_30_db():
    """MSD-WLS (P=1) MSE within 0.5 dB of the CRLB at -30 dB.  1000 trials
    make 3 SE of the paired gap smaller than the 0.5 dB tolerance."""
    r = E.wls(trials=1000, sigma2_db=(-30.0,), passes=(1,), seed=11)
    row = [x for x in r["rows"] if x["sigma_mode"] == "true"][0]
    assert row["n_fail"] == 0
    assert 3 * row["gap_se_db"] < 0.5
    assert abs(row["gap_db"]) <= 0.5, row
    # and its covariance is calibrated to within the Monte Carlo spread
    assert abs(row["nees_mean"] - 3) <= 4 * row["nees_se"] + 0.3, row


def test_claims_table_from_small_run():
    res = R.run_experiments(["fig3", "fig5", "noise"], trials=60, seed=2)
    claims = CL.evaluate_claims(res)
    assert [c["claim"] for c in claims] == [f"C{i}" for i in range(1, 8)]
    for c in claims:
        assert c["verdict"] in ("holds", "partly", "does not hold")
        assert c["measured"] and c["criterion"] and c["statement"]
    part = CL.evaluate_claims({"fig5": res["fig5"], "_seconds": {}})
    assert [c["verdict"] for c in part][:4] == ["not measured"] * 4


# --------------------------------------------------------------------------
# outputs and the command line

def test_default_out_dir(tmp_path):
    assert R.default_out_dir(tmp_path) == tmp_path / "aoa-reproduction"
    assert R.default_out_dir(tmp_path, canonical=False) == \
        tmp_path / "aoa-reproduction-scratch"
    (tmp_path / "docs").mkdir()
    (tmp_path / "pyproject.toml").write_text("")
    # in a checkout: its own folder, never the committed docs/
    assert R.default_out_dir(tmp_path) == tmp_path / "build" / "reproduction"
    assert R.default_out_dir(tmp_path, canonical=False) == \
        tmp_path / "build" / "reproduce-scratch"


@pytest.mark.slow
def test_quick_run_never_writes_the_committed_docs(tmp_path, monkeypatch,
                                                   capsys):
    """From the repository root, --quick goes to the scratch directory (and
    says where at the end); docs/ is left alone."""
    (tmp_path / "docs").mkdir()
    (tmp_path / "pyproject.toml").write_text("")
    monkeypatch.chdir(tmp_path)
    assert CLI.main(["--quick", "--trials", "20", "--figure", "noise"]) == 0
    err = capsys.readouterr().err
    scratch = tmp_path / "build" / "reproduce-scratch"
    assert list((tmp_path / "docs").iterdir()) == []
    assert (scratch / "data" / "noise.csv").is_file()
    assert f"outputs in {scratch}" in err.splitlines()[-1]
    # --out still chooses
    assert CLI.main(["--quick", "--trials", "20", "--figure", "noise",
                     "--out", "docs"]) == 0
    assert (tmp_path / "docs" / "data" / "noise.csv").is_file()


def test_canonical_run_is_the_only_one_for_docs():
    p = CLI.build_parser()
    assert CLI._canonical(p.parse_args([]))
    assert CLI._canonical(p.parse_args(["--trials", str(E.DEFAULT_TRIALS)]))
    for argv in (["--quick"], ["--trials", "100"], ["--seed", "2"],
                 ["--figure", "fig3"]):
        assert not CLI._canonical(p.parse_args(argv)), argv


def _data_bytes(out):
    return {f.name: f.read_bytes() for f in sorted((out / "data").iterdir())}


@pytest.mark.slow
def test_rerun_same_seed_rewrites_data_byte_for_byte(tmp_path, capsys,
                                                     monkeypatch):
    """Two quick runs with the same seed: every data CSV but timings.csv
    identical to the byte; the wall-clock times are all in timings.csv."""
    monkeypatch.setattr(FIG, "_mpl", lambda: None)  # figures: not the point
    a, b = tmp_path / "a", tmp_path / "b"
    for out in (a, b):
        assert CLI.main(["--quick", "--trials", "30", "--out", str(out)]) == 0
    da, db = _data_bytes(a), _data_bytes(b)
    assert set(da) == set(db) and R.TIMINGS_CSV in da
    same = {n: da[n] == db[n] for n in da if n != R.TIMINGS_CSV}
    assert all(same.values()), same
    for name, data in da.items():
        header = data.decode().splitlines()[0].split(",")
        assert ("seconds" in header) == (name == R.TIMINGS_CSV), name
    with open(a / "data" / R.TIMINGS_CSV, newline="") as fh:
        rows = list(csv.DictReader(fh))
    assert {r["experiment"] for r in rows} == set(R.FIGURES)
    assert all(float(r["seconds"]) > 0 for r in rows)
    # the timing experiment's rows carry the MSE of their batch
    tm = [r for r in rows if r["experiment"] == "timing"
          and r["method"] != "(whole experiment)"]
    assert tm and all(r["mse_db"] and r["seconds_per_1000"] for r in tm)


def test_without_matplotlib_writes_a_note(tmp_path, monkeypatch):
    res = R.run_experiments(["noise"], trials=20, seed=1)
    # matplotlib not importable, as in a venv without the plot extra
    for name in [m for m in sys.modules if m.split(".")[0] == "matplotlib"]:
        monkeypatch.setitem(sys.modules, name, None)
    monkeypatch.setitem(sys.modules, "matplotlib", None)
    monkeypatch.delitem(sys.modules, "pyaoa_study.figplots", raising=False)
    assert not FIG.available()
    meta = {"command": "pyaoa reproduce", "seed": 1, "trials": 20,
            "quick": True, "figures": ["noise"], "date": "today",
            "machine": "test", "versions": {}, "wall": 0.0}
    out = R.write_outputs(res, tmp_path, meta)
    assert out["figures"] is None
    assert not (tmp_path / "figures").exists()
    # a partial run writes its own report, never over the full one
    assert out["markdown"] == tmp_path / "REPRODUCTION-noise.md"
    assert not (tmp_path / "REPRODUCTION.md").exists()
    md = out["markdown"].read_text()
    assert "not drawn" in md and "matplotlib" in md
    # and the CLI says so in one line
    assert FIG.MISSING.count("\n") == 0 and "pip install" in FIG.MISSING
    assert (tmp_path / "data" / "noise.csv").is_file()


def _check_quick_outputs(out, stderr):
    """What a --quick run leaves behind: every CSV, the report with its
    seven claims, progress on stderr, figures when matplotlib is there."""
    assert "fig3" in stderr and "done" in stderr  # progress on stderr
    for name in ("fig3.csv", "fig3_past_pole.csv", "fig4.csv", "fig5.csv",
                 "fig5_summary.csv", "noise.csv", "wls.csv",
                 "wls_nees_hist.csv", "timings.csv", "claims.csv"):
        f = out / "data" / name
        assert f.is_file(), name
        with open(f, newline="") as fh:
            rows = list(csv.DictReader(fh))
        assert rows, name
    md = (out / "REPRODUCTION.md").read_text()
    claim_rows = [ln for ln in md.splitlines() if re.match(r"^\| C[1-7] \|", ln)]
    assert [ln.split("|")[1].strip() for ln in claim_rows] == \
        [f"C{i}" for i in range(1, 8)]
    assert "pyaoa reproduce" in md and "--quick" in md
    # every placeholder filled, every block marker consumed
    assert "$" not in md and "<!--" not in md
    for heading in ("## How it was produced", "## Claims",
                    "## Fig. 3: MSE vs noise level", "## Fig. 4:",
                    "## Fig. 5: CIS convergence", "## Noise-level estimate",
                    "## MSD-WLS: efficiency", "## Timing (same run)",
                    "## Recommendation per use case",
                    "## Failures and flagged cases"):
        assert heading in md, heading
    try:
        import matplotlib  # noqa: F401
    except ImportError:
        assert "not drawn" in md
    else:
        assert (out / "figures" / "fig3.png").is_file()
        assert "![Fig. 3](figures/fig3.png)" in md


@pytest.mark.slow
def test_main_quick_in_process(tmp_path, capsys):
    out = tmp_path / "out"
    assert CLI.main(["--quick", "--trials", "40", "--out", str(out)]) == 0
    cap = capsys.readouterr()
    lines = cap.out.splitlines()
    # the claims, named in words, then the comparison (not comparable:
    # 40 trials against the committed 8000), and the verdict last
    assert [ln.split(" (")[0] for ln in lines[:7]] == \
        [f"C{i}" for i in range(1, 8)]
    assert lines[4].startswith("C5 (CIS converges from any initial value")
    assert lines[-1].startswith("Committed results (") and \
        "not compared" in lines[-1]
    assert any(ln.startswith("fig3 (Fig. 3, MSE vs noise level): not "
                             "compared: 40 trials") for ln in lines)
    _check_quick_outputs(out, cap.err)


def test_main_options(capsys):
    assert CLI.main(["--help"]) == 0
    assert "--trials" in capsys.readouterr().out
    assert CLI.main(["--trials", "1"]) == 2
    assert "must be >= 2" in capsys.readouterr().err
    assert CLI.main(["--figure", "fig9"]) == 2
    assert CLI.main(["--seed", "-1"]) == 2
    assert "must be >= 0" in capsys.readouterr().err


def test_trials_upper_bound(capsys):
    """--trials 10**12 is an argparse error naming the option, not an
    internal error after minutes of allocation."""
    assert CLI.main(["--trials", str(10**12)]) == 2
    err = capsys.readouterr().err
    assert "argument --trials" in err and "must be <= 1 000 000" in err
    assert CLI.main(["--trials", str(CLI.MAX_TRIALS + 1)]) == 2
    assert CLI.build_parser().parse_args(
        ["--trials", str(CLI.MAX_TRIALS)]).trials == CLI.MAX_TRIALS
    assert CLI.main(["--format", "jpg"]) == 2
    assert "argument --format" in capsys.readouterr().err


def test_main_out_is_a_file_fails_before_the_work(tmp_path, capsys):
    """--out naming a regular file is bad input: exit 2 (docs/CLI.md), one
    line, before any experiment."""
    f = tmp_path / "a_file"
    f.write_text("")
    assert CLI.main(["--quick", "--out", str(f)]) == 2
    err = capsys.readouterr().err
    assert err.startswith("pyaoa: error: --out") and "not a directory" in err
    assert err.count("\n") == 1
    assert "fig3" not in err  # no experiment ran


def test_cli_out_is_a_file_exits_2(tmp_path):
    """The same through ``python -m pyaoa reproduce``: exit 2, one line."""
    f = tmp_path / "a_file"
    f.write_text("")
    p = subprocess.run([sys.executable, "-m", "pyaoa", "reproduce", "--quick",
                        "--out", str(f)], capture_output=True, text=True,
                       cwd=tmp_path, timeout=120, env=dict(os.environ))
    assert p.returncode == 2, p.stderr
    assert p.stderr.startswith("pyaoa: error: --out")
    assert p.stderr.count("\n") == 1 and p.stdout == ""


def _tree_bytes(root):
    return {str(f.relative_to(root)): f.read_bytes()
            for f in sorted(root.rglob("*")) if f.is_file()}


def test_partial_run_refuses_a_full_runs_directory(tmp_path, capsys,
                                                   monkeypatch):
    """A partial run into a directory holding a full run (the committed
    docs/, say) would replace data/claims.csv (C5-C7 "not measured"),
    data/timings.csv and its experiment's CSVs under the full report: it is
    refused (exit 2, one line naming the files), before any work, and
    every file is left byte for byte.  Into an empty directory it runs."""
    monkeypatch.setattr(FIG, "_mpl", lambda: None)  # figures: not the point
    out = tmp_path / "docs"
    assert CLI.main(["--quick", "--trials", "20", "--out", str(out)]) == 0
    capsys.readouterr()
    before = _tree_bytes(out)
    assert "REPRODUCTION.md" in before and "data/claims.csv" in before
    for fig in ("fig3", "noise", "timing"):
        assert CLI.main(["--quick", "--trials", "20", "--figure", fig,
                         "--out", str(out)]) == 2
        err = capsys.readouterr().err
        assert err.startswith("pyaoa: error: --out") and err.count("\n") == 1
        assert "holds a full run" in err and "data/claims.csv" in err
        assert "data/timings.csv" in err
        assert f"{fig}:" not in err  # no experiment ran
        assert _tree_bytes(out) == before
    # from the repository root, --out docs with a full report there: refused
    (tmp_path / "pyproject.toml").write_text("")
    monkeypatch.chdir(tmp_path)
    assert CLI.main(["--quick", "--trials", "20", "--figure", "fig5",
                     "--out", "docs"]) == 2
    assert "holds a full run" in capsys.readouterr().err
    assert _tree_bytes(out) == before
    # a full run may replace a full run; a partial one elsewhere runs
    other = tmp_path / "elsewhere"
    assert CLI.main(["--quick", "--trials", "20", "--figure", "noise",
                     "--out", str(other)]) == 0
    assert (other / "REPRODUCTION-noise.md").is_file()


def test_unwritable_outputs_fail_before_the_work(tmp_path, capsys):
    """Every output path is checked first: a directory under a file, an
    output file that is a directory, and (not as root) a read-only dir;
    each is bad input, exit 2 with one line."""
    f = tmp_path / "a_file"
    f.write_text("")
    assert CLI.main(["--quick", "--out", str(f / "sub")]) == 2
    err = capsys.readouterr().err
    assert err.startswith("pyaoa: error: --out") and "fig3" not in err
    out = tmp_path / "out"
    (out / "data" / "noise.csv").mkdir(parents=True)
    assert CLI.main(["--quick", "--figure", "noise", "--out", str(out)]) == 2
    err = capsys.readouterr().err
    assert "noise.csv: is a directory" in err and "noise:" not in err
    out2 = tmp_path / "out2"
    out2.mkdir()
    (out2 / "figures").write_text("")  # a file where the figures go
    if FIG.available():
        assert CLI.main(["--quick", "--figure", "fig5", "--out",
                         str(out2)]) == 2
        assert "figures: exists and is not a directory" in \
            capsys.readouterr().err
    if os.geteuid() != 0:  # root writes anywhere
        ro = tmp_path / "ro"
        ro.mkdir()
        ro.chmod(0o500)
        try:
            assert CLI.main(["--quick", "--out", str(ro / "x")]) == 2
            err = capsys.readouterr().err
            assert "cannot write" in err and err.count("\n") == 1
        finally:
            ro.chmod(0o700)


@pytest.mark.slow
@pytest.mark.skipif(not FIG.available(), reason="matplotlib not installed")
def test_format_svg_and_pdf(tmp_path, capsys):
    out = tmp_path / "out"
    assert CLI.main(["--quick", "--trials", "20", "--figure", "fig5",
                     "--out", str(out), "--format", "svg", "pdf"]) == 0
    capsys.readouterr()
    figs = sorted(p.name for p in (out / "figures").iterdir())
    assert figs == ["fig5.pdf", "fig5.svg"]
    svg = (out / "figures" / "fig5.svg").read_text()
    assert svg.lstrip().startswith("<?xml") and "<svg" in svg
    assert (out / "figures" / "fig5.pdf").read_bytes().startswith(b"%PDF")
    md = (out / "REPRODUCTION-fig5.md").read_text()
    assert "![Fig. 5](figures/fig5.svg)" in md  # SVG renders in markdown


@pytest.mark.skipif(not FIG.available(), reason="matplotlib not installed")
def test_png_resolution_and_off_scale_arrow(tmp_path):
    """PNG at print resolution; a curve off the scale of the others (as
    conventional LS on clipped elevations once was: ~300 dB in Fig. 5(c) at
    -10 dB)
    leaves the axis to the others and gets a note with its values."""
    import struct

    from pyaoa_study import figplots

    f5 = E.fig5(trials=40, sigma2_db=(-30.0, -10.0), iterations=2)
    # (c) := (b), then one curve pushed off the scale, as in the full run
    ls = {(r["sigma2_db"], r["k"]): r["mse_db"] for r in f5["rows"]
          if r["init"] == "ls"}
    for r in f5["rows"]:
        if r["init"] == "conv-ls":
            r["mse_db"] = ls[(r["sigma2_db"], r["k"])] + (
                280.0 if r["sigma2_db"] == -10.0 else 0.0)
    plt = FIG._mpl()
    fig = figplots.DRAW["fig5"](plt, f5)
    ax_c = fig.axes[2]
    lo, hi = ax_c.get_ylim()
    conv = {r["sigma2_db"]: r["mse_db"] for r in f5["rows"]
            if r["init"] == "conv-ls" and r["k"] == 0}
    assert conv[-30.0] < hi < conv[-10.0]  # the other curve sets the scale
    from pyaoa_study.figstyle import PANEL_TAG
    notes = [t.get_text() for t in ax_c.texts if t.get_gid() != PANEL_TAG]
    assert len(notes) == 1 and "off scale" in notes[0], notes
    assert f"{conv[-10.0]:.0f} dB at K = 0" in notes[0]
    # nothing off scale in (b): its one text is the panel tag
    assert [t.get_text() for t in fig.axes[1].texts] == ["(b)"]
    names = FIG.save(plt, fig, tmp_path, "f", ["png"])
    png = (tmp_path / names[0]).read_bytes()
    i = png.index(b"pHYs")
    ppm = struct.unpack(">I", png[i + 4:i + 8])[0]
    assert ppm * 0.0254 >= 299.5  # dpi


@pytest.mark.slow
def test_cli_quick(tmp_path):
    """``python -m pyaoa reproduce`` (pyaoa's CLI loading this package)."""
    out = tmp_path / "out"
    p = subprocess.run([sys.executable, "-m", "pyaoa", "reproduce", "--quick",
                        "--out", str(out)], capture_output=True, text=True,
                       cwd=tmp_path, timeout=120, env=dict(os.environ))
    assert p.returncode == 0, p.stderr
    _check_quick_outputs(out, p.stderr)
