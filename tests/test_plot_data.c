/*
 * test_plot_data.c - the per-revolution summary of targets/linux/plot_data.h
 * on synthetic trajectories: a torque falling with cadence gives its
 * intercepts and power apex; a torque rising with cadence, or revolutions
 * all at one cadence, give no C0 or Pmax (earlier printed as 0 rpm, 0 W).
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "../targets/linux/plot_data.h"
#include "ps_test.h"

#define N 2001

/* Five revolutions in 2000 samples; cadence c0 + c1 * s (s = k / N), torque
 * t0 + t1 * cadence. */
static void synth(ps_plot_data *d, double *crank, double *cad, double *trq, double *pw,
                  double c0, double c1, double t0, double t1)
{
    size_t k;
    memset(d, 0, sizeof *d);
    d->n = N;
    d->crank_rad = crank;
    d->cadence_rpm = cad;
    d->crank_torque_Nm = trq;
    d->power_W = pw;
    for (k = 0; k < N; k++) {
        const double s = (double)k / (double)N;
        crank[k] = 5.0 * 6.283185307179586 * s + 0.1;
        cad[k] = c0 + c1 * s;
        trq[k] = t0 + t1 * cad[k];
        pw[k] = trq[k] * cad[k] * 6.283185307179586 / 60.0;
    }
}

static double crank[N], cad[N], trq[N], pw[N];

static void falling_torque_has_apex(void)
{
    ps_plot_data d;
    ps_plot_revs rv;
    synth(&d, crank, cad, trq, pw, 60.0, 100.0, 200.0, -1.0);
    ps_plot_revolutions(&d, &rv);
    PS_CHECK_EQ_INT(rv.n_rev, 4);
    PS_CHECK(rv.falling);
    PS_CHECK_NEAR(rv.t0_Nm, 200.0, 1e-6);
    PS_CHECK_NEAR(rv.slope_Nm_rpm, 1.0, 1e-9);
    PS_CHECK_NEAR(rv.c0_rpm, 200.0, 1e-6);
    PS_CHECK_NEAR(rv.copt_rpm, 100.0, 1e-6);
}

static void rising_or_flat_torque_has_no_apex(void)
{
    ps_plot_data d;
    ps_plot_revs rv;
    synth(&d, crank, cad, trq, pw, 60.0, 100.0, 50.0, 0.5);
    ps_plot_revolutions(&d, &rv);
    PS_CHECK_EQ_INT(rv.n_rev, 4);
    PS_CHECK(!rv.falling);
    PS_CHECK(rv.slope_Nm_rpm < 0.0);
    PS_CHECK(rv.c0_rpm == 0.0 && rv.pmax_W == 0.0 && rv.copt_rpm == 0.0);
    synth(&d, crank, cad, trq, pw, 90.0, 0.0, 150.0, 0.0); /* one cadence */
    ps_plot_revolutions(&d, &rv);
    PS_CHECK_EQ_INT(rv.n_rev, 4);
    PS_CHECK(!rv.falling);
    PS_CHECK(rv.slope_Nm_rpm == 0.0 && !signbit(rv.slope_Nm_rpm));
}

int main(void)
{
    PS_RUN(falling_torque_has_apex);
    PS_RUN(rising_or_flat_torque_has_no_apex);
    return ps_test_summary("plot_data");
}
