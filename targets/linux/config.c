/*
 * config.c - parameter files: `name = value` lines, # comments (config.h).
 */
#include "config.h"
#include "num_parse.h"
#include "param_text.h"
#include "text_line.h"

#include <errno.h>
#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "pedalsim/error.h"

static int is_space(char c)
{
    return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v';
}

/* [b, e) trimmed of white space. */
static void trim(const char **b, const char **e)
{
    while (*b < *e && is_space(**b)) {
        (*b)++;
    }
    while (*e > *b && is_space((*e)[-1])) {
        (*e)--;
    }
}

static int is_derived(const char *name)
{
    size_t i;
    for (i = 0; i < ps_derived_count(); i++) {
        if (strcmp(ps_derived_desc_at(i)->name, name) == 0) {
            return 1;
        }
    }
    return 0;
}

/* One line [b, e); lineno for messages, recorded in line_of[entry] for the
 * entry it sets (0: not set). Returns 0 or -1 with msg set. */
static int parse_line(const char *b, const char *e, const char *name, unsigned long lineno,
                      ps_params *p, unsigned long *line_of, char *msg, size_t msg_size)
{
    const char *eq, *kb, *ke, *vb, *ve, *hash;
    char key[128], val[128];
    const ps_param_desc *d;
    size_t idx;
    double v;
    int rc;

    hash = memchr(b, '#', (size_t)(e - b));
    if (hash != NULL) {
        e = hash;
    }
    trim(&b, &e);
    if (b == e) {
        return 0;
    }
    eq = memchr(b, '=', (size_t)(e - b));
    if (eq == NULL) {
        snprintf(msg, msg_size, "%s:%lu: malformed line (expected `name = value`)", name, lineno);
        return -1;
    }
    kb = b;
    ke = eq;
    vb = eq + 1;
    ve = e;
    trim(&kb, &ke);
    trim(&vb, &ve);
    if (kb == ke) {
        snprintf(msg, msg_size, "%s:%lu: malformed line (empty name)", name, lineno);
        return -1;
    }
    if ((size_t)(ke - kb) >= sizeof key) {
        snprintf(msg, msg_size, "%s:%lu: malformed line (name too long)", name, lineno);
        return -1;
    }
    memcpy(key, kb, (size_t)(ke - kb));
    key[ke - kb] = '\0';
    if (vb == ve) {
        snprintf(msg, msg_size, "%s:%lu: %s: missing value", name, lineno, key);
        return -1;
    }
    if ((size_t)(ve - vb) >= sizeof val) {
        snprintf(msg, msg_size, "%s:%lu: %s: value too long", name, lineno, key);
        return -1;
    }
    memcpy(val, vb, (size_t)(ve - vb));
    val[ve - vb] = '\0';
    d = ps_params_find(key);
    if (d == NULL) {
        snprintf(msg, msg_size, "%s:%lu: %s: %s", name, lineno, key,
                 is_derived(key) ? "derived quantity, not settable (set the parameters it is "
                                   "computed from)"
                                 : "unknown parameter (`pedalsim params` lists them)");
        return -1;
    }
    idx = (size_t)(d - ps_params_desc_at(0));
    if (line_of[idx] != 0) {
        snprintf(msg, msg_size, "%s:%lu: %s: duplicate key (first set on line %lu)", name,
                 lineno, key, line_of[idx]);
        return -1;
    }
    line_of[idx] = lineno;
    {
        /* the number, then optionally the unit as `pedalsim params` prints it
         * (no unit starts with a character a number can hold) */
        char num[sizeof val];
        const char *ub, *ue = val + strlen(val);
        size_t n = strspn(val, "0123456789+-.eE");
        int nrc;
        memcpy(num, val, n);
        num[n] = '\0';
        ub = val + n;
        trim(&ub, &ue);
        nrc = ps_num_double(num, &v);
        if (nrc == PS_NUM_NONFINITE || ps_num_double(val, &v) == PS_NUM_NONFINITE) {
            snprintf(msg, msg_size, "%s:%lu: %s: value is not finite ('%s')", name, lineno, key,
                     val);
            return -1;
        }
        if (nrc == PS_NUM_TINY) {
            snprintf(msg, msg_size,
                     "%s:%lu: %s: '%s' is below the smallest normal double (2.2e-308)", name,
                     lineno, key, num);
            return -1;
        }
        if (nrc != PS_NUM_OK ||
            (ub != ue && ((size_t)(ue - ub) != strlen(d->unit) ||
                          strncmp(ub, d->unit, (size_t)(ue - ub)) != 0))) {
            snprintf(msg, msg_size,
                     "%s:%lu: %s: malformed value '%s' (a number, optionally followed by "
                     "the unit '%s')",
                     name, lineno, key, val, d->unit);
            return -1;
        }
        if (ps_param_text_not_digits(d, num, v)) {
            snprintf(msg, msg_size, "%s:%lu: %s: '%s' is not %s", name, lineno, key, num,
                     ps_param_digits_words(d));
            return -1;
        }
    }
    rc = ps_params_set(p, key, v);
    if (rc == PS_ERR_RANGE) {
        if (d->kind == PS_PARAM_SWITCH) {
            snprintf(msg, msg_size, "%s:%lu: %s: %s out of range (a switch: 0 or 1)", name,
                     lineno, key, val);
        } else if (d->kind == PS_PARAM_INT) {
            snprintf(msg, msg_size, "%s:%lu: %s: %s out of range (a whole number in [%.17g, %.17g])",
                     name, lineno, key, val, d->min, d->max);
        } else {
            snprintf(msg, msg_size, "%s:%lu: %s: %s out of range [%.17g, %.17g] %s", name, lineno,
                     key, val, d->min, d->max, d->unit);
        }
        return -1;
    }
    if (rc != PS_OK) {
        snprintf(msg, msg_size, "%s:%lu: %s: %s", name, lineno, key, ps_strerror(rc));
        return -1;
    }
    return 0;
}

/* Table index of the entry stored at byte offset `offset` of ps_params. */
static size_t index_at(size_t offset)
{
    size_t i;
    for (i = 0; i < ps_params_count(); i++) {
        if (ps_params_desc_at(i)->offset == offset) {
            break;
        }
    }
    return i;
}

/* A relation of ps_params_check (params.h) that *p breaks, reported there
 * with bad_index `bad`: the entries involved into idx[0..*n_idx - 1] and
 * what must hold into buf. Returns 0, or -1 when `bad` names no relation
 * (then a value of its own is wrong). */
int ps_config_relation(const ps_params *p, size_t bad, size_t idx[3], size_t *n_idx, char *buf,
                       size_t buf_size)
{
    const ps_param_desc *d = ps_params_desc_at(bad);
    const size_t a0 = offsetof(ps_params, anderson);
    *n_idx = 0;
    if (d == NULL) {
        return -1;
    }
    if (d->offset == offsetof(ps_params, thigh_mass_frac)) {
        idx[0] = index_at(offsetof(ps_params, thigh_mass_frac));
        idx[1] = index_at(offsetof(ps_params, shank_mass_frac));
        idx[2] = index_at(offsetof(ps_params, foot_mass_frac));
        *n_idx = 3;
        snprintf(buf, buf_size,
                 "the legs' mass fractions 2 x (thigh %.10g + shank %.10g + foot %.10g) = "
                 "%.10g must be below %g (a positive HAT mass)",
                 p->thigh_mass_frac, p->shank_mass_frac, p->foot_mass_frac,
                 2.0 * (p->thigh_mass_frac + p->shank_mass_frac + p->foot_mass_frac),
                 PS_PARAMS_LEG_MASS_FRAC_MAX);
        return 0;
    }
    if (d->offset >= a0 && d->offset < a0 + sizeof p->anderson) {
        const size_t row = (d->offset - a0) / sizeof(ps_params_anderson);
        const size_t r0 = a0 + row * sizeof(ps_params_anderson);
        idx[0] = index_at(r0 + offsetof(ps_params_anderson, c5_rad_s));
        idx[1] = index_at(r0 + offsetof(ps_params_anderson, c4_rad_s));
        *n_idx = 2;
        snprintf(buf, buf_size, "%s (%.10g) must be above %s (%.10g)",
                 ps_params_desc_at(idx[0])->name, p->anderson[row].c5_rad_s,
                 ps_params_desc_at(idx[1])->name, p->anderson[row].c4_rad_s);
        return 0;
    }
    return -1;
}

int ps_config_parse(const char *text, size_t len, const char *name, ps_params *p, char *msg,
                    size_t msg_size)
{
    ps_params work = *p;
    unsigned long *line_of;
    const char *b = text, *end = text + len;
    unsigned long lineno = 0;
    size_t bad;
    int rc = 0;

    line_of = calloc(ps_params_count(), sizeof *line_of);
    if (line_of == NULL) {
        snprintf(msg, msg_size, "%s: out of memory", name);
        return -1;
    }
    if (ps_text_has_bom(text, len)) {
        snprintf(msg, msg_size,
                 "%s:1: the file starts with a UTF-8 byte-order mark (save it without one)",
                 name);
        rc = -1;
    }
    while (b < end && rc == 0) {
        const char *nl = memchr(b, '\n', (size_t)(end - b));
        const char *le = nl != NULL ? nl : end;
        size_t col;
        char what[64];
        lineno++;
        if (ps_text_bad_byte(b, (size_t)(le - b), &col, what, sizeof what)) {
            snprintf(msg, msg_size, "%s:%lu: column %zu: %s (not a text line)", name, lineno,
                     col, what);
            rc = -1;
            break;
        }
        rc = parse_line(b, le, name, lineno, &work, line_of, msg, msg_size);
        b = nl != NULL ? nl + 1 : end;
    }
    if (rc != 0) {
        free(line_of);
        return -1;
    }
    rc = ps_params_check(&work, &bad);
    if (rc != PS_OK) {
        /* named at the line of the file that set the last entry involved */
        size_t idx[3], n_idx = 0, i, at = bad;
        char what[256];
        if (rc != PS_ERR_RANGE ||
            ps_config_relation(&work, bad, idx, &n_idx, what, sizeof what) != 0) {
            snprintf(what, sizeof what, "%s", ps_strerror(rc));
        }
        for (i = 0; i < n_idx; i++) {
            if (idx[i] < ps_params_count() && line_of[idx[i]] > line_of[at]) {
                at = idx[i];
            }
        }
        if (at < ps_params_count() && line_of[at] != 0) {
            snprintf(msg, msg_size, "%s:%lu: %s: %s", name, line_of[at],
                     ps_params_desc_at(at)->name, what);
        } else {
            snprintf(msg, msg_size, "%s: %s: %s", name,
                     bad < ps_params_count() ? ps_params_desc_at(bad)->name : "?", what);
        }
        free(line_of);
        return -1;
    }
    free(line_of);
    *p = work;
    return 0;
}

int ps_config_load(const char *path, ps_params *p, char *msg, size_t msg_size)
{
    FILE *f;
    char *buf = NULL;
    size_t len = 0, cap = 0;
    int rc;
    if (path[0] == '\0') {
        snprintf(msg, msg_size, "'': cannot open: an empty file name");
        return -1;
    }
    f = fopen(path, "rb");
    if (f == NULL) {
        snprintf(msg, msg_size, "%s: cannot open: %s", path, strerror(errno));
        return -1;
    }
    for (;;) {
        size_t n;
        if (len == cap) {
            char *nb;
            cap = cap == 0 ? 4096 : cap * 2;
            if (cap > ((size_t)1 << 24)) {
                snprintf(msg, msg_size, "%s: file too large for a parameter file", path);
                free(buf);
                fclose(f);
                return -1;
            }
            nb = realloc(buf, cap);
            if (nb == NULL) {
                snprintf(msg, msg_size, "%s: out of memory", path);
                free(buf);
                fclose(f);
                return -1;
            }
            buf = nb;
        }
        n = fread(buf + len, 1, cap - len, f);
        len += n;
        if (n == 0) {
            break;
        }
    }
    if (ferror(f)) {
        snprintf(msg, msg_size, "%s: read error: %s", path, strerror(errno));
        free(buf);
        fclose(f);
        return -1;
    }
    fclose(f);
    rc = ps_config_parse(buf != NULL ? buf : "", len, path, p, msg, msg_size);
    free(buf);
    return rc;
}
