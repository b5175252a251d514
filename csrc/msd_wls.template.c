/* SPDX-License-Identifier: MIT */
/*
 * MSD-WLS: MSD-LS reweighted by each plane's expected error, written once
 * for both precisions: from a state and one-shot.
 *
 * Not compiled on its own: aoa_f32.c / aoa_f64.c include it.  Includes
 * state.template.c (which includes planes.template.c).  Needs T, SFX, LIT,
 * NAN_T, STATE, WLS_RESULT, MIN_COS2, NORMAL_MIN, UNIT_ROUNDOFF from the instantiating
 * file (and what those two need).  Defines no macro of its own.
 *
 * Why it works: a bearing error n moves a plane through UAV m by about
 * n * (range), so the plane distances have variances sigma_az^2 h_m^2
 * (azimuth plane, h = horizontal range) and sigma_el^2 d_m^2 (elevation
 * plane, d = 3-D range).  Weighting by their inverses makes the 3x3 normal
 * equations the Gauss-Markov (BLUE) solution of the linearised problem,
 * whose covariance is the inverse weighted normal matrix: to first order
 * the Cramer-Rao bound.  Ranges come from the previous estimate.
 *
 * OPERATION ORDER IS PART OF THE CONTRACT (pyaoa/reference/_wls.py mirrors it;
 * see planes.template.c).
 */
#if !defined(T) || !defined(SFX) || !defined(LIT) || !defined(NAN_T) ||   \
    !defined(STATE) || !defined(WLS_RESULT) || !defined(MIN_COS2) ||       \
    !defined(NORMAL_MIN) || !defined(UNIT_ROUNDOFF)
#error "msd_wls.template.c needs T, SFX, LIT, NAN_T, STATE, WLS_RESULT, MIN_COS2, NORMAL_MIN and UNIT_ROUNDOFF"
#endif

#include "planes.template.c"
#include "state.template.c"

/* (The helpers below are always inlined: each entry point then gets its
 * own copy with the noise it passes known at compile time, so MSD-WLS with
 * one sigma pair pays nothing for the per-UAV, position-sigma and
 * exclusion branches it does not take; out of line they cost it ~40 % of
 * its Cortex-M4 instructions and 170 bytes of stack.) */

/* What weights the planes: the angle variances, either one pair for every
 * UAV (va, ve; sig NULL) or per UAV (sig[i] = {sigma_az, sigma_el}, squared
 * where used: no per-UAV storage), the UAVs' position sigmas (psig, NULL:
 * exact positions) and the UAVs left out of the fit (skip, NULL: none;
 * FDE's exclusions). */
typedef struct {
    T va, ve;
    const T (*sig)[2];
    const T *psig;
    const unsigned char *skip;
} SFX(noise);

/* UAV i is left out of the fit (FDE). */
static AOA_ALWAYS_INLINE int SFX(skipped)(const SFX(noise) *nz, size_t i)
{
    return nz->skip != NULL && nz->skip[i] != 0u;
}

/* a and b, each >= 0 or NaN, both finite: exactly when a - b is (|a - b|
 * <= max(a, b) cannot overflow; inf - x is infinite, inf - inf and NaN
 * are NaN).  One subtraction and one test where two tests would cost ~4
 * Cortex-M4F instructions a UAV more (a sum could overflow falsely). */
static AOA_ALWAYS_INLINE int SFX(both_finite)(T a, T b)
{
    return SFX(finite)(a - b);
}

/* Squared error scales of UAV i's two planes seen from u (relative):
 * qa = va * max(h^2, MIN_COS2 d^2) + s^2, qe = ve * d^2 + s^2, with s the
 * UAV's position sigma (a position error of s moves each plane by about s,
 * independently for the two planes: their normals are orthogonal; the
 * term is not added, not even as 0, without position sigmas).
 * AOA_ERR_OVERFLOW when d^2, qa or qe is beyond the type (a large sigma
 * times a large range: that plane's weight would round to 0, and with
 * every weight 0 or NaN the normal matrix to "ill-conditioned"; checked
 * first, so NaN is OVERFLOW too); AOA_ERR_DEGENERATE when u is on the UAV
 * (d^2 = 0, or squares below the type's range): its weight would be
 * infinite.  With ea not NULL also the plane residuals at u,
 * ea = a . (u - rel), ee = e . (u - rel) (the residual a . u - b with b =
 * a . rel, formed from the differences the ranges use).
 * (inline: called per UAV in every pass; out of line it costs ~35 Cortex-M4
 * instructions a call.) */
static AOA_ALWAYS_INLINE aoa_status SFX(plane_scales)(const STATE *s, size_t i,
                                           const T u[3],
                                           const SFX(noise) *nz, T *qa,
                                           T *qe, T *ea, T *ee)
{
    const T dx = u[0] - s->uav[i].rel[0];
    const T dy = u[1] - s->uav[i].rel[1];
    const T dz = u[2] - s->uav[i].rel[2];
    T h2 = dx * dx + dy * dy;
    const T d2 = h2 + dz * dz;
    const T floor2 = MIN_COS2 * d2;
    T va = nz->va, ve = nz->ve;
    if (h2 < floor2) {
        h2 = floor2; /* straight above/below: cap the azimuth weight */
    }
    if (nz->sig != NULL) {
        va = nz->sig[i][0] * nz->sig[i][0];
        ve = nz->sig[i][1] * nz->sig[i][1];
    }
    *qa = va * h2;
    *qe = ve * d2;
    if (nz->psig != NULL) {
        const T p2 = nz->psig[i] * nz->psig[i];
        *qa = *qa + p2;
        *qe = *qe + p2;
    }
    /* d^2 infinite makes qe infinite (ve >= the smallest normal) */
    if (!SFX(both_finite)(*qa, *qe)) {
        return AOA_ERR_OVERFLOW;
    }
    if (!(d2 > LIT(0.0))) {
        return AOA_ERR_DEGENERATE;
    }
    if (ea != NULL) { /* a . (u - rel): no large b to cancel */
        const T *a = s->uav[i].az_n, *e = s->uav[i].el_n;
        *ea = a[0] * dx + a[1] * dy;
        *ee = (e[0] * dx + e[1] * dy) + e[2] * dz;
    }
    return AOA_OK;
}

/*
 * The one accumulation of a UAV's two planes into weighted normal
 * equations:  N += la a^T + le e^T,  rhs += la ab + le eb,
 * where la = w_a a and le = w_e e are the normals already multiplied by
 * their planes' weights (MSD-WLS passes the residuals at its weighting
 * point as ab, eb: rhs is then its g).  Azimuth plane, then elevation plane.  N is
 * stored as its upper triangle: xx xy xz yy yz zz.  The azimuth normal has
 * no z component, so its zero terms are not added.  rhs may be NULL (a
 * normal matrix alone, as the P = 0 sandwich needs); the rhs sums are
 * independent of N's, so skipping them changes no bit of N.  (The planes
 * have separate weights here, so the d d^T form of MSD-LS does not apply.)
 * (inline: on every UAV's path; out of line it costs a call per UAV.)
 */
static inline void SFX(add_planes)(T nrm[6], T rhs[3], const T la[2],
                                   const T a[2], T ab, const T le[3],
                                   const T e[3], T eb)
{
    nrm[0] = nrm[0] + la[0] * a[0];
    nrm[1] = nrm[1] + la[0] * a[1];
    nrm[3] = nrm[3] + la[1] * a[1];
    nrm[0] = nrm[0] + le[0] * e[0];
    nrm[1] = nrm[1] + le[0] * e[1];
    nrm[2] = nrm[2] + le[0] * e[2];
    nrm[3] = nrm[3] + le[1] * e[1];
    nrm[4] = nrm[4] + le[1] * e[2];
    nrm[5] = nrm[5] + le[2] * e[2];
    if (rhs != NULL) {
        rhs[0] = rhs[0] + la[0] * ab;
        rhs[1] = rhs[1] + la[1] * ab;
        rhs[0] = rhs[0] + le[0] * eb;
        rhs[1] = rhs[1] + le[1] * eb;
        rhs[2] = rhs[2] + le[2] * eb;
    }
}

/* la = wa a, le = we e: UAV i's plane normals times their weights. */
static inline void SFX(scale_normals)(const STATE *s, size_t i, T wa, T we,
                                      T la[2], T le[3])
{
    la[0] = wa * s->uav[i].az_n[0];
    la[1] = wa * s->uav[i].az_n[1];
    le[0] = we * s->uav[i].el_n[0];
    le[1] = we * s->uav[i].el_n[1];
    le[2] = we * s->uav[i].el_n[2];
}

/* The first UAV in the fit (0 unless FDE left it out; at least two
 * remain).  (A for loop with its bound: gcc turns an unbounded scan for
 * a zero byte into a call of strlen.) */
static AOA_ALWAYS_INLINE size_t SFX(first_in)(const STATE *s, const SFX(noise) *nz)
{
    size_t i;
    for (i = 0; i + 1u < s->m; ++i) {
        if (!SFX(skipped)(nz, i)) {
            break;
        }
    }
    return i;
}

/*
 * The weighted fit at a point u, with weights w_j = rho2 / q_j from u and
 * the plane residuals e_j = e_j(u) at u itself:
 *   N_w = sum_j w_j a_j a_j^T (upper triangle),  g = sum_j w_j a_j e_j,
 *   ss = sum_j w_j e_j^2,
 * where rho2 = qe of the first UAV in the fit keeps N_w of order m
 * whatever the scene's scale (the covariance is rescaled by rho2 at the
 * end).  The weighted solution is x = u - N_w^-1 g and, the residuals
 * being linear in x, its weighted residual sum is ss - g . N_w^-1 g
 * (wls_step): one pass over the UAVs gives both, and the sums are small
 * residuals around u, not ranges b_j whose rounding would dominate.
 */
typedef struct {
    T nw[6];
    T g[3];
    T ss;
    T rho2;
} SFX(wfit);

/* The sums of the weighted fit at u into *out (written only on success).
 * (The sums are locals, kept in registers through the loop.) */
static AOA_ALWAYS_INLINE aoa_status SFX(weighted_normal)(const STATE *s, const T u[3],
                                       const SFX(noise) *nz, SFX(wfit) *out)
{
    SFX(wfit) w;
    size_t i;
    int k;
    T qa, qe, ea, ee;
    aoa_status st;
    for (k = 0; k < 6; ++k) w.nw[k] = LIT(0.0);
    for (k = 0; k < 3; ++k) w.g[k] = LIT(0.0);
    w.ss = LIT(0.0);
    st = SFX(plane_scales)(s, SFX(first_in)(s, nz), u, nz, &qa, &qe, NULL,
                           NULL);
    if (st != AOA_OK) {
        return st;
    }
    w.rho2 = qe;
    for (i = 0; i < s->m; ++i) {
        T la[2], le[3], wa, we;
        if (SFX(skipped)(nz, i)) {
            continue;
        }
        st = SFX(plane_scales)(s, i, u, nz, &qa, &qe, &ea, &ee);
        if (st != AOA_OK) {
            return st;
        }
        wa = w.rho2 / qa;
        we = w.rho2 / qe;
        SFX(scale_normals)(s, i, wa, we, la, le);
        SFX(add_planes)(w.nw, w.g, la, s->uav[i].az_n, ea, le, s->uav[i].el_n, ee);
        w.ss = w.ss + (wa * ea) * ea;
        w.ss = w.ss + (we * ee) * ee;
    }
    *out = w;
    return AOA_OK;
}

/*
 * The weighted solution of the fit w at uw (iw = N_w^-1): x = uw - iw g
 * when x is not NULL (x may be uw), and its weighted residual sum
 * sum_j e_j(x)^2 / q_j = (ss - g . iw g) / rho2, returned.  The
 * difference is floored at ss times the unit roundoff, the rounding error
 * of the difference itself: an exact fit (noise-free bearings) then gives
 * the rounding level, never a negative sum (NaN passes through).
 */
static AOA_ALWAYS_INLINE T SFX(wls_step)(const T iw[6], const SFX(wfit) *w,
                                         const T uw[3], T x[3])
{
    T d[3], r, lo;
    int k;
    SFX(symv)(iw, w->g, d);
    if (x != NULL) {
        for (k = 0; k < 3; ++k) x[k] = uw[k] - d[k];
    }
    r = w->ss - ((d[0] * w->g[0] + d[1] * w->g[1]) + d[2] * w->g[2]);
    lo = w->ss * UNIT_ROUNDOFF; /* the subtraction's own rounding */
    if (r < lo) {
        r = lo;
    }
    return r / w->rho2;
}

/* Element (r, c) of a symmetric 3x3 stored as 6 is s6[SYM9[3 r + c]]. */
static const unsigned char SFX(sym9)[9] = {0, 1, 2, 1, 3, 4, 2, 4, 5};

/*
 * P = 0 keeps the MSD-LS position, whose covariance is not N_w^-1 but the
 * sandwich N^-1 (sum_j (q_j / rho2) a_j a_j^T) N^-1: unweighted normal
 * equations, planes of unequal error.  Written to cov6 (upper triangle),
 * still to be scaled like the weighted case.  inv: scratch, MSD-LS's
 * inverse is formed there again (it inverted at the start: the same bits;
 * not kept through the passes, whose stack is the firmware's worst case).
 */
static AOA_ALWAYS_INLINE aoa_status SFX(ls_sandwich)(const STATE *s,
                                   const T u[3], const SFX(noise) *nz,
                                   T rho2, T inv[6], T cov6[6])
{
    T mq[6] = {LIT(0.0), LIT(0.0), LIT(0.0), LIT(0.0), LIT(0.0), LIT(0.0)};
    const unsigned char *x = SFX(sym9);
    T t[3];
    T qa, qe;
    size_t i;
    int r, c;
    (void)SFX(ls_inverse)(s->m, s->dd, inv);
    for (i = 0; i < s->m; ++i) {
        T la[2], le[3];
        const aoa_status st =
            SFX(plane_scales)(s, i, u, nz, &qa, &qe, NULL, NULL);
        if (st != AOA_OK) {
            return st;
        }
        SFX(scale_normals)(s, i, qa / rho2, qe / rho2, la, le);
        SFX(add_planes)(mq, NULL, la, s->uav[i].az_n, LIT(0.0), le, s->uav[i].el_n,
                        LIT(0.0));
    }
    /* Full 3x3 products through the index table, one row of t = inv mq
     * at a time (no unpacked copies: little stack). */
    for (r = 0; r < 3; ++r) {
        for (c = 0; c < 3; ++c) {
            t[c] = (inv[x[3 * r]] * mq[x[c]] +
                    inv[x[3 * r + 1]] * mq[x[3 + c]]) +
                   inv[x[3 * r + 2]] * mq[x[6 + c]];
        }
        for (c = r; c < 3; ++c) { /* cov = t inv, upper triangle */
            cov6[r == 0 ? c : (r == 1 ? 2 + c : 5)] =
                (t[0] * inv[x[c]] + t[1] * inv[x[3 + c]]) +
                t[2] * inv[x[6 + c]];
        }
    }
    return AOA_OK;
}

/*
 * The covariance c (upper triangle) as a caller will factor it: AOA_OK only
 * if a float64 Cholesky of it (a float one converted to double) succeeds,
 * with room to spare.
 *   - a variance below 0: AOA_ERR_ILL_CONDITIONED (rounding won over a
 *     nearly singular geometry);
 *   - a variance below the smallest normal number of T, 0 included:
 *     AOA_ERR_DEGENERATE (the covariance underflowed: sigma2 = 0 from an
 *     exact fit, or a scene so small that its squares leave the type);
 *   - else the correlation matrix R = D^-1 C D^-1 (D = sqrt diag C), minus
 *     RCOND_MIN I, is factored as L D L^T in T; a pivot not > 0 is
 *     AOA_ERR_ILL_CONDITIONED (indefinite, or too close to singular).
 * Why a success is a proof: R has a unit diagonal, forming it costs a
 * relative error of 4 u per entry (u the unit roundoff of T), and the
 * factorisation's backward error is below 3 gamma_4 |L| D |L^T| <= 12 u;
 * so lambda_min(R) > RCOND_MIN - 25 u (8.5e-6 in float, 1e-10 in double),
 * far above the 3 gamma_4 = 1.3e-15 a double Cholesky needs (Higham,
 * "Accuracy and Stability of Numerical Algorithms", Thm 10.7; a float one
 * needs 7e-7: met too).  Scale-free: the margin is relative to the
 * variances, whatever the scene's size.  NaN fails every test.
 */
static aoa_status SFX(cov_check)(const T c[6])
{
    const T g = LIT(1.0) - RCOND_MIN;
    T s0, s1, s2, r01, r02, r12, l10, l20, d1, t, d2;
    if (c[0] < LIT(0.0) || c[3] < LIT(0.0) || c[5] < LIT(0.0)) {
        return AOA_ERR_ILL_CONDITIONED;
    }
    if (!(c[0] >= NORMAL_MIN) || !(c[3] >= NORMAL_MIN) ||
        !(c[5] >= NORMAL_MIN)) {
        return AOA_ERR_DEGENERATE;
    }
    s0 = SQRT(c[0]);
    s1 = SQRT(c[3]);
    s2 = SQRT(c[5]);
    r01 = (c[1] / s0) / s1;
    r02 = (c[2] / s0) / s2;
    r12 = (c[4] / s1) / s2;
    l10 = r01 / g;
    l20 = r02 / g;
    d1 = g - l10 * r01;
    if (!(d1 > LIT(0.0))) {
        return AOA_ERR_ILL_CONDITIONED;
    }
    t = r12 - l20 * r01;
    d2 = (g - l20 * r02) - (t / d1) * t;
    return d2 > LIT(0.0) ? AOA_OK : AOA_ERR_ILL_CONDITIONED;
}

/* NaN-fill every output (when out is not NULL) and return st. */
static aoa_status SFX(wls_fail)(WLS_RESULT *out, aoa_status st)
{
    int k;
    if (out != NULL) {
        SFX(nan3)(out->position);
        for (k = 0; k < 6; ++k) out->covariance[k] = NAN_T;
        out->sigma2 = NAN_T;
    }
    return st;
}

/* *sq = x^2; x is a valid sigma: > 0 with a square that is a normal
 * finite number of T (not NaN, and neither so small nor so large that the
 * square is subnormal, 0 or infinite). */
static int SFX(square_ok)(T x, T *sq)
{
    *sq = x * x;
    return x > LIT(0.0) && *sq >= NORMAL_MIN && SFX(finite)(*sq);
}

/* Validate the optional sigmas; va, ve = their squares (1 if unknown).
 * A sigma must be finite and > 0 and its square a normal number of T
 * (>= the smallest normal, finite): a subnormal square has lost digits
 * and would make the covariance underflow (AOA_ERR_DEGENERATE) although
 * nothing is wrong with the geometry; the check is once a call, not per
 * UAV. */
static aoa_status SFX(wls_variances)(const T sigma[2], T *va, T *ve)
{
    *va = LIT(1.0);
    *ve = LIT(1.0);
    if (sigma == NULL) {
        return AOA_OK;
    }
    return SFX(square_ok)(sigma[0], va) && SFX(square_ok)(sigma[1], ve)
               ? AOA_OK
               : AOA_ERR_SIGMA;
}

/* A position sigma is 0 (exact position) or a valid sigma (square_ok). */
static int SFX(pos_sigma_ok)(T ps)
{
    T p2;
    /* not > 0 but >= 0: +-0 (no == on floats: -Wfloat-equal) */
    return ps > LIT(0.0) ? SFX(square_ok)(ps, &p2) : ps >= LIT(0.0);
}

/* Validate per-UAV sigmas (NULL: unknown, then no position sigmas
 * either: an unknown angle scale cannot be added to a known length) and
 * position sigmas (0, or > 0 with a normal finite square, like the angle
 * sigmas; -0 counts as 0); fill the noise. */
static aoa_status SFX(uav_noise)(size_t m, const T sigma[][2],
                                 const T pos_sigma[], SFX(noise) *nz)
{
    size_t i;
    nz->va = LIT(1.0);
    nz->ve = LIT(1.0);
    nz->sig = sigma;
    nz->psig = pos_sigma;
    nz->skip = NULL;
    if (sigma == NULL) {
        return pos_sigma == NULL ? AOA_OK : AOA_ERR_SIGMA;
    }
    for (i = 0; i < m; ++i) {
        T va, ve;
        if (SFX(wls_variances)(sigma[i], &va, &ve) != AOA_OK) {
            return AOA_ERR_SIGMA;
        }
        if (pos_sigma != NULL && !SFX(pos_sigma_ok)(pos_sigma[i])) {
            return AOA_ERR_SIGMA;
        }
    }
    return AOA_OK;
}

/*
 * P reweighting passes from the start point u (relative; replaced by the
 * estimate): each pass builds the weighted fit at u (kept in uw, which
 * may be u itself when the caller needs no copy), inverts
 * it (w->nw -> iw) and, for the first P, steps to its solution (u).
 * P = 0 builds once and keeps u.  The last pass's fit is left in *w, the
 * weighted residual sum at its solution in *rss (for P = 0 the solution
 * is not u: the weighted step is taken only for this, since residuals at
 * the unweighted point would overstate sigma^2).
 */
static AOA_ALWAYS_INLINE aoa_status SFX(wls_iterate)(const STATE *s, unsigned passes,
                                   const SFX(noise) *nz, T u[3], T uw[3],
                                   SFX(wfit) *w, T iw[6], T *rss)
{
    const unsigned builds = passes > 0u ? passes : 1u;
    unsigned p;
    int k;
    aoa_status st;
    for (p = 0; p < builds; ++p) {
        for (k = 0; k < 3; ++k) uw[k] = u[k];
        st = SFX(weighted_normal)(s, uw, nz, w);
        if (st == AOA_OK) {
            st = SFX(invert)(w->nw, iw);
        }
        if (st != AOA_OK) {
            return st;
        }
        *rss = SFX(wls_step)(iw, w, uw, p < passes ? u : NULL);
    }
    return AOA_OK;
}

/* cov6 = f * iw, each finite (else AOA_ERR_OVERFLOW); iw may be cov6. */
static aoa_status SFX(scaled_cov)(T f, const T iw[6], T cov6[6])
{
    int k;
    for (k = 0; k < 6; ++k) {
        cov6[k] = f * iw[k];
        if (!SFX(finite)(cov6[k])) {
            return AOA_ERR_OVERFLOW;
        }
    }
    return AOA_OK;
}

/* The passes proper, once the inputs are checked. */
static AOA_ALWAYS_INLINE aoa_status SFX(wls_run)(const STATE *s, unsigned passes, int known,
                               const SFX(noise) *nz, WLS_RESULT *out)
{
    SFX(wfit) w;
    T u[3], iw[6], rss = LIT(0.0), s2, f;
    aoa_status st;
    /* MSD-LS, the first weighting point (its normal matrix and inverse in
     * w.nw and iw until the first pass overwrites them: less stack) */
    SFX(ls_normal)(s->m, s->dd, w.nw);
    st = SFX(invert)(w.nw, iw);
    if (st != AOA_OK) {
        return st;
    }
    SFX(symv)(iw, s->rhs, u);
    /* u is its own weighting point: the step replaces it in place, and at
     * P = 0, where the sandwich needs the weighting point, it stays. */
    st = SFX(wls_iterate)(s, passes, nz, u, u, &w, iw, &rss);
    if (st == AOA_OK && passes == 0u) {
        /* the covariance of the MSD-LS point itself, unscaled, in place */
        st = SFX(ls_sandwich)(s, u, nz, w.rho2, iw, out->covariance);
    }
    if (st != AOA_OK) {
        return st;
    }
    s2 = rss / ((T)(2u * s->m) - LIT(3.0));
    out->sigma2 = s2;
    f = known ? w.rho2 : s2 * w.rho2;
    st = SFX(scaled_cov)(f, passes == 0u ? out->covariance : iw,
                         out->covariance);
    if (st == AOA_OK && !SFX(finite)(s2)) {
        st = AOA_ERR_OVERFLOW;
    }
    if (st == AOA_OK) {
        /* A Kalman filter must receive a covariance it can factor. */
        st = SFX(cov_check)(out->covariance);
    }
    if (st != AOA_OK) {
        return st;
    }
    return SFX(to_world)(s->origin, u, out->position);
}

/* The checks every MSD-WLS entry point shares, after the caller's own
 * (st): pointers, state, UAV count, pass count. */
static aoa_status SFX(wls_checks)(aoa_status st, const STATE *s,
                                  unsigned passes, const void *out)
{
    if (st == AOA_OK && (s == NULL || out == NULL)) {
        st = AOA_ERR_NULL;
    }
    if (st == AOA_OK) {
        st = SFX(solvable)(s, passes > AOA_MAX_PASSES ? AOA_ERR_ITERATIONS
                                                     : AOA_OK);
    }
    return st;
}

/* MSD-WLS from a state, after the caller's own checks gave st (AOA_OK:
 * go on).  The one failure path of both entry points: on any error every
 * output is NaN. */
static aoa_status SFX(wls_solve)(aoa_status st, const STATE *s,
                                 unsigned passes, const T sigma[2],
                                 WLS_RESULT *out)
{
    SFX(noise) nz = {LIT(1.0), LIT(1.0), NULL, NULL, NULL};
    st = SFX(wls_checks)(st, s, passes, out);
    if (st == AOA_OK) {
        st = SFX(wls_variances)(sigma, &nz.va, &nz.ve);
    }
    if (st == AOA_OK) {
        st = SFX(wls_run)(s, passes, sigma != NULL, &nz, out);
    }
    return st == AOA_OK ? st : SFX(wls_fail)(out, st);
}

/* The same with per-UAV sigmas and position sigmas. */
static aoa_status SFX(wls_uav_solve)(aoa_status st, const STATE *s,
                                     unsigned passes, const T sigma[][2],
                                     const T pos_sigma[], WLS_RESULT *out)
{
    SFX(noise) nz;
    st = SFX(wls_checks)(st, s, passes, out);
    if (st == AOA_OK) {
        st = SFX(uav_noise)(s->m, sigma, pos_sigma, &nz);
    }
    if (st == AOA_OK) {
        st = SFX(wls_run)(s, passes, sigma != NULL, &nz, out);
    }
    return st == AOA_OK ? st : SFX(wls_fail)(out, st);
}

aoa_status SFX(aoa_solve_msd_wls)(const STATE *s, unsigned passes,
                                  const T sigma[2], WLS_RESULT *out)
{
    return SFX(wls_solve)(AOA_OK, s, passes, sigma, out);
}

aoa_status SFX(aoa_msd_wls_sized)(const T pos[][3], const T az[], const T el[],
                                  size_t m, unsigned passes, const T sigma[2],
                                  STATE *work, WLS_RESULT *out, size_t capacity,
                                  size_t size)
{
    return SFX(wls_solve)(SFX(fill_state)(pos, az, el, m, work, out, capacity, size),
                          work, passes, sigma, out);
}

aoa_status SFX(aoa_solve_msd_wls_uav)(const STATE *s, unsigned passes,
                                      const T sigma[][2],
                                      const T pos_sigma[], WLS_RESULT *out)
{
    return SFX(wls_uav_solve)(AOA_OK, s, passes, sigma, pos_sigma, out);
}

aoa_status SFX(aoa_msd_wls_uav_sized)(const T pos[][3], const T az[],
                                      const T el[], size_t m, unsigned passes,
                                      const T sigma[][2], const T pos_sigma[],
                                      STATE *work, WLS_RESULT *out,
                                      size_t capacity, size_t size)
{
    return SFX(wls_uav_solve)(
        SFX(fill_state)(pos, az, el, m, work, out, capacity, size), work,
        passes, sigma, pos_sigma, out);
}
