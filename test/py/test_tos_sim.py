"""INTERBALL TS estimator in the closed loop (issue 6), shortened runs of the scenarios; the full
24 h runs are in `make bench` (tools/tos_bench.py). Bars are the issue's targets."""
import json
import os
import subprocess
import tempfile
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
BUILD = Path(os.environ.get("TOPSPIN_BUILD", ROOT / "build"))
SIM = BUILD / "host" / "bin" / "topspin-sim"


def run(scenario, *sets, duration):
    with tempfile.TemporaryDirectory() as d:
        cmd = [str(SIM), str(ROOT / "sim" / "scenarios" / scenario), "--out", d,
               "--duration", str(duration), "--set", "sim.output_interval_s=0"]
        for s in sets:
            cmd += ["--set", s]
        subprocess.run(cmd, check=True, timeout=120, stdout=subprocess.DEVNULL)
        return json.loads((Path(d) / "summary.json").read_text())


def test_auroral_alg1_and_shadow():
    # 4 h 50 min: lock, the first orbit's arcs and the forced 1 h outage at 4 h
    s = run("interball-auroral.ini", duration=17400)
    assert s["tos.lock_time_s"] == pytest.approx(600.0, abs=1.0)
    assert s["tos.pulses_scored"] > 100
    assert s["tos.phase_err_rms_deg"] <= 0.2
    assert s["tos.phase_err_max_deg"] <= 0.5
    assert s["tos.omega_rel_err"] < 1e-4
    assert s["tos.shadow_drift_deg"] <= 1.0
    assert s["tos.pulses_doubled"] == 0


@pytest.mark.parametrize("rpm", [2.0, 0.3])  # spin periods 30 s and 200 s
def test_auroral_spin_period_range(rpm):
    s = run("interball-auroral.ini", f"spacecraft.spin_rate_rpm={rpm}", duration=3600)
    assert s["tos.lock_time_s"] == pytest.approx(600.0, abs=1.0)
    assert s["tos.phase_err_max_deg"] <= 0.5
    assert s["tos.pulses_doubled"] == 0


def test_auroral_5nT_sensor_set():
    s = run("interball-auroral.ini", "sensors.mag_noise_nT=5", "sensors.sun_noise_deg=0.05",
            duration=7200)
    assert s["tos.phase_err_rms_deg"] <= 0.2
    assert s["tos.phase_err_max_deg"] <= 0.5


def test_tail_l0_from_alg1():
    # perigee to ~12,000 km: L_m fitted from the sun sensor above 7,000 km (eqs 12-16)
    s = run("interball-tail.ini", duration=3000)
    assert s["tos.L_scored"] >= 1
    assert s["tos.L_err_deg"] <= 0.05


def test_tail_alg2_phase():
    # 6 h from perigee: Algorithm II from ~25,000 km (~1 h 45 min) on, with the truth's angular
    # momentum turned ~0.03 deg by the gravity gradient after L0 was estimated (onboard L0 must
    # follow it: at 3 deg Sun-L separation that alone was 0.5 deg of phase, docs/tos.md)
    s = run("interball-tail.ini", duration=21600)
    assert s["tos.pulses_scored"] > 150
    assert s["tos.phase_err_rms_deg"] <= 0.2
    assert s["tos.phase_err_max_deg"] <= 0.5
    assert s["tos.pulses_doubled"] == 0
