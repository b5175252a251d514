/* libFuzzer target: aoa_cis_f32 (one-shot CIS).
 * The harness is tests/fuzz/fuzz.template.c; this file only selects the
 * entry point and the precision. */
#define FUZZ_PRECISION 32
#define FUZZ_NAME "cis_f32"
#define FUZZ_TARGET_CIS
#include "fuzz.template.c"
