"""Argument normalisation shared by the extension wrapper and the NumPy
reference, so that both accept exactly the same inputs.

Rules (the public contract, documented in the README):

* ``positions`` has shape ``(..., M, 3)``; ``azimuth`` and ``elevation``
  ``(..., M)``; an optional ``init`` ``(..., 3)``.  The leading ``...``
  dimensions are a batch and broadcast NumPy-style against each other.
* dtype: if every float input is float32 (or float16) the float32 core runs;
  otherwise float64.  Integers and bools are converted to float64.  Complex,
  object, string and long double inputs raise ``TypeError``.
* Any layout is accepted (non-contiguous, read-only): inputs are copied into
  contiguous arrays of the working dtype, never modified.
"""

from __future__ import annotations

import math
from typing import Optional

import numpy as np


class Prepared:
    """Inputs flattened to a C-contiguous batch of N cases.

    ``pos (N, M, 3)``, ``az``/``el (N, M)``, ``init (N, 3)`` or None,
    ``batch_shape`` (the caller's leading dimensions), ``dtype``.
    (A plain slotted class: a single-case call pays for its construction.)
    """

    __slots__ = ("pos", "az", "el", "init", "batch_shape", "dtype")

    def __init__(self, pos, az, el, init, batch_shape, dtype):
        self.pos = pos
        self.az = az
        self.el = el
        self.init = init
        self.batch_shape = batch_shape
        self.dtype = dtype

    @property
    def n(self) -> int:
        return self.pos.shape[0]

    @property
    def m(self) -> int:
        return self.pos.shape[1]


_NATIVE = (np.dtype(np.float32), np.dtype(np.float64))


def _prepare_fast(pos, az, el):
    """The common case in few operations: three C-contiguous ndarrays of one
    native float dtype and equal batch shapes, which need no conversion,
    broadcasting or copy.  Returns None when the general path is needed
    (which gives the same result, only slower)."""
    if not (type(pos) is np.ndarray and type(az) is np.ndarray
            and type(el) is np.ndarray):
        return None
    dt = pos.dtype
    if dt not in _NATIVE or az.dtype != dt or el.dtype != dt:
        return None
    sh = pos.shape
    if (len(sh) < 2 or sh[-1] != 3 or az.shape != sh[:-1]
            or el.shape != sh[:-1] or not (pos.flags.c_contiguous
                                           and az.flags.c_contiguous
                                           and el.flags.c_contiguous)):
        return None
    batch = sh[:-2]
    n = math.prod(batch)
    m = sh[-2]
    return Prepared(pos.reshape((n, m, 3)), az.reshape((n, m)),
                    el.reshape((n, m)), None, batch, dt)


def _as_real_array(name: str, x) -> np.ndarray:
    a = np.asarray(x)
    k = a.dtype.kind
    if k in "biu":
        return a.astype(np.float64)
    if k != "f" or a.dtype == np.longdouble and np.longdouble != np.float64:
        raise TypeError(
            f"{name}: unsupported dtype {a.dtype}; use float32 or float64 "
            "(integers are converted to float64)"
        )
    if a.dtype == np.float16:
        return a.astype(np.float32)
    return a


def working_dtype(*arrays: np.ndarray) -> np.dtype:
    """float32 if every array is float32, else float64."""
    if all(a.dtype == np.float32 for a in arrays):
        return np.dtype(np.float32)
    return np.dtype(np.float64)


def prepare(positions, azimuth, elevation, init=None) -> Prepared:
    """Validate shapes and dtypes, broadcast the batch, return contiguous
    working arrays.  Raises ``ValueError`` (shapes) or ``TypeError`` (dtypes)."""
    if init is None:
        fast = _prepare_fast(positions, azimuth, elevation)
        if fast is not None:
            return fast
    pos = _as_real_array("positions", positions)
    az = _as_real_array("azimuth", azimuth)
    el = _as_real_array("elevation", elevation)
    ini = None if init is None else _as_real_array("init", init)

    if pos.ndim < 2 or pos.shape[-1] != 3:
        raise ValueError(
            f"positions must have shape (..., M, 3), got {pos.shape}"
        )
    if az.ndim < 1 or el.ndim < 1:
        raise ValueError("azimuth and elevation must have shape (..., M)")
    m = pos.shape[-2]
    if az.shape[-1] != m or el.shape[-1] != m:
        raise ValueError(
            f"mismatched UAV count: positions has M={m}, azimuth "
            f"{az.shape[-1]}, elevation {el.shape[-1]}"
        )
    if ini is not None and (ini.ndim < 1 or ini.shape[-1] != 3):
        raise ValueError(f"init must have shape (..., 3), got {ini.shape}")

    shapes = [pos.shape[:-2], az.shape[:-1], el.shape[:-1]]
    if ini is not None:
        shapes.append(ini.shape[:-1])
    try:
        # equal shapes (the common case) need no broadcasting: skipping it
        # is most of a single-case call's overhead
        batch = (shapes[0] if all(sh == shapes[0] for sh in shapes)
                 else np.broadcast_shapes(*shapes))
    except ValueError:
        raise ValueError(
            "batch dimensions do not broadcast: positions "
            f"{pos.shape}, azimuth {az.shape}, elevation {el.shape}"
            + ("" if ini is None else f", init {ini.shape}")
        ) from None

    dt = working_dtype(*([pos, az, el] + ([] if ini is None else [ini])))
    n = math.prod(batch)

    def flat(a, tail):
        a = a.astype(dt, copy=False)
        if a.shape != batch + tail:
            a = np.broadcast_to(a, batch + tail)
        return np.ascontiguousarray(a.reshape((n,) + tail))

    return Prepared(
        pos=flat(pos, (m, 3)),
        az=flat(az, (m,)),
        el=flat(el, (m,)),
        init=None if ini is None else flat(ini, (3,)),
        batch_shape=tuple(batch),
        dtype=dt,
    )


def check_count(value, name: str = "iterations") -> int:
    """A CIS iteration count or an MSD-WLS pass count must be a
    non-negative int; the upper limit is the core's check (so that an
    out-of-range count gives AOA_ERR_ITERATIONS per case)."""
    if isinstance(value, (bool, np.bool_)) or not isinstance(
        value, (int, np.integer)
    ):
        raise TypeError(f"{name} must be an int, got {value!r}")
    n = int(value)
    if n < 0:
        raise ValueError(f"{name} must be >= 0, got {n}")
    return n


def check_on_error(on_error: str) -> str:
    if on_error not in ("raise", "nan"):
        raise ValueError(f"on_error must be 'raise' or 'nan', got {on_error!r}")
    return on_error


def prepare_sigma(pre: Prepared, sigma):
    """Normalise MSD-WLS's optional ``sigma`` against a prepared batch.

    ``sigma`` is None, a scalar (both sigmas equal) or an array of shape
    ``(..., 2)`` = (sigma_az, sigma_el) in radians that broadcasts with the
    batch (it may add batch dimensions).  Returns ``(pre, sig)`` with ``sig``
    None or a contiguous ``(N, 2)`` array of the working dtype; ``pre`` is
    re-broadcast when sigma widened the batch.  The values are checked by the
    core (AOA_ERR_SIGMA per case), not here.
    """
    if sigma is None:
        return pre, None
    s = np.asarray(sigma)
    if s.dtype.kind not in "iuf" or (
        s.dtype == np.longdouble and np.longdouble != np.float64
    ):
        raise TypeError(f"sigma: unsupported dtype {s.dtype}")
    if s.ndim == 0:
        s = np.broadcast_to(s, (2,))
    if s.shape[-1] != 2:
        raise ValueError(f"sigma must be a scalar or have shape (..., 2), "
                         f"got {s.shape}")
    try:
        batch = np.broadcast_shapes(pre.batch_shape, s.shape[:-1])
    except ValueError:
        raise ValueError(
            f"sigma {s.shape} does not broadcast with the batch "
            f"{pre.batch_shape}") from None
    if batch != pre.batch_shape:  # sigma adds batch dimensions
        pre = prepare(
            np.broadcast_to(pre.pos.reshape(pre.batch_shape + (pre.m, 3)),
                            batch + (pre.m, 3)),
            np.broadcast_to(pre.az.reshape(pre.batch_shape + (pre.m,)),
                            batch + (pre.m,)),
            np.broadcast_to(pre.el.reshape(pre.batch_shape + (pre.m,)),
                            batch + (pre.m,)),
        )
    sig = np.ascontiguousarray(
        np.broadcast_to(s.astype(pre.dtype, copy=False), batch + (2,))
        .reshape(pre.n, 2))
    return pre, sig
