/*
 * fault.c - the port's fault hooks: CPU exceptions and the core's
 * assertion hook (ps_assert_failed, pedalsim/assert.h).
 *
 * Every fault ends the same way: one line on the console, e.g.
 *     FAULT hardfault pc=0x00001234 lr=0x00000567 xpsr=0x01000003
 *           exc_return=0xfffffff9 cfsr=0x00008200 hfsr=0x40000000
 *           bfar=0x30000000 mmfar=0x30000000
 *     FAULT assert src/model.c:123
 * then exit with a distinct status (cm7.h: PS_CM7_EXIT_*), which QEMU
 * reports as its own exit code. A board without a debugger would instead
 * store the record in a no-init RAM section and wait for the watchdog; the
 * line is produced by one function (ps_cm7_fatal) for that reason.
 */
#include <stdint.h>

#include "cm7.h"
#include "cm7_regs.h"
#include "pedalsim/assert.h"
#include "pedalsim/fmt.h"

/* The stacked exception frame (ARMv7-M B1.5.6): r0-r3, r12, lr, pc, xpsr,
 * as words from the stack pointer at exception entry. */
#define PS_CM7_FRAME_LR 5
#define PS_CM7_FRAME_PC 6
#define PS_CM7_FRAME_XPSR 7

void ps_cm7_fault_report(const uint32_t *frame, uint32_t exc_return);

static void put_hex32(ps_fmt_buf *b, const char *name, uint32_t v)
{
    ps_fmt_char(b, ' ');
    ps_fmt_str(b, name);
    ps_fmt_str(b, "=0x");
    ps_fmt_hex(b, v, 8u);
}

void ps_cm7_fatal(const char *what, uint32_t detail, int status)
{
    char line[96];
    ps_fmt_buf b;
    ps_fmt_init(&b, line, sizeof line);
    ps_fmt_str(&b, "FAULT ");
    ps_fmt_str(&b, what);
    put_hex32(&b, "detail", detail);
    ps_fmt_char(&b, '\n');
    ps_cm7_console_write(line, b.len);
    ps_port_exit(status);
}

void ps_assert_failed(const char *file, int line)
{
    char text[160];
    ps_fmt_buf b;
    ps_fmt_init(&b, text, sizeof text);
    ps_fmt_str(&b, "FAULT assert ");
    ps_fmt_str(&b, file);
    ps_fmt_char(&b, ':');
    ps_fmt_i64(&b, line);
    if (ps_fmt_status(&b) != 0) {
        ps_fmt_init(&b, text, sizeof text);
        ps_fmt_str(&b, "FAULT assert (file name too long)");
    }
    ps_fmt_char(&b, '\n');
    ps_cm7_console_write(text, b.len);
    ps_port_exit(PS_CM7_EXIT_ASSERT);
}

void ps_cm7_fault_report(const uint32_t *frame, uint32_t exc_return)
{
    static const char *const names[16] = {
        "thread", "reset",    "nmi",      "hardfault", "memmanage", "busfault",
        "usagefault", "exc7", "exc8",     "exc9",      "exc10",     "svcall",
        "debugmon", "exc13",  "pendsv",   "systick"};
    const uint32_t active = PS_SCB_ICSR & PS_ICSR_VECTACTIVE_MASK;
    char line[200];
    ps_fmt_buf b;
    ps_fmt_init(&b, line, sizeof line);
    ps_fmt_str(&b, "FAULT ");
    if (active < 16u) {
        ps_fmt_str(&b, names[active]);
    } else {
        ps_fmt_str(&b, "irq");
        ps_fmt_u64(&b, active - 16u);
    }
    put_hex32(&b, "pc", frame[PS_CM7_FRAME_PC]);
    put_hex32(&b, "lr", frame[PS_CM7_FRAME_LR]);
    put_hex32(&b, "xpsr", frame[PS_CM7_FRAME_XPSR]);
    put_hex32(&b, "exc_return", exc_return);
    put_hex32(&b, "cfsr", PS_SCB_CFSR);
    put_hex32(&b, "hfsr", PS_SCB_HFSR);
    put_hex32(&b, "bfar", PS_SCB_BFAR);
    put_hex32(&b, "mmfar", PS_SCB_MMFAR);
    ps_fmt_char(&b, '\n');
    ps_cm7_console_write(line, b.len);
    ps_port_exit(PS_CM7_EXIT_FAULT);
}

/* Every fault vector: find the stacked frame (MSP or PSP, by EXC_RETURN
 * bit 2) and report it. Naked: no prologue may touch the faulting stack. */
#define PS_CM7_FAULT_ENTRY(name)                                                               \
    __attribute__((naked)) void name(void)                                                     \
    {                                                                                          \
        __asm__ volatile("tst lr, #4\n\t"                                                      \
                         "ite eq\n\t"                                                          \
                         "mrseq r0, msp\n\t"                                                   \
                         "mrsne r0, psp\n\t"                                                   \
                         "mov r1, lr\n\t"                                                      \
                         "b ps_cm7_fault_report\n\t");                                         \
    }

PS_CM7_FAULT_ENTRY(ps_cm7_nmi_handler)
PS_CM7_FAULT_ENTRY(ps_cm7_hardfault_handler)
PS_CM7_FAULT_ENTRY(ps_cm7_memmanage_handler)
PS_CM7_FAULT_ENTRY(ps_cm7_busfault_handler)
PS_CM7_FAULT_ENTRY(ps_cm7_usagefault_handler)
PS_CM7_FAULT_ENTRY(ps_cm7_unexpected_handler)
