/* libFuzzer target: aoa_fde_f32 (FDE; also aoa_solve_fde_f32 and
 * aoa_solve_msd_wls_uav_f32 through its identities).  The harness is
 * tests/fuzz/fuzz.template.c (FDE part: fuzz_fde.part.c); this file only
 * selects the entry point and the precision. */
#define FUZZ_PRECISION 32
#define FUZZ_NAME "fde_f32"
#define FUZZ_TARGET_FDE
#include "fuzz.template.c"
