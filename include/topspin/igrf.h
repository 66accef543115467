/* IGRF geomagnetic main field: spherical-harmonic synthesis (onboard, double and float builds).
 *
 * Model: IGRF-14 (Alken et al. 2025), Schmidt semi-normalised Gauss coefficients g_n^m, h_n^m
 * in nT on the reference sphere a = 6371.2 km, piecewise linear in time. The potential is
 *   V = a sum_{n=1..N} (a/r)^(n+1) sum_{m=0..n} (g_n^m cos(m lon) + h_n^m sin(m lon)) P_n^m(cos th)
 * and B = -grad V (docs/env.md, eqs. 1-2). The degree N is chosen at run time (1..nmax).
 *
 * Conventions:
 * - Geocentric input: geocentric latitude, longitude (east positive) in rad, radius in km.
 *   Geodetic input: WGS-84 geodetic latitude, longitude in rad, height above the ellipsoid in km.
 * - b_ned_nT is (X north, Y east, Z down) in the local frame of the input: geocentric NED for
 *   geocentric input, geodetic NED for geodetic input (the IGRF reference code's X, Y, Z).
 *   b_ecef_nT is in the Earth-fixed frame (ITRF axes: x to lon 0 on the equator, z to the north
 *   pole). At a geographic pole the north/east axes follow the longitude passed in.
 * - ECI is GCRF/J2000 mean equator and equinox; ts_igrf_eci() goes ECI -> ECEF with the
 *   J2000-consistent rotation of ephem.h (precession + GMST).
 * - Time: decimal year as the IGRF reference code counts it (ts_time_decimal_year).
 * - A model holds one reference epoch t0 with its secular variation:
 *   g(t) = g_nT + gdot_nTpyr (t - t0). Outside [valid_from_yr, valid_to_yr] the field is still
 *   computed (stale tables flew on ROSAT and SCD1) and the status is TS_ERR_LIMIT.
 *
 * Coefficient index of (n, m): TS_IGRF_IDX(n, m) = n (n + 1) / 2 + m (index 0 = (0,0), unused).
 * No heap, no static mutable state; the singularity at the poles is removed by recurring on
 * P_n^m / sin(theta) (docs/env.md, eq. 4), so no division by sin(theta) occurs anywhere.
 */
#ifndef TOPSPIN_IGRF_H
#define TOPSPIN_IGRF_H

#include <stddef.h>
#include <stdint.h>
#include "topspin/status.h"
#include "topspin/time.h"

#define TS_IGRF_NMAX 13
#define TS_IGRF_IDX(n, m) ((n) * ((n) + 1) / 2 + (m))
#define TS_IGRF_NCOEF 105 /* TS_IGRF_IDX(13, 13) + 1 */
#define TS_IGRF_A_KM 6371.2

/* One epoch with its secular variation (what a flight image holds and what a telecommand loads). */
typedef struct {
    double epoch_yr;      /* t0 of g_nT, h_nT (decimal year) */
    double valid_from_yr; /* validity interval: outside it the status is TS_ERR_LIMIT */
    double valid_to_yr;
    uint8_t nmax; /* highest degree held, 1..13; higher coefficients are zero */
    double g_nT[TS_IGRF_NCOEF];
    double h_nT[TS_IGRF_NCOEF];
    double gdot_nTpyr[TS_IGRF_NCOEF];
    double hdot_nTpyr[TS_IGRF_NCOEF];
} ts_igrf_model_t;

/* Single-precision copy of a model for the float synthesis (Cortex-M4F). */
typedef struct {
    float epoch_yr, valid_from_yr, valid_to_yr;
    uint8_t nmax;
    float g_nT[TS_IGRF_NCOEF];
    float h_nT[TS_IGRF_NCOEF];
    float gdot_nTpyr[TS_IGRF_NCOEF];
    float hdot_nTpyr[TS_IGRF_NCOEF];
} ts_igrf_model_f_t;

/* The full multi-epoch history (IGRF/DGRF epochs, linear in between; the last epoch is the
 * forecast defining the secular variation). Host tools and tests. */
typedef struct {
    uint8_t n_epochs;
    uint8_t nmax;
    const double *epoch_yr;
    const double (*g_nT)[TS_IGRF_NCOEF];
    const double (*h_nT)[TS_IGRF_NCOEF];
} ts_igrf_table_t;

/* Generated at build time from data/igrf/IGRF14.shc (tools/igrf_gen.py). */
extern const ts_igrf_table_t ts_igrf14_table;
extern const ts_igrf_model_t ts_igrf14_model; /* epoch 2025.0 + SV, valid 2025.0-2030.0 */
/* The definitive interval before it: DGRF 2020 with the linear change to IGRF 2025, valid
 * 2020.0-2025.0; ts_igrf14_onboard = {&ts_igrf14_model_prev, &ts_igrf14_model, NULL}: the
 * intervals a flight image carries, oldest first (refs.h chooses among them by date). */
extern const ts_igrf_model_t ts_igrf14_model_prev;
extern const ts_igrf_model_t *const ts_igrf14_onboard[];

typedef struct {
    double b_ned_nT[3];  /* X north, Y east, Z down, local frame of the input */
    double b_ecef_nT[3]; /* Earth-fixed */
} ts_igrf_field_t;

/* Model of the interval of table that contains year (linear interpolation between epochs,
 * extrapolation with the last interval's slope after the last epoch). TS_ERR_RANGE when year is
 * before the first epoch or more than 10 years past the last one. */
ts_status_t ts_igrf_model_from_table(const ts_igrf_table_t *table, double year,
                                     ts_igrf_model_t *out);
/* Range check of a model (telecommand upload): nmax 1..13, epoch 1900..2100, validity ordered,
 * |g_1^0| in [20000, 40000] nT, other |g|,|h| <= 10000 nT, |SV| <= 200 nT/yr, h_n^0 = 0,
 * coefficients above nmax zero, all finite. TS_OK or TS_ERR_RANGE. */
ts_status_t ts_igrf_model_check(const ts_igrf_model_t *m);
void ts_igrf_model_to_float(const ts_igrf_model_t *m, ts_igrf_model_f_t *out);

/* Field at a geocentric point. degree 1..m->nmax. TS_ERR_ARG / TS_ERR_RANGE for bad input
 * (out untouched); TS_ERR_LIMIT when year is outside the model's validity (out written). */
ts_status_t ts_igrf_geocentric(const ts_igrf_model_t *m, double year, unsigned degree,
                               double lat_gc_rad, double lon_rad, double r_km,
                               ts_igrf_field_t *out);
/* Field at a WGS-84 geodetic point (h_km above the ellipsoid, >= -100 km). */
ts_status_t ts_igrf_geodetic(const ts_igrf_model_t *m, double year, unsigned degree,
                             double lat_gd_rad, double lon_rad, double h_km, ts_igrf_field_t *out);
/* Field in ECEF at an ECEF position (the cheapest entry: no trigonometric call at all). */
ts_status_t ts_igrf_ecef(const ts_igrf_model_t *m, double year, unsigned degree,
                         const double r_ecef_km[3], double b_ecef_nT[3]);
/* Field in ECI (GCRF/J2000) at an ECI position and onboard time. */
ts_status_t ts_igrf_eci(const ts_igrf_model_t *m, ts_time_us_t t_us, unsigned degree,
                        const double r_eci_km[3], double b_eci_nT[3]);

/* Float build of the same synthesis (single-precision FPU): same conventions and statuses. */
ts_status_t ts_igrf_ecef_f(const ts_igrf_model_f_t *m, float year, unsigned degree,
                           const float r_ecef_km[3], float b_ecef_nT[3]);
ts_status_t ts_igrf_geocentric_f(const ts_igrf_model_f_t *m, float year, unsigned degree,
                                 float lat_gc_rad, float lon_rad, float r_km, float b_ned_nT[3]);

/* ---- run-time table upload by telecommand (opcodes 0x0101..0x0103) ----
 * The table image is TS_IGRF_TC_WORDS big-endian int32 words: 4 blocks (g, h, gdot, hdot) of
 * TS_IGRF_TC_BLOCK words each, coefficient (n, m) for n = 1..13, m = 0..n in that order;
 * g, h in units of 0.01 nT, gdot, hdot in 0.01 nT/yr (IGRF publishes 2 decimals).
 *   0x0101 BEGIN:   f64 epoch_yr, f64 valid_from_yr, f64 valid_to_yr, u8 nmax, u32 crc32
 *                   (CRC-32 of the whole 4*TS_IGRF_TC_WORDS byte image). Discards a staged image.
 *   0x0102 SEGMENT: u16 first word, then 1..15 words (4 bytes each). Words must arrive in order.
 *   0x0103 COMMIT:  no data. The staged image must be complete, match its CRC-32 and pass
 *                   ts_igrf_model_check(); then it replaces the active model. On any failure the
 *                   active model is kept and the staging is cleared. */
#define TS_TC_ENV_IGRF_BEGIN 0x0101
#define TS_TC_ENV_IGRF_SEGMENT 0x0102
#define TS_TC_ENV_IGRF_COMMIT 0x0103
#define TS_IGRF_TC_BLOCK 104 /* (n, m) pairs for n = 1..13 */
#define TS_IGRF_TC_WORDS (4 * TS_IGRF_TC_BLOCK)
#define TS_IGRF_TC_SEG_MAX_WORDS 15

typedef struct {
    ts_igrf_model_t active; /* the model in use */
    ts_igrf_model_t staged; /* the upload in progress, decoded as the segments arrive */
    uint32_t crc_expected;  /* from BEGIN */
    uint32_t crc_running;   /* CRC-32 of the words received so far */
    uint16_t words_received;
    uint8_t staging; /* 1 after BEGIN */
    uint32_t loads_ok, loads_refused;
    ts_status_t last_refusal;
} ts_igrf_store_t;

/* Start with a known-good model (e.g. ts_igrf14_model); TS_ERR_RANGE if it fails the check. */
ts_status_t ts_igrf_store_init(ts_igrf_store_t *s, const ts_igrf_model_t *initial);
/* Apply one upload telecommand. Statuses: TS_ERR_UNKNOWN_OPCODE, TS_ERR_ARG (length),
 * TS_ERR_STATE (segment/commit without BEGIN, word out of order), TS_ERR_RANGE (header or
 * model check), TS_ERR_CRC. Any refusal at COMMIT keeps the active model. */
ts_status_t ts_igrf_store_tc(ts_igrf_store_t *s, uint16_t opcode, const uint8_t *data, size_t len);
/* The same as a ts_tc_fn for ts_exec_add_tc_handler (ctx = ts_igrf_store_t *). */
struct ts_exec;
ts_status_t ts_igrf_tc_handler(void *ctx, struct ts_exec *ex, ts_time_us_t t_us, uint16_t opcode,
                               const uint8_t *data, size_t len);
/* Encode a model to the telecommand word image (ground side, tests): 4*TS_IGRF_TC_WORDS bytes.
 * TS_ERR_RANGE when a coefficient is not representable. */
ts_status_t ts_igrf_tc_encode(const ts_igrf_model_t *m, uint8_t image[4 * TS_IGRF_TC_WORDS]);

#endif
