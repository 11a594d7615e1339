/*
 * table_map.c - the crank-angle x cadence excitation map: check, lookup and
 * construction from a trajectory (contract and fill rule in
 * pedalsim/table.h).
 */
#include "pedalsim/error.h"
#include "pedalsim/math.h"
#include "pedalsim/table.h"

#define TWO_PI 6.28318530717958647692

int ps_table_map_check(const ps_table_map *m)
{
    size_t i, n;
    if (m == NULL || m->u_q == NULL) {
        return PS_ERR_ARG;
    }
    if (m->n_angle < 2u || m->n_angle > PS_TABLE_MAX_ANGLE || m->n_cadence < 1u ||
        m->n_cadence > PS_TABLE_MAX_CADENCE) {
        return PS_ERR_RANGE;
    }
    if (!ps_isfinite(m->cadence_step_rpm)) {
        return PS_ERR_NONFINITE;
    }
    if (!(m->cadence_step_rpm > 0.0 && m->cadence_step_rpm <= 1000.0)) {
        return PS_ERR_RANGE;
    }
    n = (size_t)m->n_angle * m->n_cadence * PS_N_GEN;
    for (i = 0; i < n; i++) {
        if (m->u_q[i] > PS_TABLE_U_QMAX) {
            return PS_ERR_RANGE;
        }
    }
    return PS_OK;
}

void ps_table_map_u(const ps_table_map *m, double crank_rad, double cadence_rpm,
                    double u[PS_N_GEN])
{
    const double na = (double)m->n_angle;
    const double cmax = (double)(m->n_cadence - 1u) * m->cadence_step_rpm;
    double a, x, fa, c, y, fc;
    uint32_t j0, j1, i0, i1;
    int g;
    if (!ps_isfinite(crank_rad)) {
        a = 0.0; /* column 0 (header) */
    } else if (ps_fabs(crank_rad) <= PS_TABLE_MAX_CRANK_RAD) {
        a = crank_rad - TWO_PI * ps_floor(crank_rad / TWO_PI); /* within 1e-7 rad */
    } else {
        /* beyond it the product above loses the residue: exact reduction
         * (by the double nearest 2 pi; at most ~1000 shift-subtract steps) */
        a = ps_fmod(crank_rad, TWO_PI);
        if (a < 0.0) {
            a += TWO_PI;
        }
    }
    x = a * (na / TWO_PI);
    if (!(x >= 0.0 && x <= na)) {
        x = 0.0; /* unreachable: a in [0, 2 pi]; keeps the conversion defined */
    }
    j0 = (uint32_t)x; /* x in [0, na] */
    fa = x - (double)j0;
    if (j0 >= m->n_angle) {
        j0 = 0u;
        fa = 0.0;
    }
    j1 = j0 + 1u == m->n_angle ? 0u : j0 + 1u;
    c = cadence_rpm;
    if (!(c > 0.0)) {
        c = 0.0; /* also NaN */
    }
    if (c > cmax) {
        c = cmax;
    }
    y = m->n_cadence > 1u ? c / m->cadence_step_rpm : 0.0;
    i0 = (uint32_t)y;
    if (m->n_cadence > 1u && i0 > m->n_cadence - 2u) {
        i0 = m->n_cadence - 2u;
    }
    fc = y - (double)i0;
    if (fc < 0.0) {
        fc = 0.0;
    } else if (fc > 1.0) {
        fc = 1.0;
    }
    i1 = m->n_cadence > 1u ? i0 + 1u : i0;
    for (g = 0; g < PS_N_GEN; g++) {
        const double q00 = (double)m->u_q[((size_t)i0 * m->n_angle + j0) * PS_N_GEN + (size_t)g];
        const double q01 = (double)m->u_q[((size_t)i0 * m->n_angle + j1) * PS_N_GEN + (size_t)g];
        const double q10 = (double)m->u_q[((size_t)i1 * m->n_angle + j0) * PS_N_GEN + (size_t)g];
        const double q11 = (double)m->u_q[((size_t)i1 * m->n_angle + j1) * PS_N_GEN + (size_t)g];
        const double lo = q00 + fa * (q01 - q00);
        const double hi = q10 + fa * (q11 - q10);
        double v = (lo + fc * (hi - lo)) / PS_TABLE_U_SCALE;
        if (v < 0.0) {
            v = 0.0;
        } else if (v > 1.0) {
            v = 1.0;
        }
        u[g] = v;
    }
}

/* One crossing of a column by the trajectory: the excitations there are
 * interpolated between the step's (decided at its start angle) and the
 * next step's, (1 - f) * u0 + f * u1, as the trajectory's own state-to-u
 * relation passes through the column's angle between them. */
typedef struct {
    double cadence;
    const uint16_t *u0, *u1;
    double f;
} crossing;

/* Iterator over the crossings of the column at angle target (time order). */
typedef struct {
    const double *crank, *cadence;
    const uint16_t *u_q;
    uint32_t n, k;
    double target;
    double next_m; /* next revolution index to test within step k */
    uint32_t found; /* crossings returned within step k (at most 2) */
} cross_iter;

/* The next crossing, or 0 at the end. Terminates after at most n steps and
 * 2 crossings per step whatever the values (ps_table_map_build refuses a
 * step of more than one revolution, so a step holds at most one crossing,
 * two with rounding); it does not rely on m + 1 differing from m. */
static int cross_next(cross_iter *it, crossing *out)
{
    while (it->k < it->n) {
        const double a = it->crank[it->k], b = it->crank[it->k + 1u];
        const double lo = a < b ? a : b, hi = a < b ? b : a;
        double m = ps_ceil((lo - it->target) / TWO_PI);
        if (m < it->next_m) {
            m = it->next_m;
        }
        {
            const double ang = it->target + TWO_PI * m;
            if (it->found < 2u && ang >= lo && ang < hi) {
                const double f = (ang - a) / (b - a);
                out->cadence = it->cadence[it->k] + f * (it->cadence[it->k + 1u] - it->cadence[it->k]);
                out->u0 = it->u_q + (size_t)it->k * PS_N_GEN;
                out->u1 = it->k + 1u < it->n ? out->u0 + PS_N_GEN : out->u0;
                out->f = f;
                it->next_m = m + 1.0;
                it->found++;
                return 1;
            }
        }
        it->k++;
        it->next_m = -1e300;
        it->found = 0u;
    }
    return 0;
}

static void fill_cell(uint16_t *cell, const crossing *a, const crossing *b, double c)
{
    int g;
    double w = 0.0;
    if (b != NULL && b->cadence != a->cadence) {
        w = (c - a->cadence) / (b->cadence - a->cadence);
        w = !(w >= 0.0) ? 0.0 : (w > 1.0 ? 1.0 : w); /* NaN: 0 */
    }
    for (g = 0; g < PS_N_GEN; g++) {
        const double qa = (double)a->u0[g] + a->f * ((double)a->u1[g] - (double)a->u0[g]);
        const double qb =
            b != NULL ? (double)b->u0[g] + b->f * ((double)b->u1[g] - (double)b->u0[g]) : qa;
        double v = ps_floor(qa + w * (qb - qa) + 0.5);
        if (!(v >= 0.0)) {
            v = 0.0; /* also NaN: the conversion below stays defined */
        } else if (v > (double)PS_TABLE_U_QMAX) {
            v = (double)PS_TABLE_U_QMAX;
        }
        cell[g] = (uint16_t)v;
    }
}

static int build_cell(const cross_iter *proto, double c, uint16_t *cell)
{
    cross_iter it = *proto;
    crossing prev, cur, lowest, highest;
    int have_prev = 0, have_any = 0;
    while (cross_next(&it, &cur)) {
        if (!have_any) {
            lowest = cur;
            highest = cur;
            have_any = 1;
        } else {
            if (cur.cadence < lowest.cadence) {
                lowest = cur;
            }
            if (cur.cadence > highest.cadence) {
                highest = cur;
            }
        }
        if (have_prev && ((prev.cadence <= c && c <= cur.cadence) ||
                          (cur.cadence <= c && c <= prev.cadence))) {
            fill_cell(cell, &prev, &cur, c);
            return PS_OK;
        }
        if (!have_prev && cur.cadence == c) {
            fill_cell(cell, &cur, NULL, c);
            return PS_OK;
        }
        prev = cur;
        have_prev = 1;
    }
    if (!have_any) {
        return PS_ERR_RANGE;
    }
    fill_cell(cell, c < lowest.cadence ? &lowest : &highest, NULL, c);
    return PS_OK;
}

int ps_table_map_build(const ps_table_map *m, const double *crank_rad, const double *cadence_rpm,
                       const uint16_t *u_q, uint32_t n_steps, uint16_t *out_q)
{
    uint32_t i, j, k;
    cross_iter proto;
    if (m == NULL || crank_rad == NULL || cadence_rpm == NULL || u_q == NULL || out_q == NULL ||
        n_steps < 1u) {
        return PS_ERR_ARG;
    }
    if (n_steps > PS_TABLE_MAX_STEPS) {
        return PS_ERR_RANGE; /* also keeps k <= n_steps below from never ending */
    }
    if (m->n_angle < 2u || m->n_angle > PS_TABLE_MAX_ANGLE || m->n_cadence < 1u ||
        m->n_cadence > PS_TABLE_MAX_CADENCE || !(m->cadence_step_rpm > 0.0) ||
        !(m->cadence_step_rpm <= 1000.0)) {
        return PS_ERR_RANGE;
    }
    for (k = 0; k <= n_steps; k++) {
        if (!ps_isfinite(crank_rad[k]) || !ps_isfinite(cadence_rpm[k])) {
            return PS_ERR_NONFINITE;
        }
    }
    for (k = 0; k <= n_steps; k++) {
        if (!(ps_fabs(crank_rad[k]) <= PS_TABLE_MAX_CRANK_RAD) ||
            !(ps_fabs(cadence_rpm[k]) <= PS_TABLE_MAX_TRAJ_RPM) ||
            (k > 0u && !(ps_fabs(crank_rad[k] - crank_rad[k - 1u]) <= TWO_PI))) {
            return PS_ERR_RANGE;
        }
    }
    proto.crank = crank_rad;
    proto.cadence = cadence_rpm;
    proto.u_q = u_q;
    proto.n = n_steps;
    proto.k = 0;
    proto.next_m = -1e300;
    proto.found = 0u;
    for (j = 0; j < m->n_angle; j++) {
        proto.target = (double)j * (TWO_PI / (double)m->n_angle);
        for (i = 0; i < m->n_cadence; i++) {
            uint16_t *cell = out_q + ((size_t)i * m->n_angle + j) * PS_N_GEN;
            const int rc = build_cell(&proto, (double)i * m->cadence_step_rpm, cell);
            if (rc != PS_OK) {
                return rc;
            }
        }
    }
    return PS_OK;
}
