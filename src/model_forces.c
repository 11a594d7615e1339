/*
 * model_forces.c - applied generalised forces: joint torques (active,
 * passive, commands), ergometer / trainer friction and brake, tyres and the
 * optional track resistances. Also fills the power integrands of the
 * energy quadratures.
 *
 * Joint torques enter through the joint-angle derivatives (docs/conventions.md):
 * hip = a1 - (trunk - pi), knee = a1 - a2, ankle = a3 - a2 - pi/2, so
 * Q_a1 = tau_hip + tau_knee, Q_a2 = -tau_knee - tau_ankle, Q_a3 = tau_ankle.
 */
#include "model_internal.h"
#include "pedalsim/math.h"
#include "pedalsim/muscle.h"
#include "pedalsim/passive.h"
#include "pedalsim/tyre.h"

static void joint_torques(const ps_model *m, int side, const double *x, const ps_inputs *in,
                          ps_model_sys *s, ps_model_eval *ev)
{
    const double *q = x + m->x_q, *qd = x + m->x_qd;
    const int i0 = m->q_leg[side];
    const int o3 = side * 3, o6 = side * 6;
    double ang[3], rate[3], act[3] = {0.0, 0.0, 0.0}, pas[3] = {0.0, 0.0, 0.0}, tau[3];
    size_t j;

    /* Wrapped to [-pi, pi]: a segment angle that carries an extra turn is
     * the same posture and must give the same joint angle (|angle| <= pi is
     * returned unchanged, so normal states are not touched). */
    ang[0] = ps_wrap_pi(q[i0] - m->hip_ref_rad);
    ang[1] = ps_wrap_pi(q[i0] - q[i0 + 1]);
    ang[2] = ps_wrap_pi(q[i0 + 2] - q[i0 + 1] - 0.5 * PS_PI);
    rate[0] = qd[i0];
    rate[1] = qd[i0] - qd[i0 + 1];
    rate[2] = qd[i0 + 2] - qd[i0 + 1];

    if (m->p.muscles_enable != 0.0) {
        const double *a = x + m->x_act + o6;
        for (j = 0; j < 3; j++) {
            const double t_ext = ps_anderson_tmax(&m->anderson[2 * j], m->mgh, m->p.strength_scale,
                                                  m->p.velocity_scale, ang[j], -rate[j]);
            const double t_flex =
                ps_anderson_tmax(&m->anderson[2 * j + 1], m->mgh, m->p.strength_scale,
                                 m->p.velocity_scale, ang[j], rate[j]);
            act[j] = a[2 * j + 1] * t_flex - a[2 * j] * t_ext;
        }
    }
    if (m->p.passive_enable != 0.0) {
        ps_passive_torques pt;
        ps_passive_eval(ang[0], ang[1], ang[2], &pt);
        pas[0] = pt.hip_Nm;
        pas[1] = pt.knee_Nm;
        pas[2] = pt.ankle_Nm;
    }
    for (j = 0; j < 3; j++) {
        const double cmd = in != NULL ? in->joint_torque_Nm[(size_t)o3 + j] : 0.0;
        tau[j] = act[j] + cmd + pas[j];
        ev->power_W[PS_QUAD_W_ACTIVE] += (act[j] + cmd) * rate[j];
        ev->power_W[PS_QUAD_W_PASSIVE] += pas[j] * rate[j];
        ev->joint_angle_rad[(size_t)o3 + j] = ang[j];
        ev->joint_rate_rad_s[(size_t)o3 + j] = rate[j];
        ev->active_Nm[(size_t)o3 + j] = act[j];
        ev->passive_Nm[(size_t)o3 + j] = pas[j];
    }
    s->q[i0] += tau[0] + tau[1];
    s->q[i0 + 1] -= tau[1] + tau[2];
    s->q[i0 + 2] += tau[2];
}

/* Bearing friction and brake on one rotor coordinate (crank or flywheel). */
static void rotor_losses(const ps_model *m, int iq, double w, double coulomb, double viscous,
                         double brake, ps_model_sys *s, ps_model_eval *ev)
{
    const double sg = ps_model_smooth_sign(w, m->p.friction_smooth_rad_s);
    if (m->p.losses_enable != 0.0) {
        const double t = -(coulomb * sg + viscous * w);
        s->q[iq] += t;
        ev->power_W[PS_QUAD_L_FRICTION] -= t * w;
    }
    if (brake > 0.0) {
        const double t = -brake * sg;
        s->q[iq] += t;
        ev->power_W[PS_QUAD_L_BRAKE] -= t * w;
    }
}

static double cross2(const double a[2], const double b[2])
{
    return a[0] * b[1] - a[1] * b[0];
}

static void tyres(const ps_model *m, const double *x, ps_model_sys *s, ps_model_eval *ev,
                  double *tyre_rate)
{
    const double *q = x + m->x_q, *qd = x + m->x_qd;
    const double sp = s->sp, cp = s->cp, w0 = qd[m->q_pitch];
    const double re = m->p.wheel_radius_m;
    const int losses = m->p.losses_enable != 0.0;
    const int spin[2] = {m->q_rear, m->q_front};
    int w;
    for (w = 0; w < 2; w++) {
        double ra[2], v[2], f[2];
        double pen, pen_rate, fz, om, vs, u, fx, pw;
        ra[0] = cp * m->axle[w][0] - sp * m->axle[w][1];
        ra[1] = sp * m->axle[w][0] + cp * m->axle[w][1];
        v[0] = qd[m->q_x] - w0 * ra[1];
        v[1] = qd[m->q_z] + w0 * ra[0];
        pen = m->p.tyre_free_radius_m - (q[m->q_z] + ra[1]);
        pen_rate = -v[1];
        fz = ps_tyre_normal_force(&m->tyre, pen, pen_rate);
        om = qd[spin[w]] - w0; /* absolute spin, + forward rolling */
        vs = re * om - v[0];
        u = x[m->x_tyre + w];
        fx = m->p.tyre_friction_enable != 0.0 ? ps_tyre_fx(&m->tyre, fz, u, vs, v[0]) : 0.0;
        tyre_rate[w] = ps_tyre_deflection_rate(&m->tyre, fz, u, vs, v[0]);
        f[0] = fx;
        f[1] = fz;
        s->q[m->q_x] += fx;
        s->q[m->q_z] += fz;
        s->q[m->q_pitch] += cross2(ra, f) + re * fx;
        s->q[spin[w]] -= re * fx;
        /* taken by the tyre: fx*vs + fz*pen'; the spring part k*pen*pen' is in E */
        pw = fx * vs + fz * pen_rate;
        if (pen > 0.0) {
            pw -= m->tyre.k_N_m * pen * pen_rate;
        }
        ev->power_W[PS_QUAD_L_TYRE] += pw;
        ev->tyre_fz_N[w] = fz;
        ev->tyre_fx_N[w] = fx;
        ev->tyre_slip[w] = u / m->tyre.sigma_m;
        if (losses && m->p.rolling_crr > 0.0) {
            /* rolling resistance: ground moment on the wheel against its spin */
            const double mr = m->p.rolling_crr * fz * re *
                              ps_model_smooth_sign(om, m->p.friction_smooth_rad_s);
            s->q[m->q_pitch] += mr;
            s->q[spin[w]] -= mr;
            ev->power_W[PS_QUAD_L_FRICTION] += mr * om;
        }
        if (losses && m->p.bearing_loss_enable != 0.0) {
            /* Dahn: P = v (91 + 8.7 v) 1e-3 W for both wheels, half each */
            const double wr = qd[spin[w]];
            const double tb = 0.5 * re * (0.091 + 0.0087 * re * ps_fabs(wr)) *
                              ps_model_smooth_sign(wr, m->p.friction_smooth_rad_s);
            s->q[spin[w]] -= tb;
            ev->power_W[PS_QUAD_L_FRICTION] += tb * wr;
        }
    }
    if (losses && m->p.drag_cda_m2 > 0.0) {
        double rp[2], vx, fd;
        rp[0] = (cp * m->chassis_s[0] - sp * m->chassis_s[1]) / m->chassis_m;
        rp[1] = (sp * m->chassis_s[0] + cp * m->chassis_s[1]) / m->chassis_m;
        vx = qd[m->q_x] - w0 * rp[1];
        fd = -0.5 * m->p.air_density_kg_m3 * m->p.drag_cda_m2 * vx * ps_fabs(vx);
        s->q[m->q_x] += fd;
        s->q[m->q_pitch] -= rp[1] * fd;
        ev->power_W[PS_QUAD_L_FRICTION] -= fd * vx;
    }
}

void ps_model_forces(const ps_model *m, const double *x, const ps_inputs *in,
                     double crank_torque_ext_Nm, ps_model_sys *s, ps_model_eval *ev,
                     double *tyre_rate)
{
    const double *qd = x + m->x_qd;
    const double brake = in != NULL ? in->brake_torque_Nm : 0.0;
    int k;
    for (k = 0; k < PS_N_QUAD; k++) {
        ev->power_W[k] = 0.0;
    }
    for (k = 0; k < 2; k++) {
        ev->tyre_fz_N[k] = 0.0;
        ev->tyre_fx_N[k] = 0.0;
        ev->tyre_slip[k] = 0.0;
    }
    joint_torques(m, 0, x, in, s, ev);
    joint_torques(m, 1, x, in, s, ev);
    s->q[m->q_crank] += crank_torque_ext_Nm;
    ev->power_W[PS_QUAD_W_ACTIVE] += crank_torque_ext_Nm * qd[m->q_crank];
    switch (m->kind) {
    case PS_MODEL_ERGOMETER:
        rotor_losses(m, m->q_crank, qd[m->q_crank], m->p.ergo_coulomb_Nm, m->p.ergo_viscous_Nms,
                     brake, s, ev);
        break;
    case PS_MODEL_TRAINER:
        rotor_losses(m, m->q_rear, qd[m->q_rear], m->p.trainer_coulomb_Nm,
                     m->p.trainer_viscous_Nms, brake, s, ev);
        break;
    case PS_MODEL_TRACK:
    default:
        tyres(m, x, s, ev, tyre_rate);
        break;
    }
}
