"""Host throughput of MSD-WLS with per-UAV noise and of FDE (issue:
integrity for real swarms), next to plain MSD-WLS, through pyaoa.

    python bench/fde_throughput.py        # after pip install .

The paper's geometry (M = 20 UAVs uniform in a 50-cube around the source,
sigma^2 = -30 dB), 10000 cases per batch; FDE with 0, 1 and 2 faulty UAVs
(both angles 0.3 rad off), max_exclusions = 2, pfa = 1e-3.  Best of 5
batches, wall time per case.  Not part of pyaoa_bench (its tables compare
each estimator with the same MSD-LS/NumPy baselines); the numbers go to
the integrity report by hand.
"""
import os
import timeit

import numpy as np

import pyaoa

rng = np.random.default_rng(3)
n, m, s = 10000, 20, 0.0316
pos = rng.uniform(-25, 25, (n, m, 3)); src = np.zeros(3)
d = pos - src
az = np.arctan2(d[..., 1], d[..., 0]) + s * rng.standard_normal((n, m))
el = np.arctan2(d[..., 2], np.hypot(d[..., 0], d[..., 1])) + s * rng.standard_normal((n, m))
def faults(k):
    a, e = az.copy(), el.copy()
    a[:, :k] += 0.3; e[:, :k] = np.clip(e[:, :k] + 0.3, -np.pi/2, np.pi/2)
    return a, e
print("loadavg", os.getloadavg())
for dt in (np.float32, np.float64):
    P = pos.astype(dt)
    rows = []
    for label, fn in [
        ("msd_wls P=1", lambda a, e: pyaoa.msd_wls(P, a, e, 1, sigma=s, on_error="nan")),
        ("msd_wls P=1 uav_sigma+position_sigma", lambda a, e: pyaoa.msd_wls(P, a, e, 1, uav_sigma=np.full((m, 2), s, dt), position_sigma=0.5, on_error="nan")),
    ] + [(f"fde, {k} faulty (E<=2)", (lambda k: lambda a, e: pyaoa.fde(P, a, e, sigma=s, max_exclusions=2, on_error="nan"))(k)) for k in (0, 1, 2)]:
        k = int(label.split(",")[1].split()[0]) if label.startswith("fde") else 0
        a, e = faults(k)
        a, e = a.astype(dt), e.astype(dt)
        r = fn(a, e)
        t = min(timeit.repeat(lambda: fn(a, e), number=1, repeat=5))
        extra = ""
        if label.startswith("fde"):
            extra = f"  (mean exclusions {r.n_excluded.mean():.3f}, ok {np.mean(r.status == 0):.4f})"
        print(f"{np.dtype(dt).name:8s} {label:40s} {1e6 * t / n:7.2f} us/case  {n / t / 1e3:8.1f} k cases/s{extra}")
