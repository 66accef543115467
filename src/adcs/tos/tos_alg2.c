/* INTERBALL TS estimator, Algorithm II: sun-sensor angles alpha, beta fitted by eqs (1)-(2) with
 * omega2 = c omega1 (eq 3), the 5x5 normal equations (14)-(15) accumulated online for three trial
 * values of omega1 with the recursive sin/cos of eq (16), the parabolic minimisation of
 * E(omega1) (eq 13), and the angular-momentum direction L_m in body axes. */
#include <math.h>
#include <string.h>
#include "tos_int.h"

#define NP 5 /* (1, sin w1 t, cos w1 t, sin w2 t, cos w2 t) */

/* sin and cos with +, -, *, / only (no libm): glibc on the host and newlib on the Cortex-M7 round
 * sin/cos/tan differently in the last bit, which the omega1 parabola and the 24-point gamma fit
 * turn into 1e-8 (PIL != SIL, issue 21). fdlibm's algorithm (the one newlib uses): Cody-Waite
 * reduction by pi/2 in two rounds of 33-bit parts (exact products for |k| < 2^20) with the
 * remainder's tail, and the kernel polynomials on [-pi/4, pi/4]; < 1 ulp; -ffp-contract=off makes
 * the two targets round alike. Beyond 1e6 rad it loses accuracy (never: windows x rates < 1e3
 * rad) but stays deterministic. */
static double k_sin(double x, double y)
{
    double z = x * x, v = z * x;
    double r =
        8.33333333332248946124e-03 +
        (z * (-1.98412698298579493134e-04 +
              (z * (2.75573137070700676789e-06 +
                    (z * (-2.50507602534068634195e-08 + (z * 1.58969099521155010221e-10)))))));
    return x - (((z * ((0.5 * y) - (v * r))) - y) - (v * -1.66666666666666324348e-01));
}

static double k_cos(double x, double y)
{
    double z = x * x;
    double r = z * (4.16666666666666019037e-02 +
                    (z * (-1.38888888888741095749e-03 +
                          (z * (2.48015872894767294178e-05 +
                                (z * (-2.75573143513906633035e-07 +
                                      (z * (2.08757232129817482790e-09 +
                                            (z * -1.13596475577881948265e-11))))))))));
    double ax = fabs(x);
    if (ax < 0.3) {
        return 1.0 - ((0.5 * z) - ((z * r) - (x * y)));
    }
    double qx = 0.28125;
    if (ax <= 0.78125) {
        union {
            double d;
            uint64_t u;
        } b = {ax};
        b.u = (b.u - 0x0020000000000000ull) & 0xffffffff00000000ull; /* x/4, low word cleared */
        qx = b.d;
    }
    double hz = (0.5 * z) - qx, a = 1.0 - qx;
    return a - (hz - ((z * r) - (x * y)));
}

void ts_tos_dsincos(double x, double *s_out, double *c_out)
{
    double q = x * 6.36619772367581382433e-01; /* 2/pi */
    q = (q > 2e9) ? 2e9 : ((q < -2e9) ? -2e9 : q);
    int32_t k = (int32_t)((q >= 0.0) ? (q + 0.5) : (q - 0.5));
    double fn = (double)k, y0 = x, y1 = 0.0;
    if (k != 0) {
        double t = x - (fn * 1.57079632673412561417e+00);
        double w = fn * 6.07710050630396597660e-11;
        double r = t - w;
        w = (fn * 2.02226624879595063154e-21) - ((t - r) - w);
        y0 = r - w;
        y1 = (r - y0) - w;
    }
    double sk = k_sin(y0, y1), ck = k_cos(y0, y1);
    switch ((uint32_t)k & 3u) {
    case 0u:
        *s_out = sk;
        *c_out = ck;
        break;
    case 1u:
        *s_out = ck;
        *c_out = -sk;
        break;
    case 2u:
        *s_out = -sk;
        *c_out = -ck;
        break;
    default:
        *s_out = -ck;
        *c_out = sk;
        break;
    }
}

/* atan(t), 0 <= t <= 1, with +, -, *, /, sqrt only: three half-angle steps
 * t -> t / (1 + sqrt(1 + t^2)) bring t to <= tan(pi/32) = 0.099, then the alternating Taylor
 * series to t^23 (remainder < 1e-25). A few ulp, the same on host and target. */
static double atan_unit(double t)
{
    for (unsigned i = 0u; i < 3u; i++) {
        t = t / (1.0 + sqrt(1.0 + (t * t)));
    }
    double z = t * t, p = 0.0;
    for (unsigned k = 11u; k > 0u; k--) {
        double ck = 1.0 / (double)((2u * k) + 1u);
        p = (((k & 1u) != 0u) ? -ck : ck) + (z * p);
    }
    p = 1.0 + (z * p);
    return (8.0 * t) * p;
}

/* atan2(y, x) from atan_unit (libm's atan2 rounds differently on the two targets: the sun-sensor
 * angles alpha, beta of eqs 1-2 and the Algorithm II gamma points). 0 for (0, 0). */
double ts_tos_datan2(double y, double x)
{
    double ax = fabs(x), ay = fabs(y), a;
    if (!(ax > 0.0) && !(ay > 0.0)) {
        return 0.0;
    }
    if (ay > ax) {
        a = (1.57079632679489655800e+00 - atan_unit(ax / ay)) + 6.12323399573676603587e-17;
    } else {
        a = atan_unit(ay / ax);
    }
    if (x < 0.0) {
        a = (3.14159265358979311600e+00 - a) + 1.22464679914735317720e-16;
    }
    return (y < 0.0) ? -a : a;
}

/* eq (16)'s generator from sin/cos(dtheta) of dsincos (ts_sincos_gen_init's are libm's) */
static void gen_init(ts_sincos_gen_t *g, double dtheta)
{
    g->s = 0.0;
    g->c = 1.0;
    ts_tos_dsincos(dtheta, &g->ds, &g->dc);
}

void ts_tos_alg2_open(ts_tos_alg2_acc_t *a, ts_time_us_t t0_us, double dt_s, double omega_seed,
                      double trial_step, double c_ratio)
{
    (void)memset(a, 0, sizeof *a);
    a->open = true;
    a->t0_us = t0_us;
    a->dt_s = dt_s;
    a->t_att_next_us = t0_us;
    /* trials w11 < w12 = seed < w13: the paper leaves the placement open (digest s1(d)) */
    for (size_t k = 0; k < TS_TOS_ALG2_NTRIAL; k++) {
        a->omega_trial[k] = omega_seed + ((double)k - 1.0) * trial_step;
        gen_init(&a->g1[k], a->omega_trial[k] * dt_s);
        gen_init(&a->g2[k], c_ratio * a->omega_trial[k] * dt_s);
    }
}

static void accumulate(double Nm[25], double ba[5], double bb[5], const double f[5], double al,
                       double be)
{
    for (size_t i = 0; i < NP; i++) {
        for (size_t j = 0; j <= i; j++) {
            Nm[i * NP + j] += f[i] * f[j];
        }
        ba[i] += al * f[i];
        bb[i] += be * f[i];
    }
}

ts_status_t ts_tos_alg2_add(ts_tos_alg2_acc_t *a, ts_time_us_t t_us, double alpha, double beta,
                            double c_ratio)
{
    (void)c_ratio;
    if (!a->open) {
        return TS_ERR_STATE;
    }
    if (!isfinite(alpha) || !isfinite(beta) || fabs(alpha) > 1.2 || fabs(beta) > 1.2) {
        return TS_ERR_INVALID_INPUT;
    }
    double k_real = (double)(t_us - a->t0_us) * 1e-6 / a->dt_s;
    if (k_real < -0.25) {
        return TS_ERR_TIME;
    }
    long long k = llround(k_real); /* llround: lround is no other module's in the image */
    if (fabs(k_real - (double)k) * a->dt_s > 1e-3) {
        return TS_ERR_TIME; /* more than 1 ms off the constant-step grid that eq (16) needs */
    }
    if (k >= TS_TOS_ALG2_MAX_SAMPLES) {
        return TS_ERR_FULL;
    }
    uint16_t idx = (uint16_t)k;
    if (idx < a->n_grid) {
        return TS_ERR_DUPLICATE; /* doubled or out-of-order sample */
    }
    while (a->gen_index < idx) { /* eq (16): one rotation per grid step, also over gaps */
        for (size_t j = 0; j < TS_TOS_ALG2_NTRIAL; j++) {
            ts_sincos_gen_next(&a->g1[j]);
            ts_sincos_gen_next(&a->g2[j]);
        }
        a->gen_index++;
    }
    for (size_t j = 0; j < TS_TOS_ALG2_NTRIAL; j++) {
        const double f[NP] = {1.0, a->g1[j].s, a->g1[j].c, a->g2[j].s, a->g2[j].c};
        accumulate(a->Nm[j], a->ba[j], a->bb[j], f, alpha, beta);
    }
    a->aa += alpha * alpha;
    a->bbsum += beta * beta;
    a->alpha[idx] = (float)alpha;
    a->beta[idx] = (float)beta;
    a->valid[idx / 8u] = (uint8_t)(a->valid[idx / 8u] | (1u << (idx % 8u)));
    a->n_grid = (uint16_t)(idx + 1u);
    a->n++;
    return TS_OK;
}

/* Solve (14) and (15) with one normal matrix; returns J of eq (12) at this omega. */
static ts_status_t solve_pair(const double Nm[25], const double ba[5], const double bb[5],
                              double aa, double bbs, double cond_limit, double A[5], double B[5],
                              double *J, double *cond)
{
    ts_status_t st = ts_cholesky_solve(NP, Nm, ba, A, cond_limit, cond);
    if (st != TS_OK && st != TS_ERR_ILLCOND) {
        return st;
    }
    ts_status_t st2 = ts_cholesky_solve(NP, Nm, bb, B, cond_limit, cond);
    if (st2 != TS_OK && st2 != TS_ERR_ILLCOND) {
        return st2;
    }
    double j = aa + bbs;
    for (size_t i = 0; i < NP; i++) {
        j -= A[i] * ba[i] + B[i] * bb[i];
    }
    *J = fmax(j, 0.0);
    return st;
}

/* Normal equations at an arbitrary omega1 from the stored grid samples (recursion again). */
static void normal_at(const ts_tos_alg2_acc_t *a, double w1, double c_ratio, double Nm[25],
                      double ba[5], double bb[5])
{
    ts_sincos_gen_t g1, g2;
    gen_init(&g1, w1 * a->dt_s);
    gen_init(&g2, c_ratio * w1 * a->dt_s);
    (void)memset(Nm, 0, 25u * sizeof(double));
    (void)memset(ba, 0, 5u * sizeof(double));
    (void)memset(bb, 0, 5u * sizeof(double));
    for (uint16_t i = 0; i < a->n_grid; i++) {
        if ((a->valid[i / 8u] & (1u << (i % 8u))) != 0u) {
            const double f[NP] = {1.0, g1.s, g1.c, g2.s, g2.c};
            accumulate(Nm, ba, bb, f, (double)a->alpha[i], (double)a->beta[i]);
        }
        ts_sincos_gen_next(&g1);
        ts_sincos_gen_next(&g2);
    }
}

/* Three-point parabola of E(omega1) (eq 13); the best trial when the vertex is unusable. */
static double search_omega(const ts_tos_alg2_fit_t *fit, bool *clamped)
{
    const double *w = fit->omega_trial, *J = fit->J_trial;
    double wv, jv, curv;
    double h = w[2] - w[0];
    *clamped = false;
    if (ts_parabola_vertex(w[0], J[0], w[1], J[1], w[2], J[2], &wv, &jv, &curv) == TS_OK &&
        curv > 0.0 && wv >= w[0] - h && wv <= w[2] + h) {
        return wv;
    }
    *clamped = true;
    size_t best = 0;
    for (size_t k = 1; k < TS_TOS_ALG2_NTRIAL; k++) {
        if (J[k] < J[best]) {
            best = k;
        }
    }
    return w[best];
}

/* Formal spin-phase sigma of the fitted Sun circle (sin/cos omega1 terms of eqs 1-2): the alpha
 * and beta channels each give the phase with variance s0^2 N^-1_kk / R^2 (full cycles: the two
 * diagonal terms alike), combined. 0 when it cannot be formed (then the floor of the history). */
static double phase_sigma(const double Nm[25], const ts_tos_alg2_fit_t *fit, double cond_limit)
{
    double r2 = fit->A[1] * fit->A[1] + fit->A[2] * fit->A[2] + fit->B[1] * fit->B[1] +
                fit->B[2] * fit->B[2];
    double vdiag = 0.0, cond = 0.0;
    for (size_t k = 1u; k <= 2u; k++) {
        double e[NP] = {0.0, 0.0, 0.0, 0.0, 0.0}, x[NP];
        e[k] = 1.0;
        ts_status_t st = ts_cholesky_solve(NP, Nm, e, x, cond_limit, &cond);
        if ((st != TS_OK) && (st != TS_ERR_ILLCOND)) {
            return 0.0;
        }
        vdiag += 0.5 * x[k];
    }
    if (!(r2 > 0.0) || (size_t)fit->n <= (size_t)NP || !(vdiag > 0.0)) {
        return 0.0;
    }
    double s02 = fit->J / ((2.0 * (double)fit->n) - (2.0 * (double)NP));
    return sqrt(s02 * vdiag / r2);
}

ts_status_t ts_tos_alg2_solve(const ts_tos_alg2_acc_t *a, double c_ratio, bool search,
                              double cond_limit, ts_tos_alg2_fit_t *fit)
{
    double A[5], B[5], cond = 0.0, J = 0.0;
    (void)memset(fit, 0, sizeof *fit);
    if (a->n < 2 * NP) {
        return TS_ERR_RANK;
    }
    for (size_t k = 0; k < TS_TOS_ALG2_NTRIAL; k++) {
        fit->omega_trial[k] = a->omega_trial[k];
        ts_status_t st = solve_pair(a->Nm[k], a->ba[k], a->bb[k], a->aa, a->bbsum, cond_limit, A, B,
                                    &fit->J_trial[k], &cond);
        if (st != TS_OK && st != TS_ERR_ILLCOND) {
            return st;
        }
    }
    double w1 = a->omega_trial[1];
    if (search) {
        w1 = search_omega(fit, &fit->clamped);
    }
    double Nm[25], ba[5], bb[5];
    normal_at(a, w1, c_ratio, Nm, ba, bb);
    ts_status_t st = solve_pair(Nm, ba, bb, a->aa, a->bbsum, cond_limit, A, B, &J, &cond);
    if (st != TS_OK && st != TS_ERR_ILLCOND) {
        return st;
    }
    fit->valid = true;
    fit->t0_us = a->t0_us;
    (void)memcpy(fit->A, A, sizeof A);
    (void)memcpy(fit->B, B, sizeof B);
    fit->omega1 = w1;
    fit->omega2 = c_ratio * w1;
    fit->J = J;
    fit->cond = cond;
    fit->n = a->n;
    if (a->want_sigma) { /* two more 5x5 solves: not in the Algorithm I frame (L0 only) */
        fit->sigma_phase_rad = phase_sigma(Nm, fit, cond_limit);
    }
    return st;
}

/* Formal 1-sigma of the fitted L_m direction (per body angle, rad), averaged over the n times t
 * (the attitudes that turn it into L0): s0^2 g^T N^-1 g with g the mean of (1, 0, 0, sin w2 tau,
 * cos w2 tau), s0^2 = J / (2n - 10) as for the phase (issue 21: a window cut by an eclipse gave an
 * L_m 0.9 deg off, averaged into L0 with the weight of a full one). -1 when it cannot be formed. */
double ts_tos_alg2_l_sigma(const ts_tos_alg2_acc_t *a, const ts_tos_alg2_fit_t *fit,
                           const ts_time_us_t *t_us, size_t n, double cond_limit)
{
    /* w: the (unused) right-hand sides of normal_at, both into one array, then the solution */
    double Nm[25], w[NP], g[NP] = {0.0, 0.0, 0.0, 0.0, 0.0}, cond = 0.0;
    double *x = w;
    if ((n == 0u) || ((size_t)fit->n <= (size_t)NP) || !(fit->omega1 > 0.0)) {
        return -1.0;
    }
    for (size_t i = 0; i < n; i++) {
        ts_time_us_t dt_us = t_us[i] - fit->t0_us;
        double tau = (double)dt_us * 1e-6;
        double s2, c2;
        ts_tos_dsincos(fit->omega2 * tau, &s2, &c2);
        g[0] += 1.0 / (double)n;
        g[3] += s2 / (double)n;
        g[4] += c2 / (double)n;
    }
    normal_at(a, fit->omega1, fit->omega2 / fit->omega1, Nm, w, w);
    ts_status_t st = ts_cholesky_solve(NP, Nm, g, x, cond_limit, &cond);
    if ((st != TS_OK) && (st != TS_ERR_ILLCOND)) {
        return -1.0;
    }
    double q = 0.0;
    for (size_t k = 0; k < (size_t)NP; k++) {
        q += g[k] * x[k];
    }
    double s02 = fit->J / ((2.0 * (double)fit->n) - (2.0 * (double)NP));
    return (q > 0.0) ? sqrt(s02 * q) : -1.0;
}

/* (1, tan a, tan b) normalised, tan as sin/cos of dsincos (|a|, |b| <= 1.2 rad: cos > 0) */
static void unit_from_angles(double v[3], double a, double b)
{
    double sa, ca, sb, cb;
    ts_tos_dsincos(a, &sa, &ca);
    ts_tos_dsincos(b, &sb, &cb);
    double u[3] = {1.0, sa / ca, sb / cb};
    (void)ts_v3_unit(v, u); /* |u| >= 1: never singular */
}

/* S_m(t) (eqs 1-2, may be NULL) and L_m(t) (its w1-free part) in body axes, one sin/cos each */
void ts_tos_alg2_sl_body(const ts_tos_alg2_fit_t *fit, ts_time_us_t t_us, double s_body[3],
                         double l_body[3])
{
    double tau = (double)(t_us - fit->t0_us) * 1e-6;
    double s1, c1, s2, c2;
    ts_tos_dsincos(fit->omega2 * tau, &s2, &c2);
    double al = fit->A[0] + fit->A[3] * s2 + fit->A[4] * c2;
    double bl = fit->B[0] + fit->B[3] * s2 + fit->B[4] * c2;
    unit_from_angles(l_body, al, bl);
    if (s_body != NULL) {
        ts_tos_dsincos(fit->omega1 * tau, &s1, &c1);
        const double f[NP] = {1.0, s1, c1, s2, c2};
        double as = 0.0, bs = 0.0;
        for (size_t i = 0; i < NP; i++) {
            as += fit->A[i] * f[i];
            bs += fit->B[i] * f[i];
        }
        unit_from_angles(s_body, as, bs);
    }
}

void ts_tos_alg2_l_body(const ts_tos_alg2_fit_t *fit, ts_time_us_t t_us, double l_body[3])
{
    ts_tos_alg2_sl_body(fit, t_us, NULL, l_body);
}

void ts_tos_alg2_s_body(const ts_tos_alg2_fit_t *fit, ts_time_us_t t_us, double s_body[3])
{
    double l[3];
    ts_tos_alg2_sl_body(fit, t_us, s_body, l);
}
