/* libFuzzer target: aoa_msd_ls_dir_f64 (one-shot MSD-LS from direction vectors).
 * The harness is tests/fuzz/fuzz.template.c + fuzz_dir.template.c; this
 * file only selects the entry point and the precision. */
#define FUZZ_PRECISION 64
#define FUZZ_NAME "msd_ls_dir_f64"
#define FUZZ_TARGET_DIR
#define FUZZ_DIR_MSD_LS
#include "fuzz.template.c"
