/*
 * run_bus.c - ps-trainer on a SocketCAN bus: the receive / poll loop and
 * the bus's health (runner.h).
 */
#include <errno.h>
#include <poll.h>
#include <stdio.h>
#include <string.h>
#include <time.h>

#include "../../targets/linux/can_backend.h"
#include "pedalsim/can_db.h"
#include "pedalsim/error.h"
#include "runner.h"

/* CLOCK_MONOTONIC in nanoseconds: the fail-safe and benchmark clock on a bus. */
static int64_t mono_ns(void)
{
    struct timespec ts;
    (void)clock_gettime(CLOCK_MONOTONIC, &ts);
    return (int64_t)ts.tv_sec * 1000000000LL + ts.tv_nsec;
}

/* The bus and its health: a failed receive or send (e.g. ENETDOWN: the
 * interface went down) is reported once when it starts, and once when the
 * bus works again (a frame received or sent, or the interface up again);
 * while it lasts the loop retries every 10 ms instead of spinning on the
 * socket's pending error. */
typedef struct {
    ps_canb b;
    int failed;              /* the bus is failing now                       */
    int64_t failed_at_ns;
    uint64_t failures;       /* times it started failing                     */
} bus_ctx;

static void bus_error(bus_ctx *c, const char *what, int e, int64_t now_ns)
{
    if (!c->failed) {
        fprintf(stderr, "ps-trainer: %s: the bus failed (%s: %s); retrying\n", c->b.name, what,
                strerror(e));
        c->failed = 1;
        c->failed_at_ns = now_ns;
        c->failures++;
    }
}

static void bus_ok(bus_ctx *c, int64_t now_ns)
{
    if (c->failed) {
        fprintf(stderr, "ps-trainer: %s: the bus works again after %.3f s\n", c->b.name,
                (double)(now_ns - c->failed_at_ns) * 1e-9);
        c->failed = 0;
    }
}

static int emit_can(void *ctx, const ps_can_frame *f)
{
    bus_ctx *c = (bus_ctx *)ctx;
    /* a full queue is counted in st and is not a failure of the bus */
    const int rc = ps_canb_send(&c->b, f, 0);
    if (rc == PS_ERR_STATE) {
        bus_error(c, "send", errno, mono_ns());
    } else if (rc == PS_OK && c->failed) {
        bus_ok(c, mono_ns());
    }
    return 0;
}

int ps_trn_run_bus(ps_tctl *t, ps_trn_meas *m, const ps_trn_opts *o)
{
    bus_ctx bc;
    ps_canb *const bp = &bc.b;
    ps_canb_options co;
    ps_canb_filter flt[PS_CAN_N_MSG];
    char err[256];
    size_t k, nf = 0;
    int64_t start = mono_ns();
    memset(&co, 0, sizeof co);
    for (k = 0; k < PS_CAN_N_MSG; k++) {
        if ((PS_CAN_RX_MASK_TRAINER & (1u << k)) != 0) {
            flt[nf].id = o->cfg.base_id + ps_can_msg_table[k].offset;
            flt[nf].mask = PS_CAN_SFF_MASK | PS_CAN_EFF_FLAG;
            nf++;
        }
    }
    co.filters = flt;
    co.n_filters = nf;
    memset(&bc, 0, sizeof bc);
    if (ps_canb_open(bp, o->can_spec, &co, err, sizeof err) != PS_OK) {
        /* the backend's hint is pedalsim run's; ps-trainer's busless mode is --stdio */
        static const char hint[] = "use --can log:FILE";
        const char *h = strstr(err, hint);
        if (h != NULL) {
            fprintf(stderr, "ps-trainer: %.*suse --stdio to replay a candump log%s\n",
                    (int)(h - err), err, h + sizeof hint - 1);
        } else {
            fprintf(stderr, "ps-trainer: %s\n", err);
        }
        return 1;
    }
    if (ps_trn_log_open(m, 0) != 0) {
        ps_canb_close(bp);
        return 1;
    }
    m->ran = 1;
    if (o->ready_path != NULL) {
        FILE *r = fopen(o->ready_path, "w");
        if (r == NULL) {
            fprintf(stderr, "ps-trainer: --ready %s: %s\n", o->ready_path, strerror(errno));
            ps_canb_close(bp);
            return 1;
        }
        (void)fclose(r);
    }
    while (ps_trn_stop_signal == 0) {
        struct pollfd pfd;
        ps_can_frame f, out[PS_TCTL_MAX_OUT];
        size_t n = 0, i;
        int64_t now;
        int rc;
        pfd.fd = bp->fd;
        pfd.events = POLLIN;
        pfd.revents = 0;
        if (bc.failed) {
            (void)poll(NULL, 0, 10); /* a pending socket error would wake poll at once */
            if (ps_canb_link_up(bp) == 1) {
                bus_ok(&bc, mono_ns()); /* the interface is up again */
            }
        } else {
            (void)poll(&pfd, 1, 10);
        }
        while ((rc = ps_canb_recv(bp, &f, 0)) == 1 || rc == PS_CANB_RX_OTHER) {
            if (rc == 1) {
                now = mono_ns();
                bus_ok(&bc, now);
                (void)ps_trn_feed(t, m, o, &f, now, (double)(now - start) * 1e-9, emit_can, &bc);
            }
        }
        if (rc == PS_ERR_STATE) {
            bus_error(&bc, "receive", errno, mono_ns());
        }
        now = mono_ns();
        (void)ps_tctl_poll(t, now, out, &n);
        for (i = 0; i < n; i++) {
            (void)emit_can(&bc, &out[i]);
        }
        if (o->duration_s > 0.0 && (double)(now - start) * 1e-9 >= o->duration_s) {
            break;
        }
    }
    if (bc.failures > 0) {
        fprintf(stderr, "ps-trainer: %s: the bus failed %llu time(s)%s (%llu receive and %llu "
                        "send errors)\n",
                bp->name, (unsigned long long)bc.failures, bc.failed ? ", failing at the end" : "",
                (unsigned long long)bp->st.rx_errors, (unsigned long long)bp->st.tx_errors);
    }
    m->rx_remote = bp->st.rx_rtr; /* for the report: received, not consumed */
    m->rx_error = bp->st.err_frames;
    ps_canb_close(bp);
    return bc.failures > 0 ? 1 : 0;
}
