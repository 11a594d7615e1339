/*
 * optimize_stage.h - one stage of `pedalsim optimize`: search a policy
 * layout from a start policy, by CMA-ES (global) or projected L-BFGS with
 * finite-difference gradients (local) (targets/linux).
 *
 * A stage normalises the layout's variables to the unit box
 * (z = (v - lo) / (hi - lo), boxes from ps_policy_bounds, centred on the
 * start policy's angles), starts from the start policy re-expressed on the
 * layout (ps_policy_resample) and evaluates candidates in parallel on the
 * pool. CMA-ES (optimize_cmaes.h) candidates outside the box are clipped
 * into it and pay box_penalty_m per unit of squared normalised distance;
 * L-BFGS (optimize_lbfgs.h) stays inside the box. The best policy ever
 * evaluated is kept. A CMA-ES stage may restart: several independent runs
 * from the same start with successive seeds, against the landscape's many
 * local optima (the track start's dynamics are rough at small scales).
 *
 * Windowed CMA-ES (window_nodes = W > 0, time-node layouts)
 *   The nodes are split into windows of W consecutive nodes (the last
 *   takes the remainder; the first also holds the 5 global variables). In
 *   turn, for each window and for `sweeps` passes, a CMA-ES of max_iter
 *   generations from sigma0 searches that window's variables with all the
 *   others held at the best so far. The excitation between nodes is linear
 *   in time, so a window starting at node j changes nothing before node
 *   j - 1: every candidate resumes from the incumbent's state at that time
 *   (ps_opt_snapshot, taken by one extra run of the incumbent up to there
 *   for every window but the first) and simulates only
 *   the rest, bit for bit what a full run would give. Late windows are
 *   cheap, and each CMA-ES learns the covariance of tens of variables,
 *   not hundreds. A block-coordinate method: it refines, it does not jump
 *   between optima.
 *
 * Look-ahead (lookahead_s = L > 0, windowed only)
 *   A window's nodes stop acting at the time t_e of the first node past
 *   it; after that a candidate differs from the incumbent only by its
 *   state. So a window that has a node after it (not the first window,
 *   whose globals act over the whole run, nor the last) runs its
 *   candidates only to step k_e = ceil((t_e + L) / dt) and ranks them by
 *   the surrogate
 *       J~ = J(k_e) + tail_inc + a (w - w_inc) + b (theta - theta_inc),
 *   J(k_e) the score of the run stopped there (ps_opt_result_at), tail_inc
 *   what the incumbent scores after k_e, w and theta the crank rate and
 *   angle at k_e against the incumbent's (the policy is phased by the
 *   crank, so its tail follows the crank wherever it is; the activations
 *   and feet have settled by L). a and b are fitted by least squares to
 *   calibration generations, every PS_SUR_RECAL-th (the first included),
 *   whose candidates run to the end (their state at k_e kept): their tail
 *   against their change of rate and angle. The surrogate only ranks: the
 *   stage's best is always a full run's score (a calibration candidate's,
 *   or, at the window's end, the surrogate's best candidate's and the
 *   strategy's final mean's, each run to the end), so the stage still
 *   ends with a policy whose full evaluation is its best_r, and never
 *   below its start. The stage result reports how well it ranked (below;
 *   optimize prints it as stage_N_lookahead). Measured on the track start
 *   (17 nodes at 2 and 1 ms, L = 0.375 s, optimize_plan.h), on the
 *   candidates of the calibrations after a window's first, against the fit
 *   made before them: from rest, windows-17 0.0005 m rms error against a
 *   0.996-m rms spread of the full scores about the incumbent's (960
 *   candidates, 12 windows, the worst window's ratio 0.03), the final stage
 *   0.0006 m against 0.648 m; a --start for an 80-kg rider 0.499 m against
 *   0.941 m, with one window's ratio 11.96 (in its final stage 0.0037 m
 *   against 0.850 m, the worst window 0.39). That window's cause: one
 *   candidate of its first calibration crossed a joint bound after k_e
 *   (0.9 m of penalty the incumbent's tail does not pay), and with the other candidates' small, nearly collinear
 *   changes of rate and angle (~0.001) the fit became -2040 m per rad/s and
 *   1469 m per rad (shrinking to -13 and 18 over the window's later
 *   calibrations). Fitting only the distance's tail keeps the coefficients
 *   sane (0.2, 2.2) but leaves the penalty of tails that cross a bound
 *   unseen (77 of that window's 96 checked candidates; error 2.5 m), and
 *   dropping the look-ahead for the rest of a window after a failed check
 *   (error over half the spread) ran 4 windows in full: 30.377 m in 60.1 s
 *   and 30.381 m in 88.2 s against 30.384 m in 71.7 s as it is, so neither
 *   was adopted. A wrong ranking costs only that window's gain.
 *
 * A stage stops on its method's criteria, at its
 * iteration limit, or when *interrupt becomes non-zero (between
 * generations / iterations), keeping the best so far.
 *
 * Deterministic: CMA-ES candidates come from the stage's seed, every
 * evaluation writes its own slot and results are reduced in index order,
 * so the result does not depend on the number of threads.
 *
 * Memory and time
 *   Heap: O(n^2 + lambda n) (CMA-ES, optimize_cmaes.h; windowed: n of
 *   one window, plus one ps_opt_snapshot, ~6 kB) or O(n^2) (L-BFGS
 *   gradient batch), plus one ps_policy (~9.8 kB) per candidate slot
 *   (lambda, at least 8; L-BFGS: n). Stack (gcc -fstack-usage, x86-64
 *   -O2): 54 kB in ps_opt_run_stage's frame (boxes and points of
 *   PS_OPT_MAX_DIM doubles, policies, the look-ahead's samples and the
 *   incumbent's snapshot at k_e), under 70 kB with its callees; a
 *   pool thread's evaluation about 10 kB. The evaluations
 *   dominate: about lambda per generation, n + 2..4 per L-BFGS iteration,
 *   each a simulation at the stage's dt (windowed: from the window's start
 *   to the end, or to k_e with a look-ahead, plus, per window but the
 *   first, one run of the incumbent up to that start for the snapshot,
 *   and per look-ahead window one run of the incumbent from there to the
 *   end and 2 confirming runs; a calibration batch keeps lambda
 *   ps_opt_snapshots, ~6 kB each).
 */
#ifndef PS_OPTIMIZE_STAGE_H
#define PS_OPTIMIZE_STAGE_H

#include <signal.h>
#include <stddef.h>
#include <stdint.h>

#include "optimize_eval.h"
#include "optimize_policy.h"
#include "optimize_pool.h"

#define PS_OPT_CMAES 0
#define PS_OPT_LBFGS 1

typedef struct {
    const char *name;        /* for progress lines                          */
    int method;              /* PS_OPT_CMAES or PS_OPT_LBFGS                 */
    ps_policy_layout lay;
    double dt_s;             /* the stage's simulation step (its fidelity)   */
    long max_iter;           /* generations (CMA-ES) or iterations (L-BFGS)  */
    double tol_m;            /* CMA-ES: stop when the best scores of the
                                recent generations span less; L-BFGS: stop
                                after two iterations gaining less           */
    double penalty_scale;    /* multiplies the problem's joint-bound penalty
                                weights in this stage (0 = 1)               */
    /* CMA-ES */
    double sigma0;           /* initial step, in normalised units           */
    size_t lambda;           /* 0 = CMA-ES default                          */
    uint64_t seed;
    int diagonal;            /* 1 = sep-CMA-ES (diagonal covariance)         */
    int restarts;            /* independent CMA-ES runs from the start (seeds
                                seed, seed + 1, ...), the best kept; 0 = 1  */
    int window_nodes;        /* 0: CMA-ES over all the variables; W > 0 (time
                                nodes only): windowed, see above           */
    int sweeps;              /* windowed: passes over the windows; 0 = 1   */
    double sweep_gain_min;   /* windowed: no further sweep after one that
                                raised the score by less than this fraction
                                of its start score (stop "sweepgain"); 0 =
                                every sweep runs                           */
    double lookahead_s;      /* windowed: > 0 scores a window's candidates by a
                                run that ends this long after the window's
                                last node, plus the surrogate tail (see
                                above); 0 = every candidate runs to the end */
    double box_penalty_m;
    /* L-BFGS */
    double fd_step;          /* normalised units; 0 = 1e-5                  */
} ps_opt_stage;

typedef struct {
    ps_policy best;
    ps_opt_result best_r;    /* at the stage's dt and penalty               */
    double start_score;      /* the start policy's score, same conditions   */
    long iters, evals;       /* generations summed over restarts          */
    long failed;             /* evaluations that failed (simulator error or
                                broken energy balance)                      */
    double elapsed_s;
    /* Look-ahead windows: how well the surrogate ranked. At every
     * calibration generation after a window's first, the candidates run
     * to the end are compared with what the surrogate (fitted to the
     * earlier calibrations only) says of them: e = surrogate - full score,
     * s = full score - the incumbent's full score (the spread the ranking
     * must resolve). */
    long sur_n;              /* candidates compared                         */
    double sur_e2, sur_s2;   /* sums of e^2 and s^2 over them               */
    double sur_worst;        /* the largest window's rms(e) / rms(s)        */
    int sur_windows;         /* look-ahead windows with such candidates     */
    int sur_worst_sweep, sur_worst_window; /* where (from 1)               */
    int stop;                /* method's stop code, or -1 = interrupted      */
    const char *stop_name;   /* its name; "sweepgain" when a windowed stage
                                stopped on sweep_gain_min                   */
} ps_opt_stage_result;

/* Progress callback: after every generation / iteration (may be NULL);
 * best is the stage's best so far. */
typedef void (*ps_opt_progress_fn)(void *ctx, const ps_opt_stage *st, long iter,
                                   const ps_opt_result *best, double elapsed_s);

/* Runs the stage. pb's dt and step count are replaced by the stage's dt
 * (same duration). Returns 0, or -1 when the method could not start (bad
 * options, memory, more than PS_OPT_MAX_DIM variables). */
int ps_opt_run_stage(const ps_opt_problem *pb, const ps_opt_stage *st, const ps_policy *start,
                     ps_pool *pool, const volatile sig_atomic_t *interrupt, ps_opt_progress_fn progress,
                     void *progress_ctx, ps_opt_stage_result *out);

#define PS_OPT_MAX_DIM 1200

/* Step lengths an L-BFGS line-search round tries at once (a batch on the
 * pool). The search keeps the best acceptable step of a round, so the
 * batch size decides which point comes next: it is fixed, not the number
 * of threads, or the result would depend on --threads. */
#define PS_OPT_LS_BATCH 2

/* The look-ahead's fit: coef minimising sum_i (y_i - coef . x_i)^2 +
 * 1e-6 (sum_i |x_i|^2) |coef|^2 (a slight ridge keeps it defined when
 * the two regressors are collinear); coef = 0 with fewer than 3 samples,
 * when all x are 0 or when the sums overflow. */
void ps_opt_lsq2(size_t n, const double (*x)[2], const double *y, double coef[2]);

/* Windows of a windowed stage (1 otherwise). */
int ps_opt_stage_windows(const ps_opt_stage *st);

/* Planned generations (all restarts, windows and sweeps), and planned cost
 * in simulated steps for a problem of duration_s: generations x lambda x
 * the steps a candidate simulates (windowed: from its window's first
 * step), over every restart, window and sweep; the start point and the
 * snapshot runs are left out, and an L-BFGS stage is costed as CMA-ES
 * would be (default lambda). For progress and ETA. */
long ps_opt_stage_max_gens(const ps_opt_stage *st);
double ps_opt_stage_cost(const ps_opt_stage *st, double duration_s);

/* The problem at another step size, same duration. */
void ps_opt_problem_at_dt(const ps_opt_problem *pb, double dt_s, ps_opt_problem *out);

/* Monotonic wall-clock seconds. */
double ps_opt_now_s(void);

/* CPU seconds used by the process (all threads). */
double ps_opt_cpu_s(void);

#endif /* PS_OPTIMIZE_STAGE_H */
