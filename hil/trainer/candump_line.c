/* candump_line.c - candump -L lines (candump_line.h). */
#include "candump_line.h"

#include <stdio.h>
#include <string.h>

#include "../../targets/linux/can_backend.h"
#include "pedalsim/error.h"

static int hexval(char c)
{
    if (c >= '0' && c <= '9') {
        return c - '0';
    }
    if (c >= 'A' && c <= 'F') {
        return c - 'A' + 10;
    }
    if (c >= 'a' && c <= 'f') {
        return c - 'a' + 10;
    }
    return -1;
}

static int bad(const char **why, const char *what)
{
    *why = what;
    return PS_ERR_FORMAT;
}

/* A well-formed line of a frame that is not a classic data frame. */
static int not_data(const char **why, const char *what)
{
    *why = what;
    return PS_ERR_UNKNOWN;
}

int ps_candump_parse(const char *line, uint64_t *t_us, char *iface, size_t cap,
                     ps_can_frame *f, const char **why)
{
    const char *p = line;
    uint64_t sec = 0, frac = 0;
    int nd = 0, nf = 0, n;
    uint32_t id = 0;
    size_t k;
    if (*p++ != '(') {
        return bad(why, "expected '(' and a timestamp");
    }
    while (*p >= '0' && *p <= '9') {
        if (sec <= PS_CANDUMP_MAX_S) { /* beyond it, the value only grows: no wrap */
            sec = sec * 10u + (uint64_t)(*p - '0');
        }
        p++;
        nd++;
    }
    if (nd == 0 || *p++ != '.') {
        return bad(why, "timestamp: expected SECONDS.FRACTION");
    }
    if (sec > PS_CANDUMP_MAX_S) {
        return bad(why, "timestamp: more than 9000000000 seconds");
    }
    while (*p >= '0' && *p <= '9' && nf < 9) {
        frac = frac * 10u + (uint64_t)(*p++ - '0');
        nf++;
    }
    if (nf == 0 || *p++ != ')' || *p++ != ' ') {
        return bad(why, "timestamp: expected SECONDS.FRACTION) and a space");
    }
    for (n = nf; n < 6; n++) {
        frac *= 10u;
    }
    for (; n > 6; n--) {
        frac /= 10u;
    }
    *t_us = sec * 1000000u + frac;
    for (k = 0; *p != ' ' && *p != '\0'; p++, k++) {
        if (k + 1 >= cap || k >= 15) {
            return bad(why, "interface name longer than 15 characters");
        }
        iface[k] = *p;
    }
    if (k == 0 || *p++ != ' ') {
        return bad(why, "expected an interface name and a space");
    }
    iface[k] = '\0';
    if (!ps_canb_iface_name_ok(iface)) {
        return bad(why, "interface name: a control byte, '(', ')' or '#' (not echoed)");
    }
    for (n = 0; hexval(p[n]) >= 0; n++) {
        if (n < 8) {
            id = (id << 4) | (uint32_t)hexval(p[n]);
        }
    }
    if ((n != 3 && n != 8) || p[n] != '#') {
        return bad(why, "identifier: expected 3 or 8 hex digits and '#'");
    }
    if (n == 3 && id > PS_CAN_SFF_MASK) {
        return bad(why, "11-bit identifier above 7FF");
    }
    if (n == 8 && (id & 0x20000000u) != 0) {
        /* how candump -L writes an error frame (candump -e): CAN_ERR_FLAG in the id */
        return not_data(why, PS_CANDUMP_WHY_ERROR);
    }
    if (n == 8 && id > 0x1FFFFFFFu) {
        return bad(why, "29-bit identifier above 1FFFFFFF");
    }
    p += n + 1;
    if (*p == 'R' || *p == 'r') {
        return not_data(why, PS_CANDUMP_WHY_REMOTE);
    }
    if (*p == '#') {
        return not_data(why, PS_CANDUMP_WHY_FD);
    }
    memset(f, 0, sizeof *f);
    f->id = n == 8 ? (id | PS_CAN_EFF_FLAG) : id;
    for (k = 0; hexval(p[0]) >= 0; k++) {
        if (hexval(p[1]) < 0) {
            const char c = p[1];
            return bad(why, c == '\0' || c == ' ' || c == '\t' || c == '\r' || c == '\n'
                                ? "data: an odd number of hex digits"
                                : "data: a character that is not a hex digit");
        }
        if (k == 8) {
            return bad(why, "data: more than 8 bytes");
        }
        f->data[k] = (uint8_t)(hexval(p[0]) * 16 + hexval(p[1]));
        p += 2;
    }
    f->len = (uint8_t)k;
    while (*p == ' ' || *p == '\t' || *p == '\r' || *p == '\n') {
        p++;
    }
    if (*p != '\0') {
        return bad(why, "unexpected characters after the data");
    }
    return PS_OK;
}

size_t ps_candump_format(char *buf, size_t cap, uint64_t t_us, const char *iface,
                         const ps_can_frame *f)
{
    int n, k;
    if ((f->id & PS_CAN_EFF_FLAG) != 0) {
        n = snprintf(buf, cap, "(%llu.%06llu) %s %08X#", (unsigned long long)(t_us / 1000000u),
                     (unsigned long long)(t_us % 1000000u), iface,
                     (unsigned)(f->id & 0x1FFFFFFFu));
    } else {
        n = snprintf(buf, cap, "(%llu.%06llu) %s %03X#", (unsigned long long)(t_us / 1000000u),
                     (unsigned long long)(t_us % 1000000u), iface,
                     (unsigned)(f->id & PS_CAN_SFF_MASK));
    }
    for (k = 0; k < f->len && k < 8 && n > 0 && (size_t)n + 3 < cap; k++) {
        n += snprintf(buf + n, cap - (size_t)n, "%02X", f->data[k]);
    }
    if (n > 0 && (size_t)n + 1 < cap) {
        buf[n++] = '\n';
        buf[n] = '\0';
    }
    return n > 0 ? (size_t)n : 0;
}
