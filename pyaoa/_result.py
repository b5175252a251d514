"""Result objects returned by the estimators (extension and reference alike).

One frozen dataclass per estimator: the fields of its entry in
:data:`pyaoa._estimators.ESTIMATORS` (``position`` first) with ``status``
after the position, and an ``ok`` mask; and :class:`FDEResult`, whose
``excluded`` has one value per UAV (no fixed width: FDE is not an entry of
that table).  :data:`LAYOUTS` describes every class's fields; their
docstrings and the estimators' Returns sections are generated from it.

They are frozen dataclasses (a field cannot be reassigned; its arrays are
ordinary writable arrays) and sequences of their fields, in that order,
as a named tuple is (but not tuples: ``isinstance(r, tuple)`` is False):
unpacking and iteration, ``len(r)``, ``r[i]`` and ``r[i:j]`` (a tuple),
``reversed(r)``, ``r._fields``, ``r._asdict()``.  ``r == other`` is a bool:
True when ``other`` is a result of the same class whose every field has
the same dtype, shape and values (NaN equal to NaN, as the outputs of a
failed case are; -0.0 equal to 0.0); results are unhashable, as a tuple of
arrays is.  A single case (no batch dimensions) holds NumPy scalars, not
0-d arrays, in its per-case scalar fields.  They pickle, copy and deepcopy
like any module-level dataclass; the copy equals the original.  Not
supported: ``x in r`` (it compares ``x`` with the arrays by ``==``),
``index``, ``count``, ``+`` and ``_replace`` (use
:func:`dataclasses.replace`).
"""

from __future__ import annotations

import textwrap
from dataclasses import dataclass, fields, replace
from typing import Any, ClassVar, Dict, Iterator, List, Tuple

import numpy as np

from ._estimators import ESTIMATORS, FDE_FIELDS, Field

__all__ = ["MSDResult", "CISResult", "WLSResult", "FDEResult"]


def _same_values(a: Any, b: Any) -> bool:
    """One field of two results: the same dtype, shape and values, NaN
    equal to NaN (a failed case's outputs); -0.0 equals 0.0."""
    a, b = np.asarray(a), np.asarray(b)
    return (a.dtype == b.dtype and a.shape == b.shape
            and bool(np.array_equal(a, b, equal_nan=a.dtype.kind == "f")))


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

    def __getitem__(self, index):
        """Field ``index`` (an int), or a tuple of fields (a slice), as a
        named tuple's."""
        return tuple(self)[index]

    def __eq__(self, other: object) -> bool:
        """A bool, never an array: the same class, and every field of the
        same dtype, shape and values (NaN equal to NaN)."""
        if type(other) is not type(self):
            return NotImplemented
        return all(map(_same_values, self, other))

    # equal results may hold different (mutable) arrays: no hash, as a
    # tuple of arrays has none
    __hash__ = None  # type: ignore[assignment]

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
                ":class:`pyaoa.Status`, :func:`pyaoa.status_name`)", "int32")
_FDE = FDE_FIELDS  # position, covariance, statistic, threshold, n_excluded

#: function name -> (result class, title, fields in unpacking order): the
#: table's estimators, and FDE (its per-UAV ``excluded`` is bools here,
#: indices in a golden file)
LAYOUTS: Dict[str, Tuple[str, str, Tuple[Field, ...]]] = {
    e.name: (e.result_class, e.title, (e.fields[0], _STATUS, *e.fields[1:]))
    for e in ESTIMATORS.values() if e.base is None}
LAYOUTS["fde"] = ("FDEResult", "fault detection and exclusion", (
    replace(_FDE[0], doc="MSD-WLS estimate from the UAVs kept; NaN where "
            "status != 0"),
    replace(_STATUS, doc="per-case status code (0 = the consistency test "
            "passed, after ``n_excluded`` exclusions; ``AOA_ERR_UNTRUSTED``: "
            "still failing; :class:`pyaoa.Status`)"),
    *_FDE[1:4],
    Field("excluded", ("M",), "true for every excluded UAV (all False where "
          "status != 0)", "bool"),
    _FDE[4]))


def _wrap(text: str, indent: str, width: int) -> List[str]:
    return textwrap.wrap(text, width, initial_indent=indent,
                         subsequent_indent=indent)


def _fields_doc(name: str, heading: Tuple[str, ...] = (),
                width: int = 76) -> List[str]:
    """How the result of ``pyaoa.<name>`` unpacks, ``heading``, a numpydoc
    entry per field: what its class's and its function's docstrings say."""
    layout = LAYOUTS[name][2]
    doc = _wrap("A frozen sequence of ``" + ", ".join(
                f.name for f in layout) + "`` (not a tuple): it unpacks, "
                "iterates and indexes (``r[0]``, ``r[1:]``) in that order, "
                "``len(r)`` is " + str(len(layout)) + ", ``_asdict()`` gives "
                "a dict in that order.  ``==`` is a bool: the same class and "
                "every field of the same dtype, shape and values (NaN equal "
                "to NaN); unhashable; pickle, copy and deepcopy give an "
                "equal result.  No ``index``, ``count``, ``+``, ``in`` or "
                "``_replace`` (use :func:`dataclasses.replace`).  Per-case "
                "scalar fields are NumPy scalars for "
                "a single case, arrays for a batch (``...``: the batch "
                "dimensions).", "", width)
    doc += ["", *heading]
    for f in layout:
        shape = "".join(f", {d}" for d in f.shape)
        doc.append(f"{f.name} : ndarray of {f.kind}, shape (...{shape})")
        doc += _wrap(f"{f.doc[0].upper()}{f.doc[1:]}.", "    ", width)
    return doc


def returns_doc(name: str) -> str:
    """The Returns section of ``pyaoa.<name>``'s docstring (indented 4)."""
    lines = ["Returns", "-------", LAYOUTS[name][0]]
    lines += [f"    {x}" if x else "" for x in _fields_doc(name, width=68)]
    return "\n    ".join(lines).replace("\n    \n", "\n\n")


def in_batch(cls: type, batch: Tuple[int, ...], **flat: np.ndarray) -> Any:
    """``cls`` of the outputs of N cases (``(N, ...)`` arrays), each
    reshaped to ``batch + (...)``."""
    return cls(**{k: v.reshape(batch + v.shape[1:]) for k, v in flat.items()})


# the arguments of each estimator's call in its result class's Examples
_EXAMPLE_ARGS = {"msd_ls": "", "cis": ", iterations=3",
                 "msd_wls": ", sigma=0.01",
                 "fde": ", sigma=0.01, max_exclusions=1"}


def _example_doc(name: str, cls_name: str) -> List[str]:
    """The Examples of a result class: one case, unpacked in field order."""
    layout = LAYOUTS[name][2]
    return [
        ">>> import numpy as np, pyaoa",
        ">>> pos = np.array([[100., 0, 50], [0, 100, 50], [-100, 0, 80]])",
        ">>> az = np.arctan2(pos[:, 1], pos[:, 0])     # source at the origin",
        ">>> el = np.arctan2(pos[:, 2], np.hypot(pos[:, 0], pos[:, 1]))",
        f">>> r = pyaoa.{name}(pos, az, el{_EXAMPLE_ARGS[name]})",
        f">>> type(r).__name__, r._fields == {tuple(f.name for f in layout)!r}",
        f"('{cls_name}', True)",
        f">>> {', '.join(f.name for f in layout)} = r",
        ">>> bool(r.ok), pyaoa.status_name(status)",
        "(True, 'AOA_OK')"]


def result_class(cls: type) -> type:
    """A frozen dataclass of the annotated fields, which are also its
    ``_fields``, with its docstring from :data:`LAYOUTS`
    (tests/python/test_typing.py checks that the fields are the table's,
    in order)."""
    # eq=False: _Result's __eq__ (the generated one compares field tuples,
    # whose arrays have no truth value), and no generated __hash__
    cls = dataclass(frozen=True, eq=False)(cls)
    cls._fields = tuple(f.name for f in fields(cls))
    for name, (cls_name, title, _) in LAYOUTS.items():
        if cls_name == cls.__name__:
            cls.__doc__ = "\n".join(
                [f"Result of :func:`pyaoa.{name}` ({title}).", "",
                 *_fields_doc(name, ("Parameters", "----------")), "",
                 "Attributes", "----------",
                 "ok : ndarray of bool, shape (...)",
                 "    The cases that succeeded (``status == 0``).", "",
                 "Examples", "--------", *_example_doc(name, cls.__name__),
                 ""])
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
    position: np.ndarray
    status: np.ndarray
    covariance: np.ndarray
    statistic: np.ndarray
    threshold: np.ndarray
    excluded: np.ndarray
    n_excluded: np.ndarray
