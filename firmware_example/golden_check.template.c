/*
 * The golden check of one precision, written once (included twice by
 * golden.c, the way the core instantiates its own templates).  Needs
 * T, SFX(name) (name##_f32 / _f64), UBITS (uint32_t / uint64_t), NBITS,
 * PREC ("f32" / "f64"), TO_BITS / FROM_BITS (print.c's converters), and
 * golden.c's CMP and mismatch().
 */

/* Inputs of the case under test, unpacked from bits (static: no big
 * stack frames, as on a flight controller). */
static T SFX(pos)[AOA_MAX_UAVS][3], SFX(az)[AOA_MAX_UAVS], SFX(el)[AOA_MAX_UAVS];
static SFX(aoa_state) SFX(work);

static int SFX(run)(const SFX(golden_case) *c)
{
    const UBITS(*u)[5] = &SFX(golden_uav)[c->uav];
    T init[3], pos[3];
    const T *ip = c->has_init ? init : NULL;
    SFX(aoa_cis_result) r;
    int st, ok = 1, k;
    unsigned i;

    for (i = 0; i < c->m; ++i) {
        for (k = 0; k < 3; ++k) {
            SFX(pos)[i][k] = FROM_BITS(u[i][k]);
        }
        SFX(az)[i] = FROM_BITS(u[i][3]);
        SFX(el)[i] = FROM_BITS(u[i][4]);
    }
    for (k = 0; k < 3; ++k) {
        init[k] = FROM_BITS(c->init[k]);
    }
    if (c->estimator == GOLDEN_MSD_LS) {
        st = SFX(aoa_msd_ls)((const T(*)[3])SFX(pos), SFX(az), SFX(el), c->m, pos);
        CMP(ok, c->id, PREC, "status", st, c->status, 0);
        for (k = 0; k < 3; ++k) {
            CMP(ok, c->id, PREC, "position", TO_BITS(pos[k]),
                c->position[k], NBITS);
        }
        if (st == AOA_OK) { /* incremental form: same bits */
            SFX(aoa_reset)(&SFX(work));
            for (i = 0; i < c->m; ++i) {
                SFX(aoa_add)(&SFX(work), SFX(pos)[i], SFX(az)[i], SFX(el)[i]);
            }
            st = SFX(aoa_solve_msd_ls)(&SFX(work), pos);
            CMP(ok, c->id, PREC, "incremental status", st, c->status, 0);
            for (k = 0; k < 3; ++k) {
                CMP(ok, c->id, PREC, "incremental position",
                    TO_BITS(pos[k]), c->position[k], NBITS);
            }
        }
        return ok;
    }
    st = SFX(aoa_cis)((const T(*)[3])SFX(pos), SFX(az), SFX(el), c->m,
                     c->iterations, ip, &SFX(work), &r);
    CMP(ok, c->id, PREC, "status", st, c->status, 0);
    for (k = 0; k < 3; ++k) {
        CMP(ok, c->id, PREC, "position", TO_BITS(r.position[k]),
            c->position[k], NBITS);
    }
    CMP(ok, c->id, PREC, "radius", TO_BITS(r.radius), c->radius, NBITS);
    CMP(ok, c->id, PREC, "sigma2_paper", TO_BITS(r.sigma2_paper),
        c->sigma2_paper, NBITS);
    CMP(ok, c->id, PREC, "sigma2", TO_BITS(r.sigma2), c->sigma2, NBITS);
    if (st == AOA_OK) { /* the state SFX(aoa_cis) filled: solve again */
        st = SFX(aoa_solve_cis)(&SFX(work), c->iterations, ip, &r);
        CMP(ok, c->id, PREC, "incremental status", st, c->status, 0);
        CMP(ok, c->id, PREC, "incremental radius", TO_BITS(r.radius),
            c->radius, NBITS);
        CMP(ok, c->id, PREC, "incremental sigma2", TO_BITS(r.sigma2),
            c->sigma2, NBITS);
    }
    return ok;
}

/* MSD-WLS: one-shot with the static work state, then the incremental API
 * on it again (reset first). */
static int SFX(run_wls)(const SFX(golden_case) *c)
{
    const UBITS(*u)[5] = &SFX(golden_uav)[c->uav];
    T sigma[2];
    const T *sp = c->has_init ? sigma : NULL;
    SFX(aoa_msd_wls_result) r;
    int st, ok = 1, k, pass;
    unsigned i;

    for (i = 0; i < c->m; ++i) {
        for (k = 0; k < 3; ++k) {
            SFX(pos)[i][k] = FROM_BITS(u[i][k]);
        }
        SFX(az)[i] = FROM_BITS(u[i][3]);
        SFX(el)[i] = FROM_BITS(u[i][4]);
    }
    sigma[0] = FROM_BITS(c->sigma[0]);
    sigma[1] = FROM_BITS(c->sigma[1]);
    for (pass = 0; pass < 2; ++pass) {
        const char *what_st = pass ? "incremental status" : "status";
        if (pass == 0) {
            st = SFX(aoa_msd_wls)((const T(*)[3])SFX(pos), SFX(az), SFX(el), c->m,
                                 c->iterations, sp, &SFX(work), &r);
        } else {
            st = SFX(aoa_reset)(&SFX(work));
            for (i = 0; st == AOA_OK && i < c->m; ++i) {
                st = SFX(aoa_add)(&SFX(work), SFX(pos)[i], SFX(az)[i], SFX(el)[i]);
            }
            if (st != AOA_OK) { /* the first failing UAV decides */
                CMP(ok, c->id, PREC, "incremental add status", st,
                    c->status, 0);
                break;
            }
            st = SFX(aoa_solve_msd_wls)(&SFX(work), c->iterations, sp, &r);
        }
        CMP(ok, c->id, PREC, what_st, st, c->status, 0);
        for (k = 0; k < 3; ++k) {
            CMP(ok, c->id, PREC, pass ? "incremental position" : "position",
                TO_BITS(r.position[k]), c->position[k], NBITS);
        }
        for (k = 0; k < 6; ++k) {
            CMP(ok, c->id, PREC,
                pass ? "incremental covariance" : "covariance",
                TO_BITS(r.covariance[k]), c->covariance[k], NBITS);
        }
        CMP(ok, c->id, PREC, pass ? "incremental sigma2" : "sigma2",
            TO_BITS(r.sigma2), c->sigma2, NBITS);
    }
    return ok;
}

