/*
 * console.c - the diagnostic console of the Cortex-M7 image: semihosting
 * SYS_WRITE to the host's ":tt" (QEMU: the semihosting chardev), buffered
 * so that a line costs one host round trip. Falls back to SYS_WRITE0 when
 * ":tt" cannot be opened. A write the host reports as incomplete (QEMU:
 * its standard output is a full disk or over the file size limit) is
 * remembered: ps_port_exit() then names it on the host's standard error
 * and turns status 0 into 1, as the host twin does. A board port replaces
 * these functions by a UART driver (the rest of the image does not change).
 */
#include <stddef.h>
#include <stdint.h>

#include "cm7.h"
#include "semihost.h"

#define PS_CM7_CONSOLE_BUF 512u

static char console_buf[PS_CM7_CONSOLE_BUF];
static size_t console_len;
static int32_t console_handle = -1;
static int console_failed;

void ps_cm7_console_init(void)
{
    console_len = 0u;
    console_failed = 0;
    console_handle = ps_sh_open_console();
}

int ps_cm7_console_ok(void)
{
    return !console_failed;
}

void ps_cm7_console_error(const char *s)
{
    const int32_t h = ps_sh_open_console_err();
    size_t n = 0u;
    while (s[n] != '\0') {
        n++;
    }
    if (h >= 0) {
        (void)ps_sh_write(h, s, n);
    }
}

void ps_cm7_console_flush(void)
{
    if (console_len == 0u) {
        return;
    }
    if (console_handle >= 0) {
        if (ps_sh_write(console_handle, console_buf, console_len) != 0) {
            console_failed = 1;
        }
    } else {
        /* SYS_WRITE0 needs a NUL-terminated string: send in pieces. */
        char piece[65];
        size_t i = 0u;
        while (i < console_len) {
            size_t k = 0u;
            while (k < sizeof piece - 1u && i < console_len) {
                piece[k++] = console_buf[i++];
            }
            piece[k] = '\0';
            ps_sh_write0(piece);
        }
    }
    console_len = 0u;
}

void ps_cm7_console_write(const char *s, size_t n)
{
    size_t i;
    for (i = 0u; i < n; i++) {
        if (console_len == PS_CM7_CONSOLE_BUF) {
            ps_cm7_console_flush();
        }
        console_buf[console_len++] = s[i];
        if (s[i] == '\n' && console_len > PS_CM7_CONSOLE_BUF / 2u) {
            ps_cm7_console_flush();
        }
    }
}

void ps_cm7_console_str(const char *s)
{
    size_t n = 0u;
    while (s[n] != '\0') {
        n++;
    }
    ps_cm7_console_write(s, n);
}
