"""``aoa_sincos_f32`` / ``aoa_sincos_f64`` and the kernels the estimators
inline (``csrc/sincos.template.c``, constants in ``csrc/sincos_consts.h``),
operation for operation."""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from ._precision import F32, Prec, absval, check_dtypes, prec_of


def _reduced(p: Prec, x: np.ndarray):
    """C sincos_reduced: (sin r, cos r, k mod 4), r = x - k pi/2."""
    t = x * p.INV_PIO2 + p.ROUND
    k = t - p.ROUND
    bits = t.view(np.uint32 if p is F32 else np.uint64)
    q = (bits & 3).astype(np.uint32)  # k mod 4, from the low bits of t
    r = x - k * p.PIO2_1  # exact
    r = r - k * p.PIO2_2
    r = r - k * p.PIO2_3
    z = r * r
    if p is F32:  # POLY_SIN(z), POLY_COS(z)
        ps = (p.S0 * z + p.S1) * z - p.S2
        pc = (p.C0 * z - p.C1) * z + p.C2
    else:
        ps = ((((p.S0 * z - p.S1) * z + p.S2) * z - p.S3) * z + p.S4) * z - p.S5
        pc = ((((p.C0 * z + p.C1) * z - p.C2) * z + p.C3) * z - p.C4) * z + p.C5
    sp = r + (r * z) * ps
    cp = (p.ONE - p.HALF * z) + (z * z) * pc
    return sp, cp, q


def sincos_line(p: Prec, x: np.ndarray):
    """C sincos_line: sin x, cos x up to a common sign (that of x modulo
    pi), and the flag (True: negated)."""
    sp, cp, q = _reduced(p, x)
    odd = (q & 1) != 0
    s = np.where(odd, cp, sp)
    c = np.where(odd, -sp, cp)
    return s, c, (q & 2) != 0


def sincos_prec(p: Prec, x: np.ndarray):
    """aoa_sincos_f32 / aoa_sincos_f64 on an array of the precision."""
    ok = absval(x) <= p.ANGLE_LIMIT  # False for NaN, inf and beyond
    zero = x == p.ZERO  # sin(+-0) = +-0 (= x), cos = 1
    sl, cl, neg = sincos_line(p, np.where(ok, x, p.ZERO))
    s = np.where(neg, -sl, sl)
    c = np.where(neg, -cl, cl)
    s = np.where(zero, x, s)
    c = np.where(zero, p.ONE, c)
    s = np.where(ok, s, p.NAN)
    c = np.where(ok, c, p.NAN)
    check_dtypes(p, s, c)
    return s, c


def sincos(x: ArrayLike) -> tuple[np.ndarray, np.ndarray]:
    """Sine and cosine with the bits of the C core's ``aoa_sincos_*``.

    The estimators' own sincos (a Cody-Waite reduction and minimax
    polynomials, within 2 ulp), so that bearings become the same planes
    in NumPy as in C on every machine (NumPy's ``np.sin`` is not bit-stable
    across CPUs).

    Parameters
    ----------
    x : array_like
        Angles, radians.  float32 (and float16) input runs the float32
        algorithm (``aoa_sincos_f32``), anything else float64.

    Returns
    -------
    s : ndarray
        Sine, of the shape of ``x`` (0-d for a scalar).  NaN, +-inf and
        ``|x|`` beyond ``AOA_ANGLE_LIMIT`` (2 pi rounded to the precision)
        give NaN.
    c : ndarray
        Cosine, likewise.

    Examples
    --------
    >>> import numpy as np, pyaoa.reference
    >>> s, c = pyaoa.reference.sincos(np.float32(0.5))
    >>> s.dtype, bool(abs(s - np.sin(0.5)) < 1e-7), bool(abs(c - np.cos(0.5)) < 1e-7)
    (dtype('float32'), True, True)
    >>> pyaoa.reference.sincos(np.array([0.0, np.nan]))[1]
    array([ 1., nan])
    """
    a = np.asarray(x)
    if a.dtype == np.float16:
        a = a.astype(np.float32)
    if a.dtype != np.float32:
        a = a.astype(np.float64)
    p = prec_of(a.dtype)
    with np.errstate(all="ignore"):
        return sincos_prec(p, a)
