/*
 * candump_line.h - one `candump -L` log line: "(SEC.USEC) IFACE ID#DATA"
 * (can-utils; Debian's 2020.11 writes 6 fraction digits), the format of
 * pedalsim run's log: backend and of canplayer. For ps-trainer's --stdio
 * mode (hil/trainer).
 *
 * Accepted: a timestamp of 0..PS_CANDUMP_MAX_S seconds (any number of
 * digits, candump pads to 10; the consumer's clock is int64_t nanoseconds,
 * which end at 9.22e9 s), with 1..9
 * fraction digits (beyond 6 truncated to microseconds), an interface name of
 * 1..15 printable characters (ps_canb_iface_name_ok), a 3-digit (11-bit) or 8-digit (29-bit,
 * flagged PS_CAN_EFF_FLAG) hexadecimal identifier, '#', 0..8 data bytes as
 * pairs of hex digits; trailing white space. Remote ("#R"), CAN FD
 * ("##") and error frames (candump -e: an 8-digit identifier with
 * CAN_ERR_FLAG 0x20000000) are valid lines but not data frames: they
 * return their own code and reason (the rest of such a line is not read).
 */
#ifndef PS_CANDUMP_LINE_H
#define PS_CANDUMP_LINE_H

#include <stddef.h>
#include <stdint.h>

#include "pedalsim/can.h"

/* Largest seconds of a timestamp (the year 2255 as Unix time): t_us * 1000
 * and the controller's fail-safe deadlines stay within int64_t. */
#define PS_CANDUMP_MAX_S 9000000000ULL

/* The reasons of the lines that are not data frames (PS_ERR_UNKNOWN). */
#define PS_CANDUMP_WHY_REMOTE "remote frame"
#define PS_CANDUMP_WHY_FD "CAN FD frame"
#define PS_CANDUMP_WHY_ERROR "error frame (CAN_ERR_FLAG 20000000 in the identifier)"

/* Parses line (NUL-terminated, newline allowed at the end). On success
 * returns PS_OK with *t_us, the interface (iface, cap bytes) and *f;
 * PS_ERR_UNKNOWN for a remote, CAN FD or error frame (*t_us and iface set,
 * *f not, *why one of the PS_CANDUMP_WHY_* strings above); else
 * PS_ERR_FORMAT with a short reason in *why (static text). */
int ps_candump_parse(const char *line, uint64_t *t_us, char *iface, size_t cap,
                     ps_can_frame *f, const char **why);

/* Formats f as a candump -L line with newline into buf (>= 64 bytes).
 * Returns the length. */
size_t ps_candump_format(char *buf, size_t cap, uint64_t t_us, const char *iface,
                         const ps_can_frame *f);

#endif /* PS_CANDUMP_LINE_H */
