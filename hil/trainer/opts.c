/*
 * opts.c - the command line of ps-trainer: parsing, checks and --help
 * (opts.h).
 */
#include <stdio.h>
#include <string.h>

#include "../../targets/linux/can_backend.h"
#include "../../targets/linux/num_parse.h"
#include "../../targets/linux/param_text.h"
#include "../../targets/linux/text_line.h"
#include "opts.h"
#include "pedalsim/can_db.h"
#include "pedalsim/error.h"

void ps_trn_usage(FILE *f)
{
    fprintf(f,
            "usage: ps-trainer (--can socketcan:IFACE | --stdio) [options]\n"
            "\n"
            "The reference smart-trainer controller: consumes pedalsim's frames\n"
            "(hil/pedalsim.dbc) and answers each CrankMotion frame with a BrakeCommand\n"
            "(TORQUE) from its control law; TrainerStatus every 100 ms. Targets come from\n"
            "the options below and from the App messages (AppErg selects ERG, AppSim SIM,\n"
            "AppResistance RESISTANCE, AppUser sets the masses).\n"
            "\n"
            "  --can socketcan:IFACE  the bus\n"
            "  --stdio                candump -L lines on stdin, frames on stdout; the\n"
            "                         lines' timestamps are the fail-safe clock: each\n"
            "                         line's may equal the previous one's, never be\n"
            "                         earlier (exit 2 naming the line); a gap gets\n"
            "                         every fail-safe keep-alive a bus would, for its\n"
            "                         first day (the rest is reported on stderr)\n"
            "  --iface NAME           interface written on --stdio output (default: the\n"
            "                         input line's; --stdio only)\n"
            "  --can-base ID          identifier base (default 0x100)\n"
            "  --mode M               erg, sim, resistance, torque or off (default erg)\n"
            "  --power W              ERG target, 0..4000 W (default 200)\n"
            "  --grade PCT            SIM grade, -100..100 %% (default 0)\n"
            "  --crr C                SIM rolling resistance, 0..0.1 (default 0.004)\n"
            "  --cdarho K             SIM Cd*A*rho, 0..10 kg/m (default 0.51)\n"
            "  --wind V               SIM head wind, -50..50 m/s (default 0)\n"
            "  --rider-mass KG        SIM rider mass, 1..500 kg (default 75)\n"
            "  --bike-mass KG         SIM bike mass, 0..100 kg (default 10); an AppUser\n"
            "                         frame sets both, and is refused (counted) when\n"
            "                         either is outside these ranges (a rider of 0 kg)\n"
            "  --resistance PCT       RESISTANCE level, 0..100 %% (default 0)\n"
            "  --torque NM            TORQUE mode flywheel torque, 0..655 N*m (default 0)\n"
            "  --guard RPM            ERG low-cadence guard, 0..250 rpm (default 60; 0 off);\n"
            "                         the stall release (below 20 rpm for 2 s) works below\n"
            "                         it: a guard under 20 rpm lowers it to the guard\n"
            "  --ramp W_S             ERG target slew rate, 0..100000 W/s (default 200)\n"
            "  --flywheel-inertia I   flywheel at the axle, kg*m^2 (default 2.3225)\n"
            "  --param NAME=VALUE     a trainer plant parameter (pedalsim/trainer.h; the\n"
            "                         error message lists them); trainer_crr,\n"
            "                         trainer_cda_rho_kg_m, trainer_rider_mass_kg,\n"
            "                         trainer_bike_mass_kg, trainer_wheel_radius_m and\n"
            "                         trainer_wheels_inertia_kgm2 set SIM's road too\n"
            "                         (--crr, --cdarho, --rider-mass, --bike-mass win)\n"
            "  --sim-timeout MS       fail-safe after MS ms without CrankMotion, 1..600000\n"
            "                         (default 100)\n"
            "  --log FILE             CSV, one row per control step, opened once the\n"
            "                         bus is (a bus that cannot be opened leaves an\n"
            "                         old log as it was); with --stdio it replaces an\n"
            "                         old log only when the replay succeeds; a write\n"
            "                         error is said at once and stops logging (exit 1)\n"
            "  --ready FILE           create FILE once the bus is open (--can only)\n"
            "  --duration S           stop after S s of wall time, 0 < S <= 1e7 (--can\n"
            "                         only; without it: until SIGINT / SIGTERM; a replay\n"
            "                         ends with its input)\n"
            "  --bench-torque L:H:S   TORQUE alternating L and H N*m every S s of bus time\n"
            "                         (TORQUE mode: no other --mode, no --torque);\n"
            "                         reports the latency from each change to its effect\n"
            "                         in the streamed Flywheel.BrakeTorqueActual\n"
            "  --quiet                no statistics at exit\n");
    fputs("\n"
          "Exit status: 0 after SIGINT / SIGTERM, --duration or the end of a replay;\n"
          "1 the bus cannot be opened (an old --log is then kept) or failed during\n"
          "the session, or standard input, standard output or the --log file\n"
          "failed; 2 bad usage (also an output that is an input: --log or standard\n"
          "output naming the replayed log, --log naming standard output's file or\n"
          "the --ready file; nothing is written) or a malformed input line.\n",
          f);
}

/* A usage error: one line naming the option and its value; returns 2. */
/* 1 for the trainer parameters of the simulated brake actuator (its lag and
 * eddy-current speed), which the controller does not use. */
static int actuator_param(const char *name)
{
    return strcmp(name, "trainer_brake_tau_s") == 0 || strcmp(name, "trainer_brake_crit_rpm") == 0;
}

static int bad(const char *opt, const char *val, const char *what)
{
    fprintf(stderr, "ps-trainer: %s '%s': %s (see ps-trainer --help)\n", opt, val, what);
    return 2;
}

/* A number in lo..hi into *out; 0, or 2 after saying what was expected. */
static int num(const char *opt, const char *s, double lo, double hi, double *out)
{
    char what[96];
    double v = 0.0;
    (void)snprintf(what, sizeof what, "expected a number in %g..%g", lo, hi);
    if (ps_num_double(s, &v) != PS_NUM_OK || v < lo || v > hi) {
        return bad(opt, s, what);
    }
    *out = v;
    return 0;
}

/* --bench-torque LOW:HIGH:SECONDS; 0 (TORQUE mode selected) or 2. */
static int parse_bench(const char *v, ps_trn_opts *o)
{
    char buf[96], *c1, *c2;
    if (strlen(v) >= sizeof buf) {
        return bad("--bench-torque", v, "expected LOW:HIGH:SECONDS");
    }
    memcpy(buf, v, strlen(v) + 1);
    c1 = strchr(buf, ':');
    c2 = c1 != NULL ? strchr(c1 + 1, ':') : NULL;
    if (c2 == NULL) {
        return bad("--bench-torque", v, "expected LOW:HIGH:SECONDS");
    }
    *c1 = '\0';
    *c2 = '\0';
    if (ps_num_double(buf, &o->bench_lo) != PS_NUM_OK ||
        ps_num_double(c1 + 1, &o->bench_hi) != PS_NUM_OK ||
        ps_num_double(c2 + 1, &o->bench_s) != PS_NUM_OK) {
        return bad("--bench-torque", v, "expected LOW:HIGH:SECONDS");
    }
    if (!(o->bench_lo >= 0.0 && o->bench_hi <= 655.0 && o->bench_lo < o->bench_hi &&
          o->bench_s >= 0.1 && o->bench_s <= 3600.0)) {
        return bad("--bench-torque", v, "expected 0 <= LOW < HIGH <= 655 N*m, 0.1..3600 s");
    }
    o->have_bench = 1;
    o->cfg.mode = PS_BRAKE_TORQUE;
    return 0;
}

int ps_trn_opts_parse(int argc, char **argv, ps_trn_opts *o)
{
    static const char *const modes[] = {"off", "torque", "erg", "sim", "resistance"};
    const char *duration_arg = "";
    int i, have_duration = 0, mode_arg = -1;
    const char *torque_arg = NULL;
    /* the targets of one mode each, refused in another: the App frames
     * that select a mode bring their own targets */
    const char *mode_arg_v[5] = {NULL, NULL, NULL, NULL, NULL};
    const char *mode_arg_n[5] = {"", "", "", "", ""};
    memset(o, 0, sizeof *o);
    ps_tctl_config_default(&o->cfg);
    for (i = 1; i < argc; i++) {
        const char *a = argv[i], *v = i + 1 < argc ? argv[i + 1] : NULL;
        double d = 0.0;
        int rc = 0;
        if (strcmp(a, "--help") == 0 || strcmp(a, "-h") == 0) {
            ps_trn_usage(stdout);
            return -1;
        }
        if (strcmp(a, "--stdio") == 0) {
            o->stdio = 1;
            continue;
        }
        if (strcmp(a, "--quiet") == 0) {
            o->quiet = 1;
            continue;
        }
        if (strncmp(a, "--", 2) != 0) {
            return bad("argument", a, "not an option");
        }
        if (v == NULL) {
            return bad(a, "", "unknown option or missing value");
        }
        if (strncmp(v, "--", 2) == 0) {
            /* "--log --quiet": the value is missing, not a file called --quiet */
            fprintf(stderr, "ps-trainer: %s: missing value (the next argument '%s' is an "
                            "option; a file name starting with -- can be written ./--NAME)\n",
                    a, v);
            return 2;
        }
        i++;
        if (strcmp(a, "--can") == 0) {
            o->can_spec = v;
        } else if (strcmp(a, "--iface") == 0) {
            /* the candump -L interface field: what canplayer and candump read */
            if (!ps_canb_iface_name_ok(v)) {
                return bad("--iface", ps_text_echoable(v) ? v : "(not echoed)",
                           "expected 1..15 printable characters without spaces, '(', ')' or "
                           "'#'");
            }
            o->iface = v;
        } else if (strcmp(a, "--log") == 0) {
            o->log_path = v;
        } else if (strcmp(a, "--ready") == 0) {
            o->ready_path = v;
        } else if (strcmp(a, "--can-base") == 0) {
            unsigned long b = 0;
            if (ps_num_id(v, 0x7FFu - PS_CAN_MAX_OFFSET, &b) != PS_NUM_OK) {
                return bad(a, v, "expected an identifier 0..0x7CC");
            }
            o->cfg.base_id = (uint32_t)b;
        } else if (strcmp(a, "--mode") == 0) {
            int m;
            for (m = 0; m < 5 && strcmp(v, modes[m]) != 0; m++) {
            }
            if (m == 5) {
                return bad(a, v, "expected erg, sim, resistance, torque or off");
            }
            o->cfg.mode = m;
            mode_arg = m;
        } else if (strcmp(a, "--power") == 0) {
            rc = num(a, v, 0.0, PS_ERG_MAX_W, &o->cfg.cmd.erg_power_W);
            mode_arg_n[PS_BRAKE_ERG] = a;
            mode_arg_v[PS_BRAKE_ERG] = v;
        } else if (strcmp(a, "--grade") == 0) {
            rc = num(a, v, -100.0, 100.0, &d);
            o->cfg.cmd.road.grade = d * 0.01;
            mode_arg_n[PS_BRAKE_SIM] = a;
            mode_arg_v[PS_BRAKE_SIM] = v;
        } else if (strcmp(a, "--crr") == 0) {
            rc = num(a, v, 0.0, 0.1, &o->crr);
            o->have_crr = 1;
            mode_arg_n[PS_BRAKE_SIM] = a;
            mode_arg_v[PS_BRAKE_SIM] = v;
        } else if (strcmp(a, "--cdarho") == 0) {
            rc = num(a, v, 0.0, 10.0, &o->cda_rho);
            o->have_cda_rho = 1;
            mode_arg_n[PS_BRAKE_SIM] = a;
            mode_arg_v[PS_BRAKE_SIM] = v;
        } else if (strcmp(a, "--wind") == 0) {
            rc = num(a, v, -50.0, 50.0, &o->cfg.cmd.road.wind_m_s);
            mode_arg_n[PS_BRAKE_SIM] = a;
            mode_arg_v[PS_BRAKE_SIM] = v;
        } else if (strcmp(a, "--rider-mass") == 0) {
            rc = num(a, v, PS_TCTL_RIDER_MIN_KG, PS_TCTL_RIDER_MAX_KG, &o->rider_kg);
            o->have_rider = 1;
        } else if (strcmp(a, "--bike-mass") == 0) {
            rc = num(a, v, 0.0, PS_TCTL_BIKE_MAX_KG, &o->bike_kg);
            o->have_bike = 1;
        } else if (strcmp(a, "--resistance") == 0) {
            rc = num(a, v, 0.0, 100.0, &o->cfg.cmd.resistance_pct);
            mode_arg_n[PS_BRAKE_RESISTANCE] = a;
            mode_arg_v[PS_BRAKE_RESISTANCE] = v;
        } else if (strcmp(a, "--torque") == 0) {
            rc = num(a, v, 0.0, 655.0, &o->cfg.cmd.torque_Nm);
            torque_arg = v;
            mode_arg_n[PS_BRAKE_TORQUE] = a;
            mode_arg_v[PS_BRAKE_TORQUE] = v;
        } else if (strcmp(a, "--guard") == 0) {
            rc = num(a, v, 0.0, 250.0, &o->cfg.ep.guard_rpm);
        } else if (strcmp(a, "--ramp") == 0) {
            rc = num(a, v, 0.0, 1e5, &o->cfg.ep.ramp_W_s);
        } else if (strcmp(a, "--flywheel-inertia") == 0) {
            rc = num(a, v, 0.0, 1000.0, &o->cfg.axle_inertia_kgm2);
        } else if (strcmp(a, "--sim-timeout") == 0) {
            rc = num(a, v, 1.0, 600000.0, &o->cfg.sim_timeout_ms);
        } else if (strcmp(a, "--duration") == 0) {
            rc = num(a, v, 0.0, 1e7, &o->duration_s);
            if (rc == 0 && !(o->duration_s > 0.0)) {
                rc = bad(a, v, "expected a number of seconds, 0 < S <= 1e7 (without --duration: "
                               "until SIGINT / SIGTERM)");
            }
            have_duration = 1;
            duration_arg = v;
        } else if (strcmp(a, "--bench-torque") == 0) {
            rc = parse_bench(v, o);
        } else if (strcmp(a, "--param") == 0) {
            const char *eq = strchr(v, '=');
            char name[96];
            size_t n = eq != NULL ? (size_t)(eq - v) : 0;
            int e;
            if (eq == NULL || n == 0 || n >= sizeof name) {
                return bad(a, v, "expected NAME=VALUE");
            }
            memcpy(name, v, n);
            name[n] = '\0';
            e = ps_num_double(eq + 1, &d);
            if (e != PS_NUM_OK) {
                return bad(a, v, e == PS_NUM_TINY ? "the value is below the smallest normal "
                                                    "double (2.2e-308)"
                                 : e == PS_NUM_NONFINITE ? "the value is not finite"
                                                         : "the value is not a number");
            }
            {
                const ps_trainer_param_desc *pd = ps_trainer_params_find(name);
                if (actuator_param(name)) {
                    /* the simulated actuator's, which no controller sets */
                    return bad(a, v, "a parameter of the simulated brake actuator (pedalsim "
                                     "run --param): the controller does not use it");
                }
                if (pd != NULL && ps_param_text_not_digits(pd, eq + 1, d)) {
                    /* as in pedalsim's config files */
                    char what[80];
                    (void)snprintf(what, sizeof what, "not %s", ps_param_digits_words(pd));
                    return bad(a, v, what);
                }
                e = ps_trainer_params_set(&o->cfg.tp, name, d);
                if (e == PS_ERR_RANGE && pd != NULL) {
                    char range[160], what[176];
                    ps_param_range_words(pd, range, sizeof range);
                    (void)snprintf(what, sizeof what, "out of range (%s)", range);
                    return bad(a, v, what);
                }
            }
            if (e == PS_ERR_UNKNOWN) {
                size_t k;
                fprintf(stderr, "ps-trainer: %s '%s': no such trainer parameter; the trainer "
                                "parameters are:\n", a, v);
                for (k = 0; k < ps_trainer_params_count(); k++) {
                    const char *pn = ps_trainer_params_desc_at(k)->name;
                    if (!actuator_param(pn)) {
                        fprintf(stderr, "  %s\n", pn);
                    }
                }
                return 2;
            }
            if (e != PS_OK) {
                return bad(a, v, ps_strerror(e));
            }
        } else {
            return bad("option", a, "unknown");
        }
        if (rc != 0) {
            return rc;
        }
    }
    if (o->stdio == (o->can_spec != NULL)) {
        return bad("--can / --stdio", o->can_spec != NULL ? o->can_spec : "",
                   "give exactly one of them");
    }
    if (o->have_bench && mode_arg >= 0 && mode_arg != PS_BRAKE_TORQUE) {
        /* --bench-torque runs TORQUE mode; another mode would be dropped */
        return bad("--mode", modes[mode_arg], "--bench-torque runs TORQUE mode");
    }
    if (o->have_bench) {
        o->cfg.mode = PS_BRAKE_TORQUE; /* whatever the order of the options */
    }
    if (o->have_bench && torque_arg != NULL) {
        return bad("--torque", torque_arg, "--bench-torque sets the torque: leave --torque out");
    }
    {
        /* a target of another mode than the one it starts in would never
         * act: the App frames that select a mode carry their own targets */
        int m;
        for (m = 1; m < 5; m++) {
            if (mode_arg_v[m] != NULL && m != o->cfg.mode) {
                char why[160];
                (void)snprintf(why, sizeof why,
                               "a target of --mode %s%s, and the mode is %s: it would never act "
                               "(an App frame that selects a mode brings its own target)",
                               modes[m], m == PS_BRAKE_ERG ? " (the default)" : "",
                               modes[o->cfg.mode]);
                return bad(mode_arg_n[m], mode_arg_v[m], why);
            }
        }
    }
    /* the stall release (below stall_rpm for stall_s) works below the
     * guard: a guard under its default threshold lowers it to the guard
     * (0: both off), whatever the order of the options */
    {
        ps_erg_params def;
        ps_erg_params_default(&def);
        o->cfg.ep.stall_rpm = def.stall_rpm < o->cfg.ep.guard_rpm ? def.stall_rpm
                                                                   : o->cfg.ep.guard_rpm;
    }
    if (o->can_spec != NULL && strncmp(o->can_spec, "socketcan:", 10) != 0) {
        return bad("--can", o->can_spec, "expected socketcan:IFACE");
    }
    if (o->can_spec != NULL && !ps_canb_iface_name_ok(o->can_spec + 10)) {
        /* the kernel's IFNAMSIZ: bad usage (exit 2), not a bus that fails */
        return bad("--can", ps_text_echoable(o->can_spec) ? o->can_spec : "(not echoed)",
                   "an interface name has 1..15 printable characters without blanks, '(', ')' "
                   "or '#'");
    }
    if (o->stdio && o->ready_path != NULL) {
        return bad("--ready", o->ready_path, "only with --can (a replay opens no bus)");
    }
    if (o->stdio && have_duration) {
        return bad("--duration", duration_arg, "only with --can (a replay ends with its input)");
    }
    if (!o->stdio && o->iface != NULL) {
        return bad("--iface", o->iface, "only with --stdio (the bus names its interface)");
    }
    /* The road of SIM: the trainer parameters as --param left them (their
     * defaults otherwise), then the dedicated options, which win. */
    {
        const ps_trainer_params *tp = &o->cfg.tp;
        ps_road *r = &o->cfg.cmd.road;
        r->crr = o->have_crr ? o->crr : tp->trainer_crr;
        r->cda_rho_kg_m = o->have_cda_rho ? o->cda_rho : tp->trainer_cda_rho_kg_m;
        r->mass_kg = (o->have_rider ? o->rider_kg : tp->trainer_rider_mass_kg) +
                     (o->have_bike ? o->bike_kg : tp->trainer_bike_mass_kg);
        r->wheels_inertia_kgm2 = tp->trainer_wheels_inertia_kgm2;
        r->wheel_radius_m = tp->trainer_wheel_radius_m;
    }
    return 0;
}
