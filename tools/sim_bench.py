#!/usr/bin/env python3
"""Simulator speed benchmark (issue 3): the 24 h LEO spinner scenario with the flight code at
10 Hz; writes build/bench/parts/sim.json with sim.speed_x_realtime (simulated s per CPU s)."""
import json
import os
import subprocess
import sys


def main(build):
    out = os.path.join(build, "bench", "sim_leo24h")
    cmd = [os.path.join(build, "host", "bin", "topspin-sim"), "sim/scenarios/leo_spinner.ini",
           "--out", out, "--duration", "86400", "--set", "sim.output_interval_s=10", "--quiet"]
    subprocess.run(cmd, check=True, timeout=900)
    with open(os.path.join(out, "summary.json")) as f:
        s = json.load(f)
    part = {
        "sim.speed_x_realtime": s["sim.speed_x_realtime"],
        "sim.speed_x_realtime_wall": s["sim.speed_x_realtime_wall"],
        "sim.bench_duration_s": s["duration_s"],
        "sim.bench_frames": s["frames"],
        "sim.bench_cpu_time_s": s["cpu_time_s"],
    }
    os.makedirs(os.path.join(build, "bench", "parts"), exist_ok=True)
    with open(os.path.join(build, "bench", "parts", "sim.json"), "w") as f:
        json.dump(part, f, indent=1)
    print(f"sim: 24 h LEO spinner at {s['sim.speed_x_realtime']:.0f}x real time "
          f"({s['cpu_time_s']:.1f} s CPU, {s['frames']:.0f} frames)")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1] if len(sys.argv) > 1 else "build"))
