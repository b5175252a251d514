"""Tests of the study's integrity section (pyaoa_study.integrity): the
noise model it draws (not clipped) and the rows that measure FDE's limits.

Small trial counts; statistical assertions state their margin in Monte
Carlo standard errors measured in the same run.
"""

import math

import numpy as np
import pytest

import pyaoa
from pyaoa_study import integrity as I
from pyaoa_study.scenario import true_angles, wrap_angle


def test_faulty_trials_do_not_clip_elevations():
    """The fault trials' elevations are the true ones plus noise plus fault,
    bit for bit: one pushed past the pole stays there (a valid bearing the
    core accepts), none is set to +-pi/2."""
    trials, m, n_faulty, sigma = 3000, 20, 6, math.sqrt(1e-3)
    pos, src, az, el, _ = I._faulty(np.random.default_rng(4), trials, m,
                                    sigma, n_faulty, (0.2, 0.5))
    # the same draws, in _draw's and _faulty's order
    g = np.random.default_rng(4)
    p = g.uniform(-25.0, 25.0, (trials, m, 3))
    taz, tel = true_angles(p, np.zeros((trials, 3)))
    a = taz + sigma * g.standard_normal((trials, m))
    e = tel + sigma * g.standard_normal((trials, m))
    for ang in (a, e):
        ang[:, :n_faulty] += (g.choice([-1.0, 1.0], (trials, n_faulty))
                              * g.uniform(0.2, 0.5, (trials, n_faulty)))
    np.testing.assert_array_equal(pos, p)
    np.testing.assert_array_equal(el, e)
    np.testing.assert_array_equal(az, wrap_angle(a))
    past = np.abs(el) > np.pi / 2
    assert np.count_nonzero(past) > 0
    assert not np.any(np.abs(el) == np.pi / 2)
    r = pyaoa.fde(pos, az, el, sigma=sigma, pfa=I.PFA,
                  max_exclusions=I.MAX_EXCLUSIONS, on_error="nan")
    assert np.all(np.asarray(r.status)[past.any(axis=1)] != pyaoa.ERR_RANGE)


def test_uav_leverage_is_the_hat_matrix_block_trace():
    """uav_leverage is the trace of each UAV's 2x2 block of
    J (J^T J)^-1 J^T (computed here directly); a trial's leverages sum to
    3, the number of parameters."""
    from pyaoa_study.crlb import angles_jacobian

    g = np.random.default_rng(7)
    pos = g.uniform(-25.0, 25.0, (5, 20, 3))
    src = np.zeros((5, 3))
    lev = I.uav_leverage(pos, src)
    assert lev.shape == (5, 20)
    for t in range(5):
        j = angles_jacobian(pos[t], src[t]).reshape(-1, 3)
        h = j @ np.linalg.solve(j.T @ j, j.T)
        np.testing.assert_allclose(lev[t], np.diag(h).reshape(20, 2).sum(1),
                                   rtol=1e-10)
    np.testing.assert_allclose(lev.sum(1), 3.0, rtol=1e-10)


def _cases_runner(seed):
    from pyaoa_study import engine
    return lambda cases, n: engine.run_points(cases, n, seed, 9,
                                              first_index=200)


def test_fde_limits_high_leverage_and_single_angle_faults_are_missed():
    """fde_limits measures what the report states: a faulty UAV of high
    leverage is excluded less often than one of low leverage, and faults on
    one angle less often than on both.  At 2000 trials (seeds 1 and 2 of
    the reproduction's generators, before the chunked seeds) azimuth-only faults were excluded for
    96.8 / 97.3 % of the faulty UAVs below leverage 0.3 and 70.6 / 69.6 %
    at 0.5 or more (SE about 3.5 %); every faulty UAV was excluded in
    99.8 / 99.7 % of trials with both angles off and 93.9 / 94.3 % with
    az, el or both: the margins below are 10 and 3 points plus 3 SE."""
    cases = [c for c in I.LIMIT_CASES if c[1] == "random"
             and c[3] == I.FAULT_RANGE]
    sigma = math.sqrt(1e-3)
    rows = I.fde_limits(_cases_runner(1), 2000, 20, sigma, cases)
    by = {r["angles"]: r for r in rows}
    assert set(by) == {"both", "az", "el", "any"}
    for r in rows:
        assert r["trials"] == 2000 and r["size"] == "0.2-0.5"
        # every faulty UAV (2 per trial) is in exactly one leverage bin
        assert r["n_lev_lt_0p3"] + r["n_lev_0p3_0p5"] + r["n_lev_ge_0p5"] == 4000
        assert 0.1 < r["faulty_lev_mean"] < 0.2   # mean 3 / M = 0.15
        assert 0.0 <= r["caught"] <= 1.0
    az = by["az"]
    assert az["n_lev_ge_0p5"] > 100
    se = math.hypot(az["excl_lev_lt_0p3_se"], az["excl_lev_ge_0p5_se"])
    assert az["excl_lev_lt_0p3"] - az["excl_lev_ge_0p5"] > 0.10 + 3 * se
    se = math.hypot(by["both"]["caught_se"], by["any"]["caught_se"])
    assert by["both"]["caught"] - by["any"]["caught"] > 0.03 + 3 * se


def test_integrity_report_quotes_the_measured_limits():
    """The reading's numbers come from the limits rows of the run (not
    fixed text): each quoted fact is the formatted rate of its case."""
    from pyaoa_study.integrity_report import _limits_facts

    sigma = math.sqrt(1e-3)
    lim = I.fde_limits(_cases_runner(3), 300, 20, sigma)
    it = {"limits": lim, "rows": [], "params": {"fault_range": I.FAULT_RANGE}}
    f = _limits_facts(it)
    azh = next(r for r in lim if r["faulty"] == "nearest_h")
    assert f["int_lim_azh"] == f"{100 * azh['caught']:.1f} %"
    near = next(r for r in lim if r["faulty"] == "nearest" and r["size"] == "0.2")
    assert f["int_lim_02_nearest"] == f"{100 * near['caught']:.1f} %"
    assert f["int_lim_both10"] == "-"          # no faults rows in this run
    assert f["int_limits_table"].count("\n") >= len(lim)
