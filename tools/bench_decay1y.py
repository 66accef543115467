#!/usr/bin/env python3
"""SCD1 one-year eddy-current decay (issue 14), a `make bench` option (SIM_DECAY_1Y=1 or
`make sim-decay-1y`), never in make test: one scd1-decay run of a full year (365.25 days, 10 Hz
flight loop, the truth field every frame), niced, one core. The spin rate after one year is read
from the simulation itself, no fitted exponential (docs/spincoil.md, decay section).

Writes build/bench/parts/sim_decay1y.json:
  decay1y.rpm_start, decay1y.rpm_after_1y (simulated), decay1y.rpm_flown (the flown ~69 rpm,
  Rozenfeld, Orlando & Schneider), decay1y.inertia_for_flown_kgm2 and decay1y.eddy_p_for_flown
  (the I_z or p with which the simulated year meets the flown rate, to first order: the decay
  exponent ln(w0/w) scales as p/I_z), decay1y.rate_per_day_min/max/mean (d ln w/dt over 10-day
  bins: the modulation of <B_perp^2>), decay1y.cpu_s, decay1y.speed_x_realtime.
"""
import csv
import json
import math
import os
import subprocess
import sys
import time

SCENARIO = "sim/scenarios/scd1-decay.ini"
YEAR_S = 365.25 * 86400.0
FLOWN_RPM = 69.0
OUT_IV_S = 3600


def main(build):
    out = os.path.join(build, "bench", "sim_decay1y")
    # the downlink file is always written (~2 MB per simulated hour here: ~17 GB for the year):
    # not needed for the decay, so it goes to /dev/null
    os.makedirs(out, exist_ok=True)
    tm = os.path.join(out, "tm.bin")
    if os.path.lexists(tm):
        os.remove(tm)
    os.symlink(os.devnull, tm)
    cmd = ["nice", "-n", "15", os.path.join(build, "host", "bin", "topspin-sim"), SCENARIO,
           "--out", out, "--duration", str(int(YEAR_S)),
           "--set", f"sim.output_interval_s={OUT_IV_S}", "--quiet"]
    w0 = time.perf_counter()
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
    wall = time.perf_counter() - w0
    with open(os.path.join(out, "summary.json")) as f:
        s = json.load(f)
    t, w = [], []
    with open(os.path.join(out, "truth.csv")) as f:
        for row in csv.DictReader(f):
            t.append(float(row["t_s"]))
            w.append(abs(float(row["spin_rate_rpm"])))
    if not t or t[-1] < YEAR_S - OUT_IV_S:
        raise SystemExit(f"bench_decay1y: the run stopped at t = {t[-1] if t else 0} s")
    w0r, w1 = w[0], w[-1]
    k = math.log(w0r / w1) / math.log(w0r / FLOWN_RPM)  # simulated / flown decay exponent
    inertia = s.get("decay.inertia_kgm2")
    p = 500.0
    bins, step = [], int(round(10 * 86400 / OUT_IV_S))
    for i in range(0, len(t) - step, step):
        bins.append(math.log(w[i] / w[i + step]) / ((t[i + step] - t[i]) / 86400.0))
    part = {
        "decay1y.sim_days": t[-1] / 86400.0,
        "decay1y.rpm_start": w0r,
        "decay1y.rpm_after_1y": w1,
        "decay1y.rpm_flown": FLOWN_RPM,
        "decay1y.decay_exponent_ratio": k,
        "decay1y.inertia_kgm2": inertia,
        "decay1y.inertia_for_flown_kgm2": inertia * k if inertia else None,
        "decay1y.eddy_p": p,
        "decay1y.eddy_p_for_flown": p / k,
        "decay1y.mean_bperp2_T2": s.get("decay.mean_bperp2_T2"),
        "decay1y.inertia_for_flown_kgm2_from_bperp2": s.get("decay.inertia_for_ref_kgm2"),
        "decay1y.rate_per_day_min": min(bins),
        "decay1y.rate_per_day_max": max(bins),
        "decay1y.rate_per_day_mean": math.log(w0r / w1) / (t[-1] / 86400.0),
        "decay1y.rate_bins_10d": len(bins),
        "decay1y.cpu_s": s["cpu_time_s"],
        "decay1y.wall_s": wall,
        "decay1y.speed_x_realtime": s["sim.speed_x_realtime"],
    }
    os.makedirs(os.path.join(build, "bench", "parts"), exist_ok=True)
    with open(os.path.join(build, "bench", "parts", "sim_decay1y.json"), "w") as f:
        json.dump(part, f, indent=1)
    print(f"sim-decay-1y: SCD1 {w0r:.2f} rpm -> {w1:.2f} rpm after one simulated year "
          f"(flown ~{FLOWN_RPM:.0f}); the flown rate needs I_z = {part['decay1y.inertia_for_flown_kgm2']:.2f} "
          f"kg m^2 (p = {p:.0f}) or p = {p / k:.0f} m^4/ohm (I_z = {inertia}); "
          f"{s['cpu_time_s'] / 60:.1f} CPU-min")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1] if len(sys.argv) > 1 else "build"))
