/* SPDX-License-Identifier: MIT */
/**
 * @file aoa3d.h
 * @brief 3-D angle-of-arrival (AOA) localisation from multi-UAV bearings.
 *
 * aoa3d locates one radio emitter from the azimuth/elevation bearings that
 * M UAVs at known positions measure.  It implements the geometric-centre
 * estimators of Shi, Li, Wu, Yan and Shu, "Low-Complexity Three-Dimensional
 * AOA-Cross Geometric Center Localization Methods via Multi-UAV Network",
 * Drones 2023, 7(5), 318, doi:10.3390/drones7050318:
 *
 *  - **MSD-LS**: the point with the least sum of squared distances to the 2M
 *    bearing planes (a 3x3 linear least-squares problem, closed form);
 *  - **CIS**: the centre of the "inscribed sphere" of those planes, found by
 *    a fixed number K of fixed-point iterations, together with the sphere
 *    radius r and two estimates of the angle-noise variance;
 *  - beyond the paper: **MSD-WLS** (reweighted, with a covariance; per-UAV
 *    sigmas and UAV position sigmas) and **FDE** (a chi-square test of its
 *    residuals, excluding faulty UAVs one at a time).
 *
 * Design promises (what a flight-controller integrator can rely on):
 *  - C99, no heap, no recursion, no VLAs, no libc beyond `sqrt`/`sqrtf`.
 *    All memory is owned by the caller; the only per-UAV storage is
 *    `aoa_state_f32` / `aoa_state_f64`, sized by ::AOA_MAX_UAVS.
 *  - Every loop is bounded by the UAV count m or the iteration count K, so the
 *    worst-case time is known; CIS has no convergence test on purpose.
 *  - **Bit-identical results on every IEEE-754 target** (x86-64, Cortex-M4F
 *    hardware single precision, soft-float double): the library brings its
 *    own sine/cosine (aoa_sincos_f32(), aoa_sincos_f64()), uses only
 *    `+ - * /` and correctly rounded `sqrt` in a fixed order, and must be
 *    compiled with `-ffp-contract=off` and never with `-ffast-math`.
 *    The NumPy reference `pyaoa.reference` reproduces the same bits.
 *  - Every function returns an ::aoa_status; on any error every output value
 *    that the caller passed a buffer for is set to NaN (so a caller that
 *    ignores the status still cannot use a stale position), and a state
 *    object is left exactly as it was.
 *
 * Conventions
 * -----------
 *  - Positions are in any length unit (metres, say), in a right-handed
 *    Cartesian frame with z up (ENU works).  `pos[m][3]` = {x, y, z}.
 *  - Angles are in radians.  Azimuth is measured in the horizontal plane from
 *    the +x axis toward +y; elevation from the horizontal plane, positive up.
 *  - The bearing may point either from the source to the UAV (the paper's
 *    `angle1`/`angle2`: az = atan2(y_m - y_0, x_m - x_0)) or from the UAV to
 *    the source (az + pi, -el): both give the same two planes, so the same
 *    estimate up to the rounding of az + pi.
 *  - Any bearing is accepted: |az| <= 2 pi and |el| <= 2 pi, both bounded
 *    by ::AOA_ANGLE_LIMIT_F32 / ::AOA_ANGLE_LIMIT_F64 (2 pi rounded to the
 *    precision, compared exactly).  Outside (degrees passed as radians,
 *    say): ::AOA_ERR_RANGE.  An elevation past the pole (|el| > pi/2, as
 *    plain `el + noise` gives) is the same bearing as (az + pi, pi - el):
 *    the same two planes up to sign, so the same estimate up to rounding.
 *
 *
 * Frames: from NED and compass headings (PX4, ArduPilot)
 * -------------------------------------------------------
 * The core is ENU-like (z up, azimuth counter-clockwise from +x).  From a
 * NED position (north, east, down) and a bearing given as a compass
 * heading psi (clockwise from north) and an elevation (positive up):
 *     x = east = pos_ned[1],  y = north = pos_ned[0],  z = -down = -pos_ned[2];
 *     az = pi/2 - psi  (any value: |az| <= 2 pi is accepted, no wrapping
 *                       needed for psi in [-3 pi / 2, 5 pi / 2]);
 *     el unchanged (a depression angle, positive down, is -el).
 * The estimate comes back in the same x, y, z: north = y, east = x,
 * down = -z; the covariance (upper triangle xx xy xz yy yz zz) in NED is
 * nn = yy, ne = xy, nd = -yz, ee = xx, ed = -xz, dd = zz.
 * A bearing measured in the body or antenna frame, with the attitude
 * quaternion of PX4 / ArduPilot (body FRD to NED): aoa_body_to_enu_f32()
 * and aoa_body_azel_to_enu_f32() give the ENU direction for the _dir
 * forms (and the recipe for attitude error as extra bearing sigma).
 *
 * Contracts
 * ---------
 *  - Aliasing: no output may overlap an input or the state (the `restrict`
 *    contract, not written as the keyword so that the header stays valid
 *    C++); inputs may overlap each other.  An output overlapping an input
 *    is undefined.
 *  - Alignment: every pointer must be naturally aligned for its type (a
 *    float array on a 4-byte boundary, ...); a misaligned pointer is
 *    undefined behaviour (it faults on some cores).  The Python layer
 *    copies misaligned NumPy arrays before the call (pyaoa/_args.py,
 *    np.require(..., "CA")).
 *  - Threads and re-entrancy: the library has no global or static mutable
 *    data and no locks; every call touches only its arguments.  Any number
 *    of calls may run at once (threads, interrupts) as long as no two use
 *    the same state or output buffer at the same time: one state per
 *    thread or per task.  Calls on one state from several contexts need
 *    the caller's own lock.
 *  - Floating-point environment: round-to-nearest and no flush-to-zero
 *    (the default on every target; -ffast-math's start-up code on x86
 *    sets flush-to-zero, one reason the sources refuse -ffast-math).  The
 *    sources themselves undo or refuse the compiler flags that would change
 *    the bits (csrc/aoa_build_guard.h): -funsafe-math-optimizations and
 *    contraction are undone by pragmas, -ffast-math, -ffinite-math-only
 *    and x87 evaluation (FLT_EVAL_METHOD != 0) stop the build with an
 *    #error; clang's -ffp-contract=fast ignores pragmas, so the build
 *    descriptions also pass -ffp-contract=off.
 *  - Capacity: the library and its callers must be built with the same
 *    ::AOA_MAX_UAVS; a mismatch is a status (::AOA_ERR_CAPACITY), never an
 *    overflow (see ::aoa_state_f32).
 *
 * Naming scheme (every function exists as `_f32` and `_f64`; `<p>` below):
 *  - one-shot over arrays:        `aoa_<estimator>_<p>`  (aoa_msd_ls_f32,
 *    aoa_cis_f32, aoa_msd_wls_f32);
 *  - from a state:                `aoa_solve_<estimator>_<p>`;
 *  - state operations:            `aoa_reset_<p>`, `aoa_add_<p>`;
 *  - result types:                `aoa_<estimator>_result_<p>`;
 *  - direction-vector input instead of angles:
 *    `aoa_<estimator>_dir_<p>` (one-shot), `aoa_add_dir_<p>` (state).
 * `<estimator>` is msd_ls, cis, msd_wls, msd_wls_uav (per-UAV sigmas and
 * position sigmas) or fde (fault detection and exclusion), always written
 * whole.
 *
 * Both precisions are in one build; a firmware link with
 * `-ffunction-sections -fdata-sections -Wl,--gc-sections` keeps only the
 * functions it calls.
 *
 * Example (firmware, float, measurements arriving one UAV at a time):
 * @code
 *   #include "aoa3d.h"
 *
 *   static aoa_state_f32 est;              // static: no heap, no big stack
 *
 *   void on_new_fix(void) {
 *       aoa_reset_f32(&est);
 *   }
 *   void on_bearing(const float uav_pos[3], float az, float el) {
 *       if (aoa_add_f32(&est, uav_pos, az, el) != AOA_OK) { ... }
 *   }
 *   void locate(void) {
 *       float p[3];
 *       aoa_cis_result_f32 cis;
 *       if (aoa_solve_msd_ls_f32(&est, p) == AOA_OK) { use(p); }
 *       if (aoa_solve_cis_f32(&est, 3u, NULL, &cis) == AOA_OK) {
 *           use(cis.position); use(cis.sigma2);
 *       }
 *   }
 * @endcode
 *
 * One-shot form, for arrays you already hold:
 * @code
 *   float p[3];
 *   aoa_status st = aoa_msd_ls_f32(pos, az, el, m, p);
 * @endcode
 */
#ifndef AOA3D_H
#define AOA3D_H

#include <stddef.h>
#include <stdint.h>

#define AOA3D_VERSION_MAJOR 0
#define AOA3D_VERSION_MINOR 2
#define AOA3D_VERSION_PATCH 0
#define AOA3D_VERSION_STRING "0.2.0"

/**
 * Capacity of a state object: the most UAVs one estimate can use.
 * A compile-time constant so that the state is a plain struct the caller
 * declares `static`.  The library and every file that includes this header
 * must see the same value: the meson build passes `-DAOA_MAX_UAVS=N` (option
 * `max_uavs`) to both, through the exported dependency.
 * Memory per state: 10 * AOA_MAX_UAVS numbers of the precision, plus 16.
 */
#ifndef AOA_MAX_UAVS
#define AOA_MAX_UAVS 256
#endif

/**
 * A double constant that no compiler flag can shorten: `hex` is an exact
 * hexadecimal floating constant of the double's value (or a decimal one
 * exact in float, such as 2.0), read as long double (suffix L) and cast
 * back, which is exact.  GCC's -fsingle-precision-constant (ArduPilot's and
 * INAV's flags) rounds every unsuffixed floating constant to float,
 * hexadecimal ones included (and -Wdouble-promotion then reports its use
 * in double arithmetic); suffixed ones it leaves alone.  Float constants
 * carry their `f` suffix and are immune.
 */
#define AOA_EXACT_F64(hex) ((double)hex##L)

/** Fewest UAVs for a unique fix: two non-collinear bearings give 4 planes. */
#define AOA_MIN_UAVS 2

/** Largest CIS iteration count accepted (bounds the worst-case time). */
#define AOA_MAX_ITERATIONS 1000u

/**
 * Geometry is rejected as ill-conditioned (::AOA_ERR_ILL_CONDITIONED) when
 * the Frobenius-norm reciprocal condition number of the 3x3 normal matrix,
 * |det N| / (||N||_F ||N^-1 * det N||_F), is below this value.  At the
 * limit, rounding alone moves the solution by about cond * u relative to
 * the scene size (cond = 1 / rcond, u the unit roundoff):
 * 1e5 * 6e-8 = 0.6 % in float, 1e10 * 1.1e-16 = 1.1e-6 in double.
 */
#define AOA_RCOND_MIN_F32 1e-5f
#define AOA_RCOND_MIN_F64 AOA_EXACT_F64(0x1.b7cdfd9d7bdbbp-34) /* 1e-10 */

/** Largest MSD-WLS reweighting pass count accepted. */
#define AOA_MAX_PASSES 100u

/**
 * MSD-WLS caps the weight of an azimuth plane at 1 / AOA_WLS_MIN_COS2
 * times that of the elevation plane of the same UAV: a UAV (almost)
 * straight above or below the estimate has a horizontal range near 0, and
 * its azimuth plane, whose orientation is then pure noise, must not get an
 * unbounded weight.  Equivalent to |cos el| >= 0.01.
 */
#define AOA_WLS_MIN_COS2_F32 1e-4f
#define AOA_WLS_MIN_COS2_F64 AOA_EXACT_F64(0x1.a36e2eb1c432dp-14) /* 1e-4 */

/**
 * Most UAVs aoa_fde_f32() / aoa_fde_f64() may exclude (bounds their
 * worst-case time: (1 + E) reweighted fits and E candidate scans, each
 * O(M)).
 */
#define AOA_FDE_MAX_EXCLUSIONS 8u

/** Largest accepted |azimuth| and |elevation|, radians: 2 pi rounded to
 * the precision (float: up, 0x40C90FDB; double: down, 0x401921FB54442D18).
 * The same bound for both angles and for aoa_sincos_f32() / _f64(). */
#define AOA_ANGLE_LIMIT_F32 0x1.921fb6p+2f /* 6.28318548f */
#define AOA_ANGLE_LIMIT_F64 AOA_EXACT_F64(0x1.921fb54442d18p+2) /* 6.283185307179586 */
/** Former names of ::AOA_ANGLE_LIMIT_F32 / _F64 (the azimuth's bound). */
#define AOA_AZ_LIMIT_F32 AOA_ANGLE_LIMIT_F32
#define AOA_AZ_LIMIT_F64 AOA_ANGLE_LIMIT_F64

#if AOA_MAX_UAVS < AOA_MIN_UAVS || AOA_MAX_UAVS > 65536
#error "AOA_MAX_UAVS must be in [2, 65536]"
#endif

#ifdef __cplusplus
extern "C" {
#endif

/**
 * Status of every call: 0 on success, negative on error.
 * After an error, outputs hold NaN and states are unchanged.
 *
 * THIS ENUM IS THE ONE STATUS TABLE.  csrc/gen_status.py reads it (each
 * entry `NAME = code,` with its trailing doc comment, whose text is also
 * the Python exception's message, so it is written for both audiences),
 * writes csrc/status.c and pyaoa/_status_table.py, and checks the enum of
 * pyaoa/_core.pxd.  After editing it, run `python3 csrc/gen_status.py`
 * (the tests run it with --check).
 */
typedef enum aoa_status {
    AOA_OK = 0,                   /**< success; outputs are finite */
    AOA_ERR_NULL = -1,            /**< a required pointer (Python: array)
                                       is NULL or missing */
    AOA_ERR_TOO_FEW = -2,         /**< fewer than 2 UAVs
                                       (::AOA_MIN_UAVS) */
    AOA_ERR_TOO_MANY = -3,        /**< more UAVs than the capacity
                                       ::AOA_MAX_UAVS (Python:
                                       pyaoa.MAX_UAVS) */
    AOA_ERR_NONFINITE = -4,       /**< NaN or infinity in an input */
    AOA_ERR_RANGE = -5,           /**< azimuth or elevation beyond +-2 pi
                                       (degrees passed as radians?) */
    AOA_ERR_ILL_CONDITIONED = -6, /**< the bearings do not fix a point
                                       (UAVs collinear with the source,
                                       identical bearings, a far source
                                       seen from a short baseline, ...):
                                       rcond < AOA_RCOND_MIN, or MSD-WLS's
                                       or the tracker's covariance is not
                                       safely positive definite */
    AOA_ERR_ITERATIONS = -7,      /**< iteration count out of range (CIS
                                       K > ::AOA_MAX_ITERATIONS, MSD-WLS
                                       P > ::AOA_MAX_PASSES) */
    AOA_ERR_OVERFLOW = -8,        /**< a result overflowed (coordinates
                                       too large for the precision), or
                                       an MSD-WLS / FDE plane variance
                                       (sigma^2 range^2 + position
                                       sigma^2) is beyond the precision
                                       (a large sigma times a large
                                       range) */
    AOA_ERR_DEGENERATE = -9,      /**< an estimate coincides with a UAV
                                       (its squared range is 0 in the
                                       type): MSD-WLS's weight would be
                                       infinite, or CIS's noise estimates
                                       undefined; or MSD-WLS's covariance
                                       underflows (a scene too small for
                                       the type, or sigma2 = 0) */
    AOA_ERR_SIGMA = -10,          /**< a given noise sigma is not a
                                       positive number whose square is a
                                       normal finite number of the
                                       precision (float 2^-63 .. 1.8e19,
                                       double 2^-511 .. 1.3e154), or a
                                       position sigma neither 0 nor such
                                       a number, or position sigmas
                                       without angle sigmas (MSD-WLS,
                                       FDE) */
    AOA_ERR_DIRECTION = -11,      /**< a direction vector of zero length,
                                       or one whose squared length
                                       underflows or overflows the
                                       precision */
    AOA_ERR_CAPACITY = -12,       /**< the caller was compiled with another
                                       ::AOA_MAX_UAVS (state size) than the
                                       library: build both with the same
                                       -DAOA_MAX_UAVS */
    AOA_ERR_STATE = -13,          /**< the state was not set up by
                                       aoa_reset_f32() / _f64() (or by a
                                       reset that failed), or is corrupted
                                       (more UAVs than its capacity); or a
                                       track not set up by
                                       aoa_track_init_f32() / _f64() */
    AOA_ERR_UNTRUSTED = -14,      /**< FDE: the fit still fails its
                                       consistency test after the allowed
                                       exclusions (more faulty bearings
                                       than max_exclusions, or sigmas too
                                       small): no position can be trusted */
    AOA_ERR_EXCLUSIONS = -15,     /**< FDE: max_exclusions above M - 2 or
                                       above ::AOA_FDE_MAX_EXCLUSIONS */
    AOA_ERR_PFA = -16,            /**< FDE, tracker: the false-alarm
                                       probability is not in [smallest
                                       normal number of the precision, 1)
                                       (the tracker also takes 0: no
                                       gate) */
    AOA_ERR_SELFTEST = -17,       /**< the boot-time self-test
                                       (aoa_selftest_f32() / _f64())
                                       computed other bits than the
                                       embedded known answers: the
                                       compiler, its flags or the FPU
                                       mode changed the arithmetic; do
                                       not trust any estimate */
    AOA_ERR_ATTITUDE = -18,       /**< an attitude or mount quaternion
                                       whose squared length is not
                                       within ::AOA_QUAT_NORM2_TOL of 1
                                       (a zero or garbage quaternion;
                                       aoa_body_to_enu_f32() / _f64()) */
    AOA_ERR_GATED = -19,          /**< tracker: the bearing failed the
                                       innovation gate (its normalised
                                       innovation squared is above
                                       -2 ln pfa), an outlier; the track
                                       is unchanged */
    AOA_ERR_TIME = -20,           /**< tracker: the time is before the
                                       track's time (an out-of-order
                                       bearing); the track is unchanged */
    AOA_ERR_GAP = -21,            /**< tracker: the time is more than
                                       the configured max_dt after the
                                       track's time; the track is
                                       unchanged: start a new one */
    AOA_ERR_CONFIG = -22          /**< tracker: the configuration is out
                                       of range (q negative or not
                                       finite, max_dt not a finite
                                       number > 0) */
} aoa_status;

/**
 * Name of a status, for logs.
 * @param[in] status  an ::aoa_status value (any int accepted)
 * @return "AOA_OK", "AOA_ERR_NULL", ... as spelt in the enum;
 *         "AOA_ERR_UNKNOWN" for any other value.  Never NULL; a static
 *         string the caller must not free.
 */
const char *aoa_status_name(int status);

/**
 * One UAV of a state (private, like the state's other fields): its two
 * bearing planes and its position.  One record per UAV, plane
 * coefficients first, so that the loops of CIS, MSD-WLS and FDE read a
 * UAV's seven plane numbers from consecutive addresses through one
 * pointer (on the Cortex-M4F one base register for all of them).
 */
typedef struct aoa_uav_f32 {
    float az_n[2]; /**< azimuth-plane normal (x, y; z is 0) */
    float az_b;    /**< azimuth-plane offset */
    float el_n[3]; /**< elevation-plane normal */
    float el_b;    /**< elevation-plane offset */
    float rel[3];  /**< UAV position minus origin */
} aoa_uav_f32;

/** Double-precision twin of ::aoa_uav_f32. */
typedef struct aoa_uav_f64 {
    double az_n[2];
    double az_b;
    double el_n[3];
    double el_b;
    double rel[3];
} aoa_uav_f64;

/**
 * Estimation state: the UAVs added so far.  Caller-owned; declare it
 * `static` on a microcontroller.  Size (tests/c/test_capacity.c checks it
 * on the host, tests/python/test_firmware_report.py on the Cortex-M4F):
 * float 40 * AOA_MAX_UAVS + 60 bytes where size_t is 4 bytes (Cortex-M),
 * + 64 where it is 8 (a 64-bit host); double 80 * AOA_MAX_UAVS + 112.
 * Fields are private: use the functions below.
 *
 * Capacity check: the layout depends on ::AOA_MAX_UAVS, so the caller and
 * the library must agree on it.  aoa_reset_f32() is a macro that hands the
 * library the caller's AOA_MAX_UAVS and sizeof(aoa_state_f32); on a
 * mismatch it returns ::AOA_ERR_CAPACITY and touches nothing but `magic`
 * (first in every layout), and every later call on that state returns
 * ::AOA_ERR_STATE.  Every call that takes a state checks `magic`,
 * `capacity` and m <= capacity before it reads a UAV, so a state that was
 * never reset, or whose fields were overwritten, is a status, never an
 * out-of-bounds access.  The one-shot CIS and MSD-WLS forms (angles and
 * directions) pass the caller's values the same way for their `work`
 * state.
 *
 * Positions are stored relative to the first UAV added (`origin`), which
 * keeps the plane offsets b small and the 3x3 solve accurate even for large
 * absolute coordinates.
 */
typedef struct aoa_state_f32 {
    uint32_t magic;               /**< set by aoa_reset_f32(); checked by
                                       every call */
    uint32_t capacity;            /**< AOA_MAX_UAVS of the library */
    size_t m;                     /**< UAVs added, <= capacity */
    float origin[3];              /**< first UAV's position */
    float dd[6];                  /**< sum of d d^T over the unit bearing
                                       directions d: xx xy xz yy yz zz
                                       (MSD-LS's N = m I - dd) */
    float rhs[3];                 /**< right-hand side A^T b = sum of
                                       rel - d (d . rel) */
    aoa_uav_f32 uav[AOA_MAX_UAVS]; /**< the UAVs added, in order */
} aoa_state_f32;

/** Double-precision twin of ::aoa_state_f32. */
typedef struct aoa_state_f64 {
    uint32_t magic;
    uint32_t capacity;
    size_t m;
    double origin[3];
    double dd[6];
    double rhs[3];
    aoa_uav_f64 uav[AOA_MAX_UAVS];
} aoa_state_f64;

/** What CIS returns. */
typedef struct aoa_cis_result_f32 {
    float position[3];  /**< estimate u_K, length unit of the input */
    float radius;       /**< mean distance of u_K to the 2M planes */
    float sigma2_paper; /**< the paper's noise estimate (eq. `sigma2`, as
                             printed), rad^2: 4 M^2 r^2 / sum d^2
                             (cos^2 el + 1) at u_K.  Inconsistent: about
                             M times too large (see docs/NOISE.md) */
    float sigma2;       /**< consistent estimate of the angle-noise
                             variance (sigma_az = sigma_el assumed), rad^2,
                             from the MSD-LS residuals v:
                             (pi/2) (S_v / D1_v)^2 * 2M / (2M - 3), with
                             S_v = sum of |residual| over the 2M planes and
                             D1_v = sum d_m (|cos el_m| + 1) */
} aoa_cis_result_f32;

/** Double-precision twin of ::aoa_cis_result_f32. */
typedef struct aoa_cis_result_f64 {
    double position[3];
    double radius;
    double sigma2_paper;
    double sigma2;
} aoa_cis_result_f64;

/**
 * What MSD-WLS returns: the position and its estimated covariance, ready
 * for a Kalman filter's measurement update.
 */
typedef struct aoa_msd_wls_result_f32 {
    float position[3];   /**< estimate after P reweighting passes */
    float covariance[6]; /**< position covariance, length unit^2, upper
                              triangle: xx xy xz yy yz zz */
    float sigma2;        /**< sigma NULL: estimated angle-noise variance,
                              rad^2 (weighted residuals / (2M - 3));
                              sigma given: the same ratio with the given
                              variances, ~1 when they are right */
} aoa_msd_wls_result_f32;

/** Double-precision twin of ::aoa_msd_wls_result_f32. */
typedef struct aoa_msd_wls_result_f64 {
    double position[3];
    double covariance[6];
    double sigma2;
} aoa_msd_wls_result_f64;

/**
 * What FDE (fault detection and exclusion) returns: the MSD-WLS fit of the
 * UAVs kept, its covariance, and which UAVs were excluded.
 */
typedef struct aoa_fde_result_f32 {
    float position[3];   /**< MSD-WLS estimate from the UAVs kept */
    float covariance[6]; /**< its covariance (given sigmas), length
                              unit^2, upper triangle: xx xy xz yy yz zz */
    float statistic;     /**< sum of the squared weighted residuals of
                              the kept UAVs' planes (chi-square with
                              2 M' - 3 degrees of freedom when the
                              sigmas are right and no bearing is faulty) */
    float threshold;     /**< the test's threshold for 2 M' - 3 degrees
                              of freedom: statistic <= threshold passed */
    unsigned n_excluded; /**< UAVs excluded, 0 .. max_exclusions */
    unsigned char excluded[AOA_MAX_UAVS]; /**< 1 for an excluded UAV, in
                              input order; entries past m are 0 */
} aoa_fde_result_f32;

/** Double-precision twin of ::aoa_fde_result_f32. */
typedef struct aoa_fde_result_f64 {
    double position[3];
    double covariance[6];
    double statistic;
    double threshold;
    unsigned n_excluded;
    unsigned char excluded[AOA_MAX_UAVS];
} aoa_fde_result_f64;

/* ------------------------------------------------------------------ */
/* Incremental API: reset, add one UAV at a time, solve.              */
/* ------------------------------------------------------------------ */

/** The caller's capacity and state size, as aoa_init_f32() takes them. */
#define AOA_CALLER_CAPACITY_F32 ((size_t)AOA_MAX_UAVS), sizeof(aoa_state_f32)
/** Double-precision twin of ::AOA_CALLER_CAPACITY_F32. */
#define AOA_CALLER_CAPACITY_F64 ((size_t)AOA_MAX_UAVS), sizeof(aoa_state_f64)

/**
 * Empty a state (float): `aoa_reset_f32(&s)`, a macro for
 * aoa_init_f32(&s, AOA_MAX_UAVS, sizeof(aoa_state_f32)) with the values the
 * caller was compiled with.  Call it once before the first aoa_add_f32().
 * @param[out] s  state to clear (not NULL)
 * @return ::AOA_OK; ::AOA_ERR_NULL (s NULL: nothing written),
 *         ::AOA_ERR_CAPACITY (the caller's AOA_MAX_UAVS or state size is
 *         not the library's: only `magic` is written, marking s invalid).
 */
#define aoa_reset_f32(s) aoa_init_f32((s), AOA_CALLER_CAPACITY_F32)

/**
 * Empty a state (double).  Double-precision twin of aoa_reset_f32().
 * @param[out] s  state to clear (not NULL)
 * @return ::AOA_OK; ::AOA_ERR_NULL, ::AOA_ERR_CAPACITY as aoa_reset_f32().
 */
#define aoa_reset_f64(s) aoa_init_f64((s), AOA_CALLER_CAPACITY_F64)

/**
 * What aoa_reset_f32() calls: empty s if capacity and size are this
 * library's ::AOA_MAX_UAVS and sizeof(aoa_state_f32).  For bindings from
 * other languages, which pass the size of the buffer they allocated.
 * @param[out] s      state to clear (not NULL)
 * @param[in] capacity  the caller's AOA_MAX_UAVS
 * @param[in] size    the caller's sizeof(aoa_state_f32)
 * @return as aoa_reset_f32().
 */
aoa_status aoa_init_f32(aoa_state_f32 *s, size_t capacity, size_t size);

/** Double-precision twin of aoa_init_f32(). */
aoa_status aoa_init_f64(aoa_state_f64 *s, size_t capacity, size_t size);

/**
 * Add one UAV's bearing to a state (float).  Costs a sine and cosine per
 * angle and about 30 multiply-adds; the normal equations are updated at once, so
 * the solves below cost O(1) (MSD-LS) or O(K m) (CIS, MSD-WLS).
 * @param[in,out] s  state (not NULL)
 * @param[in] pos    UAV position {x, y, z}, length unit (not NULL, finite)
 * @param[in] az     azimuth, rad, |az| <= 2 pi
 * @param[in] el     elevation, rad, |el| <= 2 pi
 * @return ::AOA_OK; ::AOA_ERR_NULL, ::AOA_ERR_TOO_MANY (state full),
 *         ::AOA_ERR_NONFINITE, ::AOA_ERR_RANGE, ::AOA_ERR_OVERFLOW
 *         (the offset d . (pos - origin) overflows).  On error the state is
 *         unchanged.
 */
aoa_status aoa_add_f32(aoa_state_f32 *s, const float pos[3], float az,
                       float el);

/**
 * Add one UAV's bearing to a state (double).  Double-precision twin of the
 * _f32 function above: same checks and costs as aoa_add_f32().
 * @param[in,out] s  state (not NULL)
 * @param[in] pos    UAV position {x, y, z}, length unit (not NULL, finite)
 * @param[in] az     azimuth, rad, |az| <= 2 pi
 * @param[in] el     elevation, rad, |el| <= 2 pi
 * @return ::AOA_OK; ::AOA_ERR_NULL, ::AOA_ERR_TOO_MANY (state full),
 *         ::AOA_ERR_NONFINITE, ::AOA_ERR_RANGE, ::AOA_ERR_OVERFLOW
 *         (the offset d . (pos - origin) overflows).  On error the state is
 *         unchanged.
 */
aoa_status aoa_add_f64(aoa_state_f64 *s, const double pos[3], double az,
                       double el);

/**
 * MSD-LS estimate from the UAVs in a state (float).  O(1): one 3x3 solve of
 * the normal equations aoa_add_f32() accumulated.
 * @param[in] s     state (not NULL)
 * @param[out] out  position {x, y, z}, length unit (not NULL)
 * @return ::AOA_OK; ::AOA_ERR_NULL, ::AOA_ERR_TOO_FEW,
 *         ::AOA_ERR_ILL_CONDITIONED, ::AOA_ERR_OVERFLOW.  After an error
 *         out (if not NULL) is NaN; the state is never written.
 */
aoa_status aoa_solve_msd_ls_f32(const aoa_state_f32 *s, float out[3]);

/**
 * MSD-LS estimate from the UAVs in a state (double).  Double-precision twin
 * of the _f32 function above.  O(1): one 3x3 solve of the normal equations
 * aoa_add_f64() accumulated.
 * @param[in] s     state (not NULL)
 * @param[out] out  position {x, y, z}, length unit (not NULL)
 * @return ::AOA_OK; ::AOA_ERR_NULL, ::AOA_ERR_TOO_FEW,
 *         ::AOA_ERR_ILL_CONDITIONED, ::AOA_ERR_OVERFLOW.  After an error
 *         out (if not NULL) is NaN; the state is never written.
 */
aoa_status aoa_solve_msd_ls_f64(const aoa_state_f64 *s, double out[3]);

/**
 * CIS estimate from a state (float): K fixed-point iterations
 *   r_{k+1} = (1/2M) sum_j |a_j . u_k - b_j|,
 *   u_{k+1} = N^-1 (A^T b + r_{k+1} sum_j a_j sign(a_j . u_k - b_j)),
 * with N^-1 formed once; then the radius and noise estimates at u_K.
 * K = 0 returns the start point (MSD-LS when init is NULL, bit for bit).
 * @param[in] s           state (not NULL)
 * @param[in] iterations  K, 0 .. ::AOA_MAX_ITERATIONS
 * @param[in] init        start point {x, y, z}, length unit, finite; or
 *                        NULL for MSD-LS
 * @param[out] out        result (not NULL): position and radius (length
 *                        unit), sigma2_paper and sigma2 (rad^2)
 * @return ::AOA_OK; ::AOA_ERR_NULL, ::AOA_ERR_TOO_FEW,
 *         ::AOA_ERR_ITERATIONS, ::AOA_ERR_NONFINITE (init),
 *         ::AOA_ERR_ILL_CONDITIONED, ::AOA_ERR_OVERFLOW,
 *         ::AOA_ERR_DEGENERATE (all range sums 0: every UAV at u_K).
 *         After an error every field of out (if not NULL) is NaN; the
 *         state is never written.
 */
aoa_status aoa_solve_cis_f32(const aoa_state_f32 *s, unsigned iterations,
                             const float init[3], aoa_cis_result_f32 *out);

/**
 * CIS estimate from a state (double).  Double-precision twin of the _f32
 * function above.
 * @param[in] s           state (not NULL)
 * @param[in] iterations  K, 0 .. ::AOA_MAX_ITERATIONS
 * @param[in] init        start point {x, y, z}, length unit, finite; or
 *                        NULL for MSD-LS
 * @param[out] out        result (not NULL): position and radius (length
 *                        unit), sigma2_paper and sigma2 (rad^2)
 * @return ::AOA_OK; ::AOA_ERR_NULL, ::AOA_ERR_TOO_FEW,
 *         ::AOA_ERR_ITERATIONS, ::AOA_ERR_NONFINITE (init),
 *         ::AOA_ERR_ILL_CONDITIONED, ::AOA_ERR_OVERFLOW,
 *         ::AOA_ERR_DEGENERATE (all range sums 0: every UAV at u_K).
 *         After an error every field of out (if not NULL) is NaN; the
 *         state is never written.
 */
aoa_status aoa_solve_cis_f64(const aoa_state_f64 *s, unsigned iterations,
                             const double init[3], aoa_cis_result_f64 *out);

/**
 * MSD-WLS estimate from a state (float): MSD-LS reweighted by the planes'
 * expected error.  A bearing error n moves a plane by about n times the
 * range: the horizontal range h for the azimuth plane, the 3-D range d for
 * the elevation plane.  Each pass weights the planes by 1 / (sigma_az^2
 * h^2) and 1 / (sigma_el^2 d^2), ranges taken from the previous estimate
 * (MSD-LS for the first pass), and solves the weighted 3x3 normal equations
 * in closed form.  P = 0 returns MSD-LS (bit for bit) with its covariance;
 * P = 1 or 2 reaches the Cramer-Rao bound at low noise
 * (docs/REPRODUCTION.md).
 *
 * Covariance = s2 * N_w^-1, N_w the weighted normal matrix of the last
 * pass (weights from estimate P-1, or from MSD-LS when P = 0) and
 * s2 = sum_j w_j e_j^2 / (2M - 3) over the residuals e_j at the weighted
 * solution (the returned position when P >= 1; for P = 0 the weighted step
 * from MSD-LS) when sigma is NULL, or s2 = 1 with the given sigmas.  For
 * P = 0 the covariance is the sandwich N^-1 A^T W^-1 A N^-1 of the
 * unweighted fit.
 *
 * With ::AOA_OK the covariance is finite, symmetric and positive definite
 * with a margin: its correlation matrix R = D^-1 C D^-1 (D^2 = diag C)
 * minus ::AOA_RCOND_MIN_F32 / _F64 times I has an L D L^T with positive
 * pivots in the working precision, which proves lambda_min(R) > 8.5e-6
 * (float) / 1e-10 (double): a Cholesky of it in double (a float result
 * converted) or in float succeeds.  Otherwise ::AOA_ERR_ILL_CONDITIONED
 * (indefinite or nearly so: rounding beats a nearly singular geometry,
 * mostly the P = 0 sandwich) or, when a variance is below the smallest
 * normal number (FLT_MIN / DBL_MIN, 0 included: a scene too small for the
 * type, or sigma2 = 0 from an exact fit), ::AOA_ERR_DEGENERATE.
 * @param[in] s       state (not NULL)
 * @param[in] passes  P, 0 .. ::AOA_MAX_PASSES
 * @param[in] sigma   {sigma_az, sigma_el}, rad, each > 0 with a square
 *                    that is a normal finite number of the type (>=
 *                    FLT_MIN / DBL_MIN: sigma in [2^-63, 1.8446743e19]
 *                    in float, [2^-511, 1.3407807929942596e154] in
 *                    double), else ::AOA_ERR_SIGMA; or NULL: unknown and
 *                    equal (estimated from the residuals)
 * @param[out] out    result (not NULL): position (length unit), covariance
 *                    (length unit^2), sigma2 (rad^2; a ratio ~1 when sigma
 *                    is given)
 * @return ::AOA_OK; ::AOA_ERR_NULL, ::AOA_ERR_TOO_FEW,
 *         ::AOA_ERR_ITERATIONS (P too large), ::AOA_ERR_SIGMA,
 *         ::AOA_ERR_ILL_CONDITIONED (also when the covariance is not
 *         safely positive definite), ::AOA_ERR_DEGENERATE (an estimate on
 *         a UAV, or the covariance underflows), ::AOA_ERR_OVERFLOW (also
 *         when a plane variance sigma^2 h^2 or sigma^2 d^2 overflows the
 *         type: a large sigma times a large range).
 *         After an error every field of out (if not NULL) is NaN; the
 *         state is never written.
 */
aoa_status aoa_solve_msd_wls_f32(const aoa_state_f32 *s, unsigned passes,
                                 const float sigma[2],
                                 aoa_msd_wls_result_f32 *out);

/**
 * MSD-WLS estimate from a state (double).  Double-precision twin of the
 * _f32 function above.
 * @param[in] s       state (not NULL)
 * @param[in] passes  P, 0 .. ::AOA_MAX_PASSES
 * @param[in] sigma   {sigma_az, sigma_el}, rad, each > 0 with a square
 *                    that is a normal finite number of the type (>=
 *                    FLT_MIN / DBL_MIN: sigma in [2^-63, 1.8446743e19]
 *                    in float, [2^-511, 1.3407807929942596e154] in
 *                    double), else ::AOA_ERR_SIGMA; or NULL: unknown and
 *                    equal (estimated from the residuals)
 * @param[out] out    result (not NULL): position (length unit), covariance
 *                    (length unit^2), sigma2 (rad^2; a ratio ~1 when sigma
 *                    is given)
 * @return ::AOA_OK; ::AOA_ERR_NULL, ::AOA_ERR_TOO_FEW,
 *         ::AOA_ERR_ITERATIONS (P too large), ::AOA_ERR_SIGMA,
 *         ::AOA_ERR_ILL_CONDITIONED (also when the covariance is not
 *         safely positive definite), ::AOA_ERR_DEGENERATE (an estimate on
 *         a UAV, or the covariance underflows), ::AOA_ERR_OVERFLOW (also
 *         when a plane variance sigma^2 h^2 or sigma^2 d^2 overflows the
 *         type: a large sigma times a large range).
 *         After an error every field of out (if not NULL) is NaN; the
 *         state is never written.
 */
aoa_status aoa_solve_msd_wls_f64(const aoa_state_f64 *s, unsigned passes,
                                 const double sigma[2],
                                 aoa_msd_wls_result_f64 *out);

/* ------------------------------------------------------------------ */
/* One-shot API over arrays (what the Python wrapper calls).          */
/* ------------------------------------------------------------------ */

/**
 * MSD-LS over arrays (float).  Needs no state: the normal
 * equations are summed on the fly.  Same bits as reset + add each UAV +
 * aoa_solve_msd_ls_f32().
 * @param[in] pos    m UAV positions {x, y, z}, length unit (not NULL)
 * @param[in] az     m azimuths, rad, |az| <= 2 pi (not NULL)
 * @param[in] el     m elevations, rad, |el| <= 2 pi (not NULL)
 * @param[in] m      UAV count, ::AOA_MIN_UAVS .. ::AOA_MAX_UAVS
 * @param[out] out   position {x, y, z}, length unit (not NULL)
 * @return ::AOA_OK; ::AOA_ERR_NULL, ::AOA_ERR_TOO_FEW, ::AOA_ERR_TOO_MANY
 *         (checked in that order), then the first failing UAV's
 *         ::AOA_ERR_NONFINITE, ::AOA_ERR_RANGE or ::AOA_ERR_OVERFLOW, then
 *         ::AOA_ERR_ILL_CONDITIONED, ::AOA_ERR_OVERFLOW.  After an error out
 *         (if not NULL) is NaN.
 */
aoa_status aoa_msd_ls_f32(const float pos[][3], const float az[],
                          const float el[], size_t m, float out[3]);

/**
 * MSD-LS over arrays (double).  Double-precision twin of the _f32 function
 * above.  Needs no state: the normal equations are summed on the fly.  Same
 * bits as reset + add each UAV + aoa_solve_msd_ls_f64().
 * @param[in] pos    m UAV positions {x, y, z}, length unit (not NULL)
 * @param[in] az     m azimuths, rad, |az| <= 2 pi (not NULL)
 * @param[in] el     m elevations, rad, |el| <= 2 pi (not NULL)
 * @param[in] m      UAV count, ::AOA_MIN_UAVS .. ::AOA_MAX_UAVS
 * @param[out] out   position {x, y, z}, length unit (not NULL)
 * @return ::AOA_OK; ::AOA_ERR_NULL, ::AOA_ERR_TOO_FEW, ::AOA_ERR_TOO_MANY
 *         (checked in that order), then the first failing UAV's
 *         ::AOA_ERR_NONFINITE, ::AOA_ERR_RANGE or ::AOA_ERR_OVERFLOW, then
 *         ::AOA_ERR_ILL_CONDITIONED, ::AOA_ERR_OVERFLOW.  After an error out
 *         (if not NULL) is NaN.
 */
aoa_status aoa_msd_ls_f64(const double pos[][3], const double az[],
                          const double el[], size_t m, double out[3]);

/**
 * CIS over arrays (float): reset + add each UAV +
 * aoa_solve_cis_f32(), into `work`, scratch the caller owns (declare it
 * static on a microcontroller; its previous contents do not matter).
 * @param[in] pos    m UAV positions {x, y, z}, length unit (not NULL)
 * @param[in] az     m azimuths, rad, |az| <= 2 pi (not NULL)
 * @param[in] el     m elevations, rad, |el| <= 2 pi (not NULL)
 * @param[in] m      UAV count, ::AOA_MIN_UAVS .. ::AOA_MAX_UAVS
 * @param[in] iterations  K, as aoa_solve_cis_f32()
 * @param[in] init   start point or NULL (MSD-LS), as aoa_solve_cis_f32()
 * @param[out] work  scratch state (not NULL); holds the m UAVs on success,
 *                   unspecified after an error
 * @param[out] out   result (not NULL), as aoa_solve_cis_f32()
 * @return as aoa_msd_ls_f32() for the arrays (work or out NULL:
 *         ::AOA_ERR_NULL), then as aoa_solve_cis_f32().  After an error
 *         every field of out (if not NULL) is NaN.
 */
#define aoa_cis_f32(pos, az, el, m, iterations, init, work, out)              \
    aoa_cis_sized_f32((pos), (az), (el), (m), (iterations), (init), (work),    \
                      (out), AOA_CALLER_CAPACITY_F32)

/** What aoa_cis_f32() calls, with the caller's AOA_MAX_UAVS and
 * sizeof(aoa_state_f32) last (as aoa_init_f32()): a mismatch is
 * ::AOA_ERR_CAPACITY, checked after the arrays and before work is
 * written. */
aoa_status aoa_cis_sized_f32(const float pos[][3], const float az[],
                             const float el[], size_t m, unsigned iterations,
                             const float init[3], aoa_state_f32 *work,
                             aoa_cis_result_f32 *out, size_t capacity,
                             size_t size);

/**
 * CIS over arrays (double).  Double-precision twin of the _f32 function
 * above: reset + add each UAV + aoa_solve_cis_f64(), into `work`, scratch
 * the caller owns (declare it static on a microcontroller; its previous
 * contents do not matter).
 * @param[in] pos    m UAV positions {x, y, z}, length unit (not NULL)
 * @param[in] az     m azimuths, rad, |az| <= 2 pi (not NULL)
 * @param[in] el     m elevations, rad, |el| <= 2 pi (not NULL)
 * @param[in] m      UAV count, ::AOA_MIN_UAVS .. ::AOA_MAX_UAVS
 * @param[in] iterations  K, as aoa_solve_cis_f64()
 * @param[in] init   start point or NULL (MSD-LS), as aoa_solve_cis_f64()
 * @param[out] work  scratch state (not NULL); holds the m UAVs on success,
 *                   unspecified after an error
 * @param[out] out   result (not NULL), as aoa_solve_cis_f64()
 * @return as aoa_msd_ls_f64() for the arrays (work or out NULL:
 *         ::AOA_ERR_NULL), then as aoa_solve_cis_f64().  After an error
 *         every field of out (if not NULL) is NaN.
 */
#define aoa_cis_f64(pos, az, el, m, iterations, init, work, out)              \
    aoa_cis_sized_f64((pos), (az), (el), (m), (iterations), (init), (work),    \
                      (out), AOA_CALLER_CAPACITY_F64)

/** What aoa_cis_f64() calls, with the caller's AOA_MAX_UAVS and
 * sizeof(aoa_state_f64) last (as aoa_init_f64()): a mismatch is
 * ::AOA_ERR_CAPACITY, checked after the arrays and before work is
 * written. */
aoa_status aoa_cis_sized_f64(const double pos[][3], const double az[],
                             const double el[], size_t m, unsigned iterations,
                             const double init[3], aoa_state_f64 *work,
                             aoa_cis_result_f64 *out, size_t capacity,
                             size_t size);

/**
 * MSD-WLS over arrays (float): reset + add each UAV +
 * aoa_solve_msd_wls_f32(), into `work`, scratch the caller owns.
 * @param[in] pos    m UAV positions {x, y, z}, length unit (not NULL)
 * @param[in] az     m azimuths, rad, |az| <= 2 pi (not NULL)
 * @param[in] el     m elevations, rad, |el| <= 2 pi (not NULL)
 * @param[in] m      UAV count, ::AOA_MIN_UAVS .. ::AOA_MAX_UAVS
 * @param[in] passes  P, as aoa_solve_msd_wls_f32()
 * @param[in] sigma   {sigma_az, sigma_el} in rad or NULL, as
 *                    aoa_solve_msd_wls_f32()
 * @param[out] work   scratch state (not NULL); holds the m UAVs on
 *                    success, unspecified after an error
 * @param[out] out    result (not NULL), as aoa_solve_msd_wls_f32()
 * @return as aoa_msd_ls_f32() for the arrays (work or out NULL:
 *         ::AOA_ERR_NULL), then as aoa_solve_msd_wls_f32().  After an
 *         error every field of out (if not NULL) is NaN.
 */
#define aoa_msd_wls_f32(pos, az, el, m, passes, sigma, work, out)             \
    aoa_msd_wls_sized_f32((pos), (az), (el), (m), (passes), (sigma), (work),   \
                          (out), AOA_CALLER_CAPACITY_F32)

/** What aoa_msd_wls_f32() calls, with the caller's capacity and state size
 * last, as aoa_cis_sized_f32(). */
aoa_status aoa_msd_wls_sized_f32(const float pos[][3], const float az[],
                                 const float el[], size_t m, unsigned passes,
                                 const float sigma[2], aoa_state_f32 *work,
                                 aoa_msd_wls_result_f32 *out,
                                 size_t capacity, size_t size);

/**
 * MSD-WLS over arrays (double).  Double-precision twin of the _f32 function
 * above: reset + add each UAV + aoa_solve_msd_wls_f64(), into `work`,
 * scratch the caller owns.
 * @param[in] pos    m UAV positions {x, y, z}, length unit (not NULL)
 * @param[in] az     m azimuths, rad, |az| <= 2 pi (not NULL)
 * @param[in] el     m elevations, rad, |el| <= 2 pi (not NULL)
 * @param[in] m      UAV count, ::AOA_MIN_UAVS .. ::AOA_MAX_UAVS
 * @param[in] passes  P, as aoa_solve_msd_wls_f64()
 * @param[in] sigma   {sigma_az, sigma_el} in rad or NULL, as
 *                    aoa_solve_msd_wls_f64()
 * @param[out] work   scratch state (not NULL); holds the m UAVs on
 *                    success, unspecified after an error
 * @param[out] out    result (not NULL), as aoa_solve_msd_wls_f64()
 * @return as aoa_msd_ls_f64() for the arrays (work or out NULL:
 *         ::AOA_ERR_NULL), then as aoa_solve_msd_wls_f64().  After an
 *         error every field of out (if not NULL) is NaN.
 */
#define aoa_msd_wls_f64(pos, az, el, m, passes, sigma, work, out)             \
    aoa_msd_wls_sized_f64((pos), (az), (el), (m), (passes), (sigma), (work),   \
                          (out), AOA_CALLER_CAPACITY_F64)

/** What aoa_msd_wls_f64() calls, with the caller's capacity and state size
 * last, as aoa_cis_sized_f64(). */
aoa_status aoa_msd_wls_sized_f64(const double pos[][3], const double az[],
                                 const double el[], size_t m, unsigned passes,
                                 const double sigma[2], aoa_state_f64 *work,
                                 aoa_msd_wls_result_f64 *out,
                                 size_t capacity, size_t size);

/* ------------------------------------------------------------------ */
/* Direction-vector input (instead of azimuth/elevation).             */
/* ------------------------------------------------------------------ */

/*
 * Many AOA front ends (interferometers, antenna arrays) deliver a bearing
 * as a direction vector v = {v_x, v_y, v_z} in the frame of the positions.
 * These entry points take it as is: any non-zero length (normalised inside:
 * u = v / |v|), either sense (toward or away from the source: the same
 * planes), no trigonometry.  The planes follow from u: cos el = h =
 * |(u_x, u_y)|, sin el = u_z, cos az = u_x / h, sin az = u_y / h; a
 * vertical vector (h^2 below the smallest normal number, h = 0 included)
 * gets azimuth 0.  The vector with angles (az, el) is
 * {cos el cos az, cos el sin az, sin el}: given that, the results equal
 * the angle forms' to rounding (not bit for bit: no sine is computed).
 *
 * Accepted: finite components with |v|^2 a normal number of the precision,
 * that is |v| in about [1.1e-19, 1.8e19] (float) or [1.5e-154, 1.3e154]
 * (double).  Outside: ::AOA_ERR_DIRECTION (zero vector included); NaN or
 * infinity in a component: ::AOA_ERR_NONFINITE.  Per UAV the checks come
 * in the order NONFINITE (position or vector), DIRECTION, OVERFLOW, and
 * the first failing UAV decides, as for angles.
 *
 * A state may mix UAVs added by aoa_add_*() and aoa_add_dir_*(); the
 * solves (aoa_solve_msd_ls_*() etc.) do not care how a UAV came in.
 */

/**
 * Add one UAV's bearing, given as a direction vector, to a state (float).
 * As aoa_add_f32() with the bearing from dir: about 20 multiply-adds, two
 * square roots and five divisions, no sine.
 * @param[in,out] s  state (not NULL)
 * @param[in] pos    UAV position {x, y, z}, length unit (not NULL, finite)
 * @param[in] dir    bearing direction {x, y, z}, any non-zero length
 *                   (not NULL, finite)
 * @return ::AOA_OK; ::AOA_ERR_NULL, ::AOA_ERR_TOO_MANY (state full),
 *         ::AOA_ERR_NONFINITE, ::AOA_ERR_DIRECTION, ::AOA_ERR_OVERFLOW
 *         (the offset d . (pos - origin) overflows).  On error the state is
 *         unchanged.
 */
aoa_status aoa_add_dir_f32(aoa_state_f32 *s, const float pos[3],
                           const float dir[3]);

/**
 * Add one UAV's bearing, given as a direction vector, to a state (double).
 * Double-precision twin of aoa_add_dir_f32().
 * @param[in,out] s  state (not NULL)
 * @param[in] pos    UAV position {x, y, z}, length unit (not NULL, finite)
 * @param[in] dir    bearing direction {x, y, z}, any non-zero length
 *                   (not NULL, finite)
 * @return ::AOA_OK; ::AOA_ERR_NULL, ::AOA_ERR_TOO_MANY (state full),
 *         ::AOA_ERR_NONFINITE, ::AOA_ERR_DIRECTION, ::AOA_ERR_OVERFLOW.  On
 *         error the state is unchanged.
 */
aoa_status aoa_add_dir_f64(aoa_state_f64 *s, const double pos[3],
                           const double dir[3]);

/**
 * MSD-LS over arrays of positions and direction vectors (float).  Needs no
 * state; no plane is formed (the normal equations need only the unit
 * directions): per UAV one square root, three divisions and about 25
 * multiply-adds.  Same bits as reset + aoa_add_dir_f32() each UAV +
 * aoa_solve_msd_ls_f32().
 * @param[in] pos    m UAV positions {x, y, z}, length unit (not NULL)
 * @param[in] dir    m bearing directions {x, y, z}, any non-zero length
 *                   (not NULL)
 * @param[in] m      UAV count, ::AOA_MIN_UAVS .. ::AOA_MAX_UAVS
 * @param[out] out   position {x, y, z}, length unit (not NULL)
 * @return ::AOA_OK; ::AOA_ERR_NULL, ::AOA_ERR_TOO_FEW, ::AOA_ERR_TOO_MANY
 *         (checked in that order), then the first failing UAV's
 *         ::AOA_ERR_NONFINITE, ::AOA_ERR_DIRECTION or ::AOA_ERR_OVERFLOW,
 *         then ::AOA_ERR_ILL_CONDITIONED, ::AOA_ERR_OVERFLOW.  After an
 *         error out (if not NULL) is NaN.
 */
aoa_status aoa_msd_ls_dir_f32(const float pos[][3], const float dir[][3],
                              size_t m, float out[3]);

/**
 * MSD-LS over arrays of positions and direction vectors (double).
 * Double-precision twin of aoa_msd_ls_dir_f32(); same bits as reset +
 * aoa_add_dir_f64() each UAV + aoa_solve_msd_ls_f64().
 * @param[in] pos    m UAV positions {x, y, z}, length unit (not NULL)
 * @param[in] dir    m bearing directions {x, y, z}, any non-zero length
 *                   (not NULL)
 * @param[in] m      UAV count, ::AOA_MIN_UAVS .. ::AOA_MAX_UAVS
 * @param[out] out   position {x, y, z}, length unit (not NULL)
 * @return as aoa_msd_ls_dir_f32().  After an error out (if not NULL) is
 *         NaN.
 */
aoa_status aoa_msd_ls_dir_f64(const double pos[][3], const double dir[][3],
                              size_t m, double out[3]);

/**
 * CIS over arrays of positions and direction vectors (float): reset +
 * aoa_add_dir_f32() each UAV + aoa_solve_cis_f32(), into `work`, scratch
 * the caller owns (its previous contents do not matter).
 * @param[in] pos    m UAV positions {x, y, z}, length unit (not NULL)
 * @param[in] dir    m bearing directions {x, y, z}, any non-zero length
 *                   (not NULL)
 * @param[in] m      UAV count, ::AOA_MIN_UAVS .. ::AOA_MAX_UAVS
 * @param[in] iterations  K, as aoa_solve_cis_f32()
 * @param[in] init   start point or NULL (MSD-LS), as aoa_solve_cis_f32()
 * @param[out] work  scratch state (not NULL); holds the m UAVs on success,
 *                   unspecified after an error
 * @param[out] out   result (not NULL), as aoa_solve_cis_f32()
 * @return as aoa_msd_ls_dir_f32() for the arrays (work or out NULL:
 *         ::AOA_ERR_NULL), then as aoa_solve_cis_f32().  After an error
 *         every field of out (if not NULL) is NaN.
 */
#define aoa_cis_dir_f32(pos, dir, m, iterations, init, work, out)            \
    aoa_cis_dir_sized_f32((pos), (dir), (m), (iterations), (init), (work),   \
                          (out), AOA_CALLER_CAPACITY_F32)

/** What aoa_cis_dir_f32() calls, with the caller's capacity and state size
 * last, as aoa_cis_sized_f32(). */
aoa_status aoa_cis_dir_sized_f32(const float pos[][3], const float dir[][3],
                                 size_t m, unsigned iterations,
                                 const float init[3], aoa_state_f32 *work,
                                 aoa_cis_result_f32 *out, size_t capacity,
                                 size_t size);

/**
 * CIS over arrays of positions and direction vectors (double).
 * Double-precision twin of aoa_cis_dir_f32().
 * @param[in] pos    m UAV positions {x, y, z}, length unit (not NULL)
 * @param[in] dir    m bearing directions {x, y, z}, any non-zero length
 *                   (not NULL)
 * @param[in] m      UAV count, ::AOA_MIN_UAVS .. ::AOA_MAX_UAVS
 * @param[in] iterations  K, as aoa_solve_cis_f64()
 * @param[in] init   start point or NULL (MSD-LS), as aoa_solve_cis_f64()
 * @param[out] work  scratch state (not NULL); holds the m UAVs on success,
 *                   unspecified after an error
 * @param[out] out   result (not NULL), as aoa_solve_cis_f64()
 * @return as aoa_cis_dir_f32().  After an error every field of out (if
 *         not NULL) is NaN.
 */
#define aoa_cis_dir_f64(pos, dir, m, iterations, init, work, out)            \
    aoa_cis_dir_sized_f64((pos), (dir), (m), (iterations), (init), (work),   \
                          (out), AOA_CALLER_CAPACITY_F64)

/** What aoa_cis_dir_f64() calls, with the caller's capacity and state size
 * last, as aoa_cis_sized_f64(). */
aoa_status aoa_cis_dir_sized_f64(const double pos[][3], const double dir[][3],
                                 size_t m, unsigned iterations,
                                 const double init[3], aoa_state_f64 *work,
                                 aoa_cis_result_f64 *out, size_t capacity,
                                 size_t size);

/**
 * MSD-WLS over arrays of positions and direction vectors (float): reset +
 * aoa_add_dir_f32() each UAV + aoa_solve_msd_wls_f32(), into `work`,
 * scratch the caller owns.
 * @param[in] pos     m UAV positions {x, y, z}, length unit (not NULL)
 * @param[in] dir     m bearing directions {x, y, z}, any non-zero length
 *                    (not NULL)
 * @param[in] m       UAV count, ::AOA_MIN_UAVS .. ::AOA_MAX_UAVS
 * @param[in] passes  P, as aoa_solve_msd_wls_f32()
 * @param[in] sigma   {sigma_az, sigma_el} in rad or NULL, as
 *                    aoa_solve_msd_wls_f32() (the angular errors of the
 *                    direction, in azimuth and elevation)
 * @param[out] work   scratch state (not NULL); holds the m UAVs on
 *                    success, unspecified after an error
 * @param[out] out    result (not NULL), as aoa_solve_msd_wls_f32()
 * @return as aoa_msd_ls_dir_f32() for the arrays (work or out NULL:
 *         ::AOA_ERR_NULL), then as aoa_solve_msd_wls_f32().  After an
 *         error every field of out (if not NULL) is NaN.
 */
#define aoa_msd_wls_dir_f32(pos, dir, m, passes, sigma, work, out)           \
    aoa_msd_wls_dir_sized_f32((pos), (dir), (m), (passes), (sigma), (work),  \
                              (out), AOA_CALLER_CAPACITY_F32)

/** What aoa_msd_wls_dir_f32() calls, with the caller's capacity and state
 * size last, as aoa_cis_sized_f32(). */
aoa_status aoa_msd_wls_dir_sized_f32(const float pos[][3],
                                     const float dir[][3], size_t m,
                                     unsigned passes, const float sigma[2],
                                     aoa_state_f32 *work,
                                     aoa_msd_wls_result_f32 *out,
                                     size_t capacity, size_t size);

/**
 * MSD-WLS over arrays of positions and direction vectors (double).
 * Double-precision twin of aoa_msd_wls_dir_f32().
 * @param[in] pos     m UAV positions {x, y, z}, length unit (not NULL)
 * @param[in] dir     m bearing directions {x, y, z}, any non-zero length
 *                    (not NULL)
 * @param[in] m       UAV count, ::AOA_MIN_UAVS .. ::AOA_MAX_UAVS
 * @param[in] passes  P, as aoa_solve_msd_wls_f64()
 * @param[in] sigma   {sigma_az, sigma_el} in rad or NULL, as
 *                    aoa_solve_msd_wls_f64()
 * @param[out] work   scratch state (not NULL); holds the m UAVs on
 *                    success, unspecified after an error
 * @param[out] out    result (not NULL), as aoa_solve_msd_wls_f64()
 * @return as aoa_msd_wls_dir_f32().  After an error every field of out
 *         (if not NULL) is NaN.
 */
#define aoa_msd_wls_dir_f64(pos, dir, m, passes, sigma, work, out)           \
    aoa_msd_wls_dir_sized_f64((pos), (dir), (m), (passes), (sigma), (work),  \
                              (out), AOA_CALLER_CAPACITY_F64)

/** What aoa_msd_wls_dir_f64() calls, with the caller's capacity and state
 * size last, as aoa_cis_sized_f64(). */
aoa_status aoa_msd_wls_dir_sized_f64(const double pos[][3],
                                     const double dir[][3], size_t m,
                                     unsigned passes, const double sigma[2],
                                     aoa_state_f64 *work,
                                     aoa_msd_wls_result_f64 *out,
                                     size_t capacity, size_t size);

/* ------------------------------------------------------------------ */
/* Per-UAV noise, UAV position error, fault detection and exclusion.  */
/* ------------------------------------------------------------------ */

/**
 * MSD-WLS with per-UAV noise (float): as aoa_solve_msd_wls_f32(), with
 * UAV i's planes weighted by 1 / (sigma[i][0]^2 h^2 + s_i^2) (azimuth) and
 * 1 / (sigma[i][1]^2 d^2 + s_i^2) (elevation), s_i = pos_sigma[i] the
 * standard deviation of UAV i's position per axis (a position error of s
 * moves each plane by about s).  The covariance is N_w^-1 of those
 * weights.  sigma all equal and pos_sigma NULL: the same bits as
 * aoa_solve_msd_wls_f32() with that pair.
 * @param[in] s          state (not NULL)
 * @param[in] passes     P, 0 .. ::AOA_MAX_PASSES
 * @param[in] sigma      s->m pairs {sigma_az, sigma_el}, rad, each as
 *                       aoa_solve_msd_wls_f32()'s sigma (> 0, square
 *                       normal and finite); or NULL (unknown and equal,
 *                       estimated; then pos_sigma must be NULL)
 * @param[in] pos_sigma  s->m position sigmas, length unit, each 0 (exact)
 *                       or > 0 with a normal finite square, like sigma;
 *                       or NULL (exact positions).  A plane variance
 *                       sigma^2 range^2 + pos_sigma^2 that overflows the
 *                       type is ::AOA_ERR_OVERFLOW
 * @param[out] out       result (not NULL), as aoa_solve_msd_wls_f32()
 * @return as aoa_solve_msd_wls_f32(); ::AOA_ERR_SIGMA also for a bad
 *         pos_sigma or pos_sigma without sigma.
 */
aoa_status aoa_solve_msd_wls_uav_f32(const aoa_state_f32 *s, unsigned passes,
                                     const float sigma[][2],
                                     const float pos_sigma[],
                                     aoa_msd_wls_result_f32 *out);

/** Double-precision twin of aoa_solve_msd_wls_uav_f32(). */
aoa_status aoa_solve_msd_wls_uav_f64(const aoa_state_f64 *s, unsigned passes,
                                     const double sigma[][2],
                                     const double pos_sigma[],
                                     aoa_msd_wls_result_f64 *out);

/**
 * MSD-WLS with per-UAV noise over arrays (float): reset + add each UAV +
 * aoa_solve_msd_wls_uav_f32(), into `work`.
 * @return as aoa_msd_wls_f32() for the arrays, then as
 *         aoa_solve_msd_wls_uav_f32().
 */
#define aoa_msd_wls_uav_f32(pos, az, el, m, passes, sigma, pos_sigma, work, \
                            out)                                           \
    aoa_msd_wls_uav_sized_f32((pos), (az), (el), (m), (passes), (sigma),    \
                              (pos_sigma), (work), (out),                  \
                              AOA_CALLER_CAPACITY_F32)

/** What aoa_msd_wls_uav_f32() calls, with the caller's capacity and state
 * size last, as aoa_cis_sized_f32(). */
aoa_status aoa_msd_wls_uav_sized_f32(const float pos[][3], const float az[],
                                     const float el[], size_t m,
                                     unsigned passes, const float sigma[][2],
                                     const float pos_sigma[],
                                     aoa_state_f32 *work,
                                     aoa_msd_wls_result_f32 *out,
                                     size_t capacity, size_t size);

/** Double-precision twin of aoa_msd_wls_uav_f32(). */
#define aoa_msd_wls_uav_f64(pos, az, el, m, passes, sigma, pos_sigma, work, \
                            out)                                           \
    aoa_msd_wls_uav_sized_f64((pos), (az), (el), (m), (passes), (sigma),    \
                              (pos_sigma), (work), (out),                  \
                              AOA_CALLER_CAPACITY_F64)

/** What aoa_msd_wls_uav_f64() calls, as aoa_msd_wls_uav_sized_f32(). */
aoa_status aoa_msd_wls_uav_sized_f64(const double pos[][3], const double az[],
                                     const double el[], size_t m,
                                     unsigned passes,
                                     const double sigma[][2],
                                     const double pos_sigma[],
                                     aoa_state_f64 *work,
                                     aoa_msd_wls_result_f64 *out,
                                     size_t capacity, size_t size);

/**
 * Fault detection and exclusion (float), receiver-autonomous-integrity
 * style.  Fit MSD-WLS (P passes, per-UAV sigmas) to the M' UAVs kept
 * (first all M); test statistic T = sum of the squared weighted residuals
 * against the chi-square quantile for 2 M' - 3 degrees of freedom at
 * false-alarm probability pfa.  While T > threshold and fewer than
 * max_exclusions UAVs are excluded: exclude the UAV whose removal reduces
 * T most (both of its planes; each candidate is a rank-2 downdate of the
 * weighted normal equations, T' = T - e_i^T S_i^-1 e_i, O(1) a UAV), solve
 * the downdated equations, then refit from there (P passes).
 * Fixed worst-case time: at most (1 + E) fits and E candidate scans.
 *
 * The threshold for k = 2 M' - 3 degrees of freedom (odd): exact for
 * k = 1 (z1^2, z1 the normal quantile of 1 - pfa/2), else Wilson-Hilferty,
 * k (1 - 2/(9k) + z sqrt(2/(9k)))^3 with z the normal quantile of 1 - pfa;
 * the quantiles by Acklam's rational approximation (relative error
 * < 1.2e-9), its logarithm computed in the library (no libm).  Against
 * the exact chi-square quantile for 1e-6 <= pfa <= 0.5 (measured in
 * tests/python/test_fde.py): k = 1 within 3e-4 (float) / 1e-8 (double),
 * k = 3 within 7 %, k >= 5 within 4.6 %, k >= 37 (M' >= 20) within
 * 0.6 %.
 *
 * @param[in] s               state (not NULL)
 * @param[in] passes          P, 1 .. ::AOA_MAX_PASSES
 * @param[in] sigma           s->m pairs {sigma_az, sigma_el}, rad, as
 *                            aoa_solve_msd_wls_uav_f32() (> 0, square
 *                            normal and finite; not NULL: the test needs
 *                            them)
 * @param[in] pos_sigma       s->m position sigmas or NULL, as
 *                            aoa_solve_msd_wls_uav_f32()
 * @param[in] max_exclusions  E, 0 .. min(M - 2, ::AOA_FDE_MAX_EXCLUSIONS)
 * @param[in] pfa             false-alarm probability, in (0, 1)
 * @param[out] out            result (not NULL)
 * @return ::AOA_OK (the test passed, after out->n_excluded exclusions);
 *         ::AOA_ERR_NULL, ::AOA_ERR_TOO_FEW, ::AOA_ERR_ITERATIONS (P = 0
 *         or too large), ::AOA_ERR_EXCLUSIONS, ::AOA_ERR_PFA,
 *         ::AOA_ERR_SIGMA, then the fit's errors as
 *         aoa_solve_msd_wls_f32(), ::AOA_ERR_UNTRUSTED (still failing
 *         after E exclusions, or no UAV can be removed).  After an error
 *         every float of out (if not NULL) is NaN, n_excluded 0 and
 *         excluded all 0.  A macro: out->excluded has the caller's
 *         ::AOA_MAX_UAVS entries, so the caller's capacity goes along
 *         (a mismatch: ::AOA_ERR_CAPACITY first, excluded untouched).
 */
#define aoa_solve_fde_f32(s, passes, sigma, pos_sigma, max_exclusions, pfa, \
                          out)                                             \
    aoa_solve_fde_sized_f32((s), (passes), (sigma), (pos_sigma),            \
                            (max_exclusions), (pfa), (out),                 \
                            AOA_CALLER_CAPACITY_F32)

/** What aoa_solve_fde_f32() calls, with the caller's capacity and state
 * size last. */
aoa_status aoa_solve_fde_sized_f32(const aoa_state_f32 *s, unsigned passes,
                                   const float sigma[][2],
                                   const float pos_sigma[],
                                   unsigned max_exclusions, float pfa,
                                   aoa_fde_result_f32 *out, size_t capacity,
                                   size_t size);

/** Double-precision twin of aoa_solve_fde_f32(). */
#define aoa_solve_fde_f64(s, passes, sigma, pos_sigma, max_exclusions, pfa, \
                          out)                                             \
    aoa_solve_fde_sized_f64((s), (passes), (sigma), (pos_sigma),            \
                            (max_exclusions), (pfa), (out),                 \
                            AOA_CALLER_CAPACITY_F64)

/** What aoa_solve_fde_f64() calls, as aoa_solve_fde_sized_f32(). */
aoa_status aoa_solve_fde_sized_f64(const aoa_state_f64 *s, unsigned passes,
                                   const double sigma[][2],
                                   const double pos_sigma[],
                                   unsigned max_exclusions, double pfa,
                                   aoa_fde_result_f64 *out, size_t capacity,
                                   size_t size);

/**
 * FDE over arrays (float): reset + add each UAV + aoa_solve_fde_f32(),
 * into `work`.
 * @return as aoa_msd_wls_f32() for the arrays, then as
 *         aoa_solve_fde_f32().
 */
#define aoa_fde_f32(pos, az, el, m, passes, sigma, pos_sigma,             \
                    max_exclusions, pfa, work, out)                        \
    aoa_fde_sized_f32((pos), (az), (el), (m), (passes), (sigma),            \
                      (pos_sigma), (max_exclusions), (pfa), (work), (out),  \
                      AOA_CALLER_CAPACITY_F32)

/** What aoa_fde_f32() calls, with the caller's capacity and state size
 * last, as aoa_cis_sized_f32(). */
aoa_status aoa_fde_sized_f32(const float pos[][3], const float az[],
                             const float el[], size_t m, unsigned passes,
                             const float sigma[][2], const float pos_sigma[],
                             unsigned max_exclusions, float pfa,
                             aoa_state_f32 *work, aoa_fde_result_f32 *out,
                             size_t capacity, size_t size);

/** Double-precision twin of aoa_fde_f32(). */
#define aoa_fde_f64(pos, az, el, m, passes, sigma, pos_sigma,             \
                    max_exclusions, pfa, work, out)                        \
    aoa_fde_sized_f64((pos), (az), (el), (m), (passes), (sigma),            \
                      (pos_sigma), (max_exclusions), (pfa), (work), (out),  \
                      AOA_CALLER_CAPACITY_F64)

/** What aoa_fde_f64() calls, as aoa_fde_sized_f32(). */
aoa_status aoa_fde_sized_f64(const double pos[][3], const double az[],
                             const double el[], size_t m, unsigned passes,
                             const double sigma[][2],
                             const double pos_sigma[],
                             unsigned max_exclusions, double pfa,
                             aoa_state_f64 *work, aoa_fde_result_f64 *out,
                             size_t capacity, size_t size);

/**
 * MSD-WLS with per-UAV noise over arrays of positions and direction
 * vectors (float): reset + aoa_add_dir_f32() each UAV +
 * aoa_solve_msd_wls_uav_f32(), into `work`, scratch the caller owns.
 * @param[in] pos        m UAV positions {x, y, z}, length unit (not NULL)
 * @param[in] dir        m bearing directions {x, y, z}, any non-zero
 *                       length (not NULL)
 * @param[in] m          UAV count, ::AOA_MIN_UAVS .. ::AOA_MAX_UAVS
 * @param[in] passes     P, as aoa_solve_msd_wls_uav_f32()
 * @param[in] sigma      m pairs {sigma_az, sigma_el} in rad or NULL, as
 *                       aoa_solve_msd_wls_uav_f32() (the angular errors
 *                       of each direction, in azimuth and elevation)
 * @param[in] pos_sigma  m position sigmas or NULL, as
 *                       aoa_solve_msd_wls_uav_f32()
 * @param[out] work      scratch state (not NULL); holds the m UAVs on
 *                       success, unspecified after an error
 * @param[out] out       result (not NULL), as aoa_solve_msd_wls_f32()
 * @return as aoa_msd_ls_dir_f32() for the arrays (work or out NULL:
 *         ::AOA_ERR_NULL), then as aoa_solve_msd_wls_uav_f32().  After an
 *         error every field of out (if not NULL) is NaN.
 */
#define aoa_msd_wls_uav_dir_f32(pos, dir, m, passes, sigma, pos_sigma,    \
                                work, out)                                 \
    aoa_msd_wls_uav_dir_sized_f32((pos), (dir), (m), (passes), (sigma),   \
                                  (pos_sigma), (work), (out),             \
                                  AOA_CALLER_CAPACITY_F32)

/** What aoa_msd_wls_uav_dir_f32() calls, with the caller's capacity and
 * state size last, as aoa_cis_sized_f32(). */
aoa_status aoa_msd_wls_uav_dir_sized_f32(const float pos[][3],
                                         const float dir[][3], size_t m,
                                         unsigned passes,
                                         const float sigma[][2],
                                         const float pos_sigma[],
                                         aoa_state_f32 *work,
                                         aoa_msd_wls_result_f32 *out,
                                         size_t capacity, size_t size);

/**
 * MSD-WLS with per-UAV noise over arrays of positions and direction
 * vectors (double).  Double-precision twin of aoa_msd_wls_uav_dir_f32();
 * same bits as reset + aoa_add_dir_f64() each UAV +
 * aoa_solve_msd_wls_uav_f64().
 * @return as aoa_msd_wls_uav_dir_f32().  After an error every field of
 *         out (if not NULL) is NaN.
 */
#define aoa_msd_wls_uav_dir_f64(pos, dir, m, passes, sigma, pos_sigma,    \
                                work, out)                                 \
    aoa_msd_wls_uav_dir_sized_f64((pos), (dir), (m), (passes), (sigma),   \
                                  (pos_sigma), (work), (out),             \
                                  AOA_CALLER_CAPACITY_F64)

/** What aoa_msd_wls_uav_dir_f64() calls, as
 * aoa_msd_wls_uav_dir_sized_f32(). */
aoa_status aoa_msd_wls_uav_dir_sized_f64(const double pos[][3],
                                         const double dir[][3], size_t m,
                                         unsigned passes,
                                         const double sigma[][2],
                                         const double pos_sigma[],
                                         aoa_state_f64 *work,
                                         aoa_msd_wls_result_f64 *out,
                                         size_t capacity, size_t size);

/**
 * FDE over arrays of positions and direction vectors (float): reset +
 * aoa_add_dir_f32() each UAV + aoa_solve_fde_f32(), into `work`, scratch
 * the caller owns.
 * @param[in] pos             m UAV positions {x, y, z}, length unit (not
 *                            NULL)
 * @param[in] dir             m bearing directions {x, y, z}, any non-zero
 *                            length (not NULL)
 * @param[in] m               UAV count, ::AOA_MIN_UAVS .. ::AOA_MAX_UAVS
 * @param[in] passes          P, 1 .. ::AOA_MAX_PASSES
 * @param[in] sigma           m pairs {sigma_az, sigma_el}, rad (not NULL),
 *                            as aoa_solve_fde_f32()
 * @param[in] pos_sigma       m position sigmas or NULL, as
 *                            aoa_solve_msd_wls_uav_f32()
 * @param[in] max_exclusions  E, 0 .. min(M - 2, ::AOA_FDE_MAX_EXCLUSIONS)
 * @param[in] pfa             false-alarm probability, in (0, 1)
 * @param[out] work           scratch state (not NULL); holds the m UAVs
 *                            on success, unspecified after an error
 * @param[out] out            result (not NULL), as aoa_solve_fde_f32()
 * @return as aoa_msd_ls_dir_f32() for the arrays (work or out NULL:
 *         ::AOA_ERR_NULL; a caller built with another ::AOA_MAX_UAVS:
 *         ::AOA_ERR_CAPACITY), then as aoa_solve_fde_f32().  After an
 *         error every float of out (if not NULL) is NaN, n_excluded 0 and
 *         excluded all 0 (after ::AOA_ERR_CAPACITY: untouched).
 */
#define aoa_fde_dir_f32(pos, dir, m, passes, sigma, pos_sigma,            \
                        max_exclusions, pfa, work, out)                    \
    aoa_fde_dir_sized_f32((pos), (dir), (m), (passes), (sigma),             \
                          (pos_sigma), (max_exclusions), (pfa), (work),     \
                          (out), AOA_CALLER_CAPACITY_F32)

/** What aoa_fde_dir_f32() calls, with the caller's capacity and state
 * size last, as aoa_cis_sized_f32(). */
aoa_status aoa_fde_dir_sized_f32(const float pos[][3], const float dir[][3],
                                 size_t m, unsigned passes,
                                 const float sigma[][2],
                                 const float pos_sigma[],
                                 unsigned max_exclusions, float pfa,
                                 aoa_state_f32 *work,
                                 aoa_fde_result_f32 *out, size_t capacity,
                                 size_t size);

/**
 * FDE over arrays of positions and direction vectors (double).
 * Double-precision twin of aoa_fde_dir_f32(); same bits as reset +
 * aoa_add_dir_f64() each UAV + aoa_solve_fde_f64().
 * @return as aoa_fde_dir_f32().
 */
#define aoa_fde_dir_f64(pos, dir, m, passes, sigma, pos_sigma,            \
                        max_exclusions, pfa, work, out)                    \
    aoa_fde_dir_sized_f64((pos), (dir), (m), (passes), (sigma),             \
                          (pos_sigma), (max_exclusions), (pfa), (work),     \
                          (out), AOA_CALLER_CAPACITY_F64)

/** What aoa_fde_dir_f64() calls, as aoa_fde_dir_sized_f32(). */
aoa_status aoa_fde_dir_sized_f64(const double pos[][3],
                                 const double dir[][3], size_t m,
                                 unsigned passes, const double sigma[][2],
                                 const double pos_sigma[],
                                 unsigned max_exclusions, double pfa,
                                 aoa_state_f64 *work,
                                 aoa_fde_result_f64 *out, size_t capacity,
                                 size_t size);

/* ------------------------------------------------------------------ */
/* Tracking a moving emitter from time-stamped single bearings.       */
/* ------------------------------------------------------------------ */

/*
 * The estimators above take one snapshot: M bearings taken as
 * simultaneous, a static emitter.  The tracker takes the bearings one at a
 * time, each at its own time from its own (moving) UAV, and follows an
 * emitter that may move: a Kalman filter in caller-owned static memory,
 * one aoa_track_f32 / _f64 per emitter, fixed cost per call.
 *
 * Model.  State x = [p, v]: ENU position (m) and velocity (m/s), with its
 * 6x6 covariance P.  Motion: nearly constant velocity, the acceleration a
 * white noise of spectral density q (m^2/s^3) on each axis:
 *   p(t + dt) = p + dt v,   P = F P F^T + Q,
 *   Q = q [dt^3/3 I, dt^2/2 I; dt^2/2 I, dt I].
 * q = 0 is a static emitter (give vel_sigma small too): the tracker then
 * accumulates every bearing, like a snapshot of all of them.  A target
 * that changes its velocity by about dv over a time tau wants q of order
 * dv^2 / tau.  Units: any length unit and any time unit, used
 * consistently (metres and seconds: q in m^2/s^3).
 *
 * Time.  Times are numbers of the precision.  Each update carries its
 * bearing's time t; the track first predicts to it.  A t before the
 * track's time is ::AOA_ERR_TIME (an out-of-order bearing is not
 * retrodicted: drop it, or buffer and sort bearings upstream); t equal to
 * it is fine (bearings of several UAVs at one instant).  A t more than
 * max_dt after it is ::AOA_ERR_GAP: the prediction over such a gap is not
 * worth keeping, and the caller starts a new track (aoa_track_start_wls_*).
 * Both leave the track unchanged.  In float, time has 24 bits: count it
 * from a recent epoch (the track's start), not from 1970: at 8192 s one
 * ulp is 1 ms.  Positions likewise: a local frame (the flight stack's
 * local position), not ECEF.
 *
 * Measurement model.  A bearing from a UAV at s is used as the two planes
 * through s that the snapshot estimators use, azimuth plane a = [sin az,
 * -cos az, 0] and elevation plane e = [sin el cos az, sin el sin az,
 * -cos el]: the emitter is on both, so a . (p - s) = 0 and
 * e . (p - s) = 0 are two linear pseudo-measurements of p with value 0.
 * Their noise variances are MSD-WLS's: sigma_az^2 h^2 + s_p^2 and
 * sigma_el^2 d^2 + s_p^2, with h the horizontal and d the 3-D range from
 * the UAV to the predicted position (h^2 floored at ::AOA_WLS_MIN_COS2 d^2
 * as MSD-WLS floors it) and s_p the UAV's position sigma.  Why planes and
 * not the angles of an EKF: no atan2 and no +-pi wrap of an azimuth
 * innovation; the measurement is linear in p, so there is no Jacobian
 * whose error grows when the prediction is poor; a bearing given as a
 * direction vector needs no angles at all; the pole needs no special
 * case (the azimuth plane's weight is capped there, exactly as in
 * MSD-WLS); and a static emitter tracked with q = 0 solves the same
 * weighted plane equations as MSD-WLS over the same bearings.  What it
 * costs: like every pseudo-linear estimator it has a small bias of order
 * sigma^2 (the plane's orientation is measured), negligible at the
 * 0.01-0.03 rad of a direction finder; and a line has two directions, so
 * a bearing pointing exactly away from the emitter is the same
 * measurement (as everywhere in this library).
 *
 * Update.  S = H P H^T + R (2x2, H = [a^T 0; e^T 0], R the two
 * variances), factored L D L^T with both pivots checked; the normalised
 * innovation squared nis = y^T S^-1 y (chi-square with 2 degrees of
 * freedom for a consistent filter); K = P H^T S^-1; x += K y; and the
 * covariance in Joseph form, P = (I - K H) P (I - K H)^T + K R K^T.
 *
 * Gate.  nis above -2 ln pfa is ::AOA_ERR_GATED and the bearing is not
 * used: the exact chi-square-2 quantile (P(nis > g) = exp(-g/2)), computed
 * once at init without libm, no table; pfa = 0 turns the gate off.  A
 * gated bearing's nis is still written, for the caller's statistics.
 *
 * Covariance.  Stored as its upper triangle (`cov`, 21 numbers, row by
 * row: (0,0) (0,1) .. (0,5) (1,1) .. (1,5) .. (5,5)), so it is symmetric
 * by construction.  After every predict and update its correlation
 * matrix minus 128 u I (u the unit roundoff: 7.6e-6 in float, 1.4e-14 in
 * double) must factor as L D L^T with positive pivots, which proves the
 * covariance positive definite with room for the caller's own Cholesky in
 * the same precision (csrc/track.template.c, track_pd, gives the proof):
 * its correlation matrix's smallest eigenvalue is above 67 u.  Otherwise
 * the call returns ::AOA_ERR_ILL_CONDITIONED (::AOA_ERR_DEGENERATE for a
 * variance below the smallest normal number, ::AOA_ERR_OVERFLOW for a
 * non-finite entry) and the track keeps its previous, valid covariance:
 * never a silently indefinite matrix.  In float this refuses covariances
 * that float cannot hold: a position known far better than the velocity
 * prior times the time step (e.g. 1e-4 rad bearings at 100 m, vel_sigma
 * 30 m/s, steps of 0.5 s: position and velocity correlated within 2e-7
 * of 1).  A track that keeps returning ::AOA_ERR_ILL_CONDITIONED needs a
 * smaller vel_sigma, a new start, or double precision.
 *
 * Bootstrap.  One bearing gives no range to start from.  Gather the first
 * bearings (at least two UAVs, better four or more with a wide baseline,
 * within a short window, say 1-2 s) into an aoa_state_f32 with
 * aoa_add_f32() / aoa_add_dir_f32() as for a snapshot, then start the
 * track from their MSD-WLS fix and covariance with
 * aoa_track_start_wls_f32(), at the window's last time, and feed every
 * later bearing to aoa_track_update_f32().  The window's bearings are
 * treated as simultaneous (exact for a static emitter; for a moving one
 * the fix is about the window's mean position: choose vel_sigma to cover
 * the emitter's speed).  The velocity starts at 0 with sigma vel_sigma on
 * each axis, uncorrelated with the position.  The bootstrap's fix is
 * aoa_solve_msd_wls_f32()'s, which takes the UAV positions as exact: it
 * ignores any UAV position sigma (aoa_track_start_wls_f32() takes none;
 * pyaoa.track's position_sigma reaches the updates, not its start).  With
 * UAV position errors, start from aoa_solve_msd_wls_uav_f32()'s fix and
 * covariance (its pos_sigma) through aoa_track_init_f32() instead.  Or
 * start from any fix and covariance (aoa_fde_f32()'s, a previous track's)
 * with aoa_track_init_f32().
 *
 * Checks and statuses of an update, in this order: a NULL pointer
 * (::AOA_ERR_NULL), a track not set up by init (::AOA_ERR_STATE), the
 * bearing's own checks as aoa_add_f32() / aoa_add_dir_f32() make them (a
 * NaN or infinite UAV coordinate or angle: ::AOA_ERR_NONFINITE; an angle
 * beyond +-2 pi: ::AOA_ERR_RANGE; a direction vector: ::AOA_ERR_DIRECTION),
 * a NaN or infinite time (::AOA_ERR_NONFINITE), a sigma
 * (::AOA_ERR_SIGMA: angle sigmas as MSD-WLS's, a position sigma 0 or such
 * a number), then the time (::AOA_ERR_TIME, ::AOA_ERR_GAP), then the
 * arithmetic (::AOA_ERR_OVERFLOW, ::AOA_ERR_DEGENERATE: the predicted
 * emitter on the UAV, ::AOA_ERR_ILL_CONDITIONED), then the gate
 * (::AOA_ERR_GATED).  Init and predict check likewise what they take.
 * Any status but ::AOA_OK leaves the track exactly as it was (every call
 * works on a copy and writes the track last).
 *
 * Cost: fixed, no loop with a data-dependent count (the predict, the 2x2
 * innovation, the 6x6 Joseph update and the 6x6 check every call).
 * Measured on the Cortex-M4F (arm-none-eabi-gcc -O2, QEMU mps2-an386; the
 * firmware report, firmware_example/README.md "(f) Tracker", worst over
 * its bench bearings): aoa_track_update_f32 (predict + update, one
 * bearing) 1,483 instructions, 2,450-2,665 cycles by the report's
 * Cortex-M4 model (aoa_track_update_dir_f32 1,443; a gated bearing 577;
 * aoa_track_predict_f32 481; aoa_track_start_wls_f32 over 4 bearings
 * 1,821), within the firmware budget of 1,500; 838 of them are the
 * floating-point work of the pinned operation order.  Stack, the frames
 * -fstack-usage reports over the call graph: aoa_track_update_f32 and
 * _dir_f32 400 bytes (80 + 144 the state and covariance copies + 176 the
 * gain and its parts; the positive-definiteness check, 24, runs after the
 * update's frame is gone), predict 160, init 192, start_wls 304;
 * aoa_track_update_f64 956.  Code: 7,362 bytes (f32) beyond what an
 * MSD-WLS firmware links, the fixed 6x6 loops unrolled.
 *
 * Example (firmware, float):
 * @code
 *   static aoa_state_f32 boot;
 *   static aoa_track_f32 trk;
 *   static const aoa_track_config_f32 cfg = {1.0f, 15.0f, 1e-3f, 5.0f};
 *   static const float sig[2] = {0.02f, 0.02f};
 *   // boot: aoa_reset_f32(&boot); aoa_add_f32(&boot, ...) for ~1 s, then
 *   //   aoa_track_start_wls_f32(&trk, &cfg, t_last, &boot, 2u, sig);
 *   void on_bearing(float t, const float uav[3], float az, float el) {
 *       float nis;
 *       aoa_status st = aoa_track_update_f32(&trk, t, uav, az, el, sig,
 *                                            0.0f, &nis);
 *       if (st == AOA_ERR_GAP) { restart(); }       // re-bootstrap
 *       // AOA_ERR_GATED: an outlier, ignored; trk.x: the estimate
 *   }
 * @endcode
 */

/** The tracker's configuration (float); see "Tracking a moving emitter". */
typedef struct aoa_track_config_f32 {
    float q;         /**< white-acceleration spectral density, length^2 /
                          time^3, >= 0 (0: a static emitter) */
    float vel_sigma; /**< prior sigma of each velocity component at
                          start, length / time (> 0, square a normal
                          number: as an angle sigma) */
    float pfa;       /**< the gate's false-alarm probability, in [smallest
                          normal number, 1); 0: no gate */
    float max_dt;    /**< longest accepted time from the track's time to a
                          bearing's, > 0 (else ::AOA_ERR_GAP) */
} aoa_track_config_f32;

/** Double-precision twin of ::aoa_track_config_f32. */
typedef struct aoa_track_config_f64 {
    double q;
    double vel_sigma;
    double pfa;
    double max_dt;
} aoa_track_config_f64;

/**
 * One emitter's track (float).  Caller-owned (static on a
 * microcontroller), 132 bytes, no per-UAV storage.  Read x, cov and t
 * freely; write them only through the calls below.
 */
typedef struct aoa_track_f32 {
    uint32_t magic;    /**< set by aoa_track_init_f32(); checked by every
                            call (layout version included) */
    uint32_t reserved; /**< 0 */
    float t;           /**< time of the estimate */
    float x[6];        /**< position x y z, then velocity x y z */
    float cov[21];     /**< covariance of x, upper triangle row by row */
    float q;           /**< cfg->q */
    float gate;        /**< the gate's threshold -2 ln pfa (inf: none) */
    float max_dt;      /**< cfg->max_dt */
} aoa_track_f32;

/** Double-precision twin of ::aoa_track_f32 (256 bytes). */
typedef struct aoa_track_f64 {
    uint32_t magic;
    uint32_t reserved;
    double t;
    double x[6];
    double cov[21];
    double q;
    double gate;
    double max_dt;
} aoa_track_f64;

/**
 * Start a track (float) from a position fix and its covariance.
 * @param[out] tr   the track (not NULL); written only on ::AOA_OK
 * @param[in] cfg   configuration (not NULL), copied into the track
 * @param[in] t0    time of the fix
 * @param[in] pos   position {x, y, z} (finite)
 * @param[in] cov   its covariance, upper triangle xx xy xz yy yz zz
 *                  (finite; must pass MSD-WLS's positive-definiteness
 *                  test, as every MSD-WLS and FDE covariance does)
 * @return ::AOA_OK; ::AOA_ERR_NULL, ::AOA_ERR_NONFINITE (t0, pos, cov),
 *         ::AOA_ERR_SIGMA (vel_sigma), ::AOA_ERR_CONFIG (q, max_dt),
 *         ::AOA_ERR_PFA, ::AOA_ERR_DEGENERATE / ::AOA_ERR_ILL_CONDITIONED
 *         (cov), in this order.
 */
aoa_status aoa_track_init_f32(aoa_track_f32 *tr,
                              const aoa_track_config_f32 *cfg, float t0,
                              const float pos[3], const float cov[6]);

/** Double-precision twin of aoa_track_init_f32(). */
aoa_status aoa_track_init_f64(aoa_track_f64 *tr,
                              const aoa_track_config_f64 *cfg, double t0,
                              const double pos[3], const double cov[6]);

/**
 * Start a track (float) from the bearings gathered in a state: the
 * MSD-WLS fix with the given sigmas (aoa_solve_msd_wls_f32(s, passes,
 * sigma, ...)) and its covariance, at time t0 (the last bearing's), then
 * as aoa_track_init_f32().
 * @return ::AOA_ERR_NULL (tr, cfg, s or sigma NULL), any status of
 *         aoa_solve_msd_wls_f32(), else those of aoa_track_init_f32().
 */
aoa_status aoa_track_start_wls_f32(aoa_track_f32 *tr,
                                   const aoa_track_config_f32 *cfg,
                                   float t0, const aoa_state_f32 *s,
                                   unsigned passes, const float sigma[2]);

/** Double-precision twin of aoa_track_start_wls_f32(). */
aoa_status aoa_track_start_wls_f64(aoa_track_f64 *tr,
                                   const aoa_track_config_f64 *cfg,
                                   double t0, const aoa_state_f64 *s,
                                   unsigned passes, const double sigma[2]);

/**
 * Predict a track (float) to time t (t >= tr->t, t - tr->t <= max_dt).
 * @return ::AOA_OK; ::AOA_ERR_NULL, ::AOA_ERR_STATE, ::AOA_ERR_NONFINITE
 *         (t), ::AOA_ERR_TIME, ::AOA_ERR_GAP, ::AOA_ERR_OVERFLOW,
 *         ::AOA_ERR_ILL_CONDITIONED; on any error the track is unchanged.
 */
aoa_status aoa_track_predict_f32(aoa_track_f32 *tr, float t);

/** Double-precision twin of aoa_track_predict_f32(). */
aoa_status aoa_track_predict_f64(aoa_track_f64 *tr, double t);

/**
 * Update a track (float) with one bearing taken at time t: predict to t,
 * then the two plane pseudo-measurements (see "Tracking a moving
 * emitter").
 * @param[in,out] tr  the track (not NULL); written only on ::AOA_OK
 * @param[in] t       the bearing's time
 * @param[in] pos     the UAV's position {x, y, z} at t (not NULL)
 * @param[in] az      the bearing's azimuth, rad (the core's convention;
 *                    either direction of the line)
 * @param[in] el      its elevation, rad
 * @param[in] sigma   {sigma_az, sigma_el}, rad (not NULL)
 * @param[in] pos_sigma  the UAV position's sigma per axis, length; 0:
 *                    exact
 * @param[out] nis    NULL, or: the normalised innovation squared (on
 *                    ::AOA_OK and ::AOA_ERR_GATED), NaN otherwise
 * @return ::AOA_OK; ::AOA_ERR_GATED; the statuses of the checks in the
 *         order of "Checks and statuses".
 */
aoa_status aoa_track_update_f32(aoa_track_f32 *tr, float t,
                                const float pos[3], float az, float el,
                                const float sigma[2], float pos_sigma,
                                float *nis);

/** Double-precision twin of aoa_track_update_f32(). */
aoa_status aoa_track_update_f64(aoa_track_f64 *tr, double t,
                                const double pos[3], double az, double el,
                                const double sigma[2], double pos_sigma,
                                double *nis);

/**
 * As aoa_track_update_f32() with the bearing given as a direction vector
 * (any non-zero length, either direction of the line; checked as for
 * aoa_add_dir_f32(): ::AOA_ERR_DIRECTION).
 */
aoa_status aoa_track_update_dir_f32(aoa_track_f32 *tr, float t,
                                    const float pos[3], const float dir[3],
                                    const float sigma[2], float pos_sigma,
                                    float *nis);

/** Double-precision twin of aoa_track_update_dir_f32(). */
aoa_status aoa_track_update_dir_f64(aoa_track_f64 *tr, double t,
                                    const double pos[3], const double dir[3],
                                    const double sigma[2], double pos_sigma,
                                    double *nis);

/* ------------------------------------------------------------------ */
/* Portable sine and cosine (exposed for tests and for reuse).        */
/* ------------------------------------------------------------------ */

/**
 * sin and cos of x (float), identical bits on every IEEE-754 target.
 * One Cody-Waite step by pi/2 (three-part constant), Cephes minimax
 * polynomials, branch-free quadrant selection; the estimators inline the
 * same kernel.  Accuracy for |x| <= ::AOA_ANGLE_LIMIT_F32, measured by
 * tests/c/test_sincos.c against a double reference: within 2 ulp (figures
 * in the README).  sin(+-0) = +-0.
 * No status: if s or c is NULL nothing is written; NaN, infinities and
 * |x| > ::AOA_ANGLE_LIMIT_F32 give NaN in both.
 * @param[in] x   angle, rad
 * @param[out] s  sin x
 * @param[out] c  cos x
 */
void aoa_sincos_f32(float x, float *s, float *c);

/**
 * sin and cos of x (double).  Double-precision twin of the _f32 function
 * above: the same scheme, measured against a long double reference: within
 * 2 ulp for |x| <= ::AOA_ANGLE_LIMIT_F64.  No status: if s or c is NULL
 * nothing is written; NaN, infinities and |x| > ::AOA_ANGLE_LIMIT_F64 give
 * NaN in both.
 * @param[in] x   angle, rad
 * @param[out] s  sin x
 * @param[out] c  cos x
 */
void aoa_sincos_f64(double x, double *s, double *c);

/* ------------------------------------------------------------------ */
/* Frames: a body-frame bearing and the attitude into ENU.            */
/* ------------------------------------------------------------------ */

/** How far |q|^2 of an attitude or mount quaternion may be from 1:
 * 2^-8 (exact in both precisions).  Beyond: ::AOA_ERR_ATTITUDE. */
#define AOA_QUAT_NORM2_TOL 0.00390625

/**
 * A direction measured in the UAV's body frame (or an antenna frame
 * mounted on it), turned into the ENU direction the core's _dir forms
 * take (aoa_add_dir_f32(), aoa_msd_ls_dir_f32(), ...), by the attitude
 * quaternion the flight stack gives.
 *
 * Frames.  q = {w, x, y, z} (Hamilton, scalar first) rotates body FRD
 * (x forward, y right, z down) into earth NED (north, east, down): PX4's
 * vehicle_attitude.q and ArduPilot's AP_AHRS::get_quat_body_to_ned(), as
 * they come, no conversion.  mount = {w, x, y, z} rotates the antenna
 * frame into body FRD (the antenna's fixed installation; NULL: the
 * antenna frame is the body frame).  The result is in the core's frame,
 * ENU: out = {east, north, up} of R(q) R(mount) dir_body.
 *
 * Length.  No sqrt, no division: the rotation is the homogeneous form
 * (w^2 - u.u) v + 2 (u.v) u + 2 w (u x v) of p = q (x) mount, exact in
 * direction for a quaternion a little off unit length; out has length
 * |q|^2 |mount|^2 |dir_body|, not 1: the _dir forms take any non-zero
 * length (normalise it yourself where a unit vector is needed).  q and
 * mount must have |q|^2 within ::AOA_QUAT_NORM2_TOL (2^-8) of 1, a check
 * that only rejects what is no attitude quaternion (zeros, a buffer not
 * filled); a flight stack's normalised float quaternion is within a few
 * 1e-7.
 *
 * Cost (counted in csrc/frames.template.c, the squares of q shared by
 * the check and the rotation): 25 multiplications, 20 additions, 1
 * negation and 2 comparisons without a mount; a mount adds the Hamilton
 * product and its own check, 24 multiplications and 18 additions.  No
 * loop, no branch but the NULL tests and the one on the result.
 *
 * Attitude error as bearing sigma.  With the attitude known to small
 * angles sigma_r, sigma_p, sigma_y (rad, one sigma, rotations about the
 * body x, y, z axes, independent), the ENU direction d = out / |out| of
 * azimuth az and elevation el moves by delta x d, delta = R(q) (body
 * rotation).  To first order its azimuth and elevation errors are
 *     delta_az = (delta . e_el) / cos el,   delta_el = -(delta . e_az),
 *     e_az = (-sin az, cos az, 0),  e_el = (-sin el cos az, -sin el sin az, cos el),
 * so with S = R diag(sigma_r^2, sigma_p^2, sigma_y^2) R^T (ENU):
 *     sigma_az,att^2 = e_el^T S e_el / cos^2 el,   sigma_el,att^2 = e_az^T S e_az,
 * and the sigma pair to give MSD-WLS / FDE is the direction finder's own
 * combined in quadrature: sigma_az = sqrt(sigma_az,df^2 + sigma_az,att^2),
 * the same for el.  (Level flight, yaw error only: sigma_az,att =
 * sigma_y, sigma_el,att = 0.)  pyaoa.attitude_sigma() computes it;
 * tests/python/test_frames.py checks it against a Monte Carlo.
 *
 * @param[in] q         attitude, {w, x, y, z}, body FRD to NED
 * @param[in] mount     antenna to body FRD, {w, x, y, z}; NULL: none
 * @param[in] dir_body  the bearing in the antenna frame (any non-zero length)
 * @param[out] out      ENU direction {east, north, up}
 * @return ::AOA_OK; ::AOA_ERR_NULL (q, dir_body or out NULL),
 *         ::AOA_ERR_NONFINITE (NaN or inf in q, mount or dir_body),
 *         ::AOA_ERR_ATTITUDE (| |q|^2 - 1 | or | |mount|^2 - 1 | above
 *         ::AOA_QUAT_NORM2_TOL), ::AOA_ERR_DIRECTION (|out|^2 zero,
 *         subnormal or overflowing: dir_body of zero or tiny or huge
 *         length), checked in that order.  On error out (if not NULL) is
 *         NaN, as everywhere in the library.
 */
aoa_status aoa_body_to_enu_f32(const float q[4], const float mount[4],
                               const float dir_body[3], float out[3]);

/** Double-precision twin of aoa_body_to_enu_f32(). */
aoa_status aoa_body_to_enu_f64(const double q[4], const double mount[4],
                               const double dir_body[3], double out[3]);

/**
 * aoa_body_to_enu_f32() with the bearing given as angles in the antenna
 * frame (FRD-like: x boresight/forward, y right, z down): azimuth az from
 * the forward axis toward the right (clockwise seen from above, as a
 * heading), elevation el up from the x-y plane (toward -z), so
 *     dir_body = (cos el cos az, cos el sin az, -sin el),
 * sines and cosines by the library's own aoa_sincos_f32() kernel.
 * |az|, |el| <= ::AOA_ANGLE_LIMIT_F32, as for aoa_add_f32().  Note the
 * core's own angles (ENU) run counter-clockwise from east: do not pass
 * body angles to aoa_add_f32().  Cost: two sincos kernels and 2
 * multiplications more than aoa_body_to_enu_f32().
 * @return ::AOA_OK; ::AOA_ERR_NULL (q or out NULL),
 *         ::AOA_ERR_NONFINITE (NaN or inf in q, mount, az or el),
 *         ::AOA_ERR_RANGE (|az| or |el| beyond the limit),
 *         ::AOA_ERR_ATTITUDE, in that order.  On error out is NaN.
 */
aoa_status aoa_body_azel_to_enu_f32(const float q[4], const float mount[4],
                                    float az, float el, float out[3]);

/** Double-precision twin of aoa_body_azel_to_enu_f32(). */
aoa_status aoa_body_azel_to_enu_f64(const double q[4], const double mount[4],
                                    double az, double el, double out[3]);

/* ------------------------------------------------------------------ */
/* Boot-time self-test (known answers).                               */
/* ------------------------------------------------------------------ */

/**
 * Known-answer self-test (float), like the power-up tests of a FIPS 140
 * cryptographic module: eight embedded golden cases (M = 4 to 6) run
 * through the public entry points of every estimator, MSD-LS from angles
 * (aoa_msd_ls_f32()) and from direction vectors (aoa_msd_ls_dir_f32()),
 * CIS with a start point (aoa_cis_f32(), K = 1), MSD-WLS with sigma
 * (aoa_msd_wls_f32(), P = 1), per-UAV MSD-WLS from directions with
 * position sigmas (aoa_msd_wls_uav_dir_f32(), P = 2) and FDE excluding
 * one faulty UAV (aoa_fde_f32()), and MSD-LS once more from angles and
 * from directions on subnormal elevations or vector components whose
 * estimate is subnormal (flush-to-zero changes it); the
 * bearings pass through the library's sine and cosine.  Every status, every output float and FDE's
 * exclusions are compared with the expected values by their bit
 * patterns, so one ulp, a NaN or a -0 for a +0 is a failure.
 *
 * What a failure means: this build computes other bits than
 * pyaoa.reference, on which every golden vector and test of the library
 * rests: the compiler, its flags (-ffast-math, -ffp-contract=fast,
 * -fsingle-precision-constant, ...), the FPU mode (flush-to-zero, a
 * rounding mode other than to-nearest) or the code changed the
 * arithmetic.  The estimates may still be close, but none of the
 * library's guarantees is known to hold: do not arm.
 *
 * When: once at boot (after the FPU is set up, before arming or the
 * first estimate), and after anything that may change the FPU mode.
 * Not in the control loop.  Cost on the Cortex-M4F (-O2, AOA_MAX_UAVS
 * 32; measured by firmware_example/report.py, "Boot-time self-test" in
 * firmware_example/README.md): float about 15200 instructions (21500
 * to 24500 cycles by the report's Cortex-M4 model, about 0.15 ms at
 * 168 MHz with zero wait states), 680 bytes of stack
 * (the FDE case; its own frame about 220), 2.0 kB of its own code and
 * tables; double (soft-float) about 565000 instructions and 1640 bytes
 * of stack.  Flash: it calls every estimator, so a firmware that
 * otherwise links only MSD-LS and CIS grows by about 11.9 kB (float).
 * The expected values are generated from the golden vectors
 * (tests/golden/gen_selftest.py writes csrc/selftest_vectors.h; the
 * tests check the file is up to date).
 *
 * A macro, like aoa_cis_f32(): `work` is a caller-owned scratch state
 * (its previous contents do not matter; declare it static on a
 * microcontroller, the state of an estimate between rounds will do) and
 * the caller's capacity goes along.  The inputs are read through a
 * volatile pointer, so the compiler cannot fold the test into constants
 * (selftest.template.c says why).
 * @param[out] work    scratch state (not NULL); unspecified afterwards
 *                     (reset it before the next use)
 * @param[out] failed  NULL, or: the index (0 ..) of the first failing
 *                     case after ::AOA_ERR_SELFTEST; the number of cases
 *                     (all passed) otherwise
 * @return ::AOA_OK (every case bit-exact); ::AOA_ERR_SELFTEST (a case
 *         gave another status or other bits); ::AOA_ERR_NULL (work NULL),
 *         ::AOA_ERR_CAPACITY (the caller was compiled with another
 *         ::AOA_MAX_UAVS).
 */
#define aoa_selftest_f32(work, failed) \
    aoa_selftest_sized_f32((work), (failed), AOA_CALLER_CAPACITY_F32)

/** What aoa_selftest_f32() calls, with the caller's capacity and state
 * size last, as aoa_cis_sized_f32(). */
aoa_status aoa_selftest_sized_f32(aoa_state_f32 *work, unsigned *failed,
                                  size_t capacity, size_t size);

/** Known-answer self-test (double): the same eight cases in double
 * precision through the _f64 entry points, as aoa_selftest_f32(). */
#define aoa_selftest_f64(work, failed) \
    aoa_selftest_sized_f64((work), (failed), AOA_CALLER_CAPACITY_F64)

/** What aoa_selftest_f64() calls, as aoa_selftest_sized_f32(). */
aoa_status aoa_selftest_sized_f64(aoa_state_f64 *work, unsigned *failed,
                                  size_t capacity, size_t size);

/* ------------------------------------------------------------------ */
/* Non-const arrays from C callers: clean under -Wpedantic.           */
/* ------------------------------------------------------------------ */

/*
 * A caller's `float pos[M][3]` arrives as a `float (*)[3]`, and the
 * parameters are `const float (*)[3]` (written `const float pos[][3]`;
 * `sigma[][2]` likewise).  C before C23 has no implicit conversion from
 * the one to the other: the const qualifies the elements, not the array
 * pointed to.  So gcc -Wpedantic warns at every such call, "invalid use
 * of pointers to arrays with different qualifiers in ISO C before C2X"
 * (clang 14 says nothing; C++ and C23 allow the conversion).
 *
 * Hence, in C with gcc or clang (C99 and later: the macros are
 * variadic; `__extension__` lets C99 use `_Generic` without a pedantic
 * warning; C90 gets the plain prototypes), each function with a
 * `[][3]` or `[][2]` parameter is also a macro of its own name.  The
 * macro converts exactly the non-const pointer of that parameter's
 * element type and row length (AOA_CONST_ARRAY below) and passes any
 * other argument through unchanged to the prototype's own checks: a
 * `double (*)[3]` for a float parameter, or a `float (*)[2]` for a
 * `[][3]`, is still an incompatible pointer (a warning, an error under
 * -Werror).  Each argument is evaluated once, as in a call.  The wrapper
 * macros above (aoa_cis_f32() calls aoa_cis_sized_f32(), ...) get the
 * conversion from the macro of what they call.
 *
 * `(aoa_msd_ls_f32)(...)` and `&aoa_msd_ls_f32` name the function
 * itself.  Define AOA_NO_CONST_ADAPT before including this header for
 * the plain prototypes only (a non-const array then needs a cast, e.g.
 * `(const float (*)[3])pos`, to be clean under -Wpedantic before C23);
 * other compilers get the plain prototypes.  The library's own sources
 * define these functions under their plain names; each of them opens
 * with csrc/aoa_build_guard.h, which defines AOA_BUILD_GUARD_OPEN, so
 * the macros are not defined there and the compiled library is the same
 * with or without them (a unity build that puts a caller's code before
 * a core source must define AOA_NO_CONST_ADAPT).
 *
 * Other parameter types, measured with gcc 12, each worse: a flat
 * `const float *pos` takes `&rows[0][0]` of any row length without a
 * word; a non-const `float (*pos)[3]` makes every const caller's call
 * warn (discarded const) and drops the promise not to write the input;
 * a GCC transparent union of the two pointers draws its own -Wpedantic
 * warning ("ISO C prohibits argument conversion to union type"), changes
 * the definitions and is no C++.
 */
#if !defined(__cplusplus) && defined(__GNUC__) &&                           \
    defined(__STDC_VERSION__) && __STDC_VERSION__ >= 199901L &&             \
    !defined(AOA_NO_CONST_ADAPT) && !defined(AOA_BUILD_GUARD_OPEN)

/* p as a `const T (*)[n]` when it is a `T (*)[n]`, else p unchanged.
 * The inner _Generic gives the cast an operand of its own type even in
 * the association not taken (a cast of a wrong-typed p there would add
 * -Wcast-align's warning on ARM to the compiler's real one). */
#define AOA_CONST_ARRAY(T, n, p)                                            \
    (__extension__ _Generic((p),                                            \
        T(*)[n]: (const T(*)[n])_Generic((p), T(*)[n]: (p), default: 0),    \
        default: (p)))

#define aoa_msd_ls_f32(pos, ...)                                            \
    (aoa_msd_ls_f32)(AOA_CONST_ARRAY(float, 3, pos), __VA_ARGS__)
#define aoa_msd_ls_f64(pos, ...)                                            \
    (aoa_msd_ls_f64)(AOA_CONST_ARRAY(double, 3, pos), __VA_ARGS__)

#define aoa_cis_sized_f32(pos, ...)                                         \
    (aoa_cis_sized_f32)(AOA_CONST_ARRAY(float, 3, pos), __VA_ARGS__)
#define aoa_cis_sized_f64(pos, ...)                                         \
    (aoa_cis_sized_f64)(AOA_CONST_ARRAY(double, 3, pos), __VA_ARGS__)

#define aoa_msd_wls_sized_f32(pos, ...)                                     \
    (aoa_msd_wls_sized_f32)(AOA_CONST_ARRAY(float, 3, pos), __VA_ARGS__)
#define aoa_msd_wls_sized_f64(pos, ...)                                     \
    (aoa_msd_wls_sized_f64)(AOA_CONST_ARRAY(double, 3, pos), __VA_ARGS__)

#define aoa_msd_ls_dir_f32(pos, dir, ...)                                   \
    (aoa_msd_ls_dir_f32)(AOA_CONST_ARRAY(float, 3, pos),                    \
                         AOA_CONST_ARRAY(float, 3, dir), __VA_ARGS__)
#define aoa_msd_ls_dir_f64(pos, dir, ...)                                   \
    (aoa_msd_ls_dir_f64)(AOA_CONST_ARRAY(double, 3, pos),                   \
                         AOA_CONST_ARRAY(double, 3, dir), __VA_ARGS__)

#define aoa_cis_dir_sized_f32(pos, dir, ...)                                \
    (aoa_cis_dir_sized_f32)(AOA_CONST_ARRAY(float, 3, pos),                 \
                            AOA_CONST_ARRAY(float, 3, dir), __VA_ARGS__)
#define aoa_cis_dir_sized_f64(pos, dir, ...)                                \
    (aoa_cis_dir_sized_f64)(AOA_CONST_ARRAY(double, 3, pos),                \
                            AOA_CONST_ARRAY(double, 3, dir), __VA_ARGS__)

#define aoa_msd_wls_dir_sized_f32(pos, dir, ...)                            \
    (aoa_msd_wls_dir_sized_f32)(AOA_CONST_ARRAY(float, 3, pos),             \
                                AOA_CONST_ARRAY(float, 3, dir),             \
                                __VA_ARGS__)
#define aoa_msd_wls_dir_sized_f64(pos, dir, ...)                            \
    (aoa_msd_wls_dir_sized_f64)(AOA_CONST_ARRAY(double, 3, pos),            \
                                AOA_CONST_ARRAY(double, 3, dir),            \
                                __VA_ARGS__)

#define aoa_solve_msd_wls_uav_f32(s, passes, sigma, ...)                    \
    (aoa_solve_msd_wls_uav_f32)((s), (passes),                              \
                                AOA_CONST_ARRAY(float, 2, sigma),           \
                                __VA_ARGS__)
#define aoa_solve_msd_wls_uav_f64(s, passes, sigma, ...)                    \
    (aoa_solve_msd_wls_uav_f64)((s), (passes),                              \
                                AOA_CONST_ARRAY(double, 2, sigma),          \
                                __VA_ARGS__)

#define aoa_msd_wls_uav_sized_f32(pos, az, el, m, passes, sigma, ...)       \
    (aoa_msd_wls_uav_sized_f32)(AOA_CONST_ARRAY(float, 3, pos), (az), (el), \
                                (m), (passes),                              \
                                AOA_CONST_ARRAY(float, 2, sigma),           \
                                __VA_ARGS__)
#define aoa_msd_wls_uav_sized_f64(pos, az, el, m, passes, sigma, ...)       \
    (aoa_msd_wls_uav_sized_f64)(AOA_CONST_ARRAY(double, 3, pos), (az),      \
                                (el), (m), (passes),                        \
                                AOA_CONST_ARRAY(double, 2, sigma),          \
                                __VA_ARGS__)

#define aoa_solve_fde_sized_f32(s, passes, sigma, ...)                      \
    (aoa_solve_fde_sized_f32)((s), (passes),                                \
                              AOA_CONST_ARRAY(float, 2, sigma),             \
                              __VA_ARGS__)
#define aoa_solve_fde_sized_f64(s, passes, sigma, ...)                      \
    (aoa_solve_fde_sized_f64)((s), (passes),                                \
                              AOA_CONST_ARRAY(double, 2, sigma),            \
                              __VA_ARGS__)

#define aoa_fde_sized_f32(pos, az, el, m, passes, sigma, ...)               \
    (aoa_fde_sized_f32)(AOA_CONST_ARRAY(float, 3, pos), (az), (el), (m),    \
                        (passes), AOA_CONST_ARRAY(float, 2, sigma),         \
                        __VA_ARGS__)
#define aoa_fde_sized_f64(pos, az, el, m, passes, sigma, ...)               \
    (aoa_fde_sized_f64)(AOA_CONST_ARRAY(double, 3, pos), (az), (el), (m),   \
                        (passes), AOA_CONST_ARRAY(double, 2, sigma),        \
                        __VA_ARGS__)

#define aoa_msd_wls_uav_dir_sized_f32(pos, dir, m, passes, sigma, ...)      \
    (aoa_msd_wls_uav_dir_sized_f32)(AOA_CONST_ARRAY(float, 3, pos),         \
                                    AOA_CONST_ARRAY(float, 3, dir), (m),    \
                                    (passes),                               \
                                    AOA_CONST_ARRAY(float, 2, sigma),       \
                                    __VA_ARGS__)
#define aoa_msd_wls_uav_dir_sized_f64(pos, dir, m, passes, sigma, ...)      \
    (aoa_msd_wls_uav_dir_sized_f64)(AOA_CONST_ARRAY(double, 3, pos),        \
                                    AOA_CONST_ARRAY(double, 3, dir), (m),   \
                                    (passes),                               \
                                    AOA_CONST_ARRAY(double, 2, sigma),      \
                                    __VA_ARGS__)

#define aoa_fde_dir_sized_f32(pos, dir, m, passes, sigma, ...)              \
    (aoa_fde_dir_sized_f32)(AOA_CONST_ARRAY(float, 3, pos),                 \
                            AOA_CONST_ARRAY(float, 3, dir), (m), (passes),  \
                            AOA_CONST_ARRAY(float, 2, sigma), __VA_ARGS__)
#define aoa_fde_dir_sized_f64(pos, dir, m, passes, sigma, ...)              \
    (aoa_fde_dir_sized_f64)(AOA_CONST_ARRAY(double, 3, pos),                \
                            AOA_CONST_ARRAY(double, 3, dir), (m), (passes), \
                            AOA_CONST_ARRAY(double, 2, sigma), __VA_ARGS__)

#endif /* const conversion for C callers */

#ifdef __cplusplus
}
#endif

#endif /* AOA3D_H */
