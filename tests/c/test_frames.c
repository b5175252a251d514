/* C unit tests of the frames helper aoa_body_to_enu / aoa_body_azel_to_enu,
 * both precisions (meson test: frames).  Known rotations, the length of
 * a result, every bad input with its status and NaN output, and the
 * result fed to the core. */
#include <math.h>
#include <stdint.h>
#include <string.h>

#include "aoa3d.h"
#include "check.h"

#define T float
#define SFX(name) name##_f32
#define LIT(x) x##f
#define TOL 2e-6
#define HUGE_V 3.0e38f
#include "frames_tests.template.c"
#undef T
#undef SFX
#undef LIT
#undef TOL
#undef HUGE_V

#define T double
#define SFX(name) name##_f64
#define LIT(x) x
#define TOL 1e-14
#define HUGE_V 1.0e300
#include "frames_tests.template.c"

int main(void)
{
    run_frames_tests_f32();
    run_frames_tests_f64();
    return check_report("test_frames");
}
