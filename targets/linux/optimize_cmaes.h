/*
 * optimize_cmaes.h - CMA-ES, the covariance matrix adaptation evolution
 * strategy, for minimising a black-box function of n real variables
 * (targets/linux, used by `pedalsim optimize`).
 *
 * What it is
 *   The (mu/mu_w, lambda)-CMA-ES with cumulative step-size adaptation and
 *   rank-one + rank-mu covariance updates, with the default strategy
 *   parameters of N. Hansen, "The CMA Evolution Strategy: A Tutorial",
 *   arXiv:1604.00772 (2016), Table 1 and Appendix A: recombination of the
 *   mu best, negative ("active") covariance weights for the other
 *   lambda - mu (eqs. 50-53, their steps rescaled by n / |C^-1/2 y|^2), the
 *   "h_sigma" stall of p_c, eigendecomposition every
 *   max(1, floor(1 / (10 n (c1 + c_mu)))) generations by Householder
 *   tridiagonalisation and implicit QL, optimize_eigql.c). Ask/tell interface: the caller evaluates the
 *   lambda candidates of a generation any way it likes (in parallel, say)
 *   and hands back their values; nothing here calls the objective.
 *
 * Determinism
 *   Every random number comes from the instance's own ps_rng (seeded in
 *   ps_cmaes_init); candidates are ranked by value with ties broken by
 *   candidate index, and NaN ranks last. The same seed, start point and
 *   values give the same candidates bit for bit.
 *
 * Diagonal variant (opts.diagonal)
 *   sep-CMA-ES (R. Ros and N. Hansen, "A Simple Modification in CMA-ES
 *   Achieving Linear Time and Space Complexity", PPSN X, 2008): only the
 *   diagonal of the covariance is adapted (B = I), with the learning rates
 *   c1 and c_mu multiplied by (n + 2) / 3. It learns per-variable scales
 *   about n / 3 times faster than the full update but no correlations; its
 *   ask and tell cost O(lambda n), no eigendecomposition. For many
 *   variables and a few hundred generations, where the full covariance
 *   cannot be learnt anyway (its learning time is about n^2 / mueff
 *   generations).
 *
 * Bounds
 *   The strategy is unconstrained. ps_cmaes_repair() gives the usual box
 *   treatment: evaluate the objective at the candidate clipped to the box
 *   and add a penalty proportional to the squared distance clipped off
 *   (Hansen's tutorial, section B.3, a simple variant), so the mean is
 *   pulled back inside the box.
 *
 * Memory and time
 *   Heap arrays of O(n^2 + lambda n) doubles, allocated by ps_cmaes_init and
 *   released by ps_cmaes_free; tell also allocates O(n + lambda) scratch
 *   per call and, every few generations, 2 n^2 + 2 n doubles for an O(n^3)
 *   eigendecomposition (freed before it returns). ask costs O(lambda n^2),
 *   tell O(lambda n^2) (every candidate enters the active covariance
 *   update) (diagonal: O(n + lambda n) memory, O(lambda n) per
 *   generation).
 *   Practical for n up to a few hundred. One instance is used from one
 *   thread.
 */
#ifndef PS_OPTIMIZE_CMAES_H
#define PS_OPTIMIZE_CMAES_H

#include <stddef.h>
#include <stdint.h>

#include "optimize_rng.h"

/* Why a run stopped (ps_cmaes_stop). */
#define PS_CMAES_RUNNING 0
#define PS_CMAES_STOP_MAXGEN 1   /* generation limit reached              */
#define PS_CMAES_STOP_TOLFUN 2   /* best values flat over the history     */
#define PS_CMAES_STOP_TOLX 3     /* step size below tolx in every axis    */
#define PS_CMAES_STOP_COND 4     /* covariance condition number > 1e14    */
#define PS_CMAES_STOP_NOEFFECT 5 /* adding 0.2 sigma sqrt(C_ii) changes no mean
                                    coordinate (or tell's scratch could not
                                    be allocated)                          */

typedef struct {
    size_t lambda;    /* population size; 0 = default 4 + floor(3 ln n)    */
    long max_gen;     /* generation limit (> 0)                            */
    double tolfun;    /* stop when the best values of the last
                         10 + ceil(30 n / lambda) generations and the
                         current generation's values span less than this   */
    double tolx;      /* stop when sigma * max(sqrt(C_ii), |pc_i|) < tolx   */
    uint64_t seed;
    int diagonal;     /* 1 = sep-CMA-ES: a diagonal covariance only (see
                         above); 0 = the full covariance                   */
} ps_cmaes_opts;

typedef struct {
    size_t n, lambda, mu;
    double *w;                      /* lambda raw weights; the first mu,
                                       normalised to sum 1, recombine      */
    double *wc;                     /* lambda covariance weights (active:
                                       the last lambda - mu are negative)  */
    double wc_sum;
    double mueff, cs, ds, cc, c1, cmu, chin;
    double sigma;
    double *mean, *mean_old, *pc, *ps; /* n                                 */
    double *C, *B;                  /* n x n, row-major; C = B diag(D^2) B^T;
                                       diagonal: C holds the n variances,
                                       B is unused (NULL)                 */
    double *D;                      /* n: square roots of C's eigenvalues */
    double *tmp, *tmp2;             /* n                                  */
    size_t *order;                  /* lambda                             */
    double *hist;                   /* best value of the last generations */
    size_t hist_len, hist_cap;
    long gen, eigen_gen;
    ps_cmaes_opts opts;
    ps_rng rng;
    double best_f;                  /* best value told so far             */
    double *best_x;                 /* n: its candidate (as told)         */
    double last_min, last_max;      /* this generation's value range      */
    int stop;
} ps_cmaes;

/* Sets up a run from start point x0[n] with initial step size sigma0 (> 0)
 * and optional per-coordinate scales stds[n] (NULL = all 1; the initial
 * covariance is diag(stds^2)). Returns 0, or -1 on bad arguments (n = 0,
 * x0 or opts NULL, sigma0 <= 0 or not finite, lambda == 1, max_gen <= 0)
 * or out of memory. */
int ps_cmaes_init(ps_cmaes *es, size_t n, const double *x0, double sigma0, const double *stds,
                  const ps_cmaes_opts *opts);

/* Releases the arrays (es may then be initialised again). */
void ps_cmaes_free(ps_cmaes *es);

/* Samples the next generation: X[k*n + i], k < lambda, i < n. */
void ps_cmaes_ask(ps_cmaes *es, double *X);

/* Updates the strategy from the candidates X (as returned by ask) and
 * their values f[lambda] (lower is better; NaN ranks last). Sets es->stop
 * when a stopping criterion is met, or to PS_CMAES_STOP_NOEFFECT when its
 * scratch memory could not be allocated (the update is then incomplete).
 * A failed eigendecomposition (allocation, or no QL convergence) keeps the
 * previous one. */
void ps_cmaes_tell(ps_cmaes *es, const double *X, const double *f);

/* The current stop reason (PS_CMAES_RUNNING while none). */
int ps_cmaes_stop(const ps_cmaes *es);

/* Name of a stop reason ("maxgen", "tolfun", ...). */
const char *ps_cmaes_stop_name(int reason);

/* Box repair: xr[i] = x[i] clipped to [lo[i], hi[i]]; returns
 * sum ((x[i] - xr[i]) / (hi[i] - lo[i]))^2 (0 inside the box). */
double ps_cmaes_repair(size_t n, const double *x, const double *lo, const double *hi, double *xr);

/* Symmetric eigendecomposition by the cyclic Jacobi method (optimize_eig.c):
 * A[n x n] row-major, symmetric, is destroyed; on return eval[i] are the
 * eigenvalues and the columns of V[n x n] (row-major, V[r*n + i]) the
 * orthonormal eigenvectors. Returns the number of sweeps used (<= 50). */
int ps_eig_jacobi(size_t n, double *A, double *V, double *eval);

/* The same decomposition by Householder tridiagonalisation and implicit QL
 * (optimize_eigql.c; what the strategy uses): A[n x n] symmetric row-major,
 * not modified; V, eval as ps_eig_jacobi (eigenvalues unordered); work has
 * n doubles. Returns the number of QL iterations, -1 when one eigenvalue did
 * not converge in 60 (V and eval are then unusable). */
int ps_eig_sym(size_t n, const double *A, double *V, double *eval, double *work);

#endif /* PS_OPTIMIZE_CMAES_H */
