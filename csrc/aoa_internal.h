/* SPDX-License-Identifier: MIT */
/* Private helpers shared by the core's translation units. */
#ifndef AOA_INTERNAL_H
#define AOA_INTERNAL_H

#include <math.h> /* NAN (a constant: no libm symbol), sqrt, sqrtf */

#include "aoa3d.h"

#define AOA_NAN_F32 ((float)NAN)
#define AOA_NAN_F64 ((double)NAN)

/* For the per-UAV path of the one-shot MSD-LS: inlined whatever the
 * compiler's size heuristics say (gcc and clang; elsewhere plain inline). */
#if defined(__GNUC__)
#define AOA_ALWAYS_INLINE inline __attribute__((always_inline))
#else
#define AOA_ALWAYS_INLINE inline
#endif

/*
 * How the sincos quadrant and the "Signs" of planes.template.c pick a
 * value: AOA_SELECT(take, a, b) is take ? b : a, AOA_NEGATE_IF(flip, x)
 * flip ? -x : x (take 0 or 1, flip any value), the same bits either way.
 * On an out-of-order host (x86-64, AArch64) the quadrant of a noisy
 * bearing is random, so a branch there mispredicts about half the time,
 * and three per UAV cost more than the two sincos polynomials: with
 * AOA_BRANCHLESS_SELECT 1 they are bit masks on the IEEE patterns
 * (bits.template.c: select_bits, negate_bits; a few integer operations).
 * Elsewhere (the Cortex-M cores: short pipelines, FPU and integer
 * registers apart) 0 keeps the plain conditional, the very code with
 * which firmware_example/ measured its instruction counts.
 * -DAOA_BRANCHLESS_SELECT=0 or 1 overrides the choice.  (Macros of SFX,
 * expanded in each precision's template.)
 */
#ifndef AOA_BRANCHLESS_SELECT
#if defined(__x86_64__) || defined(__aarch64__)
#define AOA_BRANCHLESS_SELECT 1
#else
#define AOA_BRANCHLESS_SELECT 0
#endif
#endif
#if AOA_BRANCHLESS_SELECT
#define AOA_SELECT(take, a, b) SFX(select_bits)((take), (a), (b))
#define AOA_NEGATE_IF(flip, x) SFX(negate_bits)((flip), (x))
#else
#define AOA_SELECT(take, a, b) ((take) ? (b) : (a))
#define AOA_NEGATE_IF(flip, x) ((flip) ? -(x) : (x))
#endif

/* aoa_state_*.magic of a state that aoa_init_* set up ("AOA3"). */
#define AOA_STATE_MAGIC 0x414f4133u

#endif /* AOA_INTERNAL_H */
