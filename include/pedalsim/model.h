/*
 * pedalsim/model.h - the cyclist-bicycle multibody model: coordinates,
 * equations of motion, constraint projection, energy.
 *
 * (sim.h includes this header at its end, and this header needs sim.h's
 * types: the include below sits outside the guard on purpose, so either
 * header may be included first.)
 */
#include "pedalsim/sim.h"

#ifndef PEDALSIM_MODEL_H
#define PEDALSIM_MODEL_H

/*
 * What it does
 *   Planar model of Jansen & McPhee 2018 (docs/model.md; sign conventions in
 *   docs/conventions.md). Three kinds share one code path:
 *     PS_MODEL_ERGOMETER  crank fixed in space, flywheel inertia on the crank
 *                         (crank-equivalent, ergo_inertia_kgm2), bearing friction
 *                         and the brake torque input at the crank.       3 DOF
 *     PS_MODEL_TRAINER    crank drives a trainer flywheel (rear-axle equivalent
 *                         trainer_inertia_kgm2: direct drive, no rear wheel) through the gear with the drive
 *                         efficiency; friction and brake at the flywheel. 3 DOF
 *     PS_MODEL_TRACK      bicycle free in x, z, pitch on two tyres; rear wheel
 *                         driven through the gear, front free-rolling.   7 DOF
 *
 * Formulation: redundant coordinates with Lagrange multipliers
 *   q = [hub | right leg | left leg]. Hub: track (x, z, pitch, crank, rear,
 *   front), trainer (crank, flywheel), ergometer (crank). Each leg: the
 *   counter-clockwise angles (frame coordinates) of thigh, shank and foot
 *   x axis (alpha_thigh, alpha_shank, alpha_foot of docs/conventions.md).
 *   Constraints phi(q) = 0: per leg the pedal spindle of the foot equals the
 *   crank's pedal point (2 equations, frame coordinates, so they never
 *   involve x, z, pitch), and for trainer/track the gear
 *   phi_g = rear - G * crank. Every evaluation solves
 *       M(q) q'' = Q(q, q') + Jhat^T lambda,
 *       J q''    = -J'q' - 2 alpha phi' - beta^2 phi     (Baumgarte)
 *   by block elimination: each leg's 5x5 block [M_ll  -J_l^T; J_l 0] is
 *   factored and solved for its coupling to the hub, leaving a dense hub
 *   system of size (hub + gear) <= 7. The leg block keeps full rank at the
 *   straight knee (knee flexion 0), so the formulation is valid there and the
 *   passive hyperextension moment acts; a pivot below kkt_pivot_min (relative)
 *   is reported as PS_ERR_SINGULAR. ps_model_project() puts q and q' back on
 *   the constraint manifold after each step (Gauss-Newton, minimum norm).
 *
 * Drive efficiency (trainer, track)
 *   Jhat equals J except in the gear row, where eta multiplies the entry of
 *   the side RECEIVING power: crank -> wheel (lambda_g * rear' > 0) the wheel
 *   entry is eta; wheel -> crank (-lambda_g * G * crank' > 0) the crank entry
 *   is -eta*G. Branch "crank drives" is tried first, then "wheel drives";
 *   if neither is consistent (only near zero transmitted power) the ideal
 *   drive is used (loss 0). The loss is lambda_g (J_g - Jhat_g) q' >= 0 by
 *   construction: the drive never creates energy. A change of branch is a
 *   jump in the accelerations (the efficiency is not smoothed), and a fixed
 *   step across it is first order: the trainer started from rest under
 *   constant torques, whose drive starts on the ideal branch, has a global
 *   RK4 error of 4.2e-5 / 2.1e-5 at dt 2 / 1 ms, against 5.3e-6 / 3.6e-7
 *   with an ideal drive (test_model_convergence.c). Runs that stay on one
 *   branch keep RK4's order.
 *
 * Forces
 *   gravity; joint torques (active Anderson 2007 x activation, passive Riener
 *   & Edrich, command torques) as generalised forces through the joint-angle
 *   derivatives; tyres (track): vertical spring-damper, Magic Formula with a
 *   relaxation-length deflection state per wheel (tyre.h), the longitudinal
 *   force acting r_e below the axle; friction: ergometer crank bearing /
 *   trainer flywheel bearing, smoothed Coulomb + viscous:
 *       T = -(T_c * w / sqrt(w^2 + w0^2) + b * w),  w0 = friction_smooth_rad_s,
 *   brake torque (resisting, same smoothed sign: T = -T_b * w / sqrt(w^2 + w0^2))
 *   (resisting, smoothed sign); track options: wheel-bearing loss, drag at the
 *   chassis COM, rolling resistance (all off by default).
 *
 * State vector x (layout in ps_model: x_q, x_qd, x_tyre, x_act, x_quad)
 *   q (nq), q' (nq), tyre deflections (track: rear, front; m), the 12
 *   activations (ODE states: da/dt = ps_activation_rate, integrated by the
 *   same RK method as the mechanics, u held over the step), and quadrature
 *   states integrated by the same RK method (PS_QUAD_*): work of active +
 *   command torques, work of passive torques, losses (drive, tyre, friction,
 *   brake) and the work of the constraint forces (Baumgarte/round-off
 *   residual, should stay ~0). Energy balance:
 *       E - E0 = W_active + W_passive - L_drive - L_tyre - L_fric - L_brake
 *                + W_constraint + dE_projection     (to RK truncation error)
 *   E = kinetic + gravity potential + vertical tyre spring energy. The slip
 *   state's spring energy is not in E: the tyre loss is the power it takes
 *   from the multibody system (fx * v_s), i.e. dissipation plus storage.
 *
 * Virtual speed (ergometer, trainer)
 *   speed = crank rate * gear_ratio * wheel_radius_m, distance = (crank angle
 *   - initial) * gear_ratio * wheel_radius_m: the track bike's rolling speed
 *   on the same gear.
 *
 * Memory and time
 *   ps_model is about 2 kB (2040 bytes on x86-64), caller-owned, constant
 *   after ps_model_init. ps_model_deriv() uses about 3.3 kB of stack
 *   (x86-64, -O2: its own frame ~2.1 kB with the assembled equations, the
 *   solver ~1.2 kB; tests/bench-model-stack.sh) and no heap; one evaluation
 *   costs ~1.1 us on the development machine's core (track; `make bench`).
 */

#include <stddef.h>

#include "pedalsim/muscle.h"
#include "pedalsim/params.h"
#include "pedalsim/tyre.h"

#define PS_MODEL_MAX_Q 12  /* track: 6 hub + 2 x 3 leg angles        */
#define PS_MODEL_MAX_HUB 6
#define PS_MODEL_MAX_C 5   /* 2 x 2 loop + gear                      */

/* Quadrature states, in this order at x[x_quad]. */
#define PS_QUAD_W_ACTIVE 0     /* J: active + command joint torques        */
#define PS_QUAD_W_PASSIVE 1    /* J: passive joint moments                 */
#define PS_QUAD_L_DRIVE 2      /* J: drive efficiency loss, >= 0           */
#define PS_QUAD_L_TYRE 3       /* J: taken by the tyres (damping, slip)    */
#define PS_QUAD_L_FRICTION 4   /* J: bearings, drag, rolling resistance    */
#define PS_QUAD_L_BRAKE 5      /* J: brake input, >= 0                     */
#define PS_QUAD_W_CONSTRAINT 6 /* J: work of the constraint forces (~0)    */
#define PS_N_QUAD 7

#define PS_MODEL_MAX_X (2 * PS_MODEL_MAX_Q + 2 + PS_N_GEN + PS_N_QUAD)

/* Drive branch of an evaluation. */
#define PS_DRIVE_NONE 0        /* no gear (ergometer)             */
#define PS_DRIVE_CRANK_TO_WHEEL 1
#define PS_DRIVE_WHEEL_TO_CRANK 2
#define PS_DRIVE_IDEAL 3       /* neither branch consistent: eta = 1 */

typedef struct ps_model {
    ps_model_kind kind;
    int nq, nh, nc, ng, nx;          /* coordinates, hub, constraints, gear rows, state */
    /* coordinate indices in q (-1 = absent) */
    int q_x, q_z, q_pitch, q_crank, q_rear, q_front;
    int q_leg[PS_N_SIDE];            /* first of thigh, shank, foot             */
    /* offsets in the state vector (-1 = absent) */
    int x_q, x_qd, x_tyre, x_act, x_quad;

    ps_params p;                     /* copy of the parameters                  */
    ps_derived d;
    ps_tyre_params tyre;             /* from the table (losses off: no damping) */
    ps_anderson_coef anderson[PS_N_EXERTION];

    /* leg constants (both legs alike) */
    double l1, l2, c1, c2;           /* segment lengths, COM distances (m)      */
    double m1, m2, m3, i1, i2, i3;   /* masses (kg), COM inertias (kg m^2)      */
    double w1, w2;                   /* m1 c1 + (m2+m3) l1, m2 c2 + m3 l2 (kg m) */
    double j11, j22, j33;            /* constant diagonal of the leg mass matrix */
    double hip[2], pedal[2], fcom[2];/* hip (frame), spindle and COM (foot frame) */
    double hat[2];                   /* HAT centre of mass (frame)              */
    double hip_ref_rad;              /* trunk + pi: alpha_thigh at hip flexion 0 */
    /* hub constants */
    double crank_inertia;            /* crank rotor (+ ergometer flywheel)      */
    double rear_inertia, front_inertia; /* spin inertias (trainer: flywheel)    */
    double chassis_m, chassis_s[2];  /* track: total mass, first moment of the
                                        rigid part about the BB (kg m)           */
    double chassis_j;                /* rigid part's pitch inertia about the BB */
    double axle[2][2];               /* rear, front axle (frame coords)         */
    double mgh;
    double eta;                      /* drive efficiency in use (1 if losses off) */
} ps_model;

/* What one evaluation computed (besides x'). */
typedef struct {
    double qdd[PS_MODEL_MAX_Q];
    double lambda[PS_MODEL_MAX_C];   /* right loop (2), left loop (2), gear     */
    double crank_torque_Nm[PS_N_SIDE]; /* torque of each leg on the crank, pedalling + */
    double joint_angle_rad[PS_N_JOINT];
    double joint_rate_rad_s[PS_N_JOINT];
    double joint_accel_rad_s2[PS_N_JOINT];
    double active_Nm[PS_N_JOINT];    /* net active torque (activation x Anderson) */
    double passive_Nm[PS_N_JOINT];
    double tyre_fz_N[2], tyre_fx_N[2], tyre_slip[2];
    double power_W[PS_N_QUAD];       /* the quadrature integrands              */
    int drive_branch;                /* PS_DRIVE_*                             */
    double min_pivot;                /* smallest relative pivot of the solve   */
    double energy_J;                 /* ps_model_energy of the state           */
    double con_pos_m, con_vel_m_s;   /* ps_model_constraint_error of the state */
} ps_model_eval;

/* Builds the model of `kind` from *p (checked with ps_params_check).
 * PS_OK; PS_ERR_ARG (NULL, unknown kind); parameter errors as
 * ps_params_check; track: PS_ERR_RANGE for a tyre the tyre model refuses
 * or a rolling radius wheel_radius_m above the unloaded tyre_free_radius_m
 * (the drive force would act below the tyre's contact, under the track). */
int ps_model_init(ps_model *m, const ps_params *p, ps_model_kind kind);

/* The initial state from the parameters: crank init_crank_angle_rad, feet at
 * init_foot_angle_*_rad (absolute sole angle), legs closed by inverse
 * kinematics on the knee-forward branch, crank rate from init_cadence_rpm
 * (feet keep their absolute angle; track: bike rolling at the matching
 * speed, tyre deflections 0), activations and quadratures 0. Track: z and
 * pitch at the static equilibrium of the tyre springs under the whole
 * weight (Newton on the 2x2 system). x has m->nx entries.
 * PS_OK, PS_ERR_RANGE (a pedal out of the leg's reach; a joint angle of
 * the closed legs outside the human range below; track: a wheel off the
 * ground at that equilibrium), PS_ERR_GROUND (track: the equilibrium puts
 * a frame point below the track, ps_model_ground_check: tyres too soft for
 * the weight), PS_ERR_SINGULAR. */
int ps_model_initial_state(const ps_model *m, double *x);

/* Track model: PS_ERR_GROUND when a point of the rigid chassis that has no
 * contact model - the bottom bracket, the hip joint, the HAT's or the
 * chassis's centre of mass, an axle (a tyre crushed to its rim) - is below
 * the track surface in state x: the bicycle has tipped over (a wheelie past the point where
 * the rider meets the ground), and the model, whose only ground contacts
 * are the two tyres, no longer describes it. PS_OK otherwise, and always
 * for the other models. */
int ps_model_ground_check(const ps_model *m, const double *x);

/* The human range of the initial posture's joint angles (rad; hip flexion,
 * knee flexion, ankle dorsiflexion, as ps_model_joints): wider than any
 * physiological range of motion (the optimiser's bounds are -15..135,
 * 10..130 and -50..20 deg), so it refuses only postures no rider can take,
 * such as a thigh folded back through the trunk. In degrees: hip -30..150,
 * knee -10..160, ankle -70..50. */
#define PS_MODEL_HIP_MIN_RAD (-0.52359877559829882)   /* -30 deg */
#define PS_MODEL_HIP_MAX_RAD 2.6179938779914944       /* 150 deg */
#define PS_MODEL_KNEE_MIN_RAD (-0.17453292519943295)  /* -10 deg */
#define PS_MODEL_KNEE_MAX_RAD 2.7925268031909272      /* 160 deg */
#define PS_MODEL_ANKLE_MIN_RAD (-1.2217304763960306)  /* -70 deg */
#define PS_MODEL_ANKLE_MAX_RAD 0.87266462599716477    /* 50 deg */

/* The first joint (index side*3 + joint, as ps_model_joints) whose angle
 * is outside that range (or NaN); -1 if none. */
int ps_model_outside_range(const double angle_rad[PS_N_JOINT]);

/* The joint angles (as ps_model_joints) of the legs closed at the initial
 * crank and foot angles, the posture ps_model_initial_state starts from:
 * PS_OK, or PS_ERR_RANGE (a pedal out of the leg's reach). */
int ps_model_initial_posture(const ps_model *m, double angle_rad[PS_N_JOINT]);

/* x' = f(x) with inputs in (u, command torques, brake) held. ev may be NULL;
 * in may be NULL (all inputs 0). PS_OK; PS_ERR_ARG (m, x or xdot NULL);
 * PS_ERR_SINGULAR (KKT pivot below kkt_pivot_min); PS_ERR_NONFINITE (a
 * non-finite acceleration). Reentrant. */
int ps_model_deriv(const ps_model *m, const double *x, const ps_inputs *in, double *xdot,
                   ps_model_eval *ev);

/* Loop-closure errors of x: max |phi| over both pedal pins (m) and max
 * |phi'| (m/s). (The gear constraint is linear: the projection keeps it
 * exact to round-off; it is not part of these figures.) Either pointer may
 * be NULL. */
void ps_model_constraint_error(const ps_model *m, const double *x, double *pos_m,
                               double *vel_m_s);

/* Projects q onto phi(q) = 0 (Gauss-Newton, minimum-norm steps, at most
 * proj_max_iter iterations or until max |phi| < proj_tol_m) and then q' onto
 * J q' = 0. PS_OK or PS_ERR_SINGULAR. PS_OK after proj_max_iter iterations
 * too, with what error is left (far from the constraint, e.g. a thigh
 * turned 3 rad by hand, that can be large): a caller that needs the
 * tolerance reads ps_model_constraint_error (ps_sim_step reports it after
 * every step: ps_outputs.constraint_pos_m). */
int ps_model_project(const ps_model *m, double *x);

/* Mechanical energy of x: kinetic + gravity potential (zero at the BB height
 * of the world origin) + vertical tyre spring energy, J. */
double ps_model_energy(const ps_model *m, const double *x);

/* Joint angles and rates (hip flexion, knee flexion, ankle dorsiflexion per
 * side, index side*3 + joint) of state x. Angles are wrapped to [-pi, pi]
 * (segment angles in x may carry whole turns: the same posture gives the
 * same joint angles, and the muscle and passive models see these). */
void ps_model_joints(const ps_model *m, const double *x, double angle_rad[PS_N_JOINT],
                     double rate_rad_s[PS_N_JOINT]);

/*
 * ps_model_ergometer_accel - the ergometer's equations of motion at one
 * state, for validation against independent derivations.
 *
 * State given in minimal coordinates: crank angle crank_rad (docs/conventions.md:
 * 0 = right crank up, + pedalling/clockwise) and rate crank_rate (rad/s);
 * foot_angle[s] = absolute foot (sole) angle alpha_foot of side s (0 right,
 * 1 left) in frame coordinates (counter-clockwise from +x, rad) and its
 * rate foot_rate[s]. The thigh and shank angles and rates follow from the
 * closed loops (knee-forward branch, as ps_model_initial_state).
 * Forces: gravity p->gravity_m_s2, the joint torques joint_torque_Nm[side*3
 * + joint] (joint convention: hip flexion +, knee flexion +, ankle
 * dorsiflexion +; they are ALL the joint torques: no muscles, no passive
 * moments are added), and crank_torque_Nm applied to the crank by the
 * environment (pedalling direction +). The crank's inertia is
 * crank_inertia_kgm2 + ergo_inertia_kgm2; friction and brake are NOT applied.
 * Inertial data: p's de Leva segments (ps_params_derive), foot COM and
 * spindle in the foot frame, hip position. Stabilisation terms vanish (the
 * state is on the constraint manifold).
 * Outputs: crank_accel (rad/s^2), foot_accel[2] (d^2 alpha_foot/dt^2),
 * joint_accel[6] (second derivatives of hip flexion, knee flexion, ankle
 * dorsiflexion, index side*3 + joint). Any output pointer may be NULL.
 * Returns PS_OK; PS_ERR_ARG (p, foot_angle, foot_rate or joint_torque_Nm
 * NULL); parameter errors as ps_params_check; PS_ERR_NONFINITE (non-finite
 * input); PS_ERR_RANGE (a pedal out of reach); PS_ERR_SINGULAR.
 * Uses about 7.8 kB of stack (7,804 B on the Cortex-M7, port.h: it builds a
 * ps_model from a copy of *p, then evaluates it); not for the step path.
 */
int ps_model_ergometer_accel(const ps_params *p, double crank_rad, double crank_rate,
                             const double foot_angle[2], const double foot_rate[2],
                             const double joint_torque_Nm[6], double crank_torque_Nm,
                             double *crank_accel, double foot_accel[2], double joint_accel[6]);

#endif /* PEDALSIM_MODEL_H */
