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


# Values exactly as written in csrc/sincos_consts.h, aoa_f32.c, aoa_f64.c,
# aoa3d.h.  The sincos polynomial coefficients keep the sign they have in
# the C source's POLY_SIN / POLY_COS (subtracted ones are stored positive).
F32 = Prec(
    np.float32,
    ZERO=0.0, ONE=1.0, TWO=2.0, THREE=3.0, HALF=0.5,
    INV_PIO2=float.fromhex("0x1.45f306p-1"),
    ROUND=float.fromhex("0x1.8p23"),
    PIO2_1=float.fromhex("0x1.921fbp0"),
    PIO2_2=float.fromhex("0x1.5110bp-22"),
    PIO2_3=float.fromhex("0x1.184698p-44"),
    S0=-1.9515295891e-4, S1=8.3321608736e-3, S2=1.6666654611e-1,
    C0=2.443315711809948e-5, C1=1.388731625493765e-3, C2=4.166664568298827e-2,
    RCOND_MIN=1e-5,
    ANGLE_LIMIT=6.28318548,
    HALF_PI=1.57079637,
    NAN=np.nan,
)
# RCOND_MIN * RCOND_MIN is a float product in C (FLT_EVAL_METHOD 0).
F32.RCOND_MIN2 = F32.RCOND_MIN * F32.RCOND_MIN
F32.MIN_COS2 = np.float32(1e-4)  # AOA_WLS_MIN_COS2_F32
F32.NORMAL_MIN = np.finfo(np.float32).tiny  # FLT_MIN

F64 = Prec(
    np.float64,
    ZERO=0.0, ONE=1.0, TWO=2.0, THREE=3.0, HALF=0.5,
    INV_PIO2=float.fromhex("0x1.45f306dc9c883p-1"),
    ROUND=float.fromhex("0x1.8p52"),
    PIO2_1=float.fromhex("0x1.921fb54442d18p+0"),
    PIO2_2=float.fromhex("0x1.1a62633145c00p-54"),
    PIO2_3=float.fromhex("0x1.b839a252049c1p-104"),
    S0=1.58962301576546568060e-10, S1=2.50507477628578072866e-8,
    S2=2.75573136213857245213e-6, S3=1.98412698295895385996e-4,
    S4=8.33333333332211858878e-3, S5=1.66666666666666307295e-1,
    C0=-1.13585365213876817300e-11, C1=2.08757008419747316778e-9,
    C2=2.75573141792967388112e-7, C3=2.48015872888517045348e-5,
    C4=1.38888888888730564116e-3, C5=4.16666666666665929218e-2,
    RCOND_MIN=1e-10,
    ANGLE_LIMIT=6.283185307179586,
    HALF_PI=1.5707963267948966,
    NAN=np.nan,
)
F64.RCOND_MIN2 = F64.RCOND_MIN * F64.RCOND_MIN
F64.MIN_COS2 = np.float64(1e-4)  # AOA_WLS_MIN_COS2_F64
F64.NORMAL_MIN = np.finfo(np.float64).tiny  # DBL_MIN

# Bit patterns of the float32 constants as gcc rounds the C literals (a
# decimal -> double -> float conversion could in principle round twice).
F32_BITS = {
    "INV_PIO2": 0x3F22F983, "ROUND": 0x4B400000, "PIO2_1": 0x3FC90FD8,
    "PIO2_2": 0x34A88858, "PIO2_3": 0x298C234C,
    "S0": 0xB94CA1F9, "S1": 0x3C08839E, "S2": 0x3E2AAAA3,
    "C0": 0x37CCF5CE, "C1": 0x3AB6061A, "C2": 0x3D2AAAA5,
    "RCOND_MIN": 0x3727C5AC, "RCOND_MIN2": 0x2EDBE6FE,
    "ANGLE_LIMIT": 0x40C90FDB, "HALF_PI": 0x3FC90FDB, "NAN": 0x7FC00000,
    "MIN_COS2": 0x38D1B717,
}
for _name, _bits in F32_BITS.items():
    _got = int(np.asarray(getattr(F32, _name)).view(np.uint32))
    if _got != _bits:  # pragma: no cover - a NumPy rounding surprise
        raise ImportError(f"pyaoa.reference: float32 constant {_name} is "
                          f"{_got:#010x}, C has {_bits:#010x}")
if int(np.asarray(F64.NAN).view(np.uint64)) != 0x7FF8000000000000:
    raise ImportError("pyaoa.reference: NaN is not the C core's NAN")
del _name, _bits, _got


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


def sign(p: Prec, e):
    """C ``(T)(e > 0) - (T)(e < 0)``."""
    return (e > p.ZERO).astype(p.t) - (e < p.ZERO).astype(p.t)

