/*
 * test_model_wrap.c - a segment angle carrying a whole extra turn is the same
 * posture: joint angles, torques and accelerations must not change (the
 * passive and muscle models see joint angles wrapped to [-pi, pi]).
 */
#include <math.h>

#include "pedalsim/error.h"
#include "pedalsim/model.h"
#include "pedalsim/params.h"
#include "ps_test.h"

static double max_rel_diff(const double *a, const double *b, int n)
{
    double worst = 0.0;
    int i;
    for (i = 0; i < n; i++) {
        const double scale = fabs(a[i]) > 1.0 ? fabs(a[i]) : 1.0;
        const double d = fabs(a[i] - b[i]) / scale;
        if (d > worst || d != d) {
            worst = d != d ? (double)INFINITY : d;
        }
    }
    return worst;
}

static void check_kind(ps_model_kind kind, const char *name)
{
    static ps_model m;
    ps_params p;
    double x[PS_MODEL_MAX_X], x2[PS_MODEL_MAX_X], xd[PS_MODEL_MAX_X], xd2[PS_MODEL_MAX_X];
    ps_model_eval ev, ev2;
    ps_inputs in;
    double ang[PS_N_JOINT], rate[PS_N_JOINT], ang2[PS_N_JOINT], rate2[PS_N_JOINT];
    int side, seg, i, turns;

    ps_params_default(&p);
    p.passive_enable = 1.0;
    p.muscles_enable = 1.0;
    PS_CHECK_EQ_INT(ps_model_init(&m, &p, kind), PS_OK);
    PS_CHECK_EQ_INT(ps_model_initial_state(&m, x), PS_OK);
    for (i = 0; i < PS_N_GEN; i++) {
        x[m.x_act + i] = 0.3; /* some activation, so the muscle path is used */
    }
    for (i = 0; i < PS_N_GEN; i++) {
        in.u[i] = 0.5;
    }
    for (i = 0; i < PS_N_JOINT; i++) {
        in.joint_torque_Nm[i] = 0.0;
    }
    in.brake_torque_Nm = 0.0;
    PS_CHECK_EQ_INT(ps_model_deriv(&m, x, &in, xd, &ev), PS_OK);
    ps_model_joints(&m, x, ang, rate);
    PS_CHECK_LE(max_rel_diff(ang, ev.joint_angle_rad, PS_N_JOINT), 1e-15);

    for (side = 0; side < PS_N_SIDE; side++) {
        for (seg = 0; seg < 3; seg++) {
            double worst;
            for (i = 0; i < m.nx; i++) {
                x2[i] = x[i];
            }
            x2[m.x_q + m.q_leg[side] + seg] += 2.0 * 3.14159265358979323846;
            PS_CHECK_EQ_INT(ps_model_deriv(&m, x2, &in, xd2, &ev2), PS_OK);
            worst = max_rel_diff(ev.qdd, ev2.qdd, m.nq);
            PS_CHECK_LE(worst, 1e-9);
            PS_CHECK_LE(max_rel_diff(ev.joint_angle_rad, ev2.joint_angle_rad, PS_N_JOINT), 1e-12);
            PS_CHECK_LE(max_rel_diff(ev.passive_Nm, ev2.passive_Nm, PS_N_JOINT), 1e-9);
            for (turns = -2; turns <= 2; turns++) {
                double worst_j;
                for (i = 0; i < m.nx; i++) {
                    x2[i] = x[i];
                }
                x2[m.x_q + m.q_leg[side] + seg] += 2.0 * 3.14159265358979323846 * turns;
                ps_model_joints(&m, x2, ang2, rate2);
                worst_j = max_rel_diff(ang, ang2, PS_N_JOINT);
                PS_CHECK_LE(worst_j, 1e-12);
                PS_CHECK(max_rel_diff(rate, rate2, PS_N_JOINT) == 0.0);
                for (i = 0; i < PS_N_JOINT; i++) {
                    PS_CHECK(fabs(ang2[i]) <= 3.14159265358979323846);
                }
            }
            if (side == 0 && seg == 2) {
                PS_INFO("%s: right foot + 2 pi: max rel change of the accelerations %.3g", name,
                        worst);
            }
        }
    }
}

static void ergometer_extra_turn(void) { check_kind(PS_MODEL_ERGOMETER, "ergometer"); }
static void track_extra_turn(void) { check_kind(PS_MODEL_TRACK, "track"); }

int main(void)
{
    PS_RUN(ergometer_extra_turn);
    PS_RUN(track_extra_turn);
    return ps_test_summary("model_wrap");
}
