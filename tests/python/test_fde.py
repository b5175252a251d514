"""Per-UAV noise, UAV position sigmas and FDE: the extension against the
NumPy reference bit for bit, the chi-square threshold against SciPy, and
what the estimators promise (equal per-UAV sigmas = one pair, a faulty
UAV is excluded, the covariance follows the position sigma)."""

import numpy as np
import pytest

import pyaoa
from pyaoa import reference

DTYPES = (np.float32, np.float64)
WLS_FIELDS = ("position", "covariance", "sigma2", "status")
FDE_FIELDS = ("position", "covariance", "statistic", "threshold", "status",
              "excluded", "n_excluded")


def same_bits(a, b):
    a, b = np.ascontiguousarray(a), np.ascontiguousarray(b)
    return a.dtype == b.dtype and a.shape == b.shape and a.tobytes() == b.tobytes()


def scene(rng, n, m, sigma=0.0316, faults=0, size=(0.2, 0.5), dt=np.float64):
    """The paper's cube (M UAVs uniform in 50 m around the source); the
    first ``faults`` UAVs get bearing errors of ``size`` rad (random sign)
    in both angles."""
    src = rng.uniform(-20, 20, (n, 1, 3))
    pos = src + rng.uniform(-25, 25, (n, m, 3))
    d = pos - src
    az = np.arctan2(d[..., 1], d[..., 0]) + sigma * rng.standard_normal((n, m))
    el = (np.arctan2(d[..., 2], np.hypot(d[..., 0], d[..., 1]))
          + sigma * rng.standard_normal((n, m)))
    for ang in (az, el):
        ang[:, :faults] += (rng.choice([-1.0, 1.0], (n, faults))
                            * rng.uniform(*size, (n, faults)))
    return pos.astype(dt), az.astype(dt), el.astype(dt), src[:, 0]


def both(name, *args, **kw):
    a = getattr(pyaoa, name)(*args, on_error="nan", **kw)
    b = getattr(reference, name)(*args, on_error="nan", **kw)
    return a, b


def assert_same(a, b, fields, what):
    for f in fields:
        assert same_bits(getattr(a, f), getattr(b, f)), (what, f)


@pytest.mark.parametrize("dt", DTYPES)
@pytest.mark.parametrize("m", [2, 3, 7, 20])
def test_msd_wls_uav_bitexact(rng, dt, m):
    pos, az, el, _ = scene(rng, 200, m, dt=dt)
    us = rng.uniform(0.005, 0.1, (200, m, 2)).astype(dt)
    ps = rng.uniform(0.0, 2.0, (200, m)).astype(dt)
    for kw in (dict(uav_sigma=us), dict(uav_sigma=us, position_sigma=ps),
               dict(sigma=[0.01, 0.03], position_sigma=0.5),
               dict(uav_sigma=us, passes=0), dict(uav_sigma=us, passes=3)):
        a, b = both("msd_wls", pos, az, el, **kw)
        assert_same(a, b, WLS_FIELDS, sorted(kw))
        assert (a.status == 0).mean() > 0.9


@pytest.mark.parametrize("dt", DTYPES)
def test_equal_uav_sigmas_are_the_pair(rng, dt):
    pos, az, el, _ = scene(rng, 50, 9, dt=dt)
    for passes in (0, 1, 2):
        a = pyaoa.msd_wls(pos, az, el, passes, sigma=[0.02, 0.03])
        b = pyaoa.msd_wls(pos, az, el, passes, uav_sigma=np.broadcast_to(
            np.array([0.02, 0.03], dt), (9, 2)))
        c = pyaoa.msd_wls(pos, az, el, passes, uav_sigma=np.array(
            [[0.02, 0.03]], dt), position_sigma=0.0)
        assert_same(a, b, WLS_FIELDS, passes)
        # a zero position sigma adds +0 to every plane's variance
        assert_same(a, c, WLS_FIELDS, passes)


def test_position_sigma_widens_the_covariance(rng):
    pos, az, el, _ = scene(rng, 20, 12)
    base = pyaoa.msd_wls(pos, az, el, sigma=0.0316)
    gps = pyaoa.msd_wls(pos, az, el, sigma=0.0316, position_sigma=0.5)
    tr0 = np.trace(base.covariance, axis1=-2, axis2=-1)
    tr1 = np.trace(gps.covariance, axis1=-2, axis2=-1)
    assert (tr1 > tr0).all()
    # an enormous position sigma makes every plane equally uncertain:
    # the covariance tends to s^2 (sum a a^T)^-1 of MSD-LS's planes
    big = pyaoa.msd_wls(pos, az, el, sigma=1e-6, position_sigma=1.0)
    assert np.isfinite(big.covariance).all()


def test_noise_arguments_are_checked(rng):
    pos, az, el, _ = scene(rng, 4, 5)
    with pytest.raises(ValueError, match="not both"):
        pyaoa.msd_wls(pos, az, el, sigma=0.01, uav_sigma=np.ones((5, 2)))
    with pytest.raises(ValueError, match=r"uav_sigma must have shape"):
        pyaoa.msd_wls(pos, az, el, uav_sigma=np.ones((4, 2)))
    with pytest.raises(ValueError, match=r"position_sigma must be"):
        pyaoa.msd_wls(pos, az, el, sigma=0.01, position_sigma=np.ones(4))
    with pytest.raises(ValueError, match="do not broadcast"):
        pyaoa.msd_wls(pos, az, el, uav_sigma=np.ones((3, 5, 2)))
    with pytest.raises(ValueError, match="needs sigma"):
        pyaoa.fde(pos, az, el)
    for bad in (1.0, True, "1"):
        with pytest.raises(TypeError):
            pyaoa.fde(pos, az, el, sigma=0.01, max_exclusions=bad)
    with pytest.raises(ValueError):
        pyaoa.fde(pos, az, el, sigma=0.01, max_exclusions=-1)
    with pytest.raises(TypeError):
        pyaoa.fde(pos, az, el, sigma=0.01, pfa="0.1")
    # uav_sigma widening the batch: one geometry, three noise hypotheses
    r = pyaoa.msd_wls(pos[0], az[0], el[0], uav_sigma=np.full((3, 5, 2), 0.01))
    assert r.position.shape == (3, 3) and r.covariance.shape == (3, 3, 3)


@pytest.mark.parametrize("dt", DTYPES)
@pytest.mark.parametrize("m,faults", [(3, 0), (5, 1), (10, 2), (20, 2),
                                      (20, 4), (40, 6)])
def test_fde_bitexact(rng, dt, m, faults):
    pos, az, el, _ = scene(rng, 150, m, faults=faults, dt=dt)
    us = rng.uniform(0.02, 0.05, (150, m, 2)).astype(dt)
    e = min(m - 2, pyaoa.FDE_MAX_EXCLUSIONS)
    for kw in (dict(sigma=0.0316, max_exclusions=min(e, 2)),
               dict(uav_sigma=us, max_exclusions=e, pfa=1e-2),
               dict(uav_sigma=us, position_sigma=0.5, max_exclusions=min(e, 1),
                    passes=2),
               dict(sigma=0.0316, max_exclusions=0, pfa=0.3)):
        a, b = both("fde", pos, az, el, **kw)
        assert_same(a, b, FDE_FIELDS, (m, faults, sorted(kw)))


def test_fde_excludes_the_faulty_uavs(rng):
    pos, az, el, src = scene(rng, 400, 20, faults=2)
    r = pyaoa.fde(pos, az, el, sigma=0.0316, max_exclusions=3, pfa=1e-3,
                  on_error="nan")
    ok = r.status == 0
    assert ok.mean() > 0.97
    caught = r.excluded[:, :2].all(axis=1)
    assert caught[ok].mean() > 0.97
    assert (r.n_excluded[ok] >= 2).all()
    # the excluded UAVs' planes are out of the statistic: it passed
    assert (r.statistic[ok] <= r.threshold[ok]).all()
    err = np.linalg.norm(r.position - src, axis=-1)
    plain = pyaoa.msd_wls(pos, az, el, sigma=0.0316, on_error="nan")
    err0 = np.linalg.norm(plain.position - src, axis=-1)
    assert np.nanmedian(err[ok]) < 0.5 * np.nanmedian(err0)


def test_fde_without_faults_rarely_excludes(rng):
    pos, az, el, _ = scene(rng, 2000, 20)
    r = pyaoa.fde(pos, az, el, sigma=0.0316, pfa=1e-2, on_error="nan")
    assert (r.status == 0).all()
    # the linearised test at sigma^2 = -30 dB: close to the nominal 1 %
    assert (r.n_excluded > 0).mean() < 0.03
    assert not r.excluded[r.n_excluded == 0].any()


def test_fde_zero_exclusions_is_msd_wls(rng):
    """With the test passing at once, FDE's fit is MSD-WLS's, bit for bit."""
    pos, az, el, _ = scene(rng, 100, 12)
    f = pyaoa.fde(pos, az, el, sigma=0.0316, pfa=1e-9, max_exclusions=0,
                  on_error="nan")
    w = pyaoa.msd_wls(pos, az, el, uav_sigma=np.full((12, 2), 0.0316))
    ok = f.status == 0
    assert ok.mean() > 0.9
    assert same_bits(f.position[ok], w.position[ok])
    assert same_bits(f.covariance[ok], w.covariance[ok])
    np.testing.assert_allclose(f.statistic[ok], w.sigma2[ok] * (2 * 12 - 3),
                               rtol=1e-12)


@pytest.mark.parametrize("dt", DTYPES)
def test_threshold_against_scipy(dt):
    """The documented accuracy of the threshold (include/aoa3d.h)."""
    chi2 = pytest.importorskip("scipy.stats").chi2
    from pyaoa.reference._fde import fde_threshold, fde_z
    from pyaoa.reference._precision import prec_of

    p = prec_of(dt)
    ks = np.arange(1, 512, 2)
    worst = np.zeros(ks.shape)
    for pfa in np.geomspace(1e-6, 0.5, 30):
        pt = p.t(pfa)
        thr = fde_threshold(p, ks.astype(p.t), fde_z(p, pt),
                            fde_z(p, p.HALF * pt))
        worst = np.maximum(worst, np.abs(thr / chi2.isf(float(pt), ks) - 1))
    assert worst[0] < (3e-4 if dt == np.float32 else 1e-8)
    assert worst[1] < 0.07
    assert worst[2:].max() < 0.046
    assert worst[ks >= 37].max() < 0.006
    # and the extension's threshold is the reference's (M = 20, nothing
    # excluded: 37 degrees of freedom)
    rng = np.random.default_rng(5)
    pos, az, el, _ = scene(rng, 3, 20, dt=dt)
    r = pyaoa.fde(pos, az, el, sigma=0.0316, pfa=1e-3, max_exclusions=0,
                  on_error="nan")
    z = fde_z(p, p.t(1e-3)), fde_z(p, p.HALF * p.t(1e-3))
    want = fde_threshold(p, np.array([37.0], p.t), *z)[0]
    assert same_bits(r.threshold[r.status == 0][:1], np.array([want]))


def test_crlb_position_nuisance_is_the_schur_complement(rng):
    """The study's bound with UAV positions as Gaussian nuisance parameters
    (each UAV's angle block R + s^2 J J^T) equals the source block of the
    inverse of the full Fisher information over (source, UAV positions)
    with the Gaussian prior on the positions."""
    crlb = pytest.importorskip("pyaoa_study.crlb")
    angles_jacobian = crlb.angles_jacobian

    m = 5
    pos = rng.uniform(-25, 25, (m, 3))
    src = rng.uniform(-5, 5, 3)
    sig = rng.uniform(0.01, 0.05, (m, 2))
    ps = rng.uniform(0.1, 2.0, m)
    jac = angles_jacobian(pos, src)                  # d angles / d source
    g = np.zeros((2 * m, 3 + 3 * m))
    for i in range(m):
        g[2 * i:2 * i + 2, :3] = jac[i]
        g[2 * i:2 * i + 2, 3 + 3 * i:6 + 3 * i] = -jac[i]  # d / d UAV i
    fim = g.T @ np.diag(1.0 / sig.reshape(-1) ** 2) @ g
    fim[3:, 3:] += np.diag(np.repeat(1.0 / ps ** 2, 3))
    want = np.trace(np.linalg.inv(fim)[:3, :3])
    got = crlb.crlb_uav_trace(pos, src, sig, ps)
    np.testing.assert_allclose(got, want, rtol=1e-9)
    # and with exact positions it is the ordinary per-UAV bound
    keep = np.ones(m)
    keep[0] = 0.0
    sub = crlb.crlb_uav_trace(pos[1:], src, sig[1:])
    np.testing.assert_allclose(crlb.crlb_uav_trace(pos, src, sig, keep=keep),
                               sub, rtol=1e-12)


def test_fde_result_behaves_like_every_result():
    # the shared result base: unpacking in field order, _asdict, NumPy
    # scalars for a single case, pickling
    import pickle

    pos = np.array([[500., 0, 100], [0, 400, 150], [-300, -200, 80],
                    [200, -400, 120], [100, 100, 300]])
    d = pos - np.array([10., 20, 5])
    az = np.arctan2(d[:, 1], d[:, 0])
    el = np.arctan2(d[:, 2], np.hypot(d[:, 0], d[:, 1]))
    r = pyaoa.fde(pos, az, el, sigma=1e-2)
    position, status, covariance, statistic, threshold, excluded, n = r
    assert list(r._asdict()) == ["position", "status", "covariance",
                                 "statistic", "threshold", "excluded",
                                 "n_excluded"]
    assert isinstance(status, np.int32) and status == 0 and r.ok
    assert excluded.shape == (5,) and not excluded.any() and n == 0
    back = pickle.loads(pickle.dumps(r))
    assert all(np.array_equal(a, b) for a, b in zip(back, r))
