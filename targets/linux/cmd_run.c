/*
 * cmd_run.c - `pedalsim run`: the real-time runner (see run.h for one
 * period's work, run_opts.c for the options).
 *
 * Start-up, in order (anything that can fail fails here, before the loop,
 * with a message and exit 1 or 2):
 *   parameters (+ --param), loop period, the log writer (files, thread),
 *   the CAN backend (socketcan checks: kernel support, interface, up), the
 *   frame scheduler and receiver, the simulator and rider source, signal
 *   handlers, then --rt (SCHED_FIFO, mlockall, pre-faulted stack).
 * The loop then runs until --duration or SIGINT / SIGTERM. A signal stops it
 * cleanly: the period in progress completes (its frames go out), a last
 * Status frame says STOPPED (run.h ps_run_final_status), the writer
 * drains the rings and closes the files, the statistics are printed on
 * stderr, and the exit status is 0 (1 when the simulation ended in FAULT or
 * a log could not be written).
 */
#include <errno.h>
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "cli.h"
#include "num_parse.h"
#include "pedalsim/error.h"
#include "pedalsim/trainer.h"
#include "run.h"

int ps_cmd_run(int argc, char **argv);

static volatile sig_atomic_t stop_signal;

static void on_signal(int sig)
{
    stop_signal = sig;
}

static int install_signals(void)
{
    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_signal;
    (void)sigemptyset(&sa.sa_mask);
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
        int rc;
        if (n >= sizeof name) {
            fprintf(stderr, "pedalsim run: --param '%s': name too long\n", o->params[i]);
            return PS_EXIT_USAGE;
        }
        memcpy(name, o->params[i], n);
        name[n] = '\0';
        if (ps_num_double(eq + 1, &v) != PS_NUM_OK) {
            fprintf(stderr, "pedalsim run: --param '%s': '%s' is not a number\n", o->params[i],
                    eq + 1);
            return PS_EXIT_USAGE;
        }
        rc = ps_params_set(p, name, v);
        if (rc == PS_ERR_UNKNOWN) {
            rc = ps_trainer_params_set(tp, name, v);
        }
        if (rc != PS_OK) {
            fprintf(stderr, "pedalsim run: --param '%s': %s\n", o->params[i],
                    rc == PS_ERR_UNKNOWN ? "no such parameter (pedalsim params lists them)"
                                         : ps_strerror(rc));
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
    if (ps_logwriter_open(&r->log, &c, err, errlen) != PS_OK) {
        return PS_EXIT_FAIL;
    }
    return 0;
}

static int open_can(ps_run *r, char *err, size_t errlen)
{
    ps_can_tx_config tc;
    ps_can_rx_config rc;
    ps_canb_filter flt[PS_CANB_MAX_FILTERS];
    ps_canb_options co;
    int e;

    ps_can_tx_config_default(&tc);
    tc.base_id = r->opt.can_base;
    tc.step_period_us = r->period_us;
    e = ps_can_tx_init(&r->tx, &tc);
    if (e != PS_OK) {
        (void)snprintf(err, errlen,
                       "--rate %g / --can-base 0x%03X: the frame schedule cannot be built (%s): "
                       "the period must be a whole number of microseconds dividing every "
                       "message cycle time (e.g. 500, 1000, 2000, 5000 Hz) and the message set "
                       "must fit below 0x7FF",
                       r->opt.rate_hz, (unsigned)r->opt.can_base, ps_strerror(e));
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
    memset(&co, 0, sizeof co);
    co.filters = flt;
    co.n_filters = make_filters(flt, PS_CANB_MAX_FILTERS, r->opt.can_base, rc.accept_mask);
    co.sndbuf_bytes = r->opt.sndbuf_bytes;
    co.log = &r->log;
    e = ps_canb_open(&r->can, r->opt.can_spec, &co, err, errlen);
    if (e != PS_OK) {
        return e == PS_ERR_FORMAT ? PS_EXIT_USAGE : PS_EXIT_FAIL;
    }
    return 0;
}

static int open_sim(ps_run *r, ps_rider_builtin_ctx *bctx, char *err, size_t errlen)
{
    ps_params p;
    ps_trainer_params tp;
    ps_rider_source src[PS_RIDER_N_SOURCES];
    int avail[PS_RIDER_N_SOURCES];
    ps_rider_cmd cmd;
    int e;
    ps_params_default(&p);
    ps_trainer_params_default(&tp);
    e = apply_params(&p, &tp, &r->opt);
    if (e != 0) {
        err[0] = '\0';
        return e;
    }
    ps_rider_sources(src, avail, bctx);
    cmd.effort = r->opt.effort_pct / 100.0;
    cmd.target_cadence_rpm = r->opt.target_cadence_rpm;
    cmd.target_power_W = 0.0;
    e = ps_run_state_init(&r->rs, &p, r->opt.model,
                          r->opt.table >= 0 ? r->opt.table
                          : avail[PS_RIDER_BUILTIN] ? PS_RIDER_BUILTIN
                                                    : PS_RIDER_PASSIVE,
                          &cmd,
                          (double)r->period_ns * 1e-9, r->opt.rk_method, src, avail,
                          !r->opt.idle);
    if (e != PS_OK) {
        if (e == PS_ERR_RANGE && r->rs.sim.bad_param != (size_t)-1) {
            (void)snprintf(err, errlen, "the simulator rejects its parameters (%s, parameter "
                                        "table index %zu) at step %g s",
                           ps_strerror(e), r->rs.sim.bad_param, r->rs.dt_s);
        } else {
            (void)snprintf(err, errlen,
                           "the %s model cannot be initialised with a step of %g s "
                           "(--rate; valid 1e-6..0.02 s): %s",
                           ps_run_model_name(r->opt.model), r->rs.dt_s, ps_strerror(e));
        }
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
    char err[512] = "";
    char why[128];
    int rc, status = PS_EXIT_OK, log_open = 0, can_open = 0;
    double periods;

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
    r->period_ns = (int64_t)llround(1e9 / r->opt.rate_hz);
    r->period_us = (uint32_t)(r->period_ns / 1000);
    if (r->period_ns % 1000 != 0) {
        fprintf(stderr,
                "pedalsim run: --rate %g: the period (%lld ns) is not a whole number of "
                "microseconds (e.g. 500, 1000, 2000, 5000 Hz)\n",
                r->opt.rate_hz, (long long)r->period_ns);
        free(r);
        free(bctx);
        return PS_EXIT_USAGE;
    }
    periods = r->opt.duration_s * 1e9 / (double)r->period_ns;
    r->max_periods = (uint64_t)ceil(periods - 1e-9);
    if (r->opt.duration_s > 0.0 && r->max_periods == 0) {
        r->max_periods = 1;
    }

    rc = open_sim(r, bctx, err, sizeof err);
    if (rc == 0) {
        rc = open_logs(r, err, sizeof err);
        log_open = rc == 0;
    }
    if (rc == 0) {
        rc = open_can(r, err, sizeof err);
        can_open = rc == 0;
    }
    if (rc == 0 && install_signals() != 0) {
        (void)snprintf(err, sizeof err, "cannot install the SIGINT / SIGTERM handlers: %s",
                       strerror(errno));
        rc = PS_EXIT_FAIL;
    }
    r->pmqos_fd = -1;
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

    (void)run_loop(r);
    ps_run_final_status(r);

    if (r->pmqos_fd >= 0) {
        (void)close(r->pmqos_fd);
    }
    ps_canb_close(&r->can);
    if (ps_logwriter_close(&r->log, err, sizeof err) != PS_OK) {
        fprintf(stderr, "pedalsim run: %s\n", err);
        status = PS_EXIT_FAIL;
    }
    if (stop_signal != 0) {
        (void)snprintf(why, sizeof why, "stopped by %s",
                       stop_signal == SIGINT ? "SIGINT" : "SIGTERM");
    } else if (r->hil.end_tick != 0 && r->tick == r->hil.end_tick) {
        (void)snprintf(why, sizeof why, "finished (scenario end)");
    } else {
        (void)snprintf(why, sizeof why, "finished (--duration %g s)", r->opt.duration_s);
    }
    if (r->rs.state == PS_RUN_FAULT) {
        status = PS_EXIT_FAIL;
    }
    if (!r->opt.quiet || status != PS_EXIT_OK) {
        ps_run_report(r, stderr, why);
        ps_run_hil_report(r, stderr);
    }
    ps_sim_terminate(&r->rs.sim);
    ps_run_hil_close(r);
    free(r);
    free(bctx);
    return status;
}
