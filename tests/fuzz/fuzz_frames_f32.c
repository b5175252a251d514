/* libFuzzer target: aoa_body_to_enu_f32 and aoa_body_azel_to_enu_f32.
 * The harness is tests/fuzz/fuzz_frames.template.c; this file only selects
 * the precision. */
#define FUZZ_PRECISION 32
#define FUZZ_NAME "frames_f32"
#include "fuzz_frames.template.c"
