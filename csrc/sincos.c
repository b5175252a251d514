/*
 * Portable sine and cosine: the same bits on every IEEE-754 target.
 *
 * Why not libm: glibc, newlib and NumPy round sin/cos differently in the
 * last bit, and the estimators' results must match bit for bit across
 * the host, a Cortex-M4F and the NumPy reference (pyaoa/reference.py, which
 * mirrors this code operation for operation).  The algorithm is in
 * sincos.template.c; this file holds each precision's constants.
 * Polynomial coefficients: Cephes sinf.c / sin.c (public facts).
 */
#include "aoa_internal.h"

/* ---- float ---------------------------------------------------------- */
#define T float
#define SFX(name) name##_f32
#define LIT(x) x##f
#define NAN_T AOA_NAN_F32
/* Beyond this |x| some j * part products would round (j < 2^12). */
#define SINCOS_LIMIT 2048.0f
#define FOPI 1.27323954f /* 4/pi */
#define SPLIT 4097.0f    /* 2^12 + 1 */
/* pi/4 = P1 + P2 + P3 + P4 + P5 to 84 bits, 12-bit parts. */
#define P1 0.785400390625f
#define P2 (-2.226792275905609e-06f)
#define REDUCE_TAIL(e, y)                                                    \
    ((((e) - (y) * -4.353069016360678e-10f) - (y) * 3.111400026512001e-14f) - \
     (y) * 2.860594458229364e-18f)
#define POLY_SIN(z)                                                          \
    ((-1.9515295891e-4f * (z) + 8.3321608736e-3f) * (z) - 1.6666654611e-1f)
#define POLY_COS(z)                                                          \
    ((2.443315711809948e-5f * (z) - 1.388731625493765e-3f) * (z) +           \
     4.166664568298827e-2f)
#include "sincos.template.c" /* undefines the parameters above */

/* ---- double --------------------------------------------------------- */
#define T double
#define SFX(name) name##_f64
#define LIT(x) x
#define NAN_T AOA_NAN_F64
/* Beyond this |x| some j * part products would round (j < 2^20). */
#define SINCOS_LIMIT 524288.0
#define FOPI 1.2732395447351628
#define SPLIT 134217729.0 /* 2^27 + 1 */
/* pi/4 = P1 + P2 + P3 + P4 to 152 bits, 33-bit parts. */
#define P1 0.7853981633670628
#define P2 3.038550253151983e-11
#define REDUCE_TAIL(e, y)                                                    \
    (((e) - (y) * 1.0111331243555832e-21) - (y) * 4.23921383018445e-32)
#define POLY_SIN(z)                                                          \
    (((((1.58962301576546568060e-10 * (z) - 2.50507477628578072866e-8) *    \
            (z) + 2.75573136213857245213e-6) * (z) -                         \
       1.98412698295895385996e-4) * (z) + 8.33333333332211858878e-3) *       \
         (z) - 1.66666666666666307295e-1)
#define POLY_COS(z)                                                          \
    (((((-1.13585365213876817300e-11 * (z) + 2.08757008419747316778e-9) *   \
            (z) - 2.75573141792967388112e-7) * (z) +                         \
       2.48015872888517045348e-5) * (z) - 1.38888888888730564116e-3) *       \
         (z) + 4.16666666666665929218e-2)
#include "sincos.template.c"
