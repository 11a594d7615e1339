/* run_trainer.c - the simulated smart trainer of `pedalsim run`
 * (run_trainer.h). */
#include "run_trainer.h"

#include <string.h>

#include "pedalsim/error.h"

#define RAD_S_TO_RPM (60.0 / (2.0 * 3.14159265358979323846))

static void road_masses(ps_run_trainer *t, ps_road *r)
{
    r->mass_kg = t->mass_kg;
    r->wheels_inertia_kgm2 = t->tp.trainer_wheels_inertia_kgm2;
    r->wheel_radius_m = t->tp.trainer_wheel_radius_m;
    r->gravity_m_s2 = t->p.gravity_m_s2;
}

int ps_run_trainer_init(ps_run_trainer *t, const ps_trainer_params *tp,
                        const ps_erg_params *ep, const ps_params *p, double dt_s)
{
    int rc;
    memset(t, 0, sizeof *t);
    t->tp = *tp;
    t->ep = *ep;
    t->p = *p;
    t->dt_s = dt_s;
    rc = ps_trainer_init(&t->plant, tp, p, dt_s);
    if (rc == PS_OK) {
        rc = ps_brake_ctl_init(&t->ctl, tp, ep, t->plant.axle_inertia_kgm2);
    }
    if (rc != PS_OK) {
        return rc;
    }
    ps_rev_meter_reset(&t->meter);
    t->mass_kg = tp->trainer_rider_mass_kg + tp->trainer_bike_mass_kg;
    t->flat.mode = PS_BRAKE_SIM;
    ps_road_from_params(&t->flat.road, tp, p);
    road_masses(t, &t->flat.road);
    t->local_cmd = t->flat;
    t->can_cmd = t->flat;
    t->source = PS_RUN_BRAKE_DEFAULT;
    /* the fallback must be a command the control law always takes */
    return ps_brake_cmd_check(&t->flat) == PS_OK ? PS_OK : PS_ERR_RANGE;
}

void ps_run_trainer_reset(ps_run_trainer *t, ps_model_kind model, const ps_params *p)
{
    t->active = model == PS_MODEL_TRAINER;
    t->p = *p;
    /* every road takes the new gravity (0..30 m/s^2 both in ps_params and
     * in ps_road_check: the flat road stays valid) */
    t->flat.road.gravity_m_s2 = p->gravity_m_s2;
    t->can_cmd.road.gravity_m_s2 = p->gravity_m_s2;
    t->local_cmd.road.gravity_m_s2 = p->gravity_m_s2;
    /* the parameters passed ps_sim_init: these cannot fail */
    if (ps_trainer_init(&t->plant, &t->tp, p, t->dt_s) != PS_OK ||
        ps_brake_ctl_init(&t->ctl, &t->tp, &t->ep, t->plant.axle_inertia_kgm2) != PS_OK) {
        t->active = 0;
    }
    ps_rev_meter_reset(&t->meter);
}

static int brake_from_frame(ps_run_trainer *t, const ps_can_brake_command_phys *b,
                            uint64_t tick)
{
    ps_brake_cmd c = t->flat;
    c.mode = (int)b->brake_mode;
    c.torque_Nm = b->brake_torque;
    c.erg_power_W = b->erg_target_power;
    c.road.grade = b->sim_grade * 0.01;
    c.road.crr = b->sim_crr;
    c.road.cda_rho_kg_m = b->sim_cd_a_rho;
    c.road.wind_m_s = b->sim_wind_speed;
    c.resistance_pct = b->resistance_level;
    if (ps_brake_cmd_check(&c) != PS_OK) {
        t->rx_refused_cmd++; /* within the DBC, beyond the law: keep the last one */
        return PS_ERR_RANGE;
    }
    t->can_cmd = c;
    t->source = PS_RUN_BRAKE_CAN;
    /* the fallback is ps_run_trainer_supervise's to end (before the next
     * step): a TrainerStatus gone silent still holds it, and ending it here
     * would count it as begun again at every command */
    t->refused = 0;
    t->have_cmd = 1;
    t->cmd_tick = tick;
    t->brake_frames++;
    return PS_OK;
}

static int user_from_frame(ps_run_trainer *t, const ps_can_app_user_phys *u)
{
    ps_road r = t->flat.road;
    r.mass_kg = u->rider_mass + u->bike_mass;
    if (!ps_app_user_ok(u->rider_mass, u->bike_mass) || ps_road_check(&r) != PS_OK) {
        t->rx_refused_user++; /* rider "not given" or out of range: the masses stay */
        return PS_ERR_RANGE;
    }
    t->mass_kg = r.mass_kg;
    road_masses(t, &t->flat.road);
    road_masses(t, &t->local_cmd.road);
    road_masses(t, &t->can_cmd.road);
    return PS_OK;
}

int ps_run_trainer_frame(ps_run_trainer *t, size_t msg, const ps_can_db_phys *phys,
                         uint64_t tick)
{
    if (msg == PS_CAN_MSG_BRAKE_COMMAND) {
        return brake_from_frame(t, &phys->brake_command, tick);
    }
    if (msg == PS_CAN_MSG_APP_USER) {
        return user_from_frame(t, &phys->app_user);
    }
    if (msg == PS_CAN_MSG_TRAINER_STATUS) {
        t->tstatus_seen = 1;
    }
    return PS_OK;
}

void ps_run_trainer_local(ps_run_trainer *t, const ps_brake_cmd *cmd)
{
    t->local_cmd = *cmd;
    road_masses(t, &t->local_cmd.road);
    if (t->source == PS_RUN_BRAKE_DEFAULT) {
        t->source = PS_RUN_BRAKE_LOCAL;
    }
    if (t->source == PS_RUN_BRAKE_LOCAL) { /* a new command in use */
        t->refused = 0;
        t->fallback = 0;
    }
}

/* BrakeCommand fresh at tick: a command applied within the receiver's
 * timeout (the rule of ps_can_rx_is_fresh, on applied commands only). */
static int cmd_fresh(const ps_run_trainer *t, const ps_can_rx *rx, uint64_t tick)
{
    const uint64_t to = rx->timeout[PS_CAN_MSG_BRAKE_COMMAND];
    if (!t->have_cmd) {
        return 0;
    }
    return to == 0u || tick <= t->cmd_tick || tick - t->cmd_tick <= to;
}

void ps_run_trainer_supervise(ps_run_trainer *t, const ps_can_rx *rx, uint64_t tick)
{
    int fb = t->refused;
    if (t->source == PS_RUN_BRAKE_CAN) {
        fb = fb || !cmd_fresh(t, rx, tick) ||
             (t->tstatus_seen && !ps_can_rx_is_fresh(rx, PS_CAN_MSG_TRAINER_STATUS, tick));
    }
    if (fb && !t->fallback) {
        t->fallbacks++;
    }
    t->fallback = fb;
}

const ps_brake_cmd *ps_run_trainer_cmd(const ps_run_trainer *t)
{
    if (t->fallback) {
        return &t->flat;
    }
    if (t->source == PS_RUN_BRAKE_CAN) {
        return &t->can_cmd;
    }
    return t->source == PS_RUN_BRAKE_LOCAL ? &t->local_cmd : &t->flat;
}

int ps_run_trainer_mode(const ps_run_trainer *t)
{
    if (!t->active) {
        return PS_BRAKE_OFF;
    }
    if (t->fallback) {
        return PS_BRAKE_FALLBACK;
    }
    return ps_run_trainer_cmd(t)->mode;
}

double ps_run_trainer_brake(ps_run_trainer *t, const ps_outputs *now, double dt_s)
{
    ps_brake_meas m;
    const ps_brake_cmd *cmd = ps_run_trainer_cmd(t);
    double cmd_Nm = 0.0;
    int rev;
    if (!t->active) {
        return 0.0;
    }
    rev = ps_rev_meter_add(&t->meter, now->crank_angle_rad, now->crank_power_W, dt_s);
    m.dt_s = dt_s;
    m.cadence_rpm = now->cadence_rpm;
    m.flywheel_rad_s = ps_trainer_flywheel_rad_s(&t->plant, now);
    m.limit_Nm = ps_trainer_brake_limit_Nm(&t->tp, m.flywheel_rad_s);
    m.rev_new = rev;
    m.rev_power_W = t->meter.rev_power_W;
    m.rev_time_s = t->meter.rev_time_s;
    if (ps_brake_ctl_step(&t->ctl, cmd, &m, &cmd_Nm) != PS_OK) {
        if (ps_brake_cmd_check(cmd) == PS_OK) {
            /* a sound command, a measurement out of range: the law changed
             * nothing; its last output holds for this step and the
             * command stays in use */
            t->meas_errors++;
            cmd_Nm = t->ctl.torque_Nm;
        } else {
            /* a command the law refuses: the documented fallback, visibly */
            t->ctl_errors++;
            t->refused = 1;
            if (!t->fallback) {
                t->fallback = 1;
                t->fallbacks++;
            }
            if (ps_brake_ctl_step(&t->ctl, &t->flat, &m, &cmd_Nm) != PS_OK) {
                cmd_Nm = 0.0; /* the flat road passed the check at init */
            }
        }
    }
    return ps_trainer_step(&t->plant, cmd_Nm, now);
}

void ps_run_trainer_status(const ps_run_trainer *t, const ps_outputs *out, ps_can_status *st)
{
    double w;
    st->brake_mode = (uint8_t)ps_run_trainer_mode(t);
    if (!t->active) {
        st->flywheel_rpm = 0.0;
        st->brake_torque_Nm = 0.0;
        st->brake_limit_Nm = 0.0;
        return;
    }
    w = ps_trainer_flywheel_rad_s(&t->plant, out);
    st->flywheel_rpm = w * RAD_S_TO_RPM;
    if (st->flywheel_rpm < 0.0) {
        st->flywheel_rpm = 0.0;
    }
    st->brake_torque_Nm = t->plant.torque_Nm;
    st->brake_limit_Nm = ps_trainer_brake_limit_Nm(&t->tp, w);
    if (t->fallback) {
        st->fault_flags |= (uint16_t)PS_CAN_STATUS_FAULT_FLAGS_BRAKE_FALLBACK_CHOICE;
    }
}
