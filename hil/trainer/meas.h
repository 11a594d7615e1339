/*
 * meas.h - what ps-trainer measures and says about a session
 * (hil/trainer): the step of one input frame, the --log CSV, the
 * --bench-torque latency benchmark and the statistics at exit.
 *
 * The step (ps_trn_feed), for every frame a runner receives (run_bus.c,
 * run_stdio.c; runner.h): with --bench-torque, before a CrankMotion frame,
 * the torque schedule (TORQUE mode, LOW and HIGH alternating every
 * bench_s of bus time, i.e. of accepted CrankMotion frames); the
 * controller (ps_tctl_frame); the frames it answers with, to the runner's
 * emit function; after a control step (the tick advanced) one CSV row;
 * with --bench-torque, after a Flywheel frame, the timing of the step in
 * progress. The first input line a receiver reason refuses is kept for the
 * statistics (a replay's line number; 0 on a bus).
 *
 * The CSV (--log): a header, then one row per control step:
 *   tick, t_s (the runner's time: bus session time, or the log's
 *   timestamp), mode (PS_BRAKE_*), failsafe, guard, released (the ERG
 *   law's low-cadence guard and stall release), erg_target_W (the ramped
 *   target), rev_power_W, cadence_rpm, flywheel_rpm, limit_Nm,
 *   brake_actual_Nm, torque_cmd_Nm; t_s to the microsecond (%.6f), the
 *   other numbers to 17 significant digits. A
 *   write that fails (a full disk) is said on stderr at once, the file is
 *   closed and logging stops (log_failed set: the caller exits 1; a --stdio
 *   replay's old log is then kept); the controller goes on, its output is
 *   the bus.
 *
 * The benchmark (--bench-torque): each change of the scheduled torque
 * starts a timing from the streamed Flywheel.BrakeTorqueActual at that
 * moment (from) to the new level (to). First effect: the first Flywheel
 * frame whose actual torque has moved by more than 5 % of the step in its
 * direction; 63 %: the first at or beyond 63.2 % of it (a step not reached
 * before the next change is not counted in [n63]). Both in the runner's
 * clock (ms: wall time on a bus, the log's time in a replay) and in bus
 * time (accepted CrankMotion frames times 10 ms).
 *
 * The statistics (ps_trn_report, on stderr unless --quiet, and only when
 * the session ran: the bus opened or the replay began): frames in, rejected,
 * App frames, BrakeCommand and TrainerStatus sent, fail-safes, simulator
 * stops, the mode at the end; then, when there are any, the receiver's
 * refusals by reason (with the first line of each in a replay), refused
 * AppSim, implausible CrankEvent / AppUser, the log time of replay gaps
 * whose keep-alives were not written, and the benchmark's figures.
 *
 * Memory: ps_trn_meas is about 260 bytes, caller-owned (zeroed, then
 * log_path set); the log is opened by ps_trn_log_open and closed by
 * ps_trn_log_close (after a failed write it is already closed: log NULL).
 * Time: O(1) per frame plus a CSV row per control step.
 */
#ifndef PS_TRN_MEAS_H
#define PS_TRN_MEAS_H

#include <stdint.h>
#include <stdio.h>

#include "../../targets/linux/out_file.h"
#include "opts.h"
#include "pedalsim/can.h"
#include "pedalsim/can_stream.h"
#include "tctl.h"

/* The longest gap between two lines that a replay ticks through (1 day
 * of log time: 8.64e6 polls, 864000 keep-alive pairs, about 70 MB of
 * output); beyond it the keep-alives are not written, which is said on
 * stderr with the line and in the statistics. */
#define PS_TRN_REPLAY_MAX_GAP_US 86400000000ULL

typedef struct {
    FILE *log;
    int on;                       /* a change is being timed                   */
    uint64_t tick0;
    int64_t t0_ns;
    double from, to;
    int first_seen, t63_seen;
    uint64_t n, n_first, n63;
    double first_sum, first_max, first_min, t63_sum, t63_max, t63_min;
    double first_bus_sum, t63_bus_sum;
    uint64_t unticked_us;         /* replay: log time without keep-alive ticks */
    int ran;                      /* the bus opened / the replay began: report */
    const char *log_path;
    int log_failed;               /* a --log write failed: logging stopped     */
    int log_replace;              /* the log is written through log_out (a
                                     temporary file renamed at the end)       */
    ps_out log_out;
    unsigned long lineno;         /* replay: the input line being fed (0: bus) */
    unsigned long first_line[PS_CAN_RX_N_REASON]; /* replay: first line refused
                                                     by the receiver, by reason */
    uint64_t rx_remote, rx_error, rx_fd; /* frames that are not classic data
                                            frames, received and not consumed
                                            (bus: from the backend; replay:
                                            candump lines, CAN FD too)       */
    unsigned long first_not_data;         /* replay: the first such line     */
} ps_trn_meas;

/* Where a runner sends the controller's frames: 0, or -1 after a write
 * error that ends the session (said on stderr by the function). */
typedef int (*ps_trn_emit_fn)(void *ctx, const ps_can_frame *f);

/* Opens the --log file m->log_path (when set) for writing and writes the
 * CSV header line (not checked: a failure shows at a later row or when
 * the log is closed). replace = 0 (a bus session, run_bus.c, which calls
 * it once the bus is open, so a session that cannot start leaves an old
 * log as it was): the file is emptied and written as the session goes, so
 * it can be followed while the controller runs. replace = 1 (the --stdio
 * replay, main.c): written as the other outputs are (out_file.h: a
 * regular file through a temporary file in its folder), so an old log is
 * replaced only by ps_trn_log_close(m, 1), and a replay that fails (a
 * malformed line found later, an input or output error) leaves it as it
 * was. 0, or 1 after saying why on stderr. */
int ps_trn_log_open(ps_trn_meas *m, int replace);

/* Closes the log, if one is open: keep = 1 flushes it and, for a log
 * opened with replace, renames it onto the --log file; keep = 0 (the
 * session failed) leaves a replace log's old file in place and removes the
 * temporary one (a bus session's log keeps what was written). 0, or 1
 * after saying why on stderr (a write, close or rename error). */
int ps_trn_log_close(ps_trn_meas *m, int keep);

/* One input frame f at the runner's clock now_ns (CLOCK_MONOTONIC, or the
 * log's time), t_s its time for the CSV (s): benchmark hook, controller,
 * its frames to emit(ctx, ...), the CSV row. Returns 0, or emit's -1 (the
 * remaining answers to f are not sent; the row and the benchmark still
 * are). */
int ps_trn_feed(ps_tctl *t, ps_trn_meas *m, const ps_trn_opts *o, const ps_can_frame *f,
                int64_t now_ns, double t_s, ps_trn_emit_fn emit, void *ctx);

/* The statistics at exit, on stderr (nothing with --quiet or when m->ran
 * is 0: the error that stopped the session said why). */
void ps_trn_report(const ps_tctl *t, const ps_trn_meas *m, const ps_trn_opts *o);

#endif /* PS_TRN_MEAS_H */
