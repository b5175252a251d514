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
_PASSES = Count("passes", 1, "AOA_MAX_PASSES")


def _wls_fit(name: str, title: str, result_class: str,
             more_fields: Tuple[Field, ...], extra: Extra) -> Estimator:
    """An estimator whose answer is an MSD-WLS fit: position and covariance
    first, then its own fields; P reweighting passes."""
    return Estimator(name=name, title=title, result_class=result_class,
                     fields=(_POSITION, _COVARIANCE) + more_fields,
                     count=_PASSES, extra=extra)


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
        _wls_fit(
            "msd_wls", "MSD-WLS", "WLSResult",
            (Field("sigma2", (), "estimated angle-noise variance (the square of the standard deviation), rad^2, when no sigma is given; else the normalised residual variance (about 1 when the given sigmas are right)"),),
            Extra("sigma", 2),
        ),
    )
}


def _direction_twin(e: Estimator) -> Estimator:
    """The direction-vector entry point of an angle estimator: the same
    outputs, count and extra input (C aoa_<name>_dir_<p>)."""
    return replace(e, name=e.name + "_dir", title=e.title + " (directions)",
                   input="directions", base=e.name)


#: the estimators as Python exposes them (bearings as angles; each takes
#: directions= too)
ANGLE_ESTIMATORS: Dict[str, Estimator] = dict(ESTIMATORS)
ESTIMATORS.update((e.name + "_dir", _direction_twin(e))
                  for e in ANGLE_ESTIMATORS.values())


#: Inputs the golden vectors carry beyond ESTIMATORS: the per-UAV form of
#: MSD-WLS and FDE, from angles and from directions.  Not entries of
#: ESTIMATORS (their per-UAV inputs and FDE's ``excluded`` have no fixed
#: width); ``tests/golden/golden_forms.py`` says how a golden case derives
#: the per-UAV sigmas from its extra line.  FDE's exclusions are stored as
#: the indices of the excluded UAVs, ascending, padded with -1.
FDE_MAX_EXCLUSIONS = 8  # AOA_FDE_MAX_EXCLUSIONS

GOLDEN_FORMS: Dict[str, Estimator] = {
    e.name: e
    for e in (
        Estimator(
            name="msd_wls_uav", title="MSD-WLS, per-UAV sigmas",
            result_class="WLSResult",
            fields=ESTIMATORS["msd_wls"].fields,
            count=_PASSES,
            extra=Extra("noise", 3),   # sigma_az, sigma_el, position sigma
        ),
        _wls_fit(
            "fde", "FDE", "FDEResult",
            (
                Field("statistic", (), "sum of squared weighted residuals of the kept UAVs' planes"),
                Field("threshold", (), "chi-square threshold for 2 M' - 3 degrees of freedom at ``pfa``"),
                Field("n_excluded", (), "number of excluded UAVs", "int32"),
                Field("excluded_index", (FDE_MAX_EXCLUSIONS,), "indices of the excluded UAVs, ascending, then -1"),
            ),
            # sigma_az, sigma_el, position sigma, pfa, max_exclusions
            Extra("fde", 5),
        ),
    )
}
#: and their direction-vector forms (aoa_msd_wls_uav_dir_*, aoa_fde_dir_*;
#: Python: msd_wls / fde with directions=), after them: the files before
#: keep their seeds
GOLDEN_FORMS.update((e.name + "_dir", _direction_twin(e))
                    for e in list(GOLDEN_FORMS.values()))
