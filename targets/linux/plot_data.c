/*
 * plot_data.c - replay, recording and stroke averages for the figures
 * (contract in plot_data.h).
 */
#include "plot_data.h"

#include <inttypes.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "pedalsim/error.h"

#define TWO_PI 6.28318530717958647692
/* the joint count as a size (the macro multiplies ints) */
#define N_JOINT ((size_t)PS_N_JOINT)

void ps_plot_data_free(ps_plot_data *d)
{
    free(d->t_s);
    free(d->crank_rad);
    free(d->cadence_rpm);
    free(d->crank_torque_Nm);
    free(d->power_W);
    free(d->distance_m);
    free(d->joint_rad);
    free(d->active_Nm);
    memset(d, 0, sizeof *d);
}

static void put(ps_plot_data *d, size_t k, const ps_outputs *o)
{
    size_t j;
    d->t_s[k] = o->t_s;
    d->crank_rad[k] = o->crank_angle_rad;
    d->cadence_rpm[k] = o->cadence_rpm;
    d->crank_torque_Nm[k] = o->crank_torque_total_Nm;
    d->power_W[k] = o->crank_power_W;
    d->distance_m[k] = o->distance_m;
    for (j = 0; j < N_JOINT; j++) {
        d->joint_rad[k * N_JOINT + j] = o->joint_angle_rad[j];
        d->active_Nm[k * N_JOINT + j] = o->active_torque_Nm[j];
    }
}

int ps_plot_record(ps_plot_data *d, ps_replay *r, const ps_params *p, ps_model_kind model,
                   char *msg, size_t msg_size)
{
    static ps_sim sim; /* several kB: not on the stack (one replay at a time) */
    ps_inputs in;
    ps_outputs o;
    const size_t steps = r->table.n_steps, n = steps + 1u;
    size_t k;
    int rc;
    memset(d, 0, sizeof *d);
    d->model = model;
    d->n = n;
    d->dt_s = r->table.dt_s;
    d->t_s = (double *)calloc(n, sizeof(double));
    d->crank_rad = (double *)calloc(n, sizeof(double));
    d->cadence_rpm = (double *)calloc(n, sizeof(double));
    d->crank_torque_Nm = (double *)calloc(n, sizeof(double));
    d->power_W = (double *)calloc(n, sizeof(double));
    d->distance_m = (double *)calloc(n, sizeof(double));
    d->joint_rad = (double *)calloc(n * N_JOINT, sizeof(double));
    d->active_Nm = (double *)calloc(n * N_JOINT, sizeof(double));
    if (d->t_s == NULL || d->crank_rad == NULL || d->cadence_rpm == NULL ||
        d->crank_torque_Nm == NULL || d->power_W == NULL || d->distance_m == NULL ||
        d->joint_rad == NULL || d->active_Nm == NULL) {
        snprintf(msg, msg_size, "out of memory");
        ps_plot_data_free(d);
        return -1;
    }
    rc = ps_sim_init(&sim, p, model, r->table.dt_s, r->table.rk_method);
    if (rc != PS_OK) {
        snprintf(msg, msg_size, "cannot set up the %s model: %s", ps_table_model_name(model),
                 ps_strerror(rc));
        ps_plot_data_free(d);
        return -1;
    }
    memset(&in, 0, sizeof in);
    o = *ps_sim_outputs(&sim);
    put(d, 0, &o);
    d->table_diff_col = -1;
    for (k = 0; k <= steps; k++) {
        if (d->table_diff_col < 0) {
            d->table_diff_col = ps_replay_row_differs(r, (uint32_t)k, &o, &d->table_diff_want,
                                                      &d->table_diff_got);
            d->table_diff_row = k;
        }
        if (k == steps) {
            break;
        }
        rc = ps_replay_u(r, &o, in.u);
        if (rc == PS_OK) {
            rc = ps_sim_step(&sim, &in, &o);
        }
        if (rc != PS_OK) {
            snprintf(msg, msg_size, "the replay stopped at step %zu: %s", k + 1u,
                     ps_strerror(rc));
            ps_plot_data_free(d);
            return -1;
        }
        put(d, k + 1u, &o);
    }
    d->distance_end_m = o.distance_m;
    d->cadence_end_rpm = o.cadence_rpm;
    d->table_distance_m = r->table.distance_m;
    d->table_distance_exact = o.distance_m == r->table.distance_m;
    /* the maxima over the rows, the initial state's included */
    d->peak_power_W = d->power_W[0];
    d->peak_torque_Nm = d->crank_torque_Nm[0];
    for (k = 0; k < n; k++) {
        d->peak_power_W = fmax(d->peak_power_W, d->power_W[k]);
        d->peak_torque_Nm = fmax(d->peak_torque_Nm, d->crank_torque_Nm[k]);
    }
    return 0;
}

/* The stroke (right-crank revolution from top dead centre) of sample k. */
static long stroke_of(const ps_plot_data *d, size_t k)
{
    return (long)floor(d->crank_rad[k] / TWO_PI);
}

/* 1 when the stroke of samples [k0, k1) is complete: entered from the
 * neighbouring stroke before it and left to the one after it (forward, or
 * both the other way round), so its samples cover the whole revolution. */
static int stroke_complete(const ps_plot_data *d, size_t k0, size_t k1)
{
    long s, before, after;
    if (k0 == 0 || k1 >= d->n) {
        return 0;
    }
    s = stroke_of(d, k0);
    before = stroke_of(d, k0 - 1);
    after = stroke_of(d, k1);
    return (before == s - 1 && after == s + 1) || (before == s + 1 && after == s - 1);
}

void ps_plot_stroke_mean(const ps_plot_data *d, int j, size_t n_bins, double *angle_deg,
                         double *mean, double *sd)
{
    /* per-stroke sums are accumulated stroke by stroke: strokes are
     * consecutive in time, so one running stroke is enough */
    double *sum = (double *)calloc(n_bins, sizeof(double));
    double *cnt = (double *)calloc(n_bins, sizeof(double));
    double *m1 = (double *)calloc(n_bins, sizeof(double));
    double *m2 = (double *)calloc(n_bins, sizeof(double));
    double *ns = (double *)calloc(n_bins, sizeof(double));
    size_t k, k0, b, n_complete = 0;
    int all;
    if (sum == NULL || cnt == NULL || m1 == NULL || m2 == NULL || ns == NULL) {
        for (b = 0; b < n_bins; b++) {
            angle_deg[b] = (double)b;
            mean[b] = NAN;
            sd[b] = NAN;
        }
        goto done;
    }
    for (k0 = 0; k0 < d->n; k0 = k) { /* how many complete strokes */
        for (k = k0 + 1; k < d->n && stroke_of(d, k) == stroke_of(d, k0); k++) {
        }
        n_complete += (size_t)stroke_complete(d, k0, k);
    }
    all = n_complete == 0; /* no complete stroke: the partial ones */
    for (k0 = 0; k0 < d->n; k0 = k) {
        for (k = k0; k < d->n && stroke_of(d, k) == stroke_of(d, k0); k++) {
            const double a = d->crank_rad[k] - TWO_PI * floor(d->crank_rad[k] / TWO_PI);
            b = (size_t)(a / TWO_PI * (double)n_bins);
            if (b >= n_bins) {
                b = n_bins - 1u;
            }
            sum[b] += d->joint_rad[k * N_JOINT + (size_t)j];
            cnt[b] += 1.0;
        }
        for (b = 0; b < n_bins; b++) { /* close the stroke */
            if (cnt[b] > 0.0 && (all || stroke_complete(d, k0, k))) {
                const double m = sum[b] / cnt[b];
                m1[b] += m;
                m2[b] += m * m;
                ns[b] += 1.0;
            }
            sum[b] = 0.0;
            cnt[b] = 0.0;
        }
    }
    for (b = 0; b < n_bins; b++) {
        angle_deg[b] = ((double)b + 0.5) * 360.0 / (double)n_bins;
        if (ns[b] > 0.0) {
            const double m = m1[b] / ns[b];
            const double v = m2[b] / ns[b] - m * m;
            mean[b] = m;
            sd[b] = v > 0.0 ? sqrt(v) : 0.0;
        } else {
            mean[b] = NAN;
            sd[b] = NAN;
        }
    }
done:
    free(sum);
    free(cnt);
    free(m1);
    free(m2);
    free(ns);
}

void ps_plot_revolutions(const ps_plot_data *d, ps_plot_revs *out)
{
    double sx = 0.0, sy = 0.0, sxx = 0.0, sxy = 0.0, syy = 0.0;
    size_t k, start = 0;
    int have_start = 0;
    memset(out, 0, sizeof *out);
    for (k = 1; k < d->n; k++) {
        const double a = floor(d->crank_rad[k - 1] / TWO_PI), b = floor(d->crank_rad[k] / TWO_PI);
        if (b > a) { /* top dead centre passed between k - 1 and k */
            if (have_start && k > start + 1u) {
                double c = 0.0, t = 0.0, p = 0.0;
                size_t i, m = k - start;
                for (i = start; i < k; i++) {
                    c += d->cadence_rpm[i];
                    t += d->crank_torque_Nm[i];
                    p += d->power_W[i];
                }
                c /= (double)m;
                t /= (double)m;
                p /= (double)m;
                if (p > out->best_rev_power_W) {
                    out->best_rev_power_W = p;
                    out->best_rev_cadence_rpm = c;
                }
                sx += c;
                sy += t;
                sxx += c * c;
                sxy += c * t;
                syy += t * t;
                out->n_rev++;
            }
            start = k;
            have_start = 1;
        }
    }
    if (out->n_rev >= 3) {
        const double nr = (double)out->n_rev;
        const double vxx = sxx - sx * sx / nr, vxy = sxy - sx * sy / nr, vyy = syy - sy * sy / nr;
        const double slope = vxx > 0.0 ? vxy / vxx : 0.0;
        out->slope_Nm_rpm = slope != 0.0 ? -slope : 0.0; /* no "-0.000" */
        out->t0_Nm = (sy - slope * sx) / nr;
        out->falling = slope < 0.0;
        if (out->falling) {
            out->c0_rpm = out->t0_Nm / -slope;
            out->copt_rpm = out->c0_rpm / 2.0;
            out->pmax_W = out->t0_Nm / 2.0 * out->copt_rpm * (TWO_PI / 60.0);
        }
        out->r2 = vxx > 0.0 && vyy > 0.0 ? vxy * vxy / (vxx * vyy) : 0.0;
    } else {
        out->n_rev = 0;
    }
}
