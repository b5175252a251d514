/* SPDX-License-Identifier: MIT */
/*
 * Frames, written once for both precisions: a bearing measured in the
 * UAV's body (or antenna) frame, with the attitude quaternion the flight
 * stack gives, turned into the ENU direction the core takes
 * (aoa_add_dir_*, aoa_msd_ls_dir_*, ...): aoa_body_to_enu and
 * aoa_body_azel_to_enu (include/aoa3d.h documents them).
 *
 * Conventions.  q = (w, x, y, z), Hamilton, scalar first, rotating body
 * FRD (x forward, y right, z down) into earth NED, as both flight stacks
 * publish it: PX4 vehicle_attitude.q, "Quaternion rotation from the FRD
 * body frame to the NED earth frame" (PX4-Autopilot,
 * msg/versioned/VehicleAttitude.msg: Hamilton convention, order
 * q(w, x, y, z)); ArduPilot AP_AHRS::get_quat_body_to_ned()
 * (ardupilot, libraries/AP_AHRS/AP_AHRS.h, beside
 * get_rotation_body_to_ned(); its Quaternion q1..q4 is w, x, y, z,
 * libraries/AP_Math/quaternion.h).  The optional mount quaternion m
 * rotates the antenna frame into body FRD (NULL: the antenna frame is the
 * body frame).
 *
 * The algebra.  p = q (x) m (Hamilton product; p = q without a mount),
 * then with p = (w, u) and the body vector v
 *     r = (w^2 - u.u) v + 2 (u.v) u + 2 w (u x v)            (NED)
 * which is |p|^2 R(p / |p|) v: homogeneous of degree two in p, so a
 * quaternion a little off unit length rotates exactly as its normalised
 * self and only scales the result, and no sqrt or division is needed.
 * The core's _dir forms take a direction of any non-zero length, so the
 * output is left unnormalised: ENU (r_y, r_x, -r_z), length
 * |q|^2 |m|^2 |v|.  The unit-length check (| |q|^2 - 1 | <= 2^-8, the
 * same for m) only catches what is not an attitude quaternion at all
 * (zeros, an uninitialised or mis-ordered buffer is not caught: any
 * order of a unit quaternion's components has unit length).
 *
 * Validation: one branch on the result, as make_bearing: the squared
 * lengths within the tolerance (NaN and inf fail it), the output's
 * squared length a normal number (a zero, tiny or huge v, NaN and inf in
 * v), the angles within ANGLE_LIMIT; frames_error says which, in the
 * documented order.
 *
 * Not compiled on its own: aoa_f32.c / aoa_f64.c include it after
 * dir.template.c.  Needs T, SFX, LIT, FABS, UBITS, NORMAL_MIN, NAN_T
 * from the instantiating file; the helpers of bearing_dir.template.c and
 * sincos.template.c.  Defines no macro (its include guard aside).
 *
 * OPERATION ORDER IS PART OF THE CONTRACT: pyaoa/reference/_frames.py
 * repeats every expression below in the same order.
 */
#ifndef AOA_FRAMES_TEMPLATE_C
#define AOA_FRAMES_TEMPLATE_C

#if !defined(T) || !defined(SFX) || !defined(LIT) || !defined(FABS) ||    \
    !defined(UBITS) || !defined(NORMAL_MIN) || !defined(NAN_T)
#error "frames.template.c needs T, SFX, LIT, FABS, UBITS, NORMAL_MIN and NAN_T"
#endif

#include "bearing_dir.template.c" /* normal_ok, norm2; planes: sincos, finite */

/* |q|^2 = w^2 + ((x^2 + y^2) + z^2): the rotation's w^2 and u.u. */
static inline T SFX(quat_norm2)(const T q[4])
{
    return q[0] * q[0] + ((q[1] * q[1] + q[2] * q[2]) + q[3] * q[3]);
}

/* |q|^2 within 2^-8 of 1 (AOA_QUAT_NORM2_TOL); false for NaN. */
static inline int SFX(quat_ok)(const T q[4])
{
    return FABS(SFX(quat_norm2)(q) - LIT(1.0)) <= LIT(0x1p-8);
}

static int SFX(finite4)(const T q[4])
{
    return SFX(finite)(q[0]) & SFX(finite)(q[1]) & SFX(finite)(q[2]) &
           SFX(finite)(q[3]);
}

/* Which check a rejected call failed, in the documented order: NaN/inf in
 * q, the mount or the body direction (angles), then an angle's range, then
 * a quaternion's length, else the direction's length.  Out of line: only a
 * failing call comes here.  v NULL: the angle form (az, el given). */
static aoa_status SFX(frames_error)(const T q[4], const T m[4], const T v[3],
                                    T az, T el)
{
    const int vfin = v != NULL
                         ? SFX(finite)(v[0]) & SFX(finite)(v[1]) &
                               SFX(finite)(v[2])
                         : SFX(finite)(az) & SFX(finite)(el);
    if (!SFX(finite4)(q) || (m != NULL && !SFX(finite4)(m)) || !vfin) {
        return AOA_ERR_NONFINITE;
    }
    if (v == NULL && !(SFX(angle_ok)(az) & SFX(angle_ok)(el))) {
        return AOA_ERR_RANGE;
    }
    if (!SFX(quat_ok)(q) || (m != NULL && !SFX(quat_ok)(m))) {
        return AOA_ERR_ATTITUDE;
    }
    return AOA_ERR_DIRECTION; /* |v|^2 zero, subnormal or overflowing */
}

/* p = q (x) m, the Hamilton product (attitude after mount). */
static AOA_ALWAYS_INLINE void SFX(quat_mul)(const T q[4], const T m[4],
                                            T p[4])
{
    p[0] = ((q[0] * m[0] - q[1] * m[1]) - q[2] * m[2]) - q[3] * m[3];
    p[1] = ((q[0] * m[1] + q[1] * m[0]) + q[2] * m[3]) - q[3] * m[2];
    p[2] = ((q[0] * m[2] - q[1] * m[3]) + q[2] * m[0]) + q[3] * m[1];
    p[3] = ((q[0] * m[3] + q[1] * m[2]) - q[2] * m[1]) + q[3] * m[0];
}

/* The shared body: rotate v (body or antenna frame) by q (x) m, swap NED
 * into ENU, check, write.  ok: the caller's checks of its own inputs
 * (the angles' range; 1 for a vector).  Returns AOA_OK or the status. */
static AOA_ALWAYS_INLINE aoa_status SFX(rotate_to_enu)(
    const T q[4], const T m[4], const T v[3], int ok, T az, T el,
    const T verr[3], T out[3])
{
    T p[4], r[3], e[3];
    T w2, uu, s, uv, tw, tuv, c0, c1, c2;
    int good = ok & SFX(quat_ok)(q);
    if (m != NULL) {
        good &= SFX(quat_ok)(m);
        SFX(quat_mul)(q, m, p);
    } else {
        p[0] = q[0];
        p[1] = q[1];
        p[2] = q[2];
        p[3] = q[3];
    }
    w2 = p[0] * p[0];
    uu = (p[1] * p[1] + p[2] * p[2]) + p[3] * p[3];
    s = w2 - uu;
    uv = (p[1] * v[0] + p[2] * v[1]) + p[3] * v[2];
    c0 = p[2] * v[2] - p[3] * v[1]; /* u x v */
    c1 = p[3] * v[0] - p[1] * v[2];
    c2 = p[1] * v[1] - p[2] * v[0];
    tw = p[0] + p[0];
    tuv = uv + uv;
    r[0] = (s * v[0] + tuv * p[1]) + tw * c0; /* north */
    r[1] = (s * v[1] + tuv * p[2]) + tw * c1; /* east */
    r[2] = (s * v[2] + tuv * p[3]) + tw * c2; /* down */
    e[0] = r[1];
    e[1] = r[0];
    e[2] = -r[2];
    if (!(good & SFX(normal_ok)(SFX(norm2)(e)))) {
        SFX(nan3)(out);
        return SFX(frames_error)(q, m, verr, az, el);
    }
    out[0] = e[0];
    out[1] = e[1];
    out[2] = e[2];
    return AOA_OK;
}

aoa_status SFX(aoa_body_to_enu)(const T q[4], const T mount[4],
                                const T dir_body[3], T out[3])
{
    if (q == NULL || dir_body == NULL || out == NULL) {
        SFX(nan3)(out);
        return AOA_ERR_NULL;
    }
    return SFX(rotate_to_enu)(q, mount, dir_body, 1, LIT(0.0), LIT(0.0),
                              dir_body, out);
}

/* The body direction of (az, el) in FRD: azimuth from the forward axis
 * (+x) toward the right (+y), elevation up from the body's x-y plane
 * (toward -z):  v = (cos el cos az, cos el sin az, -sin el). */
aoa_status SFX(aoa_body_azel_to_enu)(const T q[4], const T mount[4], T az,
                                     T el, T out[3])
{
    T sa, ca, se, ce, v[3];
    if (q == NULL || out == NULL) {
        SFX(nan3)(out);
        return AOA_ERR_NULL;
    }
    SFX(sincos_kernel)(az, &sa, &ca); /* garbage if rejected: unused */
    SFX(sincos_kernel)(el, &se, &ce);
    v[0] = ce * ca;
    v[1] = ce * sa;
    v[2] = -se;
    return SFX(rotate_to_enu)(q, mount, v,
                              SFX(angle_ok)(az) & SFX(angle_ok)(el), az, el,
                              NULL, out);
}

#endif /* AOA_FRAMES_TEMPLATE_C */
