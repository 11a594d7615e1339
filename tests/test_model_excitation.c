/* test_model_excitation.c - the built-in crank-angle excitation: window
 * membership with wrap-around, raised-cosine edges (continuous, inside the
 * window), levels, the left leg's half-turn shift, range [0, 1]. */
#include <math.h>

#include "pedalsim/excitation.h"
#include "ps_test.h"

static void window_shape(void)
{
    const double d = M_PI / 180.0, r = 20.0 * d;
    /* a window 300..60 deg wraps through 0 */
    PS_CHECK(ps_excitation_window(0.0, 300 * d, 60 * d, r, 1.0) == 1.0);
    PS_CHECK(ps_excitation_window(2 * M_PI + 10 * d, 300 * d, 60 * d, r, 1.0) == 1.0);
    PS_CHECK(ps_excitation_window(-30 * d, 300 * d, 60 * d, r, 1.0) == 1.0); /* = 330 deg */
    PS_CHECK(ps_excitation_window(180 * d, 300 * d, 60 * d, r, 1.0) == 0.0);
    PS_CHECK(ps_excitation_window(60 * d, 300 * d, 60 * d, r, 1.0) == 0.0);  /* off edge */
    PS_CHECK(ps_excitation_window(300 * d, 300 * d, 60 * d, r, 1.0) == 0.0); /* starts at 0 */
    PS_CHECK_NEAR(ps_excitation_window(310 * d, 300 * d, 60 * d, r, 1.0), 0.5, 1e-12);
    PS_CHECK_NEAR(ps_excitation_window(50 * d, 300 * d, 60 * d, r, 0.8), 0.4, 1e-12);
    /* on/off without ramps, the window half-open [on, off) (excitation.h) */
    PS_CHECK(ps_excitation_window(301 * d, 300 * d, 60 * d, 0.0, 0.7) == 0.7);
    PS_CHECK(ps_excitation_window(300 * d, 300 * d, 60 * d, 0.0, 0.7) == 0.7);
    PS_CHECK(ps_excitation_window(60 * d, 300 * d, 60 * d, 0.0, 0.7) == 0.0);
    PS_CHECK(ps_excitation_window(59.999 * d, 300 * d, 60 * d, 0.0, 0.7) == 0.7);
    /* continuity across the rising edge and the window boundaries */
    {
        double prev = ps_excitation_window(280 * d, 300 * d, 60 * d, r, 1.0), jump = 0.0, a;
        for (a = 280.0; a <= 420.0; a += 0.01) {
            const double v = ps_excitation_window(a * d, 300 * d, 60 * d, r, 1.0);
            PS_CHECK(v >= 0.0 && v <= 1.0);
            if (fabs(v - prev) > jump) {
                jump = fabs(v - prev);
            }
            prev = v;
        }
        PS_INFO("largest change per 0.01 deg across a ramped window: %.2e", jump);
        PS_CHECK_LE(jump, 1e-3);
    }
    /* on 0, off 2 pi (both in the parameters' range) is the whole
     * revolution, level everywhere (it was empty: [0, 2 pi) mod 2 pi);
     * on == off, and on 2 pi with off 0, are empty */
    for (int k = 0; k < 360; k += 7) {
        PS_CHECK(ps_excitation_window(k * d, 0.0, 2 * M_PI, r, 0.6) == 0.6);
        PS_CHECK(ps_excitation_window(k * d, 90 * d, 90 * d, r, 0.6) == 0.0);
        PS_CHECK(ps_excitation_window(k * d, 2 * M_PI, 0.0, r, 0.6) == 0.0);
    }
    /* a window shorter than two ramps peaks below its level */
    PS_CHECK(ps_excitation_window(10 * d, 0.0, 20 * d, 30 * d, 1.0) < 1.0);
}

static void builtin_pattern(void)
{
    ps_params p;
    double u[PS_N_GEN], ul[PS_N_GEN];
    int i, g;
    ps_params_default(&p);
    for (i = 0; i < 360; i++) {
        const double th = i * M_PI / 180.0;
        ps_excitation_builtin(&p, th, u);
        ps_excitation_builtin(&p, th + M_PI, ul);
        for (g = 0; g < 6; g++) {
            PS_CHECK(u[g] >= 0.0 && u[g] <= p.exc_window[g].level);
            PS_CHECK_NEAR(u[6 + g], ul[g], 1e-12); /* left = right half a turn later */
        }
    }
    /* at the 75-degree start the right leg pushes: hip and knee extension on */
    ps_excitation_builtin(&p, 75.0 * M_PI / 180.0, u);
    PS_CHECK(u[PS_GEN_INDEX(0, 0, 0)] > 0.5 && u[PS_GEN_INDEX(0, 1, 0)] > 0.5);
    PS_CHECK(u[PS_GEN_INDEX(0, 0, 1)] == 0.0); /* right hip flexors off */
    p.exc_level = 0.0;
    ps_excitation_builtin(&p, 1.0, u);
    for (g = 0; g < PS_N_GEN; g++) {
        PS_CHECK(u[g] == 0.0);
    }
}

int main(void)
{
    PS_RUN(window_shape);
    PS_RUN(builtin_pattern);
    return ps_test_summary("model_excitation");
}
