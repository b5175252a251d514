/* libFuzzer target: aoa_fde_dir_f32 (FDE from direction vectors; also
 * aoa_msd_wls_uav_dir_f32, aoa_solve_fde_f32 and
 * aoa_solve_msd_wls_uav_f32 through the identities).  The harness is
 * tests/fuzz/fuzz.template.c (FDE part: fuzz_fde.part.c, vectors:
 * fuzz_dirvec.part.c); this file only selects the entry point and the
 * precision. */
#define FUZZ_PRECISION 32
#define FUZZ_NAME "fde_dir_f32"
#define FUZZ_TARGET_FDE
#define FUZZ_FDE_DIR
#include "fuzz.template.c"
