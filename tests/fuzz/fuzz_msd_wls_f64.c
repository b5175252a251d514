/* libFuzzer target: aoa_msd_wls_f64 (one-shot MSD-WLS).
 * The harness is tests/fuzz/fuzz.template.c; this file only selects the
 * entry point and the precision. */
#define FUZZ_PRECISION 64
#define FUZZ_NAME "msd_wls_f64"
#define FUZZ_TARGET_MSD_WLS
#include "fuzz.template.c"
