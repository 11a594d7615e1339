/*
 * model_solve.c - the constrained equations of motion, solved by block
 * elimination (see model.h "Formulation"):
 *
 *   leg i:  A_i l_i'' + C_i b'' = Q_i + J_i^T lam_i,   J_i l_i'' + jc_i crank'' = g_i
 *   hub:    M_hh h'' + sum_i C_i^T l_i'' = Q_h + e_crank sum_i jc_i^T lam_i + jhat mu
 *   gear:   g^T h'' = g_g,   g = e_rear - G e_crank
 *
 * (b = the base coordinates x, z, pitch of the track model; C_i = 0 else.)
 *
 * Leg: A_i is the SPD mass matrix of a 3-link chain, inverted by cofactors;
 * S_i = J_i A_i^-1 J_i^T is 2x2 SPD while J_i has rank 2, which holds at the
 * straight knee too (the foot column stays independent). With
 * X = A^-1 J^T, T = X S^-1 and P = A^-1 - T X^T, the leg's solution for a
 * right-hand side (r1, r2) is l'' = P r1 + T r2, lam = S^-1 r2 - T^T r1.
 * Substituting into the hub rows leaves the hub's own Schur complement
 *   H = M_hh - sum_i [C_i^T P_i C_i,  C_i^T T_i jc_i;  sym,  -jc_i^T S_i^-1 jc_i]
 * (the last entry in the crank row/column), symmetric positive definite:
 * the effective mass of the hub coordinates with the legs riding along. It
 * is factored by Cholesky (size 1, 2 or 6). The gear multiplier follows from
 * one scalar equation per drive branch, because only jhat changes:
 *   mu = (g_g - g^T H^-1 b) / (g^T H^-1 jhat),  h'' = H^-1 (b + jhat mu).
 * Cost: ~1.3k flops for the track model, 3 divisions per leg + 6 + 3.
 */
#include "model_internal.h"
#include "pedalsim/error.h"
#include "pedalsim/math.h"

/* Inverse of the symmetric 3x3 matrix a by cofactors; returns
 * det / (a00 a11 a22), a measure of how far from singular it is. */
static double inv3_sym(const double a[3][3], double r[3][3])
{
    const double c00 = a[1][1] * a[2][2] - a[1][2] * a[1][2];
    const double c01 = a[0][2] * a[1][2] - a[0][1] * a[2][2];
    const double c02 = a[0][1] * a[1][2] - a[0][2] * a[1][1];
    const double c11 = a[0][0] * a[2][2] - a[0][2] * a[0][2];
    const double c12 = a[0][1] * a[0][2] - a[0][0] * a[1][2];
    const double c22 = a[0][0] * a[1][1] - a[0][1] * a[0][1];
    const double det = a[0][0] * c00 + a[0][1] * c01 + a[0][2] * c02;
    const double dd = a[0][0] * a[1][1] * a[2][2];
    double id;
    if (!(det > 0.0 && dd > 0.0)) {
        return 0.0;
    }
    id = 1.0 / det;
    r[0][0] = c00 * id;
    r[0][1] = r[1][0] = c01 * id;
    r[0][2] = r[2][0] = c02 * id;
    r[1][1] = c11 * id;
    r[1][2] = r[2][1] = c12 * id;
    r[2][2] = c22 * id;
    return det / dd;
}

/* Reduced leg operators. */
typedef struct {
    double pm[3][3]; /* P                     */
    double t[3][2];  /* T = A^-1 J^T S^-1     */
    double si[2][2]; /* S^-1                  */
} leg_ops;

static double leg_fail(leg_ops *o)
{
    int i, k;
    for (i = 0; i < 3; i++) {
        for (k = 0; k < 3; k++) {
            o->pm[i][k] = 0.0;
        }
        o->t[i][0] = o->t[i][1] = 0.0;
    }
    o->si[0][0] = o->si[0][1] = o->si[1][0] = o->si[1][1] = 0.0;
    return 0.0;
}

static double leg_reduce(const double a[3][3], const double j[2][3], leg_ops *o)
{
    double ai[3][3] = {{0.0}}, x[3][2], s00, s01, s11, det, rs, ra, id;
    int i, k;
    ra = inv3_sym(a, ai);
    if (!(ra > 0.0)) {
        return leg_fail(o);
    }
    for (i = 0; i < 3; i++) {
        for (k = 0; k < 2; k++) {
            x[i][k] = ai[i][0] * j[k][0] + ai[i][1] * j[k][1] + ai[i][2] * j[k][2];
        }
    }
    s00 = j[0][0] * x[0][0] + j[0][1] * x[1][0] + j[0][2] * x[2][0];
    s01 = j[0][0] * x[0][1] + j[0][1] * x[1][1] + j[0][2] * x[2][1];
    s11 = j[1][0] * x[0][1] + j[1][1] * x[1][1] + j[1][2] * x[2][1];
    det = s00 * s11 - s01 * s01;
    rs = (s00 > 0.0 && s11 > 0.0) ? det / (s00 * s11) : 0.0;
    if (!(rs > 0.0)) {
        return leg_fail(o);
    }
    id = 1.0 / det;
    o->si[0][0] = s11 * id;
    o->si[1][1] = s00 * id;
    o->si[0][1] = o->si[1][0] = -s01 * id;
    for (i = 0; i < 3; i++) {
        o->t[i][0] = x[i][0] * o->si[0][0] + x[i][1] * o->si[1][0];
        o->t[i][1] = x[i][0] * o->si[0][1] + x[i][1] * o->si[1][1];
    }
    for (i = 0; i < 3; i++) {
        for (k = i; k < 3; k++) {
            o->pm[i][k] = ai[i][k] - (o->t[i][0] * x[k][0] + o->t[i][1] * x[k][1]);
            o->pm[k][i] = o->pm[i][k];
        }
    }
    return rs < ra ? rs : ra;
}

/* In-place Cholesky of the symmetric positive definite n x n matrix h (lower
 * triangle used); returns min d_k / h_kk (0 if not positive definite). */
static double chol(double h[][PS_MODEL_MAX_HUB], int n, double inv_diag[])
{
    double rmin = 1.0;
    int i, j, k;
    for (k = 0; k < n; k++) {
        const double hkk = h[k][k];
        double d = hkk, r;
        for (j = 0; j < k; j++) {
            d -= h[k][j] * h[k][j];
        }
        r = hkk > 0.0 ? d / hkk : 0.0;
        if (!(r > 0.0)) {
            return 0.0;
        }
        if (r < rmin) {
            rmin = r;
        }
        h[k][k] = ps_sqrt(d);
        inv_diag[k] = 1.0 / h[k][k];
        for (i = k + 1; i < n; i++) {
            double v = h[i][k];
            for (j = 0; j < k; j++) {
                v -= h[i][j] * h[k][j];
            }
            h[i][k] = v * inv_diag[k];
        }
    }
    return rmin;
}

static void chol_solve(const double l[][PS_MODEL_MAX_HUB], int n, const double inv_diag[],
                       double b[])
{
    int i, j;
    for (i = 0; i < n; i++) {
        double v = b[i];
        for (j = 0; j < i; j++) {
            v -= l[i][j] * b[j];
        }
        b[i] = v * inv_diag[i];
    }
    for (i = n - 1; i >= 0; i--) {
        double v = b[i];
        for (j = i + 1; j < n; j++) {
            v -= l[j][i] * b[j];
        }
        b[i] = v * inv_diag[i];
    }
}

int ps_model_solve(const ps_model *m, const double *qd, ps_model_sys *s, ps_model_eval *ev)
{
    const int nh = m->nh, ic = m->q_crank, nb = m->q_pitch >= 0 ? 3 : 0;
    const double al = m->p.baumgarte_alpha_1_s, be = m->p.baumgarte_beta_1_s;
    const double gr = m->p.gear_ratio;
    leg_ops lo[PS_N_SIDE];
    double l0[PS_N_SIDE][3], lam0[PS_N_SIDE][2], tj[PS_N_SIDE][3], sj[PS_N_SIDE][2];
    double h[PS_MODEL_MAX_HUB][PS_MODEL_MAX_HUB], hb[PS_MODEL_MAX_HUB], id[PS_MODEL_MAX_HUB];
    double pmin = 1.0, pr, mu = 0.0;
    int side, i, j, k, branch = PS_DRIVE_NONE;

    for (i = 0; i < nh; i++) {
        for (j = 0; j <= i; j++) {
            h[i][j] = s->mhh[i][j];
        }
        hb[i] = s->q[i];
    }
    for (side = 0; side < PS_N_SIDE; side++) {
        const ps_leg_kin *lk = &s->leg[side];
        const double *ql = s->q + m->q_leg[side];
        const leg_ops *o = &lo[side];
        double g0, g1;
        pr = leg_reduce((const double(*)[3])s->a[side], (const double(*)[3])lk->jl, &lo[side]);
        if (pr < pmin) {
            pmin = pr;
        }
        if (!(pr > 0.0) || !(pr > m->p.kkt_pivot_min)) {
            ev->min_pivot = pmin;
            return PS_ERR_SINGULAR;
        }
        g0 = -lk->bias[0] - 2.0 * al * lk->phid[0] - be * be * lk->phi[0];
        g1 = -lk->bias[1] - 2.0 * al * lk->phid[1] - be * be * lk->phi[1];
        for (i = 0; i < 3; i++) {
            l0[side][i] = o->pm[i][0] * ql[0] + o->pm[i][1] * ql[1] + o->pm[i][2] * ql[2] +
                          o->t[i][0] * g0 + o->t[i][1] * g1;
            tj[side][i] = o->t[i][0] * lk->jc[0] + o->t[i][1] * lk->jc[1];
        }
        for (k = 0; k < 2; k++) {
            lam0[side][k] = o->si[k][0] * g0 + o->si[k][1] * g1 -
                            (o->t[0][k] * ql[0] + o->t[1][k] * ql[1] + o->t[2][k] * ql[2]);
            sj[side][k] = o->si[k][0] * lk->jc[0] + o->si[k][1] * lk->jc[1];
        }
        /* crank row/column */
        h[ic][ic] += lk->jc[0] * sj[side][0] + lk->jc[1] * sj[side][1];
        hb[ic] += lk->jc[0] * lam0[side][0] + lk->jc[1] * lam0[side][1];
        if (nb != 0) {
            const double(*c)[3] = (const double(*)[3])s->c[side];
            double pc[3][3];
            for (i = 0; i < 3; i++) {
                for (j = 0; j < 3; j++) {
                    pc[i][j] = o->pm[i][0] * c[0][j] + o->pm[i][1] * c[1][j] + o->pm[i][2] * c[2][j];
                }
            }
            for (i = 0; i < 3; i++) {
                for (j = 0; j <= i; j++) {
                    h[i][j] -= c[0][i] * pc[0][j] + c[1][i] * pc[1][j] + c[2][i] * pc[2][j];
                }
                /* ic > i: store in row ic */
                h[ic][i] -= c[0][i] * tj[side][0] + c[1][i] * tj[side][1] + c[2][i] * tj[side][2];
                hb[i] -= c[0][i] * l0[side][0] + c[1][i] * l0[side][1] + c[2][i] * l0[side][2];
            }
        }
    }
    pr = chol(h, nh, id);
    if (pr < pmin) {
        pmin = pr;
    }
    if (!(pr > m->p.kkt_pivot_min)) {
        ev->min_pivot = pmin;
        return PS_ERR_SINGULAR;
    }
    if (m->ng != 0) {
        /* v = H^-1 g. H is symmetric, so g^T H^-1 b = v.b and
         * g^T H^-1 jhat = jhat_c v_c + jhat_r v_r: mu first, then one solve
         * of H h'' = b + jhat mu. */
        const int ir = m->q_rear;
        double v[PS_MODEL_MAX_HUB], gb = 0.0, gc, grr, gg;
        for (i = 0; i < nh; i++) {
            v[i] = 0.0;
        }
        v[ic] = -gr;
        v[ir] = 1.0;
        chol_solve((const double(*)[PS_MODEL_MAX_HUB])h, nh, id, v);
        for (i = 0; i < nh; i++) {
            gb += v[i] * hb[i];
        }
        gc = v[ic];
        grr = v[ir];
        gg = -gr * gc + grr; /* g^T H^-1 g > 0 */
        pr = gg / (ps_fabs(gr * gc) + ps_fabs(grr));
        if (pr < pmin) {
            pmin = pr;
        }
        if (!(pr > m->p.kkt_pivot_min)) {
            ev->min_pivot = pmin;
            return PS_ERR_SINGULAR;
        }
        {
            const double gam = -2.0 * al * s->phigd - be * be * s->phig;
            double jch = -gr, jrh = 1.0;
            for (k = (m->eta >= 1.0 ? 2 : 0); k < 3; k++) {
                jch = k == 1 ? -m->eta * gr : -gr;
                jrh = k == 0 ? m->eta : 1.0;
                mu = (gam - gb) / (jch * gc + jrh * grr);
                if (k == 2 || (k == 0 && mu * qd[ir] > 0.0) || (k == 1 && -mu * qd[ic] > 0.0)) {
                    break;
                }
            }
            branch = k == 0 ? PS_DRIVE_CRANK_TO_WHEEL
                            : (k == 1 ? PS_DRIVE_WHEEL_TO_CRANK : PS_DRIVE_IDEAL);
            hb[ic] += jch * mu;
            hb[ir] += jrh * mu;
            ev->power_W[PS_QUAD_L_DRIVE] = mu * ((-gr - jch) * qd[ic] + (1.0 - jrh) * qd[ir]);
        }
    }
    chol_solve((const double(*)[PS_MODEL_MAX_HUB])h, nh, id, hb);
    ev->lambda[4] = mu;
    ev->drive_branch = branch;
    ev->min_pivot = pmin;
    for (i = 0; i < nh; i++) {
        ev->qdd[i] = hb[i];
    }
    ev->power_W[PS_QUAD_W_CONSTRAINT] = mu * s->phigd;
    for (side = 0; side < PS_N_SIDE; side++) {
        const ps_leg_kin *lk = &s->leg[side];
        const leg_ops *o = &lo[side];
        double *lq = ev->qdd + m->q_leg[side];
        const double w = hb[ic];
        double lam[2], cb[3] = {0.0, 0.0, 0.0};
        if (nb != 0) {
            /* C b'' */
            for (i = 0; i < 3; i++) {
                cb[i] = s->c[side][i][0] * hb[0] + s->c[side][i][1] * hb[1] +
                        s->c[side][i][2] * hb[2];
            }
        }
        /* l'' = l0 - P C b'' - T jc crank'';  lam = lam0 + T^T C b'' - S^-1 jc crank'' */
        for (i = 0; i < 3; i++) {
            lq[i] = l0[side][i] - (o->pm[i][0] * cb[0] + o->pm[i][1] * cb[1] + o->pm[i][2] * cb[2]) -
                    tj[side][i] * w;
        }
        for (k = 0; k < 2; k++) {
            lam[k] = lam0[side][k] + (o->t[0][k] * cb[0] + o->t[1][k] * cb[1] + o->t[2][k] * cb[2]) -
                     sj[side][k] * w;
        }
        ev->lambda[side + side] = lam[0];
        ev->lambda[side + side + 1] = lam[1];
        ev->crank_torque_Nm[side] = lk->jc[0] * lam[0] + lk->jc[1] * lam[1];
        ev->power_W[PS_QUAD_W_CONSTRAINT] += lam[0] * lk->phid[0] + lam[1] * lk->phid[1];
    }
    return PS_OK;
}
