/* SPDX-License-Identifier: MIT */
/*
 * Portable sincos kernel, written once for both precisions: the same bits
 * on every IEEE-754 target (glibc, newlib and NumPy round sin/cos
 * differently in the last bit; the estimators' results must not).
 *
 *  1. k = round(x * 2/pi) by adding and subtracting 1.5 * 2^(p-1) (exact
 *     for |x * 2/pi| < 2^(p-2) under strict IEEE evaluation); the
 *     quadrant q = k mod 4 is read from the low bits of the sum.
 *  2. r = x - k pi/2, one Cody-Waite step with pi/2 in three parts
 *     (sincos_consts.h): r in about [-pi/4, pi/4].
 *  3. sin r = r + r z Ps(z), cos r = (1 - z/2) + z^2 Pc(z), z = r^2,
 *     Cephes' minimax polynomials.
 *  4. Quadrant: swap (and negate sin r) when q is odd, then negate both
 *     when q & 2: selects (AOA_SELECT, AOA_NEGATE_IF: bit masks on an
 *     out-of-order host, see aoa_internal.h).
 * Within 2 ulp for |x| <= 2 pi (tests/c/test_sincos.c measures it).
 * Plain + - * / in the order written: compile with -ffp-contract=off.
 * pyaoa/reference/_sincos.py mirrors this file operation for operation.
 *
 * The kernel has no checks: the estimators call it on angles they have
 * validated (|x| <= AOA_ANGLE_LIMIT, finite), inlined.  With AOA_SINCOS_PUBLIC
 * defined (sincos.c) the public aoa_sincos_* wrapper follows it.
 * Needs T, SFX, LIT, UBITS (the unsigned integer of T's width),
 * ANGLE_LIMIT and, for the wrapper, NAN_T from the including file.  No
 * include guard: sincos.c includes it once per precision, the estimators
 * through planes.template.c (which has one).
 */
#if !defined(T) || !defined(SFX) || !defined(LIT) || !defined(UBITS)
#error "sincos.template.c needs T, SFX, LIT and UBITS"
#endif

#include <string.h> /* memcpy: the bit pattern of a T */

#include "bits.template.c" /* abs_bits, finite, angle_ok */
#include "sincos_consts.h"

/* sin r and cos r of the reduced argument r = x - k pi/2 (steps 1-3);
 * returns the quadrant k mod 4. */
static AOA_ALWAYS_INLINE unsigned SFX(sincos_reduced)(T x, T *sp, T *cp)
{
    const T t = x * SFX(AOA_SC_INV_PIO2) + SFX(AOA_SC_ROUND);
    const T k = t - SFX(AOA_SC_ROUND);
    UBITS tb;
    T r, z;
    memcpy(&tb, &t, sizeof tb);
    r = x - k * SFX(AOA_SC_PIO2_1); /* exact */
    r = r - k * SFX(AOA_SC_PIO2_2);
    r = r - k * SFX(AOA_SC_PIO2_3);
    z = r * r;
    *sp = r + (r * z) * SFX(AOA_SC_POLY_SIN)(z);
    *cp = (LIT(1.0) - LIT(0.5) * z) + (z * z) * SFX(AOA_SC_POLY_COS)(z);
    return (unsigned)(tb & 3u); /* k mod 4 (t = 1.5 2^(p-1) + k) */
}

/* sin x and cos x up to a common sign (those of x modulo pi, the
 * direction of a line): (sin x, cos x) for k mod 4 in {0, 1}, their
 * negatives for {2, 3}.  Returns that sign flag (k & 2, non-zero:
 * negated).  A line's direction is all a bearing plane needs, so the
 * estimators skip the negations (see planes.template.c). */
static AOA_ALWAYS_INLINE unsigned SFX(sincos_line)(T x, T *s, T *c)
{
    T sp, cp;
    const unsigned q = SFX(sincos_reduced)(x, &sp, &cp);
    *s = AOA_SELECT(q & 1u, sp, cp);
    *c = AOA_SELECT(q & 1u, cp, -sp);
    return q & 2u;
}

/* sin x, cos x (step 4). */
static inline void SFX(sincos_kernel)(T x, T *s, T *c)
{
    T sl, cl;
    const unsigned neg = SFX(sincos_line)(x, &sl, &cl);
    *s = AOA_NEGATE_IF(neg, sl);
    *c = AOA_NEGATE_IF(neg, cl);
}

#ifdef AOA_SINCOS_PUBLIC
#if !defined(NAN_T)
#error "the aoa_sincos wrapper needs NAN_T"
#endif
void SFX(aoa_sincos)(T x, T *s, T *c)
{
    if (s == NULL || c == NULL) {
        return;
    }
    if (!SFX(angle_ok)(x)) { /* also NaN and inf */
        *s = NAN_T;
        *c = NAN_T;
        return;
    }
    if (SFX(abs_bits)(x) == 0u) { /* +-0: sin(+-0) = +-0 exactly, as IEEE asks */
        *s = x;
        *c = LIT(1.0);
        return;
    }
    SFX(sincos_kernel)(x, s, c);
}
#endif
