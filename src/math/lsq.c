/* Small dense least squares: Cholesky for SPD normal equations, Householder QR (n <= 8). */
#include <math.h>
#include <string.h>
#include "topspin/math.h"

#define TRI(i, j) ((i) * ((i) + 1u) / 2u + (j))

static ts_status_t cond_status(double cond, double cond_limit, double *cond_est)
{
    if (cond_est != NULL) {
        *cond_est = cond;
    }
    return (cond_limit > 0.0 && cond > cond_limit) ? TS_ERR_ILLCOND : TS_OK;
}

ts_status_t ts_cholesky_solve(size_t n, const double *N, const double *b, double *x,
                              double cond_limit, double *cond_est)
{
    if (!N || !b || !x || n == 0u || n > TS_LSQ_MAX_N) {
        return TS_ERR_ARG;
    }
    /* packed lower triangle: L(i,j) = L[i(i+1)/2 + j], 36 doubles for n = 8 */
    double L[TS_LSQ_MAX_N * (TS_LSQ_MAX_N + 1) / 2] = {0};
    double dmax = 0.0;
    for (size_t i = 0; i < n; i++) {
        dmax = fmax(dmax, fabs(N[i * n + i]));
    }
    for (size_t i = 0; i < n; i++) {
        x[i] = 0.0;
    }
    if (!(dmax > 0.0) || !isfinite(dmax)) {
        return TS_ERR_RANK;
    }
    double lmin = INFINITY, lmax = 0.0;
    for (size_t j = 0; j < n; j++) {
        double d = N[j * n + j];
        for (size_t k = 0; k < j; k++) {
            d -= L[TRI(j, k)] * L[TRI(j, k)];
        }
        if (!(d > 1e-13 * dmax)) { /* also catches NaN */
            return TS_ERR_RANK;
        }
        L[TRI(j, j)] = sqrt(d);
        lmin = fmin(lmin, L[TRI(j, j)]);
        lmax = fmax(lmax, L[TRI(j, j)]);
        for (size_t i = j + 1u; i < n; i++) {
            double s = N[i * n + j];
            for (size_t k = 0; k < j; k++) {
                s -= L[TRI(i, k)] * L[TRI(j, k)];
            }
            L[TRI(i, j)] = s / L[TRI(j, j)];
        }
    }
    double z[TS_LSQ_MAX_N] = {0};
    for (size_t i = 0; i < n; i++) { /* L z = b */
        double s = b[i];
        for (size_t k = 0; k < i; k++) {
            s -= L[TRI(i, k)] * z[k];
        }
        z[i] = s / L[TRI(i, i)];
    }
    for (size_t jj = n; jj > 0u; jj--) { /* L^T x = z, ii = n-1 down to 0 */
        const size_t ii = jj - 1u;
        double s = z[ii];
        for (size_t k = ii + 1u; k < n; k++) {
            s -= L[TRI(k, ii)] * x[k];
        }
        x[ii] = s / L[TRI(ii, ii)];
    }
    double r = lmax / lmin;
    return cond_status(r * r, cond_limit, cond_est);
}

/* Apply the Householder reflection stored in column j (rows j..m-1) of R, with beta, to vector v.
 */
static void householder_apply(size_t m, size_t n, const double *R, size_t j, double beta, double *v)
{
    double s = 0.0;
    for (size_t i = j; i < m; i++) {
        s += R[i * n + j] * v[i];
    }
    s *= beta;
    for (size_t i = j; i < m; i++) {
        v[i] -= s * R[i * n + j];
    }
}

ts_status_t ts_qr_lstsq(size_t m, size_t n, const double *A, const double *y, double *x,
                        double *work, double cond_limit, double *cond_est, double *residual_rms)
{
    if (!A || !y || !x || !work || n == 0u || n > TS_LSQ_MAX_N || m < n) {
        return TS_ERR_ARG;
    }
    double *R = work;          /* m x n, overwritten by reflectors below the diagonal */
    double *qy = work + m * n; /* m */
    (void)memcpy(R, A, m * n * sizeof(double));
    (void)memcpy(qy, y, m * sizeof(double));
    double diag[TS_LSQ_MAX_N], beta[TS_LSQ_MAX_N];
    double colmax = 0.0;
    for (size_t i = 0; i < m * n; i++) {
        colmax = fmax(colmax, fabs(R[i]));
    }
    for (size_t i = 0; i < n; i++) {
        x[i] = 0.0;
    }
    if (!(colmax > 0.0) || !isfinite(colmax)) {
        return TS_ERR_RANK;
    }
    for (size_t j = 0; j < n; j++) {
        double nrm = 0.0;
        for (size_t i = j; i < m; i++) {
            nrm += R[i * n + j] * R[i * n + j];
        }
        nrm = sqrt(nrm);
        double a = R[j * n + j];
        double alpha = (a > 0.0) ? -nrm : nrm;
        diag[j] = alpha;
        if (nrm <= 1e-13 * colmax) {
            return TS_ERR_RANK;
        }
        /* v = x - alpha e1, stored in place; beta = 2 / (v^T v) */
        R[j * n + j] = a - alpha;
        double vtv = nrm * nrm - a * a + (a - alpha) * (a - alpha);
        beta[j] = 2.0 / vtv;
        for (size_t k = j + 1u; k < n; k++) {
            double s = 0.0;
            for (size_t i = j; i < m; i++) {
                s += R[i * n + j] * R[i * n + k];
            }
            s *= beta[j];
            for (size_t i = j; i < m; i++) {
                R[i * n + k] -= s * R[i * n + j];
            }
        }
        householder_apply(m, n, R, j, beta[j], qy);
    }
    double rmin = INFINITY, rmax = 0.0;
    for (size_t j = 0; j < n; j++) {
        rmin = fmin(rmin, fabs(diag[j]));
        rmax = fmax(rmax, fabs(diag[j]));
    }
    for (size_t jj = n; jj > 0u; jj--) { /* ii = n-1 down to 0 */
        const size_t ii = jj - 1u;
        double s = qy[ii];
        for (size_t k = ii + 1u; k < n; k++) {
            s -= R[ii * n + k] * x[k];
        }
        x[ii] = s / diag[ii];
    }
    if (residual_rms != NULL) {
        double ss = 0.0;
        for (size_t i = n; i < m; i++) {
            ss += qy[i] * qy[i];
        }
        *residual_rms = sqrt(ss / (double)m);
    }
    return cond_status(rmax / rmin, cond_limit, cond_est);
}
