/* libFuzzer target: the SIMD batch path's aoa_simd_msd_ls_f64 (pyaoa/simd/)
 * against the one-shot aoa_msd_ls_f64 on the same input (FUZZ_SIMD).
 * The harness is tests/fuzz/fuzz.template.c; this file only selects the
 * entry point and the precision. */
#define FUZZ_PRECISION 64
#define FUZZ_NAME "simd_msd_ls_f64"
#define FUZZ_TARGET_MSD_LS
#define FUZZ_SIMD
#include "fuzz.template.c"
