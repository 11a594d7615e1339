/*
 * pedalsim/rider.h - the rider of long sessions: an excitation pattern
 * scaled by an effort level, with an effort controller that holds a target
 * cadence or a target power, within the rider's physical limits.
 *
 * What it does
 *   Once per simulator step the rider turns the state the step starts from
 *   (crank angle, cadence, crank power) into the 12 excitations:
 *       u[g] = effort * pattern_g(crank angle, cadence),   effort in [0, 1]
 *   The pattern is a callback: the crank-angle x cadence optimal-table map
 *   (pedalsim/table.h ps_table_map_u) when the build has one, otherwise the
 *   built-in crank-angle-phased pattern (pedalsim/excitation.h; adapter
 *   ps_rider_pattern_builtin below). Every pattern value is in [0, 1], so u
 *   is too.
 *
 * The effort controller (targets in ps_rider_target)
 *   FIXED    (cadence 0, power 0): effort = effort_max.
 *   CADENCE  (cadence > 0): PI on the cadence error, e = target - c_f, where
 *            c_f is the mean cadence over the last half crank revolution
 *            (one stroke of each leg: the time the crank took for the last
 *            180 deg, from the times it crossed 36 boundaries 5 deg apart,
 *            interpolated within the step; the window ends at the current
 *            angle, so c_f falls at once when the crank slows or stops).
 *            The cadence ripple of the strokes (several rpm at 100 W) is
 *            not something a rider fights: a controller on the raw cadence
 *            modulates the effort within the stroke (with kp 0.3 /rpm it
 *            swung between 0.05 and 0.4 every stroke at 100 W). Half a
 *            revolution cancels the two legs' stroke ripple exactly and
 *            costs a quarter revolution of delay; a full revolution would
 *            also cancel left/right differences but its delay makes the
 *            loop oscillate at 50 rpm. Before the first half revolution,
 *            and after the crank turned backwards, c_f is the cadence
 *            low-passed with cadence_tau_s. The target is the cadence
 *            reference: it follows a new target cadence at most
 *            cadence_rate_rpm_s (a rider changes cadence over a few
 *            seconds; a step from 90 to 50 rpm would otherwise make the PI
 *            drop the effort to its floor and undershoot); the reference
 *            is kept between the filtered cadence and the target, so it
 *            never runs ahead of a target the rider cannot reach (no
 *            windup of the ramp either):
 *                effort = kp_cad * e + I,   dI/dt = ki_cad * e,
 *            updated every step.
 *   POWER    (cadence 0, power > 0): PI on the per-revolution mean crank
 *            power (ps_rev_meter, trainer_ctl.h), updated at each completed
 *            revolution: e = target - P_rev, I += ki_pow * e * T_rev,
 *            effort = kp_pow * e + I, held until the next revolution.
 *   Anti-windup (conditional integration): of an update's increment of I
 *   only the part that brings kp * e + I up to the ceiling (with a positive
 *   increment) or down to the floor (with a negative one) is kept, and the
 *   effort is then that bound; I itself is kept inside [effort_min,
 *   effort_max], and otherwise the effort is kp * e + I clamped to it. So a
 *   saturated controller stores no excess, sits exactly at the ceiling
 *   (also when the error stays small and constant) and comes off it as
 *   soon as the error changes sign.
 *   Start-up: I starts at start_effort * effort_max (default full effort),
 *   so the rider gets going from rest at its maximum and the controller
 *   backs off as the cadence approaches the target.
 *
 * Physical limits, and a target that cannot be reached
 *   effort_max <= 1 is the rider's ceiling (1 = maximal voluntary
 *   activation of every generator; the command's effort level may lower it).
 *   The torque at a given effort falls with cadence (Anderson 2007
 *   force-velocity, in the model) and the load may exceed what the rider can
 *   give. Then the effort sits at effort_max, the integrator does not wind
 *   up, and the cadence (or power) settles where the rider's maximum meets
 *   the load, below the target; the rider never stops pedalling by itself.
 *   After limit_s at the ceiling with the error still positive, `limited`
 *   is set (with limit_s = 0 at the first such step; never in FIXED mode),
 *   and cleared at the first step where the effort is off the ceiling or
 *   the error is no longer positive. If the load
 *   exceeds the rider's maximum torque at any cadence, the crank stalls
 *   (cadence falls to 0): that is the physics, not a fault of the rider
 *   model; trainer controllers must handle it (trainer_ctl.h "spiral of
 *   death").
 *
 * Memory and time
 *   ps_rider is about 600 bytes, caller-owned; a step costs the pattern
 *   (e.g. 12 ps_cos for the built-in one) and a few flops. No statics, no
 *   clock: dt is the simulator step.
 *
 * Who calls it when
 *   ps_rider_init() with the simulator, ps_rider_reset() at every simulator
 *   re-initialisation, ps_rider_step() once per step before ps_sim_step
 *   with the outputs of the previous step (ps_sim_outputs after init).
 */
#ifndef PEDALSIM_RIDER_H
#define PEDALSIM_RIDER_H

#include "pedalsim/params.h"
#include "pedalsim/sim.h"
#include "pedalsim/trainer_ctl.h"

/* Excitation pattern: fills u[12] (each in [0, 1]) for the right crank
 * angle crank_rad (unwrapped) and cadence_rpm. ctx is the pattern's data. */
typedef void (*ps_rider_pattern_fn)(const void *ctx, double crank_rad, double cadence_rpm,
                                    double u[PS_N_GEN]);

/* The built-in pattern (excitation.h) as a ps_rider_pattern_fn; ctx is a
 * const ps_params * (its exc_* parameters). */
void ps_rider_pattern_builtin(const void *ctx, double crank_rad, double cadence_rpm,
                              double u[PS_N_GEN]);

/* The crank-angle x cadence optimal-table map (table.h ps_table_map_u) as a
 * ps_rider_pattern_fn; ctx is a const ps_table_map * that passed
 * ps_table_map_check. */
void ps_rider_pattern_map(const void *ctx, double crank_rad, double cadence_rpm,
                          double u[PS_N_GEN]);

typedef struct {
    double kp_cad_1_rpm;     /* effort per rpm of cadence error, [0, 1]          */
    double ki_cad_1_rpm_s;   /* effort per rpm*s, [0, 1]                          */
    double kp_pow_1_W;       /* effort per W of power error, [0, 0.1]             */
    double ki_pow_1_W_s;     /* effort per W*s, [0, 0.1]                          */
    double effort_min;       /* floor while controlling, [0, 1]                   */
    double start_effort;     /* initial integrator, fraction of effort_max, [0, 1] */
    double cadence_tau_s;    /* cadence low-pass, s, [0, 10]                      */
    double cadence_rate_rpm_s; /* slew rate of the cadence reference, rpm/s,
                                  [0, 1e4] (0 = steps at once)                   */
    double limit_s;          /* time at the ceiling before `limited`, s, [0, 600] */
} ps_rider_params;

/* Defaults (est., tuned in tests/test_rider.c and tests/test_erg.c against
 * the trainer model with the ergometer table's map): kp_cad 0.1 /rpm,
 * ki_cad 0.05 /(rpm s), kp_pow 2e-4 /W, ki_pow 4e-4 /(W s), effort_min
 * 0.08, start_effort 1, cadence_tau 0.2 s, cadence_rate 10 rpm/s,
 * limit_s 3 s. The power gains keep the per-revolution loop gain
 * (kp_pow + ki_pow T_rev) x dP/d(effort) well below 1: with the ergometer
 * table dP/d(effort) is about 1100 W at 300 W and 84 rpm, and 5e-4 / 1e-3
 * made the revolutions alternate between 86 and 514 W.
 * effort_min 0.08 is a model limit, not a preference: below about 0.06 the
 * legs go nearly limp, and at 90+ rpm the model's legs (Riener-Edrich
 * passive moments, no joint damping, pedalsim/passive.h "No potential")
 * can fold through the straight knee into hyperextension and drive the
 * crank backwards; 0.08 keeps enough tone (tests/test_rider.c checks a
 * 1-N*m load at the floor). So the lowest power the rider holds at 90 rpm
 * is about 60 W: below it the cadence rises above the target. */
void ps_rider_params_default(ps_rider_params *rp);

/* PS_OK, PS_ERR_ARG, PS_ERR_NONFINITE, PS_ERR_RANGE (ranges above). */
int ps_rider_params_check(const ps_rider_params *rp);

/* What the rider is asked to do (from the command line, Control frames or a
 * scenario). */
typedef struct {
    double effort_max;        /* effort level: FIXED effort, else the ceiling, [0, 1] */
    double cadence_rpm;       /* target cadence, 0 = none, [0, 250]            */
    double power_W;           /* target crank power (with cadence 0), 0 = none,
                                 [0, 4000]                                      */
} ps_rider_target;

/* Crank-angle bins of the cadence window: half a revolution in 5-degree
 * steps. */
#define PS_RIDER_WIN_BINS 36

#define PS_RIDER_FIXED 0
#define PS_RIDER_CADENCE 1
#define PS_RIDER_POWER 2

typedef struct {
    ps_rider_params rp;
    ps_rider_pattern_fn pattern;
    const void *pattern_ctx;
    int mode;              /* PS_RIDER_* of the last step                     */
    double effort;         /* applied in the last step                        */
    double i;              /* integrator                                      */
    double e;              /* last error (rpm or W)                           */
    double cad_f;          /* filtered cadence, rpm                           */
    double cad_ref;        /* cadence reference (slewed target), rpm          */
    double sat_t_s;        /* time at the ceiling with a positive error        */
    int limited;
    int fresh;             /* no step since reset                             */
    ps_rev_meter meter;    /* per-revolution power (POWER)                    */
    /* the half-revolution cadence window (c_f above) */
    double t_s;            /* time of the outputs of the next step, s        */
    double prev_t_s;       /* time of the last step's outputs, s             */
    double prev_angle_rad; /* crank angle of the last step's outputs         */
    double bin_angle_rad;  /* last 5-degree boundary crossed, rad            */
    int slot;              /* its slot in bin_t                              */
    int n_cross;           /* boundaries recorded since the restart, <= N+1  */
    double bin_t[PS_RIDER_WIN_BINS + 1]; /* times of the last N+1 boundaries */
} ps_rider;

/* Checks rp, stores the pattern (NULL: error) and resets. PS_OK,
 * PS_ERR_ARG, PS_ERR_NONFINITE, PS_ERR_RANGE. */
int ps_rider_init(ps_rider *r, const ps_rider_params *rp, ps_rider_pattern_fn pattern,
                  const void *pattern_ctx);

/* Back to the start-up state (integrator at start_effort, filters empty). */
void ps_rider_reset(ps_rider *r);

/* One step of dt_s from the outputs `now` the step starts from: fills u[12]
 * and returns PS_OK; PS_ERR_ARG (NULL), PS_ERR_RANGE (a target out of range,
 * dt not in (0, 1]) with u set to 0 and the state unchanged. */
int ps_rider_step(ps_rider *r, const ps_rider_target *t, const ps_outputs *now, double dt_s,
                  double u[PS_N_GEN]);

#endif /* PEDALSIM_RIDER_H */
