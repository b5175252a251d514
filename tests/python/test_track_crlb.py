"""The tracking study's posterior CRLB (study/pyaoa_study/track_crlb.py)
against independent computations: finite differences, the snapshot CRLB
of pyaoa_study.crlb, the batch information of a deterministic
constant-velocity path, the information-form recursion written out, and
the steady state of the discrete Riccati equation."""

import numpy as np
import pytest

from pyaoa_study.crlb import fisher_information
from pyaoa_study.track_crlb import (bearing_gradients, bearing_information,
                                    ncv_noise, ncv_transition, pcrlb,
                                    riccati_step, start_information)
from pyaoa_study.track_scenario import make_scenario, true_bearings


def _geometry(seed=0, K=40):
    rng = np.random.default_rng(seed)
    t = np.sort(rng.uniform(0, 10, K))
    uav = rng.uniform(-800, 800, (K, 3))
    uav[:, 2] = rng.uniform(80, 200, K)
    return t, uav


def test_gradients_finite_differences():
    rng = np.random.default_rng(1)
    uav = rng.uniform(-500, 500, (20, 3))
    src = rng.uniform(-50, 50, (20, 3))
    g = bearing_gradients(uav, src)
    h = 1e-4
    for i in range(3):
        e = np.zeros(3)
        e[i] = h
        ap, ep = true_bearings(uav, src + e)
        am, em = true_bearings(uav, src - e)
        np.testing.assert_allclose(g[:, 0, i], (ap - am) / (2 * h), rtol=1e-6, atol=1e-12)
        np.testing.assert_allclose(g[:, 1, i], (ep - em) / (2 * h), rtol=1e-6, atol=1e-12)


def test_information_is_the_snapshot_fisher_information():
    t, uav = _geometry(2)
    src = np.array([30.0, -20.0, 5.0])
    mine = bearing_information(uav, src, 0.02).sum(axis=0)
    ref = fisher_information(uav, src, 0.02)
    np.testing.assert_allclose(mine, ref, rtol=1e-10)
    J0 = start_information(uav, np.broadcast_to(src, uav.shape), 0.02, 7.0)
    np.testing.assert_allclose(J0[:3, :3], ref, rtol=1e-10)
    np.testing.assert_array_equal(J0[3:, 3:], np.eye(3) / 49.0)
    assert not J0[:3, 3:].any()


def test_static_q0_equals_snapshot_crlb():
    """q = 0, a static emitter and a pinned velocity: the bound after the
    last bearing is the snapshot CRLB of all the bearings."""
    s = make_scenario("static", np.random.default_rng(3))
    P = pcrlb(s.times, s.uav_pos, s.truth, s.sigma, q=0.0, vel_sigma=1e-9,
              n_start=s.n_start)
    assert np.isnan(P[:s.n_start - 1]).all() and np.isfinite(P[s.n_start - 1:]).all()
    crlb = np.linalg.inv(fisher_information(s.uav_pos, s.truth[0, :3], s.sigma[0]))
    np.testing.assert_allclose(P[-1, :3, :3], crlb, rtol=1e-6)
    # and part-way, the bearings so far
    k = s.K // 3
    crlb_k = np.linalg.inv(fisher_information(s.uav_pos[:k + 1], s.truth[0, :3], 0.02))
    np.testing.assert_allclose(P[k, :3, :3], crlb_k, rtol=1e-6)


def test_q0_moving_equals_batch_information():
    """q = 0: a deterministic constant-velocity path; the information of
    the final state is the batch sum over the bearings, each seeing the
    final state through p_k = p_K - (t_K - t_k) v."""
    t, uav = _geometry(4)
    v = np.array([10.0, -6.0, 1.0])
    pK = np.array([20.0, 40.0, 10.0])
    truth = np.concatenate([pK + (t - t[-1])[:, None] * v,
                            np.broadcast_to(v, (t.size, 3))], axis=1)
    n0, vs = 5, 15.0
    P = pcrlb(t, uav, truth, 0.02, q=0.0, vel_sigma=vs, n_start=n0)
    info = bearing_information(uav, truth[:, :3], 0.02)
    J = np.zeros((6, 6))
    # the prior at t[n0 - 1], carried to t_K: x0 = A x_K, A = F(-T)
    J0 = np.zeros((6, 6))
    J0[:3, :3] = info[:n0].sum(0)
    J0[3:, 3:] = np.eye(3) / vs ** 2
    A = ncv_transition(t[n0 - 1] - t[-1])
    J += A.T @ J0 @ A
    for k in range(n0, t.size):
        Ak = np.hstack([np.eye(3), (t[k] - t[-1]) * np.eye(3)])
        J += Ak.T @ info[k] @ Ak
    np.testing.assert_allclose(P[-1], np.linalg.inv(J), rtol=1e-7, atol=1e-12)


def test_recursion_information_form_by_hand():
    """q > 0: the covariance-form step against the recursion as written,
    J+ = (Q + F J^-1 F^T)^-1 + H^T R^-1 H, step by step."""
    t, uav = _geometry(5, K=25)
    rng = np.random.default_rng(6)
    truth = np.concatenate([rng.uniform(-50, 50, (t.size, 3)),
                            rng.uniform(-5, 5, (t.size, 3))], axis=1)
    q, vs, n0 = 0.3, 12.0, 3
    P = pcrlb(t, uav, truth, 0.025, q=q, vel_sigma=vs, n_start=n0)
    info = bearing_information(uav, truth[:, :3], 0.025)
    J = np.zeros((6, 6))
    J[:3, :3] = info[:n0].sum(0)
    J[3:, 3:] = np.eye(3) / vs ** 2
    for k in range(n0, t.size):
        dt = t[k] - t[k - 1]
        F, Q = ncv_transition(dt), ncv_noise(dt, q)
        H = np.zeros((6, 6))
        H[:3, :3] = info[k]
        J = np.linalg.inv(Q + F @ np.linalg.inv(J) @ F.T) + H
        np.testing.assert_allclose(P[k], np.linalg.inv(J), rtol=1e-8, atol=1e-12)


def test_one_axis_steady_state_is_the_dare():
    """One axis measured with variance r every T: the predicted bound
    converges to the solution of the discrete algebraic Riccati equation
    of (F, H) on that axis (scipy's, independent)."""
    linalg = pytest.importorskip("scipy.linalg")
    T, q, r = 0.1, 0.5, 4.0
    info3 = np.diag([1.0 / r, 0.0, 0.0])
    P = np.diag([100.0, 1.0, 1.0, 25.0, 1.0, 1.0])
    for _ in range(3000):
        P = riccati_step(P, T, q, info3)
    F2 = np.array([[1.0, T], [0.0, 1.0]])
    Q2 = q * np.array([[T ** 3 / 3, T ** 2 / 2], [T ** 2 / 2, T]])
    H = np.array([[1.0, 0.0]])
    Pm = linalg.solve_discrete_are(F2.T, H.T, Q2, np.array([[r]]))
    # the filtered (posterior) steady state from the predicted one
    S = H @ Pm @ H.T + r
    Pf = Pm - Pm @ H.T @ H @ Pm / S
    np.testing.assert_allclose(P[np.ix_([0, 3], [0, 3])], Pf, rtol=1e-8)
    # the unmeasured axes only grow
    assert P[1, 1] > 1e3


def test_average_over_paths():
    t, uav = _geometry(7)
    rng = np.random.default_rng(8)
    base = np.concatenate([rng.uniform(-50, 50, (t.size, 3)),
                           np.zeros((t.size, 3))], axis=1)
    P1 = pcrlb(t, uav, base, 0.02, q=0.1, vel_sigma=10, n_start=4)
    P3 = pcrlb(t, uav, np.stack([base] * 3), 0.02, q=0.1, vel_sigma=10, n_start=4)
    np.testing.assert_allclose(P1[3:], P3[3:], rtol=1e-12)
    # two different paths: the information is their mean, not either one's
    other = base.copy()
    other[:, :3] += 200.0
    Pm = pcrlb(t, uav, np.stack([base, other]), 0.02, q=0.1, vel_sigma=10, n_start=4)
    Po = pcrlb(t, uav, other, 0.02, q=0.1, vel_sigma=10, n_start=4)
    assert not np.allclose(Pm[-1], P1[-1]) and not np.allclose(Pm[-1], Po[-1])
