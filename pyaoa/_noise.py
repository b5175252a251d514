"""Per-UAV noise inputs of MSD-WLS and FDE (``sigma``, ``uav_sigma``,
``position_sigma``, as :func:`pyaoa.msd_wls` documents them), normalised
against a prepared batch for the extension and the reference alike.
``uav_sigma`` is its own keyword because a ``(..., 2)`` sigma and a
``(..., M, 2)`` one cannot be told apart when a batch dimension equals M.
Values are the core's to check (AOA_ERR_SIGMA per case).
"""

from __future__ import annotations

from typing import Optional

import numpy as np

from ._args import (ArrayLike, Prepared, as_noise_array, per_case,
                    sigma_pairs, widen_for)


def _uav_pairs(sigma, uav_sigma, m: int) -> Optional[np.ndarray]:
    """The angle sigmas as an array of shape (..., M, 2), or None."""
    if sigma is not None and uav_sigma is not None:
        raise ValueError("give sigma (one pair per case) or uav_sigma "
                         "(one pair per UAV), not both")
    if uav_sigma is not None:
        s = as_noise_array("uav_sigma", uav_sigma)
        if s.ndim < 2 or s.shape[-1] != 2 or s.shape[-2] not in (1, m):
            raise ValueError(f"uav_sigma must have shape (..., M, 2) with "
                             f"M = {m}, got {s.shape}")
        return s
    return None if sigma is None else sigma_pairs(sigma)[..., None, :]


def _position_sigmas(position_sigma, m: int) -> Optional[np.ndarray]:
    if position_sigma is None:
        return None
    s = as_noise_array("position_sigma", position_sigma)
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
    batches = {}
    if sig is not None:
        batches["sigma"] = sig.shape[:-2]
    if ps is not None:
        batches["position_sigma"] = ps.shape[:-1]
    pre = widen_for(pre, "sigma / uav_sigma / position_sigma do not "
                    f"broadcast with the batch {pre.batch_shape}", **batches)
    return (pre, None if sig is None else per_case(pre, sig, (m, 2)),
            None if ps is None else per_case(pre, ps, (m,)))
