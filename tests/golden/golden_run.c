/*
 * The one C golden runner, used by the host test (tests/c/test_golden.c)
 * and by the firmware image (firmware_example/golden.c).  Every case of
 * the golden files with m <= AOA_MAX_UAVS (embedded at build time by
 * gen_c_header.py as golden_data.h) runs through the core twice: the
 * one-shot call, then reset + add per UAV + solve on the incremental
 * state; the status and every output's bit pattern must equal the
 * reference's.  float32 and float64 are one template
 * (golden_run.template.c) instantiated twice.
 *
 * The includer defines, before including this file,
 *     static void golden_puts(const char *s);
 * (stdout on a PC, semihosting on the target) and then calls
 * golden_run_all().  It prints each mismatching case, then
 * "golden: N passed, M failed".  Return value: 0 all passed; 1 any
 * mismatch; 2 no case embedded.
 */
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include "aoa3d.h"
#include "golden_data.h"

static unsigned golden_n_passed, golden_n_failed;

static void golden_put_uint(uint64_t v)
{
    char buf[24];
    int i = (int)sizeof buf - 1;
    buf[i] = '\0';
    do {
        buf[--i] = (char)('0' + (int)(v % 10u));
        v /= 10u;
    } while (v != 0u);
    golden_puts(&buf[i]);
}

static void golden_put_int(int v)
{
    if (v < 0) {
        golden_puts("-");
        golden_put_uint((uint64_t)(-(int64_t)v));
    } else {
        golden_put_uint((uint64_t)v);
    }
}

static void golden_put_hex(uint64_t v, int digits)
{
    char buf[19];
    int i;
    buf[0] = '0';
    buf[1] = 'x';
    for (i = 0; i < digits; ++i) {
        buf[2 + i] = "0123456789abcdef"[(v >> (4 * (digits - 1 - i))) & 0xfu];
    }
    buf[2 + digits] = '\0';
    golden_puts(buf);
}

/* "MISMATCH id (prec) api what: got X, want Y" for the first difference. */
static void golden_mismatch(const golden_case *c, const char *prec,
                            const char *api, const char *what, int index)
{
    golden_puts("MISMATCH ");
    golden_puts(c->id);
    golden_puts(" (");
    golden_puts(prec);
    golden_puts(") ");
    golden_puts(api);
    golden_puts(" ");
    golden_puts(what);
    if (index >= 0) {
        golden_puts("[");
        golden_put_int(index);
        golden_puts("]");
    }
    golden_puts(": got ");
}

/* The status of a call and its outputs (got; want has the case's values,
 * n_out of its estimator; NULL: status only).  Reports the first
 * difference; 1 if everything matched. */
static int golden_compare(const golden_case *c, const char *prec,
                          const char *api, int status, const uint64_t *got,
                          const uint64_t *want)
{
    const golden_estimator *e = &golden_estimators[c->estimator];
    const int digits = prec[1] == '3' ? 8 : 16;
    unsigned f, j, k = 0;
    if (status != c->status) {
        golden_mismatch(c, prec, api, "status", -1);
        golden_put_int(status);
        golden_puts(" (");
        golden_puts(aoa_status_name(status));
        golden_puts("), want ");
        golden_put_int(c->status);
        golden_puts(" (");
        golden_puts(aoa_status_name(c->status));
        golden_puts(")\n");
        return 0;
    }
    for (f = 0; want != NULL && f < e->n_fields; ++f) {
        for (j = 0; j < e->width[f]; ++j, ++k) {
            if (got[k] != want[k]) {
                golden_mismatch(c, prec, api, e->field[f], (int)j);
                golden_put_hex(got[k], digits);
                golden_puts(", want ");
                golden_put_hex(want[k], digits);
                golden_puts("\n");
                return 0;
            }
        }
    }
    return 1;
}

static void golden_count(int ok)
{
    if (ok) {
        ++golden_n_passed;
    } else {
        ++golden_n_failed;
    }
}

#define T float
#define SFX(name) name##_f32
#define UBITS uint32_t
#define PREC "f32"
#include "golden_run.template.c"

#define T double
#define SFX(name) name##_f64
#define UBITS uint64_t
#define PREC "f64"
#include "golden_run.template.c"

#include "golden_track_run.c" /* the tracker's sequences */

/* "golden: 123 f32 + 123 f64 cases (76 msd_ls, ...) from 6 file(s); ..." */
static void golden_banner(void)
{
    unsigned e;
    golden_puts("golden: ");
    golden_put_uint(GOLDEN_N_F32);
    golden_puts(" f32 + ");
    golden_put_uint(GOLDEN_N_F64);
    golden_puts(" f64 cases (");
    for (e = 0; e < GOLDEN_N_ESTIMATORS; ++e) {
        golden_puts(e ? ", " : "");
        golden_put_uint(golden_estimators[e].n_cases);
        golden_puts(" ");
        golden_puts(golden_estimators[e].name);
    }
    golden_puts(") from ");
    golden_put_uint(GOLDEN_FILES);
    golden_puts(" file(s); skipped ");
    golden_put_uint(GOLDEN_SKIPPED_M);
    golden_puts(" with m > ");
    golden_put_uint(GOLDEN_MAX_M);
    golden_puts(", ");
    golden_put_uint(GOLDEN_SKIPPED_ESTIMATOR);
    golden_puts(" of unknown estimators\n");
}

static int golden_run_all(void)
{
    golden_banner();
    run_all_f32(golden_cases_f32, GOLDEN_N_F32);
    run_all_f64(golden_cases_f64, GOLDEN_N_F64);
    golden_track_run_all();
    golden_puts("golden: ");
    golden_put_uint(golden_n_passed);
    golden_puts(" passed, ");
    golden_put_uint(golden_n_failed);
    golden_puts(" failed\n");
    if (golden_n_failed != 0u) {
        return 1;
    }
    if (golden_n_passed == 0u) {
        golden_puts("golden: no case embedded (no tests/golden files?)\n");
        return 2;
    }
    return 0;
}
