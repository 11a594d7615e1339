/*
 * pedalsim/trainer_ctl.h - the smart-trainer control laws: ERG (target
 * power) with spiral-of-death protection, SIM (road physics), basic
 * resistance and direct torque, as pure functions of measurements.
 *
 * Who uses it
 *   - the reference trainer controller hil/trainer (ps-trainer), with the
 *     measurements it decodes from the simulator's frames, sending the
 *     result as BrakeCommand TORQUE frames;
 *   - the simulator's trainer plant when a BrakeCommand asks it to close
 *     the loop itself (BrakeMode ERG / SIM / RESISTANCE), for a scenario's
 *     `brake` commands and for its documented fallback (targets/linux
 *     run_trainer.h), with measurements from the simulator's outputs.
 *   Both therefore behave alike; the unit tests close the loop in-process
 *   against the trainer plant and the rider (tests/test_erg.c).
 *
 * Measurements (ps_brake_meas, given at every call)
 *   dt since the previous call, cadence, flywheel speed, the brake torque
 *   limit at that speed when known (the plant streams it in
 *   Flywheel.BrakeTorqueLimit), and, when a crank revolution has completed
 *   since the previous call, that revolution's mean crank power and
 *   duration (from the CrankEvent accumulators: 2 pi dAccumTorque / dt, or
 *   ps_rev_meter below).
 *
 * ERG law (ps_brake_ctl_step with mode ERG)
 *   1. Ramp: the effective target P_eff moves towards the target at most
 *      ramp_W_s per second (ps_erg_params; 0 = steps at once).
 *   2. Spiral-of-death protection, two rules:
 *      a. low-cadence guard: while the cadence c_w, filtered as the
 *         flywheel speed w_f is (low-pass speed_tau_s), is below guard_rpm,
 *         the power asked is P_use = P_eff * c_w / guard_rpm - the brake
 *         then holds the constant torque it had at guard_rpm instead of
 *         raising the torque as the cadence falls (the positive feedback
 *         that stalls riders): with the flywheel geared to the crank, c_w /
 *         w_f is the gear's constant ratio however fast the cadence falls.
 *         (With the slower c_f for both the guard and its scale, the torque
 *         rose to 1.9 times the guard's while the cadence fell at 40
 *         rpm/s, 2.8 times after a step from 50 to 10 rpm: tested.) Flag:
 *         guard (TrainerStatus.SpiralGuard).
 *      b. stall release: when c_f stays below stall_rpm for stall_s, the
 *         brake is released (torque 0, integrator cleared) until c_f rises
 *         above resume_rpm; then P_eff restarts from 0 and ramps up again.
 *         Flag: released (also reported as guard).
 *      Above guard_rpm the law holds the full target at any cadence.
 *   3. Torque: T = (P_use + I + kp e) / max(w_f, omega_min), w_f the
 *      low-passed flywheel speed (speed_tau_s), e = P_use - P_rev the last
 *      revolution's error (step 4; kp is 0 by default): brake power = asked
 *      power whatever the cadence (the feed-forward that makes ERG "robust
 *      to cadence").
 *   4. Power-meter matching: at each completed revolution the integrator I
 *      (W) adds ki * (P_use - P_rev) * T_rev, clamped to +-i_max_frac * P_use,
 *      frozen while the target is still ramping and while the torque is
 *      saturated in the error's direction (anti-windup); the error it
 *      integrates is clamped to +-i_max_frac * P_use (the losses it is for
 *      are a few per cent; larger errors are the rider's kinetic-energy
 *      transients after a change, which would otherwise wind it up and
 *      overshoot). It removes the
 *      drive and bearing losses between the crank and the flywheel, so the
 *      per-revolution CRANK power settles on the target.
 *   5. Clamp to [0, min(limit, brake_max)].
 *
 * SIM law (mode SIM): trainer.h "Road resistance": flywheel torque
 *   T = (r F(v) + [inertia_emulation] (m_eff r^2 - I_fw) a_f) / flywheel_ratio,
 *   v = axle speed * r, a_f the axle acceleration from successive flywheel
 *   speeds, low-passed with trainer_accel_tau_s; clamped to [0, limit].
 * RESISTANCE: T = level / 100 * trainer_brake_max_Nm (then the limit).
 * TORQUE: T = torque_Nm (then the limit). OFF: 0.
 * Every mode is finally clamped to [0, min(limit, trainer_brake_max_Nm)]
 * (brake_max alone when the measurement gives no limit).
 *
 * Memory and time
 *   ps_brake_ctl is about 300 bytes, caller-owned; one call is a few dozen
 *   flops (SIM: one atan, one sincos, one sqrt). No statics, no clock: time
 *   is the dt the caller passes.
 */
#ifndef PEDALSIM_TRAINER_CTL_H
#define PEDALSIM_TRAINER_CTL_H

#include "pedalsim/trainer.h"

/* Brake modes: the values of BrakeCommand.BrakeMode, Flywheel.BrakeMode and
 * TrainerStatus.TrainerMode (hil/pedalsim.dbc). */
#define PS_BRAKE_OFF 0
#define PS_BRAKE_TORQUE 1
#define PS_BRAKE_ERG 2
#define PS_BRAKE_SIM 3
#define PS_BRAKE_RESISTANCE 4
#define PS_BRAKE_FALLBACK 5 /* Flywheel.BrakeMode only: the simulator's fallback */
#define PS_BRAKE_N_MODE 5   /* commandable modes 0..4 */

/* ERG resolution and range of ANT+ FE-C page 49 (and the DBC). */
#define PS_ERG_MAX_W 4000.0

/* The AppUser masses both receivers take (the reference controller and the
 * simulator's trainer plant), kg: a rider of 1..500 kg (0, FE-C's "not
 * set" in practice, is refused), a bike of 0..100 kg (0: no bike mass,
 * e.g. an ergometer). Anything else is refused whole, never a partial
 * total. */
#define PS_APP_USER_RIDER_MIN_KG 1.0
#define PS_APP_USER_RIDER_MAX_KG 500.0
#define PS_APP_USER_BIKE_MAX_KG 100.0

/* 1 when rider_kg and bike_kg are AppUser masses to take (above), else 0
 * (NaN included). */
int ps_app_user_ok(double rider_kg, double bike_kg);

/* A brake command: the mode and its target. */
typedef struct {
    int mode;              /* PS_BRAKE_OFF .. PS_BRAKE_RESISTANCE              */
    double torque_Nm;      /* TORQUE: flywheel torque, >= 0                    */
    double erg_power_W;    /* ERG: target power, 0 .. PS_ERG_MAX_W             */
    ps_road road;          /* SIM: grade, Crr, CdArho, wind, masses            */
    double resistance_pct; /* RESISTANCE: 0 .. 100 % of trainer_brake_max_Nm   */
} ps_brake_cmd;

/* ERG tuning. */
typedef struct {
    double ramp_W_s;        /* target slew rate, W/s, [0, 1e5] (0 = none)      */
    double guard_rpm;       /* low-cadence guard below this, [0, 250]           */
    double stall_rpm;       /* stall when below this ...        [0, guard_rpm]  */
    double stall_s;         /* ... for this long, s             (0, 60]         */
    double resume_rpm;      /* released until above this, [stall_rpm, 250]      */
    double kp;              /* proportional gain on the revolution's power
                               error, W/W, [0, 2]                               */
    double ki_1_s;          /* integral gain, 1/s, [0, 20]                      */
    double i_max_frac;      /* |I| <= i_max_frac * P_use, [0, 1]                */
    double omega_min_rad_s; /* floor of the flywheel speed in P / w, (0, 100]   */
    double cadence_tau_s;   /* cadence low-pass, s, [0, 10]                     */
    double speed_tau_s;     /* flywheel-speed low-pass, s, [0, 10]              */
} ps_erg_params;

/* Defaults: ramp 200 W/s, guard 60 rpm, stall 20 rpm for 2 s, resume
 * 30 rpm, kp 0, ki 0.2 1/s, i_max 20 %, omega_min 1 rad/s, cadence 0.3 s,
 * speed 0.05 s (est.: tuned against the plant and rider of the unit
 * tests, tests/test_erg.c). */
void ps_erg_params_default(ps_erg_params *ep);

/* PS_OK, PS_ERR_ARG, PS_ERR_NONFINITE, PS_ERR_RANGE (ranges above). */
int ps_erg_params_check(const ps_erg_params *ep);

/* Measurement ranges (physical, with a wide margin). A NaN is a missing
 * reading: cadence and flywheel speed read as 0, a revolution with a NaN
 * power or time is ignored. Any other value outside its range (an
 * infinity included) is refused: ps_brake_ctl_step returns PS_ERR_RANGE
 * and changes nothing. Within the ranges every filter (cadence, flywheel
 * speed, axle acceleration) and the ERG integrator stay finite: the
 * low-pass updates are convex combinations of bounded values, and the
 * acceleration estimate is bounded by 2 * PS_BRAKE_MAX_FLYWHEEL_RAD_S /
 * (flywheel_ratio * PS_BRAKE_MIN_DT_S). */
#define PS_BRAKE_MIN_DT_S 1e-6             /* dt_s in [1e-6, 1] s                 */
#define PS_BRAKE_MAX_DT_S 1.0
#define PS_BRAKE_MAX_CADENCE_RPM 1e4       /* |cadence| <= 1e4 rpm                */
#define PS_BRAKE_MAX_FLYWHEEL_RAD_S 1e4    /* |flywheel speed| <= 1e4 rad/s       */
#define PS_BRAKE_MAX_REV_POWER_W 1e8       /* |revolution power| <= 1e8 W (above
                                              the 1.3e7 W CrankEvent can encode) */
#define PS_BRAKE_MAX_REV_TIME_S 1e6        /* revolution time in (0, 1e6] s       */

/* Measurements of one call (ranges above). */
typedef struct {
    double dt_s;           /* time since the previous call, [1e-6, 1] s        */
    double cadence_rpm;    /* latest cadence, |.| <= 1e4 (NaN reads as 0)      */
    double flywheel_rad_s; /* latest flywheel speed, |.| <= 1e4 (NaN reads as 0) */
    double limit_Nm;       /* brake limit at this speed; <= 0 or NaN = unknown;
                              above brake_max (+inf too): brake_max applies  */
    int rev_new;           /* 1: a revolution completed since the last call    */
    double rev_power_W;    /* its mean crank power, |.| <= 1e8 (rev_new only)  */
    double rev_time_s;     /* its duration, (0, 1e6] s (rev_new only)          */
} ps_brake_meas;

typedef struct {
    ps_trainer_params tp;
    ps_erg_params ep;
    double axle_inertia_kgm2; /* I_fw: everything spinning with the axle      */
    int last_mode;
    /* ERG */
    double target_W;       /* target last given                                */
    double eff_W;          /* ramped target                                    */
    double use_W;          /* after the guard                                  */
    double i_W;            /* power-matching integrator                        */
    double e_W;            /* last revolution's error                          */
    double cad_f, w_f;     /* filtered cadence (rpm), flywheel speed (rad/s)   */
    double cad_w;          /* cadence filtered as w_f (speed_tau_s), rpm      */
    double stall_t_s;
    int released, guard, sat_hi, sat_lo, have_filt;
    /* SIM */
    double prev_axle_rad_s, accel_f;
    int have_prev;
    /* any mode */
    double last_rev_W;     /* mean power of the last revolution measured       */
    int have_rev;
    double torque_Nm;      /* last output                                      */
} ps_brake_ctl;

/* Checks tp, ep and the inertia (finite, 0 .. 1000 kg*m^2). PS_OK,
 * PS_ERR_ARG, PS_ERR_NONFINITE, PS_ERR_RANGE. */
int ps_brake_ctl_init(ps_brake_ctl *c, const ps_trainer_params *tp, const ps_erg_params *ep,
                      double axle_inertia_kgm2);

/* Clears the dynamic state (filters, integrator, ramp, stall timers). */
void ps_brake_ctl_reset(ps_brake_ctl *c);

/* One control step: the flywheel torque command for cmd given meas (laws
 * above). A mode change resets the laws' state (the ramp of a new ERG
 * session starts from the power of the last revolution clamped to
 * [0, PS_ERG_MAX_W], or 0). Returns
 * PS_OK and *torque_Nm in [0, brake_max]; PS_ERR_ARG (NULL, unknown mode),
 * PS_ERR_RANGE (a measurement outside its range above - dt not in
 * [1e-6, 1] s included -, a target out of range, a road that fails
 * ps_road_check) with *torque_Nm = 0 and the state unchanged. A mode
 * change resets the ERG state (ramp, integrator, stall timer, cadence and
 * flywheel-speed filters); the axle-acceleration filter of SIM runs in
 * every mode and is not reset, so a switch to SIM starts with a settled
 * estimate (it is bounded by the measurement ranges). */
int ps_brake_ctl_step(ps_brake_ctl *c, const ps_brake_cmd *cmd, const ps_brake_meas *meas,
                      double *torque_Nm);

/* Checks a command against what ps_brake_ctl_step accepts, without a
 * controller: the mode 0..4 and the target of that mode (TORQUE finite and
 * >= 0, ERG 0..PS_ERG_MAX_W, SIM a road that passes ps_road_check - e.g.
 * grade within +-1, i.e. +-100 %, and a mass in (0, 1000] kg -, RESISTANCE
 * 0..100 %; OFF anything). Receivers use it to refuse a command when it
 * arrives rather than when it is applied. PS_OK, PS_ERR_ARG (NULL, unknown
 * mode), PS_ERR_RANGE. Pure, a few comparisons. */
int ps_brake_cmd_check(const ps_brake_cmd *cmd);

/* Flags of the last step. */
int ps_brake_ctl_guard(const ps_brake_ctl *c);    /* ERG low-cadence guard or release */
int ps_brake_ctl_released(const ps_brake_ctl *c); /* ERG stall release              */
double ps_brake_ctl_erg_target_W(const ps_brake_ctl *c); /* effective (ramped, guarded) */

/* ---- per-revolution crank power from the simulator's outputs --------------- */

/* Mean crank power of each completed revolution (the right crank passing
 * top dead centre going forward, as can_stream.h's crank events: the
 * unwrapped angle reaching the next multiple of 2 pi above the last event,
 * so a crank rocking back and forth across a top dead centre completes no
 * revolution there, and one that went back completes the revolution when
 * it is past the next top dead centre again): the crank work (sum of
 * power * dt over the steps, backwards ones included) over the
 * revolution's time. The first, partial revolution is not reported. */
typedef struct {
    double work_J, time_s;
    double last_rev;       /* floor(angle / 2 pi) at the last event (or start)   */
    int started;           /* an event seen (the next one is a full revolution)  */
    int have;              /* last_rev valid                                     */
    double rev_power_W, rev_time_s; /* the last completed revolution            */
} ps_rev_meter;

void ps_rev_meter_reset(ps_rev_meter *m);

/* Adds one step of dt_s ending at crank angle crank_rad (unwrapped) with
 * crank power power_W; returns 1 when a full revolution completed in this
 * step (then m->rev_power_W / rev_time_s hold it), else 0. A step with a
 * non-finite angle, power or dt, a dt that is not positive, or a power x dt
 * or dt that would make the revolution's work or time sum overflow, adds
 * nothing (returns 0; a NULL m too). */
int ps_rev_meter_add(ps_rev_meter *m, double crank_rad, double power_W, double dt_s);

#endif /* PEDALSIM_TRAINER_CTL_H */
