/* A 6x6 symmetric matrix packed as 21 (row-major upper triangle, as the
 * tracker's covariance) passes a double Cholesky: the check a caller would
 * make, independent of the tracker's own positive-definiteness test.
 * Shared by tests/c/track_tests.template.c and the tracker's fuzz target. */
#ifndef AOA_TEST_SPD6_H
#define AOA_TEST_SPD6_H

#include <math.h>

static int spd6_packed(const double c[21])
{
    double a[6][6], l[6][6];
    int r, k, j, n = 0;
    for (r = 0; r < 6; ++r) {
        for (k = r; k < 6; ++k) {
            a[r][k] = a[k][r] = c[n++];
        }
    }
    for (j = 0; j < 6; ++j) {
        double s = a[j][j];
        for (k = 0; k < j; ++k) s -= l[j][k] * l[j][k];
        if (!(s > 0.0)) {
            return 0;
        }
        l[j][j] = sqrt(s);
        for (r = j + 1; r < 6; ++r) {
            double v = a[r][j];
            for (k = 0; k < j; ++k) v -= l[r][k] * l[j][k];
            l[r][j] = v / l[j][j];
        }
    }
    return 1;
}

#endif
