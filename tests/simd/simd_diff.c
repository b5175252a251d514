/* SPDX-License-Identifier: MIT */
/*
 * The SIMD batch path (pyaoa/simd/) against the scalar core, in C: the
 * same differential test as tests/python/test_simd.py without Python, so
 * that it runs under ASan/UBSan and valgrind (meson test, tests/sanitize.sh)
 * and, cross-compiled,
 * on AArch64 under qemu-user (the NEON kernels).  Random MSD-LS, CIS (K
 * 0 .. 1001, with and without init) and MSD-WLS (P 0 .. 101, with and
 * without sigmas, some invalid) cases from angles and from directions,
 * both precisions, M = 2 .. 256 and
 * batch sizes of every tail length, a quarter with one injected defect
 * (NaN, inf, angles at and past the limit, zero, subnormal and huge
 * direction vectors, overflowing offsets, huge coordinates, collinear and
 * coincident bearings, the pole, -0, subnormals); every status and every
 * output bit of aoa_simd_msd_ls_*, aoa_simd_cis_*, aoa_simd_msd_wls_* must
 * equal the scalar core's (aoa_msd_ls_*, aoa_cis_*, aoa_msd_wls_* and their
 * _dir twins).  Exit 0 only if they all agree AND the kernels solved
 * most of the cases (a kernel that gave every case to the scalar core
 * would otherwise pass).
 *
 *   simd_diff [cases per kernel and precision, default 100000] [seed]
 */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "aoa3d.h"
#include "aoa_simd.h"

static uint64_t rng_state = 0x9e3779b97f4a7c15u;

static uint64_t next_u64(void)
{
    uint64_t x = rng_state;
    x ^= x << 13;
    x ^= x >> 7;
    x ^= x << 17;
    rng_state = x;
    return x;
}

static double uniform(void) /* [0, 1) */
{
    return (double)(next_u64() >> 11) * 0x1p-53;
}

static double normal(void)
{
    double u = uniform() + 0x1p-60, v = uniform();
    return sqrt(-2.0 * log(u)) * cos(6.283185307179586 * v);
}

static size_t below(size_t n)
{
    return (size_t)(next_u64() % n);
}

#define MAXN 4096

static double pos64[MAXN * 256 * 3], az64[MAXN * 256], el64[MAXN * 256],
    dir64[MAXN * 256 * 3], out64[2][MAXN * 3];
static float pos32[MAXN * 256 * 3], az32[MAXN * 256], el32[MAXN * 256],
    dir32[MAXN * 256 * 3], out32[2][MAXN * 3];
static int st[2][MAXN];
static double init64[MAXN * 3], cis64[2][MAXN * 6];
static float init32[MAXN * 3], cis32[2][MAXN * 6];
static double sig64[MAXN * 2], wls64[2][MAXN * 10];
static float sig32[MAXN * 2], wls32[2][MAXN * 10];
static aoa_state_f64 work64;
static aoa_state_f32 work32;

/* Fill n cases of m UAVs (double; the float run converts). */
static void scene(size_t n, size_t m, double lim, double big, double tiny)
{
    size_t c, i, k;
    for (c = 0; c < n; ++c) {
        double scale = (double[]){1.0, 100.0, 1e4}[below(3)];
        double src[3] = {normal() * 300.0, normal() * 300.0, normal() * 300.0};
        int random = uniform() < 0.6;
        for (i = 0; i < m; ++i) {
            double *p = pos64 + (c * m + i) * 3, r[3], h;
            for (k = 0; k < 3; ++k) {
                p[k] = normal() * scale;
                r[k] = src[k] - p[k];
            }
            h = sqrt(r[0] * r[0] + r[1] * r[1]);
            az64[c * m + i] = atan2(r[1], r[0]) + normal() * 1e-3;
            el64[c * m + i] = atan2(r[2], h);
            for (k = 0; k < 3; ++k) dir64[(c * m + i) * 3 + k] = r[k];
            if (random) {
                az64[c * m + i] = (2.0 * uniform() - 1.0) * lim;
                el64[c * m + i] = (2.0 * uniform() - 1.0) * lim;
                for (k = 0; k < 3; ++k) dir64[(c * m + i) * 3 + k] = normal();
            }
        }
        if (below(64) < 16) { /* one defect */
            size_t u = below(m), kind = below(12);
            double *p = pos64 + (c * m + u) * 3, *d = dir64 + (c * m + u) * 3;
            switch (kind) {
            case 0: p[below(3)] = NAN; break;
            case 1: az64[c * m + u] = NAN; d[below(3)] = NAN; break;
            case 2: el64[c * m + u] = -INFINITY; d[0] = INFINITY; break;
            case 3:
                az64[c * m + u] = (double[]){lim, -lim, 7.0, -1e30}[below(4)];
                el64[c * m + u] = (double[]){lim, -lim, 0.0, -0.0}[below(4)];
                break;
            case 4: d[0] = d[1] = d[2] = (double[]){0.0, tiny, 1e-20, 1e20}[below(4)]; break;
            case 5: pos64[c * m * 3] = -big; p[0] = big; break;
            case 6:
                for (i = 0; i < m * 3; ++i) pos64[c * m * 3 + i] = pos64[c * m * 3 + i] * 1e30 + big * 0.9;
                break;
            case 7: /* collinear */
                for (i = 0; i < m; ++i) {
                    double t = normal();
                    for (k = 0; k < 3; ++k) {
                        pos64[(c * m + i) * 3 + k] = pos64[c * m * 3 + k] + t * (double)(k + 1);
                        dir64[(c * m + i) * 3 + k] = (double)(k + 1);
                    }
                    az64[c * m + i] = atan2(2.0, 1.0);
                    el64[c * m + i] = atan2(3.0, sqrt(5.0));
                }
                break;
            case 8: /* coincident bearings */
                for (i = 0; i < m; ++i) {
                    az64[c * m + i] = az64[c * m];
                    el64[c * m + i] = el64[c * m];
                    for (k = 0; k < 3; ++k) dir64[(c * m + i) * 3 + k] = dir64[c * m * 3 + k];
                }
                break;
            case 9: el64[c * m + u] = 1.5707963267948966; d[0] = d[1] = 0.0; break;
            case 10: p[0] = -0.0; az64[c * m + u] = -0.0; el64[c * m + u] = tiny; break;
            default: d[0] = tiny; d[1] = -tiny; d[2] = 1.0; break;
            }
        }
    }
}

/* (float)x, with the out-of-range values that C leaves undefined made
 * the infinities they round to. */
static float to_f32(double x)
{
    if (x > 3.4028234663852886e38) return INFINITY;
    if (x < -3.4028234663852886e38) return -INFINITY;
    return (float)x;
}

static int failures;

#define CHECK(T, SFX, POS, AZ, EL, DIR, OUT, VEC)                             \
    static size_t check_##SFX(size_t n, size_t m, int dir)                   \
    {                                                                        \
        size_t i;                                                            \
        unsigned long long before = aoa_simd_solved();                       \
        aoa_simd_set(AOA_SIMD_SCALAR);                                       \
        aoa_simd_msd_ls_##SFX(POS, AZ, EL, dir ? DIR : NULL, m, n, OUT[0],   \
                              st[0]);                                        \
        for (i = 0; i < n; ++i) { /* the batch loop's scalar path */         \
            aoa_status s = dir ? aoa_msd_ls_dir_##SFX(                        \
                                     (const VEC *)(POS + i * m * 3),          \
                                     (const VEC *)(DIR + i * m * 3), m,       \
                                     OUT[1] + i * 3)                          \
                               : aoa_msd_ls_##SFX(                            \
                                     (const VEC *)(POS + i * m * 3),          \
                                     AZ + i * m, EL + i * m, m,               \
                                     OUT[1] + i * 3);                         \
            if ((int)s != st[0][i] ||                                        \
                memcmp(OUT[0] + i * 3, OUT[1] + i * 3, 3 * sizeof(T))) {     \
                ++failures;                                                  \
            }                                                                \
        }                                                                    \
        aoa_simd_set(aoa_simd_best());                                       \
        aoa_simd_msd_ls_##SFX(POS, AZ, EL, dir ? DIR : NULL, m, n, OUT[1],   \
                              st[1]);                                        \
        for (i = 0; i < n; ++i) {                                            \
            if (st[0][i] != st[1][i] ||                                      \
                memcmp(OUT[0] + i * 3, OUT[1] + i * 3, 3 * sizeof(T))) {     \
                if (failures < 10) {                                         \
                    fprintf(stderr, #SFX " %s m=%zu case %zu: status %d/%d\n",\
                            dir ? "dir" : "angles", m, i, st[0][i],          \
                            st[1][i]);                                       \
                }                                                            \
                ++failures;                                                  \
            }                                                                \
        }                                                                    \
        return (size_t)(aoa_simd_solved() - before);                         \
    }

/* CIS: the batch with the scalar path, then with the best path, against
 * one scalar call per case. */
#define CHECK_CIS(T, SFX, POS, AZ, EL, DIR, INIT, OUT, WORK, VEC, RES)        \
    static size_t check_cis_##SFX(size_t n, size_t m, int dir,               \
                                  unsigned k, int with_init)                 \
    {                                                                        \
        size_t i;                                                            \
        unsigned long long before = aoa_simd_solved();                       \
        const T *ini = with_init ? INIT : NULL;                              \
        aoa_simd_set(aoa_simd_best());                                       \
        aoa_simd_cis_##SFX(POS, AZ, EL, dir ? DIR : NULL, m, k, ini, n,      \
                           &WORK, OUT[0], st[0]);                            \
        for (i = 0; i < n; ++i) {                                            \
            const T *i3 = ini != NULL ? ini + i * 3 : NULL;                  \
            RES *o = (RES *)(void *)(OUT[1] + i * 6);                        \
            aoa_status s =                                                   \
                dir ? aoa_cis_dir_##SFX((const VEC *)(POS + i * m * 3),       \
                                        (const VEC *)(DIR + i * m * 3), m, k, \
                                        i3, &WORK, o)                         \
                    : aoa_cis_##SFX((const VEC *)(POS + i * m * 3),           \
                                    AZ + i * m, EL + i * m, m, k, i3, &WORK,  \
                                    o);                                       \
            if ((int)s != st[0][i] ||                                        \
                memcmp(OUT[0] + i * 6, OUT[1] + i * 6, 6 * sizeof(T))) {     \
                if (failures < 10) {                                         \
                    fprintf(stderr, "cis " #SFX " %s m=%zu k=%u init=%d "     \
                            "case %zu: status %d/%d\n", dir ? "dir" : "angles",\
                            m, k, with_init, i, (int)s, st[0][i]);           \
                }                                                            \
                ++failures;                                                  \
            }                                                                \
        }                                                                    \
        return (size_t)(aoa_simd_solved() - before);                         \
    }

/* MSD-WLS: the batch with the best path against one scalar call per case. */
#define CHECK_WLS(T, SFX, POS, AZ, EL, DIR, SIG, OUT, WORK, VEC, RES)         \
    static size_t check_wls_##SFX(size_t n, size_t m, int dir,               \
                                  unsigned passes, int with_sigma)           \
    {                                                                        \
        size_t i;                                                            \
        unsigned long long before = aoa_simd_solved();                       \
        const T *sg = with_sigma ? SIG : NULL;                               \
        aoa_simd_set(aoa_simd_best());                                       \
        aoa_simd_msd_wls_##SFX(POS, AZ, EL, dir ? DIR : NULL, m, passes, sg, \
                               n, &WORK, OUT[0], st[0]);                     \
        for (i = 0; i < n; ++i) {                                            \
            const T *s2 = sg != NULL ? sg + i * 2 : NULL;                    \
            RES *o = (RES *)(void *)(OUT[1] + i * 10);                       \
            aoa_status s =                                                   \
                dir ? aoa_msd_wls_dir_##SFX((const VEC *)(POS + i * m * 3),   \
                                            (const VEC *)(DIR + i * m * 3),   \
                                            m, passes, s2, &WORK, o)          \
                    : aoa_msd_wls_##SFX((const VEC *)(POS + i * m * 3),       \
                                        AZ + i * m, EL + i * m, m, passes,    \
                                        s2, &WORK, o);                        \
            if ((int)s != st[0][i] ||                                        \
                memcmp(OUT[0] + i * 10, OUT[1] + i * 10, 10 * sizeof(T))) {  \
                if (failures < 10) {                                         \
                    fprintf(stderr, "msd_wls " #SFX " %s m=%zu P=%u sigma=%d "\
                            "case %zu: status %d/%d\n", dir ? "dir" : "angles",\
                            m, passes, with_sigma, i, (int)s, st[0][i]);     \
                }                                                            \
                ++failures;                                                  \
            }                                                                \
        }                                                                    \
        return (size_t)(aoa_simd_solved() - before);                         \
    }

typedef double v3d[3];
typedef float v3f[3];
CHECK(double, f64, pos64, az64, el64, dir64, out64, v3d)
CHECK(float, f32, pos32, az32, el32, dir32, out32, v3f)
CHECK_CIS(double, f64, pos64, az64, el64, dir64, init64, cis64, work64, v3d,
          aoa_cis_result_f64)
CHECK_CIS(float, f32, pos32, az32, el32, dir32, init32, cis32, work32, v3f,
          aoa_cis_result_f32)
CHECK_WLS(double, f64, pos64, az64, el64, dir64, sig64, wls64, work64, v3d,
          aoa_msd_wls_result_f64)
CHECK_WLS(float, f32, pos32, az32, el32, dir32, sig32, wls32, work32, v3f,
          aoa_msd_wls_result_f32)

int main(int argc, char **argv)
{
    static const size_t ms[] = {2, 3, 4, 5, 6, 7, 8, 9, 10, 12, 16, 17, 20, 33, 64, 100, 255, 256};
    const size_t nm = sizeof ms / sizeof ms[0];
    size_t total = argc > 1 ? (size_t)strtoull(argv[1], NULL, 10) : 100000u;
    static const unsigned ks[] = {0, 1, 2, 3, 10, 1000, 1001};
    static const unsigned ps[] = {0, 1, 2, 3, 100, 101};
    size_t done[2] = {0, 0}, solved[2] = {0, 0}, cdone[2] = {0, 0},
           csolved[2] = {0, 0}, wdone[2] = {0, 0}, wsolved[2] = {0, 0}, j, p;
    if (argc > 2) rng_state ^= (uint64_t)strtoull(argv[2], NULL, 10) * 0x2545f4914f6cdd1du;
    printf("best path: %s\n", aoa_simd_name(aoa_simd_best()));
    for (p = 0; p < 2; ++p) {
        size_t round = 0;
        while (done[p] < total) {
            size_t m = ms[round++ % nm];
            size_t n = (size_t)(20000u / m) + below(9);
            if (n > MAXN) n = MAXN;
            if (p == 0) {
                scene(n, m, AOA_ANGLE_LIMIT_F64, 1.7976931348623157e308, 4.9e-324);
            } else {
                scene(n, m, (double)AOA_ANGLE_LIMIT_F32, 3.4028234663852886e38, 1.4e-45);
                for (j = 0; j < n * m * 3; ++j) {
                    pos32[j] = to_f32(pos64[j]);
                    dir32[j] = to_f32(dir64[j]);
                }
                for (j = 0; j < n * m; ++j) {
                    az32[j] = to_f32(az64[j]);
                    el32[j] = to_f32(el64[j]);
                }
            }
            for (j = 0; j < n * 3; ++j) { /* CIS starting points */
                double x = pos64[(j / 3) * m * 3 + j % 3] + normal() * 10.0;
                if (below(200) == 0) x = (double[]){NAN, INFINITY, 1e300}[below(3)];
                init64[j] = x;
                init32[j] = to_f32(x);
            }
            for (j = 0; j < 2; ++j) {
                solved[p] += p == 0 ? check_f64(n, m, (int)j) : check_f32(n, m, (int)j);
            }
            done[p] += n;
            if (round % 3 == 0 || m <= 8) { /* CIS: a third of the rounds */
                size_t nc = n < 2000u / (m < 8 ? 8 : m) * 8 ? n : 2000u / (m < 8 ? 8 : m) * 8 + below(8);
                unsigned k = ks[below(7)];
                int wi = (int)below(2);
                for (j = 0; j < 2; ++j) {
                    csolved[p] += p == 0 ? check_cis_f64(nc, m, (int)j, k, wi)
                                         : check_cis_f32(nc, m, (int)j, k, wi);
                }
                cdone[p] += nc;
                for (j = 0; j < nc * 2; ++j) { /* MSD-WLS sigmas */
                    double x = 1e-3 * (1.0 + uniform());
                    if (below(300) == 0) x = (double[]){0.0, -1e-3, NAN, 1e-200, 1e200}[below(5)];
                    sig64[j] = x;
                    sig32[j] = to_f32(x);
                }
                k = ps[below(6)];
                wi = (int)below(2);
                for (j = 0; j < 2; ++j) {
                    wsolved[p] += p == 0 ? check_wls_f64(nc, m, (int)j, k, wi)
                                         : check_wls_f32(nc, m, (int)j, k, wi);
                }
                wdone[p] += nc;
            }
        }
    }
    printf("cases per form: f64 %zu, f32 %zu; solved by the kernels: f64 %zu, "
           "f32 %zu; mismatches %d\n", done[0], done[1], solved[0], solved[1],
           failures);
    printf("CIS cases per form: f64 %zu, f32 %zu; solved by the kernels: "
           "f64 %zu, f32 %zu\n", cdone[0], cdone[1], csolved[0], csolved[1]);
    printf("MSD-WLS cases per form: f64 %zu, f32 %zu; solved by the kernels: "
           "f64 %zu, f32 %zu\n", wdone[0], wdone[1], wsolved[0], wsolved[1]);
    if (failures != 0) return 1;
    if (aoa_simd_best() != AOA_SIMD_SCALAR &&
        (solved[0] < done[0] || solved[1] < done[1] ||
         csolved[0] < cdone[0] / 2 || csolved[1] < cdone[1] / 2 ||
         wsolved[0] < wdone[0] / 2 || wsolved[1] < wdone[1] / 2)) { /* of 2 x done */
        fprintf(stderr, "the kernels solved too few cases\n");
        return 1;
    }
    return 0;
}
