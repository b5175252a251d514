"""
Tracking a moving emitter from single bearings
==============================================

In flight the bearings do not arrive as a snapshot: each UAV's direction
finder reports at its own rate and its own times while the UAV moves, and
the emitter may move too.  :func:`pyaoa.track` runs the C core's tracker
(a nearly-constant-velocity Kalman filter that takes one bearing at a time,
in static memory, with an innovation gate) over the time-sorted bearings of
many independent tracks at once.  Here: four UAVs orbiting at 15 m/s, each
reporting at 5 Hz, an emitter driving at about 12 m/s, 200 Monte Carlo
runs.
"""

import matplotlib.pyplot as plt
import numpy as np

import pyaoa

rng = np.random.default_rng(3)
RUNS, N_UAV, RATE, T_END, SIGMA = 200, 4, 5.0, 60.0, 0.01

# %%
# The scenario
# ------------
# Each UAV flies a circle of 600 m radius at 15 m/s and 120-180 m height,
# reports every 0.2 s starting at its own offset; the bearings of all UAVs
# are merged into one time-sorted stream per run.
per_uav = int(T_END * RATE)
offsets = rng.uniform(0, 1 / RATE, N_UAV)
t = (np.arange(per_uav)[None, :] / RATE + offsets[:, None]).ravel()
uav_id = np.repeat(np.arange(N_UAV), per_uav)
order = np.argsort(t, kind="stable")
t, uav_id = t[order], uav_id[order]
phase = 2 * np.pi * np.arange(N_UAV) / N_UAV
ang = phase[uav_id] + 15.0 / 600.0 * t
uav = np.stack([600 * np.cos(ang), 600 * np.sin(ang),
                120 + 20 * uav_id], axis=-1)                     # (K, 3)
# The emitter drives east at 12 m/s and wanders: its velocity is a random
# walk driven by white acceleration of spectral density Q (m^2/s^3) on each
# axis, exactly the motion model the tracker assumes (the same Q is given
# to it below), drawn independently for every run.
Q = 0.05
dt = np.diff(t, prepend=t[0])
truth = np.empty((RUNS, t.size, 3))
vel = np.empty((RUNS, t.size, 3))
x, v = np.array([-300.0, 50.0, 0.0]), np.array([12.0, 0.0, 0.0])
x, v = np.broadcast_to(x, (RUNS, 3)).copy(), np.broadcast_to(v, (RUNS, 3)).copy()
for k, h in enumerate(dt):
    # the exact discretisation of white acceleration over h
    cov = Q * np.array([[h**3 / 3, h**2 / 2], [h**2 / 2, h]])
    chol = np.linalg.cholesky(cov + 1e-18 * np.eye(2))
    w = rng.standard_normal((RUNS, 3, 2)) @ chol.T
    x, v = x + h * v + w[..., 0], v + w[..., 1]
    truth[:, k], vel[:, k] = x, v
d = truth - uav                                                 # UAV -> emitter
az0 = np.arctan2(d[..., 1], d[..., 0])
el0 = np.arctan2(d[..., 2], np.hypot(d[..., 0], d[..., 1]))
az = az0 + SIGMA * rng.standard_normal(az0.shape)
el = el0 + SIGMA * rng.standard_normal(el0.shape)

# %%
# The tracker, over every run at once
# -----------------------------------
# ``q`` is the white-acceleration spectral density (m^2/s^3): a small value
# for a vehicle that drives straight.  The first ``start`` bearings are
# gathered into an MSD-WLS fix that starts each track; ``pfa`` sets the
# gate.
r = pyaoa.track(np.broadcast_to(t, az.shape), np.broadcast_to(uav, az.shape + (3,)),
                az, el, sigma=SIGMA, q=Q, vel_sigma=20.0, max_dt=2.0,
                pfa=1e-4, start=8, on_error="nan")
ok = r.status == 0
print("bearings used:", f"{100 * ok.mean():.2f} %; gated:",
      f"{100 * (r.status == pyaoa.Status.ERR_GATED).mean():.3f} %")
err = r.state[..., :3] - truth
verr = r.state[..., 3:] - vel
started = np.isfinite(r.state[..., 0])          # from the start fix on
late = t > 10
rmse = np.sqrt(np.mean(np.sum(err[:, late] ** 2, -1), axis=0))
vrmse = np.sqrt(np.mean(np.sum(verr[:, late] ** 2, -1), axis=0))
assert started[:, late].all()
print(f"after 10 s: position RMSE {np.sqrt(np.mean(rmse**2)):.2f} m, "
      f"velocity RMSE {np.sqrt(np.mean(vrmse**2)):.2f} m/s")

# %%
# Is the covariance honest?
# -------------------------
# The normalised estimation error squared (NEES) of the 6-D state should
# average 6 if the filter's covariance matches its real errors.
e6 = np.concatenate([err, verr], axis=-1)
nees = np.einsum("...i,...i->...", e6, np.linalg.solve(r.covariance, e6[..., None])[..., 0])
print(f"mean NEES after 10 s: {np.mean(nees[:, late]):.2f} (6 if consistent; "
      f"{RUNS} runs: the 95 % band of the mean over runs at one time is "
      f"{6 - 1.96 * np.sqrt(12 / RUNS):.2f}-{6 + 1.96 * np.sqrt(12 / RUNS):.2f})")

# %%
# Against a snapshot fix
# ----------------------
# What a user would do without a tracker: every second, take each UAV's
# latest bearing as if all four were simultaneous and solve MSD-WLS.  The
# emitter moves up to 2.4 m between the bearings of one window, and a
# snapshot has no velocity to carry information forward.
win_t, snap_err = [], []
for s in np.arange(2.0, T_END, 1.0):
    idx = [np.flatnonzero((uav_id == u) & (t <= s))[-1] for u in range(N_UAV)]
    fix = pyaoa.msd_wls(uav[idx], az[:, idx], el[:, idx], sigma=SIGMA, on_error="nan")
    win_t.append(s)
    snap_err.append(np.sqrt(np.nanmean(np.sum((fix.position - truth[:, idx[-1]]) ** 2, -1))))
win_t, snap_err = np.array(win_t), np.array(snap_err)
print(f"snapshot MSD-WLS every second: RMSE {np.mean(snap_err[win_t > 10]):.2f} m")

fig, ax = plt.subplots(figsize=(3.5, 2.5), layout="constrained")
ax.plot(t[late], rmse, color="k", lw=1, label="tracker (every bearing)")
ax.plot(win_t, snap_err, "o", color="k", mfc="white", ms=3, label="MSD-WLS snapshot, 1 Hz")
ax.set_yscale("log")
ax.set_xlabel("time (s)")
ax.set_ylabel("position RMSE (m)")
ax.legend(fontsize=7)

# %%
# One bearing at a time
# ---------------------
# In firmware (and in a live Python loop) the same filter runs one bearing
# at a time; :class:`pyaoa.Tracker` holds one track and gives the same
# bits as the batch.
trk = pyaoa.Tracker(q=Q, vel_sigma=20.0, max_dt=2.0, pfa=1e-4)
trk.start(t[7], uav[:8], az[0, :8], el[0, :8], sigma=SIGMA)
for k in range(8, 50):
    trk.update(t[k], uav[k], az[0, k], el[0, k], sigma=SIGMA, on_error="nan")
print("streaming == batch, bit for bit:", trk.state.tobytes() == r.state[0, 49].tobytes())
