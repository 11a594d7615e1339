/*
 * semihost.h - ARM semihosting: the debug console and exit of the
 * Cortex-M7 image when it runs under QEMU (or a debugger that implements
 * semihosting, e.g. OpenOCD with `arm semihosting enable`).
 *
 * What it does
 *   Each call executes `bkpt 0xAB` with an operation number in r0 and an
 *   argument (block) pointer in r1; the host performs the operation and
 *   returns a value in r0 (ARM "Semihosting for AArch32 and AArch64",
 *   version 2.0). Only the operations this image needs are wrapped.
 *
 * Cost and caveats
 *   Every call stops the CPU and round-trips to the host (microseconds in
 *   QEMU, milliseconds over a debug probe): buffer output, never call it
 *   from a time-critical path. Without a debugger attached, `bkpt` raises
 *   a HardFault (or locks the core): a board build without a probe must
 *   route the console to a UART instead (port_cm7.c keeps the console
 *   behind one function for that reason).
 *
 * Target-private header (targets/cortex-m7); the portable code sees the
 * console only through pedalsim/port.h.
 */
#ifndef PS_CM7_SEMIHOST_H
#define PS_CM7_SEMIHOST_H

#include <stddef.h>
#include <stdint.h>

/* Operation numbers (ARM semihosting 2.0, table "Semihosting operations"). */
#define PS_SH_SYS_OPEN 0x01u
#define PS_SH_SYS_CLOSE 0x02u
#define PS_SH_SYS_WRITEC 0x03u
#define PS_SH_SYS_WRITE0 0x04u
#define PS_SH_SYS_WRITE 0x05u
#define PS_SH_SYS_READ 0x06u
#define PS_SH_SYS_SEEK 0x0Au
#define PS_SH_SYS_FLEN 0x0Cu
#define PS_SH_SYS_GET_CMDLINE 0x15u
#define PS_SH_SYS_EXIT 0x18u
#define PS_SH_SYS_EXIT_EXTENDED 0x20u

/* Reason codes of SYS_EXIT / SYS_EXIT_EXTENDED. */
#define PS_SH_ADP_STOPPED_APPLICATION_EXIT 0x20026u
#define PS_SH_ADP_STOPPED_RUNTIME_ERROR_UNKNOWN 0x20023u

/* SYS_OPEN mode 4 = "w", 8 = "a"; the special file ":tt" is the host's
 * console: opened "w" its standard output, "a" its standard error (the
 * SH_EXT_STDOUT_STDERR extension; QEMU implements it). */
#define PS_SH_MODE_W 4u
#define PS_SH_MODE_A 8u
#define PS_SH_MODE_R 0u

/* One semihosting call: op in r0, arg in r1; returns the host's r0. */
int32_t ps_sh_call(uint32_t op, uintptr_t arg);

/* Write a NUL-terminated string to the host console (SYS_WRITE0). */
void ps_sh_write0(const char *s);

/* Open the console for writing (":tt", mode "w"); returns a handle >= 0
 * or -1. */
int32_t ps_sh_open_console(void);
/* Open the host's standard error (":tt", mode "a"); a handle >= 0 or -1. */
int32_t ps_sh_open_console_err(void);

/* Write n bytes to handle (SYS_WRITE). Returns 0 when all were written,
 * else the number of bytes NOT written (the semihosting convention). */
int32_t ps_sh_write(int32_t handle, const void *buf, size_t n);

/* Copy the command line the host passed (QEMU: -semihosting-config
 * arg=...) into buf as a NUL-terminated string. Returns its length (0 when
 * the host has none: QEMU and OpenOCD then pass ""), or -1 when the call
 * failed, which QEMU and OpenOCD do only when the line and its NUL do not
 * fit in size bytes (buf is then ""). */
int32_t ps_sh_get_cmdline(char *buf, size_t size);

/* Non-zero when the host supports SYS_EXIT_EXTENDED (reads the
 * ":semihosting-features" magic file, semihosting 2.0 extension bit 0). */
int ps_sh_has_exit_extended(void);

/* Stop the program with an exit status. With SYS_EXIT_EXTENDED the host
 * sees `status` (QEMU: its process exit code); without it, 0 maps to
 * "application exit" and anything else to "run-time error" (QEMU exits 1).
 * Never returns (spins if the host ignores the request). */
__attribute__((noreturn)) void ps_sh_exit(int status);

#endif /* PS_CM7_SEMIHOST_H */
