/*
 * Unit tests of the estimators, written once for both precisions.
 * test_core.c includes this file twice, with T, SFX(name), LIT(x), TOL and
 * the type names defined (as the core itself does).
 *
 * Every output buffer sits in a struct followed by guard words, checked
 * after each call: a write past an output fails the test.
 */

#define GUARD_WORD 0xA5A5A5A5u

typedef struct {
    T v[3];
    uint32_t guard[4];
} SFX(out3);

typedef struct {
    CIS_RESULT r;
    uint32_t guard[4];
} SFX(outcis);

/* The guard words after an output buffer: set before a call, and still
 * intact after it unless the call wrote past the output. */
static void SFX(arm_guard)(uint32_t guard[4])
{
    int k;
    for (k = 0; k < 4; ++k) guard[k] = GUARD_WORD;
}

static int SFX(guard_ok)(const uint32_t guard[4])
{
    int k;
    for (k = 0; k < 4; ++k) {
        if (guard[k] != GUARD_WORD) return 0;
    }
    return 1;
}

static void SFX(arm3)(SFX(out3) *o)
{
    int k;
    SFX(arm_guard)(o->guard);
    for (k = 0; k < 3; ++k) o->v[k] = LIT(12345.0);
}

static void SFX(armcis)(SFX(outcis) *o)
{
    SFX(arm_guard)(o->guard);
    memset(&o->r, 0, sizeof o->r);
}

typedef struct {
    WLS_RESULT r;
    uint32_t guard[4];
} SFX(outwls);

static void SFX(armwls)(SFX(outwls) *o)
{
    SFX(arm_guard)(o->guard);
    memset(&o->r, 0, sizeof o->r);
}

static int SFX(wls_all_nan)(const WLS_RESULT *r)
{
    int k;
    for (k = 0; k < 6; ++k) {
        if (r->covariance[k] == r->covariance[k]) return 0;
    }
    return r->position[0] != r->position[0] &&
           r->position[1] != r->position[1] &&
           r->position[2] != r->position[2] && r->sigma2 != r->sigma2;
}

static int SFX(all_nan3)(const T v[3])
{
    return v[0] != v[0] && v[1] != v[1] && v[2] != v[2];
}

static int SFX(cis_all_nan)(const CIS_RESULT *r)
{
    return SFX(all_nan3)(r->position) && r->radius != r->radius &&
           r->sigma2_paper != r->sigma2_paper && r->sigma2 != r->sigma2;
}

/* The call expr (its text: text) returns the error code and leaves the
 * output out, armed by arm before it, all NaN (all_nan true) with its
 * guard words intact.  Under the EXPECT_MSD, EXPECT_CIS, EXPECT_WLS of
 * the tests. */
#define EXPECT_FAIL(arm, out, all_nan, expr, text, code)                   \
    do {                                                                   \
        SFX(arm)(&out);                                                    \
        CHECK_MSG((expr) == (code), "%s", text);                           \
        CHECK((all_nan) && SFX(guard_ok)(out.guard));                      \
    } while (0)

/* A scene: m UAVs and noiseless bearings toward the source (computed in
 * long double, then rounded to T). */
typedef struct {
    size_t m;
    T pos[MAXM][3];
    T az[MAXM];
    T el[MAXM];
    double src[3];
    double scale; /* largest UAV-source distance: sets the tolerance */
} SFX(scene);

/* Bearing of the source from each UAV (reverse = 0), or of each UAV from
 * the source (reverse = 1): both conventions must give the same planes. */
static void SFX(bearings)(SFX(scene) *s, int reverse)
{
    size_t i;
    s->scale = 0.0;
    for (i = 0; i < s->m; ++i) {
        long double dx = (long double)s->src[0] - (long double)s->pos[i][0];
        long double dy = (long double)s->src[1] - (long double)s->pos[i][1];
        long double dz = (long double)s->src[2] - (long double)s->pos[i][2];
        long double h = sqrtl(dx * dx + dy * dy);
        long double d = sqrtl(dx * dx + dy * dy + dz * dz);
        if (reverse) {
            dx = -dx;
            dy = -dy;
            dz = -dz;
        }
        s->az[i] = (T)atan2l(dy, dx);
        s->el[i] = (T)atan2l(dz, h);
        if ((double)d > s->scale) s->scale = (double)d;
    }
}

/* UAVs uniform in a cube of side `side` centred on c; source at src. */
static void SFX(cube_scene)(SFX(scene) *s, size_t m, double side,
                            const double c[3], const double src[3])
{
    size_t i;
    int k;
    s->m = m;
    for (k = 0; k < 3; ++k) s->src[k] = src[k];
    for (i = 0; i < m; ++i) {
        for (k = 0; k < 3; ++k) {
            s->pos[i][k] = (T)(c[k] + side * (check_uniform() - 0.5));
        }
    }
    SFX(bearings)(s, 0);
}

static double SFX(err)(const T p[3], const double src[3])
{
    double e = 0.0;
    int k;
    for (k = 0; k < 3; ++k) {
        double d = (double)p[k] - src[k];
        e += d * d;
    }
    return sqrt(e);
}

/* Noiseless bearings recover the source: MSD-LS, CIS with K = 5, the
 * incremental API; to TOL times the scene scale (rounding of the inputs
 * and of the solve, amplified by the geometry's conditioning). */
static void SFX(test_recovery)(const char *name, SFX(scene) *s, double tol)
{
    static STATE st;
    SFX(out3) o;
    SFX(outcis) c;
    size_t i;
    aoa_status r;

    SFX(arm3)(&o);
    r = SFX(aoa_msd_ls)((const T(*)[3])s->pos, s->az, s->el, s->m, o.v);
    CHECK_MSG(r == AOA_OK, "%s: msd status %d", name, (int)r);
    CHECK_MSG(SFX(err)(o.v, s->src) <= tol * s->scale,
              "%s: msd error %g > %g", name, SFX(err)(o.v, s->src),
              tol * s->scale);
    CHECK(SFX(guard_ok)(o.guard));

    SFX(armcis)(&c);
    r = SFX(aoa_cis)((const T(*)[3])s->pos, s->az, s->el, s->m, 5u, NULL, &st,
                     &c.r);
    CHECK_MSG(r == AOA_OK, "%s: cis status %d", name, (int)r);
    CHECK_MSG(SFX(err)(c.r.position, s->src) <= tol * s->scale,
              "%s: cis error %g", name, SFX(err)(c.r.position, s->src));
    CHECK(SFX(guard_ok)(c.guard));
    CHECK(c.r.radius >= LIT(0.0) && c.r.sigma2 >= LIT(0.0));

    {
        SFX(outwls) w;
        unsigned passes;
        for (passes = 0; passes <= 2u; ++passes) {
            SFX(armwls)(&w);
            r = SFX(aoa_msd_wls)((const T(*)[3])s->pos, s->az, s->el, s->m,
                                 passes, NULL, &st, &w.r);
            CHECK_MSG(r == AOA_OK, "%s: wls status %d", name, (int)r);
            CHECK_MSG(SFX(err)(w.r.position, s->src) <= tol * s->scale,
                      "%s: wls P=%u error %g", name, passes,
                      SFX(err)(w.r.position, s->src));
            CHECK(SFX(guard_ok)(w.guard));
            /* a covariance: positive diagonal */
            CHECK(w.r.covariance[0] >= LIT(0.0) &&
                  w.r.covariance[3] >= LIT(0.0) &&
                  w.r.covariance[5] >= LIT(0.0));
            if (passes == 0u) { /* P = 0 is MSD-LS, bit for bit */
                CHECK(memcmp(w.r.position, o.v, sizeof o.v) == 0);
            }
        }
    }

    /* Incremental API: the same bits as the one-shot form. */
    {
        SFX(out3) o2;
        SFX(arm3)(&o2);
        CHECK(SFX(aoa_reset)(&st) == AOA_OK);
        for (i = 0; i < s->m; ++i) {
            CHECK(SFX(aoa_add)(&st, s->pos[i], s->az[i], s->el[i]) == AOA_OK);
        }
        CHECK(SFX(aoa_solve_msd_ls)(&st, o2.v) == AOA_OK);
        CHECK_MSG(memcmp(o.v, o2.v, sizeof o.v) == 0, "%s: incremental msd",
                  name);
        CHECK(SFX(guard_ok)(o2.guard));
    }
}

static void SFX(test_geometries)(void)
{
    static SFX(scene) s;
    const double zero[3] = {0.0, 0.0, 0.0};
    int trial;

    /* The paper's scene: M = 20 in a 50-cube around the source. */
    for (trial = 0; trial < 50; ++trial) {
        const double src[3] = {0.0, 0.0, 0.0};
        SFX(cube_scene)(&s, 20, 50.0, zero, src);
        SFX(test_recovery)("paper cube", &s, TOL);
    }
    /* Every M from the minimum to 32, source off-centre. */
    for (trial = 2; trial <= 32; ++trial) {
        const double src[3] = {7.0, -3.0, 11.0};
        SFX(cube_scene)(&s, (size_t)trial, 50.0, zero, src);
        SFX(test_recovery)("M sweep", &s, TOL);
    }
    /* Far-away source: 2 km from a 50-cube (ill-conditioned along the
     * bearing: tolerance grows with (range / baseline)). */
    for (trial = 0; trial < 20; ++trial) {
        const double src[3] = {2000.0, 300.0, 100.0};
        SFX(cube_scene)(&s, 8, 50.0, zero, src);
        SFX(test_recovery)("far source", &s, TOL * 2000.0);
    }
    /* Large absolute coordinates (UTM-like): the core centres on UAV 0. */
    for (trial = 0; trial < 20; ++trial) {
        const double c[3] = {4.0e5, 5.6e6, 300.0};
        const double src[3] = {4.0e5 + 10.0, 5.6e6 - 5.0, 290.0};
        SFX(cube_scene)(&s, 10, 100.0, c, src);
        /* the inputs themselves are rounded to T at 5.6e6 */
        SFX(test_recovery)("large offset", &s, TOL * 1.0e5);
    }
    /* Nearly degenerate: UAVs close to a line that misses the source by
     * 20 % of the line's length. */
    for (trial = 0; trial < 20; ++trial) {
        size_t i;
        s.m = 6;
        s.src[0] = 10.0;
        s.src[1] = 20.0;
        s.src[2] = 5.0;
        for (i = 0; i < s.m; ++i) {
            double t = (double)i * 20.0;
            s.pos[i][0] = (T)(t + 0.5 * (check_uniform() - 0.5));
            s.pos[i][1] = (T)(0.5 * (check_uniform() - 0.5));
            s.pos[i][2] = (T)(0.5 * (check_uniform() - 0.5));
        }
        SFX(bearings)(&s, 0);
        SFX(test_recovery)("near line", &s, TOL * 100.0);
    }
}

/* Bearings toward the source or away from it: the same planes, so the same
 * estimate up to the rounding of az + pi and -el. */
static void SFX(test_bearing_direction)(void)
{
    static SFX(scene) s;
    const double zero[3] = {0.0, 0.0, 0.0};
    const double src[3] = {3.0, -4.0, 2.0};
    T a[3], b[3];
    int k;
    SFX(cube_scene)(&s, 12, 50.0, zero, src);
    CHECK(SFX(aoa_msd_ls)((const T(*)[3])s.pos, s.az, s.el, s.m, a) ==
          AOA_OK);
    SFX(bearings)(&s, 1);
    CHECK(SFX(aoa_msd_ls)((const T(*)[3])s.pos, s.az, s.el, s.m, b) ==
          AOA_OK);
    for (k = 0; k < 3; ++k) {
        CHECK_MSG(fabs((double)a[k] - (double)b[k]) <= TOL * s.scale,
                  "direction: %g vs %g", (double)a[k], (double)b[k]);
    }
}

/* |a - b| <= TOL * scale for each of n components. */
static void SFX(check_close)(const char *what, const T *a, const T *b, int n,
                             double scale)
{
    int k;
    for (k = 0; k < n; ++k) {
        CHECK_MSG(fabs((double)a[k] - (double)b[k]) <= TOL * scale,
                  "%s: %g vs %g", what, (double)a[k], (double)b[k]);
    }
}

/* An elevation past the pole, (az, el) with |el| > pi/2, is the bearing
 * (az + pi, pi - el): noisy bearings folded either way give the same
 * estimate, to rounding, for every estimator. */
static void SFX(test_past_pole)(void)
{
    static SFX(scene) s, f;
    static STATE w;
    const double zero[3] = {0.0, 0.0, 0.0};
    const double src[3] = {1.0, 2.0, -3.0};
    const double pi = 3.14159265358979323846;
    SFX(outcis) ca, cb;
    SFX(outwls) wa, wb;
    T a[3], b[3];
    size_t i;
    SFX(cube_scene)(&s, 10, 50.0, zero, src);
    f = s;
    for (i = 0; i < s.m; ++i) { /* a UAV below the source, looking up */
        const double el = (double)s.el[i] + 0.01 * (double)(i % 3);
        const double past = el >= 0.0 ? pi - el : -pi - el; /* |.| > pi/2 */
        s.el[i] = (T)el;
        f.el[i] = (T)past;
        f.az[i] = (T)((double)s.az[i] + (s.az[i] < (T)0.0 ? pi : -pi));
    }
    CHECK(SFX(aoa_msd_ls)((const T(*)[3])s.pos, s.az, s.el, s.m, a) ==
          AOA_OK);
    CHECK(SFX(aoa_msd_ls)((const T(*)[3])f.pos, f.az, f.el, f.m, b) ==
          AOA_OK);
    SFX(check_close)("past pole, MSD-LS", a, b, 3, s.scale);
    CHECK(SFX(aoa_cis)((const T(*)[3])s.pos, s.az, s.el, s.m, 3u, NULL, &w,
                       &ca.r) == AOA_OK);
    CHECK(SFX(aoa_cis)((const T(*)[3])f.pos, f.az, f.el, f.m, 3u, NULL, &w,
                       &cb.r) == AOA_OK);
    SFX(check_close)("past pole, CIS", ca.r.position, cb.r.position, 3,
                     s.scale);
    CHECK(SFX(aoa_msd_wls)((const T(*)[3])s.pos, s.az, s.el, s.m, 1u, NULL,
                           &w, &wa.r) == AOA_OK);
    CHECK(SFX(aoa_msd_wls)((const T(*)[3])f.pos, f.az, f.el, f.m, 1u, NULL,
                           &w, &wb.r) == AOA_OK);
    SFX(check_close)("past pole, MSD-WLS", wa.r.position, wb.r.position, 3,
                     s.scale);
}

/* CIS with K = 0 is MSD-LS exactly; K = 0 with init returns init. */
static void SFX(test_cis_k0)(void)
{
    static SFX(scene) s;
    static STATE st;
    const double zero[3] = {0.0, 0.0, 0.0};
    const double src[3] = {1.0, 2.0, 3.0};
    SFX(out3) o;
    SFX(outcis) c;
    int trial;
    for (trial = 0; trial < 20; ++trial) {
        size_t i;
        SFX(cube_scene)(&s, 4u + (size_t)trial, 50.0, zero, src);
        for (i = 0; i < s.m; ++i) { /* noisy: the LS point is not exact */
            s.az[i] = s.az[i] + (T)(0.02 * (check_uniform() - 0.5));
            s.el[i] = s.el[i] + (T)(0.02 * (check_uniform() - 0.5));
        }
        SFX(arm3)(&o);
        SFX(armcis)(&c);
        CHECK(SFX(aoa_msd_ls)((const T(*)[3])s.pos, s.az, s.el, s.m, o.v) ==
              AOA_OK);
        CHECK(SFX(aoa_cis)((const T(*)[3])s.pos, s.az, s.el, s.m, 0u, NULL,
                           &st, &c.r) == AOA_OK);
        CHECK(memcmp(o.v, c.r.position, sizeof o.v) == 0);
        CHECK(SFX(guard_ok)(o.guard) && SFX(guard_ok)(c.guard));
    }
}

/* Every status code, and what the outputs hold after it. */
static void SFX(test_statuses)(void)
{
    static SFX(scene) s;
    static STATE st, before;
    const double zero[3] = {0.0, 0.0, 0.0};
    const double src[3] = {0.0, 0.0, 0.0};
    T p0[3] = {LIT(0.0), LIT(0.0), LIT(0.0)};
    SFX(out3) o;
    SFX(outcis) c;
    size_t i;

    SFX(cube_scene)(&s, 8, 50.0, zero, src);

#define EXPECT_MSD(expr, code)                                             \
    EXPECT_FAIL(arm3, o, SFX(all_nan3)(o.v), expr, #expr, code)
#define EXPECT_CIS(expr, code)                                             \
    EXPECT_FAIL(armcis, c, SFX(cis_all_nan)(&c.r), expr, #expr, code)
/* Both one-shots, MSD-LS and CIS (K = k, into the state st), on the
 * scene sc fail with code. */
#define EXPECT_ONESHOTS(sc, k, code)                                       \
    do {                                                                   \
        EXPECT_MSD(SFX(aoa_msd_ls)((const T(*)[3])sc.pos, sc.az, sc.el,    \
                                   sc.m, o.v),                             \
                   code);                                                  \
        EXPECT_CIS(SFX(aoa_cis)((const T(*)[3])sc.pos, sc.az, sc.el, sc.m, \
                                k, NULL, &st, &c.r),                       \
                   code);                                                  \
    } while (0)

    /* AOA_ERR_NULL: each pointer. */
    EXPECT_MSD(SFX(aoa_msd_ls)(NULL, s.az, s.el, s.m, o.v), AOA_ERR_NULL);
    EXPECT_MSD(SFX(aoa_msd_ls)((const T(*)[3])s.pos, NULL, s.el, s.m, o.v),
               AOA_ERR_NULL);
    EXPECT_MSD(SFX(aoa_msd_ls)((const T(*)[3])s.pos, s.az, NULL, s.m, o.v),
               AOA_ERR_NULL);
    CHECK(SFX(aoa_msd_ls)((const T(*)[3])s.pos, s.az, s.el, s.m, NULL) ==
          AOA_ERR_NULL);
    EXPECT_CIS(SFX(aoa_cis)((const T(*)[3])s.pos, s.az, s.el, s.m, 1u, NULL,
                            NULL, &c.r),
               AOA_ERR_NULL);
    CHECK(SFX(aoa_cis)((const T(*)[3])s.pos, s.az, s.el, s.m, 1u, NULL, &st,
                       NULL) == AOA_ERR_NULL);
    CHECK(SFX(aoa_reset)(NULL) == AOA_ERR_NULL);
    CHECK(SFX(aoa_add)(NULL, p0, LIT(0.0), LIT(0.0)) == AOA_ERR_NULL);
    CHECK(SFX(aoa_reset)(&st) == AOA_OK);
    CHECK(SFX(aoa_add)(&st, NULL, LIT(0.0), LIT(0.0)) == AOA_ERR_NULL);
    EXPECT_MSD(SFX(aoa_solve_msd_ls)(NULL, o.v), AOA_ERR_NULL);
    EXPECT_CIS(SFX(aoa_solve_cis)(NULL, 1u, NULL, &c.r), AOA_ERR_NULL);

    /* AOA_ERR_TOO_FEW: M = 0 and M = 1. */
    EXPECT_MSD(SFX(aoa_msd_ls)((const T(*)[3])s.pos, s.az, s.el, 0, o.v),
               AOA_ERR_TOO_FEW);
    EXPECT_MSD(SFX(aoa_msd_ls)((const T(*)[3])s.pos, s.az, s.el, 1, o.v),
               AOA_ERR_TOO_FEW);
    EXPECT_CIS(SFX(aoa_cis)((const T(*)[3])s.pos, s.az, s.el, 1, 1u, NULL, &st,
                            &c.r),
               AOA_ERR_TOO_FEW);
    CHECK(SFX(aoa_reset)(&st) == AOA_OK);
    EXPECT_MSD(SFX(aoa_solve_msd_ls)(&st, o.v), AOA_ERR_TOO_FEW);
    EXPECT_CIS(SFX(aoa_solve_cis)(&st, 1u, NULL, &c.r), AOA_ERR_TOO_FEW);

    /* AOA_ERR_TOO_MANY: one-shot beyond the capacity, and a full state. */
    EXPECT_MSD(SFX(aoa_msd_ls)((const T(*)[3])s.pos, s.az, s.el,
                               (size_t)AOA_MAX_UAVS + 1u, o.v),
               AOA_ERR_TOO_MANY);
    EXPECT_CIS(SFX(aoa_cis)((const T(*)[3])s.pos, s.az, s.el,
                            (size_t)AOA_MAX_UAVS + 1u, 1u, NULL, &st, &c.r),
               AOA_ERR_TOO_MANY);
    CHECK(SFX(aoa_reset)(&st) == AOA_OK);
    for (i = 0; i < (size_t)AOA_MAX_UAVS; ++i) {
        CHECK(SFX(aoa_add)(&st, s.pos[i % s.m], s.az[i % s.m],
                           s.el[i % s.m]) == AOA_OK);
    }
    memcpy(&before, &st, sizeof st);
    CHECK(SFX(aoa_add)(&st, s.pos[0], s.az[0], s.el[0]) == AOA_ERR_TOO_MANY);
    CHECK(memcmp(&before, &st, sizeof st) == 0);

    /* AOA_ERR_NONFINITE and AOA_ERR_RANGE: the state is unchanged. */
    CHECK(SFX(aoa_reset)(&st) == AOA_OK);
    CHECK(SFX(aoa_add)(&st, s.pos[0], s.az[0], s.el[0]) == AOA_OK);
    memcpy(&before, &st, sizeof st);
    {
        T bad[3];
        const T nan = (T)NAN, inf = (T)INFINITY;
        int k;
        for (k = 0; k < 3; ++k) {
            memcpy(bad, s.pos[1], sizeof bad);
            bad[k] = nan;
            CHECK(SFX(aoa_add)(&st, bad, s.az[1], s.el[1]) ==
                  AOA_ERR_NONFINITE);
            bad[k] = -inf;
            CHECK(SFX(aoa_add)(&st, bad, s.az[1], s.el[1]) ==
                  AOA_ERR_NONFINITE);
        }
        CHECK(SFX(aoa_add)(&st, s.pos[1], nan, s.el[1]) == AOA_ERR_NONFINITE);
        CHECK(SFX(aoa_add)(&st, s.pos[1], s.az[1], inf) == AOA_ERR_NONFINITE);
        CHECK(SFX(aoa_add)(&st, s.pos[1], LIT(6.3), s.el[1]) == AOA_ERR_RANGE);
        CHECK(SFX(aoa_add)(&st, s.pos[1], LIT(-6.3), s.el[1]) ==
              AOA_ERR_RANGE);
        CHECK(SFX(aoa_add)(&st, s.pos[1], s.az[1], LIT(6.3)) ==
              AOA_ERR_RANGE);
        CHECK(SFX(aoa_add)(&st, s.pos[1], s.az[1], LIT(-6.3)) ==
              AOA_ERR_RANGE);
        CHECK(memcmp(&before, &st, sizeof st) == 0);
        /* the limits themselves are accepted, past the pole too */
        CHECK(SFX(aoa_add)(&st, s.pos[1], AZ_LIMIT, AZ_LIMIT) == AOA_OK);
        CHECK(SFX(aoa_add)(&st, s.pos[2], -AZ_LIMIT, -AZ_LIMIT) == AOA_OK);
        CHECK(SFX(aoa_add)(&st, s.pos[3], LIT(1.0), HALF_PI + LIT(0.5)) ==
              AOA_OK);

        /* one-shot: a NaN in the third UAV */
        s.el[2] = nan;
        EXPECT_ONESHOTS(s, 2u, AOA_ERR_NONFINITE);
        SFX(bearings)(&s, 0);
        s.az[3] = LIT(7.0);
        EXPECT_MSD(SFX(aoa_msd_ls)((const T(*)[3])s.pos, s.az, s.el, s.m,
                                   o.v),
                   AOA_ERR_RANGE);
        SFX(bearings)(&s, 0);

        /* CIS: a non-finite initial value */
        {
            T init[3] = {LIT(0.0), nan, LIT(0.0)};
            EXPECT_CIS(SFX(aoa_cis)((const T(*)[3])s.pos, s.az, s.el, s.m, 2u,
                                    init, &st, &c.r),
                       AOA_ERR_NONFINITE);
        }
    }

    /* AOA_ERR_ITERATIONS */
    EXPECT_CIS(SFX(aoa_cis)((const T(*)[3])s.pos, s.az, s.el, s.m,
                            AOA_MAX_ITERATIONS + 1u, NULL, &st, &c.r),
               AOA_ERR_ITERATIONS);
    SFX(armcis)(&c);
    CHECK(SFX(aoa_cis)((const T(*)[3])s.pos, s.az, s.el, s.m,
                       AOA_MAX_ITERATIONS, NULL, &st, &c.r) == AOA_OK);

    /* AOA_ERR_ILL_CONDITIONED: all UAVs at one point, so one bearing (with
     * different bearings the planes meet at that point: a valid fix); UAVs on a line
     * through the source; two UAVs (the minimum) collinear with it. */
    {
        static SFX(scene) d;
        d.m = 5;
        d.src[0] = 10.0;
        d.src[1] = 10.0;
        d.src[2] = 10.0;
        for (i = 0; i < d.m; ++i) {
            d.pos[i][0] = LIT(1.0);
            d.pos[i][1] = LIT(2.0);
            d.pos[i][2] = LIT(3.0);
        }
        SFX(bearings)(&d, 0);
        EXPECT_ONESHOTS(d, 3u, AOA_ERR_ILL_CONDITIONED);
        for (i = 0; i < d.m; ++i) { /* on the line through the source */
            d.pos[i][0] = (T)(10.0 - 4.0 * (double)(i + 1u));
            d.pos[i][1] = (T)(10.0 - 4.0 * (double)(i + 1u));
            d.pos[i][2] = (T)(10.0 - 2.0 * (double)(i + 1u));
        }
        SFX(bearings)(&d, 0);
        EXPECT_MSD(SFX(aoa_msd_ls)((const T(*)[3])d.pos, d.az, d.el, d.m,
                                   o.v),
                   AOA_ERR_ILL_CONDITIONED);
    }

    /* AOA_ERR_OVERFLOW: coordinates whose differences overflow, and (CIS)
     * squared distances beyond the type. */
    {
        static SFX(scene) d;
        const T big = BIG;
        d.m = 4;
        for (i = 0; i < d.m; ++i) {
            d.pos[i][0] = (i & 1u) ? big : -big;
            d.pos[i][1] = (i & 2u) ? big : -big;
            d.pos[i][2] = (T)(i == 3u ? big : -big);
            d.az[i] = LIT(0.3) * (T)i;
            d.el[i] = LIT(0.2);
        }
        EXPECT_MSD(SFX(aoa_msd_ls)((const T(*)[3])d.pos, d.az, d.el, d.m,
                                   o.v),
                   AOA_ERR_OVERFLOW);
        CHECK(SFX(aoa_reset)(&st) == AOA_OK);
        CHECK(SFX(aoa_add)(&st, d.pos[0], d.az[0], d.el[0]) == AOA_OK);
        memcpy(&before, &st, sizeof st);
        CHECK(SFX(aoa_add)(&st, d.pos[1], d.az[1], d.el[1]) ==
              AOA_ERR_OVERFLOW);
        CHECK(memcmp(&before, &st, sizeof st) == 0);
    }
    {
        /* The paper scene scaled to HUGE: MSD-LS still works (no squares),
         * CIS reports overflow of its squared distances. */
        static SFX(scene) d;
        const double huge = (double)HUGE_SCALE;
        SFX(cube_scene)(&d, 8, 2.0 * huge, zero, src);
        SFX(arm3)(&o);
        CHECK(SFX(aoa_msd_ls)((const T(*)[3])d.pos, d.az, d.el, d.m, o.v) ==
              AOA_OK);
        EXPECT_CIS(SFX(aoa_cis)((const T(*)[3])d.pos, d.az, d.el, d.m, 1u,
                                NULL, &st, &c.r),
                   AOA_ERR_OVERFLOW);
        {
            SFX(outwls) w;
            SFX(armwls)(&w);
            CHECK(SFX(aoa_msd_wls)((const T(*)[3])d.pos, d.az, d.el, d.m, 1u,
                                   NULL, &st, &w.r) == AOA_ERR_OVERFLOW);
            CHECK(SFX(wls_all_nan)(&w.r) && SFX(guard_ok)(w.guard));
        }
    }
    {
        /* All UAVs at one point with different bearings: the planes meet
         * there, a valid MSD-LS fix; but the estimate is on every UAV, so
         * CIS's noise estimates and MSD-WLS's weights are undefined. */
        static SFX(scene) d;
        SFX(outwls) w;
        d.m = 5;
        for (i = 0; i < d.m; ++i) {
            d.pos[i][0] = LIT(30.0);
            d.pos[i][1] = LIT(40.0);
            d.pos[i][2] = LIT(50.0);
            d.az[i] = LIT(-1.0) + (T)i;
            d.el[i] = LIT(0.3) - LIT(0.2) * (T)i;
        }
        SFX(arm3)(&o);
        CHECK(SFX(aoa_msd_ls)((const T(*)[3])d.pos, d.az, d.el, d.m, o.v) ==
              AOA_OK);
        CHECK(o.v[0] == LIT(30.0) && o.v[1] == LIT(40.0) &&
              o.v[2] == LIT(50.0));
        EXPECT_CIS(SFX(aoa_cis)((const T(*)[3])d.pos, d.az, d.el, d.m, 0u,
                                NULL, &st, &c.r),
                   AOA_ERR_DEGENERATE);
        SFX(armwls)(&w);
        CHECK(SFX(aoa_msd_wls)((const T(*)[3])d.pos, d.az, d.el, d.m, 1u,
                               NULL, &st, &w.r) == AOA_ERR_DEGENERATE);
        CHECK(SFX(wls_all_nan)(&w.r) && SFX(guard_ok)(w.guard));
    }
#undef EXPECT_MSD
#undef EXPECT_CIS
#undef EXPECT_ONESHOTS
}

/* MSD-WLS: its own statuses, the weight cap, the covariance's scale. */
static void SFX(test_wls)(void)
{
    static SFX(scene) sc;
    static STATE st, edited;
    const double zero[3] = {0.0, 0.0, 0.0};
    const double src[3] = {5.0, 8.0, -3.0};
    SFX(outwls) w;
    SFX(out3) o;
    size_t i;
    int k;

#define EXPECT_WLS(expr, code)                                             \
    EXPECT_FAIL(armwls, w, SFX(wls_all_nan)(&w.r), expr, #expr, code)

    SFX(cube_scene)(&sc, 10, 50.0, zero, src);
    for (k = 0; k < 3; ++k) sc.pos[0][k] = LIT(0.0); /* origin = UAV 0 */
    SFX(bearings)(&sc, 0);
    for (i = 0; i < sc.m; ++i) { /* noisy, so residuals are not zero */
        sc.az[i] = sc.az[i] + (T)(0.01 * (check_uniform() - 0.5));
        sc.el[i] = sc.el[i] + (T)(0.01 * (check_uniform() - 0.5));
    }
    CHECK(SFX(aoa_reset)(&st) == AOA_OK);
    for (i = 0; i < sc.m; ++i) {
        CHECK(SFX(aoa_add)(&st, sc.pos[i], sc.az[i], sc.el[i]) == AOA_OK);
    }

    EXPECT_WLS(SFX(aoa_solve_msd_wls)(NULL, 1u, NULL, &w.r), AOA_ERR_NULL);
    CHECK(SFX(aoa_solve_msd_wls)(&st, 1u, NULL, NULL) == AOA_ERR_NULL);
    EXPECT_WLS(SFX(aoa_msd_wls)((const T(*)[3])sc.pos, sc.az, sc.el, sc.m,
                                1u, NULL, NULL, &w.r),
               AOA_ERR_NULL);
    EXPECT_WLS(SFX(aoa_msd_wls)((const T(*)[3])sc.pos, sc.az, sc.el, 1, 1u,
                                NULL, &edited, &w.r),
               AOA_ERR_TOO_FEW);
    EXPECT_WLS(SFX(aoa_solve_msd_wls)(&st, AOA_MAX_PASSES + 1u, NULL, &w.r),
               AOA_ERR_ITERATIONS);
    {
        const T bad[5][2] = {{LIT(0.0), LIT(0.01)},
                             {LIT(0.01), LIT(-1.0)},
                             {(T)NAN, LIT(0.01)},
                             {LIT(0.01), (T)INFINITY},
                             {TINY_SIGMA, LIT(0.01)}};
        for (k = 0; k < 5; ++k) {
            EXPECT_WLS(SFX(aoa_solve_msd_wls)(&st, 1u, bad[k], &w.r),
                       AOA_ERR_SIGMA);
        }
    }
    /* Known sigmas: NEES-style scale.  With the true sigma the reported
     * variance ratio is of order 1 and the covariance finite. */
    {
        const T sig[2] = {LIT(0.003), LIT(0.003)};
        SFX(armwls)(&w);
        CHECK(SFX(aoa_solve_msd_wls)(&st, 2u, sig, &w.r) == AOA_OK);
        CHECK(w.r.sigma2 > LIT(0.05) && w.r.sigma2 < LIT(20.0));
        CHECK(SFX(guard_ok)(w.guard));
    }

    /* AOA_ERR_DEGENERATE: the estimate exactly on a UAV.  White-box: the
     * MSD-LS point is computed, then UAV 3's stored position moved onto it
     * (UAV 0 is at the origin, so world and relative coordinates agree). */
    SFX(arm3)(&o);
    CHECK(SFX(aoa_solve_msd_ls)(&st, o.v) == AOA_OK);
    memcpy(&edited, &st, sizeof st);
    for (k = 0; k < 3; ++k) edited.uav[3].rel[k] = o.v[k];
    EXPECT_WLS(SFX(aoa_solve_msd_wls)(&edited, 1u, NULL, &w.r),
               AOA_ERR_DEGENERATE);
    EXPECT_WLS(SFX(aoa_solve_msd_wls)(&edited, 0u, NULL, &w.r),
               AOA_ERR_DEGENERATE);
    /* A UAV straight above the estimate: the azimuth weight is capped and
     * the solve succeeds with a finite answer. */
    edited.uav[3].rel[2] = o.v[2] + LIT(20.0);
    SFX(armwls)(&w);
    CHECK(SFX(aoa_solve_msd_wls)(&edited, 1u, NULL, &w.r) == AOA_OK);
    CHECK(w.r.position[0] == w.r.position[0] && SFX(guard_ok)(w.guard));
#undef EXPECT_WLS
}

/* A 10-UAV scene in a 50 m cube with bearing noise (uniform, +-0.005
 * rad) in a state; the per-UAV sigmas 0.003 and position sigmas 0.5 that
 * the sigma-edge tests then edit one entry of. */
static void SFX(noisy_state)(SFX(scene) *sc, STATE *st, T sig[][2], T ps[])
{
    const double src[3] = {5.0, 8.0, -3.0};
    size_t i;
    SFX(cube_scene)(sc, 10, 50.0, src, src);
    for (i = 0; i < sc->m; ++i) {
        sc->az[i] = sc->az[i] + (T)(0.01 * (check_uniform() - 0.5));
        sc->el[i] = sc->el[i] + (T)(0.01 * (check_uniform() - 0.5));
        sig[i][0] = LIT(0.003);
        sig[i][1] = LIT(0.003);
        ps[i] = LIT(0.5);
    }
    CHECK(SFX(aoa_reset)(st) == AOA_OK);
    for (i = 0; i < sc->m; ++i) {
        CHECK(SFX(aoa_add)(st, sc->pos[i], sc->az[i], sc->el[i]) == AOA_OK);
    }
}

/* MSD-WLS (P passes) and FDE (P = 1) with per-UAV sigmas sig and position
 * sigmas ps (NULL: none) both return `code`; on success with finite
 * positions, on failure with NaN ones (and the guards intact). */
static void SFX(expect_uav)(const STATE *st, unsigned passes,
                            const T sig[][2], const T ps[], aoa_status code,
                            aoa_status fde_code, const char *what)
{
    SFX(outwls) w;
    FDE_RESULT f;
    aoa_status got;
    SFX(armwls)(&w);
    got = SFX(aoa_solve_msd_wls_uav)(st, passes, sig, ps, &w.r);
    CHECK_MSG(got == code, "%s: msd_wls P=%u status %d", what, passes,
              (int)got);
    CHECK((code == AOA_OK) == (w.r.position[0] == w.r.position[0]));
    CHECK(SFX(guard_ok)(w.guard));
    if (passes != 1u) {
        return;
    }
    got = SFX(aoa_solve_fde)(st, 1u, sig, ps, 2u, LIT(1e-3), &f);
    CHECK_MSG(got == fde_code, "%s: fde status %d", what, (int)got);
    CHECK((fde_code == AOA_OK) == (f.position[0] == f.position[0]));
}

/* The edges of the sigma rule (sigma > 0 with sigma^2 a normal finite
 * number of T; a position sigma 0 or the same) and of the plane variances
 * (sigma^2 range^2 finite, else AOA_ERR_OVERFLOW), just inside and just
 * outside, for the pair, the per-UAV sigmas, the position sigmas, FDE. */
static void SFX(test_sigma_edges)(void)
{
    static SFX(scene) sc;
    static STATE st;
    static T sig[MAXM][2], ps[MAXM];
    const T pairs[4] = {SIGMA_LO, SIGMA_LO_BELOW, SIGMA_HI, SIGMA_HI_ABOVE};
    const aoa_status want[4] = {AOA_OK, AOA_ERR_SIGMA, AOA_ERR_OVERFLOW,
                                AOA_ERR_SIGMA};
    double d2 = 0.0;
    int k;
    SFX(noisy_state)(&sc, &st, sig, ps);
    for (k = 0; k < 4; ++k) { /* the pair; SIGMA_HI^2 times any d^2 > 1 */
        SFX(outwls) w;
        const T pr[2] = {pairs[k], pairs[k]};
        SFX(armwls)(&w);
        CHECK_MSG(SFX(aoa_solve_msd_wls)(&st, 1u, pr, &w.r) == want[k],
                  "sigma pair %d", k);
        CHECK((want[k] == AOA_OK) != SFX(wls_all_nan)(&w.r));
    }
    /* one UAV's sigma or position sigma outside: AOA_ERR_SIGMA */
    sig[3][1] = SIGMA_LO_BELOW;
    SFX(expect_uav)(&st, 1u, (const T(*)[2])sig, NULL, AOA_ERR_SIGMA,
                    AOA_ERR_SIGMA, "sigma below");
    sig[3][1] = SIGMA_HI_ABOVE;
    SFX(expect_uav)(&st, 1u, (const T(*)[2])sig, NULL, AOA_ERR_SIGMA,
                    AOA_ERR_SIGMA, "sigma above");
    sig[3][1] = LIT(0.003);
    ps[2] = SIGMA_LO_BELOW;
    SFX(expect_uav)(&st, 1u, (const T(*)[2])sig, ps, AOA_ERR_SIGMA,
                    AOA_ERR_SIGMA, "position sigma below");
    ps[2] = SIGMA_HI_ABOVE;
    SFX(expect_uav)(&st, 1u, (const T(*)[2])sig, ps, AOA_ERR_SIGMA,
                    AOA_ERR_SIGMA, "position sigma above");
    /* ... just inside (that UAV's planes then weigh nothing) */
    {
        const T inside[4] = {SIGMA_LO, SIGMA_HI, LIT(0.0), -LIT(0.0)};
        for (k = 0; k < 4; ++k) {
            ps[2] = inside[k];
            SFX(expect_uav)(&st, 1u, (const T(*)[2])sig, ps, AOA_OK, AOA_OK,
                            "position sigma inside");
        }
        ps[2] = LIT(0.5);
    }
    /* every UAV's sigma at the lowest: MSD-WLS fine, FDE's test fails
     * (the bearings are off by far more than 1e-19 rad) */
    for (k = 0; k < 10; ++k) sig[k][0] = sig[k][1] = SIGMA_LO;
    SFX(expect_uav)(&st, 1u, (const T(*)[2])sig, NULL, AOA_OK,
                    AOA_ERR_UNTRUSTED, "every sigma lowest");
    for (k = 0; k < 10; ++k) sig[k][0] = sig[k][1] = LIT(0.003);
    /* UAV 4's elevation-plane variance sigma^2 d^2 10 % (in sigma) under
     * and over the type's largest number, d from the source (the
     * weighting point is within 1 % of it): OK (its weight ~0; P = 0's
     * sandwich then overflows for the other reason) and AOA_ERR_OVERFLOW,
     * not a silent weight of 0. */
    for (k = 0; k < 3; ++k) {
        const double dk = (double)sc.pos[4][k] - sc.src[k];
        d2 += dk * dk;
    }
    sig[4][1] = (T)(sqrt((double)T_MAX / d2) / 1.1);
    SFX(expect_uav)(&st, 1u, (const T(*)[2])sig, NULL, AOA_OK, AOA_OK,
                    "variance just finite");
    SFX(expect_uav)(&st, 2u, (const T(*)[2])sig, NULL, AOA_OK, AOA_OK,
                    "variance just finite");
    SFX(expect_uav)(&st, 0u, (const T(*)[2])sig, NULL, AOA_ERR_OVERFLOW,
                    AOA_OK, "variance just finite");
    sig[4][1] = (T)(sqrt((double)T_MAX / d2) * 1.1);
    for (k = 0; k < 3; ++k) {
        SFX(expect_uav)(&st, (unsigned)k, (const T(*)[2])sig, NULL,
                        AOA_ERR_OVERFLOW, AOA_ERR_OVERFLOW,
                        "variance overflows");
    }
}

static void SFX(run_all)(void)
{
    SFX(test_sigma_edges)();
    SFX(test_wls)();
    SFX(test_geometries)();
    SFX(test_bearing_direction)();
    SFX(test_past_pole)();
    SFX(test_cis_k0)();
    SFX(test_statuses)();
}

#undef EXPECT_FAIL
