/*
 * Types of the generated golden_data.h (tests/golden/gen_c_header.py writes
 * it at build time from the golden files and the estimator table
 * pyaoa/_estimators.py).  Every float is its IEEE-754 bit pattern.
 */
#ifndef GOLDEN_TYPES_H
#define GOLDEN_TYPES_H

#include <stdint.h>

#define GOLDEN_MAX_FIELDS 8 /* output fields per estimator */

/* One estimator as the golden files know it: its outputs in file order. */
typedef struct {
    const char *name;                        /* "msd_ls", the C stem */
    uint8_t n_extra;                         /* values of the extra line */
    uint8_t n_out;                           /* values over all fields */
    uint8_t n_fields;
    const char *field[GOLDEN_MAX_FIELDS];    /* "position", ... */
    uint8_t width[GOLDEN_MAX_FIELDS];        /* values per field */
    uint32_t n_cases;                        /* embedded, both precisions */
    uint8_t directions;                      /* 1: bearings as vectors */
} golden_estimator;

/* One case.  uav indexes the first of its m rows {x, y, z, az, el, 0}
 * (an estimator with directions: {x, y, z, dx, dy, dz}) in
 * golden_uav_f32 / _f64; extra (the optional input: cis init, msd_wls
 * sigma, when has_extra) and out (the expected outputs, n_out of its
 * estimator) index golden_val_f32 / _f64. */
typedef struct {
    const char *id;
    uint8_t estimator;  /* index into golden_estimators */
    uint8_t has_extra;
    uint16_t m;
    uint32_t count;     /* K (cis), P (msd_wls), 0 */
    uint32_t uav;
    uint32_t extra;
    uint32_t out;
    int32_t status;
} golden_case;

#endif /* GOLDEN_TYPES_H */
