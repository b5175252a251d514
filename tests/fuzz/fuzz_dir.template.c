/*
 * libFuzzer body for the direction-vector entry points (aoa_msd_ls_dir,
 * aoa_cis_dir, aoa_msd_wls_dir, with aoa_add_dir in the identity check).
 * Included by fuzz.template.c (its helpers, guards and status sets) when
 * FUZZ_TARGET_DIR is defined, with one of FUZZ_DIR_MSD_LS, FUZZ_DIR_CIS,
 * FUZZ_DIR_MSD_WLS.
 *
 * The promise checked, as for the angle forms: a documented status, and
 * the one the check order implies where the inputs decide it (NULL,
 * TOO_FEW, TOO_MANY, then per UAV NONFINITE, DIRECTION, then ITERATIONS,
 * init, SIGMA); no write outside the outputs or into the inputs; finite
 * outputs with AOA_OK, NaN after an error; one-shot == reset +
 * aoa_add_dir each UAV + solve, bit for bit.
 *
 * Vectors: raw or mixed values (RAW, MIXED), or a plausible scene's
 * bearings turned into vectors of a bytes-chosen length (1e-20 .. 1e20,
 * either sense), vertical ones, and one vector replaced by a special
 * value (SCENE+: zero, NaN, inf, squared length under/overflowing).
 */

#include "fuzz_dirvec.part.c" /* fzd_dir, fzd_vectors, fzd_expect_uav */

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    const char *fn = "aoa_" FUZZ_NAME;
    fz_src src;
    fz_scene sc;
    int mode, nullc, st, st2, expected = FZ_SOLVE;
    size_t i, bytes;
    T *pos_copy, *dir_copy;
#if defined(FUZZ_DIR_CIS)
    const unsigned count = 0u;
    unsigned iters;
    T *init;
    CIS_RESULT *out, ref;
#elif defined(FUZZ_DIR_MSD_WLS)
    unsigned passes;
    T *sigma;
    WLS_RESULT *out, ref;
#else
    T *out, ref[3];
#endif

    fz_src_init(&src, data, size);
    mode = (int)(fz_u8(&src) & 3u);
    nullc = fz_null_choice(&src);
    fz_scene_alloc(&sc, fz_count(&src));
    fzd_dir = (T(*)[3])malloc(sc.m > 0u ? sc.m * sizeof *fzd_dir : 1u);
    if (fzd_dir == NULL) abort();
#if defined(FUZZ_DIR_CIS)
    (void)count;
    iters = fz_count_extra(&src, mode, AOA_MAX_ITERATIONS, 3, 1000.0, &init);
#elif defined(FUZZ_DIR_MSD_WLS)
    passes = fz_count_extra(&src, mode, AOA_MAX_PASSES, 2, 0.01, &sigma);
#endif
    fz_scene_fill(&src, &sc, mode);
    fzd_vectors(&src, &sc, mode);
    bytes = sc.m * 3u * sizeof(T);
    pos_copy = (T *)fz_dup(sc.pos, bytes);
    dir_copy = (T *)fz_dup(fzd_dir, bytes);
    fz_dirty(fz_work, &src);
    if (fz_verbose) {
        fprintf(stderr, "[%s] mode %d, null choice %d\n", FUZZ_NAME, mode,
                nullc);
        fz_dump_scene(&sc);
        for (i = 0; i < sc.filled; ++i) fz_dump_vec("  dir", fzd_dir[i], 3);
    }

    if (nullc == 1 || nullc == 2) {
        expected = AOA_ERR_NULL; /* pos or dir */
    } else if (sc.m < AOA_MIN_UAVS) {
        expected = AOA_ERR_TOO_FEW;
    } else if (sc.m > AOA_MAX_UAVS) {
        expected = AOA_ERR_TOO_MANY;
    } else if (nullc >= 3) {
        expected = AOA_ERR_NULL; /* work or out */
    } else {
        for (i = 0; i < sc.m && expected == FZ_SOLVE; ++i) {
            expected = fzd_expect_uav(&sc, i);
        }
#if defined(FUZZ_DIR_CIS)
        if (expected == FZ_SOLVE) {
            expected = fz_expect_count(iters, AOA_MAX_ITERATIONS,
                                       fz_expect_init, init);
        }
#elif defined(FUZZ_DIR_MSD_WLS)
        if (expected == FZ_SOLVE) {
            expected = fz_expect_count(passes, AOA_MAX_PASSES,
                                       fz_expect_sigma, sigma);
        }
#endif
    }

#define FZD_POS (nullc == 1 ? NULL : (const T(*)[3])sc.pos)
#define FZD_DIR (nullc == 2 ? NULL : (const T(*)[3])fzd_dir)
#if defined(FUZZ_DIR_MSD_LS)
    out = (T *)fz_galloc(3u * sizeof(T));
    fz_arm(out, 3u);
    st = SFX(aoa_msd_ls_dir)(FZD_POS, FZD_DIR, sc.m, nullc >= 3 ? NULL : out);
    fz_check_status(st, SET_MSD | SET_DIR_ADD, fn);
    fz_check_expected(st, expected, SET_MSD_SOLVE, fn);
    fz_gcheck(out, 3u * sizeof(T), "msd_ls_dir out");
    if (nullc < 3) fz_check_values(out, 3, st, fn);
#elif defined(FUZZ_DIR_CIS)
    out = (CIS_RESULT *)fz_galloc(sizeof *out);
    fz_arm(out->position, 3u);
    fz_arm(&out->radius, 3u);
    st = SFX(aoa_cis_dir)(FZD_POS, FZD_DIR, sc.m, iters, init,
                          nullc == 3 ? NULL : fz_work,
                          nullc >= 4 ? NULL : out);
    fz_check_status(st, SET_CIS | SET_DIR_ADD, fn);
    fz_check_expected(st, expected, SET_CIS_SOLVE, fn);
    fz_gcheck(out, sizeof *out, "cis_dir out");
    fz_gcheck(fz_work, sizeof(STATE), "cis_dir work");
    if (nullc < 4) fz_check_cis(out, st, fn);
#else
    out = (WLS_RESULT *)fz_galloc(sizeof *out);
    fz_arm(out->position, 3u);
    fz_arm(out->covariance, 6u);
    fz_arm(&out->sigma2, 1u);
    st = SFX(aoa_msd_wls_dir)(FZD_POS, FZD_DIR, sc.m, passes, sigma,
                              nullc == 3 ? NULL : fz_work,
                              nullc >= 4 ? NULL : out);
    fz_check_status(st, SET_WLS | SET_DIR_ADD, fn);
    fz_check_expected(st, expected, SET_WLS_SOLVE, fn);
    fz_gcheck(out, sizeof *out, "msd_wls_dir out");
    fz_gcheck(fz_work, sizeof(STATE), "msd_wls_dir work");
    if (nullc < 4) fz_check_wls(out, st, fn);
#endif
    VLOG("status %s\n", aoa_status_name(st));
    if (memcmp(pos_copy, sc.pos, bytes) != 0 ||
        memcmp(dir_copy, fzd_dir, bytes) != 0) {
        fz_fail("%s wrote to its const input arrays", fn);
    }

    /* one-shot == reset + aoa_add_dir each UAV + solve, bit for bit */
    if (nullc == 0 && sc.m >= AOA_MIN_UAVS && sc.m <= AOA_MAX_UAVS) {
        st2 = SFX(aoa_reset)(fz_work2);
        for (i = 0; st2 == AOA_OK && i < sc.m; ++i) {
            memcpy(fz_snap, fz_work2, sizeof(STATE));
            st2 = SFX(aoa_add_dir)(fz_work2, sc.pos[i], fzd_dir[i]);
            fz_check_status(st2, SET_DIR_ADD, "aoa_add_dir");
            if (st2 != AOA_OK &&
                memcmp(fz_snap, fz_work2, sizeof(STATE)) != 0) {
                fz_fail("aoa_add_dir changed the state on %s",
                        aoa_status_name(st2));
            }
        }
        if (st2 == AOA_OK) {
#if defined(FUZZ_DIR_MSD_LS)
            st2 = SFX(aoa_solve_msd_ls)(fz_work2, ref);
            if (st2 == st && st == AOA_OK) fz_same_bits(ref, out, sizeof ref, fn);
#elif defined(FUZZ_DIR_CIS)
            st2 = SFX(aoa_solve_cis)(fz_work2, iters, init, &ref);
            if (st2 == st && st == AOA_OK) fz_same_bits(&ref, out, sizeof ref, fn);
#else
            st2 = SFX(aoa_solve_msd_wls)(fz_work2, passes, sigma, &ref);
            if (st2 == st && st == AOA_OK) fz_same_bits(&ref, out, sizeof ref, fn);
#endif
        }
        if (st2 != st) {
            fz_fail("%s returned %s, reset + add_dir + solve %s", fn,
                    aoa_status_name(st), aoa_status_name(st2));
        }
    }

    fz_gfree(out);
#if defined(FUZZ_DIR_CIS)
    free(init);
#elif defined(FUZZ_DIR_MSD_WLS)
    free(sigma);
#endif
    free(pos_copy);
    free(dir_copy);
    free(fzd_dir);
    fz_scene_free(&sc);
    return 0;
}
#undef FZD_POS
#undef FZD_DIR
