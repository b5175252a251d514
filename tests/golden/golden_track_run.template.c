/* One precision of golden_track_run.c: T, SFX, UBITS, PREC, TRACK, CFG. */

static T SFX(gt_value)(UBITS b)
{
    T x;
    memcpy(&x, &b, sizeof x);
    return x;
}

static UBITS SFX(gt_bits)(T x)
{
    UBITS b;
    memcpy(&b, &x, sizeof b);
    return b;
}

/* The row after bearing `row`: nis, time, state, covariance (skip_nis: the
 * bootstrap's row, whose NIS is none) against the expected bits. */
static int SFX(gt_row)(const golden_track_case *c, unsigned row,
                       const TRACK *tr, T nis, int skip_nis,
                       const UBITS *want)
{
    UBITS got[29];
    const int digits = sizeof(UBITS) == 4 ? 8 : 16;
    static const char *const what[4] = {"nis", "time", "state", "covariance"};
    unsigned j;
    got[0] = SFX(gt_bits)(nis);
    got[1] = SFX(gt_bits)(tr->t);
    for (j = 0; j < 6; ++j) got[2 + j] = SFX(gt_bits)(tr->x[j]);
    for (j = 0; j < 21; ++j) got[8 + j] = SFX(gt_bits)(tr->cov[j]);
    for (j = skip_nis ? 1u : 0u; j < 29; ++j) {
        if (got[j] != want[j]) {
            const unsigned f = j < 2 ? j : (j < 8 ? 2u : 3u);
            golden_track_mismatch(c, PREC, row, what[f],
                                  j < 2 ? -1 : (int)(j - (j < 8 ? 2u : 8u)));
            golden_put_hex(got[j], digits);
            golden_puts(", want ");
            golden_put_hex(want[j], digits);
            golden_puts("\n");
            return 0;
        }
    }
    return 1;
}

static SFX(aoa_state) SFX(gt_state); /* static: the firmware's stack is small */

static aoa_status SFX(gt_update)(const golden_track_case *c, TRACK *tr,
                                 const UBITS *b, const T sig[2], T *nis)
{
    T pos[3], v[3];
    const T t = SFX(gt_value)(b[0]);
    unsigned j;
    for (j = 0; j < 3; ++j) {
        pos[j] = SFX(gt_value)(b[1 + j]);
        v[j] = SFX(gt_value)(b[4 + j]);
    }
    if (c->dirs) {
        return SFX(aoa_track_update_dir)(tr, t, pos, v, sig,
                                         SFX(gt_value)(b[7]), nis);
    }
    return SFX(aoa_track_update)(tr, t, pos, v[0], v[1], sig,
                                 SFX(gt_value)(b[7]), nis);
}

static int SFX(golden_track_case)(const golden_track_case *c)
{
    const UBITS *val = SFX(golden_track_val) + c->val;
    const UBITS *out = SFX(golden_track_out) + (size_t)c->out * 29u;
    const int32_t *want = SFX(golden_track_status) + c->out;
    const UBITS *bear = val + 6 + (c->has_init ? 10 : 0);
    TRACK tr;
    CFG cfg;
    T sig[2], nis;
    aoa_status st = AOA_OK;
    unsigned k, j, first = c->start;
    memset(&tr, 0, sizeof tr);
    cfg.q = SFX(gt_value)(val[0]);
    cfg.vel_sigma = SFX(gt_value)(val[1]);
    cfg.pfa = SFX(gt_value)(val[2]);
    cfg.max_dt = SFX(gt_value)(val[3]);
    sig[0] = SFX(gt_value)(val[4]);
    sig[1] = SFX(gt_value)(val[5]);
    if (c->has_init) {
        T pos[3], cov[6];
        for (j = 0; j < 3; ++j) pos[j] = SFX(gt_value)(val[6 + j]);
        for (j = 0; j < 6; ++j) cov[j] = SFX(gt_value)(val[9 + j]);
        st = SFX(aoa_track_init)(&tr, &cfg, SFX(gt_value)(val[15]), pos, cov);
        first = 0;
    } else {
        st = SFX(aoa_reset)(&SFX(gt_state));
        for (k = 0; k < c->start && st == AOA_OK; ++k) {
            const UBITS *b = bear + 8u * k;
            T pos[3], v[3];
            for (j = 0; j < 3; ++j) {
                pos[j] = SFX(gt_value)(b[1 + j]);
                v[j] = SFX(gt_value)(b[4 + j]);
            }
            st = c->dirs ? SFX(aoa_add_dir)(&SFX(gt_state), pos, v)
                         : SFX(aoa_add)(&SFX(gt_state), pos, v[0], v[1]);
        }
        if (st == AOA_OK) {
            st = SFX(aoa_track_start_wls)(
                &tr, &cfg, SFX(gt_value)(bear[8u * (c->start - 1u)]),
                &SFX(gt_state), c->passes, sig);
        }
    }
    if (st != AOA_OK) { /* every bearing carries the start's status */
        for (k = 0; k < c->k; ++k) {
            if (!golden_track_status_ok(c, PREC, k, (int)st, want[k])) {
                return 0;
            }
        }
        return 1;
    }
    for (k = 0; k < first; ++k) {
        if (!golden_track_status_ok(c, PREC, k, (int)st, want[k])) {
            return 0;
        }
    }
    if (first > 0 && !SFX(gt_row)(c, first - 1u, &tr, (T)0, 1,
                                  out + 29u * (first - 1u))) {
        return 0;
    }
    for (k = first; k < c->k; ++k) {
        st = SFX(gt_update)(c, &tr, bear + 8u * k, sig, &nis);
        if (!golden_track_status_ok(c, PREC, k, (int)st, want[k]) ||
            !SFX(gt_row)(c, k, &tr, nis, 0, out + 29u * k)) {
            return 0;
        }
    }
    return 1;
}

#undef T
#undef SFX
#undef UBITS
#undef PREC
#undef TRACK
#undef CFG
