/* run_loop.c - the work of one loop period of `pedalsim run` (run.h). */
#include "run.h"

#include <string.h>

#include "pedalsim/error.h"
#include "rt_stats.h"

/* Pedal-loop closure error above which Status raises CONSTRAINT. */
#define CONSTRAINT_LIMIT_M 1e-4

uint64_t ps_run_tx_drops(const ps_run *r)
{
    uint64_t s = 0;
    size_t m;
    for (m = 0; m < PS_CAN_N_MSG; m++) {
        s += r->tx_drop[m];
    }
    return s;
}

uint64_t ps_run_rx_rejects(const ps_run *r)
{
    return (uint64_t)r->rx.rejected_total + r->can.st.rx_rtr + r->hil.trainer.rx_refused_cmd +
           r->hil.trainer.rx_refused_user;
}

static void window_add(ps_run *r)
{
    ps_run_window *w = &r->win;
    if (r->opt.fast) {
        return;
    }
    w->n_lat++;
    w->sum_lat_ns += r->loop.last_latency_ns;
    if (r->loop.last_latency_ns > w->max_lat_ns) {
        w->max_lat_ns = r->loop.last_latency_ns;
    }
    if (r->tick > 0) { /* the previous period's compute time is complete */
        w->n_comp++;
        w->sum_comp_ns += r->loop.last_compute_ns;
        if (r->loop.last_compute_ns > w->max_comp_ns) {
            w->max_comp_ns = r->loop.last_compute_ns;
        }
    }
}

void ps_run_receive(ps_run *r, uint64_t t_us)
{
    int k;
    for (k = 0; k < r->opt.rx_max; k++) {
        ps_can_frame f;
        ps_can_db_phys phys;
        size_t msg = PS_CAN_N_MSG;
        int rc = ps_canb_recv(&r->can, &f, t_us);
        if (rc == PS_CANB_RX_OTHER) {
            continue; /* error / remote frame: counted by the backend, in the budget */
        }
        if (rc != 1) {
            break;
        }
        if (ps_can_rx_accept(&r->rx, &f, r->tick, &msg, &phys, NULL) != PS_OK) {
            continue; /* counted by the receiver, by reason and message */
        }
        /* BrakeCommand, TrainerStatus and AppUser feed the trainer plant
         * (run_trainer.h), which refuses (and counts) commands its control
         * law would not take; the other App messages are for the
         * controller. */
        if (ps_run_trainer_frame(&r->hil.trainer, msg, &phys, r->tick) != PS_OK) {
            continue;
        }
        r->rx_accepted[msg]++;
        if (msg == PS_CAN_MSG_CONTROL) {
            r->control_seen = 1;
            rc = ps_run_state_control(&r->rs, &phys.control);
            if (rc == PS_OK) {
                r->control_results[0]++;
            } else if (rc == PS_ERR_UNKNOWN || rc == PS_ERR_ARG) {
                r->control_results[1]++;
            } else if (rc == PS_ERR_STATE) {
                r->control_results[2]++;
            } else {
                r->control_results[3]++;
            }
        }
    }
}

/* Status.FaultFlags APP_STALE: an App message was received, and every one
 * received is stale now (none from the application for its PsTimeoutTime);
 * never before the first (no application, nothing stale) - the rule of
 * TrainerStatus.AppStale (hil/trainer). */
static int app_stale(const ps_run *r)
{
    static const size_t app[4] = {PS_CAN_MSG_APP_ERG, PS_CAN_MSG_APP_SIM,
                                  PS_CAN_MSG_APP_RESISTANCE, PS_CAN_MSG_APP_USER};
    size_t i;
    int seen = 0;
    for (i = 0; i < 4; i++) {
        if (r->rx.have[app[i]]) {
            seen = 1;
            if (ps_can_rx_is_fresh(&r->rx, app[i], r->tick)) {
                return 0;
            }
        }
    }
    return seen;
}

static void fill_status(ps_run *r)
{
    ps_can_status *st = &r->status;
    const ps_run_state *rs = &r->rs;
    uint16_t f = ps_run_state_fault_flags(rs);
    uint64_t drops = ps_run_tx_drops(r);
    uint64_t rejects = ps_run_rx_rejects(r);
    if (r->loop.overruns > r->st_overruns) {
        f |= (uint16_t)PS_CAN_STATUS_FAULT_FLAGS_OVERRUN_CHOICE;
    }
    if (drops > r->st_drops) {
        f |= (uint16_t)PS_CAN_STATUS_FAULT_FLAGS_TX_DROP_CHOICE;
    }
    if (rejects > r->st_rejects) {
        f |= (uint16_t)PS_CAN_STATUS_FAULT_FLAGS_RX_REJECT_CHOICE;
    }
    if (r->control_seen && !ps_can_rx_is_fresh(&r->rx, PS_CAN_MSG_CONTROL, r->tick)) {
        f |= (uint16_t)PS_CAN_STATUS_FAULT_FLAGS_CONTROL_STALE_CHOICE;
    }
    if (app_stale(r)) {
        f |= (uint16_t)PS_CAN_STATUS_FAULT_FLAGS_APP_STALE_CHOICE;
    }
    if (r->can.st.err_frames > r->st_errframes || r->can.st.err_passive) {
        f |= (uint16_t)PS_CAN_STATUS_FAULT_FLAGS_BUS_ERROR_CHOICE;
    }
    if (rs->out.constraint_pos_m > CONSTRAINT_LIMIT_M) {
        f |= (uint16_t)PS_CAN_STATUS_FAULT_FLAGS_CONSTRAINT_CHOICE;
    }
    st->state = (uint8_t)rs->state;
    st->model = (uint8_t)rs->model;
    st->table = (uint8_t)rs->table;
    st->fault_flags = f;
    st->effort_pct = rs->cmd.effort * 100.0;
    st->target_cadence_rpm = rs->cmd.target_cadence_rpm;
    ps_run_trainer_status(&r->hil.trainer, &rs->out, st); /* brake, flywheel, BRAKE_FALLBACK */
    if (r->win.n_comp > 0) {
        st->step_compute_mean_us = ps_rt_us_u32(r->win.sum_comp_ns / (int64_t)r->win.n_comp);
        st->step_compute_max_us = ps_rt_us_u32(r->win.max_comp_ns);
    }
    if (r->win.n_lat > 0) {
        st->wake_latency_mean_us = ps_rt_us_u32(r->win.sum_lat_ns / (int64_t)r->win.n_lat);
        st->wake_latency_max_us = ps_rt_us_u32(r->win.max_lat_ns);
    }
    st->overruns = r->loop.overruns;
    st->tx_drops = drops;
    st->rx_rejects = rejects;
}

/* Sends one frame of the simulator's stream and keeps the books. */
static void send_frame(ps_run *r, const ps_can_frame *f, uint64_t t_us)
{
    const uint32_t off = (f->id & PS_CAN_SFF_MASK) - r->tx.base_id;
    size_t m;
    int rc;
    for (m = 0; m < PS_CAN_N_MSG && ps_can_msg_table[m].offset != off; m++) {
    }
    if (m == PS_CAN_N_MSG) {
        return; /* not a message of the table: cannot happen */
    }
    rc = ps_canb_send(&r->can, f, t_us);
    if (rc == PS_OK) {
        r->tx_sent[m]++;
    } else if (rc == PS_ERR_FULL) {
        r->tx_drop[m]++;
    } else {
        r->tx_errors++;
    }
    if (m == PS_CAN_MSG_STATUS) {
        r->st_overruns = r->status.overruns;
        r->st_drops = r->status.tx_drops;
        r->st_rejects = r->status.rx_rejects;
        r->st_errframes = r->can.st.err_frames;
    } else if (m == PS_CAN_MSG_TIMING) {
        memset(&r->win, 0, sizeof r->win);
    }
}

static void transmit(ps_run *r, uint64_t t_us)
{
    ps_can_frame frames[PS_CAN_TX_MAX_FRAMES];
    size_t n = 0, i;
    if (r->rs.inits != r->tx_inits) { /* new outputs: the accumulators re-base */
        ps_can_tx_rebase(&r->tx);
        r->tx_inits = r->rs.inits;
    }
    r->tx_sat_before = r->tx.saturations;
    if (ps_can_tx_step(&r->tx, &r->rs.out, &r->status, frames, PS_CAN_TX_MAX_FRAMES, &n) !=
        PS_OK) {
        return; /* only for NULL pointers / capacity: cannot happen here */
    }
    for (i = 0; i < n; i++) {
        send_frame(r, &frames[i], t_us);
    }
}

void ps_run_final_status(ps_run *r)
{
    ps_can_frame f;
    uint64_t t_us;
    if (r->opt.fast) {
        t_us = (r->tick + 1u) * (uint64_t)r->period_us;
    } else {
        t_us = (uint64_t)((ps_rt_now_ns() + r->realtime_offset_ns) / 1000);
    }
    fill_status(r);
    if (r->status.state != PS_RUN_FAULT) {
        r->status.state = (uint8_t)PS_RUN_STOPPED;
    }
    if (ps_can_tx_final_status(&r->tx, &r->rs.out, &r->status, &f) == PS_OK) {
        send_frame(r, &f, t_us);
    }
}

void ps_run_period(ps_run *r)
{
    const uint64_t motion =
        r->tx_sent[PS_CAN_MSG_CRANK_MOTION] + r->tx_drop[PS_CAN_MSG_CRANK_MOTION];
    uint64_t t_us;
    if (r->opt.fast) {
        t_us = (r->tick + 1u) * (uint64_t)r->period_us;
    } else {
        t_us = (uint64_t)((r->loop.wake_ns + r->realtime_offset_ns) / 1000);
    }
    window_add(r);
    ps_run_scenario_period(r, t_us);
    ps_run_receive(r, t_us);
    ps_run_trainer_supervise(&r->hil.trainer, &r->rx, r->tick);
    (void)ps_run_state_period(&r->rs); /* a failure is the FAULT state */
    fill_status(r);
    transmit(r, t_us);
    ps_run_lockstep_wait(r, t_us,
                         r->tx_sent[PS_CAN_MSG_CRANK_MOTION] + r->tx_drop[PS_CAN_MSG_CRANK_MOTION] !=
                             motion);
    if (r->opt.csv_path != NULL && r->tick % (uint64_t)r->opt.csv_every == 0) {
        ps_run_csv_fill(r, t_us);
        (void)ps_logwriter_row(&r->log, r->csv); /* a drop is counted by the writer */
    }
    r->tick++;
}
