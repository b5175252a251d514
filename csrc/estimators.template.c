/*
 * MSD-LS and CIS, written once for both precisions.
 *
 * This file is not compiled on its own: aoa_f32.c and aoa_f64.c define
 *   T          the real type (float / double)
 *   SFX(name)  name##_f32 / name##_f64
 *   LIT(x)     a literal of type T (x##f / x)
 *   SQRT       sqrtf / sqrt (IEEE-754 correctly rounded: same bits anywhere)
 *   SINCOS     aoa_sincos_f32 / aoa_sincos_f64
 *   RCOND_MIN, AZ_LIMIT, HALF_PI, NAN_T
 *   STATE, CIS_RESULT   the public struct types
 * and then #include this file.
 *
 * OPERATION ORDER IS PART OF THE CONTRACT.  pyaoa/reference.py repeats every
 * expression below in the same order and association, so any change here
 * must be made there too (the bit-for-bit tests will say so).  Sums run
 * sequentially over the planes in the order
 *   azimuth plane of UAV 0, elevation plane of UAV 0, azimuth plane of UAV 1...
 * and each `x = x + y` below is one IEEE operation.
 */

/* One UAV's two planes, relative to the state's origin. */
typedef struct {
    T rel[3]; /* position minus origin */
    T an[2];  /* azimuth-plane unit normal (its z component is 0) */
    T ab;     /* azimuth-plane offset: an . rel */
    T en[3];  /* elevation-plane unit normal */
    T eb;     /* elevation-plane offset: en . rel */
} SFX(uav);

/* NaN-fill a position, so a caller ignoring the status cannot use it. */
static void SFX(nan3)(T out[3])
{
    if (out != NULL) {
        out[0] = NAN_T;
        out[1] = NAN_T;
        out[2] = NAN_T;
    }
}

static int SFX(finite)(T x)
{
    return x - x == LIT(0.0); /* false for NaN and +-inf */
}

static T SFX(absval)(T x)
{
    return x < LIT(0.0) ? -x : x;
}

/*
 * Validate one bearing and build its planes.
 *   a_az = [sin az, -cos az, 0],           b_az = a_az . rel
 *   a_el = [sin el cos az, sin el sin az, -cos el], b_el = a_el . rel
 * (the paper's a_thetai .. b_phii, with rel = u_m - origin).
 */
static aoa_status SFX(make_uav)(const T origin[3], const T pos[3], T az, T el,
                                SFX(uav) *u)
{
    T sa, ca, se, ce;
    if (!SFX(finite)(pos[0]) || !SFX(finite)(pos[1]) ||
        !SFX(finite)(pos[2]) || !SFX(finite)(az) || !SFX(finite)(el)) {
        return AOA_ERR_NONFINITE;
    }
    if (SFX(absval)(az) > AZ_LIMIT || SFX(absval)(el) > HALF_PI) {
        return AOA_ERR_RANGE;
    }
    u->rel[0] = pos[0] - origin[0];
    u->rel[1] = pos[1] - origin[1];
    u->rel[2] = pos[2] - origin[2];
    SINCOS(az, &sa, &ca);
    SINCOS(el, &se, &ce);
    u->an[0] = sa;
    u->an[1] = -ca;
    u->ab = u->an[0] * u->rel[0] + u->an[1] * u->rel[1];
    u->en[0] = se * ca;
    u->en[1] = se * sa;
    u->en[2] = -ce;
    u->eb = (u->en[0] * u->rel[0] + u->en[1] * u->rel[1]) +
            u->en[2] * u->rel[2];
    if (!SFX(finite)(u->ab) || !SFX(finite)(u->eb)) {
        return AOA_ERR_OVERFLOW; /* |pos - origin| near the type's limit */
    }
    return AOA_OK;
}

/* N += a a^T and rhs += a b, azimuth plane then elevation plane.
 * N is stored as its upper triangle: xx xy xz yy yz zz.  The azimuth
 * normal has no z component, so its zero terms are not added. */
static void SFX(accumulate)(T nrm[6], T rhs[3], const SFX(uav) *u)
{
    const T *a = u->an;
    const T *e = u->en;
    nrm[0] = nrm[0] + a[0] * a[0];
    nrm[1] = nrm[1] + a[0] * a[1];
    nrm[3] = nrm[3] + a[1] * a[1];
    rhs[0] = rhs[0] + a[0] * u->ab;
    rhs[1] = rhs[1] + a[1] * u->ab;
    nrm[0] = nrm[0] + e[0] * e[0];
    nrm[1] = nrm[1] + e[0] * e[1];
    nrm[2] = nrm[2] + e[0] * e[2];
    nrm[3] = nrm[3] + e[1] * e[1];
    nrm[4] = nrm[4] + e[1] * e[2];
    nrm[5] = nrm[5] + e[2] * e[2];
    rhs[0] = rhs[0] + e[0] * u->eb;
    rhs[1] = rhs[1] + e[1] * u->eb;
    rhs[2] = rhs[2] + e[2] * u->eb;
}

/* Sum of squares of a symmetric 3x3 stored as 6: the squared Frobenius
 * norm. */
static T SFX(frob2)(const T s[6])
{
    const T diag = (s[0] * s[0] + s[3] * s[3]) + s[5] * s[5];
    const T off = (s[1] * s[1] + s[2] * s[2]) + s[4] * s[4];
    return diag + LIT(2.0) * off;
}

/*
 * Closed-form inverse of the symmetric normal matrix by cofactors, with a
 * conditioning test.  N is a sum of outer products of unit vectors, so its
 * entries are at most 2m and nothing here can overflow for m <= 65536.
 * rcond^2 = det^2 / (||N||_F^2 ||adj N||_F^2), formed as a product of two
 * quotients to stay in range.
 */
static aoa_status SFX(invert)(const T n[6], T inv[6])
{
    T c[6], det, rc2, id;
    c[0] = n[3] * n[5] - n[4] * n[4];
    c[1] = n[2] * n[4] - n[1] * n[5];
    c[2] = n[1] * n[4] - n[2] * n[3];
    c[3] = n[0] * n[5] - n[2] * n[2];
    c[4] = n[1] * n[2] - n[0] * n[4];
    c[5] = n[0] * n[3] - n[1] * n[1];
    det = (n[0] * c[0] + n[1] * c[1]) + n[2] * c[2];
    if (!(det > LIT(0.0))) { /* N is PSD: det <= 0 means rank < 3 */
        return AOA_ERR_ILL_CONDITIONED;
    }
    rc2 = (det / SFX(frob2)(n)) * (det / SFX(frob2)(c));
    if (!(rc2 >= RCOND_MIN * RCOND_MIN)) {
        return AOA_ERR_ILL_CONDITIONED;
    }
    id = LIT(1.0) / det;
    inv[0] = c[0] * id;
    inv[1] = c[1] * id;
    inv[2] = c[2] * id;
    inv[3] = c[3] * id;
    inv[4] = c[4] * id;
    inv[5] = c[5] * id;
    return AOA_OK;
}

/* x = S v for a symmetric S stored as 6. */
static void SFX(symv)(const T s[6], const T v[3], T x[3])
{
    x[0] = (s[0] * v[0] + s[1] * v[1]) + s[2] * v[2];
    x[1] = (s[1] * v[0] + s[3] * v[1]) + s[4] * v[2];
    x[2] = (s[2] * v[0] + s[4] * v[1]) + s[5] * v[2];
}

/* out = rel + origin, checked: a success never carries inf or NaN. */
static aoa_status SFX(to_world)(const T origin[3], const T rel[3], T out[3])
{
    int k;
    for (k = 0; k < 3; ++k) {
        out[k] = rel[k] + origin[k];
        if (!SFX(finite)(out[k])) {
            SFX(nan3)(out);
            return AOA_ERR_OVERFLOW;
        }
    }
    return AOA_OK;
}

/* MSD-LS from accumulated normal equations. */
static aoa_status SFX(msd_core)(const T origin[3], const T nrm[6],
                                const T rhs[3], T out[3])
{
    T inv[6], rel[3];
    aoa_status st = SFX(invert)(nrm, inv);
    if (st != AOA_OK) {
        SFX(nan3)(out);
        return st;
    }
    SFX(symv)(inv, rhs, rel);
    return SFX(to_world)(origin, rel, out);
}

/* ------------------------------------------------------------------ */

aoa_status SFX(aoa_reset)(STATE *s)
{
    int k;
    if (s == NULL) {
        return AOA_ERR_NULL;
    }
    s->m = 0;
    for (k = 0; k < 3; ++k) {
        s->origin[k] = LIT(0.0);
        s->rhs[k] = LIT(0.0);
    }
    for (k = 0; k < 6; ++k) {
        s->nrm[k] = LIT(0.0);
    }
    return AOA_OK;
}

aoa_status SFX(aoa_add)(STATE *s, const T pos[3], T az, T el)
{
    SFX(uav) u;
    aoa_status st;
    size_t i;
    if (s == NULL || pos == NULL) {
        return AOA_ERR_NULL;
    }
    if (s->m >= AOA_MAX_UAVS) {
        return AOA_ERR_TOO_MANY;
    }
    /* The first UAV defines the origin; build into locals, commit last,
     * so a rejected bearing leaves the state exactly as it was. */
    st = SFX(make_uav)(s->m == 0 ? pos : s->origin, pos, az, el, &u);
    if (st != AOA_OK) {
        return st;
    }
    if (s->m == 0) {
        s->origin[0] = pos[0];
        s->origin[1] = pos[1];
        s->origin[2] = pos[2];
    }
    i = s->m;
    s->rel[i][0] = u.rel[0];
    s->rel[i][1] = u.rel[1];
    s->rel[i][2] = u.rel[2];
    s->az_n[i][0] = u.an[0];
    s->az_n[i][1] = u.an[1];
    s->az_b[i] = u.ab;
    s->el_n[i][0] = u.en[0];
    s->el_n[i][1] = u.en[1];
    s->el_n[i][2] = u.en[2];
    s->el_b[i] = u.eb;
    SFX(accumulate)(s->nrm, s->rhs, &u);
    s->m = i + 1u;
    return AOA_OK;
}

aoa_status SFX(aoa_solve_msd_ls)(const STATE *s, T out[3])
{
    if (s == NULL || out == NULL) {
        SFX(nan3)(out);
        return AOA_ERR_NULL;
    }
    if (s->m < AOA_MIN_UAVS) {
        SFX(nan3)(out);
        return AOA_ERR_TOO_FEW;
    }
    return SFX(msd_core)(s->origin, s->nrm, s->rhs, out);
}

/* Signed unit step as T: +1, -1, or 0 at exactly 0 (the paper's e/|e|,
 * which is undefined at 0; 0 drops that plane from the sum). */
static T SFX(sign)(T e)
{
    return (T)(e > LIT(0.0)) - (T)(e < LIT(0.0));
}

/* Signed distances of u to UAV i's azimuth and elevation planes:
 * a . u - b, the one residual formula every estimator uses. */
static inline void SFX(residuals)(const STATE *s, size_t i, const T u[3],
                                  T *ea, T *ee)
{
    const T *a = s->az_n[i];
    const T *e = s->el_n[i];
    *ea = (a[0] * u[0] + a[1] * u[1]) - s->az_b[i];
    *ee = ((e[0] * u[0] + e[1] * u[1]) + e[2] * u[2]) - s->el_b[i];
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

static void SFX(cis_nan)(CIS_RESULT *out)
{
    if (out != NULL) {
        SFX(nan3)(out->position);
        out->radius = NAN_T;
        out->sigma2_paper = NAN_T;
        out->sigma2 = NAN_T;
    }
}

aoa_status SFX(aoa_solve_cis)(const STATE *s, unsigned iterations,
                              const T init[3], CIS_RESULT *out)
{
    T inv[6], u[3], ls[3];
    unsigned k;
    aoa_status st, ranges;
    if (s == NULL || out == NULL) {
        SFX(cis_nan)(out);
        return AOA_ERR_NULL;
    }
    st = s->m < AOA_MIN_UAVS            ? AOA_ERR_TOO_FEW
         : iterations > AOA_MAX_ITERATIONS ? AOA_ERR_ITERATIONS
         : AOA_OK;
    if (st == AOA_OK && init != NULL &&
        (!SFX(finite)(init[0]) || !SFX(finite)(init[1]) ||
         !SFX(finite)(init[2]))) {
        st = AOA_ERR_NONFINITE;
    }
    if (st == AOA_OK) {
        st = SFX(invert)(s->nrm, inv); /* once, for every iteration */
    }
    if (st != AOA_OK) {
        SFX(cis_nan)(out);
        return st;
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
    if (st != AOA_OK) {
        SFX(cis_nan)(out);
    }
    return st;
}

/* ------------------------------------------------------------------ */
/* One-shot forms.                                                    */

/* Checks shared by the one-shot forms, in the documented order. */
static aoa_status SFX(check_arrays)(const T (*pos)[3], const T *az,
                                    const T *el, size_t m)
{
    if (pos == NULL || az == NULL || el == NULL) {
        return AOA_ERR_NULL;
    }
    if (m < AOA_MIN_UAVS) {
        return AOA_ERR_TOO_FEW;
    }
    if (m > AOA_MAX_UAVS) {
        return AOA_ERR_TOO_MANY;
    }
    return AOA_OK;
}

aoa_status SFX(aoa_msd_ls)(const T pos[][3], const T az[], const T el[],
                           size_t m, T out[3])
{
    T nrm[6] = {LIT(0.0), LIT(0.0), LIT(0.0), LIT(0.0), LIT(0.0), LIT(0.0)};
    T rhs[3] = {LIT(0.0), LIT(0.0), LIT(0.0)};
    SFX(uav) u;
    size_t i;
    aoa_status st = SFX(check_arrays)(pos, az, el, m);
    if (st == AOA_OK && out == NULL) {
        st = AOA_ERR_NULL;
    }
    for (i = 0; st == AOA_OK && i < m; ++i) {
        st = SFX(make_uav)(pos[0], pos[i], az[i], el[i], &u);
        if (st == AOA_OK) {
            SFX(accumulate)(nrm, rhs, &u);
        }
    }
    if (st != AOA_OK) {
        SFX(nan3)(out);
        return st;
    }
    return SFX(msd_core)(pos[0], nrm, rhs, out);
}

/* The one-shot forms that need a state: check the arrays, then reset and
 * add every UAV (the first failing one decides the status). */
static aoa_status SFX(fill_state)(const T (*pos)[3], const T *az,
                                  const T *el, size_t m, STATE *work,
                                  const void *out)
{
    size_t i;
    aoa_status st = SFX(check_arrays)(pos, az, el, m);
    if (st == AOA_OK && (work == NULL || out == NULL)) {
        st = AOA_ERR_NULL;
    }
    if (st == AOA_OK) {
        st = SFX(aoa_reset)(work);
    }
    for (i = 0; st == AOA_OK && i < m; ++i) {
        st = SFX(aoa_add)(work, pos[i], az[i], el[i]);
    }
    return st;
}

aoa_status SFX(aoa_cis)(const T pos[][3], const T az[], const T el[],
                        size_t m, unsigned iterations, const T init[3],
                        STATE *work, CIS_RESULT *out)
{
    const aoa_status st = SFX(fill_state)(pos, az, el, m, work, out);
    if (st != AOA_OK) {
        SFX(cis_nan)(out);
        return st;
    }
    return SFX(aoa_solve_cis)(work, iterations, init, out);
}
