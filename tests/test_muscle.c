/* test_muscle.c - Anderson 2007 torque surfaces and activation dynamics
 * (pedalsim/muscle.h): published structure (isometric peaks, the 75 % / 50 %
 * velocity points), guard rails, continuity at omega = 0, the pole of the
 * concentric branch, derivatives, finite output for extreme inputs, and the
 * exact activation update. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "pedalsim/error.h"
#include "pedalsim/muscle.h"
#include "ps_test.h"

/* Default rider of docs/model.md section 7: 86.2 kg, 1.80 m. */
#define MASS_KG 86.2
#define STATURE_M 1.80
static const double mgh = MASS_KG * PS_ANDERSON_G * STATURE_M;

static const ps_anderson_coef *male(int i) { return &ps_anderson_young_male[i]; }

/* Independent transcription of docs/model.md section 3 (no guard rails), for
 * comparison inside the region where no clamp is active. */
static double ref_fv(const ps_anderson_coef *c, double sv, double w)
{
    double c4 = c->c4 * sv, c5 = c->c5 * sv;
    if (w >= 0.0) {
        return (2 * c4 * c5 + w * (c5 - 3 * c4)) / (2 * c4 * c5 + w * (2 * c5 - 4 * c4));
    }
    return (2 * c4 * c5 - w * (c5 - 3 * c4)) / (2 * c4 * c5 - w * (2 * c5 - 4 * c4)) *
           (1 - c->c6 * w);
}

static double urand(double lo, double hi) { return lo + (hi - lo) * (rand() / (double)RAND_MAX); }

static void isometric_peaks_default_rider(void)
{
    int i;
    PS_INFO("default rider m*g*h = %.2f N*m (86.2 kg, 1.80 m, g = 9.81)", mgh);
    for (i = 0; i < PS_N_EXERTION; i++) {
        const ps_anderson_coef *c = male(i);
        double t = ps_anderson_tmax(c, mgh, PS_ANDERSON_STRENGTH_DEFAULT, 1.0, c->c3, 0.0);
        double expect = 1.5 * c->c1 * mgh;
        PS_CHECK_NEAR(t, expect, 1e-12 * expect);
        PS_INFO("%-21s isometric peak %.1f N*m at %.1f deg (1.5*C1*mgh = %.1f)",
                ps_exertion_name(i), t, c->c3 * 180.0 / M_PI, expect);
        /* the peak is the maximum over angle */
        PS_CHECK_LE(ps_anderson_tmax(c, mgh, 1.5, 1.0, c->c3 + 0.1, 0.0), t);
        PS_CHECK_LE(ps_anderson_tmax(c, mgh, 1.5, 1.0, c->c3 - 0.1, 0.0), t);
        /* strength scale is linear, velocity scale does not move the peak */
        PS_CHECK_NEAR(ps_anderson_tmax(c, mgh, 1.0, 1.0, c->c3, 0.0), c->c1 * mgh, 1e-12);
        PS_CHECK_NEAR(ps_anderson_tmax(c, mgh, 1.5, 1.7, c->c3, 0.0), expect, 1e-12 * expect);
    }
    /* hip extension explicitly: 1.5 * 0.161 * 86.2 * 9.81 * 1.80 */
    PS_CHECK_NEAR(ps_anderson_tmax(male(PS_EX_HIP_EXT), mgh, 1.5, 1.0, 0.932, 0.0),
                  1.5 * 0.161 * 86.2 * 9.81 * 1.80, 1e-9);
    for (i = 0; i < PS_N_EXERTION; i++) {
        const ps_anderson_coef *c = &ps_anderson_young_female[i];
        double t = ps_anderson_tmax(c, 65.0 * 9.81 * 1.70, 1.5, 1.0, c->c3, 0.0);
        PS_CHECK_NEAR(t, 1.5 * c->c1 * 65.0 * 9.81 * 1.70, 1e-9);
        PS_CHECK_EQ_INT(ps_anderson_check(c, 1.5, 1.0), PS_OK);
    }
}

/* Both tables against Anderson, Madigan & Nussbaum 2007 Table 3 as given
 * in docs/model.md section 3 (young male: the RBDL transcription with
 * knee-extension C3 1.133 and plantarflexion C3 +0.408; young female: the
 * rows listed there), typed in here from that document. */
static void tables_match_the_publication(void)
{
    static const double male_ref[PS_N_EXERTION][6] = {
        {0.161, 0.958, 0.932, 1.578, 3.190, 0.242},  {0.113, 0.738, -0.214, 2.095, 4.267, 0.218},
        {0.163, 1.258, 1.133, 1.517, 3.952, 0.095},  {0.087, 0.869, 0.522, 2.008, 5.233, 0.304},
        {0.095, 1.391, 0.408, 0.987, 3.558, 0.295},  {0.033, 1.510, -0.187, 0.699, 1.940, 0.828}};
    static const double female_ref[PS_N_EXERTION][6] = {
        {0.181, 0.697, 1.242, 1.567, 3.164, 0.164},  {0.127, 0.650, -0.350, 2.136, 4.349, 0.156},
        {0.159, 1.187, 1.274, 1.393, 3.623, 0.173},  {0.080, 0.873, 0.635, 1.698, 4.412, 0.175},
        {0.104, 1.399, 0.424, 0.862, 3.109, 0.189},  {0.027, 1.079, -0.302, 0.864, 2.399, 0.771}};
    int i, k, differ = 0;
    for (i = 0; i < PS_N_EXERTION; i++) {
        const ps_anderson_coef *t[2] = {male(i), &ps_anderson_young_female[i]};
        const double(*ref[2])[6] = {male_ref, female_ref};
        for (k = 0; k < 2; k++) {
            const double got[6] = {t[k]->c1, t[k]->c2, t[k]->c3, t[k]->c4, t[k]->c5, t[k]->c6};
            int j;
            for (j = 0; j < 6; j++) {
                if (got[j] != ref[k][i][j]) {
                    printf("       %s %s C%d: %.3f, published %.3f\n", k ? "female" : "male",
                           ps_exertion_name(i), j + 1, got[j], ref[k][i][j]);
                    differ++;
                }
            }
        }
    }
    PS_CHECK_EQ_INT(differ, 0);
    PS_INFO("young male and young female tables: all 72 coefficients as published");
}

static void tables_valid_and_pole_free(void)
{
    int i;
    for (i = 0; i < PS_N_EXERTION; i++) {
        const ps_anderson_coef *m = male(i), *f = &ps_anderson_young_female[i];
        PS_CHECK_EQ_INT(ps_anderson_check(m, 1.5, 1.0), PS_OK);
        /* d = 2*C5 - 4*C4 >= 0 for every published row: no pole at all */
        PS_CHECK(2 * m->c5 - 4 * m->c4 > 0.0);
        PS_CHECK(2 * f->c5 - 4 * f->c4 > 0.0);
    }
    PS_CHECK(ps_exertion_name(-1)[0] == '?');
    PS_CHECK(ps_exertion_name(PS_N_EXERTION)[0] == '?');
}

static void force_length_lobe(void)
{
    int i;
    for (i = 0; i < PS_N_EXERTION; i++) {
        const ps_anderson_coef *c = male(i);
        double edge = M_PI_2 / c->c2;
        double th;
        PS_CHECK_NEAR(ps_anderson_fl(c, c->c3), 1.0, 1e-15);
        PS_CHECK_NEAR(ps_anderson_fl(c, c->c3 + 0.5 * edge), cos(M_PI_4), 1e-14);
        PS_CHECK(ps_anderson_fl(c, c->c3 + edge * 1.0000001) == 0.0);
        PS_CHECK(ps_anderson_fl(c, c->c3 - edge * 1.0000001) == 0.0);
        PS_CHECK_LE(ps_anderson_fl(c, c->c3 + edge * 0.9999999), 1e-6);
        /* where the raw cosine would be positive again, the lobe stays 0 */
        PS_CHECK(ps_anderson_fl(c, c->c3 + 2.0 * M_PI / c->c2) == 0.0);
        PS_CHECK(ps_anderson_fl(c, c->c3 - 2.0 * M_PI / c->c2) == 0.0);
        for (th = -10.0; th <= 10.0; th += 0.001) {
            double f = ps_anderson_fl(c, th);
            if (!(f >= 0.0 && f <= 1.0)) {
                PS_CHECK(f >= 0.0 && f <= 1.0);
                break;
            }
        }
    }
}

static void force_velocity_published_points(void)
{
    static const double scales[3] = {1.0, 0.7, 1.3};
    int i, s;
    for (i = 0; i < PS_N_EXERTION; i++) {
        const ps_anderson_coef *c = male(i);
        for (s = 0; s < 3; s++) {
            double sv = scales[s];
            /* the definition of C4 and C5: 75 % and 50 % of isometric */
            PS_CHECK_NEAR(ps_anderson_fv(c, sv, 0.0), 1.0, 1e-15);
            PS_CHECK_NEAR(ps_anderson_fv(c, sv, c->c4 * sv), 0.75, 1e-14);
            PS_CHECK_NEAR(ps_anderson_fv(c, sv, c->c5 * sv), 0.50, 1e-14);
        }
    }
}

static void force_velocity_limits(void)
{
    int i;
    for (i = 0; i < PS_N_EXERTION; i++) {
        const ps_anderson_coef *c = male(i);
        double wmax = ps_anderson_omega_max(c, 1.0);
        double w, prev = 2.0;
        int mono = 1, in_range = 1, ref_ok = 1;
        for (w = 0.0; w <= 60.0; w += 0.001) {
            double f = ps_anderson_fv(c, 1.0, w);
            if (f > prev + 1e-15) mono = 0;
            prev = f;
            if (!(f >= 0.0 && f <= 1.0)) in_range = 0;
            if (wmax == 0.0 || w < wmax) {
                if (fabs(f - ref_fv(c, 1.0, w)) > 1e-13) ref_ok = 0;
            }
        }
        for (w = -60.0; w < 0.0; w += 0.001) {
            double f = ps_anderson_fv(c, 1.0, w);
            double r = ref_fv(c, 1.0, w);
            double rc = r < 0.0 ? 0.0 : (r > 1.5 ? 1.5 : r);
            if (!(f >= 0.0 && f <= 1.5)) in_range = 0;
            if (fabs(f - rc) > 1e-12 && r > -1e300) ref_ok = 0;
        }
        PS_CHECK(mono);     /* concentric branch never rises */
        PS_CHECK(in_range); /* [0, 1] concentric, [0, 1.5] eccentric */
        PS_CHECK(ref_ok);   /* equals the transcribed formula where unclamped */
        if (c->c5 < 3 * c->c4) {
            PS_CHECK_NEAR(wmax, 2 * c->c4 * c->c5 / (3 * c->c4 - c->c5), 1e-12);
            PS_CHECK(ps_anderson_fv(c, 1.0, wmax) == 0.0);
            PS_CHECK(ps_anderson_fv(c, 1.0, wmax * 0.999) > 0.0);
            PS_CHECK(ps_anderson_fv(c, 1.0, wmax * 10.0) == 0.0);
            PS_CHECK_NEAR(ps_anderson_omega_max(c, 1.3), 1.3 * wmax, 1e-12);
            PS_INFO("%-21s concentric f_v = 0 at %.3f rad/s", ps_exertion_name(i), wmax);
        } else {
            double asym = (c->c5 - 3 * c->c4) / (2 * c->c5 - 4 * c->c4);
            PS_CHECK(wmax == 0.0);
            PS_CHECK_NEAR(ps_anderson_fv(c, 1.0, 1e5), asym, 1e-4);
            PS_CHECK(ps_anderson_fv(c, 1.0, 1e9) > 0.0);
            PS_INFO("%-21s concentric f_v never 0: tends to %.4f", ps_exertion_name(i), asym);
        }
    }
    /* docs/model.md: hip-extension omega_max ~ 6.5 rad/s */
    PS_CHECK_NEAR(ps_anderson_omega_max(male(PS_EX_HIP_EXT), 1.0), 6.52, 0.01);
}

static void eccentric_branch_as_transcribed(void)
{
    /* f_v(-w) = f_c(w) * (1 + C6*w): young-male knee extension at 1 rad/s
     * eccentric is BELOW isometric (muscle.h "Eccentric model"). */
    const ps_anderson_coef *ke = male(PS_EX_KNEE_EXT);
    double fc1 = ref_fv(ke, 1.0, 1.0);
    double fe = ps_anderson_fv(ke, 1.0, -1.0);
    int i;
    PS_CHECK_NEAR(fe, fc1 * (1.0 + ke->c6), 1e-14);
    PS_CHECK_NEAR(fe, 0.90, 0.005);
    PS_INFO("knee extension f_v(-1 rad/s) = %.4f (mirrored concentric %.4f x (1 + C6))", fe, fc1);
    for (i = 0; i < PS_N_EXERTION; i++) {
        const ps_anderson_coef *c = male(i);
        double best = 0.0, at = 0.0, w;
        for (w = 0.0; w <= 30.0; w += 0.001) {
            double f = ps_anderson_fv(c, 1.0, -w);
            if (f > best) {
                best = f;
                at = w;
            }
        }
        PS_INFO("%-21s eccentric f_v max %.3f at %.2f rad/s, f_v(-5) = %.3f, f_v(-15) = %.3f",
                ps_exertion_name(i), best, at, ps_anderson_fv(c, 1.0, -5.0),
                ps_anderson_fv(c, 1.0, -15.0));
        PS_CHECK_LE(best, PS_ANDERSON_FV_MAX);
    }
    /* the 1.5 clamp is reachable: a large eccentric rise saturates */
    {
        ps_anderson_coef big = *male(PS_EX_ANKLE_PF);
        big.c6 = 5.0;
        PS_CHECK(ps_anderson_fv(&big, 1.0, -3.0) == PS_ANDERSON_FV_MAX);
    }
}

static void continuity_at_zero_velocity(void)
{
    int i;
    for (i = 0; i < PS_N_EXERTION; i++) {
        const ps_anderson_coef *c = male(i);
        double h = 1e-7;
        double sv = 1.2;
        double slope_con = (c->c4 - c->c5) / (2 * c->c4 * c->c5 * sv);
        double slope_ecc = (c->c5 - c->c4) / (2 * c->c4 * c->c5 * sv) - c->c6;
        double fp = ps_anderson_fv(c, sv, h), fm = ps_anderson_fv(c, sv, -h);
        ps_anderson_out op, om;
        PS_CHECK_NEAR(fp, 1.0, 1e-6);
        PS_CHECK_NEAR(fm, 1.0, 1e-6);
        PS_CHECK_NEAR((fp - 1.0) / h, slope_con, 1e-5);
        PS_CHECK_NEAR((1.0 - fm) / h, slope_ecc, 1e-5);
        ps_anderson_eval(c, mgh, 1.5, sv, c->c3, 0.0, &op);
        ps_anderson_eval(c, mgh, 1.5, sv, c->c3, -1e-12, &om);
        PS_CHECK_NEAR(op.dtmax_domega, 1.5 * c->c1 * mgh * slope_con, 1e-9 * mgh);
        PS_CHECK_NEAR(om.dtmax_domega, 1.5 * c->c1 * mgh * slope_ecc, 1e-6 * mgh);
        PS_CHECK_NEAR(op.tmax_Nm, om.tmax_Nm, 1e-9);
    }
}

/* muscle.h, Continuity: for young-male plantarflexion and knee extension
 * f_v = 1 at rest is a local maximum (below 1 lengthening up to 1 rad/s,
 * plantarflexion above 1 only beyond 2.8 rad/s); the other four exertions
 * rise above 1 at once. Every value against the independent transcription. */
static void local_maximum_at_rest_for_pf_and_knee_ext(void)
{
    int i, k;
    for (i = 0; i < PS_N_EXERTION; i++) {
        const ps_anderson_coef *c = male(i);
        const int peaked = i == PS_EX_ANKLE_PF || i == PS_EX_KNEE_EXT;
        double ecc_max = 0.0, con_max = 0.0, dev = 0.0;
        for (k = 1; k <= 100; k++) {
            double w = -0.01 * k; /* lengthening up to 1 rad/s */
            double f = ps_anderson_fv(c, 1.0, w), fs = ps_anderson_fv(c, 1.0, -w);
            if (fabs(f - ref_fv(c, 1.0, w)) > dev) dev = fabs(f - ref_fv(c, 1.0, w));
            if (fabs(fs - ref_fv(c, 1.0, -w)) > dev) dev = fabs(fs - ref_fv(c, 1.0, -w));
            if (f > ecc_max) ecc_max = f;
            if (fs > con_max) con_max = fs;
        }
        PS_CHECK_LE(dev, 1e-12);
        PS_CHECK(con_max < 1.0); /* shortening: below 1 */
        PS_CHECK(peaked ? ecc_max < 1.0 : ecc_max > 1.0);
        PS_INFO("%-21s largest f_v lengthening up to 1 rad/s: %.4f", ps_exertion_name(i), ecc_max);
    }
    {
        const ps_anderson_coef *pf = male(PS_EX_ANKLE_PF);
        PS_CHECK_NEAR(ps_anderson_fv(pf, 1.0, -1.0), 0.97, 0.005);
        PS_CHECK_NEAR(ps_anderson_fv(pf, 1.0, 0.5), 0.85, 0.005);
        PS_CHECK(ps_anderson_fv(pf, 1.0, -2.8) < 1.0 && ps_anderson_fv(pf, 1.0, -2.9) > 1.0);
    }
}

static void pole_of_concentric_branch(void)
{
    /* C5 < 2*C4: the denominator a + d*w has a pole at w_p = 6 rad/s, the
     * numerator its zero at w_max = 4 rad/s before it. */
    ps_anderson_coef c = {0.1, 1.0, 0.0, 2.0, 3.0, 0.2};
    double w, worst = 0.0;
    int finite = 1;
    PS_CHECK_EQ_INT(ps_anderson_check(&c, 1.5, 1.0), PS_OK);
    PS_CHECK_NEAR(ps_anderson_omega_max(&c, 1.0), 4.0, 1e-12);
    for (w = 0.0; w <= 12.0; w += 1e-4) {
        ps_anderson_out o;
        ps_anderson_eval(&c, mgh, 1.5, 1.0, 0.0, w, &o);
        if (!isfinite(o.fv) || !isfinite(o.dtmax_domega)) finite = 0;
        if (w < 4.0 && fabs(o.fv - ref_fv(&c, 1.0, w)) > worst) worst = fabs(o.fv - ref_fv(&c, 1.0, w));
        if (w >= 4.0 && o.fv != 0.0) finite = 0;
        if (o.fv < 0.0 || o.fv > 1.0) finite = 0;
    }
    /* right at the pole and the zero */
    PS_CHECK(ps_anderson_fv(&c, 1.0, 6.0) == 0.0);
    PS_CHECK(ps_anderson_fv(&c, 1.0, 4.0) == 0.0);
    PS_CHECK(finite);
    PS_CHECK_LE(worst, 1e-13);
    PS_INFO("C4=2, C5=3 (pole at 6 rad/s): f_v matches the formula below w_max = 4 (max diff %.1e), 0 beyond",
            worst);
    /* a set that fails the check (C5 < C4, denominator crosses 0 first)
     * still gives finite, clamped values */
    {
        ps_anderson_coef bad = {0.1, 1.0, 0.0, 3.0, 2.0, 0.2};
        int ok = 1;
        PS_CHECK_EQ_INT(ps_anderson_check(&bad, 1.5, 1.0), PS_ERR_RANGE);
        for (w = -20.0; w <= 20.0; w += 1e-3) {
            double f = ps_anderson_fv(&bad, 1.0, w);
            if (!(f >= 0.0 && f <= 1.5)) ok = 0;
        }
        PS_CHECK(ok);
    }
}

static void derivatives_match_finite_differences(void)
{
    int n, bad = 0;
    double worst = 0.0;
    srand(7);
    for (n = 0; n < 20000; n++) {
        const ps_anderson_coef *c = male(n % PS_N_EXERTION);
        double sv = urand(0.5, 2.0);
        double th = c->c3 + urand(-1.4, 1.4) / c->c2;
        double om = urand(-25.0, 25.0);
        double h = 1e-6;
        ps_anderson_out o, a, b;
        double wmax = ps_anderson_omega_max(c, sv);
        if (fabs(om) < 1e-3) continue;
        if (wmax > 0.0 && fabs(fabs(om) - wmax) < 1e-3) continue;
        ps_anderson_eval(c, mgh, 1.5, sv, th, om, &o);
        if (o.fv >= 1.5 - 1e-6 || o.fv <= 1e-6) continue; /* clamp kinks */
        ps_anderson_eval(c, mgh, 1.5, sv, th + h, om, &a);
        ps_anderson_eval(c, mgh, 1.5, sv, th - h, om, &b);
        {
            double fd = (a.tmax_Nm - b.tmax_Nm) / (2 * h);
            double e = fabs(fd - o.dtmax_dtheta) / (1.0 + fabs(fd));
            if (e > worst) worst = e;
            if (e > 1e-5) bad++;
        }
        ps_anderson_eval(c, mgh, 1.5, sv, th, om + h, &a);
        ps_anderson_eval(c, mgh, 1.5, sv, th, om - h, &b);
        {
            double fd = (a.tmax_Nm - b.tmax_Nm) / (2 * h);
            double e = fabs(fd - o.dtmax_domega) / (1.0 + fabs(fd));
            if (e > worst) worst = e;
            if (e > 1e-5) bad++;
        }
    }
    PS_CHECK_EQ_INT(bad, 0);
    PS_INFO("analytic dT/dtheta, dT/domega vs central differences: max rel. diff %.2e", worst);
}

static void finite_for_extreme_inputs(void)
{
    static const double ext[] = {0.0, -0.0, 1e-300, -1e-300, 1e-9, -1e-9, 1.0, -1.0, 1e3, -1e3,
                                 1e6, -1e6, 1e7, -1e7, 1e100, -1e100, 1e308, -1e308};
    const int n = (int)(sizeof ext / sizeof ext[0]);
    int i, a, b, s, v, bad = 0, count = 0;
    for (i = 0; i < PS_N_EXERTION; i++) {
        for (a = 0; a < n; a++) {
            for (b = 0; b < n; b++) {
                for (s = 0; s < n; s += 3) {
                    for (v = 0; v < n; v += 3) {
                        ps_anderson_out o;
                        ps_anderson_eval(male(i), fabs(ext[s]) * 1e3, ext[v], ext[s], ext[a],
                                         ext[b], &o);
                        count++;
                        if (!isfinite(o.tmax_Nm) || !isfinite(o.dtmax_dtheta) ||
                            !isfinite(o.dtmax_domega) || o.tmax_Nm < 0.0) {
                            if (bad < 5)
                                printf("       bad: ex %d th %g om %g s_f %g s_v %g -> %g\n", i,
                                       ext[a], ext[b], ext[v], ext[s], o.tmax_Nm);
                            bad++;
                        }
                    }
                }
            }
        }
    }
    PS_CHECK_EQ_INT(bad, 0);
    PS_INFO("%d extreme-input evaluations, all finite and >= 0", count);
    {
        ps_anderson_out o;
        ps_anderson_eval(male(0), mgh, 1.5, 1.0, NAN, 0.0, &o);
        PS_CHECK(isnan(o.tmax_Nm)); /* NaN is not hidden */
        ps_anderson_eval(male(0), mgh, 1.5, 1.0, 0.5, NAN, &o);
        PS_CHECK(isnan(o.tmax_Nm));
    }
}

/* muscle.h: omega is clamped to +-PS_ANDERSON_OMEGA_CAP before use, so
 * beyond the cap the surface is flat (value as at the cap, slope 0). */
static void omega_cap(void)
{
    static const double beyond[] = {1.0000001, 1.5, 7.0, 1e10};
    int i, differ = 0;
    size_t k;
    for (i = 0; i < PS_N_EXERTION; i++) {
        const ps_anderson_coef *cs[2] = {male(i), &ps_anderson_young_female[i]};
        int t, sg;
        for (t = 0; t < 2; t++) {
            for (sg = -1; sg <= 1; sg += 2) {
                ps_anderson_out at, o;
                const double cap = sg * PS_ANDERSON_OMEGA_CAP;
                ps_anderson_eval(cs[t], mgh, 1.5, 1.0, cs[t]->c3, cap, &at);
                for (k = 0; k < sizeof beyond / sizeof beyond[0]; k++) {
                    ps_anderson_eval(cs[t], mgh, 1.5, 1.0, cs[t]->c3, cap * beyond[k], &o);
                    differ += o.fv != at.fv || o.tmax_Nm != at.tmax_Nm || o.dtmax_domega != 0.0;
                    differ += ps_anderson_fv(cs[t], 1.0, cap * beyond[k]) != at.fv;
                }
            }
        }
    }
    PS_CHECK_EQ_INT(differ, 0);
    /* the rows whose concentric f_v never reaches 0 still fall there: the
     * cap is where they stop */
    {
        const ps_anderson_coef *pf = male(PS_EX_ANKLE_PF);
        PS_CHECK(ps_anderson_fv(pf, 1.0, 0.5 * PS_ANDERSON_OMEGA_CAP) !=
                 ps_anderson_fv(pf, 1.0, PS_ANDERSON_OMEGA_CAP));
        PS_INFO("beyond |omega| = %.0e rad/s: f_v as at the cap, slope 0 (plantarflexion f_v "
                "there %.6f)",
                PS_ANDERSON_OMEGA_CAP, ps_anderson_fv(pf, 1.0, PS_ANDERSON_OMEGA_CAP));
    }
}

/* ps_anderson_tmax (the value-only path the simulator's step uses) gives
 * the bits of ps_anderson_eval's tmax_Nm: random and extreme inputs, NaN. */
static void tmax_is_eval_bit_for_bit(void)
{
    static const double ext[] = {0.0, -0.0, 1e-300, 1e-9, -1e-9, 1.0, -1.0, 40.0, -40.0, 1e3,
                                 -1e3, 1e308, -1e308, NAN};
    const int n = (int)(sizeof ext / sizeof ext[0]);
    int i, k, a, b, differ = 0, count = 0;
    srand(11);
    for (i = 0; i < PS_N_EXERTION; i++) {
        for (k = 0; k < 20000; k++) {
            const double th = urand(-4.0, 4.0), om = urand(-30.0, 30.0);
            const double sf = urand(0.0, 3.0), sv = urand(0.2, 3.0);
            ps_anderson_out o;
            const double t = ps_anderson_tmax(male(i), mgh, sf, sv, th, om);
            ps_anderson_eval(male(i), mgh, sf, sv, th, om, &o);
            differ += memcmp(&t, &o.tmax_Nm, sizeof t) != 0;
            count++;
        }
        for (a = 0; a < n; a++) {
            for (b = 0; b < n; b++) {
                ps_anderson_out o;
                const double t = ps_anderson_tmax(male(i), mgh, 1.5, 1.0, ext[a], ext[b]);
                ps_anderson_eval(male(i), mgh, 1.5, 1.0, ext[a], ext[b], &o);
                differ += memcmp(&t, &o.tmax_Nm, sizeof t) != 0;
                count++;
            }
        }
    }
    PS_CHECK_EQ_INT(differ, 0);
    PS_INFO("%d evaluations: ps_anderson_tmax == ps_anderson_eval().tmax_Nm bit for bit", count);
}

static void check_rejects_bad_parameters(void)
{
    ps_anderson_coef c = *male(PS_EX_HIP_EXT);
    PS_CHECK_EQ_INT(ps_anderson_check(NULL, 1.5, 1.0), PS_ERR_ARG);
    PS_CHECK_EQ_INT(ps_anderson_check(&c, -0.1, 1.0), PS_ERR_RANGE);
    PS_CHECK_EQ_INT(ps_anderson_check(&c, 1.5, 0.0), PS_ERR_RANGE);
    PS_CHECK_EQ_INT(ps_anderson_check(&c, 1.5, NAN), PS_ERR_NONFINITE);
    c.c5 = c.c4;
    PS_CHECK_EQ_INT(ps_anderson_check(&c, 1.5, 1.0), PS_ERR_RANGE);
    c = *male(PS_EX_HIP_EXT);
    c.c6 = -0.1;
    PS_CHECK_EQ_INT(ps_anderson_check(&c, 1.5, 1.0), PS_ERR_RANGE);
    c = *male(PS_EX_HIP_EXT);
    c.c2 = INFINITY;
    PS_CHECK_EQ_INT(ps_anderson_check(&c, 1.5, 1.0), PS_ERR_NONFINITE);
    PS_CHECK_EQ_INT(ps_activation_check(0.01, 0.04), PS_OK);
    PS_CHECK_EQ_INT(ps_activation_check(0.0, 0.04), PS_ERR_RANGE);
    PS_CHECK_EQ_INT(ps_activation_check(0.01, NAN), PS_ERR_NONFINITE);
}

static void activation_dynamics(void)
{
    const double ta = PS_ACT_TAU_ACT_DEFAULT_S, td = PS_ACT_TAU_DEACT_DEFAULT_S;
    double a, t, worst_semi = 0.0;
    int i;
    /* rates: rise with tau_act, fall with tau_deact, 0 at a = u */
    PS_CHECK_NEAR(ps_activation_rate(0.0, 1.0, ta, td), 100.0, 1e-12);
    PS_CHECK_NEAR(ps_activation_rate(1.0, 0.0, ta, td), -25.0, 1e-12);
    PS_CHECK(ps_activation_rate(0.3, 0.3, ta, td) == 0.0);
    PS_CHECK_NEAR(ps_activation_rate(0.3, 0.3 + 1e-12, ta, td), 1e-10, 1e-13);
    PS_CHECK_NEAR(ps_activation_rate(0.0, 2.0, ta, td), 100.0, 1e-12); /* u clamped */
    /* exact update: one time constant gives 1 - 1/e */
    PS_CHECK_NEAR(ps_activation_update(0.0, 1.0, ta, td, ta), 1.0 - exp(-1.0), 1e-15);
    PS_CHECK_NEAR(ps_activation_update(1.0, 0.0, ta, td, td), exp(-1.0), 1e-15);
    PS_CHECK(ps_activation_update(0.4, 1.0, ta, td, 0.0) == 0.4);
    PS_CHECK(ps_activation_update(0.4, 1.0, ta, td, -1.0) == 0.4);
    PS_CHECK(ps_activation_update(0.4, 1.0, ta, td, 1e300) == 1.0);
    PS_CHECK(ps_activation_update(0.4, 1.0, 0.0, td, 1e-3) == 1.0); /* tau floored, finite */
    /* semigroup: n small steps == one big step (u held) */
    for (i = 0; i < 50; i++) {
        double a0 = urand(0.0, 1.0), u = urand(0.0, 1.0), dt = urand(1e-4, 0.05);
        double big = ps_activation_update(a0, u, ta, td, 10.0 * dt);
        int k;
        a = a0;
        for (k = 0; k < 10; k++) a = ps_activation_update(a, u, ta, td, dt);
        if (fabs(a - big) > worst_semi) worst_semi = fabs(a - big);
        PS_CHECK(a >= (a0 < u ? a0 : u) - 1e-15 && a <= (a0 > u ? a0 : u) + 1e-15);
    }
    PS_CHECK_LE(worst_semi, 1e-14);
    /* agrees with a fine explicit integration of the rate */
    a = 0.2;
    for (t = 0.0; t < 0.05 - 1e-12; t += 1e-6) a += 1e-6 * ps_activation_rate(a, 0.9, ta, td);
    PS_CHECK_NEAR(a, ps_activation_update(0.2, 0.9, ta, td, 0.05), 1e-5);
    PS_INFO("activation 0 -> 1: 90 %% after %.1f ms; 1 -> 0: 10 %% after %.1f ms",
            1e3 * ta * log(10.0), 1e3 * td * log(10.0));
    PS_INFO("semigroup error of the exact update over 50 random cases: %.1e", worst_semi);
}

/* NaN in gives NaN out (muscle.h): a NaN rate or angle came back as 0. */
static void nan_in_nan_out(void)
{
    ps_anderson_out o;
    PS_CHECK(isnan(ps_anderson_tmax(male(0), 1500.0, 1.5, NAN, 0.9, 1.0)));
    PS_CHECK(isnan(ps_anderson_tmax(male(0), 1500.0, 1.0, 1.0, 0.9, NAN)));
    PS_CHECK(isnan(ps_anderson_tmax(male(0), 1500.0, 1.0, 1.0, NAN, 1.0)));
    PS_CHECK(isnan(ps_anderson_tmax(male(0), NAN, 1.0, 1.0, 0.9, 1.0)));
    PS_CHECK(isnan(ps_anderson_fv(male(0), NAN, 1.0)));
    PS_CHECK(isnan(ps_anderson_fv(male(0), 1.0, NAN)));
    ps_anderson_eval(male(0), 1500.0, 1.0, 1.0, 0.9, NAN, &o);
    PS_CHECK(isnan(o.tmax_Nm) && isnan(o.fv) && isnan(o.dtmax_domega));
    /* finite inputs: finite as before */
    PS_CHECK(isfinite(ps_anderson_tmax(male(0), 1500.0, 1.0, 1.0, 0.9, 1.0)));
}

int main(void)
{
    PS_RUN(isometric_peaks_default_rider);
    PS_RUN(tables_match_the_publication);
    PS_RUN(tables_valid_and_pole_free);
    PS_RUN(force_length_lobe);
    PS_RUN(force_velocity_published_points);
    PS_RUN(force_velocity_limits);
    PS_RUN(eccentric_branch_as_transcribed);
    PS_RUN(continuity_at_zero_velocity);
    PS_RUN(local_maximum_at_rest_for_pf_and_knee_ext);
    PS_RUN(pole_of_concentric_branch);
    PS_RUN(derivatives_match_finite_differences);
    PS_RUN(finite_for_extreme_inputs);
    PS_RUN(omega_cap);
    PS_RUN(tmax_is_eval_bit_for_bit);
    PS_RUN(check_rejects_bad_parameters);
    PS_RUN(activation_dynamics);
    PS_RUN(nan_in_nan_out);
    return ps_test_summary("muscle");
}
