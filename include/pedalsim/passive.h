/*
 * pedalsim/passive.h - passive (elastic) joint moments of the leg:
 * Riener & Edrich, "Identification of passive elastic joint moments in the
 * lower extremities", J Biomech 32 (1999) 539-544, exactly as docs/model.md
 * section 5 (0.150 in the last knee term; one public copy's 1.50 is a typo).
 *
 * What it does
 *   In Riener & Edrich's own variables (degrees; phi_H hip flexion +, phi_K
 *   knee flexion +, phi_A ankle PLANTARflexion +; moments N*m, M_H and M_K
 *   positive in flexion, M_A positive in plantarflexion):
 *     M_H = exp(1.4655 - 0.0034 phi_K - 0.0750 phi_H)
 *         - exp(1.3403 - 0.0226 phi_K + 0.0305 phi_H) + 8.072
 *     M_K = exp(1.800 - 0.0460 phi_A - 0.0352 phi_K + 0.0217 phi_H)
 *         - exp(-3.971 - 0.0004 phi_A + 0.0495 phi_K - 0.0128 phi_H)
 *         - 4.820 + exp(2.220 - 0.150 phi_K)
 *     M_A = exp(2.1016 - 0.0843 phi_A - 0.0176 phi_K)
 *         - exp(-7.9763 + 0.1949 phi_A + 0.0008 phi_K) - 1.792
 *   ps_passive_eval takes the model's joint angles in radians (hip flexion +,
 *   knee flexion +, ankle DORSIflexion +; docs/conventions.md) and returns the
 *   moments in the JOINT convention (positive in the direction of increasing
 *   joint angle): hip = M_H, knee = M_K, ankle = -M_A (phi_A = -dorsiflexion).
 *   Check values (hip 0, ankle 0): knee -4.5 N*m at 60 deg, -16.5 N*m at 130 deg.
 *
 * Domain
 *   The fit is valid over the measured ranges (roughly hip -20..+110 deg,
 *   knee 0..+130 deg, ankle -30..+50 deg plantarflexion). Outside, the
 *   exponentials grow quickly (e.g. at 30 deg dorsiflexion the ankle moment is
 *   already ~ -100 N*m): that is the intended joint-limit behaviour. To keep
 *   every output finite for every finite input (no inf - inf = NaN), each
 *   angle is clamped to [-PS_PASSIVE_ANGLE_LIMIT_RAD, +PS_PASSIVE_ANGLE_LIMIT_RAD]
 *   (+/- pi) before evaluation; beyond that the moments stay constant and the
 *   Jacobian is 0 in that angle. No joint of a cycling leg gets there.
 *
 * No potential: passive torques are NON-CONSERVATIVE here
 *   The moments are coupled (bi-articular muscles: hip depends on knee, knee on
 *   hip and ankle, ankle on knee). A joint-space potential V with tau = -dV/dq
 *   exists only if the Jacobian d tau_i / d q_j is symmetric. It is not: e.g.
 *   d M_H/d phi_K = -0.0034 e^(..) + 0.0226 e^(..) while
 *   d M_K/d phi_H = 0.0217 e^(..) + 0.0128 e^(..), and M_H has no phi_A term
 *   while M_K does. So the passive torques do net (positive or negative) work
 *   around a closed loop in joint space, e.g. over one pedal revolution
 *   (tests/test_passive.c measures +2.9 J net per revolution, against 6.3 J
 *   of gross passive work, on a pedal-like loop hip 60-100, knee 39-111,
 *   ankle -5..15 deg; the sign follows the direction of the loop). Consequence for energy accounting: the simulator must NOT
 *   treat the passive moments as a stored elastic energy; it counts them, like
 *   the active torques, as a non-conservative joint work input
 *     W_passive = integral of sum_j tau_passive_j * d(q_j)/dt dt
 *   (ps_outputs.work_in_J). ps_passive_power() returns that integrand.
 *
 * Memory and time
 *   No state. ps_passive_eval: 7 ps_exp calls; ps_passive_jacobian: the same
 *   7 exponentials plus a few multiplies. Reentrant.
 */
#ifndef PEDALSIM_PASSIVE_H
#define PEDALSIM_PASSIVE_H

/* Each angle is clamped to +/- this before evaluation (rad). */
#define PS_PASSIVE_ANGLE_LIMIT_RAD 3.14159265358979323846

/* Passive moments of one leg, N*m, joint convention (docs/conventions.md). */
typedef struct {
    double hip_Nm;   /* + flexing the hip          */
    double knee_Nm;  /* + flexing the knee         */
    double ankle_Nm; /* + dorsiflexing the ankle   */
} ps_passive_torques;

/* Moments at the given joint angles (rad, joint convention). out not NULL.
 * Finite for every finite input; NaN in gives NaN out. Cannot fail. */
void ps_passive_eval(double hip_flex_rad, double knee_flex_rad, double ankle_dorsi_rad,
                     ps_passive_torques *out);

/* Stiffness matrix J[i][j] = d tau_i / d q_j in N*m/rad, i, j = 0 hip,
 * 1 knee, 2 ankle (joint convention). Not symmetric (see "No potential").
 * 0 in a column whose angle is beyond the clamp. out and J not NULL. */
void ps_passive_jacobian(double hip_flex_rad, double knee_flex_rad, double ankle_dorsi_rad,
                         double J[3][3]);

/* Instantaneous power of the passive moments, W:
 * tau_hip*dhip + tau_knee*dknee + tau_ankle*dankle (rates in rad/s). */
double ps_passive_power(const ps_passive_torques *t, double hip_rate_rad_s,
                        double knee_rate_rad_s, double ankle_rate_rad_s);

#endif /* PEDALSIM_PASSIVE_H */
