/* SPDX-License-Identifier: MIT */
/*
 * The host extension's lane-parallel batch path (issue 27): MSD-LS, CIS and
 * MSD-WLS over a batch of independent cases, 4 (double) or 8 (float) per
 * vector,
 * with the scalar core's bits.  Not part of the C library (the firmware
 * core knows nothing of it): pyaoa/meson.build links it into pyaoa._core
 * only.  dispatch.c chooses the instruction set at run time.
 */
#ifndef AOA_SIMD_H
#define AOA_SIMD_H

#include <stddef.h>

#include "aoa3d.h"

/* The paths, in aoa_simd_path's numbering. */
enum { AOA_SIMD_SCALAR = 0, AOA_SIMD_AVX2 = 1, AOA_SIMD_NEON = 2 };

/* The best path this build and this CPU offer. */
int aoa_simd_best(void);
/* Choose the path from the environment (AOA3D_SIMD: "0", "scalar", "off"
 * force the scalar core; unset or anything else: aoa_simd_best).  Returns
 * the active path. */
int aoa_simd_init(void);
/* Set the active path (clamped: a path the CPU lacks gives the scalar
 * one); returns the active path. */
int aoa_simd_set(int path);
int aoa_simd_path(void);
/* How many cases the kernels have solved since the import (tests). */
unsigned long long aoa_simd_solved(void);
/* "scalar", "avx2", "neon". */
const char *aoa_simd_name(int path);

/* n cases of aoa_msd_ls (dir NULL: az, el (n, m)) or aoa_msd_ls_dir (dir
 * (n, m, 3), az and el unused): case i's positions at pos + i m 3, its
 * fix to out + 3 i, its status to st[i]; the same bits, statuses and NaNs
 * as n calls of the scalar core, whatever the path. */
void aoa_simd_msd_ls_f64(const double *pos, const double *az,
                         const double *el, const double *dir, size_t m,
                         size_t n, double *out, int *st);
void aoa_simd_msd_ls_f32(const float *pos, const float *az,
                         const float *el, const float *dir, size_t m,
                         size_t n, float *out, int *st);

/* n cases of aoa_cis (dir NULL) or aoa_cis_dir, laid out as for msd_ls;
 * init NULL or n x 3 starting points; work: a state for the scalar core's
 * cases; out: n results (aoa_cis_result_*: 6 reals each). */
void aoa_simd_cis_f64(const double *pos, const double *az, const double *el,
                      const double *dir, size_t m, unsigned iterations,
                      const double *init, size_t n, aoa_state_f64 *work,
                      double *out, int *st);
void aoa_simd_cis_f32(const float *pos, const float *az, const float *el,
                      const float *dir, size_t m, unsigned iterations,
                      const float *init, size_t n, aoa_state_f32 *work,
                      float *out, int *st);
/* n cases of aoa_msd_wls (dir NULL) or aoa_msd_wls_dir: sigma NULL or
 * n x 2; out: n results (aoa_msd_wls_result_*: 10 reals each). */
void aoa_simd_msd_wls_f64(const double *pos, const double *az,
                          const double *el, const double *dir, size_t m,
                          unsigned passes, const double *sigma, size_t n,
                          aoa_state_f64 *work, double *out, int *st);
void aoa_simd_msd_wls_f32(const float *pos, const float *az,
                          const float *el, const float *dir, size_t m,
                          unsigned passes, const float *sigma, size_t n,
                          aoa_state_f32 *work, float *out, int *st);
/* Bytes of scratch a CIS or MSD-WLS kernel call needs for m UAVs (aligned to 32). */
#define AOA_SIMD_CIS_SCRATCH(m) ((size_t)(m) * 10u * 32u)

/* The kernels (kernels.c, one set per ISA): LANES cases each, the mask of
 * the cases solved (the rest are for the scalar core). */
#define AOA_SIMD_KERNELS(isa)                                               \
    unsigned aoa_simdk_##isa##_msd_ls_f64(const double *pos,                \
                                          const double *az,                 \
                                          const double *el, size_t m,       \
                                          double *out);                     \
    unsigned aoa_simdk_##isa##_msd_ls_dir_f64(                              \
        const double *pos, const double *dir, size_t m, double *out);       \
    unsigned aoa_simdk_##isa##_msd_ls_f32(const float *pos,                 \
                                          const float *az, const float *el, \
                                          size_t m, float *out);            \
    unsigned aoa_simdk_##isa##_msd_ls_dir_f32(                              \
        const float *pos, const float *dir, size_t m, float *out);      \
    unsigned aoa_simdk_##isa##_cis_f64(                                     \
        const double *pos, const double *az, const double *el,              \
        const double *dir, size_t m, unsigned iterations,                   \
        const double *init, void *scratch, double *out);                    \
    unsigned aoa_simdk_##isa##_cis_f32(                                     \
        const float *pos, const float *az, const float *el,                 \
        const float *dir, size_t m, unsigned iterations, const float *init, \
        void *scratch, float *out);                                     \
    unsigned aoa_simdk_##isa##_msd_wls_f64(                                 \
        const double *pos, const double *az, const double *el,              \
        const double *dir, size_t m, unsigned passes, const double *sigma,  \
        void *scratch, double *out);                                        \
    unsigned aoa_simdk_##isa##_msd_wls_f32(                                 \
        const float *pos, const float *az, const float *el,                 \
        const float *dir, size_t m, unsigned passes, const float *sigma,    \
        void *scratch, float *out);
AOA_SIMD_KERNELS(avx2)
AOA_SIMD_KERNELS(neon)

#endif /* AOA_SIMD_H */
