/*
 * cli_signal.c - SIGINT / SIGTERM as a stop request for the `pedalsim`
 * commands that stop between steps (cli.h).
 */
#include <errno.h>
#include <signal.h>
#include <string.h>
#include <unistd.h>

#include "cli.h"
#include "out_file.h"

volatile sig_atomic_t ps_cli_interrupted;

/* the acknowledgement and its length, set before the handler is installed */
static const char *ack_text;
static size_t ack_len;
static struct sigaction default_action; /* SIG_DFL, made before the handler is installed */

static void on_signal(int sig)
{
    if (ps_cli_interrupted) {
        /* the second stop request: the default action, now, less any
         * temporary output file */
        ps_out_remove_pending();
        (void)sigaction(sig, &default_action, NULL);
        (void)raise(sig); /* delivered as the handler returns */
        return;
    }
    if (ack_len > 0) {
        const int saved = errno;
        ssize_t w = write(STDERR_FILENO, ack_text, ack_len); /* async-signal-safe */
        (void)w;
        errno = saved;
    }
    ps_cli_interrupted = 1;
}

void ps_cli_catch_interrupt(const char *ack)
{
    struct sigaction sa;
    ack_text = ack;
    ack_len = ack != NULL ? strlen(ack) : 0;
    memset(&default_action, 0, sizeof default_action);
    default_action.sa_handler = SIG_DFL;
    sigemptyset(&default_action.sa_mask);
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_signal;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, NULL);
    sigaction(SIGTERM, &sa, NULL);
}
