"""Result objects returned by the estimators (extension and reference alike).

One frozen dataclass per estimator, generated from its entry in
:data:`pyaoa._estimators.ESTIMATORS`: the fields of the table (``position``
first) with ``status`` after the position, and an ``ok`` mask.  They
pickle and copy like any module-level dataclass.
"""

from __future__ import annotations

from dataclasses import field, make_dataclass

import numpy as np

from ._estimators import ESTIMATORS, Estimator

__all__ = ["MSDResult", "CISResult", "WLSResult"]

_STATUS_DOC = ("per-case status code (0 = success; names in "
               ":data:`pyaoa.STATUS_NAMES`, :func:`pyaoa.status_name`)")


def _ok(self) -> np.ndarray:
    """Boolean mask of the cases that succeeded."""
    return self.status == 0


def _shape_doc(shape) -> str:
    return "(...)" if not shape else "(..., " + ", ".join(map(str, shape)) + ")"


def _make(e: Estimator) -> type:
    first, *rest = e.fields
    names = [(first.name, first.shape, first.doc),
             ("status", (), _STATUS_DOC)] + [(f.name, f.shape, f.doc)
                                             for f in rest]
    doc = [f"Result of :func:`pyaoa.{e.name}` ({e.title}).", "",
           "Attributes", "----------"]
    for name, shape, text in names:
        kind = "int32" if name == "status" else "float32 or float64"
        doc += [f"{name} : ndarray of {kind}, shape {_shape_doc(shape)}",
                f"    {text[0].upper()}{text[1:]}."]
    cls = make_dataclass(
        e.result_class,
        [(name, np.ndarray, field()) for name, _, _ in names],
        namespace={"ok": property(_ok), "__module__": __name__,
                   "__doc__": "\n".join(doc)},
        frozen=True,
    )
    return cls


for _e in ESTIMATORS.values():
    if _e.base is None:  # a direction twin returns its base's class
        globals()[_e.result_class] = _make(_e)
del _e

# the names, for readers and linters (the classes are the generated ones)
MSDResult = globals()["MSDResult"]
CISResult = globals()["CISResult"]
WLSResult = globals()["WLSResult"]
