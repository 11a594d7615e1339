/* app.c - command-line dispatch of the portable application (app.h). */
#include <stddef.h>
#include <stdint.h>

#include "app.h"
#include "pedalsim/error.h"
#include "pedalsim/fmt.h"
#include "pedalsim/port.h"

void ps_app_puts(const char *s)
{
    size_t n = 0u;
    while (s[n] != '\0') {
        n++;
    }
    ps_port_console_write(s, n);
}

void ps_app_line_start(ps_app_line *l, const char *tag)
{
    ps_fmt_init(&l->b, l->text, sizeof l->text - 1u); /* room for the '\n' */
    ps_fmt_str(&l->b, tag);
}

void ps_app_line_str(ps_app_line *l, const char *word)
{
    ps_fmt_char(&l->b, ' ');
    ps_fmt_str(&l->b, word);
}

void ps_app_line_u64(ps_app_line *l, uint64_t v)
{
    ps_fmt_char(&l->b, ' ');
    ps_fmt_u64(&l->b, v);
}

void ps_app_line_i64(ps_app_line *l, int64_t v)
{
    ps_fmt_char(&l->b, ' ');
    ps_fmt_i64(&l->b, v);
}

void ps_app_line_bits(ps_app_line *l, double x)
{
    ps_fmt_char(&l->b, ' ');
    ps_fmt_double_bits(&l->b, x);
}

void ps_app_line_double(ps_app_line *l, double x)
{
    ps_fmt_char(&l->b, ' ');
    ps_fmt_double(&l->b, x);
    ps_fmt_char(&l->b, ' ');
    ps_fmt_double_bits(&l->b, x);
}

int ps_app_line_end(ps_app_line *l)
{
    if (ps_fmt_status(&l->b) != PS_OK) {
        char tag[16];
        size_t i = 0u;
        while (i + 1u < sizeof tag && l->text[i] != ' ' && l->text[i] != '\0') {
            tag[i] = l->text[i];
            i++;
        }
        tag[i] = '\0';
        ps_app_puts("error: line too long (");
        ps_app_puts(tag);
        ps_app_puts(")\n");
        return PS_ERR_LENGTH;
    }
    l->text[l->b.len] = '\n';
    ps_port_console_write(l->text, l->b.len + 1u);
    return PS_OK;
}

void ps_app_rng_seed(ps_app_rng *r, uint64_t seed)
{
    r->s = seed != 0u ? seed : 0x9E3779B97F4A7C15u;
}

uint64_t ps_app_rng_u64(ps_app_rng *r)
{
    r->s ^= r->s >> 12;
    r->s ^= r->s << 25;
    r->s ^= r->s >> 27;
    return r->s * 0x2545F4914F6CDD1Du;
}

double ps_app_rng_uniform(ps_app_rng *r, double lo, double hi)
{
    /* 53 bits -> [0, 1) exactly (an integer < 2^53 converts exactly, the
     * scaling by 2^-53 is exact), then one multiply and one add. */
    const double u = (double)(ps_app_rng_u64(r) >> 11) * (1.0 / 9007199254740992.0);
    return lo + (hi - lo) * u;
}

/* Markers: empty bodies the compiler must keep as separate functions. */
__attribute__((noinline)) void ps_app_bench_begin(void)
{
    __asm__ volatile("" ::: "memory");
}

__attribute__((noinline)) void ps_app_bench_end(void)
{
    __asm__ volatile("" ::: "memory");
}

/* Split the next space-separated word off *p into word[size] (size >= 5),
 * always NUL-terminated. Returns 0 when there is none, 1 when it fits, -1
 * when it does not: word then holds its first size - 4 characters and
 * "..." (for the error message), and *p is past the whole word. */
static int next_word(const char **p, char *word, size_t size)
{
    size_t n = 0u;
    int fits = 1;
    while (**p == ' ') {
        (*p)++;
    }
    if (**p == '\0') {
        return 0;
    }
    while (**p != '\0' && **p != ' ') {
        if (n + 1u < size) {
            word[n++] = **p;
        } else {
            fits = 0;
        }
        (*p)++;
    }
    if (!fits) {
        n = size - 4u;
        word[n++] = '.';
        word[n++] = '.';
        word[n++] = '.';
    }
    word[n] = '\0';
    return fits ? 1 : -1;
}

static int streq(const char *a, const char *b)
{
    while (*a != '\0' && *a == *b) {
        a++;
        b++;
    }
    return *a == *b;
}

/* Decimal unsigned, 1..9 digits (no sign, no overflow possible). */
static int parse_ulong(const char *s, unsigned long *out)
{
    unsigned long v = 0u;
    size_t n = 0u;
    while (s[n] >= '0' && s[n] <= '9') {
        if (n == 9u) {
            return -1;
        }
        v = v * 10u + (unsigned long)(s[n] - '0');
        n++;
    }
    if (n == 0u || s[n] != '\0') {
        return -1;
    }
    *out = v;
    return 0;
}

/* Set when the last ps_app_main printed the usage line (ps_app_usage_printed). */
static int usage_printed;

static int usage(const char *what, const char *word)
{
    char line[224];
    usage_printed = 1;
    ps_fmt_buf b;
    ps_fmt_init(&b, line, sizeof line);
    ps_fmt_str(&b, "error: ");
    ps_fmt_str(&b, what);
    if (word != NULL) {
        ps_fmt_str(&b, " '");
        ps_fmt_str(&b, word);
        ps_fmt_char(&b, '\'');
    }
    ps_fmt_str(&b, "; usage: hello [STATUS] | selftest | replay | bench STEPS [scenario|sim] | "
                   "tick STEPS PERIOD_US\n");
    if (ps_fmt_status(&b) != 0) {
        ps_app_puts("error: bad command line\n");
    } else {
        ps_port_console_write(line, b.len);
    }
    return PS_APP_EXIT_USAGE;
}

#define PS_APP_NOT_A_NUMBER "not a decimal number of at most 9 digits"

/* At least n_required and at most n numeric arguments into v[]; `missing`
 * is the error when fewer are given. Returns how many were given, or -1
 * (usage already printed). */
static int numeric_args(const char **p, unsigned long *v, size_t n_required, size_t n,
                        const char *missing)
{
    char word[16];
    size_t i;
    for (i = 0u; i < n; i++) {
        const int w = next_word(p, word, sizeof word);
        if (w == 0) {
            if (i >= n_required) {
                return (int)i;
            }
            (void)usage(missing, NULL);
            return -1;
        }
        if (w < 0 || parse_ulong(word, &v[i]) != 0) {
            (void)usage(PS_APP_NOT_A_NUMBER, word);
            return -1;
        }
    }
    if (next_word(p, word, sizeof word) != 0) {
        (void)usage("too many arguments at", word);
        return -1;
    }
    return (int)n;
}

int ps_app_usage_printed(void)
{
    return usage_printed;
}

int ps_app_main(const char *cmdline)
{
    char cmd[16];
    const char *p = cmdline != NULL ? cmdline : "";
    unsigned long v[2] = {0u, 0u};
    int w;
    usage_printed = 0;
    w = next_word(&p, cmd, sizeof cmd);
    if (w < 0) {
        return usage("unknown command", cmd);
    }
    if (w == 0 || streq(cmd, "replay")) {
        if (w != 0 && numeric_args(&p, v, 0u, 0u, NULL) != 0) {
            return PS_APP_EXIT_USAGE;
        }
        return ps_app_replay();
    }
    if (streq(cmd, "hello")) {
        if (numeric_args(&p, v, 0u, 1u, NULL) < 0) {
            return PS_APP_EXIT_USAGE;
        }
        if (v[0] > 255u) {
            return usage("exit status must be 0..255", NULL);
        }
        ps_app_puts("hello from pedalsim\n");
        return (int)v[0];
    }
    if (streq(cmd, "selftest")) {
        if (numeric_args(&p, v, 0u, 0u, NULL) != 0) {
            return PS_APP_EXIT_USAGE;
        }
        return ps_app_selftest();
    }
    if (streq(cmd, "bench")) {
        char word[16];
        int sim_only = 0;
        const int w1 = next_word(&p, word, sizeof word);
        int w2;
        if (w1 == 0) {
            return usage("bench needs STEPS (1..999999999)", NULL);
        }
        if (w1 < 0 || parse_ulong(word, &v[0]) != 0) {
            return usage("bench STEPS: " PS_APP_NOT_A_NUMBER, word);
        }
        w2 = next_word(&p, word, sizeof word);
        if (w2 > 0 && streq(word, "sim")) {
            sim_only = 1;
        } else if (w2 != 0 && !(w2 > 0 && streq(word, "scenario"))) {
            return usage("bench: second argument must be scenario or sim, not", word);
        }
        if (numeric_args(&p, v + 1, 0u, 0u, NULL) != 0) {
            return PS_APP_EXIT_USAGE;
        }
        return ps_app_bench(v[0], sim_only);
    }
    if (streq(cmd, "tick")) {
        if (numeric_args(&p, v, 2u, 2u, "tick needs STEPS PERIOD_US") != 2) {
            return PS_APP_EXIT_USAGE;
        }
        return ps_app_tick(v[0], v[1]);
    }
    return usage("unknown command", cmd);
}
