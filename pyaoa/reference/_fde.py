"""FDE (``csrc/fde.template.c``): the chi-square threshold without libm,
the leave-one-UAV-out reductions, the exclusion loop.

The C loop runs per case until its test passes; here every case runs the
same rounds, each case's state frozen (``np.where``) once it passed or
failed, so no case sees another's arithmetic.
"""

from __future__ import annotations

from dataclasses import replace
from typing import Optional

import numpy as np

from .. import _status as st
from .._args import ArrayLike, prepare_fde
from .._docs import docfiller
from .._result import FDEResult
from ._planes import (Planes, fail, invert, ls_start, residuals, run_cases,
                      symv, to_world)
from ._precision import MAX_PASSES, Prec, finite
from ._wls import (Noise, _plane_scales, _residuals_at, iterate, scaled_cov,
                   uav_noise)

FDE_MAX_EXCLUSIONS = 8  # AOA_FDE_MAX_EXCLUSIONS

_ACKLAM_TAIL_NUM = (-7.784894002430293e-03, -3.223964580411365e-01,
                    -2.400758277161838e+00, -2.549732539343734e+00,
                    4.374664141464968e+00, 2.938163982698783e+00)
_ACKLAM_TAIL_DEN = (7.784695709041462e-03, 3.224671290700398e-01,
                    2.445134137142996e+00, 3.754408661907416e+00, 1.0)
_ACKLAM_MID_NUM = (-3.969683028665376e+01, 2.209460984245205e+02,
                   -2.759285104469687e+02, 1.383577518672690e+02,
                   -3.066479806614716e+01, 2.506628277459239e+00)
_ACKLAM_MID_DEN = (-5.447609879822406e+01, 1.615858368580409e+02,
                   -1.556989798598866e+02, 6.680131188771972e+01,
                   -1.328068155288572e+01, 1.0)


def _horner(t, coefs, x):
    acc = t(coefs[0])
    for c in coefs[1:]:
        acc = acc * x + t(c)
    return acc


def fde_log(p: Prec, x):
    """C fde_log for one scalar 0 < x < 1."""
    t = p.t
    m, e = t(x), 0
    while m < t(2.3283064365386963e-10):
        m, e = m * t(4294967296.0), e - 32
    while m < t(0.5):
        m, e = m * t(2.0), e - 1
    if m < t(0.70710678118654752):
        m, e = m * t(2.0), e - 1
    s = (m - t(1.0)) / (m + t(1.0))
    s2 = s * s
    poly = t(1.0) / t(17.0)
    for k in (15.0, 13.0, 11.0, 9.0, 7.0, 5.0, 3.0):
        poly = poly * s2 + t(1.0) / t(k)
    poly = poly * s2 + t(1.0)
    return t(e) * t(0.69314718055994531) + (t(2.0) * s) * poly


def _tail(p: Prec, q):
    t = p.t
    r = np.sqrt(t(-2.0) * fde_log(p, q))
    return _horner(t, _ACKLAM_TAIL_NUM, r) / _horner(t, _ACKLAM_TAIL_DEN, r)


def fde_z(p: Prec, pfa):
    """C fde_z: the standard normal quantile of 1 - pfa."""
    t = p.t
    if pfa < t(0.02425):
        return -_tail(p, pfa)
    if pfa > t(0.97575):
        return _tail(p, t(1.0) - pfa)
    r = pfa - t(0.5)
    r2 = r * r
    num = _horner(t, _ACKLAM_MID_NUM, r2)
    den = _horner(t, _ACKLAM_MID_DEN, r2)
    return -((num * r) / den)


def fde_threshold(p: Prec, k, z, z1):
    """C fde_threshold (exact for k = 1, else Wilson-Hilferty),
    element-wise over k."""
    t = p.t
    c = t(2.0) / (t(9.0) * k)
    b = (t(1.0) - c) + z * np.sqrt(c)
    wh = np.where(b > p.ZERO, k * ((b * b) * b), p.ZERO)
    return np.where(k == t(1.0), z1 * z1, wh)


def _dot3(a, b):
    return (a[0] * b[0] + a[1] * b[1]) + a[2] * b[2]


def _candidates(p: Prec, s: Planes, nz: Noise, f):
    """C fde_reduction and fde_downdate for every UAV: (red, ok, inv, g),
    (M, N) each (inv and the downdated g tuples of them).  ok: a candidate whose
    reduction is valid and whose downdated matrix inverts."""
    u, uw, nw, g, iw, rho2 = f["u"], f["uw"], f["nw"], f["g"], f["iw"], f["rho2"]
    zero = np.zeros_like(s.a0)
    a = (s.a0, s.a1, zero)
    e = (s.e0, s.e1, s.e2)
    qa, qe, _ = _plane_scales(p, s, uw, nz)
    ea, ee = residuals(s, u)
    ia, ie = symv(iw, a), symv(iw, e)
    haa, hae, hee = rho2 * _dot3(a, ia), rho2 * _dot3(a, ie), rho2 * _dot3(e, ie)
    s00, s11 = qa - haa, qe - hee
    det = s00 * s11 - hae * hae
    red = (((s11 * ea) * ea + (p.TWO * hae) * (ea * ee)) + (s00 * ee) * ee) / det
    ok = (s00 > p.ZERO) & (det > p.ZERO) & finite(red)
    la0, la1 = (rho2 / qa) * s.a0, (rho2 / qa) * s.a1
    le0, le1, le2 = (rho2 / qe) * s.e0, (rho2 / qe) * s.e1, (rho2 / qe) * s.e2
    n0 = (nw[0] - la0 * s.a0) - le0 * s.e0
    n1 = (nw[1] - la0 * s.a1) - le0 * s.e1
    n2 = nw[2] - le0 * s.e2
    n3 = (nw[3] - la1 * s.a1) - le1 * s.e1
    n4 = nw[4] - le1 * s.e2
    n5 = nw[5] - le2 * s.e2
    rea, ree = _residuals_at(s, uw)
    r0 = (g[0] - la0 * rea) - le0 * ree
    r1 = (g[1] - la1 * rea) - le1 * ree
    r2 = g[2] - le2 * ree
    inv, inv_ok = invert(p, (n0, n1, n2, n3, n4, n5))
    return red, ok & inv_ok, inv, (r0, r1, r2)


def _refit(p: Prec, s: Planes, status, u, n_pass, nz: Noise):
    """C fde_refit: (status, fit dict)."""
    status, u, uw, nw, iw, g, rho2, stat = iterate(p, s, status, u, n_pass, nz)
    status = fail(status, st.ERR_OVERFLOW, ~finite(stat))
    return status, dict(u=u, uw=uw, nw=nw, iw=iw, g=g, rho2=rho2, stat=stat)


def _exclude(p: Prec, s: Planes, nz: Noise, f):
    """C fde_exclude for every case (``nz.skip``: the UAVs excluded so
    far): (best index, any candidate, new u)."""
    red, ok, inv, g = _candidates(p, s, nz, f)
    ok &= ~nz.skip
    best = np.argmax(np.where(ok, red, -np.inf), axis=0)
    cols = np.arange(best.shape[0])
    d = symv(tuple(x[best, cols] for x in inv), tuple(x[best, cols] for x in g))
    uw = f["uw"]
    return best, ok.any(axis=0), (uw[0] - d[0], uw[1] - d[1], uw[2] - d[2])


def _freeze(active, new, old):
    """Per case: the new fit where the case is still in the loop."""
    return {k: (tuple(np.where(active, a, b) for a, b in zip(new[k], old[k]))
                if isinstance(new[k], tuple) else np.where(active, new[k], old[k]))
            for k in new}


def _fde_run(p: Prec, s: Planes, status, n_pass, nz: Noise, max_excl, z):
    """C fde_run: (status, fit, statistic, threshold, excluded (M, N))."""
    n = status.shape[0]
    excluded = np.zeros((s.m, n), bool)
    nex = np.zeros(n, np.int64)
    status, _, u = ls_start(p, s, status)
    status, f = _refit(p, s, status, u, n_pass, replace(nz, skip=excluded))
    active = status == st.OK
    stat_o, thr_o = f["stat"], f["stat"]
    for k in range(max_excl + 1):
        thr = fde_threshold(p, (2 * (s.m - nex)).astype(p.t) - p.THREE, *z)
        stat_o = np.where(active, f["stat"], stat_o)
        thr_o = np.where(active, thr, thr_o)
        active &= ~(f["stat"] <= thr)
        if k == max_excl:
            status = fail(status, st.ERR_UNTRUSTED, active)
            break
        best, found, u_new = _exclude(p, s, replace(nz, skip=excluded), f)
        status = fail(status, st.ERR_UNTRUSTED, active & ~found)
        active &= found
        excluded = excluded.copy()
        excluded[best, np.arange(n)] |= active
        nex = nex + active
        u = tuple(np.where(active, a, b) for a, b in zip(u_new, f["u"]))
        st2, f2 = _refit(p, s, status, u, n_pass, replace(nz, skip=excluded))
        status = np.where(active, st2, status)
        f = _freeze(active, f2, f)  # cases that passed keep their fit
        active &= status == st.OK
    return status, f, stat_o, thr_o, excluded


@docfiller
def fde(positions: ArrayLike, azimuth: Optional[ArrayLike] = None,
        elevation: Optional[ArrayLike] = None, *,
        directions: Optional[ArrayLike] = None,
        sigma: Optional[ArrayLike] = None,
        uav_sigma: Optional[ArrayLike] = None,
        position_sigma: Optional[ArrayLike] = None, max_exclusions: int = 2,
        pfa: float = 1e-3, passes: int = 1,
        on_error: str = "raise") -> FDEResult:
    """FDE in NumPy, bit for bit as the C core's ``aoa_fde_*``.

    ``aoa_fde_f32`` / ``aoa_fde_f64`` (with ``directions``:
    ``aoa_fde_dir_*``), as :func:`pyaoa.fde` calls them.

    Parameters
    ----------{common}
    {directions}
    sigma, uav_sigma, position_sigma : keyword-only
        The noise, as in :func:`pyaoa.fde` (``sigma`` or ``uav_sigma`` is
        required).
    max_exclusions : int, default 2
        At most this many UAVs excluded, as in :func:`pyaoa.fde`.
    pfa : float, default 1e-3
        False-alarm probability of each test, in (0, 1).
    passes : int, default 1
        MSD-WLS reweighting passes per fit.
    {ref_options}

    {returns}

    See Also
    --------
    pyaoa.fde : The C core through the extension.

    {ref_notes}

    Examples
    --------{ref_scene}
    >>> ref = pyaoa.reference.fde(pos, az, el, sigma=0.02, max_exclusions=1)
    >>> core = pyaoa.fde(pos, az, el, sigma=0.02, max_exclusions=1)
    >>> all(np.asarray(a).tobytes() == np.asarray(b).tobytes() for a, b in zip(ref, core))
    True
    """
    pre, sig3, psig, n_pass, max_excl, pfa_t = prepare_fde(
        positions, azimuth, elevation, sigma, uav_sigma, position_sigma,
        max_exclusions, pfa, passes, on_error, directions)

    def solve(p: Prec, s: Planes, status):
        status = _arg_status(p, status, n_pass, max_excl, pfa_t, pre.m)
        nz, ok = uav_noise(p, sig3, psig)
        status = fail(status, st.ERR_SIGMA, ~np.asarray(ok))
        if not (status == st.OK).any():
            return status, {}
        z = (fde_z(p, pfa_t), fde_z(p, p.HALF * pfa_t))
        status, f, stat, thr, excl = _fde_run(p, s, status, n_pass, nz,
                                               max_excl, z)
        status, c6 = scaled_cov(p, status, f["rho2"], f["iw"])
        world, ok = to_world(s, f["u"])
        return fail(status, st.ERR_OVERFLOW, ~ok), dict(
            position=world, covariance=c6, statistic=stat, threshold=thr,
            excluded=excl, n_excluded=excl.sum(axis=0).astype(np.int32))

    return run_cases("fde", pre, on_error, solve)


def _arg_status(p: Prec, status, n_pass, max_excl, pfa, m):
    """C fde_solve's checks after the arrays' (the sigma check follows)."""
    status = fail(status, st.ERR_ITERATIONS, n_pass == 0 or n_pass > MAX_PASSES)
    status = fail(status, st.ERR_EXCLUSIONS,
                  max_excl > FDE_MAX_EXCLUSIONS or max_excl > m - 2)
    return fail(status, st.ERR_PFA, not (pfa >= p.NORMAL_MIN and pfa < p.t(1.0)))
