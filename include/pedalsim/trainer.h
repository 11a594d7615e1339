/*
 * pedalsim/trainer.h - the smart-trainer plant: flywheel, eddy-current
 * brake actuator, virtual bike speed, and the road-resistance physics a
 * trainer emulates in SIM mode.
 *
 * What it does
 *   The trainer model (PS_MODEL_TRAINER, model.h) integrates the rider, the
 *   crank and the trainer flywheel: the crank drives the rear axle through
 *   the bike's gear (ps_params gear_ratio, default 4:1) with the drive
 *   efficiency, and the flywheel turns with the rear axle (direct drive:
 *   flywheel_ratio = 1; a belt- or roller-driven flywheel has its own ratio
 *   here). Its inertia (ps_params trainer_inertia_kgm2, rear-axle
 *   equivalent: flywheel, rotor and cassette; the rear wheel is off the
 *   bike) and bearing friction are in the model. This module
 *   is what sits between a brake command and the model's brake input
 *   (ps_inputs.brake_torque_Nm, a resisting torque at the rear axle):
 *
 *     commanded torque T_cmd (at the flywheel, clamped to [0, brake_max_Nm])
 *       -> first-order actuator lag:  dT_a/dt = (T_cmd - T_a) / brake_tau_s,
 *          integrated exactly over each step with T_cmd held:
 *          T_a <- T_cmd + (T_a - T_cmd) * exp(-dt / brake_tau_s)
 *       -> speed-dependent limit:     T = min(T_a, T_lim(omega_fw))
 *       -> model input: brake_torque_Nm = flywheel_ratio * T   (at the axle)
 *
 *   The lag state is the coil current's torque (what the brake would give
 *   at full speed); the limit is applied after it, so the torque follows the
 *   flywheel speed at once when the limit binds (the eddy currents respond to
 *   speed without the coil's time constant).
 *
 * Eddy-current torque limit (the law and its source)
 *   A disc eddy-current brake's torque at a fixed excitation rises linearly
 *   with speed from zero at standstill, peaks at a critical speed omega_c and
 *   falls off beyond it:  T(x) = T_pk * 2x / (1 + x^2),  x = omega / omega_c
 *   (Wouterse, "Critical torque and speed of eddy current brake with widely
 *   separated soft iron poles", IEE Proc. B 138(4), 1991, 153-158). Trainer
 *   brakes are designed with omega_c near the top of their speed range; the
 *   fall-off beyond it is not modelled (est.): the limit is held at T_pk
 *   above omega_c:
 *       T_lim(omega) = T_pk * 2x / (1 + x^2)   for 0 <= x < 1,
 *       T_lim(omega) = T_pk                     for x >= 1,
 *   and T_lim(-omega) = T_lim(omega) (back-pedalling is braked alike).
 *   Defaults (est.): T_pk = 60 N*m at the flywheel, omega_c = 300 rpm
 *   (37.7 km/h of virtual speed on a 0.334-m wheel): the 2000-2200 W
 *   maximum that direct-drive trainers quote at 40 km/h is ~60 N*m at the
 *   axle. Near standstill the brake cannot hold the crank (0.8 N*m at 2 rpm
 *   of flywheel): a rider can always start, and ERG torque demand at low
 *   flywheel speed meets this limit first (what users see as "ERG does not
 *   work at low cadence / in a low gear").
 *
 * Virtual bike speed
 *   v = omega_axle * wheel_radius_m, omega_axle = omega_fw / flywheel_ratio:
 *   the speed a bike on the same gear would roll at (model.h's virtual
 *   speed uses the same rule with ps_params wheel_radius_m).
 *
 * Road resistance (SIM mode, ps_road_*)
 *   As trainer software computes it (ANT+ FE-C pages 50/51, FTMS 0x11):
 *     F(v) = 1/2 CdArho (v + w) |v + w| + m g (Crr cos(beta) s(v) + sin(beta)),
 *     beta = atan(grade), m = rider + bike mass, w = head wind (+ against),
 *     s(v) = v / sqrt(v^2 + v0^2), v0 = 0.1 m/s (rolling resistance opposes
 *     motion, smoothed through standstill).
 *   Resisting power P = F v. Road inertia: on the road the rider feels
 *   m_eff = m + sum(I_wheel) / r^2; on the trainer the axle has the flywheel
 *   inertia I_fw (axle equivalent). The brake adds the difference
 *     T_inertia = (m_eff r^2 - I_fw) * alpha_axle
 *   at the axle (an eddy-current brake can only resist: when this is
 *   negative, i.e. while coasting down, the sum is clipped at zero and the
 *   flywheel coasts down faster than the road would). The acceleration is
 *   the difference of successive flywheel speeds, low-passed (first order)
 *   with trainer_accel_tau_s, default 1 s. The emulation is for speed
 *   changes, not for the pedal-stroke ripple at twice the cadence: where
 *   the road load is small the emulated ripple torque would go below zero,
 *   be clipped and leave a net extra resistance. Measured with the trainer
 *   model, built-in pattern, gear 2, 90 rpm on the flat (road 86.0 W):
 *   brake power 107.6 W with 0.1 s, 85.5 W with 0.5 s, 84.8 W with 1 s,
 *   86.0 W without emulation. Why not a per-revolution mean: the
 *   emulated inertia (m_eff r^2 - I_fw, about 3 x I_fw) fed back through a
 *   delay of one revolution makes the speed oscillate without decay (a
 *   neutral delay loop with gain > 1; measured: cadence 66..91 rpm, period
 *   9.5 s, at 8 %); a first-order filter without delay cannot.
 *
 * Memory and time
 *   ps_trainer is about 200 bytes, caller-owned; a step is a few flops, one
 *   division and no library call (exp is computed once, at init). Pure: no
 *   clock, no statics. Parameter look-up by name is linear (about 15
 *   entries).
 *
 * Who calls it when
 *   ps_trainer_init() when the simulator is (re)initialised; then once per
 *   simulator step, before ps_sim_step: ps_trainer_step() with the command
 *   and the simulator's latest outputs, and the result goes into
 *   ps_inputs.brake_torque_Nm.
 */
#ifndef PEDALSIM_TRAINER_H
#define PEDALSIM_TRAINER_H

#include <stddef.h>

#include "pedalsim/params.h"
#include "pedalsim/sim.h"

/* Plant and default-road parameters (SI; names are the config keys). */
typedef struct ps_trainer_params {
    double trainer_flywheel_ratio;   /* flywheel turns per rear-axle turn (1 = direct drive) */
    double trainer_brake_max_Nm;     /* eddy-current peak torque T_pk at the flywheel  */
    double trainer_brake_crit_rpm;   /* critical speed omega_c of the flywheel         */
    double trainer_brake_tau_s;      /* actuator (coil) time constant, > 0             */
    double trainer_wheel_radius_m;   /* virtual wheel rolling radius                   */
    /* Road of the SIM mode when no application has sent its own (and of
     * the simulator's fallback, run_trainer.h): ANT+ FE-C / DBC defaults. */
    double trainer_rider_mass_kg;
    double trainer_bike_mass_kg;
    double trainer_crr;
    double trainer_cda_rho_kg_m;     /* Cd * A * rho                                   */
    double trainer_wheels_inertia_kgm2; /* both road wheels' spin inertia (m_eff)      */
    double trainer_inertia_emulation;/* switch: add (m_eff r^2 - I_fw) alpha in SIM    */
    double trainer_accel_tau_s;      /* low-pass of the acceleration estimate in SIM   */
} ps_trainer_params;

/* Descriptor of one parameter (same layout and meaning as ps_param_desc,
 * offsets into ps_trainer_params; models is PS_PARAM_ALL_MODELS). */
typedef ps_param_desc ps_trainer_param_desc;

/* Defaults (documented in the table, trainer_params.c). Cannot fail. */
void ps_trainer_params_default(ps_trainer_params *tp);

size_t ps_trainer_params_count(void);
const ps_trainer_param_desc *ps_trainer_params_desc_at(size_t i);
const ps_trainer_param_desc *ps_trainer_params_find(const char *name);
double ps_trainer_params_get(const ps_trainer_params *tp, const ps_trainer_param_desc *d);

/* Sets one parameter by name after checking it (finite, in range, switch
 * 0/1). PS_OK, PS_ERR_UNKNOWN, PS_ERR_NONFINITE, PS_ERR_RANGE, PS_ERR_ARG;
 * *tp unchanged on error. */
int ps_trainer_params_set(ps_trainer_params *tp, const char *name, double value);

/* Checks every entry; *bad_index (may be NULL) gets the failing entry. */
int ps_trainer_params_check(const ps_trainer_params *tp, size_t *bad_index);

/* ---- eddy-current brake --------------------------------------------------- */

/* T_lim(omega) at the flywheel, N*m, >= 0 (law above). omega in rad/s, any
 * sign; NaN gives 0. tp must pass ps_trainer_params_check. */
double ps_trainer_brake_limit_Nm(const ps_trainer_params *tp, double flywheel_rad_s);

/* ---- road (SIM) ------------------------------------------------------------ */

typedef struct {
    double grade;          /* rise / run (0.08 = 8 %), [-1, 1]                  */
    double crr;            /* rolling-resistance coefficient, [0, 0.1]          */
    double cda_rho_kg_m;   /* Cd * A * rho, [0, 10] kg/m                        */
    double wind_m_s;       /* head wind, + against the rider, [-50, 50]         */
    double mass_kg;        /* rider + bike, (0, 1000]                           */
    double wheels_inertia_kgm2; /* road wheels' spin inertia, [0, 10]           */
    double wheel_radius_m; /* rolling radius, (0, 2]                            */
    double gravity_m_s2;   /* 9.81                                              */
} ps_road;

/* Flat road from the trainer parameters' defaults (grade 0, no wind) and
 * the model's gravity. */
void ps_road_from_params(ps_road *r, const ps_trainer_params *tp, const ps_params *p);

/* PS_OK, PS_ERR_ARG, PS_ERR_NONFINITE, PS_ERR_RANGE (ranges above). */
int ps_road_check(const ps_road *r);

/* Resisting force F(v), N (+ resists forward motion), and power F v, W. */
double ps_road_force_N(const ps_road *r, double v_m_s);
double ps_road_power_W(const ps_road *r, double v_m_s);

/* Effective mass m + sum(I_wheel)/r^2, kg. */
double ps_road_effective_mass_kg(const ps_road *r);

/* ---- the plant --------------------------------------------------------------- */

typedef struct {
    ps_trainer_params tp;
    double dt_s;
    double lag;            /* exp(-dt / brake_tau_s)                            */
    double gear;           /* ps_params gear_ratio (crank -> axle)               */
    double axle_inertia_kgm2; /* I_fw at the axle: trainer_inertia_kgm2      */
    double torque_cmd_Nm;  /* command of the last step, clamped, at the flywheel */
    double torque_lag_Nm;  /* actuator state T_a                                 */
    double torque_Nm;      /* applied over the last step, at the flywheel        */
    double limit_Nm;       /* T_lim at the flywheel speed of the last step      */
    double flywheel_rad_s; /* flywheel speed the last step started from         */
    double speed_m_s;      /* virtual speed at that time                        */
} ps_trainer;

/* Checks tp (ps_trainer_params_check) and p->gear_ratio, copies them and
 * sets the actuator to rest (torque 0). dt_s in [1e-6, 0.02] s.
 * PS_OK, PS_ERR_ARG (NULL), PS_ERR_NONFINITE, PS_ERR_RANGE. */
int ps_trainer_init(ps_trainer *tr, const ps_trainer_params *tp, const ps_params *p,
                    double dt_s);

/* Actuator back to rest (torque 0), parameters kept. */
void ps_trainer_reset(ps_trainer *tr);

/* Flywheel speed, rad/s, of the model's outputs (crank rate * gear * ratio). */
double ps_trainer_flywheel_rad_s(const ps_trainer *tr, const ps_outputs *now);

/* Virtual speed, m/s, of a flywheel speed. */
double ps_trainer_speed_m_s(const ps_trainer *tr, double flywheel_rad_s);

/* One step: the brake torque to apply over the next simulator step, given
 * the commanded flywheel torque (N*m, clamped to [0, brake_max]; NaN reads
 * as 0) and the outputs the step starts from. Returns the model input
 * (rear-axle torque, >= 0) and updates tr's fields. now not NULL. A
 * flywheel speed that is not finite (a crank rate of NaN or +-inf, which
 * no ps_sim_step gives) reads as 0: speed 0, brake limit 0, no brake
 * torque, where ps_trainer_brake_limit_Nm(inf) itself is brake_max. */
double ps_trainer_step(ps_trainer *tr, double torque_cmd_Nm, const ps_outputs *now);

#endif /* PEDALSIM_TRAINER_H */
