/* test_model_ground.c - the track model's validity at the ground
 * (ps_model_ground_check, model.h): the only ground contacts are the two
 * tyres, so a state with the bottom bracket, the hip, the chassis centre
 * of mass or an axle below the track is outside the model. A rider strong
 * enough to flip the bicycle backwards (strength_scale 2.5: the pitch
 * passes 90 deg at 0.84 s) used to be simulated on with the rider below
 * the track and a distance reported (28.3 m, 26 kW of peak power); the step
 * now fails with PS_ERR_GROUND when the frame meets the ground, and tyres
 * too soft to carry the weight above the track refuse the initial state. */
#include <math.h>
#include <string.h>

#include "pedalsim/error.h"
#include "pedalsim/excitation.h"
#include "pedalsim/params.h"
#include "pedalsim/sim.h"
#include "ps_test.h"

static ps_sim sim; /* large: static storage */

/* Runs the built-in excitation for up to n steps; returns the first error
 * (PS_OK when all ran) and the largest |pitch| of the good steps. */
static int run(int n, double *max_pitch)
{
    ps_inputs in;
    int k, rc = PS_OK;
    memset(&in, 0, sizeof in);
    *max_pitch = 0.0;
    for (k = 0; k < n && rc == PS_OK; k++) {
        const ps_outputs *o = ps_sim_outputs(&sim);
        ps_excitation_builtin(&sim.model.p, o->crank_angle_rad, in.u);
        rc = ps_sim_step(&sim, &in, NULL);
        if (rc == PS_OK) {
            *max_pitch = fmax(*max_pitch, fabs(ps_sim_outputs(&sim)->frame_pitch_rad));
        }
    }
    return rc;
}

static void the_optimal_start_stays_on_the_track(void)
{
    ps_params p;
    double pitch;
    ps_params_default(&p);
    PS_CHECK_EQ_INT(ps_sim_init(&sim, &p, PS_MODEL_TRACK, 1e-3, PS_RK_RK4), PS_OK);
    PS_CHECK_EQ_INT(run(6000, &pitch), PS_OK);
    PS_CHECK_LE(pitch, 0.05);
    PS_INFO("built-in pattern, 6 s: largest |pitch| %.4f rad", pitch);
}

static void a_flip_backwards_stops_the_run(void)
{
    ps_params p;
    ps_inputs in;
    double pitch;
    ps_params_default(&p);
    p.strength_scale = 2.5;
    PS_CHECK_EQ_INT(ps_sim_init(&sim, &p, PS_MODEL_TRACK, 1e-3, PS_RK_RK4), PS_OK);
    PS_CHECK_EQ_INT(run(6000, &pitch), PS_ERR_GROUND);
    PS_CHECK_EQ_INT(sim.fail_code, PS_ERR_GROUND);
    PS_CHECK(sim.fail_step > 800u && sim.fail_step < 1500u);
    PS_CHECK(pitch > 1.2); /* the last good step: reared far up */
    memset(&in, 0, sizeof in);
    PS_CHECK_EQ_INT(ps_sim_step(&sim, &in, NULL), PS_ERR_STATE);
    PS_INFO("strength_scale 2.5: stopped at step %llu, pitch %.2f rad before",
            (unsigned long long)sim.fail_step, pitch);
    /* the ergometer has no ground: the same rider pedals on */
    PS_CHECK_EQ_INT(ps_sim_init(&sim, &p, PS_MODEL_ERGOMETER, 1e-3, PS_RK_RK4), PS_OK);
    PS_CHECK_EQ_INT(run(1500, &pitch), PS_OK);
}

static void states_below_the_track(void)
{
    ps_params p;
    double x[PS_MODEL_MAX_X];
    const ps_model *m = &sim.model;
    ps_params_default(&p);
    PS_CHECK_EQ_INT(ps_sim_init(&sim, &p, PS_MODEL_TRACK, 1e-3, PS_RK_RK4), PS_OK);
    memcpy(x, sim.x, sizeof x);
    PS_CHECK_EQ_INT(ps_model_ground_check(m, x), PS_OK);
    x[m->x_q + m->q_pitch] = 1.7; /* reared past the vertical: the hip is down */
    PS_CHECK_EQ_INT(ps_model_ground_check(m, x), PS_ERR_GROUND);
    memcpy(x, sim.x, sizeof x);
    x[m->x_q + m->q_z] = -0.01; /* the bottom bracket under the surface */
    PS_CHECK_EQ_INT(ps_model_ground_check(m, x), PS_ERR_GROUND);
    memcpy(x, sim.x, sizeof x);
    x[m->x_q + m->q_z] = NAN;
    PS_CHECK_EQ_INT(ps_model_ground_check(m, x), PS_ERR_GROUND);
    /* tyres too soft for the weight: the equilibrium has the axles and the
     * bottom bracket below the track (it was accepted, 23.2 m) */
    p.tyre_kz_N_m = 1000.0;
    PS_CHECK_EQ_INT(ps_sim_init(&sim, &p, PS_MODEL_TRACK, 1e-3, PS_RK_RK4), PS_ERR_GROUND);
    PS_CHECK_EQ_INT(ps_sim_init(&sim, &p, PS_MODEL_ERGOMETER, 1e-3, PS_RK_RK4), PS_OK);
}

int main(void)
{
    PS_RUN(the_optimal_start_stays_on_the_track);
    PS_RUN(a_flip_backwards_stops_the_run);
    PS_RUN(states_below_the_track);
    return ps_test_summary("model_ground");
}
