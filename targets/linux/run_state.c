/* run_state.c - the run state machine of run_state.h. */
#include "run_state.h"

#include <string.h>

#include "pedalsim/error.h"
#include "run_trainer.h"

static int reinit(ps_run_state *rs)
{
    const ps_rider_source *src = &rs->sources[rs->next_table];
    int rc = ps_sim_init(&rs->sim, &rs->params, rs->next_model, rs->dt_s, rs->rk_method);
    if (rc == PS_OK && src->reset != NULL) {
        rc = src->reset(src->ctx, &rs->params, rs->next_model, rs->dt_s);
    }
    if (rc != PS_OK) {
        rs->state = PS_RUN_FAULT;
        rs->fault_code = rc;
        rs->fault_step = 0;
        return rc;
    }
    rs->model = rs->next_model;
    rs->table = rs->next_table;
    rs->params_pending = 0;
    if (rs->trainer != NULL) {
        ps_run_trainer_reset(rs->trainer, rs->model, &rs->params);
    }
    rs->out = *ps_sim_outputs(&rs->sim);
    rs->inits++;
    rs->fault_code = 0;
    rs->fault_step = 0;
    rs->state = PS_RUN_IDLE;
    return PS_OK;
}

int ps_run_state_init(ps_run_state *rs, const ps_params *p, ps_model_kind model, int table,
                      const ps_rider_cmd *cmd, double dt_s, int rk_method,
                      const ps_rider_source sources[PS_RIDER_N_SOURCES],
                      const int available[PS_RIDER_N_SOURCES], int start)
{
    int rc;
    memset(rs, 0, sizeof *rs);
    rs->params = *p;
    rs->dt_s = dt_s;
    rs->rk_method = rk_method;
    memcpy(rs->sources, sources, sizeof rs->sources);
    memcpy(rs->available, available, sizeof rs->available);
    rs->cmd = *cmd;
    rs->model = model;
    rs->next_model = model;
    rs->table = table;
    rs->next_table = table;
    rs->state = PS_RUN_FAULT;
    if (table < 0 || table >= PS_RIDER_N_SOURCES || !available[table]) {
        rs->fault_code = PS_ERR_UNKNOWN;
        return PS_ERR_UNKNOWN;
    }
    rc = reinit(rs);
    if (rc == PS_OK && start) {
        rs->state = PS_RUN_RUNNING;
        rs->starts++;
    }
    return rc;
}

int ps_run_state_control(ps_run_state *rs, const ps_can_control_phys *c)
{
    int table = (int)c->table;
    int model = (int)c->model;
    int command = (int)c->command;
    if (table < 0 || table >= PS_RIDER_N_SOURCES || !rs->available[table]) {
        rs->refused++;
        return PS_ERR_UNKNOWN;
    }
    if (model < 0 || model > (int)PS_MODEL_TRAINER) {
        rs->refused++;
        return PS_ERR_ARG;
    }
    if (command == (int)PS_CAN_CONTROL_COMMAND_START_CHOICE && rs->state == PS_RUN_FAULT) {
        rs->refused++;
        return PS_ERR_STATE;
    }
    rs->cmd.effort = c->effort_level / 100.0;
    rs->cmd.target_cadence_rpm = c->target_cadence;
    rs->next_model = (ps_model_kind)model;
    rs->next_table = table;
    switch (command) {
    case PS_CAN_CONTROL_COMMAND_START_CHOICE:
        if (rs->state == PS_RUN_IDLE && (rs->next_model != rs->model ||
                                         rs->next_table != rs->table || rs->params_pending)) {
            int rc = reinit(rs);
            if (rc != PS_OK) {
                return rc;
            }
        }
        if (rs->state == PS_RUN_IDLE || rs->state == PS_RUN_STOPPED) {
            rs->state = PS_RUN_RUNNING;
            rs->starts++;
        }
        return PS_OK;
    case PS_CAN_CONTROL_COMMAND_STOP_CHOICE:
        if (rs->state == PS_RUN_RUNNING) {
            rs->state = PS_RUN_STOPPED;
            rs->stops++;
        }
        return PS_OK;
    case PS_CAN_CONTROL_COMMAND_RESET_CHOICE:
        rs->resets++;
        return reinit(rs);
    default:
        return PS_OK; /* NONE: settings only */
    }
}

int ps_run_state_set_param(ps_run_state *rs, const ps_param_desc *d, double v)
{
    const int rc = ps_params_set(&rs->params, d->name, v);
    if (rc == PS_OK) {
        rs->params_pending = 1;
    }
    return rc;
}

int ps_run_state_period(ps_run_state *rs)
{
    const ps_rider_source *src;
    ps_outputs next;
    int rc;
    if (rs->state != PS_RUN_RUNNING) {
        return PS_OK;
    }
    src = &rs->sources[rs->table];
    memset(&rs->in, 0, sizeof rs->in);
    rc = src->fill != NULL ? src->fill(src->ctx, &rs->cmd, &rs->out, &rs->in) : PS_OK;
    if (rc == PS_OK && rs->trainer != NULL) {
        rs->in.brake_torque_Nm = ps_run_trainer_brake(rs->trainer, &rs->out, rs->dt_s);
    }
    if (rc == PS_OK) {
        rc = ps_sim_step(&rs->sim, &rs->in, &next);
    }
    if (rc != PS_OK) {
        rs->state = PS_RUN_FAULT;
        rs->fault_code = rc;
        rs->fault_step = rs->out.step + 1;
        return rc;
    }
    rs->out = next;
    rs->steps_total++;
    return PS_OK;
}

uint16_t ps_run_state_fault_flags(const ps_run_state *rs)
{
    uint16_t f = 0;
    if (rs->state == PS_RUN_FAULT) {
        f |= (uint16_t)PS_CAN_STATUS_FAULT_FLAGS_SIM_FAULT_CHOICE;
        if (rs->fault_code == PS_ERR_SINGULAR) {
            f |= (uint16_t)PS_CAN_STATUS_FAULT_FLAGS_SINGULAR_CHOICE;
        }
    }
    return f;
}
