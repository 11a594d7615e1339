/* scenario_file.c - parser of session scenarios (scenario_file.h). */
#include "scenario_file.h"

#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "num_parse.h"
#include "param_text.h"
#include "pedalsim/error.h"
#include "pedalsim/params.h"
#include "pedalsim/sim.h"
#include "pedalsim/trainer_ctl.h"
#include "rider_source.h"
#include "text_line.h"

#define MAX_TOK 12

static const char *const kind_names[PS_SCN_N_KIND] = {
    "start", "stop",  "reset",   "end", "model", "table",      "effort",
    "cadence", "power", "erg", "sim", "resistance", "user", "brake", "param"};

const char *ps_scn_kind_name(int kind)
{
    return kind >= 0 && kind < PS_SCN_N_KIND ? kind_names[kind] : "?";
}

typedef struct {
    const char *name;
    int line;
    char *err;
    size_t errlen;
} ctx;

static int fail(const ctx *c, const char *fmt, ...)
{
    char msg[PS_SCN_MAX_LINE + 512]; /* a whole line quoted, and the words around */
    va_list ap;
    va_start(ap, fmt);
    (void)vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    if (c->err != NULL && c->errlen > 0) {
        (void)snprintf(c->err, c->errlen, "%s:%d: %s", c->name, c->line, msg);
    }
    return PS_ERR_FORMAT;
}

/* A whole token as a finite decimal number (num_parse.h). */
static int number(const char *s, double *v)
{
    return ps_num_double(s, v) == PS_NUM_OK;
}

/* The message for a token that is not a finite decimal number. */
static int not_a_number(const ctx *c, const char *what, const char *tok)
{
    double x;
    if (ps_num_double(tok, &x) == PS_NUM_TINY) {
        return fail(c, "%s '%s': below the smallest normal double (2.2e-308)", what, tok);
    }
    return fail(c, "%s '%s': not a number", what, tok);
}

static int value(const ctx *c, const char *what, const char *tok, double lo, double hi,
                 const char *unit, double *v)
{
    if (!number(tok, v)) {
        return not_a_number(c, what, tok);
    }
    if (!(*v >= lo && *v <= hi)) {
        return fail(c, "%s %s: out of range %g..%g%s%s", what, tok, lo, hi, unit[0] ? " " : "",
                    unit);
    }
    return PS_OK;
}

static int want_args(const ctx *c, const char *cmd, int n_args, int lo, int hi)
{
    if (n_args < lo) {
        return fail(c, "'%s' needs %d value%s", cmd, lo, lo == 1 ? "" : "s");
    }
    if (n_args > hi) {
        return fail(c, "'%s': too many values (%d, at most %d)", cmd, n_args, hi);
    }
    return PS_OK;
}

static int pick(const char *tok, const char *const *names, int n)
{
    int i;
    for (i = 0; i < n; i++) {
        if (strcmp(tok, names[i]) == 0) {
            return i;
        }
    }
    return -1;
}

/* VALUE [ramp S] */
static int rider_value(const ctx *c, const char *cmd, char **a, int na, double hi,
                       const char *unit, ps_scn_event *e)
{
    int rc = want_args(c, cmd, na, 1, 3);
    if (rc == PS_OK) {
        rc = value(c, cmd, a[0], 0.0, hi, unit, &e->v[0]);
    }
    if (rc == PS_OK && na > 1) {
        if (na != 3 || strcmp(a[1], "ramp") != 0) {
            return fail(c, "'%s %s': expected 'ramp SECONDS' after the value", cmd, a[0]);
        }
        rc = value(c, "ramp", a[2], 0.0, 3600.0, "s", &e->ramp_s);
    }
    return rc;
}

/* GRADE [crr C] [cda K] [wind V] into v[0..3]; the grade within
 * +-grade_max % */
static int sim_args(const ctx *c, const char *cmd, char **a, int na, double grade_max,
                    ps_scn_event *e)
{
    int rc = want_args(c, cmd, na, 1, 7), k, j;
    if (rc != PS_OK) {
        return rc;
    }
    for (k = 1; k < na; k += 2) { /* each option once: a second would silently win */
        for (j = 1; j < k; j += 2) {
            if (strcmp(a[j], a[k]) == 0) {
                return fail(c, "'%s': '%s' given twice", cmd, a[k]);
            }
        }
    }
    rc = value(c, "grade", a[0], -grade_max, grade_max, "%", &e->v[0]);
    e->v[1] = 0.004;
    e->v[2] = 0.51;
    e->v[3] = 0.0;
    for (k = 1; rc == PS_OK && k < na; k += 2) {
        if (strcmp(a[k], "crr") != 0 && strcmp(a[k], "cda") != 0 && strcmp(a[k], "wind") != 0) {
            return fail(c, "'%s': unknown option '%s' (expected crr, cda or wind)", cmd, a[k]);
        }
        if (k + 1 >= na) {
            return fail(c, "'%s': '%s' needs a value", cmd, a[k]);
        }
        if (strcmp(a[k], "crr") == 0) {
            rc = value(c, "crr", a[k + 1], 0.0, 0.01275, "", &e->v[1]);
        } else if (strcmp(a[k], "cda") == 0) {
            rc = value(c, "cda", a[k + 1], 0.0, 2.55, "kg/m", &e->v[2]);
        } else {
            rc = value(c, "wind", a[k + 1], -32.768, 32.767, "m/s", &e->v[3]);
        }
    }
    return rc;
}

static int brake_args(const ctx *c, char **a, int na, ps_scn_event *e)
{
    static const char *const modes[] = {"off", "torque", "erg", "sim", "resistance"};
    int rc;
    if (na < 1) {
        return fail(c, "'brake' needs a mode: off, torque, erg, sim or resistance");
    }
    e->i = pick(a[0], modes, 5);
    switch (e->i) {
    case PS_BRAKE_OFF:
        return want_args(c, "brake off", na - 1, 0, 0);
    case PS_BRAKE_TORQUE:
        rc = want_args(c, "brake torque", na - 1, 1, 1);
        return rc == PS_OK ? value(c, "brake torque", a[1], 0.0, 655.35, "N*m", &e->v[0]) : rc;
    case PS_BRAKE_ERG:
        rc = want_args(c, "brake erg", na - 1, 1, 1);
        return rc == PS_OK ? value(c, "brake erg", a[1], 0.0, 4000.0, "W", &e->v[0]) : rc;
    case PS_BRAKE_SIM:
        /* straight to the simulated plant, whose road model takes
         * -100..100 % (trainer.h), not through a frame */
        return sim_args(c, "brake sim", a + 1, na - 1, 100.0, e);
    case PS_BRAKE_RESISTANCE:
        rc = want_args(c, "brake resistance", na - 1, 1, 1);
        return rc == PS_OK ? value(c, "brake resistance", a[1], 0.0, 100.0, "%", &e->v[0]) : rc;
    default:
        return fail(c, "brake '%s': unknown mode (expected off, torque, erg, sim or resistance)",
                    a[0]);
    }
}

static int command(const ctx *c, char **a, int na, ps_scn_event *e)
{
    static const char *const models[] = {"ergometer", "track", "trainer"};
    static const char *const tables[] = {"builtin", "file", "cruise", "passive"};
    const char *cmd = a[0];
    int rc;
    e->kind = pick(cmd, kind_names, PS_SCN_N_KIND);
    a++;
    na--;
    switch (e->kind) {
    case PS_SCN_START:
    case PS_SCN_STOP:
    case PS_SCN_RESET:
    case PS_SCN_END:
        return want_args(c, cmd, na, 0, 0);
    case PS_SCN_MODEL:
        rc = want_args(c, cmd, na, 1, 1);
        if (rc == PS_OK && (e->i = pick(a[0], models, 3)) < 0) {
            rc = fail(c, "model '%s': expected ergometer, track or trainer", a[0]);
        }
        return rc;
    case PS_SCN_TABLE:
        rc = want_args(c, cmd, na, 1, 1);
        if (rc == PS_OK && (e->i = pick(a[0], tables, PS_RIDER_N_SOURCES)) < 0) {
            rc = fail(c, "table '%s': expected builtin, file, cruise or passive", a[0]);
        }
        return rc;
    case PS_SCN_EFFORT:
        return rider_value(c, cmd, a, na, 100.0, "%", e);
    case PS_SCN_CADENCE:
        return rider_value(c, cmd, a, na, 250.0, "rpm", e);
    case PS_SCN_POWER:
        return rider_value(c, cmd, a, na, 4000.0, "W", e);
    case PS_SCN_APP_ERG:
        rc = want_args(c, cmd, na, 1, 1);
        return rc == PS_OK ? value(c, cmd, a[0], 0.0, 4000.0, "W", &e->v[0]) : rc;
    case PS_SCN_APP_SIM:
        return sim_args(c, cmd, a, na, 200.0, e); /* AppSim: its DBC range */
    case PS_SCN_APP_RESISTANCE:
        rc = want_args(c, cmd, na, 1, 1);
        return rc == PS_OK ? value(c, cmd, a[0], 0.0, 100.0, "%", &e->v[0]) : rc;
    case PS_SCN_APP_USER:
        rc = want_args(c, cmd, na, 2, 2);
        if (rc == PS_OK) {
            rc = value(c, "user rider mass", a[0], 0.01, 655.34, "kg", &e->v[0]);
        }
        return rc == PS_OK ? value(c, "user bike mass", a[1], 0.0, 50.0, "kg", &e->v[1]) : rc;
    case PS_SCN_BRAKE:
        return brake_args(c, a, na, e);
    case PS_SCN_PARAM: {
        const ps_param_desc *d;
        size_t k;
        rc = want_args(c, cmd, na, 2, 2);
        if (rc != PS_OK) {
            return rc;
        }
        d = ps_params_find(a[0]);
        if (d == NULL) {
            return fail(c, "param '%s': no such model parameter (pedalsim params lists them)",
                        a[0]);
        }
        if (!number(a[1], &e->v[0])) {
            char what[160];
            (void)snprintf(what, sizeof what, "param %s", a[0]);
            return not_a_number(c, what, a[1]);
        }
        if (ps_param_text_not_digits(d, a[1], e->v[0])) {
            return fail(c, "param %s %s: not %s", a[0], a[1], ps_param_digits_words(d));
        }
        if (ps_params_check_value(d, e->v[0]) != PS_OK) {
            char range[128];
            ps_param_range_words(d, range, sizeof range);
            return fail(c, "param %s %s: out of range (%s)", a[0], a[1], range);
        }
        for (k = 0; ps_params_desc_at(k) != d; k++) {
        }
        e->i = (int)k;
        return PS_OK;
    }
    default:
        return fail(c, "unknown command '%s' (expected start, stop, reset, end, model, table, "
                       "effort, cadence, power, erg, sim, resistance, user, brake or param)",
                    cmd);
    }
}

static int parse_line(ps_scn *s, ctx *c, char *line, double *prev_t)
{
    char empty[1] = {'\0'};
    char *tok[MAX_TOK];
    int n = 0;
    char *p = strchr(line, '#');
    ps_scn_event e;
    double t;
    int rc;
    if (p != NULL) {
        *p = '\0';
    }
    for (n = 0; n < MAX_TOK; n++) {
        tok[n] = empty; /* every slot a string: the argument checks index by count */
    }
    n = 0;
    for (p = strtok(line, " \t\r"); p != NULL; p = strtok(NULL, " \t\r")) {
        if (n == MAX_TOK) {
            return fail(c, "too many words on the line (at most %d)", MAX_TOK);
        }
        tok[n++] = p;
    }
    if (n == 0) {
        return PS_OK;
    }
    if (n == 1) {
        return fail(c, "'%s': expected TIME COMMAND [VALUES]", tok[0]);
    }
    if (s->has_end) {
        return fail(c, "event after 'end'");
    }
    if (tok[0][0] == '+') {
        if (!number(tok[0] + 1, &t) || tok[0][1] == '+' || tok[0][1] == '-' || t < 0.0) {
            return fail(c, "time '%s': expected +SECONDS (a number >= 0)", tok[0]);
        }
        t += *prev_t;
    } else if (!number(tok[0], &t) || t < 0.0) {
        return fail(c, "time '%s': expected seconds >= 0 or +SECONDS", tok[0]);
    }
    if (t > PS_SCN_MAX_TIME_S) {
        return fail(c, "time %s: beyond %g s", tok[0], PS_SCN_MAX_TIME_S);
    }
    if (t < *prev_t) {
        return fail(c, "time %g s is before the previous event's %g s (times must not decrease)",
                    t, *prev_t);
    }
    memset(&e, 0, sizeof e);
    e.t_s = t;
    e.line = c->line;
    rc = command(c, tok + 1, n - 1, &e);
    if (rc != PS_OK) {
        return rc;
    }
    if (s->n == PS_SCN_MAX_EVENTS) {
        return fail(c, "more than %d events", PS_SCN_MAX_EVENTS);
    }
    s->ev[s->n++] = e;
    s->has_end |= e.kind == PS_SCN_END;
    *prev_t = t;
    return PS_OK;
}

int ps_scn_parse(ps_scn *s, const char *name, const char *text, char *err, size_t errlen)
{
    ctx c;
    char line[PS_SCN_MAX_LINE + 2];
    double prev_t = 0.0;
    const char *p = text;
    if (s == NULL || name == NULL || text == NULL || strlen(name) >= sizeof s->name) {
        return PS_ERR_ARG;
    }
    s->n = 0;
    s->has_end = 0;
    (void)snprintf(s->name, sizeof s->name, "%s", name);
    c.name = s->name;
    c.err = err;
    c.errlen = errlen;
    c.line = 0;
    if (ps_text_has_bom(text, strlen(text))) {
        c.line = 1;
        return fail(&c, "the file starts with a UTF-8 byte-order mark (save it without one)");
    }
    while (*p != '\0') {
        const char *nl = strchr(p, '\n');
        size_t len = nl != NULL ? (size_t)(nl - p) : strlen(p), col;
        char what[64];
        int rc;
        c.line++;
        if (len > PS_SCN_MAX_LINE) {
            return fail(&c, "line longer than %d characters", PS_SCN_MAX_LINE);
        }
        if (ps_text_bad_byte(p, len, &col, what, sizeof what)) {
            return fail(&c, "column %zu: %s (not a text line)", col, what);
        }
        memcpy(line, p, len);
        line[len] = '\0';
        rc = parse_line(s, &c, line, &prev_t);
        if (rc != PS_OK) {
            return rc;
        }
        p += len;
        if (*p == '\n') {
            p++;
        }
    }
    return PS_OK;
}

int ps_scn_load(ps_scn *s, const char *path, char *err, size_t errlen)
{
    FILE *f;
    char *buf;
    size_t n, cap = 1u << 16, used = 0;
    int rc, too_large = 0;
    if (s == NULL || path == NULL) {
        return PS_ERR_ARG;
    }
    if (path[0] == '\0') {
        (void)snprintf(err, errlen, "'': cannot read: an empty file name");
        return PS_ERR_STATE;
    }
    f = fopen(path, "rb");
    if (f == NULL) {
        (void)snprintf(err, errlen, "%s: cannot read: %s", path, strerror(errno));
        return PS_ERR_STATE;
    }
    buf = (char *)malloc(cap + 1);
    while (buf != NULL && (n = fread(buf + used, 1, cap - used, f)) > 0) {
        used += n;
        if (used == cap) {
            char *b2;
            if (cap >= (64u << 20)) {
                too_large = 1;
                break;
            }
            b2 = (char *)realloc(buf, 2 * cap + 1);
            if (b2 == NULL) {
                free(buf);
                buf = NULL;
                break;
            }
            buf = b2;
            cap *= 2;
        }
    }
    if (buf == NULL) {
        (void)snprintf(err, errlen, "%s: out of memory for its text", path);
        (void)fclose(f);
        return PS_ERR_FULL;
    }
    if (too_large || ferror(f)) {
        (void)snprintf(err, errlen, "%s: cannot read: %s", path,
                       too_large ? "larger than 64 MiB (not a scenario)" : strerror(errno));
        free(buf);
        (void)fclose(f);
        return PS_ERR_STATE;
    }
    (void)fclose(f);
    buf[used] = '\0';
    if (memchr(buf, '\0', used) != NULL) {
        ctx c;
        const char *z = (const char *)memchr(buf, '\0', used);
        const char *q;
        c.name = path;
        c.err = err;
        c.errlen = errlen;
        c.line = 1;
        for (q = buf; q < z; q++) {
            c.line += *q == '\n';
        }
        free(buf);
        return fail(&c, "NUL byte: not a text file");
    }
    rc = ps_scn_parse(s, path, buf, err, errlen);
    free(buf);
    return rc;
}
