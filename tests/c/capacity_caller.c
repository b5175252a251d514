/* SPDX-License-Identifier: MIT */
/*
 * A user of the library compiled with another AOA_MAX_UAVS than the
 * library (8 here; the library's is the build's, 256 by default): its
 * aoa_state_* has another layout and a smaller size.  Every call must
 * return a status without touching memory past the caller's struct;
 * test_capacity.c runs this under ASan (tests/sanitize.sh).
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#undef AOA_MAX_UAVS
#define AOA_MAX_UAVS 8
#include "aoa3d.h"

#include "capacity_caller.h"

size_t caller_max_uavs(void)
{
    return AOA_MAX_UAVS;
}

#define CALLER_CALLS(P, T)                                                  \
    void caller_calls_##P(caller_result *r)                                 \
    {                                                                       \
        static const T pos[3][3] = {{0, 0, 0}, {10, 0, 0}, {0, 10, 5}};     \
        static const T az[3] = {(T)0.7, (T)2.1, (T)-1.2};                   \
        static const T el[3] = {(T)0.1, (T)0.3, (T)-0.2};                   \
        static const T dir[3][3] = {{1, 2, 0}, {-1, 1, 1}, {0, -1, 2}};     \
        T p[3];                                                             \
        aoa_cis_result_##P c;                                               \
        aoa_msd_wls_result_##P w;                                           \
        aoa_state_##P *s = (aoa_state_##P *)malloc(sizeof *s);              \
        if (s == NULL) {                                                    \
            abort();                                                        \
        }                                                                   \
        memset(s, 0xa5, sizeof *s); /* what the stack or heap held */      \
        r->state_size = sizeof *s;                                          \
        r->reset = aoa_reset_##P(s);                                        \
        r->add = aoa_add_##P(s, pos[0], az[0], el[0]);                      \
        r->solve_msd_ls = aoa_solve_msd_ls_##P(s, p);                       \
        r->solve_cis = aoa_solve_cis_##P(s, 3u, NULL, &c);                  \
        r->solve_msd_wls = aoa_solve_msd_wls_##P(s, 1u, NULL, &w);          \
        r->outputs_nan = isnan(p[0]) && isnan(c.position[0]) &&             \
                         isnan(c.sigma2) && isnan(w.position[0]) &&         \
                         isnan(w.covariance[5]);                            \
        r->cis = aoa_cis_##P(pos, az, el, 3u, 3u, NULL, s, &c);             \
        r->msd_wls = aoa_msd_wls_##P(pos, az, el, 3u, 1u, NULL, s, &w);     \
        r->outputs_nan = r->outputs_nan && isnan(c.radius) &&               \
                         isnan(w.sigma2);                                   \
        r->add_dir = aoa_add_dir_##P(s, pos[0], dir[0]);                    \
        r->cis_dir = aoa_cis_dir_##P(pos, dir, 3u, 3u, NULL, s, &c);        \
        r->msd_wls_dir = aoa_msd_wls_dir_##P(pos, dir, 3u, 1u, NULL, s, &w); \
        r->outputs_nan = r->outputs_nan && isnan(c.position[1]) &&          \
                         isnan(w.position[1]);                              \
        free(s);                                                            \
    }

CALLER_CALLS(f32, float)
CALLER_CALLS(f64, double)
