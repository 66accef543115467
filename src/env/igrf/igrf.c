/* IGRF synthesis, double build, and model handling (definitions in include/topspin/igrf.h). */
#include <math.h>
#include <string.h>
#include "igrf_internal.h"
#include "topspin/ephem.h"
#include "topspin/math.h"

#define IGRF_REAL double
#define IGRF_MODEL ts_igrf_model_t
#define IGRF_SUFFIX _d
#define IGRF_SQRT sqrt
#define IGRF_REC_A ts_igrf_rec_a
#define IGRF_REC_B ts_igrf_rec_b
#define IGRF_REC_C ts_igrf_rec_c
#define IGRF_REC_D ts_igrf_rec_d
#include "igrf_synth.inc"

#define MAX_EXTRAPOLATION_YR 10.0

ts_status_t ts_igrf_model_from_table(const ts_igrf_table_t *t, double year, ts_igrf_model_t *out)
{
    if (!t || !out || t->n_epochs < 2u || t->nmax < 1u || t->nmax > TS_IGRF_NMAX) {
        return TS_ERR_ARG;
    }
    const unsigned last = t->n_epochs - 1U;
    if (!(year >= t->epoch_yr[0]) || !(year <= t->epoch_yr[last] + MAX_EXTRAPOLATION_YR)) {
        return TS_ERR_RANGE;
    }
    unsigned i = 0; /* interval [epoch i, epoch i+1] */
    while (i + 1U < last && year >= t->epoch_yr[i + 1U]) {
        i++;
    }
    const double span = t->epoch_yr[i + 1U] - t->epoch_yr[i];
    (void)memset(out, 0, sizeof *out);
    out->epoch_yr = t->epoch_yr[i];
    out->valid_from_yr = t->epoch_yr[i];
    out->valid_to_yr = t->epoch_yr[i + 1U];
    out->nmax = t->nmax;
    for (unsigned k = 0; k < TS_IGRF_NCOEF; k++) {
        out->g_nT[k] = t->g_nT[i][k];
        out->h_nT[k] = t->h_nT[i][k];
        out->gdot_nTpyr[k] = (t->g_nT[i + 1U][k] - t->g_nT[i][k]) / span;
        out->hdot_nTpyr[k] = (t->h_nT[i + 1U][k] - t->h_nT[i][k]) / span;
    }
    return TS_OK;
}

static bool coef_ok(double v, double lim)
{
    return isfinite(v) && fabs(v) <= lim;
}

ts_status_t ts_igrf_model_check(const ts_igrf_model_t *m)
{
    if (!m) {
        return TS_ERR_ARG;
    }
    if (m->nmax < 1u || m->nmax > TS_IGRF_NMAX || !(m->epoch_yr >= 1900.0) ||
        !(m->epoch_yr <= 2100.0) || !(m->valid_from_yr <= m->valid_to_yr) ||
        !(m->valid_to_yr - m->valid_from_yr <= 20.0) || !isfinite(m->valid_from_yr) ||
        !isfinite(m->valid_to_yr)) {
        return TS_ERR_RANGE;
    }
    const double g10 = fabs(m->g_nT[TS_IGRF_IDX(1, 0)]);
    if (!(g10 >= 20000.0 && g10 <= 40000.0)) {
        return TS_ERR_RANGE;
    }
    for (unsigned n = 1; n <= TS_IGRF_NMAX; n++) {
        for (unsigned j = 0; j <= n; j++) {
            const unsigned k = TS_IGRF_IDX(n, j);
            const double lim = (n > m->nmax) ? 0.0 : (n == 1u ? 40000.0 : 10000.0);
            const double lim_sv = (n > m->nmax) ? 0.0 : 200.0;
            if (!coef_ok(m->g_nT[k], lim) || !coef_ok(m->h_nT[k], j == 0u ? 0.0 : lim) ||
                !coef_ok(m->gdot_nTpyr[k], lim_sv) ||
                !coef_ok(m->hdot_nTpyr[k], j == 0u ? 0.0 : lim_sv)) {
                return TS_ERR_RANGE;
            }
        }
    }
    return TS_OK;
}

void ts_igrf_model_to_float(const ts_igrf_model_t *m, ts_igrf_model_f_t *out)
{
    out->epoch_yr = (float)m->epoch_yr;
    out->valid_from_yr = (float)m->valid_from_yr;
    out->valid_to_yr = (float)m->valid_to_yr;
    out->nmax = m->nmax;
    for (unsigned k = 0; k < TS_IGRF_NCOEF; k++) {
        out->g_nT[k] = (float)m->g_nT[k];
        out->h_nT[k] = (float)m->h_nT[k];
        out->gdot_nTpyr[k] = (float)m->gdot_nTpyr[k];
        out->hdot_nTpyr[k] = (float)m->hdot_nTpyr[k];
    }
}

/* Geocentric synthesis from the cos/sin of colatitude and longitude; fills both outputs. */
static ts_status_t geocentric_cs(const ts_igrf_model_t *m, double year, unsigned degree, double ct,
                                 double st, double cl, double sl, double r_km, ts_igrf_field_t *out)
{
    double b_sph[3];
    igrf_synth_d(m, year - m->epoch_yr, degree, ct, st, cl, sl, r_km, b_sph);
    out->b_ned_nT[0] = -b_sph[1];
    out->b_ned_nT[1] = b_sph[2];
    out->b_ned_nT[2] = -b_sph[0];
    sph_to_ecef_d(b_sph, ct, st, cl, sl, out->b_ecef_nT);
    return validity_d(m, year);
}

ts_status_t ts_igrf_geocentric(const ts_igrf_model_t *m, double year, unsigned degree,
                               double lat_gc_rad, double lon_rad, double r_km, ts_igrf_field_t *out)
{
    ts_status_t st = check_args_d(m, year, degree);
    if (st != TS_OK) {
        return st;
    }
    if (!out || !isfinite(lon_rad) || !(fabs(lat_gc_rad) <= 0.5 * TS_PI) || !(r_km >= 1000.0) ||
        !(r_km <= 1.0e6)) {
        return out ? TS_ERR_RANGE : TS_ERR_ARG;
    }
    /* colatitude theta = pi/2 - lat: cos(theta) = sin(lat), sin(theta) = cos(lat) >= 0 */
    return geocentric_cs(m, year, degree, sin(lat_gc_rad), fmax(cos(lat_gc_rad), 0.0), cos(lon_rad),
                         sin(lon_rad), r_km, out);
}

ts_status_t ts_igrf_geodetic(const ts_igrf_model_t *m, double year, unsigned degree,
                             double lat_gd_rad, double lon_rad, double h_km, ts_igrf_field_t *out)
{
    ts_status_t st = check_args_d(m, year, degree);
    if (st != TS_OK) {
        return st;
    }
    if (!out || !isfinite(lon_rad) || !(fabs(lat_gd_rad) <= 0.5 * TS_PI) || !(h_km >= -100.0) ||
        !(h_km <= 1.0e6)) {
        return out ? TS_ERR_RANGE : TS_ERR_ARG;
    }
    double r_ecef[3];
    (void)ts_geodetic_to_ecef(lat_gd_rad, lon_rad, h_km, r_ecef); /* inputs checked above */
    const double rho = hypot(r_ecef[0], r_ecef[1]);
    const double r_km = hypot(rho, r_ecef[2]);
    const double ct = r_ecef[2] / r_km, stt = rho / r_km;
    const double cl = cos(lon_rad), sl = sin(lon_rad);
    st = geocentric_cs(m, year, degree, ct, stt, cl, sl, r_km, out);
    /* rotate geocentric NED to geodetic NED about east by psi = lat_gd - lat_gc
     * (as the IGRF reference code: X' = X cos psi + Z sin psi, Z' = Z cos psi - X sin psi) */
    const double sgd = sin(lat_gd_rad), cgd = cos(lat_gd_rad);
    const double cpsi = cgd * stt + sgd * ct, spsi = sgd * stt - cgd * ct;
    const double x = out->b_ned_nT[0], z = out->b_ned_nT[2];
    out->b_ned_nT[0] = x * cpsi + z * spsi;
    out->b_ned_nT[2] = z * cpsi - x * spsi;
    return st;
}

ts_status_t ts_igrf_ecef(const ts_igrf_model_t *m, double year, unsigned degree,
                         const double r_ecef_km[3], double b_ecef_nT[3])
{
    return igrf_ecef_d(m, year, degree, r_ecef_km, b_ecef_nT);
}

ts_status_t ts_igrf_eci(const ts_igrf_model_t *m, ts_time_us_t t_us, unsigned degree,
                        const double r_eci_km[3], double b_eci_nT[3])
{
    if (!m || !r_eci_km || !b_eci_nT) {
        return TS_ERR_ARG;
    }
    ts_m3_t A;
    (void)ts_dcm_ecef_from_eci(t_us, TS_EARTH_ROT_J2000, &A);
    double r_ecef[3], b_ecef[3];
    ts_m3_mul_v3(r_ecef, &A, r_eci_km);
    ts_status_t st = ts_igrf_ecef(m, ts_time_decimal_year(t_us), degree, r_ecef, b_ecef);
    if (st == TS_OK || st == TS_ERR_LIMIT) {
        ts_m3_tmul_v3(b_eci_nT, &A, b_ecef);
    }
    return st;
}
