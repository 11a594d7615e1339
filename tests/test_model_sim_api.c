/* test_model_sim_api.c - the ps_sim contract: argument and input checks
 * (nothing changes on a refused step), init errors, the t = 0 outputs,
 * terminate, determinism, first-stage reuse being exact. */
#include <math.h>
#include <string.h>

#include "pedalsim/error.h"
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
    PS_CHECK_EQ_INT(ps_sim_init(&a, &p, PS_MODEL_TRACK, NAN, PS_RK_RK4), PS_ERR_NONFINITE);
    p.gear_ratio = 50.0;
    PS_CHECK_EQ_INT(ps_sim_init(&a, &p, PS_MODEL_TRACK, 1e-3, PS_RK_RK4), PS_ERR_RANGE);
    PS_CHECK(strcmp(ps_params_desc_at(a.bad_param)->name, "gear_ratio") == 0);
    ps_params_default(&p);
    p.hip_z_m = 1.2; /* pedals out of reach */
    PS_CHECK_EQ_INT(ps_sim_init(&a, &p, PS_MODEL_ERGOMETER, 1e-3, PS_RK_RK4), PS_ERR_RANGE);
    PS_CHECK(a.bad_param == (size_t)-1);
    PS_CHECK_EQ_INT(ps_sim_step(&a, &(ps_inputs){{0.0}, {0.0}, 0.0}, NULL), PS_ERR_STATE);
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

int main(void)
{
    PS_RUN(init_errors);
    PS_RUN(initial_outputs);
    PS_RUN(bad_inputs_change_nothing);
    PS_RUN(command_torques_bounded);
    PS_RUN(nonfinite_output_fails_that_step);
    PS_RUN(deterministic_and_reuse_exact);
    return ps_test_summary("model_sim_api");
}
