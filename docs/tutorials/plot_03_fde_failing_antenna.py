"""
FDE on a swarm with a failing antenna
=====================================

One UAV of ten has a failing direction finder: its bearings are off by
0.3 rad (17 degrees) in both angles, far beyond the 0.01 rad noise of the
others.  A least-squares fit follows the bad bearings; fault detection
and exclusion (FDE) tests the fit's weighted residuals against a
chi-square threshold and, while the test fails, excludes the UAV that
explains most of the misfit.  We measure how often it finds the faulty
UAV, what that does to the error, and how often it excludes a healthy UAV
when nothing is wrong.
"""

import matplotlib.pyplot as plt
import numpy as np

import pyaoa

rng = np.random.default_rng(11)
M, TRIALS, SIGMA, FAULT, BAD = 10, 4000, 0.01, 0.3, 3


def bearings(pos, src):
    d = pos - src[:, None, :]
    return np.arctan2(d[..., 1], d[..., 0]), np.arctan2(d[..., 2], np.hypot(d[..., 0], d[..., 1]))


# UAVs spread 200-400 m from the emitter, 50-150 m up
src = np.zeros((TRIALS, 3))
rho = rng.uniform(200, 400, (TRIALS, M))
phi = rng.uniform(-np.pi, np.pi, (TRIALS, M))
pos = np.stack([rho * np.cos(phi), rho * np.sin(phi), rng.uniform(50, 150, (TRIALS, M))], -1)
az, el = bearings(pos, src)
az = az + SIGMA * rng.standard_normal(az.shape)
el = el + SIGMA * rng.standard_normal(el.shape)
faulty_az, faulty_el = az.copy(), el.copy()
sign = rng.choice([-1.0, 1.0], (TRIALS, 2))
faulty_az[:, BAD] += sign[:, 0] * FAULT
faulty_el[:, BAD] += sign[:, 1] * FAULT

# %%
# The fits
# --------
# ``pfa`` is the false-alarm probability of each test; ``max_exclusions``
# bounds the work (each exclusion is a downdate and a refit, at a fixed
# worst-case cost).
wls = pyaoa.msd_wls(pos, faulty_az, faulty_el, sigma=SIGMA, on_error="nan")
fde = pyaoa.fde(pos, faulty_az, faulty_el, sigma=SIGMA, pfa=1e-3,
                max_exclusions=2, on_error="nan")
clean = pyaoa.fde(pos, az, el, sigma=SIGMA, pfa=1e-3, max_exclusions=2,
                  on_error="nan")


def wilson(k, n, z=1.96):
    """95 % Wilson score interval of a proportion k/n, in percent (it stays
    inside [0, 100] and is not empty at k = 0 or k = n, unlike p +- 2 SE)."""
    p = k / n
    mid = (p + z * z / (2 * n)) / (1 + z * z / n)
    half = z * np.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / (1 + z * z / n)
    return f"{100 * p:.2f} % (95 % interval {100 * (mid - half):.2f}-{100 * (mid + half):.2f} %)"


def rms(r):
    return np.sqrt(np.nanmean(np.sum((r.position - src) ** 2, axis=-1)))


found = fde.excluded[:, BAD]
wrong = fde.excluded.sum(axis=-1) - found
print("faulty UAV excluded in", wilson(found.sum(), TRIALS), "of trials")
print("a healthy UAV excluded as well in", wilson((wrong > 0).sum(), TRIALS))
print(f"fit still failing its test (AOA_ERR_UNTRUSTED): "
      f"{100 * (fde.status == pyaoa.Status.ERR_UNTRUSTED).mean():.2f} % of trials")
print(f"RMS error: MSD-WLS on all UAVs {rms(wls):.2f} m, FDE {rms(fde):.2f} m, "
      f"FDE without the fault {rms(clean):.2f} m")
print("no fault: a UAV excluded in", wilson((clean.n_excluded > 0).sum(), TRIALS),
      "of trials (the test was asked for 0.1 %)")

# %%
# The errors
# ----------
fig, ax = plt.subplots(figsize=(3.5, 2.4), layout="constrained")
bins = np.logspace(-1, 2.5, 50)
for r, label, ls in ((wls, "MSD-WLS, all UAVs", "-"), (fde, "FDE", "--"),
                     (clean, "FDE, no fault", ":")):
    err = np.linalg.norm(r.position - src, axis=-1)
    ax.hist(err[np.isfinite(err)], bins=bins, histtype="step", color="k",
            ls=ls, label=label)
ax.set_xscale("log")
ax.set_xlabel("position error (m)")
ax.set_ylabel("trials")
ax.legend(fontsize=7)

# %%
# What it cannot see
# ------------------
# A residual test sees only the part of a fault that the fit does not
# absorb.  A UAV whose bearings the fit depends on most (high leverage,
# e.g. the one nearest the emitter) can pull the fit toward its fault and
# keep its residual small; faults on one angle only are seen less often
# than faults on both.  The integrity section of the reproduction report
# measures these limits on the paper's geometry.
