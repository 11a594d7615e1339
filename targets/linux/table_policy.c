/*
 * table_policy.c - the policy lines of an optimal-table file (table_io.h
 * "Policy"; contract in table_policy.h).
 */
#include "table_policy.h"

#include <stdio.h>
#include <string.h>

#include "num_parse.h"

#define MAX_TOKENS (PS_TABLE_POLICY_NODE_VALUES + 1)

/* Splits s in place at single blanks into at most max tokens; the count,
 * or -1 (an empty token: a leading, trailing or doubled blank, or more
 * than max tokens). */
static int split(char *s, char **tok, int max)
{
    int n = 0;
    for (;;) {
        char *blank = strchr(s, ' ');
        if (*s == '\0' || *s == ' ' || n == max) {
            return -1;
        }
        tok[n++] = s;
        if (blank == NULL) {
            return n;
        }
        *blank = '\0';
        s = blank + 1;
    }
}

static int number(const char *tok, int index, double *v, char *why, size_t why_size)
{
    const int rc = ps_num_double(tok, v);
    if (rc != PS_NUM_OK) {
        snprintf(why, why_size, "value %d: %s: '%.40s'", index,
                 rc == PS_NUM_NONFINITE ? "not finite"
                 : rc == PS_NUM_TINY    ? "below the smallest normal double (2.2e-308)"
                                        : "not a number",
                 tok);
        return -1;
    }
    return 0;
}

int ps_table_policy_head(char *val, ps_table_policy *pol, char *why, size_t why_size)
{
    char *tok[3 + PS_TABLE_POLICY_GLOBALS];
    long n_nodes = 0;
    int i;
    memset(pol, 0, sizeof *pol);
    if (split(val, tok, 3 + PS_TABLE_POLICY_GLOBALS) != 3 + PS_TABLE_POLICY_GLOBALS) {
        snprintf(why, why_size,
                 "expected 'AXIS LEGS NODES' and %d numbers separated by single blanks",
                 PS_TABLE_POLICY_GLOBALS);
        return -1;
    }
    if (strcmp(tok[0], "time") == 0) {
        pol->axis = 0;
    } else if (strcmp(tok[0], "cadence") == 0) {
        pol->axis = 1;
    } else {
        snprintf(why, why_size, "axis '%.20s': expected time or cadence", tok[0]);
        return -1;
    }
    if (strcmp(tok[1], "mirrored") == 0) {
        pol->mirrored = 1;
    } else if (strcmp(tok[1], "free") != 0) {
        snprintf(why, why_size, "legs '%.20s': expected mirrored or free", tok[1]);
        return -1;
    }
    if (ps_num_long(tok[2], 1, PS_TABLE_POLICY_MAX_NODES, &n_nodes) != PS_NUM_OK) {
        snprintf(why, why_size, "nodes '%.20s': expected a whole number in [1, %d]", tok[2],
                 PS_TABLE_POLICY_MAX_NODES);
        return -1;
    }
    pol->n_nodes = (int)n_nodes;
    for (i = 0; i < PS_TABLE_POLICY_GLOBALS; i++) {
        if (number(tok[3 + i], 4 + i, &pol->global[i], why, why_size) != 0) {
            return -1;
        }
    }
    pol->present = 1;
    return 0;
}

int ps_table_policy_node(char *val, ps_table_policy *pol, int *n_seen, char *why,
                         size_t why_size)
{
    char *tok[MAX_TOKENS];
    const int per_node = (pol->mirrored ? 6 : 12) * 3;
    const int k = *n_seen;
    int n, i;
    if (!pol->present) {
        snprintf(why, why_size, "a policy_node line without a policy line before it");
        return -1;
    }
    if (k >= pol->n_nodes) {
        snprintf(why, why_size, "more policy_node lines than the policy's %d nodes",
                 pol->n_nodes);
        return -1;
    }
    n = split(val, tok, MAX_TOKENS);
    if (n != 1 + per_node) {
        snprintf(why, why_size,
                 "expected the node and %d values (%s legs) separated by single blanks",
                 per_node, pol->mirrored ? "mirrored" : "free");
        return -1;
    }
    if (number(tok[0], 1, &pol->node[k], why, why_size) != 0) {
        return -1;
    }
    if (k > 0 && !(pol->node[k] > pol->node[k - 1])) {
        snprintf(why, why_size, "node %.17g is not above the previous node %.17g",
                 pol->node[k], pol->node[k - 1]);
        return -1;
    }
    for (i = 0; i < per_node; i++) {
        if (number(tok[1 + i], 2 + i, &pol->value[k][i], why, why_size) != 0) {
            return -1;
        }
    }
    *n_seen = k + 1;
    return 0;
}

void ps_table_policy_write(FILE *f, const ps_table_policy *pol)
{
    const int per_node = (pol->mirrored ? 6 : 12) * 3;
    int k, i;
    if (!pol->present) {
        return;
    }
    fprintf(f, "# policy: %s %s %d", pol->axis == 0 ? "time" : "cadence",
            pol->mirrored ? "mirrored" : "free", pol->n_nodes);
    for (i = 0; i < PS_TABLE_POLICY_GLOBALS; i++) {
        fprintf(f, " %.17g", pol->global[i]);
    }
    fputc('\n', f);
    for (k = 0; k < pol->n_nodes; k++) {
        fprintf(f, "# policy_node: %.17g", pol->node[k]);
        for (i = 0; i < per_node; i++) {
            fprintf(f, " %.17g", pol->value[k][i]);
        }
        fputc('\n', f);
    }
}
