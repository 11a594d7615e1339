/*
 * loop_geometry.h - the pedal-loop geometry of docs/conventions.md computed
 * independently of src/ (for tests/test_model_constraint.c and
 * tests/test_model_project.c): the loop error phi = spindle - pedal point
 * of one leg and its first two time derivatives, from the segment angles,
 * rates and accelerations, with the segment lengths from ps_params_derive
 * and the rest from the parameter table; random states near the default
 * posture. Header-only.
 *
 *   spindle = hip + l1 e(thigh) + l2 e(shank) + R(foot) (spindle offset),
 *   pedal point = L_c (sin, cos)(crank) (the left one half a turn on),
 *   d/dt e(a) = e_perp(a) a', d/dt e_perp(a) = -e(a) a'.
 */
#ifndef PS_LOOP_GEOMETRY_H
#define PS_LOOP_GEOMETRY_H

#include <math.h>

#include "pedalsim/error.h"
#include "pedalsim/sim.h"

/* xorshift64: uniform in [lo, hi) */
static inline double lg_urand(unsigned long long *s, double lo, double hi)
{
    *s ^= *s << 13;
    *s ^= *s >> 7;
    *s ^= *s << 17;
    return lo + (hi - lo) * (double)(*s >> 11) * (1.0 / 9007199254740992.0);
}

/* R(a) (px, pz) */
static inline void lg_rotated(double a, double px, double pz, double out[2])
{
    out[0] = cos(a) * px - sin(a) * pz;
    out[1] = sin(a) * px + cos(a) * pz;
}

/* Loop error of one side and its first two time derivatives (frame
 * coordinates), from the segment angles a, rates r, accelerations acc
 * (thigh, shank, foot) and the crank angle, rate, acceleration. */
typedef struct {
    double phi[2], phid[2], phidd[2];
} loop_err;

static inline void lg_loop_error(const ps_params *p, const ps_derived *d, int side,
                                 const double a[3], const double r[3], const double acc[3],
                                 double th, double thd, double thdd, loop_err *o)
{
    const double l[2] = {d->thigh_length_m, d->shank_length_m};
    const double sg = side == 0 ? 1.0 : -1.0, lc = p->crank_length_m;
    double lev[3][2], k;
    int i, j;
    for (j = 0; j < 2; j++) {
        lev[j][0] = l[j] * cos(a[j]);
        lev[j][1] = l[j] * sin(a[j]);
    }
    lg_rotated(a[2], p->foot_pedal_x_m, p->foot_pedal_z_m, lev[2]);
    for (i = 0; i < 2; i++) {
        o->phi[i] = (i == 0 ? p->hip_x_m : p->hip_z_m) + lev[0][i] + lev[1][i] + lev[2][i];
        o->phid[i] = 0.0;
        o->phidd[i] = 0.0;
    }
    for (j = 0; j < 3; j++) {
        /* lever_perp = (-lever_z, lever_x) */
        o->phid[0] += -lev[j][1] * r[j];
        o->phid[1] += lev[j][0] * r[j];
        o->phidd[0] += -lev[j][1] * acc[j] - lev[j][0] * r[j] * r[j];
        o->phidd[1] += lev[j][0] * acc[j] - lev[j][1] * r[j] * r[j];
    }
    /* pedal point sg * lc * (sin th, cos th) */
    k = sg * lc;
    o->phi[0] -= k * sin(th);
    o->phi[1] -= k * cos(th);
    o->phid[0] -= k * cos(th) * thd;
    o->phid[1] -= -k * sin(th) * thd;
    o->phidd[0] -= k * (cos(th) * thdd - sin(th) * thd * thd);
    o->phidd[1] -= k * (-sin(th) * thdd - cos(th) * thd * thd);
}

/* A random state of `kind`: the default parameters with a random initial
 * crank angle, foot angles and cadence, then q off the manifold by up to
 * q_err (the gear, if any, too), rates off by up to 0.5 rad/s, random
 * activations. PS_OK or the error of ps_model_init / initial_state (a
 * posture out of reach: the caller draws again). */
static inline int lg_random_state(unsigned long long *s, ps_model_kind kind, ps_params *p,
                                  ps_model *m, double *x, double q_err)
{
    int i, rc;
    ps_params_default(p);
    p->init_crank_angle_rad = lg_urand(s, 0.0, 2.0 * M_PI);
    p->init_foot_angle_r_rad = lg_urand(s, -0.6, 0.1);
    p->init_foot_angle_l_rad = lg_urand(s, -0.6, 0.1);
    p->init_cadence_rpm = lg_urand(s, -30.0, 150.0);
    rc = ps_model_init(m, p, kind);
    if (rc == PS_OK) {
        rc = ps_model_initial_state(m, x);
    }
    if (rc != PS_OK) {
        return rc;
    }
    for (i = 0; i < m->nq; i++) {
        x[m->x_q + i] += lg_urand(s, -q_err, q_err);
        x[m->x_qd + i] += lg_urand(s, -0.5, 0.5);
    }
    for (i = 0; i < PS_N_GEN; i++) {
        x[m->x_act + i] = lg_urand(s, 0.0, 1.0);
    }
    return PS_OK;
}

/* |phi| (rate 0) or |phi'| (rate 1) of one side at state x. */
static inline double lg_side_error(const ps_params *p, const ps_model *m, const double *x,
                                   int side, int rate)
{
    const double zero[3] = {0.0, 0.0, 0.0};
    const double *q = x + m->x_q, *qd = x + m->x_qd;
    const int i0 = m->q_leg[side], ic = m->q_crank;
    loop_err e;
    lg_loop_error(p, &m->d, side, q + i0, qd + i0, zero, q[ic], qd[ic], 0.0, &e);
    return rate ? hypot(e.phid[0], e.phid[1]) : hypot(e.phi[0], e.phi[1]);
}

#endif /* PS_LOOP_GEOMETRY_H */
