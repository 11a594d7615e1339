/*
 * pedalsim/excitation.h - the built-in crank-angle-phased excitation
 * pattern, to drive the model from rest before optimal excitation tables
 * exist.
 *
 * What it does
 *   Each of the 6 exertions (hip ext/flex, knee ext/flex, ankle plantar/
 *   dorsiflexion) of the right leg is excited over a crank-angle window
 *   [on, off) (ps_params exc_<exertion>_on_rad / _off_rad, crank angle
 *   0 = right crank up, + pedalling; a window may wrap through 0); the left
 *   leg uses the same window shifted by pi. Inside the window the
 *   excitation is exc_level * exc_<exertion>_level; its edges are
 *   raised-cosine ramps of width exc_ramp_rad inside the window
 *   (C1-continuous in the crank angle; 0 gives on/off). A window shorter
 *   than two ramps peaks below its level.
 *
 * Where the default windows come from (engineering estimates)
 *   Start: the usual EMG timing of sprint pedalling (hip and knee extensors
 *   in the down-stroke, knee flexors across bottom dead centre, hip flexors
 *   in the up-stroke, plantarflexors in the down-stroke, dorsiflexors over
 *   the top; ankle levels 0.5). Then a coordinate search in 10-degree /
 *   0.1-level steps (tests/tune_excitation.c, which reproduces the values)
 *   maximised the 6-s distance of the track model from rest at 75 degrees
 *   (RK4 at 2 ms), penalising ankle angles beyond +/-40 degrees and knee
 *   flexion below 30 degrees (without the penalty full ankle excitation
 *   slams the foot to -65 degrees plantarflexion in the first 0.2 s, the
 *   unrealistic ankle motion docs/model.md section 8 warns about).
 *   Result (right leg, crank degrees): hip ext 350..210 x0.7, hip flex
 *   200..10, knee ext 330..130, knee flex 90..350, plantarflexion 350..170
 *   x0.5, dorsiflexion 160..70.
 *   Known limitation: at the default 1-ms step the ankles still reach +50
 *   degrees dorsiflexion (track: above 40 degrees for ~1.5 of the 6 s; the
 *   passive moment stops them), beyond the physiological ~30: a
 *   crank-angle pattern cannot hold the ankle. Not an optimal control
 *   solution: the optimised excitation tables are a separate feature.
 *
 * Who calls it when
 *   The front end, once per step, from the crank angle at the start of the
 *   step (ps_outputs.crank_angle_rad of the previous step), then passes u in
 *   ps_inputs. Pure; no state; ~12 ps_cos calls.
 */
#ifndef PEDALSIM_EXCITATION_H
#define PEDALSIM_EXCITATION_H

#include "pedalsim/params.h"
#include "pedalsim/sim.h"

/* Excitation of one window at crank angle crank_rad (any value; taken
 * modulo 2 pi), in [0, level]. The window runs forward from on_rad to
 * off_rad (modulo 2 pi: [on, off) wraps through 0); on == off (also 2 pi
 * and 0) is empty, off - on >= 2 pi (on 0, off 2 pi) the whole revolution,
 * level everywhere without ramps. */
double ps_excitation_window(double crank_rad, double on_rad, double off_rad, double ramp_rad,
                            double level);

/* All 12 generators (sim.h order) at crank angle crank_rad from p's
 * exc_* parameters. p and u not NULL. */
void ps_excitation_builtin(const ps_params *p, double crank_rad, double u[PS_N_GEN]);

#endif /* PEDALSIM_EXCITATION_H */
