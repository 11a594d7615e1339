/*
 * run.h - the runner of `pedalsim run` (targets/linux): everything one run
 * owns, and the work of one loop period.
 *
 * One period (ps_run_period), in this order, all on the loop thread,
 * without allocation, formatted output or file I/O:
 *   0. scenario: the events due at this period, rider ramps, App frames
 *      (run_hil.h), when --scenario is given;
 *   1. receive: up to rx_max frames from the backend (data, error and
 *      remote frames alike: one receive call each), each data frame validated by the
 *      core's receiver (pedalsim/can_stream.h ps_can_rx_accept); accepted
 *      Control frames are applied to the run state (run_state.h), other
 *      accepted messages are counted; rejected ones are counted by reason
 *      (a BrakeCommand or AppUser the trainer plant refuses is such a
 *      rejection, run_trainer.h "Refused frames").
 *      Frames beyond rx_max wait for the next period (a flood cannot stall
 *      the loop: the kernel queue overflows instead, counted by SO_RXQ_OVFL);
 *   2. simulate: the trainer plant's fallback rule (run_trainer.h), then
 *      ps_run_state_period (one simulator step when RUNNING);
 *   3. transmit: after a re-initialisation of the simulator (run_state.h
 *      `inits` changed: a RESET, a START from IDLE with a new Model or
 *      Table) the accumulators re-base first (ps_can_tx_rebase); then
 *      ps_can_tx_step decides the frames due at this tick and fills
 *      them from the outputs and the status (state, faults, counters, the
 *      timing figures of the periods since the last Timing frame); each is
 *      sent without blocking, a refused one counted per message;
 *   3b. with --lockstep: wait for the controller's BrakeCommand after a
 *      period that sent CrankMotion (run_hil.h); a stop request (SIGINT /
 *      SIGTERM, stop_request) ends the wait at once;
 *   4. log: one CSV row every csv_every periods into the writer's ring.
 *
 * When the loop ends (--duration, scenario end, SIGINT / SIGTERM),
 * ps_run_final_status sends one last Status frame out of schedule with
 * State STOPPED (FAULT if the simulation faulted), the alive counter
 * continuing (pedalsim/can_stream.h ps_can_tx_final_status): a supervising
 * controller learns at once that the rider is gone. Its timestamp is one
 * period after the last period's in --fast mode, the wall clock otherwise.
 *
 * Timestamps of logged frames: in --fast mode the runner's simulated clock,
 * (tick + 1) * period (equal to the simulation time t_s of the values the
 * frames carry while the simulation runs from start-up without stopping);
 * otherwise the wall-clock time of the period's wake-up, as candump writes
 * it: CLOCK_REALTIME read once at start plus the CLOCK_MONOTONIC time since
 * (so a clock step during the run does not make the log jump).
 */
#ifndef PS_RUN_H
#define PS_RUN_H

#include <signal.h>
#include <stdint.h>

#include "can_backend.h"
#include "logwriter.h"
#include "pedalsim/can_stream.h"
#include "rider_file.h"
#include "rider_source.h"
#include "rt_loop.h"
#include "run_hil.h"
#include "run_opts.h"
#include "run_state.h"

/* CSV columns (run_csv.c). */
#define PS_RUN_CSV_COLS 47
extern const char *const ps_run_csv_cols[PS_RUN_CSV_COLS];

/* Sums over the periods since the last Timing frame. */
typedef struct {
    uint64_t n_lat, n_comp;
    int64_t sum_lat_ns, max_lat_ns, sum_comp_ns, max_comp_ns;
} ps_run_window;

typedef struct {
    ps_run_opts opt;
    int64_t period_ns;
    uint32_t period_us;
    uint64_t max_periods;       /* from --duration (0 = unlimited)             */
    ps_rt_loop loop;
    ps_logwriter log;
    ps_canb can;
    ps_can_tx tx;
    uint64_t tx_sat_before;     /* tx.saturations before this period's step   */
    uint64_t tx_inits;          /* rs.inits the accumulators last re-based on  */
    ps_can_rx rx;
    ps_run_state rs;
    ps_can_status status;
    ps_run_window win;
    uint64_t tick;              /* periods completed                            */
    uint64_t tx_drop[PS_CAN_N_MSG];
    uint64_t tx_sent[PS_CAN_N_MSG];
    uint64_t tx_errors;
    uint64_t rx_accepted[PS_CAN_N_MSG];
    uint64_t rx_rtr_seen;       /* backend's remote-frame count at last check   */
    uint64_t control_results[4];/* applied, refused-table, refused-state, failed */
    int control_seen;           /* a Control frame was accepted at least once   */
    /* counters at the last Status frame, for the "since previous" fault bits */
    uint64_t st_overruns, st_drops, st_rejects, st_errframes;
    uint64_t log_rows_dropped_seen;
    double csv[PS_RUN_CSV_COLS];
    ps_run_hil hil;             /* trainer plant, scenario, lock-step (run_hil.h) */
    ps_rider_file file;         /* --table file:T (rider_file.h)                   */
    int64_t realtime_offset_ns; /* CLOCK_REALTIME - CLOCK_MONOTONIC at start    */
    const volatile sig_atomic_t *stop_request; /* non-zero: stop (cmd_run.c's
                                   signal flag); NULL = none               */
    int pmqos_fd;               /* --rt: /dev/cpu_dma_latency held at 0, or
                                   -errno (not available), -1 without --rt   */
} ps_run;

/* Runs one period as described above (the caller paces with rt_loop). */
void ps_run_period(ps_run *r);

/* The last Status frame of the run (above); call once after the loop,
 * before the CAN backend is closed. */
void ps_run_final_status(ps_run *r);

/* Total transmit drops (all messages) and receive rejections (validator
 * plus remote frames in the receive filter). */
uint64_t ps_run_tx_drops(const ps_run *r);
uint64_t ps_run_rx_rejects(const ps_run *r);

/* Fills r->csv for the current period (run_csv.c). */
void ps_run_csv_fill(ps_run *r, uint64_t t_us);

/* Prints the end-of-run statistics on f (run_report.c). */
void ps_run_report(const ps_run *r, FILE *f, const char *why);

/* Hardware-in-the-loop hooks of one period (run_hil.h):
 *   ps_run_receive          step 1 above (also used while lock-stepping);
 *   ps_run_scenario_period  scenario events, rider ramps, App frames, at the
 *                           start of the period (run_scenario.c);
 *   ps_run_lockstep_wait    after transmitting, with --lockstep
 *                           (run_lockstep.c); motion_sent: this period sent
 *                           CrankMotion;
 *   ps_run_hil_report       the trainer / scenario / lock-step figures. */
void ps_run_receive(ps_run *r, uint64_t t_us);
void ps_run_scenario_period(ps_run *r, uint64_t t_us);
void ps_run_lockstep_wait(ps_run *r, uint64_t t_us, int motion_sent);
void ps_run_hil_report(const ps_run *r, FILE *f);
int ps_run_hil_open(ps_run *r, const ps_params *p, const ps_trainer_params *tp,
                    const int *available, char *err, size_t errlen);
void ps_run_hil_close(ps_run *r);

#endif /* PS_RUN_H */
