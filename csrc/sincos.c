/*
 * Portable sine and cosine: the same bits on every IEEE-754 target.
 *
 * Why not libm: glibc, newlib and NumPy round sin/cos differently in the
 * last bit, and the estimators' results must match bit for bit across
 * the host, a Cortex-M4F and the NumPy reference (pyaoa/reference.py, which
 * mirrors this file operation for operation).
 *
 * Method (both precisions):
 *  1. ax = |x|; octant j = trunc(ax * 4/pi), rounded up to even so the
 *     reduced argument t lies in about [-pi/4, pi/4].
 *  2. t = ax - y*pi/4 with y = j as a float, pi/4 split Cody-Waite style into
 *     parts short enough that every y * part is exact for the |x| we accept;
 *     the chain of subtractions is then exact near the zeros of sin and cos,
 *     where relative accuracy matters.
 *  3. Cephes minimax polynomials for sin t and cos t on [-pi/4, pi/4]
 *     (coefficients from Cephes' sinf.c/sin.c, public facts).
 *  4. Swap and negate by octant and by the sign of x.
 * Plain + - * / only, in the order written; build with -ffp-contract=off.
 */
#include "aoa_internal.h"

/* Inputs beyond these magnitudes (and NaN, inf) give NaN: past them some
 * y * part products would round and the reduction would lose accuracy. */
#define SINCOS_LIMIT_F32 2048.0f
#define SINCOS_LIMIT_F64 524288.0

/* 4/pi */
#define FOPI_F32 1.27323954f
#define FOPI_F64 1.2732395447351628

/* pi/4 = P1 + P2 + ... : 12-bit parts (float), 33-bit parts (double). */
#define P1_F32 0.785400390625f
#define P2_F32 -2.226792275905609e-06f
#define P3_F32 -4.353069016360678e-10f
#define P4_F32 3.111400026512001e-14f
#define P5_F32 2.860594458229364e-18f

#define P1_F64 0.7853981633670628
#define P2_F64 3.038550253151983e-11
#define P3_F64 1.0111331243555832e-21
#define P4_F64 4.23921383018445e-32

/* Select sin/cos of x from sin/cos of the reduced t, octant j in {0,2,4,6}.
 * Written as a macro so that both precisions share one definition. */
#define SINCOS_OCTANT(T, j, neg, sp, cp, s, c)                               \
    do {                                                                     \
        T s_, c_;                                                            \
        if ((j) == 0u) { s_ = (sp); c_ = (cp); }                             \
        else if ((j) == 2u) { s_ = (cp); c_ = -(sp); }                       \
        else if ((j) == 4u) { s_ = -(sp); c_ = -(cp); }                      \
        else { s_ = -(cp); c_ = (sp); }                                      \
        *(s) = (neg) ? -s_ : s_;                                             \
        *(c) = c_;                                                           \
    } while (0)

void aoa_sincos_f32(float x, float *s, float *c)
{
    const int neg = x < 0.0f;
    const float ax = neg ? -x : x;
    unsigned j;
    float y, t, z, sp, cp;

    if (s == NULL || c == NULL) {
        return;
    }
    if (!(ax <= SINCOS_LIMIT_F32)) { /* also catches NaN */
        *s = AOA_NAN_F32;
        *c = *s;
        return;
    }
    j = (unsigned)(ax * FOPI_F32);
    y = (float)j;
    if (j & 1u) {
        j += 1u;
        y = y + 1.0f;
    }
    j &= 7u;
    t = ((((ax - y * P1_F32) - y * P2_F32) - y * P3_F32) - y * P4_F32) -
        y * P5_F32;
    z = t * t;
    sp = ((-1.9515295891e-4f * z + 8.3321608736e-3f) * z - 1.6666654611e-1f) *
         z * t;
    sp = sp + t;
    cp = ((2.443315711809948e-5f * z - 1.388731625493765e-3f) * z +
          4.166664568298827e-2f) *
         z * z;
    cp = cp - 0.5f * z;
    cp = cp + 1.0f;
    SINCOS_OCTANT(float, j, neg, sp, cp, s, c);
}

void aoa_sincos_f64(double x, double *s, double *c)
{
    const int neg = x < 0.0;
    const double ax = neg ? -x : x;
    unsigned j;
    double y, t, z, sp, cp;

    if (s == NULL || c == NULL) {
        return;
    }
    if (!(ax <= SINCOS_LIMIT_F64)) {
        *s = AOA_NAN_F64;
        *c = *s;
        return;
    }
    j = (unsigned)(ax * FOPI_F64);
    y = (double)j;
    if (j & 1u) {
        j += 1u;
        y = y + 1.0;
    }
    j &= 7u;
    t = (((ax - y * P1_F64) - y * P2_F64) - y * P3_F64) - y * P4_F64;
    z = t * t;
    sp = (((((1.58962301576546568060e-10 * z - 2.50507477628578072866e-8) * z +
             2.75573136213857245213e-6) * z - 1.98412698295895385996e-4) * z +
           8.33333333332211858878e-3) * z - 1.66666666666666307295e-1) *
         z * t;
    sp = sp + t;
    cp = (((((-1.13585365213876817300e-11 * z + 2.08757008419747316778e-9) * z -
             2.75573141792967388112e-7) * z + 2.48015872888517045348e-5) * z -
           1.38888888888730564116e-3) * z + 4.16666666666665929218e-2) *
         z * z;
    cp = cp - 0.5 * z;
    cp = cp + 1.0;
    SINCOS_OCTANT(double, j, neg, sp, cp, s, c);
}
