"""Per-UAV noise inputs of MSD-WLS and FDE, normalised against a prepared
batch (shared by the extension wrapper and the NumPy reference, so both
accept exactly the same inputs).

* ``sigma``: None, a scalar or ``(..., 2)`` = {sigma_az, sigma_el} shared by
  the M UAVs of a case (today's MSD-WLS input);
* ``uav_sigma``: ``(..., M, 2)``, one pair per UAV (a separate keyword: a
  ``(..., 2)`` sigma and a ``(..., M, 2)`` one cannot be told apart when a
  batch dimension equals M);
* ``position_sigma``: a scalar or ``(..., M)``, each UAV's position standard
  deviation per axis (length unit); needs ``sigma`` or ``uav_sigma``.

Leading dimensions broadcast with the batch (and may widen it).  Values
are checked by the core (AOA_ERR_SIGMA per case), not here.
"""

from __future__ import annotations

from typing import Optional

import numpy as np

from ._args import (ArrayLike, Prepared, as_array, broadcast_shapes,
                    check_batch_dims, widen)


def _real(name: str, x) -> np.ndarray:
    a = as_array(name, x)
    if a.dtype.kind not in "iuf" or (
            a.dtype == np.longdouble and np.longdouble != np.float64):
        raise TypeError(f"{name}: unsupported dtype {a.dtype}")
    return a


def _uav_pairs(sigma, uav_sigma, m: int) -> Optional[np.ndarray]:
    """The angle sigmas as an array of shape (..., M, 2), or None."""
    if sigma is not None and uav_sigma is not None:
        raise ValueError("give sigma (one pair per case) or uav_sigma "
                         "(one pair per UAV), not both")
    if uav_sigma is not None:
        s = _real("uav_sigma", uav_sigma)
        if s.ndim < 2 or s.shape[-1] != 2 or s.shape[-2] not in (1, m):
            raise ValueError(f"uav_sigma must have shape (..., M, 2) with "
                             f"M = {m}, got {s.shape}")
        return s
    if sigma is None:
        return None
    s = _real("sigma", sigma)
    if s.ndim == 0:
        s = np.broadcast_to(s, (2,))
    if s.shape[-1] != 2:
        raise ValueError(f"sigma must be a scalar or have shape (..., 2), "
                         f"got {s.shape}")
    return s[..., None, :]


def _position_sigmas(position_sigma, m: int) -> Optional[np.ndarray]:
    if position_sigma is None:
        return None
    s = _real("position_sigma", position_sigma)
    if s.ndim == 0:
        s = np.broadcast_to(s, (m,))
    if s.shape[-1] not in (1, m):
        raise ValueError(f"position_sigma must be a scalar or have shape "
                         f"(..., M) with M = {m}, got {s.shape}")
    return s


def prepare_noise(pre: Prepared, sigma: Optional[ArrayLike] = None,
                  uav_sigma: Optional[ArrayLike] = None,
                  position_sigma: Optional[ArrayLike] = None):
    """``(pre, sig, psig)``: ``sig`` None or contiguous ``(N, M, 2)``,
    ``psig`` None or ``(N, M)``, both of the working dtype; ``pre``
    re-broadcast when they widen the batch."""
    m = pre.m
    sig = _uav_pairs(sigma, uav_sigma, m)
    ps = _position_sigmas(position_sigma, m)
    shapes = [pre.batch_shape]
    if sig is not None:
        check_batch_dims(sigma=sig.shape[:-2])
        shapes.append(sig.shape[:-2])
    if ps is not None:
        check_batch_dims(position_sigma=ps.shape[:-1])
        shapes.append(ps.shape[:-1])
    try:
        batch = broadcast_shapes(*shapes)
    except ValueError:
        raise ValueError(
            "sigma / uav_sigma / position_sigma do not broadcast with the "
            f"batch {pre.batch_shape}") from None
    pre = widen(pre, batch)

    def flat(a, tail):
        with np.errstate(over="ignore"):  # 1e300 -> float32 inf: AOA_ERR_SIGMA
            a = a.astype(pre.dtype, copy=False)
        return np.ascontiguousarray(np.broadcast_to(a, batch + tail)
                                    .reshape((pre.n,) + tail))

    return (pre, None if sig is None else flat(sig, (m, 2)),
            None if ps is None else flat(ps, (m,)))
