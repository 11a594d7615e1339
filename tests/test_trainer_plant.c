/* test_trainer_plant.c - the trainer plant (pedalsim/trainer.h): parameter
 * table, eddy-current limit law, actuator lag, virtual speed, road physics
 * against an independent evaluation, and the plant driving the trainer
 * model (brake work seen by the model = plant torque x flywheel speed). */
#include <math.h>
#include <string.h>

#include "pedalsim/error.h"
#include "pedalsim/excitation.h"
#include "pedalsim/sim.h"
#include "pedalsim/trainer.h"
#include "ps_test.h"

#define RPM (2.0 * M_PI / 60.0)

static void params_table(void)
{
    ps_trainer_params tp;
    size_t i, bad = 99;
    ps_trainer_params_default(&tp);
    PS_CHECK_EQ_INT(ps_trainer_params_check(&tp, &bad), PS_OK);
    PS_CHECK(ps_trainer_params_count() >= 12);
    for (i = 0; i < ps_trainer_params_count(); i++) {
        const ps_trainer_param_desc *d = ps_trainer_params_desc_at(i);
        PS_CHECK(d != NULL && d->source != NULL && d->source[0] != '\0');
        PS_CHECK(ps_trainer_params_find(d->name) == d);
        PS_CHECK(ps_trainer_params_get(&tp, d) == d->def);
    }
    PS_CHECK(ps_trainer_params_desc_at(ps_trainer_params_count()) == NULL);
    PS_CHECK_EQ_INT(ps_trainer_params_set(&tp, "trainer_brake_tau_s", 0.02), PS_OK);
    PS_CHECK(tp.trainer_brake_tau_s == 0.02);
    PS_CHECK_EQ_INT(ps_trainer_params_set(&tp, "trainer_brake_tau_s", 0.0), PS_ERR_RANGE);
    PS_CHECK_EQ_INT(ps_trainer_params_set(&tp, "trainer_brake_tau_s", NAN), PS_ERR_NONFINITE);
    PS_CHECK_EQ_INT(ps_trainer_params_set(&tp, "trainer_inertia_emulation", 0.5), PS_ERR_RANGE);
    PS_CHECK_EQ_INT(ps_trainer_params_set(&tp, "no_such_thing", 1.0), PS_ERR_UNKNOWN);
    PS_CHECK_EQ_INT(ps_trainer_params_set(NULL, "trainer_crr", 1.0), PS_ERR_ARG);
    PS_CHECK(tp.trainer_brake_tau_s == 0.02); /* unchanged by the failures */
    tp.trainer_crr = -1.0;
    PS_CHECK_EQ_INT(ps_trainer_params_check(&tp, &bad), PS_ERR_RANGE);
    PS_CHECK(strcmp(ps_trainer_params_desc_at(bad)->name, "trainer_crr") == 0);
}

static void eddy_current_law(void)
{
    ps_trainer_params tp;
    double wc, tpk, w, prev = -1.0, slope;
    int mono = 1;
    ps_trainer_params_default(&tp);
    wc = tp.trainer_brake_crit_rpm * RPM;
    tpk = tp.trainer_brake_max_Nm;
    PS_CHECK(ps_trainer_brake_limit_Nm(&tp, 0.0) == 0.0);
    PS_CHECK(ps_trainer_brake_limit_Nm(&tp, NAN) == 0.0);
    /* Wouterse: T = T_pk 2x / (1 + x^2) below omega_c, held above */
    for (w = 0.0; w <= 3.0 * wc; w += wc / 200.0) {
        const double x = w / wc;
        const double want = x < 1.0 ? tpk * 2.0 * x / (1.0 + x * x) : tpk;
        const double got = ps_trainer_brake_limit_Nm(&tp, w);
        PS_CHECK_NEAR(got, want, 1e-12 * tpk);
        PS_CHECK(ps_trainer_brake_limit_Nm(&tp, -w) == got);
        if (got < prev) {
            mono = 0;
        }
        prev = got;
    }
    PS_CHECK(mono);
    PS_CHECK_NEAR(ps_trainer_brake_limit_Nm(&tp, wc), tpk, 1e-12);
    PS_CHECK_NEAR(ps_trainer_brake_limit_Nm(&tp, wc * (1.0 - 1e-9)), tpk, 1e-6);
    /* linear rise from standstill: slope 2 T_pk / omega_c */
    slope = ps_trainer_brake_limit_Nm(&tp, 1e-3) / 1e-3;
    PS_CHECK_NEAR(slope, 2.0 * tpk / wc, 1e-6 * slope);
    PS_INFO("T_lim: %.2f N*m at 2 rpm, %.1f at 90 rpm cadence x 4 (360 rpm), %.1f at 50 x 4",
            ps_trainer_brake_limit_Nm(&tp, 2.0 * RPM), ps_trainer_brake_limit_Nm(&tp, 360.0 * RPM),
            ps_trainer_brake_limit_Nm(&tp, 200.0 * RPM));
}

static ps_outputs at_cadence(double rpm)
{
    ps_outputs o;
    memset(&o, 0, sizeof o);
    o.cadence_rpm = rpm;
    o.crank_rate_rad_s = rpm * RPM;
    return o;
}

static void lag_limit_and_speed(void)
{
    ps_trainer_params tp;
    ps_params p;
    ps_trainer tr;
    ps_outputs fast = at_cadence(90.0), slow = at_cadence(2.0);
    const double dt = 1e-3;
    double b = 0.0;
    int k, k63 = -1;
    ps_params_default(&p);
    ps_trainer_params_default(&tp);
    PS_CHECK_EQ_INT(ps_trainer_init(&tr, &tp, &p, dt), PS_OK);
    /* step response of the actuator: 1 - exp(-t / tau), exactly per step */
    for (k = 1; k <= 300; k++) {
        b = ps_trainer_step(&tr, 10.0, &fast);
        PS_CHECK_NEAR(b, 10.0 * (1.0 - exp(-k * dt / tp.trainer_brake_tau_s)), 1e-9);
        if (k63 < 0 && b >= 10.0 * (1.0 - exp(-1.0))) {
            k63 = k;
        }
    }
    PS_CHECK_EQ_INT(k63, (int)lround(tp.trainer_brake_tau_s / dt));
    PS_INFO("actuator: 63 %% of a 10 N*m step after %d steps (tau %.3f s)", k63,
            tp.trainer_brake_tau_s);
    /* the limit binds at once at low speed, the lag state keeps its value */
    b = ps_trainer_step(&tr, 10.0, &slow);
    PS_CHECK_NEAR(b, ps_trainer_brake_limit_Nm(&tp, 2.0 * 4.0 * RPM), 1e-12);
    PS_CHECK(tr.torque_lag_Nm > 9.9);
    b = ps_trainer_step(&tr, 10.0, &fast);
    PS_CHECK(b > 9.9);
    /* command clamping */
    ps_trainer_reset(&tr);
    for (k = 0; k < 2000; k++) {
        b = ps_trainer_step(&tr, 1e6, &fast);
    }
    PS_CHECK_NEAR(b, ps_trainer_brake_limit_Nm(&tp, 360.0 * RPM), 1e-9);
    PS_CHECK(tr.torque_cmd_Nm == tp.trainer_brake_max_Nm);
    /* a crank rate that is not finite reads as 0 (trainer.h) */
    {
        ps_outputs odd = fast;
        odd.crank_rate_rad_s = INFINITY;
        PS_CHECK(ps_trainer_step(&tr, 10.0, &odd) == 0.0);
        PS_CHECK(tr.flywheel_rad_s == 0.0 && tr.speed_m_s == 0.0 && tr.limit_Nm == 0.0);
        odd.crank_rate_rad_s = NAN;
        PS_CHECK(ps_trainer_step(&tr, 10.0, &odd) == 0.0 && tr.limit_Nm == 0.0);
        PS_CHECK(ps_trainer_brake_limit_Nm(&tp, INFINITY) == tp.trainer_brake_max_Nm);
    }
    ps_trainer_reset(&tr);
    PS_CHECK(ps_trainer_step(&tr, NAN, &fast) == 0.0);
    PS_CHECK(ps_trainer_step(&tr, -5.0, &fast) == 0.0);
    /* virtual speed and flywheel speed; a geared flywheel */
    PS_CHECK_NEAR(ps_trainer_flywheel_rad_s(&tr, &fast), 90.0 * RPM * p.gear_ratio, 1e-12);
    PS_CHECK_NEAR(tr.speed_m_s, 90.0 * RPM * p.gear_ratio * tp.trainer_wheel_radius_m, 1e-12);
    tp.trainer_flywheel_ratio = 3.0;
    PS_CHECK_EQ_INT(ps_trainer_init(&tr, &tp, &p, dt), PS_OK);
    for (k = 0; k < 3000; k++) {
        b = ps_trainer_step(&tr, 5.0, &fast);
    }
    PS_CHECK_NEAR(b, 15.0, 1e-9); /* axle torque = ratio x flywheel torque */
    PS_CHECK_NEAR(tr.flywheel_rad_s, 3.0 * 90.0 * RPM * p.gear_ratio, 1e-12);
    PS_CHECK_NEAR(tr.speed_m_s, 90.0 * RPM * p.gear_ratio * tp.trainer_wheel_radius_m, 1e-12);
    /* bad arguments */
    PS_CHECK_EQ_INT(ps_trainer_init(&tr, &tp, &p, 0.0), PS_ERR_RANGE);
    PS_CHECK_EQ_INT(ps_trainer_init(&tr, &tp, &p, NAN), PS_ERR_NONFINITE);
    PS_CHECK_EQ_INT(ps_trainer_init(NULL, &tp, &p, dt), PS_ERR_ARG);
    /* the step's range [1e-6, 0.02] s includes its ends */
    PS_CHECK_EQ_INT(ps_trainer_init(&tr, &tp, &p, 0.02), PS_OK);
    PS_CHECK_EQ_INT(ps_trainer_init(&tr, &tp, &p, 1e-6), PS_OK);
    PS_CHECK_EQ_INT(ps_trainer_init(&tr, &tp, &p, 0.0201), PS_ERR_RANGE);
    tp.trainer_brake_max_Nm = -1.0;
    PS_CHECK_EQ_INT(ps_trainer_init(&tr, &tp, &p, dt), PS_ERR_RANGE);
}

/* The road formula written out independently (no smoothing far from 0). */
static double road_ref(double grade, double crr, double cda, double wind, double m, double g,
                       double v)
{
    const double beta = atan(grade);
    return 0.5 * cda * (v + wind) * fabs(v + wind) + m * g * (crr * cos(beta) + sin(beta));
}

static void road_physics(void)
{
    ps_trainer_params tp;
    ps_params p;
    ps_road r;
    double worst = 0.0;
    int i;
    ps_params_default(&p);
    ps_trainer_params_default(&tp);
    ps_road_from_params(&r, &tp, &p);
    PS_CHECK_EQ_INT(ps_road_check(&r), PS_OK);
    PS_CHECK(r.mass_kg == 85.0 && r.crr == 0.004 && r.cda_rho_kg_m == 0.51 && r.grade == 0.0);
    for (i = 0; i < 200; i++) {
        const double v = 1.0 + 0.1 * i;
        r.grade = -0.1 + 0.002 * i;
        r.wind_m_s = -5.0 + 0.05 * i;
        {
            const double want = road_ref(r.grade, r.crr, r.cda_rho_kg_m, r.wind_m_s, r.mass_kg,
                                         r.gravity_m_s2, v);
            const double got = ps_road_force_N(&r, v);
            /* the smoothed rolling sign differs by < 0.5 (0.1/v)^2 */
            const double tol = 1e-9 * fabs(want) + r.mass_kg * 9.81 * r.crr * 0.5 * 0.01 / (v * v);
            PS_CHECK_NEAR(got, want, tol);
            PS_CHECK_NEAR(ps_road_power_W(&r, v), got * v, 1e-9 * fabs(got * v) + 1e-12);
            if (fabs(got - want) > worst) {
                worst = fabs(got - want);
            }
        }
    }
    PS_INFO("road force vs the formula: max difference %.2e N over 200 (v, grade, wind)", worst);
    /* 8 %, 30 km/h, FE-C defaults: a hand-checked number */
    r.grade = 0.08;
    r.wind_m_s = 0.0;
    PS_INFO("85 kg at 8 %%, 30 km/h: %.1f W", ps_road_power_W(&r, 30.0 / 3.6));
    PS_CHECK_NEAR(ps_road_power_W(&r, 30.0 / 3.6), 30.0 / 3.6 * (0.255 * (30.0 / 3.6) * (30.0 / 3.6) +
                                                                  85.0 * 9.81 * 0.0837323),
                  0.05);
    PS_CHECK_NEAR(ps_road_effective_mass_kg(&r), 85.0 + 0.18 / (0.334 * 0.334), 1e-12);
    /* rolling resistance and drag oppose motion both ways, smoothly through 0 */
    r.grade = 0.0;
    PS_CHECK(ps_road_force_N(&r, 0.0) == 0.0);
    PS_CHECK(ps_road_force_N(&r, -3.0) == -ps_road_force_N(&r, 3.0));
    r.grade = 2.0;
    PS_CHECK_EQ_INT(ps_road_check(&r), PS_ERR_RANGE);
    /* the ranges of pedalsim/trainer.h, ends included: grade [-1, 1], wind
     * [-50, 50] m/s, mass (0, 1000] kg */
    {
        const ps_road ok = r;
        r.grade = -1.0;
        PS_CHECK_EQ_INT(ps_road_check(&r), PS_OK);
        r.grade = 1.0;
        PS_CHECK_EQ_INT(ps_road_check(&r), PS_OK);
        r.grade = -1.0001;
        PS_CHECK_EQ_INT(ps_road_check(&r), PS_ERR_RANGE);
        r = ok;
        r.grade = 0.0;
        r.wind_m_s = 50.0;
        PS_CHECK_EQ_INT(ps_road_check(&r), PS_OK);
        r.wind_m_s = 50.01;
        PS_CHECK_EQ_INT(ps_road_check(&r), PS_ERR_RANGE);
        r.wind_m_s = -50.01;
        PS_CHECK_EQ_INT(ps_road_check(&r), PS_ERR_RANGE);
        r.wind_m_s = 0.0;
        r.mass_kg = 1000.0;
        PS_CHECK_EQ_INT(ps_road_check(&r), PS_OK);
        r.mass_kg = 0.0;
        PS_CHECK_EQ_INT(ps_road_check(&r), PS_ERR_RANGE);
        r = ok;
    }
    r.grade = 2.0;
    r.grade = NAN;
    PS_CHECK_EQ_INT(ps_road_check(&r), PS_ERR_NONFINITE);
    PS_CHECK_EQ_INT(ps_road_check(NULL), PS_ERR_ARG);
}

/* The plant in front of the trainer model (rider on the built-in pattern
 * at half level): the model's brake loss equals the integral of the plant's
 * axle torque times the axle speed. (A passive rider is not used: with
 * u = 0 the model's floppy ankles let a knee pass through straight within
 * 0.3 s at 90 rpm, a model matter outside this test.) */
static ps_sim sim;
static void plant_drives_model(void)
{
    ps_params p;
    ps_trainer_params tp;
    ps_trainer tr;
    ps_inputs in;
    ps_outputs out;
    const double dt = 1e-3;
    double work = 0.0, prev_b = 0.0, prev_w = 0.0;
    int k, rc = PS_OK;
    ps_params_default(&p);
    p.init_cadence_rpm = 90.0;
    ps_trainer_params_default(&tp);
    PS_CHECK_EQ_INT(ps_sim_init(&sim, &p, PS_MODEL_TRAINER, dt, 3), PS_OK);
    PS_CHECK_EQ_INT(ps_trainer_init(&tr, &tp, &p, dt), PS_OK);
    memset(&in, 0, sizeof in);
    out = *ps_sim_outputs(&sim);
    for (k = 0; k < 2000 && rc == PS_OK; k++) {
        const double b = ps_trainer_step(&tr, 3.0, &out);
        int g;
        ps_excitation_builtin(&p, out.crank_angle_rad, in.u);
        for (g = 0; g < PS_N_GEN; g++) {
            in.u[g] *= 0.5;
        }
        const double w_axle = out.crank_rate_rad_s * p.gear_ratio;
        in.brake_torque_Nm = b;
        if (k > 0) {
            work += 0.5 * (prev_b * prev_w + b * w_axle) * dt; /* trapezoid of b * omega */
        }
        rc = ps_sim_step(&sim, &in, &out);
        prev_b = b;
        prev_w = out.crank_rate_rad_s * p.gear_ratio;
    }
    PS_CHECK_EQ_INT(rc, PS_OK);
    PS_CHECK(out.cadence_rpm > 20.0); /* still turning forward */
    PS_CHECK_NEAR(out.loss_brake_J, work, 0.002 * work);
    PS_INFO("rider at half level from 90 rpm, 3 N*m command: %.1f rpm after 2 s, brake work %.1f J "
            "(plant-side estimate %.1f J)",
            out.cadence_rpm, out.loss_brake_J, work);
}

/* The inertia the plant reports (what SIM's inertia emulation subtracts)
 * is the one the trainer model spins at the axle, measured from the model's
 * kinetic energy: at the same initial state, lowering trainer_inertia_kgm2
 * by dI lowers E by dI w_axle^2 / 2, so I_axle = I_low + 2 dE / w_axle^2.
 * The model's direct-drive trainer has no rear wheel (model.h): the rear
 * wheel's inertia is no part of it. */
static ps_sim sim_lo;
static void plant_inertia_is_the_models(void)
{
    ps_params p, lo;
    ps_trainer_params tp;
    ps_trainer tr;
    double w_axle, de, i_model;
    ps_params_default(&p);
    p.init_cadence_rpm = 90.0;
    p.rear_wheel_inertia_kgm2 = 0.5; /* a heavy wheel that is not on the trainer */
    lo = p;
    lo.trainer_inertia_kgm2 = 0.001;
    ps_trainer_params_default(&tp);
    PS_CHECK_EQ_INT(ps_sim_init(&sim, &p, PS_MODEL_TRAINER, 1e-3, 3), PS_OK);
    PS_CHECK_EQ_INT(ps_sim_init(&sim_lo, &lo, PS_MODEL_TRAINER, 1e-3, 3), PS_OK);
    PS_CHECK_EQ_INT(ps_trainer_init(&tr, &tp, &p, 1e-3), PS_OK);
    w_axle = ps_sim_outputs(&sim)->crank_rate_rad_s * p.gear_ratio;
    PS_CHECK(w_axle > 30.0);
    PS_CHECK(ps_sim_outputs(&sim_lo)->crank_rate_rad_s * p.gear_ratio == w_axle);
    de = ps_sim_outputs(&sim)->energy_J - ps_sim_outputs(&sim_lo)->energy_J;
    i_model = lo.trainer_inertia_kgm2 + 2.0 * de / (w_axle * w_axle);
    PS_CHECK_NEAR(i_model, p.trainer_inertia_kgm2, 1e-9);
    PS_CHECK_NEAR(tr.axle_inertia_kgm2, i_model, 1e-9);
    PS_INFO("axle inertia: model %.6f kg*m^2 (from its kinetic energy at %.1f rad/s), plant %.6f",
            i_model, w_axle, tr.axle_inertia_kgm2);
}

/* Energy through the gear, reconstructed on the axle side from the model's
 * outputs alone (not its loss quadratures): the crank passes
 * P_ch = P_crank - J_c w_c a_c to the chain; the axle receives eta P_ch when
 * the crank drives and P_ch / eta when the flywheel back-drives the legs
 * (dead centres); that must equal the flywheel's kinetic-energy change plus
 * the brake's and the bearing's work (model.h friction law). Trapezoids of
 * step-end samples, 1 kHz; the rider on the built-in pattern at 0.2, the
 * brake 8 +- 4 N*m at 0.7 Hz (the flywheel slows down). */
static void axle_energy_balance(void)
{
    ps_params p;
    ps_trainer_params tp;
    ps_trainer tr;
    ps_inputs in;
    ps_outputs out;
    const double dt = 1e-3;
    double w_ax = 0.0, w_sink = 0.0, back = 0.0, prev_ax = 0.0, prev_sink = 0.0, ke0 = 0.0;
    double b = 0.0, ke, w, eta;
    int k, g, rc = PS_OK;
    ps_params_default(&p);
    p.init_cadence_rpm = 90.0;
    eta = p.drive_efficiency;
    ps_trainer_params_default(&tp);
    PS_CHECK_EQ_INT(ps_sim_init(&sim, &p, PS_MODEL_TRAINER, dt, 3), PS_OK);
    PS_CHECK_EQ_INT(ps_trainer_init(&tr, &tp, &p, dt), PS_OK);
    memset(&in, 0, sizeof in);
    out = *ps_sim_outputs(&sim);
    for (k = 0; k <= 4000 && rc == PS_OK; k++) {
        const double pch = out.crank_power_W -
                           p.crank_inertia_kgm2 * out.crank_rate_rad_s * out.crank_accel_rad_s2;
        const double pax = pch > 0.0 ? eta * pch : pch / eta;
        double sm;
        w = out.crank_rate_rad_s * p.gear_ratio;
        sm = w / sqrt(w * w + p.friction_smooth_rad_s * p.friction_smooth_rad_s);
        /* brake held over the step just taken, bearing at the step's end */
        const double sink = (b + p.trainer_coulomb_Nm) * w * sm + p.trainer_viscous_Nms * w * w;
        if (k == 1000) { /* from 1 s: turning forward under load */
            ke0 = 0.5 * p.trainer_inertia_kgm2 * w * w;
            w_ax = w_sink = 0.0;
        } else if (k > 1000) {
            w_ax += 0.5 * (prev_ax + pax) * dt;
            w_sink += 0.5 * (prev_sink + sink) * dt;
            back += pch < 0.0 ? dt : 0.0;
        }
        prev_ax = pax;
        /* the next step's brake, and the brake part of prev_sink for it */
        b = ps_trainer_step(&tr, 8.0 + 4.0 * sin(2.0 * M_PI * 0.7 * out.t_s), &out);
        prev_sink = (b + p.trainer_coulomb_Nm) * w * sm + p.trainer_viscous_Nms * w * w;
        if (k == 4000) {
            break;
        }
        ps_excitation_builtin(&p, out.crank_angle_rad, in.u);
        for (g = 0; g < PS_N_GEN; g++) {
            in.u[g] *= 0.2;
        }
        in.brake_torque_Nm = b;
        rc = ps_sim_step(&sim, &in, &out);
    }
    PS_CHECK_EQ_INT(rc, PS_OK);
    w = out.crank_rate_rad_s * p.gear_ratio;
    ke = 0.5 * p.trainer_inertia_kgm2 * w * w;
    PS_CHECK(back > 0.01); /* the back-driven branch is exercised */
    PS_CHECK(w_sink > 500.0);
    /* 1e-4: measured 2e-5; eta on both branches alike would give 1.1e-4 */
    PS_CHECK_NEAR(w_ax, ke - ke0 + w_sink, 1e-4 * w_ax);
    PS_INFO("1..4 s: axle work %.2f J = flywheel dKE %.2f J + brake and bearing %.2f J "
            "(difference %.3f J); back-driven %.2f s of 3",
            w_ax, ke - ke0, w_sink, w_ax - (ke - ke0 + w_sink), back);
}

int main(void)
{
    PS_RUN(params_table);
    PS_RUN(eddy_current_law);
    PS_RUN(lag_limit_and_speed);
    PS_RUN(road_physics);
    PS_RUN(plant_drives_model);
    PS_RUN(plant_inertia_is_the_models);
    PS_RUN(axle_energy_balance);
    return ps_test_summary("test_trainer_plant");
}
