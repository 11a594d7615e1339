/* test_rk.c - the Butcher-tableau Runge-Kutta methods: tableau order
 * conditions, measured convergence order on an ODE with a known solution,
 * first-stage reuse, argument and error handling. */
#include <math.h>
#include <string.h>

#include "pedalsim/error.h"
#include "pedalsim/rk.h"
#include "ps_test.h"

static void tableaux_satisfy_order_conditions(void)
{
    int m;
    for (m = 0; m < PS_RK_N_METHODS; m++) {
        const ps_rk_tableau *t = ps_rk_tableau_get(m);
        double sb = 0.0, bc = 0.0, bc2 = 0.0, bac = 0.0, bc3 = 0.0, bcac = 0.0, bac2 = 0.0,
               baac = 0.0;
        int i, j, k;
        PS_CHECK(t != NULL);
        if (t == NULL) {
            continue;
        }
        PS_CHECK_EQ_INT(ps_rk_method_from_name(t->name), m);
        for (i = 0; i < t->stages; i++) {
            double rs = 0.0;
            for (j = 0; j < t->stages; j++) {
                if (j >= i) {
                    PS_CHECK(t->a[i][j] == 0.0); /* explicit */
                }
                rs += t->a[i][j];
            }
            PS_CHECK_NEAR(rs, t->c[i], 1e-15);
            sb += t->b[i];
            bc += t->b[i] * t->c[i];
            bc2 += t->b[i] * t->c[i] * t->c[i];
            bc3 += t->b[i] * t->c[i] * t->c[i] * t->c[i];
            for (j = 0; j < t->stages; j++) {
                bac += t->b[i] * t->a[i][j] * t->c[j];
                bcac += t->b[i] * t->c[i] * t->a[i][j] * t->c[j];
                bac2 += t->b[i] * t->a[i][j] * t->c[j] * t->c[j];
                for (k = 0; k < t->stages; k++) {
                    baac += t->b[i] * t->a[i][j] * t->a[j][k] * t->c[k];
                }
            }
        }
        PS_CHECK_NEAR(sb, 1.0, 1e-15);
        if (t->order >= 2) {
            PS_CHECK_NEAR(bc, 0.5, 1e-15);
        }
        if (t->order >= 3) {
            PS_CHECK_NEAR(bc2, 1.0 / 3.0, 1e-15);
            PS_CHECK_NEAR(bac, 1.0 / 6.0, 1e-15);
        }
        if (t->order >= 4) {
            PS_CHECK_NEAR(bc3, 0.25, 1e-15);
            PS_CHECK_NEAR(bcac, 0.125, 1e-15);
            PS_CHECK_NEAR(bac2, 1.0 / 12.0, 1e-15);
            PS_CHECK_NEAR(baac, 1.0 / 24.0, 1e-15);
        }
        /* and not of the next order (the claimed order is the true one) */
        if (t->order == 1) {
            PS_CHECK(fabs(bc - 0.5) > 0.1);
        } else if (t->order == 2) {
            PS_CHECK(fabs(bc2 - 1.0 / 3.0) > 0.01 || fabs(bac - 1.0 / 6.0) > 0.01);
        } else if (t->order == 3) {
            PS_CHECK(fabs(bc3 - 0.25) > 0.01 || fabs(baac - 1.0 / 24.0) > 0.01);
        }
    }
    PS_CHECK(ps_rk_tableau_get(-1) == NULL && ps_rk_tableau_get(PS_RK_N_METHODS) == NULL);
    PS_CHECK(ps_rk_method_from_name("rk5") == -1 && ps_rk_method_from_name(NULL) == -1);
}

/* y1' = y1 (1 - y1) (logistic), y2' = y3, y3' = -y2 (oscillator). */
static int rhs(void *ctx, const double *x, double *xd)
{
    int *calls = (int *)ctx;
    (*calls)++;
    xd[0] = x[0] * (1.0 - x[0]);
    xd[1] = x[2];
    xd[2] = -x[1];
    return PS_OK;
}

static double run_error(int method, double h, int *calls)
{
    const double t_end = 2.0;
    const int n = (int)lround(t_end / h);
    ps_rk_work w;
    double x[3] = {0.1, 1.0, 0.0}, e0, e1, e2;
    int i;
    for (i = 0; i < n; i++) {
        PS_CHECK_EQ_INT(ps_rk_step(ps_rk_tableau_get(method), &w, rhs, calls, h, x, 3, NULL), PS_OK);
    }
    e0 = x[0] - 1.0 / (1.0 + 9.0 * exp(-t_end));
    e1 = x[1] - cos(t_end);
    e2 = x[2] + sin(t_end);
    return sqrt(e0 * e0 + e1 * e1 + e2 * e2);
}

static void measured_order_matches(void)
{
    int m;
    for (m = 0; m < PS_RK_N_METHODS; m++) {
        const ps_rk_tableau *t = ps_rk_tableau_get(m);
        int calls = 0;
        const double e1 = run_error(m, 0.02, &calls);
        const double e2 = run_error(m, 0.01, &calls);
        const double e3 = run_error(m, 0.005, &calls);
        const double r1 = e1 / e2, r2 = e2 / e3, expect = pow(2.0, t->order);
        PS_INFO("%-5s error %.3e %.3e %.3e, ratios %.2f %.2f (2^%d = %.0f)", t->name, e1, e2, e3,
                r1, r2, t->order, expect);
        PS_CHECK(r2 > 0.85 * expect && r2 < 1.15 * expect);
        PS_CHECK(r1 > 0.8 * expect && r1 < 1.2 * expect);
        PS_CHECK_EQ_INT(calls, t->stages * (100 + 200 + 400));
    }
}

static void first_stage_reuse_is_exact(void)
{
    ps_rk_work w;
    double x[3] = {0.3, 0.2, -0.1}, y[3], k1[3];
    int calls = 0, i;
    memcpy(y, x, sizeof x);
    for (i = 0; i < 10; i++) {
        PS_CHECK_EQ_INT(ps_rk_step(ps_rk_tableau_get(PS_RK_RK4), &w, rhs, &calls, 0.05, x, 3, NULL),
                        PS_OK);
        rhs(&calls, y, k1);
        PS_CHECK_EQ_INT(ps_rk_step(ps_rk_tableau_get(PS_RK_RK4), &w, rhs, &calls, 0.05, y, 3, k1),
                        PS_OK);
    }
    PS_CHECK(memcmp(x, y, sizeof x) == 0);
}

static int failing_rhs(void *ctx, const double *x, double *xd)
{
    int *calls = (int *)ctx;
    (void)x;
    xd[0] = 0.0;
    return ++(*calls) == 3 ? PS_ERR_SINGULAR : PS_OK;
}

static void errors_leave_state_unchanged(void)
{
    ps_rk_work w;
    double x[1] = {1.5};
    int calls = 0;
    PS_CHECK_EQ_INT(ps_rk_step(ps_rk_tableau_get(PS_RK_RK4), &w, failing_rhs, &calls, 0.1, x, 1, NULL),
                    PS_ERR_SINGULAR);
    PS_CHECK(x[0] == 1.5);
    PS_CHECK_EQ_INT(ps_rk_step(NULL, &w, rhs, &calls, 0.1, x, 1, NULL), PS_ERR_ARG);
    PS_CHECK_EQ_INT(ps_rk_step(ps_rk_tableau_get(PS_RK_RK4), &w, rhs, &calls, 0.1, x,
                               PS_RK_MAX_N + 1, NULL),
                    PS_ERR_ARG);
    PS_CHECK(x[0] == 1.5);
    /* a step size that is not finite: refused, x kept (NaN used to fill x) */
    PS_CHECK_EQ_INT(ps_rk_step(ps_rk_tableau_get(PS_RK_RK4), &w, rhs, &calls, NAN, x, 1, NULL),
                    PS_ERR_ARG);
    PS_CHECK_EQ_INT(ps_rk_step(ps_rk_tableau_get(PS_RK_RK4), &w, rhs, &calls, -INFINITY, x, 1,
                               NULL),
                    PS_ERR_ARG);
    PS_CHECK(x[0] == 1.5);
}

/* n = PS_RK_MAX_N is the largest system a step takes (rk.h: PS_ERR_ARG
 * only for n > PS_RK_MAX_N): PS_RK_MAX_N copies of y' = -y, one RK4 step
 * of h = 0.1 from 1 gives the degree-4 Taylor polynomial of exp(-0.1). */
static int decay_rhs(void *ctx, const double *x, double *xd)
{
    size_t i;
    (void)ctx;
    for (i = 0; i < PS_RK_MAX_N; i++) {
        xd[i] = -x[i];
    }
    return PS_OK;
}

static void largest_system(void)
{
    static ps_rk_work w;
    double x[PS_RK_MAX_N];
    const double h = 0.1, t4 = 1.0 - h + h * h / 2.0 - h * h * h / 6.0 + h * h * h * h / 24.0;
    size_t i;
    int ok = 1;
    for (i = 0; i < PS_RK_MAX_N; i++) {
        x[i] = 1.0;
    }
    PS_CHECK_EQ_INT(ps_rk_step(ps_rk_tableau_get(PS_RK_RK4), &w, decay_rhs, NULL, h, x,
                               PS_RK_MAX_N, NULL),
                    PS_OK);
    for (i = 0; i < PS_RK_MAX_N; i++) {
        ok &= fabs(x[i] - t4) <= 4e-16;
    }
    PS_CHECK(ok);
}

int main(void)
{
    PS_RUN(tableaux_satisfy_order_conditions);
    PS_RUN(measured_order_matches);
    PS_RUN(first_stage_reuse_is_exact);
    PS_RUN(errors_leave_state_unchanged);
    PS_RUN(largest_system);
    return ps_test_summary("rk");
}
