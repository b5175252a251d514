/* SPDX-License-Identifier: MIT */
/*
 * Floating-point build guard: the first and the last include of every
 * translation unit of the core (aoa_f32.c, aoa_f64.c, sincos.c, status.c).
 * Bit-exactness needs plain IEEE-754 evaluation of + - * / and sqrt in the
 * order written; the including project's flags must not change that.  This
 * header makes the sources enforce it themselves:
 *
 *  - flags a pragma can undo are undone for the core's functions:
 *    GCC `#pragma GCC optimize` (fused multiply-add off, no reassociation,
 *    no reciprocals, signed zeros, no math errno: covers
 *    -funsafe-math-optimizations, -ffp-contract=fast, GCC's default
 *    contraction in the gnu* modes); clang `fp contract(off)`,
 *    `fp reassociate(off)` and, where clang honours it (x86, SystemZ,
 *    PowerPC), `float_control(precise, on)`; on the other targets (Arm,
 *    AArch64, RISC-V: float_control is ignored there with a warning, an
 *    error under -Werror) `fp exceptions(maytrap)`, see below.  GCC keeps its
 *    __ASSOCIATIVE_MATH__ / __RECIPROCAL_MATH__ macros in step with the
 *    pragma, so they are checked after it: if the pragma did not take, the
 *    build stops instead of producing other bits.
 *  - flags that cannot be undone stop the build with an #error naming them:
 *    -ffast-math / -Ofast (besides code generation it links crtfastmath,
 *    which turns on flush-to-zero for the whole program) and
 *    -ffinite-math-only (the NaN checks' premise), and an excess-precision
 *    evaluation (FLT_EVAL_METHOD other than 0: x87).  Exception: GCC for
 *    32-bit Arm bare metal with -DAOA_UNDO_FAST_MATH (below): the pragma
 *    undoes -ffast-math and -ffinite-math-only for the core's functions,
 *    also through -flto with -ffast-math callers and an -Ofast link
 *    (golden runs of Betaflight-like LTO images on the M4F and M7:
 *    tests/consumers/betaflight/).
 *  - -fsingle-precision-constant cannot reach the constants: every
 *    double constant of the core is a long double literal cast to double
 *    (AOA_EXACT_F64: hex where the value is not exact in float; exact
 *    either way; the flag shortens unsuffixed constants only), so nor
 *    does -Wdouble-promotion see a float constant promoted.
 *  - clang's -ffp-contract=fast ignores the contract pragma (by its
 *    documentation) and has no macro.  On Arm M-profile exceptions(maytrap)
 *    keeps it from fusing (golden runs on the M7); on AArch64, and on x86
 *    with -mfma, it still fuses.  The build descriptions (meson, CMake,
 *    aoa3d.mk) put -ffp-contract=off after the project's flags.
 *  - cost of exceptions(maytrap) at default flags, clang 14 (instructions,
 *    bench image under QEMU): M4F +2.7 % for MSD-LS at M = 20, +2 % over all
 *    the bench windows (up to +50 % on a small CIS solve); M7 +16 % and
 *    +19 %.  GCC's and clang-x86's object code are unchanged.
 *  - on Arm, AArch64 and RISC-V clang has no push/pop for the fp pragmas:
 *    code a unity build appends after a core file stays contract(off),
 *    reassociate(off), exceptions(maytrap) (exact, slower; never wrong).
 *
 * Usage: `#include "aoa_build_guard.h"` before anything else, and again as
 * the last line: the first include checks and pushes the options, the
 * second pops them (so a unity build that appends other code after a core
 * file gets its own options back).  No include guard, on purpose.
 */
#ifndef AOA_BUILD_GUARD_OPEN
#define AOA_BUILD_GUARD_OPEN

#include <float.h> /* FLT_EVAL_METHOD */

/* AOA_UNDO_FAST_MATH (defined by the integrator, -D anywhere on the
 * command line) with GCC for 32-bit Arm bare metal (arm-none-eabi:
 * Betaflight): -ffast-math and -ffinite-math-only are undone by the pragma
 * below for the core's functions and checked after it; elsewhere, and
 * without the define, they stop here.  The define vouches for the link:
 * -ffast-math, -Ofast or -funsafe-math-optimizations on the link line
 * bring in crtfastmath.o there too, whose constructor sets FPSCR.FZ
 * (flush-to-zero: a subnormal intermediate becomes 0; measured with a
 * trial direction form that divided by |v|^2: 733 and 732 of 734 golden
 * cases on the M4F and M7), unless the image links with -nostartfiles (Betaflight does) or its
 * start code runs no .init_array. */
#if defined(AOA_UNDO_FAST_MATH) && defined(__GNUC__) && \
    !defined(__clang__) && defined(__arm__) && !defined(__linux__)
#define AOA_BUILD_GUARD_GCC_ARM
#endif
#if defined(__FAST_MATH__) && !defined(AOA_BUILD_GUARD_GCC_ARM)
#error "aoa3d: compiled with -ffast-math (or -Ofast): results would differ from the golden bits and NaN inputs pass unseen; build csrc/*.c without it (append -fno-fast-math; GCC for Arm bare metal: or -DAOA_UNDO_FAST_MATH, see docs/INTEGRATION.md)"
#endif
#if defined(__FINITE_MATH_ONLY__) && __FINITE_MATH_ONLY__ && \
    !defined(AOA_BUILD_GUARD_GCC_ARM)
#error "aoa3d: compiled with -ffinite-math-only: the core rejects NaN and infinity and must see them; build csrc/*.c without it (append -fno-finite-math-only; GCC for Arm bare metal: or -DAOA_UNDO_FAST_MATH, see docs/INTEGRATION.md)"
#endif
/* 0: each type evaluates in itself; 16 (GCC, targets with half-precision
 * arithmetic) says the same of float and double.  2 is x87. */
#if !defined(FLT_EVAL_METHOD) || (FLT_EVAL_METHOD != 0 && FLT_EVAL_METHOD != 16)
#error "aoa3d: FLT_EVAL_METHOD is not 0 (x87 excess precision?): the results would not be bit-exact; build with SSE2 arithmetic (-msse2 -mfpmath=sse)"
#endif

#if defined(__clang__)
#if defined(__x86_64__) || defined(__i386__) || defined(__s390x__) || \
    defined(__powerpc__)
/* honoured where clang has strict floating point (clang 14: x86, SystemZ,
 * PowerPC); elsewhere ignored with a -Wignored-pragmas warning */
#pragma float_control(precise, on, push)
#define AOA_BUILD_GUARD_FLOAT_CONTROL
#endif
#pragma clang fp contract(off)
#pragma clang fp reassociate(off)
#if !defined(AOA_BUILD_GUARD_FLOAT_CONTROL)
/* Arm, AArch64, RISC-V ...: no float_control, and -freciprocal-math,
 * -fno-signed-zeros, -funsafe-math-optimizations have no macro and no pragma
 * of their own (clang 14: -freciprocal-math alone turns 8 of the 63 vdiv.f32
 * of aoa_f32.c into multiplies; 713-720 of 734 golden cases).  With
 * exceptions(maytrap) every + - * / and sqrt is a constrained operation,
 * which the optimiser neither turns into a reciprocal multiply nor reorders
 * (golden runs on the Cortex-M3, M4F, M33, M7 and M55:
 * firmware_example/run_matrix.py --clang-arm). */
#if __clang_major__ < 12 /* the pragma came in clang 12 (Apple's numbering is
                           * ahead: its 12 rejects the pragma, which stops too) */
#error "aoa3d: clang older than 12 lacks '#pragma clang fp exceptions', which the core needs on this target to keep -freciprocal-math and similar flags from changing the results; build csrc/*.c with clang 12 or later"
#endif
#pragma clang fp exceptions(maytrap)
#endif
#elif defined(__GNUC__)
#pragma GCC push_options
/* one pragma: the whole of -ffast-math off first (it turns math-errno back
 * on; "no-math-errno" later turns it off), then the single options, then
 * what -fno-fast-math leaves (-fcx-limited-range).  GCC 12.2, measured:
 * split over two pragmas, the code was right but __FINITE_MATH_ONLY__ or
 * __ASSOCIATIVE_MATH__ stayed stale; after pop_options __FAST_MATH__ is
 * not defined again (the options are restored), so in a unity build a
 * second core file after the first sees no __FAST_MATH__.  At the
 * default flags every option is already so: same object code. */
#if defined(__ARM_FEATURE_MVE) && (__ARM_FEATURE_MVE & 2)
/* Armv8.1-M with MVE floating point (Cortex-M55, M85): GCC 12 vectorises
 * at -O2 (one 4-lane vadd.f32 in the direction forms' sweep), and MVE
 * floating-point instructions flush subnormals (they use the standard FP
 * mode, not FPSCR.FZ): 8 of the 794 golden cases (subnormal direction
 * components) differed on the M55 under QEMU.  So no vectorisation in the
 * core there (measured: 794 of 794 with it).  The same list as below,
 * plus the one option: one pragma (see above). */
#pragma GCC optimize("no-fast-math", "fp-contract=off",                  \
                     "no-unsafe-math-optimizations", "no-associative-math", \
                     "no-reciprocal-math", "signed-zeros", "trapping-math", \
                     "no-math-errno", "no-finite-math-only",              \
                     "no-cx-limited-range", "no-tree-vectorize")
#else
#pragma GCC optimize("no-fast-math", "fp-contract=off",                  \
                     "no-unsafe-math-optimizations", "no-associative-math", \
                     "no-reciprocal-math", "signed-zeros", "trapping-math", \
                     "no-math-errno", "no-finite-math-only",              \
                     "no-cx-limited-range")
#endif
#if defined(__ASSOCIATIVE_MATH__) || defined(__RECIPROCAL_MATH__)
#error "aoa3d: #pragma GCC optimize did not undo -funsafe-math-optimizations (-fassociative-math, -freciprocal-math) for the core; build csrc/*.c without them"
#endif
/* GCC keeps __FAST_MATH__ and __FINITE_MATH_ONLY__ in step with the pragma
 * too (GCC 12: after it neither is set) */
#if defined(__FAST_MATH__) || \
    (defined(__FINITE_MATH_ONLY__) && __FINITE_MATH_ONLY__)
#error "aoa3d: #pragma GCC optimize did not undo -ffast-math / -ffinite-math-only for the core; build csrc/*.c without them (append -fno-fast-math)"
#endif
#else
#pragma STDC FP_CONTRACT OFF
#endif

#else /* second include: the end of the translation unit */
#undef AOA_BUILD_GUARD_OPEN
#undef AOA_BUILD_GUARD_GCC_ARM

#if defined(AOA_BUILD_GUARD_FLOAT_CONTROL)
#undef AOA_BUILD_GUARD_FLOAT_CONTROL
#pragma float_control(pop)
#elif defined(__GNUC__) && !defined(__clang__)
#pragma GCC pop_options
#endif

#endif /* AOA_BUILD_GUARD_OPEN */
