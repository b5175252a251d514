/*
 * The estimation state (aoa_reset_*, aoa_add_*) and the checks and filling
 * that the one-shot entry points share, written once for both precisions.
 *
 * Not compiled on its own: the estimator templates include it (include
 * guard: one copy per translation unit).  Includes planes.template.c.
 * Needs T, SFX, LIT, STATE from the instantiating file (and what
 * planes.template.c needs).  Defines no macro of its own (except its
 * include guard).
 */
#ifndef AOA_STATE_TEMPLATE_C
#define AOA_STATE_TEMPLATE_C

#if !defined(T) || !defined(SFX) || !defined(LIT) || !defined(STATE)
#error "state.template.c needs T, SFX, LIT and STATE"
#endif

#include "planes.template.c"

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
    SFX(add_planes)(s->nrm, s->rhs, u.an, u.an, u.ab, u.en, u.en, u.eb);
    s->m = i + 1u;
    return AOA_OK;
}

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

#endif /* AOA_STATE_TEMPLATE_C */
