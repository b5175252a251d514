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
from cpython.object cimport PyObject, PyObject_GenericSetAttr, PyTypeObject
from cpython.mem cimport PyMem_RawFree, PyMem_RawMalloc
from libc.string cimport memcpy, memset

import threading as _threading

import numpy as np
cimport numpy as cnp

from . import _args, _result, _status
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
    """Name of a status code, as the C core spells it (``aoa_status_name``).

    Parameters
    ----------
    code : int
        A status code (a :class:`pyaoa.Status` member or a plain int).

    Returns
    -------
    str
        ``'AOA_OK'``, ``'AOA_ERR_NULL'``, ...; ``'AOA_ERR_UNKNOWN'`` for
        any other integer, however large.

    Examples
    --------
    >>> import pyaoa
    >>> pyaoa.status_name(-6)
    'AOA_ERR_ILL_CONDITIONED'
    >>> pyaoa.status_name(pyaoa.Status.OK), pyaoa.status_name(2**70)
    ('AOA_OK', 'AOA_ERR_UNKNOWN')
    """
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
    EST_MSD_LS_DIR   # the twins that take direction vectors
    EST_CIS_DIR
    EST_MSD_WLS_DIR
    EST_MSD_WLS_UAV  # per-UAV sigmas (solve_uav): the _Job's sig, psig
    EST_FDE

_EST_CODE = {"msd_ls": EST_MSD_LS, "cis": EST_CIS, "msd_wls": EST_MSD_WLS,
             "msd_ls_dir": EST_MSD_LS_DIR, "cis_dir": EST_CIS_DIR,
             "msd_wls_dir": EST_MSD_WLS_DIR}
_LIMIT = {"msd_ls": 0, "cis": AOA_MAX_ITERATIONS, "msd_wls": AOA_MAX_PASSES}
_LIMIT.update({k + "_dir": v for k, v in _LIMIT.items()})
_STRUCT_SIZE = {
    ("msd_ls", 4): 3 * sizeof(float), ("msd_ls", 8): 3 * sizeof(double),
    ("cis", 4): sizeof(aoa_cis_result_f32),
    ("cis", 8): sizeof(aoa_cis_result_f64),
    ("msd_wls", 4): sizeof(aoa_msd_wls_result_f32),
    ("msd_wls", 8): sizeof(aoa_msd_wls_result_f64),
}
_STRUCT_SIZE.update({(k + "_dir", w): v for (k, w), v in _STRUCT_SIZE.items()})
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
#
# workers > 1: the batch is cut into contiguous chunks, one per thread; the
# calling thread runs the first chunk as above (so Ctrl-C is seen as fast),
# worker threads (threading.Thread, no OpenMP) run the others with the GIL
# released throughout and stop at their next stretch once the caller is
# interrupted.  Every case is the same C call on the same inputs whichever
# thread runs it, so the bits do not depend on workers.  A thread costs
# ~50-100 us to start and join: a batch gets one thread per _THREAD_WORK
# units (~2-8 ms of work) at most, so small batches stay on one thread.
cdef enum:
    _WORK = 65536
    _THREAD_WORK = 4 * 65536
    _SMALL_WORK = 1024


cdef Py_ssize_t _case_cost(Py_ssize_t m, unsigned count) noexcept nogil:
    return (m + 4) * (<Py_ssize_t>count + 10)


cdef Py_ssize_t _stretch(Py_ssize_t m, unsigned count) noexcept nogil:
    return max(<Py_ssize_t>1, _WORK // _case_cost(m, count))


cdef Py_ssize_t _threads(Py_ssize_t n, Py_ssize_t m, unsigned count,
                         Py_ssize_t workers) noexcept nogil:
    cdef Py_ssize_t by_work = n * _case_cost(m, count) // _THREAD_WORK
    return max(<Py_ssize_t>1, min(workers, min(n, by_work)))


def plan_threads(str name, Py_ssize_t n, Py_ssize_t m, count, workers):
    """How many threads :func:`solve` uses for ``n`` cases of ``m`` UAVs of
    estimator ``name`` with ``count`` (K or P) and ``workers`` (>= 1)."""
    e = ESTIMATORS[name]
    cdef unsigned k = 0
    if e.count is not None:
        k = _clamp_count(count, _LIMIT[name], e.count.name)
    return _threads(n, m, k, workers)


cdef aoa_status _solve_one(int est, const real *pos, const real *az,
                           const real *el, size_t m, unsigned count,
                           const real *extra, void *work,
                           char *out) noexcept nogil:
    """One case of one estimator, its result written to ``out``."""
    if est >= EST_MSD_LS_DIR:  # the per-UAV forms go to _solve_uav_one
        return _solve_one_dir(est, pos, az, m, count, extra, work, out)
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


cdef aoa_status _solve_one_dir(int est, const real *pos, const real *dirs,
                               size_t m, unsigned count, const real *extra,
                               void *work, char *out) noexcept nogil:
    """One case of a direction twin (dirs: m vectors of 3)."""
    if real is float:
        if est == EST_MSD_LS_DIR:
            return aoa_msd_ls_dir_f32(<const vec3_f32 *>pos,
                                      <const vec3_f32 *>dirs, m, <float *>out)
        if est == EST_CIS_DIR:
            return aoa_cis_dir_f32(<const vec3_f32 *>pos,
                                   <const vec3_f32 *>dirs, m, count, extra,
                                   <aoa_state_f32 *>work,
                                   <aoa_cis_result_f32 *>out)
        return aoa_msd_wls_dir_f32(<const vec3_f32 *>pos,
                                   <const vec3_f32 *>dirs, m, count, extra,
                                   <aoa_state_f32 *>work,
                                   <aoa_msd_wls_result_f32 *>out)
    else:
        if est == EST_MSD_LS_DIR:
            return aoa_msd_ls_dir_f64(<const vec3_f64 *>pos,
                                      <const vec3_f64 *>dirs, m,
                                      <double *>out)
        if est == EST_CIS_DIR:
            return aoa_cis_dir_f64(<const vec3_f64 *>pos,
                                   <const vec3_f64 *>dirs, m, count, extra,
                                   <aoa_state_f64 *>work,
                                   <aoa_cis_result_f64 *>out)
        return aoa_msd_wls_dir_f64(<const vec3_f64 *>pos,
                                   <const vec3_f64 *>dirs, m, count, extra,
                                   <aoa_state_f64 *>work,
                                   <aoa_msd_wls_result_f64 *>out)


# Per estimator, what the batch call needs, as C values: one dict lookup
# per call instead of one per table attribute.
cdef class _Spec:
    cdef int est
    cdef unsigned limit
    cdef Py_ssize_t size[2]   # record bytes: float32, float64
    cdef Py_ssize_t width     # extra values per case, 0: no extra input
    cdef Py_ssize_t bw        # bearing values per UAV: 1 (az, el), 3 (dir)
    cdef object count_name    # None: no count option
    cdef tuple layout         # per field (shape, values, is a triangle)
    cdef object cls           # the result class
    cdef tuple names          # its fields, in order
    cdef bint plain           # a dataclass without __post_init__


cdef _Spec _make_spec(str name):
    e = ESTIMATORS[name]
    cdef _Spec sp = _Spec.__new__(_Spec)
    sp.est = _EST_CODE[name]
    sp.limit = _LIMIT[name]
    sp.size[0] = record_dtype(name, np.float32).itemsize  # checks sizeof
    sp.size[1] = record_dtype(name, np.float64).itemsize
    sp.width = e.extra.width if e.extra is not None else 0
    sp.bw = 3 if e.input == "directions" else 1
    sp.count_name = None if e.count is None else e.count.name
    sp.layout = tuple((f.shape, f.golden_width, f.shape == (3, 3))
                      for f in e.fields)
    sp.cls = getattr(_result, e.result_class)
    sp.names = tuple(sp.cls.__dataclass_fields__)
    sp.plain = not hasattr(sp.cls, "__post_init__")
    return sp


cdef dict _SPECS = {name: _make_spec(name) for name in ESTIMATORS}


# One batch as plain C data, shared by the threads that run its chunks.
cdef struct _Job:
    int est
    bint f64
    const char *pos       # (N, M, 3) reals
    const char *az        # (N, M); a direction twin: (N, M, 3)
    const char *el        # (N, M); a direction twin: the same as az
    const char *extra     # (N, width) or NULL
    Py_ssize_t m, width, size   # UAVs, extra values, record bytes per case
    Py_ssize_t bw         # bearing values per UAV (_Spec.bw)
    Py_ssize_t step       # cases per stretch
    unsigned k
    unsigned ck           # the count _case_cost sees (FDE: (E + 1) (P + 1))
    const char *sig       # per-UAV forms: (N, M, 2) or NULL
    const char *psig      # per-UAV forms: (N, M) or NULL
    unsigned ex           # FDE: max_exclusions
    double pfa            # FDE: false-alarm probability
    char *rec             # N records of `size` bytes
    int *st               # N statuses
    volatile int stop     # set by the calling thread when interrupted


# The lane-parallel batch path (pyaoa/simd/aoa_simd.h, issue 27): MSD-LS, CIS
# and MSD-WLS cases a..b-1 in one call, several per vector where the CPU
# can, the same bits, statuses and NaNs as one _solve_one per case.  The
# path is one per process (simd_path sets it for every thread).
cdef extern from "aoa_simd.h" nogil:
    int aoa_simd_init()
    int aoa_simd_set(int path)
    int aoa_simd_path()
    int aoa_simd_best()
    const char *aoa_simd_name(int path)
    unsigned long long aoa_simd_solved()
    void aoa_simd_msd_ls_f64(const double *pos, const double *az,
                             const double *el, const double *dir, size_t m,
                             size_t n, double *out, int *st)
    void aoa_simd_msd_ls_f32(const float *pos, const float *az,
                             const float *el, const float *dir, size_t m,
                             size_t n, float *out, int *st)
    void aoa_simd_cis_f64(const double *pos, const double *az,
                          const double *el, const double *dir, size_t m,
                          unsigned iterations, const double *init, size_t n,
                          aoa_state_f64 *work, double *out, int *st)
    void aoa_simd_cis_f32(const float *pos, const float *az,
                          const float *el, const float *dir, size_t m,
                          unsigned iterations, const float *init, size_t n,
                          aoa_state_f32 *work, float *out, int *st)
    void aoa_simd_msd_wls_f64(const double *pos, const double *az,
                              const double *el, const double *dir, size_t m,
                              unsigned passes, const double *sigma, size_t n,
                              aoa_state_f64 *work, double *out, int *st)
    void aoa_simd_msd_wls_f32(const float *pos, const float *az,
                              const float *el, const float *dir, size_t m,
                              unsigned passes, const float *sigma, size_t n,
                              aoa_state_f32 *work, float *out, int *st)

aoa_simd_init()  # AOA3D_SIMD, read once at import


def simd_path(path=None):
    """The batch path of MSD-LS, CIS and MSD-WLS: which SIMD kernels run.

    Every path gives the same bits (each lane repeats the scalar core's
    operations in its order; a lane that fails a check is solved by the
    scalar core); the choice holds for the whole process.  The
    environment variable ``AOA3D_SIMD=0`` (or ``scalar``, ``off``) starts
    the process on the scalar path.

    Parameters
    ----------
    path : {None, "auto", "avx2", "neon", "scalar"}, optional
        None (default): only report.  Otherwise set the path first:
        ``"auto"`` the best the CPU has, or a name (a path the CPU lacks
        gives ``"scalar"``).

    Returns
    -------
    str
        The active path: ``"avx2"``, ``"neon"`` or ``"scalar"``.

    Raises
    ------
    ValueError
        For a name not listed above.

    Examples
    --------
    >>> import pyaoa
    >>> pyaoa.simd_path() in ("avx2", "neon", "scalar")
    True
    >>> pyaoa.simd_path("scalar")
    'scalar'
    >>> _ = pyaoa.simd_path("auto")
    """
    cdef int code
    if path is not None:
        names = {"scalar": 0, "avx2": 1, "neon": 2, "auto": aoa_simd_best()}
        if path not in names:
            raise ValueError(f"simd path must be one of {sorted(names)}, "
                             f"got {path!r}")
        aoa_simd_set(names[path])
    code = aoa_simd_path()
    return aoa_simd_name(code).decode("ascii")


def _simd_solved():
    """Cases the SIMD kernels solved since the import (for the tests)."""
    return aoa_simd_solved()


cdef bint _batch_simd(real *tag, _Job *j, Py_ssize_t a, Py_ssize_t b,
                     void *work) noexcept nogil:
    """Cases a..b-1 of an MSD-LS, CIS or MSD-WLS job through the batch path
    (False: another estimator, or the scalar path is active)."""
    cdef Py_ssize_t mb = j.m * j.bw, width
    cdef const real *dirs = NULL
    cdef const real *ext = NULL
    cdef const real *pos = <const real *>j.pos + a * j.m * 3
    cdef const real *az = <const real *>j.az + a * mb
    cdef const real *el = <const real *>j.el + a * mb
    cdef size_t n = <size_t>(b - a), m = <size_t>j.m
    cdef int kind  # 0 MSD-LS, 1 CIS, 2 MSD-WLS
    if j.est == EST_MSD_LS or j.est == EST_MSD_LS_DIR:
        kind, width = 0, 3
    elif j.est == EST_CIS or j.est == EST_CIS_DIR:
        kind, width = 1, 6
    elif j.est == EST_MSD_WLS or j.est == EST_MSD_WLS_DIR:
        kind, width = 2, 10
    else:
        return False
    if aoa_simd_path() == 0 or j.size != width * <Py_ssize_t>sizeof(real):
        return False  # the scalar core, case by case
    if j.est >= EST_MSD_LS_DIR:
        dirs = az
    if j.extra != NULL:  # CIS: init (N, 3); MSD-WLS: sigma (N, 2)
        ext = <const real *>j.extra + a * j.width
    if real is float:
        if kind == 0:
            aoa_simd_msd_ls_f32(pos, az, el, dirs, m, n,
                                <float *>(j.rec + a * j.size), j.st + a)
        elif kind == 1:
            aoa_simd_cis_f32(pos, az, el, dirs, m, j.k, ext, n,
                             <aoa_state_f32 *>work,
                             <float *>(j.rec + a * j.size), j.st + a)
        else:
            aoa_simd_msd_wls_f32(pos, az, el, dirs, m, j.k, ext, n,
                                 <aoa_state_f32 *>work,
                                 <float *>(j.rec + a * j.size), j.st + a)
    else:
        if kind == 0:
            aoa_simd_msd_ls_f64(pos, az, el, dirs, m, n,
                                <double *>(j.rec + a * j.size), j.st + a)
        elif kind == 1:
            aoa_simd_cis_f64(pos, az, el, dirs, m, j.k, ext, n,
                             <aoa_state_f64 *>work,
                             <double *>(j.rec + a * j.size), j.st + a)
        else:
            aoa_simd_msd_wls_f64(pos, az, el, dirs, m, j.k, ext, n,
                                 <aoa_state_f64 *>work,
                                 <double *>(j.rec + a * j.size), j.st + a)
    return True


cdef void _run_t(real *tag, _Job *j, Py_ssize_t a, Py_ssize_t b,
                 void *work) noexcept nogil:
    cdef const real *pos = <const real *>j.pos
    cdef const real *az = <const real *>j.az
    cdef const real *el = <const real *>j.el
    cdef const real *ext = <const real *>j.extra
    cdef const real *e = NULL
    cdef Py_ssize_t i, m = j.m, mb = j.m * j.bw
    if j.est >= EST_MSD_WLS_UAV:
        _run_uav_t(tag, j, a, b, work)
        return
    if _batch_simd(tag, j, a, b, work):
        return
    for i in range(a, b):
        if ext != NULL:
            e = ext + i * j.width
        j.st[i] = <int>_solve_one(j.est, pos + i * m * 3, az + i * mb,
                                  el + i * mb, <size_t>m, j.k, e, work,
                                  j.rec + i * j.size)


cdef void _run_uav_t(real *tag, _Job *j, Py_ssize_t a, Py_ssize_t b,
                     void *work) noexcept nogil:
    """_run_t of the per-UAV forms (MSD-WLS per UAV, FDE)."""
    cdef const real *sig = <const real *>j.sig
    cdef const real *psig = <const real *>j.psig
    cdef const real *sg = NULL
    cdef const real *ps = NULL
    cdef Py_ssize_t i, m = j.m, mb = j.m * j.bw
    for i in range(a, b):
        if sig != NULL:
            sg = sig + i * m * 2
        if psig != NULL:
            ps = psig + i * m
        j.st[i] = <int>_solve_uav_one(
            j.est == EST_FDE, j.bw == 3, <const real *>j.pos + i * m * 3,
            <const real *>j.az + i * mb, <const real *>j.el + i * mb,
            <size_t>m, j.k, sg, ps, j.ex, j.pfa, work, j.rec + i * j.size)


cdef void _run(_Job *j, Py_ssize_t a, Py_ssize_t b, void *work) noexcept nogil:
    """Cases a..b-1 of the job, on the calling thread."""
    if j.f64:
        _run_t(<double *>NULL, j, a, b, work)
    else:
        _run_t(<float *>NULL, j, a, b, work)


cdef int _own_chunk(_Job *j, Py_ssize_t a, Py_ssize_t b,
                    void *work) except -1:
    """The calling thread's chunk, in stretches with signal checks.  A
    chunk of less than _SMALL_WORK (~10-30 us) keeps the GIL, as NumPy
    does for small arrays: releasing it would cost a third of a single
    MSD-LS case's overhead."""
    cdef Py_ssize_t s
    if (b - a) * _case_cost(j.m, j.ck) < _SMALL_WORK:
        _run(j, a, b, work)
        return 0
    while a < b:
        s = min(b, a + j.step)
        with nogil:
            _run(j, a, s, work)
        a = s
        PyErr_CheckSignals()  # raises KeyboardInterrupt
    return 0


# Work states (CIS and MSD-WLS need one per thread; MSD-LS none) come from
# PyMem_Raw: GIL-free, and seen by tracemalloc, which the Ctrl-C test uses
# to check that an interrupted batch frees them.
cdef void *_new_work(_Job *j) except? NULL:
    if j.est == EST_MSD_LS or j.est == EST_MSD_LS_DIR:
        return NULL
    cdef void *w = PyMem_RawMalloc(sizeof(aoa_state_f64) if j.f64
                                   else sizeof(aoa_state_f32))
    if w == NULL:
        raise MemoryError()
    return w


cdef int _run_job(_Job *j, Py_ssize_t n, Py_ssize_t workers) except -1:
    """All n cases of the job, on up to ``workers`` threads."""
    cdef Py_ssize_t nt = _threads(n, j.m, j.ck, workers)
    if nt > 1:
        return _Threads.create(j, nt).run(n)
    cdef void *work = _new_work(j)
    try:
        _own_chunk(j, 0, n, work)
    finally:
        PyMem_RawFree(work)  # NULL: a no-op
    return 0


def _join_all(threads):
    """Join every thread, even through a second Ctrl-C: the job, its work
    states and its output arrays must outlive them."""
    for th in threads:
        while th.is_alive():
            try:
                th.join()
            except KeyboardInterrupt:
                pass


cdef class _Threads:
    """The worker threads of one job (which lives on the caller's stack:
    :meth:`run` returns only once every thread has finished)."""

    cdef _Job *job
    cdef void **works
    cdef Py_ssize_t nt

    @staticmethod
    cdef _Threads create(_Job *j, Py_ssize_t nt):
        cdef _Threads t = _Threads.__new__(_Threads)
        t.job = j
        t.works = <void **>PyMem_RawMalloc(nt * sizeof(void *))
        if t.works == NULL:
            raise MemoryError()
        for i in range(nt):
            t.works[i] = NULL
        t.nt = nt
        for i in range(nt):
            t.works[i] = _new_work(j)
        return t

    def __dealloc__(self):
        if self.works != NULL:
            for i in range(self.nt):
                PyMem_RawFree(self.works[i])
            PyMem_RawFree(self.works)

    def _chunk(self, Py_ssize_t a, Py_ssize_t b, Py_ssize_t t):
        """A worker thread's chunk, the GIL released throughout."""
        cdef void *w = self.works[t]
        cdef _Job *j = self.job
        cdef Py_ssize_t s
        with nogil:
            while a < b and not j.stop:
                s = min(b, a + j.step)
                _run(j, a, s, w)
                a = s

    cdef int run(self, Py_ssize_t n) except -1:
        cdef Py_ssize_t t, nt = self.nt
        bounds = [n * t // nt for t in range(nt + 1)]
        threads = []
        try:
            for t in range(1, nt):
                th = _threading.Thread(target=self._chunk, daemon=True,
                                      args=(bounds[t], bounds[t + 1], t),
                                      name=f"pyaoa-worker-{t}")
                th.start()
                threads.append(th)
            _own_chunk(self.job, 0, bounds[1], self.works[0])
            for th in threads:
                th.join()  # interruptible (KeyboardInterrupt)
        except BaseException:
            self.job.stop = 1
            raise
        finally:
            _join_all(threads)
        return 0


cdef inline cnp.ndarray _arr(x):
    return <cnp.ndarray>x if cnp.PyArray_CheckExact(x) else None


cdef int _fast_kind(pos, az, el, Py_ssize_t bw) except -1:
    """NPY_FLOAT or NPY_DOUBLE when pos, az and el can be used as they are:
    exact ndarrays of one native float32/float64 dtype, C-contiguous and
    aligned, pos (..., M, 3) and az, el of shape pos.shape[:-1] (bw 1) or
    pos.shape (bw 3: directions); else 0."""
    cdef cnp.ndarray p = _arr(pos), a = _arr(az), e = _arr(el)
    if p is None or a is None or e is None:
        return 0
    cdef int typ = cnp.PyArray_TYPE(p), nd = cnp.PyArray_NDIM(p), i
    cdef int bnd = nd if bw == 3 else nd - 1  # the bearings' dimensions
    if ((typ != cnp.NPY_FLOAT and typ != cnp.NPY_DOUBLE)
            or cnp.PyArray_TYPE(a) != typ or cnp.PyArray_TYPE(e) != typ
            or nd < 2 or cnp.PyArray_DIMS(p)[nd - 1] != 3
            or cnp.PyArray_NDIM(a) != bnd or cnp.PyArray_NDIM(e) != bnd
            or not (cnp.PyArray_ISCARRAY_RO(p) and cnp.PyArray_ISCARRAY_RO(a)
                    and cnp.PyArray_ISCARRAY_RO(e))):
        return 0
    for i in range(bnd):
        if (cnp.PyArray_DIMS(a)[i] != cnp.PyArray_DIMS(p)[i]
                or cnp.PyArray_DIMS(e)[i] != cnp.PyArray_DIMS(p)[i]):
            return 0
    return typ


cdef int _checked_kind(pos, az, el, extra, Py_ssize_t width,
                       Py_ssize_t bw) except -1:
    """NPY_FLOAT or NPY_DOUBLE for arrays as :func:`solve` takes them
    (prepared by pyaoa._args; bw 3: az and el are (N, M, 3) directions);
    TypeError or ValueError otherwise."""
    arrays = (pos, az, el) if extra is None else (pos, az, el, extra)
    cdef int typ = 0
    for x in arrays:
        if cnp.PyArray_Check(x) and typ == 0:
            typ = cnp.PyArray_TYPE(<cnp.ndarray>x)
        if (not cnp.PyArray_Check(x) or cnp.PyArray_TYPE(<cnp.ndarray>x) != typ
                or (typ != cnp.NPY_FLOAT and typ != cnp.NPY_DOUBLE)):
            raise TypeError("the arrays must all be float32 or all float64 "
                            "ndarrays")
        # the core's contract: natural alignment (a misaligned pointer is
        # undefined behaviour); pyaoa._args copies misaligned arrays
        if not (cnp.PyArray_IS_C_CONTIGUOUS(<cnp.ndarray>x)
                and cnp.PyArray_ISALIGNED(<cnp.ndarray>x)
                and cnp.PyArray_ISNOTSWAPPED(<cnp.ndarray>x)):
            raise ValueError("the arrays must be C-contiguous, aligned, in "
                             "native byte order")
    sh = pos.shape
    bsh = sh if bw == 3 else sh[:2]  # the bearings' shape
    if len(sh) != 3 or sh[2] != 3 or az.shape != bsh or el.shape != bsh:
        raise ValueError(f"shape mismatch: positions {sh} (want (N, M, 3)), "
                         f"azimuth {az.shape}, elevation {el.shape} (want "
                         f"{bsh})")
    if extra is not None and extra.shape != (sh[0], width):
        raise ValueError(f"extra input must have shape ({sh[0]}, {width}), "
                         f"got {extra.shape}")
    return typ


cdef int _fill_job(_Job *j, _Spec sp, int typ, cnp.ndarray pos, az, el,
                   extra, count, char *rec, int *st) except -1:
    """The job of estimator ``sp`` over checked arrays."""
    j.est = sp.est
    j.f64 = typ == cnp.NPY_DOUBLE
    j.m = cnp.PyArray_DIMS(pos)[cnp.PyArray_NDIM(pos) - 2]
    j.k = 0
    if sp.count_name is not None:
        j.k = _clamp_count(count, sp.limit, sp.count_name)
    j.pos = <const char *>cnp.PyArray_DATA(pos)
    j.az = <const char *>cnp.PyArray_DATA(<cnp.ndarray>az)
    j.el = <const char *>cnp.PyArray_DATA(<cnp.ndarray>el)
    j.extra = NULL
    j.width = sp.width
    j.bw = sp.bw
    if extra is not None:
        j.extra = <const char *>cnp.PyArray_DATA(<cnp.ndarray>extra)
    j.size = sp.size[j.f64]
    j.ck = j.k
    j.step = _stretch(j.m, j.k)
    j.sig = NULL
    j.psig = NULL
    j.ex = 0
    j.pfa = 0.0
    j.rec = rec
    j.st = st
    j.stop = 0
    return 0


cdef _Spec _spec(str name, extra):
    cdef _Spec sp = _SPECS[name]
    if extra is not None and sp.width == 0:
        raise ValueError(f"{name}: takes no extra input")
    return sp


def solve(str name, pos, az, el, count=0, extra=None, Py_ssize_t workers=1):
    """Estimator ``name`` (a key of :data:`pyaoa._estimators.ESTIMATORS`)
    over N cases: ``pos (N, M, 3)``, ``az``, ``el (N, M)``, C-contiguous,
    aligned ndarrays of one dtype, float32 or float64.  ``count`` is K or P
    (ignored by MSD-LS); ``extra`` the estimator's optional ``(N, width)``
    input (CIS ``init``, MSD-WLS ``sigma``) or None; ``workers`` the most
    threads to use (>= 1).  Returns ``(records, status)``: a structured
    array of shape (N,) with the estimator's fields (:func:`record_dtype`)
    and the int32 statuses.  A direction twin (``msd_ls_dir``, ...) takes
    the ``(N, M, 3)`` direction vectors as both ``az`` and ``el``."""
    cdef _Spec sp = _spec(name, extra)
    cdef int typ = _checked_kind(pos, az, el, extra, sp.width, sp.bw)
    cdef Py_ssize_t n = pos.shape[0]
    rec_a = np.empty((n,), dtype=record_dtype(
        name, np.float64 if typ == cnp.NPY_DOUBLE else np.float32))
    st_a = np.empty((n,), dtype=np.int32)
    cdef _Job job
    _fill_job(&job, sp, typ, pos, az, el, extra, count,
              <char *>cnp.PyArray_DATA(rec_a), <int *>cnp.PyArray_DATA(st_a))
    _run_job(&job, n, workers)
    return rec_a, st_a


cdef Py_ssize_t[9] _SYM = [0, 1, 2, 1, 3, 4, 2, 4, 5]


cdef void _split(const char *rec, Py_ssize_t n, Py_ssize_t size,
                 Py_ssize_t off, Py_ssize_t width, bint triangle,
                 size_t es, char *dst) noexcept nogil:
    """One field (``width`` values of ``es`` bytes from value ``off`` of
    each record) out of n records into its own C-contiguous array; a
    triangle (xx xy xz yy yz zz) becomes the symmetric 3x3."""
    cdef Py_ssize_t i, q
    cdef const char *src
    for i in range(n):
        src = rec + i * size + off * es
        if triangle:
            for q in range(9):
                memcpy(dst + (i * 9 + q) * es, src + _SYM[q] * es, es)
        else:
            memcpy(dst + i * width * es, src, width * es)


cdef cnp.ndarray _empty(int nb, cnp.npy_intp *batch, tuple tail, int typ):
    """An uninitialised C-contiguous array of shape batch + tail."""
    cdef cnp.npy_intp dims[cnp.NPY_MAXDIMS]
    cdef int nd = nb
    if nb + len(tail) > cnp.NPY_MAXDIMS:
        raise ValueError(f"too many dimensions: {nb} + {tail}")
    memcpy(dims, batch, nb * sizeof(cnp.npy_intp))
    for d in tail:
        dims[nd] = d
        nd += 1
    return <cnp.ndarray>cnp.PyArray_EMPTY(nd, dims, typ, 0)


cdef tuple _NO_ARGS = ()


cdef object _result_of(_Spec sp, list values):
    """The result class from its field values.  As its frozen dataclass
    __init__ sets them (object.__setattr__ of each field, in order) but
    without a Python-level call per field: ~0.5 us less per call."""
    if not sp.plain:
        return sp.cls(*values)
    cdef PyTypeObject *tp = <PyTypeObject *>sp.cls
    obj = tp.tp_new(sp.cls, <PyObject *>_NO_ARGS, NULL)
    cdef Py_ssize_t i
    for i in range(len(sp.names)):
        PyObject_GenericSetAttr(obj, sp.names[i], values[i])
    return obj


cdef bint _raises(on_error) except -1:
    """on_error "raise" -> True, "nan" -> False, else _args' ValueError."""
    if type(on_error) is str:
        if on_error == "raise":
            return True
        if on_error == "nan":
            return False
    _args.check_on_error(on_error)
    return False  # pragma: no cover (check_on_error raised)


def estimate(str name, pos, az, el, count=0, extra=None, workers=1,
             tuple batch=None, on_error="nan"):
    """The batch call of the public estimators: their result object.

    ``batch`` None (the fast path): ``pos (..., M, 3)``, ``az``, ``el``
    ``(..., M)`` are the caller's own arrays, used when they need no
    conversion (exact ndarrays of one native float dtype, C-contiguous and
    aligned, equal batch shapes, no ``extra``); returns None otherwise, and
    the caller prepares them (:mod:`pyaoa._args`).  ``batch`` a tuple:
    arrays as :func:`solve` takes them, the outputs shaped ``batch``.  A
    direction twin (``msd_ls_dir``, ...) takes the directions ``(..., M,
    3)`` as both ``az`` and ``el``, on both paths.

    ``on_error`` and ``workers`` as the public functions take them (checked
    here, by :mod:`pyaoa._args` where not the common value).  Returns the
    estimator's result class, each field shaped ``batch`` + the field's
    shape; with ``on_error="raise"`` raises the :class:`pyaoa.AOAError` of
    the first failed case instead.
    """
    cdef bint raises = _raises(on_error)
    cdef Py_ssize_t nw = 1
    if type(workers) is not int or workers != 1:
        nw = _args.check_workers(workers)
    cdef _Spec sp = _spec(name, extra)
    cdef int typ, nb
    cdef Py_ssize_t i, n, off = 0
    cdef cnp.npy_intp bdims[cnp.NPY_MAXDIMS]
    cdef cnp.npy_intp *bd = bdims
    if batch is None:
        typ = 0 if extra is not None else _fast_kind(pos, az, el, sp.bw)
        if typ == 0:
            return None
        nb = cnp.PyArray_NDIM(<cnp.ndarray>pos) - 2
        bd = cnp.PyArray_DIMS(<cnp.ndarray>pos)
    else:
        typ = _checked_kind(pos, az, el, extra, sp.width, sp.bw)
        nb = len(batch)
        if nb > cnp.NPY_MAXDIMS:
            raise ValueError(f"too many batch dimensions: {batch}")
        for i in range(nb):
            bdims[i] = batch[i]
    n = cnp.PyArray_MultiplyList(bd, nb)
    if n != cnp.PyArray_DIMS(<cnp.ndarray>pos)[0] and batch is not None:
        raise ValueError(f"batch {batch} does not hold {pos.shape[0]} cases")
    cdef cnp.ndarray st_a = _empty(nb, bd, (), cnp.NPY_INT32)
    layout = sp.layout
    cdef size_t es = 8 if typ == cnp.NPY_DOUBLE else 4
    cdef Py_ssize_t size = sp.size[typ == cnp.NPY_DOUBLE]
    cdef cnp.ndarray first = _empty(nb, bd, layout[0][0], typ)
    # MSD-LS: the record is the position, written in place; else records in
    # a scratch buffer, split into the fields below
    buf = first if len(layout) == 1 else np.empty((n * size,), np.uint8)
    cdef int *st = <int *>cnp.PyArray_DATA(st_a)
    cdef _Job job
    _fill_job(&job, sp, typ, pos, az, el, extra, count,
              <char *>cnp.PyArray_DATA(buf), st)
    _run_job(&job, n, nw)
    values = [first, st_a]
    cdef const char *rec = <const char *>cnp.PyArray_DATA(buf)
    cdef cnp.ndarray out
    if len(layout) > 1:
        for i in range(len(layout)):
            shape, w, triangle = layout[i]
            out = first if i == 0 else _empty(nb, bd, shape, typ)
            _split(rec, n, size, off, w, triangle, es,
                   <char *>cnp.PyArray_DATA(out))
            off += w
            if i:
                values.append(out)
    if raises:
        for i in range(n):
            if st[i] != 0:
                _status.raise_on_error(st_a)
    return _result_of(sp, values)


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


cdef aoa_status _solve_uav_one(bint fde, bint dirs, const real *pos,
                               const real *az, const real *el, size_t m,
                               unsigned count, const real *sig,
                               const real *psig, unsigned max_excl,
                               double pfa, void *work,
                               char *out) noexcept nogil:
    if dirs:  # az: the m direction vectors
        return _solve_uav_dir(fde, pos, az, m, count, sig, psig, max_excl,
                              pfa, work, out)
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


cdef aoa_status _solve_uav_dir(bint fde, const real *pos, const real *dirs,
                               size_t m, unsigned count, const real *sig,
                               const real *psig, unsigned max_excl,
                               double pfa, void *work,
                               char *out) noexcept nogil:
    """_solve_uav_one of the direction forms (aoa_*_dir_*)."""
    if real is float:
        if fde:
            return aoa_fde_dir_f32(<const vec3_f32 *>pos,
                                   <const vec3_f32 *>dirs, m, count,
                                   <const vec2_f32 *>sig, psig, max_excl,
                                   <float>pfa, <aoa_state_f32 *>work,
                                   <aoa_fde_result_f32 *>out)
        return aoa_msd_wls_uav_dir_f32(<const vec3_f32 *>pos,
                                       <const vec3_f32 *>dirs, m, count,
                                       <const vec2_f32 *>sig, psig,
                                       <aoa_state_f32 *>work,
                                       <aoa_msd_wls_result_f32 *>out)
    else:
        if fde:
            return aoa_fde_dir_f64(<const vec3_f64 *>pos,
                                   <const vec3_f64 *>dirs, m, count,
                                   <const vec2_f64 *>sig, psig, max_excl,
                                   pfa, <aoa_state_f64 *>work,
                                   <aoa_fde_result_f64 *>out)
        return aoa_msd_wls_uav_dir_f64(<const vec3_f64 *>pos,
                                       <const vec3_f64 *>dirs, m, count,
                                       <const vec2_f64 *>sig, psig,
                                       <aoa_state_f64 *>work,
                                       <aoa_msd_wls_result_f64 *>out)


def solve_uav(str kind, const real[:, :, ::1] pos, const real[:, ::1] az,
              const real[:, ::1] el, count, const real[:, :, ::1] sigma,
              const real[:, ::1] pos_sigma=None, max_exclusions=0,
              double pfa=1e-3, Py_ssize_t workers=1):
    """``kind`` "msd_wls" (``aoa_msd_wls_uav_*``) or "fde" (``aoa_fde_*``)
    over N cases with per-UAV ``sigma (N, M, 2)`` (None: unknown; MSD-WLS
    only) and optional ``pos_sigma (N, M)``, on :func:`solve`'s batch loop
    (``workers`` threads, Ctrl-C between stretches).  Returns ``(records,
    status)`` as :func:`solve` (FDE records: :func:`fde_record_dtype`).
    ``kind`` + "_dir" (``aoa_msd_wls_uav_dir_*``, ``aoa_fde_dir_*``) takes
    the ``(N, M, 3)`` direction vectors, viewed as ``(N, 3 M)``, as both
    ``az`` and ``el``."""
    cdef bint dirs = kind.endswith("_dir")
    base = kind[:-4] if dirs else kind
    cdef bint fde = base == "fde"
    if not fde and base != "msd_wls":
        raise ValueError(f"solve_uav: unknown kind {kind!r}")
    cdef Py_ssize_t n = pos.shape[0], m = pos.shape[1]
    cdef Py_ssize_t bw = 3 if dirs else 1
    _uav_shapes(n, m, bw, az.shape, el.shape,
                None if sigma is None else sigma.shape,
                None if pos_sigma is None else pos_sigma.shape)
    dt = _np_dtype(<real *>NULL)
    rec_dt = fde_record_dtype(dt) if fde else record_dtype("msd_wls", dt)
    rec_a = np.empty((n,), dtype=rec_dt)
    st_a = np.empty((n,), dtype=np.int32)
    if n == 0:
        return rec_a, st_a
    cdef _Job j
    j.est = EST_FDE if fde else EST_MSD_WLS_UAV
    j.f64 = real is double
    j.pos = <const char *>&pos[0, 0, 0]
    j.az = <const char *>&az[0, 0]
    j.el = <const char *>&el[0, 0]
    j.extra = NULL
    j.m, j.width, j.bw, j.size = m, 0, bw, rec_dt.itemsize
    j.k = _clamp_count(count, AOA_MAX_PASSES, "passes")
    j.ex = _clamp_count(max_exclusions, AOA_FDE_MAX_EXCLUSIONS,
                        "max_exclusions")
    # FDE costs up to (1 + E) fits and E scans: count it as (E + 1) (P + 1)
    j.ck = (j.k + 1u) * (j.ex + 1u) if fde else j.k
    j.step = _stretch(m, j.ck)
    j.sig = NULL if sigma is None else <const char *>&sigma[0, 0, 0]
    j.psig = NULL if pos_sigma is None else <const char *>&pos_sigma[0, 0]
    j.pfa = pfa
    j.rec = <char *>cnp.PyArray_DATA(rec_a)
    j.st = <int *>cnp.PyArray_DATA(st_a)
    j.stop = 0
    _run_job(&j, n, workers)
    return rec_a, st_a


def _uav_shapes(Py_ssize_t n, Py_ssize_t m, Py_ssize_t bw, az, el, sig,
                psig):
    """ValueError unless az, el are (N, M bw), sig (N, M, 2) or None, psig
    (N, M) or None."""
    if tuple(az)[:2] != (n, m * bw) or tuple(el)[:2] != (n, m * bw):
        raise ValueError("solve_uav: shape mismatch")
    if sig is not None and tuple(sig)[:3] != (n, m, 2):
        raise ValueError("solve_uav: sigma must have shape (N, M, 2)")
    if psig is not None and tuple(psig)[:2] != (n, m):
        raise ValueError("solve_uav: pos_sigma must have shape (N, M)")


# ------------------------------------------------------------- self-test

def selftest_core(bint f64):
    """``aoa_selftest_f64`` (f64 true) or ``aoa_selftest_f32`` on a scratch
    state: ``(status, failed)`` as ints, failed the index of the first
    failing case (the number of cases when all passed).  Private: use
    :func:`pyaoa.selftest`."""
    cdef unsigned failed = 0
    cdef aoa_status st
    cdef void *w = PyMem_RawMalloc(sizeof(aoa_state_f64) if f64
                                   else sizeof(aoa_state_f32))
    if w == NULL:
        raise MemoryError("pyaoa.selftest: no memory for the scratch state")
    try:
        with nogil:
            if f64:
                st = aoa_selftest_f64(<aoa_state_f64 *>w, &failed)
            else:
                st = aoa_selftest_f32(<aoa_state_f32 *>w, &failed)
    finally:
        PyMem_RawFree(w)
    return int(st), int(failed)


# ------------------------------------ frames: body bearing into ENU (issue 24)

def body_to_enu(const real[:, ::1] q, const real[:, ::1] mount,
                const real[:, ::1] v):
    """``aoa_body_to_enu_*`` over N cases: q (N, 4), mount (N, 4) or
    (0, 4) for none, v (N, 3).  Returns (out (N, 3), status (N,) int32);
    failed cases' outputs are NaN (written by the core)."""
    cdef Py_ssize_t n = q.shape[0], i, start = 0, stop
    cdef bint has_mount = mount.shape[0] != 0
    if v.shape[0] != n or (has_mount and mount.shape[0] != n) or \
            q.shape[1] != 4 or mount.shape[1] != 4 or v.shape[1] != 3:
        raise ValueError("body_to_enu: inconsistent shapes")
    out_a = np.empty((n, 3), dtype=_np_dtype(<real *>NULL))
    st_a = np.empty((n,), dtype=np.int32)
    cdef real[:, ::1] out = out_a
    cdef int[::1] st = st_a
    while start < n:  # in stretches, for Ctrl-C (see _WORK)
        stop = min(n, start + _WORK)
        with nogil:
            for i in range(start, stop):
                if real is float:
                    st[i] = aoa_body_to_enu_f32(
                        &q[i, 0], &mount[i, 0] if has_mount else NULL,
                        &v[i, 0], &out[i, 0])
                else:
                    st[i] = aoa_body_to_enu_f64(
                        &q[i, 0], &mount[i, 0] if has_mount else NULL,
                        &v[i, 0], &out[i, 0])
        start = stop
        PyErr_CheckSignals()
    return out_a, st_a


def body_azel_to_enu(const real[:, ::1] q, const real[:, ::1] mount,
                     const real[::1] az, const real[::1] el):
    """``aoa_body_azel_to_enu_*`` over N cases: q (N, 4), mount (N, 4) or
    (0, 4), az and el (N,).  Returns (out (N, 3), status (N,) int32)."""
    cdef Py_ssize_t n = q.shape[0], i, start = 0, stop
    cdef bint has_mount = mount.shape[0] != 0
    if az.shape[0] != n or el.shape[0] != n or \
            (has_mount and mount.shape[0] != n) or q.shape[1] != 4 or \
            mount.shape[1] != 4:
        raise ValueError("body_azel_to_enu: inconsistent shapes")
    out_a = np.empty((n, 3), dtype=_np_dtype(<real *>NULL))
    st_a = np.empty((n,), dtype=np.int32)
    cdef real[:, ::1] out = out_a
    cdef int[::1] st = st_a
    while start < n:
        stop = min(n, start + _WORK)
        with nogil:
            for i in range(start, stop):
                if real is float:
                    st[i] = aoa_body_azel_to_enu_f32(
                        &q[i, 0], &mount[i, 0] if has_mount else NULL,
                        az[i], el[i], &out[i, 0])
                else:
                    st[i] = aoa_body_azel_to_enu_f64(
                        &q[i, 0], &mount[i, 0] if has_mount else NULL,
                        az[i], el[i], &out[i, 0])
        start = stop
        PyErr_CheckSignals()
    return out_a, st_a
# ------------------------------------------------------------------ tracker
# pyaoa.track's batch loop and pyaoa.Tracker's calls.  A track is the C
# struct itself, kept in a NumPy uint8 buffer of its size (so that a
# Tracker pickles as plain bytes).

def track_struct_size(bint f64):
    """sizeof(aoa_track_f64) or sizeof(aoa_track_f32)."""
    return sizeof(aoa_track_f64) if f64 else sizeof(aoa_track_f32)


cdef inline void _cfg(real *tag, object cfg, aoa_track_config_f32 *c32,
                      aoa_track_config_f64 *c64):
    q, vs, pfa, mdt = cfg
    if real is float:
        c32.q, c32.vel_sigma, c32.pfa, c32.max_dt = q, vs, pfa, mdt
    else:
        c64.q, c64.vel_sigma, c64.pfa, c64.max_dt = q, vs, pfa, mdt


cdef inline void _row(real *tag, void *tr, real *x, real *c, real *t) noexcept nogil:
    cdef int k
    cdef aoa_track_f32 *a
    cdef aoa_track_f64 *b
    if real is float:
        a = <aoa_track_f32 *>tr
        for k in range(6):
            x[k] = a.x[k]
        for k in range(21):
            c[k] = a.cov[k]
        t[0] = a.t
    else:
        b = <aoa_track_f64 *>tr
        for k in range(6):
            x[k] = b.x[k]
        for k in range(21):
            c[k] = b.cov[k]
        t[0] = b.t


cdef inline aoa_status _t_init(real *tag, void *tr, void *cfg, real t0,
                               const real *pos, const real *cov) noexcept nogil:
    if real is float:
        return aoa_track_init_f32(<aoa_track_f32 *>tr,
                                  <aoa_track_config_f32 *>cfg, t0, pos, cov)
    else:
        return aoa_track_init_f64(<aoa_track_f64 *>tr,
                                  <aoa_track_config_f64 *>cfg, t0, pos, cov)


cdef inline aoa_status _s_add(real *tag, void *state, const real *pos,
                              real az, real el,
                              const real *dirv) noexcept nogil:
    """One bearing into an accumulator: its direction if dirv is given,
    else its angles."""
    if real is float:
        if dirv != NULL:
            return aoa_add_dir_f32(<aoa_state_f32 *>state, pos, dirv)
        return aoa_add_f32(<aoa_state_f32 *>state, pos, az, el)
    else:
        if dirv != NULL:
            return aoa_add_dir_f64(<aoa_state_f64 *>state, pos, dirv)
        return aoa_add_f64(<aoa_state_f64 *>state, pos, az, el)


cdef inline aoa_status _t_start_wls(real *tag, void *tr, void *cfg, real t0,
                                    void *state, unsigned passes,
                                    const real *sig) noexcept nogil:
    if real is float:
        return aoa_track_start_wls_f32(<aoa_track_f32 *>tr,
                                       <aoa_track_config_f32 *>cfg, t0,
                                       <aoa_state_f32 *>state, passes, sig)
    else:
        return aoa_track_start_wls_f64(<aoa_track_f64 *>tr,
                                       <aoa_track_config_f64 *>cfg, t0,
                                       <aoa_state_f64 *>state, passes, sig)


cdef inline aoa_status _t_start(real *tag, void *tr, void *cfg, real t0,
                                void *state, const real *pos, const real *az,
                                const real *el, const real *dirs,
                                Py_ssize_t m, unsigned passes,
                                const real *sig) noexcept nogil:
    """reset + add (or add_dir) the m bearings + start_wls: the first
    failing add decides."""
    cdef aoa_status st
    cdef Py_ssize_t k
    if m > AOA_MAX_UAVS:
        return AOA_ERR_TOO_MANY
    if real is float:
        st = aoa_reset_f32(<aoa_state_f32 *>state)
    else:
        st = aoa_reset_f64(<aoa_state_f64 *>state)
    for k in range(m):
        if st != AOA_OK:
            break
        st = _s_add(tag, state, pos + 3 * k,
                    az[k] if dirs == NULL else 0,
                    el[k] if dirs == NULL else 0,
                    dirs + 3 * k if dirs != NULL else NULL)
    if st == AOA_OK:
        st = _t_start_wls(tag, tr, cfg, t0, state, passes, sig)
    return st


cdef inline aoa_status _t_update(real *tag, void *tr, real t, const real *pos,
                                 real az, real el, const real *dirv,
                                 const real *sig, real ps,
                                 real *nis) noexcept nogil:
    if real is float:
        if dirv != NULL:
            return aoa_track_update_dir_f32(<aoa_track_f32 *>tr, t, pos, dirv,
                                            sig, ps, nis)
        return aoa_track_update_f32(<aoa_track_f32 *>tr, t, pos, az, el, sig,
                                    ps, nis)
    else:
        if dirv != NULL:
            return aoa_track_update_dir_f64(<aoa_track_f64 *>tr, t, pos, dirv,
                                            sig, ps, nis)
        return aoa_track_update_f64(<aoa_track_f64 *>tr, t, pos, az, el, sig,
                                    ps, nis)


cdef inline unsigned _t_magic(real *tag, void *tr) noexcept nogil:
    if real is float:
        return (<aoa_track_f32 *>tr).magic
    return (<aoa_track_f64 *>tr).magic


def track_run(const real[:, :, ::1] pos, const real[:, ::1] times,
              const real[:, ::1] sig, const real[:, ::1] psig,
              const real[:, ::1] az, const real[:, ::1] el,
              const real[:, :, ::1] dirs, tuple cfg, Py_ssize_t start,
              const real[:, ::1] ipos, const real[:, ::1] icov,
              const real[::1] it, unsigned passes, bint use_dirs,
              bint use_init):
    """pyaoa.track's loop over N tracks of K bearings (arrays as
    pyaoa._track.TrackInputs holds them; the unused ones empty).  Returns
    (state (N, K, 6), packed covariance (N, K, 21), status (N, K), nis
    (N, K), time (N, K))."""
    cdef Py_ssize_t n = pos.shape[0], m = pos.shape[1], i, k, first
    dt = np.float32 if real is float else np.float64
    x_a = np.full((n, m, 6), np.nan, dt)
    c_a = np.full((n, m, 21), np.nan, dt)
    t_a = np.full((n, m), np.nan, dt)
    n_a = np.full((n, m), np.nan, dt)
    s_a = np.zeros((n, m), np.int32)
    cdef real[:, :, ::1] xv = x_a
    cdef real[:, :, ::1] cv = c_a
    cdef real[:, ::1] tv = t_a
    cdef real[:, ::1] nv = n_a
    cdef int[:, ::1] sv = s_a
    cdef aoa_track_config_f32 c32
    cdef aoa_track_config_f64 c64
    cdef aoa_track_f64 tr  # the larger struct: room for either
    cdef void *cfgp = <void *>&c32 if real is float else <void *>&c64
    cdef real *tag = NULL
    cdef aoa_status st
    cdef real nis
    cdef const real *dptr
    cdef const real *aptr
    cdef const real *eptr
    cdef void *state = NULL
    _cfg(tag, cfg, &c32, &c64)
    if not use_init:
        state = PyMem_RawMalloc(sizeof(aoa_state_f32) if real is float
                                else sizeof(aoa_state_f64))
        if state == NULL:
            raise MemoryError("pyaoa.track: no memory for the start state")
    try:
        with nogil:
            for i in range(n):
                memset(&tr, 0, sizeof(tr))
                if use_init:
                    st = _t_init(tag, &tr, cfgp, it[i], &ipos[i, 0],
                                 &icov[i, 0])
                    first = 0
                else:
                    dptr = NULL
                    aptr = NULL
                    eptr = NULL
                    if use_dirs:
                        dptr = &dirs[i, 0, 0]
                    else:
                        aptr = &az[i, 0]
                        eptr = &el[i, 0]
                    st = _t_start(tag, &tr, cfgp, times[i, start - 1], state,
                                  &pos[i, 0, 0], aptr, eptr, dptr, start,
                                  passes, &sig[i, 0])
                    first = start
                if st != AOA_OK:  # every bearing carries the start's status
                    for k in range(m):
                        sv[i, k] = st
                    continue
                for k in range(first):
                    sv[i, k] = st
                if first > 0:
                    _row(tag, &tr, &xv[i, first - 1, 0],
                         &cv[i, first - 1, 0], &tv[i, first - 1])
                for k in range(first, m):
                    if use_dirs:
                        st = _t_update(tag, &tr, times[i, k], &pos[i, k, 0],
                                       0, 0, &dirs[i, k, 0], &sig[i, 0],
                                       psig[i, k], &nis)
                    else:
                        st = _t_update(tag, &tr, times[i, k], &pos[i, k, 0],
                                       az[i, k], el[i, k], NULL, &sig[i, 0],
                                       psig[i, k], &nis)
                    sv[i, k] = st
                    nv[i, k] = nis
                    _row(tag, &tr, &xv[i, k, 0], &cv[i, k, 0], &tv[i, k])
    finally:
        PyMem_RawFree(state)
    return x_a, c_a, s_a, n_a, t_a


# pyaoa.Tracker's calls, on the struct in ``buf`` (uint8, its size).
# Scalars come as 1-element arrays of the working dtype.

def tracker_init(unsigned char[::1] buf, tuple cfg, const real[::1] pos,
                 const real[::1] cov6, const real[::1] t0):
    cdef aoa_track_config_f32 c32
    cdef aoa_track_config_f64 c64
    cdef real *tag = NULL
    cdef void *cfgp = <void *>&c32 if real is float else <void *>&c64
    _cfg(tag, cfg, &c32, &c64)
    return int(_t_init(tag, <void *>&buf[0], cfgp, t0[0], &pos[0], &cov6[0]))


def tracker_start(unsigned char[::1] buf, tuple cfg,
                  const real[:, ::1] pos, const real[::1] az,
                  const real[::1] el, const real[:, ::1] dirs, bint use_dirs,
                  const real[::1] sig, const real[::1] t0, unsigned passes):
    cdef aoa_track_config_f32 c32
    cdef aoa_track_config_f64 c64
    cdef real *tag = NULL
    cdef void *cfgp = <void *>&c32 if real is float else <void *>&c64
    cdef aoa_status st
    cdef const real *dptr = NULL
    cdef const real *aptr = NULL
    cdef const real *eptr = NULL
    cdef void *state
    _cfg(tag, cfg, &c32, &c64)
    if use_dirs:
        dptr = &dirs[0, 0]
    else:
        aptr = &az[0]
        eptr = &el[0]
    state = PyMem_RawMalloc(sizeof(aoa_state_f32) if real is float
                            else sizeof(aoa_state_f64))
    if state == NULL:
        raise MemoryError("pyaoa.Tracker: no memory for the start state")
    try:
        st = _t_start(tag, <void *>&buf[0], cfgp, t0[0], state, &pos[0, 0],
                      aptr, eptr, dptr, pos.shape[0], passes, &sig[0])
    finally:
        PyMem_RawFree(state)
    return int(st)


def tracker_predict(unsigned char[::1] buf, const real[::1] t1):
    if real is float:
        return int(aoa_track_predict_f32(<aoa_track_f32 *>&buf[0], t1[0]))
    return int(aoa_track_predict_f64(<aoa_track_f64 *>&buf[0], t1[0]))


def tracker_update(unsigned char[::1] buf, const real[::1] pos,
                   const real[::1] bearing, bint use_dir,
                   const real[::1] sig, const real[::1] tps):
    """One update: bearing = (az, el) or the direction; tps = (t,
    pos_sigma).  Returns (status, nis)."""
    cdef real *tag = NULL
    cdef real nis
    cdef aoa_status st
    if use_dir:
        st = _t_update(tag, <void *>&buf[0], tps[0], &pos[0], 0, 0,
                       &bearing[0], &sig[0], tps[1], &nis)
    else:
        st = _t_update(tag, <void *>&buf[0], tps[0], &pos[0], bearing[0],
                       bearing[1], NULL, &sig[0], tps[1], &nis)
    return int(st), nis


def tracker_read(unsigned char[::1] buf, bint f64):
    """(started, t, x (6,), packed covariance (21,)) of the struct."""
    cdef aoa_track_f32 *a = <aoa_track_f32 *>&buf[0]
    cdef aoa_track_f64 *b = <aoa_track_f64 *>&buf[0]
    if f64:
        return (b.magic == 0x414f5431u, b.t,
                np.array([b.x[k] for k in range(6)], np.float64),
                np.array([b.cov[k] for k in range(21)], np.float64))
    return (a.magic == 0x414f5431u, np.float32(a.t),
            np.array([a.x[k] for k in range(6)], np.float32),
            np.array([a.cov[k] for k in range(21)], np.float32))
