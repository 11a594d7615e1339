/*
 * main.c - ps-trainer, the reference smart-trainer controller for pedalsim
 * (hil/trainer; the control logic is tctl.h, the laws pedalsim/trainer_ctl.h).
 *
 *   ps-trainer --can socketcan:IFACE [options]   on a CAN bus (vcan or real)
 *   ps-trainer --stdio [options]                 candump -L lines in on stdin,
 *                                                the controller's frames out
 *                                                on stdout (host tests,
 *                                                replays; no bus needed)
 *
 * On a bus the fail-safe clock is CLOCK_MONOTONIC; with --stdio it is the
 * input lines' timestamps (a gap in a log is silence: every keep-alive of
 * the first PS_TRN_REPLAY_MAX_GAP_US of it is written). SIGINT / SIGTERM stop
 * cleanly with the statistics on stderr (exit 0). Exit 1: the bus cannot be
 * opened or failed during the session (a receive or send error such as
 * ENETDOWN: reported when it starts and when the bus works again; the
 * controller keeps retrying every 10 ms and resumes), standard input cannot
 * be read, or standard output / the --log file cannot be written during
 * the session (what and why on stderr); 2: bad usage (a --log that cannot
 * be created, an output that is an input or the other output: refused
 * before anything is written) or a
 * malformed input line (its line number named: not a candump -L line, a
 * NUL byte, more than 510 characters, a timestamp going back). A replay
 * that fails leaves an old --log file as it was (meas.h).
 * `ps-trainer --help` lists the options.
 *
 * This file is the wiring: the options (opts.h), the controller's
 * configuration check (ps_tctl_init: exit 2), the outputs that are inputs
 * (out_check.h), SIGINT / SIGTERM, one of the two runners (the --log file
 * opened once the bus is, so an old log survives a bus that cannot be
 * opened; runner.h: run_bus.c, run_stdio.c) and the statistics (meas.h). The
 * controller (ps_tctl, about 1.9 kB) is static; nothing is allocated.
 */
#include <errno.h>
#include <signal.h>
#include <stdio.h>
#include <string.h>

#include "../../targets/linux/out_file.h"
#include "meas.h"
#include "opts.h"
#include "out_check.h"
#include "pedalsim/error.h"
#include "runner.h"
#include "tctl.h"

volatile sig_atomic_t ps_trn_stop_signal;

static void on_signal(int sig)
{
    ps_trn_stop_signal = sig;
}

int main(int argc, char **argv)
{
    static ps_tctl t;
    ps_trn_opts o;
    ps_trn_meas m;
    struct sigaction sa;
    int rc;
    /* A closed pipe is a write error (EPIPE) the code reports, not a silent death. */
    (void)signal(SIGPIPE, SIG_IGN);
    rc = ps_trn_opts_parse(argc, argv, &o);
    if (rc != 0) {
        return rc < 0 ? 0 : rc;
    }
    rc = ps_tctl_init(&t, &o.cfg);
    if (rc != PS_OK) {
        fprintf(stderr, "ps-trainer: the targets or parameters are rejected: %s\n",
                ps_strerror(rc));
        return 2;
    }
    rc = ps_trn_outputs_not_inputs(&o);
    if (rc == 0) {
        rc = ps_trn_ready_not_log(&o);
    }
    if (rc != 0) {
        return rc;
    }
    if (o.log_path != NULL) {
        /* a --log that cannot be written is bad usage (exit 2), found
         * before the bus or the input is touched, as pedalsim's outputs */
        char msg[512];
        if (ps_out_check(o.log_path, msg, sizeof msg) != 0) {
            fprintf(stderr, "ps-trainer: --log: %s\n", msg);
            return 2;
        }
    }
    memset(&m, 0, sizeof m);
    m.log_path = o.log_path; /* opened by the runner, once its input is (meas.h) */
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_signal;
    (void)sigemptyset(&sa.sa_mask);
    (void)sigaction(SIGINT, &sa, NULL);
    (void)sigaction(SIGTERM, &sa, NULL);
    if (o.stdio) {
        rc = ps_trn_log_open(&m, 1);
        if (rc == 0) {
            rc = ps_trn_run_stdio(&t, &m, &o);
        }
    } else {
        rc = ps_trn_run_bus(&t, &m, &o);
    }
    /* a replay that failed keeps the old log (a bus session's log keeps
     * what it wrote) */
    if (ps_trn_log_close(&m, rc == 0) != 0) {
        rc = rc != 0 ? rc : 1;
    }
    if (m.log_failed) {
        rc = rc != 0 ? rc : 1;
    }
    ps_trn_report(&t, &m, &o);
    return rc;
}
