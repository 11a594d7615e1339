/* tyre.c - vertical contact, Magic Formula, transient slip with wind-up limit
 * and low-speed damping (pedalsim/tyre.h documents the model and the
 * damping design). The stored energy of the slip state is in
 * tyre_energy.c. */
#include "pedalsim/tyre.h"

#include <stddef.h>

#include "pedalsim/error.h"
#include "pedalsim/math.h"
#include "tyre_internal.h"

#define PS_TYRE_PI 3.14159265358979323846

static double ps_tyre_clamp(double x, double lo, double hi)
{
    if (x < lo) {
        return lo;
    }
    if (x > hi) {
        return hi;
    }
    return x; /* NaN passes through */
}

void ps_tyre_params_default(ps_tyre_params *p)
{
    p->k_N_m = PS_TYRE_K_DEFAULT_N_M;
    p->c_Ns_m = PS_TYRE_C_DEFAULT_NS_M;
    p->damping_ramp_m = PS_TYRE_DAMP_RAMP_DEFAULT_M;
    p->B = PS_TYRE_B_DEFAULT;
    p->C = PS_TYRE_C_SHAPE_DEFAULT;
    p->D = PS_TYRE_D_DEFAULT;
    p->E = PS_TYRE_E_DEFAULT;
    p->kappa_max = PS_TYRE_KAPPA_MAX_DEFAULT;
    p->sigma_m = PS_TYRE_SIGMA_DEFAULT_M;
    p->v_low_m_s = PS_TYRE_V_LOW_DEFAULT_M_S;
    p->vlow_damping_s_m = PS_TYRE_VLOW_DAMPING_DEFAULT_S_M;
}

int ps_tyre_params_check(const ps_tyre_params *p)
{
    if (p == NULL) {
        return PS_ERR_ARG;
    }
    if (!ps_isfinite(p->k_N_m) || !ps_isfinite(p->c_Ns_m) || !ps_isfinite(p->damping_ramp_m) ||
        !ps_isfinite(p->B) || !ps_isfinite(p->C) || !ps_isfinite(p->D) || !ps_isfinite(p->E) ||
        !ps_isfinite(p->kappa_max) || !ps_isfinite(p->sigma_m) || !ps_isfinite(p->v_low_m_s) ||
        !ps_isfinite(p->vlow_damping_s_m)) {
        return PS_ERR_NONFINITE;
    }
    if (!(p->k_N_m > 0.0) || p->k_N_m > 1.0e9 || p->c_Ns_m < 0.0 || p->c_Ns_m > 1.0e7 ||
        p->damping_ramp_m < 0.0 || p->damping_ramp_m > 0.1) {
        return PS_ERR_RANGE;
    }
    if (!(p->B > 0.0) || p->B > 1.0e3 || !(p->C > 0.0) || !(p->C < 2.0) || !(p->D > 0.0) ||
        p->D > 10.0 || p->E > 1.0 || p->E < -100.0 || !(p->kappa_max > 0.0) ||
        p->kappa_max > 10.0) {
        return PS_ERR_RANGE;
    }
    if (p->sigma_m < 1.0e-3 || p->sigma_m > 10.0 || !(p->v_low_m_s > 0.0) ||
        p->v_low_m_s > 100.0 || p->vlow_damping_s_m < 0.0 || p->vlow_damping_s_m > 1.0e3) {
        return PS_ERR_RANGE;
    }
    return PS_OK;
}

/* Vertical ------------------------------------------------------------------- */

void ps_tyre_vertical_eval(const ps_tyre_params *p, double penetration_m,
                           double penetration_rate_m_s, ps_tyre_vertical_out *out)
{
    double d = penetration_m;
    double r = penetration_rate_m_s;
    double ramp = 1.0;
    double fs;
    double fd;
    if (d != d || r != r) {
        double nan = (d != d) ? d : r;
        out->fz_N = nan;
        out->energy_J = nan;
        out->p_dissipated_W = nan;
        return;
    }
    if (!(d > 0.0)) {
        out->fz_N = 0.0;
        out->energy_J = 0.0;
        out->p_dissipated_W = 0.0;
        return;
    }
    d = ps_tyre_clamp(d, 0.0, PS_TYRE_PEN_MAX_M);
    r = ps_tyre_clamp(r, -PS_TYRE_PEN_RATE_MAX_M_S, PS_TYRE_PEN_RATE_MAX_M_S);
    if (p->damping_ramp_m > 0.0 && d < p->damping_ramp_m) {
        ramp = d / p->damping_ramp_m;
    }
    fs = p->k_N_m * d;
    fd = p->c_Ns_m * ramp * r;
    out->energy_J = 0.5 * fs * d;
    if (fs + fd > 0.0) {
        out->fz_N = fs + fd;
        out->p_dissipated_W = fd * r; /* c*ramp*r^2 >= 0 */
    } else {
        out->fz_N = 0.0;              /* rebound faster than the spring: no pull */
        out->p_dissipated_W = -fs * r; /* r < 0 here, so >= 0 */
    }
}

double ps_tyre_normal_force(const ps_tyre_params *p, double penetration_m,
                            double penetration_rate_m_s)
{
    ps_tyre_vertical_out o;
    ps_tyre_vertical_eval(p, penetration_m, penetration_rate_m_s, &o);
    return o.fz_N;
}

/* Magic Formula ------------------------------------------------------------- */

double ps_tyre_mf_inner(const ps_tyre_params *p, double kappa)
{
    double x = p->B * kappa;
    return x - p->E * (x - ps_atan(x));
}

double ps_tyre_mf_of_inner(const ps_tyre_params *p, double fz_N, double inner)
{
    return fz_N * p->D * ps_sin(p->C * ps_atan(inner));
}

double ps_tyre_mf(const ps_tyre_params *p, double fz_N, double kappa)
{
    double k;
    if (fz_N != fz_N) {
        return fz_N;
    }
    if (!(fz_N > 0.0)) {
        return 0.0;
    }
    k = ps_tyre_clamp(kappa, -p->kappa_max, p->kappa_max);
    return ps_tyre_mf_of_inner(p, fz_N, ps_tyre_mf_inner(p, k));
}

/* Transient slip ------------------------------------------------------------ */

double ps_tyre_low_speed_weight(const ps_tyre_params *p, double vx_m_s)
{
    double v = ps_fabs(vx_m_s);
    if (v != v) {
        return v;
    }
    if (!(v < p->v_low_m_s)) {
        return 0.0;
    }
    return 0.5 * (1.0 + ps_cos(PS_TYRE_PI * v / p->v_low_m_s));
}

/* Relaxation term |V_x| * u / sigma. Written |V_x| * (u/sigma) so a huge
 * speed times u = 0 is 0, and with an explicit 0 at standstill so a huge u
 * (u/sigma = inf) times V_x = 0 is 0 too: never 0 * inf. */
static double ps_tyre_relax_speed(const ps_tyre_params *p, double u_m, double vx_m_s)
{
    if (vx_m_s == 0.0 || u_m == 0.0) {
        return 0.0;
    }
    return ps_fabs(vx_m_s) * (u_m / p->sigma_m);
}

double ps_tyre_deflection_rate(const ps_tyre_params *p, double fz_N, double u_m,
                               double slip_speed_m_s, double vx_m_s)
{
    double raw;
    double w;
    double k_sl = 3.0 / (p->B * p->C);
    double k_lim;
    if (fz_N != fz_N || u_m != u_m || slip_speed_m_s != slip_speed_m_s || vx_m_s != vx_m_s) {
        return fz_N + u_m + slip_speed_m_s + vx_m_s; /* NaN in, NaN out (tyre.h) */
    }
    if (!(fz_N > 0.0)) {
        /* in the air: no ground to wind the tread up against; it springs
         * back (the relaxation term plus PS_TYRE_AIR_RELAX_S) */
        if (u_m == 0.0) {
            return 0.0;
        }
        return -ps_tyre_relax_speed(p, u_m, vx_m_s) - u_m * (1.0 / PS_TYRE_AIR_RELAX_S);
    }
    raw = slip_speed_m_s - ps_tyre_relax_speed(p, u_m, vx_m_s);
    w = ps_tyre_low_speed_weight(p, vx_m_s);
    if (k_sl > p->kappa_max) {
        k_sl = p->kappa_max;
    }
    k_lim = k_sl + (p->kappa_max - k_sl) * (1.0 - w);
    if (ps_fabs(u_m) >= p->sigma_m * k_lim && ((raw > 0.0 && u_m > 0.0) || (raw < 0.0 && u_m < 0.0))) {
        return 0.0; /* sliding: the slip state does not wind up further */
    }
    return raw;
}

void ps_tyre_fx_parts(const ps_tyre_params *p, double fz_N, double u_m, double slip_speed_m_s,
                      double vx_m_s, ps_tyre_fx_parts_out *o)
{
    double k1 = ps_tyre_clamp(u_m / p->sigma_m, -p->kappa_max, p->kappa_max);
    double w = ps_tyre_low_speed_weight(p, vx_m_s);
    double delta = w * (p->vlow_damping_s_m / (p->B * p->C * p->D)) * slip_speed_m_s;
    double k2 = ps_tyre_clamp(k1 + delta, -p->kappa_max, p->kappa_max);
    double i1;
    double i2;
    double m2;
    double fx;
    o->kappa = k1;
    o->kappa_damped = k2;
    if (fz_N != fz_N || u_m != u_m || slip_speed_m_s != slip_speed_m_s || vx_m_s != vx_m_s) {
        const double nan_in = fz_N + u_m + slip_speed_m_s + vx_m_s; /* NaN in, NaN out */
        o->fx_N = nan_in;
        o->fx_spring_N = nan_in;
        return;
    }
    if (!(fz_N > 0.0)) {
        o->fx_N = 0.0;
        o->fx_spring_N = 0.0;
        return;
    }
    i1 = ps_tyre_mf_inner(p, k1);
    o->fx_spring_N = ps_tyre_mf_of_inner(p, fz_N, i1);
    if (!(k2 != k1)) { /* no damping contribution (or NaN, which propagates) */
        o->fx_N = (k2 == k2) ? o->fx_spring_N : k2;
        return;
    }
    /* Monotone envelope (tyre.h): the extreme of MF over [k1, k2] in the
     * direction of the damping, so the damping never reduces |force| in its
     * own direction. MF is unimodal on each side (peak at +kappa_pk, valley
     * at -kappa_pk) and the inner function is increasing, so the interval
     * contains the peak exactly when inner(k1) < tan(pi/(2C)) < inner(k2). */
    i2 = ps_tyre_mf_inner(p, k2);
    m2 = ps_tyre_mf_of_inner(p, fz_N, i2);
    if (k2 > k1) {
        fx = (m2 > o->fx_spring_N) ? m2 : o->fx_spring_N;
    } else {
        fx = (m2 < o->fx_spring_N) ? m2 : o->fx_spring_N;
    }
    if (p->C > 1.0) {
        double s;
        double c;
        double x_pk;
        ps_sincos(PS_TYRE_PI / (2.0 * p->C), &s, &c);
        x_pk = s / c; /* c > 0: pi/(2C) is in (pi/4, pi/2) */
        if (k2 > k1 && i1 < x_pk && i2 > x_pk) {
            fx = fz_N * p->D;
        } else if (k2 < k1 && i1 > -x_pk && i2 < -x_pk) {
            fx = -fz_N * p->D;
        }
    }
    o->fx_N = fx;
}

double ps_tyre_fx(const ps_tyre_params *p, double fz_N, double u_m, double slip_speed_m_s,
                  double vx_m_s)
{
    ps_tyre_fx_parts_out o;
    ps_tyre_fx_parts(p, fz_N, u_m, slip_speed_m_s, vx_m_s, &o);
    return o.fx_N;
}

void ps_tyre_long_eval(const ps_tyre_params *p, double fz_N, double u_m, double slip_speed_m_s,
                       double vx_m_s, ps_tyre_long_out *out)
{
    ps_tyre_fx_parts_out o;
    double dudt = ps_tyre_deflection_rate(p, fz_N, u_m, slip_speed_m_s, vx_m_s);
    ps_tyre_fx_parts(p, fz_N, u_m, slip_speed_m_s, vx_m_s, &o);
    out->fx_N = o.fx_N;
    out->dudt_m_s = dudt;
    out->kappa = o.kappa;
    out->kappa_damped = o.kappa_damped;
    out->fx_spring_N = o.fx_spring_N;
    out->p_absorbed_W = o.fx_N * slip_speed_m_s;
    /* fx*v_s - f0*du/dt written as a sum of terms that are each >= 0, so
     * there is no cancellation (and no inf - inf for absurd inputs):
     *   wind-up limit active (du/dt = 0):  fx*v_s
     *   otherwise:  (fx - f0)*v_s + f0*|V_x|*u/sigma                      */
    if (dudt == 0.0) {
        out->p_dissipated_W = o.fx_N * slip_speed_m_s;
    } else {
        double relax = (o.fx_spring_N == 0.0) ? 0.0 : o.fx_spring_N * ps_tyre_relax_speed(p, u_m, vx_m_s);
        out->p_dissipated_W = (o.fx_N - o.fx_spring_N) * slip_speed_m_s + relax;
    }
    out->energy_J = ps_tyre_slip_energy(p, fz_N, u_m);
}
