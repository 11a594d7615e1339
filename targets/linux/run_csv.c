/* run_csv.c - the columns of `pedalsim run --csv` (run.h). One row per
 * logged period, after that period's simulator step: the values the frames
 * sent in the same period carry (before their CAN rounding). In --fast mode
 * every column is a function of the options and the received frames only,
 * so the same run gives the same file bit for bit; paced runs add the
 * timing columns (t_us wall clock, latency_us, compute_us, overruns). */
#include "run.h"

const char *const ps_run_csv_cols[PS_RUN_CSV_COLS] = {
    "tick",                  /* periods since start-up (0-based)            */
    "t_us",                  /* timestamp of the period's frames (run.h)    */
    "state",                 /* Status.State                                */
    "model",                 /* ps_model_kind                               */
    "table",                 /* rider source (rider_source.h)               */
    "step",                  /* simulator steps since the last (re)init     */
    "t_s",                   /* simulation time                             */
    "crank_angle_rad",       /* unwrapped                                   */
    "cadence_rpm",
    "crank_torque_Nm",       /* total                                       */
    "crank_torque_right_Nm",
    "crank_torque_left_Nm",
    "crank_power_W",
    "speed_m_s",
    "distance_m",
    "effort_pct",
    "target_cadence_rpm",
    "hip_right_rad",
    "knee_right_rad",
    "ankle_right_rad",
    "hip_left_rad",
    "knee_left_rad",
    "ankle_left_rad",
    "hip_right_active_Nm",
    "knee_right_active_Nm",
    "ankle_right_active_Nm",
    "hip_left_active_Nm",
    "knee_left_active_Nm",
    "ankle_left_active_Nm",
    "energy_J",
    "work_in_J",
    "work_loss_J",
    "constraint_pos_m",
    "fault_flags",           /* Status's flags of this period, SATURATED
                                when a value saturated in it (Status keeps
                                that bit until its next frame)              */
    "latency_us",            /* this period's wake-up latency (0 in --fast) */
    "compute_us",            /* the previous period's compute time (0 in
                                --fast, so batch logs are reproducible)      */
    "overruns",
    "tx_drops",
    "rx_rejects",
    "rx_accepted",
    "brake_mode",            /* Flywheel.BrakeMode (run_trainer.h)          */
    "brake_cmd_Nm",          /* control law's flywheel torque command       */
    "brake_Nm",              /* applied at the flywheel over the step       */
    "brake_limit_Nm",        /* eddy-current limit at the flywheel speed    */
    "flywheel_rpm",
    "rider_effort",          /* effort in use (CRUISE: the controller's)     */
    "target_power_W",        /* rider power target (CRUISE)                 */
};

void ps_run_csv_fill(ps_run *r, uint64_t t_us)
{
    const ps_outputs *o = &r->rs.out;
    double *v = r->csv;
    size_t j, k = 0, m;
    uint64_t acc = 0;
    for (m = 0; m < PS_CAN_N_MSG; m++) {
        acc += r->rx_accepted[m];
    }
    v[k++] = (double)r->tick;
    v[k++] = (double)t_us;
    v[k++] = r->rs.state;
    v[k++] = (double)r->rs.model;
    v[k++] = r->rs.table;
    v[k++] = (double)o->step;
    v[k++] = o->t_s;
    v[k++] = o->crank_angle_rad;
    v[k++] = o->cadence_rpm;
    v[k++] = o->crank_torque_total_Nm;
    v[k++] = o->crank_torque_Nm[PS_SIDE_RIGHT];
    v[k++] = o->crank_torque_Nm[PS_SIDE_LEFT];
    v[k++] = o->crank_power_W;
    v[k++] = o->speed_m_s;
    v[k++] = o->distance_m;
    v[k++] = r->rs.cmd.effort * 100.0;
    v[k++] = r->rs.cmd.target_cadence_rpm;
    for (j = 0; j < (size_t)PS_N_JOINT; j++) {
        v[k++] = o->joint_angle_rad[j];
    }
    for (j = 0; j < (size_t)PS_N_JOINT; j++) {
        v[k++] = o->active_torque_Nm[j];
    }
    v[k++] = o->energy_J;
    v[k++] = o->work_in_J;
    v[k++] = o->work_loss_J;
    v[k++] = o->constraint_pos_m;
    v[k++] = (double)(r->status.fault_flags |
                      (r->tx.saturations != r->tx_sat_before
                           ? (unsigned)PS_CAN_STATUS_FAULT_FLAGS_SATURATED_CHOICE
                           : 0u));
    v[k++] = r->opt.fast ? 0.0 : (double)r->loop.last_latency_ns * 1e-3;
    v[k++] = r->opt.fast ? 0.0 : (double)r->loop.last_compute_ns * 1e-3;
    v[k++] = (double)r->loop.overruns;
    v[k++] = (double)ps_run_tx_drops(r);
    v[k++] = (double)ps_run_rx_rejects(r);
    v[k++] = (double)acc;
    {
        const ps_run_trainer *t = &r->hil.trainer;
        double effort = r->rs.table == PS_RIDER_PASSIVE ? 0.0 : r->rs.cmd.effort;
        if (r->rs.table == PS_RIDER_CRUISE) {
            effort = ps_rider_cruise_effort(
                (const ps_rider_builtin_ctx *)r->rs.sources[PS_RIDER_CRUISE].ctx);
        }
        v[k++] = ps_run_trainer_mode(t);
        v[k++] = t->active ? t->plant.torque_cmd_Nm : 0.0;
        v[k++] = t->active ? t->plant.torque_Nm : 0.0;
        v[k++] = r->status.brake_limit_Nm;
        v[k++] = r->status.flywheel_rpm;
        v[k++] = effort;
        v[k++] = r->rs.cmd.target_power_W;
    }
}
