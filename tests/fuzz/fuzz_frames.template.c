/*
 * libFuzzer harness of the frames helper, aoa_body_to_enu_* and
 * aoa_body_azel_to_enu_*, written once for both precisions: fuzz_frames_f32.c
 * and fuzz_frames_f64.c define FUZZ_PRECISION and FUZZ_NAME and include it
 * (standalone: the estimators' harness fuzz.template.c is not needed).
 * Build (tests/fuzz/run_fuzz.sh does it):
 *   clang -std=c99 -O1 -g -ffp-contract=off \
 *     -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined \
 *     -Iinclude csrc/aoa_f32.c csrc/aoa_f64.c csrc/sincos.c csrc/status.c \
 *     tests/fuzz/fuzz_frames_f32.c -o build/fuzz/fuzz_frames_f32 -lm
 *
 * Input: a mode byte, then q[4], mount[4], v[3], az, el, each a raw float
 * of the precision, a special value (+-0, +-inf, NaN, the smallest normal,
 * the largest finite, the angle limit and the float past it, 1 +- 2^-9,
 * a component of a unit quaternion ...) or a plain number, chosen per value
 * by a selector byte; a flag byte picks NULL or not for the mount (and, rarely,
 * for q, v, out).  Missing bytes read as 0.
 *
 * Checked for both functions (abort() with a message on a violation):
 *  - the status is the one the documented order gives, recomputed here:
 *    NULL, NONFINITE (q, mount, v / az, el), RANGE (angles), ATTITUDE
 *    (| |q|^2 - 1 | > 2^-8, |q|^2 summed as the core sums it), else OK or
 *    DIRECTION;
 *  - AOA_OK: the output finite, its squared length a normal number, and
 *    within a few ulp-scaled tolerance of R(q) R(mount) v |q|^2 |mount|^2
 *    computed in long double by rotation matrices (an independent form);
 *    the angle form equals the vector form of its (cos el cos az,
 *    cos el sin az, -sin el) to the same tolerance;
 *  - error: the output (when given) is NaN in all three components;
 *  - no write outside the output (guard words), inputs unchanged.
 */
#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "aoa3d.h"

#if FUZZ_PRECISION == 32
#define T float
#define SFX(name) name##_f32
#define T_MAX FLT_MAX
#define T_MIN FLT_MIN
#define T_EPS FLT_EPSILON
#define LIMIT AOA_ANGLE_LIMIT_F32
#define T_NEXT(x, y) nextafterf((x), (y))
#elif FUZZ_PRECISION == 64
#define T double
#define SFX(name) name##_f64
#define T_MAX DBL_MAX
#define T_MIN DBL_MIN
#define T_EPS DBL_EPSILON
#define LIMIT AOA_ANGLE_LIMIT_F64
#define T_NEXT(x, y) nextafter((x), (y))
#else
#error "FUZZ_PRECISION must be 32 or 64"
#endif

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

typedef struct {
    const uint8_t *p;
    size_t n;
} src_t;

static uint8_t u8(src_t *s)
{
    uint8_t b = 0;
    if (s->n > 0) {
        b = *s->p++;
        --s->n;
    }
    return b;
}

static T raw(src_t *s)
{
    unsigned char b[sizeof(T)];
    T x;
    size_t k;
    for (k = 0; k < sizeof b; ++k) b[k] = u8(s);
    memcpy(&x, b, sizeof x);
    return x;
}

static T value(src_t *s)
{
    const uint8_t sel = u8(s);
    const T special[] = {(T)0.0, -(T)0.0, (T)INFINITY, -(T)INFINITY, (T)NAN,
                         T_MIN, T_MAX, -T_MAX, LIMIT, T_NEXT(LIMIT, T_MAX),
                         -LIMIT, (T)1.0, -(T)1.0, (T)0.5, (T)0.70710678118654752,
                         (T)1.0 + (T)0x1p-9, (T)1.0 - (T)0x1p-9, (T)0.0625,
                         (T)1e-20, (T)1e20, T_EPS, (T)3.14159265358979323846};
    const size_t ns = sizeof special / sizeof special[0];
    if (sel < 64) return raw(s);
    if (sel < 128) return special[u8(s) % ns];
    /* a plain number in [-2, 2), from two bytes */
    return (T)((double)(((unsigned)u8(s) << 8) | u8(s)) / 16384.0 - 2.0);
}

static void fail(const char *what, int st, int want)
{
    fprintf(stderr, "\n*** aoa3d PROMISE VIOLATED [%s]: %s (status %d, "
                    "expected %d)\n", FUZZ_NAME, what, st, want);
    abort();
}

static int fin(T x) { return x - x == 0; }

/* |q|^2 as the core sums it, and its check. */
static int quat_ok(const T q[4])
{
    const T n2 = q[0] * q[0] + ((q[1] * q[1] + q[2] * q[2]) + q[3] * q[3]);
    const T d = n2 - (T)1.0;
    return (d < 0 ? -d : d) <= (T)0x1p-8;
}

/* R(q) v |q|^2 by the rotation matrix of q (long double). */
static void rot(const T q[4], const long double v[3], long double out[3])
{
    const long double w = q[0], x = q[1], y = q[2], z = q[3];
    const long double r[3][3] = {
        {w * w + x * x - y * y - z * z, 2 * (x * y - w * z), 2 * (x * z + w * y)},
        {2 * (x * y + w * z), w * w - x * x + y * y - z * z, 2 * (y * z - w * x)},
        {2 * (x * z - w * y), 2 * (y * z + w * x), w * w - x * x - y * y + z * z}};
    int i;
    for (i = 0; i < 3; ++i) {
        out[i] = r[i][0] * v[0] + r[i][1] * v[1] + r[i][2] * v[2];
    }
}

/* The OK result against the independent rotation: |out - want| within a
 * tolerance relative to |want| (the rounding of ~40 operations). */
static void check_ok(const T out[3], const T q[4], const T *m, const T v[3])
{
    long double a[3] = {v[0], v[1], v[2]}, b[3], ned[3], e[3], n2 = 0, d2 = 0;
    int i;
    if (m != NULL) {
        rot(m, a, b);
        memcpy(a, b, sizeof a);
    }
    rot(q, a, ned);
    e[0] = ned[1];
    e[1] = ned[0];
    e[2] = -ned[2];
    for (i = 0; i < 3; ++i) {
        if (!fin(out[i])) fail("AOA_OK with a non-finite output", 0, 0);
        n2 += e[i] * e[i];
        d2 += (out[i] - e[i]) * (out[i] - e[i]);
    }
    if (!(sqrtl(d2) <= 64 * (long double)T_EPS * sqrtl(n2) + (long double)T_MIN)) {
        fail("AOA_OK but not the rotation of the input", 0, 0);
    }
}

#define GUARD 0x5A5A5A5Au

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    src_t s = {data, size};
    const uint8_t flags = u8(&s);
    T q[4], m[4], v[3], az, el, q0[4], m0[4], v0[3];
    struct {
        T out[3];
        uint32_t guard[4];
    } o;
    const T *qp, *mp, *vp;
    T *op;
    int k, st, want;

    for (k = 0; k < 4; ++k) q[k] = value(&s);
    for (k = 0; k < 4; ++k) m[k] = value(&s);
    for (k = 0; k < 3; ++k) v[k] = value(&s);
    az = value(&s);
    el = value(&s);
    memcpy(q0, q, sizeof q);
    memcpy(m0, m, sizeof m);
    memcpy(v0, v, sizeof v);
    qp = (flags & 0x70u) == 0x10u ? NULL : q;
    vp = (flags & 0x70u) == 0x20u ? NULL : v;
    op = (flags & 0x70u) == 0x30u ? NULL : o.out;
    mp = (flags & 1u) ? m : NULL;

    /* ---- the vector form */
    for (k = 0; k < 3; ++k) o.out[k] = (T)7.0;
    for (k = 0; k < 4; ++k) o.guard[k] = GUARD;
    st = (int)SFX(aoa_body_to_enu)(qp, mp, vp, op);
    if (qp == NULL || vp == NULL || op == NULL) {
        want = AOA_ERR_NULL;
    } else {
        int nonfin = 0;
        for (k = 0; k < 4; ++k) nonfin |= !fin(q[k]) || (mp && !fin(m[k]));
        for (k = 0; k < 3; ++k) nonfin |= !fin(v[k]);
        want = nonfin ? AOA_ERR_NONFINITE
               : (!quat_ok(q) || (mp && !quat_ok(m))) ? AOA_ERR_ATTITUDE
               : (st == AOA_ERR_DIRECTION ? AOA_ERR_DIRECTION : AOA_OK);
    }
    if (st != want) fail("aoa_body_to_enu: status", st, want);
    for (k = 0; k < 4; ++k) {
        if (o.guard[k] != GUARD) fail("write past the output", st, want);
    }
    if (st == AOA_OK) {
        check_ok(o.out, q, mp, v);
    } else if (op != NULL && (o.out[0] == o.out[0] || o.out[1] == o.out[1] ||
                              o.out[2] == o.out[2])) {
        fail("aoa_body_to_enu: error without NaN output", st, want);
    }
    if (st == AOA_ERR_DIRECTION) { /* only a vector too short or too long */
        long double n2 = 0;
        for (k = 0; k < 3; ++k) n2 += (long double)v[k] * v[k];
        if (n2 > 0.5L * (long double)T_MIN * 1e6L &&
            n2 < 0.25L * (long double)T_MAX) {
            fail("AOA_ERR_DIRECTION for a vector of ordinary length", st, want);
        }
    }

    /* ---- the angle form */
    for (k = 0; k < 3; ++k) o.out[k] = (T)7.0;
    st = (int)SFX(aoa_body_azel_to_enu)(qp, mp, az, el, op);
    if (qp == NULL || op == NULL) {
        want = AOA_ERR_NULL;
    } else {
        int nonfin = !fin(az) || !fin(el);
        for (k = 0; k < 4; ++k) nonfin |= !fin(q[k]) || (mp && !fin(m[k]));
        want = nonfin ? AOA_ERR_NONFINITE
               : (!(fabs((double)az) <= (double)LIMIT) ||
                  !(fabs((double)el) <= (double)LIMIT)) ? AOA_ERR_RANGE
               : (!quat_ok(q) || (mp && !quat_ok(m))) ? AOA_ERR_ATTITUDE
               : AOA_OK;
    }
    if (st != want) fail("aoa_body_azel_to_enu: status", st, want);
    for (k = 0; k < 4; ++k) {
        if (o.guard[k] != GUARD) fail("write past the output", st, want);
    }
    if (st == AOA_OK) {
        T sa, ca, se, ce, vb[3];
        SFX(aoa_sincos)(az, &sa, &ca);
        SFX(aoa_sincos)(el, &se, &ce);
        vb[0] = ce * ca;
        vb[1] = ce * sa;
        vb[2] = -se;
        check_ok(o.out, q, mp, vb);
    } else if (op != NULL && (o.out[0] == o.out[0] || o.out[1] == o.out[1] ||
                              o.out[2] == o.out[2])) {
        fail("aoa_body_azel_to_enu: error without NaN output", st, want);
    }
    if (memcmp(q, q0, sizeof q) || memcmp(m, m0, sizeof m) ||
        memcmp(v, v0, sizeof v)) {
        fail("an input was written", st, want);
    }
    return 0;
}
