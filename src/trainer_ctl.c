/*
 * trainer_ctl.c - brake-command dispatch, the SIM and RESISTANCE laws and
 * the per-revolution power meter (pedalsim/trainer_ctl.h).
 */
#include <stddef.h>

#include "pedalsim/error.h"
#include "pedalsim/math.h"
#include "pedalsim/trainer_ctl.h"
#include "trainer_ctl_internal.h"

#define TWO_PI 6.28318530717958647692

int ps_brake_ctl_init(ps_brake_ctl *c, const ps_trainer_params *tp, const ps_erg_params *ep,
                      double axle_inertia_kgm2)
{
    int rc;
    if (c == NULL || tp == NULL || ep == NULL) {
        return PS_ERR_ARG;
    }
    rc = ps_trainer_params_check(tp, NULL);
    if (rc == PS_OK) {
        rc = ps_erg_params_check(ep);
    }
    if (rc != PS_OK) {
        return rc;
    }
    if (!ps_isfinite(axle_inertia_kgm2)) {
        return PS_ERR_NONFINITE;
    }
    if (!(axle_inertia_kgm2 >= 0.0 && axle_inertia_kgm2 <= 1000.0)) {
        return PS_ERR_RANGE;
    }
    c->tp = *tp;
    c->ep = *ep;
    c->axle_inertia_kgm2 = axle_inertia_kgm2;
    ps_brake_ctl_reset(c);
    return PS_OK;
}

void ps_brake_ctl_reset(ps_brake_ctl *c)
{
    if (c == NULL) {
        return;
    }
    c->last_mode = PS_BRAKE_OFF;
    c->have_rev = 0;
    c->last_rev_W = 0.0;
    ps_erg_reset(c);
    c->prev_axle_rad_s = 0.0;
    c->accel_f = 0.0;
    c->have_prev = 0;
    c->torque_Nm = 0.0;
}

int ps_app_user_ok(double rider_kg, double bike_kg)
{
    return rider_kg >= PS_APP_USER_RIDER_MIN_KG && rider_kg <= PS_APP_USER_RIDER_MAX_KG &&
           bike_kg >= 0.0 && bike_kg <= PS_APP_USER_BIKE_MAX_KG;
}

int ps_brake_cmd_check(const ps_brake_cmd *cmd)
{
    if (cmd == NULL) {
        return PS_ERR_ARG;
    }
    switch (cmd->mode) {
    case PS_BRAKE_OFF:
        return PS_OK;
    case PS_BRAKE_TORQUE:
        if (!ps_isfinite(cmd->torque_Nm)) {
            return PS_ERR_RANGE;
        }
        return cmd->torque_Nm >= 0.0 ? PS_OK : PS_ERR_RANGE;
    case PS_BRAKE_ERG:
        return cmd->erg_power_W >= 0.0 && cmd->erg_power_W <= PS_ERG_MAX_W ? PS_OK
                                                                           : PS_ERR_RANGE;
    case PS_BRAKE_SIM:
        return ps_road_check(&cmd->road) == PS_OK ? PS_OK : PS_ERR_RANGE;
    case PS_BRAKE_RESISTANCE:
        return cmd->resistance_pct >= 0.0 && cmd->resistance_pct <= 100.0 ? PS_OK
                                                                            : PS_ERR_RANGE;
    default:
        return PS_ERR_ARG;
    }
}

/* 1 when v is a number (not NaN: a missing reading) outside +-max_abs,
 * infinities included. */
static int beyond(double v, double max_abs)
{
    return !ps_isnan(v) && !(ps_fabs(v) <= max_abs);
}

/* The measurement ranges of pedalsim/trainer_ctl.h: within them every
 * filter and the integrator stay finite (bounded inputs, convex low-pass
 * updates, dt >= PS_BRAKE_MIN_DT_S). */
static int meas_check(const ps_brake_meas *m)
{
    if (!(m->dt_s >= PS_BRAKE_MIN_DT_S && m->dt_s <= PS_BRAKE_MAX_DT_S)) {
        return PS_ERR_RANGE;
    }
    if (beyond(m->cadence_rpm, PS_BRAKE_MAX_CADENCE_RPM) ||
        beyond(m->flywheel_rad_s, PS_BRAKE_MAX_FLYWHEEL_RAD_S)) {
        return PS_ERR_RANGE;
    }
    if (m->rev_new &&
        (beyond(m->rev_power_W, PS_BRAKE_MAX_REV_POWER_W) ||
         (!ps_isnan(m->rev_time_s) &&
          !(m->rev_time_s > 0.0 && m->rev_time_s <= PS_BRAKE_MAX_REV_TIME_S)))) {
        return PS_ERR_RANGE;
    }
    return PS_OK;
}

/* Axle acceleration estimate from successive flywheel speeds (any mode, so
 * a switch to SIM starts with a settled filter). */
static void track_accel(ps_brake_ctl *c, double w_axle, double dt)
{
    if (c->have_prev) {
        const double a = (w_axle - c->prev_axle_rad_s) / dt;
        c->accel_f += (a - c->accel_f) * (dt / (c->tp.trainer_accel_tau_s + dt));
    }
    c->prev_axle_rad_s = w_axle;
    c->have_prev = 1;
}

static double sim_torque(const ps_brake_ctl *c, const ps_road *road, double w_axle)
{
    const double r = road->wheel_radius_m;
    double t_axle = r * ps_road_force_N(road, w_axle * r);
    if (c->tp.trainer_inertia_emulation != 0.0) {
        const double k = ps_road_effective_mass_kg(road) * r * r - c->axle_inertia_kgm2;
        t_axle += k * c->accel_f;
    }
    return t_axle / c->tp.trainer_flywheel_ratio;
}

int ps_brake_ctl_step(ps_brake_ctl *c, const ps_brake_cmd *cmd, const ps_brake_meas *meas,
                      double *torque_Nm)
{
    double limit, w, t = 0.0;
    int rc;
    if (torque_Nm != NULL) {
        *torque_Nm = 0.0;
    }
    if (c == NULL || cmd == NULL || meas == NULL || torque_Nm == NULL) {
        return PS_ERR_ARG;
    }
    rc = ps_brake_cmd_check(cmd);
    if (rc != PS_OK) {
        return rc;
    }
    rc = meas_check(meas);
    if (rc != PS_OK) {
        return rc;
    }
    limit = c->tp.trainer_brake_max_Nm;
    if (meas->limit_Nm > 0.0 && meas->limit_Nm < limit) { /* NaN: unknown */
        limit = meas->limit_Nm;
    }
    w = ps_isfinite(meas->flywheel_rad_s) ? meas->flywheel_rad_s : 0.0; /* NaN: 0 */
    /* a revolution with a NaN power or time is ignored (NaN fails both) */
    if (meas->rev_new && meas->rev_time_s > 0.0 && ps_isfinite(meas->rev_power_W)) {
        c->last_rev_W = meas->rev_power_W;
        c->have_rev = 1;
    }
    if (cmd->mode != c->last_mode) {
        ps_erg_reset(c);
        c->last_mode = cmd->mode;
    }
    track_accel(c, w / c->tp.trainer_flywheel_ratio, meas->dt_s);
    switch (cmd->mode) {
    case PS_BRAKE_TORQUE:
        t = cmd->torque_Nm;
        break;
    case PS_BRAKE_ERG:
        t = limit > 0.0 ? ps_erg_step(c, cmd->erg_power_W, meas, limit) : 0.0;
        break;
    case PS_BRAKE_SIM:
        t = sim_torque(c, &cmd->road, w / c->tp.trainer_flywheel_ratio);
        break;
    case PS_BRAKE_RESISTANCE:
        t = cmd->resistance_pct * 0.01 * c->tp.trainer_brake_max_Nm;
        break;
    default:
        t = 0.0;
        break;
    }
    if (!(t > 0.0)) {
        t = 0.0;
    }
    if (t > limit) {
        t = limit;
    }
    c->torque_Nm = t;
    *torque_Nm = t;
    return PS_OK;
}

int ps_brake_ctl_guard(const ps_brake_ctl *c)
{
    return c != NULL && c->last_mode == PS_BRAKE_ERG && (c->guard || c->released);
}

int ps_brake_ctl_released(const ps_brake_ctl *c)
{
    return c != NULL && c->last_mode == PS_BRAKE_ERG && c->released;
}

double ps_brake_ctl_erg_target_W(const ps_brake_ctl *c)
{
    return c != NULL && c->last_mode == PS_BRAKE_ERG ? c->use_W : 0.0;
}

void ps_rev_meter_reset(ps_rev_meter *m)
{
    if (m == NULL) {
        return;
    }
    m->work_J = 0.0;
    m->time_s = 0.0;
    m->last_rev = 0.0;
    m->started = 0;
    m->have = 0;
    m->rev_power_W = 0.0;
    m->rev_time_s = 0.0;
}

int ps_rev_meter_add(ps_rev_meter *m, double crank_rad, double power_W, double dt_s)
{
    double rev, work, time;
    if (m == NULL || !ps_isfinite(crank_rad) || !ps_isfinite(power_W) || !ps_isfinite(dt_s) ||
        !(dt_s > 0.0)) {
        return 0; /* a step it cannot use adds nothing */
    }
    work = m->work_J + power_W * dt_s;
    time = m->time_s + dt_s;
    if (!ps_isfinite(work) || !ps_isfinite(time)) {
        return 0; /* nor one that would overflow the revolution's sums */
    }
    rev = ps_floor(crank_rad / TWO_PI);
    m->work_J = work;
    m->time_s = time;
    if (!m->have) {
        m->last_rev = rev;
        m->have = 1;
        return 0;
    }
    if (!(rev > m->last_rev)) {
        /* not past the next top dead centre; a crank that went back across
         * the last one completes its revolution only when it is past the
         * next one again (can_stream.h crank events), never by crossing
         * the same one forward a second time */
        return 0;
    }
    m->last_rev = rev;
    if (!m->started) { /* end of the partial first revolution */
        m->started = 1;
        m->work_J = 0.0;
        m->time_s = 0.0;
        return 0;
    }
    m->rev_power_W = m->work_J / m->time_s;
    m->rev_time_s = m->time_s;
    m->work_J = 0.0;
    m->time_s = 0.0;
    return 1;
}
