/* ROSAT sensor FDIR (rosat_fdir.h): every detector fires on its fault and stays quiet on a live
 * sensor modelled here (own Gaussian generator: 5 nT noise, 1 nT LSB, a field turning at twice
 * the orbital rate; gyro angle random walk 0.05 arcsec/sqrt(s)), the ROSAT sensor figures of
 * sim/scenarios/rosat-2gyro.ini. */
#include <string.h>
#include "topspin/math.h"
#include "topspin/rosat_fdir.h"
#include "ts_test.h"

static const double D2R = 3.14159265358979323846 / 180.0;
static const ts_time_us_t DT = 100000; /* 10 Hz */

static uint64_t g_rng = 0x9E3779B97F4A7C15u;
static double uniform(void)
{
    g_rng = g_rng * 6364136223846793005u + 1442695040888963407u;
    return ((double)(g_rng >> 11) + 0.5) / 9007199254740992.0;
}
static double gauss(void)
{
    return sqrt(-2.0 * log(uniform())) * cos(2.0 * 3.14159265358979323846 * uniform());
}

static ts_rosat_fdir_config_t cfg(void)
{
    /* the application's defaults (src/app/rosat.c) */
    ts_rosat_fdir_config_t c = {2 * TS_US_PER_S,  10,         65000.0, 10.0, 10000.0, 2000.0,
                                10 * TS_US_PER_S, 0.03 * D2R, 2,       0.5};
    return c;
}

/* The defaults, and s initialised with them. */
static ts_rosat_fdir_config_t fresh(ts_rosat_fdir_state_t *s)
{
    const ts_rosat_fdir_config_t c = cfg();
    CU_ASSERT_EQUAL_FATAL(ts_rosat_fdir_init(s, &c), TS_OK);
    return c;
}

static ts_rosat_fdir_output_t out; /* each step's output (module contract) */

/* A live magnetometer at sample k: |B| = 30000 nT turning at 2 x 1.1e-3 rad/s about (0.3, 0.5,
 * 0.81) plus noise, quantised to 1 nT; ref = the true field. */
static void live_mag(ts_rosat_fdir_mag_input_t *in, long k, double noise_nT)
{
    const double a = 2.2e-3 * 0.1 * (double)k;
    const double b[3] = {30000.0 * cos(a) * 0.8, 30000.0 * sin(a) * 0.8, 30000.0 * 0.6};
    in->valid = true;
    in->ref_valid = true;
    for (int i = 0; i < 3; i++) {
        in->b_ref_nT[i] = b[i];
        in->b_body_nT[i] = round(b[i] + noise_nT * gauss());
    }
}

static void test_config_ranges(void)
{
    ts_rosat_fdir_state_t s;
    ts_rosat_fdir_config_t c = cfg();
    CU_ASSERT_EQUAL(ts_rosat_fdir_init(&s, &c), TS_OK);
    CU_ASSERT_EQUAL(ts_rosat_fdir_init(NULL, &c), TS_ERR_ARG);
    c.frozen_n = 1;
    CU_ASSERT_EQUAL(ts_rosat_fdir_init(&s, &c), TS_ERR_RANGE);
    c = cfg();
    c.clamp_margin_nT = c.mag_range_nT;
    CU_ASSERT_EQUAL(ts_rosat_fdir_init(&s, &c), TS_ERR_RANGE);
    c = cfg();
    c.gyro_tol_radps = NAN;
    CU_ASSERT_EQUAL(ts_rosat_fdir_init(&s, &c), TS_ERR_RANGE);
    c = cfg();
    c.min_perp = 1.5;
    CU_ASSERT_EQUAL(ts_rosat_fdir_init(&s, &c), TS_ERR_RANGE);
}

/* No false alarm: one day of a live sensor at 10 Hz (864,000 samples). */
static void test_mag_quiet_on_a_live_sensor(void)
{
    ts_rosat_fdir_state_t s;
    const ts_rosat_fdir_config_t c = fresh(&s);
    ts_rosat_fdir_mag_input_t in;
    long bad = 0;
    for (long k = 0; k < 864000; k++) {
        live_mag(&in, k, 5.0);
        bad += ts_rosat_fdir_mag(&s, &c, (ts_time_us_t)k * DT, &in) ? 0 : 1;
    }
    CU_ASSERT_EQUAL(bad, 0);
    CU_ASSERT_EQUAL(s.flags, 0u);
    CU_ASSERT_EQUAL(s.clamp_nT, c.mag_range_nT); /* no range learned */
}

static void test_mag_dead(void)
{
    ts_rosat_fdir_state_t s;
    const ts_rosat_fdir_config_t c = fresh(&s);
    ts_rosat_fdir_mag_input_t in;
    live_mag(&in, 0, 5.0);
    CU_ASSERT(ts_rosat_fdir_mag(&s, &c, 0, &in));
    in.valid = false;
    for (ts_time_us_t t = DT; t <= 2 * TS_US_PER_S; t += DT) /* 2 s silent: not yet */
        CU_ASSERT(!ts_rosat_fdir_mag(&s, &c, t, &in));
    CU_ASSERT_EQUAL(s.flags & TS_ROSAT_FDIR_MAG_DEAD, 0u);
    CU_ASSERT(!ts_rosat_fdir_mag(&s, &c, 2 * TS_US_PER_S + DT, &in));
    CU_ASSERT_EQUAL(s.flags & TS_ROSAT_FDIR_MAG_DEAD, TS_ROSAT_FDIR_MAG_DEAD);
    CU_ASSERT_EQUAL(s.events[0], 1u);
    CU_ASSERT(!ts_rosat_fdir_mag(&s, &c, 3 * TS_US_PER_S, &in));
    CU_ASSERT_EQUAL(s.events[0], 1u); /* one event per rising edge */
    live_mag(&in, 40, 5.0);
    CU_ASSERT(ts_rosat_fdir_mag(&s, &c, 4 * TS_US_PER_S, &in)); /* back: cleared */
    CU_ASSERT_EQUAL(s.flags & TS_ROSAT_FDIR_MAG_DEAD, 0u);
}

static void test_mag_stuck(void)
{
    ts_rosat_fdir_state_t s;
    const ts_rosat_fdir_config_t c = fresh(&s);
    ts_rosat_fdir_mag_input_t in;
    long k = 0;
    for (; k < 100; k++) {
        live_mag(&in, k, 5.0);
        CU_ASSERT(ts_rosat_fdir_mag(&s, &c, k * DT, &in));
    }
    /* the sensor repeats its last sample: the 10th identical one is refused, and all after it */
    for (int n = 2; n <= 30; n++, k++) {
        bool ok = ts_rosat_fdir_mag(&s, &c, k * DT, &in);
        CU_ASSERT_EQUAL(ok, n < 10);
    }
    CU_ASSERT_EQUAL(s.flags & TS_ROSAT_FDIR_MAG_STUCK, TS_ROSAT_FDIR_MAG_STUCK);
    CU_ASSERT_EQUAL(s.clamp_nT, c.mag_range_nT); /* a stuck sensor teaches no range */
}

static void test_mag_clamp_configured_and_learned(void)
{
    ts_rosat_fdir_state_t s;
    const ts_rosat_fdir_config_t c = fresh(&s);
    ts_rosat_fdir_mag_input_t in;
    live_mag(&in, 0, 5.0);
    in.ref_valid = false;
    in.b_body_nT[2] = -65000.0; /* at the configured range */
    CU_ASSERT(!ts_rosat_fdir_mag(&s, &c, 0, &in));
    CU_ASSERT_EQUAL(s.flags & TS_ROSAT_FDIR_MAG_CLAMP, TS_ROSAT_FDIR_MAG_CLAMP);
    /* a range switch stuck low (30,000 nT): x clamped while y and z live */
    long k = 1;
    int accepted_clamped = 0;
    for (; k < 200; k++) {
        live_mag(&in, k, 5.0);
        in.ref_valid = false;
        in.b_body_nT[0] = 30000.0;
        accepted_clamped += ts_rosat_fdir_mag(&s, &c, k * DT, &in) ? 1 : 0;
    }
    CU_ASSERT_EQUAL(s.clamp_nT, 30000.0);
    CU_ASSERT(accepted_clamped <= 9); /* only before the range was learned */
    live_mag(&in, k, 5.0);
    in.ref_valid = false;
    in.b_body_nT[0] = 29000.0; /* below the learned range: a measurement */
    CU_ASSERT(ts_rosat_fdir_mag(&s, &c, k * DT, &in));
    in.b_body_nT[1] = -30000.0; /* first sample of a new episode on another axis: refused */
    CU_ASSERT(!ts_rosat_fdir_mag(&s, &c, (k + 1) * DT, &in));
}

static void test_mag_norm(void)
{
    ts_rosat_fdir_state_t s;
    const ts_rosat_fdir_config_t c = fresh(&s);
    ts_rosat_fdir_mag_input_t in;
    live_mag(&in, 0, 0.0);
    ts_v3_scale(in.b_body_nT, 31900.0 / 30000.0, in.b_body_nT); /* 1900 nT long: kept */
    CU_ASSERT(ts_rosat_fdir_mag(&s, &c, 0, &in));
    live_mag(&in, 1, 0.0);
    ts_v3_scale(in.b_body_nT, 32100.0 / 30000.0, in.b_body_nT); /* 2100 nT: refused */
    CU_ASSERT(!ts_rosat_fdir_mag(&s, &c, DT, &in));
    CU_ASSERT_EQUAL(s.flags & TS_ROSAT_FDIR_MAG_NORM, TS_ROSAT_FDIR_MAG_NORM);
    in.ref_valid = false; /* coils on: the norm is not judged, the flag is kept */
    CU_ASSERT(ts_rosat_fdir_mag(&s, &c, 2 * DT, &in));
    CU_ASSERT_EQUAL(s.flags & TS_ROSAT_FDIR_MAG_NORM, TS_ROSAT_FDIR_MAG_NORM);
}

static void test_sun_dead(void)
{
    ts_rosat_fdir_state_t s;
    const ts_rosat_fdir_config_t c = fresh(&s);
    ts_rosat_fdir_input_t in;
    memset(&in, 0, sizeof in);
    ts_time_us_t t = 0;
    for (; t < 2000 * TS_US_PER_S; t += DT) { /* eclipse, then sunlight with a 5 Hz sensor */
        in.sun_expected = t >= 1000 * TS_US_PER_S;
        in.sun_sample = in.sun_expected && (t / DT) % 2 == 0;
        CU_ASSERT_EQUAL(ts_rosat_fdir_step(&s, &c, t, &in, &out), TS_OK);
    }
    CU_ASSERT_EQUAL(s.flags, 0u);
    /* eclipse exit with a dead sensor: flagged 10 s after the sun should have come */
    in.sun_sample = false;
    in.sun_expected = false;
    for (; t < 3000 * TS_US_PER_S; t += DT)
        CU_ASSERT_EQUAL(ts_rosat_fdir_step(&s, &c, t, &in, &out), TS_OK);
    CU_ASSERT_EQUAL(s.flags, 0u); /* silence in eclipse is no fault */
    in.sun_expected = true;
    const ts_time_us_t exit_us = t;
    for (; t <= exit_us + 10 * TS_US_PER_S; t += DT)
        CU_ASSERT_EQUAL(ts_rosat_fdir_step(&s, &c, t, &in, &out), TS_OK);
    CU_ASSERT_EQUAL(s.flags & TS_ROSAT_FDIR_SUN_DEAD, 0u);
    CU_ASSERT_EQUAL(ts_rosat_fdir_step(&s, &c, t + DT, &in, &out), TS_OK);
    CU_ASSERT_EQUAL(s.flags & TS_ROSAT_FDIR_SUN_DEAD, TS_ROSAT_FDIR_SUN_DEAD);
    CU_ASSERT_EQUAL(out.flags & TS_ROSAT_FDIR_SUN_DEAD, TS_ROSAT_FDIR_SUN_DEAD); /* reported */
    CU_ASSERT_EQUAL(ts_rosat_fdir_step(&s, &c, t + DT, &in, NULL), TS_ERR_ARG);
    in.sun_sample = true;
    CU_ASSERT_EQUAL(ts_rosat_fdir_step(&s, &c, t + 2 * DT, &in, &out), TS_OK);
    CU_ASSERT_EQUAL(s.flags & TS_ROSAT_FDIR_SUN_DEAD, 0u);
}

/* Gyro input of one frame: body rate w, x gyro and the skewed s gyro with ARW noise plus offset
 * off[i]; a magnetometer rate (exact w_perp) every 100 frames (10 s) along b. */
static void gyro_frame(ts_rosat_fdir_input_t *in, const double w[3], const double b[3],
                       const double off[2], long k)
{
    const double s3 = 1.0 / sqrt(3.0);
    memset(in, 0, sizeof *in);
    in->n_gyro = 2;
    in->gyro_used_mask = 3;
    ts_v3_set(in->gyro_axis_body[0], 1, 0, 0);
    ts_v3_set(in->gyro_axis_body[1], s3, s3, s3);
    for (int i = 0; i < 2; i++) {
        in->gyro_valid[i] = true;
        in->gyro_rate_radps[i] =
            ts_v3_dot(in->gyro_axis_body[i], w) + off[i] + 7.7e-7 * gauss(); /* ARW/sqrt(dt) */
        in->gyro_raw_radps[i] = in->gyro_rate_radps[i];
    }
    ts_v3_copy(in->w_body_radps, w);
    in->mag_sampled = in->mag_new_rate = k % 100 == 0;
    ts_v3_unit(in->b_unit_body, b);
    ts_v3_axpy(in->w_perp_body_radps, -ts_v3_dot(in->b_unit_body, w), in->b_unit_body, w);
}

static uint8_t run_gyros(const double b[3], double off_x, long frames, uint8_t sun_dead)
{
    ts_rosat_fdir_state_t s;
    const ts_rosat_fdir_config_t c = fresh(&s);
    s.flags = sun_dead;
    const double w[3] = {2e-4, -1e-4, 5e-5}, off[2] = {off_x, 0.0};
    ts_rosat_fdir_input_t in;
    for (long k = 1; k <= frames; k++) {
        gyro_frame(&in, w, b, off, k);
        CU_ASSERT_EQUAL(ts_rosat_fdir_step(&s, &c, k * DT, &in, &out), TS_OK);
    }
    return s.gyro_failed_mask;
}

static void test_gyro_consistency(void)
{
    const double b_y[3] = {0.1, 1.0, -0.3}, b_x[3] = {1.0, 0.05, 0.0};
    CU_ASSERT_EQUAL(run_gyros(b_y, 0.0, 100000, 0), 0u);         /* live: quiet */
    CU_ASSERT_EQUAL(run_gyros(b_y, 0.025 * D2R, 100000, 0), 0u); /* below 0.03 deg/s */
    CU_ASSERT_EQUAL(run_gyros(b_y, 0.05 * D2R, 150, 0), 0u);     /* one check only */
    CU_ASSERT_EQUAL(run_gyros(b_y, 0.05 * D2R, 250, 0), 1u);     /* two: excluded */
    CU_ASSERT_EQUAL(run_gyros(b_x, 0.05 * D2R, 1000, 0), 0u);    /* B along x: blind */
    CU_ASSERT_EQUAL(run_gyros(b_y, 0.05 * D2R, 1000, TS_ROSAT_FDIR_SUN_DEAD), 0u); /* suspended */
}

static void test_gyro_frozen(void)
{
    ts_rosat_fdir_state_t s;
    const ts_rosat_fdir_config_t c = fresh(&s);
    const double w[3] = {0, 0, 0}, b[3] = {0, 1, 0}, off[2] = {0, 0};
    ts_rosat_fdir_input_t in;
    long k = 1;
    for (; k < 1000; k++) { /* at rest: the ARW alone keeps a live reading moving */
        gyro_frame(&in, w, b, off, k);
        CU_ASSERT_EQUAL(ts_rosat_fdir_step(&s, &c, k * DT, &in, &out), TS_OK);
    }
    CU_ASSERT_EQUAL(s.gyro_failed_mask, 0u);
    const double stuck = in.gyro_raw_radps[1];
    for (int n = 2; n <= 10; n++, k++) {
        gyro_frame(&in, w, b, off, k);
        in.gyro_raw_radps[1] = in.gyro_rate_radps[1] = stuck;
        CU_ASSERT_EQUAL(ts_rosat_fdir_step(&s, &c, k * DT, &in, &out), TS_OK);
        CU_ASSERT_EQUAL(s.gyro_failed_mask, n < 10 ? 0u : 2u);
    }
    CU_ASSERT_EQUAL(s.flags & TS_ROSAT_FDIR_GYRO_FAIL, TS_ROSAT_FDIR_GYRO_FAIL);
    ts_rosat_fdir_clear_gyros(&s); /* ground re-enables */
    CU_ASSERT_EQUAL(s.gyro_failed_mask, 0u);
    in.gyro_valid[0] = false;
    CU_ASSERT_EQUAL(ts_rosat_fdir_step(&s, &c, k * DT, &in, &out), TS_OK);
    CU_ASSERT_EQUAL(s.flags & TS_ROSAT_FDIR_GYRO_LOST, TS_ROSAT_FDIR_GYRO_LOST);
}

int main(void)
{
    static const ts_test_case_t cases[] = {
        {"configuration ranges", test_config_ranges},
        {"magnetometer: quiet on one day of a live sensor", test_mag_quiet_on_a_live_sensor},
        {"magnetometer dead", test_mag_dead},
        {"magnetometer stuck", test_mag_stuck},
        {"magnetometer clamped: configured and learned range",
         test_mag_clamp_configured_and_learned},
        {"magnetometer norm off the model", test_mag_norm},
        {"sun sensor dead in predicted sunlight", test_sun_dead},
        {"gyro consistency with the magnetometer rate (F1)", test_gyro_consistency},
        {"gyro frozen output", test_gyro_frozen},
    };
    return TS_RUN_SUITE("rosat_fdir", cases);
}
