/* Orbit force model: two-body, zonal J2/J3/J4, Sun and Moon point masses, exponential drag.
 * Zonal accelerations are the gradient of U = mu/r [1 - sum_n Jn (Re/r)^n Pn(z/r)]
 * (Vallado, Fundamentals of Astrodynamics, 4th ed., eqs. 8-22 and the J2..J4 component forms;
 * Pines' form in seed000 digest s1.1 item 4). The unit tests differentiate ts_orbit_potential
 * numerically to check every term. */
#include <math.h>
#include "topspin/math.h"
#include "topspin/orbit.h"

void ts_orbit_forces_default(ts_orbit_forces_t *f, uint32_t flags)
{
    f->flags = flags;
    f->mu_km3s2 = TS_ORBIT_MU_EARTH_KM3S2;
    f->re_km = TS_ORBIT_RE_KM;
    f->j2 = TS_ORBIT_J2;
    f->j3 = TS_ORBIT_J3;
    f->j4 = TS_ORBIT_J4;
    f->mu_sun_km3s2 = TS_ORBIT_MU_SUN_KM3S2;
    f->mu_moon_km3s2 = TS_ORBIT_MU_MOON_KM3S2;
    /* drag defaults: a 500 km-ish exponential layer and a small satellite (Cd A / m = 0.01) */
    f->drag_rho0_kgm3 = 6.967e-13;
    f->drag_h0_km = 500.0;
    f->drag_scale_km = 63.822;
    f->drag_cda_m_m2kg = 0.01;
    f->w_earth_radps = TS_ORBIT_W_EARTH_RADPS;
}

/* Zonal perturbations added to a (u2 = (z/r)^2, ir2 = 1/r^2, ir3 = 1/r^3). The field is
 * symmetric about the unit axis pole (NULL: the z axis), z = r . pole: the gradient of a zonal
 * potential U(r, z) is dU/dr r/r + dU/dz pole, so a = kxy r + ((kz - kxy) z + cz) pole with the
 * coefficients of the z-axis forms below. */
static void accel_zonal(const ts_orbit_forces_t *f, const double r[3], const double *pole,
                        double ir2, double ir3, double a[3])
{
    const double mu = f->mu_km3s2, re2 = f->re_km * f->re_km;
    const double z = pole ? ts_v3_dot(r, pole) : r[2], u2 = z * z * ir2;
    double kxy = 0.0, kz = 0.0, cz = 0.0; /* a_xy += kxy (x, y); a_z += kz z + cz */
    if ((f->flags & TS_ORBIT_F_J2) != 0u) {
        const double k2 = 1.5 * f->j2 * mu * re2 * ir3 * ir2;
        kxy -= k2 * (1.0 - 5.0 * u2);
        kz -= k2 * (3.0 - 5.0 * u2);
    }
    if ((f->flags & TS_ORBIT_F_J3) != 0u) {
        /* a_x = -5/2 J3 mu Re^3 / r^7 x (3 z - 7 z^3 / r^2),
         * a_z = -5/2 J3 mu Re^3 / r^7 (6 z^2 - 7 z^4 / r^2 - 3/5 r^2) */
        const double k3 = 2.5 * f->j3 * mu * re2 * f->re_km * ir3 * ir2 * ir2;
        kxy -= k3 * z * (3.0 - 7.0 * u2);
        kz -= k3 * z * (6.0 - 7.0 * u2);
        cz += k3 * 0.6 / ir2;
    }
    if ((f->flags & TS_ORBIT_F_J4) != 0u) {
        /* a_x = 15/8 J4 mu Re^4 / r^7 x (1 - 14 u^2 + 21 u^4),
         * a_z = 15/8 J4 mu Re^4 / r^7 z (5 - 70/3 u^2 + 21 u^4) */
        const double k4 = 1.875 * f->j4 * mu * re2 * re2 * ir3 * ir2 * ir2;
        kxy += k4 * (1.0 - 14.0 * u2 + 21.0 * u2 * u2);
        kz += k4 * (5.0 - (70.0 / 3.0) * u2 + 21.0 * u2 * u2);
    }
    if (pole != NULL) {
        const double kp = (kz - kxy) * z + cz;
        for (int i = 0; i < 3; i++) {
            a[i] += kxy * r[i] + kp * pole[i];
        }
        return;
    }
    a[0] += kxy * r[0];
    a[1] += kxy * r[1];
    a[2] += kz * z + cz;
}

/* Point mass mu_b at rb: direct term mu_b (rb - r)/|rb - r|^3 and indirect (frame) term
 * -mu_b rb/|rb|^3. Both must come from the same rb: they cancel to 0.3 % at 200,000 km for the
 * Sun, so interpolating them separately (tried: it saves ~100 instructions per step) gave a 10 m
 * error over an INTERBALL Tail revolution. The difference loses < 1e4 in relative precision for
 * the Sun: harmless. Written component by component: this is the hot path of every step. */
static void accel_point_mass(double mu_b, double bx, double by, double bz, const double r[3],
                             double a[3])
{
    const double dx = bx - r[0], dy = by - r[1], dz = bz - r[2];
    const double d2 = dx * dx + dy * dy + dz * dz, b2 = bx * bx + by * by + bz * bz;
    const double kd = mu_b / (d2 * sqrt(d2)), kb = mu_b / (b2 * sqrt(b2));
    a[0] += kd * dx - kb * bx;
    a[1] += kd * dy - kb * by;
    a[2] += kd * dz - kb * bz;
}

/* Sun and Moon from the table (ts_orbit_bodies_at, inlined here). */
static void accel_bodies(const ts_orbit_forces_t *f, const ts_orbit_bodies_t *b, double t_s,
                         const double r[3], double a[3])
{
    const double dt = t_s - b->t0_s;
    if ((f->flags & TS_ORBIT_F_SUN) != 0u) {
        const double *p = b->r_sun_km, *d = b->dr_sun_kmps;
        accel_point_mass(f->mu_sun_km3s2, p[0] + dt * d[0], p[1] + dt * d[1], p[2] + dt * d[2], r,
                         a);
    }
    if ((f->flags & TS_ORBIT_F_MOON) != 0u) {
        const double *p = b->r_moon_km, *d = b->dr_moon_kmps, *c = b->c_moon_kms2;
        accel_point_mass(f->mu_moon_km3s2, p[0] + dt * (d[0] + dt * c[0]),
                         p[1] + dt * (d[1] + dt * c[1]), p[2] + dt * (d[2] + dt * c[2]), r, a);
    }
}

/* Exponential atmosphere co-rotating with the Earth; rho*B in 1/m, so x1e3 for km. */
static void accel_drag(const ts_orbit_forces_t *f, const double r[3], double r_km,
                       const double v[3], double a[3])
{
    const double w = f->w_earth_radps;
    const double vr[3] = {v[0] + w * r[1], v[1] - w * r[0], v[2]};
    const double vmag = sqrt(vr[0] * vr[0] + vr[1] * vr[1] + vr[2] * vr[2]);
    const double rho =
        f->drag_rho0_kgm3 * exp(-(r_km - f->re_km - f->drag_h0_km) / f->drag_scale_km);
    const double k = -0.5e3 * f->drag_cda_m_m2kg * rho * vmag;
    for (int i = 0; i < 3; i++) {
        a[i] += k * vr[i];
    }
}

void ts_orbit_accel(const ts_orbit_forces_t *f, const ts_orbit_bodies_t *b, double t_s,
                    const double r_eci_km[3], const double v_eci_kmps[3], double a_eci_kms2[3])
{
    const double *r = r_eci_km;
    const double r2 = r[0] * r[0] + r[1] * r[1] + r[2] * r[2];
    const double rn = sqrt(r2);
    const double ir2 = 1.0 / r2, ir3 = ir2 / rn;
    const double k0 = -f->mu_km3s2 * ir3;
    a_eci_kms2[0] = k0 * r[0];
    a_eci_kms2[1] = k0 * r[1];
    a_eci_kms2[2] = k0 * r[2];
    const bool of_date = (f->flags & TS_ORBIT_F_POLE_OF_DATE) && b != NULL && b->pole_valid;
    if ((f->flags & (TS_ORBIT_F_J2 | TS_ORBIT_F_J3 | TS_ORBIT_F_J4)) != 0u) {
        accel_zonal(f, r, of_date ? b->pole_eci : NULL, ir2, ir3, a_eci_kms2);
    }
    if (b != NULL && (f->flags & (TS_ORBIT_F_SUN | TS_ORBIT_F_MOON))) {
        accel_bodies(f, b, t_s, r, a_eci_kms2);
    }
    if ((f->flags & TS_ORBIT_F_DRAG) != 0u) {
        accel_drag(f, r, rn, v_eci_kmps, a_eci_kms2);
    }
}

double ts_orbit_potential(const ts_orbit_forces_t *f, const double r_eci_km[3])
{
    const double *r = r_eci_km;
    const double rn = sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
    const double u = r[2] / rn, q = f->re_km / rn, u2 = u * u;
    double sum = 1.0;
    if ((f->flags & TS_ORBIT_F_J2) != 0u) {
        sum -= f->j2 * q * q * 0.5 * (3.0 * u2 - 1.0);
    }
    if ((f->flags & TS_ORBIT_F_J3) != 0u) {
        sum -= f->j3 * q * q * q * 0.5 * u * (5.0 * u2 - 3.0);
    }
    if ((f->flags & TS_ORBIT_F_J4) != 0u) {
        sum -= f->j4 * q * q * q * q * 0.125 * (35.0 * u2 * u2 - 30.0 * u2 + 3.0);
    }
    return f->mu_km3s2 / rn * sum;
}

double ts_orbit_energy(const ts_orbit_forces_t *f, const double r_eci_km[3],
                       const double v_eci_kmps[3])
{
    const double *v = v_eci_kmps;
    return 0.5 * (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]) - ts_orbit_potential(f, r_eci_km);
}
