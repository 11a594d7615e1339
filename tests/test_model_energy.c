/* test_model_energy.c - energy conservation and the energy balance.
 *
 *  - free fall of the legs for 10 s with muscles, passive moments, losses
 *    and tyre friction off (ergometer, track): E stays E0 up to RK4
 *    truncation; the 4th-order convergence of the error is shown over a
 *    window without tyre contact transitions (a wheel leaving the ground is
 *    a kink in the tyre force, which lowers the local order of any
 *    fixed-step method: the track run reports how often it happens);
 *  - everything on, 6-s starts with the built-in excitation: the balance
 *    E - E0 - W_in + W_loss closes to truncation level, losses >= 0;
 *  - the track's road losses, off by default (air drag, rolling resistance,
 *    the wheel bearings), on one at a time and all together: the balance
 *    still closes, and each loss the model books matches a quadrature of
 *    its textbook formula over the run's outputs (an independent
 *    derivation: only the speed and the tyre loads are taken from it). */
#include <math.h>
#include <stdlib.h>

#include "pedalsim/error.h"
#include "pedalsim/excitation.h"
#include "pedalsim/sim.h"
#include "ps_test.h"

static ps_sim sim;

typedef struct {
    double de_end, de_max, ke_max, res_max;
    long contact_changes;
    int ok;
} run_stats;

static void quiet_params(ps_params *p)
{
    ps_params_default(p);
    p->muscles_enable = 0.0;
    p->passive_enable = 0.0;
    p->losses_enable = 0.0;
    p->tyre_friction_enable = 0.0;
}

static run_stats run(const ps_params *p, ps_model_kind kind, double dt, double t_end, int excite)
{
    run_stats r = {0.0, 0.0, 0.0, 0.0, 0, 1};
    ps_inputs in = {{0.0}, {0.0}, 0.0};
    ps_outputs o;
    const long n = lround(t_end / dt);
    double e0, pe0;
    int touch[2] = {1, 1};
    long i;
    if (ps_sim_init(&sim, p, kind, dt, PS_RK_RK4) != PS_OK) {
        r.ok = 0;
        return r;
    }
    e0 = sim.out.energy_J;
    pe0 = e0; /* starts at rest: E0 is all potential */
    o = sim.out;
    for (i = 0; i < n; i++) {
        int w;
        if (excite) {
            ps_excitation_builtin(p, o.crank_angle_rad, in.u);
        }
        if (ps_sim_step(&sim, &in, &o) != PS_OK) {
            r.ok = 0;
            return r;
        }
        if (fabs(o.energy_J - e0) > r.de_max) {
            r.de_max = fabs(o.energy_J - e0);
        }
        if (fabs(o.energy_residual_J) > r.res_max) {
            r.res_max = fabs(o.energy_residual_J);
        }
        for (w = 0; w < 2; w++) {
            const int t = o.tyre_fz_N[w] > 0.0;
            if (kind == PS_MODEL_TRACK && t != touch[w]) {
                r.contact_changes++;
                touch[w] = t;
            }
        }
        if (pe0 - o.energy_J > r.ke_max) {
            r.ke_max = pe0 - o.energy_J; /* not used for conservative runs */
        }
        PS_CHECK(o.loss_drive_J >= 0.0 && o.loss_friction_J >= 0.0 && o.loss_brake_J >= 0.0);
    }
    r.de_end = o.energy_J - e0;
    return r;
}

static void free_fall_ergometer(void)
{
    ps_params p;
    run_stats a, b, c, d;
    quiet_params(&p);
    a = run(&p, PS_MODEL_ERGOMETER, 1e-3, 10.0, 0);
    PS_CHECK(a.ok);
    PS_INFO("ergometer 10 s free fall, dt 1 ms: |E - E0| max %.3e J, end %.3e J (E0 = %.3f J)",
            a.de_max, a.de_end, sim.energy0_J);
    PS_CHECK_LE(a.de_max, 3e-2);
    /* convergence of the largest error over the first 3 s (before the
     * free legs' motion turns chaotic) */
    b = run(&p, PS_MODEL_ERGOMETER, 1e-3, 3.0, 0);
    c = run(&p, PS_MODEL_ERGOMETER, 5e-4, 3.0, 0);
    d = run(&p, PS_MODEL_ERGOMETER, 2.5e-4, 3.0, 0);
    PS_INFO("ergometer 3 s: max |E - E0| %.3e / %.3e / %.3e J at 1 / 0.5 / 0.25 ms, ratios %.1f "
            "%.1f",
            b.de_max, c.de_max, d.de_max, b.de_max / c.de_max, c.de_max / d.de_max);
    PS_CHECK(b.de_max / c.de_max > 10.0 && c.de_max / d.de_max > 10.0);
    PS_CHECK_LE(b.de_max, 2e-4);
}

static void free_fall_track(void)
{
    ps_params p;
    run_stats a, b, c, d;
    quiet_params(&p);
    a = run(&p, PS_MODEL_TRACK, 1e-3, 10.0, 0);
    PS_CHECK(a.ok);
    PS_INFO("track 10 s free fall, dt 1 ms: |E - E0| max %.3e J, end %.3e J (E0 = %.3f J), "
            "%ld tyre contact transitions",
            a.de_max, a.de_end, sim.energy0_J, a.contact_changes);
    PS_CHECK_LE(a.de_max, 0.1);
    /* before the first lift-off (~0.35 s) the error converges with order 4 */
    b = run(&p, PS_MODEL_TRACK, 1e-3, 0.3, 0);
    c = run(&p, PS_MODEL_TRACK, 5e-4, 0.3, 0);
    d = run(&p, PS_MODEL_TRACK, 2.5e-4, 0.3, 0);
    PS_CHECK_EQ_INT(b.contact_changes, 0);
    PS_INFO("track 0.3 s: |E - E0| %.3e / %.3e / %.3e J at 1 / 0.5 / 0.25 ms, ratios %.1f %.1f",
            fabs(b.de_end), fabs(c.de_end), fabs(d.de_end), fabs(b.de_end / c.de_end),
            fabs(c.de_end / d.de_end));
    PS_CHECK(fabs(b.de_end / c.de_end) > 10.0 && fabs(c.de_end / d.de_end) > 10.0);
    PS_CHECK_LE(fabs(b.de_end), 1e-6);
}

static void balance_everything_on(void)
{
    ps_params p;
    int k;
    ps_params_default(&p);
    for (k = 0; k < 3; k++) {
        const ps_model_kind kind =
            k == 0 ? PS_MODEL_ERGOMETER : (k == 1 ? PS_MODEL_TRACK : PS_MODEL_TRAINER);
        const run_stats a = run(&p, kind, 1e-3, 6.0, 1);
        const ps_outputs *o = ps_sim_outputs(&sim);
        PS_CHECK(a.ok);
        PS_INFO("%s 6 s, everything on: W_in %.3f J, losses %.3f J (drive %.3f, tyre %.3f, "
                "friction %.3f), E - E0 %.3f J, max |residual| %.3e J (%.2e of W_in), "
                "constraint work %.3e J",
                k == 0 ? "ergometer" : (k == 1 ? "track" : "trainer"), o->work_in_J,
                o->work_loss_J, o->loss_drive_J, o->loss_tyre_J, o->loss_friction_J,
                o->energy_J - sim.energy0_J, a.res_max, a.res_max / o->work_in_J,
                o->work_constraint_J);
        PS_CHECK(o->work_in_J > 100.0);
        PS_CHECK(o->work_loss_J > 0.0);
        PS_CHECK_LE(a.res_max, 3e-6 * o->work_in_J);
    }
}

/* One loss's energy from the outputs: rectangle rule over the steps
 * (the step's mean of the end values before and after). */
static double road_loss_quadrature(int which, const ps_params *p, double v0, double v1,
                                   const double fz0[2], const double fz1[2], double dt)
{
    const double v = 0.5 * (v0 + v1);
    if (which == 0) { /* drag: P = rho/2 CdA v^3 */
        return 0.5 * p->air_density_kg_m3 * p->drag_cda_m2 * v * v * fabs(v) * dt;
    }
    if (which == 1) { /* rolling: P = Crr (Fz_rear + Fz_front) v */
        return p->rolling_crr * 0.5 * (fz0[0] + fz0[1] + fz1[0] + fz1[1]) * fabs(v) * dt;
    }
    /* Dahn et al.: P = v (91 + 8.7 v) 1e-3 W, both wheels */
    return fabs(v) * (91.0 + 8.7 * fabs(v)) * 1e-3 * dt;
}

static void road_losses(void)
{
    static const char *const name[4] = {"air drag", "rolling resistance", "wheel bearings",
                                        "all three"};
    int which;
    for (which = 0; which < 4; which++) {
        ps_params p;
        ps_inputs in = {{0.0}, {0.0}, 0.0};
        ps_outputs o, prev;
        const double dt = 1e-3;
        const long n = lround(6.0 / dt);
        double quad = 0.0, res_max = 0.0;
        long i;
        int k;
        ps_params_default(&p);
        if (which == 0 || which == 3) {
            p.drag_cda_m2 = 0.25; /* a seated track sprinter, 0.2-0.3 m^2 */
        }
        if (which == 1 || which == 3) {
            p.rolling_crr = 0.004; /* a track tyre on wood */
        }
        if (which == 2 || which == 3) {
            p.bearing_loss_enable = 1.0;
        }
        PS_CHECK_EQ_INT(ps_sim_init(&sim, &p, PS_MODEL_TRACK, dt, PS_RK_RK4), PS_OK);
        o = sim.out;
        for (i = 0; i < n; i++) {
            prev = o;
            ps_excitation_builtin(&p, o.crank_angle_rad, in.u);
            if (ps_sim_step(&sim, &in, &o) != PS_OK) {
                PS_CHECK(0);
                break;
            }
            for (k = 0; k < 3; k++) {
                if (k == which || which == 3) {
                    quad += road_loss_quadrature(k, &p, prev.speed_m_s, o.speed_m_s,
                                                 prev.tyre_fz_N, o.tyre_fz_N, dt);
                }
            }
            if (fabs(o.energy_residual_J) > res_max) {
                res_max = fabs(o.energy_residual_J);
            }
        }
        PS_INFO("track 6 s, %s: %.3f J booked as friction (the formula over the outputs %.3f J, "
                "%+.2f %%), %.2f m, max |residual| %.3e J of W_in %.1f J",
                name[which], o.loss_friction_J, quad, 100.0 * (o.loss_friction_J / quad - 1.0),
                o.distance_m, res_max, o.work_in_J);
        PS_CHECK_LE(res_max, 3e-6 * o.work_in_J);
        PS_CHECK(o.loss_friction_J > 1.0);
        /* the formulas take the bike's speed: the model's drag acts at the
         * chassis's centre of mass (its velocity has a pitch-rate part),
         * rolling resistance and the bearings at the wheels' spin (with the
         * tyres' slip): within 1.5 % (0.03 %, 0.6 %, 0.6 % measured) */
        PS_CHECK_LE(fabs(o.loss_friction_J / quad - 1.0), 0.015);
    }
}

/* The balance residual of steady pedalling (ergometer, excitation, 30 N*m
 * brake, ~160 rpm) is integration error: 4th order in dt. */
static void residual_converges(void)
{
    ps_params p;
    double res[3];
    int k;
    ps_params_default(&p);
    for (k = 0; k < 3; k++) {
        const double dt = 2e-3 / (double)(1 << k);
        const long n = lround(20.0 / dt);
        ps_inputs in = {{0.0}, {0.0}, 30.0};
        ps_outputs o;
        long i;
        PS_CHECK_EQ_INT(ps_sim_init(&sim, &p, PS_MODEL_ERGOMETER, dt, PS_RK_RK4), PS_OK);
        o = sim.out;
        for (i = 0; i < n; i++) {
            ps_excitation_builtin(&p, o.crank_angle_rad, in.u);
            PS_CHECK_EQ_INT(ps_sim_step(&sim, &in, &o), PS_OK);
        }
        res[k] = fabs(o.energy_residual_J);
        if (k == 1) {
            PS_INFO("20 s at dt 1 ms: residual %.3e J of W_in %.4e J, cadence %.1f rpm", res[k],
                    o.work_in_J, o.cadence_rpm);
        }
    }
    PS_INFO("residual %.3e / %.3e / %.3e J at dt 2 / 1 / 0.5 ms, ratios %.1f %.1f", res[0], res[1],
            res[2], res[0] / res[1], res[1] / res[2]);
    PS_CHECK(res[0] / res[1] > 10.0 && res[1] / res[2] > 10.0);
}

int main(void)
{
    PS_RUN(free_fall_ergometer);
    PS_RUN(free_fall_track);
    PS_RUN(balance_everything_on);
    PS_RUN(road_losses);
    PS_RUN(residual_converges);
    return ps_test_summary("model_energy");
}
