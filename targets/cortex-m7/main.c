/*
 * main.c - the Cortex-M7 image's main: bring up the port, run the portable
 * application (targets/replay) on the command line the debugger passed,
 * report the stack high-water mark, exit with the application's status.
 *
 * One target-only command comes first: `fault-test KIND` provokes a fault
 * so the test can check the fault path end to end (handler, report line,
 * exit status): KIND = div0 (integer division by zero, trapped: UsageFault),
 * udf (undefined instruction: UsageFault), assert (the core's assertion
 * hook, ps_assert_failed). Anything else after `fault-test` (no KIND, an
 * unknown one, a word after it) is a usage error, exit 2. After a usage
 * error of the application (its usage line printed, not `hello 2`) a '#'
 * line names it (the host comparison skips '#' lines).
 */
#include <stdint.h>

#include "app.h"
#include "cm7.h"
#include "pedalsim/assert.h"
#include "pedalsim/error.h"
#include "pedalsim/fmt.h"
#include "pedalsim/port.h"

static int starts_with(const char *s, const char *prefix)
{
    while (*prefix != '\0') {
        if (*s++ != *prefix++) {
            return 0;
        }
    }
    return 1;
}

/* s is exactly `word`, then nothing but spaces. */
static int is_only_word(const char *s, const char *word)
{
    while (*s == ' ') {
        s++;
    }
    while (*word != '\0') {
        if (*s++ != *word++) {
            return 0;
        }
    }
    while (*s == ' ') {
        s++;
    }
    return *s == '\0';
}

/* `fault-test` then nothing or a space: the target-only command. */
static int is_fault_test(const char *cmd)
{
    return starts_with(cmd, "fault-test") && (cmd[10] == '\0' || cmd[10] == ' ');
}

static int fault_test(const char *kind)
{
    if (is_only_word(kind, "div0")) {
        /* Both operands volatile: GCC turns 1 / x into a compare, and a
         * constant numerator could be folded. */
        volatile int32_t num = 7;
        volatile int32_t zero = 0;
        /* The division by zero is the point of this test. */
        /* cppcheck-suppress zerodiv */
        volatile int32_t r = num / zero; /* NOLINT(clang-analyzer-core.DivideZero): SDIV traps */
        (void)r;
    } else if (is_only_word(kind, "udf")) {
        __asm__ volatile("udf #0");
    } else if (is_only_word(kind, "assert")) {
        ps_assert_failed(__FILE__, __LINE__);
    }
    while (*kind == ' ') {
        kind++;
    }
    ps_app_puts("error: fault-test KIND: div0 | udf | assert, not '");
    ps_app_puts(kind);
    ps_app_puts("'\n");
    return PS_APP_EXIT_USAGE;
}

void ps_cm7_main(void)
{
    char line[96];
    ps_fmt_buf b;
    int status;
    const char *cmd;
    const int rc = ps_port_init();
    if (rc != PS_OK) {
        ps_cm7_fatal("port init", (uint32_t)-rc, PS_CM7_EXIT_FAULT);
    }
    cmd = ps_port_cmdline();
    if (ps_cm7_cmdline_refused()) {
        ps_fmt_init(&b, line, sizeof line);
        ps_fmt_str(&b, "error: command line longer than ");
        ps_fmt_u64(&b, PS_CM7_CMDLINE_MAX);
        ps_fmt_str(&b, " bytes\n");
        ps_port_console_write(line, b.len);
        status = PS_APP_EXIT_USAGE;
    } else if (is_fault_test(cmd)) {
        status = fault_test(cmd + 10);
    } else {
        status = ps_app_main(cmd);
        if (status == PS_APP_EXIT_USAGE && ps_app_usage_printed()) {
            /* the application's usage names the portable commands only */
            ps_app_puts("# cm7 target-only command: fault-test div0 | udf | assert\n");
        }
    }
    /* Target-only facts go on '#' lines, which the host comparison skips. */
    ps_fmt_init(&b, line, sizeof line);
    ps_fmt_str(&b, "# cm7 stack_used_bytes=");
    ps_fmt_u64(&b, ps_cm7_stack_used());
    ps_fmt_str(&b, " stack_size_bytes=");
    ps_fmt_u64(&b, ps_cm7_stack_size());
    ps_fmt_char(&b, '\n');
    ps_port_console_write(line, b.len);
    ps_port_exit(status);
}
