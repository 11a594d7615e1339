/*
 * cli_num.c - the option-number parser of the `pedalsim` commands (cli.h).
 */
#include <math.h>
#include <stdio.h>

#include "cli.h"
#include "num_parse.h"

int ps_cli_number(const char *cmd, const char *opt, const char *s, double lo, double hi,
                  double *v)
{
    const int rc = ps_num_double(s, v);
    if (rc == PS_NUM_TINY) {
        fprintf(stderr, "%s: %s: '%s' is below the smallest normal double (2.2e-308)\n", cmd, opt,
                s);
        return -1;
    }
    if (rc != PS_NUM_OK) {
        fprintf(stderr, "%s: %s: %s: '%s'\n", cmd, opt,
                rc == PS_NUM_NONFINITE ? "not a finite number" : "not a number", s);
        return -1;
    }
    if (!(*v >= lo && *v <= hi)) {
        fprintf(stderr, "%s: %s: %s out of range [%g, %g]\n", cmd, opt, s, lo, hi);
        return -1;
    }
    return 0;
}

int ps_cli_is_whole(double q)
{
    const double n = floor(q + 0.5);
    return n >= 1.0 && fabs(q - n) <= 1e-9 + 1e-14 * q;
}
