/*
 * optimize_eval.c - simulate and score one excitation policy (contract in
 * optimize_eval.h).
 */
#include "optimize_eval.h"

#include <math.h>
#include <string.h>

#include "pedalsim/error.h"
#include "pedalsim/table.h"

/* the joint count as a size (the macro multiplies ints) */
#define N_JOINT ((size_t)PS_N_JOINT)

#define DEG (3.14159265358979323846 / 180.0)

/* Physiological joint ranges (rad), from the normal values of the Merck
 * Manual Professional Version, "Normal Values for Range of Motion of
 * Joints" (Merck Sharp & Dohme, table 1):
 *   hip: flexion 0..125 deg, hyperextension 15 deg. The model's hip angle is
 *     the thigh's angle to the trunk line (docs/conventions.md), and the trunk is
 *     fixed at 45 deg forward lean; a seated rider reaches that lean partly
 *     by flexing the lumbar spine, so the thigh-trunk angle includes some
 *     spinal flexion on top of the pelvis-femur (clinical) angle. The upper
 *     bound is therefore 125 + 10 = 135 deg;
 *   knee: flexion 0..130 deg, here from 10 deg (the straight knee is the leg
 *     loop's singular configuration, docs/model.md section 8);
 *   ankle: dorsiflexion 0..20 deg, plantarflexion 0..50 deg. */
void ps_opt_joint_bounds(double lo_rad[PS_N_JOINT_PER_SIDE], double hi_rad[PS_N_JOINT_PER_SIDE])
{
    lo_rad[PS_JOINT_HIP] = -15.0 * DEG;
    hi_rad[PS_JOINT_HIP] = 135.0 * DEG;
    lo_rad[PS_JOINT_KNEE] = 10.0 * DEG;
    hi_rad[PS_JOINT_KNEE] = 130.0 * DEG;
    lo_rad[PS_JOINT_ANKLE] = -50.0 * DEG;
    hi_rad[PS_JOINT_ANKLE] = 20.0 * DEG;
}

void ps_opt_problem_init(ps_opt_problem *pb, const ps_params *p, ps_model_kind model,
                         double dt_s, double duration_s)
{
    memset(pb, 0, sizeof *pb);
    pb->base = *p;
    pb->model = model;
    pb->dt_s = dt_s;
    pb->rk_method = PS_RK_RK4;
    pb->n_steps = (uint32_t)floor(duration_s / dt_s + 0.5);
    ps_opt_joint_bounds(pb->joint_lo_rad, pb->joint_hi_rad);
    pb->penalty1_m = 1000.0;
    pb->penalty_m = 2000.0;
    pb->fail_penalty_m = 1e6;
}

static void record(const ps_opt_trace *tr, uint32_t k, const ps_outputs *o)
{
    int i;
    if (tr->act != NULL) {
        for (i = 0; i < PS_N_GEN; i++) {
            tr->act[(size_t)k * PS_N_GEN + (size_t)i] = o->activation[i];
        }
    }
    if (tr->torque_Nm != NULL) {
        for (i = 0; i < PS_N_JOINT; i++) {
            tr->torque_Nm[(size_t)k * N_JOINT + (size_t)i] = o->active_torque_Nm[i];
        }
    }
    if (tr->joint_rad != NULL) {
        for (i = 0; i < PS_N_JOINT; i++) {
            tr->joint_rad[(size_t)k * N_JOINT + (size_t)i] = o->joint_angle_rad[i];
        }
    }
    if (tr->crank_rad != NULL) {
        tr->crank_rad[k] = o->crank_angle_rad;
    }
    if (tr->cadence_rpm != NULL) {
        tr->cadence_rpm[k] = o->cadence_rpm;
    }
    if (tr->crank_torque_Nm != NULL) {
        tr->crank_torque_Nm[k] = o->crank_torque_total_Nm;
    }
    if (tr->power_W != NULL) {
        tr->power_W[k] = o->crank_power_W;
    }
    if (tr->distance_m != NULL) {
        tr->distance_m[k] = o->distance_m;
    }
}

static double excess(const ps_opt_problem *pb, const ps_outputs *o, double *max_ex, double *lin)
{
    double s = 0.0, l = 0.0;
    int i;
    for (i = 0; i < PS_N_JOINT; i++) {
        const int j = i % PS_N_JOINT_PER_SIDE;
        const double a = o->joint_angle_rad[i];
        double e = 0.0;
        if (a < pb->joint_lo_rad[j]) {
            e = pb->joint_lo_rad[j] - a;
        } else if (a > pb->joint_hi_rad[j]) {
            e = a - pb->joint_hi_rad[j];
        }
        if (e > *max_ex) {
            *max_ex = e;
        }
        s += e * e;
        l += e;
    }
    *lin += l;
    return s;
}

/* The energy books (optimize_eval.h): balanced within 2 % of the work
 * done, at least 2 J. */
static int energy_ok(const ps_outputs *o)
{
    return fabs(o->energy_residual_J) <= 0.02 * fmax(fabs(o->work_in_J), 100.0);
}

/* Numerically unstable (at a coarse dt): not a valid trajectory. */
static int energy_fail(const ps_opt_problem *pb, const ps_outputs *o, uint64_t step,
                       ps_opt_result *r)
{
    r->energy_residual_J = o->energy_residual_J;
    r->fail_code = PS_ERR_RANGE;
    r->fail_step = step;
    r->distance_m = o->distance_m;
    r->score = -pb->fail_penalty_m;
    return PS_OK;
}

void ps_opt_result_at(const ps_opt_problem *pb, const ps_opt_snapshot *s, ps_opt_result *r)
{
    double max_ex = s->max_ex, viol1 = s->viol1, viol;
    memset(r, 0, sizeof *r);
    r->end_crank_rad = s->o.crank_angle_rad;
    r->end_rate_rad_s = s->o.crank_rate_rad_s;
    r->energy_residual_J = s->o.energy_residual_J;
    if (!energy_ok(&s->o)) {
        (void)energy_fail(pb, &s->o, s->k, r);
        return;
    }
    viol = s->viol + excess(pb, &s->o, &max_ex, &viol1);
    r->distance_m = s->o.distance_m;
    r->violation = viol * pb->dt_s;
    r->violation1 = viol1 * pb->dt_s;
    r->max_excess_rad = max_ex;
    {
        const double pen = pb->penalty1_m * r->violation1 + pb->penalty_m * r->violation;
        if (pen < PS_OPT_PENALTY_SOFT_M) {
            /* the two terms subtracted one by one, as always (the same
             * bits as before the tail existed) */
            r->score =
                r->distance_m - pb->penalty1_m * r->violation1 - pb->penalty_m * r->violation;
        } else {
            r->score = r->distance_m - ps_opt_penalty_m(pen);
        }
    }
}

double ps_opt_penalty_m(double p)
{
    const double span = PS_OPT_PENALTY_CAP_M - PS_OPT_PENALTY_SOFT_M;
    if (p < PS_OPT_PENALTY_SOFT_M) {
        return p;
    }
    if (!(p <= HUGE_VAL)) { /* NaN: the most */
        return PS_OPT_PENALTY_CAP_M;
    }
    return PS_OPT_PENALTY_SOFT_M - span * expm1(-(p - PS_OPT_PENALTY_SOFT_M) / span);
}

const char *ps_opt_fail_name(int fail_code)
{
    return fail_code == PS_ERR_RANGE ? "energy balance broken or the speed / cadence limit passed"
                                     : ps_strerror(fail_code);
}

double ps_opt_fail_score(const ps_opt_problem *pb, double distance_m, double v1, double v2)
{
    /* the failing step's state can be anything (a blow-up at a coarse dt
     * reaches 1e30 m, or NaN) */
    const double d = distance_m > PS_OPT_FAIL_DISTANCE_M
                         ? PS_OPT_FAIL_DISTANCE_M
                         : (distance_m >= -PS_OPT_FAIL_DISTANCE_M ? distance_m
                                                                  : -PS_OPT_FAIL_DISTANCE_M);
    const double s = d - pb->fail_penalty_m - pb->penalty1_m * v1 - pb->penalty_m * v2;
    return s == s ? s : -HUGE_VAL; /* NaN violations: the lowest */
}

int ps_opt_evaluate(const ps_opt_problem *pb, const ps_policy *pol, ps_opt_result *r,
                    const ps_opt_trace *trace)
{
    return ps_opt_evaluate_from(pb, pol, NULL, NULL, r, trace);
}

int ps_opt_evaluate_from(const ps_opt_problem *pb, const ps_policy *pol,
                         const ps_opt_snapshot *from, ps_opt_snapshot *save, ps_opt_result *r,
                         const ps_opt_trace *trace)
{
    ps_opt_snapshot s;
    ps_opt_result none;
    ps_inputs in;
    uint32_t k;
    int rc, g;
    const uint32_t save_k = save != NULL ? save->k : 0u;
    const int stop_at_save = r == NULL; /* only the snapshot is wanted */

    if (r == NULL) {
        if (save == NULL) {
            return PS_ERR_ARG;
        }
        r = &none;
    }
    memset(r, 0, sizeof *r);
    if (save != NULL) {
        save->k = PS_OPT_NO_SNAPSHOT; /* until the run gets there */
    }
    if (from != NULL) {
        s = *from;
    } else {
        ps_params p = pb->base;
        p.init_foot_angle_r_rad = pol->foot_r_rad;
        p.init_foot_angle_l_rad = pol->foot_l_rad;
        rc = ps_sim_init(&s.sim, &p, pb->model, pb->dt_s, pb->rk_method);
        if (rc != PS_OK) {
            r->score = -pb->fail_penalty_m;
            r->fail_code = rc;
            return rc;
        }
        s.o = *ps_sim_outputs(&s.sim);
        s.k = 0;
        s.viol = 0.0;
        s.viol1 = 0.0;
        s.max_ex = 0.0;
    }
    memset(&in, 0, sizeof in);
    for (k = s.k; k < pb->n_steps; k++) {
        if (save != NULL && k == save_k) {
            *save = s; /* the state before step k: what a resumed run starts from */
            save->k = k;
            if (stop_at_save) {
                return PS_OK;
            }
        }
        if (trace != NULL) {
            record(trace, k, &s.o);
        }
        s.viol += excess(pb, &s.o, &s.max_ex, &s.viol1);
        ps_policy_u(pol, s.o.t_s, s.o.crank_angle_rad, s.o.crank_rate_rad_s, in.u);
        if (pb->quantize_u) {
            ps_policy_quantize(in.u);
        }
        if (trace != NULL && trace->u_q != NULL) {
            for (g = 0; g < PS_N_GEN; g++) {
                trace->u_q[(size_t)k * PS_N_GEN + (size_t)g] =
                    (uint16_t)floor(in.u[g] * PS_TABLE_U_SCALE + 0.5);
            }
        }
        rc = ps_sim_step(&s.sim, &in, &s.o);
        if (rc == PS_OK && (!(fabs(s.o.speed_m_s) <= PS_OPT_MAX_SPEED_M_S) ||
                            !(fabs(s.o.cadence_rpm) <= PS_OPT_MAX_CADENCE_RPM))) {
            rc = PS_ERR_RANGE; /* implausible: a numerical blow-up */
        }
        if (rc == PS_OK && (k & (PS_OPT_ENERGY_EVERY - 1u)) == PS_OPT_ENERGY_EVERY - 1u &&
            !energy_ok(&s.o)) {
            return energy_fail(pb, &s.o, k + 1u, r); /* no need to run to the end */
        }
        if (rc != PS_OK) {
            r->fail_code = rc;
            r->fail_step = (uint64_t)k + 1u;
            r->end_crank_rad = s.o.crank_angle_rad;
            r->end_rate_rad_s = s.o.crank_rate_rad_s;
            r->distance_m = s.o.distance_m;
            r->violation = s.viol * pb->dt_s;
            r->violation1 = s.viol1 * pb->dt_s;
            r->max_excess_rad = s.max_ex;
            r->score = ps_opt_fail_score(pb, s.o.distance_m, r->violation1, r->violation);
            return PS_OK;
        }
    }
    if (trace != NULL) {
        record(trace, pb->n_steps, &s.o);
    }
    s.k = pb->n_steps;
    ps_opt_result_at(pb, &s, r);
    return PS_OK;
}
