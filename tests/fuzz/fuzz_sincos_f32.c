/* libFuzzer target: aoa_sincos_f32.
 * The harness is tests/fuzz/fuzz.template.c; this file only selects the
 * entry point and the precision. */
#define FUZZ_PRECISION 32
#define FUZZ_NAME "sincos_f32"
#define FUZZ_TARGET_SINCOS
#include "fuzz.template.c"
