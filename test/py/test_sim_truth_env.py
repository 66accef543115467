"""The simulator's truth field and Sun against independent references (regression for the
INTERBALL report "ppigrf and the flight IGRF agree, the simulator's truth field is ~10 deg away,
the two Sun models differ by 0.08 deg": a stale sim/field.cpp object built with the old
__has_include fallback, i.e. the IGRF-13 centred dipole and the simulator's low-precision
Montenbruck & Gill Sun series, both removed in 7fc3a69).
The simulator's truth.csv (b_eci, sun_eci, r_eci, t_us) is compared with
- ppigrf (pure-Python IGRF-14, degree 13) at the position rotated GCRS -> ITRS by astropy/ERFA,
  the ppigrf geocentric (r, theta, phi) components rotated to ITRS by hand here;
- astropy's geocentric apparent Sun (GCRS), shifted to the spacecraft.
Bars: field direction 0.02 deg and magnitude 0.1 % (the truth rotation omits nutation,
<= 20 arcsec); Sun direction 0.01 deg (the flight ephemeris bar, docs/env.md). The dipole is
~10 deg off and the low-precision series 0.08 deg, so both bars fail on the old code."""
import csv
import os
import subprocess
import tempfile
import warnings
from pathlib import Path

import numpy as np
import ppigrf
from astropy import units as u
from astropy.coordinates import GCRS, ITRS, CartesianRepresentation, get_sun
from astropy.time import Time
from astropy.utils import iers

iers.conf.auto_download = False
iers.conf.auto_max_age = None
iers.conf.iers_degraded_accuracy = "warn"

ROOT = Path(__file__).resolve().parents[2]
BUILD = Path(os.environ.get("TOPSPIN_BUILD", ROOT / "build"))
SIM = BUILD / "host" / "bin" / "topspin-sim"


def truth_rows(scenario, duration_s, step_s):
    with tempfile.TemporaryDirectory() as d:
        cmd = [str(SIM), str(ROOT / "sim" / "scenarios" / scenario), "--out", d,
               "--duration", str(duration_s), "--set", f"sim.output_interval_s={step_s}"]
        subprocess.run(cmd, check=True, timeout=120, stdout=subprocess.DEVNULL)
        with open(Path(d) / "truth.csv", newline="") as f:
            rows = list(csv.DictReader(f))
    def col(*names):
        return np.array([[float(r[n]) for n in names] for r in rows])
    return (col("t_us")[:, 0], col("r_eci_x_km", "r_eci_y_km", "r_eci_z_km"),
            col("b_eci_x_nT", "b_eci_y_nT", "b_eci_z_nT"), col("sun_eci_x", "sun_eci_y", "sun_eci_z"))


def angle_deg(a, b):
    c = np.sum(a * b, axis=1) / (np.linalg.norm(a, axis=1) * np.linalg.norm(b, axis=1))
    return np.degrees(np.arccos(np.clip(c, -1.0, 1.0)))


def gcrs_to_itrs_matrix(at):
    """Columns: the GCRS unit axes expressed in ITRS (astropy/ERFA, with nutation, UT1)."""
    cols = []
    for axis in np.eye(3):
        g = GCRS(CartesianRepresentation(*(axis * 7000.0) * u.km), obstime=at)
        cols.append(g.transform_to(ITRS(obstime=at)).cartesian.xyz.to_value(u.km) / 7000.0)
    return np.array(cols).T


def ppigrf_ecef_nT(r_ecef_km, when):
    x, y, z = r_ecef_km
    r = np.linalg.norm(r_ecef_km)
    th = np.arccos(z / r)
    ph = np.arctan2(y, x)
    br, bth, bph = (float(np.ravel(v)[0]) for v in
                    ppigrf.igrf_gc(r, np.degrees(th), np.degrees(ph), when, max_degree=13))
    e_r = np.array([np.sin(th) * np.cos(ph), np.sin(th) * np.sin(ph), np.cos(th)])
    e_th = np.array([np.cos(th) * np.cos(ph), np.cos(th) * np.sin(ph), -np.sin(th)])
    e_ph = np.array([-np.sin(ph), np.cos(ph), 0.0])
    return br * e_r + bth * e_th + bph * e_ph


def test_truth_field_and_sun_vs_ppigrf_astropy():
    # INTERBALL-1 orbit: 12 h from perigee (~800 km) up to ~30,000 km, a sample every 30 min
    t_us, r_eci, b_eci, s_eci = truth_rows("interball-auroral.ini", 43200, 1800)
    assert len(t_us) >= 20
    at = Time(2451545.0, t_us / 86400e6, format="jd", scale="tt")
    b_ref = np.empty_like(b_eci)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        for i in range(len(t_us)):
            A = gcrs_to_itrs_matrix(at[i])  # v_itrs = A v_gcrs
            b_ref[i] = A.T @ ppigrf_ecef_nT(A @ r_eci[i], at[i].utc.datetime)
        sun_km = get_sun(at).cartesian.xyz.to_value(u.km).T
    s_ref = sun_km - r_eci  # spacecraft -> Sun
    b_ang = angle_deg(b_eci, b_ref)
    b_mag = np.abs(np.linalg.norm(b_eci, axis=1) / np.linalg.norm(b_ref, axis=1) - 1.0)
    s_ang = angle_deg(s_eci, s_ref)
    print(f"field: max {b_ang.max():.4f} deg, {b_mag.max() * 100:.4f} %; sun max {s_ang.max():.4f} deg")
    assert b_ang.max() <= 0.02
    assert b_mag.max() <= 1e-3
    assert s_ang.max() <= 0.01
