/*
 * optimize_report.h - the result of `pedalsim optimize`: the final
 * trajectory rendered as a table file, and its summary (targets/linux).
 *
 * ps_opt_report_make() simulates the best policy once more at the table's
 * dt with the excitations rounded to the table resolution (table.h): that
 * trajectory IS the table (its distance is the table's objective, so a
 * replay reproduces it exactly). It also evaluates the best policy of the
 * phased stage at the same dt, so the refinement's gain is measured under
 * the same conditions, and collects the figures of the summary.
 *
 * The refinement's gain (refinement_gain_pct) compares distances: the
 * answer's over the phased policy's (each one's joint-bound penalty is in
 * its score, printed beside it); "-" when the phased trajectory fails or
 * its distance is not positive (a percentage of it would mean nothing).
 * When no stage after the phased ones ran (an interrupt) the phased
 * solution is the answer itself: gain 0. A search started from a table's
 * policy (optimize --start) has no phased stage: the gain is then over
 * the start policy under the parameters in use (start_solution_m).
 *
 * After each stage's line (stage_N), a stage with look-ahead windows
 * (optimize_stage.h) has a stage_N_lookahead line: how far the surrogate
 * was from the full scores of the calibration candidates it had not been
 * fitted to (rms, m), against their rms spread about the incumbent's full
 * score, and the worst window's ratio of the two (where it is, sweep and
 * window from 1). A ratio well below 1 means the surrogate ranked the
 * window's candidates nearly as full runs would have.
 */
#ifndef PS_OPTIMIZE_REPORT_H
#define PS_OPTIMIZE_REPORT_H

#include <stdint.h>
#include <stdio.h>

#include "optimize_plan.h"
#include "optimize_start.h"
#include "table_io.h"

typedef struct {
    ps_table_file table;
    ps_opt_result final_r;        /* the table's trajectory (rounded u)         */
    ps_opt_result phased_r;       /* the phased stage's best at dt (rounded u);
                                     the answer's own when no later stage ran;
                                     with a start table: the start policy's    */
    int from_start;               /* the search started from a table's policy   */
    double check_m;               /* the finer parametrisation's best at dt     */
    int have_check;
    int check_interrupted;        /* the check stopped by an interrupt: its
                                     gain decides nothing                    */
    long check_gens, check_max_gens;
    long check_full_gens;         /* the same check's generations at --budget 1 */
    int check_reduced;            /* cut by --budget: a gain below 0.5 %
                                     decides nothing                          */
    double peak_power_W, peak_torque_Nm, end_cadence_rpm, end_speed_m_s;
    double joint_min_rad[PS_N_JOINT], joint_max_rad[PS_N_JOINT];
    int n_stages;
    ps_opt_stage_result stages[PS_PLAN_MAX_STAGES + 1];
    const char *stage_names[PS_PLAN_MAX_STAGES + 1];
    int stage_dims[PS_PLAN_MAX_STAGES + 1];
    double stage_dt[PS_PLAN_MAX_STAGES + 1];
    double elapsed_s, cpu_s;      /* wall and CPU time to the solution     */
    double load_avg;              /* 1-minute load average at the end      */
    int threads, interrupted;
    ps_model_kind model;
} ps_opt_report;

/* Renders best on pb (at pb's dt) into rep->table and fills the summary.
 * res[0 .. n_run - 1] are the stages run, every one filled in (the last is
 * the check stage when have_check; after an interrupt, the last is the
 * interrupted one). interrupted: the answer's search was interrupted (the
 * table says so); a check stage that was (stop -1) is reported as
 * undecided. threads: the threads that actually ran. start: NULL, or the
 * table the search started from (optimize --start; named in the solver
 * line). The table gets best's policy lines. Returns 0, or -1 with msg
 * (out of memory, the final simulation failed). */
int ps_opt_report_make(ps_opt_report *rep, const ps_opt_problem *pb, const ps_policy *best,
                       const ps_opt_plan *plan, const ps_opt_stage_result *res, int n_run,
                       int have_check, int interrupted, uint64_t seed, int threads,
                       double elapsed_s, double cpu_s, const ps_opt_start_info *start,
                       char *msg, size_t msg_size);

/* The score (distance less the joint-bound penalty, table.h's objective)
 * of pol under the table's conditions: pb's dt and full penalty, the
 * excitations rounded to the table resolution; what the table rendered
 * from pol would score. One simulation of pb->n_steps steps, no heap. */
double ps_opt_table_score(const ps_opt_problem *pb, const ps_policy *pol);

/* Prints the summary (key = value lines) to f. */
void ps_opt_report_print(FILE *f, const ps_opt_report *rep, const char *out_path);

void ps_opt_report_free(ps_opt_report *rep);

#endif /* PS_OPTIMIZE_REPORT_H */
