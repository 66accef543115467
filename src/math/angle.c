/* Angle wrapping/unwrapping, parabola vertex and the recursive sin/cos generator. */
#include <math.h>
#include "topspin/math.h"

double ts_wrap_pi(double a)
{
    double r = fmod(a, TS_TWO_PI); /* (-2pi, 2pi) */
    if (r > TS_PI) {
        r -= TS_TWO_PI;
    } else if (r <= -TS_PI) {
        r += TS_TWO_PI;
    } else {
        /* no other case: nothing to do */
    }
    return r;
}

double ts_wrap_two_pi(double a)
{
    double r = fmod(a, TS_TWO_PI);
    if (r < 0.0) {
        r += TS_TWO_PI;
    }
    if (r >= TS_TWO_PI) { /* -tiny + 2pi rounds to 2pi */
        r = 0.0;
    }
    return r;
}

double ts_unwrap(double a_prev_unwrapped, double a_new)
{
    return a_prev_unwrapped + ts_wrap_pi(a_new - a_prev_unwrapped);
}

ts_status_t ts_parabola_vertex(double x0, double y0, double x1, double y1, double x2, double y2,
                               double *x_v, double *y_v, double *curvature_out)
{
    /* Newton divided differences: p(x) = y0 + d01 (x - x0) + d012 (x - x0)(x - x1). */
    double h01 = x1 - x0, h12 = x2 - x1, h02 = x2 - x0;
    double span = fmax(fabs(h01), fmax(fabs(h12), fabs(h02)));
    if (span == 0.0 || fabs(h01) <= 1e-15 * span || fabs(h12) <= 1e-15 * span ||
        fabs(h02) <= 1e-15 * span) {
        return TS_ERR_SINGULAR;
    }
    double d01 = (y1 - y0) / h01;
    double d12 = (y2 - y1) / h12;
    double d012 = (d12 - d01) / h02;
    double yscale = fmax(fabs(d01), fabs(d12));
    if (!isfinite(d012) || fabs(d012) * span <= 1e-12 * yscale || d012 == 0.0) {
        return TS_ERR_SINGULAR;
    }
    /* p'(x) = d01 + d012 (2x - x0 - x1) = 0 */
    double xv = 0.5 * (x0 + x1) - d01 / (2.0 * d012);
    *x_v = xv;
    *y_v = y0 + d01 * (xv - x0) + d012 * (xv - x0) * (xv - x1);
    if (curvature_out != NULL) {
        *curvature_out = 2.0 * d012;
    }
    return TS_OK;
}

void ts_sincos_gen_init(ts_sincos_gen_t *g, double theta0, double dtheta)
{
    g->s = sin(theta0);
    g->c = cos(theta0);
    g->ds = sin(dtheta);
    g->dc = cos(dtheta);
}

void ts_sincos_gen_next(ts_sincos_gen_t *g)
{
    /* sin(a+d) = s cd + c sd; cos(a+d) = c cd - s sd (angle-addition recursion, INTERBALL eq 16) */
    double s = g->s * g->dc + g->c * g->ds;
    double c = g->c * g->dc - g->s * g->ds;
    /* radius correction 1/r ~ (3 - r^2)/2 keeps s^2 + c^2 = 1 without a sqrt */
    double k = 0.5 * (3.0 - (s * s + c * c));
    g->s = s * k;
    g->c = c * k;
}
