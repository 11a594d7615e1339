/*
 * test_scenario.c - pedalsim/scenario.h through its API: argument checks,
 * determinism (two instances give the same bits step by step), the
 * summary against figures recomputed here from the outputs, the frame
 * count and times, the end of a run, the effort scale, and the table
 * source with a table made here from a built-in-pattern run (replayed
 * excitations, refusal of tables made for another dt, method or parameter
 * set, the end of a time table without a map).
 */
#include <math.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include "pedalsim/error.h"
#include "pedalsim/rk.h"
#include "pedalsim/scenario.h"
#include "ps_test.h"

static ps_scenario sa;
static ps_scenario sb;

/* Equality of two outputs / frame lists by value: the structs have padding
 * (after ps_outputs.drive_branch, after ps_can_frame.data) whose bytes are
 * unspecified, so a whole-struct memcmp would compare garbage. The members
 * from t_s up to drive_branch are doubles (and arrays of doubles), with no
 * padding between them. */
static int outputs_equal(const ps_outputs *a, const ps_outputs *b)
{
    const size_t from = offsetof(ps_outputs, t_s);
    const size_t to = offsetof(ps_outputs, drive_branch);
    return a->step == b->step && a->drive_branch == b->drive_branch &&
           memcmp((const char *)a + from, (const char *)b + from, to - from) == 0;
}

static int frames_equal(const ps_can_frame *a, const ps_can_frame *b, size_t n)
{
    size_t i;
    for (i = 0; i < n; i++) {
        if (a[i].id != b[i].id || a[i].len != b[i].len ||
            memcmp(a[i].data, b[i].data, a[i].len) != 0) {
            return 0;
        }
    }
    return 1;
}

#define TABLE_STEPS 400u
static uint16_t table_q[TABLE_STEPS * PS_N_GEN];

static void test_config_and_errors(void)
{
    ps_scenario_config cfg;
    ps_scenario_config bad;
    ps_scenario_config_default(&cfg);
    PS_CHECK(cfg.model == PS_MODEL_TRACK);
    PS_CHECK(cfg.rk_method == PS_RK_RK4);
    PS_CHECK_EQ_INT(cfg.step_period_us, 1000);
    PS_CHECK_EQ_INT(cfg.n_steps, 6000);
    PS_CHECK(cfg.source == (ps_table_builtin(PS_MODEL_TRACK) != NULL ? PS_SCENARIO_EXC_TABLE
                                                                      : PS_SCENARIO_EXC_BUILTIN));
    PS_CHECK(cfg.effort == 1.0);
    PS_CHECK(cfg.table == NULL && cfg.map == NULL);
    ps_scenario_config_default(NULL); /* ignored */
    PS_CHECK_EQ_INT(ps_scenario_init(NULL, &cfg, NULL), PS_ERR_ARG);
    PS_CHECK_EQ_INT(ps_scenario_init(&sa, NULL, NULL), PS_ERR_ARG);
    bad = cfg;
    bad.n_steps = 0u;
    PS_CHECK_EQ_INT(ps_scenario_init(&sa, &bad, NULL), PS_ERR_RANGE);
    bad = cfg;
    bad.step_period_us = 0u;
    PS_CHECK_EQ_INT(ps_scenario_init(&sa, &bad, NULL), PS_ERR_RANGE);
    bad.step_period_us = 20001u;
    PS_CHECK_EQ_INT(ps_scenario_init(&sa, &bad, NULL), PS_ERR_RANGE);
    bad = cfg;
    bad.effort = 1.5;
    PS_CHECK_EQ_INT(ps_scenario_init(&sa, &bad, NULL), PS_ERR_RANGE);
    bad.effort = NAN;
    PS_CHECK_EQ_INT(ps_scenario_init(&sa, &bad, NULL), PS_ERR_RANGE);
    bad = cfg;
    bad.source = (ps_scenario_source)7;
    PS_CHECK_EQ_INT(ps_scenario_init(&sa, &bad, NULL), PS_ERR_ARG);
    bad = cfg;
    bad.model = (ps_model_kind)9;
    PS_CHECK_EQ_INT(ps_scenario_init(&sa, &bad, NULL), PS_ERR_ARG);
    bad = cfg;
    bad.rk_method = 99; /* PS_ERR_ARG with either source (the table's was a mismatch) */
    PS_CHECK_EQ_INT(ps_scenario_init(&sa, &bad, NULL), PS_ERR_ARG);
    bad.source = PS_SCENARIO_EXC_TABLE;
    PS_CHECK_EQ_INT(ps_scenario_init(&sa, &bad, NULL), PS_ERR_ARG);
    bad.source = PS_SCENARIO_EXC_BUILTIN;
    PS_CHECK_EQ_INT(ps_scenario_init(&sa, &bad, NULL), PS_ERR_ARG);
    PS_CHECK_EQ_INT(ps_scenario_init(&sa, &cfg, NULL), PS_OK);
    {
        ps_can_frame f[PS_CAN_TX_MAX_FRAMES];
        size_t n = 99;
        PS_CHECK_EQ_INT(ps_scenario_step(&sa, f, PS_CAN_TX_MAX_FRAMES - 1u, &n), PS_ERR_ARG);
        PS_CHECK_EQ_INT(ps_scenario_step(&sa, NULL, PS_CAN_TX_MAX_FRAMES, &n), PS_ERR_ARG);
        PS_CHECK_EQ_INT(ps_scenario_step(&sa, f, PS_CAN_TX_MAX_FRAMES, NULL), PS_ERR_ARG);
    }
    {
        /* a re-init that fails past its argument checks (here the CAN
         * schedule: 4 ms divides no 10-ms cycle) leaves the instance stopped
         * and its summary zero but for the error; the old run's figures are
         * gone (they used to stay) */
        ps_can_frame f[PS_CAN_TX_MAX_FRAMES];
        ps_scenario_summary sum;
        size_t n = 0, k;
        bad = cfg;
        bad.source = PS_SCENARIO_EXC_BUILTIN;
        for (k = 0; k < 50; k++) {
            PS_CHECK_EQ_INT(ps_scenario_step(&sa, f, PS_CAN_TX_MAX_FRAMES, &n), PS_OK);
        }
        ps_scenario_summary_get(&sa, &sum);
        PS_CHECK(sum.steps == 50u && sum.frames > 0u);
        bad.step_period_us = 4000u;
        PS_CHECK_EQ_INT(ps_scenario_init(&sa, &bad, NULL), PS_ERR_RANGE);
        ps_scenario_summary_get(&sa, &sum);
        PS_CHECK(sum.status == PS_ERR_RANGE && sum.steps == 0u && sum.frames == 0u &&
                 sum.distance_m == 0.0);
        PS_CHECK_EQ_INT(ps_scenario_step(&sa, f, PS_CAN_TX_MAX_FRAMES, &n), PS_ERR_STATE);
    }
}

/* Two instances, same configuration: identical outputs and frames at
 * every step; a run ends with PS_ERR_STATE; the summary matches figures
 * recomputed from the outputs. */
static void test_run_determinism_summary(void)
{
    ps_scenario_config cfg;
    ps_can_frame fa[PS_CAN_TX_MAX_FRAMES];
    ps_can_frame fb[PS_CAN_TX_MAX_FRAMES];
    ps_scenario_summary sum;
    uint64_t frames = 0u;
    uint64_t k;
    int same = 1;
    int times_ok = 1;
    double peak = -INFINITY;
    double t_peak = 0.0;
    double max_drift = 0.0;
    double work = 0.0;
    double prev_power;
    ps_scenario_config_default(&cfg);
    cfg.n_steps = 1500u;
    PS_CHECK_EQ_INT(ps_scenario_init(&sa, &cfg, NULL), PS_OK);
    PS_CHECK_EQ_INT(ps_scenario_init(&sb, &cfg, NULL), PS_OK);
    prev_power = ps_scenario_outputs(&sa)->crank_power_W;
    peak = prev_power;
    for (k = 1u; k <= cfg.n_steps; k++) {
        size_t na = 0u;
        size_t nb = 0u;
        const ps_outputs *o;
        int ra = ps_scenario_step(&sa, fa, PS_CAN_TX_MAX_FRAMES, &na);
        int rb = ps_scenario_step(&sb, fb, PS_CAN_TX_MAX_FRAMES, &nb);
        if (ra != PS_OK || rb != PS_OK) {
            PS_CHECK(ra == PS_OK && rb == PS_OK);
            break;
        }
        o = ps_scenario_outputs(&sa);
        same = same && na == nb && frames_equal(fa, fb, na) &&
               outputs_equal(o, ps_scenario_outputs(&sb));
        times_ok = times_ok && ps_scenario_time_us(&sa) == k * 1000u && o->step == k;
        frames += na;
        work += 0.5 * (prev_power + o->crank_power_W) * 1e-3;
        prev_power = o->crank_power_W;
        if (o->crank_power_W > peak) {
            peak = o->crank_power_W;
            t_peak = o->t_s;
        }
        if (fabs(o->constraint_drift_m) > max_drift) {
            max_drift = fabs(o->constraint_drift_m);
        }
    }
    PS_CHECK(same);
    PS_CHECK(times_ok);
    {
        size_t n = 7u;
        PS_CHECK_EQ_INT(ps_scenario_step(&sa, fa, PS_CAN_TX_MAX_FRAMES, &n), PS_ERR_STATE);
        PS_CHECK_EQ_INT(n, 0);
    }
    ps_scenario_summary_get(&sa, &sum);
    PS_CHECK_EQ_INT(sum.status, PS_OK);
    PS_CHECK_EQ_INT(sum.steps, cfg.n_steps);
    PS_CHECK_EQ_INT(sum.frames, frames);
    PS_CHECK(sum.t_s == ps_scenario_outputs(&sa)->t_s);
    PS_CHECK(sum.peak_power_W == peak && sum.t_peak_power_s == t_peak);
    PS_CHECK(sum.max_drift_m == max_drift);
    PS_CHECK_NEAR(sum.work_crank_J, work, 1e-9 * fabs(work) + 1e-12);
    PS_CHECK_NEAR(sum.mean_power_W, sum.work_crank_J / sum.t_s, 1e-12 * fabs(sum.mean_power_W));
    PS_CHECK(sum.distance_m == ps_scenario_outputs(&sa)->distance_m);
    PS_INFO("1.5 s: %llu frames, distance %.6g m, cadence %.6g rpm, peak power %.6g W at %.4g s",
            (unsigned long long)sum.frames, sum.distance_m, sum.cadence_rpm, sum.peak_power_W,
            sum.t_peak_power_s);
}

/* effort scales every excitation: 0 gives a passive rider (all u zero),
 * and less crank work than the full pattern over the same time. */
/* RunInfo.Table of the frames f[0..n) (-1 when none is a RunInfo frame). */
static int run_info_table(const ps_scenario_config *cfg, const ps_can_frame *f, size_t n)
{
    size_t i;
    for (i = 0; i < n; i++) {
        ps_can_run_info_t raw;
        ps_can_run_info_phys phys;
        if (f[i].id - cfg->can.base_id == ps_can_msg_table[PS_CAN_MSG_RUN_INFO].offset &&
            ps_can_run_info_unpack(&raw, f[i].data, f[i].len) == PS_OK) {
            ps_can_run_info_decode(&phys, &raw);
            return (int)phys.table;
        }
    }
    return -1;
}

static void test_effort(void)
{
    ps_scenario_config cfg;
    ps_can_frame f[PS_CAN_TX_MAX_FRAMES];
    ps_scenario_summary full;
    ps_scenario_summary none;
    size_t n;
    int i;
    int zero = 1, builtin = 1, n_info = 0;
    ps_scenario_config_default(&cfg);
    cfg.source = PS_SCENARIO_EXC_BUILTIN;
    cfg.n_steps = 500u;
    PS_CHECK_EQ_INT(ps_scenario_init(&sa, &cfg, NULL), PS_OK);
    while (ps_scenario_step(&sa, f, PS_CAN_TX_MAX_FRAMES, &n) == PS_OK) {
        i = run_info_table(&cfg, f, n);
        if (i >= 0) { /* the excitation pattern is BUILTIN */
            builtin = builtin && i == (int)PS_CAN_RUN_INFO_TABLE_BUILTIN_CHOICE;
            n_info++;
        }
    }
    PS_CHECK(builtin && n_info > 0);
    ps_scenario_summary_get(&sa, &full);
    cfg.effort = 0.0;
    PS_CHECK_EQ_INT(ps_scenario_init(&sb, &cfg, NULL), PS_OK);
    while (ps_scenario_step(&sb, f, PS_CAN_TX_MAX_FRAMES, &n) == PS_OK) {
        for (i = 0; i < PS_N_GEN; i++) {
            zero = zero && sb.in.u[i] == 0.0;
        }
    }
    ps_scenario_summary_get(&sb, &none);
    PS_CHECK(zero);
    PS_CHECK_EQ_INT(none.steps, 500);
    PS_CHECK_LE(none.work_crank_J, full.work_crank_J);
    PS_INFO("0.5 s crank work: effort 1 %.6g J, effort 0 %.6g J", full.work_crank_J,
            none.work_crank_J);
}

/* A time table from the first TABLE_STEPS steps of the built-in pattern,
 * excitations rounded to the table resolution. */
static void make_table(ps_table *t)
{
    ps_scenario_config cfg;
    ps_can_frame f[PS_CAN_TX_MAX_FRAMES];
    size_t n;
    uint32_t k = 0u;
    int g;
    ps_scenario_config_default(&cfg);
    cfg.source = PS_SCENARIO_EXC_BUILTIN;
    cfg.n_steps = TABLE_STEPS;
    PS_CHECK_EQ_INT(ps_scenario_init(&sa, &cfg, NULL), PS_OK);
    while (ps_scenario_step(&sa, f, PS_CAN_TX_MAX_FRAMES, &n) == PS_OK) {
        for (g = 0; g < PS_N_GEN; g++) {
            table_q[k * PS_N_GEN + (uint32_t)g] = (uint16_t)lround(sa.in.u[g] * PS_TABLE_U_SCALE);
        }
        k++;
    }
    PS_CHECK_EQ_INT(k, TABLE_STEPS);
    memset(t, 0, sizeof *t);
    t->model = PS_MODEL_TRACK;
    t->dt_s = 1e-3;
    t->rk_method = PS_RK_RK4;
    t->n_steps = TABLE_STEPS;
    t->foot_r_rad = sa.params.init_foot_angle_r_rad;
    t->foot_l_rad = sa.params.init_foot_angle_l_rad;
    t->param_hash = ps_table_params_hash(&sa.params, t->model);
    t->distance_m = ps_scenario_outputs(&sa)->distance_m;
    t->u_q = table_q;
}

static void test_table_source(void)
{
    ps_scenario_config cfg;
    ps_can_frame f[PS_CAN_TX_MAX_FRAMES];
    ps_table t;
    ps_table bad;
    ps_scenario_summary sum;
    size_t n;
    uint64_t k = 0u;
    int replayed = 1, tables_ok = 1, n_info = 0;
    int g;
    make_table(&t);
    ps_scenario_config_default(&cfg);
    cfg.source = PS_SCENARIO_EXC_TABLE;
    cfg.n_steps = TABLE_STEPS;
    cfg.table = &t;
    PS_CHECK_EQ_INT(ps_scenario_init(&sa, &cfg, NULL), PS_OK);
    PS_CHECK_EQ_INT(ps_scenario_init(&sb, &cfg, NULL), PS_OK);
    for (;;) {
        size_t nb;
        const int ra = ps_scenario_step(&sa, f, PS_CAN_TX_MAX_FRAMES, &n);
        const int rb = ps_scenario_step(&sb, f, PS_CAN_TX_MAX_FRAMES, &nb);
        if (ra != PS_OK || rb != PS_OK) {
            PS_CHECK(ra == PS_ERR_STATE && rb == PS_ERR_STATE);
            break;
        }
        for (g = 0; g < PS_N_GEN; g++) {
            replayed = replayed && sa.in.u[g] == (double)table_q[k * PS_N_GEN + (uint64_t)g] /
                                                     PS_TABLE_U_SCALE;
        }
        replayed = replayed && outputs_equal(ps_scenario_outputs(&sa), ps_scenario_outputs(&sb));
        g = run_info_table(&cfg, f, nb);
        if (g >= 0) { /* an optimal table is FILE, as pedalsim run sends it */
            tables_ok = tables_ok && g == (int)PS_CAN_RUN_INFO_TABLE_FILE_CHOICE;
            n_info++;
        }
        k++;
    }
    PS_CHECK(replayed);
    PS_CHECK(tables_ok && n_info > 0);
    PS_CHECK_EQ_INT(k, TABLE_STEPS);
    ps_scenario_summary_get(&sa, &sum);
    PS_CHECK_EQ_INT(sum.status, PS_OK);
    /* Rounded excitations: close to the pattern run, not the same bits. */
    PS_CHECK_NEAR(sum.distance_m, t.distance_m, 1e-3 * t.distance_m);
    PS_INFO("table of %u steps replayed: distance %.9g m (pattern run %.9g m)", TABLE_STEPS,
            sum.distance_m, t.distance_m);

    /* Made for something else: refused. */
    bad = t;
    bad.dt_s = 2e-3;
    cfg.table = &bad;
    PS_CHECK_EQ_INT(ps_scenario_init(&sa, &cfg, NULL), PS_ERR_MISMATCH);
    bad = t;
    bad.rk_method = PS_RK_HEUN;
    PS_CHECK_EQ_INT(ps_scenario_init(&sa, &cfg, NULL), PS_ERR_MISMATCH);
    bad = t;
    bad.param_hash ^= 1u;
    PS_CHECK_EQ_INT(ps_scenario_init(&sa, &cfg, NULL), PS_ERR_MISMATCH);
    bad = t;
    bad.model = PS_MODEL_ERGOMETER;
    PS_CHECK_EQ_INT(ps_scenario_init(&sa, &cfg, NULL), PS_ERR_MISMATCH);
    bad = t;
    bad.u_q = NULL;
    PS_CHECK(ps_scenario_init(&sa, &cfg, NULL) != PS_OK);

    /* A time table shorter than the run, no map: the step after its end
     * fails with PS_ERR_RANGE and the summary says so. */
    cfg.table = &t;
    cfg.n_steps = TABLE_STEPS + 10u;
    PS_CHECK_EQ_INT(ps_scenario_init(&sa, &cfg, NULL), PS_OK);
    k = 0u;
    while (ps_scenario_step(&sa, f, PS_CAN_TX_MAX_FRAMES, &n) == PS_OK) {
        k++;
    }
    ps_scenario_summary_get(&sa, &sum);
    PS_CHECK_EQ_INT(k, TABLE_STEPS);
    PS_CHECK_EQ_INT(sum.status, PS_ERR_RANGE);
    PS_CHECK_EQ_INT(sum.fail_step, TABLE_STEPS + 1u);

    /* No table given and none built in. */
    if (ps_table_builtin(PS_MODEL_TRACK) == NULL && ps_table_builtin_map(PS_MODEL_TRACK) == NULL) {
        cfg.table = NULL;
        cfg.map = NULL;
        PS_CHECK_EQ_INT(ps_scenario_init(&sa, &cfg, NULL), PS_ERR_STATE);
        ps_scenario_config_default(&cfg);
        PS_CHECK(cfg.source == PS_SCENARIO_EXC_BUILTIN);
    } else {
        ps_scenario_config_default(&cfg);
        PS_CHECK(cfg.source == PS_SCENARIO_EXC_TABLE);
    }
}

int main(void)
{
    PS_RUN(test_config_and_errors);
    PS_RUN(test_run_determinism_summary);
    PS_RUN(test_effort);
    PS_RUN(test_table_source);
    return ps_test_summary("scenario");
}
