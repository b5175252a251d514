/*
 * Direction vectors for the fuzz targets that take them (fuzz_dir.template.c
 * and the FDE target's _dir form in fuzz_fde.part.c): the vectors from a
 * scene's bytes and the add-stage status each UAV must give.  Included
 * after fuzz.template.c's helpers.
 *
 * Vectors: raw or mixed values (RAW, MIXED), or a plausible scene's
 * bearings turned into vectors of a bytes-chosen length (1e-20 .. 1e20,
 * either sense), vertical ones, and one vector replaced by a special
 * value (SCENE+: zero, NaN, inf, squared length under/overflowing).
 */

static T (*fzd_dir)[3];

static void fzd_vectors(fz_src *s, const fz_scene *sc, int mode)
{
    static const double len[8] = {1.0, 1e-3, 1e6, -2.5, 1e-20, 1e20, 3e-10,
                                  -1e15};
    size_t i;
    int k;
    for (i = 0; i < sc->filled; ++i) {
        const double ce = cos((double)sc->el[i]);
        const double L = len[fz_u8(s) & 7u];
        if (mode < FZ_SCENE) {
            for (k = 0; k < 3; ++k) fzd_dir[i][k] = fz_value(s, mode, 10.0);
            continue;
        }
        fzd_dir[i][0] = (T)(L * ce * cos((double)sc->az[i]));
        fzd_dir[i][1] = (T)(L * ce * sin((double)sc->az[i]));
        fzd_dir[i][2] = (T)(L * sin((double)sc->el[i]));
        if ((fz_u8(s) & 15u) == 0u) { /* vertical */
            fzd_dir[i][0] = (T)0.0;
            fzd_dir[i][1] = -(T)0.0;
        }
    }
    if (mode == FZ_SCENE_PLUS && sc->filled > 0u) {
        const size_t j = fz_u8(s) % sc->filled;
        const uint8_t b = fz_u8(s);
        if (b < 64u) {
            for (k = 0; k < 3; ++k) fzd_dir[j][k] = (T)0.0;
        } else {
            fzd_dir[j][b % 3u] = fz_special(s);
        }
    }
}

/* The add-stage status of UAV i: NONFINITE, DIRECTION, FZ_ANY, FZ_SOLVE. */
static int fzd_expect_uav(const fz_scene *sc, size_t i)
{
    const T *v = fzd_dir[i];
    T n2;
    int k;
    for (k = 0; k < 3; ++k) {
        if (!fz_finite(sc->pos[i][k]) || !fz_finite(v[k])) {
            return AOA_ERR_NONFINITE;
        }
    }
    n2 = (v[0] * v[0] + v[1] * v[1]) + v[2] * v[2]; /* the core's order */
    if (!(n2 >= T_MIN) || !fz_finite(n2)) return AOA_ERR_DIRECTION;
    for (k = 0; k < 3; ++k) {
        const T r = sc->pos[i][k] - sc->pos[0][k];
        if (!fz_finite(r) || r > T_MAX / (T)4.0 || r < -T_MAX / (T)4.0) {
            return FZ_ANY;
        }
    }
    return FZ_SOLVE;
}

#define SET_DIR_ADD (SET_ADD | B(AOA_ERR_DIRECTION))
