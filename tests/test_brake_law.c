/* test_brake_law.c - the rules of the brake control laws
 * (pedalsim/trainer_ctl.h) one at a time, open loop: synthetic measurements
 * step by step, each expected value computed here from the header's rule
 * (tests/test_erg.c closes the loop with the plant and the rider).
 *   - command ranges, ends included; the measured limit only lowers
 *     brake_max;
 *   - ERG: the ramp (0 = steps at once) and its seed, the low-cadence guard
 *     threshold, the stall timer (restarted when the cadence recovers, due
 *     at stall_s), the power matching (ki e T_rev, the error and the
 *     integrator clamped, frozen while ramping and while the torque is
 *     saturated in the error's direction), kp, the omega_min floor;
 *   - SIM: the flywheel ratio, the inertia emulation and its switch, the
 *     acceleration filter bounded at the measurement ranges' extremes;
 *   - the ERG parameter ranges and the inertia range of ps_brake_ctl_init;
 *   - the per-revolution meter counts forward revolutions as the CAN
 *     stream's crank events do (a rocking crank completes none). */
#include <math.h>
#include <string.h>

#include "pedalsim/error.h"
#include "pedalsim/trainer_ctl.h"
#include "ps_test.h"

#define TWO_PI 6.283185307179586

static ps_trainer_params tp;
static ps_erg_params ep;
static ps_params pp;
static ps_brake_ctl c;
static ps_brake_cmd cmd;
static ps_brake_meas m;

/* Defaults, then ERG target W with ramp 0, no filters (tau 0): cadence 90
 * rpm, flywheel 20 rad/s, limit unknown (brake_max 60 N*m), dt 10 ms. */
static void setup(double target_W)
{
    ps_params_default(&pp);
    ps_trainer_params_default(&tp);
    ps_erg_params_default(&ep);
    ep.ramp_W_s = 0.0;
    ep.cadence_tau_s = 0.0;
    ep.speed_tau_s = 0.0;
    memset(&cmd, 0, sizeof cmd);
    ps_road_from_params(&cmd.road, &tp, &pp);
    cmd.mode = PS_BRAKE_ERG;
    cmd.erg_power_W = target_W;
    memset(&m, 0, sizeof m);
    m.dt_s = 0.01;
    m.cadence_rpm = 90.0;
    m.flywheel_rad_s = 20.0;
    m.limit_Nm = NAN;
}

static int init(void)
{
    return ps_brake_ctl_init(&c, &tp, &ep, pp.trainer_inertia_kgm2);
}

/* One step; a revolution of power P (W) and duration T (s) when T > 0. */
static double step(double rev_P, double rev_T)
{
    double t = -1.0;
    m.rev_new = rev_T > 0.0;
    m.rev_power_W = rev_P;
    m.rev_time_s = rev_T;
    PS_CHECK_EQ_INT(ps_brake_ctl_step(&c, &cmd, &m, &t), PS_OK);
    m.rev_new = 0;
    return t;
}

static void command_ranges_and_limit(void)
{
    ps_brake_cmd k;
    setup(200.0);
    k = cmd;
    k.mode = PS_BRAKE_TORQUE;
    k.torque_Nm = 0.0;
    PS_CHECK_EQ_INT(ps_brake_cmd_check(&k), PS_OK);
    k.torque_Nm = -1e-9;
    PS_CHECK_EQ_INT(ps_brake_cmd_check(&k), PS_ERR_RANGE);
    k.mode = PS_BRAKE_ERG;
    k.erg_power_W = 0.0;
    PS_CHECK_EQ_INT(ps_brake_cmd_check(&k), PS_OK);
    k.erg_power_W = PS_ERG_MAX_W;
    PS_CHECK_EQ_INT(ps_brake_cmd_check(&k), PS_OK);
    k.erg_power_W = -0.25;
    PS_CHECK_EQ_INT(ps_brake_cmd_check(&k), PS_ERR_RANGE);
    k.mode = PS_BRAKE_RESISTANCE;
    k.resistance_pct = 0.0;
    PS_CHECK_EQ_INT(ps_brake_cmd_check(&k), PS_OK);
    k.resistance_pct = 100.0;
    PS_CHECK_EQ_INT(ps_brake_cmd_check(&k), PS_OK);
    k.resistance_pct = -0.5;
    PS_CHECK_EQ_INT(ps_brake_cmd_check(&k), PS_ERR_RANGE);
    /* the clamp is [0, min(limit, brake_max)]: a measured limit above
     * brake_max does not raise it */
    PS_CHECK_EQ_INT(init(), PS_OK);
    cmd.mode = PS_BRAKE_TORQUE;
    cmd.torque_Nm = 100.0;
    m.limit_Nm = 1000.0;
    PS_CHECK_NEAR(step(0.0, 0.0), tp.trainer_brake_max_Nm, 0.0);
    m.limit_Nm = 20.0;
    PS_CHECK_NEAR(step(0.0, 0.0), 20.0, 0.0);
    m.limit_Nm = 0.0; /* unknown */
    PS_CHECK_NEAR(step(0.0, 0.0), tp.trainer_brake_max_Nm, 0.0);
}

static void parameter_ranges(void)
{
    setup(200.0);
    ep.guard_rpm = 60.0;
    ep.stall_rpm = 70.0; /* above the guard (resume still >= stall) */
    ep.resume_rpm = 80.0;
    PS_CHECK_EQ_INT(ps_erg_params_check(&ep), PS_ERR_RANGE);
    ep.stall_rpm = 60.0; /* = guard */
    PS_CHECK_EQ_INT(ps_erg_params_check(&ep), PS_OK);
    ps_erg_params_default(&ep);
    ep.resume_rpm = 19.0; /* below stall_rpm 20 */
    PS_CHECK_EQ_INT(ps_erg_params_check(&ep), PS_ERR_RANGE);
    ep.resume_rpm = 20.0;
    PS_CHECK_EQ_INT(ps_erg_params_check(&ep), PS_OK);
    ep.stall_s = 0.0; /* (0, 60] */
    PS_CHECK_EQ_INT(ps_erg_params_check(&ep), PS_ERR_RANGE);
    ep.stall_s = 60.0;
    PS_CHECK_EQ_INT(ps_erg_params_check(&ep), PS_OK);
    ps_erg_params_default(&ep);
    /* the axle inertia: [0, 1000] kg*m^2 */
    PS_CHECK_EQ_INT(ps_brake_ctl_init(&c, &tp, &ep, 0.0), PS_OK);
    PS_CHECK_EQ_INT(ps_brake_ctl_init(&c, &tp, &ep, 1000.0), PS_OK);
    PS_CHECK_EQ_INT(ps_brake_ctl_init(&c, &tp, &ep, 1000.5), PS_ERR_RANGE);
}

/* The ramp starts from the last revolution's power clamped to [0, 4000] W:
 * a negative one seeds 0; a revolution with a NaN power is ignored (the one
 * before it seeds). Ramp 0 steps at once. */
static void erg_ramp_and_seed(void)
{
    setup(200.0);
    ep.ramp_W_s = 200.0;
    PS_CHECK_EQ_INT(init(), PS_OK);
    cmd.mode = PS_BRAKE_TORQUE;
    cmd.torque_Nm = 5.0;
    (void)step(-100.0, 0.7);
    cmd.mode = PS_BRAKE_ERG;
    (void)step(0.0, 0.0);
    PS_CHECK_NEAR(ps_brake_ctl_erg_target_W(&c), 200.0 * 0.01, 1e-12);
    cmd.mode = PS_BRAKE_TORQUE;
    (void)step(250.0, 0.7);
    (void)step(NAN, 0.7);
    cmd.mode = PS_BRAKE_ERG;
    cmd.erg_power_W = 400.0;
    (void)step(0.0, 0.0);
    PS_CHECK_NEAR(ps_brake_ctl_erg_target_W(&c), 250.0 + 200.0 * 0.01, 1e-9);
    /* ramp 0: at once */
    setup(300.0);
    PS_CHECK_EQ_INT(init(), PS_OK);
    PS_CHECK_NEAR(step(0.0, 0.0), 300.0 / 20.0, 1e-12);
    PS_CHECK_NEAR(ps_brake_ctl_erg_target_W(&c), 300.0, 0.0);
}

/* Below guard_rpm (strictly) the asked power is P c_f / guard_rpm. */
static void erg_guard_threshold(void)
{
    setup(300.0);
    PS_CHECK_EQ_INT(init(), PS_OK);
    m.cadence_rpm = 57.0;
    PS_CHECK_NEAR(step(0.0, 0.0), 300.0 * 57.0 / 60.0 / 20.0, 1e-12);
    PS_CHECK(ps_brake_ctl_guard(&c));
    m.cadence_rpm = 60.0;
    PS_CHECK_NEAR(step(0.0, 0.0), 300.0 / 20.0, 1e-12);
    PS_CHECK(!ps_brake_ctl_guard(&c));
}

/* The stall release: once c_f has stayed below stall_rpm for stall_s (the
 * time summed step by step, the step that reaches it releases), not over
 * dips that add up to it with recoveries in between. */
/* With the default filters (cadence 0.3 s, flywheel speed 0.05 s) and the
 * flywheel geared to the crank, a cadence falling through the guard at
 * 40 rpm/s (and a step from 50 to 10 rpm) keeps the torque at the guard's:
 * it does not rise as the cadence falls. */
static void erg_guard_holds_torque_while_falling(void)
{
    const double ratio = 4.0 * 2.0 * M_PI / 60.0; /* flywheel rad/s per rpm */
    int k, pass;
    for (pass = 0; pass < 2; pass++) {
        double t, t_guard, t_max = 0.0;
        setup(200.0);
        ps_erg_params_default(&ep);
        ep.ramp_W_s = 0.0;
        PS_CHECK_EQ_INT(init(), PS_OK);
        for (k = 0; k < 600; k++) {
            const double s = k * 0.01;
            double cad = s < 2.0 ? 90.0 : 90.0 - 40.0 * (s - 2.0);
            if (pass == 1) {
                cad = s < 2.0 ? 50.0 : 10.0;
            }
            cad = cad > 10.0 ? cad : 10.0;
            m.cadence_rpm = cad;
            m.flywheel_rad_s = cad * ratio;
            t = step(0.0, 0.0);
            if (s >= 2.0 && t > t_max) {
                t_max = t;
            }
            if (c.released) {
                break;
            }
        }
        t_guard = 200.0 / (ep.guard_rpm * ratio);
        PS_CHECK_LE(t_max, t_guard * (1.0 + 1e-9));
        PS_INFO("%s: largest torque %.4f N*m, the guard's %.4f N*m",
                pass == 0 ? "falling at 40 rpm/s" : "a step 50 -> 10 rpm", t_max, t_guard);
    }
}

static void erg_stall_timer(void)
{
    double sum = 0.0;
    int k, want = -1, got = -1;
    setup(300.0);
    PS_CHECK_EQ_INT(init(), PS_OK);
    m.cadence_rpm = 10.0;
    for (k = 0; k < 400 && got < 0; k++) {
        sum += m.dt_s;
        if (want < 0 && sum >= ep.stall_s) {
            want = k;
        }
        (void)step(0.0, 0.0);
        if (ps_brake_ctl_released(&c)) {
            got = k;
        }
    }
    PS_CHECK(want > 0);
    PS_CHECK_EQ_INT(got, want);
    PS_CHECK(c.torque_Nm == 0.0);
    /* dips of 1.5 s with 1 s at 90 rpm between them: no release */
    PS_CHECK_EQ_INT(init(), PS_OK);
    for (k = 0; k < 600; k++) {
        m.cadence_rpm = (k % 250) < 150 ? 10.0 : 90.0;
        (void)step(0.0, 0.0);
        PS_CHECK(!ps_brake_ctl_released(&c));
    }
}

/* Power matching: I += ki e T_rev, e = P_use - P_rev clamped to
 * +-i_max_frac P_use, I clamped likewise; frozen while ramping and while
 * the torque is saturated in the error's direction; T = (P_use + I + kp e)
 * / max(w_f, omega_min). */
static void erg_power_matching(void)
{
    int k;
    /* one revolution 10 W short over 0.5 s */
    setup(200.0);
    PS_CHECK_EQ_INT(init(), PS_OK);
    (void)step(0.0, 0.0);
    PS_CHECK_NEAR(step(190.0, 0.5), (200.0 + 0.2 * 10.0 * 0.5) / 20.0, 1e-12);
    PS_CHECK_NEAR(c.i_W, 1.0, 1e-12);
    /* the integrator's bound, 20 % of 200 W */
    for (k = 0; k < 40; k++) {
        (void)step(100.0, 0.5);
    }
    PS_CHECK_NEAR(c.i_W, 40.0, 1e-12);
    /* kp on the last revolution's (unclamped) error */
    setup(200.0);
    ep.kp = 0.5;
    PS_CHECK_EQ_INT(init(), PS_OK);
    PS_CHECK_NEAR(step(190.0, 0.5), (200.0 + 1.0 + 0.5 * 10.0) / 20.0, 1e-12);
    /* frozen while the target ramps */
    setup(200.0);
    ep.ramp_W_s = 200.0;
    PS_CHECK_EQ_INT(init(), PS_OK);
    for (k = 0; k < 10; k++) {
        (void)step(150.0, 0.5);
    }
    PS_CHECK(ps_brake_ctl_erg_target_W(&c) < 200.0);
    PS_CHECK_NEAR(c.i_W, 0.0, 0.0);
    /* frozen while saturated high (limit 5 N*m < 10 N*m asked) with e > 0 */
    setup(200.0);
    PS_CHECK_EQ_INT(init(), PS_OK);
    m.limit_Nm = 5.0;
    PS_CHECK_NEAR(step(0.0, 0.0), 5.0, 0.0);
    PS_CHECK_NEAR(step(150.0, 0.5), 5.0, 0.0);
    PS_CHECK_NEAR(c.i_W, 0.0, 0.0);
    /* frozen while saturated low (kp e drives the torque to 0) with e < 0 */
    setup(200.0);
    ep.kp = 2.0;
    PS_CHECK_EQ_INT(init(), PS_OK);
    PS_CHECK_NEAR(step(600.0, 0.5), 0.0, 0.0);
    PS_CHECK_NEAR(c.i_W, -0.2 * 40.0 * 0.5, 1e-12);
    PS_CHECK_NEAR(step(600.0, 0.5), 0.0, 0.0);
    PS_CHECK_NEAR(c.i_W, -0.2 * 40.0 * 0.5, 1e-12);
    /* the flywheel-speed floor omega_min (1 rad/s) */
    setup(20.0);
    PS_CHECK_EQ_INT(init(), PS_OK);
    m.flywheel_rad_s = 0.5;
    PS_CHECK_NEAR(step(0.0, 0.0), 20.0 / ep.omega_min_rad_s, 1e-12);
}

/* SIM: T = (r F(v) + [emulation] (m_eff r^2 - I_fw) a_f) / flywheel_ratio,
 * v = (w / ratio) r; a_f follows a steady acceleration; with emulation off
 * the road force alone. */
static void sim_law(void)
{
    const double ratio = 2.0, alpha = 5.0; /* axle acceleration, rad/s^2 */
    double w_axle = 0.0, t = 0.0, r, k_in;
    int k;
    setup(0.0);
    tp.trainer_flywheel_ratio = ratio;
    PS_CHECK_EQ_INT(init(), PS_OK);
    cmd.mode = PS_BRAKE_SIM;
    cmd.road.grade = 0.05;
    r = cmd.road.wheel_radius_m;
    k_in = ps_road_effective_mass_kg(&cmd.road) * r * r - pp.trainer_inertia_kgm2;
    for (k = 0; k < 500; k++) {
        w_axle = 20.0 + alpha * m.dt_s * (double)k;
        m.flywheel_rad_s = ratio * w_axle;
        t = step(0.0, 0.0);
    }
    PS_CHECK_NEAR(c.accel_f, alpha * (1.0 - exp(-5.0)), 0.02 * alpha);
    PS_CHECK_NEAR(t, (r * ps_road_force_N(&cmd.road, w_axle * r) + k_in * c.accel_f) / ratio,
                  1e-9);
    PS_INFO("SIM 5 %%, axle accelerating at %.0f rad/s^2 for 5 s: a_f %.2f rad/s^2, torque "
            "%.3f N*m at the flywheel (ratio %.0f; road alone %.3f)",
            alpha, c.accel_f, t, ratio, r * ps_road_force_N(&cmd.road, w_axle * r) / ratio);
    tp.trainer_inertia_emulation = 0.0;
    PS_CHECK_EQ_INT(init(), PS_OK);
    for (k = 0; k < 50; k++) {
        w_axle = 20.0 + alpha * m.dt_s * (double)k;
        m.flywheel_rad_s = ratio * w_axle;
        t = step(0.0, 0.0);
    }
    PS_CHECK_NEAR(t, r * ps_road_force_N(&cmd.road, w_axle * r) / ratio, 1e-12);
}

/* The acceleration estimate stays within the measurements' bound at their
 * extremes (dt 1 s, tau 1 ms, the flywheel jumping between +-1e4 rad/s):
 * the filter update is a convex combination. */
static void accel_filter_bounded(void)
{
    int k;
    setup(0.0);
    tp.trainer_accel_tau_s = 1e-3;
    PS_CHECK_EQ_INT(init(), PS_OK);
    cmd.mode = PS_BRAKE_SIM;
    m.dt_s = PS_BRAKE_MAX_DT_S;
    for (k = 0; k < 200; k++) {
        m.flywheel_rad_s = (k % 2) ? PS_BRAKE_MAX_FLYWHEEL_RAD_S : -PS_BRAKE_MAX_FLYWHEEL_RAD_S;
        (void)step(0.0, 0.0);
        PS_CHECK_LE(fabs(c.accel_f), 2.0 * PS_BRAKE_MAX_FLYWHEEL_RAD_S / m.dt_s);
    }
}

/* A crank rocking back and forth across a top dead centre completes no
 * revolution (pedalsim/can_stream.h crank events: the unwrapped angle
 * reaching the next multiple of 2 pi above the last event); the forward
 * revolution after it is one revolution, its work and time whole. */
static void rev_meter_counts_forward_revolutions(void)
{
    ps_rev_meter rm;
    const double dt = 0.01;
    double a = 0.5, work = 0.0, time = 0.0;
    int k, revs = 0;
    ps_rev_meter_reset(&rm);
    /* first, partial revolution up to 2 pi */
    while (a < TWO_PI + 0.05) {
        revs += ps_rev_meter_add(&rm, a, 100.0, dt);
        a += 0.1;
    }
    PS_CHECK_EQ_INT(revs, 0);
    /* rock: 0.3 rad back (below 2 pi), 0.3 forward, five times */
    for (k = 0; k < 30; k++) {
        a += (k % 6) < 3 ? -0.1 : 0.1;
        revs += ps_rev_meter_add(&rm, a, 10.0, dt);
        work += 10.0 * dt;
        time += dt;
    }
    PS_CHECK_EQ_INT(revs, 0);
    /* then forward to the next top dead centre, 4 pi */
    while (revs == 0 && a < 3.0 * TWO_PI) {
        a += 0.1;
        revs += ps_rev_meter_add(&rm, a, 200.0, dt);
        work += 200.0 * dt;
        time += dt;
    }
    PS_CHECK_EQ_INT(revs, 1);
    PS_CHECK(a >= 2.0 * TWO_PI && a < 2.0 * TWO_PI + 0.1);
    PS_CHECK_NEAR(rm.rev_time_s, time, 1e-9);
    PS_CHECK_NEAR(rm.rev_power_W, work / time, 1e-9);
}

int main(void)
{
    PS_RUN(command_ranges_and_limit);
    PS_RUN(parameter_ranges);
    PS_RUN(erg_ramp_and_seed);
    PS_RUN(erg_guard_threshold);
    PS_RUN(erg_guard_holds_torque_while_falling);
    PS_RUN(erg_stall_timer);
    PS_RUN(erg_power_matching);
    PS_RUN(sim_law);
    PS_RUN(accel_filter_bounded);
    PS_RUN(rev_meter_counts_forward_revolutions);
    return ps_test_summary("test_brake_law");
}
