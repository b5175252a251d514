/*
 * The helpers every estimator shares, written once for both precisions:
 * the bearing planes (build), their normal equations (weighted
 * accumulation), the 3x3 symmetric solve (inverse with a conditioning
 * test) and the plane residuals.
 *
 * Not compiled on its own: each estimator template includes it (include
 * guard: one copy per translation unit).  Needs, from the instantiating
 * file (aoa_f32.c / aoa_f64.c):
 *   T          the real type (float / double)
 *   SFX(name)  name##_f32 / name##_f64
 *   LIT(x)     a literal of type T (x##f / x)
 *   SINCOS     aoa_sincos_f32 / aoa_sincos_f64
 *   RCOND_MIN, AZ_LIMIT, HALF_PI, NAN_T   the precision's limits
 *   STATE      the public state type
 * Defines no macro of its own (except its include guard).
 *
 * OPERATION ORDER IS PART OF THE CONTRACT.  pyaoa/reference.py repeats every
 * expression below in the same order and association, so any change here
 * must be made there too (the bit-for-bit tests will say so).  Sums run
 * sequentially over the planes in the order
 *   azimuth plane of UAV 0, elevation plane of UAV 0, azimuth plane of UAV 1...
 * and each `x = x + y` below is one IEEE operation.
 */
#ifndef AOA_PLANES_TEMPLATE_C
#define AOA_PLANES_TEMPLATE_C

#if !defined(T) || !defined(SFX) || !defined(LIT) || !defined(SINCOS) ||   \
    !defined(RCOND_MIN) || !defined(AZ_LIMIT) || !defined(HALF_PI) ||      \
    !defined(NAN_T) || !defined(STATE)
#error "planes.template.c needs T, SFX, LIT, SINCOS, RCOND_MIN, AZ_LIMIT, HALF_PI, NAN_T and STATE"
#endif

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

/*
 * The one accumulation of a UAV's two planes into normal equations:
 *   N += la a^T + le e^T,  rhs += la ab + le eb,
 * where la = w_a a and le = w_e e are the normals already multiplied by
 * their planes' weights (the unweighted sums pass la = a, le = e: no
 * multiplication by 1 is spent).  Azimuth plane, then elevation plane.
 * N is stored as its upper triangle: xx xy xz yy yz zz.  The azimuth normal
 * has no z component, so its zero terms are not added.  rhs may be NULL
 * (a normal matrix alone, as the MSD-WLS P = 0 sandwich needs); the rhs
 * sums are independent of N's, so skipping them changes no bit of N.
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

#endif /* AOA_PLANES_TEMPLATE_C */
