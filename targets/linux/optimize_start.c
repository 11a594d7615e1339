/*
 * optimize_start.c - a search's policy in a table file and back
 * (optimize_start.h).
 */
#include "optimize_start.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "optimize_stage.h"
#include "pedalsim/error.h"

/* the table format's limits are the policy's */
typedef char ps_start_nodes_match[PS_TABLE_POLICY_MAX_NODES == PS_POLICY_MAX_NODES ? 1 : -1];
typedef char ps_start_globals_match[PS_TABLE_POLICY_GLOBALS == PS_POLICY_N_GLOBAL ? 1 : -1];
typedef char ps_start_values_match[PS_TABLE_POLICY_NODE_VALUES == 3 * PS_N_GEN ? 1 : -1];

void ps_opt_policy_to_table(const ps_policy *pol, ps_table_policy *out)
{
    double v[PS_OPT_MAX_DIM];
    const size_t per_node = (size_t)(pol->lay.mirrored ? 6 : 12) * 3u;
    int k, i;
    memset(out, 0, sizeof *out);
    ps_policy_pack(pol, v);
    out->present = 1;
    out->axis = pol->lay.axis == PS_POLICY_AXIS_CADENCE ? 1 : 0;
    out->mirrored = pol->lay.mirrored;
    out->n_nodes = pol->lay.n_nodes;
    for (i = 0; i < PS_TABLE_POLICY_GLOBALS; i++) {
        out->global[i] = v[i];
    }
    for (k = 0; k < pol->lay.n_nodes; k++) {
        out->node[k] = pol->lay.node[k];
        for (i = 0; i < (int)per_node; i++) {
            out->value[k][i] = v[(size_t)PS_POLICY_N_GLOBAL + (size_t)k * per_node + (size_t)i];
        }
    }
}

int ps_opt_policy_from_table(const ps_table_file *tf, ps_model_kind model, double duration_s,
                             ps_policy *out, char *msg, size_t msg_size)
{
    const ps_table_policy *tp = &tf->policy;
    ps_policy_layout lay;
    double v[PS_OPT_MAX_DIM];
    size_t per_node;
    int k, i;
    if (tf->model != model) {
        snprintf(msg, msg_size, "the table is for the %s model, not %s",
                 ps_table_model_name(tf->model), ps_table_model_name(model));
        return PS_ERR_MISMATCH;
    }
    if (!tp->present) {
        snprintf(msg, msg_size,
                 "the table has no policy lines (it was written before tables carried the "
                 "policy they were made from): it cannot start a search; make it again with "
                 "pedalsim optimize");
        return PS_ERR_FORMAT;
    }
    if (tp->axis != 0) {
        snprintf(msg, msg_size, "the table's policy has nodes in cadence; a search starts "
                                "from a policy with nodes in time");
        return PS_ERR_FORMAT;
    }
    /* one node: the same excitation windows all along (the phased
     * policy of a search interrupted early), valid for any horizon */
    if (tp->n_nodes > 1 && tp->node[0] != 0.0) {
        /* no --duration mends a first node away from 0 */
        snprintf(msg, msg_size,
                 "the table's policy starts at %.17g s: a search's policy has its first node "
                 "at 0 s (an edited or foreign table?)",
                 tp->node[0]);
        return PS_ERR_FORMAT;
    }
    if (tp->n_nodes > 1 &&
        !(fabs(tp->node[tp->n_nodes - 1] - duration_s) <= 1e-9 * duration_s)) {
        snprintf(msg, msg_size,
                 "the table's policy spans %.17g .. %.17g s, the search 0 .. %.17g s: give "
                 "--duration %.17g or a table made for this horizon",
                 tp->node[0], tp->node[tp->n_nodes - 1], duration_s, tp->node[tp->n_nodes - 1]);
        return PS_ERR_MISMATCH;
    }
    memset(&lay, 0, sizeof lay);
    lay.axis = PS_POLICY_AXIS_TIME;
    lay.mirrored = tp->mirrored;
    lay.n_nodes = tp->n_nodes;
    for (k = 0; k < tp->n_nodes; k++) {
        lay.node[k] = tp->node[k];
    }
    per_node = (size_t)(tp->mirrored ? 6 : 12) * 3u;
    for (i = 0; i < PS_TABLE_POLICY_GLOBALS; i++) {
        v[i] = tp->global[i];
    }
    for (k = 0; k < tp->n_nodes; k++) {
        for (i = 0; i < (int)per_node; i++) {
            v[(size_t)PS_POLICY_N_GLOBAL + (size_t)k * per_node + (size_t)i] = tp->value[k][i];
        }
    }
    ps_policy_unpack(&lay, v, out);
    return PS_OK;
}
