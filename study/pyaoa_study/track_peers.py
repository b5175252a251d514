"""Peers of :func:`pyaoa.track` on the same bearings, model and start
(issue 24 item 4).

* :func:`stonesoup_track`: Stone Soup's extended or unscented Kalman filter
  (its predictor and updater) with ``CartesianToElevationBearing`` at each
  bearing's sensor position and ``CombinedLinearGaussianTransitionModel``
  of three ``ConstantVelocity(q)``, started from a given state and
  covariance at a given time.  Stone Soup (PyPI ``stonesoup``, the study's
  ``peers`` extra) is optional: :func:`have_stonesoup` says whether it is
  importable, and this module imports it only when asked to run it.
* :func:`window_kf`: the baseline a user would write today, an MSD-WLS fix
  (:func:`pyaoa.msd_wls` with its covariance) of every window of bearings
  fed as a position measurement to a linear Kalman filter with the same
  nearly-constant-velocity model (NumPy, float64).
* :func:`bootstrap_start`: the state, covariance and time that
  :func:`pyaoa.track` has after its bootstrap, the start given to the
  peers.

Conventions.  Ours: state ``(x, y, z, vx, vy, vz)``; azimuth
``atan2(dy, dx)`` and elevation ``atan2(dz, hypot(dx, dy))`` of emitter
minus UAV.  Stone Soup: state ``(x, vx, y, vy, z, vz)`` (:data:`SS_OF_OURS`
permutes), measurement ``(elevation, bearing)`` with bearing
``atan2(dy, dx)`` wrapped to ``[-pi, pi)`` and elevation
``asin(dz / r)`` (the same angle as ours for ``r > 0``) wrapped to
``[-pi/2, pi/2]``; its ``translation_offset`` is the sensor position.  Its
timestamps are ``datetime`` objects: times are carried at a microsecond's
resolution.  Stone Soup's filters have no innovation gate.
"""

from __future__ import annotations

import datetime as _dt
import importlib.util
from typing import Optional, Tuple

import numpy as np

__all__ = ["have_stonesoup", "SS_OF_OURS", "OURS_OF_SS", "to_ss_state",
           "from_ss_state", "wrap_angle", "ncv_q", "ncv_f", "stonesoup_models",
           "stonesoup_track", "window_kf", "bootstrap_start", "EPOCH"]

#: Stone Soup's state index of each of ours: ours[i] = ss[SS_OF_OURS[i]]
SS_OF_OURS = np.array([0, 2, 4, 1, 3, 5])
#: our state index of each of Stone Soup's: ss[j] = ours[OURS_OF_SS[j]]
OURS_OF_SS = np.argsort(SS_OF_OURS)

#: the datetime of our time 0 in Stone Soup
EPOCH = _dt.datetime(2000, 1, 1)


def have_stonesoup() -> bool:
    """Whether Stone Soup is importable (without importing it)."""
    return importlib.util.find_spec("stonesoup") is not None


def to_ss_state(x: np.ndarray, p: Optional[np.ndarray] = None):
    """Our state ``(..., 6)`` (and covariance ``(..., 6, 6)``) in Stone
    Soup's order."""
    xs = np.asarray(x)[..., OURS_OF_SS]
    if p is None:
        return xs
    p = np.asarray(p)
    return xs, p[..., OURS_OF_SS, :][..., :, OURS_OF_SS]


def from_ss_state(x: np.ndarray, p: Optional[np.ndarray] = None):
    """Stone Soup's state (and covariance) in our order."""
    xo = np.asarray(x)[..., SS_OF_OURS]
    if p is None:
        return xo
    p = np.asarray(p)
    return xo, p[..., SS_OF_OURS, :][..., :, SS_OF_OURS]


def wrap_angle(a):
    """``a`` wrapped to ``[-pi, pi)`` (Stone Soup's ``Bearing`` range)."""
    return (np.asarray(a, np.float64) + np.pi) % (2 * np.pi) - np.pi


def ncv_q(dt: float, q: float) -> np.ndarray:
    """Our process noise over ``dt``, 6x6 in our order: per axis
    ``q [[dt^3/3, dt^2/2], [dt^2/2, dt]]``."""
    blk = q * np.array([[dt**3 / 3, dt**2 / 2], [dt**2 / 2, dt]])
    out = np.zeros((6, 6))
    for a in range(3):
        out[np.ix_([a, a + 3], [a, a + 3])] = blk
    return out


def ncv_f(dt: float) -> np.ndarray:
    """Our transition matrix over ``dt`` (6x6, our order)."""
    f = np.eye(6)
    f[0, 3] = f[1, 4] = f[2, 5] = dt
    return f


def _when(t: float) -> _dt.datetime:
    return EPOCH + _dt.timedelta(seconds=float(t))


def stonesoup_models(q: float):
    """``CombinedLinearGaussianTransitionModel`` of three
    ``ConstantVelocity(q)``."""
    from stonesoup.models.transition.linear import (
        CombinedLinearGaussianTransitionModel, ConstantVelocity)
    return CombinedLinearGaussianTransitionModel(
        [ConstantVelocity(q), ConstantVelocity(q), ConstantVelocity(q)])


def _ss_filter(kind: str, q: float):
    from stonesoup.predictor.kalman import (ExtendedKalmanPredictor,
                                            UnscentedKalmanPredictor)
    from stonesoup.updater.kalman import (ExtendedKalmanUpdater,
                                          UnscentedKalmanUpdater)
    trans = stonesoup_models(q)
    if kind == "ekf":
        return ExtendedKalmanPredictor(trans), ExtendedKalmanUpdater(None)
    if kind == "ukf":
        return UnscentedKalmanPredictor(trans), UnscentedKalmanUpdater(None)
    raise ValueError(f"kind must be 'ekf' or 'ukf', got {kind!r}")


def stonesoup_track(kind: str, times, sensors, az, el, sigma, x0, p0,
                    t0: float, q: float, *, out_time=None
                    ) -> Tuple[np.ndarray, np.ndarray]:
    """Stone Soup's EKF (``kind="ekf"``) or UKF (``"ukf"``) over bearings.

    Parameters
    ----------
    times : (K,) seconds, non-decreasing, every one >= ``t0``
    sensors : (K, 3) each bearing's sensor (UAV) position, ENU metres
    az, el : (K,) our azimuth and elevation of each bearing, radians
    sigma : float or (2,) ``{sigma_az, sigma_el}``, radians
    x0, p0 : (6,), (6, 6) the start state and covariance, our order
    t0 : the start's time
    q : white-acceleration spectral density (m^2/s^3)
    out_time : optional list; if given, the wall time of each bearing's
        model construction, predict and update is appended to it

    Returns
    -------
    states (K, 6), covariances (K, 6, 6): after each bearing, our order.
    """
    import time as _time

    from stonesoup.models.measurement.nonlinear import \
        CartesianToElevationBearing
    from stonesoup.types.detection import Detection
    from stonesoup.types.hypothesis import SingleHypothesis
    from stonesoup.types.state import GaussianState

    times = np.asarray(times, np.float64)
    sensors = np.asarray(sensors, np.float64)
    k = times.shape[0]
    s = np.broadcast_to(np.asarray(sigma, np.float64), (2,))
    r = np.diag([s[1] ** 2, s[0] ** 2])          # (elevation, bearing)
    xs, ps = to_ss_state(np.asarray(x0, np.float64),
                         np.asarray(p0, np.float64))
    predictor, updater = _ss_filter(kind, q)
    track = GaussianState(xs.reshape(6, 1), ps, timestamp=_when(t0))
    states = np.empty((k, 6))
    covs = np.empty((k, 6, 6))
    bearing = wrap_angle(az)
    for i in range(k):
        c0 = _time.perf_counter()
        model = CartesianToElevationBearing(
            ndim_state=6, mapping=(0, 2, 4), noise_covar=r,
            translation_offset=sensors[i].reshape(3, 1))
        when = _when(times[i])
        det = Detection(np.array([[el[i]], [bearing[i]]]), timestamp=when,
                        measurement_model=model)
        pred = predictor.predict(track, timestamp=when)
        track = updater.update(SingleHypothesis(pred, det))
        if out_time is not None:
            out_time.append(_time.perf_counter() - c0)
        v = np.asarray(track.state_vector, np.float64).ravel()
        states[i], covs[i] = from_ss_state(v, np.asarray(track.covar,
                                                         np.float64))
    return states, covs


def bootstrap_start(res, start: int):
    """``(state (..., 6), covariance (..., 6, 6), time (...))`` of
    :func:`pyaoa.track`'s result ``res`` after its bootstrap: the track
    at bearing ``start - 1`` (the first ``start`` bearings' MSD-WLS fix
    with its covariance, the velocity prior, the last one's time)."""
    j = start - 1
    return (res.state[..., j, :], res.covariance[..., j, :, :],
            res.time[..., j])


def _kf_update(x, p, z, r):
    """Linear update with a position measurement ``z (3,)``, ``r (3, 3)``
    (Joseph form)."""
    s = p[:3, :3] + r
    kg = np.linalg.solve(s, p[:3, :]).T           # P H^T S^-1 (S symmetric)
    x = x + kg @ (z - x[:3])
    ikh = np.eye(6)
    ikh[:, :3] -= kg
    p = ikh @ p @ ikh.T + kg @ r @ kg.T
    return x, 0.5 * (p + p.T)


def window_kf(times, sensors, az, el, sigma, q: float, vel_sigma: float, *,
              window: float = 1.0, passes: int = 2, t_first=None):
    """The baseline: an MSD-WLS fix per window fed to a linear KF.

    The bearings are cut into windows ``[t_first + n window, t_first +
    (n+1) window)`` (``t_first`` default: the first bearing's time); each
    window's bearings, taken as one snapshot, give an MSD-WLS fix
    (``passes`` passes, ``sigma``) and its covariance, a position
    measurement at the mean time of the window's bearings.  The first fix
    starts the filter (velocity 0 with sigma ``vel_sigma`` per axis); each
    next one is a linear update after an NCV prediction with ``q``.  The
    estimate at each bearing is the filter's state predicted to that
    bearing's time from the windows that ended at or before it (causal;
    NaN until the first window ends).

    Returns
    -------
    states (K, 6), covariances (K, 6, 6), in our order.
    """
    import pyaoa

    times = np.asarray(times, np.float64)
    sensors = np.asarray(sensors, np.float64)
    az = np.asarray(az, np.float64)
    el = np.asarray(el, np.float64)
    k = times.shape[0]
    t_first = times[0] if t_first is None else float(t_first)
    win = np.floor((times - t_first) / window).astype(np.int64)
    states = np.full((k, 6), np.nan)
    covs = np.full((k, 6, 6), np.nan)
    x = p = None
    t_x = None
    n_win = int(win.max()) + 1 if k else 0
    bounds = np.searchsorted(win, np.arange(n_win + 1))   # bounds[n_win] = k
    for n in range(n_win):
        a, b = bounds[n], bounds[n + 1]
        # the bearings of the next window get this window's estimate
        nxt, upto = b, (bounds[n + 2] if n + 2 <= n_win else k)
        if b - a >= 3:
            fix = pyaoa.msd_wls(sensors[a:b], az[a:b], el[a:b], passes=passes,
                                sigma=sigma, on_error="nan")
            if int(fix.status) == 0:
                z = np.asarray(fix.position, np.float64)
                rz = np.asarray(fix.covariance, np.float64)
                tz = float(np.mean(times[a:b]))
                if x is None:
                    x = np.concatenate([z, np.zeros(3)])
                    p = np.zeros((6, 6))
                    p[:3, :3] = rz
                    p[3:, 3:] = np.eye(3) * vel_sigma**2
                    t_x = tz
                else:
                    h = tz - t_x
                    f = ncv_f(h)
                    x, p = f @ x, f @ p @ f.T + ncv_q(h, q)
                    x, p = _kf_update(x, p, z, rz)
                    t_x = tz
        if x is None:
            continue
        for i in range(nxt, upto):
            h = times[i] - t_x
            f = ncv_f(h)
            states[i] = f @ x
            covs[i] = f @ p @ f.T + ncv_q(h, q)
    return states, covs
