/*
 * libFuzzer harness of the tracker (aoa_track_*), one source for both
 * precisions (fuzz_track_f32.c / fuzz_track_f64.c define FUZZ_PRECISION).
 *
 * The input decodes to a configuration (typical, special or raw values),
 * a start (aoa_track_init_* from a fix and a covariance, or aoa_reset_* +
 * aoa_add_* of up to 8 bearings + aoa_track_start_wls_*), then up to 96
 * calls of aoa_track_update_*, aoa_track_update_dir_* and
 * aoa_track_predict_* with times, UAV positions, bearings (toward a moving
 * emitter plus noise, or special or raw), sigmas and position sigmas from
 * the input (then from a PRNG seeded with its hash).  Checked after every
 * call (abort with a message on violation):
 *   - the status is one the call documents;
 *   - any status but AOA_OK leaves the track's bytes exactly as they were,
 *     and the guard bytes around it are intact;
 *   - nis: finite and above the gate for AOA_ERR_GATED, finite and >= 0
 *     for AOA_OK, NaN otherwise;
 *   - AOA_OK: the track's time is the call's, every state and covariance
 *     entry finite, the covariance passes a double-precision Cholesky;
 *   - the documented check order where the inputs decide it: a NULL
 *     pointer is AOA_ERR_NULL, a NaN time with valid other inputs
 *     AOA_ERR_NONFINITE, a valid bearing older than the track
 *     AOA_ERR_TIME.
 */
#include <math.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "aoa3d.h"
#include "../c/spd6.h"

#if FUZZ_PRECISION == 32
typedef float T;
typedef uint32_t UB;
#define SFX(name) name##_f32
#define TRACK aoa_track_f32
#define CFG aoa_track_config_f32
#define STATE aoa_state_f32
#else
typedef double T;
typedef uint64_t UB;
#define SFX(name) name##_f64
#define TRACK aoa_track_f64
#define CFG aoa_track_config_f64
#define STATE aoa_state_f64
#endif

static const uint8_t *in_p;
static size_t in_n;
static uint64_t rng;

static unsigned byte(void)
{
    if (in_n > 0) {
        --in_n;
        return *in_p++;
    }
    rng ^= rng >> 12;
    rng ^= rng << 25;
    rng ^= rng >> 27;
    return (unsigned)((rng * 2685821657736338717ull) >> 56);
}

static double unit(void) /* [0, 1) */
{
    unsigned v = byte() | (byte() << 8) | (byte() << 16);
    return (double)v / 16777216.0;
}

static T raw(void)
{
    UB b = 0;
    T x;
    size_t k;
    for (k = 0; k < sizeof b; ++k) b |= (UB)byte() << (8 * k);
    memcpy(&x, &b, sizeof x);
    return x;
}

/* typical (most of the time), a special value, or raw bits */
static T value(double typical)
{
    static const double special[] = {0.0, -0.0, 1.0, -1.0, 1e-300, 1e300,
                                     1e-40, 1e38, 7.0, 6.2831853};
    const unsigned c = byte();
    if (c < 200) {
        return (T)typical;
    }
    if (c < 230) {
        return (T)special[c % 10];
    }
    if (c < 236) {
        return (T)NAN;
    }
    if (c < 242) {
        return (T)(c & 1 ? INFINITY : -INFINITY);
    }
    return raw();
}

static void fail(const char *what, int st)
{
    fprintf(stderr, "PROMISE VIOLATED (track): %s (status %d %s)\n", what, st,
            aoa_status_name(st));
    abort();
}

static int cov_spd(const T c[21])
{
    double d[21];
    int i;
    for (i = 0; i < 21; ++i) d[i] = (double)c[i];
    return spd6_packed(d);
}

/* the track inside guard bytes */
typedef struct {
    unsigned char lo[32];
    TRACK tr;
    unsigned char hi[32];
} guarded;

static void check_guards(const guarded *g)
{
    size_t k;
    for (k = 0; k < sizeof g->lo; ++k) {
        if (g->lo[k] != 0xA5 || g->hi[k] != 0x5A) {
            fail("guard bytes around the track overwritten", 0);
        }
    }
}

static void check_ok_track(const TRACK *tr, T t, int st)
{
    int k;
    if (memcmp(&tr->t, &t, sizeof t) != 0 && !(tr->t == t)) {
        fail("AOA_OK: the track's time is not the call's", st);
    }
    for (k = 0; k < 6; ++k) {
        if (!isfinite(tr->x[k])) {
            fail("AOA_OK: non-finite state", st);
        }
    }
    for (k = 0; k < 21; ++k) {
        if (!isfinite(tr->cov[k])) {
            fail("AOA_OK: non-finite covariance", st);
        }
    }
    if (!cov_spd(tr->cov)) {
        for (k = 0; k < 21; ++k) fprintf(stderr, "%.9g ", (double)tr->cov[k]);
        fprintf(stderr, "\n");
        fail("AOA_OK: covariance not positive definite (double Cholesky)", st);
    }
}

static STATE boot;

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    guarded g;
    TRACK before;
    CFG cfg;
    T sig[2], t, nis;
    double emitter[3], vel[3], scale;
    uint64_t h = 1469598103934665603ull;
    size_t k;
    unsigned n_ops, op;
    int st, started = 0;
    for (k = 0; k < size; ++k) h = (h ^ data[k]) * 1099511628211ull;
    rng = h | 1u;
    in_p = data;
    in_n = size;
    memset(g.lo, 0xA5, sizeof g.lo);
    memset(g.hi, 0x5A, sizeof g.hi);
    memset(&g.tr, byte(), sizeof g.tr); /* garbage: never initialised */

    scale = pow(10.0, (double)(byte() % 7) - 1.0); /* 0.1 .. 1e5 */
    for (k = 0; k < 3; ++k) {
        emitter[k] = (unit() - 0.5) * scale;
        vel[k] = (unit() - 0.5) * 30.0;
    }
    cfg.q = value(unit() * 5.0);
    cfg.vel_sigma = value(1.0 + unit() * 30.0);
    cfg.pfa = value(byte() < 40 ? 0.0 : pow(10.0, -1.0 - 8.0 * unit()));
    cfg.max_dt = value(0.5 + unit() * 5.0);
    sig[0] = value(pow(10.0, -4.0 + 3.5 * unit()));
    sig[1] = value(pow(10.0, -4.0 + 3.5 * unit()));
    t = (T)(unit() * 100.0);

    /* the start */
    memcpy(&before, &g.tr, sizeof before);
    if (byte() & 1) {
        T pos[3], cov[6];
        const double s = pow(10.0, -3.0 + 6.0 * unit());
        for (k = 0; k < 3; ++k) pos[k] = value(emitter[k] + s * (unit() - 0.5));
        cov[0] = value(s * s);
        cov[3] = value(s * s * (0.5 + unit()));
        cov[5] = value(s * s * (0.5 + unit()));
        cov[1] = value(s * s * (unit() - 0.5) * 0.5);
        cov[2] = value(0.0);
        cov[4] = value(s * s * (unit() - 0.5) * 0.5);
        st = SFX(aoa_track_init)(byte() < 4 ? NULL : &g.tr, &cfg, t, pos, cov);
    } else {
        const unsigned m = byte() % 9u;
        unsigned i;
        if (SFX(aoa_reset)(&boot) != AOA_OK) {
            fail("reset", 0);
        }
        for (i = 0; i < m; ++i) {
            T pos[3];
            double d[3];
            const double a = 6.283185307179586 * unit();
            for (k = 0; k < 3; ++k) {
                pos[k] = (T)(emitter[k] + (k == 2 ? 0.3 : cos(a + 1.57 * (double)k)) * scale * (0.5 + unit()));
                d[k] = emitter[k] - (double)pos[k];
            }
            (void)SFX(aoa_add)(&boot, pos, value(atan2(d[1], d[0])),
                               value(atan2(d[2], hypot(d[0], d[1]))));
        }
        st = SFX(aoa_track_start_wls)(&g.tr, &cfg, t, &boot, byte() % 4u,
                                      byte() < 4 ? NULL : sig);
    }
    check_guards(&g);
    switch (st) {
    case AOA_OK:
        started = 1;
        check_ok_track(&g.tr, t, st);
        break;
    case AOA_ERR_NULL: case AOA_ERR_NONFINITE: case AOA_ERR_SIGMA:
    case AOA_ERR_CONFIG: case AOA_ERR_PFA: case AOA_ERR_DEGENERATE:
    case AOA_ERR_ILL_CONDITIONED: case AOA_ERR_TOO_FEW: case AOA_ERR_RANGE:
    case AOA_ERR_OVERFLOW: case AOA_ERR_ITERATIONS: case AOA_ERR_STATE:
        if (memcmp(&before, &g.tr, sizeof before) != 0) {
            fail("a failed start wrote the track", st);
        }
        break;
    default:
        fail("undocumented status of the start", st);
    }

    n_ops = 1u + byte() % 96u;
    for (op = 0; op < n_ops; ++op) {
        const unsigned kind = byte() % 8u;
        const unsigned tb = byte();
        T tn, pos[3], dir[3], az, el, ps;
        double d[3], tt;
        const T t_old = g.tr.t;
        int valid = 1;
        tt = (double)t_old + (tb < 200 ? 0.01 * (double)(tb % 50u) : tb < 215 ? -0.1 : 10.0);
        tn = tb < 245 ? (T)tt : value((double)tt);
        for (k = 0; k < 3; ++k) {
            pos[k] = (T)(emitter[k] + vel[k] * tt +
                         (k == 2 ? 0.2 : cos(0.3 * tt + 1.57 * (double)k)) * scale * (0.5 + unit()));
            d[k] = emitter[k] + vel[k] * tt - (double)pos[k];
        }
        az = (T)(atan2(d[1], d[0]) + (byte() < 8 ? 0.5 : 0.0));
        el = (T)atan2(d[2], hypot(d[0], d[1]));
        if (byte() >= 220) {
            valid = 0;
            az = value((double)az);
            el = value((double)el);
            pos[byte() % 3u] = value((double)pos[0]);
        }
        for (k = 0; k < 3; ++k) dir[k] = (T)(d[k] * (0.001 + unit()));
        ps = byte() < 200 ? (T)0 : value(unit() * 3.0);
        memcpy(&before, &g.tr, sizeof before);
        nis = (T)-1;
        if (kind == 7) {
            st = SFX(aoa_track_predict)(&g.tr, tn);
            nis = (T)NAN;
        } else if (kind >= 4) {
            st = SFX(aoa_track_update_dir)(byte() < 2 ? NULL : &g.tr, tn, pos,
                                           dir, sig, ps, &nis);
        } else {
            st = SFX(aoa_track_update)(&g.tr, tn, pos, az, el,
                                       byte() < 2 ? NULL : sig, ps, &nis);
        }
        check_guards(&g);
        switch (st) {
        case AOA_OK:
            check_ok_track(&g.tr, tn, st);
            if (!started) {
                fail("AOA_OK on a track never started", st);
            }
            if (kind != 7 && !(isfinite(nis) && nis >= 0)) {
                fail("AOA_OK: nis not finite and >= 0", st);
            }
            break;
        case AOA_ERR_GATED:
            if (kind == 7 || !(isfinite(nis) && nis > g.tr.gate)) {
                fail("AOA_ERR_GATED: nis not above the gate", st);
            }
            if (memcmp(&before, &g.tr, sizeof before) != 0) {
                fail("a rejected call wrote the track", st);
            }
            break;
        case AOA_ERR_NULL: case AOA_ERR_STATE: case AOA_ERR_NONFINITE:
        case AOA_ERR_RANGE: case AOA_ERR_DIRECTION: case AOA_ERR_SIGMA:
        case AOA_ERR_TIME: case AOA_ERR_GAP: case AOA_ERR_OVERFLOW:
        case AOA_ERR_DEGENERATE: case AOA_ERR_ILL_CONDITIONED:
            if (memcmp(&before, &g.tr, sizeof before) != 0) {
                fail("a rejected call wrote the track", st);
            }
            if (!isnan(nis)) {
                fail("an error left nis not NaN", st);
            }
            if (!started && st != AOA_ERR_STATE && st != AOA_ERR_NULL) {
                fail("a track never started: not AOA_ERR_STATE", st);
            }
            break;
        default:
            fail("undocumented status of an update", st);
        }
        if (started && valid && kind != 7 && st != AOA_ERR_NULL) {
            /* the check order, where the inputs decide it */
            if (tb >= 245 && isnan(tn) && st != AOA_ERR_NONFINITE &&
                sig[0] > 0 && sig[1] > 0) {
                fail("a NaN time with valid bearing: not AOA_ERR_NONFINITE", st);
            }
            if (tb >= 200 && tb < 215 && isfinite(tn) && tn < t_old &&
                (st == AOA_OK || st == AOA_ERR_GATED || st == AOA_ERR_GAP)) {
                fail("a bearing older than the track was not AOA_ERR_TIME", st);
            }
        }
    }
    return 0;
}
