/* libFuzzer target: the tracker aoa_track_*_f64 (tests/fuzz/fuzz_track.template.c). */
#define FUZZ_PRECISION 64
#include "fuzz_track.template.c"
