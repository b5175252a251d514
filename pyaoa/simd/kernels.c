/* SPDX-License-Identifier: MIT */
/*
 * The batch kernels (kernel.template.c) instantiated for one instruction
 * set, both precisions: 256-bit lanes, 4 doubles or 8 floats.  meson
 * compiles this file once per ISA with KERNEL_ISA set (avx2: with -mavx2
 * and without FMA, x86-64 only; neon: AArch64's baseline), each into its
 * own object with its own names (aoa_simdk_<isa>_msd_ls_f64, ...);
 * dispatch.c calls a set only after checking the CPU has that ISA.
 * Compiled with -ffp-contract=off (pyaoa/meson.build); stops here if the
 * compiler would fuse or reassociate.
 */
#include <math.h>   /* INFINITY */
#include <stdint.h>

#include "aoa3d.h"
#include "aoa_simd.h"

#if defined(__FAST_MATH__) || defined(__FINITE_MATH_ONLY__) && __FINITE_MATH_ONLY__
#error "the SIMD kernels need IEEE evaluation (no -ffast-math)"
#endif
#if defined(__FMA__) && !defined(AOA_SIMD_FMA_TARGET_OK)
/* -mfma is harmless under -ffp-contract=off, but nothing needs it: keep
 * the kernels' target flags to what dispatch.c checks. */
#error "compile the SIMD kernels without -mfma"
#endif

#if !defined(KERNEL_ISA)
#error "define KERNEL_ISA (avx2 or neon)"
#endif
#define KCAT3(a, b, c) a##b##c
#define KNAME(isa, n) KCAT3(aoa_simdk_, isa, n)
#define KNAME2(isa, n) KNAME(isa, n)

#if defined(__AVX__)
#include <immintrin.h>
#elif defined(__aarch64__)
#include <arm_neon.h>
#endif

/* ---- double: 4 lanes ---------------------------------------------- */
typedef double vf64 __attribute__((vector_size(32)));
typedef uint64_t vu64 __attribute__((vector_size(32)));
typedef int64_t vs64 __attribute__((vector_size(32)));

static inline vf64 ksqrt_f64(vf64 x)
{
#if defined(__AVX__)
    return (vf64)_mm256_sqrt_pd((__m256d)x);
#elif defined(__aarch64__)
    typedef double h2 __attribute__((vector_size(16)));
    vf64 r;
    h2 lo = {x[0], x[1]}, hi = {x[2], x[3]};
    lo = (h2)vsqrtq_f64((float64x2_t)lo);
    hi = (h2)vsqrtq_f64((float64x2_t)hi);
    r[0] = lo[0]; r[1] = lo[1]; r[2] = hi[0]; r[3] = hi[1];
    return r;
#else
    vf64 r;
    int j;
    for (j = 0; j < 4; ++j) r[j] = sqrt(x[j]);
    return r;
#endif
}

/* Four lanes at p, p + s, p + 2 s, p + 3 s. */
#define VLOAD_F64(p, s)                                                     \
    ((vf64){(p)[0], (p)[(s)], (p)[2u * (s)], (p)[3u * (s)]})

#define T double
#define VLOAD VLOAD_F64
#define SFX(name) name##_f64
#define KFX(name) KNAME2(KERNEL_ISA, _##name##_f64)
#define LANES 4u
#define VT vf64
#define VU vu64
#define VS vs64
#define VSQRT ksqrt_f64
#define UBITS uint64_t
#define LIT(x) AOA_EXACT_F64(x)
#define RCOND_MIN AOA_RCOND_MIN_F64
#define ANGLE_LIMIT AOA_ANGLE_LIMIT_F64
#define NORMAL_MIN AOA_EXACT_F64(0x1p-1022)
#define HALF_PI AOA_EXACT_F64(0x1.921fb54442d18p+0)
#define MIN_COS2 AOA_WLS_MIN_COS2_F64
#define UNIT_ROUNDOFF AOA_EXACT_F64(0x1p-53)
#include "kernel.template.c"
#undef T
#undef VLOAD
#undef SFX
#undef KFX
#undef LANES
#undef VT
#undef VU
#undef VS
#undef VSQRT
#undef UBITS
#undef LIT
#undef RCOND_MIN
#undef ANGLE_LIMIT
#undef NORMAL_MIN
#undef HALF_PI
#undef MIN_COS2
#undef UNIT_ROUNDOFF

/* ---- float: 8 lanes ----------------------------------------------- */
typedef float vf32 __attribute__((vector_size(32)));
typedef uint32_t vu32 __attribute__((vector_size(32)));
typedef int32_t vs32 __attribute__((vector_size(32)));

static inline vf32 ksqrt_f32(vf32 x)
{
#if defined(__AVX__)
    return (vf32)_mm256_sqrt_ps((__m256)x);
#elif defined(__aarch64__)
    typedef float h4 __attribute__((vector_size(16)));
    vf32 r;
    h4 lo = {x[0], x[1], x[2], x[3]}, hi = {x[4], x[5], x[6], x[7]};
    int j;
    lo = (h4)vsqrtq_f32((float32x4_t)lo);
    hi = (h4)vsqrtq_f32((float32x4_t)hi);
    for (j = 0; j < 4; ++j) { r[j] = lo[j]; r[j + 4] = hi[j]; }
    return r;
#else
    vf32 r;
    int j;
    for (j = 0; j < 8; ++j) r[j] = sqrtf(x[j]);
    return r;
#endif
}

#define VLOAD_F32(p, s)                                                     \
    ((vf32){(p)[0], (p)[(s)], (p)[2u * (s)], (p)[3u * (s)], (p)[4u * (s)],   \
            (p)[5u * (s)], (p)[6u * (s)], (p)[7u * (s)]})

#define T float
#define VLOAD VLOAD_F32
#define SFX(name) name##_f32
#define KFX(name) KNAME2(KERNEL_ISA, _##name##_f32)
#define LANES 8u
#define VT vf32
#define VU vu32
#define VS vs32
#define VSQRT ksqrt_f32
#define UBITS uint32_t
#define LIT(x) x##f
#define RCOND_MIN AOA_RCOND_MIN_F32
#define ANGLE_LIMIT AOA_ANGLE_LIMIT_F32
#define NORMAL_MIN 0x1p-126f
#define HALF_PI 1.57079637f
#define MIN_COS2 AOA_WLS_MIN_COS2_F32
#define UNIT_ROUNDOFF 0x1p-24f
#include "kernel.template.c"
