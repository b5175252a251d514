"""Pure-NumPy reference of the C core: the same bits, independently.

This package repeats the C templates ``csrc/*.template.c`` (the sincos
constants in ``csrc/sincos_consts.h``) operation for operation: the same
constants rounded to the same type, the same association of every
expression, the same sequential order of every sum (azimuth plane of UAV
0, elevation plane of UAV 0, azimuth plane of UAV 1, ...), float32
arithmetic in float32.  It imports nothing from the
extension (``pyaoa._core``); the bit-for-bit tests
(``tests/python/test_bitexact.py``, ``tests/golden/``) compare the two.

How the C code maps to NumPy
----------------------------
* The batch of N cases is the vectorised axis.  Element-wise expressions
  (planes, residuals, signs) are evaluated for all UAVs at once on (M, N)
  arrays; that cannot change a bit, since each element is the same single
  IEEE operation.  Every *sum over UAVs* is a Python loop over the UAVs, one
  ``acc = acc + x`` per C statement (independent accumulators may be rows
  of one stacked array: still one IEEE addition per element), never
  ``np.sum``/``np.dot``/``@`` (which reorder).
* Per-case branches (status checks) become masks; a failing case computes
  garbage that is masked to NaN at the end and never mixes with the others.
* Constants are NumPy scalars of the working type (``np.float32(...)``), so
  no operation is promoted to float64; ``check_dtypes`` guards this.
* Error outputs are the C core's ``NAN`` (quiet NaN, sign bit clear:
  0x7fc00000 / 0x7ff8000000000000), written explicitly, never propagated.

Any change to the operation order in the C files must be made here too.

The functions take the arguments of their :mod:`pyaoa` namesakes (bearings
as angles or ``directions=``), less ``workers``.

Layout: ``_precision`` (constants, element-wise C idioms), ``_sincos``,
``_planes`` (what the estimators share: planes from angles or direction
vectors, sums, inverse), ``_msd`` (MSD-LS, CIS), ``_wls`` (MSD-WLS),
``_fde``, ``_frames`` (a body-frame bearing and the attitude into ENU),
``_track`` (the tracker).
"""

from __future__ import annotations

from ._msd import cis, msd_ls
from ._precision import MAX_ITERATIONS, MAX_PASSES, MAX_UAVS, MIN_UAVS
from ._sincos import sincos
from ._fde import fde
from ._wls import msd_wls
from ._frames import body_azel_to_enu, body_to_enu
from ._track import track

__all__ = ["MAX_UAVS", "MIN_UAVS", "MAX_ITERATIONS", "MAX_PASSES", "sincos",
           "msd_ls", "cis", "msd_wls", "fde", "body_to_enu", "body_azel_to_enu",
           "track"]
