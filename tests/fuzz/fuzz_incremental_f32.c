/* libFuzzer target: sequences of aoa_reset_f32, aoa_add_f32 and
 * aoa_solve_{msd,cis,wls}_f32 on one state.
 * The harness is tests/fuzz/fuzz.template.c; this file only selects the
 * entry point and the precision. */
#define FUZZ_PRECISION 32
#define FUZZ_NAME "incremental_f32"
#define FUZZ_TARGET_INCREMENTAL
#include "fuzz.template.c"
