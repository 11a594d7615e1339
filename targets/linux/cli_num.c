/*
 * cli_num.c - the option-number parser of the `pedalsim` commands (cli.h).
 */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "cli.h"

int ps_cli_number(const char *cmd, const char *opt, const char *s, double lo, double hi,
                  double *v)
{
    char *end;
    errno = 0;
    *v = strtod(s, &end);
    if (end == s || *end != '\0' || !isfinite(*v)) {
        fprintf(stderr, "%s: %s: not a finite number: '%s'\n", cmd, opt, s);
        return -1;
    }
    if (!(*v >= lo && *v <= hi)) {
        fprintf(stderr, "%s: %s: %s out of range [%g, %g]\n", cmd, opt, s, lo, hi);
        return -1;
    }
    return 0;
}
