/*
 * optimize_plan.h - the stages `pedalsim optimize` runs, and the finer
 * parametrisation that checks the answer is near-optimal (targets/linux).
 *
 * The plan (each stage starts from the best policy of the one before):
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
 *                  generations (with 200 the answer was not converged in
 *                  its own parametrisation: the check's gain was search,
 *                  not resolution);
 *   6 final        16 generations with a small step at the table's dt (the
 *                  stages before search at the coarser dt_search).
 *   check (--check) the finer parametrisation: 9 time nodes, both legs
 *                  free (329 variables), 300 generations at the table's dt
 *                  from step 0.002; its gain over the final answer measures
 *                  how far from optimal the answer is (criterion: < 0.5 %).
 *                  The step matters: started at 0.01 the check shrinks its
 *                  step too slowly in hundreds of variables and finds
 *                  little or nothing (a weak check: +0.000 % on the track
 *                  answer, where 0.002 finds +0.81 %).
 * The ergometer passes 13 revolutions on its way to 150+ rpm and its
 * pattern needs a finer time resolution: after stage 5 it searches 9 time
 * nodes (329 variables, 200 generations) before the final stage, and the
 * check uses 17 nodes (617 variables).
 * All stages but the final one simulate at dt_search = max(dt, 2.5 ms): at
 * 2.5 ms RK4 gives the distance of these trajectories within about 0.05 %
 * of 1 ms, at a 2.5x lower cost; the final stage and the table use dt.
 * 2.5 ms is close to RK4's stability edge for this model (energy residual
 * of a good track trajectory: 0.002 J at 2 ms, 2 J at 2.5 ms; at 3 ms the
 * run breaks its energy balance within 0.1 m), and a brief joint-bound
 * excursion can be seen at 1 ms but not at 2.5 ms (one search answer
 * scored 29.79 m at 2.5 ms, 28.79 m at 1 ms: the same distance and 1 m of
 * bound penalty); the final stage at dt removes such excursions.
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
} ps_opt_plan;

/* Fills the plan for a problem of duration_s at step dt_s. */
void ps_opt_plan_make(ps_opt_plan *plan, ps_model_kind model, double dt_s, double duration_s,
                      double budget, uint64_t seed);

/* The crank-angle-phased layout of stages 1 and 2. */
void ps_opt_layout_phased(ps_policy_layout *lay);

/* Time-node layout: n_nodes evenly spaced over [0, duration_s], legs free. */
void ps_opt_layout_time(ps_policy_layout *lay, int n_nodes, double duration_s);

#endif /* PS_OPTIMIZE_PLAN_H */
