/*
 * pedalsim/scenario.h - one complete, deterministic run of the simulator:
 * N steps of model M driven by excitation source X, producing the CAN
 * frames of every step (pedalsim/can_stream.h) and a summary.
 *
 * What it is for
 *   The replay that every target must compute identically: the bare-metal
 *   Cortex-M7 image and its host twin run this same code and print its
 *   frames and summary, which tests/test-cortex-m7.sh compares byte for
 *   byte. Default: the 6-s seated start of the track model from rest at a
 *   75-degree crank angle (ps_params defaults), RK4 at 1 kHz, 6000 steps.
 *
 * Excitation sources
 *   PS_SCENARIO_EXC_BUILTIN  the crank-angle-phased built-in pattern
 *                            (pedalsim/excitation.h) at the crank angle at
 *                            the start of each step, scaled by effort.
 *   PS_SCENARIO_EXC_TABLE    an optimal table (pedalsim/table.h): its time
 *                            table step by step, then its crank-angle x
 *                            cadence map (ps_table_player), scaled by effort.
 *                            cfg.table / cfg.map, or the built-in ones
 *                            (ps_table_builtin) when both are NULL.
 *   The default is TABLE when the build has a built-in time table for the
 *   model, else BUILTIN (ps_scenario_config_default), so the replay uses the
 *   optimal table as soon as src/table_builtin.c carries one.
 *
 * Tables are made for one model, parameter set, step and method: init
 * refuses (PS_ERR_MISMATCH) a time table whose model, dt or RK method
 * differ from the configuration's, or whose parameter hash differs from
 * the parameters' with the table's initial foot angles set (which init
 * copies into the parameters, as pedalsim/table.h prescribes).
 *
 * Who calls it when
 *   ps_scenario_config_default(), adjust, ps_scenario_init(), then
 *   ps_scenario_step() until it returns PS_ERR_STATE (all steps done) or
 *   another error (the simulator failed: see summary.status/fail_step);
 *   ps_scenario_summary_get() at any time. An init refused for its
 *   arguments (PS_ERR_ARG, the ranges it checks itself) leaves the instance
 *   as it was; one that fails later (a table, the simulator or the CAN
 *   transmitter refusing) leaves it stopped (ps_scenario_step returns
 *   PS_ERR_STATE), its summary zero but for status. One thread; instances
 *   are independent.
 *
 * Memory and time
 *   ps_scenario is caller-owned and holds the simulator instance, the
 *   parameters, the CAN transmitter and the running summary (about
 *   sizeof(ps_sim) + 2 kB); no heap, no statics. A step costs one
 *   ps_sim_step (4 model evaluations with RK4), the excitation pattern
 *   (12 ps_cos) and the packing of the frames due.
 *
 * Determinism
 *   Everything is IEEE double arithmetic of the core, in a fixed order, with
 *   no clock: the same configuration gives the same frames and summary bits
 *   on every target. Frame times are step * step_period_us.
 */
#ifndef PEDALSIM_SCENARIO_H
#define PEDALSIM_SCENARIO_H

#include <stddef.h>
#include <stdint.h>

#include "pedalsim/can.h"
#include "pedalsim/can_stream.h"
#include "pedalsim/params.h"
#include "pedalsim/sim.h"
#include "pedalsim/table.h"

typedef enum {
    PS_SCENARIO_EXC_BUILTIN = 0, /* pedalsim/excitation.h pattern    */
    PS_SCENARIO_EXC_TABLE = 1,   /* optimal table (pedalsim/table.h) */
    PS_SCENARIO_N_EXC = 2
} ps_scenario_source;

typedef struct {
    ps_model_kind model;     /* default PS_MODEL_TRACK                           */
    int rk_method;           /* ps_rk_method, default PS_RK_RK4                  */
    uint32_t step_period_us; /* step dt in us, 1 .. 20000 (sim.h's dt range);
                                default 1000 (1 kHz); also the CAN tick, so it
                                must divide the cycle time of every message
                                can.msg_mask sends (all of them by default: a
                                divisor of 2000 us), else PS_ERR_RANGE; a time
                                table (TABLE source) needs its own dt         */
    uint64_t n_steps;        /* steps to run, >= 1; default 6000 (6 s at 1 kHz)  */
    ps_scenario_source source; /* default: TABLE with a built-in table, else BUILTIN */
    double effort;           /* excitation scale, 0 .. 1; default 1             */
    const ps_table *table;   /* TABLE source: time table and/or map; both NULL  */
    const ps_table_map *map; /* = the built-in ones (default NULL, NULL)        */
    ps_can_tx_config can;    /* frame schedule; its step_period_us is set from
                                step_period_us by ps_scenario_init               */
} ps_scenario_config;

/* Running figures of a run (all SI unless the name says otherwise). */
typedef struct {
    int status;                 /* PS_OK, or the simulator's error code (after a
                                   failed ps_scenario_init: its error, the rest 0) */
    uint64_t fail_step;         /* 1-based step that failed (0 = none)           */
    uint64_t steps;             /* steps done                                    */
    double t_s;                 /* simulation time reached                       */
    double distance_m;          /* ps_outputs.distance_m at the end              */
    double speed_m_s;           /* final speed                                   */
    double cadence_rpm;         /* final cadence                                 */
    double crank_revs;          /* crank revolutions since t = 0                 */
    double peak_power_W;        /* max crank power over the steps                */
    double t_peak_power_s;      /* when it occurred                              */
    double mean_power_W;        /* crank work / t (trapezoid over the steps)     */
    double peak_cadence_rpm;
    double peak_torque_Nm;      /* max total crank torque                        */
    double t_100rpm_s;          /* first time cadence >= 100 rpm, -1 if never    */
    double work_crank_J;        /* crank work (trapezoid of crank power)         */
    double work_in_J;           /* ps_outputs.work_in_J at the end               */
    double work_loss_J;         /* ps_outputs.work_loss_J at the end             */
    double energy_residual_J;   /* ps_outputs.energy_residual_J at the end       */
    double max_drift_m;         /* max constraint_drift_m over the steps         */
    uint64_t frames;            /* CAN frames produced                           */
    uint64_t saturations;       /* CAN signal values saturated                   */
} ps_scenario_summary;

typedef struct {
    ps_scenario_config cfg;
    ps_params params;
    ps_sim sim;
    ps_can_tx tx;
    ps_can_status status;
    ps_inputs in;
    ps_scenario_summary sum;
    ps_table_player player;     /* TABLE source                                  */
    double prev_power_W;        /* crank power of the previous step (trapezoid) */
    int running;
} ps_scenario;

/* The defaults above. Cannot fail (NULL ignored). */
void ps_scenario_config_default(ps_scenario_config *cfg);

/* Checks cfg, copies p (NULL = ps_params_default), initialises the
 * simulator (ps_sim_init) and the CAN transmitter (ps_can_tx_init).
 * Returns PS_OK; PS_ERR_ARG (NULL s or cfg, unknown source, model or RK
 * method);
 * PS_ERR_RANGE (n_steps 0, step period, effort outside 0..1 or not finite,
 * what ps_sim_init / ps_can_tx_init / ps_table_check reject); PS_ERR_STATE
 * (TABLE source without any table: none given, none built in);
 * PS_ERR_MISMATCH (a table made for another model, dt, method or
 * parameter set); or ps_sim_init's error. */
int ps_scenario_init(ps_scenario *s, const ps_scenario_config *cfg, const ps_params *p);

/* One step: the excitations (source above) from the state at the start of
 * the step, ps_sim_step, then the frames due (frames[0..*n_frames-1];
 * capacity must be >= PS_CAN_TX_MAX_FRAMES). Returns PS_OK; PS_ERR_STATE
 * when the run is complete or stopped (nothing done, *n_frames = 0);
 * PS_ERR_ARG for NULL pointers or a small capacity; PS_ERR_RANGE when a
 * time table without a map ends before n_steps; or the simulator's error
 * for a failed step (the run stops; summary.status / fail_step record it). */
int ps_scenario_step(ps_scenario *s, ps_can_frame *frames, size_t capacity, size_t *n_frames);

/* Time of the frames of the last step: step * step_period_us. */
uint64_t ps_scenario_time_us(const ps_scenario *s);

/* The outputs of the last step. */
const ps_outputs *ps_scenario_outputs(const ps_scenario *s);

/* Copy of the running summary. */
void ps_scenario_summary_get(const ps_scenario *s, ps_scenario_summary *out);

#endif /* PEDALSIM_SCENARIO_H */
