/*
 * The FDE target of the libFuzzer harness: aoa_fde_* (and, through the
 * identities, aoa_solve_fde_* and aoa_msd_wls_uav_*).  Included by
 * fuzz.template.c for FUZZ_TARGET_FDE, after its helpers.
 *
 * Inputs beyond the scene: P, per-UAV sigmas (NULL in a small share),
 * position sigmas (NULL or per UAV), max_exclusions (reaching past M - 2
 * and AOA_FDE_MAX_EXCLUSIONS), pfa (typical, edge or raw), and in scene
 * modes up to three bearings pushed 0.3 rad off (the exclusion paths).
 * Checked, besides the harness's usual promises:
 *  - the status of the documented check order (arrays, work/out NULL,
 *    UAVs, P > AOA_MAX_PASSES, sigma NULL, P = 0, max_exclusions, pfa,
 *    sigmas), then a solver-stage status;
 *  - AOA_OK: finite position, covariance with variances >= 0, statistic
 *    and threshold finite and >= 0, statistic <= threshold,
 *    n_excluded <= max_exclusions and equal to the flags set, no flag at
 *    or past M; an error: every float NaN, no exclusion;
 *  - one-shot == reset + add + aoa_solve_fde (every byte of the result);
 *  - no exclusion: position and covariance == aoa_msd_wls_uav's (bits).
 * With FUZZ_FDE_DIR (targets fde_dir_f32/_f64) the bearings are direction
 * vectors (fuzz_dirvec.part.c, from the same scene, faults included):
 * aoa_fde_dir_* against reset + aoa_add_dir + aoa_solve_fde_*, and
 * aoa_msd_wls_uav_dir_* against reset + aoa_add_dir +
 * aoa_solve_msd_wls_uav_* (status and bits).
 */
#ifdef FUZZ_FDE_DIR
#include "fuzz_dirvec.part.c"
#define FZF_ADD_SET (SET_ADD | B(AOA_ERR_DIRECTION))
#else
#define FZF_ADD_SET SET_ADD
#endif
#define FDE_RESULT SFX(aoa_fde_result)

#define SET_FDE_SOLVE (SET_WLS_SOLVE | B(AOA_ERR_UNTRUSTED))
#define SET_FDE                                                             \
    (SET_WLS | B(AOA_ERR_EXCLUSIONS) | B(AOA_ERR_PFA) | B(AOA_ERR_UNTRUSTED))

/* Per-UAV pairs {sigma_az, sigma_el} (n = 2) or position sigmas (n = 1):
 * NULL (byte bit 0 clear, for position sigmas; 1 in 16 for the angle
 * sigmas) or an exact heap block of m * n values. */
static T *fz_uav_vec(fz_src *s, int mode, size_t m, int n, double typical,
                     int rare_null)
{
    const uint8_t b = fz_u8(s);
    size_t i;
    T *v;
    if (rare_null ? (b & 15u) == 0u : (b & 1u) == 0u) return NULL;
    v = (T *)malloc(m * (size_t)n * sizeof(T) + 1u);
    if (v == NULL) abort();
    for (i = 0; i < m * (size_t)n; ++i) {
        v[i] = (mode >= FZ_SCENE && (b & 6u) != 0u)
                   ? (T)(typical * (1.0 + fz_unit(s)))
                   : fz_value(s, mode, typical);
    }
    return v;
}

static T fz_pfa(fz_src *s)
{
    static const double pick[] = {1e-3, 1e-2, 0.5, 1e-30, 0.999, 0.0, 1.0,
                                  -0.1, 1.5};
    const uint8_t b = fz_u8(s);
    if (b < 160u) return (T)pick[b % 3u];
    if (b < 240u) return (T)pick[b % 9u];
    return b < 248u ? (T)NAN : fz_raw(s);
}

/* Up to three bearings 0.3 rad off (scene modes): the exclusion paths. */
static void fz_faults(fz_src *s, fz_scene *sc, int mode)
{
    const unsigned nf = fz_u8(s) % 4u;
    unsigned k;
    if (mode < FZ_SCENE) return;
    for (k = 0; k < nf && k < sc->m; ++k) {
        sc->az[k] = sc->az[k] + (T)0.3;
        sc->el[k] = sc->el[k] - (T)0.3;
    }
}

/* A position sigma: 0 (either sign) or > 0 with a normal finite square. */
static int fz_pos_sigma_ok(T ps)
{
    const T p2 = ps * ps;
    return ps > (T)0.0 ? p2 >= T_MIN && fz_finite(p2) : ps >= (T)0.0;
}

static int fz_expect_fde_args(unsigned passes, const T *sigma,
                              const T *psig, unsigned e, T pfa, size_t m)
{
    size_t i;
    if (passes > AOA_MAX_PASSES) return AOA_ERR_ITERATIONS;
    if (sigma == NULL) return AOA_ERR_NULL;
    if (passes == 0u) return AOA_ERR_ITERATIONS;
    if (e > AOA_FDE_MAX_EXCLUSIONS || (size_t)e > m - AOA_MIN_UAVS) {
        return AOA_ERR_EXCLUSIONS;
    }
    if (!(pfa >= T_MIN && pfa < (T)1.0)) return AOA_ERR_PFA;
    for (i = 0; i < m; ++i) {
        if (fz_expect_sigma(&sigma[2u * i]) != FZ_SOLVE) return AOA_ERR_SIGMA;
        if (psig != NULL && !fz_pos_sigma_ok(psig[i])) {
            return AOA_ERR_SIGMA;
        }
    }
    return FZ_SOLVE;
}

static void fz_check_fde(const FDE_RESULT *r, int st, unsigned e, size_t m,
                         const char *fn)
{
    char what[96];
    unsigned n = 0;
    size_t i;
    fz_check_fit(r->position, r->covariance, st, fn);
    snprintf(what, sizeof what, "%s: statistic, threshold", fn);
    fz_check_values(&r->statistic, 2, st, what);
    for (i = 0; i < AOA_MAX_UAVS; ++i) {
        if (r->excluded[i] > 1u || (i >= m && r->excluded[i] != 0u)) {
            fz_fail("%s: excluded[%u] = %u (M = %u)", fn, (unsigned)i,
                    (unsigned)r->excluded[i], (unsigned)m);
        }
        n += r->excluded[i];
    }
    if (n != r->n_excluded || (st != AOA_OK && n != 0u) || n > e) {
        fz_fail("%s: %u flags, n_excluded %u, max_exclusions %u after %s",
                fn, n, r->n_excluded, e, aoa_status_name(st));
    }
    if (st == AOA_OK &&
        (r->covariance[0] < (T)0.0 || r->covariance[3] < (T)0.0 ||
         r->covariance[5] < (T)0.0 || r->statistic < (T)0.0 ||
         !(r->statistic <= r->threshold))) {
        fz_fail("%s: AOA_OK with a negative variance or statistic " T_FMT
                " > threshold " T_FMT, fn, (double)r->statistic,
                (double)r->threshold);
    }
}

/* Reset + add each UAV (as angles, or as vectors for the _dir form). */
static int fzf_build(STATE *w, const fz_scene *sc)
{
#ifdef FUZZ_FDE_DIR
    size_t i;
    int st = SFX(aoa_reset)(w);
    for (i = 0; st == AOA_OK && i < sc->m; ++i) {
        st = SFX(aoa_add_dir)(w, sc->pos[i], fzd_dir[i]);
    }
    return st;
#else
    return fz_build(w, sc);
#endif
}

/* The status the arrays decide (fz_expect_oneshot; per UAV the vector's
 * checks for the _dir form: NULL choices 2 and 3 are both the vectors). */
static int fzf_expect_oneshot(const fz_scene *sc, int nullc)
{
#ifdef FUZZ_FDE_DIR
    size_t i;
    int e = FZ_SOLVE;
    if (nullc != 0 || sc->m < AOA_MIN_UAVS || sc->m > AOA_MAX_UAVS) {
        return fz_expect_oneshot(sc, nullc);
    }
    for (i = 0; i < sc->m && e == FZ_SOLVE; ++i) e = fzd_expect_uav(sc, i);
    return e;
#else
    return fz_expect_oneshot(sc, nullc);
#endif
}

#ifdef FUZZ_FDE_DIR
/* aoa_msd_wls_uav_dir == reset + aoa_add_dir + aoa_solve_msd_wls_uav. */
static void fzf_wls_uav_dir(const fz_scene *sc, unsigned passes,
                            const T *sigma, const T *psig)
{
    WLS_RESULT *out = (WLS_RESULT *)fz_galloc(sizeof *out);
    WLS_RESULT *ref = (WLS_RESULT *)fz_galloc(sizeof *ref);
    const T(*sg)[2] = (const T(*)[2])sigma;
    int st, st2;
    memset(out, 0x5a, sizeof *out);
    st = SFX(aoa_msd_wls_uav_dir)((const T(*)[3])sc->pos,
                                  (const T(*)[3])fzd_dir, sc->m, passes, sg,
                                  psig, fz_work, out);
    fz_check_status(st, SET_WLS | FZF_ADD_SET, "aoa_msd_wls_uav_dir");
    fz_check_wls(out, st, "aoa_msd_wls_uav_dir");
    st2 = fzf_build(fz_work2, sc);
    if (st2 == AOA_OK) {
        st2 = SFX(aoa_solve_msd_wls_uav)(fz_work2, passes, sg, psig, ref);
    }
    if (st2 != st) {
        fz_fail("aoa_msd_wls_uav_dir gave %s, reset + add_dir + solve %s",
                aoa_status_name(st), aoa_status_name(st2));
    }
    if (st == AOA_OK) {
        fz_same_bits(out, ref, sizeof *out,
                     "aoa_msd_wls_uav_dir vs reset + add_dir + solve");
    }
    fz_gcheck(out, sizeof *out, "msd_wls_uav_dir out");
    fz_gfree(out);
    fz_gfree(ref);
}
#endif

/* The identities: one-shot == incremental; no exclusion == MSD-WLS. */
static void fz_fde_identities(const fz_scene *sc, const FDE_RESULT *out,
                              int st, unsigned passes, const T *sigma,
                              const T *psig, unsigned e, T pfa)
{
    FDE_RESULT *ref = (FDE_RESULT *)fz_galloc(sizeof *ref);
    WLS_RESULT *w = (WLS_RESULT *)fz_galloc(sizeof *w);
    const T(*sg)[2] = (const T(*)[2])sigma;
    int st2 = fzf_build(fz_work2, sc);
    if (st2 == AOA_OK) {
        st2 = SFX(aoa_solve_fde)(fz_work2, passes, sg, psig, e, pfa, ref);
    }
    if (st2 != st) {
        fz_fail("aoa_fde gave %s, reset + add + solve_fde gave %s",
                aoa_status_name(st), aoa_status_name(st2));
    }
    if (st == AOA_OK) { /* field by field: the f64 struct has padding */
        fz_same_bits(out->position, ref->position, 11u * sizeof(T),
                     "aoa_fde vs reset + add + aoa_solve_fde: floats");
        fz_same_bits(&out->n_excluded, &ref->n_excluded,
                     sizeof out->n_excluded + sizeof out->excluded,
                     "aoa_fde vs reset + add + aoa_solve_fde: exclusions");
    }
    if (st == AOA_OK && out->n_excluded == 0u) {
        if (SFX(aoa_solve_msd_wls_uav)(fz_work2, passes, sg, psig, w) !=
            AOA_OK) {
            fz_fail("FDE with no exclusion succeeded where MSD-WLS failed");
        }
        fz_same_bits(out->position, w->position, sizeof w->position,
                     "FDE (no exclusion) vs MSD-WLS position");
        fz_same_bits(out->covariance, w->covariance, sizeof w->covariance,
                     "FDE (no exclusion) vs MSD-WLS covariance");
    }
    fz_gcheck(fz_work2, sizeof(STATE), "reference work state");
    fz_gfree(ref);
    fz_gfree(w);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    const char *fn = "aoa_" FUZZ_NAME;
    fz_src src;
    fz_scene sc;
    int mode, nullc, st, expected;
    unsigned passes, e;
    T *sigma, *psig, pfa;
    FDE_RESULT *out;

    fz_src_init(&src, data, size);
    mode = (int)(fz_u8(&src) & 3u);
    nullc = fz_null_choice(&src);
    fz_scene_alloc(&sc, fz_count(&src));
    passes = fz_iterations(&src, AOA_MAX_PASSES);
    e = fz_u8(&src) % (AOA_FDE_MAX_EXCLUSIONS + 3u);
    pfa = fz_pfa(&src);
    sigma = fz_uav_vec(&src, mode, sc.m, 2, 0.01, 1);
    psig = fz_uav_vec(&src, mode, sc.m, 1, 0.5, 0);
    fz_scene_fill(&src, &sc, mode);
    fz_faults(&src, &sc, mode);
#ifdef FUZZ_FDE_DIR
    fzd_dir = (T(*)[3])malloc(sc.m > 0u ? sc.m * sizeof *fzd_dir : 1u);
    if (fzd_dir == NULL) abort();
    fzd_vectors(&src, &sc, mode);
#endif
    fz_dirty(fz_work, &src);
    if (fz_verbose) {
        fprintf(stderr, "[%s] mode %d, null %d, P %u, E %u, pfa " T_FMT "\n",
                FUZZ_NAME, mode, nullc, passes, e, (double)pfa);
        fz_dump_scene(&sc);
        fz_dump_vec("sigma", sigma, sigma ? 2 * (int)sc.m : 0);
        fz_dump_vec("pos_sigma", psig, psig ? (int)sc.m : 0);
    }
    expected = fzf_expect_oneshot(&sc, nullc);
    if (expected == FZ_SOLVE) {
        expected = fz_expect_fde_args(passes, sigma, psig, e, pfa, sc.m);
    }
    out = (FDE_RESULT *)fz_galloc(sizeof *out);
    memset(out, 0x5a, sizeof *out);
#ifdef FUZZ_FDE_DIR
    st = SFX(aoa_fde_dir)(nullc == 1 ? NULL : (const T(*)[3])sc.pos,
                          nullc == 2 || nullc == 3 ? NULL
                                                   : (const T(*)[3])fzd_dir,
                          sc.m, passes, (const T(*)[2])sigma, psig, e, pfa,
                          nullc == 4 ? NULL : fz_work,
                          nullc >= 5 ? NULL : out);
#else
    st = SFX(aoa_fde)(nullc == 1 ? NULL : (const T(*)[3])sc.pos,
                      nullc == 2 ? NULL : sc.az, nullc == 3 ? NULL : sc.el,
                      sc.m, passes, (const T(*)[2])sigma, psig, e, pfa,
                      nullc == 4 ? NULL : fz_work, nullc >= 5 ? NULL : out);
#endif
    VLOG("status %s, %u excluded\n", aoa_status_name(st),
         nullc < 5 ? out->n_excluded : 0u);
    fz_check_status(st, SET_FDE | FZF_ADD_SET, fn);
    fz_check_expected(st, expected, SET_FDE_SOLVE, fn);
    fz_gcheck(out, sizeof *out, "fde out");
    fz_gcheck(fz_work, sizeof(STATE), "fde work");
    if (nullc < 5) fz_check_fde(out, st, e, sc.m, fn);
    if (nullc == 0 && sc.m >= AOA_MIN_UAVS && sc.m <= AOA_MAX_UAVS &&
        sigma != NULL) {
        fz_fde_identities(&sc, out, st, passes, sigma, psig, e, pfa);
    }
#ifdef FUZZ_FDE_DIR
    if (nullc == 0 && sc.m >= AOA_MIN_UAVS && sc.m <= AOA_MAX_UAVS) {
        fzf_wls_uav_dir(&sc, passes, sigma, psig);
    }
    free(fzd_dir);
#endif
    fz_gfree(out);
    free(sigma);
    free(psig);
    fz_scene_free(&sc);
    return 0;
}
