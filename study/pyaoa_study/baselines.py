"""Reference (baseline) estimators for 3-D AOA localisation, in NumPy.

All functions take ``positions`` (..., M, 3), ``azimuth`` and ``elevation``
(..., M) in radians, with the project's convention (bearing from the source to
the UAV, see :mod:`pyaoa_study.scenario`), and are vectorised over the leading batch
dimensions: no Python loop runs over cases, only over iterations.

The estimators are those the paper (Shi et al.) compares against in Fig. 3
but only cites; the equations here are our reading of the cited works and are
documented as such.
"""

from typing import NamedTuple

import numpy as np

from .crlb import angles_jacobian
from .scenario import true_angles, wrap_angle

__all__ = ["conventional_ls", "br_ple", "mle", "BRPLEResult", "MLEResult"]


# ----------------------------------------------------------------------------
# shared helpers
# ----------------------------------------------------------------------------

def _as_batch(positions, azimuth, elevation):
    """Broadcast the inputs and flatten the batch to one leading axis."""
    positions = np.asarray(positions, dtype=np.float64)
    azimuth = np.asarray(azimuth, dtype=np.float64)
    elevation = np.asarray(elevation, dtype=np.float64)
    batch = np.broadcast_shapes(positions.shape[:-2], azimuth.shape[:-1],
                                elevation.shape[:-1])
    m = positions.shape[-2]
    pos = np.broadcast_to(positions, batch + (m, 3)).reshape(-1, m, 3)
    az = np.broadcast_to(azimuth, batch + (m,)).reshape(-1, m)
    el = np.broadcast_to(elevation, batch + (m,)).reshape(-1, m)
    return pos, az, el, batch


def _sigma_ratio2(sigma_az, sigma_el):
    """kappa = sigma_az^2 / sigma_el^2; only the ratio matters to PLE weights."""
    if sigma_az is None and sigma_el is None:
        return 1.0
    if sigma_az is None or sigma_el is None:
        raise ValueError("give both sigma_az and sigma_el, or neither")
    return (float(sigma_az) / float(sigma_el)) ** 2


def _lstsq(a, b):
    """Batched least squares min ||a x - b|| via QR (a: (B, n, 3), b: (B, n)).

    QR instead of normal equations: the tan-form rows of the conventional LS
    can be huge (theta near +-pi/2), and A^T A would square the conditioning.
    """
    q, r = np.linalg.qr(a)
    qtb = np.einsum("bni,bn->bi", q, b)
    return np.linalg.solve(r, qtb[..., None])[..., 0]


def _unit_normal_system(pos, az, el):
    """Paper's unit-normal planes (`a_thetai`..`b_phii`): rows A (B,2M,3), b."""
    st, ct = np.sin(az), np.cos(az)
    sp, cp = np.sin(el), np.cos(el)
    a_az = np.stack([st, -ct, np.zeros_like(st)], axis=-1)
    a_el = np.stack([sp * ct, sp * st, -cp], axis=-1)
    a = np.concatenate([a_az, a_el], axis=-2)
    b = np.einsum("bni,bni->bn", a, np.concatenate([pos, pos], axis=-2))
    return a, b


def _msd_ls_flat(pos, az, el):
    a, b = _unit_normal_system(pos, az, el)
    return _lstsq(a, b)


def _msd_ls(positions, azimuth, elevation):
    """MSD-LS of the paper (`AOAl1P1`..`u_est`), NumPy reference version.

    Minimises the sum of squared distances to the 2M unit-normal planes,
    u = (A^T A)^-1 A^T b. Private: the C core provides the public version;
    this one initialises :func:`mle` and :func:`br_ple` and serves tests.

    Returns
    -------
    ndarray, shape (..., 3)
    """
    pos, az, el, batch = _as_batch(positions, azimuth, elevation)
    return _msd_ls_flat(pos, az, el).reshape(batch + (3,))


# ----------------------------------------------------------------------------
# conventional LS
# ----------------------------------------------------------------------------

def conventional_ls(positions, azimuth, elevation):
    """Conventional (tan-form) least squares, the paper's "LS" baseline.

    Ordinary LS on the un-normalised plane equations `plane1` and `plane2`
    of Shi et al., read literally::

        tan(th) x - y                           = tan(th) x_m - y_m
        tan(ph) cos(th) x + tan(ph) sin(th) y - z = tan(ph) cos(th) x_m
                                                   + tan(ph) sin(th) y_m - z_m

    The paper attributes its LS baseline to Badriasl & Dogancay (2014) without
    giving its equations; the paper's own plane equations `plane1`/`plane2`,
    solved by ordinary LS without normalising the rows, are the most literal
    reading, and that is what this function does. Its rows are not normalised, so planes with theta near +-pi/2 or large
    |phi| get enormous weight: that is why it is worse than MSD-LS, which
    solves the same planes with unit normals. An elevation of exactly
    +-pi/2 (e.g. clipped by ``paper_scenario``) gives tan(ph) ~ 1.6e16 and
    a row that swamps all others: at sigma^2 >= -10 dB, where clipping is
    common, this estimator's MSE explodes (~290 dB measured). That is the
    literal method, so it is not patched here.

    Parameters
    ----------
    positions : array_like, shape (..., M, 3)
    azimuth, elevation : array_like, shape (..., M)

    Returns
    -------
    ndarray, shape (..., 3)
        Estimated source positions.

    References
    ----------
    Shi et al., "Low-Complexity Three-Dimensional AOA-Cross Geometric Center
    Localization Methods via Multi-UAV network", eqs. `plane1`, `plane2`.
    """
    pos, az, el, batch = _as_batch(positions, azimuth, elevation)
    tt, tp = np.tan(az), np.tan(el)
    ct, st = np.cos(az), np.sin(az)
    row_az = np.stack([tt, -np.ones_like(tt), np.zeros_like(tt)], axis=-1)
    row_el = np.stack([tp * ct, tp * st, -np.ones_like(tp)], axis=-1)
    a = np.concatenate([row_az, row_el], axis=-2)
    b = np.einsum("bni,bni->bn", a, np.concatenate([pos, pos], axis=-2))
    return _lstsq(a, b).reshape(batch + (3,))


# ----------------------------------------------------------------------------
# BR-PLE
# ----------------------------------------------------------------------------

class BRPLEResult(NamedTuple):
    """Output of :func:`br_ple`.

    position : ndarray (..., 3)
    fallback : bool ndarray (...,) -- True where the bias-reduction step was
        rejected (eigenvector's last entry ~ 0 or non-finite) and the WLS
        estimate was returned instead.
    """

    position: np.ndarray
    fallback: np.ndarray

    @property
    def n_fallback(self):
        """Number of cases that fell back to the WLS estimate."""
        return int(np.count_nonzero(self.fallback))


def _ple_weights(pos, est, kappa):
    """Inverse residual variances of the PLE rows, from an estimate.

    The azimuth-plane residual at the true source is ~ -rho_m n_theta (rho_m
    = horizontal range d_m cos phi_m) and the elevation-plane residual is
    ~ -d_m n_phi. Weights are scaled by sigma_el^2 (irrelevant to the
    estimate), so only kappa = sigma_az^2/sigma_el^2 enters. Ranges are
    floored so an estimate landing on a UAV does not divide by zero.
    """
    rel = pos - est[:, None, :]
    rho2 = np.sum(rel[..., :2] ** 2, axis=-1)
    d2 = rho2 + rel[..., 2] ** 2
    floor = 1e-12 * np.mean(d2, axis=-1, keepdims=True) + 1e-300
    rho2, d2 = np.maximum(rho2, floor), np.maximum(d2, floor)
    return np.concatenate([1.0 / (kappa * rho2), 1.0 / d2], axis=-1), rho2, d2


def _wls(pos, az, el, est, kappa):
    """Weighted pseudo-linear LS with weights computed at `est`.

    Returns the estimate, N = (A^T W A)^-1 and s^2, the weighted residual
    mean square. W is in units of 1/sigma_el^2, so s^2 estimates sigma_el^2
    and s^2 N the estimate's covariance, with no noise level given.
    """
    a, b = _unit_normal_system(pos, az, el)
    w, _, _ = _ple_weights(pos, est, kappa)
    sw = np.sqrt(w)
    u = _lstsq(a * sw[..., None], b * sw)
    res = np.einsum("bni,bi->bn", a, u) - b
    s2 = np.sum(w * res ** 2, axis=-1) / max(a.shape[-2] - 3, 1)
    inv_normal = np.linalg.inv(np.einsum("bni,bnj,bn->bij", a, a, w))
    return u, inv_normal, s2


def _augmented_rows(p, az, el):
    """Augmented rows [a, -a.p] and their derivatives w.r.t. the angles.

    With v = [u; 1] (in the shifted/scaled frame where p are the UAVs), row
    times v equals a.(u - p_m), the signed plane distance. To first order the
    measured row is row_0 + n * d(row)/d(angle); the derivatives give the
    noise terms of the augmented system [A, -b].
    """
    st, ct = np.sin(az), np.cos(az)
    sp, cp = np.sin(el), np.cos(el)
    zero = np.zeros_like(st)

    def aug(n3):  # append -n.p_m so that aug(n) . [u;1] = n.(u - p_m)
        return np.concatenate([n3, -np.sum(n3 * p, axis=-1, keepdims=True)], axis=-1)

    r_az = aug(np.stack([st, -ct, zero], axis=-1))
    r_el = aug(np.stack([sp * ct, sp * st, -cp], axis=-1))
    dr_az_dth = aug(np.stack([ct, st, zero], axis=-1))
    dr_el_dph = aug(np.stack([cp * ct, cp * st, sp], axis=-1))
    dr_el_dth = aug(np.stack([-sp * st, sp * ct, zero], axis=-1))
    return r_az, r_el, dr_az_dth, dr_el_dph, dr_el_dth


def _bias_reduced(pos, az, el, est, cov, kappa, tol):
    """One bias-reduction step around the WLS estimate; returns (u, ok mask).

    Minimise v^T G v subject to v^T Omega v = const, v = [u; 1], where
    G = B^T W B is the weighted augmented data matrix and Omega =
    E[dB^T W dB] its first-order noise part. For any weights W fixed
    before the data enter, E[G] = G_0 + Omega and G_0 v_0 = 0, so the true
    v_0 is the generalised eigenvector of (G, Omega) with the smallest
    eigenvalue; normalising by its last entry gives u.

    Weights: 1 / (expected squared residual at the true source), i.e. the
    PLE weights kappa rho_m^2 and d_m^2 (sigma_el^2 units) PLUS the spread
    a^T cov a that the uncertainty of `est` adds to each plane distance.
    Without that term a UAV almost straight above the estimate (rho_m -> 0)
    gets a near-infinite azimuth weight and its Omega term drags the
    eigenvector along that plane: we measured MSE outliers of 1e4 m^2 at
    sigma^2 = -20 dB from exactly this. (Our addition to Wang & Ho.)

    The frame is centred on `est` and scaled by the RMS UAV range so that
    the 4x4 problem is well conditioned (the eigenproblem is equivariant
    under this affine change, so the estimate is unchanged).
    """
    rel = pos - est[:, None, :]
    scale = np.sqrt(np.mean(np.sum(rel ** 2, axis=-1), axis=-1))  # (B,)
    p = rel / scale[:, None, None]
    cov = cov / (scale ** 2)[:, None, None]
    r_az, r_el, d_az, d_el_ph, d_el_th = _augmented_rows(p, az, el)
    _, rho2, d2 = _ple_weights(p, np.zeros_like(est), kappa)
    lev = lambda r: np.einsum("bmi,bij,bmj->bm", r[..., :3], cov, r[..., :3])  # noqa: E731
    w_az = 1.0 / (kappa * rho2 + lev(r_az))
    w_el = 1.0 / (d2 + lev(r_el))

    outer = lambda x, c: np.einsum("bmi,bmj,bm->bij", x, x, c)  # noqa: E731
    g = outer(r_az, w_az) + outer(r_el, w_el)
    # E[n^2] W: azimuth rows sigma_az^2 w_az = 1/rho^2 (in sigma_el^2 units
    # that is kappa * w_az); elevation rows get both phi and theta noise.
    omega = (outer(d_az, kappa * w_az) + outer(d_el_ph, w_el)
             + outer(d_el_th, kappa * w_el))
    # Tiny ridge: Omega is PD for any non-degenerate geometry; this only
    # keeps Cholesky alive for degenerate ones (which then fall back).
    omega += (1e-12 * np.trace(omega, axis1=-2, axis2=-1))[:, None, None] * np.eye(4)

    low = np.linalg.cholesky(omega)
    low_inv = np.linalg.inv(low)
    sym = low_inv @ g @ np.swapaxes(low_inv, -1, -2)
    _, vecs = np.linalg.eigh(0.5 * (sym + np.swapaxes(sym, -1, -2)))
    v = np.einsum("bji,bj->bi", low_inv, vecs[..., 0])  # L^-T y
    last = v[..., 3]
    ok = np.isfinite(v).all(axis=-1) & (np.abs(last) > tol * np.linalg.norm(v, axis=-1))
    safe_last = np.where(ok, last, 1.0)
    u = est + scale[:, None] * v[..., :3] / safe_last[:, None]
    return u, ok


def br_ple(positions, azimuth, elevation, sigma_az=None, sigma_el=None,
           fallback_tol=1e-3, outlier_chi2=25.0):
    """Bias-reduced pseudo-linear estimator (BR-PLE), after Wang & Ho (2015).

    Three closed-form stages, all on the unit-normal pseudo-linear planes:

    1. PLE: ordinary LS on the unit-normal planes (= MSD-LS).
    2. WLS: weighted PLE with weights from stage 1 (azimuth-plane residual
       scales with the horizontal range d_m cos phi_m, elevation-plane
       residual with the 3-D range d_m).
    3. Bias reduction: with weights and noise terms evaluated at the WLS
       estimate, the smallest generalised eigenvector of (B^T W B, Omega) for
       the augmented system B = [A, -b], Omega = E[dB^T W dB] built from the
       first-order noise terms of each row. The eigenvector is normalised by
       its last entry.

    Guard: if the eigenvector's last entry is below ``fallback_tol`` times
    its norm (in a frame centred on the WLS estimate and scaled by the RMS
    UAV range, i.e. the correction would exceed ~1/fallback_tol geometry
    sizes) or is non-finite, the WLS estimate is returned and the case is
    flagged in ``fallback``. A second guard (ours, not in Wang & Ho) also
    falls back when the correction u_BR - u_WLS has squared Mahalanobis
    length above ``outlier_chi2`` under the WLS covariance estimated from the
    residuals: the bias correction is O(sigma^2), the WLS error O(sigma).
    Measured at M = 20: 0-1 fallbacks per 1500 cases at -30 dB, ~3% at
    -10 dB, and most cases at 0 dB (sigma = 1 rad, where the first-order
    model behind both the weights and Omega no longer holds).

    Parameters
    ----------
    positions : array_like, shape (..., M, 3)
    azimuth, elevation : array_like, shape (..., M)
    sigma_az, sigma_el : float, optional
        Noise standard deviations. Only their ratio is used (weights and
        Omega scale together); default equal.
    fallback_tol : float
        Threshold of the last-entry guard described above.
    outlier_chi2 : float
        Threshold of the Mahalanobis guard (chi-square, 3 dof: 25 is far
        beyond its 99.99% point, 21.1).

    Returns
    -------
    BRPLEResult
        ``(position (..., 3), fallback bool (...,))``; ``.n_fallback`` counts.

    References
    ----------
    Y. Wang and K. C. Ho, "An asymptotically efficient estimator in
    closed-form for 3-D AOA localization using a sensor network", IEEE Trans.
    Wireless Commun., 14(12), 2015. The stages above are our reconstruction
    from that description (Shi et al. cite it for BR-PLE but print none of
    its equations).
    """
    pos, az, el, batch = _as_batch(positions, azimuth, elevation)
    kappa = _sigma_ratio2(sigma_az, sigma_el)
    first = _msd_ls_flat(pos, az, el)
    wls, inv_normal, s2 = _wls(pos, az, el, first, kappa)
    u, ok = _bias_reduced(pos, az, el, wls, inv_normal, kappa, fallback_tol)
    # Second guard (ours): the bias correction is O(sigma^2) while the WLS
    # error is O(sigma), so a correction far outside the WLS error ellipsoid
    # is the eigenvector locking onto a wrong direction, not a bias fix.
    # Compared without dividing by s2 so that noiseless data (s2 = 0) pass;
    # 1e-20 ~ a relative correction of 1e-10, i.e. round-off.
    delta = u - wls
    maha_s2 = np.einsum("bi,bij,bj->b", delta, np.linalg.inv(inv_normal), delta)
    ok &= maha_s2 <= outlier_chi2 * s2 + 1e-20
    u = np.where(ok[:, None], u, wls)
    return BRPLEResult(u.reshape(batch + (3,)), (~ok).reshape(batch))


# ----------------------------------------------------------------------------
# MLE (Gauss-Newton)
# ----------------------------------------------------------------------------

class MLEResult(NamedTuple):
    """Output of :func:`mle`: position (..., 3) and iterations (...,) used."""

    position: np.ndarray
    iterations: np.ndarray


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


def _angle_weights(sigma, batch, n, m):
    """Per-angle weights 1/sigma^2 as (n, m); ones when sigma is None."""
    if sigma is None:
        return np.ones((n, m))
    w = 1.0 / np.square(np.asarray(sigma, dtype=np.float64))
    return np.broadcast_to(w, batch + (m,)).reshape(n, m)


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


def mle(positions, azimuth, elevation, sigma_az=None, sigma_el=None, init=None,
        max_iter=50, tol=1e-10, max_halvings=30):
    """Maximum-likelihood estimate by Gauss-Newton on the angle residuals.

    Minimises sum_m (wrap(theta~_m - theta_m(u)))^2 / sigma_az^2
    + (phi~_m - phi_m(u))^2 / sigma_el^2, the negative log-likelihood under
    independent Gaussian angle noise, by Gauss-Newton with step halving.

    Initialisation: `init`, or the MSD-LS closed form (NumPy helper here).
    Safeguard: a step that does not decrease the cost is halved up to
    `max_halvings` times; if it still fails, the case stops where it is
    (already at a minimum to working precision). The cost never increases,
    so the iteration cannot diverge to inf.
    Stopping rule, per case: the accepted step norm is at most `tol` times
    the mean UAV range at the new estimate, or `max_iter` iterations are used.

    Parameters
    ----------
    positions : array_like, shape (..., M, 3)
    azimuth, elevation : array_like, shape (..., M)
    sigma_az, sigma_el : float or array_like, optional
        Noise standard deviations, broadcastable to (..., M); default equal
        (the estimate then does not depend on their common value).
    init : array_like, shape (..., 3), optional
    max_iter : int
    tol : float
    max_halvings : int

    Returns
    -------
    MLEResult
        ``(position (..., 3), iterations int (...,))``.

    References
    ----------
    Y. Wang and K. C. Ho, "Unified near-field and far-field localization for
    AOA and hybrid AOA-TDOA positionings", IEEE Trans. Wireless Commun.,
    17(2), 2018 (cited by Shi et al. as the MLE). Implementation: standard
    Gauss-Newton, ours.
    """
    pos, az, el, batch = _as_batch(positions, azimuth, elevation)
    n, m = az.shape
    w_az = _angle_weights(sigma_az, batch, n, m)
    w_el = _angle_weights(sigma_el, batch, n, m)
    if init is None:
        u = _msd_ls_flat(pos, az, el)
    else:
        u = np.broadcast_to(np.asarray(init, dtype=np.float64), batch + (3,)).reshape(n, 3).copy()

    cost = _cost(pos, az, el, u, w_az, w_el)
    iters = np.zeros(n, dtype=np.int64)
    active = np.ones(n, dtype=bool)
    for _ in range(int(max_iter)):
        idx = np.flatnonzero(active)
        if idx.size == 0:
            break
        iters[idx] += 1
        args = (pos[idx], az[idx], el[idx])
        ws = (w_az[idx], w_el[idx])
        step = _gn_step(*args, u[idx], *ws)
        alpha, cand, cand_cost, worse = _halve_steps(
            args, ws, u[idx], cost[idx], step, max_halvings)
        take = ~worse
        u[idx[take]] = cand[take]
        cost[idx[take]] = cand_cost[take]
        rng = np.mean(np.linalg.norm(pos[idx] - u[idx][:, None, :], axis=-1), axis=-1)
        small = alpha * np.linalg.norm(step, axis=-1) <= tol * rng
        active[idx[small | worse]] = False
    return MLEResult(u.reshape(batch + (3,)), iters.reshape(batch))
