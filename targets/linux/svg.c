/*
 * svg.c - SVG writer and line-plot panels (contract in svg.h).
 */
#include "svg.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#define FONT "font-family=\"DejaVu Sans, Helvetica, Arial, sans-serif\""

/* The first failed write: its reason is kept for ps_svg_close. */
static void write_failed(ps_svg *s)
{
    if (!s->error) {
        s->error = 1;
        s->error_errno = errno;
    }
}

static void out(ps_svg *s, const char *text)
{
    if (fputs(text, s->f) < 0) {
        write_failed(s);
    }
}

/* A number with 2 decimals (page coordinates, widths). */
static void num(ps_svg *s, double v)
{
    if (fprintf(s->f, "%.2f", v) < 0) {
        write_failed(s);
    }
}

/* name="v" with a leading space. */
static void attr(ps_svg *s, const char *name, double v)
{
    out(s, " ");
    out(s, name);
    out(s, "=\"");
    num(s, v);
    out(s, "\"");
}

/* Length of the UTF-8 sequence at p if it encodes a character XML 1.0
 * allows (#x9, #xA, #xD, #x20-#xD7FF, #xE000-#xFFFD, #x10000-#x10FFFF;
 * shortest form only), else 0. */
static size_t xml_char_len(const unsigned char *p)
{
    unsigned long c;
    size_t n, i;
    if (p[0] < 0x80u) {
        return p[0] >= 0x20u || p[0] == '\t' || p[0] == '\n' || p[0] == '\r' ? 1u : 0u;
    }
    if (p[0] >= 0xC2u && p[0] <= 0xDFu) {
        n = 2;
        c = p[0] & 0x1Fu;
    } else if (p[0] >= 0xE0u && p[0] <= 0xEFu) {
        n = 3;
        c = p[0] & 0x0Fu;
    } else if (p[0] >= 0xF0u && p[0] <= 0xF4u) {
        n = 4;
        c = p[0] & 0x07u;
    } else {
        return 0;
    }
    for (i = 1; i < n; i++) {
        if ((p[i] & 0xC0u) != 0x80u) { /* also stops at the terminating NUL */
            return 0;
        }
        c = (c << 6) | (p[i] & 0x3Fu);
    }
    if ((n == 3 && c < 0x800u) || (n == 4 && (c < 0x10000u || c > 0x10FFFFu)) ||
        (c >= 0xD800u && c <= 0xDFFFu) || c == 0xFFFEu || c == 0xFFFFu) {
        return 0;
    }
    return n;
}

/* Text content or an attribute value: the markup characters as entities,
 * every byte that does not start an allowed character (a control
 * character, invalid UTF-8) as U+FFFD, so the document stays well-formed
 * whatever a file name holds. */
static void escaped(ps_svg *s, const char *text)
{
    const unsigned char *p = (const unsigned char *)text;
    while (*p != '\0') {
        size_t n = 1;
        switch (*p) {
        case '&':
            out(s, "&amp;");
            break;
        case '<':
            out(s, "&lt;");
            break;
        case '>':
            out(s, "&gt;");
            break;
        case '"':
            out(s, "&quot;");
            break;
        case '\'':
            out(s, "&apos;");
            break;
        default:
            n = xml_char_len(p);
            if (n == 0) {
                out(s, "\xEF\xBF\xBD"); /* U+FFFD REPLACEMENT CHARACTER */
                n = 1;
            } else if (fwrite(p, 1, n, s->f) != n) {
                write_failed(s);
            }
        }
        p += n;
    }
}

static void dash_attr(ps_svg *s, const char *dash)
{
    if (dash != NULL) {
        out(s, " stroke-dasharray=\"");
        escaped(s, dash);
        out(s, "\"");
    }
}

int ps_svg_open(ps_svg *s, const char *path, double width, double height)
{
    memset(s, 0, sizeof *s);
    if (ps_out_open(&s->out, path, s->msg, sizeof s->msg) != 0) {
        return -1;
    }
    s->f = s->out.f;
    s->width = width;
    s->height = height;
    out(s, "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    out(s, "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\"");
    attr(s, "width", width);
    attr(s, "height", height);
    out(s, " viewBox=\"0 0 ");
    num(s, width);
    out(s, " ");
    num(s, height);
    out(s, "\">\n<rect x=\"0\" y=\"0\"");
    attr(s, "width", width);
    attr(s, "height", height);
    out(s, " fill=\"white\"/>\n");
    return 0;
}

int ps_svg_close(ps_svg *s)
{
    int rc;
    out(s, "</svg>\n");
    s->f = NULL;
    if (s->error) {
        (void)snprintf(s->msg, sizeof s->msg, "%s: write error%s%s", s->out.path,
                       s->error_errno != 0 ? ": " : "",
                       s->error_errno != 0 ? strerror(s->error_errno) : "");
        ps_out_abort(&s->out);
        return -1;
    }
    rc = ps_out_commit(&s->out, s->msg, sizeof s->msg);
    return rc;
}

void ps_svg_line(ps_svg *s, double x1, double y1, double x2, double y2, const char *color,
                 double width, const char *dash)
{
    out(s, "<line");
    attr(s, "x1", x1);
    attr(s, "y1", y1);
    attr(s, "x2", x2);
    attr(s, "y2", y2);
    out(s, " stroke=\"");
    escaped(s, color);
    out(s, "\"");
    attr(s, "stroke-width", width);
    dash_attr(s, dash);
    out(s, "/>\n");
}

void ps_svg_polyline(ps_svg *s, const double *x, const double *y, size_t n, const char *color,
                     double width, const char *dash)
{
    size_t i;
    if (n < 2) {
        return;
    }
    out(s, "<polyline fill=\"none\" stroke=\"");
    escaped(s, color);
    out(s, "\"");
    attr(s, "stroke-width", width);
    out(s, " stroke-linejoin=\"round\"");
    dash_attr(s, dash);
    out(s, " points=\"");
    for (i = 0; i < n; i++) {
        out(s, i == 0 ? "" : " ");
        num(s, x[i]);
        out(s, ",");
        num(s, y[i]);
    }
    out(s, "\"/>\n");
}

void ps_svg_polygon(ps_svg *s, const double *x, const double *y, size_t n, const char *fill,
                    double opacity)
{
    size_t i;
    if (n < 3) {
        return;
    }
    out(s, "<polygon stroke=\"none\" fill=\"");
    escaped(s, fill);
    out(s, "\"");
    attr(s, "fill-opacity", opacity);
    out(s, " points=\"");
    for (i = 0; i < n; i++) {
        out(s, i == 0 ? "" : " ");
        num(s, x[i]);
        out(s, ",");
        num(s, y[i]);
    }
    out(s, "\"/>\n");
}

void ps_svg_rect(ps_svg *s, double x, double y, double w, double h, const char *stroke,
                 const char *fill)
{
    out(s, "<rect");
    attr(s, "x", x);
    attr(s, "y", y);
    attr(s, "width", w);
    attr(s, "height", h);
    out(s, " stroke=\"");
    escaped(s, stroke);
    out(s, "\" fill=\"");
    escaped(s, fill);
    out(s, "\"/>\n");
}

void ps_svg_text(ps_svg *s, double x, double y, double size, const char *anchor,
                 double rotate_deg, const char *text)
{
    out(s, "<text");
    attr(s, "x", x);
    attr(s, "y", y);
    attr(s, "font-size", size);
    out(s, " " FONT " text-anchor=\"");
    escaped(s, anchor);
    out(s, "\"");
    if (rotate_deg != 0.0) {
        out(s, " transform=\"rotate(");
        num(s, rotate_deg);
        out(s, " ");
        num(s, x);
        out(s, " ");
        num(s, y);
        out(s, ")\"");
    }
    out(s, ">");
    escaped(s, text);
    out(s, "</text>\n");
}

void ps_plot_nice(double lo, double hi, int n, double *nlo, double *nhi, double *step)
{
    double range, raw, mag, f;
    if (!isfinite(lo) || !isfinite(hi) || !isfinite(hi - lo)) {
        /* no data, or a span beyond the doubles: a unit range */
        lo = 0.0;
        hi = 1.0;
    }
    if (!(hi > lo)) {
        lo -= 0.5;
        hi += 0.5;
    }
    if (n < 2) {
        n = 2;
    }
    range = hi - lo;
    raw = range / (double)n;
    mag = pow(10.0, floor(log10(raw)));
    f = raw / mag;
    *step = (f <= 1.0 ? 1.0 : f <= 2.0 ? 2.0 : f <= 5.0 ? 5.0 : 10.0) * mag;
    *nlo = floor(lo / *step) * *step;
    *nhi = ceil(hi / *step) * *step;
}

double ps_plot_x(const ps_plot *pl, double x)
{
    return pl->px + (x - pl->xmin) / (pl->xmax - pl->xmin) * pl->pw;
}

double ps_plot_y(const ps_plot *pl, double y)
{
    return pl->py + pl->ph - (y - pl->ymin) / (pl->ymax - pl->ymin) * pl->ph;
}

/* Tick label without trailing noise: up to 4 significant decimals. */
static void tick_label(char *buf, size_t n, double v, double step)
{
    int dec = 0;
    if (fabs(v) < 1e-9 * step) {
        v = 0.0;
    }
    while (dec < 6 && fabs(step * pow(10.0, dec) - floor(step * pow(10.0, dec) + 0.5)) > 1e-6) {
        dec++;
    }
    snprintf(buf, n, "%.*f", dec, v);
}

/* Ticks from lo to hi at step (at most PLOT_TICKS_MAX; 0 when the range is
 * not usable), so a degenerate range never converts a NaN to an integer. */
#define PLOT_TICKS_MAX 1000.0
static long tick_count(double lo, double hi, double step)
{
    const double t = floor((hi - lo) / step + 0.5);
    return t >= 0.0 && t <= PLOT_TICKS_MAX ? (long)t : 0;
}

void ps_plot_begin(ps_plot *pl, ps_svg *s, double px, double py, double pw, double ph,
                   double xmin, double xmax, double xstep, double ymin, double ymax,
                   const char *title, const char *xlabel, const char *ylabel)
{
    char buf[64];
    double v;
    long i, nt;
    pl->svg = s;
    pl->px = px;
    pl->py = py;
    pl->pw = pw;
    pl->ph = ph;
    if (xstep > 0.0) {
        pl->xmin = xmin;
        pl->xmax = xmax;
        pl->xstep = xstep;
    } else {
        ps_plot_nice(xmin, xmax, 8, &pl->xmin, &pl->xmax, &pl->xstep);
    }
    ps_plot_nice(ymin, ymax, 5, &pl->ymin, &pl->ymax, &pl->ystep);
    ps_svg_rect(s, px, py, pw, ph, "none", "#fbfbfb");
    /* grid and ticks */
    nt = tick_count(pl->xmin, pl->xmax, pl->xstep);
    for (i = 0; i <= nt; i++) {
        const double x = ps_plot_x(pl, pl->xmin + (double)i * pl->xstep);
        v = pl->xmin + (double)i * pl->xstep;
        ps_svg_line(s, x, py, x, py + ph, "#e0e0e0", 0.8, NULL);
        ps_svg_line(s, x, py + ph, x, py + ph + 5.0, "#000000", 1.0, NULL);
        tick_label(buf, sizeof buf, v, pl->xstep);
        ps_svg_text(s, x, py + ph + 18.0, 11.0, "middle", 0.0, buf);
    }
    nt = tick_count(pl->ymin, pl->ymax, pl->ystep);
    for (i = 0; i <= nt; i++) {
        const double y = ps_plot_y(pl, pl->ymin + (double)i * pl->ystep);
        v = pl->ymin + (double)i * pl->ystep;
        ps_svg_line(s, px, y, px + pw, y, "#e0e0e0", 0.8, NULL);
        ps_svg_line(s, px - 5.0, y, px, y, "#000000", 1.0, NULL);
        tick_label(buf, sizeof buf, v, pl->ystep);
        ps_svg_text(s, px - 8.0, y + 4.0, 11.0, "end", 0.0, buf);
    }
    ps_svg_rect(s, px, py, pw, ph, "#000000", "none");
    if (title != NULL) {
        ps_svg_text(s, px + pw / 2.0, py - 10.0, ps_svg_text_fit(title, 14.0, pw), "middle", 0.0,
                    title);
    }
    if (xlabel != NULL) {
        ps_svg_text(s, px + pw / 2.0, py + ph + 36.0, 12.0, "middle", 0.0, xlabel);
    }
    if (ylabel != NULL) {
        ps_svg_text(s, px - 52.0, py + ph / 2.0, 12.0, "middle", -90.0, ylabel);
    }
}

static double clamp(double v, double lo, double hi)
{
    return v < lo ? lo : (v > hi ? hi : v);
}

/* Appends a page point to the chunk buffer, flushing full chunks (the
 * next chunk starts at the last point, so the line is continuous). */
typedef struct {
    const ps_plot *pl;
    double bx[256], by[256];
    size_t m;
    const char *color, *dash;
    double width;
} chunk;

static void chunk_flush(chunk *c)
{
    if (c->m >= 2) {
        ps_svg_polyline(c->pl->svg, c->bx, c->by, c->m, c->color, c->width, c->dash);
    }
}

static void chunk_add(chunk *c, double x, double y)
{
    c->bx[c->m] = ps_plot_x(c->pl, x);
    c->by[c->m] = ps_plot_y(c->pl, clamp(y, c->pl->ymin, c->pl->ymax));
    c->m++;
    if (c->m == 256) {
        chunk_flush(c);
        c->bx[0] = c->bx[255];
        c->by[0] = c->by[255];
        c->m = 1;
    }
}

/* Long series are reduced to PLOT_BUCKETS buckets, each drawn as its
 * minimum and maximum in time order: the envelope (every peak) is kept at
 * a fraction of the file size. */
#define PLOT_BUCKETS ((size_t)1500)
/* Points of a band drawn at most (the rest is dropped). */
#define PLOT_BAND_MAX ((size_t)512)

void ps_plot_series(const ps_plot *pl, const double *x, const double *y, size_t n,
                    const char *color, double width, const char *dash)
{
    chunk c;
    size_t i, per = n > 2u * PLOT_BUCKETS ? (n + PLOT_BUCKETS - 1u) / PLOT_BUCKETS : (size_t)1;
    c.pl = pl;
    c.m = 0;
    c.color = color;
    c.dash = dash;
    c.width = width;
    for (i = 0; i < n; i += per) {
        size_t k, kmin = i, kmax = i, end = i + per < n ? i + per : n;
        int ok = 1;
        for (k = i; k < end; k++) {
            if (!(x[k] >= pl->xmin && x[k] <= pl->xmax) || !isfinite(y[k])) {
                ok = 0;
                break;
            }
            if (y[k] < y[kmin]) {
                kmin = k;
            }
            if (y[k] > y[kmax]) {
                kmax = k;
            }
        }
        if (!ok) { /* a gap: end the line here */
            chunk_flush(&c);
            c.m = 0;
            continue;
        }
        if (kmin == kmax) {
            chunk_add(&c, x[kmin], y[kmin]);
        } else if (kmin < kmax) {
            chunk_add(&c, x[kmin], y[kmin]);
            chunk_add(&c, x[kmax], y[kmax]);
        } else {
            chunk_add(&c, x[kmax], y[kmax]);
            chunk_add(&c, x[kmin], y[kmin]);
        }
    }
    chunk_flush(&c);
}

/* One polygon over points first .. last - 1 (all finite): hi forwards, lo
 * back. */
static void band_run(const ps_plot *pl, const double *x, const double *lo, const double *hi,
                     size_t first, size_t last, const char *fill, double opacity)
{
    double bx[2 * PLOT_BAND_MAX], by[2 * PLOT_BAND_MAX];
    size_t i, m = 0;
    for (i = first; i < last; i++) {
        bx[m] = ps_plot_x(pl, clamp(x[i], pl->xmin, pl->xmax));
        by[m] = ps_plot_y(pl, clamp(hi[i], pl->ymin, pl->ymax));
        m++;
    }
    for (i = last; i-- > first;) {
        bx[m] = ps_plot_x(pl, clamp(x[i], pl->xmin, pl->xmax));
        by[m] = ps_plot_y(pl, clamp(lo[i], pl->ymin, pl->ymax));
        m++;
    }
    ps_svg_polygon(pl->svg, bx, by, m, fill, opacity);
}

void ps_plot_band(const ps_plot *pl, const double *x, const double *lo, const double *hi,
                  size_t n, const char *fill, double opacity)
{
    size_t i, first = 0;
    if (n > PLOT_BAND_MAX) {
        n = PLOT_BAND_MAX;
    }
    for (i = 0; i <= n; i++) {
        if (i == n || !isfinite(x[i]) || !isfinite(lo[i]) || !isfinite(hi[i])) {
            if (i > first) {
                band_run(pl, x, lo, hi, first, i, fill, opacity);
            }
            first = i + 1u;
        }
    }
}

void ps_plot_vline(const ps_plot *pl, double x, const char *color, const char *dash)
{
    if (x >= pl->xmin && x <= pl->xmax) {
        const double px = ps_plot_x(pl, x);
        ps_svg_line(pl->svg, px, pl->py, px, pl->py + pl->ph, color, 1.0, dash);
    }
}

void ps_plot_hline(const ps_plot *pl, double y, const char *color, const char *dash)
{
    if (y >= pl->ymin && y <= pl->ymax) {
        const double py = ps_plot_y(pl, y);
        ps_svg_line(pl->svg, pl->px, py, pl->px + pl->pw, py, color, 1.0, dash);
    }
}

double ps_svg_text_width(const char *text, double size)
{
    size_t n = 0;
    const unsigned char *p;
    for (p = (const unsigned char *)text; *p != '\0'; p++) {
        n += (*p & 0xC0u) != 0x80u; /* not a continuation byte */
    }
    return 0.6 * size * (double)n;
}

double ps_svg_text_fit(const char *text, double size, double width)
{
    const double w = ps_svg_text_width(text, size);
    return w > width && w > 0.0 ? size * width / w : size;
}

void ps_plot_legend(const ps_plot *pl, const char *const *names, const char *const *colors,
                    const char *const *dashes, size_t n)
{
    /* as wide as the longest name needs (at least 190 px), at most the plot
     * less its margins; a name longer than that gets a smaller font */
    const double row = 16.0, wmax = pl->pw - 16.0;
    double w = 190.0, x0;
    const double y0 = pl->py + 8.0;
    size_t i;
    for (i = 0; i < n; i++) {
        const double need = 38.0 + ps_svg_text_width(names[i], 11.0) + 8.0;
        w = need > w ? need : w;
    }
    w = w < wmax ? w : wmax;
    x0 = pl->px + pl->pw - w - 8.0;
    ps_svg_rect(pl->svg, x0, y0, w, row * (double)n + 8.0, "#999999", "#ffffff");
    for (i = 0; i < n; i++) {
        const double y = y0 + 12.0 + row * (double)i;
        ps_svg_line(pl->svg, x0 + 6.0, y - 4.0, x0 + 32.0, y - 4.0, colors[i], 2.0,
                    dashes != NULL ? dashes[i] : NULL);
        ps_svg_text(pl->svg, x0 + 38.0, y, ps_svg_text_fit(names[i], 11.0, w - 46.0), "start",
                    0.0, names[i]);
    }
}
