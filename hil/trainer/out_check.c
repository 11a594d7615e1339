/*
 * out_check.c - outputs that are inputs, refused before anything is
 * written (out_check.h).
 */
#include <stdio.h>
#include <sys/stat.h>
#include <unistd.h>

#include "../../targets/linux/out_file.h"
#include "out_check.h"

/* Whether two examined files are one regular file (device and inode). */
static int same_regular(const struct stat *a, const struct stat *b)
{
    return S_ISREG(a->st_mode) && S_ISREG(b->st_mode) && a->st_dev == b->st_dev &&
           a->st_ino == b->st_ino;
}

/* An output that would write one of the session's inputs or another output
 * (links followed): with --stdio the --log file or standard output being
 * standard input's file (fopen "w" would empty the log being replayed,
 * standard output would append the controller's frames to it), the --log
 * file being standard output's, or standard output itself ("-",
 * /dev/stdout: written through, out_file.h). Refused before anything is written: 2,
 * said on stderr; 0 otherwise. Only regular files count (a terminal or
 * /dev/null may well be shared). */
int ps_trn_outputs_not_inputs(const ps_trn_opts *o)
{
    struct stat in, out, lg;
    const int have_in = o->stdio && fstat(STDIN_FILENO, &in) == 0;
    const int have_out = o->stdio && fstat(STDOUT_FILENO, &out) == 0;
    const int have_log = o->log_path != NULL && stat(o->log_path, &lg) == 0;
    const char *what = NULL;
    if (o->stdio && o->log_path != NULL && ps_out_own_fd(o->log_path) == STDOUT_FILENO) {
        fprintf(stderr, "ps-trainer: --log %s is standard output, which carries the "
                        "controller's frames with --stdio\n",
                o->log_path);
        return 2;
    }
    if (have_in && have_out && same_regular(&in, &out)) {
        fprintf(stderr, "ps-trainer: standard output is standard input's file (the same file): "
                        "refusing to write the controller's frames into the log it replays\n");
        return 2;
    }
    if (have_log && have_in && same_regular(&lg, &in)) {
        what = "standard input's file";
    } else if (have_log && have_out && same_regular(&lg, &out)) {
        what = "standard output's file";
    }
    if (what != NULL) {
        fprintf(stderr, "ps-trainer: --log %s is %s (the same file): refusing to overwrite it\n",
                o->log_path, what);
        return 2;
    }
    return 0;
}

int ps_trn_ready_not_log(const ps_trn_opts *o)
{
    /* --ready would empty the log (links followed) */
    if (o->ready_path != NULL && o->log_path != NULL &&
        ps_out_same_output(o->ready_path, o->log_path)) {
        fprintf(stderr, "ps-trainer: --ready %s is the --log file %s (the same file)\n",
                o->ready_path, o->log_path);
        return 2;
    }
    return 0;
}
