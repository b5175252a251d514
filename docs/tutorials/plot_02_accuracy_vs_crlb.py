"""
Accuracy against the Cramér-Rao bound, by Monte Carlo
=====================================================

How close does each estimator come to the best any unbiased estimator can
do?  We draw many random swarms and noisy bearings, solve them all in one
batched call per estimator, and compare the mean squared error with the
trace of the Cramér-Rao lower bound (CRLB) computed for each trial's own
geometry.  This is the paper's scenario (M = 20 UAVs uniform in a 50 m
cube around the emitter, equal noise on both angles), at a smaller number
of trials than ``python -m pyaoa reproduce`` uses.
"""

import matplotlib.pyplot as plt
import numpy as np

import pyaoa

rng = np.random.default_rng(7)
M, TRIALS = 20, 2000
SIGMA2_DB = np.array([-40, -35, -30, -25, -20, -15])

# %%
# The bound
# ---------
# With bearings from the emitter u0 to UAV m, d = u_m - u0, horizontal
# range h and range r, the gradients of the two angles with respect to
# u0 are g_az = [d_y, -d_x, 0] / h^2 and g_el = [d_x d_z, d_y d_z, -h^2] /
# (h r^2).  With independent noise of variance s^2 on each angle, the
# Fisher information is J = sum_m (g_az g_az^T + g_el g_el^T) / s^2 and
# the CRLB on the position's mean squared error is trace(J^-1).


def crlb_trace(pos, src, sigma):
    d = pos - src[..., None, :]
    h2 = d[..., 0] ** 2 + d[..., 1] ** 2
    r2 = h2 + d[..., 2] ** 2
    h = np.sqrt(h2)
    g_az = np.stack([d[..., 1], -d[..., 0], np.zeros_like(h)], -1) / h2[..., None]
    g_el = np.stack([d[..., 0] * d[..., 2], d[..., 1] * d[..., 2], -h2], -1) / (h * r2)[..., None]
    fisher = (np.einsum("...mi,...mj->...ij", g_az, g_az)
              + np.einsum("...mi,...mj->...ij", g_el, g_el)) / sigma**2
    return np.trace(np.linalg.inv(fisher), axis1=-2, axis2=-1)


# %%
# The trials
# ----------
# One batch per noise level: ``positions`` of shape (TRIALS, M, 3) and
# angles of shape (TRIALS, M).  Each estimator runs the C core over the
# whole batch in one call.
def bearings(pos, src):
    d = pos - src[:, None, :]
    return np.arctan2(d[..., 1], d[..., 0]), np.arctan2(d[..., 2], np.hypot(d[..., 0], d[..., 1]))


src = np.zeros((TRIALS, 3))
results = {"MSD-LS": [], "MSD-WLS, P = 1": [], "CIS, K = 3": [], "CRLB": []}
for db in SIGMA2_DB:
    sigma = np.sqrt(10 ** (db / 10))
    pos = rng.uniform(-25, 25, (TRIALS, M, 3))
    az, el = bearings(pos, src)
    az = az + sigma * rng.standard_normal(az.shape)
    el = el + sigma * rng.standard_normal(el.shape)
    fixes = {"MSD-LS": pyaoa.msd_ls(pos, az, el, on_error="nan"),
             "MSD-WLS, P = 1": pyaoa.msd_wls(pos, az, el, sigma=sigma, on_error="nan"),
             "CIS, K = 3": pyaoa.cis(pos, az, el, iterations=3, on_error="nan")}
    for name, r in fixes.items():
        sq = np.sum((r.position - src) ** 2, axis=-1)
        results[name].append((np.nanmean(sq), np.nanstd(sq) / np.sqrt(np.sum(r.ok)),
                              int(np.sum(~r.ok))))
    results["CRLB"].append((np.mean(crlb_trace(pos, src[0], sigma)), 0.0, 0))

# %%
# The numbers
# -----------
# MSE and bound in dB (10 log10 of m^2).  The error bar is one standard
# error of the mean of the squared errors; at high noise the squared errors
# have heavy tails, so read it as a lower bound on the uncertainty there.
print("sigma^2 (dB)   " + "   ".join(f"{k:>15s}" for k in results))
for i, db in enumerate(SIGMA2_DB):
    cells = [f"{10 * np.log10(m):8.2f} ±{10 / np.log(10) * se / m:4.2f}"
             for m, se, _ in (results[k][i] for k in results)]
    print(f"{db:12d}   " + "   ".join(f"{c:>15s}" for c in cells))
failed = {k: sum(v[2] for v in results[k]) for k in results if k != "CRLB"}
print("failed cases (status != 0):", failed)

# %%
# The figure
# ----------
fig, ax = plt.subplots(figsize=(3.5, 2.6), layout="constrained")
styles = {"MSD-LS": ("o", "-"), "MSD-WLS, P = 1": ("s", "--"),
          "CIS, K = 3": ("^", ":"), "CRLB": ("", "-")}
for name, rows in results.items():
    mse = np.array([m for m, _, _ in rows])
    marker, ls = styles[name]
    ax.plot(SIGMA2_DB, 10 * np.log10(mse), marker=marker, ls=ls, color="k",
            lw=1.5 if name == "CRLB" else 1, ms=4, mfc="white", label=name)
ax.set_xlabel("angle noise variance sigma² (dB rad²)")
ax.set_ylabel("MSE (dB m²)")
ax.legend(fontsize=7)
ax.grid(alpha=0.3)

# %%
# MSD-WLS sits on the bound at low noise; MSD-LS pays a few dB for weighting
# every plane alike; CIS's iterations move the estimate away from the
# least-squares point (the report in the documentation explains why).
