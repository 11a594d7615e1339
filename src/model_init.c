/*
 * model_init.c - ps_model_init(): coordinate layout and constant data of
 * the three model kinds.
 */
#include "model_internal.h"
#include "pedalsim/error.h"

static void layout(ps_model *m)
{
    int h;
    m->q_x = m->q_z = m->q_pitch = m->q_rear = m->q_front = -1;
    switch (m->kind) {
    case PS_MODEL_TRACK:
        m->q_x = 0;
        m->q_z = 1;
        m->q_pitch = 2;
        m->q_crank = 3;
        m->q_rear = 4;
        m->q_front = 5;
        h = 6;
        break;
    case PS_MODEL_TRAINER:
        m->q_crank = 0;
        m->q_rear = 1;
        h = 2;
        break;
    case PS_MODEL_ERGOMETER:
    default:
        m->q_crank = 0;
        h = 1;
        break;
    }
    m->nh = h;
    m->q_leg[0] = h;
    m->q_leg[1] = h + 3;
    m->nq = h + 6;
    m->ng = m->q_rear >= 0 ? 1 : 0;
    m->nc = 4 + m->ng;
    m->x_q = 0;
    m->x_qd = m->nq;
    if (m->kind == PS_MODEL_TRACK) {
        m->x_tyre = 2 * m->nq;
        m->x_act = m->x_tyre + 2;
    } else {
        m->x_tyre = -1;
        m->x_act = 2 * m->nq;
    }
    m->x_quad = m->x_act + PS_N_GEN;
    m->nx = m->x_quad + PS_N_QUAD;
}

static void tyre_from_params(const ps_params *p, ps_tyre_params *t)
{
    int losses = p->losses_enable != 0.0;
    t->k_N_m = p->tyre_kz_N_m;
    t->c_Ns_m = losses ? p->tyre_cz_Ns_m : 0.0;
    t->damping_ramp_m = p->tyre_damp_ramp_m;
    t->B = p->tyre_mf_b;
    t->C = p->tyre_mf_c;
    t->D = p->tyre_mf_d;
    t->E = p->tyre_mf_e;
    t->kappa_max = p->tyre_kappa_max;
    t->sigma_m = p->tyre_relax_m;
    t->v_low_m_s = p->tyre_v_low_m_s;
    t->vlow_damping_s_m = losses ? p->tyre_vlow_damping_s_m : 0.0;
}

int ps_model_init(ps_model *m, const ps_params *p, ps_model_kind kind)
{
    int rc, i;
    const ps_derived *d;
    ps_tyre_params tyre;
    ps_anderson_coef anderson[PS_N_EXERTION];
    if (m == NULL || p == NULL) {
        return PS_ERR_ARG;
    }
    if (kind != PS_MODEL_ERGOMETER && kind != PS_MODEL_TRACK && kind != PS_MODEL_TRAINER) {
        return PS_ERR_ARG;
    }
    /* every check before *m is written: a refused set is no half-built model */
    rc = ps_params_check(p, NULL);
    if (rc != PS_OK) {
        return rc;
    }
    tyre_from_params(p, &tyre);
    if (kind == PS_MODEL_TRACK) {
        rc = ps_tyre_params_check(&tyre);
        if (rc != PS_OK) {
            return rc;
        }
        if (p->wheel_radius_m > p->tyre_free_radius_m) {
            return PS_ERR_RANGE; /* a rolling radius beyond the unloaded one */
        }
    }
    for (i = 0; i < PS_N_EXERTION; i++) {
        anderson[i].c1 = p->anderson[i].c1;
        anderson[i].c2 = p->anderson[i].c2;
        anderson[i].c3 = p->anderson[i].c3_rad;
        anderson[i].c4 = p->anderson[i].c4_rad_s;
        anderson[i].c5 = p->anderson[i].c5_rad_s;
        anderson[i].c6 = p->anderson[i].c6_s_rad;
        rc = ps_anderson_check(&anderson[i], p->strength_scale, p->velocity_scale);
        if (rc != PS_OK) {
            return rc;
        }
    }
    rc = ps_activation_check(p->tau_act_s, p->tau_deact_s);
    if (rc != PS_OK) {
        return rc;
    }
    m->kind = kind;
    m->p = *p;
    ps_params_derive(p, &m->d);
    d = &m->d;
    layout(m);
    m->tyre = tyre;
    for (i = 0; i < PS_N_EXERTION; i++) {
        m->anderson[i] = anderson[i];
    }

    m->l1 = d->thigh_length_m;
    m->l2 = d->shank_length_m;
    m->c1 = d->thigh_com_m;
    m->c2 = d->shank_com_m;
    m->m1 = d->thigh_mass_kg;
    m->m2 = d->shank_mass_kg;
    m->m3 = d->foot_mass_kg;
    m->i1 = d->thigh_inertia_kgm2;
    m->i2 = d->shank_inertia_kgm2;
    m->i3 = d->foot_inertia_kgm2;
    m->w1 = m->m1 * m->c1 + (m->m2 + m->m3) * m->l1;
    m->w2 = m->m2 * m->c2 + m->m3 * m->l2;
    m->hip[0] = p->hip_x_m;
    m->hip[1] = p->hip_z_m;
    m->hat[0] = d->hat_com_x_m;
    m->hat[1] = d->hat_com_z_m;
    m->pedal[0] = p->foot_pedal_x_m;
    m->pedal[1] = p->foot_pedal_z_m;
    m->fcom[0] = p->foot_com_x_m;
    m->fcom[1] = p->foot_com_z_m;
    m->j11 = m->m1 * m->c1 * m->c1 + (m->m2 + m->m3) * m->l1 * m->l1 + m->i1;
    m->j22 = m->m2 * m->c2 * m->c2 + m->m3 * m->l2 * m->l2 + m->i2;
    m->j33 = m->m3 * (m->fcom[0] * m->fcom[0] + m->fcom[1] * m->fcom[1]) + m->i3;
    m->hip_ref_rad = p->trunk_angle_rad - PS_PI;
    m->mgh = d->mgh_Nm;
    m->eta = p->losses_enable != 0.0 ? p->drive_efficiency : 1.0;

    m->crank_inertia = p->crank_inertia_kgm2;
    m->rear_inertia = 0.0;
    m->front_inertia = 0.0;
    m->chassis_m = 0.0;
    m->chassis_s[0] = m->chassis_s[1] = 0.0;
    m->chassis_j = 0.0;
    m->axle[0][0] = p->rear_axle_x_m;
    m->axle[0][1] = p->rear_axle_z_m;
    m->axle[1][0] = p->front_axle_x_m;
    m->axle[1][1] = p->front_axle_z_m;
    switch (kind) {
    case PS_MODEL_ERGOMETER:
        m->crank_inertia += p->ergo_inertia_kgm2;
        break;
    case PS_MODEL_TRAINER:
        /* Direct-drive trainer: the rear wheel is off, the cassette sits on
         * the trainer's axle; trainer_inertia_kgm2 is everything spinning
         * with that axle (flywheel, rotor, cassette). */
        m->rear_inertia = p->trainer_inertia_kgm2;
        break;
    case PS_MODEL_TRACK:
    default:
        m->rear_inertia = p->rear_wheel_inertia_kgm2;
        m->front_inertia = p->front_wheel_inertia_kgm2;
        m->chassis_m = d->chassis_mass_kg;
        m->chassis_s[0] = d->chassis_mass_kg * d->chassis_com_x_m;
        m->chassis_s[1] = d->chassis_mass_kg * d->chassis_com_z_m;
        m->chassis_j = d->chassis_inertia_kgm2 +
                       d->chassis_mass_kg * (d->chassis_com_x_m * d->chassis_com_x_m +
                                             d->chassis_com_z_m * d->chassis_com_z_m);
        break;
    }
    return PS_OK;
}

static int name_eq(const char *a, const char *b)
{
    while (*a != '\0' && *a == *b) {
        a++;
        b++;
    }
    return *a == *b;
}

int ps_model_kind_from_name(const char *name)
{
    if (name == NULL) {
        return -1;
    }
    if (name_eq(name, "ergometer")) {
        return PS_MODEL_ERGOMETER;
    }
    if (name_eq(name, "track")) {
        return PS_MODEL_TRACK;
    }
    if (name_eq(name, "trainer")) {
        return PS_MODEL_TRAINER;
    }
    return -1;
}
