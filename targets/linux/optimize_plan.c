/*
 * optimize_plan.c - the stage plan of `pedalsim optimize` (optimize_plan.h).
 */
#include "optimize_plan.h"

#include <math.h>
#include <string.h>

void ps_opt_layout_phased(ps_policy_layout *lay)
{
    memset(lay, 0, sizeof *lay);
    lay->mirrored = 1;
    lay->axis = PS_POLICY_AXIS_TIME;
    lay->n_nodes = 1;
}

void ps_opt_layout_time(ps_policy_layout *lay, int n_nodes, double duration_s)
{
    int k;
    memset(lay, 0, sizeof *lay);
    if (n_nodes > PS_POLICY_MAX_NODES) {
        n_nodes = PS_POLICY_MAX_NODES;
    }
    lay->mirrored = 0;
    lay->axis = PS_POLICY_AXIS_TIME;
    lay->n_nodes = n_nodes;
    for (k = 0; k < n_nodes; k++) {
        lay->node[k] = n_nodes > 1 ? duration_s * (double)k / (double)(n_nodes - 1) : 0.0;
    }
}

static long gens(double base, double budget)
{
    const double g = floor(base * budget + 0.5);
    return g < 1.0 ? 1L : (long)g;
}

static ps_opt_stage cmaes(const char *name, const ps_policy_layout *lay, double dt_s,
                          double sigma0, long max_gen, double tol_m, uint64_t seed)
{
    ps_opt_stage s;
    memset(&s, 0, sizeof s);
    s.name = name;
    s.method = PS_OPT_CMAES;
    s.lay = *lay;
    s.dt_s = dt_s;
    s.sigma0 = sigma0;
    s.max_iter = max_gen;
    s.tol_m = tol_m;
    s.seed = seed;
    s.box_penalty_m = 10.0;
    return s;
}

/* A windowed CMA-ES stage: windows of 2 nodes (the last of 3). */
static ps_opt_stage windows(const char *name, const ps_policy_layout *lay, double dt_s,
                            double sigma0, long max_gen, int sweeps, uint64_t seed)
{
    ps_opt_stage s = cmaes(name, lay, dt_s, sigma0, max_gen, 1e-4, seed);
    s.window_nodes = 2;
    s.sweeps = sweeps;
    return s;
}

double ps_opt_search_step(double dt_s, double duration_s, double dt_max_s)
{
    double n;
    if (!(dt_s < dt_max_s)) {
        return dt_s;
    }
    /* the fewest whole steps of at most dt_max_s (6 s / 2.5 ms = 2400
     * exactly: the relative slack keeps a quotient that is a whole number
     * but for its last bit from taking one step more) */
    n = ceil(duration_s / dt_max_s * (1.0 - 1e-12));
    if (n < 1.0) {
        n = 1.0;
    }
    return duration_s / n > dt_s ? duration_s / n : dt_s;
}

void ps_opt_plan_make(ps_opt_plan *plan, double dt_s, double duration_s,
                      double budget, uint64_t seed)
{
    ps_policy_layout phased, time3m, time5, time17, time33;
    const double dt_search = ps_opt_search_step(dt_s, duration_s, PS_OPT_SEARCH_DT_MAX);
    const double dt_fine = ps_opt_search_step(dt_s, duration_s, PS_OPT_FINE_DT_MAX);
    /* seeds of the stages: distinct, derived from the user's */
    const uint64_t s0 = seed * UINT64_C(0x9e3779b97f4a7c15);
    memset(plan, 0, sizeof *plan);
    ps_opt_layout_phased(&phased);
    ps_opt_layout_time(&time3m, 3, duration_s);
    time3m.mirrored = 1;
    ps_opt_layout_time(&time5, 5, duration_s);
    ps_opt_layout_time(&time17, 17, duration_s);
    ps_opt_layout_time(&time33, 33, duration_s);

    /* the opening: 4 short chains (the track start has local optima a few
     * per cent apart; more chains find better ones than longer chains).
     * 8 were measured and not kept: the best chain's phased score does not
     * predict the basin (track seed 1: 30.844 m, but its check +0.701 %;
     * ergometer: a better chain, an answer 7.3 % short; README) */
    plan->st[0] = cmaes("phased-soft", &phased, dt_search, 0.2, gens(30, budget), 1e-3, s0 + 1u);
    plan->st[0].penalty_scale = 0.01;
    plan->st[1] = cmaes("phased", &phased, dt_search, 0.05, gens(60, budget), 1e-3, s0 + 2u);
    plan->chain_len = 2;
    plan->chains = 4;
    plan->st[2] = cmaes("phased-2", &phased, dt_search, 0.02, gens(120, budget), 1e-4, s0 + 5u);
    plan->st[3] = cmaes("time", &time3m, dt_search, 0.02, gens(150, budget), 1e-4, s0 + 6u);
    /* 500 generations (track): 29.86 m, with 300 29.68 m, and after the
     * windowed stages 30.42 against 30.33 m */
    plan->st[4] = cmaes("time-5", &time5, dt_search, 0.01, gens(500, budget), 1e-4, s0 + 7u);
    /* then windowed sweeps (optimize_stage.h) over 17 nodes at dt_fine (at
     * 2.5 ms, repeated sweeps learned the coarse step's errors: 0.2 %
     * between the 2.5-ms and the 1-ms track distance after four; at 2 ms
     * 0.007 %), and a windowed final at dt: a coarse step can still hide a
     * brief excursion (an ankle 3.7 deg past its bound for 30 ms at 1 ms,
     * absent at 2 ms), which a window repairs locally */
    plan->st[5] = windows("windows-17", &time17, dt_fine, 0.002, gens(60, budget), 2, s0 + 12u);
    plan->st[6] = windows("final", &time17, dt_s, 0.002, gens(20, budget), 1, s0 + 8u);
    /* look-ahead of one node interval (0.375 s in 6 s): the candidates of a
     * window run 1.5 s instead of up to the end (optimize_stage.h) */
    plan->st[5].lookahead_s = duration_s / (double)(time17.n_nodes - 1);
    plan->st[6].lookahead_s = plan->st[5].lookahead_s;
    plan->n = 7;
    plan->check = windows("check-finer", &time33, dt_s, 0.002, gens(60, budget), 1, s0 + 9u);
    plan->check_reduced = gens(60, budget) < gens(60, 1.0);
    plan->check_full = plan->check;
    plan->check_full.max_iter = gens(60, 1.0);
}

void ps_opt_plan_from_start(ps_opt_plan *plan)
{
    int first = 0, i;
    while (first < plan->n && plan->st[first].window_nodes == 0) {
        first++;
    }
    for (i = first; i < plan->n; i++) {
        plan->st[i - first] = plan->st[i];
    }
    plan->n -= first;
    plan->chains = 1;
    plan->chain_len = 0;
    /* sweeps while they gain: up to 3, the next only after one that
     * raised the score by at least 0.5 % (the criterion). A start near
     * the new answer stops early (an 80-kg rider from the 86.2-kg table:
     * +1.3 %, then +0.04 %; one sweep already met the check, +0.075 %);
     * one far from it goes on (the 4:1 answer fails on a 3.6:1 gear; one
     * sweep climbed to 32.01 m, check +0.78 %, three to 32.31 m, +0.67 %) */
    for (i = 0; i < plan->n; i++) {
        if (plan->st[i].window_nodes > 0 && i + 1 < plan->n) {
            plan->st[i].sweeps = 3;
            plan->st[i].sweep_gain_min = 0.005;
        }
    }
}
