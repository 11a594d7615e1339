/*
 * test_optimize.c - the optimiser's parts (targets/linux/optimize_*.h):
 * policies (variables, resampling, leg symmetry), the evaluation, stage
 * results independent of the thread count, the L-BFGS refiner on a test
 * function, and the central promise of the tables: replaying a rendered
 * table reproduces the optimiser's trajectory bit for bit and its distance
 * exactly.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "../targets/linux/optimize_eval.h"
#include "../targets/linux/optimize_lbfgs.h"
#include "../targets/linux/optimize_plan.h"
#include "../targets/linux/optimize_policy.h"
#include "../targets/linux/optimize_stage.h"
#include "../targets/linux/optimize_start.h"
#include "../targets/linux/table_io.h"
#include "../targets/linux/table_replay.h"
#include "pedalsim/error.h"
#include "ps_test.h"

#define PI 3.14159265358979323846

static void policy_pack_unpack(void)
{
    ps_params p;
    ps_policy_layout lay;
    ps_policy a, b;
    double v[512], w[512];
    size_t n;
    ps_params_default(&p);
    ps_opt_layout_time(&lay, 3, 6.0);
    ps_policy_from_params(&lay, &p, &a);
    a.lead_on_s = 0.03;
    a.on_rad[2][7] = 1.25;
    n = ps_policy_dim(&lay);
    PS_CHECK_EQ_INT((long long)n, 5 + 3 * 12 * 3);
    ps_policy_pack(&a, v);
    ps_policy_unpack(&lay, v, &b);
    ps_policy_pack(&b, w);
    PS_CHECK(memcmp(v, w, n * sizeof(double)) == 0);
    ps_opt_layout_phased(&lay);
    PS_CHECK_EQ_INT((long long)ps_policy_dim(&lay), 23);
}

/* A constant policy re-expressed on any time layout gives the same u. */
static void policy_resample_exact(void)
{
    ps_params p;
    ps_policy_layout l1, l5;
    ps_policy a, b;
    double ua[PS_N_GEN], ub[PS_N_GEN];
    int i, g, same = 1;
    ps_params_default(&p);
    ps_opt_layout_phased(&l1);
    ps_policy_from_params(&l1, &p, &a);
    a.lead_on_s = 0.04;
    a.lead_off_s = 0.07;
    ps_opt_layout_time(&l5, 5, 6.0);
    ps_policy_resample(&a, &l5, &b);
    for (i = 0; i < 200; i++) {
        const double t = 0.03 * i, th = 0.37 * i, w = 0.05 * i;
        ps_policy_u(&a, t, th, w, ua);
        ps_policy_u(&b, t, th, w, ub);
        for (g = 0; g < PS_N_GEN; g++) {
            same = same && ua[g] == ub[g];
        }
    }
    PS_CHECK(same);
}

/* Mirrored: the left leg at crank angle theta = the right leg at theta + pi. */
static void policy_mirror(void)
{
    ps_params p;
    ps_policy_layout lay;
    ps_policy a;
    double u1[PS_N_GEN], u2[PS_N_GEN], err = 0.0, umin = 1.0, umax = 0.0;
    int i, g;
    ps_params_default(&p);
    ps_opt_layout_phased(&lay);
    ps_policy_from_params(&lay, &p, &a);
    a.lead_on_s = 0.02;
    for (i = 0; i < 360; i++) {
        const double th = i * PI / 180.0;
        ps_policy_u(&a, 1.0, th, 5.0, u1);
        ps_policy_u(&a, 1.0, th + PI, 5.0, u2);
        for (g = 0; g < 6; g++) {
            err = fmax(err, fabs(u1[g + 6] - u2[g]));
            umin = fmin(umin, u1[g]);
            umax = fmax(umax, u1[g]);
        }
    }
    PS_INFO("left(theta) vs right(theta + pi): max difference %.3g; u range %.3f .. %.3f", err,
            umin, umax);
    PS_CHECK_LE(err, 1e-12);
    PS_CHECK(umin >= 0.0 && umax <= 1.0 && umax > 0.5);
}

static void quantize(void)
{
    double u[PS_N_GEN];
    int g, ok = 1;
    for (g = 0; g < PS_N_GEN; g++) {
        u[g] = 0.123456789 * g / 1.4;
    }
    ps_policy_quantize(u);
    for (g = 0; g < PS_N_GEN; g++) {
        const double q = u[g] * PS_TABLE_U_SCALE;
        ok = ok && q == floor(q) && u[g] >= 0.0 && u[g] <= 1.0;
    }
    PS_CHECK(ok);
}

static void evaluate_deterministic(void)
{
    ps_params p;
    ps_opt_problem pb;
    ps_policy_layout lay;
    ps_policy pol;
    ps_opt_result a, b;
    ps_params_default(&p);
    ps_opt_problem_init(&pb, &p, PS_MODEL_ERGOMETER, 1e-3, 1.0);
    ps_opt_layout_phased(&lay);
    ps_policy_from_params(&lay, &p, &pol);
    PS_CHECK_EQ_INT(ps_opt_evaluate(&pb, &pol, &a, NULL), PS_OK);
    PS_CHECK_EQ_INT(ps_opt_evaluate(&pb, &pol, &b, NULL), PS_OK);
    PS_CHECK(memcmp(&a.distance_m, &b.distance_m, sizeof(double)) == 0);
    PS_CHECK(a.distance_m > 1.0);
    PS_INFO("built-in windows, ergometer, 1 s: distance %.6f m, bound excess %.2f deg, score %.6f",
            a.distance_m, a.max_excess_rad * 180.0 / PI, a.score);
    /* a foot angle out of reach: an unusable start, scored as a failure */
    pol.foot_r_rad = 1.5;
    pol.foot_l_rad = 1.5;
    PS_CHECK(ps_opt_evaluate(&pb, &pol, &a, NULL) != PS_OK);
    PS_CHECK(a.fail_code != PS_OK);
    PS_CHECK(a.score <= -pb.fail_penalty_m);
}

/* A run resumed from a saved state is the rest of the full run, bit for
 * bit, also when the policy changes only after the saved step. */
static void evaluate_resume_exact(void)
{
    ps_params p;
    ps_opt_problem pb;
    ps_policy_layout lay;
    ps_policy pol, mod;
    ps_opt_result full, resumed, rm, fm;
    ps_opt_snapshot *snap = (ps_opt_snapshot *)malloc(sizeof *snap);
    int g;
    PS_CHECK(snap != NULL);
    if (snap == NULL) {
        return;
    }
    ps_params_default(&p);
    ps_opt_problem_init(&pb, &p, PS_MODEL_TRACK, 2e-3, 1.2);
    ps_opt_layout_time(&lay, 5, 1.2); /* nodes 0, 0.3, 0.6, 0.9, 1.2 s */
    ps_policy_from_params(&lay, &p, &pol);
    pol.lead_on_s = 0.02;
    PS_CHECK_EQ_INT(ps_opt_evaluate(&pb, &pol, &full, NULL), PS_OK);
    snap->k = 140; /* t = 0.28 s: before node 1 */
    PS_CHECK_EQ_INT(ps_opt_evaluate_from(&pb, &pol, NULL, snap, &resumed, NULL), PS_OK);
    PS_CHECK_EQ_INT(snap->k, 140);
    PS_CHECK(memcmp(&full, &resumed, sizeof full) == 0);
    PS_CHECK_EQ_INT(ps_opt_evaluate_from(&pb, &pol, snap, NULL, &resumed, NULL), PS_OK);
    PS_CHECK(memcmp(&full.score, &resumed.score, sizeof(double)) == 0);
    PS_CHECK(memcmp(&full.distance_m, &resumed.distance_m, sizeof(double)) == 0);
    PS_CHECK(memcmp(&full.violation, &resumed.violation, sizeof(double)) == 0);
    /* nodes 2.. change (they act after node 1, t = 0.3 s): resumed = full */
    mod = pol;
    for (g = 0; g < PS_N_GEN; g++) {
        mod.amp[2][g] *= 0.7;
        mod.on_rad[3][g] += 0.2;
        mod.len_rad[4][g] *= 0.9;
    }
    PS_CHECK_EQ_INT(ps_opt_evaluate(&pb, &mod, &fm, NULL), PS_OK);
    PS_CHECK_EQ_INT(ps_opt_evaluate_from(&pb, &mod, snap, NULL, &rm, NULL), PS_OK);
    PS_CHECK(memcmp(&fm.score, &rm.score, sizeof(double)) == 0);
    PS_CHECK(fm.distance_m != full.distance_m);
    /* only the snapshot (no result): the run stops there, and resuming
     * from it is still the full run */
    snap->k = 140;
    PS_CHECK_EQ_INT(ps_opt_evaluate_from(&pb, &mod, NULL, snap, NULL, NULL), PS_OK);
    PS_CHECK_EQ_INT(snap->k, 140);
    PS_CHECK_EQ_INT(ps_opt_evaluate_from(&pb, &mod, snap, NULL, &rm, NULL), PS_OK);
    PS_CHECK(memcmp(&fm.score, &rm.score, sizeof(double)) == 0);
    PS_CHECK_EQ_INT(ps_opt_evaluate_from(&pb, &pol, NULL, NULL, NULL, NULL), PS_ERR_ARG);
    /* a step the run never reaches */
    snap->k = 100000;
    PS_CHECK_EQ_INT(ps_opt_evaluate_from(&pb, &pol, NULL, snap, &resumed, NULL), PS_OK);
    PS_CHECK(snap->k == PS_OPT_NO_SNAPSHOT);
    snap->k = 100000;
    PS_CHECK_EQ_INT(ps_opt_evaluate_from(&pb, &pol, NULL, snap, NULL, NULL), PS_OK);
    PS_CHECK(snap->k == PS_OPT_NO_SNAPSHOT);
    PS_INFO("track 1.2 s: full %.12f m, resumed at step 140 identical; changed after node 1:"
            " %.12f m both ways",
            full.distance_m, fm.distance_m);
    free(snap);
}

/* Runs st from start on a 1-thread and a 2-thread pool: the results must
 * be identical, and never below the start. */
static void run_on_1_and_2_threads(const ps_opt_problem *pb, const ps_opt_stage *st,
                                   const ps_policy *start, ps_opt_stage_result *r1,
                                   ps_opt_stage_result *r2)
{
    ps_pool pool1, pool2;
    PS_CHECK(ps_pool_init(&pool1, 1) == 0 && ps_pool_init(&pool2, 2) == 0);
    PS_CHECK(ps_opt_run_stage(pb, st, start, &pool1, NULL, NULL, NULL, r1) == 0);
    PS_CHECK(ps_opt_run_stage(pb, st, start, &pool2, NULL, NULL, NULL, r2) == 0);
    PS_CHECK(memcmp(&r1->best, &r2->best, sizeof r1->best) == 0);
    PS_CHECK(memcmp(&r1->best_r.score, &r2->best_r.score, sizeof(double)) == 0);
    PS_CHECK_EQ_INT(r1->evals, r2->evals);
    PS_CHECK(r1->best_r.score >= r1->start_score);
    ps_pool_free(&pool1);
    ps_pool_free(&pool2);
}

/* A windowed stage: the same on 1 and 2 threads, its best is what a full
 * evaluation of its policy scores, and it never loses the start. */
static void stage_windows(void)
{
    ps_params p;
    ps_opt_problem pb;
    ps_opt_stage st;
    ps_policy start;
    ps_opt_stage_result r1, r2, r3;
    ps_opt_result check;
    ps_opt_problem pbs;
    ps_params_default(&p);
    ps_opt_problem_init(&pb, &p, PS_MODEL_TRACK, 2e-3, 1.2);
    memset(&st, 0, sizeof st);
    st.name = "windows";
    st.method = PS_OPT_CMAES;
    ps_opt_layout_time(&st.lay, 5, 1.2);
    st.dt_s = 2e-3;
    st.max_iter = 3;
    st.tol_m = 1e-9;
    st.sigma0 = 0.01;
    st.seed = 11;
    st.box_penalty_m = 10.0;
    st.window_nodes = 2; /* windows: nodes {0, 1} (+ globals), {2, 3, 4} */
    st.sweeps = 2;
    PS_CHECK_EQ_INT(ps_opt_stage_windows(&st), 2);
    PS_CHECK_EQ_INT(ps_opt_stage_max_gens(&st), 12);
    ps_policy_from_params(&st.lay, &p, &start);
    run_on_1_and_2_threads(&pb, &st, &start, &r1, &r2);
    PS_CHECK_EQ_INT(r1.iters, 12);
    ps_opt_problem_at_dt(&pb, st.dt_s, &pbs);
    PS_CHECK_EQ_INT(ps_opt_evaluate(&pbs, &r1.best, &check, NULL), PS_OK);
    PS_CHECK(memcmp(&check.score, &r1.best_r.score, sizeof(double)) == 0);
    PS_INFO("2 windows x 2 sweeps x 3 generations: %.9f -> %.9f m, %ld evaluations,"
            " 1 = 2 threads, full re-evaluation identical",
            r1.start_score, r1.best_r.score, r1.evals);
    /* a sweep that gains less than sweep_gain_min of the score is the last:
     * the same as a stage of one sweep, stop "sweepgain" */
    st.sweeps = 1;
    run_on_1_and_2_threads(&pb, &st, &start, &r1, &r2);
    st.sweeps = 3;
    st.sweep_gain_min = 1e9;
    run_on_1_and_2_threads(&pb, &st, &start, &r2, &r3);
    PS_CHECK_EQ_INT(r2.iters, 6);
    PS_CHECK(r2.stop_name != NULL && strcmp(r2.stop_name, "sweepgain") == 0);
    PS_CHECK(memcmp(&r1.best_r.score, &r2.best_r.score, sizeof(double)) == 0);
    /* and a sweep that gains more lets the next one run */
    st.sweep_gain_min = 1e-12;
    run_on_1_and_2_threads(&pb, &st, &start, &r2, &r3);
    PS_CHECK(r2.iters > 6);
}

/* The look-ahead's least squares (ps_opt_lsq2) against solutions by hand. */
static void lsq2_by_hand(void)
{
    double x[10][2], y[10], c[2];
    size_t i;
    for (i = 0; i < 10; i++) {
        x[i][0] = 0.01 * (double)i - 0.04;
        x[i][1] = 0.003 * (double)((i * 7) % 10) - 0.01;
        y[i] = 2.0 * x[i][0] - 3.0 * x[i][1];
    }
    ps_opt_lsq2(10, (const double(*)[2])x, y, c);
    PS_CHECK_NEAR(c[0], 2.0, 1e-4);
    PS_CHECK_NEAR(c[1], -3.0, 1e-4);
    /* fewer than 3 samples: no fit */
    ps_opt_lsq2(2, (const double(*)[2])x, y, c);
    PS_CHECK(c[0] == 0.0 && c[1] == 0.0);
    /* collinear regressors (x2 = 2 x1), y = 5 x1: the ridge picks the
     * least-norm solution of c1 + 2 c2 = 5, (1, 2) */
    for (i = 0; i < 10; i++) {
        x[i][1] = 2.0 * x[i][0];
        y[i] = 5.0 * x[i][0];
    }
    ps_opt_lsq2(10, (const double(*)[2])x, y, c);
    PS_CHECK_NEAR(c[0], 1.0, 1e-4);
    PS_CHECK_NEAR(c[1], 2.0, 1e-4);
    /* every x zero, or sums that overflow: no fit */
    for (i = 0; i < 10; i++) {
        x[i][0] = x[i][1] = 0.0;
    }
    ps_opt_lsq2(10, (const double(*)[2])x, y, c);
    PS_CHECK(c[0] == 0.0 && c[1] == 0.0);
    for (i = 0; i < 10; i++) {
        x[i][0] = 1e200;
        x[i][1] = -1e200 * (double)i;
    }
    ps_opt_lsq2(10, (const double(*)[2])x, y, c);
    PS_CHECK(c[0] == 0.0 && c[1] == 0.0);
}

/* The result of a run stopped at a snapshot (ps_opt_result_at) is the
 * result of a run of that many steps, bit for bit: the look-ahead windows
 * score a calibration run's state at k_e with it. */
static void result_at_snapshot(void)
{
    ps_params p;
    ps_opt_problem pb, pbk;
    ps_policy_layout lay;
    ps_policy pol;
    ps_opt_result full, part, at;
    ps_opt_snapshot *snap = (ps_opt_snapshot *)malloc(sizeof *snap);
    PS_CHECK(snap != NULL);
    if (snap == NULL) {
        return;
    }
    ps_params_default(&p);
    ps_opt_problem_init(&pb, &p, PS_MODEL_TRACK, 2e-3, 1.2);
    ps_opt_layout_time(&lay, 5, 1.2);
    ps_policy_from_params(&lay, &p, &pol);
    /* a foot angle that drives the ankle past its bound early: the
     * penalty sums and the last state's excess must both be counted */
    pol.foot_r_rad += 0.45;
    pbk = pb;
    pbk.n_steps = 300;
    PS_CHECK_EQ_INT(ps_opt_evaluate(&pbk, &pol, &part, NULL), PS_OK);
    snap->k = 300;
    PS_CHECK_EQ_INT(ps_opt_evaluate_from(&pb, &pol, NULL, snap, &full, NULL), PS_OK);
    PS_CHECK_EQ_INT(snap->k, 300);
    ps_opt_result_at(&pb, snap, &at);
    PS_CHECK(memcmp(&part, &at, sizeof part) == 0);
    PS_CHECK(part.violation > 0.0);
    PS_CHECK(part.end_rate_rad_s > 0.0 && part.end_crank_rad != full.end_crank_rad);
    PS_CHECK(full.distance_m > part.distance_m);
    PS_INFO("600 ms stopped at the snapshot: %.12f m, score %.12f, crank %.6f rad at %.6f"
            " rad/s, as a 300-step run; full 1.2 s %.9f m",
            at.distance_m, at.score, at.end_crank_rad, at.end_rate_rad_s, full.distance_m);
    free(snap);
}

/* A windowed stage with a look-ahead: the same on 1 and 2 threads, its best
 * is what a full evaluation of its policy scores (the surrogate only ranks
 * candidates), it never loses the start, and its planned cost is below the
 * stage's without look-ahead. */
static void stage_windows_lookahead(void)
{
    ps_params p;
    ps_opt_problem pb, pbs;
    ps_opt_stage st;
    ps_policy start;
    ps_opt_stage_result r1, r2, r0, r3;
    ps_opt_result check;
    double cost0, cost1;
    ps_params_default(&p);
    ps_opt_problem_init(&pb, &p, PS_MODEL_TRACK, 2e-3, 1.8);
    memset(&st, 0, sizeof st);
    st.name = "windows";
    st.method = PS_OPT_CMAES;
    ps_opt_layout_time(&st.lay, 7, 1.8); /* nodes every 0.3 s */
    st.dt_s = 2e-3;
    st.max_iter = 12; /* generations 0 and 10 of a look-ahead window calibrate */
    st.tol_m = 1e-9;
    st.sigma0 = 0.01;
    st.seed = 5;
    st.box_penalty_m = 10.0;
    st.window_nodes = 2; /* {0, 1} (+ globals), {2, 3}: look-ahead, {4, 5, 6} */
    cost0 = ps_opt_stage_cost(&st, 1.8);
    st.lookahead_s = 0.3; /* window 1 ends at step (1.2 + 0.3) / 2 ms = 750 of 900 */
    cost1 = ps_opt_stage_cost(&st, 1.8);
    PS_CHECK(cost1 < cost0);
    ps_policy_from_params(&st.lay, &p, &start);
    run_on_1_and_2_threads(&pb, &st, &start, &r1, &r2);
    ps_opt_problem_at_dt(&pb, st.dt_s, &pbs);
    PS_CHECK_EQ_INT(ps_opt_evaluate(&pbs, &r1.best, &check, NULL), PS_OK);
    PS_CHECK(memcmp(&check.score, &r1.best_r.score, sizeof(double)) == 0);
    PS_CHECK(r1.best_r.score > r1.start_score);
    /* the look-ahead window runs its incumbent once more (to k_e and the
     * end) and confirms 2 points at its end: 3 evaluations more */
    st.lookahead_s = 0.0;
    run_on_1_and_2_threads(&pb, &st, &start, &r0, &r3);
    PS_CHECK_EQ_INT(r1.evals, r0.evals + 3);
    /* the surrogate's check: generation 10 of window 2 (16 candidates,
     * lambda of 72 variables) against the fit to generation 0 */
    PS_CHECK_EQ_INT(r1.sur_windows, 1);
    PS_CHECK_EQ_INT(r1.sur_n, 16);
    PS_CHECK_EQ_INT(r1.sur_worst_sweep, 1);
    PS_CHECK_EQ_INT(r1.sur_worst_window, 2);
    PS_CHECK(r1.sur_s2 > 0.0 && r1.sur_e2 > 0.0);
    PS_CHECK(r1.sur_worst == sqrt(r1.sur_e2 / r1.sur_s2));
    PS_CHECK(r1.sur_worst < 0.5); /* it ranks: its error well below the spread */
    PS_CHECK_EQ_INT(r0.sur_windows, 0);
    PS_CHECK_EQ_INT(r0.sur_n, 0);
    PS_INFO("3 windows x 12 generations: %.9f -> %.9f m with a 0.3-s look-ahead (planned"
            " cost %.0f steps), %.9f m without (%.0f); full re-evaluation identical; "
            "surrogate rms error %.2e m against a spread of %.2e m",
            r1.start_score, r1.best_r.score, cost1, r0.best_r.score, cost0,
            sqrt(r1.sur_e2 / (double)r1.sur_n), sqrt(r1.sur_s2 / (double)r1.sur_n));
}

/* The same stage on 1 and 2 threads: identical results. */
static void stage_thread_independent(void)
{
    ps_params p;
    ps_opt_problem pb;
    ps_opt_plan plan;
    ps_policy start;
    ps_opt_stage_result r1, r2;
    ps_opt_stage st;
    ps_params_default(&p);
    ps_opt_problem_init(&pb, &p, PS_MODEL_ERGOMETER, 2e-3, 0.6);
    ps_opt_plan_make(&plan, 2e-3, 0.6, 0.02, 7);
    st = plan.st[1];
    st.max_iter = 4;
    ps_policy_from_params(&st.lay, &p, &start);
    run_on_1_and_2_threads(&pb, &st, &start, &r1, &r2);
    PS_INFO("4 generations, 1 vs 2 threads: %.9f vs %.9f m (start %.6f)", r1.best_r.score,
            r2.best_r.score, r1.start_score);
}

/* An L-BFGS stage on 1 and 3 threads: identical results. Its line search
 * tries a batch of step lengths at once and keeps the best of the batch,
 * so the batch size must not follow the pool (3 threads used to try 3
 * step lengths a round, 1 and 2 threads 2). */
static void stage_lbfgs_thread_independent(void)
{
    ps_params p;
    ps_opt_problem pb;
    ps_opt_plan plan;
    ps_policy start;
    ps_opt_stage st;
    ps_opt_stage_result r1, r3;
    ps_pool pool1, pool3;
    ps_params_default(&p);
    ps_opt_problem_init(&pb, &p, PS_MODEL_ERGOMETER, 2e-3, 0.6);
    ps_opt_plan_make(&plan, 2e-3, 0.6, 0.02, 7);
    st = plan.st[1];
    st.name = "lbfgs";
    st.method = PS_OPT_LBFGS;
    st.max_iter = 6;
    st.tol_m = 0.0;
    st.fd_step = 1e-3;
    ps_policy_from_params(&st.lay, &p, &start);
    PS_CHECK(ps_pool_init(&pool1, 1) == 0 && ps_pool_init(&pool3, 3) == 0);
    PS_CHECK(ps_opt_run_stage(&pb, &st, &start, &pool1, NULL, NULL, NULL, &r1) == 0);
    PS_CHECK(ps_opt_run_stage(&pb, &st, &start, &pool3, NULL, NULL, NULL, &r3) == 0);
    PS_CHECK(memcmp(&r1.best, &r3.best, sizeof r1.best) == 0);
    PS_CHECK(memcmp(&r1.best_r.score, &r3.best_r.score, sizeof(double)) == 0);
    PS_CHECK_EQ_INT(r1.evals, r3.evals);
    PS_CHECK_EQ_INT(r1.iters, r3.iters);
    PS_CHECK(r1.best_r.score > r1.start_score);
    PS_INFO("L-BFGS, %ld iterations, %ld evaluations: %.9f -> %.9f m on 1 thread, %.9f m "
            "(%ld evaluations) on 3",
            r1.iters, r1.evals, r1.start_score, r1.best_r.score, r3.best_r.score, r3.evals);
    ps_pool_free(&pool1);
    ps_pool_free(&pool3);
}

/* Every stage of the plan simulates the whole horizon: a search step
 * divides it (5.001 s at 2.5 ms used to be 5.000 s, at 2 ms 5.002 s). */
static void plan_steps_divide_horizon(void)
{
    static const double durations[] = {6.0, 5.001, 0.1005, 6.0, 0.003};
    static const double dts[] = {1e-3, 1e-3, 5e-4, 4e-3, 1e-3};
    size_t c;
    int i;
    /* the default plan's steps are the literals 2.5 ms and 2 ms */
    PS_CHECK(ps_opt_search_step(1e-3, 6.0, 0.0025) == 0.0025);
    PS_CHECK(ps_opt_search_step(1e-3, 6.0, 0.002) == 0.002);
    PS_CHECK(ps_opt_search_step(4e-3, 6.0, 0.0025) == 4e-3);
    PS_CHECK_NEAR(ps_opt_search_step(1e-3, 5.001, 0.0025), 5.001 / 2001.0, 1e-18);
    PS_CHECK_NEAR(ps_opt_search_step(1e-3, 5.001, 0.002), 5.001 / 2501.0, 1e-18);
    for (c = 0; c < sizeof durations / sizeof durations[0]; c++) {
        ps_params p;
        ps_opt_problem pb, pbs;
        ps_opt_plan plan;
        ps_params_default(&p);
        ps_opt_problem_init(&pb, &p, PS_MODEL_TRACK, dts[c], durations[c]);
        ps_opt_plan_make(&plan, dts[c], durations[c], 1.0, 1);
        for (i = 0; i <= plan.n; i++) {
            const ps_opt_stage *st = i < plan.n ? &plan.st[i] : &plan.check;
            ps_opt_problem_at_dt(&pb, st->dt_s, &pbs);
            PS_CHECK(st->dt_s >= dts[c]);
            PS_CHECK(st->dt_s <= (dts[c] > 0.0025 ? dts[c] : 0.0025));
            PS_CHECK_NEAR((double)pbs.n_steps * pbs.dt_s, durations[c], 1e-12 * durations[c]);
        }
    }
    PS_INFO("5.001 s at 1 ms: search steps %.9g and %.9g s, every stage 5.001 s",
            ps_opt_search_step(1e-3, 5.001, 0.0025), ps_opt_search_step(1e-3, 5.001, 0.002));
}

/* A policy written into a table's policy lines and read back: bit for bit,
 * and refused for another model, no policy, another horizon. */
static void policy_table_round_trip(void)
{
    ps_params p;
    ps_policy_layout lay;
    ps_policy a, b;
    ps_table_file tf;
    char msg[512];
    int k, g, mirrored;
    ps_params_default(&p);
    for (mirrored = 0; mirrored <= 1; mirrored++) {
        ps_opt_layout_time(&lay, mirrored ? 3 : 17, 6.0);
        lay.mirrored = mirrored;
        ps_policy_from_params(&lay, &p, &a);
        a.lead_on_s = 0.0123456789012345678;
        a.lead_off_s = -0.01;
        a.ramp_rad = 0.3;
        for (k = 0; k < lay.n_nodes; k++) {
            for (g = 0; g < PS_N_GEN; g++) {
                a.on_rad[k][g] += 0.001 * (k + 1) * (g + 1) / 3.0;
                a.amp[k][g] = fmod(0.37 * (k + g), 1.0);
            }
        }
        {
            double v[PS_OPT_MAX_DIM], w[PS_OPT_MAX_DIM];
            size_t n = ps_policy_dim(&lay);
            ps_policy_pack(&a, v);
            ps_policy_unpack(&lay, v, &a); /* mirrored: the left leg follows */
            memset(&tf, 0, sizeof tf);
            tf.model = PS_MODEL_TRACK;
            ps_opt_policy_to_table(&a, &tf.policy);
            PS_CHECK_EQ_INT(ps_opt_policy_from_table(&tf, PS_MODEL_TRACK, 6.0, &b, msg,
                                                     sizeof msg),
                            PS_OK);
            ps_policy_pack(&b, w);
            PS_CHECK(memcmp(v, w, n * sizeof(double)) == 0);
            PS_CHECK(b.lay.n_nodes == a.lay.n_nodes && b.lay.mirrored == a.lay.mirrored);
            PS_CHECK(memcmp(b.lay.node, a.lay.node, (size_t)a.lay.n_nodes * sizeof(double)) == 0);
        }
    }
    PS_CHECK_EQ_INT(ps_opt_policy_from_table(&tf, PS_MODEL_ERGOMETER, 6.0, &b, msg, sizeof msg),
                    PS_ERR_MISMATCH);
    PS_CHECK(strstr(msg, "for the track model, not ergometer") != NULL);
    PS_CHECK_EQ_INT(ps_opt_policy_from_table(&tf, PS_MODEL_TRACK, 5.0, &b, msg, sizeof msg),
                    PS_ERR_MISMATCH);
    PS_CHECK(strstr(msg, "spans 0 .. 6 s") != NULL);
    /* one node (a phased policy): constant in time, any horizon */
    ps_opt_layout_phased(&lay);
    ps_policy_from_params(&lay, &p, &a);
    ps_opt_policy_to_table(&a, &tf.policy);
    PS_CHECK_EQ_INT(ps_opt_policy_from_table(&tf, PS_MODEL_TRACK, 5.0, &b, msg, sizeof msg),
                    PS_OK);
    PS_CHECK(b.lay.n_nodes == 1 && b.lay.mirrored == 1 && b.amp[0][6] == a.amp[0][0]);
    tf.policy.present = 0;
    PS_CHECK_EQ_INT(ps_opt_policy_from_table(&tf, PS_MODEL_TRACK, 6.0, &b, msg, sizeof msg),
                    PS_ERR_FORMAT);
    PS_CHECK(strstr(msg, "no policy lines") != NULL);
}

/* The gradient refiner on the Rosenbrock function mapped to the box. */
static void rosen_batch(void *ctx, const double *Z, size_t count, double *F)
{
    const size_t n = *(const size_t *)ctx;
    size_t k, i;
    for (k = 0; k < count; k++) {
        const double *z = Z + k * n;
        double s = 0.0;
        for (i = 0; i + 1 < n; i++) {
            const double x = 4.0 * z[i] - 2.0, y = 4.0 * z[i + 1] - 2.0;
            s += 100.0 * (x * x - y) * (x * x - y) + (x - 1.0) * (x - 1.0);
        }
        F[k] = s;
    }
}

static void lbfgs_rosenbrock(void)
{
    size_t n = 10, i;
    double z[10];
    ps_lbfgs_opts o;
    ps_lbfgs_result r;
    for (i = 0; i < n; i++) {
        z[i] = 0.3;
    }
    memset(&o, 0, sizeof o);
    o.max_iter = 500;
    o.memory = 8;
    o.fd_step = 1e-7;
    o.ftol = 1e-14;
    o.ls_batch = 2;
    PS_CHECK(ps_lbfgs_minimize(n, z, &o, rosen_batch, &n, NULL, NULL, NULL, &r) == 0);
    PS_INFO("Rosenbrock n=10 on the box: f %.3g -> %.3g in %ld iterations, %ld evaluations, "
            "stop %s",
            r.f0, r.f, r.iters, r.evals, ps_lbfgs_stop_name(r.stop));
    PS_CHECK_LE(r.f, 1e-6);
    PS_CHECK_NEAR(4.0 * z[0] - 2.0, 1.0, 1e-3);
}

/* Render a trajectory into a table file, load it back, replay it: every
 * recorded value and the distance must come back bit for bit. */
static void replay_bit_exact_model(ps_model_kind model, double duration_s)
{
    char path[256], msg[1024];
    ps_params p, pr;
    ps_opt_problem pb;
    ps_policy_layout lay;
    ps_policy pol;
    ps_opt_result r;
    ps_opt_trace tr;
    ps_table_file tf;
    ps_replay rp;
    static ps_sim sim;
    ps_inputs in;
    ps_outputs o;
    uint32_t n, k;
    int warned, g, same = 1, rc;
    double *act, *tq;
    ps_params_default(&p);
    ps_opt_problem_init(&pb, &p, model, 1e-3, duration_s);
    pb.quantize_u = 1;
    ps_opt_layout_time(&lay, 3, duration_s);
    ps_policy_from_params(&lay, &p, &pol);
    pol.lead_on_s = 0.02;
    pol.amp[1][3] = 0.61;
    n = pb.n_steps;
    PS_CHECK(ps_table_file_alloc(&tf, n) == 0);
    act = (double *)calloc((size_t)(n + 1) * PS_N_GEN, sizeof(double));
    tq = (double *)calloc((size_t)(n + 1) * PS_N_JOINT, sizeof(double));
    memset(&tr, 0, sizeof tr);
    tr.u_q = tf.u_q;
    tr.act = act;
    tr.torque_Nm = tq;
    tr.crank_rad = tf.crank_rad;
    tr.cadence_rpm = tf.cadence_rpm;
    PS_CHECK_EQ_INT(ps_opt_evaluate(&pb, &pol, &r, &tr), PS_OK);
    PS_CHECK_EQ_INT(r.fail_code, PS_OK);
    tf.model = model;
    tf.dt_s = pb.dt_s;
    tf.rk_method = pb.rk_method;
    tf.foot_r_rad = pol.foot_r_rad;
    tf.foot_l_rad = pol.foot_l_rad;
    pr = p;
    pr.init_foot_angle_r_rad = pol.foot_r_rad;
    pr.init_foot_angle_l_rad = pol.foot_l_rad;
    tf.param_hash = ps_table_params_hash(&pr, tf.model);
    tf.distance_m = r.distance_m;
    tf.end_crank_rad = tf.crank_rad[n];
    tf.end_cadence_rpm = tf.cadence_rpm[n];
    memcpy(tf.act, act, (size_t)n * PS_N_GEN * sizeof(double));
    memcpy(tf.torque_Nm, tq, (size_t)n * PS_N_JOINT * sizeof(double));
    for (k = 0; k < n; k++) {
        tf.t_s[k] = (double)k * pb.dt_s;
    }
    snprintf(path, sizeof path, "/tmp/ps_test_optimize_%ld_%d.csv", (long)getpid(), (int)model);
    PS_CHECK(ps_table_file_write(path, &tf, msg, sizeof msg) == 0);
    ps_table_file_free(&tf);

    ps_params_default(&p);
    rc = ps_replay_open(&rp, path, model, &p, 0, &warned, msg, sizeof msg);
    PS_CHECK_EQ_INT(rc, PS_OK);
    if (rc != PS_OK) {
        printf("    %s\n", msg);
        free(act);
        free(tq);
        return;
    }
    PS_CHECK(!warned);
    PS_CHECK_EQ_INT(ps_sim_init(&sim, &p, model, rp.table.dt_s, rp.table.rk_method), PS_OK);
    memset(&in, 0, sizeof in);
    o = *ps_sim_outputs(&sim);
    for (k = 0; k < n; k++) {
        /* the state at the start of step k, as the table recorded it */
        same = same && o.crank_angle_rad == rp.tf.crank_rad[k] &&
               o.cadence_rpm == rp.tf.cadence_rpm[k];
        for (g = 0; g < PS_N_GEN; g++) {
            same = same && o.activation[g] == rp.tf.act[(size_t)k * PS_N_GEN + (size_t)g];
        }
        for (g = 0; g < PS_N_JOINT; g++) {
            same = same && o.active_torque_Nm[g] ==
                               rp.tf.torque_Nm[(size_t)k * PS_N_JOINT + (size_t)g];
        }
        PS_CHECK_EQ_INT(ps_replay_u(&rp, &o, in.u), PS_OK);
        PS_CHECK_EQ_INT(ps_sim_step(&sim, &in, &o), PS_OK);
    }
    PS_CHECK(same);
    PS_CHECK(o.distance_m == rp.table.distance_m);
    PS_CHECK(o.crank_angle_rad == rp.tf.end_crank_rad);
    PS_INFO("%s, %.1f s: replayed distance %.17g m, table %.17g m, every row bit-identical: %s",
            model == PS_MODEL_TRACK ? "track" : "ergometer", duration_s, o.distance_m,
            rp.table.distance_m, same ? "yes" : "NO");
    /* the map continues the replay past the table's end */
    PS_CHECK(rp.have_map);
    PS_CHECK_EQ_INT(ps_replay_u(&rp, &o, in.u), PS_OK);
    ps_replay_close(&rp);
    remove(path);
    free(act);
    free(tq);
}

static void replay_bit_exact(void)
{
    replay_bit_exact_model(PS_MODEL_ERGOMETER, 3.0);
    /* 6 s also under the sanitizers: a shorter track start covers less than
     * one crank revolution, for which no crank-angle x cadence map exists. */
    replay_bit_exact_model(PS_MODEL_TRACK, 6.0);
}

/* The boxes ps_policy_bounds documents, entry by entry, for a 2-node free
 * layout: feet +-0.5 rad around the base's, leads [-0.05, 0.2] s, ramp
 * [0.05, 1.5] rad, then per node and generator on within +-pi of the
 * start value of its exertion (left = right), len [0, 2 pi], amp [0, 1]. */
static void policy_bounds_documented(void)
{
    ps_params p;
    ps_policy_layout lay;
    const double start_on[6] = {0.1, 0.2, 0.3, 0.4, 0.5, 0.6};
    double lo[PS_OPT_MAX_DIM], hi[PS_OPT_MAX_DIM];
    int k, g, ok = 1;
    ps_params_default(&p);
    p.init_foot_angle_r_rad = -0.3;
    p.init_foot_angle_l_rad = -0.9;
    ps_opt_layout_time(&lay, 2, 6.0);
    lay.mirrored = 0;
    PS_CHECK_EQ_INT((long long)ps_policy_dim(&lay), 5 + 2 * 12 * 3);
    ps_policy_bounds(&lay, &p, start_on, lo, hi);
    PS_CHECK(lo[0] == -0.8 && hi[0] == -0.3 + 0.5 && lo[1] == -0.9 - 0.5 && hi[1] == -0.4);
    PS_CHECK(lo[2] == -0.05 && hi[2] == 0.2 && lo[3] == -0.05 && hi[3] == 0.2);
    PS_CHECK(lo[4] == 0.05 && hi[4] == 1.5);
    for (k = 0; k < 2; k++) {
        for (g = 0; g < PS_N_GEN; g++) {
            const size_t i = 5u + ((size_t)k * PS_N_GEN + (size_t)g) * 3u;
            ok = ok && lo[i] == start_on[g % 6] - PI && hi[i] == start_on[g % 6] + PI;
            ok = ok && lo[i + 1] == 0.0 && hi[i + 1] == 2.0 * PI;
            ok = ok && lo[i + 2] == 0.0 && hi[i + 2] == 1.0;
        }
    }
    PS_CHECK(ok);
}

/* The window of ps_policy_u worked out by hand: generator 0 on at 1 rad for
 * 2 rad, level 0.8, ramps 0.5 rad: at 1.25 rad a quarter into it, d =
 * 0.25, 0.8 * (1 - cos(pi / 2)) / 2 = 0.4; at 2 rad full; at 2.875 rad
 * 0.125 before its end, 0.8 * (1 - cos(pi / 4)) / 2; 0 outside; periodic.
 * The left leg's generator 6 follows its crank (+ pi). With the crank at
 * 10 rad/s and leads 0.01 / 0.03 s the window opens 0.1 rad and closes
 * 0.3 rad earlier. A level above 1 acts as 1; a window of 2 pi is on all
 * round. */
static void policy_window_by_hand(void)
{
    ps_params p;
    ps_policy_layout lay;
    ps_policy pol;
    double u[PS_N_GEN];
    const double edge = 0.8 * 0.5 * (1.0 - cos(PI / 4.0));
    ps_params_default(&p);
    ps_opt_layout_phased(&lay);
    lay.mirrored = 0;
    ps_policy_from_params(&lay, &p, &pol);
    pol.ramp_rad = 0.5;
    pol.on_rad[0][0] = 1.0;
    pol.len_rad[0][0] = 2.0;
    pol.amp[0][0] = 0.8;
    pol.on_rad[0][6] = 1.0;
    pol.len_rad[0][6] = 2.0;
    pol.amp[0][6] = 0.8;
    ps_policy_u(&pol, 0.0, 1.25, 0.0, u);
    PS_CHECK_NEAR(u[0], 0.4, 1e-15);
    PS_CHECK_NEAR(u[6], 0.0, 0.0);
    ps_policy_u(&pol, 0.0, 2.0, 0.0, u);
    PS_CHECK_NEAR(u[0], 0.8, 0.0);
    ps_policy_u(&pol, 0.0, 2.875, 0.0, u);
    PS_CHECK_NEAR(u[0], edge, 1e-15);
    ps_policy_u(&pol, 0.0, 0.9, 0.0, u);
    PS_CHECK(u[0] == 0.0);
    ps_policy_u(&pol, 0.0, 3.01, 0.0, u);
    PS_CHECK(u[0] == 0.0);
    ps_policy_u(&pol, 0.0, 1.25 - 4.0 * PI, 0.0, u);
    PS_CHECK_NEAR(u[0], 0.4, 1e-14);
    ps_policy_u(&pol, 0.0, 1.25 - PI, 0.0, u); /* left crank at 1.25 rad */
    PS_CHECK_NEAR(u[6], 0.4, 1e-14);
    pol.lead_on_s = 0.01;
    pol.lead_off_s = 0.03;
    ps_policy_u(&pol, 0.0, 1.15, 10.0, u); /* opens at 0.9 */
    PS_CHECK_NEAR(u[0], 0.4, 1e-14);
    ps_policy_u(&pol, 0.0, 2.575, 10.0, u); /* closes at 2.7 */
    PS_CHECK_NEAR(u[0], edge, 1e-14);
    pol.lead_on_s = 0.0;
    pol.lead_off_s = 0.0;
    pol.amp[0][0] = 1.5;
    ps_policy_u(&pol, 0.0, 1.25, 0.0, u);
    PS_CHECK_NEAR(u[0], 0.5, 1e-15);
    pol.len_rad[0][0] = 2.0 * PI;
    ps_policy_u(&pol, 0.0, 1.0, 0.0, u);
    PS_CHECK(u[0] == 1.0);
}

/* The nodes: on, len and amp linear in the progress variable between
 * nodes, constant outside. Nodes at 0, 1, 3 s with on = 1, 2, 2.5 rad:
 * at 0.25 s on = 1.25, at 1.5 s 2.125, before 0 s 1 and after 3 s 2.5;
 * found where the 0.5-rad ramp is half-way up (0.25 rad into the window). */
static void policy_nodes_linear(void)
{
    ps_params p;
    ps_policy_layout lay;
    ps_policy pol, fine, cad;
    const double t[4] = {0.25, 1.5, -1.0, 5.0}, on[4] = {1.25, 2.125, 1.0, 2.5};
    double u[PS_N_GEN];
    int c, g, k, same = 1;
    ps_params_default(&p);
    ps_opt_layout_time(&lay, 3, 3.0);
    lay.node[1] = 1.0;
    ps_policy_from_params(&lay, &p, &pol);
    pol.ramp_rad = 0.5;
    for (k = 0; k < 3; k++) {
        pol.on_rad[k][0] = k == 0 ? 1.0 : (k == 1 ? 2.0 : 2.5);
        pol.len_rad[k][0] = 2.0;
        pol.amp[k][0] = 1.0;
    }
    for (c = 0; c < 4; c++) {
        ps_policy_u(&pol, t[c], on[c] + 0.25, 0.0, u);
        PS_CHECK_NEAR(u[0], 0.5, 1e-12);
    }
    /* resampled on nodes that include the old ones: the same excitations */
    {
        ps_policy_layout l5;
        const double nodes[5] = {0.0, 0.5, 1.0, 2.0, 3.0};
        l5 = lay;
        l5.n_nodes = 5;
        memcpy(l5.node, nodes, sizeof nodes);
        ps_policy_resample(&pol, &l5, &fine);
        for (k = 0; k < 60; k++) {
            double a[PS_N_GEN], b[PS_N_GEN];
            ps_policy_u(&pol, 0.05 * k, 0.3 * k, 4.0, a);
            ps_policy_u(&fine, 0.05 * k, 0.3 * k, 4.0, b);
            for (g = 0; g < PS_N_GEN; g++) {
                same = same && fabs(a[g] - b[g]) <= 1e-12;
            }
        }
        PS_CHECK(same);
        PS_CHECK(fine.on_rad[1][0] == 1.5 && fine.on_rad[3][0] == 2.25);
    }
    /* onto the other progress variable only the first node carries over */
    {
        ps_policy_layout lc = lay;
        lc.axis = PS_POLICY_AXIS_CADENCE;
        lc.node[0] = 0.0;
        lc.node[1] = 50.0;
        lc.node[2] = 100.0;
        ps_policy_resample(&pol, &lc, &cad);
        PS_CHECK(cad.on_rad[0][0] == 1.0 && cad.on_rad[1][0] == 1.0 && cad.on_rad[2][0] == 1.0);
    }
}

/* The built-in windows as a policy: len = (off - on) mod 2 pi, amp =
 * exc_level x level, ramp at least 0.05 rad; a mirrored unpack copies the
 * right leg to the left. Quantising rounds to the nearest 2^-15. */
static void policy_from_params_and_quantize(void)
{
    ps_params p;
    ps_policy_layout lay;
    ps_policy pol, m;
    double v[PS_OPT_MAX_DIM], u[PS_N_GEN];
    int g, ok = 1;
    ps_params_default(&p);
    p.exc_level = 0.5;
    p.exc_ramp_rad = 0.01;
    p.exc_window[2].on_rad = 5.0;
    p.exc_window[2].off_rad = 1.0;
    ps_opt_layout_phased(&lay);
    ps_policy_from_params(&lay, &p, &pol);
    PS_CHECK(pol.ramp_rad == 0.05);
    for (g = 0; g < PS_N_GEN; g++) {
        const ps_params_window *w = &p.exc_window[g % 6];
        double len = w->off_rad - w->on_rad;
        while (len < 0.0) {
            len += 2.0 * PI;
        }
        ok = ok && fabs(pol.len_rad[0][g] - len) <= 1e-15 && pol.amp[0][g] == 0.5 * w->level &&
             pol.on_rad[0][g] == w->on_rad;
    }
    PS_CHECK(ok);
    PS_CHECK_NEAR(pol.len_rad[0][2], 2.0 * PI - 4.0, 1e-15);
    /* mirrored unpack */
    lay.mirrored = 1;
    ps_policy_from_params(&lay, &p, &pol);
    for (g = 0; g < 6; g++) {
        pol.amp[0][g] = 0.1 * (g + 1);
        pol.on_rad[0][g] = 0.2 * g;
        pol.len_rad[0][g] = 1.0 + 0.1 * g;
    }
    ps_policy_pack(&pol, v);
    ps_policy_unpack(&lay, v, &m);
    for (g = 0; g < 6; g++) {
        ok = ok && m.amp[0][g + 6] == m.amp[0][g] && m.on_rad[0][g + 6] == m.on_rad[0][g] &&
             m.len_rad[0][g + 6] == m.len_rad[0][g] && m.amp[0][g] == 0.1 * (g + 1);
    }
    PS_CHECK(ok);
    for (g = 0; g < PS_N_GEN; g++) {
        u[g] = (1000.0 + 0.1 * g) / 32768.0; /* 0.0 .. 1.1 quanta past 1000 */
    }
    ps_policy_quantize(u);
    for (g = 0; g < PS_N_GEN; g++) {
        ok = ok && u[g] == (g < 5 ? 1000.0 : 1001.0) / 32768.0;
    }
    PS_CHECK(ok);
}

/* The physiological bounds README states, and the problem's defaults. */
static void eval_bounds_and_defaults(void)
{
    ps_params p;
    ps_opt_problem pb;
    double lo[PS_N_JOINT_PER_SIDE], hi[PS_N_JOINT_PER_SIDE];
    const double deg = PI / 180.0;
    ps_opt_joint_bounds(lo, hi);
    PS_CHECK_NEAR(lo[PS_JOINT_HIP], -15.0 * deg, 1e-15);
    PS_CHECK_NEAR(hi[PS_JOINT_HIP], 135.0 * deg, 1e-15);
    PS_CHECK_NEAR(lo[PS_JOINT_KNEE], 10.0 * deg, 1e-15);
    PS_CHECK_NEAR(hi[PS_JOINT_KNEE], 130.0 * deg, 1e-15);
    PS_CHECK_NEAR(lo[PS_JOINT_ANKLE], -50.0 * deg, 1e-15);
    PS_CHECK_NEAR(hi[PS_JOINT_ANKLE], 20.0 * deg, 1e-15);
    ps_params_default(&p);
    ps_opt_problem_init(&pb, &p, PS_MODEL_TRACK, 0.003, 0.2); /* 66.7 steps */
    PS_CHECK_EQ_INT((long long)pb.n_steps, 67);
    PS_CHECK(pb.penalty1_m == 1000.0 && pb.penalty_m == 2000.0 && pb.fail_penalty_m == 1e6);
    PS_CHECK_EQ_INT(pb.rk_method, PS_RK_RK4);
    PS_CHECK(memcmp(pb.joint_lo_rad, lo, sizeof lo) == 0 && memcmp(pb.joint_hi_rad, hi, sizeof hi) == 0);
}

/* The joint-bound penalty at known angles: with the bounds moved inside
 * the start's angles, a 2-step run's V1, V2, largest excess and score
 * against the excesses of its 3 recorded states worked out from the trace
 * (each state weighs one dt). */
static void eval_penalty_by_hand(void)
{
    ps_params p;
    ps_opt_problem pb;
    ps_policy_layout lay;
    ps_policy pol;
    ps_opt_result r;
    ps_opt_trace tr;
    double joint[3 * PS_N_JOINT], v1 = 0.0, v2 = 0.0, mx = 0.0;
    int k, i;
    ps_params_default(&p);
    ps_opt_problem_init(&pb, &p, PS_MODEL_ERGOMETER, 1e-3, 0.002);
    PS_CHECK_EQ_INT((long long)pb.n_steps, 2);
    ps_opt_layout_phased(&lay);
    ps_policy_from_params(&lay, &p, &pol);
    memset(&tr, 0, sizeof tr);
    tr.joint_rad = joint;
    PS_CHECK_EQ_INT(ps_opt_evaluate(&pb, &pol, &r, &tr), PS_OK);
    /* bounds: hip below its angles by 0.1 rad (an excess above), knee above
     * by 0.2 (an excess below), ankle around them (none) */
    pb.joint_hi_rad[PS_JOINT_HIP] = fmin(joint[PS_JOINT_HIP], joint[3 + PS_JOINT_HIP]) - 0.1;
    pb.joint_lo_rad[PS_JOINT_KNEE] = fmax(joint[PS_JOINT_KNEE], joint[3 + PS_JOINT_KNEE]) + 0.2;
    pb.joint_lo_rad[PS_JOINT_ANKLE] = -10.0;
    pb.joint_hi_rad[PS_JOINT_ANKLE] = 10.0;
    PS_CHECK_EQ_INT(ps_opt_evaluate(&pb, &pol, &r, &tr), PS_OK);
    for (k = 0; k < 3; k++) {
        for (i = 0; i < PS_N_JOINT; i++) {
            const int j = i % PS_N_JOINT_PER_SIDE;
            const double a = joint[k * PS_N_JOINT + i];
            const double e = a > pb.joint_hi_rad[j] ? a - pb.joint_hi_rad[j]
                                                     : (a < pb.joint_lo_rad[j] ? pb.joint_lo_rad[j] - a : 0.0);
            v1 += e * 1e-3;
            v2 += e * e * 1e-3;
            mx = fmax(mx, e);
        }
    }
    PS_CHECK_NEAR(r.violation1, v1, 1e-15);
    PS_CHECK_NEAR(r.violation, v2, 1e-15);
    PS_CHECK(mx >= 0.2 && r.max_excess_rad == mx);
    PS_CHECK_NEAR(r.score, r.distance_m - 1000.0 * v1 - 2000.0 * v2, 1e-12);
    PS_INFO("2 steps past moved bounds: V1 %.6g rad s, V2 %.6g rad^2 s, largest excess %.4f rad, "
            "score %.6f m",
            r.violation1, r.violation, r.max_excess_rad, r.score);
    /* penalties past PS_OPT_PENALTY_SOFT_M count through the rising tail:
     * a valid run however far past its bounds still outranks a failed one
     * (whose score is at most PS_OPT_FAIL_DISTANCE_M - fail_penalty_m) */
    pb.penalty1_m = 1e9;
    PS_CHECK_EQ_INT(ps_opt_evaluate(&pb, &pol, &r, NULL), PS_OK);
    PS_CHECK(r.fail_code == PS_OK && 1e9 * r.violation1 > PS_OPT_PENALTY_SOFT_M);
    PS_CHECK(r.score == r.distance_m - ps_opt_penalty_m(1e9 * r.violation1 + 2000.0 * r.violation));
    PS_CHECK(r.score > PS_OPT_FAIL_DISTANCE_M - pb.fail_penalty_m);
    PS_INFO("penalty weight 1e9 m/(rad s): penalty %.6g m counts %.6f m", 1e9 * r.violation1 +
            2000.0 * r.violation, r.distance_m - r.score);
}

/* The bounded penalty (optimize_eval.h): itself below the soft limit,
 * continuous with slope 1 there, rising after it, never above the cap; and
 * the score of a failed run: its distance within +-PS_OPT_FAIL_DISTANCE_M
 * (a blow-up's 1e32 m, -1e32 m, NaN), so that every valid run of up to
 * 14 000 s, even the worst (speed limit backwards, penalty at the cap),
 * scores above every failure. */
static void penalty_tail_and_failure_score(void)
{
    ps_params p;
    ps_opt_problem pb;
    const double S = PS_OPT_PENALTY_SOFT_M, C = PS_OPT_PENALTY_CAP_M;
    double prev = 0.0, worst_valid;
    int k, rising = 1;
    PS_CHECK(ps_opt_penalty_m(0.0) == 0.0 && ps_opt_penalty_m(1234.5) == 1234.5);
    PS_CHECK(ps_opt_penalty_m(nextafter(S, 0.0)) == nextafter(S, 0.0));
    PS_CHECK(ps_opt_penalty_m(S) == S);
    PS_CHECK_NEAR((ps_opt_penalty_m(S + 1.0) - S), 1.0, 1e-4); /* slope 1 at S */
    for (k = 0; k <= 40; k++) {
        const double v = ps_opt_penalty_m(S * pow(1.5, (double)k));
        rising = rising && (k == 0 || v > prev || v == C) && v <= C;
        prev = v;
    }
    PS_CHECK(rising);
    PS_CHECK(ps_opt_penalty_m(2.0 * S) < ps_opt_penalty_m(3.0 * S)); /* 81606 < 86466 m */
    PS_CHECK(ps_opt_penalty_m(HUGE_VAL) == C && ps_opt_penalty_m(NAN) == C);
    PS_INFO("penalty 1e5 m counts %.1f m, 2e5 m %.1f m, 1e6 m %.1f m", ps_opt_penalty_m(1e5),
            ps_opt_penalty_m(2e5), ps_opt_penalty_m(1e6));

    ps_params_default(&p);
    ps_opt_problem_init(&pb, &p, PS_MODEL_TRACK, 1e-3, 6.0);
    PS_CHECK(ps_opt_fail_score(&pb, 12.5, 0.0, 0.0) == 12.5 - 1e6);
    PS_CHECK(ps_opt_fail_score(&pb, 1e32, 0.0, 0.0) == PS_OPT_FAIL_DISTANCE_M - 1e6);
    PS_CHECK(ps_opt_fail_score(&pb, -1e32, 0.0, 0.0) == -PS_OPT_FAIL_DISTANCE_M - 1e6);
    PS_CHECK(ps_opt_fail_score(&pb, NAN, 0.0, 0.0) == -PS_OPT_FAIL_DISTANCE_M - 1e6);
    PS_CHECK(ps_opt_fail_score(&pb, 12.5, 0.001, 0.5) == 12.5 - 1e6 - 1.0 - 1000.0);
    PS_CHECK(ps_opt_fail_score(&pb, 12.5, NAN, 0.0) == -HUGE_VAL);
    worst_valid = -PS_OPT_MAX_SPEED_M_S * 14000.0 - C;
    PS_CHECK(worst_valid > PS_OPT_FAIL_DISTANCE_M - pb.fail_penalty_m);
    /* whatever the failure penalty, the distance is clamped */
    pb.fail_penalty_m = 0.01;
    PS_CHECK(ps_opt_fail_score(&pb, 1e32, 0.0, 0.0) == PS_OPT_FAIL_DISTANCE_M - 0.01);
}

/* A failing run is scored by the documented rule: the built-in windows on
 * the track model at dt 3 ms break the energy balance, found at the first
 * check (every 64 steps: t = 0.192 s, as README says) and scored
 * -fail_penalty_m, at dt 2.8 ms by a residual just past the 2-J floor; a
 * run whose simulation fails (dt 20 ms, stiff tyre damping) counts at most
 * PS_OPT_FAIL_DISTANCE_M of its distance, less fail_penalty_m and the
 * penalties. */
static void eval_failures_scored(void)
{
    ps_params p;
    ps_opt_problem pb;
    ps_policy_layout lay;
    ps_policy pol;
    ps_opt_result r;
    ps_params_default(&p);
    ps_opt_layout_phased(&lay);
    ps_policy_from_params(&lay, &p, &pol);
    ps_opt_problem_init(&pb, &p, PS_MODEL_TRACK, 0.003, 0.6);
    PS_CHECK_EQ_INT(ps_opt_evaluate(&pb, &pol, &r, NULL), PS_OK);
    PS_CHECK(r.fail_code == PS_ERR_RANGE && r.fail_step == 64u && r.score == -1e6);
    PS_INFO("track, built-in windows, dt 3 ms: energy balance broken, stopped at step %llu "
            "(t = %.3f s), residual %.3g J",
            (unsigned long long)r.fail_step, (double)r.fail_step * 0.003, r.energy_residual_J);
    /* at 2.8 ms the first check finds 2.36 J: past the 2-J floor */
    ps_opt_problem_init(&pb, &p, PS_MODEL_TRACK, 0.0028, 0.6);
    PS_CHECK_EQ_INT(ps_opt_evaluate(&pb, &pol, &r, NULL), PS_OK);
    PS_CHECK(r.fail_code == PS_ERR_RANGE && r.fail_step == 64u && r.score == -1e6);
    PS_CHECK(fabs(r.energy_residual_J) > 2.0 && fabs(r.energy_residual_J) < 3.0);
    /* a simulation failure: dt 20 ms with the tyres' low-speed damping at
     * 10 s/m, far past RK4's edge (at the default damping the 10 steps now
     * run through and break the energy balance instead) */
    p.tyre_vlow_damping_s_m = 10.0;
    ps_policy_from_params(&lay, &p, &pol);
    ps_opt_problem_init(&pb, &p, PS_MODEL_TRACK, 0.02, 0.2);
    PS_CHECK_EQ_INT(ps_opt_evaluate(&pb, &pol, &r, NULL), PS_OK);
    PS_CHECK(r.fail_code != PS_OK && r.score <= 1000.0 - 1e6 && r.fail_step < 10u);
    PS_CHECK_NEAR(r.score, fmin(r.distance_m, 1000.0) - 1e6 - 1000.0 * r.violation1 -
                               2000.0 * r.violation, 1e-6);
    PS_INFO("track, dt 20 ms: failed at step %llu (code %d), distance %.3g m, score %.6g m",
            (unsigned long long)r.fail_step, r.fail_code, r.distance_m, r.score);
    /* the score is ps_opt_fail_score's (its clamps: the test above) */
    PS_CHECK(r.score == ps_opt_fail_score(&pb, r.distance_m, r.violation1, r.violation));
}

/* L-BFGS on a linear objective f = -z over [0, 1] from 0, where every step
 * is known: the first step (and each one after a restart: the pairs of a
 * linear function are skipped) is 0.05 of the box along the steepest
 * descent, the line search tries 0.05 and 0.05 / 3 and keeps the lower;
 * two steps that gain less than ftol = 0.06 stop it (ftol) after 2
 * iterations at z = 0.1, after 1 + 1 + 2 + 1 + 2 = 7 evaluations. */
typedef struct {
    size_t n, calls;
    double pts[64];
    int outside;
} lin_ctx;

static void lin_batch(void *ctx, const double *Z, size_t count, double *F)
{
    lin_ctx *c = (lin_ctx *)ctx;
    size_t k, i;
    for (k = 0; k < count; k++) {
        double s = 0.0;
        for (i = 0; i < c->n; i++) {
            const double z = Z[k * c->n + i];
            c->outside = c->outside || z < 0.0 || z > 1.0;
            s += c->n == 1 ? -z : (z - 2.0) * (z - 2.0);
        }
        if (c->calls < 64) {
            c->pts[c->calls++] = Z[k * c->n];
        }
        F[k] = s;
    }
}

static void quad_batch(void *ctx, const double *Z, size_t count, double *F)
{
    size_t k;
    (void)ctx;
    for (k = 0; k < count; k++) {
        F[k] = (Z[k] - 0.5) * (Z[k] - 0.5);
    }
}

/* -z with a steep stretch: slope -1 up to 0.05, -10 up to 0.1, -1 after */
static void kink_batch(void *ctx, const double *Z, size_t count, double *F)
{
    size_t k;
    (void)ctx;
    for (k = 0; k < count; k++) {
        const double z = Z[k];
        F[k] = z <= 0.05 ? -z : (z <= 0.1 ? -0.05 - 10.0 * (z - 0.05) : -0.55 - (z - 0.1));
    }
}

static void lbfgs_known_steps(void)
{
    lin_ctx c;
    ps_lbfgs_opts o;
    ps_lbfgs_result r;
    double z[3] = {0.0, 0.0, 0.0};
    memset(&c, 0, sizeof c);
    c.n = 1;
    memset(&o, 0, sizeof o);
    o.max_iter = 50;
    o.memory = 4;
    o.fd_step = 1e-3;
    o.ftol = 0.06;
    o.ls_batch = 2;
    PS_CHECK(ps_lbfgs_minimize(1, z, &o, lin_batch, &c, NULL, NULL, NULL, &r) == 0);
    PS_CHECK_EQ_INT(r.iters, 2);
    PS_CHECK_EQ_INT(r.evals, 7);
    PS_CHECK_EQ_INT(r.stop, PS_LBFGS_STOP_FTOL);
    PS_CHECK_NEAR(z[0], 0.1, 1e-15);
    PS_CHECK(c.calls == 7 && c.pts[2] == 0.05 && fabs(c.pts[3] - 0.05 / 3.0) <= 1e-15);
    /* ftol counts consecutive small gains only: on kink_batch from 0 the
     * gains are 0.05 (small), 0.5 (the steep stretch: not), then the
     * secant steps of 0.05 / 9 (small, small): stop after 4 iterations */
    z[0] = 0.0;
    PS_CHECK(ps_lbfgs_minimize(1, z, &o, kink_batch, NULL, NULL, NULL, NULL, &r) == 0);
    PS_CHECK_EQ_INT(r.iters, 4);
    PS_CHECK_EQ_INT(r.stop, PS_LBFGS_STOP_FTOL);
    PS_CHECK_NEAR(z[0], 0.1 + 2.0 * 0.05 / 9.0, 1e-12);
    /* at a minimum no step of the 12 lengths helps: nostep after 1 + 1 + 12 */
    z[0] = 0.5;
    PS_CHECK(ps_lbfgs_minimize(1, z, &o, quad_batch, NULL, NULL, NULL, NULL, &r) == 0);
    PS_CHECK_EQ_INT(r.stop, PS_LBFGS_STOP_NOSTEP);
    PS_CHECK_EQ_INT(r.evals, 14);
    PS_CHECK(z[0] == 0.5 && r.iters == 0);
    /* the minimum beyond the upper bounds: every point evaluated stays in
     * the box (the differences step backwards at 1), and it ends there */
    memset(&c, 0, sizeof c);
    c.n = 3;
    z[0] = z[1] = z[2] = 0.5;
    o.ftol = 0.0;
    PS_CHECK(ps_lbfgs_minimize(3, z, &o, lin_batch, &c, NULL, NULL, NULL, &r) == 0);
    PS_CHECK(!c.outside);
    PS_CHECK(z[0] == 1.0 && z[1] == 1.0 && z[2] == 1.0);
    /* 1 + 3 evaluations at the start; a step of 0.05 (2 trials), 3 for the
     * gradient; the secant step to 2, clipped to 1 (2 trials), 3 for the
     * gradient (backwards at 1); then every variable is held at its bound
     * (its gradient points out of the box): nostep without a line search */
    PS_CHECK(r.iters == 2 && r.evals == 14 && r.stop == PS_LBFGS_STOP_NOSTEP);
    PS_INFO("(z - 2)^2 from 0.5 in 3 variables: %ld iterations, %ld evaluations, stop %s",
            r.iters, r.evals, ps_lbfgs_stop_name(r.stop));
}

/* A quasi-Newton method on a convex quadratic (6 variables, curvatures 1 to
 * 100, minimum inside the box): with the two-loop recursion's pairs and
 * its initial scaling s.y / y.y it converges superlinearly (22 iterations,
 * 207 evaluations measured here, the unit step mostly accepted in the
 * line search's first round); the bound allows some slack, not a method
 * that loses the pairs' curvature. */
static void quad6_batch(void *ctx, const double *Z, size_t count, double *F)
{
    size_t k, i;
    (void)ctx;
    for (k = 0; k < count; k++) {
        double s = 0.0;
        for (i = 0; i < 6; i++) {
            const double d = Z[k * 6 + i] - 0.3 - 0.05 * (double)i;
            s += pow(100.0, (double)i / 5.0) * d * d;
        }
        F[k] = s;
    }
}

static void lbfgs_quadratic_superlinear(void)
{
    double z[6];
    ps_lbfgs_opts o;
    ps_lbfgs_result r;
    int i;
    for (i = 0; i < 6; i++) {
        z[i] = 0.9;
    }
    memset(&o, 0, sizeof o);
    o.max_iter = 300;
    o.memory = 8;
    o.fd_step = 1e-6;
    o.ftol = 1e-22;
    o.ls_batch = 2;
    PS_CHECK(ps_lbfgs_minimize(6, z, &o, quad6_batch, NULL, NULL, NULL, NULL, &r) == 0);
    PS_INFO("quadratic, 6 variables, condition 100: f %.3g -> %.3g in %ld iterations, %ld "
            "evaluations, stop %s",
            r.f0, r.f, r.iters, r.evals, ps_lbfgs_stop_name(r.stop));
    PS_CHECK_LE(r.f, 1e-10);
    PS_CHECK_LE(r.iters, 30);
    PS_CHECK_LE(r.evals, 220);
}

int main(void)
{
    PS_RUN(policy_pack_unpack);
    PS_RUN(policy_resample_exact);
    PS_RUN(policy_mirror);
    PS_RUN(quantize);
    PS_RUN(evaluate_deterministic);
    PS_RUN(evaluate_resume_exact);
    PS_RUN(stage_thread_independent);
    PS_RUN(stage_windows);
    PS_RUN(result_at_snapshot);
    PS_RUN(lsq2_by_hand);
    PS_RUN(stage_windows_lookahead);
    PS_RUN(stage_lbfgs_thread_independent);
    PS_RUN(plan_steps_divide_horizon);
    PS_RUN(policy_table_round_trip);
    PS_RUN(lbfgs_rosenbrock);
    PS_RUN(replay_bit_exact);
    PS_RUN(policy_bounds_documented);
    PS_RUN(policy_window_by_hand);
    PS_RUN(policy_nodes_linear);
    PS_RUN(policy_from_params_and_quantize);
    PS_RUN(eval_bounds_and_defaults);
    PS_RUN(eval_penalty_by_hand);
    PS_RUN(eval_failures_scored);
    PS_RUN(penalty_tail_and_failure_score);
    PS_RUN(lbfgs_known_steps);
    PS_RUN(lbfgs_quadratic_superlinear);
    return ps_test_summary("optimize");
}
