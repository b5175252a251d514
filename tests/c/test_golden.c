/*
 * Golden vectors: the C core must reproduce, bit for bit, the results that
 * pyaoa.reference wrote into the .txt files of tests/golden (format:
 * tests/golden/README.md).  Every case runs twice, through the one-shot functions
 * (aoa_msd_ls_*, aoa_cis_*, aoa_msd_wls_* with a static work state) and
 * through the incremental API (aoa_reset_*, aoa_add_* per UAV, then
 * aoa_solve_msd_ls_* / aoa_solve_cis_* / aoa_solve_msd_wls_*); the status and
 * every output (msd_wls: position, the 6 covariance values xx xy xz yy yz
 * zz, sigma2) must match exactly.
 *
 * Usage: test_golden GOLDEN_DIR [FILE.txt ...]
 * (default files: msd_ls_f32.txt msd_ls_f64.txt cis_f32.txt cis_f64.txt
 * msd_wls_f32.txt msd_wls_f64.txt).
 * Prints each failing case ID, then "test_golden: N passed, M failed".
 * Cases of estimators this program does not know (later additions) and
 * cases with more UAVs than this build's AOA_MAX_UAVS are skipped with a
 * note; a malformed file or case counts as a failure.
 *
 * The case line's last two fields are <iterations> <has_init> for cis and
 * msd_ls, <passes> <has_sigma> for msd_wls, whose optional input line is
 * "sigma <sigma_az> <sigma_el>" (passed as the sigma[2] argument).
 */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "aoa3d.h"

#define LINE_MAX_LEN 4096
#define MAX_KEYS 16  /* keyed output lines per case */
#define MAX_VALUES 8 /* values per keyed line */

typedef struct {
    char key[32];
    int n;
    uint64_t v[MAX_VALUES];
} keyed;

typedef struct {
    char id[64];
    char estimator[32];
    char precision[8];
    unsigned long m;
    unsigned long iterations; /* K (cis), P (msd_wls) */
    int has_init;             /* init line (cis), sigma line (msd_wls) */
    unsigned long n_uav; /* uav lines read */
    int have_init;
    uint64_t init[3];
    int have_sigma;
    uint64_t sigma[2];
    int have_status;
    int status;
    int n_keys;
    keyed out[MAX_KEYS];
    int bad_format; /* a format error inside the case */
} golden_case;

/* One UAV record (x y z az el) per line, up to the core's capacity; cases
 * with more UAVs than this build holds are skipped. */
static uint64_t uav_bits[AOA_MAX_UAVS][5];

static int n_passed;
static int n_failed;
static int n_skipped;

/* ------------------------------------------------------------------ */
/* Parsing                                                            */

/* Parse up to max hex values "0x" + width lowercase digits; returns the
 * count, or -1 on a malformed token. */
static int parse_hex_values(const char *p, int width, uint64_t *v, int max)
{
    int n = 0;
    for (;;) {
        const char *q;
        char *end;
        int k;
        while (*p == ' ' || *p == '\t') {
            ++p;
        }
        if (*p == '\0' || *p == '#' || *p == '\n' || *p == '\r') {
            return n;
        }
        if (n == max || p[0] != '0' || p[1] != 'x') {
            return -1;
        }
        for (q = p + 2, k = 0; (*q >= '0' && *q <= '9') ||
                               (*q >= 'a' && *q <= 'f');
             ++q) {
            ++k;
        }
        if (k != width) {
            return -1;
        }
        v[n++] = (uint64_t)strtoull(p, &end, 16);
        if (end != q) {
            return -1;
        }
        p = q;
    }
}

static int hex_width(const golden_case *c)
{
    return strcmp(c->precision, "f32") == 0 ? 8 : 16;
}

static const keyed *find_key(const golden_case *c, const char *key)
{
    int i;
    for (i = 0; i < c->n_keys; ++i) {
        if (strcmp(c->out[i].key, key) == 0) {
            return &c->out[i];
        }
    }
    return NULL;
}

/* ------------------------------------------------------------------ */
/* Comparison                                                         */

static int case_failed; /* set by fail(), reset per case */

static void fail(const golden_case *c, const char *api, const char *what)
{
    if (!case_failed) {
        printf("FAIL %s\n", c->id);
    }
    case_failed = 1;
    printf("  %s [%s]: %s\n", c->id, api, what);
}

static void expect_status(const golden_case *c, const char *api, int got)
{
    if (got != c->status) {
        char msg[128];
        sprintf(msg, "status %d (%s), expected %d (%s)", got,
                aoa_status_name(got), c->status, aoa_status_name(c->status));
        fail(c, api, msg);
    }
}

static void expect_bits(const golden_case *c, const char *api,
                        const char *key, int n, const uint64_t *got)
{
    const keyed *k = find_key(c, key);
    int i;
    char msg[160];
    if (k == NULL || k->n != n) {
        sprintf(msg, "golden line '%s' missing or not %d values", key, n);
        fail(c, api, msg);
        return;
    }
    for (i = 0; i < n; ++i) {
        if (got[i] != k->v[i]) {
            sprintf(msg, "%s[%d] = 0x%0*llx, expected 0x%0*llx", key, i,
                    hex_width(c), (unsigned long long)got[i], hex_width(c),
                    (unsigned long long)k->v[i]);
            fail(c, api, msg);
        }
    }
}

/* ------------------------------------------------------------------ */
/* Running one case, once per precision                               */

#define DEFINE_RUN(T, U, SFX)                                                 \
    static T SFX##_from(uint64_t b)                                           \
    {                                                                         \
        U u = (U)b;                                                           \
        T x;                                                                  \
        memcpy(&x, &u, sizeof x);                                             \
        return x;                                                             \
    }                                                                         \
    static uint64_t SFX##_bits(T x)                                           \
    {                                                                         \
        U u;                                                                  \
        memcpy(&u, &x, sizeof u);                                             \
        return (uint64_t)u;                                                   \
    }                                                                         \
    static void run_##SFX(const golden_case *c)                               \
    {                                                                         \
        static T pos[AOA_MAX_UAVS][3], az[AOA_MAX_UAVS], el[AOA_MAX_UAVS];    \
        static aoa_state_##SFX work, state;                                   \
        T init[3], out[3];                                                    \
        const T *ini = c->has_init ? init : NULL;                             \
        aoa_cis_result_##SFX r;                                               \
        uint64_t got[3];                                                      \
        unsigned long i;                                                      \
        int st, k;                                                            \
        const int cis = strcmp(c->estimator, "cis") == 0;                     \
        for (i = 0; i < c->m; ++i) {                                          \
            pos[i][0] = SFX##_from(uav_bits[i][0]);                           \
            pos[i][1] = SFX##_from(uav_bits[i][1]);                           \
            pos[i][2] = SFX##_from(uav_bits[i][2]);                           \
            az[i] = SFX##_from(uav_bits[i][3]);                               \
            el[i] = SFX##_from(uav_bits[i][4]);                               \
        }                                                                     \
        for (k = 0; k < 3; ++k) {                                             \
            init[k] = SFX##_from(c->init[k]);                                 \
        }                                                                     \
        /* one-shot */                                                        \
        if (cis) {                                                            \
            st = aoa_cis_##SFX((const T(*)[3])pos, az, el, (size_t)c->m,      \
                               (unsigned)c->iterations, ini, &work, &r);      \
        } else {                                                              \
            st = aoa_msd_ls_##SFX((const T(*)[3])pos, az, el, (size_t)c->m,   \
                                  r.position);                                \
        }                                                                     \
        expect_status(c, "one-shot", st);                                     \
        for (k = 0; k < 3; ++k) {                                             \
            got[k] = SFX##_bits(r.position[k]);                               \
        }                                                                     \
        expect_bits(c, "one-shot", "position", 3, got);                       \
        if (cis) {                                                            \
            got[0] = SFX##_bits(r.radius);                                    \
            expect_bits(c, "one-shot", "radius", 1, got);                     \
            got[0] = SFX##_bits(r.sigma2_paper);                              \
            expect_bits(c, "one-shot", "sigma2_paper", 1, got);               \
            got[0] = SFX##_bits(r.sigma2);                                    \
            expect_bits(c, "one-shot", "sigma2", 1, got);                     \
        }                                                                     \
        /* incremental: reset, add each UAV, solve */                         \
        st = aoa_reset_##SFX(&state);                                         \
        for (i = 0; st == AOA_OK && i < c->m; ++i) {                          \
            st = aoa_add_##SFX(&state, pos[i], az[i], el[i]);                 \
        }                                                                     \
        if (st != AOA_OK) { /* the first failing UAV decides */               \
            expect_status(c, "incremental add", st);                          \
            return;                                                           \
        }                                                                     \
        if (cis) {                                                            \
            st = aoa_solve_cis_##SFX(&state, (unsigned)c->iterations, ini,    \
                                     &r);                                     \
        } else {                                                              \
            st = aoa_solve_msd_ls_##SFX(&state, out);                            \
            memcpy(r.position, out, sizeof out);                              \
        }                                                                     \
        expect_status(c, "incremental", st);                                  \
        for (k = 0; k < 3; ++k) {                                             \
            got[k] = SFX##_bits(r.position[k]);                               \
        }                                                                     \
        expect_bits(c, "incremental", "position", 3, got);                    \
        if (cis) {                                                            \
            got[0] = SFX##_bits(r.radius);                                    \
            expect_bits(c, "incremental", "radius", 1, got);                  \
            got[0] = SFX##_bits(r.sigma2_paper);                              \
            expect_bits(c, "incremental", "sigma2_paper", 1, got);            \
            got[0] = SFX##_bits(r.sigma2);                                    \
            expect_bits(c, "incremental", "sigma2", 1, got);                  \
        }                                                                     \
    }

DEFINE_RUN(float, uint32_t, f32)
DEFINE_RUN(double, uint64_t, f64)

/* MSD-WLS: one-shot aoa_msd_wls_* (static work state), then reset + add +
 * aoa_solve_msd_wls_*; status, position, covariance and sigma2 bit for bit. */
#define DEFINE_RUN_WLS(T, SFX)                                                \
    static void expect_wls_##SFX(const golden_case *c, const char *api,       \
                                 const aoa_msd_wls_result_##SFX *r)               \
    {                                                                         \
        uint64_t got[6];                                                      \
        int k;                                                                \
        for (k = 0; k < 3; ++k) {                                             \
            got[k] = SFX##_bits(r->position[k]);                              \
        }                                                                     \
        expect_bits(c, api, "position", 3, got);                              \
        for (k = 0; k < 6; ++k) {                                             \
            got[k] = SFX##_bits(r->covariance[k]);                            \
        }                                                                     \
        expect_bits(c, api, "covariance", 6, got);                            \
        got[0] = SFX##_bits(r->sigma2);                                       \
        expect_bits(c, api, "sigma2", 1, got);                                \
    }                                                                         \
    static void run_wls_##SFX(const golden_case *c)                           \
    {                                                                         \
        static T pos[AOA_MAX_UAVS][3], az[AOA_MAX_UAVS], el[AOA_MAX_UAVS];    \
        static aoa_state_##SFX work, state;                                   \
        T sigma[2];                                                           \
        const T *sig = c->has_init ? sigma : NULL;                            \
        aoa_msd_wls_result_##SFX r;                                               \
        unsigned long i;                                                      \
        int st;                                                               \
        for (i = 0; i < c->m; ++i) {                                          \
            pos[i][0] = SFX##_from(uav_bits[i][0]);                           \
            pos[i][1] = SFX##_from(uav_bits[i][1]);                           \
            pos[i][2] = SFX##_from(uav_bits[i][2]);                           \
            az[i] = SFX##_from(uav_bits[i][3]);                               \
            el[i] = SFX##_from(uav_bits[i][4]);                               \
        }                                                                     \
        sigma[0] = SFX##_from(c->sigma[0]);                                   \
        sigma[1] = SFX##_from(c->sigma[1]);                                   \
        /* one-shot; the work state holds garbage from the previous case */  \
        memset(&r, 0x5a, sizeof r);                                           \
        st = aoa_msd_wls_##SFX((const T(*)[3])pos, az, el, (size_t)c->m,      \
                               (unsigned)c->iterations, sig, &work, &r);      \
        expect_status(c, "wls one-shot", st);                                 \
        expect_wls_##SFX(c, "wls one-shot", &r);                              \
        /* incremental: reset, add each UAV, solve */                         \
        st = aoa_reset_##SFX(&state);                                         \
        for (i = 0; st == AOA_OK && i < c->m; ++i) {                          \
            st = aoa_add_##SFX(&state, pos[i], az[i], el[i]);                 \
        }                                                                     \
        if (st != AOA_OK) { /* the first failing UAV decides */               \
            expect_status(c, "wls incremental add", st);                      \
            return;                                                           \
        }                                                                     \
        memset(&r, 0xa5, sizeof r);                                           \
        st = aoa_solve_msd_wls_##SFX(&state, (unsigned)c->iterations, sig, &r);   \
        expect_status(c, "wls incremental", st);                              \
        expect_wls_##SFX(c, "wls incremental", &r);                           \
    }

DEFINE_RUN_WLS(float, f32)
DEFINE_RUN_WLS(double, f64)

static void finish_case(const golden_case *c)
{
    const int f32 = strcmp(c->precision, "f32") == 0;
    const int f64 = strcmp(c->precision, "f64") == 0;
    const int wls = strcmp(c->estimator, "msd_wls") == 0;
    const int known = strcmp(c->estimator, "msd_ls") == 0 ||
                      strcmp(c->estimator, "cis") == 0 || wls;
    case_failed = 0;
    if (!known) { /* a newer estimator: not checked here */
        printf("skip %s: estimator '%s' is not checked by this program\n",
               c->id, c->estimator);
        ++n_skipped;
        return;
    }
    if (c->m > AOA_MAX_UAVS) {
        printf("skip %s: m = %lu exceeds AOA_MAX_UAVS = %d of this build\n",
               c->id, c->m, AOA_MAX_UAVS);
        ++n_skipped;
        return;
    }
    if (c->bad_format) {
        fail(c, "parse", "malformed line in this case");
    } else if (c->n_uav != c->m) {
        fail(c, "parse", "number of uav lines differs from m");
    } else if (!c->have_status) {
        fail(c, "parse", "no status line");
    } else if (!wls && c->has_init != c->have_init) {
        fail(c, "parse", "has_init does not match the init line");
    } else if (wls && c->has_init != c->have_sigma) {
        fail(c, "parse", "has_sigma does not match the sigma line");
    } else if (!(f32 || f64)) {
        fail(c, "parse", "unknown precision");
    } else if (wls) {
        if (f32) {
            run_wls_f32(c);
        } else {
            run_wls_f64(c);
        }
    } else if (f32) {
        run_f32(c);
    } else {
        run_f64(c);
    }
    if (case_failed) {
        ++n_failed;
    } else {
        ++n_passed;
    }
}

/* Read one file; returns 0 if it was well formed. */
static int read_file(const char *path)
{
    static golden_case c;
    char line[LINE_MAX_LEN];
    int in_case = 0, lineno = 0, errors = 0;
    FILE *f = fopen(path, "r");
    if (f == NULL) {
        printf("FAIL cannot open %s\n", path);
        return 1;
    }
    while (fgets(line, sizeof line, f) != NULL) {
        char key[32];
        int off = 0;
        ++lineno;
        if (strchr(line, '\n') == NULL && !feof(f)) {
            printf("FAIL %s:%d: line too long\n", path, lineno);
            ++errors;
            break;
        }
        if (line[0] == '#' || sscanf(line, "%31s%n", key, &off) != 1) {
            continue; /* comment or blank */
        }
        if (strcmp(key, "case") == 0) {
            if (in_case) {
                printf("FAIL %s:%d: 'case' before 'end' of %s\n", path,
                       lineno, c.id);
                ++errors;
            }
            memset(&c, 0, sizeof c);
            if (sscanf(line + off, "%63s %31s %7s %lu %lu %d", c.id,
                       c.estimator, c.precision, &c.m, &c.iterations,
                       &c.has_init) != 6) {
                printf("FAIL %s:%d: malformed case line\n", path, lineno);
                ++errors;
                in_case = 0;
                continue;
            }
            in_case = 1;
        } else if (!in_case) {
            printf("FAIL %s:%d: '%s' outside a case\n", path, lineno, key);
            ++errors;
        } else if (strcmp(key, "end") == 0) {
            finish_case(&c);
            in_case = 0;
        } else if (strcmp(key, "status") == 0) {
            c.have_status = sscanf(line + off, "%d", &c.status) == 1;
            c.bad_format |= !c.have_status;
        } else {
            uint64_t v[MAX_VALUES];
            const int wls = strcmp(c.estimator, "msd_wls") == 0;
            int n = parse_hex_values(line + off, hex_width(&c), v, MAX_VALUES);
            if (n < 0) {
                printf("  %s:%d: malformed values\n", path, lineno);
                c.bad_format = 1;
            } else if (strcmp(key, "uav") == 0) {
                if (n != 5) {
                    c.bad_format = 1;
                } else if (c.n_uav < AOA_MAX_UAVS) {
                    memcpy(uav_bits[c.n_uav], v, sizeof uav_bits[0]);
                }
                ++c.n_uav;
            } else if (strcmp(key, "init") == 0) {
                /* cis input; an init line in an msd_wls case is an error */
                c.bad_format |= n != 3 || wls;
                c.have_init = 1;
                memcpy(c.init, v, sizeof c.init);
            } else if (strcmp(key, "sigma") == 0) {
                /* msd_wls input {sigma_az, sigma_el} */
                c.bad_format |= n != 2 || !wls;
                c.have_sigma = 1;
                memcpy(c.sigma, v, sizeof c.sigma);
            } else if (c.n_keys < MAX_KEYS) { /* an output, kept by name */
                keyed *k = &c.out[c.n_keys++];
                strcpy(k->key, key);
                k->n = n;
                memcpy(k->v, v, sizeof k->v);
            } else {
                c.bad_format = 1;
            }
        }
    }
    if (in_case) {
        printf("FAIL %s: file ends inside case %s\n", path, c.id);
        ++errors;
    }
    fclose(f);
    return errors;
}

int main(int argc, char **argv)
{
    static const char *const defaults[] = {
        "msd_ls_f32.txt", "msd_ls_f64.txt", "cis_f32.txt",
        "cis_f64.txt",    "msd_wls_f32.txt", "msd_wls_f64.txt"};
    const char *const *names = defaults;
    int n_names = (int)(sizeof defaults / sizeof defaults[0]), i, errors = 0;
    if (argc < 2) {
        fprintf(stderr, "usage: %s GOLDEN_DIR [FILE.txt ...]\n", argv[0]);
        return 2;
    }
    if (argc > 2) {
        names = (const char *const *)(argv + 2);
        n_names = argc - 2;
    }
    for (i = 0; i < n_names; ++i) {
        char path[2048];
        if (strlen(argv[1]) + strlen(names[i]) + 2 > sizeof path) {
            printf("FAIL path too long: %s\n", names[i]);
            ++errors;
            continue;
        }
        strcpy(path, argv[1]);
        strcat(path, "/");
        strcat(path, names[i]);
        errors += read_file(path);
    }
    if (n_skipped > 0) {
        printf("test_golden: %d cases skipped (unknown estimator, or more "
               "UAVs than this build)\n", n_skipped);
    }
    if (errors > 0 || n_passed + n_failed == 0) {
        /* a file that cannot be read or parsed counts as one failure */
        n_failed += errors > 0 ? errors : 1;
    }
    printf("test_golden: %d passed, %d failed\n", n_passed, n_failed);
    return n_failed == 0 ? 0 : 1;
}
