/*
 * rt_loop.h - the fixed-rate loop timing of `pedalsim run` (targets/linux).
 *
 * What it does
 *   Paces a loop at a fixed period on CLOCK_MONOTONIC with absolute
 *   deadlines: clock_nanosleep(TIMER_ABSTIME) until `next`, then
 *   next += period, so the rate never drifts (sleep errors do not add up).
 *   Measures per period, like cyclictest:
 *     wake-up latency = time of wake-up - deadline            (>= 0)
 *     compute time    = end of the step's work - wake-up
 *   and counts overruns: a step whose work ends after the next deadline.
 *   After an overrun the loop catches up (the next waits return at once), so
 *   the simulated time stays equal to the number of periods elapsed; when it
 *   falls more than PS_RT_MAX_BEHIND periods behind (a stall: debugger,
 *   SIGSTOP, swap), it drops those deadlines, counts them in `skipped` and
 *   restarts from the current time rather than bursting thousands of steps.
 *
 *   Timer slack: Linux lets the timer of a SCHED_OTHER thread expire up to
 *   its timer slack late (50 us by default) so that wake-ups can be
 *   batched; the loop asks for 1 ns (prctl PR_SET_TIMERSLACK on the calling
 *   thread, in paced mode), which halves the mean wake-up latency under
 *   normal scheduling (README "Real-time runner"). SCHED_FIFO threads get
 *   no slack anyway.
 *
 *   In fast mode (batch runs) there is no pacing: waits return at once, the
 *   compute time is still measured, latency and overruns are not recorded.
 *
 *   ps_rt_setup_rt() applies the --rt options: SCHED_FIFO at a priority,
 *   mlockall(MCL_CURRENT | MCL_FUTURE) and a pre-faulted stack;
 *   ps_rt_hold_cpu_latency() the PM QoS request that keeps the CPUs out of
 *   deep idle states.
 *
 * Memory and time
 *   ps_rt_loop is caller-owned (two ps_rt_stats, about 19 KiB). Per period:
 *   one clock_nanosleep and three clock_gettime (vDSO) calls; no allocation,
 *   no output.
 *
 * Who calls it when
 *   One thread: ps_rt_loop_start() once, then per period
 *   ps_rt_loop_wait() (returns at the period's start) and
 *   ps_rt_loop_step_done() (after the period's work).
 */
#ifndef PS_RT_LOOP_H
#define PS_RT_LOOP_H

#include <stddef.h>
#include <stdint.h>
#include <time.h>

#include "rt_stats.h"

#define PS_RT_MAX_BEHIND 100 /* periods behind before deadlines are dropped */
#define PS_RT_STACK_PREFAULT (256 * 1024) /* bytes of stack touched by --rt */

typedef struct {
    int64_t period_ns;
    int fast;
    int64_t next_ns;       /* the current period's deadline (CLOCK_MONOTONIC) */
    int64_t wake_ns;       /* when the current period's work began            */
    int64_t start_ns;      /* first deadline                                   */
    uint64_t periods;      /* periods begun                                    */
    uint64_t overruns;     /* steps that ended after the next deadline         */
    uint64_t skipped;      /* deadlines dropped after a stall                  */
    int64_t last_latency_ns;
    int64_t last_compute_ns;
    int64_t waited_ns;     /* time of this period spent waiting on purpose (a
                              lock-step wait for the controller): added by the
                              period's work, not counted as compute, cleared
                              by ps_rt_loop_step_done                         */
    ps_rt_stats latency;   /* wake-up latency (paced mode only)                */
    ps_rt_stats compute;   /* work time per period                             */
} ps_rt_loop;

/* Nanoseconds on CLOCK_MONOTONIC. */
int64_t ps_rt_now_ns(void);

/* Prepares the loop; the first deadline is one period from now. In paced
 * mode it sets the calling thread's timer slack to 1 ns (above; a kernel
 * that refuses keeps its default, which only costs latency).
 * period_ns in [10 us, 10 s]. Returns PS_OK or PS_ERR_RANGE. */
int ps_rt_loop_start(ps_rt_loop *l, int64_t period_ns, int fast);

/* Sleeps until the current deadline (paced mode) and records the wake-up
 * latency. Returns PS_OK at the period's start, or PS_ERR_STATE when a
 * signal interrupted the sleep (the deadline is unchanged: check the stop
 * flag, then call again). */
int ps_rt_loop_wait(ps_rt_loop *l);

/* Ends the period begun by the last successful ps_rt_loop_wait: records
 * the compute time (the period's time less waited_ns), counts an overrun if
 * the next deadline has passed, and advances the deadline by one period. */
void ps_rt_loop_step_done(ps_rt_loop *l);

/* --rt: SCHED_FIFO at `priority` (1..99) for the calling thread, then
 * mlockall(MCL_CURRENT | MCL_FUTURE) and PS_RT_STACK_PREFAULT bytes of
 * pre-faulted stack (call it from the loop's thread, before the loop, after
 * starting other threads: they keep their own policy). On failure writes a message naming the step, the errno text
 * and what would permit it into err (errlen bytes) and returns a negative
 * PS_ERR_* code; nothing is rolled back (the process is expected to exit). */
int ps_rt_setup_rt(int priority, char *err, size_t errlen);

/* Whether ps_rt_setup_rt(priority) would be permitted, checked before any
 * output is opened: the priority range, a trial switch of the calling
 * thread to SCHED_FIFO and back to its policy, a trial
 * mlockall(MCL_CURRENT) undone by munlockall. PS_OK, or the message and
 * code ps_rt_setup_rt would give. */
int ps_rt_check_rt(int priority, char *err, size_t errlen);

/* PM QoS: asks the kernel to keep every CPU's exit latency from idle at
 * most us microseconds (0 = no deep idle states) by writing it to
 * /dev/cpu_dma_latency and keeping the file open; the request ends when
 * the descriptor is closed (at exit at the latest). cyclictest does the
 * same by default. Returns the descriptor (>= 0) or -errno (the file is
 * root-only on most systems; --rt goes on without it and says so). */
int ps_rt_hold_cpu_latency(int us);

#endif /* PS_RT_LOOP_H */
