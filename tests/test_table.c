/*
 * test_table.c - the core table API (pedalsim/table.h): the time table,
 * the crank-angle x cadence map (fill rule, lookup), the replay player and
 * the parameter hash.
 */
#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "pedalsim/error.h"
#include "pedalsim/rider.h"
#include "pedalsim/table.h"
#include "ps_test.h"

#define PI 3.14159265358979323846

static void time_table(void)
{
    uint16_t q[3 * PS_N_GEN];
    ps_table t;
    double u[PS_N_GEN];
    int g;
    for (g = 0; g < 3 * PS_N_GEN; g++) {
        q[g] = (uint16_t)(g * 900);
    }
    memset(&t, 0, sizeof t);
    t.model = PS_MODEL_TRACK;
    t.dt_s = 1e-3;
    t.rk_method = PS_RK_RK4;
    t.n_steps = 3;
    t.u_q = q;
    PS_CHECK_EQ_INT(ps_table_check(&t), PS_OK);
    PS_CHECK_EQ_INT(ps_table_u(&t, 1, u), PS_OK);
    PS_CHECK(u[0] == 12.0 * 900.0 / 32768.0);
    PS_CHECK(u[11] == 23.0 * 900.0 / 32768.0);
    PS_CHECK_EQ_INT(ps_table_u(&t, 3, u), PS_ERR_RANGE);
    PS_CHECK_EQ_INT(ps_table_u(NULL, 0, u), PS_ERR_ARG);
    q[5] = 32769;
    PS_CHECK_EQ_INT(ps_table_check(&t), PS_ERR_RANGE);
    q[5] = 32768;
    t.dt_s = 0.5;
    PS_CHECK_EQ_INT(ps_table_check(&t), PS_ERR_RANGE);
    t.dt_s = NAN;
    PS_CHECK_EQ_INT(ps_table_check(&t), PS_ERR_NONFINITE);
    t.dt_s = 1e-3;
    t.n_steps = 0;
    PS_CHECK_EQ_INT(ps_table_check(&t), PS_ERR_RANGE);
    t.n_steps = 3;
    t.rk_method = 99;
    PS_CHECK_EQ_INT(ps_table_check(&t), PS_ERR_RANGE);
}

/* A synthetic start-up: crank angle theta(t) = 0.5 a t^2 from 0 (cadence
 * rising linearly), u of generator g = a known function of the crank angle
 * and cadence, so the map can be checked against it. */
#define N_STEPS 20000
static double crank[N_STEPS + 1], cad[N_STEPS + 1];
static uint16_t uq[N_STEPS * PS_N_GEN];

static double pattern(int g, double theta, double cadence)
{
    /* periodic in theta, linear in cadence: bilinear interpolation of the
     * map reproduces it up to the grid's curvature error */
    const double s = 0.5 + 0.4 * sin(theta + 0.3 * g);
    return s * (0.5 + cadence / 400.0);
}

static void make_trajectory(void)
{
    const double dt = 1e-3, alpha = 2.0; /* rad/s^2: 20 s -> 40 rad/s = 382 rpm */
    uint32_t k;
    int g;
    for (k = 0; k <= N_STEPS; k++) {
        const double t = (double)k * dt;
        crank[k] = 0.5 * alpha * t * t;
        cad[k] = alpha * t * 60.0 / (2.0 * PI);
    }
    for (k = 0; k < N_STEPS; k++) {
        for (g = 0; g < PS_N_GEN; g++) {
            uq[k * PS_N_GEN + (uint32_t)g] =
                (uint16_t)floor(pattern(g, crank[k], cad[k]) * 32768.0 + 0.5);
        }
    }
}

static void map_fill_and_lookup(void)
{
    static uint16_t out[40 * 72 * PS_N_GEN];
    ps_table_map m;
    double u[PS_N_GEN], err = 0.0, err_lo = 0.0, err_hi = 0.0;
    int rc, g, i;
    make_trajectory();
    m.n_angle = 72;
    m.n_cadence = 40; /* 0 .. 195 rpm: inside the 0 .. 382 rpm trajectory */
    m.cadence_step_rpm = 5.0;
    m.u_q = out;
    rc = ps_table_map_build(&m, crank, cad, uq, N_STEPS, out);
    PS_CHECK_EQ_INT(rc, PS_OK);
    PS_CHECK_EQ_INT(ps_table_map_check(&m), PS_OK);
    /* a grid node: the value of the pattern there, up to the step's own
     * resolution (the crossing takes the step's u) */
    for (i = 0; i < 200; i++) {
        /* the first pass over angle th is at cadence sqrt(2 alpha th): below
         * it (and one row above) the map holds the first pass's values */
        const double th = 0.1 * i, c = 3.0 + 0.9 * i;
        const double th0 = th - 2.0 * PI * floor(th / (2.0 * PI));
        if (c < sqrt(4.0 * th0) * 60.0 / (2.0 * PI) + 5.0) {
            continue;
        }
        ps_table_map_u(&m, th, c, u);
        for (g = 0; g < PS_N_GEN; g++) {
            err = fmax(err, fabs(u[g] - pattern(g, th, c)));
        }
    }
    PS_INFO("max |map - pattern| inside the trajectory's cadence range: %.2e", err);
    /* below the first pass: the first pass's value (angle 3 rad, first
     * crossed at sqrt(12) rad/s = 33.1 rpm) */
    {
        double a[PS_N_GEN];
        double e2 = 0.0;
        ps_table_map_u(&m, 3.0, 10.0, a);
        for (g = 0; g < PS_N_GEN; g++) {
            e2 = fmax(e2, fabs(a[g] - pattern(g, 3.0, sqrt(12.0) * 60.0 / (2.0 * PI))));
        }
        PS_INFO("below the first pass: max |map - first-pass pattern| %.2e", e2);
        PS_CHECK_LE(e2, 1e-3);
    }
    PS_CHECK_LE(err, 1e-3); /* 5-degree grid: 0.4 * (5 deg)^2 / 8 = 3.8e-4 */
    /* periodic in the angle */
    {
        double a[PS_N_GEN], b[PS_N_GEN];
        ps_table_map_u(&m, 1.0, 50.0, a);
        ps_table_map_u(&m, 1.0 + 6.0 * PI, 50.0, b);
        for (g = 0; g < PS_N_GEN; g++) {
            err_lo = fmax(err_lo, fabs(a[g] - b[g]));
        }
        ps_table_map_u(&m, -1.0, 50.0, a);
        ps_table_map_u(&m, 2.0 * PI - 1.0, 50.0, b);
        for (g = 0; g < PS_N_GEN; g++) {
            err_hi = fmax(err_hi, fabs(a[g] - b[g]));
        }
        PS_CHECK_LE(err_lo, 1e-12);
        PS_CHECK_LE(err_hi, 1e-12);
    }
    /* cadence clamped at the top row and at 0; NaN reads as 0 */
    {
        double a[PS_N_GEN], b[PS_N_GEN], c[PS_N_GEN];
        int same = 1;
        ps_table_map_u(&m, 2.0, 195.0, a);
        ps_table_map_u(&m, 2.0, 1000.0, b);
        for (g = 0; g < PS_N_GEN; g++) {
            same = same && a[g] == b[g];
        }
        ps_table_map_u(&m, 2.0, 0.0, a);
        ps_table_map_u(&m, 2.0, -50.0, b);
        ps_table_map_u(&m, 2.0, NAN, c);
        for (g = 0; g < PS_N_GEN; g++) {
            same = same && a[g] == b[g] && a[g] == c[g];
        }
        PS_CHECK(same);
    }
}

static void map_fill_outside_trajectory(void)
{
    /* only the first 3 s: cadence 0 .. 57 rpm; rows above hold the fastest
     * revolution's pattern (the highest-cadence crossing) */
    static uint16_t out[40 * 72 * PS_N_GEN];
    ps_table_map m;
    double hi[PS_N_GEN], top[PS_N_GEN], lo[PS_N_GEN];
    int rc, g, same = 1, ok_lo = 1;
    make_trajectory();
    m.n_angle = 72;
    m.n_cadence = 40;
    m.cadence_step_rpm = 5.0;
    m.u_q = out;
    rc = ps_table_map_build(&m, crank, cad, uq, 3000, out);
    PS_CHECK_EQ_INT(rc, PS_OK);
    ps_table_map_u(&m, 0.0, 100.0, hi);
    ps_table_map_u(&m, 0.0, 190.0, top);
    for (g = 0; g < PS_N_GEN; g++) {
        same = same && hi[g] == top[g];
    }
    PS_CHECK(same);
    /* the value held above is the last crossing of angle 0 (k where crank
     * passes 2 pi m last): cadence ~ the trajectory's top, pattern there */
    ps_table_map_u(&m, 0.0, 0.0, lo);
    for (g = 0; g < PS_N_GEN; g++) {
        /* angle 0 is first crossed at t = 0 (cadence 0) */
        ok_lo = ok_lo && fabs(lo[g] - pattern(g, 0.0, 0.0)) < 1e-4;
    }
    PS_CHECK(ok_lo);
}

static void map_errors(void)
{
    static uint16_t out[4 * 72 * PS_N_GEN];
    ps_table_map m;
    make_trajectory();
    m.n_angle = 72;
    m.n_cadence = 4;
    m.cadence_step_rpm = 5.0;
    m.u_q = out;
    /* 100 steps: the crank moves 0.01 rad, most columns never crossed */
    PS_CHECK_EQ_INT(ps_table_map_build(&m, crank, cad, uq, 100, out), PS_ERR_RANGE);
    m.n_angle = 1;
    PS_CHECK_EQ_INT(ps_table_map_build(&m, crank, cad, uq, N_STEPS, out), PS_ERR_RANGE);
    m.n_angle = 72;
    m.cadence_step_rpm = 0.0;
    PS_CHECK_EQ_INT(ps_table_map_build(&m, crank, cad, uq, N_STEPS, out), PS_ERR_RANGE);
    m.cadence_step_rpm = 5.0;
    PS_CHECK_EQ_INT(ps_table_map_build(&m, NULL, cad, uq, N_STEPS, out), PS_ERR_ARG);
    crank[7] = NAN;
    PS_CHECK_EQ_INT(ps_table_map_build(&m, crank, cad, uq, N_STEPS, out), PS_ERR_NONFINITE);
    /* a huge angle (m + 1 == m in the crossing search) and a step of more
     * than one revolution: refused at once instead of looping */
    crank[7] = 1e300;
    PS_CHECK_EQ_INT(ps_table_map_build(&m, crank, cad, uq, N_STEPS, out), PS_ERR_RANGE);
    make_trajectory();
    crank[7] = crank[6] + 6.3;
    PS_CHECK_EQ_INT(ps_table_map_build(&m, crank, cad, uq, N_STEPS, out), PS_ERR_RANGE);
    make_trajectory();
}

/* Finite cadences near +-DBL_MAX made the interpolated cadences infinite
 * and the cell weight inf / inf (NaN, converted to uint16_t): PS_OK with a
 * wrong map. Now refused; cadences at the documented bound give exact
 * cells. */
static void map_refuses_huge_cadences(void)
{
    static uint16_t out[2 * 2 * PS_N_GEN];
    static double cr[9], cd[9];
    static uint16_t u[8 * PS_N_GEN];
    ps_table_map m = {2, 2, 1.0, NULL};
    int k, all = 1;
    for (k = 0; k < 8 * PS_N_GEN; k++) {
        u[k] = 1000;
    }
    for (k = 0; k <= 8; k++) {
        cr[k] = 2.0 * k;
        cd[k] = (k % 2) ? -1.7e308 : 1.7e308;
    }
    PS_CHECK_EQ_INT(ps_table_map_build(&m, cr, cd, u, 8, out), PS_ERR_RANGE);
    for (k = 0; k <= 8; k++) {
        cd[k] = (k % 2) ? -PS_TABLE_MAX_TRAJ_RPM : PS_TABLE_MAX_TRAJ_RPM;
    }
    cd[5] = 1.0000001 * PS_TABLE_MAX_TRAJ_RPM;
    PS_CHECK_EQ_INT(ps_table_map_build(&m, cr, cd, u, 8, out), PS_ERR_RANGE);
    cd[5] = -PS_TABLE_MAX_TRAJ_RPM;
    memset(out, 0xFF, sizeof out);
    PS_CHECK_EQ_INT(ps_table_map_build(&m, cr, cd, u, 8, out), PS_OK);
    for (k = 0; k < 2 * 2 * PS_N_GEN; k++) {
        all = all && out[k] == 1000;
    }
    PS_CHECK(all);
}

/* Any finite angle is taken mod 2 pi (exactly beyond PS_TABLE_MAX_CRANK_RAD,
 * where crank - 2 pi floor(crank / 2 pi) was ~1e10 for 6.2e25 and its
 * uint32_t conversion undefined); non-finite angles read as column 0. */
static void map_lookup_any_angle(void)
{
    static uint16_t out[4 * 72 * PS_N_GEN];
    const double big[] = {6.2097244310190562e25, -6.2097244310190562e25, 1.0000001e9, 4e18,
                          9e99, 1.7e308, -1.7e308, DBL_MAX, -DBL_MAX, 0x1p60};
    const double bad[] = {INFINITY, -INFINITY, NAN};
    ps_table_map m;
    ps_table_player pl;
    ps_outputs now;
    double u[PS_N_GEN], v[PS_N_GEN], w[PS_N_GEN];
    size_t c;
    int g, same = 1;
    make_trajectory();
    m.n_angle = 72;
    m.n_cadence = 4;
    m.cadence_step_rpm = 5.0;
    m.u_q = out;
    PS_CHECK_EQ_INT(ps_table_map_build(&m, crank, cad, uq, N_STEPS, out), PS_OK);
    pl.time = NULL;
    pl.map = &m;
    memset(&now, 0, sizeof now);
    now.cadence_rpm = 7.0;
    for (c = 0; c < sizeof big / sizeof big[0]; c++) {
        double r = fmod(big[c], 6.28318530717958647692);
        if (r < 0.0) {
            r += 6.28318530717958647692;
        }
        ps_table_map_u(&m, big[c], 7.0, u);
        ps_table_map_u(&m, r, 7.0, v);
        now.crank_angle_rad = big[c];
        PS_CHECK_EQ_INT(ps_table_player_u(&pl, &now, w), PS_OK);
        for (g = 0; g < PS_N_GEN; g++) {
            same = same && u[g] == v[g] && w[g] == v[g];
        }
        ps_rider_pattern_map(&m, big[c], 7.0, w);
        for (g = 0; g < PS_N_GEN; g++) {
            same = same && w[g] == v[g];
        }
    }
    PS_CHECK(same);
    ps_table_map_u(&m, 0.0, 7.0, v);
    for (c = 0; c < sizeof bad / sizeof bad[0]; c++) {
        ps_table_map_u(&m, bad[c], 7.0, u);
        for (g = 0; g < PS_N_GEN; g++) {
            same = same && u[g] == v[g];
        }
    }
    PS_CHECK(same);
    PS_INFO("%zu huge angles looked up as their exact residue, %zu non-finite as 0",
            sizeof big / sizeof big[0], sizeof bad / sizeof bad[0]);
}

static void player(void)
{
    static uint16_t out[4 * 72 * PS_N_GEN];
    uint16_t q[2 * PS_N_GEN];
    ps_table t;
    ps_table_map m;
    ps_table_player pl;
    ps_outputs now;
    double u[PS_N_GEN], v[PS_N_GEN];
    int g, same = 1;
    make_trajectory();
    for (g = 0; g < 2 * PS_N_GEN; g++) {
        q[g] = 16384;
    }
    memset(&t, 0, sizeof t);
    t.model = PS_MODEL_ERGOMETER;
    t.dt_s = 1e-3;
    t.rk_method = PS_RK_RK4;
    t.n_steps = 2;
    t.u_q = q;
    m.n_angle = 72;
    m.n_cadence = 4;
    m.cadence_step_rpm = 5.0;
    m.u_q = out;
    PS_CHECK_EQ_INT(ps_table_map_build(&m, crank, cad, uq, N_STEPS, out), PS_OK);
    memset(&now, 0, sizeof now);
    pl.time = &t;
    pl.map = NULL;
    now.step = 1;
    PS_CHECK_EQ_INT(ps_table_player_u(&pl, &now, u), PS_OK);
    PS_CHECK(u[3] == 0.5);
    now.step = 2;
    PS_CHECK_EQ_INT(ps_table_player_u(&pl, &now, u), PS_ERR_RANGE);
    pl.map = &m;
    now.crank_angle_rad = 1.0;
    now.cadence_rpm = 7.0;
    PS_CHECK_EQ_INT(ps_table_player_u(&pl, &now, u), PS_OK);
    ps_table_map_u(&m, 1.0, 7.0, v);
    for (g = 0; g < PS_N_GEN; g++) {
        same = same && u[g] == v[g];
    }
    PS_CHECK(same);
}

static void params_hash(void)
{
    ps_params p, q;
    uint64_t h0, h1;
    ps_params_default(&p);
    q = p;
    h0 = ps_table_params_hash(&p);
    PS_CHECK(h0 == ps_table_params_hash(&q));
    q.rider_mass_kg += 1e-9;
    h1 = ps_table_params_hash(&q);
    PS_CHECK(h1 != h0);
    q = p;
    q.init_cadence_rpm = -0.0; /* -0 and +0 alike */
    p.init_cadence_rpm = 0.0;
    PS_CHECK(ps_table_params_hash(&p) == ps_table_params_hash(&q));
    PS_INFO("hash of the default parameters: 0x%016llx", (unsigned long long)h0);
}

/* The build embeds tables (and their maps) for the track and the ergometer
 * (results/track.csv, results/ergometer.csv); the trainer has none. */
static void builtin_tables(void)
{
    int m;
    for (m = 0; m < 3; m++) {
        const ps_table *t = ps_table_builtin((ps_model_kind)m);
        const ps_table_map *mp = ps_table_builtin_map((ps_model_kind)m);
        const int embedded = m == PS_MODEL_TRACK || m == PS_MODEL_ERGOMETER;
        PS_CHECK_EQ_INT(t != NULL, embedded);
        PS_CHECK_EQ_INT(mp != NULL, embedded);
        if (t != NULL) {
            PS_CHECK_EQ_INT(ps_table_check(t), PS_OK);
            PS_CHECK(t->model == (ps_model_kind)m);
            PS_INFO("built-in %d: %u steps, dt %g s, distance %.6f m", m, t->n_steps, t->dt_s,
                    t->distance_m);
        }
        if (mp != NULL) {
            PS_CHECK_EQ_INT(ps_table_map_check(mp), PS_OK);
        }
    }
    PS_CHECK(ps_table_builtin((ps_model_kind)7) == NULL);
}

/* n_steps beyond PS_TABLE_MAX_STEPS is refused before the trajectory is
 * read: with UINT32_MAX the loops over k = 0 .. n_steps would never end
 * (k <= UINT32_MAX always holds) and read past any array. The arrays here
 * hold 4 valid entries followed by a NaN, so a build that reads on returns
 * PS_ERR_NONFINITE instead. */
static void map_refuses_too_many_steps(void)
{
    static uint16_t out[2 * 4 * PS_N_GEN];
    static uint16_t u[4 * PS_N_GEN];
    struct {
        double v[4];
        double poison;
    } cr = {{0.0, 0.1, 0.2, 0.3}, NAN}, ca = {{1.0, 1.0, 1.0, 1.0}, NAN};
    ps_table_map m;
    m.n_angle = 4;
    m.n_cadence = 2;
    m.cadence_step_rpm = 5.0;
    m.u_q = out;
    PS_CHECK_EQ_INT(ps_table_map_build(&m, cr.v, ca.v, u, 0xFFFFFFFFu, out), PS_ERR_RANGE);
    PS_CHECK_EQ_INT(ps_table_map_build(&m, cr.v, ca.v, u, PS_TABLE_MAX_STEPS + 1u, out),
                    PS_ERR_RANGE);
}

int main(void)
{
    PS_RUN(time_table);
    PS_RUN(map_fill_and_lookup);
    PS_RUN(map_fill_outside_trajectory);
    PS_RUN(map_errors);
    PS_RUN(map_refuses_huge_cadences);
    PS_RUN(map_refuses_too_many_steps);
    PS_RUN(map_lookup_any_angle);
    PS_RUN(player);
    PS_RUN(params_hash);
    PS_RUN(builtin_tables);
    return ps_test_summary("table");
}
