/*
 * probe.c - $(BUILD)/hil/deriv/probe: the C model's equations of motion at
 * states given on stdin, for tests/test_derivation.py, which compares them
 * with independent Lagrangian derivations (tests/deriv/ergometer_lagrange.py,
 * tests/deriv/track_lagrange.py).
 *
 * Protocol: one command per line on stdin, whitespace-separated numbers,
 * one answer line per command on stdout (numbers with %.17g, round-trip
 * exact). Errors answer "error <what>" and the probe carries on; the exit
 * status is 0 at end of input, 2 on a malformed line.
 *
 *   params
 *       every table entry "name = value unit", then every derived quantity
 *       "derived name = value unit" (ps_params_derive), then "end".
 *   kind ergometer|trainer
 *       the model kind of the model and sim commands (default ergometer):
 *       "ok" or "error ...". For the trainer, the model command puts the
 *       flywheel on the gear constraint (angle and rate = gear_ratio times
 *       the crank's). The track model has its own command (track, below).
 *   set NAME VALUE
 *       ps_params_set on the probe's parameter set (starts at the defaults):
 *       "ok" or "error <code>".
 *   accel CRANK CRANK_RATE FOOT_R FOOT_L FOOT_RATE_R FOOT_RATE_L T0..T5 TC
 *       ps_model_ergometer_accel: "accel CRANK_ACC FOOT_ACC_R FOOT_ACC_L
 *       J0..J5" (joint accelerations, index side*3 + joint).
 *   model Q0..Q6 QD0..QD6 T0..T5 [A0..A11]
 *       the ps_model at a redundant-coordinate state (q = crank,
 *       then thigh, shank, foot angle of the right and the left leg, as in
 *       model.h; qd their rates; activations A in generator order, zero when
 *       not given; quadratures zero) with joint torque commands T and no
 *       excitation or brake:
 *       "model ENERGY POS_ERR VEL_ERR QDD0..QDD6 JACC0..5 JANG0..5 JRATE0..5
 *       CRANK_TORQUE_R CRANK_TORQUE_L POWER0..POWER6" from ps_model_energy,
 *       ps_model_constraint_error, ps_model_deriv (ev.qdd,
 *       ev.joint_accel_rad_s2, ev.crank_torque_Nm, ev.power_W in PS_QUAD_*
 *       order) and ps_model_joints.
 *   sim DT STEPS METHOD T0..T5
 *       ps_sim (the model kind) from the parameters' initial state, STEPS steps
 *       of DT seconds with rk method METHOD (rk.h) and the joint torque
 *       commands T held, no excitation, no brake: "sim CRANK FOOT_R FOOT_L
 *       CRANK_RATE FOOT_RATE_R FOOT_RATE_L ENERGY ENERGY_RESIDUAL WORK_IN
 *       CONSTRAINT_POS" at the end (angles and rates from the state vector,
 *       the rest from ps_outputs), or "error <code> step <n>".
 *   track X Z PITCH CRANK FRONT FOOT_R FOOT_L  XD ZD PITCHD CRANKD FRONTD
 *         FOOTD_R FOOTD_L  U_R U_F  T0..T5 TC
 *       the TRACK model (whatever `kind` says) at a state given in minimal
 *       coordinates (tests/deriv/track_lagrange.py): frame x, z, pitch,
 *       crank angle, front wheel spin (relative to the frame), absolute
 *       foot angles, their rates, and the tyre deflection states U (rear,
 *       front; m). The redundant state is built by the model's own leg
 *       inverse kinematics and loop-velocity solution (ps_model_leg_ik,
 *       ps_model_leg_rates, knee-forward branch, as
 *       ps_model_ergometer_accel does), rear wheel = gear_ratio x crank.
 *       Joint torque commands T, crank torque TC between frame and crank
 *       (pedalling +, ps_model_deriv_ext), no excitation:
 *       "track QDD_X QDD_Z QDD_PITCH QDD_CRANK QDD_FRONT QDD_FOOT_R
 *       QDD_FOOT_L QDD_REAR JACC0..5 FZ_REAR FZ_FRONT FX_REAR FX_FRONT
 *       ENERGY POS_ERR VEL_ERR DRIVE_BRANCH" (ev.tyre_fz_N, ev.tyre_fx_N:
 *       the contact forces, world z and x; ps_model_energy;
 *       ps_model_constraint_error; ev.drive_branch, PS_DRIVE_*).
 *
 * The track command needs src/model_internal.h: the leg IK and the crank
 * torque entry point are internal (the ergometer's counterpart is the
 * public ps_model_ergometer_accel); this validation tool is the only code
 * outside src/ that includes it.
 */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "pedalsim/error.h"
#include "pedalsim/model.h"
#include "pedalsim/params.h"
#include "pedalsim/rk.h"
#include "pedalsim/sim.h"

#include "../../src/model_internal.h"

#define N_ACCEL_ARGS 13
#define N_MODEL_Q 7
#define N_MODEL_ARGS (2 * N_MODEL_Q + PS_N_JOINT)
#define N_MODEL_ARGS_ACT (N_MODEL_ARGS + PS_N_GEN)
#define N_SIM_ARGS (3 + PS_N_JOINT)
#define N_TRACK_Q 7
#define N_TRACK_ARGS (2 * N_TRACK_Q + 2 + PS_N_JOINT + 1)
#define SIM_MAX_STEPS 10000000.0
#define MAX_ARGS 40

/* Parses up to max numbers from the rest of the line; -1 on a malformed one. */
static int parse_numbers(char *rest, double *v, int max)
{
    int n = 0;
    char *save = NULL;
    char *tok = strtok_r(rest, " \t\r\n", &save);
    while (tok != NULL) {
        char *end = NULL;
        if (n == max) {
            return -1;
        }
        errno = 0;
        v[n] = strtod(tok, &end);
        if (end == tok || *end != '\0' || errno != 0) {
            return -1;
        }
        n++;
        tok = strtok_r(NULL, " \t\r\n", &save);
    }
    return n;
}

static void print_params(const ps_params *p)
{
    size_t i;
    ps_derived d;
    for (i = 0; i < ps_params_count(); i++) {
        const ps_param_desc *desc = ps_params_desc_at(i);
        printf("%s = %.17g %s\n", desc->name, ps_params_get(p, desc), desc->unit);
    }
    if (ps_params_check(p, NULL) == PS_OK) {
        ps_params_derive(p, &d);
        for (i = 0; i < ps_derived_count(); i++) {
            const ps_derived_desc *desc = ps_derived_desc_at(i);
            printf("derived %s = %.17g %s\n", desc->name, ps_derived_get(&d, desc), desc->unit);
        }
    }
    printf("end\n");
}

static void cmd_set(ps_params *p, char *rest)
{
    char *save = NULL;
    char *name = strtok_r(rest, " \t\r\n", &save);
    char *val = strtok_r(NULL, " \t\r\n", &save);
    char *end = NULL;
    double v;
    int rc;
    if (name == NULL || val == NULL) {
        printf("error set needs NAME VALUE\n");
        return;
    }
    errno = 0;
    v = strtod(val, &end);
    if (end == val || *end != '\0' || errno != 0) {
        printf("error set %s: '%s' is not a number\n", name, val);
        return;
    }
    rc = ps_params_set(p, name, v);
    if (rc == PS_OK) {
        printf("ok\n");
    } else {
        printf("error %d %s: %s\n", rc, name, ps_strerror(rc));
    }
}

static void cmd_accel(const ps_params *p, const double *a)
{
    double crank_acc = 0.0;
    double foot_acc[2] = {0.0, 0.0};
    double jacc[PS_N_JOINT] = {0.0};
    const double foot[2] = {a[2], a[3]};
    const double foot_rate[2] = {a[4], a[5]};
    int rc = ps_model_ergometer_accel(p, a[0], a[1], foot, foot_rate, &a[6], a[12], &crank_acc,
                                      foot_acc, jacc);
    int j;
    if (rc != PS_OK) {
        printf("error %d %s\n", rc, ps_strerror(rc));
        return;
    }
    printf("accel %.17g %.17g %.17g", crank_acc, foot_acc[0], foot_acc[1]);
    for (j = 0; j < PS_N_JOINT; j++) {
        printf(" %.17g", jacc[j]);
    }
    printf("\n");
}

static void cmd_model(const ps_params *p, ps_model_kind kind, const double *a, int with_act)
{
    ps_model m;
    ps_model_eval ev;
    ps_inputs in;
    double x[PS_MODEL_MAX_X];
    double xdot[PS_MODEL_MAX_X];
    double pos_err = 0.0;
    double vel_err = 0.0;
    double ang[PS_N_JOINT];
    double rate[PS_N_JOINT];
    int idx[N_MODEL_Q];
    int rc = ps_model_init(&m, p, kind);
    int i;
    if (rc != PS_OK) {
        printf("error %d init: %s\n", rc, ps_strerror(rc));
        return;
    }
    if (m.nq != N_MODEL_Q + (m.q_rear >= 0 ? 1 : 0) || m.nx > PS_MODEL_MAX_X) {
        printf("error model has nq = %d (expected %d + flywheel)\n", m.nq, N_MODEL_Q);
        return;
    }
    idx[0] = m.q_crank;
    for (i = 0; i < 3; i++) {
        idx[1 + i] = m.q_leg[PS_SIDE_RIGHT] + i;
        idx[4 + i] = m.q_leg[PS_SIDE_LEFT] + i;
    }
    memset(x, 0, sizeof x);
    memset(&in, 0, sizeof in);
    for (i = 0; i < N_MODEL_Q; i++) {
        x[m.x_q + idx[i]] = a[i];
        x[m.x_qd + idx[i]] = a[N_MODEL_Q + i];
    }
    if (m.q_rear >= 0) {
        x[m.x_q + m.q_rear] = p->gear_ratio * a[0];
        x[m.x_qd + m.q_rear] = p->gear_ratio * a[N_MODEL_Q];
    }
    for (i = 0; i < PS_N_JOINT; i++) {
        in.joint_torque_Nm[i] = a[2 * N_MODEL_Q + i];
    }
    if (with_act) {
        for (i = 0; i < PS_N_GEN; i++) {
            x[m.x_act + i] = a[N_MODEL_ARGS + i];
        }
    }
    rc = ps_model_deriv(&m, x, &in, xdot, &ev);
    if (rc != PS_OK) {
        printf("error %d deriv: %s\n", rc, ps_strerror(rc));
        return;
    }
    ps_model_constraint_error(&m, x, &pos_err, &vel_err);
    ps_model_joints(&m, x, ang, rate);
    printf("model %.17g %.17g %.17g", ps_model_energy(&m, x), pos_err, vel_err);
    for (i = 0; i < N_MODEL_Q; i++) {
        printf(" %.17g", ev.qdd[idx[i]]);
    }
    for (i = 0; i < PS_N_JOINT; i++) {
        printf(" %.17g", ev.joint_accel_rad_s2[i]);
    }
    for (i = 0; i < PS_N_JOINT; i++) {
        printf(" %.17g", ang[i]);
    }
    for (i = 0; i < PS_N_JOINT; i++) {
        printf(" %.17g", rate[i]);
    }
    printf(" %.17g %.17g", ev.crank_torque_Nm[PS_SIDE_RIGHT], ev.crank_torque_Nm[PS_SIDE_LEFT]);
    for (i = 0; i < PS_N_QUAD; i++) {
        printf(" %.17g", ev.power_W[i]);
    }
    printf("\n");
}

static void cmd_track(const ps_params *p, const double *a)
{
    ps_model m;
    ps_model_eval ev;
    ps_inputs in;
    double x[PS_MODEL_MAX_X];
    double xdot[PS_MODEL_MAX_X];
    double pos_err = 0.0;
    double vel_err = 0.0;
    const double *qd_min = a + N_TRACK_Q;
    const double *u_tyre = qd_min + N_TRACK_Q;
    const double *tau = u_tyre + 2;
    int rc = ps_model_init(&m, p, PS_MODEL_TRACK);
    int hub[5];
    int i;
    int side;
    if (rc != PS_OK) {
        printf("error %d init: %s\n", rc, ps_strerror(rc));
        return;
    }
    hub[0] = m.q_x;
    hub[1] = m.q_z;
    hub[2] = m.q_pitch;
    hub[3] = m.q_crank;
    hub[4] = m.q_front;
    memset(x, 0, sizeof x);
    memset(&in, 0, sizeof in);
    for (i = 0; i < 5; i++) {
        x[m.x_q + hub[i]] = a[i];
        x[m.x_qd + hub[i]] = qd_min[i];
    }
    x[m.x_q + m.q_rear] = p->gear_ratio * a[3];
    x[m.x_qd + m.q_rear] = p->gear_ratio * qd_min[3];
    for (side = 0; side < PS_N_SIDE; side++) {
        rc = ps_model_leg_ik(&m, side, a[3], a[5 + side], x + m.x_q + m.q_leg[side]);
        if (rc == PS_OK) {
            rc = ps_model_leg_rates(&m, side, x + m.x_q, qd_min[3], qd_min[5 + side],
                                    x + m.x_qd);
        }
        if (rc != PS_OK) {
            printf("error %d leg %d: %s\n", rc, side, ps_strerror(rc));
            return;
        }
    }
    x[m.x_tyre] = u_tyre[0];
    x[m.x_tyre + 1] = u_tyre[1];
    for (i = 0; i < PS_N_JOINT; i++) {
        in.joint_torque_Nm[i] = tau[i];
    }
    rc = ps_model_deriv_ext(&m, x, &in, a[N_TRACK_ARGS - 1], xdot, &ev); /* TC */
    if (rc != PS_OK) {
        printf("error %d deriv: %s\n", rc, ps_strerror(rc));
        return;
    }
    ps_model_constraint_error(&m, x, &pos_err, &vel_err);
    printf("track");
    for (i = 0; i < 5; i++) {
        printf(" %.17g", ev.qdd[hub[i]]);
    }
    printf(" %.17g %.17g %.17g", ev.qdd[m.q_leg[PS_SIDE_RIGHT] + 2],
           ev.qdd[m.q_leg[PS_SIDE_LEFT] + 2], ev.qdd[m.q_rear]);
    for (i = 0; i < PS_N_JOINT; i++) {
        printf(" %.17g", ev.joint_accel_rad_s2[i]);
    }
    printf(" %.17g %.17g %.17g %.17g %.17g %.17g %.17g %d\n", ev.tyre_fz_N[0], ev.tyre_fz_N[1],
           ev.tyre_fx_N[0], ev.tyre_fx_N[1], ps_model_energy(&m, x), pos_err, vel_err,
           ev.drive_branch);
}

static void cmd_sim(const ps_params *p, ps_model_kind kind, const double *a)
{
    static ps_sim sim; /* large; one instance reused by this single-threaded tool */
    ps_inputs in;
    ps_outputs out;
    long n;
    long k;
    int i;
    int rc;
    if (!(a[1] >= 0.0 && a[1] <= SIM_MAX_STEPS) || a[1] != (double)(long)a[1] ||
        !(a[2] >= 0.0 && a[2] < (double)PS_RK_N_METHODS) || a[2] != (double)(int)a[2]) {
        printf("error sim: STEPS must be a whole number in [0, %.0f], METHOD one of rk.h\n",
               SIM_MAX_STEPS);
        return;
    }
    n = (long)a[1];
    rc = ps_sim_init(&sim, p, kind, a[0], (int)a[2]);
    if (rc != PS_OK) {
        printf("error %d init: %s\n", rc, ps_strerror(rc));
        return;
    }
    memset(&in, 0, sizeof in);
    memset(&out, 0, sizeof out);
    for (i = 0; i < PS_N_JOINT; i++) {
        in.joint_torque_Nm[i] = a[3 + i];
    }
    for (k = 0; k < n; k++) {
        rc = ps_sim_step(&sim, &in, &out);
        if (rc != PS_OK) {
            printf("error %d step %ld: %s\n", rc, k + 1, ps_strerror(rc));
            ps_sim_terminate(&sim);
            return;
        }
    }
    out = *ps_sim_outputs(&sim);
    {
        const ps_model *m = &sim.model;
        const double *x = sim.x;
        int fr = m->q_leg[PS_SIDE_RIGHT] + 2;
        int fl = m->q_leg[PS_SIDE_LEFT] + 2;
        printf("sim %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g\n",
               x[m->x_q + m->q_crank], x[m->x_q + fr], x[m->x_q + fl], x[m->x_qd + m->q_crank],
               x[m->x_qd + fr], x[m->x_qd + fl], out.energy_J, out.energy_residual_J,
               out.work_in_J, out.constraint_pos_m);
    }
    ps_sim_terminate(&sim);
}

int main(void)
{
    ps_params p;
    ps_model_kind kind = PS_MODEL_ERGOMETER;
    char line[4096];
    double a[MAX_ARGS];
    long lineno = 0;
    ps_params_default(&p);
    while (fgets(line, sizeof line, stdin) != NULL) {
        char *cmd;
        char *rest;
        size_t len;
        int n;
        lineno++;
        if (strchr(line, '\n') == NULL && !feof(stdin)) {
            fprintf(stderr, "probe: stdin line %ld too long\n", lineno);
            return 2;
        }
        cmd = line + strspn(line, " \t\r\n");
        if (*cmd == '\0') {
            continue;
        }
        len = strcspn(cmd, " \t\r\n");
        rest = cmd + len;
        if (*rest != '\0') {
            *rest = '\0';
            rest++;
        }
        if (strcmp(cmd, "params") == 0) {
            print_params(&p);
        } else if (strcmp(cmd, "kind") == 0) {
            char *save = NULL;
            const char *name = strtok_r(rest, " \t\r\n", &save);
            int k = name != NULL ? ps_model_kind_from_name(name) : -1;
            if (k == (int)PS_MODEL_ERGOMETER || k == (int)PS_MODEL_TRAINER) {
                kind = (ps_model_kind)k;
                printf("ok\n");
            } else {
                printf("error kind: '%s' is not ergometer or trainer\n",
                       name != NULL ? name : "");
            }
        } else if (strcmp(cmd, "set") == 0) {
            cmd_set(&p, rest);
        } else if (strcmp(cmd, "track") == 0) {
            n = parse_numbers(rest, a, MAX_ARGS);
            if (n != N_TRACK_ARGS) {
                fprintf(stderr, "probe: stdin line %ld: track needs %d numbers\n", lineno,
                        N_TRACK_ARGS);
                return 2;
            }
            cmd_track(&p, a);
        } else if (strcmp(cmd, "accel") == 0 || strcmp(cmd, "model") == 0 ||
                   strcmp(cmd, "sim") == 0) {
            int want = strcmp(cmd, "accel") == 0   ? N_ACCEL_ARGS
                       : strcmp(cmd, "model") == 0 ? N_MODEL_ARGS
                                                   : N_SIM_ARGS;
            n = parse_numbers(rest, a, MAX_ARGS);
            if (want == N_MODEL_ARGS && n == N_MODEL_ARGS_ACT) {
                want = n;
            }
            if (n != want) {
                fprintf(stderr, "probe: stdin line %ld: %s needs %d numbers\n", lineno, cmd,
                        want);
                return 2;
            }
            if (want == N_ACCEL_ARGS) {
                cmd_accel(&p, a);
            } else if (want == N_MODEL_ARGS || want == N_MODEL_ARGS_ACT) {
                cmd_model(&p, kind, a, want == N_MODEL_ARGS_ACT);
            } else {
                cmd_sim(&p, kind, a);
            }
        } else {
            fprintf(stderr, "probe: stdin line %ld: unknown command '%s'\n", lineno, cmd);
            return 2;
        }
        fflush(stdout);
    }
    return 0;
}
