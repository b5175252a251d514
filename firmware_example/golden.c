/*
 * Golden-vector check on the target: the one C runner of the golden
 * pipeline (tests/golden/golden_run.c, the host test's too) on the cases
 * of the tests/golden files with m <= AOA_MAX_UAVS, embedded at build time
 * by tests/golden/gen_c_header.py: float32 on the hardware FPU, float64 in
 * soft-float (libgcc), each through the one-shot and the incremental API;
 * every status and output bit pattern must equal the reference's.
 *
 * Prints each mismatching case, then "golden: N passed, M failed".
 * Then the boot-time self-test of both precisions (aoa_selftest_f32 /
 * _f64: its embedded known answers on the target), one line
 * "golden: self-test f32 AOA_OK, f64 AOA_OK".  On a target with a
 * hardware single-precision FPU, the float self-test once more with the
 * FPSCR rounding mode set to toward zero, as start code that left the FPU
 * in another mode would: it must fail ("golden: self-test f32, FPSCR
 * round toward zero: AOA_ERR_SELFTEST (caught)"), else the run fails.
 * Exit status: 0 all passed; 1 any mismatch (a self-test failure, or a
 * rounding-mode change it missed, too); 2 no case embedded.
 */
#include "platform.h"

static void golden_puts(const char *s)
{
    plat_puts(s);
}

#include "golden_run.c"

#if defined(__ARM_FP) && (__ARM_FP & 4) && !defined(__SOFTFP__)
#define GOLDEN_HAVE_FPSCR 1
/* FPSCR bits 23:22, RMode: 0 to nearest, 3 toward zero. */
#define FPSCR_RMODE_MASK (3u << 22)
#define FPSCR_RMODE_ZERO (3u << 22)
static uint32_t fpscr_get(void)
{
    uint32_t v;
    __asm__ volatile("vmrs %0, fpscr" : "=r"(v));
    return v;
}
static void fpscr_set(uint32_t v)
{
    __asm__ volatile("vmsr fpscr, %0" : : "r"(v) : "memory");
}
#endif

/* One precision's self-test, on the runner's scratch state: 0 if it
 * passed; else its status and first failing case are printed. */
static int selftest_line(const char *prec, aoa_status st, unsigned failed)
{
    plat_puts(prec);
    plat_puts(aoa_status_name(st));
    if (st != AOA_OK) {
        plat_puts(" (first failing case ");
        print_uint(failed);
        plat_puts(")");
    }
    return st != AOA_OK;
}

#if defined(GOLDEN_FLUSH_TO_ZERO) && defined(GOLDEN_HAVE_FPSCR)
/* The image variant with FPSCR.FZ (bit 24, flush-to-zero) set before
 * anything runs, as crtfastmath.o's constructor or a vendor's start code
 * would: the golden cases with subnormal inputs or results then differ
 * in float32 (float64 is soft-float, FPSCR does not reach it), and the
 * float self-test must say so. */
#define FPSCR_FZ (1u << 24)
#endif

int main(void)
{
    unsigned failed32 = 0u, failed64 = 0u;
    int rc;
#ifdef FPSCR_FZ
    fpscr_set(fpscr_get() | FPSCR_FZ);
    plat_puts("golden: FPSCR.FZ set (flush-to-zero)\n");
#endif
    rc = golden_run_all();
    const aoa_status st32 = aoa_selftest_f32(&work_f32, &failed32);
    const aoa_status st64 = aoa_selftest_f64(&work_f64, &failed64);
    int bad;
    plat_puts("golden: self-test");
    bad = selftest_line(" f32 ", st32, failed32);
    bad |= selftest_line(", f64 ", st64, failed64);
    plat_puts("\n");
#ifdef GOLDEN_HAVE_FPSCR
    {
        const uint32_t saved = fpscr_get();
        aoa_status st;
        fpscr_set((saved & ~FPSCR_RMODE_MASK) | FPSCR_RMODE_ZERO);
        st = aoa_selftest_f32(&work_f32, &failed32);
        fpscr_set(saved);
        plat_puts("golden: self-test f32, FPSCR round toward zero: ");
        plat_puts(aoa_status_name(st));
        plat_puts(st == AOA_ERR_SELFTEST ? " (caught)\n" : " (MISSED)\n");
        bad |= st != AOA_ERR_SELFTEST;
    }
#endif
    return rc != 0 ? rc : bad;
}
