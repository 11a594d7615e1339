/*
 * pedalsim/params.h - the one parameter table of the model.
 *
 * What it does
 *   struct ps_params holds every number the model uses: rider anthropometry
 *   (de Leva 1996 fractions), joint-torque surfaces (Anderson 2007), activation
 *   time constants, bicycle, tyre, ergometer and trainer data, numerical
 *   settings, initial conditions, test switches and the built-in excitation
 *   pattern. All values are SI (m, kg, s, rad, N, N*m). Every field is a
 *   double, so that one descriptor table (name, unit, default, min, max,
 *   source, offset) describes them all; switches hold 0 or 1 and integer
 *   settings hold whole numbers (the descriptor's kind says which).
 *   ps_params_default() fills the defaults of docs/model.md section 7; a config
 *   file (targets/linux/config.c) overrides any of them by name.
 *
 *   Derived quantities (segment lengths, masses, COM distances, inertias,
 *   the rigid chassis of the track model) are computed from the table by
 *   ps_params_derive() into struct ps_derived, which has its own descriptor
 *   table for listing (`pedalsim params` prints both, derived ones marked).
 *
 * Parameter names
 *   The C field name is the parameter's name (config key) and carries its
 *   unit (_m, _kg, _kgm2, _rad, _s, _N_m ...). Dimensionless numbers have no
 *   suffix. Angles are radians; the crank angle 75 deg is 1.3089969... rad.
 *
 * Memory and time
 *   sizeof(ps_params) is about 1 kB; the tables are static const. Lookups by
 *   name are linear (about 120 string compares): for configuration, not for
 *   the step.
 *
 * Errors
 *   ps_params_set / ps_params_check return PS_OK, PS_ERR_UNKNOWN (no such
 *   name), PS_ERR_NONFINITE (NaN/inf), PS_ERR_RANGE (outside [min, max], or a
 *   switch not 0/1, or an integer not whole) or PS_ERR_ARG (NULL pointer).
 */
#ifndef PEDALSIM_PARAMS_H
#define PEDALSIM_PARAMS_H

#include <stddef.h>

/* The six exertions in sim.h generator order (joint * 2 + dir): hip ext,
 * hip flex, knee ext, knee flex, ankle plantarflexion, ankle dorsiflexion. */
#define PS_PARAMS_N_EXERTION 6

/* Coefficients of one Anderson 2007 exertion (see pedalsim/muscle.h). */
typedef struct {
    double c1, c2, c3_rad, c4_rad_s, c5_rad_s, c6_s_rad;
} ps_params_anderson;

/* Crank-angle window of one exertion of the built-in excitation (right leg;
 * the left leg uses the same window shifted by pi). */
typedef struct {
    double on_rad;  /* crank angle where the excitation starts to rise   */
    double off_rad; /* crank angle where it has fallen back to zero      */
    double level;   /* excitation inside the window (x exc_level), [0, 1] */
} ps_params_window;

typedef struct ps_params {
    /* --- general --------------------------------------------------------- */
    double gravity_m_s2;

    /* --- rider (Gardner et al. 2007 mean of 7 elite male track sprinters) - */
    double rider_mass_kg;
    double rider_stature_m;
    /* de Leva 1996 Table 4 (male): mass fraction, reference length, COM
     * fraction (from the proximal end), radius of gyration fraction. */
    double deleva_stature_m;
    double thigh_mass_frac, thigh_length_ref_m, thigh_com_frac, thigh_gyr_frac;
    double shank_mass_frac, shank_length_ref_m, shank_com_frac, shank_gyr_frac;
    double foot_mass_frac, foot_length_ref_m, foot_gyr_frac;
    /* Foot frame at the ankle, x along the sole forward, z up (est.). */
    double foot_pedal_x_m, foot_pedal_z_m; /* pedal spindle in the foot frame */
    double foot_com_x_m, foot_com_z_m;     /* foot COM in the foot frame      */
    /* HAT (head-arms-trunk), rigid with the frame. */
    double trunk_angle_rad;   /* hip -> head direction, CCW from +x            */
    double hat_com_dist_m;    /* HAT COM from the hip along the trunk (est.)   */
    double hat_inertia_kgm2;  /* about its COM (est.)                          */
    double hip_x_m, hip_z_m;  /* hip joint centre from the bottom bracket      */

    /* --- joint-torque generators ------------------------------------------ */
    double strength_scale;    /* multiplies Anderson C1 (paper: 1.5)           */
    double velocity_scale;    /* multiplies Anderson C4, C5 (default 1)        */
    ps_params_anderson anderson[PS_PARAMS_N_EXERTION];
    double tau_act_s, tau_deact_s;

    /* --- bicycle ------------------------------------------------------------ */
    double gear_ratio;            /* rear wheel turns per crank turn         */
    double crank_length_m;
    double crank_inertia_kgm2;    /* crankset + pedals about the spindle     */
    double wheel_radius_m;        /* effective rolling radius                */
    double tyre_free_radius_m;    /* unloaded radius (vertical contact)      */
    double rear_wheel_mass_kg, rear_wheel_inertia_kgm2;
    double front_wheel_mass_kg, front_wheel_inertia_kgm2;
    double frame_mass_kg, frame_inertia_kgm2; /* frame+fork+bars+saddle     */
    double frame_com_x_m, frame_com_z_m;
    double rear_axle_x_m, rear_axle_z_m;
    double front_axle_x_m, front_axle_z_m;
    double drive_efficiency;      /* chain + bearings, in the power direction */
    double bearing_loss_enable;   /* switch: Dahn wheel-bearing loss          */
    double drag_cda_m2;           /* aerodynamic drag area (0 = off)          */
    double air_density_kg_m3;
    double rolling_crr;           /* rolling-resistance coefficient (0 = off) */

    /* --- tyres ---------------------------------------------------------------- */
    double tyre_kz_N_m, tyre_cz_Ns_m; /* vertical spring-damper               */
    double tyre_mf_b, tyre_mf_c, tyre_mf_d, tyre_mf_e; /* Magic Formula       */
    double tyre_relax_m;          /* relaxation length sigma                  */
    double tyre_damp_ramp_m;      /* vertical damping ramp-in depth           */
    double tyre_kappa_max;        /* clamp on |slip|                          */
    double tyre_v_low_m_s;        /* low-speed damping threshold              */
    double tyre_vlow_damping_s_m; /* low-speed damping / F_z                  */

    /* --- ergometer and trainer ------------------------------------------------- */
    double ergo_inertia_kgm2;     /* crank-equivalent flywheel inertia        */
    double ergo_coulomb_Nm, ergo_viscous_Nms; /* crank bearing friction        */
    double trainer_inertia_kgm2;  /* trainer flywheel, rear-axle equivalent   */
    double trainer_coulomb_Nm, trainer_viscous_Nms; /* at the flywheel        */
    double friction_smooth_rad_s; /* Coulomb smoothing speed                  */

    /* --- numerics ---------------------------------------------------------------- */
    double baumgarte_alpha_1_s, baumgarte_beta_1_s;
    double proj_tol_m;            /* projection stops below this loop error   */
    double proj_max_iter;         /* integer: Gauss-Newton iterations         */
    double kkt_pivot_min;         /* relative pivot below which KKT is singular */

    /* --- initial conditions --------------------------------------------------------- */
    double init_crank_angle_rad;
    double init_foot_angle_r_rad; /* absolute sole angle (frame coords)       */
    double init_foot_angle_l_rad;
    double init_cadence_rpm;      /* 0 = start from rest                      */

    /* --- switches (tests) ------------------------------------------------------------ */
    double muscles_enable;        /* active joint torques                     */
    double passive_enable;        /* Riener & Edrich passive moments          */
    double losses_enable;         /* drive loss, friction, tyre damping, options */
    double tyre_friction_enable;  /* longitudinal tyre force (0 = ice)        */

    /* --- built-in excitation (excitation.h): the last fields (ps_params_is_pattern) -- */
    double exc_level;             /* excitation at the top of a window, [0,1] */
    double exc_ramp_rad;          /* width of the raised-cosine edges (0 = on/off) */
    ps_params_window exc_window[PS_PARAMS_N_EXERTION];
} ps_params;

/* Quantities derived from ps_params by ps_params_derive(). */
typedef struct ps_derived {
    double scale;                             /* stature / de Leva stature  */
    double thigh_length_m, thigh_mass_kg, thigh_com_m, thigh_inertia_kgm2;
    double shank_length_m, shank_mass_kg, shank_com_m, shank_inertia_kgm2;
    double foot_length_m, foot_mass_kg, foot_inertia_kgm2;
    double leg_mass_kg;                       /* thigh + shank + foot        */
    double hat_mass_kg, hat_com_x_m, hat_com_z_m;
    double mgh_Nm;                            /* mass * 9.81 * stature (Anderson) */
    /* Track model: frame + HAT + wheel masses as one rigid chassis. */
    double chassis_mass_kg, chassis_com_x_m, chassis_com_z_m;
    double chassis_inertia_kgm2;              /* about the chassis COM       */
    double total_mass_kg;                     /* rider + bicycle             */
    double crank_equiv_inertia_kgm2;          /* track: (m + sum I/r^2)(G r)^2 */
    double tyre_static_load_N;                /* total weight on both tyres  */
} ps_derived;

/* Kind of a table entry. */
typedef enum {
    PS_PARAM_REAL = 0,
    PS_PARAM_SWITCH = 1, /* 0 or 1                 */
    PS_PARAM_INT = 2     /* a whole number in range */
} ps_param_kind;

typedef struct {
    const char *name;   /* = the field name, the config key                */
    const char *unit;   /* SI unit, "1" for dimensionless                  */
    double def;         /* default                                         */
    double min, max;    /* valid range, inclusive                          */
    const char *source; /* provenance: citation, or "est." with the reason */
    size_t offset;      /* offsetof(ps_params, field)                      */
    ps_param_kind kind;
    unsigned models;    /* the models it acts on: PS_PARAM_MODEL bits      */
} ps_param_desc;

/* Which models a parameter acts on (ps_param_desc.models): bit k is the
 * model of ps_model_kind k (sim.h: ergometer 0, track 1, trainer 2). A
 * parameter without a model's bit changes nothing in that model's
 * trajectory, whatever its value and the other parameters' (tested in
 * tests/test_param_models.c): the ergometer's and the trainer's own
 * flywheel data, and the bicycle, tyre and air data of the track model. */
#define PS_PARAM_MODEL(kind) (1u << (unsigned)(kind))
#define PS_PARAM_ERGOMETER_ONLY 0x1u
#define PS_PARAM_TRACK_ONLY 0x2u
#define PS_PARAM_TRAINER_ONLY 0x4u
#define PS_PARAM_TRACK_TRAINER 0x6u
#define PS_PARAM_ALL_MODELS 0x7u

typedef struct {
    const char *name;
    const char *unit;
    const char *note;   /* how it is derived                               */
    size_t offset;      /* offsetof(ps_derived, field)                     */
} ps_derived_desc;

/* Fills *p with the defaults (docs/model.md section 7). p not NULL. */
void ps_params_default(ps_params *p);

/* Number of table entries and entry i (NULL when i is out of range). */
size_t ps_params_count(void);
const ps_param_desc *ps_params_desc_at(size_t i);

/* 1 when the entry acts on the model of kind `model` (ps_model_kind),
 * else 0; 1 for every entry when `model` is not a model kind. */
int ps_params_acts_on(const ps_param_desc *d, int model);

/* 1 when the entry belongs to the built-in excitation pattern (exc_*,
 * excitation.h): a rider's policy, which drives the model under
 * `--excitation builtin` and starts the optimiser's search, but is no part
 * of the rider, the bicycle or the problem a table solves (so
 * ps_table_params_hash leaves it out); else 0. */
int ps_params_is_pattern(const ps_param_desc *d);

/* Entry by exact name; NULL when there is none. */
const ps_param_desc *ps_params_find(const char *name);

/* Value of a table entry in *p. */
double ps_params_get(const ps_params *p, const ps_param_desc *d);

/* Checks value against the entry (finite, range, kind): PS_OK,
 * PS_ERR_NONFINITE or PS_ERR_RANGE. Does not store it. */
int ps_params_check_value(const ps_param_desc *d, double value);

/* Sets parameter `name` to value after ps_params_check_value; on error *p is
 * unchanged. PS_ERR_UNKNOWN for an unknown name, PS_ERR_ARG for NULL. */
int ps_params_set(ps_params *p, const char *name, double value);

/* Largest 2 * (thigh_mass_frac + shank_mass_frac + foot_mass_frac): the legs
 * leave at least a tenth of the rider's mass to the HAT. */
#define PS_PARAMS_LEG_MASS_FRAC_MAX 0.9

/* Checks every entry of *p; on failure *bad_index (if not NULL) receives the
 * offending table index. Then the relations between parameters, each
 * PS_ERR_RANGE with bad_index = the entry named here:
 *   2 * (thigh_mass_frac + shank_mass_frac + foot_mass_frac) below
 *   PS_PARAMS_LEG_MASS_FRAC_MAX (bad_index thigh_mass_frac);
 *   anderson_*_c5_rad_s above that row's anderson_*_c4_rad_s (bad_index the
 *   c5 entry), as ps_anderson_check requires. */
int ps_params_check(const ps_params *p, size_t *bad_index);

/* Derived quantities. p must pass ps_params_check. */
void ps_params_derive(const ps_params *p, ps_derived *d);

size_t ps_derived_count(void);
const ps_derived_desc *ps_derived_desc_at(size_t i);
double ps_derived_get(const ps_derived *d, const ps_derived_desc *desc);

#endif /* PEDALSIM_PARAMS_H */
