/* test_model_sim_api.c - the ps_sim contract: argument and input checks
 * (nothing changes on a refused step), init errors, the t = 0 outputs (at
 * rest and rolling), the reach of the legs, terminate, determinism,
 * first-stage reuse being exact. */
#include <math.h>
#include <string.h>

#include "pedalsim/error.h"
#include "pedalsim/excitation.h"
#include "pedalsim/rk.h"
#include "pedalsim/sim.h"
#include "ps_test.h"

static ps_sim a, b;

static void init_errors(void)
{
    ps_params p;
    ps_params_default(&p);
    PS_CHECK_EQ_INT(ps_sim_init(NULL, &p, PS_MODEL_TRACK, 1e-3, PS_RK_RK4), PS_ERR_ARG);
    PS_CHECK_EQ_INT(ps_sim_init(&a, NULL, PS_MODEL_TRACK, 1e-3, PS_RK_RK4), PS_ERR_ARG);
    PS_CHECK_EQ_INT(ps_sim_init(&a, &p, (ps_model_kind)7, 1e-3, PS_RK_RK4), PS_ERR_ARG);
    PS_CHECK_EQ_INT(ps_sim_init(&a, &p, PS_MODEL_TRACK, 1e-3, 9), PS_ERR_ARG);
    PS_CHECK_EQ_INT(ps_sim_init(&a, &p, PS_MODEL_TRACK, 0.0, PS_RK_RK4), PS_ERR_RANGE);
    PS_CHECK_EQ_INT(ps_sim_init(&a, &p, PS_MODEL_TRACK, 0.5, PS_RK_RK4), PS_ERR_RANGE);
    /* sim.h: dt_s in [1e-6, 0.02] s, both ends included */
    PS_CHECK_EQ_INT(ps_sim_init(&a, &p, PS_MODEL_ERGOMETER, 0.02, PS_RK_RK4), PS_OK);
    PS_CHECK_EQ_INT(ps_sim_init(&a, &p, PS_MODEL_ERGOMETER, 0.0201, PS_RK_RK4), PS_ERR_RANGE);
    PS_CHECK_EQ_INT(ps_sim_init(&a, &p, PS_MODEL_ERGOMETER, 1e-6, PS_RK_RK4), PS_OK);
    PS_CHECK_EQ_INT(ps_sim_init(&a, &p, PS_MODEL_ERGOMETER, 0.99e-6, PS_RK_RK4), PS_ERR_RANGE);
    PS_CHECK_EQ_INT(ps_sim_init(&a, &p, PS_MODEL_TRACK, NAN, PS_RK_RK4), PS_ERR_NONFINITE);
    p.gear_ratio = 50.0;
    PS_CHECK_EQ_INT(ps_sim_init(&a, &p, PS_MODEL_TRACK, 1e-3, PS_RK_RK4), PS_ERR_RANGE);
    PS_CHECK(strcmp(ps_params_desc_at(a.bad_param)->name, "gear_ratio") == 0);
    ps_params_default(&p);
    p.hip_z_m = 1.2; /* pedals out of reach */
    PS_CHECK_EQ_INT(ps_sim_init(&a, &p, PS_MODEL_ERGOMETER, 1e-3, PS_RK_RK4), PS_ERR_RANGE);
    PS_CHECK(a.bad_param == (size_t)-1);
    PS_CHECK_EQ_INT(ps_sim_step(&a, &(ps_inputs){{0.0}, {0.0}, 0.0}, NULL), PS_ERR_STATE);
    /* the Baumgarte gains are bounded by the step (sim.h): gain * dt at
     * most PS_SIM_BAUMGARTE_DT_MAX, the bound included; the defaults pass
     * at the largest dt */
    ps_params_default(&p);
    PS_CHECK_EQ_INT(ps_sim_init(&a, &p, PS_MODEL_TRACK, 0.02, PS_RK_RK4), PS_OK);
    p.baumgarte_alpha_1_s = 250.0;
    PS_CHECK_EQ_INT(ps_sim_init(&a, &p, PS_MODEL_ERGOMETER, 1e-3, PS_RK_RK4), PS_OK);
    PS_CHECK_EQ_INT(ps_sim_init(&a, &p, PS_MODEL_ERGOMETER, 1.001e-3, PS_RK_RK4), PS_ERR_RANGE);
    PS_CHECK(strcmp(ps_params_desc_at(a.bad_param)->name, "baumgarte_alpha_1_s") == 0);
    PS_CHECK_EQ_INT(ps_sim_init(&a, &p, PS_MODEL_TRACK, 0.5e-3, PS_RK_RK4), PS_OK);
    ps_params_default(&p);
    p.baumgarte_beta_1_s = 1e4; /* its range's top: fine at 25 us, not at 1 ms */
    PS_CHECK_EQ_INT(ps_sim_init(&a, &p, PS_MODEL_TRAINER, 25e-6, PS_RK_RK4), PS_OK);
    PS_CHECK_EQ_INT(ps_sim_init(&a, &p, PS_MODEL_TRAINER, 1e-3, PS_RK_RK4), PS_ERR_RANGE);
    PS_CHECK(strcmp(ps_params_desc_at(a.bad_param)->name, "baumgarte_beta_1_s") == 0);
    PS_CHECK_EQ_INT(ps_sim_step(&a, &(ps_inputs){{0.0}, {0.0}, 0.0}, NULL), PS_ERR_STATE);
    /* a rolling radius above the unloaded one is named too (it was -1) */
    ps_params_default(&p);
    p.wheel_radius_m = 0.4;
    PS_CHECK_EQ_INT(ps_sim_init(&a, &p, PS_MODEL_TRACK, 1e-3, PS_RK_RK4), PS_ERR_RANGE);
    PS_CHECK(a.bad_param != (size_t)-1 &&
             strcmp(ps_params_desc_at(a.bad_param)->name, "wheel_radius_m") == 0);
    PS_CHECK_EQ_INT(ps_sim_init(&a, &p, PS_MODEL_ERGOMETER, 1e-3, PS_RK_RK4), PS_OK);
    /* a refused re-init stops a running instance (sim.h) */
    PS_CHECK_EQ_INT(ps_sim_step(&a, &(ps_inputs){{0.0}, {0.0}, 0.0}, NULL), PS_OK);
    PS_CHECK_EQ_INT(ps_sim_init(&a, &p, PS_MODEL_ERGOMETER, 0.5, PS_RK_RK4), PS_ERR_RANGE);
    PS_CHECK_EQ_INT(ps_sim_step(&a, &(ps_inputs){{0.0}, {0.0}, 0.0}, NULL), PS_ERR_STATE);
}

/* A refused ps_model_init leaves the model it was given as it was: every
 * check comes before the first write (gear_ratio 6 was written, the derived
 * constants not, before the rolling radius was refused). */
static void model_init_refusal_changes_nothing(void)
{
    static ps_model m, before;
    ps_params p;
    ps_params_default(&p);
    PS_CHECK_EQ_INT(ps_model_init(&m, &p, PS_MODEL_TRACK), PS_OK);
    before = m;
    p.gear_ratio = 6.0;
    p.wheel_radius_m = 0.4;
    PS_CHECK_EQ_INT(ps_model_init(&m, &p, PS_MODEL_TRACK), PS_ERR_RANGE);
    PS_CHECK(memcmp(&m, &before, sizeof m) == 0);
    PS_CHECK(m.p.gear_ratio == 4.0);
}

static void initial_outputs(void)
{
    ps_params p;
    const ps_outputs *o;
    ps_params_default(&p);
    PS_CHECK_EQ_INT(ps_sim_init(&a, &p, PS_MODEL_TRACK, 1e-3, PS_RK_RK4), PS_OK);
    o = ps_sim_outputs(&a);
    PS_CHECK(o->step == 0 && o->t_s == 0.0);
    PS_CHECK_NEAR(o->crank_angle_rad, 75.0 * M_PI / 180.0, 1e-15);
    PS_CHECK(o->cadence_rpm == 0.0 && o->speed_m_s == 0.0 && o->distance_m == 0.0);
    PS_CHECK_LE(o->constraint_pos_m, 1e-15);
    PS_CHECK_NEAR(o->tyre_fz_N[0] + o->tyre_fz_N[1], a.model.d.tyre_static_load_N, 1e-6);
    PS_CHECK(o->energy_residual_J == 0.0 && o->work_in_J == 0.0);
    PS_INFO("track at rest: tyre loads %.1f / %.1f N, BB height %.4f m, pitch %.5f rad",
            o->tyre_fz_N[0], o->tyre_fz_N[1], a.x[a.model.x_q + a.model.q_z],
            o->frame_pitch_rad);
}

/* model.h ps_model_initial_state: crank rate from init_cadence_rpm, the
 * track bike rolling at the matching speed (G * r_e * crank rate, wheels
 * rolling without slip), the virtual speed of the others the same; then
 * 0.5 s of coasting: the distance is the virtual one (crank angle turned
 * x G x r_e, model.h "Virtual speed") or, on the track, the integral of
 * the speed (trapezoidal rule at the step). */
static void initial_outputs_rolling(void)
{
    ps_params p;
    int kind;
    ps_params_default(&p);
    p.init_cadence_rpm = 84.0;
    for (kind = 0; kind < 3; kind++) {
        const ps_outputs *o;
        const double w = 84.0 * 2.0 * M_PI / 60.0;
        const double v = w * p.gear_ratio * p.wheel_radius_m;
        PS_CHECK_EQ_INT(ps_sim_init(&a, &p, (ps_model_kind)kind, 1e-3, PS_RK_RK4), PS_OK);
        o = ps_sim_outputs(&a);
        PS_CHECK_NEAR(o->crank_rate_rad_s, w, 1e-14 * w);
        PS_CHECK_NEAR(o->cadence_rpm, 84.0, 1e-12);
        PS_CHECK_NEAR(o->speed_m_s, v, 1e-14 * v);
        PS_CHECK(o->distance_m == 0.0);
        PS_CHECK(o->frame_heave_m == 0.0);
        if (kind == PS_MODEL_TRACK) {
            const ps_model *m = &a.model;
            const double *qd = a.x + m->x_qd;
            int wh;
            for (wh = 0; wh < 2; wh++) {
                const double spin = qd[wh == 0 ? m->q_rear : m->q_front] - qd[m->q_pitch];
                /* slip speed r_e * spin - v_x = 0: the slip states stay 0 */
                PS_CHECK_NEAR(p.wheel_radius_m * spin, v, 1e-14 * v);
                PS_CHECK(a.xdot_end[m->x_tyre + wh] == 0.0);
            }
            PS_INFO("track rolling start at 84 rpm: %.4f m/s = G r_e w, wheels rolling "
                    "without slip", o->speed_m_s);
        }
        {
            ps_inputs in = {{0.0}, {0.0}, 0.0};
            ps_outputs out = *o;
            const double z_start = a.x[a.model.x_q + (a.model.q_z >= 0 ? a.model.q_z : 0)];
            double integral = 0.0, v_prev = out.speed_m_s;
            int i;
            for (i = 0; i < 500; i++) {
                PS_CHECK_EQ_INT(ps_sim_step(&a, &in, &out), PS_OK);
                integral += 0.5e-3 * (v_prev + out.speed_m_s);
                v_prev = out.speed_m_s;
            }
            if (kind == PS_MODEL_TRACK) {
                PS_CHECK(out.frame_heave_m == a.x[a.model.x_q + a.model.q_z] - z_start);
                PS_CHECK(out.frame_heave_m != 0.0);
                /* the trapezoid error of the tyre-spring vibrations: ~1e-5 */
                PS_CHECK_NEAR(out.distance_m, integral, 1e-4 * integral);
            } else {
                const double turned = out.crank_angle_rad - p.init_crank_angle_rad;
                PS_CHECK_NEAR(out.distance_m, turned * p.gear_ratio * p.wheel_radius_m,
                              1e-12 * out.distance_m);
            }
            PS_CHECK(out.distance_m > 4.0);
            PS_INFO("%s after 0.5 s coasting from 84 rpm: %.4f m (integral of the speed "
                    "%.4f m)", kind == 0 ? "ergometer" : (kind == 1 ? "track" : "trainer"),
                    out.distance_m, integral);
        }
    }
}

/* The pedal is within the leg's reach exactly when the hip-to-ankle
 * distance is at most thigh + shank (docs/conventions.md geometry; the
 * ankle follows from the pedal point and the foot angle): the hip raised
 * to 1 cm short of and 1 cm beyond the reach of the left leg (the pedal at
 * the bottom, half a turn from the right one) at the initial crank angle. */
static void reach_limit(void)
{
    ps_params p;
    ps_derived d;
    double ax, az, reach, dz, s, c;
    ps_params_default(&p);
    ps_params_derive(&p, &d);
    reach = d.thigh_length_m + d.shank_length_m;
    s = sin(p.init_foot_angle_l_rad);
    c = cos(p.init_foot_angle_l_rad);
    ax = -p.crank_length_m * sin(p.init_crank_angle_rad) - (c * p.foot_pedal_x_m -
                                                            s * p.foot_pedal_z_m);
    az = -p.crank_length_m * cos(p.init_crank_angle_rad) - (s * p.foot_pedal_x_m +
                                                            c * p.foot_pedal_z_m);
    dz = sqrt((reach - 0.01) * (reach - 0.01) - (ax - p.hip_x_m) * (ax - p.hip_x_m));
    p.hip_z_m = az + dz;
    PS_CHECK_EQ_INT(ps_sim_init(&a, &p, PS_MODEL_ERGOMETER, 1e-3, PS_RK_RK4), PS_OK);
    PS_CHECK_LE(ps_sim_outputs(&a)->constraint_pos_m, 1e-14);
    PS_INFO("hip at z = %.4f m, 1 cm inside the left leg's reach: left knee %.1f deg",
            p.hip_z_m, ps_sim_outputs(&a)->joint_angle_rad[4] * 180.0 / M_PI);
    dz = sqrt((reach + 0.01) * (reach + 0.01) - (ax - p.hip_x_m) * (ax - p.hip_x_m));
    p.hip_z_m = az + dz;
    PS_CHECK_EQ_INT(ps_sim_init(&a, &p, PS_MODEL_ERGOMETER, 1e-3, PS_RK_RK4), PS_ERR_RANGE);
}

static void bad_inputs_change_nothing(void)
{
    ps_params p;
    ps_inputs in = {{0.0}, {0.0}, 0.0};
    ps_outputs o;
    double x0[PS_MODEL_MAX_X];
    ps_params_default(&p);
    PS_CHECK_EQ_INT(ps_sim_init(&a, &p, PS_MODEL_ERGOMETER, 1e-3, PS_RK_RK4), PS_OK);
    memcpy(x0, a.x, sizeof x0);
    in.u[3] = 1.5;
    PS_CHECK_EQ_INT(ps_sim_step(&a, &in, &o), PS_ERR_RANGE);
    in.u[3] = -0.1;
    PS_CHECK_EQ_INT(ps_sim_step(&a, &in, &o), PS_ERR_RANGE);
    in.u[3] = NAN;
    PS_CHECK_EQ_INT(ps_sim_step(&a, &in, &o), PS_ERR_NONFINITE);
    in.u[3] = 0.0;
    in.joint_torque_Nm[2] = INFINITY;
    PS_CHECK_EQ_INT(ps_sim_step(&a, &in, &o), PS_ERR_NONFINITE);
    in.joint_torque_Nm[2] = 0.0;
    in.brake_torque_Nm = -1.0;
    PS_CHECK_EQ_INT(ps_sim_step(&a, &in, &o), PS_ERR_RANGE);
    PS_CHECK_EQ_INT(ps_sim_step(&a, NULL, &o), PS_ERR_ARG);
    PS_CHECK(memcmp(x0, a.x, sizeof x0) == 0 && a.step == 0);
    in.brake_torque_Nm = 0.0;
    PS_CHECK_EQ_INT(ps_sim_step(&a, &in, NULL), PS_OK); /* out may be NULL */
    PS_CHECK(a.step == 1 && ps_sim_outputs(&a)->step == 1);
    ps_sim_terminate(&a);
    PS_CHECK_EQ_INT(ps_sim_step(&a, &in, &o), PS_ERR_STATE);
}

/* Command torques beyond PS_SIM_MAX_TORQUE_NM are refused before the step
 * (state unchanged): one step of 1e20 N*m used to return PS_OK with the
 * crank at -7e50 rad and an infinite crank power, and 6.6e11 N*m put the
 * crank at 1.1e18 rad (where adding 2 pi no longer changes a double). */
static void command_torques_bounded(void)
{
    ps_params p;
    ps_inputs in = {{0.0}, {0.0}, 0.0};
    ps_outputs o;
    double x0[PS_MODEL_MAX_X];
    const double bad[] = {1e20, 6.5684083557128906e11, -1.0000001e5, 1.7e308};
    size_t c;
    int j;
    ps_params_default(&p);
    PS_CHECK_EQ_INT(ps_sim_init(&a, &p, PS_MODEL_ERGOMETER, 1e-3, PS_RK_RK4), PS_OK);
    memcpy(x0, a.x, sizeof x0);
    for (c = 0; c < sizeof bad / sizeof bad[0]; c++) {
        for (j = 0; j < PS_N_JOINT; j++) {
            memset(&in, 0, sizeof in);
            in.joint_torque_Nm[j] = bad[c];
            PS_CHECK_EQ_INT(ps_sim_step(&a, &in, &o), PS_ERR_RANGE);
        }
    }
    memset(&in, 0, sizeof in);
    in.brake_torque_Nm = 1.0000001e5;
    PS_CHECK_EQ_INT(ps_sim_step(&a, &in, &o), PS_ERR_RANGE);
    PS_CHECK(memcmp(x0, a.x, sizeof x0) == 0 && a.step == 0);
    /* the bound itself is a valid command: finite outputs */
    in.brake_torque_Nm = 0.0;
    in.joint_torque_Nm[0] = PS_SIM_MAX_TORQUE_NM;
    PS_CHECK_EQ_INT(ps_sim_step(&a, &in, &o), PS_OK);
    PS_CHECK(isfinite(o.crank_angle_rad) && isfinite(o.crank_power_W) && isfinite(o.energy_J));
    PS_INFO("one step of %.0e N*m at the right hip: crank %.4g rad, %.4g rad/s, %.4g W",
            PS_SIM_MAX_TORQUE_NM, o.crank_angle_rad, o.crank_rate_rad_s, o.crank_power_W);
}

/* A finite state whose derived outputs overflow fails on that very step
 * (PS_ERR_NONFINITE, the instance stops, *out not written): here a crank
 * angle near DBL_MAX whose virtual distance (angle x gear ratio x wheel
 * radius) is infinite; the state sum stays finite. */
static void nonfinite_output_fails_that_step(void)
{
    ps_params p;
    ps_inputs in = {{0.0}, {0.0}, 0.0};
    ps_outputs o, last;
    int rc;
    ps_params_default(&p);
    PS_CHECK_EQ_INT(ps_sim_init(&a, &p, PS_MODEL_ERGOMETER, 1e-3, PS_RK_RK4), PS_OK);
    PS_CHECK_EQ_INT(ps_sim_step(&a, &in, &o), PS_OK);
    last = *ps_sim_outputs(&a);
    a.x[a.model.x_q + a.model.q_crank] = 1.7e308;
    memset(&o, 0x5A, sizeof o);
    rc = ps_sim_step(&a, &in, &o);
    PS_INFO("crank at 1.7e308 rad: rc %d, fail_step %llu", rc,
            (unsigned long long)a.fail_step);
    PS_CHECK_EQ_INT(rc, PS_ERR_NONFINITE);
    PS_CHECK_EQ_INT(a.fail_step, 2);
    PS_CHECK_EQ_INT(a.fail_code, PS_ERR_NONFINITE);
    PS_CHECK(a.step == 1);
    PS_CHECK(((const unsigned char *)&o)[0] == 0x5A); /* not written */
    PS_CHECK(memcmp(&last, ps_sim_outputs(&a), sizeof last) == 0);
    PS_CHECK_EQ_INT(ps_sim_step(&a, &in, &o), PS_ERR_STATE);
}

/* Identical inputs give identical bits; changing the command torques every
 * step (no first-stage reuse) gives the same result as computing it. */
static void deterministic_and_reuse_exact(void)
{
    ps_params p;
    ps_inputs in = {{0.0}, {0.0}, 0.0};
    ps_outputs oa, ob;
    int i, k;
    ps_params_default(&p);
    PS_CHECK_EQ_INT(ps_sim_init(&a, &p, PS_MODEL_TRACK, 1e-3, PS_RK_RK4), PS_OK);
    PS_CHECK_EQ_INT(ps_sim_init(&b, &p, PS_MODEL_TRACK, 1e-3, PS_RK_RK4), PS_OK);
    for (i = 0; i < 500; i++) {
        for (k = 0; k < PS_N_GEN; k++) {
            in.u[k] = 0.5 + 0.5 * sin(0.01 * i + k);
        }
        in.joint_torque_Nm[0] = i < 250 ? 10.0 : -10.0; /* one change: one extra evaluation */
        PS_CHECK_EQ_INT(ps_sim_step(&a, &in, &oa), PS_OK);
        PS_CHECK_EQ_INT(ps_sim_step(&b, &in, &ob), PS_OK);
    }
    PS_CHECK(memcmp(a.x, b.x, sizeof a.x) == 0);
    PS_CHECK(memcmp(&oa, &ob, sizeof oa) == 0);
    /* the reused first stage equals a fresh evaluation */
    {
        double xd[PS_MODEL_MAX_X];
        PS_CHECK(a.end_valid);
        PS_CHECK_EQ_INT(ps_model_deriv(&a.model, a.x, &in, xd, NULL), PS_OK);
        PS_CHECK(memcmp(xd, a.xdot_end, (size_t)a.model.nx * sizeof xd[0]) == 0);
    }
}

/* The step counter is 64 bits and the time is step * dt exactly, also past
 * 2^32 steps (50 days at 1 ms): the counter set just below 2^32 + 6. */
static void time_beyond_2_32_steps(void)
{
    ps_params p;
    ps_inputs in = {{0.0}, {0.0}, 0.0};
    ps_outputs o;
    const uint64_t n = (1ull << 32) + 5u;
    ps_params_default(&p);
    PS_CHECK_EQ_INT(ps_sim_init(&a, &p, PS_MODEL_ERGOMETER, 1e-3, PS_RK_RK4), PS_OK);
    a.step = n;
    PS_CHECK_EQ_INT(ps_sim_step(&a, &in, &o), PS_OK);
    PS_CHECK(o.step == n + 1u);
    PS_CHECK(o.t_s == (double)(n + 1u) * 1e-3);
    PS_INFO("step %llu: t = %.3f s", (unsigned long long)o.step, o.t_s);
}

typedef struct {
    const ps_model *m;
    const ps_inputs *in;
} rhs_ctx;

static int rhs(void *ctx, const double *x, double *xdot)
{
    const rhs_ctx *c = (const rhs_ctx *)ctx;
    return ps_model_deriv(c->m, x, c->in, xdot, NULL);
}

/* sim.h: a step is one RK step of the whole state with the inputs held,
 * then the projection; the first stage reused from the last step's end
 * evaluation must change nothing. Redone here with ps_rk_step (a fresh
 * first stage every time) and ps_model_project while the excitations, the
 * commands and the brake change in every pattern (some steps all alike,
 * some only the brake, only the commands, only the excitations): the
 * states must agree bit for bit. The projection's energy change, summed
 * here, plus the constraint-power quadrature is work_constraint_J. */
static void steps_are_rk_then_projection(void)
{
    static ps_rk_work w;
    ps_params p;
    ps_inputs in = {{0.0}, {0.0}, 0.0};
    ps_outputs o;
    int kind, i, k, differ = 0;
    double worst_wc = 0.0, proj_max = 0.0;
    ps_params_default(&p);
    for (kind = 0; kind < 3; kind++) {
        double proj_sum = 0.0;
        PS_CHECK_EQ_INT(ps_sim_init(&a, &p, (ps_model_kind)kind, 1e-3, PS_RK_RK4), PS_OK);
        for (i = 0; i < 1200; i++) {
            double x[PS_MODEL_MAX_X], e_rk;
            rhs_ctx c;
            const int phase = (i / 40) % 4; /* which input changes in this block */
            for (k = 0; k < PS_N_GEN; k++) {
                in.u[k] = phase == 3 ? 0.5 + 0.5 * sin(0.05 * i + k) : 0.6;
            }
            for (k = 0; k < PS_N_JOINT; k++) {
                in.joint_torque_Nm[k] = phase == 2 ? 10.0 * sin(0.07 * i + k) : 5.0;
            }
            in.brake_torque_Nm = phase == 1 ? 10.0 + 5.0 * sin(0.1 * i) : 8.0;
            memcpy(x, a.x, sizeof x);
            c.m = &a.model;
            c.in = &in;
            PS_CHECK_EQ_INT(ps_rk_step(ps_rk_tableau_get(PS_RK_RK4), &w, rhs, &c, 1e-3, x,
                                       (size_t)a.model.nx, NULL),
                            PS_OK);
            e_rk = ps_model_energy(&a.model, x);
            PS_CHECK_EQ_INT(ps_model_project(&a.model, x), PS_OK);
            PS_CHECK_EQ_INT(ps_sim_step(&a, &in, &o), PS_OK);
            differ += memcmp(x, a.x, (size_t)a.model.nx * sizeof x[0]) != 0;
            proj_sum += o.energy_J - e_rk;
        }
        {
            const double wc = a.x[a.model.x_quad + PS_QUAD_W_CONSTRAINT] + proj_sum;
            worst_wc = fmax(worst_wc, fabs(o.work_constraint_J - wc) / fabs(proj_sum));
            proj_max = fmax(proj_max, fabs(proj_sum));
        }
    }
    PS_INFO("1200 steps per model, inputs changing in every pattern: %d states differ from "
            "RK4 + projection redone here; work_constraint_J vs the constraint-power quadrature "
            "+ the projections' energy changes (up to %.2e J): max rel. diff %.1e",
            differ, proj_max, worst_wc);
    PS_CHECK_EQ_INT(differ, 0);
    PS_CHECK(proj_max > 0.0);
    PS_CHECK_LE(worst_wc, 1e-9);
}

/* The outputs are derivatives of each other (central differences over two
 * steps of 0.1 ms, O(dt^2)): crank angle -> rate -> acceleration, joint
 * angles -> rates -> accelerations, distance -> speed; cadence and crank
 * power from the crank rate and the two legs' torques. 0.6 s of a start
 * with the built-in excitation and a brake. The differences measured are
 * below 1e-4 rad/s and 1/300 of the largest acceleration; the checks allow
 * 1e-3 rad/s and 1/100 (a wrong field or index is off by the size of the
 * quantity itself). */
static void outputs_are_consistent(void)
{
    ps_params p;
    ps_inputs in = {{0.0}, {0.0}, 0.0};
    ps_outputs o[3];
    const double dt = 1e-4;
    int kind, i, j;
    ps_params_default(&p);
    for (kind = 0; kind < 3; kind++) {
        double e_rate = 0.0, e_acc = 0.0, e_jrate = 0.0, e_jacc = 0.0, e_speed = 0.0;
        double e_alg = 0.0, acc_max = 0.0;
        PS_CHECK_EQ_INT(ps_sim_init(&a, &p, (ps_model_kind)kind, dt, PS_RK_RK4), PS_OK);
        o[1] = o[2] = a.out;
        for (i = 0; i < 6000; i++) {
            o[0] = o[1];
            o[1] = o[2];
            ps_excitation_builtin(&p, o[1].crank_angle_rad, in.u);
            in.brake_torque_Nm = 5.0;
            PS_CHECK_EQ_INT(ps_sim_step(&a, &in, &o[2]), PS_OK);
            e_alg = fmax(e_alg, fabs(o[2].cadence_rpm - o[2].crank_rate_rad_s * 30.0 / M_PI));
            e_alg = fmax(e_alg, fabs(o[2].crank_torque_total_Nm - o[2].crank_torque_Nm[0] -
                                     o[2].crank_torque_Nm[1]));
            e_alg = fmax(e_alg, fabs(o[2].crank_power_W - o[2].crank_torque_total_Nm *
                                                             o[2].crank_rate_rad_s));
            if (i < 2) {
                continue;
            }
            e_rate = fmax(e_rate, fabs((o[2].crank_angle_rad - o[0].crank_angle_rad) / (2 * dt) -
                                       o[1].crank_rate_rad_s));
            e_acc = fmax(e_acc, fabs((o[2].crank_rate_rad_s - o[0].crank_rate_rad_s) / (2 * dt) -
                                     o[1].crank_accel_rad_s2));
            e_speed = fmax(e_speed, fabs((o[2].distance_m - o[0].distance_m) / (2 * dt) -
                                         o[1].speed_m_s));
            for (j = 0; j < PS_N_JOINT; j++) {
                const double fd_rate =
                    (o[2].joint_angle_rad[j] - o[0].joint_angle_rad[j]) / (2 * dt);
                const double fd_acc =
                    (o[2].joint_rate_rad_s[j] - o[0].joint_rate_rad_s[j]) / (2 * dt);
                e_jrate = fmax(e_jrate, fabs(fd_rate - o[1].joint_rate_rad_s[j]));
                e_jacc = fmax(e_jacc, fabs(fd_acc - o[1].joint_accel_rad_s2[j]));
                acc_max = fmax(acc_max, fabs(o[1].joint_accel_rad_s2[j]));
            }
            acc_max = fmax(acc_max, fabs(o[1].crank_accel_rad_s2));
        }
        PS_INFO("%s 0.6-s start: central differences vs outputs: crank rate %.1e rad/s, crank "
                "accel %.1e, joint rates %.1e, joint accels %.1e rad/s^2 (up to %.0f), speed "
                "%.1e m/s; cadence, total torque, power %.1e",
                kind == 0 ? "ergometer" : (kind == 1 ? "track" : "trainer"), e_rate, e_acc,
                e_jrate, e_jacc, acc_max, e_speed, e_alg);
        PS_CHECK_LE(e_rate, 1e-3);
        PS_CHECK_LE(e_jrate, 1e-3);
        PS_CHECK_LE(e_acc, 1e-2 * acc_max);
        PS_CHECK_LE(e_jacc, 1e-2 * acc_max);
        PS_CHECK_LE(e_speed, 1e-4);
        PS_CHECK_LE(e_alg, 1e-9);
    }
}

int main(void)
{
    PS_RUN(init_errors);
    PS_RUN(model_init_refusal_changes_nothing);
    PS_RUN(initial_outputs);
    PS_RUN(initial_outputs_rolling);
    PS_RUN(reach_limit);
    PS_RUN(bad_inputs_change_nothing);
    PS_RUN(command_torques_bounded);
    PS_RUN(nonfinite_output_fails_that_step);
    PS_RUN(deterministic_and_reuse_exact);
    PS_RUN(time_beyond_2_32_steps);
    PS_RUN(steps_are_rk_then_projection);
    PS_RUN(outputs_are_consistent);
    return ps_test_summary("model_sim_api");
}
