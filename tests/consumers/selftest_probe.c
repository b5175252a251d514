/* SPDX-License-Identifier: MIT */
/*
 * The boot-time self-test in a host program built and LINKED with a flag
 * set's flags (tests/consumers/flag_matrix.sh): prints
 * "selftest_probe: f32 <status>, f64 <status>" and exits 0 if both are
 * AOA_OK.  A link with -ffast-math, -Ofast or -funsafe-math-optimizations
 * pulls in crtfastmath.o, whose constructor turns on flush-to-zero and
 * denormals-are-zero for the whole process: the self-test must then say
 * AOA_ERR_SELFTEST (its subnormal vector), so a program can refuse to run.
 */
#include <stdio.h>

#include "aoa3d.h"

static aoa_state_f32 work_f32;
static aoa_state_f64 work_f64;

int main(void)
{
    const aoa_status st32 = aoa_selftest_f32(&work_f32, NULL);
    const aoa_status st64 = aoa_selftest_f64(&work_f64, NULL);
    printf("selftest_probe: f32 %s, f64 %s\n", aoa_status_name(st32),
           aoa_status_name(st64));
    return st32 != AOA_OK || st64 != AOA_OK;
}
