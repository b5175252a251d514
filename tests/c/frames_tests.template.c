/*
 * Unit tests of aoa_body_to_enu / aoa_body_azel_to_enu, written once for
 * both precisions: test_frames.c includes this file twice with T,
 * SFX(name), LIT(x), TOL, HUGE_V defined.
 */

/* out within TOL of (x, y, z) after dividing by its length. */
static int SFX(near_unit)(const T out[3], double x, double y, double z)
{
    const double o0 = (double)out[0], o1 = (double)out[1], o2 = (double)out[2];
    const double n = sqrt(o0 * o0 + o1 * o1 + o2 * o2);
    return fabs(o0 / n - x) < TOL && fabs(o1 / n - y) < TOL &&
           fabs(o2 / n - z) < TOL;
}

static int SFX(all_nan)(const T out[3])
{
    return out[0] != out[0] && out[1] != out[1] && out[2] != out[2];
}

/* q of a rotation by angle a (rad) about the unit axis (ax, ay, az). */
static void SFX(axis_quat)(double a, double ax, double ay, double az, T q[4])
{
    q[0] = (T)cos(a / 2);
    q[1] = (T)(ax * sin(a / 2));
    q[2] = (T)(ay * sin(a / 2));
    q[3] = (T)(az * sin(a / 2));
}

static void SFX(test_known_rotations)(void)
{
    const double pi = 3.14159265358979323846;
    const T ident[4] = {LIT(1.0), LIT(0.0), LIT(0.0), LIT(0.0)};
    const T fwd[3] = {LIT(1.0), LIT(0.0), LIT(0.0)};
    const T right[3] = {LIT(0.0), LIT(1.0), LIT(0.0)};
    const T down[3] = {LIT(0.0), LIT(0.0), LIT(1.0)};
    T q[4], m[4], out[3];

    /* identity: forward = north (ENU y), right = east (x), down = -up,
     * exactly */
    CHECK(SFX(aoa_body_to_enu)(ident, NULL, fwd, out) == AOA_OK);
    CHECK(out[0] == 0 && out[1] == 1 && out[2] == 0);
    CHECK(SFX(aoa_body_to_enu)(ident, NULL, right, out) == AOA_OK);
    CHECK(out[0] == 1 && out[1] == 0 && out[2] == 0);
    CHECK(SFX(aoa_body_to_enu)(ident, NULL, down, out) == AOA_OK);
    CHECK(out[0] == 0 && out[1] == 0 && out[2] == -1);

    /* yaw 90 deg (heading east, about NED down): forward = east */
    SFX(axis_quat)(pi / 2, 0, 0, 1, q);
    CHECK(SFX(aoa_body_to_enu)(q, NULL, fwd, out) == AOA_OK);
    CHECK_MSG(SFX(near_unit)(out, 1, 0, 0), "%g %g %g", (double)out[0],
              (double)out[1], (double)out[2]);
    CHECK(SFX(aoa_body_to_enu)(q, NULL, right, out) == AOA_OK);
    CHECK(SFX(near_unit)(out, 0, -1, 0)); /* right of east is south */

    /* pitch 30 deg nose up (about body y): forward = north, 30 deg up */
    SFX(axis_quat)(pi / 6, 0, 1, 0, q);
    CHECK(SFX(aoa_body_to_enu)(q, NULL, fwd, out) == AOA_OK);
    CHECK(SFX(near_unit)(out, 0, cos(pi / 6), sin(pi / 6)));

    /* roll 90 deg right wing down (about body x): right = down */
    SFX(axis_quat)(pi / 2, 1, 0, 0, q);
    CHECK(SFX(aoa_body_to_enu)(q, NULL, right, out) == AOA_OK);
    CHECK(SFX(near_unit)(out, 0, 0, -1));

    /* antenna mounted looking right (mount: 90 deg about body z): its
     * boresight is east with the identity attitude, south at yaw 90 */
    SFX(axis_quat)(pi / 2, 0, 0, 1, m);
    CHECK(SFX(aoa_body_to_enu)(ident, m, fwd, out) == AOA_OK);
    CHECK(SFX(near_unit)(out, 1, 0, 0));
    SFX(axis_quat)(pi / 2, 0, 0, 1, q);
    CHECK(SFX(aoa_body_to_enu)(q, m, fwd, out) == AOA_OK);
    CHECK(SFX(near_unit)(out, 0, -1, 0));

    /* angles: az 90 deg (right) = east, el 90 deg = up, el -30 deg at az 0
     * = north and down */
    CHECK(SFX(aoa_body_azel_to_enu)(ident, NULL, (T)(pi / 2), LIT(0.0),
                                    out) == AOA_OK);
    CHECK(SFX(near_unit)(out, 1, 0, 0));
    CHECK(SFX(aoa_body_azel_to_enu)(ident, NULL, LIT(0.0), (T)(pi / 2),
                                    out) == AOA_OK);
    CHECK(SFX(near_unit)(out, 0, 0, 1));
    CHECK(SFX(aoa_body_azel_to_enu)(ident, NULL, LIT(0.0), (T)(-pi / 6),
                                    out) == AOA_OK);
    CHECK(SFX(near_unit)(out, 0, cos(pi / 6), -sin(pi / 6)));
    /* az 0, el 0 is forward exactly (sincos of +0) */
    CHECK(SFX(aoa_body_azel_to_enu)(ident, NULL, LIT(0.0), LIT(0.0), out) ==
          AOA_OK);
    CHECK(out[0] == 0 && out[1] == 1 && out[2] == 0);
}

/* A quaternion off unit length rotates as its normalised self: the
 * direction is the same, the length |q|^2 |v|. */
static void SFX(test_length)(void)
{
    const T q[4] = {LIT(1.0), LIT(0.0625), LIT(0.0), LIT(0.0)}; /* |q|^2 = 1 + 2^-8 */
    const T v[3] = {LIT(2.0), LIT(0.0), LIT(0.0)};
    T out[3];
    CHECK(SFX(aoa_body_to_enu)(q, NULL, v, out) == AOA_OK);
    CHECK(out[0] == 0 && out[2] == 0);
    CHECK_MSG(out[1] == (T)(2.0 * (1.0 + 1.0 / 256)), "%.9g", (double)out[1]);
}

static void SFX(test_bad_inputs)(void)
{
    const T ident[4] = {LIT(1.0), LIT(0.0), LIT(0.0), LIT(0.0)};
    const T zero4[4] = {LIT(0.0), LIT(0.0), LIT(0.0), LIT(0.0)};
    const T over[4] = {LIT(1.0), LIT(0.0625), LIT(0.0), LIT(0.001)};
    const T nanq[4] = {LIT(1.0), NAN, LIT(0.0), LIT(0.0)};
    const T infq[4] = {LIT(1.0), LIT(0.0), INFINITY, LIT(0.0)};
    const T fwd[3] = {LIT(1.0), LIT(0.0), LIT(0.0)};
    const T zero3[3] = {LIT(0.0), LIT(0.0), LIT(0.0)};
    const T huge3[3] = {HUGE_V, LIT(0.0), LIT(0.0)};
    const T nan3v[3] = {LIT(1.0), LIT(0.0), NAN};
    T out[3];
#define EXPECT(call, st)                                                    \
    do {                                                                    \
        out[0] = out[1] = out[2] = LIT(7.0);                                \
        CHECK_MSG((call) == (st), "%s", #call);                             \
        CHECK_MSG(SFX(all_nan)(out), "%s: out not NaN", #call);            \
    } while (0)
    /* NULL */
    CHECK(SFX(aoa_body_to_enu)(ident, NULL, fwd, NULL) == AOA_ERR_NULL);
    CHECK(SFX(aoa_body_azel_to_enu)(ident, NULL, LIT(0.0), LIT(0.0), NULL) ==
          AOA_ERR_NULL);
    EXPECT(SFX(aoa_body_to_enu)(NULL, NULL, fwd, out), AOA_ERR_NULL);
    EXPECT(SFX(aoa_body_to_enu)(ident, NULL, NULL, out), AOA_ERR_NULL);
    EXPECT(SFX(aoa_body_azel_to_enu)(NULL, NULL, LIT(0.0), LIT(0.0), out),
           AOA_ERR_NULL);
    /* NaN / inf anywhere */
    EXPECT(SFX(aoa_body_to_enu)(nanq, NULL, fwd, out), AOA_ERR_NONFINITE);
    EXPECT(SFX(aoa_body_to_enu)(infq, NULL, fwd, out), AOA_ERR_NONFINITE);
    EXPECT(SFX(aoa_body_to_enu)(ident, nanq, fwd, out), AOA_ERR_NONFINITE);
    EXPECT(SFX(aoa_body_to_enu)(ident, NULL, nan3v, out), AOA_ERR_NONFINITE);
    EXPECT(SFX(aoa_body_azel_to_enu)(ident, NULL, NAN, LIT(0.0), out),
           AOA_ERR_NONFINITE);
    EXPECT(SFX(aoa_body_azel_to_enu)(ident, NULL, LIT(0.0), -INFINITY, out),
           AOA_ERR_NONFINITE);
    /* NONFINITE before ATTITUDE before DIRECTION */
    EXPECT(SFX(aoa_body_to_enu)(zero4, NULL, nan3v, out), AOA_ERR_NONFINITE);
    EXPECT(SFX(aoa_body_to_enu)(zero4, NULL, zero3, out), AOA_ERR_ATTITUDE);
    /* angles beyond 2 pi; RANGE before ATTITUDE */
    EXPECT(SFX(aoa_body_azel_to_enu)(ident, NULL, LIT(7.0), LIT(0.0), out),
           AOA_ERR_RANGE);
    EXPECT(SFX(aoa_body_azel_to_enu)(zero4, NULL, LIT(0.0), LIT(-7.0), out),
           AOA_ERR_RANGE);
    /* quaternions not of unit length: zero, just beyond the tolerance,
     * a mount of zero */
    EXPECT(SFX(aoa_body_to_enu)(zero4, NULL, fwd, out), AOA_ERR_ATTITUDE);
    EXPECT(SFX(aoa_body_to_enu)(over, NULL, fwd, out), AOA_ERR_ATTITUDE);
    EXPECT(SFX(aoa_body_to_enu)(ident, zero4, fwd, out), AOA_ERR_ATTITUDE);
    EXPECT(SFX(aoa_body_azel_to_enu)(over, NULL, LIT(0.0), LIT(0.0), out),
           AOA_ERR_ATTITUDE);
    EXPECT(SFX(aoa_body_azel_to_enu)(ident, zero4, LIT(0.0), LIT(0.0), out),
           AOA_ERR_ATTITUDE);
    /* direction of zero or overflowing length */
    EXPECT(SFX(aoa_body_to_enu)(ident, NULL, zero3, out), AOA_ERR_DIRECTION);
    EXPECT(SFX(aoa_body_to_enu)(ident, ident, huge3, out), AOA_ERR_DIRECTION);
#undef EXPECT
}

/* The result goes straight into the core: a body bearing of a known
 * emitter from each of three UAVs, each with its own attitude, located by
 * aoa_msd_ls_dir. */
static void SFX(test_into_core)(void)
{
    const T pos[3][3] = {{LIT(100.0), LIT(0.0), LIT(50.0)},
                         {LIT(0.0), LIT(100.0), LIT(60.0)},
                         {LIT(-100.0), LIT(-20.0), LIT(40.0)}};
    const double yaw[3] = {0.3, -1.2, 2.5}, pitch[3] = {0.1, -0.05, 0.2};
    T dir[3][3], out[3];
    int i;
    for (i = 0; i < 3; ++i) {
        /* q = q_z(yaw) (x) q_y(pitch): yaw about NED down, then pitch */
        T q[4], v[3];
        double e[3], n[3], b[3], cy, sy, cp, sp;
        const double hz = yaw[i] / 2, hy = pitch[i] / 2;
        q[0] = (T)(cos(hz) * cos(hy));
        q[1] = (T)(-sin(hz) * sin(hy));
        q[2] = (T)(cos(hz) * sin(hy));
        q[3] = (T)(sin(hz) * cos(hy));
        /* the emitter at the origin, seen from the UAV: ENU, then NED,
         * then body by R^T = R_y(pitch)^T R_z(yaw)^T */
        e[0] = -(double)pos[i][0];
        e[1] = -(double)pos[i][1];
        e[2] = -(double)pos[i][2];
        n[0] = e[1];
        n[1] = e[0];
        n[2] = -e[2];
        cy = cos(yaw[i]);
        sy = sin(yaw[i]);
        cp = cos(pitch[i]);
        sp = sin(pitch[i]);
        b[0] = cy * n[0] + sy * n[1];
        b[1] = -sy * n[0] + cy * n[1];
        b[2] = n[2];
        v[0] = (T)(cp * b[0] - sp * b[2]);
        v[1] = (T)b[1];
        v[2] = (T)(sp * b[0] + cp * b[2]);
        CHECK(SFX(aoa_body_to_enu)(q, NULL, v, dir[i]) == AOA_OK);
    }
    CHECK(SFX(aoa_msd_ls_dir)(pos, dir, 3, out) == AOA_OK);
    CHECK_MSG(fabs(out[0]) < 1e3 * TOL && fabs(out[1]) < 1e3 * TOL &&
                  fabs(out[2]) < 1e3 * TOL,
              "%g %g %g", (double)out[0], (double)out[1], (double)out[2]);
}

static void SFX(run_frames_tests)(void)
{
    SFX(test_known_rotations)();
    SFX(test_length)();
    SFX(test_bad_inputs)();
    SFX(test_into_core)();
}
