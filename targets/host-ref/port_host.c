/*
 * port_host.c - pedalsim/port.h on a POSIX host: the twin of the
 * Cortex-M7 port, used to check that the bare-metal image computes the
 * same bits. Console = stdout, time base = CLOCK_MONOTONIC, step tick =
 * clock_nanosleep(TIMER_ABSTIME) on a drift-free schedule, CAN = the shared
 * console stand-in controller (targets/replay/can_console.c), fault hook =
 * the same "FAULT assert FILE:LINE" line and exit status as the image.
 */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "app.h"
#include "can_console.h"
#include "host_ref.h"
#include "pedalsim/assert.h"
#include "pedalsim/error.h"
#include "pedalsim/port.h"

static struct timespec t0;
static struct timespec next_tick;
static long tick_period_ns;
static int tick_running;
static char cmdline[PS_HOST_CMDLINE_MAX + 1u];
static int out_errno; /* errno of the first failed console write, 0 = none */

static uint64_t ns_since(const struct timespec *a, const struct timespec *b)
{
    const int64_t ns = (int64_t)(b->tv_sec - a->tv_sec) * 1000000000 + (b->tv_nsec - a->tv_nsec);
    return ns > 0 ? (uint64_t)ns : 0u;
}

static void ts_add_ns(struct timespec *t, long ns)
{
    t->tv_nsec += ns;
    while (t->tv_nsec >= 1000000000L) {
        t->tv_nsec -= 1000000000L;
        t->tv_sec++;
    }
}

int ps_host_set_cmdline(int argc, char **argv)
{
    size_t len = 0u;
    int i;
    cmdline[0] = '\0';
    for (i = 1; i < argc; i++) {
        const size_t n = strlen(argv[i]);
        const size_t sep = i > 1 ? 1u : 0u;
        if (n > PS_HOST_CMDLINE_MAX - len || sep > PS_HOST_CMDLINE_MAX - len - n) {
            cmdline[0] = '\0';
            return PS_ERR_LENGTH;
        }
        if (i > 1) {
            cmdline[len++] = ' ';
        }
        memcpy(cmdline + len, argv[i], n + 1u);
        len += n;
    }
    return PS_OK;
}

int ps_port_init(void)
{
    if (clock_gettime(CLOCK_MONOTONIC, &t0) != 0) {
        return PS_ERR_STATE;
    }
    tick_running = 0;
    return ps_can_console_init();
}

uint64_t ps_port_time_us(void)
{
    struct timespec now;
    (void)clock_gettime(CLOCK_MONOTONIC, &now);
    return ns_since(&t0, &now) / 1000u;
}

int ps_port_tick_start(uint32_t period_us)
{
    if (period_us < 1u || period_us > 1000000u) {
        return PS_ERR_RANGE;
    }
    tick_period_ns = (long)period_us * 1000L;
    (void)clock_gettime(CLOCK_MONOTONIC, &next_tick);
    ts_add_ns(&next_tick, tick_period_ns);
    tick_running = 1;
    return PS_OK;
}

uint32_t ps_port_tick_wait(void)
{
    struct timespec now;
    uint32_t n = 1u;
    if (!tick_running) {
        return 0u;
    }
    while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &next_tick, NULL) == EINTR) {
    }
    /* Ticks that passed while the loop overran are skipped, not queued:
     * counted at once (a long stall at a 1-us tick would take as many
     * iterations), saturating at 0xFFFFFFFF like the M7 port's count
     * (wrapping could give 0, "not running"). */
    (void)clock_gettime(CLOCK_MONOTONIC, &now);
    ts_add_ns(&next_tick, tick_period_ns);
    {
        const uint64_t behind = ns_since(&next_tick, &now);
        if (behind > 0u) {
            const uint64_t skip = (behind - 1u) / (uint64_t)tick_period_ns + 1u;
            const uint64_t add = skip * (uint64_t)tick_period_ns;
            next_tick.tv_sec += (time_t)(add / 1000000000u);
            ts_add_ns(&next_tick, (long)(add % 1000000000u));
            n = skip >= 0xFFFFFFFFu ? 0xFFFFFFFFu : (uint32_t)skip + 1u;
        }
    }
    return n;
}

void ps_port_tick_stop(void)
{
    tick_running = 0;
}

void ps_port_console_write(const char *s, size_t n)
{
    if (n != 0u && fwrite(s, 1u, n, stdout) != n && out_errno == 0) {
        out_errno = errno != 0 ? errno : EIO;
    }
}

const char *ps_port_cmdline(void)
{
    return cmdline;
}

/* A console that could not be written (disk full, file size limit) is a
 * runtime failure: the output is incomplete, so status 0 becomes 1. */
void ps_port_exit(int status)
{
    if (fflush(stdout) != 0 && out_errno == 0) {
        out_errno = errno != 0 ? errno : EIO;
    }
    if (out_errno != 0) {
        fprintf(stderr, "pedalsim-host-ref: write error on standard output: %s\n",
                strerror(out_errno));
        if (status == 0) {
            status = PS_APP_EXIT_FAIL;
        }
    }
    exit(status);
}

void ps_assert_failed(const char *file, int line)
{
    printf("FAULT assert %s:%d\n", file, line);
    ps_port_exit(PS_HOST_EXIT_ASSERT);
}
