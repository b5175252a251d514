/*
 * The tracker's golden sequences (tests/golden/track_*.seq, embedded in
 * golden_data.h by gen_c_header.py through golden_track.py), run by the
 * one C runner: golden_run.c includes this file and golden_run_all()
 * calls golden_track_run_all().  Each sequence is started as pyaoa.track
 * starts it (aoa_track_init_*, or aoa_reset_* + aoa_add_* / aoa_add_dir_*
 * of the first `start` bearings + aoa_track_start_wls_*), then every
 * later bearing goes through aoa_track_update_* / _dir_; the status, NIS,
 * time, state and covariance after each bearing must have the bits that
 * pyaoa.reference.track wrote.  One case = one sequence.
 */

static void golden_track_mismatch(const golden_track_case *c,
                                  const char *prec, unsigned row,
                                  const char *what, int index)
{
    golden_puts("MISMATCH ");
    golden_puts(c->id);
    golden_puts(" (");
    golden_puts(prec);
    golden_puts(") bearing ");
    golden_put_uint(row);
    golden_puts(" ");
    golden_puts(what);
    if (index >= 0) {
        golden_puts("[");
        golden_put_int(index);
        golden_puts("]");
    }
    golden_puts(": got ");
}

static int golden_track_status_ok(const golden_track_case *c,
                                  const char *prec, unsigned row, int got,
                                  int want)
{
    if (got == want) {
        return 1;
    }
    golden_track_mismatch(c, prec, row, "status", -1);
    golden_put_int(got);
    golden_puts(" (");
    golden_puts(aoa_status_name(got));
    golden_puts("), want ");
    golden_put_int(want);
    golden_puts(" (");
    golden_puts(aoa_status_name(want));
    golden_puts(")\n");
    return 0;
}

#define T float
#define SFX(name) name##_f32
#define UBITS uint32_t
#define PREC "f32"
#define TRACK aoa_track_f32
#define CFG aoa_track_config_f32
#include "golden_track_run.template.c"

#define T double
#define SFX(name) name##_f64
#define UBITS uint64_t
#define PREC "f64"
#define TRACK aoa_track_f64
#define CFG aoa_track_config_f64
#include "golden_track_run.template.c"

static void golden_track_run_all(void)
{
    unsigned i;
    golden_puts("golden: ");
    golden_put_uint(GOLDEN_TRACK_N_F32);
    golden_puts(" f32 + ");
    golden_put_uint(GOLDEN_TRACK_N_F64);
    golden_puts(" f64 tracker sequences\n");
    for (i = 0; i < GOLDEN_TRACK_N_F32; ++i) {
        golden_count(golden_track_case_f32(&golden_track_cases_f32[i]));
    }
    for (i = 0; i < GOLDEN_TRACK_N_F64; ++i) {
        golden_count(golden_track_case_f64(&golden_track_cases_f64[i]));
    }
}
