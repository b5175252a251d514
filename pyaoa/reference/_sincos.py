"""``aoa_sincos_f32`` / ``aoa_sincos_f64`` (``csrc/sincos.template.c``,
constants in ``csrc/sincos.c``), operation for operation."""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from ._precision import F32, Prec, check_dtypes, prec_of


def sincos_prec(p: Prec, x: np.ndarray):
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
    if p is F32:  # REDUCE_TAIL
        tl = ((e - y * p.P3) - y * p.P4) - y * p.P5
    else:
        tl = (e - y * p.P3) - y * p.P4

    z = th * th
    if p is F32:  # POLY_SIN(z) * z * th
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
    if p is F32:  # POLY_COS(z) * z * z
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
    check_dtypes(p, s, c)
    return s, c


def sincos(x: ArrayLike) -> tuple[np.ndarray, np.ndarray]:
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
    p = prec_of(a.dtype)
    with np.errstate(all="ignore"):
        return sincos_prec(p, a)

