"""Bad inputs: one table, one parametrised test.

``TABLE`` (below) lists every kind of bad or borderline input, what the C
core returns for it (its ``aoa_status``) and what the Python API does.
``test_bad_input`` runs every row for every estimator it applies to
(``msd_ls``, ``cis``, ``msd_wls``), for float32 and float64, against the
compiled extension AND the NumPy reference ``pyaoa.reference``:

* rows with a C status: with ``on_error="nan"`` the failing case has that
  ``.status`` and NaN in every output (position, radius, noise estimates,
  covariance), the other cases of the batch succeed with finite outputs;
  with ``on_error="raise"`` an ``AOAError`` (a ``ValueError``) with that
  ``.status``/``.name`` whose message names the status and the batch index;
  extension and reference give the same statuses and the same bits;
* Python-only rows: the exception (type and message) or the conversion,
  identical in the extension wrapper and the reference.

The README's bad-input table is generated from ``TABLE``::

    python tests/python/test_bad_inputs.py --table     # markdown on stdout

(``docs/BAD_INPUTS.md`` holds its output).  Run the tests from outside the
repository, against the installed package::

    cd /tmp && python -m pytest /work/main/tests/python/test_bad_inputs.py -q -p no:cacheprovider
"""

from __future__ import annotations

import math
import re
import sys
from dataclasses import dataclass
from typing import Callable, Optional

import numpy as np

# Pure Python: importable without the extension (for --table).
from pyaoa._status import (
    ERR_ATTITUDE,
    ERR_DEGENERATE,
    ERR_DIRECTION,
    ERR_CONFIG,
    ERR_EXCLUSIONS,
    ERR_GAP,
    ERR_GATED,
    ERR_ILL_CONDITIONED,
    ERR_ITERATIONS,
    ERR_NONFINITE,
    ERR_OVERFLOW,
    ERR_PFA,
    ERR_RANGE,
    ERR_SIGMA,
    ERR_TIME,
    ERR_TOO_FEW,
    ERR_TOO_MANY,
    ERR_UNTRUSTED,
    OK,
    STATUS_NAMES,
)

EST = ("msd_ls", "cis", "msd_wls")
# the direction rows: FDE too, and MSD-WLS also with per-UAV noise
DIR_EST = EST + ("fde",)
_UAV_TOO = " (MSD-WLS also with `uav_sigma` and `position_sigma`)"
LABEL = {"msd_ls": "MSD-LS", "cis": "CIS", "msd_wls": "MSD-WLS", "fde": "FDE",
         "body_to_enu": "`body_to_enu`", "body_azel_to_enu": "`body_azel_to_enu`",
         "track": "track"}
# the frames helper (issue 24): not an estimator, its rows are CHECKS
FRAMES = ("body_to_enu", "body_azel_to_enu")
TRK = ("track",)  # pyaoa.track / pyaoa.Tracker rows (checked per bearing)


@dataclass(frozen=True)
class Row:
    """One row of the bad-input table.

    ``c_status``: an int (the same status for every estimator of the row),
    a dict estimator -> int, or None for rows decided in Python before the
    core runs.  ``estimators``: the estimators the row applies to.  The test
    asserts exactly these statuses; the markdown is generated from them.
    """

    id: str
    bad_input: str
    c_status: object
    python: str
    estimators: tuple = EST
    note: str = ""  # appended to the C status cell


def raises(code: int, tail: str = "") -> str:
    """The Python column for a status that raises."""
    return (f"`AOAError` (`ValueError`) naming `{STATUS_NAMES[code]}` and "
            f"the batch index{tail}")

TABLE = [
    # ------------------------------------------------------------ UAV count
    Row("m0", "M = 0 UAVs (positions `(..., 0, 3)`)", ERR_TOO_FEW,
        raises(ERR_TOO_FEW, " (every case fails)"), estimators=DIR_EST),
    Row("m1", "M = 1 UAV", ERR_TOO_FEW,
        raises(ERR_TOO_FEW, " (every case fails)"), estimators=DIR_EST),
    Row("too_many", "M = `pyaoa.MAX_UAVS + 1` (257 in the default build)",
        ERR_TOO_MANY,
        raises(ERR_TOO_MANY, " (every case fails)"), estimators=DIR_EST,
        note=" (FDE's `excluded` still has shape `(..., M)`, all False)"),
    # ------------------------------------------------------------ non-finite
    Row("nonfinite_position", "NaN, +inf or -inf in a UAV coordinate (x, y or z)",
        ERR_NONFINITE, raises(ERR_NONFINITE)),
    Row("nonfinite_azimuth", "NaN, +inf or -inf in an azimuth",
        ERR_NONFINITE, raises(ERR_NONFINITE)),
    Row("nonfinite_elevation", "NaN, +inf or -inf in an elevation",
        ERR_NONFINITE, raises(ERR_NONFINITE)),
    # ------------------------------------------------------------ ranges
    Row("azimuth_range",
        "azimuth beyond +-2 pi: the next float after +-`AOA_ANGLE_LIMIT` of "
        "the dtype, and +-7",
        ERR_RANGE, raises(ERR_RANGE)),
    Row("azimuth_limit",
        "azimuth exactly +-`AOA_ANGLE_LIMIT` (2 pi rounded to the dtype) for "
        "a bearing along +x", OK, "no error",
        note=" (accepted; the estimate is the source within rounding)"),
    Row("elevation_range",
        "elevation beyond +-2 pi: the next float after +-`AOA_ANGLE_LIMIT` "
        "of the dtype, and +-7 (degrees passed as radians)",
        ERR_RANGE, raises(ERR_RANGE)),
    Row("elevation_past_pole",
        "elevation past the pole, pi/2 < |el| <= 2 pi: bearings given as "
        "(az -+ pi, +-pi - el), and el -+ 2 pi, for two of the UAVs",
        OK, "no error",
        note=" (accepted: the same bearing; the source within rounding)"),
    Row("elevation_limit",
        "elevation exactly +pi/2 and -pi/2 of the dtype (float32: "
        "1.57079637 > pi/2) for UAVs straight above and below the source",
        OK, "no error",
        note=" (accepted; finite, the source within rounding)"),
    # ------------------------------------------------------------ geometry
    Row("one_point_same_bearing",
        "all UAVs at one point with the same bearing", ERR_ILL_CONDITIONED,
        raises(ERR_ILL_CONDITIONED)),
    Row("one_point_different_bearings",
        "all UAVs at one point with different bearings (the planes meet at "
        "that point only)",
        {"msd_ls": OK, "cis": ERR_DEGENERATE, "msd_wls": ERR_DEGENERATE},
        "MSD-LS: no error, position == the point (exactly); CIS, MSD-WLS: "
        "`AOAError` naming the status and the batch index",
        note=" (CIS: the estimate is at every UAV, its noise estimates are "
        "0/0; MSD-WLS: the estimate lies on the UAVs, infinite weight)"),
    Row("collinear",
        "UAVs on one line through the source (all bearings along it)",
        ERR_ILL_CONDITIONED, raises(ERR_ILL_CONDITIONED)),
    Row("source_at_uav",
        "the source exactly at one UAV (noiseless bearings from the others, "
        "that UAV's own bearing arbitrary), for each of the 5 UAVs",
        {"msd_ls": OK, "cis": OK, "msd_wls": ERR_ILL_CONDITIONED},
        "MSD-LS, CIS: no error, the source within rounding (both planes of "
        "that UAV pass through it whatever its bearing); MSD-WLS: "
        "`AOAError` naming `AOA_ERR_ILL_CONDITIONED` and the batch index",
        note=" (MSD-WLS: the MSD-LS start is within rounding of that UAV, "
        "whose two planes then get a weight ~1/rounding^2 and swamp the "
        "others: rank 2. `AOA_ERR_DEGENERATE` if the start lands on the UAV "
        "exactly)"),
    Row("uav_above_source",
        "a UAV straight above the source: elevation pi/2 exactly (float32: "
        "pi/2 rounded), azimuth arbitrary (0, 1, -2.5)", OK, "no error",
        note=" (finite, the source within rounding; MSD-WLS caps that UAV's "
        "azimuth-plane weight at 1e4 x its elevation-plane weight instead "
        "of 1/0, which costs conditioning: noiseless float32 error up to "
        "~3 cm in a 100 m scene, 2e-11 m in float64, vs 2e-5 / 1e-14 for "
        "MSD-LS)"),
    Row("huge_coordinates",
        "coordinates ~1e30 (float32) / ~1e300 (float64), UAVs ~1e30 / "
        "~1e300 apart: squared ranges overflow",
        {"msd_ls": OK, "cis": ERR_OVERFLOW, "msd_wls": ERR_OVERFLOW},
        "MSD-LS: no error (the source within rounding); CIS, MSD-WLS: "
        "`AOAError` naming the status and the batch index",
        note=" (MSD-LS needs no squared range; CIS and MSD-WLS do)"),
    Row("tiny_coordinates",
        "coordinates ~1e-30 (float32) / ~1e-300 (float64), a scene that "
        "small: squared ranges underflow to 0 (from ~1e-26 / ~1e-170)",
        {"msd_ls": OK, "cis": ERR_DEGENERATE, "msd_wls": ERR_DEGENERATE},
        "MSD-LS: no error (the source within rounding); CIS, MSD-WLS: "
        "`AOAError` naming the status and the batch index",
        note=" (squared ranges of 0 in the type: as if the estimate were on "
        "every UAV)"),
    Row("tiny_scene_covariance",
        "coordinates ~1e-21 and ~1e-19 (float32) / ~1e-160 and ~1e-155 "
        "(float64), bearings with 1e-3 rad of noise: the squared ranges "
        "are still > 0, but MSD-WLS's covariance (~ sigma^2 x range^2) "
        "underflows: to 0 (sigma2 = 0) or to subnormal numbers",
        {"msd_ls": OK, "cis": OK, "msd_wls": ERR_DEGENERATE},
        "MSD-LS, CIS: no error (the source within rounding); MSD-WLS: "
        "`AOAError` naming `AOA_ERR_DEGENERATE` and the batch index",
        note=" (MSD-WLS, P = 0, 1, 2: a variance below the smallest normal "
        "number of the type, 0 included; with sigma given the smaller "
        "scene is `AOA_ERR_ILL_CONDITIONED` earlier: its weights are "
        "subnormal)"),
    Row("nearly_collinear_sandwich",
        "MSD-WLS P = 0, 4 UAVs nearly on one line through the source (within "
        "~7e-3 rad in float32, ~5e-5 rad in float64; cases the property "
        "test found): rounding makes the sandwich covariance of the MSD-LS "
        "point indefinite (smallest eigenvalue -6e-5 / -5e-9 of the "
        "largest)",
        ERR_ILL_CONDITIONED, raises(ERR_ILL_CONDITIONED),
        estimators=("msd_wls",),
        note=" (the covariance's correlation matrix minus 1e-5 (float) / "
        "1e-10 (double) x I has no L D L^T with positive pivots; the same "
        "UAVs give `AOA_OK` at P = 1)"),
    # ------------------------------------------------------------ options
    Row("count_above_limit",
        "CIS K = 1001 (`MAX_ITERATIONS + 1`), MSD-WLS P = 101 "
        "(`MAX_PASSES + 1`)",
        ERR_ITERATIONS,
        raises(ERR_ITERATIONS, " (every case fails)"),
        estimators=("cis", "msd_wls")),
    Row("count_bad_type",
        "K or P negative (-1, `np.int64(-1)`) or not an integer (1.5, 3.0, "
        "\"3\", True, None)",
        None, "negative: `ValueError`; not an int (bool included): "
        "`TypeError`, before the core runs",
        estimators=("cis", "msd_wls")),
    Row("cis_init_nonfinite",
        "CIS start point `init` with NaN, +inf or -inf; a Python list with "
        "10**400 (float32 also 1e300, both inf in the dtype)", ERR_NONFINITE,
        raises(ERR_NONFINITE), estimators=("cis",)),
    Row("sigma_invalid",
        "MSD-WLS `sigma` 0, negative, NaN, +-inf (either component, or a "
        "scalar); 1e-30 in float32 and 1e-200 in float64 (square underflows "
        "to 0); 1e20 in float32 and 1e160 in float64 (square overflows)",
        ERR_SIGMA, raises(ERR_SIGMA),
        estimators=("msd_wls",)),
    Row("first_fault_decides",
        "two faults in one case: the first failing UAV decides (UAV 0 RANGE "
        "before UAV 1 NaN), and input errors come before K/P, `init` and "
        "`sigma` errors",
        {"msd_ls": ERR_RANGE, "cis": ERR_RANGE, "msd_wls": ERR_RANGE},
        raises(ERR_RANGE)),
    # ------------------------------------------------ direction vectors
    Row("direction_zero",
        "`directions=`: a zero vector (`[0, 0, 0]`, `[-0, 0, -0]`) for a UAV"
        + _UAV_TOO,
        ERR_DIRECTION, raises(ERR_DIRECTION),
        estimators=DIR_EST),
    Row("direction_nonfinite",
        "`directions=`: NaN, +inf or -inf in a vector component" + _UAV_TOO,
        ERR_NONFINITE, raises(ERR_NONFINITE),
        estimators=DIR_EST),
    Row("direction_length",
        "`directions=`: a squared length that underflows or overflows (|v| "
        "= 0.5 sqrt(smallest normal), 2 sqrt(largest finite))" + _UAV_TOO,
        ERR_DIRECTION, raises(ERR_DIRECTION),
        estimators=DIR_EST),
    Row("direction_any_length",
        "`directions=`: any other length (1e-3, 1e6, just normal squared "
        "length), either sense, a vertical vector" + _UAV_TOO,
        OK, "no error", note=" (accepted; the source within rounding)",
        estimators=DIR_EST),
    Row("directions_shape",
        "`directions=` of shape `(..., M, 2)`, `(M,)` or M mismatched; both "
        "forms given (angles and `directions=`), or neither",
        None, "`ValueError`: directions must have shape (..., M, 3) / "
        "mismatched UAV count; `TypeError` for both or neither form",
        estimators=DIR_EST),
    # ------------------------------------------------------------ Python only
    Row("positions_shape",
        "positions of shape `(M, 2)`, `(M, 4)`, `(3,)`, `(M,)` or a scalar",
        None, "`ValueError`: positions must have shape (..., M, 3), got ..."),
    Row("angles_shape", "azimuth or elevation a scalar (0-d)", None,
        "`ValueError`: azimuth and elevation must have shape (..., M)"),
    Row("mismatched_m",
        "M differs between positions and azimuth or elevation (5 vs 4 or 6)",
        None, "`ValueError`: mismatched UAV count ..."),
    Row("batch_not_broadcast",
        "batch shapes that do not broadcast: positions `(3, 5, 3)` with "
        "angles `(2, 5)`; CIS `init` `(4, 3)`; MSD-WLS `sigma` `(3, 2)` "
        "with a batch `(2,)`; also a last axis of the wrong length: `init` "
        "`(2,)`, `sigma` `(3,)`",
        None, "`ValueError` naming the shapes"),
    Row("non_contiguous_read_only",
        "strided views, Fortran order, read-only arrays (also `init`, "
        "`sigma`)",
        OK, "accepted: the same bits as contiguous copies; inputs never "
        "modified", note=" (inputs copied to C order first)"),
    Row("unsupported_dtype",
        "complex64/complex128, object, str (and long double where it is "
        "wider than double) positions, azimuth, elevation, `init` or "
        "`sigma`",
        None, "`TypeError` (unsupported dtype), before the core runs"),
    Row("masked_array",
        "a masked array (`numpy.ma`) as positions, azimuth, elevation, "
        "`init` or `sigma`",
        None, "`TypeError` naming the argument (a mask cannot be honoured; "
        "use `.filled(np.nan)`), before the core runs"),
    Row("ragged_list",
        "ragged nested lists as positions, azimuth, elevation, `init` or "
        "`sigma`",
        None, "`ValueError` naming the argument: not a regular array"),
    Row("too_many_batch_dims",
        "more than 62 batch dimensions (NumPy's 64 less the per-case axes) "
        "in azimuth, elevation, `init` or `sigma` (positions cannot hold "
        "that many)",
        None, "`ValueError` naming the argument: too many batch dimensions"),
    Row("byte_order",
        "non-native byte order: big-endian `'>f4'` / `'>f8'` arrays on a "
        "little-endian machine",
        OK, "accepted: `'>f4'` runs the float32 core, `'>f8'` float64; the "
        "same bits as native arrays", note=" (converted to native order)"),
    Row("python_options",
        "CIS `init` or MSD-WLS `sigma` given as a Python int, float, list or "
        "tuple with float32 measurements",
        OK, "converted to the measurements' dtype: float32 stays float32 "
        "(an `init` ndarray of float64 still selects float64)",
        note=" (of the converted input)"),
    Row("python_big_ints",
        "Python ints beyond int64 / uint64 (10**20, 10**400, -10**400) in "
        "list positions, azimuth, elevation, `init` or `sigma` (NumPy makes "
        "them object arrays)",
        OK, "converted to float64 as smaller ints are (+-10**400: +-inf, "
        "then the core's status, e.g. `AOA_ERR_NONFINITE`); the same bits "
        "as converting by hand (an ndarray of dtype object is still a "
        "`TypeError`)", note=" (of the converted input)"),
    Row("converted_dtype",
        "integer or bool arrays; float16 arrays; a mix",
        OK, "converted: int and bool -> float64 (so int positions with "
        "float32 angles run float64); float16 -> float32 (all-float16/float32 "
        "input runs float32); same bits as converting by hand",
        note=" (of the converted input)"),
    Row("empty_batch",
        "an empty batch: positions `(0, M, 3)` (or `(3, 0, M, 3)`)",
        None, "no error (with \"raise\" too): empty results of shape "
        "`batch + (3,)` etc., int32 status of shape `batch`",
        note="— (no case reaches the core)"),
    Row("one_case_fails",
        "a batch of 5 where only case 3 fails (NaN azimuth)",
        {"msd_ls": ERR_NONFINITE, "cis": ERR_NONFINITE,
         "msd_wls": ERR_NONFINITE},
        "\"raise\": `AOAError` naming `AOA_ERR_NONFINITE` and index `(3,)`; "
        "\"nan\": only case 3 is NaN, the others have the bits they have "
        "alone",
        note=" for case 3 only"),
    # ------------------------------------------------------------ per-UAV noise, FDE
    Row("uav_sigma_invalid",
        "MSD-WLS / FDE `uav_sigma` with one UAV's sigma 0, negative, NaN or "
        "inf; `position_sigma` negative, NaN or inf at one UAV",
        ERR_SIGMA, raises(ERR_SIGMA),
        estimators=("msd_wls", "fde")),
    Row("sigma_square_not_normal",
        "MSD-WLS / FDE `sigma`, one UAV's `uav_sigma` or `position_sigma`, "
        "> 0, whose "
        "square is not a normal finite number of the dtype: just below "
        "2^-63 = 1.0842022e-19 (float32; also 1e-20) / 2^-511 = "
        "1.4916681462400413e-154 (float64; also 1e-155), where the square "
        "is subnormal, or just above sqrt(FLT_MAX) = 1.8446743e19 / "
        "sqrt(DBL_MAX) = 1.3407807929942596e154, where it is infinite",
        ERR_SIGMA, raises(ERR_SIGMA),
        estimators=("msd_wls", "fde"),
        note=" (a sigma must be > 0 with FLT_MIN / DBL_MIN <= sigma^2 < "
        "inf; a position sigma 0 or the same; checked once, before the "
        "fit)"),
    Row("sigma_square_normal",
        "MSD-WLS / FDE at the edges of the sigma rule, the 100-150 m scene: "
        "`sigma` / `uav_sigma` exactly 2^-63 / 2^-511 (square: the "
        "smallest normal number; not FDE, whose test then fails: bearings "
        "rounded to the dtype are off by far more), 1e17 / 1e151 (largest "
        "plane variance ~2.5e38 / ~2.5e306, still finite); "
        "`position_sigma` 2^-63 / 2^-511 and 1.8446743e19 / "
        "1.3407807929942596e154 (the largest with a finite square)",
        OK, "no error", estimators=("msd_wls", "fde"),
        note=" (the noiseless source within rounding)"),
    Row("plane_variance_overflow",
        "MSD-WLS / FDE `sigma` or `uav_sigma` (every UAV's or one UAV's) "
        "with a finite square but a plane variance sigma^2 x range^2 "
        "beyond the dtype: 1e18 / 1e153 "
        "and sqrt(FLT_MAX) / sqrt(DBL_MAX) in the 100-150 m scene "
        "(MSD-WLS P = 0, 1, 2)",
        ERR_OVERFLOW, raises(ERR_OVERFLOW), estimators=("msd_wls", "fde"),
        note=" (that plane's weight would round to 0; with every weight 0 "
        "or NaN the normal matrix looked ill-conditioned)"),
    Row("sigma_lost_in_cast",
        "MSD-WLS / FDE `sigma`, one UAV's `uav_sigma` or `position_sigma` "
        "out of range before its conversion to the working dtype: float64 "
        "values with float32 measurements that round to +-0 (-1e-50, "
        "1e-50, -1e-46: a position sigma would pass as 0) or overflow "
        "(1e39); Python ints beyond the float range (10**400, -10**400; "
        "alone or in a list), in float32 any int beyond uint64 (10**20 > "
        "sqrt(FLT_MAX)); float64: -5e-324",
        ERR_SIGMA, raises(ERR_SIGMA), estimators=("msd_wls", "fde"),
        note=" (the sign and zero-ness are checked before the cast: a "
        "nonzero sigma that rounds to +-0 becomes NaN, an int beyond the "
        "float range +-inf, which the core rejects)"),
    Row("sigma_cast_accepted",
        "MSD-WLS / FDE `position_sigma` 0 and -0.0 at one UAV or as a "
        "scalar (also a float64 -0.0 with float32 measurements); float64: "
        "a Python int beyond uint64 (10**20) as `sigma`, one UAV's "
        "`uav_sigma` or `position_sigma`, alone or in a list",
        OK, "no error: an int beyond uint64 is converted to float64 like "
        "smaller ints", estimators=("msd_wls", "fde"),
        note=" (the noiseless source within rounding)"),
    Row("position_sigma_alone",
        "MSD-WLS `position_sigma` without `sigma` or `uav_sigma` (an unknown "
        "angle scale cannot be added to a known length)",
        ERR_SIGMA, raises(ERR_SIGMA, " (every case)"),
        estimators=("msd_wls",)),
    *(Row(f"fde_{name}", "FDE " + text, code, raises(code, tail),
          estimators=("fde",)) for name, text, code, tail in (
        ("max_exclusions", "`max_exclusions` above M - 2 (M = 5: 4), or above "
         "`pyaoa.FDE_MAX_EXCLUSIONS` (M = 20: 9)", ERR_EXCLUSIONS,
         " (every case)"),
        ("pfa", "`pfa` 0, -0.0, 1, -0.1, 1.5, NaN or +-inf, a Python int "
         "beyond the float range (+-10**400), or below the smallest normal "
         "number of the dtype (its half would round to 0; found by the "
         "fuzzer), -1e-50 included; float32: a float64 that rounds to 0 "
         "(1e-50), to inf (1e39) or to 1 (1 - 1e-9)", ERR_PFA,
         " (every case)"),
        ("passes", "`passes` 0 (the test needs a weighted fit) or above "
         "`pyaoa.MAX_PASSES`", ERR_ITERATIONS, " (every case)"),
        ("untrusted", "with two bearings off by 0.3 rad (M = 5, sigma 1e-3) "
         "and `max_exclusions` 1", ERR_UNTRUSTED, ""))),
    # ------------------------------------------------ frames (body to ENU)
    Row("frames_nonfinite",
        "`body_to_enu` / `body_azel_to_enu`: NaN, +inf or -inf in `q`, "
        "`mount`, `dir_body`, `az` or `el` (also with a zero `q`: NONFINITE "
        "is checked first)", ERR_NONFINITE, raises(ERR_NONFINITE),
        estimators=FRAMES),
    Row("frames_range",
        "`body_azel_to_enu`: `az` or `el` beyond +-2 pi (+-7, the next float "
        "after `AOA_ANGLE_LIMIT`; also with a zero `q`: RANGE before "
        "ATTITUDE)", ERR_RANGE, raises(ERR_RANGE),
        estimators=("body_azel_to_enu",)),
    Row("frames_attitude",
        "`q` or `mount` with \\|q\\|^2 more than 2^-8 from 1: zeros, "
        "1.1 x a unit quaternion, (1, 0.0625, 0, 0.001); (1, 0.0625, 0, 0) "
        "(\\|q\\|^2 = 1 + 2^-8 exactly) is accepted", ERR_ATTITUDE,
        raises(ERR_ATTITUDE), estimators=FRAMES),
    Row("frames_direction",
        "`body_to_enu`: `dir_body` zero, or of a squared length below the "
        "smallest normal number or beyond the largest finite one (after "
        "the rotation)", ERR_DIRECTION, raises(ERR_DIRECTION),
        estimators=("body_to_enu",)),
    Row("frames_shape",
        "`q` not of shape (..., 4), `dir_body` or `mount` not (..., 3) / "
        "(..., 4), batch dimensions that do not broadcast", None,
        "`ValueError` naming the argument, before the core runs",
        estimators=FRAMES),
    Row("fde_pfa_type",
        "FDE `pfa` not a real number: a bool, a str, None, a list, a 0-d "
        "array, a NumPy long double wider than double (`np.longdouble` "
        "where it is; no array may be one either)",
        None, "`TypeError` naming `pfa`, before the core runs",
        estimators=("fde",)),
    # ------------------------------------------------------------ tracker
    # (pyaoa.track: statuses per bearing; "every bearing" = the start
    # failed, so each bearing of that track carries its status)
    Row("track_config",
        "tracker `q` negative, NaN or +-inf; `max_dt` 0, negative, NaN or "
        "+-inf", ERR_CONFIG, raises(ERR_CONFIG, " (every bearing)"),
        estimators=TRK),
    Row("track_vel_sigma",
        "tracker `vel_sigma` 0, negative, NaN or +inf, or with a square "
        "that is not a normal number (1e-30 in float32)", ERR_SIGMA,
        raises(ERR_SIGMA, " (every bearing)"), estimators=TRK),
    Row("track_pfa",
        "tracker `pfa` 1, 1.5, -0.1, NaN, +-inf, or below the smallest "
        "normal number (not 0)", ERR_PFA,
        raises(ERR_PFA, " (every bearing)"), estimators=TRK,
        note=" (`pfa` 0 is accepted: no gate)"),
    Row("track_sigma",
        "tracker bearing `sigma` 0, negative, NaN or inf", ERR_SIGMA,
        raises(ERR_SIGMA, " (every bearing: the bootstrap's MSD-WLS "
               "rejects it first)"), estimators=TRK),
    Row("track_position_sigma",
        "tracker `position_sigma` negative or NaN at one bearing",
        ERR_SIGMA, raises(ERR_SIGMA, " (that bearing)"), estimators=TRK,
        note=" (that bearing; the track unchanged)"),
    Row("track_bad_bearing",
        "tracker: NaN time, a NaN UAV coordinate or azimuth at one bearing; "
        "an elevation of 7 rad; a zero direction vector",
        {"track": ERR_NONFINITE}, raises(ERR_NONFINITE, " (that bearing)"),
        estimators=TRK,
        note=" (`AOA_ERR_RANGE` for the elevation, `AOA_ERR_DIRECTION` "
             "for the vector; that bearing only, the track unchanged)"),
    Row("track_old",
        "tracker: a bearing older than the track (time before the last "
        "accepted one)", ERR_TIME, raises(ERR_TIME, " (that bearing)"),
        estimators=TRK, note=" (that bearing; the track unchanged)"),
    Row("track_gap",
        "tracker: a bearing more than `max_dt` after the track", ERR_GAP,
        raises(ERR_GAP, " (that bearing)"), estimators=TRK,
        note=" (that bearing and every later one until a new start; the "
             "track unchanged)"),
    Row("track_outlier",
        "tracker: a bearing 0.4 rad off (sigma 0.01, `pfa` 1e-3)",
        ERR_GATED, "no error, also with `on_error=\"raise\"`: a gated "
        "outlier is the filter working; `status` says `AOA_ERR_GATED`",
        estimators=TRK, note=" (the track unchanged; `nis` is written)"),
    Row("track_start",
        "tracker bootstrap over bearings from one point with one bearing; "
        "`init` covariance indefinite, or with NaN",
        ERR_ILL_CONDITIONED, raises(ERR_ILL_CONDITIONED, " (every bearing)"),
        estimators=TRK, note=" (`AOA_ERR_NONFINITE` for the NaN)"),
    Row("track_args",
        "tracker: `times` not of shape (..., K); `start` below 2 or above "
        "K; `init` not a 3-tuple; `q`, `vel_sigma`, `pfa` or `max_dt` not a "
        "real number", None, "`ValueError` (shapes, `start`) or "
        "`TypeError` (types), before the core runs", estimators=TRK),
]

# ----------------------------------------------------------------------
# markdown


def _status_cell(row: Row) -> str:
    if row.c_status is None:
        return row.note or "— (rejected in Python; the core is not called)"
    if isinstance(row.c_status, int):
        codes = {e: row.c_status for e in row.estimators}
    else:
        codes = dict(row.c_status)
    groups: dict = {}
    for e in row.estimators:
        groups.setdefault(codes[e], []).append(LABEL[e])
    if len(groups) == 1:
        (code,) = groups
        txt = f"`{STATUS_NAMES[code]}`"
        if tuple(row.estimators) != EST:
            txt = ", ".join(groups[code]) + ": " + txt
    else:
        txt = "; ".join(", ".join(v) + f": `{STATUS_NAMES[k]}`"
                        for k, v in groups.items())
    return txt + row.note


def markdown_table() -> str:
    lines = ["| bad input | C status | Python |", "|---|---|---|"]
    for row in TABLE:
        cells = (row.bad_input, _status_cell(row), row.python)
        lines.append("| " + " | ".join(c.replace("|", "\\|") for c in cells)
                     + " |")
    return "\n".join(lines) + "\n"


DOC_COMMAND = "python tests/python/test_bad_inputs.py --doc > docs/BAD_INPUTS.md"


def markdown_doc() -> str:
    """docs/BAD_INPUTS.md: the table with a header saying how it is made."""
    return (
        "# Bad inputs: what the C core and the Python API do\n\n"
        "Generated, do not edit: `" + DOC_COMMAND + "` (from the repository "
        "root) writes this file; `python tests/python/test_bad_inputs.py "
        "--table` prints the table alone, as the README shows it.\n\n"
        "Every row is asserted by `tests/python/test_bad_inputs.py::"
        "test_bad_input` for each estimator it applies to (MSD-LS, CIS, "
        "MSD-WLS, FDE, the tracker `pyaoa.track`), in float32 and float64, against the compiled extension "
        "and the NumPy reference `pyaoa.reference` (same status, same bits, "
        "same exception type).  A C status other than `AOA_OK` means: with "
        "`on_error=\"nan\"` that `.status` and NaN in every output of the "
        "case; with `on_error=\"raise\"` (the default) the exception in the "
        "Python column.\n\n"
        + markdown_table()
        + f"\n{len(TABLE)} rows.\n"
    )


if __name__ == "__main__":
    if sys.argv[1:] == ["--table"]:
        sys.stdout.write(markdown_table())
        sys.stderr.write(f"{len(TABLE)} rows\n")
        sys.exit(0)
    if sys.argv[1:] == ["--doc"]:
        sys.stdout.write(markdown_doc())
        sys.exit(0)
    sys.exit(f"usage: {sys.argv[0]} --table | --doc  (print the bad-input "
             "table / docs/BAD_INPUTS.md as markdown); run the tests with "
             "pytest")


# ======================================================================
# the tests

import pytest  # noqa: E402

import pyaoa  # noqa: E402
from pyaoa import AOAError, reference  # noqa: E402

DTYPES = (np.float32, np.float64)
IMPLS = (("extension", pyaoa), ("reference", reference))
FIELDS = {
    "msd_ls": ("position",),
    "cis": ("position", "radius", "sigma2_paper", "sigma2"),
    "msd_wls": ("position", "covariance", "sigma2"),
    "fde": ("position", "covariance", "statistic", "threshold"),
}
HALF_PI = {np.float32: np.float32(1.57079637), np.float64: np.float64(np.pi / 2)}
AZ_LIMIT = {np.float32: np.float32(6.28318548),
            np.float64: np.float64(6.283185307179586)}
# position tolerance of a noiseless fix in the 100-m scene below
TOL = {np.float32: 2e-3, np.float64: 1e-9}

SRC = np.array([12.0, -7.0, 3.0])
# five UAVs 100-150 m from the source, above it: well conditioned
GOOD = SRC + np.array([[100.0, 0, 50], [0, 100, 60], [-100, 0, 80],
                       [0, -100, 40], [70, 70, 30]])


# Python's math (the C library's atan2/hypot), not NumPy's: NumPy's own
# float64 arctan2/hypot differ in the last bit between versions (1.26 vs
# 2.x), and some rows depend on those bits (source_at_uav: whether the
# MSD-LS start lands on the UAV exactly, DEGENERATE, or within rounding of
# it, ILL_CONDITIONED).
_atan2 = np.frompyfunc(math.atan2, 2, 1)
_hypot = np.frompyfunc(math.hypot, 2, 1)


def bearings(pos, src=SRC):
    """Exact bearings from the source to each UAV (float64)."""
    d = np.asarray(pos, np.float64) - np.asarray(src, np.float64)
    az = _atan2(d[..., 1], d[..., 0]).astype(np.float64)
    el = _atan2(d[..., 2], _hypot(d[..., 0], d[..., 1])).astype(np.float64)
    return az, el


def cast(dt, *xs):
    with np.errstate(over="ignore"):
        return tuple(np.asarray(x, dtype=dt) for x in xs)


def good(dt):
    return cast(dt, GOOD, *bearings(GOOD))


def pair(dt, pos, az, el):
    """A batch of two cases: the good scene (index 0) and the given one
    (index 1), of dtype dt."""
    gp, ga, ge = good(dt)
    p, a, e = cast(dt, pos, az, el)
    return np.stack([gp, p]), np.stack([ga, a]), np.stack([ge, e])


def same_bits(a, b):
    a, b = np.asarray(a), np.asarray(b)
    return a.dtype == b.dtype and a.shape == b.shape and a.tobytes() == b.tobytes()


@dataclass
class Case:
    """Inputs of one call; ``bad`` = flat batch indices that get the row's
    status (None: every case); ``check`` = extra assertions on a result
    (called for both implementations)."""

    pos: np.ndarray
    az: Optional[np.ndarray]
    el: Optional[np.ndarray]
    kw: dict
    bad: Optional[tuple] = (1,)
    check: Optional[Callable] = None
    what: str = ""
    dirs: Optional[np.ndarray] = None  # instead of az, el: directions=

    def run(self, fn, i=None, **kw):
        """fn on the whole batch (i None) or on case i alone."""
        sel = (lambda x: x) if i is None else (lambda x: x[i])
        if self.dirs is not None:
            return fn(sel(self.pos), directions=sel(self.dirs), **kw)
        return fn(sel(self.pos), sel(self.az), sel(self.el), **kw)


CASES: dict = {}   # row id -> builder(est, dt) -> list of Case
CHECKS: dict = {}  # row id -> check(est, dt): rows decided in Python


def case(row_id):
    def deco(f):
        CASES[row_id] = f
        return f
    return deco


def check(row_id):
    def deco(f):
        CHECKS[row_id] = f
        return f
    return deco


def default_kw(est, dt):
    return {"cis": {"iterations": 3}, "msd_wls": {"passes": 1},
            "fde": {"sigma": 1e-3}}.get(est, {})


def near_source(src=SRC, tol=None):
    def f(res, dt, idx):
        t = TOL[dt] if tol is None else tol[dt]
        np.testing.assert_allclose(res.position[idx], src, rtol=0, atol=t)
    return f


# ---------------------------------------------------------------- builders

@case("m0")
def _(est, dt):
    return [Case(np.zeros((2, 0, 3), dt), np.zeros((2, 0), dt),
                 np.zeros((2, 0), dt), default_kw(est, dt), bad=None)]


@case("m1")
def _(est, dt):
    p, a, e = pair(dt, GOOD, *bearings(GOOD))
    return [Case(p[:, :1], a[:, :1], e[:, :1], default_kw(est, dt), bad=None)]


@case("too_many")
def _(est, dt):
    m = max(pyaoa.MAX_UAVS, reference.MAX_UAVS) + 1
    t = np.arange(m) * 2.399963  # golden-angle spiral around the source
    u = np.stack([np.cos(t), np.sin(t), 0.3 + (np.arange(m) % 7) / 7], -1)
    pos = SRC + 100 * u
    p, a, e = cast(dt, pos, *bearings(pos))
    return [Case(np.stack([p, p]), np.stack([a, a]), np.stack([e, e]),
                 default_kw(est, dt), bad=None)]


def _nonfinite(est, dt, which):
    out = []
    for v in (np.nan, np.inf, -np.inf):
        for uav in (0, 3):
            pos = GOOD.copy()
            az, el = bearings(GOOD)
            if which == "position":
                for k in range(3):
                    p2 = pos.copy()
                    p2[uav, k] = v
                    out.append(Case(*pair(dt, p2, az, el), default_kw(est, dt),
                                    what=f"pos[{uav}, {k}] = {v}"))
                continue
            (az if which == "azimuth" else el)[uav] = v
            out.append(Case(*pair(dt, pos, az, el), default_kw(est, dt),
                            what=f"{which}[{uav}] = {v}"))
    return out


for _w in ("position", "azimuth", "elevation"):
    case(f"nonfinite_{_w}")(lambda est, dt, _w=_w: _nonfinite(est, dt, _w))


def _out_of_range(est, dt, which, uav):
    """One angle of one UAV just past +-2 pi (either side) and well past."""
    out = []
    lim = AZ_LIMIT[dt]
    for v in (np.nextafter(lim, dt(10)), np.nextafter(-lim, dt(-10)),
              dt(7.0), dt(-7.0)):
        az, el = bearings(GOOD)
        (az if which == "azimuth" else el)[uav] = v
        out.append(Case(*pair(dt, GOOD, az, el), default_kw(est, dt),
                        what=f"{which[:2]} = {v!r}"))
    return out


for _w, _uav in (("azimuth", 2), ("elevation", 1)):
    case(f"{_w}_range")(
        lambda est, dt, _w=_w, _uav=_uav: _out_of_range(est, dt, _w, _uav))


@case("azimuth_limit")
def _(est, dt):
    out = []
    for s in (1, -1):
        az, el = bearings(GOOD)
        assert az[0] == 0.0  # UAV 0 is along +x from the source
        p, a, e = pair(dt, GOOD, az, el)
        a[1, 0] = s * AZ_LIMIT[dt]
        out.append(Case(p, a, e, default_kw(est, dt), check=near_source(),
                        what=f"az = {s} * AZ_LIMIT"))
    return out


@case("elevation_past_pole")
def _(est, dt):
    out = []
    for how in ("folded", "plus 2 pi"):
        az, el = bearings(GOOD)
        for uav in (1, 3):
            if how == "folded":
                az[uav] = az[uav] - np.pi if az[uav] > 0 else az[uav] + np.pi
                el[uav] = (np.pi if el[uav] >= 0 else -np.pi) - el[uav]
            else:
                el[uav] = el[uav] + (2 * np.pi if el[uav] <= 0 else -2 * np.pi)
            assert np.pi / 2 < abs(el[uav]) <= 2 * np.pi
        out.append(Case(*pair(dt, GOOD, az, el), default_kw(est, dt),
                        check=near_source(), what=f"elevations {how}"))
    return out


@case("elevation_limit")
def _(est, dt):
    pos = GOOD.copy()
    pos[1] = SRC + [0.0, 0.0, 100.0]  # straight above
    pos[3] = SRC + [0.0, 0.0, -80.0]  # straight below
    p, a, e = pair(dt, pos, *bearings(pos))
    e[1, 1] = HALF_PI[dt]
    e[1, 3] = -HALF_PI[dt]
    return [Case(p, a, e, default_kw(est, dt), check=near_source())]


@case("one_point_same_bearing")
def _(est, dt):
    pos = np.tile(SRC + [30.0, 40.0, 50.0], (5, 1))
    return [Case(*pair(dt, pos, np.full(5, 0.3), np.full(5, 0.2)),
                 default_kw(est, dt))]


@case("one_point_different_bearings")
def _(est, dt):
    point = SRC + [30.0, 40.0, 50.0]
    pos = np.tile(point, (5, 1))
    az = np.array([0.1, 1.0, 2.0, -1.0, 3.0])
    el = np.array([0.2, -0.3, 0.5, 0.1, -0.7])

    def exact(res, dt_, idx):
        assert same_bits(res.position[idx], point.astype(dt_))

    kws = [default_kw(est, dt)]
    if est == "cis":
        kws.append({"iterations": 0})  # even K = 0: the noise estimates
    if est == "msd_wls":
        kws.append({"passes": 0})
    return [Case(*pair(dt, pos, az, el), kw,
                 check=exact if est == "msd_ls" else None, what=str(kw))
            for kw in kws]


@case("collinear")
def _(est, dt):
    t = np.array([50.0, 120.0, 200.0, 310.0, 420.0])
    pos = SRC + t[:, None] * np.array([0.6, 0.0, 0.8])
    return [Case(*pair(dt, pos, *bearings(pos)), default_kw(est, dt))]


@case("source_at_uav")
def _(est, dt):
    out = []
    for k in range(5):
        pos = GOOD.copy()
        pos[k] = SRC
        az, el = bearings(pos)
        az[k], el[k] = 0.7, -0.2  # arbitrary: its planes contain the source
        out.append(Case(*pair(dt, pos, az, el), default_kw(est, dt),
                        check=near_source(), what=f"source at UAV {k}"))
    return out


@case("uav_above_source")
def _(est, dt):
    out = []
    pos = GOOD.copy()
    pos[2] = SRC + [0.0, 0.0, 120.0]
    az, el = bearings(pos)
    assert el[2] == np.pi / 2
    for a2 in (0.0, 1.0, -2.5):
        az[2] = a2
        kws = [default_kw(est, dt)]
        if est == "msd_wls":
            kws += [{"passes": 3}, {"passes": 2, "sigma": [1e-3, 2e-3]}]
        # MSD-WLS: the capped weight (1e4 x) of that UAV's azimuth plane
        # costs up to ~1e4 in conditioning: float32 noiseless error up to
        # ~3 cm in this 100-m scene (2e-11 m in float64), vs 2e-5 for MSD-LS
        tol = ({np.float32: 100.0 * 1e4 * 1e-7, np.float64: 1e-9}
               if est == "msd_wls" else None)
        for kw in kws:
            out.append(Case(*pair(dt, pos, az, el), kw,
                            check=near_source(tol=tol),
                            what=f"az = {a2}, {kw}"))
    return out


@case("huge_coordinates")
def _(est, dt):
    scale = {np.float32: 1e30, np.float64: 1e300}[dt] / 100.0
    pos = GOOD * scale  # coordinates up to ~1.1e30 / 1.1e300
    az, el = bearings(GOOD)  # scale-free
    src = SRC * scale
    if dt == np.float32:  # really near the float limit, but finite
        assert np.isfinite(pos.astype(np.float32)).all()
    tol = {np.float32: 1e-4 * 1e30, np.float64: 1e-10 * 1e300}
    return [Case(*pair(dt, pos, az, el), default_kw(est, dt),
                 check=near_source(src, tol))]


@case("tiny_coordinates")
def _(est, dt):
    scale = {np.float32: 1e-30, np.float64: 1e-300}[dt] / 100.0
    pos = GOOD * scale  # coordinates ~1e-30 / 1e-300, normal numbers
    az, el = bearings(GOOD)
    tol = {np.float32: 1e-4 * 1e-30, np.float64: 1e-10 * 1e-300}
    return [Case(*pair(dt, pos, az, el), default_kw(est, dt),
                 check=near_source(SRC * scale, tol))]


@case("tiny_scene_covariance")
def _(est, dt):
    az, el = bearings(GOOD)
    az = az + 1e-3 * np.array([1.0, -0.5, 0.3, -1.2, 0.8])
    el = el + 1e-3 * np.array([-0.7, 1.1, 0.4, -0.2, 0.9])
    out = []
    scales = {np.float32: (1e-21, 1e-19), np.float64: (1e-160, 1e-155)}[dt]
    for k, scale in enumerate(scales):
        pos = GOOD * (scale / 100.0)  # coordinates ~scale
        kws = [default_kw(est, dt)]
        if est == "msd_wls":
            sigmas = (None, [1e-3, 1e-3]) if k else (None,)
            kws = [{"passes": n, "sigma": sg} for n in (0, 1, 2)
                   for sg in sigmas]
        tol = {dt: 1e-2 * scale}
        out += [Case(*pair(dt, pos, az, el), kw, what=f"{scale}, {kw}",
                     check=None if est == "msd_wls"
                     else near_source(SRC * (scale / 100.0), tol))
                for kw in kws]
    return out


# Found by tests/python/test_wls_covariance.py (the "collinear" family);
# float64 values (the float32 case's are floats exactly).
NEARLY_COLLINEAR = {
    np.float32: (
        [[-406.9732360839844, 62.130470275878906, 310.3291015625],
         [674.6680908203125, -94.80259704589844, -529.6875610351562],
         [209.31124877929688, -27.286197662353516, -168.281494140625],
         [564.7216186523438, -78.8551254272461, -444.2895812988281]],
        [3.000835418701172, -0.1388787031173706, -0.14563702046871185,
         -0.13984720408916473],
        [0.6576046943664551, -0.6461896300315857, -0.6624556183815002,
         -0.6504198312759399]),
    np.float64: (
        [[-170.53996644219768, -587.5821946559282, -606.713622772098],
         [-168.9280083583854, -582.1879077818719, -601.116608899271],
         [-62.19849757522131, -225.02911643045695, -230.53625783337316],
         [-187.9486888479636, -645.8385299123702, -667.1591994497918]],
        [-1.8612258943595743, -1.8611864290803775, -1.861179813889174,
         -1.8611848051063786],
        [-0.7824626631345581, -0.7824652070173473, -0.7824514369486443,
         -0.7824553458303164]),
}


@case("nearly_collinear_sandwich")
def _(est, dt):
    pos, az, el = (np.asarray(x) for x in NEARLY_COLLINEAR[dt])
    # one batch of the good 4-UAV scene and this one (pair() needs M = 5)
    gp, ga, ge = cast(dt, GOOD[:4], *bearings(GOOD[:4]))
    p, a, e = cast(dt, pos, az, el)
    batch = np.stack([gp, p]), np.stack([ga, a]), np.stack([ge, e])
    return [Case(*batch, kw, what=str(kw))
            for kw in ({"passes": 0}, {"passes": 0, "sigma": [1e-3, 1e-3]})]


@case("count_above_limit")
def _(est, dt):
    kw = ({"iterations": pyaoa.MAX_ITERATIONS + 1} if est == "cis"
          else {"passes": pyaoa.MAX_PASSES + 1})
    assert (pyaoa.MAX_ITERATIONS, pyaoa.MAX_PASSES) == (1000, 100)
    return [Case(*pair(dt, GOOD, *bearings(GOOD)), kw, bad=None)]


@case("cis_init_nonfinite")
def _(est, dt):
    out = []
    for v in (np.nan, np.inf, -np.inf):
        for k in range(3):
            init = np.tile(SRC, (2, 1)).astype(dt)
            init[1, k] = v
            out.append(Case(*pair(dt, GOOD, *bearings(GOOD)),
                            {"iterations": 3, "init": init},
                            what=f"init[{k}] = {v}"))
    # a Python list takes the measurements' dtype: inf there
    for v in (10**400, -10**400) + ((1e300,) if dt == np.float32 else ()):
        init = [list(SRC), [SRC[0], v, SRC[2]]]
        out.append(Case(*pair(dt, GOOD, *bearings(GOOD)),
                        {"iterations": 3, "init": init},
                        what=f"init list with {v!r}"))
    return out


@case("sigma_invalid")
def _(est, dt):
    tiny = {np.float32: 1e-30, np.float64: 1e-200}[dt]
    huge = {np.float32: 1e20, np.float64: 1e160}[dt]
    out = []
    for v in (0.0, -0.0, -1e-3, np.nan, np.inf, -np.inf, tiny, huge):
        for comp in (0, 1, None):
            sig = np.full((2, 2), 1e-3, dt)
            if comp is None:
                sig[1] = v
            else:
                sig[1, comp] = v
            out.append(Case(*pair(dt, GOOD, *bearings(GOOD)),
                            {"passes": 1, "sigma": sig},
                            what=f"sigma[{comp}] = {v}"))
    # a scalar sigma: every case
    for v in (0.0, -1.0, np.nan, np.inf):
        out.append(Case(*pair(dt, GOOD, *bearings(GOOD)),
                        {"passes": 1, "sigma": v}, bad=None,
                        what=f"sigma = {v}"))
    return out


@case("first_fault_decides")
def _(est, dt):
    az, el = bearings(GOOD)
    az[0] = 7.0      # UAV 0: RANGE
    el[1] = np.nan   # UAV 1: NONFINITE
    out = [Case(*pair(dt, GOOD, az, el), default_kw(est, dt), what="UAVs")]
    az, el = bearings(GOOD)
    el[4] = -7.0  # RANGE ...
    if est == "cis":  # ... before K, before init
        init = np.tile(SRC, (2, 1)).astype(dt)
        init[1, 0] = np.nan
        out.append(Case(*pair(dt, GOOD, az, el),
                        {"iterations": 3, "init": init}, what="init"))
        p2, a2, e2 = cast(dt, *(np.stack([x, x]) for x in (GOOD, az, el)))
        out.append(Case(p2, a2, e2, {"iterations": 1001}, bad=None, what="K"))
    if est == "msd_wls":  # ... before P, before sigma
        sig = np.array([[1e-3, 1e-3], [0.0, 1e-3]], dt)
        out.append(Case(*pair(dt, GOOD, az, el), {"sigma": sig},
                        what="sigma"))
        p2, a2, e2 = cast(dt, *(np.stack([x, x]) for x in (GOOD, az, el)))
        out.append(Case(p2, a2, e2, {"passes": 101}, bad=None, what="P"))
    return out


@case("one_case_fails")
def _(est, dt):
    rng = np.random.default_rng(3)
    pos = np.broadcast_to(GOOD, (5, 5, 3))
    az, el = bearings(pos)
    az = az + rng.normal(0, 1e-3, az.shape)
    el = el + rng.normal(0, 1e-3, el.shape)
    az[3, 2] = np.nan
    p, a, e = cast(dt, pos, az, el)

    def alone(res, dt_, idx):
        fn = getattr(pyaoa, est)
        for i in (0, 1, 2, 4):
            one = fn(p[i], a[i], e[i], **default_kw(est, dt_))
            for f in FIELDS[est]:
                assert same_bits(getattr(one, f), getattr(res, f)[i]), (i, f)

    return [Case(p, a, e, default_kw(est, dt), bad=(3,), check=alone)]


# ---------------------------------------------------------------- harness

def run_status_case(row: Row, est: str, dt, c: Case):
    want = row.c_status if isinstance(row.c_status, int) else row.c_status[est]
    name = STATUS_NAMES[want]
    n = c.pos.shape[0]
    bad = np.zeros(n, bool)
    bad[list(range(n)) if c.bad is None else list(c.bad)] = True
    expect = np.where(bad, want, OK).astype(np.int32)
    got = {}
    for impl_name, impl in IMPLS:
        where = f"{impl_name} {est} {np.dtype(dt).name} {c.what}"
        fn = getattr(impl, est)
        with np.errstate(all="ignore"):
            r = c.run(fn, **c.kw, on_error="nan")
        got[impl_name] = r
        assert r.status.dtype == np.int32 and r.status.shape == (n,), where
        if est == "fde":  # one flag per UAV, whatever M (also > MAX_UAVS)
            m = c.pos.shape[-2]
            assert r.excluded.shape == (n, m), (where, r.excluded.shape)
            assert not r.excluded[expect != OK].any(), where
        assert np.array_equal(r.status, expect), (
            f"{where}: status {[STATUS_NAMES.get(int(s), s) for s in r.status]}"
            f", expected {[STATUS_NAMES[int(s)] for s in expect]}")
        for f in FIELDS[est]:
            v = getattr(r, f)
            assert v.dtype == dt, (where, f, v.dtype)
            fail = expect != OK
            assert np.isnan(v[fail]).all(), f"{where}: {f} not NaN on error"
            assert np.isfinite(v[~fail]).all(), (
                f"{where}: {f} not finite on success: {v[~fail]}")
        if c.check is not None and want == OK:
            for i in np.flatnonzero(bad):
                c.check(r, dt, i)
        # on_error="raise"
        if want == OK:
            with np.errstate(all="ignore"):
                r2 = c.run(fn, **c.kw)
            for f in FIELDS[est] + ("status",):
                assert same_bits(getattr(r2, f), getattr(r, f)), (where, f)
        else:
            first = (int(np.flatnonzero(bad)[0]),)
            with pytest.raises(AOAError) as ei, np.errstate(all="ignore"):
                c.run(fn, **c.kw, on_error="raise")
            e = ei.value
            assert isinstance(e, ValueError)
            assert e.status == want and e.name == name, where
            assert e.index == first, (where, e.index)
            msg = str(e)
            assert name in msg and f"batch index {first}" in msg, (where, msg)
            # a single case (no batch): the same status, no index
            i = first[0]
            kw1 = {k: (v[i] if np.ndim(v) >= 2 else v)  # arrays or lists
                   for k, v in c.kw.items()}
            with pytest.raises(AOAError) as ei1, np.errstate(all="ignore"):
                c.run(fn, i, **kw1)
            assert ei1.value.status == want and ei1.value.index is None
            assert "batch index" not in str(ei1.value)
    # the extension and the reference: the same status and the same bits,
    # in every field (FDE's excluded and n_excluded too)
    a, b = got["extension"], got["reference"]
    for f in a._fields:
        assert same_bits(getattr(a, f), getattr(b, f)), (
            f"{est} {np.dtype(dt).name} {c.what}: {f} differs: "
            f"{getattr(a, f)} vs {getattr(b, f)}")


def both_raise(exc, call, match=None, same_message=True):
    """``call(impl)`` raises ``exc`` (exactly that type, not a subclass such
    as AOAError) for both implementations, with the same message."""
    msgs = []
    for impl_name, impl in IMPLS:
        with pytest.raises(exc, match=match) as ei:
            call(impl)
        assert type(ei.value) is exc, (impl_name, type(ei.value))
        msgs.append(str(ei.value))
    if same_message:
        assert msgs[0] == msgs[1], msgs
    return msgs[0]


def call(est, pos, az, el, **kw):
    """A function impl -> result for both_raise."""
    def f(impl):
        return getattr(impl, est)(pos, az, el, **kw)
    return f


# ---------------------------------------------------------------- per-UAV noise, FDE

@case("uav_sigma_invalid")
def _(est, dt):
    p, a, e = good(dt)
    p2, a2, e2 = pair(dt, *good(dt))
    out = []
    for v in (0.0, -1e-3, np.nan, np.inf):
        us = np.full((2, 5, 2), 1e-3)
        us[1, 3, 1] = v
        out.append(Case(p2, a2, e2, {"uav_sigma": us.astype(dt)},
                        what=f"uav_sigma[1, 3, 1] = {v}"))
        if v != 0.0:
            ps = np.full((2, 5), 0.5)
            ps[1, 2] = v
            out.append(Case(p2, a2, e2, {"sigma": 1e-3,
                                         "position_sigma": ps.astype(dt)},
                            what=f"position_sigma[1, 2] = {v}"))
        # from direction vectors (aoa_msd_wls_uav_dir_*, aoa_fde_dir_*)
        out.append(Case(**dir_pair(dt, unit(*bearings(GOOD))),
                        kw={"uav_sigma": us.astype(dt)},
                        what=f"directions=, uav_sigma[1, 3, 1] = {v}"))
    return out


def _edge_sigma_cases(est, dt, values, noises, what, check=None):
    """One case per value and noise form, the value in case 1: ``sigma``
    (both angles), ``uav_sigma`` (every UAV's pair), ``uav_sigma_one``
    (UAV 3's sigma_el) or ``position_sigma`` (UAV 2's, with sigma 1e-3)."""
    p2, a2, e2 = pair(dt, *good(dt))
    out = []
    for v in values:
        for form in noises:
            kw = {"passes": 1} if est == "msd_wls" else {}
            if form == "sigma":
                sig = np.full((2, 2), 1e-3, dt)
                sig[1] = v
                kw["sigma"] = sig
            elif form.startswith("uav_sigma"):
                us = np.full((2, 5, 2), 1e-3, dt)
                if form == "uav_sigma":
                    us[1] = v
                else:
                    us[1, 3, 1] = v
                kw["uav_sigma"] = us
            else:
                ps = np.full((2, 5), 0.5, dt)
                ps[1, 2] = v
                kw.update(sigma=1e-3, position_sigma=ps)
            out.append(Case(p2, a2, e2, kw, check=check,
                            what=f"{what}: {form} = {v!r}"))
    return out


def _sigma_edges(dt):
    """(smallest sigma with a normal square, largest with a finite one)."""
    fi = np.finfo(dt)
    return np.sqrt(dt(fi.tiny)), np.sqrt(dt(fi.max))


@case("sigma_square_not_normal")
def _(est, dt):
    lo, hi = _sigma_edges(dt)
    values = (np.nextafter(lo, dt(0)), dt(1e-20 if dt == np.float32
                                          else 1e-155),
              np.nextafter(hi, dt(np.inf)))
    return _edge_sigma_cases(est, dt, values,
                             ("sigma", "uav_sigma_one", "position_sigma"),
                             "square not normal")


@case("sigma_square_normal")
def _(est, dt):
    lo, hi = _sigma_edges(dt)
    big = dt(1e17 if dt == np.float32 else 1e151)
    out = _edge_sigma_cases(est, dt, (lo, hi), ("position_sigma",),
                            "inside", near_source())
    out += _edge_sigma_cases(est, dt, (big,) if est == "fde" else (lo, big),
                             ("sigma", "uav_sigma"), "inside", near_source())
    return out


@case("plane_variance_overflow")
def _(est, dt):
    _, hi = _sigma_edges(dt)
    big = dt(1e18 if dt == np.float32 else 1e153)
    out = _edge_sigma_cases(est, dt, (big, hi),
                            ("sigma", "uav_sigma", "uav_sigma_one"),
                            "variance overflows")
    if est == "msd_wls":
        for c in list(out):
            out += [Case(c.pos, c.az, c.el, dict(c.kw, passes=n),
                         what=f"{c.what}, P = {n}") for n in (0, 2)]
    return out


@case("position_sigma_alone")
def _(est, dt):
    p2, a2, e2 = pair(dt, *good(dt))
    return [Case(p2, a2, e2, {"position_sigma": 0.5}, bad=None)]


def _lost_cases(dt, values, bad=(1,), check=None):
    """One case per value and noise form, the value in case 1 of a batch of
    two, never of the working dtype (the conversion is what is tested): a
    float as a float64 array, an int in a Python list (NumPy: an object
    array); ``sigma`` (case 1's pair), UAV 3's ``uav_sigma`` el, UAV 2's
    ``position_sigma`` (with sigma 1e-3)."""
    p2, a2, e2 = pair(dt, *good(dt))
    out = []
    for v in values:
        wrap = (lambda x: x) if isinstance(v, int) else (
            lambda x: np.asarray(x, np.float64))
        forms = {
            "sigma": {"sigma": wrap([[1e-3, 1e-3], [v, v]])},
            "uav_sigma": {"uav_sigma": wrap(
                [[[1e-3, 1e-3]] * 5,
                 [[1e-3, 1e-3]] * 3 + [[1e-3, v], [1e-3, 1e-3]]])},
            "position_sigma": {"sigma": 1e-3, "position_sigma": wrap(
                [[0.5] * 5, [0.5, 0.5, v, 0.5, 0.5]])}}
        out += [Case(p2, a2, e2, kw, bad=bad, check=check,
                     what=f"{form} with {v!r}") for form, kw in forms.items()]
    return out


def _scalar_position_sigma(dt, values, bad=None, check=None):
    p2, a2, e2 = pair(dt, *good(dt))
    return [Case(p2, a2, e2, {"sigma": 1e-3, "position_sigma": v}, bad=bad,
                 check=check, what=f"position_sigma = {v!r}") for v in values]


@case("sigma_lost_in_cast")
def _(est, dt):
    huge = [10**400, -10**400]
    if dt == np.float32:
        out = _lost_cases(dt, [-1e-50, 1e-50, -1e-46, 1e39, 10**20] + huge)
        return out + _scalar_position_sigma(
            dt, [np.float64(-1e-50), -1e-50, 1e-50, 10**400, 10**20])
    return (_lost_cases(dt, [-5e-324] + huge)
            + _scalar_position_sigma(dt, [10**400, -10**400, -5e-324]))


@case("sigma_cast_accepted")
def _(est, dt):
    p2, a2, e2 = pair(dt, *good(dt))
    out = []
    for v in (0.0, -0.0):
        ps = np.full((2, 5), 0.5)
        ps[1, 2] = v
        out.append(Case(p2, a2, e2, {"sigma": 1e-3, "position_sigma": ps},
                        check=near_source(), what=f"position_sigma[1, 2] = {v}"))
    out += _scalar_position_sigma(dt, [0.0, -0.0, np.float64(-0.0)],
                                  check=near_source())
    if dt == np.float64:
        out += _lost_cases(dt, [10**20], check=near_source())
        out += _scalar_position_sigma(dt, [10**20], check=near_source())
    return out


def _fde_scene(dt, m):
    t = np.arange(m) * 2.399963
    pos = SRC + 100 * np.stack([np.cos(t), np.sin(t), 0.3 + (np.arange(m) % 7) / 7], -1)
    return tuple(np.stack([x, x]) for x in cast(dt, pos, *bearings(pos)))


@case("fde_max_exclusions")
def _(est, dt):
    p5, a5, e5 = pair(dt, *good(dt))
    p20, a20, e20 = _fde_scene(dt, 20)
    return [Case(p5, a5, e5, {"sigma": 1e-3, "max_exclusions": 4}, bad=None,
                 what="M = 5, E = 4"),
            Case(p20, a20, e20, {"sigma": 1e-3, "max_exclusions": 9},
                 bad=None, what="M = 20, E = 9")]


@case("fde_pfa")
def _(est, dt):
    p2, a2, e2 = pair(dt, *good(dt))
    return [Case(p2, a2, e2, {"sigma": 1e-3, "pfa": v}, bad=None,
                 what=f"pfa = {v}")
            for v in (0.0, -0.0, 1.0, 1, 0, -0.1, 1.5, np.nan, np.inf, -np.inf,
                      10**400, -10**400, -1e-50, np.float64(-1e-50),
                      float(np.finfo(dt).smallest_subnormal),
                      float(np.nextafter(np.finfo(dt).tiny, 0, dtype=dt)))
            + ((1e-50, np.float64(1e-50), 1e39, 1 - 1e-9)
               if dt == np.float32 else ())]


@check("fde_pfa_type")
def _(est, dt):
    p, a, e = good(dt)
    bad = [True, np.bool_(False), "0.01", None, [0.01], np.asarray(0.01)]
    for v in bad:
        both_raise(TypeError, call("fde", p, a, e, sigma=1e-3, pfa=v),
                   match="^pfa must be a real number")
    if np.dtype(np.longdouble).itemsize > 8:  # x86 Linux: float128
        both_raise(TypeError, call("fde", p, a, e, sigma=1e-3,
                                   pfa=np.longdouble("0.01")),
                   match="^pfa: unsupported dtype")


@case("fde_passes")
def _(est, dt):
    p2, a2, e2 = pair(dt, *good(dt))
    return [Case(p2, a2, e2, {"sigma": 1e-3, "passes": k}, bad=None,
                 what=f"passes = {k}") for k in (0, pyaoa.MAX_PASSES + 1)]


@case("fde_untrusted")
def _(est, dt):
    pos = GOOD
    az, el = bearings(pos)
    az, el = az.copy(), el.copy()
    az[[1, 3]] += 0.3
    el[[1, 3]] -= 0.3
    p2, a2, e2 = pair(dt, pos, az, el)
    return [Case(p2, a2, e2, {"sigma": 1e-3, "max_exclusions": 1})]


# ---------------------------------------------------------------- directions

def unit(az, el):
    """The direction vectors of angles (float64)."""
    ce = np.cos(el)
    return np.stack([ce * np.cos(az), ce * np.sin(az), np.sin(el)], -1)


def dir_pair(dt, dirs, pos=GOOD):
    """A batch of two cases with directions=: the good scene (index 0) and
    the given vectors (index 1)."""
    gp, _, _ = good(dt)
    g = unit(*bearings(GOOD))
    p, d, gd = cast(dt, pos, dirs, g)
    return dict(pos=np.stack([gp, p]), az=None, el=None,
                dirs=np.stack([gd, d]))


def dir_kws(est, dt):
    """The keywords a direction row runs with: the estimator's default, and
    for MSD-WLS also per-UAV sigmas and position sigmas
    (aoa_msd_wls_uav_dir_*)."""
    kws = [default_kw(est, dt)]
    if est == "msd_wls":
        kws.append({"uav_sigma": np.full((2, 5, 2), 1e-3, dt),
                    "position_sigma": 0.5})
    return kws


def _dir_cases(est, dt, values, uavs=(0, 3), check=None):
    out = []
    for v in values:
        for uav in uavs:
            d = unit(*bearings(GOOD))
            d[uav] = v(dt) if callable(v) else v
            out += [Case(**dir_pair(dt, d), kw=kw, check=check,
                         what=f"dir[{uav}] = {d[uav]}, {sorted(kw)}")
                    for kw in dir_kws(est, dt)]
    return out


@case("direction_zero")
def _(est, dt):
    return _dir_cases(est, dt, ([0.0, 0.0, 0.0], [-0.0, 0.0, -0.0]))


@case("direction_nonfinite")
def _(est, dt):
    return _dir_cases(est, dt, [[v if k == j else 0.5 for k in range(3)]
                                for v in (np.nan, np.inf, -np.inf)
                                for j in (0, 2)])


def _length(rel, limit):
    return lambda dt: (np.array([0.6, 0.0, 0.8])
                       * rel * np.sqrt(getattr(np.finfo(dt), limit)))


@case("direction_length")
def _(est, dt):
    return _dir_cases(est, dt, (_length(0.5, "tiny"), _length(2.0, "max")))


@case("direction_any_length")
def _(est, dt):
    return [Case(c.pos, c.az, c.el, kw, check=c.check,
                 what=f"{c.what}, {sorted(kw)}", dirs=c.dirs)
            for c in _any_length(est, dt) for kw in dir_kws(est, dt)]


def _any_length(est, dt):
    out = []
    g = unit(*bearings(GOOD))
    for what, d in (("scaled 1e-3, 1e6", g * np.array([1e-3, 1e6, 1, -2, 3])[:, None]),
                    ("toward the source", SRC - GOOD)):
        out.append(Case(**dir_pair(dt, d), kw=default_kw(est, dt),
                        check=near_source(), what=what))
    d = g.copy()  # just-normal squared length, at UAV 1
    d[1] = d[1] * 1.5 * np.sqrt(np.finfo(dt).tiny)
    out.append(Case(**dir_pair(dt, d), kw=default_kw(est, dt),
                    check=near_source(), what="|v| = 1.5 sqrt(tiny)"))
    above = GOOD.copy()  # UAV 2 straight above the source
    above[2, :2] = SRC[:2]
    d = unit(*bearings(above))
    d[2] = [0.0, -0.0, 5.0]
    out.append(Case(**dir_pair(dt, d, above), kw=default_kw(est, dt),
                    check=near_source(tol={np.float32: 0.1,
                                           np.float64: 1e-8}),
                    what="vertical"))
    return out


@check("directions_shape")
def _(est, dt):
    p, a, e = good(dt)
    d = cast(dt, unit(a, e))[0]
    for bad in (d[:, :2], d[:, 0], d[:4], np.concatenate([d, d[:1]])):
        both_raise(ValueError,
                   lambda impl: getattr(impl, est)(p, directions=bad),
                   match="directions must have shape|mismatched UAV count")
    both_raise(TypeError,
               lambda impl: getattr(impl, est)(p, a, e, directions=d),
               match="not both")
    both_raise(TypeError, lambda impl: getattr(impl, est)(p),
               match="or as directions=")
    both_raise(TypeError, lambda impl: getattr(impl, est)(p, a),
               match="or as directions=")


# ---------------------------------------------------------------- Python-only checks

def re_shape(shape):
    return re.escape(str(tuple(shape)))


@check("count_bad_type")
def _(est, dt):
    p, a, e = good(dt)
    key = "iterations" if est == "cis" else "passes"
    # pyaoa.reference.msd_wls checks P with the CIS helper, so its message
    # says "iterations" where the extension wrapper says "passes": same
    # exception type, different wording (reported; not asserted)
    same = est == "cis"
    for v in (-1, np.int64(-1), -(2 ** 70)):
        both_raise(ValueError, call(est, p, a, e, **{key: v}), match=">= 0",
                   same_message=same)
    for v in (1.5, 3.0, "3", True, np.bool_(False), None, np.float64(2.0)):
        both_raise(TypeError, call(est, p, a, e, **{key: v}), match="an int",
                   same_message=same)
    # the valid integer types
    for v in (2, np.uint8(2), np.int64(2)):
        assert getattr(pyaoa, est)(p, a, e, **{key: v}).ok


@check("positions_shape")
def _(est, dt):
    p, a, e = good(dt)
    for bad in (p[:, :2], np.concatenate([p, p[:, :1]], 1), p[0], p[:, 0],
                np.asarray(1.0, dt)):
        both_raise(ValueError, call(est, bad, a, e),
                   match=r"positions must have shape \(\.\.\., M, 3\), got "
                   + re_shape(np.shape(bad)))


@check("angles_shape")
def _(est, dt):
    p, a, e = good(dt)
    for aa, ee in ((a[0], e), (a, e[0])):
        both_raise(ValueError, call(est, p, aa, ee),
                   match="azimuth and elevation must have shape")


@check("mismatched_m")
def _(est, dt):
    p, a, e = good(dt)
    a6 = np.append(a, a[:1])
    for aa, ee in ((a[:4], e), (a, e[:4]), (a6, e), (a[:4], e[:4])):
        msg = both_raise(ValueError, call(est, p, aa, ee),
                         match="mismatched UAV count: positions has M=5")
        assert f"azimuth {aa.shape[-1]}, elevation {ee.shape[-1]}" in msg


@check("batch_not_broadcast")
def _(est, dt):
    p, a, e = good(dt)
    p3 = np.broadcast_to(p, (3, 5, 3))
    a2, e2 = np.broadcast_to(a, (2, 5)), np.broadcast_to(e, (2, 5))
    msg = both_raise(ValueError, call(est, p3, a2, e2), match="do not broadcast")
    assert "(3, 5, 3)" in msg and "(2, 5)" in msg, msg
    # a broadcastable batch is fine: (3, 1, 5, 3) with (2, 5) -> (3, 2)
    r = getattr(pyaoa, est)(p3[:, None], a2, e2)
    assert r.status.shape == (3, 2) and r.ok.all()
    if est == "cis":
        msg = both_raise(ValueError, call(est, p, a2, e2,
                                          init=np.zeros((4, 3), dt)),
                         match="do not broadcast")
        assert "init (4, 3)" in msg and "(2, 5)" in msg, msg
        both_raise(ValueError, call(est, p, a2, e2, init=np.zeros(2, dt)),
                   match=r"init must have shape \(\.\.\., 3\), got \(2,\)")
    if est == "msd_wls":
        msg = both_raise(ValueError, call(est, p, a2, e2,
                                          sigma=np.full((3, 2), 1e-3)),
                         match="does not broadcast")
        assert "sigma (3, 2)" in msg and "batch (2,)" in msg, msg
        both_raise(ValueError, call(est, p, a2, e2, sigma=[1e-3] * 3),
                   match=r"sigma must be a scalar or have shape \(\.\.\., 2\)")


@check("non_contiguous_read_only")
def _(est, dt):
    rng = np.random.default_rng(5)
    pos = GOOD + rng.normal(0, 5, (4, 5, 3))
    az, el = bearings(pos)
    az = az + rng.normal(0, 1e-3, az.shape)
    pos, az, el = cast(dt, pos, az, el)
    kw = default_kw(est, dt)
    extra = {}
    if est == "cis":
        extra["init"] = (SRC + rng.normal(0, 1, (4, 3))).astype(dt)
    if est == "msd_wls":
        extra["sigma"] = rng.uniform(1e-3, 2e-3, (4, 2)).astype(dt)
    for impl_name, impl in IMPLS:
        fn = getattr(impl, est)
        want = fn(pos, az, el, **kw, **extra)
        # strided views of bigger arrays, Fortran order
        big_p = np.zeros((8, 5, 6), dt)
        big_p[::2, :, ::2] = pos
        big_a = np.zeros((4, 15), dt)
        big_a[:, ::3] = az
        v_p, v_a, f_e = big_p[::2, :, ::2], big_a[:, ::3], np.asfortranarray(el)
        assert not (v_p.flags.c_contiguous or v_a.flags.c_contiguous
                    or f_e.flags.c_contiguous)
        views = {k: np.asfortranarray(v) for k, v in extra.items()}
        # read-only copies
        ro = [x.copy() for x in (pos, az, el)]
        ro_x = {k: v.copy() for k, v in extra.items()}
        for x in ro + list(ro_x.values()):
            x.flags.writeable = False
        before = [x.copy() for x in ro]
        for args, ex in (((v_p, v_a, f_e), views), (tuple(ro), ro_x),
                         ((v_p[:, ::-1][:, ::-1], ro[1], f_e), ro_x)):
            got = fn(*args, **kw, **ex)
            for f in FIELDS[est] + ("status",):
                assert same_bits(getattr(got, f), getattr(want, f)), (
                    impl_name, f)
        for x, y in zip(ro, before):
            assert same_bits(x, y)  # never modified
        assert same_bits(big_p[::2, :, ::2], pos)


@check("unsupported_dtype")
def _(est, dt):
    p, a, e = good(dt)
    bads = [np.complex64, np.complex128, object, "U8"]
    if np.finfo(np.longdouble).nmant > np.finfo(np.float64).nmant:
        bads.append(np.longdouble)

    def conv(x, t):
        return x.astype(str).astype(t) if t == "U8" else x.astype(t)

    for t in bads:
        for k in range(3):
            args = [p, a, e]
            args[k] = conv(args[k], t)
            both_raise(TypeError, call(est, *args), match="unsupported dtype")
        if est == "cis":
            both_raise(TypeError, call(est, p, a, e, init=conv(SRC, t)),
                       match="init: unsupported dtype")
        if est == "msd_wls":
            both_raise(TypeError,
                       call(est, p, a, e, sigma=conv(np.array([1e-3, 1e-3]), t)),
                       match="sigma: unsupported dtype")


def _good_args(est, dt):
    """Every array argument of ``est`` with a good value, by name."""
    p, a, e = good(dt)
    args = {"positions": p, "azimuth": a, "elevation": e}
    if est == "cis":
        args["init"] = SRC.astype(dt)
    if est == "msd_wls":
        args["sigma"] = np.array([1e-3, 2e-3], dt)
    return args


def _extra_calls(est, dt, make):
    """(argument name, call) for every input of ``est``, the argument
    replaced by ``make(name, value)``."""
    args = _good_args(est, dt)
    out = []
    for name in args:
        kw = dict(args)
        kw[name] = make(name, kw[name])
        pos, az, el = kw.pop("positions"), kw.pop("azimuth"), kw.pop("elevation")
        out.append((name, call(est, pos, az, el, **kw)))
    return out


@check("masked_array")
def _(est, dt):
    for name, f in _extra_calls(est, dt, lambda n, v: np.ma.masked_array(v)):
        both_raise(TypeError, f, match=f"^{name}: masked arrays")


@check("ragged_list")
def _(est, dt):
    def ragged(name, v):
        rows = np.atleast_2d(v).tolist()
        return rows + [rows[0][:-1]]

    for name, f in _extra_calls(est, dt, ragged):
        both_raise(ValueError, f, match=f"^{name}: not a regular array")


@check("too_many_batch_dims")
def _(est, dt):
    deep = (1,) * 63
    for name, f in _extra_calls(
            est, dt, lambda n, v: v if n == "positions"
            else v.reshape(deep + v.shape)):
        if name == "positions":  # 63 + (M, 3): more than NumPy can hold
            continue
        both_raise(ValueError, f, match=f"^{name}: too many batch dimensions")


@check("byte_order")
def _(est, dt):
    p, a, e = good(dt)
    swapped = [x.astype(x.dtype.newbyteorder(">")) for x in (p, a, e)]
    assert not swapped[0].dtype.isnative or sys.byteorder == "big"
    for impl_name, impl in IMPLS:
        fn = getattr(impl, est)
        want, got = fn(p, a, e), fn(*swapped)
        for f in FIELDS[est] + ("status",):
            assert same_bits(getattr(got, f), getattr(want, f)), (impl_name, f)


@check("python_options")
def _(est, dt):
    p, a, e = good(dt)
    opts = {"msd_ls": [], "cis": [("init", [12, -7, 3]),
                                  ("init", (12.0, -7.0, 3.0))],
            "msd_wls": [("sigma", 1e-3), ("sigma", 1), ("sigma", [1e-3, 2e-3])]}
    for impl_name, impl in IMPLS:
        fn = getattr(impl, est)
        for key, v in opts[est]:
            got = fn(p, a, e, **{key: v})
            want = fn(p, a, e, **{key: np.asarray(v, dt)})
            for f in FIELDS[est]:
                assert same_bits(getattr(got, f), getattr(want, f)), (
                    impl_name, key, v, f)


@check("python_big_ints")
def _(est, dt):
    args = _good_args(est, dt)
    for name in args:
        for v, f in ((10**20, 1e20), (10**400, math.inf), (-10**400, -math.inf)):
            def with_(x, name=name):
                kw = dict(args)
                rows = kw[name].tolist()  # Python floats
                flat = rows if not isinstance(rows[0], list) else rows[0]
                flat[-1] = x
                kw[name] = rows
                return kw
            for impl_name, impl in IMPLS:
                fn = getattr(impl, est)
                with np.errstate(all="ignore"):
                    got = fn(**with_(v), on_error="nan")
                    want = fn(**with_(f), on_error="nan")
                for fld in got._fields:
                    assert same_bits(getattr(got, fld), getattr(want, fld)), (
                        impl_name, name, v, fld)


@check("converted_dtype")
def _(est, dt):
    ipos = np.round(GOOD).astype(np.int64)
    az, el = bearings(ipos)
    kw = default_kw(est, dt)
    cases = [
        # (inputs, the same inputs converted by hand, working dtype)
        ((ipos, az, el), (ipos.astype(np.float64), az, el), np.float64),
        ((ipos.astype(np.int32), az.astype(np.float32), el.astype(np.float32)),
         (ipos.astype(np.float64), az.astype(np.float32), el.astype(np.float32)),
         np.float64),
        ((ipos.astype(np.float16), az.astype(np.float16), el.astype(np.float16)),
         (ipos.astype(np.float16).astype(np.float32),
          az.astype(np.float16).astype(np.float32),
          el.astype(np.float16).astype(np.float32)), np.float32),
        ((ipos.astype(np.float32), az.astype(np.float16), el.astype(np.float32)),
         (ipos.astype(np.float32), az.astype(np.float16).astype(np.float32),
          el.astype(np.float32)), np.float32),
        ((ipos.astype(np.float16), az.astype(np.float16), el),
         (ipos.astype(np.float16).astype(np.float64),
          az.astype(np.float16).astype(np.float64), el), np.float64),
        # bool (0/1) angles: converted like integers (a valid geometry here)
        ((ipos, np.zeros(5, bool), el), (ipos.astype(np.float64), np.zeros(5), el),
         np.float64),
    ]
    if dt == np.float32:  # the float32 half of the list
        cases = [c for c in cases if c[2] == np.float32]
    else:
        cases = [c for c in cases if c[2] == np.float64]
    for impl_name, impl in IMPLS:
        fn = getattr(impl, est)
        for raw, conv, wdt in cases:
            with np.errstate(all="ignore"):
                r1 = fn(*raw, **kw, on_error="nan")
                r2 = fn(*conv, **kw, on_error="nan")
            for f in FIELDS[est] + ("status",):
                v = getattr(r1, f)
                if f != "status":
                    assert v.dtype == wdt, (impl_name, f, v.dtype)
                assert same_bits(v, getattr(r2, f)), (impl_name, f)
        # integer inputs really succeed (a real geometry)
        assert fn(ipos, az, el, **kw).ok


@check("empty_batch")
def _(est, dt):
    for batch in ((0,), (3, 0)):
        pos = np.zeros(batch + (5, 3), dt)
        ang = np.zeros(batch + (5,), dt)
        extra = {}
        if est == "cis":
            extra["init"] = np.zeros(batch + (3,), dt)
        if est == "msd_wls":
            extra["sigma"] = np.ones(batch + (2,), dt)
        shapes = {"position": batch + (3,), "status": batch,
                  "radius": batch, "sigma2_paper": batch, "sigma2": batch,
                  "covariance": batch + (3, 3)}
        outs = []
        for impl_name, impl in IMPLS:
            fn = getattr(impl, est)
            for on_error in ("raise", "nan"):
                for ex in ({}, extra):
                    r = fn(pos, ang, ang, **ex, on_error=on_error)
                    assert r.status.dtype == np.int32
                    for f in FIELDS[est] + ("status",):
                        v = getattr(r, f)
                        assert v.shape == shapes[f], (impl_name, f, v.shape)
                        if f != "status":
                            assert v.dtype == dt
                    outs.append(r)
        # also the TOO_FEW / TOO_MANY M checks are per case: nothing to fail
        r = getattr(pyaoa, est)(np.zeros((0, 1, 3), dt), np.zeros((0, 1), dt),
                                np.zeros((0, 1), dt))
        assert r.status.shape == (0,)


# ---------------------------------------------------------------- tracker

def _track_scene(dt, k=16):
    """One good track: 4 UAVs on a 600 m orbit taking turns at 10 Hz, an
    emitter walking at 1.5 m/s, noiseless bearings."""
    i = np.arange(k)
    t = i * 0.1
    ang = i % 4 * np.pi / 2 + 0.05 * t
    uav = np.stack([600 * np.cos(ang), 600 * np.sin(ang), 80 + 10 * (i % 4)],
                   axis=-1)
    src = np.stack([1.5 * t, 0 * t, 0 * t], axis=-1)
    d = src - uav
    az = np.arctan2(d[:, 1], d[:, 0])
    el = np.arctan2(d[:, 2], np.hypot(d[:, 0], d[:, 1]))
    return cast(dt, t, uav, az, el, d)


TRACK_KW = dict(sigma=0.01, q=0.5, vel_sigma=5.0, max_dt=1.0, pfa=1e-3)


def _track_both(dt, args, kw, want, rows, dirs=False, raises=True):
    """pyaoa.track and the reference on one track: the same bits; ``want``
    at ``rows`` (None: every bearing), OK elsewhere; a rejected bearing
    leaves the state as the previous row's; "raise" raises the status at
    the first such row (GATED: no error)."""
    t, uav, az, el, d = args
    pos = (t, uav) + ((None, None) if dirs else (az, el))
    ex = {"directions": d} if dirs else {}
    res = []
    for name, impl in IMPLS:
        with np.errstate(all="ignore"):
            r = impl.track(*pos, **ex, **kw, on_error="nan")
        res.append(r)
        k = t.shape[-1]
        exp = np.zeros(k, np.int32)
        exp[list(range(k)) if rows is None else list(rows)] = want
        assert np.array_equal(r.status, exp), (name, r.status, want)
        assert r.state.dtype == dt and r.status.dtype == np.int32
        if rows is None:
            assert np.isnan(r.state).all() and np.isnan(r.nis).all()
        else:
            for j in rows:
                assert np.array_equal(r.state[j], r.state[j - 1]), (name, j)
                assert np.array_equal(r.covariance[j], r.covariance[j - 1])
                assert np.isnan(r.nis[j]) == (want != ERR_GATED)
        if want in (OK, ERR_GATED) or not raises:
            with np.errstate(all="ignore"):
                r2 = impl.track(*pos, **ex, **kw)  # "raise": no error
            assert r2 == r
        else:
            first = 0 if rows is None else min(rows)
            with pytest.raises(AOAError) as ei, np.errstate(all="ignore"):
                impl.track(*pos, **ex, **kw)
            assert ei.value.status == want and ei.value.index == (first,)
    assert res[0] == res[1]


@check("track_config")
def _(est, dt):
    args = _track_scene(dt)
    for bad in (dict(q=-1.0), dict(q=np.nan), dict(q=np.inf),
                dict(q=-np.inf), dict(max_dt=0.0), dict(max_dt=-1.0),
                dict(max_dt=np.nan), dict(max_dt=np.inf),
                dict(max_dt=-np.inf)):
        _track_both(dt, args, {**TRACK_KW, **bad}, ERR_CONFIG, None)


@check("track_vel_sigma")
def _(est, dt):
    args = _track_scene(dt)
    bads = [0.0, -1.0, np.nan, np.inf] + ([1e-30] if dt == np.float32 else [])
    for v in bads:
        _track_both(dt, args, {**TRACK_KW, "vel_sigma": v}, ERR_SIGMA, None)


@check("track_pfa")
def _(est, dt):
    args = _track_scene(dt)
    for v in (1.0, 1.5, -0.1, np.nan, np.inf, -np.inf,
              float(np.finfo(dt).tiny) / 2):
        _track_both(dt, args, {**TRACK_KW, "pfa": v}, ERR_PFA, None)
    _track_both(dt, args, {**TRACK_KW, "pfa": 0.0}, OK, [])


@check("track_sigma")
def _(est, dt):
    args = _track_scene(dt)
    for v in (0.0, -0.01, np.nan, np.inf, [0.01, 0.0]):
        _track_both(dt, args, {**TRACK_KW, "sigma": v}, ERR_SIGMA, None)


@check("track_position_sigma")
def _(est, dt):
    args = _track_scene(dt)
    for v in (-1.0, np.nan):
        ps = np.zeros(16)
        ps[9] = v
        _track_both(dt, args, {**TRACK_KW, "position_sigma": ps}, ERR_SIGMA,
                    [9])


@check("track_bad_bearing")
def _(est, dt):
    for where, value, code in (("t", np.nan, ERR_NONFINITE),
                               ("uav", np.nan, ERR_NONFINITE),
                               ("az", np.nan, ERR_NONFINITE),
                               ("el", 7.0, ERR_RANGE)):
        t, uav, az, el, d = _track_scene(dt)
        {"t": t, "az": az, "el": el}.get(where, uav[:, 1])[8] = value
        _track_both(dt, (t, uav, az, el, d), TRACK_KW, code, [8])
    t, uav, az, el, d = _track_scene(dt)
    d[8] = 0.0
    _track_both(dt, (t, uav, az, el, d), TRACK_KW, ERR_DIRECTION, [8],
                dirs=True)


@check("track_old")
def _(est, dt):
    t, uav, az, el, d = _track_scene(dt)
    t[9] = t[8] - dt(0.05)
    _track_both(dt, (t, uav, az, el, d), TRACK_KW, ERR_TIME, [9])


@check("track_gap")
def _(est, dt):
    t, uav, az, el, d = _track_scene(dt)
    t[10:] += dt(1.5)
    _track_both(dt, (t, uav, az, el, d), TRACK_KW, ERR_GAP, range(10, 16))


@check("track_outlier")
def _(est, dt):
    t, uav, az, el, d = _track_scene(dt)
    az[11] += dt(0.4)
    _track_both(dt, (t, uav, az, el, d), TRACK_KW, ERR_GATED, [11])


@check("track_start")
def _(est, dt):
    t, uav, az, el, d = _track_scene(dt)
    uav[:4] = uav[0]
    az[:4], el[:4] = az[0], el[0]
    _track_both(dt, (t, uav, az, el, d), TRACK_KW, ERR_ILL_CONDITIONED, None)
    args = _track_scene(dt)
    for cov, code in ((-np.eye(3), ERR_ILL_CONDITIONED),
                      (np.full((3, 3), np.nan), ERR_NONFINITE)):
        ini = (np.zeros(3), cov, -0.1)
        _track_both(dt, args, {**TRACK_KW, "init": ini}, code, None)


@check("track_args")
def _(est, dt):
    t, uav, az, el, _ = _track_scene(dt)
    for kw, exc in ((dict(start=1), ValueError), (dict(start=17), ValueError),
                    (dict(start=2.0), TypeError),
                    (dict(init=[0, 0, 0]), TypeError),
                    (dict(q="1"), TypeError), (dict(pfa=None), TypeError),
                    (dict(max_dt=[1.0]), TypeError),
                    (dict(vel_sigma=True), TypeError)):
        both_raise(exc, lambda impl: impl.track(t, uav, az, el,
                                                **{**TRACK_KW, **kw}))
    both_raise(ValueError, lambda impl: impl.track(t[:-1], uav, az, el,
                                                   **TRACK_KW), match="times")


# ---------------------------------------------------------------- the test

# ---------------------------------------------------- frames (issue 24)

_UNIT_Q = np.array([0.5, 0.5, -0.5, 0.5])  # a unit quaternion, exact


def _frames_run(impl, est, dt, q, mount=None, v=(1.0, 2.0, -0.5), az=0.3,
                el=-0.2):
    """The frames call of est on a batch of two: the good case (index 0)
    and (q, mount, v or az/el) (index 1); on_error="nan"."""
    with np.errstate(over="ignore", invalid="ignore"):
        qq = np.stack([_UNIT_Q, np.asarray(q, np.float64)]).astype(dt)
        mm = None if mount is None else np.stack(
            [_UNIT_Q, np.asarray(mount, np.float64)]).astype(dt)
        if est == "body_to_enu":
            vv = np.stack([[1.0, 2.0, -0.5], np.asarray(v, np.float64)]).astype(dt)
            return impl.body_to_enu(qq, vv, mount=mm, on_error="nan")
        aa = np.array([0.3, az]).astype(dt)
        ee = np.array([-0.2, el]).astype(dt)
        return impl.body_azel_to_enu(qq, aa, ee, mount=mm, on_error="nan")


def _frames_expect(est, dt, want, **kw):
    """Both implementations: case 1 has status want and NaN, case 0 is OK
    and finite, the same bits; on_error="raise" raises the status at (1,)."""
    res = [_frames_run(impl, est, dt, **kw) for _, impl in IMPLS]
    for r in res:
        assert r.status.tolist() == [OK, want], (est, kw, r.status)
        assert np.isfinite(r.direction[0]).all()
        assert np.isnan(r.direction[1]).all()
        assert r.direction.dtype == dt
    assert same_bits(res[0].direction, res[1].direction)
    if want != OK:
        _frames_raise(est, dt, want, **kw)


def _frames_raise(est, dt, want, q, mount=None, v=(1.0, 2.0, -0.5), az=0.3,
                  el=-0.2):
    for _, impl in IMPLS:
        with np.errstate(over="ignore", invalid="ignore"):
            qq = np.stack([_UNIT_Q, np.asarray(q, np.float64)]).astype(dt)
            mm = None if mount is None else np.stack(
                [_UNIT_Q, np.asarray(mount, np.float64)]).astype(dt)
        with pytest.raises(AOAError) as ei:
            if est == "body_to_enu":
                vv = np.stack([[1.0, 2.0, -0.5],
                               np.asarray(v, np.float64)]).astype(dt)
                impl.body_to_enu(qq, vv, mount=mm)
            else:
                impl.body_azel_to_enu(qq, np.array([0.3, az]).astype(dt),
                                      np.array([-0.2, el]).astype(dt), mount=mm)
        assert ei.value.status == want and ei.value.index == (1,)
        assert STATUS_NAMES[want] in str(ei.value)


def _next_after_limit(dt, sign):
    lim = AZ_LIMIT[dt]
    return np.nextafter(lim, dt(np.inf)) * dt(sign)


@check("frames_nonfinite")
def _(est, dt):
    for bad in (np.nan, np.inf, -np.inf):
        _frames_expect(est, dt, ERR_NONFINITE, q=[1.0, 0, bad, 0])
        _frames_expect(est, dt, ERR_NONFINITE, q=_UNIT_Q, mount=[bad, 0, 0, 1.0])
        _frames_expect(est, dt, ERR_NONFINITE, q=np.zeros(4), mount=[bad, 0, 0, 1.0])
        if est == "body_to_enu":
            _frames_expect(est, dt, ERR_NONFINITE, q=_UNIT_Q, v=[0, bad, 0])
            _frames_expect(est, dt, ERR_NONFINITE, q=np.zeros(4), v=[0, 0, bad])
        else:
            _frames_expect(est, dt, ERR_NONFINITE, q=_UNIT_Q, az=bad)
            _frames_expect(est, dt, ERR_NONFINITE, q=np.zeros(4), el=bad)


@check("frames_range")
def _(est, dt):
    for a in (7.0, -7.0, _next_after_limit(dt, 1), _next_after_limit(dt, -1)):
        _frames_expect(est, dt, ERR_RANGE, q=_UNIT_Q, az=a)
        _frames_expect(est, dt, ERR_RANGE, q=np.zeros(4), el=a)
    # exactly the limit: accepted
    for impl in (pyaoa, reference):
        r = impl.body_azel_to_enu(_UNIT_Q.astype(dt), AZ_LIMIT[dt], -AZ_LIMIT[dt])
        assert r.status == OK


@check("frames_attitude")
def _(est, dt):
    for q in (np.zeros(4), 1.1 * _UNIT_Q, [1.0, 0.0625, 0, 0.001]):
        _frames_expect(est, dt, ERR_ATTITUDE, q=q)
        _frames_expect(est, dt, ERR_ATTITUDE, q=_UNIT_Q, mount=q)
    edge = [1.0, 0.0625, 0.0, 0.0]  # |q|^2 = 1 + 2^-8 exactly: accepted
    for impl in (pyaoa, reference):
        fn = getattr(impl, est)
        args = ([[1.0, 0, 0]] if est == "body_to_enu" else [0.0, 0.0])
        assert fn(np.asarray(edge, dt), *args).status == OK
        assert fn(np.asarray(edge, dt), *args, mount=np.asarray(edge, dt)).status == OK


@check("frames_direction")
def _(est, dt):
    fi = np.finfo(dt)
    tiny = float(np.sqrt(fi.tiny)) * 0.5
    big = float(np.sqrt(fi.max)) * 2
    for v in ([0.0, 0, 0], [-0.0, 0, -0.0], [tiny, 0, 0], [0, big, 0]):
        _frames_expect(est, dt, ERR_DIRECTION, q=_UNIT_Q, v=v)
    # NONFINITE and ATTITUDE come first
    _frames_expect(est, dt, ERR_ATTITUDE, q=np.zeros(4), v=[0.0, 0, 0])


@check("frames_shape")
def _(est, dt):
    q = _UNIT_Q.astype(dt)
    for impl in (pyaoa, reference):
        fn = getattr(impl, est)
        tail = ([np.ones(3, dt)] if est == "body_to_enu"
                else [np.zeros((), dt), np.zeros((), dt)])
        with pytest.raises(ValueError, match="q"):
            fn(q[:3], *tail)
        with pytest.raises(ValueError, match="mount"):
            fn(q, *tail, mount=np.ones(3, dt))
        with pytest.raises(ValueError, match="broadcast"):
            fn(np.stack([q, q, q]), *[np.stack([t, t]) for t in tail])
        if est == "body_to_enu":
            with pytest.raises(ValueError, match="dir_body"):
                fn(q, np.ones(4, dt))


PARAMS = [
    pytest.param(row, est, dt, id=f"{row.id}-{est}-{np.dtype(dt).name}")
    for row in TABLE for est in row.estimators for dt in DTYPES
]


def test_every_row_has_exactly_one_check():
    ids = [r.id for r in TABLE]
    assert len(ids) == len(set(ids))
    for r in TABLE:
        assert (r.id in CASES) != (r.id in CHECKS), r.id
        if r.id in CASES:  # run_status_case asserts a C status
            assert r.c_status is not None, r.id
    assert set(CASES) | set(CHECKS) == set(ids)
    assert markdown_table().count("\n") == len(TABLE) + 2


def test_doc_is_up_to_date():
    from pathlib import Path

    doc = Path(__file__).resolve().parents[2] / "docs" / "BAD_INPUTS.md"
    if not doc.is_file():
        pytest.skip(f"{doc} not found (not a source checkout)")
    assert doc.read_text(encoding="utf-8") == markdown_doc(), (
        f"docs/BAD_INPUTS.md is stale: run {DOC_COMMAND}")


@pytest.mark.parametrize("row,est,dtype", PARAMS)
def test_bad_input(row, est, dtype):
    if row.id in CHECKS:
        CHECKS[row.id](est, dtype)
        return
    cases = CASES[row.id](est, dtype)
    assert cases
    for c in cases:
        run_status_case(row, est, dtype, c)


@pytest.mark.parametrize("impl", [pyaoa, reference], ids=["extension", "reference"])
def test_float32_conversions_do_not_warn(impl):
    # Options converted to float32 overflow or underflow silently: the
    # status says what happened (NaN / inf are the core's to reject), a
    # RuntimeWarning from the cast would only be noise.
    import warnings
    p, a, e = good(np.float32)
    calls = [
        (ERR_NONFINITE, lambda: impl.cis(p, a, e, init=[1e300, 0, 0],
                                         on_error="nan")),
        (ERR_SIGMA, lambda: impl.msd_wls(p, a, e, sigma=1e300, on_error="nan")),
        (ERR_SIGMA, lambda: impl.msd_wls(p, a, e, sigma=1e-3,
                                         position_sigma=np.float64(-1e-50),
                                         on_error="nan")),
        (ERR_PFA, lambda: impl.fde(p, a, e, sigma=1e-3, pfa=1e300,
                                   on_error="nan")),
        (ERR_PFA, lambda: impl.fde(p, a, e, sigma=1e-3, pfa=1e-50,
                                   on_error="nan")),
    ]
    for want, f in calls:
        with warnings.catch_warnings():
            warnings.simplefilter("error")
            assert f().status == want
