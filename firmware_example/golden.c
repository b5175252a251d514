/*
 * Golden-vector check on the target: every case of the tests/golden files with
 * m <= AOA_MAX_UAVS (embedded by gen_golden_header.py at build time) runs
 * through the core, float32 on the hardware FPU and float64 in soft-float
 * (libgcc), and every output's bit pattern and the status must equal the
 * reference's.  Cases that succeed are also run through the incremental
 * API (reset, add per UAV, solve), which must give the same bits.
 * MSD-WLS cases (position, covariance xx xy xz yy yz zz, sigma2) run
 * through aoa_msd_wls_* with a static work state, then, error cases too,
 * through reset + add per UAV + aoa_solve_msd_wls_* (errors such as P > 100,
 * a bad sigma or a degenerate estimate come from the solve; an input
 * error from the first failing add).
 *
 * Prints each mismatching case ID, then "golden: N passed, M failed".
 * Exit status: 0 all passed; 1 any mismatch; 2 no case embedded.
 */
#include "aoa3d.h"
#include "golden_data.h"
#include "platform.h"

static unsigned n_passed, n_failed;

/* Report the first differing field of a case (only once per case). */
static int first_diff;
static void mismatch(const char *id, const char *prec, const char *what,
                     uint64_t got, uint64_t want, int bits)
{
    if (!first_diff) {
        return;
    }
    first_diff = 0;
    plat_puts("MISMATCH ");
    plat_puts(id);
    plat_puts(" (");
    plat_puts(prec);
    plat_puts(") ");
    plat_puts(what);
    plat_puts(": got ");
    if (bits == 32) {
        print_hex32((uint32_t)got);
    } else if (bits == 64) {
        print_hex64(got);
    } else {
        print_int((int32_t)got);
    }
    plat_puts(", want ");
    if (bits == 32) {
        print_hex32((uint32_t)want);
    } else if (bits == 64) {
        print_hex64(want);
    } else {
        print_int((int32_t)want);
    }
    plat_putc('\n');
}

#define CMP(ok, id, prec, what, got, want, bits)                          \
    do {                                                                  \
        if ((uint64_t)(got) != (uint64_t)(want)) {                        \
            mismatch(id, prec, what, (uint64_t)(got), (uint64_t)(want),   \
                     bits);                                               \
            ok = 0;                                                       \
        }                                                                 \
    } while (0)

/* float32 on the FPU, float64 in soft-float: the same code. */
#define T float
#define SFX(name) name##_f32
#define UBITS uint32_t
#define NBITS 32
#define PREC "f32"
#define TO_BITS f32_bits
#define FROM_BITS f32_from_bits
#include "golden_check.template.c"
#undef T
#undef SFX
#undef UBITS
#undef NBITS
#undef PREC
#undef TO_BITS
#undef FROM_BITS

#define T double
#define SFX(name) name##_f64
#define UBITS uint64_t
#define NBITS 64
#define PREC "f64"
#define TO_BITS f64_bits
#define FROM_BITS f64_from_bits
#include "golden_check.template.c"

int main(void)
{
    unsigned i;

    plat_puts("golden: ");
    print_uint(GOLDEN_N_F32);
    plat_puts(" f32 + ");
    print_uint(GOLDEN_N_F64);
    plat_puts(" f64 cases (");
    print_uint(GOLDEN_N_MSD_LS);
    plat_puts(" msd_ls, ");
    print_uint(GOLDEN_N_CIS);
    plat_puts(" cis, ");
    print_uint(GOLDEN_N_MSD_WLS);
    plat_puts(" msd_wls) from ");
    print_uint(GOLDEN_FILES);
    plat_puts(" file(s); skipped ");
    print_uint(GOLDEN_SKIPPED_M);
    plat_puts(" with m > ");
    print_uint(GOLDEN_MAX_M);
    plat_puts(", ");
    print_uint(GOLDEN_SKIPPED_ESTIMATOR);
    plat_puts(" of unknown estimators\n");

    for (i = 0; i < GOLDEN_N_F32; ++i) {
        const golden_case_f32 *c = &golden_cases_f32[i];
        first_diff = 1;
        if (c->estimator == GOLDEN_MSD_WLS ? run_wls_f32(c) : run_f32(c)) {
            ++n_passed;
        } else {
            ++n_failed;
        }
    }
    for (i = 0; i < GOLDEN_N_F64; ++i) {
        const golden_case_f64 *c = &golden_cases_f64[i];
        first_diff = 1;
        if (c->estimator == GOLDEN_MSD_WLS ? run_wls_f64(c) : run_f64(c)) {
            ++n_passed;
        } else {
            ++n_failed;
        }
    }
    plat_puts("golden: ");
    print_uint(n_passed);
    plat_puts(" passed, ");
    print_uint(n_failed);
    plat_puts(" failed\n");
    if (n_failed != 0u) {
        return 1;
    }
    if (n_passed == 0u) {
        plat_puts("golden: no case embedded (no tests/golden files?)\n");
        return 2;
    }
    return 0;
}
