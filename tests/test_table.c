/*
 * test_table.c - the core table API (pedalsim/table.h): the time table,
 * the crank-angle x cadence map (fill rule, lookup), the replay player and
 * the parameter hash.
 */
#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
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
    h0 = ps_table_params_hash(&p, PS_MODEL_TRACK);
    PS_CHECK(h0 == ps_table_params_hash(&q, PS_MODEL_TRACK));
    q.rider_mass_kg += 1e-9;
    h1 = ps_table_params_hash(&q, PS_MODEL_TRACK);
    PS_CHECK(h1 != h0);
    PS_CHECK(ps_table_params_hash(&q, PS_MODEL_ERGOMETER) !=
             ps_table_params_hash(&p, PS_MODEL_ERGOMETER));
    q = p;
    q.init_cadence_rpm = -0.0; /* -0 and +0 alike */
    p.init_cadence_rpm = 0.0;
    PS_CHECK(ps_table_params_hash(&p, PS_MODEL_TRACK) == ps_table_params_hash(&q, PS_MODEL_TRACK));
    /* another model's parameter leaves the hash alone; the model's own
     * changes it */
    q = p;
    q.ergo_inertia_kgm2 = 5.0;
    PS_CHECK(ps_table_params_hash(&q, PS_MODEL_TRACK) == h0);
    PS_CHECK(ps_table_params_hash(&q, PS_MODEL_ERGOMETER) !=
             ps_table_params_hash(&p, PS_MODEL_ERGOMETER));
    q = p;
    q.tyre_mf_d = 1.0;
    PS_CHECK(ps_table_params_hash(&q, PS_MODEL_TRACK) != h0);
    PS_CHECK(ps_table_params_hash(&q, PS_MODEL_ERGOMETER) ==
             ps_table_params_hash(&p, PS_MODEL_ERGOMETER));
    PS_CHECK(ps_table_params_hash(&p, PS_MODEL_ERGOMETER) != h0);
    /* the built-in excitation pattern (a policy) leaves it alone, every one
     * of its entries, in every model; the entries before it are no pattern */
    {
        size_t i, n_pattern = 0;
        int m;
        for (i = 0; i < ps_params_count(); i++) {
            const ps_param_desc *d = ps_params_desc_at(i);
            const int pattern = strncmp(d->name, "exc_", 4) == 0;
            PS_CHECK_EQ_INT(ps_params_is_pattern(d), pattern);
            if (!pattern) {
                continue;
            }
            n_pattern++;
            for (m = 0; m < 3; m++) {
                q = p;
                *(double *)((char *)&q + d->offset) =
                    ps_params_get(&p, d) == d->max ? d->min : d->max;
                PS_CHECK(ps_table_params_hash(&q, (ps_model_kind)m) ==
                         ps_table_params_hash(&p, (ps_model_kind)m));
            }
        }
        PS_CHECK_EQ_INT((int)n_pattern, 2 + 3 * PS_PARAMS_N_EXERTION);
    }
    PS_INFO("hash of the default parameters: 0x%016llx (track)", (unsigned long long)h0);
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

/* A coarse hand-made trajectory whose cells can be worked out on paper:
 * steps of a quarter revolution, crank_k = k pi/2 - pi/8 (or its mirror
 * image -crank_k: the crank turning the other way), cadence_k = 8 k rpm,
 * u_q of generator g over step k = 1000 k + k g. The map has 2 columns
 * (0 and pi) and rows every 10 rpm.
 *   Every crossing lies a quarter into its step (f = 0.25): its cadence is
 *   8 k + 2 rpm and its u is u_k + 0.25 (u_k+1 - u_k) = 1000 k + k g +
 *   250 + g / 4. Column 0 is crossed in steps 0, 4, 8 (at 2, 34, 66 rpm),
 *   column pi in steps 2, 6, 10 (at 18, 50, 82 rpm).
 *   Cell (row i, column j): the first two consecutive crossings whose
 *   cadences bracket 10 i rpm, interpolated linearly in cadence, rounded
 *   to the nearest integer; below the lowest crossing its value, above
 *   the highest its value. E.g. column 0, 10 rpm, g = 3: between 250.75
 *   (2 rpm) and 4262.75 (34 rpm), w = 8 / 32, 250.75 + 0.25 * 4012 =
 *   1253.75, rounded 1254. Cells whose exact value ends in .5 (-1 below)
 *   are not checked for g = 3: where such a tie rounds depends on the last
 *   bit of the computed f. */
#define HAND_STEPS 12
static const uint16_t hand_g0[2][10] = {
    {250, 1250, 2500, 3750, 5000, 6250, 7500, 8250, 8250, 8250},
    {2250, 2250, 2500, 3750, 5000, 6250, 7500, 8750, 10000, 10250}};
static const int hand_g3[2][10] = {
    {251, 1254, -1, 3761, 5015, 6269, -1, 8275, 8275, 8275},
    {2257, 2257, -1, 3761, 5015, 6269, -1, 8776, 10030, 10281}};

static void hand_trajectory(double sign, double *cr, double *cd, uint16_t *u)
{
    int k, g;
    for (k = 0; k <= HAND_STEPS; k++) {
        cr[k] = sign * ((double)k * (PI / 2.0) - PI / 8.0);
        cd[k] = 8.0 * k;
    }
    for (k = 0; k < HAND_STEPS; k++) {
        for (g = 0; g < PS_N_GEN; g++) {
            u[k * PS_N_GEN + g] = (uint16_t)(1000 * k + k * g);
        }
    }
}

static int hand_cells_match(const uint16_t *out)
{
    int i, j, ok = 1;
    for (i = 0; i < 10; i++) {
        for (j = 0; j < 2; j++) {
            const uint16_t *cell = out + ((size_t)i * 2u + (size_t)j) * PS_N_GEN;
            if (cell[0] != hand_g0[j][i] || (hand_g3[j][i] >= 0 && cell[3] != hand_g3[j][i])) {
                printf("    row %d column %d: g0 %u (want %u), g3 %u (want %d)\n", i, j, cell[0],
                       hand_g0[j][i], cell[3], hand_g3[j][i]);
                ok = 0;
            }
        }
    }
    return ok;
}

static void map_cells_by_hand(void)
{
    static double cr[HAND_STEPS + 1], cd[HAND_STEPS + 1];
    static uint16_t u[HAND_STEPS * PS_N_GEN];
    static uint16_t fwd[10 * 2 * PS_N_GEN], bwd[10 * 2 * PS_N_GEN];
    ps_table_map m = {2, 10, 10.0, NULL};
    double v[PS_N_GEN];
    hand_trajectory(1.0, cr, cd, u);
    PS_CHECK_EQ_INT(ps_table_map_build(&m, cr, cd, u, HAND_STEPS, fwd), PS_OK);
    PS_CHECK(hand_cells_match(fwd));
    /* the crank turning the other way passes the same columns at the same
     * points of its steps: the same cells */
    hand_trajectory(-1.0, cr, cd, u);
    PS_CHECK_EQ_INT(ps_table_map_build(&m, cr, cd, u, HAND_STEPS, bwd), PS_OK);
    PS_CHECK(hand_cells_match(bwd));
    /* lookup, bilinear: at pi / 4 (a quarter of the way from column 0 to
     * column pi) and 15 rpm (half-way from row 1 to row 2), g = 0:
     * 10 rpm: 1250 + 0.25 (2250 - 1250) = 1500; 20 rpm: 2500; 2000 */
    m.u_q = fwd;
    ps_table_map_u(&m, PI / 4.0, 15.0, v);
    PS_CHECK_NEAR(v[0], 2000.0 / 32768.0, 1e-12);
    /* between the last column and 2 pi the lookup wraps to column 0:
     * 3 pi / 2 at 0 rpm is half-way between 2250 and 250 */
    ps_table_map_u(&m, 1.5 * PI, 0.0, v);
    PS_CHECK_NEAR(v[0], 1250.0 / 32768.0, 1e-12);
    ps_table_map_u(&m, 1.5 * PI + 4.0 * PI, 0.0, v);
    PS_CHECK_NEAR(v[0], 1250.0 / 32768.0, 1e-12);
    /* above the top row: the top row; 85 rpm is row 8.5 */
    ps_table_map_u(&m, PI, 500.0, v);
    PS_CHECK_NEAR(v[0], 10250.0 / 32768.0, 1e-12);
    ps_table_map_u(&m, PI, 85.0, v);
    PS_CHECK_NEAR(v[0], 10125.0 / 32768.0, 1e-12);
    PS_INFO("2 x 10 map of a 12-step trajectory, forward and backward: every cell as worked "
            "out by hand");
}

/* A rider slowing down: cadences falling from pass to pass (100 - 8 k rpm).
 * A cell between two consecutive crossings is interpolated between them as
 * when they rise; column 0 is crossed at 98, 66 and 34 rpm (u 250.75,
 * 4262.75, 8274.75 for g = 3 as above), so 50 rpm lies between the second
 * and third passes: 4262.75 + (16 / 32) 4012 = 6268.75, rounded 6269
 * (g = 0: 6250). */
static void map_cells_slowing(void)
{
    static double cr[HAND_STEPS + 1], cd[HAND_STEPS + 1];
    static uint16_t u[HAND_STEPS * PS_N_GEN];
    static uint16_t out[11 * 2 * PS_N_GEN];
    ps_table_map m = {2, 11, 10.0, NULL};
    const uint16_t *c50, *c90, *c100, *c20;
    int k;
    hand_trajectory(1.0, cr, cd, u);
    for (k = 0; k <= HAND_STEPS; k++) {
        cd[k] = 100.0 - 8.0 * k;
    }
    PS_CHECK_EQ_INT(ps_table_map_build(&m, cr, cd, u, HAND_STEPS, out), PS_OK);
    c50 = out + (5u * 2u + 0u) * PS_N_GEN;
    c90 = out + (9u * 2u + 0u) * PS_N_GEN;   /* 98 -> 66 rpm: 250 + 8/32 * 4000 = 1250 */
    c100 = out + (10u * 2u + 0u) * PS_N_GEN; /* above 98 rpm: the first pass */
    c20 = out + (2u * 2u + 0u) * PS_N_GEN;   /* below 34 rpm: the last pass */
    PS_CHECK(c50[0] == 6250 && c50[3] == 6269);
    PS_CHECK(c90[0] == 1250 && c90[3] == 1254);
    PS_CHECK(c100[0] == 250 && c100[3] == 251);
    PS_CHECK(c20[0] == 8250 && c20[3] == 8275);
}

/* The limits ps_table_check and ps_table_map_check document, at their
 * edges: dt in [1e-6, 0.02], 1 <= n_steps, q <= 32768, finite values,
 * the three model kinds; 2 <= n_angle, step in (0, 1000] rpm. */
static void check_limits(void)
{
    uint16_t q[2 * PS_N_GEN];
    static uint16_t mq[2 * 1 * PS_N_GEN];
    ps_table t;
    ps_table_map m = {2, 1, 1000.0, mq};
    double u[PS_N_GEN];
    int g;
    for (g = 0; g < 2 * PS_N_GEN; g++) {
        q[g] = 32768;
        mq[g] = 32768;
    }
    memset(&t, 0, sizeof t);
    t.model = PS_MODEL_TRAINER;
    t.dt_s = 0.02;
    t.rk_method = PS_RK_RK4;
    t.n_steps = 1;
    t.u_q = q;
    PS_CHECK_EQ_INT(ps_table_check(&t), PS_OK);
    t.dt_s = 1e-6;
    PS_CHECK_EQ_INT(ps_table_check(&t), PS_OK);
    t.n_steps = 2;
    q[2 * PS_N_GEN - 1] = 32769; /* the last value of the last row */
    PS_CHECK_EQ_INT(ps_table_check(&t), PS_ERR_RANGE);
    q[2 * PS_N_GEN - 1] = 32768;
    PS_CHECK_EQ_INT(ps_table_u(&t, 1, u), PS_OK);
    PS_CHECK(u[11] == 1.0);
    t.model = (ps_model_kind)3;
    PS_CHECK_EQ_INT(ps_table_check(&t), PS_ERR_RANGE);
    t.model = PS_MODEL_ERGOMETER;
    t.distance_m = NAN;
    PS_CHECK_EQ_INT(ps_table_check(&t), PS_ERR_NONFINITE);
    t.distance_m = 0.0;
    t.foot_r_rad = INFINITY;
    PS_CHECK_EQ_INT(ps_table_check(&t), PS_ERR_NONFINITE);
    t.foot_r_rad = 0.0;
    t.foot_l_rad = NAN;
    PS_CHECK_EQ_INT(ps_table_check(&t), PS_ERR_NONFINITE);
    PS_CHECK_EQ_INT(ps_table_map_check(&m), PS_OK);
    m.cadence_step_rpm = 1000.0001;
    PS_CHECK_EQ_INT(ps_table_map_check(&m), PS_ERR_RANGE);
    m.cadence_step_rpm = 1000.0;
    m.n_angle = 1;
    PS_CHECK_EQ_INT(ps_table_map_check(&m), PS_ERR_RANGE);
    m.n_angle = 2;
    mq[2 * PS_N_GEN - 1] = 32769;
    PS_CHECK_EQ_INT(ps_table_map_check(&m), PS_ERR_RANGE);
}

/* ps_table_map_build's refusals at their edges: a step of exactly one
 * revolution is allowed, one of more refused; the trajectory's end
 * (index n_steps) is checked like every other entry; a 1000-rpm grid step
 * is allowed. */
static void map_build_limits(void)
{
    static double cr[5], cd[5];
    static uint16_t u[4 * PS_N_GEN], out[2 * 2 * PS_N_GEN];
    ps_table_map m = {2, 2, 1000.0, NULL};
    int k;
    for (k = 0; k <= 4; k++) {
        cr[k] = 1.0 * k;
        cd[k] = 10.0;
    }
    for (k = 0; k < 4 * PS_N_GEN; k++) {
        u[k] = 7;
    }
    cr[4] = cr[3] + 6.28318530717958647692; /* exactly one revolution */
    PS_CHECK_EQ_INT(ps_table_map_build(&m, cr, cd, u, 4, out), PS_OK);
    cr[4] = cr[3] + 6.3;
    PS_CHECK_EQ_INT(ps_table_map_build(&m, cr, cd, u, 4, out), PS_ERR_RANGE);
    cr[4] = 7.0;
    cd[4] = NAN;
    PS_CHECK_EQ_INT(ps_table_map_build(&m, cr, cd, u, 4, out), PS_ERR_NONFINITE);
    cd[4] = 10.0;
    cr[4] = INFINITY;
    PS_CHECK_EQ_INT(ps_table_map_build(&m, cr, cd, u, 4, out), PS_ERR_NONFINITE);
    cr[4] = 7.0;
    cd[4] = 2e6;
    PS_CHECK_EQ_INT(ps_table_map_build(&m, cr, cd, u, 4, out), PS_ERR_RANGE);
    cd[4] = 10.0;
    m.cadence_step_rpm = 1000.0001;
    PS_CHECK_EQ_INT(ps_table_map_build(&m, cr, cd, u, 4, out), PS_ERR_RANGE);
}

/* The player at the table's last step and after it: the row while
 * step < n_steps, then the map; without a time table the map from step 0. */
static void player_edges(void)
{
    static uint16_t q[2 * PS_N_GEN], mq[1 * 2 * PS_N_GEN];
    ps_table t;
    ps_table_map m = {2, 1, 5.0, mq};
    ps_table_player pl;
    ps_outputs now;
    double u[PS_N_GEN];
    int g;
    for (g = 0; g < 2 * PS_N_GEN; g++) {
        q[g] = (uint16_t)(g < PS_N_GEN ? 100 : 200);
        mq[g] = 300;
    }
    memset(&t, 0, sizeof t);
    t.model = PS_MODEL_TRACK;
    t.dt_s = 1e-3;
    t.rk_method = PS_RK_RK4;
    t.n_steps = 2;
    t.u_q = q;
    pl.time = &t;
    pl.map = &m;
    memset(&now, 0, sizeof now);
    now.step = 1;
    PS_CHECK_EQ_INT(ps_table_player_u(&pl, &now, u), PS_OK);
    PS_CHECK(u[0] == 200.0 / 32768.0);
    now.step = 2;
    PS_CHECK_EQ_INT(ps_table_player_u(&pl, &now, u), PS_OK);
    PS_CHECK(u[0] == 300.0 / 32768.0);
    pl.time = NULL;
    now.step = 0;
    PS_CHECK_EQ_INT(ps_table_player_u(&pl, &now, u), PS_OK);
    PS_CHECK(u[0] == 300.0 / 32768.0);
}

/* FNV-1a 64 written out from its definition, checked against the
 * published test vectors of its authors, then fed the bytes
 * ps_table_params_hash documents: each parameter's name, a zero byte and
 * its value's 8 bytes, least significant first. */
static uint64_t fnv1a_ref(uint64_t h, const unsigned char *s, size_t n)
{
    size_t i;
    for (i = 0; i < n; i++) {
        h ^= s[i];
        h *= UINT64_C(1099511628211); /* 2^40 + 2^8 + 0xb3 */
    }
    return h;
}

static uint64_t hash_param(uint64_t h, const char *name, double v)
{
    unsigned char b[8];
    uint64_t bits;
    int k;
    if (v == 0.0) {
        v = 0.0; /* -0 hashes as +0 */
    }
    memcpy(&bits, &v, sizeof bits);
    for (k = 0; k < 8; k++) {
        b[k] = (unsigned char)(bits >> (8 * k));
    }
    h = fnv1a_ref(h, (const unsigned char *)name, strlen(name) + 1u);
    return fnv1a_ref(h, b, 8);
}

static int prefix(const char *s, const char *pre)
{
    return strncmp(s, pre, strlen(pre)) == 0;
}

/* The parameters of model m that its tables' hash covers, written out by
 * name (docs/model.md): the ergometer's flywheel data for the ergometer,
 * the trainer's for the trainer, the bicycle, tyres and air for the track
 * model, the drive's efficiency for the two with a drive; the built-in
 * excitation pattern (exc_*) for none. */
static int own_param(const char *n, int m)
{
    const int ergo = prefix(n, "ergo_"), trainer = prefix(n, "trainer_");
    const int track = prefix(n, "tyre_") || prefix(n, "frame_") || prefix(n, "front_") ||
                      prefix(n, "rear_") || prefix(n, "hat_") || strcmp(n, "drag_cda_m2") == 0 ||
                      strcmp(n, "air_density_kg_m3") == 0 || strcmp(n, "rolling_crr") == 0 ||
                      strcmp(n, "bearing_loss_enable") == 0;
    if (strcmp(n, "drive_efficiency") == 0) {
        return m != PS_MODEL_ERGOMETER;
    }
    if (prefix(n, "exc_")) {
        return 0;
    }
    if (ergo || trainer || track) {
        return (ergo && m == PS_MODEL_ERGOMETER) || (trainer && m == PS_MODEL_TRAINER) ||
               (track && m == PS_MODEL_TRACK);
    }
    return 1;
}

static void params_hash_reference(void)
{
    const uint64_t basis = UINT64_C(14695981039346656037);
    ps_params p;
    uint64_t h = basis;
    size_t i;
    int m;
    const ps_table *bt;
    PS_CHECK(fnv1a_ref(basis, (const unsigned char *)"", 0) == UINT64_C(0xcbf29ce484222325));
    PS_CHECK(fnv1a_ref(basis, (const unsigned char *)"a", 1) == UINT64_C(0xaf63dc4c8601ec8c));
    PS_CHECK(fnv1a_ref(basis, (const unsigned char *)"foobar", 6) ==
             UINT64_C(0x85944171f73967e8));
    ps_params_default(&p);
    p.init_foot_angle_r_rad = -0.4321; /* a value with all 8 bytes in use */
    for (m = 0; m < 3; m++) {
        size_t skipped = 0;
        h = basis;
        for (i = 0; i < ps_params_count(); i++) {
            const ps_param_desc *d = ps_params_desc_at(i);
            if (!own_param(d->name, m)) {
                skipped++;
                continue;
            }
            h = hash_param(h, d->name, ps_params_get(&p, d));
        }
        PS_CHECK(ps_table_params_hash(&p, (ps_model_kind)m) == h);
        PS_INFO("model %d: %zu of the %zu parameters act on others only", m, skipped,
                ps_params_count());
    }
    /* the built-in tables were made for the default parameters (with their
     * own foot angles): `make run` and the embedded image replay them so */
    for (i = 0; i < 2; i++) {
        bt = ps_table_builtin(i == 0 ? PS_MODEL_TRACK : PS_MODEL_ERGOMETER);
        PS_CHECK(bt != NULL);
        if (bt != NULL) {
            ps_params_default(&p);
            p.init_foot_angle_r_rad = bt->foot_r_rad;
            p.init_foot_angle_l_rad = bt->foot_l_rad;
            PS_CHECK(ps_table_params_hash(&p, bt->model) == bt->param_hash);
        }
    }
    PS_INFO("ps_table_params_hash = FNV-1a 64 over the names and values, as written out here");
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
    PS_RUN(map_cells_by_hand);
    PS_RUN(map_cells_slowing);
    PS_RUN(check_limits);
    PS_RUN(map_build_limits);
    PS_RUN(player_edges);
    PS_RUN(params_hash_reference);
    return ps_test_summary("table");
}
