/*
 * model_ic.c - leg inverse kinematics and the initial state (model.h
 * ps_model_initial_state): closed loops at the initial crank and foot
 * angles, consistent velocities, and for the track model the static
 * equilibrium of the tyre springs.
 */
#include "model_internal.h"
#include "pedalsim/error.h"
#include "pedalsim/math.h"

int ps_model_leg_ik(const ps_model *m, int side, double crank_rad, double foot_rad,
                    double angle_out[3])
{
    const double sg = side == 0 ? 1.0 : -1.0;
    const double lc = m->p.crank_length_m;
    double st, ct, s3, c3, an[2], d[2], dn, cphi, a1, a2, a3, kn[2], e1s, e1c;
    ps_sincos(crank_rad, &st, &ct);
    ps_sincos(foot_rad, &s3, &c3);
    an[0] = sg * lc * st - (c3 * m->pedal[0] - s3 * m->pedal[1]);
    an[1] = sg * lc * ct - (s3 * m->pedal[0] + c3 * m->pedal[1]);
    d[0] = an[0] - m->hip[0];
    d[1] = an[1] - m->hip[1];
    dn = ps_sqrt(d[0] * d[0] + d[1] * d[1]);
    if (!(dn <= m->l1 + m->l2) || !(dn >= ps_fabs(m->l1 - m->l2)) || !(dn > 0.0)) {
        return PS_ERR_RANGE;
    }
    cphi = (m->l1 * m->l1 + dn * dn - m->l2 * m->l2) / (2.0 * m->l1 * dn);
    if (cphi > 1.0) {
        cphi = 1.0;
    } else if (cphi < -1.0) {
        cphi = -1.0;
    }
    /* knee forward: thigh rotated counter-clockwise from the hip-ankle line */
    a1 = ps_atan2(d[1], d[0]) + ps_atan2(ps_sqrt(1.0 - cphi * cphi), cphi);
    ps_sincos(a1, &e1s, &e1c);
    kn[0] = m->hip[0] + m->l1 * e1c;
    kn[1] = m->hip[1] + m->l1 * e1s;
    a2 = ps_atan2(an[1] - kn[1], an[0] - kn[0]);
    a1 = m->hip_ref_rad + ps_wrap_pi(a1 - m->hip_ref_rad);
    a2 = a1 - ps_wrap_pi(a1 - a2);
    a3 = a2 + 0.5 * PS_PI + ps_wrap_pi(foot_rad - a2 - 0.5 * PS_PI);
    angle_out[0] = a1;
    angle_out[1] = a2;
    angle_out[2] = a3;
    return PS_OK;
}

int ps_model_leg_rates(const ps_model *m, int side, const double *q, double crank_rate,
                       double foot_rate, double *qd)
{
    ps_leg_kin k;
    const int i0 = m->q_leg[side];
    double r[2], det;
    ps_model_leg_kin(m, side, q, NULL, NULL, &k);
    r[0] = -(k.jc[0] * crank_rate + k.jl[0][2] * foot_rate);
    r[1] = -(k.jc[1] * crank_rate + k.jl[1][2] * foot_rate);
    det = k.jl[0][0] * k.jl[1][1] - k.jl[0][1] * k.jl[1][0];
    if (!(ps_fabs(det) > 1e-9 * m->l1 * m->l2)) {
        return PS_ERR_SINGULAR;
    }
    qd[i0] = (r[0] * k.jl[1][1] - r[1] * k.jl[0][1]) / det;
    qd[i0 + 1] = (k.jl[0][0] * r[1] - k.jl[1][0] * r[0]) / det;
    qd[i0 + 2] = foot_rate;
    return PS_OK;
}

/* z and pitch where the tyre springs carry the weight and its moment. */
static int static_equilibrium(const ps_model *m, double *q, double *qd)
{
    ps_model_sys s;
    const double k = m->tyre.k_N_m, g = m->p.gravity_m_s2, r0 = m->p.tyre_free_radius_m;
    double z, th;
    int it, w;
    ps_model_assemble(m, q, qd, &s); /* s_tot, m_tot do not depend on z, pitch */
    z = r0 - m->axle[0][1];
    th = 0.0;
    for (it = 0; it < 50; it++) {
        double sp, cp, f1, f2, j11, j12, j22, det, dz, dth, sumx = 0.0;
        ps_sincos(th, &sp, &cp);
        f1 = -s.m_tot * g;
        f2 = -g * (cp * s.s_tot[0] - sp * s.s_tot[1]);
        j11 = 0.0;
        j22 = -g * (-sp * s.s_tot[0] - cp * s.s_tot[1]);
        for (w = 0; w < 2; w++) {
            const double rx = cp * m->axle[w][0] - sp * m->axle[w][1];
            const double rz = sp * m->axle[w][0] + cp * m->axle[w][1];
            const double pen = r0 - (z + rz);
            f1 += k * pen;
            f2 += rx * k * pen;
            sumx += rx;
            j11 -= k;
            j22 += -rz * k * pen - k * rx * rx;
        }
        j12 = -k * sumx;
        det = j11 * j22 - j12 * j12;
        if (!(ps_fabs(det) > 0.0)) {
            return PS_ERR_SINGULAR;
        }
        dz = (f1 * j22 - f2 * j12) / det;
        dth = (j11 * f2 - j12 * f1) / det;
        z -= dz;
        th -= dth;
        if (ps_fabs(dz) < 1e-15 && ps_fabs(dth) < 1e-15) {
            break;
        }
    }
    {
        double sp, cp;
        ps_sincos(th, &sp, &cp);
        for (w = 0; w < 2; w++) {
            if (!(r0 - (z + sp * m->axle[w][0] + cp * m->axle[w][1]) > 0.0)) {
                return PS_ERR_RANGE; /* a wheel off the ground: tips over */
            }
        }
    }
    q[m->q_z] = z;
    q[m->q_pitch] = th;
    return PS_OK;
}

int ps_model_initial_state(const ps_model *m, double *x)
{
    double *q, *qd, w, foot[2];
    int i, side, rc;
    if (m == NULL || x == NULL) {
        return PS_ERR_ARG;
    }
    q = x + m->x_q;
    qd = x + m->x_qd;
    w = m->p.init_cadence_rpm * (2.0 * PS_PI / 60.0);
    foot[0] = m->p.init_foot_angle_r_rad;
    foot[1] = m->p.init_foot_angle_l_rad;
    for (i = 0; i < m->nx; i++) {
        x[i] = 0.0;
    }
    q[m->q_crank] = m->p.init_crank_angle_rad;
    qd[m->q_crank] = w;
    for (side = 0; side < 2; side++) {
        rc = ps_model_leg_ik(m, side, q[m->q_crank], foot[side], q + m->q_leg[side]);
        if (rc != PS_OK) {
            return rc;
        }
        rc = ps_model_leg_rates(m, side, q, w, 0.0, qd);
        if (rc != PS_OK) {
            return rc;
        }
    }
    /* the knee-forward branch exists for a hip far too low or too close to
     * the crank, with the thigh folded back through the trunk (hip_z_m =
     * 0.3: hip flexion -176 deg), where the passive moments reach MN*m and
     * the run became non-finite within 3 steps */
    {
        double ang[PS_N_JOINT], rate[PS_N_JOINT];
        ps_model_joints(m, x, ang, rate);
        if (ps_model_outside_range(ang) >= 0) {
            return PS_ERR_RANGE;
        }
    }
    if (m->q_rear >= 0) {
        q[m->q_rear] = m->p.gear_ratio * q[m->q_crank];
        qd[m->q_rear] = m->p.gear_ratio * w;
    }
    if (m->kind == PS_MODEL_TRACK) {
        qd[m->q_x] = m->p.wheel_radius_m * qd[m->q_rear];
        qd[m->q_front] = qd[m->q_rear];
        rc = static_equilibrium(m, q, qd);
        if (rc != PS_OK) {
            return rc;
        }
    }
    return ps_model_ground_check(m, x);
}

int ps_model_outside_range(const double angle_rad[PS_N_JOINT])
{
    static const double lo[3] = {PS_MODEL_HIP_MIN_RAD, PS_MODEL_KNEE_MIN_RAD,
                                 PS_MODEL_ANKLE_MIN_RAD};
    static const double hi[3] = {PS_MODEL_HIP_MAX_RAD, PS_MODEL_KNEE_MAX_RAD,
                                 PS_MODEL_ANKLE_MAX_RAD};
    int j;
    for (j = 0; j < PS_N_JOINT; j++) {
        if (!(angle_rad[j] >= lo[j % 3] && angle_rad[j] <= hi[j % 3])) {
            return j;
        }
    }
    return -1;
}

int ps_model_initial_posture(const ps_model *m, double angle_rad[PS_N_JOINT])
{
    double x[PS_MODEL_MAX_X], rate[PS_N_JOINT];
    const double foot[2] = {m->p.init_foot_angle_r_rad, m->p.init_foot_angle_l_rad};
    int i, side;
    for (i = 0; i < m->nx; i++) {
        x[i] = 0.0;
    }
    for (side = 0; side < 2; side++) {
        const int rc = ps_model_leg_ik(m, side, m->p.init_crank_angle_rad, foot[side],
                                       x + m->x_q + m->q_leg[side]);
        if (rc != PS_OK) {
            return rc;
        }
    }
    ps_model_joints(m, x, angle_rad, rate);
    return PS_OK;
}
