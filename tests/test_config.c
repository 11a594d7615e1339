/* test_config.c - the parameter-file parser (targets/linux/config.c): good
 * files apply, every kind of bad input is refused with a message naming
 * file:line: key, and a refused file changes nothing. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "../targets/linux/config.h"
#include "pedalsim/error.h"
#include "ps_test.h"

static int parse(const char *text, ps_params *p, char *msg)
{
    return ps_config_parse(text, strlen(text), "t.cfg", p, msg, 512);
}

static void good_file_applies(void)
{
    ps_params p, d;
    char msg[512] = "";
    const char *text = "# a comment line\n"
                       "\n"
                       "rider_mass_kg = 75.5   # trailing comment\n"
                       "  gear_ratio=3.5\n"
                       "muscles_enable = 0\r\n"
                       "init_crank_angle_rad = 1.5e0\n"
                       "hip_x_m = -0.2 m\n" /* with the table's unit */
                       "exc_hip_ext_level = 0.25"; /* no final newline */
    ps_params_default(&p);
    d = p;
    PS_CHECK_EQ_INT(parse(text, &p, msg), 0);
    PS_CHECK(p.rider_mass_kg == 75.5 && p.gear_ratio == 3.5 && p.muscles_enable == 0.0);
    PS_CHECK(p.init_crank_angle_rad == 1.5 && p.exc_window[0].level == 0.25);
    PS_CHECK(p.hip_x_m == -0.2);
    p.hip_x_m = d.hip_x_m;
    p.rider_mass_kg = d.rider_mass_kg;
    p.gear_ratio = d.gear_ratio;
    p.muscles_enable = d.muscles_enable;
    p.init_crank_angle_rad = d.init_crank_angle_rad;
    p.exc_window[0].level = d.exc_window[0].level;
    PS_CHECK(memcmp(&p, &d, sizeof p) == 0); /* nothing else touched */
    PS_CHECK_EQ_INT(parse("", &p, msg), 0);
    PS_CHECK_EQ_INT(parse("# only a comment", &p, msg), 0);
}

static void bad(const char *text, const char *expect)
{
    ps_params p, d;
    char msg[512] = "";
    ps_params_default(&p);
    d = p;
    PS_CHECK_EQ_INT(parse(text, &p, msg), -1);
    PS_CHECK(strstr(msg, expect) != NULL);
    PS_CHECK(memcmp(&p, &d, sizeof p) == 0);
    if (strstr(msg, expect) == NULL) {
        printf("       message: %s (expected '%s')\n", msg, expect);
    }
}

static void bad_input_is_refused(void)
{
    bad("rider_mass_kg = 80\nno_such_key = 1\n", "t.cfg:2: no_such_key: unknown parameter");
    bad("rider_mass_kg = 80\nrider_mass_kg = 81\n", "t.cfg:2: rider_mass_kg: duplicate key");
    bad("gear_ratio = 100\n", "t.cfg:1: gear_ratio: 100 out of range [1, 8]");
    bad("gear_ratio = nan\n", "t.cfg:1: gear_ratio: value is not finite");
    bad("gear_ratio = inf\n", "t.cfg:1: gear_ratio: value is not finite");
    bad("gear_ratio = 1e999\n", "t.cfg:1: gear_ratio: value is not finite");
    bad("gear_ratio = 4 5\n", "t.cfg:1: gear_ratio: malformed value '4 5'");
    bad("gear_ratio = 4x\n", "t.cfg:1: gear_ratio: malformed value");
    bad("hip_z_m = 0.7 mm\n", "t.cfg:1: hip_z_m: malformed value '0.7 mm' (a number, optionally "
                              "followed by the unit 'm')");
    bad("gear_ratio =\n", "t.cfg:1: gear_ratio: missing value");
    bad("= 4\n", "t.cfg:1: malformed line (empty name)");
    bad("\n\ngear_ratio 4\n", "t.cfg:3: malformed line (expected `name = value`)");
    bad("muscles_enable = 0.5\n", "t.cfg:1: muscles_enable: 0.5 out of range (a switch: 0 or 1)");
    bad("proj_max_iter = 2.5\n", "t.cfg:1: proj_max_iter: 2.5 out of range (a whole number");
    /* whole and switch values in decimal digits only: these read as doubles
     * are 5, 1 and 8 */
    bad("proj_max_iter = 4.9999999999999999999\n",
        "t.cfg:1: proj_max_iter: '4.9999999999999999999' is not a whole number in decimal digits");
    bad("muscles_enable = 0.99999999999999999999\n",
        "t.cfg:1: muscles_enable: '0.99999999999999999999' is not a switch, 0 or 1, in decimal "
        "digits");
    bad("proj_max_iter = 8e0\n", "t.cfg:1: proj_max_iter: '8e0' is not a whole number");
    bad("thigh_length_m = 0.4\n", "t.cfg:1: thigh_length_m: derived quantity, not settable");
    bad("rider_mass_kg = 80\nrider_mass_kg = 81\n", "duplicate key (first set on line 1)");
    /* relations: named at the line that set the last entry involved, with
     * what must hold */
    bad("anderson_hip_ext_c5_rad_s = 1.0\n",
        "t.cfg:1: anderson_hip_ext_c5_rad_s: anderson_hip_ext_c5_rad_s (1) must be above "
        "anderson_hip_ext_c4_rad_s (1.578)");
    bad("gear_ratio = 4\nanderson_knee_flex_c4_rad_s = 9\n",
        "t.cfg:2: anderson_knee_flex_c4_rad_s: anderson_knee_flex_c5_rad_s (5.233) must be "
        "above anderson_knee_flex_c4_rad_s (9)");
    bad("# legs\nthigh_mass_frac = 0.3\nshank_mass_frac = 0.2\n",
        "t.cfg:3: shank_mass_frac: the legs' mass fractions 2 x (thigh 0.3 + shank 0.2 + foot "
        "0.0137) = 1.0274 must be below 0.9 (a positive HAT mass)");
    bad("shank_mass_frac = 0.2\nthigh_mass_frac = 0.3\n",
        "t.cfg:2: thigh_mass_frac: the legs' mass fractions");
}

/* Bytes that are not text: named with line and column, even in a comment
 * (the key or value would otherwise carry them into the message). */
static void non_text_bytes_are_refused(void)
{
    static const char nul[] = "gear_ratio = 3 # a\0b\n";
    ps_params p, d;
    char msg[512] = "";
    bad("\xEF\xBB\xBFgear_ratio = 3\n",
        "t.cfg:1: the file starts with a UTF-8 byte-order mark (save it without one)");
    bad("# ok\ngear_ratio = 3 # \x1B[31m\n",
        "t.cfg:2: column 18: control character 0x1B (not a text line)");
    bad("gear_ratio = 3\rrider_mass_kg = 80\r",
        "t.cfg:1: column 15: carriage return (CR) inside the line (not a text line)");
    bad("gear_ratio\v= 3\n", "t.cfg:1: column 11: control character 0x0B");
    ps_params_default(&p);
    d = p;
    PS_CHECK_EQ_INT(ps_config_parse(nul, sizeof nul - 1, "t.cfg", &p, msg, sizeof msg), -1);
    PS_CHECK(strstr(msg, "t.cfg:1: column 19: NUL byte (not a text line)") != NULL);
    PS_CHECK(memcmp(&p, &d, sizeof p) == 0);
    /* what passes: CR LF line ends, UTF-8 in comments */
    PS_CHECK_EQ_INT(parse("gear_ratio = 3\r\n# 20 \xC2\xB0" "C\r\n", &p, msg), 0);
    PS_CHECK(p.gear_ratio == 3.0);
}

static void unreadable_file_is_refused(void)
{
    ps_params p, d;
    char msg[512] = "", path[] = "/tmp/ps_test_config_XXXXXX";
    FILE *f;
    int fd;
    ps_params_default(&p);
    d = p;
    PS_CHECK_EQ_INT(ps_config_load("/nonexistent/dir/x.cfg", &p, msg, sizeof msg), -1);
    PS_CHECK(strstr(msg, "/nonexistent/dir/x.cfg: cannot open") != NULL);
    PS_CHECK_EQ_INT(ps_config_load("", &p, msg, sizeof msg), -1);
    PS_CHECK(strcmp(msg, "'': cannot open: an empty file name") == 0);
    PS_CHECK_EQ_INT(ps_config_load("/tmp", &p, msg, sizeof msg), -1); /* a directory */
    PS_CHECK(strstr(msg, "/tmp: read error") != NULL);
    PS_CHECK(memcmp(&p, &d, sizeof p) == 0);
    fd = mkstemp(path);
    PS_CHECK(fd >= 0);
    f = fdopen(fd, "w");
    PS_CHECK(f != NULL);
    if (f != NULL) {
        fputs("rider_mass_kg = 70\nrider_stature_m = 1.7\n", f);
        fclose(f);
        PS_CHECK_EQ_INT(ps_config_load(path, &p, msg, sizeof msg), 0);
        PS_CHECK(p.rider_mass_kg == 70.0 && p.rider_stature_m == 1.7);
    }
    unlink(path);
}

int main(void)
{
    PS_RUN(good_file_applies);
    PS_RUN(bad_input_is_refused);
    PS_RUN(non_text_bytes_are_refused);
    PS_RUN(unreadable_file_is_refused);
    return ps_test_summary("config");
}
