"""Pure-NumPy reference of the C core: the same bits, independently.

This module repeats ``csrc/sincos.template.c`` (constants in ``sincos.c``)
and ``csrc/estimators.template.c`` operation for operation: the same
constants rounded to the same type, the same association of every expression, the same sequential order of every
sum (azimuth plane of UAV 0, elevation plane of UAV 0, azimuth plane of
UAV 1, ...), float32 arithmetic in float32.  It imports nothing from the
extension (``pyaoa._core``); the bit-for-bit tests
(``tests/python/test_bitexact.py``, ``tests/golden/``) compare the two.

How the C code maps to NumPy
----------------------------
* The batch of N cases is the vectorised axis.  Element-wise expressions
  (planes, residuals, signs) are evaluated for all UAVs at once on (M, N)
  arrays; that cannot change a bit, since each element is the same single
  IEEE operation.  Every *sum over UAVs* is a Python loop over the UAVs, one
  ``acc = acc + x`` per C statement, never ``np.sum``/``np.dot``/``@``
  (which reorder).
* Per-case branches (status checks) become masks; a failing case computes
  garbage that is masked to NaN at the end and never mixes with the others.
* Constants are NumPy scalars of the working type (``np.float32(...)``), so
  no operation is promoted to float64; ``_check_dtypes`` guards this.
* Error outputs are the C core's ``NAN`` (quiet NaN, sign bit clear:
  0x7fc00000 / 0x7ff8000000000000), written explicitly, never propagated.

Any change to the operation order in the C files must be made here too.
"""

from __future__ import annotations

import numpy as np

from . import _status as st
from ._args import check_count, check_on_error, prepare, prepare_sigma
from ._result import CISResult, MSDResult, WLSResult

__all__ = ["MAX_UAVS", "MIN_UAVS", "MAX_ITERATIONS", "MAX_PASSES", "sincos",
           "msd_ls", "cis", "msd_wls"]

#: Capacity of the core (``AOA_MAX_UAVS``).  The C value is a build option
#: (meson ``max_uavs``, default 256); the extension exposes the value it was
#: built with as ``pyaoa._core.MAX_UAVS``.  The reference cannot import the
#: extension, so it fixes the default here: compare against an extension
#: built with ``max_uavs=256`` (the tests check that the two agree).
MAX_UAVS = 256
#: ``AOA_MIN_UAVS``
MIN_UAVS = 2
#: ``AOA_MAX_ITERATIONS``
MAX_ITERATIONS = 1000
#: ``AOA_MAX_PASSES``
MAX_PASSES = 100


class _Prec:
    """The constants of one precision, as NumPy scalars of that type."""

    def __init__(self, t, **consts):
        self.t = t
        self.dtype = np.dtype(t)
        for name, value in consts.items():
            setattr(self, name, t(value))


# Values exactly as written in csrc/sincos.c, aoa_f32.c, aoa_f64.c, aoa3d.h.
# The sincos polynomial coefficients keep the sign they have in the C
# source's POLY_SIN / POLY_COS (subtracted ones are stored positive).
_F32 = _Prec(
    np.float32,
    ZERO=0.0, ONE=1.0, TWO=2.0, THREE=3.0, HALF=0.5,
    SINCOS_LIMIT=2048.0,
    FOPI=1.27323954,
    SPLIT=4097.0,
    P1=0.785400390625,
    P2=-2.226792275905609e-06,
    P3=-4.353069016360678e-10,
    P4=3.111400026512001e-14,
    P5=2.860594458229364e-18,
    S0=-1.9515295891e-4, S1=8.3321608736e-3, S2=1.6666654611e-1,
    C0=2.443315711809948e-5, C1=1.388731625493765e-3, C2=4.166664568298827e-2,
    RCOND_MIN=1e-5,
    AZ_LIMIT=6.28318548,
    HALF_PI=1.57079637,
    NAN=np.nan,
)
# RCOND_MIN * RCOND_MIN is a float product in C (FLT_EVAL_METHOD 0).
_F32.RCOND_MIN2 = _F32.RCOND_MIN * _F32.RCOND_MIN
_F32.MIN_COS2 = np.float32(1e-4)  # AOA_WLS_MIN_COS2_F32

_F64 = _Prec(
    np.float64,
    ZERO=0.0, ONE=1.0, TWO=2.0, THREE=3.0, HALF=0.5,
    SINCOS_LIMIT=524288.0,
    FOPI=1.2732395447351628,
    SPLIT=134217729.0,
    P1=0.7853981633670628,
    P2=3.038550253151983e-11,
    P3=1.0111331243555832e-21,
    P4=4.23921383018445e-32,
    S0=1.58962301576546568060e-10, S1=2.50507477628578072866e-8,
    S2=2.75573136213857245213e-6, S3=1.98412698295895385996e-4,
    S4=8.33333333332211858878e-3, S5=1.66666666666666307295e-1,
    C0=-1.13585365213876817300e-11, C1=2.08757008419747316778e-9,
    C2=2.75573141792967388112e-7, C3=2.48015872888517045348e-5,
    C4=1.38888888888730564116e-3, C5=4.16666666666665929218e-2,
    RCOND_MIN=1e-10,
    AZ_LIMIT=6.283185307179586,
    HALF_PI=1.5707963267948966,
    NAN=np.nan,
)
_F64.RCOND_MIN2 = _F64.RCOND_MIN * _F64.RCOND_MIN
_F64.MIN_COS2 = np.float64(1e-4)  # AOA_WLS_MIN_COS2_F64

# Bit patterns of the float32 constants as gcc rounds the C literals (a
# decimal -> double -> float conversion could in principle round twice).
_F32_BITS = {
    "FOPI": 0x3FA2F983, "P1": 0x3F491000, "P2": 0xB6157000,
    "P3": 0xAFEF5000, "P4": 0x290C2000, "P5": 0x2253131A,
    "S0": 0xB94CA1F9, "S1": 0x3C08839E, "S2": 0x3E2AAAA3,
    "C0": 0x37CCF5CE, "C1": 0x3AB6061A, "C2": 0x3D2AAAA5,
    "RCOND_MIN": 0x3727C5AC, "RCOND_MIN2": 0x2EDBE6FE,
    "AZ_LIMIT": 0x40C90FDB, "HALF_PI": 0x3FC90FDB,
    "SINCOS_LIMIT": 0x45000000, "SPLIT": 0x45800800, "NAN": 0x7FC00000,
    "MIN_COS2": 0x38D1B717,
}
for _name, _bits in _F32_BITS.items():
    _got = int(np.asarray(getattr(_F32, _name)).view(np.uint32))
    if _got != _bits:  # pragma: no cover - a NumPy rounding surprise
        raise ImportError(f"pyaoa.reference: float32 constant {_name} is "
                          f"{_got:#010x}, C has {_bits:#010x}")
if int(np.asarray(_F64.NAN).view(np.uint64)) != 0x7FF8000000000000:
    raise ImportError("pyaoa.reference: NaN is not the C core's NAN")
del _name, _bits, _got


def _prec(dtype) -> _Prec:
    return _F32 if np.dtype(dtype) == np.float32 else _F64


def _check_dtypes(p: _Prec, *arrays) -> None:
    """Guard against silent promotion (cheap: dtype checks only)."""
    for a in arrays:
        if a.dtype != p.dtype:  # pragma: no cover - a bug in this module
            raise AssertionError(f"reference: {a.dtype} where {p.dtype} expected")


def _absval(x):
    """C ``x < 0 ? -x : x`` (keeps -0.0, unlike np.abs)."""
    return np.where(x < 0, -x, x)


def _finite(x):
    """C ``x - x == 0``: false for NaN and +-inf."""
    return (x - x) == 0


def _sign(p: _Prec, e):
    """C ``(T)(e > 0) - (T)(e < 0)``."""
    return (e > p.ZERO).astype(p.t) - (e < p.ZERO).astype(p.t)


# ----------------------------------------------------------------------
# sincos


def _sincos(p: _Prec, x: np.ndarray):
    """aoa_sincos_f32 / aoa_sincos_f64 (csrc/sincos.template.c) on an
    array of the precision."""
    neg = x < p.ZERO
    ax = np.where(neg, -x, x)
    ok = ax <= p.SINCOS_LIMIT  # False for NaN, inf and beyond the limit
    zero = ax == p.ZERO  # sin(+-0) = +-0 (= x), cos = 1
    axs = np.where(ok, ax, p.ZERO)  # keep the integer conversion defined
    j = (axs * p.FOPI).astype(np.uint32)  # C (unsigned): truncation
    y = j.astype(p.t)
    odd = (j & np.uint32(1)) != 0
    j = np.where(odd, j + np.uint32(1), j)
    y = np.where(odd, y + p.ONE, y)
    j = j & np.uint32(7)

    t1 = axs - y * p.P1  # exact
    b = y * p.P2  # exact
    th = t1 - b  # TwoSum(t1, -b) = th + e
    bv = t1 - th
    e = (t1 - (th + bv)) - (b - bv)
    if p is _F32:  # REDUCE_TAIL
        tl = ((e - y * p.P3) - y * p.P4) - y * p.P5
    else:
        tl = (e - y * p.P3) - y * p.P4

    z = th * th
    if p is _F32:  # POLY_SIN(z) * z * th
        sp = ((p.S0 * z + p.S1) * z - p.S2) * z * th
    else:
        sp = (((((p.S0 * z - p.S1) * z + p.S2) * z - p.S3) * z + p.S4) * z
              - p.S5) * z * th
    sp = th + (tl + sp)
    sh = th * p.SPLIT  # Veltkamp split th = hh + hl
    hh = sh - (sh - th)
    hl = th - hh
    ze = ((hh * hh - z) + hh * hl + hl * hh) + hl * hl  # th^2 - z, exact
    w = p.ONE - p.HALF * z  # Fast2Sum: w + f = 1 - z/2
    f = (p.ONE - w) - p.HALF * z
    if p is _F32:  # POLY_COS(z) * z * z
        cp = ((p.C0 * z - p.C1) * z + p.C2) * z * z
    else:
        cp = (((((p.C0 * z + p.C1) * z - p.C2) * z + p.C3) * z - p.C4) * z
              + p.C5) * z * z
    cp = ((cp - p.HALF * ze) - th * tl) + f
    cp = w + cp

    # octant j in {0, 2, 4, 6}
    so = np.where(j == 0, sp, np.where(j == 2, cp, np.where(j == 4, -sp, -cp)))
    co = np.where(j == 0, cp, np.where(j == 2, -sp, np.where(j == 4, -cp, sp)))
    s = np.where(neg, -so, so)
    s = np.where(zero, x, s)
    c = np.where(zero, p.ONE, co)
    s = np.where(ok, s, p.NAN)
    c = np.where(ok, c, p.NAN)
    _check_dtypes(p, s, c)
    return s, c


def sincos(x):
    """sin and cos of ``x`` with the bits of ``aoa_sincos_f32``/``_f64``.

    float32 (and float16) input runs the float32 algorithm, anything else
    float64.  Returns ``(s, c)``, arrays of the shape of ``x`` (0-d for a
    scalar).  NaN, +-inf and ``|x|`` beyond 2048 (float32) / 524288
    (float64) give NaN in both.
    """
    a = np.asarray(x)
    if a.dtype == np.float16:
        a = a.astype(np.float32)
    if a.dtype != np.float32:
        a = a.astype(np.float64)
    p = _prec(a.dtype)
    with np.errstate(all="ignore"):
        return _sincos(p, a)


# ----------------------------------------------------------------------
# planes (make_uav) and the normal equations (accumulate, invert)


class _Planes:
    """The state of N cases: what aoa_add stores, as (M, N) arrays."""


def _make_planes(p: _Prec, pos, az, el):
    """make_uav for every UAV of every case; returns (_Planes, status)
    with status the first failing UAV's code per case (0 if none)."""
    n, m = az.shape
    px = np.ascontiguousarray(pos[:, :, 0].T)  # (M, N)
    py = np.ascontiguousarray(pos[:, :, 1].T)
    pz = np.ascontiguousarray(pos[:, :, 2].T)
    azt = np.ascontiguousarray(az.T)
    elt = np.ascontiguousarray(el.T)
    ox, oy, oz = px[0], py[0], pz[0]  # origin: the first UAV

    nonfinite = ~(_finite(px) & _finite(py) & _finite(pz) & _finite(azt)
                  & _finite(elt))
    out_of_range = (_absval(azt) > p.AZ_LIMIT) | (_absval(elt) > p.HALF_PI)

    s = _Planes()
    s.ox, s.oy, s.oz = ox, oy, oz
    s.r0 = px - ox
    s.r1 = py - oy
    s.r2 = pz - oz
    sa, ca = _sincos(p, azt)
    se, ce = _sincos(p, elt)
    s.a0 = sa
    s.a1 = -ca
    s.ab = s.a0 * s.r0 + s.a1 * s.r1
    s.e0 = se * ca
    s.e1 = se * sa
    s.e2 = -ce
    s.eb = (s.e0 * s.r0 + s.e1 * s.r1) + s.e2 * s.r2
    overflow = ~(_finite(s.ab) & _finite(s.eb))
    _check_dtypes(p, s.r0, s.a0, s.a1, s.ab, s.e0, s.e1, s.e2, s.eb)

    code = np.where(nonfinite, st.ERR_NONFINITE,
                    np.where(out_of_range, st.ERR_RANGE,
                             np.where(overflow, st.ERR_OVERFLOW, st.OK)))
    bad = code != st.OK
    first = bad.argmax(axis=0)
    status = np.where(bad.any(axis=0), code[first, np.arange(n)], st.OK)
    s.m = m
    return s, status.astype(np.int32)


def _accumulate(p: _Prec, s: _Planes):
    """The normal equations N (xx xy xz yy yz zz) and A^T b, summed UAV by
    UAV, azimuth plane then elevation plane (C accumulate)."""
    n = s.ox.shape[0]
    nrm = [np.zeros(n, p.t) for _ in range(6)]
    rhs = [np.zeros(n, p.t) for _ in range(3)]
    # element-wise products, all UAVs at once
    aa0 = s.a0 * s.a0
    aa1 = s.a0 * s.a1
    aa3 = s.a1 * s.a1
    ar0 = s.a0 * s.ab
    ar1 = s.a1 * s.ab
    ee0 = s.e0 * s.e0
    ee1 = s.e0 * s.e1
    ee2 = s.e0 * s.e2
    ee3 = s.e1 * s.e1
    ee4 = s.e1 * s.e2
    ee5 = s.e2 * s.e2
    er0 = s.e0 * s.eb
    er1 = s.e1 * s.eb
    er2 = s.e2 * s.eb
    n0, n1, n2, n3, n4, n5 = nrm
    r0, r1, r2 = rhs
    for i in range(s.m):
        n0 = n0 + aa0[i]
        n1 = n1 + aa1[i]
        n3 = n3 + aa3[i]
        r0 = r0 + ar0[i]
        r1 = r1 + ar1[i]
        n0 = n0 + ee0[i]
        n1 = n1 + ee1[i]
        n2 = n2 + ee2[i]
        n3 = n3 + ee3[i]
        n4 = n4 + ee4[i]
        n5 = n5 + ee5[i]
        r0 = r0 + er0[i]
        r1 = r1 + er1[i]
        r2 = r2 + er2[i]
    _check_dtypes(p, n0, n1, n2, n3, n4, n5, r0, r1, r2)
    return (n0, n1, n2, n3, n4, n5), (r0, r1, r2)


def _frob2(p: _Prec, s6):
    diag = (s6[0] * s6[0] + s6[3] * s6[3]) + s6[5] * s6[5]
    off = (s6[1] * s6[1] + s6[2] * s6[2]) + s6[4] * s6[4]
    return diag + p.TWO * off


def _invert(p: _Prec, nm):
    """Cofactor inverse; returns (inv6, ok) with ok False where the C code
    returns AOA_ERR_ILL_CONDITIONED."""
    c = (
        nm[3] * nm[5] - nm[4] * nm[4],
        nm[2] * nm[4] - nm[1] * nm[5],
        nm[1] * nm[4] - nm[2] * nm[3],
        nm[0] * nm[5] - nm[2] * nm[2],
        nm[1] * nm[2] - nm[0] * nm[4],
        nm[0] * nm[3] - nm[1] * nm[1],
    )
    det = (nm[0] * c[0] + nm[1] * c[1]) + nm[2] * c[2]
    ok = det > p.ZERO
    rc2 = (det / _frob2(p, nm)) * (det / _frob2(p, c))
    ok &= rc2 >= p.RCOND_MIN2
    idet = p.ONE / det
    inv = tuple(ck * idet for ck in c)
    _check_dtypes(p, det, rc2, *inv)
    return inv, ok


def _symv(s6, v):
    return (
        (s6[0] * v[0] + s6[1] * v[1]) + s6[2] * v[2],
        (s6[1] * v[0] + s6[3] * v[1]) + s6[4] * v[2],
        (s6[2] * v[0] + s6[4] * v[1]) + s6[5] * v[2],
    )


def _to_world(s: _Planes, rel):
    """rel + origin; ok False where C's to_world returns AOA_ERR_OVERFLOW."""
    out = (rel[0] + s.ox, rel[1] + s.oy, rel[2] + s.oz)
    ok = _finite(out[0]) & _finite(out[1]) & _finite(out[2])
    return out, ok


# ----------------------------------------------------------------------
# CIS


def _residuals(s: _Planes, u):
    """C residuals: signed distances a . u - b to every azimuth and
    elevation plane, (M, N) each."""
    ea = (s.a0 * u[0] + s.a1 * u[1]) - s.ab
    ee = ((s.e0 * u[0] + s.e1 * u[1]) + s.e2 * u[2]) - s.eb
    return ea, ee


def _cis_step(p: _Prec, s: _Planes, inv, u):
    """One fixed-point step (C cis_step)."""
    ea, ee = _residuals(s, u)  # (M, N)
    sa = _sign(p, ea)
    se = _sign(p, ee)
    aea = _absval(ea)
    aee = _absval(ee)
    ga0 = s.a0 * sa
    ga1 = s.a1 * sa
    ge0 = s.e0 * se
    ge1 = s.e1 * se
    ge2 = s.e2 * se
    n = u[0].shape[0]
    total = np.zeros(n, p.t)
    g0 = np.zeros(n, p.t)
    g1 = np.zeros(n, p.t)
    g2 = np.zeros(n, p.t)
    for i in range(s.m):
        total = total + aea[i]
        g0 = g0 + ga0[i]
        g1 = g1 + ga1[i]
        total = total + aee[i]
        g0 = g0 + ge0[i]
        g1 = g1 + ge1[i]
        g2 = g2 + ge2[i]
    r = total / p.t(2 * s.m)
    v = (s.rhs[0] + r * g0, s.rhs[1] + r * g1, s.rhs[2] + r * g2)
    _check_dtypes(p, total, g0, g1, g2, r, *v)
    return _symv(inv, v)


def _abs_residuals(s: _Planes, u):
    ea, ee = _residuals(s, u)
    return _absval(ea), _absval(ee)


def _dist2(s: _Planes, u):
    dx = u[0] - s.r0
    dy = u[1] - s.r1
    dz = u[2] - s.r2
    return (dx * dx + dy * dy) + dz * dz


def _cis_finish(p: _Prec, s: _Planes, u, v):
    """Radius and noise estimates (C cis_finish)."""
    c = _absval(s.e2)  # |cos el|, (M, N)
    ua, ue = _abs_residuals(s, u)
    va, ve = _abs_residuals(s, v)
    w2 = _dist2(s, u) * (c * c + p.ONE)
    w1 = np.sqrt(_dist2(s, v)) * (c + p.ONE)
    n = u[0].shape[0]
    su = np.zeros(n, p.t)
    sv = np.zeros(n, p.t)
    d1 = np.zeros(n, p.t)
    d2 = np.zeros(n, p.t)
    for i in range(s.m):
        su = su + ua[i]
        su = su + ue[i]
        sv = sv + va[i]
        sv = sv + ve[i]
        d2 = d2 + w2[i]
        d1 = d1 + w1[i]
    twom = p.t(2 * s.m)
    radius = su / twom
    sigma2_paper = (su * su) / d2
    q = sv / d1
    sigma2 = ((p.HALF_PI * q) * q) * (twom / (twom - p.THREE))
    _check_dtypes(p, su, sv, d1, d2, radius, sigma2_paper, sigma2)
    # C: OVERFLOW for an infinite range sum, DEGENERATE for a zero one
    ranges = np.where(~(_finite(d1) & _finite(d2)), st.ERR_OVERFLOW,
                      np.where(~((d1 > p.ZERO) & (d2 > p.ZERO)),
                               st.ERR_DEGENERATE, st.OK))
    return radius, sigma2_paper, sigma2, ranges


# ----------------------------------------------------------------------
# public functions


def _input_status(pre):
    """check_arrays and the per-UAV checks (first failing UAV decides).
    Returns (precision, planes or None, status)."""
    p = _prec(pre.dtype)
    n, m = pre.n, pre.m
    if m < MIN_UAVS:
        return p, None, np.full(n, st.ERR_TOO_FEW, np.int32)
    if m > MAX_UAVS:
        return p, None, np.full(n, st.ERR_TOO_MANY, np.int32)
    s, status = _make_planes(p, pre.pos, pre.az, pre.el)
    return p, s, status


def _nan(p: _Prec, shape):
    return np.full(shape, p.NAN, p.t)


def _finish_status(status, pre, on_error):
    status = status.astype(np.int32).reshape(pre.batch_shape)
    if on_error == "raise":
        st.raise_on_error(status)
    return status


def msd_ls(positions, azimuth, elevation, *, on_error="raise") -> MSDResult:
    """MSD-LS, bit for bit as ``aoa_msd_ls_f32``/``aoa_msd_ls_f64``.

    Parameters and result as :func:`pyaoa.msd_ls`: ``positions (..., M, 3)``,
    ``azimuth``/``elevation (..., M)`` in radians; ``on_error`` ``"raise"``
    (raise :class:`pyaoa.AOAError` for the first failing case) or ``"nan"``
    (NaN outputs and a non-zero status for failing cases).
    """
    check_on_error(on_error)
    pre = prepare(positions, azimuth, elevation)
    n = pre.n
    with np.errstate(all="ignore"):
        p, s, status = _input_status(pre)
        pos = _nan(p, (n, 3))
        if s is not None and n:
            nrm, rhs = _accumulate(p, s)
            inv, ok = _invert(p, nrm)
            status = np.where((status == st.OK) & ~ok,
                              st.ERR_ILL_CONDITIONED, status)
            rel = _symv(inv, rhs)
            out, ok = _to_world(s, rel)
            status = np.where((status == st.OK) & ~ok, st.ERR_OVERFLOW, status)
            good = status == st.OK
            for k in range(3):
                pos[:, k] = np.where(good, out[k], p.NAN)
    status = _finish_status(status, pre, on_error)
    return MSDResult(position=pos.reshape(pre.batch_shape + (3,)),
                     status=status)


def cis(positions, azimuth, elevation, iterations=3, init=None, *,
        on_error="raise") -> CISResult:
    """CIS, bit for bit as ``aoa_cis_f32``/``aoa_cis_f64``.

    ``iterations`` is K (0 .. 1000; larger gives AOA_ERR_ITERATIONS);
    ``init (..., 3)`` the start point (default: the MSD-LS estimate).
    Other parameters as :func:`msd_ls`.
    """
    check_on_error(on_error)
    k_iter = check_count(iterations, "iterations")
    pre = prepare(positions, azimuth, elevation, init)
    n = pre.n
    with np.errstate(all="ignore"):
        p, s, status = _input_status(pre)
        pos = _nan(p, (n, 3))
        radius = _nan(p, n)
        sig_p = _nan(p, n)
        sig = _nan(p, n)
        # aoa_solve_cis: iterations, then init, then the inverse
        if k_iter > MAX_ITERATIONS:
            status = np.where(status == st.OK, st.ERR_ITERATIONS, status)
        if pre.init is not None:
            ini = pre.init
            ok = _finite(ini[:, 0]) & _finite(ini[:, 1]) & _finite(ini[:, 2])
            status = np.where((status == st.OK) & ~ok, st.ERR_NONFINITE, status)
        if s is not None and n and k_iter <= MAX_ITERATIONS:
            nrm, rhs = _accumulate(p, s)
            s.rhs = rhs
            inv, ok = _invert(p, nrm)
            status = np.where((status == st.OK) & ~ok,
                              st.ERR_ILL_CONDITIONED, status)
            ls = _symv(inv, rhs)  # MSD-LS
            if pre.init is not None:
                u = (ini[:, 0] - s.ox, ini[:, 1] - s.oy, ini[:, 2] - s.oz)
            else:
                u = ls
            for _ in range(k_iter):
                u = _cis_step(p, s, inv, u)
            r, sp_, sg, ranges = _cis_finish(p, s, u, ls)
            out, ok = _to_world(s, u)
            status = np.where((status == st.OK) & ~ok, st.ERR_OVERFLOW, status)
            status = np.where(status == st.OK, ranges, status)
            ok = _finite(r) & _finite(sp_) & _finite(sg)
            status = np.where((status == st.OK) & ~ok, st.ERR_OVERFLOW, status)
            good = status == st.OK
            for k in range(3):
                pos[:, k] = np.where(good, out[k], p.NAN)
            radius = np.where(good, r, p.NAN)
            sig_p = np.where(good, sp_, p.NAN)
            sig = np.where(good, sg, p.NAN)
    status = _finish_status(status, pre, on_error)
    b = pre.batch_shape
    return CISResult(position=pos.reshape(b + (3,)), status=status,
                     radius=radius.reshape(b), sigma2_paper=sig_p.reshape(b),
                     sigma2=sig.reshape(b))


# ----------------------------------------------------------------------
# MSD-WLS (csrc/wls.template.c)


def _plane_scales(p: _Prec, s: _Planes, u, va, ve):
    """C plane_scales for every UAV: (qa, qe, code), (M, N) arrays; code is
    OVERFLOW where d^2 is not finite, DEGENERATE where it is not > 0."""
    dx = u[0] - s.r0
    dy = u[1] - s.r1
    dz = u[2] - s.r2
    h2 = dx * dx + dy * dy
    d2 = h2 + dz * dz
    floor2 = p.MIN_COS2 * d2
    code = np.where(~_finite(d2), st.ERR_OVERFLOW,
                    np.where(~(d2 > p.ZERO), st.ERR_DEGENERATE, st.OK))
    h2 = np.where(h2 < floor2, floor2, h2)
    return va * h2, ve * d2, code


def _first_code(code):
    """Per case, the code of the first UAV (index order) that has one: the C
    loops return at the first failing UAV."""
    bad = code != st.OK
    first = bad.argmax(axis=0)
    return np.where(bad.any(axis=0), code[first, np.arange(code.shape[1])],
                    st.OK)


def _weighted_normal(p: _Prec, s: _Planes, u, va, ve):
    """C weighted_normal: (rho2, nrm6, rhs3, ok)."""
    qa, qe, code_i = _plane_scales(p, s, u, va, ve)
    # C returns at the first failing UAV (UAV 0 is checked first, for
    # rho2, then all in order: the same first one).
    code = _first_code(code_i)
    rho2 = qe[0]
    wa = rho2 / qa
    we = rho2 / qe
    a0 = wa * s.a0
    a1 = wa * s.a1
    e0 = we * s.e0
    e1 = we * s.e1
    e2 = we * s.e2
    t_aa0 = a0 * s.a0
    t_aa1 = a0 * s.a1
    t_aa3 = a1 * s.a1
    t_ar0 = a0 * s.ab
    t_ar1 = a1 * s.ab
    t_ee0 = e0 * s.e0
    t_ee1 = e0 * s.e1
    t_ee2 = e0 * s.e2
    t_ee3 = e1 * s.e1
    t_ee4 = e1 * s.e2
    t_ee5 = e2 * s.e2
    t_er0 = e0 * s.eb
    t_er1 = e1 * s.eb
    t_er2 = e2 * s.eb
    n = rho2.shape[0]
    n0, n1, n2, n3, n4, n5 = (np.zeros(n, p.t) for _ in range(6))
    r0, r1, r2 = (np.zeros(n, p.t) for _ in range(3))
    for i in range(s.m):
        n0 = n0 + t_aa0[i]
        n1 = n1 + t_aa1[i]
        n3 = n3 + t_aa3[i]
        r0 = r0 + t_ar0[i]
        r1 = r1 + t_ar1[i]
        n0 = n0 + t_ee0[i]
        n1 = n1 + t_ee1[i]
        n2 = n2 + t_ee2[i]
        n3 = n3 + t_ee3[i]
        n4 = n4 + t_ee4[i]
        n5 = n5 + t_ee5[i]
        r0 = r0 + t_er0[i]
        r1 = r1 + t_er1[i]
        r2 = r2 + t_er2[i]
    _check_dtypes(p, rho2, n0, n1, n2, n3, n4, n5, r0, r1, r2)
    return rho2, (n0, n1, n2, n3, n4, n5), (r0, r1, r2), code


def _weighted_rss(p: _Prec, s: _Planes, u, x, va, ve):
    """C weighted_rss: sum_j e_j^2 / q_j, residuals at x, scales from u."""
    ea, ee = _residuals(s, x)
    qa, qe, _ = _plane_scales(p, s, u, va, ve)
    ta = (ea * ea) / qa
    te = (ee * ee) / qe
    total = np.zeros(x[0].shape[0], p.t)
    for i in range(s.m):
        total = total + ta[i]
        total = total + te[i]
    return total


def _sym_full(s6):
    return (s6[0], s6[1], s6[2], s6[1], s6[3], s6[4], s6[2], s6[4], s6[5])


def _ls_sandwich(p: _Prec, s: _Planes, inv, u, va, ve, rho2):
    """C ls_sandwich: N^-1 (sum (q/rho2) a a^T) N^-1, upper triangle; code."""
    qa, qe, code_i = _plane_scales(p, s, u, va, ve)
    ga = qa / rho2
    ge = qe / rho2
    t = [
        ((ga * s.a0) * s.a0, (ga * s.a0) * s.a1, (ga * s.a1) * s.a1),
        ((ge * s.e0) * s.e0, (ge * s.e0) * s.e1, (ge * s.e0) * s.e2,
         (ge * s.e1) * s.e1, (ge * s.e1) * s.e2, (ge * s.e2) * s.e2),
    ]
    n = rho2.shape[0]
    mq = [np.zeros(n, p.t) for _ in range(6)]
    for i in range(s.m):
        mq[0] = mq[0] + t[0][0][i]
        mq[1] = mq[1] + t[0][1][i]
        mq[3] = mq[3] + t[0][2][i]
        mq[0] = mq[0] + t[1][0][i]
        mq[1] = mq[1] + t[1][1][i]
        mq[2] = mq[2] + t[1][2][i]
        mq[3] = mq[3] + t[1][3][i]
        mq[4] = mq[4] + t[1][4][i]
        mq[5] = mq[5] + t[1][5][i]
    fi = _sym_full(inv)
    fm = _sym_full(mq)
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
    return tuple(cov), _first_code(code_i)


def _wls_variances(p: _Prec, sigma):
    """C wls_variances: (va, ve, ok) for sigma None or a pair (2,) / (..., 2)
    broadcast over the batch (an extension of the C API, per case)."""
    one = p.t(1.0)
    if sigma is None:
        return one, one, True
    s0, s1 = sigma[..., 0], sigma[..., 1]
    ok = _finite(s0) & _finite(s1) & (s0 > p.ZERO) & (s1 > p.ZERO)
    va = s0 * s0
    ve = s1 * s1
    ok &= (va > p.ZERO) & (ve > p.ZERO) & _finite(va) & _finite(ve)
    return va, ve, ok


def msd_wls(positions, azimuth, elevation, passes=1, sigma=None, *,
            on_error="raise") -> WLSResult:
    """MSD-WLS, bit for bit as ``aoa_msd_wls_f32``/``aoa_msd_wls_f64``.

    ``passes`` is P (0 .. 100; larger gives AOA_ERR_ITERATIONS); ``sigma``
    None (unknown, equal: estimated), a scalar, or ``(..., 2)`` =
    (sigma_az, sigma_el) in rad broadcast with the batch (as
    :func:`pyaoa.msd_wls`).
    Other parameters as :func:`msd_ls`.
    """
    check_on_error(on_error)
    n_pass = check_count(passes, "passes")
    pre = prepare(positions, azimuth, elevation)
    pre, sig = prepare_sigma(pre, sigma)
    n = pre.n
    with np.errstate(all="ignore"):
        p, s, status = _input_status(pre)
        pos = _nan(p, (n, 3))
        cov = _nan(p, (n, 3, 3))
        s2o = _nan(p, n)
        if n_pass > MAX_PASSES:
            status = np.where(status == st.OK, st.ERR_ITERATIONS, status)
        va, ve, ok = _wls_variances(p, sig)
        status = np.where((status == st.OK) & ~np.asarray(ok), st.ERR_SIGMA,
                          status)
        if s is not None and n and n_pass <= MAX_PASSES:
            nrm, rhs = _accumulate(p, s)
            inv, ok = _invert(p, nrm)
            status = np.where((status == st.OK) & ~ok,
                              st.ERR_ILL_CONDITIONED, status)
            u = _symv(inv, rhs)
            builds = n_pass if n_pass > 0 else 1
            for k in range(builds):
                uw = u
                rho2, nw, rw, code = _weighted_normal(p, s, uw, va, ve)
                status = np.where(status == st.OK, code, status)
                iw, ok = _invert(p, nw)
                status = np.where((status == st.OK) & ~ok,
                                  st.ERR_ILL_CONDITIONED, status)
                if k < n_pass:
                    u = _symv(iw, rw)
            ur = u
            if n_pass == 0:
                ur = _symv(iw, rw)  # the weighted solution, for sigma^2 only
                iw, code = _ls_sandwich(p, s, inv, uw, va, ve, rho2)
                status = np.where(status == st.OK, code, status)
            s2 = _weighted_rss(p, s, uw, ur, va, ve) / (p.t(2 * s.m) - p.THREE)
            f = rho2 if sig is not None else s2 * rho2
            c6 = tuple(f * ck for ck in iw)
            ok = np.ones(n, bool)
            for ck in c6:
                ok &= _finite(ck)
            ok &= _finite(s2)
            status = np.where((status == st.OK) & ~ok, st.ERR_OVERFLOW, status)
            neg = (c6[0] < p.ZERO) | (c6[3] < p.ZERO) | (c6[5] < p.ZERO)
            status = np.where((status == st.OK) & neg, st.ERR_ILL_CONDITIONED,
                              status)
            out, ok = _to_world(s, u)
            status = np.where((status == st.OK) & ~ok, st.ERR_OVERFLOW, status)
            good = status == st.OK
            for k in range(3):
                pos[:, k] = np.where(good, out[k], p.NAN)
            full = _sym_full(c6)
            for r in range(3):
                for c in range(3):
                    cov[:, r, c] = np.where(good, full[3 * r + c], p.NAN)
            s2o = np.where(good, s2, p.NAN)
    status = _finish_status(status, pre, on_error)
    b = pre.batch_shape
    return WLSResult(position=pos.reshape(b + (3,)), status=status,
                     covariance=cov.reshape(b + (3, 3)), sigma2=s2o.reshape(b))
