"""Public estimators: thin NumPy front ends over the C core (``pyaoa._core``)."""

from __future__ import annotations

import numpy as np

from typing import Optional

from . import _core, _result
from ._args import (ArrayLike, Prepared, check_count, check_on_error, prepare,
                    prepare_sigma)
from ._estimators import ESTIMATORS
from ._fde_result import FDEResult, prepare_fde
from ._noise import prepare_noise
from ._result import CISResult, MSDResult, WLSResult
from ._status import raise_on_error

__all__ = ["msd_ls", "cis", "msd_wls", "fde"]

_COMMON_PARAMS = """
    positions : array_like, shape (..., M, 3)
        UAV positions {x, y, z}, any length unit, z up.
    azimuth : array_like, shape (..., M)
        Azimuth of each bearing, radians, measured in the horizontal plane
        from +x toward +y; ``|azimuth| <= 2 pi``.  The bearing may point from
        the source to the UAV or from the UAV to the source (``az + pi``,
        ``-el``): both define the same planes.
    elevation : array_like, shape (..., M)
        Elevation of each bearing, radians, positive up; ``|el| <= pi/2``.

    The leading ``...`` dimensions form a batch; they broadcast against each
    other NumPy-style (e.g. one set of positions shared by many sets of
    angles).  The float32 core runs when every input is float32 (float16 is
    promoted to float32), the float64 core otherwise (integers become
    float64); complex or other dtypes raise ``TypeError``."""


# upper triangle xx xy xz yy yz zz -> symmetric 3x3
_SYM = np.array([[0, 1, 2], [1, 3, 4], [2, 4, 5]])


def _plan(name: str):
    """The result class of estimator ``name`` and, per field of its table
    entry, (name, shape, whether it is stored as an upper triangle)."""
    e = ESTIMATORS[name]
    return (getattr(_result, e.result_class),
            tuple((f.name, f.shape, f.shape == (3, 3)) for f in e.fields))


_PLANS = {name: _plan(name) for name in ESTIMATORS}


def _estimate(name: str, p: Prepared, count: int, extra, on_error: str):
    """Run estimator ``name`` of the table on a prepared batch and build its
    result class, every field from the C result records."""
    rec, status = _core.solve(name, p.pos, p.az, p.el, count, extra)
    return _build(name, rec, status, p.batch_shape, on_error)


def _build(name: str, rec, status, b, on_error: str):
    """The result class of estimator ``name`` from its C records."""
    status = status.reshape(b)
    if on_error == "raise":
        raise_on_error(status)
    cls, fields = _PLANS[name]
    out = {"status": status}
    for fname, shape, triangle in fields:
        v = rec[fname]
        v = v[:, _SYM] if triangle else v.copy()
        out[fname] = v.reshape(b + shape)
    return cls(**out)


def msd_ls(positions: ArrayLike, azimuth: ArrayLike, elevation: ArrayLike, *,
           on_error: str = "raise") -> MSDResult:
    """MSD-LS estimate: the point with the least sum of squared distances to
    the 2M bearing planes (closed form, a 3x3 linear solve per case).

    Parameters
    ----------{common}
    on_error : {{"raise", "nan"}}, keyword-only
        ``"raise"`` (default): raise :class:`pyaoa.AOAError` for the first
        failing case.  ``"nan"``: return NaN for failing cases, with their
        status codes in ``result.status``.

    Returns
    -------
    MSDResult
        ``position`` of shape ``batch + (3,)`` and int32 ``status`` of shape
        ``batch``, in the working dtype (float32 or float64).

    Raises
    ------
    AOAError
        With ``on_error="raise"``, if any case fails (too few or too many
        UAVs, non-finite input, angle out of range, ill-conditioned
        geometry, overflow).  The message names the status and the batch
        index of the first failure.  ``AOAError`` is a ``ValueError``.
    ValueError, TypeError
        Malformed shapes or unsupported dtypes.

    Examples
    --------
    >>> import numpy as np, pyaoa
    >>> pos = np.array([[100., 0, 50], [0, 100, 50], [-100, 0, 80]])
    >>> az = np.arctan2(pos[:, 1], pos[:, 0])
    >>> el = np.arctan2(pos[:, 2], np.hypot(pos[:, 0], pos[:, 1]))
    >>> np.allclose(pyaoa.msd_ls(pos, az, el).position, 0, atol=1e-9)
    True
    """
    on_error = check_on_error(on_error)
    return _estimate("msd_ls", prepare(positions, azimuth, elevation), 0,
                     None, on_error)


def cis(positions: ArrayLike, azimuth: ArrayLike, elevation: ArrayLike,
        iterations: int = 3, init: Optional[ArrayLike] = None, *,
        on_error: str = "raise") -> CISResult:
    """CIS estimate: the centre of the sphere "inscribed" in the 2M bearing
    planes, by a fixed number of fixed-point iterations, with the sphere
    radius and two estimates of the angle-noise variance.

    Parameters
    ----------{common}
    iterations : int, default 3
        Number K of fixed-point iterations (no convergence test: the cost
        is fixed).  ``0`` returns the start point, i.e. exactly
        :func:`msd_ls` when ``init`` is None.  Counts above
        :data:`pyaoa.MAX_ITERATIONS` give status ``AOA_ERR_ITERATIONS``.
    init : array_like, shape (..., 3), optional
        Start point of the iteration; broadcast with the batch.  Default:
        the MSD-LS estimate.
    on_error : {{"raise", "nan"}}, keyword-only
        As in :func:`msd_ls`.

    Returns
    -------
    CISResult
        ``position`` (batch + (3,)), ``status`` (int32, batch), ``radius``
        (mean distance of the estimate to the 2M planes), ``sigma2_paper``
        (the paper's noise-variance estimate, rad^2, about M times too
        large) and ``sigma2`` (consistent angle-noise variance estimate,
        rad^2), each of shape ``batch``, in the working dtype.

    Raises
    ------
    AOAError
        With ``on_error="raise"``, if any case fails; names the status and
        the first failing batch index.
    ValueError, TypeError
        Malformed shapes, unsupported dtypes, negative or non-integer
        ``iterations``.

    Examples
    --------
    >>> import numpy as np, pyaoa
    >>> pos = np.array([[100., 0, 50], [0, 100, 50], [-100, 0, 80]])
    >>> az = np.arctan2(pos[:, 1], pos[:, 0])
    >>> el = np.arctan2(pos[:, 2], np.hypot(pos[:, 0], pos[:, 1]))
    >>> r = pyaoa.cis(pos, az, el, iterations=5)
    >>> np.allclose(r.position, 0, atol=1e-9), float(r.radius) < 1e-9
    (True, True)
    """
    on_error = check_on_error(on_error)
    it = check_count(iterations)
    p = prepare(positions, azimuth, elevation, init)
    return _estimate("cis", p, it, p.init, on_error)


def msd_wls(positions: ArrayLike, azimuth: ArrayLike, elevation: ArrayLike,
            passes: int = 1, sigma: Optional[ArrayLike] = None, *,
            uav_sigma: Optional[ArrayLike] = None,
            position_sigma: Optional[ArrayLike] = None,
            on_error: str = "raise") -> WLSResult:
    """MSD-WLS estimate: MSD-LS reweighted by the planes' expected error,
    with the covariance of the position.

    A bearing error moves a plane by about the error times the range (the
    horizontal range for the azimuth plane, the 3-D range for the elevation
    plane); each pass weights the planes by ``1 / (sigma_az^2 h^2)`` and
    ``1 / (sigma_el^2 d^2)`` with ranges from the previous estimate and
    solves the weighted normal equations in closed form.

    Parameters
    ----------{common}
    passes : int, default 1
        Reweighting passes P.  ``0`` returns MSD-LS (bit for bit) with its
        covariance.  Counts above :data:`pyaoa.MAX_PASSES` give status
        ``AOA_ERR_ITERATIONS``.
    sigma : None, float or array_like of shape (..., 2), optional
        ``{{sigma_az, sigma_el}}`` in radians (a scalar means both equal);
        the leading dimensions broadcast with the batch.  ``None``
        (default): unknown and equal, estimated from the residuals.  Sigma
        does not choose the working dtype; it is converted to the dtype of
        the measurements.  Non-positive or non-finite values give status
        ``AOA_ERR_SIGMA``.
    uav_sigma : array_like of shape (..., M, 2), keyword-only, optional
        One ``{{sigma_az, sigma_el}}`` pair per UAV (mixed sensors): each
        UAV's planes are weighted by its own variances and the covariance
        reflects them.  Not together with ``sigma``.
    position_sigma : float or array_like of shape (..., M), keyword-only
        Standard deviation of each UAV's position per axis (length unit,
        >= 0; GPS error): added in quadrature to each plane's error (a
        position error of s moves a plane by about s) and so to the
        covariance.  Needs ``sigma`` or ``uav_sigma`` (else
        ``AOA_ERR_SIGMA``).
    on_error : {{"raise", "nan"}}, keyword-only
        As in :func:`msd_ls`.

    Returns
    -------
    WLSResult
        ``position`` (batch + (3,)), ``status`` (int32, batch),
        ``covariance`` (batch + (3, 3), symmetric, length unit squared) and
        ``sigma2`` (batch): the estimated angle-noise variance (rad^2) when
        ``sigma`` is None, else the normalised residual variance (about 1
        when the given sigmas are right).

    Raises
    ------
    AOAError
        With ``on_error="raise"``, if any case fails (also
        ``AOA_ERR_DEGENERATE``: an estimate on a UAV, and ``AOA_ERR_SIGMA``).
    ValueError, TypeError
        Malformed shapes, unsupported dtypes, negative or non-integer
        ``passes``.
    """
    on_error = check_on_error(on_error)
    npass = check_count(passes, "passes")
    p = prepare(positions, azimuth, elevation)
    if uav_sigma is None and position_sigma is None:
        p, sig = prepare_sigma(p, sigma)
        return _estimate("msd_wls", p, npass, sig, on_error)
    p, sig3, psig = prepare_noise(p, sigma, uav_sigma, position_sigma)
    rec, status = _core.solve_uav("msd_wls", p.pos, p.az, p.el, npass, sig3,
                                  psig)
    return _build("msd_wls", rec, status, p.batch_shape, on_error)


if msd_ls.__doc__:  # None under python -OO
    msd_ls.__doc__ = msd_ls.__doc__.format(common=_COMMON_PARAMS)
    cis.__doc__ = cis.__doc__.format(common=_COMMON_PARAMS)
    msd_wls.__doc__ = msd_wls.__doc__.format(common=_COMMON_PARAMS)


def fde(positions: ArrayLike, azimuth: ArrayLike, elevation: ArrayLike, *,
        sigma: Optional[ArrayLike] = None,
        uav_sigma: Optional[ArrayLike] = None,
        position_sigma: Optional[ArrayLike] = None, max_exclusions: int = 2,
        pfa: float = 1e-3, passes: int = 1,
        on_error: str = "raise") -> FDEResult:
    """Fault detection and exclusion: MSD-WLS with a chi-square test of its
    weighted residuals, excluding faulty UAVs one at a time.

    Fit MSD-WLS to the UAVs kept; if the sum of squared weighted residuals
    exceeds the chi-square quantile (2 M' - 3 degrees of freedom, false-
    alarm probability ``pfa``), exclude the UAV whose removal reduces it
    most (both of its planes) and refit; at most ``max_exclusions`` times.

    Parameters
    ----------{common}
    sigma, uav_sigma, position_sigma : keyword-only
        The noise, as in :func:`msd_wls`; ``sigma`` or ``uav_sigma`` is
        required (the test needs absolute sigmas).
    max_exclusions : int, default 2
        E, at most ``min(M - 2, pyaoa.FDE_MAX_EXCLUSIONS)`` (else status
        ``AOA_ERR_EXCLUSIONS``).
    pfa : float, default 1e-3
        False-alarm probability of each test, in (0, 1) (else
        ``AOA_ERR_PFA``).
    passes : int, default 1
        MSD-WLS reweighting passes per fit, 1 .. :data:`pyaoa.MAX_PASSES`.
    on_error : {{"raise", "nan"}}, keyword-only
        As in :func:`msd_ls`.

    Returns
    -------
    FDEResult
        ``position``, ``status``, ``covariance``, ``statistic``,
        ``threshold``, ``excluded`` (bool per UAV), ``n_excluded``.
    """
    p, sig3, psig, npass, max_excl, pfa_t = prepare_fde(
        positions, azimuth, elevation, sigma, uav_sigma, position_sigma,
        max_exclusions, pfa, passes, on_error)
    rec, status = _core.solve_uav("fde", p.pos, p.az, p.el, npass, sig3,
                                  psig, max_excl, float(pfa_t))
    b = p.batch_shape
    status = status.reshape(b)
    if on_error == "raise":
        raise_on_error(status)
    return FDEResult(
        position=rec["position"].reshape(b + (3,)), status=status,
        covariance=rec["covariance"][:, _SYM].reshape(b + (3, 3)),
        statistic=rec["statistic"].reshape(b),
        threshold=rec["threshold"].reshape(b),
        excluded=rec["excluded"][:, :p.m].astype(bool).reshape(b + (p.m,)),
        n_excluded=rec["n_excluded"].astype(np.int32).reshape(b))


if fde.__doc__:
    fde.__doc__ = fde.__doc__.format(common=_COMMON_PARAMS)
