/*
 * trainer.c - the trainer plant: eddy-current brake limit, actuator lag,
 * flywheel and virtual speed (pedalsim/trainer.h).
 */
#include "pedalsim/trainer.h"

#include <stddef.h>

#include "pedalsim/error.h"
#include "pedalsim/math.h"

#define RPM_TO_RAD_S (2.0 * 3.14159265358979323846 / 60.0)

double ps_trainer_brake_limit_Nm(const ps_trainer_params *tp, double flywheel_rad_s)
{
    const double wc = tp->trainer_brake_crit_rpm * RPM_TO_RAD_S;
    const double x = ps_fabs(flywheel_rad_s) / wc;
    if (!(x < 1.0)) {
        /* at or above the critical speed; NaN also lands here: */
        return x >= 1.0 ? tp->trainer_brake_max_Nm : 0.0;
    }
    return tp->trainer_brake_max_Nm * (2.0 * x) / (1.0 + x * x);
}

int ps_trainer_init(ps_trainer *tr, const ps_trainer_params *tp, const ps_params *p,
                    double dt_s)
{
    int rc;
    if (tr == NULL || tp == NULL || p == NULL) {
        return PS_ERR_ARG;
    }
    rc = ps_trainer_params_check(tp, NULL);
    if (rc != PS_OK) {
        return rc;
    }
    if (!ps_isfinite(dt_s) || !ps_isfinite(p->gear_ratio) ||
        !ps_isfinite(p->trainer_inertia_kgm2)) {
        return PS_ERR_NONFINITE;
    }
    if (!(dt_s >= 1e-6 && dt_s <= 0.02) || !(p->gear_ratio > 0.0)) {
        return PS_ERR_RANGE;
    }
    tr->tp = *tp;
    tr->dt_s = dt_s;
    tr->lag = ps_exp(-dt_s / tp->trainer_brake_tau_s);
    tr->gear = p->gear_ratio;
    /* the model's direct-drive trainer spins no rear wheel (model.h) */
    tr->axle_inertia_kgm2 = p->trainer_inertia_kgm2;
    ps_trainer_reset(tr);
    return PS_OK;
}

void ps_trainer_reset(ps_trainer *tr)
{
    if (tr == NULL) {
        return;
    }
    tr->torque_cmd_Nm = 0.0;
    tr->torque_lag_Nm = 0.0;
    tr->torque_Nm = 0.0;
    tr->limit_Nm = 0.0;
    tr->flywheel_rad_s = 0.0;
    tr->speed_m_s = 0.0;
}

double ps_trainer_flywheel_rad_s(const ps_trainer *tr, const ps_outputs *now)
{
    return now->crank_rate_rad_s * tr->gear * tr->tp.trainer_flywheel_ratio;
}

double ps_trainer_speed_m_s(const ps_trainer *tr, double flywheel_rad_s)
{
    return flywheel_rad_s / tr->tp.trainer_flywheel_ratio * tr->tp.trainer_wheel_radius_m;
}

double ps_trainer_step(ps_trainer *tr, double torque_cmd_Nm, const ps_outputs *now)
{
    const double tmax = tr->tp.trainer_brake_max_Nm;
    double c = torque_cmd_Nm, w, t;
    if (!(c > 0.0)) { /* also NaN */
        c = 0.0;
    }
    if (c > tmax) {
        c = tmax;
    }
    w = ps_trainer_flywheel_rad_s(tr, now);
    if (!ps_isfinite(w)) {
        w = 0.0;
    }
    tr->torque_cmd_Nm = c;
    tr->torque_lag_Nm = c + (tr->torque_lag_Nm - c) * tr->lag;
    tr->flywheel_rad_s = w;
    tr->speed_m_s = ps_trainer_speed_m_s(tr, w);
    tr->limit_Nm = ps_trainer_brake_limit_Nm(&tr->tp, w);
    t = tr->torque_lag_Nm < tr->limit_Nm ? tr->torque_lag_Nm : tr->limit_Nm;
    tr->torque_Nm = t;
    return t * tr->tp.trainer_flywheel_ratio;
}
