/* test_run_state.c - the run state machine of `pedalsim run`
 * (targets/linux/run_state.h) with the real simulator: START / STOP /
 * RESET / NONE semantics, model and table changes at RESET / START from
 * IDLE, refused commands, the FAULT state after a failing step (which only
 * RESET leaves), and the rider sources (PASSIVE moves nothing, BUILTIN
 * scales with the effort level). */
#include <string.h>

#include "../targets/linux/run_state.h"
#include "pedalsim/error.h"
#include "ps_test.h"

static ps_run_state rs; /* large: static storage */
static ps_rider_builtin_ctx *bctx;
static unsigned char bctx_store[4096];

static ps_can_control_phys ctl(int command, int model, int table, double effort)
{
    ps_can_control_phys c;
    memset(&c, 0, sizeof c);
    c.command = command;
    c.model = model;
    c.table = table;
    c.effort_level = effort;
    return c;
}

static int setup(int start, int table)
{
    ps_params p;
    ps_rider_source src[PS_RIDER_N_SOURCES];
    int avail[PS_RIDER_N_SOURCES];
    ps_rider_cmd cmd = {1.0, 0.0, 0.0};
    bctx = (ps_rider_builtin_ctx *)(void *)bctx_store;
    ps_params_default(&p);
    ps_rider_sources(src, avail, bctx);
    return ps_run_state_init(&rs, &p, PS_MODEL_ERGOMETER, table, &cmd, 1e-3, PS_RK_RK4, src, avail,
                             start);
}

static void run(int n)
{
    int i;
    for (i = 0; i < n; i++) {
        (void)ps_run_state_period(&rs);
    }
}

static void sources_available(void)
{
    ps_rider_source src[PS_RIDER_N_SOURCES];
    int avail[PS_RIDER_N_SOURCES];
    PS_CHECK(ps_rider_builtin_ctx_size() <= sizeof bctx_store);
    ps_rider_sources(src, avail, (ps_rider_builtin_ctx *)(void *)bctx_store);
    PS_CHECK(avail[PS_RIDER_BUILTIN] && avail[PS_RIDER_PASSIVE] && avail[PS_RIDER_CRUISE]);
    PS_CHECK(!avail[PS_RIDER_FILE]); /* only with a table: rider_file.h */
    ps_rider_sources(src, avail, NULL);
    PS_CHECK(!avail[PS_RIDER_BUILTIN] && !avail[PS_RIDER_CRUISE] && avail[PS_RIDER_PASSIVE]);
    PS_CHECK_EQ_INT(setup(1, PS_RIDER_FILE), PS_ERR_UNKNOWN);
}

static void start_stop_reset(void)
{
    ps_can_control_phys c;
    uint64_t step;
    PS_CHECK_EQ_INT(setup(0, PS_RIDER_BUILTIN), PS_OK);
    PS_CHECK_EQ_INT(rs.state, PS_RUN_IDLE);
    PS_CHECK_EQ_INT((long long)rs.inits, 1);
    run(10);
    PS_CHECK_EQ_INT((long long)rs.out.step, 0); /* IDLE does not integrate */
    c = ctl(PS_CAN_CONTROL_COMMAND_STOP_CHOICE, 0, 0, 100); /* STOP in IDLE: ignored */
    PS_CHECK_EQ_INT(ps_run_state_control(&rs, &c), PS_OK);
    PS_CHECK_EQ_INT(rs.state, PS_RUN_IDLE);
    PS_CHECK_EQ_INT((long long)rs.stops, 0);
    c = ctl(PS_CAN_CONTROL_COMMAND_START_CHOICE, 0, 0, 100);
    PS_CHECK_EQ_INT(ps_run_state_control(&rs, &c), PS_OK);
    PS_CHECK_EQ_INT(rs.state, PS_RUN_RUNNING);
    run(200);
    PS_CHECK_EQ_INT((long long)rs.out.step, 200);
    PS_CHECK(rs.out.cadence_rpm > 1.0); /* the built-in pattern starts the crank */
    c.command = PS_CAN_CONTROL_COMMAND_STOP_CHOICE;
    PS_CHECK_EQ_INT(ps_run_state_control(&rs, &c), PS_OK);
    PS_CHECK_EQ_INT(rs.state, PS_RUN_STOPPED);
    step = rs.out.step;
    run(50);
    PS_CHECK_EQ_INT((long long)rs.out.step, (long long)step); /* held */
    c.command = PS_CAN_CONTROL_COMMAND_START_CHOICE;
    PS_CHECK_EQ_INT(ps_run_state_control(&rs, &c), PS_OK); /* resume, not restart */
    run(5);
    PS_CHECK_EQ_INT((long long)rs.out.step, (long long)step + 5);
    PS_CHECK_EQ_INT(ps_run_state_control(&rs, &c), PS_OK); /* START while running: no-op */
    PS_CHECK_EQ_INT(rs.state, PS_RUN_RUNNING);
    c.command = PS_CAN_CONTROL_COMMAND_RESET_CHOICE;
    PS_CHECK_EQ_INT(ps_run_state_control(&rs, &c), PS_OK);
    PS_CHECK_EQ_INT(rs.state, PS_RUN_IDLE);
    PS_CHECK_EQ_INT((long long)rs.out.step, 0);
    PS_CHECK(rs.out.cadence_rpm == 0.0);
    PS_CHECK_EQ_INT((long long)rs.starts, 2); /* the no-op START is not counted */
    PS_CHECK_EQ_INT((long long)rs.stops, 1);
    PS_CHECK_EQ_INT((long long)rs.resets, 1);
    PS_CHECK_EQ_INT((long long)rs.inits, 2); /* what tells the CAN stream to re-base */
    PS_CHECK_EQ_INT((long long)rs.steps_total, 205);
}

static void settings_and_model_changes(void)
{
    ps_can_control_phys c;
    PS_CHECK_EQ_INT(setup(1, PS_RIDER_BUILTIN), PS_OK);
    run(3);
    /* NONE: effort and target cadence at once, model/table remembered only */
    c = ctl(PS_CAN_CONTROL_COMMAND_NONE_CHOICE, PS_MODEL_TRACK, PS_RIDER_PASSIVE, 40);
    c.target_cadence = 85.0;
    PS_CHECK_EQ_INT(ps_run_state_control(&rs, &c), PS_OK);
    PS_CHECK_NEAR(rs.cmd.effort, 0.4, 1e-15);
    PS_CHECK_NEAR(rs.cmd.target_cadence_rpm, 85.0, 0.0);
    PS_CHECK_EQ_INT(rs.model, PS_MODEL_ERGOMETER);
    PS_CHECK_EQ_INT(rs.table, PS_RIDER_BUILTIN);
    PS_CHECK_EQ_INT(rs.state, PS_RUN_RUNNING);
    /* an unavailable table refuses the whole frame */
    c = ctl(PS_CAN_CONTROL_COMMAND_RESET_CHOICE, PS_MODEL_TRACK, PS_RIDER_FILE, 10);
    PS_CHECK_EQ_INT(ps_run_state_control(&rs, &c), PS_ERR_UNKNOWN);
    PS_CHECK_NEAR(rs.cmd.effort, 0.4, 1e-15);
    PS_CHECK_EQ_INT((long long)rs.refused, 1);
    c = ctl(PS_CAN_CONTROL_COMMAND_NONE_CHOICE, 7, PS_RIDER_BUILTIN, 10);
    PS_CHECK_EQ_INT(ps_run_state_control(&rs, &c), PS_ERR_ARG);
    PS_CHECK_EQ_INT((long long)rs.refused, 2);
    /* a table index one past the sources (the API takes any number) */
    c = ctl(PS_CAN_CONTROL_COMMAND_NONE_CHOICE, PS_MODEL_TRACK, PS_RIDER_N_SOURCES, 10);
    PS_CHECK_EQ_INT(ps_run_state_control(&rs, &c), PS_ERR_UNKNOWN);
    PS_CHECK_EQ_INT((long long)rs.refused, 3);
    /* RESET takes the remembered model and table */
    c = ctl(PS_CAN_CONTROL_COMMAND_RESET_CHOICE, PS_MODEL_TRACK, PS_RIDER_PASSIVE, 40);
    PS_CHECK_EQ_INT(ps_run_state_control(&rs, &c), PS_OK);
    PS_CHECK_EQ_INT(rs.model, PS_MODEL_TRACK);
    PS_CHECK_EQ_INT(rs.table, PS_RIDER_PASSIVE);
    PS_CHECK_EQ_INT(rs.state, PS_RUN_IDLE);
    /* START from IDLE with another model re-initialises first */
    c = ctl(PS_CAN_CONTROL_COMMAND_START_CHOICE, PS_MODEL_ERGOMETER, PS_RIDER_BUILTIN, 100);
    PS_CHECK_EQ_INT(ps_run_state_control(&rs, &c), PS_OK);
    PS_CHECK_EQ_INT(rs.model, PS_MODEL_ERGOMETER);
    PS_CHECK_EQ_INT(rs.table, PS_RIDER_BUILTIN);
    PS_CHECK_EQ_INT(rs.state, PS_RUN_RUNNING);
    run(10);
    PS_CHECK_EQ_INT((long long)rs.out.step, 10);
    /* ... and so does one with another table (the model unchanged) */
    c = ctl(PS_CAN_CONTROL_COMMAND_RESET_CHOICE, PS_MODEL_ERGOMETER, PS_RIDER_BUILTIN, 100);
    PS_CHECK_EQ_INT(ps_run_state_control(&rs, &c), PS_OK);
    PS_CHECK_EQ_INT((long long)rs.inits, 4);
    c = ctl(PS_CAN_CONTROL_COMMAND_START_CHOICE, PS_MODEL_ERGOMETER, PS_RIDER_PASSIVE, 100);
    PS_CHECK_EQ_INT(ps_run_state_control(&rs, &c), PS_OK);
    PS_CHECK_EQ_INT(rs.table, PS_RIDER_PASSIVE);
    PS_CHECK_EQ_INT((long long)rs.inits, 5);
    PS_CHECK_EQ_INT(rs.state, PS_RUN_RUNNING);
}

static void effort_scales_the_rider(void)
{
    ps_can_control_phys c;
    double w_full, w_half, w_none;
    PS_CHECK_EQ_INT(setup(1, PS_RIDER_BUILTIN), PS_OK);
    run(300);
    w_full = rs.out.work_in_J;
    PS_CHECK_EQ_INT(setup(1, PS_RIDER_BUILTIN), PS_OK);
    c = ctl(PS_CAN_CONTROL_COMMAND_NONE_CHOICE, 0, 0, 50);
    (void)ps_run_state_control(&rs, &c);
    run(300);
    w_half = rs.out.work_in_J;
    PS_CHECK_EQ_INT(setup(1, PS_RIDER_PASSIVE), PS_OK);
    run(300);
    w_none = rs.out.work_in_J;
    PS_INFO("work in the first 0.3 s: effort 100 %% %.2f J, 50 %% %.2f J, passive %.4f J", w_full,
            w_half, w_none);
    PS_CHECK(w_full > w_half && w_half > 0.0);
    PS_CHECK(w_none < 0.05 * w_half);
}

/* A rider source that fails makes the state FAULT; only RESET leaves it. */
static int bad_fill(void *ctx, const ps_rider_cmd *cmd, const ps_outputs *now, ps_inputs *in)
{
    (void)ctx;
    (void)cmd;
    (void)now;
    in->u[0] = 2.0; /* outside [0, 1]: the simulator refuses the step */
    return PS_OK;
}

static void fault_until_reset(void)
{
    ps_can_control_phys c;
    uint64_t step;
    PS_CHECK_EQ_INT(setup(1, PS_RIDER_BUILTIN), PS_OK);
    run(20);
    step = rs.out.step;
    rs.sources[PS_RIDER_BUILTIN].fill = bad_fill;
    PS_CHECK(ps_run_state_period(&rs) < 0);
    PS_CHECK_EQ_INT(rs.state, PS_RUN_FAULT);
    PS_CHECK(rs.fault_code < 0);
    PS_CHECK_EQ_INT((long long)rs.fault_step, (long long)step + 1);
    PS_CHECK_EQ_INT((long long)rs.out.step, (long long)step); /* last good outputs kept */
    PS_CHECK((ps_run_state_fault_flags(&rs) & PS_CAN_STATUS_FAULT_FLAGS_SIM_FAULT_CHOICE) != 0);
    /* an invalid input is not a kinematic singularity */
    PS_CHECK(rs.fault_code != PS_ERR_SINGULAR);
    PS_CHECK_EQ_INT(ps_run_state_fault_flags(&rs) & PS_CAN_STATUS_FAULT_FLAGS_SINGULAR_CHOICE, 0);
    c = ctl(PS_CAN_CONTROL_COMMAND_START_CHOICE, 0, 0, 100);
    PS_CHECK_EQ_INT(ps_run_state_control(&rs, &c), PS_ERR_STATE);
    PS_CHECK_EQ_INT(rs.state, PS_RUN_FAULT);
    c.command = PS_CAN_CONTROL_COMMAND_RESET_CHOICE;
    PS_CHECK_EQ_INT(ps_run_state_control(&rs, &c), PS_OK);
    PS_CHECK_EQ_INT(rs.state, PS_RUN_IDLE);
    PS_CHECK_EQ_INT(ps_run_state_fault_flags(&rs), 0);
    PS_CHECK_EQ_INT(rs.fault_code, 0);
}

/* A parameter set while IDLE is taken by the next START (which
 * re-initialises for it), one set while STOPPED waits for the next
 * re-initialisation: a START from STOPPED resumes. */
static void parameters_at_the_next_init(void)
{
    ps_can_control_phys c;
    const ps_param_desc *d = ps_params_find("rider_mass_kg");
    PS_CHECK_EQ_INT(setup(0, PS_RIDER_BUILTIN), PS_OK);
    PS_CHECK_EQ_INT((long long)rs.inits, 1);
    PS_CHECK_EQ_INT(ps_run_state_set_param(&rs, d, 50.0), PS_OK);
    PS_CHECK_EQ_INT(ps_run_state_set_param(&rs, d, 1e6), PS_ERR_RANGE);
    PS_CHECK(rs.params.rider_mass_kg == 50.0);
    PS_CHECK(rs.sim.model.p.rider_mass_kg == 86.2); /* not yet */
    c = ctl(PS_CAN_CONTROL_COMMAND_START_CHOICE, PS_MODEL_ERGOMETER, PS_RIDER_BUILTIN, 100);
    PS_CHECK_EQ_INT(ps_run_state_control(&rs, &c), PS_OK);
    PS_CHECK_EQ_INT((long long)rs.inits, 2);
    PS_CHECK(rs.sim.model.p.rider_mass_kg == 50.0);
    PS_CHECK_EQ_INT(rs.params_pending, 0);
    run(5);
    c = ctl(PS_CAN_CONTROL_COMMAND_STOP_CHOICE, PS_MODEL_ERGOMETER, PS_RIDER_BUILTIN, 100);
    PS_CHECK_EQ_INT(ps_run_state_control(&rs, &c), PS_OK);
    PS_CHECK_EQ_INT(ps_run_state_set_param(&rs, d, 70.0), PS_OK);
    c = ctl(PS_CAN_CONTROL_COMMAND_START_CHOICE, PS_MODEL_ERGOMETER, PS_RIDER_BUILTIN, 100);
    PS_CHECK_EQ_INT(ps_run_state_control(&rs, &c), PS_OK);
    PS_CHECK_EQ_INT(rs.state, PS_RUN_RUNNING);
    PS_CHECK_EQ_INT((long long)rs.inits, 2); /* resumed */
    PS_CHECK_EQ_INT((long long)rs.out.step, 5);
    PS_CHECK(rs.sim.model.p.rider_mass_kg == 50.0);
    c = ctl(PS_CAN_CONTROL_COMMAND_RESET_CHOICE, PS_MODEL_ERGOMETER, PS_RIDER_BUILTIN, 100);
    PS_CHECK_EQ_INT(ps_run_state_control(&rs, &c), PS_OK);
    PS_CHECK(rs.sim.model.p.rider_mass_kg == 70.0);
    /* a START from IDLE with nothing new does not re-initialise */
    c = ctl(PS_CAN_CONTROL_COMMAND_START_CHOICE, PS_MODEL_ERGOMETER, PS_RIDER_BUILTIN, 100);
    PS_CHECK_EQ_INT(ps_run_state_control(&rs, &c), PS_OK);
    PS_CHECK_EQ_INT((long long)rs.inits, 3);
}

int main(void)
{
    PS_RUN(sources_available);
    PS_RUN(start_stop_reset);
    PS_RUN(settings_and_model_changes);
    PS_RUN(effort_scales_the_rider);
    PS_RUN(fault_until_reset);
    PS_RUN(parameters_at_the_next_init);
    return ps_test_summary("run_state");
}
