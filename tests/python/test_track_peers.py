"""The tracker's peers (pyaoa_study.track_peers, track_compare; issue 24
item 4): the conversion of angles and state order to Stone Soup's, its
process noise against ours, one EKF step against a hand-written one, the
MSD-WLS-window Kalman filter on noiseless bearings, the verdicts, and the
run without Stone Soup.  The Stone Soup tests skip when it is missing."""

from __future__ import annotations

import datetime
from types import SimpleNamespace

import numpy as np
import pytest

from pyaoa_study import track_compare as TC
from pyaoa_study import track_peers as TP

needs_ss = pytest.mark.skipif(not TP.have_stonesoup(),
                              reason="Stone Soup not installed (the 'peers' extra)")


def ours_angles(sensor, x):
    d = np.asarray(x)[:3] - sensor
    return np.arctan2(d[1], d[0]), np.arctan2(d[2], np.hypot(d[0], d[1]))


def small_scene(rng, k=240, speed=12.0, sigma=0.0, static=False):
    """Four UAVs on an 800 m orbit taking turns at 10 Hz; an emitter at
    constant velocity (or static): (times, uav, az, el, truth (k, 6))."""
    t = np.arange(k) / 10.0
    i = np.arange(k) % 4
    ang = rng.uniform(0, 2 * np.pi) + i * np.pi / 2 + 0.02 * t
    uav = np.stack([800 * np.cos(ang), 800 * np.sin(ang), 100 + 30 * i], -1)
    v = np.zeros(3) if static else np.array([speed, 0.4 * speed, 0.0])
    p0 = np.array([-50.0, 20.0, 5.0])
    truth = np.concatenate([p0 + v * t[:, None], np.broadcast_to(v, (k, 3))], -1)
    d = truth[:, :3] - uav
    az = np.arctan2(d[:, 1], d[:, 0]) + sigma * rng.standard_normal(k)
    el = np.arctan2(d[:, 2], np.hypot(d[:, 0], d[:, 1])) + sigma * rng.standard_normal(k)
    return t, uav, az, el, truth


def test_state_order():
    ours = np.array([1.0, 2, 3, 4, 5, 6])              # x y z vx vy vz
    ss = TP.to_ss_state(ours)
    assert ss.tolist() == [1, 4, 2, 5, 3, 6]           # x vx y vy z vz
    p = np.arange(36.0).reshape(6, 6)
    xs, ps = TP.to_ss_state(ours, p)
    xo, po = TP.from_ss_state(xs, ps)
    assert np.array_equal(xo, ours) and np.array_equal(po, p)
    assert ps[1, 0] == p[3, 0] and ps[2, 3] == p[1, 4]


def test_wrap_angle():
    a = np.array([np.pi, -np.pi, 3 * np.pi / 2, -3.5, 0.1])
    w = TP.wrap_angle(a)
    assert np.all((w >= -np.pi) & (w < np.pi))
    assert np.allclose(np.exp(1j * w), np.exp(1j * a))


@needs_ss
def test_measurement_function_is_our_az_el():
    from stonesoup.models.measurement.nonlinear import \
        CartesianToElevationBearing
    from stonesoup.types.state import State

    rng = np.random.default_rng(5)
    for n in range(200):
        x = np.concatenate([rng.uniform(-500, 500, 3), rng.normal(0, 10, 3)])
        s = rng.uniform(-1000, 1000, 3)
        if n < 4:   # azimuth at +-pi and its neighbours: the wrap
            s = x[:3] + [300.0, (-1) ** n * 1e-9 * (n > 1), 20.0]
        m = CartesianToElevationBearing(
            ndim_state=6, mapping=(0, 2, 4), noise_covar=np.eye(2),
            translation_offset=s.reshape(3, 1))
        z = m.function(State(TP.to_ss_state(x).reshape(6, 1)))
        az, el = ours_angles(s, x)
        assert float(z[0, 0]) == pytest.approx(el, abs=1e-12)
        # a bearing and ours are the same direction (ours may be pi where
        # theirs is -pi); away from the cut, the same number
        assert np.exp(1j * float(z[1, 0])) == pytest.approx(np.exp(1j * az), abs=1e-12)
        assert float(z[1, 0]) == pytest.approx(float(TP.wrap_angle(az)), abs=1e-12)


@needs_ss
@pytest.mark.parametrize("dt", [0.0, 1e-3, 0.137, 2.5])
@pytest.mark.parametrize("q", [0.0, 0.005, 3.0])
def test_process_noise_is_ours(dt, q):
    model = TP.stonesoup_models(q)
    h = datetime.timedelta(seconds=dt)
    qs, fs = model.covar(time_interval=h), model.matrix(time_interval=h)
    # back to our order
    perm = TP.SS_OF_OURS
    assert np.allclose(np.asarray(qs)[np.ix_(perm, perm)], TP.ncv_q(dt, q),
                       rtol=1e-12, atol=0)
    assert np.array_equal(np.asarray(fs)[np.ix_(perm, perm)], TP.ncv_f(dt))
    blk = q * np.array([[dt**3 / 3, dt**2 / 2], [dt**2 / 2, dt]])
    assert np.allclose(TP.ncv_q(dt, q)[np.ix_([1, 4], [1, 4])], blk, rtol=1e-15)


def _ekf_step(x, p, dt, q, sensor, az, el, sigma):
    """One EKF step in our order and angle convention, by hand."""
    f = TP.ncv_f(dt)
    x, p = f @ x, f @ p @ f.T + TP.ncv_q(dt, q)
    d = x[:3] - sensor
    rh2 = d[0] ** 2 + d[1] ** 2
    rh, r2 = np.sqrt(rh2), rh2 + d[2] ** 2
    h = np.zeros((2, 6))
    h[0, :2] = [-d[1] / rh2, d[0] / rh2]                        # azimuth
    h[1, :3] = [-d[0] * d[2] / (rh * r2), -d[1] * d[2] / (rh * r2), rh / r2]
    a0, e0 = ours_angles(sensor, x)
    nu = np.array([np.angle(np.exp(1j * (az - a0))), el - e0])
    s = h @ p @ h.T + np.diag([sigma**2, sigma**2])
    k = p @ h.T @ np.linalg.inv(s)
    return x + k @ nu, (np.eye(6) - k @ h) @ p


@needs_ss
def test_stonesoup_ekf_step_is_a_hand_ekf_step():
    rng = np.random.default_rng(2)
    t, uav, az, el, truth = small_scene(rng, k=12, sigma=0.01)
    x0 = truth[0] + [5, -3, 2, 1, -1, 0.5]
    p0 = np.diag([30.0, 30, 10, 20, 20, 20]) ** 2
    xs, ps = TP.stonesoup_track("ekf", t[1:3], uav[1:3], az[1:3], el[1:3],
                                0.01, x0, p0, t[0], 0.05)
    x, p = x0, p0
    for i in (1, 2):
        x, p = _ekf_step(x, p, t[i] - t[i - 1], 0.05, uav[i], az[i], el[i], 0.01)
        # Stone Soup's Jacobian of this model is a finite difference
        # (stonesoup.functions.jacobian, forward steps of 1e8 ulp: up to
        # 5e-5 of the largest element here), so the agreement is to its
        # precision; a wrong order or angle convention is off by metres
        assert np.abs(xs[i - 1] - x).max() < 1e-3
        assert np.abs(ps[i - 1] - p).max() < 1e-3 * np.abs(p).max()


@needs_ss
@pytest.mark.parametrize("kind", ["ekf", "ukf"])
def test_stonesoup_converges_on_noiseless_bearings(kind):
    rng = np.random.default_rng(3)
    t, uav, az, el, truth = small_scene(rng, k=160)
    x0 = truth[0] + [20, -15, 5, 3, -2, 1]
    p0 = np.diag([30.0, 30, 10, 20, 20, 20]) ** 2
    xs, ps = TP.stonesoup_track(kind, t[1:], uav[1:], az[1:], el[1:], 1e-3,
                                x0, p0, t[0], 1e-4)
    assert np.abs(xs[-1] - truth[-1]).max() < 0.05
    assert np.allclose(ps, np.swapaxes(ps, -1, -2), atol=1e-9)


def test_window_kf_static_noiseless_is_exact():
    rng = np.random.default_rng(4)
    t, uav, az, el, truth = small_scene(rng, static=True)
    xs, ps = TP.window_kf(t, uav, az, el, 0.01, 0.0, 20.0)
    assert np.isnan(xs[: 10]).all()            # before the first window ends
    assert np.isfinite(xs[10:]).all()
    assert np.abs(xs[10:, :3] - truth[10:, :3]).max() < 1e-6
    assert np.abs(xs[-1, 3:]).max() < 1e-6     # the velocity too
    # the covariance shrinks window by window
    tr = np.trace(ps[:, :3, :3], axis1=-2, axis2=-1)
    assert tr[-1] < tr[10] / 5


def test_window_kf_moving_noiseless_converges():
    rng = np.random.default_rng(6)
    t, uav, az, el, truth = small_scene(rng, k=400)
    # the emitter moves 13 m within a window taken as one snapshot: the
    # fix is not exactly the position at the window's mean time (the
    # baseline's own model error, under 1 m here), not a divergence
    xs, _ = TP.window_kf(t, uav, az, el, 1e-3, 1e-4, 20.0)
    late = t > 20
    assert np.isnan(xs[:10]).all() and np.isfinite(xs[10:]).all()
    assert np.abs(xs[late, :3] - truth[late, :3]).max() < 1.0
    assert np.abs(xs[late, 3:] - truth[late, 3:]).max() < 0.1
    # windows of 0.4 s (4 bearings each, boundaries on bearing times)
    xs, _ = TP.window_kf(t, uav, az, el, 1e-3, 1e-4, 20.0, window=0.4)
    assert np.isnan(xs[:4]).all() and np.isfinite(xs[4:]).all()
    assert np.abs(xs[late, :3] - truth[late, :3]).max() < 0.5


def test_verdicts():
    def row(case, m, rmse, nees):
        return {"case": case, "method": m, "pos_rmse": rmse, "nees": nees}
    summary = [row("cv", "ours", 2.0, 6.3), row("cv", "ss_ekf", 2.0, 7.5),
               row("cv", "ss_ukf", 1.9, 6.2), row("static", "ours", 1.0, 6.9),
               row("static", "ss_ekf", 1.2, 5.0), row("cv", "window_kf", 9, 9)]
    timing = [{"method": "ours", "s_per_update": 1e-6},
              {"method": "ss_ekf", "speedup": 1500.0, "speedup_lo": 1200.0,
               "speedup_hi": 1600.0, "repeats": 5},
              {"method": "ss_ukf", "speedup": 120.0, "speedup_lo": 95.0,
               "speedup_hi": 130.0, "repeats": 5}]
    v = {(d["goal"][:5], d["peer"], d["case"]): d["verdict"]
         for d in TC.verdicts(summary, timing)}
    assert v == {
        ("posit", "ss_ekf", "cv"): "MET",          # equal
        ("consi", "ss_ekf", "cv"): "MET",          # closer to 6
        ("posit", "ss_ukf", "cv"): "NOT MET",      # 2.0 / 1.9 > 1.01
        ("consi", "ss_ukf", "cv"): "MET",          # 6.3: within 10 % of 6
        ("posit", "ss_ekf", "static"): "MET",      # better
        # |6.9/6 - 1| = 0.15 > 0.10, but the peer's |5/6 - 1| = 0.167 is worse
        ("consi", "ss_ekf", "static"): "MET",
        ("at le", "ss_ekf", "cv"): "MET",
        ("at le", "ss_ukf", "cv"): "NOT MET",      # lowest repeat under 100x
    }
    # consistency worse than the peer and outside 10 %: NOT MET
    s2 = [row("cv", "ours", 1.0, 7.0), row("cv", "ss_ekf", 1.0, 6.1)]
    v2 = {d["goal"][:5]: d["verdict"] for d in TC.verdicts(s2, [])}
    assert v2 == {"posit": "MET", "consi": "NOT MET"}


def _tiny_make(case, rng):
    t, uav, az, el, truth = small_scene(rng, k=120, sigma=0.01,
                                        static=(case == "static"))
    scn = SimpleNamespace(times=t, uav_pos=uav, truth=truth,
                          q_true=0.0 if case == "static" else 1e-3,
                          sigma=np.full(t.size, 0.01), n_start=8, K=t.size,
                          az_true=az, el_true=el)
    return scn, az, el


def test_summary_and_over_time_on_a_tiny_run():
    res = TC.run_case("cv", 3, 1, methods=["ours", "window_kf"], make=_tiny_make)
    rows = TC.summarize(res, t_after=3.0, boot=200)
    by = {r["method"]: r for r in rows}
    assert by["ours"]["pos_lo"] <= by["ours"]["pos_rmse"] <= by["ours"]["pos_hi"]
    assert 0 < by["window_kf"]["ours_over_pos"]
    # recomputed by hand from the stored errors
    d = res["data"]["ours"]
    e2 = np.concatenate([a[t > 3.0] for t, a in zip(d["t"], d["e2p"])])
    assert by["ours"]["pos_rmse"] == pytest.approx(np.sqrt(e2.mean()), rel=1e-12)
    ot = TC.over_time(res)
    assert {r["method"] for r in ot} == {"ours", "window_kf"}


def test_without_stonesoup_the_part_is_skipped(tmp_path, monkeypatch, capsys):
    monkeypatch.setattr(TP, "have_stonesoup", lambda: False)
    assert TC.main(["--quick", "--out", str(tmp_path)], make=_tiny_make) == 0
    err = capsys.readouterr().err
    assert "Stone Soup is not installed" in err
    md = (tmp_path / "TRACK_PEERS.md").read_text()
    assert "skipped" in md and "Stone Soup EKF" not in md
    rows = (tmp_path / "track_peers.csv").read_text().splitlines()
    assert len(rows) == 1 + 2 * 2                      # 2 cases x (ours, window_kf)
    assert (tmp_path / "track_peers_timing.csv").read_text().count("ss_") == 0
    import csv
    with open(tmp_path / "track_peers_time.csv") as f:
        for r in csv.DictReader(f):      # plain numbers, no numpy reprs
            float(r["t_mid"]), float(r["pos_rmse"]), int(r["n"])
