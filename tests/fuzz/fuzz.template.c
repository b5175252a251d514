/*
 * libFuzzer harness for the aoa3d core, written ONCE for every entry point
 * and both precisions.  Each tests/fuzz/fuzz_<entry>_<f32|f64>.c defines
 *   FUZZ_PRECISION   32 or 64
 *   FUZZ_NAME        the target's name, e.g. "msd_ls_f32" (for messages)
 * and exactly one of
 *   FUZZ_TARGET_MSD_LS, FUZZ_TARGET_CIS, FUZZ_TARGET_MSD_WLS,
 *   FUZZ_TARGET_INCREMENTAL, FUZZ_TARGET_SINCOS, FUZZ_TARGET_FDE
 *   (FDE's entry is fuzz_fde.part.c),
 *   FUZZ_TARGET_DIR (+ FUZZ_DIR_MSD_LS / _CIS / _MSD_WLS: fuzz_dir.template.c)
 * and then #includes this file.  FUZZ_SIMD (with FUZZ_TARGET_MSD_LS, _CIS
 * or _MSD_WLS: the fuzz_simd_* targets) also runs the input through the Python
 * extension's SIMD batch path (pyaoa/simd/) as a batch of 17 copies (two
 * vector blocks of 8 floats or four of 4 doubles, and a tail) and requires
 * every copy's status and output bits to be the one-shot's.  Build (tests/fuzz/run_fuzz.sh does it):
 *   clang -std=c99 -O1 -g -ffp-contract=off \
 *     -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined \
 *     -Iinclude csrc/aoa_f32.c csrc/aoa_f64.c csrc/sincos.c csrc/status.c \
 *     tests/fuzz/fuzz_msd_ls_f32.c -o build/fuzz/fuzz_msd_ls_f32 -lm
 *
 * The promise checked (include/aoa3d.h), abort() with a message on any
 * violation:
 *  - the status is one the function documents (and the one the documented
 *    check order implies, where the inputs decide it: NULL, TOO_FEW,
 *    TOO_MANY, NONFINITE, RANGE, ITERATIONS, SIGMA);
 *  - no write outside the output buffers (guard bytes around every output
 *    and around the work state, checked after every call; ASan catches the
 *    rest, every input array is a heap block of exactly its size);
 *  - inputs are not written; a state is unchanged by a failing add and by
 *    every solve; a successful add keeps the UAVs already stored;
 *  - AOA_OK carries only finite outputs (position, radius, sigma2_paper,
 *    sigma2, covariance), radius and the sigma2 estimates are >= 0;
 *  - on error every output the caller gave a buffer for is NaN;
 *  - the documented bit identities: msd_ls == reset + add... + solve_msd_ls,
 *    one-shot cis / msd_wls == the same incremental sequence, CIS with
 *    K = 0 and init NULL == MSD-LS, MSD-WLS with P = 0 == MSD-LS;
 *  - sincos: NaN beyond the limit, finite in [-1, 1] within it, exact
 *    sin(+-0), odd/even symmetry, and < 1 ulp for |x| <= 2 pi.
 *
 * Input decoding.  The first byte picks a mode:
 *   RAW       every float is sizeof(T) raw bytes (NaN, inf, subnormal...);
 *   MIXED     each float is raw, a special value (limits, +-0, +-inf, NaN,
 *             max, min, denormal, just past the range limits...) or a plain
 *             number in a typical range, chosen by a selector byte;
 *   SCENE     a plausible scene: a source and m UAVs in a cube (scale and
 *             offset from bytes), bearings computed toward (or from) the
 *             source plus small noise, with degenerate layouts (collinear,
 *             coincident, a UAV on the source or straight above it, grid
 *             ties, one common height) picked by a byte: the deep paths;
 *   SCENE+    a scene with one value replaced by a special/raw value.
 * Counts (m, K, passes) come from bytes and reach past their limits;
 * optional pointers (init, sigma) are NULL or not, required pointers are
 * NULL in a small share of inputs.  When the input runs out, bytes come from
 * a PRNG seeded with a hash of the whole input, so short inputs still make
 * complete (large-m) scenes.  FUZZ_VERBOSE=1 prints the decoded input: run a
 * crash file with it to read what failed.
 */
#include <float.h>
#include <math.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "aoa3d.h"

/* One source for every target: each uses a subset of the helpers. */
#if defined(__GNUC__)
#pragma GCC diagnostic ignored "-Wunused-function"
#endif

#if FUZZ_PRECISION == 32
#define T float
#define SFX(name) name##_f32
#define T_MAX FLT_MAX
#define T_MIN FLT_MIN
#define T_DENORM 1.40129846e-45f
#define T_EPS FLT_EPSILON
#define T_MANT 24
#define T_EMIN (-126)
#define AZ_LIMIT AOA_AZ_LIMIT_F32
#define HALF_PI 1.57079637f /* as the core: pi/2 rounded to float */
#define SINCOS_LIMIT AOA_ANGLE_LIMIT_F32
#define T_NEXT(x, y) nextafterf((x), (y))
#define T_FMT "%.9g"
#define STATE aoa_state_f32
#define CIS_RESULT aoa_cis_result_f32
#define WLS_RESULT aoa_msd_wls_result_f32
#define REF_REAL double
#define REF_SIN(x) sin(x)
#define REF_COS(x) cos(x)
#define REF_FABS(x) fabs(x)
#elif FUZZ_PRECISION == 64
#define T double
#define SFX(name) name##_f64
#define T_MAX DBL_MAX
#define T_MIN DBL_MIN
#define T_DENORM 4.9406564584124654e-324
#define T_EPS DBL_EPSILON
#define T_MANT 53
#define T_EMIN (-1022)
#define AZ_LIMIT AOA_AZ_LIMIT_F64
#define HALF_PI 1.5707963267948966
#define SINCOS_LIMIT AOA_ANGLE_LIMIT_F64
#define T_NEXT(x, y) nextafter((x), (y))
#define T_FMT "%.17g"
#define STATE aoa_state_f64
#define CIS_RESULT aoa_cis_result_f64
#define WLS_RESULT aoa_msd_wls_result_f64
#define REF_REAL long double
#define REF_SIN(x) sinl(x)
#define REF_COS(x) cosl(x)
#define REF_FABS(x) fabsl(x)
#else
#error "FUZZ_PRECISION must be 32 or 64"
#endif

#ifndef FUZZ_NAME
#error "FUZZ_NAME must name the target"
#endif

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);
int LLVMFuzzerInitialize(int *argc, char ***argv);

static int fz_verbose;

/* ------------------------------------------------------------------ */
/* Failure reporting.                                                 */

static void fz_fail(const char *fmt, ...)
{
    va_list ap;
    fprintf(stderr, "\n*** aoa3d PROMISE VIOLATED [%s]: ", FUZZ_NAME);
    va_start(ap, fmt);
    vfprintf(stderr, fmt, ap);
    va_end(ap);
    fprintf(stderr, "\n(rerun this input with FUZZ_VERBOSE=1 for the "
                    "decoded scene)\n");
    fflush(stderr);
    abort();
}

#define VLOG(...)                                                           \
    do {                                                                    \
        if (fz_verbose) fprintf(stderr, __VA_ARGS__);                       \
    } while (0)

/* ------------------------------------------------------------------ */
/* Byte source: the input, then a PRNG seeded by its hash.            */

typedef struct {
    const uint8_t *p;
    size_t n, i;
    uint64_t rng;
} fz_src;

static void fz_src_init(fz_src *s, const uint8_t *d, size_t n)
{
    uint64_t h = 1469598103934665603ull; /* FNV-1a */
    size_t i;
    for (i = 0; i < n; ++i) h = (h ^ d[i]) * 1099511628211ull;
    s->p = d;
    s->n = n;
    s->i = 0;
    s->rng = h | 1u;
}

static uint8_t fz_u8(fz_src *s)
{
    if (s->i < s->n) return s->p[s->i++];
    s->rng ^= s->rng >> 12;
    s->rng ^= s->rng << 25;
    s->rng ^= s->rng >> 27;
    return (uint8_t)((s->rng * 2685821657736338717ull) >> 56);
}

static unsigned fz_u16(fz_src *s)
{
    unsigned v = fz_u8(s);
    return (v << 8) | fz_u8(s);
}

static uint32_t fz_u32(fz_src *s)
{
    uint32_t v = (uint32_t)fz_u16(s);
    return (v << 16) | (uint32_t)fz_u16(s);
}

/* Uniform in [-1, 1), 16-bit resolution. */
static double fz_unit(fz_src *s)
{
    return ((double)fz_u16(s) - 32768.0) / 32768.0;
}

static T fz_raw(fz_src *s)
{
    unsigned char b[sizeof(T)];
    T x;
    size_t k;
    for (k = 0; k < sizeof b; ++k) b[k] = fz_u8(s);
    memcpy(&x, b, sizeof x);
    return x;
}

/* Values at the edges of what the API accepts or the type holds. */
#define FZ_NSPECIAL 36
static T fz_special_table[FZ_NSPECIAL];

static void fz_special_init(void)
{
    const T table[FZ_NSPECIAL] = {
        (T)0.0, -(T)0.0, (T)1.0, -(T)1.0, HALF_PI, -HALF_PI, AZ_LIMIT,
        -AZ_LIMIT, T_NEXT(HALF_PI, (T)4.0), T_NEXT(-HALF_PI, -(T)4.0),
        T_NEXT(AZ_LIMIT, (T)8.0), T_NEXT(-AZ_LIMIT, -(T)8.0), (T)INFINITY,
        -(T)INFINITY, (T)NAN, -(T)NAN, T_MAX, -T_MAX, T_MIN, -T_MIN, T_DENORM,
        -T_DENORM, (T)1e-30, (T)1e30, (T)3.14159265358979323846,
        (T)-3.14159265358979323846, SINCOS_LIMIT, T_NEXT(SINCOS_LIMIT, T_MAX),
        (T)0.78539816339744830962, T_EPS, (T)1e-5, (T)1e5, T_MAX / (T)2.0,
        T_MAX / (T)4.0, (T)1e18, (T)-1e18};
    memcpy(fz_special_table, table, sizeof table);
}

static T fz_special(fz_src *s)
{
    return fz_special_table[fz_u8(s) % FZ_NSPECIAL];
}

enum { FZ_RAW = 0, FZ_MIXED = 1, FZ_SCENE = 2, FZ_SCENE_PLUS = 3 };

/* One float in MIXED mode: raw, special, or typical (|x| <= typical). */
static T fz_mixed(fz_src *s, double typical)
{
    const uint8_t sel = fz_u8(s);
    if (sel < 48) return fz_raw(s);
    if (sel < 112) return fz_special(s);
    return (T)(typical * fz_unit(s));
}

static T fz_value(fz_src *s, int mode, double typical)
{
    return mode == FZ_RAW ? fz_raw(s) : fz_mixed(s, typical);
}

static int fz_finite(T x)
{
    return x - x == (T)0.0;
}

static uint32_t fz_bit(int st)
{
    return (st <= 0 && st > -32) ? (uint32_t)1u << (unsigned)(-st) : 0u;
}

#define B(st) ((uint32_t)1u << (unsigned)(-(st)))

static void fz_check_status(int st, uint32_t allowed, const char *fn)
{
    if ((fz_bit(st) & allowed) == 0u) {
        fz_fail("%s returned %d (%s), not a status it documents", fn, st,
                aoa_status_name(st));
    }
    if (strcmp(aoa_status_name(st), "AOA_ERR_UNKNOWN") == 0) {
        fz_fail("%s returned %d, which aoa_status_name() does not know", fn,
                st);
    }
}

/* ------------------------------------------------------------------ */
/* Guarded heap buffers.                                              */

#define FZ_GUARD 64u
#define FZ_PRE 0xA5u
#define FZ_POST 0x5Au

static void *fz_galloc(size_t size)
{
    unsigned char *b = (unsigned char *)malloc(2u * FZ_GUARD + size);
    if (b == NULL) abort();
    memset(b, (int)FZ_PRE, FZ_GUARD);
    memset(b + FZ_GUARD + size, (int)FZ_POST, FZ_GUARD);
    return b + FZ_GUARD;
}

static void fz_gcheck(const void *p, size_t size, const char *what)
{
    const unsigned char *b = (const unsigned char *)p - FZ_GUARD;
    size_t k;
    for (k = 0; k < FZ_GUARD; ++k) {
        if (b[k] != FZ_PRE) {
            fz_fail("%s: guard byte %u before the buffer overwritten",
                    what, (unsigned)(FZ_GUARD - k));
        }
        if (b[FZ_GUARD + size + k] != FZ_POST) {
            fz_fail("%s: guard byte %u after the buffer overwritten", what,
                    (unsigned)k);
        }
    }
}

static void fz_gfree(void *p)
{
    if (p != NULL) free((unsigned char *)p - FZ_GUARD);
}

/* An exact-size heap copy: ASan flags any read past it. */
static void *fz_dup(const void *src, size_t size)
{
    void *p = malloc(size > 0u ? size : 1u);
    if (p == NULL) abort();
    if (size > 0u) memcpy(p, src, size);
    return p;
}

/* ------------------------------------------------------------------ */
/* Output checks.                                                     */

static void fz_check_values(const T *v, int n, int st, const char *what)
{
    int k;
    for (k = 0; k < n; ++k) {
        if (st == AOA_OK && !fz_finite(v[k])) {
            fz_fail("%s[%d] = " T_FMT " with AOA_OK (must be finite)", what,
                    k, (double)v[k]);
        }
        if (st != AOA_OK && v[k] == v[k]) {
            fz_fail("%s[%d] = " T_FMT " after %s (must be NaN)", what, k,
                    (double)v[k], aoa_status_name(st));
        }
    }
}

static void fz_check_cis(const CIS_RESULT *r, int st, const char *fn)
{
    char what[96];
    snprintf(what, sizeof what, "%s: position", fn);
    fz_check_values(r->position, 3, st, what);
    snprintf(what, sizeof what, "%s: radius", fn);
    fz_check_values(&r->radius, 1, st, what);
    snprintf(what, sizeof what, "%s: sigma2_paper", fn);
    fz_check_values(&r->sigma2_paper, 1, st, what);
    snprintf(what, sizeof what, "%s: sigma2", fn);
    fz_check_values(&r->sigma2, 1, st, what);
    if (st == AOA_OK && (r->radius < (T)0.0 || r->sigma2 < (T)0.0 ||
                         r->sigma2_paper < (T)0.0)) {
        fz_fail("%s: negative radius/sigma2 with AOA_OK: " T_FMT " " T_FMT
                " " T_FMT, fn, (double)r->radius, (double)r->sigma2_paper,
                (double)r->sigma2);
    }
}

/* The position and covariance (upper triangle) of an MSD-WLS fit (also
 * FDE's): NaN unless st is AOA_OK, finite if it is. */
static void fz_check_fit(const T *position, const T *covariance, int st,
                         const char *fn)
{
    char what[96];
    snprintf(what, sizeof what, "%s: position", fn);
    fz_check_values(position, 3, st, what);
    snprintf(what, sizeof what, "%s: covariance", fn);
    fz_check_values(covariance, 6, st, what);
}

static void fz_check_wls(const WLS_RESULT *r, int st, const char *fn)
{
    char what[96];
    fz_check_fit(r->position, r->covariance, st, fn);
    snprintf(what, sizeof what, "%s: sigma2", fn);
    fz_check_values(&r->sigma2, 1, st, what);
    if (st == AOA_OK && r->sigma2 < (T)0.0) {
        fz_fail("%s: negative sigma2 " T_FMT " with AOA_OK", fn,
                (double)r->sigma2);
    }
    /* A covariance a Kalman filter can take has non-negative variances
     * (documented since the fuzzer found one below 0: regressions/). */
    if (st == AOA_OK && (r->covariance[0] < (T)0.0 ||
                         r->covariance[3] < (T)0.0 ||
                         r->covariance[5] < (T)0.0)) {
        fz_fail("%s: negative variance with AOA_OK: " T_FMT " " T_FMT
                " " T_FMT, fn, (double)r->covariance[0],
                (double)r->covariance[3], (double)r->covariance[5]);
    }
}

/* Finite, recognisable garbage: a missing NaN-fill shows. */
static void fz_arm(T *v, size_t n)
{
    size_t k;
    for (k = 0; k < n; ++k) v[k] = (T)(1234.5 + (double)k);
}

static void fz_same_bits(const void *a, const void *b, size_t n,
                         const char *what)
{
    if (memcmp(a, b, n) != 0) {
        fz_fail("%s: results differ in their bits (documented identical)",
                what);
    }
}

/* ------------------------------------------------------------------ */
/* Inputs and the status the documented check order implies.          */

/* Largest m a scene may have (past AOA_MAX_UAVS to reach TOO_MANY). */
#define FZ_MAXM (AOA_MAX_UAVS + 2)

typedef struct {
    size_t m;        /* UAV count passed (may exceed AOA_MAX_UAVS) */
    size_t filled;   /* entries allocated and filled: max(m, 0) */
    T (*pos)[3];
    T *az;
    T *el;
} fz_scene;

#if defined(FUZZ_SIMD)
#include "aoa_simd.h"

#define FZ_SIMD_N 17u /* two blocks of 8, four of 4, and a tail */

/* n copies of the scene's arrays (free with free()). */
static T *fz_simd_rep(const T *x, size_t count, size_t n)
{
    T *r = (T *)malloc((count > 0 ? count : 1u) * n * sizeof(T));
    size_t i;
    if (r == NULL) abort();
    for (i = 0; i < n && count > 0; ++i) memcpy(r + i * count, x, count * sizeof(T));
    return r;
}

/* The batch path's status and bits for each copy: the one-shot's (st,
 * out: width reals). */
static void fz_simd_compare(const int *sts, const T *outs, int st,
                            const T *out, size_t width, const char *what)
{
    size_t i;
    for (i = 0; i < FZ_SIMD_N; ++i) {
        if (sts[i] != st) {
            fz_fail("SIMD batch %s copy %zu: status %s, the one-shot %s", what,
                    i, aoa_status_name((aoa_status)sts[i]),
                    aoa_status_name((aoa_status)st));
        }
        if (memcmp(outs + i * width, out, width * sizeof(T)) != 0) {
            fz_fail("SIMD batch %s copy %zu: output bits differ from the "
                    "one-shot's", what, i);
        }
    }
}
#endif

/* m from one byte, mostly small, reaching 0 and AOA_MAX_UAVS + 2. */
static size_t fz_count(fz_src *s)
{
    const uint8_t b = fz_u8(s);
    if (b < 200u) return (size_t)(b % 12u);
    if (b < 245u) return (size_t)(b - 200u) + 12u;
    switch (b) {
    case 245: return AOA_MAX_UAVS - 1u;
    case 246: return AOA_MAX_UAVS;
    case 247: return AOA_MAX_UAVS + 1u;
    case 248: return AOA_MAX_UAVS + 2u;
    case 249: return 100u;
    default: return (size_t)(fz_u16(s) % (FZ_MAXM + 1u));
    }
}

/* K or passes from bytes: mostly small, also the limit, limit + 1, huge. */
static unsigned fz_iterations(fz_src *s, unsigned limit)
{
    const uint8_t b = fz_u8(s);
    if (b < 150u) return b % 8u;
    if (b < 200u) return (unsigned)(b - 150u) + 8u;
    switch (b) {
    case 200: case 201: return limit;
    case 202: case 203: return limit + 1u;
    case 204: return limit - 1u;
    case 205: return 0xFFFFFFFFu;
    case 206: return 0x80000000u;
    case 207: return fz_u32(s);
    default: /* large counts are slow (K m steps): 1 in 16 */
        return b < 240u ? (unsigned)(b - 208u) * 2u + 58u
                        : (unsigned)(fz_u16(s) % (limit + 2u));
    }
}

/* A UAV's bearing toward src (or from it) from pos, with noise. */
static void fz_bearing(const double src[3], const T pos[3], int from,
                       double noise, fz_src *s, T *az, T *el)
{
    double d[3], h, a, e;
    int k;
    for (k = 0; k < 3; ++k) d[k] = src[k] - (double)pos[k];
    if (from) {
        for (k = 0; k < 3; ++k) d[k] = -d[k];
    }
    h = sqrt(d[0] * d[0] + d[1] * d[1]);
    a = atan2(d[1], d[0]);
    e = atan2(d[2], h);
    if (noise > 0.0) {
        a += noise * fz_unit(s);
        e += noise * fz_unit(s);
    }
    switch (fz_u8(s) & 7u) { /* azimuth wraps: still within +-2 pi */
    case 0: if (a < 0.0) a += 6.283185307179586; break;
    case 1: if (a > 0.0) a -= 6.283185307179586; break;
    default: break;
    }
    *az = (T)a;
    *el = (T)e;
    if (*el > HALF_PI) *el = HALF_PI;
    if (*el < -HALF_PI) *el = -HALF_PI;
    if (*az > AZ_LIMIT) *az = AZ_LIMIT;
    if (*az < -AZ_LIMIT) *az = -AZ_LIMIT;
}

/* A plausible scene's geometry: a source in a cube of half-size L around
 * an offset O, bearing noise, a layout (degenerate cases included). */
typedef struct {
    double L, O, noise, grid, src[3], dir[3];
    unsigned layout;
    int from;
} fz_geom;

static void fz_geom_init(fz_src *s, fz_geom *g)
{
    static const double scales[] = {1.0, 10.0, 100.0, 1000.0, 1e4, 1e-3,
                                    300.0, 5e5};
    static const double offsets[] = {0.0, 0.0, 0.0, 1e3, 1e5, 1e7, -3e6,
                                     4e4};
    static const double noises[] = {0.0, 0.0, 1e-7, 1e-5, 1e-3, 1e-2, 0.05,
                                    0.3};
    int k;
    g->L = scales[fz_u8(s) & 7u];
    g->O = offsets[fz_u8(s) & 7u];
    g->noise = noises[fz_u8(s) & 7u];
    g->layout = fz_u8(s) % 16u;
    g->from = (fz_u8(s) & 1u) != 0u;
    g->grid = (double)(1u + (fz_u8(s) & 3u)) * g->L / 4.0;
    for (k = 0; k < 3; ++k) {
        g->src[k] = g->O + g->L * fz_unit(s);
        g->dir[k] = fz_unit(s);
    }
    if (g->layout == 3u) { /* grid ties: exact zero residuals */
        for (k = 0; k < 3; ++k) {
            g->src[k] = g->grid * floor(g->src[k] / g->grid);
        }
    }
}

/* UAV i of a scene of m (prev: UAV i - 1's position, or NULL). */
static void fz_geom_uav(fz_src *s, const fz_geom *g, size_t i, size_t m,
                        const T *prev, T p[3], T *az, T *el)
{
    const double L = g->L;
    const double t = fz_unit(s);
    int k;
    for (k = 0; k < 3; ++k) p[k] = (T)(g->O + L * fz_unit(s));
    p[2] = (T)(g->src[2] + L * (0.05 + fabs(fz_unit(s)))); /* above */
    switch (g->layout) {
    case 1: /* collinear with the source: ill-conditioned */
        for (k = 0; k < 3; ++k) p[k] = (T)(g->src[k] + L * t * g->dir[k]);
        break;
    case 2: /* all UAVs at one point */
        for (k = 0; k < 3; ++k) p[k] = (T)(g->O + L * g->dir[k]);
        break;
    case 3: /* grid */
        for (k = 0; k < 3; ++k) {
            p[k] = (T)(g->grid * floor((double)p[k] / g->grid));
        }
        break;
    case 4: /* one common height with the source: elevation 0 */
        p[2] = (T)g->src[2];
        break;
    case 5: /* UAV 0 on the source: zero range */
        if (i == 0u) {
            for (k = 0; k < 3; ++k) p[k] = (T)g->src[k];
        }
        break;
    case 6: /* a UAV straight above the source */
        if (i == m / 2u) {
            p[0] = (T)g->src[0];
            p[1] = (T)g->src[1];
        }
        break;
    case 7: /* coincident pairs */
        if (i % 2u == 1u && prev != NULL) {
            for (k = 0; k < 3; ++k) p[k] = prev[k];
        }
        break;
    case 8: /* below and above: mixed signs of elevation */
        if (i % 2u == 1u) p[2] = (T)(g->src[2] - ((double)p[2] - g->src[2]));
        break;
    case 9: /* tiny baseline around a far source */
        for (k = 0; k < 3; ++k) {
            p[k] = (T)(g->src[k] + L * 1e3 * g->dir[k] +
                       L * 1e-3 * fz_unit(s));
        }
        break;
    default:
        break;
    }
    fz_bearing(g->src, p, g->from, g->noise, s, az, el);
}

/* One value of a UAV replaced by a special or raw value. */
static void fz_perturb(fz_src *s, T p[3], T *az, T *el)
{
    const uint8_t which = fz_u8(s) % 5u;
    const T v = (fz_u8(s) & 1u) ? fz_special(s) : fz_raw(s);
    if (which < 3u) p[which] = v;
    else if (which == 3u) *az = v;
    else *el = v;
}

/* A plausible scene: the deep paths of the estimators. */
static void fz_make_scene(fz_src *s, fz_scene *sc, int perturb)
{
    fz_geom g;
    size_t i;
    fz_geom_init(s, &g);
    for (i = 0; i < sc->filled; ++i) {
        fz_geom_uav(s, &g, i, sc->filled, i > 0u ? sc->pos[i - 1u] : NULL,
                    sc->pos[i], &sc->az[i], &sc->el[i]);
    }
    if (perturb && sc->filled > 0u) { /* one value off the plausible set */
        const size_t j = fz_u8(s) % sc->filled;
        fz_perturb(s, sc->pos[j], &sc->az[j], &sc->el[j]);
    }
}

static void fz_scene_alloc(fz_scene *sc, size_t m)
{
    sc->m = m;
    sc->filled = m;
    sc->pos = (T(*)[3])malloc(m > 0u ? m * sizeof *sc->pos : 1u);
    sc->az = (T *)malloc(m > 0u ? m * sizeof(T) : 1u);
    sc->el = (T *)malloc(m > 0u ? m * sizeof(T) : 1u);
    if (sc->pos == NULL || sc->az == NULL || sc->el == NULL) abort();
}

static void fz_scene_free(fz_scene *sc)
{
    free(sc->pos);
    free(sc->az);
    free(sc->el);
}

static void fz_scene_fill(fz_src *s, fz_scene *sc, int mode)
{
    size_t i;
    int k;
    if (mode == FZ_SCENE || mode == FZ_SCENE_PLUS) {
        fz_make_scene(s, sc, mode == FZ_SCENE_PLUS);
        return;
    }
    for (i = 0; i < sc->filled; ++i) {
        for (k = 0; k < 3; ++k) sc->pos[i][k] = fz_value(s, mode, 1000.0);
        sc->az[i] = fz_value(s, mode, 7.0);
        sc->el[i] = fz_value(s, mode, 1.7);
    }
}

static void fz_dump_scene(const fz_scene *sc)
{
    size_t i;
    if (!fz_verbose) return;
    fprintf(stderr, "m = %lu\n", (unsigned long)sc->m);
    for (i = 0; i < sc->filled; ++i) {
        fprintf(stderr,
                "  uav %3lu: pos {" T_FMT ", " T_FMT ", " T_FMT "} az " T_FMT
                " el " T_FMT "   [%a %a %a %a %a]\n",
                (unsigned long)i, (double)sc->pos[i][0],
                (double)sc->pos[i][1], (double)sc->pos[i][2],
                (double)sc->az[i], (double)sc->el[i], (double)sc->pos[i][0],
                (double)sc->pos[i][1], (double)sc->pos[i][2],
                (double)sc->az[i], (double)sc->el[i]);
    }
}

static void fz_dump_vec(const char *name, const T *v, int n)
{
    int k;
    if (!fz_verbose) return;
    if (v == NULL) {
        fprintf(stderr, "%s = NULL\n", name);
        return;
    }
    fprintf(stderr, "%s = {", name);
    for (k = 0; k < n; ++k) {
        fprintf(stderr, "%s" T_FMT " (%a)", k ? ", " : "", (double)v[k],
                (double)v[k]);
    }
    fprintf(stderr, "}\n");
}

#define FZ_SOLVE 1 /* inputs valid: a solver-stage status follows */
#define FZ_ANY 2   /* an offset might overflow: the library decides */

/* The add-stage status for one UAV, origin given (the first UAV's
 * position): NONFINITE, RANGE, FZ_ANY (rel might overflow), or FZ_SOLVE. */
static int fz_expect_uav(const T origin[3], const T pos[3], T az, T el)
{
    int k;
    for (k = 0; k < 3; ++k) {
        if (!fz_finite(pos[k])) return AOA_ERR_NONFINITE;
    }
    if (!fz_finite(az) || !fz_finite(el)) return AOA_ERR_NONFINITE;
    if ((az < (T)0.0 ? -az : az) > AZ_LIMIT ||
        (el < (T)0.0 ? -el : el) > AZ_LIMIT) { /* one bound for both */
        return AOA_ERR_RANGE;
    }
    for (k = 0; k < 3; ++k) {
        const T r = pos[k] - origin[k];
        /* |rel| <= max/4 per axis keeps |a . rel| <= 3 max / 4: no
         * overflow can happen; beyond, AOA_ERR_OVERFLOW may. */
        if (!fz_finite(r) || r > T_MAX / (T)4.0 || r < -T_MAX / (T)4.0) {
            return FZ_ANY;
        }
    }
    return FZ_SOLVE;
}

static int fz_expect_uavs(const fz_scene *sc)
{
    size_t i;
    for (i = 0; i < sc->m; ++i) {
        const int e = fz_expect_uav(sc->pos[0], sc->pos[i], sc->az[i],
                                    sc->el[i]);
        if (e != FZ_SOLVE) return e;
    }
    return FZ_SOLVE;
}

static int fz_expect_sigma(const T *sigma)
{
    T va, ve;
    if (sigma == NULL) return FZ_SOLVE;
    if (!fz_finite(sigma[0]) || !fz_finite(sigma[1]) ||
        !(sigma[0] > (T)0.0) || !(sigma[1] > (T)0.0)) {
        return AOA_ERR_SIGMA;
    }
    va = sigma[0] * sigma[0];
    ve = sigma[1] * sigma[1];
    /* the squares must be normal numbers of T (include/aoa3d.h) */
    if (!(va >= T_MIN) || !(ve >= T_MIN) || !fz_finite(va) ||
        !fz_finite(ve)) {
        return AOA_ERR_SIGMA;
    }
    return FZ_SOLVE;
}

static int fz_expect_init(const T *init)
{
    if (init != NULL &&
        (!fz_finite(init[0]) || !fz_finite(init[1]) || !fz_finite(init[2]))) {
        return AOA_ERR_NONFINITE;
    }
    return FZ_SOLVE;
}

/* The status a one-shot call's documented check order gives before its own
 * arguments: pos, az or el NULL (nullc 1..3), M, work or out NULL
 * (nullc >= 4), then each UAV; FZ_SOLVE when all of them pass. */
static int fz_expect_oneshot(const fz_scene *sc, int nullc)
{
    if (nullc >= 1 && nullc <= 3) return AOA_ERR_NULL;
    if (sc->m < AOA_MIN_UAVS) return AOA_ERR_TOO_FEW;
    if (sc->m > AOA_MAX_UAVS) return AOA_ERR_TOO_MANY;
    if (nullc >= 4) return AOA_ERR_NULL; /* work (or out) */
    return fz_expect_uavs(sc);
}

/* After the UAVs: the count (K or P) against its limit, then the extra
 * input (fz_expect_init or fz_expect_sigma). */
static int fz_expect_count(unsigned count, unsigned limit,
                           int (*expect_extra)(const T *), const T *extra)
{
    return count > limit ? AOA_ERR_ITERATIONS : expect_extra(extra);
}

/* expected: a status, FZ_SOLVE (then st must be in solve_set) or FZ_ANY. */
static void fz_check_expected(int st, int expected, uint32_t solve_set,
                              const char *fn)
{
    if (expected == FZ_ANY) return;
    if (expected == FZ_SOLVE) {
        if ((fz_bit(st) & solve_set) == 0u) {
            fz_fail("%s returned %s for valid inputs (a solver-stage status "
                    "expected)", fn, aoa_status_name(st));
        }
        return;
    }
    if (st != expected) {
        fz_fail("%s returned %s, the documented check order gives %s", fn,
                aoa_status_name(st), aoa_status_name(expected));
    }
}

/* Optional vector (init: 3, sigma: 2): NULL or an exact heap block. */
static T *fz_opt_vec(fz_src *s, int mode, int n, double typical)
{
    const uint8_t b = fz_u8(s);
    T *v;
    int k;
    if ((b & 1u) == 0u) return NULL;
    v = (T *)malloc((size_t)n * sizeof(T));
    if (v == NULL) abort();
    for (k = 0; k < n; ++k) {
        if (mode >= FZ_SCENE && (b & 6u) != 0u) {
            v[k] = (T)(typical * (1.0 + fz_unit(s)));
        } else {
            v[k] = fz_value(s, mode, typical);
        }
    }
    return v;
}

/* CIS's K and start point, or MSD-WLS's P and sigmas: the count (0 ..
 * limit + 1), then the optional extra input of n values (NULL by mode). */
static unsigned fz_count_extra(fz_src *s, int mode, unsigned limit, int n,
                               double typical, T **extra)
{
    const unsigned count = fz_iterations(s, limit);
    *extra = fz_opt_vec(s, mode, n, typical);
    return count;
}

/* The first m UAV records bit for bit (a record is T's only: no padding). */
static int fz_state_equal_prefix(const STATE *a, const STATE *b, size_t m)
{
    return m == 0 || memcmp(a->uav, b->uav, m * sizeof a->uav[0]) == 0;
}

/* Shared state objects, allocated once (guarded heap blocks). */
static STATE *fz_work;
static STATE *fz_work2;
static STATE *fz_snap;

int LLVMFuzzerInitialize(int *argc, char ***argv)
{
    const char *v = getenv("FUZZ_VERBOSE");
    (void)argc;
    (void)argv;
    fz_verbose = v != NULL && v[0] != '\0' && v[0] != '0';
    fz_special_init();
    fz_work = (STATE *)fz_galloc(sizeof(STATE));
    fz_work2 = (STATE *)fz_galloc(sizeof(STATE));
    fz_snap = (STATE *)malloc(sizeof(STATE));
    if (fz_snap == NULL) abort();
    return 0;
}

/* Scratch `work` contents "do not matter": fill them with garbage
 * (NaN patterns included) so reading a stale entry would show. */
static void fz_dirty(STATE *w, fz_src *s)
{
    memset(w, (int)fz_u8(s), sizeof *w);
}

/* The incremental sequence reset + add each UAV, as the one-shot forms
 * document they are; returns the first failing status or AOA_OK. */
static int fz_build(STATE *w, const fz_scene *sc)
{
    size_t i;
    int st = SFX(aoa_reset)(w);
    for (i = 0; st == AOA_OK && i < sc->m; ++i) {
        st = SFX(aoa_add)(w, sc->pos[i], sc->az[i], sc->el[i]);
    }
    return st;
}

/* Required-pointer NULL choice: 0 = none, else which one (rare). */
static int fz_null_choice(fz_src *s)
{
    const uint8_t b = fz_u8(s);
    return b < 244u ? 0 : 1 + (int)(b - 244u) % 6;
}

#define SET_ADD                                                             \
    (B(AOA_OK) | B(AOA_ERR_NULL) | B(AOA_ERR_NONFINITE) | B(AOA_ERR_RANGE) | \
     B(AOA_ERR_TOO_MANY) | B(AOA_ERR_OVERFLOW))
#define SET_MSD_SOLVE                                                       \
    (B(AOA_OK) | B(AOA_ERR_ILL_CONDITIONED) | B(AOA_ERR_OVERFLOW))
#define SET_MSD                                                             \
    (B(AOA_OK) | B(AOA_ERR_NULL) | B(AOA_ERR_TOO_FEW) |                     \
     B(AOA_ERR_ILL_CONDITIONED) | B(AOA_ERR_OVERFLOW))
/* CIS: DEGENERATE when every UAV is at u_K (its noise estimates undefined) */
#define SET_CIS_SOLVE (SET_MSD_SOLVE | B(AOA_ERR_DEGENERATE))
#define SET_CIS                                                             \
    (SET_MSD | B(AOA_ERR_ITERATIONS) | B(AOA_ERR_NONFINITE) |               \
     B(AOA_ERR_DEGENERATE))
#define SET_WLS_SOLVE (SET_MSD_SOLVE | B(AOA_ERR_DEGENERATE))
#define SET_WLS                                                             \
    (SET_MSD | B(AOA_ERR_ITERATIONS) | B(AOA_ERR_SIGMA) |                   \
     B(AOA_ERR_DEGENERATE))

/* ================================================================== */
#if defined(FUZZ_TARGET_MSD_LS) || defined(FUZZ_TARGET_CIS) ||          \
    defined(FUZZ_TARGET_MSD_WLS)

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    fz_src src;
    fz_scene sc;
    int mode, nullc, st, expected;
    T *pos_copy, *az_copy, *el_copy;
    size_t bytes;
#if defined(FUZZ_TARGET_CIS)
    const char *fn = "aoa_" FUZZ_NAME;
    unsigned iters;
    T *init;
    CIS_RESULT *out, *ref;
    T *msd;
#elif defined(FUZZ_TARGET_MSD_WLS)
    const char *fn = "aoa_" FUZZ_NAME;
    unsigned passes;
    T *sigma;
    WLS_RESULT *out, *ref;
    T *msd;
#else
    const char *fn = "aoa_" FUZZ_NAME;
    T *out, *ref;
#endif

    fz_src_init(&src, data, size);
    mode = (int)(fz_u8(&src) & 3u);
    nullc = fz_null_choice(&src);
    fz_scene_alloc(&sc, fz_count(&src));
#if defined(FUZZ_TARGET_CIS)
    iters = fz_count_extra(&src, mode, AOA_MAX_ITERATIONS, 3, 1000.0, &init);
#elif defined(FUZZ_TARGET_MSD_WLS)
    passes = fz_count_extra(&src, mode, AOA_MAX_PASSES, 2, 0.01, &sigma);
#endif
    fz_scene_fill(&src, &sc, mode);
    bytes = sc.m * sizeof(T);
    pos_copy = (T *)fz_dup(sc.pos, 3u * bytes);
    az_copy = (T *)fz_dup(sc.az, bytes);
    el_copy = (T *)fz_dup(sc.el, bytes);
    fz_dirty(fz_work, &src);

    if (fz_verbose) {
        fprintf(stderr, "[%s] mode %d, null choice %d\n", FUZZ_NAME, mode,
                nullc);
        fz_dump_scene(&sc);
#if defined(FUZZ_TARGET_CIS)
        fprintf(stderr, "K = %u\n", iters);
        fz_dump_vec("init", init, 3);
#elif defined(FUZZ_TARGET_MSD_WLS)
        fprintf(stderr, "passes = %u\n", passes);
        fz_dump_vec("sigma", sigma, 2);
#endif
    }

    expected = fz_expect_oneshot(&sc, nullc);
#if defined(FUZZ_TARGET_CIS)
    if (expected == FZ_SOLVE) {
        expected = fz_expect_count(iters, AOA_MAX_ITERATIONS, fz_expect_init,
                                   init);
    }
#elif defined(FUZZ_TARGET_MSD_WLS)
    if (expected == FZ_SOLVE) {
        expected = fz_expect_count(passes, AOA_MAX_PASSES, fz_expect_sigma,
                                   sigma);
    }
#endif

#if defined(FUZZ_TARGET_MSD_LS)
    out = (T *)fz_galloc(3u * sizeof(T));
    fz_arm(out, 3u);
    if (nullc == 4) nullc = 5; /* msd_ls has no work: NULL out instead */
    st = SFX(aoa_msd_ls)(nullc == 1 ? NULL : (const T(*)[3])sc.pos,
                         nullc == 2 ? NULL : sc.az, nullc == 3 ? NULL : sc.el,
                         sc.m, nullc >= 4 ? NULL : out);
    VLOG("status %s\n", aoa_status_name(st));
    fz_check_status(st, SET_MSD | SET_ADD, fn);
    fz_check_expected(st, expected, SET_MSD_SOLVE, fn);
    fz_gcheck(out, 3u * sizeof(T), "msd_ls out");
    if (nullc < 4) fz_check_values(out, 3, st, fn);
    if (fz_verbose) fz_dump_vec("position", out, 3);
#elif defined(FUZZ_TARGET_CIS)
    out = (CIS_RESULT *)fz_galloc(sizeof *out);
    fz_arm(out->position, 3u);
    fz_arm(&out->radius, 3u);
    st = SFX(aoa_cis)(nullc == 1 ? NULL : (const T(*)[3])sc.pos,
                      nullc == 2 ? NULL : sc.az, nullc == 3 ? NULL : sc.el,
                      sc.m, iters, init, nullc == 4 ? NULL : fz_work,
                      nullc >= 5 ? NULL : out);
    VLOG("status %s\n", aoa_status_name(st));
    fz_check_status(st, SET_CIS | SET_ADD, fn);
    fz_check_expected(st, expected, SET_CIS_SOLVE, fn);
    fz_gcheck(out, sizeof *out, "cis out");
    fz_gcheck(fz_work, sizeof(STATE), "cis work");
    if (nullc < 5) fz_check_cis(out, st, fn);
    if (fz_verbose) {
        fz_dump_vec("position", out->position, 3);
        fz_dump_vec("radius, sigma2_paper, sigma2", &out->radius, 3);
    }
#else
    out = (WLS_RESULT *)fz_galloc(sizeof *out);
    fz_arm(out->position, 3u);
    fz_arm(out->covariance, 6u);
    fz_arm(&out->sigma2, 1u);
    st = SFX(aoa_msd_wls)(nullc == 1 ? NULL : (const T(*)[3])sc.pos,
                          nullc == 2 ? NULL : sc.az,
                          nullc == 3 ? NULL : sc.el, sc.m, passes, sigma,
                          nullc == 4 ? NULL : fz_work,
                          nullc >= 5 ? NULL : out);
    VLOG("status %s\n", aoa_status_name(st));
    fz_check_status(st, SET_WLS | SET_ADD, fn);
    fz_check_expected(st, expected, SET_WLS_SOLVE, fn);
    fz_gcheck(out, sizeof *out, "msd_wls out");
    fz_gcheck(fz_work, sizeof(STATE), "msd_wls work");
    if (nullc < 5) fz_check_wls(out, st, fn);
    if (fz_verbose) {
        fz_dump_vec("position", out->position, 3);
        fz_dump_vec("covariance", out->covariance, 6);
        fz_dump_vec("sigma2", &out->sigma2, 1);
    }
#endif

    if (memcmp(pos_copy, sc.pos, 3u * bytes) != 0 ||
        memcmp(az_copy, sc.az, bytes) != 0 ||
        memcmp(el_copy, sc.el, bytes) != 0) {
        fz_fail("%s wrote to its const input arrays", fn);
    }

#if defined(FUZZ_SIMD) && defined(FUZZ_TARGET_MSD_LS)
    if (nullc == 0) {
        T *bp = fz_simd_rep(&sc.pos[0][0], 3u * sc.m, FZ_SIMD_N);
        T *ba = fz_simd_rep(sc.az, sc.m, FZ_SIMD_N);
        T *be = fz_simd_rep(sc.el, sc.m, FZ_SIMD_N);
        T *bo = (T *)malloc(FZ_SIMD_N * 3u * sizeof(T));
        int sts[FZ_SIMD_N];
        if (bo == NULL) abort();
        aoa_simd_set(aoa_simd_best());
        SFX(aoa_simd_msd_ls)(bp, ba, be, NULL, sc.m, FZ_SIMD_N, bo, sts);
        fz_simd_compare(sts, bo, st, out, 3u, "msd_ls");
        free(bp);
        free(ba);
        free(be);
        free(bo);
    }
#elif defined(FUZZ_SIMD) && defined(FUZZ_TARGET_CIS)
    if (nullc == 0) {
        T *bp = fz_simd_rep(&sc.pos[0][0], 3u * sc.m, FZ_SIMD_N);
        T *ba = fz_simd_rep(sc.az, sc.m, FZ_SIMD_N);
        T *be = fz_simd_rep(sc.el, sc.m, FZ_SIMD_N);
        T *bi = init != NULL ? fz_simd_rep(init, 3u, FZ_SIMD_N) : NULL;
        T *bo = (T *)malloc(FZ_SIMD_N * 6u * sizeof(T));
        int sts[FZ_SIMD_N];
        if (bo == NULL) abort();
        aoa_simd_set(aoa_simd_best());
        SFX(aoa_simd_cis)(bp, ba, be, NULL, sc.m, iters, bi, FZ_SIMD_N,
                          fz_work, bo, sts);
        fz_simd_compare(sts, bo, st, (const T *)out, 6u, "cis");
        free(bp);
        free(ba);
        free(be);
        free(bi);
        free(bo);
    }
#elif defined(FUZZ_SIMD) && defined(FUZZ_TARGET_MSD_WLS)
    if (nullc == 0) {
        T *bp = fz_simd_rep(&sc.pos[0][0], 3u * sc.m, FZ_SIMD_N);
        T *ba = fz_simd_rep(sc.az, sc.m, FZ_SIMD_N);
        T *be = fz_simd_rep(sc.el, sc.m, FZ_SIMD_N);
        T *bs = sigma != NULL ? fz_simd_rep(sigma, 2u, FZ_SIMD_N) : NULL;
        T *bo = (T *)malloc(FZ_SIMD_N * 10u * sizeof(T));
        int sts[FZ_SIMD_N];
        if (bo == NULL) abort();
        aoa_simd_set(aoa_simd_best());
        SFX(aoa_simd_msd_wls)(bp, ba, be, NULL, sc.m, passes, bs, FZ_SIMD_N,
                              fz_work, bo, sts);
        fz_simd_compare(sts, bo, st, (const T *)out, 10u, "msd_wls");
        free(bp);
        free(ba);
        free(be);
        free(bs);
        free(bo);
    }
#endif

    /* Documented identities, when the call had all its buffers. */
    if (nullc == 0 && sc.m >= AOA_MIN_UAVS && sc.m <= AOA_MAX_UAVS) {
        int st2 = fz_build(fz_work2, &sc);
#if defined(FUZZ_TARGET_MSD_LS)
        ref = (T *)fz_galloc(3u * sizeof(T));
        fz_arm(ref, 3u);
        if (st2 == AOA_OK) st2 = SFX(aoa_solve_msd_ls)(fz_work2, ref);
        if (st2 != st) {
            fz_fail("aoa_msd_ls gave %s, reset + add + solve_msd_ls gave %s "
                    "(documented: same result)", aoa_status_name(st),
                    aoa_status_name(st2));
        }
        if (st == AOA_OK) {
            fz_same_bits(out, ref, 3u * sizeof(T),
                         "aoa_msd_ls vs reset + add + aoa_solve_msd_ls");
        }
        fz_gfree(ref);
#elif defined(FUZZ_TARGET_CIS)
        ref = (CIS_RESULT *)fz_galloc(sizeof *ref);
        if (st2 == AOA_OK) st2 = SFX(aoa_solve_cis)(fz_work2, iters, init, ref);
        if (st2 != st) {
            fz_fail("aoa_cis gave %s, reset + add + solve_cis gave %s",
                    aoa_status_name(st), aoa_status_name(st2));
        }
        if (st == AOA_OK) {
            fz_same_bits(out, ref, sizeof *ref,
                         "aoa_cis vs reset + add + aoa_solve_cis");
        }
        fz_gfree(ref);
        if (iters == 0u && init == NULL && st == AOA_OK) {
            msd = (T *)fz_galloc(3u * sizeof(T));
            if (SFX(aoa_msd_ls)((const T(*)[3])sc.pos, sc.az, sc.el, sc.m,
                                msd) != AOA_OK) {
                fz_fail("CIS K = 0 succeeded where MSD-LS failed");
            }
            fz_same_bits(out->position, msd, 3u * sizeof(T),
                         "CIS K = 0, init NULL vs MSD-LS");
            fz_gfree(msd);
        }
#else
        ref = (WLS_RESULT *)fz_galloc(sizeof *ref);
        if (st2 == AOA_OK) st2 = SFX(aoa_solve_msd_wls)(fz_work2, passes, sigma, ref);
        if (st2 != st) {
            fz_fail("aoa_msd_wls gave %s, reset + add + solve_msd_wls gave %s",
                    aoa_status_name(st), aoa_status_name(st2));
        }
        if (st == AOA_OK) {
            fz_same_bits(out, ref, sizeof *ref,
                         "aoa_msd_wls vs reset + add + aoa_solve_msd_wls");
        }
        fz_gfree(ref);
        if (passes == 0u && st == AOA_OK) {
            msd = (T *)fz_galloc(3u * sizeof(T));
            if (SFX(aoa_msd_ls)((const T(*)[3])sc.pos, sc.az, sc.el, sc.m,
                                msd) != AOA_OK) {
                fz_fail("MSD-WLS P = 0 succeeded where MSD-LS failed");
            }
            fz_same_bits(out->position, msd, 3u * sizeof(T),
                         "MSD-WLS P = 0 vs MSD-LS");
            fz_gfree(msd);
        }
#endif
        fz_gcheck(fz_work2, sizeof(STATE), "reference work state");
    }

    fz_gfree(out);
#if defined(FUZZ_TARGET_CIS)
    free(init);
#elif defined(FUZZ_TARGET_MSD_WLS)
    free(sigma);
#endif
    free(pos_copy);
    free(az_copy);
    free(el_copy);
    fz_scene_free(&sc);
    return 0;
}

/* ================================================================== */
#elif defined(FUZZ_TARGET_INCREMENTAL)

/*
 * A sequence of operations on one state: reset, add (one UAV: raw, mixed or
 * from a plausible scene), bulk add (a whole scene, up to past the
 * capacity), solve_msd_ls / solve_cis / solve_msd_wls with bytes-chosen K, passes,
 * init and sigma, and the NULL-pointer forms.  A shadow copy of the UAVs
 * accepted since the last reset lets every solve be compared with the
 * one-shot form over the same arrays (documented: the same bits).
 */

#define FZ_MAX_OPS 48

static fz_scene fz_shadow; /* accepted UAVs, capacity AOA_MAX_UAVS */

static void fz_snapshot(const STATE *s)
{
    memcpy(fz_snap, s, sizeof *s);
}

static void fz_state_unchanged(const STATE *s, const char *what)
{
    if (memcmp(fz_snap, s, sizeof *s) != 0) {
        fz_fail("%s changed the state (documented: state unchanged)", what);
    }
}

/* One add with every check: status, expected status, state rules. */
static void fz_do_add(STATE *s, const T pos_in[3], T az, T el, int null_pos,
                      int null_state)
{
    T *pos = (T *)fz_dup(pos_in, 3u * sizeof(T));
    const size_t m0 = s->m;
    int st, expected;
    fz_snapshot(s);
    if (null_state || null_pos) {
        expected = AOA_ERR_NULL;
    } else if (m0 >= AOA_MAX_UAVS) {
        expected = AOA_ERR_TOO_MANY;
    } else {
        expected = fz_expect_uav(m0 == 0u ? pos : fz_shadow.pos[0], pos, az,
                                 el);
        if (expected == FZ_SOLVE) expected = AOA_OK;
    }
    st = SFX(aoa_add)(null_state ? NULL : s, null_pos ? NULL : pos, az, el);
    VLOG("  add {" T_FMT ", " T_FMT ", " T_FMT "} az " T_FMT " el " T_FMT
         " [%a %a %a %a %a]%s%s -> %s\n",
         (double)pos[0], (double)pos[1], (double)pos[2], (double)az,
         (double)el, (double)pos[0], (double)pos[1], (double)pos[2],
         (double)az, (double)el, null_pos ? " pos=NULL" : "",
         null_state ? " s=NULL" : "", aoa_status_name(st));
    fz_check_status(st, SET_ADD, "aoa_add");
    if (expected != FZ_ANY && st != expected) {
        fz_fail("aoa_add returned %s, the documented checks give %s",
                aoa_status_name(st), aoa_status_name(expected));
    }
    fz_gcheck(s, sizeof *s, "state");
    if (memcmp(pos, pos_in, 3u * sizeof(T)) != 0) {
        fz_fail("aoa_add wrote to its const pos");
    }
    if (st != AOA_OK) {
        fz_state_unchanged(s, "a failing aoa_add");
    } else {
        if (s->m != m0 + 1u) fz_fail("aoa_add OK but m %lu -> %lu",
                                     (unsigned long)m0, (unsigned long)s->m);
        if (!fz_state_equal_prefix(s, fz_snap, m0) ||
            (m0 > 0u && memcmp(s->origin, fz_snap->origin,
                               sizeof s->origin) != 0)) {
            fz_fail("aoa_add OK changed the UAVs already stored");
        }
        memcpy(fz_shadow.pos[m0], pos_in, 3u * sizeof(T));
        fz_shadow.az[m0] = az;
        fz_shadow.el[m0] = el;
        fz_shadow.m = m0 + 1u;
    }
    free(pos);
}

static void fz_do_reset(STATE *s, int null_state)
{
    const int st = SFX(aoa_reset)(null_state ? NULL : s);
    VLOG("  reset%s -> %s\n", null_state ? " (NULL)" : "",
         aoa_status_name(st));
    fz_check_status(st, B(AOA_OK) | B(AOA_ERR_NULL), "aoa_reset");
    if (st != (null_state ? AOA_ERR_NULL : AOA_OK)) {
        fz_fail("aoa_reset returned %s", aoa_status_name(st));
    }
    fz_gcheck(s, sizeof *s, "state");
    if (!null_state) {
        if (s->m != 0u) fz_fail("aoa_reset left m = %lu",
                                (unsigned long)s->m);
        fz_shadow.m = 0u;
    }
}

/* The one-shot form over the shadow arrays (exact-size copies). */
static int fz_oneshot_prepare(fz_scene *c)
{
    fz_scene_alloc(c, fz_shadow.m);
    if (fz_shadow.m > 0u) {
        memcpy(c->pos, fz_shadow.pos, fz_shadow.m * sizeof *c->pos);
        memcpy(c->az, fz_shadow.az, fz_shadow.m * sizeof(T));
        memcpy(c->el, fz_shadow.el, fz_shadow.m * sizeof(T));
    }
    return 0;
}

/* The status the inputs decide for a solve, in the documented check
 * order: NULL pointers, too few UAVs, a count past its limit, then what
 * the optional input decides (rest: FZ_SOLVE, any solve status). */
static int fz_expect_solve(const STATE *s, int null_state, int null_out,
                           unsigned count, unsigned limit, int by_extra)
{
    return (null_state || null_out) ? AOA_ERR_NULL
           : s->m < AOA_MIN_UAVS    ? AOA_ERR_TOO_FEW
           : count > limit          ? AOA_ERR_ITERATIONS
                                    : by_extra;
}

/* " s=NULL", " out=NULL", both or "" for the log. */
static const char *fz_nulls(int null_state, int null_out)
{
    return null_state ? (null_out ? " s=NULL out=NULL" : " s=NULL")
                      : (null_out ? " out=NULL" : "");
}

/* What the checks after a solve need to know of the entry point. */
typedef struct {
    const char *fn, *oneshot; /* "aoa_solve_cis", and its one-shot form */
    uint32_t set, solve_set;  /* its documented statuses; of the solve */
    const char *extra;        /* the optional input's name, or NULL */
    int n_extra;
    size_t min_m; /* fewest UAVs for which the one-shot is compared */
    int work;     /* the one-shot form takes a work state */
} fz_solve_desc;

static const fz_solve_desc fz_msd_desc = {
    "aoa_solve_msd_ls", "aoa_msd_ls", SET_MSD, SET_MSD_SOLVE, NULL, 0, 0u, 0};
static const fz_solve_desc fz_cis_desc = {
    "aoa_solve_cis", "aoa_cis", SET_CIS, SET_CIS_SOLVE, "    init", 3,
    AOA_MIN_UAVS, 1};
static const fz_solve_desc fz_wls_desc = {
    "aoa_solve_msd_wls", "aoa_msd_wls", SET_WLS, SET_WLS_SOLVE, "    sigma", 2,
    AOA_MIN_UAVS, 1};

/* The checks every solve gets: its status within its documented set and
 * the one the inputs decide, guard bytes intact, the state unchanged
 * (count: " K 3" etc. for the log). */
static void fz_solve_checks(const fz_solve_desc *d, const STATE *s, int st,
                            int expected, const char *count, const T *extra,
                            const void *out, size_t out_size)
{
    VLOG("  %s (m %lu)%s -> %s\n", d->fn, (unsigned long)s->m, count,
         aoa_status_name(st));
    if (fz_verbose && d->extra != NULL) {
        fz_dump_vec(d->extra, extra, d->n_extra);
    }
    fz_check_status(st, d->set, d->fn);
    fz_check_expected(st, expected, d->solve_set, d->fn);
    fz_gcheck(out, out_size, d->fn);
    fz_gcheck(s, sizeof *s, "state");
    fz_state_unchanged(s, d->fn);
}

/* Whether the one-shot comparison applies; if so the scene c holds the
 * accepted UAVs and the work state is dirtied. */
static int fz_oneshot_due(const fz_solve_desc *d, const STATE *s,
                          int null_state, int null_out, fz_scene *c,
                          fz_src *src)
{
    if (null_state || null_out || s->m < d->min_m || s->m > AOA_MAX_UAVS) {
        return 0;
    }
    fz_oneshot_prepare(c);
    if (d->work) {
        fz_dirty(fz_work2, src);
    }
    return 1;
}

/* Documented identity: the one-shot form over the same UAVs (status st2,
 * result ref) gives the solve's status, and on success its bits. */
static void fz_oneshot_done(const fz_solve_desc *d, int st, int st2,
                            const void *out, const void *ref, size_t size,
                            fz_scene *c)
{
    char what[96];
    if (st2 != st) {
        fz_fail("%s gave %s, %s over the same UAVs %s", d->fn,
                aoa_status_name(st), d->oneshot, aoa_status_name(st2));
    }
    if (st == AOA_OK) {
        snprintf(what, sizeof what, "%s vs %s", d->fn, d->oneshot);
        fz_same_bits(out, ref, size, what);
    }
    if (d->work) {
        fz_gcheck(fz_work2, sizeof(STATE), "one-shot work");
    }
    fz_scene_free(c);
}

static void fz_do_msd(STATE *s, fz_src *src, int null_state, int null_out)
{
    T *out = (T *)fz_galloc(3u * sizeof(T));
    T *ref = (T *)fz_galloc(3u * sizeof(T));
    fz_scene c;
    int st, expected;
    fz_arm(out, 3u);
    fz_snapshot(s);
    expected = fz_expect_solve(s, null_state, null_out, 0u, 0u, FZ_SOLVE);
    st = SFX(aoa_solve_msd_ls)(null_state ? NULL : s, null_out ? NULL : out);
    fz_solve_checks(&fz_msd_desc, s, st, expected, fz_nulls(null_state, null_out),
                    NULL, out, 3u * sizeof(T));
    if (!null_out) fz_check_values(out, 3, st, "aoa_solve_msd_ls: position");
    if (fz_oneshot_due(&fz_msd_desc, s, null_state, null_out, &c, src)) {
        fz_arm(ref, 3u);
        fz_oneshot_done(&fz_msd_desc, st,
                        SFX(aoa_msd_ls)((const T(*)[3])c.pos, c.az, c.el,
                                        c.m, ref),
                        out, ref, 3u * sizeof(T), &c);
    }
    fz_gfree(out);
    fz_gfree(ref);
}

/* CIS and MSD-WLS solves: one body, these adapters for what differs. */
typedef struct {
    const fz_solve_desc *d;
    unsigned limit;    /* AOA_MAX_ITERATIONS, AOA_MAX_PASSES */
    const char *tag;   /* " K", " P" for the log */
    int n_extra;       /* optional input: init (3), sigma (2) */
    double scale;      /* its raw scale for fz_opt_vec */
    size_t size;       /* result struct */
    int (*expect_extra)(const T *extra);
    void (*arm)(void *out);
    int (*solve)(STATE *s, unsigned count, const T *extra, void *out);
    int (*oneshot)(const fz_scene *c, unsigned count, const T *extra,
                   void *out);
    void (*check)(const void *out, int st, const char *fn);
} fz_ext_solver;

static void fz_cis_arm(void *out)
{
    CIS_RESULT *r = (CIS_RESULT *)out;
    fz_arm(r->position, 3u);
    fz_arm(&r->radius, 3u);
}
static int fz_cis_solve(STATE *s, unsigned k, const T *init, void *out)
{
    return SFX(aoa_solve_cis)(s, k, init, (CIS_RESULT *)out);
}
static int fz_cis_oneshot(const fz_scene *c, unsigned k, const T *init,
                          void *out)
{
    return SFX(aoa_cis)((const T(*)[3])c->pos, c->az, c->el, c->m, k, init,
                        fz_work2, (CIS_RESULT *)out);
}
static void fz_cis_check(const void *out, int st, const char *fn)
{
    fz_check_cis((const CIS_RESULT *)out, st, fn);
}
static void fz_wls_arm(void *out)
{
    WLS_RESULT *r = (WLS_RESULT *)out;
    fz_arm(r->position, 3u);
    fz_arm(r->covariance, 6u);
    fz_arm(&r->sigma2, 1u);
}
static int fz_wls_solve(STATE *s, unsigned p, const T *sigma, void *out)
{
    return SFX(aoa_solve_msd_wls)(s, p, sigma, (WLS_RESULT *)out);
}
static int fz_wls_oneshot(const fz_scene *c, unsigned p, const T *sigma,
                          void *out)
{
    return SFX(aoa_msd_wls)((const T(*)[3])c->pos, c->az, c->el, c->m, p,
                            sigma, fz_work2, (WLS_RESULT *)out);
}
static void fz_wls_check(const void *out, int st, const char *fn)
{
    fz_check_wls((const WLS_RESULT *)out, st, fn);
}

static const fz_ext_solver fz_cis_solver = {
    &fz_cis_desc, AOA_MAX_ITERATIONS, " K", 3, 1000.0, sizeof(CIS_RESULT),
    fz_expect_init, fz_cis_arm, fz_cis_solve, fz_cis_oneshot, fz_cis_check};
static const fz_ext_solver fz_wls_solver = {
    &fz_wls_desc, AOA_MAX_PASSES, " P", 2, 0.01, sizeof(WLS_RESULT),
    fz_expect_sigma, fz_wls_arm, fz_wls_solve, fz_wls_oneshot, fz_wls_check};

static void fz_do_ext(const fz_ext_solver *v, STATE *s, fz_src *src, int mode,
                      int null_state, int null_out)
{
    const unsigned count = fz_iterations(src, v->limit);
    T *extra = fz_opt_vec(src, mode, v->n_extra, v->scale);
    void *out = fz_galloc(v->size);
    void *ref = fz_galloc(v->size);
    fz_scene c;
    char log[64];
    int st, expected;
    if (v == &fz_cis_solver && extra != NULL && mode >= FZ_SCENE &&
        s->m > 0u) {
        int k; /* a CIS start near the UAVs: meaningful iterations */
        for (k = 0; k < 3; ++k) extra[k] = extra[k] / (T)100.0 + s->origin[k];
    }
    v->arm(out);
    fz_snapshot(s);
    expected = fz_expect_solve(s, null_state, null_out, count, v->limit,
                               v->expect_extra(extra));
    st = v->solve(null_state ? NULL : s, count, extra, null_out ? NULL : out);
    snprintf(log, sizeof log, "%s %u%s", v->tag, count,
             fz_nulls(null_state, null_out));
    fz_solve_checks(v->d, s, st, expected, log, extra, out, v->size);
    if (!null_out) v->check(out, st, v->d->fn);
    if (fz_oneshot_due(v->d, s, null_state, null_out, &c, src)) {
        fz_oneshot_done(v->d, st, v->oneshot(&c, count, extra, ref), out, ref,
                        v->size, &c);
    }
    fz_gfree(out);
    fz_gfree(ref);
    free(extra);
}

/* The next UAV of this input: from its scene (SCENE modes: one source for
 * the whole sequence, so the adds agree), or raw/mixed values. */
typedef struct {
    fz_geom g;
    size_t i;
    T prev[3];
} fz_seq;

static void fz_next_uav(fz_src *src, int mode, fz_seq *q, T p[3], T *az,
                        T *el)
{
    int k;
    if (mode >= FZ_SCENE) {
        fz_geom_uav(src, &q->g, q->i, 8u, q->i > 0u ? q->prev : NULL, p, az,
                    el);
        if (mode == FZ_SCENE_PLUS && fz_u8(src) < 24u) {
            fz_perturb(src, p, az, el);
        }
    } else {
        for (k = 0; k < 3; ++k) p[k] = fz_value(src, mode, 1000.0);
        *az = fz_value(src, mode, 7.0);
        *el = fz_value(src, mode, 1.7);
    }
    memcpy(q->prev, p, sizeof q->prev);
    q->i += 1u;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    fz_src src;
    STATE *s = fz_work;
    int mode, op;
    fz_seq q;
    T p[3], az, el;

    if (fz_shadow.pos == NULL) fz_scene_alloc(&fz_shadow, AOA_MAX_UAVS);
    fz_src_init(&src, data, size);
    mode = (int)(fz_u8(&src) & 3u);
    memset(&q, 0, sizeof q);
    if (mode >= FZ_SCENE) fz_geom_init(&src, &q.g);
    VLOG("[%s] mode %d\n", FUZZ_NAME, mode);
    fz_dirty(s, &src); /* reset must make any garbage a valid empty state */
    fz_do_reset(s, 0);

    for (op = 0; op < FZ_MAX_OPS; ++op) {
        const uint8_t b = fz_u8(&src);
        const int null_a = fz_u8(&src) >= 250u;
        const int null_b = !null_a && fz_u8(&src) >= 250u;
        if (src.i >= src.n && op > 0) break; /* input used up: stop */
        switch (b % 16u) {
        case 0:
            fz_do_reset(s, null_a);
            if (!null_a) q.i = 0u;
            break;
        case 1: case 2: case 3: case 4: case 5: /* add one UAV */
            fz_next_uav(&src, mode, &q, p, &az, &el);
            fz_do_add(s, p, az, el, null_a, null_b);
            break;
        case 6: case 7: { /* bulk add: many UAVs, maybe past capacity */
            const size_t n = fz_count(&src);
            size_t i;
            VLOG("  bulk add of %lu\n", (unsigned long)n);
            for (i = 0; i < n; ++i) {
                fz_next_uav(&src, mode, &q, p, &az, &el);
                fz_do_add(s, p, az, el, 0, 0);
            }
            break;
        }
        case 8: case 9: case 10:
            fz_do_msd(s, &src, null_a, null_b);
            break;
        case 11: case 12:
            fz_do_ext(&fz_cis_solver, s, &src, mode, null_a, null_b);
            break;
        case 13: case 14:
            fz_do_ext(&fz_wls_solver, s, &src, mode, null_a, null_b);
            break;
        default: /* all three solves on the same state */
            fz_do_msd(s, &src, 0, 0);
            fz_do_ext(&fz_cis_solver, s, &src, mode, 0, 0);
            fz_do_ext(&fz_wls_solver, s, &src, mode, 0, 0);
            break;
        }
    }
    /* always finish with every solve, so each input reaches them */
    fz_do_msd(s, &src, 0, 0);
    fz_do_ext(&fz_cis_solver, s, &src, mode, 0, 0);
    fz_do_ext(&fz_wls_solver, s, &src, mode, 0, 0);
    return 0;
}

/* ================================================================== */
#elif defined(FUZZ_TARGET_SINCOS)

static double fz_ulp_err(REF_REAL got, REF_REAL ref)
{
    int e;
    REF_REAL u;
    if (ref == (REF_REAL)0.0) {
        u = (REF_REAL)ldexp(1.0, T_EMIN - T_MANT + 1);
    } else {
#if FUZZ_PRECISION == 32
        (void)frexp(fabs(ref), &e);
#else
        (void)frexpl(fabsl(ref), &e);
#endif
        e -= 1;
        if (e < T_EMIN) e = T_EMIN;
        u = (REF_REAL)ldexp(1.0, e - T_MANT + 1);
    }
    return (double)(REF_FABS(got - ref) / u);
}

static T fz_angle(fz_src *s)
{
    const uint8_t b = fz_u8(s);
    if (b < 64u) return fz_raw(s);
    if (b < 96u) return fz_special(s);
    if (b < 160u) { /* near k pi/4: where the reduction matters */
        const int k = (int)(fz_u8(s) % 17u) - 8;
        T x = (T)((double)k * 0.78539816339744830962);
        int n = (int)(fz_u16(s) % 512u) - 256;
        for (; n > 0; --n) x = T_NEXT(x, T_MAX);
        for (; n < 0; ++n) x = T_NEXT(x, -T_MAX);
        return x;
    }
    if (b < 200u) return (T)(6.283185307179586 * fz_unit(s));
    if (b < 230u) return (T)((double)SINCOS_LIMIT * fz_unit(s));
    /* a random small binade */
    return (T)ldexp(fz_unit(s), -(int)(fz_u8(s) % 160u));
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    fz_src src;
    T x, *s, *c, *s2, *c2;
    int nulls;
    fz_src_init(&src, data, size);
    x = fz_angle(&src);
    nulls = (int)(fz_u8(&src) % 16u); /* 0: s NULL, 1: c NULL, 2: both */
    s = (T *)fz_galloc(sizeof(T));
    c = (T *)fz_galloc(sizeof(T));
    s2 = (T *)fz_galloc(sizeof(T));
    c2 = (T *)fz_galloc(sizeof(T));
    *s = (T)7.0;
    *c = (T)7.0;
    SFX(aoa_sincos)(x, (nulls == 0 || nulls == 2) ? NULL : s,
                    (nulls == 1 || nulls == 2) ? NULL : c);
    fz_gcheck(s, sizeof(T), "sincos s");
    fz_gcheck(c, sizeof(T), "sincos c");
    VLOG("[%s] x = " T_FMT " (%a), nulls %d -> s " T_FMT " c " T_FMT "\n",
         FUZZ_NAME, (double)x, (double)x, nulls, (double)*s, (double)*c);
    if (nulls <= 2) {
        /* documented: a NULL output gets nothing written; the other one
         * may hold the result (the code writes neither: both allowed) */
        if (nulls == 0 && *c != (T)7.0) {
            SFX(aoa_sincos)(x, s2, c2);
            if (memcmp(c, c2, sizeof(T)) != 0 && !(*c != *c && *c2 != *c2)) {
                fz_fail("sincos(s = NULL) wrote a wrong cos");
            }
        }
        if (nulls == 1 && *s != (T)7.0) {
            SFX(aoa_sincos)(x, s2, c2);
            if (memcmp(s, s2, sizeof(T)) != 0 && !(*s != *s && *s2 != *s2)) {
                fz_fail("sincos(c = NULL) wrote a wrong sin");
            }
        }
        if (nulls == 2 && (*s != (T)7.0 || *c != (T)7.0)) {
            fz_fail("sincos(NULL, NULL) wrote something");
        }
    } else {
        const T ax = x < (T)0.0 ? -x : x;
        if (!(ax <= SINCOS_LIMIT)) {
            if (*s == *s || *c == *c) {
                fz_fail("sincos(" T_FMT ") = (" T_FMT ", " T_FMT
                        "), NaN documented beyond the limit", (double)x,
                        (double)*s, (double)*c);
            }
        } else {
            REF_REAL rs = REF_SIN((REF_REAL)x), rc = REF_COS((REF_REAL)x);
            double es, ec;
            if (!fz_finite(*s) || !fz_finite(*c) || *s > (T)1.0 ||
                *s < -(T)1.0 || *c > (T)1.0 || *c < -(T)1.0) {
                fz_fail("sincos(%a) = (%a, %a): not finite in [-1, 1]",
                        (double)x, (double)*s, (double)*c);
            }
            if (x == (T)0.0 &&
                (memcmp(s, &x, sizeof(T)) != 0 || *c != (T)1.0)) {
                fz_fail("sincos(%a) = (%a, %a): sin(+-0) = +-0, cos = 1",
                        (double)x, (double)*s, (double)*c);
            }
            SFX(aoa_sincos)(-x, s2, c2); /* odd and even, exactly */
            if (!(*s2 == -*s) || memcmp(c2, c, sizeof(T)) != 0) {
                fz_fail("sincos(-x) != (-sin x, cos x) at x = %a", (double)x);
            }
            es = fz_ulp_err((REF_REAL)*s, rs);
            ec = fz_ulp_err((REF_REAL)*c, rc);
            if (ax <= AZ_LIMIT && (es > 2.0 || ec > 2.0)) {
                fz_fail("sincos(%a): error sin %.3f ulp, cos %.3f ulp "
                        "(documented within 2 ulp for |x| <= 2 pi)",
                        (double)x, es, ec);
            }
#ifdef FUZZ_SINCOS_WIDE_ULP
            /* beyond 2 pi only the exact reduction is documented */
            if (es >= FUZZ_SINCOS_WIDE_ULP || ec >= FUZZ_SINCOS_WIDE_ULP) {
                fz_fail("sincos(%a): error sin %.3f ulp, cos %.3f ulp",
                        (double)x, es, ec);
            }
#endif
        }
    }
    fz_gfree(s);
    fz_gfree(c);
    fz_gfree(s2);
    fz_gfree(c2);
    return 0;
}

#elif defined(FUZZ_TARGET_DIR)
/* the direction-vector entry points: a body of their own */
#include "fuzz_dir.template.c"
#elif defined(FUZZ_TARGET_FDE)
#include "fuzz_fde.part.c" /* FDE: its own entry, the helpers above */
#else
#error "define one FUZZ_TARGET_..."
#endif
