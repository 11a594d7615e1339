/* param_text.c - a parameter value as the command line reads it (param_text.h). */
#include "param_text.h"

#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "num_parse.h"

int ps_param_text_not_digits(const ps_param_desc *d, const char *text, double v)
{
    long whole = 0;
    return d->kind != PS_PARAM_REAL && floor(v) == v &&
           ps_num_long(text, LONG_MIN, LONG_MAX, &whole) == PS_NUM_SYNTAX;
}

const char *ps_param_digits_words(const ps_param_desc *d)
{
    return d->kind == PS_PARAM_SWITCH ? "a switch, 0 or 1, in decimal digits"
                                      : "a whole number in decimal digits";
}

void ps_param_range_words(const ps_param_desc *d, char *buf, size_t buf_size)
{
    const int unit = strcmp(d->unit, "1") != 0;
    if (d->kind == PS_PARAM_SWITCH) {
        (void)snprintf(buf, buf_size, "a switch: 0 or 1");
        return;
    }
    (void)snprintf(buf, buf_size, "%s[%.15g, %.15g]%s%s",
                   d->kind == PS_PARAM_INT ? "a whole number in " : "", d->min, d->max,
                   unit ? " " : "", unit ? d->unit : "");
}
