/*
 * Golden-vector check on the target: the one C runner of the golden
 * pipeline (tests/golden/golden_run.c, the host test's too) on the cases
 * of the tests/golden files with m <= AOA_MAX_UAVS, embedded at build time
 * by tests/golden/gen_c_header.py: float32 on the hardware FPU, float64 in
 * soft-float (libgcc), each through the one-shot and the incremental API;
 * every status and output bit pattern must equal the reference's.
 *
 * Prints each mismatching case, then "golden: N passed, M failed".
 * Exit status: 0 all passed; 1 any mismatch; 2 no case embedded.
 */
#include "platform.h"

static void golden_puts(const char *s)
{
    plat_puts(s);
}

#include "golden_run.c"

int main(void)
{
    return golden_run_all();
}
