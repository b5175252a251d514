/*
 * Accuracy of the portable sincos against a more precise reference:
 * double sin/cos for float (53 bits against 24), long double sinl/cosl for
 * double (64 bits against 53).  Errors are in units in the last place of
 * the exact result.  Range: |x| <= 2 pi, the angles the estimators accept
 * (negative x is the same code path with a sign flip, sampled too).
 *
 *   test_sincos               strided scan + dense windows (CI, ~2 s)
 *   test_sincos --exhaustive  every float in [0, 2 pi] (about a minute)
 *   AOA_SINCOS_QUICK=1 test_sincos   ~100x fewer samples, same checks (for
 *                             valgrind: tests/sanitize.sh sets it)
 *
 * Prints the max errors; fails above 2 ulp (float and double).
 */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "aoa3d.h"
#include "check.h"

static double max_sin32, max_cos32, max_sin64, max_cos64;
static float worst_sin32, worst_cos32;
static double worst_sin64, worst_cos64;

/* ulp of the exact value r in a p-bit format whose smallest normal
 * exponent is emin (subnormals: fixed spacing). */
static long double ulp_of(long double r, int p, int emin)
{
    int e;
    if (r == 0.0L) {
        return ldexpl(1.0L, emin - p + 1);
    }
    (void)frexpl(fabsl(r), &e); /* |r| = f 2^e, f in [0.5, 1) */
    e -= 1;
    if (e < emin) e = emin;
    return ldexpl(1.0L, e - p + 1);
}

static void measure32(float x)
{
    float s, c;
    double es, ec;
    aoa_sincos_f32(x, &s, &c);
    es = fabs((double)s - sin((double)x)) /
         (double)ulp_of((long double)sin((double)x), 24, -126);
    ec = fabs((double)c - cos((double)x)) /
         (double)ulp_of((long double)cos((double)x), 24, -126);
    if (es > max_sin32) { max_sin32 = es; worst_sin32 = x; }
    if (ec > max_cos32) { max_cos32 = ec; worst_cos32 = x; }
}

static void measure64(double x)
{
    double s, c;
    long double rs = sinl((long double)x), rc = cosl((long double)x);
    double es, ec;
    aoa_sincos_f64(x, &s, &c);
    es = (double)(fabsl((long double)s - rs) / ulp_of(rs, 53, -1022));
    ec = (double)(fabsl((long double)c - rc) / ulp_of(rc, 53, -1022));
    if (es > max_sin64) { max_sin64 = es; worst_sin64 = x; }
    if (ec > max_cos64) { max_cos64 = ec; worst_cos64 = x; }
}

static float f32_from_bits(uint32_t b)
{
    float f;
    memcpy(&f, &b, sizeof f);
    return f;
}

static uint32_t f32_bits(float f)
{
    uint32_t b;
    memcpy(&b, &f, sizeof b);
    return b;
}

static void scan32(int exhaustive, int quick)
{
    const uint32_t hi = f32_bits(AOA_AZ_LIMIT_F32);
    const uint32_t step = exhaustive ? 1u : quick ? 3701u : 37u;
    const uint32_t win = quick ? 1024u : 65536u;
    uint32_t b;
    int k;
    for (b = 0; b <= hi; b += step) {
        measure32(f32_from_bits(b));
        if ((b & 0xFFFu) == 0u) measure32(-f32_from_bits(b));
    }
    /* every float within 2^16 ulps of k pi/4, where reduction matters */
    for (k = 1; k <= 8; ++k) {
        const uint32_t mid = f32_bits((float)(k * 0.78539816339744830962));
        for (b = mid - win; b <= mid + win && b <= hi; ++b) {
            measure32(f32_from_bits(b));
        }
    }
}

static void scan64(int quick)
{
    const int n = quick ? 40000 : 4000000;
    const int nsmall = quick ? 2000 : 200000;
    const int nwin = quick ? 1000 : 100000;
    int i, k;
    for (i = 0; i < n; ++i) {
        double x = 6.283185307179586 * check_uniform();
        measure64(x);
        if ((i & 63) == 0) measure64(-x);
    }
    for (i = 0; i < nsmall; ++i) { /* small arguments, all binades */
        measure64(ldexp(check_uniform() + 0.5, -(i % 1000)));
    }
    for (k = 1; k <= 8; ++k) {
        double mid = (double)k * 0.78539816339744830962;
        double x = mid;
        for (i = 0; i < nwin; ++i) {
            measure64(x);
            x = nextafter(x, 10.0);
        }
        x = mid;
        for (i = 0; i < nwin; ++i) {
            x = nextafter(x, 0.0);
            measure64(x);
        }
    }
}

static void test_special(void)
{
    float s, c;
    double sd, cd;
    aoa_sincos_f32(0.0f, &s, &c);
    CHECK(s == 0.0f && c == 1.0f && !signbit(s));
    aoa_sincos_f32(-0.0f, &s, &c);
    CHECK(s == 0.0f && c == 1.0f && signbit(s));
    aoa_sincos_f32(NAN, &s, &c);
    CHECK(s != s && c != c);
    aoa_sincos_f32(INFINITY, &s, &c);
    CHECK(s != s && c != c);
    aoa_sincos_f32(1.0e6f, &s, &c); /* beyond the documented limit */
    CHECK(s != s && c != c);
    aoa_sincos_f64(-0.0, &sd, &cd);
    CHECK(sd == 0.0 && cd == 1.0 && signbit(sd));
    aoa_sincos_f64(-(double)INFINITY, &sd, &cd);
    CHECK(sd != sd && cd != cd);
    aoa_sincos_f64(1.0e9, &sd, &cd);
    CHECK(sd != sd && cd != cd);
    aoa_sincos_f32(1.0f, NULL, &c); /* NULL outputs: no crash */
    aoa_sincos_f64(1.0, &sd, NULL);
}

int main(int argc, char **argv)
{
    const int exhaustive = argc > 1 && strcmp(argv[1], "--exhaustive") == 0;
    const char *q = getenv("AOA_SINCOS_QUICK");
    const int quick = !exhaustive && q != NULL && q[0] != '\0' &&
                      strcmp(q, "0") != 0;
    test_special();
    scan32(exhaustive, quick);
    scan64(quick);
    printf("float32 |x| <= 2pi%s: max error sin %.3f ulp (x = %.9g), "
           "cos %.3f ulp (x = %.9g)\n",
           exhaustive ? " (exhaustive)"
           : quick    ? " (quick: strided 1/3701 + windows)"
                      : " (strided 1/37 + windows)",
           max_sin32, (double)worst_sin32, max_cos32, (double)worst_cos32);
    printf("float64 |x| <= 2pi (%s samples + windows): max error sin "
           "%.3f ulp (x = %.17g), cos %.3f ulp (x = %.17g)\n",
           quick ? "quick: 4.2e4" : "4.2e6",
           max_sin64, worst_sin64, max_cos64, worst_cos64);
    CHECK(max_sin32 <= 2.0 && max_cos32 <= 2.0);
    CHECK(max_sin64 <= 2.0 && max_cos64 <= 2.0);
    return check_report("test_sincos");
}
