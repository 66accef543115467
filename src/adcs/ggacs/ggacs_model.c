/* Onboard reference model for the GGACS pole-pass prediction and libration monitor: circular
 * orbit with J2 node drift, tilted-dipole geomagnetic field rotating with the Earth. */
#include <math.h>
#include "topspin/ggacs.h"
#include "topspin/math.h"

#define MU_KM3PS2 398600.4418 /* EGM96 / WGS-84 */
#define RE_KM 6378.137
#define J2 1.08262668e-3
#define IGRF_REF_KM 6371.2 /* IGRF reference radius */

void ts_ggacs_model_default(ts_ggacs_model_config_t *m)
{
    m->sma_km = RE_KM + 800.0;
    m->inc_rad = 90.0 * TS_DEG2RAD;
    m->raan_rad = 0.0;
    m->u0_rad = 0.0;
    m->t0_us = 0;
    /* IGRF-14, epoch 2025.0, degree 1 */
    m->g10_nT = -29350.0;
    m->g11_nT = -1410.3;
    m->h11_nT = 4545.5;
}

/* B = (a/r)^3 [3 (d.r^) r^ - d], d = (g11, h11, g10): the degree-1 term of the IGRF potential
 * V = a (a/r)^2 [g10 cos(th) + (g11 cos(ph) + h11 sin(ph)) sin(th)], B = -grad V. */
void ts_ggacs_dipole_ecef(const ts_ggacs_model_config_t *m, const double r_ecef_km[3],
                          double b_ecef_nT[3])
{
    double d[3] = {m->g11_nT, m->h11_nT, m->g10_nT}, u[3];
    double r = ts_v3_norm(r_ecef_km);
    ts_v3_scale(u, 1.0 / r, r_ecef_km);
    double k = pow(IGRF_REF_KM / r, 3.0);
    ts_v3_scale(b_ecef_nT, 3.0 * ts_v3_dot(d, u), u);
    ts_v3_sub(b_ecef_nT, b_ecef_nT, d);
    ts_v3_scale(b_ecef_nT, k, b_ecef_nT);
}

ts_status_t ts_ggacs_model_eval(const ts_ggacs_model_config_t *m, ts_time_us_t t_us,
                                double r_eci_km[3], double b_eci_nT[3])
{
    if (!m || !r_eci_km || !b_eci_nT || !(m->sma_km > RE_KM) || !isfinite(m->inc_rad)) {
        return TS_ERR_ARG;
    }
    double dt_s = (double)(t_us - m->t0_us) * 1e-6;
    double n = sqrt(MU_KM3PS2 / (m->sma_km * m->sma_km * m->sma_km));
    double p = RE_KM / m->sma_km;
    double raan_dot = -1.5 * n * J2 * p * p * cos(m->inc_rad); /* Vallado eq 9-41, e = 0 */
    double raan = m->raan_rad + raan_dot * dt_s, u = m->u0_rad + n * dt_s;
    double cu = cos(u), su = sin(u), ci = cos(m->inc_rad), si = sin(m->inc_rad);
    double co = cos(raan), so = sin(raan);
    ts_v3_set(r_eci_km, m->sma_km * (co * cu - so * su * ci), m->sma_km * (so * cu + co * su * ci),
              m->sma_km * su * si);
    /* Earth rotation angle (IERS 2010 eq 5.15) with UT1 = UTC */
    double era = TS_TWO_PI * (0.7790572732640 + 1.00273781191135448 * ts_time_days_ut1(t_us));
    double ce = cos(era), se = sin(era), r_ecef[3], b_ecef[3];
    ts_v3_set(r_ecef, ce * r_eci_km[0] + se * r_eci_km[1], -se * r_eci_km[0] + ce * r_eci_km[1],
              r_eci_km[2]);
    ts_ggacs_dipole_ecef(m, r_ecef, b_ecef);
    ts_v3_set(b_eci_nT, ce * b_ecef[0] - se * b_ecef[1], se * b_ecef[0] + ce * b_ecef[1],
              b_ecef[2]);
    return TS_OK;
}
