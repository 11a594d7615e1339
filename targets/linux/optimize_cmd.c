/*
 * optimize_cmd.c - `pedalsim optimize`: predictive optimal control of the
 * seated start-up (maximum distance in a given time), written as an optimal
 * table file.
 *
 *   pedalsim optimize --model ergometer|track [--duration S] [--dt S]
 *                     [--seed N] [--threads N] [--out FILE.csv] [--quiet]
 *                     [--config FILE] [--budget F] [--check] [--start TABLE]
 *
 * Method (optimize_plan.h): CMA-ES over a crank-angle-phased excitation
 * policy, refined in richer parametrisations, polished at the table's dt;
 * with --start, only the refinement, from the policy a table was made
 * from (optimize_start.h).
 * Progress on stderr (stage, generation, best distance, elapsed, ETA: of
 * the planned stages, counting a --start run's further sweeps as they
 * begin; a best that is a failed run is shown as one) unless --quiet; a starting
 * policy that fails at --dt is announced (a warning) before the search.
 * SIGINT/SIGTERM stop the search (acknowledged on stderr at once, whatever
 * --quiet): no further candidate run starts, the generation under way is
 * dropped once its runs in progress end, and the best policy so far is
 * rendered and written (the table's solver line and the summary say
 * "interrupted"; the summary lists exactly the stages that ran). The same
 * signal again ends the process at once, writing nothing (cli.h). An
 * interrupt during the check (--check) leaves the answer complete: its
 * table is not marked interrupted, and the summary says the check was
 * (a gain below 0.5 % so far decides nothing; one of 0.5 % or more is NOT
 * met). "Best so far" is: during the opening chains (run_chains), the
 * best complete chain's policy, or the interrupted chain's or the starting
 * policy when it scores higher at the table's conditions
 * (ps_opt_table_score); after them, the best policy of the interrupted
 * stage (at that stage's step and penalty; each stage starts from the one
 * before's best, so it is never worse there). The result does not depend
 * on --threads.
 *
 * The output (--out) is checked before the search starts (ps_out_check:
 * an empty path, a folder, a missing or unwritable folder, a file the
 * final rename could not replace are refused; so is the --config file,
 * also through a link) and written as out_file.h says.
 *
 * Exit status: 0 done (or interrupted, table written); 1 runtime failure
 * (write error, the final trajectory fails); 2 bad options, config,
 * output path or --start table.
 */
#include <inttypes.h>
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "config.h"
#include "num_parse.h"
#include "optimize_plan.h"
#include "optimize_report.h"
#include "optimize_start.h"
#include "out_file.h"
#include "param_text.h"
#include "pedalsim/error.h"
#include "sim_why.h"
#include "table_io.h"

int ps_cmd_optimize(int argc, char **argv);

static void usage(FILE *f)
{
    fprintf(f,
            "usage: pedalsim optimize --model ergometer|track [--duration S] [--dt S] [--seed N]\n"
            "                         [--threads N] [--out FILE.csv] [--quiet] [--config FILE]\n"
            "                         [--budget F] [--check] [--start TABLE]\n"
            "  Finds the excitations that carry the rider furthest in --duration from rest\n"
            "  (track: bike distance; ergometer: crank-equivalent distance) and writes them\n"
            "  as an optimal table (README \"Tables\").\n"
            "  --duration S   time horizon, s, 0.1..60 (default 6), a whole number of --dt\n"
            "                 steps\n"
            "  --dt S         simulation step of the table, s, 0.0001..0.02 (default 0.001)\n"
            "  --seed N       seed of the search, 0..%ld\n"
            "                 (default 1); same seed, same result\n"
            "  --threads N    evaluation threads, 1..64 (default 2); the result does not\n"
            "                 depend on it\n"
            "  --out FILE     table file (default optimal-<model>.csv); checked for\n"
            "                 writability before the search starts; - or /dev/stdout:\n"
            "                 standard output (the report then goes to stderr)\n"
            "  --quiet        no progress on stderr\n"
            "  --config FILE  parameter file (see `pedalsim params`)\n"
            "  --budget F     scales every stage's generation limit, 0.001..100 (default\n"
            "                 1; at least 1 generation a stage)\n"
            "  --check        afterwards, search a finer parametrisation and report its\n"
            "                 gain (the near-optimality check; slow)\n"
            "  --start TABLE  resume from the policy TABLE was made from (a table of this\n"
            "                 model and horizon written by optimize, e.g. for other\n"
            "                 parameters): the refinement stages only\n"
            "  Ctrl-C stops the search after the runs under way and writes the best\n"
            "  table found so far (during --check: the answer's table, complete; the\n"
            "  check then decides nothing); a second Ctrl-C quits at once, writing\n"
            "  nothing.\n"
            "  Exit status: 0 table written (also after Ctrl-C, and whatever the check\n"
            "  finds); 1 no table (the final trajectory failed, no thread could start,\n"
            "  a write error); 2 bad options, config, --start table or --out path:\n"
            "  nothing written.\n",
            LONG_MAX);
}

typedef struct {
    int model;
    double duration_s, dt_s, budget;
    uint64_t seed;
    int threads, quiet, check;
    const char *out, *config, *start;
} opt_opts;

static int parse_opts(int argc, char **argv, opt_opts *o)
{
    int a;
    memset(o, 0, sizeof *o);
    o->model = -1;
    o->duration_s = 6.0;
    o->dt_s = 1e-3;
    o->budget = 1.0;
    o->seed = 1;
    o->threads = 2;
    for (a = 1; a < argc; a++) {
        const char *opt = argv[a];
        const char *val = a + 1 < argc ? argv[a + 1] : NULL;
        if (strcmp(opt, "--help") == 0 || strcmp(opt, "-h") == 0) {
            usage(stdout);
            return 1;
        }
        if (strcmp(opt, "--quiet") == 0) {
            o->quiet = 1;
            continue;
        }
        if (strcmp(opt, "--check") == 0) {
            o->check = 1;
            continue;
        }
        if (strcmp(opt, "--model") != 0 && strcmp(opt, "--duration") != 0 &&
            strcmp(opt, "--dt") != 0 && strcmp(opt, "--seed") != 0 &&
            strcmp(opt, "--threads") != 0 && strcmp(opt, "--out") != 0 &&
            strcmp(opt, "--config") != 0 && strcmp(opt, "--budget") != 0 &&
            strcmp(opt, "--start") != 0) {
            fprintf(stderr, "pedalsim optimize: unknown option '%s'\n", opt);
            return -1;
        }
        if (ps_cli_value("pedalsim optimize", opt, val) != 0 || val == NULL ||
            ps_cli_once("pedalsim optimize", opt, argv, a) != 0) {
            return -1;
        }
        a++;
        if (strcmp(opt, "--model") == 0) {
            o->model = ps_model_kind_from_name(val);
            if (o->model != PS_MODEL_ERGOMETER && o->model != PS_MODEL_TRACK) {
                fprintf(stderr, "pedalsim optimize: --model: '%s' (ergometer or track)\n", val);
                return -1;
            }
        } else if (strcmp(opt, "--duration") == 0) {
            if (ps_cli_number("pedalsim optimize", opt, val, 0.1, 60.0, &o->duration_s) != 0) {
                return -1;
            }
        } else if (strcmp(opt, "--dt") == 0) {
            if (ps_cli_number("pedalsim optimize", opt, val, 1e-4, 0.02, &o->dt_s) != 0) {
                return -1;
            }
        } else if (strcmp(opt, "--budget") == 0) {
            if (ps_cli_number("pedalsim optimize", opt, val, 1e-3, 100.0, &o->budget) != 0) {
                return -1;
            }
        } else if (strcmp(opt, "--seed") == 0) {
            long sv = 0;
            if (ps_num_long(val, 0, LONG_MAX, &sv) != PS_NUM_OK) {
                fprintf(stderr,
                        "pedalsim optimize: --seed: '%s': expected a whole decimal number in "
                        "0..%ld\n",
                        val, LONG_MAX);
                return -1;
            }
            o->seed = (uint64_t)sv;
        } else if (strcmp(opt, "--threads") == 0) {
            long tv = 0;
            const int nrc = ps_num_long(val, 1, PS_POOL_MAX_THREADS, &tv);
            if (nrc != PS_NUM_OK) {
                /* decimal digits only, as --seed: 1.9999999999999999999
                 * read as a double was 2 */
                fprintf(stderr, "pedalsim optimize: --threads: '%s' %s 1..%d\n", val,
                        nrc == PS_NUM_RANGE ? "is out of range" : "is not a whole number in",
                        PS_POOL_MAX_THREADS);
                return -1;
            }
            o->threads = (int)tv;
        } else if (strcmp(opt, "--out") == 0) {
            o->out = val;
        } else if (strcmp(opt, "--start") == 0) {
            o->start = val;
        } else {
            o->config = val;
        }
    }
    if (o->model < 0) {
        fprintf(stderr, "pedalsim optimize: --model is required (ergometer or track)\n");
        return -1;
    }
    {
        /* the table has n whole steps: a horizon between two steps would be
         * rounded silently (0.1005 s at 1 ms gave 101 steps) */
        const double steps = o->duration_s / o->dt_s;
        if (!ps_cli_is_whole(steps)) {
            fprintf(stderr, "pedalsim optimize: --duration %.12g s is not a whole number of "
                            "--dt %.12g s steps (%.12g)\n",
                    o->duration_s, o->dt_s, steps);
            return -1;
        }
    }
    return 0;
}

/* Progress on stderr, at most once a second and at each stage's end. */
typedef struct {
    int quiet;
    int stage, n_stages;
    double t_start, last_print;
    double cost_done;      /* completed stages' planned cost (simulated steps)         */
    double cost_total;     /* all stages' planned cost                                 */
    double cost_stage;     /* this stage's planned cost                                */
    long stage_max_iter;
    /* a stage whose further sweeps depend on the previous one's gain
     * (sweep_gain_min): planned one sweep at a time, as they start */
    double sweep_cost;     /* one sweep's cost, or 0                                   */
    long sweep_gens, sweeps;
} progress_state;

/* The planned cost of stage st: of its first sweep only when the others
 * depend on the gain (a --start run usually stops after one or two). */
static double planned_cost(const ps_opt_stage *st, double duration_s, double *sweep_cost)
{
    const double cost = ps_opt_stage_cost(st, duration_s);
    if (st->window_nodes > 0 && st->sweeps > 1 && st->sweep_gain_min > 0.0) {
        *sweep_cost = cost / (double)st->sweeps;
        return *sweep_cost;
    }
    *sweep_cost = 0.0;
    return cost;
}

static void progress(void *ctx, const ps_opt_stage *st, long iter, const ps_opt_result *best,
                     double elapsed_s)
{
    progress_state *ps = (progress_state *)ctx;
    const double now = ps_opt_now_s(), total = now - ps->t_start;
    double frac, eta;
    (void)elapsed_s;
    if (ps->quiet || (now - ps->last_print < 1.0 && iter < ps->stage_max_iter)) {
        return;
    }
    ps->last_print = now;
    if (ps->sweep_cost > 0.0) {
        long started = iter > 0 ? (iter - 1) / ps->sweep_gens + 1 : 1;
        if (started > ps->sweeps) {
            started = ps->sweeps;
        }
        if ((double)started * ps->sweep_cost > ps->cost_stage) { /* a further sweep began */
            ps->cost_total += (double)started * ps->sweep_cost - ps->cost_stage;
            ps->cost_stage = (double)started * ps->sweep_cost;
        }
        frac = (ps->cost_done + ps->sweep_cost * (double)iter / (double)ps->sweep_gens) /
               ps->cost_total;
    } else {
        frac = (ps->cost_done + ps->cost_stage * (double)iter / (double)ps->stage_max_iter) /
               ps->cost_total;
    }
    eta = frac > 0.0 ? total * (1.0 - frac) / frac : 0.0;
    if (best->fail_code != PS_OK) {
        /* a failed run's distance is that of a broken state: not a result */
        fprintf(stderr,
                "optimize: stage %d/%d %-11s gen %4ld/%ld  best: a failed run (score %.4f)  "
                "elapsed %6.1f s  ETA ~%.0f s\n",
                ps->stage, ps->n_stages, st->name, iter, ps->stage_max_iter, best->score, total,
                eta);
        return;
    }
    fprintf(stderr,
            "optimize: stage %d/%d %-11s gen %4ld/%ld  best %9.4f m (bound excess %.2f deg)  "
            "elapsed %6.1f s  ETA ~%.0f s\n",
            ps->stage, ps->n_stages, st->name, iter, ps->stage_max_iter, best->distance_m,
            best->max_excess_rad * 57.29577951308232, total, eta);
}

/* Runs one stage with progress and its closing line; 0 or -1. */
static int run_stage(const ps_opt_problem *pb, const ps_opt_stage *st, const ps_policy *start,
                     ps_pool *pool, progress_state *prog, int number, int chain, int chains,
                     int quiet, ps_opt_stage_result *r)
{
    prog->stage = number;
    prog->cost_stage = planned_cost(st, (double)pb->n_steps * pb->dt_s, &prog->sweep_cost);
    prog->stage_max_iter = ps_opt_stage_max_gens(st);
    prog->sweeps = st->sweeps > 1 ? st->sweeps : 1;
    prog->sweep_gens = prog->stage_max_iter / prog->sweeps;
    prog->last_print = 0.0;
    if (ps_opt_run_stage(pb, st, start, pool, &ps_cli_interrupted, progress, prog, r) != 0) {
        fprintf(stderr, "pedalsim optimize: stage %s could not start (out of memory)\n",
                st->name);
        return -1;
    }
    prog->cost_done += prog->cost_stage;
    if (!quiet) {
        char tag[32] = "";
        if (chains > 1) {
            snprintf(tag, sizeof tag, " (chain %d/%d)", chain + 1, chains);
        }
        fprintf(stderr,
                "optimize: stage %d/%d %-11s%s done: %ld gens, %ld evaluations (%ld failed), "
                "%.1f s, stop %s: %.4f -> %.4f (score at dt %g s)\n",
                number, prog->n_stages, st->name, tag, r->iters, r->evals, r->failed,
                r->elapsed_s, r->stop_name, r->start_score, r->best_r.score, st->dt_s);
    }
    return 0;
}

/* Adds the counters of one chain's run of a stage to the stage's totals. */
static void add_counts(ps_opt_stage_result *sum, const ps_opt_stage_result *r)
{
    sum->iters += r->iters;
    sum->evals += r->evals;
    sum->elapsed_s += r->elapsed_s;
    sum->failed += r->failed;
}

/* Takes the kept chain's stage result into *dst, keeping dst's counters
 * (the totals over every chain). */
static void take_result(ps_opt_stage_result *dst, const ps_opt_stage_result *kept)
{
    const long it = dst->iters, ev = dst->evals, fl = dst->failed;
    const double el = dst->elapsed_s;
    *dst = *kept;
    dst->iters = it;
    dst->evals = ev;
    dst->elapsed_s = el;
    dst->failed = fl;
}

/* The opening chain: stages 1 .. plan->chain_len run plan->chains times
 * from *best with seeds + 1000 c. A chain that ran all its stages is
 * ranked by its last stage's score (same stage, same conditions for every
 * chain); the best such chain continues. A chain cut short by an
 * interrupt before its last stage is ranked against the kept policy (the
 * best complete chain, else the start) by ps_opt_table_score, since its
 * stage's score is under another penalty. On return *best is the kept
 * policy and res[0 .. *n_run - 1] every stage that ran: the counters
 * summed over the chains, the rest from the kept chain where it ran that
 * stage, else from the first chain. 0, or -1 (a stage could not start). */
static int run_chains(const ps_opt_problem *pb, const ps_opt_plan *plan, ps_pool *pool,
                      progress_state *prog, int quiet, ps_policy *best,
                      ps_opt_stage_result *res, int *n_run, int *interrupted)
{
    ps_opt_stage_result chain_res[PS_PLAN_MAX_STAGES];
    const ps_policy start = *best;
    double best_score = -HUGE_VAL; /* the kept complete chain's last-stage score */
    int c, j, best_c = -1, best_partial = 0, n_complete = 0;
    *n_run = 0;
    for (c = 0; c < plan->chains && !*interrupted; c++) {
        ps_policy pol = start;
        for (j = 0; j < plan->chain_len && !*interrupted; j++) {
            ps_opt_stage sj = plan->st[j];
            sj.seed += 1000u * (uint64_t)c;
            if (run_stage(pb, &sj, &pol, pool, prog, j + 1, c, plan->chains, quiet,
                          &chain_res[j]) != 0) {
                return -1;
            }
            *interrupted = chain_res[j].stop == -1;
            pol = chain_res[j].best;
            if (j >= *n_run) { /* the first run of this stage */
                res[j] = chain_res[j];
                *n_run = j + 1;
            } else {
                add_counts(&res[j], &chain_res[j]);
            }
        }
        if (j == plan->chain_len) {
            n_complete++;
            if (chain_res[j - 1].best_r.score > best_score) {
                best_score = chain_res[j - 1].best_r.score;
                best_c = c;
                *best = pol;
                for (j = 0; j < plan->chain_len; j++) {
                    take_result(&res[j], &chain_res[j]);
                }
            }
        } else if (ps_opt_table_score(pb, &pol) > ps_opt_table_score(pb, best)) {
            /* interrupted before the chain's end, and better than the kept */
            const int ran = j;
            best_c = c;
            best_partial = ran;
            *best = pol;
            for (j = 0; j < ran; j++) {
                take_result(&res[j], &chain_res[j]);
            }
        }
    }
    if (!quiet) {
        if (best_partial > 0) {
            fprintf(stderr,
                    "optimize: opening chains interrupted: kept chain %d, stopped in stage %d "
                    "(score %.4f m at the table's dt)\n",
                    best_c + 1, best_partial, ps_opt_table_score(pb, best));
        } else if (best_c < 0) {
            fprintf(stderr,
                    "optimize: opening chains interrupted: kept the starting policy "
                    "(score %.4f m at the table's dt)\n",
                    ps_opt_table_score(pb, best));
        } else {
            fprintf(stderr, "optimize: best of %d opening chains%s: chain %d (score %.4f m)\n",
                    n_complete, *interrupted ? " run (interrupted)" : "", best_c + 1,
                    best_score);
        }
    }
    return 0;
}

/* A stage's best is its best at its own step: at the table's step it can
 * score below the policy the stage started from (a --start run whose 2-ms
 * sweeps gained at 2 ms but lost at 1 ms, and a final stage that could not
 * repair that). The next stage still starts from the stage's best (the
 * final stage at dt repairs brief excursions a coarse step hid); the start
 * of every stage followed by one at another step is kept as a fallback
 * (*fb, the best of them by ps_opt_table_score), and the answer is the
 * fallback when it scores higher than the last stage's best. */
static void fallback_offer(const ps_opt_problem *pb, const ps_policy *pol, ps_policy *fb,
                           double *fb_score)
{
    const double s = ps_opt_table_score(pb, pol);
    if (s > *fb_score) {
        *fb_score = s;
        *fb = *pol;
    }
}

static void fallback_take(const ps_opt_problem *pb, int quiet, ps_policy *best,
                          const ps_policy *fb, double fb_score)
{
    double s;
    if (!(fb_score > -HUGE_VAL)) {
        return;
    }
    s = ps_opt_table_score(pb, best);
    if (fb_score > s) {
        if (!quiet) {
            fprintf(stderr,
                    "optimize: the search's last policy scores %.4f m at dt %g s, below the "
                    "start of a stage before it (%.4f m): that start is the answer\n",
                    s, pb->dt_s, fb_score);
        }
        *best = *fb;
    }
}

/* Loads the --start table's policy into *pol and *info (info->policy =
 * pol) and says where the search starts (unless --quiet). 0, or -1 after
 * printing why (a table that does not load, of another model or horizon,
 * without policy lines). */
static int load_start(const opt_opts *o, const ps_params *p, ps_policy *pol,
                      ps_opt_start_info *info)
{
    ps_table_file tf;
    ps_params pt = *p;
    char msg[PS_CLI_MSG_MAX];
    uint64_t h;
    if (ps_table_file_load(o->start, &tf, msg, sizeof msg) != PS_OK) {
        fprintf(stderr, "pedalsim optimize: --start: %s\n", msg);
        return -1;
    }
    if (ps_opt_policy_from_table(&tf, (ps_model_kind)o->model, o->duration_s, pol, msg,
                                 sizeof msg) != PS_OK) {
        fprintf(stderr, "pedalsim optimize: --start %s: %s\n", o->start, msg);
        ps_table_file_free(&tf);
        return -1;
    }
    info->policy = pol;
    info->param_hash = tf.param_hash;
    info->distance_m = tf.distance_m;
    pt.init_foot_angle_r_rad = tf.foot_r_rad;
    pt.init_foot_angle_l_rad = tf.foot_l_rad;
    h = ps_table_params_hash(&pt, tf.model);
    if (!o->quiet) {
        fprintf(stderr,
                "optimize: starting from the policy of %s (%d nodes; %.6f m, made for "
                "%s)\n",
                o->start, tf.policy.n_nodes, tf.distance_m,
                h == tf.param_hash ? "the parameters in use" : "other parameters");
    }
    ps_table_file_free(&tf);
    return 0;
}

/* The search's starting posture: the parameters with the start policy's
 * initial foot angles must give the model an initial state (the pedals
 * within reach, the joints within the human range, the track bike's wheels
 * on the ground), as `pedalsim sim` and `params --model` require of a
 * config; otherwise every candidate near the start fails at step 0. 0, or
 * -1 said (bad input: exit 2 before any search). */
static int start_posture_ok(const opt_opts *o, const ps_params *p, const ps_policy *start)
{
    ps_params ps = *p;
    const char *reason = "";
    double dt_search;
    const double foot[2] = {start->foot_r_rad, start->foot_l_rad};
    const char *const foot_name[2] = {"init_foot_angle_r_rad", "init_foot_angle_l_rad"};
    int i;
    for (i = 0; i < 2; i++) {
        const ps_param_desc *d = ps_params_find(foot_name[i]);
        if (d != NULL && ps_params_check_value(d, foot[i]) != PS_OK) {
            fprintf(stderr,
                    "pedalsim optimize: the search's start (%s%s): its initial %s foot angle, "
                    "%s = %.17g rad, is outside the parameter's range [%g, %g] rad\n",
                    o->start != NULL ? "the policy of --start " : "the parameters",
                    o->start != NULL ? o->start : "", i == 0 ? "right" : "left", foot_name[i],
                    foot[i], d->min, d->max);
            return -1;
        }
    }
    ps.init_foot_angle_r_rad = start->foot_r_rad;
    ps.init_foot_angle_l_rad = start->foot_l_rad;
    if (ps_sim_setup_probe(&ps, (ps_model_kind)o->model, o->dt_s, PS_RK_RK4, &reason) != PS_OK) {
        fprintf(stderr,
                "pedalsim optimize: the %s model cannot be set up at the search's start (the "
                "parameters of %s, initial foot angles %.4g and %.4g rad%s%s): %s\n",
                ps_table_model_name((ps_model_kind)o->model),
                o->config != NULL ? o->config : "the defaults", start->foot_r_rad,
                start->foot_l_rad, o->start != NULL ? " from --start " : "",
                o->start != NULL ? o->start : "", reason);
        return -1;
    }
    /* the search's stages run at a larger step (optimize_plan.h), where a
     * parameter bound by the step can fail every run */
    dt_search = ps_opt_search_step(o->dt_s, o->duration_s, PS_OPT_SEARCH_DT_MAX);
    if (dt_search != o->dt_s &&
        ps_sim_setup_probe(&ps, (ps_model_kind)o->model, dt_search, PS_RK_RK4, &reason) != PS_OK) {
        fprintf(stderr,
                "pedalsim optimize: the %s model cannot be set up at the search's step of "
                "%.12g s (the parameters of %s): %s\n",
                ps_table_model_name((ps_model_kind)o->model),
                dt_search, o->config != NULL ? o->config : "the defaults", reason);
        return -1;
    }
    return 0;
}

int ps_cmd_optimize(int argc, char **argv)
{
    opt_opts o;
    ps_params p;
    ps_opt_problem pb;
    ps_opt_plan plan;
    ps_policy_layout phased;
    ps_policy best;
    ps_pool pool;
    ps_opt_stage_result res[PS_PLAN_MAX_STAGES + 1];
    ps_policy start_pol, before, fallback;
    ps_opt_start_info start_info;
    progress_state prog;
    ps_opt_report rep;
    char msg[PS_CLI_MSG_MAX], out_default[64];
    int rc, i, n_run = 0, interrupted = 0, pool_threads;
    double cost_all = 0.0, t_solution = 0.0, cpu_solution = 0.0, fallback_score = -HUGE_VAL;

    /* from the start: a signal before the search makes it stop at once
     * (the starting policy's table); only a second one kills the command */
    ps_cli_catch_interrupt("pedalsim optimize: interrupted: stopping after the runs under way, "
                           "then writing the best table so far (Ctrl-C again quits at once, "
                           "writing nothing)\n");
    rc = parse_opts(argc, argv, &o);
    if (rc != 0) {
        if (rc < 0) {
            usage(stderr);
            return PS_EXIT_USAGE;
        }
        return PS_EXIT_OK;
    }
    ps_params_default(&p);
    if (o.config != NULL && ps_config_load(o.config, &p, msg, sizeof msg) != 0) {
        fprintf(stderr, "pedalsim optimize: %s\n", msg);
        return PS_EXIT_USAGE;
    }
    (void)ps_params_warn_other_models(stderr, "pedalsim optimize", &p, (ps_model_kind)o.model);
    if (o.out == NULL) {
        snprintf(out_default, sizeof out_default, "optimal-%s.csv",
                 ps_table_model_name((ps_model_kind)o.model));
        o.out = out_default;
    }
    if (ps_out_same_file(o.out, o.config)) {
        fprintf(stderr, "pedalsim optimize: --out %s is the --config file %s (the same file): "
                        "refusing to overwrite an input\n",
                o.out, o.config);
        return PS_EXIT_USAGE;
    }
    if (o.start != NULL && ps_out_same_file(o.out, o.start)) {
        fprintf(stderr, "pedalsim optimize: --out %s is the --start table %s (the same file): "
                        "refusing to overwrite an input\n",
                o.out, o.start);
        return PS_EXIT_USAGE;
    }
    /* the output must be writable before hours of search, not after */
    if (ps_out_check(o.out, msg, sizeof msg) != 0) {
        fprintf(stderr, "pedalsim optimize: --out: %s\n", msg);
        return PS_EXIT_USAGE;
    }
    if (o.start != NULL && load_start(&o, &p, &start_pol, &start_info) != 0) {
        return PS_EXIT_USAGE;
    }
    ps_opt_problem_init(&pb, &p, (ps_model_kind)o.model, o.dt_s, o.duration_s);
    ps_opt_plan_make(&plan, o.dt_s, o.duration_s, o.budget, o.seed);
    /* the start: the built-in excitation windows, or the --start policy */
    if (o.start != NULL) {
        ps_opt_plan_from_start(&plan);
        best = start_pol;
    } else {
        ps_opt_layout_phased(&phased);
        ps_policy_from_params(&phased, &p, &best);
    }
    if (start_posture_ok(&o, &p, &best) != 0) {
        return PS_EXIT_USAGE;
    }
    if (ps_pool_init(&pool, o.threads) != 0) {
        fprintf(stderr, "pedalsim optimize: cannot start %d threads\n", o.threads);
        return PS_EXIT_FAIL;
    }
    if (pool.n_threads < o.threads) {
        fprintf(stderr,
                "pedalsim optimize: warning: only %d of %d threads could be started (a "
                "process limit?); running on %d\n",
                pool.n_threads, o.threads, pool.n_threads);
    }

    memset(res, 0, sizeof res);
    {
        /* a start that fails at the table's dt (RK4 unstable at a coarse
         * step, an odd parameter file) usually means that every candidate
         * fails and the final trajectory too: say so now, not after the
         * search */
        ps_opt_result r0;
        (void)ps_opt_evaluate(&pb, &best, &r0, NULL);
        if (r0.fail_code != PS_OK) {
            fprintf(stderr,
                    "pedalsim optimize: warning: the starting excitation (%s) fails at dt %g "
                    "s (%s at t = %.4g s); the search starts among failures and may find no "
                    "trajectory that does not fail\n",
                    o.start != NULL ? "the --start policy" : "the built-in windows", o.dt_s,
                    ps_opt_fail_name(r0.fail_code),
                    (double)r0.fail_step * o.dt_s);
        }
    }
    memset(&prog, 0, sizeof prog);
    prog.quiet = o.quiet;
    prog.n_stages = plan.n + (o.check ? 1 : 0);
    prog.t_start = ps_opt_now_s();
    for (i = 0; i < plan.n; i++) {
        double sweep_cost;
        cost_all += planned_cost(&plan.st[i], o.duration_s, &sweep_cost) *
                    (i < plan.chain_len && plan.chains > 1 ? (double)plan.chains : 1.0);
    }
    if (o.check) {
        cost_all += ps_opt_stage_cost(&plan.check, o.duration_s);
    }
    prog.cost_total = cost_all;
    for (i = 0; i < plan.n + (o.check ? 1 : 0) && !interrupted; i++) {
        const ps_opt_stage *st = i < plan.n ? &plan.st[i] : &plan.check;
        if (i == 0 && plan.chains > 1 && plan.chain_len > 0) {
            if (run_chains(&pb, &plan, &pool, &prog, o.quiet, &best, res, &n_run,
                           &interrupted) != 0) {
                ps_pool_free(&pool);
                return PS_EXIT_FAIL;
            }
            i = plan.chain_len - 1;
            t_solution = ps_opt_now_s() - prog.t_start;
            cpu_solution = ps_opt_cpu_s();
            continue;
        }
        before = best;
        if (run_stage(&pb, st, &best, &pool, &prog, i + 1, 0, 1, o.quiet, &res[i]) != 0) {
            ps_pool_free(&pool);
            return PS_EXIT_FAIL;
        }
        n_run = i + 1;
        /* the check stage does not replace the answer, and an interrupted
         * check leaves it complete (the report says the check decides
         * nothing) */
        if (i < plan.n) {
            best = res[i].best;
            interrupted = res[i].stop == -1;
            if (i + 1 < plan.n && plan.st[i + 1].dt_s != st->dt_s) {
                fallback_offer(&pb, &before, &fallback, &fallback_score);
            }
            if (i + 1 == plan.n) { /* before the check, which searches from the answer */
                fallback_take(&pb, o.quiet, &best, &fallback, fallback_score);
            }
            t_solution = ps_opt_now_s() - prog.t_start;
            cpu_solution = ps_opt_cpu_s();
        }
    }
    pool_threads = pool.n_threads;
    ps_pool_free(&pool);
    fallback_take(&pb, o.quiet, &best, &fallback, fallback_score);

    /* the table: the best policy at dt, excitations rounded to the table's
     * resolution; then the report */
    rc = ps_opt_report_make(&rep, &pb, &best, &plan, res, n_run, o.check && n_run > plan.n,
                            interrupted, o.seed, pool_threads, t_solution, cpu_solution,
                            o.start != NULL ? &start_info : NULL, msg, sizeof msg);
    if (rc != 0) {
        fprintf(stderr, "pedalsim optimize: %s\n", msg);
        return PS_EXIT_FAIL;
    }
    if (ps_table_file_write(o.out, &rep.table, msg, sizeof msg) != 0) {
        fprintf(stderr, "pedalsim optimize: %s\n", msg);
        ps_opt_report_free(&rep);
        return PS_EXIT_FAIL;
    }
    /* standard output carries the table alone when it is the table's file */
    ps_opt_report_print(ps_out_is_stdout(o.out) ? stderr : stdout, &rep, o.out);
    ps_opt_report_free(&rep);
    return PS_EXIT_OK;
}
