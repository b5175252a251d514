"""Tests of pyaoa_study.scenario, .crlb and .baselines (NumPy reference code)."""

import warnings

import numpy as np
import pytest

from pyaoa_study.baselines import MLEStatus, _msd_ls, br_ple, conventional_ls, mle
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
    assert np.all(np.abs(a.elevation) <= 2 * np.pi)          # not clipped
    assert a.sigma_az == pytest.approx(1.0) and a.sigma_el == pytest.approx(1.0)
    c = paper_scenario(2000, m=20, sigma2_db=0.0, rng=3)
    assert np.any(np.abs(c.elevation) > np.pi / 2)            # past the pole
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
    j = fisher_information(pos, src, (0.03, 0.05))
    c = crlb(pos, src, (0.03, 0.05))
    assert j.shape == c.shape == (3, 4, 3, 3)
    np.testing.assert_allclose(c @ j, np.broadcast_to(np.eye(3), c.shape), atol=1e-9)
    np.testing.assert_allclose(crlb_trace(pos, src, (0.03, 0.05)),
                               np.trace(c, axis1=-2, axis2=-1))
    # Fisher information scales as 1/sigma^2: sigma is a standard deviation.
    np.testing.assert_allclose(fisher_information(pos, src, (0.06, 0.10)), j / 4.0)
    np.testing.assert_allclose(fisher_information(pos, src, 0.04),
                               fisher_information(pos, src, (0.04, 0.04)))


def test_crlb_sigma_layouts_per_case_and_per_uav():
    s = paper_scenario(6, m=5, rng=6)
    pos, src = s.positions, s.source
    per_case = np.stack([np.linspace(0.01, 0.06, 6), np.linspace(0.02, 0.07, 6)], -1)
    j = fisher_information(pos, src, per_case)                     # (6, 2)
    for i in range(6):
        np.testing.assert_array_equal(j[i], fisher_information(pos[i], src[i], per_case[i]))
    per_uav = np.broadcast_to(per_case[:, None, :], (6, 5, 2))      # (6, M, 2)
    np.testing.assert_array_equal(fisher_information(pos, src, per_uav), j)
    # One UAV far noisier: its information drops by the factor of its variance.
    noisy = np.full((1, 5, 2), 0.03)
    noisy[0, 2] = 0.3
    fewer = fisher_information(pos[:1], src[:1], noisy)[0]
    alone = fisher_information(pos[:1, [2]], src[:1], 0.03)[0]
    np.testing.assert_allclose(fisher_information(pos[:1], src[:1], 0.03)[0] - fewer,
                               alone * (1.0 - 0.01), rtol=1e-9)
    with pytest.raises(ValueError, match="sigma_az, sigma_el"):
        crlb(pos, src, np.ones(3))
    with pytest.raises(TypeError, match="required"):
        crlb_trace(pos, src)


def test_old_sigma_spelling_is_deprecated_but_equal():
    s = paper_scenario(4, m=6, rng=7)
    new = crlb_trace(s.positions, s.source, (0.03, 0.05))
    with pytest.warns(DeprecationWarning, match="sigma_az/sigma_el"):
        old_pos = crlb_trace(s.positions, s.source, 0.03, 0.05)
    with pytest.warns(DeprecationWarning):
        old_kw = crlb(s.positions, s.source, sigma_az=0.03, sigma_el=0.05)
    np.testing.assert_array_equal(old_pos, new)
    np.testing.assert_array_equal(np.trace(old_kw, axis1=-2, axis2=-1), new)
    with pytest.warns(DeprecationWarning):
        m_old = mle(s.positions, s.azimuth, s.elevation, sigma_az=0.03, sigma_el=0.05)
    np.testing.assert_array_equal(
        m_old.position, mle(s.positions, s.azimuth, s.elevation, (0.03, 0.05)).position)
    with pytest.warns(DeprecationWarning):
        b_old = br_ple(s.positions, s.azimuth, s.elevation, sigma_az=0.03, sigma_el=0.05)
    np.testing.assert_array_equal(
        b_old.position, br_ple(s.positions, s.azimuth, s.elevation, (0.03, 0.05)).position)
    with pytest.raises(TypeError, match="not both"):
        crlb(s.positions, s.source, 0.03, sigma_el=0.05)
    with pytest.raises(TypeError, match="both sigma_az and sigma_el"):
        mle(s.positions, s.azimuth, s.elevation, sigma_az=0.03)
    with warnings.catch_warnings():
        warnings.simplefilter("error")          # the new spelling never warns
        crlb(s.positions, s.source, 0.03)


def test_sigma_ratio_reaches_br_ple_and_mle():
    # Only sigma_az / sigma_el matters to both; a common scale changes nothing.
    s = paper_scenario(50, sigma2_az_db=-30.0, sigma2_el_db=-20.0, rng=12)
    args = (s.positions, s.azimuth, s.elevation)
    for f in (lambda *a, **k: br_ple(*a, **k).position,
              lambda *a, **k: mle(*a, **k).position):
        given = f(*args, sigma=s.sigma)
        np.testing.assert_allclose(f(*args, sigma=(10 ** -0.5, 1.0)), given, rtol=0, atol=1e-6)
        assert np.max(np.abs(given - f(*args))) > 1e-4      # the ratio is used
        per_uav = np.broadcast_to(np.array(s.sigma), (50, 20, 2))
        np.testing.assert_allclose(f(*args, sigma=per_uav), given, rtol=0, atol=1e-9)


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
    if name == "mle":
        assert np.all(mle(pos, az, el).status == MLEStatus.OK)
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


def _reverse(az, el, which=slice(None)):
    """UAV -> source bearings (theta + pi, -phi) for the UAVs ``which``."""
    az, el = az.copy(), el.copy()
    az[..., which] = wrap_angle(az[..., which] + np.pi)
    el[..., which] = -el[..., which]
    return az, el


BASELINES = {
    "conventional_ls": conventional_ls,
    "msd_ls": _msd_ls,
    "br_ple": lambda *a: br_ple(*a).position,
    "mle": lambda *a: mle(*a).position,
}
SCENE = 50.0      # side of the paper's cube (m)


# The tan-form LS too at every level: the elevations are not clipped, so
# no row carries tan(+-pi/2) ~ 1e16 (which once turned the rounding of
# theta + pi into metres).
@pytest.mark.parametrize("name, sigma2_db", [
    (n, sd) for n in sorted(BASELINES) for sd in (-30.0, -10.0, 0.0)])
def test_both_bearing_conventions_give_the_same_estimate(name, sigma2_db):
    s = paper_scenario(300, sigma2_db=sigma2_db, rng=9)
    f = BASELINES[name]
    with np.errstate(all="ignore"):
        given = f(s.positions, s.azimuth, s.elevation)
        turned = f(s.positions, *_reverse(s.azimuth, s.elevation))
    assert np.all(np.isfinite(given))
    # MLE: up to its stopping tolerance (1e-10 of the range per step).
    tol = 1e-6 * SCENE if name == "mle" else 1e-7 * (1.0 + np.abs(given))
    np.testing.assert_array_less(np.abs(turned - given), tol)


@pytest.mark.parametrize("name", ["conventional_ls", "msd_ls", "br_ple"])
def test_plane_estimators_accept_a_mixture_uav_by_uav(name):
    s = paper_scenario(300, sigma2_db=-20.0, rng=10)
    f = BASELINES[name]
    mixed = _reverse(s.azimuth, s.elevation, slice(0, 20, 3))
    np.testing.assert_allclose(f(s.positions, *mixed), f(s.positions, s.azimuth, s.elevation),
                               rtol=1e-7, atol=1e-7)
    if name == "br_ple":
        assert np.array_equal(br_ple(s.positions, *mixed).fallback,
                              br_ple(s.positions, s.azimuth, s.elevation).fallback)


def test_mle_reports_the_convention_it_found():
    s = paper_scenario(400, sigma2_db=-20.0, rng=11)
    assert np.all(mle(s.positions, s.azimuth, s.elevation).status == MLEStatus.OK)
    turned = mle(s.positions, *_reverse(s.azimuth, s.elevation))
    assert np.all(turned.status == MLEStatus.REVERSED)
    assert turned.status.dtype == np.int8


@pytest.mark.parametrize("reversed_uavs", [1, 5, 10])
def test_mle_mixture_is_flagged_at_low_noise(reversed_uavs):
    s = paper_scenario(400, sigma2_db=-30.0, rng=12)
    r = mle(s.positions, *_reverse(s.azimuth, s.elevation, slice(0, reversed_uavs)))
    flagged = r.status == MLEStatus.MIXED
    assert np.all(np.isnan(r.position[flagged]))
    # Only a reversed UAV within 10 start errors of the start can pass as
    # consistent (measured: 0.5% of cases for one UAV), and then the
    # estimate stays in the scene.
    assert np.mean(flagged) >= (0.98 if reversed_uavs == 1 else 1.0)
    err = np.linalg.norm(r.position[~flagged] - s.source[~flagged], axis=-1)
    assert np.all(err < SCENE)


@pytest.mark.parametrize("sigma2_db", [-10.0, 0.0])
def test_mle_mixture_at_high_noise_is_never_absurd_without_status(sigma2_db):
    # Above ~0.26 rad a reversed bearing cannot be told from noise; what
    # must hold is that no position far outside the scene comes back as OK.
    s = paper_scenario(1000, sigma2_db=sigma2_db, rng=13)
    with np.errstate(all="ignore"):
        r = mle(s.positions, *_reverse(s.azimuth, s.elevation, slice(0, 10)))
    good = r.status <= MLEStatus.REVERSED
    assert np.all(np.isnan(r.position[~good]))
    assert np.all(np.isfinite(r.position[good]))
    err = np.linalg.norm(r.position[good] - s.source[good], axis=-1)
    assert np.all(err <= 1e3 * SCENE)        # the run-away guard's bound
    assert np.any(r.status == MLEStatus.FAILED)   # the guard does fire here


def test_mle_without_a_finite_start_fails_with_status():
    pos, az, el, src = _noiseless(trials=3)
    init = src.copy()
    init[1] = np.nan
    r = mle(pos, az, el, init=init)
    assert r.status.tolist() == [MLEStatus.OK, MLEStatus.FAILED, MLEStatus.OK]
    assert np.all(np.isnan(r.position[1])) and r.iterations[1] == 0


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
    c = crlb(s.positions, s.source, s.sigma)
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
