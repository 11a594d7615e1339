/* rider_source.c - the rider sources this build provides (rider_source.h). */
#include "rider_source.h"

#include <string.h>

#include "pedalsim/error.h"
#include "pedalsim/excitation.h"
#include "pedalsim/rider.h"
#include "pedalsim/table.h"

struct ps_rider_builtin_ctx {
    ps_params p; /* copied at reset: the exc_* parameters of the pattern */
    int ready;
    ps_rider cruise;      /* CRUISE: the long-session rider (rider.h)      */
    double dt_s;
    int cruise_ready;
};

size_t ps_rider_builtin_ctx_size(void)
{
    return sizeof(ps_rider_builtin_ctx);
}

/* BUILTIN: pedalsim/excitation.h at the crank angle at the start of the
 * step, each generator scaled by the effort level (so 100 % is the pattern
 * as parametrised, 0 % a passive rider). */
static int builtin_reset(void *ctx, const ps_params *p, ps_model_kind model, double dt_s)
{
    ps_rider_builtin_ctx *c = (ps_rider_builtin_ctx *)ctx;
    (void)model;
    (void)dt_s;
    c->p = *p;
    c->ready = 1;
    return PS_OK;
}

void ps_rider_scale(double u[PS_N_GEN], double effort)
{
    double e = effort;
    if (!(e >= 0.0)) { /* also NaN */
        e = 0.0;
    }
    if (e < 1.0) {
        int i;
        for (i = 0; i < PS_N_GEN; i++) {
            u[i] *= e;
        }
    }
}

static int builtin_fill(void *ctx, const ps_rider_cmd *cmd, const ps_outputs *now, ps_inputs *in)
{
    const ps_rider_builtin_ctx *c = (const ps_rider_builtin_ctx *)ctx;
    if (!c->ready) {
        return PS_ERR_STATE;
    }
    ps_excitation_builtin(&c->p, now->crank_angle_rad, in->u);
    ps_rider_scale(in->u, cmd->effort);
    return PS_OK;
}

/* PASSIVE: every excitation 0. */
static int passive_reset(void *ctx, const ps_params *p, ps_model_kind model, double dt_s)
{
    (void)ctx;
    (void)p;
    (void)model;
    (void)dt_s;
    return PS_OK;
}

static int passive_fill(void *ctx, const ps_rider_cmd *cmd, const ps_outputs *now, ps_inputs *in)
{
    (void)ctx;
    (void)cmd;
    (void)now;
    memset(in->u, 0, sizeof in->u);
    return PS_OK;
}

/* The crank-angle x cadence map for `model`: the build's map of that model,
 * for the trainer that of the ergometer (same rider and crank) when it has
 * none of its own; NULL when the build has neither. */
static const ps_table_map *cruise_map(ps_model_kind model)
{
    const ps_table_map *m = ps_table_builtin_map(model);
    if (m == NULL && model == PS_MODEL_TRAINER) {
        m = ps_table_builtin_map(PS_MODEL_ERGOMETER);
    }
    return m;
}

/* CRUISE: pedalsim/rider.h with the optimal-table map when the build has
 * one (cruise_map), else the built-in pattern of the copied parameters;
 * rider defaults (ps_rider_params_default). A map that fails
 * ps_table_map_check is an error, not a silent fallback. */
static int cruise_reset(void *ctx, const ps_params *p, ps_model_kind model, double dt_s)
{
    ps_rider_builtin_ctx *c = (ps_rider_builtin_ctx *)ctx;
    const ps_table_map *map = cruise_map(model);
    ps_rider_params rp;
    int rc = builtin_reset(ctx, p, model, dt_s);
    c->cruise_ready = 0;
    ps_rider_params_default(&rp);
    if (rc == PS_OK && map != NULL) {
        rc = ps_table_map_check(map);
        if (rc == PS_OK) {
            rc = ps_rider_init(&c->cruise, &rp, ps_rider_pattern_map, map);
        }
    } else if (rc == PS_OK) {
        rc = ps_rider_init(&c->cruise, &rp, ps_rider_pattern_builtin, &c->p);
    }
    c->dt_s = dt_s;
    c->cruise_ready = rc == PS_OK;
    return rc;
}

static int cruise_fill(void *ctx, const ps_rider_cmd *cmd, const ps_outputs *now, ps_inputs *in)
{
    ps_rider_builtin_ctx *c = (ps_rider_builtin_ctx *)ctx;
    ps_rider_target t;
    if (!c->cruise_ready) {
        return PS_ERR_STATE;
    }
    t.effort_max = cmd->effort > 0.0 ? (cmd->effort < 1.0 ? cmd->effort : 1.0) : 0.0;
    t.cadence_rpm = cmd->target_cadence_rpm;
    t.power_W = cmd->target_power_W;
    return ps_rider_step(&c->cruise, &t, now, c->dt_s, in->u);
}

double ps_rider_cruise_effort(const ps_rider_builtin_ctx *c)
{
    return c != NULL && c->cruise_ready ? c->cruise.effort : 0.0;
}

void ps_rider_sources(ps_rider_source out[PS_RIDER_N_SOURCES], int available[PS_RIDER_N_SOURCES],
                      ps_rider_builtin_ctx *builtin_ctx)
{
    int i;
    for (i = 0; i < PS_RIDER_N_SOURCES; i++) {
        memset(&out[i], 0, sizeof out[i]);
        available[i] = 0;
    }
    out[PS_RIDER_PASSIVE].name = "passive";
    out[PS_RIDER_PASSIVE].reset = passive_reset;
    out[PS_RIDER_PASSIVE].fill = passive_fill;
    available[PS_RIDER_PASSIVE] = 1;
    if (builtin_ctx != NULL) {
        builtin_ctx->ready = 0;
        out[PS_RIDER_BUILTIN].name = "builtin";
        out[PS_RIDER_BUILTIN].ctx = builtin_ctx;
        out[PS_RIDER_BUILTIN].reset = builtin_reset;
        out[PS_RIDER_BUILTIN].fill = builtin_fill;
        available[PS_RIDER_BUILTIN] = 1;
        builtin_ctx->cruise_ready = 0;
        out[PS_RIDER_CRUISE].name = "cruise";
        out[PS_RIDER_CRUISE].ctx = builtin_ctx;
        out[PS_RIDER_CRUISE].reset = cruise_reset;
        out[PS_RIDER_CRUISE].fill = cruise_fill;
        available[PS_RIDER_CRUISE] = 1;
    }
}
