/* test_model_start.c - the 6-s seated starts from rest at 75 degrees with
 * the built-in excitation (RK4, 1 ms): no non-finite value anywhere, and
 * physically plausible cadence, torque, power, speed and joint ranges.
 * The printed figures are the ones the README quotes. The plausibility
 * bands are wide on purpose (the built-in pattern is not optimal control):
 * they catch sign errors, blow-ups and frozen models, not tuning. */
#include <math.h>

#include "pedalsim/error.h"
#include "pedalsim/excitation.h"
#include "pedalsim/sim.h"
#include "ps_test.h"

static ps_sim sim;

typedef struct {
    double peak_power, peak_torque, min_torque, mean_power;
    double cad_1s, cad_3s, cad_6s, speed_6s, dist_6s;
    double jmin[PS_N_JOINT], jmax[PS_N_JOINT];
    double max_pos, max_res, work_in;
    int finite, ok;
} start;

static int outputs_finite(const ps_outputs *o)
{
    const double *v = &o->t_s;
    const double *end = &o->kkt_min_pivot; /* the doubles t_s .. kkt_min_pivot */
    for (; v <= end; v++) {
        if (!isfinite(*v)) {
            return 0;
        }
    }
    return 1;
}

static start run(ps_model_kind kind)
{
    ps_params p;
    ps_inputs in = {{0.0}, {0.0}, 0.0};
    ps_outputs o;
    start s;
    long i;
    int j;
    ps_params_default(&p);
    s.ok = ps_sim_init(&sim, &p, kind, 1e-3, PS_RK_RK4) == PS_OK;
    s.finite = 1;
    s.peak_power = s.peak_torque = s.max_pos = s.max_res = 0.0;
    s.min_torque = 1e9;
    for (j = 0; j < PS_N_JOINT; j++) {
        s.jmin[j] = 1e9;
        s.jmax[j] = -1e9;
    }
    o = sim.out;
    for (i = 0; i < 6000 && s.ok; i++) {
        ps_excitation_builtin(&p, o.crank_angle_rad, in.u);
        s.ok = ps_sim_step(&sim, &in, &o) == PS_OK;
        s.finite &= outputs_finite(&o);
        if (o.crank_power_W > s.peak_power) {
            s.peak_power = o.crank_power_W;
        }
        if (o.crank_torque_total_Nm > s.peak_torque) {
            s.peak_torque = o.crank_torque_total_Nm;
        }
        if (o.crank_torque_total_Nm < s.min_torque) {
            s.min_torque = o.crank_torque_total_Nm;
        }
        for (j = 0; j < PS_N_JOINT; j++) {
            if (o.joint_angle_rad[j] < s.jmin[j]) {
                s.jmin[j] = o.joint_angle_rad[j];
            }
            if (o.joint_angle_rad[j] > s.jmax[j]) {
                s.jmax[j] = o.joint_angle_rad[j];
            }
        }
        if (o.constraint_pos_m > s.max_pos) {
            s.max_pos = o.constraint_pos_m;
        }
        if (fabs(o.energy_residual_J) > s.max_res) {
            s.max_res = fabs(o.energy_residual_J);
        }
        if (o.step == 1000) {
            s.cad_1s = o.cadence_rpm;
        } else if (o.step == 3000) {
            s.cad_3s = o.cadence_rpm;
        }
    }
    s.cad_6s = o.cadence_rpm;
    s.speed_6s = o.speed_m_s;
    s.dist_6s = o.distance_m;
    s.work_in = o.work_in_J;
    s.mean_power = o.work_in_J / 6.0;
    return s;
}

static void report(const char *name, const start *s)
{
    const double d = 180.0 / M_PI;
    PS_INFO("%s: cadence %.1f / %.1f / %.1f rpm at 1 / 3 / 6 s; peak crank power %.0f W, peak "
            "crank torque %.0f N*m (min %.0f), mean joint power %.0f W; distance %.2f m, speed "
            "%.2f m/s at 6 s",
            name, s->cad_1s, s->cad_3s, s->cad_6s, s->peak_power, s->peak_torque, s->min_torque,
            s->mean_power, s->dist_6s, s->speed_6s);
    PS_INFO("%s: right hip %.0f..%.0f, knee %.0f..%.0f, ankle %.0f..%.0f deg; max loop error "
            "%.2e m; max |energy residual| %.2e J",
            name, s->jmin[0] * d, s->jmax[0] * d, s->jmin[1] * d, s->jmax[1] * d, s->jmin[2] * d,
            s->jmax[2] * d, s->max_pos, s->max_res);
}

static void plausible_joints(const start *s)
{
    const double d = M_PI / 180.0;
    int side;
    for (side = 0; side < 2; side++) {
        PS_CHECK(s->jmin[side * 3 + 0] > 30.0 * d && s->jmax[side * 3 + 0] < 140.0 * d); /* hip */
        PS_CHECK(s->jmin[side * 3 + 1] > 20.0 * d && s->jmax[side * 3 + 1] < 140.0 * d); /* knee */
        PS_CHECK(s->jmin[side * 3 + 2] > -60.0 * d && s->jmax[side * 3 + 2] < 60.0 * d); /* ankle */
    }
}

static void ergometer_start(void)
{
    const start s = run(PS_MODEL_ERGOMETER);
    PS_CHECK(s.ok && s.finite);
    report("ergometer", &s);
    /* elite sprinters on an SRM: ~110-160 rpm after 6 s, peak power 1-2.5 kW,
     * peak torque 150-400 N*m at the start */
    PS_CHECK(s.cad_6s > 80.0 && s.cad_6s < 180.0);
    PS_CHECK(s.cad_1s < s.cad_3s && s.cad_3s < s.cad_6s);
    PS_CHECK(s.peak_power > 500.0 && s.peak_power < 3000.0);
    PS_CHECK(s.peak_torque > 100.0 && s.peak_torque < 500.0);
    plausible_joints(&s);
    PS_CHECK_LE(s.max_pos, 1e-9);
    PS_CHECK_LE(s.max_res, 1e-6 * s.work_in);
}

static void track_start(void)
{
    const start s = run(PS_MODEL_TRACK);
    PS_CHECK(s.ok && s.finite);
    report("track", &s);
    /* 4:1 from a seated rest, hips fixed: far slower than the ergometer */
    PS_CHECK(s.speed_6s > 2.0 && s.speed_6s < 15.0);
    PS_CHECK(s.dist_6s > 5.0 && s.dist_6s < 60.0);
    PS_CHECK(s.cad_1s < s.cad_3s && s.cad_3s < s.cad_6s);
    PS_CHECK(s.peak_torque > 100.0 && s.peak_torque < 500.0);
    plausible_joints(&s);
    PS_CHECK_LE(s.max_pos, 1e-9);
    PS_CHECK_LE(s.max_res, 1e-6 * s.work_in);
}

int main(void)
{
    PS_RUN(ergometer_start);
    PS_RUN(track_start);
    return ps_test_summary("model_start");
}
