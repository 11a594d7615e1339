/*
 * run_state.h - the simulation side of `pedalsim run` (targets/linux): the
 * run state machine, the simulator instance and the rider source, with no
 * clock and no I/O (so it is tested on the host like the core).
 *
 * States (Status.State of hil/pedalsim.dbc)
 *   IDLE      initialised at t = 0, not integrating (after start-up with
 *             --idle, and after every RESET);
 *   RUNNING   one ps_run_state_period() = one simulator step (one step per
 *             tick keeps the CAN stream's accumulators integrating, see
 *             pedalsim/can_stream.h);
 *   STOPPED   holding the state, not integrating (STOP); START resumes;
 *   FAULT     a step failed (singular, non-finite, invalid input): the
 *             outputs stay those of the last good step; only RESET leaves it.
 *
 * Control commands (Control frame, or the command line at start-up)
 *   NONE   apply EffortLevel and TargetCadence (at once), remember Model
 *          and Table for the next RESET / START from IDLE;
 *   START  IDLE -> RUNNING (re-initialising first when Model or Table
 *          changed, or parameters were set: ps_run_state_set_param),
 *          STOPPED -> RUNNING (resumes; parameters set meanwhile wait for
 *          the next re-initialisation); ignored while RUNNING;
 *          refused in FAULT;
 *   STOP   RUNNING -> STOPPED; ignored otherwise;
 *   RESET  any state -> re-initialise with the remembered Model and Table
 *          -> IDLE (the step counter restarts at 0).
 *   A Table naming a rider source this build does not have, or a Model
 *   value beyond the model kinds, is refused (the whole frame is, counted
 *   in `refused`). A re-initialisation that fails (a RESET, or a START from
 *   IDLE with a new Model or Table, for a model the simulator cannot
 *   initialise with these parameters) is not a refusal: the simulator is
 *   gone, so the state is FAULT with the init's error in fault_code (model
 *   and table keep the old values) until a RESET succeeds.
 *
 * Memory and time
 *   ps_run_state is large (it holds ps_sim, several kB): allocate it once
 *   before the loop. ps_run_state_period costs one ps_sim_step call plus
 *   the rider source; no allocation.
 */
#ifndef PS_RUN_STATE_H
#define PS_RUN_STATE_H

#include <stdint.h>

#include "pedalsim/can_db.h"
#include "pedalsim/params.h"
#include "pedalsim/sim.h"
#include "rider_source.h"

struct ps_run_trainer; /* run_trainer.h */

#define PS_RUN_IDLE PS_CAN_STATUS_STATE_IDLE_CHOICE
#define PS_RUN_RUNNING PS_CAN_STATUS_STATE_RUNNING_CHOICE
#define PS_RUN_STOPPED PS_CAN_STATUS_STATE_STOPPED_CHOICE
#define PS_RUN_FAULT PS_CAN_STATUS_STATE_FAULT_CHOICE

typedef struct {
    ps_params params;           /* taken at the next (re-)initialisation       */
    int params_pending;         /* set since the last one (START from IDLE
                                   re-initialises then)                       */
    ps_sim sim;
    ps_inputs in;
    ps_outputs out;             /* outputs of the last good step (or t = 0)    */
    double dt_s;                /* simulator step = loop period                */
    int rk_method;
    ps_model_kind model;        /* model being simulated                       */
    ps_model_kind next_model;   /* taken at the next RESET / START from IDLE   */
    int table;                  /* PS_RIDER_* source in use                    */
    int next_table;
    ps_rider_cmd cmd;
    int state;                  /* PS_RUN_*                                    */
    int fault_code;             /* PS_ERR_* of the failed step / init, 0 = none */
    uint64_t fault_step;        /* step number of the failure                  */
    uint64_t starts, stops, resets, refused; /* commands applied / refused    */
    uint64_t steps_total;       /* simulator steps since start-up (all runs)   */
    uint64_t inits;             /* successful (re-)initialisations of sim      */
    ps_rider_source sources[PS_RIDER_N_SOURCES];
    int available[PS_RIDER_N_SOURCES];
    struct ps_run_trainer *trainer; /* trainer plant (run_trainer.h) or NULL: set
                                   after init; reset at every re-initialisation,
                                   gives the brake torque of every step      */
} ps_run_state;

/* Initialises with parameters p (copied), model, table, the rider command,
 * the simulator step dt_s and the RK method, in state
 * IDLE, or RUNNING when start is non-zero. sources/available describe the
 * rider sources (rider_source.h). Returns PS_OK or the ps_sim_init /
 * source error (with the state FAULT), PS_ERR_UNKNOWN for an unavailable
 * table. */
int ps_run_state_init(ps_run_state *rs, const ps_params *p, ps_model_kind model, int table,
                      const ps_rider_cmd *cmd, double dt_s, int rk_method,
                      const ps_rider_source sources[PS_RIDER_N_SOURCES],
                      const int available[PS_RIDER_N_SOURCES], int start);

/* Applies one accepted Control frame's decoded values. Returns PS_OK when
 * applied (or a no-op for the state), PS_ERR_UNKNOWN (table not available),
 * PS_ERR_ARG (model value undefined), PS_ERR_STATE (START in FAULT), or the
 * re-initialisation error of a RESET / START (state FAULT). */
int ps_run_state_control(ps_run_state *rs, const ps_can_control_phys *c);

/* Sets parameter d (a ps_params_desc_at entry) to v for the next
 * re-initialisation: a RESET, or a START from IDLE. Returns PS_OK, or the
 * ps_params_set error (nothing changed). */
int ps_run_state_set_param(ps_run_state *rs, const ps_param_desc *d, double v);

/* One loop period: when RUNNING, one step of the rider source, the trainer
 * plant (when rs->trainer is set) and the simulator; otherwise nothing. Returns PS_OK, or the failing error
 * (state FAULT, out keeps the last good step). */
int ps_run_state_period(ps_run_state *rs);

/* Status.FaultFlags bits that belong to the simulation (SIM_FAULT,
 * SINGULAR) for the current state. */
uint16_t ps_run_state_fault_flags(const ps_run_state *rs);

#endif /* PS_RUN_STATE_H */
