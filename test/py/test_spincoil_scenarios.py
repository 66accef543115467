"""SCD closed-loop scenarios against simulator truth (issue 7), shortened for `make test` where
the full length is long (`make bench` runs them full length, tools/spincoil_bench.py):
- scd2-spinup: mean spin torque of the sampled flight switch against eqs 10-12 along the same
  trajectory, rate measurement errors at ~28 rpm (first 2 h of the 28 -> 32 rpm spin-up);
- scd2-precession: the planned manoeuvre (full length) brings the spin axis inside 1 deg of the
  ecliptic pole within 6-18 h, and the scenario's table is the planner's current output;
- scd1-decay: 6 h of SCD1 decay extrapolated to one year against the flown ~69 rpm, and the
  magnetometer gyro never reports a rate in the 120 rpm / 2 Hz aliasing band."""
import json
import os
import subprocess
import tempfile
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
BUILD = Path(os.environ.get("TOPSPIN_BUILD", ROOT / "build"))
SIM = BUILD / "host" / "bin" / "topspin-sim"
PLAN = BUILD / "host" / "bin" / "topspin-plan-precession"
SCEN = ROOT / "sim" / "scenarios"

# the planner command that produced the [fsw] table of scd2-precession.ini (docs/spincoil.md s5)
PLAN_ARGS = ["--epoch", "2026-03-20T12:00:00Z", "--raan-deg", "40", "--spin-ra-deg", "270",
             "--spin-dec-deg", "56.5607", "--inertia-kgm2", "13.4", "--rpm", "30"]


def sim_has_scd_models():
    if not SIM.exists():
        return False
    keys = subprocess.run([str(SIM), "--list-keys"], capture_output=True, text=True, timeout=60).stdout
    return all(k in keys for k in ("dss.enabled", "mag.enabled", "torques.eddy_p", "scd.enabled"))


needs_sim = pytest.mark.skipif(not sim_has_scd_models(),
                               reason="topspin-sim without the built-in SCD sensor/torque models")


def run(scenario, out, *extra, timeout=300):
    subprocess.run([str(SIM), str(SCEN / scenario), "--out", str(out), *extra], check=True,
                   capture_output=True, text=True, timeout=timeout)
    return json.loads((Path(out) / "summary.json").read_text())


@needs_sim
def test_spinup_torque_and_rates():
    with tempfile.TemporaryDirectory() as d:
        s = run("scd2-spinup.ini", d, "--duration", "7200")
    with tempfile.TemporaryDirectory() as d:  # without the spin-plane bias low-pass
        raw = run("scd2-spinup.ini", d, "--duration", "7200", "--set", "fsw.spincoil.bias_tau_s=0")
    assert s["fsw.step_errors"] == 0
    assert s["spincoil.enabled_h"] > 0.8  # sunlit and below 28 rpm: the autonomy switched on
    assert s["spincoil.torque_ideal_Nm"] > 0
    assert s["spincoil.torque_rel_err"] <= 0.05
    # the SCD1 magnetometer biases (-16, +55 mG) against the 60/120 mG gate: the correction
    # halves the torque error at least
    assert raw["spincoil.torque_rel_err"] > 1.5 * s["spincoil.torque_rel_err"]
    # rate measurements at 27.5-28 rpm (issue: <= 0.1 rpm at 30 rpm)
    assert s["spincoil.rate_dss_samples"] > 10000
    assert s["spincoil.rate_dss_err_max_rpm"] <= 0.1
    assert s["spincoil.rate_mag_samples"] > 10000
    assert s["spincoil.rate_mag_err_max_rpm"] <= 0.1
    assert s["spincoil.alias_reports"] == 0


def test_planner_table_is_in_the_scenario():
    with tempfile.TemporaryDirectory() as d:
        ini, tc, csv = Path(d) / "p.ini", Path(d) / "p.tc", Path(d) / "p.csv"
        p = subprocess.run([str(PLAN), *PLAN_ARGS, "--ini", str(ini), "--tc", str(tc),
                            "--csv", str(csv)], capture_output=True, text=True, timeout=60)
        assert p.returncode == 0, p.stderr
        kv = dict(line.split("=") for line in p.stdout.split())
        assert float(kv["plan.final_err_deg"]) < 0.3
        assert 6.0 <= float(kv["plan.duration_h"]) <= 18.0
        scen = (SCEN / "scd2-precession.ini").read_text()
        for line in ini.read_text().splitlines():
            assert line in scen, f"scd2-precession.ini out of date: {line}"
        # CSV and telecommand frames describe the same contiguous segments
        rows = [r.split(",") for r in csv.read_text().splitlines()[1:]]
        frames = [ln.split() for ln in tc.read_text().splitlines() if not ln.startswith("#")]
        entries = []
        for t_us, opcode, length, data in frames:
            assert opcode == "0412"
            b = bytes.fromhex(data)
            assert len(b) == int(length, 16) == 3 + 5 * b[2]
            t = int(t_us)
            for i in range(b[2]):
                u = int.from_bytes(b[3 + 5 * i:4 + 5 * i], "big", signed=True)
                dur = int.from_bytes(b[4 + 5 * i:8 + 5 * i], "big")
                entries.append((t, dur, u))
                t += dur * 1000000
        assert [(int(r[3]), int(r[5]), int(r[6])) for r in rows] == entries
        assert all(u in (-1, 1) for _, _, u in entries)


def test_planner_reports_failure_when_too_short():
    p = subprocess.run([str(PLAN), *PLAN_ARGS, "--max-hours", "2"], capture_output=True, text=True,
                       timeout=60)
    assert p.returncode == 3
    kv = dict(line.split("=") for line in p.stdout.split())
    assert 7.0 < float(kv["plan.final_err_deg"]) < 10.0  # moved towards the pole, not there


@needs_sim
def test_precession_inside_cone():
    with tempfile.TemporaryDirectory() as d:
        s = run("scd2-precession.ini", d, timeout=600)
    assert s["precession.initial_err_deg"] == pytest.approx(10.0, abs=0.01)
    assert s["precession.final_err_deg"] <= 1.0
    assert 6.0 <= s["precession.time_to_cone_h"] <= 18.0
    assert s["spincoil.rate_mag_err_max_rpm"] <= 0.1  # with the axial coil switching


@needs_sim
def test_decay_and_aliasing():
    with tempfile.TemporaryDirectory() as d:
        s = run("scd1-decay.ini", d, "--duration", "21600", timeout=600)
    # extrapolated year against the flown ~69 rpm (Rozenfeld et al.); 6 h of a 1-day field
    # pattern: +/- 4 rpm
    assert s["decay.rpm_after_1y"] == pytest.approx(69.0, abs=4.0)
    assert 10.0 < s["decay.inertia_for_ref_kgm2"] < 17.0
    # 119 rpm sampled at 2 Hz: inside the alias band all the time, never a rate
    assert s["spincoil.alias_frames"] > 200000
    assert s["spincoil.alias_reports"] == 0
    assert s["spincoil.rate_mag_samples"] == 0
    assert s["spincoil.rate_toggle_err_max_rpm"] <= 0.1
