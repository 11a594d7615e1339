/*
 * svg.h - a small SVG writer with line-plot axes, for the figures of
 * `pedalsim plot` (targets/linux).
 *
 * Drawing (ps_svg_*): a document of a given size in user units (pixels),
 * lines, polylines, rectangles, filled polygons and text, written straight
 * to the file; text is XML-escaped (& < > " ' as entities; a control
 * character or a byte that is not valid UTF-8, as a file name may hold,
 * becomes U+FFFD), numbers are written with 2 decimals, so the output is
 * well-formed SVG 1.1 (UTF-8) that any browser or rsvg renders.
 *
 * Plotting (ps_plot_*): a panel maps data coordinates (x, y) into a
 * rectangle of the page, draws its frame, "nice" ticks (1, 2, 5 x 10^k),
 * grid lines, tick labels, axis labels with units and a title; series are
 * polylines clipped to the panel's data range, and a legend lists series
 * names with their colours and dash patterns.
 *
 * Files: written by the rule of out_file.h (a new or regular file through a
 * temporary file renamed by ps_svg_close, so a failed figure leaves the old
 * one; a link is followed; a device or FIFO is written directly).
 * Errors: the file's write errors are collected and reported by
 * ps_svg_close (0 ok, -1 error, with msg "path: write error: REASON",
 * the reason of the first failed write). Not thread-safe
 * per document.
 */
#ifndef PS_SVG_H
#define PS_SVG_H

#include <stddef.h>
#include <stdio.h>

#include "out_file.h"

typedef struct {
    FILE *f;
    ps_out out;
    double width, height;
    int error;       /* a write failed                          */
    int error_errno; /* errno of the first failed write (or 0)  */
    /* "path: what" after a failed open or close, whole with a path of up
     * to PATH_MAX (4096) bytes */
    char msg[4096 + 320];
} ps_svg;

/* Opens path and writes the SVG header. 0, or -1 (reason in s->msg). */
int ps_svg_open(ps_svg *s, const char *path, double width, double height);

/* Writes the end tag, closes and puts the file in place; 0, or -1 if any
 * write failed (reason in s->msg; the target is then untouched). */
int ps_svg_close(ps_svg *s);

/* dash: NULL for solid, else an SVG dash array such as "4,3". */
void ps_svg_line(ps_svg *s, double x1, double y1, double x2, double y2, const char *color,
                 double width, const char *dash);
void ps_svg_polyline(ps_svg *s, const double *x, const double *y, size_t n, const char *color,
                     double width, const char *dash);
void ps_svg_polygon(ps_svg *s, const double *x, const double *y, size_t n, const char *fill,
                    double opacity);
void ps_svg_rect(ps_svg *s, double x, double y, double w, double h, const char *stroke,
                 const char *fill);
/* anchor: "start", "middle" or "end"; rotate_deg about (x, y). */
/* The font size, at most `size`, at which text fits `width` px: its
 * characters (UTF-8 code points) estimated at 0.6 em each, a sans-serif
 * font's widest usual average (digits and lower case are 0.5-0.56 em). */
double ps_svg_text_fit(const char *text, double size, double width);
/* Width (px) of text at font size `size`, by the same estimate. */
double ps_svg_text_width(const char *text, double size);

void ps_svg_text(ps_svg *s, double x, double y, double size, const char *anchor,
                 double rotate_deg, const char *text);

/* A plot panel. */
typedef struct {
    ps_svg *svg;
    double px, py, pw, ph;        /* the panel's rectangle on the page      */
    double xmin, xmax, ymin, ymax;/* its data range                         */
    double xstep, ystep;          /* tick spacing                           */
} ps_plot;

/* "Nice" axis range covering [lo, hi] with about n ticks: *step is 1, 2 or
 * 5 x 10^k, *nlo / *nhi multiples of it. lo == hi gets a unit-wide range;
 * a non-finite bound (no data: lo = +inf, hi = -inf) or a span beyond the
 * doubles gets [0, 1]. */
void ps_plot_nice(double lo, double hi, int n, double *nlo, double *nhi, double *step);

/* Sets up a panel at (px, py, pw, ph) for data [xmin, xmax] x [ymin, ymax]
 * (made nice, unless the x range is given exactly with xstep > 0), draws
 * its grid, frame, ticks (at most 1000 per axis, none for an unusable
 * range), labels and title. */
void ps_plot_begin(ps_plot *pl, ps_svg *s, double px, double py, double pw, double ph,
                   double xmin, double xmax, double xstep, double ymin, double ymax,
                   const char *title, const char *xlabel, const char *ylabel);

/* Page coordinates of a data point. */
double ps_plot_x(const ps_plot *pl, double x);
double ps_plot_y(const ps_plot *pl, double y);

/* A series (points outside the y range are clamped to the frame). */
void ps_plot_series(const ps_plot *pl, const double *x, const double *y, size_t n,
                    const char *color, double width, const char *dash);

/* A band between lo[i] and hi[i] (e.g. +- one standard deviation), the
 * first 512 points at most. A point with a non-finite x, lo or hi (a bin
 * with no data) leaves a gap: the band is drawn as one polygon per run of
 * finite points (a run of one point draws nothing). */
void ps_plot_band(const ps_plot *pl, const double *x, const double *lo, const double *hi,
                  size_t n, const char *fill, double opacity);

/* A vertical marker line across the panel at data x. */
void ps_plot_vline(const ps_plot *pl, double x, const char *color, const char *dash);

/* A horizontal line at data y (e.g. zero). */
void ps_plot_hline(const ps_plot *pl, double y, const char *color, const char *dash);

/* Legend in the panel's top-right corner. */
void ps_plot_legend(const ps_plot *pl, const char *const *names, const char *const *colors,
                    const char *const *dashes, size_t n);

#endif /* PS_SVG_H */
