/*
 * trainer_loop.h - the closed loop of the trainer unit tests, in-process
 * and without CAN: trainer model (ps_sim) + trainer plant (trainer.h) +
 * brake control law (trainer_ctl.h) + rider (rider.h), RK4 at 1 kHz.
 * The rider uses the ergometer table's map (tl_rider_init).
 * Each step: per-revolution meter, control law, plant, rider, model step.
 * Completed revolutions are recorded (time, mean power, mean cadence,
 * mean brake power at the flywheel) for the checks.
 * Header-only, for tests/test_erg.c and tests/test_rider.c.
 */
#ifndef PS_TRAINER_LOOP_H
#define PS_TRAINER_LOOP_H

#include <math.h>
#include <string.h>

#include "pedalsim/error.h"
#include "pedalsim/rider.h"
#include "pedalsim/sim.h"
#include "pedalsim/table.h"
#include "pedalsim/trainer.h"
#include "pedalsim/trainer_ctl.h"

#define TL_MAX_REV 4000

typedef struct {
    ps_params p;
    ps_trainer_params tp;
    ps_erg_params ep;
    ps_rider_params rp;
    ps_sim sim;
    ps_trainer tr;
    ps_brake_ctl bc;
    ps_rider rider;
    ps_rev_meter rm, bm;
    ps_outputs out;
    ps_brake_cmd cmd;
    ps_rider_target tg;
    double dt, t, brake_axle_Nm, min_cadence_rpm;
    int rc, released_seen, guard_seen;
    int n_rev;
    double rev_t[TL_MAX_REV], rev_P[TL_MAX_REV], rev_cad[TL_MAX_REV], rev_Pb[TL_MAX_REV];
    double rev_v[TL_MAX_REV], rev_eff[TL_MAX_REV];
} tl_loop;

/* The rider's pattern, as pedalsim run's rider uses it
 * (targets/linux/rider_source.c): the ergometer table's crank-angle x
 * cadence map when the build has one, else the built-in pattern. */
static inline int tl_rider_init(tl_loop *L)
{
    const ps_table_map *m = ps_table_builtin_map(PS_MODEL_ERGOMETER);
    if (m != NULL) {
        return ps_rider_init(&L->rider, &L->rp, ps_rider_pattern_map, m);
    }
    return ps_rider_init(&L->rider, &L->rp, ps_rider_pattern_builtin, &L->p);
}

/* Defaults everywhere; gear_ratio; rider at full ceiling, cadence 90, ERG
 * 200 W. Returns PS_OK or the first failing init. */
static inline int tl_init(tl_loop *L, double gear_ratio)
{
    int rc;
    memset(L, 0, sizeof *L);
    ps_params_default(&L->p);
    L->p.gear_ratio = gear_ratio;
    ps_trainer_params_default(&L->tp);
    ps_erg_params_default(&L->ep);
    ps_rider_params_default(&L->rp);
    L->dt = 1e-3;
    rc = ps_sim_init(&L->sim, &L->p, PS_MODEL_TRAINER, L->dt, 3 /* PS_RK_RK4 */);
    if (rc == PS_OK) {
        rc = ps_trainer_init(&L->tr, &L->tp, &L->p, L->dt);
    }
    if (rc == PS_OK) {
        rc = ps_brake_ctl_init(&L->bc, &L->tp, &L->ep, L->tr.axle_inertia_kgm2);
    }
    if (rc == PS_OK) {
        rc = tl_rider_init(L);
    }
    ps_rev_meter_reset(&L->rm);
    ps_rev_meter_reset(&L->bm);
    ps_road_from_params(&L->cmd.road, &L->tp, &L->p);
    L->cmd.mode = PS_BRAKE_ERG;
    L->cmd.erg_power_W = 200.0;
    L->tg.effort_max = 1.0;
    L->tg.cadence_rpm = 90.0;
    L->out = *ps_sim_outputs(&L->sim);
    L->min_cadence_rpm = 1e9;
    L->rc = rc;
    return rc;
}

/* Re-initialises the controller and rider after a parameter change. */
static inline int tl_reconfigure(tl_loop *L)
{
    int rc = ps_brake_ctl_init(&L->bc, &L->tp, &L->ep, L->tr.axle_inertia_kgm2);
    if (rc == PS_OK) {
        rc = tl_rider_init(L);
    }
    return rc;
}

static inline int tl_step(tl_loop *L)
{
    ps_brake_meas m;
    ps_inputs in;
    double tq;
    int rev, rc;
    if (L->rc != PS_OK) {
        return L->rc;
    }
    rev = ps_rev_meter_add(&L->rm, L->out.crank_angle_rad, L->out.crank_power_W, L->dt);
    (void)ps_rev_meter_add(&L->bm, L->out.crank_angle_rad,
                           L->tr.torque_Nm * L->tr.flywheel_rad_s, L->dt);
    if (rev && L->n_rev < TL_MAX_REV) {
        L->rev_t[L->n_rev] = L->t;
        L->rev_P[L->n_rev] = L->rm.rev_power_W;
        L->rev_cad[L->n_rev] = 60.0 / L->rm.rev_time_s;
        L->rev_Pb[L->n_rev] = L->bm.rev_power_W;
        L->rev_v[L->n_rev] =
            2.0 * M_PI * L->p.gear_ratio * L->tp.trainer_wheel_radius_m / L->rm.rev_time_s;
        L->rev_eff[L->n_rev] = L->rider.effort;
        L->n_rev++;
    }
    m.dt_s = L->dt;
    m.cadence_rpm = L->out.cadence_rpm;
    m.flywheel_rad_s = ps_trainer_flywheel_rad_s(&L->tr, &L->out);
    m.limit_Nm = ps_trainer_brake_limit_Nm(&L->tp, m.flywheel_rad_s);
    m.rev_new = rev;
    m.rev_power_W = L->rm.rev_power_W;
    m.rev_time_s = L->rm.rev_time_s;
    rc = ps_brake_ctl_step(&L->bc, &L->cmd, &m, &tq);
    if (rc == PS_OK) {
        L->brake_axle_Nm = ps_trainer_step(&L->tr, tq, &L->out);
        memset(&in, 0, sizeof in);
        rc = ps_rider_step(&L->rider, &L->tg, &L->out, L->dt, in.u);
        in.brake_torque_Nm = L->brake_axle_Nm;
    }
    if (rc == PS_OK) {
        rc = ps_sim_step(&L->sim, &in, &L->out);
    }
    L->released_seen |= ps_brake_ctl_released(&L->bc);
    L->guard_seen |= ps_brake_ctl_guard(&L->bc);
    L->t += L->dt;
    L->rc = rc;
    return rc;
}

/* Runs until time t_end_s (or an error). */
static inline int tl_run_to(tl_loop *L, double t_end_s)
{
    while (L->rc == PS_OK && L->t < t_end_s - 0.5 * L->dt) {
        if (tl_step(L) == PS_OK && L->out.cadence_rpm < L->min_cadence_rpm && L->t > 5.0) {
            L->min_cadence_rpm = L->out.cadence_rpm;
        }
    }
    return L->rc;
}

/* Statistics of the recorded revolutions ending in [t0, t1]. */
typedef struct {
    int n;
    double mean, min, max, sd;
} tl_stats;

static inline tl_stats tl_rev_stats(const tl_loop *L, const double *v, double t0, double t1)
{
    tl_stats s = {0, 0.0, 1e300, -1e300, 0.0};
    double sum = 0.0, sq = 0.0;
    int i;
    for (i = 0; i < L->n_rev; i++) {
        if (L->rev_t[i] >= t0 && L->rev_t[i] <= t1) {
            s.n++;
            sum += v[i];
            sq += v[i] * v[i];
            if (v[i] < s.min) {
                s.min = v[i];
            }
            if (v[i] > s.max) {
                s.max = v[i];
            }
        }
    }
    if (s.n > 0) {
        s.mean = sum / s.n;
        s.sd = sqrt(fmax(0.0, sq / s.n - s.mean * s.mean));
    }
    return s;
}

#endif /* PS_TRAINER_LOOP_H */
