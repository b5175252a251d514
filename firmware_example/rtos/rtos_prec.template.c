/*
 * One precision of the RTOS example (rtos_main.c includes this twice, as
 * the core instantiates its own templates): the state the feeder task
 * fills, the inputs and results of the solver tasks' calls, and the check
 * of a result against its golden case, bit for bit.  Needs T, SFX(name)
 * (name##_f32 / _f64), UBITS (uint32_t / uint64_t) and PREC (0 / 1).
 */
#ifndef SFX
#error "rtos_prec.template.c: define T, SFX, UBITS and PREC before including"
#endif

/* The state: static, as every big object of a task should be (10,300 B
 * float / 20,592 B double at the default AOA_MAX_UAVS = 256). */
static SFX(aoa_state) SFX(state);

/* The solver calls' inputs (written by the radio task before it sends a
 * case) and results (static: the tasks' stacks hold only the calls). */
static unsigned SFX(passes), SFX(max_excl);
static T SFX(sigma)[2], SFX(pfa);
static const T *SFX(sigma_arg);
static T SFX(uav_sig)[AOA_MAX_UAVS][2], SFX(uav_pos_sig)[AOA_MAX_UAVS];
static const T *SFX(pos_sig_arg);
static T SFX(msd_out)[3];
static SFX(aoa_msd_wls_result) SFX(wls_out);
static SFX(aoa_fde_result) SFX(fde_out);

static T SFX(from_bits)(UBITS b)
{
    T x;
    memcpy(&x, &b, sizeof x);
    return x;
}

static UBITS SFX(to_bits)(T x)
{
    UBITS b;
    memcpy(&b, &x, sizeof b);
    return b;
}

/* Feeder task: one message into the state. */
static aoa_status SFX(feed)(const bearing_msg *msg)
{
    if (msg->kind == MSG_RESET) {
        return SFX(aoa_reset)(&SFX(state));
    }
    return SFX(aoa_add)(&SFX(state), msg->SFX(u).pos, msg->SFX(u).az,
                        msg->SFX(u).el);
}

/* Solver tasks: the one call each task measures (noinline: the
 * integrator's task, solve_any_f32, calls them too, and rtos_stacks.py
 * reads each one's frame from rtos_main.su). */
static NOINLINE void SFX(solve_msd_ls)(job *j)
{
    j->status = SFX(aoa_solve_msd_ls)(&SFX(state), SFX(msd_out));
}

static NOINLINE void SFX(solve_msd_wls)(job *j)
{
    j->status = SFX(aoa_solve_msd_wls)(&SFX(state), SFX(passes),
                                       SFX(sigma_arg), &SFX(wls_out));
}

static NOINLINE void SFX(solve_fde)(job *j)
{
    j->status = SFX(aoa_solve_fde)(&SFX(state), SFX(passes),
                                   (const T(*)[2])SFX(uav_sig),
                                   SFX(pos_sig_arg), SFX(max_excl), SFX(pfa),
                                   &SFX(fde_out));
}

/* Radio task: a case's solver inputs, as the golden runner derives them
 * (tests/golden/golden_run.template.c; per-UAV sigmas W = {1, 2, 0.5, 4}). */
static void SFX(load_inputs)(const golden_case *c)
{
    static const T w[4] = {(T)1.0, (T)2.0, (T)0.5, (T)4.0};
    const UBITS *x = &SFX(golden_val)[c->extra];
    size_t i;
    SFX(passes) = (unsigned)c->count;
    SFX(sigma_arg) = NULL;
    SFX(pos_sig_arg) = NULL;
    if (!c->has_extra) {
        return;
    }
    SFX(sigma)[0] = SFX(from_bits)(x[0]);
    SFX(sigma)[1] = SFX(from_bits)(x[1]);
    SFX(sigma_arg) = SFX(sigma);
    if (c->estimator == GOLDEN_EST_fde) {
        const T s = SFX(from_bits)(x[2]);
        for (i = 0; i < c->m; ++i) {
            SFX(uav_sig)[i][0] = SFX(sigma)[0] * w[i % 4u];
            SFX(uav_sig)[i][1] = SFX(sigma)[1] * w[(i + 1u) % 4u];
            SFX(uav_pos_sig)[i] = s * w[(i + 2u) % 4u];
        }
        SFX(pos_sig_arg) = s == (T)0.0 ? NULL : SFX(uav_pos_sig);
        SFX(pfa) = SFX(from_bits)(x[3]);
        SFX(max_excl) = (unsigned)SFX(from_bits)(x[4]);
    }
}

/* Radio task: the case's bearings, one queue message each, after a reset. */
static void SFX(send_case)(const golden_case *c, uint16_t job_index)
{
    const UBITS(*u)[6] = &SFX(golden_uav)[c->uav];
    bearing_msg msg;
    unsigned i, k;
    memset(&msg, 0, sizeof msg);
    msg.prec = PREC;
    msg.job = job_index;
    msg.kind = MSG_RESET;
    (void)xQueueSend(bearing_queue, &msg, portMAX_DELAY);
    msg.kind = MSG_BEARING;
    for (i = 0; i < c->m; ++i) {
        for (k = 0; k < 3; ++k) {
            msg.SFX(u).pos[k] = SFX(from_bits)(u[i][k]);
        }
        msg.SFX(u).az = SFX(from_bits)(u[i][3]);
        msg.SFX(u).el = SFX(from_bits)(u[i][4]);
        (void)xQueueSend(bearing_queue, &msg, portMAX_DELAY);
    }
    msg.kind = MSG_END;
    (void)xQueueSend(bearing_queue, &msg, portMAX_DELAY);
}

/* Radio task: the last solve's status and outputs, in the golden files'
 * order, against the case; 1 if every bit matched. */
static int SFX(check)(const job *j, const golden_case *c)
{
    const UBITS *want = &SFX(golden_val)[c->out];
    T out[GOLDEN_MAX_OUT];
    unsigned k, n = golden_estimators[c->estimator].n_out;
    if (c->estimator == GOLDEN_EST_msd_ls) {
        memcpy(out, SFX(msd_out), sizeof SFX(msd_out));
    } else if (c->estimator == GOLDEN_EST_msd_wls) {
        const SFX(aoa_msd_wls_result) *r = &SFX(wls_out);
        memcpy(out, r->position, sizeof r->position);
        memcpy(out + 3, r->covariance, sizeof r->covariance);
        out[9] = r->sigma2;
    } else {
        const SFX(aoa_fde_result) *r = &SFX(fde_out);
        size_t i;
        unsigned e = 0;
        memcpy(out, r->position, sizeof r->position);
        memcpy(out + 3, r->covariance, sizeof r->covariance);
        out[9] = r->statistic;
        out[10] = r->threshold;
        out[11] = (T)r->n_excluded;
        for (i = 0; i < AOA_FDE_MAX_EXCLUSIONS; ++i) {
            out[12 + i] = (T)-1.0;
        }
        for (i = 0; i < c->m && e < AOA_FDE_MAX_EXCLUSIONS; ++i) {
            if (r->excluded[i] != 0u) {
                out[12 + e++] = (T)i;
            }
        }
    }
    if ((int32_t)j->status != c->status) {
        return report_mismatch(j, c, "status", -1);
    }
    for (k = 0; k < n; ++k) {
        if (SFX(to_bits)(out[k]) != want[k]) {
            return report_mismatch(j, c, "output", (int)k);
        }
    }
    return 1;
}

#undef T
#undef SFX
#undef UBITS
#undef PREC
