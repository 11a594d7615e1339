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
 * the first REPLAY_MAX_GAP_US of it is written). SIGINT / SIGTERM stop
 * cleanly with the statistics on stderr (exit 0). Exit 1: the bus cannot be
 * opened or failed during the session (a receive or send error such as
 * ENETDOWN: reported when it starts and when the bus works again; the
 * controller keeps retrying every 10 ms and resumes), standard input cannot
 * be read, or standard output / the --log file cannot be written (what and
 * why on stderr); 2: bad usage (an output that is an input or the other
 * output: refused before anything is written) or a
 * malformed input line (its line number named: not a candump -L line, a
 * NUL byte, more than 510 characters, a timestamp going back).
 * `ps-trainer --help` lists the options.
 */
#include <errno.h>
#include <math.h>
#include <poll.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "../../targets/linux/can_backend.h"
#include "../../targets/linux/num_parse.h"
#include "candump_line.h"
#include "pedalsim/can_db.h"
#include "pedalsim/error.h"
#include "tctl.h"

static volatile sig_atomic_t stop_signal;

static void on_signal(int sig)
{
    stop_signal = sig;
}

static void usage(FILE *f)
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
            "  --guard RPM            ERG low-cadence guard, 0..250 rpm (default 60)\n"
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
            "  --log FILE             CSV, one row per control step (a write error\n"
            "                         is said at once and stops logging; exit 1)\n"
            "  --ready FILE           create FILE once the bus is open (--can only)\n"
            "  --duration S           stop after S s of wall time, 0 < S <= 1e7 (--can\n"
            "                         only; without it: until SIGINT / SIGTERM; a replay\n"
            "                         ends with its input)\n"
            "  --bench-torque L:H:S   TORQUE alternating L and H N*m every S s of bus time;\n"
            "                         reports the latency from each change to its effect\n"
            "                         in the streamed Flywheel.BrakeTorqueActual\n"
            "  --quiet                no statistics at exit\n");
}

static int bad(const char *opt, const char *val, const char *what)
{
    fprintf(stderr, "ps-trainer: %s '%s': %s (see ps-trainer --help)\n", opt, val, what);
    return 2;
}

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

typedef struct {
    const char *can_spec, *iface, *log_path, *ready_path;
    int stdio, quiet, have_bench;
    double duration_s;
    double bench_lo, bench_hi, bench_s;
    double rider_kg, bike_kg, crr, cda_rho;
    int have_rider, have_bike, have_crr, have_cda_rho;
    ps_tctl_config cfg;
} opts;

static int parse_bench(const char *v, opts *o)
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

static int parse(int argc, char **argv, opts *o)
{
    static const char *const modes[] = {"off", "torque", "erg", "sim", "resistance"};
    const char *duration_arg = "";
    int i, have_duration = 0;
    memset(o, 0, sizeof *o);
    ps_tctl_config_default(&o->cfg);
    for (i = 1; i < argc; i++) {
        const char *a = argv[i], *v = i + 1 < argc ? argv[i + 1] : NULL;
        double d = 0.0;
        int rc = 0;
        if (strcmp(a, "--help") == 0 || strcmp(a, "-h") == 0) {
            usage(stdout);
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
            if (v[0] == '\0' || strlen(v) > 15 || strpbrk(v, " \t\n()#") != NULL) {
                return bad("--iface", v, "expected 1..15 characters without spaces, '(', ')' or '#'");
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
        } else if (strcmp(a, "--power") == 0) {
            rc = num(a, v, 0.0, PS_ERG_MAX_W, &o->cfg.cmd.erg_power_W);
        } else if (strcmp(a, "--grade") == 0) {
            rc = num(a, v, -100.0, 100.0, &d);
            o->cfg.cmd.road.grade = d * 0.01;
        } else if (strcmp(a, "--crr") == 0) {
            rc = num(a, v, 0.0, 0.1, &o->crr);
            o->have_crr = 1;
        } else if (strcmp(a, "--cdarho") == 0) {
            rc = num(a, v, 0.0, 10.0, &o->cda_rho);
            o->have_cda_rho = 1;
        } else if (strcmp(a, "--wind") == 0) {
            rc = num(a, v, -50.0, 50.0, &o->cfg.cmd.road.wind_m_s);
        } else if (strcmp(a, "--rider-mass") == 0) {
            rc = num(a, v, PS_TCTL_RIDER_MIN_KG, PS_TCTL_RIDER_MAX_KG, &o->rider_kg);
            o->have_rider = 1;
        } else if (strcmp(a, "--bike-mass") == 0) {
            rc = num(a, v, 0.0, PS_TCTL_BIKE_MAX_KG, &o->bike_kg);
            o->have_bike = 1;
        } else if (strcmp(a, "--resistance") == 0) {
            rc = num(a, v, 0.0, 100.0, &o->cfg.cmd.resistance_pct);
        } else if (strcmp(a, "--torque") == 0) {
            rc = num(a, v, 0.0, 655.0, &o->cfg.cmd.torque_Nm);
        } else if (strcmp(a, "--guard") == 0) {
            rc = num(a, v, 0.0, 250.0, &o->cfg.ep.guard_rpm);
            if (rc == 0 && o->cfg.ep.stall_rpm > o->cfg.ep.guard_rpm) {
                o->cfg.ep.stall_rpm = o->cfg.ep.guard_rpm;
            }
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
            if (num(a, eq + 1, -1e300, 1e300, &d) != 0) {
                return 2;
            }
            e = ps_trainer_params_set(&o->cfg.tp, name, d);
            if (e == PS_ERR_UNKNOWN) {
                size_t k;
                fprintf(stderr, "ps-trainer: %s '%s': no such trainer parameter; the trainer "
                                "parameters are:\n", a, v);
                for (k = 0; k < ps_trainer_params_count(); k++) {
                    fprintf(stderr, "  %s\n", ps_trainer_params_desc_at(k)->name);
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
    if (o->can_spec != NULL && strncmp(o->can_spec, "socketcan:", 10) != 0) {
        return bad("--can", o->can_spec, "expected socketcan:IFACE");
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

/* ---- measurements: CSV log and the torque-step benchmark ----------------------- */

/* The longest gap between two lines that a replay ticks through (1 day
 * of log time: 8.64e6 polls, 864000 keep-alive pairs, about 70 MB of
 * output); beyond it the keep-alives are not written, which is said on
 * stderr with the line and in the statistics. */
#define REPLAY_MAX_GAP_US 86400000000ULL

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
    unsigned long lineno;         /* replay: the input line being fed (0: bus) */
    unsigned long first_line[PS_CAN_RX_N_REASON]; /* replay: first line refused
                                                     by the receiver, by reason */
} meas;

static void log_header(meas *m)
{
    if (m->log != NULL) {
        fprintf(m->log, "tick,t_s,mode,failsafe,guard,released,erg_target_W,rev_power_W,"
                        "cadence_rpm,flywheel_rpm,limit_Nm,brake_actual_Nm,torque_cmd_Nm\n");
    }
}

/* A --log write that failed (e.g. a full disk): said at once, the log is
 * closed and logging stops; the controller goes on (its output is the
 * bus); exit 1 at the end. */
static void log_failed(meas *m)
{
    fprintf(stderr, "ps-trainer: --log %s: write error: %s; logging stops, the controller "
                    "goes on\n",
            m->log_path, strerror(errno));
    (void)fclose(m->log);
    m->log = NULL;
    m->log_failed = 1;
}

static void log_row(meas *m, const ps_tctl *t, double t_s)
{
    if (m->log == NULL) {
        return;
    }
    if (fprintf(m->log, "%llu,%.6f,%d,%d,%d,%d,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n",
                (unsigned long long)t->tick, t_s, t->cmd.mode, t->failsafe,
                ps_brake_ctl_guard(&t->law), ps_brake_ctl_released(&t->law),
                ps_brake_ctl_erg_target_W(&t->law), t->rev_power_W, t->cadence_rpm,
                t->flywheel_rad_s * 60.0 / (2.0 * M_PI), t->limit_Nm, t->brake_actual_Nm,
                t->out_torque_Nm) < 0) {
        log_failed(m);
    }
}

static void bench_flywheel(meas *m, const ps_tctl *t, int64_t now_ns)
{
    const double step = m->to - m->from, moved = t->brake_actual_Nm - m->from;
    double ms = (double)(now_ns - m->t0_ns) * 1e-6;
    double bus_ms = (double)(t->tick - m->tick0) * PS_TCTL_CYCLE_US * 1e-3;
    if (!m->on) {
        return;
    }
    if (!m->first_seen && fabs(moved) > 0.05 * fabs(step) && moved * step > 0.0) {
        m->first_seen = 1;
        m->n_first++;
        m->first_sum += ms;
        m->first_bus_sum += bus_ms;
        m->first_max = ms > m->first_max ? ms : m->first_max;
        m->first_min = m->n_first == 1 || ms < m->first_min ? ms : m->first_min;
    }
    if (!m->t63_seen && moved * step >= 0.632 * step * step) {
        m->t63_seen = 1;
        m->n63++;
        m->t63_sum += ms;
        m->t63_bus_sum += bus_ms;
        m->t63_max = ms > m->t63_max ? ms : m->t63_max;
        m->t63_min = m->n63 == 1 || ms < m->t63_min ? ms : m->t63_min;
        m->on = 0;
    }
}

/* Before a CrankMotion frame is processed: the benchmark's torque schedule. */
static void bench_schedule(meas *m, ps_tctl *t, const opts *o, int64_t now_ns)
{
    const uint64_t per = (uint64_t)llround(o->bench_s / (PS_TCTL_CYCLE_US * 1e-6));
    const double want = ((t->tick / per) % 2u) ? o->bench_hi : o->bench_lo;
    t->cmd.mode = PS_BRAKE_TORQUE;
    if (want != t->cmd.torque_Nm && t->tick > 0) {
        m->on = 1;
        m->first_seen = 0;
        m->t63_seen = 0;
        m->from = t->brake_actual_Nm;
        m->to = want;
        m->tick0 = t->tick;
        m->t0_ns = now_ns;
        m->n++;
    }
    t->cmd.torque_Nm = want;
}

static int is_msg(const ps_tctl *t, const ps_can_frame *f, size_t msg)
{
    return (f->id & ~PS_CAN_SFF_MASK) == 0 &&
           f->id == t->cfg.base_id + ps_can_msg_table[msg].offset;
}

static void report(const ps_tctl *t, const meas *m, const opts *o)
{
    static const char *const mode[5] = {"OFF", "TORQUE", "ERG", "SIM", "RESISTANCE"};
    if (o->quiet || !m->ran) {
        return; /* nothing ran: the error said why */
    }
    fprintf(stderr,
            "ps-trainer: %llu frames in, %llu rejected, %llu App frames, %llu BrakeCommand and "
            "%llu TrainerStatus sent, %llu fail-safes, %llu simulator stops%s, mode %s\n",
            (unsigned long long)t->frames_in, (unsigned long long)t->rejected,
            (unsigned long long)t->app_frames, (unsigned long long)t->brake_sent,
            (unsigned long long)t->status_sent, (unsigned long long)t->failsafes,
            (unsigned long long)t->sim_stops,
            t->failsafe ? " (in fail-safe)" : "", mode[t->cmd.mode >= 0 && t->cmd.mode < 5 ? t->cmd.mode : 0]);
    if (t->rx.rejected_total > 0) {
        /* what the receiver refused (e.g. a wrong Crc, length or base), by reason */
        char buf[512];
        size_t n = 0, r;
        for (r = 0; r < (size_t)PS_CAN_RX_N_REASON && n < sizeof buf; r++) {
            const uint32_t k = ps_can_rx_rejected(&t->rx, (ps_can_rx_reason)r);
            int w = 0;
            if (k == 0) {
                continue;
            }
            if (m->first_line[r] > 0) {
                w = snprintf(buf + n, sizeof buf - n, "%s%lu %s (first on line -:%lu)",
                             n > 0 ? ", " : "", (unsigned long)k,
                             ps_can_rx_reason_name((ps_can_rx_reason)r), m->first_line[r]);
            } else {
                w = snprintf(buf + n, sizeof buf - n, "%s%lu %s", n > 0 ? ", " : "",
                             (unsigned long)k, ps_can_rx_reason_name((ps_can_rx_reason)r));
            }
            n += w > 0 ? (size_t)w : 0;
        }
        fprintf(stderr, "ps-trainer: frames the receiver refused or does not consume: %s\n",
                n < sizeof buf ? buf : "?");
    }
    if (t->road_rejected > 0) {
        fprintf(stderr, "ps-trainer: %llu AppSim refused (a grade beyond +-100 %%)\n",
                (unsigned long long)t->road_rejected);
    }
    if (t->ev_too_fast + t->ev_too_strong + t->user_rejected > 0) {
        fprintf(stderr,
                "ps-trainer: rejected as implausible: %llu CrankEvent (revolution faster than "
                "%.0f rpm), %llu CrankEvent (revolution above %.0f W), %llu AppUser (rider "
                "not %.0f..%.0f kg or bike not 0..%.0f kg)\n",
                (unsigned long long)t->ev_too_fast, PS_TCTL_MAX_CADENCE_RPM,
                (unsigned long long)t->ev_too_strong, PS_ERG_MAX_W,
                (unsigned long long)t->user_rejected, PS_TCTL_RIDER_MIN_KG,
                PS_TCTL_RIDER_MAX_KG, PS_TCTL_BIKE_MAX_KG);
    }
    if (m->unticked_us > 0) {
        fprintf(stderr,
                "ps-trainer: fail-safe keep-alives not written for %.6f s of log time (the part "
                "of gaps beyond %.0f s)\n",
                (double)m->unticked_us * 1e-6, (double)REPLAY_MAX_GAP_US * 1e-6);
    }
    if (o->have_bench && m->n_first > 0) {
        fprintf(stderr,
                "ps-trainer: torque steps %llu: first effect in Flywheel.BrakeTorqueActual "
                "after %.2f ms mean (min %.2f, max %.2f; bus time %.1f ms), 63 %% after %.2f ms "
                "mean (min %.2f, max %.2f; bus time %.1f ms) [%llu]\n",
                (unsigned long long)m->n, m->first_sum / (double)m->n_first, m->first_min,
                m->first_max, m->first_bus_sum / (double)m->n_first,
                m->n63 ? m->t63_sum / (double)m->n63 : 0.0, m->t63_min, m->t63_max,
                m->n63 ? m->t63_bus_sum / (double)m->n63 : 0.0, (unsigned long long)m->n63);
    }
}

/* One input frame: benchmark hook, controller, its output. */
typedef int (*emit_fn)(void *ctx, const ps_can_frame *f);

static int feed(ps_tctl *t, meas *m, const opts *o, const ps_can_frame *f, int64_t now_ns,
                double t_s, emit_fn emit, void *ctx)
{
    ps_can_frame out[PS_TCTL_MAX_OUT];
    size_t n = 0, i;
    const uint64_t tick = t->tick;
    const uint32_t refused = t->rx.rejected_total;
    int rc = 0;
    if (o->have_bench && is_msg(t, f, PS_CAN_MSG_CRANK_MOTION)) {
        bench_schedule(m, t, o, now_ns);
    }
    (void)ps_tctl_frame(t, f, now_ns, out, &n);
    if (t->rx.rejected_total != refused && (size_t)t->rx_reason < (size_t)PS_CAN_RX_N_REASON &&
        m->first_line[t->rx_reason] == 0) {
        m->first_line[t->rx_reason] = m->lineno;
    }
    for (i = 0; i < n && rc == 0; i++) {
        rc = emit(ctx, &out[i]);
    }
    if (t->tick != tick) {
        log_row(m, t, t_s);
    }
    if (o->have_bench && is_msg(t, f, PS_CAN_MSG_FLYWHEEL)) {
        bench_flywheel(m, t, now_ns);
    }
    return rc;
}

/* ---- the bus ------------------------------------------------------------------------- */

static int64_t mono_ns(void)
{
    struct timespec ts;
    (void)clock_gettime(CLOCK_MONOTONIC, &ts);
    return (int64_t)ts.tv_sec * 1000000000LL + ts.tv_nsec;
}

/* The bus and its health: a failed receive or send (e.g. ENETDOWN: the
 * interface went down) is reported once when it starts, and once when the
 * bus works again (a frame received or sent, or the interface up again);
 * while it lasts the loop retries every 10 ms instead of spinning on the
 * socket's pending error. */
typedef struct {
    ps_canb b;
    int failed;              /* the bus is failing now                       */
    int64_t failed_at_ns;
    uint64_t failures;       /* times it started failing                     */
} bus_ctx;

static void bus_error(bus_ctx *c, const char *what, int e, int64_t now_ns)
{
    if (!c->failed) {
        fprintf(stderr, "ps-trainer: %s: the bus failed (%s: %s); retrying\n", c->b.name, what,
                strerror(e));
        c->failed = 1;
        c->failed_at_ns = now_ns;
        c->failures++;
    }
}

static void bus_ok(bus_ctx *c, int64_t now_ns)
{
    if (c->failed) {
        fprintf(stderr, "ps-trainer: %s: the bus works again after %.3f s\n", c->b.name,
                (double)(now_ns - c->failed_at_ns) * 1e-9);
        c->failed = 0;
    }
}

static int emit_can(void *ctx, const ps_can_frame *f)
{
    bus_ctx *c = (bus_ctx *)ctx;
    /* a full queue is counted in st and is not a failure of the bus */
    const int rc = ps_canb_send(&c->b, f, 0);
    if (rc == PS_ERR_STATE) {
        bus_error(c, "send", errno, mono_ns());
    } else if (rc == PS_OK && c->failed) {
        bus_ok(c, mono_ns());
    }
    return 0;
}

static int run_bus(ps_tctl *t, meas *m, const opts *o)
{
    bus_ctx bc;
    ps_canb *const bp = &bc.b;
    ps_canb_options co;
    ps_canb_filter flt[PS_CAN_N_MSG];
    char err[256];
    size_t k, nf = 0;
    int64_t start = mono_ns();
    memset(&co, 0, sizeof co);
    for (k = 0; k < PS_CAN_N_MSG; k++) {
        if ((PS_CAN_RX_MASK_TRAINER & (1u << k)) != 0) {
            flt[nf].id = o->cfg.base_id + ps_can_msg_table[k].offset;
            flt[nf].mask = PS_CAN_SFF_MASK | PS_CAN_EFF_FLAG;
            nf++;
        }
    }
    co.filters = flt;
    co.n_filters = nf;
    memset(&bc, 0, sizeof bc);
    if (ps_canb_open(bp, o->can_spec, &co, err, sizeof err) != PS_OK) {
        /* the backend's hint is pedalsim run's; ps-trainer's busless mode is --stdio */
        static const char hint[] = "use --can log:FILE";
        const char *h = strstr(err, hint);
        if (h != NULL) {
            fprintf(stderr, "ps-trainer: %.*suse --stdio to replay a candump log%s\n",
                    (int)(h - err), err, h + sizeof hint - 1);
        } else {
            fprintf(stderr, "ps-trainer: %s\n", err);
        }
        return 1;
    }
    m->ran = 1;
    if (o->ready_path != NULL) {
        FILE *r = fopen(o->ready_path, "w");
        if (r == NULL) {
            fprintf(stderr, "ps-trainer: --ready %s: %s\n", o->ready_path, strerror(errno));
            ps_canb_close(bp);
            return 1;
        }
        (void)fclose(r);
    }
    while (stop_signal == 0) {
        struct pollfd pfd;
        ps_can_frame f, out[PS_TCTL_MAX_OUT];
        size_t n = 0, i;
        int64_t now;
        int rc;
        pfd.fd = bp->fd;
        pfd.events = POLLIN;
        pfd.revents = 0;
        if (bc.failed) {
            (void)poll(NULL, 0, 10); /* a pending socket error would wake poll at once */
            if (ps_canb_link_up(bp) == 1) {
                bus_ok(&bc, mono_ns()); /* the interface is up again */
            }
        } else {
            (void)poll(&pfd, 1, 10);
        }
        while ((rc = ps_canb_recv(bp, &f, 0)) == 1 || rc == PS_CANB_RX_OTHER) {
            if (rc == 1) {
                now = mono_ns();
                bus_ok(&bc, now);
                (void)feed(t, m, o, &f, now, (double)(now - start) * 1e-9, emit_can, &bc);
            }
        }
        if (rc == PS_ERR_STATE) {
            bus_error(&bc, "receive", errno, mono_ns());
        }
        now = mono_ns();
        (void)ps_tctl_poll(t, now, out, &n);
        for (i = 0; i < n; i++) {
            (void)emit_can(&bc, &out[i]);
        }
        if (o->duration_s > 0.0 && (double)(now - start) * 1e-9 >= o->duration_s) {
            break;
        }
    }
    if (bc.failures > 0) {
        fprintf(stderr, "ps-trainer: %s: the bus failed %llu time(s)%s (%llu receive and %llu "
                        "send errors)\n",
                bp->name, (unsigned long long)bc.failures, bc.failed ? ", failing at the end" : "",
                (unsigned long long)bp->st.rx_errors, (unsigned long long)bp->st.tx_errors);
    }
    ps_canb_close(bp);
    return bc.failures > 0 ? 1 : 0;
}

/* ---- stdin / stdout ------------------------------------------------------------------ */

typedef struct {
    uint64_t t_us;              /* timestamp of the frames written now           */
    const char *iface;
    int started;                /* a line has set the replay's clock             */
    uint64_t clock_us;          /* the replay's fail-safe clock (log time)       */
    unsigned long lineno;
    meas *m;                    /* its unticked_us                                */
} stdio_ctx;

static int emit_stdio(void *ctx, const ps_can_frame *f)
{
    const stdio_ctx *c = (const stdio_ctx *)ctx;
    char buf[96];
    size_t n = ps_candump_format(buf, sizeof buf, c->t_us, c->iface, f);
    if (fwrite(buf, 1, n, stdout) != n) {
        fprintf(stderr, "ps-trainer: writing standard output: %s\n", strerror(errno));
        return -1;
    }
    return 0;
}

/* The fail-safe clock of a replay: every 10 ms of log time from the
 * previous line up to t_us (so a gap in the log fails safe, and sends
 * every keep-alive, at the times a bus would have), then at t_us (never
 * earlier than the previous line's: run_stdio refuses a line that goes
 * back). A gap beyond REPLAY_MAX_GAP_US is ticked through its first
 * REPLAY_MAX_GAP_US only, and reported. */
static int replay_clock(ps_tctl *t, uint64_t t_us, stdio_ctx *c)
{
    uint64_t *clock_us = &c->clock_us;
    ps_can_frame out[PS_TCTL_MAX_OUT];
    size_t n = 0, i;
    uint64_t end;
    if (!c->started) {
        *clock_us = t_us; /* the first line starts the clock, whatever its time (0 too) */
        c->started = 1;
    }
    end = t_us;
    if (t_us - *clock_us > REPLAY_MAX_GAP_US) {
        end = *clock_us + REPLAY_MAX_GAP_US;
        c->m->unticked_us += t_us - end;
        fprintf(stderr,
                "ps-trainer: -:%lu: a gap of %.6f s before this line: the fail-safe "
                "keep-alives after its first %.0f s are not written\n",
                c->lineno, (double)(t_us - *clock_us) * 1e-6, (double)REPLAY_MAX_GAP_US * 1e-6);
    }
    while (*clock_us + 10000u < end && stop_signal == 0) {
        *clock_us += 10000u;
        c->t_us = *clock_us;
        (void)ps_tctl_poll(t, (int64_t)*clock_us * 1000, out, &n);
        for (i = 0; i < n; i++) {
            if (emit_stdio(c, &out[i]) != 0) {
                return -1;
            }
        }
    }
    *clock_us = t_us;
    c->t_us = t_us;
    (void)ps_tctl_poll(t, (int64_t)t_us * 1000, out, &n);
    for (i = 0; i < n; i++) {
        if (emit_stdio(c, &out[i]) != 0) {
            return -1;
        }
    }
    return 0;
}

enum { LINE_OK, LINE_EOF, LINE_LONG, LINE_NUL, LINE_ERR };

/* One line of standard input, without its newline, into buf (cap bytes,
 * NUL-terminated; the last line may lack the newline). LINE_OK; LINE_EOF
 * (nothing left); LINE_LONG (more than cap - 2 characters); LINE_NUL (a NUL
 * byte, at column *col from 1: fgets would hide the rest of the line);
 * LINE_ERR (a read error, errno). */
static int read_line(char *buf, size_t cap, size_t *col)
{
    size_t n = 0;
    int ch;
    while ((ch = getc(stdin)) != EOF && ch != '\n') {
        if (ch == '\0') {
            *col = n + 1;
            return LINE_NUL;
        }
        if (n + 2 >= cap) {
            return LINE_LONG;
        }
        buf[n++] = (char)ch;
    }
    if (ch == EOF && ferror(stdin)) {
        return LINE_ERR;
    }
    if (ch == EOF && n == 0) {
        return LINE_EOF;
    }
    buf[n] = '\0';
    return LINE_OK;
}

static int run_stdio(ps_tctl *t, meas *m, const opts *o)
{
    char line[512], iface[16];
    unsigned long lineno = 0;
    stdio_ctx c;
    int r;
    size_t col = 0;
    memset(&c, 0, sizeof c);
    c.m = m;
    m->ran = 1;
    while (stop_signal == 0 && (r = read_line(line, sizeof line, &col)) != LINE_EOF) {
        ps_can_frame f;
        const char *why = "";
        uint64_t t_us = 0;
        lineno++;
        if (r == LINE_ERR) {
            fprintf(stderr, "ps-trainer: reading standard input: %s\n", strerror(errno));
            return 1;
        }
        if (r == LINE_LONG) {
            fprintf(stderr, "ps-trainer: -:%lu: line longer than %zu characters\n", lineno,
                    sizeof line - 2);
            return 2;
        }
        if (r == LINE_NUL) {
            fprintf(stderr, "ps-trainer: -:%lu: unexpected character (NUL) at column %zu\n",
                    lineno, col);
            return 2;
        }
        if (line[0] == '\0') {
            continue;
        }
        if (ps_candump_parse(line, &t_us, iface, sizeof iface, &f, &why) != PS_OK) {
            fprintf(stderr, "ps-trainer: -:%lu: not a candump -L line: %s\n", lineno, why);
            return 2;
        }
        if (c.started && t_us < c.clock_us) {
            fprintf(stderr,
                    "ps-trainer: -:%lu: timestamp %llu.%06llu s is earlier than the previous "
                    "line's %llu.%06llu s (a replay needs its lines in time order)\n",
                    lineno, (unsigned long long)(t_us / 1000000u),
                    (unsigned long long)(t_us % 1000000u),
                    (unsigned long long)(c.clock_us / 1000000u),
                    (unsigned long long)(c.clock_us % 1000000u));
            return 2;
        }
        c.iface = o->iface != NULL ? o->iface : iface;
        c.lineno = lineno;
        m->lineno = lineno;
        if (replay_clock(t, t_us, &c) != 0 ||
            feed(t, m, o, &f, (int64_t)t_us * 1000, (double)t_us * 1e-6, emit_stdio, &c) != 0) {
            return 1; /* emit_stdio said why */
        }
    }
    if (fflush(stdout) != 0) {
        fprintf(stderr, "ps-trainer: writing standard output: %s\n", strerror(errno));
        return 1;
    }
    return 0;
}

/* Whether two examined files are one regular file (device and inode). */
static int same_regular(const struct stat *a, const struct stat *b)
{
    return S_ISREG(a->st_mode) && S_ISREG(b->st_mode) && a->st_dev == b->st_dev &&
           a->st_ino == b->st_ino;
}

/* An output that would write one of the session's inputs or another output
 * (links followed): with --stdio the --log file or standard output being
 * standard input's file (fopen "w" would empty the log being replayed,
 * standard output would append the controller's frames to it), the --log
 * file being standard output's. Refused before anything is written: 2,
 * said on stderr; 0 otherwise. Only regular files count (a terminal or
 * /dev/null may well be shared). */
static int not_an_input(const opts *o)
{
    struct stat in, out, lg;
    const int have_in = o->stdio && fstat(STDIN_FILENO, &in) == 0;
    const int have_out = o->stdio && fstat(STDOUT_FILENO, &out) == 0;
    const int have_log = o->log_path != NULL && stat(o->log_path, &lg) == 0;
    const char *what = NULL;
    if (have_in && have_out && same_regular(&in, &out)) {
        fprintf(stderr, "ps-trainer: standard output is standard input's file (the same file): "
                        "refusing to write the controller's frames into the log it replays\n");
        return 2;
    }
    if (have_log && have_in && same_regular(&lg, &in)) {
        what = "standard input's file";
    } else if (have_log && have_out && same_regular(&lg, &out)) {
        what = "standard output's file";
    }
    if (what != NULL) {
        fprintf(stderr, "ps-trainer: --log %s is %s (the same file): refusing to overwrite it\n",
                o->log_path, what);
        return 2;
    }
    return 0;
}

int main(int argc, char **argv)
{
    static ps_tctl t;
    opts o;
    meas m;
    struct sigaction sa;
    int rc;
    /* A closed pipe is a write error (EPIPE) the code reports, not a silent death. */
    (void)signal(SIGPIPE, SIG_IGN);
    rc = parse(argc, argv, &o);
    if (rc != 0) {
        return rc < 0 ? 0 : rc;
    }
    rc = ps_tctl_init(&t, &o.cfg);
    if (rc != PS_OK) {
        fprintf(stderr, "ps-trainer: the targets or parameters are rejected: %s\n",
                ps_strerror(rc));
        return 2;
    }
    rc = not_an_input(&o);
    if (rc != 0) {
        return rc;
    }
    memset(&m, 0, sizeof m);
    m.log_path = o.log_path;
    if (o.log_path != NULL) {
        m.log = fopen(o.log_path, "w");
        if (m.log == NULL) {
            fprintf(stderr, "ps-trainer: --log %s: %s\n", o.log_path, strerror(errno));
            return 1;
        }
        if (o.ready_path != NULL) {
            /* --ready would empty the log just opened (links followed) */
            struct stat lg, rd;
            if (fstat(fileno(m.log), &lg) == 0 && stat(o.ready_path, &rd) == 0 &&
                same_regular(&lg, &rd)) {
                fprintf(stderr, "ps-trainer: --ready %s is the --log file %s (the same file)\n",
                        o.ready_path, o.log_path);
                (void)fclose(m.log);
                return 2;
            }
        }
        log_header(&m);
    }
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_signal;
    (void)sigemptyset(&sa.sa_mask);
    (void)sigaction(SIGINT, &sa, NULL);
    (void)sigaction(SIGTERM, &sa, NULL);
    rc = o.stdio ? run_stdio(&t, &m, &o) : run_bus(&t, &m, &o);
    if (m.log != NULL && fclose(m.log) != 0) {
        fprintf(stderr, "ps-trainer: --log %s: %s\n", o.log_path, strerror(errno));
        rc = rc != 0 ? rc : 1;
    }
    if (m.log_failed) {
        rc = rc != 0 ? rc : 1;
    }
    report(&t, &m, &o);
    return rc;
}
