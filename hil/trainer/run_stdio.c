/*
 * run_stdio.c - ps-trainer replaying a candump -L log: standard input's
 * lines in, the controller's frames out on standard output, the lines'
 * timestamps as the fail-safe clock (runner.h).
 */
#include <errno.h>
#include <stdio.h>
#include <string.h>

#include "candump_line.h"
#include "pedalsim/error.h"
#include "runner.h"

/* The replay's state, emit_stdio's context. */
typedef struct {
    uint64_t t_us;              /* timestamp of the frames written now           */
    const char *iface;
    int started;                /* a line has set the replay's clock             */
    uint64_t clock_us;          /* the replay's fail-safe clock (log time)       */
    unsigned long lineno;
    ps_trn_meas *m;             /* its unticked_us                                */
} stdio_ctx;

/* One answer as a candump -L line on standard output: 0, or -1 said. */
static int emit_stdio(void *ctx, const ps_can_frame *f)
{
    const stdio_ctx *c = (const stdio_ctx *)ctx;
    char buf[96];
    size_t n = ps_candump_format(buf, sizeof buf, c->t_us, c->iface, f);
    if (fwrite(buf, 1, n, stdout) != n) {
        fprintf(stderr, "ps-trainer: writing standard output: %s\n", strerror(errno));
        return -1;
    }
    return 0;
}

/* The fail-safe clock of a replay: every 10 ms of log time from the
 * previous line up to t_us (so a gap in the log fails safe, and sends
 * every keep-alive, at the times a bus would have), then at t_us (never
 * earlier than the previous line's: run_stdio refuses a line that goes
 * back). A gap beyond PS_TRN_REPLAY_MAX_GAP_US is ticked through its first
 * PS_TRN_REPLAY_MAX_GAP_US only, and reported. */
static int replay_clock(ps_tctl *t, uint64_t t_us, stdio_ctx *c)
{
    uint64_t *clock_us = &c->clock_us;
    ps_can_frame out[PS_TCTL_MAX_OUT];
    size_t n = 0, i;
    uint64_t end;
    if (!c->started) {
        *clock_us = t_us; /* the first line starts the clock, whatever its time (0 too) */
        c->started = 1;
    }
    end = t_us;
    if (t_us - *clock_us > PS_TRN_REPLAY_MAX_GAP_US) {
        end = *clock_us + PS_TRN_REPLAY_MAX_GAP_US;
        c->m->unticked_us += t_us - end;
        fprintf(stderr,
                "ps-trainer: -:%lu: a gap of %.6f s before this line: the fail-safe "
                "keep-alives after its first %.0f s are not written\n",
                c->lineno, (double)(t_us - *clock_us) * 1e-6,
                (double)PS_TRN_REPLAY_MAX_GAP_US * 1e-6);
    }
    while (*clock_us + 10000u < end && ps_trn_stop_signal == 0) {
        *clock_us += 10000u;
        c->t_us = *clock_us;
        (void)ps_tctl_poll(t, (int64_t)*clock_us * 1000, out, &n);
        for (i = 0; i < n; i++) {
            if (emit_stdio(c, &out[i]) != 0) {
                return -1;
            }
        }
    }
    *clock_us = t_us;
    c->t_us = t_us;
    (void)ps_tctl_poll(t, (int64_t)t_us * 1000, out, &n);
    for (i = 0; i < n; i++) {
        if (emit_stdio(c, &out[i]) != 0) {
            return -1;
        }
    }
    return 0;
}

enum { LINE_OK, LINE_EOF, LINE_LONG, LINE_NUL, LINE_ERR };

/* One line of standard input, without its newline, into buf (cap bytes,
 * NUL-terminated; the last line may lack the newline). LINE_OK; LINE_EOF
 * (nothing left); LINE_LONG (more than cap - 2 characters); LINE_NUL (a NUL
 * byte, at column *col from 1: fgets would hide the rest of the line);
 * LINE_ERR (a read error, errno). */
static int read_line(char *buf, size_t cap, size_t *col)
{
    size_t n = 0;
    int ch;
    while ((ch = getc(stdin)) != EOF && ch != '\n') {
        if (ch == '\0') {
            *col = n + 1;
            return LINE_NUL;
        }
        if (n + 2 >= cap) {
            return LINE_LONG;
        }
        buf[n++] = (char)ch;
    }
    if (ch == EOF && ferror(stdin)) {
        return LINE_ERR;
    }
    if (ch == EOF && n == 0) {
        return LINE_EOF;
    }
    buf[n] = '\0';
    return LINE_OK;
}

int ps_trn_run_stdio(ps_tctl *t, ps_trn_meas *m, const ps_trn_opts *o)
{
    char line[512], iface[16];
    unsigned long lineno = 0;
    stdio_ctx c;
    uint64_t prev_us = 0;
    int r, have_prev = 0;
    size_t col = 0;
    memset(&c, 0, sizeof c);
    c.m = m;
    m->ran = 1;
    while (ps_trn_stop_signal == 0 && (r = read_line(line, sizeof line, &col)) != LINE_EOF) {
        ps_can_frame f;
        const char *why = "";
        uint64_t t_us = 0;
        lineno++;
        if (r == LINE_ERR && errno == EINTR && ps_trn_stop_signal != 0) {
            break; /* SIGINT / SIGTERM while waiting for input (live candump -L
                    * into a pipe): a clean stop, what was read is kept */
        }
        if (r == LINE_ERR) {
            fprintf(stderr, "ps-trainer: reading standard input: %s\n", strerror(errno));
            return 1;
        }
        if (r == LINE_LONG) {
            fprintf(stderr, "ps-trainer: -:%lu: line longer than %zu characters\n", lineno,
                    sizeof line - 2);
            return 2;
        }
        if (r == LINE_NUL) {
            fprintf(stderr, "ps-trainer: -:%lu: unexpected character (NUL) at column %zu\n",
                    lineno, col);
            return 2;
        }
        if (line[0] == '\0') {
            continue;
        }
        r = ps_candump_parse(line, &t_us, iface, sizeof iface, &f, &why);
        if ((r == PS_OK || r == PS_ERR_UNKNOWN) && have_prev && t_us < prev_us) {
            /* every line, the frames not consumed too: the log is in time
             * order or it is not a log of one bus */
            fprintf(stderr,
                    "ps-trainer: -:%lu: timestamp %llu.%06llu s is earlier than the previous "
                    "line's %llu.%06llu s (a replay needs its lines in time order)\n",
                    lineno, (unsigned long long)(t_us / 1000000u),
                    (unsigned long long)(t_us % 1000000u),
                    (unsigned long long)(prev_us / 1000000u),
                    (unsigned long long)(prev_us % 1000000u));
            return 2;
        }
        if (r == PS_OK || r == PS_ERR_UNKNOWN) {
            prev_us = t_us;
            have_prev = 1;
        }
        if (r == PS_ERR_UNKNOWN) {
            /* a remote, CAN FD or error frame: on a bus it never reaches the
             * controller either; counted, the replay goes on */
            if (strcmp(why, PS_CANDUMP_WHY_REMOTE) == 0) {
                m->rx_remote++;
            } else if (strcmp(why, PS_CANDUMP_WHY_FD) == 0) {
                m->rx_fd++;
            } else {
                m->rx_error++; /* PS_CANDUMP_WHY_ERROR */
            }
            if (m->first_not_data == 0) {
                m->first_not_data = lineno;
            }
            continue;
        }
        if (r != PS_OK) {
            fprintf(stderr, "ps-trainer: -:%lu: not a candump -L line: %s\n", lineno, why);
            return 2;
        }
        c.iface = o->iface != NULL ? o->iface : iface;
        c.lineno = lineno;
        m->lineno = lineno;
        if (replay_clock(t, t_us, &c) != 0 ||
            ps_trn_feed(t, m, o, &f, (int64_t)t_us * 1000, (double)t_us * 1e-6, emit_stdio,
                        &c) != 0) {
            return 1; /* emit_stdio said why */
        }
    }
    if (fflush(stdout) != 0) {
        fprintf(stderr, "ps-trainer: writing standard output: %s\n", strerror(errno));
        return 1;
    }
    return 0;
}
