/*
 * bench_math.c - time per call of the pedalsim math functions, next to
 * glibc's (`make bench`; figures only, nothing asserted).
 *
 * Method, per function (row):
 *  - the inputs: a fixed array of 4096 values from the row's range (the same
 *    array for both libraries);
 *  - warm-up and calibration: each of the two functions runs over the array
 *    until 10 ms of thread CPU time have passed; from that rate, the number
 *    of passes over the array that makes one timed run about 20 ms;
 *  - REPS runs of that fixed work for each library, interleaved (pedalsim,
 *    glibc, then glibc, pedalsim, ...) so that a change of the machine's
 *    load during the row falls on both; each run is timed with the thread's
 *    CPU time (CLOCK_THREAD_CPUTIME_ID, two reads around the whole run), so
 *    time spent waiting for a CPU on the shared machine is not counted;
 *  - printed: the median ns per call and its min..max over the runs for each
 *    library, and the median (min..max) of the per-pair ratio pedalsim /
 *    glibc (run r of one against run r of the other, measured back to back).
 * Both are called through a function pointer, so neither is inlined; every
 * result is summed and the sum stored to a volatile, so no call can be
 * optimised away. The core library is built with the product's flags.
 *
 * Output: a header, then one line per row:
 *   math: NAME RANGE ps_ns M (LO..HI) glibc_ns M (LO..HI) ratio M (LO..HI)
 * (wrap_pi has no glibc twin: ps_ns only; sqrt_portable is set against
 * glibc's sqrt), and the load
 * average before and after.
 */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>

#include "bench_util.h"
#include "pedalsim/math.h"

#define NIN 4096
#define REPS 9

static double in_a[NIN], in_b[NIN];
static volatile double sink;

static uint64_t rng = 88172645463325252u;
static double uni(double a, double b)
{
    rng ^= rng << 13;
    rng ^= rng >> 7;
    rng ^= rng << 17;
    return a + (b - a) * ((double)(rng >> 11) * 0x1p-53);
}

typedef double (*fn1)(double);
typedef double (*fn2)(double, double);

/* One function under test: unary (f1) or binary (f2). */
typedef struct fn {
    fn1 f1;
    fn2 f2;
} fn;

/* `passes` passes over the inputs; returns the thread CPU time in seconds. */
static double run_passes(fn f, long passes)
{
    double acc = 0.0, t0 = ps_bench_cpu_s(), t;
    long p;
    int i;
    for (p = 0; p < passes; p++) {
        if (f.f1 != NULL) {
            for (i = 0; i < NIN; i++) {
                acc += f.f1(in_a[i]);
            }
        } else {
            for (i = 0; i < NIN; i++) {
                acc += f.f2(in_a[i], in_b[i]);
            }
        }
    }
    t = ps_bench_cpu_s() - t0;
    sink = acc;
    return t;
}

/* Warm-up, then the number of passes that takes about 20 ms. */
static long calibrate(fn f)
{
    long passes = 0;
    double t = 0.0;
    do {
        t += run_passes(f, 1);
        passes++;
    } while (t < 0.01);
    passes = (long)(0.02 * (double)passes / t) + 1;
    return passes;
}

static double ns_per_call(double t_s, long passes)
{
    return t_s / ((double)passes * NIN) * 1e9;
}

static void row(const char *name, const char *range, fn ours, fn libm)
{
    double a[REPS], b[REPS], q[REPS], am, alo, ahi, bm, blo, bhi, qm, qlo, qhi;
    const int has_libm = libm.f1 != NULL || libm.f2 != NULL;
    const long pa = calibrate(ours), pb = has_libm ? calibrate(libm) : 0;
    int r;
    for (r = 0; r < REPS; r++) {
        if (r % 2 == 0 || !has_libm) {
            a[r] = ns_per_call(run_passes(ours, pa), pa);
            if (has_libm) {
                b[r] = ns_per_call(run_passes(libm, pb), pb);
            }
        } else {
            b[r] = ns_per_call(run_passes(libm, pb), pb);
            a[r] = ns_per_call(run_passes(ours, pa), pa);
        }
        q[r] = has_libm ? a[r] / b[r] : 0.0;
    }
    am = ps_bench_median(a, REPS, &alo, &ahi);
    printf("math: %-13s %-18s ps_ns %6.2f (%.2f..%.2f)", name, range, am, alo, ahi);
    if (has_libm) {
        bm = ps_bench_median(b, REPS, &blo, &bhi);
        qm = ps_bench_median(q, REPS, &qlo, &qhi);
        printf("  glibc_ns %6.2f (%.2f..%.2f)  ratio %.2f (%.2f..%.2f)", bm, blo, bhi, qm, qlo,
               qhi);
    }
    printf("\n");
    fflush(stdout);
}

static void row1(const char *name, const char *range, fn1 ours, fn1 libm)
{
    const fn o = {ours, NULL}, l = {libm, NULL};
    row(name, range, o, l);
}

static void row2(const char *name, const char *range, fn2 ours, fn2 libm)
{
    const fn o = {NULL, ours}, l = {NULL, libm};
    row(name, range, o, l);
}

static void fill(double a, double b, double c, double d)
{
    int i;
    for (i = 0; i < NIN; i++) {
        in_a[i] = uni(a, b);
        in_b[i] = uni(c, d);
    }
}

static double ps_sincos_sum(double x)
{
    double s, c;
    ps_sincos(x, &s, &c);
    return s + c;
}

static double libm_sincos_sum(double x)
{
    return sin(x) + cos(x);
}

int main(void)
{
    const double t0 = ps_bench_wall_s();
    ps_bench_load_line("math", "before");
    printf("math: ns per call (thread CPU time), median (min..max) of %d runs of ~20 ms over %d "
           "inputs, pedalsim and glibc interleaved; ratio = pedalsim / glibc, per pair\n",
           REPS, NIN);
    fill(-10.0, 10.0, 0, 1);
    row1("sin", "[-10,10]", ps_sin, sin);
    row1("cos", "[-10,10]", ps_cos, cos);
    row1("sincos", "[-10,10]", ps_sincos_sum, libm_sincos_sum);
    fill(-1e5, 1e5, 0, 1);
    row1("sin", "[-1e5,1e5]", ps_sin, sin);
    fill(1e7, 1e300, 0, 1);
    row1("sin", "[1e7,1e300]", ps_sin, sin);
    fill(-1e5, 1e5, 0, 1);
    row1("wrap_pi", "[-1e5,1e5]", ps_wrap_pi, NULL);
    fill(-20.0, 20.0, -20.0, 20.0);
    row1("atan", "[-20,20]", ps_atan, atan);
    row2("atan2", "[-20,20]^2", ps_atan2, atan2);
    fill(-700.0, 700.0, 0, 1);
    row1("exp", "[-700,700]", ps_exp, exp);
    fill(1e-5, 1e5, 0, 1);
    row1("log", "[1e-5,1e5]", ps_log, log);
    fill(1e-300, 100.0, -5.0, 5.0);
    row2("pow", "(0,100]x[-5,5]", ps_pow, pow);
    row1("sqrt", "[0,100]", ps_sqrt, sqrt);
    row1("sqrt_portable", "[0,100]", ps_sqrt_portable, sqrt);
    fill(-1e6, 1e6, 0.1, 10.0);
    row1("floor", "[-1e6,1e6]", ps_floor, floor);
    row1("round", "[-1e6,1e6]", ps_round, round);
    row2("fmod", "[-1e6,1e6]x[.1,10]", ps_fmod, fmod);
    ps_bench_load_line("math", "after");
    printf("math: %.1f s wall\n", ps_bench_wall_s() - t0);
    return 0;
}
