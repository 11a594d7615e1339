/*
 * optimize_policy.h - the excitation policies searched by `pedalsim
 * optimize` (targets/linux): crank-angle-phased windows whose edges and
 * levels may vary along the start-up.
 *
 * The policy
 *   Each of the 12 torque generators g (sim.h order) is excited over a
 *   crank-angle window of its leg: with theta the leg's crank angle (right:
 *   the crank angle; left: + pi), omega the crank rate (rad/s) and
 *   theta_e = theta + omega * lead, the window starts at on_g and lasts
 *   len_g, where the rising edge uses lead = lead_on_s and the falling edge
 *   lead = lead_off_s (a cadence-dependent phase advance that lets the
 *   activation dynamics' delay be anticipated: the window opens
 *   omega * lead_on_s earlier and closes omega * lead_off_s earlier than at
 *   rest). Inside the window the excitation is amp_g (a level outside
 *   [0, 1] acts as the nearer bound), with raised-cosine edges of width
 *   ramp_rad (C1 in the crank angle, so the distance is a smooth function
 *   of every parameter); a window shorter than two ramps peaks below
 *   amp_g.
 *
 *   on_g, len_g, amp_g are piecewise-linear functions of a progress
 *   variable s (the time in s, or the cadence in rpm) through n_nodes
 *   nodes, constant beyond the first and last node; n_nodes = 1 makes them
 *   constants. With `mirrored` the left leg uses the right leg's values
 *   (the usual 180-degree symmetry), halving the number of variables.
 *   The initial absolute foot (sole) angles of both legs are part of the
 *   policy (they are decision variables of the optimisation).
 *
 *   ps_policy_u gives the excitations unrounded (a smooth function of the
 *   variables, for the search); ps_policy_quantize rounds them to multiples
 *   of 2^-15 (PS_TABLE_U_SCALE in pedalsim/table.h), the resolution in which
 *   tables store them, for the final trajectory a table is made from.
 *
 * Decision vector
 *   ps_policy_pack / _unpack map a policy to its variables, in the order:
 *   foot_r, foot_l, lead_on, lead_off, ramp, then per node, per generator
 *   (6 when mirrored, else 12): on, len, amp. ps_policy_bounds gives each
 *   variable's box.
 */
#ifndef PS_OPTIMIZE_POLICY_H
#define PS_OPTIMIZE_POLICY_H

#include <stddef.h>

#include "pedalsim/params.h"
#include "pedalsim/sim.h"

#define PS_POLICY_MAX_NODES 33
#define PS_POLICY_AXIS_TIME 0    /* nodes at times, s         */
#define PS_POLICY_AXIS_CADENCE 1 /* nodes at cadences, rpm    */
#define PS_POLICY_N_GLOBAL 5     /* foot_r, foot_l, lead_on, lead_off, ramp */

typedef struct {
    int mirrored;
    int axis;
    int n_nodes;                        /* 1..PS_POLICY_MAX_NODES */
    double node[PS_POLICY_MAX_NODES];   /* strictly increasing    */
} ps_policy_layout;

typedef struct {
    ps_policy_layout lay;
    double foot_r_rad, foot_l_rad;      /* initial absolute sole angles     */
    double lead_on_s, lead_off_s;       /* phase advance of the edges       */
    double ramp_rad;                    /* raised-cosine edge width         */
    double on_rad[PS_POLICY_MAX_NODES][PS_N_GEN];
    double len_rad[PS_POLICY_MAX_NODES][PS_N_GEN];
    double amp[PS_POLICY_MAX_NODES][PS_N_GEN];
} ps_policy;

/* Number of decision variables of a layout. */
size_t ps_policy_dim(const ps_policy_layout *lay);

/* Boxes of the variables (lo[dim], hi[dim]); foot angles within +-0.5 rad
 * of base's init_foot_angle_*, on within +-pi of its start value start_on
 * (an array of 6 exertions, right leg), len in [0, 2 pi], amp in [0, 1],
 * leads in [-0.05, 0.2] s, ramp in [0.05, 1.5] rad. */
void ps_policy_bounds(const ps_policy_layout *lay, const ps_params *base, const double *start_on,
                      double *lo, double *hi);

void ps_policy_pack(const ps_policy *pol, double *v);
void ps_policy_unpack(const ps_policy_layout *lay, const double *v, ps_policy *pol);

/* The policy of the built-in excitation windows (params exc_*), on a
 * layout with every node equal, leads 0. */
void ps_policy_from_params(const ps_policy_layout *lay, const ps_params *p, ps_policy *pol);

/* Re-expresses src on another layout (its values at the new nodes;
 * mirrored -> unmirrored copies the right leg to the left): the warm start
 * of a refinement. Exact when dst's nodes include src's. */
void ps_policy_resample(const ps_policy *src, const ps_policy_layout *dst_lay, ps_policy *dst);

/* Excitations in [0, 1] at time t_s, crank angle crank_rad, crank rate
 * rate_rad_s (cadence = rate * 60 / (2 pi)). */
void ps_policy_u(const ps_policy *pol, double t_s, double crank_rad, double rate_rad_s,
                 double u[PS_N_GEN]);

/* Rounds u[12] in place to the nearest multiples of 2^-15. */
void ps_policy_quantize(double u[PS_N_GEN]);

#endif /* PS_OPTIMIZE_POLICY_H */
