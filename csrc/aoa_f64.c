/* SPDX-License-Identifier: MIT */
/* Double-precision instantiation of the estimator templates: defines their
 * parameters, includes each estimator (each includes the helpers it
 * uses, in any order), then undefines the parameters. */
#include "aoa_build_guard.h" /* first: flags that would change the bits */
#include <stdint.h>

#include "aoa_internal.h"

#define T double
#define SFX(name) name##_f64
/* LIT(x): x exact in float (fde_log's 2^-32 is written in hex for that),
 * read as long double and cast back: exact, and not an unsuffixed constant
 * that -fsingle-precision-constant (INAV's, ArduPilot's flags) makes a
 * float for -Wdouble-promotion to report (the value would be the same). */
#define LIT(x) AOA_EXACT_F64(x)
#define LIT_X(dec, hex) AOA_EXACT_F64(hex) /* not shortened by -fsingle-precision-constant */
#define SQRT sqrt
/* gcc and clang: one vabs (a bit clear) even under -fno-builtin or
 * -ffreestanding, where fabs would become a libm call. */
#if defined(__GNUC__)
#define FABS __builtin_fabs
#else
#define FABS fabs
#endif
#define RCOND_MIN AOA_RCOND_MIN_F64
#define UNIT_ROUNDOFF AOA_EXACT_F64(0x1p-53) /* 2^-53: half an ulp of 1 */
#define ANGLE_LIMIT AOA_ANGLE_LIMIT_F64
#define UBITS uint64_t
#define HALF_PI AOA_EXACT_F64(0x1.921fb54442d18p+0) /* pi/2 rounded to double (down) */
#define NAN_T AOA_NAN_F64
#define STATE aoa_state_f64
#define UAV aoa_uav_f64
#define CIS_RESULT aoa_cis_result_f64
#define WLS_RESULT aoa_msd_wls_result_f64
#define FDE_RESULT aoa_fde_result_f64
#define MIN_COS2 AOA_WLS_MIN_COS2_F64
#define MANT_BITS 52 /* stored significand bits */
#define EXP_BIAS 1023 /* exponent bias */
#if defined(AOA_TRACK_UNROLL_F64) /* aoa_internal.h says why not by default */
#define TRACK_UNROLL(n) AOA_UNROLL(n)
#else
#define TRACK_UNROLL(n)
#endif
#define TRACK aoa_track_f64
#define TRACK_CONFIG aoa_track_config_f64
#define NORMAL_MIN AOA_EXACT_F64(0x1p-1022) /* smallest normal number, DBL_MIN */

#include "msd_ls.template.c"
#include "cis.template.c"
#include "msd_wls.template.c"
#include "fde.template.c" /* after msd_wls: uses its helpers */
#include "dir.template.c"
#include "frames.template.c" /* body frame and attitude into ENU */
#include "track.template.c" /* after msd_wls and fde: uses their helpers */

#include "params_undef.h"

#include "aoa_build_guard.h" /* last: restores the includer's options; NOLINT(readability-duplicate-include) */
