"""Per-UAV MSD-WLS and FDE from direction vectors (``directions=``; C
``aoa_msd_wls_uav_dir_*``, ``aoa_fde_dir_*``).

* Extension == reference bit for bit (every output and the status) on
  random cases: the scenes and vector randomisation of test_directions.py
  (cube, far, nearly collinear; lengths 1e-6 .. 1e6, both senses, vertical
  and invalid vectors), per-UAV sigmas, position sigmas, and faulty UAVs
  (vectors turned by 0.2-0.5 rad) so that FDE excludes.
* The vector of the angles gives the angle form's estimate to rounding and
  FDE excludes the same UAVs.
* workers=2 and a converted (Fortran-order) copy keep the bits.
"""

from __future__ import annotations

import numpy as np
import pytest

pytest.importorskip("pyaoa._core", exc_type=ModuleNotFoundError)

import pyaoa  # noqa: E402
from pyaoa import reference  # noqa: E402
from test_directions import _bits, randomise, scene  # noqa: E402

DTYPES = [np.float32, np.float64]
WLS_FIELDS = ("position", "covariance", "sigma2", "status")
FDE_FIELDS = ("position", "covariance", "statistic", "threshold", "status",
              "excluded", "n_excluded")
PLAN = [(3, 1500), (5, 1500), (8, 1000), (20, 600), (64, 100), (256, 12)]


def turn(rng, dirs, n_faulty):
    """The first n_faulty vectors of each case turned by 0.2-0.5 rad (a
    faulty bearing), their lengths kept."""
    d = dirs.copy()
    f = d[:, :n_faulty]
    ln = np.linalg.norm(f, axis=-1, keepdims=True)
    kick = rng.standard_normal(f.shape)
    kick -= (kick * f).sum(-1, keepdims=True) * f / ln ** 2
    kick /= np.linalg.norm(kick, axis=-1, keepdims=True)
    ang = rng.uniform(0.2, 0.5, f.shape[:-1] + (1,))
    d[:, :n_faulty] = np.cos(ang) * f + np.sin(ang) * ln * kick
    return d


def noise_kwargs(rng, n, m, dt, fde):
    """Per-UAV sigmas and position sigmas, some out of range (0, NaN)."""
    us = rng.uniform(0.005, 0.05, (n, m, 2))
    us[rng.random((n, m, 2)) < 0.001] = rng.choice([0.0, np.nan, -1.0])
    ps = rng.uniform(0.0, 2.0, (n, m))
    e = min(m - 2, 3)
    kws = [dict(uav_sigma=us.astype(dt)),
           dict(uav_sigma=us.astype(dt), position_sigma=ps.astype(dt)),
           dict(sigma=[0.01, 0.02], position_sigma=0.5)]
    if fde:
        kws[0].update(max_exclusions=e)
        kws[1].update(max_exclusions=min(e, 1), pfa=1e-2, passes=2)
        kws[2].update(max_exclusions=0)
    else:
        kws[1].update(passes=0)
        kws[2].update(passes=3)
    return kws


def assert_same(a, b, fields, what):
    for f in fields:
        x, y = getattr(a, f), getattr(b, f)
        assert x.dtype == y.dtype and x.shape == y.shape, (what, f)
        n = x.shape[0]
        bad = np.flatnonzero((_bits(x.astype(np.int32) if x.dtype == bool
                                    else x) !=
                              _bits(y.astype(np.int32) if y.dtype == bool
                                    else y)).reshape(n, -1).any(1))
        assert bad.size == 0, (f"{what}: {f} differs in {bad.size} cases, "
                               f"first {bad[0]}")


@pytest.mark.parametrize("dt", DTYPES, ids=["f32", "f64"])
@pytest.mark.parametrize("est", ["msd_wls", "fde"])
def test_extension_equals_reference(est, dt):
    rng = np.random.default_rng(17 + len(est) + np.dtype(dt).itemsize)
    fields = FDE_FIELDS if est == "fde" else WLS_FIELDS
    cases = 0
    for m, n in PLAN:
        for kind in ("cube", "far", "collinear"):
            pos, dirs = scene(rng, n, m, kind)
            d = turn(rng, dirs, rng.integers(0, max(1, m // 4) + 1))
            d = randomise(rng, d, rng.choice([0.0, 1e-4, 1e-2]))
            with np.errstate(all="ignore"):
                pos_t, d_t = pos.astype(dt), d.astype(dt)
            for kw in noise_kwargs(rng, n, m, dt, est == "fde"):
                a = getattr(pyaoa, est)(pos_t, directions=d_t,
                                        on_error="nan", **kw)
                b = getattr(reference, est)(pos_t, directions=d_t,
                                            on_error="nan", **kw)
                assert_same(a, b, fields, f"{est} {sorted(kw)} M={m} {kind}")
                cases += n
    assert cases >= 20000


def _angle_scene(rng, dt, n=400, m=12, faults=2):
    pos, dirs = scene(rng, n, m, "cube")
    az = np.arctan2(dirs[..., 1], dirs[..., 0]) + 1e-3 * rng.standard_normal((n, m))
    el = (np.arctan2(dirs[..., 2], np.hypot(dirs[..., 0], dirs[..., 1]))
          + 1e-3 * rng.standard_normal((n, m)))
    az[:, :faults] += rng.choice([-0.4, 0.4], (n, faults))
    pos_t, az_t, el_t = (x.astype(dt) for x in (pos, az, el))
    s, c = reference.sincos(az_t)
    se, ce = reference.sincos(el_t)
    return pos_t, az_t, el_t, np.stack([ce * c, ce * s, se], -1)


@pytest.mark.parametrize("dt", DTYPES, ids=["f32", "f64"])
def test_vector_of_the_angles_gives_the_angle_estimate(dt):
    rng = np.random.default_rng(23)
    pos, az, el, d = _angle_scene(rng, dt)
    tol = {np.float32: 2e-3, np.float64: 1e-9}[dt]
    kw = dict(sigma=1e-3, max_exclusions=3)
    a = pyaoa.fde(pos, az, el, on_error="nan", **kw)
    b = pyaoa.fde(pos, directions=-3.5 * d, on_error="nan", **kw)
    assert (a.status == 0).mean() > 0.95
    same = (a.status == 0) & (b.status == 0)
    assert same.mean() > 0.95
    assert (a.excluded[same] == b.excluded[same]).all(axis=1).mean() > 0.99
    assert a.excluded[same][:, :2].all(axis=1).mean() > 0.95
    scale = 1 + np.abs(a.position).max()
    np.testing.assert_allclose(b.position[same], a.position[same], rtol=0,
                               atol=tol * scale)
    us = np.full(pos.shape[:-1] + (2,), 1e-3, dt)
    w = pyaoa.msd_wls(pos, az, el, uav_sigma=us, position_sigma=0.1)
    v = pyaoa.msd_wls(pos, directions=d, uav_sigma=us, position_sigma=0.1)
    np.testing.assert_allclose(v.position, w.position, rtol=0,
                               atol=tol * scale)


@pytest.mark.parametrize("est", ["msd_wls", "fde"])
def test_workers_and_converted_copies_keep_the_bits(est):
    rng = np.random.default_rng(29)
    n, m = 6000, 8
    pos, dirs = scene(rng, n, m, "cube")
    d = randomise(rng, turn(rng, dirs, 1), 1e-3)
    kw = dict(uav_sigma=np.full((n, m, 2), 0.01), position_sigma=0.2,
              on_error="nan")
    if est == "fde":
        kw.update(max_exclusions=2)
    f = getattr(pyaoa, est)
    runs = [f(pos, directions=d, **kw),
            f(pos, directions=np.asfortranarray(d), **kw),
            f(pos, directions=d, workers=2, **kw)]
    fields = FDE_FIELDS if est == "fde" else WLS_FIELDS
    for r in runs[1:]:
        assert_same(runs[0], r, fields, est)
    # the batch widened by the noise: one geometry, three hypotheses
    r = f(pos[0], directions=d[0], uav_sigma=np.full((3, m, 2), 0.01),
          on_error="nan", **({"max_exclusions": 1} if est == "fde" else {}))
    assert r.position.shape == (3, 3) and r.covariance.shape == (3, 3, 3)
