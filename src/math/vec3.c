/* 3-vector and 3x3 matrix helpers (conventions in include/topspin/math.h). */
#include <math.h>
#include "topspin/math.h"

void ts_v3_set(double out[3], double x, double y, double z)
{
    out[0] = x;
    out[1] = y;
    out[2] = z;
}

void ts_v3_copy(double out[3], const double a[3])
{
    for (int i = 0; i < 3; i++) {
        out[i] = a[i];
    }
}

void ts_v3_add(double out[3], const double a[3], const double b[3])
{
    for (int i = 0; i < 3; i++) {
        out[i] = a[i] + b[i];
    }
}

void ts_v3_sub(double out[3], const double a[3], const double b[3])
{
    for (int i = 0; i < 3; i++) {
        out[i] = a[i] - b[i];
    }
}

void ts_v3_scale(double out[3], double k, const double a[3])
{
    for (int i = 0; i < 3; i++) {
        out[i] = k * a[i];
    }
}

void ts_v3_axpy(double out[3], double k, const double x[3], const double y[3])
{
    for (int i = 0; i < 3; i++) {
        out[i] = k * x[i] + y[i];
    }
}

double ts_v3_dot(const double a[3], const double b[3])
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

void ts_v3_cross(double out[3], const double a[3], const double b[3])
{
    double t[3];
    t[0] = a[1] * b[2] - a[2] * b[1];
    t[1] = a[2] * b[0] - a[0] * b[2];
    t[2] = a[0] * b[1] - a[1] * b[0];
    ts_v3_copy(out, t);
}

double ts_v3_norm(const double a[3])
{
    return sqrt(ts_v3_dot(a, a));
}

bool ts_v3_is_finite(const double a[3])
{
    return isfinite(a[0]) && isfinite(a[1]) && isfinite(a[2]);
}

ts_status_t ts_v3_unit(double out[3], const double a[3])
{
    double n = ts_v3_norm(a);
    if (!isfinite(n) || n <= 1e-300) {
        return TS_ERR_SINGULAR;
    }
    ts_v3_scale(out, 1.0 / n, a);
    return TS_OK;
}

double ts_v3_angle(const double a[3], const double b[3])
{
    double c[3];
    ts_v3_cross(c, a, b);
    return atan2(ts_v3_norm(c), ts_v3_dot(a, b));
}

void ts_m3_identity(ts_m3_t *m)
{
    for (int i = 0; i < 3; i++) {
        for (int j = 0; j < 3; j++) {
            m->m[i][j] = (i == j) ? 1.0 : 0.0;
        }
    }
}

void ts_m3_copy(ts_m3_t *out, const ts_m3_t *a)
{
    *out = *a;
}

void ts_m3_transpose(ts_m3_t *out, const ts_m3_t *a)
{
    ts_m3_t t;
    for (int i = 0; i < 3; i++) {
        for (int j = 0; j < 3; j++) {
            t.m[i][j] = a->m[j][i];
        }
    }
    *out = t;
}

void ts_m3_mul(ts_m3_t *out, const ts_m3_t *a, const ts_m3_t *b)
{
    ts_m3_t t;
    for (int i = 0; i < 3; i++) {
        for (int j = 0; j < 3; j++) {
            t.m[i][j] = a->m[i][0] * b->m[0][j] + a->m[i][1] * b->m[1][j] + a->m[i][2] * b->m[2][j];
        }
    }
    *out = t;
}

void ts_m3_mul_bt(ts_m3_t *out, const ts_m3_t *a, const ts_m3_t *b)
{
    ts_m3_t t;
    for (int i = 0; i < 3; i++) {
        for (int j = 0; j < 3; j++) {
            t.m[i][j] = a->m[i][0] * b->m[j][0] + a->m[i][1] * b->m[j][1] + a->m[i][2] * b->m[j][2];
        }
    }
    *out = t;
}

void ts_m3_mul_v3(double out[3], const ts_m3_t *m, const double v[3])
{
    double t[3];
    for (int i = 0; i < 3; i++) {
        t[i] = m->m[i][0] * v[0] + m->m[i][1] * v[1] + m->m[i][2] * v[2];
    }
    ts_v3_copy(out, t);
}

void ts_m3_tmul_v3(double out[3], const ts_m3_t *m, const double v[3])
{
    double t[3];
    for (int i = 0; i < 3; i++) {
        t[i] = m->m[0][i] * v[0] + m->m[1][i] * v[1] + m->m[2][i] * v[2];
    }
    ts_v3_copy(out, t);
}

double ts_m3_det(const ts_m3_t *a)
{
    const double(*m)[3] = a->m;
    return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
           m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
           m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
}

ts_status_t ts_m3_inverse(ts_m3_t *out, const ts_m3_t *a)
{
    const double(*m)[3] = a->m;
    double scale = 0.0;
    for (int i = 0; i < 3; i++) {
        for (int j = 0; j < 3; j++) {
            scale = fmax(scale, fabs(m[i][j]));
        }
    }
    double det = ts_m3_det(a);
    if (!isfinite(det) || scale == 0.0 || fabs(det) <= 1e-14 * scale * scale * scale) {
        return TS_ERR_SINGULAR;
    }
    ts_m3_t t;
    for (int i = 0; i < 3; i++) {
        int i1 = (i + 1) % 3, i2 = (i + 2) % 3;
        for (int j = 0; j < 3; j++) {
            int j1 = (j + 1) % 3, j2 = (j + 2) % 3;
            /* cofactor of m[j][i] (adjugate = transposed cofactors) */
            t.m[i][j] = (m[j1][i1] * m[j2][i2] - m[j1][i2] * m[j2][i1]) / det;
        }
    }
    *out = t;
    return TS_OK;
}

void ts_m3_from_cols(ts_m3_t *out, const double c0[3], const double c1[3], const double c2[3])
{
    for (int i = 0; i < 3; i++) {
        out->m[i][0] = c0[i];
        out->m[i][1] = c1[i];
        out->m[i][2] = c2[i];
    }
}

void ts_m3_orthonormalize(ts_m3_t *out, const ts_m3_t *a)
{
    /* X <- (3 X - X X^T X) / 2: one Newton-Schulz step towards the nearest orthogonal matrix. */
    ts_m3_t xxt, xxtx;
    ts_m3_mul_bt(&xxt, a, a);
    ts_m3_mul(&xxtx, &xxt, a);
    for (int i = 0; i < 3; i++) {
        for (int j = 0; j < 3; j++) {
            out->m[i][j] = 0.5 * (3.0 * a->m[i][j] - xxtx.m[i][j]);
        }
    }
}
