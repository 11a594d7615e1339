/*
 * pedalsim/tyre.h - tyre-road contact of one wheel (docs/model.md section 7):
 * vertical spring-damper, longitudinal Pacejka Magic Formula, transient slip
 * with a constant relaxation length and MF-Tyre style low-speed damping.
 *
 * What it does
 *   Pure functions of the contact kinematics and one state per tyre, the
 *   contact-patch deflection u (m), which the simulator integrates with the
 *   rest of its state (du/dt from ps_tyre_deflection_rate). Planar, no lateral
 *   force, no camber, no combined slip.
 *
 * Sign conventions (match docs/conventions.md: x forward, wheel spin + forward)
 *   slip_speed_m_s  v_s = r_e*Omega - V_x: + when the tread moves backward
 *                   relative to the ground faster than the hub moves forward
 *                   (driving, wheel spin); - when braking / dragged.
 *   vx_m_s          V_x: forward speed of the wheel centre over the ground.
 *   fx              force of the GROUND ON THE TYRE along +x (forward);
 *                   the wheel receives the torque -r_e*fx about its spin axis
 *                   and the frame/wheel centre the force +fx.
 *   Power the tyre takes from the multibody system: fx * v_s (>= 0 when
 *   sliding; see "Energy").
 *
 * Vertical (ps_tyre_normal_force)
 *   penetration_m d = undeformed radius - centre height (+ = compressed),
 *   penetration_rate_m_s = dd/dt.  F_z = max(0, k*d + c*ramp(d)*dd/dt) for
 *   d > 0, 0 for d <= 0, ramp(d) = min(1, d/damping_ramp_m) (1 if the ramp is
 *   0). F_z >= 0 always: the ground pushes, never pulls (no sticking). The
 *   ramp makes F_z continuous at contact onset (a plain spring-damper jumps to
 *   c*dd/dt at first touch); at the static deflection (~4 mm rear) the
 *   damper is fully active so the small-oscillation model is the linear one.
 *
 * Longitudinal Magic Formula (ps_tyre_mf)
 *   F_x = F_z * D * sin(C * atan(B*k - E*(B*k - atan(B*k)))), k clamped to
 *   |k| <= kappa_max. Slip stiffness C_Fk = B*C*D*F_z (N per unit slip).
 *   Requires 0 < C < 2 (no force reversal at large slip), E <= 1 (the inner
 *   function is then increasing), B, D > 0. For C > 1 the force peaks at
 *   D*F_z at the slip kappa_pk where B*k - E*(B*k - atan(B*k)) = tan(pi/(2C))
 *   (defaults: kappa_pk = 0.180).
 *
 * Transient slip (ps_tyre_deflection_rate)
 *   du/dt = v_s - (|V_x|/sigma) * u,   kappa' = u / sigma.
 *   Nothing divides by speed: at standstill the tyre is a spring of
 *   stiffness C_Fk/sigma (N/m) between tread and ground.
 *   Wind-up limit (Pacejka, Tire and Vehicle Dynamics, 3rd ed. 2012,
 *   section 7.2.2: below the low-speed threshold the slip state is not
 *   allowed to grow once the contact slides): when |u| >= sigma*kappa_lim(V_x)
 *   and du/dt would increase |u|, du/dt = 0. kappa_lim blends from the
 *   sliding slip kappa_sl = 3/(B*C) (= 3*D*F_z/C_Fk, the book's criterion;
 *   0.158 by default) at standstill to kappa_max at |V_x| >= v_low with the
 *   same weight w(V_x) as the damping below, so it is continuous in V_x.
 *   Without it a wheel spun at standstill winds u up without bound (and then
 *   springs back with a large stored energy).
 *   In the air (F_z = 0) there is no ground to wind the tread up against:
 *     du/dt = -(|V_x|/sigma) * u - u / PS_TYRE_AIR_RELAX_S
 *   (the unloaded tread springs back; 10 ms, est.: the deflection of a
 *   carcass whose modes are tens of Hz; slow enough for RK4: |lambda*dt| =
 *   0.13 at 1 ms and 9 m/s, 0.33 at 2.5 ms). Without it a wheel that
 *   spins up or down in the air winds u up to sigma*kappa_max, and the
 *   touch-down releases W(u) as energy the multibody system never gave
 *   (52 J for a rear tyre spun 1 m/s over its hub's speed for 0.5 s, then
 *   landed at 640 N; tests/test_tyre.c). F_z and fx are continuous at
 *   lift-off and touch-down, du/dt is not (as at the wind-up limit).
 *
 * Low-speed damping (ps_tyre_fx)
 *   MF-Tyre (Pacejka 2012, ch. 8; as implemented in public MF 5.2 / 6.x
 *   codes): for |V_x| <= V_low the slip fed to the Magic Formula is
 *     kappa_d = kappa' + k_Vlow * v_s / C_Fk,
 *     k_Vlow = 0.5 * k_Vlow0 * (1 + cos(pi*|V_x|/V_low)),  0 above V_low
 *   (their V_sx = V_x - r*Omega = -v_s), with k_Vlow0 a constant in N*s/m
 *   (770 N*s/m suggested for a car tyre, book Table 8.4). The weight
 *   w = k_Vlow/k_Vlow0 is C1-continuous at |V_x| = V_low (value and slope 0).
 *   pedalsim scales k_Vlow0 with the load: k_Vlow0 = vlow_damping_s_m * F_z,
 *   so that kappa_d = kappa' + w * (vlow_damping_s_m / (B*C*D)) * v_s:
 *   - nothing divides by F_z (MF-Tyre needs a floor on C_Fk; here F_z = 0
 *     simply gives no force);
 *   - the damping ratio of the standstill modes is about load-independent,
 *     while a constant k_Vlow0 large enough for the rear over-damps the
 *     light front wheel's spin mode and pushes its eigenvalue towards the
 *     RK4 stability limit at 1 kHz (numbers below).
 *   Dissipativity: beyond the force peak a larger slip gives LESS force, so
 *   MF(kappa_d) could fall below MF(kappa') and the "damper" would create
 *   energy. pedalsim therefore uses the monotone envelope: the force is the
 *   maximum of MF over [kappa', kappa_d] when v_s > 0 (minimum when v_s < 0),
 *   i.e. MF(kappa_d) before the peak, D*F_z once kappa_d passes it, MF(kappa')
 *   if kappa' is already past it. It equals MF-Tyre's value whenever the
 *   slips are below the peak (the normal case), is continuous, and makes
 *   (fx - MF(kappa'))*v_s >= 0.
 *
 * Low-speed damping design (defaults, the standstill modes of the track bike)
 *   Slip stiffness C_Fk = B*C*D*F_z = 17.1*F_z; tyre spring k_x = C_Fk/sigma.
 *   Rear static load F_z ~ 640 N (about 70 % of the 93 kg rider + bike
 *   weight; est.): C_Fk = 10 944 N, k_x = 36 480 N/m. Front F_z ~ 270 N:
 *   k_x = 15 390 N/m.
 *   Mode A, wheel held (crank/legs static), bike + rider M = 90 kg on the rear
 *   tyre spring: omega_n = sqrt(k_x/M) = 20.1 rad/s (3.2 Hz). With damping
 *   c = k_Vlow0 = vlow_damping_s_m * F_z:
 *     zeta_A = c / (2*sqrt(k_x*M)) = (vlow_damping_s_m/2) * sqrt(F_z*sigma/(B*C*D*M))
 *            = 0.177 * vlow_damping_s_m   (F_z = 640 N; 0.211 * at F_z = 912 N)
 *   Default vlow_damping_s_m = 3.0 s/m: c = 1920 N*s/m, zeta_A = 0.53 (0.63
 *   with all the weight on the rear). Without it zeta_A = 0 at standstill
 *   and only |V_x|/(2*sigma*omega_n) = 0.083 per m/s of speed.
 *   Mode B, wheel spin against the tyre spring (bike ~ fixed): rear effective
 *   mass at the contact (I_wheel + I_crank,legs/G^2)/r^2 ~ 0.16/0.1116 = 1.43
 *   kg, omega_n = 160 rad/s, zeta = 4.2 (over-damped), eigenvalues -19.3 and
 *   -1323 1/s; front (0.08/0.1116 = 0.72 kg, c = 810 N*s/m): omega_n = 147
 *   rad/s, zeta = 3.9, eigenvalues -19.3 and -1110 1/s. (The slow one,
 *   -B*C*D/(sigma*vlow_damping_s_m), is load-independent: the standstill
 *   tyre creeps back with a 52 ms time constant.) RK4 at dt = 1 ms
 *   (real-axis limit |lambda*dt| < 2.785): 1.32 and 1.11, stable with
 *   margin. A constant k_Vlow0 = 1920 N*s/m on the front would give 2.67
 *   (at the edge).
 *   Above V_low the damping is 0 and mode B keeps only the relaxation damping
 *   zeta = |V_x|/(2*sigma*omega_n) (0.01 at 1 m/s): a lightly damped ~25 Hz
 *   wheel-spin mode is physical in this tyre model, well resolved at 1 kHz.
 *   tests/test_tyre.c builds both modes as two-state models (this tyre law
 *   and the effective masses above, not the whole track model), linearises
 *   them (eigenvalues above), integrates
 *   them with RK4 at 1 ms (mode A: log decrement gives zeta = 0.530; mode B:
 *   no overshoot, the energy never grows) and prints the figures.
 *   The track model itself runs below this design point: its static loads
 *   (initial state) are 524 N rear and 388 N front, and its parameter
 *   tyre_vlow_damping_s_m defaults to 1.5 s/m, half the 3.0 above (params
 *   table: the front spin mode under dynamic loads). There (same test):
 *   mode A omega_n = 18.2 rad/s, zeta_A = 0.240; mode B rear -41.1 and
 *   -508.6 1/s, front -40.0 and -772.4 1/s (fastest*dt = 0.77 at 1 ms).
 *
 * Energy (ps_tyre_long_eval, ps_tyre_vertical_eval)
 *   The exact balance for the simulator: the tyre takes p_absorbed = fx*v_s
 *   (longitudinal) and F_z*dd/dt (vertical) from the multibody system, so
 *     E_mech(t) - E_mech(0) = W_joints - integral(p_absorbed_long + F_z*dd/dt) dt - ...
 *   Split of the longitudinal part: the slip state stores
 *     energy_J = W(u) = integral_0^u MF(F_z, u'/sigma) du'   (at the current F_z)
 *   and p_dissipated = fx*v_s - MF(F_z, kappa')*du/dt >= 0 (relaxation
 *   dissipation (|V_x|/sigma)*u*MF + damping + sliding at the wind-up limit).
 *   W is evaluated by graded Gauss-Legendre quadrature (measured relative
 *   error 2.5e-13 against a fine Simpson rule; W at the standstill wind-up
 *   limit is 21 J for the rear tyre); since W scales with F_z, integrating p_dissipated gives
 *   W(t) - W(0) only up to the term integral(W/F_z * dF_z/dt) dt: use
 *   p_absorbed for the closure check, p_dissipated/energy_J for reporting.
 *   Vertical: energy_J = k*d^2/2 (d > 0) and p_dissipated = (F_z - k*d)*dd/dt
 *   >= 0 (also while F_z is clamped at 0 during fast rebound).
 *
 * Ranges, errors
 *   For every finite input: F_z, fx and the Magic Formula are finite and
 *   bounded (|fx| <= D*F_z; kappa is clamped, F_z <= 0 gives 0 force, the
 *   vertical inputs saturate at PS_TYRE_PEN_MAX_M / PS_TYRE_PEN_RATE_MAX_M_S);
 *   du/dt, the powers and the stored energy are never NaN and are finite
 *   whenever their true value is representable (|V_x|*u/sigma itself can
 *   overflow for absurd u and V_x). Parameters are validated once with
 *   ps_tyre_params_check; the evaluators assume valid parameters and do not
 *   fail. NaN in gives NaN out.
 *   du/dt is discontinuous where the wind-up limit engages (a rate limiter:
 *   the state itself stays continuous); fx is continuous in all arguments,
 *   and so is F_z when damping_ramp_m > 0.
 *
 * Memory and time
 *   No state besides the caller's u. ps_tyre_fx: 2 ps_atan + 1 ps_sin, plus
 *   1 ps_cos below V_low and 2 ps_atan + 1 ps_sin + 1 ps_sincos while the
 *   damping is active; ps_tyre_long_eval additionally up to 48 MF
 *   evaluations for energy_J (call it once per output step, not per RK stage).
 */
#ifndef PEDALSIM_TYRE_H
#define PEDALSIM_TYRE_H

/* Defaults (docs/model.md section 7; all est., see above). */
#define PS_TYRE_K_DEFAULT_N_M 1.5e5
#define PS_TYRE_C_DEFAULT_NS_M 1000.0
#define PS_TYRE_DAMP_RAMP_DEFAULT_M 1.0e-3
#define PS_TYRE_B_DEFAULT 10.0
#define PS_TYRE_C_SHAPE_DEFAULT 1.9
#define PS_TYRE_D_DEFAULT 0.9
#define PS_TYRE_E_DEFAULT 0.97
#define PS_TYRE_SIGMA_DEFAULT_M 0.3
#define PS_TYRE_KAPPA_MAX_DEFAULT 1.0
#define PS_TYRE_V_LOW_DEFAULT_M_S 1.0
#define PS_TYRE_VLOW_DAMPING_DEFAULT_S_M 3.0

/* Time constant of the slip state's relaxation in the air, s (see
 * "Transient slip"; est.). */
#define PS_TYRE_AIR_RELAX_S 0.01

/* Input saturation of the vertical law (beyond any real tyre; keeps k*d and
 * c*dd/dt finite for absurd inputs): penetration <= 1 m, |rate| <= 1000 m/s. */
#define PS_TYRE_PEN_MAX_M 1.0
#define PS_TYRE_PEN_RATE_MAX_M_S 1.0e3

/* The ranges are those ps_tyre_params_check enforces. */
typedef struct {
    /* vertical */
    double k_N_m;            /* radial stiffness, N/m, (0, 1e9]                  */
    double c_Ns_m;           /* radial damping, N*s/m, [0, 1e7]                  */
    double damping_ramp_m;   /* penetration over which damping ramps in, m,
                                [0, 0.1]                                         */
    /* Magic Formula, pure longitudinal slip */
    double B, C, D, E;       /* stiffness (0, 1e3], shape (0, 2), peak (friction
                                coeff.) (0, 10], curvature [-100, 1]             */
    double kappa_max;        /* clamp on |kappa|, (0, 10]                        */
    /* transient slip */
    double sigma_m;          /* relaxation length, m, [1e-3, 10]                 */
    double v_low_m_s;        /* low-speed damping threshold V_low, m/s, (0, 100] */
    double vlow_damping_s_m; /* k_Vlow0 / F_z, s/m, [0, 1e3] (0 = no damping)    */
} ps_tyre_params;

/* Fill with the defaults above. p not NULL. */
void ps_tyre_params_default(ps_tyre_params *p);

/* PS_OK; PS_ERR_ARG (NULL); PS_ERR_NONFINITE; PS_ERR_RANGE (a field outside
 * the ranges documented in ps_tyre_params or in "Longitudinal Magic Formula"). */
int ps_tyre_params_check(const ps_tyre_params *p);

/* Normal force F_z >= 0, N. */
double ps_tyre_normal_force(const ps_tyre_params *p, double penetration_m,
                            double penetration_rate_m_s);

typedef struct {
    double fz_N;            /* as ps_tyre_normal_force                         */
    double energy_J;        /* spring energy k*d^2/2 (0 when d <= 0)           */
    double p_dissipated_W;  /* (fz - k*d)*dd/dt, >= 0                          */
} ps_tyre_vertical_out;

void ps_tyre_vertical_eval(const ps_tyre_params *p, double penetration_m,
                           double penetration_rate_m_s, ps_tyre_vertical_out *out);

/* Steady-state Magic Formula F_x(F_z, kappa), N; F_z <= 0 gives 0. */
double ps_tyre_mf(const ps_tyre_params *p, double fz_N, double kappa);

/* Low-speed weight w(V_x) = 0.5*(1 + cos(pi*|V_x|/V_low)) for |V_x| <= V_low,
 * else 0; in [0, 1]. */
double ps_tyre_low_speed_weight(const ps_tyre_params *p, double vx_m_s);

/* du/dt, m/s, including the wind-up limit; with no load (fz_N <= 0) the
 * airborne relaxation (see "Transient slip"). NaN fz_N gives NaN. */
double ps_tyre_deflection_rate(const ps_tyre_params *p, double fz_N, double u_m,
                               double slip_speed_m_s, double vx_m_s);

/* Longitudinal force fx, N (ground on tyre, + forward), including low-speed
 * damping; |fx| <= D*F_z. */
double ps_tyre_fx(const ps_tyre_params *p, double fz_N, double u_m, double slip_speed_m_s,
                  double vx_m_s);

typedef struct {
    double fx_N;            /* as ps_tyre_fx                                   */
    double dudt_m_s;        /* as ps_tyre_deflection_rate                      */
    double kappa;           /* transient slip u/sigma, clamped to kappa_max    */
    double kappa_damped;    /* slip incl. low-speed damping, clamped           */
    double fx_spring_N;     /* MF(F_z, kappa): the part without damping        */
    double p_absorbed_W;    /* fx * v_s: power taken from the multibody system */
    double p_dissipated_W;  /* fx*v_s - fx_spring*du/dt, >= 0                  */
    double energy_J;        /* W(u) stored in the slip state, >= 0             */
} ps_tyre_long_out;

/* Everything at once (out not NULL). */
void ps_tyre_long_eval(const ps_tyre_params *p, double fz_N, double u_m, double slip_speed_m_s,
                       double vx_m_s, ps_tyre_long_out *out);

#endif /* PEDALSIM_TYRE_H */
