/*
 * optimize_eval.h - one candidate of `pedalsim optimize`: simulate the 6-s
 * start-up under an excitation policy and score it (targets/linux).
 *
 * The problem
 *   From rest (crank at init_crank_angle_rad, zero activations; the initial
 *   foot angles come from the policy), simulate duration_s with the
 *   policy's excitations and maximise the distance at the end (track: the
 *   bike's; ergometer/trainer: the crank-equivalent distance, model.h
 *   "Virtual speed"). Joint angles must stay within physiological bounds
 *   (ps_opt_joint_bounds): with e(t) the excess of a joint beyond its
 *   bound (rad, 0 inside), summed over the 6 joints, the violations are
 *   V1 = integral of e dt (rad s) and V2 = integral of e^2 dt (rad^2 s), and
 *   the score is
 *       J = distance_m - penalty1_m * V1 - penalty_m * V2   (to maximise).
 *   The linear term is an exact penalty (with a weight above the bound's
 *   Lagrange multiplier the optimum sits on the bound, not beyond it); the
 *   quadratic one keeps large excursions expensive early in a search.
 *   The two penalty terms together, P, count as they are up to
 *   PS_OPT_PENALTY_SOFT_M; beyond it they count as
 *   S + (C - S) (1 - exp(-(P - S) / (C - S))), S = PS_OPT_PENALTY_SOFT_M,
 *   C = PS_OPT_PENALTY_CAP_M: still rising with P (a run further past its
 *   bounds still ranks lower, until the tail rounds to C near P = 2e6 m),
 *   never above C (ps_opt_penalty_m).
 *   A simulation that fails (singular leg, non-finite state) scores its
 *   distance at the failure, counted within +-PS_OPT_FAIL_DISTANCE_M (NaN
 *   as -PS_OPT_FAIL_DISTANCE_M; the failing step's state can be anything:
 *   at --dt 0.02 blow-ups scored 1.8e32 m and the search climbed them),
 *   minus fail_penalty_m and the penalties (not capped; ps_opt_fail_score).
 *   A valid run's distance is within PS_OPT_MAX_SPEED_M_S * duration_s of
 *   0, so with the default fail_penalty_m (1e6 m) the score of every valid
 *   run of up to 14 000 s is above that of every failed one, however far
 *   past its bounds (with a failure penalty of 1000 m a valid run more
 *   than about 1000 m of penalty past its bounds ranked below the
 *   failures, and a search could end on a failed run). What CMA-ES ranks
 *   adds its own box penalty (optimize_stage.c), a few metres for the
 *   candidates of a search in the unit box. One whose energy balance is broken
 *   (|E - E0 - W_in + W_loss| above 2 % of the work done, at least 2 J,
 *   checked every PS_OPT_ENERGY_EVERY steps and at the end; the run stops
 *   at the first breach) scores -fail_penalty_m: a numerically unstable
 *   trajectory at a coarse search dt must not be mistaken for a fast one
 *   (the search would
 *   exploit it). Sound trajectories stay below 0.2 % at the search's 2.5 ms
 *   (track, 6 s) and near 1e-7 at 1 ms; the balance breaks (several J per
 *   ms) when a candidate pitches the track bike onto its front wheel (rear
 *   tyre unloaded, slip at its clamp), which a rider would not survive
 *   either. A run whose speed exceeds PS_OPT_MAX_SPEED_M_S or whose cadence
 *   exceeds PS_OPT_MAX_CADENCE_RPM stops as a failing simulation does and
 *   is scored like one (fail_code PS_ERR_RANGE; a blow-up can keep its
 *   energy books balanced).
 *
 * Memory and time
 *   A ps_sim, its outputs and a ps_params on the stack (about 7.4 kB);
 *   one evaluation is
 *   duration_s / dt_s steps (about 0.03 s for 6 s of the track model at 1 ms
 *   on this project's 2-core reference machine: 0.029 s measured, built-in
 *   windows, machine idle). Reentrant: evaluations of
 *   different candidates may run in parallel threads.
 */
#ifndef PS_OPTIMIZE_EVAL_H
#define PS_OPTIMIZE_EVAL_H

#include <stddef.h>
#include <stdint.h>

#include "optimize_policy.h"
#include "pedalsim/sim.h"

#define PS_OPT_MAX_SPEED_M_S 60.0
/* Steps between energy-balance checks (a power of 2). */
#define PS_OPT_ENERGY_EVERY 64u
#define PS_OPT_MAX_CADENCE_RPM 600.0
/* The bound penalties of a valid run count as they are up to SOFT, then
 * rise ever more slowly towards CAP; of a failed run's distance at most
 * FAIL_DISTANCE counts (m; see the score above). */
#define PS_OPT_PENALTY_SOFT_M 5e4
#define PS_OPT_PENALTY_CAP_M 1e5
#define PS_OPT_FAIL_DISTANCE_M 1000.0

typedef struct {
    ps_params base;          /* parameters (foot angles replaced by the policy's) */
    ps_model_kind model;
    double dt_s;
    int rk_method;
    uint32_t n_steps;        /* duration / dt                                   */
    double joint_lo_rad[PS_N_JOINT_PER_SIDE], joint_hi_rad[PS_N_JOINT_PER_SIDE];
    double penalty1_m;       /* metres per rad s of violation (V1)              */
    double penalty_m;        /* metres per rad^2 s of violation (V2)            */
    double fail_penalty_m;
    int quantize_u;          /* round the excitations to the table resolution
                                (the final trajectory of a table)          */
} ps_opt_problem;

typedef struct {
    double score;            /* J (higher is better)                             */
    double distance_m;
    double violation1;       /* V1, integral of the excess, rad s               */
    double violation;        /* V2, integral of the squared excess, rad^2 s     */
    double max_excess_rad;   /* largest excess of any joint beyond its bound    */
    int fail_code;           /* PS_OK, the simulator's error (ps_sim_init's
                                for an unusable start), or PS_ERR_RANGE for
                                a broken energy balance or the speed /
                                cadence limit                            */
    double energy_residual_J;/* at the end                                   */
    uint64_t fail_step;
    double end_crank_rad;    /* crank angle and rate at the run's last state */
    double end_rate_rad_s;   /* (a failed run: at the failing step)         */
} ps_opt_result;

/* Optional per-step record of an evaluation, arrays of n_steps + 1 rows
 * (row k = the state at the start of step k, row n_steps = the end);
 * u_q has n_steps rows of PS_N_GEN. Any pointer may be NULL. */
typedef struct {
    uint16_t *u_q;
    double *act;             /* PS_N_GEN per row      */
    double *torque_Nm;       /* PS_N_JOINT per row    */
    double *joint_rad;       /* PS_N_JOINT per row    */
    double *crank_rad;
    double *cadence_rpm;
    double *crank_torque_Nm;
    double *power_W;
    double *distance_m;
} ps_opt_trace;

/* Fills *pb with the defaults for `model`: parameters p, dt, RK4,
 * n_steps = round(duration_s / dt_s), the physiological bounds, penalties
 * 1000 m per rad s and 2000 m per rad^2 s, failure penalty 1e6 m. */
void ps_opt_problem_init(ps_opt_problem *pb, const ps_params *p, ps_model_kind model,
                         double dt_s, double duration_s);

/* The bound penalty that counts in a valid run's score for
 * p = penalty1_m * V1 + penalty_m * V2 >= 0: p below PS_OPT_PENALTY_SOFT_M,
 * then the rising tail towards PS_OPT_PENALTY_CAP_M (above). */
double ps_opt_penalty_m(double p);

/* What a failed result's fail_code means, for messages: PS_ERR_RANGE is
 * "energy balance broken or the speed / cadence limit passed" (the
 * evaluation's own checks), any other code ps_strerror's text. */
const char *ps_opt_fail_name(int fail_code);

/* The score of a failed simulation that reached distance_m with violations
 * v1, v2 (above): at most PS_OPT_FAIL_DISTANCE_M - pb->fail_penalty_m. */
double ps_opt_fail_score(const ps_opt_problem *pb, double distance_m, double v1, double v2);

/* Joint bounds (rad) of side-independent joint j: hip flexion, knee
 * flexion, ankle dorsiflexion (the defaults: see optimize_eval.c). */
void ps_opt_joint_bounds(double lo_rad[PS_N_JOINT_PER_SIDE], double hi_rad[PS_N_JOINT_PER_SIDE]);

/* Simulates policy pol on problem pb; trace may be NULL. Returns PS_OK, or
 * the ps_sim_init error for an unusable start (e.g. a foot angle that puts
 * the pedal out of reach: then r->score is -fail_penalty_m). A failure
 * during the run is not an error: it is scored (r->fail_code). */
int ps_opt_evaluate(const ps_opt_problem *pb, const ps_policy *pol, ps_opt_result *r,
                    const ps_opt_trace *trace);

/* The state of an evaluation before step k: the simulator, its outputs and
 * the violation sums so far. Resumed with a policy pol, it gives bit for
 * bit pol's full run (trajectory and score) whenever pol has the same foot
 * angles and gives the same excitations as the saved run at every step
 * before k (the windowed stage, optimize_stage.h, relies on this). */
typedef struct {
    ps_sim sim;
    ps_outputs o;
    uint32_t k;              /* the next step                                   */
    double viol, viol1;      /* sums of e^2 and of e over the steps before k    */
    double max_ex;           /* largest e so far                                */
} ps_opt_snapshot;

#define PS_OPT_NO_SNAPSHOT UINT32_MAX

/* The result of a run stopped at snapshot s (s->k steps): what
 * ps_opt_evaluate_from gives for pb with n_steps = s->k, without running
 * it again. */
void ps_opt_result_at(const ps_opt_problem *pb, const ps_opt_snapshot *s, ps_opt_result *r);

/* ps_opt_evaluate resumed and/or saving its state (ps_opt_evaluate is this
 * with both NULL). from == NULL starts at t = 0, else at from->k with
 * from's state (pb and pol's foot angles must be those it was saved with).
 * save != NULL: the caller sets save->k; the run stores its state before
 * step save->k there, or sets save->k = PS_OPT_NO_SNAPSHOT when it does
 * not get there (it failed earlier, or started later). r == NULL (save
 * given): only the snapshot is wanted, the run stops once it is taken;
 * without save that is PS_ERR_ARG. A trace records only the steps this
 * call runs. */
int ps_opt_evaluate_from(const ps_opt_problem *pb, const ps_policy *pol,
                         const ps_opt_snapshot *from, ps_opt_snapshot *save, ps_opt_result *r,
                         const ps_opt_trace *trace);

#endif /* PS_OPTIMIZE_EVAL_H */
