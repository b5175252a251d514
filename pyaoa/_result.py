"""Result objects returned by the estimators (extension and reference alike).

One frozen dataclass per estimator: the fields of its entry in
:data:`pyaoa._estimators.ESTIMATORS` (``position`` first) with ``status``
after the position, its docstring generated from the entry, and an ``ok``
mask; and :class:`FDEResult`, whose ``excluded`` has one value per UAV
(no fixed width: FDE is not an entry of that table).

They behave like a named tuple of their fields, in that order (unpacking,
``r._asdict()``, ``r._fields``); a single case (no batch dimensions) holds
NumPy scalars, not 0-d arrays, in its per-case scalar fields.  They pickle
and copy like any module-level dataclass.
"""

from __future__ import annotations

from dataclasses import dataclass, fields
from typing import Any, ClassVar, Dict, Iterator, Tuple

import numpy as np

from ._estimators import ESTIMATORS, Estimator, Field

__all__ = ["MSDResult", "CISResult", "WLSResult", "FDEResult"]


class _Result:
    """What every result class adds to its generated fields."""

    __slots__ = ()
    _fields: ClassVar[Tuple[str, ...]]

    @property
    def ok(self) -> Any:
        """Boolean mask of the cases that succeeded (``status == 0``)."""
        return getattr(self, "status") == 0

    def __iter__(self) -> Iterator[Any]:
        """The fields in order, so that results unpack like a tuple."""
        return (getattr(self, name) for name in self._fields)

    def __len__(self) -> int:
        return len(self._fields)

    def _asdict(self) -> Dict[str, Any]:
        """``{field name: value}``, in field order (as a named tuple's)."""
        return {name: getattr(self, name) for name in self._fields}

    def __post_init__(self) -> None:
        # A single case: 0-d arrays become NumPy scalars of the same dtype
        # (both front ends build results through here, so they agree).
        for name in self._fields:
            v = getattr(self, name)
            if isinstance(v, np.ndarray) and v.ndim == 0:
                object.__setattr__(self, name, v[()])


_STATUS = Field("status", (), "per-case status code (0 = success; "
                ":class:`pyaoa.Status`, :func:`pyaoa.status_name`)")


def _doc(e: Estimator) -> str:
    """The class docstring: the table's fields, ``status`` second."""
    first, *rest = e.fields
    names = [first, _STATUS, *rest]
    doc = [f"Result of :func:`pyaoa.{e.name}` ({e.title}).", "",
           "Unpacks as ``" + ", ".join(f.name for f in names) + "``; "
           "``_asdict()`` gives a dict in that order.  Per-case scalar fields "
           "are NumPy scalars for a single case, arrays for a batch.", "",
           "Attributes", "----------"]
    for f in names:
        kind = "int32" if f is _STATUS else "float32 or float64"
        shape = "".join(f", {d}" for d in f.shape)
        doc += [f"{f.name} : ndarray of {kind}, shape (...{shape})",
                f"    {f.doc[0].upper()}{f.doc[1:]}."]
    doc += ["ok : ndarray of bool, shape (...)",
            "    The cases that succeeded (``status == 0``)."]
    return "\n".join(doc)


def result_class(cls: type) -> type:
    """A frozen dataclass of the annotated fields, which are also its
    ``_fields``.  A class of the table (``ESTIMATORS[...].result_class``)
    gets its docstring from the table (tests/python/test_typing.py checks
    that the fields are the table's, in order)."""
    cls = dataclass(frozen=True)(cls)
    cls._fields = tuple(f.name for f in fields(cls))
    for e in ESTIMATORS.values():
        if e.result_class == cls.__name__ and e.base is None:
            cls.__doc__ = _doc(e)
    return cls


# Per-case scalar fields are ``Any``: an ndarray for a batch, a NumPy
# scalar for a single case.
@result_class
class MSDResult(_Result):
    position: np.ndarray
    status: Any


@result_class
class CISResult(_Result):
    position: np.ndarray
    status: Any
    radius: Any
    sigma2_paper: Any
    sigma2: Any


@result_class
class WLSResult(_Result):
    position: np.ndarray
    status: Any
    covariance: np.ndarray
    sigma2: Any


@result_class
class FDEResult(_Result):
    """Result of :func:`pyaoa.fde` (fault detection and exclusion).

    Attributes
    ----------
    position : ndarray of float32 or float64, shape (..., 3)
        MSD-WLS estimate from the UAVs kept; NaN where status != 0.
    status : ndarray of int32, shape (...)
        Per-case status code (0 = the consistency test passed, after
        ``n_excluded`` exclusions; ``AOA_ERR_UNTRUSTED``: still failing).
    covariance : ndarray, shape (..., 3, 3)
        Covariance of position (given sigmas), symmetric.
    statistic : ndarray, shape (...)
        Sum of squared weighted residuals of the kept UAVs' planes.
    threshold : ndarray, shape (...)
        Chi-square threshold for 2 M' - 3 degrees of freedom at ``pfa``.
    excluded : ndarray of bool, shape (..., M)
        True for every excluded UAV (all False where status != 0).
    n_excluded : ndarray of int32, shape (...)
        Number of excluded UAVs.

    Like every result it unpacks in field order, converts with
    ``_asdict()``, and holds NumPy scalars for a single case.
    """

    position: np.ndarray
    status: np.ndarray
    covariance: np.ndarray
    statistic: np.ndarray
    threshold: np.ndarray
    excluded: np.ndarray
    n_excluded: np.ndarray
