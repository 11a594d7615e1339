/* scenario.c - a complete deterministic run (pedalsim/scenario.h). */
#include "pedalsim/scenario.h"

#include "pedalsim/error.h"
#include "pedalsim/excitation.h"
#include "pedalsim/math.h"
#include "pedalsim/rk.h"
#include "pedalsim/table.h"

#define PS_SCENARIO_MAX_PERIOD_US 20000u /* dt <= 0.02 s (sim.h) */
#define PS_SCENARIO_TWO_PI 6.283185307179586476925

void ps_scenario_config_default(ps_scenario_config *cfg)
{
    if (cfg == NULL) {
        return;
    }
    cfg->model = PS_MODEL_TRACK;
    cfg->rk_method = PS_RK_RK4;
    cfg->step_period_us = 1000u;
    cfg->n_steps = 6000u;
    /* The optimal table when the build has one for this model. */
    cfg->source = ps_table_builtin(cfg->model) != NULL ? PS_SCENARIO_EXC_TABLE
                                                        : PS_SCENARIO_EXC_BUILTIN;
    cfg->effort = 1.0;
    cfg->table = NULL;
    cfg->map = NULL;
    ps_can_tx_config_default(&cfg->can);
}

/* The excitations of one step from the state at its start. */
static int excitation(const ps_scenario *s, const ps_outputs *now, double u[PS_N_GEN])
{
    int i;
    if (s->cfg.source == PS_SCENARIO_EXC_TABLE) {
        const int rc = ps_table_player_u(&s->player, now, u);
        if (rc != PS_OK) {
            return rc;
        }
    } else {
        ps_excitation_builtin(&s->params, now->crank_angle_rad, u);
    }
    for (i = 0; i < PS_N_GEN; i++) {
        u[i] *= s->cfg.effort;
    }
    return PS_OK;
}

/* TABLE source: pick the tables, check them against the configuration,
 * take the table's initial foot angles into the parameters. */
static int table_setup(ps_scenario *s, double dt_s)
{
    const ps_table *t = s->cfg.table;
    const ps_table_map *m = s->cfg.map;
    int rc;
    if (t == NULL && m == NULL) {
        t = ps_table_builtin(s->cfg.model);
        m = ps_table_builtin_map(s->cfg.model);
    }
    if (t == NULL && m == NULL) {
        return PS_ERR_STATE;
    }
    if (t != NULL) {
        rc = ps_table_check(t);
        if (rc != PS_OK) {
            return rc;
        }
        if (t->model != s->cfg.model || t->dt_s != dt_s || t->rk_method != s->cfg.rk_method) {
            return PS_ERR_MISMATCH;
        }
        s->params.init_foot_angle_r_rad = t->foot_r_rad;
        s->params.init_foot_angle_l_rad = t->foot_l_rad;
        if (ps_table_params_hash(&s->params, t->model) != t->param_hash) {
            return PS_ERR_MISMATCH;
        }
    }
    if (m != NULL) {
        rc = ps_table_map_check(m);
        if (rc != PS_OK) {
            return rc;
        }
    }
    s->player.time = t;
    s->player.map = m;
    return PS_OK;
}

int ps_scenario_init(ps_scenario *s, const ps_scenario_config *cfg, const ps_params *p)
{
    const ps_outputs *o;
    double dt_s;
    int rc;
    int i;
    if (s == NULL || cfg == NULL) {
        return PS_ERR_ARG;
    }
    if ((cfg->source != PS_SCENARIO_EXC_BUILTIN && cfg->source != PS_SCENARIO_EXC_TABLE) ||
        (cfg->model != PS_MODEL_ERGOMETER && cfg->model != PS_MODEL_TRACK &&
         cfg->model != PS_MODEL_TRAINER) ||
        ps_rk_tableau_get(cfg->rk_method) == NULL) {
        /* an unknown method is a bad argument whatever the source (not the
         * table's method mismatch) */
        return PS_ERR_ARG;
    }
    if (cfg->n_steps == 0u || cfg->step_period_us == 0u ||
        cfg->step_period_us > PS_SCENARIO_MAX_PERIOD_US || !ps_isfinite(cfg->effort) ||
        cfg->effort < 0.0 || cfg->effort > 1.0) {
        return PS_ERR_RANGE;
    }
    /* from here the instance is re-initialised: a failure below leaves it
     * stopped, its summary zero but for status (the error) */
    s->running = 0;
    {
        static const ps_scenario_summary zero;
        s->sum = zero;
    }
    s->cfg = *cfg;
    s->cfg.can.step_period_us = cfg->step_period_us;
    if (p != NULL) {
        s->params = *p;
    } else {
        ps_params_default(&s->params);
    }
    /* Division, not * 1e-6: the quotient is the double nearest the exact
     * period (1000 us -> the same bits as the literal 1e-3). */
    dt_s = (double)cfg->step_period_us / 1e6;
    s->player.time = NULL;
    s->player.map = NULL;
    rc = cfg->source == PS_SCENARIO_EXC_TABLE ? table_setup(s, dt_s) : PS_OK;
    if (rc == PS_OK) {
        rc = ps_sim_init(&s->sim, &s->params, cfg->model, dt_s, cfg->rk_method);
    }
    if (rc == PS_OK) {
        rc = ps_can_tx_init(&s->tx, &s->cfg.can);
    }
    if (rc != PS_OK) {
        s->sum.status = rc;
        return rc;
    }

    s->status.state = (uint8_t)PS_CAN_STATUS_STATE_RUNNING_CHOICE;
    s->status.model = (uint8_t)cfg->model;
    /* RunInfo.Table as pedalsim run reports it: BUILTIN is the excitation
     * pattern, FILE an optimal table (the DBC's Table signal) */
    s->status.table = (uint8_t)(cfg->source == PS_SCENARIO_EXC_TABLE
                                    ? PS_CAN_RUN_INFO_TABLE_FILE_CHOICE
                                    : PS_CAN_RUN_INFO_TABLE_BUILTIN_CHOICE);
    s->status.brake_mode = (uint8_t)PS_CAN_FLYWHEEL_BRAKE_MODE_OFF_CHOICE;
    s->status.fault_flags = 0u;
    s->status.effort_pct = cfg->effort * 100.0;
    s->status.target_cadence_rpm = 0.0;
    s->status.flywheel_rpm = 0.0;
    s->status.brake_torque_Nm = 0.0;
    s->status.brake_limit_Nm = 0.0;
    s->status.step_compute_mean_us = 0u; /* batch run: not measured */
    s->status.step_compute_max_us = 0u;
    s->status.wake_latency_mean_us = 0u;
    s->status.wake_latency_max_us = 0u;
    s->status.overruns = 0u;
    s->status.tx_drops = 0u;
    s->status.rx_rejects = 0u;

    for (i = 0; i < PS_N_GEN; i++) {
        s->in.u[i] = 0.0;
    }
    for (i = 0; i < PS_N_JOINT; i++) {
        s->in.joint_torque_Nm[i] = 0.0;
    }
    s->in.brake_torque_Nm = 0.0;

    o = ps_sim_outputs(&s->sim);
    s->sum.status = PS_OK;
    s->sum.fail_step = 0u;
    s->sum.steps = 0u;
    s->sum.t_s = 0.0;
    s->sum.distance_m = o->distance_m;
    s->sum.speed_m_s = o->speed_m_s;
    s->sum.cadence_rpm = o->cadence_rpm;
    s->sum.crank_revs = 0.0;
    s->sum.peak_power_W = o->crank_power_W;
    s->sum.t_peak_power_s = 0.0;
    s->sum.mean_power_W = 0.0;
    s->sum.peak_cadence_rpm = o->cadence_rpm;
    s->sum.peak_torque_Nm = o->crank_torque_total_Nm;
    s->sum.t_100rpm_s = -1.0;
    s->sum.work_crank_J = 0.0;
    s->sum.work_in_J = o->work_in_J;
    s->sum.work_loss_J = o->work_loss_J;
    s->sum.energy_residual_J = o->energy_residual_J;
    s->sum.max_drift_m = 0.0;
    s->sum.frames = 0u;
    s->sum.saturations = 0u;
    s->prev_power_W = o->crank_power_W;
    s->running = 1;
    return PS_OK;
}

static void summary_update(ps_scenario *s, const ps_outputs *o, double crank0_rad)
{
    ps_scenario_summary *m = &s->sum;
    const double dt_s = (double)s->cfg.step_period_us / 1e6;
    m->steps = o->step;
    m->t_s = o->t_s;
    m->distance_m = o->distance_m;
    m->speed_m_s = o->speed_m_s;
    m->cadence_rpm = o->cadence_rpm;
    m->crank_revs = (o->crank_angle_rad - crank0_rad) / PS_SCENARIO_TWO_PI;
    m->work_crank_J += 0.5 * (s->prev_power_W + o->crank_power_W) * dt_s;
    s->prev_power_W = o->crank_power_W;
    m->mean_power_W = m->work_crank_J / o->t_s;
    if (o->crank_power_W > m->peak_power_W) {
        m->peak_power_W = o->crank_power_W;
        m->t_peak_power_s = o->t_s;
    }
    if (o->cadence_rpm > m->peak_cadence_rpm) {
        m->peak_cadence_rpm = o->cadence_rpm;
    }
    if (o->crank_torque_total_Nm > m->peak_torque_Nm) {
        m->peak_torque_Nm = o->crank_torque_total_Nm;
    }
    if (m->t_100rpm_s < 0.0 && o->cadence_rpm >= 100.0) {
        m->t_100rpm_s = o->t_s;
    }
    if (ps_fabs(o->constraint_drift_m) > m->max_drift_m) {
        m->max_drift_m = ps_fabs(o->constraint_drift_m);
    }
    m->work_in_J = o->work_in_J;
    m->work_loss_J = o->work_loss_J;
    m->energy_residual_J = o->energy_residual_J;
}

int ps_scenario_step(ps_scenario *s, ps_can_frame *frames, size_t capacity, size_t *n_frames)
{
    const ps_outputs *o;
    double crank0_rad;
    int rc;
    if (s == NULL || frames == NULL || n_frames == NULL || capacity < PS_CAN_TX_MAX_FRAMES) {
        return PS_ERR_ARG;
    }
    *n_frames = 0u;
    if (!s->running) {
        return PS_ERR_STATE;
    }
    crank0_rad = s->sim.crank0_rad;
    rc = excitation(s, ps_sim_outputs(&s->sim), s->in.u);
    if (rc != PS_OK) {
        s->running = 0;
        s->sum.status = rc;
        s->sum.fail_step = s->sum.steps + 1u;
        return rc;
    }
    rc = ps_sim_step(&s->sim, &s->in, NULL);
    if (rc != PS_OK) {
        s->running = 0;
        s->sum.status = rc;
        s->sum.fail_step = s->sim.fail_step != 0u ? s->sim.fail_step : s->sum.steps + 1u;
        s->status.state = (uint8_t)PS_CAN_STATUS_STATE_FAULT_CHOICE;
        return rc;
    }
    o = ps_sim_outputs(&s->sim);
    summary_update(s, o, crank0_rad);
    rc = ps_can_tx_step(&s->tx, o, &s->status, frames, capacity, n_frames);
    s->sum.frames = s->tx.frames_sent;
    s->sum.saturations = s->tx.saturations;
    if (rc != PS_OK) {
        s->running = 0;
        s->sum.status = rc;
        return rc;
    }
    if (o->step >= s->cfg.n_steps) {
        s->running = 0;
    }
    return PS_OK;
}

uint64_t ps_scenario_time_us(const ps_scenario *s)
{
    return ps_sim_outputs(&s->sim)->step * (uint64_t)s->cfg.step_period_us;
}

const ps_outputs *ps_scenario_outputs(const ps_scenario *s)
{
    return ps_sim_outputs(&s->sim);
}

void ps_scenario_summary_get(const ps_scenario *s, ps_scenario_summary *out)
{
    if (s != NULL && out != NULL) {
        *out = s->sum;
    }
}
