/*
 * test_cmaes.c - the optimiser's PRNG, Jacobi eigensolver and CMA-ES on
 * standard test functions (sphere, ellipsoid, Rosenbrock, a bounded
 * problem), and their determinism.
 */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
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

/* xoshiro256** from the state {1, 2, 3, 4}: the first ten outputs of the
 * authors' reference implementation (the values its published test
 * vectors list), and splitmix64's first four outputs from 0 as the seeded
 * state (Vigna's splitmix64.c). */
static void rng_xoshiro_reference(void)
{
    static const uint64_t want[10] = {
        UINT64_C(11520),
        UINT64_C(0),
        UINT64_C(1509978240),
        UINT64_C(1215971899390074240),
        UINT64_C(1216172134540287360),
        UINT64_C(607988272756665600),
        UINT64_C(16172922978634559625),
        UINT64_C(8476171486693032832),
        UINT64_C(10595114339597558777),
        UINT64_C(2904607092377533576)};
    ps_rng r;
    int i, same = 1;
    ps_rng_seed(&r, 0);
    PS_CHECK(r.s[2] == UINT64_C(0x06c45d188009454f));
    PS_CHECK(r.s[3] == UINT64_C(0xf88bb8a8724c81ec));
    r.s[0] = 1;
    r.s[1] = 2;
    r.s[2] = 3;
    r.s[3] = 4;
    for (i = 0; i < 10; i++) {
        const uint64_t v = ps_rng_next(&r);
        if (v != want[i]) {
            printf("    output %d: %llu, want %llu\n", i, (unsigned long long)v,
                   (unsigned long long)want[i]);
            same = 0;
        }
    }
    PS_CHECK(same);
    /* uniform: the top 53 bits of the next output, times 2^-53 */
    r.s[0] = 1;
    r.s[1] = 2;
    r.s[2] = 3;
    r.s[3] = 4;
    for (i = 0; i < 3; i++) {
        (void)ps_rng_next(&r);
    }
    PS_CHECK(ps_rng_uniform(&r) == (double)(UINT64_C(1215971899390074240) >> 11) / 9007199254740992.0);
}

/* The normal deviates are Marsaglia's polar method applied to the
 * generator's uniforms, both members of each pair used in turn; reseeding
 * drops a pending second member. */
static void rng_polar_method(void)
{
    ps_rng a, b;
    int i, same = 1;
    ps_rng_seed(&a, 2024);
    ps_rng_seed(&b, 2024);
    for (i = 0; i < 500; i++) {
        double v1, v2, s, f, z1, z2;
        do {
            v1 = 2.0 * ps_rng_uniform(&b) - 1.0;
            v2 = 2.0 * ps_rng_uniform(&b) - 1.0;
            s = v1 * v1 + v2 * v2;
        } while (s >= 1.0 || s == 0.0);
        f = sqrt(-2.0 * log(s) / s);
        z1 = ps_rng_normal(&a);
        z2 = ps_rng_normal(&a);
        same = same && z1 == v1 * f && z2 == v2 * f;
    }
    PS_CHECK(same);
    ps_rng_seed(&a, 5);
    (void)ps_rng_normal(&a); /* leaves the pair's second member pending */
    ps_rng_seed(&a, 5);
    ps_rng_seed(&b, 5);
    PS_CHECK(ps_rng_normal(&a) == ps_rng_normal(&b));
}

/* The default strategy parameters, written out from Hansen's tutorial
 * (arXiv:1604.00772, Table 1 and eqs. 49-58) for n = 10 (lambda 10, mu 5)
 * and n = 3 (lambda 7, mu 3), and for n = 10 with lambda = 100, where the
 * negative weights are limited by the positive-definiteness bound
 * (1 - c1 - c_mu) / (n c_mu) of eq. 53; mu_eff for n = 10 worked out by
 * hand: 3.1673. */
static void cmaes_parameters(void)
{
    static const size_t dims[3] = {10, 3, 10};
    size_t c;
    for (c = 0; c < 3; c++) {
        const size_t n = dims[c];
        const double nd = (double)n;
        const double lam = c == 2 ? 100.0 : 4.0 + floor(3.0 * log(nd));
        const int mu = (int)floor(lam / 2.0);
        double x0[10] = {0.0}, wp[100], sp = 0.0, sp2 = 0.0, sn = 0.0, sn2 = 0.0, mueff, mueffn;
        double cs, ds, cc, c1, cmu, chin, amu, aeff, apd, werr = 0.0;
        ps_cmaes es;
        ps_cmaes_opts o;
        int i;
        memset(&o, 0, sizeof o);
        o.max_gen = 10;
        o.lambda = c == 2 ? 100u : 0u;
        PS_CHECK(ps_cmaes_init(&es, n, x0, 1.0, NULL, &o) == 0);
        PS_CHECK_EQ_INT((long long)es.lambda, (long long)lam);
        PS_CHECK_EQ_INT((long long)es.mu, mu);
        for (i = 0; i < (int)lam; i++) {
            wp[i] = log((lam + 1.0) / 2.0) - log((double)i + 1.0); /* eq. 49 */
            if (i < mu) {
                sp += wp[i];
                sp2 += wp[i] * wp[i];
            } else {
                sn += wp[i];
                sn2 += wp[i] * wp[i];
            }
        }
        mueff = sp * sp / sp2;
        mueffn = sn * sn / sn2;
        cs = (mueff + 2.0) / (nd + mueff + 5.0);
        ds = 1.0 + 2.0 * fmax(0.0, sqrt((mueff - 1.0) / (nd + 1.0)) - 1.0) + cs;
        cc = (4.0 + mueff / nd) / (nd + 4.0 + 2.0 * mueff / nd);
        c1 = 2.0 / ((nd + 1.3) * (nd + 1.3) + mueff);
        cmu = fmin(1.0 - c1, 2.0 * (mueff - 2.0 + 1.0 / mueff) / ((nd + 2.0) * (nd + 2.0) + mueff));
        chin = sqrt(nd) * (1.0 - 1.0 / (4.0 * nd) + 1.0 / (21.0 * nd * nd));
        amu = 1.0 + c1 / cmu;
        aeff = 1.0 + 2.0 * mueffn / (mueff + 2.0);
        apd = (1.0 - c1 - cmu) / (nd * cmu);
        for (i = 0; i < (int)lam; i++) {
            const double w = i < mu ? wp[i] / sp : wp[i] * fmin(amu, fmin(aeff, apd)) / -sn;
            werr = fmax(werr, fabs(es.wc[i] - w));
            if (i < mu) {
                werr = fmax(werr, fabs(es.w[i] - w));
            }
        }
        PS_CHECK_LE(werr, 1e-15);
        PS_CHECK(c == 2 ? apd < fmin(amu, aeff) : apd > fmin(amu, aeff));
        PS_CHECK_NEAR(es.mueff, mueff, 1e-13);
        if (c == 0) {
            PS_CHECK_NEAR(es.mueff, 3.1673, 1e-4);
        }
        PS_CHECK_NEAR(es.cs, cs, 1e-15);
        PS_CHECK_NEAR(es.ds, ds, 1e-15);
        PS_CHECK_NEAR(es.cc, cc, 1e-15);
        PS_CHECK_NEAR(es.c1, c1, 1e-15 * c1);
        PS_CHECK_NEAR(es.cmu, cmu, 1e-15 * cmu);
        PS_CHECK_NEAR(es.chin, chin, 1e-14);
        PS_INFO("n = %zu: lambda %zu, mu %zu, mu_eff %.4f, c_s %.4f, d_s %.4f, c_c %.4f, c_1 %.5f, "
                "c_mu %.5f",
                n, es.lambda, es.mu, es.mueff, es.cs, es.ds, es.cc, es.c1, es.cmu);
        ps_cmaes_free(&es);
        /* sep-CMA-ES: c_1 and c_mu times (n + 2) / 3 */
        o.diagonal = 1;
        PS_CHECK(ps_cmaes_init(&es, n, x0, 1.0, NULL, &o) == 0);
        PS_CHECK_NEAR(es.c1, fmin(1.0, c1 * (nd + 2.0) / 3.0), 1e-15 * c1);
        PS_CHECK_NEAR(es.cmu, fmin(1.0 - es.c1, cmu * (nd + 2.0) / 3.0), 1e-15 * cmu);
        ps_cmaes_free(&es);
    }
}

/* One generation in one dimension, every quantity worked out from the
 * tutorial's update equations (42-47, with the active weights of 53 and
 * their rescaling): recombination, the two paths, the covariance and the
 * step size. Candidates given by hand: first near the mean (h_sigma = 1),
 * then far from it (the step-size path long: h_sigma = 0, and the
 * covariance's rank-one term then keeps c_1 c_c (2 - c_c) of the old C),
 * then a mean step of 1.9 sigma, between the h_sigma limit (1.4 + 2 /
 * (n + 1)) E|N| and what it would be with 2 / n. sep-CMA-ES is the same
 * update in one dimension (its rates times (n + 2) / 3 = 1). Also the
 * ranking: ties by candidate index, NaN last. */
static int g_one_diagonal; /* 1: one_generation runs sep-CMA-ES */

static void one_generation(const double *X, const double *f, double m0, double sig0,
                           double *mean, double *ps, double *pc, double *C, double *sigma,
                           double *best_x, double *best_f)
{
    const double x0[1] = {m0};
    ps_cmaes es;
    ps_cmaes_opts o;
    memset(&o, 0, sizeof o);
    o.max_gen = 10;
    o.lambda = 4;
    o.diagonal = g_one_diagonal;
    if (ps_cmaes_init(&es, 1, x0, sig0, NULL, &o) != 0) {
        PS_CHECK(!"init");
        return;
    }
    ps_cmaes_tell(&es, X, f);
    *mean = es.mean[0];
    *ps = es.ps[0];
    *pc = es.pc[0];
    *C = es.C[0];
    *sigma = es.sigma;
    *best_x = es.best_x[0];
    *best_f = es.best_f;
    ps_cmaes_free(&es);
}

static void cmaes_update_by_hand(void)
{
    /* lambda = 4, mu = 2, n = 1 */
    const double lam = 4.0, nd = 1.0;
    double wp[4], w[4], sp = 0.0, sp2 = 0.0, sn = 0.0, sn2 = 0.0;
    double mueff, mueffn, cs, ds, cc, c1, cmu, chin, scale;
    int i, c;
    for (i = 0; i < 4; i++) {
        wp[i] = log((lam + 1.0) / 2.0) - log(i + 1.0);
        if (i < 2) {
            sp += wp[i];
            sp2 += wp[i] * wp[i];
        } else {
            sn += wp[i];
            sn2 += wp[i] * wp[i];
        }
    }
    mueff = sp * sp / sp2;
    mueffn = sn * sn / sn2;
    cs = (mueff + 2.0) / (nd + mueff + 5.0);
    ds = 1.0 + 2.0 * fmax(0.0, sqrt((mueff - 1.0) / (nd + 1.0)) - 1.0) + cs;
    cc = (4.0 + mueff / nd) / (nd + 4.0 + 2.0 * mueff / nd);
    c1 = 2.0 / ((nd + 1.3) * (nd + 1.3) + mueff);
    cmu = fmin(1.0 - c1, 2.0 * (mueff - 2.0 + 1.0 / mueff) / ((nd + 2.0) * (nd + 2.0) + mueff));
    chin = sqrt(nd) * (1.0 - 1.0 / (4.0 * nd) + 1.0 / (21.0 * nd * nd));
    scale = fmin(1.0 + c1 / cmu, fmin(1.0 + 2.0 * mueffn / (mueff + 2.0),
                                      (1.0 - c1 - cmu) / (nd * cmu))) / -sn;
    for (i = 0; i < 4; i++) {
        w[i] = i < 2 ? wp[i] / sp : wp[i] * scale;
    }
    for (c = 0; c < 6; c++) {
        /* m = 0.3, sigma = 0.5, C = 1; ranked: x1 (f 1), x3 (f 2), x0, x2 */
        const double m0 = 0.3, s0 = 0.5;
        const double near[4] = {0.5, -0.2, 1.1, 0.45}, far[4] = {9.0, 8.0, 10.0, 8.5};
        const double mid[4] = {1.25, 1.25, 5.0, 1.25};
        const double *X = c % 3 == 0 ? near : (c % 3 == 1 ? far : mid);
        const double f[4] = {3.0, 1.0, 4.0, 2.0};
        const int rank[4] = {1, 3, 0, 2};
        double m1 = 0.0, yw, ps, psn, hsig, pc, C, rmu = 0.0, sig, wsum = 0.0;
        double gm, gps, gpc, gC, gsig, gbx, gbf;
        for (i = 0; i < 4; i++) {
            if (i < 2) {
                m1 += w[i] * X[rank[i]]; /* eq. 42 */
            }
            wsum += w[i];
        }
        yw = (m1 - m0) / s0;
        ps = sqrt(cs * (2.0 - cs) * mueff) * yw; /* eq. 43, C^-1/2 = 1 */
        psn = fabs(ps);
        hsig = psn / sqrt(1.0 - pow(1.0 - cs, 2.0)) < (1.4 + 2.0 / (nd + 1.0)) * chin ? 1.0 : 0.0;
        pc = hsig * sqrt(cc * (2.0 - cc) * mueff) * yw; /* eq. 45 */
        for (i = 0; i < 4; i++) {
            const double y = (X[rank[i]] - m0) / s0;
            /* a negative weight is rescaled by n / |C^-1/2 y|^2 (eq. 46) */
            const double wo = w[i] >= 0.0 ? w[i] : w[i] * nd / (y * y);
            rmu += wo * y * y;
        }
        C = (1.0 + c1 * (1.0 - hsig) * cc * (2.0 - cc) - c1 - cmu * wsum) * 1.0 + c1 * pc * pc +
            cmu * rmu; /* eq. 47 */
        sig = s0 * exp(cs / ds * (psn / chin - 1.0)); /* eq. 44 */
        g_one_diagonal = c >= 3;
        one_generation(X, f, m0, s0, &gm, &gps, &gpc, &gC, &gsig, &gbx, &gbf);
        g_one_diagonal = 0;
        PS_CHECK_NEAR(gm, m1, 1e-15);
        PS_CHECK_NEAR(gps, ps, 1e-14);
        PS_CHECK_NEAR(gpc, pc, 1e-14);
        PS_CHECK_NEAR(gC, C, 1e-14);
        PS_CHECK_NEAR(gsig, sig, 1e-14);
        PS_CHECK(gbx == X[1] && gbf == 1.0);
        PS_CHECK(c % 3 == 0 ? hsig == 1.0 : hsig == 0.0);
        PS_CHECK(c % 3 != 2 || psn < (1.4 + 2.0 / nd) * chin * sqrt(1.0 - pow(1.0 - cs, 2.0)));
        PS_INFO("%s%s candidates: mean %.6f, p_s %.6f, p_c %.6f, C %.6f, sigma %.6f (h_sigma %g)",
                c >= 3 ? "sep-CMA-ES, " : "", c % 3 == 0 ? "near" : (c % 3 == 1 ? "far" : "mid"),
                gm, gps, gpc, gC, gsig, hsig);
    }
    {
        /* equal values rank by index; NaN ranks last */
        const double X[4] = {1.0, 2.0, 3.0, 4.0};
        const double feq[4] = {7.0, 7.0, 7.0, 7.0};
        const double fnan[4] = {NAN, NAN, 5.0, 6.0};
        double gm, gps, gpc, gC, gsig, gbx, gbf;
        one_generation(X, feq, 0.0, 1.0, &gm, &gps, &gpc, &gC, &gsig, &gbx, &gbf);
        PS_CHECK_NEAR(gm, w[0] * 1.0 + w[1] * 2.0, 1e-15);
        one_generation(X, fnan, 0.0, 1.0, &gm, &gps, &gpc, &gC, &gsig, &gbx, &gbf);
        PS_CHECK_NEAR(gm, w[0] * 3.0 + w[1] * 4.0, 1e-15);
        PS_CHECK(gbx == 3.0 && gbf == 5.0);
    }
}

/* ask draws N(mean, sigma^2 B diag(D^2) B^T): with a rotation B and scales
 * D set by hand, the sample covariance of 40000 candidates matches it. */
static void cmaes_ask_distribution(void)
{
    const double x0[2] = {1.0, -2.0};
    const double a = 0.5, ca = cos(a), sa = sin(a), d0 = 3.0, d1 = 0.2, sig = 0.7;
    ps_cmaes es;
    ps_cmaes_opts o;
    double X[64], s[2] = {0.0, 0.0}, s2[3] = {0.0, 0.0, 0.0}, want[3], err = 0.0;
    long cnt = 0;
    int gen, i;
    size_t k;
    memset(&o, 0, sizeof o);
    o.max_gen = 10;
    o.seed = 3;
    PS_CHECK(ps_cmaes_init(&es, 2, x0, sig, NULL, &o) == 0);
    es.B[0] = ca;
    es.B[1] = -sa;
    es.B[2] = sa;
    es.B[3] = ca;
    es.D[0] = d0;
    es.D[1] = d1;
    for (gen = 0; gen < 6667; gen++) {
        ps_cmaes_ask(&es, X);
        for (k = 0; k < es.lambda; k++) {
            const double u = X[2 * k] - x0[0], v = X[2 * k + 1] - x0[1];
            s[0] += u;
            s[1] += v;
            s2[0] += u * u;
            s2[1] += u * v;
            s2[2] += v * v;
            cnt++;
        }
    }
    want[0] = sig * sig * (ca * ca * d0 * d0 + sa * sa * d1 * d1);
    want[1] = sig * sig * (ca * sa * d0 * d0 - sa * ca * d1 * d1);
    want[2] = sig * sig * (sa * sa * d0 * d0 + ca * ca * d1 * d1);
    for (i = 0; i < 3; i++) {
        err = fmax(err, fabs(s2[i] / (double)cnt - want[i]) / want[0]);
    }
    PS_INFO("%ld candidates: covariance (%.4f, %.4f, %.4f), want (%.4f, %.4f, %.4f)", cnt,
            s2[0] / (double)cnt, s2[1] / (double)cnt, s2[2] / (double)cnt, want[0], want[1],
            want[2]);
    PS_CHECK_LE(err, 0.03); /* about 4 standard errors */
    PS_CHECK_LE(fabs(s[0] / (double)cnt) + fabs(s[1] / (double)cnt), 0.05);
    ps_cmaes_free(&es);
}

/* On a convex quadratic x^T H x the covariance learns the inverse Hessian
 * (up to a factor): on a rotated ellipsoid of condition 100 in 4
 * variables, once converged, the Hessian seen through C (D B^T H B D)
 * is close to a multiple of the identity. */
static void cmaes_learns_inverse_hessian(void)
{
    enum { N = 4 };
    double Q[N * N], H[N * N], x0[N], X[64 * N], F[64], err = 0.0;
    ps_cmaes es;
    ps_cmaes_opts o;
    ps_rng r;
    size_t i, j, k;
    ps_rng_seed(&r, 17);
    for (i = 0; i < N * N; i++) {
        Q[i] = ps_rng_normal(&r);
    }
    for (i = 0; i < N; i++) { /* Gram-Schmidt: Q orthogonal */
        for (k = 0; k < i; k++) {
            double s = 0.0;
            for (j = 0; j < N; j++) {
                s += Q[i * N + j] * Q[k * N + j];
            }
            for (j = 0; j < N; j++) {
                Q[i * N + j] -= s * Q[k * N + j];
            }
        }
        {
            double s = 0.0;
            for (j = 0; j < N; j++) {
                s += Q[i * N + j] * Q[i * N + j];
            }
            for (j = 0; j < N; j++) {
                Q[i * N + j] /= sqrt(s);
            }
        }
    }
    for (i = 0; i < N; i++) {
        for (j = 0; j < N; j++) {
            double s = 0.0;
            for (k = 0; k < N; k++) {
                s += Q[k * N + i] * pow(100.0, (double)k / (N - 1.0)) * Q[k * N + j];
            }
            H[i * N + j] = s;
        }
        x0[i] = 1.0;
    }
    memset(&o, 0, sizeof o);
    o.max_gen = 2000;
    o.tolfun = 1e-15;
    o.seed = 5;
    PS_CHECK(ps_cmaes_init(&es, N, x0, 0.5, NULL, &o) == 0);
    while (ps_cmaes_stop(&es) == PS_CMAES_RUNNING) {
        ps_cmaes_ask(&es, X);
        for (k = 0; k < es.lambda; k++) {
            double s = 0.0;
            for (i = 0; i < N; i++) {
                for (j = 0; j < N; j++) {
                    s += X[k * N + i] * H[i * N + j] * X[k * N + j];
                }
            }
            F[k] = s;
        }
        ps_cmaes_tell(&es, X, F);
    }
    {
        /* S = D B^T H B D: the Hessian in the strategy's own coordinates;
         * its condition number is 100 before any learning */
        double T[N * N], S[N * N], V[N * N], ev[N], work[N], lmin = HUGE_VAL, lmax = 0.0;
        for (i = 0; i < N; i++) {
            for (j = 0; j < N; j++) {
                double s = 0.0;
                for (k = 0; k < N; k++) {
                    s += H[i * N + k] * es.B[k * N + j];
                }
                T[i * N + j] = s * es.D[j];
            }
        }
        for (i = 0; i < N; i++) {
            for (j = 0; j < N; j++) {
                double s = 0.0;
                for (k = 0; k < N; k++) {
                    s += es.B[k * N + i] * T[k * N + j];
                }
                S[i * N + j] = s * es.D[i];
            }
        }
        PS_CHECK(ps_eig_sym(N, S, V, ev, work) >= 0);
        /* B diag(D^2) B^T is C (refreshed every generation at n = 4) */
        {
            double rec = 0.0, cmax = 0.0;
            for (i = 0; i < N; i++) {
                for (j = 0; j < N; j++) {
                    double c = 0.0;
                    for (k = 0; k < N; k++) {
                        c += es.B[i * N + k] * es.D[k] * es.D[k] * es.B[j * N + k];
                    }
                    rec = fmax(rec, fabs(c - es.C[i * N + j]));
                    cmax = fmax(cmax, fabs(es.C[i * N + j]));
                }
            }
            PS_CHECK_LE(rec, 1e-12 * cmax);
        }
        for (i = 0; i < N; i++) {
            lmin = fmin(lmin, ev[i]);
            lmax = fmax(lmax, ev[i]);
        }
        err = lmax / lmin;
    }
    PS_INFO("rotated ellipsoid n = 4, condition 100: f %.2g after %ld generations; "
            "condition of the Hessian in the strategy's coordinates %.3f (100 at the start)",
            es.best_f, es.gen, err);
    PS_CHECK_LE(es.best_f, 1e-12);
    PS_CHECK_LE(err, 5.0);
    ps_cmaes_free(&es);
}

/* The eigendecomposition runs every max(1, floor(1 / (10 n (c1 + c_mu))))
 * generations (2 for n = 300), and tolfun stops once the history of
 * 10 + ceil(30 n / lambda) generations is full and flat: on a constant
 * function after exactly that many (n = 7, lambda 9: 34); with tolfun 0
 * it never does. The condition stop reads D: a squared ratio of 1e13
 * runs on, 1e15 stops. */
static void cmaes_schedules(void)
{
    enum { N = 300 };
    static double x0[N], X[32 * N], F[32];
    ps_cmaes es;
    ps_cmaes_opts o;
    long period, g;
    size_t k;
    memset(&o, 0, sizeof o);
    o.max_gen = 10;
    PS_CHECK(ps_cmaes_init(&es, N, x0, 1.0, NULL, &o) == 0);
    period = (long)fmax(1.0, floor(1.0 / (10.0 * N * (es.c1 + es.cmu))));
    PS_CHECK_EQ_INT(period, 2);
    for (g = 1; g <= period; g++) {
        ps_cmaes_ask(&es, X);
        for (k = 0; k < es.lambda; k++) {
            F[k] = X[k * N] * X[k * N];
        }
        ps_cmaes_tell(&es, X, F);
        PS_CHECK_EQ_INT(es.eigen_gen, g < period ? 0 : period);
    }
    ps_cmaes_free(&es);
    /* the condition stop: D's largest over smallest squared above 1e14,
     * read after a generation that keeps the decomposition (D set here) */
    for (g = 0; g < 2; g++) {
        PS_CHECK(ps_cmaes_init(&es, N, x0, 1.0, NULL, &o) == 0);
        es.D[7] = g == 0 ? sqrt(1e13) : sqrt(1e15);
        ps_cmaes_ask(&es, X);
        for (k = 0; k < es.lambda; k++) {
            F[k] = X[k * N] * X[k * N];
        }
        ps_cmaes_tell(&es, X, F);
        PS_CHECK_EQ_INT(es.eigen_gen, 0);
        PS_CHECK_EQ_INT(es.stop, g == 0 ? PS_CMAES_RUNNING : PS_CMAES_STOP_COND);
        ps_cmaes_free(&es);
    }
    {
        double y0[7] = {0.0}, Y[9 * 7], Fc[9];
        int tol;
        for (tol = 0; tol < 2; tol++) {
            memset(&o, 0, sizeof o);
            o.max_gen = 60;
            o.tolfun = tol ? 1e-12 : 0.0;
            PS_CHECK(ps_cmaes_init(&es, 7, y0, 1.0, NULL, &o) == 0);
            PS_CHECK_EQ_INT((long long)es.hist_cap, 34);
            while (ps_cmaes_stop(&es) == PS_CMAES_RUNNING) {
                ps_cmaes_ask(&es, Y);
                for (k = 0; k < es.lambda; k++) {
                    Fc[k] = 2.5;
                }
                ps_cmaes_tell(&es, Y, Fc);
            }
            PS_CHECK_EQ_INT(es.stop, tol ? PS_CMAES_STOP_TOLFUN : PS_CMAES_STOP_MAXGEN);
            PS_CHECK_EQ_INT(es.gen, tol ? 34 : 60);
            ps_cmaes_free(&es);
        }
    }
}

/* Box repair: the clipped point, and the squared distance clipped off in
 * units of each box's width: (3 - 2) / 2 and (0 - (-1)) / 4 give 0.3125. */
static void cmaes_repair_value(void)
{
    const double lo[3] = {0.0, 0.0, -1.0}, hi[3] = {2.0, 4.0, 1.0}, x[3] = {3.0, -1.0, 0.5};
    double xr[3];
    PS_CHECK(ps_cmaes_repair(3, x, lo, hi, xr) == 0.3125);
    PS_CHECK(xr[0] == 2.0 && xr[1] == 0.0 && xr[2] == 0.5);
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
    PS_RUN(rng_xoshiro_reference);
    PS_RUN(rng_polar_method);
    PS_RUN(cmaes_parameters);
    PS_RUN(cmaes_update_by_hand);
    PS_RUN(cmaes_ask_distribution);
    PS_RUN(cmaes_learns_inverse_hessian);
    PS_RUN(cmaes_schedules);
    PS_RUN(cmaes_repair_value);
    return ps_test_summary("cmaes");
}
