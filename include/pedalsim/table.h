/*
 * pedalsim/table.h - optimal excitation tables: replay by time step, and the
 * crank-angle x cadence map.
 *
 * What it is
 *   `pedalsim optimize` finds the excitations of the 12 torque generators
 *   that carry the rider furthest in a given time (a predictive optimal
 *   control solution). Its result is kept in two forms:
 *
 *   ps_table      the time-indexed table: the excitations u[12] applied over
 *                 each simulation step k (from t = k dt to (k + 1) dt) of the
 *                 optimisation, for the model, parameter set, step and
 *                 integrator it was computed with. Replaying it through
 *                 ps_sim_step on the same model, parameters and dt gives the
 *                 optimiser's trajectory bit for bit.
 *   ps_table_map  the same excitations as a function of the right crank
 *                 angle and the cadence, both legs (all 12 generators per
 *                 cell), on a regular grid (e.g. 5 degrees x 5 rpm): a
 *                 feedback form that can drive the rider when the load
 *                 differs from the optimisation's (a trainer, a heavier
 *                 gear), or beyond the end of the time table.
 *
 *   The host tool stores tables as CSV files (targets/linux/table_io.h,
 *   format there; README "Tables" describes it); `pedalsim table2c` turns table files
 *   into src/table_builtin.c, the built-in tables compiled into the core
 *   (ps_table_builtin below), so the embedded targets and `make run` need no
 *   file.
 *
 * Excitation resolution
 *   Tables store excitations as 16-bit integers q in [0, 32768] meaning
 *   u = q / 32768 (PS_TABLE_U_SCALE, a power of two, so the conversion is
 *   exact on every target). The optimiser rounds its excitations to this
 *   resolution (3.05e-5) before simulating, so the stored values are the
 *   ones it used.
 *
 * The map and how it is filled (ps_table_map_build)
 *   Grid: n_angle columns at right crank angles j * 2 pi / n_angle (j = 0
 *   .. n_angle - 1, periodic) and n_cadence rows at cadences i * step_rpm
 *   (i = 0 .. n_cadence - 1). During a start-up the cadence rises with time,
 *   so the trajectory passes each crank angle once per revolution at an
 *   increasing cadence: a "crossing" of column j is a step k whose crank
 *   interval [min(theta_k, theta_k+1), max(theta_k, theta_k+1)) (the lower
 *   end included, the upper excluded, in either direction of rotation: a
 *   forward step includes theta_k, a backward one theta_k+1) contains an
 *   angle congruent to column j's (mod 2 pi), a fraction f of the way from
 *   theta_k to theta_k+1; it carries
 *   the excitations and the cadence interpolated at that point,
 *   (1 - f) u_k + f u_k+1 (u_k alone in the last step) and (1 - f) c_k +
 *   f c_k+1. Cell (i, j) is then (rounded to the nearest q)
 *     - between the cadences of two crossings that are consecutive in time
 *       (the first such pair, rising or falling): u interpolated linearly
 *       in cadence between them;
 *     - below every crossing's cadence: the lowest-cadence crossing's u
 *       (the start-up's first pass);
 *     - above every crossing's cadence: the highest-cadence crossing's u
 *       (the fastest revolution's pattern is held at higher cadences).
 *   So inside the cadence range the trajectory covers, the map reproduces
 *   the optimal pattern of that cadence; outside it, the nearest cadence
 *   the optimiser visited. A trajectory that does not complete one full
 *   revolution leaves columns without crossings: PS_ERR_RANGE.
 *
 * Lookup (ps_table_map_u)
 *   Bilinear in (angle, cadence): periodic in the angle, cadence clamped to
 *   [0, (n_cadence - 1) * step]; the result is a convex combination of
 *   stored values, so it is always in [0, 1].
 *
 * Parameter hash (ps_table_params_hash)
 *   64-bit FNV-1a (Fowler, Noll, Vo) over every parameter that acts on the
 *   table's model (ps_params_acts_on, params.h) but those of the built-in
 *   excitation pattern (ps_params_is_pattern: a policy, not the rider or
 *   the bicycle; a replay does not read them), in params.h order: its
 *   name, a zero byte, and the 8 bytes of its IEEE double value, least
 *   significant byte first (-0 hashed as +0: the two are the same
 *   parameter value). The same parameter values give the same hash on
 *   every target; any changed value of such a parameter, or any added or
 *   renamed one, changes it; the parameters of the other models (say the
 *   ergometer's flywheel for a track table) do not enter it. (It
 *   fingerprints the parameters, not the model's code.) The initial foot
 *   angles are part of the parameters: a table records the ones it was
 *   optimised with, and a replay sets them from the table before hashing.
 *
 * Memory and time
 *   Both structs are views: the caller (or the generated built-in source)
 *   owns the arrays, which are only read. ps_table_u is O(1); ps_table_map_u
 *   O(12); ps_table_map_build O(n_angle * n_cadence * n_steps) with no
 *   scratch memory (about 0.1 s on a desktop for 72 x 31 x 6000). No heap,
 *   no statics besides the const built-in tables.
 *
 * Who calls it when
 *   Replay front ends (`pedalsim sim --table`, `pedalsim run`, the
 *   Cortex-M7 image): once per step, before ps_sim_step. Reentrant.
 */
#ifndef PEDALSIM_TABLE_H
#define PEDALSIM_TABLE_H

#include <stddef.h>
#include <stdint.h>

#include "pedalsim/params.h"
#include "pedalsim/sim.h"

#define PS_TABLE_U_SCALE 32768.0
#define PS_TABLE_U_QMAX 32768u

/* Limits a table may have (checked by ps_table_check). */
#define PS_TABLE_MAX_STEPS 10000000u
#define PS_TABLE_MAX_ANGLE 3600u
#define PS_TABLE_MAX_CADENCE 1000u
/* Largest |crank angle| a trajectory given to ps_table_map_build may hold
 * (1e9 rad: 1.6e8 revolutions; 2 pi m stays exact to 1e-7 rad). */
#define PS_TABLE_MAX_CRANK_RAD 1e9
/* Largest |cadence| a trajectory given to ps_table_map_build may hold
 * (1e6 rpm, above the largest grid row, 999 x 1000 rpm): keeps every
 * interpolated cadence and weight finite. */
#define PS_TABLE_MAX_TRAJ_RPM 1e6

typedef struct {
    ps_model_kind model;
    uint64_t param_hash;     /* ps_table_params_hash of its parameters       */
    double dt_s;             /* simulation step                              */
    int rk_method;           /* ps_rk_method used                            */
    uint32_t n_steps;        /* rows; covers t = 0 .. n_steps * dt           */
    double foot_r_rad;       /* initial absolute sole angles it was made with */
    double foot_l_rad;
    double distance_m;       /* the objective reached at n_steps * dt        */
    const uint16_t *u_q;     /* n_steps x PS_N_GEN, row k = step k            */
} ps_table;

typedef struct {
    uint32_t n_angle;        /* columns over one revolution (72 = 5 deg)     */
    uint32_t n_cadence;      /* rows, cadence 0, step, 2 step, ...           */
    double cadence_step_rpm;
    const uint16_t *u_q;     /* n_cadence x n_angle x PS_N_GEN,
                                index (i * n_angle + j) * PS_N_GEN + g        */
} ps_table_map;

/* Checks a table's fields: model kind, dt in [1e-6, 0.02], rk method,
 * 1 <= n_steps <= PS_TABLE_MAX_STEPS, finite values, u_q not NULL, every
 * q <= PS_TABLE_U_QMAX. PS_OK, PS_ERR_ARG (NULL), PS_ERR_RANGE,
 * PS_ERR_NONFINITE. O(n_steps). */
int ps_table_check(const ps_table *t);

/* Excitations of step `step` (0-based): u[g] = q / PS_TABLE_U_SCALE.
 * PS_OK; PS_ERR_RANGE when step >= n_steps (u untouched); PS_ERR_ARG. */
int ps_table_u(const ps_table *t, uint64_t step, double u[PS_N_GEN]);

/* Checks a map: 2 <= n_angle <= PS_TABLE_MAX_ANGLE, 1 <= n_cadence <=
 * PS_TABLE_MAX_CADENCE, step in (0, 1000] rpm, q <= PS_TABLE_U_QMAX. */
int ps_table_map_check(const ps_table_map *m);

/* Map lookup at right crank angle crank_rad and cadence_rpm (clamped to
 * the grid; NaN reads as 0). Every finite angle is taken mod 2 pi: within
 * +-PS_TABLE_MAX_CRANK_RAD as crank - 2 pi floor(crank / 2 pi) (error
 * < 1e-7 rad), beyond it exactly (ps_fmod by the double nearest 2 pi, at
 * most ~1000 shift-subtract steps for the largest doubles); a non-finite
 * angle reads as 0 (column 0). Cannot fail for a map that passes
 * ps_table_map_check. */
void ps_table_map_u(const ps_table_map *m, double crank_rad, double cadence_rpm,
                    double u[PS_N_GEN]);

/* Fills out_q[n_cadence * n_angle * PS_N_GEN] from a trajectory (rule in
 * the header comment): crank_rad[k] and cadence_rpm[k] for k = 0 ..
 * n_steps are the state at the start of step k (index n_steps: the end),
 * u_q[k * PS_N_GEN + g] the step's excitations. The map's n_angle,
 * n_cadence and cadence_step_rpm are taken from *m (its u_q is ignored).
 * PS_OK; PS_ERR_ARG; PS_ERR_RANGE (n_steps beyond PS_TABLE_MAX_STEPS,
 * bad grid, a column never crossed, a crank angle beyond
 * +-PS_TABLE_MAX_CRANK_RAD, a cadence beyond +-PS_TABLE_MAX_TRAJ_RPM, or a
 * step that turns the crank by more than one revolution: refused before
 * out_q is written; a column never crossed
 * leaves out_q partly written); PS_ERR_NONFINITE (a non-finite crank
 * angle or cadence). Its time is bounded by the data whatever the values
 * (at most 2 crossings per step and column). */
int ps_table_map_build(const ps_table_map *m, const double *crank_rad, const double *cadence_rpm,
                       const uint16_t *u_q, uint32_t n_steps, uint16_t *out_q);

/* FNV-1a hash of the parameters of *p that act on the model of kind
 * `model` (rule in the header comment). */
uint64_t ps_table_params_hash(const ps_params *p, ps_model_kind model);

/* A replay source: the time table while step < n_steps, then (if map is
 * not NULL) the map at the current crank angle and cadence; with
 * time == NULL the map from the start. */
typedef struct {
    const ps_table *time;
    const ps_table_map *map;
} ps_table_player;

/* Excitations for the step after `now` (now = ps_sim_outputs: now->step is
 * the step about to be taken, now->crank_angle_rad and cadence_rpm the
 * current state). PS_OK, PS_ERR_RANGE (past the time table, no map),
 * PS_ERR_ARG. Called every step, it does not re-check the tables: give it
 * ones that passed ps_table_check and ps_table_map_check (as
 * ps_scenario_init and the loaders do). */
int ps_table_player_u(const ps_table_player *pl, const ps_outputs *now, double u[PS_N_GEN]);

/* The built-in tables (generated src/table_builtin.c): NULL when the build
 * has none for that model kind. */
const ps_table *ps_table_builtin(ps_model_kind model);
const ps_table_map *ps_table_builtin_map(ps_model_kind model);

#endif /* PEDALSIM_TABLE_H */
