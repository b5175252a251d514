/* Private helpers shared by the core's translation units. */
#ifndef AOA_INTERNAL_H
#define AOA_INTERNAL_H

#include <math.h> /* NAN (a constant: no libm symbol), sqrt, sqrtf */

#include "aoa3d.h"

#define AOA_NAN_F32 ((float)NAN)
#define AOA_NAN_F64 ((double)NAN)

#endif /* AOA_INTERNAL_H */
