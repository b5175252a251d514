"""Tests of pyaoa_study.scenario, .crlb and .baselines (NumPy reference code)."""

import numpy as np
import pytest

from pyaoa_study.baselines import _msd_ls, br_ple, conventional_ls, mle
from pyaoa_study.crlb import angles_jacobian, crlb, crlb_trace, fisher_information
from pyaoa_study.scenario import paper_scenario, true_angles, wrap_angle


def _mse(est, source):
    return float(np.mean(np.sum((est - source) ** 2, axis=-1)))


def _db(x):
    return 10.0 * np.log10(x)


# --------------------------------------------------------------------------
# scenario
# --------------------------------------------------------------------------

def test_scenario_shapes_seed_and_ranges():
    a = paper_scenario(50, m=7, sigma2_db=0.0, source=(1.0, 2.0, 3.0), rng=3)
    b = paper_scenario(50, m=7, sigma2_db=0.0, source=(1.0, 2.0, 3.0), rng=np.random.default_rng(3))
    assert a.positions.shape == (50, 7, 3) and a.source.shape == (50, 3)
    assert a.azimuth.shape == a.elevation.shape == a.true_azimuth.shape == (50, 7)
    np.testing.assert_array_equal(a.azimuth, b.azimuth)
    assert np.all(np.abs(a.positions - a.source[:, None, :]) <= 25.0)
    assert np.all((a.azimuth > -np.pi) & (a.azimuth <= np.pi))
    assert np.all(np.abs(a.elevation) <= np.pi / 2)          # clipped by default
    assert a.sigma_az == pytest.approx(1.0) and a.sigma_el == pytest.approx(1.0)
    c = paper_scenario(2000, m=20, sigma2_db=0.0, rng=3, clip_elevation=False)
    assert np.any(np.abs(c.elevation) > np.pi / 2)            # left unwrapped
    d = paper_scenario(3, sigma2_az_db=-20.0, sigma2_el_db=-10.0, rng=1)
    assert d.sigma_az == pytest.approx(0.1) and d.sigma_el == pytest.approx(10 ** -0.5)


def test_true_angles_convention_and_wrap():
    pos = np.array([[[-1.0, 0.0, 0.0], [0.0, 1.0, 1.0], [1.0, -1.0, -np.sqrt(2.0)]]])
    az, el = true_angles(pos, np.zeros((1, 3)))
    np.testing.assert_allclose(az[0], [np.pi, np.pi / 2, -np.pi / 4])
    np.testing.assert_allclose(el[0], [0.0, np.pi / 4, -np.pi / 4])
    np.testing.assert_allclose(wrap_angle([np.pi, -np.pi, 3 * np.pi / 2, -3.0]),
                               [np.pi, np.pi, -np.pi / 2, -3.0])


# --------------------------------------------------------------------------
# CRLB
# --------------------------------------------------------------------------

def test_angle_jacobian_matches_central_difference():
    s = paper_scenario(20, m=6, rng=11, source=(3.0, -2.0, 1.0))
    jac = angles_jacobian(s.positions, s.source)
    h = 1e-5
    num = np.empty_like(jac)
    for k in range(3):
        e = np.zeros(3)
        e[k] = h
        tp, pp = true_angles(s.positions, s.source + e)
        tm, pm = true_angles(s.positions, s.source - e)
        num[..., 0, k] = wrap_angle(tp - tm) / (2 * h)
        num[..., 1, k] = (pp - pm) / (2 * h)
    np.testing.assert_allclose(jac, num, rtol=1e-6, atol=1e-9 * np.abs(jac).max())


def test_crlb_is_inverse_fisher_and_batched():
    s = paper_scenario(12, m=5, rng=5)
    pos = s.positions.reshape(3, 4, 5, 3)
    src = s.source.reshape(3, 4, 3)
    j = fisher_information(pos, src, 0.03, 0.05)
    c = crlb(pos, src, 0.03, 0.05)
    assert j.shape == c.shape == (3, 4, 3, 3)
    np.testing.assert_allclose(c @ j, np.broadcast_to(np.eye(3), c.shape), atol=1e-9)
    np.testing.assert_allclose(crlb_trace(pos, src, 0.03, 0.05), np.trace(c, axis1=-2, axis2=-1))
    # Fisher information scales as 1/sigma^2.
    np.testing.assert_allclose(fisher_information(pos, src, 0.06, 0.10), j / 4.0)


# --------------------------------------------------------------------------
# noiseless recovery and invariances
# --------------------------------------------------------------------------

def _noiseless(trials=200, m=20, source=(120.0, -40.0, 15.0), seed=7):
    s = paper_scenario(trials, m=m, source=source, rng=seed)
    return s.positions, s.true_azimuth, s.true_elevation, s.source


@pytest.mark.parametrize("name", ["conventional_ls", "msd_ls", "br_ple", "mle"])
def test_noiseless_recovery(name):
    pos, az, el, src = _noiseless()
    est = {
        "conventional_ls": lambda: conventional_ls(pos, az, el),
        "msd_ls": lambda: _msd_ls(pos, az, el),
        "br_ple": lambda: br_ple(pos, az, el).position,
        "mle": lambda: mle(pos, az, el).position,
    }[name]()
    assert est.shape == src.shape
    err = np.linalg.norm(est - src, axis=-1)
    assert np.all(err <= 1e-6 * 50.0)   # relative to the geometry size (cube side)


def test_minimal_geometry_two_uavs():
    pos, az, el, src = _noiseless(trials=50, m=2)
    for est in (conventional_ls(pos, az, el), _msd_ls(pos, az, el),
                br_ple(pos, az, el).position, mle(pos, az, el).position):
        assert np.all(np.linalg.norm(est - src, axis=-1) <= 1e-6 * 50.0)


def test_batch_dims_are_preserved():
    s = paper_scenario(6, m=8, sigma2_db=-25.0, rng=2)
    pos = s.positions.reshape(2, 3, 8, 3)
    az, el = s.azimuth.reshape(2, 3, 8), s.elevation.reshape(2, 3, 8)
    flat = br_ple(s.positions, s.azimuth, s.elevation)
    res = br_ple(pos, az, el)
    assert res.position.shape == (2, 3, 3) and res.fallback.shape == (2, 3)
    np.testing.assert_allclose(res.position.reshape(6, 3), flat.position)
    m = mle(pos, az, el)
    assert m.position.shape == (2, 3, 3) and m.iterations.shape == (2, 3)
    assert conventional_ls(pos, az, el).shape == (2, 3, 3)


def test_reverse_bearing_gives_same_plane_estimates():
    # The UAV->source bearing is (theta + pi, -phi); it defines the same planes.
    s = paper_scenario(100, sigma2_db=-20.0, rng=9)
    raz, rel = wrap_angle(s.azimuth + np.pi), -s.elevation
    for f in (conventional_ls, _msd_ls, lambda *a: br_ple(*a).position):
        np.testing.assert_allclose(f(s.positions, raz, rel), f(s.positions, s.azimuth, s.elevation),
                                   rtol=1e-7, atol=1e-7)


def test_br_ple_fallback_returns_wls_and_counts():
    s = paper_scenario(40, sigma2_db=-20.0, rng=4)
    forced = br_ple(s.positions, s.azimuth, s.elevation, fallback_tol=1.0 + 1e-9)
    assert forced.n_fallback == 40 and forced.fallback.all()
    normal = br_ple(s.positions, s.azimuth, s.elevation)
    assert normal.n_fallback == 0
    # The fallback is the WLS estimate: distinct from the BR estimate, close to it.
    diff = np.linalg.norm(forced.position - normal.position, axis=-1)
    assert np.all(diff > 0) and np.all(diff < 1.0)


def test_mle_stays_finite_at_huge_noise_and_counts_iterations():
    s = paper_scenario(300, sigma2_db=0.0, rng=8)   # sigma = 1 rad
    r = mle(s.positions, s.azimuth, s.elevation, max_iter=20)
    assert np.all(np.isfinite(r.position))
    assert np.all((r.iterations >= 1) & (r.iterations <= 20))
    pos, az, el, src = _noiseless(trials=5)
    r0 = mle(pos, az, el, init=src)
    assert np.all(r0.iterations == 1)            # started at the optimum: one zero step
    np.testing.assert_allclose(r0.position, src, atol=1e-9)


# --------------------------------------------------------------------------
# statistics at low noise
#
# Margin: conditional on the drawn geometries, if the estimator is efficient
# then e_n ~ N(0, C_n) with C_n the CRLB, and ||e_n||^2 has mean tr C_n and
# variance 2 tr(C_n^2) (a weighted chi-square). So mean||e||^2 / mean tr C
# has relative standard deviation  s = sqrt(2 sum tr C_n^2) / sum tr C_n.
# At M = 20, -30 dB, N = 1500 that is s ~ 0.024 (measured from the geometry
# below; 60 seeds x 2000 trials gave an observed spread of 0.086 dB against a
# predicted 0.090 dB). The tighter side of +-0.5 dB is 1 - 10^-0.05 = 10.9%,
# i.e. ~4.5 s; 99.9% two-sided needs 3.29 s, so the test fails by chance with
# probability < 1e-3 (normal approximation, fine with N_eff ~ 1000). The
# test recomputes s and asserts this design condition before the claim.
# --------------------------------------------------------------------------

N_STAT = 1500
Z_999 = 3.29   # two-sided 99.9% normal quantile


@pytest.fixture(scope="module")
def low_noise():
    s = paper_scenario(N_STAT, m=20, sigma2_db=-30.0, rng=20240601)
    c = crlb(s.positions, s.source, s.sigma_az, s.sigma_el)
    tr = np.trace(c, axis1=-2, axis2=-1)
    rel_sd = np.sqrt(2.0 * np.sum(np.einsum("nij,nji->n", c, c))) / np.sum(tr)
    return s, float(np.mean(tr)), float(rel_sd)


def _check_close_to_crlb(mse, crlb_mean, rel_sd, margin_db):
    tight = 1.0 - 10.0 ** (-margin_db / 10.0)
    assert tight >= Z_999 * rel_sd, "too few trials for this margin"
    gap = _db(mse) - _db(crlb_mean)
    assert abs(gap) < margin_db, f"MSE {_db(mse):.2f} dB vs CRLB {_db(crlb_mean):.2f} dB"


def test_mle_attains_crlb_at_minus30db(low_noise):
    s, crlb_mean, rel_sd = low_noise
    r = mle(s.positions, s.azimuth, s.elevation)
    _check_close_to_crlb(_mse(r.position, s.source), crlb_mean, rel_sd, 0.5)


def test_br_ple_close_to_crlb_at_minus30db(low_noise):
    s, crlb_mean, rel_sd = low_noise
    r = br_ple(s.positions, s.azimuth, s.elevation)
    # Fallbacks are rare at -30 dB (0-1 per 1500 cases over 30 seeds).
    assert r.n_fallback <= N_STAT // 100
    _check_close_to_crlb(_mse(r.position, s.source), crlb_mean, rel_sd, 1.0)


def test_msd_ls_beats_conventional_ls_at_low_noise(low_noise):
    # Measured gap ~6 dB; the tan-form LS is heavy-tailed (tan th near
    # +-pi/2), which only widens it, so a plain comparison is safe.
    s, crlb_mean, _ = low_noise
    msd = _mse(_msd_ls(s.positions, s.azimuth, s.elevation), s.source)
    ls = _mse(conventional_ls(s.positions, s.azimuth, s.elevation), s.source)
    assert msd < ls
    assert msd >= crlb_mean * 10 ** (-0.5 / 10)   # sanity: not below the bound
