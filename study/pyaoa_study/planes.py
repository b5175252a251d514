"""The unit-normal plane system shared by the NumPy baselines.

Each bearing (theta_m, phi_m) of UAV m gives two planes through the UAV that
contain the source (the paper's `a_thetai` .. `b_phii`).  Turning a bearing
round (UAV -> source: theta + pi, -phi) only negates the azimuth plane's
normal and leaves the elevation plane's unchanged, so everything built from
these planes by least squares is the same for either convention, UAV by UAV.
"""

import numpy as np

__all__ = ["as_batch", "lstsq", "unit_normal_system", "msd_ls_flat", "msd_ls"]



def as_batch(positions, azimuth, elevation):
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


def lstsq(a, b):
    """Batched least squares min ||a x - b|| via QR (a: (B, n, 3), b: (B, n)).

    QR instead of normal equations: the tan-form rows of the conventional LS
    can be huge (theta near +-pi/2), and A^T A would square the conditioning.
    """
    q, r = np.linalg.qr(a)
    qtb = np.einsum("bni,bn->bi", q, b)
    return np.linalg.solve(r, qtb[..., None])[..., 0]


def unit_normal_system(pos, az, el):
    """Paper's unit-normal planes (`a_thetai`..`b_phii`): rows A (B,2M,3), b."""
    st, ct = np.sin(az), np.cos(az)
    sp, cp = np.sin(el), np.cos(el)
    a_az = np.stack([st, -ct, np.zeros_like(st)], axis=-1)
    a_el = np.stack([sp * ct, sp * st, -cp], axis=-1)
    a = np.concatenate([a_az, a_el], axis=-2)
    b = np.einsum("bni,bni->bn", a, np.concatenate([pos, pos], axis=-2))
    return a, b


def msd_ls_flat(pos, az, el):
    a, b = unit_normal_system(pos, az, el)
    return lstsq(a, b)


def msd_ls(positions, azimuth, elevation):
    """MSD-LS of the paper (`AOAl1P1`..`u_est`), NumPy reference version.

    Minimises the sum of squared distances to the 2M unit-normal planes,
    u = (A^T A)^-1 A^T b. Private: the C core provides the public version;
    this one initialises the MLE and BR-PLE and serves tests.

    Returns
    -------
    ndarray, shape (..., 3)
    """
    pos, az, el, batch = as_batch(positions, azimuth, elevation)
    return msd_ls_flat(pos, az, el).reshape(batch + (3,))
