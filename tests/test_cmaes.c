/*
 * test_cmaes.c - the optimiser's PRNG, Jacobi eigensolver and CMA-ES on
 * standard test functions (sphere, ellipsoid, Rosenbrock, a bounded
 * problem), and their determinism.
 */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "../targets/linux/optimize_cmaes.h"
#include "../targets/linux/optimize_rng.h"
#include "ps_test.h"

typedef double (*test_fn)(const double *x, size_t n);

/* 1: run() uses the diagonal (sep-CMA-ES) variant */
static int g_diagonal;

static double f_sphere(const double *x, size_t n)
{
    double s = 0.0;
    size_t i;
    for (i = 0; i < n; i++) {
        s += (x[i] - 1.0) * (x[i] - 1.0);
    }
    return s;
}

/* condition number 1e6 */
static double f_ellipsoid(const double *x, size_t n)
{
    double s = 0.0;
    size_t i;
    for (i = 0; i < n; i++) {
        s += pow(1e6, (double)i / (double)(n - 1)) * x[i] * x[i];
    }
    return s;
}

static double f_rosenbrock(const double *x, size_t n)
{
    double s = 0.0;
    size_t i;
    for (i = 0; i + 1 < n; i++) {
        const double a = x[i] * x[i] - x[i + 1], b = x[i] - 1.0;
        s += 100.0 * a * a + b * b;
    }
    return s;
}

typedef struct {
    double fbest;
    long gens;
    long evals;
    int stop;
    double x0;
} run_result;

static run_result run(test_fn f, size_t n, double start, double sigma0, uint64_t seed,
                      long max_gen, const double *lo, const double *hi)
{
    ps_cmaes es;
    ps_cmaes_opts o;
    run_result r;
    double *x0 = (double *)malloc(n * sizeof(double));
    double *X, *F, *xr = (double *)malloc(n * sizeof(double));
    size_t i, k;
    memset(&o, 0, sizeof o);
    o.max_gen = max_gen;
    o.tolfun = 1e-14;
    o.tolx = 1e-13;
    o.seed = seed;
    o.diagonal = g_diagonal;
    for (i = 0; i < n; i++) {
        x0[i] = start;
    }
    memset(&r, 0, sizeof r);
    if (ps_cmaes_init(&es, n, x0, sigma0, NULL, &o) != 0) {
        r.stop = -1;
        free(x0);
        free(xr);
        return r;
    }
    X = (double *)malloc(es.lambda * n * sizeof(double));
    F = (double *)malloc(es.lambda * sizeof(double));
    while (ps_cmaes_stop(&es) == PS_CMAES_RUNNING) {
        ps_cmaes_ask(&es, X);
        for (k = 0; k < es.lambda; k++) {
            if (lo != NULL) {
                const double pen = ps_cmaes_repair(n, X + k * n, lo, hi, xr);
                F[k] = f(xr, n) + 1e3 * pen;
            } else {
                F[k] = f(X + k * n, n);
            }
        }
        ps_cmaes_tell(&es, X, F);
        r.evals += (long)es.lambda;
    }
    r.fbest = es.best_f;
    r.gens = es.gen;
    r.stop = es.stop;
    r.x0 = es.best_x[0];
    ps_cmaes_free(&es);
    free(X);
    free(F);
    free(x0);
    free(xr);
    return r;
}

static void rng_reference(void)
{
    /* splitmix64 from seed 0 gives 0xe220a8397b1dcdaf first (Vigna's
     * reference implementation): our state word 0 must be that. */
    ps_rng r;
    ps_rng_seed(&r, 0);
    PS_CHECK(r.s[0] == UINT64_C(0xe220a8397b1dcdaf));
    PS_CHECK(r.s[1] == UINT64_C(0x6e789e6aa1b965f4));
}

static void rng_normal_moments(void)
{
    ps_rng r;
    double s1 = 0.0, s2 = 0.0, s4 = 0.0, mean, var, kurt;
    long i, n = 400000;
    ps_rng_seed(&r, 12345);
    for (i = 0; i < n; i++) {
        const double z = ps_rng_normal(&r);
        s1 += z;
        s2 += z * z;
        s4 += z * z * z * z;
    }
    mean = s1 / (double)n;
    var = s2 / (double)n - mean * mean;
    kurt = s4 / (double)n / (var * var);
    PS_INFO("N(0,1) over %ld draws: mean %.4f, variance %.4f, kurtosis %.3f", n, mean, var, kurt);
    PS_CHECK_NEAR(mean, 0.0, 0.01);   /* 6 standard errors */
    PS_CHECK_NEAR(var, 1.0, 0.015);
    PS_CHECK_NEAR(kurt, 3.0, 0.06);
}

static void rng_uniform_range(void)
{
    ps_rng r;
    double lo = 1.0, hi = 0.0, s = 0.0;
    long i, n = 200000;
    ps_rng_seed(&r, 7);
    for (i = 0; i < n; i++) {
        const double u = ps_rng_uniform(&r);
        lo = fmin(lo, u);
        hi = fmax(hi, u);
        s += u;
    }
    PS_CHECK(lo >= 0.0);
    PS_CHECK(hi < 1.0);
    PS_CHECK_NEAR(s / (double)n, 0.5, 0.004);
}

static void jacobi_eigen(void)
{
    enum { N = 12 };
    double A[N * N], A0[N * N], V[N * N], ev[N];
    double err = 0.0, orth = 0.0;
    ps_rng r;
    size_t i, j, k;
    int sweeps;
    ps_rng_seed(&r, 99);
    for (i = 0; i < N; i++) {
        for (j = 0; j <= i; j++) {
            const double v = ps_rng_normal(&r);
            A[i * N + j] = v;
            A[j * N + i] = v;
        }
    }
    memcpy(A0, A, sizeof A);
    sweeps = ps_eig_jacobi(N, A, V, ev);
    for (i = 0; i < N; i++) {     /* column i: A0 v = ev v */
        for (k = 0; k < N; k++) {
            double s = 0.0;
            for (j = 0; j < N; j++) {
                s += A0[k * N + j] * V[j * N + i];
            }
            err = fmax(err, fabs(s - ev[i] * V[k * N + i]));
        }
        for (j = 0; j < N; j++) { /* V^T V = I */
            double s = 0.0;
            for (k = 0; k < N; k++) {
                s += V[k * N + i] * V[k * N + j];
            }
            orth = fmax(orth, fabs(s - (i == j ? 1.0 : 0.0)));
        }
    }
    PS_INFO("12x12 random symmetric: %d sweeps, max |Av - lv| %.2e, max |V^T V - I| %.2e",
            sweeps, err, orth);
    PS_CHECK_LE(err, 1e-12);
    PS_CHECK_LE(orth, 1e-13);
    PS_CHECK_LE(sweeps, 15);
}

/* Householder + QL (what the strategy uses) against the definition and
 * against Jacobi: random symmetric 12 x 12, a CMA-like 185 x 185 covariance
 * (eigenvalues spread over 1e6), and degenerate cases (diagonal, repeated
 * eigenvalues, n = 1). */
static double eig_check(size_t n, const double *A0, const double *V, const double *ev,
                        double *orth)
{
    double err = 0.0, scale = 0.0;
    size_t i, j, k;
    *orth = 0.0;
    for (i = 0; i < n * n; i++) {
        scale = fmax(scale, fabs(A0[i]));
    }
    for (i = 0; i < n; i++) {
        for (k = 0; k < n; k++) {
            double s = 0.0;
            for (j = 0; j < n; j++) {
                s += A0[k * n + j] * V[j * n + i];
            }
            err = fmax(err, fabs(s - ev[i] * V[k * n + i]) / scale);
        }
        for (j = 0; j < n; j++) {
            double s = 0.0;
            for (k = 0; k < n; k++) {
                s += V[k * n + i] * V[k * n + j];
            }
            *orth = fmax(*orth, fabs(s - (i == j ? 1.0 : 0.0)));
        }
    }
    return err;
}

static int cmp_d(const void *a, const void *b)
{
    const double x = *(const double *)a, y = *(const double *)b;
    return x < y ? -1 : (x > y ? 1 : 0);
}

static void ql_eigen(void)
{
    enum { N = 185 };
    static double A[N * N], A0[N * N], V[N * N], VJ[N * N], G[N * N];
    static double ev[N], evj[N], work[N];
    double err, orth, dev = 0.0;
    ps_rng r;
    size_t i, j, k, n;
    int it;
    clock_t c0;
    double t_ql, t_j;
    ps_rng_seed(&r, 7);
    /* 12 x 12 random */
    n = 12;
    for (i = 0; i < n; i++) {
        for (j = 0; j <= i; j++) {
            A0[i * n + j] = A0[j * n + i] = ps_rng_normal(&r);
        }
    }
    it = ps_eig_sym(n, A0, V, ev, work);
    err = eig_check(n, A0, V, ev, &orth);
    PS_CHECK(it > 0);
    PS_CHECK_LE(err, 1e-13);
    PS_CHECK_LE(orth, 1e-13);
    /* 185 x 185: G diag(l) G^T with G from a random matrix's Q and l = 10^(6 u) */
    n = N;
    for (i = 0; i < n * n; i++) {
        G[i] = ps_rng_normal(&r);
    }
    for (i = 0; i < n; i++) { /* Gram-Schmidt on the rows */
        for (k = 0; k < i; k++) {
            double s = 0.0;
            for (j = 0; j < n; j++) {
                s += G[i * n + j] * G[k * n + j];
            }
            for (j = 0; j < n; j++) {
                G[i * n + j] -= s * G[k * n + j];
            }
        }
        {
            double s = 0.0;
            for (j = 0; j < n; j++) {
                s += G[i * n + j] * G[i * n + j];
            }
            s = sqrt(s);
            for (j = 0; j < n; j++) {
                G[i * n + j] /= s;
            }
        }
    }
    for (k = 0; k < n; k++) {
        work[k] = pow(10.0, 6.0 * ps_rng_uniform(&r));
    }
    for (i = 0; i < n; i++) {
        for (j = 0; j <= i; j++) {
            double s = 0.0;
            for (k = 0; k < n; k++) {
                s += G[k * n + i] * work[k] * G[k * n + j];
            }
            A0[i * n + j] = A0[j * n + i] = s;
        }
    }
    c0 = clock();
    it = ps_eig_sym(n, A0, V, ev, work);
    t_ql = (double)(clock() - c0) / CLOCKS_PER_SEC;
    err = eig_check(n, A0, V, ev, &orth);
    memcpy(A, A0, sizeof A);
    c0 = clock();
    (void)ps_eig_jacobi(n, A, VJ, evj);
    t_j = (double)(clock() - c0) / CLOCKS_PER_SEC;
    qsort(ev, n, sizeof ev[0], cmp_d);
    qsort(evj, n, sizeof evj[0], cmp_d);
    for (i = 0; i < n; i++) {
        dev = fmax(dev, fabs(ev[i] - evj[i]) / evj[n - 1]);
    }
    PS_CHECK(it > 0);
    PS_CHECK_LE(err, 1e-12);
    PS_CHECK_LE(orth, 1e-12);
    PS_CHECK_LE(dev, 1e-13);
    PS_INFO("185 x 185, condition 1e6: %d QL iterations, max |Av - lv| %.2e, |V^T V - I| %.2e, "
            "eigenvalues as Jacobi's within %.1e; %.1f ms (Jacobi %.1f ms)",
            it, err, orth, dev, 1e3 * t_ql, 1e3 * t_j);
    /* degenerate: diagonal with repeated values, and n = 1 */
    n = 5;
    memset(A0, 0, n * n * sizeof A0[0]);
    for (i = 0; i < n; i++) {
        A0[i * n + i] = i < 3 ? 2.0 : -1.0;
    }
    it = ps_eig_sym(n, A0, V, ev, work);
    err = eig_check(n, A0, V, ev, &orth);
    PS_CHECK(it >= 0 && err <= 1e-15 && orth <= 1e-15);
    A0[0] = 3.5;
    PS_CHECK_EQ_INT(ps_eig_sym(1, A0, V, ev, work), 0);
    PS_CHECK(ev[0] == 3.5 && V[0] == 1.0);
}

static void cmaes_sphere(void)
{
    const run_result r = run(f_sphere, 10, 0.0, 0.5, 1, 2000, NULL, NULL);
    PS_INFO("sphere n=10: f %.3g after %ld generations (%ld evaluations), stop %s", r.fbest,
            r.gens, r.evals, ps_cmaes_stop_name(r.stop));
    PS_CHECK_LE(r.fbest, 1e-12);
    PS_CHECK_LE(r.evals, 3000); /* Hansen's tutorial: ~ 1e3 evaluations to 1e-10 */
}

static void cmaes_ellipsoid(void)
{
    const run_result r = run(f_ellipsoid, 10, 1.0, 0.5, 2, 5000, NULL, NULL);
    PS_INFO("ellipsoid n=10, cond 1e6: f %.3g after %ld generations (%ld evaluations), stop %s",
            r.fbest, r.gens, r.evals, ps_cmaes_stop_name(r.stop));
    PS_CHECK_LE(r.fbest, 1e-10);
}

static void cmaes_rosenbrock(void)
{
    const run_result r = run(f_rosenbrock, 8, 0.0, 0.5, 3, 10000, NULL, NULL);
    PS_INFO("Rosenbrock n=8: f %.3g, x0 %.9f after %ld generations (%ld evaluations), stop %s",
            r.fbest, r.x0, r.gens, r.evals, ps_cmaes_stop_name(r.stop));
    PS_CHECK_LE(r.fbest, 1e-10);
    PS_CHECK_NEAR(r.x0, 1.0, 1e-5);
}

static void cmaes_box(void)
{
    /* minimum of the sphere (at 1) outside the box [-1, 0.5]^6: the
     * constrained optimum is the corner 0.5 */
    double lo[6], hi[6];
    size_t i;
    run_result r;
    for (i = 0; i < 6; i++) {
        lo[i] = -1.0;
        hi[i] = 0.5;
    }
    r = run(f_sphere, 6, -0.5, 0.3, 4, 3000, lo, hi);
    PS_INFO("sphere in a box, optimum on the boundary: f %.12f (exact 1.5), x0 %.9f", r.fbest,
            r.x0);
    PS_CHECK_NEAR(r.fbest, 1.5, 1e-8);
    PS_CHECK_NEAR(r.x0, 0.5, 1e-4);
}

static void cmaes_deterministic(void)
{
    const run_result a = run(f_rosenbrock, 5, 0.0, 0.5, 11, 60, NULL, NULL);
    const run_result b = run(f_rosenbrock, 5, 0.0, 0.5, 11, 60, NULL, NULL);
    const run_result c = run(f_rosenbrock, 5, 0.0, 0.5, 12, 60, NULL, NULL);
    PS_CHECK(memcmp(&a.fbest, &b.fbest, sizeof(double)) == 0);
    PS_CHECK(memcmp(&a.x0, &b.x0, sizeof(double)) == 0);
    PS_CHECK(a.fbest != c.fbest);
}

/* sep-CMA-ES: converges on the sphere, the box and (separable) the
 * ellipsoid; on the ellipsoid in 60 dimensions it learns the 1e6 range of
 * scales far sooner than the full update, whose covariance needs about
 * n^2 / mueff generations; deterministic; no n x n matrices. */
static void cmaes_diagonal(void)
{
    double lo[6], hi[6];
    size_t i;
    run_result s, b, full, sep, a2, c2;
    g_diagonal = 1;
    s = run(f_sphere, 10, 0.0, 0.5, 1, 2000, NULL, NULL);
    for (i = 0; i < 6; i++) {
        lo[i] = -1.0;
        hi[i] = 0.5;
    }
    b = run(f_sphere, 6, -0.5, 0.3, 4, 3000, lo, hi);
    sep = run(f_ellipsoid, 60, 1.0, 0.5, 2, 1500, NULL, NULL);
    a2 = run(f_rosenbrock, 5, 0.0, 0.5, 11, 60, NULL, NULL);
    c2 = run(f_rosenbrock, 5, 0.0, 0.5, 11, 60, NULL, NULL);
    g_diagonal = 0;
    full = run(f_ellipsoid, 60, 1.0, 0.5, 2, 1500, NULL, NULL);
    PS_INFO("sep-CMA-ES: sphere n=10 f %.3g (%ld evaluations); box f %.12f (exact 1.5)", s.fbest,
            s.evals, b.fbest);
    PS_INFO("ellipsoid n=60, cond 1e6, 1500 generations: sep-CMA-ES f %.3g, full CMA-ES f %.3g",
            sep.fbest, full.fbest);
    PS_CHECK_LE(s.fbest, 1e-12);
    PS_CHECK_LE(s.evals, 3000);
    PS_CHECK_NEAR(b.fbest, 1.5, 1e-8);
    PS_CHECK_LE(sep.fbest, 1e-8);
    PS_CHECK_LE(sep.fbest * 1e3, full.fbest);
    PS_CHECK(memcmp(&a2.fbest, &c2.fbest, sizeof(double)) == 0);
    {
        ps_cmaes es;
        ps_cmaes_opts o;
        const double x0[3] = {0.0, 0.0, 0.0};
        memset(&o, 0, sizeof o);
        o.max_gen = 10;
        o.diagonal = 1;
        PS_CHECK(ps_cmaes_init(&es, 3, x0, 1.0, NULL, &o) == 0);
        PS_CHECK(es.B == NULL);
        ps_cmaes_free(&es);
    }
}

static void cmaes_bad_args(void)
{
    ps_cmaes es;
    ps_cmaes_opts o;
    const double x0[2] = {0.0, 0.0};
    memset(&o, 0, sizeof o);
    o.max_gen = 10;
    PS_CHECK(ps_cmaes_init(&es, 0, x0, 1.0, NULL, &o) == -1);
    PS_CHECK(ps_cmaes_init(&es, 2, x0, 0.0, NULL, &o) == -1);
    PS_CHECK(ps_cmaes_init(&es, 2, x0, NAN, NULL, &o) == -1);
    o.lambda = 1;
    PS_CHECK(ps_cmaes_init(&es, 2, x0, 1.0, NULL, &o) == -1);
    o.lambda = 0;
    o.max_gen = 0;
    PS_CHECK(ps_cmaes_init(&es, 2, x0, 1.0, NULL, &o) == -1);
}

int main(void)
{
    PS_RUN(rng_reference);
    PS_RUN(rng_normal_moments);
    PS_RUN(rng_uniform_range);
    PS_RUN(jacobi_eigen);
    PS_RUN(ql_eigen);
    PS_RUN(cmaes_sphere);
    PS_RUN(cmaes_ellipsoid);
    PS_RUN(cmaes_rosenbrock);
    PS_RUN(cmaes_box);
    PS_RUN(cmaes_deterministic);
    PS_RUN(cmaes_diagonal);
    PS_RUN(cmaes_bad_args);
    return ps_test_summary("cmaes");
}
