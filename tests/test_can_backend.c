/* test_can_backend.c - the CAN backends (targets/linux/can_backend.h) on a
 * host without CAN:
 *   - spec parsing; the log: backend writes candump lines and counts a full
 *     ring as a drop;
 *   - the SocketCAN send and receive paths on stand-in descriptors, so the
 *     classification is tested where AF_CAN does not exist: a full
 *     non-blocking datagram socket makes write() fail with EAGAIN (counted
 *     as a queue-full drop, never blocking), a closed peer is a send error;
 *     received 16-byte struct can_frame datagrams are split into data
 *     frames, error frames (counted by class, controller state and error
 *     counters kept) and remote frames; a datagram of another size is a
 *     receive error; each non-data frame is one call returning
 *     PS_CANB_RX_OTHER, so a queue of 5000 error / remote frames loses one
 *     frame per call (one recvmsg), not the whole queue; an empty queue
 *     returns 0 at once.
 *   - opening socketcan: on this kernel fails with a clear message.
 * (The real kernel paths - filters, CAN_RAW_ERR_FILTER, SO_RXQ_OVFL - are
 * exercised on vcan by tests/test-can-vm.sh.) */
#include <errno.h>
#include <fcntl.h>
#include <signal.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/socket.h>
#include <unistd.h>

#include <linux/can.h>
#include <linux/can/error.h>

#include "../targets/linux/can_backend.h"
#include "pedalsim/error.h"
#include "ps_test.h"

static void parse_specs(void)
{
    ps_canb_kind k;
    const char *arg = NULL;
    PS_CHECK_EQ_INT(ps_canb_parse_spec("socketcan:vcan0", &k, &arg), PS_OK);
    PS_CHECK(k == PS_CANB_SOCKETCAN && strcmp(arg, "vcan0") == 0);
    PS_CHECK_EQ_INT(ps_canb_parse_spec("log:-", &k, &arg), PS_OK);
    PS_CHECK(k == PS_CANB_LOG && strcmp(arg, "-") == 0);
    PS_CHECK_EQ_INT(ps_canb_parse_spec("log:", &k, &arg), PS_ERR_FORMAT);
    PS_CHECK_EQ_INT(ps_canb_parse_spec("socketcan:", &k, &arg), PS_ERR_FORMAT);
    PS_CHECK_EQ_INT(ps_canb_parse_spec("vcan0", &k, &arg), PS_ERR_FORMAT);
    PS_CHECK_EQ_INT(ps_canb_parse_spec("", &k, &arg), PS_ERR_FORMAT);
}

static ps_can_frame frame(uint32_t id, uint8_t len, uint8_t first)
{
    ps_can_frame f;
    uint8_t i;
    memset(&f, 0, sizeof f);
    f.id = id;
    f.len = len;
    for (i = 0; i < len; i++) {
        f.data[i] = (uint8_t)(first + i);
    }
    return f;
}

static void log_backend(void)
{
    char path[] = "/tmp/ps_canb_XXXXXX";
    char err[256] = "", line[128] = "";
    ps_logwriter w;
    ps_logwriter_config c;
    ps_canb b;
    ps_canb_options o;
    ps_can_frame f = frame(0x110, 8, 0xA0);
    FILE *in;
    int fd = mkstemp(path), i, full = 0;
    PS_CHECK(fd >= 0);
    (void)close(fd);
    memset(&c, 0, sizeof c);
    c.candump_path = path;
    c.candump_iface = "can0";
    c.frame_capacity = 4;
    PS_CHECK_EQ_INT(ps_logwriter_open(&w, &c, err, sizeof err), PS_OK);
    memset(&o, 0, sizeof o);
    PS_CHECK_EQ_INT(ps_canb_open(&b, "log:x", &o, err, sizeof err), PS_ERR_ARG); /* no writer */
    o.log = &w;
    PS_CHECK_EQ_INT(ps_canb_open(&b, "log:x", &o, err, sizeof err), PS_OK);
    PS_CHECK_EQ_INT(ps_canb_send(&b, &f, 1234567u), PS_OK);
    for (i = 0; i < 100; i++) { /* far faster than the writer drains */
        if (ps_canb_send(&b, &f, 2000000u) == PS_ERR_FULL) {
            full++;
        }
    }
    PS_CHECK(full > 0);
    PS_CHECK_EQ_INT((long long)b.st.tx_full, full);
    PS_CHECK_EQ_INT((long long)b.st.tx_frames, 101 - full);
    PS_CHECK_EQ_INT(ps_canb_recv(&b, &f, 0), 0); /* log: receives nothing */
    ps_canb_close(&b);
    PS_CHECK_EQ_INT(ps_logwriter_close(&w, err, sizeof err), PS_OK);
    in = fopen(path, "r");
    PS_CHECK(in != NULL && fgets(line, sizeof line, in) != NULL);
    PS_CHECK(strcmp(line, "(1.234567) can0 110#A0A1A2A3A4A5A6A7\n") == 0);
    if (in != NULL) {
        (void)fclose(in);
    }
    (void)unlink(path);
    PS_INFO("log backend: %d of 101 frames dropped into a 4-slot ring and counted", full);
}

/* A ps_canb whose descriptor is one end of an AF_UNIX datagram pair. */
static int pair_backend(ps_canb *b, int peer[1])
{
    int sv[2];
    memset(b, 0, sizeof *b);
    if (socketpair(AF_UNIX, SOCK_DGRAM | SOCK_NONBLOCK, 0, sv) != 0) {
        return -1;
    }
    b->kind = PS_CANB_SOCKETCAN;
    b->fd = sv[0];
    peer[0] = sv[1];
    return 0;
}

static void send_full_queue_is_a_counted_drop(void)
{
    ps_canb b;
    int peer = -1, small = 1, i, rc = PS_OK;
    ps_can_frame f = frame(0x110, 8, 1);
    struct can_frame got;
    PS_CHECK_EQ_INT(pair_backend(&b, &peer), 0);
    (void)setsockopt(b.fd, SOL_SOCKET, SO_SNDBUF, &small, sizeof small);
    for (i = 0; i < 100000 && rc == PS_OK; i++) {
        rc = ps_canb_send(&b, &f, 0);
    }
    PS_CHECK_EQ_INT(rc, PS_ERR_FULL); /* EAGAIN at once, no blocking */
    PS_CHECK_EQ_INT((long long)b.st.tx_full, 1);
    PS_CHECK((long long)b.st.tx_frames > 0);
    PS_CHECK_EQ_INT(ps_canb_send(&b, &f, 0), PS_ERR_FULL);
    PS_CHECK_EQ_INT((long long)b.st.tx_full, 2);
    PS_INFO("queue full after %llu frames: further frames dropped and counted",
            (unsigned long long)b.st.tx_frames);
    /* what went out is a classic struct can_frame */
    PS_CHECK_EQ_INT((long long)recv(peer, &got, sizeof got, 0), (long long)CAN_MTU);
    PS_CHECK(got.can_id == 0x110 && got.len == 8 && got.data[0] == 1 && got.data[7] == 8);
    /* the peer gone: an error other than a full queue */
    (void)close(peer);
    PS_CHECK_EQ_INT(ps_canb_send(&b, &f, 0), PS_ERR_STATE);
    PS_CHECK_EQ_INT((long long)b.st.tx_errors, 1);
    ps_canb_close(&b);
    PS_CHECK_EQ_INT(b.fd, -1);
}

static void put(int fd, canid_t id, uint8_t len, const uint8_t *data)
{
    struct can_frame cf;
    memset(&cf, 0, sizeof cf);
    cf.can_id = id;
    cf.len = len;
    if (data != NULL) {
        memcpy(cf.data, data, 8);
    }
    (void)send(fd, &cf, sizeof cf, 0);
}

static void receive_classifies_frames(void)
{
    static const uint8_t payload[8] = {1, 2, 3, 4, 5, 6, 7, 8};
    static const uint8_t err_ctrl[8] = {0, CAN_ERR_CRTL_RX_PASSIVE, 0, 0, 0, 0, 97, 130};
    ps_canb b;
    ps_can_frame f;
    int peer = -1;
    char junk[5] = {0};
    PS_CHECK_EQ_INT(pair_backend(&b, &peer), 0);
    PS_CHECK_EQ_INT(ps_canb_recv(&b, &f, 0), 0); /* nothing waiting: at once */
    put(peer, CAN_ERR_FLAG | CAN_ERR_BUSOFF, 8, NULL);
    put(peer, CAN_ERR_FLAG | CAN_ERR_CRTL | CAN_ERR_ACK, 8, err_ctrl);
    put(peer, 0x100 | CAN_RTR_FLAG, 0, NULL);
    put(peer, 0x101, 8, payload);
    (void)send(peer, junk, sizeof junk, 0); /* not a struct can_frame */
    put(peer, 0x1ABCDEF | CAN_EFF_FLAG, 3, payload);
    /* error and remote frames are counted, one call each, and returned as
     * PS_CANB_RX_OTHER; then the data frame */
    PS_CHECK_EQ_INT(ps_canb_recv(&b, &f, 0), PS_CANB_RX_OTHER);
    PS_CHECK_EQ_INT(ps_canb_recv(&b, &f, 0), PS_CANB_RX_OTHER);
    PS_CHECK_EQ_INT(ps_canb_recv(&b, &f, 0), PS_CANB_RX_OTHER);
    PS_CHECK_EQ_INT(ps_canb_recv(&b, &f, 0), 1);
    PS_CHECK(f.id == 0x101 && f.len == 8 && memcmp(f.data, payload, 8) == 0);
    PS_CHECK_EQ_INT((long long)b.st.err_frames, 2);
    PS_CHECK_EQ_INT((long long)b.st.err_class[6], 1); /* bus-off    */
    PS_CHECK_EQ_INT((long long)b.st.err_class[2], 1); /* controller */
    PS_CHECK_EQ_INT((long long)b.st.err_class[5], 1); /* no-ack     */
    PS_CHECK(strcmp(ps_canb_err_class_name[6], "bus-off") == 0);
    PS_CHECK_EQ_INT(b.st.last_err_ctrl, CAN_ERR_CRTL_RX_PASSIVE);
    PS_CHECK_EQ_INT(b.st.last_tx_errcnt, 97);
    PS_CHECK_EQ_INT(b.st.last_rx_errcnt, 130);
    PS_CHECK_EQ_INT((long long)b.st.rx_rtr, 1);
    /* the short datagram is a receive error, then the 29-bit frame */
    PS_CHECK_EQ_INT(ps_canb_recv(&b, &f, 0), PS_CANB_RX_OTHER);
    PS_CHECK_EQ_INT(ps_canb_recv(&b, &f, 0), 1);
    PS_CHECK_EQ_INT((long long)b.st.rx_errors, 1);
    PS_CHECK(f.id == (0x1ABCDEFu | PS_CAN_EFF_FLAG) && f.len == 3);
    PS_CHECK(f.data[2] == 3 && f.data[3] == 0 && f.data[7] == 0); /* beyond len: 0 */
    PS_CHECK_EQ_INT(ps_canb_recv(&b, &f, 0), 0);
    PS_CHECK_EQ_INT((long long)b.st.rx_frames, 2);
    (void)close(peer);
    ps_canb_close(&b);
}

/* A bus-off error flood: one call is one recvmsg (one frame taken from the
 * queue), not a drain of the socket queue. */
static void one_call_one_system_call_under_a_flood(void)
{
    ps_canb b;
    ps_can_frame f;
    struct can_frame cf;
    int peer = -1, big = 1 << 24, queued = 0, left = 0, i;
    PS_CHECK_EQ_INT(pair_backend(&b, &peer), 0);
    (void)setsockopt(peer, SOL_SOCKET, SO_SNDBUF, &big, sizeof big);
    (void)setsockopt(b.fd, SOL_SOCKET, SO_RCVBUF, &big, sizeof big);
    memset(&cf, 0, sizeof cf);
    for (i = 0; i < 5000; i++) {
        cf.can_id = (i % 2 == 0) ? (CAN_ERR_FLAG | CAN_ERR_BUSOFF) : (0x100u | CAN_RTR_FLAG);
        cf.len = 8;
        if (send(peer, &cf, sizeof cf, 0) != (ssize_t)sizeof cf) {
            break;
        }
        queued++;
    }
    PS_CHECK(queued >= 1000);
    PS_CHECK_EQ_INT(ps_canb_recv(&b, &f, 0), PS_CANB_RX_OTHER);
    PS_CHECK_EQ_INT((long long)(b.st.err_frames + b.st.rx_rtr), 1);
    while (recv(b.fd, &cf, sizeof cf, MSG_DONTWAIT) == (ssize_t)sizeof cf) {
        left++;
    }
    PS_CHECK_EQ_INT(left, queued - 1);
    PS_INFO("%d error / remote frames queued: one ps_canb_recv took 1, %d left", queued, left);
    (void)close(peer);
    ps_canb_close(&b);
}

static void socketcan_open_fails_clearly_here(void)
{
    ps_canb b;
    ps_canb_options o;
    char err[256] = "";
    int rc;
    memset(&o, 0, sizeof o);
    rc = ps_canb_open(&b, "socketcan:nonexistent", &o, err, sizeof err);
    PS_CHECK(rc < 0);
    PS_CHECK(strstr(err, "socketcan:nonexistent: ") == err);
    PS_CHECK_EQ_INT(b.fd, -1);
    PS_INFO("%s", err);
    rc = ps_canb_open(&b, "socketcan:an-interface-name-too-long", &o, err, sizeof err);
    PS_CHECK_EQ_INT(rc, PS_ERR_ARG);
    PS_CHECK(strstr(err, "1..15 characters") != NULL);
    PS_CHECK_EQ_INT(ps_canb_open(&b, "udp:1234", &o, err, sizeof err), PS_ERR_FORMAT);
}

int main(void)
{
    (void)signal(SIGPIPE, SIG_IGN);
    PS_RUN(parse_specs);
    PS_RUN(log_backend);
    PS_RUN(send_full_queue_is_a_counted_drop);
    PS_RUN(receive_classifies_frames);
    PS_RUN(one_call_one_system_call_under_a_flood);
    PS_RUN(socketcan_open_fails_clearly_here);
    return ps_test_summary("can_backend");
}
