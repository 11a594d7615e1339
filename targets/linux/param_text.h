/*
 * param_text.h - a parameter value as the command line reads and names it
 * (config files, `pedalsim run --param`, `ps-trainer --param`), so that
 * every reader applies one syntax rule and names a range the same way.
 */
#ifndef PS_PARAM_TEXT_H
#define PS_PARAM_TEXT_H

#include <stddef.h>
#include <stdio.h>

#include "pedalsim/params.h"
#include "pedalsim/sim.h"
#include "pedalsim/trainer.h"

/* 1 when d is a whole-number or switch parameter and text, which reads as
 * the whole number v, is not written in decimal digits (an optional sign
 * and digits): such a value is refused, since 4.9999999999999999999 reads
 * as 5 and 0.99999999999999999999 as 1. 0 otherwise (a real parameter, a
 * value that is not whole: the range check names that). */
int ps_param_text_not_digits(const ps_param_desc *d, const char *text, double v);

/* What ps_param_text_not_digits wants, for its message: "a whole number in
 * decimal digits" or "a switch, 0 or 1, in decimal digits". */
const char *ps_param_digits_words(const ps_param_desc *d);

/* d's valid range in words into buf: "a switch: 0 or 1", "a whole number
 * in [1, 50]", "[0, 0.1]" (dimensionless), "[30, 200] kg". */
void ps_param_range_words(const ps_param_desc *d, char *buf, size_t buf_size);

/* The models d acts on, in words ("the ergometer model only", "the track
 * and trainer models only"); NULL when it acts on every model. */
const char *ps_param_models_words(const ps_param_desc *d);

/* For every parameter of *p that differs from its default and does not act
 * on `model`, one line to f: "PROG: warning: NAME = VALUE acts on the
 * ergometer model only: it changes nothing on the track model (nor the
 * parameter hash of its tables)". Returns the number of lines. */
size_t ps_params_warn_other_models(FILE *f, const char *prog, const ps_params *p,
                                   ps_model_kind model);

/* The same for the trainer's own parameters (pedalsim/trainer.h: its
 * controller and brake, which only the trainer model runs): one warning
 * for each that differs from its default when model is not the trainer.
 * Returns the number of warnings. */
size_t ps_trainer_params_warn_other_models(FILE *f, const char *prog,
                                           const ps_trainer_params *tp, ps_model_kind model);

#endif /* PS_PARAM_TEXT_H */
