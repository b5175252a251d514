"""The tracker's public front ends over the C core: :func:`track` (a batch
of independent tracks) and :class:`Tracker` (one track, one bearing at a
time)."""

from __future__ import annotations

from typing import Any, Optional, Tuple

import numpy as np

from . import _core
from . import _status as st
from ._args import (ArrayLike, _as_real_array, check_count, check_on_error,
                    real_scalar_as, sigma_pairs, sigmas_as, to_float)
from ._docs import docfiller
from ._status import AOAError
from ._track import (TRI3_COLS, TRI3_ROWS, TrackResult, finish_track,
                     prepare_track, unpack_cov)

__all__ = ["track", "Tracker", "TrackResult"]


@docfiller
def track(times: ArrayLike, positions: ArrayLike,
          azimuth: Optional[ArrayLike] = None,
          elevation: Optional[ArrayLike] = None, *,
          directions: Optional[ArrayLike] = None, sigma: ArrayLike,
          position_sigma: ArrayLike = 0.0, q: float, vel_sigma: float,
          max_dt: float, pfa: float = 0.0, start: int = 4,
          init: Optional[Tuple[ArrayLike, ArrayLike, ArrayLike]] = None,
          passes: int = 2, on_error: str = "raise") -> TrackResult:
    """Track moving emitters from time-stamped single bearings.

    A Kalman filter per track (the C core's ``aoa_track_*``), bit for bit
    as :func:`pyaoa.reference.track`.

    Parameters
    ----------
{track_params}

    Returns
    -------
    TrackResult
        ``state (..., K, 6)``, ``covariance (..., K, 6, 6)``,
        ``status (..., K)``, ``nis (..., K)``, ``time (..., K)``: the
        track after each bearing.  A track whose start fails carries the
        start's status on every bearing.

    Examples
    --------
    >>> import numpy as np, pyaoa
    >>> t = np.arange(40) * 0.1                       # 10 Hz, 4 s
    >>> ang = np.arange(40) % 4 * np.pi / 2 + 0.1 * t  # 4 UAVs in turn
    >>> uav = np.stack([800 * np.cos(ang), 800 * np.sin(ang),
    ...                 100 + 0 * t], axis=-1)
    >>> src = np.stack([10 * t, 5 * t, 0 * t], axis=-1)   # 11 m/s
    >>> d = src - uav
    >>> az = np.arctan2(d[:, 1], d[:, 0])
    >>> el = np.arctan2(d[:, 2], np.hypot(d[:, 0], d[:, 1]))
    >>> r = pyaoa.track(t, uav, az, el, sigma=0.01, q=1.0, vel_sigma=20,
    ...                 max_dt=2.0, pfa=1e-3)
    >>> bool((r.status == 0).all()), r.state.shape, r.covariance.shape
    (True, (40, 6), (40, 6, 6))
    """
    ti = prepare_track(times, positions, azimuth, elevation,
                       directions=directions, sigma=sigma,
                       position_sigma=position_sigma, q=q,
                       vel_sigma=vel_sigma, max_dt=max_dt, pfa=pfa,
                       start=start, init=init, passes=passes,
                       on_error=on_error)
    pre = ti.pre
    dt = pre.dtype
    e2 = np.empty((0, 0), dt)
    e3 = np.empty((0, 0, 0), dt)
    use_dirs = pre.dirs is not None
    if ti.init is not None:
        ipos, icov, it = ti.init
    else:
        ipos, icov, it = e2, e2, np.empty(0, dt)
    x, c, s, nis, t = _core.track_run(
        pre.pos, ti.times, ti.sig, ti.psig,
        e2 if use_dirs else pre.az, e2 if use_dirs else pre.el,
        pre.dirs if use_dirs else e3, ti.cfg, ti.start, ipos, icov, it,
        ti.passes, use_dirs, ti.init is not None)
    return finish_track(ti, x, c, s, nis, t)


class Tracker:
    """One emitter's track, fed one bearing at a time.

    The C core's ``aoa_track_*`` on a struct this object owns.  Picklable;
    NumPy in, NumPy out.

    Parameters
    ----------
    q : float
        White-acceleration spectral density, as in :func:`pyaoa.track`.
    vel_sigma : float
        Prior sigma of each velocity component at the start.
    max_dt : float
        Longest accepted time between the track and a bearing.
    pfa : float, default 0
        The innovation gate's false-alarm probability; 0: no gate.
    dtype : float32 or float64, default float64
        The core's precision (every input is converted to it).

    Notes
    -----
    Start it with :meth:`start` (bearings gathered into an MSD-WLS fix)
    or :meth:`init` (a fix and its covariance), then :meth:`update` with
    each bearing.  A call that fails raises :class:`pyaoa.AOAError` (with
    ``on_error="raise"``, the default) and leaves the track unchanged;
    :meth:`update` returns ``pyaoa.ERR_GATED`` for a gated outlier.

    Examples
    --------
    >>> import numpy as np, pyaoa
    >>> trk = pyaoa.Tracker(q=0.5, vel_sigma=10, max_dt=5.0, pfa=1e-3)
    >>> uavs = np.array([[500., 0, 100], [0, 500, 100], [-500, 0, 120]])
    >>> d = -uavs                                   # emitter at the origin
    >>> az = np.arctan2(d[:, 1], d[:, 0])
    >>> el = np.arctan2(d[:, 2], np.hypot(d[:, 0], d[:, 1]))
    >>> trk.start(0.0, uavs, az, el, sigma=0.01)
    >>> int(trk.update(0.1, uavs[0], az[0], el[0], sigma=0.01))
    0
    >>> bool(np.abs(trk.state[:3]).max() < 1e-6)
    True
    """

    def __init__(self, *, q, vel_sigma, max_dt, pfa=0.0,
                 dtype: Any = np.float64) -> None:
        dt = np.dtype(dtype)
        if dt not in (np.dtype(np.float32), np.dtype(np.float64)):
            raise TypeError(f"dtype must be float32 or float64, got {dt}")
        self.dtype = dt
        self.cfg = tuple(real_scalar_as(dt, v, name) for v, name in
                         ((q, "q"), (vel_sigma, "vel_sigma"), (pfa, "pfa"),
                          (max_dt, "max_dt")))
        self._buf = np.zeros(_core.track_struct_size(dt == np.float64),
                             np.uint8)
        self.last_nis = dt.type(np.nan)

    # -- helpers
    def _arr(self, name: str, x, shape) -> np.ndarray:
        a = _as_real_array(name, x)
        if a.shape != shape:
            raise ValueError(f"{name} must have shape {shape}, got {a.shape}")
        with np.errstate(over="ignore", under="ignore"):
            return np.ascontiguousarray(a, self.dtype)

    def _scalars(self, *vals) -> np.ndarray:
        with np.errstate(over="ignore", under="ignore"):
            return np.array([to_float(v) if isinstance(v, int) else v
                             for v in vals], self.dtype)

    def _sigma(self, sigma) -> np.ndarray:
        s = sigma_pairs(sigma)
        if s.shape != (2,):
            raise ValueError(f"sigma must be a scalar or a pair, got {s.shape}")
        return np.ascontiguousarray(sigmas_as(self.dtype, s))

    @staticmethod
    def _check(code: int, on_error: str, allow=(st.OK,)) -> st.Status:
        if code not in allow and on_error == "raise":
            raise AOAError(code)
        return st.Status(code)

    # -- the calls
    def init(self, position, covariance, time, *,
             on_error: str = "raise") -> st.Status:
        """Start from a fix ``position (3,)``, its ``covariance (3, 3)``
        and its ``time`` (``aoa_track_init_*``)."""
        check_on_error(on_error)
        pos = self._arr("position", position, (3,))
        cov = self._arr("covariance", covariance, (3, 3))
        cov6 = np.ascontiguousarray(cov[TRI3_ROWS, TRI3_COLS])
        return self._check(_core.tracker_init(
            self._buf, self.cfg, pos, cov6, self._scalars(time)), on_error)

    def start(self, time, positions, azimuth=None, elevation=None, *,
              directions=None, sigma, passes: int = 2,
              on_error: str = "raise") -> Optional[st.Status]:
        """Start from the MSD-WLS fix of M bearings taken as one snapshot
        (``aoa_reset``, ``aoa_add`` each, ``aoa_track_start_wls_*``) at
        ``time`` (the last one's).  Returns None on success with
        ``on_error="raise"``, else the status."""
        check_on_error(on_error)
        n_pass = check_count(passes, "passes")
        pos = _as_real_array("positions", positions)
        if pos.ndim != 2 or pos.shape[1] != 3:
            raise ValueError(f"positions must have shape (M, 3), got {pos.shape}")
        m = pos.shape[0]
        pos = self._arr("positions", pos, (m, 3))
        e1, e2 = np.empty(0, self.dtype), np.empty((0, 0), self.dtype)
        if directions is not None:
            if azimuth is not None or elevation is not None:
                raise TypeError("give the bearings either as azimuth and "
                                "elevation or as directions=, not both")
            dirs = self._arr("directions", directions, (m, 3))
            args = (e1, e1, dirs, True)
        else:
            if azimuth is None or elevation is None:
                raise TypeError("give the bearings as azimuth and elevation, "
                                "or as directions=")
            args = (self._arr("azimuth", azimuth, (m,)),
                    self._arr("elevation", elevation, (m,)), e2, False)
        code = _core.tracker_start(self._buf, self.cfg, pos, *args,
                                   self._sigma(sigma), self._scalars(time),
                                   min(n_pass, 2**32 - 1))
        s = self._check(code, on_error)
        return None if (on_error == "raise" and s == st.OK) else s

    def predict(self, time, *, on_error: str = "raise") -> st.Status:
        """Predict to ``time`` (``aoa_track_predict_*``)."""
        check_on_error(on_error)
        return self._check(_core.tracker_predict(self._buf,
                                                 self._scalars(time)),
                           on_error)

    def update(self, time, position, azimuth=None, elevation=None, *,
               direction=None, sigma, position_sigma=0.0,
               on_error: str = "raise") -> st.Status:
        """One bearing taken at ``time`` from a UAV at ``position (3,)``
        (``aoa_track_update_*`` / ``_dir_``).  Returns ``OK`` or
        ``ERR_GATED`` (an outlier, not used; the track unchanged); any
        other status raises with ``on_error="raise"``.  The NIS is in
        ``last_nis`` attribute."""
        check_on_error(on_error)
        pos = self._arr("position", position, (3,))
        if direction is not None:
            if azimuth is not None or elevation is not None:
                raise TypeError("give the bearing either as azimuth and "
                                "elevation or as direction=, not both")
            b, use_dir = self._arr("direction", direction, (3,)), True
        else:
            if azimuth is None or elevation is None:
                raise TypeError("give the bearing as azimuth and elevation, "
                                "or as direction=")
            b, use_dir = self._scalars(azimuth, elevation), False
        ps = sigmas_as(self.dtype, np.asarray(position_sigma, np.float64)
                       .reshape(1))
        tps = np.array([self._scalars(time)[0], ps[0]], self.dtype)
        code, nis = _core.tracker_update(self._buf, pos, b, use_dir,
                                         self._sigma(sigma), tps)
        self.last_nis = self.dtype.type(nis)
        return self._check(code, on_error, (st.OK, st.ERR_GATED))

    # -- the track
    @property
    def started(self) -> bool:
        """A start succeeded (the struct's magic is set)."""
        return bool(_core.tracker_read(self._buf, self.dtype == np.float64)[0])

    def _read(self, k: int):
        r = _core.tracker_read(self._buf, self.dtype == np.float64)
        if not r[0]:
            nan = self.dtype.type(np.nan)
            return (nan, np.full(6, nan, self.dtype),
                    np.full(21, nan, self.dtype))[k - 1]
        return r[k]

    @property
    def time(self) -> Any:
        """The track's time (NaN before a start)."""
        return self._read(1)

    @property
    def state(self) -> np.ndarray:
        """Position and velocity, (6,) (NaN before a start)."""
        return self._read(2)

    @property
    def covariance(self) -> np.ndarray:
        """Their covariance, (6, 6)."""
        return unpack_cov(self._read(3))

    def __repr__(self) -> str:
        return (f"Tracker(dtype={self.dtype.name}, started={self.started}, "
                f"time={self.time}, state={self.state})")
