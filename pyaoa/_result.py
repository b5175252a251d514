"""Result objects returned by the estimators (extension and reference alike)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class MSDResult:
    """Result of :func:`pyaoa.msd_ls`.

    Attributes
    ----------
    position : ndarray, shape (..., 3)
        Estimated source position; NaN where ``status != 0``.
    status : ndarray of int32, shape (...)
        Per-case status code (0 = success; see :mod:`pyaoa.status`).
    """

    position: np.ndarray
    status: np.ndarray

    @property
    def ok(self) -> np.ndarray:
        """Boolean mask of the cases that succeeded."""
        return self.status == 0


@dataclass(frozen=True)
class CISResult:
    """Result of :func:`pyaoa.cis`.

    Attributes
    ----------
    position : ndarray, shape (..., 3)
        CIS estimate after the requested iterations; NaN on error.
    status : ndarray of int32, shape (...)
    radius : ndarray, shape (...)
        Mean distance of the estimate to the 2M bearing planes (the paper's r).
    sigma2_paper : ndarray, shape (...)
        The paper's noise-variance estimate (eq. ``sigma2`` as printed), rad^2.
        Inconsistent: roughly M times too large; kept for comparison.
    sigma2 : ndarray, shape (...)
        Consistent estimate of the angle-noise variance, rad^2 (equal azimuth
        and elevation noise assumed), from the MSD-LS residuals.
    """

    position: np.ndarray
    status: np.ndarray
    radius: np.ndarray
    sigma2_paper: np.ndarray
    sigma2: np.ndarray

    @property
    def ok(self) -> np.ndarray:
        """Boolean mask of the cases that succeeded."""
        return self.status == 0


@dataclass(frozen=True)
class WLSResult:
    """Result of :func:`pyaoa.msd_wls`.

    Attributes
    ----------
    position : ndarray, shape (..., 3)
        MSD-WLS estimate after the requested reweighting passes; NaN on error.
    status : ndarray of int32, shape (...)
    covariance : ndarray, shape (..., 3, 3)
        Estimated covariance of ``position`` (length unit squared), symmetric;
        usable as the measurement covariance of a Kalman filter update.
    sigma2 : ndarray, shape (...)
        With ``sigma=None``: estimated angle-noise variance, rad^2.  With given
        sigmas: the normalised residual variance (about 1 when they are right).
    """

    position: np.ndarray
    status: np.ndarray
    covariance: np.ndarray
    sigma2: np.ndarray

    @property
    def ok(self) -> np.ndarray:
        """Boolean mask of the cases that succeeded."""
        return self.status == 0
