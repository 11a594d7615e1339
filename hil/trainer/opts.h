/*
 * opts.h - the command line of ps-trainer (hil/trainer): every option,
 * its range and its default, and `--help`.
 *
 * ps_trn_opts_parse() turns argv into a ps_trn_opts, checking every value
 * (numbers must parse completely, be finite and lie in the range --help
 * gives) and the combinations (exactly one of --can socketcan:IFACE and
 * --stdio; --ready and --duration only with --can, --iface only with
 * --stdio). Its controller configuration (cfg) is ready for ps_tctl_init,
 * which still checks the targets and parameters against each other.
 *
 * Errors: on bad usage one line on stderr naming the option, the value and
 * what was expected, then the hint to --help ("an unknown --param NAME"
 * lists the trainer parameters instead); the value is missing when the next
 * argument starts with "--" (it is an option, not a file called --quiet).
 *
 * Memory: nothing is allocated; the strings point into argv.
 *
 * Names: ps_trn_ is the ps-trainer program (its controller is ps_tctl_,
 * tctl.h; ps_trainer_ is the core's trainer plant, pedalsim/trainer.h).
 */
#ifndef PS_TRN_OPTS_H
#define PS_TRN_OPTS_H

#include <stdio.h>

#include "tctl.h"

typedef struct {
    const char *can_spec;     /* --can socketcan:IFACE (NULL: not given)        */
    const char *iface;        /* --iface NAME, 1..15 printable characters without blanks,
                                 '(', ')' or '#' (--stdio only; NULL: each
                                 input line's)                                 */
    const char *log_path;     /* --log FILE: the CSV of the control steps       */
    const char *ready_path;   /* --ready FILE (--can only)                      */
    int stdio;                /* --stdio: candump -L in, frames out             */
    int quiet;                /* --quiet: no statistics at exit                 */
    int have_bench;           /* --bench-torque given (it sets cfg.mode TORQUE) */
    double duration_s;        /* --duration S, (0, 1e7] s of wall time (--can
                                 only; 0: until SIGINT / SIGTERM)              */
    double bench_lo, bench_hi;/* --bench-torque L:H:S, 0 <= L < H <= 655 N*m   */
    double bench_s;           /* ... S, 0.1..3600 s of bus time per level       */
    double rider_kg, bike_kg; /* --rider-mass, --bike-mass (with have_*)        */
    double crr, cda_rho;      /* --crr, --cdarho (with have_*)                  */
    int have_rider, have_bike, have_crr, have_cda_rho;
    ps_tctl_config cfg;       /* the controller: ps_tctl_config_default, then
                                 --can-base, --mode, the targets, --guard,
                                 --ramp, --flywheel-inertia, --sim-timeout and
                                 --param; cfg.cmd.road is SIM's road: the
                                 trainer parameters (--param or their
                                 defaults), overridden by --crr, --cdarho,
                                 --rider-mass, --bike-mass                     */
} ps_trn_opts;

/* Defaults, then argv (argv[0] is the program). Returns 0; 2 after a usage
 * error (said on stderr); -1 after --help / -h (the usage is on stdout: the
 * caller exits 0). */
int ps_trn_opts_parse(int argc, char **argv, ps_trn_opts *o);

/* The text of --help, to f. */
void ps_trn_usage(FILE *f);

#endif /* PS_TRN_OPTS_H */
