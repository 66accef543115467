/* Onboard reference layer (include/topspin/refs.h). */
#include "topspin/refs.h"
#include <math.h>
#include <string.h>
#include "topspin/ephem.h"
#include "topspin/math.h"

#define REFS_EARTH_RADIUS_KM 6378.137             /* WGS-84 equatorial radius */
#define REFS_POLE_PERIOD_US (86400 * TS_US_PER_S) /* the pole of date moves 0.013"/day */

const ts_igrf_model_t *ts_refs_field_model(const ts_igrf_model_t *const *models, double year,
                                           ts_status_t *validity, double *age_yr)
{
    const ts_igrf_model_t *const *list = models ? models : ts_igrf14_onboard;
    const ts_igrf_model_t *newest = NULL;
    *validity = TS_ERR_RANGE;
    *age_yr = 0.0;
    if (!isfinite(year)) {
        return NULL;
    }
    for (size_t i = 0; list[i]; i++) {
        const ts_igrf_model_t *m = list[i];
        if (year >= m->valid_from_yr && year <= m->valid_to_yr) {
            *validity = TS_OK;
            return m;
        }
        newest = m;
    }
    if (newest && year > newest->valid_to_yr) {
        *validity = TS_ERR_LIMIT; /* beyond the secular-variation range: stale, still a field */
        *age_yr = year - newest->valid_to_yr;
        return newest;
    }
    return NULL; /* before the oldest interval carried */
}

ts_status_t ts_refs_init(ts_refs_state_t *s, const ts_refs_config_t *c)
{
    if (!s || !c) {
        return TS_ERR_ARG;
    }
    if (c->field_degree > TS_IGRF_NMAX || c->field_period_us < 0 || c->sun_period_us < 0 ||
        c->max_age_us < 0) {
        return TS_ERR_RANGE;
    }
    ts_refs_reset(s);
    return TS_OK;
}

void ts_refs_reset(ts_refs_state_t *s)
{
    if (s != NULL) {
        (void)memset(s, 0, sizeof *s);
    }
}

/* Position: the reference block's, else the onboard one if fresh enough. */
static void position(const ts_refs_config_t *c, ts_time_us_t t_us, const ts_refs_input_t *in,
                     ts_refs_output_t *out)
{
    if (in->block_pos_valid && ts_v3_is_finite(in->block_r_eci_km)) {
        ts_v3_copy(out->r_eci_km, in->block_r_eci_km);
        out->pos_source = TS_REFS_SRC_BLOCK;
    } else if (in->orbit_valid && ts_v3_is_finite(in->orbit_r_eci_km) && in->orbit_t_us <= t_us &&
               t_us - in->orbit_t_us <= c->max_age_us) {
        ts_v3_copy(out->r_eci_km, in->orbit_r_eci_km);
        out->pos_source = TS_REFS_SRC_ORBIT;
    } else {
        return;
    }
    const double r = ts_v3_norm(out->r_eci_km);
    if (!(r > 0.0)) {
        return;
    }
    out->pos_valid = true;
    out->alt_km = r - REFS_EARTH_RADIUS_KM;
}

/* Evaluation due: never done, period elapsed, or time went backwards (a reset of the clock). */
static bool due(bool have, ts_time_us_t t_last_us, ts_time_us_t period_us, ts_time_us_t t_us)
{
    return !have || t_us < t_last_us || t_us - t_last_us >= period_us;
}

static void sun(ts_refs_state_t *s, const ts_refs_config_t *c, ts_time_us_t t_us,
                const ts_refs_input_t *in, ts_refs_output_t *out)
{
    if (in->block_sun_valid && ts_v3_unit(out->sun_eci, in->block_sun_eci) == TS_OK) {
        out->sun_valid = true;
        out->sun_source = TS_REFS_SRC_BLOCK;
        return;
    }
    if (due(s->have_sun, s->t_sun_us, c->sun_period_us, t_us)) {
        const ts_status_t st = c->sun_apparent ? ts_sun_eci(t_us, s->sun_geo_eci, &s->sun_dist_km)
                                               : ts_sun_pos_eci(t_us, s->sun_geo_eci);
        s->have_sun = st == TS_OK && ts_v3_is_finite(s->sun_geo_eci);
        s->t_sun_us = t_us;
    }
    if (!s->have_sun) {
        return;
    }
    double d[3];
    if (c->sun_apparent && !c->sun_from_spacecraft) {
        ts_v3_copy(out->sun_eci, s->sun_geo_eci); /* the series gives the unit vector */
        out->sun_valid = true;
        out->sun_source = TS_REFS_SRC_MODEL;
        return;
    }
    if (c->sun_apparent) {
        ts_v3_scale(d, s->sun_dist_km, s->sun_geo_eci);
    } else {
        ts_v3_copy(d, s->sun_geo_eci);
    }
    if (c->sun_from_spacecraft) {
        if (!out->pos_valid) {
            return;
        }
        ts_v3_sub(d, d, out->r_eci_km); /* spacecraft -> Sun */
    }
    if (ts_v3_unit(out->sun_eci, d) == TS_OK) {
        out->sun_valid = true;
        out->sun_source = TS_REFS_SRC_MODEL;
    }
}

/* Onboard IGRF at the position, evaluated every field_period_us. */
static void field_eval(ts_refs_state_t *s, const ts_refs_config_t *c, ts_time_us_t t_us,
                       const double r_eci_km[3])
{
    ts_status_t validity;
    double age_yr;
    const ts_igrf_model_t *m =
        ts_refs_field_model(c->field_models, ts_time_decimal_year(t_us), &validity, &age_yr);
    double b[3];
    if (!m || ts_igrf_eci(m, t_us, c->field_degree, r_eci_km, b) != validity ||
        !ts_v3_is_finite(b)) {
        s->n_field = 0; /* no field: never an old one carried on */
        return;
    }
    s->t_field_us[0] = s->t_field_us[1];
    ts_v3_copy(s->b_field_nT[0], s->b_field_nT[1]);
    s->t_field_us[1] = t_us;
    ts_v3_copy(s->b_field_nT[1], b);
    s->n_field = s->n_field < 2u ? (uint8_t)(s->n_field + 1u) : 2u;
    s->field_stale = validity == TS_ERR_LIMIT;
    s->field_age_yr = age_yr;
}

static void field(ts_refs_state_t *s, const ts_refs_config_t *c, ts_time_us_t t_us,
                  const ts_refs_input_t *in, ts_refs_output_t *out)
{
    if (in->block_field_valid && ts_v3_is_finite(in->block_b_eci_nT)) {
        ts_v3_copy(out->b_eci_nT, in->block_b_eci_nT);
        out->field_valid = true;
        out->field_source = TS_REFS_SRC_BLOCK;
        return;
    }
    if (c->field_degree == 0u || !out->pos_valid) {
        return;
    }
    if (due(s->n_field > 0u, s->t_field_us[1], c->field_period_us, t_us)) {
        field_eval(s, c, t_us, out->r_eci_km);
    }
    if (s->n_field == 0u) {
        return;
    }
    double k = 0.0; /* extrapolation factor from the last two evaluations */
    if (c->field_extrapolate && s->n_field == 2u && s->t_field_us[1] > s->t_field_us[0]) {
        k = (double)(t_us - s->t_field_us[1]) / (double)(s->t_field_us[1] - s->t_field_us[0]);
    }
    double d[3];
    ts_v3_sub(d, s->b_field_nT[1], s->b_field_nT[0]);
    ts_v3_axpy(out->b_eci_nT, k, d, s->b_field_nT[1]);
    out->field_valid = true;
    out->field_source = TS_REFS_SRC_MODEL;
    out->field_stale = s->field_stale;
    out->model_age_yr = s->field_age_yr;
    out->field_age_s = (double)(t_us - s->t_field_us[1]) * 1e-6;
}

ts_status_t ts_refs_step(ts_refs_state_t *s, const ts_refs_config_t *c, ts_time_us_t t_us,
                         const ts_refs_input_t *in, ts_refs_output_t *out)
{
    if (!s || !c || !in || !out) {
        return TS_ERR_ARG;
    }
    (void)memset(out, 0, sizeof *out);
    if (s->pole_of_date != c->pole_of_date ||
        due(s->pole_eci[2] != 0.0, s->t_pole_us, REFS_POLE_PERIOD_US, t_us)) {
        (void)ts_ecliptic_pole_eci(t_us, c->pole_of_date, s->pole_eci);
        s->t_pole_us = t_us;
        s->pole_of_date = c->pole_of_date;
    }
    ts_v3_copy(out->pole_eci, s->pole_eci);
    position(c, t_us, in, out);
    sun(s, c, t_us, in, out);
    field(s, c, t_us, in, out);
    if (!out->pos_valid) {
        return TS_ERR_INVALID_INPUT;
    }
    return out->sun_valid || out->field_valid ? TS_OK : TS_ERR_INVALID_INPUT;
}
