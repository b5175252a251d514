/* Undefines the estimator templates' parameters at the end of an
 * instantiation file (aoa_f32.c, aoa_f64.c), so that none leaks past the
 * templates that use them.  The list is the one aoa_f32.c defines. */
#undef T
#undef SFX
#undef LIT
#undef SQRT
#undef SINCOS
#undef RCOND_MIN
#undef AZ_LIMIT
#undef HALF_PI
#undef NAN_T
#undef STATE
#undef CIS_RESULT
#undef WLS_RESULT
#undef MIN_COS2
