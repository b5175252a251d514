"""Public estimators: thin NumPy front ends over the C core (``pyaoa._core``)."""

from __future__ import annotations

from typing import Optional

import numpy as np
from numpy.typing import DTypeLike

from . import _core
from ._args import (ArrayLike, check_count, check_on_error, check_workers,
                    prepare, prepare_fde, prepare_noise, prepare_sigma)
from ._status import AOAError, raise_on_error
from ._docs import _DOCS, docfiller as _docfiller
from ._result import CISResult, FDEResult, MSDResult, WLSResult, in_batch

__all__ = ["msd_ls", "cis", "msd_wls", "fde"]


def _plain(positions, azimuth, elevation, directions):
    return prepare(positions, azimuth, elevation,
                   directions=directions), None


def _run(name: str, positions, azimuth, elevation, directions, count: int,
         on_error: str, workers: int, prepare_extra=None):
    """Estimator ``name`` of the table: its result class, or the AOAError
    of the first failed case with ``on_error="raise"``.

    Without an extra input, first on the caller's own arrays (a single
    case costs ~2 us less): ``_core.estimate`` checks ``on_error`` and
    ``workers``, and returns None when the arrays need converting or
    broadcasting.  Else on the batch that ``prepare_extra(positions,
    azimuth, elevation, directions)`` prepares, with the extra array it
    returns.  Bearings given as directions run the ``_dir`` twin, which
    takes them as both az and el."""
    if prepare_extra is None:
        r = None  # both bearing forms given: prepare raises the TypeError
        if directions is None:
            r = _core.estimate(name, positions, azimuth, elevation, count,
                               None, workers, None, on_error)
        elif azimuth is None and elevation is None:
            r = _core.estimate(name + "_dir", positions, directions,
                               directions, count, None, workers, None,
                               on_error)
        if r is not None:
            return r
    workers = check_workers(workers)  # before the inputs, as on the fast path
    p, extra = (prepare_extra or _plain)(positions, azimuth, elevation,
                                         directions)
    if p.dirs is not None:
        name, az, el = name + "_dir", p.dirs, p.dirs
    else:
        az, el = p.az, p.el
    return _core.estimate(name, p.pos, az, el, count, extra, workers,
                          p.batch_shape, on_error)


@_docfiller
def msd_ls(positions: ArrayLike, azimuth: Optional[ArrayLike] = None,
           elevation: Optional[ArrayLike] = None, *,
           directions: Optional[ArrayLike] = None,
           on_error: str = "raise", workers: int = 1) -> MSDResult:
    """MSD-LS estimate: the least-squares point of the 2M bearing planes.

    The point with the least sum of squared distances to the planes, in
    closed form: a 3x3 linear solve per case.

    Parameters
    ----------{common}
    {directions}
    {options}

    {returns}

    {raises}

    See Also
    --------
    msd_wls : Reweighted MSD-LS with a position covariance (recommended).
    cis : The paper's iterated "inscribed sphere" estimate.
    pyaoa.reference.msd_ls : The bit-identical NumPy reference.

    Notes
    -----{batch_notes}
{references}

    Examples
    --------{scene}
    >>> position, status = pyaoa.msd_ls(pos, az, el)
    >>> bool(np.allclose(position, src, atol=1e-9)), pyaoa.Status(int(status))
    (True, <Status.OK: 0>)

    A batch: leading dimensions broadcast; with ``on_error="nan"`` a
    failing case gives NaN and its status instead of an exception.

    >>> bad = np.stack([az, az + 10.0])     # 2nd case: azimuth beyond 2 pi
    >>> r = pyaoa.msd_ls(pos, bad, el, on_error="nan")
    >>> r.position.shape, r.ok.tolist()
    ((2, 3), [True, False])
    >>> [pyaoa.status_name(s) for s in r.status]
    ['AOA_OK', 'AOA_ERR_RANGE']
    """
    return _run("msd_ls", positions, azimuth, elevation, directions, 0,
                on_error, workers)


@_docfiller
def cis(positions: ArrayLike, azimuth: Optional[ArrayLike] = None,
        elevation: Optional[ArrayLike] = None, iterations: int = 3,
        init: Optional[ArrayLike] = None, *,
        directions: Optional[ArrayLike] = None,
        on_error: str = "raise", workers: int = 1) -> CISResult:
    """CIS estimate: the centre of the sphere "inscribed" in the 2M planes.

    A fixed number of fixed-point iterations, returning the sphere's centre,
    its radius and two estimates of the angle-noise variance.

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
    {directions}
    {options}

    {returns}

    {raises}

    See Also
    --------
    msd_ls : The closed-form start point (``iterations=0``).
    msd_wls : Reweighted MSD-LS with a position covariance (recommended).
    pyaoa.reference.cis : The bit-identical NumPy reference.

    Notes
    -----{batch_notes}

    The iterations make the estimate worse than its MSD-LS start on
    noisy data (they pull the plane distances toward a common value while
    the true distances grow with range); prefer :func:`msd_wls` unless
    reproducing the paper.
{references}

    Examples
    --------{scene}
    >>> r = pyaoa.cis(pos, az, el, iterations=5)
    >>> position, status, radius, sigma2_paper, sigma2 = r
    >>> bool(np.allclose(position, src, atol=1e-9)), float(radius) < 1e-9
    (True, True)
    >>> list(r._asdict())
    ['position', 'status', 'radius', 'sigma2_paper', 'sigma2']
    """
    on_error = check_on_error(on_error)
    it = check_count(iterations)

    def with_init(pos, az, el, dirs):
        p = prepare(pos, az, el, init, directions=dirs)
        return p, p.init

    return _run("cis", positions, azimuth, elevation, directions, it,
                on_error, workers, None if init is None else with_init)


_DOCS["wls_examples"] = """\
    Examples
    --------
    Twenty UAVs above an emitter at the origin, bearings with 0.01 rad of
    noise (standard deviation) on each angle:

    >>> import numpy as np, pyaoa
    >>> rng = np.random.default_rng(7)
    >>> pos = rng.uniform(-50, 50, (20, 3)) + [0, 0, 100]
    >>> src = np.zeros(3)
    >>> d = pos - src
    >>> az = np.arctan2(d[:, 1], d[:, 0]) + rng.normal(0, 0.01, 20)
    >>> el = np.arctan2(d[:, 2], np.hypot(d[:, 0], d[:, 1])) + rng.normal(0, 0.01, 20)
    >>> position, status, covariance, sigma2 = pyaoa.msd_wls(pos, az, el)
    >>> bool(np.linalg.norm(position - src) < 3.0), covariance.shape
    (True, (3, 3))

    ``sigma2`` estimates the noise variance (here 1e-4 rad^2); the
    covariance is honest, so the normalised error is chi-square(3):

    >>> bool(0.5e-4 < sigma2 < 2e-4)
    True
    >>> err = position - src
    >>> bool(err @ np.linalg.solve(covariance, err) < 16.3)  # 99.9 % point
    True

    With the noise known (standard deviation in radians, one per angle or
    one for both), ``sigma2`` is the normalised residual variance, about 1:

    >>> r = pyaoa.msd_wls(pos, az, el, passes=2, sigma=(0.01, 0.01))
    >>> bool(0.5 < r.sigma2 < 2)
    True"""


@_docfiller
def msd_wls(positions: ArrayLike, azimuth: Optional[ArrayLike] = None,
            elevation: Optional[ArrayLike] = None, passes: int = 1,
            sigma: Optional[ArrayLike] = None, *,
            directions: Optional[ArrayLike] = None,
            uav_sigma: Optional[ArrayLike] = None,
            position_sigma: Optional[ArrayLike] = None,
            on_error: str = "raise", workers: int = 1) -> WLSResult:
    """MSD-WLS estimate: MSD-LS reweighted, with the position covariance.

    MSD-LS reweighted by the planes' expected error.  A bearing error moves a plane by about the error times the range (the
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
    {wls_noise}
    {directions}
    {uav_noise}
    {options}

    {returns}

    {raises}

    See Also
    --------
    msd_ls : The unweighted start (``passes=0``).
    cis : The paper's iterated "inscribed sphere" estimate.
    pyaoa.reference.msd_wls : The bit-identical NumPy reference.

    Notes
    -----{batch_notes}
{references}

{wls_examples}
    """
    on_error = check_on_error(on_error)
    npass = check_count(passes, "passes")
    if uav_sigma is not None or position_sigma is not None:
        return _msd_wls_uav(positions, azimuth, elevation, npass, sigma,
                            directions, uav_sigma, position_sigma, on_error,
                            workers)

    def with_sigma(pos, az, el, dirs):
        return prepare_sigma(prepare(pos, az, el, directions=dirs), sigma)

    return _run("msd_wls", positions, azimuth, elevation, directions, npass,
                on_error, workers, None if sigma is None else with_sigma)


# upper triangle xx xy xz yy yz zz -> symmetric 3x3
_SYM = np.array([[0, 1, 2], [1, 3, 4], [2, 4, 5]])


def _solve_uav(kind: str, p, npass: int, sig3, psig, workers: int,
               on_error: str, max_excl: int = 0, pfa: float = 1e-3):
    """``_core.solve_uav`` of the prepared batch ``p``: ``kind`` (msd_wls,
    fde) on azimuth and elevation, or its ``_dir`` form on ``p.dirs``
    (viewed as ``(N, 3 M)``).  Returns the core's records and the fields
    both results share (position, status, covariance) for ``in_batch``;
    raises the first failure with ``on_error="raise"``."""
    if p.dirs is not None:
        kind, az = kind + "_dir", p.dirs.reshape(p.n, 3 * p.m)
        el = az
    else:
        az, el = p.az, p.el
    rec, status = _core.solve_uav(kind, p.pos, az, el, npass, sig3, psig,
                                  max_excl, pfa, workers=workers)
    if on_error == "raise":
        raise_on_error(status.reshape(p.batch_shape))
    return rec, dict(position=rec["position"], status=status,
                     covariance=rec["covariance"][:, _SYM])


def _msd_wls_uav(positions, azimuth, elevation, npass, sigma, directions,
                 uav_sigma, position_sigma, on_error, workers) -> WLSResult:
    """msd_wls with per-UAV sigmas or position sigmas (aoa_msd_wls_uav_*,
    from directions aoa_msd_wls_uav_dir_*)."""
    workers = check_workers(workers)
    p = prepare(positions, azimuth, elevation, directions=directions)
    p, sig3, psig = prepare_noise(p, sigma, uav_sigma, position_sigma)
    rec, fit = _solve_uav("msd_wls", p, npass, sig3, psig, workers, on_error)
    return in_batch(WLSResult, p.batch_shape, **fit, sigma2=rec["sigma2"])


@_docfiller
def fde(positions: ArrayLike, azimuth: Optional[ArrayLike] = None,
        elevation: Optional[ArrayLike] = None, *,
        directions: Optional[ArrayLike] = None,
        sigma: Optional[ArrayLike] = None,
        uav_sigma: Optional[ArrayLike] = None,
        position_sigma: Optional[ArrayLike] = None, max_exclusions: int = 2,
        pfa: float = 1e-3, passes: int = 1,
        on_error: str = "raise", workers: int = 1) -> FDEResult:
    """Fault detection and exclusion (FDE) on MSD-WLS's weighted residuals.

    A chi-square test of the residuals, excluding faulty UAVs one at a
    time.  Fit MSD-WLS to the UAVs kept; if the sum of squared weighted residuals
    exceeds the chi-square quantile (2 M' - 3 degrees of freedom, false-
    alarm probability ``pfa``), exclude the UAV whose removal reduces it
    most (both of its planes) and refit; at most ``max_exclusions`` times.

    Parameters
    ----------{common}
    {directions}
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
    {options}

    {returns}

    {raises}

    See Also
    --------
    msd_wls : The fit FDE tests (without exclusions).
    pyaoa.reference.fde : The bit-identical NumPy reference.

    Notes
    -----{batch_notes}

    A residual test sees only the part of a fault that the fit does not
    absorb, so FDE misses faults on UAVs of high leverage (the trace of the
    UAV's 2x2 block of the hat matrix of the linearised angle model; the
    leverages sum to 3, mean 3/M) and faults on one angle only.  Measured
    on the paper's geometry (M = 20 in a 50-cube, sigma^2 = -30 dB,
    ``pfa = 1e-3``, up to 8 exclusions, 40,000 trials per case): a 0.2 rad
    fault on both angles is excluded for 99.4 % of faulty UAVs of leverage
    below 0.3 but 79.8 % at 0.5 or more, and on the UAV nearest the source
    in 85.2 % of trials; azimuth-only faults of 0.2-0.5 rad for 96.7 %
    below leverage 0.3, 70.2 % at 0.5 or more, and on the horizontally
    nearest UAV in 71.0 % of trials; with 10 % faulty UAVs, each off by
    0.2-0.5 rad in azimuth, elevation or both, every faulty UAV is
    excluded in 94.2 % of trials (both angles: 99.8 %).  Reproduced by
    ``python -m pyaoa reproduce --figure integrity`` (from a checkout;
    ``data/integrity_limits.csv``, the integrity section of
    ``docs/REPRODUCTION.md``).
{references}

    Examples
    --------{scene}
    >>> r = pyaoa.fde(pos, az, el, sigma=0.01, max_exclusions=1)
    >>> bool(np.allclose(r.position, src, atol=1e-9)), int(r.n_excluded)
    (True, 0)
    """
    workers = check_workers(workers)
    p, sig3, psig, npass, max_excl, pfa_t = prepare_fde(
        positions, azimuth, elevation, sigma, uav_sigma, position_sigma,
        max_exclusions, pfa, passes, on_error, directions)
    rec, fit = _solve_uav("fde", p, npass, sig3, psig, workers, on_error,
                          max_excl, float(pfa_t))
    return in_batch(FDEResult, p.batch_shape, **fit,
                    statistic=rec["statistic"], threshold=rec["threshold"],
                    excluded=_excluded(rec, p.m),
                    n_excluded=rec["n_excluded"].astype(np.int32))


def _excluded(rec: np.ndarray, m: int) -> np.ndarray:
    """The FDE records' per-UAV flags as bools of shape (N, M).  A record
    holds ``MAX_UAVS`` of them; a case with more UAVs failed
    (``AOA_ERR_TOO_MANY``) and excluded none, but still has M flags."""
    flags = rec["excluded"]
    k = min(m, flags.shape[1])
    out = np.zeros((flags.shape[0], m), bool)
    out[:, :k] = flags[:, :k]
    return out



#: the self-test's cases in order (csrc/selftest_vectors.h), for messages
SELFTEST_CASES = ("msd_ls", "msd_ls_dir", "cis", "msd_wls",
                  "msd_wls_uav_dir", "fde", "msd_ls subnormal",
                  "msd_ls_dir subnormal")


def selftest(dtype: DTypeLike = None) -> None:
    """Run the C core's boot-time known-answer self-test.

    ``aoa_selftest_f32`` / ``aoa_selftest_f64`` run eight embedded golden
    cases (MSD-LS from angles and from directions, CIS, MSD-WLS, per-UAV
    MSD-WLS from directions, FDE with one exclusion, MSD-LS from angles
    and from directions on subnormal inputs: flush-to-zero changes their
    bits) through the core and
    compare every status and output bit pattern with the known answers,
    which tests/golden/gen_selftest.py takes from the golden vectors of
    ``pyaoa.reference``.

    Parameters
    ----------
    dtype : None, numpy.float32 or numpy.float64
        The precision to test; None (default) tests both, float32 first.

    Returns
    -------
    None
        When every case of every precision tested is bit-exact.

    Raises
    ------
    AOAError
        ``status`` ``Status.ERR_SELFTEST`` (``AOA_ERR_SELFTEST``) when a
        case gave another status or other bits: the message names the
        precision and the case.  This build of the core does not compute
        what the reference does (compiler, flags or floating-point mode
        changed the arithmetic): do not trust its estimates.
    TypeError
        For a dtype other than float32 or float64.

    Examples
    --------
    >>> import numpy as np, pyaoa
    >>> pyaoa.selftest()                  # both precisions: None, or raises
    >>> pyaoa.selftest(np.float32)
    """
    if dtype is None:
        precisions = (np.float32, np.float64)
    else:
        dt = np.dtype(dtype)
        if dt not in (np.float32, np.float64):
            raise TypeError(f"selftest: unsupported dtype {dt}; use float32, "
                            "float64 or None (both)")
        precisions = (dt.type,)
    for t in precisions:
        code, failed = _core.selftest_core(t is np.float64)
        if code != 0:
            what = (SELFTEST_CASES[failed] if 0 <= failed < len(SELFTEST_CASES)
                    else "before the first case")
            raise AOAError(code, detail=f"{np.dtype(t).name} self-test, case "
                           f"{failed} ({what})")
    return None
