/* test_passive.c - Riener & Edrich 1999 passive moments (pedalsim/passive.h):
 * published check values, sign conventions, the joint-convention mapping,
 * Jacobian, the non-conservative loop work, finite output everywhere. */
#include <math.h>
#include <stdlib.h>

#include "pedalsim/passive.h"
#include "ps_test.h"

#define DEG (M_PI / 180.0)

/* Riener & Edrich in their own variables (degrees, phi_A plantarflexion),
 * written out independently of src/passive.c (docs/model.md section 5). */
static void ref_moments(double ph, double pk, double pa, double *mh, double *mk, double *ma)
{
    *mh = exp(1.4655 - 0.0034 * pk - 0.0750 * ph) - exp(1.3403 - 0.0226 * pk + 0.0305 * ph) + 8.072;
    *mk = exp(1.800 - 0.0460 * pa - 0.0352 * pk + 0.0217 * ph) -
          exp(-3.971 - 0.0004 * pa + 0.0495 * pk - 0.0128 * ph) - 4.820 + exp(2.220 - 0.150 * pk);
    *ma = exp(2.1016 - 0.0843 * pa - 0.0176 * pk) - exp(-7.9763 + 0.1949 * pa + 0.0008 * pk) - 1.792;
}

static double urand(double lo, double hi) { return lo + (hi - lo) * (rand() / (double)RAND_MAX); }

static void published_check_values(void)
{
    ps_passive_torques t60, t130;
    ps_passive_eval(0.0, 60.0 * DEG, 0.0, &t60);
    ps_passive_eval(0.0, 130.0 * DEG, 0.0, &t130);
    /* published to 0.1 N*m: -4.5 and -16.5 */
    PS_CHECK_NEAR(t60.knee_Nm, -4.5, 0.05);
    PS_CHECK_NEAR(t130.knee_Nm, -16.5, 0.05);
    PS_INFO("knee at 60 deg: %.4f N*m (published -4.5); at 130 deg: %.4f N*m (published -16.5)",
            t60.knee_Nm, t130.knee_Nm);
    /* The 1.50 typo in the last term does not show at 60 or 130 deg (the
     * term is ~0 there); it removes the knee's extension stop: */
    {
        ps_passive_torques t10;
        double typo = exp(1.800 - 0.0352 * 10) - exp(-3.971 + 0.0495 * 10) - 4.820 +
                      exp(2.220 - 1.50 * 10);
        ps_passive_eval(0.0, 10.0 * DEG, 0.0, &t10);
        PS_CHECK_NEAR(t10.knee_Nm - typo, exp(2.220 - 0.150 * 10) - exp(2.220 - 1.50 * 10), 1e-12);
        PS_INFO("knee at 10 deg: %.3f N*m (with the 1.50 typo it would be %.3f)", t10.knee_Nm, typo);
    }
}

static void joint_convention_mapping(void)
{
    int n;
    double worst = 0.0;
    srand(3);
    for (n = 0; n < 10000; n++) {
        double h = urand(-30, 130), k = urand(-10, 150), d = urand(-60, 40); /* d: dorsiflexion */
        double mh, mk, ma;
        ps_passive_torques t;
        ps_passive_eval(h * DEG, k * DEG, d * DEG, &t);
        ref_moments(h, k, -d, &mh, &mk, &ma);
        worst = fmax(worst, fabs(t.hip_Nm - mh) / (1 + fabs(mh)));
        worst = fmax(worst, fabs(t.knee_Nm - mk) / (1 + fabs(mk)));
        worst = fmax(worst, fabs(t.ankle_Nm + ma) / (1 + fabs(ma))); /* ankle = -M_A */
    }
    PS_CHECK_LE(worst, 1e-13);
    PS_INFO("joint convention = (M_H, M_K, -M_A) at phi_A = -dorsiflexion: max rel. diff %.1e", worst);
}

static void sign_conventions(void)
{
    ps_passive_torques t;
    /* hyperextended knee: a flexing moment */
    ps_passive_eval(0.0, -10.0 * DEG, 0.0, &t);
    PS_CHECK(t.knee_Nm > 20.0);
    PS_INFO("knee -10 deg (hyperextended): %+.1f N*m (flexing)", t.knee_Nm);
    /* deep knee flexion: an extending moment */
    ps_passive_eval(0.0, 150.0 * DEG, 0.0, &t);
    PS_CHECK(t.knee_Nm < -20.0);
    /* extreme dorsiflexion: plantarflexing = negative in the joint convention */
    ps_passive_eval(0.0, 0.0, 30.0 * DEG, &t);
    PS_CHECK(t.ankle_Nm < -50.0);
    PS_INFO("ankle 30 deg dorsiflexion, knee straight: %+.1f N*m (plantarflexing)", t.ankle_Nm);
    /* extreme plantarflexion: dorsiflexing = positive */
    ps_passive_eval(0.0, 0.0, -50.0 * DEG, &t);
    PS_CHECK(t.ankle_Nm > 3.0);
    PS_INFO("ankle 50 deg plantarflexion: %+.1f N*m (dorsiflexing)", t.ankle_Nm);
    /* hip hyperextension: flexing; deep hip flexion (knee bent): extending */
    ps_passive_eval(-20.0 * DEG, 0.0, 0.0, &t);
    PS_CHECK(t.hip_Nm > 10.0);
    ps_passive_eval(120.0 * DEG, 90.0 * DEG, 0.0, &t);
    PS_CHECK(t.hip_Nm < -5.0);
    PS_INFO("hip -20 deg: flexing; hip 120 deg (knee 90): %+.1f N*m (extending)", t.hip_Nm);
    /* bi-articular coupling: straightening the knee raises the ankle's
     * plantarflexing (gastrocnemius) moment at a dorsiflexed ankle */
    {
        ps_passive_torques bent, straight;
        ps_passive_eval(0.0, 90.0 * DEG, 10.0 * DEG, &bent);
        ps_passive_eval(0.0, 0.0, 10.0 * DEG, &straight);
        PS_CHECK(straight.ankle_Nm < bent.ankle_Nm);
        PS_INFO("ankle 10 deg dorsi: knee 90 deg %+.2f N*m, knee 0 deg %+.2f N*m", bent.ankle_Nm,
                straight.ankle_Nm);
    }
    /* every moment is restoring: d tau_j / d q_j < 0 over the working range */
    {
        int n, ok = 1;
        for (n = 0; n < 5000; n++) {
            double J[3][3];
            ps_passive_jacobian(urand(-20, 120) * DEG, urand(0, 140) * DEG, urand(-40, 30) * DEG, J);
            if (!(J[0][0] < 0 && J[1][1] < 0 && J[2][2] < 0)) ok = 0;
        }
        PS_CHECK(ok);
    }
}

static void jacobian_matches_finite_differences(void)
{
    int n, i, j;
    double worst = 0.0;
    for (n = 0; n < 2000; n++) {
        double q[3] = {urand(-20, 120) * DEG, urand(-5, 140) * DEG, urand(-45, 35) * DEG};
        double J[3][3];
        ps_passive_jacobian(q[0], q[1], q[2], J);
        for (j = 0; j < 3; j++) {
            double qp[3] = {q[0], q[1], q[2]}, qm[3] = {q[0], q[1], q[2]};
            ps_passive_torques tp, tm;
            double h = 1e-6;
            qp[j] += h;
            qm[j] -= h;
            ps_passive_eval(qp[0], qp[1], qp[2], &tp);
            ps_passive_eval(qm[0], qm[1], qm[2], &tm);
            {
                double fd[3] = {(tp.hip_Nm - tm.hip_Nm) / (2 * h), (tp.knee_Nm - tm.knee_Nm) / (2 * h),
                                (tp.ankle_Nm - tm.ankle_Nm) / (2 * h)};
                for (i = 0; i < 3; i++) worst = fmax(worst, fabs(fd[i] - J[i][j]) / (1 + fabs(fd[i])));
            }
        }
    }
    PS_CHECK_LE(worst, 1e-6);
    PS_INFO("Jacobian vs central differences: max rel. diff %.1e", worst);
}

/* Work of the passive moments around a closed joint-space loop resembling a
 * pedal revolution (hip 60-100 deg, knee 39-111 deg, ankle -5..+15 deg). */
static double loop_work(int direction, double *abs_work)
{
    const int N = 200000;
    double w = 0.0, aw = 0.0;
    int i;
    for (i = 0; i < N; i++) {
        double s = 2.0 * M_PI * (i + 0.5) / N * direction, ds = 2.0 * M_PI / N * direction;
        double q[3] = {(80 + 20 * cos(s)) * DEG, (75 + 36 * cos(s + 0.4)) * DEG,
                       (5 + 10 * cos(s + 1.2)) * DEG};
        double dq[3] = {-20 * sin(s) * DEG * ds, -36 * sin(s + 0.4) * DEG * ds,
                        -10 * sin(s + 1.2) * DEG * ds};
        ps_passive_torques t;
        double p;
        ps_passive_eval(q[0], q[1], q[2], &t);
        p = ps_passive_power(&t, dq[0], dq[1], dq[2]);
        w += p;
        aw += fabs(p);
    }
    *abs_work = aw;
    return w;
}

static void not_a_potential(void)
{
    double J[3][3], aw, aw2;
    double w_fwd, w_rev;
    ps_passive_jacobian(80 * DEG, 75 * DEG, 5 * DEG, J);
    PS_INFO("at hip 80, knee 75, ankle 5 deg: dtau_hip/dq_knee %.3f vs dtau_knee/dq_hip %.3f; "
            "dtau_knee/dq_ankle %.3f vs dtau_ankle/dq_knee %.3f N*m/rad",
            J[0][1], J[1][0], J[1][2], J[2][1]);
    PS_CHECK(fabs(J[0][1] - J[1][0]) > 0.1); /* asymmetric: no potential exists */
    PS_CHECK(fabs(J[1][2] - J[2][1]) > 0.1);
    w_fwd = loop_work(1, &aw);
    w_rev = loop_work(-1, &aw2);
    PS_CHECK(fabs(w_fwd) > 1e-3 * aw);     /* net work, far above quadrature error */
    PS_CHECK_NEAR(w_fwd, -w_rev, 1e-9 * aw); /* reversing the loop flips it */
    PS_INFO("net passive work around a pedal-like joint loop: %+.4f J per revolution "
            "(gross |work| %.2f J; reversed loop %+.4f J)", w_fwd, aw, w_rev);
}

/* ps_passive_power is the sum of torque x rate over the three joints
 * (passive.h), each rate with its own joint's torque. */
static void power_is_torque_times_rate(void)
{
    int n, bad = 0;
    srand(13);
    for (n = 0; n < 1000; n++) {
        const double r[3] = {urand(-10, 10), urand(-10, 10), urand(-10, 10)};
        ps_passive_torques t;
        double p;
        ps_passive_eval(urand(-20, 120) * DEG, urand(0, 140) * DEG, urand(-40, 30) * DEG, &t);
        p = t.hip_Nm * r[0] + t.knee_Nm * r[1] + t.ankle_Nm * r[2];
        bad += fabs(ps_passive_power(&t, r[0], r[1], r[2]) - p) > 1e-12 * (1.0 + fabs(p));
    }
    PS_CHECK_EQ_INT(bad, 0);
}

/* passive.h: each angle is clamped to +-PS_PASSIVE_ANGLE_LIMIT_RAD, so
 * beyond the limit on either side a moment is the one at the limit, and
 * the Jacobian is the one at the limit with that angle's column 0. */
static void clamp_on_both_sides(void)
{
    static const double beyond[] = {1e-9, 0.1, 1.0, 3.0, 50.0};
    int n, j, sg, differ = 0;
    size_t k;
    srand(9);
    for (n = 0; n < 200; n++) {
        const double q0[3] = {urand(-20, 120) * DEG, urand(0, 140) * DEG, urand(-40, 30) * DEG};
        for (j = 0; j < 3; j++) {
            for (sg = -1; sg <= 1; sg += 2) {
                double qa[3] = {q0[0], q0[1], q0[2]}, Ja[3][3];
                ps_passive_torques ta;
                qa[j] = sg * PS_PASSIVE_ANGLE_LIMIT_RAD;
                ps_passive_eval(qa[0], qa[1], qa[2], &ta);
                ps_passive_jacobian(qa[0], qa[1], qa[2], Ja);
                for (k = 0; k < sizeof beyond / sizeof beyond[0]; k++) {
                    double qb[3] = {q0[0], q0[1], q0[2]}, Jb[3][3];
                    ps_passive_torques tb;
                    int r, c;
                    qb[j] = sg * (PS_PASSIVE_ANGLE_LIMIT_RAD + beyond[k]);
                    ps_passive_eval(qb[0], qb[1], qb[2], &tb);
                    ps_passive_jacobian(qb[0], qb[1], qb[2], Jb);
                    differ += tb.hip_Nm != ta.hip_Nm || tb.knee_Nm != ta.knee_Nm ||
                              tb.ankle_Nm != ta.ankle_Nm;
                    for (r = 0; r < 3; r++) {
                        for (c = 0; c < 3; c++) {
                            differ += Jb[r][c] != (c == j ? 0.0 : Ja[r][c]);
                        }
                    }
                }
            }
        }
    }
    PS_CHECK_EQ_INT(differ, 0);
    PS_INFO("each angle beyond +-%.4f rad on either side: moments as at the limit, Jacobian "
            "column 0 (200 postures x 3 joints x 2 sides x 5 distances)",
            PS_PASSIVE_ANGLE_LIMIT_RAD);
}

static void finite_everywhere(void)
{
    static const double ext[] = {0.0, 1e-300, 0.5, 1.5, 3.0, 3.2, 10.0, 1e3, 1e100, 1e308,
                                 -1e-300, -0.5, -1.5, -3.0, -3.2, -10.0, -1e3, -1e100, -1e308};
    const int n = (int)(sizeof ext / sizeof ext[0]);
    int a, b, c, bad = 0;
    for (a = 0; a < n; a++)
        for (b = 0; b < n; b++)
            for (c = 0; c < n; c++) {
                ps_passive_torques t;
                double J[3][3];
                int i, j;
                ps_passive_eval(ext[a], ext[b], ext[c], &t);
                ps_passive_jacobian(ext[a], ext[b], ext[c], J);
                if (!isfinite(t.hip_Nm) || !isfinite(t.knee_Nm) || !isfinite(t.ankle_Nm)) bad++;
                for (i = 0; i < 3; i++)
                    for (j = 0; j < 3; j++)
                        if (!isfinite(J[i][j])) bad++;
            }
    PS_CHECK_EQ_INT(bad, 0);
    {
        ps_passive_torques t, tl;
        double J[3][3];
        ps_passive_eval(0.0, 0.0, 100.0, &t); /* beyond the clamp: as at +pi */
        ps_passive_eval(0.0, 0.0, M_PI, &tl);
        PS_CHECK(t.ankle_Nm == tl.ankle_Nm);
        ps_passive_jacobian(0.0, 0.0, 100.0, J);
        PS_CHECK(J[2][2] == 0.0 && J[1][2] == 0.0);
        PS_INFO("largest moment anywhere (ankle at +180 deg dorsiflexion): %.3g N*m", tl.ankle_Nm);
        ps_passive_eval(NAN, 0.0, 0.0, &t);
        PS_CHECK(isnan(t.hip_Nm));
    }
}

int main(void)
{
    PS_RUN(published_check_values);
    PS_RUN(joint_convention_mapping);
    PS_RUN(sign_conventions);
    PS_RUN(jacobian_matches_finite_differences);
    PS_RUN(not_a_potential);
    PS_RUN(power_is_torque_times_rate);
    PS_RUN(clamp_on_both_sides);
    PS_RUN(finite_everywhere);
    return ps_test_summary("passive");
}
