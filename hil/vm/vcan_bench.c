/*
 * vcan_bench.c - sustained frame rate on a vcan interface with zero receiver
 * drops. A figure-printing benchmark (run by tests/bench-vcan.sh through
 * hil/vm/run-in-vm.sh, so by `make bench`), not a pass/fail timing test.
 *
 * A sender (main thread) writes classic 8-byte frames on one CAN_RAW socket;
 * a receiver thread reads them on another socket of the same interface, with
 * SO_RXQ_OVFL reporting the frames the kernel dropped because the receiver's
 * queue was full (vcan has no transmit queue: overload shows up there only).
 * Each step lasts STEP seconds:
 *   1. flood: the sender writes as fast as it can;
 *   2. paced steps at fixed rates, frames due at each TICK (clock_nanosleep
 *      on absolute times, so no drift): 1000, 2000, 5000, 10000, ... frames/s
 *      up to the flood rate, then a bisection between the fastest clean step
 *      and the slowest failing one;
 *   3. the fastest clean rate again over three step lengths, 5 % lower each
 *      time it fails (at most 4 tries, else the result is 0), so the figure
 *      reported held for 3 STEP seconds.
 * A step is clean when the sender kept up (>= 98 % of the target), the
 * receiver got every frame and SO_RXQ_OVFL counted no drop. After each step
 * the sender pauses 50 ms, then writes a marker frame; the receiver answers
 * with its counts for the step, so the figures are exact.
 * Prints one table row per step and the summary line
 *   vcan_bench: sustained N frames/s with zero receiver drops ...
 *
 * Usage: vcan_bench [-i IFACE] [-d STEP_S] [-t TICK_US] [-b RCVBUF]
 *   IFACE    default vcan0
 *   STEP_S   seconds per step, 0.1..60, default 1
 *   TICK_US  pacing tick in microseconds, 100..100000, default 1000
 *   RCVBUF   receive buffer in bytes for SO_RCVBUF, 0 (kernel default) or
 *            1024..16777216, default 0
 * Exit status: 0 when the measurement ran, 1 when a socket failed, 2 on bad
 * usage. Under TCG the figures are the emulator's, not the host's.
 */
#include <errno.h>
#include <pthread.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/socket.h>
#include <time.h>
#include <unistd.h>

#include "vcan_sock.h"

#define BENCH_DATA_ID 0x100U
#define BENCH_MARK_ID 0x7FEU
#define BENCH_STOP_ID 0x7FFU
#define BENCH_MAX_STEPS 40U

typedef struct bench_rx {
    int fd;
    pthread_mutex_t mu;
    pthread_cond_t cv;
    uint32_t marked_step; /* step number of the last marker seen */
    uint64_t step_got;    /* data frames received in that step */
    uint32_t step_drops;  /* SO_RXQ_OVFL at that marker (cumulative) */
    int failed;
} bench_rx;

typedef struct bench_step {
    double target_fps; /* 0: flood */
    uint64_t sent, got;
    uint32_t drops;
    double tx_fps;
} bench_step;

static const char *bench_if = "vcan0";
static double bench_step_s = 1.0;
static long bench_tick_us = 1000;
static long bench_rcvbuf;

static void *bench_receiver(void *arg)
{
    bench_rx *rx = arg;
    uint64_t got = 0;
    uint32_t drops = 0;

    for (;;) {
        struct canfd_frame f;
        int n = vcan_recv(rx->fd, &f, 5000, &drops);

        if (n <= 0) {
            pthread_mutex_lock(&rx->mu);
            rx->failed = 1;
            pthread_cond_signal(&rx->cv);
            pthread_mutex_unlock(&rx->mu);
            return NULL;
        }
        if (f.can_id == BENCH_DATA_ID) {
            got++;
        } else if (f.can_id == BENCH_MARK_ID || f.can_id == BENCH_STOP_ID) {
            pthread_mutex_lock(&rx->mu);
            rx->marked_step = f.data[0];
            rx->step_got = got;
            rx->step_drops = drops;
            pthread_cond_signal(&rx->cv);
            pthread_mutex_unlock(&rx->mu);
            got = 0;
            if (f.can_id == BENCH_STOP_ID)
                return NULL;
        }
    }
}

static void bench_sleep_until(double t_s)
{
    struct timespec ts;

    ts.tv_sec = (time_t)t_s;
    ts.tv_nsec = (long)((t_s - (double)ts.tv_sec) * 1e9);
    while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, NULL) == EINTR) {
    }
}

/* Runs step number `no` at target_fps (0: flood); fills *st. Returns 0, -1. */
static int bench_run_step(int tx, bench_rx *rx, uint32_t no, double target_fps, bench_step *st)
{
    struct can_frame f;
    const double tick_s = (double)bench_tick_us * 1e-6;
    uint64_t sent = 0;
    double t0, next, dt;
    struct timespec deadline;
    uint32_t drops_before;
    int rc = 0;

    pthread_mutex_lock(&rx->mu);
    drops_before = rx->step_drops;
    pthread_mutex_unlock(&rx->mu);
    memset(&f, 0, sizeof f);
    f.can_id = BENCH_DATA_ID;
    f.len = 8;
    t0 = vcan_now_s();
    next = t0;
    for (;;) {
        const double now = vcan_now_s();
        uint64_t due;

        if (now - t0 >= bench_step_s)
            break;
        if (target_fps > 0.0) {
            due = (uint64_t)(target_fps * (now - t0)) + 1U;
        } else {
            due = sent + 64U;
        }
        while (sent < due) {
            memcpy(f.data, &sent, sizeof sent);
            if (vcan_send(tx, &f, (unsigned)CAN_MTU) != 0)
                return -1;
            sent++;
        }
        if (target_fps > 0.0) {
            next += tick_s;
            bench_sleep_until(next);
        }
    }
    dt = vcan_now_s() - t0;

    bench_sleep_until(vcan_now_s() + 0.05);
    memset(&f, 0, sizeof f);
    f.can_id = BENCH_MARK_ID;
    f.len = 1;
    f.data[0] = (uint8_t)no;
    if (vcan_send(tx, &f, (unsigned)CAN_MTU) != 0)
        return -1;
    (void)clock_gettime(CLOCK_REALTIME, &deadline);
    deadline.tv_sec += 10;
    pthread_mutex_lock(&rx->mu);
    while (rx->marked_step != (uint8_t)no && !rx->failed && rc == 0)
        rc = pthread_cond_timedwait(&rx->cv, &rx->mu, &deadline);
    st->target_fps = target_fps;
    st->sent = sent;
    st->got = rx->step_got;
    st->drops = rx->step_drops - drops_before;
    st->tx_fps = (double)sent / dt;
    rc = (rc != 0 || rx->failed) ? -1 : 0;
    pthread_mutex_unlock(&rx->mu);
    if (rc != 0)
        fprintf(stderr, "vcan_bench: the receiver did not answer step %u\n", (unsigned)no);
    return rc;
}

static int bench_clean(const bench_step *st)
{
    return st->drops == 0U && st->got == st->sent && st->tx_fps >= 0.98 * st->target_fps;
}

static void bench_print(const bench_step *st)
{
    char target[32];

    if (st->target_fps > 0.0)
        snprintf(target, sizeof target, "%.0f", st->target_fps);
    else
        snprintf(target, sizeof target, "flood");
    printf("  %10s %10llu %10.0f %10llu %10lu %10.2f  %s\n", target, (unsigned long long)st->sent,
           st->tx_fps, (unsigned long long)st->got, (unsigned long)st->drops,
           st->sent > 0U ? 100.0 * (double)(st->sent - st->got) / (double)st->sent : 0.0,
           bench_clean(st) ? "clean" : (st->tx_fps < 0.98 * st->target_fps ? "sender-limited" : "drops"));
}

static int bench_parse(const char *arg, double lo, double hi, double *out)
{
    char *end = NULL;
    double v;

    errno = 0;
    v = strtod(arg, &end);
    if (errno != 0 || end == arg || *end != '\0' || !(v >= lo && v <= hi))
        return -1;
    *out = v;
    return 0;
}

/* A whole number (decimal digits) in [lo, hi]: 0 and *out, else -1. */
static int bench_parse_whole(const char *arg, long lo, long hi, long *out)
{
    char *end = NULL;
    long v;

    errno = 0;
    v = strtol(arg, &end, 10);
    if (errno != 0 || end == arg || *end != '\0' || arg[0] == '+' || v < lo || v > hi)
        return -1;
    *out = v;
    return 0;
}

static int bench_usage(char opt, const char *val, const char *what)
{
    if (opt != 0)
        fprintf(stderr, "vcan_bench: -%c '%s': %s\n", opt, val, what);
    fprintf(stderr, "usage: vcan_bench [-i IFACE] [-d STEP_S 0.1..60] [-t TICK_US "
                    "100..100000] [-b RCVBUF 0|1024..16777216]\n");
    return -1;
}

static int bench_args(int argc, char **argv)
{
    int c;
    double v;
    long w;

    while ((c = getopt(argc, argv, "i:d:t:b:h")) != -1) {
        if (c == 'i') {
            bench_if = optarg;
        } else if (c == 'd') {
            if (bench_parse(optarg, 0.1, 60.0, &v) != 0)
                return bench_usage('d', optarg, "expected seconds, 0.1..60");
            bench_step_s = v;
        } else if (c == 't') {
            if (bench_parse_whole(optarg, 100, 100000, &w) != 0)
                return bench_usage('t', optarg, "expected whole microseconds, 100..100000");
            bench_tick_us = w;
        } else if (c == 'b') {
            if (bench_parse_whole(optarg, 0, 16777216, &w) != 0 || (w != 0 && w < 1024))
                return bench_usage('b', optarg, "expected whole bytes, 0 or 1024..16777216");
            bench_rcvbuf = w;
        } else {
            return bench_usage(0, "", "");
        }
    }
    if (optind != argc)
        return bench_usage(0, "", "");
    return 0;
}

int main(int argc, char **argv)
{
    static const double ladder[] = {1000, 2000, 5000, 10000, 20000, 50000, 100000, 200000,
                                    500000, 1000000};
    bench_rx rx;
    bench_step st, flood;
    pthread_t thr;
    double good = 0.0, bad = 0.0;
    uint32_t no = 0;
    int tx, rcvbuf = 0, i;
    socklen_t len = sizeof rcvbuf;

    if (bench_args(argc, argv) != 0)
        return 2;
    memset(&rx, 0, sizeof rx);
    tx = vcan_open_raw(bench_if, 0);
    rx.fd = vcan_open_raw(bench_if, 0);
    if (tx < 0 || rx.fd < 0)
        return 1;
    (void)vcan_set_filters(tx, NULL, 0U); /* the sender receives nothing */
    if (bench_rcvbuf > 0) {
        int want = (int)bench_rcvbuf;

        if (setsockopt(rx.fd, SOL_SOCKET, SO_RCVBUF, &want, sizeof want) != 0)
            fprintf(stderr, "vcan_bench: SO_RCVBUF %d: %s\n", want, strerror(errno));
    }
    (void)getsockopt(rx.fd, SOL_SOCKET, SO_RCVBUF, &rcvbuf, &len);
    pthread_mutex_init(&rx.mu, NULL);
    pthread_cond_init(&rx.cv, NULL);
    rx.marked_step = 0xFFU;
    if (pthread_create(&thr, NULL, bench_receiver, &rx) != 0) {
        fprintf(stderr, "vcan_bench: cannot start the receiver thread\n");
        return 1;
    }
    printf("vcan_bench: %s, %.1f s per step, %ld us ticks, receive buffer %d bytes (SO_RCVBUF)\n",
           bench_if, bench_step_s, bench_tick_us, rcvbuf);
    printf("  %10s %10s %10s %10s %10s %10s  %s\n", "target/s", "sent", "tx/s", "received",
           "dropped", "lost %", "verdict");
    if (bench_run_step(tx, &rx, no++, 0.0, &flood) != 0)
        return 1;
    bench_print(&flood);
    for (i = 0; i < (int)(sizeof ladder / sizeof ladder[0]) && ladder[i] < flood.tx_fps; i++) {
        if (bench_run_step(tx, &rx, no++, ladder[i], &st) != 0)
            return 1;
        bench_print(&st);
        if (!bench_clean(&st)) {
            bad = ladder[i];
            break;
        }
        good = ladder[i];
    }
    if (bad == 0.0 && bench_clean(&flood) == 0 && good < flood.tx_fps)
        bad = flood.tx_fps;
    while (bad > 0.0 && bad - good > 0.05 * bad && no < BENCH_MAX_STEPS) {
        double mid = (double)(long)((good + bad) / 200.0) * 100.0;

        if (bench_run_step(tx, &rx, no++, mid, &st) != 0)
            return 1;
        bench_print(&st);
        if (bench_clean(&st))
            good = mid;
        else
            bad = mid;
    }
    /* Confirm the result over three step lengths; back off 5 % while it fails. */
    if (!(flood.drops == 0U && flood.got == flood.sent)) {
        const double step_s = bench_step_s;
        int tries = 0;

        bench_step_s = 3.0 * step_s;
        while (good > 0.0 && no < BENCH_MAX_STEPS && tries++ < 4) {
            if (bench_run_step(tx, &rx, no++, good, &st) != 0)
                return 1;
            bench_print(&st);
            if (bench_clean(&st))
                break;
            good = tries < 4 ? (double)(long)(good * 0.95 / 100.0) * 100.0 : 0.0;
        }
        bench_step_s = step_s;
    }
    {
        struct can_frame f;

        memset(&f, 0, sizeof f);
        f.can_id = BENCH_STOP_ID;
        f.len = 1;
        (void)vcan_send(tx, &f, (unsigned)CAN_MTU);
    }
    (void)pthread_join(thr, NULL);
    if (flood.drops == 0U && flood.got == flood.sent)
        good = flood.tx_fps;
    printf("vcan_bench: sustained %.0f frames/s with zero receiver drops (confirmed over %.1f s, "
           "bursts every %ld us); flood %.0f frames/s sent, %.2f %% dropped\n",
           good, 3.0 * bench_step_s, bench_tick_us, flood.tx_fps,
           flood.sent > 0U ? 100.0 * (double)(flood.sent - flood.got) / (double)flood.sent : 0.0);
    (void)close(tx);
    (void)close(rx.fd);
    return 0;
}
