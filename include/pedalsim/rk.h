/*
 * pedalsim/rk.h - fixed-step explicit Runge-Kutta methods driven by their
 * Butcher tableaux.
 *
 * What it does
 *   One step x(t+h) = x + h * sum_i b_i k_i, k_i = f(x + h * sum_j a_ij k_j),
 *   for an autonomous right-hand side f (the simulator holds its inputs
 *   constant over a step, so time does not appear). Methods:
 *     PS_RK_EULER  forward Euler, order 1;
 *     PS_RK_HEUN   Heun's method (explicit trapezoid), order 2;
 *     PS_RK_RK3    Kutta's third-order method (1901), order 3;
 *     PS_RK_RK4    the classic fourth-order method (Kutta 1901), order 4.
 *   Tableaux as in Hairer, Norsett & Wanner, "Solving Ordinary Differential
 *   Equations I", 2nd ed., Springer 1993, section II.1, Table 1.1 (Heun,
 *   Kutta order 3, classic RK4) and Butcher, "Numerical Methods for Ordinary
 *   Differential Equations", 3rd ed., Wiley 2016, section 23.
 *
 * Memory and time
 *   The stage buffers live in the caller's ps_rk_work (PS_RK_MAX_STAGES x
 *   PS_RK_MAX_N doubles + one); no heap, no statics. A step costs s
 *   evaluations of f (s = stages; s - 1 when the caller passes k1) and
 *   O(s^2 n) flops.
 */
#ifndef PEDALSIM_RK_H
#define PEDALSIM_RK_H

#include <stddef.h>

#define PS_RK_MAX_STAGES 4
#define PS_RK_MAX_N 48

typedef enum {
    PS_RK_EULER = 0,
    PS_RK_HEUN = 1,
    PS_RK_RK3 = 2,
    PS_RK_RK4 = 3,
    PS_RK_N_METHODS = 4
} ps_rk_method;

typedef struct {
    const char *name;      /* "euler", "heun", "rk3", "rk4" (CLI names) */
    int stages;
    int order;
    double a[PS_RK_MAX_STAGES][PS_RK_MAX_STAGES]; /* strictly lower triangular */
    double b[PS_RK_MAX_STAGES];
    double c[PS_RK_MAX_STAGES];
    const char *source;
} ps_rk_tableau;

/* Right-hand side: xdot = f(x); returns PS_OK or a negative error, which
 * aborts the step (x is then left unchanged). */
typedef int (*ps_rk_rhs)(void *ctx, const double *x, double *xdot);

typedef struct {
    double k[PS_RK_MAX_STAGES][PS_RK_MAX_N];
    double xs[PS_RK_MAX_N];
} ps_rk_work;

/* The tableau of a method, NULL for an unknown one. */
const ps_rk_tableau *ps_rk_tableau_get(int method);

/* Method by its name ("rk4" ...), -1 for an unknown name. */
int ps_rk_method_from_name(const char *name);

/* One step of size h of x[0..n-1] in place. k1, if not NULL, is f(x) already
 * computed by the caller (first-same-as-last reuse); it is copied, so it may
 * alias nothing in w. h is any finite value (0 leaves x as it is, a
 * negative h steps backwards). x must not be w's stage state w->xs (not
 * checked). PS_OK; PS_ERR_ARG (NULL, n > PS_RK_MAX_N, h not finite); or the
 * first error of f, in which case x is unchanged. */
int ps_rk_step(const ps_rk_tableau *t, ps_rk_work *w, ps_rk_rhs f, void *ctx, double h,
               double *x, size_t n, const double *k1);

#endif /* PEDALSIM_RK_H */
