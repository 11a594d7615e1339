/*
 * app_selftest_table.c - the `table` section of `selftest`: the optimal-
 * table code of the core (pedalsim/table.h) on this target.
 *   table hash H        ps_table_params_hash of the default parameters (track): a
 *                       built-in table carries the hash computed on the host
 *                       (pedalsim table2c), and the image refuses a table
 *                       whose hash it computes differently, so it must be
 *                       the same on every target.
 *   table replay ...    a 200-step time table made here from the built-in
 *                       pattern (excitations rounded to the table's
 *                       resolution), replayed through the scenario's TABLE
 *                       source: final distance, speed and crank angle bits.
 *   table map ...       lookups of a small synthetic crank-angle x cadence
 *                       map at angles/cadences inside, on and beyond the
 *                       grid (periodic angle, clamped cadence).
 * Check: the replayed excitations are exactly the table's.
 */
#include <stddef.h>
#include <stdint.h>

#include "app.h"
#include "app_selftest.h"
#include "pedalsim/can.h"
#include "pedalsim/error.h"
#include "pedalsim/rk.h"
#include "pedalsim/scenario.h"
#include "pedalsim/table.h"

#define PS_APP_TABLE_STEPS 200u
#define PS_APP_MAP_ANGLE 6u
#define PS_APP_MAP_CADENCE 3u

static uint16_t table_q[PS_APP_TABLE_STEPS * PS_N_GEN];
static uint16_t map_q[PS_APP_MAP_ANGLE * PS_APP_MAP_CADENCE * PS_N_GEN];

/* Round u in [0, 1] to the table resolution (u * 32768 is exact). */
static uint16_t quantise(double u)
{
    const double q = u * PS_TABLE_U_SCALE + 0.5;
    return (uint16_t)(q >= (double)PS_TABLE_U_QMAX ? PS_TABLE_U_QMAX : (uint32_t)q);
}

static int make_table(ps_table *t)
{
    ps_scenario_config cfg;
    ps_can_frame f[PS_CAN_TX_MAX_FRAMES];
    size_t n;
    uint32_t k = 0u;
    int g;
    ps_scenario_config_default(&cfg);
    cfg.source = PS_SCENARIO_EXC_BUILTIN;
    cfg.n_steps = PS_APP_TABLE_STEPS;
    if (ps_scenario_init(&ps_app_scenario, &cfg, NULL) != PS_OK) {
        return 0;
    }
    while (ps_scenario_step(&ps_app_scenario, f, PS_CAN_TX_MAX_FRAMES, &n) == PS_OK) {
        for (g = 0; g < PS_N_GEN; g++) {
            table_q[k * PS_N_GEN + (uint32_t)g] = quantise(ps_app_scenario.in.u[g]);
        }
        k++;
    }
    t->model = cfg.model;
    t->param_hash = ps_table_params_hash(&ps_app_scenario.params, t->model);
    t->dt_s = (double)cfg.step_period_us / 1e6;
    t->rk_method = cfg.rk_method;
    t->n_steps = PS_APP_TABLE_STEPS;
    t->foot_r_rad = ps_app_scenario.params.init_foot_angle_r_rad;
    t->foot_l_rad = ps_app_scenario.params.init_foot_angle_l_rad;
    t->distance_m = ps_scenario_outputs(&ps_app_scenario)->distance_m;
    t->u_q = table_q;
    return k == PS_APP_TABLE_STEPS;
}

static int replay(const ps_table *t)
{
    ps_scenario_config cfg;
    ps_can_frame f[PS_CAN_TX_MAX_FRAMES];
    ps_scenario_summary sum;
    ps_app_line l;
    size_t n;
    uint64_t k = 0u;
    int exact = 1;
    int g;
    ps_scenario_config_default(&cfg);
    cfg.source = PS_SCENARIO_EXC_TABLE;
    cfg.n_steps = PS_APP_TABLE_STEPS;
    cfg.table = t;
    if (ps_scenario_init(&ps_app_scenario, &cfg, NULL) != PS_OK) {
        return 0;
    }
    while (ps_scenario_step(&ps_app_scenario, f, PS_CAN_TX_MAX_FRAMES, &n) == PS_OK) {
        for (g = 0; g < PS_N_GEN; g++) {
            exact = exact && ps_app_scenario.in.u[g] ==
                                 (double)table_q[k * PS_N_GEN + (uint64_t)g] / PS_TABLE_U_SCALE;
        }
        k++;
    }
    ps_scenario_summary_get(&ps_app_scenario, &sum);
    ps_app_line_start(&l, "table replay");
    ps_app_line_u64(&l, sum.steps);
    ps_app_line_bits(&l, sum.distance_m);
    ps_app_line_bits(&l, sum.speed_m_s);
    ps_app_line_bits(&l, ps_scenario_outputs(&ps_app_scenario)->crank_angle_rad);
    (void)ps_app_line_end(&l);
    return exact && sum.status == PS_OK && k == PS_APP_TABLE_STEPS;
}

static void map_lookups(void)
{
    static const double angle_deg[] = {0.0, 17.5, 60.0, 359.0, 360.0, -45.0, 725.0};
    static const double cadence[] = {-5.0, 0.0, 12.5, 20.0, 33.3, 1e6};
    ps_table_map m;
    size_t i;
    size_t j;
    for (i = 0u; i < sizeof map_q / sizeof map_q[0]; i++) {
        /* 32-bit arithmetic on every target (size_t is 64-bit on the host). */
        const uint32_t h = (uint32_t)i * 2654435761u;
        map_q[i] = (uint16_t)(h % (PS_TABLE_U_QMAX + 1u));
    }
    m.n_angle = PS_APP_MAP_ANGLE;
    m.n_cadence = PS_APP_MAP_CADENCE;
    m.cadence_step_rpm = 15.0;
    m.u_q = map_q;
    if (ps_table_map_check(&m) != PS_OK) {
        ps_app_puts("error: table map check\n");
        return;
    }
    for (i = 0u; i < sizeof angle_deg / sizeof angle_deg[0]; i++) {
        for (j = 0u; j < sizeof cadence / sizeof cadence[0]; j++) {
            double u[PS_N_GEN];
            ps_app_line l;
            int g;
            ps_table_map_u(&m, angle_deg[i] * (3.14159265358979323846 / 180.0), cadence[j], u);
            ps_app_line_start(&l, "table map");
            for (g = 0; g < PS_N_GEN; g += 3) {
                ps_app_line_bits(&l, u[g]);
            }
            (void)ps_app_line_end(&l);
        }
    }
}

int ps_app_selftest_table(void)
{
    ps_params p;
    ps_table t;
    ps_app_line l;
    int ok;
    ps_params_default(&p);
    ps_app_line_start(&l, "table hash");
    ps_fmt_char(&l.b, ' ');
    ps_fmt_hex(&l.b, ps_table_params_hash(&p, PS_MODEL_TRACK), 16u);
    (void)ps_app_line_end(&l);
    ok = make_table(&t) && ps_table_check(&t) == PS_OK && replay(&t);
    map_lookups();
    return ps_app_check("table_replay_exact", ok);
}
