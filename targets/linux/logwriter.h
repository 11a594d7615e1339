/*
 * logwriter.h - the log writer thread of `pedalsim run` (targets/linux).
 *
 * What it does
 *   Owns the run's output files and one thread that writes them, so the
 *   real-time loop never formats text or touches a file:
 *     - a candump log: one `candump -L` line per frame,
 *           (SEC.USEC) IFACE ID#DATA
 *       ID as 3 hex digits (11-bit) or 8 (29-bit), DATA as 2 hex digits per
 *       byte, upper case, exactly as can-utils writes it, so canplayer and
 *       python-can's CanutilsLogReader read it back;
 *     - a CSV log: a header line with the column names, then one line per
 *       row, every value printed with %.17g (doubles round-trip exactly).
 *   The loop hands records over through two lock-free SPSC rings
 *   (logring.h); the thread drains them every PS_LOGWRITER_POLL_NS and once
 *   more after ps_logwriter_close.
 *
 * Full rings
 *   In paced (real-time) mode a push into a full ring drops the record and
 *   counts it (frames_dropped / rows_dropped, printed at exit): the loop is
 *   never blocked by a slow file. With `wait_when_full` (the runner's --fast
 *   batch mode) the producer instead sleeps PS_LOGWRITER_POLL_NS / 4 at a
 *   time until there is room, so a batch log is always complete - unless
 *   the run's stop request (`stop_request`, the signal flag of the loop) is
 *   set: then a push waits at most 2 * PS_LOGWRITER_STALL_MS more in all
 *   and then drops (and counts) the record, so SIGINT / SIGTERM end a run
 *   whose log reader has stalled (a FIFO nobody reads, a pipe into
 *   `sleep`).
 *
 * Writing, stalled readers, errors
 *   The thread formats records into a 64 KiB buffer per file and writes it
 *   with write(2): a regular file in one go, anything else (pipe, FIFO,
 *   terminal) in whole lines of at most PIPE_BUF bytes after poll(2) says
 *   the file is writable, so a write never blocks and a pipe never receives
 *   half a line. Once the stop request is set, a file that accepts no byte
 *   for PS_LOGWRITER_STALL_MS is abandoned (its remaining lines counted as
 *   lost, "the reader stalled" reported by close); without a stop request
 *   the thread waits for the reader as long as it takes.
 *   The first write error of a file (EPIPE: the reader closed the pipe,
 *   ENOSPC: the disk is full) ends that file: what follows is popped and
 *   counted as lost, never written. ps_logwriter_failed tells the producer
 *   (the --fast runner stops on it), close names the file and the error.
 *   frames_written / rows_written count only lines that were written.
 *
 * Locking
 *   A regular log file is opened without truncation, locked with
 *   flock(LOCK_EX | LOCK_NB), and truncated only once both files are
 *   locked: a second writer of the same file is refused at open, naming the
 *   file, and the first one's file is left alone. The lock is advisory
 *   (other programs may ignore it) and held until close. Pipes, FIFOs,
 *   devices and stdout are not locked, nor is one of the process's own
 *   descriptors named as a path (/dev/stdout, /dev/fd/N; out_file.h): it is
 *   written through a copy, neither locked nor truncated, so `--csv
 *   /dev/stdout >> f` appends to f as `--csv - >> f` does.
 *
 * Memory and time
 *   ps_logwriter is caller-owned; ps_logwriter_open allocates the two rings'
 *   storage once (frame_capacity * 24 bytes + row_capacity * 8 * n_cols
 *   bytes) and two 64 KiB write buffers, and frees them in
 *   ps_logwriter_close: nothing is allocated afterwards. A push is one
 *   memcpy and two atomic accesses.
 *
 * Threading
 *   open / close from the producer thread, outside the loop; push from that
 *   thread only. The writer thread blocks every signal, so SIGINT / SIGTERM
 *   reach the loop thread; it only reads *stop_request
 *   (an atomic load, see ps_logwriter_config).
 */
#ifndef PS_LOGWRITER_H
#define PS_LOGWRITER_H

#include <pthread.h>
#include <signal.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

#include "logring.h"

#define PS_LOGWRITER_MAX_COLS 64
#define PS_LOGWRITER_POLL_NS 2000000L /* 2 ms */
#define PS_LOGWRITER_DEFAULT_FRAMES 65536u
#define PS_LOGWRITER_DEFAULT_ROWS 8192u
#define PS_LOGWRITER_STALL_MS 500 /* see "Writing, stalled readers, errors" */
#define PS_LOGWRITER_BUF_BYTES ((size_t)65536)

/* One frame as recorded. */
typedef struct {
    uint64_t t_us;   /* timestamp written as (t_us / 1e6 . t_us % 1e6) */
    uint32_t id;     /* identifier, PS_CAN_EFF_FLAG (bit 31): 29-bit    */
    uint8_t len;     /* 0..8                                           */
    uint8_t data[8];
} ps_logframe;

typedef struct {
    /* The path strings must stay valid until ps_logwriter_close. */
    const char *candump_path;    /* NULL = none, "-" = stdout              */
    const char *candump_iface;   /* IFACE written in each line, 1..15
                                    characters without spaces              */
    const char *csv_path;        /* NULL = none, "-" = stdout              */
    const char *const *csv_cols; /* column names (n_cols of them)          */
    size_t n_cols;               /* 1..PS_LOGWRITER_MAX_COLS               */
    size_t frame_capacity;       /* power of two; 0 = default              */
    size_t row_capacity;         /* power of two; 0 = default              */
    int wait_when_full;          /* see "Full rings"                       */
    const volatile sig_atomic_t *stop_request; /* non-zero: the run is being
                                    stopped (see above); NULL = never. Read
                                    by both threads with __atomic_load_n:
                                    set it with __atomic_store_n (a signal
                                    handler may: lock-free), never with a
                                    plain store                           */
} ps_logwriter_config;

/* One output file, owned by the thread between open and close. */
typedef struct {
    int fd;                      /* -1 = none                              */
    int is_stdout;
    int inherited;               /* a copy of one of the process's own
                                    descriptors (/dev/stdout, /dev/fd/N):
                                    neither locked nor truncated          */
    int is_regular;              /* whole-buffer writes, no poll           */
    int created;                 /* the open created the file: removed again
                                    if ps_logwriter_open fails after it    */
    const char *path;            /* as configured ("-" = stdout)           */
    const char *what;            /* "candump log" / "CSV log"              */
    char *buf;                   /* PS_LOGWRITER_BUF_BYTES                 */
    size_t len;                  /* bytes formatted, not yet written       */
    int err;                     /* first error (errno); ETIMEDOUT = the
                                    reader stalled after the stop request  */
    uint64_t lines_written;      /* whole lines written (with the header)  */
    uint64_t lines_lost;         /* lines formatted or popped, not written */
} ps_logstream;

typedef struct {
    ps_logring frames;
    ps_logring rows;
    void *frame_store;
    void *row_store;
    ps_logstream candump;
    ps_logstream csv;
    char iface[16];
    size_t n_cols;
    int wait_when_full;
    const volatile sig_atomic_t *stop_request;
    int64_t stop_seen_ns;        /* producer: when it first saw the request */
    pthread_t thread;
    int thread_started;
    int stop;                    /* set (atomically) by close             */
    int failed;                  /* set (atomically) by the thread: a file
                                    had a write error                      */
    /* Counters: *_dropped written by the producer (ring full), *_written and
     * *_lost by the thread (lost: after a write error or a stall). */
    uint64_t frames_dropped;
    uint64_t rows_dropped;
    uint64_t frames_written;
    uint64_t rows_written;
    uint64_t frames_lost;
    uint64_t rows_lost;
} ps_logwriter;

/* Opens and locks the files, then truncates them (see "Locking"), writes
 * the CSV header, allocates the rings and starts the thread. On failure
 * everything opened is closed again (a file locked by another writer is not
 * truncated), a message naming the file and the cause is in err, and a
 * negative PS_ERR_* code is returned: PS_ERR_STATE for a file that cannot
 * be created or is locked, PS_ERR_ARG for a bad configuration. */
int ps_logwriter_open(ps_logwriter *w, const ps_logwriter_config *c, char *err, size_t errlen);

/* Producer side. Returns PS_OK or PS_ERR_FULL (record dropped and counted;
 * never in wait_when_full mode). A writer without a candump (CSV) file
 * accepts and ignores frames (rows). */
int ps_logwriter_frame(ps_logwriter *w, const ps_logframe *f);
int ps_logwriter_row(ps_logwriter *w, const double *values); /* n_cols values */

/* Non-zero once a file had a write error (EPIPE, ENOSPC ...): its lines
 * are being lost. Producer side, one atomic load. */
int ps_logwriter_failed(const ps_logwriter *w);

/* Whether a candump / CSV file is being written. */
int ps_logwriter_has_candump(const ps_logwriter *w);
int ps_logwriter_has_csv(const ps_logwriter *w);

/* Stops the thread after it has written everything pushed (or abandoned a
 * stalled file, see above), closes the files, frees the rings. Returns
 * PS_OK with err empty; PS_ERR_STATE when a write or close failed (disk
 * full, closed pipe), or PS_ERR_STALE when the only trouble was a reader
 * that stalled after the stop request; err then names each file, the cause
 * and the lines written and lost, e.g. "CSV log 'x.csv': write error: No
 * space left on device (1200 rows written, 300 not)". Safe on a writer
 * that failed to open or was already closed. */
int ps_logwriter_close(ps_logwriter *w, char *err, size_t errlen);

/* Formats one candump -L line (with '\n') into buf; returns its length, or
 * 0 when it does not fit. Exposed for tests and the log backend. */
size_t ps_logwriter_format_frame(char *buf, size_t size, const char *iface, const ps_logframe *f);

#endif /* PS_LOGWRITER_H */
