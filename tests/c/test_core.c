/* C unit tests of the estimators, both precisions (meson test: core). */
#include <float.h>
#include <math.h>
#include <stdint.h>
#include <string.h>

#include "aoa3d.h"
#include "check.h"

#define MAXM AOA_MAX_UAVS

/* float32 */
#define T float
#define SFX(name) name##_f32
#define LIT(x) x##f
#define TOL 2e-5
#define STATE aoa_state_f32
#define CIS_RESULT aoa_cis_result_f32
#define WLS_RESULT aoa_msd_wls_result_f32
#define TINY_SIGMA 1e-30f
#define FDE_RESULT aoa_fde_result_f32
/* the smallest sigma with a normal square (2^-63) and the float below it;
 * the largest with a finite square and the float above it */
#define SIGMA_LO 0x1p-63f
#define SIGMA_LO_BELOW 0x1.fffffep-64f
#define SIGMA_HI 0x1.fffffep+63f
#define SIGMA_HI_ABOVE 0x1p+64f
#define T_MAX FLT_MAX
#define AZ_LIMIT AOA_AZ_LIMIT_F32
#define HALF_PI 1.57079637f
#define BIG 3.0e38f
#define HUGE_SCALE 1.0e30f
#include "core_tests.template.c"
#undef T
#undef SFX
#undef LIT
#undef TOL
#undef STATE
#undef CIS_RESULT
#undef WLS_RESULT
#undef TINY_SIGMA
#undef FDE_RESULT
#undef SIGMA_LO
#undef SIGMA_LO_BELOW
#undef SIGMA_HI
#undef SIGMA_HI_ABOVE
#undef T_MAX
#undef AZ_LIMIT
#undef HALF_PI
#undef BIG
#undef HUGE_SCALE

/* float64 */
#define T double
#define SFX(name) name##_f64
#define LIT(x) x
#define TOL 1e-12
#define STATE aoa_state_f64
#define CIS_RESULT aoa_cis_result_f64
#define WLS_RESULT aoa_msd_wls_result_f64
#define TINY_SIGMA 1e-200
#define FDE_RESULT aoa_fde_result_f64
#define SIGMA_LO 0x1p-511
#define SIGMA_LO_BELOW 0x1.fffffffffffffp-512
#define SIGMA_HI 0x1.fffffffffffffp+511
#define SIGMA_HI_ABOVE 0x1p+512
#define T_MAX DBL_MAX
#define AZ_LIMIT AOA_AZ_LIMIT_F64
#define HALF_PI 1.5707963267948966
#define BIG 1.7e308
#define HUGE_SCALE 1.0e300
#include "core_tests.template.c"

static void test_status_names(void)
{
    CHECK(strcmp(aoa_status_name(AOA_OK), "AOA_OK") == 0);
    CHECK(strcmp(aoa_status_name(AOA_ERR_ILL_CONDITIONED),
                 "AOA_ERR_ILL_CONDITIONED") == 0);
    CHECK(strcmp(aoa_status_name(AOA_ERR_OVERFLOW), "AOA_ERR_OVERFLOW") == 0);
    CHECK(strcmp(aoa_status_name(AOA_ERR_DEGENERATE), "AOA_ERR_DEGENERATE") ==
          0);
    CHECK(strcmp(aoa_status_name(AOA_ERR_SIGMA), "AOA_ERR_SIGMA") == 0);
    CHECK(strcmp(aoa_status_name(-99), "AOA_ERR_UNKNOWN") == 0);
}

int main(void)
{
    run_all_f32();
    run_all_f64();
    test_status_names();
    return check_report("test_core");
}
