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

/* AOA_UNROLL(n): unroll the loop that follows completely (n = its
 * largest trip count), for the tracker's fixed 6x6 loops, whose
 * indices then fold to constants (gcc 8+; elsewhere nothing: the
 * compiler's own choice).  Speed and code size only: no effect on any
 * bit, the operations and their order are the loop's.  The templates use
 * it through TRACK_UNROLL, which aoa_f32.c sets to it and aoa_f64.c to
 * nothing unless AOA_TRACK_UNROLL_F64 is defined: on a single-precision
 * FPU (the M4F) double is soft-float, where unrolling saves about 5 % of
 * the instructions for 8 KB of code.  -DAOA_NO_UNROLL turns it off in
 * both (float's update then takes about 2,600 instructions instead of
 * 1,500, for 3 KB less code: firmware_example/README.md). */
#define AOA_PRAGMA_STR_(x) #x
#if defined(__GNUC__) && !defined(__clang__) && __GNUC__ >= 8 && \
    !defined(AOA_NO_UNROLL)
#define AOA_UNROLL(n) _Pragma(AOA_PRAGMA_STR_(GCC unroll n))
#else
#define AOA_UNROLL(n)
#endif

/* A function kept out of its caller, so that its frame and the frame of
 * what the caller calls next are not live at once (the tracker's update:
 * track_measure, then track_pd).  Stack only: no effect on any bit. */
#if defined(__GNUC__)
#define AOA_NOINLINE __attribute__((noinline))
#else
#define AOA_NOINLINE
#endif

/*
 * AOA_TUNE_OOO: 1 on a deep out-of-order host (x86-64, AArch64), 0
 * elsewhere (the Cortex-M cores: short pipelines, FPU and integer
 * registers apart, a 256-byte stack budget), where the plain code stays,
 * the very code with which firmware_example/ measured its instruction
 * counts.  -DAOA_TUNE_OOO=0 or 1 overrides the choice.  It changes how
 * the work is scheduled, never a value (the same bits either way):
 *
 * - AOA_SELECT(take, a, b) is take ? b : a, AOA_NEGATE_IF(flip, x)
 *   flip ? -x : x (take 0 or 1, flip any value): the sincos quadrant and
 *   the "Signs" of planes.template.c.  The quadrant of a noisy bearing is
 *   random, so a branch there mispredicts about half the time, and three
 *   per UAV cost more than the two sincos polynomials; with AOA_TUNE_OOO
 *   they are bit masks on the IEEE patterns (bits.template.c:
 *   select_bits, negate_bits; IEEE negation flips the sign bit only).
 * - The one-shot MSD-LS from angles builds its UAVs two at a time
 *   (msd_ls.template.c: sweep_pairs), so that the two bearings' sincos
 *   chains overlap; the sums still take them in index order.
 *
 * (AOA_SELECT and AOA_NEGATE_IF are macros of SFX, expanded in each
 * precision's template.)
 */
#ifndef AOA_TUNE_OOO
#if defined(__x86_64__) || defined(__aarch64__)
#define AOA_TUNE_OOO 1
#else
#define AOA_TUNE_OOO 0
#endif
#endif
#if AOA_TUNE_OOO
#define AOA_SELECT(take, a, b) SFX(select_bits)((take), (a), (b))
#define AOA_NEGATE_IF(flip, x) SFX(negate_bits)((flip), (x))
#else
#define AOA_SELECT(take, a, b) ((take) ? (b) : (a))
#define AOA_NEGATE_IF(flip, x) ((flip) ? -(x) : (x))
#endif

/* aoa_state_*.magic of a state that aoa_init_* set up ("AOA3"). */
#define AOA_STATE_MAGIC 0x414f4133u

/* aoa_track_*.magic of a track that aoa_track_init_* set up ("AOT1":
 * layout version 1). */
#define AOA_TRACK_MAGIC 0x414f5431u

#endif /* AOA_INTERNAL_H */
