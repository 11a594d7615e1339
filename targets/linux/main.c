/*
 * main.c - `pedalsim`, the Linux command-line front end of the core.
 * Dispatches to the ps_cmd_* functions declared in cli.h.
 */
#include <signal.h>
#include <stdio.h>
#include <string.h>

#include "cli.h"
#include "out_file.h"

static int cmd_help(int argc, char **argv);
int ps_cmd_run(int argc, char **argv); /* cmd_run.c */
int ps_cmd_params(int argc, char **argv); /* cmd_params.c */
int ps_cmd_sim(int argc, char **argv);    /* cmd_sim.c */
int ps_cmd_optimize(int argc, char **argv); /* optimize_cmd.c */
int ps_cmd_table2c(int argc, char **argv);  /* cmd_table2c.c */
int ps_cmd_plot(int argc, char **argv);     /* cmd_plot.c */

static const ps_cmd commands[] = {
    {"help", cmd_help, "show this help"},
    {"run", ps_cmd_run, "run the simulator in real time and stream it over CAN"},
    {"params", ps_cmd_params, "print every model parameter (name = value unit)"},
    {"sim", ps_cmd_sim, "run the model as fast as possible, log CSV, print a summary"},
    {"optimize", ps_cmd_optimize, "predictive optimal control: the optimal excitation table"},
    {"table2c", ps_cmd_table2c, "turn optimal table files into the built-in C source"},
    {"plot", ps_cmd_plot, "replay optimal tables and draw the paper's figures (SVG)"},
};

static const size_t n_commands = sizeof commands / sizeof commands[0];

static void usage(FILE *f)
{
    size_t i;
    fprintf(f, "usage: pedalsim <command> [options]\n\ncommands:\n");
    for (i = 0; i < n_commands; i++) {
        fprintf(f, "  %-10s %s\n", commands[i].name, commands[i].summary);
    }
    fprintf(f, "\n`pedalsim <command> --help` or `pedalsim help <command>` describes a "
               "command's options.\n");
}

/* `pedalsim help` (the command list) or `pedalsim help COMMAND` (that
 * command's --help). */
static int cmd_help(int argc, char **argv)
{
    size_t i;
    static char help_opt[] = "--help";
    if (argc < 2) {
        usage(stdout);
        return PS_EXIT_OK;
    }
    if (argc > 2) {
        fprintf(stderr, "pedalsim help: one command at most (got '%s' after '%s')\n", argv[2],
                argv[1]);
        return PS_EXIT_USAGE;
    }
    for (i = 0; i < n_commands; i++) {
        if (strcmp(argv[1], commands[i].name) == 0) {
            char *sub[3];
            sub[0] = argv[1];
            sub[1] = help_opt;
            sub[2] = NULL;
            if (commands[i].fn == cmd_help) {
                usage(stdout);
                return PS_EXIT_OK;
            }
            return commands[i].fn(2, sub);
        }
    }
    fprintf(stderr, "pedalsim help: unknown command '%s'\n", argv[1]);
    usage(stderr);
    return PS_EXIT_USAGE;
}

int main(int argc, char **argv)
{
    size_t i;
    /* A closed pipe is a write error (EPIPE) the commands report, not a silent death. */
    (void)signal(SIGPIPE, SIG_IGN);
    if (argc < 2) {
        usage(stderr);
        return PS_EXIT_USAGE;
    }
    if (strcmp(argv[1], "--help") == 0 || strcmp(argv[1], "-h") == 0) {
        usage(stdout);
        return ps_out_stdout_status(PS_EXIT_OK, argv[1]); /* 1 if it could not be written */
    }
    for (i = 0; i < n_commands; i++) {
        if (strcmp(argv[1], commands[i].name) == 0) {
            return ps_out_stdout_status(commands[i].fn(argc - 1, argv + 1), argv[1]);
        }
    }
    fprintf(stderr, "pedalsim: unknown command '%s'\n", argv[1]);
    usage(stderr);
    return PS_EXIT_USAGE;
}
