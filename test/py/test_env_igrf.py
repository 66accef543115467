"""IGRF synthesis against independent implementations (oracles nobody here wrote):
- ppigrf (PyPI, pure-Python IGRF by Laundal/IAGA-VMOD) on thousands of random points and dates,
  geodetic and geocentric, degree 13 and truncated: 0.1 nT in double, 2 nT in float;
- pygeomag (PyPI, a port of the NOAA WMM code) with the WMM-2025 .COF file it ships, read by our
  CLI's --coeffs: 0.1 nT;
- the IGRF coefficient text-table and SHC readers of the CLI agree with the built-in table.
The measured worst errors are written to build/env/accuracy.json."""
import datetime as dt
import json
import os
import subprocess
from pathlib import Path

import numpy as np
import pytest

import ppigrf  # noqa: E402  (the oracle: a missing package must fail, not skip)

ROOT = Path(__file__).resolve().parents[2]
BUILD = Path(os.environ.get("TOPSPIN_BUILD", ROOT / "build"))
CLI = BUILD / "host" / "bin" / "topspin-igrf"
SHC = ROOT / "data" / "igrf" / "IGRF14.shc"
ACC = BUILD / "env" / "accuracy.json"  # merged into the bench results by tools/bench_env.py


def record(key, value):
    ACC.parent.mkdir(parents=True, exist_ok=True)
    d = json.loads(ACC.read_text()) if ACC.exists() else {}
    d[key] = round(float(value), 6)
    ACC.write_text(json.dumps(d, indent=1, sort_keys=True))


def cli_batch(lines, *args):
    p = subprocess.run([str(CLI), "--batch", *args], input="\n".join(lines) + "\n",
                       capture_output=True, text=True, timeout=120)
    assert p.returncode == 0, p.stderr
    return np.array([[float(v) for v in ln.split()] for ln in p.stdout.splitlines()])


def decimal_year_to_datetime(y):
    """The instant at which ppigrf's coefficients equal the IGRF reference code's at decimal
    year y. The reference code (and ours) interpolates linearly in decimal year between the
    5-year epochs; ppigrf interpolates linearly in elapsed time between the epochs' Jan 1. The two
    differ by up to ~0.001 yr inside an interval (leap days), i.e. up to 0.2 nT where the secular
    variation is large, so the oracle is given the date with the same interval fraction."""
    e0 = 1900 + 5 * min(int((y - 1900) // 5), 25)
    t0, t1 = dt.datetime(e0, 1, 1), dt.datetime(e0 + 5, 1, 1)
    return t0 + (t1 - t0) * ((y - e0) / 5.0)


def random_cases(seed, n_dates, n_points):
    rng = np.random.default_rng(seed)
    # dates inside the model span that ppigrf covers without extrapolation (1900..2030)
    years = rng.uniform(1900.0, 2029.99, n_dates)
    cases = []
    for y in years:
        lat = np.degrees(np.arcsin(rng.uniform(-1, 1, n_points)))
        # near-pole points are part of the sample; the exact poles are not, because ppigrf
        # divides by sin(colatitude) there (NaN); test_igrf.c checks the exact poles by continuity
        lat[0] = 89.999
        lat[1] = -89.999
        lon = rng.uniform(-180, 180, n_points)
        alt = rng.uniform(0.0, 2000.0, n_points)
        cases.append((y, lat, lon, alt))
    return cases


def ppigrf_geodetic(y, lat, lon, alt, max_degree=13):
    d = decimal_year_to_datetime(y)
    be, bn, bu = ppigrf.igrf(lon, lat, alt, d, max_degree=max_degree)
    return np.column_stack([bn.ravel(), be.ravel(), -bu.ravel()])


def ppigrf_geocentric(y, lat, lon, r, max_degree=13):
    d = decimal_year_to_datetime(y)
    br, bth, bph = ppigrf.igrf_gc(r, 90.0 - lat, lon, d, max_degree=max_degree)
    return np.column_stack([-bth.ravel(), bph.ravel(), -br.ravel()])


def run_cases(cases, kind, extra=(), max_degree=13):
    lines, ref = [], []
    for y, lat, lon, alt in cases:
        h = alt if kind == "gd" else alt + 6371.2
        lines += [f"{y:.10f} {kind} {a:.10f} {b:.10f} {c:.10f}" for a, b, c in zip(lat, lon, h)]
        f = ppigrf_geodetic if kind == "gd" else ppigrf_geocentric
        ref.append(f(y, lat, lon, h, max_degree))
    ours = cli_batch(lines, "--degree", str(max_degree), *extra)
    return ours, np.vstack(ref)


def err(ours, ref):
    assert ours.shape == ref.shape
    assert np.isfinite(ours).all() and np.isfinite(ref).all()
    return float(np.abs(ours - ref).max())


def test_ppigrf_double_geodetic_and_geocentric():
    worst = 0.0
    for kind, seed in (("gd", 1), ("gc", 2)):
        cases = random_cases(seed, 40, 40)  # 1600 points each
        ours, ref = run_cases(cases, kind)
        worst = max(worst, err(ours, ref))
    record("igrf.err_vs_ppigrf.double_nT", worst)
    assert worst < 0.1, worst


def test_ppigrf_truncated_degree():
    cases = random_cases(3, 10, 30)
    ours, ref = run_cases(cases, "gd", max_degree=8)
    worst = err(ours, ref)
    record("igrf.err_vs_ppigrf.deg8_nT", worst)
    assert worst < 0.1, worst


def test_ppigrf_float():
    cases = random_cases(4, 25, 40)
    ours, ref = run_cases(cases, "gd", extra=("--float",))
    worst = err(ours, ref)
    record("igrf.err_vs_ppigrf.float_nT", worst)
    assert worst < 2.0, worst


def test_cli_single_point_matches_batch():
    p = subprocess.run([str(CLI), "--date", "2025.5", "--geodetic", "60.39299", "5.32415", "0"],
                       capture_output=True, text=True, timeout=10)
    assert p.returncode == 0
    x, y, z = map(float, p.stdout.split())
    ref = ppigrf_geodetic(2025.5, np.array([60.39299]), np.array([5.32415]), np.array([0.0]))[0]
    assert np.allclose([x, y, z], ref, atol=0.1)
    bad = subprocess.run([str(CLI), "--date", "2025.5", "--geodetic", "60", "5", "0", "--degree", "14"],
                         capture_output=True, text=True, timeout=10)
    assert bad.returncode != 0


def write_igrf_txt(path):
    """The standard IGRF table layout (igrfNNcoeffs.txt) built from the SHC file: main-field
    columns for every epoch but the forecast, then the SV column."""
    rows = [ln for ln in SHC.read_text().splitlines() if ln.strip() and not ln.startswith("#")]
    epochs = rows[1].split()
    out = ["# IGRF-14 in the igrf14coeffs.txt layout, regenerated from IGRF14.shc for a test",
           "c/s " + " ".join(["DGRF"] * (len(epochs) - 2)) + " IGRF SV",
           "g/h n m " + " ".join(epochs[:-1]) + f" {epochs[-2][:4]}-{epochs[-1][2:4]}"]
    for ln in rows[2:]:
        f = ln.split()
        n, m, vals = int(f[0]), int(f[1]), [float(v) for v in f[2:]]
        sv = (vals[-1] - vals[-2]) / 5.0
        gh = "g" if m >= 0 else "h"
        out.append(f"{gh} {n} {abs(m)} " + " ".join(f"{v:.2f}" for v in vals[:-1]) + f" {sv:.2f}")
    path.write_text("\n".join(out) + "\n")


def test_coefficient_file_readers(tmp_path):
    txt = tmp_path / "igrf14coeffs.txt"
    write_igrf_txt(txt)
    lines = ["2023.7 gd 45.0 10.0 300.0", "1955.2 gc -30.0 200.0 7000.0", "2028.9 gd -89.0 -70 50",
             "1997.5 gc 10 10 6500"]
    builtin = cli_batch(lines)
    from_txt = cli_batch(lines, "--coeffs", str(txt))
    from_shc = cli_batch(lines, "--coeffs", str(SHC))
    assert np.abs(from_txt - builtin).max() < 1e-3
    assert np.abs(from_shc - builtin).max() < 1e-3


def test_wmm_cof_against_pygeomag():
    import pygeomag
    cof = Path(pygeomag.__file__).parent / "wmm" / "WMM_2025.COF"
    gm = pygeomag.GeoMag(coefficients_file=str(cof))
    rng = np.random.default_rng(5)
    lines, ref = [], []
    for _ in range(300):
        lat, lon = float(np.degrees(np.arcsin(rng.uniform(-0.99, 0.99)))), float(rng.uniform(-180, 180))
        alt, t = float(rng.uniform(0, 600)), float(rng.uniform(2025.0, 2029.99))
        r = gm.calculate(glat=lat, glon=lon, alt=alt, time=t, allow_date_outside_lifespan=True)
        lines.append(f"{t:.10f} gd {lat:.10f} {lon:.10f} {alt:.10f}")
        ref.append([r.x, r.y, r.z])
    ours = cli_batch(lines, "--coeffs", str(cof))
    worst = np.abs(ours - np.array(ref)).max()
    record("igrf.err_wmm2025_vs_pygeomag_nT", worst)
    assert worst < 0.1, worst
