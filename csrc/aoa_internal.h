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

/* aoa_state_*.magic of a state that aoa_init_* set up ("AOA3"). */
#define AOA_STATE_MAGIC 0x414f4133u

#endif /* AOA_INTERNAL_H */
