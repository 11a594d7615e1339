/* test_rider.c - the long-session rider (pedalsim/rider.h) on the trainer
 * model: holds a cadence from a standing start against a constant brake,
 * follows a cadence change, holds a power, saturates without windup when
 * the target is out of reach, and rejects bad targets; the control law
 * step by step against its formulas with synthetic outputs (a crank at
 * constant speed): PI, low-pass, reference slew, bumpless mode switch,
 * per-revolution power integral, `limited`, the ceiling sitting exactly at
 * effort_max for a small steady error, a pattern out of its contract. */
#include <math.h>

#include "pedalsim/excitation.h"
#include "pedalsim/table.h"
#include "ps_test.h"
#include "trainer_loop.h"

static tl_loop L;

static void constant_torque(tl_loop *l, double nm)
{
    l->cmd.mode = PS_BRAKE_TORQUE;
    l->cmd.torque_Nm = nm;
}

static void holds_cadence(void)
{
    tl_stats c, e;
    double t90 = -1.0, peak = 0.0, e_lo = 1e9, e_hi = -1e9;
    PS_CHECK_EQ_INT(tl_init(&L, 4.0), PS_OK);
    constant_torque(&L, 10.0); /* ~400 W at 90 rpm */
    while (L.rc == PS_OK && L.t < 30.0) {
        (void)tl_step(&L);
        if (t90 < 0.0 && L.rider.cad_f >= 88.0) {
            t90 = L.t;
        }
        if (L.rider.cad_f > peak) {
            peak = L.rider.cad_f;
        }
        if (L.t >= 20.0) { /* every step: no effort swing within the stroke */
            e_lo = fmin(e_lo, L.rider.effort);
            e_hi = fmax(e_hi, L.rider.effort);
        }
    }
    PS_CHECK_EQ_INT(L.rc, PS_OK);
    c = tl_rev_stats(&L, L.rev_cad, 20.0, 30.0);
    e = tl_rev_stats(&L, L.rev_eff, 20.0, 30.0);
    PS_CHECK_NEAR(c.mean, 90.0, 1.0);
    PS_CHECK_LE(c.sd, 0.5);
    PS_CHECK(t90 > 0.0 && t90 < 8.0);
    PS_CHECK_LE(peak, 97.0);
    PS_CHECK(e.mean > 0.3 && e.mean < 0.9 && !L.rider.limited);
    PS_CHECK_LE(e_hi - e_lo, 0.01);
    PS_INFO("standing start to 90 rpm against 10 N*m: 88 rpm at %.2f s, peak %.1f rpm; "
            "%.2f rpm (sd %.2f) at effort %.3f (every step in 20..30 s: %.4f..%.4f), %.0f W",
            t90, peak, c.mean, c.sd, e.mean, e_lo, e_hi,
            tl_rev_stats(&L, L.rev_P, 20.0, 30.0).mean);

    /* a new target: the reference slews at cadence_rate_rpm_s */
    L.tg.cadence_rpm = 70.0;
    PS_CHECK_EQ_INT(tl_run_to(&L, 31.0), PS_OK);
    PS_INFO("1 s after the change: reference %.2f rpm, filtered cadence %.2f rpm", L.rider.cad_ref,
            L.rider.cad_f);
    /* the reference falls at most cadence_rate_rpm_s (and not below the cadence) */
    PS_CHECK(L.rider.cad_ref >= 90.0 - L.rp.cadence_rate_rpm_s * 1.01 &&
             L.rider.cad_ref < 86.0);
    PS_CHECK_EQ_INT(tl_run_to(&L, 45.0), PS_OK);
    c = tl_rev_stats(&L, L.rev_cad, 40.0, 45.0);
    PS_CHECK_NEAR(c.mean, 70.0, 1.0);
    PS_INFO("target 90 -> 70 rpm: %.2f rpm after 15 s", c.mean);
}

static void holds_power(void)
{
    tl_stats p;
    PS_CHECK_EQ_INT(tl_init(&L, 4.0), PS_OK);
    constant_torque(&L, 8.0);
    L.tg.cadence_rpm = 0.0;
    L.tg.power_W = 300.0;
    PS_CHECK_EQ_INT(tl_run_to(&L, 40.0), PS_OK);
    p = tl_rev_stats(&L, L.rev_P, 30.0, 40.0);
    PS_CHECK_NEAR(p.mean, 300.0, 6.0);
    PS_CHECK_LE(p.sd, 5.0); /* no revolution-to-revolution oscillation */
    PS_CHECK(L.rider.mode == PS_RIDER_POWER);
    PS_INFO("power target 300 W against 8 N*m: %.1f W (sd %.1f) at %.1f rpm, effort %.3f",
            p.mean, p.sd, tl_rev_stats(&L, L.rev_cad, 30.0, 40.0).mean, L.rider.effort);
}

static void unreachable_target(void)
{
    tl_stats c;
    double t_off = -1.0, t_lim = -1.0;
    PS_CHECK_EQ_INT(tl_init(&L, 4.0), PS_OK);
    constant_torque(&L, 10.0);
    L.tg.cadence_rpm = 200.0; /* beyond the rider against 40 N*m at the crank */
    while (L.rc == PS_OK && L.t < 25.0) {
        (void)tl_step(&L);
        if (t_lim < 0.0 && L.rider.limited) {
            t_lim = L.t;
        }
    }
    PS_CHECK_EQ_INT(L.rc, PS_OK);
    c = tl_rev_stats(&L, L.rev_cad, 20.0, 25.0);
    PS_CHECK(L.rider.effort == 1.0 && L.rider.limited);
    PS_CHECK(t_lim > 0.0);
    PS_CHECK(c.mean < 190.0 && c.mean > 90.0);
    PS_CHECK_LE(L.rider.i, 1.0); /* no windup beyond the ceiling */
    PS_INFO("target 200 rpm: settles at %.1f rpm at full effort (%.0f W), limited after %.2f s",
            c.mean, tl_rev_stats(&L, L.rev_P, 20.0, 25.0).mean, t_lim);
    /* once the target is reachable the rider comes off the ceiling at once */
    L.tg.cadence_rpm = 90.0;
    while (L.rc == PS_OK && L.t < 35.0) {
        (void)tl_step(&L);
        if (t_off < 0.0 && L.rider.effort < 1.0) {
            t_off = L.t - 25.0;
        }
    }
    PS_CHECK(t_off >= 0.0 && t_off < 1.5);
    PS_CHECK(!L.rider.limited);
    PS_INFO("target lowered to 90 rpm: effort leaves the ceiling after %.3f s (reference "
            "slews from the filtered cadence)",
            t_off);
    /* a lower ceiling (effort level) lowers the cadence it can hold */
    L.tg.effort_max = 0.3;
    PS_CHECK_EQ_INT(tl_run_to(&L, 95.0), PS_OK);
    c = tl_rev_stats(&L, L.rev_cad, 90.0, 95.0);
    PS_CHECK(c.mean < 85.0 && L.rider.effort == 0.3 && L.rider.limited);
    PS_CHECK_LE(c.max - c.min, 1.0);
    PS_INFO("ceiling 0.3: %.1f rpm 60 s later (target 90 out of reach; the approach is slow: "
            "rider and load torque slopes differ little)",
            c.mean);
}

static void fixed_effort_is_pattern_times_effort(void)
{
    ps_rider r;
    ps_rider_params rp;
    ps_rider_target t = {0.37, 0.0, 0.0};
    ps_params p;
    ps_outputs o;
    double u[PS_N_GEN], ref[PS_N_GEN];
    int g, k, ok = 1;
    ps_params_default(&p);
    ps_rider_params_default(&rp);
    PS_CHECK_EQ_INT(ps_rider_init(&r, &rp, ps_rider_pattern_builtin, &p), PS_OK);
    memset(&o, 0, sizeof o);
    for (k = 0; k < 100; k++) {
        o.crank_angle_rad = 0.0628 * k;
        o.cadence_rpm = 60.0;
        PS_CHECK_EQ_INT(ps_rider_step(&r, &t, &o, 1e-3, u), PS_OK);
        ps_excitation_builtin(&p, o.crank_angle_rad, ref);
        for (g = 0; g < PS_N_GEN; g++) {
            if (u[g] != ref[g] * 0.37 || u[g] < 0.0 || u[g] > 1.0) {
                ok = 0;
            }
        }
    }
    PS_CHECK(ok && r.effort == 0.37 && r.mode == PS_RIDER_FIXED);
}

/* The optimal-table map as the pattern: u = effort x bilinear map value. */
static void map_pattern(void)
{
    static uint16_t q[2 * 4 * PS_N_GEN];
    ps_table_map map = {4, 2, 100.0, q};
    ps_rider r;
    ps_rider_params rp;
    ps_rider_target t = {0.5, 0.0, 0.0};
    ps_outputs o;
    double u[PS_N_GEN], ref[PS_N_GEN];
    int g, k, ok = 1;
    for (k = 0; k < 2 * 4 * PS_N_GEN; k++) {
        q[k] = (uint16_t)(((unsigned)k * 2731u) % (PS_TABLE_U_QMAX + 1u));
    }
    PS_CHECK_EQ_INT(ps_table_map_check(&map), PS_OK);
    ps_rider_params_default(&rp);
    PS_CHECK_EQ_INT(ps_rider_init(&r, &rp, ps_rider_pattern_map, &map), PS_OK);
    memset(&o, 0, sizeof o);
    for (k = 0; k < 50; k++) {
        o.crank_angle_rad = 0.31 * k;
        o.cadence_rpm = 3.7 * k;
        PS_CHECK_EQ_INT(ps_rider_step(&r, &t, &o, 1e-3, u), PS_OK);
        ps_table_map_u(&map, o.crank_angle_rad, o.cadence_rpm, ref);
        for (g = 0; g < PS_N_GEN; g++) {
            ok &= u[g] == 0.5 * ref[g] && u[g] >= 0.0 && u[g] <= 0.5;
        }
    }
    PS_CHECK(ok);
}

/* c_f is the mean cadence over the last half revolution: a crank turning
 * at 90 rpm with a stroke ripple of +-6 rpm (period half a revolution)
 * gives c_f = 90 rpm within 4 % of the ripple (the window spans 180 to
 * 185 deg: from a boundary to the current angle) while the raw cadence
 * swings; when the crank stops, c_f falls with the time since the last
 * boundary; a crank turned backwards restarts the window (low-pass). */
static void cadence_window(void)
{
    ps_rider r;
    ps_rider_params rp;
    ps_rider_target t = {1.0, 90.0, 0.0};
    ps_params p;
    ps_outputs o;
    double u[PS_N_GEN], w, a_rip, worst = 0.0, raw_lo = 1e9, raw_hi = -1e9, tt;
    int k;
    ps_params_default(&p);
    ps_rider_params_default(&rp);
    PS_CHECK_EQ_INT(ps_rider_init(&r, &rp, ps_rider_pattern_builtin, &p), PS_OK);
    memset(&o, 0, sizeof o);
    w = 90.0 * 2.0 * M_PI / 60.0;
    a_rip = 6.0 * 2.0 * M_PI / 60.0 / (2.0 * w); /* angle amplitude of +-6 rpm at 2w */
    for (k = 0; k <= 5000; k++) {
        tt = 1e-3 * k;
        o.crank_angle_rad = 1.3 + w * tt + a_rip * sin(2.0 * w * tt);
        o.cadence_rpm = (w + 2.0 * w * a_rip * cos(2.0 * w * tt)) * 60.0 / (2.0 * M_PI);
        PS_CHECK_EQ_INT(ps_rider_step(&r, &t, &o, 1e-3, u), PS_OK);
        if (tt > 1.0) {
            worst = fmax(worst, fabs(r.cad_f - 90.0));
            raw_lo = fmin(raw_lo, o.cadence_rpm);
            raw_hi = fmax(raw_hi, o.cadence_rpm);
        }
    }
    PS_CHECK_LE(worst, 0.04 * 6.0);
    PS_CHECK(raw_hi - raw_lo > 11.9);
    PS_INFO("90 rpm with a +-6 rpm stroke ripple: c_f within %.4f rpm of 90 (raw %.1f..%.1f)",
            worst, raw_lo, raw_hi);
    /* the crank stops: 1 s later c_f is at most 180 deg in (1 s + the window) */
    for (k = 1; k <= 1000; k++) {
        PS_CHECK_EQ_INT(ps_rider_step(&r, &t, &o, 1e-3, u), PS_OK);
    }
    PS_CHECK(r.cad_f < 30.0 / 1.3 && r.cad_f > 0.0);
    PS_INFO("1 s after the crank stopped: c_f %.1f rpm", r.cad_f);
    /* turned backwards: the window restarts and c_f low-passes the cadence */
    o.crank_angle_rad -= 0.1;
    o.cadence_rpm = -3.0;
    PS_CHECK_EQ_INT(ps_rider_step(&r, &t, &o, 1e-3, u), PS_OK);
    PS_CHECK(r.n_cross == 0);
    o.crank_angle_rad = 1e300; /* a jump: restarts, never indexes out of range */
    PS_CHECK_EQ_INT(ps_rider_step(&r, &t, &o, 1e-3, u), PS_OK);
    o.crank_angle_rad = -7.0;
    PS_CHECK_EQ_INT(ps_rider_step(&r, &t, &o, 1e-3, u), PS_OK);
    for (k = 1; k <= 3000; k++) {
        o.crank_angle_rad = -7.0 + w * 1e-3 * k;
        o.cadence_rpm = 90.0;
        PS_CHECK_EQ_INT(ps_rider_step(&r, &t, &o, 1e-3, u), PS_OK);
    }
    PS_CHECK_NEAR(r.cad_f, 90.0, 1e-6); /* from negative angles too */
}

/* The effort floor keeps the legs toned: at effort_min against a light load
 * (1 N*m at the flywheel) the rider turns the crank forwards with the knee
 * never straighter than 10 deg (below about 0.06 the model's legs fold
 * through the straight knee, rider.h). Also the lowest power the rider
 * holds near 90 rpm at the floor. */
static void effort_floor(void)
{
    tl_stats c, pw;
    double knee_min = 1e9, cad_min = 1e9;
    int j;
    PS_CHECK_EQ_INT(tl_init(&L, 4.0), PS_OK);
    constant_torque(&L, 10.0);
    PS_CHECK_EQ_INT(tl_run_to(&L, 8.0), PS_OK);
    L.tg.cadence_rpm = 0.0; /* FIXED at the floor */
    L.tg.effort_max = L.rp.effort_min;
    constant_torque(&L, 1.0);
    while (L.rc == PS_OK && L.t < 30.0) {
        (void)tl_step(&L);
        for (j = 0; j < PS_N_JOINT; j += 3) {
            knee_min = fmin(knee_min, L.out.joint_angle_rad[j + 1]);
        }
        if (L.t > 10.0) {
            cad_min = fmin(cad_min, L.out.cadence_rpm);
        }
    }
    PS_CHECK_EQ_INT(L.rc, PS_OK);
    c = tl_rev_stats(&L, L.rev_cad, 20.0, 30.0);
    pw = tl_rev_stats(&L, L.rev_P, 20.0, 30.0);
    PS_CHECK(cad_min > 0.0);
    PS_CHECK(knee_min > 10.0 * M_PI / 180.0);
    PS_INFO("effort %.2f against 1 N*m: %.1f rpm (lowest %.1f), %.0f W, knee at least %.1f deg",
            L.rp.effort_min, c.mean, cad_min, pw.mean, knee_min * 180.0 / M_PI);
}

/* limit_s = 0 (its lower bound): `limited` as soon as the effort sits at
 * the ceiling with a positive error, and never below the ceiling (it was
 * set on every CADENCE or POWER step, the timer's 0 >= 0 s). */
static void limit_zero_flags_only_at_the_ceiling(void)
{
    ps_rider r;
    ps_rider_params rp;
    ps_rider_target t = {1.0, 90.0, 0.0};
    ps_params p;
    ps_outputs o;
    double u[PS_N_GEN];
    const double w = 95.0 * 2.0 * M_PI / 60.0;
    int k, ever = 0;
    ps_params_default(&p);
    ps_rider_params_default(&rp);
    rp.limit_s = 0.0;
    rp.start_effort = 0.5;
    rp.cadence_rate_rpm_s = 0.0; /* the reference steps to a new target */
    PS_CHECK_EQ_INT(ps_rider_init(&r, &rp, ps_rider_pattern_builtin, &p), PS_OK);
    memset(&o, 0, sizeof o);
    for (k = 0; k < 2000; k++) { /* 95 rpm against a 90-rpm target: effort falls */
        o.crank_angle_rad = 1.3 + w * 1e-3 * k;
        o.cadence_rpm = 95.0;
        PS_CHECK_EQ_INT(ps_rider_step(&r, &t, &o, 1e-3, u), PS_OK);
        ever |= r.limited;
    }
    PS_CHECK(r.effort < 1.0 && !ever);
    t.cadence_rpm = 200.0; /* out of reach: the ceiling, flagged at once */
    for (k = 2000; k < 2200 && r.effort < 1.0; k++) {
        o.crank_angle_rad = 1.3 + w * 1e-3 * k;
        PS_CHECK_EQ_INT(ps_rider_step(&r, &t, &o, 1e-3, u), PS_OK);
    }
    PS_CHECK(r.effort == 1.0 && r.limited);
}

/* Synthetic outputs: the crank turning at rpm from angle *a with crank
 * power power_W, one rider step of dt. */
static int feed(ps_rider *r, const ps_rider_target *t, ps_outputs *o, double *a, double rpm,
                double power_W, double dt, double u[PS_N_GEN])
{
    int rc;
    o->crank_angle_rad = *a;
    o->cadence_rpm = rpm;
    o->crank_power_W = power_W;
    rc = ps_rider_step(r, t, o, dt, u);
    *a += rpm * (2.0 * M_PI / 60.0) * dt;
    return rc;
}

/* The control law of rider.h step by step, against the formulas written
 * out here, with synthetic outputs (a crank at constant speed, so the
 * half-revolution window's cadence is that speed):
 *  - CADENCE: I starts at start_effort * effort_max, then effort = kp e + I
 *    with I += ki e dt every step (e = reference - c_f); no windup at the
 *    ceiling; a lowered ceiling takes I with it and the effort comes off
 *    it as soon as the error turns negative;
 *  - before the window is full, c_f is the cadence low-passed with
 *    cadence_tau_s (backward Euler: c_f += (c - c_f) dt / (tau + dt));
 *  - the reference slews at cadence_rate_rpm_s and is kept between c_f and
 *    the target;
 *  - a switch of mode is bumpless; POWER: I += ki e T_rev per revolution;
 *  - `limited` needs a positive error; a ceiling below the floor wins. */
static void control_law_step_by_step(void)
{
    ps_rider r;
    ps_rider_params rp;
    ps_rider_target t = {0.8, 90.0, 0.0};
    ps_params p;
    ps_outputs o;
    double u[PS_N_GEN], a = 1.3, ii, worst = 0.0, e_prev;
    const double dt = 1e-3;
    int k, ok;
    ps_params_default(&p);
    ps_rider_params_default(&rp);
    rp.kp_cad_1_rpm = 0.01;
    rp.ki_cad_1_rpm_s = 0.02;
    rp.start_effort = 0.5;
    rp.cadence_rate_rpm_s = 0.0;
    memset(&o, 0, sizeof o);
    PS_CHECK_EQ_INT(ps_rider_init(&r, &rp, ps_rider_pattern_builtin, &p), PS_OK);
    /* CADENCE at a steady 80 rpm against a 90-rpm target: e = 10 rpm */
    ii = rp.start_effort * t.effort_max;
    for (k = 0; k < 1000; k++) {
        PS_CHECK_EQ_INT(feed(&r, &t, &o, &a, 80.0, 0.0, dt, u), PS_OK);
        ii += rp.ki_cad_1_rpm_s * 10.0 * dt;
        worst = fmax(worst, fabs(r.effort - (rp.kp_cad_1_rpm * 10.0 + ii)));
    }
    PS_INFO("CADENCE, 1 s at 80 rpm for 90: effort vs kp e + I (I from start_effort x "
            "effort_max, + ki e dt per step) max diff %.1e; effort %.4f", worst, r.effort);
    PS_CHECK_LE(worst, 1e-9);
    for (k = 0; k < 2000; k++) { /* into the ceiling */
        PS_CHECK_EQ_INT(feed(&r, &t, &o, &a, 80.0, 0.0, dt, u), PS_OK);
    }
    PS_CHECK(r.effort == 0.8);
    PS_CHECK_LE(r.i, 0.8 - rp.kp_cad_1_rpm * 10.0 + rp.ki_cad_1_rpm_s * 10.0 * dt + 1e-12);
    /* the ceiling lowered to 0.5, below I (0.7): I comes down with it; then
     * a target below the cadence: off the ceiling at the very next step */
    t.effort_max = 0.5;
    PS_CHECK_EQ_INT(feed(&r, &t, &o, &a, 80.0, 0.0, dt, u), PS_OK);
    PS_CHECK(r.effort == 0.5);
    PS_CHECK_LE(r.i, 0.5);
    t.cadence_rpm = 70.0;
    PS_CHECK_EQ_INT(feed(&r, &t, &o, &a, 80.0, 0.0, dt, u), PS_OK);
    PS_CHECK_NEAR(r.effort, 0.5 - rp.kp_cad_1_rpm * 10.0 - rp.ki_cad_1_rpm_s * 10.0 * dt, 1e-9);

    /* the low-pass before the window is full: crank at rest, cadence 0 then 60 */
    ps_rider_reset(&r);
    t.effort_max = 1.0;
    t.cadence_rpm = 90.0;
    PS_CHECK_EQ_INT(feed(&r, &t, &o, &a, 0.0, 0.0, dt, u), PS_OK);
    for (k = 1; k <= 100; k++) {
        PS_CHECK_EQ_INT(feed(&r, &t, &o, &a, 60.0, 0.0, dt, u), PS_OK);
        a -= 60.0 * (2.0 * M_PI / 60.0) * dt; /* the angle stays: no boundary crossed */
    }
    PS_CHECK_NEAR(r.cad_f, 60.0 * (1.0 - pow(rp.cadence_tau_s / (rp.cadence_tau_s + dt), 100.0)),
                  1e-9);
    PS_INFO("low-pass: c_f %.4f rpm 0.1 s after the cadence went 0 -> 60 rpm (tau %.2f s)",
            r.cad_f, rp.cadence_tau_s);

    /* the reference: slews at 10 rpm/s, kept between c_f and the target */
    rp.cadence_rate_rpm_s = 10.0;
    PS_CHECK_EQ_INT(ps_rider_init(&r, &rp, ps_rider_pattern_builtin, &p), PS_OK);
    t.cadence_rpm = 60.0;
    for (k = 0; k < 1000; k++) {
        PS_CHECK_EQ_INT(feed(&r, &t, &o, &a, 60.0, 0.0, dt, u), PS_OK);
    }
    t.cadence_rpm = 90.0;
    for (k = 1; k <= 500; k++) {
        PS_CHECK_EQ_INT(feed(&r, &t, &o, &a, 60.0, 0.0, dt, u), PS_OK);
    }
    PS_CHECK_NEAR(r.cad_ref, 60.0 + 10.0 * 0.5, 1e-9);
    for (k = 1; k <= 500; k++) { /* the rider speeds up to 80 rpm on its own */
        PS_CHECK_EQ_INT(feed(&r, &t, &o, &a, 80.0, 0.0, dt, u), PS_OK);
    }
    PS_CHECK_NEAR(r.cad_f, 80.0, 1e-9);
    PS_CHECK(r.cad_ref >= r.cad_f && r.cad_ref < 80.0 + 10.0 * 0.5);
    PS_INFO("reference 60 -> 90 rpm target: %.3f rpm after 0.5 s; c_f up to 80 rpm: reference "
            "%.3f rpm", 65.0, r.cad_ref);

    /* switch to POWER: bumpless, then I += ki e T_rev per revolution at 90 rpm */
    rp.kp_pow_1_W = 1e-4;
    rp.ki_pow_1_W_s = 2e-4;
    PS_CHECK_EQ_INT(ps_rider_init(&r, &rp, ps_rider_pattern_builtin, &p), PS_OK);
    t.cadence_rpm = 90.0;
    for (k = 0; k < 700; k++) {
        PS_CHECK_EQ_INT(feed(&r, &t, &o, &a, 88.0, 200.0, dt, u), PS_OK);
    }
    e_prev = r.effort;
    PS_CHECK(e_prev > 0.1 && e_prev < 1.0);
    t.cadence_rpm = 0.0;
    t.power_W = 250.0;
    PS_CHECK_EQ_INT(feed(&r, &t, &o, &a, 90.0, 200.0, dt, u), PS_OK);
    PS_CHECK(r.mode == PS_RIDER_POWER && r.effort == e_prev);
    ii = e_prev;
    ok = 1;
    {
        int revs = 0;
        for (k = 0; k < 4000; k++) {
            const double before = r.meter.last_rev;
            const int started = r.meter.started;
            PS_CHECK_EQ_INT(feed(&r, &t, &o, &a, 90.0, 200.0, dt, u), PS_OK);
            if (started && r.meter.last_rev != before) { /* a full revolution */
                revs++;
                /* the meter's revolution: 200 W over whole steps of ~2/3 s */
                ok &= fabs(r.meter.rev_power_W - 200.0) <= 1e-9 &&
                      fabs(r.meter.rev_time_s - 60.0 / 90.0) <= 1.01 * dt;
                ii += rp.ki_pow_1_W_s * 50.0 * r.meter.rev_time_s;
                ok &= fabs(r.effort - (rp.kp_pow_1_W * 50.0 + ii)) <= 1e-9;
            }
        }
        PS_CHECK(ok && revs >= 4);
        PS_INFO("POWER at 200 W for 250 W at 90 rpm: effort after %d revolutions %.5f (kp e + "
                "I, I += ki e T_rev: %.5f)", revs, r.effort, rp.kp_pow_1_W * 50.0 + ii);
    }

    /* limited only with a positive error: effort held at the ceiling
     * (kp = ki = 0), the power above the target, then below it */
    rp.kp_pow_1_W = 0.0;
    rp.ki_pow_1_W_s = 0.0;
    rp.start_effort = 1.0;
    PS_CHECK_EQ_INT(ps_rider_init(&r, &rp, ps_rider_pattern_builtin, &p), PS_OK);
    ok = 1;
    for (k = 0; k < 5000; k++) {
        PS_CHECK_EQ_INT(feed(&r, &t, &o, &a, 90.0, 300.0, dt, u), PS_OK);
        ok &= !r.limited && r.effort == 1.0;
    }
    PS_CHECK(ok);
    for (k = 0; k < 5000; k++) {
        PS_CHECK_EQ_INT(feed(&r, &t, &o, &a, 90.0, 200.0, dt, u), PS_OK);
    }
    PS_CHECK(r.limited && r.effort == 1.0);

    /* a ceiling below the floor: the effort is the ceiling, whatever the error */
    ps_rider_params_default(&rp);
    PS_CHECK_EQ_INT(ps_rider_init(&r, &rp, ps_rider_pattern_builtin, &p), PS_OK);
    t.effort_max = 0.05;
    t.power_W = 0.0;
    ok = 1;
    for (k = 0; k < 2000; k++) {
        t.cadence_rpm = k < 1000 ? 90.0 : 40.0; /* error positive, then negative */
        PS_CHECK_EQ_INT(feed(&r, &t, &o, &a, 60.0, 0.0, dt, u), PS_OK);
        ok &= r.effort == 0.05;
    }
    PS_CHECK(ok);

    /* a crank angle jumping more than half a turn in one step restarts the window */
    PS_CHECK(r.n_cross > PS_RIDER_WIN_BINS);
    a += 1.5 * M_PI;
    PS_CHECK_EQ_INT(feed(&r, &t, &o, &a, 60.0, 0.0, dt, u), PS_OK);
    PS_CHECK_EQ_INT(r.n_cross, 0);
}

/* A target a little out of reach at a steady cadence (91.3 rpm asked, the
 * crank at 90): the error stays 1.3 rpm, the integrator brings the effort
 * to the ceiling and it sits exactly there (rider.h), so `limited` follows
 * limit_s later: I reaches effort_max - kp e after (0.87 - 0.5) / (ki e dt)
 * = 5692.3 steps, `limited` 3 s after that. (Dropping a whole increment that
 * would cross the ceiling left the effort at 0.99998 and never limited.) */
static void small_error_reaches_the_ceiling(void)
{
    ps_rider r;
    ps_rider_params rp;
    ps_rider_target t = {1.0, 91.3, 0.0};
    ps_params p;
    ps_outputs o;
    double u[PS_N_GEN], a = 1.3, t_ceil = -1.0, t_lim = -1.0;
    int k;
    ps_params_default(&p);
    ps_rider_params_default(&rp);
    rp.start_effort = 0.5;
    memset(&o, 0, sizeof o);
    PS_CHECK_EQ_INT(ps_rider_init(&r, &rp, ps_rider_pattern_builtin, &p), PS_OK);
    for (k = 1; k <= 12000; k++) {
        PS_CHECK_EQ_INT(feed(&r, &t, &o, &a, 90.0, 0.0, 1e-3, u), PS_OK);
        if (t_ceil < 0.0 && r.effort == 1.0) {
            t_ceil = 1e-3 * k;
        }
        if (t_lim < 0.0 && r.limited) {
            t_lim = 1e-3 * k;
        }
    }
    PS_INFO("91.3 rpm asked at a steady 90: effort at the ceiling after %.3f s (I %.6f), "
            "limited after %.3f s", t_ceil, r.i, t_lim);
    PS_CHECK(r.effort == 1.0 && r.limited);
    PS_CHECK_NEAR(t_ceil, 5.692, 0.002);
    PS_CHECK_NEAR(t_lim - t_ceil, rp.limit_s, 0.002);
    PS_CHECK_NEAR(r.i, 1.0 - rp.kp_cad_1_rpm * 1.3, 1e-9);
}

/* A pattern outside its contract ([0, 1]) still gives excitations in
 * [0, 1] (the simulator refuses others): above 1 capped, negative and NaN
 * are 0. */
static void bad_pattern(const void *ctx, double crank_rad, double cadence_rpm, double u[PS_N_GEN])
{
    int g;
    (void)ctx;
    (void)crank_rad;
    (void)cadence_rpm;
    for (g = 0; g < PS_N_GEN; g++) {
        u[g] = g % 3 == 0 ? 1.5 : (g % 3 == 1 ? -0.2 : (double)NAN);
    }
}

static void pattern_out_of_contract(void)
{
    ps_rider r;
    ps_rider_params rp;
    ps_rider_target t = {0.9, 0.0, 0.0};
    ps_outputs o;
    double u[PS_N_GEN];
    int g, ok = 1;
    ps_rider_params_default(&rp);
    memset(&o, 0, sizeof o);
    PS_CHECK_EQ_INT(ps_rider_init(&r, &rp, bad_pattern, NULL), PS_OK);
    PS_CHECK_EQ_INT(ps_rider_step(&r, &t, &o, 1e-3, u), PS_OK);
    for (g = 0; g < PS_N_GEN; g++) {
        ok &= u[g] == (g % 3 == 0 ? 1.0 : 0.0);
    }
    PS_CHECK(ok);
}

static void bad_targets(void)
{
    ps_rider r;
    ps_rider_params rp;
    ps_rider_target t = {1.0, 90.0, 0.0};
    ps_params p;
    ps_outputs o;
    double u[PS_N_GEN];
    int g, zero = 1;
    ps_params_default(&p);
    ps_rider_params_default(&rp);
    memset(&o, 0, sizeof o);
    PS_CHECK_EQ_INT(ps_rider_init(&r, &rp, NULL, &p), PS_ERR_ARG);
    PS_CHECK_EQ_INT(ps_rider_init(&r, &rp, ps_rider_pattern_builtin, &p), PS_OK);
    t.effort_max = 1.5;
    PS_CHECK_EQ_INT(ps_rider_step(&r, &t, &o, 1e-3, u), PS_ERR_RANGE);
    for (g = 0; g < PS_N_GEN; g++) {
        zero &= u[g] == 0.0;
    }
    PS_CHECK(zero && r.fresh); /* nothing happened */
    t.effort_max = 1.0;
    t.cadence_rpm = NAN;
    PS_CHECK_EQ_INT(ps_rider_step(&r, &t, &o, 1e-3, u), PS_ERR_RANGE);
    t.cadence_rpm = 300.0;
    PS_CHECK_EQ_INT(ps_rider_step(&r, &t, &o, 1e-3, u), PS_ERR_RANGE);
    t.cadence_rpm = 0.0;
    t.power_W = -5.0;
    PS_CHECK_EQ_INT(ps_rider_step(&r, &t, &o, 1e-3, u), PS_ERR_RANGE);
    t.power_W = 0.0;
    PS_CHECK_EQ_INT(ps_rider_step(&r, &t, &o, 0.0, u), PS_ERR_RANGE);
    PS_CHECK_EQ_INT(ps_rider_step(&r, &t, NULL, 1e-3, u), PS_ERR_ARG);
    rp.kp_cad_1_rpm = -1.0;
    PS_CHECK_EQ_INT(ps_rider_params_check(&rp), PS_ERR_RANGE);
    rp.kp_cad_1_rpm = NAN;
    PS_CHECK_EQ_INT(ps_rider_params_check(&rp), PS_ERR_NONFINITE);
    /* a non-finite cadence in the outputs reads as 0 */
    ps_rider_params_default(&rp);
    PS_CHECK_EQ_INT(ps_rider_init(&r, &rp, ps_rider_pattern_builtin, &p), PS_OK);
    t.cadence_rpm = 90.0;
    o.cadence_rpm = NAN;
    PS_CHECK_EQ_INT(ps_rider_step(&r, &t, &o, 1e-3, u), PS_OK);
    PS_CHECK(isfinite(r.effort) && r.effort >= 0.0 && r.effort <= 1.0);
}

int main(void)
{
    PS_RUN(holds_cadence);
    PS_RUN(holds_power);
    PS_RUN(unreachable_target);
    PS_RUN(cadence_window);
    PS_RUN(effort_floor);
    PS_RUN(fixed_effort_is_pattern_times_effort);
    PS_RUN(map_pattern);
    PS_RUN(limit_zero_flags_only_at_the_ceiling);
    PS_RUN(control_law_step_by_step);
    PS_RUN(small_error_reaches_the_ceiling);
    PS_RUN(pattern_out_of_contract);
    PS_RUN(bad_targets);
    return ps_test_summary("test_rider");
}
