/*
 * The golden check of one precision, written once and included twice by
 * golden_run.c (the way the core instantiates its own templates).  Needs
 * T, SFX(name) (name##_f32 / _f64), UBITS (uint32_t / uint64_t) and PREC
 * ("f32" / "f64"); golden_run.c's golden_compare() and golden_fail().
 *
 * The C side of the estimator table: one adapter SFX(call_<name>) per
 * estimator of GOLDEN_ESTIMATORS (generated from pyaoa/_estimators.py; a
 * direction twin <name>_dir uses <name>'s adapter, which takes the _dir
 * one-shot when in->dir is set).  It makes the one-shot call (solved ==
 * NULL) or the solve on a state filled by reset + add (solved != NULL) and
 * writes the outputs in golden order.  A new estimator adds its adapter here; the build fails until it
 * does.
 */
#ifndef SFX
#error "golden_run.template.c: define T, SFX, UBITS and PREC before including"
#endif

/* The inputs of the case under test, unpacked from bits (static: no big
 * stack frames, as on a flight controller). */
typedef struct {
    const T (*pos)[3];
    const T *az, *el;
    const T (*dir)[3]; /* the bearings of an estimator with directions,
                        * else NULL */
    size_t m;
    unsigned count;
    const T *extra; /* NULL when the case has no extra line */
} SFX(golden_in);

static T SFX(pos)[AOA_MAX_UAVS][3], SFX(az)[AOA_MAX_UAVS], SFX(el)[AOA_MAX_UAVS];
static T SFX(dir)[AOA_MAX_UAVS][3];
static T SFX(extra)[GOLDEN_MAX_EXTRA];
/* one-shot work state (garbage from the previous case) and solve state */
static SFX(aoa_state) SFX(work), SFX(state);

static T SFX(from_bits)(UBITS b)
{
    T x;
    memcpy(&x, &b, sizeof x);
    return x;
}

static uint64_t SFX(to_bits)(T x)
{
    UBITS b;
    memcpy(&b, &x, sizeof b);
    return (uint64_t)b;
}

static aoa_status SFX(call_msd_ls)(const SFX(golden_in) *in,
                                   SFX(aoa_state) *solved, T *out)
{
    return solved != NULL  ? SFX(aoa_solve_msd_ls)(solved, out)
           : in->dir != NULL ? SFX(aoa_msd_ls_dir)(in->pos, in->dir, in->m, out)
                             : SFX(aoa_msd_ls)(in->pos, in->az, in->el, in->m, out);
}

static aoa_status SFX(call_cis)(const SFX(golden_in) *in,
                                SFX(aoa_state) *solved, T *out)
{
    SFX(aoa_cis_result) r;
    aoa_status st;
    memset(&r, 0x5a, sizeof r); /* an output the core leaves unset shows */
    st = solved != NULL
             ? SFX(aoa_solve_cis)(solved, in->count, in->extra, &r)
         : in->dir != NULL
             ? SFX(aoa_cis_dir)(in->pos, in->dir, in->m, in->count, in->extra,
                                &SFX(work), &r)
             : SFX(aoa_cis)(in->pos, in->az, in->el, in->m, in->count,
                            in->extra, &SFX(work), &r);
    memcpy(out, r.position, sizeof r.position);
    out[3] = r.radius;
    out[4] = r.sigma2_paper;
    out[5] = r.sigma2;
    return st;
}

static aoa_status SFX(call_msd_wls)(const SFX(golden_in) *in,
                                    SFX(aoa_state) *solved, T *out)
{
    SFX(aoa_msd_wls_result) r;
    aoa_status st;
    memset(&r, 0x5a, sizeof r);
    st = solved != NULL
             ? SFX(aoa_solve_msd_wls)(solved, in->count, in->extra, &r)
         : in->dir != NULL
             ? SFX(aoa_msd_wls_dir)(in->pos, in->dir, in->m, in->count,
                                    in->extra, &SFX(work), &r)
             : SFX(aoa_msd_wls)(in->pos, in->az, in->el, in->m, in->count,
                                in->extra, &SFX(work), &r);
    memcpy(out, r.position, sizeof r.position);
    memcpy(out + 3, r.covariance, sizeof r.covariance);
    out[9] = r.sigma2;
    return st;
}

/* The golden forms' per-UAV inputs from the extra line (golden_forms.py):
 * UAV i gets sigma_az W[i % 4], sigma_el W[(i + 1) % 4] and position
 * sigma s W[(i + 2) % 4], W = {1, 2, 0.5, 4} (exact scalings); s = 0:
 * none.  Returns the position sigmas or NULL. */
static T SFX(uav_sig)[AOA_MAX_UAVS][2], SFX(uav_pos_sig)[AOA_MAX_UAVS];
static const T *SFX(uav_noise)(const SFX(golden_in) *in)
{
    static const T w[4] = {(T)1.0, (T)2.0, (T)0.5, (T)4.0};
    size_t i;
    for (i = 0; i < in->m; ++i) {
        SFX(uav_sig)[i][0] = in->extra[0] * w[i % 4u];
        SFX(uav_sig)[i][1] = in->extra[1] * w[(i + 1u) % 4u];
        SFX(uav_pos_sig)[i] = in->extra[2] * w[(i + 2u) % 4u];
    }
    return in->extra[2] == (T)0.0 ? NULL : SFX(uav_pos_sig);
}

static aoa_status SFX(call_msd_wls_uav)(const SFX(golden_in) *in,
                                        SFX(aoa_state) *solved, T *out)
{
    SFX(aoa_msd_wls_result) r;
    const T(*sig)[2] = NULL;
    const T *ps = NULL;
    aoa_status st;
    memset(&r, 0x5a, sizeof r);
    if (in->extra != NULL) {
        ps = SFX(uav_noise)(in);
        sig = (const T(*)[2])SFX(uav_sig);
    }
    st = solved != NULL
             ? SFX(aoa_solve_msd_wls_uav)(solved, in->count, sig, ps, &r)
         : in->dir != NULL
             ? SFX(aoa_msd_wls_uav_dir)(in->pos, in->dir, in->m, in->count,
                                        sig, ps, &SFX(work), &r)
             : SFX(aoa_msd_wls_uav)(in->pos, in->az, in->el, in->m,
                                    in->count, sig, ps, &SFX(work), &r);
    memcpy(out, r.position, sizeof r.position);
    memcpy(out + 3, r.covariance, sizeof r.covariance);
    out[9] = r.sigma2;
    return st;
}

static aoa_status SFX(call_fde)(const SFX(golden_in) *in,
                                SFX(aoa_state) *solved, T *out)
{
    static SFX(aoa_fde_result) r;
    const T *ps = SFX(uav_noise)(in);
    const T(*sig)[2] = (const T(*)[2])SFX(uav_sig);
    const unsigned e = (unsigned)in->extra[4];
    aoa_status st;
    size_t i;
    unsigned k = 0;
    memset(&r, 0x5a, sizeof r);
    st = solved != NULL
             ? SFX(aoa_solve_fde)(solved, in->count, sig, ps, e,
                                  in->extra[3], &r)
         : in->dir != NULL
             ? SFX(aoa_fde_dir)(in->pos, in->dir, in->m, in->count, sig, ps,
                                e, in->extra[3], &SFX(work), &r)
             : SFX(aoa_fde)(in->pos, in->az, in->el, in->m, in->count, sig,
                            ps, e, in->extra[3], &SFX(work), &r);
    memcpy(out, r.position, sizeof r.position);
    memcpy(out + 3, r.covariance, sizeof r.covariance);
    out[9] = r.statistic;
    out[10] = r.threshold;
    out[11] = (T)r.n_excluded;
    for (i = 0; i < AOA_FDE_MAX_EXCLUSIONS; ++i) {
        out[12 + i] = (T)-1.0;
    }
    for (i = 0; i < in->m && k < AOA_FDE_MAX_EXCLUSIONS; ++i) {
        if (r.excluded[i] != 0u) {
            out[12 + k++] = (T)i;
        }
    }
    return st;
}

/* The frames helper (golden_format.FRAMES): the extra line is q, mount,
 * has_mount; the one UAV line's bearing is the antenna-frame vector or
 * angles.  No state: the incremental pass (after the runner's add of that
 * bearing at the origin, which the cases keep valid or failing with the
 * same status) repeats the call. */
static aoa_status SFX(call_body_to_enu)(const SFX(golden_in) *in,
                                        SFX(aoa_state) *solved, T *out)
{
    (void)solved;
    if (in->extra == NULL || in->dir == NULL) {
        return AOA_ERR_NULL;
    }
    return SFX(aoa_body_to_enu)(in->extra,
                                in->extra[8] != (T)0.0 ? in->extra + 4 : NULL,
                                in->dir[0], out);
}

static aoa_status SFX(call_body_azel_to_enu)(const SFX(golden_in) *in,
                                             SFX(aoa_state) *solved, T *out)
{
    (void)solved;
    if (in->extra == NULL) {
        return AOA_ERR_NULL;
    }
    return SFX(aoa_body_azel_to_enu)(
        in->extra, in->extra[8] != (T)0.0 ? in->extra + 4 : NULL, in->az[0],
        in->el[0], out);
}

typedef aoa_status (*SFX(golden_call))(const SFX(golden_in) *,
                                       SFX(aoa_state) *, T *);
#define GOLDEN_CALL_ENTRY(name, adapter) SFX(call_##adapter),
static const SFX(golden_call) SFX(golden_calls)[GOLDEN_N_ESTIMATORS] = {
    GOLDEN_ESTIMATORS(GOLDEN_CALL_ENTRY)};
#undef GOLDEN_CALL_ENTRY

/* Status and every output value of one call against the case. */
static int SFX(check)(const golden_case *c, const char *api, aoa_status st,
                      const T *out)
{
    const UBITS *val = &SFX(golden_val)[c->out];
    uint64_t got[GOLDEN_MAX_OUT], want[GOLDEN_MAX_OUT];
    unsigned k;
    for (k = 0; k < golden_estimators[c->estimator].n_out; ++k) {
        got[k] = SFX(to_bits)(out[k]);
        want[k] = (uint64_t)val[k];
    }
    return golden_compare(c, PREC, api, (int)st, got, want);
}

/* One case through the one-shot call, then through reset + add per UAV +
 * solve (the first failing add decides the status).  1 if all matched. */
static int SFX(run_case)(const golden_case *c)
{
    const UBITS(*u)[6] = &SFX(golden_uav)[c->uav];
    const int dirs = golden_estimators[c->estimator].directions;
    const SFX(golden_call) call = SFX(golden_calls)[c->estimator];
    SFX(golden_in) in;
    T out[GOLDEN_MAX_OUT];
    aoa_status st;
    unsigned i, k;
    int ok;

    for (i = 0; i < c->m; ++i) {
        for (k = 0; k < 3; ++k) {
            SFX(pos)[i][k] = SFX(from_bits)(u[i][k]);
        }
        SFX(az)[i] = SFX(from_bits)(u[i][3]);
        SFX(el)[i] = SFX(from_bits)(u[i][4]);
        for (k = 0; k < 3; ++k) {
            SFX(dir)[i][k] = SFX(from_bits)(u[i][3 + k]);
        }
    }
    for (k = 0; c->has_extra && k < golden_estimators[c->estimator].n_extra;
         ++k) {
        SFX(extra)[k] = SFX(from_bits)(SFX(golden_val)[c->extra + k]);
    }
    in.pos = (const T(*)[3])SFX(pos);
    in.az = SFX(az);
    in.el = SFX(el);
    in.dir = dirs ? (const T(*)[3])SFX(dir) : NULL;
    in.m = c->m;
    in.count = (unsigned)c->count;
    in.extra = c->has_extra ? SFX(extra) : NULL;

    ok = SFX(check)(c, "one-shot", call(&in, NULL, out), out);
    st = SFX(aoa_reset)(&SFX(state));
    for (i = 0; st == AOA_OK && i < c->m; ++i) {
        st = dirs ? SFX(aoa_add_dir)(&SFX(state), SFX(pos)[i], SFX(dir)[i])
                  : SFX(aoa_add)(&SFX(state), SFX(pos)[i], SFX(az)[i],
                                 SFX(el)[i]);
    }
    if (st != AOA_OK) {
        return golden_compare(c, PREC, "incremental add", (int)st, NULL,
                              NULL) && ok;
    }
    return SFX(check)(c, "incremental", call(&in, &SFX(state), out), out) && ok;
}

static void SFX(run_all)(const golden_case *cases, unsigned n)
{
    unsigned i;
    for (i = 0; i < n; ++i) {
        golden_count(SFX(run_case)(&cases[i]));
    }
}

#undef T
#undef SFX
#undef UBITS
#undef PREC
