/* SPDX-License-Identifier: MIT */
/*
 * The entry points that take direction vectors instead of angles,
 * written once for both precisions: aoa_add_dir and the one-shot
 * aoa_msd_ls_dir, aoa_cis_dir, aoa_msd_wls_dir.  Each is its angle twin
 * with the bearing built by make_bearing_dir (bearing_dir.template.c): the
 * same state, the same solves, the same checks and their order, with
 * AOA_ERR_DIRECTION where the twin has AOA_ERR_RANGE.
 *
 * Not compiled on its own: aoa_f32.c / aoa_f64.c include it after the
 * estimator templates, whose static solves it calls.  Needs T, SFX, STATE,
 * CIS_RESULT, WLS_RESULT from the instantiating file.  Defines no macro of
 * its own.
 */
#if !defined(T) || !defined(SFX) || !defined(STATE) ||                     \
    !defined(CIS_RESULT) || !defined(WLS_RESULT)
#error "dir.template.c needs T, SFX, STATE, CIS_RESULT and WLS_RESULT"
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

/* capacity, size: the caller's AOA_MAX_UAVS and sizeof(STATE) (the
 * aoa_cis_dir_* / aoa_msd_wls_dir_* macros of aoa3d.h), as for aoa_init. */
aoa_status SFX(aoa_cis_dir_sized)(const T pos[][3], const T dir[][3],
                                  size_t m, unsigned iterations,
                                  const T init[3], STATE *work,
                                  CIS_RESULT *out, size_t capacity,
                                  size_t size)
{
    return SFX(cis_solve)(
        SFX(fill_state_dir)(pos, dir, m, work, out, capacity, size), work,
        iterations, init, out);
}

aoa_status SFX(aoa_msd_wls_dir_sized)(const T pos[][3], const T dir[][3],
                                      size_t m, unsigned passes,
                                      const T sigma[2], STATE *work,
                                      WLS_RESULT *out, size_t capacity,
                                      size_t size)
{
    return SFX(wls_solve)(
        SFX(fill_state_dir)(pos, dir, m, work, out, capacity, size), work,
        passes, sigma, out);
}
