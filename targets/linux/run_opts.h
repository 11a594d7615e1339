/*
 * run_opts.h - the command line of `pedalsim run` (targets/linux).
 *
 * ps_run_opts_parse() turns argv into a ps_run_opts, checking every value
 * (numbers must parse completely, be finite and lie in their documented
 * range). On bad usage it prints one line naming the option and what was
 * expected, then the hint to --help, on stderr, and returns PS_EXIT_USAGE
 * (2); `--help` prints ps_run_opts_usage() on stdout and returns -1 (the
 * caller exits 0). Nothing is allocated: strings point into argv.
 */
#ifndef PS_RUN_OPTS_H
#define PS_RUN_OPTS_H

#include <stdint.h>
#include <stdio.h>

#include "pedalsim/sim.h"

#define PS_RUN_MAX_PARAMS 64

/* --rate range; within it the frame schedule accepts only the rates whose
 * period is whole microseconds dividing every message cycle time (2 ms):
 * 500, 1000, 2000, 2500, 4000, 5000, 8000, 10000 Hz (cmd_run.c checks it
 * against ps_can_tx_init and lists them in its message). */
#define PS_RUN_RATE_MIN_HZ 500.0
#define PS_RUN_RATE_MAX_HZ 10000.0

typedef struct {
    const char *can_spec;     /* --can SPEC (default "log:-")                  */
    double rate_hz;           /* --rate HZ: loop rate, 500..10000 (1000)       */
    double duration_s;        /* --duration S: simulated time, (0, 1e7] s;
                                 0 = not given: until stopped                 */
    int fast;                 /* --fast: no pacing                             */
    int rt;                   /* --rt                                          */
    int rt_priority;          /* --rt-priority N, 1..99 (80)                   */
    const char *csv_path;     /* --csv FILE|-                                  */
    int csv_every;            /* --csv-every N periods, 1..1000000 (1)        */
    const char *candump_path; /* --candump FILE (socketcan: record frames)     */
    const char *log_iface;    /* --log-iface NAME (default "can0"), 1..15 printable
                                 characters, no blanks, '(', ')' or '#'      */
    ps_model_kind model;      /* --model ergometer|track|trainer               */
    int idle;                 /* --idle: wait for a START control frame       */
    double effort_pct;        /* --effort PCT, 0..100 (100)                    */
    double target_cadence_rpm;/* --cadence RPM, 0..250 (0 = none)             */
    uint32_t can_base;        /* --can-base ID, decimal or 0x hex (0x100)      */
    int sndbuf_bytes;         /* --sndbuf BYTES (0 = backend default)         */
    int rx_max;               /* --rx-max N frames (any kind) read per period,
                                 1..1024 (8)                                 */
    int quiet;                /* --quiet: no statistics at exit               */
    const char *rk_name;      /* --rk euler|heun|rk3|rk4 (rk4)                 */
    int rk_method;            /* its ps_rk_method                              */
    const char *params[PS_RUN_MAX_PARAMS]; /* --param NAME=VALUE, as given   */
    int n_params;
    int table;                /* --table builtin|file:T|cruise|passive (-1 = default) */
    const char *table_file;   /* T of --table file:T: a table file or builtin  */
    const char *scenario_path;/* --scenario FILE (scenario_file.h)            */
    int lockstep_ms;          /* --lockstep MS, 1..60000 (0 = off; run_hil.h) */
    int force;                /* --force: a file table whose parameter hash
                                 differs is replayed, with a warning       */
    unsigned given;           /* PS_RUN_GIVEN_* of the options given        */
} ps_run_opts;

/* Options that act only together with another one: given without it, they
 * are refused, not ignored. */
#define PS_RUN_GIVEN_CSV_EVERY 1u
#define PS_RUN_GIVEN_RT_PRIORITY 2u
#define PS_RUN_GIVEN_SNDBUF 4u
#define PS_RUN_GIVEN_RX_MAX 8u
#define PS_RUN_GIVEN_LOG_IFACE 16u

/* Defaults, then argv (argv[0] is "run"). Returns 0, PS_EXIT_USAGE, or -1
 * after --help. */
int ps_run_opts_parse(ps_run_opts *o, int argc, char **argv);

void ps_run_opts_usage(FILE *f);

/* Name of a model kind as accepted by --model ("ergometer", ...). */
const char *ps_run_model_name(ps_model_kind m);

/* Name of a rider source (table value) as accepted by --table
 * ("builtin", "file", "cruise", "passive"; "unknown" otherwise). */
const char *ps_run_table_name(int table);

#endif /* PS_RUN_OPTS_H */
