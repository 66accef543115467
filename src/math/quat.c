/* Quaternions, DCMs and TRIAD (conventions in include/topspin/math.h). */
#include <math.h>
#include "topspin/math.h"

void ts_quat_identity(double q[4])
{
    q[0] = 1.0;
    q[1] = q[2] = q[3] = 0.0;
}

void ts_quat_mul_hamilton(double out[4], const double p[4], const double q[4])
{
    double t[4];
    t[0] = p[0] * q[0] - p[1] * q[1] - p[2] * q[2] - p[3] * q[3];
    t[1] = p[0] * q[1] + p[1] * q[0] + p[2] * q[3] - p[3] * q[2];
    t[2] = p[0] * q[2] - p[1] * q[3] + p[2] * q[0] + p[3] * q[1];
    t[3] = p[0] * q[3] + p[1] * q[2] - p[2] * q[1] + p[3] * q[0];
    for (int i = 0; i < 4; i++) {
        out[i] = t[i];
    }
}

void ts_quat_compose(double q_c_a[4], const double q_c_b[4], const double q_b_a[4])
{
    double t[4];
    ts_quat_mul_hamilton(t, q_b_a, q_c_b);
    if (ts_quat_normalize(q_c_a, t) != TS_OK) {
        ts_quat_identity(q_c_a);
    }
}

void ts_quat_conj(double out[4], const double q[4])
{
    out[0] = q[0];
    out[1] = -q[1];
    out[2] = -q[2];
    out[3] = -q[3];
}

ts_status_t ts_quat_normalize(double out[4], const double q[4])
{
    double n = sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    if (!isfinite(n) || n <= 1e-300) {
        return TS_ERR_SINGULAR;
    }
    double k = (q[0] < 0.0 ? -1.0 : 1.0) / n;
    for (int i = 0; i < 4; i++) {
        out[i] = k * q[i];
    }
    return TS_OK;
}

void ts_quat_to_dcm(ts_m3_t *dcm, const double q[4])
{
    /* Passive DCM = transpose of the Hamilton active rotation matrix R(q). */
    double w = q[0], x = q[1], y = q[2], z = q[3];
    ts_m3_t A = {{{w * w + x * x - y * y - z * z, 2.0 * (x * y + w * z), 2.0 * (x * z - w * y)},
                  {2.0 * (x * y - w * z), w * w - x * x + y * y - z * z, 2.0 * (y * z + w * x)},
                  {2.0 * (x * z + w * y), 2.0 * (y * z - w * x), w * w - x * x - y * y + z * z}}};
    *dcm = A;
}

void ts_dcm_to_quat(double q[4], const ts_m3_t *dcm)
{
    const double(*A)[3] = dcm->m;
    /* Shepperd (1978): pick the largest of 4 q_i^2 to avoid cancellation. */
    double tr = A[0][0] + A[1][1] + A[2][2];
    const double d[4] = {tr, A[0][0], A[1][1], A[2][2]};
    int k = 0;
    for (int i = 1; i < 4; i++) {
        if (d[i] > d[k]) {
            k = i;
        }
    }
    double t[4];
    if (k == 0) {
        double s = 2.0 * sqrt(1.0 + tr);
        t[0] = 0.25 * s;
        t[1] = (A[1][2] - A[2][1]) / s;
        t[2] = (A[2][0] - A[0][2]) / s;
        t[3] = (A[0][1] - A[1][0]) / s;
    } else if (k == 1) {
        double s = 2.0 * sqrt(1.0 + 2.0 * A[0][0] - tr);
        t[0] = (A[1][2] - A[2][1]) / s;
        t[1] = 0.25 * s;
        t[2] = (A[0][1] + A[1][0]) / s;
        t[3] = (A[0][2] + A[2][0]) / s;
    } else if (k == 2) {
        double s = 2.0 * sqrt(1.0 + 2.0 * A[1][1] - tr);
        t[0] = (A[2][0] - A[0][2]) / s;
        t[1] = (A[0][1] + A[1][0]) / s;
        t[2] = 0.25 * s;
        t[3] = (A[1][2] + A[2][1]) / s;
    } else {
        double s = 2.0 * sqrt(1.0 + 2.0 * A[2][2] - tr);
        t[0] = (A[0][1] - A[1][0]) / s;
        t[1] = (A[0][2] + A[2][0]) / s;
        t[2] = (A[1][2] + A[2][1]) / s;
        t[3] = 0.25 * s;
    }
    if (ts_quat_normalize(q, t) != TS_OK) {
        ts_quat_identity(q);
    }
}

void ts_quat_from_axis_angle(double q[4], const double e[3], double angle)
{
    double s = sin(0.5 * angle);
    q[0] = cos(0.5 * angle);
    q[1] = e[0] * s;
    q[2] = e[1] * s;
    q[3] = e[2] * s;
    if (ts_quat_normalize(q, q) != TS_OK) {
        ts_quat_identity(q);
    }
}

double ts_quat_angle(const double q[4])
{
    double v = sqrt(q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    return 2.0 * atan2(v, fabs(q[0]));
}

double ts_quat_angle_between(const double q1[4], const double q2[4])
{
    double c[4], d[4];
    ts_quat_conj(c, q1);
    ts_quat_mul_hamilton(d, c, q2);
    return ts_quat_angle(d);
}

void ts_quat_propagate(double out[4], const double q[4], const double w[3], double dt)
{
    double wn = ts_v3_norm(w);
    double half = 0.5 * wn * dt;
    double dq[4];
    /* sin(x)/x by series below 1e-4 rad so that tiny rates keep full precision */
    double k = (half < 1e-4) ? 0.5 * dt * (1.0 - half * half / 6.0) : sin(half) / wn;
    dq[0] = cos(half);
    dq[1] = w[0] * k;
    dq[2] = w[1] * k;
    dq[3] = w[2] * k;
    double t[4];
    ts_quat_mul_hamilton(t, q, dq);
    if (ts_quat_normalize(out, t) != TS_OK) {
        ts_quat_identity(out);
    }
}

void ts_quat_rotate_frame(double v_b[3], const double q[4], const double v_a[3])
{
    ts_m3_t A;
    ts_quat_to_dcm(&A, q);
    ts_m3_mul_v3(v_b, &A, v_a);
}

ts_status_t ts_triad_frame(ts_m3_t *W, const double v1[3], const double v2[3])
{
    double t1[3], c[3], t2[3], t3[3];
    if (ts_v3_unit(t1, v1) != TS_OK) {
        return TS_ERR_SINGULAR;
    }
    double u2[3];
    if (ts_v3_unit(u2, v2) != TS_OK) {
        return TS_ERR_SINGULAR;
    }
    ts_v3_cross(c, t1, u2);
    if (ts_v3_norm(c) < 1e-9 || ts_v3_unit(t2, c) != TS_OK) {
        return TS_ERR_SINGULAR;
    }
    ts_v3_cross(t3, t1, t2);
    ts_m3_from_cols(W, t1, t2, t3);
    return TS_OK;
}

ts_status_t ts_triad(ts_m3_t *A_b_r, const double v1_b[3], const double v2_b[3],
                     const double v1_r[3], const double v2_r[3])
{
    ts_m3_t Wb, Wr;
    if (ts_triad_frame(&Wb, v1_b, v2_b) != TS_OK || ts_triad_frame(&Wr, v1_r, v2_r) != TS_OK) {
        return TS_ERR_SINGULAR;
    }
    ts_m3_mul_bt(A_b_r, &Wb, &Wr);
    return TS_OK;
}
