"""The campaigns of issue 17 (tools/mc/*.ini) as 20-run smoke campaigns with short durations:
every run finishes, every dispersion lands in the run's drawn values inside its range, the
acceptance table is produced. The real campaigns are `make mc-bench` (docs/mc.md)."""
import csv
import json
import math
import os
import shlex
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
BUILD = Path(os.environ.get("TOPSPIN_BUILD", ROOT / "build"))
SIM = BUILD / "host" / "bin" / "topspin-sim"
MC = BUILD / "host" / "bin" / "topspin-mc"
RUNS = 20

# campaign, scenario, smoke duration (s), ranges checked in the drawn values
CAMPAIGNS = [
    ("interball-auroral", "interball-auroral.ini", 600,
     {"disp.spacecraft.spin_rate_rpm": (0.3, 2.0), "disp.attitude.nutation_deg": (0, 1.5),
      "disp.fsw.tos.c_ratio": (0.2, 0.5)}),
    ("interball-tail", "interball-tail.ini", 600,
     {"disp.spacecraft.spin_rate_rpm": (0.3, 2.0), "disp.attitude.nutation_deg": (0, 0.5),
      "disp.fsw.tos.c_ratio": (0.2, 0.5)}),
    ("scd2-spinup", "scd2-spinup.ini", 600, {"disp.spacecraft.inertia_kgm2[2]": (12, 15)}),
    ("scd2-precession", "scd2-precession.ini", 600, {}),
    ("rosat-2gyro", "rosat-2gyro.ini", 600, {"disp.rosat.model_epoch_yr": (2021.21, 2026.21),
                                            "disp.orbit.raan_deg": (0, 360),
                                            "disp.gyro.bias_radps[0]": (-3.39e-5, 3.39e-5)}),
    ("ussp", "ussp_sim.ini", 600, {"disp.ussp.deploy_time_s": (200, 400),
                                  "disp.ussp.k_d_Nms": (0.0022, 0.0030),
                                  "disp.attitude.tipoff_rate_dps[1]": (-3, 3)}),
]


def sim_keys():
    if not SIM.exists():
        return set()
    p = subprocess.run([str(SIM), "--list-keys"], capture_output=True, text=True, timeout=60)
    return {ln.split()[0] for ln in p.stdout.splitlines() if ln.strip()}


@pytest.mark.skipif(not SIM.exists() or not MC.exists(), reason="needs make all")
@pytest.mark.parametrize("name,scen,dur,ranges", CAMPAIGNS, ids=[c[0] for c in CAMPAIGNS])
def test_smoke_campaign(tmp_path, name, scen, dur, ranges):
    out = tmp_path / name
    p = subprocess.run([str(MC), str(ROOT / "sim/scenarios" / scen), "--runs", str(RUNS),
                        "--out", str(out), "--seed", "1", "--duration", str(dur), "--jobs", "2", "--no-plots",
                        "--dispersions", str(ROOT / f"tools/mc/{name}.disp.ini"),
                        "--acceptance", str(ROOT / f"tools/mc/{name}.accept.ini")],
                       capture_output=True, text=True, timeout=600)
    assert p.returncode == 0, p.stdout + p.stderr
    with open(out / "runs.csv") as f:
        rows = list(csv.DictReader(f))
    assert len(rows) == RUNS and all(r["status"] == "ok" for r in rows)
    for col, (lo, hi) in ranges.items():
        xs = [float(r[col]) for r in rows]
        assert all(lo <= x <= hi for x in xs), (col, xs)
        assert len(set(xs)) == RUNS  # dispersed, every run its own value
    # each run ran with its drawn values: the --set list of its status is the draw
    st = json.loads((out / "run_00003" / "status.json").read_text())
    sets = dict(st["sets"])
    argv = shlex.split(st["repro"])
    given = {argv[k + 1].split("=", 1)[0]: argv[k + 1].split("=", 1)[1]
             for k in range(len(argv) - 1) if argv[k] == "--set"}
    assert given == sets
    for col in ranges:
        key = col[len("disp."):].split("[")[0]
        assert key in sets
    rep = json.loads((out / "report.json").read_text())
    acc = [s for s in rep["stats"] if s["op"]]
    assert acc and all(s["n"] + s["no_sample"] + s["runs_not_ok"] == RUNS for s in acc)
    for s in acc:
        if s["n"]:
            assert s["pass"] + s["fail"] == s["n"] and math.isfinite(s["p99"])
    # (the plots of report.html are tested in test_mc.py; --no-plots here for the time budget)
    assert "Acceptance" in (out / "report.html").read_text() and (out / "runs.parquet").exists()


def test_rosat_campaigns_keys_and_the_stale_case():
    """ROSAT 2-gyro under topspin-sim (issue 14): every dispersed key of both ROSAT campaigns is one
    of the scenario's, and the out-of-envelope campaign differs from the flown one only in the
    onboard field model's age (older than every flown draw), so its figures isolate that case."""
    import sys
    sys.path.insert(0, str(ROOT / "tools"))
    import topspin_mc as mc
    scen = mc.read_ini(str(ROOT / "sim/scenarios/rosat-2gyro.ini"))
    flown = mc.load_dispersions(None, str(ROOT / "tools/mc/rosat-2gyro.disp.ini"))
    stale = mc.load_dispersions(None, str(ROOT / "tools/mc/rosat-2gyro-stale.disp.ini"))
    for k in list(flown) + list(stale):
        sec, key = k.split(".", 1)
        assert any(kk == key for kk, _, _ in scen.get(sec, [])), k
    assert list(flown) == list(stale)  # same keys, same order: the same draws of the rest
    for i in range(50):
        a = dict(mc.draw_run(flown, 1, i)[0])
        b = dict(mc.draw_run(stale, 1, i)[0])
        key = "rosat.model_epoch_yr"
        assert {k: v for k, v in a.items() if k != key} == {k: v for k, v in b.items() if k != key}
        assert float(b[key]) < 2021.21 <= float(a[key])
