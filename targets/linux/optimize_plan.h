/*
 * optimize_plan.h - the stages `pedalsim optimize` runs, and the finer
 * parametrisation that checks the answer is near-optimal (targets/linux).
 *
 * The plan (each stage starts from the best policy of the one before; the
 * answer is never below the start of a stage followed by one at another
 * step, optimize_cmd.c):
 *   1 phased-soft  CMA-ES over the crank-angle-phased policy (legs mirrored,
 *                  constant windows, cadence-dependent phase advance,
 *                  initial foot angles: 23 variables) with the joint-bound
 *                  penalty at 1 %, from the built-in windows: learns to
 *                  pedal before the bounds bite (30 generations);
 *   2 phased       the same with the full penalty (60 generations);
 *                  stages 1-2 form a chain run 4 times with different seeds
 *                  (the track start has many local optima: single chains
 *                  end several per cent apart), the best chain continues;
 *   3 phased-2     120 more generations with a smaller step;
 *   4 time         the windows piecewise-linear in time through 3 nodes
 *                  (0, T/2, T), legs mirrored (59 variables), 150
 *                  generations;
 *   5 time-5       5 time nodes, both legs free (185 variables), 500
 *                  generations;
 *   6 windows-17   17 time nodes (617 variables), searched by windowed
 *                  CMA-ES (optimize_stage.h: windows of 2 nodes, each
 *                  candidate resumed from the incumbent's state where its
 *                  window starts to act), 2 sweeps of 60 generations per
 *                  window from step 0.002, at dt_fine = max(dt, 2 ms)
 *                  (ps_opt_search_step: the largest step up to that
 *                  which divides the horizon), with a look-ahead of one
 *                  node interval (optimize_stage.h: a middle window's
 *                  candidates run 1.5 s of the 6, ranked by a surrogate;
 *                  the best is always a full run's);
 *   7 final        one windowed sweep of 20 generations at the table's dt,
 *                  the same look-ahead.
 *   check (--check) the finer parametrisation, twice the node density
 *                  (33 nodes, 1193 variables), one windowed sweep of 60
 *                  generations per window from step 0.002 at the table's
 *                  dt, every candidate run to the end (no look-ahead:
 *                  the check ranks by the true score); its gain over the
 *                  final answer measures how far from optimal the answer
 *                  is (criterion: < 0.5 %). A
 *                  windowed check climbs faster per evaluation than CMA-ES
 *                  over all the variables, which in hundreds of variables
 *                  needs hundreds of generations to learn a useful
 *                  covariance: on the earlier ergometer answer (9 nodes)
 *                  a windowed 17-node sweep found +0.88 %, 300 generations
 *                  of CMA-ES over the same 617 variables +0.29 %. The
 *                  step matters too: started at 0.01 CMA-ES shrinks its
 *                  step too slowly in hundreds of variables and finds
 *                  little (+0.000 % on an earlier track answer, where
 *                  0.002 found +0.81 %).
 * The same plan serves both models (the ergometer passes 11 revolutions
 * on its way to 176 rpm and needed the 17 nodes most: with 9 nodes and
 * plain CMA-ES its answer gained 0.88 % in that windowed 17-node check).
 * The search stages before the windows run at dt_search = max(dt, 2.5 ms)
 * (again the largest step up to that which divides the horizon), 2.5 x
 * cheaper than 1 ms. 2.5 ms is close to RK4's stability edge for
 * this model: the tyres' low-speed damping at the start (eigenvalues near
 * -1300 1/s, tyre.h) and faster modes later in the run. Energy residual of
 * a good track trajectory: 0.002 J at 2 ms, 2 J at 2.5 ms; at 3 ms the run
 * breaks its energy balance within 0.1 m; 1 ms for the first 0.5 s and
 * 2.5 ms after gives 0.025 J, 4 ms after still breaks it near 1 s. Good
 * enough to find the basin, not to polish in it (long searches at 2.5 ms
 * learn its errors). Coarse steps can also miss a brief joint excursion
 * that 1 ms sees; the final stage at dt removes such excursions.
 *
 * budget scales every stage's generation limit (1 = the default plan).
 */
#ifndef PS_OPTIMIZE_PLAN_H
#define PS_OPTIMIZE_PLAN_H

#include <stdint.h>

#include "optimize_stage.h"

#define PS_PLAN_MAX_STAGES 7

typedef struct {
    ps_opt_stage st[PS_PLAN_MAX_STAGES];
    int n;
    int chain_len;           /* the first chain_len stages form a chain ...  */
    int chains;              /* ... run this many times with other seeds
                                (seed + 1000 c); the best chain continues    */
    ps_opt_stage check;
    int check_reduced;       /* --budget below 1 cut the check's generations:
                                its gain is then no near-optimality verdict  */
    ps_opt_stage check_full; /* the check at --budget 1 (its generations
                                are what check_reduced is told against) */
} ps_opt_plan;

/* The step the stages up to 5 nodes run at, at most (dt_search); the
 * 17-node ones run at most at PS_OPT_FINE_DT_MAX (dt_fine). */
#define PS_OPT_SEARCH_DT_MAX 0.0025
#define PS_OPT_FINE_DT_MAX 0.002

/* The step of a search stage that should run at about dt_max_s: dt_s when
 * that is not finer, else duration_s over the fewest whole steps of at
 * most dt_max_s, so the stage's horizon is duration_s exactly (6 s: 2.5 ms
 * and 2 ms; 5.001 s: 2.49925 ms, 1.9996 ms; not 5.000 and 5.002 s). */
double ps_opt_search_step(double dt_s, double duration_s, double dt_max_s);

/* Fills the plan for a problem of duration_s at step dt_s (one plan for
 * every model). */
void ps_opt_plan_make(ps_opt_plan *plan, double dt_s, double duration_s,
                      double budget, uint64_t seed);

/* The plan of a search that starts from a table's policy (optimize
 * --start, optimize_start.h): the stages before the first windowed one
 * (the phased chains and the coarse time-node stages, which find a basin)
 * are dropped; the windowed 17-node stage makes up to 3 sweeps, a next one
 * only after a sweep that raised the score by at least 0.5 % (a start near
 * the new answer stops after 2, one far from it goes on); the final stage
 * and the check stay as they are. */
void ps_opt_plan_from_start(ps_opt_plan *plan);

/* The crank-angle-phased layout of stages 1 and 2. */
void ps_opt_layout_phased(ps_policy_layout *lay);

/* Time-node layout: n_nodes (1..PS_POLICY_MAX_NODES; more are cut to
 * that) evenly spaced over [0, duration_s], legs free. */
void ps_opt_layout_time(ps_policy_layout *lay, int n_nodes, double duration_s);

#endif /* PS_OPTIMIZE_PLAN_H */
