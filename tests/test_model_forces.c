/* test_model_forces.c - the applied-force laws of model.h "Forces" against
 * their closed forms, one state at a time (ps_model_deriv's power
 * integrands: test_model_power ties each power to its generalised force
 * through the work-energy theorem, so a law checked here through its power
 * is checked in the equations of motion too):
 *  - ergometer crank bearing and trainer flywheel bearing, smoothed Coulomb
 *    + viscous, T = -(T_c w / sqrt(w^2 + w0^2) + b w), and the brake
 *    T = -T_b w / sqrt(w^2 + w0^2), at rates of both signs, below and above
 *    w0 = friction_smooth_rad_s;
 *  - track: wheel-bearing loss P = v (91 + 8.7 v) 1e-3 W for both wheels
 *    (Dahn et al. 1991, docs/model.md), aerodynamic drag 0.5 rho CdA |v|^3,
 *    rolling resistance C_rr F_z v;
 *  - track: the tyre outputs (fx = Magic Formula of the reported slip, slip
 *    = deflection / relaxation length) and the axle geometry of the static
 *    initial state (each tyre's load = k * its penetration at the axle
 *    positions given by the parameters). */
#include <math.h>

#include "pedalsim/error.h"
#include "pedalsim/excitation.h"
#include "pedalsim/sim.h"
#include "pedalsim/tyre.h"
#include "ps_test.h"

static const double rates[] = {-3.0, -0.2, 0.05, 0.5, 2.0, 15.0};
#define N_RATES (sizeof rates / sizeof rates[0])

/* smoothed sign of model.h "Forces" */
static double ssign(double w, double w0)
{
    return w / sqrt(w * w + w0 * w0);
}

/* The state of `kind` at the default posture, losses on, with the rotor
 * rate (crank for the ergometer, flywheel for the trainer) set to w. */
static int rotor_eval(ps_model_kind kind, const ps_params *p, double w, double brake,
                      ps_model_eval *ev)
{
    ps_model m;
    ps_inputs in = {{0.0}, {0.0}, 0.0};
    double x[PS_MODEL_MAX_X], xd[PS_MODEL_MAX_X];
    int rc = ps_model_init(&m, p, kind);
    if (rc == PS_OK) {
        rc = ps_model_initial_state(&m, x);
    }
    if (rc != PS_OK) {
        return rc;
    }
    x[m.x_qd + (kind == PS_MODEL_TRAINER ? m.q_rear : m.q_crank)] = w;
    in.brake_torque_Nm = brake;
    return ps_model_deriv(&m, x, &in, xd, ev);
}

static void rotor_laws(ps_model_kind kind, const char *name, double tc, double b)
{
    ps_params p;
    double worst_f = 0.0, worst_b = 0.0;
    const double tb = 12.5;
    size_t k;
    ps_params_default(&p);
    if (kind == PS_MODEL_TRAINER) {
        p.trainer_coulomb_Nm = tc;
        p.trainer_viscous_Nms = b;
    } else {
        p.ergo_coulomb_Nm = tc;
        p.ergo_viscous_Nms = b;
    }
    for (k = 0; k < N_RATES; k++) {
        const double w = rates[k], w0 = p.friction_smooth_rad_s;
        const double pf = (tc * ssign(w, w0) + b * w) * w, pb = tb * ssign(w, w0) * w;
        ps_model_eval ev;
        PS_CHECK_EQ_INT(rotor_eval(kind, &p, w, tb, &ev), PS_OK);
        worst_f = fmax(worst_f, fabs(ev.power_W[PS_QUAD_L_FRICTION] - pf) / (1.0 + fabs(pf)));
        worst_b = fmax(worst_b, fabs(ev.power_W[PS_QUAD_L_BRAKE] - pb) / (1.0 + fabs(pb)));
        PS_CHECK(ev.power_W[PS_QUAD_L_FRICTION] >= 0.0 && ev.power_W[PS_QUAD_L_BRAKE] >= 0.0);
    }
    PS_INFO("%s: bearing (T_c %.2f N*m, b %.3f N*m*s) and brake (%.1f N*m) loss power at "
            "%d rates in -3..15 rad/s (w0 %.2f rad/s) vs the closed forms: max rel. diff %.1e, "
            "%.1e", name, tc, b, tb, (int)N_RATES, p.friction_smooth_rad_s, worst_f, worst_b);
    PS_CHECK_LE(worst_f, 1e-14);
    PS_CHECK_LE(worst_b, 1e-14);
    /* the switch: no bearing loss with losses off, the brake still acts */
    p.losses_enable = 0.0;
    {
        ps_model_eval ev;
        PS_CHECK_EQ_INT(rotor_eval(kind, &p, 2.0, tb, &ev), PS_OK);
        PS_CHECK(ev.power_W[PS_QUAD_L_FRICTION] == 0.0);
        PS_CHECK_NEAR(ev.power_W[PS_QUAD_L_BRAKE], tb * ssign(2.0, p.friction_smooth_rad_s) * 2.0,
                      1e-12);
    }
}

static void ergometer_bearing_and_brake(void)
{
    rotor_laws(PS_MODEL_ERGOMETER, "ergometer crank", 0.5, 0.02);
    rotor_laws(PS_MODEL_ERGOMETER, "ergometer crank", 3.0, 0.4);
}

static void trainer_bearing_and_brake(void)
{
    rotor_laws(PS_MODEL_TRAINER, "trainer flywheel", 0.2, 0.005);
    rotor_laws(PS_MODEL_TRAINER, "trainer flywheel", 1.5, 0.1);
}

/* Track model rolling at `rpm` on the default gear from its initial state
 * (pitch rate 0, wheels rolling, tyre deflections as given). */
static int track_eval(const ps_params *p, double rpm, const double u[2], ps_model *m,
                      double *x, ps_model_eval *ev)
{
    ps_params q = *p;
    double xd[PS_MODEL_MAX_X];
    int rc;
    q.init_cadence_rpm = rpm;
    rc = ps_model_init(m, &q, PS_MODEL_TRACK);
    if (rc == PS_OK) {
        rc = ps_model_initial_state(m, x);
    }
    if (rc != PS_OK) {
        return rc;
    }
    x[m->x_tyre] = u[0];
    x[m->x_tyre + 1] = u[1];
    return ps_model_deriv(m, x, NULL, xd, ev);
}

static void track_resistances(void)
{
    static const double rpm[] = {20.0, 60.0, 110.0};
    const double u0[2] = {0.0, 0.0};
    double worst_bearing = 0.0, worst_drag = 0.0, worst_roll = 0.0, v_max = 0.0;
    size_t k;
    for (k = 0; k < sizeof rpm / sizeof rpm[0]; k++) {
        ps_params p;
        ps_model m;
        ps_model_eval ev;
        double x[PS_MODEL_MAX_X], v, wr, sg, ref;
        int w;
        ps_params_default(&p);
        /* wheel bearings alone */
        p.bearing_loss_enable = 1.0;
        PS_CHECK_EQ_INT(track_eval(&p, rpm[k], u0, &m, x, &ev), PS_OK);
        PS_CHECK(x[m.x_qd + m.q_pitch] == 0.0);
        wr = x[m.x_qd + m.q_rear];
        v = p.wheel_radius_m * wr; /* both wheels roll at this tread speed */
        sg = ssign(wr, p.friction_smooth_rad_s);
        ref = v * (91.0 + 8.7 * v) * 1e-3 * sg; /* Dahn: both wheels */
        worst_bearing = fmax(worst_bearing, fabs(ev.power_W[PS_QUAD_L_FRICTION] - ref) / ref);
        v_max = fmax(v_max, v);
        /* drag alone, at the chassis COM (moving with the frame, pitch rate 0) */
        p.bearing_loss_enable = 0.0;
        p.drag_cda_m2 = 0.35;
        p.air_density_kg_m3 = 1.1;
        PS_CHECK_EQ_INT(track_eval(&p, rpm[k], u0, &m, x, &ev), PS_OK);
        v = x[m.x_qd + m.q_x];
        ref = 0.5 * 1.1 * 0.35 * v * v * v;
        worst_drag = fmax(worst_drag, fabs(ev.power_W[PS_QUAD_L_FRICTION] - ref) / ref);
        /* rolling resistance alone: C_rr F_z per wheel at the tread speed */
        p.drag_cda_m2 = 0.0;
        p.rolling_crr = 0.006;
        PS_CHECK_EQ_INT(track_eval(&p, rpm[k], u0, &m, x, &ev), PS_OK);
        ref = 0.0;
        for (w = 0; w < 2; w++) {
            const double om = x[m.x_qd + (w == 0 ? m.q_rear : m.q_front)];
            ref += 0.006 * ev.tyre_fz_N[w] * p.wheel_radius_m * om *
                   ssign(om, p.friction_smooth_rad_s);
        }
        worst_roll = fmax(worst_roll, fabs(ev.power_W[PS_QUAD_L_FRICTION] - ref) / ref);
    }
    PS_INFO("track at 20 / 60 / 110 rpm (up to %.2f m/s): wheel-bearing loss vs Dahn's "
            "v (91 + 8.7 v) mW, drag vs 0.5 rho CdA v^3, rolling vs C_rr F_z v: max rel. "
            "diff %.1e, %.1e, %.1e", v_max, worst_bearing, worst_drag, worst_roll);
    PS_CHECK_LE(worst_bearing, 1e-13);
    PS_CHECK_LE(worst_drag, 1e-13);
    PS_CHECK_LE(worst_roll, 1e-13);
}

/* tyre.h: above V_low the longitudinal force is MF(F_z, u / sigma), and the
 * model reports the transient slip u / sigma. */
static void track_tyre_outputs(void)
{
    static const double u[][2] = {{0.004, -0.003}, {0.03, 0.012}, {-0.02, 0.05}};
    ps_params p;
    double worst = 0.0;
    size_t k;
    ps_params_default(&p);
    for (k = 0; k < sizeof u / sizeof u[0]; k++) {
        ps_model m;
        ps_model_eval ev;
        double x[PS_MODEL_MAX_X];
        int w;
        PS_CHECK_EQ_INT(track_eval(&p, 90.0, u[k], &m, x, &ev), PS_OK);
        PS_CHECK(x[m.x_qd + m.q_x] > 2.0 * p.tyre_v_low_m_s);
        for (w = 0; w < 2; w++) {
            const double slip = u[k][w] / p.tyre_relax_m;
            PS_CHECK(ev.tyre_fz_N[w] > 100.0);
            PS_CHECK_NEAR(ev.tyre_slip[w], slip, 1e-15);
            worst = fmax(worst, fabs(ev.tyre_fx_N[w] - ps_tyre_mf(&m.tyre, ev.tyre_fz_N[w], slip)));
        }
    }
    PS_INFO("track at 90 rpm, tyre deflections up to 5 cm: slip = u / sigma, |fx - MF(F_z, "
            "slip)| at most %.1e N", worst);
    PS_CHECK_LE(worst, 1e-9);
    /* and through ps_sim's outputs during a start (above V_low after ~1 s) */
    {
        static ps_sim sim;
        ps_inputs in = {{0.0}, {0.0}, 0.0};
        ps_outputs o;
        double worst_sim = 0.0, slip_max = 0.0;
        int i, n = 0, w;
        PS_CHECK_EQ_INT(ps_sim_init(&sim, &p, PS_MODEL_TRACK, 1e-3, PS_RK_RK4), PS_OK);
        o = sim.out;
        for (i = 0; i < 3000; i++) {
            ps_excitation_builtin(&p, o.crank_angle_rad, in.u);
            PS_CHECK_EQ_INT(ps_sim_step(&sim, &in, &o), PS_OK);
            if (o.speed_m_s < 1.5 * p.tyre_v_low_m_s) {
                continue;
            }
            for (w = 0; w < 2; w++) {
                worst_sim = fmax(worst_sim, fabs(o.tyre_fx_N[w] -
                                                 ps_tyre_mf(&sim.model.tyre, o.tyre_fz_N[w],
                                                            o.tyre_slip[w])));
                slip_max = fmax(slip_max, fabs(o.tyre_slip[w]));
            }
            n++;
        }
        PS_INFO("3-s start, %d steps above 1.5 V_low: |fx - MF(F_z, slip)| at most %.1e N "
                "(|slip| up to %.4f)", n, worst_sim, slip_max);
        PS_CHECK(n > 500);
        PS_CHECK(slip_max > 1e-3);
        PS_CHECK_LE(worst_sim, 1e-9);
    }
}

/* The static initial state: each tyre carries k times its penetration at
 * its axle, with the axle positions from the parameters (rear and front
 * given different heights here), and the two loads carry the whole weight
 * and its moment about the BB (model.h ps_model_initial_state): the total
 * centre of mass from the chassis (ps_derived) and the six leg segments
 * (their COMs from the joint positions of the state, docs/conventions.md). */
static void track_axle_geometry(void)
{
    static ps_sim sim;
    ps_params p;
    const ps_outputs *o;
    double z, s, c, fz_sum = 0.0, moment = 0.0, mx, mz, mtot, com_x;
    int w, side;
    ps_params_default(&p);
    p.front_axle_z_m = 0.03;
    p.rear_axle_x_m = -0.40;
    PS_CHECK_EQ_INT(ps_sim_init(&sim, &p, PS_MODEL_TRACK, 1e-3, PS_RK_RK4), PS_OK);
    o = ps_sim_outputs(&sim);
    z = sim.x[sim.model.x_q + sim.model.q_z];
    s = sin(o->frame_pitch_rad);
    c = cos(o->frame_pitch_rad);
    for (w = 0; w < 2; w++) {
        const double ax = w == 0 ? p.rear_axle_x_m : p.front_axle_x_m;
        const double az = w == 0 ? p.rear_axle_z_m : p.front_axle_z_m;
        const double pen = p.tyre_free_radius_m - (z + s * ax + c * az);
        PS_CHECK_NEAR(o->tyre_fz_N[w], p.tyre_kz_N_m * pen, 1e-9 * p.tyre_kz_N_m * pen);
        fz_sum += o->tyre_fz_N[w];
    }
    PS_CHECK_NEAR(fz_sum, sim.model.d.tyre_static_load_N, 1e-9 * fz_sum);
    /* first moment (frame coordinates) of everything the tyres carry */
    {
        const ps_derived *d = &sim.model.d;
        mtot = d->chassis_mass_kg + 2.0 * (d->thigh_mass_kg + d->shank_mass_kg + d->foot_mass_kg);
        mx = d->chassis_mass_kg * d->chassis_com_x_m;
        mz = d->chassis_mass_kg * d->chassis_com_z_m;
        for (side = 0; side < 2; side++) {
            const double *q = sim.x + sim.model.x_q + sim.model.q_leg[side];
            const double kx = p.hip_x_m + d->thigh_length_m * cos(q[0]);
            const double kz = p.hip_z_m + d->thigh_length_m * sin(q[0]);
            const double ax = kx + d->shank_length_m * cos(q[1]);
            const double az = kz + d->shank_length_m * sin(q[1]);
            mx += d->thigh_mass_kg * (p.hip_x_m + d->thigh_com_m * cos(q[0]));
            mz += d->thigh_mass_kg * (p.hip_z_m + d->thigh_com_m * sin(q[0]));
            mx += d->shank_mass_kg * (kx + d->shank_com_m * cos(q[1]));
            mz += d->shank_mass_kg * (kz + d->shank_com_m * sin(q[1]));
            mx += d->foot_mass_kg *
                  (ax + cos(q[2]) * p.foot_com_x_m - sin(q[2]) * p.foot_com_z_m);
            mz += d->foot_mass_kg *
                  (az + sin(q[2]) * p.foot_com_x_m + cos(q[2]) * p.foot_com_z_m);
        }
    }
    com_x = (c * mx - s * mz) / mtot; /* world x of the COM relative to the BB */
    for (w = 0; w < 2; w++) {
        const double ax = w == 0 ? p.rear_axle_x_m : p.front_axle_x_m;
        const double az = w == 0 ? p.rear_axle_z_m : p.front_axle_z_m;
        moment += o->tyre_fz_N[w] * (c * ax - s * az);
    }
    PS_CHECK_NEAR(fz_sum, mtot * p.gravity_m_s2, 1e-9 * fz_sum);
    PS_CHECK_NEAR(moment, mtot * p.gravity_m_s2 * com_x, 1e-9 * fz_sum);
    PS_INFO("front axle 3 cm above the BB, rear 6 cm: at rest pitch %.5f rad, loads %.1f / "
            "%.1f N, each k * penetration at its axle; about the BB the loads' moment %.4f N*m, "
            "the weight's %.4f N*m (COM %.4f m ahead)", o->frame_pitch_rad, o->tyre_fz_N[0],
            o->tyre_fz_N[1], moment, mtot * p.gravity_m_s2 * com_x, com_x);
}

int main(void)
{
    PS_RUN(ergometer_bearing_and_brake);
    PS_RUN(trainer_bearing_and_brake);
    PS_RUN(track_resistances);
    PS_RUN(track_tyre_outputs);
    PS_RUN(track_axle_geometry);
    return ps_test_summary("model_forces");
}
