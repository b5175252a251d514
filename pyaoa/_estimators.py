"""Each estimator described once: the table the generic parts read.

One :class:`Estimator` entry per estimator says what a call takes and what it
returns.  The result classes, the Python front ends, the golden-vector
reader and writer and the study's report categories read this table instead
of spelling the field list out again; a new estimator adds one entry here
(and its C template, its reference function and its tests).

Shapes are per case (the batch dimensions come in front): ``(3,)`` for a
position, ``(3, 3)`` for a covariance, ``()`` for a scalar.  ``golden_width``
is how many values the field has on its line of a golden file (a covariance
is stored as its upper triangle: 6 values).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from typing import Dict, Optional, Tuple, Union


@dataclass(frozen=True)
class Field:
    """One output of an estimator."""

    name: str
    shape: Tuple[Union[int, str], ...]   # "M": one value per UAV
    doc: str
    kind: str = "float32 or float64"     # the dtype, for the docs

    @property
    def golden_width(self) -> int:
        """Values on this field's golden line (upper triangle for 3x3; a
        per-UAV field has none: ValueError)."""
        return 6 if self.shape == (3, 3) else math.prod(map(int, self.shape))


@dataclass(frozen=True)
class Count:
    """The estimator's integer count option (K iterations, P passes)."""

    name: str          # Python keyword: "iterations", "passes"
    default: int
    limit_name: str    # the C macro bounding it: AOA_MAX_ITERATIONS, ...


@dataclass(frozen=True)
class Extra:
    """An optional per-case input vector (CIS start point, WLS sigmas)."""

    name: str          # Python keyword and golden line keyword
    width: int         # values per case


@dataclass(frozen=True)
class Estimator:
    """Everything generic code needs to know about one estimator."""

    name: str                      # "msd_ls": Python function, C stem, golden tag
    title: str                     # "MSD-LS": for people
    result_class: str              # name of the result dataclass
    fields: Tuple[Field, ...]      # outputs besides status, in golden order
    count: Optional[Count] = None
    extra: Optional[Extra] = None
    # how the bearings come in: "angles" (azimuth, elevation: M values
    # each) or "directions" (M vectors of 3); a "directions" entry is the
    # C twin aoa_<name>_<p> of its angle estimator `base`, reached from
    # Python by the base's function with directions=
    input: str = "angles"
    base: Optional[str] = None

    @property
    def field_names(self) -> Tuple[str, ...]:
        return tuple(f.name for f in self.fields)


_POSITION = Field("position", (3,), "estimated source position; NaN where status != 0")
_COVARIANCE = Field("covariance", (3, 3), "covariance of position (length unit squared), symmetric")


ESTIMATORS: Dict[str, Estimator] = {
    e.name: e
    for e in (
        Estimator(
            name="msd_ls", title="MSD-LS", result_class="MSDResult",
            fields=(_POSITION,),
        ),
        Estimator(
            name="cis", title="CIS", result_class="CISResult",
            fields=(
                _POSITION,
                Field("radius", (), "mean distance of the estimate to the 2M planes (the paper's r)"),
                Field("sigma2_paper", (), "the paper's noise-variance estimate as printed, rad^2 (about M times too large)"),
                Field("sigma2", (), "consistent angle-noise variance estimate (the square of the standard deviation), rad^2"),
            ),
            count=Count("iterations", 3, "AOA_MAX_ITERATIONS"),
            extra=Extra("init", 3),
        ),
        Estimator(
            name="msd_wls", title="MSD-WLS", result_class="WLSResult",
            fields=(
                _POSITION, _COVARIANCE,
                Field("sigma2", (), "estimated angle-noise variance (the square of the standard deviation), rad^2, when no sigma is given; else the normalised residual variance (about 1 when the given sigmas are right)"),
            ),
            count=Count("passes", 1, "AOA_MAX_PASSES"),
            extra=Extra("sigma", 2),
        ),
    )
}


def direction_twin(e: Estimator) -> Estimator:
    """The direction-vector entry point of an angle estimator: the same
    outputs, count and extra input (C aoa_<name>_dir_<p>)."""
    return replace(e, name=e.name + "_dir", title=e.title + " (directions)",
                   input="directions", base=e.name)


#: the estimators as Python exposes them (bearings as angles; each takes
#: directions= too)
ANGLE_ESTIMATORS: Dict[str, Estimator] = dict(ESTIMATORS)
ESTIMATORS.update((e.name + "_dir", direction_twin(e))
                  for e in ANGLE_ESTIMATORS.values())


#: FDE's outputs besides ``status`` and its per-UAV ``excluded`` (which
#: have no fixed width: FDE is not an entry of ESTIMATORS; the result class
#: and the golden format add their own): an MSD-WLS fit and its test
FDE_FIELDS: Tuple[Field, ...] = (
    _POSITION, _COVARIANCE,
    Field("statistic", (), "sum of squared weighted residuals of the kept UAVs' planes"),
    Field("threshold", (), "chi-square threshold for 2 M' - 3 degrees of freedom at ``pfa``"),
    Field("n_excluded", (), "number of excluded UAVs", "int32"),
)
