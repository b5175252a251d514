"""Reference (baseline) estimators for 3-D AOA localisation, in NumPy.

All functions take ``positions`` (..., M, 3), ``azimuth`` and ``elevation``
(..., M) in radians, and are vectorised over the leading batch dimensions:
no Python loop runs over cases, only over iterations.

Bearing convention: the project's is source -> UAV (see
:mod:`pyaoa_study.scenario`), but every baseline here also accepts the
opposite one (UAV -> source: theta + pi, -phi).  The conventional LS and
BR-PLE see a bearing only through its two planes, which are the same for
both conventions (see :mod:`pyaoa_study.planes`): they accept either, and
even a mixture, UAV by UAV, with the same estimate to rounding.  The MLE
depends on the direction; :func:`mle` detects the convention, and flags
(``status``, NaN position) what it cannot explain.

The estimators are those the paper (Shi et al.) compares against in Fig. 3
but only cites; the equations here are our reading of the cited works and are
documented as such.
"""

from typing import NamedTuple

import numpy as np

from .mle import MLEResult, MLEStatus, mle
from .planes import as_batch, lstsq, msd_ls, msd_ls_flat, unit_normal_system
from .sigmas import angle_sigmas

__all__ = ["conventional_ls", "br_ple", "mle", "BRPLEResult", "MLEResult",
           "MLEStatus"]

#: the private name the tests know MSD-LS by (the public one is pyaoa.msd_ls)
_msd_ls = msd_ls


def _sigma_ratio2(sigma, batch, n, m, sigma_az, sigma_el):
    """kappa = sigma_az^2 / sigma_el^2, a float or (n, m): only the ratio
    matters to the PLE weights and Omega."""
    pair = angle_sigmas(sigma, len(batch) + 2, sigma_az=sigma_az,
                        sigma_el=sigma_el, where="br_ple")
    if pair is None:
        return 1.0
    s_az, s_el = pair
    kappa = np.square(s_az / s_el)
    if kappa.ndim == 0:
        return float(kappa)
    return np.broadcast_to(kappa, batch + (m,)).reshape(n, m)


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
    +-pi/2 gives tan(ph) ~ 1.6e16 and a row that swamps all others (when the
    study clipped noisy elevations to +-pi/2, this estimator's MSE exploded
    to ~290 dB at sigma^2 >= -10 dB; ``paper_scenario`` no longer clips).
    An elevation past the pole is fine: tan has period pi, so (th, ph) and
    the same bearing folded, (th + pi, pi - ph), give the same two rows.
    That is the literal method, so it is not patched here.

    Bearing convention: either, and any mixture UAV by UAV: turning a
    bearing round (theta + pi, -phi) leaves tan(theta), tan(phi) cos(theta)
    and tan(phi) sin(theta), hence both rows, unchanged (to rounding). No
    status is needed: the input cannot be inconsistent in its convention.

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
    Shi, Li, Wu, Yan and Shu, "Low-Complexity Three-Dimensional AOA-Cross
    Geometric Center Localization Methods via Multi-UAV Network", Drones
    2023, 7(5), 318, doi:10.3390/drones7050318, eqs. `plane1`, `plane2`.
    """
    pos, az, el, batch = as_batch(positions, azimuth, elevation)
    tt, tp = np.tan(az), np.tan(el)
    ct, st = np.cos(az), np.sin(az)
    row_az = np.stack([tt, -np.ones_like(tt), np.zeros_like(tt)], axis=-1)
    row_el = np.stack([tp * ct, tp * st, -np.ones_like(tp)], axis=-1)
    a = np.concatenate([row_az, row_el], axis=-2)
    b = np.einsum("bni,bni->bn", a, np.concatenate([pos, pos], axis=-2))
    return lstsq(a, b).reshape(batch + (3,))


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
    a, b = unit_normal_system(pos, az, el)
    w, _, _ = _ple_weights(pos, est, kappa)
    sw = np.sqrt(w)
    u = lstsq(a * sw[..., None], b * sw)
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


def br_ple(positions, azimuth, elevation, sigma=None, *, fallback_tol=1e-3,
           outlier_chi2=25.0, sigma_az=None, sigma_el=None):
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

    Bearing convention: either, and any mixture UAV by UAV. Turning a
    bearing round negates its azimuth row (and that row's noise terms) and
    leaves its elevation row unchanged; every stage uses the rows through
    squares and outer products only, so the estimate and ``fallback`` are
    the same to rounding: no convention status is needed.

    Parameters
    ----------
    positions : array_like, shape (..., M, 3)
    azimuth, elevation : array_like, shape (..., M)
    sigma : float or array_like, shape (..., 2) or (..., M, 2), optional
        Angle-noise standard deviation, radians (not a variance): a scalar,
        one ``(sigma_az, sigma_el)`` pair per case, or one per UAV (as many
        dimensions as the batch plus two); see :mod:`pyaoa_study.sigmas`.
        Only the ratio sigma_az / sigma_el is used (weights and Omega scale
        together); default equal. ``sigma_az=``/``sigma_el=``: deprecated
        spelling.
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
    pos, az, el, batch = as_batch(positions, azimuth, elevation)
    kappa = _sigma_ratio2(sigma, batch, az.shape[0], az.shape[1], sigma_az,
                          sigma_el)
    first = msd_ls_flat(pos, az, el)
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
