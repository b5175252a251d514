"""The tracker's argument checks and result, shared by the extension's
:func:`pyaoa.track` and the reference's (pure Python: no extension)."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, NamedTuple, Optional, Tuple

import numpy as np

from . import _status as st
from ._args import (Prepared, _as_real_array, as_int, as_noise_array,
                    check_count, check_on_error, per_case, prepare,
                    real_scalar_as, sigma_pairs, widen_for)

__all__ = ["TrackResult", "prepare_track", "finish_track"]

# (r, c) of the packed upper triangle, row by row (aoa_track_*.cov)
TRI_ROWS, TRI_COLS = np.triu_indices(6)


@dataclass(frozen=True, eq=False)
class TrackResult:
    """Result of :func:`pyaoa.track`: the track after each bearing.

    Parameters
    ----------
    state : ndarray, shape (..., K, 6)
        Position x y z and velocity x y z after bearing k (a rejected
        bearing leaves the track as it was; NaN before the track starts).
    covariance : ndarray, shape (..., K, 6, 6)
        Its covariance (symmetric; NaN before the start).
    status : ndarray of int32, shape (..., K)
        Each bearing's status: ``AOA_OK``, ``AOA_ERR_GATED`` (an outlier,
        not used), ... (:class:`pyaoa.Status`).  The bearings of the
        bootstrap all carry the start's status.
    nis : ndarray, shape (..., K)
        Normalised innovation squared of each update (chi-square, 2
        degrees of freedom, for a consistent filter); NaN where none was
        formed (the bootstrap, errors other than ``AOA_ERR_GATED``).
    time : ndarray, shape (..., K)
        The track's time after bearing k.

    Attributes
    ----------
    ok : ndarray of bool, shape (..., K)
        The bearings used (``status == 0``).

    Examples
    --------
    >>> import numpy as np, pyaoa
    >>> t = np.arange(8) * 0.5
    >>> uav = np.array([[400., 0, 90], [0, 400, 90], [-400, 0, 90], [0, -400, 90]] * 2)
    >>> d = -uav                                      # a static emitter at the origin
    >>> az, el = np.arctan2(d[:, 1], d[:, 0]), np.arctan2(d[:, 2], np.hypot(d[:, 0], d[:, 1]))
    >>> r = pyaoa.track(t, uav, az, el, sigma=0.01, q=0.0, vel_sigma=1.0, max_dt=1.0)
    >>> r.state.shape, r.covariance.shape, bool(r.ok.all())
    ((8, 6), (8, 6, 6), True)
    """

    state: np.ndarray
    covariance: np.ndarray
    status: np.ndarray
    nis: np.ndarray
    time: np.ndarray

    @property
    def ok(self) -> Any:
        """The bearings used (``status == 0``)."""
        return self.status == 0

    def __eq__(self, other: object) -> bool:
        if type(other) is not TrackResult:
            return NotImplemented
        return all(a.dtype == b.dtype and a.shape == b.shape
                   and np.array_equal(a, b, equal_nan=a.dtype.kind == "f")
                   for a, b in zip(self._arrays(), other._arrays()))

    __hash__ = None  # type: ignore[assignment]

    def _arrays(self):
        return (self.state, self.covariance, self.status, self.nis,
                self.time)


class TrackInputs(NamedTuple):
    """Checked inputs of a batch of N tracks of K bearings each."""

    pre: Prepared               # pos (N, K, 3), az/el (N, K) or dirs
    times: np.ndarray           # (N, K)
    sig: np.ndarray             # (N, 2)
    psig: np.ndarray            # (N, K)
    cfg: Tuple[Any, Any, Any, Any]  # q, vel_sigma, pfa, max_dt (T scalars)
    start: int                  # bootstrap bearings (0 with init)
    init: Optional[Tuple[np.ndarray, np.ndarray, np.ndarray]]
    passes: int
    on_error: str


def _batch_part(name: str, a: np.ndarray, tail: int) -> Tuple[int, ...]:
    if a.ndim < tail:
        raise ValueError(f"{name} has too few dimensions: {a.shape}")
    return a.shape[:a.ndim - tail]


def prepare_track(times, positions, azimuth=None, elevation=None, *,
                  directions=None, sigma, position_sigma=0.0, q, vel_sigma,
                  max_dt, pfa=0.0, start: int = 4, init=None,
                  passes: int = 2, on_error: str = "raise") -> TrackInputs:
    """Every argument check of :func:`pyaoa.track`."""
    check_on_error(on_error)
    n_pass = check_count(passes, "passes")
    pre = prepare(positions, azimuth, elevation, directions=directions)
    k = pre.m
    tm = _as_real_array("times", times)
    if tm.ndim < 1 or tm.shape[-1] != k:
        raise ValueError(f"times must have shape (..., K) with K = {k} "
                         f"(the bearings), got {tm.shape}")
    s = sigma_pairs(sigma)
    ps = as_noise_array("position_sigma", position_sigma)
    if ps.ndim == 0:
        ps = np.broadcast_to(ps, (k,))
    if ps.shape[-1] not in (1, k):
        raise ValueError(f"position_sigma must be a scalar or have shape "
                         f"(..., K) with K = {k}, got {ps.shape}")
    batches = {"times": tm.shape[:-1], "sigma": s.shape[:-1],
               "position_sigma": ps.shape[:-1]}
    ini = None
    if init is not None:
        if not (isinstance(init, tuple) and len(init) == 3):
            raise TypeError("init must be a tuple (position (..., 3), "
                            "covariance (..., 3, 3), time (...))")
        ip = _as_real_array("init position", init[0])
        ic = _as_real_array("init covariance", init[1])
        it = _as_real_array("init time", init[2])
        if ip.ndim < 1 or ip.shape[-1] != 3:
            raise ValueError(f"init position must have shape (..., 3), "
                             f"got {ip.shape}")
        if ic.ndim < 2 or ic.shape[-2:] != (3, 3):
            raise ValueError(f"init covariance must have shape (..., 3, 3), "
                             f"got {ic.shape}")
        batches.update(init_position=ip.shape[:-1],
                       init_covariance=ic.shape[:-2], init_time=it.shape)
        ini = (ip, ic, it)
    pre = widen_for(pre, "times / sigma / position_sigma / init do not "
                    f"broadcast with the batch {pre.batch_shape}", **batches)
    n, dt, b = pre.n, pre.dtype, pre.batch_shape

    def flat(a, tail):
        with np.errstate(over="ignore", under="ignore"):
            a = a.astype(dt, copy=False)
        return np.require(np.broadcast_to(a, b + tail).reshape((n,) + tail),
                          requirements="CA")

    times_f = flat(tm, (k,))
    sig = per_case(pre, s, (2,))
    psig = per_case(pre, ps, (k,))
    cfg = tuple(real_scalar_as(dt, v, name) for v, name in
                ((q, "q"), (vel_sigma, "vel_sigma"), (pfa, "pfa"),
                 (max_dt, "max_dt")))
    n_start = 0
    init_f = None
    if ini is not None:
        ip, ic, it = ini
        cov6 = ic[..., TRI3_ROWS, TRI3_COLS]
        init_f = (flat(ip, (3,)), flat(cov6, (6,)), flat(it, ()))
    else:
        n_start = as_int(start, "start")
        if not 2 <= n_start <= k:
            raise ValueError(f"start must be in [2, K] (K = {k} bearings), "
                             f"got {n_start}")
    return TrackInputs(pre, times_f, sig, psig, cfg, n_start, init_f,
                       n_pass, on_error)


TRI3_ROWS, TRI3_COLS = np.triu_indices(3)  # xx xy xz yy yz zz


def unpack_cov(c21: np.ndarray) -> np.ndarray:
    """(..., 21) packed upper triangles -> (..., 6, 6) symmetric."""
    out = np.empty(c21.shape[:-1] + (6, 6), c21.dtype)
    out[..., TRI_ROWS, TRI_COLS] = c21
    out[..., TRI_COLS, TRI_ROWS] = c21
    return out


def finish_track(ti: TrackInputs, x, c21, status, nis, t) -> TrackResult:
    """The result in the caller's batch shape; with ``on_error="raise"``
    the first bearing whose status is neither OK nor GATED raises."""
    b = ti.pre.batch_shape
    k = ti.pre.m
    status = status.astype(np.int32)
    if ti.on_error == "raise":
        st.raise_on_error(np.where(status == st.ERR_GATED, 0,
                                   status).reshape(b + (k,)))
    return TrackResult(state=x.reshape(b + (k, 6)),
                       covariance=unpack_cov(c21).reshape(b + (k, 6, 6)),
                       status=status.reshape(b + (k,)),
                       nis=nis.reshape(b + (k,)), time=t.reshape(b + (k,)))
