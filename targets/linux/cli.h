/*
 * cli.h - the `pedalsim` command line (targets/linux).
 *
 * main.c dispatches `pedalsim <command> [options]` to one ps_cmd_* function
 * per command, each in its own cmd_<name>.c. A command returns the process
 * exit status: 0 success, 1 runtime failure, 2 bad usage or bad input (the
 * message, naming the file/line/option, is already on stderr).
 */
#ifndef PS_CLI_H
#define PS_CLI_H

#include <signal.h>

#define PS_EXIT_OK 0
#define PS_EXIT_FAIL 1
#define PS_EXIT_USAGE 2

typedef int (*ps_cmd_fn)(int argc, char **argv);

/* A message buffer of this size holds every message of a command whole
 * with paths of up to PATH_MAX (4096) bytes: a file's problem after its
 * path (table_io.h, out_file.h), or an output and its folder (a file of
 * another user in a sticky folder). */
#define PS_CLI_MSG_MAX (2 * 4096 + 640)

/* A buffer of this size holds any path the kernel takes (PATH_MAX, 4096
 * bytes with the terminating NUL). */
#define PS_CLI_PATH_MAX 4096

/* The number of option `opt` from its text s: the whole text a finite
 * decimal number (num_parse.h) within [lo, hi]. Otherwise prints
 *   "<cmd>: <opt>: not a number: '<s>'"   (not in that syntax) or
 *   "<cmd>: <opt>: not a finite number: '<s>'"   (inf, nan, beyond the double range) or
 *   "<cmd>: <opt>: '<s>' is below the smallest normal double (2.2e-308)"   or
 *   "<cmd>: <opt>: <s> out of range [<lo>, <hi>]"
 * on stderr (cmd e.g. "pedalsim sim") and returns -1; 0 on success
 * (cli_num.c). */
int ps_cli_number(const char *cmd, const char *opt, const char *s, double lo, double hi,
                  double *v);

/* 1 when q, a count computed as a quotient of two decimal inputs (a
 * duration over a step), is a whole number up to their rounding:
 * |q - round(q)| <= 1e-9 + 1e-14 q (a few units in the last place of the
 * inputs, so a duration off by a fraction of a step is never rounded,
 * whatever the count: 1e10 periods + 0.005 is not whole). 0 for q < 0.5. */
int ps_cli_is_whole(double q);

/* The value of option `opt`: val, the next argument, or NULL when opt is
 * the last one. Refuses a missing value ("<cmd>: option <opt> needs a
 * value") and a value that is an option ("--log --quiet" would otherwise
 * name a file --quiet: "<cmd>: <opt>: missing value (the next argument
 * '<val>' is an option; ...)"; a file name starting with -- can be written
 * ./--NAME) on stderr with -1; 0 when val is a value (cli_value.c). */
int ps_cli_value(const char *cmd, const char *opt, const char *val);

/* An option that takes a value, given again: argv[a] is opt, and an earlier
 * argv[1..a-1] is opt too (a value never starts with --, ps_cli_value).
 * Prints "<cmd>: option <opt> given twice (arguments K and A): give it
 * once" on stderr and returns -1 (the last value silently won); 0 when it
 * is the first. */
int ps_cli_once(const char *cmd, const char *opt, char **argv, int a);

/* 0 until SIGINT or SIGTERM arrives after ps_cli_catch_interrupt(), then
 * 1 (cli_signal.c; one flag for the process, as signals are). */
extern volatile sig_atomic_t ps_cli_interrupted;

/* Catches SIGINT and SIGTERM for a command that stops itself at its next
 * step or generation (sim, optimize): the first signal sets
 * ps_cli_interrupted, which the command polls, and writes `ack` (NULL:
 * nothing; a whole line, newline included) to stderr, so a stop that takes
 * a while is seen to be under way. A second one (either signal) ends the
 * process at once by the default action of the signal that came, as if
 * nothing had caught it, after removing the temporary files of outputs not
 * yet committed (ps_out_remove_pending, out_file.h). No SA_RESTART. `run`
 * has its own handler: it reports which signal came. */
void ps_cli_catch_interrupt(const char *ack);

typedef struct {
    const char *name;
    ps_cmd_fn fn;
    const char *summary;
} ps_cmd;

#endif /* PS_CLI_H */
