/*
 * model_internal.h - shared internals of the model (src/model_*.c only):
 * per-leg kinematics, the assembled equations of one evaluation, the small
 * dense solvers.
 */
#ifndef PS_MODEL_INTERNAL_H
#define PS_MODEL_INTERNAL_H

#include "pedalsim/model.h"

#define PS_PI 3.14159265358979323846

/* Kinematics of one leg at one state (frame coordinates). */
typedef struct {
    double e1[2], e2[2];   /* thigh, shank unit vectors (distal)              */
    double gp[2], gc[2];   /* R(alpha_foot) * spindle, R(alpha_foot) * foot COM */
    double knee[2], ankle[2], pin[2];
    double pc[2], dpc[2];  /* crank pedal point and d/d(crank angle)          */
    double p[3][2];        /* COM of thigh, shank, foot                       */
    double jl[2][3];       /* d phi / d(thigh, shank, foot)                   */
    double jc[2];          /* d phi / d crank                                 */
    double phi[2], phid[2];/* loop error and its rate                         */
    double bias[2];        /* J' q'                                           */
    double s3, c3, st, ct; /* sin, cos of the foot angle and of the crank angle */
} ps_leg_kin;

/* Hub system size bound: hub coordinates + gear multiplier. */
#define PS_HUB_MAX (PS_MODEL_MAX_HUB + 1)

/* Everything one evaluation assembles before the solve. */
typedef struct {
    ps_leg_kin leg[PS_N_SIDE];
    double sp, cp;                     /* sin, cos of pitch (0, 1 off-track)  */
    double a[PS_N_SIDE][3][3];         /* leg mass blocks                     */
    double c[PS_N_SIDE][3][3];         /* leg x (x, z, pitch) coupling        */
    double mhh[PS_MODEL_MAX_HUB][PS_MODEL_MAX_HUB];
    double q[PS_MODEL_MAX_Q];          /* generalised forces                  */
    double s_tot[2], m_tot;            /* first moment (frame coords), mass of
                                          everything that moves with the frame */
    double phig, phigd;                /* gear error and rate                 */
} ps_model_sys;

/* Leg sines/cosines and kinematics (positions, Jacobian, loop error, bias).
 * qd may be NULL (velocity terms skipped); crank_sc = (sin, cos) of the
 * crank angle, or NULL to compute it. */
void ps_model_leg_kin(const ps_model *m, int side, const double *q, const double *qd,
                      const double crank_sc[2], ps_leg_kin *k);

/* The same from given (sin, cos) of thigh, shank, foot and crank angle. */
void ps_model_leg_kin_sc(const ps_model *m, int side, const double *qd,
                         const double sc[4][2], ps_leg_kin *k);

/* Energy (kinetic + gravity + tyre springs) of an assembled system. */
double ps_model_energy_sys(const ps_model *m, const ps_model_sys *s, const double *q,
                           const double *qd);

/* Max |phi| and |phi'| over the pedal pins of an assembled system. */
void ps_model_sys_constraint(const ps_model_sys *s, double *pos_m, double *vel_m_s);

/* Assembles mass blocks and the inertial + gravity generalised forces. */
void ps_model_assemble(const ps_model *m, const double *q, const double *qd, ps_model_sys *s);

/* Kinetic energy 0.5 q'^T M q' from an assembled system. */
double ps_model_kinetic(const ps_model *m, const ps_model_sys *s, const double *qd);

/* Gravity potential of an assembled system at q. */
double ps_model_potential(const ps_model *m, const ps_model_sys *s, const double *q);

/* Applied forces (joint torques, tyres, friction, brake) added to s->q;
 * fills the torque/tyre fields and power_W[] of ev, and tyre rates. */
void ps_model_forces(const ps_model *m, const double *x, const ps_inputs *in,
                     double crank_torque_ext_Nm, ps_model_sys *s, ps_model_eval *ev,
                     double *tyre_rate);

/* ps_model_deriv with an extra external torque on the crank (pedalling +). */
int ps_model_deriv_ext(const ps_model *m, const double *x, const ps_inputs *in,
                       double crank_torque_ext_Nm, double *xdot, ps_model_eval *ev);

/* Solves the constrained equations; fills ev->qdd, ev->lambda,
 * ev->crank_torque_Nm, ev->drive_branch, ev->min_pivot and the drive-loss /
 * constraint powers. PS_OK or PS_ERR_SINGULAR. */
int ps_model_solve(const ps_model *m, const double *qd, ps_model_sys *s, ps_model_eval *ev);

/* Projection (model.h ps_model_project) that also returns the loop error
 * and the energy of x before it is changed (either pointer may be NULL). */
int ps_model_project_ex(const ps_model *m, double *x, double *drift_m, double *energy_before_J);


/* Smooth sign w / sqrt(w^2 + w0^2). */
double ps_model_smooth_sign(double w, double w0);

/* Inverse kinematics of one leg: crank angle, absolute foot angle ->
 * thigh and shank angles (knee-forward branch), wrapped so that hip, knee
 * and ankle angles are in (-pi, pi]. PS_OK or PS_ERR_RANGE (out of reach). */
int ps_model_leg_ik(const ps_model *m, int side, double crank_rad, double foot_rad,
                    double angle_out[3]);

/* Leg rates from the crank rate and the foot's absolute rate (loop velocity
 * constraint solved for thigh and shank), written into qd. q must hold the
 * leg's closed-loop angles. PS_OK or PS_ERR_SINGULAR (straight leg in line
 * with the spindle offset). */
int ps_model_leg_rates(const ps_model *m, int side, const double *q, double crank_rate,
                       double foot_rate, double *qd);

#endif /* PS_MODEL_INTERNAL_H */
