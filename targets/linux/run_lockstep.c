/* run_lockstep.c - lock-step pacing against an external trainer controller
 * (run_hil.h "Lock-step pacing"). */
#include <poll.h>

#include "run.h"

void ps_run_lockstep_wait(ps_run *r, uint64_t t_us, int motion_sent)
{
    ps_run_hil *h = &r->hil;
    /* the receiver's count, not the plant's: a command the plant refuses
     * (run_trainer.h "Refused frames") is the controller's answer too */
    const uint32_t before = r->rx.msg[PS_CAN_MSG_BRAKE_COMMAND].accepted;
    int64_t t0, deadline, waited;
    if (h->lockstep_ms <= 0 || !motion_sent || r->can.fd < 0) {
        return;
    }
    if (r->rx.have[PS_CAN_MSG_BRAKE_COMMAND] &&
        !ps_can_rx_is_fresh(&r->rx, PS_CAN_MSG_BRAKE_COMMAND, r->tick)) {
        return; /* the controller went silent: fallback, full speed */
    }
    t0 = ps_rt_now_ns();
    deadline = t0 + (int64_t)h->lockstep_ms * 1000000LL;
    h->ls_waits++;
    for (;;) {
        struct pollfd pfd;
        int64_t now;
        ps_run_receive(r, t_us);
        if (r->rx.msg[PS_CAN_MSG_BRAKE_COMMAND].accepted != before) {
            break;
        }
        if (r->stop_request != NULL &&
            __atomic_load_n(r->stop_request, __ATOMIC_ACQUIRE) != 0) {
            break; /* SIGINT / SIGTERM: the period completes now, not after MS ms */
        }
        now = ps_rt_now_ns();
        if (now >= deadline) {
            h->ls_timeouts++;
            break;
        }
        pfd.fd = r->can.fd;
        pfd.events = POLLIN;
        pfd.revents = 0;
        (void)poll(&pfd, 1, (int)((deadline - now + 999999) / 1000000)); /* EINTR: re-check */
    }
    waited = ps_rt_now_ns() - t0;
    r->loop.waited_ns += waited; /* not the step's compute time (rt_loop.h) */
    h->ls_wait_sum_ns += waited;
    if (waited > h->ls_wait_max_ns) {
        h->ls_wait_max_ns = waited;
    }
}
