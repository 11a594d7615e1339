/*
 * cmd_plot.c - `pedalsim plot`: the paper's figures from optimal tables,
 * as SVG files drawn by svg.h.
 *
 *   pedalsim plot --table FILE|builtin[:MODEL] [--table ...] --out DIR
 *                 [--model ergometer|track] [--config FILE] [--force]
 *
 * Each table is replayed through the simulator (table_replay.h; a file
 * names its model, `builtin:MODEL` is that model's built-in table, plain
 * `builtin` uses --model, default track, and --model without a plain
 * `builtin` cannot act and is refused; at most one table per model, as
 * the per-model figures are named after it) and recorded at every step.
 * Figures written to DIR:
 *   joint_angles.svg         right-leg hip, knee and ankle angles over a
 *                            pedal stroke, averaged over the strokes (mean
 *                            and +- 1 SD band), every table overlaid
 *                            (Jansen & McPhee 2018, fig. 2);
 *   crank_<model>.svg        cadence, crank torque and crank power against
 *                            time (fig. 3 for the ergometer);
 *   joint_torque_<model>.svg net active torque of each joint against time,
 *                            right leg solid and left leg dashed, vertical
 *                            dotted lines where a pedal stroke begins (the
 *                            right crank at top dead centre) (fig. 4 for the
 *                            track bike). Signs as in the paper: hip +
 *                            extension, knee + flexion, ankle +
 *                            plantarflexion.
 * The summary of each replay goes to stdout.
 *
 * Every input (the tables, --config) is read and checked first, so a bad
 * one creates nothing; so is the length of every figure path (at most
 * PATH_MAX, 4096 bytes); then DIR is created if missing, and DIR and every
 * figure path are checked by the rule of out_file.h before any replay: a
 * DIR that cannot be made or is not a folder, a figure that cannot be
 * written (a folder of that name, ...) and a figure that is one of the
 * inputs (same file, also through a link) are refused. A DIR this run
 * created is removed again when the command fails before writing into it.
 *
 * Exit status: 0 written; 1 replay or write failure; 2 bad options, table,
 * --config, DIR or figure path (nothing written).
 */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "cli.h"
#include "config.h"
#include "joint_watch.h"
#include "out_file.h"
#include "param_text.h"
#include "pedalsim/error.h"
#include "plot_data.h"
#include "svg.h"
#include "table_replay.h"

int ps_cmd_plot(int argc, char **argv);

#define MAX_TABLES 4
#define DEG (180.0 / 3.14159265358979323846)
#define N_JOINT ((size_t)PS_N_JOINT)

static const char *const colors[MAX_TABLES] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd"};

static void usage(FILE *f)
{
    fprintf(f,
            "usage: pedalsim plot --table FILE|builtin[:MODEL] [--table ...] --out DIR\n"
            "                     [--model ergometer|track] [--config FILE] [--force]\n"
            "  Replays optimal tables and writes the figures of Jansen & McPhee 2018 as SVG:\n"
            "  DIR/joint_angles.svg, DIR/crank_<model>.svg, DIR/joint_torque_<model>.svg.\n"
            "  --table T      a table file, builtin:MODEL, or builtin (the --model's);\n"
            "                 at most one per model\n"
            "  --model M      model of plain `builtin` tables (default track; refused\n"
            "                 when no --table is a plain builtin)\n"
            "  --config FILE  parameter file (see `pedalsim params`)\n"
            "  --force        replay tables made for other parameters (warning)\n"
            "  The inputs are checked first, then DIR and every figure path (a figure\n"
            "  that is one of the input files is refused): a bad one writes nothing.\n"
            "  Exit status: 0 written; 1 a replay or a figure write failed; 2 bad\n"
            "  options, table, config, DIR or figure path.\n");
}

static int path_in(char *buf, size_t n, const char *dir, const char *name)
{
    if (snprintf(buf, n, "%s/%s", dir, name) >= (int)n) {
        fprintf(stderr, "pedalsim plot: --out: %s/%s: path too long (more than %zu bytes)\n",
                dir, name, n - 1u);
        return -1;
    }
    return 0;
}

/* The legend label of a table file: "MODEL, NAME" with the file's base
 * name cut to at most LABEL_NAME_MAX bytes, never inside a UTF-8
 * sequence. */
#define LABEL_NAME_MAX 60
static void file_label(char *buf, size_t n, ps_model_kind model, const char *path)
{
    const char *slash = strrchr(path, '/');
    const char *base = slash != NULL ? slash + 1 : path;
    size_t len = strlen(base);
    if (len > LABEL_NAME_MAX) {
        len = LABEL_NAME_MAX;
        while (len > 0 && ((unsigned char)base[len] & 0xC0u) == 0x80u) {
            len--; /* base[len] continues a sequence: cut before its start */
        }
    }
    snprintf(buf, n, "%s, %.*s", ps_table_model_name(model), (int)len, base);
}

static int finish(ps_svg *s, const char *path)
{
    if (ps_svg_close(s) != 0) {
        fprintf(stderr, "pedalsim plot: %s\n", s->msg);
        return -1;
    }
    printf("figure: %s\n", path);
    return 0;
}

static void range_of(const double *v, size_t n, size_t stride, double *lo, double *hi)
{
    size_t i;
    for (i = 0; i < n; i++) {
        const double x = v[i * stride];
        if (isfinite(x)) {
            *lo = fmin(*lo, x);
            *hi = fmax(*hi, x);
        }
    }
}

static int fig_joint_angles(const char *dir, ps_plot_data *d, const char *const *labels, int n)
{
    static const char *const names[3] = {"Hip (0 = full extension)", "Knee (0 = full extension)",
                                         "Ankle (+ dorsiflexion, 0 = sole perpendicular)"};
    static const char *const yl[3] = {"hip flexion (deg)", "knee flexion (deg)",
                                      "ankle dorsiflexion (deg)"};
    enum { NB = 72 };
    char path[PS_CLI_PATH_MAX];
    ps_svg s;
    int j, t;
    if (path_in(path, sizeof path, dir, "joint_angles.svg") != 0) {
        return -1;
    }
    if (ps_svg_open(&s, path, 820.0, 880.0) != 0) {
        fprintf(stderr, "pedalsim plot: %s\n", s.msg);
        return -1;
    }
    ps_svg_text(&s, 410.0, 24.0, 16.0, "middle", 0.0,
                "Right-leg joint angles over a pedal stroke (mean of strokes, band +- 1 SD)");
    for (j = 0; j < 3; j++) {
        double ang[NB], mean[NB][MAX_TABLES], sd[NB][MAX_TABLES], lo = HUGE_VAL, hi = -HUGE_VAL;
        ps_plot pl;
        const char *cols[MAX_TABLES];
        int b;
        for (t = 0; t < n; t++) {
            double m[NB], s2[NB];
            ps_plot_stroke_mean(&d[t], j, NB, ang, m, s2);
            for (b = 0; b < NB; b++) {
                mean[b][t] = m[b] * DEG;
                sd[b][t] = s2[b] * DEG;
                if (isfinite(m[b])) {
                    lo = fmin(lo, mean[b][t] - sd[b][t]);
                    hi = fmax(hi, mean[b][t] + sd[b][t]);
                }
            }
            cols[t] = colors[t];
        }
        ps_plot_begin(&pl, &s, 90.0, 60.0 + 275.0 * j, 700.0, 200.0, 0.0, 360.0, 45.0, lo, hi,
                      names[j], "right crank angle (deg, 0 = top dead centre)", yl[j]);
        for (t = 0; t < n; t++) {
            double x[NB], y[NB], ylo[NB], yhi[NB];
            for (b = 0; b < NB; b++) {
                x[b] = ang[b];
                y[b] = mean[b][t];
                ylo[b] = mean[b][t] - sd[b][t];
                yhi[b] = mean[b][t] + sd[b][t];
            }
            ps_plot_band(&pl, x, ylo, yhi, NB, colors[t], 0.18);
            ps_plot_series(&pl, x, y, NB, colors[t], 2.0, NULL);
        }
        ps_plot_legend(&pl, labels, cols, NULL, (size_t)n);
    }
    return finish(&s, path);
}

static int fig_crank(const char *dir, const ps_plot_data *d, const char *label)
{
    static const char *const titles[3] = {"Cadence", "Crank torque (both legs)", "Crank power"};
    static const char *const yl[3] = {"cadence (rpm)", "torque (N m)", "power (W)"};
    const double *ys[3];
    char path[PS_CLI_PATH_MAX], name[64];
    ps_svg s;
    int i;
    ys[0] = d->cadence_rpm;
    ys[1] = d->crank_torque_Nm;
    ys[2] = d->power_W;
    snprintf(name, sizeof name, "crank_%s.svg", ps_table_model_name(d->model));
    if (path_in(path, sizeof path, dir, name) != 0) {
        return -1;
    }
    if (ps_svg_open(&s, path, 820.0, 880.0) != 0) {
        fprintf(stderr, "pedalsim plot: %s\n", s.msg);
        return -1;
    }
    {
        char title[160];
        snprintf(title, sizeof title, "Mechanical output at the crank (%s)", label);
        ps_svg_text(&s, 410.0, 24.0, ps_svg_text_fit(title, 16.0, 800.0), "middle", 0.0, title);
    }
    for (i = 0; i < 3; i++) {
        ps_plot pl;
        double lo = 0.0, hi = 0.0;
        range_of(ys[i], d->n, 1, &lo, &hi);
        ps_plot_begin(&pl, &s, 90.0, 60.0 + 275.0 * i, 700.0, 200.0, 0.0, d->t_s[d->n - 1],
                      0.0, lo, hi, titles[i], "time (s)", yl[i]);
        ps_plot_hline(&pl, 0.0, "#888888", NULL);
        ps_plot_series(&pl, d->t_s, ys[i], d->n, colors[0], 1.5, NULL);
    }
    return finish(&s, path);
}

static int fig_joint_torque(const char *dir, const ps_plot_data *d, const char *label)
{
    static const char *const titles[3] = {"Hip (+ extension)", "Knee (+ flexion)",
                                          "Ankle (+ plantarflexion)"};
    static const double sign[3] = {-1.0, 1.0, -1.0}; /* joint convention -> the paper's */
    static const char *const leg_names[2] = {"right leg", "left leg"};
    static const char *const leg_dash[2] = {NULL, "6,3"};
    const char *leg_cols[2];
    char path[PS_CLI_PATH_MAX], name[64];
    double *y = (double *)malloc(d->n * sizeof(double));
    ps_svg s;
    int j, side;
    size_t k;
    leg_cols[0] = colors[0];
    leg_cols[1] = colors[1];
    snprintf(name, sizeof name, "joint_torque_%s.svg", ps_table_model_name(d->model));
    if (y == NULL) {
        fprintf(stderr, "pedalsim plot: %s: out of memory\n", name);
        return -1;
    }
    if (path_in(path, sizeof path, dir, name) != 0) {
        free(y);
        return -1;
    }
    if (ps_svg_open(&s, path, 820.0, 880.0) != 0) {
        fprintf(stderr, "pedalsim plot: %s\n", s.msg);
        free(y);
        return -1;
    }
    {
        char title[200];
        snprintf(title, sizeof title,
                 "Net active joint torque (%s); dotted: start of a pedal stroke", label);
        ps_svg_text(&s, 410.0, 24.0, ps_svg_text_fit(title, 16.0, 800.0), "middle", 0.0, title);
    }
    for (j = 0; j < 3; j++) {
        ps_plot pl;
        double lo = 0.0, hi = 0.0;
        for (side = 0; side < 2; side++) {
            const size_t c = (size_t)side * 3u + (size_t)j;
            for (k = 0; k < d->n; k++) {
                y[k] = sign[j] * d->active_Nm[k * N_JOINT + c];
            }
            range_of(y, d->n, 1, &lo, &hi);
        }
        ps_plot_begin(&pl, &s, 90.0, 60.0 + 275.0 * j, 700.0, 200.0, 0.0, d->t_s[d->n - 1],
                      0.0, lo, hi, titles[j], "time (s)", "net active torque (N m)");
        ps_plot_hline(&pl, 0.0, "#888888", NULL);
        for (k = 1; k < d->n; k++) { /* right crank through top dead centre */
            const double a = floor(d->crank_rad[k - 1] / 6.283185307179586);
            const double b = floor(d->crank_rad[k] / 6.283185307179586);
            if (b > a) {
                ps_plot_vline(&pl, d->t_s[k], "#555555", "2,3");
            }
        }
        for (side = 0; side < 2; side++) {
            const size_t c = (size_t)side * 3u + (size_t)j;
            for (k = 0; k < d->n; k++) {
                y[k] = sign[j] * d->active_Nm[k * N_JOINT + c];
            }
            ps_plot_series(&pl, d->t_s, y, d->n, leg_cols[side], 1.4, leg_dash[side]);
        }
        ps_plot_legend(&pl, leg_names, leg_cols, leg_dash, 2);
    }
    free(y);
    return finish(&s, path);
}

/* One --table: what it names, its model, its open replay and parameters. */
typedef struct {
    const char *arg;    /* the --table value as given                    */
    const char *spec;   /* the file, or "builtin"                        */
    ps_model_kind model;
    ps_params p;        /* the parameters, the table's foot angles set   */
    ps_replay r;        /* open from open_table until the end            */
    int open;
    char label[96];     /* legend label                                  */
} plot_table;

typedef struct {
    plot_table t[MAX_TABLES];
    int n;
    const char *dir, *config;
    int force, builtin_model, model_given;
    int made_dir;       /* prepare_out created --out (removed again, if
                         * still empty, when the command fails)          */
} plot_opts;

/* Options into o. 0, 1 after --help, or -1 (message printed). */
static int parse_args(int argc, char **argv, plot_opts *o)
{
    int a;
    for (a = 1; a < argc; a++) {
        const char *opt = argv[a];
        if (strcmp(opt, "--help") == 0 || strcmp(opt, "-h") == 0) {
            usage(stdout);
            return 1;
        }
        if (strcmp(opt, "--force") == 0) {
            o->force = 1;
            continue;
        }
        if (strcmp(opt, "--table") != 0 && strcmp(opt, "--out") != 0 &&
            strcmp(opt, "--model") != 0 && strcmp(opt, "--config") != 0) {
            fprintf(stderr, "pedalsim plot: unknown option '%s'\n", opt);
            usage(stderr);
            return -1;
        }
        if (ps_cli_value("pedalsim plot", opt, a + 1 < argc ? argv[a + 1] : NULL) != 0) {
            return -1;
        }
        a++;
        if (strcmp(opt, "--table") == 0) {
            if (o->n == MAX_TABLES) {
                fprintf(stderr, "pedalsim plot: at most %d tables\n", MAX_TABLES);
                return -1;
            }
            o->t[o->n++].arg = argv[a];
        } else if (strcmp(opt, "--out") == 0) {
            o->dir = argv[a];
        } else if (strcmp(opt, "--config") == 0) {
            o->config = argv[a];
        } else {
            o->model_given = 1;
            o->builtin_model = ps_model_kind_from_name(argv[a]);
            if (o->builtin_model < 0) {
                fprintf(stderr, "pedalsim plot: --model: unknown model '%s'\n", argv[a]);
                return -1;
            }
        }
    }
    if (o->n == 0 || o->dir == NULL) {
        fprintf(stderr, "pedalsim plot: --table and --out are required\n");
        usage(stderr);
        return -1;
    }
    if (o->model_given) {
        /* an option that cannot act is refused, not ignored */
        int i, plain = 0;
        for (i = 0; i < o->n; i++) {
            plain |= strcmp(o->t[i].arg, "builtin") == 0;
        }
        if (!plain) {
            fprintf(stderr, "pedalsim plot: --model only applies to a plain --table builtin "
                            "(a table file names its model, builtin:MODEL names it)\n");
            return -1;
        }
    }
    return 0;
}

/* The model and spec of table i, refusing a second table of a model; a
 * file is read here, once, into *tf (*loaded = 1; a pipe or FIFO cannot be
 * read twice), for open_table to take over. 0 or -1 (message printed,
 * nothing left loaded). */
static int table_model(plot_opts *o, int i, ps_table_file *tf, int *loaded)
{
    plot_table *t = &o->t[i];
    char msg[PS_CLI_MSG_MAX];
    int j;
    *loaded = 0;
    t->model = (ps_model_kind)o->builtin_model;
    t->spec = t->arg;
    if (strncmp(t->arg, "builtin:", 8) == 0) {
        const int m = ps_model_kind_from_name(t->arg + 8);
        if (m < 0) {
            fprintf(stderr, "pedalsim plot: --table %s: unknown model\n", t->arg);
            return -1;
        }
        t->model = (ps_model_kind)m;
        t->spec = "builtin";
    } else if (strcmp(t->arg, "builtin") != 0) {
        if (ps_table_file_load(t->arg, tf, msg, sizeof msg) != PS_OK) {
            fprintf(stderr, "pedalsim plot: %s\n", msg);
            return -1;
        }
        *loaded = 1;
        t->model = tf->model;
    }
    for (j = 0; j < i; j++) {
        if (o->t[j].model == t->model) { /* the per-model figures are named after it */
            fprintf(stderr, "pedalsim plot: --table %s: a second %s table (its figures "
                            "would overwrite the first's); one table per model\n",
                    t->arg, ps_table_model_name(t->model));
            if (*loaded) {
                ps_table_file_free(tf);
                *loaded = 0;
            }
            return -1;
        }
    }
    return 0;
}

/* Opens the replay of table i on base (the defaults and --config), with
 * its warnings. 0 or -1 (message printed). */
static int open_table(plot_opts *o, int i, const ps_params *base)
{
    plot_table *t = &o->t[i];
    char msg[PS_CLI_MSG_MAX];
    ps_table_file tf;
    int warned, loaded, rc;
    if (table_model(o, i, &tf, &loaded) != 0) {
        return -1;
    }
    t->p = *base;
    (void)ps_params_warn_other_models(stderr, "pedalsim plot", base, t->model);
    rc = loaded ? ps_replay_open_file(&t->r, &tf, t->spec, t->model, &t->p, o->force, &warned,
                                      msg, sizeof msg)
                : ps_replay_open(&t->r, t->spec, t->model, &t->p, o->force, &warned, msg,
                                 sizeof msg);
    if (rc != PS_OK) {
        fprintf(stderr, "pedalsim plot: %s\n", msg);
        return -1;
    }
    t->open = 1;
    if (warned) {
        fprintf(stderr, "pedalsim plot: warning: %s\n", msg);
    }
    if (t->r.note[0] != '\0') {
        fprintf(stderr, "pedalsim plot: warning: %s\n", t->r.note);
    }
    if (strcmp(t->spec, "builtin") == 0) {
        snprintf(t->label, sizeof t->label, "%s, built-in table", ps_table_model_name(t->model));
    } else {
        file_label(t->label, sizeof t->label, t->model, t->arg);
    }
    return 0;
}

/* A figure path must not be one of the inputs (a table file, --config)
 * and must be writable. 0 or -1 (message printed). */
static int check_figure(const plot_opts *o, const char *path)
{
    char msg[PS_CLI_MSG_MAX];
    int i;
    for (i = 0; i < o->n; i++) {
        if (strcmp(o->t[i].spec, "builtin") != 0 && ps_out_same_file(path, o->t[i].arg)) {
            fprintf(stderr, "pedalsim plot: --out: the figure %s is the input table %s (the "
                            "same file): refusing to overwrite an input\n",
                    path, o->t[i].arg);
            return -1;
        }
    }
    if (o->config != NULL && ps_out_same_file(path, o->config)) {
        fprintf(stderr, "pedalsim plot: --out: the figure %s is the --config file %s (the same "
                        "file): refusing to overwrite an input\n",
                path, o->config);
        return -1;
    }
    if (ps_out_check(path, msg, sizeof msg) != 0) {
        fprintf(stderr, "pedalsim plot: --out: %s\n", msg);
        return -1;
    }
    return 0;
}

/* The path of figure f of DIR (0: joint_angles.svg; 1 + 2 i: table i's
 * crank figure, 2 + 2 i: its joint torques) into buf. 0, or -1 when it
 * does not fit (message printed). */
static int figure_path(const plot_opts *o, int f, char *buf, size_t n)
{
    char name[64];
    if (f == 0) {
        return path_in(buf, n, o->dir, "joint_angles.svg");
    }
    snprintf(name, sizeof name, "%s_%s.svg", f % 2 == 1 ? "crank" : "joint_torque",
             ps_table_model_name(o->t[(f - 1) / 2].model));
    return path_in(buf, n, o->dir, name);
}

/* Creates DIR if missing and checks every figure it will hold, before any
 * replay (a figure path too long is refused before DIR is made). 0 or -1
 * (message printed). */
static int prepare_out(plot_opts *o)
{
    struct stat st;
    char path[PS_CLI_PATH_MAX];
    int f;
    if (o->dir[0] == '\0') {
        fprintf(stderr, "pedalsim plot: --out: empty folder path\n");
        return -1;
    }
    for (f = 0; f < 1 + 2 * o->n; f++) {
        if (figure_path(o, f, path, sizeof path) != 0) {
            return -1;
        }
    }
    if (mkdir(o->dir, 0777) == 0) {
        o->made_dir = 1;
    } else if (errno != EEXIST) {
        fprintf(stderr, "pedalsim plot: --out: %s: %s\n", o->dir, strerror(errno));
        return -1;
    }
    if (stat(o->dir, &st) != 0 || !S_ISDIR(st.st_mode)) {
        fprintf(stderr, "pedalsim plot: --out: %s: not a folder\n", o->dir);
        return -1;
    }
    for (f = 0; f < 1 + 2 * o->n; f++) {
        if (figure_path(o, f, path, sizeof path) != 0 || check_figure(o, path) != 0) {
            return -1;
        }
    }
    return 0;
}

/* Replays table i into d and prints its summary. 0 or -1 (message
 * printed). */
static int record_table(plot_table *t, ps_plot_data *d)
{
    char msg[PS_CLI_MSG_MAX];
    ps_plot_revs rv;
    if (ps_plot_record(d, &t->r, &t->p, t->model, msg, sizeof msg) != 0) {
        fprintf(stderr, "pedalsim plot: %s: %s\n", t->arg, msg);
        return -1;
    }
    printf("table %s (%s): distance %.6f m (table: %.6f m, %s), cadence at the end %.2f rpm, "
           "peak power %.1f W, peak torque %.1f N m\n",
           t->arg, ps_table_model_name(t->model), d->distance_end_m, d->table_distance_m,
           d->table_distance_exact ? "distance reproduced exactly" : "distance DIFFERS",
           d->cadence_end_rpm,
           d->peak_power_W, d->peak_torque_Nm);
    if (d->table_diff_col >= 0) {
        /* a file table whose recorded trajectory is not the replay's: the
         * figures show the replay */
        printf("  trajectory NOT reproduced: %s %zu, t = %.6f s: %s is %.17g in the table, "
               "%.17g in the replay (the figures show the replay)\n",
               d->table_diff_row + 1u == d->n ? "the end state, after row" : "row",
               d->table_diff_row, (double)d->table_diff_row * d->dt_s,
               ps_table_column_name(d->table_diff_col), d->table_diff_want, d->table_diff_got);
    }
    {
        /* the joints against the model's human range, as sim reports them */
        ps_joint_watch jw;
        ps_outputs o;
        size_t k;
        int j;
        memset(&o, 0, sizeof o);
        ps_joint_watch_init(&jw);
        for (k = 0; k < d->n; k++) {
            o.t_s = d->t_s[k];
            for (j = 0; j < PS_N_JOINT; j++) {
                o.joint_angle_rad[j] = d->joint_rad[k * (size_t)PS_N_JOINT + (size_t)j];
            }
            ps_joint_watch_add(&jw, &o);
        }
        ps_joint_watch_text(&jw, msg, sizeof msg);
        printf("  joint range: %s\n", msg);
    }
    ps_plot_revolutions(d, &rv);
    if (rv.n_rev > 0 && rv.falling) {
        printf("  per revolution (%d complete): best mean power %.1f W at %.1f rpm; "
               "torque-cadence fit T0 %.1f N m, slope %.3f N m/rpm, C0 %.1f rpm "
               "(r^2 %.3f) -> Pmax %.1f W at %.1f rpm\n",
               rv.n_rev, rv.best_rev_power_W, rv.best_rev_cadence_rpm, rv.t0_Nm,
               rv.slope_Nm_rpm, rv.c0_rpm, rv.r2, rv.pmax_W, rv.copt_rpm);
    } else if (rv.n_rev > 0) {
        printf("  per revolution (%d complete): best mean power %.1f W at %.1f rpm; "
               "torque-cadence fit T0 %.1f N m, slope %.3f N m/rpm (r^2 %.3f): the torque "
               "does not fall with cadence, no C0 or Pmax\n",
               rv.n_rev, rv.best_rev_power_W, rv.best_rev_cadence_rpm, rv.t0_Nm,
               rv.slope_Nm_rpm, rv.r2);
    }
    return 0;
}

int ps_cmd_plot(int argc, char **argv)
{
    static plot_opts o; /* the replays are several kB each */
    ps_plot_data data[MAX_TABLES];
    const char *label_ptr[MAX_TABLES];
    ps_params base;
    char msg[PS_CLI_MSG_MAX];
    int i, rc = PS_EXIT_OK, recorded = 0;
    memset(&o, 0, sizeof o);
    o.builtin_model = PS_MODEL_TRACK;
    i = parse_args(argc, argv, &o);
    if (i != 0) {
        return i > 0 ? PS_EXIT_OK : PS_EXIT_USAGE;
    }
    /* every input is read and checked before anything is created */
    ps_params_default(&base);
    if (o.config != NULL && ps_config_load(o.config, &base, msg, sizeof msg) != 0) {
        fprintf(stderr, "pedalsim plot: %s\n", msg);
        return PS_EXIT_USAGE;
    }
    for (i = 0; i < o.n && rc == PS_EXIT_OK; i++) {
        if (open_table(&o, i, &base) != 0) {
            rc = PS_EXIT_USAGE;
        }
    }
    if (rc == PS_EXIT_OK && prepare_out(&o) != 0) {
        rc = PS_EXIT_USAGE;
    }
    memset(data, 0, sizeof data);
    for (i = 0; i < o.n && rc == PS_EXIT_OK; i++) {
        if (record_table(&o.t[i], &data[i]) != 0) {
            rc = PS_EXIT_FAIL;
        } else {
            recorded++;
        }
        label_ptr[i] = o.t[i].label;
    }
    if (rc == PS_EXIT_OK) {
        if (fig_joint_angles(o.dir, data, label_ptr, o.n) != 0) {
            rc = PS_EXIT_FAIL;
        }
        for (i = 0; i < o.n && rc == PS_EXIT_OK; i++) {
            if (fig_crank(o.dir, &data[i], label_ptr[i]) != 0 ||
                fig_joint_torque(o.dir, &data[i], label_ptr[i]) != 0) {
                rc = PS_EXIT_FAIL;
            }
        }
    }
    for (i = 0; i < recorded; i++) {
        ps_plot_data_free(&data[i]);
    }
    for (i = 0; i < o.n; i++) {
        if (o.t[i].open) {
            ps_replay_close(&o.t[i].r);
        }
    }
    if (rc != PS_EXIT_OK && o.made_dir) {
        (void)rmdir(o.dir); /* the folder this run made, if nothing was written to it */
    }
    return rc;
}
