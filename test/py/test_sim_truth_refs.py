"""The simulator's truth environment (sim/truth.hpp; issue 14) against independent references,
through the truth probe build/host/bin/topspin-truth:
- field: GeographicLib MagneticModel with the IGRF-14 files that tools/igrf_wmm.py generated,
  against ppigrf (pure-Python IGRF-14), <= 0.1 nT. ppigrf is evaluated at Jan 1 of the two
  bracketing epochs and interpolated linearly in decimal years, which is how the official IGRF
  synthesis defines the field between epochs (and SV extrapolation after the last one);
- decimal year: against astropy's UTC calendar;
- Earth orientation: against ERFA's eraC2t06a called through pyerfa with the UTC and UT1 that
  astropy derives from the same TT (so the probe's time-scale chain TT -> TAI -> UTC -> UT1 and its
  node interpolation are checked, with UT1-UTC and polar motion given);
- Sun: the apparent geocentric Sun against astropy get_sun, and the Sun seen from a moving
  spacecraft against astropy's GCRS with obsgeoloc/obsgeovel (parallax, aberration);
- Moon: against astropy's geocentric Moon.
It also prints the interpolation errors (docs/sim.md s4a)."""
import os
import subprocess
import warnings
from pathlib import Path

import erfa
import numpy as np
import ppigrf
import pytest
from astropy import units as u
from astropy.coordinates import GCRS, CartesianRepresentation, get_body, get_sun
from astropy.time import Time
from astropy.utils import iers

iers.conf.auto_download = False
iers.conf.auto_max_age = None

ROOT = Path(__file__).resolve().parents[2]
BUILD = Path(os.environ.get("TOPSPIN_BUILD", ROOT / "build"))
PROBE = BUILD / "host" / "bin" / "topspin-truth"
AS2R = np.pi / 180 / 3600
pytestmark = pytest.mark.filterwarnings("ignore::erfa.ErfaWarning")  # "dubious year" >= 2027


def probe(lines, *args):
    p = subprocess.run([str(PROBE), *map(str, args)], input="\n".join(lines) + "\n",
                       capture_output=True, text=True, timeout=60)
    assert p.returncode == 0, p.stdout + p.stderr
    return [np.array([float(v) for v in ln.split()]) for ln in p.stdout.splitlines()]


def t_us_of(t):
    tt = t.tt
    return int(round(((tt.jd1 - 2451545.0) + tt.jd2) * 86400e6))


def decimal_year(dt):
    y0 = np.datetime64(f"{dt.year}-01-01")
    y1 = np.datetime64(f"{dt.year + 1}-01-01")
    return dt.year + (np.datetime64(dt) - y0) / (y1 - y0)


def angle_arcsec(a, b):
    return np.degrees(np.arctan2(np.linalg.norm(np.cross(a, b)), np.dot(a, b))) * 3600


def test_field_vs_ppigrf_within_0p1_nT():
    rng = np.random.default_rng(14)
    n = 120
    lat = np.degrees(np.arcsin(rng.uniform(-0.999, 0.999, n)))
    lon = rng.uniform(-180, 180, n)
    r_km = 6371.2 + rng.uniform(0, 1500, n)
    years = rng.uniform(1990, 2030, n)
    epochs = np.arange(1900, 2026, 5)
    e0 = np.clip(np.floor((years - 1900) / 5) * 5 + 1900, 1900, 2025).astype(int)
    th = 90 - lat
    ref = np.empty((n, 3))
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        for e in sorted(set(e0)):
            i = np.where(e0 == e)[0]
            f = []
            for ep in (e, e + 5):  # 2030 is the IGRF forecast column: B(2025) + 5 SV
                br, bt, bp = (np.ravel(v) for v in ppigrf.igrf_gc(
                    r_km[i], th[i], lon[i], np.datetime64(f"{ep}-01-01")))
                f.append(np.stack([br, bt, bp], axis=1))
            w = ((years[i] - e) / 5.0)[:, None]
            sph = f[0] + w * (f[1] - f[0])
            t, p = np.radians(th[i]), np.radians(lon[i])
            e_r = np.stack([np.sin(t) * np.cos(p), np.sin(t) * np.sin(p), np.cos(t)], 1)
            e_t = np.stack([np.cos(t) * np.cos(p), np.cos(t) * np.sin(p), -np.sin(t)], 1)
            e_p = np.stack([-np.sin(p), np.cos(p), np.zeros_like(p)], 1)
            ref[i] = sph[:, :1] * e_r + sph[:, 1:2] * e_t + sph[:, 2:] * e_p
    assert set(epochs) >= set(e0)
    t, p = np.radians(th), np.radians(lon)
    pos = r_km[:, None] * np.stack([np.sin(t) * np.cos(p), np.sin(t) * np.sin(p), np.cos(t)], 1)
    got = np.array(probe([f"field 13 {y:.15f} {x:.12f} {yy:.12f} {z:.12f}"
                          for y, (x, yy, z) in zip(years, pos)]))
    err = np.linalg.norm(got - ref, axis=1)
    print(f"truth field vs ppigrf: max {err.max():.2e} nT, rms {np.sqrt(np.mean(err**2)):.2e} nT "
          f"({n} points, 1990-2030, 0-1500 km)")
    assert err.max() <= 0.1
    # the dipole (degree 1) is not the degree-13 field: the comparison can fail
    dip = np.array(probe([f"field 1 {years[0]:.15f} {pos[0][0]} {pos[0][1]} {pos[0][2]}"]))[0]
    assert np.linalg.norm(dip - ref[0]) > 100


def test_decimal_year_and_earth_orientation_vs_erfa_astropy():
    dut1, xp, yp = 0.3141, 0.137, 0.373
    ts = Time("2026-03-20T12:00:00", scale="utc") + np.linspace(0, 3 * 86400, 37) * u.s
    ts = Time(np.concatenate([ts.jd, Time(["1995-08-03T00:00:00", "2016-12-31T23:59:30",
                                           "2017-01-01T00:00:30", "2029-06-30T12:00:00"],
                                          scale="utc").jd]), format="jd", scale="utc")
    t_us = [t_us_of(t) for t in ts]
    years = probe([f"year {t}" for t in t_us])
    worst_year = max(abs(y[0] - decimal_year(t.utc.datetime)) for y, t in zip(years, ts))
    got = probe([f"c2t {t}" for t in t_us], "--ut1-utc", dut1, "--xp", xp, "--yp", yp)
    worst = 0.0
    for t, m in zip(ts, got):
        tt, utc = t.tt, t.utc
        ut1 = erfa.utcut1(utc.jd1, utc.jd2, dut1)
        ref = erfa.c2t06a(tt.jd1, tt.jd2, ut1[0], ut1[1], xp * AS2R, yp * AS2R)
        d = m.reshape(3, 3) @ ref.T - np.eye(3)
        worst = max(worst, np.abs(d).max() / AS2R)
    print(f"decimal year max diff {worst_year:.2e} yr; GCRS->ITRS vs eraC2t06a: {worst:.2e} arcsec")
    assert worst_year < 1e-9
    assert worst < 1e-3
    # UT1-UTC matters: 0.3 s of Earth rotation is 4.7 arcsec
    off = probe([f"c2t {t_us[0]}"], "--xp", xp, "--yp", yp)[0].reshape(3, 3)
    assert np.abs(off @ got[0].reshape(3, 3).T - np.eye(3)).max() / AS2R > 4


def test_interpolation_errors_small():
    t0 = t_us_of(Time("2026-03-20T12:00:00", scale="utc"))
    ts = [t0 + k * 7_000_000 for k in range(0, 86400 // 7, 3)]
    a = probe([f"c2t {t}" for t in ts] + [f"c2t_exact {t}" for t in ts])
    n = len(ts)
    eo = max(np.abs(a[i].reshape(3, 3) @ a[n + i].reshape(3, 3).T - np.eye(3)).max() for i in
             range(n)) / AS2R
    b = probe([f"sun_geom {t}" for t in ts] + [f"sun_geom_exact {t}" for t in ts] +
              [f"moon {t}" for t in ts] + [f"moon_exact {t}" for t in ts])
    sun = max(angle_arcsec(b[i], b[n + i]) for i in range(n))
    moon_km = max(np.linalg.norm(b[2 * n + i] - b[3 * n + i]) for i in range(n))
    print(f"interpolation (600 s nodes, 1 day): Earth orientation {eo:.2e} arcsec, "
          f"Sun {sun:.2e} arcsec, Moon {moon_km * 1e3:.1f} m")
    assert eo < 1e-5 and sun < 1e-2 and moon_km < 1.0


def test_sun_and_moon_vs_astropy():
    ts = Time("2026-03-20T12:00:00", scale="utc") + np.linspace(0, 200 * 86400, 21) * u.s
    t_us = [t_us_of(t) for t in ts]
    # spacecraft on a 700 km circular orbit (GCRS), 7.5 km/s
    ph = np.linspace(0, 20, len(ts))
    r = 7078.0 * np.stack([np.cos(ph), np.sin(ph) * 0.6, np.sin(ph) * 0.8], 1)
    v = 7.504 * np.stack([-np.sin(ph), np.cos(ph) * 0.6, np.cos(ph) * 0.8], 1)
    got_geo = probe([f"sun_geo {t}" for t in t_us])
    got_sc = probe([f"sun {t} {a[0]} {a[1]} {a[2]} {b[0]} {b[1]} {b[2]}"
                    for t, a, b in zip(t_us, r, v)])
    got_moon = probe([f"moon {t}" for t in t_us])
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        ref_geo = get_sun(ts).cartesian.xyz.to_value(u.km).T
        ref_moon = get_body("moon", ts).cartesian.xyz.to_value(u.km).T
        ref_sc = []
        for t, a, b in zip(ts, r, v):
            fr = GCRS(obstime=t, obsgeoloc=CartesianRepresentation(*a * u.km),
                      obsgeovel=CartesianRepresentation(*b * u.km / u.s))
            ref_sc.append(get_sun(t).transform_to(fr).cartesian.xyz.to_value(u.km))
    geo = max(angle_arcsec(a, b) for a, b in zip(got_geo, ref_geo))
    dist = max(abs(np.linalg.norm(a) / np.linalg.norm(b) - 1) for a, b in zip(got_geo, ref_geo))
    sc = max(angle_arcsec(a, b) for a, b in zip(got_sc, ref_sc))
    # the spacecraft's own aberration and parallax (5 + 9 arcsec) are in the reference
    no_sc = max(angle_arcsec(a, b) for a, b in zip(got_geo, ref_sc))
    moon = max(angle_arcsec(a, b) for a, b in zip(got_moon, ref_moon))
    print(f"Sun vs astropy: geocentric {geo:.4f} arcsec (distance {dist:.1e}), from the spacecraft "
          f"{sc:.4f} arcsec (geocentric there: {no_sc:.2f}); Moon {moon:.3f} arcsec")
    assert geo < 0.05 and dist < 1e-7 and sc < 0.05
    assert no_sc > 3.0
    assert moon < 2.0  # astropy's Moon is light-time corrected (0.7 arcsec)
