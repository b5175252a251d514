/* A tiny test harness: no third-party C dependency. */
#ifndef AOA_CHECK_H
#define AOA_CHECK_H

#include <stdio.h>

static int check_passed;
static int check_failed;

/* Counts one check; a failed one is reported as "FILE:LINE: CHECK failed:
 * COND" with the line left open for the caller's message, and gives 0. */
static int check_count(int ok, const char *file, int line, const char *cond)
{
    if (ok) {
        ++check_passed;
        return 1;
    }
    ++check_failed;
    fprintf(stderr, "%s:%d: CHECK failed: %s", file, line, cond);
    return 0;
}

#define CHECK(cond)                                                         \
    do {                                                                    \
        if (!check_count((cond) ? 1 : 0, __FILE__, __LINE__, #cond)) {      \
            fputc('\n', stderr);                                            \
        }                                                                   \
    } while (0)

/* The message (printf arguments) is evaluated only when the check fails. */
#define CHECK_MSG(cond, ...)                                                \
    do {                                                                    \
        if (!check_count((cond) ? 1 : 0, __FILE__, __LINE__, #cond)) {      \
            fputs(": ", stderr);                                            \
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
