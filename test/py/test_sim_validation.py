"""Issue 15, tool side: topspin-sim refuses non-physical scenario values with FILE:LINE (or the
option), the key and the allowed range, exit 1; summary.json never holds NaN and a metric over
no samples is null with its count beside it. Every case failed before (ran with exit 0 or hung)."""
import json
import math
import os
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
BUILD = Path(os.environ.get("TOPSPIN_BUILD", ROOT / "build"))
SIM = BUILD / "host" / "bin" / "topspin-sim"
LEO = ROOT / "sim" / "scenarios" / "leo_spinner.ini"


def sim(tmp_path, *args, scenario=LEO, timeout=30):
    return subprocess.run([str(SIM), str(scenario), "--out", str(tmp_path / "o"), "--quiet",
                           "--set", "sim.output_interval_s=0", *args],
                          capture_output=True, text=True, timeout=timeout)


def strict_json(path):
    def refuse(c):
        raise ValueError(f"{path}: non-JSON constant {c}")
    return json.loads(Path(path).read_text(), parse_constant=refuse)


def test_directory_as_scenario_refused(tmp_path):
    p = subprocess.run([str(SIM), str(ROOT / "sim" / "scenarios"), "--out", str(tmp_path)],
                       capture_output=True, text=True, timeout=30)
    assert p.returncode == 1
    assert "is a directory" in p.stderr


BAD = [  # (--set or option, key named, range text named)
    (["--set", "spacecraft.inertia_kgm2=1e300 90 80"], "spacecraft.inertia_kgm2", "[0.0001, 1000000000]"),
    (["--set", "spacecraft.inertia_kgm2=1e-300 1e-300 1e-300"], "spacecraft.inertia_kgm2", "[0.0001"),
    (["--set", "spacecraft.spin_rate_rpm=1e9"], "spacecraft.spin_rate_rpm", "[-600, 600]"),
    (["--set", "spacecraft.mass_kg=1e-300"], "spacecraft.mass_kg", "[0.01, 1000000]"),
    (["--set", "gyro.rate_hz=0"], "gyro.rate_hz", "(0, 1000]"),
    (["--set", "mag.rate_hz=-2"], "mag.rate_hz", "(0, 1000]"),
    (["--duration", "1e300"], "sim.duration_s", "(0, 320000000]"),
    (["--duration", "nan"], "sim.duration_s", "expected a number"),
    (["--duration", "-5"], "sim.duration_s", "(0, 320000000]"),
    (["--set", "orbit.node_s=1e-9"], "orbit.node_s", "[1, 600]"),
    (["--set", "orbit.tol=1e-300"], "orbit.tol", "[1e-14, 1e-06]"),
    (["--set", "attitude.rtol=-1"], "attitude.rtol", "[1e-14, 0.001]"),
    (["--set", "sim.output_interval_s=-1"], "sim.output_interval_s", "[0, 1000000]"),
    (["--set", "mag.noise_nT=-1"], "mag.noise_nT", "[0, 100000]"),
]


@pytest.mark.parametrize("args,key,rng", BAD, ids=[b[1] + ":" + b[0][-1] for b in BAD])
def test_out_of_range_value_refused_naming_key_and_range(tmp_path, args, key, rng):
    p = sim(tmp_path, *args)
    assert p.returncode == 1, p.stderr
    assert f"key '{key}'" in p.stderr and rng in p.stderr, p.stderr
    if args[0] == "--duration":
        assert p.stderr.startswith("topspin-sim: --duration:"), p.stderr


def test_file_line_in_message(tmp_path):
    f = tmp_path / "bad.ini"
    f.write_text(LEO.read_text() + "\n[gyro]\nrate_hz = 0\n")
    p = sim(tmp_path, scenario=f)
    n = len(f.read_text().splitlines())
    assert p.returncode == 1
    assert f"{f}:{n}: key 'gyro.rate_hz'" in p.stderr, p.stderr


@pytest.mark.parametrize("sets,key", [
    # triangle inequality violated: 100 > 10 + 10
    (["spacecraft.inertia_kgm2=100 10 10"], "spacecraft.inertia_kgm2"),
    # indefinite tensor: moments fine, a product of inertia larger than the moments
    (["spacecraft.inertia_kgm2=100 90 80", "spacecraft.products_kgm2=0 0 95"],
     "spacecraft.products_kgm2"),
    (["gyro.n=3", "gyro.fail_index=3"], "gyro.fail_index"),
    (["orbit.perigee_alt_km=2000", "orbit.apogee_alt_km=1000"], "orbit.apogee_alt_km"),
    (["coils.n=1", "coils.stuck_index=2"], "coils.stuck_index"),
])
def test_cross_key_rules(tmp_path, sets, key):
    args = [a for s in sets for a in ("--set", s)]
    p = sim(tmp_path, "--duration", "1", *args)
    assert p.returncode == 1, p.stderr
    assert f"key '{key}'" in p.stderr, p.stderr


def test_defaults_and_shipped_scenarios_still_configure(tmp_path):
    for scen in ["leo_spinner.ini", "interball-auroral.ini", "scd2-spinup.ini", "ussp_sim.ini"]:
        p = sim(tmp_path, "--duration", "1", scenario=ROOT / "sim" / "scenarios" / scen)
        assert p.returncode == 0, (scen, p.stderr)


def test_tos_never_locked_metric_is_null_with_count(tmp_path):
    # 120 s: the TOS estimator cannot lock (its first window is 600 s). Before: rms 0.
    p = sim(tmp_path, "--duration", "120", scenario=ROOT / "sim" / "scenarios" / "interball-auroral.ini")
    assert p.returncode == 0, p.stderr
    s = strict_json(tmp_path / "o" / "summary.json")
    assert s["tos.pulses_scored"] == 0
    assert s["tos.phase_err_rms_deg"] is None and s["tos.phase_err_max_deg"] is None
    assert s["tos.omega_scored"] == 0 and s["tos.omega_rel_err"] is None
    assert s["tos.locked"] == 0 and s["tos.lock_time_s"] is None


def test_sensor_metric_without_samples_is_null(tmp_path):
    # magnetometer dead from t = 0: no sample, so no error RMS (before: 0 nT)
    p = sim(tmp_path, "--duration", "5", "--set", "mag.enabled=1", "--set", "mag.fail_time_s=0")
    assert p.returncode == 0, p.stderr
    s = strict_json(tmp_path / "o" / "summary.json")
    assert s["mag.samples"] == 0 and s["mag.err_rms_nT"] is None
    for k, v in s.items():
        assert not (isinstance(v, float) and not math.isfinite(v)), k


def test_refused_fsw_parameter_is_named(tmp_path):
    # before: "refused its parameters: ERR_ARG" without the key
    p = sim(tmp_path, "--duration", "1", "--set", "fsw.tos.nosuch=3",
            scenario=ROOT / "sim" / "scenarios" / "interball-auroral.ini")
    assert p.returncode == 1 and "[fsw] tos.nosuch = 3" in p.stderr, p.stderr
