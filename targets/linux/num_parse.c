/* num_parse.c - strict number parsing (num_parse.h). */
#include "num_parse.h"

#include <errno.h>
#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

static int is_digit(char c)
{
    return c >= '0' && c <= '9';
}

static int is_hex(char c)
{
    return is_digit(c) || (c >= 'a' && c <= 'f') || (c >= 'A' && c <= 'F');
}

/* Skips digits; returns how many. */
static size_t digits(const char **p)
{
    size_t n = 0;
    while (is_digit(**p)) {
        (*p)++;
        n++;
    }
    return n;
}

int ps_num_is_decimal(const char *s)
{
    const char *p = s;
    size_t mant;
    if (s == NULL) {
        return 0;
    }
    if (*p == '+' || *p == '-') {
        p++;
    }
    mant = digits(&p);
    if (*p == '.') {
        p++;
        mant += digits(&p);
    }
    if (mant == 0) {
        return 0;
    }
    if (*p == 'e' || *p == 'E') {
        p++;
        if (*p == '+' || *p == '-') {
            p++;
        }
        if (digits(&p) == 0) {
            return 0;
        }
    }
    return *p == '\0';
}

/* inf, infinity, nan with an optional sign, any case (what strtod takes). */
static int is_nonfinite_word(const char *s)
{
    if (*s == '+' || *s == '-') {
        s++;
    }
    return strcasecmp(s, "inf") == 0 || strcasecmp(s, "infinity") == 0 ||
           strcasecmp(s, "nan") == 0;
}

/* Whether the decimal text has a non-zero digit in its mantissa. */
static int nonzero_mantissa(const char *s)
{
    for (; *s != '\0' && *s != 'e' && *s != 'E'; s++) {
        if (*s >= '1' && *s <= '9') {
            return 1;
        }
    }
    return 0;
}

int ps_num_double(const char *s, double *v)
{
    double x;
    if (s == NULL || v == NULL) {
        return PS_NUM_SYNTAX;
    }
    if (!ps_num_is_decimal(s)) {
        return is_nonfinite_word(s) ? PS_NUM_NONFINITE : PS_NUM_SYNTAX;
    }
    errno = 0;
    x = strtod(s, NULL);
    if (!isfinite(x)) {
        return PS_NUM_NONFINITE;
    }
    if (nonzero_mantissa(s) && fabs(x) < DBL_MIN) {
        return PS_NUM_TINY;
    }
    *v = x;
    return PS_NUM_OK;
}

int ps_num_long(const char *s, long lo, long hi, long *v)
{
    const char *p = s;
    long long x;
    if (s == NULL || v == NULL) {
        return PS_NUM_SYNTAX;
    }
    if (*p == '+' || *p == '-') {
        p++;
    }
    if (digits(&p) == 0 || *p != '\0') {
        return PS_NUM_SYNTAX;
    }
    errno = 0;
    x = strtoll(s, NULL, 10);
    if (errno == ERANGE || x < (long long)lo || x > (long long)hi) {
        return PS_NUM_RANGE;
    }
    *v = (long)x;
    return PS_NUM_OK;
}

int ps_num_id(const char *s, unsigned long hi, unsigned long *v)
{
    unsigned long x = 0;
    if (s == NULL || v == NULL) {
        return PS_NUM_SYNTAX;
    }
    if (s[0] == '0' && (s[1] == 'x' || s[1] == 'X')) {
        const char *p;
        size_t n = 0;
        for (p = s + 2; is_hex(*p); p++) {
            const char c = *p;
            const unsigned long d = is_digit(c) ? (unsigned long)(c - '0')
                                    : (c >= 'a') ? (unsigned long)(c - 'a' + 10)
                                                 : (unsigned long)(c - 'A' + 10);
            x = x * 16u + d;
            n++;
        }
        if (n == 0 || n > 8 || *p != '\0') {
            return PS_NUM_SYNTAX;
        }
    } else {
        long d;
        int rc;
        if (s[0] == '+' || s[0] == '-') {
            return PS_NUM_SYNTAX;
        }
        rc = ps_num_long(s, 0, 0x7FFFFFFFL, &d);
        if (rc != PS_NUM_OK) {
            return rc;
        }
        x = (unsigned long)d;
    }
    if (x > hi) {
        return PS_NUM_RANGE;
    }
    *v = x;
    return PS_NUM_OK;
}
