/*
 * meas.c - the step of one input frame, the --log CSV, the --bench-torque
 * benchmark and the statistics at exit of ps-trainer (meas.h).
 */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>

#include "../../targets/linux/out_file.h"
#include "meas.h"
#include "pedalsim/can_db.h"
#include "pedalsim/error.h"

static const char log_header[] =
    "tick,t_s,mode,failsafe,guard,released,erg_target_W,rev_power_W,"
    "cadence_rpm,flywheel_rpm,limit_Nm,brake_actual_Nm,torque_cmd_Nm\n";

int ps_trn_log_open(ps_trn_meas *m, int replace)
{
    char msg[256];
    int fd;
    if (m->log_path == NULL) {
        return 0;
    }
    if (replace) {
        if (ps_out_open(&m->log_out, m->log_path, msg, sizeof msg) != 0) {
            fprintf(stderr, "ps-trainer: --log: %s\n", msg);
            return 1;
        }
        m->log_replace = 1;
        m->log = m->log_out.f;
        (void)fputs(log_header, m->log);
        return 0;
    }
    fd = ps_out_dup_own(m->log_path, msg, sizeof msg);
    if (fd == -2) {
        fprintf(stderr, "ps-trainer: --log: %s\n", msg);
        return 1;
    }
    if (fd >= 0) {
        /* /dev/stdout, /dev/fd/N: a copy of the descriptor as the shell
         * opened it (fopen "w" would empty a file opened with >>) */
        m->log = fdopen(fd, "w");
        if (m->log == NULL) {
            fprintf(stderr, "ps-trainer: --log %s: %s\n", m->log_path, strerror(errno));
            close(fd);
            return 1;
        }
    } else {
        m->log = fopen(m->log_path, "w");
    }
    if (m->log == NULL) {
        fprintf(stderr, "ps-trainer: --log %s: %s\n", m->log_path, strerror(errno));
        return 1;
    }
    (void)fputs(log_header, m->log);
    return 0;
}

int ps_trn_log_close(ps_trn_meas *m, int keep)
{
    FILE *f = m->log;
    if (f == NULL) {
        return 0;
    }
    m->log = NULL;
    if (m->log_replace) {
        m->log_replace = 0;
        if (!keep) {
            ps_out_abort(&m->log_out); /* the old log stays as it was */
            return 0;
        } else {
            char msg[256];
            if (ps_out_commit(&m->log_out, msg, sizeof msg) != 0) {
                fprintf(stderr, "ps-trainer: --log: %s\n", msg);
                return 1;
            }
            return 0;
        }
    }
    if (fclose(f) != 0) {
        fprintf(stderr, "ps-trainer: --log %s: %s\n", m->log_path, strerror(errno));
        return 1;
    }
    return 0;
}

/* A --log write that failed (e.g. a full disk): said at once, the log is
 * closed (a replay's temporary file removed, its old log kept) and logging
 * stops; the controller goes on (its output is the bus); exit 1 at the
 * end. */
static void log_failed(ps_trn_meas *m)
{
    fprintf(stderr, "ps-trainer: --log %s: write error: %s; logging stops, the controller "
                    "goes on\n",
            m->log_path, strerror(errno));
    if (m->log_replace) {
        m->log_replace = 0;
        ps_out_abort(&m->log_out); /* a replay's old log stays as it was */
    } else {
        (void)fclose(m->log);
    }
    m->log = NULL;
    m->log_failed = 1;
}

/* One CSV row after a control step, t_s the runner's time (s). */
static void log_row(ps_trn_meas *m, const ps_tctl *t, double t_s)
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

/* After a Flywheel frame: the first effect and the 63 % point of the step
 * being timed. */
static void bench_flywheel(ps_trn_meas *m, const ps_tctl *t, int64_t now_ns)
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
static void bench_schedule(ps_trn_meas *m, ps_tctl *t, const ps_trn_opts *o,
                           int64_t now_ns)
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

/* Whether f is message msg of the controller's base (11-bit only). */
static int is_msg(const ps_tctl *t, const ps_can_frame *f, size_t msg)
{
    return (f->id & ~PS_CAN_SFF_MASK) == 0 &&
           f->id == t->cfg.base_id + ps_can_msg_table[msg].offset;
}

void ps_trn_report(const ps_tctl *t, const ps_trn_meas *m, const ps_trn_opts *o)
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
    if (t->flywheel_missing > 0) {
        fprintf(stderr,
                "ps-trainer: %llu ERG/SIM steps with the brake released: no fresh Flywheel frame "
                "(none yet, or none for %g ms)\n",
                (unsigned long long)t->flywheel_missing, o->cfg.sim_timeout_ms);
    }
    if (t->clamped > 0) {
        fprintf(stderr,
                "ps-trainer: %llu frames sent with a value beyond its DBC range, sent as the "
                "nearest limit (e.g. MeasuredCadence above 250 rpm)\n",
                (unsigned long long)t->clamped);
    }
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
    {
        unsigned long long lost = 0;
        size_t i;
        for (i = 0; i < PS_CAN_N_MSG; i++) {
            lost += t->rx.msg[i].lost;
        }
        if (lost > 0) {
            fprintf(stderr,
                    "ps-trainer: %llu frames missing on the bus: AliveCounter gaps of up to %u "
                    "frames, tolerated (tctl.h)\n",
                    lost, (unsigned)t->rx.max_counter_gap);
        }
    }
    if (m->rx_remote + m->rx_error + m->rx_fd > 0) {
        char where[48] = "";
        if (m->first_not_data > 0) {
            (void)snprintf(where, sizeof where, " (first on line -:%lu)", m->first_not_data);
        }
        fprintf(stderr,
                "ps-trainer: frames that are not classic data frames, not consumed: %llu "
                "remote, %llu error, %llu CAN FD%s\n",
                (unsigned long long)m->rx_remote, (unsigned long long)m->rx_error,
                (unsigned long long)m->rx_fd, where);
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
                (double)m->unticked_us * 1e-6, (double)PS_TRN_REPLAY_MAX_GAP_US * 1e-6);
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
    } else if (o->have_bench) {
        /* measured nothing: said, not left to the absence of a line */
        fprintf(stderr,
                "ps-trainer: torque steps %llu: no effect seen in Flywheel.BrakeTorqueActual "
                "(no latency measured)\n",
                (unsigned long long)m->n);
    }
}

/* One input frame: benchmark hook, controller, its output. */
int ps_trn_feed(ps_tctl *t, ps_trn_meas *m, const ps_trn_opts *o, const ps_can_frame *f,
                int64_t now_ns, double t_s, ps_trn_emit_fn emit, void *ctx)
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
