/*
 * cli_value.c - the option-value check of the `pedalsim` commands (cli.h).
 */
#include <stdio.h>
#include <string.h>

#include "cli.h"

int ps_cli_value(const char *cmd, const char *opt, const char *val)
{
    if (val == NULL) {
        fprintf(stderr, "%s: option %s needs a value\n", cmd, opt);
        return -1;
    }
    if (strncmp(val, "--", 2) == 0) {
        fprintf(stderr,
                "%s: %s: missing value (the next argument '%s' is an option; a file name "
                "starting with -- can be written ./--NAME)\n",
                cmd, opt, val);
        return -1;
    }
    return 0;
}

int ps_cli_once(const char *cmd, const char *opt, char **argv, int a)
{
    int k;
    for (k = 1; k < a; k++) {
        if (strcmp(argv[k], opt) == 0) {
            fprintf(stderr, "%s: option %s given twice (arguments %d and %d): give it once\n",
                    cmd, opt, k, a);
            return -1;
        }
    }
    return 0;
}
