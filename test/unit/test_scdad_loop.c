/* Closed loop of the SCD spin-axis attitude module on synthetic geometry (issue 18 part 4):
 * SCD1-like orbit (760 km circular, 25 deg), tilted dipole field (the truth carries 150-190 nT
 * the onboard model lacks), Sun moving on the ecliptic with cylindrical eclipses, the angular
 * momentum integrated under SCD1's residual dipole (-0.65 A m^2 along the axis) and eddy torque
 * (p = 500 m^4/ohm, I_z 13.4 kg m^2; scd1-decay.ini), 90 rpm; 2 Hz magnetometer with SCD1's
 * biases (x -16 mG, y 55 mG, z random per pass), 0.5 mG noise, 40 mG spikes; 1-degree DSS.
 * Chain: mag set fit -> field sign -> Newton-Raphson magnetic aspect, sun aspect per pass ->
 * EKF; Shuster's solution per set with the EKF axis as the prior. Figures printed, and written
 * as the bench part when TS_SCDAD_BENCH_JSON names a file. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "topspin/codec.h"
#include "topspin/scdad.h"
#include "ts_test.h"

#define DEG (TS_PI / 180.0)
#define RPM (TS_TWO_PI / 60.0)
#define MG 1e-7 /* tesla per mG */

static const double RE = 6371.2e3, MU = 3.986004418e14, B0 = 3.0e-5, WE = 7.2921159e-5;
static const double R_ORB = 6378.137e3 + 760e3, INC = 25.0 * DEG;

static uint32_t rng = 20261222u;
static double urand(void)
{
    rng = rng * 1664525u + 1013904223u;
    return (double)(rng >> 8) / 16777216.0;
}
static double gauss(double s)
{
    double a = 0.0;
    for (int i = 0; i < 12; i++)
        a += urand();
    return (a - 6.0) * s;
}

static void position(double r[3], double t)
{
    const double u = sqrt(MU / (R_ORB * R_ORB * R_ORB)) * t;
    r[0] = R_ORB * cos(u);
    r[1] = R_ORB * sin(u) * cos(INC);
    r[2] = R_ORB * sin(u) * sin(INC);
}

/* tilted dipole (11 deg), rotating with the Earth; model = 1, truth adds a constant 150 nT */
static void field(double B[3], double t, int truth)
{
    double r[3], ru[3];
    position(r, t);
    (void)ts_v3_unit(ru, r);
    const double lam = WE * t + 1.2, tilt = 11.0 * DEG;
    const double m[3] = {-sin(tilt) * cos(lam), -sin(tilt) * sin(lam), -cos(tilt)};
    const double k = B0 * pow(RE / R_ORB, 3.0), mr = ts_v3_dot(m, ru);
    for (int i = 0; i < 3; i++)
        B[i] = k * (3.0 * mr * ru[i] - m[i]) + (truth ? 150e-9 * (i == 1 ? 1.0 : 0.5) : 0.0);
}

static double g_sun_lon0_deg = 280.0; /* ecliptic longitude of the Sun at t = 0 */

static void sun_dir(double s[3], double t)
{
    const double lam = (g_sun_lon0_deg + 0.9856 * t / 86400.0) * DEG, eps = 23.44 * DEG;
    s[0] = cos(lam);
    s[1] = sin(lam) * cos(eps);
    s[2] = sin(lam) * sin(eps);
}

static bool eclipse(double t)
{
    double r[3], s[3];
    position(r, t);
    sun_dir(s, t);
    const double p = ts_v3_dot(r, s);
    double perp[3];
    ts_v3_axpy(perp, -p, s, r);
    return p < 0.0 && ts_v3_norm(perp) < 6378.137e3;
}

/* truth: the angular momentum vector h (inertial) of a nutation-free spin about the principal
 * axis, torques of Carrara & Guedes (digest s3) with SCD1's numbers (sim/scenarios/scd1-decay.ini):
 * residual dipole M_RES along the spin axis, eddy currents T = p (w x B) x B. Written
 * independently of the estimator's RA/Dec laws; the eddy torque's component normal to the axis
 * (p (w.B) B_perp) is a drift the estimator does not model. */
static const double IZ = 13.4, M_RES = -0.65, P_EDDY = 500.0;
static const double PD_TRUE = -0.65 / 13.4, PE_TRUE = 500.0 / 13.4; /* what the EKF estimates */
static double g_h[3];

static void torque(double T[3], const double h[3], const double B[3])
{
    double a[3], w[3], axb[3], wxb[3], e[3];
    (void)ts_v3_unit(a, h);
    ts_v3_scale(w, 1.0 / IZ, h);
    ts_v3_cross(axb, a, B);
    ts_v3_cross(wxb, w, B);
    ts_v3_cross(e, wxb, B);
    for (int i = 0; i < 3; i++)
        T[i] = M_RES * axb[i] + P_EDDY * e[i];
}

static void h_to_x(double x[3])
{
    const double hn = ts_v3_norm(g_h);
    x[0] = ts_wrap_two_pi(atan2(g_h[1], g_h[0]));
    x[1] = asin(g_h[2] / hn);
    x[2] = hn / IZ;
}

static void truth_step(double x[3], double *psi, double t, double h)
{
    double k1[3], k2[3], k3[3], k4[3], ht[3], B[3];
    field(B, t, 1);
    torque(k1, g_h, B);
    field(B, t + 0.5 * h, 1);
    ts_v3_axpy(ht, 0.5 * h, k1, g_h);
    torque(k2, ht, B);
    ts_v3_axpy(ht, 0.5 * h, k2, g_h);
    torque(k3, ht, B);
    field(B, t + h, 1);
    ts_v3_axpy(ht, h, k3, g_h);
    torque(k4, ht, B);
    const double w0 = x[2];
    for (int i = 0; i < 3; i++)
        g_h[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
    h_to_x(x);
    *psi += 0.5 * h * (w0 + x[2]);
}

static void axis(double a[3], const double x[3])
{
    a[0] = cos(x[1]) * cos(x[0]);
    a[1] = cos(x[1]) * sin(x[0]);
    a[2] = sin(x[1]);
}

typedef struct {
    double err_max_deg, err_final_deg, err_rms_deg, sh_err_med_deg, sh_err_max_deg;
    double drift_rel_err, decay_rel_err, rate_err_rpm;
    unsigned n_err, n_sets, n_fit_ok, n_aspect_ok, n_sh_ok, n_sh_wrong, n_sh_refused, n_sun;
    unsigned n_spikes, n_spikes_rejected;
} figs_t;

static int cmp_d(const void *a, const void *b)
{
    const double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

static double sh_errs[20000];

static void run_loop(figs_t *f, double days, double sun_lon0_deg)
{
    g_sun_lon0_deg = sun_lon0_deg;
    memset(f, 0, sizeof *f);
    static ts_scdad_state_t S;
    ts_scdad_config_t C;
    ts_scdad_config_default(&C);
    CU_ASSERT_EQUAL_FATAL(ts_scdad_init(&S, &C), TS_OK);
    double x[3] = {60.0 * DEG, 35.0 * DEG, 90.0 * RPM}, psi = 0.3;
    axis(g_h, x);
    ts_v3_scale(g_h, IZ * x[2], g_h);
    /* seed: the attitude prediction, 8 deg and 0.5 rpm off */
    uint8_t d[24];
    ts_put_f64(d, x[0] + 7.0 * DEG);
    ts_put_f64(d + 8, x[1] - 4.0 * DEG);
    ts_put_f64(d + 16, x[2] + 0.5 * RPM);
    CU_ASSERT_EQUAL_FATAL(ts_scdad_tc(&S, &C, 0, TS_SCDAD_TC_SEED_AXIS, d, sizeof d), TS_OK);
    const double set_period = 62.0, pass_len = 720.0, dt_truth = 0.5;
    double t = 0.0, zbias = 0.0, next_pass = 0.0;
    unsigned n_sh = 0;
    double se2 = 0.0;
    const double e1[3] = {0, 0, 1};
    while (t < days * 86400.0) {
        /* truth to the set start */
        const double t_set = ceil(t / set_period) * set_period;
        while (t < t_set - 1e-9) {
            const double h = fmin(10.0, t_set - t);
            truth_step(x, &psi, t, h);
            t += h;
        }
        bool new_pass = false;
        if (t >= next_pass) {
            new_pass = true;
            next_pass += pass_len;
            zbias = gauss(20.0); /* z bias varies pass to pass (problem 11) */
        }
        /* the set: 32 samples at 2 Hz */
        ts_scdad_mag_input_t mi;
        ts_scdad_sun_input_t si;
        memset(&mi, 0, sizeof mi);
        memset(&si, 0, sizeof si);
        si.new_pass = new_pass;
        si.n = TS_SCDAD_SET_N;
        uint32_t spikes = 0u;
        for (int k = 0; k < TS_SCDAD_SET_N; k++) {
            double B[3], a[3], e1p[3], e2p[3], s[3];
            field(B, t, 1);
            axis(a, x);
            ts_v3_cross(e1p, a, e1);
            (void)ts_v3_unit(e1p, e1p);
            ts_v3_cross(e2p, a, e1p);
            const double b1 = ts_v3_dot(B, e1p) / MG, b2 = ts_v3_dot(B, e2p) / MG;
            const double b3 = ts_v3_dot(B, a) / MG;
            mi.x[k] = cos(psi) * b1 + sin(psi) * b2 - 16.0 + gauss(0.5);
            mi.y[k] = -sin(psi) * b1 + cos(psi) * b2 + 55.0 + gauss(0.5);
            mi.z[k] = b3 + zbias + gauss(0.5);
            if (urand() < 0.004) {
                mi.x[k] += 40.0;
                spikes |= 1u << k;
                f->n_spikes++;
            }
            sun_dir(s, t);
            const double asp = ts_v3_angle(a, s) / DEG;
            si.word[k] = (uint8_t)floor(asp);
            if (!eclipse(t))
                si.valid_mask |= 1u << k;
            if (k < TS_SCDAD_SET_N - 1) {
                truth_step(x, &psi, t, dt_truth);
                t += dt_truth;
            }
        }
        mi.valid_mask = 0xffffffffu;
        const double t_mid = t - 7.75;
        double Bm[3], bu[3], sun[3], Bp[3], Bd[3];
        field(Bm, t_mid, 0);
        field(Bp, t_mid + 1.0, 0);
        field(Bd, t_mid - 1.0, 0);
        for (int i = 0; i < 3; i++)
            Bd[i] = 0.5 * (Bp[i] - Bd[i]);
        {
            double ae[3];
            axis(ae, S.est.x);
            mi.omega_seed_radps = ts_scdad_apparent_rate(ae, Bm, Bd, S.est.x[2]);
        }
        ts_scdad_mag_output_t mo;
        ts_scdad_sun_output_t so;
        const ts_time_us_t tus = (ts_time_us_t)llround(t_mid * 1e6);
        f->n_sets++;
        const ts_status_t mst = ts_scdad_mag_step(&S.mag, &C.mag, tus, &mi, &mo);
        (void)ts_scdad_sun_step(&S.sun, &C.sun, tus, &si, &so);
        S.sun_out = so;
        (void)ts_v3_unit(bu, Bm);
        sun_dir(sun, t_mid);
        ts_scdad_est_input_t ei;
        memset(&ei, 0, sizeof ei);
        memcpy(ei.b_ref_t, Bm, sizeof Bm);
        memcpy(ei.b_dot_tps, Bd, sizeof Bd);
        memcpy(ei.sun_r, sun, sizeof sun);
        if (mst == TS_OK) {
            f->n_fit_ok++;
            for (int k = 0; k < TS_SCDAD_SET_N; k++)
                if ((mo.rejected[0] & spikes) & (1u << k))
                    f->n_spikes_rejected++;
            const double bp[2] = {mo.amp[0], mo.amp[1]};
            const double sp[2] = {fmax(mo.sigma_amp[0], 0.1), fmax(mo.sigma_amp[1], 0.1)};
            const double bmod = ts_v3_norm(Bm) / MG;
            double th = 0.0, sth = 0.0;
            const double seed = ts_v3_angle(S.est_out.status == TS_OK ? S.est_out.axis_r : bu, bu);
            /* z sign trusted beyond 3 sigma of the per-pass z bias, else the prediction's */
            const int sgn = ts_scdad_aspect_sign(mo.z_mean, 60.0, S.est_out.status == TS_OK, seed);
            if (sgn != 0 && ts_scdad_mag_aspect(bp, sp, (double)sgn, 0.0, bmod, 0.01 * bmod, seed,
                                                20u, 1e-9, &th, &sth, NULL) == TS_OK) {
                f->n_aspect_ok++;
                ei.have_mag = true;
                ei.mag_aspect_rad = th;
                ei.sigma_mag_rad = fmax(sth, 0.3 * DEG);
                S.mag_aspect_rad = th;
                S.sigma_mag_rad = ei.sigma_mag_rad;
                /* Shuster: W1 at spin phase 0, prior = the EKF axis */
                ts_scdad_att_input_t ai;
                memset(&ai, 0, sizeof ai);
                ts_v3_set(ai.w1_b, sin(th), 0.0, cos(th));
                memcpy(ai.v1_r, bu, sizeof bu);
                memcpy(ai.v2_r, sun, sizeof sun);
                ts_v3_set(ai.s2_b, 0.0, 0.0, 1.0);
                if (so.status == TS_OK) {
                    ai.d = cos(so.aspect_rad);
                    ai.have_prior = S.est_out.status == TS_OK;
                    if (ai.have_prior)
                        memcpy(ai.prior_axis_r, S.est_out.axis_r, sizeof ai.prior_axis_r);
                    ts_scdad_att_output_t ao;
                    (void)ts_scdad_att_step(&S.att, &C.att, tus, &ai, &ao);
                    S.att_out = ao;
                    double at[3];
                    axis(at, x);
                    if (ao.status == TS_OK) {
                        const double e = ts_v3_angle(ao.axis_r[ao.chosen], at);
                        const double eo = ts_v3_angle(ao.axis_r[1 - ao.chosen], at);
                        f->n_sh_ok++;
                        if (eo < e)
                            f->n_sh_wrong++;
                        else if (n_sh < 20000u)
                            sh_errs[n_sh++] = e / DEG;
                    } else {
                        f->n_sh_refused++;
                    }
                }
            }
            ei.have_rate = true;
            ei.rate_radps = mo.omega_radps;
            ei.sigma_rate_radps = 2e-4;
        }
        if (so.pass_closed) {
            ei.have_sun = true;
            ei.sun_aspect_rad = so.closed_rad;
            ei.sigma_sun_rad = 0.3 * DEG;
            f->n_sun++;
        }
        ts_scdad_est_output_t eo;
        (void)ts_scdad_est_step(&S.est, &C.est, tus, &ei, &eo);
        S.est_out = eo;
        if (eo.status == TS_OK && t_mid > 86400.0) {
            double at[3];
            axis(at, x);
            const double e = ts_v3_angle(eo.axis_r, at) / DEG;
            f->err_max_deg = fmax(f->err_max_deg, e);
            f->err_final_deg = e;
            se2 += e * e;
            f->n_err++;
        }
    }
    f->err_rms_deg = f->n_err ? sqrt(se2 / f->n_err) : NAN;
    f->drift_rel_err = S.est.x[3] / PD_TRUE - 1.0;
    f->decay_rel_err = S.est.x[4] / PE_TRUE - 1.0;
    f->rate_err_rpm = (S.est.x[2] - x[2]) / RPM;
    if (n_sh) {
        qsort(sh_errs, n_sh, sizeof sh_errs[0], cmp_d);
        f->sh_err_med_deg = sh_errs[n_sh / 2];
        f->sh_err_max_deg = sh_errs[n_sh - 1];
    } else {
        f->sh_err_med_deg = f->sh_err_max_deg = NAN;
    }
    uint8_t tm[TS_SCDAD_TM_PAYLOAD_BYTES];
    CU_ASSERT_EQUAL(ts_scdad_tm_payload(&S, tm, sizeof tm), TS_SCDAD_TM_PAYLOAD_BYTES);
}

static void json_num(FILE *fp, const char *pre, const char *k, double v, int last)
{
    if (isfinite(v))
        fprintf(fp, "  \"%s%s\": %.6g%s\n", pre, k, v, last ? "" : ",");
    else
        fprintf(fp, "  \"%s%s\": null%s\n", pre, k, last ? "" : ",");
}

/* The run's figures as a bench part (flat JSON) when the environment variable names a file. */
static void write_part(const char *env, const char *pre, const figs_t *f)
{
    const char *path = getenv(env);
    if (!path)
        return;
    FILE *fp = fopen(path, "w");
    CU_ASSERT_PTR_NOT_NULL_FATAL(fp);
    fprintf(fp, "{\n");
    json_num(fp, pre, "spin_axis_err_max_deg", f->err_max_deg, 0);
    json_num(fp, pre, "spin_axis_err_rms_deg", f->err_rms_deg, 0);
    json_num(fp, pre, "spin_axis_err_final_deg", f->err_final_deg, 0);
    json_num(fp, pre, "spin_axis_err_samples", f->n_err, 0);
    json_num(fp, pre, "drift_rel_err", f->drift_rel_err, 0);
    json_num(fp, pre, "decay_rel_err", f->decay_rel_err, 0);
    json_num(fp, pre, "spin_rate_err_rpm", f->rate_err_rpm, 0);
    json_num(fp, pre, "shuster_err_median_deg", f->sh_err_med_deg, 0);
    json_num(fp, pre, "shuster_err_max_deg", f->sh_err_max_deg, 0);
    json_num(fp, pre, "shuster_samples", f->n_sh_ok - f->n_sh_wrong, 0);
    json_num(fp, pre, "shuster_wrong_branch", f->n_sh_wrong, 0);
    json_num(fp, pre, "shuster_refused", f->n_sh_refused, 0);
    json_num(fp, pre, "sets", f->n_sets, 0);
    json_num(fp, pre, "sets_fitted", f->n_fit_ok, 1);
    fprintf(fp, "}\n");
    fclose(fp);
}

static void test_closed_loop_5_days(void)
{
    figs_t f;
    run_loop(&f, 5.0, 280.0); /* from 1 January */
    printf("\n  scd_ad: sets %u, fits %u, aspects %u, sun passes %u; spin-axis err days 1-5: max "
           "%.3f deg, rms %.3f, final %.3f (n %u)\n  drift rel err %.3f, decay rel err %.3f, rate "
           "err %.4f rpm; Shuster ok %u wrong %u refused %u, err median %.3f max %.3f deg; spikes "
           "%u, of them rejected %u\n",
           f.n_sets, f.n_fit_ok, f.n_aspect_ok, f.n_sun, f.err_max_deg, f.err_rms_deg,
           f.err_final_deg, f.n_err, f.drift_rel_err, f.decay_rel_err, f.rate_err_rpm, f.n_sh_ok,
           f.n_sh_wrong, f.n_sh_refused, f.sh_err_med_deg, f.sh_err_max_deg, f.n_spikes,
           f.n_spikes_rejected);
    CU_ASSERT(f.n_err > 5000u);
    CU_ASSERT(f.err_max_deg <= 1.0); /* SCD1's target (Lopes et al., digest s6(b)) */
    CU_ASSERT(f.n_sh_ok > 1000u);
    CU_ASSERT(f.n_sh_wrong * 100u <= f.n_sh_ok); /* continuity picks the true one >= 99 % */
    CU_ASSERT(f.sh_err_med_deg < 1.0);           /* the single-set solution, typical */
    CU_ASSERT(fabs(f.drift_rel_err) < 0.2);
    CU_ASSERT(f.n_spikes > 500u && f.n_spikes_rejected == f.n_spikes); /* every 40 mG spike */
    write_part("TS_SCDAD_BENCH_JSON", "scd_ad.", &f);
}

/* Southern winter (Sun at 90 deg ecliptic longitude, 21 June): small Sun-B angles over the
 * southern day side (Lopes et al. problem 11); the att guards refuse those sets, the EKF keeps
 * its target. 2 days. */
static void test_closed_loop_june(void)
{
    figs_t f;
    run_loop(&f, 2.0, 90.0);
    printf("\n  scd_ad june: spin-axis err day 1-2 max %.3f deg (n %u); Shuster ok %u wrong %u "
           "refused %u, median %.3f deg\n",
           f.err_max_deg, f.n_err, f.n_sh_ok, f.n_sh_wrong, f.n_sh_refused, f.sh_err_med_deg);
    CU_ASSERT(f.n_err > 1000u);
    CU_ASSERT(f.err_max_deg <= 1.0);
    CU_ASSERT(f.n_sh_refused > 0u); /* the season's small Sun-B angles reach the guards */
    CU_ASSERT(f.n_sh_wrong * 100u <= f.n_sh_ok);
    write_part("TS_SCDAD_BENCH_JSON_JUNE", "scd_ad.june.", &f);
}

int main(void)
{
    static const ts_test_case_t cases[] = {
        {"closed loop, 5 days synthetic SCD1 geometry", test_closed_loop_5_days},
        {"closed loop, 2 days in southern winter (small Sun-B)", test_closed_loop_june},
    };
    return TS_RUN_SUITE("scdad_loop", cases);
}
