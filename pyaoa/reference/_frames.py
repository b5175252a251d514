"""``aoa_body_to_enu_*`` and ``aoa_body_azel_to_enu_*``
(``csrc/frames.template.c``), operation for operation: the attitude (and
mount) quaternion's check, the Hamilton product, the homogeneous rotation,
NED to ENU, the one check on the result, the statuses in their order."""
from __future__ import annotations

from typing import Optional

import numpy as np

from .. import _status as st
from .._args import ArrayLike, check_on_error
from .._frames import FrameResult, _finish, prepare
from ._precision import Prec, check_dtypes, finite, normal_ok, prec_of
from ._sincos import sincos_line


def _quat_ok(p: Prec, q):
    """C quat_ok: | w^2 + ((x^2 + y^2) + z^2) - 1 | <= 2^-8 (False: NaN)."""
    n2 = q[:, 0] * q[:, 0] + ((q[:, 1] * q[:, 1] + q[:, 2] * q[:, 2])
                              + q[:, 3] * q[:, 3])
    return np.abs(n2 - p.ONE) <= p.t(2.0 ** -8)


def _quat_mul(q, m):
    """C quat_mul: p = q (x) m."""
    p0 = ((q[:, 0] * m[:, 0] - q[:, 1] * m[:, 1]) - q[:, 2] * m[:, 2]) - q[:, 3] * m[:, 3]
    p1 = ((q[:, 0] * m[:, 1] + q[:, 1] * m[:, 0]) + q[:, 2] * m[:, 3]) - q[:, 3] * m[:, 2]
    p2 = ((q[:, 0] * m[:, 2] - q[:, 1] * m[:, 3]) + q[:, 2] * m[:, 0]) + q[:, 3] * m[:, 1]
    p3 = ((q[:, 0] * m[:, 3] + q[:, 1] * m[:, 2]) - q[:, 2] * m[:, 1]) + q[:, 3] * m[:, 0]
    return np.stack([p0, p1, p2, p3], 1)


def _all_finite(a):
    return np.all(finite(a), axis=1)


def _rotate(p: Prec, q, m, v0, v1, v2, in_ok, fin, ang_ok):
    """C rotate_to_enu plus frames_error: (out (N, 3), status (N,)).
    in_ok: the caller's own checks (angles in range); fin: its inputs
    finite; ang_ok: its angles in range (all True for a vector)."""
    has_mount = m.shape[0] != 0
    good = in_ok & _quat_ok(p, q)
    if has_mount:
        good &= _quat_ok(p, m)
        pq = _quat_mul(q, m)
    else:
        pq = q
    w, x, y, z = pq[:, 0], pq[:, 1], pq[:, 2], pq[:, 3]
    w2 = w * w
    uu = (x * x + y * y) + z * z
    s = w2 - uu
    uv = (x * v0 + y * v1) + z * v2
    c0 = y * v2 - z * v1
    c1 = z * v0 - x * v2
    c2 = x * v1 - y * v0
    tw = w + w
    tuv = uv + uv
    r0 = (s * v0 + tuv * x) + tw * c0
    r1 = (s * v1 + tuv * y) + tw * c1
    r2 = (s * v2 + tuv * z) + tw * c2
    e = np.stack([r1, r0, -r2], 1)
    n2 = (e[:, 0] * e[:, 0] + e[:, 1] * e[:, 1]) + e[:, 2] * e[:, 2]
    ok = good & normal_ok(p, n2)
    # frames_error, in its order
    fin = fin & _all_finite(q)
    if has_mount:
        fin &= _all_finite(m)
    qok = _quat_ok(p, q)
    if has_mount:
        qok &= _quat_ok(p, m)
    status = np.select(
        [ok, ~fin, ~ang_ok, ~qok],
        [st.OK, st.ERR_NONFINITE, st.ERR_RANGE, st.ERR_ATTITUDE],
        st.ERR_DIRECTION).astype(np.int32)
    out = np.where(ok[:, None], e, p.NAN)
    check_dtypes(p, out)
    return out, status


def body_to_enu_flat(q, m, v):
    """The C calls on prepared (N, 4), (N, 4) or (0, 4), (N, 3) arrays."""
    p = prec_of(q.dtype)
    with np.errstate(all="ignore"):
        ones = np.ones(q.shape[0], bool)
        return _rotate(p, q, m, v[:, 0], v[:, 1], v[:, 2], ones,
                       _all_finite(v), ones)


def _sincos_kernel(p: Prec, x):
    """C sincos_kernel (true signs, no special case for +-0)."""
    sl, cl, neg = sincos_line(p, x)
    return np.where(neg, -sl, sl), np.where(neg, -cl, cl)


def body_azel_to_enu_flat(q, m, az, el):
    """The C calls on prepared (N, 4), (N, 4) or (0, 4), (N,), (N,) arrays."""
    p = prec_of(q.dtype)
    with np.errstate(all="ignore"):
        sa, ca = _sincos_kernel(p, az)
        se, ce = _sincos_kernel(p, el)
        v0 = ce * ca
        v1 = ce * sa
        v2 = -se
        ang = (np.abs(az) <= p.ANGLE_LIMIT) & (np.abs(el) <= p.ANGLE_LIMIT)
        return _rotate(p, q, m, v0, v1, v2, ang, finite(az) & finite(el), ang)


def body_to_enu(q: ArrayLike, dir_body: ArrayLike, *,
                mount: Optional[ArrayLike] = None,
                on_error: str = "raise") -> FrameResult:
    """Turn a body-frame direction into ENU: :func:`pyaoa.body_to_enu` in NumPy.

    The same operations in the same order as ``csrc/frames.template.c``,
    so the same bits, statuses and NaNs as the extension.

    Parameters
    ----------
    q : array_like
        Shape ``(..., 4)``: the attitude ``(w, x, y, z)``, body FRD to NED.
    dir_body : array_like
        Shape ``(..., 3)``: the bearing in the antenna frame.
    mount : array_like, optional
        Shape ``(..., 4)``: antenna frame to body FRD; ``None``: none.
    on_error : {"raise", "nan"}
        As for :func:`pyaoa.body_to_enu`.

    Returns
    -------
    pyaoa.FrameResult
        ``direction`` (..., 3) and ``status`` (...).

    Examples
    --------
    >>> import numpy as np, pyaoa, pyaoa.reference
    >>> q, v = [0.5, 0.5, -0.5, 0.5], [1.0, 2.0, -0.5]
    >>> a, b = pyaoa.body_to_enu(q, v), pyaoa.reference.body_to_enu(q, v)
    >>> a.direction.tobytes() == b.direction.tobytes()
    True
    """
    on_error = check_on_error(on_error)
    _, batch, qf, mf, vf = prepare(q, mount, dir_body=dir_body)
    out, status = body_to_enu_flat(qf, mf, vf)
    return _finish(out, status, batch, on_error)


def body_azel_to_enu(q: ArrayLike, az: ArrayLike, el: ArrayLike, *,
                     mount: Optional[ArrayLike] = None,
                     on_error: str = "raise") -> FrameResult:
    """Turn antenna-frame angles into ENU: :func:`pyaoa.body_azel_to_enu` in NumPy.

    The same operations in the same order as ``csrc/frames.template.c``
    (the project's own sincos), so the same bits as the extension.

    Parameters
    ----------
    q : array_like
        Shape ``(..., 4)``: the attitude ``(w, x, y, z)``, body FRD to NED.
    az : array_like
        Shape ``(...)``: azimuth, radians, from forward toward the right.
    el : array_like
        Shape ``(...)``: elevation, radians, up.
    mount : array_like, optional
        Shape ``(..., 4)``: antenna frame to body FRD; ``None``: none.
    on_error : {"raise", "nan"}
        As for :func:`pyaoa.body_azel_to_enu`.

    Returns
    -------
    pyaoa.FrameResult
        ``direction`` (..., 3) and ``status`` (...).

    Examples
    --------
    >>> import pyaoa.reference
    >>> d, st = pyaoa.reference.body_azel_to_enu([1.0, 0, 0, 0], 7.0, 0.0,
    ...                                          on_error="nan")
    >>> int(st) == pyaoa.ERR_RANGE
    True
    """
    on_error = check_on_error(on_error)
    _, batch, qf, mf, af, ef = prepare(q, mount, az=az, el=el)
    out, status = body_azel_to_enu_flat(qf, mf, af, ef)
    return _finish(out, status, batch, on_error)
