/*
 * aoa3d under FreeRTOS on a Cortex-M4F (QEMU mps2-an386): the task stack
 * each call needs once the RTOS saves the FPU context on it, measured with
 * the kernel's stack high-water marks.
 *
 * Tasks (static allocation only; priorities high to low):
 *   preempt  (4)  woken by every SysTick tick (vTaskDelay(1)); does some
 *                 float arithmetic and, if a solver task was inside its
 *                 call, records that preemption: the solver's saved
 *                 EXC_RETURN says whether the FPU frame was stacked, and
 *                 its saved stack pointer how deep the stack was then.
 *   solver   (3)  one task per call (aoa_solve_msd_ls, _msd_wls, _fde in
 *                 float, and in double for the record): waits for "state
 *                 ready", makes its one call, says "done".  Its stack
 *                 high-water mark measures that call, preempted.  And
 *                 the integrator's task (any_f32): one task that makes
 *                 all three float calls, each case's own.
 *   feeder   (2)  takes bearings from a queue and folds them into the state
 *                 (aoa_reset / aoa_add); at the end of a round it wakes the
 *                 round's solver.
 *   radio    (1)  the link: sends each golden case's bearings to the queue,
 *                 checks every solve's status and outputs against the
 *                 golden file bit for bit, repeats a solve until a tick has
 *                 preempted it (at most REPEAT_CAP times), and at the end
 *                 prints one line per task and exits (semihosting).
 *
 * Output: "rtos: task NAME ..." per task, then "rtos: N tasks ok, M failed"
 * (exit status 0 when every task passed; 1 a mismatch or a verdict failed;
 * 3 a stack overflow; 4 a kernel assertion).
 */
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include "FreeRTOS.h"
#include "queue.h"
#include "task.h"

#include "aoa3d.h"
#include "golden_data.h"
#include "platform.h"

/* A solve is repeated (on the same state) until ticks have preempted it
 * mid-call PREEMPTIONS_PER_CASE times, at most REPEAT_CAP times a case
 * (-DPREEMPTIONS_PER_CASE=64: more samples of each call's depth; the run
 * takes about 5 times longer). */
#ifndef PREEMPTIONS_PER_CASE
#define PREEMPTIONS_PER_CASE 8u
#endif
#define REPEAT_CAP 4000u
/* Per task: at least this many preemptions inside the call, each with the
 * FPU frame stacked, or the run fails (a measurement without them would
 * not include the context the RTOS saves). */
#define MIN_FPU_PREEMPTIONS 100u

enum { MSG_RESET, MSG_BEARING, MSG_END };

#define NOINLINE __attribute__((noinline))
/* job.estimator of the task that solves every MSD-LS, MSD-WLS and FDE
 * case (the golden estimators are 0 .. GOLDEN_N_ESTIMATORS - 1) */
#define EST_ANY 0xffu

typedef struct {
    uint8_t kind, prec;
    uint16_t job;
    union {
        struct {
            float pos[3];
            float az, el;
        } u_f32;
        struct {
            double pos[3];
            double az, el;
        } u_f64;
    } u;
} bearing_msg;
/* msg.SFX(u) in rtos_prec.template.c names the precision's member */
#define u_f32 u.u_f32
#define u_f64 u.u_f64

typedef struct job job;
struct job {
    const char *name, *call;
    uint8_t prec, estimator; /* 0 float, 1 double; GOLDEN_EST_* */
    uint32_t stack_words;
    StackType_t *stack;
    void (*solve)(job *);
    StaticTask_t tcb;
    TaskHandle_t task;
    const golden_case *current; /* the case being solved */
    aoa_status status; /* of the last solve */
    /* counted by the radio task */
    uint32_t cases, solves, mismatches;
    /* counted by the preempting task */
    volatile uint32_t preempted, fpu_frames, deepest_sample;
};

static QueueHandle_t bearing_queue;
static TaskHandle_t radio_task;
static volatile aoa_status add_status; /* the feeder's first failed add */
static job *volatile solving; /* the job inside its call, or NULL */

/* Prints the first few mismatches of a task (a solve is repeated, and
 * so would be its mismatch); returns 0. */
static int report_mismatch(const job *j, const golden_case *c,
                           const char *what, int k)
{
    if (j->mismatches >= 10u) {
        return 0;
    }
    plat_puts("rtos: MISMATCH ");
    plat_puts(j->name);
    plat_puts(" case ");
    plat_puts(c->id);
    plat_puts(": ");
    plat_puts(what);
    if (k >= 0) {
        plat_puts(" ");
        print_uint((uint32_t)k);
    }
    plat_puts("\n");
    return 0;
}

#define T float
#define SFX(name) name##_f32
#define UBITS uint32_t
#define PREC 0
#include "rtos_prec.template.c"
#define T double
#define SFX(name) name##_f64
#define UBITS uint64_t
#define PREC 1
#include "rtos_prec.template.c"

/* Stack sizes given (words of 4 bytes).  Chosen with room: the run
 * measures what each task used of them. */
#define SOLVER_WORDS 512u     /* 2 KiB */
#define SOLVER64_WORDS 768u   /* 3 KiB: soft-float double */
#define FEEDER_WORDS 384u
#define RADIO_WORDS 512u
#define PREEMPT_WORDS 256u

/* 8-byte aligned, an even number of words: the kernel starts each task's
 * initial frame at the last 8-byte aligned word below the top, minus one,
 * so the top 8 bytes are never written (rtos_stacks.py counts them).
 * Without the alignment that is 4 or 8 bytes, depending on where the
 * linker put the array. */
#define STACK_ALIGN __attribute__((aligned(8)))
static StackType_t STACK_ALIGN stack_msd_ls_f32[SOLVER_WORDS], stack_msd_wls_f32[SOLVER_WORDS],
    stack_fde_f32[SOLVER_WORDS], stack_msd_ls_f64[SOLVER64_WORDS],
    stack_msd_wls_f64[SOLVER64_WORDS], stack_fde_f64[SOLVER64_WORDS],
    stack_any_f32[SOLVER_WORDS];

/* The integrator's solver task: the case's own float call. */
static NOINLINE void solve_any_f32(job *j)
{
    switch (j->current->estimator) {
    case GOLDEN_EST_msd_ls:
        solve_msd_ls_f32(j);
        break;
    case GOLDEN_EST_msd_wls:
        solve_msd_wls_f32(j);
        break;
    default:
        solve_fde_f32(j);
        break;
    }
}

static int job_takes(const job *j, const golden_case *c)
{
    if (j->estimator == EST_ANY) {
        return c->estimator == GOLDEN_EST_msd_ls || c->estimator == GOLDEN_EST_msd_wls ||
               c->estimator == GOLDEN_EST_fde;
    }
    return c->estimator == j->estimator;
}

#define JOB(est, p, precision, words)                                   \
    {.name = #est "_" #p, .call = "aoa_solve_" #est "_" #p,                \
     .prec = (precision), .estimator = GOLDEN_EST_##est,                   \
     .stack_words = (words), .stack = stack_##est##_##p,                   \
     .solve = solve_##est##_##p}
static job jobs[] = {
    JOB(msd_ls, f32, 0, SOLVER_WORDS),    JOB(msd_wls, f32, 0, SOLVER_WORDS),
    JOB(fde, f32, 0, SOLVER_WORDS),       JOB(msd_ls, f64, 1, SOLVER64_WORDS),
    JOB(msd_wls, f64, 1, SOLVER64_WORDS), JOB(fde, f64, 1, SOLVER64_WORDS),
    {.name = "any_f32", .call = "aoa_solve_msd_ls_f32, _msd_wls_f32, _fde_f32",
     .prec = 0, .estimator = EST_ANY, .stack_words = SOLVER_WORDS,
     .stack = stack_any_f32, .solve = solve_any_f32},
};
#undef JOB
#define N_JOBS (sizeof jobs / sizeof jobs[0])

static StackType_t STACK_ALIGN stack_feeder[FEEDER_WORDS], stack_radio[RADIO_WORDS],
    stack_preempt[PREEMPT_WORDS];
static StaticTask_t tcb_feeder, tcb_radio, tcb_preempt;
static TaskHandle_t task_feeder, task_preempt;
static uint32_t feeder_adds;

#define QUEUE_LEN 8u
static StaticQueue_t queue_obj;
static uint8_t queue_store[QUEUE_LEN * sizeof(bearing_msg)];

/* ---- kernel hooks ---- */

void rtos_assert_failed(const char *file, int line)
{
    taskDISABLE_INTERRUPTS();
    plat_puts("rtos: FreeRTOS assertion failed: ");
    plat_puts(file);
    plat_puts(":");
    print_uint((uint32_t)line);
    plat_puts("\n");
    plat_exit(4);
}

void vApplicationStackOverflowHook(TaskHandle_t task, char *name)
{
    (void)task;
    taskDISABLE_INTERRUPTS();
    plat_puts("rtos: STACK OVERFLOW in task ");
    plat_puts(name);
    plat_puts("\n");
    plat_exit(3);
}

/* ---- tasks ---- */

static void solver_main(void *arg)
{
    job *j = arg;
    for (;;) {
        (void)ulTaskNotifyTake(pdTRUE, portMAX_DELAY);
        solving = j;
        j->solve(j);
        solving = NULL;
        xTaskNotifyGive(radio_task);
    }
}

static void feeder_main(void *arg)
{
    bearing_msg msg;
    (void)arg;
    for (;;) {
        (void)xQueueReceive(bearing_queue, &msg, portMAX_DELAY);
        if (msg.kind == MSG_END) {
            if (add_status == AOA_OK) {
                xTaskNotifyGive(jobs[msg.job].task);
            } else {
                xTaskNotifyGive(radio_task); /* nothing to solve */
            }
            continue;
        }
        {
            const aoa_status st = msg.prec ? feed_f64(&msg) : feed_f32(&msg);
            if (msg.kind == MSG_RESET) {
                add_status = st;
            } else if (add_status == AOA_OK) {
                add_status = st;
            }
            feeder_adds += msg.kind == MSG_BEARING;
        }
    }
}

static volatile float preempt_sink;

static void preempt_main(void *arg)
{
    float acc = 1.0f;
    (void)arg;
    for (;;) {
        vTaskDelay(1);
        /* the FPU in this task too: its registers are live across the
         * switch, so the solver's must have been saved */
        acc = acc * 0.999f + 0.25f;
        preempt_sink = acc;
        {
            job *j = solving;
            if (j != NULL) {
                /* The solver was inside its call when the tick preempted
                 * it.  The TCB's first member is the task's saved stack
                 * pointer (tasks.c: "must be the first member"); the port
                 * saved r4-r11 and EXC_RETURN there, above them s16-s31
                 * and the hardware frame.  EXC_RETURN bit 4 clear: the
                 * extended (FPU) frame. */
                const StackType_t *sp = *(StackType_t *const volatile *)j->task;
                const uint32_t exc_return = sp[8];
                const uint32_t depth =
                    (uint32_t)((uintptr_t)(j->stack + j->stack_words) - (uintptr_t)sp);
                j->preempted++;
                if ((exc_return & 0x10u) == 0u) {
                    j->fpu_frames++;
                }
                if (depth > j->deepest_sample) {
                    j->deepest_sample = depth;
                }
            }
        }
    }
}

static void wait_done(void)
{
    (void)ulTaskNotifyTake(pdTRUE, portMAX_DELAY);
}

static void print_bytes(const char *label, uint32_t v)
{
    plat_puts(label);
    print_uint(v);
    plat_puts(" B");
}

/* One task's line; 1 if its verdict is ok. */
static int report_task(const char *name, const char *call, uint32_t words,
                       TaskHandle_t t, const job *j)
{
    const uint32_t given = words * (uint32_t)sizeof(StackType_t);
    const uint32_t free_b =
        (uint32_t)uxTaskGetStackHighWaterMark(t) * (uint32_t)sizeof(StackType_t);
    int ok = free_b > 0u;
    plat_puts("rtos: task ");
    plat_puts(name);
    plat_puts(" (");
    plat_puts(call);
    plat_puts(")");
    print_bytes(": stack given ", given);
    print_bytes(", high-water mark ", free_b);
    print_bytes(" free, used ", given - free_b);
    if (j != NULL) {
        ok = ok && j->mismatches == 0u && j->cases > 0u &&
             j->fpu_frames >= MIN_FPU_PREEMPTIONS;
        print_bytes("; deepest preempted sample ", j->deepest_sample);
        plat_puts("; ");
        print_uint(j->cases);
        plat_puts(" cases, ");
        print_uint(j->solves);
        plat_puts(" solves, ");
        print_uint(j->mismatches);
        plat_puts(" mismatches, preempted inside the call ");
        print_uint(j->preempted);
        plat_puts(" times (");
        print_uint(j->fpu_frames);
        plat_puts(" with the FPU frame)");
    }
    plat_puts(ok ? ": ok\n" : ": FAIL\n");
    return ok;
}

static void radio_main(void *arg)
{
    unsigned ji, ci, n_ok = 0u, n_fail = 0u;
    (void)arg;
    for (ji = 0; ji < N_JOBS; ++ji) {
        job *j = &jobs[ji];
        const golden_case *cases = j->prec ? golden_cases_f64 : golden_cases_f32;
        const unsigned n = j->prec ? GOLDEN_N_F64 : GOLDEN_N_F32;
        for (ci = 0; ci < n; ++ci) {
            const golden_case *c = &cases[ci];
            uint32_t before, reps = 0u;
            if (!job_takes(j, c) || c->m == 0u) {
                continue;
            }
            j->cases++;
            j->current = c;
            if (j->prec) {
                load_inputs_f64(c);
                send_case_f64(c, (uint16_t)ji);
            } else {
                load_inputs_f32(c);
                send_case_f32(c, (uint16_t)ji);
            }
            wait_done();
            if (add_status != AOA_OK) { /* the case's status is the add's */
                if ((int32_t)add_status != c->status) {
                    j->mismatches++;
                    (void)report_mismatch(j, c, "add status", -1);
                }
                continue;
            }
            before = j->preempted;
            for (;;) {
                const int ok = j->prec ? check_f64(j, c) : check_f32(j, c);
                j->solves++;
                j->mismatches += !ok;
                if (j->preempted - before >= PREEMPTIONS_PER_CASE ||
                    ++reps >= REPEAT_CAP) {
                    break;
                }
                xTaskNotifyGive(j->task); /* the same state, again */
                wait_done();
            }
        }
    }
    plat_puts("rtos: FreeRTOS " tskKERNEL_VERSION_NUMBER ", aoa3d " AOA3D_VERSION_STRING
              ", AOA_MAX_UAVS ");
    print_uint(AOA_MAX_UAVS);
    plat_puts(", FreeRTOS CM4F port, tick ");
    print_uint(configTICK_RATE_HZ);
    plat_puts(" Hz\n");
    {
        /* FPCCR bits 31 (ASPEN: the FPU state is stacked automatically)
         * and 30 (LSPEN: lazily), which the port sets at start */
        const uint32_t fpccr = *(volatile const uint32_t *)0xE000EF34u;
        const int lazy = (fpccr >> 30) == 3u;
        plat_puts("rtos: FPCCR ");
        print_hex32(fpccr);
        plat_puts(lazy ? ": FPU context stacked, lazily (ASPEN, LSPEN set)\n"
                       : ": ASPEN/LSPEN NOT both set\n");
        n_fail += !lazy;
    }
    /* what a task adds when it keeps a result on its stack (this one keeps
     * them static) */
    plat_puts("rtos: sizeof aoa_msd_wls_result_f32 ");
    print_uint((uint32_t)sizeof(aoa_msd_wls_result_f32));
    plat_puts(", aoa_fde_result_f32 ");
    print_uint((uint32_t)sizeof(aoa_fde_result_f32));
    plat_puts(", aoa_msd_wls_result_f64 ");
    print_uint((uint32_t)sizeof(aoa_msd_wls_result_f64));
    plat_puts(", aoa_fde_result_f64 ");
    print_uint((uint32_t)sizeof(aoa_fde_result_f64));
    plat_puts(" B\n");
    for (ji = 0; ji < N_JOBS; ++ji) {
        const job *j = &jobs[ji];
        if (report_task(j->name, j->call, j->stack_words, j->task, j)) {
            n_ok++;
        } else {
            n_fail++;
        }
    }
    if (report_task("feeder", "aoa_reset + aoa_add, f32 and f64", FEEDER_WORDS,
                    task_feeder, NULL)) {
        n_ok++;
    } else {
        n_fail++;
    }
    plat_puts("rtos: feeder added ");
    print_uint(feeder_adds);
    plat_puts(" bearings\n");
    plat_puts("rtos: ");
    print_uint(n_ok);
    plat_puts(" tasks ok, ");
    print_uint(n_fail);
    plat_puts(" failed\n");
    plat_exit(n_fail == 0u ? 0 : 1);
}

int main(void)
{
    unsigned ji;
    plat_puts("rtos: aoa3d FreeRTOS example (Cortex-M4F)\n");
    bearing_queue = xQueueCreateStatic(QUEUE_LEN, sizeof(bearing_msg),
                                       queue_store, &queue_obj);
    for (ji = 0; ji < N_JOBS; ++ji) {
        job *j = &jobs[ji];
        j->task = xTaskCreateStatic(solver_main, j->name, j->stack_words, j, 3,
                                    j->stack, &j->tcb);
    }
    task_feeder = xTaskCreateStatic(feeder_main, "feeder", FEEDER_WORDS, NULL, 2,
                                    stack_feeder, &tcb_feeder);
    radio_task = xTaskCreateStatic(radio_main, "radio", RADIO_WORDS, NULL, 1,
                                   stack_radio, &tcb_radio);
    task_preempt = xTaskCreateStatic(preempt_main, "preempt", PREEMPT_WORDS, NULL,
                                     4, stack_preempt, &tcb_preempt);
    (void)task_preempt;
    vTaskStartScheduler(); /* does not return */
    plat_puts("rtos: the scheduler returned\n");
    return 5;
}
