"""Frames (issue 24, item 6): ``pyaoa.body_to_enu``, ``body_azel_to_enu``
and ``attitude_sigma``.

* the extension and ``pyaoa.reference`` give the same bits, float32 and
  float64, with and without a mount, batched and broadcast;
* known rotations (identity, yaw 90 deg, pitch, roll, an antenna mount);
* against an independent computation: Euler angles (ZYX, yaw-pitch-roll)
  into rotation matrices, a quaternion built from the same angles, and
  the round trip ENU -> body (R^T) -> ENU;
* the result located by the core (UAVs at their attitudes, a known
  emitter), and the geodetic example of the README against pymap3d
  (skipped when pymap3d is not installed);
* the attitude-sigma recipe against a Monte Carlo of perturbed attitudes.
Bad inputs are rows of tests/python/test_bad_inputs.py.
"""
from __future__ import annotations

import numpy as np
import pytest

import pyaoa
from pyaoa import reference

DTYPES = (np.float32, np.float64)
# direction tolerance (unit vectors) of one rotation in each precision
TOL = {np.float32: 3e-6, np.float64: 1e-14}
S = np.sqrt(0.5)


def unit(v):
    v = np.asarray(v, np.float64)
    return v / np.linalg.norm(v, axis=-1, keepdims=True)


def same_bits(a, b):
    a, b = np.asarray(a), np.asarray(b)
    return a.dtype == b.dtype and a.shape == b.shape and a.tobytes() == b.tobytes()


def random_quats(rng, n, off=0.0):
    """n random attitude quaternions, |q|^2 up to `off` away from 1."""
    q = unit(rng.normal(size=(n, 4)))
    return q * np.sqrt(1 + rng.uniform(-off, off, (n, 1)))


# ------------------------------------------------- extension == reference

@pytest.mark.parametrize("dt", DTYPES)
@pytest.mark.parametrize("with_mount", [False, True])
def test_bits_equal_reference(dt, with_mount):
    rng = np.random.default_rng(24)
    n = 4000
    q = random_quats(rng, n, off=3e-3).astype(dt)
    m = random_quats(rng, n, off=3e-3).astype(dt) if with_mount else None
    v = (rng.normal(size=(n, 3)) * 10.0 ** rng.uniform(-3, 3, (n, 1))).astype(dt)
    # some cases fail: zero, NaN, a quaternion past the tolerance
    v[:20] = 0
    q[20:40, 1] = np.nan
    q[40:60] *= dt(1.01)
    a = pyaoa.body_to_enu(q, v, mount=m, on_error="nan")
    b = reference.body_to_enu(q, v, mount=m, on_error="nan")
    assert a.direction.dtype == dt and a.direction.shape == (n, 3)
    assert same_bits(a.direction, b.direction)
    assert np.array_equal(a.status, b.status)
    assert set(np.unique(a.status)) == {pyaoa.OK, pyaoa.ERR_DIRECTION,
                                        pyaoa.ERR_NONFINITE, pyaoa.ERR_ATTITUDE}
    # angles, over the whole accepted range and beyond
    az = rng.uniform(-7, 7, n).astype(dt)
    el = rng.uniform(-7, 7, n).astype(dt)
    az[:5] = 0
    el[:5] = -0.0
    a = pyaoa.body_azel_to_enu(q, az, el, mount=m, on_error="nan")
    b = reference.body_azel_to_enu(q, az, el, mount=m, on_error="nan")
    assert same_bits(a.direction, b.direction)
    assert np.array_equal(a.status, b.status)
    assert (a.status == pyaoa.ERR_RANGE).any() and (a.status == pyaoa.OK).any()


def test_broadcast_and_scalar_shapes():
    rng = np.random.default_rng(3)
    q = random_quats(rng, 6).reshape(2, 3, 4)
    v = rng.normal(size=(3, 3))                    # broadcasts over q's (2, 3)
    m = unit([1.0, 0.1, 0, 0])                     # one mount for all
    r = pyaoa.body_to_enu(q, v, mount=m)
    assert r.direction.shape == (2, 3, 3) and r.status.shape == (2, 3)
    for i in range(2):
        for j in range(3):
            one = pyaoa.body_to_enu(q[i, j], v[j], mount=m)
            assert one.status == pyaoa.OK and one.status.shape == ()
            assert same_bits(one.direction, r.direction[i, j])
    r2 = pyaoa.body_azel_to_enu(q, np.array([0.1, 0.2, 0.3]), 0.05)
    assert r2.direction.shape == (2, 3, 3)
    # float32 only when every array is float32; Python values follow them
    assert pyaoa.body_to_enu(q.astype(np.float32), [1, 0, 0]).direction.dtype == np.float32
    assert pyaoa.body_to_enu(q.astype(np.float32), v).direction.dtype == np.float64


# -------------------------------------------------------- known rotations

def axis_quat(angle, axis):
    ax = unit(axis)
    return np.concatenate([[np.cos(angle / 2)], np.sin(angle / 2) * ax])


@pytest.mark.parametrize("impl", [pyaoa, reference], ids=["extension", "reference"])
@pytest.mark.parametrize("dt", DTYPES)
def test_known_rotations(impl, dt):
    def enu(q, v, mount=None):
        m = None if mount is None else np.asarray(mount, dt)
        d, st = impl.body_to_enu(np.asarray(q, dt), np.asarray(v, dt), mount=m)
        assert st == pyaoa.OK
        return unit(d)

    tol = TOL[dt]
    ident = [1.0, 0, 0, 0]
    fwd, right, down = [1.0, 0, 0], [0, 1.0, 0], [0, 0, 1.0]
    # identity: exactly forward = north, right = east, down = -up
    d, _ = impl.body_to_enu(np.asarray(ident, dt), np.asarray(fwd, dt))
    assert d.tolist() == [0, 1, 0]
    np.testing.assert_array_equal(enu(ident, right), [1, 0, 0])
    np.testing.assert_array_equal(enu(ident, down), [0, 0, -1])
    # yaw 90 deg: heading east
    yaw90 = axis_quat(np.pi / 2, [0, 0, 1])
    np.testing.assert_allclose(enu(yaw90, fwd), [1, 0, 0], atol=tol)
    np.testing.assert_allclose(enu(yaw90, right), [0, -1, 0], atol=tol)
    # pitch 30 deg nose up
    p30 = axis_quat(np.pi / 6, [0, 1, 0])
    np.testing.assert_allclose(enu(p30, fwd), [0, np.cos(np.pi / 6), 0.5], atol=tol)
    # roll 90 deg, right wing down
    r90 = axis_quat(np.pi / 2, [1, 0, 0])
    np.testing.assert_allclose(enu(r90, right), [0, 0, -1], atol=tol)
    np.testing.assert_allclose(enu(r90, down), [-1, 0, 0], atol=tol)  # down -> west
    # an antenna looking right (mount: 90 deg about body z), and one
    # looking straight down (mount: -90 deg about body y)
    look_right = axis_quat(np.pi / 2, [0, 0, 1])
    np.testing.assert_allclose(enu(ident, fwd, look_right), [1, 0, 0], atol=tol)
    np.testing.assert_allclose(enu(yaw90, fwd, look_right), [0, -1, 0], atol=tol)
    look_down = axis_quat(-np.pi / 2, [0, 1, 0])
    np.testing.assert_allclose(enu(ident, fwd, look_down), [0, 0, -1], atol=tol)
    # angles: az 90 deg (right) = east with the identity; at yaw 90, south
    d, st = impl.body_azel_to_enu(np.asarray(yaw90, dt), dt(np.pi / 2), dt(0))
    np.testing.assert_allclose(unit(d), [0, -1, 0], atol=tol)
    d, st = impl.body_azel_to_enu(np.asarray(ident, dt), dt(0.3), dt(0.4))
    np.testing.assert_allclose(
        unit(d), [np.cos(0.4) * np.sin(0.3), np.cos(0.4) * np.cos(0.3), np.sin(0.4)],
        atol=tol)


def test_length_is_norm_squared():
    # a quaternion a little off unit length rotates as its normalised
    # self; the output has length |q|^2 |v|
    rng = np.random.default_rng(5)
    q = random_quats(rng, 500)
    v = rng.normal(size=(500, 3))
    k = np.sqrt(1 + rng.uniform(-3.9e-3, 3.9e-3, (500, 1)))
    d1, st1 = pyaoa.body_to_enu(q, v)
    d2, st2 = pyaoa.body_to_enu(q * k, v)
    assert (st1 == 0).all() and (st2 == 0).all()
    np.testing.assert_allclose(d2, d1 * k ** 2, rtol=1e-13, atol=1e-13)
    np.testing.assert_allclose(np.linalg.norm(d1, axis=1),
                               np.linalg.norm(v, axis=1), rtol=1e-13)


# --------------------------------------------- independent rotation matrices

def euler_matrix(yaw, pitch, roll):
    """Body FRD to NED, R = Rz(yaw) Ry(pitch) Rx(roll), from elementary
    rotations (no quaternion)."""
    cy, sy, cp, sp, cr, sr = (np.cos(yaw), np.sin(yaw), np.cos(pitch),
                              np.sin(pitch), np.cos(roll), np.sin(roll))
    rz = np.array([[cy, -sy, 0], [sy, cy, 0], [0, 0, 1]])
    ry = np.array([[cp, 0, sp], [0, 1, 0], [-sp, 0, cp]])
    rx = np.array([[1, 0, 0], [0, cr, -sr], [0, sr, cr]])
    return rz @ ry @ rx


def euler_quat(yaw, pitch, roll):
    """The same attitude as a quaternion: the standard ZYX formula."""
    cy, sy = np.cos(yaw / 2), np.sin(yaw / 2)
    cp, sp = np.cos(pitch / 2), np.sin(pitch / 2)
    cr, sr = np.cos(roll / 2), np.sin(roll / 2)
    return np.array([cr * cp * cy + sr * sp * sy, sr * cp * cy - cr * sp * sy,
                     cr * sp * cy + sr * cp * sy, cr * cp * sy - sr * sp * cy])


NED2ENU = np.array([[0, 1.0, 0], [1.0, 0, 0], [0, 0, -1.0]])


@pytest.mark.parametrize("dt", DTYPES)
def test_against_rotation_matrices(dt):
    rng = np.random.default_rng(11)
    for _ in range(200):
        yaw, pitch, roll = rng.uniform(-np.pi, np.pi), rng.uniform(-1.5, 1.5), \
            rng.uniform(-np.pi, np.pi)
        m_yaw, m_pitch, m_roll = rng.uniform(-np.pi, np.pi, 3) * [1, 0.4, 1]
        v = rng.normal(size=3)
        r = euler_matrix(yaw, pitch, roll)
        rm = euler_matrix(m_yaw, m_pitch, m_roll)
        want = unit(NED2ENU @ r @ rm @ v)
        d, st = pyaoa.body_to_enu(euler_quat(yaw, pitch, roll).astype(dt),
                                  v.astype(dt),
                                  mount=euler_quat(m_yaw, m_pitch, m_roll).astype(dt))
        assert st == 0
        np.testing.assert_allclose(unit(d), want, atol=4 * TOL[dt])
        # round trip: the ENU direction back into the body by R^T, and
        # through body_to_enu again
        back = (r @ rm).T @ (NED2ENU.T @ want)
        d2, _ = pyaoa.body_to_enu(euler_quat(yaw, pitch, roll).astype(dt),
                                  back.astype(dt),
                                  mount=euler_quat(m_yaw, m_pitch, m_roll).astype(dt))
        np.testing.assert_allclose(unit(d2), want, atol=4 * TOL[dt])
        # body angles: az from forward toward right, el up
        baz, bel = rng.uniform(-np.pi, np.pi), rng.uniform(-1.5, 1.5)
        vb = [np.cos(bel) * np.cos(baz), np.cos(bel) * np.sin(baz), -np.sin(bel)]
        d3, _ = pyaoa.body_azel_to_enu(euler_quat(yaw, pitch, roll).astype(dt),
                                       dt(baz), dt(bel))
        np.testing.assert_allclose(unit(d3), unit(NED2ENU @ r @ vb), atol=4 * TOL[dt])


# ----------------------------------------------------------- into the core

def body_bearing(q, mount, uav_enu, src_enu):
    """The bearing of src seen from the UAV, in the antenna frame (from
    the independent matrices): the inverse of body_to_enu."""
    e = np.asarray(src_enu, float) - np.asarray(uav_enu, float)
    ned = NED2ENU.T @ e
    r = euler_matrix(*q) @ euler_matrix(*mount)
    return r.T @ ned


def test_located_by_the_core():
    rng = np.random.default_rng(8)
    src = np.array([30.0, -40.0, 5.0])
    pos = src + np.array([[120.0, 10, 60], [-20, 140, 80], [-150, -30, 50],
                          [40, -130, 70]])
    att = [tuple(rng.uniform(-0.4, 0.4, 3) + [rng.uniform(-3, 3), 0, 0])
           for _ in pos]
    mount = (0.0, -0.6, 0.0)  # antenna tilted 0.6 rad down
    v = np.array([body_bearing(a, mount, p, src) for a, p in zip(att, pos)])
    q = np.array([euler_quat(*a) for a in att])
    d, st = pyaoa.body_to_enu(q, v, mount=euler_quat(*mount))
    assert (st == 0).all()
    fix = pyaoa.msd_ls(pos, directions=d)
    np.testing.assert_allclose(fix.position, src, atol=1e-9)


# The README's geodetic example, checked against pymap3d's own inverse.
def test_geodetic_example_with_pymap3d():
    pm = pytest.importorskip("pymap3d")
    lat0, lon0, h0 = 47.3769, 8.5417, 400.0            # the local origin
    src_geo = (47.3790, 8.5450, 405.0)                  # the emitter
    uav_geo = [(47.3750, 8.5400, 520.0), (47.3800, 8.5380, 480.0),
               (47.3770, 8.5500, 550.0), (47.3820, 8.5470, 500.0)]
    src = np.array(pm.geodetic2enu(*src_geo, lat0, lon0, h0))
    pos = np.array([pm.geodetic2enu(*g, lat0, lon0, h0) for g in uav_geo])
    att = [(0.3, 0.05, -0.02), (-1.2, 0.1, 0.03), (2.0, -0.04, 0.0),
           (3.0, 0.0, 0.1)]
    v = np.array([body_bearing(a, (0, 0, 0), p, src) for a, p in zip(att, pos)])
    d, st = pyaoa.body_to_enu(np.array([euler_quat(*a) for a in att]), v)
    fix = pyaoa.msd_ls(pos, directions=d)
    lat, lon, h = pm.enu2geodetic(*fix.position, lat0, lon0, h0)
    np.testing.assert_allclose([lat, lon], src_geo[:2], atol=1e-9)  # ~0.1 mm
    np.testing.assert_allclose(h, src_geo[2], atol=1e-4)


# ------------------------------------------------- attitude error as sigma

def small_rotation(rv):
    """Quaternions of the rotation vectors rv (N, 3)."""
    a = np.linalg.norm(rv, axis=-1, keepdims=True)
    return np.concatenate([np.cos(a / 2), np.sin(a / 2) * rv / a], -1)


def qmul(a, b):
    aw, ax, ay, az = np.moveaxis(a, -1, 0)
    bw, bx, by, bz = np.moveaxis(b, -1, 0)
    return np.stack([aw * bw - ax * bx - ay * by - az * bz,
                     aw * bx + ax * bw + ay * bz - az * by,
                     aw * by - ax * bz + ay * bw + az * bx,
                     aw * bz + ax * by - ay * bx + az * bw], -1)


def enu_angles(d):
    return (np.arctan2(d[..., 1], d[..., 0]),
            np.arctan2(d[..., 2], np.hypot(d[..., 0], d[..., 1])))


def wrap(a):
    return (a + np.pi) % (2 * np.pi) - np.pi


# Monte Carlo: 20000 perturbed attitudes per case; the sample standard
# deviation then has a relative standard error of 1/sqrt(2 N) = 0.5 %,
# and the first-order recipe is within ~1 % at these sigmas: tolerance 4 %.
MC_N = 20000
MC_RTOL = 0.04


MC_ATT = [(0.0, 0.0, 0.0), (1.0, 0.2, -0.1), (-2.5, -0.3, 0.4),
          (0.7, 0.6, 0.0), (2.0, 0.0, 0.8), (-0.4, 0.1, 0.2)]
MC_SIG = [(0.01, 0.01, 0.02), (0.02, 0.01, 0.005), (0.005, 0.02, 0.01),
          (0.01, 0.03, 0.01), (0.02, 0.02, 0.02), (0.0, 0.0, 0.03)]


def monte_carlo(case):
    """(the recipe's (sigma_az, sigma_el), the empirical one, q, d0) of
    one case: MC_N attitudes perturbed in the body axes."""
    rng = np.random.default_rng(100 + case)
    baz, bel = rng.uniform(-np.pi, np.pi), rng.uniform(-0.8, 0.8)
    q = euler_quat(*MC_ATT[case])
    v = [np.cos(bel) * np.cos(baz), np.cos(bel) * np.sin(baz), -np.sin(bel)]
    d0, _ = pyaoa.body_to_enu(q, v)
    want = pyaoa.attitude_sigma(q, d0, MC_SIG[case])
    # perturb in the body axes: q' = q (x) dq(rotation vector ~ N(0, sig^2))
    rv = rng.normal(size=(MC_N, 3)) * MC_SIG[case]
    qs = qmul(np.broadcast_to(q, (MC_N, 4)), small_rotation(rv + 1e-300))
    d, st = pyaoa.body_to_enu(qs, v)
    assert (st == 0).all()
    az0, el0 = enu_angles(d0)
    az, el = enu_angles(d)
    got = np.array([np.std(wrap(az - az0)), np.std(el - el0)])
    return want, got, q, d0


@pytest.mark.parametrize("case", range(6))
def test_attitude_sigma_matches_monte_carlo(case):
    want, got, q, d0 = monte_carlo(case)
    assert want.shape == (2,)
    np.testing.assert_allclose(got, want, rtol=MC_RTOL, atol=1e-5)
    # the total sigma for the estimators: in quadrature with the DF's
    total = np.hypot(0.01, want)
    assert (total >= 0.01).all() and (total >= want).all()


def test_attitude_sigma_level_yaw_only():
    # level flight, yaw error only: sigma_az = sigma_yaw, sigma_el = 0,
    # whatever the azimuth; batched
    az = np.linspace(-3, 3, 7)
    d = np.stack([np.cos(az), np.sin(az), np.zeros(7)], -1)
    s = pyaoa.attitude_sigma([1.0, 0, 0, 0], d, [0, 0, 0.02])
    np.testing.assert_allclose(s, np.tile([0.02, 0.0], (7, 1)), atol=1e-15)


if __name__ == "__main__":  # the figures: python tests/python/test_frames.py
    worst = 0.0
    for c in range(len(MC_ATT)):
        w, g, _, _ = monte_carlo(c)
        dev = g / w - 1
        worst = max(worst, float(np.abs(dev[w > 1e-4]).max()))
        print(f"case {c}: recipe {np.round(w, 5)}, Monte Carlo {np.round(g, 5)}, "
              f"relative difference {np.round(dev, 4)}")
    print(f"worst relative difference: {worst:.4f} (tolerance {MC_RTOL})")
