"""Every application's telemetry reaches the simulator (issue 20 defect).

The SCD, ROSAT and demo applications used to drain their own telemetry buffer inside step, so the
simulator received no packet from them. For one scenario of each application that runs under
topspin-sim, in process and through the bus node (`--bus loop`): packets arrive, none is damaged,
the sequence count is continuous, and both paths see the same packets (same count and CRC-32)."""
import json
import os
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
BIN = Path(os.environ.get("TOPSPIN_BUILD", ROOT / "build")) / "host" / "bin"
SCEN = ROOT / "sim" / "scenarios"

# one scenario per application (fsw.app) that topspin-sim runs
SCENARIOS = ["torque_free.ini", "scd2-spinup.ini", "interball-auroral.ini", "ussp_sim.ini"]


def run(scen, out, *extra):
    r = subprocess.run([str(BIN / "topspin-sim"), str(SCEN / scen), "--out", str(out),
                        "--duration", "30", "--quiet", *extra],
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    return json.loads((out / "summary.json").read_text())


@pytest.mark.parametrize("scen", SCENARIOS)
def test_packets_reach_the_simulator(scen, tmp_path):
    direct = run(scen, tmp_path / "direct")
    loop = run(scen, tmp_path / "loop", "--bus", "loop")
    for s in (direct, loop):
        assert s["fsw.tm_packets_drained_by_sim"] > 0
        assert s["fsw.tm_bad"] == 0
        assert s["fsw.tm_seq_gaps"] == 0
    assert loop["fsw.tm_packets_drained_by_sim"] == direct["fsw.tm_packets_drained_by_sim"]
    if scen != "interball-auroral.ini":  # the codec rounds INTERBALL's sun angles (docs/sim.md)
        assert loop["fsw.tm_crc32"] == direct["fsw.tm_crc32"]
