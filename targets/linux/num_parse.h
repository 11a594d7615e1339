/*
 * num_parse.h - the one number syntax of everything pedalsim reads from a
 * person or a file: options, config files, table files, scenarios, the
 * reference trainer controller's options (targets/linux, hil/trainer).
 *
 * Syntax (the C locale's decimal notation, as pedalsim writes numbers):
 *   [+|-] digits [. [digits]] [e|E [+|-] digits]     or
 *   [+|-] . digits [e|E [+|-] digits]
 * and nothing else: no leading or trailing blanks, no hexadecimal
 * (strtod's 0x1p3), no inf / nan, no digit-group separators. Integers:
 * [+|-] digits, decimal (a leading 0 does not mean octal, as strtol's base
 * 0 would make it); identifiers may also be 0x and hex digits.
 *
 * Values: converted by strtod / strtoll (correct rounding), then refused
 * when the text's value is not representable: beyond the double range
 * (strtod would give infinity) or, for a non-zero text, so small that it
 * would round to zero or a subnormal - never a silently different number.
 */
#ifndef PS_NUM_PARSE_H
#define PS_NUM_PARSE_H

#define PS_NUM_OK 0
#define PS_NUM_SYNTAX (-1)    /* not a number in the syntax above            */
#define PS_NUM_NONFINITE (-2) /* inf / nan / infinity (any case, signed) or
                                 a decimal beyond the double range          */
#define PS_NUM_TINY (-3)      /* non-zero, below the normal double range     */
#define PS_NUM_RANGE (-4)     /* integer beyond the requested type           */

/* Whether s is a decimal number in the syntax above (no conversion). */
int ps_num_is_decimal(const char *s);

/* s as a finite double: PS_NUM_OK, or one of the codes above (*v is then
 * unchanged). */
int ps_num_double(const char *s, double *v);

/* s as a decimal integer within [lo, hi]: PS_NUM_OK, PS_NUM_SYNTAX,
 * PS_NUM_RANGE. */
int ps_num_long(const char *s, long lo, long hi, long *v);

/* s as an integer written in decimal or as 0x / 0X and 1..8 hex digits
 * (CAN identifiers), within [0, hi]: PS_NUM_OK, PS_NUM_SYNTAX,
 * PS_NUM_RANGE. */
int ps_num_id(const char *s, unsigned long hi, unsigned long *v);

#endif /* PS_NUM_PARSE_H */
