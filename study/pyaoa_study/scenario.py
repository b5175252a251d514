"""Monte Carlo geometry of the paper's Section V (Shi et al., 3-D AOA).

Angle convention (fixed by the project, as printed in the paper's `angle1`,
`angle2`): the bearing points from the SOURCE u_0 to UAV m,

    theta_m = atan2(y_m - y_0, x_m - x_0)                 in (-pi, pi]
    phi_m   = atan2(z_m - z_0, ||(x_m - x_0, y_m - y_0)||) in [-pi/2, pi/2]

so that u_m = u_0 + d_m [cos phi cos theta, cos phi sin theta, sin phi].
The opposite bearing (UAV toward source, theta + pi and -phi) defines the
same two planes, so the plane-based estimators do not depend on the choice.

Noise is real, zero-mean Gaussian (the paper writes "CN"; angles are real),
added to the true angles and not clipped, as in the paper's model: a noisy
elevation past the pole (|phi| > pi/2) is a valid bearing, the same as
(theta + pi, pi - phi), and the core accepts it (|angle| <= 2 pi).
"""

from dataclasses import dataclass

import numpy as np

__all__ = ["ANGLE_LIMIT", "Scenario", "paper_scenario", "true_angles",
           "wrap_angle"]

#: largest |angle| the float64 core accepts (AOA_ANGLE_LIMIT_F64: 2 pi
#: rounded down)
ANGLE_LIMIT = 6.283185307179586


def wrap_angle(angle):
    """Wrap angles to the half-open interval (-pi, pi].

    ``pi - mod(pi - x, 2 pi)`` maps +pi to +pi and -pi to +pi, which is the
    interval the C core and `atan2` agree on.
    """
    angle = np.asarray(angle, dtype=np.float64)
    return np.pi - np.mod(np.pi - angle, 2.0 * np.pi)


def true_angles(positions, source):
    """Noiseless azimuth and elevation of each UAV seen from the source.

    Parameters
    ----------
    positions : array_like, shape (..., M, 3)
        UAV positions u_m.
    source : array_like, shape (..., 3)
        Source position u_0; broadcast against the batch of `positions`.

    Returns
    -------
    azimuth, elevation : ndarray, shape (..., M)
        theta_m = atan2(dy, dx) and phi_m = atan2(dz, hypot(dx, dy)) with
        (dx, dy, dz) = u_m - u_0, in radians (paper `angle1`, `angle2`).
    """
    positions = np.asarray(positions, dtype=np.float64)
    source = np.asarray(source, dtype=np.float64)
    delta = positions - source[..., None, :]
    azimuth = np.arctan2(delta[..., 1], delta[..., 0])
    elevation = np.arctan2(delta[..., 2], np.hypot(delta[..., 0], delta[..., 1]))
    return azimuth, elevation


@dataclass(frozen=True)
class Scenario:
    """One batch of Monte Carlo trials.

    Attributes
    ----------
    positions : ndarray, shape (trials, m, 3)
    azimuth, elevation : ndarray, shape (trials, m)
        Noisy measurements. Azimuth is wrapped to (-pi, pi]. Elevation is
        the true elevation plus the noise, unclipped (it may be past the
        pole), except that a value beyond +-:data:`ANGLE_LIMIT` is wrapped
        to (-pi, pi] (see ``wrapped_elevations``).
    true_azimuth, true_elevation : ndarray, shape (trials, m)
    source : ndarray, shape (trials, 3)
    sigma_az, sigma_el : float
        Noise standard deviations in radians.
    wrapped_elevations : int
        How many noisy elevations were beyond +-2 pi and were wrapped by
        whole turns (the same angle, so the same bearing and noise model).
        It needs |noise| > 3 pi/2, i.e. 4.7 sigma at 0 dB: expected 0.
    """

    positions: np.ndarray
    azimuth: np.ndarray
    elevation: np.ndarray
    true_azimuth: np.ndarray
    true_elevation: np.ndarray
    source: np.ndarray
    sigma_az: float
    sigma_el: float
    wrapped_elevations: int = 0

    @property
    def sigma(self):
        """``(sigma_az, sigma_el)``: standard deviations, radians, as the
        ``sigma`` argument of the library, the CRLB and the baselines."""
        return (self.sigma_az, self.sigma_el)


def _db_to_sigma(sigma2_db):
    # The paper quotes the variance in dB of rad^2: sigma^2 = 10^(dB/10).
    return float(np.sqrt(10.0 ** (float(sigma2_db) / 10.0)))


def _within_limit(elevation):
    """Elevations with |el| beyond the core's bound wrapped by whole turns
    to (-pi, pi], and how many were; the others are left bit for bit.

    A whole turn leaves sin and cos, hence the bearing, its planes and the
    Gaussian noise model (an angle modulo 2 pi) unchanged; it only keeps a
    rare |noise| > 3 pi/2 (large sigma) inside what the core accepts.
    """
    beyond = np.abs(elevation) > ANGLE_LIMIT
    return np.where(beyond, wrap_angle(elevation), elevation), \
        int(np.count_nonzero(beyond))


def paper_scenario(trials, m=20, sigma2_db=-20.0, cube=50.0, source=(0.0, 0.0, 0.0),
                   rng=None, sigma2_az_db=None, sigma2_el_db=None):
    """Draw the paper's Section V geometry and noisy bearings.

    M UAVs are drawn uniformly in a cube of side `cube` centred on the source,
    independently for every trial; each UAV measures azimuth and elevation with
    additive real Gaussian noise of variance 10**(sigma2_db/10) rad^2.

    Parameters
    ----------
    trials : int
        Number of independent trials (batch size).
    m : int
        Number of UAVs per trial (paper: 20).
    sigma2_db : float
        Common noise variance in dB (rad^2). Overridden per angle by
        `sigma2_az_db` / `sigma2_el_db` when those are given.
    cube : float
        Side of the cube (paper: 50).
    source : array_like, shape (3,) or (trials, 3)
        Source position (paper: origin).
    rng : None, int or numpy.random.Generator
        Seed or generator, passed through `numpy.random.default_rng`.
        Draw order: positions, then azimuth noise, then elevation noise.
    sigma2_az_db, sigma2_el_db : float, optional
        Separate variances for azimuth and elevation noise.

    The noisy elevation is not clipped: it leaves [-pi/2, pi/2] when the
    true elevation is near the pole or the noise is large (at 0 dB, sigma =
    1 rad), and stays as drawn (past the pole), which the core accepts; it
    is not folded to (theta + pi, pi - phi) either, which would be the same
    bearing but different numbers.  Only a value beyond +-2 pi is wrapped
    (``Scenario.wrapped_elevations``).

    Returns
    -------
    Scenario
    """
    rng = np.random.default_rng(rng)
    trials, m = int(trials), int(m)
    sigma_az = _db_to_sigma(sigma2_db if sigma2_az_db is None else sigma2_az_db)
    sigma_el = _db_to_sigma(sigma2_db if sigma2_el_db is None else sigma2_el_db)

    src = np.broadcast_to(np.asarray(source, dtype=np.float64), (trials, 3)).copy()
    offsets = rng.uniform(-0.5 * cube, 0.5 * cube, size=(trials, m, 3))
    positions = src[:, None, :] + offsets

    true_az, true_el = true_angles(positions, src)
    azimuth = wrap_angle(true_az + sigma_az * rng.standard_normal((trials, m)))
    elevation, wrapped = _within_limit(
        true_el + sigma_el * rng.standard_normal((trials, m)))

    return Scenario(positions=positions, azimuth=azimuth, elevation=elevation,
                    true_azimuth=true_az, true_elevation=true_el, source=src,
                    sigma_az=sigma_az, sigma_el=sigma_el,
                    wrapped_elevations=wrapped)
