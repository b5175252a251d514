/* SPDX-License-Identifier: MIT */
/*
 * fp_rates: this x86-64 machine's clock and the issue rate of its floating-
 * point units, measured (bench/pyaoa_bench/fpunits.py turns them into the
 * limit a batch kernel could reach).  Compile with -O2 -mavx2 -mno-fma -fno-math-errno -fno-tree-vectorize
 * (else GCC packs the scalar chains into vectors) -std=c11.
 *
 * Clock: a chain of 100 dependent integer adds per loop pass (one cycle
 * each on every x86-64 core); ns per add = 1 / GHz.
 * Rates: for add, mul, div and sqrt on scalar double (sd), scalar float
 * (ss), 128-bit (pd, ps) and 256-bit (pd256, ps256) operands, 12
 * independent accumulators (more than latency x issue width on any core of
 * the last decade), so the loop runs at the unit's throughput; printed as
 * cycles per instruction (the reciprocal throughput).
 * Every figure is the best of 25 timed passes of about 2 ms (the least
 * disturbed by other processes on a shared machine).
 *
 * Output lines: "clock_ghz G" and "rate CLASS WIDTH CYCLES_PER_INSTR".
 */
#define _POSIX_C_SOURCE 199309L
#include <immintrin.h>
#include <stdio.h>
#include <time.h>

static double now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static volatile double sink;

static double chain_ns(long n)
{
    long x = 0, i;
    double t0 = now();
    for (i = 0; i < n; ++i) {
        __asm__ volatile(".rept 100\n\taddq $1, %0\n\t.endr" : "+r"(x));
    }
    sink = (double)x;
    return (now() - t0) * 1e9 / ((double)n * 100.0);
}

/* 12 accumulators of type V, each updated by OP per pass.  Each starts
 * from its own value (equal ones would be merged by the compiler into one
 * chain) and each reaches the sink. */
#define KERNEL(NAME, V, INIT, OP)                                           \
    static double NAME(long n)                                              \
    {                                                                       \
        V a0 = INIT(0), a1 = INIT(1), a2 = INIT(2), a3 = INIT(3);           \
        V a4 = INIT(4), a5 = INIT(5), a6 = INIT(6), a7 = INIT(7);           \
        V a8 = INIT(8), a9 = INIT(9), a10 = INIT(10), a11 = INIT(11);       \
        long i;                                                             \
        double t0 = now();                                                  \
        for (i = 0; i < n; ++i) {                                           \
            a0 = OP(a0); a1 = OP(a1); a2 = OP(a2); a3 = OP(a3);             \
            a4 = OP(a4); a5 = OP(a5); a6 = OP(a6); a7 = OP(a7);             \
            a8 = OP(a8); a9 = OP(a9); a10 = OP(a10); a11 = OP(a11);         \
        }                                                                   \
        t0 = (now() - t0) * 1e9 / ((double)n * 12.0);                       \
        sink = FIRST(a0) + FIRST(a1) + FIRST(a2) + FIRST(a3) + FIRST(a4) +  \
               FIRST(a5) + FIRST(a6) + FIRST(a7) + FIRST(a8) + FIRST(a9) +  \
               FIRST(a10) + FIRST(a11);                                     \
        return t0;                                                          \
    }

/* the operand: near 1 so that no value under- or overflows (a subnormal
 * would take a slow path) and no op is trivial */
#define C64 1.0000001
#define C32 1.0001f
#define ADD_SD(a) ((a) + 1e-9)
#define MUL_SD(a) ((a) * C64)
#define DIV_SD(a) ((a) / C64)
#define SQRT_SD(a) __builtin_sqrt(a)
#define ADD_SS(a) ((a) + 1e-6f)
#define MUL_SS(a) ((a) * C32)
#define DIV_SS(a) ((a) / C32)
#define SQRT_SS(a) __builtin_sqrtf(a)
#define ADD_PD(a) _mm_add_pd(a, _mm_set1_pd(1e-9))
#define MUL_PD(a) _mm_mul_pd(a, _mm_set1_pd(C64))
#define DIV_PD(a) _mm_div_pd(a, _mm_set1_pd(C64))
#define SQRT_PD(a) _mm_sqrt_pd(a)
#define ADD_PS(a) _mm_add_ps(a, _mm_set1_ps(1e-6f))
#define MUL_PS(a) _mm_mul_ps(a, _mm_set1_ps(C32))
#define DIV_PS(a) _mm_div_ps(a, _mm_set1_ps(C32))
#define SQRT_PS(a) _mm_sqrt_ps(a)
#define ADD_PD256(a) _mm256_add_pd(a, _mm256_set1_pd(1e-9))
#define MUL_PD256(a) _mm256_mul_pd(a, _mm256_set1_pd(C64))
#define DIV_PD256(a) _mm256_div_pd(a, _mm256_set1_pd(C64))
#define SQRT_PD256(a) _mm256_sqrt_pd(a)
#define ADD_PS256(a) _mm256_add_ps(a, _mm256_set1_ps(1e-6f))
#define MUL_PS256(a) _mm256_mul_ps(a, _mm256_set1_ps(C32))
#define DIV_PS256(a) _mm256_div_ps(a, _mm256_set1_ps(C32))
#define SQRT_PS256(a) _mm256_sqrt_ps(a)

#define FOUR(W, V, INIT)                                                    \
    KERNEL(add_##W, V, INIT, ADD_##W)                                       \
    KERNEL(mul_##W, V, INIT, MUL_##W)                                       \
    KERNEL(div_##W, V, INIT, DIV_##W)                                       \
    KERNEL(sqrt_##W, V, INIT, SQRT_##W)

#define I_SD(k) (1.5 + 0.01 * (k))
#define I_SS(k) (1.5f + 0.01f * (float)(k))
#define I_PD(k) _mm_set1_pd(I_SD(k))
#define I_PS(k) _mm_set1_ps(I_SS(k))
#define I_PD256(k) _mm256_set1_pd(I_SD(k))
#define I_PS256(k) _mm256_set1_ps(I_SS(k))

#define FIRST(a) first(a)
static double first_d(double a) { return a; }
static double first_f(float a) { return (double)a; }
static double first_pd(__m128d a) { return _mm_cvtsd_f64(a); }
static double first_ps(__m128 a) { return (double)_mm_cvtss_f32(a); }
static double first_pd256(__m256d a)
{
    return _mm_cvtsd_f64(_mm256_castpd256_pd128(a));
}
static double first_ps256(__m256 a)
{
    return (double)_mm_cvtss_f32(_mm256_castps256_ps128(a));
}
#define first(a)                                                            \
    _Generic((a), double: first_d, float: first_f, __m128d: first_pd,       \
             __m128: first_ps, __m256d: first_pd256, __m256: first_ps256)(a)

FOUR(SD, double, I_SD)
FOUR(SS, float, I_SS)
FOUR(PD, __m128d, I_PD)
FOUR(PS, __m128, I_PS)
FOUR(PD256, __m256d, I_PD256)
FOUR(PS256, __m256, I_PS256)

typedef double (*kern)(long);

static double best(kern f, long n)
{
    double b = 1e30, t;
    int r;
    for (r = 0; r < 25; ++r) {
        t = f(n);
        if (t < b) b = t;
    }
    return b;
}

int main(void)
{
#define ROWS(W, w)                                                          \
    {"add", w, add_##W}, {"mul", w, mul_##W}, {"div", w, div_##W},          \
        {"sqrt", w, sqrt_##W}
    static const struct {
        const char *cls, *width;
        kern f;
    } k[] = {ROWS(SD, "sd"),       ROWS(SS, "ss"),       ROWS(PD, "pd"),
             ROWS(PS, "ps"),       ROWS(PD256, "pd256"), ROWS(PS256, "ps256")};
#undef ROWS
    double ns_cycle = 1e30, t;
    size_t i;
    int r;
    for (r = 0; r < 25; ++r) {
        t = chain_ns(20000);
        if (t < ns_cycle) ns_cycle = t;
    }
    printf("clock_ghz %.4f\n", 1.0 / ns_cycle);
    for (i = 0; i < sizeof k / sizeof k[0]; ++i) {
        /* ~2 ms a pass: 12 ops a few cycles each, 20,000 passes */
        t = best(k[i].f, 20000);
        printf("rate %s %s %.3f\n", k[i].cls, k[i].width, t / ns_cycle);
    }
    return 0;
}
