# cython: language_level=3, boundscheck=False, wraparound=False
# cython: initializedcheck=False, cdivision=True, embedsignature=True
"""Low-level batch loops over the C core (private: use :mod:`pyaoa`).

Every function takes C-contiguous arrays of one precision, already shaped
``(N, M, 3)`` / ``(N, M)`` / ``(N, 3)`` by :func:`pyaoa._args.prepare`, runs
the N cases with the GIL released, one C call per case, and returns freshly
allocated outputs.  Errors are per case, in the int32 status array; outputs
of failed cases are NaN (filled by the core).
"""

from libc.stdlib cimport malloc, free

import numpy as np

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
    """Name of a status code as the C core spells it (``aoa_status_name``)."""
    cdef long c = int(code)
    if c < -2147483648 or c > 2147483647:
        return "AOA_ERR_UNKNOWN"
    return aoa_status_name(<int>c).decode("ascii")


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


cdef unsigned _clamp_iterations(iterations) except? 0:
    return _clamp_count(iterations, AOA_MAX_ITERATIONS, "iterations")


# One implementation per estimator for both precisions: ``real`` is a fused
# type, Cython compiles each function twice and dispatches on the arrays'
# dtype; ``if real is float`` picks the core's _f32 or _f64 entry point at
# compile time.
ctypedef fused real:
    float
    double


cdef inline object _np_dtype(real *tag):
    return np.float32 if real is float else np.float64


# ---------------------------------------------------------------- MSD-LS

def msd_ls(const real[:, :, ::1] pos, const real[:, ::1] az,
           const real[:, ::1] el):
    """MSD-LS over N cases.  Returns (position (N,3), status (N,))."""
    cdef Py_ssize_t n = pos.shape[0], m = pos.shape[1], i
    _check_shapes(pos.shape[0], pos.shape[1], az.shape[0], az.shape[1],
                  el.shape[0], el.shape[1])
    dt = _np_dtype(<real *>NULL)
    out_a = np.empty((n, 3), dtype=dt)
    st_a = np.empty((n,), dtype=np.int32)
    cdef real[:, ::1] out = out_a
    cdef int[::1] st = st_a
    with nogil:
        for i in range(n):
            if real is float:
                st[i] = <int>aoa_msd_ls_f32(<const vec3_f32 *>&pos[i, 0, 0],
                                            &az[i, 0], &el[i, 0], <size_t>m,
                                            &out[i, 0])
            else:
                st[i] = <int>aoa_msd_ls_f64(<const vec3_f64 *>&pos[i, 0, 0],
                                            &az[i, 0], &el[i, 0], <size_t>m,
                                            &out[i, 0])
    return out_a, st_a


# ---------------------------------------------------------------- CIS

def cis(const real[:, :, ::1] pos, const real[:, ::1] az,
        const real[:, ::1] el, iterations, const real[:, ::1] init=None):
    """CIS over N cases.  ``init`` is (N, 3) or None (MSD-LS start).
    Returns (position (N,3), status (N,), radius, sigma2_paper, sigma2)."""
    cdef Py_ssize_t n = pos.shape[0], m = pos.shape[1], i
    _check_shapes(pos.shape[0], pos.shape[1], az.shape[0], az.shape[1],
                  el.shape[0], el.shape[1])
    cdef bint has_init = init is not None
    if has_init and (init.shape[0] != n or init.shape[1] != 3):
        raise ValueError("init must have shape (N, 3)")
    cdef unsigned k = _clamp_iterations(iterations)
    dt = _np_dtype(<real *>NULL)
    out_a = np.empty((n, 3), dtype=dt)
    r_a = np.empty((n,), dtype=dt)
    sp_a = np.empty((n,), dtype=dt)
    s2_a = np.empty((n,), dtype=dt)
    st_a = np.empty((n,), dtype=np.int32)
    cdef real[:, ::1] out = out_a
    cdef real[::1] r = r_a, sp = sp_a, s2 = s2_a
    cdef int[::1] st = st_a
    cdef aoa_cis_result_f32 res32
    cdef aoa_cis_result_f64 res64
    cdef const real *ini = NULL
    cdef void *work = malloc(sizeof(aoa_state_f32) if real is float
                             else sizeof(aoa_state_f64))
    if work == NULL:
        raise MemoryError()
    try:
        with nogil:
            for i in range(n):
                if has_init:
                    ini = &init[i, 0]
                if real is float:
                    st[i] = <int>aoa_cis_f32(
                        <const vec3_f32 *>&pos[i, 0, 0], &az[i, 0], &el[i, 0],
                        <size_t>m, k, ini, <aoa_state_f32 *>work, &res32)
                    out[i, 0] = res32.position[0]
                    out[i, 1] = res32.position[1]
                    out[i, 2] = res32.position[2]
                    r[i] = res32.radius
                    sp[i] = res32.sigma2_paper
                    s2[i] = res32.sigma2
                else:
                    st[i] = <int>aoa_cis_f64(
                        <const vec3_f64 *>&pos[i, 0, 0], &az[i, 0], &el[i, 0],
                        <size_t>m, k, ini, <aoa_state_f64 *>work, &res64)
                    out[i, 0] = res64.position[0]
                    out[i, 1] = res64.position[1]
                    out[i, 2] = res64.position[2]
                    r[i] = res64.radius
                    sp[i] = res64.sigma2_paper
                    s2[i] = res64.sigma2
    finally:
        free(work)
    return out_a, st_a, r_a, sp_a, s2_a


# ---------------------------------------------------------------- MSD-WLS

def msd_wls(const real[:, :, ::1] pos, const real[:, ::1] az,
            const real[:, ::1] el, passes, const real[:, ::1] sigma=None):
    """MSD-WLS over N cases.  ``sigma`` is (N, 2) {sigma_az, sigma_el} in
    rad, or None (unknown, equal).  Returns (position (N,3), status (N,),
    covariance (N,6) upper triangle xx xy xz yy yz zz, sigma2 (N,))."""
    cdef Py_ssize_t n = pos.shape[0], m = pos.shape[1], i
    _check_shapes(pos.shape[0], pos.shape[1], az.shape[0], az.shape[1],
                  el.shape[0], el.shape[1])
    cdef bint has_sigma = sigma is not None
    if has_sigma and (sigma.shape[0] != n or sigma.shape[1] != 2):
        raise ValueError("sigma must have shape (N, 2)")
    cdef unsigned p = _clamp_count(passes, AOA_MAX_PASSES, "passes")
    dt = _np_dtype(<real *>NULL)
    out_a = np.empty((n, 3), dtype=dt)
    cov_a = np.empty((n, 6), dtype=dt)
    s2_a = np.empty((n,), dtype=dt)
    st_a = np.empty((n,), dtype=np.int32)
    cdef real[:, ::1] out = out_a, cov = cov_a
    cdef real[::1] s2 = s2_a
    cdef int[::1] st = st_a
    cdef aoa_msd_wls_result_f32 res32
    cdef aoa_msd_wls_result_f64 res64
    cdef const real *sg = NULL
    cdef int j
    cdef void *work = malloc(sizeof(aoa_state_f32) if real is float
                             else sizeof(aoa_state_f64))
    if work == NULL:
        raise MemoryError()
    try:
        with nogil:
            for i in range(n):
                if has_sigma:
                    sg = &sigma[i, 0]
                if real is float:
                    st[i] = <int>aoa_msd_wls_f32(
                        <const vec3_f32 *>&pos[i, 0, 0], &az[i, 0], &el[i, 0],
                        <size_t>m, p, sg, <aoa_state_f32 *>work, &res32)
                    for j in range(3):
                        out[i, j] = res32.position[j]
                    for j in range(6):
                        cov[i, j] = res32.covariance[j]
                    s2[i] = res32.sigma2
                else:
                    st[i] = <int>aoa_msd_wls_f64(
                        <const vec3_f64 *>&pos[i, 0, 0], &az[i, 0], &el[i, 0],
                        <size_t>m, p, sg, <aoa_state_f64 *>work, &res64)
                    for j in range(3):
                        out[i, j] = res64.position[j]
                    for j in range(6):
                        cov[i, j] = res64.covariance[j]
                    s2[i] = res64.sigma2
    finally:
        free(work)
    return out_a, st_a, cov_a, s2_a


cdef int _check_shapes(Py_ssize_t n, Py_ssize_t m, Py_ssize_t na,
                       Py_ssize_t ma, Py_ssize_t ne, Py_ssize_t me) except -1:
    if na != n or ne != n or ma != m or me != m:
        raise ValueError(
            f"shape mismatch: positions ({n}, {m}, 3), azimuth ({na}, {ma}), "
            f"elevation ({ne}, {me})")
    return 0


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
    cdef Py_ssize_t n = xv.shape[0], i
    dt = _np_dtype(<real *>NULL)
    s_a = np.empty((n,), dtype=dt)
    c_a = np.empty((n,), dtype=dt)
    cdef real[::1] s = s_a, c = c_a
    with nogil:
        for i in range(n):
            if real is float:
                aoa_sincos_f32(xv[i], &s[i], &c[i])
            else:
                aoa_sincos_f64(xv[i], &s[i], &c[i])
    return s_a, c_a
