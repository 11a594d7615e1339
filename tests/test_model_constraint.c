/* test_model_constraint.c - the constraint rows and forces of the
 * equations of motion (model.h "Formulation"), against the loop geometry
 * computed here (loop_geometry.h, docs/conventions.md):
 *  - at any state, on the constraint manifold or off it, the accelerations
 *    ps_model_deriv returns satisfy phi'' = -2 alpha phi' - beta^2 phi
 *    (Baumgarte) for both pedal loops and for the gear row
 *    phi_g = rear - G crank. alpha and beta are set apart (7 and 13 1/s)
 *    so that a factor or a square in the wrong place shows; with both 0
 *    the constraint accelerations vanish;
 *  - the loop errors ps_model_deriv reports (ev.con_pos_m, ev.con_vel_m_s)
 *    and ps_model_constraint_error are max |phi|, |phi'| over the legs;
 *  - the loop multipliers are the force of the crank on each foot at the
 *    spindle: Newton-Euler moments of the whole leg about the hip, of
 *    shank + foot about the knee and of the foot about the ankle, from the
 *    segments' accelerations, gravity and the joint torques (fixed frame:
 *    ergometer, trainer).
 * States: random postures, slightly off the manifold (random position and
 * rate errors), random commands, activations, excitations, brake. */
#include <math.h>

#include "loop_geometry.h"
#include "pedalsim/error.h"
#include "pedalsim/sim.h"
#include "ps_test.h"

static unsigned long long rng = 0x2545F4914F6CDD1Dull;

static double urand(double lo, double hi)
{
    return lg_urand(&rng, lo, hi);
}

typedef struct {
    int n;
    double worst;     /* max |phi'' + 2 al phi' + be^2 phi| / scale */
    double max_term;  /* largest |2 al phi'| + |be^2 phi| seen (the test's reach) */
} row_stats;

static void check_kind(ps_model_kind kind, const char *name, double al, double be,
                       row_stats *loops, row_stats *gear)
{
    int trial;
    loops->n = gear->n = 0;
    loops->worst = gear->worst = 0.0;
    loops->max_term = gear->max_term = 0.0;
    for (trial = 0; trial < 120; trial++) {
        ps_params p;
        ps_model m;
        ps_inputs in;
        ps_model_eval ev;
        double x[PS_MODEL_MAX_X], xd[PS_MODEL_MAX_X];
        const double *q, *qd;
        int i, side;
        ps_params_default(&p);
        p.baumgarte_alpha_1_s = al;
        p.baumgarte_beta_1_s = be;
        p.init_crank_angle_rad = urand(0.0, 2.0 * M_PI);
        p.init_foot_angle_r_rad = urand(-0.6, 0.1);
        p.init_foot_angle_l_rad = urand(-0.6, 0.1);
        p.init_cadence_rpm = urand(-30.0, 150.0);
        if (ps_model_init(&m, &p, kind) != PS_OK || ps_model_initial_state(&m, x) != PS_OK) {
            continue; /* a posture out of reach: draw again */
        }
        for (i = 0; i < m.nq; i++) {
            x[m.x_q + i] += urand(-2e-3, 2e-3);
            x[m.x_qd + i] += urand(-0.5, 0.5);
        }
        if (m.x_tyre >= 0) {
            x[m.x_tyre] = urand(-3e-3, 3e-3);
            x[m.x_tyre + 1] = urand(-3e-3, 3e-3);
        }
        for (i = 0; i < PS_N_GEN; i++) {
            x[m.x_act + i] = urand(0.0, 1.0);
            in.u[i] = urand(0.0, 1.0);
        }
        for (i = 0; i < PS_N_JOINT; i++) {
            in.joint_torque_Nm[i] = urand(-50.0, 50.0);
        }
        in.brake_torque_Nm = urand(0.0, 40.0);
        if (ps_model_deriv(&m, x, &in, xd, &ev) != PS_OK) {
            continue;
        }
        q = x + m.x_q;
        qd = x + m.x_qd;
        for (side = 0; side < 2; side++) {
            const int i0 = m.q_leg[side], ic = m.q_crank;
            loop_err e;
            double scale = 1.0, term = 0.0;
            lg_loop_error(&p, &m.d, side, q + i0, qd + i0, ev.qdd + i0, q[ic], qd[ic], ev.qdd[ic],
                       &e);
            for (i = 0; i < 2; i++) {
                scale = fmax(scale, fabs(e.phidd[i]));
                term = fmax(term, fabs(2.0 * al * e.phid[i]) + fabs(be * be * e.phi[i]));
            }
            for (i = 0; i < 2; i++) {
                const double r = e.phidd[i] + 2.0 * al * e.phid[i] + be * be * e.phi[i];
                loops->worst = fmax(loops->worst, fabs(r) / scale);
            }
            loops->max_term = fmax(loops->max_term, term);
            loops->n++;
        }
        if (m.q_rear >= 0) {
            const int ic = m.q_crank, ir = m.q_rear;
            const double gr = p.gear_ratio;
            const double g0 = q[ir] - gr * q[ic], g1 = qd[ir] - gr * qd[ic];
            const double g2 = ev.qdd[ir] - gr * ev.qdd[ic];
            const double scale = fmax(1.0, fabs(ev.qdd[ir]) + gr * fabs(ev.qdd[ic]));
            gear->worst = fmax(gear->worst, fabs(g2 + 2.0 * al * g1 + be * be * g0) / scale);
            gear->max_term = fmax(gear->max_term, fabs(2.0 * al * g1) + fabs(be * be * g0));
            gear->n++;
        }
    }
    PS_INFO("%s, alpha %g, beta %g 1/s: %d loop rows, |phi'' + 2 alpha phi' + beta^2 phi| / "
            "max(|phi''|, 1) at most %.2e (Baumgarte terms up to %.3g m/s^2)",
            name, al, be, loops->n, loops->worst, loops->max_term);
    if (gear->n > 0) {
        PS_INFO("%s, alpha %g, beta %g 1/s: %d gear rows, relative residual at most %.2e "
                "(Baumgarte terms up to %.3g rad/s^2)",
                name, al, be, gear->n, gear->worst, gear->max_term);
    }
}

static void baumgarte_rows(ps_model_kind kind, const char *name)
{
    row_stats loops, gear;
    check_kind(kind, name, 7.0, 13.0, &loops, &gear);
    PS_CHECK(loops.n >= 150);
    PS_CHECK_LE(loops.worst, 1e-9);
    PS_CHECK(loops.max_term > 1.0); /* the feedback is really exercised */
    if (kind != PS_MODEL_ERGOMETER) {
        PS_CHECK(gear.n >= 75);
        PS_CHECK_LE(gear.worst, 1e-9);
        PS_CHECK(gear.max_term > 1.0);
    }
    /* without feedback the constraint accelerations are zero */
    check_kind(kind, name, 0.0, 0.0, &loops, &gear);
    PS_CHECK(loops.n >= 150);
    PS_CHECK_LE(loops.worst, 1e-9);
    if (kind != PS_MODEL_ERGOMETER) {
        PS_CHECK_LE(gear.worst, 1e-9);
    }
}

static void baumgarte_ergometer(void)
{
    baumgarte_rows(PS_MODEL_ERGOMETER, "ergometer");
}

static void baumgarte_trainer(void)
{
    baumgarte_rows(PS_MODEL_TRAINER, "trainer");
}

static void baumgarte_track(void)
{
    baumgarte_rows(PS_MODEL_TRACK, "track");
}

static void reported_loop_errors(void)
{
    double worst = 0.0, big = 0.0;
    int trial, kind;
    for (kind = 0; kind < 3; kind++) {
        for (trial = 0; trial < 40; trial++) {
            ps_params p;
            ps_model m;
            ps_model_eval ev;
            double x[PS_MODEL_MAX_X], xd[PS_MODEL_MAX_X], pos, vel, cp, cv;
            if (lg_random_state(&rng, (ps_model_kind)kind, &p, &m, x, 2e-3) != PS_OK) {
                continue;
            }
            PS_CHECK_EQ_INT(ps_model_deriv(&m, x, NULL, xd, &ev), PS_OK);
            if (trial == 0) { /* NULL at the boundary: PS_ERR_ARG, not a crash */
                PS_CHECK_EQ_INT(ps_model_deriv(&m, x, NULL, NULL, &ev), PS_ERR_ARG);
                PS_CHECK_EQ_INT(ps_model_deriv(&m, NULL, NULL, xd, &ev), PS_ERR_ARG);
                PS_CHECK_EQ_INT(ps_model_deriv(NULL, x, NULL, xd, &ev), PS_ERR_ARG);
            }
            pos = fmax(lg_side_error(&p, &m, x, 0, 0), lg_side_error(&p, &m, x, 1, 0));
            vel = fmax(lg_side_error(&p, &m, x, 0, 1), lg_side_error(&p, &m, x, 1, 1));
            ps_model_constraint_error(&m, x, &cp, &cv);
            worst = fmax(worst, fabs(ev.con_pos_m - pos) / pos);
            worst = fmax(worst, fabs(ev.con_vel_m_s - vel) / vel);
            worst = fmax(worst, fabs(cp - pos) / pos);
            worst = fmax(worst, fabs(cv - vel) / vel);
            big = fmax(big, vel);
        }
    }
    PS_INFO("loop errors reported by ps_model_deriv and ps_model_constraint_error vs max "
            "|phi|, |phi'| computed here: max rel. diff %.1e (|phi'| up to %.2f m/s)",
            worst, big);
    PS_CHECK_LE(worst, 1e-9);
}

static double cross(const double a[2], const double b[2])
{
    return a[0] * b[1] - a[1] * b[0];
}

/* lever's acceleration: d^2/dt^2 of l e(a) = l (e_perp a'' - e a'^2) */
static void lever_acc(const double lev[2], double r, double acc, double out[2])
{
    out[0] = -lev[1] * acc - lev[0] * r * r;
    out[1] = lev[0] * acc - lev[1] * r * r;
}

/* Residuals of the three moment equations of one leg (whole leg about the
 * hip, shank + foot about the knee, foot about the ankle), each divided by
 * the sum of the magnitudes of its terms. */
static double leg_moments(const ps_params *p, const ps_model *m, const double *x,
                          const ps_inputs *in, const ps_model_eval *ev, int side)
{
    const ps_derived *d = &m->d;
    const double *q = x + m->x_q + m->q_leg[side], *r = x + m->x_qd + m->q_leg[side];
    const double *acc = ev->qdd + m->q_leg[side];
    const double mass[3] = {d->thigh_mass_kg, d->shank_mass_kg, d->foot_mass_kg};
    const double inertia[3] = {d->thigh_inertia_kgm2, d->shank_inertia_kgm2,
                               d->foot_inertia_kgm2};
    const double g[2] = {0.0, -p->gravity_m_s2};
    const double lam[2] = {ev->lambda[2 * side], ev->lambda[2 * side + 1]};
    const double hip_pt[2] = {p->hip_x_m, p->hip_z_m};
    double tau[3], thigh[2], shank[2], c1[2], c2[2], foot_c[2], foot_s[2];
    double pos[3][2], acc_com[3][2], knee[2], ankle[2], pin[2], a_knee[2], a_ankle[2], t[2];
    double lhs[3] = {0.0, 0.0, 0.0}, mag[3] = {0.0, 0.0, 0.0}, rhs[3], worst = 0.0;
    const double *about[3];
    int i, j, k;
    for (j = 0; j < 3; j++) {
        const int ij = side * 3 + j;
        tau[j] = ev->active_Nm[ij] + ev->passive_Nm[ij] + in->joint_torque_Nm[ij];
    }
    thigh[0] = d->thigh_length_m * cos(q[0]);
    thigh[1] = d->thigh_length_m * sin(q[0]);
    shank[0] = d->shank_length_m * cos(q[1]);
    shank[1] = d->shank_length_m * sin(q[1]);
    c1[0] = d->thigh_com_m * cos(q[0]);
    c1[1] = d->thigh_com_m * sin(q[0]);
    c2[0] = d->shank_com_m * cos(q[1]);
    c2[1] = d->shank_com_m * sin(q[1]);
    lg_rotated(q[2], p->foot_com_x_m, p->foot_com_z_m, foot_c);
    lg_rotated(q[2], p->foot_pedal_x_m, p->foot_pedal_z_m, foot_s);
    for (i = 0; i < 2; i++) {
        const double hip = i == 0 ? p->hip_x_m : p->hip_z_m;
        knee[i] = hip + thigh[i];
        ankle[i] = knee[i] + shank[i];
        pin[i] = ankle[i] + foot_s[i];
        pos[0][i] = hip + c1[i];
        pos[1][i] = knee[i] + c2[i];
        pos[2][i] = ankle[i] + foot_c[i];
    }
    lever_acc(thigh, r[0], acc[0], a_knee);
    lever_acc(c1, r[0], acc[0], acc_com[0]);
    lever_acc(shank, r[1], acc[1], t);
    for (i = 0; i < 2; i++) {
        a_ankle[i] = a_knee[i] + t[i];
    }
    lever_acc(c2, r[1], acc[1], t);
    for (i = 0; i < 2; i++) {
        acc_com[1][i] = a_knee[i] + t[i];
    }
    lever_acc(foot_c, r[2], acc[2], t);
    for (i = 0; i < 2; i++) {
        acc_com[2][i] = a_ankle[i] + t[i];
    }
    about[0] = hip_pt;
    about[1] = knee;
    about[2] = ankle;
    /* body k takes part in equation e when k >= e (hip: all three, knee:
     * shank and foot, ankle: the foot) */
    for (k = 0; k < 3; k++) {
        for (j = k; j < 3; j++) {
            double arm[2], f[2], mo;
            for (i = 0; i < 2; i++) {
                arm[i] = pos[j][i] - about[k][i];
                f[i] = mass[j] * (acc_com[j][i] - g[i]);
            }
            mo = cross(arm, f) + inertia[j] * acc[j];
            lhs[k] += mo;
            mag[k] += fabs(cross(arm, f)) + fabs(inertia[j] * acc[j]);
        }
    }
    /* external moments: the joint torque at the cut (hip + on the thigh,
     * knee - on the shank since knee = thigh - shank, ankle + on the foot)
     * and the pedal force at the spindle */
    for (k = 0; k < 3; k++) {
        double arm[2];
        const double tj = k == 1 ? -tau[1] : tau[k];
        for (i = 0; i < 2; i++) {
            arm[i] = pin[i] - about[k][i];
        }
        rhs[k] = tj + cross(arm, lam);
        mag[k] += fabs(tj) + fabs(cross(arm, lam));
        worst = fmax(worst, fabs(lhs[k] - rhs[k]) / mag[k]);
    }
    return worst;
}

static void multipliers_are_pedal_forces(void)
{
    double worst = 0.0, f_max = 0.0;
    int trial, kind, n = 0;
    for (kind = 0; kind < 3; kind++) {
        if (kind == PS_MODEL_TRACK) {
            continue; /* moving frame: the fixed-frame balance does not apply */
        }
        for (trial = 0; trial < 100; trial++) {
            ps_params p;
            ps_model m;
            ps_model_eval ev;
            ps_inputs in;
            double x[PS_MODEL_MAX_X], xd[PS_MODEL_MAX_X];
            int i, side;
            if (lg_random_state(&rng, (ps_model_kind)kind, &p, &m, x, 2e-3) != PS_OK) {
                continue;
            }
            for (i = 0; i < PS_N_GEN; i++) {
                in.u[i] = urand(0.0, 1.0);
            }
            for (i = 0; i < PS_N_JOINT; i++) {
                in.joint_torque_Nm[i] = urand(-50.0, 50.0);
            }
            in.brake_torque_Nm = urand(0.0, 40.0);
            PS_CHECK_EQ_INT(ps_model_deriv(&m, x, &in, xd, &ev), PS_OK);
            for (side = 0; side < 2; side++) {
                worst = fmax(worst, leg_moments(&p, &m, x, &in, &ev, side));
                f_max = fmax(f_max, hypot(ev.lambda[2 * side], ev.lambda[2 * side + 1]));
            }
            n++;
        }
    }
    PS_INFO("%d ergometer / trainer states: loop multipliers as the pedal forces in the "
            "moment balances of leg, shank + foot, foot: max rel. residual %.1e (forces up to "
            "%.0f N)", n, worst, f_max);
    PS_CHECK(n >= 150);
    PS_CHECK_LE(worst, 1e-9);
}

int main(void)
{
    PS_RUN(baumgarte_ergometer);
    PS_RUN(baumgarte_trainer);
    PS_RUN(baumgarte_track);
    PS_RUN(reported_loop_errors);
    PS_RUN(multipliers_are_pedal_forces);
    return ps_test_summary("model_constraint");
}
