/* Spin-plane coil switching (Table 1, hysteresis, eqs 10-12), spin-rate autonomy and the
 * spin-axis manoeuvre executor. Expected values come from the paper's Table 1 and eqs 9-12
 * evaluated here by hand formulas, and from the digest's independent brute-force vector. */
#include <stdlib.h>
#include <string.h>
#include "topspin/codec.h"
#include "topspin/exec.h" /* TS_TC_MAX_DATA: the block TC must fit a telecommand */
#include "topspin/math.h"
#include "topspin/spincoil.h"
#include "ts_test.h"

static const double MG = TS_SPINCOIL_NANOTESLA_PER_MILLIGAUSS;
static const double RPM = TS_TWO_PI / 60.0;

static ts_spincoil_switch_config_t scd2_switch(bool lead)
{
    ts_spincoil_switch_config_t c = {
        {0, 0, 1}, {{1, 0, 0}, {0, 1, 0}}, 4.0, 120 * MG, 60 * MG, lead, 100000,
    };
    return c;
}

/* Field seen in body axes when the coil (body x) sits at angle theta in the paper's frame of
 * eq 8 (X along the in-plane field): B_body = Rz(-theta) (Bx, 0, Bz). */
static void field_at(double b[3], double theta, double bx, double bz)
{
    ts_v3_set(b, bx * cos(theta), -bx * sin(theta), bz);
}

/* Table 1 of Carrara & Guedes, transcribed (spin up column; spin down is its negative). */
static int table1_spin_up(double th, double th_on, double th_off)
{
    if (th < th_on)
        return 0;
    if (th < TS_PI - th_off)
        return -1;
    if (th < TS_PI + th_on)
        return 0;
    if (th < TS_TWO_PI - th_off)
        return +1;
    return 0;
}

static void test_table1_polarity(void)
{
    const double bx = 300 * MG, bz = 200 * MG;
    const double th_on = asin(120.0 / 300.0), th_off = asin(60.0 / 300.0); /* eqs 9a, 9b */
    for (int dir = -1; dir <= 1; dir += 2) {
        ts_spincoil_switch_config_t c = scd2_switch(false);
        ts_spincoil_switch_state_t s;
        CU_ASSERT_EQUAL_FATAL(ts_spincoil_switch_init(&s, &c), TS_OK);
        int mismatches = 0, checked = 0;
        for (int rev = 0; rev < 2; rev++) {
            for (int k = 0; k < 7200; k++) {
                double th = (k + 0.5) * TS_TWO_PI / 7200.0; /* never exactly on a boundary */
                ts_spincoil_switch_input_t in = {true, {0}, true, (int8_t)dir, false, 0};
                field_at(in.b_body_nT, th, bx, bz);
                ts_spincoil_switch_output_t out;
                CU_ASSERT_EQUAL(ts_spincoil_switch_step(&s, &c, 0, &in, &out), TS_OK);
                int want = dir * table1_spin_up(th, th_on, th_off);
                /* samples within one step of a switching angle may differ by one sample */
                double step = TS_TWO_PI / 7200.0;
                bool near = fabs(th - th_on) < step || fabs(th - (TS_PI - th_off)) < step ||
                            fabs(th - (TS_PI + th_on)) < step ||
                            fabs(th - (TS_TWO_PI - th_off)) < step;
                if (!near) {
                    checked++;
                    mismatches += out.polarity != want;
                    TS_ASSERT_NEAR(out.dipole_Am2[TS_SPINCOIL_COIL_MAIN], 4.0 * want, 0);
                    TS_ASSERT_NEAR(out.dipole_Am2[TS_SPINCOIL_COIL_BACKUP], 0, 0);
                }
            }
        }
        CU_ASSERT(checked > 14000);
        CU_ASSERT_EQUAL(mismatches, 0);
    }
}

/* Mean torque over one revolution, brute force (torque integrated over each hold interval with
 * the exact integrals of sin and cos), for a switch sampled n times per revolution. */
static void mean_torque(ts_spincoil_switch_config_t *c, double bx, double bz, int n, double phase0,
                        bool rot_lead, double t_mean[3])
{
    const double w = TS_TWO_PI / (n * (double)c->sample_us * 1e-6); /* n samples per turn */
    ts_spincoil_switch_state_t s;
    (void)ts_spincoil_switch_init(&s, c);
    double acc[3] = {0, 0, 0};
    const double dth = TS_TWO_PI / n;
    for (int rev = 0; rev < 3; rev++) {
        for (int k = 0; k < n; k++) {
            double th = phase0 + k * dth;
            ts_spincoil_switch_input_t in = {true, {0}, true, 1, rot_lead, w};
            field_at(in.b_body_nT, th, bx, bz);
            ts_spincoil_switch_output_t out;
            (void)ts_spincoil_switch_step(&s, c, 0, &in, &out);
            if (rev < 2)
                continue; /* settle the hysteresis memory first */
            /* in the paper's frame, m = nu m_s (cos th, sin th, 0), B = (bx, 0, bz) in tesla:
             * T = m x B = nu m_s (sin th bz, -cos th bz, -sin th bx); integrate over [th, th+d] */
            double nu_ms = out.dipole_Am2[TS_SPINCOIL_COIL_MAIN];
            double ic = sin(th + dth) - sin(th), is = cos(th) - cos(th + dth);
            acc[0] += nu_ms * is * bz * 1e-9;
            acc[1] += -nu_ms * ic * bz * 1e-9;
            acc[2] += -nu_ms * is * bx * 1e-9;
        }
    }
    for (int i = 0; i < 3; i++)
        t_mean[i] = acc[i] / TS_TWO_PI;
}

static void test_mean_torque_eqs_10_12(void)
{
    /* digest s3(e) test vector: Bx 300 mG, Bz 200 mG -> (-4.8289e-5, -5.0930e-6, +7.2434e-5) N m
     * with Table 1 "spin up", found there by an independent brute-force integration */
    ts_spincoil_switch_config_t c = scd2_switch(false);
    double t[3];
    mean_torque(&c, 300 * MG, 200 * MG, 200000, 1e-7, false, t);
    const double th_on = asin(0.4), th_off = asin(0.2), ms = 4.0, bx = 3e-5, bz = 2e-5;
    double tz = ms * bx * (cos(th_on) + cos(th_off)) / TS_PI;  /* eq 12 */
    double tx = -ms * bz * (cos(th_on) + cos(th_off)) / TS_PI; /* eq 10 */
    double ty = -ms * bz * (sin(th_on) - sin(th_off)) / TS_PI; /* eq 11 */
    TS_ASSERT_NEAR(tz, 7.2434e-5, 1e-9);                       /* digest numbers */
    TS_ASSERT_NEAR(tx, -4.8289e-5, 1e-9);
    TS_ASSERT_NEAR(ty, -5.0930e-6, 1e-10);
    /* Our body frame spins about +z, so the coil angle grows with time and spin up is T_z > 0,
     * the paper's eq 12; eqs 10, 11 are the transverse components in the same frame. */
    TS_ASSERT_NEAR(t[2], tz, 2e-9);
    TS_ASSERT_NEAR(t[0], tx, 2e-9);
    TS_ASSERT_NEAR(t[1], ty, 2e-9);
}

/* Sampled switching: torque lost against eq 12, averaged over the sampling phase. */
static double sampled_loss(int lead, double rpm, double rate_hz)
{
    ts_spincoil_switch_config_t c = scd2_switch(lead != 0);
    c.sample_us = (ts_time_us_t)llround(1e6 / rate_hz);
    int n = (int)lround(60.0 / rpm * rate_hz); /* samples per revolution (integer: phase scan) */
    double tz_ideal = 4.0 * 3e-5 * (cos(asin(0.4)) + cos(asin(0.2))) / TS_PI;
    double sum = 0;
    const int phases = 16;
    for (int p = 0; p < phases; p++) {
        double t[3];
        mean_torque(&c, 300 * MG, 200 * MG, n, (p + 0.5) / phases * TS_TWO_PI / n, lead == 2, t);
        sum += t[2];
    }
    return 1.0 - sum / phases / tz_ideal;
}

static void test_sampling_loss_and_lead(void)
{
    /* Hand estimate (docs/spincoil.md s3): without lead each edge is late by a delay uniform in
     * [0, a], a = w dt; loss = 1 - [sin(on + a) - sin(on) + sin(off) - sin(off - a)] / (a S),
     * S = cos(on) + cos(off). 30 rpm sampled at 10 Hz: a = pi/10. */
    double a = TS_PI / 10, on = asin(0.4), off = asin(0.2), S = cos(on) + cos(off);
    double loss_hand = 1.0 - (sin(on + a) - sin(on) + sin(off) - sin(off - a)) / (a * S);
    double loss_nolead = sampled_loss(0, 30, 10);
    TS_ASSERT_NEAR(loss_nolead, loss_hand, 0.004);
    CU_ASSERT(loss_nolead > 0.02);
    /* the half-sample lead centres the delay: second-order loss, below 1 % */
    double loss_lead = sampled_loss(1, 30, 10);
    CU_ASSERT(fabs(loss_lead) < 0.01);
    CU_ASSERT(fabs(loss_lead) < 0.3 * loss_nolead);
    double loss_rot = sampled_loss(2, 30, 10); /* field turned half a sample ahead */
    CU_ASSERT(fabs(loss_rot) < 0.01);
}

/* Near the gate, B_perp just below B_on: the ideal electronics never switch (eq 9a has no
 * solution). The linear extrapolation overshoots the peak and switches; the rotation does not. */
static void test_lead_near_threshold(void)
{
    for (int lead = 1; lead <= 2; lead++) {
        ts_spincoil_switch_config_t c = scd2_switch(true);
        double t[3];
        mean_torque(&c, 118 * MG, 200 * MG, 20, 0.37, lead == 2, t);
        if (lead == 1) {
            CU_ASSERT(t[2] > 0); /* spurious activations */
        } else {
            TS_ASSERT_NEAR(t[2], 0, 0);
        }
    }
}

static void test_hysteresis_sequence(void)
{
    ts_spincoil_switch_config_t c = scd2_switch(false);
    ts_spincoil_switch_state_t s;
    CU_ASSERT_EQUAL_FATAL(ts_spincoil_switch_init(&s, &c), TS_OK);
    /* b along the control axis of the main coil (z x x = +y) */
    const double seq_mG[] = {0, 119.9, 120.0, 61, 60.0, 59.9, 100, -119, -125, -70, 30, 130};
    const int want[] = {0, 0, 1, 1, 1, 0, 0, 0, -1, -1, 0, 1};
    for (size_t i = 0; i < sizeof seq_mG / sizeof seq_mG[0]; i++) {
        ts_spincoil_switch_input_t in = {true, {0, seq_mG[i] * MG, 5000}, true, 1, false, 0};
        ts_spincoil_switch_output_t out;
        CU_ASSERT_EQUAL(ts_spincoil_switch_step(&s, &c, 0, &in, &out), TS_OK);
        if (out.polarity != want[i])
            fprintf(stderr, "  step %zu: b %.1f mG polarity %d, want %d\n", i, seq_mG[i],
                    out.polarity, want[i]);
        CU_ASSERT_EQUAL(out.polarity, want[i]);
    }
    CU_ASSERT_EQUAL(s.activations, 3);
    /* a jump through zero between two samples (coarse sampling) re-arms with the new sign */
    ts_spincoil_switch_input_t in = {true, {0, -200 * MG, 0}, true, 1, false, 0};
    ts_spincoil_switch_output_t out;
    (void)ts_spincoil_switch_step(&s, &c, 0, &in, &out);
    CU_ASSERT_EQUAL(out.polarity, -1);
}

static void test_invalid_and_disabled(void)
{
    ts_spincoil_switch_config_t c = scd2_switch(true);
    ts_spincoil_switch_state_t s;
    CU_ASSERT_EQUAL_FATAL(ts_spincoil_switch_init(&s, &c), TS_OK);
    ts_spincoil_switch_input_t in = {true, {0, 200 * MG, 0}, true, 1, false, 0};
    ts_spincoil_switch_output_t out;
    (void)ts_spincoil_switch_step(&s, &c, 0, &in, &out);
    CU_ASSERT_EQUAL(out.polarity, 1);
    in.b_body_nT[1] = NAN;
    CU_ASSERT_EQUAL(ts_spincoil_switch_step(&s, &c, 0, &in, &out), TS_ERR_INVALID_INPUT);
    CU_ASSERT_EQUAL(out.polarity, 0);
    TS_ASSERT_NEAR(out.dipole_Am2[0], 0, 0);
    in.b_body_nT[1] = 200 * MG;
    in.valid = false;
    CU_ASSERT_EQUAL(ts_spincoil_switch_step(&s, &c, 0, &in, &out), TS_OK);
    CU_ASSERT_EQUAL(out.polarity, 0);
    in.valid = true;
    in.direction = 0;
    CU_ASSERT_EQUAL(ts_spincoil_switch_step(&s, &c, 0, &in, &out), TS_ERR_INVALID_INPUT);
    in.direction = 1;
    in.enable = false;
    CU_ASSERT_EQUAL(ts_spincoil_switch_step(&s, &c, 0, &in, &out), TS_OK);
    CU_ASSERT_EQUAL(out.polarity, 0);
    /* bad configurations */
    ts_spincoil_switch_config_t bad = c;
    bad.b_off_nT = bad.b_on_nT;
    CU_ASSERT_EQUAL(ts_spincoil_switch_init(&s, &bad), TS_ERR_ARG);
    bad = c;
    ts_v3_set(bad.coil_axis_body[1], 0, 0, 1); /* along the spin axis: no spin torque */
    CU_ASSERT_EQUAL(ts_spincoil_switch_init(&s, &bad), TS_ERR_ARG);
    CU_ASSERT_EQUAL(ts_spincoil_switch_select(&s, 2), TS_ERR_RANGE);
}

/* Physics check, independent of Table 1: the commanded dipole always torques the spin the
 * requested way, for both coils, both directions, both spin senses and random fields. */
static void test_torque_sign_all_coils(void)
{
    srand(7);
    for (int spin = -1; spin <= 1; spin += 2) {
        ts_spincoil_switch_config_t c = scd2_switch(false);
        ts_v3_set(c.spin_axis_body, 0, 0, spin);
        for (uint8_t coil = 0; coil < 2; coil++) {
            for (int dir = -1; dir <= 1; dir += 2) {
                int on_count = 0;
                for (int k = 0; k < 500; k++) {
                    ts_spincoil_switch_state_t s;
                    (void)ts_spincoil_switch_init(&s, &c);
                    (void)ts_spincoil_switch_select(&s, coil);
                    ts_spincoil_switch_input_t in = {true, {0}, true, (int8_t)dir, false, 0};
                    for (int i = 0; i < 3; i++)
                        in.b_body_nT[i] = 40000.0 * (2.0 * rand() / RAND_MAX - 1.0);
                    ts_spincoil_switch_output_t out;
                    (void)ts_spincoil_switch_step(&s, &c, 0, &in, &out);
                    double m[3], t[3];
                    ts_v3_scale(m, out.dipole_Am2[coil], c.coil_axis_body[coil]);
                    TS_ASSERT_NEAR(out.dipole_Am2[1 - coil], 0, 0);
                    ts_v3_cross(t, m, in.b_body_nT);
                    double t_spin = ts_v3_dot(t, c.spin_axis_body);
                    if (out.polarity != 0) {
                        on_count++;
                        CU_ASSERT(t_spin * dir > 0);
                    }
                }
                CU_ASSERT(on_count > 100);
            }
        }
    }
}

static void test_autonomy(void)
{
    ts_spincoil_auto_config_t c = {28 * RPM, 32 * RPM};
    ts_spincoil_auto_state_t s;
    CU_ASSERT_EQUAL_FATAL(ts_spincoil_auto_init(&s, &c), TS_OK);
    const double rpm[] = {30, 28.01, 27.99, 29, 31.99, 32.0, 31, 27.5};
    const bool want[] = {false, false, true, true, true, false, false, true};
    for (size_t i = 0; i < sizeof rpm / sizeof rpm[0]; i++) {
        ts_spincoil_auto_input_t in = {true, rpm[i] * RPM};
        ts_spincoil_auto_output_t out;
        CU_ASSERT_EQUAL(ts_spincoil_auto_step(&s, &c, 0, &in, &out), TS_OK);
        CU_ASSERT_EQUAL(out.enable, want[i]);
        CU_ASSERT_EQUAL(out.direction, 1);
    }
    /* invalid rate: inhibited, memory kept; valid again at 30 rpm: still spinning up */
    ts_spincoil_auto_input_t bad = {false, 0};
    ts_spincoil_auto_output_t out;
    (void)ts_spincoil_auto_step(&s, &c, 0, &bad, &out);
    CU_ASSERT(!out.enable);
    CU_ASSERT(out.inhibited);
    bad.rate_valid = true;
    bad.rate_radps = NAN;
    CU_ASSERT_EQUAL(ts_spincoil_auto_step(&s, &c, 0, &bad, &out), TS_ERR_INVALID_INPUT);
    CU_ASSERT(!out.enable);
    ts_spincoil_auto_input_t ok = {true, 30 * RPM};
    (void)ts_spincoil_auto_step(&s, &c, 0, &ok, &out);
    CU_ASSERT(out.enable);
    /* modes by telecommand */
    s.mode = TS_SPINCOIL_AUTO_DOWN;
    (void)ts_spincoil_auto_step(&s, &c, 0, &bad, &out);
    CU_ASSERT(out.enable);
    CU_ASSERT_EQUAL(out.direction, -1);
    s.mode = TS_SPINCOIL_AUTO_OFF;
    (void)ts_spincoil_auto_step(&s, &c, 0, &ok, &out);
    CU_ASSERT(!out.enable);
    ts_spincoil_auto_config_t inv = {32 * RPM, 28 * RPM};
    CU_ASSERT_EQUAL(ts_spincoil_auto_config_check(&inv), TS_ERR_RANGE);
    CU_ASSERT_EQUAL(ts_spincoil_auto_init(&s, &inv), TS_ERR_ARG);
}

/* The manoeuvre executor takes its commands through its input (issue 20). */
static ts_status_t mnv_block(ts_spincoil_mnv_state_t *s, const ts_spincoil_mnv_config_t *c,
                             ts_time_us_t t, uint16_t id, const ts_spincoil_mnv_entry_t *e,
                             uint8_t n)
{
    ts_spincoil_mnv_input_t in;
    memset(&in, 0, sizeof in);
    in.cmd = TS_SPINCOIL_MNV_CMD_BLOCK;
    in.id = id;
    in.n = n;
    if (n <= TS_SPINCOIL_MNV_BLOCK_MAX)
        memcpy(in.entries, e, n * sizeof e[0]);
    ts_spincoil_mnv_output_t out;
    return ts_spincoil_mnv_step(s, c, t, &in, &out);
}

static ts_status_t mnv_segment(ts_spincoil_mnv_state_t *s, const ts_spincoil_mnv_config_t *c,
                               ts_time_us_t t, uint16_t id, int8_t u, uint32_t dur_s)
{
    const ts_spincoil_mnv_entry_t e = {u, dur_s};
    return mnv_block(s, c, t, id, &e, 1);
}

static ts_status_t mnv_step(ts_spincoil_mnv_state_t *s, const ts_spincoil_mnv_config_t *c,
                            ts_time_us_t t, uint8_t cmd, ts_spincoil_mnv_output_t *out)
{
    ts_spincoil_mnv_input_t in;
    memset(&in, 0, sizeof in);
    in.cmd = cmd;
    return ts_spincoil_mnv_step(s, c, t, &in, out);
}

static void test_maneuver_segments(void)
{
    ts_spincoil_mnv_config_t c = {12.0, 24 * 3600 * TS_US_PER_S};
    ts_spincoil_mnv_state_t s;
    CU_ASSERT_EQUAL_FATAL(ts_spincoil_mnv_init(&s, &c), TS_OK);
    ts_spincoil_mnv_output_t out;
    CU_ASSERT_EQUAL(mnv_segment(&s, &c, 1000, 7, -1, 600), TS_OK);
    (void)mnv_step(&s, &c, 1000 + 599 * TS_US_PER_S, TS_SPINCOIL_MNV_CMD_NONE, &out);
    CU_ASSERT(out.active);
    TS_ASSERT_NEAR(out.dipole_Am2, -12.0, 0);
    (void)mnv_step(&s, &c, 1000 + 600 * TS_US_PER_S, TS_SPINCOIL_MNV_CMD_NONE, &out);
    CU_ASSERT(!out.active);
    TS_ASSERT_NEAR(out.dipole_Am2, 0, 0);
    CU_ASSERT_EQUAL(s.segments_done, 1);
    CU_ASSERT_EQUAL(mnv_segment(&s, &c, 0, 7, 2, 10), TS_ERR_RANGE);
    CU_ASSERT_EQUAL(mnv_segment(&s, &c, 0, 7, 1, 0), TS_ERR_RANGE);
    CU_ASSERT_EQUAL(mnv_segment(&s, &c, 0, 7, 1, 24 * 3600 + 1), TS_ERR_RANGE);
    CU_ASSERT_EQUAL(mnv_segment(&s, &c, 0, 8, 1, 100), TS_OK);
    (void)mnv_step(&s, &c, 1, TS_SPINCOIL_MNV_CMD_ABORT, &out);
    CU_ASSERT(!out.active);
    CU_ASSERT_EQUAL(s.aborts, 1);
    /* telecommand data */
    uint8_t d[TS_SPINCOIL_TC_MNV_SEGMENT_LEN];
    ts_spincoil_tc_mnv_segment_encode(d, 0x1234, -1, 3600);
    CU_ASSERT_EQUAL(d[0], 0x12);
    CU_ASSERT_EQUAL(d[2], 0xFF);
    CU_ASSERT_EQUAL(d[6], 0x10); /* 3600 = 0x00000E10 */
    uint16_t id;
    int8_t u;
    uint32_t dur;
    CU_ASSERT_EQUAL(ts_spincoil_tc_mnv_segment_decode(d, sizeof d, &id, &u, &dur), TS_OK);
    CU_ASSERT_EQUAL(id, 0x1234);
    CU_ASSERT_EQUAL(u, -1);
    CU_ASSERT_EQUAL(dur, 3600);
    d[2] = 5;
    CU_ASSERT_EQUAL(ts_spincoil_tc_mnv_segment_decode(d, sizeof d, &id, &u, &dur), TS_ERR_RANGE);
    CU_ASSERT_EQUAL(ts_spincoil_tc_mnv_segment_decode(d, 6, &id, &u, &dur), TS_ERR_ARG);
}

static void test_maneuver_blocks(void)
{
    ts_spincoil_mnv_config_t c = {12.0, 24 * 3600 * TS_US_PER_S};
    ts_spincoil_mnv_state_t s;
    (void)ts_spincoil_mnv_init(&s, &c);
    const ts_spincoil_mnv_entry_t e[3] = {{1, 100}, {0, 50}, {-1, 200}};
    uint8_t d[TS_TC_MAX_DATA];
    size_t len = ts_spincoil_tc_mnv_block_encode(d, 5, e, 3);
    CU_ASSERT_EQUAL(len, 18); /* 3 + 5 * 3 */
    CU_ASSERT_EQUAL(d[2], 3);
    CU_ASSERT_EQUAL(d[8], 0x00);  /* entry 1 polarity */
    CU_ASSERT_EQUAL(d[13], 0xFF); /* entry 2 polarity */
    uint16_t id;
    uint8_t n;
    ts_spincoil_mnv_entry_t back[TS_SPINCOIL_MNV_BLOCK_MAX];
    CU_ASSERT_EQUAL(ts_spincoil_tc_mnv_block_decode(d, len, &id, back, &n), TS_OK);
    CU_ASSERT_EQUAL(n, 3);
    CU_ASSERT_EQUAL(back[2].duration_s, 200);
    CU_ASSERT_EQUAL(ts_spincoil_tc_mnv_block_decode(d, len - 1, &id, back, &n), TS_ERR_ARG);
    CU_ASSERT_EQUAL(ts_spincoil_tc_mnv_block_encode(d, 5, e, 0), 0);
    CU_ASSERT_EQUAL(ts_spincoil_tc_mnv_block_encode(d, 5, e, TS_SPINCOIL_MNV_BLOCK_MAX + 1), 0);
    CU_ASSERT(TS_SPINCOIL_TC_MNV_BLOCK_LEN(TS_SPINCOIL_MNV_BLOCK_MAX) <= TS_TC_MAX_DATA);
    /* execution: +1 for 100 s, off 50 s, -1 for 200 s, contiguous from t = 0 */
    CU_ASSERT_EQUAL(mnv_block(&s, &c, 0, 5, e, 3), TS_OK);
    const struct {
        double t_s;
        int u;
        bool active;
        uint8_t remaining;
    } want[] = {{0, 1, true, 2},    {99.9, 1, true, 2},   {100, 0, true, 1}, {149.9, 0, true, 1},
                {150, -1, true, 0}, {349.9, -1, true, 0}, {350, 0, false, 0}};
    for (size_t i = 0; i < sizeof want / sizeof want[0]; i++) {
        ts_spincoil_mnv_output_t out;
        (void)mnv_step(&s, &c, (ts_time_us_t)llround(want[i].t_s * 1e6), TS_SPINCOIL_MNV_CMD_NONE,
                       &out);
        CU_ASSERT_EQUAL(out.polarity, want[i].u);
        CU_ASSERT_EQUAL(out.active, want[i].active);
        CU_ASSERT_EQUAL(ts_spincoil_mnv_remaining(&s), want[i].remaining);
    }
    CU_ASSERT_EQUAL(s.segments_done, 3);
    /* a block with one bad entry is refused whole */
    const ts_spincoil_mnv_entry_t bad[2] = {{1, 100}, {2, 100}};
    CU_ASSERT_EQUAL(mnv_block(&s, &c, 0, 6, bad, 2), TS_ERR_RANGE);
    CU_ASSERT_EQUAL(s.id, 5);
}

static void put2(uint8_t d[8], float a, float b)
{
    (void)ts_put_f32(d, a);
    (void)ts_put_f32(&d[4], b);
}

/* Issue 20: each part's telecommand handler checks its values itself (a refused one changes
 * nothing) and takes only its own opcodes. */
static void test_part_tc_handlers(void)
{
    uint8_t d[TS_TC_MAX_DATA] = {0};
    ts_spincoil_auto_config_t ac = {28 * RPM, 32 * RPM};
    ts_spincoil_auto_state_t as;
    CU_ASSERT_EQUAL_FATAL(ts_spincoil_auto_init(&as, &ac), TS_OK);
    as.active = true;
    d[0] = TS_SPINCOIL_AUTO_MODE_COUNT;
    CU_ASSERT_EQUAL(ts_spincoil_auto_tc(&as, &ac, 0, TS_SPINCOIL_TC_SET_MODE, d, 1), TS_ERR_RANGE);
    CU_ASSERT(as.mode == TS_SPINCOIL_AUTO_AUTO && as.active);
    d[0] = TS_SPINCOIL_AUTO_DOWN;
    CU_ASSERT_EQUAL(ts_spincoil_auto_tc(&as, &ac, 0, TS_SPINCOIL_TC_SET_MODE, d, 1), TS_OK);
    CU_ASSERT(as.mode == TS_SPINCOIL_AUTO_DOWN && !as.active);
    put2(d, 32.0f, 28.0f); /* on above off */
    CU_ASSERT_EQUAL(ts_spincoil_auto_tc(&as, &ac, 0, TS_SPINCOIL_TC_SET_RATE_LIMITS, d, 8),
                    TS_ERR_RANGE);
    CU_ASSERT_EQUAL(ac.on_below_radps, 28 * RPM);
    put2(d, 20.0f, 25.0f);
    CU_ASSERT_EQUAL(ts_spincoil_auto_tc(&as, &ac, 0, TS_SPINCOIL_TC_SET_RATE_LIMITS, d, 8), TS_OK);
    TS_ASSERT_NEAR(ac.on_below_radps, 20.0 * TS_TWO_PI / 60.0, 1e-15);
    TS_ASSERT_NEAR(ac.off_above_radps, 25.0 * TS_TWO_PI / 60.0, 1e-15);
    CU_ASSERT_EQUAL(ts_spincoil_auto_tc(&as, &ac, 0, TS_SPINCOIL_TC_SELECT_COIL, d, 1),
                    TS_ERR_UNKNOWN_OPCODE);

    ts_spincoil_switch_config_t sc = scd2_switch(true);
    ts_spincoil_switch_state_t ss;
    CU_ASSERT_EQUAL_FATAL(ts_spincoil_switch_init(&ss, &sc), TS_OK);
    d[0] = TS_SPINCOIL_N_PLANE_COILS;
    CU_ASSERT_EQUAL(ts_spincoil_switch_tc(&ss, &sc, 0, TS_SPINCOIL_TC_SELECT_COIL, d, 1),
                    TS_ERR_RANGE);
    CU_ASSERT_EQUAL(ss.coil, TS_SPINCOIL_COIL_MAIN);
    d[0] = 1;
    CU_ASSERT_EQUAL(ts_spincoil_switch_tc(&ss, &sc, 0, TS_SPINCOIL_TC_SELECT_COIL, d, 1), TS_OK);
    CU_ASSERT_EQUAL(ss.coil, 1);
    const float bad_gate[][2] = {{50.0f, 60.0f}, {1001.0f, 60.0f}, {100.0f, 0.0f}};
    for (size_t i = 0; i < 3; i++) {
        put2(d, bad_gate[i][0], bad_gate[i][1]);
        CU_ASSERT_EQUAL(ts_spincoil_switch_tc(&ss, &sc, 0, TS_SPINCOIL_TC_SET_GATE, d, 8),
                        TS_ERR_RANGE);
        CU_ASSERT(sc.b_on_nT == 120 * MG && sc.b_off_nT == 60 * MG);
    }
    put2(d, 100.0f, 50.0f);
    CU_ASSERT_EQUAL(ts_spincoil_switch_tc(&ss, &sc, 0, TS_SPINCOIL_TC_SET_GATE, d, 8), TS_OK);
    CU_ASSERT(sc.b_on_nT == 100 * MG && sc.b_off_nT == 50 * MG);

    ts_spincoil_mnv_config_t mc = {12.0, INT64_C(86400) * TS_US_PER_S};
    ts_spincoil_mnv_state_t ms;
    ts_spincoil_mnv_output_t mo;
    CU_ASSERT_EQUAL_FATAL(ts_spincoil_mnv_init(&ms, &mc), TS_OK);
    ts_spincoil_tc_mnv_segment_encode(d, 7, 2, 60); /* polarity 2 */
    CU_ASSERT_EQUAL(ts_spincoil_mnv_tc(&ms, &mc, 0, TS_SPINCOIL_TC_MNV_SEGMENT, d,
                                       TS_SPINCOIL_TC_MNV_SEGMENT_LEN, &mo),
                    TS_ERR_RANGE);
    CU_ASSERT(!ms.active && ms.id == 0);
    ts_spincoil_tc_mnv_segment_encode(d, 7, -1, 60);
    CU_ASSERT_EQUAL(ts_spincoil_mnv_tc(&ms, &mc, 0, TS_SPINCOIL_TC_MNV_SEGMENT, d,
                                       TS_SPINCOIL_TC_MNV_SEGMENT_LEN, &mo),
                    TS_OK);
    CU_ASSERT(ms.active && ms.id == 7 && mo.polarity == -1 && mo.dipole_Am2 == -12.0);
    CU_ASSERT_EQUAL(ts_spincoil_mnv_tc(&ms, &mc, 1, TS_SPINCOIL_TC_MNV_ABORT, d, 0, &mo), TS_OK);
    CU_ASSERT(!ms.active && mo.dipole_Am2 == 0.0 && ms.aborts == 1);
    CU_ASSERT_EQUAL(ts_spincoil_mnv_tc(&ms, &mc, 1, TS_SPINCOIL_TC_SET_MODE, d, 1, &mo),
                    TS_ERR_UNKNOWN_OPCODE);
}

int main(void)
{
    static const ts_test_case_t cases[] = {
        {"table 1 polarity (spin up and down)", test_table1_polarity},
        {"mean torque = eqs 10-12 (digest vector)", test_mean_torque_eqs_10_12},
        {"sampling loss vs hand formula, lead", test_sampling_loss_and_lead},
        {"lead near the gate threshold", test_lead_near_threshold},
        {"hysteresis 120/60 mG sequence", test_hysteresis_sequence},
        {"invalid input, disabled, bad config", test_invalid_and_disabled},
        {"torque sign, both coils and spins", test_torque_sign_all_coils},
        {"28/32 rpm autonomy", test_autonomy},
        {"manoeuvre segments and TC data", test_maneuver_segments},
        {"manoeuvre blocks: TC data and execution", test_maneuver_blocks},
        {"telecommand handler of each part", test_part_tc_handlers},
    };
    return TS_RUN_SUITE("spincoil_coil", cases);
}
