/*
 * Instruction-count bench for QEMU (mps2-an386) with the TCG plugin
 * qemu_plugin/insn_count.c.
 *
 * Every measured call sits between bench_begin() and bench_end(), two
 * never-inlined marker functions.  The plugin counts the instructions the
 * CPU executes from the entry of bench_begin to the entry of bench_end
 * (a "window") and, inside a window, how many fall into each core
 * function's address range.  This program prints one "window <label>"
 * line per window, in the same order, so report.py can pair them; the
 * "empty" window (nothing between the markers) is the fixed overhead that
 * report.py subtracts.
 *
 * It also paints the stack before each window and reports the deepest
 * word the call touched ("stack" = measured depth in bytes below the
 * caller's SP), a cross-check of the static -fstack-usage analysis.
 *
 * Scenes are built on the target: the emitter at E, UAV i at range r_i in
 * direction (az_i, el_i) from it, the reported bearing (az_i, el_i) plus
 * ~0.005 rad of pseudo-random noise.
 *
 * MSD-WLS windows ("wls_oneshot", "solve_msd_wls"; k= is the pass count P)
 * use sigma = NULL (unknown, estimated): the default use.
 *
 * Self-test windows ("selftest", "selftest_f64"; m=0 k=0): one whole
 * aoa_selftest_f32 / aoa_selftest_f64 call (its six known-answer cases),
 * the boot-time cost.
 *
 * FDE windows ("fde_oneshot", "solve_fde"; k= is the number of exclusions
 * made) run P = 1, pfa = 1e-3, max_exclusions = 2, per-UAV sigmas of
 * 0.003 rad, on the scene with its first k bearings 0.3 rad off in both
 * angles; a window whose FDE does not exclude exactly those k UAVs fails
 * the bench.
 *
 * Tracker windows ("trk_*", m= the bootstrap's bearings for trk_start,
 * else 0; k= the bearing's index): a track started by
 * aoa_track_start_wls_f32 from the first 4 bearings of the M = 8 scene
 * (P = 1, sigma 0.005 rad; "trk_start"), then 9 bearings at 0.1 s steps,
 * the scene's 8 and one from straight above the emitter (the azimuth
 * weight's cap): "trk_update" (predict + update from angles, the live
 * track), "trk_update_dir" (the same bearings as direction vectors, a
 * second track), "trk_gated" (the bearing 0.3 rad off in azimuth and,
 * on a copy, 0.3 rad off in elevation: AOA_ERR_GATED expected) and "trk_predict" (predict alone, on a
 * copy).  The worst case over the bearings is the figure reported.
 * "_f64" windows: the same in double (soft-float).
 */
#include "aoa3d.h"
#include "platform.h"

/* Markers.  noipa: no inlining, cloning or identical-code folding, so each
 * has its own entry address, and calls are not moved across them. */
__attribute__((noipa)) void bench_begin(void);
__attribute__((noipa)) void bench_end(void);
void bench_begin(void) { __asm__ volatile("nop" ::: "memory"); }
void bench_end(void) { __asm__ volatile("nop\n\tnop" ::: "memory"); }

static const unsigned m_list[] = {4u, 8u, 20u, 32u};
static const unsigned k_list[] = {1u, 3u, 5u};
static const unsigned p_list[] = {0u, 1u, 2u}; /* MSD-WLS passes */

static float pos[AOA_MAX_UAVS][3], az[AOA_MAX_UAVS], el[AOA_MAX_UAVS];
/* The same bearings as direction vectors (length 3: not unit on purpose). */
static float dir[AOA_MAX_UAVS][3];
static aoa_state_f32 state, work;
/* The same scene in double, for the soft-float comparison (M = 20). */
static double pos64[AOA_MAX_UAVS][3], az64[AOA_MAX_UAVS], el64[AOA_MAX_UAVS];
static double dir64[AOA_MAX_UAVS][3];
static aoa_state_f64 work64;
/* FDE: the scene with faulty bearings, its state, the per-UAV sigmas. */
static float az_f[AOA_MAX_UAVS], el_f[AOA_MAX_UAVS], fsig[AOA_MAX_UAVS][2];
static aoa_state_f32 state_f;
static const unsigned x_list[] = {0u, 1u, 2u}; /* exclusions */
static uint32_t lcg = 12345u;
static int n_bad;

static float frand(void) /* [0, 1) */
{
    lcg = lcg * 1664525u + 1013904223u;
    return (float)(lcg >> 8) * (1.0f / 16777216.0f);
}

static void make_scene(unsigned m)
{
    static const float e[3] = {250.0f, -120.0f, 15.0f};
    unsigned i;
    for (i = 0; i < m; ++i) {
        const float a = -3.14159265f + 6.28318531f * ((float)i + frand()) / (float)m;
        const float b = 0.05f + 0.4f * frand();
        const float r = 300.0f + 700.0f * frand();
        float sa, ca, sb, cb;
        aoa_sincos_f32(a, &sa, &ca);
        aoa_sincos_f32(b, &sb, &cb);
        pos[i][0] = e[0] + r * cb * ca;
        pos[i][1] = e[1] + r * cb * sa;
        pos[i][2] = e[2] + r * sb;
        az[i] = a + 0.01f * (frand() - 0.5f);
        el[i] = b + 0.01f * (frand() - 0.5f);
        aoa_sincos_f32(az[i], &sa, &ca);
        aoa_sincos_f32(el[i], &sb, &cb);
        dir[i][0] = 3.0f * cb * ca;
        dir[i][1] = 3.0f * cb * sa;
        dir[i][2] = 3.0f * sb;
    }
}

/* The current scene with its first nf bearings 0.3 rad off (both
 * angles; the scene's own noise is uniform +-0.005 rad, 0.0029 rms), and
 * state_f filled with it. */
static int fde_scene(unsigned m, unsigned nf)
{
    unsigned i;
    int st = aoa_reset_f32(&state_f);
    for (i = 0; i < m; ++i) {
        az_f[i] = az[i] + (i < nf ? 0.3f : 0.0f);
        el_f[i] = el[i] + (i < nf ? 0.3f : 0.0f);
        fsig[i][0] = 0.003f;
        fsig[i][1] = 0.003f;
        st |= aoa_add_f32(&state_f, pos[i], az_f[i], el_f[i]);
    }
    return st;
}

/* --- stack painting --------------------------------------------------- */
extern uint32_t __stack_limit[];
#define PAINT 0xA5A5A5A5u
static uintptr_t sp_at_call;

static inline uintptr_t current_sp(void)
{
    uintptr_t sp;
    __asm__ volatile("mov %0, sp" : "=r"(sp));
    return sp;
}

/* Inlined into run_window's caller level: writes through a volatile
 * pointer (no memset call whose own frame would sit in the painted area). */
static inline void paint_stack(void)
{
    volatile uint32_t *p = __stack_limit;
    sp_at_call = current_sp();
    while ((uintptr_t)p < sp_at_call) {
        *p++ = PAINT;
    }
}

static inline uint32_t stack_used(void)
{
    const uint32_t *p = __stack_limit;
    while (*p == PAINT) {
        ++p;
    }
    return (uint32_t)(sp_at_call - (uintptr_t)p);
}

static void label(const char *what, unsigned m, unsigned k, int st,
                  uint32_t stack)
{
    plat_puts("window ");
    plat_puts(what);
    plat_puts(" m=");
    print_uint(m);
    plat_puts(" k=");
    print_uint(k);
    plat_puts(" stack=");
    print_uint(stack);
    plat_putc('\n');
    if (st != AOA_OK) {
        plat_puts("  unexpected status ");
        plat_puts(aoa_status_name(st));
        plat_putc('\n');
        ++n_bad;
    }
}

/* The bearing callback, m times, after a reset (what a flight controller
 * does per localisation round). */
static int reset_and_add(unsigned m)
{
    unsigned i;
    int st = aoa_reset_f32(&state);
    for (i = 0; i < m; ++i) {
        st |= aoa_add_f32(&state, pos[i], az[i], el[i]);
    }
    return st;
}

/* The public aoa_sincos_f32 (with its checks) on 8 angles, one in each
 * octant of [-pi, pi]: the "sincos" window, labelled m = 8 calls.  (The
 * estimators inline the kernel without the checks; their sincos cost is
 * inside the plane build's count.) */
static float sincos_sink;
static int sincos_calls(void)
{
    static const float x[8] = {-3.0f, -2.0f, -1.2f, -0.3f,
                               0.3f, 1.2f, 2.0f, 3.0f};
    float s, c, acc = 0.0f;
    unsigned i;
    for (i = 0; i < 8u; ++i) {
        aoa_sincos_f32(x[i], &s, &c);
        acc = acc + (s + c);
    }
    sincos_sink = acc;
    return AOA_OK;
}

/* One measured call whose status must be `want` (AOA_OK, or
 * AOA_ERR_GATED for the gated bearings): the comparison runs after
 * bench_end(), and stack_used() before label(), whose own frame would
 * overwrite the paint. */
#define WINDOW_WANT(what, m, k, want, call)                                 \
    do {                                                                    \
        int st_;                                                            \
        uint32_t used_;                                                     \
        paint_stack();                                                      \
        bench_begin();                                                      \
        st_ = (call);                                                       \
        bench_end();                                                        \
        used_ = stack_used();                                               \
        label(what, m, k, st_ == (want) ? AOA_OK : st_, used_);             \
    } while (0)

/* One measured call. */
#define WINDOW(what, m, k, call) WINDOW_WANT(what, m, k, AOA_OK, call)

/* The solve on the filled state and the one-shot form, one window each,
 * for every count n (K, P) of a list. */
#define PER_COUNT(list, solve_label, solve_call, oneshot_label, oneshot_call) \
    for (ki = 0; ki < sizeof list / sizeof list[0]; ++ki) {                   \
        const unsigned n = list[ki];                                          \
        WINDOW(solve_label, m, n, solve_call);                                \
        WINDOW(oneshot_label, m, n, oneshot_call);                            \
    }

static void check_excluded(const aoa_fde_result_f32 *r, unsigned nf)
{
    unsigned i, wrong = r->n_excluded != nf;
    for (i = 0; i < nf; ++i) {
        wrong |= r->excluded[i] == 0u;
    }
    if (wrong) {
        plat_puts("  unexpected exclusions\n");
        ++n_bad;
    }
}

/* FDE with 0, 1, 2 faulty UAVs: solve on the filled state, one-shot. */
static void fde_windows(unsigned m)
{
    static aoa_fde_result_f32 fres; /* 300 bytes: not on the stack */
    unsigned ki;
    for (ki = 0; ki < sizeof x_list / sizeof x_list[0]; ++ki) {
        const unsigned n = x_list[ki];
        if (fde_scene(m, n) != AOA_OK) {
            ++n_bad;
        }
        WINDOW("solve_fde", m, n,
               aoa_solve_fde_f32(&state_f, 1u, (const float(*)[2])fsig,
                                 NULL, 2u, 1e-3f, &fres));
        check_excluded(&fres, n);
        WINDOW("fde_oneshot", m, n,
               aoa_fde_f32((const float(*)[3])pos, az_f, el_f, m, 1u,
                           (const float(*)[2])fsig, NULL, 2u, 1e-3f, &work,
                           &fres));
        check_excluded(&fres, n);
    }
}

/* FDE in double (soft-float) with one faulty UAV, at one size. */
static void fde_f64_window(unsigned m)
{
    static aoa_fde_result_f64 fres64;
    static double az_f64[AOA_MAX_UAVS], el_f64[AOA_MAX_UAVS], fsig64[AOA_MAX_UAVS][2];
    unsigned i;
    (void)fde_scene(m, 1u);
    for (i = 0; i < m; ++i) {
        az_f64[i] = (double)az_f[i];
        el_f64[i] = (double)el_f[i];
        fsig64[i][0] = 0.003;
        fsig64[i][1] = 0.003;
    }
    WINDOW("fde_oneshot_f64", m, 1u,
           aoa_fde_f64((const double(*)[3])pos64, az_f64, el_f64, m, 1u,
                       (const double(*)[2])fsig64, NULL, 2u, 1e-3, &work64,
                       &fres64));
    if (fres64.n_excluded != 1u || fres64.excluded[0] == 0u) {
        plat_puts("  unexpected exclusions\n");
        ++n_bad;
    }
}

/* --- tracker ----------------------------------------------------------- */
#define TRK_N 9u /* the scene's 8 bearings + one from straight above */
static aoa_track_f32 trk, trk_dir, trk_copy;
static aoa_track_f64 trk64, trk64_dir, trk64_copy;
static aoa_state_f32 trk_boot;
static aoa_state_f64 trk_boot64;
static float tpos[TRK_N][3], taz[TRK_N], tel[TRK_N], tdir[TRK_N][3];
static double tpos64[TRK_N][3], taz64[TRK_N], tel64[TRK_N], tdir64[TRK_N][3];

/* The bearings of the tracker windows: the current (M = 8) scene's, then
 * a UAV 500 m straight above the emitter (1 cm off the vertical). */
static void trk_bearings(void)
{
    unsigned i, k;
    float sa, ca, sb, cb;
    for (i = 0; i < 8u; ++i) {
        for (k = 0; k < 3u; ++k) {
            tpos[i][k] = pos[i][k];
            tdir[i][k] = dir[i][k];
        }
        taz[i] = az[i];
        tel[i] = el[i];
    }
    tpos[8][0] = 250.01f;
    tpos[8][1] = -120.0f;
    tpos[8][2] = 515.0f;
    taz[8] = 3.14159265f;
    tel[8] = 1.5707764f;
    aoa_sincos_f32(taz[8], &sa, &ca);
    aoa_sincos_f32(tel[8], &sb, &cb);
    tdir[8][0] = 2.0f * cb * ca;
    tdir[8][1] = 2.0f * cb * sa;
    tdir[8][2] = 2.0f * sb;
    for (i = 0; i < TRK_N; ++i) {
        for (k = 0; k < 3u; ++k) {
            tpos64[i][k] = (double)tpos[i][k];
            tdir64[i][k] = (double)tdir[i][k];
        }
        taz64[i] = (double)taz[i];
        tel64[i] = (double)tel[i];
    }
}

static void trk_windows(void)
{
    static const aoa_track_config_f32 cfg = {1.0f, 15.0f, 1e-3f, 5.0f};
    static const aoa_track_config_f64 cfg64 = {1.0, 15.0, 1e-3, 5.0};
    static const float sig[2] = {0.005f, 0.005f};
    static const double sig64[2] = {0.005, 0.005};
    float nis;
    double nis64;
    unsigned i;
    int st = aoa_reset_f32(&trk_boot);
    st |= aoa_reset_f64(&trk_boot64);
    trk_bearings();
    for (i = 0; i < 4u; ++i) {
        st |= aoa_add_f32(&trk_boot, tpos[i], taz[i], tel[i]);
        st |= aoa_add_f64(&trk_boot64, tpos64[i], taz64[i], tel64[i]);
    }
    if (st != AOA_OK) {
        ++n_bad;
    }
    WINDOW("trk_start", 4u, 1u,
           aoa_track_start_wls_f32(&trk, &cfg, 0.0f, &trk_boot, 1u, sig));
    trk_dir = trk;
    WINDOW("trk_start_f64", 4u, 1u,
           aoa_track_start_wls_f64(&trk64, &cfg64, 0.0, &trk_boot64, 1u, sig64));
    trk64_dir = trk64;
    for (i = 0; i < TRK_N; ++i) {
        const float t = 0.1f * (float)(i + 1u);
        const double t64 = 0.1 * (double)(i + 1u);
        trk_copy = trk;
        WINDOW("trk_predict", 0u, i, aoa_track_predict_f32(&trk_copy, t));
        trk_copy = trk;
        WINDOW_WANT("trk_gated", 0u, i, AOA_ERR_GATED,
                    aoa_track_update_f32(&trk_copy, t, tpos[i], taz[i] + 0.3f,
                                         tel[i] - 0.3f, sig, 0.0f, &nis));
        WINDOW("trk_update", 0u, i,
               aoa_track_update_f32(&trk, t, tpos[i], taz[i], tel[i], sig,
                                    0.0f, &nis));
        WINDOW("trk_update_dir", 0u, i,
               aoa_track_update_dir_f32(&trk_dir, t, tpos[i], tdir[i], sig,
                                        0.0f, &nis));
        trk64_copy = trk64;
        WINDOW("trk_predict_f64", 0u, i, aoa_track_predict_f64(&trk64_copy, t64));
        trk64_copy = trk64;
        WINDOW_WANT("trk_gated_f64", 0u, i, AOA_ERR_GATED,
                    aoa_track_update_f64(&trk64_copy, t64, tpos64[i],
                                         taz64[i] + 0.3, tel64[i] - 0.3, sig64, 0.0,
                                         &nis64));
        WINDOW("trk_update_f64", 0u, i,
               aoa_track_update_f64(&trk64, t64, tpos64[i], taz64[i], tel64[i],
                                    sig64, 0.0, &nis64));
        WINDOW("trk_update_dir_f64", 0u, i,
               aoa_track_update_dir_f64(&trk64_dir, t64, tpos64[i], tdir64[i],
                                        sig64, 0.0, &nis64));
    }
}

int main(void)
{
    float out[3];
    double out64[3];
    aoa_cis_result_f32 res;
    aoa_cis_result_f64 res64;
    aoa_msd_wls_result_f32 wres;
    aoa_msd_wls_result_f64 wres64;
    unsigned mi, ki, i, k;

    WINDOW("empty", 0u, 0u, AOA_OK);
    WINDOW("sincos", 8u, 0u, sincos_calls());
    WINDOW("selftest", 0u, 0u, aoa_selftest_f32(&work, NULL));
    WINDOW("selftest_f64", 0u, 0u, aoa_selftest_f64(&work64, NULL));

    for (mi = 0; mi < sizeof m_list / sizeof m_list[0]; ++mi) {
        const unsigned m = m_list[mi];
        make_scene(m);
        WINDOW("msd_oneshot", m, 0u,
               aoa_msd_ls_f32((const float(*)[3])pos, az, el, m, out));
        WINDOW("msd_dir_oneshot", m, 0u,
               aoa_msd_ls_dir_f32((const float(*)[3])pos,
                                  (const float(*)[3])dir, m, out));
        WINDOW("reset_add", m, 0u, reset_and_add(m));
        WINDOW("solve_msd_ls", m, 0u, aoa_solve_msd_ls_f32(&state, out));
        PER_COUNT(k_list, "solve_cis",
                  aoa_solve_cis_f32(&state, n, NULL, &res), "cis_oneshot",
                  aoa_cis_f32((const float(*)[3])pos, az, el, m, n, NULL,
                              &work, &res));
        PER_COUNT(p_list, "solve_msd_wls",
                  aoa_solve_msd_wls_f32(&state, n, NULL, &wres), "wls_oneshot",
                  aoa_msd_wls_f32((const float(*)[3])pos, az, el, m, n, NULL,
                                  &work, &wres));
        if (m >= 8u) { /* M = 4 leaves too few UAVs to tell 2 faults */
            fde_windows(m);
        }
        if (m == 20u) { /* float64 (soft-float) at one size, for scale */
            for (i = 0; i < m; ++i) {
                for (k = 0; k < 3u; ++k) {
                    pos64[i][k] = (double)pos[i][k];
                    dir64[i][k] = (double)dir[i][k];
                }
                az64[i] = (double)az[i];
                el64[i] = (double)el[i];
            }
            WINDOW("msd_oneshot_f64", m, 0u,
                   aoa_msd_ls_f64((const double(*)[3])pos64, az64, el64, m,
                                  out64));
            WINDOW("msd_dir_oneshot_f64", m, 0u,
                   aoa_msd_ls_dir_f64((const double(*)[3])pos64,
                                      (const double(*)[3])dir64, m, out64));
            WINDOW("cis_oneshot_f64", m, 3u,
                   aoa_cis_f64((const double(*)[3])pos64, az64, el64, m, 3u,
                               NULL, &work64, &res64));
            WINDOW("wls_oneshot_f64", m, 1u,
                   aoa_msd_wls_f64((const double(*)[3])pos64, az64, el64, m,
                                   1u, NULL, &work64, &wres64));
            fde_f64_window(m);
        }
        if (m == 8u) {
            trk_windows();
        }
    }
    plat_puts(n_bad ? "bench: FAILED\n" : "bench: done\n");
    return n_bad ? 1 : 0;
}
