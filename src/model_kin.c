/*
 * model_kin.c - kinematics and mass matrix of the model: leg loops, the
 * structured mass matrix (leg blocks, leg-base coupling, hub block), the
 * velocity-product and gravity generalised forces, energy.
 *
 * Notation (frame coordinates, v_perp = (-v_z, v_x)): per leg the thigh,
 * shank and foot angles a1, a2, a3; COMs p1 = hip + c1 e1, p2 = knee + c2 e2,
 * p3 = ankle + R(a3) f. Track: world point = r_BB + R(pitch) p, so
 * d p_world / d a_k = R (lever_k)_perp and d/d pitch = R p_perp; with
 * rates w_k = pitch' + a_k' the velocity-product accelerations (frame
 * coordinates) are b = -pitch'^2 hip - sum_k w_k^2 lever_k, and the
 * generalised forces -sum m J^T b, gravity -g sum m dz/dq.
 */
#include "model_internal.h"
#include "pedalsim/error.h"
#include "pedalsim/math.h"

static double cross2(const double a[2], const double b[2])
{
    return a[0] * b[1] - a[1] * b[0];
}

static double dot2(const double a[2], const double b[2])
{
    return a[0] * b[0] + a[1] * b[1];
}

void ps_model_leg_kin(const ps_model *m, int side, const double *q, const double *qd,
                      const double crank_sc[2], ps_leg_kin *k)
{
    const int i0 = m->q_leg[side];
    double sc[4][2];
    ps_sincos(q[i0], &sc[0][0], &sc[0][1]);
    ps_sincos(q[i0 + 1], &sc[1][0], &sc[1][1]);
    ps_sincos(q[i0 + 2], &sc[2][0], &sc[2][1]);
    if (crank_sc != NULL) {
        sc[3][0] = crank_sc[0];
        sc[3][1] = crank_sc[1];
    } else {
        ps_sincos(q[m->q_crank], &sc[3][0], &sc[3][1]);
    }
    ps_model_leg_kin_sc(m, side, qd, (const double(*)[2])sc, k);
}

void ps_model_leg_kin_sc(const ps_model *m, int side, const double *qd,
                         const double sc[4][2], ps_leg_kin *k)
{
    const int i0 = m->q_leg[side];
    const double sg = side == 0 ? 1.0 : -1.0;
    const double lc = m->p.crank_length_m;
    const double s3 = sc[2][0], c3 = sc[2][1], st = sc[3][0], ct = sc[3][1];
    k->e1[0] = sc[0][1];
    k->e1[1] = sc[0][0];
    k->e2[0] = sc[1][1];
    k->e2[1] = sc[1][0];
    k->s3 = s3;
    k->c3 = c3;
    k->st = st;
    k->ct = ct;
    k->gp[0] = c3 * m->pedal[0] - s3 * m->pedal[1];
    k->gp[1] = s3 * m->pedal[0] + c3 * m->pedal[1];
    k->gc[0] = c3 * m->fcom[0] - s3 * m->fcom[1];
    k->gc[1] = s3 * m->fcom[0] + c3 * m->fcom[1];
    k->knee[0] = m->hip[0] + m->l1 * k->e1[0];
    k->knee[1] = m->hip[1] + m->l1 * k->e1[1];
    k->ankle[0] = k->knee[0] + m->l2 * k->e2[0];
    k->ankle[1] = k->knee[1] + m->l2 * k->e2[1];
    k->pin[0] = k->ankle[0] + k->gp[0];
    k->pin[1] = k->ankle[1] + k->gp[1];
    k->pc[0] = sg * lc * st;
    k->pc[1] = sg * lc * ct;
    k->dpc[0] = sg * lc * ct;
    k->dpc[1] = -sg * lc * st;
    k->p[0][0] = m->hip[0] + m->c1 * k->e1[0];
    k->p[0][1] = m->hip[1] + m->c1 * k->e1[1];
    k->p[1][0] = k->knee[0] + m->c2 * k->e2[0];
    k->p[1][1] = k->knee[1] + m->c2 * k->e2[1];
    k->p[2][0] = k->ankle[0] + k->gc[0];
    k->p[2][1] = k->ankle[1] + k->gc[1];
    k->jl[0][0] = -m->l1 * k->e1[1];
    k->jl[1][0] = m->l1 * k->e1[0];
    k->jl[0][1] = -m->l2 * k->e2[1];
    k->jl[1][1] = m->l2 * k->e2[0];
    k->jl[0][2] = -k->gp[1];
    k->jl[1][2] = k->gp[0];
    k->jc[0] = -k->dpc[0];
    k->jc[1] = -k->dpc[1];
    k->phi[0] = k->pin[0] - k->pc[0];
    k->phi[1] = k->pin[1] - k->pc[1];
    if (qd != NULL) {
        const double r1 = qd[i0], r2 = qd[i0 + 1], r3 = qd[i0 + 2], w = qd[m->q_crank];
        int i;
        for (i = 0; i < 2; i++) {
            k->phid[i] = k->jl[i][0] * r1 + k->jl[i][1] * r2 + k->jl[i][2] * r3 + k->jc[i] * w;
            k->bias[i] = -m->l1 * k->e1[i] * r1 * r1 - m->l2 * k->e2[i] * r2 * r2 -
                         k->gp[i] * r3 * r3 + k->pc[i] * w * w;
        }
    } else {
        k->phid[0] = k->phid[1] = 0.0;
        k->bias[0] = k->bias[1] = 0.0;
    }
}

/* Leg blocks, couplings and velocity/gravity forces of one leg. Adds the
 * leg's first moment, sum m|p|^2 + I and the bias-force sums to the totals. */
static void assemble_leg(const ps_model *m, int side, const double *qd, double w0,
                         ps_model_sys *s, double bsum[2], double *jp)
{
    const ps_leg_kin *k = &s->leg[side];
    const int i0 = m->q_leg[side];
    const double g = m->p.gravity_m_s2;
    const double sp = s->sp, cp = s->cp;
    double (*a)[3] = s->a[side];
    double lev[3][2]; /* lever of each angle for the distal bodies: l1 e1, l2 e2, gc */
    double d[3][2];   /* sum of m * lever over the bodies each angle moves */
    double b[3][2];   /* velocity-product accelerations of the three COMs */
    double base[2], w1, w2, w3;
    int i, j;

    a[0][0] = m->j11;
    a[1][1] = m->j22;
    a[2][2] = m->j33;
    a[0][1] = a[1][0] = m->w2 * m->l1 * dot2(k->e1, k->e2);
    a[0][2] = a[2][0] = m->m3 * m->l1 * dot2(k->e1, k->gc);
    a[1][2] = a[2][1] = m->m3 * m->l2 * dot2(k->e2, k->gc);

    lev[0][0] = m->l1 * k->e1[0];
    lev[0][1] = m->l1 * k->e1[1];
    lev[1][0] = m->l2 * k->e2[0];
    lev[1][1] = m->l2 * k->e2[1];
    lev[2][0] = k->gc[0];
    lev[2][1] = k->gc[1];
    d[0][0] = m->w1 * k->e1[0];
    d[0][1] = m->w1 * k->e1[1];
    d[1][0] = m->w2 * k->e2[0];
    d[1][1] = m->w2 * k->e2[1];
    d[2][0] = m->m3 * k->gc[0];
    d[2][1] = m->m3 * k->gc[1];

    w1 = w0 + qd[i0];
    w2 = w0 + qd[i0 + 1];
    w3 = w0 + qd[i0 + 2];
    base[0] = -w0 * w0 * m->hip[0];
    base[1] = -w0 * w0 * m->hip[1];
    for (i = 0; i < 2; i++) {
        b[0][i] = base[i] - w1 * w1 * m->c1 * k->e1[i];
        b[1][i] = base[i] - w1 * w1 * lev[0][i] - w2 * w2 * m->c2 * k->e2[i];
        b[2][i] = base[i] - w1 * w1 * lev[0][i] - w2 * w2 * lev[1][i] - w3 * w3 * lev[2][i];
    }
    /* velocity-product forces on the leg angles */
    {
        double ce1[2], ce2[2];
        ce1[0] = m->c1 * k->e1[0];
        ce1[1] = m->c1 * k->e1[1];
        ce2[0] = m->c2 * k->e2[0];
        ce2[1] = m->c2 * k->e2[1];
        s->q[i0] -= m->m1 * cross2(ce1, b[0]) + m->m2 * cross2(lev[0], b[1]) +
                    m->m3 * cross2(lev[0], b[2]);
        s->q[i0 + 1] -= m->m2 * cross2(ce2, b[1]) + m->m3 * cross2(lev[1], b[2]);
        s->q[i0 + 2] -= m->m3 * cross2(lev[2], b[2]);
    }
    /* gravity on the leg angles: -g * z-component of R (d_k)_perp = -g (R d_k)_x */
    for (j = 0; j < 3; j++) {
        s->q[i0 + j] -= g * (cp * d[j][0] - sp * d[j][1]);
    }
    if (m->q_pitch >= 0) {
        const double ms[3] = {m->m1, m->m2, m->m3};
        double (*c)[3] = s->c[side];
        double mp[3][2];
        double wv[2];
        for (j = 0; j < 3; j++) {
            mp[j][0] = ms[j] * k->p[j][0];
            mp[j][1] = ms[j] * k->p[j][1];
        }
        /* coupling with x, z (through R^T e_x, R^T e_z) */
        for (j = 0; j < 3; j++) {
            wv[0] = -d[j][1];
            wv[1] = d[j][0];
            c[j][0] = cp * wv[0] - sp * wv[1];
            c[j][1] = sp * wv[0] + cp * wv[1];
        }
        /* coupling with pitch: sum m p . lever + own inertia */
        c[0][2] = m->c1 * dot2(mp[0], k->e1) + dot2(mp[1], lev[0]) + dot2(mp[2], lev[0]) + m->i1;
        c[1][2] = m->c2 * dot2(mp[1], k->e2) + dot2(mp[2], lev[1]) + m->i2;
        c[2][2] = dot2(mp[2], lev[2]) + m->i3;
        for (j = 0; j < 3; j++) {
            s->s_tot[0] += mp[j][0];
            s->s_tot[1] += mp[j][1];
            bsum[0] += ms[j] * b[j][0];
            bsum[1] += ms[j] * b[j][1];
            *jp += dot2(mp[j], k->p[j]);
            /* pitch velocity-product force: -sum m cross(p, b) */
            s->q[m->q_pitch] -= cross2(mp[j], b[j]);
        }
        *jp += m->i1 + m->i2 + m->i3;
    } else {
        for (j = 0; j < 3; j++) {
            const double f = j == 0 ? m->m1 : (j == 1 ? m->m2 : m->m3);
            s->s_tot[0] += f * k->p[j][0];
            s->s_tot[1] += f * k->p[j][1];
        }
    }
}

void ps_model_assemble(const ps_model *m, const double *q, const double *qd, ps_model_sys *s)
{
    const int nh = m->nh;
    const double g = m->p.gravity_m_s2;
    double w0 = 0.0, bsum[2] = {0.0, 0.0}, jp = 0.0, sc[2];
    int i, j, side;

    for (i = 0; i < m->nq; i++) {
        s->q[i] = 0.0;
    }
    for (i = 0; i < nh; i++) {
        for (j = 0; j < nh; j++) {
            s->mhh[i][j] = 0.0;
        }
    }
    if (m->q_pitch >= 0) {
        ps_sincos(q[m->q_pitch], &s->sp, &s->cp);
        w0 = qd[m->q_pitch];
    } else {
        s->sp = 0.0;
        s->cp = 1.0;
    }
    s->s_tot[0] = m->chassis_s[0];
    s->s_tot[1] = m->chassis_s[1];
    s->m_tot = m->chassis_m + 2.0 * (m->m1 + m->m2 + m->m3);
    ps_sincos(q[m->q_crank], &sc[0], &sc[1]);
    for (side = 0; side < PS_N_SIDE; side++) {
        ps_model_leg_kin(m, side, q, qd, sc, &s->leg[side]);
        assemble_leg(m, side, qd, w0, s, bsum, &jp);
    }

    s->mhh[m->q_crank][m->q_crank] = m->crank_inertia;
    if (m->q_rear >= 0) {
        s->mhh[m->q_rear][m->q_rear] = m->rear_inertia;
        s->phig = q[m->q_rear] - m->p.gear_ratio * q[m->q_crank];
        s->phigd = qd[m->q_rear] - m->p.gear_ratio * qd[m->q_crank];
    } else {
        s->phig = 0.0;
        s->phigd = 0.0;
    }
    if (m->q_pitch >= 0) {
        const int ix = m->q_x, iz = m->q_z, ip = m->q_pitch;
        const double sp = s->sp, cp = s->cp;
        const double sx = s->s_tot[0], sz = s->s_tot[1];
        s->mhh[m->q_front][m->q_front] = m->front_inertia;
        s->mhh[ix][ix] = s->m_tot;
        s->mhh[iz][iz] = s->m_tot;
        s->mhh[ix][ip] = s->mhh[ip][ix] = -cp * sz - sp * sx;
        s->mhh[iz][ip] = s->mhh[ip][iz] = -sp * sz + cp * sx;
        s->mhh[ip][ip] = m->chassis_j + m->crank_inertia + m->rear_inertia + m->front_inertia + jp;
        s->mhh[m->q_crank][ip] = s->mhh[ip][m->q_crank] = -m->crank_inertia;
        s->mhh[m->q_rear][ip] = s->mhh[ip][m->q_rear] = -m->rear_inertia;
        s->mhh[m->q_front][ip] = s->mhh[ip][m->q_front] = -m->front_inertia;
        /* velocity-product forces of the rigid chassis and totals */
        bsum[0] -= w0 * w0 * m->chassis_s[0];
        bsum[1] -= w0 * w0 * m->chassis_s[1];
        s->q[ix] -= cp * bsum[0] - sp * bsum[1];
        s->q[iz] -= sp * bsum[0] + cp * bsum[1];
        s->q[iz] -= g * s->m_tot;
        s->q[ip] -= g * (cp * sx - sp * sz);
    }
}

double ps_model_kinetic(const ps_model *m, const ps_model_sys *s, const double *qd)
{
    double t = 0.0;
    int i, j, side;
    for (i = 0; i < m->nh; i++) {
        for (j = 0; j < m->nh; j++) {
            t += qd[i] * s->mhh[i][j] * qd[j];
        }
    }
    for (side = 0; side < PS_N_SIDE; side++) {
        const double *r = qd + m->q_leg[side];
        for (i = 0; i < 3; i++) {
            for (j = 0; j < 3; j++) {
                t += r[i] * s->a[side][i][j] * r[j];
            }
            if (m->q_pitch >= 0) {
                t += 2.0 * r[i] *
                     (s->c[side][i][0] * qd[m->q_x] + s->c[side][i][1] * qd[m->q_z] +
                      s->c[side][i][2] * qd[m->q_pitch]);
            }
        }
    }
    return 0.5 * t;
}

double ps_model_potential(const ps_model *m, const ps_model_sys *s, const double *q)
{
    const double g = m->p.gravity_m_s2;
    if (m->q_pitch >= 0) {
        return g * (s->m_tot * q[m->q_z] + s->sp * s->s_tot[0] + s->cp * s->s_tot[1]);
    }
    /* fixed frame: the legs only (the HAT does not move) */
    return g * s->s_tot[1];
}

double ps_model_smooth_sign(double w, double w0)
{
    return w / ps_sqrt(w * w + w0 * w0);
}

int ps_model_ground_check(const ps_model *m, const double *x)
{
    const double *q;
    double sp, cp, pts[6][2];
    int k;
    if (m->kind != PS_MODEL_TRACK) {
        return PS_OK;
    }
    q = x + m->x_q;
    ps_sincos(q[m->q_pitch], &sp, &cp);
    pts[0][0] = 0.0; /* the bottom bracket */
    pts[0][1] = 0.0;
    pts[1][0] = m->hip[0];
    pts[1][1] = m->hip[1];
    pts[2][0] = m->chassis_s[0] / m->chassis_m;
    pts[2][1] = m->chassis_s[1] / m->chassis_m;
    pts[3][0] = m->axle[0][0];
    pts[3][1] = m->axle[0][1];
    pts[4][0] = m->axle[1][0];
    pts[4][1] = m->axle[1][1];
    pts[5][0] = m->hat[0];
    pts[5][1] = m->hat[1];
    for (k = 0; k < 6; k++) {
        /* height above the track: the frame point rotated by the pitch */
        if (!(q[m->q_z] + sp * pts[k][0] + cp * pts[k][1] >= 0.0)) {
            return PS_ERR_GROUND;
        }
    }
    return PS_OK;
}
