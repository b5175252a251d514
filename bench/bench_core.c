/*
 * bench_core: time the aoa3d C core called directly (no Python), to show
 * what the pyaoa wrapper adds.  Used by `python -m pyaoa bench`
 * (bench/pyaoa_bench/, core.py), which builds it with the system C compiler from a
 * source checkout and feeds it the very inputs it gives pyaoa; it also
 * runs on its own.
 *
 * Usage:
 *   bench_core [options] FILE          inputs from FILE (format below)
 *   bench_core [options] --synthetic M N
 *                                      N noise-free cases of M UAVs in a
 *                                      50-unit cube around the origin
 * Options:
 *   --batch LIST      comma-separated batch sizes (default 1,100,N); each
 *                     batch uses the first n cases of the input
 *   --methods LIST    of msd,cis,wls (default all)
 *   --dtypes LIST     of f32,f64 (default both)
 *   --iterations K    CIS iterations (default 3)
 *   --passes P        MSD-WLS passes (default 1)
 *   --min-time S      seconds of timed passes per measurement (default 0.2)
 *   --min-reps R      at least R timed passes (default 3)
 *   --max-reps R      at most R timed passes (default 25)
 *   --hot             batch n solves the first n cases every time (warm
 *                     caches, trained branch predictor) instead of the next
 *                     n cases of the input
 *
 * Input FILE (native byte order, what pyaoa_bench.core.write_input writes):
 *   char magic[8] = "AOABENCH"; uint64 n; uint64 m;
 *   double pos[n][m][3]; double az[n][m]; double el[n][m];
 * float32 runs use the same inputs rounded to float (a C cast, the same
 * rounding as numpy's astype(float32)).
 *
 * Timing: one pass solves `inner` batches of n cases, `inner` chosen so that
 * a pass lasts >= ~2 ms; each batch takes the next n cases of the input
 * (wrapping around), as pyaoa_bench/timing.py does with pyaoa; best pass of
 * several (CLOCK_MONOTONIC).  Output, one line per measurement:
 *   result METHOD DTYPE M BATCH REPS BEST_NS MEDIAN_NS CHECKSUM NFAIL CPU_NS
 * with times per solve in ns (wall clock; CPU_NS: the best pass in process
 * CPU time, which excludes time the CPU spent on other processes), CHECKSUM the wrapping 64-bit sum of the bit
 * patterns of every output position (x, y, z) of the batch (pyaoa_bench.core.bit_checksum
 * computes the same sum over pyaoa's outputs: equal means bit-identical),
 * NFAIL the number of cases whose status is not AOA_OK.
 */
#define _POSIX_C_SOURCE 199309L

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "aoa3d.h"

typedef double vec3_f64[3];
typedef float vec3_f32[3];

static size_t g_n, g_m;
static vec3_f64 *g_pos64;
static double *g_az64, *g_el64;
static vec3_f32 *g_pos32;
static float *g_az32, *g_el32;
static double *g_out64; /* n x 3 */
static float *g_out32;
static int *g_status;
static aoa_state_f64 g_work64; /* static: about 20 KB at AOA_MAX_UAVS 256 */
static aoa_state_f32 g_work32;

static unsigned g_iterations = 3u, g_passes = 1u;
static size_t g_cursor;
static int g_hot;

static double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* CPU time of this process: excludes the time other processes hold the
 * CPU, so that a loaded machine shows as wall time > CPU time. */
static double cpu_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static void die(const char *msg)
{
    fprintf(stderr, "bench_core: %s\n", msg);
    exit(2);
}

static void *xmalloc(size_t bytes)
{
    void *p = malloc(bytes ? bytes : 1u);
    if (p == NULL) {
        die("out of memory");
    }
    return p;
}

static void read_exact(FILE *f, void *buf, size_t bytes)
{
    if (fread(buf, 1u, bytes, f) != bytes) {
        die("input file too short");
    }
}

static void alloc_inputs(void)
{
    size_t nm = g_n * g_m;
    g_pos64 = xmalloc(nm * sizeof(vec3_f64));
    g_az64 = xmalloc(nm * sizeof(double));
    g_el64 = xmalloc(nm * sizeof(double));
}

static void load_file(const char *path)
{
    char magic[8];
    uint64_t hdr[2];
    FILE *f = fopen(path, "rb");
    if (f == NULL) {
        die("cannot open input file");
    }
    read_exact(f, magic, sizeof magic);
    if (memcmp(magic, "AOABENCH", 8u) != 0) {
        die("not a bench input file (bad magic)");
    }
    read_exact(f, hdr, sizeof hdr);
    g_n = (size_t)hdr[0];
    g_m = (size_t)hdr[1];
    if (g_n < 1u || g_m < 1u) {
        die("empty input");
    }
    alloc_inputs();
    read_exact(f, g_pos64, g_n * g_m * sizeof(vec3_f64));
    read_exact(f, g_az64, g_n * g_m * sizeof(double));
    read_exact(f, g_el64, g_n * g_m * sizeof(double));
    fclose(f);
}

/* Noise-free geometry from a fixed LCG: UAVs uniform in a 50-unit cube
 * around a source at the origin, source-to-UAV bearings. */
static void synthetic(size_t m, size_t n)
{
    uint64_t state = 0x2545F4914F6CDD1DULL;
    size_t i, k;
    g_n = n;
    g_m = m;
    alloc_inputs();
    for (i = 0; i < n * m; ++i) {
        double d[3];
        for (k = 0; k < 3u; ++k) {
            state = state * 6364136223846793005ULL + 1442695040888963407ULL;
            d[k] = 50.0 * ((double)(state >> 11) / 9007199254740992.0 - 0.5);
            g_pos64[i][k] = d[k];
        }
        g_az64[i] = atan2(d[1], d[0]);
        g_el64[i] = atan2(d[2], sqrt(d[0] * d[0] + d[1] * d[1]));
    }
}

static void make_f32(void)
{
    size_t i, k, nm = g_n * g_m;
    g_pos32 = xmalloc(nm * sizeof(vec3_f32));
    g_az32 = xmalloc(nm * sizeof(float));
    g_el32 = xmalloc(nm * sizeof(float));
    for (i = 0; i < nm; ++i) {
        for (k = 0; k < 3u; ++k) {
            g_pos32[i][k] = (float)g_pos64[i][k];
        }
        g_az32[i] = (float)g_az64[i];
        g_el32[i] = (float)g_el64[i];
    }
    g_out64 = xmalloc(g_n * 3u * sizeof(double));
    g_out32 = xmalloc(g_n * 3u * sizeof(float));
    g_status = xmalloc(g_n * sizeof(int));
}

enum method { MSD, CIS, WLS };

/* Solve cases start .. start + n - 1, one core call each, in one
 * precision: written once, instantiated for float (S f32, the g_*32
 * arrays) and double (S f64, the g_*64 arrays). */
#define DEFINE_SOLVE_RANGE(T, S, B)                                         \
    static void solve_range_##S(enum method meth, size_t start, size_t n)  \
    {                                                                       \
        size_t i, m = g_m;                                                  \
        for (i = start; i < start + n; ++i) {                               \
            const vec3_##S *pos = (const vec3_##S *)&g_pos##B[i * m];       \
            const T *az = &g_az##B[i * m], *el = &g_el##B[i * m];           \
            T *out = &g_out##B[3u * i];                                     \
            if (meth == MSD) {                                              \
                g_status[i] = (int)aoa_msd_ls_##S(pos, az, el, m, out);     \
            } else if (meth == CIS) {                                       \
                aoa_cis_result_##S res;                                     \
                g_status[i] = (int)aoa_cis_##S(pos, az, el, m, g_iterations, \
                                               NULL, &g_work##B, &res);     \
                memcpy(out, res.position, sizeof res.position);             \
            } else {                                                        \
                aoa_msd_wls_result_##S res;                                 \
                g_status[i] = (int)aoa_msd_wls_##S(pos, az, el, m, g_passes, \
                                                   NULL, &g_work##B, &res); \
                memcpy(out, res.position, sizeof res.position);             \
            }                                                               \
        }                                                                   \
    }

DEFINE_SOLVE_RANGE(float, f32, 32)
DEFINE_SOLVE_RANGE(double, f64, 64)

static void solve_range(enum method meth, int f32, size_t start, size_t n)
{
    (f32 ? solve_range_f32 : solve_range_f64)(meth, start, n);
}

/* One pass: `inner` batches of n cases.  Each batch takes the next n cases
 * of the input (wrapping around), so that no case is solved twice in a row
 * and neither the caches nor the branch predictor see a repeat -- unless
 * --hot, which solves the first n cases over and over. */
static void run_pass(enum method meth, int f32, size_t n, size_t inner)
{
    size_t r;
    for (r = 0; r < inner; ++r) {
        if (g_hot || g_cursor + n > g_n) {
            g_cursor = 0;
        }
        solve_range(meth, f32, g_cursor, n);
        g_cursor += n;
    }
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

static const char *method_name(enum method meth)
{
    return meth == MSD ? "msd_ls" : meth == CIS ? "cis" : "msd_wls";
}

#define MAX_REPS_CAP 1000

static void measure(enum method meth, int f32, size_t n, double min_time,
                    int min_reps, int max_reps)
{
    static double t[MAX_REPS_CAP];
    size_t inner = 1u, i;
    int reps = 0, nfail = 0;
    double t0, c0, once, total = 0.0, cbest = 1e300;
    uint64_t sum = 0u;

    /* calibration pass (also warms caches and branch predictors) */
    t0 = now_s();
    run_pass(meth, f32, n, 1u);
    once = now_s() - t0;
    if (once < 2e-3) {
        inner = (size_t)(2e-3 / (once > 1e-9 ? once : 1e-9)) + 1u;
    }
    while (reps < max_reps && (reps < min_reps || total < min_time)) {
        c0 = cpu_s();
        t0 = now_s();
        run_pass(meth, f32, n, inner);
        t[reps] = now_s() - t0;
        c0 = cpu_s() - c0;
        if (c0 < cbest) {
            cbest = c0;
        }
        total += t[reps];
        ++reps;
    }
    qsort(t, (size_t)reps, sizeof t[0], cmp_double);

    /* outputs of the first n cases, for the checksum (untimed) */
    solve_range(meth, f32, 0u, n);

    for (i = 0; i < n; ++i) {
        size_t k;
        for (k = 0; k < 3u; ++k) {
            if (f32) {
                uint32_t b;
                memcpy(&b, &g_out32[3u * i + k], sizeof b);
                sum += (uint64_t)b;
            } else {
                uint64_t b;
                memcpy(&b, &g_out64[3u * i + k], sizeof b);
                sum += b;
            }
        }
        nfail += g_status[i] != 0;
    }
    printf("result %s %s %zu %zu %d %.3f %.3f %016llx %d %.3f\n",
           method_name(meth), f32 ? "f32" : "f64", g_m, n, reps,
           1e9 * t[0] / (double)(n * inner),
           1e9 * t[reps / 2] / (double)(n * inner),
           (unsigned long long)sum, nfail,
           1e9 * cbest / (double)(n * inner));
    fflush(stdout);
}

static int in_list(const char *list, const char *word)
{
    size_t len = strlen(word);
    const char *p = list;
    while ((p = strstr(p, word)) != NULL) {
        if ((p == list || p[-1] == ',') && (p[len] == '\0' || p[len] == ',')) {
            return 1;
        }
        p += len;
    }
    return 0;
}

static long parse_long(const char *s)
{
    char *end;
    long v = strtol(s, &end, 10);
    if (end == s || *end != '\0' || v < 0) {
        die("bad integer argument");
    }
    return v;
}

int main(int argc, char **argv)
{
    const char *batches = NULL, *methods = "msd,cis,wls", *dtypes = "f32,f64";
    const char *file = NULL;
    double min_time = 0.2;
    int min_reps = 3, max_reps = 25, i, syn = 0;
    size_t syn_m = 0, syn_n = 0;
    char buf[512], *tok;
    static const enum method all[3] = {MSD, CIS, WLS};
    static const char *const mnames[3] = {"msd", "cis", "wls"};

    for (i = 1; i < argc; ++i) {
        const char *a = argv[i];
        int more = i + 1 < argc;
        if (!strcmp(a, "--batch") && more) {
            batches = argv[++i];
        } else if (!strcmp(a, "--methods") && more) {
            methods = argv[++i];
        } else if (!strcmp(a, "--dtypes") && more) {
            dtypes = argv[++i];
        } else if (!strcmp(a, "--iterations") && more) {
            g_iterations = (unsigned)parse_long(argv[++i]);
        } else if (!strcmp(a, "--passes") && more) {
            g_passes = (unsigned)parse_long(argv[++i]);
        } else if (!strcmp(a, "--min-time") && more) {
            min_time = atof(argv[++i]);
        } else if (!strcmp(a, "--min-reps") && more) {
            min_reps = (int)parse_long(argv[++i]);
        } else if (!strcmp(a, "--max-reps") && more) {
            max_reps = (int)parse_long(argv[++i]);
        } else if (!strcmp(a, "--hot")) {
            g_hot = 1;
        } else if (!strcmp(a, "--synthetic") && i + 2 < argc) {
            syn = 1;
            syn_m = (size_t)parse_long(argv[++i]);
            syn_n = (size_t)parse_long(argv[++i]);
        } else if (a[0] == '-') {
            fprintf(stderr,
                    "usage: bench_core [--batch LIST] [--methods msd,cis,wls]"
                    " [--dtypes f32,f64] [--iterations K] [--passes P]"
                    " [--min-time S] [--min-reps R] [--max-reps R] [--hot]"
                    " (FILE | --synthetic M N)\n");
            return 2;
        } else {
            file = a;
        }
    }
    if (max_reps > MAX_REPS_CAP) {
        max_reps = MAX_REPS_CAP;
    }
    if (min_reps < 1) {
        min_reps = 1;
    }
    if (max_reps < min_reps) {
        max_reps = min_reps;
    }
    if (syn) {
        if (syn_m < 1u || syn_n < 1u) {
            die("--synthetic needs M >= 1 and N >= 1");
        }
        synthetic(syn_m, syn_n);
    } else if (file != NULL) {
        load_file(file);
    } else {
        die("no input: give FILE or --synthetic M N");
    }
    make_f32();

    printf("# bench_core: aoa3d %s, AOA_MAX_UAVS %d, M %zu, N %zu, K %u, "
           "P %u%s\n", AOA3D_VERSION_STRING, AOA_MAX_UAVS, g_m, g_n,
           g_iterations, g_passes, g_hot ? ", hot" : "");
    if (batches == NULL) {
        snprintf(buf, sizeof buf, "1,100,%zu", g_n);
    } else {
        snprintf(buf, sizeof buf, "%s", batches);
    }
    for (tok = strtok(buf, ","); tok != NULL; tok = strtok(NULL, ",")) {
        size_t n = (size_t)parse_long(tok);
        int k, d;
        if (n < 1u || n > g_n) {
            die("batch size outside 1 .. N");
        }
        for (k = 0; k < 3; ++k) {
            if (!in_list(methods, mnames[k])) {
                continue;
            }
            for (d = 0; d < 2; ++d) {
                if (!in_list(dtypes, d ? "f64" : "f32")) {
                    continue;
                }
                measure(all[k], d == 0, n, min_time, min_reps, max_reps);
            }
        }
    }
    return 0;
}
