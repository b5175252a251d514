/* SPDX-License-Identifier: MIT */
/*
 * Lane-parallel batch kernels of the host extension (issue 27), written
 * once for both precisions and every vector width: one lane per case,
 * LANES independent cases per call, each lane doing exactly the scalar
 * core's operations on its case in the core's order and association
 * (csrc/planes.template.c, bearing_dir.template.c, state.template.c,
 * msd_ls.template.c, cis.template.c, sincos.template.c), so that a lane's
 * result is the scalar core's, bit for bit.  The lanes are GCC/clang vector extensions: + - * / on them are
 * the IEEE operations of each element, never fused (the file is compiled
 * with -ffp-contract=off, and the target flags never include FMA; a test
 * checks the object code for it).
 *
 * A kernel validates every lane with the core's own checks (the same
 * bit-pattern tests of bits.template.c) but does not stop at a failing
 * UAV: it returns the mask of the lanes that passed every check and writes
 * only their outputs.  The caller (dispatch.c) runs every other lane, and
 * any case a kernel is not given, through the scalar core, which then
 * decides the status, the NaN outputs and which check failed.  So a
 * kernel never has to reproduce an error path.
 *
 * Needs from the including file (avx2.c, neon.c):
 *   T        float / double
 *   SFX(n)   n##_f32 / n##_f64 (the core's constant names, sincos_consts.h)
 *   KFX(n)   the kernel's exported name for this precision and ISA
 *   LANES    cases per call
 *   VT, VU, VS  vectors of LANES T, unsigned and signed integers of T's width
 *   VSQRT(x) the correctly rounded square root of each element
 *   UBITS, SBITS  the unsigned and signed integers of T's width
 *   LIT, RCOND_MIN, ANGLE_LIMIT, NORMAL_MIN, HALF_PI, MIN_COS2,
 *            UNIT_ROUNDOFF  as in csrc/aoa_f32.c / aoa_f64.c
 */
#include <stddef.h>
#include <string.h>

#include "sincos_consts.h"

/* The bit pattern of a T (a constant folded by the compiler). */
static inline UBITS KFX(bits)(T x)
{
    UBITS b;
    memcpy(&b, &x, sizeof b);
    return b;
}

#define KV(x) ((VT){0} + (x))               /* a T in every lane */
#define KU(x) ((VU){0} + (UBITS)(x))        /* a UBITS in every lane */
#define ABS_BITS(x) ((VU)(x) & KU(~(UBITS)0 >> 1))
/* bits.template.c's finite and angle_ok, each lane (-1: true, 0: false);
 * the absolute patterns are below 2^(w-1), so a signed comparison. */
#define FINITE(x) ((VS)ABS_BITS(x) < (VS)KU(KFX(bits)((T)INFINITY)))
#define ANGLE_OK(x) ((VS)ABS_BITS(x) <= (VS)KU(KFX(bits)(ANGLE_LIMIT)))

/* sincos.template.c's sincos_line, each lane: sin and cos up to a common
 * sign, and the sign flag (the quadrant's bit 1) moved to the top bit. */
static inline VU KFX(sincos_line)(VT x, VT *s, VT *c)
{
    const VT t = x * SFX(AOA_SC_INV_PIO2) + SFX(AOA_SC_ROUND);
    const VT k = t - SFX(AOA_SC_ROUND);
    const VU tb = (VU)t;
    VT r, z, sp, cp;
    VU odd;
    r = x - k * SFX(AOA_SC_PIO2_1);
    r = r - k * SFX(AOA_SC_PIO2_2);
    r = r - k * SFX(AOA_SC_PIO2_3);
    z = r * r;
    sp = r + (r * z) * SFX(AOA_SC_POLY_SIN)(z);
    cp = (LIT(1.0) - LIT(0.5) * z) + (z * z) * SFX(AOA_SC_POLY_COS)(z);
    /* select_bits: q & 1 ? cp : sp, and ? -sp : cp */
    odd = KU(0) - (tb & KU(1));
    *s = (VT)(((VU)sp & ~odd) | ((VU)cp & odd));
    *c = (VT)(((VU)cp & ~odd) | ((VU)(-sp) & odd));
    return (tb & KU(2)) << (sizeof(UBITS) * 8u - 2u); /* negate_bits' sign */
}

/* The lanes' values at p + lane * stride (stride in elements): VLOAD of
 * the including file (an initialiser list or a gather, never element
 * stores to memory and a vector reload: a store-forwarding stall). */
#define KLOAD(p, stride) VLOAD((p), (stride))

/* The sums of planes.template.c (sums_add), one UAV's terms. */
typedef struct {
    VT dd[6];
    VT rhs[3];
} KFX(sums);

static inline void KFX(sums_add)(KFX(sums) *a, const VT d[3],
                                 const VT rel[3], VT t)
{
    a->dd[0] = a->dd[0] + d[0] * d[0];
    a->dd[1] = a->dd[1] + d[0] * d[1];
    a->dd[2] = a->dd[2] + d[0] * d[2];
    a->dd[3] = a->dd[3] + d[1] * d[1];
    a->dd[4] = a->dd[4] + d[1] * d[2];
    a->dd[5] = a->dd[5] + d[2] * d[2];
    a->rhs[0] = a->rhs[0] + (rel[0] - d[0] * t);
    a->rhs[1] = a->rhs[1] + (rel[1] - d[1] * t);
    a->rhs[2] = a->rhs[2] + (rel[2] - d[2] * t);
}

/* planes.template.c's frob2. */
static inline VT KFX(frob2)(const VT s[6])
{
    const VT diag = (s[0] * s[0] + s[3] * s[3]) + s[5] * s[5];
    const VT off = (s[1] * s[1] + s[2] * s[2]) + s[4] * s[4];
    return diag + LIT(2.0) * off;
}

/* msd_core: ls_normal, invert (its two checks), symv, to_world (its
 * check); writes the passing lanes' positions.  Returns the lanes' mask
 * of `ok` and these checks. */
static inline unsigned KFX(finish)(const KFX(sums) *a, size_t m,
                                   const VT origin[3], VS ok, T *out)
{
    const T mm = (T)m;
    const T rcond2 = RCOND_MIN * RCOND_MIN;
    VT n[6], c[6], inv[6], rel[3], w[3], det, rc2, id;
    unsigned mask = 0u;
    size_t j, k;
    n[0] = mm - a->dd[0];
    n[1] = -a->dd[1];
    n[2] = -a->dd[2];
    n[3] = mm - a->dd[3];
    n[4] = -a->dd[4];
    n[5] = mm - a->dd[5];
    c[0] = n[3] * n[5] - n[4] * n[4];
    c[1] = n[2] * n[4] - n[1] * n[5];
    c[2] = n[1] * n[4] - n[2] * n[3];
    c[3] = n[0] * n[5] - n[2] * n[2];
    c[4] = n[1] * n[2] - n[0] * n[4];
    c[5] = n[0] * n[3] - n[1] * n[1];
    det = (n[0] * c[0] + n[1] * c[1]) + n[2] * c[2];
    ok = ok & (det > LIT(0.0));
    rc2 = (det / KFX(frob2)(n)) * (det / KFX(frob2)(c));
    ok = ok & (rc2 >= rcond2);
    id = LIT(1.0) / det;
    for (k = 0; k < 6; ++k) {
        inv[k] = c[k] * id;
    }
    rel[0] = (inv[0] * a->rhs[0] + inv[1] * a->rhs[1]) + inv[2] * a->rhs[2];
    rel[1] = (inv[1] * a->rhs[0] + inv[3] * a->rhs[1]) + inv[4] * a->rhs[2];
    rel[2] = (inv[2] * a->rhs[0] + inv[4] * a->rhs[1]) + inv[5] * a->rhs[2];
    for (k = 0; k < 3; ++k) {
        w[k] = rel[k] + origin[k];
        ok = ok & FINITE(w[k]);
    }
    for (j = 0; j < LANES; ++j) {
        if (ok[j] != 0) {
            out[j * 3u] = w[0][j];
            out[j * 3u + 1u] = w[1][j];
            out[j * 3u + 2u] = w[2][j];
            mask |= 1u << j;
        }
    }
    return mask;
}

/* make_bearing, each lane: UAV i's direction d, offset rel and t; returns
 * the lanes' checks (angle_ok of both angles, t finite). */
static inline VS KFX(bearing)(const T *pos, const T *az, const T *el,
                              size_t i, size_t m, const VT origin[3],
                              VT d[3], VT rel[3], VT *t)
{
    const size_t sp = m * 3u;
    const VT x = KLOAD(az + i, m), e = KLOAD(el + i, m);
    VT sa, ca, se, ce;
    const VU neg = KFX(sincos_line)(x, &sa, &ca);
    (void)KFX(sincos_line)(e, &se, &ce);
    ce = (VT)((VU)ce ^ neg);
    rel[0] = KLOAD(pos + i * 3u, sp) - origin[0];
    rel[1] = KLOAD(pos + i * 3u + 1u, sp) - origin[1];
    rel[2] = KLOAD(pos + i * 3u + 2u, sp) - origin[2];
    d[0] = ce * ca;
    d[1] = ce * sa;
    d[2] = se;
    *t = (d[0] * rel[0] + d[1] * rel[1]) + d[2] * rel[2];
    return ANGLE_OK(x) & ANGLE_OK(e) & FINITE(*t);
}

/*
 * MSD-LS from angles (aoa_msd_ls), LANES cases: case j's UAV i at
 * pos[j * m * 3 + i * 3], az[j * m + i], el[j * m + i]; its position to
 * out[j * 3].  2 <= m <= AOA_MAX_UAVS (the caller checks).  Returns the
 * mask of the cases solved (status AOA_OK, out written).  Two UAVs are
 * built before either is summed (their sincos chains overlap, as in the
 * scalar core's sweep_pairs); the sums take them in index order.
 */
unsigned KFX(msd_ls)(const T *pos, const T *az, const T *el, size_t m,
                     T *out)
{
    const size_t sp = m * 3u;
    KFX(sums) a;
    VT origin[3], rel0[3], d0[3], rel1[3], d1[3], t0, t1;
    VS ok = (VS){0} - 1;
    size_t i, k;
    for (k = 0; k < 6; ++k) a.dd[k] = KV(LIT(0.0));
    for (k = 0; k < 3; ++k) a.rhs[k] = KV(LIT(0.0));
    for (k = 0; k < 3; ++k) origin[k] = KLOAD(pos + k, sp);
    for (i = 0; i + 1u < m; i += 2u) {
        ok = ok & KFX(bearing)(pos, az, el, i, m, origin, d0, rel0, &t0);
        ok = ok & KFX(bearing)(pos, az, el, i + 1u, m, origin, d1, rel1, &t1);
        KFX(sums_add)(&a, d0, rel0, t0);
        KFX(sums_add)(&a, d1, rel1, t1);
    }
    if (i < m) {
        ok = ok & KFX(bearing)(pos, az, el, i, m, origin, d0, rel0, &t0);
        KFX(sums_add)(&a, d0, rel0, t0);
    }
    return KFX(finish)(&a, m, origin, ok, out);
}

/* bearing_dir.template.c's normal_ok: x a normal finite number. */
#define NORMAL_OK(x)                                                        \
    ((ABS_BITS(x) - KU(KFX(bits)(NORMAL_MIN))) <                            \
     KU(KFX(bits)((T)INFINITY) - KFX(bits)(NORMAL_MIN)))

/* MSD-LS from directions (aoa_msd_ls_dir): dir laid out as pos. */
unsigned KFX(msd_ls_dir)(const T *pos, const T *dir, size_t m, T *out)
{
    const size_t sp = m * 3u;
    KFX(sums) a;
    VT origin[3], rel[3], d[3], v[3], n2, n, t;
    VS ok = (VS){0} - 1;
    size_t i, k;
    for (k = 0; k < 6; ++k) a.dd[k] = KV(LIT(0.0));
    for (k = 0; k < 3; ++k) a.rhs[k] = KV(LIT(0.0));
    for (k = 0; k < 3; ++k) origin[k] = KLOAD(pos + k, sp);
    for (i = 0; i < m; ++i) {
        v[0] = KLOAD(dir + i * 3u, sp);
        v[1] = KLOAD(dir + i * 3u + 1u, sp);
        v[2] = KLOAD(dir + i * 3u + 2u, sp);
        n2 = (v[0] * v[0] + v[1] * v[1]) + v[2] * v[2];
        n = VSQRT(n2);
        d[0] = v[0] / n;
        d[1] = v[1] / n;
        d[2] = v[2] / n;
        rel[0] = KLOAD(pos + i * 3u, sp) - origin[0];
        rel[1] = KLOAD(pos + i * 3u + 1u, sp) - origin[1];
        rel[2] = KLOAD(pos + i * 3u + 2u, sp) - origin[2];
        t = (d[0] * rel[0] + d[1] * rel[1]) + d[2] * rel[2];
        ok = ok & (VS)NORMAL_OK(n2) & FINITE(t);
        KFX(sums_add)(&a, d, rel, t);
    }
    return KFX(finish)(&a, m, origin, ok, out);
}


/* ---- CIS (cis.template.c) ------------------------------------------- */

/* One UAV's stored planes (state.template.c's store_planes), per lane. */
typedef struct {
    VT an0, an1, ab;      /* azimuth plane: normal (an0, an1, 0), offset */
    VT en0, en1, en2, eb; /* elevation plane */
    VT r0, r1, r2;        /* position relative to the origin */
} KFX(planes);

/* Lane-wise take ? b : a for a mask of -1 / 0 lanes (select_bits). */
static inline VT KFX(sel)(VS take, VT a, VT b)
{
    return (VT)(((VU)a & ~(VU)take) | ((VU)b & (VU)take));
}

static inline VT KFX(fabs)(VT x)
{
    return (VT)((VU)x & KU(~(UBITS)0 >> 1));
}

static inline void KFX(store_planes)(KFX(planes) *p, VT sa, VT ca, VT se,
                                     VT ce, const VT r[3])
{
    const VT e0 = se * ca, e1 = se * sa;
    p->an0 = sa;
    p->an1 = -ca;
    p->ab = sa * r[0] - ca * r[1];
    p->en0 = e0;
    p->en1 = e1;
    p->en2 = -ce;
    p->eb = (e0 * r[0] + e1 * r[1]) - ce * r[2];
    p->r0 = r[0];
    p->r1 = r[1];
    p->r2 = r[2];
}

/* cis_plane: e > 0 adds e and the normal, e < 0 or NaN subtracts them,
 * e = 0 leaves the sums (the same bits as the scalar branches). */
#define CIS_PLANE(e, n0, n1, n2, three)                                     \
    do {                                                                    \
        const VS pos_ = (e) > KV(LIT(0.0));                                 \
        const VS neg_ = ~((e) >= KV(LIT(0.0)));                             \
        sum = KFX(sel)(pos_, KFX(sel)(neg_, sum, sum - (e)), sum + (e));    \
        g0 = KFX(sel)(pos_, KFX(sel)(neg_, g0, g0 - (n0)), g0 + (n0));      \
        g1 = KFX(sel)(pos_, KFX(sel)(neg_, g1, g1 - (n1)), g1 + (n1));      \
        if (three) {                                                        \
            g2 = KFX(sel)(pos_, KFX(sel)(neg_, g2, g2 - (n2)), g2 + (n2));  \
        }                                                                   \
    } while (0)

static inline VT KFX(cis_pass)(const KFX(planes) *pl, size_t m,
                               const VT u[3], VT g[3])
{
    VT sum = KV(LIT(0.0)), g0 = sum, g1 = sum, g2 = sum, ea, ee;
    size_t i;
    for (i = 0; i < m; ++i) {
        const KFX(planes) *p = &pl[i];
        ea = (p->an0 * u[0] + p->an1 * u[1]) - p->ab;
        CIS_PLANE(ea, p->an0, p->an1, p->an0, 0);
        ee = ((p->en0 * u[0] + p->en1 * u[1]) + p->en2 * u[2]) - p->eb;
        CIS_PLANE(ee, p->en0, p->en1, p->en2, 1);
    }
    g[0] = g0;
    g[1] = g1;
    g[2] = g2;
    return sum;
}

static inline void KFX(symv)(const VT s[6], const VT v[3], VT x[3])
{
    x[0] = (s[0] * v[0] + s[1] * v[1]) + s[2] * v[2];
    x[1] = (s[1] * v[0] + s[3] * v[1]) + s[4] * v[2];
    x[2] = (s[2] * v[0] + s[4] * v[1]) + s[5] * v[2];
}

/* The one-shot sweep with a state (state.template.c's sweep_in with s):
 * UAVs 0 .. m-1 built from angles (dir NULL) or directions, their planes
 * stored to pl, their terms summed into *a; origin from UAV 0.  Returns
 * the lanes' bearing checks. */
static inline VS KFX(build_planes)(const T *pos, const T *az, const T *el,
                                   const T *dir, size_t m, KFX(planes) *pl,
                                   KFX(sums) *a, VT origin[3])
{
    const size_t sp = m * 3u;
    VT rel[3], d[3], v[3], sa, ca, se, ce, t, x, e, n2, n;
    VS ok = (VS){0} - 1;
    VU neg;
    size_t i, k;
    for (k = 0; k < 6; ++k) a->dd[k] = KV(LIT(0.0));
    for (k = 0; k < 3; ++k) a->rhs[k] = KV(LIT(0.0));
    for (k = 0; k < 3; ++k) origin[k] = KLOAD(pos + k, sp);
    for (i = 0; i < m; ++i) {
        rel[0] = KLOAD(pos + i * 3u, sp) - origin[0];
        rel[1] = KLOAD(pos + i * 3u + 1u, sp) - origin[1];
        rel[2] = KLOAD(pos + i * 3u + 2u, sp) - origin[2];
        if (dir == NULL) { /* make_bearing */
            x = KLOAD(az + i, m);
            e = KLOAD(el + i, m);
            neg = KFX(sincos_line)(x, &sa, &ca);
            (void)KFX(sincos_line)(e, &se, &ce);
            ce = (VT)((VU)ce ^ neg);
            d[0] = ce * ca;
            d[1] = ce * sa;
            d[2] = se;
            t = (d[0] * rel[0] + d[1] * rel[1]) + d[2] * rel[2];
            ok = ok & ANGLE_OK(x) & ANGLE_OK(e) & FINITE(t);
        } else { /* make_bearing_dir, then dir_angles */
            VS vertical;
            VT h2, h, hq;
            v[0] = KLOAD(dir + i * 3u, sp);
            v[1] = KLOAD(dir + i * 3u + 1u, sp);
            v[2] = KLOAD(dir + i * 3u + 2u, sp);
            n2 = (v[0] * v[0] + v[1] * v[1]) + v[2] * v[2];
            n = VSQRT(n2);
            d[0] = v[0] / n;
            d[1] = v[1] / n;
            d[2] = v[2] / n;
            t = (d[0] * rel[0] + d[1] * rel[1]) + d[2] * rel[2];
            ok = ok & (VS)NORMAL_OK(n2) & FINITE(t);
            h2 = d[0] * d[0] + d[1] * d[1];
            vertical = ~(VS)NORMAL_OK(h2);
            h = VSQRT(h2);
            hq = KFX(sel)(vertical, h, KV(LIT(1.0)));
            ce = h;
            se = d[2];
            ca = KFX(sel)(vertical, d[0] / hq, KV(LIT(1.0)));
            sa = KFX(sel)(vertical, d[1] / hq, KV(LIT(0.0)));
        }
        KFX(store_planes)(&pl[i], sa, ca, se, ce, rel);
        KFX(sums_add)(a, d, rel, t);
    }
    return ok;
}

/* planes.template.c's invert of a symmetric n (its two checks in the
 * returned lanes). */
static inline VS KFX(invert)(const VT nr[6], VT inv[6])
{
    const T rcond2 = RCOND_MIN * RCOND_MIN;
    VT c[6], det, id;
    VS ok;
    size_t k;
    c[0] = nr[3] * nr[5] - nr[4] * nr[4];
    c[1] = nr[2] * nr[4] - nr[1] * nr[5];
    c[2] = nr[1] * nr[4] - nr[2] * nr[3];
    c[3] = nr[0] * nr[5] - nr[2] * nr[2];
    c[4] = nr[1] * nr[2] - nr[0] * nr[4];
    c[5] = nr[0] * nr[3] - nr[1] * nr[1];
    det = (nr[0] * c[0] + nr[1] * c[1]) + nr[2] * c[2];
    ok = det > KV(LIT(0.0));
    ok = ok & ((det / KFX(frob2)(nr)) * (det / KFX(frob2)(c)) >= KV(rcond2));
    id = LIT(1.0) / det;
    for (k = 0; k < 6; ++k) inv[k] = c[k] * id;
    return ok;
}

/* ls_inverse: the inverse of m I - dd. */
static inline VS KFX(ls_inverse)(size_t m, const VT dd[6], VT inv[6])
{
    const T mm = (T)m;
    VT nr[6];
    nr[0] = mm - dd[0];
    nr[1] = -dd[1];
    nr[2] = -dd[2];
    nr[3] = mm - dd[3];
    nr[4] = -dd[4];
    nr[5] = mm - dd[5];
    return KFX(invert)(nr, inv);
}

/*
 * CIS (aoa_cis / aoa_cis_dir: dir NULL or not), LANES cases laid out as
 * for msd_ls; init NULL or LANES x 3 starting points (case j's at
 * init[3 j]); iterations <= AOA_MAX_ITERATIONS (the caller checks);
 * scratch: m planes (aligned for VT).  Writes the solved cases' results
 * (position, radius, sigma2_paper, sigma2: 6 T) to out[6 j].
 */
unsigned KFX(cis)(const T *pos, const T *az, const T *el, const T *dir,
                  size_t m, unsigned iterations, const T *init,
                  void *scratch, T *out)
{
    KFX(planes) *pl = (KFX(planes) *)scratch;
    const T twom = (T)(2u * m);
    KFX(sums) a;
    VT origin[3], inv[6], ls[3], u[3], g[3], w[3], vv[3], sv;
    VT su, d1, d2, q, radius, sig_p, sig;
    VS ok;
    size_t i, j, k;
    unsigned it, mask = 0u;
    ok = KFX(build_planes)(pos, az, el, dir, m, pl, &a, origin);
    ok = ok & KFX(ls_inverse)(m, a.dd, inv);
    KFX(symv)(inv, a.rhs, ls); /* MSD-LS */
    for (k = 0; k < 3; ++k) {
        if (init != NULL) {
            const VT ik = KLOAD(init + k, 3u);
            ok = ok & FINITE(ik);
            u[k] = ik - origin[k];
        } else {
            u[k] = ls[k];
        }
    }
    sv = KV(LIT(0.0));
    for (it = 0; it < iterations; ++it) {
        const VT sum = KFX(cis_pass)(pl, m, u, g);
        const VT r = sum / twom; /* cis_update */
        if (it == 0u) sv = sum;
        vv[0] = a.rhs[0] + r * g[0];
        vv[1] = a.rhs[1] + r * g[1];
        vv[2] = a.rhs[2] + r * g[2];
        KFX(symv)(inv, vv, u);
    }
    if (init != NULL || iterations == 0u) {
        sv = KFX(cis_pass)(pl, m, ls, g);
    }
    /* cis_finish */
    su = KV(LIT(0.0));
    d1 = su;
    d2 = su;
    for (i = 0; i < m; ++i) {
        const KFX(planes) *p = &pl[i];
        const VT ea = (p->an0 * u[0] + p->an1 * u[1]) - p->ab;
        const VT ee = ((p->en0 * u[0] + p->en1 * u[1]) + p->en2 * u[2]) - p->eb;
        const VT ux = u[0] - p->r0, uy = u[1] - p->r1, uz = u[2] - p->r2;
        const VT vx = ls[0] - p->r0, vy = ls[1] - p->r1, vz = ls[2] - p->r2;
        su = su + KFX(fabs)(ea);
        su = su + KFX(fabs)(ee);
        d2 = d2 + ((ux * ux + uy * uy) + uz * uz) * (p->en2 * p->en2 + LIT(1.0));
        d1 = d1 + VSQRT((vx * vx + vy * vy) + vz * vz) *
                      (KFX(fabs)(p->en2) + LIT(1.0));
    }
    radius = su / twom;
    sig_p = (su * su) / d2;
    q = sv / d1;
    sig = ((HALF_PI * q) * q) * (twom / (twom - LIT(3.0)));
    ok = ok & FINITE(d1) & FINITE(d2) & (d1 > KV(LIT(0.0))) &
         (d2 > KV(LIT(0.0)));
    for (k = 0; k < 3; ++k) { /* to_world */
        w[k] = u[k] + origin[k];
        ok = ok & FINITE(w[k]);
    }
    ok = ok & FINITE(radius) & FINITE(sig_p) & FINITE(sig);
    for (j = 0; j < LANES; ++j) {
        if (ok[j] != 0) {
            T *o = out + j * 6u;
            o[0] = w[0][j];
            o[1] = w[1][j];
            o[2] = w[2][j];
            o[3] = radius[j];
            o[4] = sig_p[j];
            o[5] = sig[j];
            mask |= 1u << j;
        }
    }
    return mask;
}

/* ---- MSD-WLS (msd_wls.template.c: one sigma pair or none) ----------- */

/* The weighted fit at a point (msd_wls.template.c's wfit). */
typedef struct {
    VT nw[6];
    VT g[3];
    VT ss;
    VT rho2;
} KFX(wfit);

/* plane_scales of UAV p at u: qa, qe and the residuals ea, ee; returns
 * its two checks (qa, qe finite; d^2 > 0). */
static inline VS KFX(plane_scales)(const KFX(planes) *p, const VT u[3],
                                   VT va, VT ve, VT *qa, VT *qe, VT *ea,
                                   VT *ee)
{
    const VT dx = u[0] - p->r0, dy = u[1] - p->r1, dz = u[2] - p->r2;
    VT h2 = dx * dx + dy * dy;
    const VT d2 = h2 + dz * dz;
    const VT floor2 = MIN_COS2 * d2;
    h2 = KFX(sel)(h2 < floor2, h2, floor2);
    *qa = va * h2;
    *qe = ve * d2;
    *ea = p->an0 * dx + p->an1 * dy;
    *ee = (p->en0 * dx + p->en1 * dy) + p->en2 * dz;
    return FINITE(*qa - *qe) & (d2 > KV(LIT(0.0)));
}

/* add_planes: la = wa a, le = we e into nrm (and rhs when given). */
static inline void KFX(add_planes)(VT nrm[6], VT *rhs, const VT la[2],
                                   const KFX(planes) *p, VT ab,
                                   const VT le[3], VT eb)
{
    nrm[0] = nrm[0] + la[0] * p->an0;
    nrm[1] = nrm[1] + la[0] * p->an1;
    nrm[3] = nrm[3] + la[1] * p->an1;
    nrm[0] = nrm[0] + le[0] * p->en0;
    nrm[1] = nrm[1] + le[0] * p->en1;
    nrm[2] = nrm[2] + le[0] * p->en2;
    nrm[3] = nrm[3] + le[1] * p->en1;
    nrm[4] = nrm[4] + le[1] * p->en2;
    nrm[5] = nrm[5] + le[2] * p->en2;
    if (rhs != NULL) {
        rhs[0] = rhs[0] + la[0] * ab;
        rhs[1] = rhs[1] + la[1] * ab;
        rhs[0] = rhs[0] + le[0] * eb;
        rhs[1] = rhs[1] + le[1] * eb;
        rhs[2] = rhs[2] + le[2] * eb;
    }
}

static inline void KFX(scale_normals)(const KFX(planes) *p, VT wa, VT we,
                                      VT la[2], VT le[3])
{
    la[0] = wa * p->an0;
    la[1] = wa * p->an1;
    le[0] = we * p->en0;
    le[1] = we * p->en1;
    le[2] = we * p->en2;
}

/* weighted_normal at u (no exclusions: the first UAV in the fit is 0). */
static inline VS KFX(weighted_normal)(const KFX(planes) *pl, size_t m,
                                      const VT u[3], VT va, VT ve,
                                      KFX(wfit) *w)
{
    VT qa, qe, ea, ee, wa, we, la[2], le[3];
    VS ok;
    size_t i, k;
    for (k = 0; k < 6; ++k) w->nw[k] = KV(LIT(0.0));
    for (k = 0; k < 3; ++k) w->g[k] = KV(LIT(0.0));
    w->ss = KV(LIT(0.0));
    ok = KFX(plane_scales)(&pl[0], u, va, ve, &qa, &qe, &ea, &ee);
    w->rho2 = qe;
    for (i = 0; i < m; ++i) {
        ok = ok & KFX(plane_scales)(&pl[i], u, va, ve, &qa, &qe, &ea, &ee);
        wa = w->rho2 / qa;
        we = w->rho2 / qe;
        KFX(scale_normals)(&pl[i], wa, we, la, le);
        KFX(add_planes)(w->nw, w->g, la, &pl[i], ea, le, ee);
        w->ss = w->ss + (wa * ea) * ea;
        w->ss = w->ss + (we * ee) * ee;
    }
    return ok;
}

/* wls_step: x = uw - iw g when step, the weighted residual sum returned. */
static inline VT KFX(wls_step)(const VT iw[6], const KFX(wfit) *w,
                               const VT uw[3], VT x[3], int step)
{
    VT d[3], r, lo;
    size_t k;
    KFX(symv)(iw, w->g, d);
    if (step) {
        for (k = 0; k < 3; ++k) x[k] = uw[k] - d[k];
    }
    r = w->ss - ((d[0] * w->g[0] + d[1] * w->g[1]) + d[2] * w->g[2]);
    lo = w->ss * UNIT_ROUNDOFF;
    r = KFX(sel)(r < lo, r, lo);
    return r / w->rho2;
}

/* cov_check's tests, each lane. */
static inline VS KFX(cov_check)(const VT c[6])
{
    const T g = LIT(1.0) - RCOND_MIN;
    const VT z = KV(LIT(0.0)), nm = KV(NORMAL_MIN);
    VT s0, s1, s2, r01, r02, r12, l10, l20, d1, t, d2;
    VS ok = ~((c[0] < z) | (c[3] < z) | (c[5] < z));
    ok = ok & (c[0] >= nm) & (c[3] >= nm) & (c[5] >= nm);
    s0 = VSQRT(c[0]);
    s1 = VSQRT(c[3]);
    s2 = VSQRT(c[5]);
    r01 = (c[1] / s0) / s1;
    r02 = (c[2] / s0) / s2;
    r12 = (c[4] / s1) / s2;
    l10 = r01 / g;
    l20 = r02 / g;
    d1 = g - l10 * r01;
    ok = ok & (d1 > z);
    t = r12 - l20 * r01;
    d2 = (g - l20 * r02) - (t / d1) * t;
    return ok & (d2 > z);
}

/*
 * MSD-WLS (aoa_msd_wls / aoa_msd_wls_dir), LANES cases laid out as for
 * msd_ls; sigma NULL (unknown) or LANES x 2 angle sigmas; passes <=
 * AOA_MAX_PASSES (the caller checks); scratch as for cis.  Writes the
 * solved cases' results (position 3, covariance 6, sigma2: 10 T) to
 * out[10 j].
 */
unsigned KFX(msd_wls)(const T *pos, const T *az, const T *el, const T *dir,
                      size_t m, unsigned passes, const T *sigma,
                      void *scratch, T *out)
{
    static const unsigned char x[9] = {0, 1, 2, 1, 3, 4, 2, 4, 5};
    KFX(planes) *pl = (KFX(planes) *)scratch;
    const unsigned builds = passes > 0u ? passes : 1u;
    KFX(sums) a;
    KFX(wfit) w;
    VT origin[3], iw[6], u[3], uw[3], cov[6], pos3[3], rss, s2, f, va, ve;
    VS ok;
    size_t i, j, k;
    unsigned p, mask = 0u;
    int r, c;
    ok = KFX(build_planes)(pos, az, el, dir, m, pl, &a, origin);
    if (sigma != NULL) { /* wls_variances: square_ok of each */
        const VT s0 = KLOAD(sigma, 2u), s1 = KLOAD(sigma + 1, 2u);
        va = s0 * s0;
        ve = s1 * s1;
        ok = ok & (s0 > KV(LIT(0.0))) & (va >= KV(NORMAL_MIN)) & FINITE(va);
        ok = ok & (s1 > KV(LIT(0.0))) & (ve >= KV(NORMAL_MIN)) & FINITE(ve);
    } else {
        va = KV(LIT(1.0));
        ve = KV(LIT(1.0));
    }
    /* wls_run: MSD-LS, the first weighting point */
    ok = ok & KFX(ls_inverse)(m, a.dd, iw);
    KFX(symv)(iw, a.rhs, u);
    rss = KV(LIT(0.0));
    for (p = 0; p < builds; ++p) { /* wls_iterate */
        for (k = 0; k < 3; ++k) uw[k] = u[k];
        ok = ok & KFX(weighted_normal)(pl, m, uw, va, ve, &w);
        ok = ok & KFX(invert)(w.nw, iw);
        rss = KFX(wls_step)(iw, &w, uw, u, p < passes);
    }
    if (passes == 0u) { /* ls_sandwich */
        VT mq[6], inv[6], t[3], qa, qe, ea, ee, la[2], le[3];
        for (k = 0; k < 6; ++k) mq[k] = KV(LIT(0.0));
        (void)KFX(ls_inverse)(m, a.dd, inv);
        for (i = 0; i < m; ++i) {
            ok = ok & KFX(plane_scales)(&pl[i], u, va, ve, &qa, &qe, &ea, &ee);
            KFX(scale_normals)(&pl[i], qa / w.rho2, qe / w.rho2, la, le);
            KFX(add_planes)(mq, NULL, la, &pl[i], KV(LIT(0.0)), le,
                            KV(LIT(0.0)));
        }
        for (r = 0; r < 3; ++r) {
            for (c = 0; c < 3; ++c) {
                t[c] = (inv[x[3 * r]] * mq[x[c]] +
                        inv[x[3 * r + 1]] * mq[x[3 + c]]) +
                       inv[x[3 * r + 2]] * mq[x[6 + c]];
            }
            for (c = r; c < 3; ++c) {
                cov[r == 0 ? c : (r == 1 ? 2 + c : 5)] =
                    (t[0] * inv[x[c]] + t[1] * inv[x[3 + c]]) +
                    t[2] * inv[x[6 + c]];
            }
        }
    } else {
        for (k = 0; k < 6; ++k) cov[k] = iw[k];
    }
    s2 = rss / ((T)(2u * m) - LIT(3.0));
    f = sigma != NULL ? w.rho2 : s2 * w.rho2;
    for (k = 0; k < 6; ++k) { /* scaled_cov */
        cov[k] = f * cov[k];
        ok = ok & FINITE(cov[k]);
    }
    ok = ok & FINITE(s2);
    ok = ok & KFX(cov_check)(cov);
    for (k = 0; k < 3; ++k) { /* to_world */
        pos3[k] = u[k] + origin[k];
        ok = ok & FINITE(pos3[k]);
    }
    for (j = 0; j < LANES; ++j) {
        if (ok[j] != 0) {
            T *o = out + j * 10u;
            for (k = 0; k < 3; ++k) o[k] = pos3[k][j];
            for (k = 0; k < 6; ++k) o[3 + k] = cov[k][j];
            o[9] = s2[j];
            mask |= 1u << j;
        }
    }
    return mask;
}

#undef CIS_PLANE

#undef KV
#undef KLOAD
#undef KU
#undef ABS_BITS
#undef FINITE
#undef ANGLE_OK
#undef NORMAL_OK
