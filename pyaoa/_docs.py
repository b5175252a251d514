"""The numpydoc text that the estimators' docstrings share, written once.

:func:`docfiller` formats it into the docstrings of :mod:`pyaoa` and of
:mod:`pyaoa.reference` (which may not import the extension, so this module
imports none of it); each function's Returns section comes from its
result layout (:func:`pyaoa._result.returns_doc`)."""

from __future__ import annotations

from typing import Dict

from ._result import LAYOUTS, returns_doc

# Each description the estimators share, written once: numpydoc text that
# @docfiller formats into their docstrings (the pattern of SciPy's
# ndimage docfiller); each one's Returns comes from the result layout.
_DOCS: Dict[str, str] = {}
_DOCS["common"] = """
    positions : array_like, shape (..., M, 3)
        UAV positions {x, y, z}, any length unit, z up.
    azimuth : array_like, shape (..., M)
        Azimuth of each bearing, radians, measured in the horizontal plane
        from +x toward +y; ``|azimuth| <= 2 pi``.  The bearing may point from
        the source to the UAV or from the UAV to the source (``az + pi``,
        ``-el``): both define the same planes.
    elevation : array_like, shape (..., M)
        Elevation of each bearing, radians, positive up; ``|el| <= 2 pi``
        (past the pole is the same bearing as ``(az + pi, pi - el)``)."""

_DOCS["directions"] = """directions : array_like, shape (..., M, 3), keyword-only
        Instead of azimuth and elevation: each bearing as a direction vector
        ``{x, y, z}`` of any non-zero length (normalised inside, either
        sense), e.g. from an interferometer; no trigonometry is done.  Give
        exactly one of the two forms (else ``TypeError``).  A zero vector,
        or one whose squared length under- or overflows, gives
        ``AOA_ERR_DIRECTION``."""

# the first paragraph of every estimator's Notes
_DOCS["batch_notes"] = """
    The leading ``...`` dimensions form a batch; they broadcast against each
    other NumPy-style (e.g. one set of positions shared by many sets of
    angles).  The float32 core runs when every input is float32 (float16 is
    promoted to float32), the float64 core otherwise (integers become
    float64); complex or other dtypes raise ``TypeError``."""

_DOCS["references"] = """
    References
    ----------
    .. [1] B. Shi, Y. Li, G. Wu, S. Yan and F. Shu,
       "Low-Complexity Three-Dimensional AOA-Cross Geometric Center
       Localization Methods via Multi-UAV Network", *Drones* 7(5), 318,
       2023, doi:10.3390/drones7050318."""

_DOCS["raises"] = """Raises
    ------
    AOAError
        With ``on_error="raise"``, if any case fails (a status other than
        ``AOA_OK``; :class:`pyaoa.Status` lists them).  The message names
        the status and the batch index of the first failure.  ``AOAError``
        is a ``ValueError``.
    ValueError, TypeError
        Malformed shapes, unsupported dtypes, a negative or non-integer
        count."""

# the Examples' scene: three UAVs, an emitter at the origin, its exact
# bearings (from the source to each UAV)
_DOCS["scene"] = """
    >>> import numpy as np, pyaoa
    >>> pos = np.array([[100., 0, 50], [0, 100, 50], [-100, 0, 80]])  # (M, 3), m
    >>> src = np.zeros(3)
    >>> d = pos - src
    >>> az = np.arctan2(d[:, 1], d[:, 0])
    >>> el = np.arctan2(d[:, 2], np.hypot(d[:, 0], d[:, 1]))"""

_DOCS["options"] = """on_error : {"raise", "nan"}, keyword-only
        ``"raise"`` (default): raise :class:`pyaoa.AOAError` for the first
        failing case.  ``"nan"``: return NaN for failing cases, with their
        status codes in ``result.status``.
    workers : int, default 1, keyword-only
        Threads for a large batch (like SciPy's ``workers``): ``-1`` means
        every CPU this process may use.  The batch is cut into contiguous
        chunks run with the GIL released; the results, statuses and errors
        are bit for bit those of ``workers=1``.  Small batches (less than
        ~2 ms of work per thread) use fewer threads, down to one."""

# msd_wls's noise: a known, per-UAV or position sigma
_DOCS["wls_noise"] = """sigma : None, float or array_like of shape (..., 2), optional
        Known angle-noise standard deviation, radians (not a variance):
        ``{sigma_az, sigma_el}``, or a scalar for both; the leading
        dimensions broadcast with the batch.  ``None``
        (default): unknown and equal, estimated from the residuals.  Sigma
        does not choose the working dtype; it is converted to the dtype of
        the measurements.  Non-positive values, and values whose square
        is not a normal finite number of that dtype (float32: outside
        2**-63 .. 1.8e19; float64: outside 2**-511 .. 1.3e154), give
        status ``AOA_ERR_SIGMA``; a sigma so large that sigma**2 times a
        squared range overflows gives ``AOA_ERR_OVERFLOW``."""

_DOCS["uav_noise"] = """uav_sigma : array_like of shape (..., M, 2), keyword-only, optional
        One ``{sigma_az, sigma_el}`` pair per UAV (mixed sensors): each
        UAV's planes are weighted by its own variances and the covariance
        reflects them.  Not together with ``sigma``.
    position_sigma : float or array_like of shape (..., M), keyword-only
        Standard deviation of each UAV's position per axis (length unit,
        0 or with a normal finite square like ``sigma``; GPS error): added
        in quadrature to each plane's error (a
        position error of s moves a plane by about s) and so to the
        covariance.  Needs ``sigma`` or ``uav_sigma`` (else
        ``AOA_ERR_SIGMA``)."""


# pyaoa.reference: no workers, and the Examples show the bits are the core's
_DOCS["ref_options"] = """on_error : {"raise", "nan"}, keyword-only
        As in :mod:`pyaoa`: ``"raise"`` (default) raises
        :class:`pyaoa.AOAError` for the first failing case, ``"nan"``
        returns NaN and the status codes."""

# the Examples' scene of pyaoa.reference's estimators: noisy bearings
_DOCS["ref_scene"] = """
    >>> import numpy as np, pyaoa, pyaoa.reference
    >>> pos = np.array([[100., 0, 50], [0, 100, 50], [-100, 0, 80]])
    >>> az = np.arctan2(pos[:, 1], pos[:, 0])       # source at the origin
    >>> el = np.arctan2(pos[:, 2], np.hypot(pos[:, 0], pos[:, 1]))
    >>> az = az + np.array([0.01, -0.02, 0.015])   # noisy bearings"""

_DOCS["ref_notes"] = """Notes
    -----
    The same arguments as its :mod:`pyaoa` namesake less ``workers``, and
    the same result, bit for bit: every operation of the C core's
    templates in the same order and association, in NumPy, importing
    nothing from the extension.  It is the independent half of the
    bit-exactness tests, and documentation of the arithmetic; it is much
    slower than the core."""


# pyaoa.track and pyaoa.reference.track
_DOCS["track_params"] = """    times : array_like, shape (..., K)
        Each bearing's time (seconds, say), non-decreasing along K.  They
        take the measurements' dtype: with float32 bearings, float32
        times (24 bits: count them from a recent epoch, not from 1970).
    positions : array_like, shape (..., K, 3)
        The position of the UAV that took each bearing, at its time.
    azimuth, elevation : array_like, shape (..., K)
        The bearings, radians (the convention of :func:`pyaoa.msd_ls`).
    directions : array_like, shape (..., K, 3), keyword-only
        Instead of azimuth and elevation: direction vectors.
    sigma : float or array_like of shape (..., 2)
        ``{sigma_az, sigma_el}`` of every bearing of a track, radians.
    position_sigma : float or array_like of shape (..., K)
        The UAV position's sigma per axis (0: exact), used by the
        updates; the bootstrap fix of the first ``start`` bearings
        (``aoa_track_start_wls``: MSD-WLS with ``sigma`` alone) takes
        their positions as exact.  With UAV position errors, start from
        ``init`` (e.g. :func:`pyaoa.msd_wls` with ``position_sigma``).
    q : float
        White-acceleration spectral density (length^2 / time^3); 0 for a
        static emitter.
    vel_sigma : float
        Prior sigma of each velocity component at the start.
    max_dt : float
        Longest accepted time between the track and a bearing
        (``AOA_ERR_GAP`` beyond).
    pfa : float, default 0
        The innovation gate's false-alarm probability (threshold
        ``-2 ln pfa`` on the chi-square-2 NIS); 0: no gate.
    start : int, default 4
        Without ``init``: the first ``start`` bearings are gathered into
        one MSD-WLS fix (``passes`` passes, with ``sigma``) that starts
        the track at the time of the last of them.
    init : tuple of (position, covariance, time), optional
        ``position (..., 3)``, ``covariance (..., 3, 3)``, ``time (...)``:
        start every track from this fix instead; every bearing is then an
        update.
    passes : int, default 2
        MSD-WLS reweighting passes of the bootstrap fix.
    on_error : {"raise", "nan"}
        ``"raise"``: an ``AOAError`` for the first bearing whose status is
        neither ``AOA_OK`` nor ``AOA_ERR_GATED`` (a gated outlier is the
        filter working, never an error).  ``"nan"``: the statuses only."""


def docfiller(f):
    """``f`` with :data:`_DOCS` and its Returns section formatted into its
    docstring (None under ``python -OO``)."""
    if f.__doc__:
        returns = returns_doc(f.__name__) if f.__name__ in LAYOUTS else ""
        f.__doc__ = f.__doc__.format_map({**_DOCS, "returns": returns})
    return f
