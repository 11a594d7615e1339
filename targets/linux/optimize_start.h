/*
 * optimize_start.h - a search's policy kept in, and resumed from, an
 * optimal-table file (`pedalsim optimize --start TABLE`, targets/linux).
 *
 * A table written by `pedalsim optimize` carries the policy it was made
 * from (table_io.h, "Policy"). `--start TABLE` resumes the search from
 * that policy instead of the built-in windows: the plan's global opening
 * (the phased chains and the coarse time-node stages, whose job is to find
 * a basin) is skipped and the refinement runs from the start policy
 * (ps_opt_plan_from_start, optimize_plan.h). Meant for recomputing a table
 * after a change of the rider or bicycle (a parameter file), where the old
 * answer lies in or near the new answer's basin.
 */
#ifndef PS_OPTIMIZE_START_H
#define PS_OPTIMIZE_START_H

#include <stddef.h>
#include <stdint.h>

#include "optimize_policy.h"
#include "table_io.h"

/* Where a search started when not from the built-in windows: the start
 * table's policy (resampled or not) and what identifies that table. */
typedef struct {
    const ps_policy *policy;
    uint64_t param_hash;    /* the start table's parameter hash */
    double distance_m;      /* the start table's objective      */
} ps_opt_start_info;

/* The policy lines of a table (present = 1) from pol. */
void ps_opt_policy_to_table(const ps_policy *pol, ps_table_policy *out);

/* The start of a search from a loaded table tf: its policy, checked for
 * the search's model and horizon. PS_OK, or an error with msg (the caller
 * prefixes the path): PS_ERR_MISMATCH for a table of another model or a
 * policy of several nodes whose first is not at 0 or whose last is not at
 * duration_s (the policy spans another horizon; a policy of one node,
 * constant in time, fits any); PS_ERR_FORMAT for a table without policy
 * lines (written before tables carried them: make it again) or a policy
 * on the cadence axis. */
int ps_opt_policy_from_table(const ps_table_file *tf, ps_model_kind model, double duration_s,
                             ps_policy *out, char *msg, size_t msg_size);

#endif /* PS_OPTIMIZE_START_H */
