/*
 * can_backend_impl.h - the backends' entry points behind can_backend.h
 * (private to can_backend.c, can_socketcan.c and can_log.c).
 */
#ifndef PS_CAN_BACKEND_IMPL_H
#define PS_CAN_BACKEND_IMPL_H

#include "can_backend.h"

/* can_socketcan.c: open / send / receive on a raw CAN socket. */
int ps_canb_socketcan_open(ps_canb *b, const char *ifname, const ps_canb_options *opt,
                           char *err, size_t errlen);
int ps_canb_socketcan_send(ps_canb *b, const ps_can_frame *f);
int ps_canb_socketcan_recv(ps_canb *b, ps_can_frame *f);
int ps_canb_socketcan_link_up(const ps_canb *b);

/* can_log.c: a sent frame as a candump line; the socketcan tee. */
int ps_canb_log_send(ps_canb *b, const ps_can_frame *f, uint64_t t_us);
void ps_canb_tee(ps_canb *b, const ps_can_frame *f, uint64_t t_us);

#endif /* PS_CAN_BACKEND_IMPL_H */
