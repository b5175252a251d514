/* SPDX-License-Identifier: MIT */
/*
 * Constants of the portable sincos (sincos.template.c), both precisions,
 * named NAME_f32 / NAME_f64 so that a template reaches its precision's
 * with SFX(NAME).  pyaoa/reference/_precision.py holds the same values.
 * Polynomial coefficients: Cephes sinf.c / cosf.c and sin.c / cos.c
 * (public facts); the pi/2 parts: pi/2 to 64 (float) / 146 (double) bits.
 */
#ifndef AOA_SINCOS_CONSTS_H
#define AOA_SINCOS_CONSTS_H

/* ---- float ---------------------------------------------------------- */
#define AOA_SC_INV_PIO2_f32 0x1.45f306p-1f /* 2/pi */
#define AOA_SC_ROUND_f32 0x1.8p23f         /* 1.5 * 2^23: x + it rounds x */
/* pi/2 = P1 + P2 + P3 (21 + 21 + 22 bits): k * P1, k * P2 exact for
 * |k| <= 8, and x - k P1 exact (Sterbenz). */
#define AOA_SC_PIO2_1_f32 0x1.921fbp0f
#define AOA_SC_PIO2_2_f32 0x1.5110bp-22f
#define AOA_SC_PIO2_3_f32 0x1.184698p-44f
#define AOA_SC_POLY_SIN_f32(z)                                               \
    ((-1.9515295891e-4f * (z) + 8.3321608736e-3f) * (z) - 1.6666654611e-1f)
#define AOA_SC_POLY_COS_f32(z)                                               \
    ((2.443315711809948e-5f * (z) - 1.388731625493765e-3f) * (z) +           \
     4.166664568298827e-2f)

/* ---- double --------------------------------------------------------- */
/* AOA_EXACT_F64 (aoa3d.h): -fsingle-precision-constant cannot shorten
 * them.  The polynomial coefficients are Cephes' decimal values (in the
 * comments) rounded to double, written exactly. */
#define AOA_SC_INV_PIO2_f64 AOA_EXACT_F64(0x1.45f306dc9c883p-1)
#define AOA_SC_ROUND_f64 AOA_EXACT_F64(0x1.8p52)
/* pi/2 = P1 + P2 + P3 (50 + 43 + 53 bits), exact products as above. */
#define AOA_SC_PIO2_1_f64 AOA_EXACT_F64(0x1.921fb54442d18p+0)
#define AOA_SC_PIO2_2_f64 AOA_EXACT_F64(0x1.1a62633145c00p-54)
#define AOA_SC_PIO2_3_f64 AOA_EXACT_F64(0x1.b839a252049c1p-104)
#define AOA_SC_S1_f64 AOA_EXACT_F64(0x1.5d8fd1fd19ccdp-33)  /* 1.58962301576546568060e-10 */
#define AOA_SC_S2_f64 AOA_EXACT_F64(0x1.ae5e5a9291f5dp-26)  /* 2.50507477628578072866e-8 */
#define AOA_SC_S3_f64 AOA_EXACT_F64(0x1.71de3567d48a1p-19)  /* 2.75573136213857245213e-6 */
#define AOA_SC_S4_f64 AOA_EXACT_F64(0x1.a01a019bfdf03p-13)  /* 1.98412698295895385996e-4 */
#define AOA_SC_S5_f64 AOA_EXACT_F64(0x1.111111110f7d0p-7)   /* 8.33333333332211858878e-3 */
#define AOA_SC_S6_f64 AOA_EXACT_F64(0x1.5555555555548p-3)   /* 1.66666666666666307295e-1 */
#define AOA_SC_C1_f64 AOA_EXACT_F64(0x1.8fa49a0861a9bp-37)  /* 1.13585365213876817300e-11 */
#define AOA_SC_C2_f64 AOA_EXACT_F64(0x1.1ee9d7b4e3f05p-29)  /* 2.08757008419747316778e-9 */
#define AOA_SC_C3_f64 AOA_EXACT_F64(0x1.27e4f7eac4bc6p-22)  /* 2.75573141792967388112e-7 */
#define AOA_SC_C4_f64 AOA_EXACT_F64(0x1.a01a019c844f5p-16)  /* 2.48015872888517045348e-5 */
#define AOA_SC_C5_f64 AOA_EXACT_F64(0x1.6c16c16c14f91p-10)  /* 1.38888888888730564116e-3 */
#define AOA_SC_C6_f64 AOA_EXACT_F64(0x1.555555555554bp-5)   /* 4.16666666666665929218e-2 */
#define AOA_SC_POLY_SIN_f64(z)                                               \
    (((((AOA_SC_S1_f64 * (z) - AOA_SC_S2_f64) * (z) + AOA_SC_S3_f64) * (z) - \
       AOA_SC_S4_f64) * (z) + AOA_SC_S5_f64) * (z) - AOA_SC_S6_f64)
#define AOA_SC_POLY_COS_f64(z)                                               \
    ((((((-AOA_SC_C1_f64) * (z) + AOA_SC_C2_f64) * (z) - AOA_SC_C3_f64) *    \
       (z) + AOA_SC_C4_f64) * (z) - AOA_SC_C5_f64) * (z) + AOA_SC_C6_f64)

#endif /* AOA_SINCOS_CONSTS_H */
