/* INTERBALL two-axis sun sensor: raw codes K1, K2 to the unit Sun vector (paper, "Input of
 * measured parameters"; the sensor axes are turned 45 deg about X, digest s1(g)). */
#include <math.h>
#include "tos_int.h"

void ts_tos_sun_decode(uint16_t k1, uint16_t k2, double lsb_arcmin, double theta_arcmin,
                       double psi_arcmin, double s_body[3])
{
    const double arcmin = TS_DEG2RAD / 60.0;
    double d1 = (lsb_arcmin * ((double)k1 + 0.5 * (double)k2) + theta_arcmin) * arcmin;
    double d2 = (lsb_arcmin * (double)k2 + psi_arcmin) * arcmin;
    double h = sqrt(0.5);
    double s1, c1, s2, c2;
    /* the estimator's own sin/cos: libm's round differently on host and target (PIL == SIL) */
    ts_tos_dsincos(d1, &s1, &c1);
    ts_tos_dsincos(d2, &s2, &c2);
    s_body[0] = c1 * c2;
    s_body[1] = h * (-s2 + s1 * c2);
    s_body[2] = h * (-s2 - s1 * c2);
}
