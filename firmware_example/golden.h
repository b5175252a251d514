/* Types of the generated golden_data.h (see gen_golden_header.py). */
#ifndef GOLDEN_H
#define GOLDEN_H

#include <stdint.h>

enum { GOLDEN_MSD_LS = 0, GOLDEN_CIS = 1, GOLDEN_MSD_WLS = 2 };

/* One case; every float is its IEEE bit pattern.  uav indexes the first of
 * the case's m rows {x, y, z, az, el} in golden_uav_f32 / _f64.
 * msd_wls: iterations = P, has_init = has_sigma (sigma[] is the sigma
 * argument when 1, NULL when 0), covariance = xx xy xz yy yz zz, sigma2. */
typedef struct {
    const char *id;
    uint8_t estimator;
    uint8_t has_init;
    uint16_t m;
    uint32_t iterations;
    uint32_t uav;
    int32_t status;
    uint32_t init[3];
    uint32_t position[3];
    uint32_t radius, sigma2_paper; /* cis only */
    uint32_t sigma2;               /* cis, msd_wls */
    uint32_t sigma[2];             /* msd_wls input */
    uint32_t covariance[6];        /* msd_wls */
} golden_case_f32;

typedef struct {
    const char *id;
    uint8_t estimator;
    uint8_t has_init;
    uint16_t m;
    uint32_t iterations;
    uint32_t uav;
    int32_t status;
    uint64_t init[3];
    uint64_t position[3];
    uint64_t radius, sigma2_paper;
    uint64_t sigma2;
    uint64_t sigma[2];
    uint64_t covariance[6];
} golden_case_f64;

#endif /* GOLDEN_H */
