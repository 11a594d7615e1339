/*
 * pedalsim/muscle.h - joint-torque "muscles": Anderson 2007 maximum voluntary
 * torque surfaces and first-order activation dynamics.
 *
 * What it does
 *   Each of the model's 12 torque generators (pedalsim/sim.h: one extensor
 *   and one flexor per hip, knee and ankle) produces
 *       T = a * T_max(theta, omega)
 *   where a in [0, 1] is its activation (a state, driven by the excitation u)
 *   and T_max is the maximum voluntary torque surface of Anderson, Madigan &
 *   Nussbaum, "Maximum voluntary joint torque as a function of joint angle and
 *   angular velocity: model development and application to the lower limb",
 *   J Biomech 40 (2007) 3105-3113:
 *
 *     T_max = s_F * C1 * m*g*h * f_l(theta) * f_v(omega)
 *     f_l   = cos(C2 * (theta - C3))      on its main lobe |C2*(theta-C3)| < pi/2,
 *             0 outside the lobe (the cosine is never allowed to come back
 *             positive further out, and never goes negative)
 *     concentric, w = omega / s_v >= 0:
 *       f_c(w) = (2*C4*C5 + w*(C5 - 3*C4)) / (2*C4*C5 + w*(2*C5 - 4*C4))
 *     eccentric, omega < 0 (the model as transcribed in RBDL's muscle addon and
 *     in docs/model.md section 3: the concentric curve mirrored, times a linear rise):
 *       f_v = f_c(|w|) * (1 + C6*|omega|)          [= f_c(-w) * (1 - C6*omega)]
 *     f_v is clamped to [0, PS_ANDERSON_FV_MAX] (= 1.5).
 *
 *   s_F (strength_scale) multiplies C1 (Jansen & McPhee 2018 used 1.5 for
 *   Olympic sprinters); s_v (velocity_scale) multiplies C4 and C5, which is
 *   the same as evaluating f_c at omega / s_v. The eccentric rise (1 + C6*|omega|)
 *   is not velocity-scaled (C6 is not named by the scale).
 *
 * Eccentric model - read this before interpreting eccentric torques
 *   This is the eccentric branch exactly as transcribed: the mirrored
 *   concentric curve times (1 + C6*|omega|). It stays near or BELOW isometric
 *   for several exertions (e.g. young-male knee extension: f_v(-1 rad/s) =
 *   0.90) and, for exertions with C5 < 3*C4, it reaches 0 at
 *   |w| = w_max like the concentric branch. Real muscle gives 1.2-1.8x
 *   isometric when lengthened; Jansen & McPhee describe eccentric ankle
 *   torque spiking above isometric. That spike is therefore NOT reproduced by
 *   this surface; it is a known limitation of the transcribed model.
 *
 * Continuity
 *   f_v is continuous at omega = 0 (both branches give 1) but not C1: the
 *   slope df_v/domega is (C4 - C5)/(2*C4*C5*s_v) (< 0) on the concentric side
 *   and (C5 - C4)/(2*C4*C5*s_v) - C6 on the eccentric side. For young-male
 *   ankle plantarflexion and knee extension f_v = 1 at omega = 0 is a local
 *   maximum: lengthening slowly it is below 1 (plantarflexion: 0.97 at
 *   -1 rad/s, above 1 only beyond 2.8 rad/s), shortening it falls steeply
 *   (0.85 at 0.5 rad/s). So a joint that turns from lengthening to
 *   shortening under an active generator gives a torque peak a few ms wide
 *   (the ergometer table's peak crank power, README "Results"). The other
 *   four exertions rise above 1 at once when lengthened. f_l is C0 at the
 *   lobe edges (value 0, slope jumps from -/+C2 to 0).
 *
 * Division safety ("derivative-safe" evaluation)
 *   With a = 2*C4*C5, b = C5 - 3*C4, d = 2*C5 - 4*C4 (all after velocity
 *   scaling) f_c(w) = (a + b*w) / (a + d*w) and f_c'(w) = a*(C4 - C5) / (a + d*w)^2.
 *   For coefficients that pass ps_anderson_check (C4 > 0, C5 > C4):
 *   - if d >= 0 (C5 >= 2*C4; true for every published young male/female row)
 *     the denominator is >= a > 0 for all w >= 0: no pole;
 *   - if d < 0 the denominator has a pole at w_p = a/(-d), but then also
 *     b < d < 0, so the numerator reaches 0 first, at
 *     w_max = a/(-b) = 2*C4*C5/(3*C4 - C5) < w_p. The evaluation returns
 *     f_c = 0 (and f_c' = 0) for w >= w_max WITHOUT evaluating the quotient,
 *     so the pole is never approached: on [0, w_max) the denominator stays
 *     >= a*(C5 - C4)/(3*C4 - C5) > 0.
 *   For w > 1 the quotient is evaluated as (a/w + b)/(a/w + d), so no
 *   intermediate overflows for any finite omega. |omega| is capped at
 *   PS_ANDERSON_OMEGA_CAP (1e6 rad/s, far beyond any joint) before use.
 *   Hence the torque-surface functions return a finite value for every
 *   finite input. (The activation functions are finite for any activation
 *   |a| < 1e300; a is a state in [0, 1].)
 *
 * Input ranges and clamps (the functions cannot fail; validate parameters
 * once with ps_anderson_check, e.g. in the parameter-table check)
 *   mgh_Nm in [0, PS_ANDERSON_MGH_MAX]; strength_scale in [0, PS_ANDERSON_SCALE_MAX];
 *   velocity_scale in [PS_ANDERSON_VSCALE_MIN, PS_ANDERSON_SCALE_MAX].
 *   Values outside these ranges are clamped into them (so the result stays
 *   finite and >= 0); ps_anderson_check reports them as PS_ERR_RANGE.
 *   NaN inputs give NaN (garbage in is not hidden).
 *
 * Memory and time
 *   No state, no statics besides the const coefficient tables. Each call is
 *   a handful of flops plus one ps_sincos;
 *   ps_activation_update calls ps_exp once.
 *
 * Who calls it when
 *   The model's right-hand side, once per generator per RK stage.
 *   Reentrant; no global state.
 */
#ifndef PEDALSIM_MUSCLE_H
#define PEDALSIM_MUSCLE_H

/* Clamp of f_v (docs/model.md section 3). */
#define PS_ANDERSON_FV_MAX 1.5
/* |omega| beyond this is treated as this (rad/s). */
#define PS_ANDERSON_OMEGA_CAP 1.0e6
/* Input clamps (see "Input ranges"). 1e5 N*m ~ 4000 kg * 9.81 * 2.5 m. */
#define PS_ANDERSON_MGH_MAX 1.0e5
#define PS_ANDERSON_SCALE_MAX 1.0e3
#define PS_ANDERSON_VSCALE_MIN 1.0e-3
/* Anderson's normalisation constant g, m/s^2. */
#define PS_ANDERSON_G 9.81
/* Default strength scale of Jansen & McPhee 2018 (C1 x 1.5). */
#define PS_ANDERSON_STRENGTH_DEFAULT 1.5
#define PS_ANDERSON_VELOCITY_DEFAULT 1.0

/* One exertion's coefficients (one row of Anderson 2007 Table 3). Units:
 * C1 dimensionless (torque / (m*g*h)), C2 dimensionless (rad/rad), C3 rad
 * (angle of peak isometric torque), C4, C5 rad/s (velocity at 75 % and 50 %
 * of isometric), C6 s/rad (eccentric rise). */
typedef struct {
    double c1, c2, c3, c4, c5, c6;
} ps_anderson_coef;

/* Exertion index, = joint * 2 + direction, matching the generator layout of
 * sim.h (PS_GEN_INDEX(side, joint, dir) = side*6 + exertion). */
typedef enum {
    PS_EX_HIP_EXT = 0,
    PS_EX_HIP_FLEX = 1,
    PS_EX_KNEE_EXT = 2,
    PS_EX_KNEE_FLEX = 3,
    PS_EX_ANKLE_PF = 4, /* plantarflexion (the ankle "extensor") */
    PS_EX_ANKLE_DF = 5, /* dorsiflexion (the ankle "flexor")     */
    PS_N_EXERTION = 6
} ps_exertion;

/* Anderson 2007 Table 3 means, indexed by ps_exertion.
 * Young male: the transcription in RBDL's muscle addon (docs/model.md section 3),
 * knee-extension C3 = 1.133 (another copy has 1.135) and plantarflexion
 * C3 = +0.408 (the physiologically consistent sign; another copy has -0.408).
 * Young female: docs/model.md section 3, same source table. */
extern const ps_anderson_coef ps_anderson_young_male[PS_N_EXERTION];
extern const ps_anderson_coef ps_anderson_young_female[PS_N_EXERTION];

/* Short name of an exertion ("hip extension", ...); "?" for a bad index. */
const char *ps_exertion_name(int exertion);

/* Validate one coefficient row and the scales: PS_OK, PS_ERR_ARG (c NULL),
 * PS_ERR_NONFINITE (any value non-finite), PS_ERR_RANGE (C1 outside [0, 10],
 * C2 outside (0, 100], |C3| > 2 pi, C4 <= 0, C5 <= C4 or C5 > 1e3, C6
 * outside [0, 100], strength_scale outside [0, PS_ANDERSON_SCALE_MAX],
 * velocity_scale outside [PS_ANDERSON_VSCALE_MIN, PS_ANDERSON_SCALE_MAX]). */
int ps_anderson_check(const ps_anderson_coef *c, double strength_scale, double velocity_scale);

/* Maximum voluntary torque of one exertion, N*m, >= 0 and finite.
 *   c:               coefficient row (must pass ps_anderson_check; not NULL)
 *   mgh_Nm:          body mass * PS_ANDERSON_G * stature, N*m
 *   strength_scale:  multiplies C1 (default PS_ANDERSON_STRENGTH_DEFAULT)
 *   velocity_scale:  multiplies C4 and C5 (default 1)
 *   theta_rad:       joint angle, hip flex +, knee flex +, ankle dorsi +,
 *                    0 at standing posture (docs/conventions.md)
 *   omega_rad_s:     joint angular velocity positive in the exertion's own
 *                    direction (hip extension: -d(hip_flexion)/dt, ...).
 * Isometric peak (theta = C3, omega = 0): strength_scale * C1 * mgh_Nm. */
double ps_anderson_tmax(const ps_anderson_coef *c, double mgh_Nm, double strength_scale,
                        double velocity_scale, double theta_rad, double omega_rad_s);

/* Factors of the surface, for inspection and tests. */
double ps_anderson_fl(const ps_anderson_coef *c, double theta_rad);  /* in [0, 1]   */
double ps_anderson_fv(const ps_anderson_coef *c, double velocity_scale,
                      double omega_rad_s);                            /* [0, 1.5]   */
/* Concentric f_v reaches 0 at w_max = 2*C4*C5/(3*C4 - C5) * velocity_scale
 * when C5 < 3*C4; returns that speed in rad/s, or 0 when f_v never reaches 0
 * (C5 >= 3*C4: f_v tends to (C5-3*C4)/(2*C5-4*C4) > 0). */
double ps_anderson_omega_max(const ps_anderson_coef *c, double velocity_scale);

/* Value and partial derivatives of T_max (derivative-safe evaluation). */
typedef struct {
    double tmax_Nm;        /* as ps_anderson_tmax                                  */
    double dtmax_dtheta;   /* N*m/rad; one-sided (from the theta+ side) at lobe edges */
    double dtmax_domega;   /* N*m/(rad/s); at omega = 0 the concentric (omega+) side;
                              0 wherever a clamp is active                          */
    double fl;             /* force-length factor, [0, 1]                          */
    double fv;             /* force-velocity factor, [0, PS_ANDERSON_FV_MAX]       */
} ps_anderson_out;

/* Same arguments as ps_anderson_tmax; fills *out (not NULL). Finite for every
 * finite input; never divides by a quantity that can approach 0. */
void ps_anderson_eval(const ps_anderson_coef *c, double mgh_Nm, double strength_scale,
                      double velocity_scale, double theta_rad, double omega_rad_s,
                      ps_anderson_out *out);

/* Activation dynamics (docs/model.md section 4) -----------------------------------
 * da/dt = (u - a) / tau, tau = tau_act_s when u > a, else tau_deact_s.
 * u is clamped to [0, 1]. Time constants below PS_ACT_TAU_MIN_S are treated as
 * PS_ACT_TAU_MIN_S (validate them with ps_activation_check).
 * Defaults: PS_ACT_TAU_ACT_DEFAULT_S = 0.010 s, PS_ACT_TAU_DEACT_DEFAULT_S =
 * 0.040 s (OpenSim Millard2012 defaults; docs/model.md section 4). */
#define PS_ACT_TAU_MIN_S 1.0e-6
#define PS_ACT_TAU_ACT_DEFAULT_S 0.010
#define PS_ACT_TAU_DEACT_DEFAULT_S 0.040

/* PS_OK, PS_ERR_NONFINITE or PS_ERR_RANGE (a tau below PS_ACT_TAU_MIN_S). */
int ps_activation_check(double tau_act_s, double tau_deact_s);

/* da/dt in 1/s. */
double ps_activation_rate(double a, double u, double tau_act_s, double tau_deact_s);

/* Exact solution after dt_s with u held constant: a+ = u + (a - u)*exp(-dt/tau).
 * (a never crosses u, so tau does not switch within the step.) dt_s <= 0
 * returns a unchanged. Result in [min(a,u), max(a,u)]; in [0, 1] when a is. */
double ps_activation_update(double a, double u, double tau_act_s, double tau_deact_s,
                            double dt_s);

#endif /* PEDALSIM_MUSCLE_H */
