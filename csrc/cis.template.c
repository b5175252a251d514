/* SPDX-License-Identifier: MIT */
/*
 * CIS (the centre of the "inscribed sphere" of the bearing planes, K
 * fixed-point iterations, with the radius and noise estimates), written
 * once for both precisions: from a state and one-shot.
 *
 * Not compiled on its own: aoa_f32.c / aoa_f64.c include it.  Includes
 * state.template.c (which includes planes.template.c).  Needs T, SFX, LIT,
 * SQRT, FABS, HALF_PI, NAN_T, STATE, UAV, CIS_RESULT from the instantiating file (and
 * what those two need).  Defines no macro of its own.
 *
 * OPERATION ORDER IS PART OF THE CONTRACT (pyaoa/reference/_msd.py mirrors it;
 * see planes.template.c).
 */
#if !defined(T) || !defined(SFX) || !defined(LIT) || !defined(SQRT) ||    \
    !defined(FABS) || !defined(HALF_PI) || !defined(NAN_T) ||              \
    !defined(STATE) || !defined(UAV) || !defined(CIS_RESULT)
#error "cis.template.c needs T, SFX, LIT, SQRT, FABS, HALF_PI, NAN_T, STATE, UAV and CIS_RESULT"
#endif

#include "planes.template.c"
#include "state.template.c"

/*
 * One pass of CIS over the UAVs at u: the sum of |a.u - b| over the 2m
 * planes (returned) and g = sum a sign(a.u - b) (the paper's e/|e|, 0 at
 * exactly 0: that plane drops out).  sign(e) is not formed as a float:
 * e > 0 adds a and e to g and the sum, e < 0 subtracts them, and e = 0
 * skips the plane.  That is bit for bit g + a sign(e) and sum + |e|: a
 * multiply by +-1 is exact, x - y is x + (-y), and adding +-0 changes
 * nothing because neither accumulator can hold -0 (they start at +0, and
 * a rounded sum is -0 only when both terms are).  A NaN residual (an
 * iterate beyond the type's range) takes the subtracting branch, so the
 * sum turns NaN as sum + |e| would, and the result fails its finite check.
 * The plane data are read through running pointers, the sums stay in
 * locals: this loop is most of CIS's cost.
 */
/* One plane's share of a pass: residual e, normal n (k = 2 or 3
 * components) into sum and g0 .. g2 (locals of the caller: inlined). */
static AOA_ALWAYS_INLINE void SFX(cis_plane)(T e, const T *n, int k, T *sum,
                                             T *g0, T *g1, T *g2)
{
    if (e > LIT(0.0)) {
        *sum = *sum + e;
        *g0 = *g0 + n[0];
        *g1 = *g1 + n[1];
        if (k == 3) *g2 = *g2 + n[2];
    } else if (!(e >= LIT(0.0))) {
        *sum = *sum - e;
        *g0 = *g0 - n[0];
        *g1 = *g1 - n[1];
        if (k == 3) *g2 = *g2 - n[2];
    }
}

static T SFX(cis_pass)(const STATE *s, const T u[3], T g[3])
{
    const T u0 = u[0], u1 = u[1], u2 = u[2];
    const UAV *p = s->uav, *end = s->uav + s->m;
    T sum = LIT(0.0), g0 = LIT(0.0), g1 = LIT(0.0), g2 = LIT(0.0);
    for (; p != end; ++p) {
        SFX(cis_plane)((p->az_n[0] * u0 + p->az_n[1] * u1) - p->az_b,
                       p->az_n, 2, &sum, &g0, &g1, &g2);
        SFX(cis_plane)(((p->el_n[0] * u0 + p->el_n[1] * u1) +
                        p->el_n[2] * u2) - p->el_b,
                       p->el_n, 3, &sum, &g0, &g1, &g2);
    }
    g[0] = g0;
    g[1] = g1;
    g[2] = g2;
    return sum;
}

/* One CIS step from the pass's sums: r = sum / 2m, u <- N^-1 (rhs + r g). */
static void SFX(cis_update)(const STATE *s, const T inv[6], T sum,
                            const T g[3], T u[3])
{
    const T r = sum / (T)(2u * s->m);
    T v[3];
    v[0] = s->rhs[0] + r * g[0];
    v[1] = s->rhs[1] + r * g[1];
    v[2] = s->rhs[2] + r * g[2];
    SFX(symv_in)(inv, v, u);
}

/*
 * Radius and noise estimates, one pass over the UAVs.
 * At the CIS point u (the paper's quantities):
 *   S = sum_j |a_j.u - b_j| = 2 m r,  D2 = sum_m d_m^2 (cos^2 el_m + 1),
 *   sigma2_paper = S^2 / D2   (eq. `sigma2` as printed: 4 M^2 r^2 / D2).
 * At the MSD-LS point v (the consistent estimate): E|n| = sigma sqrt(2/pi)
 * and a plane's distance error is |n| times the range (horizontal range for
 * azimuth, 3-D range for elevation), so S_v ~ sigma sqrt(2/pi) D1_v with
 * D1_v = sum_m d_m (|cos el_m| + 1); hence
 *   sigma2 = (pi/2) (S_v / D1_v)^2 * 2m / (2m - 3),
 * the last factor for the three coordinates fitted to the same planes.
 * The least-squares point is used because CIS pulls the residuals toward
 * equal distances, which biases a moment estimate (docs/NOISE.md).
 * S_v comes in as sv (a cis_pass sum at v: the first iteration's when it
 * starts there, the same bits as summing it here).
 */
static aoa_status SFX(cis_finish)(const STATE *s, const T u[3],
                                  const T v[3], T sv, CIS_RESULT *out)
{
    const T u0 = u[0], u1 = u[1], u2 = u[2], v0 = v[0], v1 = v[1], v2 = v[2];
    const UAV *p = s->uav, *end = s->uav + s->m;
    T su = LIT(0.0), d1 = LIT(0.0), d2 = LIT(0.0);
    T q, twom;
    for (; p != end; ++p) {
        const T *a = p->az_n, *e = p->el_n, *r = p->rel;
        const T ea = (a[0] * u0 + a[1] * u1) - p->az_b;
        const T ee = ((e[0] * u0 + e[1] * u1) + e[2] * u2) - p->el_b;
        const T ux = u0 - r[0], uy = u1 - r[1], uz = u2 - r[2];
        const T vx = v0 - r[0], vy = v1 - r[1], vz = v2 - r[2];
        /* su + |e|: the bits of cis_pass's conditional add/subtract
         * (su is never -0, so |-0| = +0 adds nothing either way) in one
         * FABS instead of a compare and two conditional operations; |cos
         * el|^2 is e[2]^2, the same bits */
        su = su + FABS(ea);
        su = su + FABS(ee);
        d2 = d2 + ((ux * ux + uy * uy) + uz * uz) * (e[2] * e[2] + LIT(1.0));
        d1 = d1 + SQRT((vx * vx + vy * vy) + vz * vz) *
                      (FABS(e[2]) + LIT(1.0));
    }
    twom = (T)(2u * s->m);
    out->radius = su / twom;
    out->sigma2_paper = (su * su) / d2;
    q = sv / d1;
    out->sigma2 = ((HALF_PI * q) * q) * (twom / (twom - LIT(3.0)));
    /* An infinite range sum would make both estimates a finite, wrong 0;
     * a zero one (every UAV at the estimate, or squares that underflow)
     * leaves them undefined. */
    if (!SFX(finite)(d1) || !SFX(finite)(d2)) {
        return AOA_ERR_OVERFLOW;
    }
    if (!(d1 > LIT(0.0)) || !(d2 > LIT(0.0))) {
        return AOA_ERR_DEGENERATE;
    }
    return AOA_OK;
}

/* NaN-fill every output (when out is not NULL) and return st. */
static aoa_status SFX(cis_fail)(CIS_RESULT *out, aoa_status st)
{
    if (out != NULL) {
        SFX(nan3)(out->position);
        out->radius = NAN_T;
        out->sigma2_paper = NAN_T;
        out->sigma2 = NAN_T;
    }
    return st;
}

/* CIS from a state, after the caller's own checks gave st (AOA_OK: go
 * on).  The one failure path of both entry points: on any error every
 * output is NaN. */
static aoa_status SFX(cis_solve)(aoa_status st, const STATE *s,
                                 unsigned iterations, const T init[3],
                                 CIS_RESULT *out)
{
    T inv[6], u[3], ls[3], g[3], sv;
    unsigned k;
    aoa_status ranges;
    if (st == AOA_OK && (s == NULL || out == NULL)) {
        st = AOA_ERR_NULL;
    }
    if (st == AOA_OK) {
        st = SFX(solvable)(s, iterations > AOA_MAX_ITERATIONS
                                  ? AOA_ERR_ITERATIONS : AOA_OK);
    }
    if (st == AOA_OK && init != NULL &&
        (!SFX(finite)(init[0]) || !SFX(finite)(init[1]) ||
         !SFX(finite)(init[2]))) {
        st = AOA_ERR_NONFINITE;
    }
    if (st == AOA_OK) {
        st = SFX(ls_inverse)(s->m, s->dd, inv); /* once, for every iteration */
    }
    if (st != AOA_OK) {
        return SFX(cis_fail)(out, st);
    }
    SFX(symv)(inv, s->rhs, ls); /* MSD-LS */
    for (k = 0; k < 3u; ++k) {
        u[k] = init != NULL ? init[k] - s->origin[k] : ls[k];
    }
    /* S_v, the finish's residual sum at the MSD-LS point: the first pass's
     * sum when it starts there, else a pass of its own. */
    sv = LIT(0.0);
    for (k = 0; k < iterations; ++k) {
        const T sum = SFX(cis_pass)(s, u, g);
        if (k == 0u) {
            sv = sum;
        }
        SFX(cis_update)(s, inv, sum, g, u);
    }
    if (init != NULL || iterations == 0u) {
        sv = SFX(cis_pass)(s, ls, g);
    }
    ranges = SFX(cis_finish)(s, u, ls, sv, out);
    st = SFX(to_world)(s->origin, u, out->position);
    if (st == AOA_OK) {
        st = ranges;
    }
    if (st == AOA_OK &&
        (!SFX(finite)(out->radius) || !SFX(finite)(out->sigma2_paper) ||
         !SFX(finite)(out->sigma2))) {
        st = AOA_ERR_OVERFLOW; /* squared distances beyond the type */
    }
    return st == AOA_OK ? st : SFX(cis_fail)(out, st);
}

aoa_status SFX(aoa_solve_cis)(const STATE *s, unsigned iterations,
                              const T init[3], CIS_RESULT *out)
{
    return SFX(cis_solve)(AOA_OK, s, iterations, init, out);
}

aoa_status SFX(aoa_cis_sized)(const T pos[][3], const T az[], const T el[],
                              size_t m, unsigned iterations, const T init[3],
                              STATE *work, CIS_RESULT *out, size_t capacity,
                              size_t size)
{
    return SFX(cis_solve)(SFX(fill_state)(pos, az, el, m, work, out, capacity, size),
                          work, iterations, init, out);
}
