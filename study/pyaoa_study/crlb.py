"""Cramer-Rao lower bound for 3-D AOA localisation, derived from the model.

The paper's printed bound (label `CRLB`) has typos (the variances multiply
where they should divide and some entries carry cos^2 phi twice), so it is
not used. Instead, with independent Gaussian noise on theta_m and phi_m,

    J(u_0) = sum_m  g_theta,m g_theta,m^T / sigma_az^2
                  + g_phi,m   g_phi,m^T   / sigma_el^2,

where g are the gradients of theta_m and phi_m with respect to u_0. With
(dx, dy, dz) = u_m - u_0, rho_m = hypot(dx, dy) and d_m = ||u_m - u_0||:

    g_theta = [ dy, -dx, 0 ] / rho^2          = a_theta / (d cos phi)
    g_phi   = [ dz dx / rho, dz dy / rho, -rho ] / d^2 = a_phi / d

(a_theta, a_phi are the paper's unit plane normals `a_thetai`, `a_phii`).
The bound on any unbiased estimator's covariance is J^-1 and its trace bounds
the MSE.
"""

import numpy as np

from .sigmas import angle_sigmas

__all__ = ["angles_jacobian", "fisher_information", "crlb", "crlb_trace",
           "crlb_uav_trace"]


def angles_jacobian(positions, source):
    """Analytic Jacobian of (theta_m, phi_m) with respect to the source.

    Parameters
    ----------
    positions : array_like, shape (..., M, 3)
    source : array_like, shape (..., 3)

    Returns
    -------
    ndarray, shape (..., M, 2, 3)
        ``[..., m, 0, :]`` is d theta_m / d u_0 and ``[..., m, 1, :]`` is
        d phi_m / d u_0. Undefined (inf/nan) for a UAV directly above or
        below the source (rho = 0), where the azimuth itself is undefined.
    """
    positions = np.asarray(positions, dtype=np.float64)
    source = np.asarray(source, dtype=np.float64)
    delta = positions - source[..., None, :]
    dx, dy, dz = delta[..., 0], delta[..., 1], delta[..., 2]
    rho2 = dx * dx + dy * dy
    rho = np.sqrt(rho2)
    d2 = rho2 + dz * dz

    jac = np.empty(delta.shape[:-1] + (2, 3))
    # Moving the source by +du moves the relative vector by -du, hence signs.
    jac[..., 0, 0] = dy / rho2
    jac[..., 0, 1] = -dx / rho2
    jac[..., 0, 2] = 0.0
    jac[..., 1, 0] = dz * dx / (rho * d2)
    jac[..., 1, 1] = dz * dy / (rho * d2)
    jac[..., 1, 2] = -rho / d2
    return jac


def fisher_information(positions, source, sigma=None, *legacy, sigma_az=None,
                       sigma_el=None):
    """Fisher information of the source position from M bearing pairs.

    Parameters
    ----------
    positions : array_like, shape (..., M, 3)
    source : array_like, shape (..., 3)
    sigma : float or array_like, shape (..., 2) or (..., M, 2)
        Angle-noise standard deviation, radians (not a variance): a scalar
        (azimuth and elevation equal), one ``(sigma_az, sigma_el)`` pair per
        case, or one pair per UAV (as many dimensions as the batch plus
        two, like ``positions`` with the full batch); see
        :mod:`pyaoa_study.sigmas`.  ``sigma_az=``/``sigma_el=`` (or two
        positional values) are the deprecated spelling, kept for one release.

    Returns
    -------
    ndarray, shape (..., 3, 3)
    """
    jac = angles_jacobian(positions, source)
    ndim = max(np.ndim(positions), np.ndim(source) + 1)  # batch + (M, 3)
    s_az, s_el = angle_sigmas(sigma, ndim, legacy=legacy,
                              sigma_az=sigma_az, sigma_el=sigma_el,
                              where="fisher_information", required=True)
    w_az = np.broadcast_to(1.0 / np.square(s_az), jac.shape[:-2])
    w_el = np.broadcast_to(1.0 / np.square(s_el), jac.shape[:-2])
    g_az, g_el = jac[..., 0, :], jac[..., 1, :]
    return (np.einsum("...mi,...mj,...m->...ij", g_az, g_az, w_az)
            + np.einsum("...mi,...mj,...m->...ij", g_el, g_el, w_el))


def crlb(positions, source, sigma=None, *legacy, sigma_az=None, sigma_el=None):
    """CRLB on the covariance of an unbiased source-position estimate.

    Parameters: as :func:`fisher_information` (``sigma``: angle-noise
    standard deviation, radians; scalar, (..., 2) or per UAV (..., M, 2)).

    Returns
    -------
    ndarray, shape (..., 3, 3)
        ``inv(fisher_information(...))``, in squared position units.
    """
    return np.linalg.inv(fisher_information(positions, source, sigma, *legacy,
                                            sigma_az=sigma_az, sigma_el=sigma_el))


def crlb_trace(positions, source, sigma=None, *legacy, sigma_az=None,
               sigma_el=None):
    """Bound on the MSE E||u_hat - u_0||^2: trace of the CRLB, shape (...,).

    Parameters: as :func:`fisher_information` (``sigma``: angle-noise
    standard deviation, radians; scalar, (..., 2) or per UAV (..., M, 2)).
    """
    return np.trace(crlb(positions, source, sigma, *legacy, sigma_az=sigma_az,
                         sigma_el=sigma_el), axis1=-2, axis2=-1)



def crlb_uav_trace(positions, source, sigma, position_sigma=None, keep=None):
    """Trace of the CRLB with UAV positions as Gaussian nuisance parameters
    and an optional subset of the UAVs, shape (...,).

    ``sigma`` as :func:`fisher_information` (radians; scalar, (..., 2) or
    per UAV (..., M, 2)); ``position_sigma`` None or each UAV's position
    standard deviation per axis, scalar or (..., M): integrating the
    positions out turns UAV m's 2x2 angle block into R_m + s_m^2 J_m J_m^T,
    diagonal here since the azimuth and elevation gradients are orthogonal
    (its variances grow by s_m^2 |g|^2); ``keep`` None or a (..., M) mask
    of the UAVs used (1 kept, 0 left out: the clairvoyant bound of the
    healthy UAVs).
    """
    jac = angles_jacobian(positions, source)
    ndim = max(np.ndim(positions), np.ndim(source) + 1)
    s_az, s_el = angle_sigmas(sigma, ndim, where="crlb_uav_trace",
                              required=True)
    g_az, g_el = jac[..., 0, :], jac[..., 1, :]
    v_az = np.square(s_az)
    v_el = np.square(s_el)
    if position_sigma is not None:
        s2 = np.square(position_sigma)
        v_az = v_az + s2 * np.einsum("...mi,...mi->...m", g_az, g_az)
        v_el = v_el + s2 * np.einsum("...mi,...mi->...m", g_el, g_el)
    w_az = np.broadcast_to(1.0 / v_az, jac.shape[:-2])
    w_el = np.broadcast_to(1.0 / v_el, jac.shape[:-2])
    if keep is not None:
        w_az, w_el = w_az * keep, w_el * keep
    fim = (np.einsum("...mi,...mj,...m->...ij", g_az, g_az, w_az)
           + np.einsum("...mi,...mj,...m->...ij", g_el, g_el, w_el))
    return np.trace(np.linalg.inv(fim), axis1=-2, axis2=-1)
