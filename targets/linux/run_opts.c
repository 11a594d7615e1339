/* run_opts.c - option parsing of `pedalsim run` (run_opts.h). */
#include "run_opts.h"

#include <stdlib.h>
#include <string.h>

#include "can_backend.h"
#include "cli.h"
#include "num_parse.h"
#include "pedalsim/rk.h"
#include "rider_source.h"
#include "text_line.h"

static const char *const model_names[3] = {"ergometer", "track", "trainer"};
static const char *const table_names[4] = {"builtin", "file", "cruise", "passive"};

const char *ps_run_model_name(ps_model_kind m)
{
    unsigned i = (unsigned)m;
    return i < 3u ? model_names[i] : "unknown";
}

const char *ps_run_table_name(int table)
{
    return table >= 0 && table < 4 ? table_names[table] : "unknown";
}

void ps_run_opts_usage(FILE *f)
{
    fprintf(f,
            "usage: pedalsim run [options]\n"
            "\n"
            "Runs the simulator in a fixed-rate loop and streams the message set of\n"
            "hil/pedalsim.dbc; receives Control frames (start, stop, reset, model,\n"
            "table, effort).\n"
            "Stops at --duration, or cleanly on SIGINT / SIGTERM (exit 0).\n"
            "\n"
            "CAN:\n"
            "  --can SPEC         socketcan:IFACE, log:FILE or log:- (candump -L lines on\n"
            "                     stdout; default). log: timestamps are the simulated time\n"
            "                     with --fast, the wall-clock time otherwise\n"
            "  --log-iface NAME   with log: the interface name its lines carry, 1..15\n"
            "                     characters without blanks, '(', ')' or '#' (default can0)\n"
            "  --candump FILE     with socketcan: also record the data frames sent and\n"
            "                     received (remote and error frames: counted, not recorded)\n"
            "  --can-base ID      identifier of the first message, decimal or 0x hex, the\n"
            "                     whole set within 11 bits (default 0x100; the DBC's\n"
            "                     identifiers move with it)\n"
            "  --sndbuf BYTES     socketcan SO_SNDBUF request (default 4096)\n"
            "  --rx-max N         frames read per period at most, data, error and remote\n"
            "                     frames alike (1..1024, default 8: the inbound message\n"
            "                     set needs about 0.13 per ms; more waits in the kernel\n"
            "                     queue, a flood overflows it, counted)\n"
            "\n"
            "Timing:\n"
            "  --rate HZ          loop rate = simulator step rate (default 1000): the\n"
            "                     period must be whole microseconds dividing every message\n"
            "                     cycle time, i.e. 500, 1000, 2000, 2500, 4000, 5000, 8000\n"
            "                     or 10000 Hz\n"
            "  --duration S       stop after S s of simulated time, 0 < S <= 1e7, a whole\n"
            "                     number of loop periods (without --duration: run until\n"
            "                     stopped by SIGINT / SIGTERM or the scenario's end)\n"
            "  --fast             no pacing: as fast as possible (batch runs)\n"
            "  --rt               SCHED_FIFO, mlockall and a pre-faulted stack; also holds\n"
            "                     /dev/cpu_dma_latency at 0 us where writable (as cyclictest)\n"
            "  --rt-priority N    SCHED_FIFO priority with --rt, 1..99 (default 80)\n"
            "  --lockstep MS      with socketcan: after each CrankMotion frame wait up to\n"
            "                     MS ms for the trainer controller's BrakeCommand (one\n"
            "                     the plant refuses answers too; SIGINT / SIGTERM end\n"
            "                     the wait at once). The step counter drives the closed\n"
            "                     loop; with --fast the session is reproducible\n"
            "\n"
            "Simulation:\n"
            "  --model NAME       ergometer, track or trainer (default ergometer)\n");
    fprintf(f,
            "  --table NAME       rider source: builtin (the crank-angle excitation\n"
            "                     pattern), file:PATH or file:builtin (an optimal table\n"
            "                     replayed: its rows, then its crank-angle x cadence map;\n"
            "                     its foot angles; needs the table's step and method,\n"
            "                     e.g. --rate 1000 --rk rk4; the trainer takes the\n"
            "                     ergometer's map), cruise (long sessions: effort\n"
            "                     controller on --cadence, --effort its ceiling),\n"
            "                     passive (default builtin); builtin and file scaled by\n"
            "                     --effort\n"
            "  --force            replay a file table whose parameter hash differs from\n"
            "                     the parameters in use (--param, a scenario's param\n"
            "                     lines), with a warning\n"
            "  --scenario FILE    timed session events (hil/scenarios: rider,\n"
            "                     run control, training-app targets, brake commands)\n"
            "  --idle             start idle, waiting for a Control START frame\n"
            "  --effort PCT       rider effort 0..100 %% (default 100)\n"
            "  --cadence RPM      target cadence 0..250 (default 0: none)\n"
            "  --rk METHOD        integrator: euler, heun, rk3 or rk4 (default rk4)\n"
            "  --param NAME=VALUE set a model parameter (repeatable; `pedalsim params`\n"
            "                     lists them with units and ranges) or a trainer plant\n"
            "                     parameter (trainer_*, pedalsim/trainer.h)\n"
            "\n"
            "Output:\n"
            "  --csv FILE|-       CSV log, one row per logged period; refused when it and\n"
            "                     the candump log (--can log:, by default log:-, or\n"
            "                     --candump) are both standard output, as - or as a\n"
            "                     name of the file or pipe standard output is\n"
            "  --csv-every N      log every N-th period (default 1)\n"
            "  --quiet            no statistics on stderr at exit\n"
            "\n");
    fprintf(f,
            "Logs: a --fast run waits for its log writer (no frame or row lost); a\n"
            "paced run never waits: a full ring drops records, counted at exit. A log\n"
            "write error (closed pipe, full disk) stops a --fast run at once (exit 1); a\n"
            "paced run keeps streaming on the bus (its primary output), loses the rest\n"
            "of that log and exits 1 at the end; the message names the file. A log file\n"
            "another run is writing (locked) is refused before the run starts (exit 1,\n"
            "the file untouched). SIGINT / SIGTERM end a run even when a log reader has\n"
            "stalled: that log is abandoned after 0.5 s, said so, exit 0.\n"
            "\n"
            "Exit status: 0 success (also after SIGINT / SIGTERM), 1 runtime failure\n"
            "(CAN interface missing or down, no SocketCAN in the kernel, send or receive\n"
            "errors on the bus during the run, log write error,\n"
            "log file locked by another run, simulation fault), 2 bad usage (a log path\n"
            "that cannot be created included). Options, the frame schedule, the\n"
            "parameters and the CAN interface are checked before any output file is\n"
            "created or truncated.\n");
}

static int bad(const char *opt, const char *val, const char *what)
{
    fprintf(stderr, "pedalsim run: %s '%s': %s (see pedalsim run --help)\n", opt, val, what);
    return PS_EXIT_USAGE;
}

/* An option given without the one it acts with. */
static int lonely(const char *opt, const char *what)
{
    fprintf(stderr, "pedalsim run: %s %s (see pedalsim run --help)\n", opt, what);
    return PS_EXIT_USAGE;
}

static int num(const char *opt, const char *s, double lo, double hi, double *out)
{
    double v = 0.0;
    char what[96];
    (void)snprintf(what, sizeof what, "expected a number in %g..%g", lo, hi);
    if (ps_num_double(s, &v) != PS_NUM_OK || v < lo || v > hi) {
        return bad(opt, s, what);
    }
    *out = v;
    return 0;
}

static int whole(const char *opt, const char *s, long lo, long hi, long *out)
{
    long v = 0;
    char what[96];
    (void)snprintf(what, sizeof what, "expected a whole number in %ld..%ld", lo, hi);
    if (ps_num_long(s, lo, hi, &v) != PS_NUM_OK) {
        return bad(opt, s, what);
    }
    *out = v;
    return 0;
}

static void defaults(ps_run_opts *o)
{
    memset(o, 0, sizeof *o);
    o->can_spec = "log:-";
    o->rate_hz = 1000.0;
    o->rt_priority = 80;
    o->csv_every = 1;
    o->log_iface = "can0";
    o->model = PS_MODEL_ERGOMETER;
    o->effort_pct = 100.0;
    o->can_base = 0x100;
    o->rx_max = 8;
    o->rk_name = "rk4";
    o->rk_method = PS_RK_RK4;
    o->table = -1;
}

int ps_run_opts_parse(ps_run_opts *o, int argc, char **argv)
{
    int i;
    defaults(o);
    for (i = 1; i < argc; i++) {
        const char *a = argv[i];
        const char *v = i + 1 < argc ? argv[i + 1] : NULL;
        long l = 0;
        int takes = 1;
        if (strcmp(a, "--help") == 0 || strcmp(a, "-h") == 0) {
            ps_run_opts_usage(stdout);
            return -1;
        }
        if (strcmp(a, "--fast") == 0) {
            o->fast = 1;
            takes = 0;
        } else if (strcmp(a, "--rt") == 0) {
            o->rt = 1;
            takes = 0;
        } else if (strcmp(a, "--idle") == 0) {
            o->idle = 1;
            takes = 0;
        } else if (strcmp(a, "--quiet") == 0) {
            o->quiet = 1;
            takes = 0;
        } else if (strcmp(a, "--force") == 0) {
            o->force = 1;
            takes = 0;
        } else if (strncmp(a, "--", 2) != 0) {
            return bad("argument", a, "not an option (options start with --)");
        } else if (v == NULL) {
            static const char *const known[] = {
                "--can", "--log-iface", "--candump", "--can-base", "--sndbuf", "--rx-max",
                "--rate", "--duration", "--rt-priority", "--model", "--effort",
                "--cadence", "--csv", "--csv-every", "--rk", "--param", "--table",
                "--scenario", "--lockstep"};
            size_t k;
            for (k = 0; k < sizeof known / sizeof known[0]; k++) {
                if (strcmp(a, known[k]) == 0) {
                    return bad(a, "", "needs a value");
                }
            }
            return bad("option", a, "unknown");
        }
        if (!takes) {
            continue;
        }
        if (ps_cli_value("pedalsim run", a, v) != 0 || v == NULL) {
            return PS_EXIT_USAGE;
        }
        if (strcmp(a, "--can") == 0) {
            o->can_spec = v;
        } else if (strcmp(a, "--log-iface") == 0) {
            o->log_iface = v;
            o->given |= PS_RUN_GIVEN_LOG_IFACE;
        } else if (strcmp(a, "--candump") == 0) {
            o->candump_path = v;
        } else if (strcmp(a, "--csv") == 0) {
            o->csv_path = v;
        } else if (strcmp(a, "--can-base") == 0) {
            unsigned long id = 0;
            if (ps_num_id(v, 0x7FFul, &id) != PS_NUM_OK) {
                return bad(a, v, "expected an identifier 0..0x7FF (decimal or 0x hex)");
            }
            o->can_base = (uint32_t)id;
        } else if (strcmp(a, "--sndbuf") == 0) {
            if (whole(a, v, 1, 1L << 24, &l) != 0) {
                return PS_EXIT_USAGE;
            }
            o->sndbuf_bytes = (int)l;
            o->given |= PS_RUN_GIVEN_SNDBUF;
        } else if (strcmp(a, "--rx-max") == 0) {
            if (whole(a, v, 1, 1024, &l) != 0) {
                return PS_EXIT_USAGE;
            }
            o->rx_max = (int)l;
            o->given |= PS_RUN_GIVEN_RX_MAX;
        } else if (strcmp(a, "--rate") == 0) {
            if (num(a, v, PS_RUN_RATE_MIN_HZ, PS_RUN_RATE_MAX_HZ, &o->rate_hz) != 0) {
                return PS_EXIT_USAGE;
            }
        } else if (strcmp(a, "--duration") == 0) {
            double d = 0.0;
            if (ps_num_double(v, &d) != PS_NUM_OK || !(d > 0.0 && d <= 1e7)) {
                return bad(a, v, "expected a time 0 < S <= 1e7 s (leave --duration out to run "
                                 "until stopped)");
            }
            o->duration_s = d;
        } else if (strcmp(a, "--rt-priority") == 0) {
            if (whole(a, v, 1, 99, &l) != 0) {
                return PS_EXIT_USAGE;
            }
            o->rt_priority = (int)l;
            o->given |= PS_RUN_GIVEN_RT_PRIORITY;
        } else if (strcmp(a, "--model") == 0) {
            unsigned m;
            for (m = 0; m < 3u && strcmp(v, model_names[m]) != 0; m++) {
            }
            if (m == 3u) {
                return bad(a, v, "expected ergometer, track or trainer");
            }
            o->model = (ps_model_kind)m;
        } else if (strcmp(a, "--effort") == 0) {
            if (num(a, v, 0.0, 100.0, &o->effort_pct) != 0) {
                return PS_EXIT_USAGE;
            }
        } else if (strcmp(a, "--cadence") == 0) {
            if (num(a, v, 0.0, 250.0, &o->target_cadence_rpm) != 0) {
                return PS_EXIT_USAGE;
            }
        } else if (strcmp(a, "--rk") == 0) {
            int m = ps_rk_method_from_name(v);
            if (m < 0) {
                return bad(a, v, "expected euler, heun, rk3 or rk4");
            }
            o->rk_name = v;
            o->rk_method = m;
        } else if (strcmp(a, "--param") == 0) {
            const char *eq = strchr(v, '=');
            if (eq == NULL || eq == v || eq[1] == '\0') {
                return bad(a, v, "expected NAME=VALUE");
            }
            if (o->n_params >= PS_RUN_MAX_PARAMS) {
                return bad(a, v, "too many --param options (64 at most)");
            }
            {
                /* one value a name, as in a config file (the last one
                 * silently won) */
                const size_t len = (size_t)(eq - v);
                int k;
                for (k = 0; k < o->n_params; k++) {
                    if (strncmp(o->params[k], v, len) == 0 && o->params[k][len] == '=') {
                        return bad(a, v, "the parameter is already set by an earlier --param");
                    }
                }
            }
            o->params[o->n_params++] = v;
        } else if (strcmp(a, "--table") == 0) {
            int t = PS_RIDER_FILE;
            o->table_file = NULL;
            if (strncmp(v, "file:", 5) == 0) {
                if (v[5] == '\0') {
                    return bad(a, v, "file: needs a table: file:PATH or file:builtin");
                }
                o->table_file = v + 5;
            } else {
                for (t = 0; t < 4 && strcmp(v, table_names[t]) != 0; t++) {
                }
            }
            if (t == PS_RIDER_FILE && o->table_file == NULL) {
                return bad(a, v, "the table replay is file:PATH or file:builtin");
            }
            if (t == 4) {
                return bad(a, v, "expected builtin, file:PATH, file:builtin, cruise or passive");
            }
            o->table = t;
        } else if (strcmp(a, "--scenario") == 0) {
            o->scenario_path = v;
        } else if (strcmp(a, "--lockstep") == 0) {
            if (whole(a, v, 1, 60000, &l) != 0) {
                return PS_EXIT_USAGE;
            }
            o->lockstep_ms = (int)l;
        } else if (strcmp(a, "--csv-every") == 0) {
            if (whole(a, v, 1, 1000000, &l) != 0) {
                return PS_EXIT_USAGE;
            }
            o->csv_every = (int)l;
            o->given |= PS_RUN_GIVEN_CSV_EVERY;
        } else {
            return bad("option", a, "unknown");
        }
        i++;
    }
    if (strncmp(o->can_spec, "socketcan:", 10) != 0 && strncmp(o->can_spec, "log:", 4) != 0) {
        return bad("--can", o->can_spec, "expected socketcan:IFACE, log:FILE or log:-");
    }
    if (o->can_spec[strncmp(o->can_spec, "log:", 4) == 0 ? 4 : 10] == '\0') {
        return bad("--can", o->can_spec, "the interface or file name is missing");
    }
    if (strncmp(o->can_spec, "log:", 4) == 0 && !ps_canb_iface_name_ok(o->log_iface)) {
        return bad("--log-iface", ps_text_echoable(o->log_iface) ? o->log_iface : "(not echoed)",
                   "expected 1..15 printable characters without blanks, '(', ')' or '#'");
    }
    if (strncmp(o->can_spec, "socketcan:", 10) == 0 && !ps_canb_iface_name_ok(o->can_spec + 10)) {
        /* the kernel's IFNAMSIZ; checked here as bad usage (exit 2), not at
         * the bus's opening (a runtime failure) */
        return bad("--can", ps_text_echoable(o->can_spec) ? o->can_spec : "(not echoed)",
                   "an interface name has 1..15 printable characters without blanks, '(', ')' "
                   "or '#'");
    }
    if (o->candump_path != NULL && strncmp(o->can_spec, "socketcan:", 10) != 0) {
        return bad("--candump", o->candump_path, "only with --can socketcan:IFACE (log: "
                                                 "already writes a candump log)");
    }
    if (o->csv_path != NULL && strcmp(o->csv_path, "-") == 0 &&
        strcmp(o->can_spec, "log:-") == 0) {
        return bad("--csv", "-", "stdout already carries the candump log (--can log:-)");
    }
    if (o->lockstep_ms > 0 && strncmp(o->can_spec, "socketcan:", 10) != 0) {
        char v[16], what[PS_CLI_MSG_MAX];
        (void)snprintf(v, sizeof v, "%d", o->lockstep_ms);
        (void)snprintf(what, sizeof what,
                       "lock-step needs --can socketcan:IFACE (a controller on the bus), not "
                       "--can %s",
                       o->can_spec);
        return bad("--lockstep", v, what);
    }
    if (o->rt && o->fast) {
        return bad("--rt", "--fast", "--rt paces a real-time loop; --fast has no pacing");
    }
    /* an option that cannot act is refused, not ignored */
    if ((o->given & PS_RUN_GIVEN_CSV_EVERY) != 0u && o->csv_path == NULL) {
        return lonely("--csv-every", "only applies to --csv");
    }
    if ((o->given & PS_RUN_GIVEN_RT_PRIORITY) != 0u && !o->rt) {
        return lonely("--rt-priority", "only applies to --rt");
    }
    if ((o->given & (PS_RUN_GIVEN_SNDBUF | PS_RUN_GIVEN_RX_MAX)) != 0u &&
        strncmp(o->can_spec, "socketcan:", 10) != 0) {
        char what[PS_CLI_MSG_MAX];
        (void)snprintf(what, sizeof what, "only applies to --can socketcan:IFACE, not --can %s",
                       o->can_spec);
        return lonely((o->given & PS_RUN_GIVEN_SNDBUF) != 0u ? "--sndbuf" : "--rx-max", what);
    }
    if ((o->given & PS_RUN_GIVEN_LOG_IFACE) != 0u && strncmp(o->can_spec, "log:", 4) != 0) {
        return lonely("--log-iface", "only applies to --can log: (a --candump log of socketcan: "
                                     "names its interface)");
    }
    if (o->force && o->table_file == NULL) {
        return lonely("--force", "only applies to --table file:PATH or file:builtin");
    }
    return 0;
}
