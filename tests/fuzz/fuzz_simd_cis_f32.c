/* libFuzzer target: the SIMD batch path's aoa_simd_cis_f32 (pyaoa/simd/)
 * against the one-shot aoa_cis_f32 on the same input (FUZZ_SIMD).
 * The harness is tests/fuzz/fuzz.template.c; this file only selects the
 * entry point and the precision. */
#define FUZZ_PRECISION 32
#define FUZZ_NAME "simd_cis_f32"
#define FUZZ_TARGET_CIS
#define FUZZ_SIMD
#include "fuzz.template.c"
