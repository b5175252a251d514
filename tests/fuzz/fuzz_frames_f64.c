/* libFuzzer target: aoa_body_to_enu_f64 and aoa_body_azel_to_enu_f64.
 * The harness is tests/fuzz/fuzz_frames.template.c; this file only selects
 * the precision. */
#define FUZZ_PRECISION 64
#define FUZZ_NAME "frames_f64"
#include "fuzz_frames.template.c"
