/*
 * plot_data.h - the trajectory behind the figures of `pedalsim plot`: a
 * table replayed through the simulator, recorded at every step, and its
 * stroke averages (targets/linux).
 *
 * ps_plot_record() replays a table (table_replay.h) on the model for the
 * table's duration and records, at t = k dt for k = 0 .. n, the outputs the
 * figures need. ps_plot_stroke_mean() averages a joint angle over pedal
 * strokes as a function of the right crank angle: per stroke (one right
 * crank revolution counted from top dead centre) the mean of the samples in
 * each angle bin, then the mean and standard deviation of those per-stroke
 * means over the complete strokes that reach the bin, so slow early strokes
 * (many samples) do not outweigh fast late ones. A complete stroke runs
 * from one top dead centre to the next: the start from rest at 75 deg and
 * the revolution the table ends in are left out (the start's partial
 * stroke put a false 11-deg step into the track ankle's average at 75 deg,
 * where 3 strokes met 4); a trajectory with no complete stroke is
 * averaged over its partial ones.
 */
#ifndef PS_PLOT_DATA_H
#define PS_PLOT_DATA_H

#include <stddef.h>

#include "pedalsim/sim.h"
#include "table_replay.h"

typedef struct {
    size_t n;               /* samples (steps + 1)                         */
    double dt_s;
    double *t_s, *crank_rad, *cadence_rpm, *crank_torque_Nm, *power_W, *distance_m;
    double *joint_rad;      /* n x PS_N_JOINT                               */
    double *active_Nm;      /* n x PS_N_JOINT                               */
    double distance_end_m, peak_power_W, peak_torque_Nm, cadence_end_rpm;
    double table_distance_m;
    ps_model_kind model;
    int table_distance_exact; /* the replayed distance == the table's       */
    int table_diff_col;     /* a file table: -1 when every recorded column of
                               every row is the replay's (ps_replay_row_differs),
                               else the first column that differs; -1 for the
                               built-in table (it records excitations only)  */
    size_t table_diff_row;  /* its row (n_steps: the end state)            */
    double table_diff_want, table_diff_got; /* the table's and the replay's */
} ps_plot_data;

/* Replays r (already opened for the model with parameters p) and records.
 * 0, or -1 with msg (memory, simulator failure). */
int ps_plot_record(ps_plot_data *d, ps_replay *r, const ps_params *p, ps_model_kind model,
                   char *msg, size_t msg_size);

void ps_plot_data_free(ps_plot_data *d);

/* Per-revolution figures as a crank power meter (SRM) reports them: for
 * each complete revolution of the right crank (top dead centre to top dead
 * centre) the mean cadence, crank torque and power; then the linear
 * torque-cadence regression T = T0 - slope * cadence over those revolutions
 * (Gardner et al. 2007, Dorel et al. 2005 use the same), its intercepts T0
 * (N m) and C0 = T0 / slope (rpm), and the apex of the implied parabolic
 * power-cadence relation, Pmax = T0 C0 / 4 (W, converted from rpm) at
 * C0 / 2. n_rev = 0 when fewer than 3 complete revolutions. falling = 0
 * when the fitted torque does not fall with cadence (slope <= 0, or all
 * revolutions at one cadence): there is no C0 or power apex then, and
 * c0_rpm, pmax_W and copt_rpm are 0. */
typedef struct {
    int n_rev;
    int falling;                 /* the fit has slope > 0: C0, Pmax valid  */
    double best_rev_power_W;     /* highest per-revolution mean power     */
    double best_rev_cadence_rpm; /* its mean cadence                      */
    double t0_Nm, slope_Nm_rpm, c0_rpm, pmax_W, copt_rpm;
    double r2;                   /* coefficient of determination          */
} ps_plot_revs;

void ps_plot_revolutions(const ps_plot_data *d, ps_plot_revs *out);

/* Stroke average of joint j (side*3 + joint) in n_bins bins over one
 * revolution: centre angle (deg), mean and standard deviation (rad) per
 * bin; bins no stroke reached get NaN. */
void ps_plot_stroke_mean(const ps_plot_data *d, int j, size_t n_bins, double *angle_deg,
                         double *mean, double *sd);

#endif /* PS_PLOT_DATA_H */
