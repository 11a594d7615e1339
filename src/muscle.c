/* muscle.c - Anderson 2007 maximum voluntary torque surfaces and activation
 * dynamics (pedalsim/muscle.h, which documents the model, the guard rails
 * and the division-safety argument implemented here). */
#include "pedalsim/muscle.h"

#include <stddef.h>

#include "pedalsim/error.h"
#include "pedalsim/math.h"

#define PS_MUSCLE_PI_2 1.57079632679489661923
/* exp(-x) for x beyond this is below the smallest subnormal: return 0. */
#define PS_MUSCLE_EXP_ARG_MAX 745.0

/* x clamped to [lo, hi]; NaN passes through (both comparisons false). */
static double ps_clamp(double x, double lo, double hi)
{
    if (x < lo) {
        return lo;
    }
    if (x > hi) {
        return hi;
    }
    return x;
}

/* Force-length factor and its derivative d f_l / d theta (dfl NULL: the
 * value only, with ps_cos: the same bits as ps_sincos's cosine). */
static double ps_fl_eval(const ps_anderson_coef *c, double theta_rad, double *dfl)
{
    double x = c->c2 * (theta_rad - c->c3);
    double s = 0.0;
    double co;
    if (x != x) { /* NaN in, NaN out */
        if (dfl != NULL) {
            *dfl = x;
        }
        return x;
    }
    if (!(ps_fabs(x) < PS_MUSCLE_PI_2)) { /* outside the main lobe (or inf) */
        if (dfl != NULL) {
            *dfl = 0.0;
        }
        return 0.0;
    }
    if (dfl != NULL) {
        ps_sincos(x, &s, &co);
    } else {
        co = ps_cos(x);
    }
    if (co <= 0.0) { /* rounding right at the lobe edge */
        if (dfl != NULL) {
            *dfl = 0.0;
        }
        return 0.0;
    }
    if (dfl != NULL) {
        *dfl = -c->c2 * s;
    }
    return co;
}

/*
 * Concentric curve f_c(w) = (a + b w)/(a + d w) at w >= 0 (w = omega / s_v,
 * unscaled coefficients), and df_c/dw (dfc NULL: the value only). Returns 0
 * from the numerator's zero w_max on (the pole of the denominator lies
 * beyond it, see muscle.h), uses the 1/w form above w = 1 so nothing
 * overflows, and saturates at PS_ANDERSON_FV_MAX if a coefficient set that
 * fails ps_anderson_check brings the denominator to 0 first.
 */
static double ps_fc_eval(const ps_anderson_coef *c, double w, double *dfc)
{
    double a = 2.0 * c->c4 * c->c5;
    double b = c->c5 - 3.0 * c->c4;
    double d = 2.0 * c->c5 - 4.0 * c->c4;
    double num;
    double den;
    double den_full; /* a + d*w */
    double dummy;
    if (dfc == NULL) {
        dfc = &dummy;
    }
    if (b < 0.0 && w * (-b) >= a) { /* w >= w_max = a / (-b) */
        *dfc = 0.0;
        return 0.0;
    }
    if (w <= 1.0) {
        num = a + b * w;
        den = a + d * w;
        den_full = den;
    } else {
        double aw = a / w;
        num = aw + b;
        den = aw + d;
        den_full = den * w;
    }
    if (!(den > 1.0e-12 * a) || !(num > 0.0)) {
        /* Only reachable with coefficients that fail ps_anderson_check
         * (C5 <= C4): the denominator would cross 0 before the numerator. */
        *dfc = 0.0;
        return (num > 0.0) ? PS_ANDERSON_FV_MAX : 0.0;
    }
    if (dfc != &dummy) {
        *dfc = a * (c->c4 - c->c5) / den_full / den_full;
    }
    return num / den;
}

/* f_v(omega) and df_v/domega for a clamped velocity scale s_v (dfv NULL:
 * the value only). */
static double ps_fv_eval(const ps_anderson_coef *c, double s_v, double omega, double *dfv)
{
    double om = omega;
    int capped = 0;
    double dfc = 0.0;
    double *pdfc = dfv != NULL ? &dfc : NULL;
    double fc;
    double fv;
    double dv = 0.0;
    double dummy;
    if (dfv == NULL) {
        dfv = &dummy;
    }
    if (om != om) {
        *dfv = om;
        return om;
    }
    if (om > PS_ANDERSON_OMEGA_CAP) {
        om = PS_ANDERSON_OMEGA_CAP;
        capped = 1;
    } else if (om < -PS_ANDERSON_OMEGA_CAP) {
        om = -PS_ANDERSON_OMEGA_CAP;
        capped = 1;
    }
    if (om >= 0.0) {
        fc = ps_fc_eval(c, om / s_v, pdfc);
        fv = fc;
        if (pdfc != NULL) {
            dv = dfc / s_v;
        }
    } else {
        double sp = -om; /* eccentric speed, > 0 */
        double rise = 1.0 + c->c6 * sp;
        fc = ps_fc_eval(c, sp / s_v, pdfc);
        if (fc == 0.0) {
            *dfv = 0.0;
            return 0.0;
        }
        fv = fc * rise;
        /* d/domega of f_c(-omega/s_v) * (1 - C6*omega) */
        if (pdfc != NULL) {
            dv = -dfc / s_v * rise - fc * c->c6;
        }
    }
    if (fv >= PS_ANDERSON_FV_MAX) {
        fv = PS_ANDERSON_FV_MAX;
        dv = 0.0;
    } else if (fv <= 0.0) {
        fv = 0.0;
        dv = 0.0;
    }
    *dfv = capped ? 0.0 : dv;
    return fv;
}

double ps_anderson_fl(const ps_anderson_coef *c, double theta_rad)
{
    double dfl;
    return ps_fl_eval(c, theta_rad, &dfl);
}

/* NaN when any of the inputs is (muscle.h: NaN in, NaN out), else 0. */
static double nan_of(double a, double b, double c, double d, double e)
{
    return (a != a || b != b || c != c || d != d || e != e) ? a + b + c + d + e : 0.0;
}

double ps_anderson_fv(const ps_anderson_coef *c, double velocity_scale, double omega_rad_s)
{
    double dfv;
    double s_v = ps_clamp(velocity_scale, PS_ANDERSON_VSCALE_MIN, PS_ANDERSON_SCALE_MAX);
    const double nan_in = nan_of(velocity_scale, omega_rad_s, 0.0, 0.0, 0.0);
    if (nan_in != 0.0) {
        return nan_in;
    }
    return ps_fv_eval(c, s_v, omega_rad_s, &dfv);
}

double ps_anderson_omega_max(const ps_anderson_coef *c, double velocity_scale)
{
    double s_v = ps_clamp(velocity_scale, PS_ANDERSON_VSCALE_MIN, PS_ANDERSON_SCALE_MAX);
    double b = c->c5 - 3.0 * c->c4;
    if (!(b < 0.0)) {
        return 0.0;
    }
    return s_v * 2.0 * c->c4 * c->c5 / (-b);
}

void ps_anderson_eval(const ps_anderson_coef *c, double mgh_Nm, double strength_scale,
                      double velocity_scale, double theta_rad, double omega_rad_s,
                      ps_anderson_out *out)
{
    double mgh = ps_clamp(mgh_Nm, 0.0, PS_ANDERSON_MGH_MAX);
    double s_f = ps_clamp(strength_scale, 0.0, PS_ANDERSON_SCALE_MAX);
    double s_v = ps_clamp(velocity_scale, PS_ANDERSON_VSCALE_MIN, PS_ANDERSON_SCALE_MAX);
    double dfl;
    double dfv;
    double fl = ps_fl_eval(c, theta_rad, &dfl);
    double fv = ps_fv_eval(c, s_v, omega_rad_s, &dfv);
    double peak = s_f * c->c1 * mgh; /* isometric peak, N*m */
    const double nan_in = nan_of(mgh_Nm, strength_scale, velocity_scale, theta_rad, omega_rad_s);
    if (!(peak > 0.0) && peak == peak) {
        peak = 0.0; /* a negative C1 never makes a negative maximum */
    }
    if (nan_in != 0.0) {
        out->fl = out->fv = out->tmax_Nm = out->dtmax_dtheta = out->dtmax_domega = nan_in;
        return;
    }
    out->fl = fl;
    out->fv = fv;
    out->tmax_Nm = peak * fl * fv;
    out->dtmax_dtheta = peak * dfl * fv;
    out->dtmax_domega = peak * fl * dfv;
}

/* The value of ps_anderson_eval's tmax_Nm, bit for bit, without the
 * derivatives (the simulator's step needs only the value). */
double ps_anderson_tmax(const ps_anderson_coef *c, double mgh_Nm, double strength_scale,
                        double velocity_scale, double theta_rad, double omega_rad_s)
{
    double mgh = ps_clamp(mgh_Nm, 0.0, PS_ANDERSON_MGH_MAX);
    double s_f = ps_clamp(strength_scale, 0.0, PS_ANDERSON_SCALE_MAX);
    double s_v = ps_clamp(velocity_scale, PS_ANDERSON_VSCALE_MIN, PS_ANDERSON_SCALE_MAX);
    double fl = ps_fl_eval(c, theta_rad, NULL);
    double fv = ps_fv_eval(c, s_v, omega_rad_s, NULL);
    double peak = s_f * c->c1 * mgh;
    const double nan_in = nan_of(mgh_Nm, strength_scale, velocity_scale, theta_rad, omega_rad_s);
    if (!(peak > 0.0) && peak == peak) {
        peak = 0.0;
    }
    if (nan_in != 0.0) {
        return nan_in;
    }
    return peak * fl * fv;
}

int ps_anderson_check(const ps_anderson_coef *c, double strength_scale, double velocity_scale)
{
    if (c == NULL) {
        return PS_ERR_ARG;
    }
    if (!ps_isfinite(c->c1) || !ps_isfinite(c->c2) || !ps_isfinite(c->c3) ||
        !ps_isfinite(c->c4) || !ps_isfinite(c->c5) || !ps_isfinite(c->c6) ||
        !ps_isfinite(strength_scale) || !ps_isfinite(velocity_scale)) {
        return PS_ERR_NONFINITE;
    }
    if (c->c1 < 0.0 || c->c1 > 10.0 || c->c2 <= 0.0 || c->c2 > 100.0 ||
        ps_fabs(c->c3) > 2.0 * 3.14159265358979323846 || c->c4 <= 0.0 || c->c5 <= c->c4 ||
        c->c5 > 1.0e3 || c->c6 < 0.0 || c->c6 > 100.0) {
        return PS_ERR_RANGE;
    }
    if (strength_scale < 0.0 || strength_scale > PS_ANDERSON_SCALE_MAX ||
        velocity_scale < PS_ANDERSON_VSCALE_MIN || velocity_scale > PS_ANDERSON_SCALE_MAX) {
        return PS_ERR_RANGE;
    }
    return PS_OK;
}

/* Activation dynamics ------------------------------------------------------- */

int ps_activation_check(double tau_act_s, double tau_deact_s)
{
    if (!ps_isfinite(tau_act_s) || !ps_isfinite(tau_deact_s)) {
        return PS_ERR_NONFINITE;
    }
    if (tau_act_s < PS_ACT_TAU_MIN_S || tau_deact_s < PS_ACT_TAU_MIN_S) {
        return PS_ERR_RANGE;
    }
    return PS_OK;
}

/* The time constant that applies for excitation u (clamped) and activation a. */
static double ps_act_tau(double a, double u, double tau_act_s, double tau_deact_s)
{
    double tau = (u > a) ? tau_act_s : tau_deact_s;
    return (tau < PS_ACT_TAU_MIN_S) ? PS_ACT_TAU_MIN_S : tau;
}

double ps_activation_rate(double a, double u, double tau_act_s, double tau_deact_s)
{
    double uc = ps_clamp(u, 0.0, 1.0);
    return (uc - a) / ps_act_tau(a, uc, tau_act_s, tau_deact_s);
}

double ps_activation_update(double a, double u, double tau_act_s, double tau_deact_s,
                            double dt_s)
{
    double uc = ps_clamp(u, 0.0, 1.0);
    double x;
    if (!(dt_s > 0.0)) {
        return (dt_s == dt_s) ? a : dt_s;
    }
    x = dt_s / ps_act_tau(a, uc, tau_act_s, tau_deact_s);
    if (x > PS_MUSCLE_EXP_ARG_MAX) {
        return (a == a) ? uc : a;
    }
    return uc + (a - uc) * ps_exp(-x);
}
