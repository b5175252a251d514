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
    """ENU direction(s) from :func:`body_to_enu` / :func:`body_azel_to_enu`.

    ``direction`` has shape ``(..., 3)`` (east, north, up; NaN where the
    case failed), ``status`` shape ``(...)`` (int32, ``pyaoa.OK`` or an
    ``ERR_*`` code).  Unpacks: ``d, status = pyaoa.body_to_enu(q, v)``.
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
    """A direction measured in the body (or antenna) frame, as the ENU
    direction the estimators take (``directions=``).

    Parameters
    ----------
    q : array_like, shape (..., 4)
        Attitude ``(w, x, y, z)``, rotating body FRD (x forward, y right,
        z down) into NED: PX4 ``vehicle_attitude.q``, ArduPilot
        ``get_quat_body_to_ned()``, as they come.  ``|q|^2`` within
        ``2**-8`` of 1, else ``ERR_ATTITUDE``; a quaternion a little off
        unit length rotates as its normalised self.
    dir_body : array_like, shape (..., 3)
        The bearing in the antenna frame (any non-zero length).
    mount : array_like, shape (..., 4), optional
        ``(w, x, y, z)`` rotating the antenna frame into body FRD (the
        antenna's installation); ``None``: the antenna frame is the body.
    on_error : {"raise", "nan"}, keyword-only
        ``"raise"``: :class:`AOAError` for the first failed case;
        ``"nan"``: NaN directions and per-case statuses.

    Returns
    -------
    FrameResult
        ``direction`` (..., 3): (east, north, up), of length
        ``|q|^2 |mount|^2 |dir_body|``; ``status`` (...).  Leading
        dimensions of q, dir_body and mount broadcast; float32 inputs run
        the float32 core.  Bit-identical to
        ``pyaoa.reference.body_to_enu``.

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
    """:func:`body_to_enu` with the bearing as angles in the antenna frame:
    azimuth ``az`` from the forward axis toward the right (clockwise seen
    from above, like a heading), elevation ``el`` up from the frame's x-y
    plane, so ``dir_body = (cos el cos az, cos el sin az, -sin el)`` (the
    library's own sincos).  Radians, ``|az|, |el| <= 2 pi`` (else
    ``ERR_RANGE``).  Not the estimators' ENU angles (counter-clockwise from
    east): pass the result as ``directions=``.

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
    """The bearing sigma pair an attitude error adds, to first order.

    Parameters
    ----------
    q : array_like, shape (..., 4)
        The attitude (as for :func:`body_to_enu`; normalised here).
    direction : array_like, shape (..., 3)
        The bearing's ENU direction (:func:`body_to_enu`'s output; any
        length), not within ~1e-6 rad of the vertical.
    sigma : array_like, shape (..., 3)
        One-sigma attitude errors in radians, as small independent
        rotations about the body x (roll), y (pitch) and z (yaw) axes.

    Returns
    -------
    ndarray, shape (..., 2), float64
        ``(sigma_az, sigma_el)`` in radians, of the bearing's ENU azimuth
        and elevation (the angles the estimators' sigma pairs are in).
        With ``delta = R(q) (rotation vector)`` in ENU, ``S = R diag(sigma^2)
        R^T``, ``e_az = (-sin az, cos az, 0)``, ``e_el = (-sin el cos az,
        -sin el sin az, cos el)``: ``sigma_az^2 = e_el' S e_el / cos^2 el``,
        ``sigma_el^2 = e_az' S e_az``.  Combine with the direction finder's
        own sigma in quadrature, ``np.hypot(df_sigma, attitude_sigma(...))``,
        and pass that as ``uav_sigma=`` to :func:`msd_wls` / :func:`fde`.
        Plain float64 NumPy (no bit contract).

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
