/* tctl.c - the reference smart-trainer controller (tctl.h). */
#include "tctl.h"

#include <math.h>
#include <string.h>

#include "pedalsim/can_db.h"
#include "pedalsim/error.h"

#define RPM_TO_RAD_S (2.0 * M_PI / 60.0)
#define STATUS_EVERY 10u /* TrainerStatus every 10th BrakeCommand (100 ms) */

void ps_tctl_config_default(ps_tctl_config *c)
{
    ps_params p;
    memset(c, 0, sizeof *c);
    ps_params_default(&p);
    c->base_id = PS_CAN_DEFAULT_BASE_ID;
    c->mode = PS_BRAKE_ERG;
    ps_trainer_params_default(&c->tp);
    ps_erg_params_default(&c->ep);
    c->axle_inertia_kgm2 = p.trainer_inertia_kgm2; /* direct drive: no rear wheel */
    c->cmd.mode = PS_BRAKE_ERG;
    c->cmd.erg_power_W = 200.0;
    ps_road_from_params(&c->cmd.road, &c->tp, &p);
    c->sim_timeout_ms = 100.0;
}

int ps_tctl_init(ps_tctl *t, const ps_tctl_config *cfg)
{
    ps_can_rx_config rc;
    ps_brake_meas m;
    ps_brake_ctl probe;
    double tq;
    int e;
    if (t == NULL || cfg == NULL) {
        return PS_ERR_ARG;
    }
    memset(t, 0, sizeof *t);
    t->cfg = *cfg;
    if (!(cfg->sim_timeout_ms >= 1.0 && cfg->sim_timeout_ms <= 600000.0)) {
        return PS_ERR_RANGE;
    }
    e = ps_brake_ctl_init(&t->law, &cfg->tp, &cfg->ep, cfg->axle_inertia_kgm2);
    if (e != PS_OK) {
        return e;
    }
    /* the start command must pass the law's checks */
    t->cmd = cfg->cmd;
    t->cmd.mode = cfg->mode;
    probe = t->law;
    memset(&m, 0, sizeof m);
    m.dt_s = 0.01;
    e = ps_brake_ctl_step(&probe, &t->cmd, &m, &tq);
    if (e != PS_OK) {
        return e;
    }
    ps_can_rx_config_default(&rc);
    rc.base_id = cfg->base_id;
    rc.step_period_us = PS_TCTL_CYCLE_US;
    rc.accept_mask = PS_CAN_RX_MASK_TRAINER;
    rc.max_counter_gap = PS_TCTL_COUNTER_GAP;
    return ps_can_rx_init(&t->rx, &rc);
}

static uint32_t raw(double phys, double scale)
{
    return (uint32_t)llround(phys * scale);
}

/* CrankEvent: per-revolution power from the accumulator differences. The
 * first frame is the starting point; when it carries the zeros of "no event
 * yet" (a sender that starts or restarts), the next event (which closes the
 * partial first revolution) only re-bases. An implausible difference is a
 * counted rejection (tctl.h "Measurements"); the frame still re-bases. */
static void crank_event(ps_tctl *t, const ps_can_crank_event_phys *ev, int64_t now_ns)
{
    const uint32_t revs = raw(ev->crank_revolutions, 1.0);
    const uint32_t tm = raw(ev->last_crank_event_time, 1024.0);
    const uint32_t tq = raw(ev->accum_torque, 32.0);
    if (revs == 0 && tm == 0 && tq == 0) {
        t->have_event = 1;
        t->ev_tick = t->tick;
        t->ev_ns = now_ns;
    } else if (t->have_event == 0) {
        t->have_event = 2;
        t->ev_tick = t->tick;
        t->ev_ns = now_ns;
    } else if (revs != t->ev_revs) {
        const uint32_t dn = (revs - t->ev_revs) & 0xFFFFu;
        const uint32_t dt = (tm - t->ev_time) & 0xFFFFu;
        const uint32_t dq = (tq - t->ev_torque) & 0xFFFFu;
        /* LastCrankEventTime may have wrapped (64 s): only a new starting point */
        const int span = (t->tick - t->ev_tick) * PS_TCTL_CYCLE_US >= PS_TCTL_EVENT_SPAN_US ||
                         now_ns - t->ev_ns >= (int64_t)PS_TCTL_EVENT_SPAN_US * 1000;
        t->ev_tick = t->tick;
        t->ev_ns = now_ns;
        if (t->have_event == 2 && !span) {
            const double dt_s = (double)dt / 1024.0;
            if (dt == 0 || 60.0 * (double)dn > PS_TCTL_MAX_CADENCE_RPM * dt_s) {
                t->ev_too_fast++;
                t->rejected++;
            } else if (2.0 * M_PI * ((double)dq / 32.0) > PS_ERG_MAX_W * dt_s) {
                t->ev_too_strong++;
                t->rejected++;
            } else {
                t->rev_time_s = dt_s;
                t->rev_power_W = 2.0 * M_PI * ((double)dq / 32.0) / dt_s;
                t->rev_new = 1;
            }
        }
        t->have_event = 2;
    }
    t->ev_revs = revs;
    t->ev_time = tm;
    t->ev_torque = tq;
}

static void app_frame(ps_tctl *t, size_t msg, const ps_can_db_phys *ph)
{
    ps_brake_cmd c = t->cmd;
    t->app_frames++;
    if (msg == PS_CAN_MSG_APP_ERG) {
        c.mode = PS_BRAKE_ERG;
        c.erg_power_W = ph->app_erg.target_power;
    } else if (msg == PS_CAN_MSG_APP_SIM) {
        c.mode = PS_BRAKE_SIM;
        c.road.grade = ph->app_sim.grade * 0.01;
        c.road.crr = ph->app_sim.crr;
        c.road.cda_rho_kg_m = ph->app_sim.cd_a_rho;
        c.road.wind_m_s = ph->app_sim.wind_speed;
    } else if (msg == PS_CAN_MSG_APP_RESISTANCE) {
        c.mode = PS_BRAKE_RESISTANCE;
        c.resistance_pct = ph->app_resistance.resistance_level;
    } else if (msg == PS_CAN_MSG_APP_USER) {
        const double rider = ph->app_user.rider_mass, bike = ph->app_user.bike_mass;
        if (!ps_app_user_ok(rider, bike)) {
            t->user_rejected++; /* tctl.h: never a partial total */
            t->rejected++;
            return;
        }
        c.road.mass_kg = rider + bike;
    }
    if (ps_road_check(&c.road) == PS_OK) { /* e.g. a grade beyond +-100 % is refused */
        t->cmd = c;
    } else {
        t->road_rejected++;
        t->rejected++;
    }
}

static void encode(ps_tctl *t, size_t msg, const ps_can_db_phys *ph, uint8_t *alive,
                   ps_can_frame *out, size_t *n_out)
{
    const int rc = ps_can_encode_frame(msg, t->cfg.base_id, ph, *alive, &out[*n_out]);
    if (rc >= 0) {
        if ((rc & (PS_CAN_ENC_SATURATED | PS_CAN_ENC_NONFINITE)) != 0) {
            t->clamped++; /* said in the statistics at exit (meas.c) */
        }
        *alive = (uint8_t)((*alive + 1u) % PS_CAN_ALIVE_MODULO);
        (*n_out)++;
    }
}

static void send_status(ps_tctl *t, ps_can_frame *out, size_t *n_out)
{
    ps_can_db_phys ph;
    memset(&ph, 0, sizeof ph);
    ph.trainer_status.trainer_mode = t->cmd.mode;
    ph.trainer_status.fail_safe = t->failsafe;
    ph.trainer_status.spiral_guard = ps_brake_ctl_guard(&t->law) && !t->failsafe;
    ph.trainer_status.sim_stale = t->stale || t->flywheel_stale;
    ph.trainer_status.app_stale = ps_tctl_app_stale(t);
    ph.trainer_status.measured_power = t->rev_power_W;
    ph.trainer_status.target_power = t->failsafe ? 0.0 : ps_brake_ctl_erg_target_W(&t->law);
    ph.trainer_status.measured_cadence = t->cadence_rpm > 0.0 ? t->cadence_rpm : 0.0;
    encode(t, PS_CAN_MSG_TRAINER_STATUS, &ph, &t->alive_status, out, n_out);
    t->status_sent++;
}

static void send_brake(ps_tctl *t, double torque_Nm, ps_can_frame *out, size_t *n_out)
{
    ps_can_db_phys ph;
    memset(&ph, 0, sizeof ph);
    ph.brake_command.brake_mode = PS_BRAKE_TORQUE;
    ph.brake_command.brake_torque = torque_Nm;
    t->out_torque_Nm = torque_Nm;
    encode(t, PS_CAN_MSG_BRAKE_COMMAND, &ph, &t->alive_brake, out, n_out);
    t->brake_sent++;
}

/* One control step on an accepted CrankMotion frame. */
static void control(ps_tctl *t, int64_t now_ns, ps_can_frame *out, size_t *n_out)
{
    ps_brake_meas m;
    double tq = 0.0;
    const int64_t timeout_ns = (int64_t)(t->cfg.sim_timeout_ms * 1e6);
    const double lim = t->have_flywheel ? t->limit_Nm : 0.0; /* 0: unknown */
    const int needs_speed = t->cmd.mode == PS_BRAKE_ERG || t->cmd.mode == PS_BRAKE_SIM;
    t->flywheel_stale =
        needs_speed && (!t->have_flywheel || now_ns - t->last_flywheel_ns >= timeout_ns);
    m.dt_s = PS_TCTL_CYCLE_US * 1e-6;
    m.cadence_rpm = t->cadence_rpm;
    m.flywheel_rad_s = t->have_flywheel ? t->flywheel_rad_s : 0.0;
    /* within BrakeTorque's range (tctl.h PS_TCTL_MAX_TORQUE_NM): the encoder
     * would clamp a larger torque on the wire only, not in the log */
    m.limit_Nm = lim > 0.0 && lim < PS_TCTL_MAX_TORQUE_NM ? lim : PS_TCTL_MAX_TORQUE_NM;
    m.rev_new = t->rev_new;
    m.rev_power_W = t->rev_power_W;
    m.rev_time_s = t->rev_time_s;
    t->rev_new = 0;
    if (t->flywheel_stale) {
        ps_brake_ctl_reset(&t->law); /* no speed: released (tctl.h "Fail-safe") */
        t->flywheel_missing++;
    } else if (ps_brake_ctl_step(&t->law, &t->cmd, &m, &tq) != PS_OK) {
        tq = 0.0; /* cannot happen for a command that passed the checks */
    }
    if (t->tick % STATUS_EVERY == 0) {
        send_status(t, out, n_out);
    }
    send_brake(t, tq, out, n_out);
}

/* The simulator's run state from an accepted Status (tctl.h "Fail-safe"). */
static void sim_state(ps_tctl *t, double state, int64_t now_ns, ps_can_frame *out,
                      size_t *n_out)
{
    const int stopped = state == (double)PS_CAN_STATUS_STATE_STOPPED_CHOICE ||
                        state == (double)PS_CAN_STATUS_STATE_FAULT_CHOICE;
    if (!stopped) {
        t->sim_stopped = 0; /* the next CrankMotion leaves FAILSAFE */
        return;
    }
    if (t->sim_stopped) {
        return;
    }
    t->sim_stopped = 1;
    t->sim_stops++;
    if (!t->failsafe) {
        t->failsafe = 1;
        ps_brake_ctl_reset(&t->law);
    }
    send_status(t, out, n_out);
    send_brake(t, 0.0, out, n_out);
    t->next_failsafe_ns = now_ns + 100000000LL;
}

int ps_tctl_frame(ps_tctl *t, const ps_can_frame *f, int64_t now_ns, ps_can_frame *out,
                  size_t *n_out)
{
    ps_can_db_phys ph;
    size_t msg = PS_CAN_N_MSG;
    if (t == NULL || f == NULL || out == NULL || n_out == NULL) {
        return PS_ERR_ARG;
    }
    *n_out = 0;
    t->frames_in++;
    if (ps_can_rx_accept(&t->rx, f, t->tick, &msg, &ph, &t->rx_reason) != PS_OK) {
        t->rejected++;
        return PS_OK;
    }
    switch (msg) {
    case PS_CAN_MSG_CRANK_TORQUE:
        t->torque_Nm = ph.crank_torque.torque_total;
        break;
    case PS_CAN_MSG_FLYWHEEL:
        t->flywheel_rad_s = ph.flywheel.flywheel_speed * RPM_TO_RAD_S;
        t->limit_Nm = ph.flywheel.brake_torque_limit;
        t->brake_actual_Nm = ph.flywheel.brake_torque_actual;
        t->have_flywheel = 1;
        t->last_flywheel_ns = now_ns;
        break;
    case PS_CAN_MSG_CRANK_EVENT:
        crank_event(t, &ph.crank_event, now_ns);
        break;
    case PS_CAN_MSG_SPEED:
        t->speed_m_s = ph.speed.bike_speed;
        break;
    case PS_CAN_MSG_APP_ERG:
    case PS_CAN_MSG_APP_SIM:
    case PS_CAN_MSG_APP_RESISTANCE:
    case PS_CAN_MSG_APP_USER:
        app_frame(t, msg, &ph);
        break;
    case PS_CAN_MSG_CRANK_MOTION:
        t->cadence_rpm = ph.crank_motion.cadence;
        t->crank_power_W = ph.crank_motion.crank_power;
        t->last_motion_ns = now_ns;
        t->have_motion = 1;
        t->stale = 0;
        if (t->sim_stopped) {
            t->tick++; /* FAILSAFE holds: the keep-alive comes from ps_tctl_poll */
            break;
        }
        if (t->failsafe) {
            t->failsafe = 0;
            ps_brake_ctl_reset(&t->law); /* ERG restarts its ramp */
        }
        control(t, now_ns, out, n_out);
        t->tick++;
        break;
    case PS_CAN_MSG_STATUS:
        sim_state(t, ph.status.state, now_ns, out, n_out);
        break;
    default: /* RunInfo, Timing, Counters: accepted, not needed */
        break;
    }
    return PS_OK;
}

int ps_tctl_poll(ps_tctl *t, int64_t now_ns, ps_can_frame *out, size_t *n_out)
{
    const int64_t timeout_ns = (int64_t)(t != NULL ? t->cfg.sim_timeout_ms * 1e6 : 0.0);
    if (t == NULL || out == NULL || n_out == NULL) {
        return PS_ERR_ARG;
    }
    *n_out = 0;
    if (t->have_motion && now_ns - t->last_motion_ns >= timeout_ns) {
        if (!t->stale) {
            /* the simulator fell silent: bus time (t->tick) stands still, so
             * its frames would stay "fresh" and a restarted runner, counting
             * from 0 again, would be REPEATED for up to 16 frames of each
             * message: the next frame of every message is accepted at once
             * instead. The App messages too: pedalsim run plays the
             * application in its scenarios and restarts with it (a live
             * application's next frame is then a resync, harmless: its
             * targets are set, not added) */
            ps_can_rx_forget_counters(&t->rx, 0xFFFFFFFFu);
        }
        t->stale = 1;
    }
    if (!t->stale && !t->sim_stopped) {
        return PS_OK;
    }
    if (!t->failsafe) {
        t->failsafe = 1;
        t->failsafes++;
        ps_brake_ctl_reset(&t->law);
        t->next_failsafe_ns = now_ns;
    }
    if (now_ns >= t->next_failsafe_ns) {
        send_status(t, out, n_out);
        send_brake(t, 0.0, out, n_out);
        t->next_failsafe_ns = now_ns + 100000000LL;
    }
    return PS_OK;
}

int ps_tctl_app_stale(const ps_tctl *t)
{
    const size_t app[4] = {PS_CAN_MSG_APP_ERG, PS_CAN_MSG_APP_SIM, PS_CAN_MSG_APP_RESISTANCE,
                           PS_CAN_MSG_APP_USER};
    size_t i;
    int seen = 0;
    for (i = 0; i < 4; i++) {
        if (t->rx.have[app[i]]) {
            seen = 1;
            if (ps_can_rx_is_fresh(&t->rx, app[i], t->tick)) {
                return 0;
            }
        }
    }
    return seen; /* never had an application: not stale, just none */
}
