/* Onboard reference layer: the inertial reference vectors every attitude algorithm consumes.
 *
 * One module owns what each application used to compute for itself (issue 20): the spacecraft
 * position, the Sun direction, the geomagnetic field and the ecliptic pole, all in ECI (GCRF/J2000
 * axes), each with its source, validity and age. Applications only consume ts_refs_output_t.
 *
 * Sources, in order of preference (ts_refs_source_t):
 *   1. the reference block of the data pool (a replay or an external simulator supplies
 *      position, Sun and field directly: they replace the onboard models one by one);
 *   2. the onboard position (the orbit propagator or an uplinked state, with its time tag; refused
 *      when older than max_age_us) and the onboard models at that position: the Sun series
 *      (ephem.h) and IGRF (igrf.h) of the configured degree;
 *   3. none: the item is invalid; never a guessed or an old value beyond its age limit.
 *
 * Rates: the caller steps the module at the rate of its fastest consumer; the expensive models
 * run at their own periods (field_period_us, sun_period_us) and are carried between evaluations
 * (the field linearly extrapolated from the last two evaluations, as ROSAT's onboard model did;
 * the Sun held). A period of 0 evaluates at every step.
 *
 * IGRF validity (the models a flight image carries, ts_igrf14_onboard: the definitive interval
 * 2020-2025 and the 2025-2030 forecast): a date inside a carried interval gives a valid field
 * from that interval; a date beyond the newest interval's secular-variation range still gives the
 * field, extrapolated, flagged field_stale with model_age_yr beyond it (stale tables flew on ROSAT
 * and SCD1); a date before the oldest carried interval gives no field (an older model is uplinked
 * with the IGRF table-upload telecommands, igrf.h). */
#ifndef TOPSPIN_REFS_H
#define TOPSPIN_REFS_H

#include <stdbool.h>
#include <stdint.h>
#include "topspin/igrf.h"
#include "topspin/status.h"
#include "topspin/time.h"

typedef enum {
    TS_REFS_SRC_NONE = 0,
    TS_REFS_SRC_BLOCK = 1, /* the data pool's reference block (replay, external simulator) */
    TS_REFS_SRC_ORBIT = 2, /* the onboard position: propagator or uplinked state */
    TS_REFS_SRC_MODEL = 3  /* an onboard model (Sun series, IGRF) at the chosen position */
} ts_refs_source_t;

typedef struct {
    unsigned field_degree;        /* onboard IGRF degree 1..13; 0: no onboard field model */
    ts_time_us_t field_period_us; /* onboard field evaluated every period (0: every step) */
    bool field_extrapolate;       /* between evaluations: linear from the last two (else held) */
    ts_time_us_t sun_period_us;   /* onboard Sun series every period (0: every step), held */
    bool sun_from_spacecraft;     /* Sun direction from the spacecraft (parallax), else Earth */
    bool sun_apparent;            /* apparent Sun (annual aberration, ts_sun_eci), else geometric */
    bool pole_of_date;            /* ecliptic pole of date (IAU 1976), else of J2000 */
    ts_time_us_t max_age_us;      /* oldest onboard position accepted (0: this step's only) */
    /* NULL-terminated list of field models in chronological order; NULL: ts_igrf14_onboard */
    const ts_igrf_model_t *const *field_models;
} ts_refs_config_t;

typedef struct {
    /* reference block (ts_sensors_t.ref) */
    bool block_pos_valid, block_sun_valid, block_field_valid;
    double block_r_eci_km[3];
    double block_sun_eci[3]; /* unit or not: normalised here */
    double block_b_eci_nT[3];
    /* onboard position with its time tag */
    bool orbit_valid;
    ts_time_us_t orbit_t_us;
    double orbit_r_eci_km[3];
} ts_refs_input_t;

typedef struct {
    uint8_t pos_source, sun_source, field_source; /* ts_refs_source_t */
    bool pos_valid, sun_valid, field_valid;
    bool field_stale;    /* date beyond the model's validity: extrapolated secular variation */
    double r_eci_km[3];  /* position */
    double alt_km;       /* |r| - WGS-84 equatorial radius (valid with pos_valid) */
    double sun_eci[3];   /* unit vector to the Sun */
    double b_eci_nT[3];  /* geomagnetic field */
    double pole_eci[3];  /* ecliptic north pole, unit (always valid after init) */
    double field_age_s;  /* time since the onboard field evaluation (0 for the block) */
    double model_age_yr; /* years beyond the field model's validity (0 when valid) */
} ts_refs_output_t;

typedef struct {
    ts_time_us_t t_field_us[2]; /* [0] older, [1] newer onboard field evaluation */
    double b_field_nT[2][3];
    uint8_t n_field;
    double field_age_yr; /* model age of the newer evaluation */
    bool field_stale;
    ts_time_us_t t_sun_us;
    double sun_geo_eci[3]; /* at t_sun_us: geocentric position (km), or unit when apparent */
    double sun_dist_km;    /* Earth-Sun distance (apparent series) */
    bool have_sun;
    ts_time_us_t t_pole_us;
    double pole_eci[3]; /* ecliptic pole at t_pole_us (re-evaluated daily: it moves 47"/cy) */
    bool pole_of_date;  /* the kind held in pole_eci */
} ts_refs_state_t;

/* The model of the list for a decimal year: the interval that contains it (TS_OK), the newest
 * one beyond its end (TS_ERR_LIMIT: stale, *age_yr = years beyond), NULL before the oldest. */
const ts_igrf_model_t *ts_refs_field_model(const ts_igrf_model_t *const *models, double year,
                                           ts_status_t *validity, double *age_yr);

/* Check the configuration (degree 0..13, periods and age >= 0); clears the state. */
ts_status_t ts_refs_init(ts_refs_state_t *s, const ts_refs_config_t *c);
/* Forget every evaluation (next step evaluates afresh). */
void ts_refs_reset(ts_refs_state_t *s);
/* Reference vectors at t_us. TS_OK when the position and at least one of Sun or field are
 * valid; TS_ERR_INVALID_INPUT when no position is available (out still fully defined: every
 * item invalid except the pole); TS_ERR_ARG for NULL pointers. */
ts_status_t ts_refs_step(ts_refs_state_t *s, const ts_refs_config_t *c, ts_time_us_t t_us,
                         const ts_refs_input_t *in, ts_refs_output_t *out);

#endif
