/*
 * table_replay.c - table-driven excitations for the command line (contract
 * in table_replay.h).
 */
#include "table_replay.h"

#include <inttypes.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "pedalsim/error.h"

/* The map a file's trajectory defines: 5 degrees x 5 rpm (as table2c). */
static int build_file_map(ps_replay *r, char *msg, size_t msg_size)
{
    const ps_table_file *tf = &r->tf;
    int rc = ps_table_file_map_grid(tf, 5.0, 5.0, &r->map, msg, msg_size);
    if (rc != PS_OK) {
        return rc;
    }
    r->map_q = (uint16_t *)calloc((size_t)r->map.n_angle * r->map.n_cadence * PS_N_GEN,
                                  sizeof(uint16_t));
    if (r->map_q == NULL) {
        snprintf(msg, msg_size, "out of memory for the map");
        return PS_ERR_ARG;
    }
    r->map.u_q = r->map_q;
    rc = ps_table_map_build(&r->map, tf->crank_rad, tf->cadence_rpm, tf->u_q, tf->n_steps,
                            r->map_q);
    if (rc != PS_OK) {
        snprintf(msg, msg_size, "%s%s", ps_strerror(rc),
                 rc == PS_ERR_RANGE ? " (the trajectory must complete one revolution)" : "");
    }
    return rc;
}

int ps_replay_open(ps_replay *r, const char *spec, ps_model_kind model, ps_params *p, int force,
                   int *warned, char *msg, size_t msg_size)
{
    memset(r, 0, sizeof *r);
    *warned = 0;
    msg[0] = '\0';
    r->name = spec;
    if (strcmp(spec, "builtin") == 0) {
        const ps_table *t = ps_table_builtin(model);
        const ps_table_map *m = ps_table_builtin_map(model);
        uint64_t h;
        if (t == NULL) {
            snprintf(msg, msg_size, "this build has no built-in table for the %s model",
                     ps_table_model_name(model));
            return PS_ERR_UNKNOWN;
        }
        if (ps_table_foot_conflict(p, t->foot_r_rad, t->foot_l_rad, msg, msg_size)) {
            char m2[512];
            snprintf(m2, sizeof m2, "builtin: %s", msg);
            snprintf(msg, msg_size, "%s", m2);
            return PS_ERR_MISMATCH;
        }
        r->builtin = 1;
        r->table = *t;
        p->init_foot_angle_r_rad = t->foot_r_rad;
        p->init_foot_angle_l_rad = t->foot_l_rad;
        h = ps_table_params_hash(p, model);
        if (h != t->param_hash) {
            snprintf(msg, msg_size,
                     "builtin: parameter hash mismatch: the built-in table was optimised for "
                     "parameters with hash 0x%016" PRIx64 ", the parameters in use hash to "
                     "0x%016" PRIx64 "%s",
                     t->param_hash, h,
                     force ? " (--force: replaying anyway; the result is not the optimum of "
                             "these parameters)"
                           : " (--force replays it anyway)");
            if (!force) {
                return PS_ERR_MISMATCH;
            }
            *warned = 1;
        }
        if (m != NULL) {
            r->map = *m;
            r->have_map = 1;
        }
    } else {
        ps_table_file tf;
        const int rc = ps_table_file_load(spec, &tf, msg, msg_size);
        if (rc != PS_OK) {
            return rc;
        }
        return ps_replay_open_file(r, &tf, spec, model, p, force, warned, msg, msg_size);
    }
    r->player.time = &r->table;
    r->player.map = r->have_map ? &r->map : NULL;
    return PS_OK;
}

int ps_replay_open_file(ps_replay *r, ps_table_file *tf, const char *spec, ps_model_kind model,
                        ps_params *p, int force, int *warned, char *msg, size_t msg_size)
{
    memset(r, 0, sizeof *r);
    *warned = 0;
    msg[0] = '\0';
    r->name = spec;
    r->tf = *tf; /* taken over: ps_replay_close frees it */
    memset(tf, 0, sizeof *tf);
    {
        char m2[1024];
        int rc = ps_table_file_match(&r->tf, model, p, force, warned, m2, sizeof m2);
        if (rc != PS_OK || *warned) {
            snprintf(msg, msg_size, "%s: %s", spec, m2);
        }
        if (rc != PS_OK) {
            ps_replay_close(r);
            return rc;
        }
        ps_table_file_view(&r->tf, &r->table);
        if (r->tf.rounded_u > 0) {
            snprintf(r->note, sizeof r->note,
                     "%.300s: %zu excitations were not multiples of 2^-15 and were rounded",
                     spec, r->tf.rounded_u);
        }
        r->have_map = build_file_map(r, m2, sizeof m2) == PS_OK;
        if (!r->have_map) {
            const size_t used = strlen(r->note);
            snprintf(r->note + used, sizeof r->note - used,
                     "%s%.250s: no crank-angle x cadence map: %.150s; the replay ends with the "
                     "table (%" PRIu32 " steps)",
                     used > 0 ? "; " : "", spec, m2, r->tf.n_steps);
        }
    }
    r->player.time = &r->table;
    r->player.map = r->have_map ? &r->map : NULL;
    return PS_OK;
}

int ps_replay_u(const ps_replay *r, const ps_outputs *now, double u[PS_N_GEN])
{
    return ps_table_player_u(&r->player, now, u);
}

void ps_replay_close(ps_replay *r)
{
    if (!r->builtin) {
        ps_table_file_free(&r->tf);
    }
    free(r->map_q);
    r->map_q = NULL;
}

int ps_replay_row_differs(const ps_replay *r, uint32_t k, const ps_outputs *o, double *want,
                          double *got)
{
    const ps_table_file *tf = &r->tf;
    const size_t nj = (size_t)PS_N_JOINT;
    if (r->builtin || tf->act == NULL || k > tf->n_steps) {
        return -1;
    }
    if (k < tf->n_steps) {
        int i;
        for (i = 0; i < PS_N_GEN; i++) {
            if (tf->act[(size_t)k * PS_N_GEN + (size_t)i] !=
                ps_table_written_value(o->activation[i])) {
                *want = tf->act[(size_t)k * PS_N_GEN + (size_t)i];
                *got = o->activation[i];
                return 1 + PS_N_GEN + i;
            }
        }
        for (i = 0; i < PS_N_JOINT; i++) {
            if (tf->torque_Nm[(size_t)k * nj + (size_t)i] !=
                ps_table_written_value(o->active_torque_Nm[i])) {
                *want = tf->torque_Nm[(size_t)k * nj + (size_t)i];
                *got = o->active_torque_Nm[i];
                return 1 + 2 * PS_N_GEN + i;
            }
        }
    }
    if (tf->crank_rad[k] != ps_table_written_value(o->crank_angle_rad)) {
        *want = tf->crank_rad[k];
        *got = o->crank_angle_rad;
        return PS_TABLE_FILE_COLUMNS - 2;
    }
    if (tf->cadence_rpm[k] != ps_table_written_value(o->cadence_rpm)) {
        *want = tf->cadence_rpm[k];
        *got = o->cadence_rpm;
        return PS_TABLE_FILE_COLUMNS - 1;
    }
    return -1;
}
