/*
 * test_table_rider.c - the runner's FILE rider source (targets/linux/
 * rider_file.h): an optimal table replayed step by step on its own model
 * (the time table, then the map), the ergometer's map driving the trainer,
 * the effort level, and the refusals at open (another step or integrator,
 * a table without a map); and the replay behind it (table_replay.h): a
 * file's map built on load on the 5 deg x 5 rpm grid, excitations rounded
 * to 2^-15 noted.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "../targets/linux/rider_file.h"
#include "../targets/linux/table_io.h"
#include "pedalsim/error.h"
#include "pedalsim/rk.h"
#include "ps_test.h"

/* Opens spec for model and makes its source; PS_OK or the open's error. */
static int open_source(ps_rider_file *f, ps_rider_source src[PS_RIDER_N_SOURCES],
                       const char *spec, ps_model_kind model, double dt_s, int rk, char *msg,
                       size_t msg_size)
{
    int avail[PS_RIDER_N_SOURCES];
    ps_params p;
    int rc, warned = 0;
    ps_params_default(&p);
    memset(src, 0, sizeof(ps_rider_source) * PS_RIDER_N_SOURCES);
    rc = ps_rider_file_open(f, spec, model, &p, 0, &warned, dt_s, rk, msg, msg_size);
    if (rc != PS_OK) {
        return rc;
    }
    ps_rider_file_source(f, src, avail);
    PS_CHECK(avail[PS_RIDER_FILE]);
    PS_CHECK(src[PS_RIDER_FILE].reset != NULL && src[PS_RIDER_FILE].fill != NULL);
    return src[PS_RIDER_FILE].reset(src[PS_RIDER_FILE].ctx, &p, model, dt_s);
}

/* On its own model: row k of the time table at step k, the map after the
 * last row; every excitation times the effort level. */
static void own_model_replays_rows(void)
{
    ps_rider_file f;
    ps_rider_source src[PS_RIDER_N_SOURCES];
    ps_rider_cmd cmd;
    ps_outputs now;
    ps_inputs in;
    char msg[1024];
    const ps_table *t = ps_table_builtin(PS_MODEL_TRACK);
    const ps_table_map *m = ps_table_builtin_map(PS_MODEL_TRACK);
    double u[PS_N_GEN];
    uint64_t k;
    int g, same = 1;
    PS_CHECK(t != NULL && m != NULL);
    if (t == NULL || m == NULL) {
        return;
    }
    PS_CHECK_EQ_INT(open_source(&f, src, "builtin", PS_MODEL_TRACK, 1e-3, PS_RK_RK4, msg,
                                sizeof msg),
                    PS_OK);
    memset(&cmd, 0, sizeof cmd);
    memset(&now, 0, sizeof now);
    memset(&in, 0, sizeof in);
    cmd.effort = 1.0;
    now.crank_angle_rad = 2.0;
    now.cadence_rpm = 40.0;
    for (k = 0; k < t->n_steps; k += 997u) {
        now.step = k;
        PS_CHECK_EQ_INT(src[PS_RIDER_FILE].fill(src[PS_RIDER_FILE].ctx, &cmd, &now, &in), PS_OK);
        (void)ps_table_u(t, k, u);
        for (g = 0; g < PS_N_GEN; g++) {
            same = same && in.u[g] == u[g];
        }
    }
    PS_CHECK(same);
    now.step = t->n_steps;
    PS_CHECK_EQ_INT(src[PS_RIDER_FILE].fill(src[PS_RIDER_FILE].ctx, &cmd, &now, &in), PS_OK);
    ps_table_map_u(m, 2.0, 40.0, u);
    for (g = 0; g < PS_N_GEN; g++) {
        same = same && in.u[g] == u[g];
    }
    PS_CHECK(same);
    cmd.effort = 0.5;
    now.step = 1234;
    PS_CHECK_EQ_INT(src[PS_RIDER_FILE].fill(src[PS_RIDER_FILE].ctx, &cmd, &now, &in), PS_OK);
    (void)ps_table_u(t, 1234, u);
    for (g = 0; g < PS_N_GEN; g++) {
        same = same && fabs(in.u[g] - 0.5 * u[g]) <= 1e-15;
    }
    PS_CHECK(same);
    ps_rider_file_close(&f);
    /* closed: no reset, no fill */
    PS_CHECK(src[PS_RIDER_FILE].reset(src[PS_RIDER_FILE].ctx, NULL, PS_MODEL_TRACK, 1e-3) ==
             PS_ERR_STATE);
    PS_CHECK(src[PS_RIDER_FILE].fill(src[PS_RIDER_FILE].ctx, &cmd, &now, &in) == PS_ERR_STATE);
}

/* The trainer takes the ergometer's tables and runs on the map from the
 * start, at the crank state of the moment (not the time table's row). */
static void trainer_runs_on_the_map(void)
{
    ps_rider_file f;
    ps_rider_source src[PS_RIDER_N_SOURCES];
    ps_rider_cmd cmd;
    ps_outputs now;
    ps_inputs in;
    char msg[1024];
    const ps_table_map *m = ps_table_builtin_map(PS_MODEL_ERGOMETER);
    double u[PS_N_GEN];
    int g, same = 1, i;
    PS_CHECK(m != NULL);
    if (m == NULL) {
        return;
    }
    /* the trainer's step need not be the table's: the map has no step */
    PS_CHECK_EQ_INT(open_source(&f, src, "builtin", PS_MODEL_TRAINER, 2e-3, PS_RK_RK4, msg,
                                sizeof msg),
                    PS_OK);
    PS_CHECK(f.table_model == PS_MODEL_ERGOMETER);
    memset(&cmd, 0, sizeof cmd);
    memset(&now, 0, sizeof now);
    memset(&in, 0, sizeof in);
    cmd.effort = 1.0;
    for (i = 0; i < 20; i++) {
        now.step = (uint64_t)i;
        now.crank_angle_rad = 0.7 * i;
        now.cadence_rpm = 9.0 * i;
        PS_CHECK_EQ_INT(src[PS_RIDER_FILE].fill(src[PS_RIDER_FILE].ctx, &cmd, &now, &in), PS_OK);
        ps_table_map_u(m, now.crank_angle_rad, now.cadence_rpm, u);
        for (g = 0; g < PS_N_GEN; g++) {
            same = same && in.u[g] == u[g];
        }
    }
    PS_CHECK(same);
    ps_rider_file_close(&f);
}

/* Refused at open: another step or integrator than the table's on its own
 * model (the message gives the options that replay it), a table whose
 * trajectory has no map (less than one revolution). */
static void refusals(void)
{
    ps_rider_file f;
    ps_rider_source src[PS_RIDER_N_SOURCES];
    char msg[1024], path[256];
    ps_table_file tf;
    ps_params p;
    uint32_t k;
    PS_CHECK_EQ_INT(open_source(&f, src, "builtin", PS_MODEL_TRACK, 2e-3, PS_RK_RK4, msg,
                                sizeof msg),
                    PS_ERR_MISMATCH);
    PS_CHECK(strstr(msg, "--rate 1000 --rk rk4") != NULL);
    PS_INFO("%s", msg);
    PS_CHECK_EQ_INT(open_source(&f, src, "builtin", PS_MODEL_TRACK, 1e-3, PS_RK_EULER, msg,
                                sizeof msg),
                    PS_ERR_MISMATCH);
    /* a 10-step table: the crank barely moves */
    PS_CHECK(ps_table_file_alloc(&tf, 10) == 0);
    ps_params_default(&p);
    tf.model = PS_MODEL_TRACK;
    tf.dt_s = 1e-3;
    tf.rk_method = PS_RK_RK4;
    tf.foot_r_rad = p.init_foot_angle_r_rad;
    tf.foot_l_rad = p.init_foot_angle_l_rad;
    tf.param_hash = ps_table_params_hash(&p, tf.model);
    for (k = 0; k <= 10; k++) {
        if (k < 10) {
            tf.t_s[k] = 1e-3 * k;
        }
        tf.crank_rad[k] = p.init_crank_angle_rad;
    }
    tf.end_crank_rad = p.init_crank_angle_rad;
    snprintf(path, sizeof path, "/tmp/ps_test_table_rider_%ld.csv", (long)getpid());
    PS_CHECK(ps_table_file_write(path, &tf, msg, sizeof msg) == 0);
    ps_table_file_free(&tf);
    PS_CHECK_EQ_INT(open_source(&f, src, path, PS_MODEL_TRACK, 1e-3, PS_RK_RK4, msg, sizeof msg),
                    PS_ERR_RANGE);
    PS_CHECK(strstr(msg, "no crank-angle x cadence map") != NULL);
    PS_INFO("%s", msg);
    PS_CHECK(!f.open);
    remove(path);
}

/* A table file's map is built on load on the 5 deg x 5 rpm grid, as
 * table2c builds the built-in one from the same file: the committed
 * ergometer table gives the built-in map cell for cell. */
static void replay_file_map(void)
{
    ps_replay r;
    ps_params p;
    char msg[1024];
    int warned = 0, rc;
    const ps_table_map *bm = ps_table_builtin_map(PS_MODEL_ERGOMETER);
    ps_params_default(&p);
    rc = ps_replay_open(&r, "results/ergometer.csv", PS_MODEL_ERGOMETER, &p, 0, &warned, msg,
                        sizeof msg);
    PS_CHECK_EQ_INT(rc, PS_OK);
    if (rc != PS_OK) {
        printf("    %s\n", msg);
        return;
    }
    PS_CHECK(r.have_map && !warned && r.note[0] == '\0');
    PS_CHECK(r.map.n_angle == 72u && r.map.cadence_step_rpm == 5.0);
    PS_CHECK(bm != NULL && bm->n_angle == r.map.n_angle && bm->n_cadence == r.map.n_cadence &&
             bm->cadence_step_rpm == r.map.cadence_step_rpm);
    if (bm != NULL && bm->n_cadence == r.map.n_cadence && bm->n_angle == r.map.n_angle) {
        PS_CHECK(memcmp(bm->u_q, r.map.u_q,
                        (size_t)bm->n_angle * bm->n_cadence * PS_N_GEN * sizeof(uint16_t)) == 0);
    }
    PS_INFO("results/ergometer.csv: a %u x %u map on load, the built-in one cell for cell",
            r.map.n_angle, r.map.n_cadence);
    ps_replay_close(&r);
}

/* A short table (no map): opened with notes saying that its one
 * excitation off the 2^-15 grid was rounded and that it has no map. */
static void replay_notes(void)
{
    char path[256], msg[1024];
    ps_table_file tf;
    ps_params p;
    ps_replay r;
    FILE *f;
    uint32_t k;
    int warned = 0;
    PS_CHECK(ps_table_file_alloc(&tf, 10) == 0);
    ps_params_default(&p);
    tf.model = PS_MODEL_TRACK;
    tf.dt_s = 1e-3;
    tf.rk_method = PS_RK_RK4;
    tf.foot_r_rad = p.init_foot_angle_r_rad;
    tf.foot_l_rad = p.init_foot_angle_l_rad;
    tf.param_hash = ps_table_params_hash(&p, tf.model);
    for (k = 0; k <= 10; k++) {
        if (k < 10) {
            tf.t_s[k] = 1e-3 * k;
        }
        tf.crank_rad[k] = p.init_crank_angle_rad;
    }
    tf.end_crank_rad = p.init_crank_angle_rad;
    snprintf(path, sizeof path, "/tmp/ps_test_table_rider_n%ld.csv", (long)getpid());
    PS_CHECK(ps_table_file_write(path, &tf, msg, sizeof msg) == 0);
    ps_table_file_free(&tf);
    {
        /* row 0's first excitation 0 -> 0.3 (9830.4 quanta) */
        char buf[8192];
        size_t n;
        char *hit;
        f = fopen(path, "rb");
        n = f != NULL ? fread(buf, 1, sizeof buf - 1, f) : 0;
        if (f != NULL) {
            fclose(f);
        }
        buf[n] = '\0';
        hit = strstr(buf, "\n0,0,");
        PS_CHECK(hit != NULL);
        f = fopen(path, "wb");
        if (hit != NULL && f != NULL) {
            fwrite(buf, 1, (size_t)(hit - buf), f);
            fputs("\n0,0.3,", f);
            fputs(hit + 5, f);
        }
        if (f != NULL) {
            fclose(f);
        }
    }
    PS_CHECK_EQ_INT(ps_replay_open(&r, path, PS_MODEL_TRACK, &p, 0, &warned, msg, sizeof msg),
                    PS_OK);
    PS_CHECK(!r.have_map && r.player.map == NULL);
    PS_CHECK(strstr(r.note, "1 excitations were not multiples of 2^-15 and were rounded") != NULL);
    PS_CHECK(strstr(r.note, "no crank-angle x cadence map") != NULL);
    PS_INFO("%s", r.note);
    ps_replay_close(&r);
    remove(path);
}

int main(void)
{
    PS_RUN(own_model_replays_rows);
    PS_RUN(trainer_runs_on_the_map);
    PS_RUN(refusals);
    PS_RUN(replay_file_map);
    PS_RUN(replay_notes);
    return ps_test_summary("table_rider");
}
