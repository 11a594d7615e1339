/*
 * cm7.h - internal interfaces between the files of the Cortex-M7 port
 * (targets/cortex-m7). The application sees only pedalsim/port.h.
 *
 * Files: startup.c (vector table, reset), fault.c (fault and assertion
 * hooks), console.c (semihosting console), port_cm7.c (pedalsim/port.h;
 * its CAN half is targets/replay/can_console.c), main.c, semihost.c,
 * mem.c, cm7.ld (memory layout).
 */
#ifndef PS_CM7_H
#define PS_CM7_H

#include <stddef.h>
#include <stdint.h>

#include "pedalsim/port.h"

/* Core clock. mps2-an500 under QEMU: SYSCLK 25 MHz (SysTick runs on it);
 * an STM32H7 at full speed: 480000000. Must be a multiple of 1 MHz. */
#ifndef PS_CM7_CORE_HZ
#define PS_CM7_CORE_HZ 25000000u
#endif
#if (PS_CM7_CORE_HZ % 1000000u) != 0u || PS_CM7_CORE_HZ == 0u
#error "PS_CM7_CORE_HZ must be a non-zero multiple of 1 MHz"
#endif

/* 1: enable the L1 instruction and data caches at reset (without them
 * every fetch from flash or AXI SRAM pays its wait states; QEMU does not
 * model caches, the maintenance writes are no-ops there). */
#ifndef PS_CM7_CACHES
#define PS_CM7_CACHES 1
#endif
#if (PS_CM7_CACHES != 0) && (PS_CM7_CACHES != 1)
#error "PS_CM7_CACHES must be 0 or 1"
#endif

/* Exit statuses of the image beyond the application's own (0 = pass,
 * 1 = a check failed, 2 = bad command line). */
#define PS_CM7_EXIT_ASSERT 70 /* PS_ASSERT failed in the core        */
#define PS_CM7_EXIT_FAULT 71  /* CPU fault (HardFault, BusFault ...) */
#define PS_CM7_EXIT_STACK 72  /* stack guard overwritten             */
/* A run that would have exited 0 but could not write all its console
 * output exits 1 (the application's "a check failed"), as the host twin. */
#define PS_CM7_EXIT_OUTPUT 1

/* Linker-script symbols (cm7.ld). */
extern uint32_t __stack_bottom[];
extern uint32_t __stack_top[];
extern uint32_t __data_start[];
extern uint32_t __data_end[];
extern const uint32_t __data_load[];
extern uint32_t __bss_start[];
extern uint32_t __bss_end[];

/* startup.c: the pattern the reset handler paints over the free stack,
 * and what it found. */
#define PS_CM7_STACK_PAINT 0x5AA5C33Cu
size_t ps_cm7_stack_size(void);
/* Bytes of stack ever used since reset (highest painted word overwritten). */
size_t ps_cm7_stack_used(void);
/* 0 when the lowest stack word (the guard) was overwritten. */
int ps_cm7_stack_guard_ok(void);

/* console.c */
void ps_cm7_console_init(void);
void ps_cm7_console_write(const char *s, size_t n);
void ps_cm7_console_str(const char *s);
void ps_cm7_console_flush(void);
/* 0 when a console write since ps_cm7_console_init() was incomplete. */
int ps_cm7_console_ok(void);
/* Write a NUL-terminated message to the host's standard error (not the
 * console: for reporting that the console failed). */
void ps_cm7_console_error(const char *s);

/* port_cm7.c: the SysTick handler (vector 15). */
void ps_cm7_systick_isr(void);
/* The longest command line the port takes from the debugger (bytes,
 * program name and separators included). */
#define PS_CM7_CMDLINE_MAX 255u
/* Non-zero when the debugger's command line was longer than
 * PS_CM7_CMDLINE_MAX: ps_port_cmdline() is then "", and main refuses to
 * run (exit 2) instead of running the replay. */
int ps_cm7_cmdline_refused(void);

/* fault.c: exception handlers (the vector table points at them). */
void ps_cm7_nmi_handler(void);
void ps_cm7_hardfault_handler(void);
void ps_cm7_memmanage_handler(void);
void ps_cm7_busfault_handler(void);
void ps_cm7_usagefault_handler(void);
void ps_cm7_unexpected_handler(void);
/* Print a one-line fault report and exit with `status`. */
PS_PORT_NORETURN void ps_cm7_fatal(const char *what, uint32_t detail, int status);

/* main.c */
PS_PORT_NORETURN void ps_cm7_main(void);

/* The reset handler (startup.c). */
void ps_cm7_reset_handler(void);

#endif /* PS_CM7_H */
