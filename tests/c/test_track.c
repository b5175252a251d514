/* C unit tests of the tracker (aoa_track_*), both precisions (meson
 * test: track). */
#include <math.h>
#include <stdint.h>
#include <string.h>

#include "aoa3d.h"
#include "check.h"
#include "spd6.h"

#define T float
#define SFX(name) name##_f32
#define LIT(x) x##f
#define TRACK aoa_track_f32
#define CFG aoa_track_config_f32
#define STATE aoa_state_f32
#define RTOL 4e-7
#include "track_tests.template.c"
#undef T
#undef SFX
#undef LIT
#undef TRACK
#undef CFG
#undef STATE
#undef RTOL

#define T double
#define SFX(name) name##_f64
#define LIT(x) x
#define TRACK aoa_track_f64
#define CFG aoa_track_config_f64
#define STATE aoa_state_f64
#define RTOL 1e-15
#include "track_tests.template.c"

int main(void)
{
    /* the sizes include/aoa3d.h gives (no per-UAV storage) */
    CHECK(sizeof(aoa_track_f32) == 132u);
    CHECK(sizeof(aoa_track_f64) == 256u);
    run_track_tests_f32();
    run_track_tests_f64();
    return check_report("test_track");
}
