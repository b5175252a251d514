/*
 * MSD-LS (the least sum of squared distances to the 2M bearing planes),
 * written once for both precisions: from a state and one-shot.
 *
 * Not compiled on its own: aoa_f32.c / aoa_f64.c include it.  Includes
 * state.template.c (which includes planes.template.c).  Needs T, SFX, LIT,
 * STATE from the instantiating file (and what those two need).  Defines no
 * macro of its own.
 *
 * OPERATION ORDER IS PART OF THE CONTRACT (pyaoa/reference.py mirrors it;
 * see planes.template.c).
 */
#if !defined(T) || !defined(SFX) || !defined(LIT) || !defined(STATE)
#error "msd_ls.template.c needs T, SFX, LIT and STATE"
#endif

#include "planes.template.c"
#include "state.template.c"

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

/* No state needed: the normal equations are summed on the fly, in the
 * order aoa_add would sum them (same bits). */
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
            SFX(add_planes)(nrm, rhs, u.an, u.an, u.ab, u.en, u.en, u.eb);
        }
    }
    if (st != AOA_OK) {
        SFX(nan3)(out);
        return st;
    }
    return SFX(msd_core)(pos[0], nrm, rhs, out);
}
