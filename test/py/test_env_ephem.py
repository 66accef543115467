"""Onboard Sun, Moon, Earth rotation and eclipse against astropy (its built-in ephemeris and ERFA,
no download: IERS tables from the astropy-iers-data package).
Bars (issue 4): Sun direction <= 0.01 deg and Moon <= 0.3 deg over 1990-2050; the
J2000-consistent ECEF<->ECI rotation <= 0.01 deg; eclipse entry/exit times within 1 s of an
independent conical-shadow reference (ray sampling of the solar disc, astropy Sun).
Measured worst values go to build/env/accuracy.json."""
import json
import os
import subprocess
import warnings
from pathlib import Path

import numpy as np
from astropy import units as u
from astropy.coordinates import GCRS, ITRS, CartesianRepresentation, get_body, get_sun
from astropy.time import Time
from astropy.utils import iers

iers.conf.auto_download = False
iers.conf.auto_max_age = None
iers.conf.iers_degraded_accuracy = "warn"

ROOT = Path(__file__).resolve().parents[2]
BUILD = Path(os.environ.get("TOPSPIN_BUILD", ROOT / "build"))
CLI = BUILD / "host" / "bin" / "topspin-ephem"
ACC = BUILD / "env" / "accuracy.json"  # merged into the bench results by tools/bench_env.py
US_PER_DAY = 86400e6
R_EARTH, R_SUN = 6378.137, 696000.0


def record(key, value):
    ACC.parent.mkdir(parents=True, exist_ok=True)
    d = json.loads(ACC.read_text()) if ACC.exists() else {}
    d[key] = round(float(value), 6)
    ACC.write_text(json.dumps(d, indent=1, sort_keys=True))


def onboard(t_us):
    p = subprocess.run([str(CLI), "--batch"], input="\n".join(str(int(t)) for t in t_us) + "\n",
                       capture_output=True, text=True, timeout=60)
    assert p.returncode == 0, p.stderr
    a = np.array([[float(v) for v in ln.split()] for ln in p.stdout.splitlines()])
    return {"sun": a[:, 1:4], "sun_dist": a[:, 4], "moon": a[:, 5:8], "gmst": a[:, 8],
            "A_j2000": a[:, 10:19].reshape(-1, 3, 3), "A_gmst": a[:, 19:28].reshape(-1, 3, 3),
            "pole_date": a[:, 31:34]}


def astropy_time(t_us):
    return Time(2451545.0, np.asarray(t_us, dtype=float) / US_PER_DAY, format="jd", scale="tt")


def angle_deg(a, b):
    a = a / np.linalg.norm(a, axis=1)[:, None]
    b = b / np.linalg.norm(b, axis=1)[:, None]
    return np.degrees(np.arctan2(np.linalg.norm(np.cross(a, b), axis=1), np.sum(a * b, axis=1)))


def random_times(seed, n, y0=1990, y1=2050):
    rng = np.random.default_rng(seed)
    days = rng.uniform((y0 - 2000) * 365.25, (y1 - 2000) * 365.25, n)
    return np.round(days * US_PER_DAY).astype(np.int64)


def gcrs_xyz(coord):
    c = coord.transform_to(GCRS(obstime=coord.obstime)).cartesian
    return np.column_stack([c.x.to_value(u.km), c.y.to_value(u.km), c.z.to_value(u.km)])


def test_sun_direction():
    t = random_times(11, 800)
    ob = onboard(t)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        ref = gcrs_xyz(get_sun(astropy_time(t)))
    err = angle_deg(ob["sun"], ref)
    record("ephem.sun_err_max_deg", err.max())
    assert err.max() <= 0.01, err.max()
    derr = np.abs(ob["sun_dist"] - np.linalg.norm(ref, axis=1)) / np.linalg.norm(ref, axis=1)
    record("ephem.sun_dist_rel_err_max", derr.max())
    assert derr.max() < 2e-4


def test_moon_direction():
    t = random_times(12, 800)
    ob = onboard(t)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        ref = gcrs_xyz(get_body("moon", astropy_time(t)))
    err = angle_deg(ob["moon"], ref)
    record("ephem.moon_err_max_deg", err.max())
    assert err.max() <= 0.3, err.max()
    rerr = np.abs(np.linalg.norm(ob["moon"], axis=1) - np.linalg.norm(ref, axis=1))
    record("ephem.moon_dist_err_max_km", rerr.max())
    assert rerr.max() < 1000.0


def test_earth_rotation():
    """ECEF->ECI: J2000-consistent path within 0.01 deg of astropy ITRS->GCRS (which adds
    nutation, UT1-UTC and polar motion); the GMST-only path is off by the precession."""
    t = random_times(13, 200, 1992, 2025)
    ob = onboard(t)
    at = astropy_time(t)
    err_j, err_g = [], []
    for axis in np.eye(3):
        itrs = ITRS(CartesianRepresentation(*(axis * 7000.0) * u.km), obstime=at)
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            ref = gcrs_xyz(itrs)
        ours_j = np.einsum("kji,j->ki", ob["A_j2000"], axis)  # A^T e: ECEF axis in ECI
        ours_g = np.einsum("kji,j->ki", ob["A_gmst"], axis)
        err_j.append(angle_deg(ours_j, ref))
        err_g.append(angle_deg(ours_g, ref))
    ej, eg = np.max(err_j), np.max(err_g)
    record("ephem.ecef_eci_err_max_deg", ej)
    record("ephem.ecef_eci_gmst_only_err_max_deg", eg)
    assert ej <= 0.01, ej
    assert eg > 0.1  # the documented legacy error is real


def test_ecliptic_pole_of_date_vs_astropy():
    """The mean ecliptic pole of date: astropy's GeocentricMeanEcliptic frame of date, z axis."""
    from astropy.coordinates import GeocentricMeanEcliptic
    t = random_times(14, 50)
    ob = onboard(t)
    at = astropy_time(t)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        pole = GeocentricMeanEcliptic(lon=0 * u.deg, lat=90 * u.deg, distance=1 * u.AU,
                                      obstime=at, equinox=at)
        ref = gcrs_xyz(pole)
    err = angle_deg(ob["pole_date"], ref)
    record("ephem.ecliptic_pole_of_date_err_max_deg", err.max())
    assert err.max() < 0.002, err.max()


# ---- eclipse ----
def circular_orbit(t_us, t0_us, alt_km=500.0, inc_deg=40.0, raan_deg=60.0):
    n = np.sqrt(398600.4418 / (R_EARTH + alt_km) ** 3)
    th = n * (t_us - t0_us) / 1e6
    i, o = np.radians(inc_deg), np.radians(raan_deg)
    x, y = np.cos(th), np.sin(th)
    r = np.column_stack([x * np.cos(o) - y * np.cos(i) * np.sin(o),
                         x * np.sin(o) + y * np.cos(i) * np.cos(o), y * np.sin(i)])
    return r * (R_EARTH + alt_km)


def onboard_nu(t_us, r):
    text = "\n".join(f"{int(t)} {a:.6f} {b:.6f} {c:.6f}" for t, (a, b, c) in zip(t_us, r))
    p = subprocess.run([str(CLI), "--eclipse"], input=text + "\n", capture_output=True, text=True,
                       timeout=60)
    assert p.returncode == 0
    a = np.array([[float(v) for v in ln.split()] for ln in p.stdout.splitlines()])
    return a[:, 1], a[:, 3]


# unit-disc sample points (Fibonacci spiral, equal area) for the ray-sampling reference
_K = np.arange(4000) + 0.5
_DISC = np.column_stack([np.sqrt(_K / 4000) * np.cos(_K * 2.399963229728653),
                         np.sqrt(_K / 4000) * np.sin(_K * 2.399963229728653)])


def reference_nu(r, sun):
    """Fraction of rays from r to points of the solar disc (perpendicular to the line of sight)
    that miss the Earth sphere: an independent numerical form of the conical shadow."""
    out = np.empty(len(r))
    for k, (p, s) in enumerate(zip(r, sun)):
        d = s - p
        dn = d / np.linalg.norm(d)
        e1 = np.cross(dn, [0.0, 0.0, 1.0])
        e1 /= np.linalg.norm(e1)
        e2 = np.cross(dn, e1)
        pts = s + R_SUN * (_DISC[:, :1] * e1 + _DISC[:, 1:] * e2)
        v = pts - p
        v /= np.linalg.norm(v, axis=1)[:, None]
        tca = -(v @ p)  # ray parameter of the closest approach to the Earth's centre
        miss = np.linalg.norm(p + tca[:, None] * v, axis=1)
        blocked = (tca > 0) & (miss < R_EARTH)
        out[k] = 1.0 - blocked.mean()
    return out


def crossings(t, nu, level):
    """Times where nu crosses level (linear interpolation between samples)."""
    out = []
    for k in np.nonzero(np.diff(np.sign(nu - level)))[0]:
        f = (level - nu[k]) / (nu[k + 1] - nu[k])
        out.append(t[k] + f * (t[k + 1] - t[k]))
    return np.array(out)


def test_eclipse_entry_exit_times():
    t0 = int(round((2026 - 2000) * 365.25 * US_PER_DAY + 80 * US_PER_DAY))
    t = t0 + np.arange(0, 6000, 2.0) * 1e6
    r = circular_orbit(t, t0)
    nu, nu_cyl = onboard_nu(t, r)
    assert set(np.unique(nu_cyl)) <= {0.0, 1.0}
    assert (nu < 1).any() and (nu == 1).any()
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        sun_all = gcrs_xyz(get_sun(astropy_time(t)))
    worst = 0.0
    # refine around each transition: penumbra entry (nu < 1), umbra (nu = 0), and exits
    for level in (0.999, 0.5, 0.001):
        c_coarse = crossings(t, nu, level)
        assert len(c_coarse) >= 2
        for tc in c_coarse:
            tf = tc + np.arange(-6e6, 6e6, 0.1e6)
            rf = circular_orbit(tf, t0)
            nuf, _ = onboard_nu(tf, rf)
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")
                sf = gcrs_xyz(get_sun(astropy_time(tf[::10])))
            sf = np.repeat(sf, 10, axis=0)[: len(tf)]
            ref = reference_nu(rf, sf)
            ours_t = crossings(tf, nuf, level)
            ref_t = crossings(tf, ref, level)
            assert len(ours_t) == 1 and len(ref_t) == 1, (level, ours_t, ref_t)
            worst = max(worst, abs(ours_t[0] - ref_t[0]) / 1e6)
    record("ephem.eclipse_time_err_max_s", worst)
    assert worst < 1.0, worst
    # cylindrical shadow switches within the conical penumbra
    c_cyl = crossings(t, nu_cyl, 0.5)
    assert len(c_cyl) == len(crossings(t, nu, 0.5))
    del sun_all
