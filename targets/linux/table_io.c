/*
 * table_io.c - optimal-table files: allocation, writing, column names and
 * the model/parameter match (format in table_io.h; the loader is
 * table_load.c).
 */
#include "table_io.h"

#include <float.h>
#include <inttypes.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "out_file.h"
#include "pedalsim/error.h"
#include "pedalsim/rk.h"
#include "table_policy.h"

/* the joint count as a size (the macro multiplies ints) */
#define N_JOINT ((size_t)PS_N_JOINT)

const char *ps_table_column_name(int c)
{
    static const char *const names[PS_TABLE_FILE_COLUMNS] = {
        "t_s",
        "u_r_hip_ext", "u_r_hip_flex", "u_r_knee_ext", "u_r_knee_flex", "u_r_ankle_pf",
        "u_r_ankle_df", "u_l_hip_ext", "u_l_hip_flex", "u_l_knee_ext", "u_l_knee_flex",
        "u_l_ankle_pf", "u_l_ankle_df",
        "a_r_hip_ext", "a_r_hip_flex", "a_r_knee_ext", "a_r_knee_flex", "a_r_ankle_pf",
        "a_r_ankle_df", "a_l_hip_ext", "a_l_hip_flex", "a_l_knee_ext", "a_l_knee_flex",
        "a_l_ankle_pf", "a_l_ankle_df",
        "tau_r_hip_Nm", "tau_r_knee_Nm", "tau_r_ankle_Nm", "tau_l_hip_Nm", "tau_l_knee_Nm",
        "tau_l_ankle_Nm",
        "crank_angle_rad", "cadence_rpm"};
    return c >= 0 && c < PS_TABLE_FILE_COLUMNS ? names[c] : NULL;
}

const char *ps_table_model_name(ps_model_kind m)
{
    switch (m) {
    case PS_MODEL_ERGOMETER:
        return "ergometer";
    case PS_MODEL_TRACK:
        return "track";
    case PS_MODEL_TRAINER:
        return "trainer";
    default:
        return "unknown";
    }
}

void ps_table_file_free(ps_table_file *tf)
{
    free(tf->t_s);
    free(tf->u);
    free(tf->u_q);
    free(tf->act);
    free(tf->torque_Nm);
    free(tf->crank_rad);
    free(tf->cadence_rpm);
    memset(tf, 0, sizeof *tf);
}

int ps_table_file_alloc(ps_table_file *tf, uint32_t n_steps)
{
    const size_t n = n_steps;
    memset(tf, 0, sizeof *tf);
    tf->n_steps = n_steps;
    tf->t_s = (double *)calloc(n, sizeof(double));
    tf->u = (double *)calloc(n * PS_N_GEN, sizeof(double));
    tf->u_q = (uint16_t *)calloc(n * PS_N_GEN, sizeof(uint16_t));
    tf->act = (double *)calloc(n * PS_N_GEN, sizeof(double));
    tf->torque_Nm = (double *)calloc(n * N_JOINT, sizeof(double));
    tf->crank_rad = (double *)calloc(n + 1u, sizeof(double));
    tf->cadence_rpm = (double *)calloc(n + 1u, sizeof(double));
    if (tf->t_s == NULL || tf->u == NULL || tf->u_q == NULL || tf->act == NULL ||
        tf->torque_Nm == NULL || tf->crank_rad == NULL || tf->cadence_rpm == NULL) {
        ps_table_file_free(tf);
        return -1;
    }
    tf->n_steps = n_steps;
    return 0;
}

void ps_table_file_view(const ps_table_file *tf, ps_table *t)
{
    t->model = tf->model;
    t->param_hash = tf->param_hash;
    t->dt_s = tf->dt_s;
    t->rk_method = tf->rk_method;
    t->n_steps = tf->n_steps;
    t->foot_r_rad = tf->foot_r_rad;
    t->foot_l_rad = tf->foot_l_rad;
    t->distance_m = tf->distance_m;
    t->u_q = tf->u_q;
}

/* A trajectory value below the normal double range (an activation decaying
 * for tens of seconds, or with a short deactivation time) is written as 0:
 * the reader refuses subnormal numbers (num_parse.h), and the file must
 * load again. */
double ps_table_written_value(double v)
{
    return v != 0.0 && fabs(v) < DBL_MIN ? 0.0 : v;
}

int ps_table_file_write(const char *path, const ps_table_file *tf, char *msg, size_t msg_size)
{
    ps_out out;
    FILE *f;
    uint32_t k;
    int c;
    const ps_rk_tableau *tab = ps_rk_tableau_get(tf->rk_method);
    if (ps_out_open(&out, path, msg, msg_size) != 0) {
        return -1;
    }
    f = out.f;
    fprintf(f, "# pedalsim-table v1\n");
    fprintf(f, "# model: %s\n", ps_table_model_name(tf->model));
    fprintf(f, "# param_hash: 0x%016" PRIx64 "\n", tf->param_hash);
    fprintf(f, "# dt_s: %.17g\n", tf->dt_s);
    fprintf(f, "# rk: %s\n", tab != NULL ? tab->name : "unknown");
    fprintf(f, "# steps: %" PRIu32 "\n", tf->n_steps);
    fprintf(f, "# init_foot_angle_r_rad: %.17g\n", tf->foot_r_rad);
    fprintf(f, "# init_foot_angle_l_rad: %.17g\n", tf->foot_l_rad);
    fprintf(f, "# distance_m: %.17g\n", tf->distance_m);
    fprintf(f, "# end_crank_angle_rad: %.17g\n", tf->end_crank_rad);
    fprintf(f, "# end_cadence_rpm: %.17g\n", tf->end_cadence_rpm);
    if (tf->have_seed) {
        fprintf(f, "# seed: %" PRIu64 "\n", tf->seed);
    }
    if (tf->solver[0] != '\0') {
        fprintf(f, "# solver: %s\n", tf->solver);
    }
    ps_table_policy_write(f, &tf->policy);
    for (c = 0; c < PS_TABLE_FILE_COLUMNS; c++) {
        fprintf(f, "%s%s", c > 0 ? "," : "", ps_table_column_name(c));
    }
    fputc('\n', f);
    for (k = 0; k < tf->n_steps; k++) {
        const size_t r = k;
        fprintf(f, "%.17g", tf->t_s[r]);
        for (c = 0; c < PS_N_GEN; c++) {
            fprintf(f, ",%.17g", (double)tf->u_q[r * PS_N_GEN + (size_t)c] / PS_TABLE_U_SCALE);
        }
        for (c = 0; c < PS_N_GEN; c++) {
            fprintf(f, ",%.17g", ps_table_written_value(tf->act[r * PS_N_GEN + (size_t)c]));
        }
        for (c = 0; c < PS_N_JOINT; c++) {
            fprintf(f, ",%.17g", ps_table_written_value(tf->torque_Nm[r * N_JOINT + (size_t)c]));
        }
        fprintf(f, ",%.17g,%.17g\n", ps_table_written_value(tf->crank_rad[r]),
                ps_table_written_value(tf->cadence_rpm[r]));
    }
    return ps_out_commit(&out, msg, msg_size);
}

/* The map rows a cadence step needs to reach cmax (one row above it). */
static double map_rows(double cmax, double cadence_step_rpm)
{
    return ceil(cmax / cadence_step_rpm) + 2.0;
}

/* The smallest cadence step, written with 6 significant digits, whose map
 * reaches cmax within PS_TABLE_MAX_CADENCE rows, as the text `text` (what
 * a user would give to --cadence-step: the suggestion must be accepted
 * as printed, so it is rounded up, never to the nearest). */
static void covering_step(double cmax, char *text, size_t size)
{
    double s = cmax / (double)(PS_TABLE_MAX_CADENCE - 2u);
    int i;
    for (i = 0; i < 10; i++) {
        double v;
        snprintf(text, size, "%.6g", s);
        v = strtod(text, NULL);
        if (!(v > 0.0) || map_rows(cmax, v) <= (double)PS_TABLE_MAX_CADENCE) {
            return;
        }
        s = v + pow(10.0, floor(log10(v)) - 5.0); /* one unit in the 6th digit up */
    }
}

int ps_table_file_map_grid(const ps_table_file *tf, double angle_step_deg,
                           double cadence_step_rpm, ps_table_map *m, char *msg, size_t msg_size)
{
    double cols, cmax = 0.0, rows;
    uint32_t k;
    if (!(angle_step_deg >= PS_TABLE_ANGLE_STEP_MIN_DEG &&
          angle_step_deg <= PS_TABLE_ANGLE_STEP_MAX_DEG)) {
        snprintf(msg, msg_size, "angle step %g deg outside [%g, %g]", angle_step_deg,
                 PS_TABLE_ANGLE_STEP_MIN_DEG, PS_TABLE_ANGLE_STEP_MAX_DEG);
        return PS_ERR_RANGE;
    }
    cols = 360.0 / angle_step_deg;
    if (fabs(cols - floor(cols + 0.5)) > 1e-9) {
        snprintf(msg, msg_size, "angle step %g deg does not divide 360", angle_step_deg);
        return PS_ERR_RANGE;
    }
    if (!(cadence_step_rpm >= PS_TABLE_CADENCE_STEP_MIN_RPM &&
          cadence_step_rpm <= PS_TABLE_CADENCE_STEP_MAX_RPM)) {
        snprintf(msg, msg_size, "cadence step %g rpm outside [%g, %g]", cadence_step_rpm,
                 PS_TABLE_CADENCE_STEP_MIN_RPM, PS_TABLE_CADENCE_STEP_MAX_RPM);
        return PS_ERR_RANGE;
    }
    for (k = 0; k <= tf->n_steps; k++) {
        if (tf->cadence_rpm[k] > cmax) { /* also skips NaN; the loader refuses it */
            cmax = tf->cadence_rpm[k];
        }
    }
    rows = map_rows(cmax, cadence_step_rpm);
    if (!(rows <= (double)PS_TABLE_MAX_CADENCE)) {
        char covers[32];
        covering_step(cmax, covers, sizeof covers);
        snprintf(msg, msg_size,
                 "cadence step %g rpm needs %.0f map rows to reach the trajectory's highest "
                 "cadence %.6g rpm; the map holds at most %u rows, which cover up to %g rpm at "
                 "this step (a step of at least %s rpm covers this table)",
                 cadence_step_rpm, rows, cmax, PS_TABLE_MAX_CADENCE,
                 (double)(PS_TABLE_MAX_CADENCE - 2u) * cadence_step_rpm, covers);
        return PS_ERR_RANGE;
    }
    m->n_angle = (uint32_t)floor(cols + 0.5); /* in [2, 3600] */
    m->n_cadence = (uint32_t)rows;            /* in [2, PS_TABLE_MAX_CADENCE] */
    m->cadence_step_rpm = cadence_step_rpm;
    return PS_OK;
}

/* 1 (msg set) when a table's initial foot angle is outside its
 * parameter's range, which no --force can replay. */
static int foot_out_of_range(const char *name, const char *side, double v, char *msg,
                             size_t msg_size)
{
    const ps_param_desc *d = ps_params_find(name);
    if (d == NULL || ps_params_check_value(d, v) == PS_OK) {
        return 0;
    }
    snprintf(msg, msg_size,
             "the table's initial %s foot angle (%s) %.17g rad is outside the parameter's "
             "range [%g, %g] rad",
             side, name, v, d->min, d->max);
    return 1;
}

int ps_table_foot_conflict(const ps_params *p, double foot_r_rad, double foot_l_rad, char *msg,
                           size_t msg_size)
{
    ps_params d;
    int side;
    ps_params_default(&d);
    for (side = 0; side < 2; side++) {
        const double have = side == 0 ? p->init_foot_angle_r_rad : p->init_foot_angle_l_rad;
        const double def = side == 0 ? d.init_foot_angle_r_rad : d.init_foot_angle_l_rad;
        const double want = side == 0 ? foot_r_rad : foot_l_rad;
        if (have != def && have != want) {
            snprintf(msg, msg_size,
                     "the parameters set %s = %.15g rad, the table's initial %s foot angle is "
                     "%.15g rad: a table brings its own initial foot angles (leave the "
                     "parameter out)",
                     side == 0 ? "init_foot_angle_r_rad" : "init_foot_angle_l_rad", have,
                     side == 0 ? "right" : "left", want);
            return 1;
        }
    }
    return 0;
}

int ps_table_file_match(const ps_table_file *tf, ps_model_kind model, ps_params *p, int force,
                        int *warned, char *msg, size_t msg_size)
{
    uint64_t h;
    *warned = 0;
    if (msg_size > 0) {
        msg[0] = '\0';
    }
    if (tf->model != model) {
        snprintf(msg, msg_size, "the table is for the %s model, not %s",
                 ps_table_model_name(tf->model), ps_table_model_name(model));
        return PS_ERR_MISMATCH;
    }
    if (foot_out_of_range("init_foot_angle_r_rad", "right", tf->foot_r_rad, msg, msg_size) ||
        foot_out_of_range("init_foot_angle_l_rad", "left", tf->foot_l_rad, msg, msg_size)) {
        return PS_ERR_RANGE;
    }
    if (ps_table_foot_conflict(p, tf->foot_r_rad, tf->foot_l_rad, msg, msg_size)) {
        return PS_ERR_MISMATCH;
    }
    p->init_foot_angle_r_rad = tf->foot_r_rad;
    p->init_foot_angle_l_rad = tf->foot_l_rad;
    h = ps_table_params_hash(p, model);
    if (h != tf->param_hash) {
        snprintf(msg, msg_size,
                 "parameter hash mismatch: the table was optimised for parameters with hash "
                 "0x%016" PRIx64 ", the parameters in use hash to 0x%016" PRIx64 "%s",
                 tf->param_hash, h,
                 force ? " (--force: taken anyway; its replay is not the optimum of these "
                         "parameters)"
                       : " (another rider/bicycle/model version; --force replays it anyway)");
        if (!force) {
            return PS_ERR_MISMATCH;
        }
        *warned = 1;
    }
    return PS_OK;
}
