"""Maximum-likelihood baseline: Gauss-Newton on the angle residuals.

Unlike the plane estimators, the likelihood knows which way a bearing
points: fed the opposite convention (UAV -> source, theta + pi and -phi) it
has no minimum near the source and Gauss-Newton runs off towards infinity
(we measured positions around 9e14 m).  So :func:`mle` reads the convention
off its start (the closed-form MSD-LS estimate, which does not depend on it),
turns reversed bearings round, and reports in ``status`` what it did or why
it gave up; a case it gives up on has a NaN position, never an absurd one.
"""

from enum import IntEnum
from typing import NamedTuple

import numpy as np

from .crlb import angles_jacobian
from .planes import as_batch, msd_ls_flat, unit_normal_system
from .scenario import true_angles, wrap_angle
from .sigmas import angle_sigmas

__all__ = ["mle", "MLEResult", "MLEStatus"]

#: a bearing more than 90 degrees plus this many noise scales from the
#: start's direction cannot be noise; at 0.26 rad of noise the threshold
#: passes 180 degrees, so at higher noise nothing is called reversed
_K_NOISE = 6.0
#: ... unless the UAV is within this many estimated start errors of the
#: start (which may then lie beyond the UAV and see it the other way
#: round); measured: the start error reaches 16 estimated errors at M = 4
#: (few residual degrees of freedom) but 3.5 at M = 20
_K_RANGE = 10.0
#: Rayleigh 25 % point in noise scales: sqrt(-2 ln 0.75)
_Q25 = float(np.sqrt(-2.0 * np.log(0.75)))
#: an estimate this many median UAV ranges from its start has run away
_RUNAWAY = 1e3


class MLEStatus(IntEnum):
    """Per-case outcome of :func:`mle` (``MLEResult.status``)."""

    OK = 0        #: bearings source -> UAV as given; estimate valid
    REVERSED = 1  #: bearings were UAV -> source; turned round, estimate valid
    MIXED = 2     #: bearings disagree about the convention: position NaN
    FAILED = 3    #: no finite start, or the iteration ran away: position NaN


class MLEResult(NamedTuple):
    """Output of :func:`mle`: position (..., 3), iterations (...,) used and
    status (...,) (an :class:`MLEStatus` code, int8)."""

    position: np.ndarray
    iterations: np.ndarray
    status: np.ndarray


def _residuals(pos, az, el, u):
    """Angle residuals (measured - model); azimuth wrapped to (-pi, pi]."""
    th, ph = true_angles(pos, u)
    return wrap_angle(az - th), el - ph


def _cost(pos, az, el, u, w_az, w_el):
    r_az, r_el = _residuals(pos, az, el, u)
    c = np.sum(w_az * r_az ** 2 + w_el * r_el ** 2, axis=-1)
    return np.where(np.isfinite(c), c, np.inf)


def _gn_step(pos, az, el, u, w_az, w_el):
    """Gauss-Newton step delta = (J^T W J)^-1 J^T W r for angle residuals r."""
    r_az, r_el = _residuals(pos, az, el, u)
    jac = angles_jacobian(pos, u)
    j_az, j_el = jac[..., 0, :], jac[..., 1, :]
    h = (np.einsum("bmi,bmj,bm->bij", j_az, j_az, w_az)
         + np.einsum("bmi,bmj,bm->bij", j_el, j_el, w_el))
    g = (np.einsum("bmi,bm->bi", j_az, w_az * r_az)
         + np.einsum("bmi,bm->bi", j_el, w_el * r_el))
    # Relative ridge (Levenberg-style, 1e-12 of the trace): harmless when H is
    # well conditioned and keeps the solve finite for a degenerate geometry.
    h = h + (1e-12 * np.trace(h, axis1=-2, axis2=-1))[:, None, None] * np.eye(3)
    step = np.linalg.solve(h, g[..., None])[..., 0]
    return np.where(np.isfinite(step), step, 0.0)


def _angle_weights(sigma, batch, n, m, sigma_az, sigma_el):
    """Per-angle weights 1/sigma^2 as two (n, m) arrays; ones when no sigma."""
    pair = angle_sigmas(sigma, len(batch) + 2, sigma_az=sigma_az,
                        sigma_el=sigma_el, where="mle")
    if pair is None:
        return np.ones((n, m)), np.ones((n, m))
    return tuple(np.broadcast_to(1.0 / np.square(s), batch + (m,)).reshape(n, m)
                 for s in pair)


def _bearing_cos(pos, az, el, u):
    """Cosine between each measured bearing and the direction from ``u`` to
    the UAV (NaN for a UAV at ``u``), and the ranges ||u_m - u||."""
    d = pos - u[:, None, :]
    r = np.linalg.norm(d, axis=-1)
    ce = np.cos(el)
    dot = ce * np.cos(az) * d[..., 0] + ce * np.sin(az) * d[..., 1] + np.sin(el) * d[..., 2]
    return dot / r, r


def _plane_scales(pos, az, el, u):
    """The case's angle-noise scale and the start's RMS error, both from the
    residuals of the 2M planes at ``u`` (planes do not depend on the
    convention, so a mixture cannot bias them): s^2 = |A u - b|^2 / (2M - 3)
    estimates the plane-distance variance, s^2 tr (A^T A)^-1 the start's
    squared error (geometry included) and s / rms range the angle noise."""
    a, b = unit_normal_system(pos, az, el)
    res = np.einsum("bni,bi->bn", a, u) - b
    s2 = np.sum(res ** 2, axis=-1) / max(a.shape[-2] - 3, 1)
    with np.errstate(divide="ignore"):
        tr_inv = np.sum(1.0 / np.linalg.eigvalsh(np.einsum("bni,bnj->bij", a, a)), axis=-1)
    r2 = np.sum((pos - u[:, None, :]) ** 2, axis=-1)
    return np.sqrt(s2 / np.mean(r2, axis=-1)), np.sqrt(s2 * tr_inv)


def _opposed(c, r, noise, start_err):
    """Bearings pointing away from the start that neither the noise nor the
    start's own error can explain: more than 90 degrees plus ``_K_NOISE``
    noise scales off, on a UAV more than ``_K_RANGE`` start errors away.
    The noise scale is the larger of the plane one and the 25 % quantile
    of the bearing-to-start angles (each underestimates in its own regime:
    the planes at high noise, where sin saturates; the angles when few)."""
    psi = np.arccos(np.clip(c, -1.0, 1.0))
    noise = np.maximum(noise, np.quantile(psi, 0.25, axis=-1) / _Q25)
    far = r > _K_RANGE * start_err[:, None]
    return (psi > 0.5 * np.pi + _K_NOISE * noise[:, None]) & far


def _orient(pos, az, el, start):
    """Read the bearing convention off the start; returns the bearings in
    the source -> UAV convention and the initial status per case.

    A case is REVERSED when its bearings point away from the start on
    average (the mean cosine is negative), and MIXED when, after that, some
    bearing still points away (see :func:`_opposed`)."""
    c, r = _bearing_cos(pos, az, el, start)
    rev = np.sum(np.where(np.isfinite(c), c, 0.0), axis=-1) < 0.0
    az = np.where(rev[:, None], wrap_angle(az + np.pi), az)
    el = np.where(rev[:, None], -el, el)
    noise, start_err = _plane_scales(pos, az, el, start)
    mixed = _opposed(np.where(rev[:, None], -c, c), r, noise, start_err).any(axis=-1)
    status = np.where(mixed, MLEStatus.MIXED,
                      np.where(rev, MLEStatus.REVERSED, MLEStatus.OK))
    ok_start = np.isfinite(start).all(axis=-1)
    status = np.where(ok_start, status, MLEStatus.FAILED).astype(np.int8)
    return az, el, status, np.median(r, axis=-1)


def _halve_steps(args, ws, u, cost, step, max_halvings):
    """Step halving: shrink each case's Gauss-Newton step until the cost does
    not increase (at most ``max_halvings`` times).  Returns the step factors,
    the candidates, their costs and the cases still worse than ``cost``."""
    alpha = np.ones(u.shape[0])
    cand = u + step
    cand_cost = _cost(*args, cand, *ws)
    worse = ~(cand_cost <= cost)
    for _h in range(int(max_halvings)):
        if not worse.any():
            break
        alpha[worse] *= 0.5
        sub = np.flatnonzero(worse)
        cand[sub] = u[sub] + alpha[sub, None] * step[sub]
        cand_cost[sub] = _cost(*(a[sub] for a in args), cand[sub],
                               *(w[sub] for w in ws))
        worse[sub] = ~(cand_cost[sub] <= cost[sub])
    return alpha, cand, cand_cost, worse


def _gauss_newton(pos, az, el, u, ws, active, max_iter, tol, max_halvings):
    """Iterate the cases in ``active`` from ``u`` (in place); returns the
    iterations used per case."""
    cost = _cost(pos, az, el, u, *ws)
    iters = np.zeros(u.shape[0], dtype=np.int64)
    active = active.copy()
    for _ in range(int(max_iter)):
        idx = np.flatnonzero(active)
        if idx.size == 0:
            break
        iters[idx] += 1
        args = (pos[idx], az[idx], el[idx])
        wsub = tuple(w[idx] for w in ws)
        step = _gn_step(*args, u[idx], *wsub)
        alpha, cand, cand_cost, worse = _halve_steps(
            args, wsub, u[idx], cost[idx], step, max_halvings)
        take = ~worse
        u[idx[take]] = cand[take]
        cost[idx[take]] = cand_cost[take]
        rng = np.mean(np.linalg.norm(pos[idx] - u[idx][:, None, :], axis=-1), axis=-1)
        small = alpha * np.linalg.norm(step, axis=-1) <= tol * rng
        active[idx[small | worse]] = False
    return iters


def mle(positions, azimuth, elevation, sigma=None, *, init=None, max_iter=50,
        tol=1e-10, max_halvings=30, sigma_az=None, sigma_el=None):
    """Maximum-likelihood estimate by Gauss-Newton on the angle residuals.

    Minimises sum_m (wrap(theta~_m - theta_m(u)))^2 / sigma_az^2
    + (phi~_m - phi_m(u))^2 / sigma_el^2, the negative log-likelihood under
    independent Gaussian angle noise, by Gauss-Newton with step halving.

    Initialisation: `init`, or the MSD-LS closed form (NumPy helper here).
    Safeguard: a step that does not decrease the cost is halved up to
    `max_halvings` times; if it still fails, the case stops where it is
    (already at a minimum to working precision). The cost never increases.
    Stopping rule, per case: the accepted step norm is at most `tol` times
    the mean UAV range at the new estimate, or `max_iter` iterations are used.

    Bearing convention: either. The likelihood, unlike the planes, depends
    on which way a bearing points, so the convention is read off the start
    (the MSD-LS start is the same for both): a case whose bearings point
    away from the start on average is taken as UAV -> source, turned round
    (theta + pi, -phi) and flagged ``REVERSED``; its estimate equals that
    of the source -> UAV bearings to rounding. A case where some bearing
    still points away from the start by more than 90 degrees plus 6 times
    the case's own angle-noise scale, on a UAV more than 10 start errors
    away (scale and start error estimated from the residuals of the planes
    at the start, which no convention affects), mixes the two conventions
    (or has a gross outlier): ``MIXED``, position NaN. A start that is not
    finite, or an estimate more than 1000 median UAV ranges from its start,
    gives ``FAILED`` and NaN. Limits: above about 0.26 rad of noise (90
    degrees plus 6 scales pass 180) a reversed bearing cannot be told from
    noise and is treated as noise; a UAV within 10 start errors of the
    start is never called reversed.

    Parameters
    ----------
    positions : array_like, shape (..., M, 3)
    azimuth, elevation : array_like, shape (..., M)
        Radians, source -> UAV or UAV -> source (see above).
    sigma : float or array_like, shape (..., 2) or (..., M, 2), optional
        Angle-noise standard deviation, radians (not a variance): a scalar,
        one ``(sigma_az, sigma_el)`` pair per case, or one per UAV (as many
        dimensions as the batch plus two); see :mod:`pyaoa_study.sigmas`.
        Default equal (the estimate then does not depend on their common
        value). ``sigma_az=``/``sigma_el=``: deprecated spelling.
    init : array_like, shape (..., 3), optional
    max_iter : int
    tol : float
    max_halvings : int

    Returns
    -------
    MLEResult
        ``(position (..., 3), iterations int (...,), status int8 (...,))``,
        status an :class:`MLEStatus` code.

    References
    ----------
    Y. Wang and K. C. Ho, "Unified near-field and far-field localization for
    AOA and hybrid AOA-TDOA positionings", IEEE Trans. Wireless Commun.,
    17(2), 2018 (cited by Shi et al. as the MLE). Implementation: standard
    Gauss-Newton, ours.
    """
    pos, az, el, batch = as_batch(positions, azimuth, elevation)
    n, m = az.shape
    ws = _angle_weights(sigma, batch, n, m, sigma_az, sigma_el)
    if init is None:
        u = msd_ls_flat(pos, az, el)
    else:
        u = np.broadcast_to(np.asarray(init, dtype=np.float64), batch + (3,)).reshape(n, 3).copy()
    start = u.copy()
    az, el, status, r_med = _orient(pos, az, el, start)
    iters = _gauss_newton(pos, az, el, u, ws, status <= MLEStatus.REVERSED,
                          max_iter, tol, max_halvings)
    ran_off = ~(np.linalg.norm(u - start, axis=-1) <= _RUNAWAY * r_med)
    status[(status <= MLEStatus.REVERSED) & ran_off] = MLEStatus.FAILED
    u[status >= MLEStatus.MIXED] = np.nan
    return MLEResult(u.reshape(batch + (3,)), iters.reshape(batch),
                     status.reshape(batch))
