/* libFuzzer target: aoa_cis_dir_f32 (one-shot CIS from direction vectors).
 * The harness is tests/fuzz/fuzz.template.c + fuzz_dir.template.c; this
 * file only selects the entry point and the precision. */
#define FUZZ_PRECISION 32
#define FUZZ_NAME "cis_dir_f32"
#define FUZZ_TARGET_DIR
#define FUZZ_DIR_CIS
#include "fuzz.template.c"
