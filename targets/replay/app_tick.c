/*
 * app_tick.c - `tick STEPS PERIOD_US`: the scenario in a paced real-time
 * loop, the way a firmware main loop runs it. The port's step tick fires
 * every PERIOD_US; each tick runs one scenario step (its CAN frames go
 * through the port's TX ring, serviced once per step), timed with the
 * port's time base. STEPS steps (at most the scenario's 6000). A tick that
 * arrives while a step is still running is an overrun: it is counted, not
 * queued (the next step starts at the next tick), as in a fixed-rate
 * base-rate task. The frames are exactly those of `replay`: pacing never
 * changes the numbers. Reports:
 *   check tick_count ok|FAIL       every wait returned >= 1 tick
 *   check tick_time_base ok|FAIL   the time base never went backwards and
 *                                  advanced by at least (ticks - 1) periods
 *   tick steps N                   steps completed
 *   # tick ... overruns, elapsed time, step compute time mean/max (the '#'
 *     line depends on the machine's speed)
 * Under QEMU, run with -icount: without it the emulated SysTick follows the
 * host's clock, and on a loaded host the tick_time_base check was seen to
 * fail by about one period (see tests/test-cortex-m7.sh).
 */
#include <stddef.h>
#include <stdint.h>

#include "app.h"
#include "app_selftest.h"
#include "pedalsim/can.h"
#include "pedalsim/error.h"
#include "pedalsim/fmt.h"
#include "pedalsim/port.h"
#include "pedalsim/scenario.h"

int ps_app_tick(unsigned long steps, unsigned long period_us)
{
    ps_scenario_config cfg;
    ps_can_frame frames[PS_CAN_TX_MAX_FRAMES];
    uint64_t t_prev;
    uint64_t t_start;
    uint64_t ticks = 0u;
    uint64_t overruns = 0u;
    uint64_t max_gap = 0u;
    uint64_t compute_sum = 0u;
    uint64_t compute_max = 0u;
    uint64_t done = 0u;
    uint64_t refused = 0u;
    int monotonic = 1;
    int counted = 1;
    int failed = 0;
    int rc;

    ps_scenario_config_default(&cfg);
    if (steps == 0u || steps > cfg.n_steps || period_us == 0u || period_us > 1000000u) {
        ps_app_puts("error: tick: STEPS 1..6000, PERIOD_US 1..1000000 and a period the port "
                    "can make (pedalsim/port.h)\n");
        return PS_APP_EXIT_USAGE;
    }
    rc = ps_scenario_init(&ps_app_scenario, &cfg, NULL);
    if (rc != PS_OK) {
        ps_app_puts("error: tick: scenario init failed\n");
        return PS_APP_EXIT_FAIL;
    }
    if (ps_port_tick_start((uint32_t)period_us) != PS_OK) {
        ps_app_line l;
        ps_app_line_start(&l, "error: tick: the port cannot make this period:");
        ps_app_line_u64(&l, period_us);
        ps_fmt_str(&l.b, " us");
        (void)ps_app_line_end(&l);
        return PS_APP_EXIT_USAGE;
    }
    t_start = ps_port_time_us();
    t_prev = t_start;
    while (done < steps) {
        const uint32_t n_ticks = ps_port_tick_wait();
        const uint64_t t = ps_port_time_us();
        uint64_t t_end;
        size_t n = 0u;
        size_t i;
        counted = counted && n_ticks >= 1u;
        ticks += n_ticks;
        overruns += n_ticks > 1u ? n_ticks - 1u : 0u;
        monotonic = monotonic && t >= t_prev;
        if (t - t_prev > max_gap) {
            max_gap = t - t_prev;
        }
        rc = ps_scenario_step(&ps_app_scenario, frames, PS_CAN_TX_MAX_FRAMES, &n);
        if (rc != PS_OK) {
            ps_app_line l;
            ps_app_line_start(&l, "error: tick: the simulation failed at step");
            ps_app_line_u64(&l, done + 1u);
            ps_fmt_str(&l.b, ": ");
            ps_fmt_str(&l.b, ps_strerror(rc));
            (void)ps_app_line_end(&l);
            break;
        }
        for (i = 0u; i < n; i++) {
            ps_port_can_msg m;
            m.t_us = ps_scenario_time_us(&ps_app_scenario);
            m.frame = frames[i];
            refused += ps_port_can_send(&m) != PS_OK;
        }
        ps_port_can_poll();
        t_end = ps_port_time_us();
        monotonic = monotonic && t_end >= t;
        compute_sum += t_end - t;
        if (t_end - t > compute_max) {
            compute_max = t_end - t;
        }
        t_prev = t_end;
        done++;
    }
    ps_port_tick_stop();
    failed += ps_app_check("tick_count", counted && ticks >= done);
    failed += ps_app_check("tick_time_base",
                           monotonic && t_prev - t_start + period_us >= ticks * period_us);
    failed += ps_app_check("tick_steps", done == steps && refused == 0u);
    {
        ps_app_line l;
        ps_app_line_start(&l, "tick steps");
        ps_app_line_u64(&l, done);
        (void)ps_app_line_end(&l);
        ps_app_line_start(&l, "# tick");
        ps_fmt_str(&l.b, " period_us=");
        ps_fmt_u64(&l.b, period_us);
        ps_fmt_str(&l.b, " ticks=");
        ps_fmt_u64(&l.b, ticks);
        ps_fmt_str(&l.b, " overruns=");
        ps_fmt_u64(&l.b, overruns);
        ps_fmt_str(&l.b, " elapsed_us=");
        ps_fmt_u64(&l.b, t_prev - t_start);
        ps_fmt_str(&l.b, " max_gap_us=");
        ps_fmt_u64(&l.b, max_gap);
        ps_fmt_str(&l.b, " step_us_mean=");
        /* double: no 64-bit integer division helper on 32-bit targets */
        ps_fmt_double_g(&l.b, done != 0u ? (double)compute_sum / (double)done : 0.0, 4u);
        ps_fmt_str(&l.b, " step_us_max=");
        ps_fmt_u64(&l.b, compute_max);
        (void)ps_app_line_end(&l);
    }
    return failed == 0 ? PS_APP_EXIT_OK : PS_APP_EXIT_FAIL;
}
