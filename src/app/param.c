/* Checked conversions of application parameters (app_param.h). */
#include <math.h>
#include <string.h>
#include "topspin/app_param.h"

bool ts_app_param_int(double v, int64_t lo, int64_t hi, int64_t *out)
{
    /* the comparisons are done in double: lo and hi are exact when |lo|, |hi| <= 2^53 */
    if (!out || !isfinite(v) || v != floor(v) || v < (double)lo || v > (double)hi) {
        return false;
    }
    *out = (int64_t)v;
    return true;
}

bool ts_app_param_u8(double v, uint8_t lo, uint8_t hi, uint8_t *out)
{
    int64_t i;
    if (!out || !ts_app_param_int(v, lo, hi, &i)) {
        return false;
    }
    *out = (uint8_t)i;
    return true;
}

bool ts_app_param_us(double v, double lo_s, double hi_s, ts_time_us_t *out)
{
    const double max_s = 9.2e12; /* 9.2e18 us < 2^63 */
    if (!out || !isfinite(v) || !(lo_s >= -max_s) || !(hi_s <= max_s) || v < lo_s || v > hi_s) {
        return false;
    }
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

/* Issue 20: the application parameter keys that got their module prefix (tools/rename_keys_20.sed);
 * the old key is the part after the first '.'. */
static const char *const RENAMED[] = {
    "rosat.q0_w",
    "rosat.q0_x",
    "rosat.q0_y",
    "rosat.q0_z",
    "rosat.qt_w",
    "rosat.qt_x",
    "rosat.qt_y",
    "rosat.qt_z",
    "rosat.mode",
    "rosat.gyro_mask",
    "rosat.mag_period_s",
    "rosat.unload_period_s",
    "rosat.blank_s",
    "rosat.settle_s",
    "rosat.update_limit_deg",
    "rosat.unobs_angle_deg",
    "rosat.euler_coil_torque",
    "rosat.unload_inhibit_shadow",
    "rosat.kp",
    "rosat.kd",
    "rosat.unload_gain",
    "rosat.coil_max_Am2",
    "rosat.h_bias_Nms",
    "rosat.wheel_inertia_kgm2",
    "rosat.Jxx",
    "rosat.Jyy",
    "rosat.Jzz",
    "refs.field_degree",
    "ggacs.alt_km",
    "ggacs.inc_deg",
    "ggacs.raan_deg",
    "ggacs.u0_deg",
    "ggacs.use_ref",
    "ggacs.spring_sign",
    "ggacs.uncage_delay_s",
    "ggacs.mag_hold_s",
    "ggacs.mag_timeout_s",
    "ggacs.pole_cone_deg",
    "ggacs.pole_timeout_s",
    "ggacs.gg_window_s",
    "ggacs.gg_capture_deg",
    "ggacs.gg_timeout_s",
};

const char *ts_app_param_renamed(const char *key)
{
    if (key == NULL) {
        return NULL;
    }
    for (size_t i = 0; i < sizeof RENAMED / sizeof RENAMED[0]; i++) {
        const char *dot = strchr(RENAMED[i], '.');
        if (dot != NULL && strcmp(dot + 1, key) == 0) {
            return RENAMED[i];
        }
    }
    return NULL;
}
