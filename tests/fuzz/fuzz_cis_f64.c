/* libFuzzer target: aoa_cis_f64 (one-shot CIS).
 * The harness is tests/fuzz/fuzz.template.c; this file only selects the
 * entry point and the precision. */
#define FUZZ_PRECISION 64
#define FUZZ_NAME "cis_f64"
#define FUZZ_TARGET_CIS
#include "fuzz.template.c"
