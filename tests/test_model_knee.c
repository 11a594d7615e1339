/* test_model_knee.c - the straight-knee posture.
 *
 * With the foot angle as the independent leg coordinate, knee flexion 0 is
 * a coordinate singularity (docs/model.md section 8). The redundant formulation
 * keeps the loop Jacobian at full rank there (the foot's spindle column
 * stays independent), so a leg driven hard into extension passes through
 * the straight knee, the Riener-Edrich hyperextension moment acts, and the
 * run carries on with the loop closed and the energy balance intact.
 * A genuinely singular geometry (spindle AT the ankle: the foot column
 * vanishes and the straight knee becomes a true singularity) is detected and
 * reported as PS_ERR_SINGULAR with the failing step; a state that is
 * exactly singular is refused by ps_model_deriv. */
#include <math.h>

#include "pedalsim/error.h"
#include "pedalsim/sim.h"
#include "ps_test.h"

static ps_sim sim;

static void driven_through_straight_knee(void)
{
    ps_params p;
    /* knee and hip extension commands, no muscles: the right leg snaps straight */
    ps_inputs in = {{0.0}, {-40.0, -60.0, 0.0, 0.0, 0.0, 0.0}, 0.0};
    ps_outputs o;
    double kmin = 1e9, kmax = -1e9, pmin = 1.0, max_pos = 0.0, max_res = 0.0, pas_max = 0.0;
    long i, crossings = 0, lift = 0;
    int k;
    for (k = 0; k < 2; k++) {
        const ps_model_kind kind = k == 0 ? PS_MODEL_ERGOMETER : PS_MODEL_TRACK;
        double prev;
        ps_params_default(&p);
        p.muscles_enable = 0.0;
        PS_CHECK_EQ_INT(ps_sim_init(&sim, &p, kind, 1e-3, PS_RK_RK4), PS_OK);
        prev = sim.out.joint_angle_rad[1];
        kmin = 1e9;
        kmax = -1e9;
        pmin = 1.0;
        max_pos = max_res = pas_max = 0.0;
        crossings = 0;
        lift = 0;
        for (i = 0; i < 3000; i++) {
            PS_CHECK_EQ_INT(ps_sim_step(&sim, &in, &o), PS_OK);
            if (kind == PS_MODEL_TRACK && (o.tyre_fz_N[0] == 0.0 || o.tyre_fz_N[1] == 0.0)) {
                lift++;
            }
            if (o.joint_angle_rad[1] < kmin) {
                kmin = o.joint_angle_rad[1];
            }
            if (o.joint_angle_rad[1] > kmax) {
                kmax = o.joint_angle_rad[1];
            }
            if ((prev > 0.0) != (o.joint_angle_rad[1] > 0.0)) {
                crossings++;
            }
            prev = o.joint_angle_rad[1];
            if (o.kkt_min_pivot < pmin) {
                pmin = o.kkt_min_pivot;
            }
            if (o.constraint_pos_m > max_pos) {
                max_pos = o.constraint_pos_m;
            }
            if (fabs(o.energy_residual_J) > max_res) {
                max_res = fabs(o.energy_residual_J);
            }
            if (o.passive_torque_Nm[1] > pas_max) {
                pas_max = o.passive_torque_Nm[1];
            }
        }
        PS_INFO("%s: right knee %.1f..%.1f deg, %ld straight-knee crossings, passive knee moment "
                "up to %.0f N*m, smallest KKT pivot %.3f, max loop error %.2e m, max |energy "
                "residual| %.2e J (W_in %.1f J, losses %.1f J), %ld steps with a wheel off the "
                "ground",
                k == 0 ? "ergometer" : "track", kmin * 180.0 / M_PI, kmax * 180.0 / M_PI,
                crossings, pas_max, pmin, max_pos, max_res, o.work_in_J, o.work_loss_J, lift);
        PS_CHECK(kmin < 0.0 && crossings >= 2); /* through the straight knee and back */
        PS_CHECK(pas_max > 100.0);               /* the hyperextension moment acted */
        PS_CHECK(pmin > 0.01);                   /* full rank all along */
        PS_CHECK_LE(max_pos, 1e-9);
        if (k == 0) {
            /* stiff (708 N*m at -28 deg) but smooth: truncation level */
            PS_CHECK_LE(max_res, 1e-3);
        } else {
            /* the straightened leg bucks the bike off its wheels and onto its
             * front tyre: below V_low the front tyre's low-speed damping mode
             * (tyre.h: eigenvalue ~ load / the wheel's 0.72-kg effective mass)
             * passes RK4's stability edge at 1 ms for loads above ~1.3 kN,
             * and this run loads it to 1.8 kN (track_residual_converges:
             * 0.46 J at 1 ms, at a quarter of the step well below) */
            PS_CHECK_LE(max_res, 1e-2 * (fabs(o.work_in_J) + o.work_loss_J));
        }
    }
}

/* The same track run at dt: the largest |energy residual|, and the largest
 * front-tyre load while the bike is below the low-speed threshold. */
static double track_knee_residual(double dt, double *fz_front_low_max, double *work)
{
    ps_params p;
    ps_inputs in = {{0.0}, {-40.0, -60.0, 0.0, 0.0, 0.0, 0.0}, 0.0};
    ps_outputs o;
    double max_res = 0.0;
    const long n = (long)(3.0 / dt + 0.5);
    long i;
    ps_params_default(&p);
    p.muscles_enable = 0.0;
    *fz_front_low_max = 0.0;
    PS_CHECK_EQ_INT(ps_sim_init(&sim, &p, PS_MODEL_TRACK, dt, PS_RK_RK4), PS_OK);
    for (i = 0; i < n; i++) {
        PS_CHECK_EQ_INT(ps_sim_step(&sim, &in, &o), PS_OK);
        if (fabs(o.energy_residual_J) > max_res) {
            max_res = fabs(o.energy_residual_J);
        }
        if (fabs(o.speed_m_s) < p.tyre_v_low_m_s && o.tyre_fz_N[1] > *fz_front_low_max) {
            *fz_front_low_max = o.tyre_fz_N[1];
        }
    }
    *work = fabs(o.work_in_J) + o.work_loss_J;
    return max_res;
}

/* Where the 1-ms residual of the bucking track run comes from: a mode near
 * RK4's stability edge, not the kinks of lift-off and touch-down (those
 * would lower the order; here the residual falls 140 times from 1 ms to
 * 0.5 ms, and 32 times, h^5, from 0.5 to 0.25 ms). */
static void track_residual_converges(void)
{
    double fz1, fz2, fz4, w1, w2, w4;
    const double r1 = track_knee_residual(1e-3, &fz1, &w1);
    const double r2 = track_knee_residual(0.5e-3, &fz2, &w2);
    const double r4 = track_knee_residual(0.25e-3, &fz4, &w4);
    PS_INFO("track, straight knee: max |energy residual| %.3g / %.3g / %.3g J at 1 / 0.5 / "
            "0.25 ms (work in + losses %.1f J); front tyre load below V_low up to %.0f / %.0f / "
            "%.0f N", r1, r2, r4, w4, fz1, fz2, fz4);
    PS_CHECK(fz4 > 1330.0);       /* past the 1-ms design load of tyre.h */
    PS_CHECK(r2 < r1 / 20.0);      /* faster than h^4 (16) */
    PS_CHECK_LE(r4, 1e-5 * w4);    /* converged at a quarter step */
}

static void degenerate_geometry_is_reported(void)
{
    ps_params p;
    ps_inputs in = {{0.0}, {-80.0, -150.0, 0.0, 0.0, 0.0, 0.0}, 0.0};
    ps_outputs o;
    long i;
    int rc = PS_OK;
    ps_params_default(&p);
    p.muscles_enable = 0.0;
    p.foot_pedal_x_m = 0.0; /* spindle at the ankle */
    p.foot_pedal_z_m = 0.0;
    p.kkt_pivot_min = 1e-3;
    PS_CHECK_EQ_INT(ps_sim_init(&sim, &p, PS_MODEL_ERGOMETER, 1e-3, PS_RK_RK4), PS_OK);
    for (i = 0; i < 3000 && rc == PS_OK; i++) {
        rc = ps_sim_step(&sim, &in, &o);
    }
    PS_CHECK_EQ_INT(rc, PS_ERR_SINGULAR);
    PS_CHECK_EQ_INT(sim.fail_code, PS_ERR_SINGULAR);
    PS_CHECK_EQ_INT(sim.fail_step, (unsigned long long)i);
    PS_CHECK(fabs(sim.out.joint_angle_rad[1]) < 0.1); /* it stopped at a straight knee */
    PS_INFO("spindle at the ankle: PS_ERR_SINGULAR at step %llu, right knee %.4f rad",
            (unsigned long long)sim.fail_step, sim.out.joint_angle_rad[1]);
    PS_CHECK_EQ_INT(ps_sim_step(&sim, &in, &o), PS_ERR_STATE); /* stays stopped */
}

static void exactly_singular_state_is_refused(void)
{
    ps_params p;
    ps_model m;
    double x[PS_MODEL_MAX_X] = {0.0}, xd[PS_MODEL_MAX_X];
    ps_model_eval ev;
    const double a = -1.7; /* straight leg pointing down-back */
    ps_params_default(&p);
    PS_CHECK_EQ_INT(ps_model_init(&m, &p, PS_MODEL_ERGOMETER), PS_OK);
    x[m.x_q + m.q_leg[0]] = a;     /* thigh */
    x[m.x_q + m.q_leg[0] + 1] = a; /* shank in line: straight knee */
    /* foot turned so that its spindle lies on the leg line as well */
    x[m.x_q + m.q_leg[0] + 2] = a - atan2(p.foot_pedal_z_m, p.foot_pedal_x_m);
    x[m.x_q + m.q_leg[1]] = -1.0;
    x[m.x_q + m.q_leg[1] + 1] = -2.0;
    x[m.x_q + m.q_leg[1] + 2] = -0.3;
    PS_CHECK_EQ_INT(ps_model_deriv(&m, x, NULL, xd, &ev), PS_ERR_SINGULAR);
    PS_INFO("straight knee with the spindle on the leg line: pivot %.2e", ev.min_pivot);
    /* one degree away it is fine */
    x[m.x_q + m.q_leg[0] + 2] += 1.0 * M_PI / 180.0;
    PS_CHECK_EQ_INT(ps_model_deriv(&m, x, NULL, xd, &ev), PS_OK);
}

/* Nearly singular: the refusal follows kkt_pivot_min (model.h: a pivot
 * below kkt_pivot_min, relative, is PS_ERR_SINGULAR), whichever part of
 * the solve has the small pivot. The straight right leg with its spindle
 * 1e-4 rad off the leg line: the loop block's pivot is tiny but not 0, the
 * hub's is not. */
static void pivot_threshold_is_kkt_pivot_min(void)
{
    ps_params p;
    ps_model m;
    double x[PS_MODEL_MAX_X] = {0.0}, xd[PS_MODEL_MAX_X];
    ps_model_eval ev;
    const double a = -1.7;
    double piv;
    ps_params_default(&p);
    p.kkt_pivot_min = 1e-16;
    PS_CHECK_EQ_INT(ps_model_init(&m, &p, PS_MODEL_ERGOMETER), PS_OK);
    x[m.x_q + m.q_leg[0]] = a;
    x[m.x_q + m.q_leg[0] + 1] = a;
    x[m.x_q + m.q_leg[0] + 2] = a - atan2(p.foot_pedal_z_m, p.foot_pedal_x_m) + 1e-4;
    x[m.x_q + m.q_leg[1]] = -1.0;
    x[m.x_q + m.q_leg[1] + 1] = -2.0;
    x[m.x_q + m.q_leg[1] + 2] = -0.3;
    PS_CHECK_EQ_INT(ps_model_deriv(&m, x, NULL, xd, &ev), PS_OK);
    piv = ev.min_pivot;
    PS_INFO("straight knee, spindle 1e-4 rad off the leg line: smallest relative pivot %.3e",
            piv);
    PS_CHECK(piv > 1e-16 && piv < 1e-6);
    p.kkt_pivot_min = 2.0 * piv;
    PS_CHECK_EQ_INT(ps_model_init(&m, &p, PS_MODEL_ERGOMETER), PS_OK);
    PS_CHECK_EQ_INT(ps_model_deriv(&m, x, NULL, xd, &ev), PS_ERR_SINGULAR);
    PS_CHECK(ev.min_pivot == piv);
    p.kkt_pivot_min = 0.5 * piv;
    PS_CHECK_EQ_INT(ps_model_init(&m, &p, PS_MODEL_ERGOMETER), PS_OK);
    PS_CHECK_EQ_INT(ps_model_deriv(&m, x, NULL, xd, &ev), PS_OK);
}

int main(void)
{
    PS_RUN(driven_through_straight_knee);
    PS_RUN(track_residual_converges);
    PS_RUN(degenerate_geometry_is_reported);
    PS_RUN(exactly_singular_state_is_refused);
    PS_RUN(pivot_threshold_is_kkt_pivot_min);
    return ps_test_summary("model_knee");
}
