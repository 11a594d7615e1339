/*
 * optimize_lbfgs.c - projected L-BFGS with finite-difference gradients on
 * the unit box (contract and references in optimize_lbfgs.h).
 */
#include "optimize_lbfgs.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

typedef struct {
    size_t n;
    int m, count, head;      /* ring of the last pairs                 */
    double *s, *y, *rho;     /* m x n, m x n, m                         */
} memory;

static double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static double clip01(double v)
{
    return v < 0.0 ? 0.0 : (v > 1.0 ? 1.0 : v);
}

static double dot(size_t n, const double *a, const double *b)
{
    double s = 0.0;
    size_t i;
    for (i = 0; i < n; i++) {
        s += a[i] * b[i];
    }
    return s;
}

/* Gradient of f at z (value fz) by forward differences; points at the
 * upper bound step backwards. Uses the batch buffer Z (n x n). */
static void gradient(size_t n, const double *z, double fz, double h, ps_lbfgs_batch_fn f,
                     void *ctx, double *Z, double *F, double *g)
{
    size_t i;
    for (i = 0; i < n; i++) {
        double *row = Z + i * n;
        memcpy(row, z, n * sizeof(double));
        row[i] = z[i] + h <= 1.0 ? z[i] + h : z[i] - h;
    }
    f(ctx, Z, n, F);
    for (i = 0; i < n; i++) {
        const double step = Z[i * n + i] - z[i];
        g[i] = (F[i] - fz) / step;
    }
}

/* Variables held at a bound: the gradient pushes them out of the box. */
static void active_set(size_t n, const double *z, const double *g, unsigned char *act)
{
    size_t i;
    for (i = 0; i < n; i++) {
        act[i] = (unsigned char)((z[i] <= 0.0 && g[i] > 0.0) || (z[i] >= 1.0 && g[i] < 0.0));
    }
}

/* d = -H g on the free variables (two-loop recursion), 0 on the active. */
static void direction(const memory *mem, const double *g, const unsigned char *act, double *d,
                      double *alpha)
{
    const size_t n = mem->n;
    size_t i;
    int j, k;
    double gamma = 1.0;
    for (i = 0; i < n; i++) {
        d[i] = act[i] ? 0.0 : -g[i];
    }
    for (j = 0; j < mem->count; j++) { /* newest first */
        const int idx = (mem->head - 1 - j + mem->m) % mem->m;
        const double *s = mem->s + (size_t)idx * n, *y = mem->y + (size_t)idx * n;
        double a = 0.0;
        for (i = 0; i < n; i++) {
            if (!act[i]) {
                a += s[i] * d[i];
            }
        }
        a *= mem->rho[idx];
        alpha[j] = a;
        for (i = 0; i < n; i++) {
            if (!act[i]) {
                d[i] -= a * y[i];
            }
        }
    }
    if (mem->count > 0) {
        const int idx = (mem->head - 1 + mem->m) % mem->m;
        const double *s = mem->s + (size_t)idx * n, *y = mem->y + (size_t)idx * n;
        gamma = dot(n, s, y) / dot(n, y, y);
    }
    for (i = 0; i < n; i++) {
        d[i] *= gamma;
    }
    for (k = mem->count - 1; k >= 0; k--) { /* oldest first */
        const int idx = (mem->head - 1 - k + mem->m) % mem->m;
        const double *s = mem->s + (size_t)idx * n, *y = mem->y + (size_t)idx * n;
        double b = 0.0;
        for (i = 0; i < n; i++) {
            if (!act[i]) {
                b += y[i] * d[i];
            }
        }
        b *= mem->rho[idx];
        for (i = 0; i < n; i++) {
            if (!act[i]) {
                d[i] += s[i] * (alpha[k] - b);
            }
        }
    }
}

static void remember(memory *mem, const double *s, const double *y)
{
    const size_t n = mem->n;
    const double sy = dot(n, s, y);
    if (!(sy > 1e-12 * sqrt(dot(n, s, s) * dot(n, y, y)))) {
        return;
    }
    memcpy(mem->s + (size_t)mem->head * n, s, n * sizeof(double));
    memcpy(mem->y + (size_t)mem->head * n, y, n * sizeof(double));
    mem->rho[mem->head] = 1.0 / sy;
    mem->head = (mem->head + 1) % mem->m;
    if (mem->count < mem->m) {
        mem->count++;
    }
}

/* Projected backtracking: tries step lengths a0 * 3^-j in batches; returns
 * the index of the accepted trial (its point in Z row, value in F) or -1. */
static int line_search(size_t n, const double *z, double fz, const double *g, const double *d,
                       double a0, int batch, ps_lbfgs_batch_fn f, void *ctx, double *Z,
                       double *F, long *evals)
{
    double a = a0;
    int round, k;
    for (round = 0; round < 12; round += batch) {
        int best = -1;
        for (k = 0; k < batch; k++) {
            double *row = Z + (size_t)k * n;
            size_t i;
            for (i = 0; i < n; i++) {
                row[i] = clip01(z[i] + a * d[i]);
            }
            a /= 3.0;
        }
        f(ctx, Z, (size_t)batch, F);
        *evals += batch;
        for (k = 0; k < batch; k++) {
            const double *row = Z + (size_t)k * n;
            double decrease = 0.0;
            size_t i;
            for (i = 0; i < n; i++) {
                decrease += g[i] * (row[i] - z[i]);
            }
            if (F[k] <= fz + 1e-4 * decrease && F[k] < fz && (best < 0 || F[k] < F[best])) {
                best = k;
            }
        }
        if (best >= 0) {
            return best;
        }
    }
    return -1;
}

const char *ps_lbfgs_stop_name(int stop)
{
    switch (stop) {
    case PS_LBFGS_STOP_MAXITER:
        return "maxiter";
    case PS_LBFGS_STOP_FTOL:
        return "ftol";
    case PS_LBFGS_STOP_NOSTEP:
        return "nostep";
    case PS_LBFGS_STOP_INTERRUPT:
        return "interrupted";
    default:
        return "running";
    }
}

int ps_lbfgs_minimize(size_t n, double *z, const ps_lbfgs_opts *o, ps_lbfgs_batch_fn f,
                      void *ctx, const volatile sig_atomic_t *interrupt,
                      ps_lbfgs_progress_fn progress, void *progress_ctx, ps_lbfgs_result *r)
{
    memory mem;
    const size_t rows = n > (size_t)o->ls_batch ? n : (size_t)o->ls_batch;
    double *Z, *F, *g, *g_new, *d, *s, *y, *alpha, fz;
    unsigned char *act;
    const double t0 = now_s();
    size_t i;
    int small = 0, fails = 0, rc = 0;
    memset(r, 0, sizeof *r);
    if (n == 0 || o->memory < 1 || o->memory > 32 || !(o->fd_step > 0.0) || o->ls_batch < 1 ||
        o->max_iter < 0) {
        return -1;
    }
    memset(&mem, 0, sizeof mem);
    mem.n = n;
    mem.m = o->memory;
    mem.s = (double *)calloc((size_t)mem.m * n, sizeof(double));
    mem.y = (double *)calloc((size_t)mem.m * n, sizeof(double));
    mem.rho = (double *)calloc((size_t)mem.m, sizeof(double));
    Z = (double *)calloc(rows * n, sizeof(double));
    F = (double *)calloc(rows, sizeof(double));
    g = (double *)calloc(n, sizeof(double));
    g_new = (double *)calloc(n, sizeof(double));
    d = (double *)calloc(n, sizeof(double));
    s = (double *)calloc(n, sizeof(double));
    y = (double *)calloc(n, sizeof(double));
    alpha = (double *)calloc((size_t)mem.m, sizeof(double));
    act = (unsigned char *)calloc(n, 1);
    if (mem.s == NULL || mem.y == NULL || mem.rho == NULL || Z == NULL || F == NULL ||
        g == NULL || g_new == NULL || d == NULL || s == NULL || y == NULL || alpha == NULL ||
        act == NULL) {
        rc = -1;
        goto done;
    }
    for (i = 0; i < n; i++) {
        z[i] = clip01(z[i]);
    }
    memcpy(Z, z, n * sizeof(double));
    f(ctx, Z, 1, F);
    fz = F[0];
    r->f0 = fz;
    r->evals = 1;
    gradient(n, z, fz, o->fd_step, f, ctx, Z, F, g);
    r->evals += (long)n;
    while (r->iters < o->max_iter) {
        double gd, dmax = 0.0, a0;
        int k;
        if (interrupt != NULL && *interrupt) {
            r->stop = PS_LBFGS_STOP_INTERRUPT;
            break;
        }
        active_set(n, z, g, act);
        direction(&mem, g, act, d, alpha);
        gd = dot(n, g, d);
        if (!(gd < 0.0)) { /* not a descent direction: restart */
            mem.count = 0;
            direction(&mem, g, act, d, alpha);
        }
        for (i = 0; i < n; i++) {
            dmax = fmax(dmax, fabs(d[i]));
        }
        if (!(dmax > 0.0)) {
            r->stop = PS_LBFGS_STOP_NOSTEP;
            break;
        }
        /* first iteration / after a restart: at most 0.05 of the box */
        a0 = mem.count == 0 ? fmin(1.0, 0.05 / dmax) : 1.0;
        k = line_search(n, z, fz, g, d, a0, o->ls_batch, f, ctx, Z, F, &r->evals);
        if (k < 0) {
            if (mem.count > 0 && fails == 0) {
                mem.count = 0; /* retry along the steepest descent */
                fails = 1;
                continue;
            }
            r->stop = PS_LBFGS_STOP_NOSTEP;
            break;
        }
        fails = 0;
        {
            const double f_new = F[k];
            for (i = 0; i < n; i++) {
                s[i] = Z[(size_t)k * n + i] - z[i];
                z[i] = Z[(size_t)k * n + i];
            }
            small = fz - f_new < o->ftol ? small + 1 : 0;
            fz = f_new;
        }
        r->iters++;
        if (progress != NULL) {
            progress(progress_ctx, r->iters, fz, now_s() - t0);
        }
        if (small >= 2) {
            r->stop = PS_LBFGS_STOP_FTOL;
            break;
        }
        gradient(n, z, fz, o->fd_step, f, ctx, Z, F, g_new);
        r->evals += (long)n;
        for (i = 0; i < n; i++) {
            y[i] = g_new[i] - g[i];
            g[i] = g_new[i];
        }
        remember(&mem, s, y);
    }
    if (r->stop == 0) {
        r->stop = PS_LBFGS_STOP_MAXITER;
    }
    r->f = fz;
done:
    free(mem.s);
    free(mem.y);
    free(mem.rho);
    free(Z);
    free(F);
    free(g);
    free(g_new);
    free(d);
    free(s);
    free(y);
    free(alpha);
    free(act);
    return rc;
}
