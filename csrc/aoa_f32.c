/* SPDX-License-Identifier: MIT */
/* Single-precision instantiation of the estimator templates: defines their
 * parameters, includes each estimator (each includes the helpers it
 * uses, in any order), then undefines the parameters. */
#include "aoa_build_guard.h" /* first: flags that would change the bits */
#include <stdint.h>

#include "aoa_internal.h"

#define T float
#define SFX(name) name##_f32
#define LIT(x) x##f
#define LIT_X(dec, hex) dec##f /* a constant not exact in float */
#define SQRT sqrtf
/* gcc and clang: one vabs (a bit clear) even under -fno-builtin or
 * -ffreestanding, where fabs would become a libm call. */
#if defined(__GNUC__)
#define FABS __builtin_fabsf
#else
#define FABS fabsf
#endif
#define RCOND_MIN AOA_RCOND_MIN_F32
#define UNIT_ROUNDOFF 0x1p-24f /* 2^-24: half an ulp of 1 */
#define ANGLE_LIMIT AOA_ANGLE_LIMIT_F32
#define UBITS uint32_t
#define HALF_PI 1.57079637f /* pi/2 rounded to float (up) */
#define NAN_T AOA_NAN_F32
#define STATE aoa_state_f32
#define UAV aoa_uav_f32
#define CIS_RESULT aoa_cis_result_f32
#define WLS_RESULT aoa_msd_wls_result_f32
#define FDE_RESULT aoa_fde_result_f32
#define MIN_COS2 AOA_WLS_MIN_COS2_F32
#define MANT_BITS 23 /* stored significand bits */
#define EXP_BIAS 127 /* exponent bias */
#define TRACK_UNROLL(n) AOA_UNROLL(n) /* aoa_internal.h says why */
#define TRACK aoa_track_f32
#define TRACK_CONFIG aoa_track_config_f32
#define NORMAL_MIN 0x1p-126f /* smallest normal number, FLT_MIN */

#include "msd_ls.template.c"
#include "cis.template.c"
#include "msd_wls.template.c"
#include "fde.template.c" /* after msd_wls: uses its helpers */
#include "dir.template.c"
#include "frames.template.c" /* body frame and attitude into ENU */
#include "track.template.c" /* after msd_wls and fde: uses their helpers */

#include "params_undef.h"

#include "aoa_build_guard.h" /* last: restores the includer's options; NOLINT(readability-duplicate-include) */
