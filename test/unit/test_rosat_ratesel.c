/* ROSAT rate-source selection: every transition with its hysteresis, the switch log, the
 * telecommanded gyro set, and the rate composition (exact for consistent measurements, Euler
 * prior on the unobserved axis, hand-integrated Euler step). */
#include <string.h>
#include "topspin/math.h"
#include "topspin/rosat_ratesel.h"
#include "ts_test.h"

enum {
    G = TS_ROSAT_RATE_GYRO,
    ST = TS_ROSAT_RATE_STAR,
    SU = TS_ROSAT_RATE_SUN,
    MA = TS_ROSAT_RATE_MAG,
    EU = TS_ROSAT_RATE_EULER
};

static ts_rosat_ratesel_config_t cfg(void)
{
    ts_rosat_ratesel_config_t c;
    memset(&c, 0, sizeof c);
    c.q_enter = 0.8;
    c.q_exit = 0.5;
    c.n_confirm = 5;
    c.n_lose = 3;
    c.gyro_enable_mask = 0x0F;
    c.sigma_gyro_radps = 1e-6;
    c.sigma_star_radps = 1e-5;
    c.sigma_sun_radps = 3e-5;
    c.sigma_mag_radps = 5e-5;
    c.sigma_prior_radps = 1e-3;
    ts_m3_identity(&c.inertia_kgm2);
    for (int i = 0; i < 3; i++)
        c.inertia_kgm2.m[i][i] = 1000.0 * (i + 1);
    return c;
}

static void set_gyros(ts_rosat_ratesel_input_t *in, int n_valid, const double w[3])
{
    in->n_gyro = 3;
    for (int i = 0; i < 3; i++) {
        ts_v3_set(in->gyro_axis_body[i], i == 0, i == 1, i == 2);
        in->gyro_valid[i] = i < n_valid;
        in->gyro_rate_radps[i] = w[i];
    }
}

static void set_src(ts_rosat_ratesel_input_t *in, int k, bool avail, double q)
{
    in->src[k].available = avail;
    in->src[k].quality = q;
    in->src[k].fresh = avail;
    ts_v3_set(in->src[k].dir_b, 0, 0, 1);
}

/* Step n times; return the source after the last step. */
static int run(ts_rosat_ratesel_state_t *s, const ts_rosat_ratesel_config_t *c,
               const ts_rosat_ratesel_input_t *in, int n, int64_t *t)
{
    ts_rosat_ratesel_output_t o;
    for (int i = 0; i < n; i++) {
        *t += 100000;
        CU_ASSERT_EQUAL(ts_rosat_ratesel_step(s, c, *t, in, &o), TS_OK);
    }
    return (int)o.src;
}

static void expect_last(const ts_rosat_ratesel_state_t *s, int from, int to, int reason)
{
    ts_rosat_ratesel_switch_t e;
    CU_ASSERT_EQUAL_FATAL(ts_rosat_ratesel_log_get(s, 0, &e), TS_OK);
    CU_ASSERT_EQUAL(e.from, from);
    CU_ASSERT_EQUAL(e.to, to);
    CU_ASSERT_EQUAL(e.reason, reason);
}

static void test_every_transition(void)
{
    ts_rosat_ratesel_config_t c = cfg();
    ts_rosat_ratesel_state_t s;
    ts_rosat_ratesel_input_t in;
    memset(&in, 0, sizeof in);
    const double w0[3] = {0, 0, 0};
    int64_t t = 0;
    CU_ASSERT_EQUAL_FATAL(ts_rosat_ratesel_init(&s, &c), TS_OK);
    set_gyros(&in, 3, w0);
    for (int k = ST; k <= MA; k++)
        set_src(&in, k, true, 1.0);
    CU_ASSERT_EQUAL(run(&s, &c, &in, 1, &t), G); /* init: 3 gyros */
    expect_last(&s, EU, G, TS_ROSAT_SW_INIT);
    set_gyros(&in, 2, w0); /* gyro failure: immediate */
    CU_ASSERT_EQUAL(run(&s, &c, &in, 1, &t), ST);
    expect_last(&s, G, ST, TS_ROSAT_SW_GYROS);
    set_src(&in, ST, false, 0.0); /* star lost: kept for n_lose - 1 steps */
    CU_ASSERT_EQUAL(run(&s, &c, &in, 2, &t), ST);
    CU_ASSERT_EQUAL(run(&s, &c, &in, 1, &t), SU);
    expect_last(&s, ST, SU, TS_ROSAT_SW_LOST);
    set_src(&in, SU, true, 0.6); /* between q_exit and q_enter: kept */
    CU_ASSERT_EQUAL(run(&s, &c, &in, 10, &t), SU);
    set_src(&in, SU, true, 0.4); /* below q_exit: lost */
    CU_ASSERT_EQUAL(run(&s, &c, &in, 3, &t), MA);
    expect_last(&s, SU, MA, TS_ROSAT_SW_LOST);
    set_src(&in, MA, false, 0.0);
    /* sun at 0.4 is below q_exit, so nothing is left: Euler propagation */
    CU_ASSERT_EQUAL(run(&s, &c, &in, 3, &t), EU);
    expect_last(&s, MA, EU, TS_ROSAT_SW_LOST);
    set_src(&in, SU, false, 0.0);
    set_src(&in, MA, true, 0.9); /* better source needs n_confirm good steps */
    CU_ASSERT_EQUAL(run(&s, &c, &in, 4, &t), EU);
    CU_ASSERT_EQUAL(run(&s, &c, &in, 1, &t), MA);
    expect_last(&s, EU, MA, TS_ROSAT_SW_BETTER);
    set_src(&in, SU, true, 0.7); /* below q_enter: does not displace MAG */
    CU_ASSERT_EQUAL(run(&s, &c, &in, 20, &t), MA);
    set_src(&in, SU, true, 0.95);
    CU_ASSERT_EQUAL(run(&s, &c, &in, 5, &t), SU);
    expect_last(&s, MA, SU, TS_ROSAT_SW_BETTER);
    set_src(&in, ST, true, 1.0);
    CU_ASSERT_EQUAL(run(&s, &c, &in, 5, &t), ST);
    expect_last(&s, SU, ST, TS_ROSAT_SW_BETTER);
    set_gyros(&in, 3, w0); /* gyro recovered: back to GYRO after n_confirm */
    CU_ASSERT_EQUAL(run(&s, &c, &in, 4, &t), ST);
    CU_ASSERT_EQUAL(run(&s, &c, &in, 1, &t), G);
    expect_last(&s, ST, G, TS_ROSAT_SW_GYROS);
    /* telecommand: only the x and y gyros may be used -> not GYRO any more */
    c.gyro_enable_mask = 0x03;
    CU_ASSERT_EQUAL(run(&s, &c, &in, 1, &t), ST);
    expect_last(&s, G, ST, TS_ROSAT_SW_GYROS);
    /* the log holds every switch in order, newest first */
    CU_ASSERT(s.n_switches >= 10);
    ts_rosat_ratesel_switch_t e0, e1;
    CU_ASSERT_EQUAL(ts_rosat_ratesel_log_get(&s, 0, &e0), TS_OK);
    CU_ASSERT_EQUAL(ts_rosat_ratesel_log_get(&s, 1, &e1), TS_OK);
    CU_ASSERT_EQUAL(e1.to, e0.from);
    CU_ASSERT(e1.t_us < e0.t_us);
    CU_ASSERT_EQUAL(ts_rosat_ratesel_log_get(&s, 99, &e0), TS_ERR_EMPTY);
}

static void test_nonfinite_inputs(void)
{
    ts_rosat_ratesel_config_t c = cfg();
    ts_rosat_ratesel_state_t s;
    ts_rosat_ratesel_input_t in;
    ts_rosat_ratesel_output_t o;
    memset(&in, 0, sizeof in);
    const double w[3] = {1e-3, -2e-3, 5e-4};
    CU_ASSERT_EQUAL_FATAL(ts_rosat_ratesel_init(&s, &c), TS_OK);
    set_gyros(&in, 3, w);
    in.gyro_rate_radps[2] = NAN; /* a NaN gyro is an unusable gyro */
    CU_ASSERT_EQUAL(ts_rosat_ratesel_step(&s, &c, 100000, &in, &o), TS_OK);
    CU_ASSERT_EQUAL(o.n_gyro_used, 2);
    CU_ASSERT(ts_v3_is_finite(o.w_body_radps));
    CU_ASSERT_EQUAL(ts_rosat_ratesel_step(&s, &c, 100000, &in, &o), TS_ERR_TIME);
    ts_rosat_ratesel_config_t bad = c;
    bad.q_enter = 0.4;
    CU_ASSERT_EQUAL(ts_rosat_ratesel_init(&s, &bad), TS_ERR_RANGE);
    bad = c;
    memset(&bad.inertia_kgm2, 0, sizeof bad.inertia_kgm2);
    CU_ASSERT_EQUAL(ts_rosat_ratesel_init(&s, &bad), TS_ERR_RANGE);
}

static void test_composition(void)
{
    ts_rosat_ratesel_config_t c = cfg();
    ts_rosat_ratesel_state_t s;
    ts_rosat_ratesel_input_t in;
    ts_rosat_ratesel_output_t o;
    memset(&in, 0, sizeof in);
    CU_ASSERT_EQUAL_FATAL(ts_rosat_ratesel_init(&s, &c), TS_OK);
    /* x and skewed s gyro; truth rate w; magnetometer rate perpendicular to B */
    const double w[3] = {2e-4, -5e-4, 8e-4};
    double k = 1.0 / sqrt(3.0);
    in.n_gyro = 2;
    ts_v3_set(in.gyro_axis_body[0], 1, 0, 0);
    ts_v3_set(in.gyro_axis_body[1], k, k, k);
    for (int i = 0; i < 2; i++) {
        in.gyro_valid[i] = true;
        in.gyro_rate_radps[i] = ts_v3_dot(in.gyro_axis_body[i], w);
    }
    double b[3] = {0.3, 0.9, -0.2};
    (void)ts_v3_unit(b, b);
    ts_rosat_ratesel_meas_t *m = &in.src[MA];
    m->available = m->fresh = true;
    m->quality = 1.0;
    ts_v3_copy(m->dir_b, b);
    ts_v3_axpy(m->w_body_radps, -ts_v3_dot(b, w), b, w); /* w_perp */
    CU_ASSERT_EQUAL(ts_rosat_ratesel_step(&s, &c, 100000, &in, &o), TS_OK);
    CU_ASSERT_EQUAL(o.src, MA);
    for (int i = 0; i < 3; i++)
        TS_ASSERT_NEAR(o.w_body_radps[i], w[i], 1e-8);
    /* unobservable: B along x cross s. The gyros and the magnetometer see only the x-s plane;
     * the u component must follow the Euler prior (torque free, so it keeps its last value
     * up to the gyroscopic term, which is tiny at these rates) */
    double u[3];
    ts_v3_cross(u, in.gyro_axis_body[0], in.gyro_axis_body[1]);
    (void)ts_v3_unit(u, u);
    double w_pred[3], zero[3] = {0, 0, 0};
    ts_m3_t Ji;
    CU_ASSERT_EQUAL_FATAL(ts_m3_inverse(&Ji, &c.inertia_kgm2), TS_OK);
    ts_rosat_ratesel_euler_step(w_pred, &c.inertia_kgm2, &Ji, o.w_body_radps, zero, zero, 0.1);
    double u_before = ts_v3_dot(u, w_pred);
    double w2[3]; /* truth changes along u by 1e-4 rad/s: invisible */
    ts_v3_axpy(w2, 1e-4, u, w);
    for (int i = 0; i < 2; i++)
        in.gyro_rate_radps[i] = ts_v3_dot(in.gyro_axis_body[i], w2);
    ts_v3_copy(m->dir_b, u);
    ts_v3_axpy(m->w_body_radps, -ts_v3_dot(u, w2), u, w2);
    CU_ASSERT_EQUAL(ts_rosat_ratesel_step(&s, &c, 200000, &in, &o), TS_OK);
    TS_ASSERT_NEAR(ts_v3_dot(u, o.w_body_radps), u_before, 1e-11);
    /* the observed plane still follows the measurements */
    double d[3];
    ts_v3_sub(d, o.w_body_radps, w2);
    TS_ASSERT_NEAR(ts_v3_norm(d), 1e-4, 1e-8);
    /* not fresh: the magnetometer axes follow the prior, the gyro axes the gyros */
    m->fresh = false;
    CU_ASSERT_EQUAL(ts_rosat_ratesel_step(&s, &c, 300000, &in, &o), TS_OK);
    TS_ASSERT_NEAR(ts_v3_dot(in.gyro_axis_body[0], o.w_body_radps), in.gyro_rate_radps[0], 1e-8);
}

static void test_euler_step(void)
{
    /* torque about a principal axis, rate along it: w_z(t) = w0 + T t / J_z exactly */
    ts_m3_t J, Ji;
    ts_m3_identity(&J);
    J.m[0][0] = 1000;
    J.m[1][1] = 2000;
    J.m[2][2] = 3000;
    CU_ASSERT_EQUAL_FATAL(ts_m3_inverse(&Ji, &J), TS_OK);
    double w[3] = {0, 0, 1e-3}, T[3] = {0, 0, 0.3}, h[3] = {0, 0, 0}, out[3];
    ts_rosat_ratesel_euler_step(out, &J, &Ji, w, T, h, 0.1);
    TS_ASSERT_NEAR(out[2], 1e-3 + 0.3 * 0.1 / 3000.0, 1e-15);
    TS_ASSERT_NEAR(out[0], 0.0, 1e-18);
    /* gyroscopic coupling with wheel momentum: w = wx x, h = hz z -> J_y dw_y/dt = wx hz */
    double w1[3] = {1e-3, 0, 0}, h1[3] = {0, 0, 20.0}, T0[3] = {0, 0, 0};
    ts_rosat_ratesel_euler_step(out, &J, &Ji, w1, T0, h1, 0.1);
    TS_ASSERT_NEAR(out[1], 1e-3 * 20.0 * 0.1 / 2000.0, 1e-10);
}

int main(void)
{
    static const ts_test_case_t cases[] = {
        {"every rate-source transition, hysteresis, log", test_every_transition},
        {"non-finite inputs and bad config", test_nonfinite_inputs},
        {"rate composition and the unobserved axis", test_composition},
        {"Euler step (hand integration)", test_euler_step},
    };
    return TS_RUN_SUITE("rosat_ratesel", cases);
}
