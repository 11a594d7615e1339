/* logwriter.c - the log writer thread of logwriter.h. */
#include "logwriter.h"
#include "out_file.h"

#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <poll.h>
#include <signal.h>
#include <stdlib.h>
#include <string.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "pedalsim/error.h"

#define WRITER_STACK_BYTES ((size_t)256 * 1024)
#define EFF_FLAG 0x80000000u

static const char hexd[] = "0123456789ABCDEF";

static size_t put_hex(char *p, uint32_t v, unsigned digits)
{
    unsigned i;
    for (i = 0; i < digits; i++) {
        p[digits - 1u - i] = hexd[(v >> (4u * i)) & 0xFu];
    }
    return digits;
}

size_t ps_logwriter_format_frame(char *buf, size_t size, const char *iface, const ps_logframe *f)
{
    char tmp[128];
    int n;
    size_t k;
    unsigned i;
    unsigned len = f->len;
    if (len > 8u) {
        len = 8u;
    }
    n = snprintf(tmp, sizeof tmp, "(%llu.%06llu) %s ", (unsigned long long)(f->t_us / 1000000u),
                 (unsigned long long)(f->t_us % 1000000u), iface);
    if (n < 0 || (size_t)n >= sizeof tmp - 32) {
        return 0;
    }
    k = (size_t)n;
    if ((f->id & EFF_FLAG) != 0) {
        k += put_hex(tmp + k, f->id & 0x1FFFFFFFu, 8);
    } else {
        k += put_hex(tmp + k, f->id & 0x7FFu, 3);
    }
    tmp[k++] = '#';
    for (i = 0; i < len; i++) {
        k += put_hex(tmp + k, f->data[i], 2);
    }
    tmp[k++] = '\n';
    if (k >= size) {
        return 0;
    }
    memcpy(buf, tmp, k);
    buf[k] = '\0';
    return k;
}

static int64_t now_ns(void)
{
    struct timespec ts;
    (void)clock_gettime(CLOCK_MONOTONIC, &ts);
    return (int64_t)ts.tv_sec * 1000000000LL + (int64_t)ts.tv_nsec;
}

static int stop_requested(const ps_logwriter *w)
{
    /* atomic: the flag is set by another thread's signal handler */
    return w->stop_request != NULL && __atomic_load_n(w->stop_request, __ATOMIC_ACQUIRE) != 0;
}

static uint64_t count_nl(const char *p, size_t n)
{
    uint64_t k = 0;
    const char *e = p + n;
    while (p < e && (p = memchr(p, '\n', (size_t)(e - p))) != NULL) {
        k++;
        p++;
    }
    return k;
}

static void fail(ps_logwriter *w, ps_logstream *s, int e, size_t off)
{
    s->err = e != 0 ? e : EIO;
    s->lines_lost += count_nl(s->buf + off, s->len - off);
    s->len = 0;
    if (e != ETIMEDOUT) {
        __atomic_store_n(&w->failed, 1, __ATOMIC_RELEASE);
    }
}

/* Writes the buffer: a regular file in one go, anything else in whole lines
 * of at most PIPE_BUF bytes once poll says there is room (never blocks). */
static void flush(ps_logwriter *w, ps_logstream *s)
{
    size_t off = 0;
    int64_t since = now_ns();
    int64_t stop_seen = 0;
    while (s->err == 0 && off < s->len) {
        size_t n = s->len - off;
        ssize_t k;
        if (!s->is_regular) {
            struct pollfd pf;
            int pr;
            if (n > PIPE_BUF) {
                const char *nl = s->buf + off + PIPE_BUF;
                while (nl > s->buf + off && nl[-1] != '\n') {
                    nl--;
                }
                n = nl > s->buf + off ? (size_t)(nl - (s->buf + off)) : PIPE_BUF;
            }
            pf.fd = s->fd;
            pf.events = POLLOUT;
            pf.revents = 0;
            pr = poll(&pf, 1, (int)(PS_LOGWRITER_POLL_NS / 1000000L));
            if (pr < 0 && errno != EINTR) {
                fail(w, s, errno, off);
                return;
            }
            if (pr <= 0) {
                if (stop_requested(w)) {
                    int64_t t = now_ns();
                    if (stop_seen == 0) {
                        stop_seen = t;
                    }
                    if (t - (since > stop_seen ? since : stop_seen) >
                        (int64_t)PS_LOGWRITER_STALL_MS * 1000000LL) {
                        fail(w, s, ETIMEDOUT, off);
                        return;
                    }
                }
                continue;
            }
        }
        k = write(s->fd, s->buf + off, n);
        if (k < 0) {
            if (errno == EINTR || errno == EAGAIN) {
                continue;
            }
            fail(w, s, errno, off);
            return;
        }
        s->lines_written += count_nl(s->buf + off, (size_t)k);
        off += (size_t)k;
        since = now_ns();
    }
    s->len = 0;
}

/* Room for one more line of up to `need` bytes, flushing first if needed. */
static int room(ps_logwriter *w, ps_logstream *s, size_t need)
{
    if (s->err != 0) {
        return 0;
    }
    if (PS_LOGWRITER_BUF_BYTES - s->len < need) {
        flush(w, s);
    }
    return s->err == 0;
}

static size_t drain_frames(ps_logwriter *w)
{
    ps_logframe f;
    ps_logstream *s = &w->candump;
    size_t n = 0;
    while (ps_logring_pop(&w->frames, &f) == PS_OK) {
        if (room(w, s, 128)) {
            s->len += ps_logwriter_format_frame(s->buf + s->len, PS_LOGWRITER_BUF_BYTES - s->len,
                                                w->iface, &f);
        } else {
            s->lines_lost++;
        }
        n++;
    }
    return n;
}

/* Longest %.17g of a double: "-1.2345678901234567e-308" (24) + separator. */
#define CELL_BYTES 26u

static size_t drain_rows(ps_logwriter *w)
{
    double v[PS_LOGWRITER_MAX_COLS];
    ps_logstream *s = &w->csv;
    size_t n = 0;
    while (ps_logring_pop(&w->rows, v) == PS_OK) {
        if (room(w, s, CELL_BYTES * w->n_cols + 1u)) {
            size_t i;
            for (i = 0; i < w->n_cols; i++) {
                int k = snprintf(s->buf + s->len, PS_LOGWRITER_BUF_BYTES - s->len,
                                 i + 1 < w->n_cols ? "%.17g," : "%.17g\n", v[i]);
                s->len += k > 0 ? (size_t)k : 0u;
            }
        } else {
            s->lines_lost++;
        }
        n++;
    }
    return n;
}

static void publish(ps_logwriter *w)
{
    /* the CSV's first line is its header: counted neither as a row
     * written nor as a row lost */
    const uint64_t hdr = w->csv.lines_written > 0 ? 1u : 0u;
    const uint64_t hdr_lost = hdr == 0u && w->csv.lines_lost > 0 ? 1u : 0u;
    __atomic_store_n(&w->frames_written, w->candump.lines_written, __ATOMIC_RELAXED);
    __atomic_store_n(&w->rows_written, w->csv.lines_written - hdr, __ATOMIC_RELAXED);
    __atomic_store_n(&w->frames_lost, w->candump.lines_lost, __ATOMIC_RELAXED);
    __atomic_store_n(&w->rows_lost, w->csv.lines_lost - hdr_lost, __ATOMIC_RELAXED);
}

static void *writer_main(void *arg)
{
    ps_logwriter *w = (ps_logwriter *)arg;
    struct timespec poll_ts;
    poll_ts.tv_sec = 0;
    poll_ts.tv_nsec = PS_LOGWRITER_POLL_NS;
    for (;;) {
        int stopping = __atomic_load_n(&w->stop, __ATOMIC_ACQUIRE);
        size_t n = drain_frames(w) + drain_rows(w);
        if (w->candump.fd >= 0 && w->candump.len > 0) {
            flush(w, &w->candump);
        }
        if (w->csv.fd >= 0 && w->csv.len > 0) {
            flush(w, &w->csv);
        }
        publish(w);
        if (stopping) {
            /* Everything pushed before stop was set is drained now. */
            break;
        }
        if (n == 0) {
            (void)nanosleep(&poll_ts, NULL);
        }
    }
    return NULL;
}

static void stream_init(ps_logstream *s, const char *path, const char *what)
{
    memset(s, 0, sizeof *s);
    s->fd = -1;
    s->path = path;
    s->what = what;
}

/* Opens without truncating and locks a regular file (see "Locking"). */
static int open_out(ps_logstream *s, char *err, size_t errlen)
{
    struct stat st;
    char msg[256];
    s->buf = (char *)malloc(PS_LOGWRITER_BUF_BYTES);
    if (s->buf == NULL) {
        (void)snprintf(err, errlen, "%s '%s': out of memory", s->what, s->path);
        return PS_ERR_STATE;
    }
    if (strcmp(s->path, "-") == 0) {
        s->is_stdout = 1;
        s->fd = STDOUT_FILENO;
    } else if ((s->fd = ps_out_dup_own(s->path, msg, sizeof msg)) != -1) {
        /* /dev/stdout, /dev/fd/N: the descriptor as given (a file the shell
         * opened to append is appended to, never locked or emptied) */
        s->inherited = 1;
        if (s->fd < 0) {
            s->fd = -1;
            (void)snprintf(err, errlen, "%s: %s", s->what, msg);
            return PS_ERR_STATE;
        }
    } else {
        s->fd = open(s->path, O_WRONLY | O_CLOEXEC | O_NOCTTY);
        if (s->fd < 0 && errno == ENOENT) {
            /* a new file: removed again if the open of the logs fails later
             * (the other file locked, say), so a refused run leaves none */
            s->fd = open(s->path, O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC | O_NOCTTY, 0666);
            s->created = s->fd >= 0;
            if (s->fd < 0 && errno == EEXIST) {
                /* a dangling symbolic link (O_EXCL does not follow it), or a
                 * file made meanwhile: created as before, and kept */
                s->fd = open(s->path, O_WRONLY | O_CREAT | O_CLOEXEC | O_NOCTTY, 0666);
            }
        }
        if (s->fd < 0) {
            (void)snprintf(err, errlen, "cannot create %s '%s': %s", s->what, s->path,
                           strerror(errno));
            return PS_ERR_STATE;
        }
    }
    if (fstat(s->fd, &st) != 0) {
        (void)snprintf(err, errlen, "%s '%s': %s", s->what, s->path, strerror(errno));
        return PS_ERR_STATE;
    }
    s->is_regular = S_ISREG(st.st_mode) ? 1 : 0;
    if (s->is_regular && !s->is_stdout && !s->inherited && flock(s->fd, LOCK_EX | LOCK_NB) != 0) {
        if (errno == EWOULDBLOCK) {
            (void)snprintf(err, errlen, "%s '%s' is being written by another process "
                                        "(locked); not touched",
                           s->what, s->path);
        } else {
            (void)snprintf(err, errlen, "%s '%s': cannot lock: %s", s->what, s->path,
                           strerror(errno));
        }
        return PS_ERR_STATE;
    }
    return PS_OK;
}

static int truncate_out(ps_logstream *s, char *err, size_t errlen)
{
    if (s->fd < 0 || !s->is_regular || s->is_stdout || s->inherited) {
        return PS_OK;
    }
    if (ftruncate(s->fd, 0) != 0) {
        (void)snprintf(err, errlen, "%s '%s': cannot truncate: %s", s->what, s->path,
                       strerror(errno));
        return PS_ERR_STATE;
    }
    return PS_OK;
}

static size_t pick_cap(size_t want, size_t dflt)
{
    return want == 0 ? dflt : want;
}

static int close_stream(ps_logstream *s)
{
    int e = 0;
    if (s->fd >= 0 && !s->is_stdout && close(s->fd) != 0) {
        e = errno;
    }
    s->fd = -1;
    free(s->buf);
    s->buf = NULL;
    return e;
}

/* The files this open created, removed (a failed ps_logwriter_open). */
static void remove_created(ps_logwriter *w)
{
    ps_logstream *const s[2] = {&w->candump, &w->csv};
    int i;
    for (i = 0; i < 2; i++) {
        if (s[i]->created && s[i]->fd >= 0) {
            (void)unlink(s[i]->path);
            s[i]->created = 0;
        }
    }
}

static void release(ps_logwriter *w)
{
    (void)close_stream(&w->candump);
    (void)close_stream(&w->csv);
    free(w->frame_store);
    free(w->row_store);
    w->frame_store = NULL;
    w->row_store = NULL;
}

int ps_logwriter_open(ps_logwriter *w, const ps_logwriter_config *c, char *err, size_t errlen)
{
    size_t fcap, rcap, fbytes, rbytes;
    pthread_attr_t attr;
    sigset_t all, old;
    int rc;

    memset(w, 0, sizeof *w);
    stream_init(&w->candump, c->candump_path, "candump log");
    stream_init(&w->csv, c->csv_path, "CSV log");
    w->stop_request = c->stop_request;
    if (c->csv_path != NULL && (c->n_cols == 0 || c->n_cols > PS_LOGWRITER_MAX_COLS)) {
        (void)snprintf(err, errlen, "CSV log: %zu columns (1..%d allowed)", c->n_cols,
                       PS_LOGWRITER_MAX_COLS);
        return PS_ERR_ARG;
    }
    if (c->candump_path != NULL) {
        size_t il = c->candump_iface != NULL ? strlen(c->candump_iface) : 0;
        if (il == 0 || il >= sizeof w->iface || strpbrk(c->candump_iface, " \t\n()#") != NULL) {
            (void)snprintf(err, errlen, "candump log: interface name '%s' must be 1..15 "
                                        "characters without spaces, '(', ')' or '#'",
                           c->candump_iface != NULL ? c->candump_iface : "");
            return PS_ERR_ARG;
        }
        memcpy(w->iface, c->candump_iface, il + 1);
    }
    if (c->candump_path != NULL && c->csv_path != NULL && strcmp(c->candump_path, "-") == 0 &&
        strcmp(c->csv_path, "-") == 0) {
        (void)snprintf(err, errlen, "the candump log and the CSV log cannot both go to stdout");
        return PS_ERR_ARG;
    }
    fcap = pick_cap(c->frame_capacity, PS_LOGWRITER_DEFAULT_FRAMES);
    rcap = pick_cap(c->row_capacity, PS_LOGWRITER_DEFAULT_ROWS);
    w->n_cols = c->csv_path != NULL ? c->n_cols : 1;
    w->wait_when_full = c->wait_when_full ? 1 : 0;
    fbytes = ps_logring_storage_bytes(sizeof(ps_logframe), fcap);
    rbytes = ps_logring_storage_bytes(sizeof(double) * w->n_cols, rcap);
    w->frame_store = fbytes != 0 ? malloc(fbytes) : NULL;
    w->row_store = rbytes != 0 ? malloc(rbytes) : NULL;
    if (w->frame_store == NULL || w->row_store == NULL ||
        ps_logring_init(&w->frames, w->frame_store, fbytes, sizeof(ps_logframe), fcap) != PS_OK ||
        ps_logring_init(&w->rows, w->row_store, rbytes, sizeof(double) * w->n_cols, rcap) !=
            PS_OK) {
        (void)snprintf(err, errlen, "log rings: cannot allocate %zu + %zu records "
                                    "(capacities must be powers of two)",
                       fcap, rcap);
        release(w);
        return PS_ERR_ARG;
    }
    /* Both files opened and locked before either is truncated. */
    if ((c->candump_path != NULL && open_out(&w->candump, err, errlen) != PS_OK) ||
        (c->csv_path != NULL && open_out(&w->csv, err, errlen) != PS_OK) ||
        truncate_out(&w->candump, err, errlen) != PS_OK ||
        truncate_out(&w->csv, err, errlen) != PS_OK) {
        remove_created(w);
        release(w);
        return PS_ERR_STATE;
    }
    if (c->csv_path != NULL) {
        size_t i;
        for (i = 0; i < c->n_cols; i++) {
            size_t l = strlen(c->csv_cols[i]);
            if (w->csv.len + l + 1u > PS_LOGWRITER_BUF_BYTES) {
                (void)snprintf(err, errlen, "CSV log: the header is longer than %zu bytes",
                               PS_LOGWRITER_BUF_BYTES);
                remove_created(w);
                release(w);
                return PS_ERR_ARG;
            }
            memcpy(w->csv.buf + w->csv.len, c->csv_cols[i], l);
            w->csv.len += l;
            w->csv.buf[w->csv.len++] = i + 1 < c->n_cols ? ',' : '\n';
        }
    }

    /* The thread blocks every signal (it inherits the mask at creation). */
    (void)sigfillset(&all);
    (void)pthread_sigmask(SIG_SETMASK, &all, &old);
    (void)pthread_attr_init(&attr);
    (void)pthread_attr_setstacksize(&attr, WRITER_STACK_BYTES);
    rc = pthread_create(&w->thread, &attr, writer_main, w);
    (void)pthread_attr_destroy(&attr);
    (void)pthread_sigmask(SIG_SETMASK, &old, NULL);
    if (rc != 0) {
        (void)snprintf(err, errlen, "cannot start the log writer thread: %s", strerror(rc));
        remove_created(w);
        release(w);
        return PS_ERR_STATE;
    }
    w->thread_started = 1;
    return PS_OK;
}

static int push(ps_logwriter *w, ps_logring *r, const void *rec, uint64_t *dropped)
{
    struct timespec ts;
    ts.tv_sec = 0;
    ts.tv_nsec = PS_LOGWRITER_POLL_NS / 4;
    for (;;) {
        if (ps_logring_push(r, rec) == PS_OK) {
            return PS_OK;
        }
        if (w->wait_when_full && stop_requested(w)) {
            int64_t t = now_ns();
            if (w->stop_seen_ns == 0) {
                w->stop_seen_ns = t;
            } else if (t - w->stop_seen_ns > 2 * (int64_t)PS_LOGWRITER_STALL_MS * 1000000LL) {
                break;
            }
        } else if (!w->wait_when_full) {
            break;
        }
        (void)nanosleep(&ts, NULL);
    }
    __atomic_store_n(dropped, *dropped + 1, __ATOMIC_RELAXED);
    return PS_ERR_FULL;
}

int ps_logwriter_frame(ps_logwriter *w, const ps_logframe *f)
{
    if (w->candump.fd < 0) {
        return PS_OK;
    }
    return push(w, &w->frames, f, &w->frames_dropped);
}

int ps_logwriter_row(ps_logwriter *w, const double *values)
{
    if (w->csv.fd < 0) {
        return PS_OK;
    }
    return push(w, &w->rows, values, &w->rows_dropped);
}

int ps_logwriter_failed(const ps_logwriter *w)
{
    return __atomic_load_n(&w->failed, __ATOMIC_ACQUIRE);
}

int ps_logwriter_has_candump(const ps_logwriter *w)
{
    return w->candump.fd >= 0;
}

int ps_logwriter_has_csv(const ps_logwriter *w)
{
    return w->csv.fd >= 0;
}

/* Appends "; WHAT 'PATH': CAUSE (N lines written, M not)" for a failed file. */
static int report_stream(const ps_logstream *s, int close_err, const char *unit,
                         uint64_t written, uint64_t lost, char *err, size_t errlen, size_t *len)
{
    const int e = s->err != 0 ? s->err : close_err;
    const char *name = s->is_stdout ? "standard output" : s->path;
    int k;
    if (e == 0 || *len >= errlen) {
        return 0;
    }
    if (e == ETIMEDOUT) {
        k = snprintf(err + *len, errlen - *len,
                     "%s%s '%s': the reader stalled (nothing written for %d ms after the stop "
                     "request); %llu %s written, %llu not",
                     *len > 0 ? "; " : "", s->what, name, PS_LOGWRITER_STALL_MS,
                     (unsigned long long)written, unit, (unsigned long long)lost);
    } else {
        k = snprintf(err + *len, errlen - *len, "%s%s '%s': write error: %s (%llu %s written, "
                                                "%llu not)",
                     *len > 0 ? "; " : "", s->what, name, strerror(e),
                     (unsigned long long)written, unit, (unsigned long long)lost);
    }
    *len += k > 0 ? (size_t)k : 0u;
    if (*len >= errlen) {
        *len = errlen - 1u;
    }
    return e == ETIMEDOUT ? 1 : 2;
}

int ps_logwriter_close(ps_logwriter *w, char *err, size_t errlen)
{
    int e1, e2, worst;
    size_t len = 0;
    if (w->thread_started) {
        __atomic_store_n(&w->stop, 1, __ATOMIC_RELEASE);
        (void)pthread_join(w->thread, NULL);
        w->thread_started = 0;
    }
    if (errlen > 0) {
        err[0] = '\0';
    }
    e1 = close_stream(&w->candump);
    e2 = close_stream(&w->csv);
    worst = report_stream(&w->candump, e1, "lines", w->frames_written, w->frames_lost, err,
                          errlen, &len);
    e1 = report_stream(&w->csv, e2, "rows", w->rows_written, w->rows_lost, err, errlen, &len);
    worst = e1 > worst ? e1 : worst;
    release(w);
    return worst == 2 ? PS_ERR_STATE : worst == 1 ? PS_ERR_STALE : PS_OK;
}
