# cython: language_level=3, boundscheck=False, wraparound=False
# cython: initializedcheck=False, cdivision=True, embedsignature=True
"""Low-level batch loops over the C core (private: use :mod:`pyaoa`).

:func:`solve` takes C-contiguous arrays of one precision, already shaped
``(N, M, 3)`` / ``(N, M)`` / ``(N, extra width)`` by :mod:`pyaoa._args`,
runs the N cases with the GIL released, one C call per case, and returns
freshly allocated outputs.  The C core writes each case's result struct
straight into one record of a NumPy structured array whose fields are the
estimator's table entry (:mod:`pyaoa._estimators`), so no field is copied
out by hand.  Errors are per case, in the int32 status array; outputs of
failed cases are NaN (filled by the core).
"""

from cpython.exc cimport PyErr_CheckSignals
from cpython.mem cimport PyMem_RawFree, PyMem_RawMalloc

import numpy as np
cimport numpy as cnp

from ._estimators import ESTIMATORS

cnp.import_array()

# The declarations of include/aoa3d.h are in _core.pxd (same name: included
# automatically).


ctypedef float vec3_f32[3]
ctypedef double vec3_f64[3]

#: Capacity of the core (compile-time ``AOA_MAX_UAVS``, meson option max_uavs)
MAX_UAVS = <int>AOA_MAX_UAVS
#: Largest CIS iteration count the core accepts
MAX_ITERATIONS = <int>AOA_MAX_ITERATIONS
#: Largest MSD-WLS reweighting pass count the core accepts
MAX_PASSES = <int>AOA_MAX_PASSES
#: Fewest UAVs for a fix
MIN_UAVS = <int>AOA_MIN_UAVS
#: Version of the C core (``AOA3D_VERSION_STRING``)
CORE_VERSION = AOA3D_VERSION_STRING.decode("ascii")


def status_name(code):
    """Name of a status code as the C core spells it (``aoa_status_name``);
    ``"AOA_ERR_UNKNOWN"`` for any other integer, however large."""
    c = int(code)
    if c < -2147483648 or c > 2147483647:  # compared as Python ints
        return "AOA_ERR_UNKNOWN"
    return aoa_status_name(<int>c).decode("ascii")


# One implementation for both precisions: ``real`` is a fused type, Cython
# compiles each function twice and dispatches on the arrays' dtype;
# ``if real is float`` picks the core's _f32 or _f64 entry point at compile
# time.
ctypedef fused real:
    float
    double


cdef inline object _np_dtype(real *tag):
    return np.float32 if real is float else np.float64


# The estimators, in the order of the branches of _solve_one.
cdef enum:
    EST_MSD_LS
    EST_CIS
    EST_MSD_WLS

_EST_CODE = {"msd_ls": EST_MSD_LS, "cis": EST_CIS, "msd_wls": EST_MSD_WLS}
_LIMIT = {"msd_ls": 0, "cis": AOA_MAX_ITERATIONS, "msd_wls": AOA_MAX_PASSES}
_STRUCT_SIZE = {
    ("msd_ls", 4): 3 * sizeof(float), ("msd_ls", 8): 3 * sizeof(double),
    ("cis", 4): sizeof(aoa_cis_result_f32),
    ("cis", 8): sizeof(aoa_cis_result_f64),
    ("msd_wls", 4): sizeof(aoa_msd_wls_result_f32),
    ("msd_wls", 8): sizeof(aoa_msd_wls_result_f64),
}
_RECORD = {}


def record_dtype(name, dtype):
    """The structured dtype of one case's result: the C result struct
    (``aoa_cis_result_f32``, ...; MSD-LS: the position alone), field by
    field from the estimator table (a covariance as its 6-value upper
    triangle, as C stores it).  Checked against ``sizeof`` of the struct."""
    key = (name, np.dtype(dtype).itemsize)
    rec = _RECORD.get(key)
    if rec is None:
        dt = np.dtype(dtype)
        rec = np.dtype([(f.name, dt, (f.golden_width,) if f.shape else ())
                        for f in ESTIMATORS[name].fields])
        if rec.itemsize != _STRUCT_SIZE[key]:  # pragma: no cover
            raise RuntimeError(f"pyaoa._core: the {name} record is "
                               f"{rec.itemsize} bytes, the C struct "
                               f"{_STRUCT_SIZE[key]}")
        _RECORD[key] = rec
    return rec


cdef unsigned _clamp_count(count, unsigned limit, str what) except? 0:
    """Python int -> unsigned for the core.  Counts above the core's limit
    become limit + 1 so that the core reports AOA_ERR_ITERATIONS per case
    (never a wrapped-around unsigned)."""
    it = int(count)
    if it < 0:
        raise ValueError(f"{what} must be >= 0, got {it}")
    if it > limit:
        return limit + 1u
    return <unsigned>it


# Ctrl-C: the batch runs in stretches of about _WORK cost units, each with
# the GIL released; between stretches the GIL is taken back and pending
# signals are checked (PyErr_CheckSignals raises KeyboardInterrupt).  A case
# costs about (M + 4) x (count + 10) units: one unit is a CIS iteration or
# an MSD-WLS pass over one UAV (~20-30 ns on a desktop core), building the
# planes costs ~10 (the sincos).  Measured (one loaded 2-core machine): a
# stretch takes 0.5-2 ms for every estimator, M and count, except that it is
# never less than one case (CIS K = 1000 at M = 256: ~4.5 ms a case); the
# GIL round trip per stretch (~1 us) does not show in the timings.
cdef enum:
    _WORK = 65536


cdef Py_ssize_t _stretch(Py_ssize_t m, unsigned count):
    cdef Py_ssize_t cost = (m + 4) * (<Py_ssize_t>count + 10)
    return max(<Py_ssize_t>1, _WORK // cost)


cdef aoa_status _solve_one(int est, const real *pos, const real *az,
                           const real *el, size_t m, unsigned count,
                           const real *extra, void *work,
                           char *out) noexcept nogil:
    """One case of one estimator, its result written to ``out``."""
    if real is float:
        if est == EST_MSD_LS:
            return aoa_msd_ls_f32(<const vec3_f32 *>pos, az, el, m,
                                  <float *>out)
        if est == EST_CIS:
            return aoa_cis_f32(<const vec3_f32 *>pos, az, el, m, count,
                               extra, <aoa_state_f32 *>work,
                               <aoa_cis_result_f32 *>out)
        return aoa_msd_wls_f32(<const vec3_f32 *>pos, az, el, m, count,
                               extra, <aoa_state_f32 *>work,
                               <aoa_msd_wls_result_f32 *>out)
    else:
        if est == EST_MSD_LS:
            return aoa_msd_ls_f64(<const vec3_f64 *>pos, az, el, m,
                                  <double *>out)
        if est == EST_CIS:
            return aoa_cis_f64(<const vec3_f64 *>pos, az, el, m, count,
                               extra, <aoa_state_f64 *>work,
                               <aoa_cis_result_f64 *>out)
        return aoa_msd_wls_f64(<const vec3_f64 *>pos, az, el, m, count,
                               extra, <aoa_state_f64 *>work,
                               <aoa_msd_wls_result_f64 *>out)


def solve(str name, const real[:, :, ::1] pos, const real[:, ::1] az,
          const real[:, ::1] el, count=0, const real[:, ::1] extra=None):
    """Estimator ``name`` (a key of :data:`pyaoa._estimators.ESTIMATORS`)
    over N cases.  ``count`` is K or P (ignored by MSD-LS); ``extra`` the
    estimator's optional ``(N, width)`` input (CIS ``init``, MSD-WLS
    ``sigma``) or None.  Returns ``(records, status)``: a structured array
    of shape (N,) with the estimator's fields (:func:`record_dtype`) and
    the int32 statuses."""
    cdef int est = _EST_CODE[name]
    cdef Py_ssize_t n = pos.shape[0], m = pos.shape[1], i, start, stop
    if az.shape[0] != n or el.shape[0] != n or az.shape[1] != m \
            or el.shape[1] != m:
        raise ValueError(
            f"shape mismatch: positions ({n}, {m}, 3), azimuth "
            f"({az.shape[0]}, {az.shape[1]}), elevation ({el.shape[0]}, "
            f"{el.shape[1]})")
    e = ESTIMATORS[name]
    cdef bint has_extra = extra is not None
    if has_extra and (e.extra is None or extra.shape[0] != n
                      or extra.shape[1] != e.extra.width):
        raise ValueError(f"{name}: extra input must have shape "
                         f"(N, {e.extra.width if e.extra else 0}) or be None")
    cdef unsigned k = 0
    if e.count is not None:
        k = _clamp_count(count, _LIMIT[name], e.count.name)
    rec_dt = record_dtype(name, _np_dtype(<real *>NULL))
    rec_a = np.empty((n,), dtype=rec_dt)
    st_a = np.empty((n,), dtype=np.int32)
    if n == 0:
        return rec_a, st_a
    cdef int[::1] st = st_a
    cdef char *rec = <char *>cnp.PyArray_DATA(rec_a)
    cdef Py_ssize_t size = rec_dt.itemsize
    cdef Py_ssize_t step = _stretch(m, k)
    cdef const real *ext = NULL
    # CIS and MSD-WLS need a work state (MSD-LS does not).  PyMem_Raw:
    # GIL-free, and seen by tracemalloc (the Ctrl-C test checks that an
    # interrupted batch frees it).
    cdef void *work = NULL
    if est != EST_MSD_LS:
        work = PyMem_RawMalloc(sizeof(aoa_state_f32) if real is float
                               else sizeof(aoa_state_f64))
        if work == NULL:
            raise MemoryError()
    try:
        start = 0
        while start < n:
            stop = min(n, start + step)
            with nogil:
                for i in range(start, stop):
                    if has_extra:
                        ext = &extra[i, 0]
                    st[i] = <int>_solve_one(est, &pos[i, 0, 0], &az[i, 0],
                                            &el[i, 0], <size_t>m, k, ext,
                                            work, rec + i * size)
            start = stop
            PyErr_CheckSignals()  # raises KeyboardInterrupt; work is freed
    finally:
        PyMem_RawFree(work)  # NULL: a no-op
    return rec_a, st_a


# ---------------------------------------------------------------- sincos

def sincos(x):
    """sin and cos of every element of ``x`` by the core's portable
    ``aoa_sincos_f32`` (float32 input) or ``aoa_sincos_f64`` (float64, ints).

    Returns ``(sin, cos)``, arrays of the shape and dtype of ``x`` (NumPy
    scalars for a scalar input).
    """
    a = np.asarray(x)
    if a.dtype.kind in "biu":
        a = a.astype(np.float64)
    elif a.dtype != np.float32 and a.dtype != np.float64:
        raise TypeError(f"sincos: unsupported dtype {a.dtype}; use float32 or float64")
    shape = a.shape
    s_a, c_a = _sincos_flat(np.ascontiguousarray(a).reshape(-1))
    s_a = s_a.reshape(shape)
    c_a = c_a.reshape(shape)
    return (s_a[()], c_a[()]) if shape == () else (s_a, c_a)


def _sincos_flat(const real[::1] xv):
    cdef Py_ssize_t n = xv.shape[0], i, start = 0, stop
    dt = _np_dtype(<real *>NULL)
    s_a = np.empty((n,), dtype=dt)
    c_a = np.empty((n,), dtype=dt)
    cdef real[::1] s = s_a, c = c_a
    while start < n:  # in stretches, for Ctrl-C (see _WORK)
        stop = min(n, start + _WORK)
        with nogil:
            for i in range(start, stop):
                if real is float:
                    aoa_sincos_f32(xv[i], &s[i], &c[i])
                else:
                    aoa_sincos_f64(xv[i], &s[i], &c[i])
        start = stop
        PyErr_CheckSignals()
    return s_a, c_a


# ------------------------------------------- per-UAV noise, FDE (issue 15)

ctypedef float vec2_f32[2]
ctypedef double vec2_f64[2]

#: Most UAVs FDE may exclude (``AOA_FDE_MAX_EXCLUSIONS``)
FDE_MAX_EXCLUSIONS = <int>AOA_FDE_MAX_EXCLUSIONS


def fde_record_dtype(dtype):
    """The structured dtype of ``aoa_fde_result_f32`` / ``_f64`` (C layout,
    ``align=True``), checked against ``sizeof``."""
    dt = np.dtype(dtype)
    rec = np.dtype([("position", dt, (3,)), ("covariance", dt, (6,)),
                    ("statistic", dt), ("threshold", dt),
                    ("n_excluded", np.uint32),
                    ("excluded", np.uint8, (AOA_MAX_UAVS,))], align=True)
    size = (sizeof(aoa_fde_result_f32) if dt.itemsize == 4
            else sizeof(aoa_fde_result_f64))
    if rec.itemsize != size:  # pragma: no cover
        raise RuntimeError(f"pyaoa._core: the FDE record is {rec.itemsize} "
                           f"bytes, the C struct {size}")
    return rec


cdef aoa_status _solve_uav_one(bint fde, const real *pos, const real *az,
                               const real *el, size_t m, unsigned count,
                               const real *sig, const real *psig,
                               unsigned max_excl, double pfa, void *work,
                               char *out) noexcept nogil:
    if real is float:
        if fde:
            return aoa_fde_f32(<const vec3_f32 *>pos, az, el, m, count,
                               <const vec2_f32 *>sig, psig, max_excl,
                               <float>pfa, <aoa_state_f32 *>work,
                               <aoa_fde_result_f32 *>out)
        return aoa_msd_wls_uav_f32(<const vec3_f32 *>pos, az, el, m, count,
                                   <const vec2_f32 *>sig, psig,
                                   <aoa_state_f32 *>work,
                                   <aoa_msd_wls_result_f32 *>out)
    else:
        if fde:
            return aoa_fde_f64(<const vec3_f64 *>pos, az, el, m, count,
                               <const vec2_f64 *>sig, psig, max_excl, pfa,
                               <aoa_state_f64 *>work,
                               <aoa_fde_result_f64 *>out)
        return aoa_msd_wls_uav_f64(<const vec3_f64 *>pos, az, el, m, count,
                                   <const vec2_f64 *>sig, psig,
                                   <aoa_state_f64 *>work,
                                   <aoa_msd_wls_result_f64 *>out)


def solve_uav(str kind, const real[:, :, ::1] pos, const real[:, ::1] az,
              const real[:, ::1] el, count, const real[:, :, ::1] sigma,
              const real[:, ::1] pos_sigma=None, max_exclusions=0,
              double pfa=1e-3):
    """``kind`` "msd_wls" (``aoa_msd_wls_uav_*``) or "fde" (``aoa_fde_*``)
    over N cases with per-UAV ``sigma (N, M, 2)`` (None: unknown; MSD-WLS
    only) and optional ``pos_sigma (N, M)``.  Returns ``(records,
    status)`` as :func:`solve` (FDE records: :func:`fde_record_dtype`)."""
    cdef bint fde = kind == "fde"
    if not fde and kind != "msd_wls":
        raise ValueError(f"solve_uav: unknown kind {kind!r}")
    cdef Py_ssize_t n = pos.shape[0], m = pos.shape[1], i, start, stop
    if (az.shape[0] != n or el.shape[0] != n or az.shape[1] != m
            or el.shape[1] != m):
        raise ValueError("solve_uav: shape mismatch")
    if sigma is not None and (sigma.shape[0] != n or sigma.shape[1] != m
                              or sigma.shape[2] != 2):
        raise ValueError("solve_uav: sigma must have shape (N, M, 2)")
    if pos_sigma is not None and (pos_sigma.shape[0] != n
                                  or pos_sigma.shape[1] != m):
        raise ValueError("solve_uav: pos_sigma must have shape (N, M)")
    cdef unsigned k = _clamp_count(count, AOA_MAX_PASSES, "passes")
    cdef unsigned ex = _clamp_count(max_exclusions, AOA_FDE_MAX_EXCLUSIONS,
                                    "max_exclusions")
    dt = _np_dtype(<real *>NULL)
    rec_dt = fde_record_dtype(dt) if fde else record_dtype("msd_wls", dt)
    rec_a = np.empty((n,), dtype=rec_dt)
    st_a = np.empty((n,), dtype=np.int32)
    if n == 0:
        return rec_a, st_a
    cdef int[::1] st = st_a
    cdef char *rec = <char *>cnp.PyArray_DATA(rec_a)
    cdef Py_ssize_t size = rec_dt.itemsize
    # FDE costs up to (1 + E) fits and E scans: count it as (E + 1) (P + 1)
    cdef Py_ssize_t step = _stretch(m, (k + 1u) * (ex + 1u) if fde else k)
    cdef bint has_sig = sigma is not None, has_ps = pos_sigma is not None
    cdef const real *sg = NULL
    cdef const real *ps = NULL
    cdef void *work = PyMem_RawMalloc(sizeof(aoa_state_f32) if real is float
                                      else sizeof(aoa_state_f64))
    if work == NULL:
        raise MemoryError()
    try:
        start = 0
        while start < n:
            stop = min(n, start + step)
            with nogil:
                for i in range(start, stop):
                    if has_sig:
                        sg = &sigma[i, 0, 0]
                    if has_ps:
                        ps = &pos_sigma[i, 0]
                    st[i] = <int>_solve_uav_one(fde, &pos[i, 0, 0], &az[i, 0],
                                                &el[i, 0], <size_t>m, k, sg,
                                                ps, ex, pfa, work,
                                                rec + i * size)
            start = stop
            PyErr_CheckSignals()
    finally:
        PyMem_RawFree(work)
    return rec_a, st_a
