/*
 * cli_signal.c - SIGINT / SIGTERM as a stop request for the `pedalsim`
 * commands that stop between steps (cli.h).
 */
#include <signal.h>
#include <string.h>

#include "cli.h"

volatile sig_atomic_t ps_cli_interrupted;

static void on_signal(int sig)
{
    (void)sig;
    ps_cli_interrupted = 1;
}

void ps_cli_catch_interrupt(void)
{
    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_signal;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, NULL);
    sigaction(SIGTERM, &sa, NULL);
}
