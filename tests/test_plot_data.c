/*
 * test_plot_data.c - the per-revolution summary of targets/linux/plot_data.h
 * on synthetic trajectories: a torque falling with cadence gives its
 * intercepts and power apex; a torque rising with cadence, or revolutions
 * all at one cadence, give no C0 or Pmax (earlier printed as 0 rpm, 0 W).
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "../targets/linux/plot_data.h"
#include "pedalsim/error.h"
#include "ps_test.h"

#define N 2001

/* Five revolutions in 2000 samples; cadence c0 + c1 * s (s = k / N), torque
 * t0 + t1 * cadence. */
static void synth(ps_plot_data *d, double *crank, double *cad, double *trq, double *pw,
                  double c0, double c1, double t0, double t1)
{
    size_t k;
    memset(d, 0, sizeof *d);
    d->n = N;
    d->crank_rad = crank;
    d->cadence_rpm = cad;
    d->crank_torque_Nm = trq;
    d->power_W = pw;
    for (k = 0; k < N; k++) {
        const double s = (double)k / (double)N;
        crank[k] = 5.0 * 6.283185307179586 * s + 0.1;
        cad[k] = c0 + c1 * s;
        trq[k] = t0 + t1 * cad[k];
        pw[k] = trq[k] * cad[k] * 6.283185307179586 / 60.0;
    }
}

static double crank[N], cad[N], trq[N], pw[N];

static void falling_torque_has_apex(void)
{
    ps_plot_data d;
    ps_plot_revs rv;
    synth(&d, crank, cad, trq, pw, 60.0, 100.0, 200.0, -1.0);
    ps_plot_revolutions(&d, &rv);
    PS_CHECK_EQ_INT(rv.n_rev, 4);
    PS_CHECK(rv.falling);
    PS_CHECK_NEAR(rv.t0_Nm, 200.0, 1e-6);
    PS_CHECK_NEAR(rv.slope_Nm_rpm, 1.0, 1e-9);
    PS_CHECK_NEAR(rv.c0_rpm, 200.0, 1e-6);
    PS_CHECK_NEAR(rv.copt_rpm, 100.0, 1e-6);
}

static void rising_or_flat_torque_has_no_apex(void)
{
    ps_plot_data d;
    ps_plot_revs rv;
    synth(&d, crank, cad, trq, pw, 60.0, 100.0, 50.0, 0.5);
    ps_plot_revolutions(&d, &rv);
    PS_CHECK_EQ_INT(rv.n_rev, 4);
    PS_CHECK(!rv.falling);
    PS_CHECK(rv.slope_Nm_rpm < 0.0);
    PS_CHECK(rv.c0_rpm == 0.0 && rv.pmax_W == 0.0 && rv.copt_rpm == 0.0);
    synth(&d, crank, cad, trq, pw, 90.0, 0.0, 150.0, 0.0); /* one cadence */
    ps_plot_revolutions(&d, &rv);
    PS_CHECK_EQ_INT(rv.n_rev, 4);
    PS_CHECK(!rv.falling);
    PS_CHECK(rv.slope_Nm_rpm == 0.0 && !signbit(rv.slope_Nm_rpm));
}

/* Stroke averages worked out by hand: 4 bins. Stroke 0 starts at 202.5
 * deg (a start from rest past top dead centre: bins 2 and 3 only, 1000)
 * and stroke 3 is where the trajectory ends (bin 0, 100): neither is a
 * complete stroke, neither counts. Stroke 1 has two samples per bin
 * (b * 10 + 1 and b * 10 + 3: mean b * 10 + 2), stroke 2 one (b * 10 + 6).
 * Per bin the mean and the standard deviation of the per-stroke means:
 * 10 b + 4 and 2. Bin centres 45, 135, 225, 315 deg. */
static void stroke_mean_by_hand(void)
{
    enum { NS = 2 + 8 + 4 + 1 };
    static double cr[NS], joint[NS * 6];
    ps_plot_data d;
    double ang[4], mean[4], sd[4], m8[16], s8[16], a8[16];
    const double q = 6.283185307179586 / 8.0;
    size_t k = 0;
    int b, ok = 1;
    memset(&d, 0, sizeof d);
    memset(joint, 0, sizeof joint);
    cr[k] = 4.5 * q; /* stroke 0, partial: bins 2 and 3 */
    joint[k++ * 6 + 4] = 1000.0;
    cr[k] = 6.5 * q;
    joint[k++ * 6 + 4] = 1000.0;
    for (b = 0; b < 4; b++) { /* stroke 1: 2 samples per bin */
        cr[k] = 8.0 * q + (2 * b + 0.5) * q;
        joint[k * 6 + 4] = b * 10 + 1;
        k++;
        cr[k] = 8.0 * q + (2 * b + 1.5) * q;
        joint[k * 6 + 4] = b * 10 + 3;
        k++;
    }
    for (b = 0; b < 4; b++) { /* stroke 2 */
        cr[k] = 16.0 * q + (2 * b + 1.25) * q;
        joint[k * 6 + 4] = b * 10 + 6;
        k++;
    }
    cr[k] = 24.0 * q + 0.1; /* stroke 3, partial: bin 0 */
    joint[k * 6 + 4] = 100.0;
    d.n = NS;
    d.crank_rad = cr;
    d.joint_rad = joint;
    ps_plot_stroke_mean(&d, 4, 4, ang, mean, sd);
    for (b = 0; b < 4; b++) {
        ok = ok && fabs(mean[b] - (10.0 * b + 4.0)) < 1e-12 && fabs(sd[b] - 2.0) < 1e-12;
    }
    PS_CHECK(ok);
    PS_CHECK(ang[0] == 45.0 && ang[1] == 135.0 && ang[2] == 225.0 && ang[3] == 315.0);
    /* 8 bins: stroke 1 has one sample in each, stroke 2 reaches only the
     * odd ones: bin 2 holds 11 alone (sd 0), bin 3 the means 13 and 16 */
    ps_plot_stroke_mean(&d, 4, 8, a8, m8, s8);
    PS_CHECK(m8[2] == 11.0 && s8[2] == 0.0 && m8[3] == (13.0 + 16.0) / 2.0);
    PS_CHECK(a8[0] == 22.5);
    /* the first two strokes only: stroke 1 is not complete either (nothing
     * after it), so with no complete stroke the partial ones are averaged:
     * 16 bins, stroke 1's samples in the odd bins, stroke 0's in bins 9 and
     * 13 (with stroke 1's 21 and 31); the even bins, which no stroke
     * reaches, are NaN */
    d.n = 10;
    ps_plot_stroke_mean(&d, 4, 16, a8, m8, s8);
    PS_CHECK(isnan(m8[0]) && isnan(s8[0]) && m8[1] == 1.0 && s8[1] == 0.0);
    PS_CHECK(m8[9] == (1000.0 + 21.0) / 2.0 && m8[13] == (1000.0 + 31.0) / 2.0);
    /* 3 bins, the middle one (120-240 deg) across half a revolution: two
     * revolutions with samples at 150 and 210 deg (1, 3, then 5, 7): the
     * strokes' means 2 and 6, so 4 and sd 2 */
    {
        const double deg = 6.283185307179586 / 360.0;
        double a3[3], mn3[3], sd3[3];
        memset(joint, 0, sizeof joint);
        cr[0] = 150.0 * deg;
        cr[1] = 210.0 * deg;
        cr[2] = 510.0 * deg;
        cr[3] = 570.0 * deg;
        joint[0 * 6 + 1] = 1.0;
        joint[1 * 6 + 1] = 3.0;
        joint[2 * 6 + 1] = 5.0;
        joint[3 * 6 + 1] = 7.0;
        d.n = 4;
        ps_plot_stroke_mean(&d, 1, 3, a3, mn3, sd3);
        PS_CHECK_NEAR(mn3[1], 4.0, 1e-12);
        PS_CHECK_NEAR(sd3[1], 2.0, 1e-12);
        PS_CHECK(isnan(mn3[0]) && isnan(mn3[2]) && a3[1] == 180.0);
    }
}

/* The per-revolution fit's other outputs: the power apex Pmax = T0 C0 / 4
 * (200 N m, 200 rpm: 10000 rpm N m = 1047.2 W) at C0 / 2, r^2 of a line
 * through noise-free means 1, and of a torque with an added
 * revolution-to-revolution term less; the best revolution's power and
 * cadence; fewer than 3 complete revolutions give none. */
static void revolutions_more(void)
{
    ps_plot_data d;
    ps_plot_revs rv;
    size_t k;
    double best = 0.0, best_c = 0.0;
    synth(&d, crank, cad, trq, pw, 60.0, 100.0, 200.0, -1.0);
    ps_plot_revolutions(&d, &rv);
    PS_CHECK_NEAR(rv.pmax_W, 200.0 * 200.0 / 4.0 * 6.283185307179586 / 60.0, 1e-6);
    PS_CHECK_NEAR(rv.r2, 1.0, 1e-12);
    /* revolution r (r = 1 .. 4 complete) holds the samples with
     * floor(crank / 2 pi) = r: its mean power and cadence, recomputed */
    for (k = 1; k <= 4; k++) {
        double p = 0.0, c = 0.0, m = 0.0;
        size_t i;
        for (i = 0; i < (size_t)N; i++) {
            if ((size_t)floor(crank[i] / 6.283185307179586) == k) {
                p += pw[i];
                c += cad[i];
                m += 1.0;
            }
        }
        if (p / m > best) {
            best = p / m;
            best_c = c / m;
        }
    }
    PS_INFO("best revolution: %.3f W at %.3f rpm (recomputed: %.3f W at %.3f rpm)",
            rv.best_rev_power_W, rv.best_rev_cadence_rpm, best, best_c);
    PS_CHECK_NEAR(rv.best_rev_power_W, best, 1e-9 * best);
    PS_CHECK_NEAR(rv.best_rev_cadence_rpm, best_c, 1e-9 * best_c);
    for (k = 0; k < N; k++) { /* a revolution-to-revolution wobble: r^2 < 1 */
        const int rev = (int)floor(crank[k] / 6.283185307179586);
        trq[k] += (rev % 2 ? 20.0 : -20.0);
        pw[k] = trq[k] * cad[k] * 6.283185307179586 / 60.0;
    }
    ps_plot_revolutions(&d, &rv);
    PS_CHECK(rv.r2 > 0.0 && rv.r2 < 0.99);
    d.n = 1300; /* 3.25 revolutions: 2 complete from top dead centre */
    ps_plot_revolutions(&d, &rv);
    PS_CHECK_EQ_INT(rv.n_rev, 0);
}

/* ps_plot_record replays a table step by step: the built-in ergometer
 * table on the default parameters gives its distance exactly; on a rider
 * 1 kg heavier (forced past the hash) it does not, and says so. Peaks are
 * the largest recorded values. */
static void record_replay(void)
{
    ps_params p;
    ps_replay r;
    ps_plot_data d;
    char msg[1024];
    int warned = 0, pass;
    for (pass = 0; pass < 2; pass++) {
        double pk = 0.0;
        size_t k;
        ps_params_default(&p);
        p.rider_mass_kg += pass;
        PS_CHECK_EQ_INT(ps_replay_open(&r, "builtin", PS_MODEL_ERGOMETER, &p, 1, &warned, msg,
                                       sizeof msg),
                        PS_OK);
        PS_CHECK_EQ_INT(warned, pass);
        PS_CHECK(ps_plot_record(&d, &r, &p, PS_MODEL_ERGOMETER, msg, sizeof msg) == 0);
        PS_CHECK(d.n == (size_t)r.table.n_steps + 1u);
        PS_CHECK_EQ_INT(d.table_distance_exact, pass == 0);
        PS_CHECK((d.distance_end_m == r.table.distance_m) == (pass == 0));
        for (k = 0; k < d.n; k++) {
            pk = fmax(pk, d.power_W[k]);
        }
        PS_CHECK(d.peak_power_W == pk && d.distance_m[d.n - 1] == d.distance_end_m);
        PS_INFO("built-in ergometer table, rider %+d kg: %.6f m (table %.6f m), peak %.0f W",
                pass, d.distance_end_m, d.table_distance_m, d.peak_power_W);
        ps_plot_data_free(&d);
        ps_replay_close(&r);
    }
}

int main(void)
{
    PS_RUN(falling_torque_has_apex);
    PS_RUN(rising_or_flat_torque_has_no_apex);
    PS_RUN(stroke_mean_by_hand);
    PS_RUN(revolutions_more);
    PS_RUN(record_replay);
    return ps_test_summary("plot_data");
}
