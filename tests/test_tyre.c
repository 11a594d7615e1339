/* test_tyre.c - tyre contact (pedalsim/tyre.h): vertical law and contact
 * onset, Magic Formula shape, transient slip (no division by speed, steady
 * state, wind-up limit), low-speed damping continuity and its design (the
 * standstill modes, linearised and integrated with RK4 at 1 ms), energy
 * outputs (dissipation >= 0, stored energy quadrature), extreme inputs. */
#include <math.h>
#include <stdlib.h>

#include "pedalsim/error.h"
#include "pedalsim/params.h"
#include "pedalsim/sim.h"
#include "pedalsim/tyre.h"
#include "ps_test.h"

/* Design point of tyre.h: rear/front static loads and masses (est.). */
#define FZ_REAR 640.0
#define FZ_FRONT 270.0
#define M_BIKE 90.0      /* bike + rider on the rear tyre spring, wheel held */
#define MU_REAR 1.43     /* (I_wheel + I_crank,legs/G^2) / r^2, kg          */
#define MU_FRONT 0.717   /* 0.08 kg*m^2 / 0.334^2                            */
#define DT 1.0e-3

static ps_tyre_params P;

static double urand(double lo, double hi) { return lo + (hi - lo) * (rand() / (double)RAND_MAX); }

static void defaults_and_check(void)
{
    ps_tyre_params q;
    ps_tyre_params_default(&P);
    PS_CHECK_EQ_INT(ps_tyre_params_check(&P), PS_OK);
    PS_CHECK_EQ_INT(ps_tyre_params_check(NULL), PS_ERR_ARG);
    q = P;
    q.C = 2.0;
    PS_CHECK_EQ_INT(ps_tyre_params_check(&q), PS_ERR_RANGE);
    q = P;
    q.E = 1.01;
    PS_CHECK_EQ_INT(ps_tyre_params_check(&q), PS_ERR_RANGE);
    q = P;
    q.sigma_m = 0.0;
    PS_CHECK_EQ_INT(ps_tyre_params_check(&q), PS_ERR_RANGE);
    q = P;
    q.k_N_m = -1.0;
    PS_CHECK_EQ_INT(ps_tyre_params_check(&q), PS_ERR_RANGE);
    q = P;
    q.vlow_damping_s_m = NAN;
    PS_CHECK_EQ_INT(ps_tyre_params_check(&q), PS_ERR_NONFINITE);
    q = P;
    q.v_low_m_s = 0.0;
    PS_CHECK_EQ_INT(ps_tyre_params_check(&q), PS_ERR_RANGE);
}

static void vertical_contact(void)
{
    ps_tyre_vertical_out o;
    ps_tyre_params nr = P;
    int n, bad = 0;
    PS_CHECK(ps_tyre_normal_force(&P, -0.01, -5.0) == 0.0);
    PS_CHECK(ps_tyre_normal_force(&P, 0.0, 5.0) == 0.0);
    PS_CHECK_NEAR(ps_tyre_normal_force(&P, 0.004, 0.0), 600.0, 1e-9);
    PS_CHECK_NEAR(ps_tyre_normal_force(&P, 0.004, 0.1), 700.0, 1e-9); /* full damping */
    PS_CHECK_NEAR(ps_tyre_normal_force(&P, 0.0005, 0.1), 75.0 + 50.0, 1e-9); /* half ramp */
    /* never pulls: fast rebound clamps at 0 */
    PS_CHECK(ps_tyre_normal_force(&P, 0.004, -2.0) == 0.0);
    /* contact onset is continuous with the ramp, a jump without it */
    {
        double f_on = ps_tyre_normal_force(&P, 1e-9, 1.0);
        nr.damping_ramp_m = 0.0;
        PS_CHECK_LE(f_on, 2e-3);
        PS_CHECK_NEAR(ps_tyre_normal_force(&nr, 1e-9, 1.0), 1000.0, 1e-3);
        PS_INFO("touch-down at 1 m/s: F_z(1 nm) = %.2e N with the 1 mm ramp, %.1f N without",
                f_on, ps_tyre_normal_force(&nr, 1e-9, 1.0));
    }
    /* energy and dissipation */
    ps_tyre_vertical_eval(&P, 0.004, 0.0, &o);
    PS_CHECK_NEAR(o.energy_J, 0.5 * 1.5e5 * 0.004 * 0.004, 1e-12);
    srand(11);
    for (n = 0; n < 100000; n++) {
        double d = urand(-0.01, 0.03), r = urand(-3, 3);
        ps_tyre_vertical_eval(&P, d, r, &o);
        if (o.fz_N < 0.0 || o.p_dissipated_W < 0.0 || o.energy_J < 0.0) bad++;
        /* power balance: F*dd/dt = d/dt(k d^2/2) + dissipated */
        if (d > 0.0 && fabs(o.fz_N * r - (P.k_N_m * d * r + o.p_dissipated_W)) > 1e-9 * (1 + fabs(o.fz_N * r)))
            bad++;
    }
    PS_CHECK_EQ_INT(bad, 0);
}

static void magic_formula_shape(void)
{
    const double fz = 600.0;
    double k, best = 0.0, kpk = 0.0, h = 1e-7;
    double slope = (ps_tyre_mf(&P, fz, h) - ps_tyre_mf(&P, fz, -h)) / (2 * h);
    PS_CHECK(ps_tyre_mf(&P, fz, 0.0) == 0.0);
    PS_CHECK_NEAR(slope, P.B * P.C * P.D * fz, 1e-4 * P.B * P.C * P.D * fz);
    PS_CHECK_NEAR(ps_tyre_mf(&P, fz, -0.1), -ps_tyre_mf(&P, fz, 0.1), 1e-12);
    PS_CHECK(ps_tyre_mf(&P, 0.0, 0.1) == 0.0);
    PS_CHECK(ps_tyre_mf(&P, -5.0, 0.1) == 0.0);
    PS_CHECK(ps_tyre_mf(&P, fz, 3.0) == ps_tyre_mf(&P, fz, P.kappa_max));
    for (k = 0.0; k <= 1.0; k += 1e-5) {
        double f = ps_tyre_mf(&P, fz, k);
        if (f > best) {
            best = f;
            kpk = k;
        }
    }
    PS_CHECK_NEAR(best, P.D * fz, 1e-6 * fz);
    PS_CHECK_NEAR(kpk, 0.180, 0.001);
    PS_INFO("C_Fk = %.1f N/unit slip at F_z = 600 N (B*C*D*F_z = %.1f); peak %.2f N at kappa %.4f; "
            "F(kappa=1) = %.3f D*F_z", slope, P.B * P.C * P.D * fz, best, kpk,
            ps_tyre_mf(&P, fz, 1.0) / (P.D * fz));
}

static void transient_slip_basics(void)
{
    const double fz = FZ_REAR;
    double u_ss, vx = 5.0, vs = 0.25;
    /* standstill: du/dt = slip speed, nothing divides by V_x */
    PS_CHECK(ps_tyre_deflection_rate(&P, FZ_REAR, 0.01, 0.3, 0.0) == 0.3);
    PS_CHECK(ps_tyre_deflection_rate(&P, FZ_REAR, 0.01, 0.0, 0.0) == 0.0);
    PS_CHECK(ps_tyre_deflection_rate(&P, FZ_REAR, 0.0, 0.0, 1e-300) == 0.0);
    /* steady state at speed: u = sigma*v_s/V, force = MF(true slip) */
    u_ss = P.sigma_m * vs / vx;
    PS_CHECK_NEAR(ps_tyre_deflection_rate(&P, FZ_REAR, u_ss, vs, vx), 0.0, 1e-15);
    PS_CHECK_NEAR(ps_tyre_fx(&P, fz, u_ss, vs, vx), ps_tyre_mf(&P, fz, vs / vx), 1e-9);
    PS_CHECK_NEAR(ps_tyre_fx(&P, fz, u_ss, vs, -vx), ps_tyre_mf(&P, fz, vs / vx), 1e-9);
    /* relaxation: from u = 0, after sigma metres the slip reaches 1 - 1/e */
    {
        double u = 0.0, t;
        int i;
        const double dt = 1e-5;
        for (i = 0, t = 0.0; t < P.sigma_m / vx - 1e-12; i++, t = i * dt) {
            double k1 = ps_tyre_deflection_rate(&P, FZ_REAR, u, vs, vx);
            double k2 = ps_tyre_deflection_rate(&P, FZ_REAR, u + 0.5 * dt * k1, vs, vx);
            double k3 = ps_tyre_deflection_rate(&P, FZ_REAR, u + 0.5 * dt * k2, vs, vx);
            double k4 = ps_tyre_deflection_rate(&P, FZ_REAR, u + dt * k3, vs, vx);
            u += dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
        }
        PS_CHECK_NEAR(u / u_ss, 1.0 - exp(-1.0), 1e-6);
    }
    /* the transient slip is clamped at kappa_max in the force */
    PS_CHECK_NEAR(ps_tyre_fx(&P, fz, 10.0, 0.0, 5.0), ps_tyre_mf(&P, fz, 1.0), 1e-12);
}

static void wind_up_limit(void)
{
    const double ksl = 3.0 / (P.B * P.C), sig = P.sigma_m;
    double u = 0.0, fx = 0.0;
    int i;
    PS_CHECK(ps_tyre_deflection_rate(&P, FZ_REAR, sig * ksl, 1.0, 0.0) == 0.0);           /* sliding */
    PS_CHECK(ps_tyre_deflection_rate(&P, FZ_REAR, sig * ksl * 0.999, 1.0, 0.0) == 1.0);   /* sticking */
    PS_CHECK(ps_tyre_deflection_rate(&P, FZ_REAR, sig * ksl, -1.0, 0.0) == -1.0);         /* unwinding */
    PS_CHECK(ps_tyre_deflection_rate(&P, FZ_REAR, -sig * ksl, -1.0, 0.0) == 0.0);
    /* at and above V_low the limit is kappa_max (no effect on the steady state) */
    PS_CHECK(ps_tyre_deflection_rate(&P, FZ_REAR, sig * 0.5, 10.0, P.v_low_m_s) != 0.0);
    PS_CHECK(ps_tyre_deflection_rate(&P, FZ_REAR, sig * 1.0, 10.0, P.v_low_m_s) == 0.0);
    /* continuous in V_x: halfway the limit is halfway */
    PS_CHECK(ps_tyre_deflection_rate(&P, FZ_REAR, sig * (ksl + 0.5 * (1 - ksl)) * 0.999, 1.0, 0.5 * P.v_low_m_s) > 0.0);
    PS_CHECK(ps_tyre_deflection_rate(&P, FZ_REAR, sig * (ksl + 0.5 * (1 - ksl)) * 1.001, 1.0, 0.5 * P.v_low_m_s) == 0.0);
    /* wheel spun at standstill for 1 s at 2 m/s tread speed */
    for (i = 0; i < 1000; i++) u += DT * ps_tyre_deflection_rate(&P, FZ_REAR, u, 2.0, 0.0);
    fx = ps_tyre_fx(&P, FZ_REAR, u, 2.0, 0.0);
    PS_CHECK_LE(u, sig * ksl + 2.0 * DT);
    PS_CHECK_NEAR(fx, P.D * FZ_REAR, 1e-9);
    PS_INFO("wheel spun at standstill (v_s = 2 m/s, 1 s): u = %.4f m (sigma*kappa_sl = %.4f), "
            "fx = %.1f N = D*F_z", u, sig * ksl, fx);
}

/* In the air (F_z = 0) the slip state springs back instead of winding up:
 * a wheel lifts off with the slip of a driven wheel, spins 1 m/s over its
 * hub's speed for 0.5 s in the air, then lands at 640 N and rolls 0.2 s
 * with its tread 1 m/s slower than the hub. Nothing works on the tyre in
 * the air, so it must land with no stored energy; on the ground it can
 * only take energy (dissipation >= 0) beyond what it stored at landing.
 * Before the airborne relaxation, u wound up to 0.145 m in the air, the
 * tyre landed storing 76 J and gave the bike 52 J over the cycle. */
static void airborne_slip_relaxes(void)
{
    const double dt = 1e-5, vx = 2.0, tau = PS_TYRE_AIR_RELAX_S;
    double u, w_in = 0.0, u_air, w_air, w_land, fx_land;
    ps_tyre_long_out o;
    long i;
    /* the rate: relaxation only, whatever the slip speed; 0 at u = 0 */
    PS_CHECK(ps_tyre_deflection_rate(&P, 0.0, 0.0, 5.0, 3.0) == 0.0);
    PS_CHECK_NEAR(ps_tyre_deflection_rate(&P, 0.0, 0.02, 5.0, 3.0),
                  -0.02 * (3.0 / P.sigma_m + 1.0 / tau), 1e-15);
    PS_CHECK(ps_tyre_deflection_rate(&P, -1.0, 0.02, -5.0, -3.0) ==
             ps_tyre_deflection_rate(&P, 0.0, 0.02, 5.0, 3.0));
    PS_CHECK(ps_tyre_deflection_rate(&P, 0.0, -0.02, 0.0, 0.0) == 0.02 * (1.0 / tau));
    /* the cycle, by explicit Euler at 10 us (tau / 1000) */
    u = 0.02;
    for (i = 0; i < 50000; i++) {
        ps_tyre_long_eval(&P, 0.0, u, 1.0, vx, &o);
        w_in += o.p_absorbed_W * dt;
        u += o.dudt_m_s * dt;
    }
    u_air = u;
    w_air = w_in;
    ps_tyre_long_eval(&P, FZ_REAR, u, -1.0, vx, &o);
    fx_land = o.fx_N;
    w_land = o.energy_J;
    for (i = 0; i < 20000; i++) {
        ps_tyre_long_eval(&P, FZ_REAR, u, -1.0, vx, &o);
        w_in += o.p_absorbed_W * dt;
        u += o.dudt_m_s * dt;
    }
    PS_CHECK(w_air == 0.0);            /* no force in the air */
    PS_CHECK(fabs(u_air) < 1e-12);     /* sprung back: 0.02 m * e^(-0.5 s / 9 ms) */
    PS_CHECK(fabs(fx_land) < 1e-6);    /* touch-down without a kick */
    PS_CHECK(w_land < 1e-12);          /* and without energy from nowhere */
    PS_CHECK(w_in >= -w_land);
    PS_CHECK(w_in > 1.0);              /* the braking slip took energy */
    PS_INFO("airborne 0.5 s, spun 1 m/s over the hub: u %.3g m at touch-down, fx %.3g N and "
            "stored %.3g J there, energy absorbed over the cycle %.2f J", u_air, fx_land,
            w_land, w_in);
}

static void low_speed_threshold_continuity(void)
{
    const double vl = P.v_low_m_s;
    double h = 1e-6;
    double fa = ps_tyre_fx(&P, FZ_REAR, 0.005, 0.3, vl * (1 - 1e-9));
    double fb = ps_tyre_fx(&P, FZ_REAR, 0.005, 0.3, vl * (1 + 1e-9));
    PS_CHECK(ps_tyre_low_speed_weight(&P, 0.0) == 1.0);
    PS_CHECK(ps_tyre_low_speed_weight(&P, vl) == 0.0);
    PS_CHECK(ps_tyre_low_speed_weight(&P, -2 * vl) == 0.0);
    PS_CHECK_NEAR(ps_tyre_low_speed_weight(&P, 0.5 * vl), 0.5, 1e-15);
    PS_CHECK_NEAR(ps_tyre_low_speed_weight(&P, -0.5 * vl), 0.5, 1e-15);
    /* C1 at the threshold: w(V_low - h) = O(h^2) */
    PS_CHECK_LE(ps_tyre_low_speed_weight(&P, vl - h), 3.0 * h * h);
    PS_CHECK_NEAR(fa, fb, 1e-6);
    /* monotone in speed below V_low */
    {
        double v, prev = 2.0;
        int mono = 1;
        for (v = 0.0; v <= vl * 1.2; v += 1e-4) {
            double w = ps_tyre_low_speed_weight(&P, v);
            if (w > prev) mono = 0;
            prev = w;
        }
        PS_CHECK(mono);
    }
    PS_INFO("fx just below / above V_low = %.1f m/s: %.9f / %.9f N", vl, fa, fb);
}

/* Linearised 2x2 right-hand side by central differences; f(y, dy). */
typedef void (*rhs2)(const double *y, double *dy);

static ps_tyre_params MODE_P;
static double MODE_FZ, MODE_MASS;

/* Mode A: wheel held, bike (mass M) on the tyre spring. y = (u, v). */
static void rhs_mode_a(const double *y, double *dy)
{
    double v = y[1];
    dy[0] = ps_tyre_deflection_rate(&MODE_P, MODE_FZ, y[0], -v, v);
    dy[1] = ps_tyre_fx(&MODE_P, MODE_FZ, y[0], -v, v) / MODE_MASS;
}

/* Mode B: bike held at rest, wheel spin (effective mass mu at the tread)
 * against the tyre spring. y = (u, tread speed). */
static void rhs_mode_b(const double *y, double *dy)
{
    dy[0] = ps_tyre_deflection_rate(&MODE_P, MODE_FZ, y[0], y[1], 0.0);
    dy[1] = -ps_tyre_fx(&MODE_P, MODE_FZ, y[0], y[1], 0.0) / MODE_MASS;
}

/* Eigenvalues of the Jacobian at y = 0: re[2], im[2]. */
static void eig2(rhs2 f, double re[2], double im[2])
{
    double J[2][2], h = 1e-8, tr, det, disc;
    int j;
    for (j = 0; j < 2; j++) {
        double yp[2] = {0, 0}, ym[2] = {0, 0}, fp[2], fm[2];
        double hj = (j == 0) ? h * 1e-2 : h; /* u in m is smaller than v */
        yp[j] = hj;
        ym[j] = -hj;
        f(yp, fp);
        f(ym, fm);
        J[0][j] = (fp[0] - fm[0]) / (2 * hj);
        J[1][j] = (fp[1] - fm[1]) / (2 * hj);
    }
    tr = J[0][0] + J[1][1];
    det = J[0][0] * J[1][1] - J[0][1] * J[1][0];
    disc = tr * tr / 4 - det;
    if (disc >= 0) {
        re[0] = tr / 2 + sqrt(disc);
        re[1] = tr / 2 - sqrt(disc);
        im[0] = im[1] = 0.0;
    } else {
        re[0] = re[1] = tr / 2;
        im[0] = sqrt(-disc);
        im[1] = -im[0];
    }
}

static void rk4_step(rhs2 f, double *y, double dt)
{
    double k1[2], k2[2], k3[2], k4[2], t[2];
    int i;
    f(y, k1);
    for (i = 0; i < 2; i++) t[i] = y[i] + 0.5 * dt * k1[i];
    f(t, k2);
    for (i = 0; i < 2; i++) t[i] = y[i] + 0.5 * dt * k2[i];
    f(t, k3);
    for (i = 0; i < 2; i++) t[i] = y[i] + dt * k3[i];
    f(t, k4);
    for (i = 0; i < 2; i++) y[i] += dt / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
}

static void standstill_mode_a_damping(void)
{
    double re[2], im[2], zeta, zeta0, y[2] = {0.0, 0.02}, prev_u = 0.0;
    double ext[4];
    int n_ext = 0, i;
    MODE_P = P;
    MODE_FZ = FZ_REAR;
    MODE_MASS = M_BIKE;
    eig2(rhs_mode_a, re, im);
    zeta = -re[0] / sqrt(re[0] * re[0] + im[0] * im[0]);
    PS_INFO("mode A (wheel held, 90 kg on the rear tyre, F_z 640 N): lambda = %.2f +- %.2fi 1/s, "
            "omega_n = %.2f rad/s, zeta = %.3f (design 0.53)", re[0], im[0],
            sqrt(re[0] * re[0] + im[0] * im[0]), zeta);
    PS_CHECK_NEAR(zeta, 0.177 * P.vlow_damping_s_m, 0.01);
    PS_CHECK_NEAR(sqrt(re[0] * re[0] + im[0] * im[0]), 20.1, 0.1);
    /* without the low-speed damping the standstill mode is undamped */
    MODE_P.vlow_damping_s_m = 0.0;
    eig2(rhs_mode_a, re, im);
    zeta0 = -re[0] / sqrt(re[0] * re[0] + im[0] * im[0]);
    PS_CHECK_LE(fabs(zeta0), 1e-6);
    PS_INFO("mode A without low-speed damping: zeta = %.1e (undamped spring)", zeta0);
    /* nonlinear RK4 at 1 ms from a 2 cm/s push: log decrement of the
     * deflection's first extrema */
    MODE_P = P;
    for (i = 0; i < 3000 && n_ext < 4; i++) {
        double u0 = y[0];
        rk4_step(rhs_mode_a, y, DT);
        if (i > 0 && ((y[0] - u0) * (u0 - prev_u) < 0)) ext[n_ext++] = fabs(u0);
        prev_u = u0;
    }
    PS_CHECK(n_ext >= 2);
    if (n_ext >= 2) {
        double d = log(ext[0] / ext[1]); /* half-period decrement */
        double zs = d / sqrt(M_PI * M_PI + d * d);
        PS_INFO("RK4 at 1 ms: first two deflection extrema %.3e, %.3e m -> zeta = %.3f", ext[0],
                ext[1], zs);
        PS_CHECK_NEAR(zs, zeta, 0.02);
    }
}

static void standstill_mode_b_and_rk4_margin(void)
{
    static const struct {
        const char *name;
        double fz, mu;
    } w[2] = {{"rear", FZ_REAR, MU_REAR}, {"front", FZ_FRONT, MU_FRONT}};
    int k;
    for (k = 0; k < 2; k++) {
        double re[2], im[2], y[2] = {0.0, 0.05}, worst_growth = 0.0;
        int i, sign_changes = 0;
        double prev = 0.0;
        MODE_P = P;
        MODE_FZ = w[k].fz;
        MODE_MASS = w[k].mu;
        eig2(rhs_mode_b, re, im);
        PS_CHECK(im[0] == 0.0); /* over-damped */
        PS_CHECK_LE(fabs(re[1]) * DT, 1.6);
        PS_INFO("mode B %s (wheel spin, mu %.2f kg, F_z %.0f N): lambda = %.1f, %.1f 1/s; "
                "fastest*dt = %.2f (RK4 limit 2.785)", w[k].name, w[k].mu, w[k].fz, re[0], re[1],
                fabs(re[1]) * DT);
        /* RK4 at 1 ms: decays without overshoot, and the mechanical energy
         * 0.5*mu*v^2 + W(u) never grows (the tyre only dissipates) */
        for (i = 0; i < 2000; i++) {
            ps_tyre_long_out o;
            double e0, e1;
            ps_tyre_long_eval(&MODE_P, MODE_FZ, y[0], y[1], 0.0, &o);
            e0 = 0.5 * MODE_MASS * y[1] * y[1] + o.energy_J;
            rk4_step(rhs_mode_b, y, DT);
            ps_tyre_long_eval(&MODE_P, MODE_FZ, y[0], y[1], 0.0, &o);
            e1 = 0.5 * MODE_MASS * y[1] * y[1] + o.energy_J;
            worst_growth = fmax(worst_growth, e1 - e0);
            if (y[0] * prev < 0) sign_changes++;
            prev = y[0];
        }
        PS_CHECK_LE(fabs(y[0]), 1e-9);
        PS_CHECK_LE(sign_changes, 1);
        PS_CHECK_LE(worst_growth, 1e-15);
        /* a constant k_Vlow0 (the rear's 1920 N*s/m) on the front would be
         * near the limit */
        if (k == 1) {
            MODE_P.vlow_damping_s_m = P.vlow_damping_s_m * FZ_REAR / FZ_FRONT;
            eig2(rhs_mode_b, re, im);
            PS_INFO("front with a constant k_Vlow0 = %.0f N*s/m instead: fastest*dt = %.2f",
                    P.vlow_damping_s_m * FZ_REAR, fabs(re[1]) * DT);
            PS_CHECK(fabs(re[1]) * DT > 2.3);
        }
    }
    /* above V_low: only relaxation damping, zeta = V/(2*sigma*omega_n) */
    {
        double V = 2.0, k_x = P.B * P.C * P.D * FZ_REAR / P.sigma_m;
        double wn = sqrt(k_x / MU_REAR);
        PS_INFO("mode B rear above V_low at %.0f m/s: omega_n %.0f rad/s, zeta = %.3f", V, wn,
                V / (2 * P.sigma_m * wn));
    }
}

/* The same modes at the track model's own operating point: its static
 * tyre loads (the initial state's, about 524 / 388 N, where tyre.h's
 * design assumed 640 / 270 N) and its default low-speed damping
 * (tyre_vlow_damping_s_m = 1.5 s/m, half the tyre module's 3.0). */
static void standstill_modes_at_the_models_defaults(void)
{
    static ps_sim sim;
    ps_params p;
    ps_derived d;
    double re[2], im[2], fz[2], zeta, fastest = 0.0;
    const double mu[2] = {MU_REAR, MU_FRONT};
    int k;
    ps_params_default(&p);
    ps_params_derive(&p, &d);
    PS_CHECK_EQ_INT(ps_sim_init(&sim, &p, PS_MODEL_TRACK, DT, PS_RK_RK4), PS_OK);
    fz[0] = ps_sim_outputs(&sim)->tyre_fz_N[0];
    fz[1] = ps_sim_outputs(&sim)->tyre_fz_N[1];
    PS_CHECK_NEAR(fz[0] + fz[1], d.tyre_static_load_N, 1e-6 * fz[0]);
    MODE_P = P;
    MODE_P.B = p.tyre_mf_b;
    MODE_P.C = p.tyre_mf_c;
    MODE_P.D = p.tyre_mf_d;
    MODE_P.sigma_m = p.tyre_relax_m;
    MODE_P.vlow_damping_s_m = p.tyre_vlow_damping_s_m;
    MODE_FZ = fz[0];
    MODE_MASS = M_BIKE;
    eig2(rhs_mode_a, re, im);
    zeta = -re[0] / sqrt(re[0] * re[0] + im[0] * im[0]);
    /* zeta_A = (c/2) sqrt(sigma / (B C D F_z M)) F_z with c = 1.5 s/m */
    PS_CHECK_NEAR(zeta, 0.5 * p.tyre_vlow_damping_s_m *
                            sqrt(fz[0] * p.tyre_relax_m /
                                 (p.tyre_mf_b * p.tyre_mf_c * p.tyre_mf_d * M_BIKE)),
                  1e-3);
    PS_INFO("model defaults: static loads rear %.1f N, front %.1f N; vlow damping %.2f s/m: "
            "mode A omega_n = %.2f rad/s, zeta = %.3f", fz[0], fz[1],
            p.tyre_vlow_damping_s_m, sqrt(re[0] * re[0] + im[0] * im[0]), zeta);
    for (k = 0; k < 2; k++) {
        MODE_FZ = fz[k];
        MODE_MASS = mu[k];
        eig2(rhs_mode_b, re, im);
        PS_CHECK(im[0] == 0.0); /* over-damped */
        fastest = fmax(fastest, fabs(re[1]) * DT);
        PS_INFO("model defaults: mode B %s: lambda = %.1f, %.1f 1/s; fastest*dt = %.2f",
                k == 0 ? "rear" : "front", re[0], re[1], fabs(re[1]) * DT);
    }
    PS_CHECK_LE(fastest, 1.0); /* well inside RK4's 2.785 at 1 ms */
}

/* Reference W(u) by composite Simpson on 200000 panels. */
static double ref_energy(double fz, double u)
{
    const int N = 200000;
    double kap = fabs(u) / P.sigma_m, a = fmin(kap, P.kappa_max), s = 0.0, hh = a / N;
    int i;
    for (i = 0; i <= N; i++) {
        double c = (i == 0 || i == N) ? 1.0 : ((i % 2) ? 4.0 : 2.0);
        s += c * ps_tyre_mf(&P, fz, i * hh);
    }
    s *= hh / 3.0;
    if (kap > P.kappa_max) s += ps_tyre_mf(&P, fz, P.kappa_max) * (kap - P.kappa_max);
    return P.sigma_m * s;
}

static void energy_outputs(void)
{
    static const double kap[] = {1e-4, 0.01, 0.05, 0.158, 0.180, 0.3, 0.7, 1.0, 1.5};
    double worst = 0.0, worst_d = 0.0;
    int i, n, bad = 0, past_peak = 0;
    for (i = 0; i < (int)(sizeof kap / sizeof kap[0]); i++) {
        ps_tyre_long_out o;
        double u = kap[i] * P.sigma_m, ref = ref_energy(FZ_REAR, u), h = 1e-7;
        ps_tyre_long_out op, om;
        ps_tyre_long_eval(&P, FZ_REAR, -u, 0.0, 3.0, &o); /* even in u */
        worst = fmax(worst, fabs(o.energy_J - ref) / ref);
        ps_tyre_long_eval(&P, FZ_REAR, u + h, 0.0, 3.0, &op);
        ps_tyre_long_eval(&P, FZ_REAR, u - h, 0.0, 3.0, &om);
        worst_d = fmax(worst_d, fabs((op.energy_J - om.energy_J) / (2 * h) - ps_tyre_mf(&P, FZ_REAR, kap[i])) /
                                    (P.D * FZ_REAR));
    }
    PS_CHECK_LE(worst, 1e-9);
    PS_CHECK_LE(worst_d, 1e-6);
    PS_INFO("stored energy W(u): max rel. error vs fine Simpson %.1e; dW/du = MF to %.1e of D*F_z; "
            "W at kappa_sl (rear) = %.2f J", worst, worst_d, ref_energy(FZ_REAR, 0.158 * P.sigma_m));
    /* dissipation >= 0 and power split over a random sweep (low speeds
     * over-represented so the damping envelope is exercised) */
    srand(5);
    for (n = 0; n < 200000; n++) {
        ps_tyre_long_out o;
        double fz = urand(0.0, 1500.0), u = urand(-0.35, 0.35), vs = urand(-15.0, 15.0);
        double vx = (n % 2) ? urand(-1.2, 1.2) : urand(-20.0, 20.0);
        ps_tyre_long_eval(&P, fz, u, vs, vx, &o);
        if (o.p_dissipated_W < -1e-9 * (1 + fabs(o.p_absorbed_W))) bad++;
        if (fabs(o.p_absorbed_W - o.fx_N * vs) > 1e-12 * (1 + fabs(o.p_absorbed_W))) bad++;
        if (fabs(o.p_dissipated_W - (o.p_absorbed_W - o.fx_spring_N * o.dudt_m_s)) >
            1e-9 * (1 + fabs(o.p_absorbed_W) + fabs(o.fx_spring_N * o.dudt_m_s)))
            bad++;
        if (fabs(o.fx_N) > P.D * fz * (1 + 1e-12)) bad++;
        if (o.energy_J < 0.0) bad++;
        if (fabs(o.kappa_damped) > 0.181 && fabs(o.kappa) < 0.180 && o.kappa * o.kappa_damped > 0) past_peak++;
    }
    PS_CHECK_EQ_INT(bad, 0);
    PS_CHECK(past_peak > 100);
    PS_INFO("200000 random states: dissipation >= 0, |fx| <= D*F_z everywhere (%d with the "
            "damped slip past the force peak)", past_peak);
    /* below the peak the envelope is exactly MF-Tyre's MF(kappa_d) */
    {
        ps_tyre_long_out o;
        ps_tyre_long_eval(&P, FZ_REAR, 0.01, 0.02, 0.1, &o);
        PS_CHECK_NEAR(o.fx_N, ps_tyre_mf(&P, FZ_REAR, o.kappa_damped), 1e-12);
        PS_CHECK_NEAR(o.kappa_damped,
                      0.01 / P.sigma_m + ps_tyre_low_speed_weight(&P, 0.1) *
                                             P.vlow_damping_s_m / (P.B * P.C * P.D) * 0.02,
                      1e-15);
    }
    /* past the peak the damping cannot reduce the force in its direction */
    {
        double f0 = ps_tyre_mf(&P, FZ_REAR, 0.5);
        double f = ps_tyre_fx(&P, FZ_REAR, 0.5 * P.sigma_m, 0.3, 0.0);
        PS_CHECK(f >= f0);
        PS_CHECK(ps_tyre_mf(&P, FZ_REAR, 0.5 + 3.0 / 17.1 * 0.3) < f0); /* raw MF-Tyre would */
    }
}

static void finite_for_extreme_inputs(void)
{
    static const double ext[] = {0.0, -0.0, 1e-300, -1e-300, 1e-3, -1e-3, 0.5, -0.5, 1.0, -1.0,
                                 1e3, -1e3, 1e100, -1e100, 1e300, -1e300, 1.7e308, -1.7e308};
    const int n = (int)(sizeof ext / sizeof ext[0]);
    int a, b, c, d, bad = 0, count = 0;
    for (a = 0; a < n; a++)
        for (b = 0; b < n; b++) {
            ps_tyre_vertical_out v;
            ps_tyre_vertical_eval(&P, ext[a], ext[b], &v);
            if (!isfinite(v.fz_N) || !isfinite(v.energy_J) || !isfinite(v.p_dissipated_W)) bad++;
            if (!isfinite(ps_tyre_mf(&P, ext[a], ext[b]))) bad++;
            for (c = 0; c < n; c++)
                for (d = 0; d < n; d++) {
                    double fz = fabs(ext[a]) > 1e6 ? 1e6 : fabs(ext[a]);
                    double fx = ps_tyre_fx(&P, ext[a], ext[b], ext[c], ext[d]);
                    double du = ps_tyre_deflection_rate(&P, ext[a], ext[b], ext[c], ext[d]);
                    count++;
                    if (isnan(fx) || !isfinite(fx) || isnan(du)) bad++;
                    /* du/dt is finite whenever its true value is representable */
                    if (fabs(ext[b]) <= 1e3 && fabs(ext[c]) <= 1e100 && fabs(ext[d]) <= 1e100 && !isfinite(du))
                        bad++;
                    if (fabs(fx) > P.D * fz * (1 + 1e-12) + 1e-300 && ext[a] <= 1e6) bad++;
                }
        }
    PS_CHECK_EQ_INT(bad, 0);
    PS_INFO("%d extreme-input evaluations: fx finite and bounded, du/dt never NaN", count);
    {
        ps_tyre_long_out o;
        ps_tyre_long_eval(&P, 1e6, 1e300, 1e300, 1e300, &o);
        PS_CHECK(!isnan(o.p_dissipated_W) && !isnan(o.energy_J) && isfinite(o.fx_N));
        PS_CHECK(isnan(ps_tyre_fx(&P, NAN, 0.0, 0.0, 0.0)));
        PS_CHECK(isnan(ps_tyre_normal_force(&P, NAN, 0.0)));
        PS_CHECK(isnan(ps_tyre_deflection_rate(&P, NAN, 0.01, 1.0, 1.0)));
    }
}

/* NaN in gives NaN out (tyre.h): a NaN speed or deflection came back as
 * a plausible force (251 N) or rate. */
static void nan_in_nan_out(void)
{
    ps_tyre_long_out o;
    PS_CHECK(isnan(ps_tyre_fx(&P, 500.0, 0.01, 0.1, NAN)));
    PS_CHECK(isnan(ps_tyre_fx(&P, 500.0, 0.01, NAN, 5.0)));
    PS_CHECK(isnan(ps_tyre_fx(&P, 500.0, NAN, 0.1, 5.0)));
    PS_CHECK(isnan(ps_tyre_deflection_rate(&P, 500.0, NAN, 1.0, 0.0)));
    PS_CHECK(isnan(ps_tyre_deflection_rate(&P, 500.0, 0.0, 1.0, NAN)));
    PS_CHECK(isnan(ps_tyre_deflection_rate(&P, 0.0, 0.01, NAN, 1.0))); /* in the air too */
    ps_tyre_long_eval(&P, 500.0, 0.01, NAN, 5.0, &o);
    PS_CHECK(isnan(o.fx_N) && isnan(o.dudt_m_s));
    PS_CHECK(isfinite(ps_tyre_fx(&P, 500.0, 0.01, 0.1, 5.0)));
}

int main(void)
{
    PS_RUN(defaults_and_check);
    PS_RUN(vertical_contact);
    PS_RUN(magic_formula_shape);
    PS_RUN(transient_slip_basics);
    PS_RUN(wind_up_limit);
    PS_RUN(airborne_slip_relaxes);
    PS_RUN(low_speed_threshold_continuity);
    PS_RUN(standstill_mode_a_damping);
    PS_RUN(standstill_mode_b_and_rk4_margin);
    PS_RUN(standstill_modes_at_the_models_defaults);
    PS_RUN(energy_outputs);
    PS_RUN(finite_for_extreme_inputs);
    PS_RUN(nan_in_nan_out);
    return ps_test_summary("tyre");
}
