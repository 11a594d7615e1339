/*
 * excitation.c - the built-in crank-angle-phased excitation (excitation.h).
 */
#include "pedalsim/excitation.h"
#include "pedalsim/math.h"

#define TWO_PI 6.28318530717958647692

static double wrap_2pi(double a)
{
    return a - TWO_PI * ps_floor(a / TWO_PI);
}

double ps_excitation_window(double crank_rad, double on_rad, double off_rad, double ramp_rad,
                            double level)
{
    const double len = wrap_2pi(off_rad - on_rad);
    const double ph = wrap_2pi(crank_rad - on_rad);
    double r, f = 1.0;
    if (off_rad - on_rad >= TWO_PI) {
        return level; /* the whole revolution: no edges to ramp */
    }
    if (!(ph < len)) {
        return 0.0;
    }
    r = ramp_rad;
    if (r > 0.0) {
        const double d = ph < len - ph ? ph : len - ph; /* distance to the nearer edge */
        if (d < r) {
            f = 0.5 * (1.0 - ps_cos(3.14159265358979323846 * d / r));
        }
    }
    return level * f;
}

void ps_excitation_builtin(const ps_params *p, double crank_rad, double u[PS_N_GEN])
{
    int side, ex;
    for (side = 0; side < PS_N_SIDE; side++) {
        const double th = crank_rad + (side == 0 ? 0.0 : 3.14159265358979323846);
        for (ex = 0; ex < PS_PARAMS_N_EXERTION; ex++) {
            u[side * 6 + ex] = ps_excitation_window(th, p->exc_window[ex].on_rad,
                                                    p->exc_window[ex].off_rad, p->exc_ramp_rad,
                                                    p->exc_level * p->exc_window[ex].level);
        }
    }
}
