/*
 * optimize_lbfgs.h - a box-constrained quasi-Newton minimiser with
 * finite-difference gradients: the local refinement of `pedalsim optimize`
 * (targets/linux).
 *
 * Method
 *   Projected limited-memory BFGS on the unit box [0, 1]^n: the gradient by
 *   forward differences (step fd_step, taken backwards at the upper
 *   bound), the variables at a bound whose gradient points out of the box
 *   held fixed, the L-BFGS two-loop recursion (Nocedal and Wright,
 *   "Numerical Optimization", 2nd ed., Springer 2006, Algorithm 7.4; pairs
 *   with s.y <= 1e-12 |s||y| are skipped) on the free ones, and a projected
 *   backtracking line search with the Armijo condition (c1 = 1e-4) that
 *   tries a batch of step lengths (1, 1/3, 1/9, ...; on the first iteration
 *   and after a restart from min(1, 0.05 / max |d_i|)) at once, keeping the
 *   lowest acceptable value of a batch, up to 12 lengths (ls_batch = 2:
 *   6 rounds). It stops when
 *   two consecutive iterations improve f by less than ftol (absolute), when
 *   no step of the batch decreases f even along the steepest descent, at
 *   max_iter, or on *interrupt.
 *
 *   Every objective value is requested through a batch callback, so the
 *   caller evaluates the n gradient points (and the line-search points) in
 *   parallel; the method's decisions depend only on the values, never on
 *   the order they were computed in.
 *
 * Memory and time
 *   O(n^2 + m n) heap (the batch buffer holds max(n, ls_batch) points of
 *   n); each iteration costs n (the gradient) + ls_batch per line-search
 *   round evaluations.
 */
#ifndef PS_OPTIMIZE_LBFGS_H
#define PS_OPTIMIZE_LBFGS_H

#include <signal.h>
#include <stddef.h>

/* Evaluates f at count points Z[k * n .. k * n + n - 1] into F[k]. */
typedef void (*ps_lbfgs_batch_fn)(void *ctx, const double *Z, size_t count, double *F);

/* Called after every iteration (may be NULL). */
typedef void (*ps_lbfgs_progress_fn)(void *ctx, long iter, double f, double elapsed_s);

typedef struct {
    long max_iter;
    int memory;        /* stored (s, y) pairs, 1..32 (8 is usual)         */
    double fd_step;    /* forward-difference step in the box's units      */
    double ftol;       /* stop after two iterations improving by < ftol   */
    int ls_batch;      /* step lengths tried per line-search round (>= 1) */
} ps_lbfgs_opts;

#define PS_LBFGS_STOP_MAXITER 1
#define PS_LBFGS_STOP_FTOL 2
#define PS_LBFGS_STOP_NOSTEP 3
#define PS_LBFGS_STOP_INTERRUPT 4

typedef struct {
    long iters, evals;
    double f0, f;      /* start and final values                         */
    int stop;
} ps_lbfgs_result;

/* Minimises f over [0, 1]^n from z (clipped into the box first; the last
 * iterate, the lowest of the accepted points, is returned in z: a gradient
 * point may have scored lower, the caller keeps such a best itself).
 * Returns 0, or -1 (n = 0, memory outside 1..32, fd_step <= 0, ls_batch
 * < 1, max_iter < 0, out of memory). */
int ps_lbfgs_minimize(size_t n, double *z, const ps_lbfgs_opts *o, ps_lbfgs_batch_fn f,
                      void *ctx, const volatile sig_atomic_t *interrupt,
                      ps_lbfgs_progress_fn progress, void *progress_ctx, ps_lbfgs_result *r);

/* Name of a stop reason. */
const char *ps_lbfgs_stop_name(int stop);

#endif /* PS_OPTIMIZE_LBFGS_H */
