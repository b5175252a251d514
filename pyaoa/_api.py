"""Public estimators: thin NumPy front ends over the C core (``pyaoa._core``)."""

from __future__ import annotations

import numpy as np

from typing import Optional

from . import _core, _result
from ._args import (ArrayLike, Prepared, check_count, check_on_error, prepare,
                    prepare_sigma)
from ._estimators import ESTIMATORS
from ._result import CISResult, MSDResult, WLSResult
from ._status import raise_on_error

__all__ = ["msd_ls", "cis", "msd_wls"]

_COMMON_PARAMS = """
    positions : array_like, shape (..., M, 3)
        UAV positions {x, y, z}, any length unit, z up.
    azimuth : array_like, shape (..., M)
        Azimuth of each bearing, radians, measured in the horizontal plane
        from +x toward +y; ``|azimuth| <= 2 pi``.  The bearing may point from
        the source to the UAV or from the UAV to the source (``az + pi``,
        ``-el``): both define the same planes.
    elevation : array_like, shape (..., M)
        Elevation of each bearing, radians, positive up; ``|el| <= 2 pi``
        (past the pole is the same bearing as ``(az + pi, pi - el)``).
    directions : array_like, shape (..., M, 3), keyword-only
        Instead of azimuth and elevation: each bearing as a direction vector
        ``{x, y, z}`` of any non-zero length (normalised inside, either
        sense), e.g. from an interferometer; no trigonometry is done.  Give
        exactly one of the two forms (else ``TypeError``).  A zero vector,
        or one whose squared length under- or overflows, gives
        ``AOA_ERR_DIRECTION``.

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
    """Run estimator ``name`` of the table (its ``_dir`` twin when the
    bearings came as directions) on a prepared batch and build its result
    class, every field from the C result records."""
    if p.dirs is None:
        rec, status = _core.solve(name, p.pos, p.az, p.el, count, extra)
    else:  # the twin reads the (N, 3M) directions in place of the angles
        d = p.dirs.reshape(p.n, 3 * p.m)
        rec, status = _core.solve(name + "_dir", p.pos, d, d, count, extra)
    b = p.batch_shape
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


def msd_ls(positions: ArrayLike, azimuth: Optional[ArrayLike] = None,
           elevation: Optional[ArrayLike] = None, *,
           directions: Optional[ArrayLike] = None,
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
    return _estimate("msd_ls", prepare(positions, azimuth, elevation,
                                       directions=directions),
                     0, None, on_error)


def cis(positions: ArrayLike, azimuth: Optional[ArrayLike] = None,
        elevation: Optional[ArrayLike] = None, iterations: int = 3,
        init: Optional[ArrayLike] = None, *,
        directions: Optional[ArrayLike] = None,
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
    p = prepare(positions, azimuth, elevation, init, directions=directions)
    return _estimate("cis", p, it, p.init, on_error)


def msd_wls(positions: ArrayLike, azimuth: Optional[ArrayLike] = None,
            elevation: Optional[ArrayLike] = None, passes: int = 1,
            sigma: Optional[ArrayLike] = None, *,
            directions: Optional[ArrayLike] = None,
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
    p, sig = prepare_sigma(prepare(positions, azimuth, elevation,
                                   directions=directions), sigma)
    return _estimate("msd_wls", p, npass, sig, on_error)


if msd_ls.__doc__:  # None under python -OO
    msd_ls.__doc__ = msd_ls.__doc__.format(common=_COMMON_PARAMS)
    cis.__doc__ = cis.__doc__.format(common=_COMMON_PARAMS)
    msd_wls.__doc__ = msd_wls.__doc__.format(common=_COMMON_PARAMS)
