"""Bearings given as direction vectors (``csrc/bearing_dir.template.c``,
``csrc/dir.template.c``): every UAV's direction and planes from a vector,
no trigonometry, and the reference twins of ``aoa_msd_ls_dir_*``,
``aoa_cis_dir_*``, ``aoa_msd_wls_dir_*``, ``aoa_msd_wls_uav_dir_*`` and
``aoa_fde_dir_*``.

The vector is normalised, u = v / |v|; d = u is the direction the
MSD-LS sums use, and the planes follow from it: cos el = h = |(u_x, u_y)|,
sin el = u_z, cos az = u_x / h, sin az = u_y / h (azimuth 0 when h^2 is
below the smallest normal number).  Every expression is in the C order."""

from __future__ import annotations

from typing import Any, Optional, Tuple

import numpy as np

from .. import _status as st
from .._args import ArrayLike
from .._result import CISResult, FDEResult, MSDResult, WLSResult
from ._fde import fde
from ._msd import cis, msd_ls
from ._planes import Planes, columns, store_planes, uav_status
from ._precision import Prec, check_dtypes, finite, normal_ok
from ._wls import msd_wls


def _dir_angles(p: Prec, d0, d1, d2):
    """C dir_angles: (sa, ca, se, ce) of the planes from the unit d."""
    h2 = d0 * d0 + d1 * d1
    vertical = ~normal_ok(p, h2)
    h = np.sqrt(h2)
    hq = np.where(vertical, p.ONE, h)
    ca = np.where(vertical, p.ONE, d0 / hq)
    sa = np.where(vertical, p.ZERO, d1 / hq)
    return sa, ca, d2, h


def make_planes_dir(p: Prec, pos, dirs) -> Tuple[Planes, np.ndarray]:
    """make_bearing_dir, dir_angles and store_planes for every UAV of every
    case; returns (Planes, status) with status the first failing UAV's code
    per case (0 if none).  ``pos``, ``dirs``: (N, M, 3)."""
    px, py, pz = columns(pos)
    v0, v1, v2 = columns(dirs)
    nonfinite = ~(finite(px) & finite(py) & finite(pz) & finite(v0)
                  & finite(v1) & finite(v2))
    n2 = (v0 * v0 + v1 * v1) + v2 * v2
    n = np.sqrt(n2)
    d = (v0 / n, v1 / n, v2 / n)
    check_dtypes(p, n2, *d)
    s = store_planes(p, px, py, pz, d, *_dir_angles(p, *d))
    return s, uav_status(s, nonfinite, ~normal_ok(p, n2), st.ERR_DIRECTION)


def msd_ls_dir(positions: ArrayLike, directions: ArrayLike, *,
               on_error: str = "raise") -> MSDResult:
    """``aoa_msd_ls_dir_*``: :func:`msd_ls` with ``directions=``."""
    return msd_ls(positions, directions=directions, on_error=on_error)


def cis_dir(positions: ArrayLike, directions: ArrayLike,
            iterations: int = 3, init: Optional[ArrayLike] = None, *,
            on_error: str = "raise") -> CISResult:
    """``aoa_cis_dir_*``: :func:`cis` with ``directions=``."""
    return cis(positions, iterations=iterations, init=init,
               directions=directions, on_error=on_error)


def msd_wls_dir(positions: ArrayLike, directions: ArrayLike,
                passes: int = 1, sigma: Optional[ArrayLike] = None, *,
                on_error: str = "raise") -> WLSResult:
    """``aoa_msd_wls_dir_*``: :func:`msd_wls` with ``directions=``."""
    return msd_wls(positions, passes=passes, sigma=sigma,
                   directions=directions, on_error=on_error)


def msd_wls_uav_dir(positions: ArrayLike, directions: ArrayLike,
                    passes: int = 1, *, uav_sigma: Optional[ArrayLike] = None,
                    position_sigma: Optional[ArrayLike] = None,
                    on_error: str = "raise") -> WLSResult:
    """``aoa_msd_wls_uav_dir_*``: :func:`msd_wls` with ``directions=`` and
    per-UAV sigmas."""
    return msd_wls(positions, passes=passes, uav_sigma=uav_sigma,
                   position_sigma=position_sigma, directions=directions,
                   on_error=on_error)


def fde_dir(positions: ArrayLike, directions: ArrayLike, **kwargs: Any
            ) -> FDEResult:
    """``aoa_fde_dir_*``: :func:`fde` with ``directions=`` (the other
    keywords as :func:`fde`)."""
    return fde(positions, directions=directions, **kwargs)
