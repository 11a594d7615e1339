/* run_report.c - the end-of-run statistics of `pedalsim run` (run.h).
 * One fact per line, "  key: value", so people read them and scripts grep
 * them. */
#include <inttypes.h>
#include <stdio.h>
#include <string.h>

#include "pedalsim/error.h"
#include "run.h"
#include "sim_why.h"

static const char *const state_names[5] = {"INIT", "IDLE", "RUNNING", "STOPPED", "FAULT"};

static void timing_line(FILE *f, const char *what, const ps_rt_stats *s)
{
    ps_rt_summary m = ps_rt_stats_summary(s);
    if (m.n == 0) {
        fprintf(f, "  %s: not measured\n", what);
        return;
    }
    fprintf(f, "  %s: min %.1f mean %.1f p99 %.1f max %.1f us (%" PRIu64 " periods)\n", what,
            m.min_ns * 1e-3, m.mean_ns * 1e-3, m.p99_ns * 1e-3, m.max_ns * 1e-3, m.n);
}

void ps_run_report(const ps_run *r, FILE *f, const char *why)
{
    const ps_canb_stats *cs = &r->can.st;
    const ps_run_state *rs = &r->rs;
    size_t m;
    int k;
    uint64_t accepted = 0;
    double t_loop = (double)r->tick * (double)r->period_ns * 1e-9;
    fprintf(f, "pedalsim run: %s\n", why);
    fprintf(f, "  periods: %" PRIu64 " of %" PRIu32 " us (%.3f s of loop time, %s)\n", r->tick,
            r->period_us, t_loop, r->opt.fast ? "--fast, unpaced" : "paced");
    fprintf(f, "  simulation: model %s, state %s, step %" PRIu64 ", t %.6f s, %" PRIu64
               " steps in all\n",
            ps_run_model_name(rs->model), state_names[rs->state < 5 ? rs->state : 0],
            rs->out.step, rs->out.t_s, rs->steps_total);
    if (rs->fault_code != 0 && rs->fault_step == 0u) {
        /* a re-initialisation (reset, or start with another model or rider
         * source) failed: the simulator, or the rider source, could not be
         * set up from the parameters; which one and why, on a probe */
        static ps_sim probe; /* several kB: not on the stack; after the loop */
        const int rc = ps_sim_init(&probe, &rs->params, rs->next_model, rs->dt_s, rs->rk_method);
        if (rc != PS_OK) {
            const ps_param_desc *d = ps_params_desc_at(probe.bad_param);
            const char *hint = d != NULL ? ps_sim_param_why(&rs->params, probe.bad_param, rs->dt_s)
                                         : ps_sim_init_why(&rs->params, rs->next_model, rc);
            fprintf(f, "  simulation fault: at a reset the %s model cannot be set up: %s%s%s%s%s\n",
                    ps_run_model_name(rs->next_model), ps_strerror(rc), hint[0] != '\0' ? " " : "",
                    hint, d != NULL ? ": parameter " : "", d != NULL ? d->name : "");
        } else {
            fprintf(f, "  simulation fault: at a reset the %s rider source refused the %s model: "
                       "%s\n",
                    ps_run_table_name(rs->next_table), ps_run_model_name(rs->next_model),
                    ps_strerror(rs->fault_code));
        }
    } else if (rs->fault_code != 0) {
        fprintf(f, "  simulation fault: %s at step %" PRIu64 "\n", ps_strerror(rs->fault_code),
                rs->fault_step);
    }
    fprintf(f, "  control: %" PRIu64 " start, %" PRIu64 " stop, %" PRIu64 " reset, %" PRIu64
               " applied, %" PRIu64 " refused\n",
            rs->starts, rs->stops, rs->resets, r->control_results[0],
            r->control_results[1] + r->control_results[2] + r->control_results[3]);
    if (r->opt.rt) {
        if (r->pmqos_fd >= 0) {
            fprintf(f, "  rt: SCHED_FIFO %d, memory locked, cpu_dma_latency 0 us held\n",
                    r->opt.rt_priority);
        } else {
            fprintf(f, "  rt: SCHED_FIFO %d, memory locked, cpu_dma_latency not held (%s)\n",
                    r->opt.rt_priority, strerror(-r->pmqos_fd));
        }
    }
    timing_line(f, "wake-up latency", &r->loop.latency);
    timing_line(f, "step compute", &r->loop.compute);
    fprintf(f, "  overruns: %" PRIu64 ", deadlines skipped: %" PRIu64 "\n", r->loop.overruns,
            r->loop.skipped);
    if (r->can.kind == PS_CANB_SOCKETCAN) {
        fprintf(f, "  can: %s (SO_SNDBUF %d bytes)\n", r->opt.can_spec, r->can.sndbuf_bytes);
    } else {
        fprintf(f, "  can: %s\n", r->opt.can_spec);
    }
    fprintf(f, "  tx frames: %" PRIu64 ", dropped %" PRIu64 " (queue full), errors %" PRIu64 "\n",
            cs->tx_frames, ps_run_tx_drops(r), r->tx_errors);
    fprintf(f, "  tx per message:");
    for (m = 0; m < PS_CAN_N_MSG; m++) {
        if (r->tx_sent[m] + r->tx_drop[m] > 0) {
            fprintf(f, " %s %" PRIu64, ps_can_msg_table[m].name, r->tx_sent[m]);
            if (r->tx_drop[m] > 0) {
                fprintf(f, " (-%" PRIu64 ")", r->tx_drop[m]);
            }
        }
    }
    fprintf(f, "\n");
    for (m = 0; m < PS_CAN_N_MSG; m++) {
        accepted += r->rx_accepted[m];
    }
    fprintf(f, "  rx frames: %" PRIu64 ", accepted %" PRIu64 ", rejected %" PRIu64 " (",
            cs->rx_frames, accepted, ps_run_rx_rejects(r));
    for (k = 0; k < (int)PS_CAN_RX_N_REASON; k++) {
        fprintf(f, "%s%s %" PRIu32, k > 0 ? ", " : "", ps_can_rx_reason_name((ps_can_rx_reason)k),
                ps_can_rx_rejected(&r->rx, (ps_can_rx_reason)k));
    }
    fprintf(f, ", remote frame %" PRIu64 ", brake command refused %" PRIu64
               ", user mass refused %" PRIu64 ")\n",
            cs->rx_rtr, r->hil.trainer.rx_refused_cmd, r->hil.trainer.rx_refused_user);
    fprintf(f, "  rx kernel drops: %" PRIu64 " (SO_RXQ_OVFL), receive errors %" PRIu64 "\n",
            cs->rx_overflow, cs->rx_errors);
    fprintf(f, "  error frames: %" PRIu64, cs->err_frames);
    for (k = 0; k < PS_CANB_N_ERR_CLASS; k++) {
        if (cs->err_class[k] > 0) {
            fprintf(f, ", %s %" PRIu64, ps_canb_err_class_name[k], cs->err_class[k]);
        }
    }
    if (cs->err_frames > 0) {
        fprintf(f, " (last controller state 0x%02X, error counters tx %u rx %u)",
                (unsigned)cs->last_err_ctrl, (unsigned)cs->last_tx_errcnt,
                (unsigned)cs->last_rx_errcnt);
    }
    fprintf(f, "\n");
    fprintf(f, "  logs: %" PRIu64 " candump lines, %" PRIu64 " csv rows written, dropped %" PRIu64
               " frames + %" PRIu64 " rows (ring full)",
            r->log.frames_written, r->log.rows_written, r->log.frames_dropped,
            r->log.rows_dropped);
    if (r->log.frames_lost + r->log.rows_lost > 0) {
        fprintf(f, ", lost %" PRIu64 " frames + %" PRIu64 " rows (write error or stalled reader)",
                r->log.frames_lost, r->log.rows_lost);
    }
    fprintf(f, "\n");
}
