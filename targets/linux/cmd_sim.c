/*
 * cmd_sim.c - `pedalsim sim`: runs the model as fast as possible from the
 * initial state, optionally logs every N-th step to CSV, prints a summary.
 *
 *   pedalsim sim --model ergometer|track|trainer [--duration S] [--dt S]
 *                [--method rk4|rk3|heun|euler] [--excitation builtin|none]
 *                [--config FILE] [--log FILE.csv] [--every N] [--brake NM]
 *                [--table FILE|builtin [--force]]
 *
 * --table replays an optimal table (table_replay.h): its excitations, dt,
 * integrator and initial foot angles; the run's distance then equals the
 * table's exactly (printed as a check).
 *
 * An option that cannot act on the run is refused (exit 2), not ignored:
 * --excitation with --table, --force without --table, --every without
 * --log, --brake with the track model (which has no brake input).
 *
 * --duration must be a whole number of --dt steps (up to rounding, ps_cli_is_whole),
 * at most SIM_MAX_STEPS of them: anything else is refused before the run
 * starts. SIGINT/SIGTERM stop the run at the next step: the log
 * is abandoned (its temporary file removed, an old file at the path kept),
 * no summary is printed.
 *
 * Exit status: 0 done; 1 the run failed (non-finite state or singular KKT
 * system: message with the step number; the log is not written) or the log
 * could not be written; 2 bad options, config file or parameters (message
 * names option/file/line/key), an unusable --log path (checked before the
 * run: a folder, a missing or unwritable folder, a file the final rename
 * could not replace, the --config or --table file itself, also through a
 * link), a duration that is not a whole number of steps, more than
 * SIM_MAX_STEPS steps: nothing is written; 130 interrupted
 * (SIGINT or SIGTERM; the log is not written).
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "config.h"
#include "csv.h"
#include "joint_watch.h"
#include "out_file.h"
#include "pedalsim/error.h"
#include "pedalsim/excitation.h"
#include "pedalsim/sim.h"
#include "num_parse.h"
#include "param_text.h"
#include "sim_why.h"
#include "table_replay.h"

int ps_cmd_sim(int argc, char **argv);

/* the longest run accepted: at about 30 us a step (track, logging every
 * step, measured) some 9 hours, and a --log of every step hundreds of GB */
#define SIM_MAX_STEPS 1000000000.0

/* the exit status of an interrupted run (128 + SIGINT, the shell's) */
#define SIM_EXIT_INTERRUPTED 130

static void usage(FILE *f)
{
    fprintf(f,
            "usage: pedalsim sim --model ergometer|track|trainer [--duration S] [--dt S]\n"
            "                    [--method rk4|rk3|heun|euler] [--excitation builtin|none]\n"
            "                    [--config FILE] [--log FILE.csv] [--every N] [--brake NM]\n"
            "                    [--table FILE|builtin [--force]]\n"
            "  Runs the model from its initial state (model.h) as fast as possible.\n"
            "  --duration S    simulated time, s (default 6), a whole number of --dt steps\n"
            "  --dt S          step, s (default 0.001)\n"
            "  --method M      Runge-Kutta method (default rk4)\n"
            "  --excitation E  builtin: crank-angle-phased pattern (excitation.h); none: u = 0\n"
            "  --config FILE   parameter file (`name = value`, see `pedalsim params`)\n"
            "  --log FILE.csv  CSV log, one row per --every N steps (default 1); written to\n"
            "                  a temporary file renamed into place at the end (a device or\n"
            "                  FIFO is written directly; a symbolic link is followed);\n"
            "                  - or /dev/stdout: standard output, as the shell opened it\n"
            "                  (the summary then goes to stderr)\n"
            "  --brake NM      constant brake torque (ergometer/trainer only), N*m\n"
            "                  (default 0)\n"
            "  --table T       replay an optimal table file, or `builtin` (the model's\n"
            "                  built-in table; builtin:MODEL, as plot takes it, when MODEL\n"
            "                  is --model): its excitations, dt, method and initial foot\n"
            "                  angles; after its end the crank-angle x cadence map drives.\n"
            "                  Duration defaults to the table's. A table made for other\n"
            "                  parameters (hash mismatch) is refused unless --force. A table\n"
            "                  whose map cannot be built (less than one revolution) is\n"
            "                  replayed with a warning, and no longer than itself.\n"
            "                  Not with --excitation; --force only with --table,\n"
            "                  --every only with --log\n"
            "  At most 1e9 steps (--duration / --dt). Ctrl-C (SIGINT) or SIGTERM stops the\n"
            "  run: the log is not written (an old file at its path is kept).\n"
            "  Exit status: 0 done; 1 the run failed or the log could not be written;\n"
            "  2 bad options, config, table or --log path (also a --log naming the\n"
            "  --config or --table file), or more than 1e9 steps: nothing written;\n"
            "  130 interrupted.\n");
}

static int known_option(const char *opt)
{
    static const char *const known[] = {"--model", "--duration", "--dt",
                                        "--method", "--excitation", "--config",
                                        "--log", "--every", "--brake", "--table"};
    size_t i;
    for (i = 0; i < sizeof known / sizeof known[0]; i++) {
        if (strcmp(opt, known[i]) == 0) {
            return 1;
        }
    }
    return 0;
}

typedef struct {
    int model, method, excitation;
    double duration_s, dt_s, brake_Nm;
    long every;
    const char *config, *log;
    const char *table;           /* --table FILE|builtin (NULL: none)        */
    int force, dt_set, method_set, duration_set;
    int excitation_set, every_set, brake_set;
} sim_opts;

static int parse_opts(int argc, char **argv, sim_opts *o)
{
    int a;
    o->model = -1;
    o->method = PS_RK_RK4;
    o->excitation = 1;
    o->duration_s = 6.0;
    o->dt_s = 1e-3;
    o->brake_Nm = 0.0;
    o->every = 1;
    o->config = NULL;
    o->log = NULL;
    o->table = NULL;
    o->force = o->dt_set = o->method_set = o->duration_set = 0;
    o->excitation_set = o->every_set = o->brake_set = 0;
    for (a = 1; a < argc; a++) {
        const char *opt = argv[a], *val = a + 1 < argc ? argv[a + 1] : NULL;
        if (strcmp(opt, "--help") == 0 || strcmp(opt, "-h") == 0) {
            usage(stdout);
            return 1;
        }
        if (strcmp(opt, "--force") == 0) {
            o->force = 1;
            continue;
        }
        if (strncmp(opt, "--", 2) != 0 || strlen(opt) < 3) {
            fprintf(stderr, "pedalsim sim: unexpected argument '%s'\n", opt);
            return -1;
        }
        if (!known_option(opt)) {
            fprintf(stderr, "pedalsim sim: unknown option '%s'\n", opt);
            return -1;
        }
        if (ps_cli_value("pedalsim sim", opt, val) != 0 || val == NULL ||
            ps_cli_once("pedalsim sim", opt, argv, a) != 0) {
            return -1;
        }
        a++;
        if (strcmp(opt, "--model") == 0) {
            o->model = ps_model_kind_from_name(val);
            if (o->model < 0) {
                fprintf(stderr, "pedalsim sim: --model: unknown model '%s' (ergometer, track, "
                                "trainer)\n",
                        val);
                return -1;
            }
        } else if (strcmp(opt, "--table") == 0) {
            o->table = val;
        } else if (strcmp(opt, "--method") == 0) {
            o->method_set = 1;
            o->method = ps_rk_method_from_name(val);
            if (o->method < 0) {
                fprintf(stderr, "pedalsim sim: --method: unknown method '%s' (rk4, rk3, heun, "
                                "euler)\n",
                        val);
                return -1;
            }
        } else if (strcmp(opt, "--excitation") == 0) {
            o->excitation_set = 1;
            if (strcmp(val, "builtin") == 0) {
                o->excitation = 1;
            } else if (strcmp(val, "none") == 0) {
                o->excitation = 0;
            } else {
                fprintf(stderr, "pedalsim sim: --excitation: unknown '%s' (builtin, none)\n", val);
                return -1;
            }
        } else if (strcmp(opt, "--duration") == 0) {
            o->duration_set = 1;
            if (ps_cli_number("pedalsim sim", opt, val, 0.0, 1.0e6, &o->duration_s) != 0) {
                return -1;
            }
        } else if (strcmp(opt, "--dt") == 0) {
            o->dt_set = 1;
            if (ps_cli_number("pedalsim sim", opt, val, 1e-6, 0.02, &o->dt_s) != 0) {
                return -1;
            }
        } else if (strcmp(opt, "--brake") == 0) {
            o->brake_set = 1;
            if (ps_cli_number("pedalsim sim", opt, val, 0.0, 1.0e4, &o->brake_Nm) != 0) {
                return -1;
            }
        } else if (strcmp(opt, "--every") == 0) {
            o->every_set = 1;
            long ev = 0;
            const int nrc = ps_num_long(val, 1, 1000000000L, &ev);
            if (nrc != PS_NUM_OK) {
                /* decimal digits only: 1.99999999999999999 read as a
                 * double was 2 */
                fprintf(stderr, "pedalsim sim: --every: '%s' %s 1..1000000000\n", val,
                        nrc == PS_NUM_RANGE ? "is out of range" : "is not a whole number in");
                return -1;
            }
            o->every = ev;
        } else if (strcmp(opt, "--config") == 0) {
            o->config = val;
        } else {
            o->log = val;
        }
    }
    if (o->model < 0) {
        fprintf(stderr, "pedalsim sim: --model is required (ergometer, track, trainer)\n");
        return -1;
    }
    /* an option that cannot act on this run is refused, not ignored */
    if (o->force && o->table == NULL) {
        fprintf(stderr, "pedalsim sim: --force only applies to --table (it accepts a table "
                        "made for other parameters)\n");
        return -1;
    }
    if (o->excitation_set && o->table != NULL) {
        fprintf(stderr, "pedalsim sim: --excitation and --table exclude each other (the "
                        "table's excitations drive the run)\n");
        return -1;
    }
    if (o->every_set && o->log == NULL) {
        fprintf(stderr, "pedalsim sim: --every only applies to --log (the log's row "
                        "interval)\n");
        return -1;
    }
    if (o->brake_set && o->model == PS_MODEL_TRACK) {
        fprintf(stderr, "pedalsim sim: --brake: the track model has no brake (ergometer and "
                        "trainer only)\n");
        return -1;
    }
    return 0;
}

static const char *model_name(int m)
{
    return m == PS_MODEL_TRACK ? "track" : (m == PS_MODEL_TRAINER ? "trainer" : "ergometer");
}

int ps_cmd_sim(int argc, char **argv)
{
    static ps_sim sim; /* several kB: not on the stack */
    sim_opts o;
    ps_params p;
    ps_inputs in;
    ps_outputs out;
    ps_csv csv;
    char msg[PS_CONFIG_MSG_MAX];
    unsigned long long n, i, diff_row = 0;
    double diff_want = 0.0, diff_got = 0.0;
    int diff_col = -1;
    double peak_p = 0.0, peak_t = 0.0, max_pos = 0.0, max_drift = 0.0, max_res = 0.0;
    ps_joint_watch jw;
    int rc, logging = 0;
    ps_replay rp;
    FILE *sum = stdout; /* the summary: on stderr when the log is on stdout */

    rc = parse_opts(argc, argv, &o);
    if (rc != 0) {
        if (rc < 0) {
            usage(stderr);
            return PS_EXIT_USAGE;
        }
        return PS_EXIT_OK;
    }
    if (o.table != NULL && strncmp(o.table, "builtin:", 8) == 0) {
        /* plot's spelling of a built-in table; sim replays the --model's */
        const int m = ps_model_kind_from_name(o.table + 8);
        if (m != o.model) {
            fprintf(stderr, "pedalsim sim: --table %s: %s (sim replays the built-in table of "
                            "its --model %s: --table builtin)\n",
                    o.table, m < 0 ? "unknown model" : "not the --model", model_name(o.model));
            return PS_EXIT_USAGE;
        }
        o.table = "builtin";
    }
    if (o.log != NULL) {
        const char *input = NULL, *what = NULL;
        if (ps_out_same_file(o.log, o.config)) {
            input = o.config;
            what = "--config";
        } else if (o.table != NULL && strcmp(o.table, "builtin") != 0 &&
                   ps_out_same_file(o.log, o.table)) {
            input = o.table;
            what = "--table";
        }
        if (input != NULL) {
            fprintf(stderr, "pedalsim sim: --log %s is the %s file %s (the same file): "
                            "refusing to overwrite an input\n",
                    o.log, what, input);
            return PS_EXIT_USAGE;
        }
    }
    ps_params_default(&p);
    if (o.config != NULL && ps_config_load(o.config, &p, msg, sizeof msg) != 0) {
        fprintf(stderr, "pedalsim sim: %s\n", msg);
        return PS_EXIT_USAGE;
    }
    (void)ps_params_warn_other_models(stderr, "pedalsim sim", &p, (ps_model_kind)o.model);
    if (o.table != NULL) {
        int warned;
        char tmsg[PS_CLI_MSG_MAX];
        if (ps_replay_open(&rp, o.table, (ps_model_kind)o.model, &p, o.force, &warned, tmsg,
                           sizeof tmsg) != PS_OK) {
            fprintf(stderr, "pedalsim sim: --table: %s\n", tmsg);
            return PS_EXIT_USAGE;
        }
        if (warned) {
            fprintf(stderr, "pedalsim sim: warning: %s\n", tmsg);
        }
        if (rp.note[0] != '\0') {
            fprintf(stderr, "pedalsim sim: warning: %s\n", rp.note);
        }
        if ((o.dt_set && o.dt_s != rp.table.dt_s) ||
            (o.method_set && o.method != rp.table.rk_method)) {
            fprintf(stderr, "pedalsim sim: --table: the table was made with dt %g s and %s; "
                            "--dt/--method must match it (or be left out)\n",
                    rp.table.dt_s, ps_rk_tableau_get(rp.table.rk_method)->name);
            ps_replay_close(&rp);
            return PS_EXIT_USAGE;
        }
        o.dt_s = rp.table.dt_s;
        o.method = rp.table.rk_method;
        if (!o.duration_set) {
            o.duration_s = (double)rp.table.n_steps * rp.table.dt_s;
        }
        if (!rp.have_map && llround(o.duration_s / o.dt_s) > (long long)rp.table.n_steps) {
            fprintf(stderr, "pedalsim sim: --table: --duration %g s is longer than the table "
                            "(%u steps, %g s) and there is no map to continue with\n",
                    o.duration_s, rp.table.n_steps, (double)rp.table.n_steps * rp.table.dt_s);
            ps_replay_close(&rp);
            return PS_EXIT_USAGE;
        }
    }
    {
        /* n whole steps: a duration between two steps would be rounded
         * silently (0.0015 s at 1 ms ran 2 steps, 0.0004 s none) */
        const double steps = o.duration_s / o.dt_s;
        if (!ps_cli_is_whole(steps)) {
            fprintf(stderr, "pedalsim sim: --duration %.12g s is not a whole number of %s "
                            "%.12g s steps (%.12g)\n",
                    o.duration_s, o.table != NULL ? "the table's dt" : "--dt", o.dt_s, steps);
            if (o.table != NULL) {
                ps_replay_close(&rp);
            }
            return PS_EXIT_USAGE;
        }
    }
    if (o.duration_s / o.dt_s > SIM_MAX_STEPS) {
        fprintf(stderr, "pedalsim sim: --duration %.12g s at --dt %.12g s is %.12g steps, more "
                        "than the limit of %.0e steps\n",
                o.duration_s, o.dt_s, o.duration_s / o.dt_s, SIM_MAX_STEPS);
        if (o.table != NULL) {
            ps_replay_close(&rp);
        }
        return PS_EXIT_USAGE;
    }
    rc = ps_sim_init(&sim, &p, (ps_model_kind)o.model, o.dt_s, o.method);
    if (rc != PS_OK) {
        if (sim.bad_param != (size_t)-1 && ps_params_desc_at(sim.bad_param) != NULL) {
            fprintf(stderr, "pedalsim sim: parameter %s: %s %s\n",
                    ps_params_desc_at(sim.bad_param)->name, ps_strerror(rc),
                    ps_sim_param_why(&p, sim.bad_param, o.dt_s));
        } else {
            const char *why = ps_sim_init_why(&p, (ps_model_kind)o.model, rc);
            fprintf(stderr, "pedalsim sim: cannot set up the %s model: %s%s%s\n",
                    model_name(o.model), ps_strerror(rc), why[0] != '\0' ? " " : "", why);
        }
        if (o.table != NULL) {
            ps_replay_close(&rp);
        }
        return PS_EXIT_USAGE;
    }
    if (o.log != NULL) {
        if (ps_csv_open(&csv, o.log, msg, sizeof msg) != 0) {
            fprintf(stderr, "pedalsim sim: --log: %s\n", msg);
            if (o.table != NULL) {
                ps_replay_close(&rp);
            }
            return PS_EXIT_USAGE;
        }
        logging = 1;
        if (ps_out_is_stdout(o.log)) {
            sum = stderr; /* standard output carries the CSV alone */
        }
    }
    ps_cli_catch_interrupt(NULL); /* it stops at the next step */
    memset(&in, 0, sizeof in);
    in.brake_torque_Nm = o.brake_Nm;
    out = *ps_sim_outputs(&sim);
    /* the peaks: the maxima over the rows, the initial state's included (as
     * plot and optimize report them; a run that only brakes the crank has a
     * negative peak) */
    peak_p = out.crank_power_W;
    peak_t = out.crank_torque_total_Nm;
    ps_joint_watch_init(&jw);
    ps_joint_watch_add(&jw, &out);
    n = (unsigned long long)llround(o.duration_s / o.dt_s);
    if (logging) {
        ps_csv_row(&csv, &out, &in);
    }
    for (i = 0; i < n; i++) {
        if (ps_cli_interrupted) {
            fprintf(stderr, "pedalsim sim: interrupted at step %llu of %llu (t = %.6g s)%s\n", i,
                    n, out.t_s, logging ? "; the log was not written" : "");
            if (logging) {
                ps_csv_abort(&csv);
            }
            if (o.table != NULL) {
                ps_replay_close(&rp);
            }
            return SIM_EXIT_INTERRUPTED;
        }
        if (o.table != NULL) {
            if (diff_col < 0 && i <= rp.table.n_steps) {
                diff_col = ps_replay_row_differs(&rp, (uint32_t)i, &out, &diff_want, &diff_got);
                diff_row = i;
            }
            rc = ps_replay_u(&rp, &out, in.u);
            if (rc != PS_OK) {
                fprintf(stderr, "pedalsim sim: --table: no excitations for step %llu: %s\n",
                        i + 1, ps_strerror(rc));
                ps_replay_close(&rp);
                if (logging) {
                    ps_csv_abort(&csv);
                }
                return PS_EXIT_FAIL;
            }
        } else if (o.excitation) {
            ps_excitation_builtin(&p, out.crank_angle_rad, in.u);
        }
        rc = ps_sim_step(&sim, &in, &out);
        if (rc != PS_OK) {
            fprintf(stderr, "pedalsim sim: the run stopped at step %llu (t = %.6f s): %s%s\n",
                    (unsigned long long)sim.fail_step, (double)sim.fail_step * o.dt_s,
                    ps_strerror(rc),
                    rc == PS_ERR_SINGULAR ? " (singular KKT system: degenerate leg posture)"
                                          : "");
            if (logging) {
                ps_csv_abort(&csv);
            }
            if (o.table != NULL) {
                ps_replay_close(&rp);
            }
            return PS_EXIT_FAIL;
        }
        if (out.crank_power_W > peak_p) {
            peak_p = out.crank_power_W;
        }
        if (out.crank_torque_total_Nm > peak_t) {
            peak_t = out.crank_torque_total_Nm;
        }
        if (out.constraint_pos_m > max_pos) {
            max_pos = out.constraint_pos_m;
        }
        if (out.constraint_drift_m > max_drift) {
            max_drift = out.constraint_drift_m;
        }
        if (fabs(out.energy_residual_J) > max_res) {
            max_res = fabs(out.energy_residual_J);
        }
        ps_joint_watch_add(&jw, &out);
        if (logging && ((i + 1) % (unsigned long long)o.every == 0 || i + 1 == n)) {
            ps_csv_row(&csv, &out, &in);
        }
    }
    if (logging && ps_csv_commit(&csv, msg, sizeof msg) != 0) {
        fprintf(stderr, "pedalsim sim: --log: %s\n", msg);
        if (o.table != NULL) {
            ps_replay_close(&rp);
        }
        return PS_EXIT_FAIL;
    }
    fprintf(sum, "model %s, %s, dt %g s, %llu steps, t = %.6g s\n", model_name(o.model),
           ps_rk_tableau_get(o.method)->name, o.dt_s, n, out.t_s);
    fprintf(sum, "distance_m = %.6f%s\n", out.distance_m,
           o.model == PS_MODEL_TRACK ? "" : "  (virtual: crank angle x gear x wheel radius)");
    fprintf(sum, "speed_end_m_s = %.6f\n", out.speed_m_s);
    fprintf(sum, "cadence_end_rpm = %.6f\n", out.cadence_rpm);
    fprintf(sum, "peak_power_W = %.6f\n", peak_p);
    fprintf(sum, "peak_torque_Nm = %.6f\n", peak_t);
    fprintf(sum, "max_constraint_error_m = %.3e  (before projection: %.3e)\n", max_pos, max_drift);
    fprintf(sum, "energy_residual_J = %.3e  (max |E - E0 - W_in + W_loss| %.3e; work in %.6f J, "
           "losses %.6f J)\n",
           out.energy_residual_J, max_res, out.work_in_J, out.work_loss_J);
    ps_joint_watch_text(&jw, msg, sizeof msg);
    fprintf(sum, "joint_range = %s\n", msg);
    if (jw.worst_joint >= 0) {
        fprintf(stderr, "pedalsim sim: warning: a joint left the human range the model is "
                        "valid in (joint_range in the summary)\n");
    }
    if (logging) {
        fprintf(sum, "log: %s (%lu rows)\n", o.log, csv.rows);
    }
    if (o.table != NULL) {
        fprintf(sum, "table = %s (%u steps, distance %.17g m)\n", rp.name, rp.table.n_steps,
               rp.table.distance_m);
        if (n == rp.table.n_steps) {
            fprintf(sum, "table_distance_reproduced = %s\n",
                   out.distance_m == rp.table.distance_m ? "exactly" : "NO (differs)");
            if (diff_col < 0) {
                diff_col = ps_replay_row_differs(&rp, (uint32_t)n, &out, &diff_want, &diff_got);
                diff_row = n;
            }
            if (!rp.builtin && diff_col < 0) {
                fprintf(sum, "table_trajectory_reproduced = exactly  (activations, net active "
                             "torques, crank angle and cadence of its %llu rows and the end "
                             "state)\n",
                        n);
            } else if (!rp.builtin) {
                fprintf(sum, "table_trajectory_reproduced = NO  (%s %llu, t = %.6f s: %s is "
                             "%.17g in the table, %.17g in the replay)\n",
                        diff_row == n ? "the end state, after row" : "row", diff_row,
                        (double)diff_row * rp.table.dt_s, ps_table_column_name(diff_col),
                        diff_want, diff_got);
            }
        }
        ps_replay_close(&rp);
    }
    return PS_EXIT_OK;
}
