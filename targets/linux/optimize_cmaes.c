/*
 * optimize_cmaes.c - the (mu/mu_w, lambda)-CMA-ES (contract and references
 * in optimize_cmaes.h). Equation numbers refer to Hansen's tutorial,
 * arXiv:1604.00772.
 */
#include "optimize_cmaes.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

static double *alloc_d(size_t count)
{
    return (double *)calloc(count, sizeof(double));
}

void ps_cmaes_free(ps_cmaes *es)
{
    free(es->w);
    free(es->wc);
    free(es->mean);
    free(es->mean_old);
    free(es->pc);
    free(es->ps);
    free(es->C);
    free(es->B);
    free(es->D);
    free(es->tmp);
    free(es->tmp2);
    free(es->order);
    free(es->hist);
    free(es->best_x);
    memset(es, 0, sizeof *es);
}

int ps_cmaes_init(ps_cmaes *es, size_t n, const double *x0, double sigma0, const double *stds,
                  const ps_cmaes_opts *opts)
{
    size_t i, lambda, mu;
    double nd, sw = 0.0, sw2 = 0.0;
    memset(es, 0, sizeof *es);
    if (n == 0 || x0 == NULL || opts == NULL || !(sigma0 > 0.0) || !isfinite(sigma0) ||
        opts->lambda == 1 || opts->max_gen <= 0) {
        return -1;
    }
    nd = (double)n;
    lambda = opts->lambda != 0 ? opts->lambda : 4u + (size_t)floor(3.0 * log(nd));
    mu = lambda / 2u;
    es->n = n;
    es->lambda = lambda;
    es->mu = mu;
    es->opts = *opts;
    es->opts.lambda = lambda;
    es->hist_cap = 10u + (size_t)ceil(30.0 * nd / (double)lambda);
    es->w = alloc_d(lambda);
    es->wc = alloc_d(lambda);
    es->mean = alloc_d(n);
    es->mean_old = alloc_d(n);
    es->pc = alloc_d(n);
    es->ps = alloc_d(n);
    es->C = alloc_d(opts->diagonal ? n : n * n);
    es->B = opts->diagonal ? NULL : alloc_d(n * n);
    es->D = alloc_d(n);
    es->tmp = alloc_d(n);
    es->tmp2 = alloc_d(n);
    es->order = (size_t *)calloc(lambda, sizeof(size_t));
    es->hist = alloc_d(es->hist_cap);
    es->best_x = alloc_d(n);
    if (es->w == NULL || es->wc == NULL || es->mean == NULL || es->mean_old == NULL || es->pc == NULL ||
        es->ps == NULL || es->C == NULL || (es->B == NULL && !opts->diagonal) || es->D == NULL ||
        es->tmp == NULL ||
        es->tmp2 == NULL || es->order == NULL || es->hist == NULL || es->best_x == NULL) {
        ps_cmaes_free(es);
        return -1;
    }
    /* weights (eqs. 49-53): the mu best get positive weights summing to 1
     * (recombination); the rest negative ones ("active" CMA-ES: the
     * covariance is also shrunk along unsuccessful steps), scaled below */
    for (i = 0; i < lambda; i++) {
        es->w[i] = log(((double)lambda + 1.0) / 2.0) - log1p((double)i);
    }
    for (i = 0; i < mu; i++) {
        sw += es->w[i];
    }
    for (i = 0; i < mu; i++) {
        es->w[i] /= sw;
        sw2 += es->w[i] * es->w[i];
    }
    es->mueff = 1.0 / sw2;
    /* step-size control (eq. 55) */
    es->cs = (es->mueff + 2.0) / (nd + es->mueff + 5.0);
    es->ds = 1.0 + 2.0 * fmax(0.0, sqrt((es->mueff - 1.0) / (nd + 1.0)) - 1.0) + es->cs;
    /* covariance matrix adaptation (eqs. 56-58) */
    es->cc = (4.0 + es->mueff / nd) / (nd + 4.0 + 2.0 * es->mueff / nd);
    es->c1 = 2.0 / ((nd + 1.3) * (nd + 1.3) + es->mueff);
    es->cmu = fmin(1.0 - es->c1, 2.0 * (es->mueff - 2.0 + 1.0 / es->mueff) /
                                     ((nd + 2.0) * (nd + 2.0) + es->mueff));
    if (opts->diagonal) { /* sep-CMA-ES: n variances learn (n + 2) / 3 faster */
        es->c1 = fmin(1.0, es->c1 * (nd + 2.0) / 3.0);
        es->cmu = fmin(1.0 - es->c1, es->cmu * (nd + 2.0) / 3.0);
    }
    {
        double sn = 0.0, sn2 = 0.0;
        for (i = mu; i < lambda; i++) {
            sn += es->w[i];
            sn2 += es->w[i] * es->w[i];
        }
        for (i = 0; i < mu; i++) {
            es->wc[i] = es->w[i];
        }
        if (lambda > mu && sn < 0.0) {
            const double mueff_neg = sn * sn / sn2;
            const double a_mu = 1.0 + es->c1 / es->cmu;
            const double a_eff = 1.0 + 2.0 * mueff_neg / (es->mueff + 2.0);
            const double a_pd = (1.0 - es->c1 - es->cmu) / (nd * es->cmu);
            const double scale = fmin(a_mu, fmin(a_eff, a_pd)) / -sn;
            for (i = mu; i < lambda; i++) {
                es->wc[i] = es->w[i] * scale; /* negative */
            }
        }
        es->wc_sum = 0.0;
        for (i = 0; i < lambda; i++) {
            es->wc_sum += es->wc[i];
        }
    }
    es->chin = sqrt(nd) * (1.0 - 1.0 / (4.0 * nd) + 1.0 / (21.0 * nd * nd));
    es->sigma = sigma0;
    for (i = 0; i < n; i++) {
        const double s = stds != NULL ? stds[i] : 1.0;
        es->mean[i] = x0[i];
        es->D[i] = s;
        if (opts->diagonal) {
            es->C[i] = s * s;
        } else {
            es->B[i * n + i] = 1.0;
            es->C[i * n + i] = s * s;
        }
    }
    es->best_f = HUGE_VAL;
    memcpy(es->best_x, x0, n * sizeof(double));
    ps_rng_seed(&es->rng, opts->seed);
    es->stop = PS_CMAES_RUNNING;
    return 0;
}

void ps_cmaes_ask(ps_cmaes *es, double *X)
{
    const size_t n = es->n;
    size_t k, i, j;
    for (k = 0; k < es->lambda; k++) {
        double *x = X + k * n;
        for (i = 0; i < n; i++) {
            es->tmp[i] = es->D[i] * ps_rng_normal(&es->rng);
        }
        if (es->B == NULL) { /* diagonal */
            for (i = 0; i < n; i++) {
                x[i] = es->mean[i] + es->sigma * es->tmp[i];
            }
            continue;
        }
        for (i = 0; i < n; i++) {
            double y = 0.0;
            for (j = 0; j < n; j++) {
                y += es->B[i * n + j] * es->tmp[j];
            }
            x[i] = es->mean[i] + es->sigma * y;
        }
    }
}

/* Value used for ranking: NaN ranks last. */
static double rank_value(double f)
{
    return isnan(f) ? HUGE_VAL : f;
}

/* Insertion sort of the indices by value, ties by index (lambda is small). */
static void sort_order(size_t lambda, const double *f, size_t *order)
{
    size_t i;
    for (i = 0; i < lambda; i++) {
        order[i] = i;
    }
    for (i = 1; i < lambda; i++) {
        const size_t cur = order[i];
        const double fc = rank_value(f[cur]);
        size_t j = i;
        while (j > 0) {
            const size_t prev = order[j - 1];
            const double fp = rank_value(f[prev]);
            if (fp > fc || (fp == fc && prev > cur)) {
                order[j] = prev;
                j--;
            } else {
                break;
            }
        }
        order[j] = cur;
    }
}

static void update_eigen(ps_cmaes *es)
{
    const size_t n = es->n;
    size_t i, j;
    double *A = (double *)malloc((2 * n * n + 2 * n) * sizeof(double));
    double *V, *ev, *work;
    if (A == NULL) {
        return; /* keep the old decomposition */
    }
    V = A + n * n;
    ev = V + n * n;
    work = ev + n;
    for (i = 0; i < n; i++) {
        for (j = 0; j <= i; j++) {
            const double v = 0.5 * (es->C[i * n + j] + es->C[j * n + i]);
            es->C[i * n + j] = v;
            es->C[j * n + i] = v;
            A[i * n + j] = v;
            A[j * n + i] = v;
        }
    }
    if (ps_eig_sym(n, A, V, ev, work) >= 0) {
        memcpy(es->B, V, n * n * sizeof(double));
        for (i = 0; i < n; i++) {
            es->D[i] = sqrt(fmax(ev[i], 1e-300));
        }
    } /* else: keep the old decomposition */
    free(A);
    es->eigen_gen = es->gen;
}

/* out = C^(-1/2) v = B diag(1/D) B^T v */
static void invsqrt_c(const ps_cmaes *es, const double *v, double *out, double *scratch)
{
    const size_t n = es->n;
    size_t i, j;
    if (es->B == NULL) { /* diagonal */
        for (i = 0; i < n; i++) {
            out[i] = v[i] / es->D[i];
        }
        return;
    }
    for (j = 0; j < n; j++) {
        double s = 0.0;
        for (i = 0; i < n; i++) {
            s += es->B[i * n + j] * v[i];
        }
        scratch[j] = s / es->D[j];
    }
    for (i = 0; i < n; i++) {
        double s = 0.0;
        for (j = 0; j < n; j++) {
            s += es->B[i * n + j] * scratch[j];
        }
        out[i] = s;
    }
}

static void check_stop(ps_cmaes *es)
{
    const size_t n = es->n;
    size_t i;
    double hmin = HUGE_VAL, hmax = -HUGE_VAL, dmin = HUGE_VAL, dmax = 0.0;
    int tolx = 1, noeffect = 1;
    if (es->gen >= es->opts.max_gen) {
        es->stop = PS_CMAES_STOP_MAXGEN;
        return;
    }
    if (es->hist_len >= es->hist_cap) {
        for (i = 0; i < es->hist_len; i++) {
            hmin = fmin(hmin, es->hist[i]);
            hmax = fmax(hmax, es->hist[i]);
        }
        hmin = fmin(hmin, es->last_min);
        hmax = fmax(hmax, es->last_max);
        if (hmax - hmin < es->opts.tolfun) {
            es->stop = PS_CMAES_STOP_TOLFUN;
            return;
        }
    }
    for (i = 0; i < n; i++) {
        const double sd = es->sigma * sqrt(es->C[es->B == NULL ? i : i * n + i]);
        if (sd >= es->opts.tolx || es->sigma * fabs(es->pc[i]) >= es->opts.tolx) {
            tolx = 0;
        }
        if (es->mean[i] + 0.2 * sd != es->mean[i]) {
            noeffect = 0;
        }
        dmin = fmin(dmin, es->D[i]);
        dmax = fmax(dmax, es->D[i]);
    }
    if (tolx) {
        es->stop = PS_CMAES_STOP_TOLX;
    } else if (noeffect) {
        es->stop = PS_CMAES_STOP_NOEFFECT;
    } else if (dmax * dmax > 1e14 * dmin * dmin) {
        es->stop = PS_CMAES_STOP_COND;
    }
}

void ps_cmaes_tell(ps_cmaes *es, const double *X, const double *f)
{
    const size_t n = es->n, mu = es->mu;
    size_t i, k;
    double psn = 0.0, hsig_lim, hsig, c1a;
    double *yw = es->tmp, *scratch = es->tmp2;

    sort_order(es->lambda, f, es->order);
    es->last_min = rank_value(f[es->order[0]]);
    es->last_max = rank_value(f[es->order[es->lambda - 1]]);
    if (rank_value(f[es->order[0]]) < es->best_f) {
        es->best_f = f[es->order[0]];
        memcpy(es->best_x, X + es->order[0] * n, n * sizeof(double));
    }
    /* history of the generations' best values (a ring, oldest overwritten) */
    if (es->hist_len < es->hist_cap) {
        es->hist[es->hist_len++] = es->last_min;
    } else {
        memmove(es->hist, es->hist + 1, (es->hist_cap - 1) * sizeof(double));
        es->hist[es->hist_cap - 1] = es->last_min;
    }

    /* recombination (eq. 42) */
    memcpy(es->mean_old, es->mean, n * sizeof(double));
    for (i = 0; i < n; i++) {
        double m = 0.0;
        for (k = 0; k < mu; k++) {
            m += es->w[k] * X[es->order[k] * n + i];
        }
        es->mean[i] = m;
    }
    for (i = 0; i < n; i++) {
        yw[i] = (es->mean[i] - es->mean_old[i]) / es->sigma;
    }
    /* step-size path (eq. 43); scratch doubles as the C^-1/2 work buffer,
     * so the result goes to a local copy first */
    {
        double *cy = (double *)malloc(n * sizeof(double));
        if (cy == NULL) {
            es->stop = PS_CMAES_STOP_NOEFFECT;
            return;
        }
        invsqrt_c(es, yw, cy, scratch);
        for (i = 0; i < n; i++) {
            es->ps[i] = (1.0 - es->cs) * es->ps[i] +
                        sqrt(es->cs * (2.0 - es->cs) * es->mueff) * cy[i];
            psn += es->ps[i] * es->ps[i];
        }
        free(cy);
    }
    psn = sqrt(psn);
    hsig_lim = (1.4 + 2.0 / ((double)n + 1.0)) * es->chin *
               sqrt(1.0 - pow(1.0 - es->cs, 2.0 * ((double)es->gen + 1.0)));
    hsig = psn < hsig_lim ? 1.0 : 0.0;
    /* covariance path (eq. 45) */
    for (i = 0; i < n; i++) {
        es->pc[i] = (1.0 - es->cc) * es->pc[i] +
                    hsig * sqrt(es->cc * (2.0 - es->cc) * es->mueff) * yw[i];
    }
    /* covariance matrix (eq. 47 with the h_sigma correction and the active
     * weights: a negative weight's step y is rescaled by n / |C^-1/2 y|^2) */
    c1a = es->c1 * (1.0 - (1.0 - hsig * hsig) * es->cc * (2.0 - es->cc));
    {
        const size_t lambda = es->lambda;
        double *wk = (double *)malloc(lambda * sizeof(double));
        double *y = (double *)malloc(n * sizeof(double));
        double *cy = (double *)malloc(n * sizeof(double));
        if (wk == NULL || y == NULL || cy == NULL) {
            free(wk);
            free(y);
            free(cy);
            es->stop = PS_CMAES_STOP_NOEFFECT;
            return;
        }
        for (k = 0; k < lambda; k++) {
            wk[k] = es->wc[k];
            if (wk[k] < 0.0) {
                const double *x = X + es->order[k] * n;
                double q = 0.0;
                for (i = 0; i < n; i++) {
                    y[i] = (x[i] - es->mean_old[i]) / es->sigma;
                }
                invsqrt_c(es, y, cy, scratch);
                for (i = 0; i < n; i++) {
                    q += cy[i] * cy[i];
                }
                wk[k] = q > 0.0 ? wk[k] * (double)n / q : 0.0;
            }
        }
        for (i = 0; i < n; i++) {
            size_t j;
            if (es->B == NULL) { /* diagonal: the variances only */
                double rmu = 0.0;
                for (k = 0; k < lambda; k++) {
                    const double d = X[es->order[k] * n + i] - es->mean_old[i];
                    rmu += wk[k] * d * d;
                }
                rmu /= es->sigma * es->sigma;
                es->C[i] = (1.0 - c1a - es->cmu * es->wc_sum) * es->C[i] +
                           es->c1 * es->pc[i] * es->pc[i] + es->cmu * rmu;
                es->D[i] = sqrt(fmax(es->C[i], 1e-300));
                continue;
            }
            for (j = 0; j <= i; j++) {
                double rmu = 0.0;
                for (k = 0; k < lambda; k++) {
                    const double *x = X + es->order[k] * n;
                    rmu += wk[k] * (x[i] - es->mean_old[i]) * (x[j] - es->mean_old[j]);
                }
                rmu /= es->sigma * es->sigma;
                es->C[i * n + j] = (1.0 - c1a - es->cmu * es->wc_sum) * es->C[i * n + j] +
                                   es->c1 * es->pc[i] * es->pc[j] + es->cmu * rmu;
                es->C[j * n + i] = es->C[i * n + j];
            }
        }
        free(wk);
        free(y);
        free(cy);
    }
    /* step size (eq. 44) */
    es->sigma *= exp((es->cs / es->ds) * (psn / es->chin - 1.0));
    es->gen++;
    if (es->B != NULL && (double)(es->gen - es->eigen_gen) >=
        fmax(1.0, floor(1.0 / (10.0 * (double)n * (es->c1 + es->cmu))))) {
        update_eigen(es);
    }
    check_stop(es);
}

int ps_cmaes_stop(const ps_cmaes *es)
{
    return es->stop;
}

const char *ps_cmaes_stop_name(int reason)
{
    switch (reason) {
    case PS_CMAES_RUNNING:
        return "running";
    case PS_CMAES_STOP_MAXGEN:
        return "maxgen";
    case PS_CMAES_STOP_TOLFUN:
        return "tolfun";
    case PS_CMAES_STOP_TOLX:
        return "tolx";
    case PS_CMAES_STOP_COND:
        return "condition";
    case PS_CMAES_STOP_NOEFFECT:
        return "noeffect";
    default:
        return "unknown";
    }
}

double ps_cmaes_repair(size_t n, const double *x, const double *lo, const double *hi, double *xr)
{
    size_t i;
    double d2 = 0.0;
    for (i = 0; i < n; i++) {
        double v = x[i];
        if (v < lo[i]) {
            v = lo[i];
        } else if (v > hi[i]) {
            v = hi[i];
        }
        xr[i] = v;
        if (hi[i] > lo[i]) {
            const double d = (x[i] - v) / (hi[i] - lo[i]);
            d2 += d * d;
        }
    }
    return d2;
}
