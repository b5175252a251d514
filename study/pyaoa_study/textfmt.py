"""Number formatting shared by the claims table and the report."""

from __future__ import annotations

import math

__all__ = ["f", "pm", "lvl"]


def f(v, nd=2) -> str:
    """A number with ``nd`` decimals; ``-`` for None, nan / inf / -inf."""
    if v is None:
        return "-"
    try:
        v = float(v)
    except (TypeError, ValueError):
        return str(v)
    if math.isnan(v):
        return "nan"
    if math.isinf(v):
        return "inf" if v > 0 else "-inf"
    return f"{v:.{nd}f}"


def pm(v, se, nd=2) -> str:
    """``v ± se``, both with ``nd`` decimals."""
    return f"{f(v, nd)} ± {f(se, nd)}"


def lvl(s) -> str:
    """A noise level (dB) or a count, shortest form (``-30``, ``-2.5``)."""
    return f"{float(s):g}"
