"""Monte Carlo geometry of the paper's Section V (Shi et al., 3-D AOA).

Angle convention (fixed by the project, as printed in the paper's `angle1`,
`angle2`): the bearing points from the SOURCE u_0 to UAV m,

    theta_m = atan2(y_m - y_0, x_m - x_0)                 in (-pi, pi]
    phi_m   = atan2(z_m - z_0, ||(x_m - x_0, y_m - y_0)||) in [-pi/2, pi/2]

so that u_m = u_0 + d_m [cos phi cos theta, cos phi sin theta, sin phi].
The opposite bearing (UAV toward source, theta + pi and -phi) defines the
same two planes, so the plane-based estimators do not depend on the choice.

Noise is real, zero-mean Gaussian (the paper writes "CN"; angles are real).
"""

from dataclasses import dataclass

import numpy as np

__all__ = ["Scenario", "paper_scenario", "true_angles", "wrap_angle"]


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
        clipped to [-pi/2, pi/2] only if the scenario was built with
        ``clip_elevation=True``.
    true_azimuth, true_elevation : ndarray, shape (trials, m)
    source : ndarray, shape (trials, 3)
    sigma_az, sigma_el : float
        Noise standard deviations in radians.
    """

    positions: np.ndarray
    azimuth: np.ndarray
    elevation: np.ndarray
    true_azimuth: np.ndarray
    true_elevation: np.ndarray
    source: np.ndarray
    sigma_az: float
    sigma_el: float

    @property
    def sigma(self):
        """``(sigma_az, sigma_el)``: standard deviations, radians, as the
        ``sigma`` argument of the library, the CRLB and the baselines."""
        return (self.sigma_az, self.sigma_el)


def _db_to_sigma(sigma2_db):
    # The paper quotes the variance in dB of rad^2: sigma^2 = 10^(dB/10).
    return float(np.sqrt(10.0 ** (float(sigma2_db) / 10.0)))


def paper_scenario(trials, m=20, sigma2_db=-20.0, cube=50.0, source=(0.0, 0.0, 0.0),
                   rng=None, sigma2_az_db=None, sigma2_el_db=None,
                   clip_elevation=True):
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
    clip_elevation : bool
        Noisy elevation can leave [-pi/2, pi/2] when the true elevation is
        near the pole or the noise is large (at 0 dB, sigma = 1 rad). The C
        core rejects |el| > pi/2, so by default it is clipped. With False the
        elevation is left unwrapped: it is *not* folded back, because folding
        would also flip the azimuth and change the noise model.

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
    elevation = true_el + sigma_el * rng.standard_normal((trials, m))
    if clip_elevation:
        elevation = np.clip(elevation, -0.5 * np.pi, 0.5 * np.pi)

    return Scenario(positions=positions, azimuth=azimuth, elevation=elevation,
                    true_azimuth=true_az, true_elevation=true_el, source=src,
                    sigma_az=sigma_az, sigma_el=sigma_el)
