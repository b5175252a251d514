/* SPDX-License-Identifier: MIT */
/* What a user compiled with another AOA_MAX_UAVS than the library got
 * from each call (tests/c/capacity_caller.c, run by test_capacity.c). */
#ifndef AOA_CAPACITY_CALLER_H
#define AOA_CAPACITY_CALLER_H

#include <stddef.h>

typedef struct {
    int reset, add, solve_msd_ls, solve_cis, solve_msd_wls; /* statuses */
    int cis, msd_wls;         /* one-shot forms, the same state as work */
    int add_dir, cis_dir, msd_wls_dir; /* the direction-vector forms */
    int outputs_nan;          /* every output of the failed calls is NaN */
    size_t state_size;        /* the caller's sizeof(aoa_state_*) */
} caller_result;

/* The caller's capacity, and its calls on a state of exactly its own
 * size, on the heap (so ASan sees any write or read past it). */
size_t caller_max_uavs(void);
void caller_calls_f32(caller_result *r);
void caller_calls_f64(caller_result *r);

#endif
