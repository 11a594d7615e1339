/* test_model_project.c - the projection onto the constraint manifold
 * (model.h ps_model_project) and the drift it removes, against the loop
 * geometry computed here (loop_geometry.h, docs/conventions.md):
 *  - ps_model_project puts q on phi = 0 and phi_g = rear - G crank = 0
 *    and q' on J q' = 0 by the minimum-norm change (the velocity change is
 *    J^T y: orthogonal to every motion the constraints allow; J built here
 *    from the segment levers), from states up to 0.03 rad off the manifold
 *    (loop errors up to about 2 cm), all three model kinds;
 *  - the step's constraint_drift_m output is the loop error of the RK
 *    step's state before the projection (the step redone here with
 *    ps_rk_step and ps_model_deriv). */
#include <math.h>
#include <string.h>

#include "loop_geometry.h"
#include "pedalsim/error.h"
#include "pedalsim/excitation.h"
#include "pedalsim/rk.h"
#include "pedalsim/sim.h"
#include "ps_test.h"

static unsigned long long rng = 0x9E3779B97F4A7C15ull;

/* Solves the n x n system a y = b (n <= 6) by Gaussian elimination with
 * partial pivoting, in place. */
static void solve_small(double a[6][6], double b[6], int n)
{
    int i, j, k;
    for (k = 0; k < n; k++) {
        int piv = k;
        for (i = k + 1; i < n; i++) {
            if (fabs(a[i][k]) > fabs(a[piv][k])) {
                piv = i;
            }
        }
        for (j = 0; j < n; j++) {
            const double t = a[k][j];
            a[k][j] = a[piv][j];
            a[piv][j] = t;
        }
        {
            const double t = b[k];
            b[k] = b[piv];
            b[piv] = t;
        }
        for (i = k + 1; i < n; i++) {
            const double f = a[i][k] / a[k][k];
            for (j = k; j < n; j++) {
                a[i][j] -= f * a[k][j];
            }
            b[i] -= f * b[k];
        }
    }
    for (i = n - 1; i >= 0; i--) {
        for (j = i + 1; j < n; j++) {
            b[i] -= a[i][j] * b[j];
        }
        b[i] /= a[i][i];
    }
}

/* The constraint Jacobian (rows: right loop x, z, left loop x, z, gear)
 * at q, from the loop geometry (d phi / d angle = lever_perp; crank:
 * minus the pedal point's derivative; gear: rear - G crank). */
static int jacobian(const ps_params *p, const ps_model *m, const double *q,
                    double j[5][PS_MODEL_MAX_Q])
{
    const double l[2] = {m->d.thigh_length_m, m->d.shank_length_m};
    const int ic = m->q_crank, nc = m->q_rear >= 0 ? 5 : 4;
    int side, r, c;
    for (r = 0; r < 5; r++) {
        for (c = 0; c < PS_MODEL_MAX_Q; c++) {
            j[r][c] = 0.0;
        }
    }
    for (side = 0; side < 2; side++) {
        const int i0 = m->q_leg[side];
        const double sg = side == 0 ? 1.0 : -1.0, lc = p->crank_length_m;
        double lev[3][2];
        for (c = 0; c < 2; c++) {
            lev[c][0] = l[c] * cos(q[i0 + c]);
            lev[c][1] = l[c] * sin(q[i0 + c]);
        }
        lg_rotated(q[i0 + 2], p->foot_pedal_x_m, p->foot_pedal_z_m, lev[2]);
        for (c = 0; c < 3; c++) {
            j[2 * side][i0 + c] = -lev[c][1];
            j[2 * side + 1][i0 + c] = lev[c][0];
        }
        j[2 * side][ic] = -sg * lc * cos(q[ic]);
        j[2 * side + 1][ic] = sg * lc * sin(q[ic]);
    }
    if (nc == 5) {
        j[4][m->q_rear] = 1.0;
        j[4][ic] = -p->gear_ratio;
    }
    return nc;
}

static void projection_minimum_norm(void)
{
    static const double amp[] = {1e-4, 3e-3, 0.03};
    double worst_pos = 0.0, worst_gear = 0.0, worst_vel = 0.0, worst_range = 0.0;
    double before = 0.0;
    int kind, trial, n = 0;
    size_t a;
    for (kind = 0; kind < 3; kind++) {
        for (a = 0; a < sizeof amp / sizeof amp[0]; a++) {
            for (trial = 0; trial < 25; trial++) {
                ps_params p;
                ps_model m;
                double x[PS_MODEL_MAX_X], qd0[PS_MODEL_MAX_Q], jac[5][PS_MODEL_MAX_Q];
                double jjt[6][6], y[6], delta[PS_MODEL_MAX_Q], dn = 0.0, rn = 0.0;
                const double *q, *qd;
                int i, r, c, nc;
                if (lg_random_state(&rng, (ps_model_kind)kind, &p, &m, x, amp[a]) != PS_OK) {
                    continue;
                }
                before = fmax(before, fmax(lg_side_error(&p, &m, x, 0, 0),
                                           lg_side_error(&p, &m, x, 1, 0)));
                for (i = 0; i < m.nq; i++) {
                    qd0[i] = x[m.x_qd + i];
                }
                PS_CHECK_EQ_INT(ps_model_project(&m, x), PS_OK);
                q = x + m.x_q;
                qd = x + m.x_qd;
                worst_pos = fmax(worst_pos, fmax(lg_side_error(&p, &m, x, 0, 0),
                                                 lg_side_error(&p, &m, x, 1, 0)));
                worst_vel = fmax(worst_vel, fmax(lg_side_error(&p, &m, x, 0, 1),
                                                 lg_side_error(&p, &m, x, 1, 1)));
                if (m.q_rear >= 0) {
                    worst_gear = fmax(worst_gear,
                                      fabs(q[m.q_rear] - p.gear_ratio * q[m.q_crank]) /
                                          (1.0 + fabs(q[m.q_rear])));
                    worst_vel = fmax(worst_vel,
                                     fabs(qd[m.q_rear] - p.gear_ratio * qd[m.q_crank]));
                }
                /* the velocity change is J^T y: y from the normal equations,
                 * then the part of the change outside J's row space */
                nc = jacobian(&p, &m, q, jac);
                for (i = 0; i < m.nq; i++) {
                    delta[i] = qd[i] - qd0[i];
                    dn += delta[i] * delta[i];
                }
                for (r = 0; r < nc; r++) {
                    y[r] = 0.0;
                    for (i = 0; i < m.nq; i++) {
                        y[r] += jac[r][i] * delta[i];
                    }
                    for (c = 0; c < nc; c++) {
                        jjt[r][c] = 0.0;
                        for (i = 0; i < m.nq; i++) {
                            jjt[r][c] += jac[r][i] * jac[c][i];
                        }
                    }
                }
                solve_small(jjt, y, nc);
                for (i = 0; i < m.nq; i++) {
                    double v = delta[i];
                    for (r = 0; r < nc; r++) {
                        v -= jac[r][i] * y[r];
                    }
                    rn += v * v;
                }
                worst_range = fmax(worst_range, sqrt(rn / dn));
                n++;
            }
        }
    }
    PS_INFO("%d projections from loop errors up to %.3f m, rate errors up to 0.5 rad/s: "
            "|phi| after %.1e m, gear %.1e (rel.), |J q'| %.1e m/s; velocity change outside "
            "the row space of J: %.1e of it",
            n, before, worst_pos, worst_gear, worst_vel, worst_range);
    PS_CHECK(n >= 150);
    PS_CHECK(before > 0.01);
    /* the contract's tolerance (proj_tol_m, 1e-14 m by default) plus the
     * round-off between the model's loop error and the one computed here */
    PS_CHECK_LE(worst_pos, 1e-14 + 1e-15);
    PS_CHECK_LE(worst_gear, 1e-15);
    PS_CHECK_LE(worst_vel, 1e-12);
    PS_CHECK_LE(worst_range, 1e-10);
}

typedef struct {
    const ps_model *m;
    const ps_inputs *in;
} step_ctx;

static int step_rhs(void *ctx, const double *x, double *xdot)
{
    const step_ctx *c = (const step_ctx *)ctx;
    return ps_model_deriv(c->m, x, c->in, xdot, NULL);
}

static void drift_is_the_step_error(void)
{
    static ps_sim sim;
    static ps_rk_work work;
    ps_params p;
    ps_inputs in = {{0.0}, {0.0}, 0.0};
    ps_outputs o;
    double worst = 0.0, d_max = 0.0, d_min = 1.0;
    int i, kind, n = 0;
    for (kind = 0; kind < 3; kind++) {
        ps_params_default(&p);
        PS_CHECK_EQ_INT(ps_sim_init(&sim, &p, (ps_model_kind)kind, 1e-3, PS_RK_RK4), PS_OK);
        o = sim.out;
        for (i = 0; i < 1500; i++) {
            double x[PS_MODEL_MAX_X], drift;
            step_ctx ctx;
            ps_excitation_builtin(&p, o.crank_angle_rad, in.u);
            memcpy(x, sim.x, sizeof x);
            ctx.m = &sim.model;
            ctx.in = &in;
            PS_CHECK_EQ_INT(ps_rk_step(ps_rk_tableau_get(PS_RK_RK4), &work, step_rhs, &ctx,
                                       1e-3, x, (size_t)sim.model.nx, NULL),
                            PS_OK);
            PS_CHECK_EQ_INT(ps_sim_step(&sim, &in, &o), PS_OK);
            drift = fmax(lg_side_error(&p, &sim.model, x, 0, 0),
                         lg_side_error(&p, &sim.model, x, 1, 0));
            if (i % 100 == 99) {
                /* beyond the round-off of the two loop computations (~1e-16 m) */
                worst = fmax(worst, fabs(o.constraint_drift_m - drift) - 1e-6 * drift);
                d_max = fmax(d_max, drift);
                d_min = fmin(d_min, drift);
                n++;
            }
        }
    }
    PS_INFO("%d steps of 1.5-s starts (all kinds): constraint_drift_m vs the loop error of the "
            "RK4 step redone here (%.1e .. %.1e m): differences at most 1e-6 of it + %.1e m",
            n, d_min, d_max, worst);
    PS_CHECK(d_max > 1e-12);
    PS_CHECK_LE(worst, 1e-15);
}

int main(void)
{
    PS_RUN(projection_minimum_norm);
    PS_RUN(drift_is_the_step_error);
    return ps_test_summary("model_project");
}
