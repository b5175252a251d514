"""MSD-WLS (``csrc/wls.template.c``)."""

from __future__ import annotations

from typing import Optional

import numpy as np

from .. import _status as st
from .._args import ArrayLike, check_count, check_on_error, prepare, prepare_sigma
from .._result import WLSResult
from ._planes import (Planes, fail, finish_status, first_code, input_status,
                      invert, ls_normal_eq, masked, nan, plane_sums,
                      residuals, sym_full, symv, to_world, uav_sums)
from ._precision import MAX_PASSES, Prec, finite


def _plane_scales(p: Prec, s: Planes, u, va, ve):
    """C plane_scales for every UAV: (qa, qe, code), (M, N) arrays; code is
    OVERFLOW where d^2 is not finite, DEGENERATE where it is not > 0."""
    dx = u[0] - s.r0
    dy = u[1] - s.r1
    dz = u[2] - s.r2
    h2 = dx * dx + dy * dy
    d2 = h2 + dz * dz
    floor2 = p.MIN_COS2 * d2
    code = np.where(~finite(d2), st.ERR_OVERFLOW,
                    np.where(~(d2 > p.ZERO), st.ERR_DEGENERATE, st.OK))
    h2 = np.where(h2 < floor2, floor2, h2)
    return va * h2, ve * d2, code


def _weighted_normal(p: Prec, s: Planes, u, va, ve):
    """C weighted_normal: (rho2, nrm6, rhs3, code)."""
    qa, qe, code_i = _plane_scales(p, s, u, va, ve)
    # C returns at the first failing UAV (UAV 0 is checked first, for
    # rho2, then all in order: the same first one).
    rho2 = qe[0]
    nrm, rhs = plane_sums(p, s, rho2 / qa, rho2 / qe)
    return rho2, nrm, rhs, first_code(code_i)


def _weighted_rss(p: Prec, s: Planes, u, x, va, ve):
    """C weighted_rss: sum_j e_j^2 / q_j, residuals at x, scales from u."""
    ea, ee = residuals(s, x)
    qa, qe, _ = _plane_scales(p, s, u, va, ve)
    ta = (ea * ea) / qa
    te = (ee * ee) / qe
    (total,) = uav_sums(p, [ta], [te])
    return total


def _ls_sandwich(p: Prec, s: Planes, inv, u, va, ve, rho2):
    """C ls_sandwich: N^-1 (sum (q/rho2) a a^T) N^-1, upper triangle; code."""
    qa, qe, code_i = _plane_scales(p, s, u, va, ve)
    mq, _ = plane_sums(p, s, qa / rho2, qe / rho2, with_rhs=False)
    fi = sym_full(inv)
    fm = sym_full(mq)
    tt = [None] * 9
    for r in range(3):
        for c in range(3):
            tt[3 * r + c] = ((fi[3 * r] * fm[c] + fi[3 * r + 1] * fm[3 + c])
                             + fi[3 * r + 2] * fm[6 + c])
    cov = [None] * 6
    for r in range(3):
        for c in range(r, 3):
            idx = c if r == 0 else (2 + c if r == 1 else 5)
            cov[idx] = ((tt[3 * r] * fi[c] + tt[3 * r + 1] * fi[3 + c])
                        + tt[3 * r + 2] * fi[6 + c])
    return tuple(cov), first_code(code_i)


def _cov_check(p: Prec, c6):
    """C cov_check: per case OK, or ILL_CONDITIONED (a variance below 0;
    the correlation matrix minus RCOND_MIN I not positive definite in an
    L D L^T), or DEGENERATE (a variance below the smallest normal)."""
    c0, c1, c2, c3, c4, c5 = c6
    g = p.ONE - p.RCOND_MIN
    s0, s1, s2 = np.sqrt(c0), np.sqrt(c3), np.sqrt(c5)
    r01 = (c1 / s0) / s1
    r02 = (c2 / s0) / s2
    r12 = (c4 / s1) / s2
    l10 = r01 / g
    l20 = r02 / g
    d1 = g - l10 * r01
    t = r12 - l20 * r01
    d2 = (g - l20 * r02) - (t / d1) * t
    neg = (c0 < p.ZERO) | (c3 < p.ZERO) | (c5 < p.ZERO)
    tiny = ~((c0 >= p.NORMAL_MIN) & (c3 >= p.NORMAL_MIN)
             & (c5 >= p.NORMAL_MIN))
    code = np.where(~((d1 > p.ZERO) & (d2 > p.ZERO)), st.ERR_ILL_CONDITIONED,
                    st.OK)
    code = np.where(tiny, st.ERR_DEGENERATE, code)
    return np.where(neg, st.ERR_ILL_CONDITIONED, code)


def _wls_variances(p: Prec, sigma):
    """C wls_variances: (va, ve, ok) for sigma None or a pair (2,) / (..., 2)
    broadcast over the batch (an extension of the C API, per case)."""
    one = p.t(1.0)
    if sigma is None:
        return one, one, True
    s0, s1 = sigma[..., 0], sigma[..., 1]
    ok = finite(s0) & finite(s1) & (s0 > p.ZERO) & (s1 > p.ZERO)
    va = s0 * s0
    ve = s1 * s1
    ok &= (va > p.ZERO) & (ve > p.ZERO) & finite(va) & finite(ve)
    return va, ve, ok


def _wls_passes(p: Prec, s: Planes, status, n_pass: int, va, ve):
    """The MSD-LS start, then P reweighting passes (one weighted build at
    P = 0, for the sandwich covariance).  Returns (status, u, uw, ur, iw,
    rho2): the estimate, the point the last weights came from, the point of
    the residuals, the covariance's inverse matrix (unscaled)."""
    nrm, rhs = ls_normal_eq(p, s)
    inv, ok = invert(p, nrm)
    status = fail(status, st.ERR_ILL_CONDITIONED, ~ok)
    u = symv(inv, rhs)
    for k in range(max(n_pass, 1)):
        uw = u
        rho2, nw, rw, code = _weighted_normal(p, s, uw, va, ve)
        status = fail(status, code)
        iw, ok = invert(p, nw)
        status = fail(status, st.ERR_ILL_CONDITIONED, ~ok)
        if k < n_pass:
            u = symv(iw, rw)
    ur = u
    if n_pass == 0:
        ur = symv(iw, rw)  # the weighted solution, for sigma^2 only
        iw, code = _ls_sandwich(p, s, inv, uw, va, ve, rho2)
        status = fail(status, code)
    return status, u, uw, ur, iw, rho2


def _wls_solve(p: Prec, s: Planes, status, n_pass: int, va, ve,
               given: bool):
    """aoa_solve_msd_wls after its argument checks: (status, (position,
    covariance upper triangle, sigma2))."""
    status, u, uw, ur, iw, rho2 = _wls_passes(p, s, status, n_pass, va, ve)
    s2 = _weighted_rss(p, s, uw, ur, va, ve) / (p.t(2 * s.m) - p.THREE)
    f = rho2 if given else s2 * rho2
    c6 = tuple(f * ck for ck in iw)
    ok = finite(s2)
    for ck in c6:
        ok &= finite(ck)
    status = fail(status, st.ERR_OVERFLOW, ~ok)
    status = fail(status, _cov_check(p, c6))
    out, ok = to_world(s, u)
    status = fail(status, st.ERR_OVERFLOW, ~ok)
    return status, (out, c6, s2)


def msd_wls(positions: ArrayLike, azimuth: Optional[ArrayLike] = None,
            elevation: Optional[ArrayLike] = None, passes: int = 1,
            sigma: Optional[ArrayLike] = None, *,
            directions: Optional[ArrayLike] = None,
            on_error: str = "raise") -> WLSResult:
    """MSD-WLS, bit for bit as ``aoa_msd_wls_f32``/``aoa_msd_wls_f64``.

    ``passes`` is P (0 .. 100; larger gives AOA_ERR_ITERATIONS); ``sigma``
    None (unknown, equal: estimated), a scalar, or ``(..., 2)`` =
    (sigma_az, sigma_el) in rad broadcast with the batch (as
    :func:`pyaoa.msd_wls`).
    Other parameters as :func:`msd_ls` (``directions``:
    ``aoa_msd_wls_dir_*``).
    """
    check_on_error(on_error)
    n_pass = check_count(passes, "passes")
    pre = prepare(positions, azimuth, elevation, directions=directions)
    pre, sig = prepare_sigma(pre, sigma)
    n = pre.n
    with np.errstate(all="ignore"):
        p, s, status = input_status(pre)
        pos = nan(p, (n, 3))
        cov = nan(p, (n, 3, 3))
        s2o = nan(p, n)
        if n_pass > MAX_PASSES:
            status = fail(status, st.ERR_ITERATIONS)
        va, ve, ok = _wls_variances(p, sig)
        status = fail(status, st.ERR_SIGMA, ~np.asarray(ok))
        if s is not None and n and n_pass <= MAX_PASSES:
            status, (out, c6, s2) = _wls_solve(p, s, status, n_pass, va, ve,
                                               sig is not None)
            good = status == st.OK
            for k in range(3):
                pos[:, k] = masked(p, good, out[k])
            full = sym_full(c6)
            for k in range(9):
                cov[:, k // 3, k % 3] = masked(p, good, full[k])
            s2o = masked(p, good, s2)
    status = finish_status(status, pre, on_error)
    b = pre.batch_shape
    return WLSResult(position=pos.reshape(b + (3,)), status=status,
                     covariance=cov.reshape(b + (3, 3)), sigma2=s2o.reshape(b))
