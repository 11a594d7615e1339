/* test_model_convergence.c - the simulator's global error against a
 * fine-step reference shrinks by 2^p per halving of dt: RK4 ~16x, Kutta's
 * RK3 ~8x, Heun ~4x. Smooth set-ups (constant command torques, passive
 * moments, smooth friction / a rolling tyre above the low-speed band; no
 * excitation switching), so the measured order is the method's. The
 * track's drive efficiency is the default one, 0.977: its branch ("crank
 * drives" / "wheel drives", model.h) does not switch in that run. A switch
 * is a jump in the derivative, and a fixed step over it is first order:
 * the trainer's runs switch (from rest, and as its flywheel overruns the
 * slowing crank), so its orders are measured with an ideal drive, and the
 * switch's own effect is measured and bounded (documented in model.h). */
#include <math.h>

#include "pedalsim/error.h"
#include "pedalsim/sim.h"
#include "ps_test.h"

static ps_sim sim;

/* Runs t_end and copies the final q, q' (the mechanical state). */
static int run(const ps_params *p, ps_model_kind kind, int method, double dt, double t_end,
               double *xq, int *n)
{
    ps_inputs in = {{0.0}, {-15.0, 5.0, 1.0, 5.0, -8.0, -1.0}, 4.0};
    const long steps = lround(t_end / dt);
    long i;
    int k;
    if (ps_sim_init(&sim, p, kind, dt, method) != PS_OK) {
        return -1;
    }
    for (i = 0; i < steps; i++) {
        if (ps_sim_step(&sim, &in, NULL) != PS_OK) {
            return -1;
        }
    }
    *n = 2 * sim.model.nq;
    for (k = 0; k < *n; k++) {
        xq[k] = sim.x[k];
    }
    return 0;
}

static double max_diff(const double *a, const double *b, int n)
{
    double d = 0.0;
    int k;
    for (k = 0; k < n; k++) {
        if (fabs(a[k] - b[k]) > d) {
            d = fabs(a[k] - b[k]);
        }
    }
    return d;
}

/* Global error of method at dt0, dt0/2, dt0/4 against RK4 at dt0/32. */
static void errors(const ps_params *p, ps_model_kind kind, int method, double dt0, double t_end,
                   double e[3])
{
    double ref[2 * PS_MODEL_MAX_Q], x[2 * PS_MODEL_MAX_Q];
    int n = 0, i;
    PS_CHECK_EQ_INT(run(p, kind, PS_RK_RK4, dt0 / 32.0, t_end, ref, &n), 0);
    for (i = 0; i < 3; i++) {
        PS_CHECK_EQ_INT(run(p, kind, method, dt0 / (double)(1 << i), t_end, x, &n), 0);
        e[i] = max_diff(x, ref, n);
    }
}

static void check_order(const char *label, const ps_params *p, ps_model_kind kind, int method,
                        double dt0, double t_end, double lo, double hi)
{
    double e[3];
    errors(p, kind, method, dt0, t_end, e);
    PS_INFO("%s %s: max state error %.3e / %.3e / %.3e at dt %.4g / %.4g / %.4g s, ratios %.2f "
            "%.2f",
            label, ps_rk_tableau_get(method)->name, e[0], e[1], e[2], dt0, dt0 / 2, dt0 / 4,
            e[0] / e[1], e[1] / e[2]);
    PS_CHECK(e[1] / e[2] > lo && e[1] / e[2] < hi);
}

static void ergometer_orders(void)
{
    ps_params p;
    ps_params_default(&p);
    p.muscles_enable = 0.0; /* passive moments, friction and brake stay on */
    check_order("ergometer", &p, PS_MODEL_ERGOMETER, PS_RK_RK4, 4e-3, 1.0, 12.0, 20.0);
    check_order("ergometer", &p, PS_MODEL_ERGOMETER, PS_RK_RK3, 4e-3, 1.0, 6.0, 10.0);
    check_order("ergometer", &p, PS_MODEL_ERGOMETER, PS_RK_HEUN, 4e-3, 1.0, 3.0, 5.0);
}

static void track_orders(void)
{
    ps_params p;
    ps_params_default(&p);
    p.muscles_enable = 0.0;
    p.init_cadence_rpm = 60.0; /* rolling at 8.4 m/s: above the tyre's low-speed band;
                                  tyre damping on, so both wheels stay on the ground */
    check_order("track", &p, PS_MODEL_TRACK, PS_RK_RK4, 2e-3, 0.5, 12.0, 20.0);
    check_order("track", &p, PS_MODEL_TRACK, PS_RK_RK3, 2e-3, 0.5, 6.0, 10.0);
    check_order("track", &p, PS_MODEL_TRACK, PS_RK_HEUN, 2e-3, 0.5, 3.0, 5.0);
}

static void trainer_orders(void)
{
    ps_params p;
    double e[3];
    ps_params_default(&p);
    p.muscles_enable = 0.0;
    p.drive_efficiency = 1.0;
    check_order("trainer", &p, PS_MODEL_TRAINER, PS_RK_RK4, 4e-3, 1.0, 12.0, 20.0);
    check_order("trainer", &p, PS_MODEL_TRAINER, PS_RK_RK3, 4e-3, 1.0, 6.0, 10.0);
    check_order("trainer", &p, PS_MODEL_TRAINER, PS_RK_HEUN, 4e-3, 1.0, 3.0, 5.0);
    /* from rest with the default drive: it starts on the ideal branch (no
     * power through it) and switches to "crank drives": RK4 is then first
     * order (the same run with the ideal drive is the RK4 case above), at a
     * small error */
    p.drive_efficiency = 0.977;
    errors(&p, PS_MODEL_TRAINER, PS_RK_RK4, 4e-3, 1.0, e);
    PS_INFO("trainer, drive efficiency 0.977, rk4: max state error %.3e / %.3e / %.3e at dt "
            "4 / 2 / 1 ms, ratios %.2f %.2f",
            e[0], e[1], e[2], e[0] / e[1], e[1] / e[2]);
    PS_CHECK(e[1] / e[2] > 1.5 && e[1] / e[2] < 3.0);
    PS_CHECK_LE(e[2], 5e-5);
}

int main(void)
{
    PS_RUN(ergometer_orders);
    PS_RUN(track_orders);
    PS_RUN(trainer_orders);
    return ps_test_summary("model_convergence");
}
