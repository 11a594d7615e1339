/*
 * table_load.c - loading and validating an optimal-table file (format and
 * the list of checks in table_io.h).
 */
#include <errno.h>
#include <inttypes.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "pedalsim/error.h"
#include "pedalsim/rk.h"
#include "num_parse.h"
#include "table_io.h"
#include "table_policy.h"
#include "text_line.h"

/* the joint count as a size (the macro multiplies ints) */
#define N_JOINT ((size_t)PS_N_JOINT)

#define LINE_MAX_LEN 8192 /* with the NUL: "line over 8191 characters" below */

/* Required header keys, in the order they are checked for presence. */
enum {
    K_MODEL,
    K_HASH,
    K_DT,
    K_RK,
    K_STEPS,
    K_FOOT_R,
    K_FOOT_L,
    K_DISTANCE,
    K_END_CRANK,
    K_END_CADENCE,
    K_SEED,
    K_SOLVER,
    K_COUNT
};

static const char *const key_names[K_COUNT] = {
    "model",  "param_hash",           "dt_s",
    "rk",     "steps",                "init_foot_angle_r_rad",
    "init_foot_angle_l_rad",          "distance_m",
    "end_crank_angle_rad",            "end_cadence_rpm",
    "seed",   "solver"};

typedef struct {
    const char *path;
    long line;
    char *msg;
    size_t msg_size;
    long key_line[K_COUNT]; /* the line of each header key seen */
    long policy_line;       /* the policy line (0: none yet)      */
    int policy_nodes;       /* policy_node lines read             */
} loader;

static int fail(const loader *ld, const char *fmt, ...)
{
    char what[512];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(what, sizeof what, fmt, ap);
    va_end(ap);
    snprintf(ld->msg, ld->msg_size, "%s:%ld: %s", ld->path, ld->line, what);
    return PS_ERR_FORMAT;
}

/* Whole-string decimal number (num_parse.h): 0; -1 not a number; -2 not
 * finite (inf, nan, beyond the double range); -3 non-zero but below the
 * normal double range. */
static int parse_num(const char *s, double *v)
{
    const int rc = ps_num_double(s, v);
    return rc == PS_NUM_OK          ? 0
           : rc == PS_NUM_NONFINITE ? -2
           : rc == PS_NUM_TINY      ? -3
                                    : -1;
}

/* A whole-string unsigned decimal (digits only: no blank, sign or
 * prefix) within uint64_t: 0, or -1. */
static int parse_dec_u64(const char *s, uint64_t *v)
{
    uint64_t x = 0;
    if (*s == '\0') {
        return -1;
    }
    for (; *s != '\0'; s++) {
        const uint64_t d = (uint64_t)(*s - '0');
        if (*s < '0' || *s > '9' || x > (UINT64_MAX - d) / 10u) {
            return -1;
        }
        x = x * 10u + d;
    }
    *v = x;
    return 0;
}

/* Exactly "0x" and 16 hex digits (as the writer prints %016 PRIx64;
 * either case of digit): 0, or -1. */
static int parse_hash(const char *s, uint64_t *v)
{
    uint64_t x = 0;
    int i;
    if (s[0] != '0' || s[1] != 'x' || strlen(s) != 18) {
        return -1;
    }
    for (i = 2; i < 18; i++) {
        const char c = s[i];
        unsigned d;
        if (c >= '0' && c <= '9') {
            d = (unsigned)(c - '0');
        } else if (c >= 'a' && c <= 'f') {
            d = (unsigned)(c - 'a') + 10u;
        } else if (c >= 'A' && c <= 'F') {
            d = (unsigned)(c - 'A') + 10u;
        } else {
            return -1;
        }
        x = (x << 4) | d;
    }
    *v = x;
    return 0;
}

static int header_value(const loader *ld, ps_table_file *tf, int key, const char *val)
{
    double v;
    uint64_t u;
    int rc;
    switch (key) {
    case K_MODEL: {
        const int m = ps_model_kind_from_name(val);
        if (m < 0) {
            return fail(ld, "model: unknown model '%s' (ergometer, track, trainer)", val);
        }
        tf->model = (ps_model_kind)m;
        return PS_OK;
    }
    case K_HASH:
        if (parse_hash(val, &u) != 0) {
            return fail(ld, "param_hash: expected 0x and 16 hex digits, got '%s'", val);
        }
        tf->param_hash = u;
        return PS_OK;
    case K_RK: {
        const int m = ps_rk_method_from_name(val);
        if (m < 0) {
            return fail(ld, "rk: unknown integrator '%s'", val);
        }
        tf->rk_method = m;
        return PS_OK;
    }
    case K_STEPS:
        if (parse_dec_u64(val, &u) != 0 || u < 1u || u > PS_TABLE_MAX_STEPS) {
            return fail(ld, "steps: expected a whole number in [1, %u], got '%s'",
                        PS_TABLE_MAX_STEPS, val);
        }
        tf->n_steps = (uint32_t)u;
        return PS_OK;
    case K_SEED:
        if (parse_dec_u64(val, &u) != 0) {
            return fail(ld, "seed: expected a whole number in [0, 2^64 - 1] (decimal digits "
                            "only), got '%s'", val);
        }
        tf->seed = u;
        tf->have_seed = 1;
        return PS_OK;
    case K_SOLVER:
        if (strlen(val) >= sizeof tf->solver) {
            return fail(ld, "solver: %lu characters, more than the %d a table holds",
                        (unsigned long)strlen(val), PS_TABLE_SOLVER_MAX - 1);
        }
        memcpy(tf->solver, val, strlen(val) + 1u);
        return PS_OK;
    default:
        break;
    }
    rc = parse_num(val, &v);
    if (rc == -2) {
        return fail(ld, "%s: not finite: '%s'", key_names[key], val);
    }
    if (rc == -3) {
        return fail(ld, "%s: '%s' is below the smallest normal double (2.2e-308)",
                    key_names[key], val);
    }
    if (rc != 0) {
        return fail(ld, "%s: not a number: '%s'", key_names[key], val);
    }
    switch (key) {
    case K_DT:
        if (!(v >= 1e-6 && v <= 0.02)) {
            return fail(ld, "dt_s: %s out of range [1e-06, 0.02]", val);
        }
        tf->dt_s = v;
        break;
    case K_FOOT_R:
        tf->foot_r_rad = v;
        break;
    case K_FOOT_L:
        tf->foot_l_rad = v;
        break;
    case K_DISTANCE:
        tf->distance_m = v;
        break;
    case K_END_CRANK:
        tf->end_crank_rad = v;
        break;
    default:
        tf->end_cadence_rpm = v;
        break;
    }
    return PS_OK;
}

/* "# key: value" -> key index and value; 1 for "# note: ...", 0 for a key. */
static int header_line(loader *ld, ps_table_file *tf, char *line, int *seen)
{
    char *colon, *key, *val;
    int k;
    if (strncmp(line, "# ", 2) != 0 || (colon = strstr(line + 2, ": ")) == NULL) {
        return fail(ld, "malformed header line (expected '# key: value'): '%.60s'", line);
    }
    *colon = '\0';
    key = line + 2;
    val = colon + 2;
    if (strcmp(key, "note") == 0) {
        return PS_OK;
    }
    if (strcmp(key, "policy") == 0 || strcmp(key, "policy_node") == 0) {
        char why[256];
        const int head = strcmp(key, "policy") == 0;
        if (head && ld->policy_line != 0) {
            return fail(ld, "header key 'policy' given twice");
        }
        if (head ? ps_table_policy_head(val, &tf->policy, why, sizeof why)
                 : ps_table_policy_node(val, &tf->policy, &ld->policy_nodes, why, sizeof why)) {
            return fail(ld, "%s: %s", key, why);
        }
        if (head) {
            ld->policy_line = ld->line;
        }
        return PS_OK;
    }
    for (k = 0; k < K_COUNT; k++) {
        if (strcmp(key, key_names[k]) == 0) {
            break;
        }
    }
    if (k == K_COUNT) {
        return fail(ld, "unknown header key '%s'", key);
    }
    if (seen[k]) {
        return fail(ld, "header key '%s' given twice", key);
    }
    seen[k] = 1;
    ld->key_line[k] = ld->line;
    return header_value(ld, tf, k, val);
}

/* The column-name line: every name exactly, comma-separated (an empty
 * name, a leading or trailing comma, ",," are refused). */
static int column_line(const loader *ld, char *line)
{
    char *tok = line;
    int c = 0;
    for (;;) {
        char *comma = strchr(tok, ',');
        if (comma != NULL) {
            *comma = '\0';
        }
        if (c >= PS_TABLE_FILE_COLUMNS) {
            return fail(ld, "column names: more than %d columns", PS_TABLE_FILE_COLUMNS);
        }
        if (strcmp(tok, ps_table_column_name(c)) != 0) {
            return fail(ld, "column %d is '%.40s', expected '%s'", c + 1, tok,
                        ps_table_column_name(c));
        }
        c++;
        if (comma == NULL) {
            break;
        }
        tok = comma + 1;
    }
    if (c != PS_TABLE_FILE_COLUMNS) {
        return fail(ld, "column names: %d columns, expected %d", c, PS_TABLE_FILE_COLUMNS);
    }
    return PS_OK;
}

/* Splits a data row into exactly PS_TABLE_FILE_COLUMNS numbers. */
static int split_row(const loader *ld, char *line, double *v)
{
    char *p;
    int c = 1;
    for (p = line; *p != '\0'; p++) {
        c += *p == ',';
    }
    if (c != PS_TABLE_FILE_COLUMNS) {
        return fail(ld, "%d columns, expected %d", c, PS_TABLE_FILE_COLUMNS);
    }
    c = 0;
    p = line;
    for (;;) {
        char *comma = strchr(p, ',');
        int rc;
        if (comma != NULL) {
            *comma = '\0';
        }
        rc = parse_num(p, &v[c]);
        if (rc == -2) {
            return fail(ld, "column %d (%s): not finite: '%.40s'", c + 1,
                        ps_table_column_name(c), p);
        }
        if (rc == -3) {
            return fail(ld, "column %d (%s): '%.40s' is below the smallest normal double "
                            "(2.2e-308)",
                        c + 1, ps_table_column_name(c), p);
        }
        if (rc != 0) {
            return fail(ld, "column %d (%s): not a number: '%.40s'", c + 1,
                        ps_table_column_name(c), p);
        }
        c++;
        if (comma == NULL) {
            break;
        }
        p = comma + 1;
    }
    return PS_OK;
}

/* The crank state of a row (or the header's end state): cadence and angle
 * in range and, after the first row, the angle continuous with the
 * previous row's (table_io.h). prev = NULL for row 0. */
static int crank_state(const loader *ld, const ps_table_file *tf, const double *prev,
                       double crank, double cadence, const char *crank_what,
                       const char *cadence_what)
{
    if (!(fabs(cadence) <= PS_TABLE_FILE_MAX_CADENCE_RPM)) {
        return fail(ld, "%s: cadence %.17g rpm outside [-%g, %g] rpm", cadence_what, cadence,
                    PS_TABLE_FILE_MAX_CADENCE_RPM, PS_TABLE_FILE_MAX_CADENCE_RPM);
    }
    if (!(fabs(crank) <= PS_TABLE_MAX_CRANK_RAD)) {
        return fail(ld, "%s: crank angle %.17g rad outside [-%g, %g] rad", crank_what, crank,
                    PS_TABLE_MAX_CRANK_RAD, PS_TABLE_MAX_CRANK_RAD);
    }
    if (prev != NULL) {
        const double rpm_to_rad_s = 6.283185307179586 / 60.0;
        const double expect = 0.5 * (prev[1] + cadence) * rpm_to_rad_s * tf->dt_s;
        const double tol = PS_TABLE_FILE_CRANK_TOL * tf->dt_s;
        const double step = crank - prev[0];
        if (!(fabs(step - expect) <= tol)) {
            return fail(ld, "%s: crank angle %.17g rad is not continuous with the previous "
                            "row's %.17g: it moved %.6g rad in one step, the cadences give "
                            "%.6g rad (tolerance %.3g rad)",
                        crank_what, crank, prev[0], step, expect, tol);
        }
    }
    return PS_OK;
}

static int data_row(const loader *ld, ps_table_file *tf, uint32_t k, char *line)
{
    double v[PS_TABLE_FILE_COLUMNS] = {0.0};
    const size_t r = k;
    const double t_expect = (double)k * tf->dt_s;
    int rc = split_row(ld, line, v), g;
    if (rc != PS_OK) {
        return rc;
    }
    if (k > 0 && !(v[0] > tf->t_s[r - 1])) {
        return fail(ld, "time %.17g does not increase (previous row %.17g): non-monotonic time",
                    v[0], tf->t_s[r - 1]);
    }
    if (fabs(v[0] - t_expect) > 1e-9 * (fabs(t_expect) + tf->dt_s)) {
        return fail(ld, "time %.17g is not row * dt_s = %.17g: non-uniform time step", v[0],
                    t_expect);
    }
    tf->t_s[r] = v[0];
    for (g = 0; g < PS_N_GEN; g++) {
        const double u = v[1 + g], a = v[1 + PS_N_GEN + g];
        double q;
        if (!(u >= 0.0 && u <= 1.0)) {
            return fail(ld, "column %d (%s): excitation %.17g outside [0, 1]", 2 + g,
                        ps_table_column_name(1 + g), u);
        }
        if (!(a >= 0.0 && a <= 1.0)) {
            return fail(ld, "column %d (%s): activation %.17g outside [0, 1]", 2 + PS_N_GEN + g,
                        ps_table_column_name(1 + PS_N_GEN + g), a);
        }
        q = floor(u * PS_TABLE_U_SCALE + 0.5);
        if (q / PS_TABLE_U_SCALE != u) {
            tf->rounded_u++;
        }
        tf->u_q[r * PS_N_GEN + (size_t)g] = (uint16_t)q;
        tf->u[r * PS_N_GEN + (size_t)g] = q / PS_TABLE_U_SCALE;
        tf->act[r * PS_N_GEN + (size_t)g] = a;
    }
    for (g = 0; g < PS_N_JOINT; g++) {
        tf->torque_Nm[r * N_JOINT + (size_t)g] = v[1 + PS_N_GEN + PS_N_GEN + g];
    }
    {
        double prev[2];
        if (k > 0) {
            prev[0] = tf->crank_rad[r - 1];
            prev[1] = tf->cadence_rpm[r - 1];
        }
        rc = crank_state(ld, tf, k > 0 ? prev : NULL, v[PS_TABLE_FILE_COLUMNS - 2],
                         v[PS_TABLE_FILE_COLUMNS - 1], "column 32 (crank_angle_rad)",
                         "column 33 (cadence_rpm)");
        if (rc != PS_OK) {
            return rc;
        }
    }
    tf->crank_rad[r] = v[PS_TABLE_FILE_COLUMNS - 2];
    tf->cadence_rpm[r] = v[PS_TABLE_FILE_COLUMNS - 1];
    return PS_OK;
}

#define LINE_LONG (-1)
#define LINE_NUL (-2)
#define LINE_UNENDED (-3)
#define LINE_CR (-4)

/* Reads one line without its '\n' (and a '\r' before it: CR LF line ends
 * are taken): 1 = got one, 0 = end of file (or a read error: ferror),
 * LINE_LONG, LINE_NUL (a NUL byte in it), LINE_CR (a '\r' not followed by
 * '\n': CR-only line ends), LINE_UNENDED (the file ends without a '\n':
 * truncated). */
static int read_line(FILE *f, char *buf, size_t size)
{
    size_t n = 0;
    int c;
    while ((c = getc(f)) != EOF) {
        if (c == '\r') {
            c = getc(f);
            if (c != '\n') {
                return LINE_CR;
            }
        }
        if (c == '\n') {
            buf[n] = '\0';
            return 1;
        }
        if (c == '\0') {
            return LINE_NUL;
        }
        if (n + 1u >= size) {
            return LINE_LONG;
        }
        buf[n++] = (char)c;
    }
    return n == 0 || ferror(f) ? 0 : LINE_UNENDED;
}

/* A read that failed (ferror), with errno's reason. */
static int read_error(const loader *ld)
{
    const int e = errno;
    return fail(ld, "read error: %s", strerror(e));
}

/* The refusal of a line read_line could not give. */
static int line_error(const loader *ld, int got)
{
    if (got == LINE_NUL) {
        return fail(ld, "a NUL byte in the line (not a text table)");
    }
    if (got == LINE_UNENDED) {
        return fail(ld, "truncated: the file ends inside this line (no final newline)");
    }
    if (got == LINE_CR) {
        return fail(ld, "a carriage return (CR) not followed by a newline (CR-only line ends? "
                        "a table's lines end in LF or CR LF)");
    }
    return fail(ld, "line over 8191 characters (a table line's limit)");
}

/* A line read_line gave: refused when empty (in the header or among the
 * rows) or holding a control character (text_line.h), so that no message
 * carries one. 0, or the refusal. */
static int line_text(const loader *ld, const char *line, int after_rows)
{
    size_t col;
    char what[64];
    if (line[0] == '\0') {
        return fail(ld, "an empty line%s", after_rows ? " after the last data row" : "");
    }
    if (ps_text_bad_byte(line, strlen(line), &col, what, sizeof what)) {
        return fail(ld, "column %zu: %s (not a text table)", col, what);
    }
    return 0;
}

static int load(FILE *f, loader *ld, ps_table_file *tf)
{
    static const int required[] = {K_MODEL,  K_HASH,   K_DT,       K_RK,      K_STEPS,
                                   K_FOOT_R, K_FOOT_L, K_DISTANCE, K_END_CRANK, K_END_CADENCE};
    ps_table_file hdr;
    char *line = (char *)malloc(LINE_MAX_LEN);
    int seen[K_COUNT] = {0};
    int rc = PS_OK, got;
    size_t i;
    uint32_t k = 0, cap = 0;
    if (line == NULL) {
        return fail(ld, "out of memory");
    }
    memset(&hdr, 0, sizeof hdr);
    ld->line = 1;
    got = read_line(f, line, LINE_MAX_LEN);
    if (got <= 0) {
        free(line);
        return got == 0 ? (ferror(f) ? read_error(ld)
                                     : fail(ld, "empty file (expected '# pedalsim-table v1')"))
                        : line_error(ld, got);
    }
    if (ps_text_has_bom(line, strlen(line))) {
        rc = fail(ld, "the file starts with a UTF-8 byte-order mark (save it without one)");
    } else if (strncmp(line, "# pedalsim-table v", 18) != 0) {
        rc = fail(ld, "not a pedalsim table: the first line must be '# pedalsim-table v1'");
    } else if ((rc = line_text(ld, line, 0)) != PS_OK) {
        /* refused: a control character in the first line */
    } else if (strcmp(line + 18, "1") != 0) {
        rc = fail(ld, "unsupported table format version 'v%.20s' (this build reads v1)",
                  line + 18);
    }
    /* header */
    while (rc == PS_OK) {
        ld->line++;
        got = read_line(f, line, LINE_MAX_LEN);
        if (got < 0) {
            rc = line_error(ld, got);
            break;
        }
        if (got == 0) {
            rc = ferror(f) ? read_error(ld)
                           : fail(ld, "file ends in the header (no column names, no data)");
            break;
        }
        rc = line_text(ld, line, 0);
        if (rc != PS_OK || line[0] != '#') {
            break;
        }
        rc = header_line(ld, &hdr, line, seen);
    }
    for (i = 0; rc == PS_OK && i < sizeof required / sizeof required[0]; i++) {
        if (!seen[required[i]]) {
            rc = fail(ld, "header key '%s' missing", key_names[required[i]]);
        }
    }
    if (rc == PS_OK && hdr.policy.present && ld->policy_nodes != hdr.policy.n_nodes) {
        const long at = ld->line;
        ld->line = ld->policy_line;
        rc = fail(ld, "policy: %d nodes, but %d policy_node lines follow", hdr.policy.n_nodes,
                  ld->policy_nodes);
        ld->line = at;
    }
    if (rc == PS_OK) {
        rc = column_line(ld, line);
    }
    if (rc == PS_OK) {
        /* rows are allocated for the header's step count, but no more than
         * a regular file's rest can hold (each row at least a digit and a
         * separator per column): a short file claiming 1e7 steps is
         * reported truncated where it ends, not refused for memory */
        struct stat st;
        const long at = ftell(f);
        const double min_row = 2.0 * (double)PS_TABLE_FILE_COLUMNS;
        cap = hdr.n_steps;
        if (at >= 0 && fstat(fileno(f), &st) == 0 && S_ISREG(st.st_mode)) {
            const double fit = floor(((double)st.st_size - (double)at) / min_row);
            if (fit < (double)cap) {
                cap = fit > 1.0 ? (uint32_t)fit : 1u;
            }
        }
    }
    if (rc == PS_OK && ps_table_file_alloc(tf, cap) != 0) {
        rc = fail(ld, "out of memory for %" PRIu32 " rows", cap);
    }
    if (rc == PS_OK) {
        double *t_s = tf->t_s, *u = tf->u, *act = tf->act, *tq = tf->torque_Nm;
        double *cr = tf->crank_rad, *cd = tf->cadence_rpm;
        uint16_t *uq = tf->u_q;
        *tf = hdr;
        tf->t_s = t_s;
        tf->u = u;
        tf->u_q = uq;
        tf->act = act;
        tf->torque_Nm = tq;
        tf->crank_rad = cr;
        tf->cadence_rpm = cd;
        tf->rounded_u = 0;
    }
    /* data */
    while (rc == PS_OK) {
        ld->line++;
        got = read_line(f, line, LINE_MAX_LEN);
        if (got < 0) {
            rc = line_error(ld, got);
            break;
        }
        if (got == 0) {
            if (ferror(f)) {
                rc = read_error(ld);
            } else if (k < tf->n_steps) {
                ld->line--;
                rc = fail(ld, "truncated: the header says %" PRIu32 " steps, the file ends "
                              "after %" PRIu32 " data rows",
                          tf->n_steps, k);
            }
            break;
        }
        rc = line_text(ld, line, k >= tf->n_steps);
        if (rc != PS_OK) {
            break;
        }
        if (k >= tf->n_steps) {
            rc = fail(ld, "more data rows than the header's %" PRIu32 " steps", tf->n_steps);
            break;
        }
        if (k >= cap) { /* only if the file grew while it was read */
            rc = fail(ld, "the file grew while it was read (%" PRIu32 " rows allocated)", cap);
            break;
        }
        rc = data_row(ld, tf, k, line);
        k++;
    }
    free(line);
    if (rc == PS_OK) {
        /* the header's end state continues the last row */
        const double prev[2] = {tf->crank_rad[tf->n_steps - 1u],
                                tf->cadence_rpm[tf->n_steps - 1u]};
        ld->line = ld->key_line[K_END_CADENCE];
        rc = crank_state(ld, tf, NULL, 0.0, tf->end_cadence_rpm, "", "end_cadence_rpm");
        if (rc == PS_OK) {
            ld->line = ld->key_line[K_END_CRANK];
            rc = crank_state(ld, tf, prev, tf->end_crank_rad, tf->end_cadence_rpm,
                             "end_crank_angle_rad", "end_cadence_rpm");
        }
    }
    if (rc == PS_OK) {
        tf->crank_rad[tf->n_steps] = tf->end_crank_rad;
        tf->cadence_rpm[tf->n_steps] = tf->end_cadence_rpm;
    }
    return rc;
}

int ps_table_file_load(const char *path, ps_table_file *tf, char *msg, size_t msg_size)
{
    loader ld;
    FILE *f;
    int rc;
    memset(tf, 0, sizeof *tf);
    ld.path = path;
    ld.line = 0;
    ld.msg = msg;
    ld.msg_size = msg_size;
    memset(ld.key_line, 0, sizeof ld.key_line);
    ld.policy_line = 0;
    ld.policy_nodes = 0;
    if (path[0] == '\0') {
        snprintf(msg, msg_size, "'': cannot open: an empty file name");
        return PS_ERR_FORMAT;
    }
    f = fopen(path, "r");
    if (f == NULL) {
        snprintf(msg, msg_size, "%s: %s", path, strerror(errno));
        return PS_ERR_FORMAT;
    }
    {
        /* a folder opens for reading, then reads fail (EISDIR) */
        struct stat st;
        if (fstat(fileno(f), &st) == 0 && S_ISDIR(st.st_mode)) {
            snprintf(msg, msg_size, "%s: is a folder, not a table file", path);
            fclose(f);
            return PS_ERR_FORMAT;
        }
    }
    rc = load(f, &ld, tf);
    fclose(f);
    if (rc != PS_OK) {
        ps_table_file_free(tf);
    }
    return rc;
}
