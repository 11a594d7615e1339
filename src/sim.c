/*
 * sim.c - the simulator: ps_sim_init / ps_sim_step / ps_sim_terminate
 * (contract in pedalsim/sim.h).
 *
 * A step: RK step of the whole state (mechanics, tyre deflections,
 * activations, energy quadratures) with the inputs held; projection of q
 * and q' onto the constraints (its energy change is accumulated
 * separately); one evaluation of the model at the end state, which gives
 * the outputs (accelerations, torques, forces) and is reused as the first
 * RK stage of the next step when the next inputs' direct feed-through
 * (command torques, brake) is bit-identical: the excitations u only enter
 * the activation rates, which are recomputed.
 */
#include <stddef.h>

#include "pedalsim/error.h"
#include "pedalsim/math.h"
#include "pedalsim/muscle.h"
#include "pedalsim/sim.h"
#include "model_internal.h"

#define STATE_OFF 0
#define STATE_RUN 1
#define STATE_FAILED 2

typedef struct {
    const ps_model *m;
    const ps_inputs *in;
} rhs_ctx;

static int rhs(void *ctx, const double *x, double *xdot)
{
    const rhs_ctx *c = (const rhs_ctx *)ctx;
    return ps_model_deriv(c->m, x, c->in, xdot, NULL);
}

/* uint64 -> double without a libgcc helper on 32-bit targets (each half
 * converts exactly; the sum rounds once, like a direct conversion). */
static double u64_to_double(uint64_t v)
{
    return (double)(uint32_t)(v >> 32) * 4294967296.0 + (double)(uint32_t)(v & 0xffffffffu);
}

/* The outputs of step number `step` from the current state and its
 * end-of-step evaluation ev into *o. */
static void fill_outputs(const ps_sim *sim, const ps_model_eval *ev, double drift, uint64_t step,
                         ps_outputs *o)
{
    const ps_model *m = &sim->model;
    const double *x = sim->x, *q = x + m->x_q, *qd = x + m->x_qd, *quad = x + m->x_quad;
    const double w = qd[m->q_crank];
    const double vscale = m->p.gear_ratio * m->p.wheel_radius_m;
    double e, loss, win, wc;
    int i;

    o->step = step;
    o->t_s = u64_to_double(step) * sim->dt_s;
    o->crank_angle_rad = q[m->q_crank];
    o->crank_rate_rad_s = w;
    o->cadence_rpm = w * (60.0 / (2.0 * 3.14159265358979323846));
    o->crank_accel_rad_s2 = ev->qdd[m->q_crank];
    o->crank_torque_Nm[0] = ev->crank_torque_Nm[0];
    o->crank_torque_Nm[1] = ev->crank_torque_Nm[1];
    o->crank_torque_total_Nm = ev->crank_torque_Nm[0] + ev->crank_torque_Nm[1];
    o->crank_power_W = o->crank_torque_total_Nm * w;
    if (m->kind == PS_MODEL_TRACK) {
        o->speed_m_s = qd[m->q_x];
        o->distance_m = q[m->q_x] - sim->x0_m;
        o->frame_x_m = q[m->q_x];
        o->frame_pitch_rad = q[m->q_pitch];
        o->frame_heave_m = q[m->q_z] - sim->z0_m;
    } else {
        o->speed_m_s = w * vscale;
        o->distance_m = (q[m->q_crank] - sim->crank0_rad) * vscale;
        o->frame_x_m = 0.0;
        o->frame_pitch_rad = 0.0;
        o->frame_heave_m = 0.0;
    }
    for (i = 0; i < PS_N_JOINT; i++) {
        o->joint_angle_rad[i] = ev->joint_angle_rad[i];
        o->joint_rate_rad_s[i] = ev->joint_rate_rad_s[i];
        o->joint_accel_rad_s2[i] = ev->joint_accel_rad_s2[i];
        o->active_torque_Nm[i] = ev->active_Nm[i];
        o->passive_torque_Nm[i] = ev->passive_Nm[i];
    }
    for (i = 0; i < PS_N_GEN; i++) {
        o->activation[i] = x[m->x_act + i];
    }
    for (i = 0; i < 2; i++) {
        o->tyre_fz_N[i] = ev->tyre_fz_N[i];
        o->tyre_fx_N[i] = ev->tyre_fx_N[i];
        o->tyre_slip[i] = ev->tyre_slip[i];
    }
    o->constraint_pos_m = ev->con_pos_m;
    o->constraint_vel_m_s = ev->con_vel_m_s;
    o->constraint_drift_m = drift;
    e = ev->energy_J;
    win = quad[PS_QUAD_W_ACTIVE] + quad[PS_QUAD_W_PASSIVE];
    loss = quad[PS_QUAD_L_DRIVE] + quad[PS_QUAD_L_TYRE] + quad[PS_QUAD_L_FRICTION] +
           quad[PS_QUAD_L_BRAKE];
    wc = quad[PS_QUAD_W_CONSTRAINT] + sim->proj_energy_J;
    o->energy_J = e;
    o->work_in_J = win;
    o->work_loss_J = loss;
    o->loss_drive_J = quad[PS_QUAD_L_DRIVE];
    o->loss_tyre_J = quad[PS_QUAD_L_TYRE];
    o->loss_friction_J = quad[PS_QUAD_L_FRICTION];
    o->loss_brake_J = quad[PS_QUAD_L_BRAKE];
    o->work_constraint_J = wc;
    o->energy_residual_J = e - sim->energy0_J - win + loss;
    o->drive_branch = ev->drive_branch;
    o->kkt_min_pivot = ev->min_pivot;
}

/* Every double of ps_outputs is scanned by outputs_scan: the struct holds
 * the step counter, drive_branch and this many doubles (a field added to
 * ps_outputs must be added to outputs_scan; the build fails until then). */
#define N_OUT_DOUBLES 75
typedef char ps_outputs_scan_complete
    [(sizeof(ps_outputs) - sizeof(uint64_t) - sizeof(int)) / sizeof(double) == N_OUT_DOUBLES
         ? 1
         : -1];

/* Adds v[0 .. n-1] to *sum; with exact, also counts the non-finite ones. */
static void scan(const double *v, int n, int exact, double *sum, int *bad)
{
    int i;
    for (i = 0; i < n; i++) {
        *sum += v[i];
        if (exact && !ps_isfinite(v[i])) {
            (*bad)++;
        }
    }
}

static int outputs_scan(const ps_outputs *o, int exact, double *sum)
{
    int bad = 0;
    scan(&o->t_s, 1, exact, sum, &bad);
    scan(&o->crank_angle_rad, 1, exact, sum, &bad);
    scan(&o->cadence_rpm, 1, exact, sum, &bad);
    scan(&o->crank_accel_rad_s2, 1, exact, sum, &bad);
    scan(o->crank_torque_Nm, PS_N_SIDE, exact, sum, &bad);
    scan(&o->crank_torque_total_Nm, 1, exact, sum, &bad);
    scan(&o->crank_power_W, 1, exact, sum, &bad);
    scan(&o->speed_m_s, 1, exact, sum, &bad);
    scan(&o->distance_m, 1, exact, sum, &bad);
    scan(o->joint_angle_rad, PS_N_JOINT, exact, sum, &bad);
    scan(o->joint_rate_rad_s, PS_N_JOINT, exact, sum, &bad);
    scan(o->joint_accel_rad_s2, PS_N_JOINT, exact, sum, &bad);
    scan(o->active_torque_Nm, PS_N_JOINT, exact, sum, &bad);
    scan(o->passive_torque_Nm, PS_N_JOINT, exact, sum, &bad);
    scan(o->activation, PS_N_GEN, exact, sum, &bad);
    scan(o->tyre_fz_N, 2, exact, sum, &bad);
    scan(o->tyre_fx_N, 2, exact, sum, &bad);
    scan(o->tyre_slip, 2, exact, sum, &bad);
    scan(&o->frame_pitch_rad, 1, exact, sum, &bad);
    scan(&o->frame_heave_m, 1, exact, sum, &bad);
    scan(&o->constraint_pos_m, 1, exact, sum, &bad);
    scan(&o->constraint_vel_m_s, 1, exact, sum, &bad);
    scan(&o->energy_J, 1, exact, sum, &bad);
    scan(&o->work_in_J, 1, exact, sum, &bad);
    scan(&o->work_loss_J, 1, exact, sum, &bad);
    scan(&o->energy_residual_J, 1, exact, sum, &bad);
    scan(&o->work_constraint_J, 1, exact, sum, &bad);
    scan(&o->loss_drive_J, 1, exact, sum, &bad);
    scan(&o->loss_tyre_J, 1, exact, sum, &bad);
    scan(&o->loss_friction_J, 1, exact, sum, &bad);
    scan(&o->loss_brake_J, 1, exact, sum, &bad);
    scan(&o->constraint_drift_m, 1, exact, sum, &bad);
    scan(&o->crank_rate_rad_s, 1, exact, sum, &bad);
    scan(&o->frame_x_m, 1, exact, sum, &bad);
    scan(&o->kkt_min_pivot, 1, exact, sum, &bad);
    return bad;
}

/* 1 when every double of *o is finite: one sum (a NaN or infinity makes it
 * non-finite), and only when that overflowed a test of each value. */
static int outputs_finite(const ps_outputs *o)
{
    double sum = 0.0;
    (void)outputs_scan(o, 0, &sum);
    if (ps_isfinite(sum)) {
        return 1;
    }
    sum = 0.0;
    return outputs_scan(o, 1, &sum) == 0;
}

static int check_inputs(const ps_inputs *in)
{
    int i;
    for (i = 0; i < PS_N_GEN; i++) {
        if (!ps_isfinite(in->u[i])) {
            return PS_ERR_NONFINITE;
        }
        if (!(in->u[i] >= 0.0 && in->u[i] <= 1.0)) {
            return PS_ERR_RANGE;
        }
    }
    for (i = 0; i < PS_N_JOINT; i++) {
        if (!ps_isfinite(in->joint_torque_Nm[i])) {
            return PS_ERR_NONFINITE;
        }
        if (!(ps_fabs(in->joint_torque_Nm[i]) <= PS_SIM_MAX_TORQUE_NM)) {
            return PS_ERR_RANGE;
        }
    }
    if (!ps_isfinite(in->brake_torque_Nm)) {
        return PS_ERR_NONFINITE;
    }
    if (!(in->brake_torque_Nm >= 0.0 && in->brake_torque_Nm <= PS_SIM_MAX_TORQUE_NM)) {
        return PS_ERR_RANGE;
    }
    return PS_OK;
}

/* Evaluates the model at the current state with *in; keeps it as the next
 * first stage. */
static int end_eval(ps_sim *sim, const ps_inputs *in, ps_model_eval *ev)
{
    int i, rc = ps_model_deriv(&sim->model, sim->x, in, sim->xdot_end, ev);
    if (rc != PS_OK) {
        sim->end_valid = 0;
        return rc;
    }
    for (i = 0; i < PS_N_JOINT; i++) {
        sim->end_torque_Nm[i] = in->joint_torque_Nm[i];
    }
    sim->end_brake_Nm = in->brake_torque_Nm;
    sim->end_valid = 1;
    return PS_OK;
}

/* The table index of the entry at offset `off` of ps_params. */
static size_t param_index(size_t off)
{
    size_t i;
    for (i = 0; i < ps_params_count(); i++) {
        if (ps_params_desc_at(i)->offset == off) {
            return i;
        }
    }
    return (size_t)-1;
}

/* The parameters whose safe values depend on the step (sim.h), and the
 * relation ps_model_init refuses without naming it. */
static int check_for_run(const ps_params *p, ps_model_kind model, double dt_s,
                               size_t *bad)
{
    if (model == PS_MODEL_TRACK && p->wheel_radius_m > p->tyre_free_radius_m) {
        *bad = param_index(offsetof(ps_params, wheel_radius_m));
        return PS_ERR_RANGE; /* a rolling radius beyond the unloaded one */
    }
    if (p->baumgarte_alpha_1_s * dt_s > PS_SIM_BAUMGARTE_DT_MAX) {
        *bad = param_index(offsetof(ps_params, baumgarte_alpha_1_s));
        return PS_ERR_RANGE;
    }
    if (p->baumgarte_beta_1_s * dt_s > PS_SIM_BAUMGARTE_DT_MAX) {
        *bad = param_index(offsetof(ps_params, baumgarte_beta_1_s));
        return PS_ERR_RANGE;
    }
    return PS_OK;
}

int ps_sim_init(ps_sim *sim, const ps_params *p, ps_model_kind model, double dt_s, int rk_method)
{
    ps_inputs zero;
    ps_model_eval ev;
    int rc, i;
    if (sim == NULL || p == NULL) {
        return PS_ERR_ARG;
    }
    sim->state = STATE_OFF;
    sim->bad_param = (size_t)-1;
    sim->tableau = ps_rk_tableau_get(rk_method);
    if (sim->tableau == NULL) {
        return PS_ERR_ARG;
    }
    if (!ps_isfinite(dt_s)) {
        return PS_ERR_NONFINITE;
    }
    if (!(dt_s >= 1e-6 && dt_s <= 0.02)) {
        return PS_ERR_RANGE;
    }
    rc = ps_params_check(p, &sim->bad_param);
    if (rc != PS_OK) {
        return rc;
    }
    rc = check_for_run(p, model, dt_s, &sim->bad_param);
    if (rc != PS_OK) {
        return rc;
    }
    rc = ps_model_init(&sim->model, p, model);
    if (rc != PS_OK) {
        return rc;
    }
    rc = ps_model_initial_state(&sim->model, sim->x);
    if (rc != PS_OK) {
        return rc;
    }
    sim->dt_s = dt_s;
    sim->method = rk_method;
    sim->step = 0;
    sim->fail_step = 0;
    sim->fail_code = PS_OK;
    sim->proj_energy_J = 0.0;
    sim->energy0_J = 0.0;
    sim->crank0_rad = sim->x[sim->model.x_q + sim->model.q_crank];
    sim->x0_m = sim->model.q_x >= 0 ? sim->x[sim->model.x_q + sim->model.q_x] : 0.0;
    sim->z0_m = sim->model.q_z >= 0 ? sim->x[sim->model.x_q + sim->model.q_z] : 0.0;
    for (i = 0; i < PS_N_GEN; i++) {
        zero.u[i] = 0.0;
    }
    for (i = 0; i < PS_N_JOINT; i++) {
        zero.joint_torque_Nm[i] = 0.0;
    }
    zero.brake_torque_Nm = 0.0;
    rc = end_eval(sim, &zero, &ev);
    if (rc != PS_OK) {
        return rc;
    }
    sim->energy0_J = ev.energy_J;
    fill_outputs(sim, &ev, 0.0, 0u, &sim->out);
    if (!outputs_finite(&sim->out)) {
        return PS_ERR_NONFINITE;
    }
    sim->state = STATE_RUN;
    return PS_OK;
}

static int same_feedthrough(const ps_sim *sim, const ps_inputs *in)
{
    int i;
    for (i = 0; i < PS_N_JOINT; i++) {
        if (!(sim->end_torque_Nm[i] == in->joint_torque_Nm[i])) {
            return 0;
        }
    }
    return sim->end_brake_Nm == in->brake_torque_Nm;
}

static int fail(ps_sim *sim, int rc)
{
    sim->state = STATE_FAILED;
    sim->fail_step = sim->step + 1;
    sim->fail_code = rc;
    return rc;
}

int ps_sim_step(ps_sim *sim, const ps_inputs *in, ps_outputs *out)
{
    ps_model *m;
    rhs_ctx ctx;
    ps_model_eval ev;
    ps_outputs o;
    const double *k1 = NULL;
    double e_before, drift;
    int rc, i;
    if (sim == NULL || in == NULL) {
        return PS_ERR_ARG;
    }
    if (sim->state != STATE_RUN) {
        return PS_ERR_STATE;
    }
    rc = check_inputs(in);
    if (rc != PS_OK) {
        return rc;
    }
    m = &sim->model;
    if (sim->end_valid && same_feedthrough(sim, in)) {
        /* the excitations only enter the activation rates */
        for (i = 0; i < PS_N_GEN; i++) {
            sim->xdot_end[m->x_act + i] = ps_activation_rate(
                sim->x[m->x_act + i], in->u[i], m->p.tau_act_s, m->p.tau_deact_s);
        }
        k1 = sim->xdot_end;
    }
    ctx.m = m;
    ctx.in = in;
    rc = ps_rk_step(sim->tableau, &sim->rk, rhs, &ctx, sim->dt_s, sim->x, (size_t)m->nx, k1);
    if (rc != PS_OK) {
        return fail(sim, rc);
    }
    {
        /* one test: any NaN or infinity makes the sum non-finite */
        double sum = 0.0;
        for (i = 0; i < m->nx; i++) {
            sum += sim->x[i];
        }
        if (!ps_isfinite(sum)) {
            return fail(sim, PS_ERR_NONFINITE);
        }
    }
    rc = ps_model_project_ex(m, sim->x, &drift, &e_before);
    if (rc != PS_OK) {
        return fail(sim, rc);
    }
    rc = end_eval(sim, in, &ev);
    if (rc == PS_OK) {
        rc = ps_model_ground_check(m, sim->x); /* tipped over: outside the model */
    }
    if (rc != PS_OK) {
        return fail(sim, rc);
    }
    sim->proj_energy_J += ev.energy_J - e_before;
    /* a finite state can still give non-finite outputs (an energy or a
     * distance that overflows): the step fails there, the outputs of the
     * previous step stay in sim->out */
    fill_outputs(sim, &ev, drift, sim->step + 1u, &o);
    if (!outputs_finite(&o)) {
        return fail(sim, PS_ERR_NONFINITE);
    }
    sim->step++;
    sim->out = o;
    if (out != NULL) {
        *out = sim->out;
    }
    return PS_OK;
}

void ps_sim_terminate(ps_sim *sim)
{
    if (sim != NULL) {
        sim->state = STATE_OFF;
        sim->end_valid = 0;
    }
}

const ps_outputs *ps_sim_outputs(const ps_sim *sim)
{
    return sim != NULL ? &sim->out : NULL;
}
