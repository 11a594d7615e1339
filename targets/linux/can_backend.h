/*
 * can_backend.h - where `pedalsim run` sends and receives CAN frames
 * (targets/linux). One small interface, two backends:
 *
 *   socketcan:IFACE  a raw SocketCAN socket on IFACE (can_socketcan.c):
 *                    non-blocking; kernel filters set to the IDs the runner
 *                    consumes; error frames enabled and counted by class;
 *                    a full transmit queue (ENOBUFS / EAGAIN) drops that
 *                    frame, is counted and never blocks; receive-queue
 *                    overflows counted via SO_RXQ_OVFL; small SO_SNDBUF.
 *   log:FILE, log:-  no bus: every sent frame becomes one `candump -L` line
 *                    `(sec.usec) IFACE ID#DATA` in FILE (or on stdout),
 *                    written by the log writer thread (can_log.c), so
 *                    `canplayer` can replay it on a real bus. Receives
 *                    nothing. Timestamps: see ps_canb_send.
 *
 * Threading and cost
 *   Used from the loop thread only. send and recv never block, never
 *   allocate, and do at most one system call each (socketcan) or none
 *   (log: one ring push).
 *
 * Errors
 *   ps_canb_open returns PS_OK, or a negative PS_ERR_* code with a message
 *   naming the interface / file, the cause and what to do in err: no such
 *   interface, not a CAN interface, interface down, a kernel without CAN
 *   support (EAFNOSUPPORT), a file that cannot be created.
 */
#ifndef PS_CAN_BACKEND_H
#define PS_CAN_BACKEND_H

#include <stddef.h>
#include <stdint.h>

#include "logwriter.h"
#include "pedalsim/can.h"

/* Frames are the core's ps_can_frame (pedalsim/can.h): 11-bit identifier,
 * or 29-bit with PS_CAN_EFF_FLAG, len 0..8. */

/* Error-frame classes, counted by bit of the error frame's can_id
 * (linux/can/error.h CAN_ERR_TX_TIMEOUT .. CAN_ERR_CNT). */
#define PS_CANB_N_ERR_CLASS 10
extern const char *const ps_canb_err_class_name[PS_CANB_N_ERR_CLASS];

typedef struct {
    uint64_t tx_frames;      /* frames handed to the bus / the log           */
    uint64_t tx_full;        /* dropped: ENOBUFS / EAGAIN (or log ring full) */
    uint64_t tx_errors;      /* other send failures (e.g. ENETDOWN)          */
    uint64_t rx_frames;      /* data frames delivered to the runner          */
    uint64_t rx_rtr;         /* remote frames received and ignored           */
    uint64_t rx_errors;      /* failed recvmsg calls other than EAGAIN       */
    uint64_t rx_overflow;    /* frames the kernel dropped for this socket
                                (SO_RXQ_OVFL, cumulative)                    */
    uint64_t err_frames;     /* error frames received                        */
    uint64_t err_class[PS_CANB_N_ERR_CLASS];
    uint8_t last_err_ctrl;   /* data[1] of the last controller error frame   */
    uint8_t err_passive;     /* 1 while the controller is error-passive or
                                bus-off: set by a controller-state frame with
                                RX/TX_PASSIVE or by bus-off, cleared by one
                                with warning / active bits only or by a
                                restart (overflow-only frames change nothing) */
    uint8_t last_tx_errcnt;  /* data[6] / data[7] of the last error frame    */
    uint8_t last_rx_errcnt;  /*   carrying error counters                    */
} ps_canb_stats;

typedef enum { PS_CANB_SOCKETCAN = 1, PS_CANB_LOG = 2 } ps_canb_kind;

#define PS_CANB_MAX_FILTERS 32

typedef struct {
    ps_canb_kind kind;
    char name[64];            /* interface name (socketcan) / log target    */
    int fd;                   /* socketcan socket, -1 otherwise            */
    ps_logwriter *log;        /* log: the writer fed with sent frames;
                                 socketcan: optional tee (may be NULL)     */
    int sndbuf_bytes;         /* socketcan: effective SO_SNDBUF            */
    ps_canb_stats st;
} ps_canb;

/* A receive filter: frame matches when (id & mask) == (filt_id & mask),
 * both with the PS_CAN_EFF_FLAG semantics of linux/can.h. */
typedef struct {
    uint32_t id;
    uint32_t mask;
} ps_canb_filter;

/* Options of ps_canb_open. */
typedef struct {
    const ps_canb_filter *filters; /* socketcan: what to receive          */
    size_t n_filters;              /* 0 = receive nothing (send-only)     */
    int sndbuf_bytes;              /* socketcan: SO_SNDBUF request, > 0;
                                      0 = PS_CANB_DEFAULT_SNDBUF           */
    ps_logwriter *log;             /* log: required; socketcan: optional
                                      tee of sent and received frames      */
} ps_canb_options;

#define PS_CANB_DEFAULT_SNDBUF 4096 /* bytes requested; the kernel doubles it
                                       and applies its minimum (about 4.5 KiB) */

/* Opens `spec` ("socketcan:IFACE", "log:FILE" or "log:-"; for log: the
 * file itself is opened by the log writer, see logwriter.h, and `spec` only
 * selects the backend). Returns PS_OK or a negative code with a message. */
int ps_canb_open(ps_canb *b, const char *spec, const ps_canb_options *opt, char *err,
                 size_t errlen);

/* Sends one frame, never blocking. t_us is the frame's timestamp in
 * microseconds for logs (the runner passes the simulated time in --fast
 * mode, the wall-clock time otherwise). Returns PS_OK, PS_ERR_FULL (queue
 * full: dropped and counted in st.tx_full) or PS_ERR_STATE (other failure,
 * counted in st.tx_errors). */
int ps_canb_send(ps_canb *b, const ps_can_frame *f, uint64_t t_us);

/* ps_canb_recv: one frame was received that is not a data frame - an
 * error frame (counted in err_frames / err_class), a remote frame (rx_rtr)
 * or a datagram of another size (rx_errors) - and nothing is in *f. */
#define PS_CANB_RX_OTHER 2

/* Receives at most one frame, with at most one recvmsg call, without
 * blocking. Returns 1 (a data frame in *f), PS_CANB_RX_OTHER (a non-data
 * frame received and counted in st, *f untouched), 0 (nothing waiting) or
 * PS_ERR_STATE (recvmsg failed; counted). Callers count PS_CANB_RX_OTHER
 * against their per-period budget like a data frame and call again for
 * the next one (a bus-off error flood thus costs one call per frame,
 * bounded by the caller, never a drain of the socket queue). The log
 * backend always returns 0. t_us stamps tee'd frames. */
int ps_canb_recv(ps_canb *b, ps_can_frame *f, uint64_t t_us);

/* The interface's state now (SIOCGIFFLAGS): 1 up, 0 down, PS_ERR_STATE
 * when it cannot be read (e.g. the interface was removed); a log backend
 * is always up. For callers that must tell when a failed bus works again. */
int ps_canb_link_up(const ps_canb *b);

/* Closes the socket (the log writer is owned and closed by the caller). */
void ps_canb_close(ps_canb *b);

/* Parsing helpers shared with the log backend and the tests: a spec's kind
 * and its argument. Returns PS_OK or PS_ERR_FORMAT. */
int ps_canb_parse_spec(const char *spec, ps_canb_kind *kind, const char **arg);

/* 1 when name can be a CAN interface name in a candump -L line and on
 * the command line: 1..15 bytes (the kernel's IFNAMSIZ - 1), each a
 * printable ASCII character other than '(', ')' and '#' (no blank, no
 * control byte: a name is echoed in logs and messages). 0 otherwise. */
int ps_canb_iface_name_ok(const char *name);

#endif /* PS_CAN_BACKEND_H */
