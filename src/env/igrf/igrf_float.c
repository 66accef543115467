/* IGRF synthesis, float build for single-precision FPUs (definitions in include/topspin/igrf.h).
 * Same kernel as the double build (igrf_synth.inc) instantiated with float; the only libm calls
 * are sqrtf (ECEF entry) and sinf/cosf (geocentric entry), outside the loops. */
#include <math.h>
#include "igrf_internal.h"

#define IGRF_REAL float
#define IGRF_MODEL ts_igrf_model_f_t
#define IGRF_SUFFIX _f
#define IGRF_SQRT sqrtf
#define IGRF_REC_A ts_igrf_rec_a_f
#define IGRF_REC_B ts_igrf_rec_b_f
#define IGRF_REC_C ts_igrf_rec_c_f
#define IGRF_REC_D ts_igrf_rec_d_f
#include "igrf_synth.inc"

ts_status_t ts_igrf_ecef_f(const ts_igrf_model_f_t *m, float year, unsigned degree,
                           const float r_ecef_km[3], float b_ecef_nT[3])
{
    return igrf_ecef_f(m, year, degree, r_ecef_km, b_ecef_nT);
}

ts_status_t ts_igrf_geocentric_f(const ts_igrf_model_f_t *m, float year, unsigned degree,
                                 float lat_gc_rad, float lon_rad, float r_km, float b_ned_nT[3])
{
    ts_status_t st = check_args_f(m, year, degree);
    if (st != TS_OK) {
        return st;
    }
    if (!b_ned_nT) {
        return TS_ERR_ARG;
    }
    if (!isfinite(lon_rad) || !(fabsf(lat_gc_rad) <= 1.57079637f) || !(r_km >= 1000.0f) ||
        !(r_km <= 1.0e6f)) {
        return TS_ERR_RANGE;
    }
    float b[3];
    igrf_synth_f(m, year - m->epoch_yr, degree, sinf(lat_gc_rad), fmaxf(cosf(lat_gc_rad), 0.0f),
                 cosf(lon_rad), sinf(lon_rad), r_km, b);
    b_ned_nT[0] = -b[1];
    b_ned_nT[1] = b[2];
    b_ned_nT[2] = -b[0];
    return validity_f(m, year);
}
