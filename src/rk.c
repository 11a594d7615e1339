/*
 * rk.c - explicit Runge-Kutta steps from Butcher tableaux (see rk.h).
 *
 * Tableaux (Hairer, Norsett & Wanner, Solving ODEs I, 2nd ed. 1993, II.1,
 * Table 1.1 / Butcher 2016, section 23):
 *   Euler:   c = (0),            b = (1)
 *   Heun:    c = (0, 1),         a21 = 1,                         b = (1/2, 1/2)
 *   Kutta 3: c = (0, 1/2, 1),    a21 = 1/2, a31 = -1, a32 = 2,    b = (1/6, 2/3, 1/6)
 *   RK4:     c = (0, 1/2, 1/2, 1), a21 = 1/2, a32 = 1/2, a43 = 1, b = (1/6, 1/3, 1/3, 1/6)
 */
#include "pedalsim/error.h"
#include "pedalsim/math.h"
#include "pedalsim/rk.h"

static const ps_rk_tableau tableaux[PS_RK_N_METHODS] = {
    {"euler", 1, 1, {{0.0}}, {1.0}, {0.0}, "forward Euler (HNW I, II.1)"},
    {"heun",
     2,
     2,
     {{0.0, 0.0}, {1.0, 0.0}},
     {0.5, 0.5},
     {0.0, 1.0},
     "Heun 1900, explicit trapezoid (HNW I, II.1, Table 1.1)"},
    {"rk3",
     3,
     3,
     {{0.0, 0.0, 0.0}, {0.5, 0.0, 0.0}, {-1.0, 2.0, 0.0}},
     {1.0 / 6.0, 2.0 / 3.0, 1.0 / 6.0},
     {0.0, 0.5, 1.0},
     "Kutta 1901, third order (HNW I, II.1, Table 1.1)"},
    {"rk4",
     4,
     4,
     {{0.0, 0.0, 0.0, 0.0}, {0.5, 0.0, 0.0, 0.0}, {0.0, 0.5, 0.0, 0.0}, {0.0, 0.0, 1.0, 0.0}},
     {1.0 / 6.0, 1.0 / 3.0, 1.0 / 3.0, 1.0 / 6.0},
     {0.0, 0.5, 0.5, 1.0},
     "Kutta 1901, the classic fourth-order method (HNW I, II.1, Table 1.1)"},
};

const ps_rk_tableau *ps_rk_tableau_get(int method)
{
    if (method < 0 || method >= PS_RK_N_METHODS) {
        return NULL;
    }
    return &tableaux[method];
}

static int name_eq(const char *a, const char *b)
{
    while (*a != '\0' && *a == *b) {
        a++;
        b++;
    }
    return *a == *b;
}

int ps_rk_method_from_name(const char *name)
{
    int i;
    if (name == NULL) {
        return -1;
    }
    for (i = 0; i < PS_RK_N_METHODS; i++) {
        if (name_eq(name, tableaux[i].name)) {
            return i;
        }
    }
    return -1;
}

int ps_rk_step(const ps_rk_tableau *t, ps_rk_work *w, ps_rk_rhs f, void *ctx, double h,
               double *x, size_t n, const double *k1)
{
    int s, j, rc;
    size_t i;
    if (t == NULL || w == NULL || f == NULL || x == NULL || n > PS_RK_MAX_N ||
        t->stages < 1 || t->stages > PS_RK_MAX_STAGES || !ps_isfinite(h)) {
        return PS_ERR_ARG;
    }
    if (k1 != NULL) {
        for (i = 0; i < n; i++) {
            w->k[0][i] = k1[i];
        }
    } else {
        rc = f(ctx, x, w->k[0]);
        if (rc != 0) {
            return rc;
        }
    }
    for (s = 1; s < t->stages; s++) {
        /* the stage's non-zero coefficients, times h */
        double ha[PS_RK_MAX_STAGES];
        int jj[PS_RK_MAX_STAGES], nz = 0;
        for (j = 0; j < s; j++) {
            if (t->a[s][j] != 0.0) {
                ha[nz] = h * t->a[s][j];
                jj[nz] = j;
                nz++;
            }
        }
        for (i = 0; i < n; i++) {
            double v = x[i];
            for (j = 0; j < nz; j++) {
                v += ha[j] * w->k[jj[j]][i];
            }
            w->xs[i] = v;
        }
        rc = f(ctx, w->xs, w->k[s]);
        if (rc != 0) {
            return rc;
        }
    }
    for (i = 0; i < n; i++) {
        double acc = 0.0;
        for (s = 0; s < t->stages; s++) {
            acc += t->b[s] * w->k[s][i];
        }
        x[i] += h * acc;
    }
    return PS_OK;
}
