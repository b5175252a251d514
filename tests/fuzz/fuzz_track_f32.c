/* libFuzzer target: the tracker aoa_track_*_f32 (tests/fuzz/fuzz_track.template.c). */
#define FUZZ_PRECISION 32
#include "fuzz_track.template.c"
