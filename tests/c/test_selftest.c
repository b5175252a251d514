/*
 * The boot-time self-test, aoa_selftest_f32 / aoa_selftest_f64.
 *
 * Built three times by tests/meson.build:
 *  - test_selftest: against the library; every case passes (AOA_OK,
 *    *failed = the number of cases), and the argument errors are statuses;
 *  - test_selftest_ulp, test_selftest_sign: with their own copy of
 *    csrc/selftest.c compiled with AOA_SELFTEST_FLIP_CASE (one expected
 *    bit pattern changed by one ulp, or its sign bit flipped) and
 *    EXPECT_FAIL_CASE = that case: the self-test must report
 *    AOA_ERR_SELFTEST naming that case, in both precisions.  So the
 *    comparison is shown to catch a one-bit difference; if it did not,
 *    these tests fail.
 * test_selftest also changes the FPU's rounding mode (fesetround, where
 * the target has FE_TOWARDZERO / FE_UPWARD): the arithmetic then gives
 * other bits, which the self-test must report, as on a board whose start
 * code left the FPU in another mode.  Only where the mode really takes
 * effect: 1/3 is probed first (valgrind, for one, computes every SSE
 * operation rounded to nearest whatever the mode; then the check is
 * skipped with a note).
 */
#include <fenv.h>
#include <stdio.h>

#include "aoa3d.h"
#include "check.h"

static aoa_state_f32 work32; /* static: a state is 10 kB at 256 UAVs */
static aoa_state_f64 work64;

#ifndef EXPECT_FAIL_CASE
/* 1/3 in the current rounding mode; the volatile operands keep the
 * division at run time. */
static volatile float one_f = 1.0f, three_f = 3.0f;
static volatile double one_d = 1.0, three_d = 3.0;

static int float_third_is(float want)
{
    const float q = one_f / three_f;
    return q == want;
}

static int double_third_is(double want)
{
    const double q = one_d / three_d;
    return q == want;
}
#endif

#define N_CASES 8u /* the cases of csrc/selftest_vectors.h */

int main(void)
{
    unsigned failed = 12345u;
    aoa_status st;

#ifdef EXPECT_FAIL_CASE
    st = aoa_selftest_f32(&work32, &failed);
    CHECK_MSG(st == AOA_ERR_SELFTEST, "f32: %s", aoa_status_name(st));
    CHECK_MSG(failed == (unsigned)(EXPECT_FAIL_CASE), "f32: failed = %u",
              failed);
    failed = 12345u;
    st = aoa_selftest_f64(&work64, &failed);
    CHECK_MSG(st == AOA_ERR_SELFTEST, "f64: %s", aoa_status_name(st));
    CHECK_MSG(failed == (unsigned)(EXPECT_FAIL_CASE), "f64: failed = %u",
              failed);
    /* without the out-parameter: the same status */
    CHECK(aoa_selftest_f32(&work32, NULL) == AOA_ERR_SELFTEST);
    return check_report("test_selftest (a changed expected value is caught)");
#else
    st = aoa_selftest_f32(&work32, &failed);
    CHECK_MSG(st == AOA_OK, "f32: %s, first failing case %u",
              aoa_status_name(st), failed);
    CHECK_MSG(failed == N_CASES, "f32: failed = %u", failed);
    failed = 12345u;
    st = aoa_selftest_f64(&work64, &failed);
    CHECK_MSG(st == AOA_OK, "f64: %s, first failing case %u",
              aoa_status_name(st), failed);
    CHECK_MSG(failed == N_CASES, "f64: failed = %u", failed);
    CHECK(aoa_selftest_f32(&work32, NULL) == AOA_OK);
    CHECK(aoa_selftest_f64(&work64, NULL) == AOA_OK);
    /* twice in a row: the work state's old contents do not matter */
    CHECK(aoa_selftest_f32(&work32, NULL) == AOA_OK);

    /* argument errors: statuses, *failed = the number of cases */
    failed = 0u;
    CHECK(aoa_selftest_f32(NULL, &failed) == AOA_ERR_NULL);
    CHECK(failed == N_CASES);
    CHECK(aoa_selftest_f64(NULL, NULL) == AOA_ERR_NULL);
    CHECK(aoa_selftest_sized_f32(&work32, &failed, (size_t)AOA_MAX_UAVS + 1u,
                                 sizeof work32) == AOA_ERR_CAPACITY);
    CHECK(aoa_selftest_sized_f64(&work64, NULL, (size_t)AOA_MAX_UAVS,
                                 sizeof work64 + 8u) == AOA_ERR_CAPACITY);
    /* and the state is usable after it (reset first) */
    CHECK(aoa_reset_f32(&work32) == AOA_OK);
    CHECK(aoa_selftest_f32(&work32, NULL) == AOA_OK);
    CHECK(aoa_status_name(AOA_ERR_SELFTEST)[0] == 'A');

    /* another rounding mode: other bits, caught (then back to nearest) */
#ifdef FE_TOWARDZERO
    if (fesetround(FE_TOWARDZERO) == 0) {
        /* 1/3 toward zero is 0x3eaaaaaa (to nearest: ...ab) */
        const int takes_effect = float_third_is(0x1.555554p-2f);
        st = aoa_selftest_f32(&work32, &failed);
        CHECK(fesetround(FE_TONEAREST) == 0);
        if (takes_effect) {
            CHECK_MSG(st == AOA_ERR_SELFTEST, "f32, round toward zero: %s",
                      aoa_status_name(st));
        } else {
            printf("note: FE_TOWARDZERO has no effect here; not checked\n");
        }
    }
#endif
#ifdef FE_UPWARD
    if (fesetround(FE_UPWARD) == 0) {
        /* 1/3 upward is 0x3fd5555555555556 (to nearest: ...55) */
        const int takes_effect = double_third_is(0x1.5555555555556p-2);
        st = aoa_selftest_f64(&work64, &failed);
        CHECK(fesetround(FE_TONEAREST) == 0);
        if (takes_effect) {
            CHECK_MSG(st == AOA_ERR_SELFTEST, "f64, round upward: %s",
                      aoa_status_name(st));
        } else {
            printf("note: FE_UPWARD has no effect here; not checked\n");
        }
    }
#endif
    CHECK(aoa_selftest_f32(&work32, NULL) == AOA_OK); /* nearest again */
    return check_report("test_selftest");
#endif
}
