/* SPDX-License-Identifier: MIT */
/*
 * The entry points that take direction vectors instead of angles,
 * written once for both precisions: aoa_add_dir and the one-shot
 * aoa_msd_ls_dir, aoa_cis_dir, aoa_msd_wls_dir, aoa_msd_wls_uav_dir and
 * aoa_fde_dir.  Each is its angle twin
 * with the bearing built by make_bearing_dir (bearing_dir.template.c): the
 * same state, the same solves, the same checks and their order, with
 * AOA_ERR_DIRECTION where the twin has AOA_ERR_RANGE.
 *
 * Not compiled on its own: aoa_f32.c / aoa_f64.c include it after the
 * estimator templates (msd_wls and fde included), whose static solves it
 * calls.  Needs T, SFX, STATE
 * from the instantiating file (the result types it names by SFX, as the
 * header does).  Its one macro, DIR_SIZED, is undefined at the end.
 */
#if !defined(T) || !defined(SFX) || !defined(STATE)
#error "dir.template.c needs T, SFX and STATE"
#endif

#ifndef AOA_STATE_TEMPLATE_C
#error "include dir.template.c after msd_ls, cis and msd_wls.template.c"
#endif

aoa_status SFX(aoa_add_dir)(STATE *s, const T pos[3], const T dir[3])
{
    return SFX(add_one)(s, pos, NULL, NULL, dir);
}

aoa_status SFX(aoa_msd_ls_dir)(const T pos[][3], const T dir[][3], size_t m,
                               T out[3])
{
    return SFX(msd_oneshot)(pos, NULL, NULL, dir, m, out);
}

/* aoa_cis_dir_sized and aoa_msd_wls_dir_sized, written once: the angle
 * form's solve (cis_solve, wls_solve) from the state filled by the
 * directions, into the estimator's result type aoa_<est>_result.  count
 * names its count option (iterations, passes), arg[n] its extra input
 * (init[3], sigma[2]), as in the header; capacity, size: the caller's
 * AOA_MAX_UAVS and sizeof(STATE) (the aoa_cis_dir_* / aoa_msd_wls_dir_*
 * macros of aoa3d.h), as for aoa_init. */
#define DIR_SIZED(est, solve, count, arg, n)                                \
    aoa_status SFX(aoa_##est##_dir_sized)(                                 \
        const T pos[][3], const T dir[][3], size_t m,                       \
        unsigned count, /* NOLINT(bugprone-macro-parentheses): a name */    \
        const T arg[n], STATE *work, SFX(aoa_##est##_result) *out,          \
        size_t capacity, size_t size)                                       \
    {                                                                       \
        return SFX(solve)(                                                  \
            SFX(fill_state_dir)(pos, dir, m, work, out, capacity, size),    \
            work, count, arg, out);                                         \
    }

DIR_SIZED(cis, cis_solve, iterations, init, 3)
DIR_SIZED(msd_wls, wls_solve, passes, sigma, 2)

#undef DIR_SIZED

/* The per-UAV forms take two per-UAV arrays (and FDE its test options),
 * too many for DIR_SIZED: written out, the same one line each. */
aoa_status SFX(aoa_msd_wls_uav_dir_sized)(const T pos[][3], const T dir[][3],
                                          size_t m, unsigned passes,
                                          const T sigma[][2],
                                          const T pos_sigma[], STATE *work,
                                          WLS_RESULT *out, size_t capacity,
                                          size_t size)
{
    return SFX(wls_uav_solve)(
        SFX(fill_state_dir)(pos, dir, m, work, out, capacity, size), work,
        passes, sigma, pos_sigma, out);
}

aoa_status SFX(aoa_fde_dir_sized)(const T pos[][3], const T dir[][3],
                                  size_t m, unsigned passes,
                                  const T sigma[][2], const T pos_sigma[],
                                  unsigned max_exclusions, T pfa,
                                  STATE *work, FDE_RESULT *out,
                                  size_t capacity, size_t size)
{
    /* capacity first: every later failure writes out->excluded */
    aoa_status st = SFX(fde_capacity)(capacity, size);
    if (st == AOA_OK) {
        st = SFX(fill_state_dir)(pos, dir, m, work, out, capacity, size);
    }
    return SFX(fde_solve)(st, work, passes, sigma, pos_sigma,
                          max_exclusions, pfa, out);
}
