"""What is timed: pyaoa's estimators, the NumPy reference, and what a user
would write instead (vectorised NumPy, per-case lstsq, the MLE, SciPy)."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable, Dict, List, Optional

import numpy as np

from .settings import K_CIS, P_WLS

#: the count option of each timed estimator: (letter in labels, value)
COUNTS = {"msd_ls": None, "cis": ("K", K_CIS), "msd_wls": ("P", P_WLS)}
_SUFFIX = {"float32": "f32", "float64": "f64"}


def numpy_msd_ls(positions, azimuth, elevation):
    """MSD-LS in plain vectorised NumPy: the 2M unit-normal plane rows
    (azimuth plane (sin az, -cos az, 0), elevation plane (sin el cos az,
    sin el sin az, -cos el)), b = a . p, the normal equations by np.einsum
    and one np.linalg.solve over the batch.  Any leading batch shape."""
    pos = np.asarray(positions, dtype=np.float64)
    az = np.asarray(azimuth, dtype=np.float64)
    el = np.asarray(elevation, dtype=np.float64)
    sa, ca, se, ce = np.sin(az), np.cos(az), np.sin(el), np.cos(el)
    a_az = np.stack([sa, -ca, np.zeros_like(sa)], axis=-1)     # (..., M, 3)
    a_el = np.stack([se * ca, se * sa, -ce], axis=-1)
    a = np.concatenate([a_az, a_el], axis=-2)                  # (..., 2M, 3)
    p2 = np.concatenate([pos, pos], axis=-2)
    b = np.einsum("...ki,...ki->...k", a, p2)
    ata = np.einsum("...ki,...kj->...ij", a, a)
    atb = np.einsum("...ki,...k->...i", a, b)
    return np.linalg.solve(ata, atb[..., None])[..., 0]


def lstsq_msd_ls(pos, az, el):
    """MSD-LS of ONE case by np.linalg.lstsq (what a per-case loop does)."""
    sa, ca, se, ce = np.sin(az), np.cos(az), np.sin(el), np.cos(el)
    m = az.shape[0]
    a = np.empty((2 * m, 3))
    a[:m, 0], a[:m, 1], a[:m, 2] = sa, -ca, 0.0
    a[m:, 0], a[m:, 1], a[m:, 2] = se * ca, se * sa, -ce
    b = np.einsum("ki,ki->k", a, np.concatenate([pos, pos]))
    return np.linalg.lstsq(a, b, rcond=None)[0]


def _angle_residuals(u, pos, az, el):
    d = pos - u
    th = np.arctan2(d[:, 1], d[:, 0])
    ph = np.arctan2(d[:, 2], np.hypot(d[:, 0], d[:, 1]))
    r_az = (az - th + np.pi) % (2.0 * np.pi) - np.pi
    return np.concatenate([r_az, el - ph])


def scipy_mle(pos, az, el, _ls=None):
    """MLE of ONE case by scipy.optimize.least_squares on the 2M angle
    residuals (azimuth wrapped), started at the UAV centroid, SciPy's
    defaults (method 'trf', 2-point Jacobian, tolerances 1e-8)."""
    if _ls is None:
        from scipy.optimize import least_squares as _ls
    return _ls(_angle_residuals, pos.mean(axis=0), args=(pos, az, el)).x


@dataclass
class Method:
    """One timed row: a batch function or a one-case function."""

    key: str
    label: str
    dtype: str                    # "float32" / "float64"
    twin: str                     # key of the pyaoa row it is compared with
    group: str                    # pyaoa / core / reference / numpy / mle
    batch_fn: Optional[Callable] = None   # (pos, az, el) -> (n, 3)
    case_fn: Optional[Callable] = None    # one case -> (3,)
    slow: bool = False            # may be timed on part of the big batch


def estimator_label(prefix: str, name: str, sep: str = ".") -> str:
    """``pyaoa.cis K=3``: the estimator with the count it is timed at."""
    count = COUNTS[name]
    return f"{prefix}{sep}{name}" + (f" {count[0]}={count[1]}" if count else "")


def _estimator_rows(module, group: str,
                    on_error: Dict[str, str]) -> List[Method]:
    """The three estimators of ``module`` (pyaoa or pyaoa.reference) in
    both dtypes; a case-failing estimator runs with on_error='nan'."""
    out = []
    for dt, sfx in _SUFFIX.items():
        for name, count in COUNTS.items():
            fn = getattr(module, name)
            args = () if count is None else (count[1],)
            oe = on_error.get(f"{name}.{sfx}", "raise")

            def call(p, a, e, fn=fn, args=args, oe=oe):
                return fn(p, a, e, *args, on_error=oe).position

            out.append(Method(f"{group}.{name}.{sfx}",
                              estimator_label(group, name), dt,
                              f"pyaoa.{name}.{sfx}", group, batch_fn=call,
                              slow=group != "pyaoa"))
    return out


def integrity_methods(sigma: float) -> List[Method]:
    """MSD-WLS with per-UAV sigmas and position sigmas, and FDE (no faults
    in the bench's inputs: the cost of the test itself), each compared
    with plain MSD-WLS P=1 of its dtype; on_error='nan' (FDE may report a
    case untrusted)."""
    import pyaoa

    def wls_uav(p, a, e):
        sig = np.full(a.shape[-1:] + (2,), sigma, a.dtype)
        return pyaoa.msd_wls(p, a, e, P_WLS, uav_sigma=sig,
                             position_sigma=0.5, on_error="nan").position

    def fde(p, a, e):
        return pyaoa.fde(p, a, e, sigma=sigma, max_exclusions=2, pfa=1e-3,
                         passes=P_WLS, on_error="nan").position

    return [Method(f"pyaoa.{key}.{sfx}", label, dt, f"pyaoa.msd_wls.{sfx}",
                   "pyaoa", batch_fn=fn)
            for dt, sfx in _SUFFIX.items()
            for key, label, fn in (
                ("msd_wls_uav", f"pyaoa.msd_wls P={P_WLS} per-UAV + position sigma", wls_uav),
                ("fde", f"pyaoa.fde E<=2 P={P_WLS}", fde))]


def pyaoa_methods(on_error: Dict[str, str]) -> List[Method]:
    """pyaoa's three estimators, float32 and float64, then the per-UAV
    MSD-WLS and FDE rows."""
    import pyaoa

    from .settings import SIGMA2_DB

    sigma = float(np.sqrt(10.0 ** (SIGMA2_DB / 10.0)))
    return _estimator_rows(pyaoa, "pyaoa", on_error) + integrity_methods(sigma)


def other_methods(on_error: Dict[str, str], have_scipy: bool) -> List[Method]:
    """The reference, plain NumPy, the MLE and (if installed) SciPy."""
    from pyaoa import reference

    from ._study import mle

    out = _estimator_rows(reference, "reference", on_error)
    out += [
        Method("numpy.msd_ls", "NumPy einsum+solve MSD-LS", "float64",
               "pyaoa.msd_ls.f64", "numpy", batch_fn=numpy_msd_ls, slow=True),
        Method("numpy.lstsq", "NumPy lstsq loop MSD-LS", "float64",
               "pyaoa.msd_ls.f64", "numpy", case_fn=lstsq_msd_ls),
        Method("mle.gn", "baselines.mle (Gauss-Newton)", "float64",
               "pyaoa.msd_ls.f64", "mle", slow=True,
               batch_fn=lambda p, a, e: mle(p, a, e).position),
    ]
    if have_scipy:
        from scipy.optimize import least_squares

        out.append(Method("scipy.least_squares", "SciPy least_squares loop",
                          "float64", "pyaoa.msd_ls.f64", "mle",
                          case_fn=lambda p, a, e: scipy_mle(p, a, e,
                                                            least_squares)))
    return out
