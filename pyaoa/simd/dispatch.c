/* SPDX-License-Identifier: MIT */
/*
 * Run-time choice of the batch path (aoa_simd.h) and the batch loops that
 * hand every case a kernel does not solve to the scalar core.  Compiled
 * for the baseline ISA: nothing here runs an instruction the CPU might
 * lack; the kernels (kernels.c) are called only once the CPU said it has
 * theirs.
 */
#include <stdint.h> /* uintptr_t */
#include <stdlib.h> /* getenv, malloc */
#include <string.h> /* strcmp */

#include "aoa_simd.h"

/* Which kernel set this build has (preprocessor flags: the enum is not
 * visible to #if). */
#if defined(__x86_64__) && defined(AOA_SIMD_HAVE_AVX2)
#define WITH_AVX2 1
#elif defined(__aarch64__) && defined(AOA_SIMD_HAVE_NEON)
#define WITH_NEON 1
#endif

static int active = AOA_SIMD_SCALAR;

/* Cases the kernels solved (for the tests: a kernel that handed every case
 * to the scalar core would pass a comparison with it). */
static unsigned long long solved;

unsigned long long aoa_simd_solved(void)
{
    return __atomic_load_n(&solved, __ATOMIC_RELAXED);
}

int aoa_simd_best(void)
{
#if defined(WITH_AVX2)
    /* libgcc / compiler-rt also check that the OS saves the YMM state */
    __builtin_cpu_init();
    return __builtin_cpu_supports("avx2") ? AOA_SIMD_AVX2 : AOA_SIMD_SCALAR;
#elif defined(WITH_NEON)
    return AOA_SIMD_NEON; /* AArch64's baseline */
#else
    return AOA_SIMD_SCALAR;
#endif
}

int aoa_simd_set(int path)
{
    active = (path != AOA_SIMD_SCALAR && path == aoa_simd_best())
                 ? path
                 : AOA_SIMD_SCALAR;
    return active;
}

int aoa_simd_path(void)
{
    return active;
}

int aoa_simd_init(void)
{
    const char *v = getenv("AOA3D_SIMD");
    if (v != NULL && (strcmp(v, "0") == 0 || strcmp(v, "scalar") == 0 ||
                      strcmp(v, "off") == 0)) {
        return aoa_simd_set(AOA_SIMD_SCALAR);
    }
    return aoa_simd_set(aoa_simd_best());
}

const char *aoa_simd_name(int path)
{
    switch (path) {
    case AOA_SIMD_AVX2:
        return "avx2";
    case AOA_SIMD_NEON:
        return "neon";
    default:
        return "scalar";
    }
}

/* The batch loop, once per precision: blocks of LANES cases through the
 * active path's kernel, the cases it leaves and the tail through the
 * scalar core (which decides their statuses and NaNs). */
#define BATCH(T, SFX, LANES)                                                 \
    void aoa_simd_msd_ls_##SFX(const T *pos, const T *az, const T *el,       \
                               const T *dir, size_t m, size_t n, T *out,     \
                               int *st)                                      \
    {                                                                        \
        size_t i = 0, j;                                                     \
        unsigned (*kern)(const T *, const T *, const T *, size_t, T *) =     \
            NULL;                                                            \
        unsigned (*kern_dir)(const T *, const T *, size_t, T *) = NULL;      \
        unsigned mask;                                                       \
        KERNELS_##SFX                                                        \
        if (m < AOA_MIN_UAVS || m > AOA_MAX_UAVS || pos == NULL ||           \
            out == NULL || (dir == NULL && (az == NULL || el == NULL))) {    \
            kern = NULL; /* the scalar core's statuses */                    \
            kern_dir = NULL;                                                 \
        }                                                                    \
        if (dir != NULL ? kern_dir != NULL : kern != NULL) {                 \
            for (; i + LANES <= n; i += LANES) {                             \
                mask = dir != NULL                                           \
                           ? kern_dir(pos + i * m * 3u, dir + i * m * 3u, m, \
                                      out + i * 3u)                          \
                           : kern(pos + i * m * 3u, az + i * m, el + i * m,  \
                                  m, out + i * 3u);                          \
                __atomic_fetch_add(&solved,                                  \
                                   (unsigned long long)__builtin_popcount(   \
                                       mask),                                \
                                   __ATOMIC_RELAXED);                        \
                for (j = 0; j < LANES; ++j) {                                \
                    st[i + j] = (mask >> j & 1u) ? (int)AOA_OK               \
                                                 : one_##SFX(pos, az, el,    \
                                                             dir, m, i + j,  \
                                                             out);           \
                }                                                            \
            }                                                                \
        }                                                                    \
        for (; i < n; ++i) {                                                 \
            st[i] = one_##SFX(pos, az, el, dir, m, i, out);                  \
        }                                                                    \
    }

/* Case i through the scalar core. */
#define ONE(T, SFX, VEC)                                                     \
    static int one_##SFX(const T *pos, const T *az, const T *el,             \
                         const T *dir, size_t m, size_t i, T *out)           \
    {                                                                        \
        const VEC *p = (const VEC *)(pos + i * m * 3u);                     \
        if (dir != NULL) {                                                   \
            return (int)aoa_msd_ls_dir_##SFX(                                \
                p, (const VEC *)(dir + i * m * 3u), m, out + i * 3u);        \
        }                                                                    \
        return (int)aoa_msd_ls_##SFX(p, az + i * m, el + i * m, m,           \
                                     out + i * 3u);                          \
    }

typedef double vec3_f64[3];
typedef float vec3_f32[3];
ONE(double, f64, vec3_f64)
ONE(float, f32, vec3_f32)

#if defined(WITH_AVX2)
#define KERNELS_f64                                                          \
    if (active == AOA_SIMD_AVX2) {                                           \
        kern = aoa_simdk_avx2_msd_ls_f64;                                    \
        kern_dir = aoa_simdk_avx2_msd_ls_dir_f64;                            \
    }
#define KERNELS_f32                                                          \
    if (active == AOA_SIMD_AVX2) {                                           \
        kern = aoa_simdk_avx2_msd_ls_f32;                                    \
        kern_dir = aoa_simdk_avx2_msd_ls_dir_f32;                            \
    }
#elif defined(WITH_NEON)
#define KERNELS_f64                                                          \
    if (active == AOA_SIMD_NEON) {                                           \
        kern = aoa_simdk_neon_msd_ls_f64;                                    \
        kern_dir = aoa_simdk_neon_msd_ls_dir_f64;                            \
    }
#define KERNELS_f32                                                          \
    if (active == AOA_SIMD_NEON) {                                           \
        kern = aoa_simdk_neon_msd_ls_f32;                                    \
        kern_dir = aoa_simdk_neon_msd_ls_dir_f32;                            \
    }
#else
#define KERNELS_f64
#define KERNELS_f32
#endif

BATCH(double, f64, 4u)
BATCH(float, f32, 8u)

/* CIS and MSD-WLS (one sigma pair or none): the same loop, with a state
 * for the scalar core's cases and the kernels' plane scratch (heap: 80 KiB
 * at m = 256, too much for a worker thread's stack; no scratch, no
 * kernel).  COUNT is the iteration or pass count (at most MAXCOUNT), EXTRA
 * the per-case start point (3 values) or sigma pair (2), OUTW the result's
 * width in T.  A lane the kernel did not finish, and the tail, go through
 * ONE: the scalar core. */
#define LANE_BATCH(NAME, T, SFX, LANES, ISA, KERNEL, ONE, STATE, COUNT,      \
                   MAXCOUNT, EXTRA, EXTRAW, OUTW)                            \
    void aoa_simd_##NAME##_##SFX(const T *pos, const T *az, const T *el,     \
                                 const T *dir, size_t m, unsigned COUNT,     \
                                 const T *EXTRA, size_t n, STATE *work,      \
                                 T *out, int *st)                            \
    {                                                                        \
        size_t i = 0, j, c;                                                  \
        unsigned mask;                                                       \
        void *raw = NULL, *scratch = NULL;                                   \
        if (ISA && m >= AOA_MIN_UAVS && m <= AOA_MAX_UAVS && pos != NULL &&  \
            out != NULL && work != NULL && COUNT <= MAXCOUNT &&              \
            n >= LANES && (dir != NULL || (az != NULL && el != NULL))) {     \
            raw = malloc(AOA_SIMD_CIS_SCRATCH(m) + 32u);                     \
            if (raw != NULL) {                                               \
                scratch = (void *)(((uintptr_t)raw + 31u) &                  \
                                   ~(uintptr_t)31u);                         \
            }                                                                \
        }                                                                    \
        if (scratch != NULL) {                                               \
            for (; i + LANES <= n; i += LANES) {                             \
                mask = KERNEL(                                               \
                    pos + i * m * 3u, dir == NULL ? az + i * m : NULL,       \
                    dir == NULL ? el + i * m : NULL,                         \
                    dir != NULL ? dir + i * m * 3u : NULL, m, COUNT,         \
                    EXTRA != NULL ? EXTRA + i * EXTRAW : NULL, scratch,      \
                    out + i * OUTW);                                         \
                __atomic_fetch_add(&solved,                                  \
                                   (unsigned long long)__builtin_popcount(   \
                                       mask),                                \
                                   __ATOMIC_RELAXED);                        \
                for (j = 0; j < LANES; ++j) {                                \
                    st[i + j] = (mask >> j & 1u)                             \
                                    ? (int)AOA_OK                            \
                                    : ONE(pos, az, el, dir, m, COUNT, EXTRA, \
                                          i + j, work, out);                 \
                }                                                            \
            }                                                                \
        }                                                                    \
        free(raw);                                                           \
        for (c = i; c < n; ++c) {                                            \
            st[c] = ONE(pos, az, el, dir, m, COUNT, EXTRA, c, work, out);    \
        }                                                                    \
    }

#define CIS_ONE(T, SFX, VEC, STATE, RESULT)                                  \
    static int cis_one_##SFX(const T *pos, const T *az, const T *el,         \
                             const T *dir, size_t m, unsigned iterations,    \
                             const T *init, size_t i, STATE *work, T *out)   \
    {                                                                        \
        const VEC *p = (const VEC *)(pos + i * m * 3u);                     \
        const T *i3 = init != NULL ? init + i * 3u : NULL;                   \
        RESULT *o = (RESULT *)(void *)(out + i * 6u);                        \
        if (dir != NULL) {                                                   \
            return (int)aoa_cis_dir_##SFX(p,                                 \
                                          (const VEC *)(dir + i * m * 3u),   \
                                          m, iterations, i3, work, o);       \
        }                                                                    \
        return (int)aoa_cis_##SFX(p, az + i * m, el + i * m, m, iterations,  \
                                  i3, work, o);                              \
    }

CIS_ONE(double, f64, vec3_f64, aoa_state_f64, aoa_cis_result_f64)
CIS_ONE(float, f32, vec3_f32, aoa_state_f32, aoa_cis_result_f32)

#if defined(WITH_AVX2)
#define CIS_KERNEL_f64 aoa_simdk_avx2_cis_f64
#define CIS_KERNEL_f32 aoa_simdk_avx2_cis_f32
#define BATCH_ISA (active == AOA_SIMD_AVX2)
#elif defined(WITH_NEON)
#define CIS_KERNEL_f64 aoa_simdk_neon_cis_f64
#define CIS_KERNEL_f32 aoa_simdk_neon_cis_f32
#define BATCH_ISA (active == AOA_SIMD_NEON)
#else
#define CIS_KERNEL_f64(...) 0u
#define CIS_KERNEL_f32(...) 0u
#define BATCH_ISA 0
#endif

LANE_BATCH(cis, double, f64, 4u, BATCH_ISA, CIS_KERNEL_f64, cis_one_f64,
           aoa_state_f64, iterations, AOA_MAX_ITERATIONS, init, 3u, 6u)
LANE_BATCH(cis, float, f32, 8u, BATCH_ISA, CIS_KERNEL_f32, cis_one_f32,
           aoa_state_f32, iterations, AOA_MAX_ITERATIONS, init, 3u, 6u)

/* MSD-WLS: the scalar core for one case, and the kernels. */
#define WLS_ONE(T, SFX, VEC)                                                 \
    static int wls_one_##SFX(const T *pos, const T *az, const T *el,         \
                             const T *dir, size_t m, unsigned passes,        \
                             const T *sigma, size_t i,                       \
                             aoa_state_##SFX *work, T *out)                  \
    {                                                                        \
        const VEC *p = (const VEC *)(pos + i * m * 3u);                     \
        const T *s2 = sigma != NULL ? sigma + i * 2u : NULL;                 \
        aoa_msd_wls_result_##SFX *o =                                        \
            (aoa_msd_wls_result_##SFX *)(void *)(out + i * 10u);             \
        if (dir != NULL) {                                                   \
            return (int)aoa_msd_wls_dir_##SFX(                               \
                p, (const VEC *)(dir + i * m * 3u), m, passes, s2, work, o); \
        }                                                                    \
        return (int)aoa_msd_wls_##SFX(p, az + i * m, el + i * m, m, passes,  \
                                      s2, work, o);                          \
    }

WLS_ONE(double, f64, vec3_f64)
WLS_ONE(float, f32, vec3_f32)

#if defined(WITH_AVX2)
#define WLS_KERNEL_f64 aoa_simdk_avx2_msd_wls_f64
#define WLS_KERNEL_f32 aoa_simdk_avx2_msd_wls_f32
#elif defined(WITH_NEON)
#define WLS_KERNEL_f64 aoa_simdk_neon_msd_wls_f64
#define WLS_KERNEL_f32 aoa_simdk_neon_msd_wls_f32
#else
#define WLS_KERNEL_f64(...) 0u
#define WLS_KERNEL_f32(...) 0u
#endif

LANE_BATCH(msd_wls, double, f64, 4u, BATCH_ISA, WLS_KERNEL_f64, wls_one_f64,
           aoa_state_f64, passes, AOA_MAX_PASSES, sigma, 2u, 10u)
LANE_BATCH(msd_wls, float, f32, 8u, BATCH_ISA, WLS_KERNEL_f32, wls_one_f32,
           aoa_state_f32, passes, AOA_MAX_PASSES, sigma, 2u, 10u)
