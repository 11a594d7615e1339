/* test_logwriter.c - the log writer thread (targets/linux/logwriter.h):
 * candump -L line format (11- and 29-bit IDs, 0..8 bytes), a complete
 * candump log and CSV log through small rings in wait-when-full mode, drop
 * counting without waiting, and clear errors for bad configurations. */
#include <errno.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "../targets/linux/logwriter.h"
#include "pedalsim/error.h"
#include "ps_test.h"

static void candump_line_format(void)
{
    char buf[128];
    ps_logframe f;
    size_t n;
    memset(&f, 0, sizeof f);
    f.t_us = 1436509052249713ull;
    f.id = 0x44;
    f.len = 5;
    memcpy(f.data, "\x2A\x36\x6C\x2B\xBA", 5);
    n = ps_logwriter_format_frame(buf, sizeof buf, "vcan0", &f);
    PS_CHECK(strcmp(buf, "(1436509052.249713) vcan0 044#2A366C2BBA\n") == 0);
    PS_CHECK_EQ_INT((long long)n, (long long)strlen(buf));
    f.t_us = 7;
    f.id = 0x80000000u | 0x1ABCDEF0u;
    f.len = 0;
    (void)ps_logwriter_format_frame(buf, sizeof buf, "can0", &f);
    PS_CHECK(strcmp(buf, "(0.000007) can0 1ABCDEF0#\n") == 0);
    f.id = 0x7FF;
    f.len = 8;
    memcpy(f.data, "\x00\x01\x02\x03\xFC\xFD\xFE\xFF", 8);
    (void)ps_logwriter_format_frame(buf, sizeof buf, "can0", &f);
    PS_CHECK(strcmp(buf, "(0.000007) can0 7FF#00010203FCFDFEFF\n") == 0);
    f.len = 12; /* clamped to 8 */
    (void)ps_logwriter_format_frame(buf, sizeof buf, "can0", &f);
    PS_CHECK(strcmp(buf, "(0.000007) can0 7FF#00010203FCFDFEFF\n") == 0);
    PS_CHECK_EQ_INT((long long)ps_logwriter_format_frame(buf, 10, "can0", &f), 0);
}

static long count_lines(const char *path, char *first, size_t firstlen, char *last,
                        size_t lastlen)
{
    FILE *f = fopen(path, "r");
    char line[512];
    long n = 0;
    if (f == NULL) {
        return -1;
    }
    while (fgets(line, sizeof line, f) != NULL) {
        if (n == 0 && first != NULL) {
            (void)snprintf(first, firstlen, "%s", line);
        }
        if (last != NULL) {
            (void)snprintf(last, lastlen, "%s", line);
        }
        n++;
    }
    (void)fclose(f);
    return n;
}

static void complete_logs_when_waiting(void)
{
    static const char *const cols[3] = {"step", "t_s", "x"};
    char dpath[] = "/tmp/ps_logwriter_XXXXXX";
    char cpath[] = "/tmp/ps_logwriter_XXXXXX";
    char err[256] = "";
    char first[512], last[512];
    ps_logwriter w;
    ps_logwriter_config c;
    unsigned i;
    int fd1 = mkstemp(dpath), fd2 = mkstemp(cpath);
    PS_CHECK(fd1 >= 0 && fd2 >= 0);
    (void)close(fd1);
    (void)close(fd2);
    memset(&c, 0, sizeof c);
    c.candump_path = dpath;
    c.candump_iface = "vcan0";
    c.csv_path = cpath;
    c.csv_cols = cols;
    c.n_cols = 3;
    c.frame_capacity = 16; /* tiny: the producer must wait often */
    c.row_capacity = 4;
    c.wait_when_full = 1;
    PS_CHECK_EQ_INT(ps_logwriter_open(&w, &c, err, sizeof err), PS_OK);
    for (i = 0; i < 5000; i++) {
        ps_logframe f;
        memset(&f, 0, sizeof f);
        f.t_us = (uint64_t)i * 1000u;
        f.id = 0x110u + (i % 3u);
        f.len = 8;
        f.data[0] = (uint8_t)i;
        PS_CHECK_EQ_INT(ps_logwriter_frame(&w, &f), PS_OK);
        if (i % 10u == 0) {
            double row[3];
            row[0] = i;
            row[1] = i * 1e-3;
            row[2] = 0.1 * i;
            PS_CHECK_EQ_INT(ps_logwriter_row(&w, row), PS_OK);
        }
    }
    PS_CHECK_EQ_INT(ps_logwriter_close(&w, err, sizeof err), PS_OK);
    PS_CHECK_EQ_INT((long long)w.frames_dropped, 0);
    PS_CHECK_EQ_INT((long long)w.frames_written, 5000);
    PS_CHECK_EQ_INT((long long)w.rows_written, 500);
    PS_CHECK_EQ_INT(count_lines(dpath, first, sizeof first, last, sizeof last), 5000);
    PS_CHECK(strcmp(first, "(0.000000) vcan0 110#0000000000000000\n") == 0);
    PS_CHECK(strcmp(last, "(4.999000) vcan0 111#8700000000000000\n") == 0);
    PS_CHECK_EQ_INT(count_lines(cpath, first, sizeof first, last, sizeof last), 501);
    PS_CHECK(strcmp(first, "step,t_s,x\n") == 0);
    PS_CHECK(strcmp(last, "4990,4.9900000000000002,499\n") == 0);
    (void)unlink(dpath);
    (void)unlink(cpath);
}

static void drops_counted_without_waiting(void)
{
    char dpath[] = "/tmp/ps_logwriter_XXXXXX";
    char err[256] = "";
    ps_logwriter w;
    ps_logwriter_config c;
    unsigned i, full = 0;
    long lines;
    int fd = mkstemp(dpath);
    PS_CHECK(fd >= 0);
    (void)close(fd);
    memset(&c, 0, sizeof c);
    c.candump_path = dpath;
    c.candump_iface = "can0";
    c.frame_capacity = 8;
    PS_CHECK_EQ_INT(ps_logwriter_open(&w, &c, err, sizeof err), PS_OK);
    for (i = 0; i < 1000; i++) { /* far faster than the 2 ms polling thread */
        ps_logframe f;
        memset(&f, 0, sizeof f);
        f.id = 0x100;
        f.len = 1;
        if (ps_logwriter_frame(&w, &f) == PS_ERR_FULL) {
            full++;
        }
    }
    PS_CHECK_EQ_INT(ps_logwriter_close(&w, err, sizeof err), PS_OK);
    lines = count_lines(dpath, NULL, 0, NULL, 0);
    PS_CHECK(full > 0);
    PS_CHECK_EQ_INT((long long)w.frames_dropped, (long long)full);
    PS_CHECK_EQ_INT(lines + (long)full, 1000);
    PS_INFO("1000 pushes into an 8-slot ring: %u dropped and counted, %ld written", full, lines);
    (void)unlink(dpath);
}

static void bad_configurations(void)
{
    static const char *const cols[1] = {"a"};
    char err[256] = "";
    ps_logwriter w;
    ps_logwriter_config c;
    memset(&c, 0, sizeof c);
    c.candump_path = "/nonexistent-dir/x.log";
    c.candump_iface = "can0";
    PS_CHECK(ps_logwriter_open(&w, &c, err, sizeof err) < 0);
    PS_CHECK(strstr(err, "/nonexistent-dir/x.log") != NULL);
    PS_CHECK_EQ_INT(ps_logwriter_close(&w, err, sizeof err), PS_OK); /* safe after failure */
    c.candump_path = "-";
    c.candump_iface = "bad name";
    PS_CHECK_EQ_INT(ps_logwriter_open(&w, &c, err, sizeof err), PS_ERR_ARG);
    PS_CHECK(strstr(err, "interface name") != NULL);
    c.candump_iface = "can0";
    c.csv_path = "-";
    c.csv_cols = cols;
    c.n_cols = 1;
    PS_CHECK_EQ_INT(ps_logwriter_open(&w, &c, err, sizeof err), PS_ERR_ARG);
    PS_CHECK(strstr(err, "stdout") != NULL);
    c.csv_path = "/tmp/x.csv";
    c.n_cols = 0;
    PS_CHECK_EQ_INT(ps_logwriter_open(&w, &c, err, sizeof err), PS_ERR_ARG);
    c.n_cols = 1;
    c.frame_capacity = 100; /* not a power of two */
    PS_CHECK_EQ_INT(ps_logwriter_open(&w, &c, err, sizeof err), PS_ERR_ARG);
    PS_CHECK(strstr(err, "power") != NULL);
}

static void second_writer_refused(void)
{
    char dpath[] = "/tmp/ps_logwriter_XXXXXX";
    char err[256] = "", err2[256] = "";
    ps_logwriter w, w2;
    ps_logwriter_config c;
    ps_logframe f;
    long lines;
    int fd = mkstemp(dpath);
    PS_CHECK(fd >= 0);
    (void)close(fd);
    memset(&c, 0, sizeof c);
    memset(&f, 0, sizeof f);
    c.candump_path = dpath;
    c.candump_iface = "can0";
    c.wait_when_full = 1;
    f.id = 0x100;
    f.len = 1;
    PS_CHECK_EQ_INT(ps_logwriter_open(&w, &c, err, sizeof err), PS_OK);
    PS_CHECK_EQ_INT(ps_logwriter_frame(&w, &f), PS_OK);
    PS_CHECK_EQ_INT(ps_logwriter_open(&w2, &c, err2, sizeof err2), PS_ERR_STATE);
    PS_CHECK(strstr(err2, dpath) != NULL && strstr(err2, "locked") != NULL);
    /* refused with a new file for the other log: that file is not left
     * behind (it was, empty) */
    {
        ps_logwriter w3;
        ps_logwriter_config c3 = c;
        char npath[sizeof dpath + 8], err3[256] = "";
        (void)snprintf(npath, sizeof npath, "%s.new", dpath);
        c3.candump_path = npath;
        c3.csv_path = dpath; /* locked by w */
        c3.n_cols = 1;
        c3.csv_cols = (const char *const[]){"x"};
        PS_CHECK_EQ_INT(ps_logwriter_open(&w3, &c3, err3, sizeof err3), PS_ERR_STATE);
        PS_CHECK(strstr(err3, "locked") != NULL);
        PS_CHECK(access(npath, F_OK) != 0 && errno == ENOENT);
    }
    PS_CHECK_EQ_INT(ps_logwriter_frame(&w, &f), PS_OK);
    PS_CHECK_EQ_INT(ps_logwriter_close(&w, err, sizeof err), PS_OK);
    lines = count_lines(dpath, NULL, 0, NULL, 0);
    PS_CHECK_EQ_INT(lines, 2); /* the refused writer truncated nothing */
    PS_INFO("second writer: \"%s\"; first writer's lines: %ld", err2, lines);
    (void)unlink(dpath);
}

/* A CSV log that cannot be written (/dev/full): every row pushed is
 * counted lost, the header is not (it was counted as one more row). */
static void unwritable_csv_counts_rows_only(void)
{
    static const char *const cols[2] = {"step", "x"};
    char err[256] = "";
    ps_logwriter w;
    ps_logwriter_config c;
    int i;
    memset(&c, 0, sizeof c);
    c.csv_path = "/dev/full";
    c.csv_cols = cols;
    c.n_cols = 2;
    c.wait_when_full = 1;
    PS_CHECK_EQ_INT(ps_logwriter_open(&w, &c, err, sizeof err), PS_OK);
    for (i = 0; i < 7; i++) {
        const double row[2] = {(double)i, 0.5 * i};
        (void)ps_logwriter_row(&w, row);
    }
    PS_CHECK(ps_logwriter_close(&w, err, sizeof err) != PS_OK);
    PS_CHECK_EQ_INT((long long)w.rows_written, 0);
    PS_CHECK_EQ_INT((long long)(w.rows_lost + w.rows_dropped), 7);
    PS_INFO("/dev/full: %llu rows lost, %llu dropped, 0 written: \"%s\"",
            (unsigned long long)w.rows_lost, (unsigned long long)w.rows_dropped, err);
}

int main(void)
{
    PS_RUN(candump_line_format);
    PS_RUN(complete_logs_when_waiting);
    PS_RUN(drops_counted_without_waiting);
    PS_RUN(bad_configurations);
    PS_RUN(second_writer_refused);
    PS_RUN(unwritable_csv_counts_rows_only);
    return ps_test_summary("logwriter");
}
