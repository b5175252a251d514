"""The result of :func:`pyaoa.fde` (extension and reference alike), and the
argument checks both share.

FDE is not an entry of the estimator table (:mod:`pyaoa._estimators`): its
``excluded`` output has one value per UAV, not a fixed width, so the
generic golden format and batch loop do not carry it.
"""

from __future__ import annotations

import numpy as np

from ._args import check_count, check_on_error, prepare
from ._noise import prepare_noise
from ._result import _Result, result_class


@result_class
class FDEResult(_Result):
    """Result of :func:`pyaoa.fde` (fault detection and exclusion).

    Attributes
    ----------
    position : ndarray of float32 or float64, shape (..., 3)
        MSD-WLS estimate from the UAVs kept; NaN where status != 0.
    status : ndarray of int32, shape (...)
        Per-case status code (0 = the consistency test passed, after
        ``n_excluded`` exclusions; ``AOA_ERR_UNTRUSTED``: still failing).
    covariance : ndarray, shape (..., 3, 3)
        Covariance of position (given sigmas), symmetric.
    statistic : ndarray, shape (...)
        Sum of squared weighted residuals of the kept UAVs' planes.
    threshold : ndarray, shape (...)
        Chi-square threshold for 2 M' - 3 degrees of freedom at ``pfa``.
    excluded : ndarray of bool, shape (..., M)
        True for every excluded UAV (all False where status != 0).
    n_excluded : ndarray of int32, shape (...)
        Number of excluded UAVs.

    Like every result it unpacks in field order, converts with
    ``_asdict()``, and holds NumPy scalars for a single case.
    """

    position: np.ndarray
    status: np.ndarray
    covariance: np.ndarray
    statistic: np.ndarray
    threshold: np.ndarray
    excluded: np.ndarray
    n_excluded: np.ndarray


def check_fde_args(max_exclusions, pfa, dtype):
    """``max_exclusions`` a non-negative int (its upper limits are the
    core's: AOA_ERR_EXCLUSIONS per case), ``pfa`` a real number (the core
    checks its range: AOA_ERR_PFA), converted to the working dtype."""
    max_excl = check_count(max_exclusions, "max_exclusions")
    if isinstance(pfa, (bool, np.bool_)) or not isinstance(
            pfa, (int, float, np.integer, np.floating)):
        raise TypeError(f"pfa must be a real number, got {pfa!r}")
    with np.errstate(over="ignore", under="ignore"):
        return max_excl, np.dtype(dtype).type(pfa)


def prepare_fde(positions, azimuth, elevation, sigma, uav_sigma,
                position_sigma, max_exclusions, pfa, passes, on_error,
                directions=None):
    """Every argument check of :func:`pyaoa.fde` (extension and reference):
    ``(pre, sig (N, M, 2), psig or None, passes, max_exclusions, pfa)``;
    the bearings as azimuth and elevation or as ``directions``
    (``pre.dirs``), exactly one form."""
    check_on_error(on_error)
    n_pass = check_count(passes, "passes")
    pre = prepare(positions, azimuth, elevation, directions=directions)
    max_excl, pfa_t = check_fde_args(max_exclusions, pfa, pre.dtype)
    pre, sig3, psig = prepare_noise(pre, sigma, uav_sigma, position_sigma)
    if sig3 is None:
        raise ValueError("fde needs sigma or uav_sigma (the test needs "
                         "absolute angle sigmas)")
    return pre, sig3, psig, n_pass, max_excl, pfa_t
