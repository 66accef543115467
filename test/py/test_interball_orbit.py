"""INTERBALL with its onboard orbit (issue 6 + issue 5): the Auroral scenario's flight takes its
position from the onboard propagator (uplinked epoch state, RK4 10 s, J2..J4 about the pole of
date + Sun + Moon), not from the simulator. The truth is a separate RKF7(8) integration with its own
force code (sim/orbit.cpp) and ephemerides: over 2 h the onboard position stays within 1 m of it
(measured 0.02 m; with the zonals about the J2000 pole, as before this change, 86 m), and the
top-of-spin metrics equal those of the same run with the truth position in the reference block
to 0.005 deg."""
import json
import os
import subprocess
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
BIN = Path(os.environ.get("TOPSPIN_BUILD", ROOT / "build")) / "host" / "bin"


def run(out, *sets):
    args = [str(BIN / "topspin-sim"), str(ROOT / "sim/scenarios/interball-auroral.ini"),
            "--out", str(out), "--duration", "7200", "--quiet"]
    for s in sets:
        args += ["--set", s]
    r = subprocess.run(args, capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    return json.loads((out / "summary.json").read_text())


def test_auroral_with_onboard_orbit(tmp_path):
    onboard = run(tmp_path / "onboard")
    truth_pos = run(tmp_path / "truth", "tos.ref_position=1")
    assert onboard["fsw.step_errors"] == 0
    assert 0.0 < onboard["tos.orbit_err_max_km"] < 1e-3
    assert onboard["tos.pulses_scored"] == truth_pos["tos.pulses_scored"] > 40
    assert abs(onboard["tos.phase_err_rms_deg"] - truth_pos["tos.phase_err_rms_deg"]) < 0.005
    assert onboard["tos.phase_err_rms_deg"] < 0.2

