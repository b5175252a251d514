"""The tracking study's scenarios (study/pyaoa_study/track_scenario.py):
the swarm, the report times, the emitter's motion and the bearings' noise
are what the module says they are."""

import numpy as np
import pytest

from pyaoa_study.track_scenario import (CASES, Q_CV, START_WINDOW,
                                        make_scenario, measure, redraw_truth,
                                        true_bearings)


def _scn(case, seed=0, **kw):
    return make_scenario(case, np.random.default_rng(seed), **kw)


@pytest.mark.parametrize("case", CASES)
@pytest.mark.parametrize("seed", [0, 1, 2])
def test_times_sorted_and_rates(case, seed):
    s = _scn(case, seed)
    assert s.times.shape == (s.K,) and s.uav_pos.shape == (s.K, 3)
    assert s.truth.shape == (s.K, 6) and s.sigma.shape == (s.K,)
    assert np.all(np.diff(s.times) >= 0)
    assert s.times[0] >= 0 and s.times[-1] < 60.0
    assert set(np.unique(s.uav_id)) == set(range(6))
    assert np.all((s.rates >= 5) & (s.rates <= 10))
    for i in range(s.n_uav):
        t = s.times[s.uav_id == i]
        gaps = np.diff(t)
        # each interval is the UAV's nominal one, +-10 %
        assert np.all(gaps >= 0.9 / s.rates[i] - 1e-12)
        assert np.all(gaps <= 1.1 / s.rates[i] + 1e-12)
        # about rate * duration reports: 5-10 Hz
        assert 5 * 0.9 <= t.size / 60.0 <= 10 * 1.1
        assert t[0] <= 1.0 / s.rates[i]
    assert s.n_start == np.count_nonzero(s.times <= START_WINDOW)
    # the bootstrap window holds bearings of at least four UAVs
    assert np.unique(s.uav_id[:s.n_start]).size >= 4


@pytest.mark.parametrize("case", CASES)
def test_uav_speeds_and_paths(case):
    s = _scn(case, 3)
    kinds = []
    for i in range(s.n_uav):
        sel = s.uav_id == i
        p, t = s.uav_pos[sel], s.times[sel]
        v = np.linalg.norm(np.diff(p, axis=0), axis=1) / np.diff(t)
        # chords of an orbit are a hair shorter than its arcs
        assert np.all((v > 10 * 0.999) & (v <= 20 + 1e-9)), (i, v.min(), v.max())
        assert np.ptp(p[:, 2]) == 0 and 80 <= p[0, 2] <= 200
        # an orbit turns, a line does not
        d = np.diff(p[:, :2], axis=0)
        head = np.unwrap(np.arctan2(d[:, 1], d[:, 0]))
        kinds.append("line" if np.ptp(head) < 1e-9 else "orbit")
    assert kinds == ["orbit", "line"] * 3
    # no UAV comes near the emitter: every range is at least 300 m
    assert np.linalg.norm(s.truth[:, :3] - s.uav_pos, axis=1).min() > 300


def test_n_uav_bounds():
    assert _scn("cv", n_uav=4).n_uav == 4
    assert _scn("cv", n_uav=8).n_uav == 8
    with pytest.raises(ValueError):
        _scn("cv", n_uav=3)
    with pytest.raises(ValueError):
        _scn("bogus")


def test_static_emitter():
    s = _scn("static")
    assert s.q_true == 0.0
    assert np.all(s.truth == s.truth[0]) and np.all(s.truth[:, 3:] == 0)


@pytest.mark.parametrize("seed", range(5))
def test_cv_speed_in_range_and_motion(seed):
    s = _scn("cv", seed)
    assert s.q_true == Q_CV
    speed = np.linalg.norm(s.truth[:, 3:], axis=1)
    assert 11.5 <= np.linalg.norm(s.x0[3:]) <= 13.5
    assert np.all((speed >= 10) & (speed <= 15))
    # the path is the NCV model's: position increments are dt * v plus a
    # noise of sigma sqrt(q dt^3 / 3) per axis
    t = np.concatenate([[0.0], s.times])
    x = np.vstack([s.x0, s.truth])
    dt = np.diff(t)[:, None]
    wp = x[1:, :3] - x[:-1, :3] - dt * x[:-1, 3:]
    wv = x[1:, 3:] - x[:-1, 3:]
    zp = wp / np.sqrt(Q_CV * dt ** 3 / 3)
    zv = wv / np.sqrt(Q_CV * dt)
    assert np.abs(zp).max() < 6 and np.abs(zv).max() < 6
    # unit variance, and the correlation sqrt(3)/2 of the exact
    # discretisation (about 8000 samples each: +-5 %)
    assert abs(zp.var() - 1) < 0.05 and abs(zv.var() - 1) < 0.05
    assert abs(np.mean(zp * zv) - np.sqrt(3) / 2) < 0.05


def test_turn_motion():
    for seed in range(5):
        s = _scn("turn", seed)
        speed = np.linalg.norm(s.truth[:, 3:], axis=1)
        assert np.ptp(speed) < 1e-9 and 11.5 <= speed[0] <= 13.5
        assert np.all(s.truth[:, 5] == 0) and np.all(s.truth[:, 2] == s.x0[2])
        head = np.unwrap(np.arctan2(s.truth[:, 4], s.truth[:, 3]))
        total = np.degrees(abs(head[-1] - head[0]))
        assert 90 <= total <= 150
        # the positions integrate the velocities (midpoint rule, error of
        # order speed * omega * dt^2)
        dp = np.diff(s.truth[:, :3], axis=0)
        dt = np.diff(s.times)[:, None]
        vm = 0.5 * (s.truth[1:, 3:] + s.truth[:-1, 3:])
        assert np.abs(dp - dt * vm).max() < 1e-3
        # straight before the turn, turning at 6-9 deg/s in it
        rate = np.degrees(np.abs(np.diff(head)) / dt[:, 0])
        assert rate[s.times[1:] < 0.25 * 60].max() < 1e-6
        turning = rate[rate > 1e-3]
        assert turning.size and turning.max() <= 9 + 1e-6


@pytest.mark.parametrize("case", CASES)
def test_true_bearings(case):
    s = _scn(case, 4)
    az, el = true_bearings(s.uav_pos, s.truth[:, :3])
    np.testing.assert_array_equal(az, s.az_true)
    np.testing.assert_array_equal(el, s.el_true)
    # the bearing points from the UAV to the emitter
    d = s.truth[:, :3] - s.uav_pos
    u = np.stack([np.cos(el) * np.cos(az), np.cos(el) * np.sin(az), np.sin(el)], -1)
    np.testing.assert_allclose(u * np.linalg.norm(d, axis=1)[:, None], d,
                               atol=1e-9)


def test_measure_noise_and_outliers():
    s = _scn("cv", 5, sigma=0.03)
    rng = np.random.default_rng(9)
    az, el, out = measure(s, rng)
    assert not out.any()
    e = np.concatenate([az - s.az_true, el - s.el_true])
    assert abs(e.std() / 0.03 - 1) < 0.05 and abs(e.mean()) < 0.003
    az, el, out = measure(s, rng, outlier_frac=0.05, clean_first=100)
    assert out.sum() == round(0.05 * s.K) and not out[:100].any()
    for a, b in ((az, s.az_true), (el, s.el_true)):
        off = np.abs(a[out] - b[out])
        assert off.min() >= 0.2 and off.max() <= 0.5
        assert 0.3 < np.mean(a[out] > b[out]) < 0.7       # both signs
        # the others carry Gaussian noise only
        assert np.abs(a[~out] - b[~out]).max() < 6 * 0.03


def test_redraw_truth():
    s = _scn("cv", 6)
    r = redraw_truth(s, np.random.default_rng(1))
    for f in ("times", "uav_pos", "uav_id", "x0", "sigma", "rates"):
        assert getattr(r, f) is getattr(s, f)
    assert not np.array_equal(r.truth, s.truth)
    # both start from x0: the first bearing's state is close in both
    assert np.abs(r.truth[0, :3] - s.truth[0, :3]).max() < 0.1
    az, el = true_bearings(r.uav_pos, r.truth[:, :3])
    np.testing.assert_array_equal(az, r.az_true)
    st = _scn("static")
    assert redraw_truth(st, np.random.default_rng(1)) is st


def test_reproducible():
    a, b = _scn("turn", 7), _scn("turn", 7)
    np.testing.assert_array_equal(a.truth, b.truth)
    np.testing.assert_array_equal(a.uav_pos, b.uav_pos)
