"""The constants of the C core in each precision, and the element-wise C
idioms (``x < 0 ? -x : x``, ``x - x == 0``, the sign) the reference uses.

Constants are NumPy scalars of the working type (``np.float32(...)``), so no
operation is promoted to float64; ``check_dtypes`` guards this.
"""

from __future__ import annotations

import numpy as np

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


class Prec:
    """The constants of one precision, as NumPy scalars of that type."""

    def __init__(self, t, **consts):
        self.t = t
        self.dtype = np.dtype(t)
        for name, value in consts.items():
            setattr(self, name, t(value))


def _prec(t, inv_pio2, round_, pio2, sin, cos, rcond_min, angle_limit,
          half_pi) -> Prec:
    """One precision's constants from the C values: the hex literals
    (``float.fromhex``: exact) ``INV_PIO2``, ``ROUND``, ``PIO2_1..3``, the
    sincos coefficients ``S0..``, ``C0..`` in order, and those common to
    both precisions or derived the same way in both."""
    p = Prec(t, ZERO=0.0, ONE=1.0, TWO=2.0, THREE=3.0, HALF=0.5, NAN=np.nan,
             INV_PIO2=float.fromhex(inv_pio2), ROUND=float.fromhex(round_),
             RCOND_MIN=rcond_min, ANGLE_LIMIT=angle_limit, HALF_PI=half_pi,
             MIN_COS2=1e-4,  # AOA_WLS_MIN_COS2_F32 / _F64
             NORMAL_MIN=np.finfo(t).tiny,  # FLT_MIN / DBL_MIN
             **{f"PIO2_{i}": float.fromhex(h) for i, h in enumerate(pio2, 1)},
             **{f"S{i}": v for i, v in enumerate(sin)},
             **{f"C{i}": v for i, v in enumerate(cos)})
    # RCOND_MIN * RCOND_MIN is a product in the type in C (FLT_EVAL_METHOD 0).
    p.RCOND_MIN2 = p.RCOND_MIN * p.RCOND_MIN
    return p


# Values exactly as written in csrc/sincos_consts.h, aoa_f32.c, aoa_f64.c,
# aoa3d.h.  The sincos polynomial coefficients keep the sign they have in
# the C source's POLY_SIN / POLY_COS (subtracted ones are stored positive).
F32 = _prec(
    np.float32, inv_pio2="0x1.45f306p-1", round_="0x1.8p23",
    pio2=("0x1.921fbp0", "0x1.5110bp-22", "0x1.184698p-44"),
    sin=(-1.9515295891e-4, 8.3321608736e-3, 1.6666654611e-1),
    cos=(2.443315711809948e-5, 1.388731625493765e-3, 4.166664568298827e-2),
    rcond_min=1e-5, angle_limit=6.28318548, half_pi=1.57079637)
F64 = _prec(
    np.float64, inv_pio2="0x1.45f306dc9c883p-1", round_="0x1.8p52",
    pio2=("0x1.921fb54442d18p+0", "0x1.1a62633145c00p-54",
          "0x1.b839a252049c1p-104"),
    sin=(1.58962301576546568060e-10, 2.50507477628578072866e-8,
         2.75573136213857245213e-6, 1.98412698295895385996e-4,
         8.33333333332211858878e-3, 1.66666666666666307295e-1),
    cos=(-1.13585365213876817300e-11, 2.08757008419747316778e-9,
         2.75573141792967388112e-7, 2.48015872888517045348e-5,
         1.38888888888730564116e-3, 4.16666666666665929218e-2),
    rcond_min=1e-10, angle_limit=6.283185307179586,
    half_pi=1.5707963267948966)
# (tests/python/test_bitexact.py checks the float32 bit patterns against
# the C literals as gcc rounds them)


def prec_of(dtype) -> Prec:
    return F32 if np.dtype(dtype) == np.float32 else F64


def check_dtypes(p: Prec, *arrays) -> None:
    """Guard against silent promotion (cheap: dtype checks only)."""
    for a in arrays:
        if a.dtype != p.dtype:  # pragma: no cover - a bug in this module
            raise AssertionError(f"reference: {a.dtype} where {p.dtype} expected")


def absval(x):
    """C ``x < 0 ? -x : x`` (keeps -0.0, unlike np.abs)."""
    return np.where(x < 0, -x, x)


def finite(x):
    """C ``x - x == 0``: false for NaN and +-inf."""
    return (x - x) == 0


def normal_ok(p: Prec, x):
    """C normal_ok for x >= 0 or NaN: a normal finite number."""
    return (x >= p.NORMAL_MIN) & (x < p.t(np.inf))


def sign(p: Prec, e):
    """C ``(T)(e > 0) - (T)(e < 0)``."""
    return (e > p.ZERO).astype(p.t) - (e < p.ZERO).astype(p.t)

