/* test_model_drive.c - the direction-aware drive efficiency never creates
 * energy.
 *  - trainer: the flywheel, spinning at 40 rpm, back-drives the legs (no
 *    muscles, no commands; the passive joint moments stay on so the joints
 *    keep physiological ranges, their work W_passive is the only input):
 *    E - E0 - W_passive may only fall, the drive loss is >= 0 and never
 *    decreases, both power directions occur over a revolution (the legs'
 *    inertia pushes back on the crank in parts of the stroke), the drive is
 *    the only loss and the balance closes; with eta = 1 the loss is exactly 0;
 *  - track: the bike rolling at 40 rpm back-drives the legs the same way;
 *    the 6-s start (legs driving: crank -> wheel throughout) keeps the loss
 *    monotone and the balance closed.
 *  - trainer, state by state: the drive passes eta of the power it takes in
 *    (eta = 0.9 here, set apart from the default): crank -> wheel the
 *    flywheel receives P_fly = I_fly w a = eta P_in and the loss is
 *    (1/eta - 1) P_fly; wheel -> crank the flywheel gives up -P_fly and the
 *    loss is (1 - eta) (-P_fly), whatever the legs do.
 * (Limp legs whipped round faster than ~60 rpm hyperextend their knees
 * deep into the exponential passive moments, where RK4 at 1 ms loses
 * accuracy: not a test of the drive.) */
#include <math.h>

#include "pedalsim/error.h"
#include "pedalsim/excitation.h"
#include "pedalsim/sim.h"
#include "ps_test.h"

static ps_sim sim;

typedef struct {
    double e_rise, loss, e_drop, res_max;
    long branch[4], loss_decreases;
} drive_run;

static drive_run run(ps_model_kind kind, double eta, double cadence_rpm, int muscles)
{
    ps_params p;
    ps_inputs in = {{0.0}, {0.0}, 0.0};
    ps_outputs o;
    drive_run r = {-1e9, 0.0, 0.0, 0.0, {0, 0, 0, 0}, 0};
    double prev_loss = 0.0, e0;
    long i;
    ps_params_default(&p);
    p.muscles_enable = muscles ? 1.0 : 0.0;
    p.trainer_coulomb_Nm = 0.0; /* only the drive loses energy on the trainer */
    p.trainer_viscous_Nms = 0.0;
    p.drive_efficiency = eta;
    p.init_cadence_rpm = cadence_rpm;
    PS_CHECK_EQ_INT(ps_sim_init(&sim, &p, kind, 1e-3, PS_RK_RK4), PS_OK);
    e0 = sim.out.energy_J;
    o = sim.out;
    for (i = 0; i < 6000; i++) {
        if (muscles) {
            ps_excitation_builtin(&p, o.crank_angle_rad, in.u);
        }
        PS_CHECK_EQ_INT(ps_sim_step(&sim, &in, &o), PS_OK);
        if (o.energy_J - e0 - o.work_in_J > r.e_rise) {
            r.e_rise = o.energy_J - e0 - o.work_in_J;
        }
        if (o.loss_drive_J < prev_loss) {
            r.loss_decreases++;
        }
        prev_loss = o.loss_drive_J;
        if (fabs(o.energy_residual_J) > r.res_max) {
            r.res_max = fabs(o.energy_residual_J);
        }
        r.branch[o.drive_branch]++;
    }
    r.loss = o.loss_drive_J;
    r.e_drop = e0 + o.work_in_J - o.energy_J;
    return r;
}

static void trainer_back_drive(void)
{
    drive_run r = run(PS_MODEL_TRAINER, 0.977, 40.0, 0);
    PS_INFO("trainer coasting 6 s at eta 0.977: max E - E0 - W_passive %.3e J, energy lost %.3f "
            "J, drive loss %.3f J; steps crank->wheel %ld, wheel->crank %ld, ideal %ld; max "
            "|residual| %.2e J",
            r.e_rise, r.e_drop, r.loss, r.branch[PS_DRIVE_CRANK_TO_WHEEL],
            r.branch[PS_DRIVE_WHEEL_TO_CRANK], r.branch[PS_DRIVE_IDEAL], r.res_max);
    PS_CHECK_LE(r.e_rise, 1e-6);
    PS_CHECK_EQ_INT(r.loss_decreases, 0);
    PS_CHECK(r.loss > 1.0);
    PS_CHECK(r.branch[PS_DRIVE_WHEEL_TO_CRANK] > 500 && r.branch[PS_DRIVE_CRANK_TO_WHEEL] > 500);
    PS_CHECK_NEAR(r.e_drop, r.loss, 1e-5); /* the drive is the only loss */
    PS_CHECK_LE(r.res_max, 1e-5);
    r = run(PS_MODEL_TRAINER, 1.0, 40.0, 0);
    PS_INFO("trainer coasting at eta 1: drive loss %.3e J, E0 + W_passive - E at the end %.3e J",
            r.loss, r.e_drop);
    PS_CHECK(r.loss == 0.0 && r.branch[PS_DRIVE_IDEAL] == 6000);
    PS_CHECK_LE(fabs(r.e_drop), 1e-5);
}

static void track_drive(void)
{
    drive_run r = run(PS_MODEL_TRACK, 0.977, 40.0, 0);
    PS_INFO("track rolling 6 s at 40 rpm: max E - E0 - W_passive %.3e J, energy lost %.3f J "
            "(drive %.3f J, the rest in the tyres); steps crank->wheel %ld, wheel->crank %ld; max "
            "|residual| %.2e J",
            r.e_rise, r.e_drop, r.loss, r.branch[PS_DRIVE_CRANK_TO_WHEEL],
            r.branch[PS_DRIVE_WHEEL_TO_CRANK], r.res_max);
    PS_CHECK_LE(r.e_rise, 1e-6);
    PS_CHECK_EQ_INT(r.loss_decreases, 0);
    PS_CHECK(r.loss > 1.0 && r.e_drop > r.loss);
    PS_CHECK(r.branch[PS_DRIVE_WHEEL_TO_CRANK] > 500 && r.branch[PS_DRIVE_CRANK_TO_WHEEL] > 500);
    PS_CHECK_LE(r.res_max, 1e-5);
    r = run(PS_MODEL_TRACK, 0.977, 0.0, 1);
    PS_INFO("track 6-s start: drive loss %.3f J; steps crank->wheel %ld, wheel->crank %ld; max "
            "|residual| %.2e J",
            r.loss, r.branch[PS_DRIVE_CRANK_TO_WHEEL], r.branch[PS_DRIVE_WHEEL_TO_CRANK],
            r.res_max);
    PS_CHECK_EQ_INT(r.loss_decreases, 0);
    PS_CHECK(r.loss > 1.0);
    PS_CHECK_LE(r.res_max, 1e-3);
}

/* The definition of a drive efficiency, from the flywheel's own energy rate
 * (trainer: no bearing friction, no brake, so the chain alone drives it). */
static void efficiency_per_branch(void)
{
    const double eta = 0.9;
    double worst[2] = {0.0, 0.0};
    long n[4] = {0, 0, 0, 0};
    int trial;
    for (trial = 0; trial < 400; trial++) {
        ps_params p;
        ps_model m;
        ps_model_eval ev;
        ps_inputs in = {{0.0}, {0.0}, 0.0};
        double x[PS_MODEL_MAX_X], xd[PS_MODEL_MAX_X], p_fly, loss, ref;
        int j;
        ps_params_default(&p);
        p.trainer_coulomb_Nm = 0.0;
        p.trainer_viscous_Nms = 0.0;
        p.drive_efficiency = eta;
        p.init_crank_angle_rad = 0.0157 * trial;
        p.init_cadence_rpm = 20.0 + 0.25 * trial;
        PS_CHECK_EQ_INT(ps_model_init(&m, &p, PS_MODEL_TRAINER), PS_OK);
        PS_CHECK_EQ_INT(ps_model_initial_state(&m, x), PS_OK);
        for (j = 0; j < PS_N_JOINT; j++) {
            /* alternately pushing hard and holding back */
            in.joint_torque_Nm[j] = (trial % 2 == 0 ? 60.0 : -60.0) * sin(1.7 * j + 0.3 * trial);
        }
        PS_CHECK_EQ_INT(ps_model_deriv(&m, x, &in, xd, &ev), PS_OK);
        p_fly = p.trainer_inertia_kgm2 * x[m.x_qd + m.q_rear] * ev.qdd[m.q_rear];
        loss = ev.power_W[PS_QUAD_L_DRIVE];
        n[ev.drive_branch]++;
        if (ev.drive_branch == PS_DRIVE_CRANK_TO_WHEEL) {
            ref = (1.0 / eta - 1.0) * p_fly;
            worst[0] = fmax(worst[0], fabs(loss - ref) / (1.0 + fabs(p_fly)));
            PS_CHECK(p_fly > 0.0);
        } else if (ev.drive_branch == PS_DRIVE_WHEEL_TO_CRANK) {
            ref = (1.0 - eta) * -p_fly;
            worst[1] = fmax(worst[1], fabs(loss - ref) / (1.0 + fabs(p_fly)));
            PS_CHECK(p_fly < 0.0);
        }
        PS_CHECK(loss >= 0.0);
    }
    PS_INFO("trainer, eta %.2f, 400 states: %ld crank -> wheel, %ld wheel -> crank, %ld ideal; "
            "drive loss vs (1/eta - 1) P_fly resp. (1 - eta) (-P_fly): max rel. diff %.1e, %.1e",
            eta, n[PS_DRIVE_CRANK_TO_WHEEL], n[PS_DRIVE_WHEEL_TO_CRANK], n[PS_DRIVE_IDEAL],
            worst[0], worst[1]);
    PS_CHECK(n[PS_DRIVE_CRANK_TO_WHEEL] > 100 && n[PS_DRIVE_WHEEL_TO_CRANK] > 100);
    PS_CHECK_LE(worst[0], 1e-12);
    PS_CHECK_LE(worst[1], 1e-12);
}

int main(void)
{
    PS_RUN(efficiency_per_branch);
    PS_RUN(trainer_back_drive);
    PS_RUN(track_drive);
    return ps_test_summary("model_drive");
}
