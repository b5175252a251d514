/*
 * Portable sincos kernel, written once for both precisions (see sincos.c,
 * which defines T, SFX, LIT, the constants and the polynomials, then
 * includes this file).
 *
 *  1. ax = |x|; octant j = trunc(ax * 4/pi), rounded up to even, so the
 *     reduced argument t = ax - j pi/4 lies in about [-pi/4, pi/4].
 *  2. pi/4 = P1 + P2 + tail, Cody-Waite: every j * part is exact for the
 *     |x| accepted, and t1 = ax - j P1 is exact (Sterbenz).  t1 - j P2 is
 *     split exactly into th + e (TwoSum); the tail parts go into tl = e - ...
 *     so t = th + tl carries about twice the working precision.  This is
 *     what keeps the error within 1 ulp: rounding t itself to one word
 *     would already cost 0.5 ulp before the polynomial.
 *  3. sin t = th + (tl + th z Ps(z)),  z = th^2;
 *     cos t = 1 - z/2 + z^2 Pc(z) - th tl    (cos(th + tl) ~ cos th - th tl)
 *     with Cephes' minimax polynomials on [-pi/4, pi/4].  For cos, the big
 *     term z/2 is formed exactly (Dekker's product th * th = z + ze, with
 *     Veltkamp's split) and 1 - z/2 exactly (Fast2Sum), so only the final
 *     addition rounds at full weight.
 *  4. Swap and negate by octant and by the sign of x.
 * Plain + - * / in the order written: compile with -ffp-contract=off.
 * pyaoa/reference.py mirrors this file operation for operation.
 *
 * Includes no other template.  Undefines every parameter at its end, so
 * sincos.c can define the next precision's.
 */
#if !defined(T) || !defined(SFX) || !defined(LIT) || !defined(NAN_T) ||   \
    !defined(SINCOS_LIMIT) || !defined(FOPI) || !defined(SPLIT) ||         \
    !defined(P1) || !defined(P2) || !defined(REDUCE_TAIL) ||               \
    !defined(POLY_SIN) || !defined(POLY_COS)
#error "sincos.template.c needs T, SFX, LIT, NAN_T, SINCOS_LIMIT, FOPI, SPLIT, P1, P2, REDUCE_TAIL, POLY_SIN and POLY_COS"
#endif

void SFX(aoa_sincos)(T x, T *s, T *c)
{
    const int neg = x < LIT(0.0);
    const T ax = neg ? -x : x;
    unsigned j;
    T y, t1, b, th, bv, e, tl, z, sp, cp, so, co;
    T sh, hh, hl, ze, w, f;

    if (s == NULL || c == NULL) {
        return;
    }
    if (!(ax <= SINCOS_LIMIT)) { /* also NaN and inf */
        *s = NAN_T;
        *c = NAN_T;
        return;
    }
    if (ax == LIT(0.0)) { /* sin(+-0) = +-0 exactly, as IEEE asks */
        *s = x;
        *c = LIT(1.0);
        return;
    }
    j = (unsigned)(ax * FOPI);
    j = (j + 1u) & ~1u; /* up to even; y exact, as j < 2^24 */
    y = (T)j;
    j &= 7u;

    t1 = ax - y * P1;              /* exact */
    b = y * P2;                    /* exact */
    th = t1 - b;                   /* TwoSum(t1, -b) = th + e exactly */
    bv = t1 - th;
    e = (t1 - (th + bv)) - (b - bv);
    tl = REDUCE_TAIL(e, y);

    z = th * th;
    sp = POLY_SIN(z) * z * th;
    sp = th + (tl + sp);
    sh = th * SPLIT;               /* Veltkamp: th = hh + hl, half-width parts */
    hh = sh - (sh - th);
    hl = th - hh;
    ze = ((hh * hh - z) + hh * hl + hl * hh) + hl * hl; /* th^2 - z, exact */
    w = LIT(1.0) - LIT(0.5) * z;   /* Fast2Sum: w + f = 1 - z/2 exactly */
    f = (LIT(1.0) - w) - LIT(0.5) * z;
    cp = POLY_COS(z) * z * z;
    cp = ((cp - LIT(0.5) * ze) - th * tl) + f;
    cp = w + cp;

    /* octant j in {0, 2, 4, 6}: x = j pi/4 + t */
    if (j == 0u) {
        so = sp;
        co = cp;
    } else if (j == 2u) {
        so = cp;
        co = -sp;
    } else if (j == 4u) {
        so = -sp;
        co = -cp;
    } else {
        so = -cp;
        co = sp;
    }
    *s = neg ? -so : so;
    *c = co;
}

#undef T
#undef SFX
#undef LIT
#undef NAN_T
#undef SINCOS_LIMIT
#undef FOPI
#undef SPLIT
#undef P1
#undef P2
#undef REDUCE_TAIL
#undef POLY_SIN
#undef POLY_COS
