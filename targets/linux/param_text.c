/* param_text.c - a parameter value as the command line reads it (param_text.h). */
#include "param_text.h"

#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "num_parse.h"
#include "table_io.h"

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

const char *ps_param_models_words(const ps_param_desc *d)
{
    switch (d->models) {
    case PS_PARAM_ERGOMETER_ONLY:
        return "the ergometer model only";
    case PS_PARAM_TRACK_ONLY:
        return "the track model only";
    case PS_PARAM_TRAINER_ONLY:
        return "the trainer model only";
    case PS_PARAM_TRACK_TRAINER:
        return "the track and trainer models only";
    default:
        return NULL;
    }
}

size_t ps_params_warn_other_models(FILE *f, const char *prog, const ps_params *p,
                                   ps_model_kind model)
{
    size_t i, n = 0;
    for (i = 0; i < ps_params_count(); i++) {
        const ps_param_desc *d = ps_params_desc_at(i);
        const double v = ps_params_get(p, d);
        const char *w = ps_param_models_words(d);
        if (ps_params_acts_on(d, (int)model) || v == d->def || w == NULL) {
            continue;
        }
        fprintf(f,
                "%s: warning: %s = %.15g acts on %s: it changes nothing on the %s model (nor "
                "the parameter hash of its tables)\n",
                prog, d->name, v, w, ps_table_model_name(model));
        n++;
    }
    return n;
}

size_t ps_trainer_params_warn_other_models(FILE *f, const char *prog,
                                           const ps_trainer_params *tp, ps_model_kind model)
{
    size_t i, n = 0;
    if (model == PS_MODEL_TRAINER) {
        return 0;
    }
    for (i = 0; i < ps_trainer_params_count(); i++) {
        const ps_trainer_param_desc *d = ps_trainer_params_desc_at(i);
        const double v = ps_trainer_params_get(tp, d);
        if (v == d->def) {
            continue;
        }
        fprintf(f,
                "%s: warning: %s = %.15g acts on the trainer model only: it changes nothing "
                "on the %s model\n",
                prog, d->name, v, ps_table_model_name(model));
        n++;
    }
    return n;
}
