/* SPDX-License-Identifier: MIT */
/*
 * The tracker (aoa_track_*): a Kalman filter for one moving emitter from
 * time-stamped single bearings, written once for both precisions.  The
 * model, units and statuses are documented in include/aoa3d.h ("Tracking a
 * moving emitter"); this file says how.
 *
 * Not compiled on its own: aoa_f32.c / aoa_f64.c include it after
 * msd_wls.template.c and fde.template.c, whose helpers it uses (cov_check,
 * wls_solve, sym9) together with those of planes.template.c and
 * bearing_dir.template.c (make_bearing, dir_angles, norm2, normal_ok); the
 * small checks it keeps its own copies of (see trk_square_ok).  Needs T,
 * SFX, LIT, LIT_X, SQRT, NAN_T, STATE, WLS_RESULT, MIN_COS2, NORMAL_MIN,
 * UNIT_ROUNDOFF, UBITS, MANT_BITS, EXP_BIAS, TRACK, TRACK_CONFIG from the
 * instantiating file.  Defines no macro of its own.
 *
 * Storage.  x = [p, v] (ENU position, m; velocity, m/s); the 6x6
 * covariance as its upper triangle, row by row (cov[k], k = tri(r, c),
 * r <= c: row 0 is k = 0..5, row 1 k = 6..10, ..., (5, 5) is k = 20).
 * Every covariance this file forms is written only as that triangle, so
 * the matrix is symmetric by construction, and checked positive definite
 * (track_pd) before a call returns AOA_OK.
 *
 * Every call works on local copies (the state and covariance: predict and
 * update; the whole track: init) and writes the caller's track only when
 * it returns AOA_OK: a rejected bearing (any status,
 * AOA_ERR_GATED included) leaves the track exactly as it was.
 *
 * Fixed cost: every loop below runs a constant number of times (6, 21 or
 * 36); the branches depend on data, the loop counts never do.
 *
 * OPERATION ORDER IS PART OF THE CONTRACT: pyaoa/reference/_track.py
 * repeats every expression below in the same order and association.
 */
#if !defined(T) || !defined(SFX) || !defined(LIT) || !defined(LIT_X) ||   \
    !defined(NAN_T) || !defined(STATE) || !defined(WLS_RESULT) ||          \
    !defined(MIN_COS2) || !defined(NORMAL_MIN) ||                          \
    !defined(UNIT_ROUNDOFF) || !defined(UBITS) || !defined(MANT_BITS) ||   \
    !defined(EXP_BIAS) || !defined(TRACK) || !defined(TRACK_CONFIG) ||     \
    !defined(TRACK_UNROLL)
#error "track.template.c needs T, SFX, LIT, LIT_X, NAN_T, STATE, WLS_RESULT, MIN_COS2, NORMAL_MIN, UNIT_ROUNDOFF, UBITS, MANT_BITS, EXP_BIAS, TRACK, TRACK_CONFIG and TRACK_UNROLL"
#endif

/* Index of element (r, c) of the 6x6 symmetric covariance in its packed
 * upper triangle: tri36[6 r + c] (either order of r, c). */
static const unsigned char SFX(tri36)[36] = {
    0,  1,  2,  3,  4,  5,  /* row 0 */
    1,  6,  7,  8,  9,  10, /* row 1 */
    2,  7,  11, 12, 13, 14, /* row 2 */
    3,  8,  12, 15, 16, 17, /* row 3 */
    4,  9,  13, 16, 18, 19, /* row 4 */
    5,  10, 14, 17, 19, 20  /* row 5 */
};

/* Element (r, c) of a packed covariance. */
static inline T SFX(pk)(const T c[21], int r, int k)
{
    return c[SFX(tri36)[6 * r + k]];
}

/*
 * The positive-definiteness check: AOA_OK when the packed covariance c is
 * finite and its correlation matrix R = D^-1 c D^-1 (D = sqrt diag c),
 * minus SHIFT = 128 u times I (u the unit roundoff of T), has an LDL^T
 * factorisation in T whose every pivot is > 0.  Else:
 *   an entry not finite: AOA_ERR_OVERFLOW;
 *   a variance below the smallest normal number: AOA_ERR_DEGENERATE;
 *   a pivot not > 0: AOA_ERR_ILL_CONDITIONED.
 * Why a success is a proof (as cov_check's for MSD-WLS, with the shift
 * made as small as the proof allows): forming R costs at most 3 u per
 * entry (a 2-norm error below 6 x 3 u = 18 u; its diagonal is exactly 1),
 * 1 - SHIFT one rounding more, and a factorisation with positive pivots
 * is that of R - SHIFT I + E with |E| <= gamma_7 |L| D |L^T| <= 7 u per
 * entry (Higham, "Accuracy and Stability of Numerical Algorithms", Thm
 * 10.3; the entries of |L| D |L^T| are at most 1 there), a 2-norm below
 * 42 u.  So lambda_min(R) > 128 u - 61 u = 67 u: c is positive definite,
 * and a Cholesky factorisation of it in T, the caller's (6 gamma_7 = 42 u
 * needed: Higham, Thm 10.7), succeeds.  Scale-free: the margin is relative
 * to the variances.  (A pivot test on c itself, d_j > 16 u c_jj, was not a
 * proof: the fuzzer found a float covariance that passed it with
 * lambda_min(R) = -1.6e-8.)  A_ij = L_ij D_j (Crout's order), stored
 * strictly below the diagonal, row by row (15 numbers; the layout changes
 * no bit: the same expressions in the same order).
 * The statuses are checked in that order (OVERFLOW before DEGENERATE
 * before ILL_CONDITIONED) without scanning the 15 off-diagonal entries on
 * the way to AOA_OK: track_pd_fail scans them only once the check has
 * failed.  On success every entry is finite: the variances are tested,
 * and an infinite or NaN c_ij (i > j) makes A_ij infinite or NaN and with
 * it the pivot of row i, d_i = g - sum_k A_ik (A_ik / D_k) (k = j among
 * them), -inf or NaN, which fails "d > 0".  So the status of every input
 * is the one a scan first would give, in fewer instructions.
 */
static aoa_status SFX(track_pd_fail)(const T c[21], aoa_status st)
{
    int k;
    for (k = 0; k < 21; ++k) {
        if (!SFX(finite)(c[k])) {
            return AOA_ERR_OVERFLOW;
        }
    }
    return st;
}

static aoa_status SFX(track_pd)(const T c[21])
{
    const T g = LIT(1.0) - LIT(128.0) * UNIT_ROUNDOFF;
    /* a: A strictly below the diagonal, row i (i > 0) at a[i (i - 1) / 2],
     * columns 0 .. i - 1 */
    T s[6], a[15], id[6];
    int i, j, k;
    TRACK_UNROLL(6)
    for (j = 0; j < 6; ++j) {
        if (!SFX(finite)(SFX(pk)(c, j, j))) {
            return AOA_ERR_OVERFLOW;
        }
        if (!(SFX(pk)(c, j, j) >= NORMAL_MIN)) {
            return SFX(track_pd_fail)(c, AOA_ERR_DEGENERATE);
        }
        s[j] = SQRT(SFX(pk)(c, j, j));
    }
    /* L_jk = A_jk / D_k is formed as A_jk * (1 / D_k), the value a
     * stored L would hold, for one column j at a time (lj) */
    TRACK_UNROLL(6)
    for (j = 0; j < 6; ++j) {
        T d = g, lj[5]; /* lj[k] = L_jk = A_jk * (1 / D_k), once per j */
        const T *aj = &a[(j * (j - 1)) / 2];
        const T *cj = &c[SFX(tri36)[7 * j] - j]; /* cj[i] = c(j, i), i >= j */
        TRACK_UNROLL(5)
        for (k = 0; k < j; ++k) {
            lj[k] = aj[k] * id[k];
            d = d - aj[k] * lj[k];
        }
        if (!(d > LIT(0.0))) {
            return SFX(track_pd_fail)(c, AOA_ERR_ILL_CONDITIONED);
        }
        id[j] = LIT(1.0) / d;
        TRACK_UNROLL(5)
        for (i = j + 1; i < 6; ++i) {
            T *ai = &a[(i * (i - 1)) / 2];
            T v = (cj[i] / s[i]) / s[j];
            TRACK_UNROLL(5)
            for (k = 0; k < j; ++k) v = v - ai[k] * lj[k];
            ai[j] = v;
        }
    }
    return AOA_OK;
}

/*
 * ln x for a normal 0 < x < 1, at fixed cost: x = m 2^e read from the bit
 * pattern (exact), m in [sqrt(1/2), sqrt(2)) as fde_log reduces it, then
 * fde_log's series on m and e ln 2 added as fde_log adds it: the same bits
 * as fde_log(x), without its scaling loops.
 */
static T SFX(track_log)(T x)
{
    const T c2 = LIT_X(1.41421356237309504, 0x1.6a09e667f3bcdp+0); /* 2 x fde_log's sqrt(1/2): exact */
    const UBITS one = (UBITS)1u;
    const UBITS mask = (one << MANT_BITS) - one;
    UBITS b;
    T m;
    int e;
    memcpy(&b, &x, sizeof b);
    e = (int)(b >> MANT_BITS) - EXP_BIAS; /* x > 0: no sign bit */
    b = (b & mask) | ((UBITS)EXP_BIAS << MANT_BITS);
    memcpy(&m, &b, sizeof m); /* x = m 2^e, m in [1, 2) */
    if (!(m < c2)) {
        m = m * LIT(0.5);
        e = e + 1;
    }
    {   /* fde_log's series on m, as fde_log computes it */
        const T sm = (m - LIT(1.0)) / (m + LIT(1.0));
        const T s2 = sm * sm;
        T p = LIT_X(0.05882353, 0x1.e1e1e1e1e1e1ep-5); /* 1/17 */
        p = p * s2 + LIT_X(0.06666667, 0x1.1111111111111p-4); /* 1/15 */
        p = p * s2 + LIT_X(0.07692308, 0x1.3b13b13b13b14p-4); /* 1/13 */
        p = p * s2 + LIT_X(0.09090909, 0x1.745d1745d1746p-4); /* 1/11 */
        p = p * s2 + LIT_X(0.11111111, 0x1.c71c71c71c71cp-4); /* 1/9 */
        p = p * s2 + LIT_X(0.14285715, 0x1.2492492492492p-3); /* 1/7 */
        p = p * s2 + LIT_X(0.2, 0x1.999999999999ap-3); /* 1/5 */
        p = p * s2 + LIT_X(0.33333334, 0x1.5555555555555p-2); /* 1/3 */
        p = p * s2 + LIT(1.0);
        return (T)e * LIT_X(0.69314718055994531, 0x1.62e42fefa39efp-1) +
               (LIT(2.0) * sm) * p;
    }
}

/* The tracker's own copies of small checks the snapshot estimators
 * share (square_ok, pos_sigma_ok, bearing_dir_error's classification,
 * fde_log's series): calling theirs from here too would change how the
 * compiler inlines them into MSD-WLS, FDE and the direction sweep (the
 * firmware report measured +14 instructions and +24 bytes of stack on
 * MSD-WLS f32).  The same expressions: the same bits. */

/* *sq = x^2; x > 0 with a square that is a normal finite number of T
 * (square_ok's rule). */
static int SFX(trk_square_ok)(T x, T *sq)
{
    *sq = x * x;
    return x > LIT(0.0) && *sq >= NORMAL_MIN && SFX(finite)(*sq);
}

/* A position sigma: 0 (+-0) or a valid sigma (pos_sigma_ok's rule). */
static int SFX(trk_pos_sigma_ok)(T ps)
{
    T p2;
    return ps > LIT(0.0) ? SFX(trk_square_ok)(ps, &p2) : ps >= LIT(0.0);
}

/* The configuration's checks, in the documented order; on AOA_OK *gate
 * is the innovation gate's threshold -2 ln pfa (+inf for pfa = 0). */
static aoa_status SFX(track_config_ok)(const TRACK_CONFIG *cfg, T *gate)
{
    T v2;
    if (!SFX(trk_square_ok)(cfg->vel_sigma, &v2)) {
        return AOA_ERR_SIGMA;
    }
    if (!(SFX(finite)(cfg->q) && cfg->q >= LIT(0.0)) ||
        !(SFX(finite)(cfg->max_dt) && cfg->max_dt > LIT(0.0))) {
        return AOA_ERR_CONFIG;
    }
    if (cfg->pfa >= LIT(0.0) && cfg->pfa <= LIT(0.0)) { /* +-0: no gate */
        *gate = (T)INFINITY;
        return AOA_OK;
    }
    if (!(cfg->pfa >= NORMAL_MIN && cfg->pfa < LIT(1.0))) {
        return AOA_ERR_PFA;
    }
    *gate = LIT(-2.0) * SFX(track_log)(cfg->pfa);
    return AOA_OK;
}

/* A track this library's init set up (s not NULL). */
static inline aoa_status SFX(track_check)(const TRACK *tr)
{
    return tr->magic == AOA_TRACK_MAGIC ? AOA_OK : AOA_ERR_STATE;
}

aoa_status SFX(aoa_track_init)(TRACK *tr, const TRACK_CONFIG *cfg, T t0,
                               const T pos[3], const T cov[6])
{
    TRACK w;
    T gate = LIT(0.0), v2;
    aoa_status st;
    int r, c, k;
    if (tr == NULL || cfg == NULL || pos == NULL || cov == NULL) {
        return AOA_ERR_NULL;
    }
    if (!SFX(finite)(t0) || !SFX(finite)(pos[0]) || !SFX(finite)(pos[1]) ||
        !SFX(finite)(pos[2])) {
        return AOA_ERR_NONFINITE;
    }
    for (k = 0; k < 6; ++k) {
        if (!SFX(finite)(cov[k])) {
            return AOA_ERR_NONFINITE;
        }
    }
    st = SFX(track_config_ok)(cfg, &gate);
    if (st == AOA_OK) {
        st = SFX(cov_check)(cov); /* MSD-WLS's own test of a 3x3 */
    }
    if (st != AOA_OK) {
        return st;
    }
    (void)SFX(trk_square_ok)(cfg->vel_sigma, &v2);
    w.magic = AOA_TRACK_MAGIC;
    w.reserved = 0u;
    w.t = t0;
    for (k = 0; k < 3; ++k) {
        w.x[k] = pos[k];
        w.x[k + 3] = LIT(0.0);
    }
    /* position block = cov, velocity block = vel_sigma^2 I, no coupling */
    for (r = 0; r < 6; ++r) {
        for (c = r; c < 6; ++c) {
            T v = LIT(0.0);
            if (c < 3) {
                v = cov[SFX(sym9)[3 * r + c]];
            } else if (r == c) {
                v = v2;
            }
            w.cov[SFX(tri36)[6 * r + c]] = v;
        }
    }
    w.q = cfg->q;
    w.gate = gate;
    w.max_dt = cfg->max_dt;
    st = SFX(track_pd)(w.cov);
    if (st != AOA_OK) {
        return st;
    }
    *tr = w;
    return AOA_OK;
}

aoa_status SFX(aoa_track_start_wls)(TRACK *tr, const TRACK_CONFIG *cfg,
                                    T t0, const STATE *s, unsigned passes,
                                    const T sigma[2])
{
    WLS_RESULT fix;
    aoa_status st;
    if (tr == NULL || cfg == NULL || s == NULL || sigma == NULL) {
        return AOA_ERR_NULL;
    }
    st = SFX(wls_solve)(AOA_OK, s, passes, sigma, &fix);
    if (st != AOA_OK) {
        return st;
    }
    return SFX(aoa_track_init)(tr, cfg, t0, fix.position, fix.covariance);
}

/* One entry (r, c), r <= c, of the predicted covariance p from the old
 * one o (track_advance's expressions).  Always inlined with constant r
 * and c, so that every index folds to a constant. */
static AOA_ALWAYS_INLINE void SFX(adv_pp)(const T *o, T *p, int r, int c,
                                          T dt, T dt2, T qd3)
{ /* position-position */
    T v = SFX(pk)(o, r, c) +
          dt * (SFX(pk)(o, r, c + 3) + SFX(pk)(o, c, r + 3));
    v = v + dt2 * SFX(pk)(o, r + 3, c + 3);
    if (r == c) {
        v = v + qd3;
    }
    p[SFX(tri36)[6 * r + c]] = v;
}

static AOA_ALWAYS_INLINE void SFX(adv_pv)(const T *o, T *p, int r, int c,
                                          T dt, T qd2)
{ /* position-velocity */
    T v = SFX(pk)(o, r, c) + dt * SFX(pk)(o, r + 3, c);
    if (r + 3 == c) {
        v = v + qd2;
    }
    p[SFX(tri36)[6 * r + c]] = v;
}

static AOA_ALWAYS_INLINE void SFX(adv_vv)(const T *o, T *p, int r, int c,
                                          T qd1)
{ /* velocity-velocity */
    T v = SFX(pk)(o, r, c);
    if (r == c) {
        v = v + qd1;
    }
    p[SFX(tri36)[6 * r + c]] = v;
}

/*
 * The time checks and the prediction of the track tr to time t, into x
 * and p (the caller's scratch; tr is not written):
 * dt = t - tr->t; dt < 0 is AOA_ERR_TIME, dt > max_dt AOA_ERR_GAP; then
 *   p = p + dt v,
 *   P = F P F^T + Q,  F = [I dt I; 0 I],
 *   Q = q [dt^3/3 I, dt^2/2 I; dt^2/2 I, dt I],
 * element by element on the upper triangle from the old one, written out
 * entry by entry (F's structure: each entry reads at most four old ones;
 * the velocity block's off-diagonal entries are copied).
 */
static aoa_status SFX(track_advance)(const TRACK *tr, T t, T x[6], T p[21])
{
    const T *o = tr->cov;
    const T dt = t - tr->t;
    T dt2, dt3, qd1, qd2, qd3;
    int k;
    if (dt < LIT(0.0)) {
        return AOA_ERR_TIME;
    }
    if (!(dt <= tr->max_dt)) { /* an overflowed dt (inf) too */
        return AOA_ERR_GAP;
    }
    dt2 = dt * dt;
    dt3 = dt2 * dt;
    qd1 = tr->q * dt;
    qd2 = (tr->q * dt2) * LIT(0.5);
    qd3 = (tr->q * dt3) / LIT(3.0);
    for (k = 0; k < 3; ++k) {
        x[k] = tr->x[k] + dt * tr->x[k + 3];
        x[k + 3] = tr->x[k + 3];
    }
    SFX(adv_pp)(o, p, 0, 0, dt, dt2, qd3);
    SFX(adv_pp)(o, p, 0, 1, dt, dt2, qd3);
    SFX(adv_pp)(o, p, 0, 2, dt, dt2, qd3);
    SFX(adv_pp)(o, p, 1, 1, dt, dt2, qd3);
    SFX(adv_pp)(o, p, 1, 2, dt, dt2, qd3);
    SFX(adv_pp)(o, p, 2, 2, dt, dt2, qd3);
    SFX(adv_pv)(o, p, 0, 3, dt, qd2);
    SFX(adv_pv)(o, p, 0, 4, dt, qd2);
    SFX(adv_pv)(o, p, 0, 5, dt, qd2);
    SFX(adv_pv)(o, p, 1, 3, dt, qd2);
    SFX(adv_pv)(o, p, 1, 4, dt, qd2);
    SFX(adv_pv)(o, p, 1, 5, dt, qd2);
    SFX(adv_pv)(o, p, 2, 3, dt, qd2);
    SFX(adv_pv)(o, p, 2, 4, dt, qd2);
    SFX(adv_pv)(o, p, 2, 5, dt, qd2);
    SFX(adv_vv)(o, p, 3, 3, qd1);
    SFX(adv_vv)(o, p, 3, 4, qd1);
    SFX(adv_vv)(o, p, 3, 5, qd1);
    SFX(adv_vv)(o, p, 4, 4, qd1);
    SFX(adv_vv)(o, p, 4, 5, qd1);
    SFX(adv_vv)(o, p, 5, 5, qd1);
    return AOA_OK;
}

/* The caller's track after a successful call: time t, state x, packed
 * covariance p (the other fields are unchanged). */
static void SFX(track_store)(TRACK *tr, T t, const T x[6], const T p[21])
{
    int k;
    tr->t = t;
    TRACK_UNROLL(6)
    for (k = 0; k < 6; ++k) tr->x[k] = x[k];
    TRACK_UNROLL(21)
    for (k = 0; k < 21; ++k) tr->cov[k] = p[k];
}

aoa_status SFX(aoa_track_predict)(TRACK *tr, T t)
{
    T x[6], p[21];
    aoa_status st;
    int k;
    if (tr == NULL) {
        return AOA_ERR_NULL;
    }
    st = SFX(track_check)(tr);
    if (st == AOA_OK && !SFX(finite)(t)) {
        st = AOA_ERR_NONFINITE;
    }
    if (st != AOA_OK) {
        return st;
    }
    st = SFX(track_advance)(tr, t, x, p);
    for (k = 0; k < 3 && st == AOA_OK; ++k) {
        if (!SFX(finite)(x[k])) {
            st = AOA_ERR_OVERFLOW;
        }
    }
    if (st == AOA_OK) {
        st = SFX(track_pd)(p);
    }
    if (st == AOA_OK) {
        SFX(track_store)(tr, t, x, p);
    }
    return st;
}

/*
 * The measurement update of the predicted state x and packed covariance
 * c (the caller's scratch, updated in place) with the bearing b (its
 * planes' sines and cosines; b from make_bearing or make_bearing_dir +
 * dir_angles), the UAV position s, the variances va, ve, p2 (sigma_az^2,
 * sigma_el^2, pos_sigma^2) and the gate's threshold:
 *   planes a = [sa, -ca, 0], e = [se ca, se sa, -ce] (store_planes');
 *   r = p - s, ranges h^2 = max(|r_xy|^2, MIN_COS2 |r|^2), d^2 = |r|^2
 *   (MSD-WLS's plane_scales, from the predicted position);
 *   innovations -ea, -ee with ea = a . r, ee = e . r (the emitter is on
 *   both planes: the pseudo-measurements are 0);
 *   R = diag(qa, qe), qa = va h^2 + p2, qe = ve d^2 + p2;
 *   H = [a^T 0; e^T 0]; S = H P H^T + R (2x2, factored as L D L^T with
 *   both pivots checked > 0), nis = y^T S^-1 y against the gate;
 *   K = P H^T S^-1, x = x + K y,
 *   P = (I - K H) P (I - K H)^T + K R K^T (Joseph form), as
 *   B = P - K (H P), then B (I - K H)^T + K R K^T on the upper triangle.
 * H's zero velocity columns: H P is P's first three columns combined
 * (pha, phe), B (I - K H)^T = B - (B H^T) K^T needs B's first three
 * columns (ba, be).  B is not stored: its entry (i, j) is formed where it
 * is used, from P (i, j), which the loop below overwrites only after
 * that (first ba, be for every row from the old P; then row by row the
 * new upper triangle, each entry from its own old value): the same
 * expressions, the same bits, and no 6x6 scratch.
 * *nis is set once S is formed (AOA_OK or AOA_ERR_GATED).  The
 * positive-definiteness check is the caller's (track_update_run), after
 * this function returned: AOA_NOINLINE keeps this frame (the gain and its
 * parts) and track_pd's from being on the stack at once.
 */
static AOA_NOINLINE aoa_status SFX(track_measure)(T x[6], T c[21], const T s[3],
                                     const SFX(bearing) *bb, T va, T ve,
                                     T p2, T gate, T *nis)
{
    const T a0 = bb->sa, a1 = -bb->ca;
    const T e0 = bb->se * bb->ca, e1 = bb->se * bb->sa, e2 = -bb->ce;
    const T dx = x[0] - s[0];
    const T dy = x[1] - s[1];
    const T dz = x[2] - s[2];
    T h2 = dx * dx + dy * dy;
    const T d2 = h2 + dz * dz;
    const T floor2 = MIN_COS2 * d2;
    T qa, qe, ea, ee, s00, s01, s11, l, d1, u, g, i00, i01, i11;
    T pha[6], phe[6], k0[6], k1[6], ba[6], be[6];
    int i, j;
    if (h2 < floor2) {
        h2 = floor2; /* straight above/below: cap the azimuth weight */
    }
    qa = va * h2;
    qe = ve * d2;
    qa = qa + p2;
    qe = qe + p2;
    if (!SFX(both_finite)(qa, qe)) {
        return AOA_ERR_OVERFLOW;
    }
    if (!(d2 > LIT(0.0))) {
        return AOA_ERR_DEGENERATE; /* the emitter on the UAV */
    }
    ea = a0 * dx + a1 * dy;
    ee = (e0 * dx + e1 * dy) + e2 * dz;
    TRACK_UNROLL(6)
    for (i = 0; i < 6; ++i) {
        pha[i] = SFX(pk)(c, i, 0) * a0 + SFX(pk)(c, i, 1) * a1;
        phe[i] = (SFX(pk)(c, i, 0) * e0 + SFX(pk)(c, i, 1) * e1) +
                 SFX(pk)(c, i, 2) * e2;
    }
    s00 = (a0 * pha[0] + a1 * pha[1]) + qa;
    s01 = a0 * phe[0] + a1 * phe[1];
    s11 = ((e0 * phe[0] + e1 * phe[1]) + e2 * phe[2]) + qe;
    if (!(s00 > LIT(0.0))) {
        return AOA_ERR_ILL_CONDITIONED;
    }
    l = s01 / s00;
    d1 = s11 - l * s01;
    if (!(d1 > LIT(0.0))) {
        return AOA_ERR_ILL_CONDITIONED;
    }
    u = ee - l * ea;
    g = (ea * ea) / s00 + (u * u) / d1;
    if (!SFX(finite)(g)) {
        return AOA_ERR_OVERFLOW;
    }
    if (nis != NULL) {
        *nis = g;
    }
    if (g > gate) {
        return AOA_ERR_GATED;
    }
    i00 = LIT(1.0) / s00 + (l * l) / d1;
    i01 = -(l / d1);
    i11 = LIT(1.0) / d1;
    TRACK_UNROLL(6)
    for (i = 0; i < 6; ++i) {
        k0[i] = pha[i] * i00 + phe[i] * i01;
        k1[i] = pha[i] * i01 + phe[i] * i11;
    }
    TRACK_UNROLL(6)
    for (i = 0; i < 6; ++i) { /* B's first three columns, from the old P */
        const T b0 = SFX(pk)(c, i, 0) - (k0[i] * pha[0] + k1[i] * phe[0]);
        const T b1 = SFX(pk)(c, i, 1) - (k0[i] * pha[1] + k1[i] * phe[1]);
        const T b2 = SFX(pk)(c, i, 2) - (k0[i] * pha[2] + k1[i] * phe[2]);
        ba[i] = b0 * a0 + b1 * a1;
        be[i] = (b0 * e0 + b1 * e1) + b2 * e2;
    }
    TRACK_UNROLL(6)
    for (i = 0; i < 6; ++i) {
        x[i] = x[i] - (k0[i] * ea + k1[i] * ee);
        if (!SFX(finite)(x[i])) {
            return AOA_ERR_OVERFLOW;
        }
    }
    TRACK_UNROLL(6)
    for (i = 0; i < 6; ++i) {
        T *ci = &c[SFX(tri36)[7 * i] - i]; /* ci[j] = P(i, j), j >= i */
        const T kq0 = k0[i] * qa, kq1 = k1[i] * qe;
        TRACK_UNROLL(6)
        for (j = i; j < 6; ++j) {
            const T bij = ci[j] - (k0[i] * pha[j] + k1[i] * phe[j]);
            ci[j] = (bij - (k0[j] * ba[i] + k1[j] * be[i])) +
                    (kq0 * k0[j] + kq1 * k1[j]);
        }
    }
    return AOA_OK;
}

/* The update of both entry points, once the bearing is built (st: its
 * status).  Checks in the documented order, then the work on scratch
 * copies of the state and covariance, written to the track last. */
static aoa_status SFX(track_update_run)(TRACK *tr, T t, const T pos[3],
                                        const SFX(bearing) *b, aoa_status st,
                                        const T sigma[2], T pos_sigma,
                                        T *nis)
{
    T x[6], p[21];
    T va = LIT(1.0), ve = LIT(1.0), p2;
    if (nis != NULL) {
        *nis = NAN_T;
    }
    if (st == AOA_OK && !SFX(finite)(t)) {
        st = AOA_ERR_NONFINITE;
    }
    if (st == AOA_OK && (!SFX(trk_square_ok)(sigma[0], &va) ||
                         !SFX(trk_square_ok)(sigma[1], &ve) ||
                         !SFX(trk_pos_sigma_ok)(pos_sigma))) {
        st = AOA_ERR_SIGMA;
    }
    if (st != AOA_OK) {
        return st;
    }
    p2 = pos_sigma * pos_sigma;
    st = SFX(track_advance)(tr, t, x, p);
    if (st == AOA_OK) {
        st = SFX(track_measure)(x, p, pos, b, va, ve, p2, tr->gate, nis);
    }
    if (st == AOA_OK) {
        st = SFX(track_pd)(p);
    }
    if (st == AOA_OK) {
        SFX(track_store)(tr, t, x, p);
    } else if (st != AOA_ERR_GATED && nis != NULL) {
        *nis = NAN_T;
    }
    return st;
}

aoa_status SFX(aoa_track_update)(TRACK *tr, T t, const T pos[3], T az, T el,
                                 const T sigma[2], T pos_sigma, T *nis)
{
    SFX(bearing) b;
    aoa_status st;
    if (tr == NULL || pos == NULL || sigma == NULL) {
        if (nis != NULL) {
            *nis = NAN_T;
        }
        return AOA_ERR_NULL;
    }
    st = SFX(track_check)(tr);
    if (st == AOA_OK) {
        /* the UAV is its own origin: rel = 0 (finite pos), and the
         * bearing's checks as aoa_add's (NaN/inf, then angle range) */
        st = SFX(make_bearing)(pos, pos, az, el, &b);
    }
    return SFX(track_update_run)(tr, t, pos, &b, st, sigma, pos_sigma, nis);
}

aoa_status SFX(aoa_track_update_dir)(TRACK *tr, T t, const T pos[3],
                                     const T dir[3], const T sigma[2],
                                     T pos_sigma, T *nis)
{
    /* every field set below before any is read (dir_angles reads b.d
     * only), by assignments: an initialiser of the whole struct is a
     * memset call on the Cortex-M4 (54 instructions per update) */
    SFX(bearing) b;
    aoa_status st;
    if (tr == NULL || pos == NULL || dir == NULL || sigma == NULL) {
        if (nis != NULL) {
            *nis = NAN_T;
        }
        return AOA_ERR_NULL;
    }
    b.sa = LIT(0.0);
    b.ca = LIT(0.0);
    b.se = LIT(0.0);
    b.ce = LIT(0.0);
    b.rel[0] = LIT(0.0);
    b.rel[1] = LIT(0.0);
    b.rel[2] = LIT(0.0);
    b.d[0] = LIT(0.0);
    b.d[1] = LIT(0.0);
    b.d[2] = LIT(0.0);
    b.t = LIT(0.0);
    st = SFX(track_check)(tr);
    if (st == AOA_OK) {
        /* make_bearing_dir's unit vector and checks (the UAV its own
         * origin: rel = 0), then the planes' sines and cosines */
        const T n2 = SFX(norm2)(dir);
        const T n = SQRT(n2);
        int k;
        for (k = 0; k < 3; ++k) {
            if (!SFX(finite)(pos[k]) || !SFX(finite)(dir[k])) {
                st = AOA_ERR_NONFINITE;
            }
        }
        if (st == AOA_OK && !SFX(normal_ok)(n2)) {
            st = AOA_ERR_DIRECTION;
        }
        b.d[0] = dir[0] / n;
        b.d[1] = dir[1] / n;
        b.d[2] = dir[2] / n;
        if (st == AOA_OK) {
            SFX(dir_angles)(&b);
        }
    }
    return SFX(track_update_run)(tr, t, pos, &b, st, sigma, pos_sigma, nis);
}
