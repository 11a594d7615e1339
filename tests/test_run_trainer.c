/* test_run_trainer.c - the simulated trainer of `pedalsim run`
 * (targets/linux/run_trainer.h) on the host, with real frames through the
 * core's receiver: command sources and their priority, the fallback rule to
 * the period (BrakeCommand stale 51 periods after the last good frame at
 * 1 kHz; TrainerStatus once seen), recovery, AppUser masses, the plant's own
 * ERG closed over BrakeCommand ERG with the trainer model, the Flywheel
 * fields of the status, and the inactive plant of other models. */
#include <string.h>

#include "../targets/linux/run_trainer.h"
#include "pedalsim/error.h"
#include "pedalsim/rider.h"
#include "ps_test.h"

static ps_run_trainer t;
static ps_can_rx rx;
static ps_sim sim;
static uint8_t alive[PS_CAN_N_MSG];

static void setup(void)
{
    ps_params p;
    ps_trainer_params tp;
    ps_erg_params ep;
    ps_can_rx_config rc;
    ps_params_default(&p);
    ps_trainer_params_default(&tp);
    ps_erg_params_default(&ep);
    PS_CHECK_EQ_INT(ps_run_trainer_init(&t, &tp, &ep, &p, 1e-3), PS_OK);
    ps_run_trainer_reset(&t, PS_MODEL_TRAINER, &p);
    ps_can_rx_config_default(&rc);
    rc.accept_mask = PS_CAN_RX_MASK_PEDALSIM;
    PS_CHECK_EQ_INT(ps_can_rx_init(&rx, &rc), PS_OK);
    memset(alive, 0, sizeof alive);
}

/* Encodes message msg from ph, passes it through the receiver at tick and
 * hands the accepted values to the plant, as run_loop.c does. */
static int deliver(size_t msg, const ps_can_db_phys *ph, uint64_t tick)
{
    ps_can_frame f;
    ps_can_db_phys out;
    size_t m = PS_CAN_N_MSG;
    int rc = ps_can_encode_frame(msg, PS_CAN_DEFAULT_BASE_ID, ph, alive[msg], &f);
    alive[msg] = (uint8_t)((alive[msg] + 1u) % 16u);
    if (rc < 0) {
        return rc;
    }
    rc = ps_can_rx_accept(&rx, &f, tick, &m, &out, NULL);
    if (rc == PS_OK) {
        rc = ps_run_trainer_frame(&t, m, &out, tick);
    }
    return rc;
}

static int brake(int mode, double value, uint64_t tick)
{
    ps_can_db_phys ph;
    memset(&ph, 0, sizeof ph);
    ph.brake_command.brake_mode = mode;
    ph.brake_command.brake_torque = value;
    ph.brake_command.erg_target_power = value;
    ph.brake_command.sim_grade = value;
    ph.brake_command.sim_crr = 0.004;
    ph.brake_command.sim_cd_a_rho = 0.51;
    ph.brake_command.resistance_level = value;
    return deliver(PS_CAN_MSG_BRAKE_COMMAND, &ph, tick);
}

static void sources_and_fallback(void)
{
    ps_brake_cmd local;
    ps_can_status st;
    ps_outputs o;
    uint64_t k, first_fb = 0;
    setup();
    memset(&o, 0, sizeof o);
    /* default: the flat road of the parameters */
    PS_CHECK_EQ_INT(ps_run_trainer_mode(&t), PS_BRAKE_SIM);
    PS_CHECK(ps_run_trainer_cmd(&t)->road.grade == 0.0);
    PS_CHECK(ps_run_trainer_cmd(&t)->road.mass_kg == 85.0);
    /* a scenario's own command */
    local = t.flat;
    local.mode = PS_BRAKE_TORQUE;
    local.torque_Nm = 4.0;
    ps_run_trainer_local(&t, &local);
    PS_CHECK_EQ_INT(t.source, PS_RUN_BRAKE_LOCAL);
    PS_CHECK_EQ_INT(ps_run_trainer_mode(&t), PS_BRAKE_TORQUE);
    /* CAN takes over; every 10 ticks a frame, then silence from tick 1000 */
    for (k = 0; k < 1200; k++) {
        if (k % 10 == 0 && k < 1000) {
            PS_CHECK_EQ_INT(brake(PS_BRAKE_TORQUE, 7.5, k), PS_OK);
        }
        ps_run_trainer_supervise(&t, &rx, k);
        if (t.fallback && first_fb == 0) {
            first_fb = k;
        }
    }
    PS_CHECK_EQ_INT(t.source, PS_RUN_BRAKE_CAN);
    /* last frame at tick 990; stale when k - 990 > 50 */
    PS_CHECK_EQ_INT((long long)first_fb, 1041);
    PS_CHECK(t.fallback && t.fallbacks == 1);
    PS_CHECK_EQ_INT(ps_run_trainer_mode(&t), PS_BRAKE_FALLBACK);
    PS_CHECK(ps_run_trainer_cmd(&t) == &t.flat);
    memset(&st, 0, sizeof st);
    ps_run_trainer_status(&t, &o, &st);
    PS_CHECK(st.brake_mode == PS_BRAKE_FALLBACK);
    PS_CHECK((st.fault_flags & PS_CAN_STATUS_FAULT_FLAGS_BRAKE_FALLBACK_CHOICE) != 0);
    PS_INFO("last BrakeCommand at period 990, fallback from period %llu (%.0f ms at 1 kHz)",
            (unsigned long long)first_fb, (double)(first_fb - 990));
    /* a restarted controller: any alive counter, fallback ends at once */
    alive[PS_CAN_MSG_BRAKE_COMMAND] = 9;
    PS_CHECK_EQ_INT(brake(PS_BRAKE_TORQUE, 3.0, 1200), PS_OK);
    ps_run_trainer_supervise(&t, &rx, 1200);
    PS_CHECK(!t.fallback && ps_run_trainer_mode(&t) == PS_BRAKE_TORQUE);
    PS_CHECK(ps_run_trainer_cmd(&t)->torque_Nm == 3.0);
    memset(&st, 0, sizeof st);
    ps_run_trainer_status(&t, &o, &st);
    PS_CHECK((st.fault_flags & PS_CAN_STATUS_FAULT_FLAGS_BRAKE_FALLBACK_CHOICE) == 0);
    /* TrainerStatus, once seen, is a second criterion (500 ms) */
    {
        ps_can_db_phys ph;
        memset(&ph, 0, sizeof ph);
        PS_CHECK_EQ_INT(deliver(PS_CAN_MSG_TRAINER_STATUS, &ph, 1200), PS_OK);
        for (k = 1200; k <= 1800; k++) {
            if (k % 10 == 0) {
                (void)brake(PS_BRAKE_TORQUE, 3.0, k);
            }
            ps_run_trainer_supervise(&t, &rx, k);
            if (t.fallback) {
                break;
            }
        }
        PS_CHECK_EQ_INT((long long)k, 1701);
        PS_INFO("BrakeCommand still fresh, TrainerStatus silent since 1200: fallback at %llu",
                (unsigned long long)k);
    }
}

static void app_user_and_modes(void)
{
    ps_can_db_phys ph;
    setup();
    memset(&ph, 0, sizeof ph);
    ph.app_user.rider_mass = 86.2;
    ph.app_user.bike_mass = 6.8;
    PS_CHECK_EQ_INT(deliver(PS_CAN_MSG_APP_USER, &ph, 0), PS_OK);
    PS_CHECK_NEAR(t.flat.road.mass_kg, 93.0, 1e-9);
    PS_CHECK_EQ_INT(brake(PS_BRAKE_SIM, 8.0, 1), PS_OK);
    PS_CHECK_NEAR(ps_run_trainer_cmd(&t)->road.grade, 0.08, 1e-12);
    PS_CHECK_NEAR(ps_run_trainer_cmd(&t)->road.mass_kg, 93.0, 1e-9);
    /* new masses apply to the SIM command in use at once */
    ph.app_user.rider_mass = 70.0;
    ph.app_user.bike_mass = 5.0;
    PS_CHECK_EQ_INT(deliver(PS_CAN_MSG_APP_USER, &ph, 1), PS_OK);
    PS_CHECK_NEAR(ps_run_trainer_cmd(&t)->road.mass_kg, 75.0, 1e-9);
    PS_CHECK_NEAR(ps_run_trainer_cmd(&t)->road.grade, 0.08, 1e-12);
    /* so does the gravity of a re-initialisation (a scenario's param) */
    {
        ps_params p;
        ps_params_default(&p);
        p.gravity_m_s2 = 5.0;
        ps_run_trainer_reset(&t, PS_MODEL_TRAINER, &p);
        PS_CHECK_NEAR(ps_run_trainer_cmd(&t)->road.gravity_m_s2, 5.0, 0.0);
        PS_CHECK_NEAR(t.flat.road.gravity_m_s2, 5.0, 0.0);
        ps_params_default(&p);
        ps_run_trainer_reset(&t, PS_MODEL_TRAINER, &p);
    }
    PS_CHECK_EQ_INT(brake(PS_BRAKE_RESISTANCE, 25.0, 2), PS_OK);
    PS_CHECK(ps_run_trainer_cmd(&t)->resistance_pct == 25.0);
    PS_CHECK_EQ_INT(brake(PS_BRAKE_ERG, 250.25, 3), PS_OK);
    PS_CHECK(ps_run_trainer_cmd(&t)->erg_power_W == 250.25);
    /* an undefined mode (7, outside the DBC's [0|4]) is rejected by the
     * receiver: the command in use stays */
    {
        ps_can_frame f;
        ps_can_db_phys out;
        size_t m;
        memset(&ph, 0, sizeof ph);
        PS_CHECK(ps_can_encode_frame(PS_CAN_MSG_BRAKE_COMMAND, PS_CAN_DEFAULT_BASE_ID, &ph,
                                     alive[PS_CAN_MSG_BRAKE_COMMAND]++, &f) >= 0);
        f.data[0] = (uint8_t)((f.data[0] & 0xF0u) | 7u);
        ps_can_frame_seal(&f);
        PS_CHECK(ps_can_rx_accept(&rx, &f, 4, &m, &out, NULL) == PS_ERR_RANGE);
        PS_CHECK(ps_run_trainer_cmd(&t)->mode == PS_BRAKE_ERG);
    }
}

/* TrainerStatus silent while BrakeCommand keeps coming: the fallback begins
 * once and lasts (the second criterion holds it); the commands that keep
 * arriving neither end it for a moment nor count it as begun again. */
static void tstatus_silence_is_one_fallback(void)
{
    ps_can_db_phys ph;
    uint64_t k, first_fb = 0;
    setup();
    memset(&ph, 0, sizeof ph);
    PS_CHECK_EQ_INT(deliver(PS_CAN_MSG_TRAINER_STATUS, &ph, 0), PS_OK);
    for (k = 0; k <= 2000; k++) {
        if (k % 10 == 0) {
            PS_CHECK_EQ_INT(brake(PS_BRAKE_TORQUE, 3.0, k), PS_OK);
            if (first_fb != 0) { /* e.g. a frame a lock-step wait receives after the step */
                PS_CHECK_EQ_INT(ps_run_trainer_mode(&t), PS_BRAKE_FALLBACK);
            }
        }
        ps_run_trainer_supervise(&t, &rx, k);
        if (t.fallback && first_fb == 0) {
            first_fb = k;
        }
        if (first_fb != 0) {
            PS_CHECK(t.fallback);
        }
    }
    PS_CHECK_EQ_INT((long long)first_fb, 501);
    PS_CHECK_EQ_INT((long long)t.fallbacks, 1);
    PS_CHECK_EQ_INT((long long)t.brake_frames, 201);
    PS_CHECK_EQ_INT(ps_run_trainer_mode(&t), PS_BRAKE_FALLBACK);
    /* the heartbeat back: the commands in use at the next period */
    PS_CHECK_EQ_INT(deliver(PS_CAN_MSG_TRAINER_STATUS, &ph, 2001), PS_OK);
    ps_run_trainer_supervise(&t, &rx, 2001);
    PS_CHECK(!t.fallback && ps_run_trainer_mode(&t) == PS_BRAKE_TORQUE);
    PS_CHECK_EQ_INT((long long)t.fallbacks, 1);
}

/* Brake torque after n steps at a crank rate of 9 rad/s (the plant's lag
 * settles), checking that the control law refuses nothing. */
static double torque_after(int n)
{
    ps_outputs o;
    double tq = 0.0;
    int k;
    memset(&o, 0, sizeof o);
    o.crank_rate_rad_s = 9.0;
    for (k = 0; k < n; k++) {
        tq = ps_run_trainer_brake(&t, &o, 1e-3);
    }
    return tq;
}

/* SimGrade 100.01 % is inside the DBC's +-200 % and passes the receiver,
 * but the SIM law takes +-100 %: the frame is refused on arrival and
 * counted, the previous command stays and keeps braking; a controller that
 * sends nothing else is silent (fallback 51 periods after its last valid
 * command). AppUser with a zero mass is refused, the masses stay. */
static void commands_the_law_refuses_are_refused_on_arrival(void)
{
    ps_can_db_phys ph;
    ps_can_status st;
    ps_outputs o;
    double tq_valid, tq;
    uint64_t k, first_fb = 0;
    setup();
    PS_CHECK_EQ_INT(brake(PS_BRAKE_SIM, 8.0, 0), PS_OK);
    ps_run_trainer_supervise(&t, &rx, 0);
    tq_valid = torque_after(200);
    PS_CHECK(tq_valid > 0.0);
    PS_CHECK_EQ_INT(brake(PS_BRAKE_SIM, 100.01, 10), PS_ERR_RANGE);
    PS_CHECK_EQ_INT(brake(PS_BRAKE_SIM, -150.0, 20), PS_ERR_RANGE);
    PS_CHECK_EQ_INT((long long)t.rx_refused_cmd, 2);
    PS_CHECK_EQ_INT((long long)t.brake_frames, 1);
    PS_CHECK_NEAR(ps_run_trainer_cmd(&t)->road.grade, 0.08, 1e-12);
    ps_run_trainer_supervise(&t, &rx, 20);
    PS_CHECK_EQ_INT(ps_run_trainer_mode(&t), PS_BRAKE_SIM);
    tq = torque_after(200);
    PS_CHECK_NEAR(tq, tq_valid, 0.05 * tq_valid); /* still the 8 % road (the lag settling) */
    PS_CHECK_EQ_INT((long long)t.ctl_errors, 0);
    PS_INFO("SimGrade 100.01 %% refused on arrival: the 8 %% road keeps braking at %.3f N*m",
            tq);
    /* only refused frames from now on: silent, fallback at 0 + 51 */
    for (k = 21; k < 100 && first_fb == 0; k++) {
        if (k % 10 == 0) {
            PS_CHECK_EQ_INT(brake(PS_BRAKE_SIM, 150.0, k), PS_ERR_RANGE);
        }
        ps_run_trainer_supervise(&t, &rx, k);
        if (t.fallback) {
            first_fb = k;
        }
    }
    PS_CHECK_EQ_INT((long long)first_fb, 51);
    PS_CHECK(ps_can_rx_is_fresh(&rx, PS_CAN_MSG_BRAKE_COMMAND, first_fb)); /* receiver: fresh */
    PS_CHECK_EQ_INT(ps_run_trainer_mode(&t), PS_BRAKE_FALLBACK);
    memset(&st, 0, sizeof st);
    memset(&o, 0, sizeof o);
    ps_run_trainer_status(&t, &o, &st);
    PS_CHECK((st.fault_flags & PS_CAN_STATUS_FAULT_FLAGS_BRAKE_FALLBACK_CHOICE) != 0);
    /* AppUser: a zero rider mass is "not given": refused, twice */
    memset(&ph, 0, sizeof ph);
    ph.app_user.rider_mass = 0.0;
    ph.app_user.bike_mass = 7.0;
    PS_CHECK_EQ_INT(deliver(PS_CAN_MSG_APP_USER, &ph, 60), PS_ERR_RANGE);
    ph.app_user.bike_mass = 0.0;
    PS_CHECK_EQ_INT(deliver(PS_CAN_MSG_APP_USER, &ph, 61), PS_ERR_RANGE);
    PS_CHECK_EQ_INT((long long)t.rx_refused_user, 2);
    PS_CHECK(t.mass_kg == 85.0 && t.flat.road.mass_kg == 85.0);
    /* a zero bike mass is no bike mass: the rider's is the total */
    ph.app_user.rider_mass = 80.0;
    PS_CHECK_EQ_INT(deliver(PS_CAN_MSG_APP_USER, &ph, 61), PS_OK);
    PS_CHECK(t.mass_kg == 80.0 && t.flat.road.mass_kg == 80.0);
    ph.app_user.bike_mass = 7.5;
    PS_CHECK_EQ_INT(deliver(PS_CAN_MSG_APP_USER, &ph, 62), PS_OK);
    PS_CHECK_NEAR(t.flat.road.mass_kg, 87.5, 1e-9);
    /* the masses ps-trainer refuses are refused here too (ps_app_user_ok):
     * a 0.01-kg rider (a road of air drag only), a 600-kg one */
    ph.app_user.rider_mass = 0.01;
    PS_CHECK_EQ_INT(deliver(PS_CAN_MSG_APP_USER, &ph, 63), PS_ERR_RANGE);
    ph.app_user.rider_mass = 600.0;
    PS_CHECK_EQ_INT(deliver(PS_CAN_MSG_APP_USER, &ph, 64), PS_ERR_RANGE);
    PS_CHECK_EQ_INT((long long)t.rx_refused_user, 4);
    PS_CHECK_NEAR(t.flat.road.mass_kg, 87.5, 1e-9);
    ph.app_user.rider_mass = 500.0;
    ph.app_user.bike_mass = 0.0;
    PS_CHECK_EQ_INT(deliver(PS_CAN_MSG_APP_USER, &ph, 65), PS_OK);
    PS_CHECK(t.flat.road.mass_kg == 500.0);
    PS_CHECK(ps_app_user_ok(1.0, 0.0) && !ps_app_user_ok(NAN, 1.0) && !ps_app_user_ok(80.0, -1.0));
}

/* A command the law refuses when it is applied (here a scenario command
 * with a 150 % grade) is the documented fallback with its flag, braking,
 * never 0 N*m behind a claimed mode; a valid command ends it. */
static void refused_at_run_time_falls_back_visibly(void)
{
    ps_brake_cmd bad;
    ps_can_status st;
    ps_outputs o;
    double tq;
    setup();
    bad = t.flat;
    bad.road.grade = 1.5;
    ps_run_trainer_local(&t, &bad);
    tq = torque_after(300);
    PS_CHECK(t.ctl_errors >= 1);
    PS_CHECK(t.fallback && t.fallbacks == 1);
    PS_CHECK_EQ_INT(ps_run_trainer_mode(&t), PS_BRAKE_FALLBACK);
    PS_CHECK(tq > 0.0);
    memset(&o, 0, sizeof o);
    o.crank_rate_rad_s = 9.0;
    memset(&st, 0, sizeof st);
    ps_run_trainer_status(&t, &o, &st);
    PS_CHECK(st.brake_mode == PS_BRAKE_FALLBACK);
    PS_CHECK((st.fault_flags & PS_CAN_STATUS_FAULT_FLAGS_BRAKE_FALLBACK_CHOICE) != 0);
    ps_run_trainer_supervise(&t, &rx, 400); /* the refusal holds the fallback */
    PS_CHECK(t.fallback && t.fallbacks == 1);
    PS_INFO("refused grade 150 %%: fallback (flat road) brakes at %.3f N*m, %llu refusals",
            tq, (unsigned long long)t.ctl_errors);
    bad.road.grade = 0.05;
    ps_run_trainer_local(&t, &bad);
    (void)torque_after(1);
    ps_run_trainer_supervise(&t, &rx, 401);
    PS_CHECK(!t.fallback && ps_run_trainer_mode(&t) == PS_BRAKE_SIM);
    /* refused again, then a controller's command ends it (a new command) */
    bad.road.grade = 1.5;
    ps_run_trainer_local(&t, &bad);
    (void)torque_after(1);
    PS_CHECK(t.fallback);
    PS_CHECK_EQ_INT(brake(PS_BRAKE_TORQUE, 3.0, 402), PS_OK);
    ps_run_trainer_supervise(&t, &rx, 402);
    PS_CHECK(!t.fallback && ps_run_trainer_mode(&t) == PS_BRAKE_TORQUE);
}

/* A measurement the law refuses (a step of 2 s, beyond its 1-s range) is
 * not the command's fault: the step holds the law's last output, the
 * command stays in use, no fallback; the next sound step goes on. */
static void refused_measurement_is_not_a_refused_command(void)
{
    ps_outputs o;
    double before, held, after;
    setup();
    before = torque_after(300);
    PS_CHECK(before > 0.0 && !t.fallback);
    memset(&o, 0, sizeof o);
    o.crank_rate_rad_s = 9.0;
    held = ps_run_trainer_brake(&t, &o, 2.0);
    PS_CHECK_EQ_INT((long long)t.meas_errors, 1);
    /* the plant was commanded the law's last output */
    PS_CHECK(t.ctl.torque_Nm > 0.0);
    PS_CHECK_NEAR(t.plant.torque_cmd_Nm, t.ctl.torque_Nm, 0.0);
    PS_CHECK_EQ_INT((long long)t.ctl_errors, 0);
    PS_CHECK(!t.fallback && !t.refused && t.fallbacks == 0);
    PS_CHECK(ps_run_trainer_mode(&t) == PS_BRAKE_SIM);
    PS_CHECK(held > 0.0);
    after = torque_after(1);
    PS_CHECK(!t.fallback && after > 0.0);
    PS_INFO("a 2-s step: measurement refused, brake held (%.3f -> %.3f -> %.3f N*m), no fallback",
            before, held, after);
}

/* The plant closes ERG itself (BrakeCommand ERG) with the trainer model and
 * the long-session rider: about 250 W per revolution after 20 s. */
static void plant_erg_with_the_model(void)
{
    ps_params p;
    ps_rider r;
    ps_rider_params rp;
    ps_rider_target tg = {1.0, 90.0, 0.0};
    ps_rev_meter m;
    ps_inputs in;
    ps_outputs out;
    double sum = 0.0, n = 0.0;
    int k, rc = PS_OK;
    setup();
    ps_params_default(&p);
    ps_rider_params_default(&rp);
    PS_CHECK_EQ_INT(ps_sim_init(&sim, &p, PS_MODEL_TRAINER, 1e-3, 3), PS_OK);
    PS_CHECK_EQ_INT(ps_rider_init(&r, &rp, ps_rider_pattern_builtin, &p), PS_OK);
    ps_rev_meter_reset(&m);
    out = *ps_sim_outputs(&sim);
    for (k = 0; k < 25000 && rc == PS_OK; k++) {
        if (k % 10 == 0) {
            (void)brake(PS_BRAKE_ERG, 250.0, (uint64_t)k);
        }
        ps_run_trainer_supervise(&t, &rx, (uint64_t)k);
        if (ps_rev_meter_add(&m, out.crank_angle_rad, out.crank_power_W, 1e-3) && k > 20000) {
            sum += m.rev_power_W;
            n += 1.0;
        }
        memset(&in, 0, sizeof in);
        rc = ps_rider_step(&r, &tg, &out, 1e-3, in.u);
        in.brake_torque_Nm = ps_run_trainer_brake(&t, &out, 1e-3);
        if (rc == PS_OK) {
            rc = ps_sim_step(&sim, &in, &out);
        }
    }
    PS_CHECK_EQ_INT(rc, PS_OK);
    PS_CHECK(n > 3.0 && !t.fallback);
    PS_CHECK_NEAR(sum / n, 250.0, 7.5);
    PS_INFO("BrakeCommand ERG 250 W, the plant's own loop: %.1f W per revolution (20..25 s)",
            sum / n);
}

/* The Flywheel fields of the status: the torque the plant applies (after
 * its lag, not the command), the limit at the flywheel speed, a speed >= 0
 * (ps_can_status) when the crank turns backwards. */
static void status_fields(void)
{
    ps_brake_cmd cmd;
    ps_can_status st;
    ps_outputs o;
    const double w = 3.0 * 4.0; /* crank 3 rad/s, gear 4: 115 rpm of flywheel */
    setup();
    cmd = t.flat;
    cmd.mode = PS_BRAKE_TORQUE;
    cmd.torque_Nm = 20.0;
    ps_run_trainer_local(&t, &cmd);
    memset(&o, 0, sizeof o);
    o.crank_rate_rad_s = 3.0;
    (void)ps_run_trainer_brake(&t, &o, 1e-3);
    (void)ps_run_trainer_brake(&t, &o, 1e-3);
    memset(&st, 0, sizeof st);
    ps_run_trainer_status(&t, &o, &st);
    PS_CHECK(t.plant.torque_Nm > 0.0 && t.plant.torque_Nm < 20.0); /* lagging */
    PS_CHECK_NEAR(st.brake_torque_Nm, t.plant.torque_Nm, 0.0);
    PS_CHECK_NEAR(st.brake_limit_Nm, ps_trainer_brake_limit_Nm(&t.tp, w), 0.0);
    PS_CHECK(st.brake_limit_Nm < t.tp.trainer_brake_max_Nm);
    PS_CHECK_NEAR(st.flywheel_rpm, w * 60.0 / (2.0 * 3.14159265358979323846), 1e-9);
    o.crank_rate_rad_s = -3.0;
    memset(&st, 0, sizeof st);
    ps_run_trainer_status(&t, &o, &st);
    PS_CHECK(st.flywheel_rpm == 0.0);
    PS_CHECK_NEAR(st.brake_limit_Nm, ps_trainer_brake_limit_Nm(&t.tp, w), 0.0);
}

static void inactive_for_other_models(void)
{
    ps_params p;
    ps_outputs o;
    ps_can_status st;
    setup();
    ps_params_default(&p);
    ps_run_trainer_reset(&t, PS_MODEL_ERGOMETER, &p);
    memset(&o, 0, sizeof o);
    o.crank_rate_rad_s = 9.0;
    PS_CHECK(ps_run_trainer_brake(&t, &o, 1e-3) == 0.0);
    memset(&st, 0, sizeof st);
    ps_run_trainer_status(&t, &o, &st);
    PS_CHECK(st.brake_mode == PS_BRAKE_OFF && st.flywheel_rpm == 0.0 && st.brake_limit_Nm == 0.0);
}

int main(void)
{
    PS_RUN(sources_and_fallback);
    PS_RUN(app_user_and_modes);
    PS_RUN(tstatus_silence_is_one_fallback);
    PS_RUN(commands_the_law_refuses_are_refused_on_arrival);
    PS_RUN(refused_at_run_time_falls_back_visibly);
    PS_RUN(refused_measurement_is_not_a_refused_command);
    PS_RUN(plant_erg_with_the_model);
    PS_RUN(status_fields);
    PS_RUN(inactive_for_other_models);
    return ps_test_summary("test_run_trainer");
}
