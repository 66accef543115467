/* Eclipse by the Earth: cylindrical and conical shadow (definitions in include/topspin/ephem.h). */
#include <math.h>
#include "topspin/ephem.h"

/* Visible fraction of a disk of apparent radius a occulted by a disk of radius b whose centre
 * is c away (all angles, rad): Montenbruck & Gill (2000) eqs. 3.85-3.89. */
static double visible_fraction(double a, double b, double c, ts_shadow_t *kind)
{
    if (c >= a + b) {
        *kind = TS_SUNLIT;
        return 1.0;
    }
    if (c <= b - a) {
        *kind = TS_UMBRA;
        return 0.0;
    }
    if (c <= a - b) { /* annular: the Earth disk is entirely inside the Sun disk */
        *kind = TS_ANTUMBRA;
        return 1.0 - (b * b) / (a * a);
    }
    *kind = TS_PENUMBRA;
    const double x = (c * c + a * a - b * b) / (2.0 * c);
    const double y = sqrt(fmax(a * a - x * x, 0.0));
    const double area = a * a * acos(fmax(-1.0, fmin(1.0, x / a))) +
                        b * b * acos(fmax(-1.0, fmin(1.0, (c - x) / b))) - c * y;
    return fmin(1.0, fmax(0.0, 1.0 - area / (TS_PI * a * a)));
}

ts_status_t ts_eclipse(const double r_eci_km[3], const double r_sun_eci_km[3],
                       ts_shadow_model_t model, double *nu, ts_shadow_t *kind)
{
    if (!r_eci_km || !r_sun_eci_km || !nu || !kind || !ts_v3_is_finite(r_eci_km) ||
        !ts_v3_is_finite(r_sun_eci_km) ||
        (model != TS_SHADOW_CYLINDRICAL && model != TS_SHADOW_CONICAL)) {
        return TS_ERR_ARG;
    }
    const double r = ts_v3_norm(r_eci_km);
    if (!(r > TS_R_EARTH_KM)) {
        return TS_ERR_SINGULAR;
    }
    if (model == TS_SHADOW_CYLINDRICAL) {
        double s[3];
        if (ts_v3_unit(s, r_sun_eci_km) != TS_OK) {
            return TS_ERR_ARG;
        }
        const double along = ts_v3_dot(r_eci_km, s);
        double perp[3];
        ts_v3_axpy(perp, -along, s, r_eci_km);
        const bool shadow = along < 0.0 && ts_v3_norm(perp) < TS_R_EARTH_KM;
        *nu = shadow ? 0.0 : 1.0;
        *kind = shadow ? TS_UMBRA : TS_SUNLIT;
        return TS_OK;
    }
    double d_sun[3], to_earth[3]; /* satellite -> Sun, satellite -> Earth centre */
    ts_v3_sub(d_sun, r_sun_eci_km, r_eci_km);
    ts_v3_scale(to_earth, -1.0, r_eci_km);
    const double ds = ts_v3_norm(d_sun);
    if (!(ds > TS_R_SUN_KM)) {
        return TS_ERR_ARG;
    }
    const double a = asin(TS_R_SUN_KM / ds);  /* apparent radius of the Sun */
    const double b = asin(TS_R_EARTH_KM / r); /* apparent radius of the Earth */
    const double c = ts_v3_angle(d_sun, to_earth);
    *nu = visible_fraction(a, b, c, kind);
    return TS_OK;
}
