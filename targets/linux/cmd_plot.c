/*
 * cmd_plot.c - `pedalsim plot`: the paper's figures from optimal tables,
 * as SVG files drawn by svg.h.
 *
 *   pedalsim plot --table FILE|builtin[:MODEL] [--table ...] --out DIR
 *                 [--model ergometer|track] [--config FILE] [--force]
 *
 * Each table is replayed through the simulator (table_replay.h; a file
 * names its model, `builtin:MODEL` is that model's built-in table, plain
 * `builtin` uses --model, default track; at most one table per model, as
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
 * DIR is created if missing; one that cannot be made, is not a folder or
 * cannot be written is refused before any replay.
 *
 * Exit status: 0 written; 1 replay or write failure; 2 bad options (DIR
 * among them) or table.
 */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "cli.h"
#include "config.h"
#include "out_file.h"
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
            "  --model M      model of plain `builtin` tables (default track)\n"
            "  --config FILE  parameter file (see `pedalsim params`)\n"
            "  --force        replay tables made for other parameters (warning)\n");
}

static int path_in(char *buf, size_t n, const char *dir, const char *name)
{
    if (snprintf(buf, n, "%s/%s", dir, name) >= (int)n) {
        fprintf(stderr, "pedalsim plot: path too long: %s/%s\n", dir, name);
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
    char path[1024];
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
    char path[1024], name[64];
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
        ps_svg_text(&s, 410.0, 24.0, 16.0, "middle", 0.0, title);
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
    char path[1024], name[64];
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
        ps_svg_text(&s, 410.0, 24.0, 16.0, "middle", 0.0, title);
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

int ps_cmd_plot(int argc, char **argv)
{
    const char *tables[MAX_TABLES], *dir = NULL, *config = NULL;
    char labels[MAX_TABLES][96];
    const char *label_ptr[MAX_TABLES];
    ps_plot_data data[MAX_TABLES];
    ps_model_kind models[MAX_TABLES];
    int n = 0, a, i, force = 0, builtin_model = PS_MODEL_TRACK, rc = PS_EXIT_OK, recorded = 0;
    char msg[1024];
    for (a = 1; a < argc; a++) {
        const char *opt = argv[a];
        if (strcmp(opt, "--help") == 0 || strcmp(opt, "-h") == 0) {
            usage(stdout);
            return PS_EXIT_OK;
        }
        if (strcmp(opt, "--force") == 0) {
            force = 1;
            continue;
        }
        if (strcmp(opt, "--table") != 0 && strcmp(opt, "--out") != 0 &&
            strcmp(opt, "--model") != 0 && strcmp(opt, "--config") != 0) {
            fprintf(stderr, "pedalsim plot: unknown option '%s'\n", opt);
            usage(stderr);
            return PS_EXIT_USAGE;
        }
        if (a + 1 >= argc) {
            fprintf(stderr, "pedalsim plot: option %s needs a value\n", opt);
            return PS_EXIT_USAGE;
        }
        a++;
        if (strcmp(opt, "--table") == 0) {
            if (n == MAX_TABLES) {
                fprintf(stderr, "pedalsim plot: at most %d tables\n", MAX_TABLES);
                return PS_EXIT_USAGE;
            }
            tables[n++] = argv[a];
        } else if (strcmp(opt, "--out") == 0) {
            dir = argv[a];
        } else if (strcmp(opt, "--config") == 0) {
            config = argv[a];
        } else {
            builtin_model = ps_model_kind_from_name(argv[a]);
            if (builtin_model < 0) {
                fprintf(stderr, "pedalsim plot: --model: unknown model '%s'\n", argv[a]);
                return PS_EXIT_USAGE;
            }
        }
    }
    if (n == 0 || dir == NULL) {
        fprintf(stderr, "pedalsim plot: --table and --out are required\n");
        usage(stderr);
        return PS_EXIT_USAGE;
    }
    if (mkdir(dir, 0777) != 0 && errno != EEXIST) {
        fprintf(stderr, "pedalsim plot: --out: %s: %s\n", dir, strerror(errno));
        return PS_EXIT_USAGE;
    }
    {
        /* the figures must be writable before the replays, not after */
        struct stat st;
        char probe[1024];
        if (stat(dir, &st) != 0 || !S_ISDIR(st.st_mode)) {
            fprintf(stderr, "pedalsim plot: --out: %s: not a folder\n", dir);
            return PS_EXIT_USAGE;
        }
        if (path_in(probe, sizeof probe, dir, "joint_angles.svg") != 0) {
            return PS_EXIT_USAGE;
        }
        if (ps_out_check(probe, msg, sizeof msg) != 0) {
            fprintf(stderr, "pedalsim plot: --out: %s\n", msg);
            return PS_EXIT_USAGE;
        }
    }
    memset(data, 0, sizeof data);
    for (i = 0; i < n && rc == PS_EXIT_OK; i++) {
        ps_params p;
        ps_replay r;
        ps_model_kind model = (ps_model_kind)builtin_model;
        const char *spec = tables[i];
        int warned;
        ps_params_default(&p);
        if (config != NULL && ps_config_load(config, &p, msg, sizeof msg) != 0) {
            fprintf(stderr, "pedalsim plot: %s\n", msg);
            rc = PS_EXIT_USAGE;
            break;
        }
        if (strncmp(spec, "builtin:", 8) == 0) {
            const int m = ps_model_kind_from_name(spec + 8);
            if (m < 0) {
                fprintf(stderr, "pedalsim plot: --table %s: unknown model\n", spec);
                rc = PS_EXIT_USAGE;
                break;
            }
            model = (ps_model_kind)m;
            spec = "builtin";
        } else if (strcmp(spec, "builtin") != 0) {
            /* a file names its model: open it once for that */
            ps_table_file tf;
            if (ps_table_file_load(tables[i], &tf, msg, sizeof msg) != PS_OK) {
                fprintf(stderr, "pedalsim plot: %s\n", msg);
                rc = PS_EXIT_USAGE;
                break;
            }
            model = tf.model;
            ps_table_file_free(&tf);
        }
        {
            /* the per-model figures are named after the model */
            int j, dup = 0;
            for (j = 0; j < i; j++) {
                dup = dup || models[j] == model;
            }
            if (dup) {
                fprintf(stderr, "pedalsim plot: --table %s: a second %s table (its figures "
                                "would overwrite the first's); one table per model\n",
                        tables[i], ps_table_model_name(model));
                rc = PS_EXIT_USAGE;
                break;
            }
            models[i] = model;
        }
        if (ps_replay_open(&r, spec, model, &p, force, &warned, msg, sizeof msg) != PS_OK) {
            fprintf(stderr, "pedalsim plot: %s\n", msg);
            rc = PS_EXIT_USAGE;
            break;
        }
        if (warned) {
            fprintf(stderr, "pedalsim plot: warning: %s\n", msg);
        }
        if (r.note[0] != '\0') {
            fprintf(stderr, "pedalsim plot: warning: %s\n", r.note);
        }
        if (ps_plot_record(&data[i], &r, &p, model, msg, sizeof msg) != 0) {
            fprintf(stderr, "pedalsim plot: %s: %s\n", tables[i], msg);
            ps_replay_close(&r);
            rc = PS_EXIT_FAIL;
            break;
        }
        ps_replay_close(&r);
        recorded++;
        if (strcmp(spec, "builtin") == 0) {
            snprintf(labels[i], sizeof labels[i], "%s, built-in table",
                     ps_table_model_name(model));
        } else {
            file_label(labels[i], sizeof labels[i], model, tables[i]);
        }
        label_ptr[i] = labels[i];
        printf("table %s (%s): distance %.6f m (table: %.6f m, %s), cadence at the end %.2f rpm, "
               "peak power %.1f W, peak torque %.1f N m\n",
               tables[i], ps_table_model_name(model), data[i].distance_end_m,
               data[i].table_distance_m,
               data[i].table_distance_exact ? "reproduced exactly" : "DIFFERS",
               data[i].cadence_end_rpm, data[i].peak_power_W, data[i].peak_torque_Nm);
        {
            ps_plot_revs rv;
            ps_plot_revolutions(&data[i], &rv);
            if (rv.n_rev > 0) {
                printf("  per revolution (%d complete): best mean power %.1f W at %.1f rpm; "
                       "torque-cadence fit T0 %.1f N m, slope %.3f N m/rpm, C0 %.1f rpm "
                       "(r^2 %.3f) -> Pmax %.1f W at %.1f rpm\n",
                       rv.n_rev, rv.best_rev_power_W, rv.best_rev_cadence_rpm, rv.t0_Nm,
                       rv.slope_Nm_rpm, rv.c0_rpm, rv.r2, rv.pmax_W, rv.copt_rpm);
            }
        }
    }
    if (rc == PS_EXIT_OK) {
        if (fig_joint_angles(dir, data, label_ptr, n) != 0) {
            rc = PS_EXIT_FAIL;
        }
        for (i = 0; i < n && rc == PS_EXIT_OK; i++) {
            if (fig_crank(dir, &data[i], label_ptr[i]) != 0 ||
                fig_joint_torque(dir, &data[i], label_ptr[i]) != 0) {
                rc = PS_EXIT_FAIL;
            }
        }
    }
    for (i = 0; i < recorded; i++) {
        ps_plot_data_free(&data[i]);
    }
    return rc;
}
