/*
 * Golden-vector check on the target: every case of the tests/golden files with
 * m <= AOA_MAX_UAVS (embedded by gen_golden_header.py at build time) runs
 * through the core, float32 on the hardware FPU and float64 in soft-float
 * (libgcc), and every output's bit pattern and the status must equal the
 * reference's.  Cases that succeed are also run through the incremental
 * API (reset, add per UAV, solve), which must give the same bits.
 * MSD-WLS cases (position, covariance xx xy xz yy yz zz, sigma2) run
 * through aoa_msd_wls_* with a static work state, then, error cases too,
 * through reset + add per UAV + aoa_solve_wls_* (errors such as P > 100,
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

/* Inputs of the case under test, unpacked from bits (static: no big
 * stack frames, as on a flight controller). */
static float pos32[AOA_MAX_UAVS][3], az32[AOA_MAX_UAVS], el32[AOA_MAX_UAVS];
static double pos64[AOA_MAX_UAVS][3], az64[AOA_MAX_UAVS], el64[AOA_MAX_UAVS];
static aoa_state_f32 st32;
static aoa_state_f64 st64;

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

static int run_f32(const golden_case_f32 *c)
{
    const uint32_t(*u)[5] = &golden_uav_f32[c->uav];
    float init[3], pos[3];
    const float *ip = c->has_init ? init : NULL;
    aoa_cis_result_f32 r;
    int st, ok = 1, k;
    unsigned i;

    for (i = 0; i < c->m; ++i) {
        for (k = 0; k < 3; ++k) {
            pos32[i][k] = f32_from_bits(u[i][k]);
        }
        az32[i] = f32_from_bits(u[i][3]);
        el32[i] = f32_from_bits(u[i][4]);
    }
    for (k = 0; k < 3; ++k) {
        init[k] = f32_from_bits(c->init[k]);
    }
    if (c->estimator == GOLDEN_MSD_LS) {
        st = aoa_msd_ls_f32((const float(*)[3])pos32, az32, el32, c->m, pos);
        CMP(ok, c->id, "f32", "status", st, c->status, 0);
        for (k = 0; k < 3; ++k) {
            CMP(ok, c->id, "f32", "position", f32_bits(pos[k]),
                c->position[k], 32);
        }
        if (st == AOA_OK) { /* incremental form: same bits */
            aoa_reset_f32(&st32);
            for (i = 0; i < c->m; ++i) {
                aoa_add_f32(&st32, pos32[i], az32[i], el32[i]);
            }
            st = aoa_solve_msd_f32(&st32, pos);
            CMP(ok, c->id, "f32", "incremental status", st, c->status, 0);
            for (k = 0; k < 3; ++k) {
                CMP(ok, c->id, "f32", "incremental position",
                    f32_bits(pos[k]), c->position[k], 32);
            }
        }
        return ok;
    }
    st = aoa_cis_f32((const float(*)[3])pos32, az32, el32, c->m,
                     c->iterations, ip, &st32, &r);
    CMP(ok, c->id, "f32", "status", st, c->status, 0);
    for (k = 0; k < 3; ++k) {
        CMP(ok, c->id, "f32", "position", f32_bits(r.position[k]),
            c->position[k], 32);
    }
    CMP(ok, c->id, "f32", "radius", f32_bits(r.radius), c->radius, 32);
    CMP(ok, c->id, "f32", "sigma2_paper", f32_bits(r.sigma2_paper),
        c->sigma2_paper, 32);
    CMP(ok, c->id, "f32", "sigma2", f32_bits(r.sigma2), c->sigma2, 32);
    if (st == AOA_OK) { /* the state aoa_cis_f32 filled: solve again */
        st = aoa_solve_cis_f32(&st32, c->iterations, ip, &r);
        CMP(ok, c->id, "f32", "incremental status", st, c->status, 0);
        CMP(ok, c->id, "f32", "incremental radius", f32_bits(r.radius),
            c->radius, 32);
        CMP(ok, c->id, "f32", "incremental sigma2", f32_bits(r.sigma2),
            c->sigma2, 32);
    }
    return ok;
}

/* MSD-WLS, float32: one-shot with st32 as the work state, then the
 * incremental API on st32 again (reset first). */
static int run_wls_f32(const golden_case_f32 *c)
{
    const uint32_t(*u)[5] = &golden_uav_f32[c->uav];
    float sigma[2];
    const float *sp = c->has_init ? sigma : NULL;
    aoa_wls_result_f32 r;
    int st, ok = 1, k, pass;
    unsigned i;

    for (i = 0; i < c->m; ++i) {
        for (k = 0; k < 3; ++k) {
            pos32[i][k] = f32_from_bits(u[i][k]);
        }
        az32[i] = f32_from_bits(u[i][3]);
        el32[i] = f32_from_bits(u[i][4]);
    }
    sigma[0] = f32_from_bits(c->sigma[0]);
    sigma[1] = f32_from_bits(c->sigma[1]);
    for (pass = 0; pass < 2; ++pass) {
        const char *what_st = pass ? "incremental status" : "status";
        if (pass == 0) {
            st = aoa_msd_wls_f32((const float(*)[3])pos32, az32, el32, c->m,
                                 c->iterations, sp, &st32, &r);
        } else {
            st = aoa_reset_f32(&st32);
            for (i = 0; st == AOA_OK && i < c->m; ++i) {
                st = aoa_add_f32(&st32, pos32[i], az32[i], el32[i]);
            }
            if (st != AOA_OK) { /* the first failing UAV decides */
                CMP(ok, c->id, "f32", "incremental add status", st,
                    c->status, 0);
                break;
            }
            st = aoa_solve_wls_f32(&st32, c->iterations, sp, &r);
        }
        CMP(ok, c->id, "f32", what_st, st, c->status, 0);
        for (k = 0; k < 3; ++k) {
            CMP(ok, c->id, "f32", pass ? "incremental position" : "position",
                f32_bits(r.position[k]), c->position[k], 32);
        }
        for (k = 0; k < 6; ++k) {
            CMP(ok, c->id, "f32",
                pass ? "incremental covariance" : "covariance",
                f32_bits(r.covariance[k]), c->covariance[k], 32);
        }
        CMP(ok, c->id, "f32", pass ? "incremental sigma2" : "sigma2",
            f32_bits(r.sigma2), c->sigma2, 32);
    }
    return ok;
}

/* The same for double: identical code, soft-float on this core. */
static int run_wls_f64(const golden_case_f64 *c)
{
    const uint64_t(*u)[5] = &golden_uav_f64[c->uav];
    double sigma[2];
    const double *sp = c->has_init ? sigma : NULL;
    aoa_wls_result_f64 r;
    int st, ok = 1, k, pass;
    unsigned i;

    for (i = 0; i < c->m; ++i) {
        for (k = 0; k < 3; ++k) {
            pos64[i][k] = f64_from_bits(u[i][k]);
        }
        az64[i] = f64_from_bits(u[i][3]);
        el64[i] = f64_from_bits(u[i][4]);
    }
    sigma[0] = f64_from_bits(c->sigma[0]);
    sigma[1] = f64_from_bits(c->sigma[1]);
    for (pass = 0; pass < 2; ++pass) {
        const char *what_st = pass ? "incremental status" : "status";
        if (pass == 0) {
            st = aoa_msd_wls_f64((const double(*)[3])pos64, az64, el64, c->m,
                                 c->iterations, sp, &st64, &r);
        } else {
            st = aoa_reset_f64(&st64);
            for (i = 0; st == AOA_OK && i < c->m; ++i) {
                st = aoa_add_f64(&st64, pos64[i], az64[i], el64[i]);
            }
            if (st != AOA_OK) {
                CMP(ok, c->id, "f64", "incremental add status", st,
                    c->status, 0);
                break;
            }
            st = aoa_solve_wls_f64(&st64, c->iterations, sp, &r);
        }
        CMP(ok, c->id, "f64", what_st, st, c->status, 0);
        for (k = 0; k < 3; ++k) {
            CMP(ok, c->id, "f64", pass ? "incremental position" : "position",
                f64_bits(r.position[k]), c->position[k], 64);
        }
        for (k = 0; k < 6; ++k) {
            CMP(ok, c->id, "f64",
                pass ? "incremental covariance" : "covariance",
                f64_bits(r.covariance[k]), c->covariance[k], 64);
        }
        CMP(ok, c->id, "f64", pass ? "incremental sigma2" : "sigma2",
            f64_bits(r.sigma2), c->sigma2, 64);
    }
    return ok;
}

/* The same for double: identical code, soft-float on this core. */
static int run_f64(const golden_case_f64 *c)
{
    const uint64_t(*u)[5] = &golden_uav_f64[c->uav];
    double init[3], pos[3];
    const double *ip = c->has_init ? init : NULL;
    aoa_cis_result_f64 r;
    int st, ok = 1, k;
    unsigned i;

    for (i = 0; i < c->m; ++i) {
        for (k = 0; k < 3; ++k) {
            pos64[i][k] = f64_from_bits(u[i][k]);
        }
        az64[i] = f64_from_bits(u[i][3]);
        el64[i] = f64_from_bits(u[i][4]);
    }
    for (k = 0; k < 3; ++k) {
        init[k] = f64_from_bits(c->init[k]);
    }
    if (c->estimator == GOLDEN_MSD_LS) {
        st = aoa_msd_ls_f64((const double(*)[3])pos64, az64, el64, c->m, pos);
        CMP(ok, c->id, "f64", "status", st, c->status, 0);
        for (k = 0; k < 3; ++k) {
            CMP(ok, c->id, "f64", "position", f64_bits(pos[k]),
                c->position[k], 64);
        }
        if (st == AOA_OK) {
            aoa_reset_f64(&st64);
            for (i = 0; i < c->m; ++i) {
                aoa_add_f64(&st64, pos64[i], az64[i], el64[i]);
            }
            st = aoa_solve_msd_f64(&st64, pos);
            CMP(ok, c->id, "f64", "incremental status", st, c->status, 0);
            for (k = 0; k < 3; ++k) {
                CMP(ok, c->id, "f64", "incremental position",
                    f64_bits(pos[k]), c->position[k], 64);
            }
        }
        return ok;
    }
    st = aoa_cis_f64((const double(*)[3])pos64, az64, el64, c->m,
                     c->iterations, ip, &st64, &r);
    CMP(ok, c->id, "f64", "status", st, c->status, 0);
    for (k = 0; k < 3; ++k) {
        CMP(ok, c->id, "f64", "position", f64_bits(r.position[k]),
            c->position[k], 64);
    }
    CMP(ok, c->id, "f64", "radius", f64_bits(r.radius), c->radius, 64);
    CMP(ok, c->id, "f64", "sigma2_paper", f64_bits(r.sigma2_paper),
        c->sigma2_paper, 64);
    CMP(ok, c->id, "f64", "sigma2", f64_bits(r.sigma2), c->sigma2, 64);
    if (st == AOA_OK) {
        st = aoa_solve_cis_f64(&st64, c->iterations, ip, &r);
        CMP(ok, c->id, "f64", "incremental status", st, c->status, 0);
        CMP(ok, c->id, "f64", "incremental radius", f64_bits(r.radius),
            c->radius, 64);
        CMP(ok, c->id, "f64", "incremental sigma2", f64_bits(r.sigma2),
            c->sigma2, 64);
    }
    return ok;
}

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
