/* Spin-rate estimators: gated pulse train (Lopes eq 2), SCD1 toggle bit (eqs 1-2) with gaps,
 * spikes and spurious toggles, and the magnetometer gyro with aliasing detection (PROBLEM 9). */
#include <stdlib.h>
#include "topspin/math.h"
#include "topspin/spincoil.h"
#include "ts_test.h"

static const double RPM = TS_TWO_PI / 60.0;
#define S(x) ((ts_time_us_t)((x)*1e6))

static ts_spincoil_pulse_config_t meridian_cfg(void)
{
    /* gates for 10..60 rpm: 1 .. 6 s per revolution; adaptive +/- 20 % */
    ts_spincoil_pulse_config_t c = {1.0, S(1.0), S(6.0), 0.2, 8, 2, 3, S(20)};
    return c;
}

static ts_spincoil_pulse_output_t feed(ts_spincoil_pulse_state_t *s,
                                       const ts_spincoil_pulse_config_t *c, double t_s)
{
    ts_spincoil_pulse_input_t in = {true, S(t_s)};
    ts_spincoil_pulse_output_t out;
    (void)ts_spincoil_pulse_step(s, c, S(t_s), &in, &out);
    return out;
}

static void test_meridian_exact(void)
{
    ts_spincoil_pulse_config_t c = meridian_cfg();
    ts_spincoil_pulse_state_t s;
    CU_ASSERT_EQUAL_FATAL(ts_spincoil_pulse_init(&s, &c), TS_OK);
    ts_spincoil_pulse_output_t o = feed(&s, &c, 10.0);
    CU_ASSERT(!o.valid);
    CU_ASSERT_EQUAL(o.last_event, TS_SPINCOIL_EVENT_FIRST);
    o = feed(&s, &c, 12.0);
    CU_ASSERT(!o.valid); /* min_intervals = 2 */
    for (int k = 2; k < 20; k++)
        o = feed(&s, &c, 10.0 + 2.0 * k);
    CU_ASSERT(o.valid);
    TS_ASSERT_NEAR(o.rate_radps / RPM, 30.0, 1e-9); /* 2 s per revolution */
    CU_ASSERT_EQUAL(o.n_intervals, 8);
    /* time does not advance: refused, state unchanged */
    ts_spincoil_pulse_input_t back = {true, S(20.0)};
    CU_ASSERT_EQUAL(ts_spincoil_pulse_step(&s, &c, S(48.1), &back, &o), TS_ERR_INVALID_INPUT);
    CU_ASSERT(o.valid);
    TS_ASSERT_NEAR(o.rate_radps / RPM, 30.0, 1e-9);
    /* timeout: no crossing for 20 s */
    ts_spincoil_pulse_input_t none = {false, 0};
    CU_ASSERT_EQUAL(ts_spincoil_pulse_step(&s, &c, S(48.0 + 20.5), &none, &o), TS_OK);
    CU_ASSERT(!o.valid);
    TS_ASSERT_NEAR(o.rate_radps / RPM, 30.0, 1e-9); /* last value held, flagged invalid */
    ts_spincoil_pulse_config_t bad = c;
    bad.min_intervals = 9;
    CU_ASSERT_EQUAL(ts_spincoil_pulse_init(&s, &bad), TS_ERR_ARG);
}

static void test_meridian_spikes_gaps(void)
{
    ts_spincoil_pulse_config_t c = meridian_cfg();
    ts_spincoil_pulse_state_t s;
    (void)ts_spincoil_pulse_init(&s, &c);
    ts_spincoil_pulse_output_t o;
    double t = 0.0, period = 60.0 / 29.0; /* 29 rpm */
    for (int k = 0; k < 12; k++, t += period)
        o = feed(&s, &c, t);
    /* a spurious crossing 0.3 s after a real one: early, rejected */
    o = feed(&s, &c, t - period + 0.3);
    CU_ASSERT_EQUAL(o.last_event, TS_SPINCOIL_EVENT_EARLY);
    /* a jittered crossing (+0.15 s) and the next on time: both accepted, the sum telescopes */
    o = feed(&s, &c, t + 0.15);
    CU_ASSERT_EQUAL(o.last_event, TS_SPINCOIL_EVENT_ACCEPTED);
    t += period;
    for (int k = 0; k < 4; k++, t += period)
        o = feed(&s, &c, t);
    TS_ASSERT_NEAR(o.rate_radps / RPM, 29.0, 1e-6); /* both jittered intervals in the window */
    for (int k = 0; k < 8; k++, t += period)
        o = feed(&s, &c, t);
    TS_ASSERT_NEAR(o.rate_radps / RPM, 29.0, 1e-6); /* both out of the window */
    /* a gap of five missed crossings: late, new segment, no bias */
    t += 5 * period;
    o = feed(&s, &c, t);
    CU_ASSERT_EQUAL(o.last_event, TS_SPINCOIL_EVENT_LATE);
    t += period;
    o = feed(&s, &c, t);
    CU_ASSERT_EQUAL(o.last_event, TS_SPINCOIL_EVENT_ACCEPTED);
    TS_ASSERT_NEAR(o.rate_radps / RPM, 29.0, 1e-5);
    CU_ASSERT_EQUAL(s.rejected_early, 1);
    CU_ASSERT_EQUAL(s.restarted_late, 1);
}

static void test_reinit_after_rate_step(void)
{
    ts_spincoil_pulse_config_t c = meridian_cfg();
    ts_spincoil_pulse_state_t s;
    (void)ts_spincoil_pulse_init(&s, &c);
    ts_spincoil_pulse_output_t o;
    double t = 0.0;
    for (int k = 0; k < 10; k++, t += 2.0)
        o = feed(&s, &c, t); /* 30 rpm */
    /* the spin jumps to 40 rpm (1.5 s): outside the adapted +/-20 % gate, three rejects in a
     * row re-initialise, then the window rebuilds at the new rate */
    int reinit_seen = 0;
    for (int k = 0; k < 20; k++, t += 1.5) {
        o = feed(&s, &c, t);
        reinit_seen += o.last_event == TS_SPINCOIL_EVENT_REINIT;
    }
    CU_ASSERT(reinit_seen >= 1);
    CU_ASSERT(o.valid);
    TS_ASSERT_NEAR(o.rate_radps / RPM, 40.0, 1e-6);
    /* after a re-initialisation the fixed gates let a double interval (a missed crossing) in:
     * the window is not reported until it has left */
    (void)ts_spincoil_pulse_init(&s, &c);
    t = 0.0;
    const double step[] = {2, 4, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2};
    for (size_t k = 0; k < sizeof step / sizeof step[0]; k++, t += step[k - 1]) {
        o = feed(&s, &c, t);
        if (o.valid)
            TS_ASSERT_NEAR(o.rate_radps / RPM, 30.0, 1e-6);
    }
    CU_ASSERT(o.valid); /* rebuilt from consistent intervals */
}

/* The SCD1 extra bit at 2 Hz telemetry sampling: bit level = floor(revolutions / 16) mod 2. */
static double run_toggle(double rpm, double pass_s, double glitch_every_s, bool gated, int *n_valid)
{
    /* gated: the paper's robust version (eq 2); ungated: gates wide open (plain eq 1) */
    ts_spincoil_toggle_config_t c = {
        {16.0, S(5.0), S(200.0), gated ? 0.15 : 0.0, 16, 2, 4, S(400)}};
    if (!gated)
        c.pulse.dt_min_us = 1;
    ts_spincoil_toggle_state_t s;
    CU_ASSERT_EQUAL_FATAL(ts_spincoil_toggle_init(&s, &c), TS_OK);
    ts_spincoil_toggle_output_t o = {0};
    double phase0 = 0.37; /* revolutions at t = 0 */
    *n_valid = 0;
    int n = (int)(pass_s * 2.0);
    for (int i = 0; i < n; i++) {
        double t = 0.5 * i;
        double rev = phase0 + rpm / 60.0 * t;
        uint8_t bit = (uint8_t)((long)floor(rev / 16.0) & 1);
        if (glitch_every_s > 0 && fmod(t, glitch_every_s) < 0.25 && t > 1)
            bit ^= 1; /* single-sample TM noise */
        ts_spincoil_toggle_input_t in = {true, bit, S(t)};
        (void)ts_spincoil_toggle_step(&s, &c, S(t), &in, &o);
        *n_valid += o.valid;
    }
    return o.valid ? o.rate_radps / RPM : NAN;
}

static void test_toggle_bit_discretisation(void)
{
    int nv;
    /* Lopes: discretisation error < 0.4 rpm at 120 rpm and 2 Hz for passes longer than 5 min
     * (+/- 0.5 s on each end over the pass) */
    double w = run_toggle(120.0, 330.0, 0, true, &nv);
    CU_ASSERT(nv > 0);
    CU_ASSERT(fabs(w - 120.0) < 0.4);
    /* 30 rpm (SCD2): 32 s per toggle; 16 intervals = 512 s, worst error 1 s / 512 s * 30 rpm */
    w = run_toggle(30.0, 900.0, 0, true, &nv);
    CU_ASSERT(fabs(w - 30.0) <= 0.06);
}

static void test_toggle_bit_spurious(void)
{
    int nv;
    /* TM noise flips the bit for one sample every 47 s: the plain eq 1 (no gate) is wrong by
     * far more than the paper's "5 rpm" oscillation; the gated eq 2 is not affected */
    double plain = run_toggle(120.0, 600.0, 47.0, false, &nv);
    double gated = run_toggle(120.0, 600.0, 47.0, true, &nv);
    CU_ASSERT(!(fabs(plain - 120.0) < 5.0));
    CU_ASSERT(fabs(gated - 120.0) < 0.4);
}

/* Magnetometer samples of a body spinning at w about +z: the spin-plane field rotates at -w. */
typedef struct {
    double rpm, b_perp_nT, b_z_nT, bias_x_nT, bias_y_nT, noise_nT;
    double fade_period_s; /* 0, or the spin-plane field fades through zero with this period */
} mag_case_t;

static double gauss(void)
{
    double u1 = (rand() + 1.0) / (RAND_MAX + 2.0), u2 = (rand() + 1.0) / (RAND_MAX + 2.0);
    return sqrt(-2 * log(u1)) * cos(TS_TWO_PI * u2);
}

static ts_spincoil_maggyro_config_t gyro_cfg(double rate_hz)
{
    ts_time_us_t dt = (ts_time_us_t)llround(1e6 / rate_hz);
    /* apparent rates above 1 rpm: intervals up to 60 s */
    ts_spincoil_maggyro_config_t c = {
        dt, 3 * dt, 3000.0, 0.0,  0.35, 0.05, true,   0,
        1,  48,     0.4,    0.15, 0.01, 0.2,  3.6e-5, 0.2 * RPM,
    };
    return c;
}

/* Run the gyro for duration_s; returns the last output, counts valid outputs and their worst
 * error against the true rate. */
static ts_spincoil_maggyro_output_t run_gyro(const mag_case_t *m, double rate_hz, double duration_s,
                                             double ref_err, int *n_valid, double *worst_err_rpm)
{
    ts_spincoil_maggyro_config_t c = gyro_cfg(rate_hz);
    ts_spincoil_maggyro_state_t s;
    CU_ASSERT_FATAL(ts_spincoil_maggyro_init(&s, &c) == TS_OK);
    ts_spincoil_maggyro_output_t o = {0};
    *n_valid = 0;
    *worst_err_rpm = 0;
    double w = m->rpm * RPM, orbit = TS_TWO_PI / 6000.0;
    int n = (int)(duration_s * rate_hz);
    for (int i = 0; i < n; i++) {
        double t = i / rate_hz;
        /* the inertial field direction itself turns slowly with the orbit */
        double ang = -w * t + 0.3 + 0.5 * sin(orbit * t);
        double amp = m->b_perp_nT;
        if (m->fade_period_s > 0)
            amp *= fabs(cos(TS_PI * t / m->fade_period_s));
        ts_spincoil_maggyro_input_t in = {true, S(t), {0}, true, w * (1.0 + ref_err)};
        in.b_body_nT[0] = amp * cos(ang) + m->bias_x_nT + m->noise_nT * gauss();
        in.b_body_nT[1] = amp * sin(ang) + m->bias_y_nT + m->noise_nT * gauss();
        in.b_body_nT[2] = m->b_z_nT;
        (void)ts_spincoil_maggyro_step(&s, &c, S(t), &in, &o);
        if (o.valid) {
            (*n_valid)++;
            double e = fabs(o.rate_radps - w) / RPM;
            *worst_err_rpm = e > *worst_err_rpm ? e : *worst_err_rpm;
        }
    }
    return o;
}

static void test_maggyro_30rpm(void)
{
    srand(3);
    /* SCD1 biases (Lopes: x -16 mG, y +55 mG, sigma 0.5 mG) at 30 rpm, sampled at 2 and 10 Hz */
    mag_case_t m = {30.0, 25000, 15000, -1600, 5500, 50, 0};
    int nv;
    double worst;
    ts_spincoil_maggyro_output_t o = run_gyro(&m, 10.0, 300.0, 0.03, &nv, &worst);
    CU_ASSERT(o.valid);
    CU_ASSERT(nv > 2000);
    CU_ASSERT(worst <= 0.1);
    o = run_gyro(&m, 2.0, 300.0, 0.03, &nv, &worst);
    CU_ASSERT(o.valid);
    CU_ASSERT(nv > 400);
    CU_ASSERT(worst <= 0.1);
}

static void test_maggyro_field_fades(void)
{
    /* the spin-plane field fades through zero every 300 s (spin axis passing the field
     * direction): crossings are missed near the zero, the reference-narrowed gates keep the
     * resulting double intervals out of the window */
    srand(4);
    mag_case_t m = {30.0, 25000, 15000, 0, 0, 50, 300.0};
    int nv;
    double worst;
    (void)run_gyro(&m, 10.0, 1800.0, 0.003, &nv, &worst);
    CU_ASSERT(nv > 5000);
    CU_ASSERT(worst <= 0.1);
}

static void test_maggyro_aliasing_sweep(void)
{
    /* SCD1 at 2 Hz: 120 rpm is exactly the sampling rate (PROBLEM 9), 60 rpm is Nyquist.
     * Sweep 20..130 rpm: never a rate inside the alias bands, correct rates outside. */
    srand(5);
    const double margin_rpm = 0.35 / (TS_TWO_PI * 0.5) * 60.0; /* 0.35 rad per 0.5 s sample */
    int bands_hit = 0;
    for (double rpm = 20.0; rpm <= 130.0; rpm += 1.3) {
        mag_case_t m = {rpm, 25000, 15000, -1600, 5500, 50, 0};
        int nv;
        double worst;
        ts_spincoil_maggyro_output_t o = run_gyro(&m, 2.0, 200.0, 0.01, &nv, &worst);
        double d60 = fabs(rpm - 60.0), d120 = fabs(rpm - 120.0);
        /* the reference is 1 % high: use it to decide the band, as the gyro does */
        double ref = rpm * 1.01;
        bool in_band = fabs(ref - 60) < margin_rpm || fabs(ref - 120) < margin_rpm;
        if (in_band) {
            bands_hit++;
            CU_ASSERT_EQUAL(nv, 0);
            CU_ASSERT(o.aliasing);
        } else if (d60 > 2 * margin_rpm && d120 > 2 * margin_rpm) {
            if (nv == 0)
                fprintf(stderr, "  %.1f rpm: no rate, reason %u\n", rpm, o.reason);
            CU_ASSERT(nv > 0);
            /* 0.1 rpm holds near 30 rpm (test above); with the SCD1 axis biases uncorrected
             * and up to 2.8 rad per sample the interpolation error reaches 0.25 rpm here
             * (docs/spincoil.md s2) */
            double bound = fabs(rpm - 30.0) < 5.0 ? 0.1 : 0.3;
            if (worst > bound)
                fprintf(stderr, "  %.1f rpm: worst %.3f rpm\n", rpm, worst);
            CU_ASSERT(worst <= bound);
        }
    }
    CU_ASSERT(bands_hit >= 4);
    /* SCD1 orbit 2: 119.2 rpm at 2 Hz is flagged */
    CU_ASSERT(ts_spincoil_alias_risk(119.2 * RPM, S(0.5), 0.35));
    CU_ASSERT(!ts_spincoil_alias_risk(100.0 * RPM, S(0.5), 0.35));
    /* unfolding: 100 rpm at 2 Hz appears as 20 rpm */
    TS_ASSERT_NEAR(ts_spincoil_unfold_rate(20 * RPM, 101 * RPM, S(0.5)) / RPM, 100.0, 1e-9);
    TS_ASSERT_NEAR(ts_spincoil_unfold_rate(20 * RPM, 139 * RPM, S(0.5)) / RPM, 140.0, 1e-9);
}

/* ---- issue 19: crossing sequences built directly (ts_spincoil_maggyro_cross_step) ----
 * A spinner at rpm about +z: the spin-plane field turns at -w, so its angle passes the quarter
 * angles 3, 2, 1, 0, 3, ... (dir -1), one every quarter of a period. keep(j) says whether the
 * j-th crossing (at t0 + j quarter periods, j0 <= j < j0 + n) is seen; the others are missed with
 * the field above b_min (no break). Every output must be the true rate or "no rate". Returns the
 * number of valid outputs. */
typedef bool (*keep_fn)(long j);

static int run_crossings(ts_spincoil_maggyro_state_t *s, const ts_spincoil_maggyro_config_t *c,
                         double rpm, double t0_s, long j0, long n_cross, keep_fn keep, bool ref,
                         double true_rpm, ts_spincoil_maggyro_output_t *last)
{
    const double quarter_s = 60.0 / rpm / 4.0;
    int n_valid = 0;
    for (long j = j0; j < j0 + n_cross; j++) {
        ts_spincoil_maggyro_cross_input_t in = {true, TS_SPINCOIL_MAG_OK, -1, 0, {0, 0}, {0, 0},
                                                ref,  true_rpm * RPM};
        if (!keep || keep(j)) {
            in.n = 1;
            in.t_cross_us[0] = S(t0_s + (double)j * quarter_s);
            in.angle_quarter[0] = (uint8_t)((4 - (j % 4)) % 4);
        }
        CU_ASSERT_EQUAL(
            ts_spincoil_maggyro_cross_step(s, c, S(t0_s + (double)j * quarter_s), &in, last),
            TS_OK);
        if (last->valid) {
            n_valid++;
            TS_ASSERT_NEAR(last->rate_radps / RPM, true_rpm, 1e-3);
        } else {
            CU_ASSERT_EQUAL(last->rate_radps, 0.0); /* "no rate", never an old or guessed one */
            CU_ASSERT(last->reason != TS_SPINCOIL_MAG_OK);
        }
    }
    return n_valid;
}

static ts_spincoil_maggyro_config_t eclipse_cfg(void)
{
    ts_spincoil_maggyro_config_t c = gyro_cfg(10.0);
    c.require_ref = false; /* 10 Hz: no reference needed below 300 rpm */
    return c;
}

static bool every_2nd_crossing(long j)
{
    return j % 2 == 0;
} /* one axis only */
static bool every_3rd_crossing(long j)
{
    return j % 3 == 0;
}
static bool one_in_2_revs(long j)
{
    return (j / 4) % 2 == 0;
} /* all four, 1 rev in 2 */
static bool one_in_3_revs(long j)
{
    return (j / 4) % 3 == 0;
}
static bool x_rising_1_in_2(long j)
{
    return !(j % 8 == 1);
} /* the flown failure */
static bool x_rising_1_in_3(long j)
{
    return !(j % 12 == 1 || j % 12 == 5);
}

static void test_maggyro_cross_clean(void)
{
    ts_spincoil_maggyro_config_t c = eclipse_cfg();
    ts_spincoil_maggyro_state_t s;
    ts_spincoil_maggyro_output_t o;
    CU_ASSERT_EQUAL_FATAL(ts_spincoil_maggyro_init(&s, &c), TS_OK);
    /* a full window is needed: no rate before the 48th crossing */
    CU_ASSERT_EQUAL(run_crossings(&s, &c, 30.0, 10.0, 0, c.window - 1, NULL, false, 30.0, &o), 0);
    CU_ASSERT_EQUAL(o.reason, TS_SPINCOIL_MAG_FILLING);
    CU_ASSERT_EQUAL(run_crossings(&s, &c, 30.0, 10.0, c.window - 1, 200, NULL, false, 30.0, &o),
                    200);
    CU_ASSERT_EQUAL(o.hypotheses, 1);
    /* overdue: the crossings stop with the field above b_min, the window breaks */
    ts_spincoil_maggyro_cross_input_t none = {
        true, TS_SPINCOIL_MAG_OK, -1, 0, {0, 0}, {0, 0}, false, 0};
    CU_ASSERT_EQUAL(ts_spincoil_maggyro_cross_step(&s, &c, S(10.0 + 0.5 * 247 + 2.0), &none, &o),
                    TS_OK);
    CU_ASSERT(!o.valid);
    CU_ASSERT_EQUAL(o.rate_radps, 0.0);
}

static void test_maggyro_cross_missed(void)
{
    /* 1 in 2 and 1 in 3 crossings missed in the patterns that look like a half or a third of
     * the spin: never a valid rate (30 rpm true; the old gyro reported 15 and 10 rpm) */
    const keep_fn pattern[] = {every_2nd_crossing, every_3rd_crossing, one_in_2_revs,
                               one_in_3_revs,      x_rising_1_in_2,    x_rising_1_in_3};
    const ts_spincoil_maggyro_config_t c = eclipse_cfg();
    for (size_t p = 0; p < sizeof pattern / sizeof pattern[0]; p++) {
        ts_spincoil_maggyro_state_t s;
        ts_spincoil_maggyro_output_t o;
        (void)ts_spincoil_maggyro_init(&s, &c);
        int nv = run_crossings(&s, &c, 30.0, 5.0, 0, 2000, pattern[p], false, 30.0, &o);
        if (nv != 0)
            fprintf(stderr, "  pattern %zu: %d valid\n", p, nv);
        CU_ASSERT_EQUAL(nv, 0);
    }
}

/* A gyro valid at 30 rpm (n crossings from t = 0), then a low-field break at t_break_s. */
static void valid_then_break(ts_spincoil_maggyro_state_t *s, const ts_spincoil_maggyro_config_t *c,
                             long n, double t_break_s, ts_spincoil_maggyro_output_t *o)
{
    (void)ts_spincoil_maggyro_init(s, c);
    CU_ASSERT(run_crossings(s, c, 30.0, 0.0, 0, n, NULL, false, 30.0, o) > 0);
    ts_spincoil_maggyro_cross_input_t low = {
        false, TS_SPINCOIL_MAG_LOW_FIELD, -1, 0, {0, 0}, {0, 0}, false, 0};
    CU_ASSERT_EQUAL(ts_spincoil_maggyro_cross_step(s, c, S(t_break_s), &low, o), TS_OK);
    CU_ASSERT(!o->valid);
    CU_ASSERT_EQUAL(o->reason, TS_SPINCOIL_MAG_LOW_FIELD);
    CU_ASSERT_EQUAL(o->n_cross, 0);
}

static void test_maggyro_cross_reinit(void)
{
    /* valid at 30 rpm, a low-field break (re-initialisation), then missed crossings: never a
     * rate; then a clean window: the true rate again, only after a full window */
    const ts_spincoil_maggyro_config_t c = eclipse_cfg();
    ts_spincoil_maggyro_state_t s;
    ts_spincoil_maggyro_output_t o;
    valid_then_break(&s, &c, 120, 61.0, &o);
    ts_spincoil_maggyro_cross_input_t low = {
        false, TS_SPINCOIL_MAG_LOW_FIELD, -1, 0, {0, 0}, {0, 0}, false, 0};
    CU_ASSERT_EQUAL(run_crossings(&s, &c, 30.0, 62.0, 0, 400, x_rising_1_in_2, false, 30.0, &o), 0);
    CU_ASSERT_EQUAL(run_crossings(&s, &c, 30.0, 62.0, 400, 400, one_in_3_revs, false, 30.0, &o), 0);
    (void)ts_spincoil_maggyro_cross_step(&s, &c, S(462.0), &low, &o);
    int nv = run_crossings(&s, &c, 30.0, 463.0, 0, c.window - 1, NULL, false, 30.0, &o);
    CU_ASSERT_EQUAL(nv, 0); /* re-acquisition waits for the full clean window */
    CU_ASSERT(run_crossings(&s, &c, 30.0, 463.0, c.window - 1, 10, NULL, false, 30.0, &o) == 10);
}

static void test_maggyro_cross_subharmonic_bounds(void)
{
    /* a perfectly clean crossing train at 15 rpm after a valid 30 rpm (what a gyro that lost
     * every second revolution would see): refused by the physics bound on the rate change */
    const ts_spincoil_maggyro_config_t c = eclipse_cfg();
    ts_spincoil_maggyro_state_t s;
    ts_spincoil_maggyro_output_t o;
    valid_then_break(&s, &c, 100, 51.0, &o);
    CU_ASSERT_EQUAL(run_crossings(&s, &c, 15.0, 52.0, 0, 200, NULL, false, 15.0, &o), 0);
    CU_ASSERT_EQUAL(o.reason, TS_SPINCOIL_MAG_RATE_STEP);
    CU_ASSERT(s.refused[TS_SPINCOIL_MAG_RATE_STEP] > 0);
    /* a fresh gyro in eclipse: the last sun-sensor rate (30 rpm), held, bounds it */
    (void)ts_spincoil_maggyro_init(&s, &c);
    ts_spincoil_maggyro_cross_input_t sun = {true, TS_SPINCOIL_MAG_OK, -1, 0, {0, 0}, {0, 0},
                                             true, 30.0 * RPM};
    (void)ts_spincoil_maggyro_cross_step(&s, &c, S(1.0), &sun, &o);
    CU_ASSERT_EQUAL(run_crossings(&s, &c, 15.0, 2.0, 0, 200, NULL, false, 15.0, &o), 0);
    CU_ASSERT_EQUAL(o.reason, TS_SPINCOIL_MAG_REF_BOUND);
    /* and the true rate passes the same bound */
    (void)ts_spincoil_maggyro_init(&s, &c);
    (void)ts_spincoil_maggyro_cross_step(&s, &c, S(1.0), &sun, &o);
    CU_ASSERT(run_crossings(&s, &c, 30.02, 2.0, 0, 200, NULL, false, 30.02, &o) > 100);
}

static void test_maggyro_cross_axes(void)
{
    const ts_spincoil_maggyro_config_t c = eclipse_cfg();
    ts_spincoil_maggyro_state_t s;
    ts_spincoil_maggyro_output_t o;
    /* x crossings 20 deg late against y: the axes are not 90 deg apart */
    (void)ts_spincoil_maggyro_init(&s, &c);
    int nv = 0;
    for (long j = 0; j < 200; j++) {
        uint8_t q = (uint8_t)((4 - (j % 4)) % 4);
        double t = 0.5 * (double)j + ((q % 2) ? 0.5 * 20.0 / 90.0 : 0.0);
        ts_spincoil_maggyro_cross_input_t in = {
            true, TS_SPINCOIL_MAG_OK, -1, 1, {S(t), 0}, {q, 0}, false, 0};
        (void)ts_spincoil_maggyro_cross_step(&s, &c, S(t), &in, &o);
        nv += o.valid;
    }
    CU_ASSERT_EQUAL(nv, 0);
    CU_ASSERT_EQUAL(o.reason, TS_SPINCOIL_MAG_AXES);
    /* a time going backwards, a bad quarter: refused, with a break */
    ts_spincoil_maggyro_cross_input_t back = {
        true, TS_SPINCOIL_MAG_OK, -1, 1, {S(1.0), 0}, {0, 0}, false, 0};
    CU_ASSERT_EQUAL(ts_spincoil_maggyro_cross_step(&s, &c, S(200.0), &back, &o),
                    TS_ERR_INVALID_INPUT);
    ts_spincoil_maggyro_cross_input_t badq = {
        true, TS_SPINCOIL_MAG_OK, -1, 1, {S(201.0), 0}, {4, 0}, false, 0};
    CU_ASSERT_EQUAL(ts_spincoil_maggyro_cross_step(&s, &c, S(201.0), &badq, &o),
                    TS_ERR_INVALID_INPUT);
    CU_ASSERT_EQUAL(o.n_cross, 0);
}

/* Sample level, no reference (eclipse), 10 Hz: 30 rpm with the spin-plane field hovering at
 * 70-90 mG around the 80 mG threshold, 100 nT noise, and spikes; true rate or no rate. */
static void test_maggyro_low_field_spikes(void)
{
    srand(19);
    ts_spincoil_maggyro_config_t c = eclipse_cfg();
    c.b_min_nT = 8000.0;
    ts_spincoil_maggyro_state_t s;
    ts_spincoil_maggyro_output_t o;
    (void)ts_spincoil_maggyro_init(&s, &c);
    const double w = 30.0 * RPM;
    int nv = 0, low = 0, spikes = 0;
    double worst = 0.0;
    for (int i = 0; i < 36000; i++) { /* 1 h */
        double t = 0.1 * i;
        double amp = 8000.0 + 1000.0 * sin(TS_TWO_PI * t / 700.0) + 300.0 * sin(t / 13.0);
        double ang = -w * t + 0.4 + 0.3 * sin(TS_TWO_PI * t / 6000.0);
        ts_spincoil_maggyro_input_t in = {true, S(t), {0, 0, 20000}, false, 0};
        in.b_body_nT[0] = amp * cos(ang) + 100.0 * gauss();
        in.b_body_nT[1] = amp * sin(ang) + 100.0 * gauss();
        if (i % 97 == 50) { /* a spike on one axis every 9.7 s */
            in.b_body_nT[(i / 97) % 2] += (i % 3 ? 1.0 : -1.0) * 30000.0;
            spikes++;
        }
        (void)ts_spincoil_maggyro_step(&s, &c, S(t), &in, &o);
        low += o.reason == TS_SPINCOIL_MAG_LOW_FIELD;
        if (o.valid) {
            nv++;
            worst = fmax(worst, fabs(o.rate_radps - w) / RPM);
        } else {
            CU_ASSERT_EQUAL(o.rate_radps, 0.0);
        }
    }
    fprintf(stderr, "  70-90 mG + spikes: %d valid of 36000, %d low field, worst %.4f rpm\n", nv,
            low, worst);
    CU_ASSERT(spikes > 300);
    CU_ASSERT(low > 1000);
    CU_ASSERT(worst <= 0.1);
}

static void test_maggyro_bad_input(void)
{
    ts_spincoil_maggyro_config_t c = gyro_cfg(10.0);
    ts_spincoil_maggyro_state_t s;
    (void)ts_spincoil_maggyro_init(&s, &c);
    ts_spincoil_maggyro_input_t in = {true, S(1), {NAN, 0, 0}, false, 0};
    ts_spincoil_maggyro_output_t o;
    CU_ASSERT_EQUAL(ts_spincoil_maggyro_step(&s, &c, S(1), &in, &o), TS_ERR_INVALID_INPUT);
    CU_ASSERT(!o.valid);
    CU_ASSERT(!s.have_prev);
    /* no reference and require_ref: never a rate */
    ts_spincoil_maggyro_config_t bad = c;
    bad.axis_y = bad.axis_x;
    CU_ASSERT_EQUAL(ts_spincoil_maggyro_init(&s, &bad), TS_ERR_ARG);
    bad = c;
    bad.alias_margin_rad = 2.0;
    CU_ASSERT_EQUAL(ts_spincoil_maggyro_init(&s, &bad), TS_ERR_ARG);
}

int main(void)
{
    static const ts_test_case_t cases[] = {
        {"meridian crossings: exact, timeout, bad time", test_meridian_exact},
        {"meridian crossings: spikes, jitter, gaps", test_meridian_spikes_gaps},
        {"re-initialisation after a rate step", test_reinit_after_rate_step},
        {"toggle bit: discretisation (Lopes eq 1)", test_toggle_bit_discretisation},
        {"toggle bit: spurious toggles, eq 1 vs eq 2", test_toggle_bit_spurious},
        {"magnetometer gyro at 30 rpm", test_maggyro_30rpm},
        {"magnetometer gyro with a fading field", test_maggyro_field_fades},
        {"magnetometer gyro aliasing sweep (2 Hz)", test_maggyro_aliasing_sweep},
        {"magnetometer gyro bad input", test_maggyro_bad_input},
        {"issue 19: clean crossings, full window, overdue", test_maggyro_cross_clean},
        {"issue 19: 1 in 2 / 1 in 3 crossings missed", test_maggyro_cross_missed},
        {"issue 19: missed crossings at re-initialisation", test_maggyro_cross_reinit},
        {"issue 19: sub-harmonic refused by the rate bounds",
         test_maggyro_cross_subharmonic_bounds},
        {"issue 19: axes not 90 deg apart, bad crossings", test_maggyro_cross_axes},
        {"issue 19: field at 70-90 mG with spikes, no reference", test_maggyro_low_field_spikes},
    };
    return TS_RUN_SUITE("spincoil_rate", cases);
}
