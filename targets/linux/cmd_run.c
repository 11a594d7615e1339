/*
 * cmd_run.c - `pedalsim run`: the real-time runner (see run.h for one
 * period's work, run_opts.c for the options).
 *
 * Start-up, in order (anything that can fail fails here, before the loop,
 * with a message and exit 1 or 2). Everything that can be checked is
 * checked before any output file is created or truncated, so a refused
 * command line leaves existing logs as they were:
 *   options; loop period and frame schedule (--rate, --can-base), the
 *   receiver; parameters (+ --param, each and together), rider source
 *   (--table), the simulator, trainer plant and scenario; the output paths
 *   (creatable: a name, in a folder that exists and is writable, links
 *   followed; --csv not the candump file, the two not both standard
 *   output: exit 2 otherwise); --rt tried
 *   (SCHED_FIFO and back, mlockall and back); a socketcan backend (kernel support,
 *   interface, up); only then the log writer (files, thread), and the log:
 *   backend on it;
 *   signal handlers, then --rt for good (SCHED_FIFO, mlockall,
 *   pre-faulted stack).
 * The loop then runs until --duration or SIGINT / SIGTERM. A signal stops it
 * cleanly (the first one is reported; a later one changes nothing): the
 * period in progress completes (its frames go out; a lock-step wait in it
 * ends at once), a last Status frame says STOPPED (run.h
 * ps_run_final_status), the writer drains the rings and closes the files,
 * the statistics are printed on stderr, and the exit status is 0 (1 when the simulation ended in FAULT or
 * a log could not be written). A log reader that has stalled does not hold
 * the stop up: the writer abandons it (logwriter.h), says so, and the exit
 * status stays 0. A bus that failed during the run (send or receive
 * errors, e.g. ENETDOWN while the interface was down; not full queues,
 * which are counted drops) is named at the end, exit 1.
 * A log write error (EPIPE, ENOSPC) stops a --fast run at once (exit 1: a
 * batch run exists for its logs); a paced run keeps streaming on the bus,
 * its primary output, loses the rest of that log, and exits 1 at the end.
 * Either way the message names the file and the lines written and lost. A
 * log file another run is writing (flock) is refused before the loop
 * starts, exit 1, the file untouched.
 */
#include <errno.h>
#include <inttypes.h>
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "cli.h"
#include "config.h"
#include "num_parse.h"
#include "param_text.h"
#include "out_file.h"
#include "pedalsim/error.h"
#include "pedalsim/trainer.h"
#include "run.h"
#include "sim_why.h"

int ps_cmd_run(int argc, char **argv);

/* Set by on_signal on this (the loop) thread, read by the log writer
 * thread too (logwriter.h stop_request): stored and read there with
 * __atomic builtins, as a volatile sig_atomic_t alone is only safe
 * between a handler and the thread it interrupted. */
static volatile sig_atomic_t stop_signal;

/* The first signal is the one that stopped the run (and is reported); a
 * second one (SIGTERM after SIGINT) changes nothing. Runs on the loop
 * thread only (the writer thread blocks every signal) with both signals
 * blocked, so the test and the store cannot interleave with another
 * store; the store is a lock-free atomic, async-signal-safe. */
static void on_signal(int sig)
{
    if (stop_signal == 0) {
        __atomic_store_n(&stop_signal, sig, __ATOMIC_RELEASE);
    }
}

static int install_signals(void)
{
    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_signal;
    /* Each handler blocks the other signal: when both are pending at once
     * the kernel would otherwise run the second handler on top of the
     * first, before the first has recorded its signal. */
    (void)sigemptyset(&sa.sa_mask);
    (void)sigaddset(&sa.sa_mask, SIGINT);
    (void)sigaddset(&sa.sa_mask, SIGTERM);
    sa.sa_flags = 0; /* no SA_RESTART: clock_nanosleep returns EINTR at once */
    if (sigaction(SIGINT, &sa, NULL) != 0 || sigaction(SIGTERM, &sa, NULL) != 0) {
        return -1;
    }
    return 0;
}

/* --param NAME=VALUE: a model parameter (params.h), else a trainer plant
 * parameter (trainer.h). */
static int apply_params(ps_params *p, ps_trainer_params *tp, const ps_run_opts *o)
{
    int i;
    for (i = 0; i < o->n_params; i++) {
        char name[128];
        const char *eq = strchr(o->params[i], '=');
        size_t n = (size_t)(eq - o->params[i]);
        double v = 0.0;
        int rc, nrc;
        const ps_param_desc *d;
        if (n >= sizeof name) {
            fprintf(stderr, "pedalsim run: --param '%s': name too long\n", o->params[i]);
            return PS_EXIT_USAGE;
        }
        memcpy(name, o->params[i], n);
        name[n] = '\0';
        d = ps_params_find(name);
        if (d == NULL) {
            d = ps_trainer_params_find(name);
        }
        if (d == NULL) {
            fprintf(stderr, "pedalsim run: --param '%s': no such parameter (pedalsim params "
                            "lists them)\n",
                    o->params[i]);
            return PS_EXIT_USAGE;
        }
        nrc = ps_num_double(eq + 1, &v);
        if (nrc != PS_NUM_OK) {
            fprintf(stderr, "pedalsim run: --param '%s': '%s' %s\n", o->params[i], eq + 1,
                    nrc == PS_NUM_TINY ? "is below the smallest normal double (2.2e-308)"
                    : nrc == PS_NUM_NONFINITE ? "is not finite"
                                              : "is not a number");
            return PS_EXIT_USAGE;
        }
        if (ps_param_text_not_digits(d, eq + 1, v)) {
            /* as in a config file */
            fprintf(stderr, "pedalsim run: --param '%s': '%s' is not %s\n", o->params[i], eq + 1,
                    ps_param_digits_words(d));
            return PS_EXIT_USAGE;
        }
        rc = ps_params_set(p, name, v);
        if (rc == PS_ERR_UNKNOWN) {
            rc = ps_trainer_params_set(tp, name, v);
        }
        if (rc == PS_ERR_RANGE) {
            char range[160];
            ps_param_range_words(d, range, sizeof range);
            fprintf(stderr, "pedalsim run: --param '%s': out of range (%s)\n", o->params[i],
                    range);
            return PS_EXIT_USAGE;
        }
        if (rc != PS_OK) {
            fprintf(stderr, "pedalsim run: --param '%s': %s\n", o->params[i], ps_strerror(rc));
            return PS_EXIT_USAGE;
        }
    }
    return 0;
}

/* Receive filters: the pedalsim identifier block [base, base + 63] when the
 * base is 64-aligned (one kernel filter; identifiers of the block that are
 * not consumed then reach the receiver and are counted as unknown, which is
 * what the DBC asks of receivers), else one exact filter per consumed
 * message. 29-bit frames never match (CAN_EFF_FLAG is in every mask);
 * remote frames in the block are received and counted as rejects. */
static size_t make_filters(ps_canb_filter *flt, size_t cap, uint32_t base, uint32_t mask)
{
    size_t n = 0, m;
    if (base % 64u == 0 && PS_CAN_MAX_OFFSET < 64u) {
        flt[0].id = base;
        flt[0].mask = (PS_CAN_SFF_MASK & ~63u) | PS_CAN_EFF_FLAG;
        return 1;
    }
    for (m = 0; m < PS_CAN_N_MSG && n < cap; m++) {
        if ((mask & (1u << m)) != 0) {
            flt[n].id = base + ps_can_msg_table[m].offset;
            flt[n].mask = PS_CAN_SFF_MASK | PS_CAN_EFF_FLAG;
            n++;
        }
    }
    return n;
}

static int open_logs(ps_run *r, char *err, size_t errlen)
{
    ps_logwriter_config c;
    ps_canb_kind kind;
    const char *arg = NULL;
    memset(&c, 0, sizeof c);
    if (ps_canb_parse_spec(r->opt.can_spec, &kind, &arg) != PS_OK) {
        (void)snprintf(err, errlen, "--can '%s': expected socketcan:IFACE, log:FILE or log:-",
                       r->opt.can_spec);
        return PS_EXIT_USAGE;
    }
    if (kind == PS_CANB_LOG) {
        c.candump_path = arg;
        c.candump_iface = r->opt.log_iface;
    } else if (r->opt.candump_path != NULL) {
        c.candump_path = r->opt.candump_path;
        c.candump_iface = arg;
    }
    c.csv_path = r->opt.csv_path;
    c.csv_cols = ps_run_csv_cols;
    c.n_cols = PS_RUN_CSV_COLS;
    c.wait_when_full = r->opt.fast;
    c.stop_request = &stop_signal;
    if (ps_logwriter_open(&r->log, &c, err, errlen) != PS_OK) {
        return PS_EXIT_FAIL;
    }
    return 0;
}

/* The loop rates within --rate's range whose period (whole microseconds)
 * fits the frame schedule - tried, not assumed: the schedule decides - as
 * "500, 1000, ..." into buf. */
static void valid_rates(char *buf, size_t len)
{
    uint32_t us;
    size_t n = 0;
    buf[0] = '\0';
    for (us = (uint32_t)(1e6 / PS_RUN_RATE_MIN_HZ); us >= (uint32_t)(1e6 / PS_RUN_RATE_MAX_HZ);
         us--) {
        ps_can_tx tx;
        ps_can_tx_config tc;
        int w;
        ps_can_tx_config_default(&tc);
        tc.step_period_us = us;
        if (ps_can_tx_init(&tx, &tc) != PS_OK) {
            continue;
        }
        w = snprintf(buf + n, len - n, "%s%g", n > 0 ? ", " : "", 1e6 / (double)us);
        if (w < 0 || (size_t)w >= len - n) {
            break;
        }
        n += (size_t)w;
    }
}

/* --rate and --can-base against the frame schedule, and the receiver:
 * usage errors naming the option and its valid values. */
static int open_schedule(ps_run *r, char *err, size_t errlen)
{
    ps_can_tx_config tc;
    ps_can_rx_config rc;
    int e;

    r->period_ns = (int64_t)llround(1e9 / r->opt.rate_hz);
    r->period_us = (uint32_t)(r->period_ns / 1000);
    ps_can_tx_config_default(&tc);
    tc.step_period_us = r->period_us;
    /* the rate must be the period's exactly: 1000.0005 Hz, rounded to the
     * 1-ms period, ran at 1000 Hz without a word */
    if (r->period_ns % 1000 != 0 || 1e9 / (double)r->period_ns != r->opt.rate_hz ||
        ps_can_tx_init(&r->tx, &tc) != PS_OK) {
        char rates[160];
        valid_rates(rates, sizeof rates);
        (void)snprintf(err, errlen,
                       "--rate %.15g: the loop period (%.15g ns) must be a whole number of "
                       "microseconds dividing every message cycle time; valid rates: %s Hz",
                       r->opt.rate_hz, 1e9 / r->opt.rate_hz, rates);
        return PS_EXIT_USAGE;
    }
    tc.base_id = r->opt.can_base;
    e = ps_can_tx_init(&r->tx, &tc);
    if (e != PS_OK) {
        (void)snprintf(err, errlen,
                       "--can-base %u (0x%03X): the message set (offsets up to 0x%02X) must fit "
                       "in 11-bit identifiers: valid bases 0..0x%03X",
                       (unsigned)r->opt.can_base, (unsigned)r->opt.can_base,
                       (unsigned)PS_CAN_MAX_OFFSET,
                       (unsigned)(PS_CAN_SFF_MASK - PS_CAN_MAX_OFFSET));
        return PS_EXIT_USAGE;
    }
    ps_can_rx_config_default(&rc);
    rc.base_id = r->opt.can_base;
    rc.step_period_us = r->period_us;
    rc.accept_mask = PS_CAN_RX_MASK_PEDALSIM;
    e = ps_can_rx_init(&r->rx, &rc);
    if (e != PS_OK) {
        (void)snprintf(err, errlen, "receiver set-up failed: %s", ps_strerror(e));
        return PS_EXIT_FAIL;
    }
    return 0;
}

/* The CAN backend (the schedule and receiver are set up already). */
static int open_can(ps_run *r, char *err, size_t errlen)
{
    ps_canb_filter flt[PS_CANB_MAX_FILTERS];
    ps_canb_options co;
    int e;

    memset(&co, 0, sizeof co);
    co.filters = flt;
    co.n_filters = make_filters(flt, PS_CANB_MAX_FILTERS, r->opt.can_base, r->rx.accept_mask);
    co.sndbuf_bytes = r->opt.sndbuf_bytes;
    co.log = &r->log;
    e = ps_canb_open(&r->can, r->opt.can_spec, &co, err, errlen);
    if (e != PS_OK) {
        return e == PS_ERR_FORMAT ? PS_EXIT_USAGE : PS_EXIT_FAIL;
    }
    return 0;
}

/* An output path the log writer will create: "-", an existing writable
 * file, or a new name in a writable directory. Checked without creating or
 * truncating anything (the writer still reports a later failure). */
static int output_ok(const char *path, const char *what, char *err, size_t errlen)
{
    struct stat st;
    int e = 0;
    if (strcmp(path, "-") == 0) {
        return 0;
    }
    if (ps_out_own_fd(path) >= 0) {
        /* /dev/stdout, /dev/fd/N: written through (out_file.h), if open
         * for writing */
        const int n = snprintf(err, errlen, "%s: ", what);
        if (n > 0 && (size_t)n < errlen && ps_out_check(path, err + n, errlen - (size_t)n) != 0) {
            return PS_EXIT_USAGE;
        }
        err[0] = '\0';
        return 0;
    }
    if (stat(path, &st) == 0) {
        if (S_ISDIR(st.st_mode)) {
            e = EISDIR;
        } else if (access(path, W_OK) != 0) {
            e = errno;
        }
    } else if (errno != ENOENT) {
        e = errno;
    } else {
        /* a new file: an empty name, a link to a missing folder and an
         * unwritable folder are refused (out_file.h: its links followed, a
         * file created in the folder and removed) */
        const int n = snprintf(err, errlen, "cannot create %s: ", what);
        if (n > 0 && (size_t)n < errlen && ps_out_check(path, err + n, errlen - (size_t)n) != 0) {
            return PS_EXIT_USAGE;
        }
        err[0] = '\0';
    }
    if (e != 0) {
        (void)snprintf(err, errlen, "cannot create %s '%s': %s", what, path, strerror(e));
        return PS_EXIT_USAGE; /* a bad path, as with sim --log */
    }
    return 0;
}

/* Whether path (links followed) is a character device: a terminal or
 * /dev/null may well take both logs. */
static int is_chardev(const char *path)
{
    struct stat st;
    return stat(path, &st) == 0 && S_ISCHR(st.st_mode);
}

/* An output that would write one of the run's input files (the scenario,
 * the replayed table; links followed): refused before anything is opened,
 * as every pedalsim command does (out_file.h). */
static int not_an_input(const ps_run *r, const char *out, const char *what, char *err,
                        size_t errlen)
{
    const char *in = NULL, *in_what = NULL;
    if (strcmp(out, "-") == 0 || is_chardev(out)) {
        return 0; /* /dev/null or a terminal: reading it leaves nothing to overwrite */
    }
    if (r->opt.scenario_path != NULL && ps_out_same_file(out, r->opt.scenario_path)) {
        in = r->opt.scenario_path;
        in_what = "--scenario";
    } else if (r->opt.table_file != NULL && strcmp(r->opt.table_file, "builtin") != 0 &&
               ps_out_same_file(out, r->opt.table_file)) {
        in = r->opt.table_file;
        in_what = "--table";
    }
    if (in != NULL) {
        (void)snprintf(err, errlen, "%s '%s' is the %s file %s (the same file): refusing to "
                                    "overwrite an input",
                       what, out, in_what, in);
        return PS_EXIT_USAGE;
    }
    return 0;
}


/* The files the log writer will open, before any is. */
static int check_outputs(const ps_run *r, char *err, size_t errlen)
{
    const char *candump = r->opt.candump_path;
    const char *csv = r->opt.csv_path;
    int rc = 0;
    if (strncmp(r->opt.can_spec, "log:", 4) == 0) {
        candump = r->opt.can_spec + 4;
    }
    /* "-" and a name of standard output's file are one file too: the two
     * logs' lines would interleave in it */
    if (candump != NULL && csv != NULL &&
        (strcmp(candump, "-") == 0 || strcmp(csv, "-") == 0) && ps_out_is_stdout(candump) &&
        ps_out_is_stdout(csv)) {
        (void)snprintf(err, errlen, "--csv '%s': the same file as the candump log '%s' "
                                    "(standard output)",
                       csv, candump);
        return PS_EXIT_USAGE;
    }
    if (candump != NULL && csv != NULL && strcmp(candump, "-") != 0 && strcmp(csv, "-") != 0 &&
        (strcmp(candump, csv) == 0 || ps_out_same_output(candump, csv)) && !is_chardev(csv)) {
        (void)snprintf(err, errlen, "--csv '%s': the same file as the candump log '%s'", csv,
                       candump);
        return PS_EXIT_USAGE;
    }
    if (candump != NULL) {
        rc = not_an_input(r, candump, strncmp(r->opt.can_spec, "log:", 4) == 0 ? "--can log:" :
                                                                               "--candump",
                          err, errlen);
    }
    if (rc == 0 && candump != NULL) {
        rc = output_ok(candump, "candump log", err, errlen);
    }
    if (rc == 0 && r->opt.csv_path != NULL) {
        rc = not_an_input(r, r->opt.csv_path, "--csv", err, errlen);
    }
    if (rc == 0 && r->opt.csv_path != NULL) {
        rc = output_ok(r->opt.csv_path, "CSV log", err, errlen);
    }
    return rc;
}

static int open_sim(ps_run *r, ps_rider_builtin_ctx *bctx, char *err, size_t errlen)
{
    ps_params p;
    ps_trainer_params tp;
    ps_rider_source src[PS_RIDER_N_SOURCES];
    int avail[PS_RIDER_N_SOURCES];
    ps_rider_cmd cmd;
    int e;
    int table;
    size_t bad = (size_t)-1;
    ps_params_default(&p);
    ps_trainer_params_default(&tp);
    e = apply_params(&p, &tp, &r->opt);
    if (e != 0) {
        err[0] = '\0';
        return e;
    }
    (void)ps_params_warn_other_models(stderr, "pedalsim run", &p, r->opt.model);
    if (r->opt.scenario_path == NULL) { /* a scenario's model lines may select the trainer */
        (void)ps_trainer_params_warn_other_models(stderr, "pedalsim run", &tp, r->opt.model);
    }
    /* each --param was in its own range; the relations between them
     * (e.g. the leg mass fractions) are checked here, by name */
    if (ps_params_check(&p, &bad) != PS_OK) {
        const ps_param_desc *d = ps_params_desc_at(bad);
        size_t idx[3], n_idx;
        char what[256];
        if (ps_config_relation(&p, bad, idx, &n_idx, what, sizeof what) != 0) {
            (void)snprintf(what, sizeof what, "%s = %g: value out of range",
                           d != NULL ? d->name : "?", d != NULL ? ps_params_get(&p, d) : 0.0);
        }
        (void)snprintf(err, errlen, "--param: the parameters break a relation: %s", what);
        return PS_EXIT_USAGE;
    }
    if (ps_trainer_params_check(&tp, &bad) != PS_OK) {
        const ps_trainer_param_desc *d = ps_trainer_params_desc_at(bad);
        (void)snprintf(err, errlen,
                       "--param: %s = %g is refused together with the other trainer "
                       "parameters (pedalsim/trainer.h)",
                       d != NULL ? d->name : "?", d != NULL ? ps_trainer_params_get(&tp, d) : 0.0);
        return PS_EXIT_USAGE;
    }
    ps_rider_sources(src, avail, bctx);
    if (r->opt.table_file != NULL) {
        /* before the simulator: the table's foot angles are the session's */
        int warned = 0;
        e = ps_rider_file_open(&r->file, r->opt.table_file, r->opt.model, &p, r->opt.force,
                               &warned, (double)r->period_ns * 1e-9, r->opt.rk_method, err,
                               errlen);
        if (e != PS_OK) {
            return PS_EXIT_USAGE;
        }
        if (warned) {
            fprintf(stderr, "pedalsim run: warning: %s\n", err);
            err[0] = '\0';
        }
        if (r->file.replay.note[0] != '\0') { /* e.g. excitations rounded to 2^-15 */
            fprintf(stderr, "pedalsim run: warning: %s\n", r->file.replay.note);
        }
    }
    ps_rider_file_source(&r->file, src, avail);
    table = r->opt.table >= 0 ? r->opt.table
            : avail[PS_RIDER_BUILTIN] ? PS_RIDER_BUILTIN
                                      : PS_RIDER_PASSIVE;
    if (!avail[table]) {
        (void)snprintf(err, errlen,
                       "--table %s: this rider source is not available in this build "
                       "(available: %s%s%s)",
                       ps_run_table_name(table), avail[PS_RIDER_BUILTIN] ? "builtin, " : "",
                       avail[PS_RIDER_CRUISE] ? "cruise, " : "", "passive");
        return PS_EXIT_USAGE;
    }
    cmd.effort = r->opt.effort_pct / 100.0;
    cmd.target_cadence_rpm = r->opt.target_cadence_rpm;
    cmd.target_power_W = 0.0;
    e = ps_run_state_init(&r->rs, &p, r->opt.model, table, &cmd, (double)r->period_ns * 1e-9,
                          r->opt.rk_method, src, avail, !r->opt.idle);
    if (e != PS_OK) {
        /* parameters the model cannot start from (a pedal out of reach, a
         * joint out of its range) are bad input, as for sim and params */
        const char *reason = "";
        if (ps_sim_setup_probe(&p, r->opt.model, r->rs.dt_s, r->opt.rk_method, &reason) != PS_OK) {
            (void)snprintf(err, errlen, "the %s model cannot be set up from the parameters: %s",
                           ps_run_model_name(r->opt.model), reason);
            return PS_EXIT_USAGE;
        }
        (void)snprintf(err, errlen,
                       "the %s model with the %s rider source cannot be initialised with a "
                       "step of %g s: %s",
                       ps_run_model_name(r->opt.model), ps_run_table_name(table), r->rs.dt_s,
                       ps_strerror(e));
        return PS_EXIT_FAIL;
    }
    return ps_run_hil_open(r, &p, &tp, avail, err, errlen); /* trainer, scenario */
}

static int64_t realtime_offset_ns(void)
{
    struct timespec rt;
    int64_t mono = ps_rt_now_ns();
    (void)clock_gettime(CLOCK_REALTIME, &rt);
    return (int64_t)rt.tv_sec * 1000000000LL + (int64_t)rt.tv_nsec - mono;
}

static int run_loop(ps_run *r)
{
    if (ps_rt_loop_start(&r->loop, r->period_ns, r->opt.fast) != PS_OK) {
        return -1;
    }
    r->realtime_offset_ns = realtime_offset_ns();
    while (stop_signal == 0 && (r->max_periods == 0 || r->tick < r->max_periods)) {
        if (r->opt.fast && ps_logwriter_failed(&r->log)) {
            return 1; /* a batch run without its log is worthless: stop */
        }
        if (ps_rt_loop_wait(&r->loop) != PS_OK) {
            continue; /* interrupted by a signal: the condition decides */
        }
        ps_run_period(r);
        ps_rt_loop_step_done(&r->loop);
    }
    return 0;
}

int ps_cmd_run(int argc, char **argv)
{
    ps_run *r;
    ps_rider_builtin_ctx *bctx;
    char err[PS_SCN_ERR_MAX] = ""; /* a scenario's message names its path and line */
    char why[160];
    int loop_signal;
    int rc, status = PS_EXIT_OK, log_open = 0, can_open = 0, is_log, log_failed;

    r = (ps_run *)calloc(1, sizeof *r);
    bctx = (ps_rider_builtin_ctx *)calloc(1, ps_rider_builtin_ctx_size());
    if (r == NULL || bctx == NULL) {
        fprintf(stderr, "pedalsim run: out of memory\n");
        free(r);
        free(bctx);
        return PS_EXIT_FAIL;
    }
    rc = ps_run_opts_parse(&r->opt, argc, argv);
    if (rc != 0) {
        free(r);
        free(bctx);
        return rc < 0 ? PS_EXIT_OK : rc;
    }
    rc = open_schedule(r, err, sizeof err);
    if (rc == 0) {
        /* --duration > 0 (run_opts.c); not given: until stopped */
        const double periods = r->opt.duration_s * 1e9 / (double)r->period_ns;
        r->max_periods = (uint64_t)floor(periods + 0.5);
        /* a whole number of loop periods, as `sim` asks a whole number of
         * steps (0.0015 s at 1 kHz used to run 2 periods) */
        if (r->opt.duration_s > 0.0 &&
            !ps_cli_is_whole(periods)) {
            (void)snprintf(err, sizeof err,
                           "--duration %.17g s is not a whole number of loop periods (--rate %g "
                           "Hz: %g s; %.17g periods)",
                           r->opt.duration_s, r->opt.rate_hz, (double)r->period_ns * 1e-9, periods);
            rc = PS_EXIT_USAGE;
        }
    }
    if (rc == 0) {
        rc = open_sim(r, bctx, err, sizeof err);
    }
    if (rc == 0) {
        rc = check_outputs(r, err, sizeof err);
    }
    if (rc == 0 && r->opt.rt && ps_rt_check_rt(r->opt.rt_priority, err, sizeof err) != PS_OK) {
        rc = PS_EXIT_FAIL;
    }
    /* socketcan before the logs (its checks may fail); log: needs them */
    is_log = strncmp(r->opt.can_spec, "log:", 4) == 0;
    if (rc == 0 && !is_log) {
        rc = open_can(r, err, sizeof err);
        can_open = rc == 0;
    }
    if (rc == 0) {
        rc = open_logs(r, err, sizeof err);
        log_open = rc == 0;
    }
    if (rc == 0 && is_log) {
        rc = open_can(r, err, sizeof err);
        can_open = rc == 0;
    }
    if (rc == 0 && install_signals() != 0) {
        (void)snprintf(err, sizeof err, "cannot install the SIGINT / SIGTERM handlers: %s",
                       strerror(errno));
        rc = PS_EXIT_FAIL;
    }
    r->pmqos_fd = -1;
    r->stop_request = &stop_signal; /* a lock-step wait ends on it */
    if (rc == 0 && r->opt.rt) {
        if (ps_rt_setup_rt(r->opt.rt_priority, err, sizeof err) != PS_OK) {
            rc = PS_EXIT_FAIL;
        } else {
            r->pmqos_fd = ps_rt_hold_cpu_latency(0);
        }
    }
    if (rc != 0) {
        if (err[0] != '\0') {
            fprintf(stderr, "pedalsim run: %s\n", err);
        }
        if (can_open) {
            ps_canb_close(&r->can);
        }
        if (log_open) {
            (void)ps_logwriter_close(&r->log, err, sizeof err);
        }
        ps_run_hil_close(r);
        free(r);
        free(bctx);
        return rc;
    }

    log_failed = run_loop(r) == 1;
    loop_signal = stop_signal; /* a later one only cut the logs' draining short */
    ps_run_final_status(r);

    if (r->pmqos_fd >= 0) {
        (void)close(r->pmqos_fd);
    }
    ps_canb_close(&r->can);
    rc = ps_logwriter_close(&r->log, err, sizeof err);
    if (rc != PS_OK) {
        /* a reader that stalled after a signal: reported, the stop is still clean */
        fprintf(stderr, "pedalsim run: %s\n", err);
        status = rc == PS_ERR_STALE ? status : PS_EXIT_FAIL;
    }
    if (log_failed) {
        (void)snprintf(why, sizeof why, "stopped by a log write error (--fast)");
    } else if (loop_signal != 0) {
        (void)snprintf(why, sizeof why, "stopped by %s",
                       loop_signal == SIGINT ? "SIGINT" : "SIGTERM");
    } else {
        const int late = stop_signal;
        const char *tail = late == 0        ? ""
                           : late == SIGINT ? ", then SIGINT while the logs were written"
                                            : ", then SIGTERM while the logs were written";
        if (r->hil.end_tick != 0 && r->tick == r->hil.end_tick) {
            (void)snprintf(why, sizeof why, "finished (scenario end)%s", tail);
        } else {
            (void)snprintf(why, sizeof why, "finished (--duration %g s)%s", r->opt.duration_s,
                           tail);
        }
    }
    if (r->rs.state == PS_RUN_FAULT) {
        status = PS_EXIT_FAIL;
    }
    if (r->can.st.tx_errors + r->can.st.rx_errors > 0) {
        /* e.g. ENETDOWN: the interface went down; full queues are drops, not this */
        fprintf(stderr,
                "pedalsim run: %s: the bus failed: %" PRIu64 " send and %" PRIu64
                " receive errors (frames lost)\n",
                r->opt.can_spec, r->can.st.tx_errors, r->can.st.rx_errors);
        status = PS_EXIT_FAIL;
    }
    if (!r->opt.quiet || status != PS_EXIT_OK) {
        ps_run_report(r, stderr, why);
        ps_run_hil_report(r, stderr);
    }
    ps_sim_terminate(&r->rs.sim);
    ps_run_hil_close(r);
    ps_rider_file_close(&r->file);
    free(r);
    free(bctx);
    return status;
}
