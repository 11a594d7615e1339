/*
 * trainer_erg.c - the ERG law with its spiral-of-death protection
 * (pedalsim/trainer_ctl.h "ERG law").
 */
#include <stddef.h>

#include "pedalsim/error.h"
#include "pedalsim/math.h"
#include "pedalsim/trainer_ctl.h"
#include "trainer_ctl_internal.h"

void ps_erg_params_default(ps_erg_params *ep)
{
    if (ep == NULL) {
        return;
    }
    ep->ramp_W_s = 200.0;
    ep->guard_rpm = 60.0;
    ep->stall_rpm = 20.0;
    ep->stall_s = 2.0;
    ep->resume_rpm = 30.0;
    ep->kp = 0.0;
    ep->ki_1_s = 0.2;
    ep->i_max_frac = 0.2;
    ep->omega_min_rad_s = 1.0;
    ep->cadence_tau_s = 0.3;
    ep->speed_tau_s = 0.05;
}

static int in(double v, double lo, double hi)
{
    return v >= lo && v <= hi;
}

int ps_erg_params_check(const ps_erg_params *ep)
{
    if (ep == NULL) {
        return PS_ERR_ARG;
    }
    if (!ps_isfinite(ep->ramp_W_s) || !ps_isfinite(ep->guard_rpm) ||
        !ps_isfinite(ep->stall_rpm) || !ps_isfinite(ep->stall_s) ||
        !ps_isfinite(ep->resume_rpm) || !ps_isfinite(ep->kp) || !ps_isfinite(ep->ki_1_s) ||
        !ps_isfinite(ep->i_max_frac) || !ps_isfinite(ep->omega_min_rad_s) ||
        !ps_isfinite(ep->cadence_tau_s) || !ps_isfinite(ep->speed_tau_s)) {
        return PS_ERR_NONFINITE;
    }
    if (!in(ep->ramp_W_s, 0.0, 1e5) || !in(ep->guard_rpm, 0.0, 250.0) ||
        !in(ep->stall_rpm, 0.0, ep->guard_rpm) || !(ep->stall_s > 0.0 && ep->stall_s <= 60.0) ||
        !in(ep->resume_rpm, ep->stall_rpm, 250.0) || !in(ep->kp, 0.0, 2.0) ||
        !in(ep->ki_1_s, 0.0, 20.0) || !in(ep->i_max_frac, 0.0, 1.0) ||
        !(ep->omega_min_rad_s > 0.0 && ep->omega_min_rad_s <= 100.0) ||
        !in(ep->cadence_tau_s, 0.0, 10.0) || !in(ep->speed_tau_s, 0.0, 10.0)) {
        return PS_ERR_RANGE;
    }
    return PS_OK;
}

/* Backward-Euler first-order low-pass: y += (x - y) dt / (tau + dt). */
static double lowpass(double y, double x, double tau, double dt)
{
    return y + (x - y) * (dt / (tau + dt));
}

void ps_erg_reset(ps_brake_ctl *c)
{
    c->target_W = 0.0;
    /* the ramp starts from the last revolution's power, within the ERG range:
     * an implausible measurement (the caller's to reject) must not seed a
     * target no command could ask for (NaN fails both tests: 0) */
    c->eff_W = 0.0;
    if (c->have_rev && c->last_rev_W > 0.0) {
        c->eff_W = c->last_rev_W < PS_ERG_MAX_W ? c->last_rev_W : PS_ERG_MAX_W;
    }
    c->use_W = 0.0;
    c->i_W = 0.0;
    c->e_W = 0.0;
    c->stall_t_s = 0.0;
    c->released = 0;
    c->guard = 0;
    c->sat_hi = 0;
    c->sat_lo = 0;
    c->have_filt = 0;
}

double ps_erg_step(ps_brake_ctl *c, double target_W, const ps_brake_meas *m, double limit_Nm)
{
    const ps_erg_params *ep = &c->ep;
    const double dt = m->dt_s;
    double cad = ps_isfinite(m->cadence_rpm) ? m->cadence_rpm : 0.0;
    double w = ps_isfinite(m->flywheel_rad_s) ? m->flywheel_rad_s : 0.0;
    double step, p_cmd, t;

    c->target_W = target_W;
    if (!c->have_filt) {
        c->cad_f = cad;
        c->cad_w = cad;
        c->w_f = w;
        c->have_filt = 1;
    } else {
        c->cad_f = lowpass(c->cad_f, cad, ep->cadence_tau_s, dt);
        c->cad_w = lowpass(c->cad_w, cad, ep->speed_tau_s, dt);
        c->w_f = lowpass(c->w_f, w, ep->speed_tau_s, dt);
    }

    /* 2b. stall release */
    if (c->released) {
        if (c->cad_f >= ep->resume_rpm) {
            c->released = 0;
            c->stall_t_s = 0.0;
            c->eff_W = 0.0; /* soft restart: ramp up from nothing */
            c->i_W = 0.0;
        } else {
            c->guard = 1;
            c->use_W = 0.0;
            c->sat_hi = 0;
            c->sat_lo = 1;
            return 0.0;
        }
    }
    c->stall_t_s = c->cad_f < ep->stall_rpm ? c->stall_t_s + dt : 0.0;
    if (c->stall_t_s >= ep->stall_s) {
        c->released = 1;
        c->guard = 1;
        c->i_W = 0.0;
        c->eff_W = 0.0;
        c->use_W = 0.0;
        c->sat_hi = 0;
        c->sat_lo = 1;
        return 0.0;
    }

    /* 1. ramp */
    step = ep->ramp_W_s > 0.0 ? ep->ramp_W_s * dt : 1e300;
    if (c->eff_W < target_W - step) {
        c->eff_W += step;
    } else if (c->eff_W > target_W + step) {
        c->eff_W -= step;
    } else {
        c->eff_W = target_W;
    }

    /* 2a. low-cadence guard */
    c->use_W = c->eff_W;
    /* the cadence of the divisor's filter: the torque use_W / w_f then
     * stays the guard's while the cadence falls (continuous at guard_rpm,
     * so the pedal stroke's ripple cannot make it chatter) */
    c->guard = ep->guard_rpm > 0.0 && c->cad_w < ep->guard_rpm;
    if (c->guard) {
        c->use_W = c->eff_W * (c->cad_w > 0.0 ? c->cad_w : 0.0) / ep->guard_rpm;
    }

    /* 4. power matching, once per completed revolution */
    if (m->rev_new && m->rev_time_s > 0.0 && ps_isfinite(m->rev_power_W)) {
        const double imax = ep->i_max_frac * c->use_W;
        double e = c->use_W - m->rev_power_W;
        c->e_W = e;
        /* losses are a few per cent: a larger error is the rider's transient
         * (kinetic energy going in or out), integrated at the bound only */
        if (e > imax) {
            e = imax;
        } else if (e < -imax) {
            e = -imax;
        }
        if (c->eff_W == target_W && !(c->sat_hi && e > 0.0) && !(c->sat_lo && e < 0.0)) {
            c->i_W += ep->ki_1_s * e * m->rev_time_s;
        }
        if (c->i_W > imax) {
            c->i_W = imax;
        } else if (c->i_W < -imax) {
            c->i_W = -imax;
        }
    }

    /* 3. feed-forward torque and 5. clamp */
    p_cmd = c->use_W + c->i_W + ep->kp * c->e_W;
    t = p_cmd / (c->w_f > ep->omega_min_rad_s ? c->w_f : ep->omega_min_rad_s);
    c->sat_hi = t >= limit_Nm;
    c->sat_lo = t <= 0.0;
    if (c->sat_hi) {
        t = limit_Nm;
    }
    if (!(t > 0.0)) {
        t = 0.0;
    }
    return t;
}
