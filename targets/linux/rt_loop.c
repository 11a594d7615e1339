/* rt_loop.c - fixed-rate pacing, latency statistics and --rt setup (rt_loop.h). */
#include "rt_loop.h"

#include <errno.h>
#include <fcntl.h>
#include <pthread.h>
#include <sched.h>
#include <stdio.h>
#include <string.h>
#include <sys/mman.h>
#include <sys/prctl.h>
#include <unistd.h>

#include "pedalsim/error.h"

#define NS_PER_S 1000000000LL

int64_t ps_rt_now_ns(void)
{
    struct timespec ts;
    (void)clock_gettime(CLOCK_MONOTONIC, &ts);
    return (int64_t)ts.tv_sec * NS_PER_S + (int64_t)ts.tv_nsec;
}

static struct timespec to_timespec(int64_t ns)
{
    struct timespec ts;
    ts.tv_sec = (time_t)(ns / NS_PER_S);
    ts.tv_nsec = (long)(ns % NS_PER_S);
    return ts;
}

int ps_rt_loop_start(ps_rt_loop *l, int64_t period_ns, int fast)
{
    if (period_ns < 10000 || period_ns > 10 * NS_PER_S) {
        return PS_ERR_RANGE;
    }
    memset(l, 0, sizeof *l);
    l->period_ns = period_ns;
    l->fast = fast ? 1 : 0;
    ps_rt_stats_reset(&l->latency);
    ps_rt_stats_reset(&l->compute);
    if (!l->fast) {
        (void)prctl(PR_SET_TIMERSLACK, 1UL, 0UL, 0UL, 0UL); /* rt_loop.h "Timer slack" */
    }
    l->start_ns = ps_rt_now_ns() + period_ns;
    l->next_ns = l->start_ns;
    return PS_OK;
}

int ps_rt_loop_wait(ps_rt_loop *l)
{
    int64_t now;
    if (!l->fast) {
        struct timespec ts = to_timespec(l->next_ns);
        int rc = clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, NULL);
        if (rc == EINTR) {
            return PS_ERR_STATE;
        }
        now = ps_rt_now_ns();
        if (now < l->next_ns) {
            /* Cannot happen with TIMER_ABSTIME but for an unexpected error
             * code; never start a period early. */
            return PS_ERR_STATE;
        }
        l->last_latency_ns = now - l->next_ns;
        ps_rt_stats_add(&l->latency, (uint64_t)l->last_latency_ns);
    } else {
        now = ps_rt_now_ns();
        l->last_latency_ns = 0;
    }
    l->wake_ns = now;
    l->periods++;
    return PS_OK;
}

void ps_rt_loop_step_done(ps_rt_loop *l)
{
    int64_t end = ps_rt_now_ns();
    l->last_compute_ns = end - l->wake_ns - l->waited_ns;
    l->waited_ns = 0;
    ps_rt_stats_add(&l->compute, (uint64_t)(l->last_compute_ns > 0 ? l->last_compute_ns : 0));
    if (l->fast) {
        l->next_ns = end;
        return;
    }
    l->next_ns += l->period_ns;
    if (end > l->next_ns) {
        l->overruns++;
        if (end - l->next_ns > PS_RT_MAX_BEHIND * l->period_ns) {
            /* A stall: drop the missed deadlines, keep the period grid. */
            int64_t missed = (end - l->next_ns) / l->period_ns + 1;
            l->skipped += (uint64_t)missed;
            l->next_ns += missed * l->period_ns;
        }
    }
}

/* Touch every page of a PS_RT_STACK_PREFAULT-byte stack region once, so the
 * pages the loop will use are resident (and, after mlockall, locked) before
 * the first period. volatile keeps the compiler from removing the writes;
 * noinline keeps the region below the caller's frame. */
static __attribute__((noinline)) void prefault_stack(void)
{
    unsigned char buf[PS_RT_STACK_PREFAULT];
    volatile unsigned char *p = buf;
    size_t i;
    for (i = 0; i < sizeof buf; i += 256) {
        p[i] = 0;
    }
}

static int set_fifo(int priority, char *err, size_t errlen)
{
    struct sched_param sp;
    int rc;
    int lo = sched_get_priority_min(SCHED_FIFO);
    int hi = sched_get_priority_max(SCHED_FIFO);
    if (priority < lo || priority > hi) {
        (void)snprintf(err, errlen, "--rt: SCHED_FIFO priority %d outside %d..%d", priority, lo,
                       hi);
        return PS_ERR_RANGE;
    }
    memset(&sp, 0, sizeof sp);
    sp.sched_priority = priority;
    rc = pthread_setschedparam(pthread_self(), SCHED_FIFO, &sp);
    if (rc != 0) {
        (void)snprintf(err, errlen,
                       "--rt: cannot switch to SCHED_FIFO priority %d: %s (needs root, "
                       "CAP_SYS_NICE or an rtprio limit in /etc/security/limits.conf; run "
                       "without --rt otherwise)",
                       priority, strerror(rc));
        return PS_ERR_STATE;
    }
    return PS_OK;
}

static int lock_memory(int flags, char *err, size_t errlen)
{
    if (mlockall(flags) != 0) {
        int e = errno;
        (void)snprintf(err, errlen,
                       "--rt: mlockall(MCL_CURRENT|MCL_FUTURE) failed: %s (needs root, "
                       "CAP_IPC_LOCK or a memlock limit large enough for the process, "
                       "see ulimit -l)",
                       strerror(e));
        return PS_ERR_STATE;
    }
    return PS_OK;
}

int ps_rt_check_rt(int priority, char *err, size_t errlen)
{
    struct sched_param old;
    int policy, rc;
    if (pthread_getschedparam(pthread_self(), &policy, &old) != 0) {
        (void)snprintf(err, errlen, "--rt: cannot read the scheduling policy");
        return PS_ERR_STATE;
    }
    rc = set_fifo(priority, err, errlen);
    if (rc != PS_OK) {
        return rc;
    }
    (void)pthread_setschedparam(pthread_self(), policy, &old);
    rc = lock_memory(MCL_CURRENT, err, errlen);
    if (rc == PS_OK) {
        (void)munlockall();
    }
    return rc;
}

int ps_rt_setup_rt(int priority, char *err, size_t errlen)
{
    int rc = set_fifo(priority, err, errlen);
    if (rc == PS_OK) {
        rc = lock_memory(MCL_CURRENT | MCL_FUTURE, err, errlen);
    }
    if (rc != PS_OK) {
        return rc;
    }
    prefault_stack();
    return PS_OK;
}

int ps_rt_hold_cpu_latency(int us)
{
    int32_t v = us < 0 ? 0 : us;
    int fd = open("/dev/cpu_dma_latency", O_WRONLY | O_CLOEXEC);
    if (fd < 0) {
        return -errno;
    }
    if (write(fd, &v, sizeof v) != (ssize_t)sizeof v) {
        int e = errno != 0 ? errno : EIO;
        (void)close(fd);
        return -e;
    }
    return fd;
}
