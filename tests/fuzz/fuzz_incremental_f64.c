/* libFuzzer target: sequences of aoa_reset_f64, aoa_add_f64 and
 * aoa_solve_{msd,cis,wls}_f64 on one state.
 * The harness is tests/fuzz/fuzz.template.c; this file only selects the
 * entry point and the precision. */
#define FUZZ_PRECISION 64
#define FUZZ_NAME "incremental_f64"
#define FUZZ_TARGET_INCREMENTAL
#include "fuzz.template.c"
