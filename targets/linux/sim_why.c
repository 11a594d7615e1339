/* sim_why.c - the reason ps_sim_init refused the parameters (sim_why.h). */
#include "sim_why.h"

#include "pedalsim/error.h"
#include "pedalsim/model.h"

const char *ps_sim_init_why(const ps_params *p, ps_model_kind kind, int rc)
{
    static ps_model m; /* several kB: not on the stack */
    double x[PS_MODEL_MAX_X];
    int legs;
    if (rc == PS_ERR_SINGULAR) {
        return "(a singular leg posture at the initial crank and foot angles, e.g. a "
               "straight knee)";
    }
    if (rc != PS_ERR_RANGE || p == NULL ||
        ps_model_init(&m, p, PS_MODEL_ERGOMETER) != PS_OK) {
        return "";
    }
    legs = ps_model_initial_state(&m, x);
    if (legs == PS_ERR_RANGE) {
        return "(a pedal out of the leg's reach at the initial crank and foot angles: see "
               "rider_stature_m and the *_length_ref_m, hip_x_m / hip_z_m, crank_length_m, "
               "foot_pedal_*_m and init_*_angle_rad)";
    }
    if (legs == PS_OK && kind == PS_MODEL_TRACK) {
        return "(no static equilibrium on both tyres: a wheel leaves the ground under the "
               "weight, e.g. gravity_m_s2 = 0 or the centre of mass ahead of the front or "
               "behind the rear axle)";
    }
    return "";
}
