/*
 * optimize_report.c - rendering the optimal table and printing the summary
 * of `pedalsim optimize` (contract in optimize_report.h).
 */
#include "optimize_report.h"

#include <inttypes.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "pedalsim/error.h"
#include "pedalsim/rk.h"

/* the joint count as a size (the macro multiplies ints) */
#define N_JOINT ((size_t)PS_N_JOINT)

#define DEG (180.0 / 3.14159265358979323846)

void ps_opt_report_free(ps_opt_report *rep)
{
    ps_table_file_free(&rep->table);
}

static int render(ps_opt_report *rep, const ps_opt_problem *pb0, const ps_policy *best,
                  char *msg, size_t msg_size)
{
    ps_opt_problem pb = *pb0;
    ps_opt_trace tr;
    ps_table_file *tf = &rep->table;
    const uint32_t n = pb.n_steps;
    double *joint = (double *)malloc(((size_t)n + 1u) * N_JOINT * sizeof(double));
    double *ctq = (double *)malloc(((size_t)n + 1u) * sizeof(double));
    double *pw = (double *)malloc(((size_t)n + 1u) * sizeof(double));
    double *act = (double *)malloc(((size_t)n + 1u) * PS_N_GEN * sizeof(double));
    double *tq = (double *)malloc(((size_t)n + 1u) * N_JOINT * sizeof(double));
    double *dist = (double *)malloc(((size_t)n + 1u) * sizeof(double));
    uint32_t k;
    int j, rc = 0;
    if (joint == NULL || ctq == NULL || pw == NULL || act == NULL || tq == NULL ||
        dist == NULL || ps_table_file_alloc(tf, n) != 0) {
        snprintf(msg, msg_size, "out of memory");
        rc = -1;
        goto done;
    }
    pb.quantize_u = 1;
    memset(&tr, 0, sizeof tr);
    tr.u_q = tf->u_q;
    tr.act = act;
    tr.torque_Nm = tq;
    tr.joint_rad = joint;
    tr.crank_rad = tf->crank_rad;
    tr.cadence_rpm = tf->cadence_rpm;
    tr.crank_torque_Nm = ctq;
    tr.power_W = pw;
    tr.distance_m = dist;
    if (ps_opt_evaluate(&pb, best, &rep->final_r, &tr) != PS_OK || rep->final_r.fail_code != PS_OK) {
        snprintf(msg, msg_size, "the final trajectory failed (%s at step %" PRIu64 ")",
                 ps_opt_fail_name(rep->final_r.fail_code), rep->final_r.fail_step);
        rc = -1;
        goto done;
    }
    tf->model = pb.model;
    tf->dt_s = pb.dt_s;
    tf->rk_method = pb.rk_method;
    tf->foot_r_rad = best->foot_r_rad;
    tf->foot_l_rad = best->foot_l_rad;
    {
        ps_params p = pb.base;
        p.init_foot_angle_r_rad = best->foot_r_rad;
        p.init_foot_angle_l_rad = best->foot_l_rad;
        tf->param_hash = ps_table_params_hash(&p, tf->model);
    }
    tf->distance_m = rep->final_r.distance_m;
    tf->end_crank_rad = tf->crank_rad[n];
    tf->end_cadence_rpm = tf->cadence_rpm[n];
    memcpy(tf->act, act, (size_t)n * PS_N_GEN * sizeof(double));
    memcpy(tf->torque_Nm, tq, (size_t)n * N_JOINT * sizeof(double));
    for (k = 0; k < n; k++) {
        int g;
        tf->t_s[k] = (double)k * pb.dt_s;
        for (g = 0; g < PS_N_GEN; g++) {
            tf->u[(size_t)k * PS_N_GEN + (size_t)g] =
                (double)tf->u_q[(size_t)k * PS_N_GEN + (size_t)g] / PS_TABLE_U_SCALE;
        }
    }
    /* the maxima over the rows, the initial state's included */
    rep->peak_power_W = pw[0];
    rep->peak_torque_Nm = ctq[0];
    for (j = 0; j < PS_N_JOINT; j++) {
        rep->joint_min_rad[j] = HUGE_VAL;
        rep->joint_max_rad[j] = -HUGE_VAL;
    }
    for (k = 0; k <= n; k++) {
        rep->peak_power_W = fmax(rep->peak_power_W, pw[k]);
        rep->peak_torque_Nm = fmax(rep->peak_torque_Nm, ctq[k]);
        for (j = 0; j < PS_N_JOINT; j++) {
            const double a = joint[(size_t)k * N_JOINT + (size_t)j];
            rep->joint_min_rad[j] = fmin(rep->joint_min_rad[j], a);
            rep->joint_max_rad[j] = fmax(rep->joint_max_rad[j], a);
        }
    }
    rep->end_cadence_rpm = tf->cadence_rpm[n];
    rep->end_speed_m_s = tf->cadence_rpm[n] * (2.0 * 3.14159265358979323846 / 60.0) *
                         pb.base.gear_ratio * pb.base.wheel_radius_m;
done:
    free(joint);
    free(ctq);
    free(pw);
    free(act);
    free(tq);
    free(dist);
    return rc;
}

/* pol under the table's conditions (ps_opt_table_score), the full result */
static void table_result(const ps_opt_problem *pb0, const ps_policy *pol, ps_opt_result *r)
{
    ps_opt_problem pb = *pb0;
    pb.quantize_u = 1;
    (void)ps_opt_evaluate(&pb, pol, r, NULL);
}

double ps_opt_table_score(const ps_opt_problem *pb, const ps_policy *pol)
{
    ps_opt_result r;
    table_result(pb, pol, &r);
    return r.score;
}

int ps_opt_report_make(ps_opt_report *rep, const ps_opt_problem *pb, const ps_policy *best,
                       const ps_opt_plan *plan, const ps_opt_stage_result *res, int n_run,
                       int have_check, int interrupted, uint64_t seed, int threads,
                       double elapsed_s, double cpu_s, const ps_opt_start_info *start,
                       char *msg, size_t msg_size)
{
    int i;
    size_t len = 0;
    memset(rep, 0, sizeof *rep);
    if (render(rep, pb, best, msg, msg_size) != 0) {
        ps_opt_report_free(rep);
        return -1;
    }
    ps_opt_policy_to_table(best, &rep->table.policy);
    rep->model = pb->model;
    rep->n_stages = n_run;
    rep->elapsed_s = elapsed_s;
    rep->cpu_s = cpu_s;
    rep->load_avg = -1.0;
    {
        FILE *la = fopen("/proc/loadavg", "r");
        if (la != NULL) {
            char buf[64];
            if (fgets(buf, sizeof buf, la) != NULL) {
                char *end;
                const double v = strtod(buf, &end);
                if (end != buf) {
                    rep->load_avg = v;
                }
            }
            fclose(la);
        }
    }
    rep->threads = threads;
    rep->interrupted = interrupted;
    for (i = 0; i < n_run; i++) {
        const ps_opt_stage *st = i < plan->n ? &plan->st[i] : &plan->check;
        rep->stages[i] = res[i];
        rep->stage_names[i] = st->name;
        rep->stage_dims[i] = (int)ps_policy_dim(&st->lay);
        rep->stage_dt[i] = st->dt_s;
    }
    /* the best of the phased parametrisation (the last stage searching the
     * phased layout) at the table's conditions; the answer itself when no
     * later stage ran (an interrupt: the answer is then the phased
     * policy kept, which may be another chain's or the start) */
    rep->from_start = start != NULL;
    if (start != NULL) {
        table_result(pb, start->policy, &rep->phased_r);
    } else {
        int last = -1, last_search = -1;
        for (i = 0; i < n_run && i < plan->n; i++) {
            last_search = i;
            if (plan->st[i].lay.n_nodes == 1 && plan->st[i].lay.mirrored) {
                last = i;
            }
        }
        if (last >= 0 && last < last_search) {
            table_result(pb, &res[last].best, &rep->phased_r);
        } else {
            rep->phased_r = rep->final_r;
        }
    }
    rep->have_check = have_check;
    if (have_check) {
        rep->check_m = ps_opt_table_score(pb, &res[n_run - 1].best);
        rep->check_interrupted = res[n_run - 1].stop == -1;
        rep->check_gens = res[n_run - 1].iters;
        rep->check_max_gens = ps_opt_stage_max_gens(&plan->check);
        rep->check_full_gens = ps_opt_stage_max_gens(&plan->check_full);
        rep->check_reduced = plan->check_reduced;
    }
    /* the solver line: settings only (deterministic for a seed) */
    rep->table.have_seed = 1;
    rep->table.seed = seed;
    len += (size_t)snprintf(rep->table.solver + len, sizeof rep->table.solver - len,
                            "pedalsim optimize%s: maximise distance in %.17g s;",
                            interrupted ? " (interrupted)" : "",
                            (double)pb->n_steps * pb->dt_s);
    if (start != NULL) {
        len += (size_t)snprintf(rep->table.solver + len, sizeof rep->table.solver - len,
                                " started from the policy of a table (model %s, param_hash "
                                "0x%016" PRIx64 ", distance %.17g m);",
                                ps_table_model_name(pb->model), start->param_hash,
                                start->distance_m);
    }
    for (i = 0; i < plan->n && len < sizeof rep->table.solver; i++) {
        const ps_opt_stage *st = &plan->st[i];
        char how[64];
        if (st->window_nodes > 0) {
            if (st->lookahead_s > 0.0) {
                snprintf(how, sizeof how, "windows of %d nodes %dx look-ahead %.3g s",
                         st->window_nodes, st->sweeps > 1 ? st->sweeps : 1, st->lookahead_s);
            } else {
                snprintf(how, sizeof how, "windows of %d nodes %dx", st->window_nodes,
                         st->sweeps > 1 ? st->sweeps : 1);
            }
        } else {
            snprintf(how, sizeof how, "%dx", st->restarts > 1 ? st->restarts : 1);
        }
        len += (size_t)snprintf(rep->table.solver + len, sizeof rep->table.solver - len,
                                " %s: %s %d vars dt %.3g s sigma0 %.3g %s max %ld gens%s;",
                                st->name, st->diagonal ? "sep-cmaes" : "cmaes",
                                (int)ps_policy_dim(&st->lay), st->dt_s, st->sigma0, how,
                                st->max_iter, i < n_run ? "" : " (not run)");
    }
    if (plan->chains > 1 && len < sizeof rep->table.solver) {
        len += (size_t)snprintf(rep->table.solver + len, sizeof rep->table.solver - len,
                                " the first %d stages as %d chains (seeds + 1000 c), best kept;",
                                plan->chain_len, plan->chains);
    }
    if (len < sizeof rep->table.solver) {
        snprintf(rep->table.solver + len, sizeof rep->table.solver - len,
                 " joint-bound penalty %.17g m/(rad s) + %.17g m/(rad^2 s)", pb->penalty1_m,
                 pb->penalty_m);
    }
    return 0;
}

/* The reference distance (phased_r: the phased best, or the --start
 * policy) and the refinement's gain over it, distance against distance. */
static void print_gain(FILE *f, const ps_opt_report *rep, const char *name, const char *key,
                       const char *what, const char *cond, const char *over)
{
    const double ref = rep->phased_r.distance_m;
    if (rep->phased_r.fail_code != PS_OK) {
        fprintf(f, "%s = -  (%s fails at dt %g s%s%s)\n", key, what, rep->table.dt_s,
                cond != NULL ? " " : "", cond != NULL ? cond : "");
        fprintf(f, "refinement_gain_pct = -  (no %s distance to compare with)\n", name);
        return;
    }
    fprintf(f, "%s = %.6f  (%s at dt %g s%s%s; score %.6f)\n", key, ref, what, rep->table.dt_s,
            cond != NULL ? " " : "", cond != NULL ? cond : "", rep->phased_r.score);
    if (ref > 0.0) {
        fprintf(f, "refinement_gain_pct = %.3f  (in distance%s; %+.6f m)\n",
                100.0 * (rep->final_r.distance_m - ref) / ref, over,
                rep->final_r.distance_m - ref);
    } else {
        fprintf(f, "refinement_gain_pct = -  (the %s distance is not positive; %+.6f m)\n", name,
                rep->final_r.distance_m - ref);
    }
}

void ps_opt_report_print(FILE *f, const ps_opt_report *rep, const char *out_path)
{
    static const char *const jn[3] = {"hip_flexion", "knee_flexion", "ankle_dorsiflexion"};
    int i, j;
    fprintf(f, "model = %s%s\n", ps_table_model_name(rep->model),
            rep->interrupted ? "  (interrupted: best so far)" : "");
    fprintf(f, "table = %s\n", out_path);
    fprintf(f, "distance_m = %.6f  (%s, at t = %.6g s, dt %g s)\n", rep->final_r.distance_m,
            rep->model == PS_MODEL_TRACK ? "bike distance" : "crank-equivalent distance",
            (double)rep->table.n_steps * rep->table.dt_s, rep->table.dt_s);
    fprintf(f, "peak_power_W = %.1f\n", rep->peak_power_W);
    fprintf(f, "peak_crank_torque_Nm = %.1f\n", rep->peak_torque_Nm);
    fprintf(f, "cadence_end_rpm = %.2f\n", rep->end_cadence_rpm);
    fprintf(f, "speed_end_m_s = %.3f%s\n", rep->end_speed_m_s,
            rep->model == PS_MODEL_TRACK ? "  (rolling speed of the gear)" : "  (virtual)");
    for (j = 0; j < PS_N_JOINT; j++) {
        fprintf(f, "rom_%s_%s_deg = %.1f .. %.1f  (range %.1f)\n", j < 3 ? "right" : "left",
                jn[j % 3], rep->joint_min_rad[j] * DEG, rep->joint_max_rad[j] * DEG,
                (rep->joint_max_rad[j] - rep->joint_min_rad[j]) * DEG);
    }
    fprintf(f, "joint_bound_max_excess_deg = %.3f\n", rep->final_r.max_excess_rad * DEG);
    fprintf(f, "energy_residual_J = %.3e  (E - E0 - W_in + W_loss at the end, signed)\n",
            rep->final_r.energy_residual_J);
    fprintf(f, "initial_foot_angles_deg = %.2f (right), %.2f (left)\n",
            rep->table.foot_r_rad * DEG, rep->table.foot_l_rad * DEG);
    for (i = 0; i < rep->n_stages; i++) {
        const ps_opt_stage_result *r = &rep->stages[i];
        fprintf(f,
                "stage_%d = %-11s %3d vars, dt %.4g s: %4ld gens, %6ld evaluations (%ld failed), "
                "%6.1f s, stop %-9s best %.4f m (score at the stage's dt)\n",
                i + 1, rep->stage_names[i], rep->stage_dims[i], rep->stage_dt[i], r->iters,
                r->evals, r->failed, r->elapsed_s, r->stop_name != NULL ? r->stop_name : "-",
                r->best_r.score);
        if (r->sur_windows > 0 && r->sur_n > 0) {
            fprintf(f,
                    "stage_%d_lookahead = %d windows: surrogate rms error %.4f m on %ld "
                    "candidates run in full, their rms spread %.4f m; worst window %.2f of "
                    "its spread (sweep %d, window %d)\n",
                    i + 1, r->sur_windows, sqrt(r->sur_e2 / (double)r->sur_n), r->sur_n,
                    sqrt(r->sur_s2 / (double)r->sur_n), r->sur_worst, r->sur_worst_sweep,
                    r->sur_worst_window);
        }
    }
    if (rep->from_start) {
        /* the gain over where this search started */
        print_gain(f, rep, "start", "start_solution_m", "the --start policy",
                   "under these parameters", ", over the start");
    } else {
        /* distance against distance (each trajectory's own joint-bound
         * penalty is in its score, printed too) */
        print_gain(f, rep, "phased", "phased_solution_m", "the phased parametrisation's best",
                   NULL, "");
    }
    if (rep->have_check) {
        const double g = 100.0 * (rep->check_m - rep->final_r.score) / rep->final_r.score;
        fprintf(f, "finer_parametrisation_m = %.6f\n", rep->check_m);
        if (!(rep->final_r.score > 0.0)) {
            /* a relative gain over a score that is not positive (an answer
             * whose joint-bound penalty exceeds its distance) reads with
             * the wrong sign: the check decides nothing */
            fprintf(f,
                    "finer_parametrisation_gain_pct = n/a  (the answer's score %.6f m, its "
                    "distance less the joint-bound penalty, is not positive; the check's "
                    "score %.6f m, %+.6f m; criterion < 0.5: not decided)\n",
                    rep->final_r.score, rep->check_m, rep->check_m - rep->final_r.score);
        } else if (rep->check_interrupted && g < 0.5) {
            fprintf(f,
                    "finer_parametrisation_gain_pct = %.3f  (over the answer's score %.6f m, its "
                    "distance less the joint-bound penalty; criterion < 0.5: not decided, the "
                    "check was interrupted after %ld of %ld generations)\n",
                    g, rep->final_r.score, rep->check_gens, rep->check_max_gens);
        } else if (rep->check_reduced && g < 0.5) {
            /* 2 generations a window find little: a reduced check's small
             * gain is no proof of near-optimality (a large one is a
             * counterexample however it was found: NOT met, below) */
            fprintf(f,
                    "finer_parametrisation_gain_pct = %.3f  (over the answer's score %.6f m, its "
                    "distance less the joint-bound penalty; criterion < 0.5: not decided, "
                    "--budget cut the check to %ld generations, the full check runs %ld)\n",
                    g, rep->final_r.score, rep->check_max_gens, rep->check_full_gens);
        } else if (rep->check_interrupted) {
            /* a gain found is a counterexample however far the check got */
            fprintf(f,
                    "finer_parametrisation_gain_pct = %.3f  (over the answer's score %.6f m, its "
                    "distance less the joint-bound penalty; criterion < 0.5: NOT met, found "
                    "before the check was interrupted after %ld of %ld generations)\n",
                    g, rep->final_r.score, rep->check_gens, rep->check_max_gens);
        } else {
            fprintf(f,
                    "finer_parametrisation_gain_pct = %.3f  (over the answer's score %.6f m, its "
                    "distance less the joint-bound penalty; criterion < 0.5: %s)\n",
                    g, rep->final_r.score, g < 0.5 ? "met" : "NOT met");
        }
    }
    fprintf(f, "time_to_solution_s = %.1f  (%d thread%s; CPU %.1f s; load average %.2f)\n",
            rep->elapsed_s, rep->threads, rep->threads == 1 ? "" : "s", rep->cpu_s,
            rep->load_avg);
}
