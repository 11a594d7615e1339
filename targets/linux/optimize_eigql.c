/*
 * optimize_eigql.c - symmetric eigendecomposition by Householder
 * tridiagonalisation and the implicit QL method: the EISPACK routines tred2
 * and tql2 (Wilkinson and Reinsch, "Handbook for Automatic Computation",
 * vol. II, 1971; in the form of the public-domain JAMA translation), as
 * Hansen's reference CMA-ES code uses them. Contract in optimize_cmaes.h
 * (ps_eig_sym).
 *
 * Cost about 4/3 n^3 (tred2) + 3 n^3 (tql2, about 1.5 QL steps per
 * eigenvalue) multiply-adds on contiguous rows, against a Jacobi sweep's
 * 4 n^3 strided ones times 6 to 10 sweeps (optimize_eig.c).
 */
#include <math.h>
#include <stddef.h>

#include "optimize_cmaes.h"

/* Householder reduction of V (symmetric, row-major, overwritten by the
 * orthogonal transformation) to tridiagonal form: d the diagonal, e the
 * subdiagonal in e[1..n-1]. */
static void tred2(size_t n, double *V, double *d, double *e)
{
    size_t i, j, k;
    for (j = 0; j < n; j++) {
        d[j] = V[(n - 1) * n + j];
    }
    for (i = n - 1; i > 0; i--) {
        double scale = 0.0, h = 0.0;
        for (k = 0; k < i; k++) {
            scale += fabs(d[k]);
        }
        if (scale == 0.0) {
            e[i] = d[i - 1];
            for (j = 0; j < i; j++) {
                d[j] = V[(i - 1) * n + j];
                V[i * n + j] = 0.0;
                V[j * n + i] = 0.0;
            }
        } else {
            double f, g, hh;
            for (k = 0; k < i; k++) {
                d[k] /= scale;
                h += d[k] * d[k];
            }
            f = d[i - 1];
            g = sqrt(h);
            if (f > 0.0) {
                g = -g;
            }
            e[i] = scale * g;
            h -= f * g;
            d[i - 1] = f - g;
            for (j = 0; j < i; j++) {
                e[j] = 0.0;
            }
            for (j = 0; j < i; j++) {
                f = d[j];
                V[j * n + i] = f;
                g = e[j] + V[j * n + j] * f;
                for (k = j + 1; k <= i - 1; k++) {
                    g += V[k * n + j] * d[k];
                    e[k] += V[k * n + j] * f;
                }
                e[j] = g;
            }
            f = 0.0;
            for (j = 0; j < i; j++) {
                e[j] /= h;
                f += e[j] * d[j];
            }
            hh = f / (h + h);
            for (j = 0; j < i; j++) {
                e[j] -= hh * d[j];
            }
            for (j = 0; j < i; j++) {
                f = d[j];
                g = e[j];
                for (k = j; k <= i - 1; k++) {
                    V[k * n + j] -= (f * e[k] + g * d[k]);
                }
                d[j] = V[(i - 1) * n + j];
                V[i * n + j] = 0.0;
            }
        }
        d[i] = h;
    }
    /* accumulate the transformations */
    for (i = 0; i + 1 < n; i++) {
        double h;
        V[(n - 1) * n + i] = V[i * n + i];
        V[i * n + i] = 1.0;
        h = d[i + 1];
        if (h != 0.0) {
            for (k = 0; k <= i; k++) {
                d[k] = V[k * n + i + 1] / h;
            }
            for (j = 0; j <= i; j++) {
                double g = 0.0;
                for (k = 0; k <= i; k++) {
                    g += V[k * n + i + 1] * V[k * n + j];
                }
                for (k = 0; k <= i; k++) {
                    V[k * n + j] -= g * d[k];
                }
            }
        }
        for (k = 0; k <= i; k++) {
            V[k * n + i + 1] = 0.0;
        }
    }
    for (j = 0; j < n; j++) {
        d[j] = V[(n - 1) * n + j];
        V[(n - 1) * n + j] = 0.0;
    }
    V[(n - 1) * n + n - 1] = 1.0;
    e[0] = 0.0;
}

/* Implicit QL on the tridiagonal (d, e) with the eigenvectors accumulated
 * into V. Returns the total number of QL iterations, or -1 when an
 * eigenvalue needed more than 60. */
static int tql2(size_t n, double *V, double *d, double *e)
{
    size_t i, k, l;
    double f = 0.0, tst1 = 0.0;
    const double eps = 2.220446049250313e-16;
    int total = 0;
    for (i = 1; i < n; i++) {
        e[i - 1] = e[i];
    }
    e[n - 1] = 0.0;
    for (l = 0; l < n; l++) {
        size_t m = l;
        tst1 = fmax(tst1, fabs(d[l]) + fabs(e[l]));
        while (m < n - 1 && !(fabs(e[m]) <= eps * tst1)) {
            m++;
        }
        if (m > l) {
            int iter = 0;
            do {
                double g, p, r, dl1, h, c, c2, c3 = 1.0, el1, s, s2 = 0.0;
                size_t ii;
                if (++iter > 60) {
                    return -1;
                }
                total++;
                g = d[l];
                p = (d[l + 1] - g) / (2.0 * e[l]);
                r = hypot(p, 1.0);
                if (p < 0.0) {
                    r = -r;
                }
                d[l] = e[l] / (p + r);
                d[l + 1] = e[l] * (p + r);
                dl1 = d[l + 1];
                h = g - d[l];
                for (i = l + 2; i < n; i++) {
                    d[i] -= h;
                }
                f += h;
                p = d[m];
                c = 1.0;
                c2 = c;
                el1 = e[l + 1];
                s = 0.0;
                for (ii = m; ii-- > l;) { /* i = m-1 down to l */
                    c3 = c2;
                    c2 = c;
                    s2 = s;
                    g = c * e[ii];
                    h = c * p;
                    r = hypot(p, e[ii]);
                    e[ii + 1] = s * r;
                    s = e[ii] / r;
                    c = p / r;
                    p = c * d[ii] - s * g;
                    d[ii + 1] = h + s * (c * g + s * d[ii]);
                    for (k = 0; k < n; k++) {
                        h = V[k * n + ii + 1];
                        V[k * n + ii + 1] = s * V[k * n + ii] + c * h;
                        V[k * n + ii] = c * V[k * n + ii] - s * h;
                    }
                }
                p = -s * s2 * c3 * el1 * e[l] / dl1;
                e[l] = s * p;
                d[l] = c * p;
            } while (!(fabs(e[l]) <= eps * tst1));
        }
        d[l] = d[l] + f;
        e[l] = 0.0;
    }
    return total;
}

int ps_eig_sym(size_t n, const double *A, double *V, double *eval, double *work)
{
    size_t i;
    if (n == 0) {
        return 0;
    }
    for (i = 0; i < n * n; i++) {
        V[i] = A[i];
    }
    tred2(n, V, eval, work);
    return tql2(n, V, eval, work);
}
