/* rider_file.c - the FILE rider source of `pedalsim run` (rider_file.h). */
#include "rider_file.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "pedalsim/error.h"
#include "pedalsim/rk.h"

/* The model whose tables a run of `model` takes: its own, the ergometer's
 * for the trainer (same rider and crank). */
static ps_model_kind table_model_for(ps_model_kind model)
{
    return model == PS_MODEL_TRAINER ? PS_MODEL_ERGOMETER : model;
}

int ps_rider_file_open(ps_rider_file *f, const char *spec, ps_model_kind model, ps_params *p,
                       int force, int *warned, double dt_s, int rk_method, char *msg,
                       size_t msg_size)
{
    const ps_model_kind tm = table_model_for(model);
    int rc;
    memset(f, 0, sizeof *f);
    rc = ps_replay_open(&f->replay, spec, tm, p, force, warned, msg, msg_size);
    if (rc != PS_OK) {
        return rc;
    }
    f->open = 1;
    f->table_model = tm;
    if (!f->replay.have_map) {
        (void)snprintf(msg, msg_size,
                       "%s: no crank-angle x cadence map (the trajectory must complete one "
                       "revolution): the runner goes on after the table's end",
                       spec);
        ps_rider_file_close(f);
        return PS_ERR_RANGE;
    }
    if (tm == model) {
        const ps_table *t = &f->replay.table;
        const ps_rk_tableau *want = ps_rk_tableau_get(t->rk_method);
        if (fabs(t->dt_s - dt_s) > 1e-12 * t->dt_s || t->rk_method != rk_method) {
            (void)snprintf(msg, msg_size,
                           "%s: the table was made with a step of %g s (%s); this run steps "
                           "%g s (%s): give --rate %.0f --rk %s to replay it",
                           spec, t->dt_s, want != NULL ? want->name : "?", dt_s,
                           ps_rk_tableau_get(rk_method) != NULL
                               ? ps_rk_tableau_get(rk_method)->name
                               : "?",
                           1.0 / t->dt_s, want != NULL ? want->name : "?");
            ps_rider_file_close(f);
            return PS_ERR_MISMATCH;
        }
    }
    return PS_OK;
}

static int file_reset(void *ctx, const ps_params *p, ps_model_kind model, double dt_s)
{
    ps_rider_file *f = (ps_rider_file *)ctx;
    (void)p;
    (void)dt_s;
    f->ready = 0;
    if (!f->open) {
        return PS_ERR_STATE;
    }
    /* the time table only on its own model, from the step counter's 0 */
    f->player.time = model == f->table_model ? &f->replay.table : NULL;
    f->player.map = &f->replay.map;
    f->ready = 1;
    return PS_OK;
}

static int file_fill(void *ctx, const ps_rider_cmd *cmd, const ps_outputs *now, ps_inputs *in)
{
    const ps_rider_file *f = (const ps_rider_file *)ctx;
    int rc;
    if (!f->ready) {
        return PS_ERR_STATE;
    }
    rc = ps_table_player_u(&f->player, now, in->u);
    if (rc == PS_OK) {
        ps_rider_scale(in->u, cmd->effort);
    }
    return rc;
}

void ps_rider_file_source(ps_rider_file *f, ps_rider_source out[PS_RIDER_N_SOURCES],
                          int available[PS_RIDER_N_SOURCES])
{
    memset(&out[PS_RIDER_FILE], 0, sizeof out[PS_RIDER_FILE]);
    available[PS_RIDER_FILE] = f != NULL && f->open;
    if (!available[PS_RIDER_FILE]) {
        return;
    }
    out[PS_RIDER_FILE].name = "file";
    out[PS_RIDER_FILE].ctx = f;
    out[PS_RIDER_FILE].reset = file_reset;
    out[PS_RIDER_FILE].fill = file_fill;
}

void ps_rider_file_close(ps_rider_file *f)
{
    if (f->open) {
        ps_replay_close(&f->replay);
    }
    f->open = 0;
    f->ready = 0;
}
