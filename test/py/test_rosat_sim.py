"""ROSAT under topspin-sim, the one plant (issue 14): the gyro-degraded closed loop
(sim/scenarios/rosat-2gyro.ini, fsw.app = rosat) over the bus loop differs from the in-process run
only by the codec's rounding, a remote topspin-fsw on an SLCAN pty gives exactly the loop run, the
ROSAT model's keys are checked and its metrics without samples are null. The accuracy targets
over two orbits are tools/rosat_check.py --short (make rosat-scenario), the full three orbits
make rosat-bench, PIL make rosat-pil-short."""
import csv
import json
import math
import os
import subprocess
from pathlib import Path

from test_sim_bus import rows, start_fsw, summary  # the bus tests' helpers (same directory)

ROOT = Path(__file__).resolve().parents[2]
BIN = Path(os.environ.get("TOPSPIN_BUILD", ROOT / "build")) / "host" / "bin"
SCEN = ROOT / "sim" / "scenarios" / "rosat-2gyro.ini"


def sim(out, *extra, duration=120, timeout=300):
    return subprocess.run([str(BIN / "topspin-sim"), str(SCEN), "--out", str(out), "--duration",
                           str(duration), "--quiet", *extra],
                          capture_output=True, text=True, timeout=timeout)


def quat_angle_deg(ra, rb):
    qa = [float(ra[f"q{j}"]) for j in range(4)]
    qb = [float(rb[f"q{j}"]) for j in range(4)]
    return 2 * math.degrees(math.acos(min(1.0, abs(sum(x * y for x, y in zip(qa, qb))))))


def test_loop_differs_only_by_codec_rounding(tmp_path):
    a, b = tmp_path / "in", tmp_path / "loop"
    r = sim(a)
    assert r.returncode == 0, r.stderr
    r = sim(b, "--bus", "loop")
    assert r.returncode == 0, r.stderr
    s = json.loads((b / "summary.json").read_text())
    assert s["fsw.app"] == "rosat" and s["rosat.status_errors"] == 0
    assert s["bus.frames"] == 1201 and s["bus.timeouts"] == 0 and s["can.dropped"] == 0
    # the first frame's inputs are the same; then the codec's LSBs (sun unit vector 1e-6, i.e.
    # 5.7e-5 deg; field 0.1 nT; gyro 1e-10 rad/s; docs/bus.md) move the closed loop. Over 120 s
    # the truth attitude and the estimate error stay within 1e-3 deg (measured: 3e-5 and 6e-5;
    # over an orbit the 0.2 deg update threshold makes single corrections differ, docs/rosat.md)
    assert rows(a / "sensors.csv")[:2] == rows(b / "sensors.csv")[:2]
    ta, tb = list(csv.DictReader(open(a / "truth.csv"))), list(csv.DictReader(open(b / "truth.csv")))
    assert len(ta) == len(tb) == 121
    assert max(quat_angle_deg(x, y) for x, y in zip(ta, tb)) < 1e-3
    assert max(abs(float(x["rosat.att_err_deg"]) - float(y["rosat.att_err_deg"]))
               for x, y in zip(ta, tb)) < 1e-3
    # and the codec does move it (the comparison can fail)
    assert any(x["q1"] != y["q1"] for x, y in zip(ta, tb))


def test_slcan_pty_equals_loop(tmp_path):
    p, pty = start_fsw("--app", "rosat")
    try:
        r = sim(tmp_path / "pty", "--bus", f"slcan:{pty}", duration=20)
        out, _ = p.communicate(timeout=20)
    finally:
        p.kill()
    assert r.returncode == 0, r.stderr
    assert p.returncode == 0 and "fsw.steps=201" in out
    r = sim(tmp_path / "loop", "--bus", "loop", duration=20)
    assert r.returncode == 0, r.stderr
    for f in ("fsw.csv", "truth.csv"):
        assert rows(tmp_path / "pty" / f) == rows(tmp_path / "loop" / f), f
    assert summary(tmp_path / "pty") == summary(tmp_path / "loop")


def test_keys_are_checked(tmp_path):
    r = sim(tmp_path / "x", "--set", "rosat.model_degree=14", duration=1)
    assert r.returncode == 1 and "rosat.model_degree" in r.stderr and "1..13" in r.stderr
    r = sim(tmp_path / "y", "--set", "rosat.model_epoch_yr=1800", duration=1)
    assert r.returncode == 1 and "rosat.model_epoch_yr" in r.stderr
    # the metrics need the ROSAT application's telemetry
    ini = tmp_path / "demo.ini"
    ini.write_text("[rosat]\nenabled = 1\n[fsw]\napp = demo\n")
    r = subprocess.run([str(BIN / "topspin-sim"), str(ini), "--out", str(tmp_path / "z"),
                        "--duration", "1", "--quiet"], capture_output=True, text=True, timeout=60)
    assert r.returncode == 1 and "fsw.app must be rosat" in r.stderr


def test_no_sample_metrics_are_null(tmp_path):
    # 60 s: no eclipse, no sunlit frame after the 600 s settling: null with the count beside it
    r = sim(tmp_path / "s", duration=60)
    assert r.returncode == 0, r.stderr
    s = json.loads((tmp_path / "s" / "summary.json").read_text())
    assert s["rosat.sun_samples"] == 0 and s["rosat.att_err_sun_max_deg"] is None
    assert s["rosat.eclipses"] == 0 and s["rosat.att_err_eclipse_max_deg"] is None
    assert s["rosat.field_model_samples"] == 601
    # the onboard model error is the paper's ~1 deg (0.8 mean, 1.2 max over three orbits)
    assert 0.3 < s["rosat.field_model_err_mean_deg"] < 1.5


def test_gyro_failure_switches_the_rate_source_at_once(tmp_path):
    # three gyros (x, s, y) until the y gyro fails (invalid) at 300 s: ROSAT's late-1993 event.
    # With three usable gyros the source is GYRO (0); the loss of one switches at once
    # (docs/rosat.md s3) to the composite rate; the estimate stays within the 2 deg target.
    r = sim(tmp_path / "f", "--set", "gyro.n=3",
            "--set", "gyro.axes=1 0 0 0.57735026919 0.57735026919 0.57735026919 0 1 0",
            "--set", "gyro.fail_index=2", "--set", "gyro.fail_time_s=300",
            "--set", "gyro.fail_mode=invalid", duration=600)
    assert r.returncode == 0, r.stderr
    f = list(csv.DictReader(open(tmp_path / "f" / "fsw.csv")))
    t0 = int(f[0]["t_us"])
    src = [(round((int(x["t_us"]) - t0) * 1e-6), float(x["rosat.rate_src"])) for x in f]
    assert all(s == 0 for t, s in src if t < 300)
    assert all(s != 0 for t, s in src if t >= 300)
    assert float(f[-1]["rosat.status_errors"]) == 0
    t = list(csv.DictReader(open(tmp_path / "f" / "truth.csv")))
    assert max(float(x["rosat.att_err_deg"]) for x in t) <= 2.0
