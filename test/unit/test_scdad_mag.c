/* Unit tests of the SCD magnetometer preprocessing, magnetic aspect angle and sun aspect
 * (issue 18 part 2): hand-built sinusoids whose amplitude, bias, phase and frequency are set
 * here, a spike at each of the 32 positions (SCD1 problem 5), the 2 Hz / 120 rpm resonance
 * (problem 9), the Newton-Raphson aspect angle against its closed form / a grid search. */
#include <math.h>
#include <string.h>
#include "topspin/scdad.h"
#include "ts_test.h"

#define DEG (TS_PI / 180.0)
#define RPM (TS_TWO_PI / 60.0)

static uint32_t lcg = 12345u;
static double noise(double sigma) /* deterministic, approximately Gaussian (sum of 4 uniforms) */
{
    double s = 0.0;
    for (int i = 0; i < 4; i++) {
        lcg = lcg * 1664525u + 1013904223u;
        s += (double)(lcg >> 8) / 16777216.0 - 0.5;
    }
    return s * sigma * sqrt(3.0);
}

typedef struct {
    double amp, bx, by, phase, omega, bz, sigma;
} sig_t;

static void build(ts_scdad_mag_input_t *in, const sig_t *g, double seed)
{
    memset(in, 0, sizeof *in);
    for (int k = 0; k < TS_SCDAD_SET_N; k++) {
        const double t = 0.5 * k, a = g->omega * t + g->phase;
        in->x[k] = g->amp * cos(a) + g->bx + noise(g->sigma);
        in->y[k] = g->amp * sin(a) + g->by + noise(g->sigma);
        in->z[k] = g->bz + noise(g->sigma);
    }
    in->valid_mask = 0xffffffffu;
    in->omega_seed_radps = seed;
}

static void mag_fixture(ts_scdad_mag_config_t *c, ts_scdad_mag_state_t *s)
{
    ts_scdad_mag_config_default(c);
    CU_ASSERT_EQUAL_FATAL(ts_scdad_mag_init(s, c), TS_OK);
}

static const sig_t SCD = {250.0, -16.0, 55.0, 0.7, 100.0 * RPM, -120.0, 0.0};

static void test_clean_fit(void)
{
    ts_scdad_mag_config_t c;
    ts_scdad_mag_state_t s;
    mag_fixture(&c, &s);
    ts_scdad_mag_input_t in;
    build(&in, &SCD, SCD.omega * 1.01);
    ts_scdad_mag_output_t out;
    CU_ASSERT_EQUAL_FATAL(ts_scdad_mag_step(&s, &c, 0, &in, &out), TS_OK);
    TS_ASSERT_NEAR(out.omega_radps, SCD.omega, 1e-9);
    TS_ASSERT_NEAR(out.amp[0], 250.0, 1e-8);
    TS_ASSERT_NEAR(out.amp[1], 250.0, 1e-8);
    TS_ASSERT_NEAR(out.bias[0], -16.0, 1e-8);
    TS_ASSERT_NEAR(out.bias[1], 55.0, 1e-8);
    TS_ASSERT_NEAR(ts_wrap_pi(out.phase_rad[0] - 0.7), 0.0, 1e-9);
    TS_ASSERT_NEAR(ts_wrap_pi(out.phase_rad[1] - (0.7 - 0.5 * TS_PI)), 0.0, 1e-9);
    TS_ASSERT_NEAR(out.b_perp, 250.0, 1e-8);
    CU_ASSERT_EQUAL(out.z_sign, -1);
    CU_ASSERT_EQUAL(out.rejected[0] | out.rejected[1], 0u);
    CU_ASSERT(s.have_good);
}

/* SCD1 problem 7: a 2 % wrong frequency held fixed leaves a large cubic-like residual and
 * rejects points; fitting the frequency removes it. */
static void test_frequency_fit_needed(void)
{
    ts_scdad_mag_config_t c;
    ts_scdad_mag_state_t s;
    mag_fixture(&c, &s);
    sig_t g = SCD;
    g.sigma = 0.5;
    ts_scdad_mag_input_t in;
    build(&in, &g, g.omega * 1.003);
    in.freq_fixed = true;
    ts_scdad_mag_output_t fixed, fitted;
    (void)ts_scdad_mag_step(&s, &c, 0, &in, &fixed);
    in.freq_fixed = false;
    CU_ASSERT_EQUAL_FATAL(ts_scdad_mag_step(&s, &c, 0, &in, &fitted), TS_OK);
    CU_ASSERT(fixed.resid_rms[0] > 5.0 || fixed.status != TS_OK);
    CU_ASSERT(fitted.resid_rms[0] < 0.8 && fitted.resid_rms[1] < 0.8);
    TS_ASSERT_NEAR(fitted.omega_radps, g.omega, 1e-4 * g.omega);
    TS_ASSERT_NEAR(fitted.b_perp, 250.0, 0.5);
}

/* One spike at each position (first and last included), on x and on y: exactly that point is
 * rejected and the fit is unharmed. Then two adjacent spikes at the start. */
static void test_spike_each_position(void)
{
    ts_scdad_mag_config_t c;
    ts_scdad_mag_state_t s;
    mag_fixture(&c, &s);
    sig_t g = SCD;
    g.sigma = 0.5;
    int bad = 0;
    for (int ax = 0; ax < 2; ax++)
        for (int k = 0; k < TS_SCDAD_SET_N; k++) {
            ts_scdad_mag_input_t in;
            build(&in, &g, g.omega * 0.995);
            (ax ? in.y : in.x)[k] += (k % 2) ? 60.0 : -60.0;
            ts_scdad_mag_output_t out;
            const ts_status_t st = ts_scdad_mag_step(&s, &c, 0, &in, &out);
            const bool ok = st == TS_OK && (out.rejected[ax] & (1u << k)) &&
                            fabs(out.b_perp - 250.0) < 0.6 && fabs(out.bias[0] + 16.0) < 0.6 &&
                            fabs(out.bias[1] - 55.0) < 0.6 &&
                            fabs(out.omega_radps - g.omega) < 2e-4 * g.omega;
            if (!ok) {
                fprintf(stderr, "  spike axis %d pos %d: st %d rej %08x %08x bperp %.3f\n", ax, k,
                        (int)st, out.rejected[0], out.rejected[1], out.b_perp);
                bad++;
            }
        }
    CU_ASSERT_EQUAL(bad, 0);
    ts_scdad_mag_input_t in;
    build(&in, &g, g.omega);
    in.x[0] += 70.0;
    in.x[1] += 70.0;
    ts_scdad_mag_output_t out;
    CU_ASSERT_EQUAL(ts_scdad_mag_step(&s, &c, 0, &in, &out), TS_OK);
    CU_ASSERT((out.rejected[0] & 3u) == 3u);
    TS_ASSERT_NEAR(out.b_perp, 250.0, 0.6);
    /* three 40 mG spikes in one set: with an rms scale they inflate sigma to ~12 mG and hide
     * below 3 sigma (seen in test_scdad_loop); the median scale rejects all three */
    build(&in, &g, g.omega);
    in.x[0] += 40.0;
    in.x[3] += 40.0;
    in.x[23] += 40.0;
    CU_ASSERT_EQUAL(ts_scdad_mag_step(&s, &c, 0, &in, &out), TS_OK);
    CU_ASSERT_EQUAL(out.rejected[0] & 0x00800009u, 0x00800009u);
    CU_ASSERT(out.n_iter >= 4u); /* one point per iteration */
    TS_ASSERT_NEAR(out.b_perp, 250.0, 0.6);
}

/* Problem 9: 120 rpm at 2 Hz is a full turn per sample; 119.2 rpm (orbit 2) is < pi/2 apparent
 * rotation per 15.5 s; 60 rpm is the Nyquist case. All refused, the last good fit kept. */
static void test_resonance(void)
{
    ts_scdad_mag_config_t c;
    ts_scdad_mag_state_t s;
    mag_fixture(&c, &s);
    ts_scdad_mag_input_t in;
    ts_scdad_mag_output_t out;
    build(&in, &SCD, SCD.omega);
    CU_ASSERT_EQUAL_FATAL(ts_scdad_mag_step(&s, &c, 0, &in, &out), TS_OK);
    const ts_scdad_mag_output_t good = s.last_good;
    const double bad_rpm[3] = {120.0, 119.2, 60.0};
    for (int i = 0; i < 3; i++) {
        sig_t g = SCD;
        g.omega = bad_rpm[i] * RPM;
        build(&in, &g, g.omega);
        CU_ASSERT_EQUAL(ts_scdad_mag_step(&s, &c, 0, &in, &out), TS_ERR_SINGULAR);
        CU_ASSERT(out.resonance);
        CU_ASSERT(memcmp(&s.last_good, &good, sizeof good) == 0);
    }
    /* 0.8 rpm apparent: 1.298 rad over the set (digest s6(e) derived check) */
    TS_ASSERT_NEAR(out.apparent_rot_rad, 0.0, 1e-9); /* 60 rpm: phi = pi */
    sig_t g = SCD;
    g.omega = 119.2 * RPM;
    build(&in, &g, g.omega);
    (void)ts_scdad_mag_step(&s, &c, 0, &in, &out);
    TS_ASSERT_NEAR(out.apparent_rot_rad, 0.8 * RPM * 15.5, 1e-9);
    g.omega = 116.0 * RPM; /* 4 rpm apparent: 6.5 rad, fitted */
    build(&in, &g, g.omega);
    CU_ASSERT_EQUAL(ts_scdad_mag_step(&s, &c, 0, &in, &out), TS_OK);
    TS_ASSERT_NEAR(out.b_perp, 250.0, 1e-6);
}

static void test_bad_input(void)
{
    ts_scdad_mag_config_t c;
    ts_scdad_mag_state_t s;
    mag_fixture(&c, &s);
    ts_scdad_mag_input_t in;
    ts_scdad_mag_output_t out;
    build(&in, &SCD, NAN);
    CU_ASSERT_EQUAL(ts_scdad_mag_step(&s, &c, 0, &in, &out), TS_ERR_INVALID_INPUT);
    build(&in, &SCD, SCD.omega);
    in.valid_mask = 0x0000ffffu; /* 16 < 20 points */
    CU_ASSERT_EQUAL(ts_scdad_mag_step(&s, &c, 0, &in, &out), TS_ERR_RANK);
    in.valid_mask = 0xffffffffu;
    in.x[3] = NAN; /* a non-finite sample is dropped, not propagated */
    CU_ASSERT_EQUAL(ts_scdad_mag_step(&s, &c, 0, &in, &out), TS_OK);
    TS_ASSERT_NEAR(out.b_perp, 250.0, 1e-8);
    CU_ASSERT(!s.have_good || isfinite(s.last_good.b_perp));
    build(&in, &SCD, SCD.omega * 1.2); /* seed 20 % off: outside the 5 % tolerance */
    CU_ASSERT_NOT_EQUAL(ts_scdad_mag_step(&s, &c, 0, &in, &out), TS_OK);
    ts_scdad_mag_config_t b = c;
    b.min_points = 40u;
    CU_ASSERT_EQUAL(ts_scdad_mag_init(&s, &b), TS_ERR_RANGE);
}

/* Newton-Raphson aspect angle. Sign only (z dropped): the minimum of J over (theta, |B|) is
 * sin(theta) = weighted mean B-perp / |B_model| (the |B| equation gives |B| = |B_model| at the
 * stationary point) - an independent closed form. With z: a grid search over theta with |B|
 * profiled out in closed form. */
static void test_aspect_newton(void)
{
    const double bp[2] = {346.0, 347.0}, sp[2] = {0.4, 0.6};
    double th = 0.0, sth = 0.0;
    uint8_t it = 0;
    CU_ASSERT_EQUAL_FATAL(
        ts_scdad_mag_aspect(bp, sp, 30.0, 0.0, 400.0, 4.0, 10.0 * DEG, 20u, 1e-12, &th, &sth, &it),
        TS_OK);
    const double w0 = 1.0 / (0.4 * 0.4), w1 = 1.0 / (0.6 * 0.6);
    const double bbar = (w0 * 346.0 + w1 * 347.0) / (w0 + w1);
    TS_ASSERT_NEAR(th, asin(bbar / 400.0), 1e-10);
    CU_ASSERT(it > 2u);
    /* field-model uncertainty dominates: sigma_theta ~ tan(theta) sigma_M / M */
    TS_ASSERT_NEAR(sth, tan(th) * 4.0 / 400.0, 0.1 * tan(th) * 4.0 / 400.0);
    double th2 = 0.0;
    CU_ASSERT_EQUAL(ts_scdad_mag_aspect(bp, sp, -30.0, 0.0, 400.0, 4.0, 10.0 * DEG, 20u, 1e-12,
                                        &th2, &sth, &it),
                    TS_OK);
    TS_ASSERT_NEAR(th2, TS_PI - asin(bbar / 400.0), 1e-10);
    /* with z (sigma 5): grid search of J(theta) */
    const double bz = -230.0, sz = 5.0, M0 = 400.0, sm = 4.0;
    CU_ASSERT_EQUAL_FATAL(
        ts_scdad_mag_aspect(bp, sp, bz, sz, M0, sm, 100.0 * DEG, 30u, 1e-12, &th, &sth, &it),
        TS_OK);
    double best = 1e300, tb = 0.0;
    for (int i = 1; i < 180000; i++) {
        const double t = (double)i * 1e-3 * DEG, sn = sin(t), cs = cos(t);
        const double wz = 1.0 / (sz * sz), wm = 1.0 / (sm * sm);
        const double M = ((w0 * bp[0] + w1 * bp[1]) * sn + wz * bz * cs + wm * M0) /
                         ((w0 + w1) * sn * sn + wz * cs * cs + wm);
        const double J = w0 * pow(bp[0] - M * sn, 2) + w1 * pow(bp[1] - M * sn, 2) +
                         wz * pow(bz - M * cs, 2) + wm * pow(M0 - M, 2);
        if (J < best) {
            best = J;
            tb = t;
        }
    }
    TS_ASSERT_NEAR(th, tb, 1.5e-3 * DEG);
    /* refusals */
    const double big[2] = {450.0, 450.0};
    CU_ASSERT_EQUAL(
        ts_scdad_mag_aspect(big, sp, 1.0, 0.0, 400.0, 4.0, 0.5, 20u, 1e-12, &th, &sth, &it),
        TS_ERR_RANGE);
    CU_ASSERT_EQUAL(
        ts_scdad_mag_aspect(bp, sp, 1.0, 0.0, 400.0, 4.0, 10.0 * DEG, 1u, 1e-12, &th, &sth, &it),
        TS_ERR_NOT_CONVERGED);
    const double full[2] = {400.0, 400.0}; /* theta = 90 deg, z for the sign only */
    const ts_status_t st =
        ts_scdad_mag_aspect(full, sp, 1.0, 0.0, 400.0, 4.0, 45.0 * DEG, 50u, 1e-9, &th, &sth, &it);
    CU_ASSERT(st != TS_OK || sth > 5.0 * DEG);
    CU_ASSERT_EQUAL(
        ts_scdad_mag_aspect(bp, sp, 1.0, 0.0, -1.0, 4.0, 0.5, 20u, 1e-12, &th, &sth, &it),
        TS_ERR_ARG);
}

static void test_aspect_sign(void)
{
    CU_ASSERT_EQUAL(ts_scdad_aspect_sign(-80.0, 60.0, true, 10.0 * DEG), -1); /* z decides */
    CU_ASSERT_EQUAL(ts_scdad_aspect_sign(70.0, 60.0, false, 0.0), 1);
    CU_ASSERT_EQUAL(ts_scdad_aspect_sign(-20.0, 60.0, true, 80.0 * DEG), 1); /* prediction */
    CU_ASSERT_EQUAL(ts_scdad_aspect_sign(20.0, 60.0, true, 100.0 * DEG), -1);
    CU_ASSERT_EQUAL(ts_scdad_aspect_sign(20.0, 60.0, false, 0.0), 0); /* unresolved */
    CU_ASSERT_EQUAL(ts_scdad_aspect_sign(NAN, 60.0, false, 0.0), 0);
}

static void test_sun_pass(void)
{
    ts_scdad_sun_config_t c;
    ts_scdad_sun_config_default(&c);
    ts_scdad_sun_state_t s;
    CU_ASSERT_EQUAL_FATAL(ts_scdad_sun_init(&s, &c), TS_OK);
    ts_scdad_sun_input_t in;
    memset(&in, 0, sizeof in);
    ts_scdad_sun_output_t out;
    in.n = 32u;
    in.new_pass = true;
    CU_ASSERT_EQUAL(ts_scdad_sun_step(&s, &c, 0, &in, &out), TS_ERR_EMPTY); /* eclipse, nothing */
    for (int k = 0; k < 32; k++)
        in.word[k] = (uint8_t)(k < 24 ? 45 : 46); /* 45.5 deg x 24, 46.5 deg x 8 */
    in.valid_mask = 0x7fffffffu;                  /* last word invalid (46) */
    in.word[5] = 200;                             /* above the 180 deg FOV: ignored */
    CU_ASSERT_EQUAL(ts_scdad_sun_step(&s, &c, 1000000, &in, &out), TS_OK);
    CU_ASSERT_EQUAL(out.n_words, 30u);
    TS_ASSERT_NEAR(out.aspect_rad / DEG, (23.0 * 45.5 + 7.0 * 46.5) / 30.0, 1e-12);
    CU_ASSERT(!out.held);
    const double v = out.aspect_rad;
    CU_ASSERT(out.sigma_rad >= DEG / sqrt(12.0));
    /* next pass in eclipse: the value is held */
    in.valid_mask = 0u;
    CU_ASSERT_EQUAL(ts_scdad_sun_step(&s, &c, 6000000, &in, &out), TS_OK);
    CU_ASSERT(out.held);
    TS_ASSERT_NEAR(out.aspect_rad, v, 1e-15);
    CU_ASSERT_EQUAL(out.age_us, 0);
    in.new_pass = false;
    CU_ASSERT_EQUAL(ts_scdad_sun_step(&s, &c, 9000000, &in, &out), TS_OK);
    CU_ASSERT(out.held);
    CU_ASSERT_EQUAL(out.age_us, 3000000);
    in.n = 33u;
    CU_ASSERT_EQUAL(ts_scdad_sun_step(&s, &c, 9000000, &in, &out), TS_ERR_INVALID_INPUT);
}

int main(void)
{
    static const ts_test_case_t cases[] = {
        {"clean set: amplitude, bias, phase, frequency", test_clean_fit},
        {"frequency as a parameter (problem 7)", test_frequency_fit_needed},
        {"a spike at each of the 32 positions, x and y (problem 5)", test_spike_each_position},
        {"2 Hz / 120 rpm resonance flagged (problem 9)", test_resonance},
        {"bad input, too few points, seed tolerance", test_bad_input},
        {"Newton-Raphson aspect: closed form, grid, refusals", test_aspect_newton},
        {"field sign: z beyond its bias, else the prediction", test_aspect_sign},
        {"sun aspect per pass, held through eclipse", test_sun_pass},
    };
    return TS_RUN_SUITE("scdad_mag", cases);
}
