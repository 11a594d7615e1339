/*
 * config.h - parameter files for the `pedalsim` command line.
 *
 * Format: one `name = value [unit]` per line, name a parameter of the table
 * (pedalsim/params.h, `pedalsim params` lists them), value a decimal number
 * in SI units (num_parse.h: decimal only, no hex or inf/nan; finite),
 * optionally followed by the table's
 * own unit string (so the output of `pedalsim params` is a valid file; any
 * other unit is an error, nothing is converted). `#` starts a comment (to
 * the end of the line); blank lines are ignored; whitespace around name and
 * value is ignored. Each name may appear once.
 *
 * Errors (the first one found is reported, nothing is applied):
 *   unreadable file, a UTF-8 byte-order mark or a control character (NUL,
 *   a CR not ending the line, ...: text_line.h; comments included),
 *   malformed line (no '=', empty name or value, text after
 *   the number other than the unit), unknown key (also: a derived quantity), duplicate key,
 *   non-finite value, value outside the table's [min, max] or not 0/1 for a
 *   switch or not whole for an integer, and relations between parameters
 *   (ps_params_check: named at the line that set the last entry involved,
 *   with what must hold). The message names file:line: key.
 */
#ifndef PS_CONFIG_H
#define PS_CONFIG_H

#include <stddef.h>

#include "pedalsim/params.h"

/* A message buffer of this size holds every message whole, with a path of
 * up to PATH_MAX (4096) bytes. */
#define PS_CONFIG_MSG_MAX (4096 + 640)

/* Applies the file at path to *p (which holds the starting values, e.g. the
 * defaults). On success returns 0. On error returns -1, leaves *p unchanged
 * and writes a one-line message "path:line: key: what" (no newline) to msg. */
int ps_config_load(const char *path, ps_params *p, char *msg, size_t msg_size);

/* The same for text already in memory; name is used in messages. */
int ps_config_parse(const char *text, size_t len, const char *name, ps_params *p, char *msg,
                    size_t msg_size);

/* A relation between parameters (params.h ps_params_check) that *p breaks,
 * reported by ps_params_check with PS_ERR_RANGE and bad_index `bad`: the
 * table indexes of the entries involved into idx[0..*n_idx - 1] (at most 3)
 * and what must hold, with the values, into buf ("the legs' mass fractions
 * ... must be below 0.9 ...", "anderson_..._c5_rad_s (...) must be
 * above anderson_..._c4_rad_s (...)"). Returns 0, or -1 (*n_idx = 0) when `bad` names no relation. */
int ps_config_relation(const ps_params *p, size_t bad, size_t idx[3], size_t *n_idx, char *buf,
                       size_t buf_size);

#endif /* PS_CONFIG_H */
