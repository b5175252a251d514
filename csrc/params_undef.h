/* SPDX-License-Identifier: MIT */
/* Undefines the templates' parameters at the end of an instantiation
 * (aoa_f32.c, aoa_f64.c, each precision of sincos.c), so that none leaks
 * past the templates that use them.  The list is the one aoa_f32.c
 * defines. */
#undef T
#undef SFX
#undef LIT
#undef LIT_X
#undef UBITS
#undef SQRT
#undef FABS
#undef RCOND_MIN
#undef UNIT_ROUNDOFF
#undef ANGLE_LIMIT
#undef HALF_PI
#undef NAN_T
#undef STATE
#undef UAV
#undef CIS_RESULT
#undef WLS_RESULT
#undef FDE_RESULT
#undef MIN_COS2
#undef NORMAL_MIN
#undef MANT_BITS
#undef EXP_BIAS
#undef TRACK
#undef TRACK_CONFIG
#undef TRACK_UNROLL
