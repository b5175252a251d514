"""The tracker (aoa_track_*, pyaoa.track, pyaoa.Tracker): bit-identity with
the NumPy reference in both precisions, the gate, the time rules, a static
emitter with q = 0, the positive definiteness of every covariance over
1e5 random sequences, pickling, and the input checks."""

from __future__ import annotations

import math
import pickle

import numpy as np
import pytest

import pyaoa
import pyaoa.reference as ref

DTYPES = (np.float32, np.float64)


def scene(rng, n=3, k=120, n_uav=4, rate=10.0, sigma=0.01, speed=12.0,
          outliers=()):
    """n tracks of k bearings: n_uav UAVs on an 800 m orbit taking turns
    at ``rate`` Hz, an emitter at constant velocity; returns
    (t, uav, az, el, dirs, truth) with truth (n, k, 6)."""
    idx = np.arange(k)
    t = np.broadcast_to(idx / rate, (n, k)).copy()
    i = idx % n_uav
    phase = rng.uniform(0, 2 * np.pi, (n, 1))
    ang = phase + i * 2 * np.pi / n_uav + 0.02 * t
    uav = np.stack([800 * np.cos(ang), 800 * np.sin(ang),
                    100 + 30 * i + 0 * t], axis=-1)
    heading = rng.uniform(0, 2 * np.pi, (n, 1))
    v = np.stack([speed * np.cos(heading), speed * np.sin(heading),
                  0 * heading], axis=-1)  # (n, 1, 3)
    p0 = rng.uniform(-200, 200, (n, 1, 3)) * [1, 1, 0.1]
    src = p0 + v * t[..., None]
    d = src - uav
    az = np.arctan2(d[..., 1], d[..., 0]) + sigma * rng.standard_normal((n, k))
    el = (np.arctan2(d[..., 2], np.hypot(d[..., 0], d[..., 1]))
          + sigma * rng.standard_normal((n, k)))
    for j in outliers:
        az[:, j] += 0.4
    dirs = np.stack([np.cos(el) * np.cos(az), np.cos(el) * np.sin(az),
                     np.sin(el)], axis=-1)
    truth = np.concatenate([src, np.broadcast_to(v, src.shape)], axis=-1)
    return t, uav, az, el, dirs, truth


KW = dict(sigma=0.01, q=1.0, vel_sigma=20.0, max_dt=2.0, pfa=1e-3,
          on_error="nan")


def cast(dt, *a):
    return tuple(np.asarray(x, dt) for x in a)


@pytest.mark.parametrize("dt", DTYPES)
@pytest.mark.parametrize("seed", range(4))
def test_bit_identical_to_reference(dt, seed):
    rng = np.random.default_rng(seed)
    t, uav, az, el, dirs, _ = scene(rng, n=5, k=80, outliers=(30, 61))
    t, uav, az, el, dirs = cast(dt, t, uav, az, el, dirs)
    ps = np.asarray(rng.uniform(0, 2, t.shape), dt) * (seed % 2)
    kw = dict(KW, position_sigma=ps, q=[0.0, 1.0, 3.5, 0.2][seed])
    for extra in ({}, {"start": 6, "passes": 0}):
        a = pyaoa.track(t, uav, az, el, **kw, **extra)
        b = ref.track(t, uav, az, el, **kw, **extra)
        assert a == b
        assert a.state.dtype == dt and a.status.dtype == np.int32
        assert (a.status[:, 30] == pyaoa.ERR_GATED).all()
    a = pyaoa.track(t, uav, directions=dirs, **kw)
    b = ref.track(t, uav, directions=dirs, **kw)
    assert a == b
    ini = (uav[:, 0] * 0, np.eye(3) * 1e4, t[:, 0] - 0.5)
    a = pyaoa.track(t, uav, az, el, init=ini, **kw)
    b = ref.track(t, uav, az, el, init=ini, **kw)
    assert a == b
    assert a.ok.sum() > 0.9 * a.ok.size


@pytest.mark.parametrize("dt", DTYPES)
def test_tracks_a_moving_emitter(dt):
    rng = np.random.default_rng(7)
    t, uav, az, el, _, truth = scene(rng, n=20, k=300)
    r = pyaoa.track(*cast(dt, t, uav, az, el), **KW)
    # pfa = 1e-3: a few false alarms among 5920 updates, nothing else
    assert np.isin(r.status, (0, pyaoa.ERR_GATED)).all()
    assert (r.status == pyaoa.ERR_GATED).mean() < 3e-3
    err = r.state[:, 100:] - truth[:, 100:]
    pos_rmse = np.sqrt((err[..., :3] ** 2).sum(-1).mean())
    vel_rmse = np.sqrt((err[..., 3:] ** 2).sum(-1).mean())
    assert pos_rmse < 10.0 and vel_rmse < 3.0
    # the filter's own claim: NIS near 2; NEES below 6 here (q = 1 is
    # more process noise than this constant-velocity truth has: a
    # conservative covariance), not far from it
    c = r.covariance[:, 100:].astype(np.float64)
    e = err.astype(np.float64)
    nees = np.einsum("...i,...i->...", e, np.linalg.solve(c, e[..., None])[..., 0])
    assert 2.0 < nees.mean() < 9.0
    assert 1.6 < np.nanmean(r.nis[:, 100:]) < 2.6


def test_streaming_equals_batch_and_pickles():
    rng = np.random.default_rng(3)
    t, uav, az, el, _, _ = scene(rng, n=1, k=60, outliers=(40,))
    for dt in DTYPES:
        t1, u1, a1, e1 = cast(dt, t[0], uav[0], az[0], el[0])
        r = pyaoa.track(t1, u1, a1, e1, **KW)
        trk = pyaoa.Tracker(q=KW["q"], vel_sigma=KW["vel_sigma"],
                            max_dt=KW["max_dt"], pfa=KW["pfa"], dtype=dt)
        assert not trk.started and np.isnan(trk.state).all()
        trk.start(t1[3], u1[:4], a1[:4], e1[:4], sigma=KW["sigma"])
        assert np.array_equal(trk.state, r.state[3])
        for k in range(4, 60):
            s = trk.update(t1[k], u1[k], a1[k], e1[k], sigma=KW["sigma"])
            assert s == r.status[k]
            assert np.array_equal(trk.state, r.state[k])
            assert np.array_equal(trk.covariance, r.covariance[k])
            if k == 30:
                clone = pickle.loads(pickle.dumps(trk))
        assert trk.state.dtype == dt
        # the pickled copy continues exactly as the original did
        for k in range(31, 60):
            clone.update(t1[k], u1[k], a1[k], e1[k], sigma=KW["sigma"])
        assert np.array_equal(clone.state, trk.state)
        assert np.array_equal(clone.covariance, trk.covariance)


@pytest.mark.parametrize("dt", DTYPES)
def test_gate_rejects_an_outlier_and_leaves_the_track(dt):
    rng = np.random.default_rng(11)
    t, uav, az, el, _, _ = scene(rng, n=1, k=50)
    t, uav, az, el = cast(dt, t[0], uav[0], az[0], el[0])
    trk = pyaoa.Tracker(q=1.0, vel_sigma=20.0, max_dt=2.0, pfa=1e-3, dtype=dt)
    off = pyaoa.Tracker(q=1.0, vel_sigma=20.0, max_dt=2.0, pfa=0.0, dtype=dt)
    for tk in (trk, off):
        tk.start(t[3], uav[:4], az[:4], el[:4], sigma=0.01)
        for k in range(4, 40):
            assert tk.update(t[k], uav[k], az[k], el[k], sigma=0.01) == 0
    assert np.array_equal(trk.state, off.state)
    before = trk._buf.copy()
    bad = az[40] + dt(0.3)
    s = trk.update(t[40], uav[40], bad, el[40], sigma=0.01)
    assert s == pyaoa.ERR_GATED
    assert np.array_equal(trk._buf, before)          # not even predicted
    assert trk.last_nis > -2 * math.log(1e-3)
    # the same bearing with the gate off is accepted, and moves the track
    assert off.update(t[40], uav[40], bad, el[40], sigma=0.01) == 0
    assert off.last_nis == trk.last_nis
    assert not np.array_equal(off.state, trk.state)


def test_gate_threshold_is_minus_two_ln_pfa():
    for dt, rel in ((np.float32, 3e-7), (np.float64, 5e-16)):
        for pfa in (0.5, 0.1, 1e-3, 1e-9, 1e-30, np.finfo(dt).tiny,
                    1 - np.finfo(dt).eps):
            p = ref._track.prec_of(dt)
            cfg = ref._track.config(p, dt(0), dt(1), dt(pfa), dt(1))
            exact = -2 * math.log(float(dt(pfa)))
            assert abs(float(cfg.gate) - exact) <= 4 * rel * exact, (dt, pfa)


@pytest.mark.parametrize("dt", DTYPES)
def test_old_bearing_and_long_gap(dt):
    trk = pyaoa.Tracker(q=1.0, vel_sigma=5.0, max_dt=3.0, pfa=0, dtype=dt)
    trk.init([0, 0, 0], np.eye(3) * 100, 10.0)
    snap = trk._buf.copy()
    kw = dict(sigma=0.01, on_error="nan")
    u = [500.0, 0, 0]
    assert trk.update(9.5, u, np.pi, 0.0, **kw) == pyaoa.ERR_TIME
    assert trk.predict(9.99, on_error="nan") == pyaoa.ERR_TIME
    assert trk.update(13.5, u, np.pi, 0.0, **kw) == pyaoa.ERR_GAP
    assert trk.predict(13.01, on_error="nan") == pyaoa.ERR_GAP
    assert np.array_equal(trk._buf, snap)
    with pytest.raises(pyaoa.AOAError, match="AOA_ERR_GAP"):
        trk.update(14.0, u, np.pi, 0.0, sigma=0.01)
    assert np.array_equal(trk._buf, snap)
    # the same time as the track's, and exactly max_dt later, are fine
    assert trk.update(10.0, u, np.pi, 0.0, **kw) == 0
    assert trk.update(13.0, u, np.pi, 0.0, **kw) == 0
    assert trk.time == dt(13.0)


@pytest.mark.parametrize("dt", DTYPES)
def test_q0_accumulates_a_static_emitter(dt):
    """q = 0, a static emitter: after N bearings the tracker's position is
    as good as MSD-WLS over all of them taken as one snapshot, and its
    covariance shrinks like 1/N."""
    rng = np.random.default_rng(5)
    n_run, k = 200, 64
    t, uav, az, el, _, truth = scene(rng, n=n_run, k=k, speed=0.0,
                                     sigma=0.01)
    r = pyaoa.track(*cast(dt, t, uav, az, el), sigma=0.01, q=0.0,
                    vel_sigma=1e-3, max_dt=10.0, on_error="raise")
    w = pyaoa.msd_wls(*cast(dt, uav, az, el), passes=3, sigma=0.01)
    e_trk = ((r.state[:, -1, :3] - truth[:, -1, :3]) ** 2).sum(-1).mean()
    e_wls = ((w.position - truth[:, -1, :3]) ** 2).sum(-1).mean()
    assert abs(10 * math.log10(e_trk / e_wls)) < 0.5  # dB
    v16 = np.trace(r.covariance[:, 15, :3, :3], axis1=-2, axis2=-1)
    v64 = np.trace(r.covariance[:, 63, :3, :3], axis1=-2, axis2=-1)
    assert 2.5 < np.median(v16 / v64) < 6.0  # ~ 64/16 = 4


def _random_sequences(rng, n, k):
    """Adversarial-ish random tracks: random UAV positions near and far,
    random times (some equal), sigmas from 1e-4 to 0.3 rad, q over 8
    decades, some bearings pointing anywhere."""
    t = np.cumsum(rng.choice([0.0, 0.01, 0.1, 0.5, 1.5], (n, k)), axis=1)
    uav = rng.normal(0, 1, (n, k, 3)) * 10.0 ** rng.uniform(0, 4, (n, 1, 1))
    src = rng.normal(0, 100, (n, 1, 3))
    d = src - uav
    sig = 10.0 ** rng.uniform(-4, -0.5, (n, 2))
    az = np.arctan2(d[..., 1], d[..., 0]) + sig[:, :1] * rng.standard_normal((n, k))
    el = (np.arctan2(d[..., 2], np.hypot(d[..., 0], d[..., 1]))
          + sig[:, 1:] * rng.standard_normal((n, k)))
    wild = rng.random((n, k)) < 0.05
    az = np.where(wild, rng.uniform(-np.pi, np.pi, (n, k)), az)
    return t, uav, az, el, sig


def _check_spd(r):
    """Every covariance a track holds, after an accepted bearing or a
    rejected one (the track as it was), is symmetric and passes a float64
    Cholesky (what a caller would do with it); returns how many."""
    held = ~np.isnan(r.state[..., 0])  # not before the start
    c = r.covariance[held].astype(np.float64)
    assert np.array_equal(c, np.swapaxes(c, -1, -2))
    np.linalg.cholesky(c)  # raises LinAlgError if any is not SPD
    return c.shape[0]


@pytest.mark.parametrize("dt", DTYPES)
def test_covariance_spd_random_small(dt):
    rng = np.random.default_rng(17)
    t, uav, az, el, sig = _random_sequences(rng, 2000, 24)
    for q in (0.0, 1e-3, 10.0):
        r = pyaoa.track(*cast(dt, t, uav, az, el), sigma=sig.astype(dt),
                        q=q, vel_sigma=30.0, max_dt=4.0, pfa=1e-4,
                        start=3, on_error="nan")
        assert _check_spd(r) > 20000
        assert r == ref.track(*cast(dt, t, uav, az, el),
                              sigma=sig.astype(dt), q=q, vel_sigma=30.0,
                              max_dt=4.0, pfa=1e-4, start=3, on_error="nan")


@pytest.mark.parametrize("dt", DTYPES)
def test_covariance_spd_1e5_sequences(dt):
    """The property test of issue 24: 1e5 random sequences of 24 bearings
    per precision (q over 10 decades), every covariance a track holds SPD
    (~4 s per precision).  Some updates are refused with
    AOA_ERR_ILL_CONDITIONED (in float32 11-20 % of these adversarial ones,
    sigma down to 1e-4 rad: a covariance float32 cannot hold; in float64
    42 of 200,000), never returned indefinite."""
    rng = np.random.default_rng(2024)
    total = 0
    for chunk in range(10):
        t, uav, az, el, sig = _random_sequences(rng, 10_000, 24)
        r = pyaoa.track(*cast(dt, t, uav, az, el), sigma=sig.astype(dt),
                        q=10.0 ** (chunk - 5), vel_sigma=30.0, max_dt=4.0,
                        pfa=1e-4, start=3, on_error="nan")
        total += _check_spd(r)
    assert total > 1_500_000


BAD = [
    # (what, kwargs for pyaoa.track or a callable, expected status)
    ("q negative", dict(q=-1.0), pyaoa.ERR_CONFIG),
    ("q nan", dict(q=np.nan), pyaoa.ERR_CONFIG),
    ("max_dt zero", dict(max_dt=0.0), pyaoa.ERR_CONFIG),
    ("max_dt inf", dict(max_dt=np.inf), pyaoa.ERR_CONFIG),
    ("vel_sigma zero", dict(vel_sigma=0.0), pyaoa.ERR_SIGMA),
    ("vel_sigma nan", dict(vel_sigma=np.nan), pyaoa.ERR_SIGMA),
    ("pfa one", dict(pfa=1.0), pyaoa.ERR_PFA),
    ("pfa negative", dict(pfa=-0.1), pyaoa.ERR_PFA),
    ("pfa nan", dict(pfa=np.nan), pyaoa.ERR_PFA),
    ("sigma zero", dict(sigma=0.0), pyaoa.ERR_SIGMA),
    ("sigma negative", dict(sigma=[0.01, -0.01]), pyaoa.ERR_SIGMA),
]


@pytest.mark.parametrize("dt", DTYPES)
@pytest.mark.parametrize("what,kw,code", BAD, ids=[b[0] for b in BAD])
def test_bad_configuration(dt, what, kw, code):
    rng = np.random.default_rng(1)
    t, uav, az, el, _, _ = scene(rng, n=2, k=12)
    args = cast(dt, t, uav, az, el)
    full = dict(KW, **kw)
    r = pyaoa.track(*args, **full)
    assert (r.status == code).all(), what
    assert np.isnan(r.state).all()
    assert r == ref.track(*args, **full)
    with pytest.raises(pyaoa.AOAError) as e:
        pyaoa.track(*args, **dict(full, on_error="raise"))
    assert e.value.status == code and e.value.index == (0, 0)


@pytest.mark.parametrize("dt", DTYPES)
def test_bad_bearings_rejected_track_unchanged(dt):
    rng = np.random.default_rng(2)
    t, uav, az, el, dirs, _ = scene(rng, n=1, k=20)
    t, uav, az, el, dirs = cast(dt, t, uav, az, el, dirs)
    ps = np.zeros_like(t)
    t[0, 8] = np.nan
    az[0, 9] = np.inf
    el[0, 10] = 7.0
    uav[0, 11, 1] = np.nan
    ps[0, 12] = -1.0
    t[0, 13] = t[0, 12] - 1
    t[0, 14:] += 5.0  # a gap of 5 s > max_dt = 2
    r = pyaoa.track(t, uav, az, el, **dict(KW, position_sigma=ps))
    want = {8: pyaoa.ERR_NONFINITE, 9: pyaoa.ERR_NONFINITE,
            10: pyaoa.ERR_RANGE, 11: pyaoa.ERR_NONFINITE,
            12: pyaoa.ERR_SIGMA, 13: pyaoa.ERR_TIME, 14: pyaoa.ERR_GAP}
    for k, code in want.items():
        assert r.status[0, k] == code, k
        assert np.array_equal(r.state[0, k], r.state[0, 7])
        assert np.isnan(r.nis[0, k])
    assert r == ref.track(t, uav, az, el, **dict(KW, position_sigma=ps))
    d = dirs.copy()
    d[0, 9] = 0.0
    r = pyaoa.track(t, uav, directions=d, **KW)
    assert r.status[0, 9] == pyaoa.ERR_DIRECTION
    assert r == ref.track(t, uav, directions=d, **KW)


def test_argument_errors():
    t, uav = np.zeros(5), np.zeros((5, 3))
    a = np.zeros(5)
    kw = dict(sigma=0.01, q=1.0, vel_sigma=1.0, max_dt=1.0)
    with pytest.raises(ValueError, match="times"):
        pyaoa.track(np.zeros(4), uav, a, a, **kw)
    with pytest.raises(ValueError, match="start"):
        pyaoa.track(t, uav, a, a, start=6, **kw)
    with pytest.raises(ValueError, match="start"):
        pyaoa.track(t, uav, a, a, start=1, **kw)
    with pytest.raises(TypeError):
        pyaoa.track(t, uav, a, a, directions=uav, **kw)
    with pytest.raises(TypeError, match="init"):
        pyaoa.track(t, uav, a, a, init=[0, 0, 0], **kw)
    with pytest.raises(TypeError, match="q"):
        pyaoa.track(t, uav, a, a, sigma=0.01, q="1", vel_sigma=1.0,
                    max_dt=1.0)
    with pytest.raises(TypeError):
        pyaoa.Tracker(q=1.0, vel_sigma=1.0, max_dt=1.0, dtype=np.int32)
    trk = pyaoa.Tracker(q=1.0, vel_sigma=1.0, max_dt=1.0)
    with pytest.raises(pyaoa.AOAError, match="AOA_ERR_STATE"):
        trk.update(0.0, [0, 0, 0], 0.0, 0.0, sigma=0.01)
    with pytest.raises(pyaoa.AOAError, match="AOA_ERR_ILL_CONDITIONED"):
        trk.init([0, 0, 0], -np.eye(3), 0.0)
    assert not trk.started


def test_batch_broadcasting():
    rng = np.random.default_rng(4)
    t, uav, az, el, _, _ = scene(rng, n=6, k=30)
    full = pyaoa.track(t.reshape(2, 3, 30), uav.reshape(2, 3, 30, 3),
                       az.reshape(2, 3, 30), el.reshape(2, 3, 30), **KW)
    assert full.state.shape == (2, 3, 30, 6)
    assert full.covariance.shape == (2, 3, 30, 6, 6)
    flat = pyaoa.track(t, uav, az, el, **KW)
    assert np.array_equal(full.state.reshape(6, 30, 6), flat.state,
                          equal_nan=True)
    # one time line shared by every track
    shared = pyaoa.track(t[0], uav, az, el, **KW)
    assert np.array_equal(shared.state, flat.state, equal_nan=True)


# ---------------------------------------------------------------- golden

def _golden_dir():
    from pathlib import Path
    d = Path(__file__).resolve().parents[1] / "golden"
    if not (d / "track_f32.seq").is_file():
        pytest.skip(f"{d}: no tracker golden files (not a source checkout)")
    return d


def _golden_cases():
    import sys
    d = _golden_dir()
    sys.path.insert(0, str(d))
    try:
        import golden_track
    finally:
        sys.path.remove(str(d))
    return [c for p in ("f32", "f64")
            for c in golden_track.read(d / f"track_{p}.seq")]


@pytest.mark.parametrize("impl", [pyaoa, ref], ids=["extension", "reference"])
def test_golden_sequences(impl):
    """tests/golden/track_*.seq (written by the reference): the extension
    and the reference reproduce every status and bit, in both precisions
    (the C runner checks the same files on the host and the M4F)."""
    cases = _golden_cases()
    assert len(cases) >= 12
    iu = np.triu_indices(6)
    for c in cases:
        cfg = c.values(c.config)
        b = c.values([v for row in c.bearings for v in row]).reshape(c.k, 8)
        kw = dict(sigma=cfg[4:6], position_sigma=b[:, 7], q=cfg[0],
                  vel_sigma=cfg[1], pfa=cfg[2], max_dt=cfg[3],
                  passes=c.passes, on_error="nan")
        if c.has_init:
            v = c.values(c.init)
            cov = v[3:9]
            full = np.array([[cov[0], cov[1], cov[2]], [cov[1], cov[3], cov[4]],
                             [cov[2], cov[4], cov[5]]])
            kw["init"] = (v[:3], full, v[9])
        else:
            kw["start"] = c.start
        with np.errstate(all="ignore"):
            if c.dirs:
                r = impl.track(b[:, 0], b[:, 1:4], directions=b[:, 4:7], **kw)
            else:
                r = impl.track(b[:, 0], b[:, 1:4], b[:, 4], b[:, 5], **kw)
        assert list(r.status) == c.status, c.id
        got = np.concatenate([r.nis[:, None], r.time[:, None], r.state,
                              r.covariance[:, iu[0], iu[1]]], axis=1)
        want = c.values([v for row in c.out for v in row]).reshape(c.k, 29)
        u = np.uint32 if c.prec == "f32" else np.uint64
        assert np.array_equal(got.view(u), want.view(u)), c.id
