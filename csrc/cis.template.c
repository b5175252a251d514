/* SPDX-License-Identifier: MIT */
/*
 * CIS (the centre of the "inscribed sphere" of the bearing planes, K
 * fixed-point iterations, with the radius and noise estimates), written
 * once for both precisions: from a state and one-shot.
 *
 * Not compiled on its own: aoa_f32.c / aoa_f64.c include it.  Includes
 * state.template.c (which includes planes.template.c).  Needs T, SFX, LIT,
 * SQRT, HALF_PI, NAN_T, STATE, CIS_RESULT from the instantiating file (and
 * what those two need).  Defines no macro of its own.
 *
 * OPERATION ORDER IS PART OF THE CONTRACT (pyaoa/reference.py mirrors it;
 * see planes.template.c).
 */
#if !defined(T) || !defined(SFX) || !defined(LIT) || !defined(SQRT) ||    \
    !defined(HALF_PI) || !defined(NAN_T) || !defined(STATE) ||             \
    !defined(CIS_RESULT)
#error "cis.template.c needs T, SFX, LIT, SQRT, HALF_PI, NAN_T, STATE and CIS_RESULT"
#endif

#include "planes.template.c"
#include "state.template.c"

/* Signed unit step as T: +1, -1, or 0 at exactly 0 (the paper's e/|e|,
 * which is undefined at 0; 0 drops that plane from the sum). */
static T SFX(sign)(T e)
{
    return (T)(e > LIT(0.0)) - (T)(e < LIT(0.0));
}

/* One CIS step: r = mean |a.u - b| over the 2m planes, and
 * u <- N^-1 (rhs + r * sum a sign(a.u - b)). */
static void SFX(cis_step)(const STATE *s, const T inv[6], T u[3])
{
    T sum = LIT(0.0), g[3] = {LIT(0.0), LIT(0.0), LIT(0.0)}, r, v[3];
    size_t i;
    for (i = 0; i < s->m; ++i) {
        const T *a = s->az_n[i];
        const T *e = s->el_n[i];
        T ea, ee, sa, se;
        SFX(residuals)(s, i, u, &ea, &ee);
        sa = SFX(sign)(ea);
        se = SFX(sign)(ee);
        sum = sum + SFX(absval)(ea);
        g[0] = g[0] + a[0] * sa;
        g[1] = g[1] + a[1] * sa;
        sum = sum + SFX(absval)(ee);
        g[0] = g[0] + e[0] * se;
        g[1] = g[1] + e[1] * se;
        g[2] = g[2] + e[2] * se;
    }
    r = sum / (T)(2u * s->m);
    v[0] = s->rhs[0] + r * g[0];
    v[1] = s->rhs[1] + r * g[1];
    v[2] = s->rhs[2] + r * g[2];
    SFX(symv)(inv, v, u);
}

/* Squared distance from UAV i to u (relative coordinates). */
static T SFX(dist2)(const STATE *s, size_t i, const T u[3])
{
    const T dx = u[0] - s->rel[i][0];
    const T dy = u[1] - s->rel[i][1];
    const T dz = u[2] - s->rel[i][2];
    return (dx * dx + dy * dy) + dz * dz;
}

/* sum_j |a_j . u - b_j| over UAV i's two planes, added to *sum. */
static void SFX(abs_residuals)(const STATE *s, size_t i, const T u[3], T *sum)
{
    T ea, ee;
    SFX(residuals)(s, i, u, &ea, &ee);
    *sum = *sum + SFX(absval)(ea);
    *sum = *sum + SFX(absval)(ee);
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
 */
static aoa_status SFX(cis_finish)(const STATE *s, const T u[3],
                                  const T v[3], CIS_RESULT *out)
{
    T su = LIT(0.0), sv = LIT(0.0), d1 = LIT(0.0), d2 = LIT(0.0);
    T q, twom;
    size_t i;
    for (i = 0; i < s->m; ++i) {
        const T c = SFX(absval)(s->el_n[i][2]); /* |cos el| */
        SFX(abs_residuals)(s, i, u, &su);
        SFX(abs_residuals)(s, i, v, &sv);
        d2 = d2 + SFX(dist2)(s, i, u) * (c * c + LIT(1.0));
        d1 = d1 + SQRT(SFX(dist2)(s, i, v)) * (c + LIT(1.0));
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
    T inv[6], u[3], ls[3];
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
    for (k = 0; k < iterations; ++k) {
        SFX(cis_step)(s, inv, u);
    }
    ranges = SFX(cis_finish)(s, u, ls, out);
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
