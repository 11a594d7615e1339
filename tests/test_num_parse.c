/* test_num_parse.c - the one number syntax of pedalsim's inputs
 * (targets/linux/num_parse.h): what is a number, what each refusal says,
 * and that every accepted text converts exactly as strtod does. */
#include <float.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../targets/linux/num_parse.h"
#include "ps_test.h"

static void decimal_syntax(void)
{
    static const char *const good[] = {"0", "-0", "+1", "1.", ".5", "-.5", "1.25e3", "1E-3",
                                       "6.02214076e+23", "007", "1e0", "123456789012345678901"};
    static const char *const bad[] = {"", " 1", "1 ", "+", "-", ".", "e3", "1e", "1e+",
                                      "0x10", "0x1p3", "1,5", "1_000", "--1", "1..2", "1e3.5",
                                      "inf", "nan", "1f", "\t1", "1e 3", ". 5"};
    size_t i;
    for (i = 0; i < sizeof good / sizeof good[0]; i++) {
        double v = -1.0;
        PS_CHECK(ps_num_is_decimal(good[i]));
        PS_CHECK_EQ_INT(ps_num_double(good[i], &v), PS_NUM_OK);
        PS_CHECK(v == strtod(good[i], NULL)); /* the conversion is strtod's */
    }
    for (i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        double v = 42.0;
        PS_CHECK(!ps_num_is_decimal(bad[i]));
        PS_CHECK(ps_num_double(bad[i], &v) != PS_NUM_OK);
        PS_CHECK(v == 42.0); /* nothing written on a refusal */
    }
    PS_CHECK(!ps_num_is_decimal(NULL));
}

static void refusals_say_why(void)
{
    double v = 0.0;
    PS_CHECK_EQ_INT(ps_num_double("0x10", &v), PS_NUM_SYNTAX);
    PS_CHECK_EQ_INT(ps_num_double("inf", &v), PS_NUM_NONFINITE);
    PS_CHECK_EQ_INT(ps_num_double("-Infinity", &v), PS_NUM_NONFINITE);
    PS_CHECK_EQ_INT(ps_num_double("NaN", &v), PS_NUM_NONFINITE);
    PS_CHECK_EQ_INT(ps_num_double("1e309", &v), PS_NUM_NONFINITE);
    PS_CHECK_EQ_INT(ps_num_double("-1.8e308", &v), PS_NUM_NONFINITE);
    PS_CHECK_EQ_INT(ps_num_double("1e-400", &v), PS_NUM_TINY);
    PS_CHECK_EQ_INT(ps_num_double("4e-320", &v), PS_NUM_TINY); /* a subnormal */
    PS_CHECK_EQ_INT(ps_num_double("0e-400", &v), PS_NUM_OK);   /* zero is zero */
    PS_CHECK(v == 0.0);
    PS_CHECK_EQ_INT(ps_num_double("2.2250738585072014e-308", &v), PS_NUM_OK); /* DBL_MIN */
    PS_CHECK(v == DBL_MIN);
    PS_CHECK_EQ_INT(ps_num_double("1.7976931348623157e308", &v), PS_NUM_OK); /* DBL_MAX */
    PS_CHECK(v == DBL_MAX);
    PS_CHECK_EQ_INT(ps_num_double(NULL, &v), PS_NUM_SYNTAX);
    PS_CHECK_EQ_INT(ps_num_double("1", NULL), PS_NUM_SYNTAX);
}

static void integers_are_decimal(void)
{
    long v = -7;
    PS_CHECK_EQ_INT(ps_num_long("010", 0, 100, &v), PS_NUM_OK);
    PS_CHECK_EQ_INT(v, 10); /* not octal 8 */
    PS_CHECK_EQ_INT(ps_num_long("-5", -10, 10, &v), PS_NUM_OK);
    PS_CHECK_EQ_INT(v, -5);
    PS_CHECK_EQ_INT(ps_num_long("0x10", 0, 100, &v), PS_NUM_SYNTAX);
    PS_CHECK_EQ_INT(ps_num_long("1.0", 0, 100, &v), PS_NUM_SYNTAX);
    PS_CHECK_EQ_INT(ps_num_long(" 1", 0, 100, &v), PS_NUM_SYNTAX);
    PS_CHECK_EQ_INT(ps_num_long("", 0, 100, &v), PS_NUM_SYNTAX);
    PS_CHECK_EQ_INT(ps_num_long("101", 0, 100, &v), PS_NUM_RANGE);
    PS_CHECK_EQ_INT(ps_num_long("99999999999999999999999", 0, 100, &v), PS_NUM_RANGE);
    PS_CHECK_EQ_INT(v, -5); /* unchanged by the refusals */
}

static void identifiers(void)
{
    unsigned long v = 0;
    PS_CHECK_EQ_INT(ps_num_id("0x7CC", 0x7CC, &v), PS_NUM_OK);
    PS_CHECK_EQ_INT(v, 0x7CC);
    PS_CHECK_EQ_INT(ps_num_id("0X1aB", 0x7FF, &v), PS_NUM_OK);
    PS_CHECK_EQ_INT(v, 0x1AB);
    PS_CHECK_EQ_INT(ps_num_id("256", 0x7CC, &v), PS_NUM_OK);
    PS_CHECK_EQ_INT(v, 256);
    PS_CHECK_EQ_INT(ps_num_id("0x7CD", 0x7CC, &v), PS_NUM_RANGE);
    PS_CHECK_EQ_INT(ps_num_id("0x", 0x7CC, &v), PS_NUM_SYNTAX);
    PS_CHECK_EQ_INT(ps_num_id("0x123456789", 0xFFFFFFFFu, &v), PS_NUM_SYNTAX); /* > 8 digits */
    PS_CHECK_EQ_INT(ps_num_id("-1", 0x7CC, &v), PS_NUM_SYNTAX);
    PS_CHECK_EQ_INT(ps_num_id("0x1g", 0x7CC, &v), PS_NUM_SYNTAX);
    PS_CHECK_EQ_INT(ps_num_id("1e2", 0x7CC, &v), PS_NUM_SYNTAX);
    PS_CHECK_EQ_INT(v, 256);
}

int main(void)
{
    PS_RUN(decimal_syntax);
    PS_RUN(refusals_say_why);
    PS_RUN(integers_are_decimal);
    PS_RUN(identifiers);
    return ps_test_summary("num_parse");
}
