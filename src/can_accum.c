/* can_accum.c - the power-meter accumulators of the CAN stream: crank
 * events, accumulated torque, crank work, distance. See pedalsim/can_stream.h
 * ("Accumulators") for the definitions. */
#include "can_stream_internal.h"

#include <float.h>

#include "pedalsim/math.h"

/* AccumTorque rolls over at 2048 N*m (65536 / 32); the latched sum is kept
 * reduced modulo this span so its precision does not decay in long runs
 * (2048 is a power of two: the reduction is exact). */
#define TORQUE_SPAN_NM 2048.0

static double wrap_span(double x, double span)
{
    double r = x - span * ps_floor(x / span);
    if (r >= span) {
        r -= span;
    }
    if (r < 0.0) {
        r += span;
    }
    return r;
}

uint32_t ps_can_wrap_floor(double x, double m)
{
    double q;
    if (!ps_isfinite(x)) {
        return 0u;
    }
    q = wrap_span(ps_floor(x), m);
    return (uint32_t)q;
}

void ps_can_accum_reset(ps_can_tx *tx)
{
    tx->have_prev = false;
    tx->prev_step = 0;
    tx->prev_t_s = 0.0;
    tx->prev_angle_rad = 0.0;
    tx->prev_torque_Nm = 0.0;
    tx->prev_power_W = 0.0;
    tx->prev_distance_m = 0.0;
    tx->next_event_angle_rad = 0.0;
    tx->crank_revs = 0;
    tx->last_event_t_s = 0.0;
    tx->t_offset_s = 0.0;
    tx->have_time = false;
    tx->rev_torque_Nm = 0.0;
    tx->event_torque_Nm = 0.0;
    tx->energy_J = 0.0;
    tx->event_energy_J = 0.0;
    tx->counted_energy_J = 0.0;
    tx->distance_m = 0.0;
    tx->power_events = 0;
}

/* Keeps out (with its torque and power limited to their signals' ranges)
 * as the previous outputs the next step integrates from. */
static void keep_prev(ps_can_tx *tx, const ps_outputs *out, double torque, double power)
{
    tx->prev_step = out->step;
    tx->prev_t_s = out->t_s;
    tx->prev_angle_rad = out->crank_angle_rad;
    tx->prev_torque_Nm = torque;
    tx->prev_power_W = power;
    tx->prev_distance_m = out->distance_m;
}

static void rebase(ps_can_tx *tx, const ps_outputs *out, double torque, double power)
{
    if (tx->have_time && out->t_s < tx->prev_t_s) {
        /* the stream's time goes on from the last output's */
        tx->t_offset_s += tx->prev_t_s - out->t_s;
    }
    tx->have_time = true;
    tx->have_prev = true;
    keep_prev(tx, out, torque, power);
    /* the next multiple of 2 pi strictly above the present angle */
    tx->next_event_angle_rad =
        (ps_floor(out->crank_angle_rad / PS_CAN_TWO_PI) + 1.0) * PS_CAN_TWO_PI;
    if (tx->next_event_angle_rad <= out->crank_angle_rad) {
        tx->next_event_angle_rad += PS_CAN_TWO_PI;
    }
}

/* Crank events passed going from prev_angle_rad to angle (both within
 * +-PS_CAN_MAX_CRANK_RAD, angle >= next_event_angle_rad): counted by
 * division, so the cost is O(1) whatever the jump. The events lie at
 * next + i 2 pi, i = 0 .. n; the quotient below is within one of the
 * exact count at these magnitudes (ulp(1e12) = 1.2e-4 rad, 5e4 times
 * smaller than 2 pi), so one correction each way makes it exact. For one
 * event per step (every real run) this is the arithmetic of stepping the
 * event angle by 2 pi, bit for bit. */
static void crank_events(ps_can_tx *tx, double angle, double dtheta, double dt, double dtorque)
{
    const double next = tx->next_event_angle_rad;
    double n = ps_floor((angle - next) / PS_CAN_TWO_PI); /* >= 0: angle >= next */
    double last = next + n * PS_CAN_TWO_PI;
    double f, rev;
    if (last > angle) { /* n >= 1 here: n = 0 gives last = next <= angle */
        n -= 1.0;
        last = next + n * PS_CAN_TWO_PI;
    }
    if (last + PS_CAN_TWO_PI <= angle) {
        n += 1.0;
        last += PS_CAN_TWO_PI;
    }
    /* dtheta > 0 here: prev angle < next event <= last <= angle */
    f = (last - tx->prev_angle_rad) / dtheta;
    if (!(f >= 0.0)) {
        f = 0.0;
    } else if (f > 1.0) {
        f = 1.0;
    }
    tx->crank_revs += ps_can_wrap_floor(n + 1.0, 4294967296.0); /* mod 2^32 */
    tx->last_event_t_s = tx->prev_t_s + f * dt + tx->t_offset_s;
    /* the revolutions completed: their sum, negative net work counted as 0 */
    rev = tx->rev_torque_Nm + f * dtorque;
    if (rev > 0.0) {
        tx->event_torque_Nm = wrap_span(tx->event_torque_Nm + rev, TORQUE_SPAN_NM);
    }
    tx->rev_torque_Nm = dtorque - f * dtorque; /* the new revolution's part */
    tx->next_event_angle_rad = last + PS_CAN_TWO_PI;
}

/* x limited to [lo, hi]; *limited set when it was outside. The ranges
 * below are the generated codec's (encoding -DBL_MAX and DBL_MAX saturates
 * to the DBC's [min|max]), so they follow the DBC. */
static double to_range(double x, double lo, double hi, bool *limited)
{
    if (x < lo) {
        *limited = true;
        return lo;
    }
    if (x > hi) {
        *limited = true;
        return hi;
    }
    return x;
}

/* Two functions rather than one taking the codec as function pointers:
 * the Cortex-M7 image's static stack bound (stack-report.py) follows
 * direct calls only. */
static double torque_in_range(double x, bool *limited)
{
    int16_t lo, hi;
    (void)ps_can_crank_torque_torque_total_encode(-DBL_MAX, &lo);
    (void)ps_can_crank_torque_torque_total_encode(DBL_MAX, &hi);
    return to_range(x, ps_can_crank_torque_torque_total_decode(lo),
                    ps_can_crank_torque_torque_total_decode(hi), limited);
}

static double power_in_range(double x, bool *limited)
{
    int16_t lo, hi;
    (void)ps_can_crank_motion_crank_power_encode(-DBL_MAX, &lo);
    (void)ps_can_crank_motion_crank_power_encode(DBL_MAX, &hi);
    return to_range(x, ps_can_crank_motion_crank_power_decode(lo),
                    ps_can_crank_motion_crank_power_decode(hi), limited);
}

bool ps_can_accum_update(ps_can_tx *tx, const ps_outputs *out)
{
    double dtheta, dt, dtorque, energy, distance, torque, power;
    bool limited = false;
    if (!ps_isfinite(out->t_s) || !ps_isfinite(out->crank_angle_rad) ||
        !ps_isfinite(out->crank_torque_total_Nm) || !ps_isfinite(out->crank_power_W) ||
        !ps_isfinite(out->distance_m) ||
        !(ps_fabs(out->crank_angle_rad) <= PS_CAN_MAX_CRANK_RAD)) {
        return true; /* nothing integrated; the next step in range re-bases */
    }
    if (tx->have_prev && out->step == tx->prev_step) {
        return false; /* stopped: no progress */
    }
    /* torque and power as the CrankTorque / CrankMotion frames can carry
     * them (a value beyond is limited and counts as a saturation): an
     * increment then stays far inside the accumulator's roll-over (at most
     * 655.36 of 2048 N*m per revolution, 8192 of 65536 W per power event),
     * so a receiver's difference never aliases */
    torque = torque_in_range(out->crank_torque_total_Nm, &limited);
    power = power_in_range(out->crank_power_W, &limited);
    if (!tx->have_prev || out->step != tx->prev_step + 1u) {
        rebase(tx, out, torque, power);
        return limited;
    }
    dtheta = out->crank_angle_rad - tx->prev_angle_rad;
    dt = out->t_s - tx->prev_t_s;
    /* sum of mean torque per revolution = integral of torque d(theta) / 2 pi */
    dtorque = 0.5 * (tx->prev_torque_Nm + torque) * dtheta / PS_CAN_TWO_PI;
    energy = tx->energy_J + 0.5 * (tx->prev_power_W + power) * dt;
    distance = tx->distance_m + (out->distance_m - tx->prev_distance_m);
    if (!ps_isfinite(dt) || !ps_isfinite(dtorque) || !ps_isfinite(energy) ||
        !ps_isfinite(distance)) {
        return true; /* an overflow: nothing integrated, the next step re-bases */
    }
    if (out->crank_angle_rad >= tx->next_event_angle_rad) {
        crank_events(tx, out->crank_angle_rad, dtheta, dt, dtorque);
    } else {
        tx->rev_torque_Nm += dtorque;
    }
    tx->energy_J = energy;
    tx->distance_m = distance;
    keep_prev(tx, out, torque, power);
    return limited;
}

void ps_can_accum_power_event(ps_can_tx *tx)
{
    const double w = tx->energy_J - tx->event_energy_J;
    if (w > 0.0) {
        tx->counted_energy_J += w;
    }
    tx->event_energy_J = tx->energy_J;
}
