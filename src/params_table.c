/*
 * params_table.c - the parameter table: every number of the model with its
 * unit, default, valid range and source. The defaults here ARE the defaults
 * (ps_params_default copies them); docs/model.md section 7 is the reference.
 *
 * Sources
 *   [Gardner07]  Gardner et al. 2007, mean of 7 elite male track sprinters.
 *   [deLeva96]   de Leva, J Biomech 29 (1996) 1223, Table 4, male.
 *   [Anderson07] Anderson, Madigan & Nussbaum, J Biomech 40 (2007) 3105,
 *                Table 3 young-male means (RBDL muscle-addon transcription).
 *   [Jansen18]   Jansen & McPhee, Proceedings 2 (2018) 220.
 *   [Millard12]  OpenSim Millard2012 activation defaults.
 *   [Martin98]   Martin et al. 1998 (drivetrain efficiency 97.7 %).
 *   [Sireau11]   52x13 gear with 172.5 mm cranks.
 *   est.         engineering estimate (docs/model.md), override by config.
 */
#include <stddef.h>

#include "params_internal.h"

#define R PS_PARAM_REAL
#define SW PS_PARAM_SWITCH
#define IN PS_PARAM_INT
#define PI_ 3.14159265358979323846

#define ENTRY_ON(models, key, field, unit, def, lo, hi, kind, src) \
    {key, unit, def, lo, hi, src, offsetof(ps_params, field), kind, models}
#define ENTRY(key, field, unit, def, lo, hi, kind, src) \
    ENTRY_ON(PS_PARAM_ALL_MODELS, key, field, unit, def, lo, hi, kind, src)
#define P(field, unit, def, lo, hi, kind, src) ENTRY(#field, field, unit, def, lo, hi, kind, src)
/* A parameter acting on some models only (params.h, PS_PARAM_MODEL). */
#define P_ON(models, field, unit, def, lo, hi, kind, src) \
    ENTRY_ON(models, #field, field, unit, def, lo, hi, kind, src)
#define TRK PS_PARAM_TRACK_ONLY
#define ERG PS_PARAM_ERGOMETER_ONLY
#define TRN PS_PARAM_TRAINER_ONLY
#define TRK_TRN PS_PARAM_TRACK_TRAINER

#define ANDERSON(ex, i, v1, v2, v3, v4, v5, v6)                                                  \
    ENTRY("anderson_" ex "_c1", anderson[i].c1, "1", v1, 0.0, 2.0, R, "[Anderson07] Table 3"),    \
    ENTRY("anderson_" ex "_c2", anderson[i].c2, "1", v2, 0.01, 10.0, R, "[Anderson07] Table 3"),  \
    ENTRY("anderson_" ex "_c3_rad", anderson[i].c3_rad, "rad", v3, -PI_, PI_, R,                  \
          "[Anderson07] Table 3"),                                                                \
    ENTRY("anderson_" ex "_c4_rad_s", anderson[i].c4_rad_s, "rad/s", v4, 0.01, 100.0, R,          \
          "[Anderson07] Table 3"),                                                                \
    ENTRY("anderson_" ex "_c5_rad_s", anderson[i].c5_rad_s, "rad/s", v5, 0.01, 100.0, R,          \
          "[Anderson07] Table 3"),                                                                \
    ENTRY("anderson_" ex "_c6_s_rad", anderson[i].c6_s_rad, "s/rad", v6, 0.0, 10.0, R,            \
          "[Anderson07] Table 3")

#define WINDOW(ex, i, on, off, lev)                                                              \
    ENTRY("exc_" ex "_on_rad", exc_window[i].on_rad, "rad", on, 0.0, 2.0 * PI_, R,                \
          "est.: crank angle (right leg) where the excitation starts to rise"),                   \
    ENTRY("exc_" ex "_off_rad", exc_window[i].off_rad, "rad", off, 0.0, 2.0 * PI_, R,             \
          "est.: crank angle (right leg) where it is back to zero (on 0, off 2 pi: always)"),      \
    ENTRY("exc_" ex "_level", exc_window[i].level, "1", lev, 0.0, 1.0, R,                         \
          "est.: excitation inside the window (times exc_level)")

const ps_param_desc ps_param_table[] = {
    P(gravity_m_s2, "m/s^2", 9.81, 0.0, 30.0, R, "standard gravity, as in [Anderson07]"),

    P(rider_mass_kg, "kg", 86.2, 30.0, 200.0, R, "[Gardner07] mean"),
    P(rider_stature_m, "m", 1.80, 1.2, 2.3, R, "[Gardner07] mean"),
    P(deleva_stature_m, "m", 1.741, 1.0, 2.5, R, "[deLeva96] sample stature"),
    P(thigh_mass_frac, "1", 0.1416, 0.01, 0.3, R, "[deLeva96]"),
    P(thigh_length_ref_m, "m", 0.4222, 0.1, 1.0, R, "[deLeva96] hip-knee"),
    P(thigh_com_frac, "1", 0.4095, 0.0, 1.0, R, "[deLeva96] from the hip"),
    P(thigh_gyr_frac, "1", 0.329, 0.0, 1.0, R, "[deLeva96] transverse axis"),
    P(shank_mass_frac, "1", 0.0433, 0.005, 0.2, R, "[deLeva96]"),
    P(shank_length_ref_m, "m", 0.4403, 0.1, 1.0, R, "[deLeva96] knee-ankle"),
    P(shank_com_frac, "1", 0.4395, 0.0, 1.0, R, "[deLeva96] from the knee"),
    P(shank_gyr_frac, "1", 0.246, 0.0, 1.0, R, "[deLeva96] transverse axis"),
    P(foot_mass_frac, "1", 0.0137, 0.001, 0.1, R, "[deLeva96]"),
    P(foot_length_ref_m, "m", 0.2581, 0.05, 0.5, R, "[deLeva96] heel-toe"),
    P(foot_gyr_frac, "1", 0.245, 0.0, 1.0, R, "[deLeva96] transverse axis"),
    P(foot_pedal_x_m, "m", 0.14, -0.3, 0.3, R, "est. (docs/model.md 7): spindle, foot frame"),
    P(foot_pedal_z_m, "m", -0.09, -0.3, 0.3, R, "est. (docs/model.md 7): spindle, foot frame"),
    P(foot_com_x_m, "m", 0.068, -0.3, 0.3, R, "est. (docs/model.md 7): COM in the foot frame"),
    P(foot_com_z_m, "m", -0.04, -0.3, 0.3, R, "est. (docs/model.md 7): COM in the foot frame"),
    P(trunk_angle_rad, "rad", 0.7853981633974483, 0.0, PI_, R, "[Jansen18] 45 deg lean"),
    P_ON(TRK, hat_com_dist_m, "m", 0.30, 0.0, 1.0, R, "est. (docs/model.md 7)"),
    P_ON(TRK, hat_inertia_kgm2, "kg*m^2", 3.2, 0.0, 20.0, R, "est. (docs/model.md 7)"),
    P(hip_x_m, "m", -0.17, -0.6, 0.3, R, "est. (docs/model.md 7): behind the bottom bracket"),
    P(hip_z_m, "m", 0.76, 0.3, 1.2, R, "est. (docs/model.md 7): above the bottom bracket"),

    P(strength_scale, "1", 1.5, 0.0, 10.0, R, "[Jansen18] Olympic sprinters: C1 x 1.5"),
    P(velocity_scale, "1", 1.0, 0.1, 10.0, R, "docs/model.md 8: scales C4 and C5"),
    ANDERSON("hip_ext", 0, 0.161, 0.958, 0.932, 1.578, 3.190, 0.242),
    ANDERSON("hip_flex", 1, 0.113, 0.738, -0.214, 2.095, 4.267, 0.218),
    ANDERSON("knee_ext", 2, 0.163, 1.258, 1.133, 1.517, 3.952, 0.095),
    ANDERSON("knee_flex", 3, 0.087, 0.869, 0.522, 2.008, 5.233, 0.304),
    ANDERSON("ankle_pf", 4, 0.095, 1.391, 0.408, 0.987, 3.558, 0.295),
    ANDERSON("ankle_df", 5, 0.033, 1.510, -0.187, 0.699, 1.940, 0.828),
    P(tau_act_s, "s", 0.010, 0.001, 1.0, R, "[Millard12] (docs/model.md 4)"),
    P(tau_deact_s, "s", 0.040, 0.001, 1.0, R, "[Millard12] (docs/model.md 4)"),

    P(gear_ratio, "1", 4.0, 1.0, 8.0, R, "[Jansen18] 4:1 (e.g. 52x13 [Sireau11])"),
    P(crank_length_m, "m", 0.1725, 0.12, 0.2, R, "[Sireau11] 172.5 mm"),
    P(crank_inertia_kgm2, "kg*m^2", 0.02, 0.0, 1.0, R, "est. (docs/model.md 7): crankset + pedals"),
    P(wheel_radius_m, "m", 0.334, 0.2, 0.4, R, "est. (docs/model.md 7): 700c x 22 mm, rolling"),
    P_ON(TRK, tyre_free_radius_m, "m", 0.336, 0.2, 0.4, R,
      "est.: unloaded radius, rolling radius + 2/3 of the ~3 mm static deflection"),
    P_ON(TRK, rear_wheel_mass_kg, "kg", 1.2, 0.1, 5.0, R, "est. (docs/model.md 7): disc"),
    P_ON(TRK, rear_wheel_inertia_kgm2, "kg*m^2", 0.10, 0.001, 1.0, R, "est. (docs/model.md 7)"),
    P_ON(TRK, front_wheel_mass_kg, "kg", 0.9, 0.1, 5.0, R, "est. (docs/model.md 7)"),
    P_ON(TRK, front_wheel_inertia_kgm2, "kg*m^2", 0.08, 0.001, 1.0, R, "est. (docs/model.md 7)"),
    P_ON(TRK, frame_mass_kg, "kg", 4.7, 0.5, 30.0, R,
      "est. (docs/model.md 7): frame+fork+bars+saddle"),
    P_ON(TRK, frame_inertia_kgm2, "kg*m^2", 0.3, 0.0, 10.0, R,
      "est. (docs/model.md 7): pitch, about COM"),
    P_ON(TRK, frame_com_x_m, "m", 0.15, -1.0, 1.0, R, "est. (docs/model.md 7)"),
    P_ON(TRK, frame_com_z_m, "m", 0.35, -1.0, 1.5, R, "est. (docs/model.md 7)"),
    P_ON(TRK, rear_axle_x_m, "m", -0.385, -1.0, -0.2, R, "est. (docs/model.md 7)"),
    P_ON(TRK, rear_axle_z_m, "m", 0.06, -0.2, 0.3, R, "est. (docs/model.md 7)"),
    P_ON(TRK, front_axle_x_m, "m", 0.585, 0.2, 1.5, R, "est. (docs/model.md 7)"),
    P_ON(TRK, front_axle_z_m, "m", 0.06, -0.2, 0.3, R, "est. (docs/model.md 7)"),
    P_ON(TRK_TRN, drive_efficiency, "1", 0.977, 0.5, 1.0, R, "[Martin98] drivetrain 97.7 %"),
    P_ON(TRK, bearing_loss_enable, "1", 0.0, 0.0, 1.0, SW,
      "Dahn (via [Martin98]): P = v (91 + 8.7 v) 1e-3 W; off by default"),
    P_ON(TRK, drag_cda_m2, "m^2", 0.0, 0.0, 1.0, R,
      "aerodynamic drag area; 0 = off as in [Jansen18]"),
    P_ON(TRK, air_density_kg_m3, "kg/m^3", 1.2, 0.5, 1.5, R, "sea level, 20 C"),
    P_ON(TRK, rolling_crr, "1", 0.0, 0.0, 0.05, R, "rolling resistance; 0 = off as in [Jansen18]"),

    P_ON(TRK, tyre_kz_N_m, "N/m", 1.5e5, 1.0e3, 1.0e7, R, "est. (docs/model.md 7)"),
    P_ON(TRK, tyre_cz_Ns_m, "N*s/m", 1000.0, 0.0, 1.0e5, R, "est. (docs/model.md 7)"),
    P_ON(TRK, tyre_mf_b, "1", 10.0, 0.1, 100.0, R, "est. (docs/model.md 7): Magic Formula B"),
    /* C < 2 and D > 0: what the tyre model accepts (tyre.h: no force
     * reversal at large slip; a tyre without grip is tyre_friction_enable 0) */
    P_ON(TRK, tyre_mf_c, "1", 1.9, 0.1, 1.99, R, "est. (docs/model.md 7): Magic Formula C"),
    P_ON(TRK, tyre_mf_d, "1", 0.9, 0.01, 3.0, R,
      "est. (docs/model.md 7): Magic Formula D (peak mu)"),
    P_ON(TRK, tyre_mf_e, "1", 0.97, -10.0, 1.0, R, "est. (docs/model.md 7): Magic Formula E"),
    P_ON(TRK, tyre_relax_m, "m", 0.3, 0.01, 2.0, R, "[Jansen18] relaxation length"),
    P_ON(TRK, tyre_damp_ramp_m, "m", 1.0e-3, 0.0, 0.05, R,
      "est.: penetration over which the vertical damping ramps in (tyre.h)"),
    P_ON(TRK, tyre_kappa_max, "1", 1.0, 0.01, 10.0, R, "clamp on |slip| (tyre.h)"),
    P_ON(TRK, tyre_v_low_m_s, "m/s", 1.0, 0.01, 10.0, R,
      "est.: MF-Tyre low-speed damping threshold V_low (tyre.h)"),
    P_ON(TRK, tyre_vlow_damping_s_m, "s/m", 1.5, 0.0, 100.0, R,
      "est.: low-speed damping k_Vlow0 / F_z; half tyre.h's 3.0 so the front wheel's spin "
      "mode (-1.5 F_z r^2 / I_front 1/s) stays inside RK4's 1-ms stability limit for dynamic "
      "loads up to 1.33 kN (3.0: 0.67 kN; a bike bucked onto its front wheel at standstill "
      "exceeds it, test_model_knee); standstill zeta 0.24 (rear static load 524 N)"),

    P_ON(ERG, ergo_inertia_kgm2, "kg*m^2", 37.16, 0.0, 1000.0, R,
      "[Gardner07] SRM set-up, crank-equivalent (the crankset's crank_inertia_kgm2 comes on top)"),
    P_ON(ERG, ergo_coulomb_Nm, "N*m", 0.5, 0.0, 100.0, R, "est.: ergometer bearing friction"),
    P_ON(ERG, ergo_viscous_Nms, "N*m*s/rad", 0.02, 0.0, 100.0, R,
      "est.: ergometer bearing friction"),
    P_ON(TRN, trainer_inertia_kgm2, "kg*m^2", 2.3225, 0.001, 1000.0, R,
      "est.: 37.16/16, the rear-axle inertia that puts the SRM set-up's 37.16 at the crank through 4:1"),
    P_ON(TRN, trainer_coulomb_Nm, "N*m", 0.2, 0.0, 100.0, R, "est.: trainer flywheel bearing"),
    P_ON(TRN, trainer_viscous_Nms, "N*m*s/rad", 0.005, 0.0, 100.0, R,
      "est.: trainer flywheel bearing"),
    P(friction_smooth_rad_s, "rad/s", 0.5, 1.0e-4, 100.0, R,
      "est.: Coulomb friction smoothed as T w / sqrt(w^2 + w0^2)"),

    P(baumgarte_alpha_1_s, "1/s", 10.0, 0.0, 1.0e4, R,
      "numerics: velocity feedback 2 alpha phi' (projection keeps phi at round-off); "
      "alpha * dt at most 0.25 (sim.h)"),
    P(baumgarte_beta_1_s, "1/s", 10.0, 0.0, 1.0e4, R,
      "numerics: position feedback beta^2 phi (a stiffness); beta * dt at most 0.25 (sim.h: "
      "at 1 ms 1000 adds 2.6 J to a 6-s start, 1e4 fails)"),
    P(proj_tol_m, "m", 1.0e-14, 1.0e-16, 1.0e-6, R,
      "numerics: projection stops below this loop error (round-off is ~1e-16 m)"),
    P(proj_max_iter, "1", 5.0, 1.0, 50.0, IN, "numerics: Gauss-Newton projection iterations"),
    P(kkt_pivot_min, "1", 1.0e-6, 1.0e-16, 1.0e-2, R,
      "numerics: relative pivot below which the KKT system counts as singular (pedalling "
      "with the default geometry stays above 0.1, straight knee included; free-flailing "
      "legs come down to ~1e-4)"),

    P(init_crank_angle_rad, "rad", 1.3089969389957472, -100.0, 100.0, R,
      "[Jansen18] start at 75 deg"),
    P(init_foot_angle_r_rad, "rad", -0.3490658503988659, -1.5, 1.5, R,
      "est.: sole -20 deg (toes down) at 75 deg, ankle ~ +2 deg"),
    P(init_foot_angle_l_rad, "rad", -0.6981317007977318, -1.5, 1.5, R,
      "est.: sole -40 deg at 255 deg, ankle ~ +6 deg"),
    P(init_cadence_rpm, "rpm", 0.0, -200.0, 300.0, R, "[Jansen18] start from rest"),

    P(muscles_enable, "1", 1.0, 0.0, 1.0, SW, "switch: active joint torques"),
    P(passive_enable, "1", 1.0, 0.0, 1.0, SW, "switch: Riener-Edrich passive moments"),
    P(losses_enable, "1", 1.0, 0.0, 1.0, SW,
      "switch: drive loss, friction, tyre damping, drag/rolling/bearing options"),
    P_ON(TRK, tyre_friction_enable, "1", 1.0, 0.0, 1.0, SW, "switch: longitudinal tyre force"),

    P(exc_level, "1", 1.0, 0.0, 1.0, R, "built-in excitation: level inside a window"),
    P(exc_ramp_rad, "rad", 0.3490658503988659, 0.0, 1.5, R,
      "est.: raised-cosine edge width (20 deg); 0 = on/off"),
    WINDOW("hip_ext", 0, 6.1086523819801535, 3.6651914291880923, 0.7),   /* 350..210 deg */
    WINDOW("hip_flex", 1, 3.4906585039886591, 0.17453292519943295, 1.0), /* 200..10 deg */
    WINDOW("knee_ext", 2, 5.7595865315812871, 2.2689280275926285, 1.0),  /* 330..130 deg */
    WINDOW("knee_flex", 3, 1.5707963267948966, 6.1086523819801535, 1.0), /* 90..350 deg */
    WINDOW("ankle_pf", 4, 6.1086523819801535, 2.9670597283903604, 0.5),  /* 350..170 deg */
    WINDOW("ankle_df", 5, 2.7925268031909272, 1.2217304763960306, 1.0),  /* 160..70 deg */
};

const size_t ps_param_table_len = sizeof ps_param_table / sizeof ps_param_table[0];
