/* A tiny test harness: no third-party C dependency. */
#ifndef AOA_CHECK_H
#define AOA_CHECK_H

#include <stdio.h>

static int check_passed;
static int check_failed;

#define CHECK(cond)                                                         \
    do {                                                                    \
        if (cond) {                                                         \
            ++check_passed;                                                 \
        } else {                                                            \
            ++check_failed;                                                 \
            fprintf(stderr, "%s:%d: CHECK failed: %s\n", __FILE__, __LINE__, \
                    #cond);                                                 \
        }                                                                   \
    } while (0)

#define CHECK_MSG(cond, ...)                                                \
    do {                                                                    \
        if (cond) {                                                         \
            ++check_passed;                                                 \
        } else {                                                            \
            ++check_failed;                                                 \
            fprintf(stderr, "%s:%d: CHECK failed: %s: ", __FILE__, __LINE__, \
                    #cond);                                                 \
            fprintf(stderr, __VA_ARGS__);                                   \
            fputc('\n', stderr);                                            \
        }                                                                   \
    } while (0)

/* Prints the closing line and returns the exit code. */
static int check_report(const char *name)
{
    printf("%s: %d passed, %d failed\n", name, check_passed, check_failed);
    return check_failed == 0 ? 0 : 1;
}

/* Deterministic xorshift64* in [0, 1). */
static unsigned long long check_rng_state = 0x9E3779B97F4A7C15ull;
static inline double check_uniform(void)
{
    check_rng_state ^= check_rng_state >> 12;
    check_rng_state ^= check_rng_state << 25;
    check_rng_state ^= check_rng_state >> 27;
    return (double)((check_rng_state * 2685821657736338717ull) >> 11) *
           (1.0 / 9007199254740992.0);
}

#endif
