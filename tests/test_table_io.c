/*
 * test_table_io.c - optimal-table files (targets/linux/table_io.h): exact
 * write/load round trip and every validation error of the loader, each with
 * its file:line message; model and parameter-hash matching.
 */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include "../targets/linux/table_io.h"
#include "pedalsim/error.h"
#include "ps_test.h"

static char dir[256];

static void make_dir(void)
{
    snprintf(dir, sizeof dir, "/tmp/ps_test_table_io.XXXXXX");
    if (mkdtemp(dir) == NULL) {
        printf("cannot create a temporary folder\n");
        exit(1);
    }
}

static void path_of(char *out, size_t n, const char *name)
{
    snprintf(out, n, "%s/%s", dir, name);
}

/* The crank angle of the test tables at row k: cadence 0.1 k / 3 rpm,
 * rising linearly, integrated exactly (dt 1 ms). */
static double crank_at(uint32_t k)
{
    return 1.3089969389957472 + (6.283185307179586 / 60.0) * 1e-3 * (0.1 / 3.0) * 0.5 * k * k;
}

/* A small table with awkward numbers (full 17-digit values). */
static void make_table(ps_table_file *tf, uint32_t n)
{
    ps_params p;
    uint32_t k;
    int g;
    ps_params_default(&p);
    if (ps_table_file_alloc(tf, n) != 0) {
        printf("out of memory\n");
        exit(1);
    }
    tf->model = PS_MODEL_TRACK;
    tf->dt_s = 1e-3;
    tf->rk_method = PS_RK_RK4;
    tf->foot_r_rad = -0.1234567890123456789;
    tf->foot_l_rad = -0.7;
    p.init_foot_angle_r_rad = tf->foot_r_rad;
    p.init_foot_angle_l_rad = tf->foot_l_rad;
    tf->param_hash = ps_table_params_hash(&p, tf->model);
    tf->distance_m = 27.123456789012345;
    tf->have_seed = 1;
    tf->seed = 42;
    snprintf(tf->solver, sizeof tf->solver, "test table, not an optimum");
    for (k = 0; k < n; k++) {
        tf->t_s[k] = (double)k * tf->dt_s;
        for (g = 0; g < PS_N_GEN; g++) {
            const uint16_t q = (uint16_t)((k * 977u + (uint32_t)g * 131u) % 32769u);
            tf->u_q[k * PS_N_GEN + (uint32_t)g] = q;
            tf->u[k * PS_N_GEN + (uint32_t)g] = q / PS_TABLE_U_SCALE;
            tf->act[k * PS_N_GEN + (uint32_t)g] = fmod(0.1 * k + 0.01 * g, 1.0) / 3.0;
        }
        for (g = 0; g < PS_N_JOINT; g++) {
            tf->torque_Nm[k * PS_N_JOINT + (uint32_t)g] = sin(0.37 * k + g) * 123.456789;
        }
        tf->crank_rad[k] = crank_at(k);
        tf->cadence_rpm[k] = 0.1 * k / 3.0;
    }
    tf->crank_rad[n] = crank_at(n);
    tf->cadence_rpm[n] = 0.1 * n / 3.0;
    tf->end_crank_rad = tf->crank_rad[n];
    tf->end_cadence_rpm = tf->cadence_rpm[n];
}

static int same_bits(const double *a, const double *b, size_t n)
{
    return memcmp(a, b, n * sizeof(double)) == 0;
}

static void round_trip(void)
{
    ps_table_file a, b;
    char path[300], msg[512];
    int rc;
    path_of(path, sizeof path, "rt.csv");
    make_table(&a, 50);
    PS_CHECK_EQ_INT(ps_table_file_write(path, &a, msg, sizeof msg), 0);
    rc = ps_table_file_load(path, &b, msg, sizeof msg);
    if (rc != PS_OK) {
        printf("    %s\n", msg);
    }
    PS_CHECK_EQ_INT(rc, PS_OK);
    if (rc == PS_OK) {
        PS_CHECK(b.model == a.model && b.param_hash == a.param_hash && b.n_steps == a.n_steps);
        PS_CHECK(b.rk_method == a.rk_method && b.have_seed && b.seed == 42);
        PS_CHECK(same_bits(&a.dt_s, &b.dt_s, 1) && same_bits(&a.foot_r_rad, &b.foot_r_rad, 1));
        PS_CHECK(same_bits(&a.distance_m, &b.distance_m, 1));
        PS_CHECK(same_bits(a.t_s, b.t_s, 50) && same_bits(a.u, b.u, 50 * PS_N_GEN));
        PS_CHECK(memcmp(a.u_q, b.u_q, 50 * PS_N_GEN * sizeof(uint16_t)) == 0);
        PS_CHECK(same_bits(a.act, b.act, 50 * PS_N_GEN));
        PS_CHECK(same_bits(a.torque_Nm, b.torque_Nm, 50 * PS_N_JOINT));
        PS_CHECK(same_bits(a.crank_rad, b.crank_rad, 51) &&
                 same_bits(a.cadence_rpm, b.cadence_rpm, 51));
        PS_CHECK(strcmp(a.solver, b.solver) == 0);
        PS_CHECK_EQ_INT((long long)b.rounded_u, 0);
        ps_table_file_free(&b);
    }
    ps_table_file_free(&a);
}

/* Trajectory values below the normal range (an activation that decayed for
 * tens of seconds, or under a short deactivation time) are written as 0, so
 * the loader, which refuses subnormal numbers, takes the file back. */
static void subnormal_values_written_as_zero(void)
{
    ps_table_file a, b;
    char path[300], msg[512];
    int rc;
    path_of(path, sizeof path, "sub.csv");
    make_table(&a, 20);
    a.act[5 * PS_N_GEN + 3] = 1.8359574059697334e-308;
    a.torque_Nm[7 * PS_N_JOINT + 1] = -4.9e-324;
    PS_CHECK_EQ_INT(ps_table_file_write(path, &a, msg, sizeof msg), 0);
    rc = ps_table_file_load(path, &b, msg, sizeof msg);
    if (rc != PS_OK) {
        printf("    %s\n", msg);
    }
    PS_CHECK_EQ_INT(rc, PS_OK);
    if (rc == PS_OK) {
        PS_CHECK(b.act[5 * PS_N_GEN + 3] == 0.0 && b.torque_Nm[7 * PS_N_JOINT + 1] == 0.0);
        PS_CHECK(b.act[5 * PS_N_GEN + 2] == a.act[5 * PS_N_GEN + 2]); /* the rest as written */
        ps_table_file_free(&b);
    }
    ps_table_file_free(&a);
}

/* Reads the whole file into a malloc'd string. */
static char *slurp(const char *path)
{
    FILE *f = fopen(path, "rb");
    long n;
    char *s;
    if (f == NULL) {
        return NULL;
    }
    fseek(f, 0, SEEK_END);
    n = ftell(f);
    fseek(f, 0, SEEK_SET);
    s = (char *)malloc((size_t)n + 1);
    if (s != NULL && fread(s, 1, (size_t)n, f) != (size_t)n) {
        free(s);
        s = NULL;
    }
    if (s != NULL) {
        s[n] = '\0';
    }
    fclose(f);
    return s;
}

static void spit(const char *path, const char *text)
{
    FILE *f = fopen(path, "wb");
    if (f != NULL) {
        fputs(text, f);
        fclose(f);
    }
}

/* Writes tf after an edit, loads it and checks the refusal names `want`
 * at `line`. */
static void expect_crank_error(ps_table_file *tf, const char *want, int line)
{
    char path[300], msg[512], lbuf[32];
    ps_table_file b;
    path_of(path, sizeof path, "crank.csv");
    PS_CHECK_EQ_INT(ps_table_file_write(path, tf, msg, sizeof msg), 0);
    PS_CHECK_EQ_INT(ps_table_file_load(path, &b, msg, sizeof msg), PS_ERR_FORMAT);
    snprintf(lbuf, sizeof lbuf, "crank.csv:%d:", line);
    PS_CHECK(strstr(msg, want) != NULL && strstr(msg, lbuf) != NULL);
    if (strstr(msg, want) == NULL || strstr(msg, lbuf) == NULL) {
        printf("    message: %s\n    wanted: '%s' at line %d\n", msg, want, line);
    }
}

/* Crank angle and cadence are range- and continuity-checked per row (a
 * huge angle used to hang the map builder). Row k is line 15 + k. */
static void crank_checks(void)
{
    ps_table_file a;
    double keep;
    make_table(&a, 20);
    keep = a.crank_rad[5];
    a.crank_rad[5] = 1e300;
    expect_crank_error(&a, "outside [-1e+09, 1e+09] rad", 20);
    a.crank_rad[5] = 1e6;
    expect_crank_error(&a, "moved 999999 rad in one step", 20);
    a.crank_rad[5] = keep + 0.01; /* a 0.01 rad jump in 1 ms (> 600 rpm) */
    expect_crank_error(&a, "not continuous", 20);
    a.crank_rad[5] = keep;
    keep = a.cadence_rpm[7];
    a.cadence_rpm[7] = 700.0;
    expect_crank_error(&a, "column 33 (cadence_rpm): cadence 700 rpm outside [-600, 600]", 22);
    a.cadence_rpm[7] = 300.0; /* in range, but the angle does not follow it */
    expect_crank_error(&a, "not continuous", 22);
    a.cadence_rpm[7] = keep;
    a.end_crank_rad += 1.0;
    expect_crank_error(&a, "end_crank_angle_rad: crank angle", 10);
    a.end_crank_rad -= 1.0;
    a.end_cadence_rpm = -1e9;
    expect_crank_error(&a, "end_cadence_rpm: cadence", 11);
    ps_table_file_free(&a);
}

/* The map grid of a file: option ranges, and a cadence step needing more
 * rows than the map holds refused with the cadence it could cover. */
static void map_grid(void)
{
    ps_table_file a;
    ps_table_map m;
    char msg[512];
    make_table(&a, 20); /* highest cadence 2 / 3 rpm */
    PS_CHECK_EQ_INT(ps_table_file_map_grid(&a, 5.0, 5.0, &m, msg, sizeof msg), PS_OK);
    PS_CHECK(m.n_angle == 72u && m.n_cadence == 3u && m.cadence_step_rpm == 5.0);
    PS_CHECK_EQ_INT(ps_table_file_map_grid(&a, 5.0, 0.01, &m, msg, sizeof msg), PS_OK);
    PS_CHECK_EQ_INT((long long)m.n_cadence, 69); /* ceil(66.67) + 2 */
    PS_CHECK_EQ_INT(ps_table_file_map_grid(&a, 5.0, 1e-300, &m, msg, sizeof msg), PS_ERR_RANGE);
    PS_CHECK(strstr(msg, "outside [0.01, 100]") != NULL);
    PS_CHECK_EQ_INT(ps_table_file_map_grid(&a, 1e-300, 5.0, &m, msg, sizeof msg), PS_ERR_RANGE);
    PS_CHECK_EQ_INT(ps_table_file_map_grid(&a, 7.0, 5.0, &m, msg, sizeof msg), PS_ERR_RANGE);
    PS_CHECK(strstr(msg, "does not divide 360") != NULL);
    a.cadence_rpm[3] = 600.0; /* a map to 600 rpm at 0.5 rpm needs 1202 rows */
    PS_CHECK_EQ_INT(ps_table_file_map_grid(&a, 5.0, 0.5, &m, msg, sizeof msg), PS_ERR_RANGE);
    PS_CHECK(strstr(msg, "1202 map rows") != NULL && strstr(msg, "cover up to 499 rpm") != NULL);
    PS_INFO("%s", msg);
    ps_table_file_free(&a);
}

/* The writer follows a symbolic link (the link stays), writes a FIFO
 * directly (it stays a FIFO), and never touches a user's <out>.tmp. */
static void write_targets(void)
{
    ps_table_file a, b;
    char real[300], link[300], fifo[300], tmp[300], msg[512];
    struct stat st;
    FILE *f;
    make_table(&a, 4);
    path_of(real, sizeof real, "real.csv");
    path_of(link, sizeof link, "link.csv");
    path_of(tmp, sizeof tmp, "link.csv.tmp");
    f = fopen(real, "w");
    if (f != NULL) {
        fputs("OLD\n", f);
        fclose(f);
    }
    f = fopen(tmp, "w");
    if (f != NULL) {
        fputs("MINE\n", f);
        fclose(f);
    }
    PS_CHECK_EQ_INT(symlink("real.csv", link), 0);
    PS_CHECK_EQ_INT(ps_table_file_write(link, &a, msg, sizeof msg), 0);
    PS_CHECK(lstat(link, &st) == 0 && S_ISLNK(st.st_mode));
    PS_CHECK_EQ_INT(ps_table_file_load(real, &b, msg, sizeof msg), PS_OK);
    ps_table_file_free(&b);
    {
        char *t = slurp(tmp);
        PS_CHECK(t != NULL && strcmp(t, "MINE\n") == 0);
        free(t);
    }
    path_of(fifo, sizeof fifo, "fifo");
    PS_CHECK_EQ_INT(mkfifo(fifo, 0600), 0);
    {
        /* hold the FIFO open for reading (O_RDWR never blocks on Linux); the
         * 4-row table fits in the pipe buffer */
        const int fd = open(fifo, O_RDWR | O_NONBLOCK);
        char buf[65536];
        ssize_t got = 0, r;
        PS_CHECK(fd >= 0);
        PS_CHECK_EQ_INT(ps_table_file_write(fifo, &a, msg, sizeof msg), 0);
        while ((r = read(fd, buf + got, sizeof buf - 1 - (size_t)got)) > 0) {
            got += r;
        }
        buf[got] = '\0';
        PS_CHECK(strncmp(buf, "# pedalsim-table v1\n", 20) == 0);
        PS_INFO("%zd bytes through the FIFO", got);
        close(fd);
        PS_CHECK(lstat(fifo, &st) == 0 && S_ISFIFO(st.st_mode));
    }
    PS_CHECK_EQ_INT(ps_table_file_write(dir, &a, msg, sizeof msg), -1);
    PS_CHECK(strstr(msg, "is a folder") != NULL);
    ps_table_file_free(&a);
}

/* Writes the good file's text with the first occurrence of `from`
 * replaced by `to` to the test folder's `name`, its path into path:
 * 0, or -1 (a failed check: `from` is not in the text, or no memory). */
static int write_edited(const char *good, const char *from, const char *to, const char *name,
                        char *path, size_t path_size)
{
    const char *hit = strstr(good, from);
    char *text;
    size_t pre;
    if (hit == NULL) {
        PS_CHECK(!"pattern not in the good file");
        printf("    pattern: '%s'\n", from);
        return -1;
    }
    pre = (size_t)(hit - good);
    text = (char *)malloc(strlen(good) + strlen(to) + 1);
    PS_CHECK(text != NULL);
    if (text == NULL) {
        return -1;
    }
    memcpy(text, good, pre);
    strcpy(text + pre, to);
    strcat(text, hit + strlen(from));
    path_of(path, path_size, name);
    spit(path, text);
    free(text);
    return 0;
}

/* Replaces the first occurrence of `from` in the good file's text with `to`,
 * loads it and checks the error message contains `want` (and the line). */
static void expect_error(const char *good, const char *from, const char *to, const char *want,
                         int line)
{
    char path[300], msg[512], lbuf[32];
    ps_table_file tf;
    int rc;
    if (write_edited(good, from, to, "bad.csv", path, sizeof path) != 0) {
        return;
    }
    rc = ps_table_file_load(path, &tf, msg, sizeof msg);
    PS_CHECK_EQ_INT(rc, PS_ERR_FORMAT);
    PS_CHECK(strstr(msg, want) != NULL);
    snprintf(lbuf, sizeof lbuf, "bad.csv:%d:", line);
    PS_CHECK(strstr(msg, lbuf) != NULL);
    if (strstr(msg, want) == NULL || strstr(msg, lbuf) == NULL) {
        printf("    message: %s\n    wanted: '%s' at line %d\n", msg, want, line);
    }
}

/* As expect_error, but the edited file loads, with a solver text of
 * solver_len characters. */
static void expect_loads(const char *good, const char *from, const char *to, size_t solver_len)
{
    char path[300], msg[512];
    ps_table_file tf;
    if (write_edited(good, from, to, "edited.csv", path, sizeof path) != 0) {
        return;
    }
    PS_CHECK_EQ_INT(ps_table_file_load(path, &tf, msg, sizeof msg), PS_OK);
    PS_CHECK_EQ_INT((long long)strlen(tf.solver), (long long)solver_len);
    ps_table_file_free(&tf);
}

#define ROW2 "\n0.002,0.05963134765625,"

static void make_policy(ps_table_policy *pol, int mirrored, int n_nodes);

/* The text of a valid 20-row table written to name (with a free 3-node
 * policy when with_policy), or NULL (a failed check). */
static char *good_text(const char *name, int with_policy)
{
    ps_table_file a;
    char path[300], msg[512], *text;
    path_of(path, sizeof path, name);
    make_table(&a, 20);
    if (with_policy) {
        make_policy(&a.policy, 0, 3);
    }
    PS_CHECK_EQ_INT(ps_table_file_write(path, &a, msg, sizeof msg), 0);
    ps_table_file_free(&a);
    text = slurp(path);
    PS_CHECK(text != NULL);
    return text;
}

static void validation_errors(void)
{
    char *good = good_text("good.csv", 0);
    if (good == NULL) {
        return;
    }
    /* line numbers: 1 magic, 2..13 header (12 keys), 14 columns, 15.. data;
     * the row of t = 0.002 (k = 2, u_r_hip_ext = 1954 / 32768) is line 17 */
    expect_error(good, "# pedalsim-table v1", "# something else", "not a pedalsim table", 1);
    expect_error(good, "# pedalsim-table v1", "# pedalsim-table v2", "unsupported", 1);
    expect_error(good, "# pedalsim-table v1", "\xEF\xBB\xBF# pedalsim-table v1",
                 "UTF-8 byte-order mark", 1);
    /* line ends and invisible bytes: CR-only line ends, empty lines, control
     * characters (named, never echoed); CR LF is read (test below) */
    expect_error(good, "# pedalsim-table v1\n", "# pedalsim-table v1\r", "carriage return (CR) not followed", 1);
    expect_error(good, "# model: track\n", "# model: track\n\n", "an empty line", 3);
    expect_error(good, "# model: track", "# model: tr\x1b[31mack", "column 12: control character 0x1B", 2);
    expect_error(good, "# pedalsim-table v1", "# pedalsim-table v1\x07", "control character 0x07", 1);
    expect_error(good, "# model: track", "# model: tandem", "unknown model", 2);
    expect_error(good, "# model: track", "model track", "header key 'model' missing", 2);
    expect_error(good, "# model: track", "# model track", "malformed header line", 2);
    expect_error(good, "# param_hash: 0x", "# param_hash: 0y", "param_hash", 3);
    expect_error(good, "# dt_s: 0.001", "# dt_s: 0.5", "out of range", 4);
    expect_error(good, "# dt_s: 0.001", "# dt_s: nan", "not finite", 4);
    expect_error(good, "# dt_s: 0.001", "# dt_s: 1e-320", "below the smallest normal double", 4);
    expect_error(good, "# rk: rk4", "# rk: rk45", "unknown integrator", 5);
    expect_error(good, "# steps: 20", "# steps: 21", "truncated", 34);
    /* a step count the file cannot hold: truncated where it ends (rows are
     * allocated for what the file can hold, not for 1e7: 2.9 GB) */
    expect_error(good, "# steps: 20", "# steps: 10000000",
                 "truncated: the header says 10000000 steps, the file ends after 20 data rows", 34);
    expect_error(good, "# steps: 20", "# steps: 19", "more data rows", 34);
    expect_error(good, "# steps: 20", "# steps: twenty", "steps", 6);
    expect_error(good, "# steps: 20", "# steps:  20", "steps: expected", 6);
    expect_error(good, "# steps: 20", "# steps: +20", "steps: expected", 6);
    expect_error(good, "# steps: 20", "# steps: 0x14", "steps: expected", 6);
    expect_error(good, "# seed: 42", "# seed:  -1", "seed: expected", 12);
    expect_error(good, "# seed: 42", "# seed: -1", "seed: expected", 12);
    expect_error(good, "# seed: 42", "# seed: 18446744073709551616", "seed: expected", 12);
    expect_error(good, "# seed: 42", "# seed: 0x2a", "seed: expected", 12);
    {
        /* the hash: exactly 0x and 16 hex digits (strtoull took blanks,
         * signs and a second 0x) */
        char hl[64], bad[64];
        const char *h = strstr(good, "# param_hash: 0x");
        memcpy(hl, h, 32);
        hl[32] = '\0';
        snprintf(bad, sizeof bad, "# param_hash: 0x %.15s", hl + 17);
        expect_error(good, hl, bad, "param_hash: expected", 3);
        snprintf(bad, sizeof bad, "# param_hash: 0x+%.15s", hl + 17);
        expect_error(good, hl, bad, "param_hash: expected", 3);
        snprintf(bad, sizeof bad, "# param_hash: 0x0x%.14s", hl + 18);
        expect_error(good, hl, bad, "param_hash: expected", 3);
        snprintf(bad, sizeof bad, "# param_hash: 0X%.16s", hl + 16);
        expect_error(good, hl, bad, "param_hash: expected", 3);
    }
    {
        /* a solver text past what a table holds is refused, not cut short;
         * the longest it holds loads */
        char *longer = (char *)malloc(PS_TABLE_SOLVER_MAX + 16);
        if (longer != NULL) {
            memcpy(longer, "# solver: ", 10);
            memset(longer + 10, 'x', PS_TABLE_SOLVER_MAX);
            longer[10 + PS_TABLE_SOLVER_MAX] = '\0';
            expect_error(good, "# solver: test table, not an optimum", longer,
                         "solver: 2048 characters, more than the 2047 a table holds", 13);
            longer[10 + PS_TABLE_SOLVER_MAX - 1] = '\0';
            expect_loads(good, "# solver: test table, not an optimum", longer,
                         PS_TABLE_SOLVER_MAX - 1);
            free(longer);
        }
    }
    expect_error(good, "# seed: 42", "# seed: 42\n# seed: 43", "twice", 13);
    expect_error(good, "# seed: 42", "# colour: red", "unknown header key", 12);
    expect_error(good, "# distance_m: ", "# note: ", "'distance_m' missing", 14);
    expect_error(good, "t_s,u_r_hip_ext", "time,u_r_hip_ext", "column 1 is 'time'", 14);
    expect_error(good, ",cadence_rpm\n", "\n", "32 columns", 14);
    expect_error(good, "t_s,u_r_hip_ext", "t_s,,u_r_hip_ext", "column 2 is ''", 14);
    expect_error(good, "t_s,u_r_hip_ext", ",t_s,u_r_hip_ext", "column 1 is ''", 14);
    expect_error(good, ",cadence_rpm\n", ",cadence_rpm,\n", "more than 33", 14);
    expect_error(good, "\n0.002,", "\n0.0025,", "non-uniform", 17);
    expect_error(good, "\n0.002,", "\n0.0005,", "non-monotonic", 17);
    expect_error(good, ROW2, "\n0.002,nan,", "not finite", 17);
    expect_error(good, ROW2, "\n0.002,-inf,", "not finite", 17);
    expect_error(good, ROW2, "\n0.002,abc,", "not a number", 17);
    expect_error(good, ROW2, "\n0.002,0.5x,", "not a number", 17);
    expect_error(good, ROW2, "\n0.002,,", "not a number", 17);
    expect_error(good, ROW2, "\n0.002,0x1p-1,", "not a number", 17); /* decimal only */
    expect_error(good, ROW2, "\n0.002, 0.5,", "not a number", 17);
    expect_error(good, ROW2, "\n0.002,1e999,", "not finite", 17);
    expect_error(good, ROW2, "\n0.002,1e-320,", "below the smallest normal double", 17);
    expect_error(good, ROW2, "\n0.002,1.5,", "outside [0, 1]", 17);
    expect_error(good, ROW2, "\n0.002,-0.25,", "outside [0, 1]", 17);
    expect_error(good, ROW2, "\n0.002,0,0,", "34 columns", 17);
    /* a file cut in the middle of a row */
    {
        char *cut = strdup(good);
        char *last = strrchr(cut, ',');
        char p2[300], m2[512];
        ps_table_file tf;
        *last = '\0';
        path_of(p2, sizeof p2, "cut.csv");
        spit(p2, cut);
        PS_CHECK_EQ_INT(ps_table_file_load(p2, &tf, m2, sizeof m2), PS_ERR_FORMAT);
        PS_CHECK(strstr(m2, "cut.csv:34:") != NULL && strstr(m2, "truncated") != NULL);
        PS_INFO("cut in the last row: %s", m2);
        /* cut inside the last number (it still parses): the missing final
         * newline gives it away */
        strcpy(cut, good);
        cut[strlen(cut) - 3] = '\0';
        spit(p2, cut);
        PS_CHECK_EQ_INT(ps_table_file_load(p2, &tf, m2, sizeof m2), PS_ERR_FORMAT);
        PS_CHECK(strstr(m2, "cut.csv:34: truncated: the file ends inside this line") != NULL);
        PS_INFO("cut inside the last number: %s", m2);
        free(cut);
    }
    /* an empty line after the last row: named as such (it used to be "more
     * data rows than the header's steps") */
    {
        char p2[300], m2[512];
        char *more = (char *)malloc(strlen(good) + 2);
        ps_table_file tf;
        if (more != NULL) {
            strcpy(more, good);
            strcat(more, "\n");
            path_of(p2, sizeof p2, "blank.csv");
            spit(p2, more);
            free(more);
            PS_CHECK_EQ_INT(ps_table_file_load(p2, &tf, m2, sizeof m2), PS_ERR_FORMAT);
            PS_CHECK(strstr(m2, "blank.csv:35: an empty line after the last data row") != NULL);
        }
    }
    /* a NUL byte inside a data row (it used to end the row silently) */
    {
        char p2[300], m2[512];
        const char *row = strstr(good, ROW2);
        ps_table_file tf;
        FILE *f;
        path_of(p2, sizeof p2, "nul.csv");
        f = fopen(p2, "wb");
        if (f != NULL && row != NULL) {
            const size_t at = (size_t)(row - good) + strlen(ROW2) - 1u;
            fwrite(good, 1, at, f);
            fputc('\0', f);
            fputs(good + at, f);
            fclose(f);
        }
        PS_CHECK_EQ_INT(ps_table_file_load(p2, &tf, m2, sizeof m2), PS_ERR_FORMAT);
        PS_CHECK(strstr(m2, "nul.csv:17: a NUL byte") != NULL);
        PS_INFO("NUL byte: %s", m2);
    }
    /* missing and empty files */
    {
        char p2[300], m2[512];
        ps_table_file tf;
        path_of(p2, sizeof p2, "none.csv");
        PS_CHECK_EQ_INT(ps_table_file_load(p2, &tf, m2, sizeof m2), PS_ERR_FORMAT);
        PS_CHECK(strstr(m2, "No such file") != NULL);
        path_of(p2, sizeof p2, "empty.csv");
        spit(p2, "");
        PS_CHECK_EQ_INT(ps_table_file_load(p2, &tf, m2, sizeof m2), PS_ERR_FORMAT);
        PS_CHECK(strstr(m2, "empty.csv:1: empty file") != NULL);
        /* an empty name and a folder say so (they said ": No such file or
         * directory" and "DIR:1: read error") */
        PS_CHECK_EQ_INT(ps_table_file_load("", &tf, m2, sizeof m2), PS_ERR_FORMAT);
        PS_CHECK(strcmp(m2, "'': cannot open: an empty file name") == 0);
        PS_INFO("empty name: %s", m2);
        path_of(p2, sizeof p2, "folder.csv");
        PS_CHECK(mkdir(p2, 0777) == 0 || errno == EEXIST);
        PS_CHECK_EQ_INT(ps_table_file_load(p2, &tf, m2, sizeof m2), PS_ERR_FORMAT);
        PS_CHECK(strstr(m2, "folder.csv: is a folder, not a table file") != NULL);
        PS_INFO("a folder: %s", m2);
    }
    free(good);
}

/* The optimiser's policy lines: written, read back bit for bit, and each
 * malformed form refused with its line. */
static void make_policy(ps_table_policy *pol, int mirrored, int n_nodes)
{
    int k, i;
    memset(pol, 0, sizeof *pol);
    pol->present = 1;
    pol->mirrored = mirrored;
    pol->n_nodes = n_nodes;
    for (i = 0; i < PS_TABLE_POLICY_GLOBALS; i++) {
        pol->global[i] = -0.25 + 0.1234567890123456789 * i;
    }
    for (k = 0; k < n_nodes; k++) {
        pol->node[k] = 0.1 * k;
        for (i = 0; i < (mirrored ? 18 : 36); i++) {
            pol->value[k][i] = sin(1.0 + k * 37.0 + i) * (i % 3 == 2 ? 1.0 : 6.2);
        }
    }
}

static void policy_lines(void)
{
    ps_table_file a, b;
    char path[300], msg[512], *good;
    int mirrored, rc;
    for (mirrored = 0; mirrored <= 1; mirrored++) {
        path_of(path, sizeof path, "policy.csv");
        make_table(&a, 20);
        make_policy(&a.policy, mirrored, mirrored ? 1 : 3);
        PS_CHECK_EQ_INT(ps_table_file_write(path, &a, msg, sizeof msg), 0);
        rc = ps_table_file_load(path, &b, msg, sizeof msg);
        if (rc != PS_OK) {
            printf("    %s\n", msg);
        }
        PS_CHECK_EQ_INT(rc, PS_OK);
        if (rc == PS_OK) {
            PS_CHECK(memcmp(&a.policy, &b.policy, sizeof a.policy) == 0);
            ps_table_file_free(&b);
        }
        ps_table_file_free(&a);
    }
    /* a table without policy lines loads with present = 0 */
    make_table(&a, 20);
    PS_CHECK_EQ_INT(ps_table_file_write(path, &a, msg, sizeof msg), 0);
    ps_table_file_free(&a);
    PS_CHECK_EQ_INT(ps_table_file_load(path, &b, msg, sizeof msg), PS_OK);
    PS_CHECK_EQ_INT(b.policy.present, 0);
    ps_table_file_free(&b);

    good = good_text("policy.csv", 1);
    if (good == NULL) {
        return;
    }
    /* lines: 2..13 the 12 keys, 14 policy, 15..17 its nodes, 18 columns */
    expect_error(good, "# policy: time", "# policy: angle", "axis 'angle'", 14);
    expect_error(good, "# policy: time free", "# policy: time both", "legs 'both'", 14);
    expect_error(good, "# policy: time free 3", "# policy: time free 34", "nodes '34'", 14);
    expect_error(good, "# policy: time free 3", "# policy: time free 0", "nodes '0'", 14);
    expect_error(good, "# policy: time free 3 -0.25", "# policy: time free 3 nan", "not finite",
                 14);
    expect_error(good, "# policy: time free 3 -0.25", "# policy: time free 3  -0.25",
                 "single blanks", 14);
    expect_error(good, "# policy: time free 3", "# policy: time free 2", "more policy_node", 17);
    expect_error(good, "# policy: time free 3", "# policy: time free 4",
                 "4 nodes, but 3 policy_node lines", 14);
    expect_error(good, "# policy: time free 3", "# note: time free 3",
                 "without a policy line", 15);
    expect_error(good, "# policy_node: 0.10000000000000001 ", "# policy_node: 0 ",
                 "not above the previous node", 16);
    expect_error(good, "# policy_node: 0.10000000000000001 ", "# policy_node: 0x1p-3 ",
                 "not a number", 16);
    expect_error(good, "# policy_node: 0.10000000000000001 ", "# policy_node: 1e-320 ",
                 "value 1: below the smallest normal double", 16);
    expect_error(good, "# policy_node: 0.10000000000000001 ", "# policy_node: ",
                 "the node and 36 values", 16);
    expect_error(good, "# policy: time free 3",
                 "# policy: time free 3 0 0 0 0 0\n# policy: time free 3", "given twice", 15);
    free(good);
}

static void rounding_counted(void)
{
    ps_table_file a, b;
    char path[300], msg[512], *good, *text, *hit;
    path_of(path, sizeof path, "round.csv");
    make_table(&a, 5);
    a.u_q[0] = 0;
    PS_CHECK_EQ_INT(ps_table_file_write(path, &a, msg, sizeof msg), 0);
    ps_table_file_free(&a);
    good = slurp(path);
    hit = strstr(good, "\n0,0,");
    PS_CHECK(hit != NULL);
    if (hit == NULL) {
        free(good);
        return;
    }
    text = (char *)malloc(strlen(good) + 64);
    memcpy(text, good, (size_t)(hit - good));
    strcpy(text + (hit - good), "\n0,0.30000000000000004,");
    strcat(text, hit + 5);
    spit(path, text);
    PS_CHECK_EQ_INT(ps_table_file_load(path, &b, msg, sizeof msg), PS_OK);
    PS_CHECK_EQ_INT((long long)b.rounded_u, 1);
    PS_CHECK(b.u_q[0] == 9830); /* round(0.3 * 32768) */
    ps_table_file_free(&b);
    free(text);
    free(good);
}

static void model_and_hash(void)
{
    ps_table_file a;
    ps_params p;
    char msg[512];
    int warned;
    make_table(&a, 3);
    ps_params_default(&p);
    PS_CHECK_EQ_INT(ps_table_file_match(&a, PS_MODEL_TRACK, &p, 0, &warned, msg, sizeof msg),
                    PS_OK);
    PS_CHECK(!warned && p.init_foot_angle_r_rad == a.foot_r_rad);
    PS_CHECK_EQ_INT(
        ps_table_file_match(&a, PS_MODEL_ERGOMETER, &p, 0, &warned, msg, sizeof msg),
        PS_ERR_MISMATCH);
    PS_CHECK(strstr(msg, "track model, not ergometer") != NULL);
    p.rider_mass_kg = 70.0;
    PS_CHECK_EQ_INT(ps_table_file_match(&a, PS_MODEL_TRACK, &p, 0, &warned, msg, sizeof msg),
                    PS_ERR_MISMATCH);
    PS_CHECK(strstr(msg, "parameter hash mismatch") != NULL && !warned);
    PS_CHECK_EQ_INT(ps_table_file_match(&a, PS_MODEL_TRACK, &p, 1, &warned, msg, sizeof msg),
                    PS_OK);
    PS_CHECK(warned && strstr(msg, "--force") != NULL);
    /* a foot angle outside its parameter's range is refused, --force or
     * not, naming the angle and the range; *p keeps its angles */
    {
        const double keep = p.init_foot_angle_l_rad;
        a.foot_l_rad = 9.5;
        PS_CHECK_EQ_INT(ps_table_file_match(&a, PS_MODEL_TRACK, &p, 1, &warned, msg, sizeof msg),
                        PS_ERR_RANGE);
        PS_CHECK(strstr(msg, "initial left foot angle (init_foot_angle_l_rad) 9.5 rad is "
                             "outside the parameter's range [") != NULL);
        PS_CHECK(p.init_foot_angle_l_rad == keep);
    }
    ps_table_file_free(&a);
}

/* The loader's limits at their edges, each accepted: dt_s = 0.02 (and an
 * awkward dt written exactly), an excitation of 1, a cadence of 600 rpm
 * and a crank angle of 1e9 rad, a cadence jump the crank follows by the
 * trapezoid rule, CRLF line ends, the largest seed; and just past them,
 * refused: a time off k dt by 1e-8 of it, a crank step off the trapezoid
 * by 1.5 x 2 pi dt, a hash of 17 digits. The end state fills the last
 * entry of the crank columns. */
static int load_ok(ps_table_file *a, ps_table_file *b, const char *what)
{
    char path[300], msg[512];
    int rc;
    path_of(path, sizeof path, "edge.csv");
    PS_CHECK_EQ_INT(ps_table_file_write(path, a, msg, sizeof msg), 0);
    rc = ps_table_file_load(path, b, msg, sizeof msg);
    if (rc != PS_OK) {
        printf("    %s: %s\n", what, msg);
    }
    return rc;
}

static void loader_edges(void)
{
    ps_table_file a, b;
    uint32_t k;
    char *good, path[300], msg[512];
    /* dt 0.02, an excitation of 1 */
    make_table(&a, 20);
    a.dt_s = 0.02;
    for (k = 0; k < 20; k++) {
        a.t_s[k] = k * 0.02;
    }
    a.u_q[7] = 32768;
    PS_CHECK_EQ_INT(load_ok(&a, &b, "dt 0.02"), PS_OK);
    if (b.t_s != NULL) {
        PS_CHECK(b.dt_s == 0.02 && b.u[7] == 1.0);
        PS_CHECK(b.crank_rad[20] == b.end_crank_rad && b.cadence_rpm[20] == b.end_cadence_rpm);
        ps_table_file_free(&b);
    }
    /* a dt of 17 significant digits */
    a.dt_s = 0.0012345678901234567;
    for (k = 0; k < 20; k++) {
        a.t_s[k] = k * a.dt_s;
    }
    PS_CHECK_EQ_INT(load_ok(&a, &b, "awkward dt"), PS_OK);
    if (b.t_s != NULL) {
        PS_CHECK(b.dt_s == a.dt_s);
        ps_table_file_free(&b);
    }
    ps_table_file_free(&a);
    /* 600 rpm held, reached by a jump from 0 that the crank follows by the
     * trapezoid rule; the crank near 1e9 rad */
    make_table(&a, 20);
    for (k = 1; k <= 20; k++) {
        a.cadence_rpm[k] = k < 5 ? 0.0 : 600.0;
        a.crank_rad[k] = a.crank_rad[k - 1] + 0.5 * (a.cadence_rpm[k - 1] + a.cadence_rpm[k]) *
                                                  (6.283185307179586 / 60.0) * 1e-3;
    }
    for (k = 0; k <= 20; k++) {
        a.crank_rad[k] += 1e9 - a.crank_rad[20];
    }
    a.crank_rad[20] = 1e9;
    a.end_crank_rad = a.crank_rad[20];
    a.end_cadence_rpm = 600.0;
    PS_CHECK_EQ_INT(load_ok(&a, &b, "600 rpm, 1e9 rad"), PS_OK);
    if (b.t_s != NULL) {
        ps_table_file_free(&b);
    }
    a.crank_rad[12] += 1.5 * 6.283185307179586 * 1e-3;
    expect_crank_error(&a, "not continuous", 15 + 12);
    ps_table_file_free(&a);
    /* CRLF line ends */
    good = good_text("crlf.csv", 0);
    if (good != NULL) {
        char *crlf = (char *)malloc(2 * strlen(good) + 1), *o = crlf;
        const char *s;
        for (s = good; *s != '\0'; s++) {
            if (*s == '\n') {
                *o++ = '\r';
            }
            *o++ = *s;
        }
        *o = '\0';
        path_of(path, sizeof path, "crlf.csv");
        spit(path, crlf);
        PS_CHECK_EQ_INT(ps_table_file_load(path, &b, msg, sizeof msg), PS_OK);
        if (b.t_s != NULL) {
            PS_CHECK(b.n_steps == 20);
            ps_table_file_free(&b);
        }
        free(crlf);
        {
            /* the time of row 2 off 2 dt by 1e-8 of it */
            expect_error(good, "\n0.002,", "\n0.00200000002,", "non-uniform", 17);
            /* a time equal to the previous row's does not increase */
            expect_error(good, "\n0.002,", "\n0.001,", "non-monotonic", 17);
            /* a hash of 17 digits */
            char hl[64], bad[64];
            const char *h = strstr(good, "# param_hash: 0x");
            memcpy(hl, h, 32);
            hl[32] = '\0';
            memcpy(bad, hl, 32);
            bad[32] = '0';
            bad[33] = '\0';
            expect_error(good, hl, bad, "param_hash: expected", 3);
        }
        free(good);
    }
    /* the largest seed loads */
    good = good_text("seed.csv", 0);
    if (good != NULL) {
        char *t = (char *)malloc(strlen(good) + 64), *hit = strstr(good, "# seed: 42\n");
        if (hit != NULL) {
            memcpy(t, good, (size_t)(hit - good));
            strcpy(t + (hit - good), "# seed: 18446744073709551615\n");
            strcat(t, hit + strlen("# seed: 42\n"));
            path_of(path, sizeof path, "seed.csv");
            spit(path, t);
            PS_CHECK_EQ_INT(ps_table_file_load(path, &b, msg, sizeof msg), PS_OK);
            if (b.t_s != NULL) {
                PS_CHECK(b.seed == UINT64_MAX);
                ps_table_file_free(&b);
            }
        }
        free(t);
        free(good);
    }
}

/* An excitation off the 2^-15 grid is rounded to the nearest multiple:
 * 1000.75 quanta -> 1001, 1000.25 -> 1000. */
static void rounding_nearest(void)
{
    ps_table_file a, b;
    char path[300], msg[512], *good, *text, *hit;
    char row[64];
    path_of(path, sizeof path, "near.csv");
    make_table(&a, 5);
    a.u_q[0] = 0;
    a.u_q[1] = 0;
    PS_CHECK_EQ_INT(ps_table_file_write(path, &a, msg, sizeof msg), 0);
    ps_table_file_free(&a);
    good = slurp(path);
    hit = good != NULL ? strstr(good, "\n0,0,0,") : NULL;
    PS_CHECK(hit != NULL);
    if (hit == NULL) {
        free(good);
        return;
    }
    snprintf(row, sizeof row, "\n0,%.17g,%.17g,", 1000.75 / 32768.0, 1000.25 / 32768.0);
    text = (char *)malloc(strlen(good) + 64);
    memcpy(text, good, (size_t)(hit - good));
    strcpy(text + (hit - good), row);
    strcat(text, hit + 7);
    spit(path, text);
    PS_CHECK_EQ_INT(ps_table_file_load(path, &b, msg, sizeof msg), PS_OK);
    if (b.u_q != NULL) {
        PS_CHECK_EQ_INT((long long)b.rounded_u, 2);
        PS_CHECK(b.u_q[0] == 1001 && b.u_q[1] == 1000);
        ps_table_file_free(&b);
    }
    free(text);
    free(good);
}

/* The map grid's option limits are inclusive (0.1 deg: 3600 columns; 180
 * deg: 2; 100 rpm, 0.01 rpm), a step within 1e-9 of dividing 360 gives the
 * nearest whole number of columns, one that divides it only to 1e-7 is
 * refused, and the smallest step the refusal suggests is accepted as
 * printed while one unit less in its 6th digit is not. */
static void map_grid_edges(void)
{
    ps_table_file a;
    ps_table_map m;
    char msg[512];
    const char *at;
    double s;
    make_table(&a, 20);
    PS_CHECK_EQ_INT(ps_table_file_map_grid(&a, 0.1, 100.0, &m, msg, sizeof msg), PS_OK);
    PS_CHECK(m.n_angle == 3600u && m.n_cadence == 3u);
    PS_CHECK_EQ_INT(ps_table_file_map_grid(&a, 180.0, 0.01, &m, msg, sizeof msg), PS_OK);
    PS_CHECK(m.n_angle == 2u);
    /* 360 / 7 to 12 digits: 6.999999999996 columns, within 1e-9 of 7 */
    PS_CHECK_EQ_INT(ps_table_file_map_grid(&a, 51.4285714286, 5.0, &m, msg, sizeof msg), PS_OK);
    PS_CHECK(m.n_angle == 7u);
    PS_CHECK_EQ_INT(ps_table_file_map_grid(&a, 5.0000001, 5.0, &m, msg, sizeof msg),
                    PS_ERR_RANGE);
    PS_CHECK(strstr(msg, "does not divide 360") != NULL);
    a.cadence_rpm[3] = 600.0;
    PS_CHECK_EQ_INT(ps_table_file_map_grid(&a, 5.0, 0.5, &m, msg, sizeof msg), PS_ERR_RANGE);
    at = strstr(msg, "a step of at least ");
    PS_CHECK(at != NULL);
    if (at != NULL) {
        s = strtod(at + strlen("a step of at least "), NULL);
        PS_INFO("suggested step %.6g rpm", s);
        PS_CHECK_EQ_INT(ps_table_file_map_grid(&a, 5.0, s, &m, msg, sizeof msg), PS_OK);
        PS_CHECK(m.n_cadence <= PS_TABLE_MAX_CADENCE);
        s -= pow(10.0, floor(log10(s)) - 5.0);
        PS_CHECK_EQ_INT(ps_table_file_map_grid(&a, 5.0, s, &m, msg, sizeof msg), PS_ERR_RANGE);
    }
    ps_table_file_free(&a);
}

int main(void)
{
    char cmd[300];
    make_dir();
    PS_RUN(round_trip);
    PS_RUN(subnormal_values_written_as_zero);
    PS_RUN(validation_errors);
    PS_RUN(write_targets);
    PS_RUN(crank_checks);
    PS_RUN(map_grid);
    PS_RUN(policy_lines);
    PS_RUN(rounding_counted);
    PS_RUN(model_and_hash);
    PS_RUN(loader_edges);
    PS_RUN(rounding_nearest);
    PS_RUN(map_grid_edges);
    snprintf(cmd, sizeof cmd, "rm -rf %s", dir);
    if (system(cmd) != 0) {
        printf("could not remove %s\n", dir);
    }
    return ps_test_summary("table_io");
}
