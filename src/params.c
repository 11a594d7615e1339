/*
 * params.c - access to the parameter table: defaults, lookup by name,
 * checked get/set, whole-table validation (see pedalsim/params.h).
 */
#include <float.h>
#include <stddef.h>

#include "params_internal.h"
#include "pedalsim/error.h"
#include "pedalsim/math.h"

/* ps_params is made of doubles only (nested structs of doubles included;
 * tests/test_params.c checks that the table covers every byte exactly once),
 * so an entry's offset is an index into the struct seen as doubles. */
static void store(ps_params *p, const ps_param_desc *d, double v)
{
    ((double *)(void *)p)[d->offset / sizeof(double)] = v;
}

double ps_params_get(const ps_params *p, const ps_param_desc *d)
{
    return ((const double *)(const void *)p)[d->offset / sizeof(double)];
}

/* Finite without libm: NaN fails both comparisons, +/-inf one of them. */
static int is_finite(double v)
{
    return v >= -DBL_MAX && v <= DBL_MAX;
}

static int str_eq(const char *a, const char *b)
{
    while (*a != '\0' && *a == *b) {
        a++;
        b++;
    }
    return *a == *b;
}

void ps_params_default(ps_params *p)
{
    size_t i;
    for (i = 0; i < ps_param_table_len; i++) {
        store(p, &ps_param_table[i], ps_param_table[i].def);
    }
}

size_t ps_params_count(void)
{
    return ps_param_table_len;
}

const ps_param_desc *ps_params_desc_at(size_t i)
{
    return i < ps_param_table_len ? &ps_param_table[i] : NULL;
}

int ps_params_acts_on(const ps_param_desc *d, int model)
{
    if (model < 0 || model > 2) {
        return 1;
    }
    return (d->models & PS_PARAM_MODEL(model)) != 0u;
}

int ps_params_is_pattern(const ps_param_desc *d)
{
    return d->offset >= offsetof(ps_params, exc_level); /* the struct's last fields */
}

const ps_param_desc *ps_params_find(const char *name)
{
    size_t i;
    if (name == NULL) {
        return NULL;
    }
    for (i = 0; i < ps_param_table_len; i++) {
        if (str_eq(ps_param_table[i].name, name)) {
            return &ps_param_table[i];
        }
    }
    return NULL;
}

int ps_params_check_value(const ps_param_desc *d, double value)
{
    if (d == NULL) {
        return PS_ERR_ARG;
    }
    if (!is_finite(value)) {
        return PS_ERR_NONFINITE;
    }
    if (!(value >= d->min && value <= d->max)) {
        return PS_ERR_RANGE;
    }
    if (d->kind == PS_PARAM_SWITCH && value != 0.0 && value != 1.0) {
        return PS_ERR_RANGE;
    }
    /* ps_floor, not a conversion to long: that is undefined beyond long's
     * range (2^31 on 32-bit targets) */
    if (d->kind == PS_PARAM_INT && ps_floor(value) != value) {
        return PS_ERR_RANGE;
    }
    return PS_OK;
}

int ps_params_set(ps_params *p, const char *name, double value)
{
    const ps_param_desc *d;
    if (p == NULL || name == NULL) {
        return PS_ERR_ARG;
    }
    d = ps_params_find(name);
    if (d == NULL) {
        return PS_ERR_UNKNOWN;
    }
    {
        const int rc = ps_params_check_value(d, value);
        if (rc != PS_OK) {
            return rc;
        }
    }
    store(p, d, value);
    return PS_OK;
}

/* Index of the table entry stored at `offset` (for relation errors). */
static size_t index_of(size_t offset)
{
    size_t i;
    for (i = 0; i < ps_param_table_len; i++) {
        if (ps_param_table[i].offset == offset) {
            return i;
        }
    }
    return 0;
}

int ps_params_check(const ps_params *p, size_t *bad_index)
{
    size_t i;
    double leg_frac;
    if (p == NULL) {
        return PS_ERR_ARG;
    }
    for (i = 0; i < ps_param_table_len; i++) {
        const int rc = ps_params_check_value(&ps_param_table[i], ps_params_get(p, &ps_param_table[i]));
        if (rc != PS_OK) {
            if (bad_index != NULL) {
                *bad_index = i;
            }
            return rc;
        }
    }
    /* The legs must leave a positive HAT mass. */
    leg_frac = 2.0 * (p->thigh_mass_frac + p->shank_mass_frac + p->foot_mass_frac);
    if (!(leg_frac < PS_PARAMS_LEG_MASS_FRAC_MAX)) {
        if (bad_index != NULL) {
            *bad_index = index_of(offsetof(ps_params, thigh_mass_frac));
        }
        return PS_ERR_RANGE;
    }
    /* Anderson: C5 > C4 (velocity at 50 % above the one at 75 %). */
    for (i = 0; i < PS_PARAMS_N_EXERTION; i++) {
        if (!(p->anderson[i].c5_rad_s > p->anderson[i].c4_rad_s)) {
            if (bad_index != NULL) {
                *bad_index = index_of(offsetof(ps_params, anderson) +
                                      i * sizeof(ps_params_anderson) +
                                      offsetof(ps_params_anderson, c5_rad_s));
            }
            return PS_ERR_RANGE;
        }
    }
    return PS_OK;
}
