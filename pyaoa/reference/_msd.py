"""MSD-LS and CIS (``csrc/estimators.template.c``)."""

from __future__ import annotations

from typing import Optional

import numpy as np

from .. import _status as st
from .._args import ArrayLike, check_count, check_on_error, prepare
from .._docs import docfiller
from .._result import CISResult, MSDResult
from ._planes import (Planes, dist2, fail, invert, ls_normal_eq, ls_start,
                      residuals, run_cases, symv, to_world, uav_sums)
from ._precision import MAX_ITERATIONS, Prec, absval, check_dtypes, finite, sign


@docfiller
def msd_ls(positions: ArrayLike, azimuth: Optional[ArrayLike] = None,
           elevation: Optional[ArrayLike] = None, *,
           directions: Optional[ArrayLike] = None,
           on_error: str = "raise") -> MSDResult:
    """MSD-LS in NumPy, bit for bit as the C core's ``aoa_msd_ls_*``.

    ``aoa_msd_ls_f32`` / ``aoa_msd_ls_f64`` (with ``directions``:
    ``aoa_msd_ls_dir_*``), as :func:`pyaoa.msd_ls` calls them.

    Parameters
    ----------{common}
    {directions}
    {ref_options}

    {returns}

    See Also
    --------
    pyaoa.msd_ls : The C core through the extension.

    {ref_notes}

    Examples
    --------{ref_scene}
    >>> ref, core = pyaoa.reference.msd_ls(pos, az, el), pyaoa.msd_ls(pos, az, el)
    >>> ref.position.tobytes() == core.position.tobytes()   # the same bits
    True
    """
    check_on_error(on_error)
    pre = prepare(positions, azimuth, elevation, directions=directions)

    def solve(p: Prec, s: Planes, status):
        status, _, u = ls_start(p, s, status)
        out, ok = to_world(s, u)
        return fail(status, st.ERR_OVERFLOW, ~ok), dict(position=out)

    return run_cases("msd_ls", pre, on_error, solve)


def _cis_step(p: Prec, s: Planes, inv, rhs, u):
    """One fixed-point step (C cis_pass + cis_update)."""
    ea, ee = residuals(s, u)  # (M, N)
    sa = sign(p, ea)
    se = sign(p, ee)
    aea = absval(ea)
    aee = absval(ee)
    ga0 = s.a0 * sa
    ga1 = s.a1 * sa
    ge0 = s.e0 * se
    ge1 = s.e1 * se
    ge2 = s.e2 * se
    total, g0, g1, g2 = uav_sums(p, [aea, ga0, ga1], [aee, ge0, ge1, ge2])
    r = total / p.t(2 * s.m)
    v = (rhs[0] + r * g0, rhs[1] + r * g1, rhs[2] + r * g2)
    check_dtypes(p, total, g0, g1, g2, r, *v)
    return symv(inv, v)


def _abs_residuals(s: Planes, u):
    ea, ee = residuals(s, u)
    return absval(ea), absval(ee)


def _cis_finish(p: Prec, s: Planes, u, v):
    """Radius and noise estimates (C cis_finish; S_v is summed here, C takes
    it from the first pass: the same bits)."""
    c = absval(s.e2)  # |cos el|, (M, N)
    ua, ue = _abs_residuals(s, u)
    va, ve = _abs_residuals(s, v)
    w2 = dist2(s, u) * (c * c + p.ONE)
    w1 = np.sqrt(dist2(s, v)) * (c + p.ONE)
    su, sv, d2, d1 = uav_sums(p, [ua, va, w2, w1], [ue, ve])
    twom = p.t(2 * s.m)
    radius = su / twom
    sigma2_paper = (su * su) / d2
    q = sv / d1
    sigma2 = ((p.HALF_PI * q) * q) * (twom / (twom - p.THREE))
    check_dtypes(p, su, sv, d1, d2, radius, sigma2_paper, sigma2)
    # C: OVERFLOW for an infinite range sum, DEGENERATE for a zero one
    ranges = np.where(~(finite(d1) & finite(d2)), st.ERR_OVERFLOW,
                      np.where(~((d1 > p.ZERO) & (d2 > p.ZERO)),
                               st.ERR_DEGENERATE, st.OK))
    return radius, sigma2_paper, sigma2, ranges


def _cis_solve(p: Prec, s: Planes, status, k_iter: int,
               init: Optional[np.ndarray]):
    """aoa_solve_cis: (status, outputs)."""
    # its checks: iterations, then init, then the inverse
    if k_iter > MAX_ITERATIONS:
        return fail(status, st.ERR_ITERATIONS), {}
    if init is not None:
        ok = finite(init[:, 0]) & finite(init[:, 1]) & finite(init[:, 2])
        status = fail(status, st.ERR_NONFINITE, ~ok)
    nrm, rhs = ls_normal_eq(p, s)
    inv, ok = invert(p, nrm)
    status = fail(status, st.ERR_ILL_CONDITIONED, ~ok)
    ls = symv(inv, rhs)  # MSD-LS
    if init is not None:
        u = (init[:, 0] - s.ox, init[:, 1] - s.oy, init[:, 2] - s.oz)
    else:
        u = ls
    for _ in range(k_iter):
        u = _cis_step(p, s, inv, rhs, u)
    r, sp_, sg, ranges = _cis_finish(p, s, u, ls)
    out, ok = to_world(s, u)
    status = fail(status, st.ERR_OVERFLOW, ~ok)
    status = fail(status, ranges)
    ok = finite(r) & finite(sp_) & finite(sg)
    status = fail(status, st.ERR_OVERFLOW, ~ok)
    return status, dict(position=out, radius=r, sigma2_paper=sp_, sigma2=sg)


@docfiller
def cis(positions: ArrayLike, azimuth: Optional[ArrayLike] = None,
        elevation: Optional[ArrayLike] = None, iterations: int = 3,
        init: Optional[ArrayLike] = None, *,
        directions: Optional[ArrayLike] = None,
        on_error: str = "raise") -> CISResult:
    """CIS in NumPy, bit for bit as the C core's ``aoa_cis_*``.

    ``aoa_cis_f32`` / ``aoa_cis_f64`` (with ``directions``:
    ``aoa_cis_dir_*``), as :func:`pyaoa.cis` calls them.

    Parameters
    ----------{common}
    iterations : int, default 3
        Fixed-point iterations K, as in :func:`pyaoa.cis`.
    init : array_like, shape (..., 3), optional
        Start point (default: the MSD-LS estimate).
    {directions}
    {ref_options}

    {returns}

    See Also
    --------
    pyaoa.cis : The C core through the extension.

    {ref_notes}

    Examples
    --------{ref_scene}
    >>> ref = pyaoa.reference.cis(pos, az, el, iterations=5)
    >>> core = pyaoa.cis(pos, az, el, iterations=5)
    >>> all(np.asarray(a).tobytes() == np.asarray(b).tobytes() for a, b in zip(ref, core))
    True
    """
    check_on_error(on_error)
    k_iter = check_count(iterations, "iterations")
    pre = prepare(positions, azimuth, elevation, init,
                  directions=directions)
    return run_cases("cis", pre, on_error, lambda p, s, status: _cis_solve(
        p, s, status, k_iter, pre.init))
