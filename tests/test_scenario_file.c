/* test_scenario_file.c - the session scenario parser
 * (targets/linux/scenario_file.h): a complete file of every command, the
 * shipped hil/scenarios, and bad input - each rejected with FILE:LINE and
 * what is wrong, never a crash. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "../targets/linux/scenario_file.h"
#include "pedalsim/error.h"
#include "pedalsim/params.h"
#include "pedalsim/trainer_ctl.h"
#include "ps_test.h"

static ps_scn s; /* large: static storage */

static void every_command(void)
{
    static const char text[] =
        "# a comment\n"
        "\n"
        "0 model trainer   # trailing comment\n"
        "0 table cruise\n"
        "0 param gear_ratio 2\n"
        "0\teffort 80 ramp 2\n"
        "0 cadence 90\n"
        "0 reset\n"
        "0 start\n"
        "0.5 user 86.2 6.8\n"
        "1 erg 250.25\n"
        "+2 sim -3.5 crr 0.005 cda 0.4 wind -2\n"
        "+0 resistance 30\n"
        "5 power 300 ramp 1.5\n"
        "6 brake torque 5\n"
        "6 brake erg 300\n"
        "6 brake sim 8 wind 1\n"
        "6 brake resistance 10\n"
        "6 brake off\n"
        "7 stop\r\n"
        "8 end";
    char err[256] = "";
    PS_CHECK_EQ_INT(ps_scn_parse(&s, "all.scn", text, err, sizeof err), PS_OK);
    PS_CHECK(err[0] == '\0');
    PS_CHECK_EQ_INT((long long)s.n, 19);
    PS_CHECK(s.has_end);
    PS_CHECK_EQ_INT(s.ev[0].kind, PS_SCN_MODEL);
    PS_CHECK_EQ_INT(s.ev[0].i, 2);
    PS_CHECK_EQ_INT(s.ev[0].line, 3);
    PS_CHECK_EQ_INT(s.ev[2].kind, PS_SCN_PARAM);
    PS_CHECK(s.ev[2].v[0] == 2.0);
    PS_CHECK(s.ev[3].v[0] == 80.0 && s.ev[3].ramp_s == 2.0);
    PS_CHECK(s.ev[8].kind == PS_SCN_APP_ERG && s.ev[8].v[0] == 250.25 && s.ev[8].t_s == 1.0);
    PS_CHECK(s.ev[9].kind == PS_SCN_APP_SIM && s.ev[9].t_s == 3.0);
    PS_CHECK(s.ev[9].v[0] == -3.5 && s.ev[9].v[1] == 0.005 && s.ev[9].v[2] == 0.4 &&
             s.ev[9].v[3] == -2.0);
    PS_CHECK(s.ev[10].t_s == 3.0); /* +0 */
    PS_CHECK(s.ev[13].kind == PS_SCN_BRAKE && s.ev[13].i == PS_BRAKE_ERG);
    PS_CHECK(s.ev[14].i == PS_BRAKE_SIM && s.ev[14].v[0] == 8.0 && s.ev[14].v[1] == 0.004 &&
             s.ev[14].v[2] == 0.51 && s.ev[14].v[3] == 1.0); /* defaults of the options */
    PS_CHECK(s.ev[16].i == PS_BRAKE_OFF);
    PS_CHECK(s.ev[17].kind == PS_SCN_STOP && s.ev[17].line == 20);
    PS_CHECK(strcmp(ps_scn_kind_name(PS_SCN_APP_RESISTANCE), "resistance") == 0);
    PS_CHECK(strcmp(ps_scn_kind_name(99), "?") == 0);
}

static void shipped_scenarios(void)
{
    const char *files[] = {"hil/scenarios/erg-step.scn", "hil/scenarios/sim-grade.scn",
                           "hil/scenarios/erg-long.scn"};
    size_t i;
    for (i = 0; i < sizeof files / sizeof files[0]; i++) {
        char err[256] = "";
        int rc = ps_scn_load(&s, files[i], err, sizeof err);
        PS_CHECK_EQ_INT(rc, PS_OK);
        if (rc != PS_OK) {
            PS_INFO("%s", err);
        }
        PS_CHECK(s.n > 5 && s.has_end);
    }
}

/* The grades at the edges: AppSim its DBC range, the own brake its plant's. */
static void grade_edges(void)
{
    char err[256] = "";
    PS_CHECK_EQ_INT(ps_scn_parse(&s, "g.scn", "0 brake sim 100\n0 brake sim -100\n0 sim 200\n",
                                 err, sizeof err),
                    PS_OK);
    PS_CHECK(s.n == 3 && s.ev[0].v[0] == 100.0 && s.ev[1].v[0] == -100.0 &&
             s.ev[2].v[0] == 200.0);
}

/* text -> the expected error message (exactly). */
static void expect_error(const char *text, const char *want)
{
    char err[256] = "";
    int rc = ps_scn_parse(&s, "bad.scn", text, err, sizeof err);
    PS_CHECK_EQ_INT(rc, PS_ERR_FORMAT);
    if (strcmp(err, want) != 0) {
        PS_CHECK(strcmp(err, want) == 0);
        printf("       got  '%s'\n       want '%s'\n", err, want);
    }
}

static void bad_input(void)
{
    expect_error("0 fly 3\n",
                 "bad.scn:1: unknown command 'fly' (expected start, stop, reset, end, model, "
                 "table, effort, cadence, power, erg, sim, resistance, user, brake or param)");
    expect_error("# c\n0 erg\n", "bad.scn:2: 'erg' needs 1 value");
    expect_error("0 erg 100 200\n", "bad.scn:1: 'erg': too many values (2, at most 1)");
    expect_error("0 erg 4000.5\n", "bad.scn:1: erg 4000.5: out of range 0..4000 W");
    expect_error("0 erg 1e999\n", "bad.scn:1: erg '1e999': not a number");
    expect_error("0 erg nan\n", "bad.scn:1: erg 'nan': not a number");
    expect_error("0 erg 20x\n", "bad.scn:1: erg '20x': not a number");
    expect_error("0 erg 0x100\n", "bad.scn:1: erg '0x100': not a number"); /* decimal only */
    expect_error("5 start\n3 stop\n",
                 "bad.scn:2: time 3 s is before the previous event's 5 s (times must not "
                 "decrease)");
    expect_error("-1 start\n", "bad.scn:1: time '-1': expected seconds >= 0 or +SECONDS");
    expect_error("+-1 start\n", "bad.scn:1: time '+-1': expected +SECONDS (a number >= 0)");
    expect_error("1e8 start\n", "bad.scn:1: time 1e8: beyond 1e+07 s");
    expect_error("start\n", "bad.scn:1: 'start': expected TIME COMMAND [VALUES]");
    expect_error("0 start now\n", "bad.scn:1: 'start': too many values (1, at most 0)");
    expect_error("0 model bicycle\n", "bad.scn:1: model 'bicycle': expected ergometer, track or "
                                      "trainer");
    expect_error("0 table optimal\n", "bad.scn:1: table 'optimal': expected builtin, file, "
                                      "cruise or passive");
    expect_error("0 cadence 90 ramps 3\n",
                 "bad.scn:1: 'cadence 90': expected 'ramp SECONDS' after the value");
    expect_error("0 cadence 251\n", "bad.scn:1: cadence 251: out of range 0..250 rpm");
    expect_error("0 effort 50 ramp -1\n", "bad.scn:1: ramp -1: out of range 0..3600 s");
    expect_error("0 sim 3 crr\n", "bad.scn:1: 'sim': 'crr' needs a value");
    expect_error("0 sim 0 foo\n",
                 "bad.scn:1: 'sim': unknown option 'foo' (expected crr, cda or wind)");
    expect_error("0 sim 3 crr 0.005 wind 1 crr 0.006\n", "bad.scn:1: 'sim': 'crr' given twice");
    expect_error("0 brake sim 3 cda 0.4 cda 0.5\n", "bad.scn:1: 'brake sim': 'cda' given twice");
    expect_error("0 sim 3 drag 1\n",
                 "bad.scn:1: 'sim': unknown option 'drag' (expected crr, cda or wind)");
    expect_error("0 sim 201\n", "bad.scn:1: grade 201: out of range -200..200 %");
    /* the simulator's own brake goes straight to its plant: the road model's range */
    expect_error("0 brake sim 150\n", "bad.scn:1: grade 150: out of range -100..100 %");
    expect_error("0 brake sim -100.01\n", "bad.scn:1: grade -100.01: out of range -100..100 %");
    expect_error("0 user 80\n", "bad.scn:1: 'user' needs 2 values");
    expect_error("0 user 80 51\n", "bad.scn:1: user bike mass 51: out of range 0..50 kg");
    expect_error("0 user 0 7\n", "bad.scn:1: user rider mass 0: out of range 0.01..655.34 kg");
    expect_error("0 brake\n", "bad.scn:1: 'brake' needs a mode: off, torque, erg, sim or "
                              "resistance");
    expect_error("0 brake hard\n", "bad.scn:1: brake 'hard': unknown mode (expected off, "
                                   "torque, erg, sim or resistance)");
    expect_error("0 brake off 3\n", "bad.scn:1: 'brake off': too many values (1, at most 0)");
    expect_error("0 brake torque 700\n", "bad.scn:1: brake torque 700: out of range 0..655.35 N*m");
    expect_error("0 param nothing 1\n",
                 "bad.scn:1: param 'nothing': no such model parameter (pedalsim params lists "
                 "them)");
    {
        const ps_param_desc *d = ps_params_find("gear_ratio");
        char want[160];
        (void)snprintf(want, sizeof want, "bad.scn:1: param gear_ratio 0: out of range ([%g, %g])",
                       d->min, d->max);
        expect_error("0 param gear_ratio 0\n", want);
        expect_error("0 param rider_mass_kg 1\n", "bad.scn:1: param rider_mass_kg 1: out of "
                                                   "range ([30, 200] kg)");
    }
    expect_error("0 param gear_ratio two\n", "bad.scn:1: param gear_ratio 'two': not a number");
    /* a switch, a whole number, a number too small for a double: said so */
    expect_error("0 param muscles_enable 0.5\n",
                 "bad.scn:1: param muscles_enable 0.5: out of range (a switch: 0 or 1)");
    expect_error("0 param proj_max_iter 2.5\n",
                 "bad.scn:1: param proj_max_iter 2.5: out of range (a whole number in [1, 50])");
    expect_error("0 param proj_max_iter 60\n",
                 "bad.scn:1: param proj_max_iter 60: out of range (a whole number in [1, 50])");
    /* whole numbers and switches in decimal digits, as in config files and
     * --param (0.99999999999999999999 reads as 1, 5e0 as 5) */
    expect_error("0 param muscles_enable 0.99999999999999999999\n",
                 "bad.scn:1: param muscles_enable 0.99999999999999999999: not a switch, 0 or 1, "
                 "in decimal digits");
    expect_error("0 param proj_max_iter 5e0\n",
                 "bad.scn:1: param proj_max_iter 5e0: not a whole number in decimal digits");
    expect_error("0 param init_cadence_rpm 1e-310\n",
                 "bad.scn:1: param init_cadence_rpm '1e-310': below the smallest normal double "
                 "(2.2e-308)");
    expect_error("0 erg 1e-400\n",
                 "bad.scn:1: erg '1e-400': below the smallest normal double (2.2e-308)");
    expect_error("1 end\n2 start\n", "bad.scn:2: event after 'end'");
    expect_error("0 sim 1 crr 0 cda 0 wind 0 crr 0 cda 0\n",
                 "bad.scn:1: too many words on the line (at most 12)");
    /* bytes that are not text, named instead of echoed inside a token */
    expect_error("\xEF\xBB\xBF" "0 start\n",
                 "bad.scn:1: the file starts with a UTF-8 byte-order mark (save it without one)");
    expect_error("0 start\n1 erg 2\x1B[0m\n",
                 "bad.scn:2: column 8: control character 0x1B (not a text line)");
    expect_error("0 start\r1 stop\r\n",
                 "bad.scn:1: column 8: carriage return (CR) inside the line (not a text line)");
    expect_error("0 erg\f100\n", "bad.scn:1: column 6: control character 0x0C (not a text line)");
}

static void long_lines_nul_and_files(void)
{
    static char text[PS_SCN_MAX_LINE + 64];
    char err[256] = "";
    FILE *f = NULL;
    /* a private file, not one under the working directory: the test runs
     * from wherever it is started, with any BUILD folder */
    char path[] = "/tmp/ps_test_scenario_file_XXXXXX";
    int fd;
    memset(text, ' ', sizeof text);
    memcpy(text, "0 start", 7);
    text[PS_SCN_MAX_LINE + 10] = '\0';
    expect_error(text, "bad.scn:1: line longer than 1024 characters");
    fd = mkstemp(path);
    PS_CHECK(fd >= 0);
    if (fd >= 0) {
        f = fdopen(fd, "wb");
        PS_CHECK(f != NULL);
        if (f == NULL) {
            (void)close(fd);
        }
    }
    if (f != NULL) {
        char want[128];
        (void)fwrite("0 start\n1 erg 2\0\n", 1, 17, f);
        (void)fclose(f);
        PS_CHECK_EQ_INT(ps_scn_load(&s, path, err, sizeof err), PS_ERR_FORMAT);
        (void)snprintf(want, sizeof want, "%s:2: NUL byte: not a text file", path);
        PS_CHECK(strstr(err, want) != NULL);
    }
    if (fd >= 0) {
        (void)remove(path);
    }
    PS_CHECK_EQ_INT(ps_scn_load(&s, "/nonexistent/no/such.scn", err, sizeof err), PS_ERR_STATE);
    PS_CHECK(strstr(err, "/nonexistent/no/such.scn: cannot read: No such file or directory") != NULL);
    PS_CHECK_EQ_INT(ps_scn_load(&s, "", err, sizeof err), PS_ERR_STATE);
    PS_CHECK(strcmp(err, "'': cannot read: an empty file name") == 0);
    PS_CHECK_EQ_INT(ps_scn_parse(&s, "x", NULL, err, sizeof err), PS_ERR_ARG);
    PS_CHECK_EQ_INT(ps_scn_parse(&s, "empty.scn", "", err, sizeof err), PS_OK);
    PS_CHECK_EQ_INT((long long)s.n, 0);
}

/* Messages hold the whole file name (a path up to PATH_MAX) and a whole
 * quoted line: a 300-byte path was cut to 255 bytes, naming another file,
 * and a long word cut off the end of its message. */
static void long_names_and_words_in_messages(void)
{
    static char name[PS_SCN_MAX_NAME + 1], text[1100], err[PS_SCN_ERR_MAX], want[PS_SCN_ERR_MAX];
    size_t n;
    memset(name, 'd', 300);
    name[0] = '/';
    memcpy(name + 296, ".scn", 5);
    PS_CHECK_EQ_INT(ps_scn_parse(&s, name, "0 erg 5000\n", err, sizeof err), PS_ERR_FORMAT);
    (void)snprintf(want, sizeof want, "%s:1: erg 5000: out of range 0..4000 W", name);
    PS_CHECK(strcmp(err, want) == 0);
    PS_CHECK(strcmp(s.name, name) == 0);
    memset(name, 'd', PS_SCN_MAX_NAME);
    name[PS_SCN_MAX_NAME] = '\0'; /* one byte more than any path */
    PS_CHECK_EQ_INT(ps_scn_parse(&s, name, "0 start\n", err, sizeof err), PS_ERR_ARG);
    name[PS_SCN_MAX_NAME - 1] = '\0';
    PS_CHECK_EQ_INT(ps_scn_parse(&s, name, "0 start\n", err, sizeof err), PS_OK);
    memcpy(text, "0 ", 2);
    memset(text + 2, 'x', 1000);
    memcpy(text + 1002, "\n", 2);
    PS_CHECK_EQ_INT(ps_scn_parse(&s, "w.scn", text, err, sizeof err), PS_ERR_FORMAT);
    n = strlen(err);
    PS_CHECK(n > 1000 && strcmp(err + n - 15, "brake or param)") == 0 &&
             strncmp(err, "w.scn:1: unknown command 'xxx", 29) == 0);
    PS_INFO("a 1000-character command: a message of %zu characters", n);
}

int main(void)
{
    PS_RUN(every_command);
    PS_RUN(shipped_scenarios);
    PS_RUN(bad_input);
    PS_RUN(grade_edges);
    PS_RUN(long_lines_nul_and_files);
    PS_RUN(long_names_and_words_in_messages);
    return ps_test_summary("test_scenario_file");
}
