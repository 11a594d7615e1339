/*
 * sim_why.h - why ps_sim_init refused a parameter set that passed
 * ps_params_check, as one phrase for the command line's messages
 * (`pedalsim sim`, `pedalsim params --model`).
 *
 * ps_sim_init returns PS_ERR_RANGE when a pedal is out of the leg's reach
 * at the initial crank and foot angles, when the closed legs have a joint
 * outside the human range, and, for the track model, when the static
 * equilibrium on the tyre springs leaves a wheel off the ground (model.h
 * ps_model_initial_state). They are told apart through the public model
 * API (ps_model_initial_posture, ps_model_outside_range): the legs close on
 * the ergometer (no tyres) exactly as on the track model, whose legs, hip
 * and cranks are the same.
 *
 * Cost: one ps_model_init and one ps_model_initial_state (microseconds);
 * uses static storage for the model (not reentrant; the command line is one
 * thread).
 */
#ifndef PS_SIM_WHY_H
#define PS_SIM_WHY_H

#include "pedalsim/params.h"
#include "pedalsim/sim.h"

/* The reason for error rc of ps_sim_init(p, kind): a phrase starting with
 * "(" and ending with ")", or "" when there is nothing to add to
 * ps_strerror(rc). Never NULL; static storage (overwritten by the next
 * call). */
const char *ps_sim_init_why(const ps_params *p, ps_model_kind kind, int rc);

/* Why ps_sim_init refused parameter bad_param (its sim->bad_param) at
 * step dt_s: "(value unit; its range: ...)" (ps_param_range_words), or for a Baumgarte gain
 * within its range but too large for the step (sim.h) the product and the
 * bound, for a rolling radius above the unloaded one both radii; "" for no
 * entry. Static storage, overwritten by the next call. */
const char *ps_sim_param_why(const ps_params *p, size_t bad_param, double dt_s);

/* Whether the model can be set up from p (ps_sim_init on a probe in static
 * storage): PS_OK, or ps_sim_init's error with *reason set to the whole
 * phrase, ps_strerror(rc) then ps_sim_init_why's, or for a parameter
 * "parameter NAME: " ps_strerror(rc) then ps_sim_param_why's (static storage,
 * overwritten by the next call). For commands that refuse such parameters
 * before they start (optimize, run, a scenario's param lines). */
int ps_sim_setup_probe(const ps_params *p, ps_model_kind kind, double dt_s, int rk_method,
                       const char **reason);

#endif /* PS_SIM_WHY_H */
