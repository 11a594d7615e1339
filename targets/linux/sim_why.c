/* sim_why.c - the reason ps_sim_init refused the parameters (sim_why.h). */
#include "sim_why.h"

#include <stddef.h>
#include <stdio.h>
#include <string.h>

#include "pedalsim/error.h"
#include "pedalsim/model.h"
#include "param_text.h"

const char *ps_sim_init_why(const ps_params *p, ps_model_kind kind, int rc)
{
    static ps_model m; /* several kB: not on the stack */
    static const char *const joint[3] = {"hip flexion", "knee flexion", "ankle dorsiflexion"};
    static const char *const range[3] = {"-30..150", "-10..160", "-70..50"};
    double ang[PS_N_JOINT];
    int j;
    if (rc == PS_ERR_GROUND) {
        return "(at its static equilibrium on the tyres the bottom bracket, the hip, a "
               "centre of mass or an axle is below the track: tyres too soft for the "
               "weight, e.g. a small tyre_kz_N_m)";
    }
    if (rc == PS_ERR_SINGULAR) {
        return "(a singular leg posture at the initial crank and foot angles, e.g. a "
               "straight knee)";
    }
    if (rc != PS_ERR_RANGE || p == NULL ||
        ps_model_init(&m, p, PS_MODEL_ERGOMETER) != PS_OK) {
        return "";
    }
    if (ps_model_initial_posture(&m, ang) != PS_OK) {
        return "(a pedal out of the leg's reach at the initial crank and foot angles: see "
               "rider_stature_m and the *_length_ref_m, hip_x_m / hip_z_m, crank_length_m, "
               "foot_pedal_*_m and init_*_angle_rad)";
    }
    j = ps_model_outside_range(ang);
    if (j >= 0) {
        static char msg[320];
        (void)snprintf(msg, sizeof msg,
                       "(the legs close at the initial crank and foot angles only with the %s "
                       "%s at %.1f deg, outside the human range %s deg: see hip_x_m / hip_z_m, "
                       "the *_length_ref_m, crank_length_m and init_*_angle_rad)",
                       j < 3 ? "right" : "left", joint[j % 3], ang[j] * 57.295779513082323,
                       range[j % 3]);
        return msg;
    }
    if (kind == PS_MODEL_TRACK) {
        return "(no static equilibrium on both tyres: a wheel leaves the ground under the "
               "weight, e.g. gravity_m_s2 = 0 or the centre of mass ahead of the front or "
               "behind the rear axle)";
    }
    return "";
}

const char *ps_sim_param_why(const ps_params *p, size_t bad_param, double dt_s)
{
    static char msg[320];
    const ps_param_desc *d = ps_params_desc_at(bad_param);
    double v;
    if (p == NULL || d == NULL) {
        return "";
    }
    v = ps_params_get(p, d);
    if ((d->offset == offsetof(ps_params, baumgarte_alpha_1_s) ||
         d->offset == offsetof(ps_params, baumgarte_beta_1_s)) &&
        v >= d->min && v <= d->max) {
        (void)snprintf(msg, sizeof msg,
                       "(%.17g 1/s at dt %.12g s: %s * dt = %.6g is above the %g the step "
                       "allows; within a step a larger constraint feedback does work on the "
                       "system: lower it or the step)",
                       v, dt_s, d->name, v * dt_s, PS_SIM_BAUMGARTE_DT_MAX);
        return msg;
    }
    if (d->offset == offsetof(ps_params, wheel_radius_m) && v >= d->min && v <= d->max) {
        (void)snprintf(msg, sizeof msg,
                       "(wheel_radius_m, the rolling radius, is above tyre_free_radius_m, the "
                       "unloaded radius: %.17g m against %.17g m; the drive force would act "
                       "below the tyre's contact)",
                       v, p->tyre_free_radius_m);
        return msg;
    }
    {
        char range[160];
        ps_param_range_words(d, range, sizeof range);
        (void)snprintf(msg, sizeof msg, "(%.17g %s; its range: %s)", v, d->unit, range);
    }
    return msg;
}

int ps_sim_setup_probe(const ps_params *p, ps_model_kind kind, double dt_s, int rk_method,
                       const char **reason)
{
    static ps_sim probe; /* several kB: not on the stack */
    static char msg[640];
    const int rc = ps_sim_init(&probe, p, kind, dt_s, rk_method);
    if (rc != PS_OK) {
        const ps_param_desc *d = ps_params_desc_at(probe.bad_param);
        const char *why = d != NULL ? ps_sim_param_why(p, probe.bad_param, dt_s)
                                    : ps_sim_init_why(p, kind, rc);
        (void)snprintf(msg, sizeof msg, "%s%s%s%s%s", d != NULL ? "parameter " : "",
                       d != NULL ? d->name : "", d != NULL ? ": " : "", ps_strerror(rc),
                       why[0] != '\0' ? " " : "");
        (void)snprintf(msg + strlen(msg), sizeof msg - strlen(msg), "%s", why);
        *reason = msg;
    }
    return rc;
}
