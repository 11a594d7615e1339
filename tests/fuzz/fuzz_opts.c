/* fuzz_opts.c - libFuzzer target: the option parsers of `pedalsim run`
 * (targets/linux/run_opts.h) and of ps-trainer (hil/trainer/opts.h), each
 * given the input split at NUL bytes as its arguments (up to 64). Each
 * returns one of its documented values (0, the usage error, -1 after
 * --help); what it says goes to stderr/stdout, silenced by the harness
 * (-close_fd_mask=3). */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "opts.h"
#include "run_opts.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

#define MAX_ARGS 64

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    char *buf = malloc(size + 1u);
    char *argv[MAX_ARGS + 2];
    int argc = 1, rc;
    size_t i, start = 0;
    static ps_run_opts ro;
    static ps_trn_opts to;
    static char name_run[] = "run", name_trainer[] = "ps-trainer";
    if (buf == NULL) {
        return 0;
    }
    memcpy(buf, data, size);
    buf[size] = '\0';
    for (i = 0; i <= size && argc <= MAX_ARGS; i++) {
        if (buf[i] == '\0') {
            argv[argc++] = buf + start;
            start = i + 1u;
        }
    }
    argv[argc] = NULL;
    argv[0] = name_run;
    memset(&ro, 0, sizeof ro);
    rc = ps_run_opts_parse(&ro, argc, argv);
    if (rc != 0 && rc != PS_EXIT_USAGE && rc != -1) {
        abort();
    }
    argv[0] = name_trainer;
    memset(&to, 0, sizeof to);
    rc = ps_trn_opts_parse(argc, argv, &to);
    if (rc != 0 && rc != 2 && rc != -1) {
        abort();
    }
    free(buf);
    return 0;
}
