/*
 * bench_util.h - clocks, statistics and machine state for the benchmark
 * programs tests/bench_*.c (hosted, header-only; `make bench`).
 *
 * The reference machine has 2 cores shared with other work, so:
 *  - a cost is timed with the calling thread's CPU time
 *    (CLOCK_THREAD_CPUTIME_ID): unlike the wall clock it does not run on
 *    while the thread waits for a CPU; caches and memory bandwidth are still
 *    shared, so a loaded machine still shows in the figures;
 *  - every figure is a median over repetitions, printed with its min..max;
 *  - the load average is printed before and after (ps_bench_load_line).
 * CLOCK_THREAD_CPUTIME_ID is a system call (a few hundred ns): read it
 * around a batch of work, not around each call being measured.
 */
#ifndef PS_BENCH_UTIL_H
#define PS_BENCH_UTIL_H

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

/* CPU time of the calling thread, seconds. */
static inline double ps_bench_cpu_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* CLOCK_MONOTONIC, seconds. */
static inline double ps_bench_wall_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static inline int ps_bench_cmp_double(const void *a, const void *b)
{
    const double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* Sorts v[0..n-1] in place (n >= 1) and returns its median (the mean of
 * the two middle values for an even n); *lo and *hi get the extremes. */
static inline double ps_bench_median(double *v, size_t n, double *lo, double *hi)
{
    qsort(v, n, sizeof v[0], ps_bench_cmp_double);
    *lo = v[0];
    *hi = v[n - 1];
    return n % 2u ? v[n / 2u] : 0.5 * (v[n / 2u - 1u] + v[n / 2u]);
}

/* Prints "<prog>: <when>: load average A B C, N CPUs online" from
 * /proc/loadavg (or "load average unknown"). */
static inline void ps_bench_load_line(const char *prog, const char *when)
{
    char buf[128] = "";
    FILE *f = fopen("/proc/loadavg", "r");
    double a = 0.0, b = 0.0, c = 0.0;
    const long cpus = sysconf(_SC_NPROCESSORS_ONLN);
    int got = 0;
    if (f != NULL) {
        if (fgets(buf, (int)sizeof buf, f) != NULL && sscanf(buf, "%lf %lf %lf", &a, &b, &c) == 3) {
            got = 1;
        }
        fclose(f);
    }
    if (got) {
        printf("%s: %s: load average %.2f %.2f %.2f, %ld CPUs online\n", prog, when, a, b, c, cpus);
    } else {
        printf("%s: %s: load average unknown, %ld CPUs online\n", prog, when, cpus);
    }
}

#endif
