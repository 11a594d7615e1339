/*
 * pedalsim/port.h - the port contract: what a platform provides so the core
 * and the portable application run on it: 13 functions.
 *
 * Who is who
 *   core (src/, libpedalsim.a)  the simulator, math, CAN codec, ring,
 *     formatter. Calls no function below; links against exactly
 *       core imports: ps_assert_failed memcpy memset memmove memcmp
 *     (tests/test-freestanding.sh reads that line and fails on any other
 *     external symbol, libgcc helpers and ps_port_* included). mem*: ISO C
 *     semantics; GCC emits them for struct copies even with -ffreestanding;
 *     hosted ports take libc's, bare metal its own (cortex-m7/mem.c).
 *   application  targets/replay/: runs the step loop, queues CAN frames.
 *   port         implements everything below: targets/cortex-m7/port_cm7.c
 *                (bare metal), targets/host-ref/port_host.c (hosted twin).
 *
 * Memory and reentrancy
 *   The core has no static or global mutable state (checked on both
 *   builds' objects): every object (ps_sim, ps_scenario...) is the
 *   caller's, in any storage, and a step is a function of its arguments.
 *   Core calls on different objects may run in different contexts; one
 *   object is never used by two at once. Stack on the Cortex-M7 (GCC 12
 *   -O2, static call graph, tests/test-cortex-m7.sh): ps_sim_step 4,564 B,
 *   ps_scenario_step (which steps the simulator) 4,620 B, ps_sim_init
 *   3,932 B, ps_scenario_init 4,004 B; size the stack for the deepest the
 *   application calls plus its own frames plus the interrupt frames. The
 *   validation entry ps_model_ergometer_accel (model.h) needs 7,804 B and
 *   is not for a port's step path.
 * Floating point
 *   IEEE binary64, round to nearest, subnormals kept (no flush-to-zero),
 *   FP exceptions not trapped: the reset state the port must set up
 *   (cortex-m7/startup.c: FPSCR = 0), or results differ from the host's.
 *
 * Contexts and time
 *   The application calls everything here from one context (the main
 *   loop). Interrupt handlers may use only the rings' driver side
 *   (pedalsim/ring.h), ps_port_time_us() (interrupt-safe) and the driver
 *   counters they own. The *step tick* paces the loop, the *time base*
 *   stamps events, both in us; neither enters the simulation (its time
 *   is step count x dt), so no number of a run depends on a port's clock.
 *
 * CAN: the driver model
 *   Two single-producer/single-consumer rings of ps_port_can_msg, owned
 *   by the port: TX (ps_port_can_send -> ring -> driver -> controller) and
 *   RX (controller -> driver -> ring -> ps_port_can_recv). A driver drains
 *   TX from its "TX FIFO free" interrupt, fills RX from "RX FIFO new
 *   message" stamping t_us with ps_port_time_us(), and makes
 *   ps_port_can_poll() "kick TX if the controller is idle". A port without
 *   a controller (QEMU) services both rings in ps_port_can_poll(); its bus
 *   prints each frame as a candump line. Send never blocks: a full TX ring
 *   drops the frame and counts it (frames are self-contained).
 *
 * Faults
 *   ps_assert_failed(file, line) (pedalsim/assert.h) is the fault hook:
 *   report the location if possible, then stop for good; it must not
 *   return. CPU faults end the same way.
 */
#ifndef PEDALSIM_PORT_H
#define PEDALSIM_PORT_H

#include <stddef.h>
#include <stdint.h>

#include "pedalsim/can.h"

#if defined(__GNUC__)
#define PS_PORT_NORETURN __attribute__((noreturn))
#else
#define PS_PORT_NORETURN
#endif

/* One classic CAN frame (pedalsim/can.h: identifier with the Linux-style
 * PS_CAN_EFF_FLAG / PS_CAN_RTR_FLAG bits, len 0..8, data) and its time. */
typedef struct {
    uint64_t t_us;      /* TX: stamp chosen by the sender (the replay uses the
                           simulation time); RX: ps_port_time_us() at reception */
    ps_can_frame frame;
} ps_port_can_msg;

/* Counts since ps_port_init(), each modulo 2^32 (at 1,000 frames/s: 49.7
 * days); tx_sent, rx_received and rx_overrun are written by the driver's
 * interrupts, so a read is per field, not a snapshot of all five. */
typedef struct {
    uint32_t tx_queued;   /* frames accepted by ps_port_can_send()       */
    uint32_t tx_dropped;  /* frames refused because the TX ring was full */
    uint32_t tx_sent;     /* frames the driver handed to the bus         */
    uint32_t rx_received; /* frames the driver put into the RX ring      */
    uint32_t rx_overrun;  /* frames the driver lost to a full RX ring    */
} ps_port_can_counters;

/* Bring up what the application uses: time base, console, CAN rings and
 * controller. Called once, first. Returns PS_OK or a negative PS_ERR_*. */
int ps_port_init(void);

/* Time base: microseconds since ps_port_init(), monotonic, never wraps
 * (64 bits); callable from interrupts. Resolution: the port's (cm7 and
 * host: 1 us, truncated). Changing the tick period keeps it continuous. */
uint64_t ps_port_time_us(void);

/* Step tick: start a periodic tick of period_us, the first one period_us
 * from now. PS_OK, or PS_ERR_RANGE when the port cannot make that period
 * (0 always; cm7: 250 .. 2^24 core cycles, i.e. 10 .. 671,088 us at
 * 25 MHz; host: 1 .. 1,000,000 us); a refused period leaves the tick as it
 * was. Called again while running, it restarts the tick at the new period
 * (ticks of the old one not yet waited for are dropped). */
int ps_port_tick_start(uint32_t period_us);

/* Sleep until the next tick. Returns the ticks elapsed since the previous
 * return (or since ps_port_tick_start()): 1 = on time, n > 1 = the loop
 * overran by n - 1 periods (missed ticks are not queued up), 0 = the tick
 * is not running (never started, or stopped: returns at once). */
uint32_t ps_port_tick_wait(void);

/* Stop the step tick: ps_port_tick_wait() then returns 0 at once, until
 * ps_port_tick_start() starts it again. The time base keeps running (cm7:
 * SysTick, which is also the time base, goes on interrupting at the last
 * period; its handler only counts time). */
void ps_port_tick_stop(void);

/* Queue one frame for transmission. PS_OK, PS_ERR_FULL (TX ring full:
 * dropped and counted), PS_ERR_ARG (NULL, len > 8, identifier beyond 11
 * bits / 29 bits with PS_CAN_EFF_FLAG, or PS_CAN_ERR_FLAG set). */
int ps_port_can_send(const ps_port_can_msg *m);

/* Take the oldest received frame: PS_OK, PS_ERR_EMPTY (nothing received),
 * or PS_ERR_ARG (NULL m). */
int ps_port_can_recv(ps_port_can_msg *m);

/* Service the controller from the main loop; call once per step. */
void ps_port_can_poll(void);

/* Copy the counters above into *c (NULL: nothing). */
void ps_port_can_get_counters(ps_port_can_counters *c);

/* Route transmitted frames back into the RX ring as well (the controller's
 * internal loopback test mode). on: 1 / 0. PS_OK, or PS_ERR_STATE when the
 * controller has no such mode. */
int ps_port_can_set_loopback(int on);

/* Diagnostic console (semihosting, UART, stdout): writes n bytes, may
 * block; keep it out of time-critical code on real hardware. Cannot fail
 * by contract: a write the platform reports as failed or incomplete is
 * remembered for ps_port_exit(). */
void ps_port_console_write(const char *s, size_t n);

/* The application's command line, "" when the platform has none (a board
 * without a debugger). Static storage, valid until exit. A line longer
 * than the port holds (cm7: 255 bytes with the program name, host: 1023)
 * is never passed on cut or as "" ("" runs the replay): the port refuses
 * it with an error line naming its limit and exit status 2. */
const char *ps_port_cmdline(void);

/* End the program with a status (0 = success, at most 255: a POSIX host
 * keeps only the low 8 bits). Flushes the console; when any console
 * output was lost, names that where it can (host and QEMU: standard error)
 * and turns status 0 into 1, so an incomplete output never passes. Bare
 * metal: reported to the debugger / QEMU, else the core halts. */
PS_PORT_NORETURN void ps_port_exit(int status);

#endif /* PEDALSIM_PORT_H */
