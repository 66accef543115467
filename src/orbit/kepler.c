/* Hermite interpolation between integration nodes, and the two-body helpers used to size the
 * Sundman clock (docs/orbit.md s4, s5). */
#include <math.h>
#include "topspin/math.h"
#include "topspin/orbit.h"

ts_status_t ts_orbit_hermite(const ts_orbit_node_t *n0, const ts_orbit_node_t *n1, double t_s,
                             double r_km[3], double v_kmps[3])
{
    const double h = n1->t_s - n0->t_s;
    if (!(fabs(h) > 0.0) || !isfinite(h)) {
        return TS_ERR_ARG;
    }
    const double u = (t_s - n0->t_s) / h, u2 = u * u, u3 = u2 * u, u4 = u3 * u, u5 = u4 * u;
    /* quintic Hermite basis on [0, 1]: values, first and second derivatives at both ends */
    const double p0 = 1.0 - 10.0 * u3 + 15.0 * u4 - 6.0 * u5;
    const double d0 = u - 6.0 * u3 + 8.0 * u4 - 3.0 * u5;
    const double a0 = 0.5 * (u2 - 3.0 * u3 + 3.0 * u4 - u5);
    const double a1 = 0.5 * (u3 - 2.0 * u4 + u5);
    const double d1 = -4.0 * u3 + 7.0 * u4 - 3.0 * u5;
    const double p1 = 1.0 - p0;
    /* their derivatives with respect to u */
    const double p0u = -30.0 * u2 + 60.0 * u3 - 30.0 * u4;
    const double d0u = 1.0 - 18.0 * u2 + 32.0 * u3 - 15.0 * u4;
    const double a0u = 0.5 * (2.0 * u - 9.0 * u2 + 12.0 * u3 - 5.0 * u4);
    const double a1u = 0.5 * (3.0 * u2 - 8.0 * u3 + 5.0 * u4);
    const double d1u = -12.0 * u2 + 28.0 * u3 - 15.0 * u4;
    const double h2 = h * h;
    for (int i = 0; i < 3; i++) {
        const double P0 = n0->r_km[i], P1 = n1->r_km[i];
        const double V0 = n0->v_kmps[i] * h, V1 = n1->v_kmps[i] * h;
        const double A0 = n0->a_kms2[i] * h2, A1 = n1->a_kms2[i] * h2;
        r_km[i] = p0 * P0 + p1 * P1 + d0 * V0 + d1 * V1 + a0 * A0 + a1 * A1;
        v_kmps[i] = (p0u * (P0 - P1) + d0u * V0 + d1u * V1 + a0u * A0 + a1u * A1) / h;
    }
    return TS_OK;
}

double ts_orbit_sma_km(double mu_km3s2, const double r_km[3], const double v_kmps[3])
{
    const double rn = ts_v3_norm(r_km), v2 = ts_v3_dot(v_kmps, v_kmps);
    return 1.0 / (2.0 / rn - v2 / mu_km3s2);
}

/* Eccentric anomaly of mean anomaly m (any real value, several revolutions allowed). */
static double kepler_e(double m, double e)
{
    const double m0 = m - TS_TWO_PI * floor(m / TS_TWO_PI); /* [0, 2 pi) */
    double E = (e > 0.8) ? TS_PI : m0;
    for (int it = 0; it < 50; it++) {
        const double dE = (E - e * sin(E) - m0) / (1.0 - e * cos(E));
        E -= dE;
        if (fabs(dE) < 1e-15) {
            break;
        }
    }
    return E + (m - m0);
}

double ts_orbit_sundman_rate(ts_orbit_sundman_t p, double q)
{
    return p == TS_ORBIT_SUNDMAN_1 ? q : (p == TS_ORBIT_SUNDMAN_2 ? q * q : q * sqrt(q));
}

/* (1 - e cos E)^(1 - p) */
static double clock_weight(double e, double E, ts_orbit_sundman_t p)
{
    return 1.0 / ts_orbit_sundman_rate(p, 1.0 - e * cos(E)) * (1.0 - e * cos(E));
}

/* Mean weight over a revolution, (1/2pi) int_0^2pi weight dE, by the periodic trapezoid rule:
 * spectrally accurate (error ~ exp(-64 acosh(1/e)), 2e-10 at e = 0.94). */
static double clock_mean(double e, ts_orbit_sundman_t p)
{
    enum { N = 64 };
    double sum = 0.0;
    for (int k = 0; k < N; k++) {
        sum += clock_weight(e, TS_TWO_PI * k / N, p);
    }
    return sum / (double)N;
}

/* int_{E0}^{E1} weight dE: whole revolutions from the mean, the remainder by Simpson's rule. */
static double clock_integral(double e, double E0, double E1, ts_orbit_sundman_t p)
{
    enum { N = 128 };
    const double revs = floor((E1 - E0) / TS_TWO_PI);
    const double a = E0 + revs * TS_TWO_PI, h = (E1 - a) / (double)N;
    double part = clock_weight(e, a, p) + clock_weight(e, E1, p);
    for (int k = 1; k < N; k++) {
        part += ((k % 2) != 0 ? 4.0 : 2.0) * clock_weight(e, a + (h * (double)k), p);
    }
    return revs * TS_TWO_PI * clock_mean(e, p) + part * h / 3.0;
}

double ts_orbit_energy_sma_km(const ts_orbit_forces_t *f, const double r_km[3],
                              const double v_kmps[3])
{
    return -f->mu_km3s2 / (2.0 * ts_orbit_energy(f, r_km, v_kmps));
}

/* Energy semi-major axis, eccentricity and eccentric anomaly of (r, v); false if not elliptic. */
static bool kepler_of(const ts_orbit_forces_t *f, const double r_km[3], const double v_kmps[3],
                      double *a, double *e, double *E0, double *esinE0)
{
    *a = ts_orbit_energy_sma_km(f, r_km, v_kmps);
    if (!(*a > 0.0) || !isfinite(*a)) {
        return false;
    }
    const double ecosE = 1.0 - ts_v3_norm(r_km) / *a;
    *esinE0 = ts_v3_dot(r_km, v_kmps) / sqrt(f->mu_km3s2 * *a);
    *e = hypot(ecosE, *esinE0);
    *E0 = atan2(*esinE0, ecosE);
    return *e < 1.0;
}

ts_status_t ts_orbit_sundman_s_per_t(const ts_orbit_forces_t *f, const double r_km[3],
                                     const double v_kmps[3], ts_orbit_sundman_t p, double *ratio)
{
    double a, e, E0, esinE0;
    if (!kepler_of(f, r_km, v_kmps, &a, &e, &E0, &esinE0)) {
        return TS_ERR_RANGE;
    }
    *ratio = clock_mean(e, p);
    return TS_OK;
}

ts_status_t ts_orbit_sundman_span(const ts_orbit_forces_t *f, const double r_km[3],
                                  const double v_kmps[3], double dt_s, ts_orbit_sundman_t p,
                                  double *ds_s)
{
    double a, e, E0, esinE0;
    if (!isfinite(dt_s) || !kepler_of(f, r_km, v_kmps, &a, &e, &E0, &esinE0)) {
        return TS_ERR_RANGE;
    }
    const double n = sqrt(f->mu_km3s2 / (a * a * a));
    const double E1 = kepler_e(E0 - esinE0 + n * dt_s, e);
    *ds_s = (p == TS_ORBIT_SUNDMAN_1 ? E1 - E0 : clock_integral(e, E0, E1, p)) / n;
    return TS_OK;
}
