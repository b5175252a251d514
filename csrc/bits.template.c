/* SPDX-License-Identifier: MIT */
/*
 * Checks on the IEEE-754 bit pattern of a T, written once for both
 * precisions: one integer comparison each, exact under any floating-point
 * evaluation mode (they do not depend on how x - x or x <= y is compiled),
 * and cheap where T is soft-float.  The bit patterns of non-negative
 * floats are ordered like their values, and NaN's and infinity's lie above
 * every finite one's, so "|x| <= limit" is "abs bits <= limit's bits".
 *
 * Needs T, SFX, UBITS (unsigned integer of T's width) and ANGLE_LIMIT.  No
 * include guard: included once per precision by sincos.template.c.
 */
#if !defined(T) || !defined(SFX) || !defined(UBITS) || !defined(ANGLE_LIMIT)
#error "bits.template.c needs T, SFX, UBITS and ANGLE_LIMIT"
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
