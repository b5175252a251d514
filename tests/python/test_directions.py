"""Bearings given as direction vectors (``directions=``, C ``aoa_*_dir_*``).

* Extension == reference bit for bit (every output and the status) on
  random cases: the paper's cube, far sources, nearly collinear UAVs, M
  from 2 to 256, lengths from 1e-6 to 1e6 in both senses, vertical vectors,
  and a sprinkling of zero, NaN, infinite and out-of-range-length vectors.
* The vector of the angles, ``[cos el cos az, cos el sin az, sin el]``,
  gives the angle form's estimate to rounding (not bit for bit: no sine is
  computed), for every estimator, and any length or sense gives the same
  estimate as the unit vector to rounding.
* A state may mix the two forms (checked through the C golden runner's
  incremental path; here: the one-shot results agree).
"""

from __future__ import annotations

import numpy as np
import pytest

core = pytest.importorskip("pyaoa._core", exc_type=ModuleNotFoundError)

import pyaoa  # noqa: E402
from pyaoa import reference  # noqa: E402

DTYPES = [np.float32, np.float64]
UINT = {np.dtype(np.float32): np.uint32, np.dtype(np.float64): np.uint64,
        np.dtype(np.int32): np.uint32}
KW = {"msd_ls": [{}],
      "cis": [{"iterations": k} for k in (0, 1, 3, 7)],
      "msd_wls": [{"passes": p} for p in (0, 1, 2)]
      + [{"passes": 1, "sigma": 0.01}]}
FIELDS = {"msd_ls": ("position",),
          "cis": ("position", "radius", "sigma2_paper", "sigma2"),
          "msd_wls": ("position", "covariance", "sigma2")}


def _bits(a):
    a = np.ascontiguousarray(np.asarray(a))
    return a.view(UINT[a.dtype])


def unit(az, el):
    ce = np.cos(el)
    return np.stack([ce * np.cos(az), ce * np.sin(az), np.sin(el)], -1)


def scene(rng, n, m, kind):
    """n cases of m UAVs: positions, exact bearing vectors (float64)."""
    src = rng.uniform(-20, 20, (n, 1, 3))
    if kind == "far":
        pos = rng.uniform(-25, 25, (n, m, 3))
        u = rng.standard_normal((n, 1, 3))
        src = pos.mean(1, keepdims=True) + 1e4 * u / np.linalg.norm(u, axis=-1,
                                                                   keepdims=True)
    elif kind == "collinear":
        d = rng.standard_normal((n, 1, 3))
        pos = src + 5 + rng.uniform(-40, 40, (n, m, 1)) * d
        pos = pos + 0.01 * rng.standard_normal((n, m, 3))
    else:
        pos = src + rng.uniform(-25, 25, (n, m, 3))
    return pos, pos - src


def randomise(rng, dirs, noise):
    """Noise, lengths 1e-6 .. 1e6, random senses, some vertical, and a few
    invalid vectors (zero, NaN, inf, huge, tiny)."""
    n, m, _ = dirs.shape
    d = dirs / np.linalg.norm(dirs, axis=-1, keepdims=True)
    d = d + noise * rng.standard_normal(d.shape)
    d = d * (10.0 ** rng.uniform(-6, 6, (n, m, 1)))
    d = d * rng.choice([-1.0, 1.0], (n, m, 1))
    vert = rng.random((n, m)) < 0.02
    d[vert, 0] = 0.0
    d[vert, 1] = rng.choice([0.0, -0.0, 1e-30], vert.sum())
    bad = rng.random((n, m)) < 0.003
    vals = np.array([0.0, np.nan, np.inf, -np.inf, 1e200, 1e-200])
    d[bad, rng.integers(0, 3, bad.sum())] = rng.choice(vals, bad.sum())
    zero = rng.random((n, m)) < 0.002
    d[zero] = 0.0
    return d


PLAN = [(2, 3000), (3, 3000), (5, 3000), (8, 2000), (20, 1000), (64, 300),
        (256, 60)]


@pytest.mark.parametrize("dt", DTYPES, ids=["f32", "f64"])
@pytest.mark.parametrize("est", ["msd_ls", "cis", "msd_wls"])
def test_extension_equals_reference(est, dt):
    rng = np.random.default_rng(7 + len(est) + np.dtype(dt).itemsize)
    cases = 0
    for m, n in PLAN:
        for kind in ("cube", "far", "collinear"):
            pos, dirs = scene(rng, n, m, kind)
            d = randomise(rng, dirs, rng.choice([0.0, 1e-4, 1e-2]))
            with np.errstate(all="ignore"):
                pos_t, d_t = pos.astype(dt), d.astype(dt)
            for kw in KW[est]:
                a = getattr(pyaoa, est)(pos_t, directions=d_t,
                                        on_error="nan", **kw)
                b = getattr(reference, est)(pos_t, directions=d_t,
                                            on_error="nan", **kw)
                for f in FIELDS[est] + ("status",):
                    x, y = getattr(a, f), getattr(b, f)
                    assert x.dtype == y.dtype
                    bad = np.flatnonzero(
                        (_bits(x) != _bits(y)).reshape(n, -1).any(1))
                    assert bad.size == 0, (
                        f"{est} {kw} M={m} {kind}: {f} differs in "
                        f"{bad.size} cases, first {bad[0]}")
                cases += n
    assert cases >= 20000


@pytest.mark.parametrize("dt", DTYPES, ids=["f32", "f64"])
@pytest.mark.parametrize("est", ["msd_ls", "cis", "msd_wls"])
def test_vector_of_the_angles_gives_the_angle_estimate(est, dt):
    rng = np.random.default_rng(11)
    pos, dirs = scene(rng, 500, 12, "cube")
    az = np.arctan2(dirs[..., 1], dirs[..., 0]) + 1e-3 * rng.standard_normal((500, 12))
    el = (np.arctan2(dirs[..., 2], np.hypot(dirs[..., 0], dirs[..., 1]))
          + 1e-3 * rng.standard_normal((500, 12)))
    pos_t, az_t, el_t = (x.astype(dt) for x in (pos, az, el))
    s, c = pyaoa.reference.sincos(az_t)
    se, ce = pyaoa.reference.sincos(el_t)
    d = np.stack([ce * c, ce * s, se], -1)  # the angles' d, in the type
    tol = {np.float32: 2e-3, np.float64: 1e-9}[dt]
    for kw in KW[est]:
        a = getattr(pyaoa, est)(pos_t, az_t, el_t, **kw)
        b = getattr(pyaoa, est)(pos_t, directions=d, **kw)
        c3 = getattr(pyaoa, est)(pos_t, directions=-7.5 * d, **kw)
        scale = 1 + np.abs(a.position).max()
        np.testing.assert_allclose(b.position, a.position, rtol=0,
                                   atol=tol * scale)
        np.testing.assert_allclose(c3.position, b.position, rtol=0,
                                   atol=tol * scale)
        if est == "msd_wls":
            np.testing.assert_allclose(b.covariance, a.covariance,
                                       rtol=1e-2 if dt == np.float32 else 1e-6,
                                       atol=1e-12)


def test_directions_broadcast_and_dtype():
    rng = np.random.default_rng(3)
    pos, dirs = scene(rng, 4, 6, "cube")
    one = pyaoa.msd_ls(pos[0], directions=dirs[0])
    many = pyaoa.msd_ls(pos[0], directions=np.broadcast_to(dirs[0], (3, 6, 3)))
    assert many.position.shape == (3, 3)
    assert (_bits(many.position) == _bits(one.position)[None]).all()
    f32 = pyaoa.cis(pos.astype(np.float32), directions=dirs.astype(np.float32))
    assert f32.position.dtype == np.float32
    w = pyaoa.msd_wls(pos, directions=dirs, sigma=np.full((2, 1, 2), 0.01))
    assert w.position.shape == (2, 4, 3)


@pytest.mark.parametrize("est", ["msd_ls", "cis", "msd_wls"])
def test_directions_fast_path_and_workers_keep_the_bits(est):
    """The caller's own arrays take _core.estimate's fast path, a copy
    that needs converting the prepared path, workers=2 two threads: every
    field and status bit for bit the same, and the same first error."""
    rng = np.random.default_rng(5)
    n, m = 6000, 8
    pos, dirs = scene(rng, n, m, "cube")
    d = randomise(rng, dirs, 1e-3)
    count = {"msd_ls": 0, "cis": 3, "msd_wls": 1}[est]
    assert core.plan_threads(est + "_dir", n, m, count, 2) == 2
    fast = core.estimate(est + "_dir", pos, d, d, count, None, 1, None, "nan")
    assert fast is not None  # the fast path took the arrays as they are
    assert core.estimate(est + "_dir", pos, np.asfortranarray(d),
                         np.asfortranarray(d), count) is None
    f = getattr(pyaoa, est)
    kw = {} if est == "msd_ls" else {
        "iterations" if est == "cis" else "passes": count}
    runs = [f(pos, directions=d, on_error="nan", **kw),
            f(pos, directions=np.asfortranarray(d), on_error="nan", **kw),
            f(pos, directions=d, on_error="nan", workers=2, **kw)]
    for r in runs:
        for fld in FIELDS[est] + ("status",):
            assert (_bits(getattr(r, fld)) == _bits(getattr(fast, fld))).all()
    assert (fast.status == pyaoa.ERR_DIRECTION).any()
    first = np.flatnonzero(fast.status)[0]
    for workers in (1, 2):
        with pytest.raises(pyaoa.AOAError) as ei:
            f(pos, directions=d, workers=workers, **kw)
        assert ei.value.index == (first,)
    one = f(pos[0], directions=dirs[0], **kw)
    assert one.status.shape == () and one.position.shape == (3,)
