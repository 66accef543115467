/* Spin-rate estimators: gated pulse train (Lopes eq 2), SCD1 toggle bit (eqs 1-2) with gaps,
 * spikes and spurious toggles, and the magnetometer gyro with aliasing detection (PROBLEM 9). */
#include <stdlib.h>
#include "topspin/math.h"
#include "topspin/spinrate.h"
#include "ts_test.h"

static const double RPM = TS_TWO_PI / 60.0;
#define S(x) ((ts_time_us_t)((x)*1e6))

static sc_pulse_config_t meridian_cfg(void)
{
    /* gates for 10..60 rpm: 1 .. 6 s per revolution; adaptive +/- 20 % */
    sc_pulse_config_t c = {1.0, S(1.0), S(6.0), 0.2, 8, 2, 3, S(20)};
    return c;
}

static sc_pulse_output_t feed(sc_pulse_state_t *s, const sc_pulse_config_t *c, double t_s)
{
    sc_pulse_input_t in = {true, S(t_s)};
    sc_pulse_output_t out;
    (void)sc_pulse_step(s, c, S(t_s), &in, &out);
    return out;
}

static void test_meridian_exact(void)
{
    sc_pulse_config_t c = meridian_cfg();
    sc_pulse_state_t s;
    CU_ASSERT_EQUAL_FATAL(sc_pulse_init(&s, &c), TS_OK);
    sc_pulse_output_t o = feed(&s, &c, 10.0);
    CU_ASSERT(!o.valid);
    CU_ASSERT_EQUAL(o.last_event, SC_EVENT_FIRST);
    o = feed(&s, &c, 12.0);
    CU_ASSERT(!o.valid); /* min_intervals = 2 */
    for (int k = 2; k < 20; k++)
        o = feed(&s, &c, 10.0 + 2.0 * k);
    CU_ASSERT(o.valid);
    TS_ASSERT_NEAR(o.rate_radps / RPM, 30.0, 1e-9); /* 2 s per revolution */
    CU_ASSERT_EQUAL(o.n_intervals, 8);
    /* time does not advance: refused, state unchanged */
    sc_pulse_input_t back = {true, S(20.0)};
    CU_ASSERT_EQUAL(sc_pulse_step(&s, &c, S(48.1), &back, &o), TS_ERR_INVALID_INPUT);
    CU_ASSERT(o.valid);
    TS_ASSERT_NEAR(o.rate_radps / RPM, 30.0, 1e-9);
    /* timeout: no crossing for 20 s */
    sc_pulse_input_t none = {false, 0};
    CU_ASSERT_EQUAL(sc_pulse_step(&s, &c, S(48.0 + 20.5), &none, &o), TS_OK);
    CU_ASSERT(!o.valid);
    TS_ASSERT_NEAR(o.rate_radps / RPM, 30.0, 1e-9); /* last value held, flagged invalid */
    sc_pulse_config_t bad = c;
    bad.min_intervals = 9;
    CU_ASSERT_EQUAL(sc_pulse_init(&s, &bad), TS_ERR_ARG);
}

static void test_meridian_spikes_gaps(void)
{
    sc_pulse_config_t c = meridian_cfg();
    sc_pulse_state_t s;
    (void)sc_pulse_init(&s, &c);
    sc_pulse_output_t o;
    double t = 0.0, period = 60.0 / 29.0; /* 29 rpm */
    for (int k = 0; k < 12; k++, t += period)
        o = feed(&s, &c, t);
    /* a spurious crossing 0.3 s after a real one: early, rejected */
    o = feed(&s, &c, t - period + 0.3);
    CU_ASSERT_EQUAL(o.last_event, SC_EVENT_EARLY);
    /* a jittered crossing (+0.15 s) and the next on time: both accepted, the sum telescopes */
    o = feed(&s, &c, t + 0.15);
    CU_ASSERT_EQUAL(o.last_event, SC_EVENT_ACCEPTED);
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
    CU_ASSERT_EQUAL(o.last_event, SC_EVENT_LATE);
    t += period;
    o = feed(&s, &c, t);
    CU_ASSERT_EQUAL(o.last_event, SC_EVENT_ACCEPTED);
    TS_ASSERT_NEAR(o.rate_radps / RPM, 29.0, 1e-5);
    CU_ASSERT_EQUAL(s.rejected_early, 1);
    CU_ASSERT_EQUAL(s.restarted_late, 1);
}

static void test_reinit_after_rate_step(void)
{
    sc_pulse_config_t c = meridian_cfg();
    sc_pulse_state_t s;
    (void)sc_pulse_init(&s, &c);
    sc_pulse_output_t o;
    double t = 0.0;
    for (int k = 0; k < 10; k++, t += 2.0)
        o = feed(&s, &c, t); /* 30 rpm */
    /* the spin jumps to 40 rpm (1.5 s): outside the adapted +/-20 % gate, three rejects in a
     * row re-initialise, then the window rebuilds at the new rate */
    int reinit_seen = 0;
    for (int k = 0; k < 20; k++, t += 1.5) {
        o = feed(&s, &c, t);
        reinit_seen += o.last_event == SC_EVENT_REINIT;
    }
    CU_ASSERT(reinit_seen >= 1);
    CU_ASSERT(o.valid);
    TS_ASSERT_NEAR(o.rate_radps / RPM, 40.0, 1e-6);
    /* after a re-initialisation the fixed gates let a double interval (a missed crossing) in:
     * the window is not reported until it has left */
    (void)sc_pulse_init(&s, &c);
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
    sc_pulse_config_t c = {16.0, S(5.0), S(200.0), gated ? 0.15 : 0.0, 16, 2, 4, S(400)};
    if (!gated)
        c.dt_min_us = 1;
    sc_toggle_state_t s;
    CU_ASSERT_EQUAL_FATAL(sc_toggle_init(&s, &c), TS_OK);
    sc_pulse_output_t o = {0};
    double phase0 = 0.37; /* revolutions at t = 0 */
    *n_valid = 0;
    int n = (int)(pass_s * 2.0);
    for (int i = 0; i < n; i++) {
        double t = 0.5 * i;
        double rev = phase0 + rpm / 60.0 * t;
        uint8_t bit = (uint8_t)((long)floor(rev / 16.0) & 1);
        if (glitch_every_s > 0 && fmod(t, glitch_every_s) < 0.25 && t > 1)
            bit ^= 1; /* single-sample TM noise */
        sc_toggle_input_t in = {true, bit, S(t)};
        (void)sc_toggle_step(&s, &c, S(t), &in, &o);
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

static sc_maggyro_config_t gyro_cfg(double rate_hz)
{
    ts_time_us_t dt = (ts_time_us_t)llround(1e6 / rate_hz);
    /* apparent rates above 1 rpm: intervals up to 60 s */
    sc_maggyro_config_t c = {
        {1.0, S(0.05), S(60.0), 0.25, 32, 8, 3, S(120)}, dt, 3 * dt, 3000.0, 0.35, 0.05, true, 0, 1,
    };
    return c;
}

/* Run the gyro for duration_s; returns the last output, counts valid outputs and their worst
 * error against the true rate. */
static sc_maggyro_output_t run_gyro(const mag_case_t *m, double rate_hz, double duration_s,
                                    double ref_err, int *n_valid, double *worst_err_rpm)
{
    sc_maggyro_config_t c = gyro_cfg(rate_hz);
    sc_maggyro_state_t s;
    CU_ASSERT_FATAL(sc_maggyro_init(&s, &c) == TS_OK);
    sc_maggyro_output_t o = {0};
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
        sc_maggyro_input_t in = {true, S(t), {0}, true, w * (1.0 + ref_err)};
        in.b_body_nT[0] = amp * cos(ang) + m->bias_x_nT + m->noise_nT * gauss();
        in.b_body_nT[1] = amp * sin(ang) + m->bias_y_nT + m->noise_nT * gauss();
        in.b_body_nT[2] = m->b_z_nT;
        (void)sc_maggyro_step(&s, &c, S(t), &in, &o);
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
    sc_maggyro_output_t o = run_gyro(&m, 10.0, 300.0, 0.03, &nv, &worst);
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
        sc_maggyro_output_t o = run_gyro(&m, 2.0, 200.0, 0.01, &nv, &worst);
        double d60 = fabs(rpm - 60.0), d120 = fabs(rpm - 120.0);
        /* the reference is 1 % high: use it to decide the band, as the gyro does */
        double ref = rpm * 1.01;
        bool in_band = fabs(ref - 60) < margin_rpm || fabs(ref - 120) < margin_rpm;
        if (in_band) {
            bands_hit++;
            CU_ASSERT_EQUAL(nv, 0);
            CU_ASSERT(o.aliasing);
        } else if (d60 > 2 * margin_rpm && d120 > 2 * margin_rpm) {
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
    CU_ASSERT(sc_alias_risk(119.2 * RPM, S(0.5), 0.35));
    CU_ASSERT(!sc_alias_risk(100.0 * RPM, S(0.5), 0.35));
    /* unfolding: 100 rpm at 2 Hz appears as 20 rpm */
    TS_ASSERT_NEAR(sc_unfold_rate(20 * RPM, 101 * RPM, S(0.5)) / RPM, 100.0, 1e-9);
    TS_ASSERT_NEAR(sc_unfold_rate(20 * RPM, 139 * RPM, S(0.5)) / RPM, 140.0, 1e-9);
}

static void test_maggyro_bad_input(void)
{
    sc_maggyro_config_t c = gyro_cfg(10.0);
    sc_maggyro_state_t s;
    (void)sc_maggyro_init(&s, &c);
    sc_maggyro_input_t in = {true, S(1), {NAN, 0, 0}, false, 0};
    sc_maggyro_output_t o;
    CU_ASSERT_EQUAL(sc_maggyro_step(&s, &c, S(1), &in, &o), TS_ERR_INVALID_INPUT);
    CU_ASSERT(!o.valid);
    CU_ASSERT(!s.have_prev);
    /* no reference and require_ref: never a rate */
    sc_maggyro_config_t bad = c;
    bad.axis_y = bad.axis_x;
    CU_ASSERT_EQUAL(sc_maggyro_init(&s, &bad), TS_ERR_ARG);
    bad = c;
    bad.alias_margin_rad = 2.0;
    CU_ASSERT_EQUAL(sc_maggyro_init(&s, &bad), TS_ERR_ARG);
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
    };
    return TS_RUN_SUITE("spincoil_rate", cases);
}
