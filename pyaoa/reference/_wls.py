"""MSD-WLS (``csrc/msd_wls.template.c``), with per-UAV noise and position
sigmas; the helpers FDE (``_fde.py``) builds on."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Optional

import numpy as np

from .. import _status as st
from .._args import (ArrayLike, check_count, check_on_error, prepare,
                     prepare_noise, prepare_sigma)
from .._docs import docfiller
from .._result import WLSResult
from ._planes import (Planes, fail, first_code, invert, ls_start, offsets,
                      plane_sums, run_cases, sym_full, symv, to_world,
                      uav_sums)
from ._precision import MAX_PASSES, Prec, finite, normal_ok


@dataclass(frozen=True)
class Noise:
    """C's noise struct: angle variances va, ve (scalars, (N,) or per UAV
    (M, N): the squares C forms in plane_scales), squared position sigmas
    p2 ((M, N) or None: the term is not added) and the UAVs left out of the
    fit (skip, (M, N) bool or None)."""

    va: object
    ve: object
    p2: Optional[np.ndarray] = None
    skip: Optional[np.ndarray] = None

    def keep(self, x):
        """x where the UAV is in the fit, 0 elsewhere (C skips the UAV:
        adding +-0 to a sum changes no bit)."""
        if self.skip is None:
            return x
        return np.where(self.skip, x.dtype.type(0), x)


def _plane_scales(p: Prec, s: Planes, u, nz: Noise):
    """C plane_scales for every UAV: (qa, qe, code), (M, N) arrays; code is
    OVERFLOW where qa or qe is not finite (C: qa - qe; d^2 infinite makes
    qe so), else DEGENERATE where d^2 is not > 0 (OK for UAVs left out)."""
    dx, dy, dz = offsets(s, u)
    h2 = dx * dx + dy * dy
    d2 = h2 + dz * dz
    floor2 = p.MIN_COS2 * d2
    h2 = np.where(h2 < floor2, floor2, h2)
    qa, qe = nz.va * h2, nz.ve * d2
    if nz.p2 is not None:
        qa, qe = qa + nz.p2, qe + nz.p2
    code = np.where(~finite(qa - qe), st.ERR_OVERFLOW,
                    np.where(~(d2 > p.ZERO), st.ERR_DEGENERATE, st.OK))
    if nz.skip is not None:
        code = np.where(nz.skip, st.OK, code)
    return qa, qe, code


def _first_in(nz: Noise):
    """C first_in: per case the first UAV in the fit (the last UAV when
    none before it is: C's loop bound)."""
    c = ~nz.skip
    c[-1] = True
    return np.argmax(c, axis=0)


def _residuals_at(s: Planes, u):
    """C plane_scales' residuals at u: ea = a . (u - rel), ee = e . (u -
    rel), (M, N) each."""
    dx, dy, dz = offsets(s, u)
    return s.a0 * dx + s.a1 * dy, (s.e0 * dx + s.e1 * dy) + s.e2 * dz


def _weighted_normal(p: Prec, s: Planes, u, nz: Noise):
    """C weighted_normal: (rho2, nrm6, g3, ss, code): N_w, g = sum w a e(u)
    and ss = sum w e(u)^2 with w = rho2 / q (C add_planes with the
    residuals as b, then ss, per UAV azimuth plane first)."""
    qa, qe, code_i = _plane_scales(p, s, u, nz)
    # C returns at the first failing UAV (the first UAV in the fit is
    # checked first, for rho2, then all in order: the same first one).
    rho2 = (qe[0] if nz.skip is None
            else qe[_first_in(nz), np.arange(qe.shape[1])])
    wa, we = nz.keep(rho2 / qa), nz.keep(rho2 / qe)
    ea, ee = (nz.keep(r) for r in _residuals_at(s, u))
    la0, la1 = wa * s.a0, wa * s.a1
    le0, le1, le2 = we * s.e0, we * s.e1, we * s.e2
    az = [la0 * s.a0, la0 * s.a1, la1 * s.a1, la0 * ea, la1 * ea,
          (wa * ea) * ea]  # an azimuth plane has no z
    el = [le0 * s.e0, le0 * s.e1, le0 * s.e2, le1 * s.e1, le1 * s.e2,
          le2 * s.e2, le0 * ee, le1 * ee, le2 * ee, (we * ee) * ee]
    acc = uav_sums(p, az, el, [0, 1, 3, 6, 7, 9], list(range(10)))
    return rho2, acc[:6], acc[6:9], acc[9], first_code(code_i)


def _step(p: Prec, iw, g, ss, rho2, uw):
    """C wls_step: the weighted solution uw - iw g and its weighted
    residual sum (ss - g . iw g) / rho2, floored at ss times the unit
    roundoff."""
    d = symv(iw, g)
    x = (uw[0] - d[0], uw[1] - d[1], uw[2] - d[2])
    r = ss - ((d[0] * g[0] + d[1] * g[1]) + d[2] * g[2])
    lo = ss * p.t(2.0 ** -24 if p.t == np.float32 else 2.0 ** -53)
    r = np.where(r < lo, lo, r)
    return x, r / rho2


def _ls_sandwich(p: Prec, s: Planes, inv, u, nz: Noise, rho2):
    """C ls_sandwich: N^-1 (sum (q/rho2) a a^T) N^-1, upper triangle; code."""
    qa, qe, code_i = _plane_scales(p, s, u, nz)
    mq = plane_sums(p, s, qa / rho2, qe / rho2)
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


def _variances(p: Prec, s0, s1):
    """C's sigma check and squares: (va, ve, ok) element-wise (a sigma
    finite and > 0, its square normal and finite)."""
    ok = finite(s0) & finite(s1) & (s0 > p.ZERO) & (s1 > p.ZERO)
    va = s0 * s0
    ve = s1 * s1
    ok &= normal_ok(p, va) & normal_ok(p, ve)
    return va, ve, ok


def iterate(p: Prec, s: Planes, status, u, n_pass: int, nz: Noise):
    """C wls_iterate: P passes from u (one build at P = 0).  Returns
    (status, u, uw, nw, iw, g, rho2, rss): rss the weighted residual sum
    at the last pass's weighted solution."""
    for k in range(max(n_pass, 1)):
        uw = u
        rho2, nw, g, ss, code = _weighted_normal(p, s, uw, nz)
        status = fail(status, code)
        iw, ok = invert(p, nw)
        status = fail(status, st.ERR_ILL_CONDITIONED, ~ok)
        x, rss = _step(p, iw, g, ss, rho2, uw)
        if k < n_pass:
            u = x
    return status, u, uw, nw, iw, g, rho2, rss


def _wls_passes(p: Prec, s: Planes, status, n_pass: int, nz: Noise):
    """The MSD-LS start, then P reweighting passes (one weighted build at
    P = 0, for the sandwich covariance).  Returns (status, u, iw, rho2,
    rss): the estimate, the covariance's inverse matrix (unscaled), the
    weighted residual sum at the weighted solution."""
    status, inv, u = ls_start(p, s, status)
    status, u, uw, _, iw, _, rho2, rss = iterate(p, s, status, u, n_pass, nz)
    if n_pass == 0:
        iw, code = _ls_sandwich(p, s, inv, uw, nz, rho2)
        status = fail(status, code)
    return status, u, iw, rho2, rss


def scaled_cov(p: Prec, status, f, iw, also_ok=True):
    """C scaled_cov (each element finite, else OVERFLOW; also_ok: C's
    further finiteness checks), then cov_check: (status, cov6)."""
    c6 = tuple(f * ck for ck in iw)
    ok = also_ok
    for ck in c6:
        ok = ok & finite(ck)
    status = fail(status, st.ERR_OVERFLOW, ~ok)
    return fail(status, _cov_check(p, c6)), c6


def _wls_solve(p: Prec, s: Planes, status, n_pass: int, nz: Noise,
               given: bool):
    """aoa_solve_msd_wls after its argument checks: (status, outputs)."""
    status, u, iw, rho2, rss = _wls_passes(p, s, status, n_pass, nz)
    s2 = rss / (p.t(2 * s.m) - p.THREE)
    f = rho2 if given else s2 * rho2
    status, c6 = scaled_cov(p, status, f, iw, finite(s2))
    out, ok = to_world(s, u)
    status = fail(status, st.ERR_OVERFLOW, ~ok)
    return status, dict(position=out, covariance=c6, sigma2=s2)


def uav_noise(p: Prec, sig, psig):
    """C uav_noise: (Noise, ok per case) from sig (N, M, 2) or None and
    psig (N, M) or None."""
    one = p.t(1.0)
    if sig is None:
        return Noise(one, one), psig is None
    va, ve, ok = _variances(p, sig[:, :, 0].T, sig[:, :, 1].T)  # (M, N)
    p2 = None
    if psig is not None:
        pt = psig.T
        p2 = pt * pt
        # C pos_sigma_ok: +-0, or > 0 with a normal finite square
        ok &= np.where(pt > p.ZERO, normal_ok(p, p2),
                       pt >= p.ZERO)
    return Noise(va, ve, p2), ok.all(axis=0)


def _noise_of(p: Prec, sig, uav: bool):
    """(Noise, ok per case): the per-UAV form (sig = (sig3, psig)), or C
    wls_variances for the scalar pair (sig (N, 2) or None: unknown)."""
    if uav:
        return uav_noise(p, *sig)
    if sig is None:
        return Noise(p.t(1.0), p.t(1.0)), True
    va, ve, ok = _variances(p, sig[:, 0], sig[:, 1])
    return Noise(va, ve), ok


@docfiller
def msd_wls(positions: ArrayLike, azimuth: Optional[ArrayLike] = None,
            elevation: Optional[ArrayLike] = None, passes: int = 1,
            sigma: Optional[ArrayLike] = None, *,
            directions: Optional[ArrayLike] = None,
            uav_sigma: Optional[ArrayLike] = None,
            position_sigma: Optional[ArrayLike] = None,
            on_error: str = "raise") -> WLSResult:
    """MSD-WLS in NumPy, bit for bit as the C core's ``aoa_msd_wls_*``.

    ``aoa_msd_wls_f32`` / ``aoa_msd_wls_f64``; with ``uav_sigma`` or
    ``position_sigma`` ``aoa_msd_wls_uav_*``; with ``directions`` their
    ``_dir_`` twins, as :func:`pyaoa.msd_wls` calls them.

    Parameters
    ----------{common}
    passes : int, default 1
        Reweighting passes P, as in :func:`pyaoa.msd_wls` (above
        :data:`pyaoa.MAX_PASSES`: ``AOA_ERR_ITERATIONS``).
    {wls_noise}
    {directions}
    {uav_noise}
    {ref_options}

    {returns}

    See Also
    --------
    pyaoa.msd_wls : The C core through the extension.

    {ref_notes}

    Examples
    --------{ref_scene}
    >>> ref = pyaoa.reference.msd_wls(pos, az, el, sigma=0.02)
    >>> core = pyaoa.msd_wls(pos, az, el, sigma=0.02)
    >>> all(np.asarray(a).tobytes() == np.asarray(b).tobytes() for a, b in zip(ref, core))
    True
    """
    check_on_error(on_error)
    n_pass = check_count(passes, "passes")
    pre = prepare(positions, azimuth, elevation, directions=directions)
    uav = uav_sigma is not None or position_sigma is not None
    if uav:
        pre, sig3, psig = prepare_noise(pre, sigma, uav_sigma, position_sigma)
        sig, given = (sig3, psig), sig3 is not None
    else:
        pre, sig = prepare_sigma(pre, sigma)
        given = sig is not None

    def solve(p: Prec, s: Planes, status):
        if n_pass > MAX_PASSES:
            return fail(status, st.ERR_ITERATIONS), {}
        nz, ok = _noise_of(p, sig, uav)
        status = fail(status, st.ERR_SIGMA, ~np.asarray(ok))
        return _wls_solve(p, s, status, n_pass, nz, given)

    return run_cases("msd_wls", pre, on_error, solve)
