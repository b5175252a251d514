"""Scenarios for the tracker's evidence (issue 24, item 3): a swarm of UAVs
reporting single bearings at their own times, and an emitter that is
static, drives at a nearly constant velocity, or turns.

Frames and conventions are the tracker's (``include/aoa3d.h``, "Tracking a
moving emitter"): ENU metres, seconds, the state ``(x, y, z, vx, vy, vz)``;
a bearing is the azimuth ``atan2(dy, dx)`` and elevation
``atan2(dz, hypot(dx, dy))`` of ``emitter - UAV`` at the bearing's time.

The swarm.  ``n_uav`` (4-8) UAVs fly distinct paths at 10-20 m/s: the
even-numbered ones orbit (radius 700-1000 m about the middle of the
emitter's path, 80-200 m up, either sense), the odd-numbered ones fly
straight lines tangential to a circle of 700-1000 m about it.  Each UAV
reports at its own rate (5-10 Hz), from its own phase, each interval
jittered by up to +-10 %; the reports of all UAVs are merged into one
time-sorted stream over ``[0, duration)``.

The emitter, by case:

* ``"static"``: at rest near the origin (``q_true = 0``);
* ``"cv"``: nearly constant velocity, the tracker's own motion model: the
  initial speed 11.5-13.5 m/s in a random horizontal direction, then the
  velocity a random walk driven by white acceleration of spectral density
  ``q`` (exact discretisation between the bearings' times), so that a
  tracker given ``q`` has its model matched;
* ``"turn"``: a coordinated turn, no process noise (``q_true = 0``): straight
  at 11.5-13.5 m/s, a turn of 90-150 degrees at 6-9 deg/s starting between
  a quarter and a third of the way in, then straight again.  A nearly
  constant velocity model is mismatched here by design.

:func:`make_scenario` draws one run (geometry and emitter);
:func:`redraw_truth` keeps a scenario's geometry and start and draws a new
emitter path (the Monte Carlo over the motion noise with a fixed swarm);
:func:`measure` draws the bearings' noise and outliers.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass

import numpy as np

__all__ = ["CASES", "Q_CV", "START_WINDOW", "TrackScenario", "make_scenario",
           "redraw_truth", "measure", "true_bearings"]

#: the emitter's motion cases
CASES = ("static", "cv", "turn")
#: the white-acceleration spectral density of the "cv" case, m^2/s^3: the
#: velocity wanders by sqrt(q t) per axis (0.55 m/s after 60 s)
Q_CV = 0.005
#: the bootstrap window, s: the bearings with t <= START_WINDOW start the
#: tracker (``TrackScenario.n_start``)
START_WINDOW = 0.5


@dataclass(frozen=True, eq=False)
class TrackScenario:
    """One run's geometry and truth; K bearings, time-sorted.

    Attributes
    ----------
    case : str
        One of :data:`CASES`.
    times : ndarray (K,)
        Each bearing's time, s, non-decreasing.
    uav_pos : ndarray (K, 3)
        The reporting UAV's position at that time.
    uav_id : ndarray of int (K,)
        Which UAV reported it.
    truth : ndarray (K, 6)
        The emitter's state at that time.
    sigma : ndarray (K,)
        The bearing's noise sigma (both angles), rad.
    q_true : float
        The emitter's white-acceleration spectral density (0 unless "cv").
    az_true, el_true : ndarray (K,)
        The noiseless bearing.
    rates : ndarray (n_uav,)
        Each UAV's nominal report rate, Hz.
    n_start : int
        Bearings in the bootstrap window (t <= START_WINDOW): a tracker's
        ``start=``.
    x0 : ndarray (6,)
        The emitter's state at t = 0 (before the first bearing).
    """

    case: str
    times: np.ndarray
    uav_pos: np.ndarray
    uav_id: np.ndarray
    truth: np.ndarray
    sigma: np.ndarray
    q_true: float
    az_true: np.ndarray
    el_true: np.ndarray
    rates: np.ndarray
    n_start: int
    x0: np.ndarray

    @property
    def n_uav(self) -> int:
        return int(self.rates.size)

    @property
    def K(self) -> int:
        return int(self.times.size)


def true_bearings(uav_pos, emitter):
    """Azimuth and elevation of ``emitter - uav_pos`` (the tracker's
    convention); both arrays ``(..., 3)``."""
    d = np.asarray(emitter, np.float64) - np.asarray(uav_pos, np.float64)
    az = np.arctan2(d[..., 1], d[..., 0])
    el = np.arctan2(d[..., 2], np.hypot(d[..., 0], d[..., 1]))
    return az, el


def _report_times(rng, n_uav, duration):
    """Each UAV's report times: rate 5-10 Hz, own phase, +-10 % jitter."""
    rates = rng.uniform(5.0, 10.0, n_uav)
    out = []
    for r in rates:
        n = int(np.ceil(duration * r * 1.2)) + 2
        steps = rng.uniform(0.9, 1.1, n) / r
        t = rng.uniform(0.0, 1.0 / r) + np.concatenate(([0.0], np.cumsum(steps[:-1])))
        out.append(t[t < duration])
    return rates, out


def _uav_paths(rng, n_uav, centre, duration):
    """One path function per UAV: t (n,) -> positions (n, 3)."""
    paths = []
    for i in range(n_uav):
        speed = rng.uniform(10.0, 20.0)
        alt = rng.uniform(80.0, 200.0)
        radius = rng.uniform(700.0, 1000.0)
        phase = rng.uniform(0.0, 2.0 * np.pi)
        sense = rng.choice((-1.0, 1.0))
        off = rng.uniform(-100.0, 100.0, 2)
        if i % 2 == 0:                                   # an orbit
            c = centre[:2] + off
            w = sense * speed / radius

            def path(t, c=c, w=w, radius=radius, phase=phase, alt=alt):
                a = phase + w * t
                return np.stack([c[0] + radius * np.cos(a),
                                 c[1] + radius * np.sin(a),
                                 np.full_like(t, alt)], axis=-1)
        else:                                            # a straight line
            # tangential to the circle of `radius` about the centre,
            # passing its tangent point half-way through the flight
            p0 = centre[:2] + off + radius * np.array([np.cos(phase), np.sin(phase)])
            head = phase + sense * 0.5 * np.pi
            u = speed * np.array([np.cos(head), np.sin(head)])

            def path(t, p0=p0, u=u, alt=alt, tm=0.5 * duration):
                return np.stack([p0[0] + u[0] * (t - tm), p0[1] + u[1] * (t - tm),
                                 np.full_like(t, alt)], axis=-1)
        paths.append((path, speed))
    return paths


def _cv_path(times, x0, q, rng):
    """Exact-discretisation NCV path through ``times`` from state ``x0``
    at ``times[0]``: (K, 6)."""
    dt = np.diff(times, prepend=times[0])
    K = times.size
    # per step, the 2x2 covariance of (position, velocity) increments
    # q [[h^3/3, h^2/2], [h^2/2, h]], per axis, drawn by its Cholesky factor
    z = rng.standard_normal((K, 3, 2))
    if q > 0:
        l11 = np.sqrt(q * dt ** 3 / 3.0)
        # l21 = (q h^2 / 2) / l11, l22 = sqrt(q h - l21^2)
        l21 = np.where(l11 > 0, q * dt ** 2 / 2.0 / np.where(l11 > 0, l11, 1.0), 0.0)
        l22 = np.sqrt(np.maximum(q * dt - l21 ** 2, 0.0))
        wp = l11[:, None] * z[..., 0]
        wv = l21[:, None] * z[..., 0] + l22[:, None] * z[..., 1]
    else:
        wp = np.zeros((K, 3))
        wv = np.zeros((K, 3))
    wp[0] = 0.0
    wv[0] = 0.0
    v = x0[3:] + np.cumsum(wv, axis=0)                   # v_k = v_{k-1} + wv_k
    v_prev = np.vstack([x0[3:][None], v[:-1]])
    p = x0[:3] + np.cumsum(dt[:, None] * v_prev + wp, axis=0)
    return np.concatenate([p, v], axis=-1)


def _turn_path(times, x0, t_turn, omega, angle):
    """Straight, a coordinated horizontal turn of ``angle`` at rate
    ``omega`` (signed) from ``t_turn``, straight again: (K, 6)."""
    v0 = x0[3:5]
    speed = np.hypot(*v0)
    h0 = np.arctan2(v0[1], v0[0])
    t = times - times[0]
    t_end = t_turn + abs(angle / omega)
    tt = np.clip(t, t_turn, t_end) - t_turn              # time spent turning
    heading = h0 + omega * tt
    # position: straight to t_turn, the arc, then straight
    p = np.empty((t.size, 3))
    t1 = np.minimum(t, t_turn)
    p[:, 0] = x0[0] + v0[0] * t1
    p[:, 1] = x0[1] + v0[1] * t1
    r = speed / omega
    p[:, 0] += r * (np.sin(heading) - np.sin(h0))
    p[:, 1] += -r * (np.cos(heading) - np.cos(h0))
    t3 = np.maximum(t - t_end, 0.0)
    p[:, 0] += speed * np.cos(heading) * t3
    p[:, 1] += speed * np.sin(heading) * t3
    p[:, 2] = x0[2]
    v = np.stack([speed * np.cos(heading), speed * np.sin(heading),
                  np.zeros_like(t)], axis=-1)
    return np.concatenate([p, v], axis=-1)


def make_scenario(case: str, rng, *, n_uav: int = 6, duration: float = 60.0,
                  sigma: float = 0.02, outlier_frac: float = 0.0,
                  q: float = Q_CV) -> TrackScenario:
    """One run: the swarm's paths and report times, and the emitter's
    path, all drawn from ``rng``.

    Parameters
    ----------
    case : {"static", "cv", "turn"}
    rng : numpy.random.Generator
    n_uav : int, 4-8
    duration : float, s
    sigma : float, rad
        Every bearing's noise sigma (both angles), 0.01-0.03 in the study.
    outlier_frac : float
        Accepted for the shared interface; the outliers are drawn by
        :func:`measure` (the scenario itself is noise-free).
    q : float
        The "cv" case's white-acceleration spectral density, m^2/s^3.
    """
    if case not in CASES:
        raise ValueError(f"case must be one of {CASES}, got {case!r}")
    if not 4 <= n_uav <= 8:
        raise ValueError(f"n_uav must be 4-8, got {n_uav}")
    if not duration > 0:
        raise ValueError("duration must be > 0")
    # the emitter's start, and the middle of its path (the swarm's centre)
    p0 = np.array([*rng.uniform(-100.0, 100.0, 2), rng.uniform(0.0, 20.0)])
    if case == "static":
        x0 = np.concatenate([p0, np.zeros(3)])
        mid = p0
    else:
        speed = rng.uniform(11.5, 13.5)
        head = rng.uniform(0.0, 2.0 * np.pi)
        x0 = np.concatenate([p0, [speed * np.cos(head), speed * np.sin(head), 0.0]])
        mid = p0 + 0.5 * duration * x0[3:]
        if case == "turn":
            t_turn = rng.uniform(0.25, 1.0 / 3.0) * duration
            omega = np.deg2rad(rng.uniform(6.0, 9.0)) * rng.choice((-1.0, 1.0))
            angle = np.deg2rad(rng.uniform(90.0, 150.0)) * np.sign(omega)
            # the swarm centred on the path's middle: approximate it by the
            # path's mean over a coarse grid
            grid = np.linspace(0.0, duration, 61)
            mid = _turn_path(grid, x0, t_turn, omega, angle)[:, :3].mean(axis=0)
    rates, per_uav = _report_times(rng, n_uav, duration)
    paths = _uav_paths(rng, n_uav, mid, duration)
    times = np.concatenate(per_uav)
    uav_id = np.concatenate([np.full(t.size, i) for i, t in enumerate(per_uav)])
    order = np.argsort(times, kind="stable")
    times, uav_id = times[order], uav_id[order]
    uav_pos = np.empty((times.size, 3))
    for i, (path, _speed) in enumerate(paths):
        sel = uav_id == i
        uav_pos[sel] = path(times[sel])
    if case == "static":
        truth = np.broadcast_to(x0, (times.size, 6)).copy()
        q_true = 0.0
    elif case == "cv":
        # x0 is the state at t = 0; the first bearing's state follows it
        t_all = np.concatenate([[0.0], times])
        truth = _cv_path(t_all, x0, q, rng)[1:]
        q_true = float(q)
    else:
        truth = _turn_path(np.concatenate([[0.0], times]), x0, t_turn, omega,
                           angle)[1:]
        q_true = 0.0
    az, el = true_bearings(uav_pos, truth[:, :3])
    n_start = int(np.count_nonzero(times <= START_WINDOW))
    return TrackScenario(case=case, times=times, uav_pos=uav_pos,
                         uav_id=uav_id, truth=truth,
                         sigma=np.full(times.size, float(sigma)),
                         q_true=q_true, az_true=az, el_true=el, rates=rates,
                         n_start=n_start, x0=x0)


def redraw_truth(scn: TrackScenario, rng) -> TrackScenario:
    """The same swarm, report times and emitter start, a new draw of the
    emitter's motion noise (the "cv" case; the others are deterministic
    and come back unchanged)."""
    if scn.q_true == 0.0:
        return scn
    truth = _cv_path(np.concatenate([[0.0], scn.times]), scn.x0, scn.q_true,
                     rng)[1:]
    az, el = true_bearings(scn.uav_pos, truth[:, :3])
    return dataclasses.replace(scn, truth=truth, az_true=az, el_true=el)


def measure(scn: TrackScenario, rng, *, outlier_frac: float = 0.0,
            clean_first: int = 0):
    """Noisy bearings of a scenario.

    Gaussian noise of ``scn.sigma`` on both angles; a fraction
    ``outlier_frac`` of the bearings (chosen at random, none among the
    first ``clean_first``: e.g. a tracker's bootstrap window, which has no
    gate) replaced by outliers: each angle offset from the truth by
    0.2-0.5 rad with a random sign.

    Returns
    -------
    az, el : ndarray (K,)
    is_outlier : ndarray of bool (K,)
    """
    K = scn.K
    az = scn.az_true + scn.sigma * rng.standard_normal(K)
    el = scn.el_true + scn.sigma * rng.standard_normal(K)
    is_out = np.zeros(K, bool)
    if outlier_frac > 0:
        pool = np.arange(min(clean_first, K), K)
        n_out = int(round(outlier_frac * K))
        pick = rng.choice(pool, size=min(n_out, pool.size), replace=False)
        is_out[pick] = True
        n = pick.size
        az[pick] = scn.az_true[pick] + rng.choice((-1.0, 1.0), n) * rng.uniform(0.2, 0.5, n)
        el[pick] = scn.el_true[pick] + rng.choice((-1.0, 1.0), n) * rng.uniform(0.2, 0.5, n)
    return az, el, is_out
