/*
 * optimize_stage.c - a CMA-ES or L-BFGS stage over a policy layout
 * (contract in optimize_stage.h).
 */
#include "optimize_stage.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "optimize_cmaes.h"
#include "optimize_lbfgs.h"
#include "pedalsim/error.h"

/* Window w of a windowed stage: the variables [*off, *end) of the nodes
 * [w * W, ...) (the last window takes the remainder; the first also holds
 * the globals), and the first step whose excitation they can change. */
static void window_span(const ps_opt_stage *st, int w, size_t *off, size_t *end,
                        uint32_t *first_step)
{
    const int W = st->window_nodes, n_win = ps_opt_stage_windows(st);
    const size_t per_node = ps_policy_dim(&st->lay) - PS_POLICY_N_GLOBAL;
    const size_t vpn = per_node / (size_t)st->lay.n_nodes;
    const int j0 = w * W, j1 = w + 1 == n_win ? st->lay.n_nodes : j0 + W; /* nodes [j0, j1) */
    *off = j0 == 0 ? 0u : PS_POLICY_N_GLOBAL + (size_t)j0 * vpn;
    *end = PS_POLICY_N_GLOBAL + (size_t)j1 * vpn;
    *first_step = 0u;
    if (j0 > 0) {
        /* node j0 enters the excitation after node j0 - 1 (linear
         * interpolation in time): every step before is unchanged. One step
         * of margin against the rounding of node / dt. */
        const double k = floor(st->lay.node[j0 - 1] / st->dt_s) - 1.0;
        *first_step = k > 0.0 ? (uint32_t)k : 0u;
    }
}

/* Calibration: every PS_SUR_RECAL-th generation of a look-ahead window
 * runs to the end; PS_SUR_MAX samples are kept. */
#define PS_SUR_RECAL 10
#define PS_SUR_MAX 128

/* The step where a look-ahead run of window w ends (st->lookahead_s after
 * the time of the first node past the window), or n_steps when there is
 * no look-ahead, for the first window (its globals, the foot angles, leads
 * and ramp, act over the whole run) and for one that reaches the last
 * node. */
static uint32_t window_end_step(const ps_opt_stage *st, int w, uint32_t n_steps)
{
    const int W = st->window_nodes, n_win = ps_opt_stage_windows(st);
    const int j1 = w + 1 == n_win ? st->lay.n_nodes : w * W + W;
    double k;
    if (!(st->lookahead_s > 0.0) || w == 0 || j1 >= st->lay.n_nodes) {
        return n_steps;
    }
    k = ceil((st->lay.node[j1] + st->lookahead_s) / st->dt_s);
    return k < (double)n_steps ? (uint32_t)k : n_steps;
}

double ps_opt_now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

double ps_opt_cpu_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

int ps_opt_stage_windows(const ps_opt_stage *st)
{
    const int n = st->window_nodes > 0 ? st->lay.n_nodes / st->window_nodes : 1;
    return n > 1 ? n : 1;
}

long ps_opt_stage_max_gens(const ps_opt_stage *st)
{
    if (st->window_nodes > 0) {
        return (long)(st->sweeps > 1 ? st->sweeps : 1) * ps_opt_stage_windows(st) * st->max_iter;
    }
    return (long)(st->restarts > 1 ? st->restarts : 1) * st->max_iter;
}

static size_t default_lambda(size_t n)
{
    return 4u + (size_t)floor(3.0 * log((double)n));
}

double ps_opt_stage_cost(const ps_opt_stage *st, double duration_s)
{
    const double steps = duration_s / st->dt_s;
    if (st->window_nodes > 0) {
        const double sweeps = st->sweeps > 1 ? (double)st->sweeps : 1.0;
        double cost = 0.0;
        int w;
        for (w = 0; w < ps_opt_stage_windows(st); w++) {
            size_t off, end;
            uint32_t k0;
            double lam, ke;
            window_span(st, w, &off, &end, &k0);
            ke = (double)window_end_step(st, w, (uint32_t)floor(steps + 0.5));
            lam = st->lambda > 0 ? (double)st->lambda : (double)default_lambda(end - off);
            /* a look-ahead window: every PS_SUR_RECAL-th generation runs on */
            cost += (double)st->max_iter * lam *
                    ((ke - (double)k0) + (steps - ke) / (double)PS_SUR_RECAL);
        }
        return sweeps * cost;
    }
    {
        const size_t n = ps_policy_dim(&st->lay);
        const double lam = st->lambda > 0 ? (double)st->lambda : (double)default_lambda(n);
        const double runs = st->restarts > 1 ? (double)st->restarts : 1.0;
        return runs * (double)st->max_iter * lam * steps;
    }
}

void ps_opt_problem_at_dt(const ps_opt_problem *pb, double dt_s, ps_opt_problem *out)
{
    const double duration = (double)pb->n_steps * pb->dt_s;
    *out = *pb;
    out->dt_s = dt_s;
    out->n_steps = (uint32_t)floor(duration / dt_s + 0.5);
}

/* Everything a batch of evaluations needs. */
typedef struct {
    const ps_opt_problem *pb;
    const ps_policy_layout *lay;
    const double *lo, *hi;   /* variable boxes                            */
    size_t n;
    const double *X;         /* count x n normalised points               */
    const ps_opt_snapshot *from; /* NULL, or the state candidates resume from */
    double *F;               /* count values (minimised)                  */
    ps_opt_result *R;        /* count results                             */
    ps_policy *P;            /* count policies                            */
    size_t cap;              /* rows allocated                            */
    double box_penalty_m;
    /* the stage's best */
    ps_opt_stage_result *out;
    double best_f;
    double *best_z;          /* n: the best candidate's normalised point  */
    const ps_opt_stage *st;
    ps_opt_progress_fn progress;
    void *progress_ctx;
    double t0;
    /* a look-ahead window (optimize_stage.h): the surrogate score */
    int sur_on;              /* candidates run to k_e, surrogate scores     */
    int sur_full;            /* this batch runs to the end (calibration)    */
    ps_opt_problem pb_trunc; /* pb ending at k_e                            */
    uint32_t k_e;
    double tail_inc;         /* the incumbent's score gained after k_e      */
    double full_inc;         /* its full score                              */
    long w_n;                /* the window's surrogate check (stage_result) */
    double w_e2, w_s2;
    int sweep, window;       /* where the windowed method is (from 0)       */
    double rate_inc, crank_inc; /* its crank rate and angle at k_e          */
    double coef[2];          /* tail change per rad/s and per rad           */
    double sx[PS_SUR_MAX][2], sy[PS_SUR_MAX];
    size_t ns;
    ps_opt_snapshot *S;      /* cap states at k_e of a calibration batch    */
    double sur_best_f;       /* best surrogate value of the window ...      */
    double *sur_best_z;      /* ... and its point (clipped)                 */
    int sur_have;
} space;

static void to_policy(const space *c, const double *z, ps_policy *pol, double *box_d2)
{
    double v[PS_OPT_MAX_DIM];
    size_t i;
    double d2 = 0.0;
    for (i = 0; i < c->n; i++) {
        double zi = z[i];
        if (zi < 0.0) {
            d2 += zi * zi;
            zi = 0.0;
        } else if (zi > 1.0) {
            d2 += (zi - 1.0) * (zi - 1.0);
            zi = 1.0;
        }
        v[i] = c->lo[i] + zi * (c->hi[i] - c->lo[i]);
    }
    ps_policy_unpack(c->lay, v, pol);
    *box_d2 = d2;
}

/* The surrogate score of a look-ahead run r (to k_e). */
static double surrogate(const space *c, const ps_opt_result *r)
{
    if (r->fail_code != PS_OK) {
        return r->score;
    }
    return r->score + c->tail_inc + c->coef[0] * (r->end_rate_rad_s - c->rate_inc) +
           c->coef[1] * (r->end_crank_rad - c->crank_inc);
}

static void eval_one(void *ctx, size_t k)
{
    const space *c = (const space *)ctx;
    double d2;
    to_policy(c, c->X + k * c->n, &c->P[k], &d2);
    if (c->sur_on && !c->sur_full) {
        (void)ps_opt_evaluate_from(&c->pb_trunc, &c->P[k], c->from, NULL, &c->R[k], NULL);
        c->F[k] = -surrogate(c, &c->R[k]) + c->box_penalty_m * d2;
        return;
    }
    if (c->sur_on) {
        c->S[k].k = c->k_e;
        (void)ps_opt_evaluate_from(c->pb, &c->P[k], c->from, &c->S[k], &c->R[k], NULL);
    } else {
        (void)ps_opt_evaluate_from(c->pb, &c->P[k], c->from, NULL, &c->R[k], NULL);
    }
    c->F[k] = -c->R[k].score + c->box_penalty_m * d2;
}

void ps_opt_lsq2(size_t n, const double (*x)[2], const double *y, double coef[2])
{
    double a11 = 0.0, a12 = 0.0, a22 = 0.0, b1 = 0.0, b2 = 0.0, det, r;
    size_t i;
    coef[0] = coef[1] = 0.0;
    if (n < 3u) {
        return;
    }
    for (i = 0; i < n; i++) {
        a11 += x[i][0] * x[i][0];
        a12 += x[i][0] * x[i][1];
        a22 += x[i][1] * x[i][1];
        b1 += x[i][0] * y[i];
        b2 += x[i][1] * y[i];
    }
    r = 1e-6 * (a11 + a22);
    a11 += r;
    a22 += r;
    det = a11 * a22 - a12 * a12;
    if (!(det > 0.0) || !(det < HUGE_VAL)) {
        return;
    }
    coef[0] = (a22 * b1 - a12 * b2) / det;
    coef[1] = (a11 * b2 - a12 * b1) / det;
    if (!(fabs(coef[0]) < HUGE_VAL) || !(fabs(coef[1]) < HUGE_VAL)) {
        coef[0] = coef[1] = 0.0;
    }
}

/* A calibration batch: its samples, then a new fit. */
static void sur_learn(space *c, size_t count)
{
    const int had_fit = c->ns > 0;
    size_t k;
    for (k = 0; k < count; k++) {
        ps_opt_result rt;
        if (c->R[k].fail_code != PS_OK || c->S[k].k != c->k_e) {
            continue;
        }
        ps_opt_result_at(c->pb, &c->S[k], &rt);
        if (rt.fail_code != PS_OK) {
            continue;
        }
        if (had_fit) { /* the surrogate as it ranked, before this batch */
            const double e = surrogate(c, &rt) - c->R[k].score;
            const double d = c->R[k].score - c->full_inc;
            c->w_n++;
            c->w_e2 += e * e;
            c->w_s2 += d * d;
        }
        if (c->ns < PS_SUR_MAX) {
            c->sx[c->ns][0] = rt.end_rate_rad_s - c->rate_inc;
            c->sx[c->ns][1] = rt.end_crank_rad - c->crank_inc;
            c->sy[c->ns] = c->R[k].score - rt.score - c->tail_inc;
            c->ns++;
        }
    }
    ps_opt_lsq2(c->ns, (const double(*)[2])c->sx, c->sy, c->coef);
}

/* Evaluates count points on the pool and keeps the best (index order).
 * With an interrupt flag (a generation's batch; NULL: none), an interrupt
 * during the batch stops it after the runs under way (ps_pool_run) and
 * drops the whole batch: returns -1, nothing of it counts but its runs
 * (out->evals); the best so far is the previous batches'. Otherwise 0. */
static int eval_batch(space *c, ps_pool *pool, const double *X, size_t count,
                      const volatile sig_atomic_t *interrupt)
{
    size_t k, i, ran;
    c->X = X;
    ran = ps_pool_run(pool, eval_one, c, count, interrupt);
    if (ran < count) {
        c->out->evals += (long)ran;
        return -1;
    }
    if (c->sur_on && c->sur_full) {
        sur_learn(c, count);
    }
    for (k = 0; k < count; k++) {
        if (c->R[k].fail_code != PS_OK) {
            c->out->failed++;
        }
        if (c->sur_on && !c->sur_full) {
            /* a surrogate value: the window's best is confirmed by a full
             * run at its end */
            if (c->F[k] < c->sur_best_f) {
                c->sur_best_f = c->F[k];
                c->sur_have = 1;
                for (i = 0; i < c->n; i++) {
                    const double zi = X[k * c->n + i];
                    c->sur_best_z[i] = zi < 0.0 ? 0.0 : (zi > 1.0 ? 1.0 : zi);
                }
            }
            continue;
        }
        if (-c->R[k].score < c->best_f) {
            c->best_f = -c->R[k].score;
            c->out->best = c->P[k];
            c->out->best_r = c->R[k];
            for (i = 0; i < c->n; i++) { /* as evaluated: clipped into the box */
                const double zi = X[k * c->n + i];
                c->best_z[i] = zi < 0.0 ? 0.0 : (zi > 1.0 ? 1.0 : zi);
            }
        }
    }
    c->out->evals += (long)count;
    return 0;
}

static void space_free(space *c)
{
    free(c->S);
    free(c->sur_best_z);
    free(c->F);
    free(c->R);
    free(c->P);
    free(c->best_z);
}

static int space_init(space *c, const ps_opt_problem *pb, const ps_opt_stage *st,
                      const ps_policy *start, double *lo, double *hi, double *z, size_t cap)
{
    ps_policy s0;
    double v[PS_OPT_MAX_DIM], start_on[6];
    const size_t n = ps_policy_dim(&st->lay);
    size_t i;
    int g;
    memset(c, 0, sizeof *c);
    ps_policy_resample(start, &st->lay, &s0);
    for (g = 0; g < 6; g++) {
        start_on[g] = s0.on_rad[0][g];
    }
    ps_policy_bounds(&st->lay, &pb->base, start_on, lo, hi);
    ps_policy_pack(&s0, v);
    for (i = 0; i < n; i++) {
        z[i] = (v[i] - lo[i]) / (hi[i] - lo[i]);
        z[i] = z[i] < 0.0 ? 0.0 : (z[i] > 1.0 ? 1.0 : z[i]);
    }
    c->pb = pb;
    c->lay = &st->lay;
    c->lo = lo;
    c->hi = hi;
    c->n = n;
    c->cap = cap;
    c->box_penalty_m = st->box_penalty_m;
    c->F = (double *)malloc(cap * sizeof(double));
    c->R = (ps_opt_result *)malloc(cap * sizeof(ps_opt_result));
    c->P = (ps_policy *)malloc(cap * sizeof(ps_policy));
    c->best_z = (double *)malloc(n * sizeof(double));
    c->best_f = HUGE_VAL;
    if (st->window_nodes > 0 && st->lookahead_s > 0.0) {
        c->S = (ps_opt_snapshot *)malloc(cap * sizeof(ps_opt_snapshot));
        c->sur_best_z = (double *)malloc(n * sizeof(double));
        if (c->S == NULL || c->sur_best_z == NULL) {
            space_free(c);
            return -1;
        }
    }
    if (c->F == NULL || c->R == NULL || c->P == NULL || c->best_z == NULL) {
        space_free(c);
        return -1;
    }
    return 0;
}

/* The start point: the first incumbent. */
static void eval_start(space *c, ps_pool *pool, const double *z)
{
    (void)eval_batch(c, pool, z, 1, NULL);
    c->out->start_score = c->R[0].score;
}

/* Generations of a CMA-ES run until it stops or *interrupt: the candidates
 * Xw (es->n variables) are evaluated as they are (base == NULL) or
 * embedded at [off, off + es->n) in the full point base (rows of X). */
static void run_generations(space *c, const ps_opt_stage *st, ps_pool *pool, ps_cmaes *es,
                            const double *base, size_t off, double *Xw, double *X,
                            const volatile sig_atomic_t *interrupt)
{
    const long offset = c->out->iters;
    size_t k;
    while (ps_cmaes_stop(es) == PS_CMAES_RUNNING) {
        if (interrupt != NULL && *interrupt) {
            c->out->stop = -1;
            break;
        }
        ps_cmaes_ask(es, Xw);
        c->sur_full = es->gen % PS_SUR_RECAL == 0;
        if (base != NULL) {
            for (k = 0; k < es->lambda; k++) {
                memcpy(X + k * c->n, base, c->n * sizeof(double));
                memcpy(X + k * c->n + off, Xw + k * es->n, es->n * sizeof(double));
            }
        }
        if (eval_batch(c, pool, base != NULL ? X : Xw, es->lambda, interrupt) != 0) {
            c->out->stop = -1; /* the generation is dropped, not told */
            break;
        }
        ps_cmaes_tell(es, Xw, c->F);
        if (c->progress != NULL) {
            c->progress(c->progress_ctx, st, offset + es->gen, &c->out->best_r,
                        ps_opt_now_s() - c->t0);
        }
    }
    if (c->out->stop != -1) {
        c->out->stop = ps_cmaes_stop(es);
        c->out->stop_name = ps_cmaes_stop_name(c->out->stop);
    }
    c->out->iters = offset + es->gen;
}

static void cmaes_opts(const ps_opt_stage *st, uint64_t seed, ps_cmaes_opts *o)
{
    memset(o, 0, sizeof *o);
    o->lambda = st->lambda;
    o->max_gen = st->max_iter;
    o->tolfun = st->tol_m;
    o->tolx = 1e-7;
    o->seed = seed;
    o->diagonal = st->diagonal;
}

static int run_cmaes_once(space *c, const ps_opt_stage *st, ps_pool *pool, const double *z,
                          const volatile sig_atomic_t *interrupt, int restart)
{
    ps_cmaes es;
    ps_cmaes_opts o;
    double *X;
    cmaes_opts(st, st->seed + (uint64_t)restart, &o);
    if (ps_cmaes_init(&es, c->n, z, st->sigma0, NULL, &o) != 0 || es.lambda > c->cap) {
        return -1;
    }
    X = (double *)malloc(es.lambda * c->n * sizeof(double));
    if (X == NULL) {
        ps_cmaes_free(&es);
        return -1;
    }
    run_generations(c, st, pool, &es, NULL, 0, X, NULL, interrupt);
    free(X);
    ps_cmaes_free(&es);
    return 0;
}

static int run_cmaes(space *c, const ps_opt_stage *st, ps_pool *pool, const double *z,
                     const volatile sig_atomic_t *interrupt)
{
    const int runs = st->restarts > 1 ? st->restarts : 1;
    int r;
    for (r = 0; r < runs && c->out->stop != -1; r++) {
        if (run_cmaes_once(c, st, pool, z, interrupt, r) != 0) {
            return -1;
        }
    }
    return 0;
}

/* A look-ahead window (st->lookahead_s > 0, not the last window): the
 * incumbent (base) runs from the window's state to the end, keeping its
 * state at k_e; its tail is what the surrogate adds to a candidate's score
 * at k_e. Off (every candidate runs to the end) when the window reaches
 * the end or the incumbent's run fails. */
static void sur_begin(space *c, const ps_opt_stage *st, int w, const double *base)
{
    ps_opt_snapshot at;
    ps_opt_result full, part;
    ps_policy inc;
    double d2;
    c->sur_on = 0;
    if (c->S == NULL) {
        return;
    }
    c->k_e = window_end_step(st, w, c->pb->n_steps);
    if (c->k_e >= c->pb->n_steps || (c->from != NULL && c->k_e <= c->from->k)) {
        return;
    }
    to_policy(c, base, &inc, &d2);
    at.k = c->k_e;
    (void)ps_opt_evaluate_from(c->pb, &inc, c->from, &at, &full, NULL);
    c->out->evals++;
    if (full.fail_code != PS_OK || at.k != c->k_e) {
        return;
    }
    ps_opt_result_at(c->pb, &at, &part);
    if (part.fail_code != PS_OK) {
        return;
    }
    c->pb_trunc = *c->pb;
    c->pb_trunc.n_steps = c->k_e;
    c->tail_inc = full.score - part.score;
    c->full_inc = full.score;
    c->w_n = 0;
    c->w_e2 = c->w_s2 = 0.0;
    c->rate_inc = part.end_rate_rad_s;
    c->crank_inc = part.end_crank_rad;
    c->coef[0] = c->coef[1] = 0.0;
    c->ns = 0;
    c->sur_best_f = HUGE_VAL;
    c->sur_have = 0;
    c->sur_on = 1;
}

/* The end of a look-ahead window: the best candidate by the surrogate and
 * the strategy's final mean run to the end; the stage's best takes them if
 * they are better (eval_batch). */
static void sur_end(space *c, ps_pool *pool, const ps_cmaes *es, const double *base, size_t off,
                    double *X)
{
    size_t i, count = 0;
    if (!c->sur_on) {
        return;
    }
    c->sur_on = 0;
    if (c->w_n > 0) {
        ps_opt_stage_result *o = c->out;
        const double ratio = c->w_s2 > 0.0 ? sqrt(c->w_e2 / c->w_s2) : HUGE_VAL;
        if (o->sur_windows == 0 || ratio > o->sur_worst) {
            o->sur_worst = ratio;
            o->sur_worst_sweep = c->sweep + 1;
            o->sur_worst_window = c->window + 1;
        }
        o->sur_windows++;
        o->sur_n += c->w_n;
        o->sur_e2 += c->w_e2;
        o->sur_s2 += c->w_s2;
    }
    if (c->sur_have) {
        memcpy(X, c->sur_best_z, c->n * sizeof(double));
        count++;
    }
    memcpy(X + count * c->n, base, c->n * sizeof(double));
    for (i = 0; i < es->n; i++) {
        const double zi = es->mean[i];
        X[count * c->n + off + i] = zi < 0.0 ? 0.0 : (zi > 1.0 ? 1.0 : zi);
    }
    count++;
    (void)eval_batch(c, pool, X, count, NULL);
}

/* The windowed method (optimize_stage.h), from the incumbent (the start). */
static int run_windows(space *c, const ps_opt_stage *st, ps_pool *pool,
                       const volatile sig_atomic_t *interrupt)
{
    const int sweeps = st->sweeps > 1 ? st->sweeps : 1, n_win = ps_opt_stage_windows(st);
    ps_opt_snapshot *snap = (ps_opt_snapshot *)malloc(sizeof *snap);
    double *base = (double *)malloc(c->n * sizeof(double));
    double *X = (double *)malloc(c->cap * c->n * sizeof(double));
    double *Xw = (double *)malloc(c->cap * c->n * sizeof(double));
    int sw, w, rc = 0;
    if (snap == NULL || base == NULL || X == NULL || Xw == NULL) {
        rc = -1;
        goto done;
    }
    for (sw = 0; sw < sweeps && c->out->stop != -1 && rc == 0; sw++) {
        const double before = -c->best_f; /* the score at the sweep's start */
        for (w = 0; w < n_win && c->out->stop != -1; w++) {
            ps_cmaes es;
            ps_cmaes_opts o;
            size_t off, end, m;
            uint32_t k0;
            window_span(st, w, &off, &end, &k0); /* the stage's problem runs at st->dt_s */
            m = end - off;
            /* the state where the window's influence starts, from the incumbent */
            memcpy(base, c->best_z, c->n * sizeof(double));
            c->from = NULL;
            if (k0 > 0u) {
                ps_policy inc;
                double d2;
                to_policy(c, base, &inc, &d2);
                snap->k = k0;
                (void)ps_opt_evaluate_from(c->pb, &inc, NULL, snap, NULL, NULL);
                c->out->evals++;
                if (snap->k == k0) {
                    c->from = snap;
                }
            }
            c->sweep = sw;
            c->window = w;
            sur_begin(c, st, w, base);
            cmaes_opts(st, st->seed + 1000u * (uint64_t)sw + (uint64_t)w, &o);
            if (ps_cmaes_init(&es, m, base + off, st->sigma0, NULL, &o) != 0 ||
                es.lambda > c->cap) {
                c->sur_on = 0;
                rc = -1;
                break;
            }
            run_generations(c, st, pool, &es, base, off, Xw, X, interrupt);
            sur_end(c, pool, &es, base, off, X);
            ps_cmaes_free(&es);
        }
        if (st->sweep_gain_min > 0.0 && c->out->stop != -1 && sw + 1 < sweeps &&
            -c->best_f - before < st->sweep_gain_min * fabs(before)) {
            c->out->stop_name = "sweepgain";
            break;
        }
    }
done:
    c->from = NULL;
    free(snap);
    free(base);
    free(X);
    free(Xw);
    return rc;
}

typedef struct {
    space *c;
    ps_pool *pool;
} lbfgs_ctx;

static void lbfgs_batch(void *ctx, const double *Z, size_t count, double *F)
{
    lbfgs_ctx *l = (lbfgs_ctx *)ctx;
    size_t done = 0;
    while (done < count) { /* the space holds cap rows at a time */
        const size_t m = count - done < l->c->cap ? count - done : l->c->cap;
        (void)eval_batch(l->c, l->pool, Z + done * l->c->n, m, NULL);
        memcpy(F + done, l->c->F, m * sizeof(double));
        done += m;
    }
}

typedef struct {
    space *c;
} lbfgs_prog;

static void lbfgs_progress(void *ctx, long iter, double f, double elapsed_s)
{
    const space *c = ((lbfgs_prog *)ctx)->c;
    (void)f;
    (void)elapsed_s;
    if (c->progress != NULL) {
        c->progress(c->progress_ctx, c->st, iter, &c->out->best_r, ps_opt_now_s() - c->t0);
    }
}

static int run_lbfgs(space *c, const ps_opt_stage *st, ps_pool *pool, double *z,
                     const volatile sig_atomic_t *interrupt)
{
    ps_lbfgs_opts o;
    ps_lbfgs_result r;
    lbfgs_ctx l;
    lbfgs_prog pg;
    memset(&o, 0, sizeof o);
    o.max_iter = st->max_iter;
    o.memory = 10;
    o.fd_step = st->fd_step > 0.0 ? st->fd_step : 1e-5;
    o.ftol = st->tol_m;
    o.ls_batch = PS_OPT_LS_BATCH; /* never the pool's size: see optimize_stage.h */
    l.c = c;
    l.pool = pool;
    pg.c = c;
    if (ps_lbfgs_minimize(c->n, z, &o, lbfgs_batch, &l, interrupt, lbfgs_progress, &pg, &r) !=
        0) {
        return -1;
    }
    c->out->iters = r.iters;
    c->out->stop = r.stop == PS_LBFGS_STOP_INTERRUPT ? -1 : r.stop;
    c->out->stop_name = ps_lbfgs_stop_name(r.stop);
    return 0;
}

int ps_opt_run_stage(const ps_opt_problem *pb0, const ps_opt_stage *st, const ps_policy *start,
                     ps_pool *pool, const volatile sig_atomic_t *interrupt, ps_opt_progress_fn progress,
                     void *progress_ctx, ps_opt_stage_result *out)
{
    ps_opt_problem pb;
    space c;
    double lo[PS_OPT_MAX_DIM], hi[PS_OPT_MAX_DIM], z[PS_OPT_MAX_DIM];
    const size_t n = ps_policy_dim(&st->lay);
    size_t cap;
    int rc;

    memset(out, 0, sizeof *out);
    if (n > PS_OPT_MAX_DIM) {
        return -1;
    }
    ps_opt_problem_at_dt(pb0, st->dt_s, &pb);
    if (st->penalty_scale > 0.0) {
        pb.penalty_m *= st->penalty_scale;
        pb.penalty1_m *= st->penalty_scale;
    }
    cap = st->method == PS_OPT_CMAES ? default_lambda(n) : n;
    if (st->lambda > cap) {
        cap = st->lambda;
    }
    if (cap < 8u) {
        cap = 8u;
    }
    if (space_init(&c, &pb, st, start, lo, hi, z, cap) != 0) {
        return -1;
    }
    c.out = out;
    c.st = st;
    c.progress = progress;
    c.progress_ctx = progress_ctx;
    c.t0 = ps_opt_now_s();
    eval_start(&c, pool, z);
    if (st->method == PS_OPT_CMAES && st->window_nodes > 0) {
        rc = run_windows(&c, st, pool, interrupt);
    } else {
        rc = st->method == PS_OPT_CMAES ? run_cmaes(&c, st, pool, z, interrupt)
                                        : run_lbfgs(&c, st, pool, z, interrupt);
    }
    if (out->stop == -1) {
        out->stop_name = "interrupted";
    }
    space_free(&c);
    out->elapsed_s = ps_opt_now_s() - c.t0;
    return rc;
}
