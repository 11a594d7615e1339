/*
 * port_cm7.c - pedalsim/port.h on a bare Cortex-M7: time base and step
 * tick from SysTick, command line and exit through semihosting. The CAN
 * half of the contract is the console stand-in controller
 * (targets/replay/can_console.c: QEMU's machine has no CAN controller),
 * the console is console.c.
 *
 * SysTick runs on the core clock (PS_CM7_CORE_HZ) from ps_port_init() on,
 * with a 1 ms period until ps_port_tick_start() sets the step period; its
 * interrupt advances a 64-bit microsecond count, so the time base is
 * elapsed_us + the cycles counted in the current period.
 */
#include <stddef.h>
#include <stdint.h>

#include "cm7.h"
#include "can_console.h"
#include "cm7_regs.h"
#include "pedalsim/error.h"
#include "pedalsim/port.h"
#include "semihost.h"

#define PS_CM7_CYCLES_PER_US (PS_CM7_CORE_HZ / 1000000u)
#define PS_CM7_DEFAULT_PERIOD_US 1000u
/* The shortest tick: 250 core cycles (10 us at 25 MHz), room for the
 * handler's entry, its 64-bit adds and the exit between two ticks (a reload
 * of a few cycles, or 0 at a 1 MHz clock, never lets the loop run). */
#define PS_CM7_MIN_PERIOD_CYCLES 250u

/* Shared with the SysTick handler (written there, read with it masked). */
static volatile uint64_t elapsed_us; /* time at the start of the current period */
static volatile uint64_t ticks;      /* SysTick interrupts since init           */
static volatile uint32_t period_us;  /* current SysTick period                  */

/* Main loop only. */
static uint64_t ticks_seen;
static int tick_running;
static char cmdline[PS_CM7_CMDLINE_MAX + 1u];
static const char *cmdline_args = "";
static int cmdline_refused; /* the host's line did not fit cmdline[] */

void ps_cm7_systick_isr(void)
{
    elapsed_us = elapsed_us + period_us;
    ticks = ticks + 1u;
}

/* Program SysTick for a period; with SysTick masked by the caller. */
static void systick_program(uint32_t us)
{
    PS_SYST_CSR = 0u;
    PS_SYST_RVR = us * PS_CM7_CYCLES_PER_US - 1u;
    PS_SYST_CVR = 0u; /* any write clears the counter and COUNTFLAG */
    period_us = us;
    PS_SCB_ICSR = (1u << 25); /* PENDSTCLR: drop a tick of the old period */
    PS_SYST_CSR = PS_SYST_CSR_ENABLE | PS_SYST_CSR_TICKINT | PS_SYST_CSR_CLKSOURCE;
}

static int period_ok(uint32_t us)
{
    return us >= (PS_CM7_MIN_PERIOD_CYCLES + PS_CM7_CYCLES_PER_US - 1u) / PS_CM7_CYCLES_PER_US &&
           us <= (PS_SYST_RELOAD_MAX + 1u) / PS_CM7_CYCLES_PER_US;
}

/* Microseconds into the current period (counter counts down from RVR). */
static uint32_t in_period_us(uint32_t cvr)
{
    return (PS_SYST_RVR - cvr) / PS_CM7_CYCLES_PER_US;
}

int ps_port_init(void)
{
    const char *p;
    ps_cm7_console_init();
    /* argv[0] is the program name (QEMU: the first arg=); the rest is the
     * application's command line. */
    /* QEMU's SYS_GET_CMDLINE fails only when the line does not fit (it
     * passes "" when there is none): never run a cut or empty line. */
    cmdline_refused = ps_sh_get_cmdline(cmdline, sizeof cmdline) < 0;
    if (!cmdline_refused && cmdline[0] != '\0') {
        p = cmdline;
        while (*p != '\0' && *p != ' ') {
            p++;
        }
        while (*p == ' ') {
            p++;
        }
        cmdline_args = p;
    }
    /* SysTick below every other priority would be wrong for a step tick:
     * give it the highest configurable priority (0). */
    PS_SCB_SHPR3 &= 0x00FFFFFFu;
    elapsed_us = 0u;
    ticks = 0u;
    ticks_seen = 0u;
    tick_running = 0;
    systick_program(PS_CM7_DEFAULT_PERIOD_US);
    return ps_can_console_init();
}

uint64_t ps_port_time_us(void)
{
    const uint32_t primask = ps_cm7_irq_save();
    uint64_t base = elapsed_us;
    uint32_t cvr = PS_SYST_CVR;
    if ((PS_SCB_ICSR & PS_ICSR_PENDSTSET) != 0u) {
        /* Wrapped, handler not run yet: the period is over. */
        cvr = PS_SYST_CVR;
        base += period_us;
    }
    ps_cm7_irq_restore(primask);
    return base + in_period_us(cvr);
}

int ps_port_tick_start(uint32_t us)
{
    uint32_t primask;
    if (!period_ok(us)) {
        return PS_ERR_RANGE;
    }
    primask = ps_cm7_irq_save();
    {
        /* Keep the time base continuous across the period change. */
        uint64_t base = elapsed_us;
        uint32_t cvr = PS_SYST_CVR;
        if ((PS_SCB_ICSR & PS_ICSR_PENDSTSET) != 0u) {
            cvr = PS_SYST_CVR;
            base += period_us;
        }
        elapsed_us = base + in_period_us(cvr);
    }
    systick_program(us);
    ticks_seen = ticks;
    tick_running = 1;
    ps_cm7_irq_restore(primask);
    return PS_OK;
}

uint32_t ps_port_tick_wait(void)
{
    if (!tick_running) {
        return 0u;
    }
    for (;;) {
        /* Check and sleep with interrupts masked: a tick between the check
         * and WFI still wakes WFI (it wakes on pending, not taken, IRQs). */
        const uint32_t primask = ps_cm7_irq_save();
        const uint64_t now = ticks;
        if (now != ticks_seen) {
            const uint64_t n = now - ticks_seen;
            ticks_seen = now;
            ps_cm7_irq_restore(primask);
            return n > 0xFFFFFFFFu ? 0xFFFFFFFFu : (uint32_t)n;
        }
        ps_cm7_wfi();
        ps_cm7_irq_restore(primask);
    }
}

void ps_port_tick_stop(void)
{
    tick_running = 0;
}

void ps_port_console_write(const char *s, size_t n)
{
    ps_cm7_console_write(s, n);
}

const char *ps_port_cmdline(void)
{
    return cmdline_args;
}

int ps_cm7_cmdline_refused(void)
{
    return cmdline_refused;
}

void ps_port_exit(int status)
{
    if (!ps_cm7_stack_guard_ok()) {
        ps_cm7_console_str("FAULT stack guard overwritten\n");
        status = PS_CM7_EXIT_STACK;
    }
    ps_cm7_console_flush();
    if (!ps_cm7_console_ok()) {
        /* The output is incomplete: not a success (as on the host twin). */
        ps_cm7_console_error("pedalsim-cm7: write error on the console\n");
        if (status == 0) {
            status = PS_CM7_EXIT_OUTPUT;
        }
    }
    ps_sh_exit(status);
}
