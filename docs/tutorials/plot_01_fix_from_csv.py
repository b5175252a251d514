"""
A fix from a CSV of bearings
============================

The package ships a small measurement file: six UAVs, their positions
(metres, x east, y north, z up) and the azimuth and elevation each measured
of the direction from the emitter to itself, with 0.2 degrees of noise.
We read it, locate the emitter with three estimators, and look at the
covariance MSD-WLS returns.
"""

# %%
# Read the file
# -------------
# ``python -m pyaoa locate FILE`` does all of this from the command line;
# here the same file is read with NumPy.  The header comment says where the
# emitter really is.
from importlib.resources import files

import matplotlib.pyplot as plt
import numpy as np

import pyaoa

text = (files("pyaoa") / "data" / "example.csv").read_text()
print("\n".join(line for line in text.splitlines() if line.startswith("#")))
table = [line for line in text.splitlines() if not line.startswith("#")]
rows = np.genfromtxt(table, delimiter=",", names=True)
pos = np.column_stack([rows["x"], rows["y"], rows["z"]])
az, el = rows["azimuth"], rows["elevation"]
truth = np.array([120.0, -45.0, 10.0])

# %%
# Three estimates
# ---------------
# MSD-LS is the closed-form least-squares point of the 2M bearing planes;
# MSD-WLS reweights each plane by its expected error (which grows with the
# range) and returns a covariance; FDE adds a chi-square test of the
# residuals and would exclude a UAV whose bearing does not fit.  The
# sigma we give is the file's noise, in radians.
sigma = np.deg2rad(0.2)
ls = pyaoa.msd_ls(pos, az, el)
wls = pyaoa.msd_wls(pos, az, el, sigma=sigma)
fde = pyaoa.fde(pos, az, el, sigma=sigma, max_exclusions=1)
for name, r in (("MSD-LS", ls), ("MSD-WLS", wls), ("FDE", fde)):
    err = np.linalg.norm(r.position - truth)
    print(f"{name:8s} {np.round(r.position, 2)}  error {err:.2f} m")
print("FDE excluded", int(fde.n_excluded), "UAVs; statistic",
      f"{float(fde.statistic):.2f} against the threshold {float(fde.threshold):.2f}")

# %%
# How much to trust it
# --------------------
# The covariance is in square metres; its square roots are the 1-sigma
# errors per axis.  The error we actually made should be of that size.
std = np.sqrt(np.diag(wls.covariance))
print("1-sigma per axis (m):", np.round(std, 2))
print("actual error   (m):", np.round(wls.position - truth, 2))
nees = (wls.position - truth) @ np.linalg.solve(wls.covariance, wls.position - truth)
print(f"normalised error squared: {nees:.2f} (chi-square, 3 degrees of freedom: mean 3)")

# %%
# The geometry, seen from above
# -----------------------------
# Left: each bearing drawn from its UAV back toward the emitter (the
# file's bearings point from the emitter to the UAV).  Right: the last few
# metres, with the three estimates and the 2-sigma ellipse of MSD-WLS's
# horizontal covariance.
fig, (ax, zoom) = plt.subplots(1, 2, figsize=(7, 3.2), layout="constrained")
for p, a in zip(pos, az):
    reach = np.hypot(*(p[:2] - wls.position[:2])) * 1.1
    for axis in (ax, zoom):
        axis.plot([p[0], p[0] - reach * np.cos(a)], [p[1], p[1] - reach * np.sin(a)],
                  color="0.6", lw=0.8)
ax.plot(pos[:, 0], pos[:, 1], "^", color="k", label="UAVs")
vals, vecs = np.linalg.eigh(wls.covariance[:2, :2])
t = np.linspace(0, 2 * np.pi, 100)
ell = wls.position[:2, None] + vecs @ (2 * np.sqrt(vals)[:, None] * [np.cos(t), np.sin(t)])
for axis in (ax, zoom):
    axis.plot(*truth[:2], "x", color="k", ms=8, label="emitter")
    axis.set_xlabel("x east (m)")
    axis.set_aspect("equal")
zoom.plot(*ell, color="k", lw=1, ls="--", label="MSD-WLS, 2 sigma")
zoom.plot(*ls.position[:2], "o", color="k", mfc="white", label="MSD-LS")
zoom.plot(*wls.position[:2], "s", color="k", mfc="white", label="MSD-WLS")
zoom.set_xlim(truth[0] - 4, truth[0] + 4)
zoom.set_ylim(truth[1] - 4, truth[1] + 4)
ax.set_ylabel("y north (m)")
ax.legend(fontsize=7, loc="lower left")
zoom.legend(fontsize=7, loc="lower left")

# %%
# The same fix in float32 (as the firmware computes it) differs from the
# float64 one by rounding only, and equals the NumPy reference bit for bit.
w32 = pyaoa.msd_wls(pos.astype(np.float32), az.astype(np.float32),
                    el.astype(np.float32), sigma=sigma)
ref = pyaoa.reference.msd_wls(pos.astype(np.float32), az.astype(np.float32),
                              el.astype(np.float32), sigma=sigma)
print("float32:", w32.position, "same bits as the reference:",
      w32.position.tobytes() == ref.position.tobytes())
