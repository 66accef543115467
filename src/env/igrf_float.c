/* IGRF synthesis, float build for single-precision FPUs (definitions in include/topspin/igrf.h).
 * Same kernel as the double build (igrf_synth.inc) instantiated with float; the only libm calls
 * are sqrtf (ECEF entry) and sinf/cosf (geocentric entry), outside the loops. */
#include <math.h>
#include "igrf_internal.h"

#define IGRF_REAL float
#define IGRF_MODEL ts_igrf_model_f_t
#define IGRF_SYNTH igrf_synth_f
#define IGRF_REC_A ts_igrf_rec_a_f
#define IGRF_REC_B ts_igrf_rec_b_f
#define IGRF_REC_C ts_igrf_rec_c_f
#define IGRF_REC_D ts_igrf_rec_d_f
#include "igrf_synth.inc"

static ts_status_t check_args_f(const ts_igrf_model_f_t *m, float year, unsigned degree)
{
    if (!m)
        return TS_ERR_ARG;
    if (degree < 1U || degree > m->nmax || !isfinite(year))
        return TS_ERR_RANGE;
    return TS_OK;
}

static ts_status_t validity_f(const ts_igrf_model_f_t *m, float year)
{
    return (year < m->valid_from_yr || year > m->valid_to_yr) ? TS_ERR_LIMIT : TS_OK;
}

ts_status_t ts_igrf_ecef_f(const ts_igrf_model_f_t *m, float year, unsigned degree,
                           const float r_ecef_km[3], float b_ecef_nT[3])
{
    ts_status_t st = check_args_f(m, year, degree);
    if (st != TS_OK)
        return st;
    if (!r_ecef_km || !b_ecef_nT)
        return TS_ERR_ARG;
    const float rho2 = r_ecef_km[0] * r_ecef_km[0] + r_ecef_km[1] * r_ecef_km[1];
    const float r_km = sqrtf(rho2 + r_ecef_km[2] * r_ecef_km[2]);
    if (!(r_km >= 1000.0f) || !(r_km <= 1.0e6f)) /* also catches NaN and inf */
        return TS_ERR_RANGE;
    const float rho = sqrtf(rho2);
    float cl = 1.0f, sl = 0.0f;
    if (rho > 1e-6f * r_km) {
        cl = r_ecef_km[0] / rho;
        sl = r_ecef_km[1] / rho;
    }
    const float ct = r_ecef_km[2] / r_km, stt = rho / r_km;
    float b[3];
    igrf_synth_f(m, year - m->epoch_yr, degree, ct, stt, cl, sl, r_km, b);
    const float b_rho = b[0] * stt + b[1] * ct;
    b_ecef_nT[0] = b_rho * cl - b[2] * sl;
    b_ecef_nT[1] = b_rho * sl + b[2] * cl;
    b_ecef_nT[2] = b[0] * ct - b[1] * stt;
    return validity_f(m, year);
}

ts_status_t ts_igrf_geocentric_f(const ts_igrf_model_f_t *m, float year, unsigned degree,
                                 float lat_gc_rad, float lon_rad, float r_km, float b_ned_nT[3])
{
    ts_status_t st = check_args_f(m, year, degree);
    if (st != TS_OK)
        return st;
    if (!b_ned_nT)
        return TS_ERR_ARG;
    if (!isfinite(lon_rad) || !(fabsf(lat_gc_rad) <= 1.57079637f) || !(r_km >= 1000.0f) ||
        !(r_km <= 1.0e6f))
        return TS_ERR_RANGE;
    float b[3];
    igrf_synth_f(m, year - m->epoch_yr, degree, sinf(lat_gc_rad), fmaxf(cosf(lat_gc_rad), 0.0f),
                 cosf(lon_rad), sinf(lon_rad), r_km, b);
    b_ned_nT[0] = -b[1];
    b_ned_nT[1] = b[2];
    b_ned_nT[2] = -b[0];
    return validity_f(m, year);
}
