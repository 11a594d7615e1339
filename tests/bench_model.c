/* bench_model.c - `make bench`: speed and footprint of the simulator step.
 *
 * Prints (figures, not pass/fail):
 *  - RK4 steps per second on one core for the ergometer, track and trainer
 *    models (1 ms; each step's built-in excitation, ps_excitation_builtin,
 *    is inside the timed loop), median of 7 runs of 20 000 steps each,
 *    from the thread's CPU time (the machine is shared: wall time would
 *    measure the neighbours) and, for reference, from wall time;
 *  - the real-time factor at 1 kHz (= steps/s / 1000);
 *  - the worst single-step time over a 60-s simulated run, as thread CPU
 *    time (what the step costs) and as wall clock around each ps_sim_step
 *    (which includes preemption by the other processes of a shared machine);
 *  - sizeof(ps_sim) (the caller-owned static RAM of one instance), of
 *    ps_model and ps_params; the core keeps no other mutable data;
 *  - the load average before and after, and the cost of the clock reads
 *    around each step in the worst-step runs (a CPU-time read is a system
 *    call; it is inside the per-step CPU figures, not the wall ones).
 * A warm-up run of 5000 steps precedes the timed runs of each model. Exit
 * status 1 (after the message) when an init or a step fails.
 * The step's stack depth from -fstack-usage is reported by
 * tests/bench-model-stack.sh. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "bench_util.h"
#include "pedalsim/error.h"
#include "pedalsim/excitation.h"
#include "pedalsim/sim.h"

static ps_sim sim;

static double now(clockid_t c)
{
    struct timespec t;
    clock_gettime(c, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static int cmp_double(const void *a, const void *b)
{
    const double x = *(const double *)a, y = *(const double *)b;
    return x < y ? -1 : (x > y ? 1 : 0);
}

/* Steps n times from the current state; returns 0 or -1. step_wall and
 * step_cpu (may be NULL) receive each step's wall and thread-CPU time. */
static int run(const ps_params *p, long n, double *step_wall, double *step_cpu)
{
    ps_inputs in = {{0.0}, {0.0}, 0.0};
    ps_outputs o = sim.out;
    long i;
    for (i = 0; i < n; i++) {
        double t0 = 0.0, c0 = 0.0;
        ps_excitation_builtin(p, o.crank_angle_rad, in.u);
        if (step_wall != NULL) {
            c0 = now(CLOCK_THREAD_CPUTIME_ID);
            t0 = now(CLOCK_MONOTONIC);
        }
        if (ps_sim_step(&sim, &in, &o) != PS_OK) {
            return -1;
        }
        if (step_wall != NULL) {
            step_wall[i] = now(CLOCK_MONOTONIC) - t0;
            step_cpu[i] = now(CLOCK_THREAD_CPUTIME_ID) - c0;
        }
    }
    return 0;
}

static int speed(ps_model_kind kind, const char *name)
{
    enum { RUNS = 7, N = 20000 };
    ps_params p;
    double cpu[RUNS], wall[RUNS];
    int r;
    ps_params_default(&p);
    if (ps_sim_init(&sim, &p, kind, 1e-3, PS_RK_RK4) != PS_OK || run(&p, 5000, NULL, NULL) != 0) {
        printf("%s: FAILED: warm-up run\n", name);
        return 1;
    }
    for (r = 0; r < RUNS; r++) {
        double c0, w0;
        if (ps_sim_init(&sim, &p, kind, 1e-3, PS_RK_RK4) != PS_OK) {
            printf("%s: FAILED: init\n", name);
            return 1;
        }
        c0 = now(CLOCK_THREAD_CPUTIME_ID);
        w0 = now(CLOCK_MONOTONIC);
        if (run(&p, N, NULL, NULL) != 0) {
            printf("%s: FAILED: step\n", name);
            return 1;
        }
        cpu[r] = (double)N / (now(CLOCK_THREAD_CPUTIME_ID) - c0);
        wall[r] = (double)N / (now(CLOCK_MONOTONIC) - w0);
    }
    qsort(cpu, RUNS, sizeof cpu[0], cmp_double);
    qsort(wall, RUNS, sizeof wall[0], cmp_double);
    printf("%-9s RK4 1 ms: %8.0f steps/s (step + built-in excitation; CPU time, median of %d x %d steps; min %.0f, max %.0f), "
           "%.0f steps/s wall; real-time factor at 1 kHz: %.0fx (%.2f us/step)\n",
           name, cpu[RUNS / 2], RUNS, N, cpu[0], cpu[RUNS - 1], wall[RUNS / 2],
           cpu[RUNS / 2] / 1000.0, 1e6 / cpu[RUNS / 2]);
    return 0;
}

static int worst_step(ps_model_kind kind, const char *name)
{
    const long n = 60000;
    double *t = malloc((size_t)n * sizeof *t), *c = malloc((size_t)n * sizeof *c), mean = 0.0;
    ps_params p;
    long i;
    if (t == NULL || c == NULL) {
        printf("%s: FAILED: out of memory\n", name);
        free(t);
        free(c);
        return 1;
    }
    ps_params_default(&p);
    if (ps_sim_init(&sim, &p, kind, 1e-3, PS_RK_RK4) != PS_OK || run(&p, n, t, c) != 0) {
        printf("%s: FAILED: run\n", name);
        free(t);
        free(c);
        return 1;
    }
    qsort(c, (size_t)n, sizeof c[0], cmp_double);
    printf("%-9s 60 s simulated, CPU time per step: median %.2f us, 99.99%% %.2f us, worst %.2f "
           "us\n",
           name, c[n / 2] * 1e6, c[n - n / 10000] * 1e6, c[n - 1] * 1e6);
    free(c);
    for (i = 0; i < n; i++) {
        mean += t[i];
    }
    mean /= (double)n;
    qsort(t, (size_t)n, sizeof t[0], cmp_double);
    printf("%-9s 60 s simulated (60000 steps, wall clock per step): mean %.2f us, median %.2f us, "
           "99.9%% %.2f us, 99.99%% %.2f us, worst %.1f us (period 1000 us); cadence at 60 s %.0f "
           "rpm\n",
           name, mean * 1e6, t[n / 2] * 1e6, t[n - n / 1000] * 1e6, t[n - n / 10000] * 1e6,
           t[n - 1] * 1e6, sim.out.cadence_rpm);
    free(t);
    return 0;
}

/* Median cost of the clock reads that worst_step() puts around a step:
 * CPU-time read, wall read, wall read, CPU-time read. */
static void clock_cost(void)
{
    enum { N = 20001 };
    static double cpu[N], wall[N];
    double lo, hi, mc, mw;
    long i;
    for (i = 0; i < N; i++) {
        const double c0 = now(CLOCK_THREAD_CPUTIME_ID), t0 = now(CLOCK_MONOTONIC);
        const double t1 = now(CLOCK_MONOTONIC);
        wall[i] = t1 - t0;
        cpu[i] = now(CLOCK_THREAD_CPUTIME_ID) - c0;
    }
    mc = ps_bench_median(cpu, N, &lo, &hi);
    mw = ps_bench_median(wall, N, &lo, &hi);
    printf("clock reads around a step (empty): median %.3f us in the CPU-time figure, %.3f us in "
           "the wall figure\n",
           mc * 1e6, mw * 1e6);
}

int main(void)
{
    int rc = 0;
    ps_bench_load_line("model", "before");
    printf("sizeof(ps_sim) = %zu bytes (one instance: model, state, RK stages, outputs); "
           "sizeof(ps_model) = %zu, sizeof(ps_params) = %zu, sizeof(ps_rk_work) = %zu\n",
           sizeof(ps_sim), sizeof(ps_model), sizeof(ps_params), sizeof(ps_rk_work));
    rc |= speed(PS_MODEL_ERGOMETER, "ergometer");
    rc |= speed(PS_MODEL_TRACK, "track");
    rc |= speed(PS_MODEL_TRAINER, "trainer");
    rc |= worst_step(PS_MODEL_ERGOMETER, "ergometer");
    rc |= worst_step(PS_MODEL_TRACK, "track");
    clock_cost();
    ps_bench_load_line("model", "after");
    return rc;
}
