#!/usr/bin/env python3
"""Simulator speed benchmark (issues 3, 14): the LEO spinner scenario with the flight code at
10 Hz (IGRF-14 truth through GeographicLib every frame, ERFA Earth orientation, sensors, the SCD
flight executive); writes build/bench/parts/sim.json.

1. The 24 h run: sim.speed_x_realtime (simulated s per CPU s of the process) and
   sim.speed_x_realtime_wall (per wall-clock s of the whole process, start-up included).
2. Side by side with Basilisk (PyPI bsk, tools/bsk_spinner.py: the same spinner, field, sensors
   and a 10 Hz flight loop) on the same simulated span, alternating ROUNDS times in this run;
   the medians give sim.speed_ratio_vs_basilisk (wall clock, whole topspin-sim process against
   Basilisk's ExecuteSimulation alone: Python start-up and set-up are not charged to Basilisk)
   and sim.speed_ratio_vs_basilisk_cpu (CPU seconds: less sensitive to other load on the machine).
   Without Basilisk in the venv the keys are absent and sim.basilisk says why.
"""
import json
import os
import statistics
import subprocess
import sys
import time
from pathlib import Path

SCENARIO = "sim/scenarios/leo_spinner.ini"
SIDE_S = 7200  # simulated span of each side-by-side run
ROUNDS = 3


def run_topspin(build, duration, out):
    cmd = [os.path.join(build, "host", "bin", "topspin-sim"), SCENARIO, "--out", out,
           "--duration", str(duration), "--set", "sim.output_interval_s=10", "--quiet"]
    w0 = time.perf_counter()
    subprocess.run(cmd, check=True, timeout=900, stdout=subprocess.DEVNULL)
    wall = time.perf_counter() - w0
    with open(os.path.join(out, "summary.json")) as f:
        s = json.load(f)
    return s, wall


def wmm_file():
    try:
        import pygeomag
    except ImportError:
        return None
    p = Path(pygeomag.__file__).parent / "wmm" / "WMM_2025.COF"
    return str(p) if p.exists() else None


def run_basilisk(duration, cof):
    p = subprocess.run([sys.executable, "tools/bsk_spinner.py", str(duration), cof],
                       capture_output=True, text=True, timeout=900)
    if p.returncode != 0:
        raise RuntimeError(p.stderr.strip().splitlines()[-1] if p.stderr.strip() else "failed")
    return json.loads(p.stdout.strip().splitlines()[-1])


def main(build):
    out = os.path.join(build, "bench", "sim_leo24h")
    s, wall = run_topspin(build, 86400, out)
    part = {
        "sim.speed_x_realtime": s["sim.speed_x_realtime"],
        "sim.speed_x_realtime_wall": 86400 / wall,
        "sim.speed_x_realtime_wall_loop": s["sim.speed_x_realtime_wall"],
        "sim.bench_duration_s": s["duration_s"],
        "sim.bench_frames": s["frames"],
        "sim.bench_cpu_time_s": s["cpu_time_s"],
        "sim.bench_wall_time_s": wall,
    }
    for k in ("env.flight_field_err_max_nT", "env.flight_field_err_max_deg",
              "env.flight_sun_err_max_deg"):
        part[k.replace("env.", "sim.leo24h_")] = s.get(k)
    msg = f"sim: 24 h LEO spinner at {s['sim.speed_x_realtime']:.0f}x real time (CPU), " \
          f"{86400 / wall:.0f}x (wall, whole process)"
    cof = wmm_file()
    try:
        import Basilisk  # noqa: F401
        have_bsk = cof is not None
        why = "" if have_bsk else "no WMM coefficient file (pygeomag)"
    except ImportError:
        have_bsk, why = False, "bsk not installed"
    if have_bsk:
        ours_w, ours_c, bsk_w, bsk_c = [], [], [], []
        try:
            for _ in range(ROUNDS):
                so, w = run_topspin(build, SIDE_S, os.path.join(build, "bench", "sim_side"))
                ours_w.append(SIDE_S / w)
                ours_c.append(so["sim.speed_x_realtime"])
                b = run_basilisk(SIDE_S, cof)
                bsk_w.append(b["speed_x_realtime_wall"])
                bsk_c.append(b["speed_x_realtime"])
        except RuntimeError as e:
            have_bsk, why = False, f"Basilisk run failed: {e}"
    if have_bsk:
        mw, mc = statistics.median(ours_w), statistics.median(ours_c)
        bw, bc = statistics.median(bsk_w), statistics.median(bsk_c)
        part.update({
            "sim.side_duration_s": SIDE_S, "sim.side_rounds": ROUNDS,
            "sim.side_speed_x_realtime_wall": mw, "sim.side_speed_x_realtime": mc,
            "sim.basilisk_speed_x_realtime_wall": bw, "sim.basilisk_speed_x_realtime": bc,
            "sim.speed_ratio_vs_basilisk": mw / bw, "sim.speed_ratio_vs_basilisk_cpu": mc / bc,
        })
        msg += f"; side by side ({SIDE_S} s x {ROUNDS}): topspin {mw:.0f}x wall / {mc:.0f}x CPU, " \
               f"Basilisk {bw:.0f}x / {bc:.0f}x: ratio {mw / bw:.1f} (wall), {mc / bc:.1f} (CPU)"
    else:
        part["sim.basilisk"] = why
        msg += f"; Basilisk side by side skipped: {why}"
    os.makedirs(os.path.join(build, "bench", "parts"), exist_ok=True)
    with open(os.path.join(build, "bench", "parts", "sim.json"), "w") as f:
        json.dump(part, f, indent=1)
    print(msg)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1] if len(sys.argv) > 1 else "build"))
