/*
 * pedalsim/sim.h - the simulator: initialize / step / terminate.
 *
 * What it does
 *   Integrates the seated start-up cyclist-bicycle model (model.h) with a
 *   fixed-step explicit Runge-Kutta method (rk.h). One ps_sim_step() advances
 *   the state by exactly one step dt from the inputs held constant over the
 *   step and fills the outputs at the end of the step.
 *
 * Memory and time
 *   ps_sim is a caller-owned struct of fixed size (no heap, no hidden
 *   statics; every RK stage buffer lives inside it): 5456 bytes on x86-64.
 *   A step costs the RK method's stage count in model evaluations (the
 *   end-of-step evaluation doubles as the next first stage; one more when
 *   the command torques or the brake change), one projection and one energy
 *   evaluation; RK4 on the track model ~4.8 us, ~4.7 kB of stack on x86-64
 *   (`make bench`). The cost does not depend on the inputs' values.
 *
 * Purity
 *   The step reads no clock and no device: the simulation time is
 *   step_count * dt. Identical inputs give identical outputs on every target
 *   (IEEE double, no FMA contraction, the core's own math library).
 *
 * Who calls it when
 *   ps_sim_init() once (or to restart), then ps_sim_step() once per period
 *   from one thread. Not reentrant on the same instance; separate instances
 *   are independent.
 *
 * Sign and angle conventions (the paper's, see README "Model"):
 *   crank angle: 0 = right crank at top dead centre, + in the pedalling
 *   direction; hip: flexion +, 0 = thigh in line with the 45-degree trunk;
 *   knee: flexion +, 0 = straight; ankle: dorsiflexion +, 0 = sole
 *   perpendicular to the shank. Joint torques (active, passive) are positive
 *   in the direction of the joint angle. Units are SI (rad, rad/s, N*m, W,
 *   m, m/s) except where a name says otherwise (_rpm).
 */
#ifndef PEDALSIM_SIM_H
#define PEDALSIM_SIM_H

#include <stddef.h>
#include <stdint.h>

/* Sides, joints and the 12 torque generators ------------------------------ */
#define PS_N_SIDE 2     /* 0 = right leg, 1 = left leg */
#define PS_SIDE_RIGHT 0
#define PS_SIDE_LEFT 1
#define PS_N_JOINT_PER_SIDE 3 /* hip, knee, ankle */
#define PS_JOINT_HIP 0
#define PS_JOINT_KNEE 1
#define PS_JOINT_ANKLE 2
#define PS_N_JOINT (PS_N_SIDE * PS_N_JOINT_PER_SIDE) /* index side*3 + joint */

/* Generator index = side * 6 + joint * 2 + direction, where direction 0 is
 * the extensor (hip extension, knee extension, ankle plantarflexion) and 1
 * the flexor (hip flexion, knee flexion, ankle dorsiflexion). */
#define PS_N_GEN 12
#define PS_GEN_EXT 0
#define PS_GEN_FLEX 1
#define PS_GEN_INDEX(side, joint, dir) ((side) * 6 + (joint) * 2 + (dir))

/* Models ------------------------------------------------------------------ */
typedef enum {
    PS_MODEL_ERGOMETER = 0, /* 3 DOF: crank fixed in space + flywheel, 2 pedal angles */
    PS_MODEL_TRACK = 1,     /* 7 DOF: bicycle (x, z, pitch, crank, front wheel) + 2 pedal angles */
    PS_MODEL_TRAINER = 2    /* ergometer rider driving a trainer flywheel with a brake */
} ps_model_kind;

/* Largest |command torque| ps_sim_step accepts (joint torques, brake):
 * 1e5 N*m, some 200 times a rider's strongest joint torque and 1000 times
 * the trainer brake's; keeps one step's motion finite. */
#define PS_SIM_MAX_TORQUE_NM 1e5

/* Largest baumgarte_alpha_1_s * dt and baumgarte_beta_1_s * dt that
 * ps_sim_init accepts (below). */
#define PS_SIM_BAUMGARTE_DT_MAX 0.25

/* Inputs, held constant over one step. */
typedef struct {
    double u[PS_N_GEN];              /* excitations, each in [0, 1]                  */
    double joint_torque_Nm[PS_N_JOINT]; /* extra joint torque commands, added to the
                                        active torques (0 = none), joint convention,
                                        |.| <= PS_SIM_MAX_TORQUE_NM                  */
    double brake_torque_Nm;          /* ergometer/trainer: commanded resisting torque
                                        at the crank/flywheel, 0 .. PS_SIM_MAX_TORQUE_NM
                                        (0 = none)                                   */
} ps_inputs;

/* Outputs at the end of a step. Per-joint arrays are indexed side*3 + joint. */
typedef struct {
    uint64_t step;            /* steps taken since init                          */
    double t_s;               /* simulation time = step * dt                     */

    double crank_angle_rad;   /* unwrapped (keeps counting revolutions)          */
    double cadence_rpm;       /* crank angular velocity                          */
    double crank_accel_rad_s2;
    double crank_torque_Nm[PS_N_SIDE]; /* torque each leg applies to the crank    */
    double crank_torque_total_Nm;
    double crank_power_W;     /* total crank torque * crank angular velocity     */

    double speed_m_s;         /* track: bike speed; ergometer/trainer: virtual
                                 speed (crank-equivalent, see model.h)           */
    double distance_m;        /* track: bike distance; others: virtual distance  */

    double joint_angle_rad[PS_N_JOINT];
    double joint_rate_rad_s[PS_N_JOINT];
    double joint_accel_rad_s2[PS_N_JOINT];  /* as computed by the model, not differenced */
    double active_torque_Nm[PS_N_JOINT];    /* net active (ext - flex), joint convention */
    double passive_torque_Nm[PS_N_JOINT];   /* Riener & Edrich, joint convention        */
    double activation[PS_N_GEN];

    /* Tyres (track model; zero otherwise): index 0 = rear, 1 = front. */
    double tyre_fz_N[2];
    double tyre_fx_N[2];
    double tyre_slip[2];      /* transient slip kappa' = u / sigma               */
    double frame_pitch_rad;   /* + nose up                                       */
    double frame_heave_m;     /* bottom-bracket height change from the initial   */

    double constraint_pos_m;  /* max |pedal-pin loop error| over both legs       */
    double constraint_vel_m_s;/* max |loop velocity error|                       */

    double energy_J;          /* total mechanical energy (kinetic + potential)   */
    double work_in_J;         /* integrated work of active + passive joint torques
                                 and external torque commands                    */
    double work_loss_J;       /* integrated losses (drive, tyres, friction, brake) >= 0 */

    /* Added with the model (model.h "Energy balance"): */
    double energy_residual_J; /* E - E0 - work_in + work_loss: integration error
                                 of the energy balance (truncation level)     */
    double work_constraint_J; /* constraint-force work + projection energy (~0) */
    double loss_drive_J, loss_tyre_J, loss_friction_J, loss_brake_J; /* split of work_loss_J */
    double constraint_drift_m;/* max |pedal-pin loop error| before this step's
                                 projection (the integrator's drift per step)  */
    double crank_rate_rad_s;  /* crank angular velocity (cadence in rad/s)     */
    double frame_x_m;         /* track: bottom-bracket x (world)               */
    double kkt_min_pivot;     /* smallest relative pivot of the end-of-step solve
                                 (PS_ERR_SINGULAR below kkt_pivot_min)        */
    int drive_branch;         /* PS_DRIVE_* of the end-of-step evaluation      */
} ps_outputs;

/* ---------------------------------------------------------------------------
 * The simulator instance and its API (model.h: the model; rk.h: the methods)
 *
 * ps_sim_init(sim, p, model, dt_s, rk_method)
 *   Checks *p (ps_params_check), builds the model, sets the initial state
 *   (ps_model_initial_state) and evaluates the outputs at t = 0 with zero
 *   inputs (ps_sim_outputs). dt_s in [1e-6, 0.02] s (default 1e-3);
 *   rk_method a ps_rk_method (PS_RK_RK4 recommended). Returns PS_OK,
 *   PS_ERR_ARG (NULL, unknown model or method), PS_ERR_RANGE (dt, or a
 *   parameter: see ps_params_check, one of the Baumgarte gains too large
 *   for the step, below, or on the track a wheel_radius_m above
 *   tyre_free_radius_m; sim->bad_param is then the table index, else
 *   (size_t)-1), PS_ERR_NONFINITE, PS_ERR_SINGULAR, PS_ERR_GROUND (track:
 *   the initial state has the frame below the track).
 *   On any error the instance is stopped, a running one too (its steps
 *   return PS_ERR_STATE until an init succeeds): to keep a running
 *   simulation while trying other parameters, initialise another instance.
 *   The step bounds the constraint feedback: baumgarte_alpha_1_s * dt_s and
 *   baumgarte_beta_1_s * dt_s must not exceed PS_SIM_BAUMGARTE_DT_MAX (the
 *   defaults, 10 1/s, pass at every dt up to 0.02 s). The projection after
 *   each step keeps the loops closed at round-off, so the feedback only
 *   acts within a step, and there a large gain does work on the system:
 *   over the ergometer's built-in 6-s start at 1 ms, alpha = 100, 250, 500
 *   and 1000 1/s drain 0.09, 1.4, 11 and 87 J (distance -0.0004 % to -0.36 %),
 *   beta = 300, 1000 and 2000 1/s add 0.06, 2.6 and -26 J, and at 2.5 ms
 *   beta = 300 and 1000 1/s change the energy by 2.3 and 704 J (work_constraint_J
 *   shows it).
 * ps_sim_step(sim, in, out)
 *   Validates *in (u in [0, 1], |joint torques| <= PS_SIM_MAX_TORQUE_NM,
 *   brake in [0, PS_SIM_MAX_TORQUE_NM], all finite: else PS_ERR_RANGE /
 *   PS_ERR_NONFINITE, nothing changes), advances one RK step with *in held,
 *   projects q and q' back onto the constraints, evaluates the model at the
 *   end state (the accelerations and forces in *out are that evaluation, the
 *   same one reused as the first stage of the next step when the next
 *   step's command torques and brake are bit-identical) and fills every
 *   field of *out. The state and then every double of the outputs are
 *   checked: a non-finite value (also a derived output that overflows while
 *   the state is finite, e.g. an energy) is PS_ERR_NONFINITE on that step.
 *   Track: an end state with the frame or rider below the track
 *   (ps_model_ground_check: the bicycle tipped over, which the model, with
 *   contacts at the tyres only, does not describe) is PS_ERR_GROUND.
 *   On PS_ERR_SINGULAR / PS_ERR_NONFINITE / PS_ERR_GROUND the instance stops:
 *   sim->fail_step is the number of the failing step (1-based), sim->fail_code
 *   the error, every further step returns PS_ERR_STATE, and *out is not
 *   written (ps_sim_outputs keeps the last good step's). out may be NULL.
 * ps_sim_terminate(sim)
 *   Marks the instance unusable (steps return PS_ERR_STATE); nothing to free.
 * ---------------------------------------------------------------------------
 */
#include "pedalsim/model.h"
#include "pedalsim/params.h"
#include "pedalsim/rk.h"

typedef struct ps_sim {
    ps_model model;
    ps_rk_work rk;
    const ps_rk_tableau *tableau;
    double x[PS_MODEL_MAX_X];      /* state (model.h layout)                  */
    double xdot_end[PS_MODEL_MAX_X]; /* f(x) at the end of the last step      */
    double end_torque_Nm[PS_N_JOINT], end_brake_Nm; /* inputs of xdot_end      */
    int end_valid;                 /* xdot_end usable as the next k1          */
    double dt_s;
    uint64_t step;
    int method;
    int state;                     /* 0 off, 1 running, 2 failed              */
    uint64_t fail_step;
    int fail_code;
    size_t bad_param;
    double energy0_J;              /* E at t = 0                               */
    double proj_energy_J;          /* sum of the projections' energy changes   */
    double x0_m, z0_m, crank0_rad; /* initial BB position, crank angle         */
    ps_outputs out;                /* outputs of the last step (or t = 0)      */
} ps_sim;

/* Parameter defaults (= ps_params_default, params.h). */
int ps_sim_init(ps_sim *sim, const ps_params *p, ps_model_kind model, double dt_s,
                int rk_method);
int ps_sim_step(ps_sim *sim, const ps_inputs *in, ps_outputs *out);
void ps_sim_terminate(ps_sim *sim);

/* Outputs of the last step (after init: t = 0, zero inputs). */
const ps_outputs *ps_sim_outputs(const ps_sim *sim);

/* Model kind by name ("ergometer", "track", "trainer"); -1 if unknown. */
int ps_model_kind_from_name(const char *name);

#endif /* PEDALSIM_SIM_H */
