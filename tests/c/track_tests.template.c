/* The tracker's C unit tests, written once for both precisions
 * (tests/c/test_track.c instantiates them).  Needs T, SFX, LIT, TRACK,
 * CFG, STATE, RTOL (relative tolerance of the gate's threshold). */

/* A deterministic scene: 4 UAVs taking turns at 10 Hz on a 700 m orbit,
 * an emitter at p0 + v t; bearing k from the UAV to the emitter, plus
 * noise (a fixed pseudo-random sequence) of sigma rad. */
static void SFX(bearing_k)(int k, double speed, double sigma, T *t, T pos[3],
                           T *az, T *el, T dir[3])
{
    const double tt = 0.1 * k;
    const int i = k % 4;
    const double ang = i * 1.5707963267948966 + 0.03 * tt;
    const double u[3] = {700.0 * cos(ang), 700.0 * sin(ang), 90.0 + 15.0 * i};
    const double e[3] = {40.0 + speed * tt, -25.0 + 0.5 * speed * tt, 3.0};
    const double d[3] = {e[0] - u[0], e[1] - u[1], e[2] - u[2]};
    double a = atan2(d[1], d[0]), b = atan2(d[2], hypot(d[0], d[1]));
    a += sigma * (2.0 * check_uniform() - 1.0) * 1.7320508;
    b += sigma * (2.0 * check_uniform() - 1.0) * 1.7320508;
    *t = (T)tt;
    pos[0] = (T)u[0];
    pos[1] = (T)u[1];
    pos[2] = (T)u[2];
    *az = (T)a;
    *el = (T)b;
    dir[0] = (T)(cos(b) * cos(a));
    dir[1] = (T)(cos(b) * sin(a));
    dir[2] = (T)sin(b);
}

/* The packed covariance passes a double Cholesky (what a caller does). */
static int SFX(cov_spd)(const T c[21])
{
    double d[21];
    int i;
    for (i = 0; i < 21; ++i) d[i] = (double)c[i];
    return spd6_packed(d);
}

/* A started track: bootstrap from bearings 0..3 of the scene. */
static aoa_status SFX(boot)(TRACK *tr, const CFG *cfg, double speed,
                            double sigma)
{
    static STATE s;
    const T sig[2] = {LIT(0.01), LIT(0.01)};
    T t = LIT(0.0), pos[3], az, el, dir[3];
    int k;
    CHECK(SFX(aoa_reset)(&s) == AOA_OK);
    for (k = 0; k < 4; ++k) {
        SFX(bearing_k)(k, speed, sigma, &t, pos, &az, &el, dir);
        CHECK(SFX(aoa_add)(&s, pos, az, el) == AOA_OK);
    }
    return SFX(aoa_track_start_wls)(tr, cfg, t, &s, 2u, sig);
}

static void SFX(test_track_init_checks)(void)
{
    TRACK tr, before;
    const CFG good = {LIT(1.0), LIT(10.0), LIT(1e-3), LIT(2.0)};
    CFG c;
    const T pos[3] = {LIT(1.0), LIT(2.0), LIT(3.0)};
    const T cov[6] = {LIT(4.0), LIT(0.5), LIT(0.0), LIT(4.0), LIT(0.0), LIT(9.0)};
    T bad6[6];
    T badp[3];
    memset(&tr, 0xA5, sizeof tr);
    before = tr;
#define SAME() CHECK(memcmp(&tr, &before, sizeof tr) == 0)
    CHECK(SFX(aoa_track_init)(NULL, &good, LIT(0.0), pos, cov) == AOA_ERR_NULL);
    CHECK(SFX(aoa_track_init)(&tr, NULL, LIT(0.0), pos, cov) == AOA_ERR_NULL);
    CHECK(SFX(aoa_track_init)(&tr, &good, LIT(0.0), NULL, cov) == AOA_ERR_NULL);
    CHECK(SFX(aoa_track_init)(&tr, &good, LIT(0.0), pos, NULL) == AOA_ERR_NULL);
    SAME();
    CHECK(SFX(aoa_track_init)(&tr, &good, (T)NAN, pos, cov) == AOA_ERR_NONFINITE);
    memcpy(badp, pos, sizeof badp);
    badp[1] = (T)INFINITY;
    CHECK(SFX(aoa_track_init)(&tr, &good, LIT(0.0), badp, cov) == AOA_ERR_NONFINITE);
    memcpy(bad6, cov, sizeof bad6);
    bad6[4] = (T)NAN;
    CHECK(SFX(aoa_track_init)(&tr, &good, LIT(0.0), pos, bad6) == AOA_ERR_NONFINITE);
    SAME();
    c = good; c.vel_sigma = LIT(0.0);
    CHECK(SFX(aoa_track_init)(&tr, &c, LIT(0.0), pos, cov) == AOA_ERR_SIGMA);
    c = good; c.vel_sigma = (T)NAN;
    CHECK(SFX(aoa_track_init)(&tr, &c, LIT(0.0), pos, cov) == AOA_ERR_SIGMA);
    c = good; c.q = LIT(-1.0);
    CHECK(SFX(aoa_track_init)(&tr, &c, LIT(0.0), pos, cov) == AOA_ERR_CONFIG);
    c = good; c.q = (T)INFINITY;
    CHECK(SFX(aoa_track_init)(&tr, &c, LIT(0.0), pos, cov) == AOA_ERR_CONFIG);
    c = good; c.max_dt = LIT(0.0);
    CHECK(SFX(aoa_track_init)(&tr, &c, LIT(0.0), pos, cov) == AOA_ERR_CONFIG);
    c = good; c.max_dt = (T)NAN;
    CHECK(SFX(aoa_track_init)(&tr, &c, LIT(0.0), pos, cov) == AOA_ERR_CONFIG);
    c = good; c.pfa = LIT(1.0);
    CHECK(SFX(aoa_track_init)(&tr, &c, LIT(0.0), pos, cov) == AOA_ERR_PFA);
    c = good; c.pfa = LIT(-0.5);
    CHECK(SFX(aoa_track_init)(&tr, &c, LIT(0.0), pos, cov) == AOA_ERR_PFA);
    c = good; c.pfa = (T)NAN;
    CHECK(SFX(aoa_track_init)(&tr, &c, LIT(0.0), pos, cov) == AOA_ERR_PFA);
    memcpy(bad6, cov, sizeof bad6);
    bad6[1] = LIT(5.0); /* |xy| > sqrt(xx yy): indefinite */
    CHECK(SFX(aoa_track_init)(&tr, &good, LIT(0.0), pos, bad6) == AOA_ERR_ILL_CONDITIONED);
    memset(bad6, 0, sizeof bad6);
    CHECK(SFX(aoa_track_init)(&tr, &good, LIT(0.0), pos, bad6) == AOA_ERR_DEGENERATE);
    SAME();
    /* a never-initialised track: a status for every call, nothing read
     * past the magic and nothing written */
    {
        const T sig[2] = {LIT(0.01), LIT(0.01)};
        T nis = LIT(0.0);
        CHECK(SFX(aoa_track_predict)(&tr, LIT(1.0)) == AOA_ERR_STATE);
        CHECK(SFX(aoa_track_update)(&tr, LIT(1.0), pos, LIT(0.0), LIT(0.0), sig,
                                    LIT(0.0), &nis) == AOA_ERR_STATE);
        CHECK(isnan(nis));
        CHECK(SFX(aoa_track_update_dir)(&tr, LIT(1.0), pos, pos, sig, LIT(0.0),
                                        NULL) == AOA_ERR_STATE);
        SAME();
    }
#undef SAME
    /* success: the documented layout */
    CHECK(SFX(aoa_track_init)(&tr, &good, LIT(5.0), pos, cov) == AOA_OK);
    CHECK(tr.t == LIT(5.0) && tr.x[0] == LIT(1.0) && tr.x[5] == LIT(0.0));
    CHECK(tr.cov[0] == LIT(4.0) && tr.cov[1] == LIT(0.5) && tr.cov[6] == LIT(4.0));
    CHECK(tr.cov[11] == LIT(9.0) && tr.cov[15] == LIT(100.0) && tr.cov[3] == LIT(0.0));
    CHECK(tr.cov[20] == LIT(100.0));
    c = good; c.pfa = LIT(0.0);
    CHECK(SFX(aoa_track_init)(&tr, &c, LIT(5.0), pos, cov) == AOA_OK);
    CHECK(isinf(tr.gate));
}

static void SFX(test_track_gate_value)(void)
{
    static const double pfas[] = {0.5, 0.1, 1e-3, 1e-6, 1e-20};
    const T pos[3] = {LIT(0.0), LIT(0.0), LIT(0.0)};
    const T cov[6] = {LIT(1.0), LIT(0.0), LIT(0.0), LIT(1.0), LIT(0.0), LIT(1.0)};
    size_t i;
    for (i = 0; i < sizeof pfas / sizeof pfas[0]; ++i) {
        TRACK tr;
        const CFG c = {LIT(0.0), LIT(1.0), (T)pfas[i], LIT(1.0)};
        const double exact = -2.0 * log((double)c.pfa);
        CHECK(SFX(aoa_track_init)(&tr, &c, LIT(0.0), pos, cov) == AOA_OK);
        CHECK_MSG(fabs((double)tr.gate - exact) <= RTOL * exact,
                  "pfa %g: gate %.17g, -2 ln pfa %.17g", pfas[i],
                  (double)tr.gate, exact);
    }
}

/* A static emitter with q = 0 and noiseless bearings: the track
 * converges on it, every covariance SPD and shrinking. */
static void SFX(test_track_static)(void)
{
    TRACK tr;
    const CFG cfg = {LIT(0.0), LIT(0.5), LIT(1e-3), LIT(2.0)};
    const T sig[2] = {LIT(0.01), LIT(0.01)};
    T t, pos[3], az, el, dir[3], nis, v0;
    int k, spd = 1;
    CHECK(SFX(boot)(&tr, &cfg, 0.0, 0.0) == AOA_OK);
    v0 = tr.cov[0];
    for (k = 4; k < 400; ++k) {
        SFX(bearing_k)(k, 0.0, 0.0, &t, pos, &az, &el, dir);
        CHECK(SFX(aoa_track_update)(&tr, t, pos, az, el, sig, LIT(0.0), &nis) == AOA_OK);
        spd &= SFX(cov_spd)(tr.cov);
    }
    CHECK(spd);
    CHECK_MSG(fabs((double)tr.x[0] - 40.0) < 0.05 && fabs((double)tr.x[1] + 25.0) < 0.05 &&
              fabs((double)tr.x[2] - 3.0) < 0.05,
              "x %g %g %g", (double)tr.x[0], (double)tr.x[1], (double)tr.x[2]);
    CHECK(tr.cov[0] < LIT(0.05) * v0);
}

/* A moving emitter with noise: the error stays within a few sigma of the
 * filter's own covariance; a 0.3 rad outlier is gated, the track
 * unchanged; the same bearing with a gate off is used. */
static void SFX(test_track_moving_and_gate)(void)
{
    TRACK tr, before;
    const CFG cfg = {LIT(0.2), LIT(20.0), LIT(1e-3), LIT(2.0)};
    const T sig[2] = {LIT(0.01), LIT(0.01)};
    T t, pos[3], az, el, dir[3], nis = LIT(0.0);
    int k, spd = 1, gated = 0;
    double tt, ex, ey;
    check_rng_state = 0x1234567ull;
    CHECK(SFX(boot)(&tr, &cfg, 12.0, 0.01) == AOA_OK);
    for (k = 4; k < 300; ++k) {
        aoa_status st;
        SFX(bearing_k)(k, 12.0, 0.01, &t, pos, &az, &el, dir);
        st = SFX(aoa_track_update)(&tr, t, pos, az, el, sig, LIT(0.0), &nis);
        CHECK(st == AOA_OK || st == AOA_ERR_GATED);
        gated += st == AOA_ERR_GATED;
        spd &= SFX(cov_spd)(tr.cov);
    }
    CHECK(spd);
    CHECK(gated <= 3);
    tt = (double)tr.t;
    ex = (double)tr.x[0] - (40.0 + 12.0 * tt);
    ey = (double)tr.x[1] - (-25.0 + 6.0 * tt);
    CHECK_MSG(ex * ex < 16.0 * (double)tr.cov[0] && ey * ey < 16.0 * (double)tr.cov[6],
              "error %g %g, sd %g %g", ex, ey, sqrt((double)tr.cov[0]),
              sqrt((double)tr.cov[6]));
    CHECK(fabs((double)tr.x[3] - 12.0) < 2.0 && fabs((double)tr.x[4] - 6.0) < 2.0);
    /* the outlier */
    SFX(bearing_k)(300, 12.0, 0.0, &t, pos, &az, &el, dir);
    before = tr;
    CHECK(SFX(aoa_track_update)(&tr, t, pos, az + LIT(0.3), el, sig, LIT(0.0), &nis) ==
          AOA_ERR_GATED);
    CHECK(memcmp(&tr, &before, sizeof tr) == 0);
    CHECK(nis > tr.gate);
    tr.gate = (T)INFINITY; /* what pfa = 0 sets */
    CHECK(SFX(aoa_track_update)(&tr, t, pos, az + LIT(0.3), el, sig, LIT(0.0), &nis) ==
          AOA_OK);
    CHECK(memcmp(tr.x, before.x, sizeof tr.x) != 0);
}

static void SFX(test_track_time_rules)(void)
{
    TRACK tr, before, a, b;
    const CFG cfg = {LIT(0.5), LIT(10.0), LIT(0.0), LIT(1.0)};
    const T sig[2] = {LIT(0.01), LIT(0.01)};
    T t, pos[3], az, el, dir[3], nis = LIT(0.0);
    CHECK(SFX(boot)(&tr, &cfg, 5.0, 0.0) == AOA_OK);
    SFX(bearing_k)(4, 5.0, 0.0, &t, pos, &az, &el, dir);
    before = tr;
    /* older than the track */
    CHECK(SFX(aoa_track_update)(&tr, tr.t - LIT(0.01), pos, az, el, sig, LIT(0.0),
                                &nis) == AOA_ERR_TIME);
    CHECK(isnan(nis));
    CHECK(SFX(aoa_track_predict)(&tr, tr.t - LIT(0.5)) == AOA_ERR_TIME);
    /* a gap beyond max_dt */
    CHECK(SFX(aoa_track_update)(&tr, tr.t + LIT(1.5), pos, az, el, sig, LIT(0.0),
                                &nis) == AOA_ERR_GAP);
    CHECK(SFX(aoa_track_predict)(&tr, tr.t + LIT(1.5)) == AOA_ERR_GAP);
    CHECK(SFX(aoa_track_predict)(&tr, (T)INFINITY) == AOA_ERR_NONFINITE);
    CHECK(memcmp(&tr, &before, sizeof tr) == 0);
    /* predict to t, then update at t: the bits of update at t */
    a = tr;
    b = tr;
    CHECK(SFX(aoa_track_predict)(&a, t) == AOA_OK);
    CHECK(a.t == t && SFX(cov_spd)(a.cov));
    CHECK(SFX(aoa_track_update)(&a, t, pos, az, el, sig, LIT(0.0), NULL) == AOA_OK);
    CHECK(SFX(aoa_track_update)(&b, t, pos, az, el, sig, LIT(0.0), NULL) == AOA_OK);
    CHECK(memcmp(&a, &b, sizeof a) == 0);
    /* a second bearing at the same time is fine; exactly max_dt is too */
    CHECK(SFX(aoa_track_update)(&b, t, pos, az, el, sig, LIT(0.0), NULL) == AOA_OK);
    CHECK(SFX(aoa_track_predict)(&b, b.t + LIT(1.0)) == AOA_OK);
}

static void SFX(test_track_bad_bearings)(void)
{
    TRACK tr, before;
    const CFG cfg = {LIT(0.5), LIT(10.0), LIT(1e-3), LIT(1.0)};
    const T sig[2] = {LIT(0.01), LIT(0.01)};
    T bad_sig[2];
    T t, pos[3], az, el, dir[3], nis, p2[3], d2[3];
    CHECK(SFX(boot)(&tr, &cfg, 5.0, 0.0) == AOA_OK);
    SFX(bearing_k)(4, 5.0, 0.0, &t, pos, &az, &el, dir);
    before = tr;
#define REJECT(call, want)                                                  \
    do {                                                                    \
        nis = LIT(0.0);                                                     \
        CHECK((call) == (want));                                            \
        CHECK(memcmp(&tr, &before, sizeof tr) == 0);                        \
    } while (0)
    REJECT(SFX(aoa_track_update)(NULL, t, pos, az, el, sig, LIT(0.0), &nis), AOA_ERR_NULL);
    CHECK(isnan(nis));
    REJECT(SFX(aoa_track_update)(&tr, t, NULL, az, el, sig, LIT(0.0), &nis), AOA_ERR_NULL);
    REJECT(SFX(aoa_track_update)(&tr, t, pos, az, el, NULL, LIT(0.0), &nis), AOA_ERR_NULL);
    REJECT(SFX(aoa_track_update_dir)(&tr, t, pos, NULL, sig, LIT(0.0), &nis), AOA_ERR_NULL);
    REJECT(SFX(aoa_track_update)(&tr, (T)NAN, pos, az, el, sig, LIT(0.0), &nis),
           AOA_ERR_NONFINITE);
    CHECK(isnan(nis));
    REJECT(SFX(aoa_track_update)(&tr, t, pos, (T)NAN, el, sig, LIT(0.0), &nis),
           AOA_ERR_NONFINITE);
    REJECT(SFX(aoa_track_update)(&tr, t, pos, az, (T)-INFINITY, sig, LIT(0.0), &nis),
           AOA_ERR_NONFINITE);
    REJECT(SFX(aoa_track_update)(&tr, t, pos, az, LIT(7.0), sig, LIT(0.0), &nis),
           AOA_ERR_RANGE);
    memcpy(p2, pos, sizeof p2);
    p2[2] = (T)NAN;
    REJECT(SFX(aoa_track_update)(&tr, t, p2, az, el, sig, LIT(0.0), &nis),
           AOA_ERR_NONFINITE);
    REJECT(SFX(aoa_track_update_dir)(&tr, t, p2, dir, sig, LIT(0.0), &nis),
           AOA_ERR_NONFINITE);
    memset(d2, 0, sizeof d2);
    REJECT(SFX(aoa_track_update_dir)(&tr, t, pos, d2, sig, LIT(0.0), &nis),
           AOA_ERR_DIRECTION);
    bad_sig[0] = LIT(0.0);
    bad_sig[1] = LIT(0.01);
    REJECT(SFX(aoa_track_update)(&tr, t, pos, az, el, bad_sig, LIT(0.0), &nis),
           AOA_ERR_SIGMA);
    bad_sig[0] = LIT(0.01);
    bad_sig[1] = (T)NAN;
    REJECT(SFX(aoa_track_update)(&tr, t, pos, az, el, bad_sig, LIT(0.0), &nis),
           AOA_ERR_SIGMA);
    REJECT(SFX(aoa_track_update)(&tr, t, pos, az, el, sig, LIT(-1.0), &nis),
           AOA_ERR_SIGMA);
    REJECT(SFX(aoa_track_update)(&tr, t, pos, az, el, sig, (T)NAN, &nis),
           AOA_ERR_SIGMA);
    /* the emitter predicted exactly on the UAV */
    REJECT(SFX(aoa_track_update)(&tr, tr.t, tr.x, az, el, sig, LIT(0.0), &nis),
           AOA_ERR_DEGENERATE);
#undef REJECT
    /* the direction form: close to the angle form (not the same bits:
     * the planes come without trigonometry) */
    {
        TRACK a = tr, b = tr;
        CHECK(SFX(aoa_track_update)(&a, t, pos, az, el, sig, LIT(0.0), NULL) == AOA_OK);
        CHECK(SFX(aoa_track_update_dir)(&b, t, pos, dir, sig, LIT(0.0), NULL) == AOA_OK);
        CHECK(fabs((double)a.x[0] - (double)b.x[0]) < 1e-2 &&
              fabs((double)a.x[1] - (double)b.x[1]) < 1e-2);
        /* a direction of any length, either sense: the same bits */
        d2[0] = -LIT(3.0) * dir[0];
        d2[1] = -LIT(3.0) * dir[1];
        d2[2] = -LIT(3.0) * dir[2];
        a = tr;
        CHECK(SFX(aoa_track_update_dir)(&a, t, pos, d2, sig, LIT(0.0), NULL) == AOA_OK);
        CHECK(fabs((double)a.x[0] - (double)b.x[0]) < 1e-3);
    }
}

/* The positive-definiteness check fires: a position known to 1 mm with a
 * velocity prior of 30 m/s, predicted 0.5 s: position and velocity then
 * correlate within 2.2e-9 of 1, below float's margin (128 u = 7.6e-6:
 * AOA_ERR_ILL_CONDITIONED, the track unchanged) and far above double's
 * (1.4e-14: AOA_OK, a covariance a double Cholesky takes). */
static void SFX(test_track_pd_check)(void)
{
    TRACK tr, before;
    const CFG cfg = {LIT(0.0), LIT(30.0), LIT(0.0), LIT(1.0)};
    const T pos[3] = {LIT(10.0), LIT(20.0), LIT(3.0)};
    const T cov[6] = {LIT(1e-6), LIT(0.0), LIT(0.0), LIT(1e-6), LIT(0.0), LIT(1e-6)};
    aoa_status st;
    CHECK(SFX(aoa_track_init)(&tr, &cfg, LIT(0.0), pos, cov) == AOA_OK);
    before = tr;
    st = SFX(aoa_track_predict)(&tr, LIT(0.5));
    if (sizeof(T) == 4) {
        CHECK_MSG(st == AOA_ERR_ILL_CONDITIONED, "status %s", aoa_status_name(st));
        CHECK(memcmp(&tr, &before, sizeof tr) == 0);
    } else {
        CHECK_MSG(st == AOA_OK, "status %s", aoa_status_name(st));
        CHECK(SFX(cov_spd)(tr.cov));
    }
}

static void SFX(run_track_tests)(void)
{
    SFX(test_track_pd_check)();
    SFX(test_track_init_checks)();
    SFX(test_track_gate_value)();
    SFX(test_track_static)();
    SFX(test_track_moving_and_gate)();
    SFX(test_track_time_rules)();
    SFX(test_track_bad_bearings)();
}
