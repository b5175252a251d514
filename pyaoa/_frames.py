"""Frames: a bearing measured in the UAV's body (or antenna) frame, with the
attitude quaternion of the flight stack, turned into the ENU direction the
estimators take (``directions=``); and the recipe for attitude error as
extra bearing sigma.  The C twins are ``aoa_body_to_enu_*`` and
``aoa_body_azel_to_enu_*`` (``include/aoa3d.h``, ``csrc/frames.template.c``);
``pyaoa.reference.body_to_enu`` computes the same bits in NumPy.

Conventions: ``q = (w, x, y, z)``, Hamilton, scalar first, rotating body FRD
(x forward, y right, z down) into earth NED, as PX4's ``vehicle_attitude.q``
and ArduPilot's ``AP_AHRS::get_quat_body_to_ned()`` give it; ``mount``
rotates the antenna frame into body FRD.  The output is ENU (east, north,
up), of length ``|q|^2 |mount|^2 |dir_body|`` (not normalised: the
estimators take any non-zero length).
"""
from __future__ import annotations

from typing import NamedTuple, Optional, Tuple

import numpy as np

from ._args import (ArrayLike, _as_real_array, broadcast_shapes,
                    check_on_error, is_python_value)
from ._status import raise_on_error


class FrameResult(NamedTuple):
    """ENU directions from :func:`body_to_enu` or :func:`body_azel_to_enu`.

    A named tuple: it unpacks as ``d, status = pyaoa.body_to_enu(q, v)``.

    Parameters
    ----------
    direction : numpy.ndarray
        Shape ``(..., 3)``: (east, north, up), NaN where the case failed.
    status : numpy.ndarray
        Shape ``(...)``, int32: ``pyaoa.OK`` or an ``ERR_*`` code (a NumPy
        scalar for a single case).

    Examples
    --------
    >>> import pyaoa
    >>> r = pyaoa.body_to_enu([1.0, 0, 0, 0], [0, 1.0, 0])
    >>> r.direction.tolist(), int(r.status)
    ([1.0, 0.0, -0.0], 0)
    """
    direction: np.ndarray
    status: np.ndarray


def _dtype(*xs) -> np.dtype:
    """float32 if every NumPy array given is float32 (Python values take
    the arrays' dtype; all Python values: float64)."""
    arrays = [a for x, a in xs if x is not None and not is_python_value(x)]
    if arrays and all(a.dtype == np.float32 for a in arrays):
        return np.dtype(np.float32)
    return np.dtype(np.float64)


def _real(name: str, x, width: Optional[int]) -> np.ndarray:
    a = _as_real_array(name, x)
    if width is not None and (a.ndim == 0 or a.shape[-1] != width):
        raise ValueError(f"{name}: shape {a.shape}, expected (..., {width})")
    return a


def prepare(q: ArrayLike, mount, dir_body=None, az=None, el=None):
    """The inputs as flat C-contiguous arrays of one precision: (dtype,
    batch shape, q (N, 4), mount (N, 4) or (0, 4), then v (N, 3) or az,
    el (N,)).  Shared by the extension's call and the reference."""
    qa = _real("q", q, 4)
    ma = None if mount is None else _real("mount", mount, 4)
    if dir_body is not None:
        va = _real("dir_body", dir_body, 3)
        dt = _dtype((q, qa), (mount, ma), (dir_body, va))
        shapes = [qa.shape[:-1], va.shape[:-1]]
    else:
        aa, ea = _real("az", az, None), _real("el", el, None)
        dt = _dtype((q, qa), (mount, ma), (az, aa), (el, ea))
        shapes = [qa.shape[:-1], aa.shape, ea.shape]
    if ma is not None:
        shapes.append(ma.shape[:-1])
    try:
        batch = broadcast_shapes(*shapes)
    except ValueError:
        raise ValueError("q, mount and the bearing do not broadcast: "
                         f"batch shapes {shapes}") from None
    n = int(np.prod(batch, dtype=np.int64))

    def flat(a, tail):
        with np.errstate(over="ignore"):  # 1e300 in float32: inf, NONFINITE
            b = np.broadcast_to(a.astype(dt, copy=False), batch + tail)
        return np.ascontiguousarray(b.reshape((n,) + tail))

    mf = np.empty((0, 4), dt) if ma is None else flat(ma, (4,))
    if dir_body is not None:
        return dt, batch, flat(qa, (4,)), mf, flat(va, (3,))
    return dt, batch, flat(qa, (4,)), mf, flat(aa, ()), flat(ea, ())


def _finish(out: np.ndarray, st: np.ndarray, batch, on_error: str):
    out = out.reshape(batch + (3,))
    st = st.reshape(batch)
    if on_error == "raise":
        raise_on_error(st)
    return FrameResult(out, st[()] if batch == () else st)


def body_to_enu(q: ArrayLike, dir_body: ArrayLike, *,
                mount: Optional[ArrayLike] = None,
                on_error: str = "raise") -> FrameResult:
    """Turn a direction in the body or antenna frame into ENU.

    The result is the direction the estimators take as ``directions=``:
    ``R(q) R(mount) dir_body`` with NED turned into ENU, by the C core's
    ``aoa_body_to_enu_f32`` / ``_f64`` (no sqrt, no division).

    Parameters
    ----------
    q : array_like
        Shape ``(..., 4)``: the attitude ``(w, x, y, z)`` rotating body FRD
        (x forward, y right, z down) into NED, as PX4's
        ``vehicle_attitude.q`` and ArduPilot's ``get_quat_body_to_ned()``
        give it.  ``|q|^2`` within ``2**-8`` of 1, else ``ERR_ATTITUDE``; a
        quaternion a little off unit length rotates as its normalised self.
    dir_body : array_like
        Shape ``(..., 3)``: the bearing in the antenna frame (any non-zero
        length).
    mount : array_like, optional
        Shape ``(..., 4)``: ``(w, x, y, z)`` rotating the antenna frame into
        body FRD (the antenna's installation); ``None``: the antenna frame
        is the body frame.
    on_error : {"raise", "nan"}
        ``"raise"``: :class:`AOAError` for the first failed case; ``"nan"``:
        NaN directions and per-case statuses.

    Returns
    -------
    FrameResult
        ``direction`` (..., 3): (east, north, up), of length
        ``|q|^2 |mount|^2 |dir_body|``; ``status`` (...).  Leading
        dimensions of q, dir_body and mount broadcast; float32 inputs run
        the float32 core.  Bit-identical to ``pyaoa.reference.body_to_enu``.

    Raises
    ------
    AOAError
        With ``on_error="raise"``, for the first failed case:
        ``ERR_NONFINITE``, ``ERR_ATTITUDE`` or ``ERR_DIRECTION``.

    See Also
    --------
    body_azel_to_enu : The same from antenna-frame angles.
    attitude_sigma : The bearing sigma an attitude error adds.

    Examples
    --------
    >>> import numpy as np, pyaoa
    >>> yaw90 = [np.sqrt(0.5), 0, 0, np.sqrt(0.5)]   # heading east
    >>> d, st = pyaoa.body_to_enu(yaw90, [1.0, 0, 0])  # straight ahead
    >>> np.round(d, 12) + 0.0, int(st)
    (array([1., 0., 0.]), 0)
    """
    on_error = check_on_error(on_error)
    from . import _core
    _, batch, qf, mf, vf = prepare(q, mount, dir_body=dir_body)
    out, st = _core.body_to_enu(qf, mf, vf)
    return _finish(out, st, batch, on_error)


def body_azel_to_enu(q: ArrayLike, az: ArrayLike, el: ArrayLike, *,
                     mount: Optional[ArrayLike] = None,
                     on_error: str = "raise") -> FrameResult:
    """Turn antenna-frame azimuth and elevation into an ENU direction.

    :func:`body_to_enu` of ``dir_body = (cos el cos az, cos el sin az,
    -sin el)`` (the library's own sincos), by ``aoa_body_azel_to_enu_f32``
    / ``_f64``.  Not the estimators' ENU angles (counter-clockwise from
    east): pass the result as ``directions=``.

    Parameters
    ----------
    q : array_like
        Shape ``(..., 4)``: the attitude, as for :func:`body_to_enu`.
    az : array_like
        Shape ``(...)``: azimuth in radians from the forward axis toward
        the right (clockwise seen from above, like a heading);
        ``|az| <= 2 pi``, else ``ERR_RANGE``.
    el : array_like
        Shape ``(...)``: elevation in radians up from the antenna frame's
        x-y plane; ``|el| <= 2 pi``.
    mount : array_like, optional
        Shape ``(..., 4)``: the antenna's mount, as for :func:`body_to_enu`.
    on_error : {"raise", "nan"}
        As for :func:`body_to_enu`.

    Returns
    -------
    FrameResult
        ``direction`` (..., 3) of length ``|q|^2 |mount|^2`` and
        ``status`` (...); bit-identical to
        ``pyaoa.reference.body_azel_to_enu``.

    Raises
    ------
    AOAError
        With ``on_error="raise"``: ``ERR_NONFINITE``, ``ERR_RANGE`` or
        ``ERR_ATTITUDE`` for the first failed case.

    See Also
    --------
    body_to_enu : The same from an antenna-frame vector.

    Examples
    --------
    >>> import pyaoa
    >>> d, st = pyaoa.body_azel_to_enu([1.0, 0, 0, 0], 0.5, 0.0)  # level, north
    >>> bool(d[0] > 0 and d[1] > 0 and d[2] == 0)   # 0.5 rad right of north
    True
    """
    on_error = check_on_error(on_error)
    from . import _core
    _, batch, qf, mf, af, ef = prepare(q, mount, az=az, el=el)
    out, st = _core.body_azel_to_enu(qf, mf, af, ef)
    return _finish(out, st, batch, on_error)


def _quat_matrix(q: np.ndarray) -> np.ndarray:
    """R(q / |q|) (..., 3, 3), body FRD to NED, float64."""
    q = np.asarray(q, np.float64)
    q = q / np.linalg.norm(q, axis=-1, keepdims=True)
    w, x, y, z = np.moveaxis(q, -1, 0)
    return np.stack([
        np.stack([1 - 2 * (y * y + z * z), 2 * (x * y - w * z),
                  2 * (x * z + w * y)], -1),
        np.stack([2 * (x * y + w * z), 1 - 2 * (x * x + z * z),
                  2 * (y * z - w * x)], -1),
        np.stack([2 * (x * z - w * y), 2 * (y * z + w * x),
                  1 - 2 * (x * x + y * y)], -1)], -2)


#: NED to ENU (a proper rotation: cross products carry over)
_NED_TO_ENU = np.array([[0.0, 1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, -1.0]])


def attitude_sigma(q: ArrayLike, direction: ArrayLike,
                   sigma: ArrayLike) -> np.ndarray:
    """Compute the bearing sigma pair an attitude error adds.

    To first order: with ``delta = R(q) (rotation vector)`` in ENU,
    ``S = R diag(sigma^2) R^T``, ``e_az = (-sin az, cos az, 0)`` and
    ``e_el = (-sin el cos az, -sin el sin az, cos el)`` at the bearing's ENU
    azimuth and elevation, ``sigma_az^2 = e_el' S e_el / cos^2 el`` and
    ``sigma_el^2 = e_az' S e_az``.  Combine it with the direction finder's
    own sigma in quadrature, ``np.hypot(df_sigma, attitude_sigma(...))``,
    and pass that as ``uav_sigma=`` to :func:`msd_wls` or :func:`fde`.
    Plain float64 NumPy (no bit contract).

    Parameters
    ----------
    q : array_like
        Shape ``(..., 4)``: the attitude, as for :func:`body_to_enu`
        (normalised here).
    direction : array_like
        Shape ``(..., 3)``: the bearing's ENU direction (the output of
        :func:`body_to_enu`; any length), not within ~1e-6 rad of the
        vertical.
    sigma : array_like
        Shape ``(..., 3)``: one-sigma attitude errors in radians, small
        independent rotations about the body x (roll), y (pitch) and z
        (yaw) axes.

    Returns
    -------
    numpy.ndarray
        Shape ``(..., 2)``, float64: ``(sigma_az, sigma_el)`` in radians,
        of the bearing's ENU azimuth and elevation (the angles of the
        estimators' sigma pairs).

    See Also
    --------
    body_to_enu : The direction this sigma belongs to.

    Examples
    --------
    >>> import numpy as np, pyaoa
    >>> s = pyaoa.attitude_sigma([1.0, 0, 0, 0], [0, 1.0, 0], [0.01, 0.01, 0.02])
    >>> np.round(s, 6) + 0.0      # level, looking north: yaw -> az, pitch -> el
    array([0.02, 0.01])
    """
    r = _NED_TO_ENU @ _quat_matrix(q)
    s2 = np.asarray(sigma, np.float64) ** 2
    cov = (r * s2[..., None, :]) @ np.swapaxes(r, -1, -2)
    d = np.asarray(direction, np.float64)
    d = d / np.linalg.norm(d, axis=-1, keepdims=True)
    h = np.hypot(d[..., 0], d[..., 1])
    ca, sa = d[..., 0] / h, d[..., 1] / h
    ce, se = h, d[..., 2]
    e_az = np.stack([-sa, ca, np.zeros_like(ca)], -1)
    e_el = np.stack([-se * ca, -se * sa, ce], -1)
    var_az = np.einsum("...i,...ij,...j->...", e_el, cov, e_el) / (ce * ce)
    var_el = np.einsum("...i,...ij,...j->...", e_az, cov, e_az)
    return np.stack([np.sqrt(var_az), np.sqrt(var_el)], -1)
