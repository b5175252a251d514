/* SPDX-License-Identifier: MIT */
/*
 * Checks on the IEEE-754 bit pattern of a T, written once for both
 * precisions: one integer comparison each, exact under any floating-point
 * evaluation mode (they do not depend on how x - x or x <= y is compiled),
 * and cheap where T is soft-float.  The bit patterns of non-negative
 * floats are ordered like their values, and NaN's and infinity's lie above
 * every finite one's, so "|x| <= limit" is "abs bits <= limit's bits".
 *
 * Needs T, SFX, UBITS (unsigned integer of T's width) and ANGLE_LIMIT,
 * and AOA_TUNE_OOO (aoa_internal.h).  No
 * include guard: included once per precision by sincos.template.c.
 */
#if !defined(T) || !defined(SFX) || !defined(UBITS) || !defined(ANGLE_LIMIT)
#error "bits.template.c needs T, SFX, UBITS and ANGLE_LIMIT"
#endif
#ifndef AOA_TUNE_OOO
#error "bits.template.c needs AOA_TUNE_OOO (include aoa_internal.h)"
#endif

#include <math.h>   /* INFINITY */
#include <string.h> /* memcpy */

/* |x| as a bit pattern: the sign bit cleared. */
static inline UBITS SFX(abs_bits)(T x)
{
    UBITS b;
    memcpy(&b, &x, sizeof b);
    return b & (~(UBITS)0 >> 1);
}

/* False for NaN and +-inf. */
static inline int SFX(finite)(T x)
{
    return SFX(abs_bits)(x) < SFX(abs_bits)((T)INFINITY);
}

/* |x| <= ANGLE_LIMIT: false for NaN and +-inf too. */
static inline int SFX(angle_ok)(T x)
{
    return SFX(abs_bits)(x) <= SFX(abs_bits)(ANGLE_LIMIT);
}

#if AOA_TUNE_OOO
/* AOA_SELECT and AOA_NEGATE_IF by the bit patterns (aoa_internal.h says
 * why): pure moves and a sign flip, which is all IEEE negation does. */
static inline UBITS SFX(bits_of)(T x)
{
    UBITS b;
    memcpy(&b, &x, sizeof b);
    return b;
}

static inline T SFX(of_bits)(UBITS b)
{
    T x;
    memcpy(&x, &b, sizeof x);
    return x;
}

/* take ? b : a (take 0 or 1). */
static inline T SFX(select_bits)(unsigned take, T a, T b)
{
    const UBITS mask = (UBITS)0 - (UBITS)take;
    const UBITS ab = SFX(bits_of)(a);
    return SFX(of_bits)(ab ^ ((ab ^ SFX(bits_of)(b)) & mask));
}

/* flip ? -x : x (flip any value). */
static inline T SFX(negate_bits)(unsigned flip, T x)
{
    const UBITS sign = (UBITS)(flip != 0u) << (sizeof(UBITS) * 8u - 1u);
    return SFX(of_bits)(SFX(bits_of)(x) ^ sign);
}
#endif
