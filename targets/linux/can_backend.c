/* can_backend.c - spec parsing and dispatch of can_backend.h. */
#include "can_backend.h"
#include "can_backend_impl.h"

#include <stdio.h>
#include <string.h>
#include <unistd.h>

#include "pedalsim/error.h"


const char *const ps_canb_err_class_name[PS_CANB_N_ERR_CLASS] = {
    "tx-timeout", "lost-arbitration", "controller", "protocol", "transceiver",
    "no-ack",     "bus-off",          "bus-error",  "restarted", "error-counter",
};

int ps_canb_iface_name_ok(const char *name)
{
    size_t n;
    for (n = 0; name[n] != '\0'; n++) {
        const unsigned char c = (unsigned char)name[n];
        if (n >= 15u || c <= 0x20u || c >= 0x7Fu || c == '(' || c == ')' || c == '#') {
            return 0;
        }
    }
    return n > 0u;
}

int ps_canb_parse_spec(const char *spec, ps_canb_kind *kind, const char **arg)
{
    if (strncmp(spec, "socketcan:", 10) == 0 && spec[10] != '\0') {
        *kind = PS_CANB_SOCKETCAN;
        *arg = spec + 10;
        return PS_OK;
    }
    if (strncmp(spec, "log:", 4) == 0 && spec[4] != '\0') {
        *kind = PS_CANB_LOG;
        *arg = spec + 4;
        return PS_OK;
    }
    return PS_ERR_FORMAT;
}

int ps_canb_open(ps_canb *b, const char *spec, const ps_canb_options *opt, char *err,
                 size_t errlen)
{
    ps_canb_kind kind;
    const char *arg;
    memset(b, 0, sizeof *b);
    b->fd = -1;
    if (ps_canb_parse_spec(spec, &kind, &arg) != PS_OK) {
        (void)snprintf(err, errlen,
                       "--can '%s': expected socketcan:IFACE, log:FILE or log:- (stdout)", spec);
        return PS_ERR_FORMAT;
    }
    b->kind = kind;
    b->log = opt->log;
    if (kind == PS_CANB_LOG) {
        if (opt->log == NULL || !ps_logwriter_has_candump(opt->log)) {
            (void)snprintf(err, errlen, "--can %s: the log writer has no candump file", spec);
            return PS_ERR_ARG;
        }
        (void)snprintf(b->name, sizeof b->name, "%s", arg);
        return PS_OK;
    }
    return ps_canb_socketcan_open(b, arg, opt, err, errlen);
}

int ps_canb_send(ps_canb *b, const ps_can_frame *f, uint64_t t_us)
{
    int rc;
    if (b->kind == PS_CANB_LOG) {
        return ps_canb_log_send(b, f, t_us);
    }
    rc = ps_canb_socketcan_send(b, f);
    if (rc == PS_OK) {
        ps_canb_tee(b, f, t_us);
    }
    return rc;
}

int ps_canb_recv(ps_canb *b, ps_can_frame *f, uint64_t t_us)
{
    int rc;
    if (b->kind != PS_CANB_SOCKETCAN) {
        return 0;
    }
    rc = ps_canb_socketcan_recv(b, f);
    if (rc == 1) {
        ps_canb_tee(b, f, t_us);
    }
    return rc;
}

int ps_canb_link_up(const ps_canb *b)
{
    return b->kind == PS_CANB_SOCKETCAN ? ps_canb_socketcan_link_up(b) : 1;
}

void ps_canb_close(ps_canb *b)
{
    if (b->fd >= 0) {
        (void)close(b->fd);
    }
    b->fd = -1;
}
