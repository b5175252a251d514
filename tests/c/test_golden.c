/*
 * Golden vectors on the host: the C core must reproduce, bit for bit, the
 * results that pyaoa.reference wrote into the tests/golden files, through the
 * one-shot and the incremental API.  The cases are embedded at build time
 * (tests/golden/gen_c_header.py -> golden_data.h) and run by the one C
 * runner, tests/golden/golden_run.c, which the firmware image
 * (firmware_example/golden.c) runs on the Cortex-M4F too.
 */
#include <stdio.h>

static void golden_puts(const char *s)
{
    fputs(s, stdout);
}

#include "golden_run.c"

int main(void)
{
    return golden_run_all();
}
