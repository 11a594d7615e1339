/* bench_can_stream.c - cost of the CAN stream per loop period on this
 * machine: ps_can_tx_step (schedule, accumulators, packing, CRC) and
 * ps_can_rx_accept (validation, decoding). Prints figures; asserts nothing
 * about time (a benchmark, not a timed test).
 *
 * Method: a 1-kHz rider stream (90 rpm, 40 N*m) through a transmitter,
 * 20 000 steps of warm-up, then REPS runs of TX_STEPS steps, each timed with
 * the thread's CPU time (tests/bench_util.h); the receiver runs REPS times
 * over one recorded stream of RX_STEPS steps, re-initialised before each run
 * so every run accepts the same frames. Printed: median (min..max) ns per
 * step / per frame over the runs, the frame counts (the results consumed)
 * and the load average before and after. Exit status 1 (with a message)
 * when an init fails or a run's counts differ from the first run's. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "bench_util.h"
#include "pedalsim/can_stream.h"
#include "pedalsim/error.h"

#define REPS 7
#define TX_STEPS 300000L
#define RX_STEPS 100000L
#define WARM_STEPS 20000L

static void rider_at(long t, ps_outputs *o)
{
    o->step = (uint64_t)t;
    o->t_s = (double)t * 1e-3;
    o->crank_angle_rad = 1.3 + 9.42 * o->t_s;
    o->crank_torque_total_Nm = 40.0;
    o->crank_power_W = 376.8;
}

/* Steps [from, from + n) through tx; returns the frames produced. When log
 * is not NULL the frames (at most cap) and their steps are recorded there. */
static long tx_run(ps_can_tx *tx, long from, long n, ps_can_frame *log, uint64_t *tick, long cap,
                   long *nlog)
{
    ps_can_frame fr[PS_CAN_TX_MAX_FRAMES];
    ps_outputs o;
    ps_can_status st;
    long t, frames = 0;
    size_t k, nf;
    memset(&o, 0, sizeof o);
    memset(&st, 0, sizeof st);
    for (t = from; t < from + n; t++) {
        rider_at(t, &o);
        (void)ps_can_tx_step(tx, &o, &st, fr, PS_CAN_TX_MAX_FRAMES, &nf);
        frames += (long)nf;
        for (k = 0; log != NULL && k < nf && *nlog < cap; k++) {
            tick[*nlog] = (uint64_t)t;
            log[(*nlog)++] = fr[k];
        }
    }
    return frames;
}

int main(void)
{
    ps_can_tx_config tc;
    ps_can_rx_config rc;
    ps_can_tx tx;
    ps_can_rx rx;
    ps_can_db_phys p;
    double tx_ns[REPS], txf_ns[REPS], rx_ns[REPS], m, lo, hi, m2, lo2, hi2;
    long frames[REPS], accepted[REPS], nlog = 0, i;
    const long cap = RX_STEPS * PS_CAN_TX_MAX_FRAMES;
    ps_can_frame *log = malloc(sizeof *log * (size_t)cap);
    uint64_t *tick = malloc(sizeof *tick * (size_t)cap);
    size_t nm;
    int r, status = 0;

    ps_bench_load_line("can_stream", "before");
    ps_can_tx_config_default(&tc);
    ps_can_rx_config_default(&rc);
    rc.accept_mask = PS_CAN_RX_MASK_TRAINER;
    if (log == NULL || tick == NULL) {
        printf("can_stream: FAILED: out of memory for the recorded stream\n");
        return 1;
    }
    if (ps_can_tx_init(&tx, &tc) != PS_OK || ps_can_rx_init(&rx, &rc) != PS_OK) {
        printf("can_stream: FAILED: ps_can_tx_init / ps_can_rx_init refused the defaults\n");
        return 1;
    }
    (void)tx_run(&tx, 0, WARM_STEPS, NULL, NULL, 0, NULL);
    for (r = 0; r < REPS; r++) {
        const long from = WARM_STEPS + (long)r * TX_STEPS;
        const double c0 = ps_bench_cpu_s();
        double el;
        frames[r] = tx_run(&tx, from, TX_STEPS, NULL, NULL, 0, NULL);
        el = ps_bench_cpu_s() - c0;
        tx_ns[r] = 1e9 * el / (double)TX_STEPS;
        txf_ns[r] = frames[r] > 0 ? 1e9 * el / (double)frames[r] : 0.0;
    }
    /* receive: one stream recorded, then timed through the trainer's
     * receiver (re-initialised per run: same frames, same verdicts) */
    (void)ps_can_tx_init(&tx, &tc);
    (void)tx_run(&tx, 0, RX_STEPS, log, tick, cap, &nlog);
    for (r = 0; r < REPS; r++) {
        double c0;
        accepted[r] = 0;
        (void)ps_can_rx_init(&rx, &rc);
        c0 = ps_bench_cpu_s();
        for (i = 0; i < nlog; i++) {
            accepted[r] += ps_can_rx_accept(&rx, &log[i], tick[i], &nm, &p, NULL) == PS_OK;
        }
        rx_ns[r] = 1e9 * (ps_bench_cpu_s() - c0) / (double)nlog;
        if (accepted[r] != accepted[0]) {
            printf("can_stream: FAILED: receive run %d accepted %ld frames, run 0 %ld\n", r,
                   accepted[r], accepted[0]);
            status = 1;
        }
    }
    free(log);
    free(tick);
    m = ps_bench_median(tx_ns, REPS, &lo, &hi);
    m2 = ps_bench_median(txf_ns, REPS, &lo2, &hi2);
    printf("can_stream: ps_can_tx_step ns_per_step %.0f (%.0f..%.0f) ns_per_frame %.0f "
           "(%.0f..%.0f); thread CPU time, median (min..max) of %d runs of %ld steps "
           "(%ld frames in the first)\n",
           m, lo, hi, m2, lo2, hi2, REPS, TX_STEPS, frames[0]);
    m = ps_bench_median(rx_ns, REPS, &lo, &hi);
    printf("can_stream: ps_can_rx_accept ns_per_frame %.0f (%.0f..%.0f); thread CPU time, median "
           "(min..max) of %d runs over %ld frames (%ld accepted, the rest not for the trainer)\n",
           m, lo, hi, REPS, nlog, accepted[0]);
    ps_bench_load_line("can_stream", "after");
    return status;
}
