/* semihost.c - the semihosting calls of semihost.h (bkpt 0xAB, Thumb). */
#include "semihost.h"

int32_t ps_sh_call(uint32_t op, uintptr_t arg)
{
    register uint32_t r0 __asm__("r0") = op;
    register uintptr_t r1 __asm__("r1") = arg;
    /* The host reads the argument block and may write memory (SYS_READ,
     * SYS_GET_CMDLINE): "memory" keeps the compiler from caching it. */
    __asm__ volatile("bkpt 0xAB" : "+r"(r0) : "r"(r1) : "memory");
    return (int32_t)r0;
}

void ps_sh_write0(const char *s)
{
    (void)ps_sh_call(PS_SH_SYS_WRITE0, (uintptr_t)s);
}

static int32_t open_tt(uint32_t mode)
{
    static const char tt[] = ":tt";
    const uint32_t block[3] = {(uint32_t)(uintptr_t)tt, mode, (uint32_t)(sizeof tt - 1u)};
    return ps_sh_call(PS_SH_SYS_OPEN, (uintptr_t)block);
}

int32_t ps_sh_open_console(void)
{
    return open_tt(PS_SH_MODE_W);
}

int32_t ps_sh_open_console_err(void)
{
    return open_tt(PS_SH_MODE_A);
}

int32_t ps_sh_write(int32_t handle, const void *buf, size_t n)
{
    const uint32_t block[3] = {(uint32_t)handle, (uint32_t)(uintptr_t)buf, (uint32_t)n};
    return ps_sh_call(PS_SH_SYS_WRITE, (uintptr_t)block);
}

int32_t ps_sh_get_cmdline(char *buf, size_t size)
{
    uint32_t block[2] = {(uint32_t)(uintptr_t)buf, (uint32_t)size};
    int32_t rc;
    if (size == 0u) {
        return -1;
    }
    buf[0] = '\0';
    rc = ps_sh_call(PS_SH_SYS_GET_CMDLINE, (uintptr_t)block);
    if (rc != 0 || block[1] >= size) {
        buf[0] = '\0';
        return -1;
    }
    buf[block[1]] = '\0';
    return (int32_t)block[1];
}

int ps_sh_has_exit_extended(void)
{
    static const char name[] = ":semihosting-features";
    const uint32_t open_block[3] = {(uint32_t)(uintptr_t)name, PS_SH_MODE_R,
                                    (uint32_t)(sizeof name - 1u)};
    uint8_t bytes[5] = {0u, 0u, 0u, 0u, 0u};
    uint32_t read_block[3];
    int32_t fd;
    int32_t left;
    uint32_t close_block[1];

    fd = ps_sh_call(PS_SH_SYS_OPEN, (uintptr_t)open_block);
    if (fd < 0) {
        return 0;
    }
    read_block[0] = (uint32_t)fd;
    read_block[1] = (uint32_t)(uintptr_t)bytes;
    read_block[2] = (uint32_t)sizeof bytes;
    left = ps_sh_call(PS_SH_SYS_READ, (uintptr_t)read_block);
    close_block[0] = (uint32_t)fd;
    (void)ps_sh_call(PS_SH_SYS_CLOSE, (uintptr_t)close_block);
    /* Magic "SHFB" then the feature byte; bit 0 = SYS_EXIT_EXTENDED. */
    if (left != 0 || bytes[0] != 0x53u || bytes[1] != 0x48u || bytes[2] != 0x46u ||
        bytes[3] != 0x42u) {
        return 0;
    }
    return (bytes[4] & 1u) != 0u;
}

void ps_sh_exit(int status)
{
    if (ps_sh_has_exit_extended()) {
        const uint32_t block[2] = {PS_SH_ADP_STOPPED_APPLICATION_EXIT, (uint32_t)status};
        (void)ps_sh_call(PS_SH_SYS_EXIT_EXTENDED, (uintptr_t)block);
    } else {
        /* AArch32 SYS_EXIT takes the reason in r1 itself, not a block. */
        (void)ps_sh_call(PS_SH_SYS_EXIT, status == 0 ? PS_SH_ADP_STOPPED_APPLICATION_EXIT
                                                     : PS_SH_ADP_STOPPED_RUNTIME_ERROR_UNKNOWN);
    }
    for (;;) {
        __asm__ volatile("bkpt 0x00");
    }
}
