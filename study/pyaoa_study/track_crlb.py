"""Posterior Cramer-Rao bound of tracking an emitter from single bearings.

Tichavsky, Muravchik and Nehorai, "Posterior Cramer-Rao bounds for
discrete-time nonlinear filtering", IEEE Trans. Signal Processing 46(5),
1386-1396, 1998: for x_{k+1} = F_k x_k + w_k (w_k ~ N(0, Q_k)) and
measurements z_k = h_k(x_k) + v_k (v_k ~ N(0, R_k)), the Fisher
information J_k of the state at step k (the PCRLB is J_k^-1) follows

    J_{k+1} = (Q_k + F_k J_k^-1 F_k^T)^-1 + E[ H_{k+1}^T R^-1 H_{k+1} ],

H the Jacobian of h at the true state, the expectation over the true
states' distribution (the paper's D22 term: linear-Gaussian dynamics make
D11, D12, D21 constant).  Here (the tracker's model, ``include/aoa3d.h``,
"Tracking a moving emitter"):

* state ``(x, y, z, vx, vy, vz)``; F = [I, dt I; 0, I];
  Q = q [dt^3/3 I, dt^2/2 I; dt^2/2 I, dt I] (white acceleration of
  spectral density q per axis; q = 0: no process noise);
* one measurement per bearing: azimuth atan2(dy, dx) and elevation
  atan2(dz, hypot(dx, dy)) of ``emitter - UAV``, independent Gaussian
  noise sigma on each.  Their gradients with respect to the emitter's
  position are ``[-dy, dx, 0] / h^2`` and ``[-dx dz, -dy dz, h^2] / (h d^2)``
  (h the horizontal, d the 3-D range); the velocity does not enter.
  Several bearings at one time are several updates with dt = 0.
* The expectation: :func:`pcrlb` takes N true trajectories (N, K, 6) and
  averages the measurement information over them (the Monte Carlo
  estimate of E[.]); one trajectory gives the bound along that path.

The recursion is run in covariance form, which needs no inverse of an
ill-conditioned J (a velocity prior of 1e-6 m/s for a static emitter):
P^- = F P F^T + Q, then P = P^- - P^- G^T (G P^- G^T + I)^-1 G P^-, where
G^T G is the step's (averaged) information matrix; this is
P = ((P^-)^-1 + G^T G)^-1 exactly (the matrix inversion lemma).

The prior J_0, at the tracker's start: the tracker gathers the first
``n_start`` bearings into one MSD-WLS fix (taken as simultaneous) and
starts at the time of the last of them with the velocity 0, sigma
``vel_sigma`` per axis, uncorrelated with the position.  The bound starts
there likewise: the position information of those ``n_start`` bearings at
the true positions (their Fisher information, the inverse of the snapshot
CRLB of :mod:`pyaoa_study.crlb`), the velocity information
``1 / vel_sigma^2`` per axis, no cross term (:func:`start_information`).
"""

from __future__ import annotations

import numpy as np

__all__ = ["ncv_transition", "ncv_noise", "bearing_gradients",
           "bearing_information", "start_information", "pcrlb",
           "pcrlb_from_info",
           "riccati_step"]


def ncv_transition(dt: float) -> np.ndarray:
    """F (6, 6) of the nearly-constant-velocity model over ``dt``."""
    F = np.eye(6)
    F[:3, 3:] = dt * np.eye(3)
    return F


def ncv_noise(dt: float, q: float) -> np.ndarray:
    """Q (6, 6): white acceleration of density ``q`` per axis over ``dt``."""
    Q = np.zeros((6, 6))
    i3 = np.eye(3)
    Q[:3, :3] = q * dt ** 3 / 3.0 * i3
    Q[:3, 3:] = Q[3:, :3] = q * dt ** 2 / 2.0 * i3
    Q[3:, 3:] = q * dt * i3
    return Q


def bearing_gradients(uav_pos, emitter) -> np.ndarray:
    """Gradients of (azimuth, elevation) of ``emitter - uav_pos`` with
    respect to the emitter's position: ``(..., 2, 3)``."""
    d = np.asarray(emitter, np.float64) - np.asarray(uav_pos, np.float64)
    dx, dy, dz = d[..., 0], d[..., 1], d[..., 2]
    h2 = dx * dx + dy * dy
    h = np.sqrt(h2)
    d2 = h2 + dz * dz
    g = np.empty(d.shape[:-1] + (2, 3))
    g[..., 0, 0] = -dy / h2
    g[..., 0, 1] = dx / h2
    g[..., 0, 2] = 0.0
    g[..., 1, 0] = -dx * dz / (h * d2)
    g[..., 1, 1] = -dy * dz / (h * d2)
    g[..., 1, 2] = h / d2
    return g


def bearing_information(uav_pos, emitter, sigma) -> np.ndarray:
    """The position's Fisher information ``(..., 3, 3)`` from one bearing
    with noise ``sigma`` (rad, both angles; broadcast to ``(...)``)."""
    g = bearing_gradients(uav_pos, emitter)
    s2 = np.asarray(sigma, np.float64) ** 2
    return np.einsum("...ki,...kj->...ij", g, g) / s2[..., None, None]


def start_information(uav_pos, emitter, sigma, vel_sigma: float) -> np.ndarray:
    """J_0 (6, 6): the position information of the bootstrap's bearings
    ``uav_pos (M, 3)`` at the emitter's true positions ``emitter (M, 3)``
    (or (N, M, 3): averaged over N paths), and ``1 / vel_sigma^2`` per
    velocity axis."""
    info = bearing_information(uav_pos, emitter, sigma)   # (..., M, 3, 3)
    info = info.sum(axis=-3)
    if info.ndim == 3:
        info = info.mean(axis=0)
    J = np.zeros((6, 6))
    J[:3, :3] = info
    J[3:, 3:] = np.eye(3) / vel_sigma ** 2
    return J


def _factor(M3: np.ndarray) -> np.ndarray:
    """G (r, 3) with G^T G = M3 (symmetric positive semi-definite)."""
    w, V = np.linalg.eigh(0.5 * (M3 + M3.T))
    keep = w > w.max() * 1e-14 if w.max() > 0 else np.zeros(3, bool)
    return (np.sqrt(w[keep])[:, None] * V[:, keep].T)


def riccati_step(P: np.ndarray, dt: float, q: float,
                 info3: np.ndarray) -> np.ndarray:
    """One step of the recursion in covariance form: predict ``P`` over
    ``dt`` with density ``q``, then add the position information
    ``info3 (3, 3)``.  Returns the new bound P (6, 6)."""
    F = ncv_transition(dt)
    Pm = F @ P @ F.T + ncv_noise(dt, q)
    G3 = _factor(info3)
    if G3.shape[0] == 0:
        return 0.5 * (Pm + Pm.T)
    G = np.zeros((G3.shape[0], 6))
    G[:, :3] = G3
    PG = Pm @ G.T
    S = G @ PG + np.eye(G.shape[0])
    P = Pm - PG @ np.linalg.solve(S, PG.T)
    return 0.5 * (P + P.T)


def pcrlb(times, uav_pos, truth, sigma, *, q: float, vel_sigma: float,
          n_start: int) -> np.ndarray:
    """The PCRLB P_k (K, 6, 6) after each bearing (NaN before the start).

    Parameters
    ----------
    times : (K,) non-decreasing
    uav_pos : (K, 3)
    truth : (K, 6) or (N, K, 6)
        The true states at the bearings' times; N paths: the measurement
        information is averaged over them (E[.] of the recursion).
    sigma : float or (K,)
        Each bearing's angle sigma, rad (both angles).
    q : float
        The model's white-acceleration density (the truth's, for a bound).
    vel_sigma : float
        The tracker's velocity prior at the start.
    n_start : int
        The bootstrap's bearing count: J_0 from bearings 0..n_start-1,
        the bound starts at bearing n_start - 1.
    """
    times = np.asarray(times, np.float64)
    uav_pos = np.asarray(uav_pos, np.float64)
    truth = np.asarray(truth, np.float64)
    K = times.size
    sig = np.broadcast_to(np.asarray(sigma, np.float64), (K,))
    paths = truth if truth.ndim == 3 else truth[None]
    info = bearing_information(uav_pos[None], paths[..., :3], sig[None])
    return pcrlb_from_info(times, info.mean(axis=0), q=q,
                           vel_sigma=vel_sigma, n_start=n_start)


def pcrlb_from_info(times, info, *, q: float, vel_sigma: float,
                    n_start: int) -> np.ndarray:
    """:func:`pcrlb` from each bearing's (averaged) position information
    ``info (K, 3, 3)``: the Monte Carlo sums can be gathered run by run."""
    times = np.asarray(times, np.float64)
    info = np.asarray(info, np.float64)
    K = times.size
    if not 1 <= n_start <= K:
        raise ValueError(f"n_start must be 1..{K}, got {n_start}")
    out = np.full((K, 6, 6), np.nan)
    # J0 is block diagonal: invert the blocks (the velocity one exactly)
    P = np.zeros((6, 6))
    P[:3, :3] = np.linalg.inv(info[:n_start].sum(axis=0))
    P[3:, 3:] = np.eye(3) * vel_sigma ** 2
    k0 = n_start - 1
    out[k0] = P
    for k in range(k0 + 1, K):
        P = riccati_step(P, times[k] - times[k - 1], q, info[k])
        out[k] = P
    return out
