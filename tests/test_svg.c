/*
 * test_svg.c - the SVG writer and plot panels of targets/linux/svg.h on
 * inputs the figures can meet: a band with bins no stroke reached (NaN),
 * a panel with no finite data or a span beyond the doubles, text from file
 * names (markup characters, control characters, invalid UTF-8). Each
 * document is written to a temporary folder, read back and searched: no
 * "nan" or "inf" may reach a coordinate, and the text must stay
 * well-formed XML in UTF-8.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "ps_test.h"
#include "../targets/linux/svg.h"

static char dir[64];

/* Writes one document with draw(), returns its text (malloc'd) or NULL. */
static char *render(void (*draw)(ps_svg *s))
{
    char path[128];
    ps_svg s;
    FILE *f;
    long n;
    char *text;
    snprintf(path, sizeof path, "%s/t.svg", dir);
    if (ps_svg_open(&s, path, 400.0, 300.0) != 0) {
        printf("  open: %s\n", s.msg);
        return NULL;
    }
    draw(&s);
    if (ps_svg_close(&s) != 0) {
        printf("  close: %s\n", s.msg);
        return NULL;
    }
    f = fopen(path, "rb");
    if (f == NULL || fseek(f, 0, SEEK_END) != 0 || (n = ftell(f)) < 0 ||
        fseek(f, 0, SEEK_SET) != 0) {
        if (f != NULL) {
            fclose(f);
        }
        return NULL;
    }
    text = (char *)calloc((size_t)n + 1u, 1);
    if (text != NULL && fread(text, 1, (size_t)n, f) != (size_t)n) {
        free(text);
        text = NULL;
    }
    fclose(f);
    remove(path);
    return text;
}

static int has_non_finite(const char *text)
{
    return strstr(text, "nan") != NULL || strstr(text, "inf") != NULL;
}

static void draw_band_gaps(ps_svg *s)
{
    double x[8], lo[8], hi[8];
    ps_plot pl;
    int i;
    for (i = 0; i < 8; i++) {
        x[i] = 45.0 * (double)i;
        lo[i] = (i == 2 || i == 5) ? (double)NAN : -1.0;
        hi[i] = (i == 2 || i == 5) ? (double)NAN : 1.0;
    }
    ps_plot_begin(&pl, s, 40.0, 20.0, 300.0, 200.0, 0.0, 360.0, 45.0, -2.0, 2.0, "t", "x", "y");
    ps_plot_band(&pl, x, lo, hi, 8, "#1f77b4", 0.2);
}

static void band_skips_empty_bins(void)
{
    char *t = render(draw_band_gaps);
    const char *p;
    int polygons = 0;
    PS_CHECK(t != NULL);
    if (t == NULL) {
        return;
    }
    PS_CHECK(!has_non_finite(t));
    for (p = t; (p = strstr(p, "<polygon")) != NULL; p++) {
        polygons++;
    }
    /* runs 0-1 and 3-4 and 6-7: three polygons */
    PS_CHECK_EQ_INT(polygons, 3);
    free(t);
}

static void draw_no_data(ps_svg *s)
{
    ps_plot pl;
    ps_plot_begin(&pl, s, 40.0, 20.0, 300.0, 200.0, 0.0, 1.0, 0.0, HUGE_VAL, -HUGE_VAL, "t",
                  "x", "y");
}

static void draw_huge_span(ps_svg *s)
{
    ps_plot pl;
    ps_plot_begin(&pl, s, 40.0, 20.0, 300.0, 200.0, 0.0, 1.0, 0.0, -1e308, 1e308, "t", "x",
                  "y");
}

static void panel_without_finite_range(void)
{
    char *a = render(draw_no_data), *b = render(draw_huge_span);
    double lo, hi, step;
    PS_CHECK(a != NULL && !has_non_finite(a));
    PS_CHECK(b != NULL && !has_non_finite(b));
    ps_plot_nice((double)NAN, 1.0, 5, &lo, &hi, &step);
    PS_CHECK(lo == 0.0 && hi == 1.0 && step > 0.0);
    ps_plot_nice(3.0, 3.0, 5, &lo, &hi, &step);
    PS_CHECK(lo <= 2.5 && hi >= 3.5 && step > 0.0);
    free(a);
    free(b);
}

static void draw_hostile_text(ps_svg *s)
{
    /* markup, a control character, stray and truncated UTF-8, a surrogate,
     * then valid two- and four-byte characters */
    ps_svg_text(s, 10.0, 20.0, 12.0, "start", 0.0,
                "a&b<c>\"d'\001e\377\376f\303g\355\240\200h\303\251\360\237\232\262");
}

/* Whether text is valid UTF-8 without control characters other than tab,
 * newline and carriage return (what XML 1.0 allows). */
static int xml_clean(const char *text)
{
    const unsigned char *p = (const unsigned char *)text;
    while (*p != 0) {
        size_t n = *p < 0x80u ? 1u : *p >= 0xF0u ? 4u : *p >= 0xE0u ? 3u : *p >= 0xC2u ? 2u : 0u;
        size_t i;
        if (n == 0 || (*p < 0x20u && *p != '\t' && *p != '\n' && *p != '\r')) {
            return 0;
        }
        for (i = 1; i < n; i++) {
            if ((p[i] & 0xC0u) != 0x80u) {
                return 0;
            }
        }
        if (n == 3 && p[0] == 0xEDu && p[1] >= 0xA0u) {
            return 0; /* a surrogate */
        }
        p += n;
    }
    return 1;
}

static void text_is_escaped_and_well_formed(void)
{
    char *t = render(draw_hostile_text);
    PS_CHECK(t != NULL);
    if (t == NULL) {
        return;
    }
    PS_CHECK(strstr(t, ">a&amp;b&lt;c&gt;&quot;d&apos;\357\277\275e\357\277\275\357\277\275f"
                       "\357\277\275g\357\277\275\357\277\275\357\277\275h\303\251"
                       "\360\237\232\262</text>") != NULL);
    PS_CHECK(xml_clean(t));
    free(t);
}

/* A legend as wide as its longest name needs (a 60-byte file name was cut
 * at a fixed 190 px), at most the panel's width; the text-size estimate
 * counts characters, not bytes; a title too long for its width is set
 * smaller. */
static const char long_name[] = "track, track_optimum_rider86kg_gear4_seed1_2024-06-01.csv";

static void draw_legend(ps_svg *s)
{
    ps_plot pl;
    const char *names[2] = {"short", long_name};
    const char *colors[2] = {"#000000", "#ff0000"};
    ps_plot_begin(&pl, s, 40.0, 30.0, 340.0, 200.0, 0.0, 1.0, 0.0, 0.0, 1.0, NULL, NULL, NULL);
    ps_plot_legend(&pl, names, colors, NULL, 2);
}

static void legend_and_titles_fit(void)
{
    char *t = render(draw_legend);
    const double need = 38.0 + ps_svg_text_width(long_name, 11.0) + 8.0;
    PS_CHECK(t != NULL);
    if (t != NULL) {
        /* the panel is 340 px wide: the box is 324 px, its long name smaller */
        PS_CHECK(need > 324.0);
        PS_CHECK(strstr(t, "width=\"324.00\"") != NULL);
        char want[48];
        snprintf(want, sizeof want, "font-size=\"%.2f\"",
                 11.0 * (324.0 - 46.0) / ps_svg_text_width(long_name, 11.0));
        PS_CHECK(strstr(t, want) != NULL);
        free(t);
    }
    PS_CHECK_NEAR(ps_svg_text_width("abc", 10.0), 18.0, 1e-12);
    PS_CHECK_NEAR(ps_svg_text_width("\303\251t\303\251", 10.0), 18.0, 1e-12); /* 3 code points */
    PS_CHECK(ps_svg_text_fit("abc", 10.0, 100.0) == 10.0);
    PS_CHECK_NEAR(ps_svg_text_fit("abc", 10.0, 9.0), 5.0, 1e-12);
}

int main(void)
{
    snprintf(dir, sizeof dir, "/tmp/ps-test-svg.XXXXXX");
    if (mkdtemp(dir) == NULL) {
        perror("mkdtemp");
        return 1;
    }
    PS_RUN(band_skips_empty_bins);
    PS_RUN(panel_without_finite_range);
    PS_RUN(text_is_escaped_and_well_formed);
    PS_RUN(legend_and_titles_fit);
    rmdir(dir);
    return ps_test_summary("svg");
}
