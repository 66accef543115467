/* Fixed-step explicit Runge-Kutta integrators on y = [r, v, t] (docs/orbit.md s3, s4).
 * One tableau-driven engine serves classic RK4 and Dormand-Prince 5(4) (J. Comput. Appl. Math. 6
 * (1980) 19-26; coefficients verified in seed000 digest s2.1): the 5th-order solution is
 * propagated and b - b_hat gives the local error estimate kept as a monitor (the Bettis-Hall use
 * of an optimal embedded estimate at a fixed step). The last stage of DP5(4) is the derivative at
 * the new point (first-same-as-last), which both methods keep for the next step and for the
 * Hermite interpolation. */
#include <math.h>
#include "topspin/orbit.h"

typedef struct {
    int stages;                                         /* evaluations before the new point */
    double a[TS_ORBIT_MAX_STAGES][TS_ORBIT_MAX_STAGES]; /* a[i][j], j < i */
    double b[TS_ORBIT_MAX_STAGES];
    double e[TS_ORBIT_MAX_STAGES]; /* b - b_hat over stages + the new-point derivative */
    bool has_error;
} rk_tableau_t;

static const rk_tableau_t RK4 = {4,
                                 {{0.0}, {0.5}, {0.0, 0.5}, {0.0, 0.0, 1.0}},
                                 {1.0 / 6.0, 1.0 / 3.0, 1.0 / 3.0, 1.0 / 6.0},
                                 {0.0},
                                 false};

static const rk_tableau_t DP54 = {
    6, /* c = 0, 1/5, 3/10, 4/5, 8/9, 1 (the nodes follow from sum_j a_ij through y[6] = t) */
    {{0.0},
     {1.0 / 5.0},
     {3.0 / 40.0, 9.0 / 40.0},
     {44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0},
     {19372.0 / 6561.0, -25360.0 / 2187.0, 64448.0 / 6561.0, -212.0 / 729.0},
     {9017.0 / 3168.0, -355.0 / 33.0, 46732.0 / 5247.0, 49.0 / 176.0, -5103.0 / 18656.0}},
    {35.0 / 384.0, 0.0, 500.0 / 1113.0, 125.0 / 192.0, -2187.0 / 6784.0, 11.0 / 84.0},
    {35.0 / 384.0 - 5179.0 / 57600.0, 0.0, 500.0 / 1113.0 - 7571.0 / 16695.0,
     125.0 / 192.0 - 393.0 / 640.0, -2187.0 / 6784.0 + 92097.0 / 339200.0,
     11.0 / 84.0 - 187.0 / 2100.0, -1.0 / 40.0},
    true};

void ts_orbit_rhs(const ts_orbit_rhs_t *rhs, const double y[TS_ORBIT_NY], double dy[TS_ORBIT_NY])
{
    ts_orbit_accel(rhs->forces, rhs->bodies, y[6], &y[0], &y[3], &dy[3]);
    double g = 1.0; /* dt/ds */
    if (rhs->regularized) {
        const double q = sqrt(y[0] * y[0] + y[1] * y[1] + y[2] * y[2]) / rhs->sundman_len_km;
        g = ts_orbit_sundman_rate(rhs->sundman, q);
        dy[3] *= g;
        dy[4] *= g;
        dy[5] *= g;
    }
    dy[0] = g * y[3];
    dy[1] = g * y[4];
    dy[2] = g * y[5];
    dy[6] = g;
}

/* out = y + sum_j (h c_j) k_j over the non-zero c_j (j outer: a zero costs one test; the first
 * term is fused with the copy of y). out may alias y. Every tableau row has a non-zero entry. */
static void combine(double out[TS_ORBIT_NY], const double y[TS_ORBIT_NY], const double *c, int n_c,
                    double h, const ts_orbit_work_t *w)
{
    bool first = true;
    for (int j = 0; j < n_c; j++) {
        if (c[j] == 0.0) {
            continue;
        }
        const double hc = h * c[j];
        const double *src = first ? y : out;
        first = false;
#pragma GCC unroll 7
        for (int n = 0; n < TS_ORBIT_NY; n++) {
            out[n] = src[n] + hc * w->k[j][n];
        }
    }
}

/* k[i] = f(y + h sum_j a[i][j] k[j]) for the stages, then y += h sum b k, f0 = f(y). */
static double rk_step(const rk_tableau_t *tb, const ts_orbit_rhs_t *rhs, double y[TS_ORBIT_NY],
                      double h, ts_orbit_work_t *w)
{
    if (!w->f0_valid) {
        ts_orbit_rhs(rhs, y, w->f0);
    }
    for (int n = 0; n < TS_ORBIT_NY; n++) {
        w->k[0][n] = w->f0[n];
    }
    for (int i = 1; i < tb->stages; i++) {
        combine(w->ytmp, y, tb->a[i], i, h, w);
        ts_orbit_rhs(rhs, w->ytmp, w->k[i]);
    }
    combine(y, y, tb->b, tb->stages, h, w);
    ts_orbit_rhs(rhs, y, w->f0);
    w->f0_valid = true;
    if (!tb->has_error) {
        return 0.0;
    }
    for (int n = 0; n < TS_ORBIT_NY; n++) {
        w->k[tb->stages][n] = w->f0[n];
    }
    double e2 = 0.0;
    for (int n = 0; n < 3; n++) {
        double acc = 0.0;
        for (int j = 0; j <= tb->stages; j++) {
            acc += tb->e[j] * w->k[j][n];
        }
        e2 += (h * acc) * (h * acc);
    }
    return sqrt(e2);
}

void ts_orbit_rk4_step(const ts_orbit_rhs_t *rhs, double y[TS_ORBIT_NY], double h,
                       ts_orbit_work_t *w)
{
    (void)rk_step(&RK4, rhs, y, h, w);
}

double ts_orbit_dp54_step(const ts_orbit_rhs_t *rhs, double y[TS_ORBIT_NY], double h,
                          ts_orbit_work_t *w)
{
    return rk_step(&DP54, rhs, y, h, w);
}
