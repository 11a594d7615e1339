/*
 * table_policy.h - the policy lines of an optimal-table file (format in
 * table_io.h, "Policy"): parsed by table_load.c, written by table_io.c
 * (targets/linux, internal to the table I/O).
 */
#ifndef PS_TABLE_POLICY_H
#define PS_TABLE_POLICY_H

#include <stddef.h>
#include <stdio.h>

#include "table_io.h"

/* The value of "# policy: ..." (modified in place: split at its blanks)
 * into *pol (present = 1, no nodes yet). 0, or -1 with why set. */
int ps_table_policy_head(char *val, ps_table_policy *pol, char *why, size_t why_size);

/* The value of one "# policy_node: ..." line: node *n_seen of the policy
 * given by ps_table_policy_head; *n_seen is then incremented. 0, or -1
 * with why set (no policy line before it, one node too many, a wrong
 * count of values, a node not above the previous one, a bad number). */
int ps_table_policy_node(char *val, ps_table_policy *pol, int *n_seen, char *why,
                         size_t why_size);

/* Writes the policy and policy_node lines of pol (nothing when
 * pol->present is 0). */
void ps_table_policy_write(FILE *f, const ps_table_policy *pol);

#endif /* PS_TABLE_POLICY_H */
