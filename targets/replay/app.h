/*
 * app.h - the portable firmware application: what the pedalsim image does
 * on any platform that implements pedalsim/port.h. The Cortex-M7 image
 * (targets/cortex-m7) and the host twin (targets/host-ref) link the same
 * object code of these files, so their output can be compared byte for
 * byte (tests/test-cortex-m7.sh).
 *
 * Commands (the platform's command line; "" = "replay"):
 *   hello [STATUS]   print one line, exit with STATUS (default 0): proves
 *                    console and exit-status plumbing.
 *   selftest         deterministic core payloads, one line per result, in
 *                    exact form (IEEE bits + %.17g text): the formatter, the
 *                    math library over a fixed input set, the ring and the
 *                    port's CAN path in loopback. Exit 0 when the on-target
 *                    checks pass.
 *   replay           the scenario (pedalsim/scenario.h): every CAN frame as
 *                    a candump line, then the summary.
 *   bench STEPS [scenario|sim]   STEPS simulation steps, each between the
 *                    marker calls ps_app_bench_begin/end (instruction
 *                    counting under QEMU): the whole scenario step or
 *                    ps_sim_step alone; no per-step output.
 *   tick STEPS PERIOD_US   STEPS scenario steps paced by the port's step
 *                    tick (the firmware main loop): same frames as replay,
 *                    plus overruns and step compute time ('#' line).
 * Lines starting with '#' carry platform-specific facts (timings, stack);
 * comparisons ignore them. Exit statuses: 0 ok, 1 a check failed, 2 bad
 * command line.
 *
 * Memory: all state is in statically allocated objects (the scenario
 * instance ps_app_scenario is the largest); the main stack holds only
 * per-call frames. No heap.
 */
#ifndef PS_APP_H
#define PS_APP_H

#include <stdint.h>

#include "pedalsim/fmt.h"
#include "pedalsim/scenario.h"

#define PS_APP_EXIT_OK 0
#define PS_APP_EXIT_FAIL 1
#define PS_APP_EXIT_USAGE 2

/* Run one command line; returns the exit status. */
int ps_app_main(const char *cmdline);

/* 1 when the last ps_app_main printed the usage line (a bad command line),
 * 0 otherwise: `hello 2` also exits with PS_APP_EXIT_USAGE's value. */
int ps_app_usage_printed(void);

/* Console helpers for the app's files. */
void ps_app_puts(const char *s);

/* One output line under construction (at most PS_APP_LINE_MAX - 2 chars). */
#define PS_APP_LINE_MAX 192u
typedef struct {
    char text[PS_APP_LINE_MAX];
    ps_fmt_buf b;
} ps_app_line;

/* Start a line with its tag word ("math", "can", "summary", ...). */
void ps_app_line_start(ps_app_line *l, const char *tag);
/* Append " word". */
void ps_app_line_str(ps_app_line *l, const char *word);
/* Append " <decimal>". */
void ps_app_line_u64(ps_app_line *l, uint64_t v);
void ps_app_line_i64(ps_app_line *l, int64_t v);
/* Append " <16 hex digits of the IEEE bits>" only. */
void ps_app_line_bits(ps_app_line *l, double x);
/* Append " <%.17g text> <16 hex digits>": exact and readable. */
void ps_app_line_double(ps_app_line *l, double x);
/* Terminate with '\n' and write it. A line that overflowed is replaced by
 * "error: line too long (TAG)"; returns PS_OK or PS_ERR_LENGTH. */
int ps_app_line_end(ps_app_line *l);

/* Deterministic pseudo-random numbers (xorshift64*): the same sequence on
 * every target, for the self-test input sets. */
typedef struct {
    uint64_t s;
} ps_app_rng;
void ps_app_rng_seed(ps_app_rng *r, uint64_t seed);
uint64_t ps_app_rng_u64(ps_app_rng *r);
/* Uniform double in [lo, hi) from 53 random bits (exact arithmetic: the
 * same bits everywhere). */
double ps_app_rng_uniform(ps_app_rng *r, double lo, double hi);

/* Marker functions around each benchmarked step (never inlined, so an
 * instruction counter can find them by address; see tests/bench-cortex-m7.sh). */
void ps_app_bench_begin(void);
void ps_app_bench_end(void);

/* The application's one scenario instance (the largest object:
 * 7,536 B on the Cortex-M7, `replay`'s "# sizes" line), shared by replay,
 * bench and tick, which never run together. */
extern ps_scenario ps_app_scenario;

/* Commands (one file each). */
int ps_app_selftest(void);
int ps_app_replay(void);
int ps_app_bench(unsigned long steps, int sim_only);
int ps_app_tick(unsigned long steps, unsigned long period_us);

#endif /* PS_APP_H */
