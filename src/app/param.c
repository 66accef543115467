/* Checked conversions of application parameters (app_param.h). */
#include <math.h>
#include "topspin/app_param.h"

bool ts_app_param_int(double v, int64_t lo, int64_t hi, int64_t *out)
{
    /* the comparisons are done in double: lo and hi are exact when |lo|, |hi| <= 2^53 */
    if (!out || !isfinite(v) || v != floor(v) || v < (double)lo || v > (double)hi)
        return false;
    *out = (int64_t)v;
    return true;
}

bool ts_app_param_u8(double v, uint8_t lo, uint8_t hi, uint8_t *out)
{
    int64_t i;
    if (!out || !ts_app_param_int(v, lo, hi, &i))
        return false;
    *out = (uint8_t)i;
    return true;
}

bool ts_app_param_us(double v, double lo_s, double hi_s, ts_time_us_t *out)
{
    const double max_s = 9.2e12; /* 9.2e18 us < 2^63 */
    if (!out || !isfinite(v) || !(lo_s >= -max_s) || !(hi_s <= max_s) || v < lo_s || v > hi_s)
        return false;
    *out = (ts_time_us_t)llround(v * 1e6);
    return true;
}

/* Move params[i] to the end (or back from it) keeping the order of the others. */
static void rotate_to_end(ts_app_param_t *params, size_t n, size_t i)
{
    const ts_app_param_t p = params[i];
    for (size_t k = i; k + 1u < n; k++) {
        params[k] = params[k + 1u];
    }
    params[n - 1u] = p;
}

static void rotate_back(ts_app_param_t *params, size_t n, size_t i)
{
    const ts_app_param_t p = params[n - 1u];
    for (size_t k = n - 1u; k > i; k--) {
        params[k] = params[k - 1u];
    }
    params[i] = p;
}

size_t ts_app_param_refused(const ts_app_ops_t *app, void *mem, ts_time_us_t t0_us,
                            ts_app_param_t *params, size_t n)
{
    if (app == NULL || app->init == NULL || mem == NULL || params == NULL || n == 0u ||
        app->init(mem, t0_us, NULL, 0) != TS_OK || app->init(mem, t0_us, params, n) == TS_OK) {
        return n;
    }
    /* the one parameter without which the rest is accepted */
    for (size_t i = 0; i < n; i++) {
        rotate_to_end(params, n, i);
        const ts_status_t st = app->init(mem, t0_us, params, n - 1u);
        rotate_back(params, n, i);
        if (st == TS_OK) {
            return i;
        }
    }
    /* more than one is refused: the first at which the list, read in order, is refused */
    for (size_t k = 1; k <= n; k++) {
        if (app->init(mem, t0_us, params, k) != TS_OK) {
            return k - 1u;
        }
    }
    return n;
}
