/*
 * rider.c - the long-session rider: pattern x effort with a PI effort
 * controller on cadence or power (pedalsim/rider.h).
 */
#include "pedalsim/rider.h"

#include <stddef.h>

#include "pedalsim/error.h"
#include "pedalsim/excitation.h"
#include "pedalsim/math.h"
#include "pedalsim/table.h"

void ps_rider_pattern_builtin(const void *ctx, double crank_rad, double cadence_rpm,
                              double u[PS_N_GEN])
{
    (void)cadence_rpm;
    ps_excitation_builtin((const ps_params *)ctx, crank_rad, u);
}

void ps_rider_pattern_map(const void *ctx, double crank_rad, double cadence_rpm,
                          double u[PS_N_GEN])
{
    ps_table_map_u((const ps_table_map *)ctx, crank_rad, cadence_rpm, u);
}

void ps_rider_params_default(ps_rider_params *rp)
{
    if (rp == NULL) {
        return;
    }
    rp->kp_cad_1_rpm = 0.1;
    rp->ki_cad_1_rpm_s = 0.05;
    rp->kp_pow_1_W = 2e-4;
    rp->ki_pow_1_W_s = 4e-4;
    rp->effort_min = 0.08;
    rp->start_effort = 1.0;
    rp->cadence_tau_s = 0.2;
    rp->cadence_rate_rpm_s = 10.0;
    rp->limit_s = 3.0;
}

static int in(double v, double lo, double hi)
{
    return v >= lo && v <= hi;
}

int ps_rider_params_check(const ps_rider_params *rp)
{
    if (rp == NULL) {
        return PS_ERR_ARG;
    }
    if (!ps_isfinite(rp->kp_cad_1_rpm) || !ps_isfinite(rp->ki_cad_1_rpm_s) ||
        !ps_isfinite(rp->kp_pow_1_W) || !ps_isfinite(rp->ki_pow_1_W_s) ||
        !ps_isfinite(rp->effort_min) || !ps_isfinite(rp->start_effort) ||
        !ps_isfinite(rp->cadence_tau_s) || !ps_isfinite(rp->cadence_rate_rpm_s) || !ps_isfinite(rp->limit_s)) {
        return PS_ERR_NONFINITE;
    }
    if (!in(rp->kp_cad_1_rpm, 0.0, 1.0) || !in(rp->ki_cad_1_rpm_s, 0.0, 1.0) ||
        !in(rp->kp_pow_1_W, 0.0, 0.1) || !in(rp->ki_pow_1_W_s, 0.0, 0.1) ||
        !in(rp->effort_min, 0.0, 1.0) || !in(rp->start_effort, 0.0, 1.0) ||
        !in(rp->cadence_tau_s, 0.0, 10.0) || !in(rp->cadence_rate_rpm_s, 0.0, 1e4) || !in(rp->limit_s, 0.0, 600.0)) {
        return PS_ERR_RANGE;
    }
    return PS_OK;
}

int ps_rider_init(ps_rider *r, const ps_rider_params *rp, ps_rider_pattern_fn pattern,
                  const void *pattern_ctx)
{
    int rc;
    if (r == NULL || rp == NULL || pattern == NULL) {
        return PS_ERR_ARG;
    }
    rc = ps_rider_params_check(rp);
    if (rc != PS_OK) {
        return rc;
    }
    r->rp = *rp;
    r->pattern = pattern;
    r->pattern_ctx = pattern_ctx;
    ps_rider_reset(r);
    return PS_OK;
}

void ps_rider_reset(ps_rider *r)
{
    if (r == NULL) {
        return;
    }
    r->mode = PS_RIDER_FIXED;
    r->effort = 0.0;
    r->i = -1.0; /* set from the first target's ceiling */
    r->e = 0.0;
    r->cad_f = 0.0;
    r->cad_ref = 0.0;
    r->sat_t_s = 0.0;
    r->limited = 0;
    r->fresh = 1;
    r->t_s = 0.0;
    r->prev_t_s = 0.0;
    r->prev_angle_rad = 0.0;
    r->bin_angle_rad = 0.0;
    r->slot = 0;
    r->n_cross = 0;
    ps_rev_meter_reset(&r->meter);
}

#define RIDER_PI 3.14159265358979323846
#define WIN_N PS_RIDER_WIN_BINS
#define WIN_BIN_RAD (RIDER_PI / (double)WIN_N)

/* Angles the window works with: finite and small enough that a 5-degree
 * step is still resolved (1e12 rad is about 5000 years at 200 rpm). */
static int win_angle_ok(double a)
{
    return ps_isfinite(a) && ps_fabs(a) < 1e12;
}

/* The crank-angle window (rider.h "c_f"): restarts at the crank angle a
 * (win_angle_ok). */
static void win_restart(ps_rider *r, double a)
{
    r->bin_angle_rad = ps_floor(a / WIN_BIN_RAD) * WIN_BIN_RAD;
    r->slot = 0;
    r->n_cross = 0;
}

/* Records the 5-degree boundaries the crank crossed since the last step
 * (times interpolated linearly within the step) and returns the mean
 * cadence (rpm) over the last half revolution, or -1 while the window is
 * not full (or was restarted: crank turned backwards, jumped more than
 * half a revolution in a step, or a non-finite angle). */
static double win_cadence(ps_rider *r, double a)
{
    const double a0 = r->prev_angle_rad;
    const double t0 = r->prev_t_s;
    const double t1 = r->t_s;
    if (!win_angle_ok(a) || !win_angle_ok(a0) || a < a0 || a - a0 > RIDER_PI) {
        if (win_angle_ok(a)) {
            win_restart(r, a);
        } else {
            r->n_cross = 0;
        }
        return -1.0;
    }
    while (r->bin_angle_rad + WIN_BIN_RAD <= a) {
        r->bin_angle_rad += WIN_BIN_RAD;
        r->slot = r->slot < WIN_N ? r->slot + 1 : 0;
        /* a > a0 here: the boundary lies in (a0, a] */
        r->bin_t[r->slot] = t0 + (r->bin_angle_rad - a0) / (a - a0) * (t1 - t0);
        if (r->n_cross <= WIN_N) {
            r->n_cross++;
        }
    }
    if (r->n_cross <= WIN_N) {
        return -1.0;
    }
    {
        /* the oldest slot: the boundary half a revolution before the last */
        const int oldest = r->slot < WIN_N ? r->slot + 1 : 0;
        const double span_t = t1 - r->bin_t[oldest];
        const double span_a = a - (r->bin_angle_rad - (double)WIN_N * WIN_BIN_RAD);
        return span_t > 0.0 ? span_a / span_t * (60.0 / (2.0 * RIDER_PI)) : -1.0;
    }
}

static int check_target(const ps_rider_target *t)
{
    if (!in(t->effort_max, 0.0, 1.0) || !in(t->cadence_rpm, 0.0, 250.0) ||
        !in(t->power_W, 0.0, PS_ERG_MAX_W)) {
        return PS_ERR_RANGE; /* NaN fails the comparisons too */
    }
    return PS_OK;
}

/* Anti-windup by conditional integration: of the step's increment di only
 * the part that brings the output to the bound it pushes towards is kept
 * (all of it when the output stays inside), and the output is then that
 * bound. Dropping the whole increment instead left the effort just below
 * the ceiling, by less than one increment, for as long as the error stayed
 * constant: never at the ceiling, so never `limited` (a target 1.3 rpm out
 * of reach at a steady cadence: effort 0.99998 for a minute). The
 * integrator itself stays in [lo, hi]. Returns the effort, in [lo, hi]. */
static double pi_out(ps_rider *r, double pe, double di, double lo, double hi)
{
    const double trial = pe + r->i + di;
    double out;
    int bound = 0;
    if (trial > hi && di > 0.0) {
        if (hi - pe > r->i) {
            r->i = hi - pe;
        }
        bound = 1;
    } else if (trial < lo && di < 0.0) {
        if (lo - pe < r->i) {
            r->i = lo - pe;
        }
        bound = -1;
    } else {
        r->i += di;
    }
    if (r->i > hi) {
        r->i = hi;
    } else if (r->i < lo) {
        r->i = lo;
    }
    if (bound != 0) {
        return bound > 0 ? hi : lo;
    }
    out = pe + r->i;
    return out > hi ? hi : (out < lo ? lo : out);
}

int ps_rider_step(ps_rider *r, const ps_rider_target *t, const ps_outputs *now, double dt_s,
                  double u[PS_N_GEN])
{
    const ps_rider_params *rp;
    double hi, lo, cad, effort, di;
    int mode, g, rc;
    if (u != NULL) {
        for (g = 0; g < PS_N_GEN; g++) {
            u[g] = 0.0;
        }
    }
    if (r == NULL || t == NULL || now == NULL || u == NULL) {
        return PS_ERR_ARG;
    }
    rc = check_target(t);
    if (rc != PS_OK || !(dt_s > 0.0 && dt_s <= 1.0)) {
        return PS_ERR_RANGE;
    }
    rp = &r->rp;
    hi = t->effort_max;
    lo = rp->effort_min < hi ? rp->effort_min : hi;
    cad = ps_isfinite(now->cadence_rpm) ? now->cadence_rpm : 0.0;
    mode = t->cadence_rpm > 0.0 ? PS_RIDER_CADENCE
                                : (t->power_W > 0.0 ? PS_RIDER_POWER : PS_RIDER_FIXED);
    if (r->fresh) {
        r->cad_f = cad;
        r->cad_ref = t->cadence_rpm; /* start-up: the target itself */
        r->i = rp->start_effort * hi;
        r->mode = mode;
        r->fresh = 0;
        if (win_angle_ok(now->crank_angle_rad)) {
            win_restart(r, now->crank_angle_rad);
        } else {
            r->n_cross = 0;
        }
    } else {
        const double cw = win_cadence(r, now->crank_angle_rad);
        if (cw >= 0.0) {
            r->cad_f = cw;
        } else {
            r->cad_f += (cad - r->cad_f) * (dt_s / (rp->cadence_tau_s + dt_s));
        }
    }
    r->prev_angle_rad = now->crank_angle_rad;
    r->prev_t_s = r->t_s;
    r->t_s += dt_s;
    if (mode != r->mode) {
        /* bumpless: the new controller continues from the effort in use */
        r->i = r->effort;
        r->e = 0.0;
        r->cad_ref = r->cad_f;
        r->mode = mode;
        ps_rev_meter_reset(&r->meter);
    }
    di = 0.0;
    if (ps_rev_meter_add(&r->meter, now->crank_angle_rad, now->crank_power_W, dt_s) &&
        mode == PS_RIDER_POWER) {
        r->e = t->power_W - r->meter.rev_power_W;
        di = rp->ki_pow_1_W_s * r->e * r->meter.rev_time_s;
    }
    switch (mode) {
    case PS_RIDER_CADENCE:
        if (rp->cadence_rate_rpm_s > 0.0) {
            const double d = rp->cadence_rate_rpm_s * dt_s;
            r->cad_ref = t->cadence_rpm > r->cad_ref + d   ? r->cad_ref + d
                         : t->cadence_rpm < r->cad_ref - d ? r->cad_ref - d
                                                           : t->cadence_rpm;
        } else {
            r->cad_ref = t->cadence_rpm;
        }
        /* the reference stays between the cadence and the target: it never
         * runs ahead of an unreachable target (no windup of the ramp) */
        {
            const double a = r->cad_f < t->cadence_rpm ? r->cad_f : t->cadence_rpm;
            const double b = r->cad_f < t->cadence_rpm ? t->cadence_rpm : r->cad_f;
            r->cad_ref = r->cad_ref < a ? a : (r->cad_ref > b ? b : r->cad_ref);
        }
        r->e = r->cad_ref - r->cad_f;
        effort = pi_out(r, rp->kp_cad_1_rpm * r->e, rp->ki_cad_1_rpm_s * r->e * dt_s, lo, hi);
        break;
    case PS_RIDER_POWER:
        effort = pi_out(r, rp->kp_pow_1_W * r->e, di, lo, hi);
        break;
    default:
        r->e = 0.0;
        r->i = hi;
        effort = hi;
        break;
    }
    {
        /* at the ceiling with the target still ahead; `limited` needs it now
         * too, or limit_s = 0 would flag every step (0 s >= 0 s) */
        const int at_ceiling = mode != PS_RIDER_FIXED && effort >= hi && r->e > 0.0;
        r->sat_t_s = at_ceiling ? r->sat_t_s + dt_s : 0.0;
        r->limited = at_ceiling && r->sat_t_s >= rp->limit_s;
    }
    r->effort = effort;
    r->pattern(r->pattern_ctx, now->crank_angle_rad, cad, u);
    for (g = 0; g < PS_N_GEN; g++) {
        double v = u[g] * effort;
        u[g] = v > 0.0 ? (v < 1.0 ? v : 1.0) : 0.0; /* NaN from a bad pattern: 0 */
    }
    return PS_OK;
}
