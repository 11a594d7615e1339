/* test_erg.c - the trainer control laws (pedalsim/trainer_ctl.h) in closed
 * loop with the trainer plant, the trainer model and the long-session rider,
 * in-process (tests/trainer_loop.h), before any CAN: ERG step 200 -> 400 W
 * at 90 rpm (settle time, overshoot, no sustained oscillation), a cadence
 * drop to 50 rpm at 400 W (the low-cadence guard engages, no stall), a load
 * beyond the rider (the spiral of death without protection, the stall
 * release with it), SIM grade 0 -> 8 % against an independent calculation,
 * RESISTANCE / TORQUE, and bad commands. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "ps_test.h"
#include "trainer_loop.h"

static tl_loop L;

/* Settle time after t_step: from t_step to the end of the last revolution
 * outside +-tol of target (so every later revolution is inside). */
static double settle_time(const tl_loop *l, double t_step, double target, double tol)
{
    double last_out = t_step;
    int i;
    for (i = 0; i < l->n_rev; i++) {
        if (l->rev_t[i] > t_step && fabs(l->rev_P[i] - target) > tol * target) {
            last_out = l->rev_t[i];
        }
    }
    return last_out - t_step;
}

static void erg_step_200_to_400(void)
{
    tl_stats s200, s400, cad;
    double settle, over;
    PS_CHECK_EQ_INT(tl_init(&L, 4.0), PS_OK);
    /* the start-up's cadence overshoot disturbs ERG for a while: the power
     * matching brings it back slowly (revolution means 204 W at 16-20 s,
     * 201.8 W at 20-24 s, 200.8 W at 24-28 s), so the step comes at 30 s */
    PS_CHECK_EQ_INT(tl_run_to(&L, 30.0), PS_OK);
    s200 = tl_rev_stats(&L, L.rev_P, 26.0, 30.0);
    L.cmd.erg_power_W = 400.0;
    PS_CHECK_EQ_INT(tl_run_to(&L, 50.0), PS_OK);
    s400 = tl_rev_stats(&L, L.rev_P, 40.0, 50.0);
    cad = tl_rev_stats(&L, L.rev_cad, 40.0, 50.0);
    settle = settle_time(&L, 30.0, 400.0, 0.05);
    over = (tl_rev_stats(&L, L.rev_P, 30.0, 50.0).max - 400.0) / 4.0;
    PS_CHECK_NEAR(s200.mean, 200.0, 4.0);
    PS_CHECK_NEAR(s400.mean, 400.0, 4.0);
    PS_CHECK(s400.min > 380.0 && s400.max < 420.0);
    PS_CHECK_LE(s400.sd, 4.0); /* no sustained oscillation */
    PS_CHECK_NEAR(cad.mean, 90.0, 2.0);
    PS_CHECK_LE(settle, 6.0);
    PS_CHECK_LE(over, 20.0);
    PS_INFO("200 W: %.1f W (sd %.2f); 400 W: %.1f W (sd %.2f, range %.1f..%.1f) at %.1f rpm",
            s200.mean, s200.sd, s400.mean, s400.sd, s400.min, s400.max, cad.mean);
    PS_INFO("step 200 -> 400 W (ramp %.0f W/s): settles within +-5 %% in %.2f s, overshoot "
            "%.1f %% (per-revolution crank power)",
            L.ep.ramp_W_s, settle, over);
}

static void erg_cadence_drop_guard(void)
{
    tl_stats p, c;
    double want;
    PS_CHECK_EQ_INT(tl_init(&L, 4.0), PS_OK);
    L.cmd.erg_power_W = 400.0;
    PS_CHECK_EQ_INT(tl_run_to(&L, 15.0), PS_OK);
    PS_CHECK(!L.bc.guard);
    L.tg.cadence_rpm = 50.0;
    PS_CHECK_EQ_INT(tl_run_to(&L, 40.0), PS_OK);
    p = tl_rev_stats(&L, L.rev_P, 30.0, 40.0);
    c = tl_rev_stats(&L, L.rev_cad, 30.0, 40.0);
    want = 400.0 * L.bc.cad_w / L.ep.guard_rpm; /* the documented guard rule */
    PS_CHECK(L.bc.guard && !L.released_seen);
    PS_CHECK_NEAR(c.mean, 50.0, 2.0);
    PS_CHECK_NEAR(p.mean, want, 0.02 * want);
    PS_CHECK_NEAR(ps_brake_ctl_erg_target_W(&L.bc), want, 1e-9);
    PS_CHECK(L.min_cadence_rpm > 40.0); /* no stall */
    PS_INFO("ERG 400 W, cadence 90 -> 50 rpm: %.1f rpm, %.1f W (guard: 400 x %.1f / %.0f = "
            "%.1f W), lowest cadence %.1f rpm, no release",
            c.mean, p.mean, L.bc.cad_w, L.ep.guard_rpm, want, L.min_cadence_rpm);
}

static void erg_beyond_the_rider(void)
{
    tl_stats c;
    double t_rel = -1.0;
    /* without protection: the spiral of death, down to a stall */
    PS_CHECK_EQ_INT(tl_init(&L, 4.0), PS_OK);
    L.cmd.erg_power_W = 1000.0;
    PS_CHECK_EQ_INT(tl_run_to(&L, 12.0), PS_OK);
    L.ep.guard_rpm = 0.0;
    L.ep.stall_rpm = 0.0;
    L.ep.resume_rpm = 0.0;
    L.rp.start_effort = 0.2; /* continue at the effort in use */
    PS_CHECK_EQ_INT(tl_reconfigure(&L), PS_OK);
    L.tg.effort_max = 0.2; /* a tired rider: the ceiling cannot give 1000 W */
    PS_CHECK_EQ_INT(tl_run_to(&L, 30.0), PS_OK);
    /* Stalled: below the guard's own stall threshold (20 rpm). Not 0: the
     * eddy-current limit falls to 0 with speed, so a weak rider creeps on. */
    PS_CHECK(L.out.cadence_rpm < 20.0);
    PS_CHECK(L.rider.limited);
    PS_INFO("no protection, ceiling 0.2 at ERG 1000 W: cadence %.1f rpm after 18 s (stalled), "
            "rider limited=%d",
            L.out.cadence_rpm, L.rider.limited);

    /* with the default protection: guard, then release, then recovery */
    PS_CHECK_EQ_INT(tl_init(&L, 4.0), PS_OK);
    L.cmd.erg_power_W = 1000.0;
    PS_CHECK_EQ_INT(tl_run_to(&L, 12.0), PS_OK);
    L.tg.effort_max = 0.2;
    while (L.rc == PS_OK && L.t < 40.0) {
        (void)tl_step(&L);
        if (t_rel < 0.0 && ps_brake_ctl_released(&L.bc)) {
            t_rel = L.t;
            PS_CHECK(L.bc.torque_Nm == 0.0);
        }
    }
    PS_CHECK_EQ_INT(L.rc, PS_OK);
    PS_CHECK(L.guard_seen);
    c = tl_rev_stats(&L, L.rev_cad, 35.0, 40.0);
    if (t_rel >= 0.0) {
        PS_INFO("with protection: guard, then stall release at t = %.2f s; cadence %.1f rpm "
                "at 35..40 s, ERG asks %.1f W",
                t_rel, c.mean, ps_brake_ctl_erg_target_W(&L.bc));
    } else {
        PS_INFO("with protection: the guard alone held the rider: cadence %.1f rpm at "
                "35..40 s, ERG asks %.1f W",
                c.mean, ps_brake_ctl_erg_target_W(&L.bc));
    }
    PS_CHECK(c.n > 0 && c.mean > L.ep.stall_rpm); /* the rider keeps pedalling */
}

/* Independent calculation: road power at the revolution's mean speed,
 * divided by the drive efficiency, plus the flywheel bearing. */
static double crank_power_expected(const tl_loop *l, double grade, double v)
{
    const double beta = atan(grade);
    const double m = l->cmd.road.mass_kg, g = l->p.gravity_m_s2;
    const double w = v / l->tp.trainer_wheel_radius_m;
    const double road = v * (0.5 * l->cmd.road.cda_rho_kg_m * v * v +
                             m * g * (l->cmd.road.crr * cos(beta) + sin(beta)));
    const double bearing = l->p.trainer_coulomb_Nm * w + l->p.trainer_viscous_Nms * w * w;
    return (road + bearing) / l->p.drive_efficiency;
}

static void sim_grade_0_to_8(void)
{
    tl_stats p0, p8, v0, v8, c0, c8, pb8;
    double e0, e8, e_lo = 1e9, e_hi = -1e9;
    PS_CHECK_EQ_INT(tl_init(&L, 2.0), PS_OK); /* a climbing gear */
    L.cmd.mode = PS_BRAKE_SIM;
    L.cmd.road.mass_kg = 86.2 + 6.8;
    L.tg.effort_max = 0.45;
    /* 93 kg of road inertia: steady from ~15 s; the effort every step */
    PS_CHECK_EQ_INT(tl_run_to(&L, 16.0), PS_OK);
    while (L.rc == PS_OK && L.t < 20.0) {
        (void)tl_step(&L);
        e_lo = fmin(e_lo, L.rider.effort);
        e_hi = fmax(e_hi, L.rider.effort);
    }
    L.cmd.road.grade = 0.08;
    PS_CHECK_EQ_INT(tl_run_to(&L, 50.0), PS_OK);
    p0 = tl_rev_stats(&L, L.rev_P, 16.0, 20.0);
    v0 = tl_rev_stats(&L, L.rev_v, 16.0, 20.0);
    c0 = tl_rev_stats(&L, L.rev_cad, 16.0, 20.0);
    p8 = tl_rev_stats(&L, L.rev_P, 45.0, 50.0);
    v8 = tl_rev_stats(&L, L.rev_v, 45.0, 50.0);
    c8 = tl_rev_stats(&L, L.rev_cad, 45.0, 50.0);
    pb8 = tl_rev_stats(&L, L.rev_Pb, 45.0, 50.0);
    e0 = crank_power_expected(&L, 0.0, v0.mean);
    e8 = crank_power_expected(&L, 0.08, v8.mean);
    PS_CHECK(v8.mean < v0.mean && c8.mean < c0.mean && p8.mean > p0.mean);
    PS_CHECK_NEAR(c0.mean, 90.0, 2.0);
    PS_CHECK_NEAR(p0.mean, e0, 0.03 * e0);
    /* the low-power rider does not pump within the stroke: a controller on
     * the raw cadence swung 0.05..0.42 every stroke; on the half-revolution
     * mean what is left comes from the table's left/right differences
     * (0.079 with the ergometer table of 92.5 m, 0.087 with that of 93.6 m;
     * 0.072 with the flywheel-only axle inertia: 0.080..0.152) */
    PS_CHECK_LE(e_hi - e_lo, 0.10);
    PS_INFO("SIM 0 %%: effort %.3f..%.3f over 16..20 s (every step)", e_lo, e_hi);
    PS_CHECK_NEAR(p8.mean, e8, 0.02 * e8);
    PS_CHECK_NEAR(pb8.mean, ps_road_power_W(&L.cmd.road, v8.mean), 0.02 * pb8.mean);
    PS_INFO("SIM 0 %%: %.2f m/s, %.1f rpm, %.1f W (formula %.1f W); 8 %%: %.2f m/s, %.1f rpm, "
            "%.1f W (formula %.1f W), brake %.1f W (road %.1f W)",
            v0.mean, c0.mean, p0.mean, e0, v8.mean, c8.mean, p8.mean, e8, pb8.mean,
            ps_road_power_W(&L.cmd.road, v8.mean));
}

static void resistance_and_torque(void)
{
    int k;
    PS_CHECK_EQ_INT(tl_init(&L, 4.0), PS_OK);
    L.cmd.mode = PS_BRAKE_RESISTANCE;
    L.cmd.resistance_pct = 15.0;
    L.tg.cadence_rpm = 0.0;
    L.tg.effort_max = 0.7;
    PS_CHECK_EQ_INT(tl_run_to(&L, 10.0), PS_OK);
    PS_CHECK_NEAR(L.bc.torque_Nm, 0.15 * L.tp.trainer_brake_max_Nm, 1e-9);
    PS_CHECK_NEAR(L.tr.torque_Nm, 0.15 * L.tp.trainer_brake_max_Nm, 1e-6);
    L.cmd.mode = PS_BRAKE_TORQUE;
    L.cmd.torque_Nm = 5.0;
    for (k = 0; k < 1000; k++) {
        (void)tl_step(&L);
    }
    PS_CHECK_EQ_INT(L.rc, PS_OK);
    PS_CHECK(L.bc.torque_Nm == 5.0);
    PS_CHECK_NEAR(L.tr.torque_Nm, 5.0, 1e-6);
    PS_INFO("RESISTANCE 15 %% -> %.2f N*m; TORQUE 5 N*m -> %.6f N*m 1 s later (%.1f rpm)",
            0.15 * L.tp.trainer_brake_max_Nm, L.tr.torque_Nm, L.out.cadence_rpm);
    L.cmd.mode = PS_BRAKE_OFF;
    (void)tl_step(&L);
    PS_CHECK(L.bc.torque_Nm == 0.0);
    PS_CHECK_NEAR(L.tr.torque_Nm, 5.0 * exp(-L.dt / L.tp.trainer_brake_tau_s), 1e-6);
}

static void bad_commands(void)
{
    ps_brake_ctl c;
    ps_brake_cmd cmd;
    ps_brake_meas m;
    ps_trainer_params tp;
    ps_erg_params ep;
    ps_params p;
    double t = 1.0;
    ps_params_default(&p);
    ps_trainer_params_default(&tp);
    ps_erg_params_default(&ep);
    PS_CHECK_EQ_INT(ps_brake_ctl_init(&c, &tp, &ep, 2.4), PS_OK);
    memset(&cmd, 0, sizeof cmd);
    memset(&m, 0, sizeof m);
    ps_road_from_params(&cmd.road, &tp, &p);
    m.dt_s = 0.01;
    m.flywheel_rad_s = 30.0;
    m.cadence_rpm = 90.0;
    cmd.mode = 7;
    PS_CHECK_EQ_INT(ps_brake_ctl_step(&c, &cmd, &m, &t), PS_ERR_ARG);
    PS_CHECK(t == 0.0);
    cmd.mode = PS_BRAKE_ERG;
    cmd.erg_power_W = 4000.25;
    PS_CHECK_EQ_INT(ps_brake_ctl_step(&c, &cmd, &m, &t), PS_ERR_RANGE);
    cmd.erg_power_W = NAN;
    PS_CHECK_EQ_INT(ps_brake_ctl_step(&c, &cmd, &m, &t), PS_ERR_RANGE);
    cmd.erg_power_W = 200.0;
    m.dt_s = 0.0;
    PS_CHECK_EQ_INT(ps_brake_ctl_step(&c, &cmd, &m, &t), PS_ERR_RANGE);
    m.dt_s = 0.01;
    PS_CHECK(c.last_mode == PS_BRAKE_OFF); /* nothing changed */
    cmd.mode = PS_BRAKE_SIM;
    cmd.road.grade = 3.0;
    PS_CHECK_EQ_INT(ps_brake_ctl_step(&c, &cmd, &m, &t), PS_ERR_RANGE);
    cmd.road.grade = 0.0;
    cmd.mode = PS_BRAKE_TORQUE;
    cmd.torque_Nm = -1.0;
    PS_CHECK_EQ_INT(ps_brake_ctl_step(&c, &cmd, &m, &t), PS_ERR_RANGE);
    cmd.mode = PS_BRAKE_RESISTANCE;
    cmd.resistance_pct = 101.0;
    PS_CHECK_EQ_INT(ps_brake_ctl_step(&c, &cmd, &m, &t), PS_ERR_RANGE);
    PS_CHECK_EQ_INT(ps_brake_ctl_step(NULL, &cmd, &m, &t), PS_ERR_ARG);
    PS_CHECK_EQ_INT(ps_brake_ctl_step(&c, &cmd, &m, NULL), PS_ERR_ARG);
    /* a NaN measurement is read as 0, never propagated */
    cmd.mode = PS_BRAKE_ERG;
    m.flywheel_rad_s = NAN;
    m.cadence_rpm = NAN;
    m.limit_Nm = NAN;
    PS_CHECK_EQ_INT(ps_brake_ctl_step(&c, &cmd, &m, &t), PS_OK);
    PS_CHECK(isfinite(t) && t >= 0.0 && t <= tp.trainer_brake_max_Nm);
    /* parameter checks */
    ep.stall_rpm = 80.0; /* above the guard */
    PS_CHECK_EQ_INT(ps_erg_params_check(&ep), PS_ERR_RANGE);
    ps_erg_params_default(&ep);
    ep.ki_1_s = INFINITY;
    PS_CHECK_EQ_INT(ps_erg_params_check(&ep), PS_ERR_NONFINITE);
    PS_CHECK_EQ_INT(ps_brake_ctl_init(&c, &tp, &ep, 2.4), PS_ERR_NONFINITE);
    ps_erg_params_default(&ep);
    PS_CHECK_EQ_INT(ps_brake_ctl_init(&c, &tp, &ep, -1.0), PS_ERR_RANGE);
}

/* A controller on the defaults with cmd in mode and meas at 90 rpm, 30 rad/s,
 * 1-ms steps. */
static void meas_setup(ps_brake_ctl *c, ps_brake_cmd *cmd, ps_brake_meas *m, int mode)
{
    ps_trainer_params tp;
    ps_erg_params ep;
    ps_params p;
    ps_params_default(&p);
    ps_trainer_params_default(&tp);
    ps_erg_params_default(&ep);
    PS_CHECK_EQ_INT(ps_brake_ctl_init(c, &tp, &ep, 2.4), PS_OK);
    memset(cmd, 0, sizeof *cmd);
    memset(m, 0, sizeof *m);
    ps_road_from_params(&cmd->road, &tp, &p);
    cmd->mode = mode;
    cmd->erg_power_W = 200.0;
    m->dt_s = 1e-3;
    m->flywheel_rad_s = 30.0;
    m->cadence_rpm = 90.0;
}

/* As meas_setup in SIM, with 10-ms steps at 37.7 rad/s and one new
 * revolution of rev_power_W in rev_time_s. */
static void seed_setup(ps_brake_ctl *c, ps_brake_cmd *cmd, ps_brake_meas *m, double rev_power_W,
                       double rev_time_s)
{
    meas_setup(c, cmd, m, PS_BRAKE_SIM);
    cmd->erg_power_W = 0.0;
    m->dt_s = 0.01;
    m->flywheel_rad_s = 37.7;
    m->rev_new = 1;
    m->rev_power_W = rev_power_W;
    m->rev_time_s = rev_time_s;
}

static void erg_starts_from_measured_power(void)
{
    ps_brake_ctl c;
    ps_brake_cmd cmd;
    ps_brake_meas m;
    double t;
    seed_setup(&c, &cmd, &m, 250.0, 0.667);
    PS_CHECK_EQ_INT(ps_brake_ctl_step(&c, &cmd, &m, &t), PS_OK);
    m.rev_new = 0;
    cmd.mode = PS_BRAKE_ERG;
    cmd.erg_power_W = 400.0;
    PS_CHECK_EQ_INT(ps_brake_ctl_step(&c, &cmd, &m, &t), PS_OK);
    /* the ramp continues from 250 W, one step of 200 W/s x 10 ms */
    PS_CHECK_NEAR(c.eff_W, 252.0, 1e-9);
    PS_CHECK_NEAR(t, 252.0 / 37.7, 1e-9);
}

/* An implausible revolution power (13 MW: one revolution in 1/1024 s at
 * 2031 N*m, which the DBC's ranges allow) must not seed the ERG ramp: the
 * seed is clamped to the ERG range, so the ramp starts at PS_ERG_MAX_W. */
static void erg_seed_clamped(void)
{
    ps_brake_ctl c;
    ps_brake_cmd cmd;
    ps_brake_meas m;
    ps_trainer_params tp;
    ps_erg_params ep;
    double t;
    ps_trainer_params_default(&tp);
    ps_erg_params_default(&ep);
    seed_setup(&c, &cmd, &m, 2.0 * M_PI * 2031.0 * 1024.0, 1.0 / 1024.0);
    cmd.mode = PS_BRAKE_ERG;
    cmd.erg_power_W = 200.0;
    PS_CHECK_EQ_INT(ps_brake_ctl_step(&c, &cmd, &m, &t), PS_OK);
    /* one ramp step of 200 W/s x 10 ms down from the clamped seed */
    PS_CHECK_NEAR(c.eff_W, PS_ERG_MAX_W - 2.0, 1e-9);
    PS_CHECK(ps_brake_ctl_erg_target_W(&c) <= PS_ERG_MAX_W);
    PS_INFO("revolution power %.0f W: the ERG ramp is at %.0f W after one 10-ms step",
            m.rev_power_W, c.eff_W);
    /* a NaN power is no seed at all */
    PS_CHECK_EQ_INT(ps_brake_ctl_init(&c, &tp, &ep, 2.4), PS_OK);
    m.rev_power_W = NAN;
    PS_CHECK_EQ_INT(ps_brake_ctl_step(&c, &cmd, &m, &t), PS_OK);
    PS_CHECK_NEAR(c.eff_W, 2.0, 1e-9);
}

/* One refused measurement: PS_ERR_RANGE, torque 0, the controller byte for
 * byte as before. */
static int refused_unchanged(ps_brake_ctl *c, const ps_brake_cmd *cmd, const ps_brake_meas *m)
{
    ps_brake_ctl before;
    double t = 1.0;
    int rc;
    memcpy(&before, c, sizeof before);
    rc = ps_brake_ctl_step(c, cmd, m, &t);
    return rc == PS_ERR_RANGE && t == 0.0 && memcmp(&before, c, sizeof before) == 0;
}

/* Finite extreme readings used to poison the filters for good: ERG's w_f
 * became NaN after 1.7e308 then -1.7e308 (brake maximum, 60 N*m, for the
 * rest of the session), SIM's accel_f inf then NaN after one dt of
 * 4.9e-324 s (0 N*m forever, across mode changes). Now refused, and the
 * controllers carry on exactly as one that never saw them. */
static void extreme_measurements_refused(void)
{
    ps_brake_ctl c, ref;
    ps_brake_cmd cmd;
    ps_brake_meas m, bad;
    double t = 0.0, tr = 0.0;
    int k, ok = 1, same = 1, mode;
    for (mode = PS_BRAKE_ERG; mode <= PS_BRAKE_SIM; mode++) {
        meas_setup(&c, &cmd, &m, mode);
        meas_setup(&ref, &cmd, &m, mode);
        for (k = 0; k < 3000; k++) {
            m.flywheel_rad_s = 30.0 + 0.5 * sin(0.01 * k);
            ok = ok && ps_brake_ctl_step(&c, &cmd, &m, &t) == PS_OK;
            ok = ok && ps_brake_ctl_step(&ref, &cmd, &m, &tr) == PS_OK;
            if (k == 1000) {
                bad = m;
                bad.flywheel_rad_s = 1.7e308;
                PS_CHECK(refused_unchanged(&c, &cmd, &bad));
                bad.flywheel_rad_s = -1.7e308;
                PS_CHECK(refused_unchanged(&c, &cmd, &bad));
                bad.flywheel_rad_s = INFINITY;
                PS_CHECK(refused_unchanged(&c, &cmd, &bad));
                bad.flywheel_rad_s = 1.0001e4;
                PS_CHECK(refused_unchanged(&c, &cmd, &bad));
                bad = m;
                bad.cadence_rpm = -1e300;
                PS_CHECK(refused_unchanged(&c, &cmd, &bad));
                bad = m;
                bad.dt_s = 4.9e-324;
                PS_CHECK(refused_unchanged(&c, &cmd, &bad));
                bad.dt_s = 0.9e-6;
                PS_CHECK(refused_unchanged(&c, &cmd, &bad));
                bad.dt_s = NAN;
                PS_CHECK(refused_unchanged(&c, &cmd, &bad));
                bad = m;
                bad.rev_new = 1;
                bad.rev_time_s = 0.6;
                bad.rev_power_W = -1.0000001e8;
                PS_CHECK(refused_unchanged(&c, &cmd, &bad));
            }
            same = same && t == tr;
        }
        PS_CHECK(ok && same);
        PS_CHECK(isfinite(c.w_f) && isfinite(c.accel_f) && isfinite(c.i_W));
        PS_INFO("%s: %.4f N*m after 9 refused readings (reference %.4f)",
                mode == PS_BRAKE_ERG ? "ERG 200 W" : "SIM flat", t, tr);
        if (mode == PS_BRAKE_ERG) {
            PS_CHECK_NEAR(t, 200.0 / 30.0, 0.1);
        } else {
            PS_CHECK(t > 0.0);
        }
    }
    /* range limits themselves are accepted; NaN still reads as 0 */
    meas_setup(&c, &cmd, &m, PS_BRAKE_SIM);
    m.dt_s = PS_BRAKE_MIN_DT_S;
    m.flywheel_rad_s = PS_BRAKE_MAX_FLYWHEEL_RAD_S;
    m.cadence_rpm = -PS_BRAKE_MAX_CADENCE_RPM;
    PS_CHECK_EQ_INT(ps_brake_ctl_step(&c, &cmd, &m, &t), PS_OK);
    m.flywheel_rad_s = -PS_BRAKE_MAX_FLYWHEEL_RAD_S;
    PS_CHECK_EQ_INT(ps_brake_ctl_step(&c, &cmd, &m, &t), PS_OK);
    PS_CHECK(isfinite(c.accel_f));
    m.flywheel_rad_s = NAN;
    m.dt_s = PS_BRAKE_MAX_DT_S;
    PS_CHECK_EQ_INT(ps_brake_ctl_step(&c, &cmd, &m, &t), PS_OK);
    PS_CHECK(isfinite(c.accel_f) && isfinite(t));
    PS_INFO("extreme accepted readings: accel_f %.3g rad/s^2, finite", c.accel_f);
}

/* rev_time_s = +inf passed the old "> 0" test: with a 0 W target (i_max 0)
 * ki * 0 * inf made the integrator NaN for good (then 0 N*m at 200 W). */
/* The revolution meter over steps of 1 ms at 360 deg/s and 100 W, with
 * steps it cannot use among them (a non-finite or non-positive dt, a NaN
 * angle or power): they add nothing, so every revolution reads 100 W over
 * 1 s (a NaN dt made every later revolution NaN; a negative one shrank
 * the revolution's time and raised its power). */
static void rev_meter_skips_bad_steps(void)
{
    ps_rev_meter m;
    const double bad_dt[4] = {0.0, -1e-3, NAN, INFINITY};
    int k, revs = 0;
    double angle = 0.25;
    ps_rev_meter_reset(&m);
    for (k = 1; k <= 3500; k++) {
        angle += 2.0 * M_PI * 1e-3;
        if (k % 97 == 0) {
            PS_CHECK_EQ_INT(ps_rev_meter_add(&m, angle, 100.0, bad_dt[(k / 97) % 4]), 0);
            PS_CHECK_EQ_INT(ps_rev_meter_add(&m, NAN, 100.0, 1e-3), 0);
            PS_CHECK_EQ_INT(ps_rev_meter_add(&m, angle, NAN, 1e-3), 0);
        }
        if (ps_rev_meter_add(&m, angle, 100.0, 1e-3)) {
            PS_CHECK_NEAR(m.rev_power_W, 100.0, 1e-9);
            PS_CHECK_NEAR(m.rev_time_s, 1.0, 1e-9);
            revs++;
        }
    }
    PS_CHECK_EQ_INT(revs, 2); /* 3.5 revolutions: a partial first, then 2 whole */
    PS_CHECK_EQ_INT(ps_rev_meter_add(NULL, angle, 100.0, 1e-3), 0);
}

/* Finite steps whose work or time would overflow the revolution's sums
 * are skipped like non-finite ones: a reported revolution always has a
 * finite power and time (two steps of 1e308 W x 1 s reported +inf W). */
static void rev_meter_sums_stay_finite(void)
{
    ps_rev_meter m;
    int k, revs = 0;
    double angle = 0.25;
    ps_rev_meter_reset(&m);
    for (k = 1; k <= 3500; k++) {
        angle += 2.0 * M_PI * 1e-3;
        if (k == 1500) {
            PS_CHECK_EQ_INT(ps_rev_meter_add(&m, angle, 1e308, 1.0), 0);
            PS_CHECK_EQ_INT(ps_rev_meter_add(&m, angle, 1e308, 1.0), 0);
            PS_CHECK_EQ_INT(ps_rev_meter_add(&m, angle, -1e308, 1.0), 0);
            PS_CHECK_EQ_INT(ps_rev_meter_add(&m, angle, 0.0, 1.7e308), 0);
            PS_CHECK_EQ_INT(ps_rev_meter_add(&m, angle, 0.0, 1.7e308), 0);
            PS_CHECK(isfinite(m.work_J) && isfinite(m.time_s));
        }
        if (ps_rev_meter_add(&m, angle, 100.0, 1e-3)) {
            PS_CHECK(isfinite(m.rev_power_W) && isfinite(m.rev_time_s));
            revs++;
        }
    }
    PS_CHECK_EQ_INT(revs, 2);
}

static void erg_revolution_must_be_in_range(void)
{
    ps_brake_ctl c;
    ps_brake_cmd cmd;
    ps_brake_meas m, bad;
    double t = 0.0;
    int k, ok = 1;
    meas_setup(&c, &cmd, &m, PS_BRAKE_ERG);
    cmd.erg_power_W = 0.0;
    PS_CHECK_EQ_INT(ps_brake_ctl_step(&c, &cmd, &m, &t), PS_OK);
    bad = m;
    bad.rev_new = 1;
    bad.rev_power_W = 0.0;
    bad.rev_time_s = INFINITY;
    PS_CHECK(refused_unchanged(&c, &cmd, &bad));
    bad.rev_time_s = 0.0;
    PS_CHECK(refused_unchanged(&c, &cmd, &bad));
    bad.rev_time_s = 2e6;
    PS_CHECK(refused_unchanged(&c, &cmd, &bad));
    bad.rev_time_s = 0.7;
    bad.rev_power_W = -INFINITY;
    PS_CHECK(refused_unchanged(&c, &cmd, &bad));
    bad.rev_power_W = 0.0;
    bad.rev_time_s = NAN; /* missing: the revolution is ignored */
    PS_CHECK_EQ_INT(ps_brake_ctl_step(&c, &cmd, &bad, &t), PS_OK);
    cmd.erg_power_W = 200.0;
    for (k = 0; k < 2000; k++) {
        m.rev_new = k % 667 == 666;
        m.rev_power_W = 190.0;
        m.rev_time_s = 0.667;
        ok = ok && ps_brake_ctl_step(&c, &cmd, &m, &t) == PS_OK;
    }
    PS_CHECK(ok);
    PS_CHECK(isfinite(c.i_W));
    PS_CHECK_NEAR(t, (200.0 + c.i_W) / 30.0, 1e-9);
    PS_CHECK(t > 6.0);
    PS_INFO("after the refused revolution: %.4f N*m at 200 W, integrator %.3f W", t, c.i_W);
}

/* An ERG controller with tuning ep at cadence rpm and flywheel speed w,
 * steps of dt, target 200 W. */
static void erg_setup(ps_brake_ctl *c, ps_brake_cmd *cmd, ps_brake_meas *m,
                      const ps_erg_params *ep, double rpm, double w, double dt)
{
    ps_trainer_params tp;
    ps_trainer_params_default(&tp);
    PS_CHECK_EQ_INT(ps_brake_ctl_init(c, &tp, ep, 2.4), PS_OK);
    memset(cmd, 0, sizeof *cmd);
    memset(m, 0, sizeof *m);
    cmd->mode = PS_BRAKE_ERG;
    cmd->erg_power_W = 200.0;
    m->dt_s = dt;
    m->cadence_rpm = rpm;
    m->flywheel_rad_s = w;
}

/* One call with (rev_new) a revolution of power rev_W lasting rev_s. */
static double erg_call(ps_brake_ctl *c, const ps_brake_cmd *cmd, ps_brake_meas *m, int rev_new,
                       double rev_W, double rev_s)
{
    double t = -1.0;
    m->rev_new = rev_new;
    m->rev_power_W = rev_W;
    m->rev_time_s = rev_s;
    PS_CHECK_EQ_INT(ps_brake_ctl_step(c, cmd, m, &t), PS_OK);
    return t;
}

/* The ERG law of trainer_ctl.h rule by rule, open loop, against the
 * formulas written out here: the filters (backward-Euler low-passes from
 * the first reading), the torque (P / max(w_f, omega_min)), the
 * power-matching integrator (ki e T_rev per revolution, the error and I
 * bounded by i_max_frac * P_use - the guarded power -, frozen while
 * ramping and while saturated in the error's direction), the proportional
 * term, and the stall timer / release / resume. */
static void erg_law_step_by_step(void)
{
    ps_brake_ctl c;
    ps_brake_cmd cmd;
    ps_brake_meas m;
    ps_erg_params ep;
    double t, i_ref;
    int k, n_rel = -1, n_res = -1;
    ps_erg_params_default(&ep);
    ep.ramp_W_s = 0.0;
    /* filters: the first reading, then y += (x - y) dt / (tau + dt) */
    erg_setup(&c, &cmd, &m, &ep, 90.0, 30.0, 1e-3);
    (void)erg_call(&c, &cmd, &m, 0, 0.0, 0.0);
    PS_CHECK(c.cad_f == 90.0 && c.w_f == 30.0);
    m.cadence_rpm = 70.0;
    m.flywheel_rad_s = 20.0;
    for (k = 0; k < 200; k++) {
        t = erg_call(&c, &cmd, &m, 0, 0.0, 0.0);
    }
    PS_CHECK_NEAR(c.cad_f, 70.0 + 20.0 * pow(ep.cadence_tau_s / (ep.cadence_tau_s + 1e-3), 200.0),
                  1e-9);
    PS_CHECK_NEAR(c.w_f, 20.0 + 10.0 * pow(ep.speed_tau_s / (ep.speed_tau_s + 1e-3), 200.0),
                  1e-9);
    PS_CHECK_NEAR(t, 200.0 / c.w_f, 1e-12);

    /* the flywheel-speed floor omega_min */
    ep.omega_min_rad_s = 5.0;
    erg_setup(&c, &cmd, &m, &ep, 90.0, 2.0, 1e-3);
    PS_CHECK_NEAR(erg_call(&c, &cmd, &m, 0, 0.0, 0.0), 200.0 / 5.0, 1e-12);
    ps_erg_params_default(&ep);
    ep.ramp_W_s = 0.0;

    /* the integrator: ki e T_rev per revolution, e = 10 W, T_rev 0.5 s */
    erg_setup(&c, &cmd, &m, &ep, 90.0, 30.0, 1e-3);
    i_ref = 0.0;
    for (k = 0; k < 3; k++) {
        t = erg_call(&c, &cmd, &m, 1, 190.0, 0.5);
        i_ref += ep.ki_1_s * 10.0 * 0.5;
    }
    PS_CHECK_NEAR(c.i_W, i_ref, 1e-12);
    PS_CHECK_NEAR(t, (200.0 + i_ref) / 30.0, 1e-12);
    /* with the guard on (45 rpm < 60): P_use = 150 W, e = 100 W bounded
     * by 0.2 * 150 = 30 W, and I by 30 W */
    erg_setup(&c, &cmd, &m, &ep, 45.0, 30.0, 1e-3);
    t = erg_call(&c, &cmd, &m, 1, 50.0, 0.5);
    PS_CHECK_NEAR(c.use_W, 150.0, 1e-12);
    PS_CHECK_NEAR(c.i_W, ep.ki_1_s * 30.0 * 0.5, 1e-12);
    for (k = 0; k < 30; k++) {
        t = erg_call(&c, &cmd, &m, 1, 50.0, 0.5);
    }
    PS_CHECK_NEAR(c.i_W, 30.0, 1e-12);
    PS_CHECK_NEAR(t, 180.0 / 30.0, 1e-12);
    /* frozen while the target ramps */
    ep.ramp_W_s = 200.0;
    erg_setup(&c, &cmd, &m, &ep, 90.0, 30.0, 1e-3);
    (void)erg_call(&c, &cmd, &m, 0, 0.0, 0.0);
    PS_CHECK(c.eff_W < 200.0);
    (void)erg_call(&c, &cmd, &m, 1, 190.0, 0.5);
    PS_CHECK(c.i_W == 0.0 && c.e_W != 0.0);
    ep.ramp_W_s = 0.0;
    /* frozen while the torque is saturated in the error's direction: at a
     * 5 N*m limit (200 W / 30 rad/s = 6.7 N*m asked) a positive error is
     * not integrated, a negative one is */
    erg_setup(&c, &cmd, &m, &ep, 90.0, 30.0, 1e-3);
    m.limit_Nm = 5.0;
    PS_CHECK(erg_call(&c, &cmd, &m, 0, 0.0, 0.0) == 5.0 && c.sat_hi);
    (void)erg_call(&c, &cmd, &m, 1, 190.0, 0.5);
    PS_CHECK(c.i_W == 0.0);
    (void)erg_call(&c, &cmd, &m, 1, 210.0, 0.5);
    PS_CHECK_NEAR(c.i_W, -ep.ki_1_s * 10.0 * 0.5, 1e-12);
    m.limit_Nm = 0.0;
    /* the proportional term, and saturation at 0 torque: kp 2, 100 W
     * asked, 300 W measured: the first revolution integrates -20 W (the
     * bound) and drives the torque to 0, the next one is frozen */
    ep.kp = 2.0;
    erg_setup(&c, &cmd, &m, &ep, 90.0, 30.0, 1e-3);
    t = erg_call(&c, &cmd, &m, 1, 190.0, 0.5);
    PS_CHECK_NEAR(t, (200.0 + ep.ki_1_s * 10.0 * 0.5 + 2.0 * 10.0) / 30.0, 1e-12);
    erg_setup(&c, &cmd, &m, &ep, 90.0, 30.0, 1e-3);
    cmd.erg_power_W = 100.0;
    t = erg_call(&c, &cmd, &m, 1, 300.0, 0.5);
    PS_CHECK(t == 0.0 && c.sat_lo);
    PS_CHECK_NEAR(c.i_W, -ep.ki_1_s * 20.0 * 0.5, 1e-12);
    (void)erg_call(&c, &cmd, &m, 1, 300.0, 0.5);
    PS_CHECK_NEAR(c.i_W, -ep.ki_1_s * 20.0 * 0.5, 1e-12);
    ps_erg_params_default(&ep);

    /* stall: 10 rpm (< 20) for stall_s = 2 s at 10-ms calls releases the
     * brake; 35 rpm then resumes when c_f = 35 - 25 (0.3 / 0.31)^n reaches
     * 30 rpm: n = 50 */
    erg_setup(&c, &cmd, &m, &ep, 10.0, 3.0, 0.01);
    for (k = 1; k <= 300 && n_rel < 0; k++) {
        t = erg_call(&c, &cmd, &m, 0, 0.0, 0.0);
        if (c.released) {
            n_rel = k;
            PS_CHECK(t == 0.0);
        }
    }
    m.cadence_rpm = 35.0;
    for (k = 1; k <= 100 && n_res < 0; k++) {
        (void)erg_call(&c, &cmd, &m, 0, 0.0, 0.0);
        if (!c.released) {
            n_res = k;
        }
    }
    PS_INFO("stall at 10 rpm: released at call %d (%.2f s); at 35 rpm resumed at call %d "
            "(c_f %.3f rpm)", n_rel, 0.01 * n_rel, n_res, c.cad_f);
    PS_CHECK(n_rel >= 199 && n_rel <= 201);
    PS_CHECK_EQ_INT(n_res, 50);
}

int main(void)
{
    PS_RUN(erg_law_step_by_step);
    PS_RUN(erg_step_200_to_400);
    PS_RUN(erg_cadence_drop_guard);
    PS_RUN(erg_beyond_the_rider);
    PS_RUN(sim_grade_0_to_8);
    PS_RUN(resistance_and_torque);
    PS_RUN(bad_commands);
    PS_RUN(erg_starts_from_measured_power);
    PS_RUN(erg_seed_clamped);
    PS_RUN(extreme_measurements_refused);
    PS_RUN(erg_revolution_must_be_in_range);
    PS_RUN(rev_meter_skips_bad_steps);
    PS_RUN(rev_meter_sums_stay_finite);
    return ps_test_summary("test_erg");
}
