"""The tracking experiment (study/pyaoa_study/tracking.py): its snapshot
MSD-WLS equals the core's, its runs are independent (chunks merge to the
whole), its NEES band and verdicts are what they say, and a small run
yields every target."""

import math

import numpy as np
import pytest

import pyaoa
from pyaoa_study import tracking as T
from pyaoa_study.track_scenario import measure


def test_msd_wls_all_is_the_cores():
    geo = T.geometry("static", 1)
    rng = np.random.default_rng(0)
    az, el = zip(*[measure(geo, rng)[:2] for _ in range(4)])
    az, el = np.stack(az)[:, :256], np.stack(el)[:, :256]
    mine = T.msd_wls_all(geo.uav_pos[:256], az, el, T.SIGMA)
    core = pyaoa.msd_wls(geo.uav_pos[:256], az, el, sigma=T.SIGMA,
                         passes=T.PASSES).position
    np.testing.assert_allclose(mine, core, rtol=0, atol=1e-9)
    # and P = 0 would differ: the passes are applied
    ls = T.msd_wls_all(geo.uav_pos[:256], az, el, T.SIGMA, passes=0)
    assert np.abs(ls - core).max() > 1e-6


def test_chunks_merge_to_the_whole():
    a = T.run_chunk("static", 3, [0, 1])
    b = T.run_chunk("static", 3, [2, 3])
    whole = T.run_chunk("static", 3, [0, 1, 2, 3])
    m = T.merge_chunks([a, b])
    assert m["runs"] == whole["runs"]
    np.testing.assert_allclose(m["info_sum"], whole["info_sum"], rtol=1e-12)
    for name, tr in whole["trackers"].items():
        for k, v in tr.items():
            if k == "err_sum":
                np.testing.assert_allclose(m["trackers"][name][k], v, rtol=1e-12, atol=1e-12)
            else:
                np.testing.assert_array_equal(m["trackers"][name][k], v)
    np.testing.assert_array_equal(m["wls_sq"], whole["wls_sq"])
    with pytest.raises(ValueError):
        T.merge_chunks([a, a])
    # a run does not depend on the chunk it is in
    c = T.run_chunk("static", 3, [2])
    np.testing.assert_array_equal(c["trackers"]["q=0"]["pos_sq"][0],
                                  whole["trackers"]["q=0"]["pos_sq"][2])


def test_paired_noise_and_static_tracker_is_msd_wls():
    ch = T.run_chunk("static", 5, list(range(6)))
    geo = T.geometry("static")
    clean = ch["trackers"]["q=0"]
    dirty = ch["trackers"]["q=0, 5 % outliers"]
    # the same Gaussian noise: identical up to the first outlier
    first = int(np.argmax(dirty["outlier"].any(axis=0)))
    assert first > geo.n_start
    np.testing.assert_array_equal(clean["pos_sq"][:, :first],
                                  dirty["pos_sq"][:, :first])
    assert dirty["outlier"].sum() == 6 * round(0.05 * geo.K)
    # q = 0 accumulates every bearing: its final error is about MSD-WLS's
    # over all of them, run by run (not the bound's: the bias of the planes
    # is common to both)
    fin, wls = clean["pos_sq"][:, -1], ch["wls_sq"]
    assert abs(10 * math.log10(fin.mean() / wls.mean())) < 0.5
    assert np.all(np.abs(np.sqrt(fin) - np.sqrt(wls)) < 0.5 * np.sqrt(fin.mean()) + 0.1)


def test_chi2_mean_band():
    stats = pytest.importorskip("scipy.stats")
    for n, dof in ((4, 6), (50, 6), (500, 6), (500, 3)):
        lo, hi = T.chi2_mean_band(n, dof)
        k = n * dof
        assert lo == pytest.approx(stats.chi2.ppf(0.025, k) / n, rel=2e-3)
        assert hi == pytest.approx(stats.chi2.ppf(0.975, k) / n, rel=2e-3)


def test_verdict():
    assert T.verdict(0.95, 1.05, 0.9, 1.1) == "met"
    assert T.verdict(1.12, 1.2, 0.9, 1.1) == "not met"
    assert T.verdict(0.5, 0.8, 0.9, 1.1) == "not met"
    assert T.verdict(1.05, 1.15, 0.9, 1.1) == "unresolved"
    assert T.verdict(0.2, 0.5, -math.inf, 1.0) == "met"
    assert T.verdict(math.nan, 1.0, 0.9, 1.1) == "not measured"


def test_small_run_has_every_target():
    res = T.tracking(trials=0, seed=2, runs=4)
    assert res["params"]["runs"] == 4
    keys = [t["target"] for t in res["targets"]]
    assert keys == [t[0] for t in T.TARGETS]
    for t in res["targets"]:
        assert t["verdict"] in ("met", "not met", "unresolved")
        assert t["lo"] <= t["value"] <= t["hi"] or t["quantity"] == "nees_in_band"
    names = {(s["case"], s["tracker"]) for s in res["summary"]}
    assert names == {(t.case, t.name) for t in T.TRACKERS}
    for r in res["rows"]:
        assert 0 <= r["t_lo"] < r["t_hi"] <= T.DURATION
        assert r["pos_bound"] > 0 and r["pos_rmse"] > 0 and r["trials"] == 4
    # the bound decreases as a static emitter's bearings accumulate
    st = [r for r in res["rows"] if r["tracker"] == "q=0"]
    assert st[-1]["pos_bound"] < st[0]["pos_bound"] / 5
    # the turn costs the cv-tuned tracker: far above its reference bound
    turn = next(s for s in res["summary"] if s["tracker"].startswith("q=0.005"))
    assert turn["pos_ratio"] > 3


def test_runs_from_trials():
    assert T.n_runs(8000) == 500
    assert T.n_runs(300) == 18
    assert T.n_runs(20) == T.MIN_RUNS
