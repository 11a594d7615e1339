/*
 * model_deriv.c - the right-hand side x' = f(x) of the model (model.h),
 * its energy and joint read-outs.
 */
#include "model_internal.h"
#include "pedalsim/error.h"
#include "pedalsim/math.h"
#include "pedalsim/muscle.h"

int ps_model_deriv_ext(const ps_model *m, const double *x, const ps_inputs *in,
                       double crank_torque_ext_Nm, double *xdot, ps_model_eval *ev)
{
    ps_model_sys s;
    ps_model_eval local;
    const double *q = x + m->x_q, *qd = x + m->x_qd;
    double tyre_rate[2] = {0.0, 0.0}, sum = 0.0;
    int rc, i, side;
    const int want_energy = ev != NULL;

    if (ev == NULL) {
        ev = &local;
    }
    ps_model_assemble(m, q, qd, &s);
    ps_model_forces(m, x, in, crank_torque_ext_Nm, &s, ev, tyre_rate);
    ev->lambda[4] = 0.0;
    rc = ps_model_solve(m, qd, &s, ev);
    if (rc != PS_OK) {
        return rc;
    }
    for (i = 0; i < m->nq; i++) {
        xdot[m->x_q + i] = qd[i];
        xdot[m->x_qd + i] = ev->qdd[i];
        sum += ev->qdd[i];
    }
    if (!ps_isfinite(sum)) {
        return PS_ERR_NONFINITE;
    }
    if (m->x_tyre >= 0) {
        xdot[m->x_tyre] = tyre_rate[0];
        xdot[m->x_tyre + 1] = tyre_rate[1];
    }
    for (i = 0; i < PS_N_GEN; i++) {
        const double u = in != NULL ? in->u[i] : 0.0;
        xdot[m->x_act + i] = ps_activation_rate(x[m->x_act + i], u, m->p.tau_act_s,
                                                m->p.tau_deact_s);
    }
    for (i = 0; i < PS_N_QUAD; i++) {
        xdot[m->x_quad + i] = ev->power_W[i];
    }
    if (want_energy) {
        ev->energy_J = ps_model_energy_sys(m, &s, q, qd);
        ps_model_sys_constraint(&s, &ev->con_pos_m, &ev->con_vel_m_s);
    }
    for (side = 0; side < PS_N_SIDE; side++) {
        const double *a = ev->qdd + m->q_leg[side];
        ev->joint_accel_rad_s2[side * 3 + 0] = a[0];
        ev->joint_accel_rad_s2[side * 3 + 1] = a[0] - a[1];
        ev->joint_accel_rad_s2[side * 3 + 2] = a[2] - a[1];
    }
    return PS_OK;
}

int ps_model_deriv(const ps_model *m, const double *x, const ps_inputs *in, double *xdot,
                   ps_model_eval *ev)
{
    if (m == NULL || x == NULL || xdot == NULL) {
        return PS_ERR_ARG;
    }
    return ps_model_deriv_ext(m, x, in, 0.0, xdot, ev);
}

double ps_model_energy_sys(const ps_model *m, const ps_model_sys *s, const double *q,
                           const double *qd)
{
    double e = ps_model_kinetic(m, s, qd) + ps_model_potential(m, s, q);
    if (m->q_pitch >= 0) {
        int w;
        for (w = 0; w < 2; w++) {
            const double az = s->sp * m->axle[w][0] + s->cp * m->axle[w][1];
            const double pen = m->p.tyre_free_radius_m - (q[m->q_z] + az);
            if (pen > 0.0) {
                e += 0.5 * m->tyre.k_N_m * pen * pen;
            }
        }
    }
    return e;
}

void ps_model_sys_constraint(const ps_model_sys *s, double *pos_m, double *vel_m_s)
{
    double pm = 0.0, vm = 0.0;
    int side;
    for (side = 0; side < PS_N_SIDE; side++) {
        const ps_leg_kin *k = &s->leg[side];
        const double p = ps_sqrt(k->phi[0] * k->phi[0] + k->phi[1] * k->phi[1]);
        const double v = ps_sqrt(k->phid[0] * k->phid[0] + k->phid[1] * k->phid[1]);
        if (p > pm) {
            pm = p;
        }
        if (v > vm) {
            vm = v;
        }
    }
    *pos_m = pm;
    *vel_m_s = vm;
}

double ps_model_energy(const ps_model *m, const double *x)
{
    ps_model_sys s;
    const double *q = x + m->x_q, *qd = x + m->x_qd;
    ps_model_assemble(m, q, qd, &s);
    return ps_model_energy_sys(m, &s, q, qd);
}

void ps_model_joints(const ps_model *m, const double *x, double angle_rad[PS_N_JOINT],
                     double rate_rad_s[PS_N_JOINT])
{
    const double *q = x + m->x_q, *qd = x + m->x_qd;
    int side;
    for (side = 0; side < PS_N_SIDE; side++) {
        const int i0 = m->q_leg[side];
        /* wrapped like the force evaluation (model_forces.c) */
        angle_rad[side * 3 + 0] = ps_wrap_pi(q[i0] - m->hip_ref_rad);
        angle_rad[side * 3 + 1] = ps_wrap_pi(q[i0] - q[i0 + 1]);
        angle_rad[side * 3 + 2] = ps_wrap_pi(q[i0 + 2] - q[i0 + 1] - 0.5 * PS_PI);
        rate_rad_s[side * 3 + 0] = qd[i0];
        rate_rad_s[side * 3 + 1] = qd[i0] - qd[i0 + 1];
        rate_rad_s[side * 3 + 2] = qd[i0 + 2] - qd[i0 + 1];
    }
}
