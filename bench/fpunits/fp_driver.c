/* SPDX-License-Identifier: MIT */
/*
 * fp_driver: one batch of the host extension's batch path (pyaoa/simd/),
 * for counting what it executes under callgrind (bench/pyaoa_bench/
 * fpunits.py): N synthetic cases of M UAVs, one call of
 * aoa_simd_<form>_<dtype> on the scalar core or on the best SIMD path.
 *
 *   fp_driver FORM DTYPE PATH N M
 *     FORM   msd_ls | msd_ls_dir | cis | msd_wls   (cis: K = 3, msd_wls: P = 1,
 *            the bench's settings; both from angles)
 *     DTYPE  f64 | f32
 *     PATH   scalar | simd
 *
 * Prints "path NAME solved K" (the kernels' count of solved cases: a SIMD
 * profile that the kernels did not run is refused by the caller).
 * Callgrind counts the call with --toggle-collect=aoa_simd_* (inclusive).
 */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "aoa3d.h"
#include "aoa_simd.h"

static uint64_t rng = 0x2545f4914f6cdd1du;

static double uni(void)
{
    rng ^= rng << 13;
    rng ^= rng >> 7;
    rng ^= rng << 17;
    return (double)(rng >> 11) * 0x1p-53;
}

/* UAVs uniform in a 50-cube around the origin, bearings to the origin with
 * 0.1 rad of noise: the bench's geometry, well-conditioned cases. */
static void make(size_t n, size_t m, double *pos, double *az, double *el,
                 double *dir)
{
    size_t i;
    for (i = 0; i < n * m; ++i) {
        double x = 50.0 * uni() - 25.0, y = 50.0 * uni() - 25.0,
               z = 50.0 * uni() - 25.0;
        double a = atan2(-y, -x) + 0.1 * (uni() - 0.5);
        double e = atan2(-z, hypot(x, y)) + 0.1 * (uni() - 0.5);
        pos[3 * i] = x;
        pos[3 * i + 1] = y;
        pos[3 * i + 2] = z;
        az[i] = a;
        el[i] = e;
        dir[3 * i] = cos(e) * cos(a);
        dir[3 * i + 1] = cos(e) * sin(a);
        dir[3 * i + 2] = sin(e);
    }
}

#define RUN(T, SFX)                                                          \
    do {                                                                     \
        T *p = malloc(sizeof(T) * n * m * 3), *a = malloc(sizeof(T) * n * m), \
          *e = malloc(sizeof(T) * n * m), *d = malloc(sizeof(T) * n * m * 3), \
          *o = malloc(sizeof(T) * n * 10);                                   \
        aoa_state_##SFX *w = malloc(sizeof(aoa_state_##SFX));                \
        for (i = 0; i < n * m * 3; ++i) p[i] = (T)pos[i], d[i] = (T)dir[i];  \
        for (i = 0; i < n * m; ++i) a[i] = (T)az[i], e[i] = (T)el[i];        \
        if (!strcmp(form, "msd_ls")) {                                       \
            aoa_simd_msd_ls_##SFX(p, a, e, NULL, m, n, o, st);               \
        } else if (!strcmp(form, "msd_ls_dir")) {                            \
            aoa_simd_msd_ls_##SFX(p, NULL, NULL, d, m, n, o, st);            \
        } else if (!strcmp(form, "cis")) {                                   \
            aoa_simd_cis_##SFX(p, a, e, NULL, m, 3u, NULL, n, w, o, st);     \
        } else if (!strcmp(form, "msd_wls")) {                               \
            aoa_simd_msd_wls_##SFX(p, a, e, NULL, m, 1u, NULL, n, w, o, st); \
        } else {                                                             \
            fprintf(stderr, "unknown form %s\n", form);                      \
            return 2;                                                        \
        }                                                                    \
        for (i = 0; i < n; ++i) fails += st[i] != 0;                         \
        free(p), free(a), free(e), free(d), free(o), free(w);                \
    } while (0)

int main(int argc, char **argv)
{
    const char *form, *dtype;
    size_t n, m, i, fails = 0;
    double *pos, *az, *el, *dir;
    int *st, path;
    if (argc != 6) {
        fprintf(stderr, "usage: fp_driver FORM DTYPE scalar|simd N M\n");
        return 2;
    }
    form = argv[1];
    dtype = argv[2];
    n = (size_t)atol(argv[4]);
    m = (size_t)atol(argv[5]);
    if (n < 1 || m < AOA_MIN_UAVS || m > AOA_MAX_UAVS) {
        fprintf(stderr, "bad N or M\n");
        return 2;
    }
    path = aoa_simd_set(strcmp(argv[3], "simd") ? AOA_SIMD_SCALAR
                                               : aoa_simd_best());
    pos = malloc(sizeof(double) * n * m * 3);
    dir = malloc(sizeof(double) * n * m * 3);
    az = malloc(sizeof(double) * n * m);
    el = malloc(sizeof(double) * n * m);
    st = malloc(sizeof(int) * n);
    make(n, m, pos, az, el, dir);
    if (!strcmp(dtype, "f64")) {
        RUN(double, f64);
    } else {
        RUN(float, f32);
    }
    printf("path %s solved %llu failed %zu\n", aoa_simd_name(path),
           aoa_simd_solved(), fails);
    return 0;
}
