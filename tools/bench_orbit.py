#!/usr/bin/env python3
"""Orbit propagation benchmark (issue 5). Usage: bench_orbit.py BUILD_DIR

- Cost: instructions per step on both QEMU targets (test/target/bench_orbit.c), stack, state
  size, and the target-vs-host difference of a 1-hour run.
- Accuracy against the independent DOP853 reference (tools/orbit_ref.py, rtol 1e-13, the same
  force model J2 + Sun + Moon): SCD 750 km x 25 deg over 24 h with RK4 at 10 s; one revolution of
  INTERBALL Auroral (500 x 20,000 km) with regularised RK4 at 1000 steps and of INTERBALL Tail
  (500 x 200,000 km) with regularised DP5(4) (and RK4) at <= 2000 steps; error against step count
  for every method (table in BUILD/bench/orbit_table.md, data in orbit_table.json, plot by
  tools/plot_orbit.py).
- Tail with each Sundman exponent p = 1, 3/2 (the default), 2.
- J2-only invariants over 10 SCD revolutions at the 10 s RK4 step.
Writes BUILD/bench/parts/orbit.json (flat keys orbit.*).
"""
import json
import math
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
import orbit_ref as R  # noqa: E402

FORCES = ("twobody", "j2", "sun", "moon")
SHORT = {"cortex-m7": "m7", "cortex-m4f": "m4f"}
VARIANTS = [("rk4", False), ("dp54", False), ("rk4", True), ("dp54", True)]


def cost(res):
    for core, s in SHORT.items():
        kv, pos = R.run_target(core)
        for k in ("rk4_step", "dp54_step", "rk4_reg_step", "rk4_j2_step", "hermite",
                  "bodies_refresh", "step_1hz_mean", "step_1hz_max"):
            res[f"orbit.instr.{s}.{k}"] = int(kv[f"{k}_instr"])
        res[f"orbit.stack_measured.{s}_bytes"] = int(kv["stack_bytes"])
        res[f"orbit.target_host_diff_m.{s}"] = R.target_host_diff_m(pos)
        res["orbit.state_bytes"] = int(kv["state_bytes"])


def err_m(x, ref):
    return float(np.linalg.norm(x[:3] - ref[:3]) * 1e3)


def steps_of(stats):
    return int(stats.split("steps=")[1].split()[0])


def accuracy(res, table):
    r, v = R.scd_orbit()
    cases = [("scd_24h", r, v, 86400.0, [1440, 2880, 4320, 8640, 17280])]
    for name, alt in (("auroral_rev", 20000.0), ("tail_rev", 200000.0)):
        ri, vi, period = R.interball_orbit(alt)
        cases.append((name, ri, vi, period, [250, 500, 1000, 2000, 4000, 8000]))
    for name, r0, v0, dur, counts in cases:
        t0 = time.monotonic()
        ref = R.reference(r0, v0, dur, FORCES)
        res[f"orbit.ref_err_m.{name}"] = err_m(R.reference(r0, v0, dur, FORCES, rtol=1e-12), ref)
        rows = []
        for method, reg in VARIANTS:
            for n in counts:
                x, st = R.run_cli(r0, v0, dur, dur / n, method, FORCES, reg)
                rows.append(dict(method=method, regularized=reg, requested=n,
                                 steps=steps_of(st), err_m=err_m(x, ref)))
        table[name] = dict(duration_s=dur, rows=rows)
        res[f"orbit.bench_s.{name}"] = round(time.monotonic() - t0, 2)

    def pick(name, method, reg, n):
        row = next(w for w in table[name]["rows"]
                   if (w["method"], w["regularized"], w["requested"]) == (method, reg, n))
        return row["err_m"], row["steps"]

    res["orbit.err_m.scd_24h_rk4_10s"], _ = pick("scd_24h", "rk4", False, 8640)
    res["orbit.err_m.auroral_rev"], res["orbit.steps.auroral_rev"] = pick("auroral_rev", "rk4",
                                                                          True, 1000)
    # Tail headline: <= 2000 steps actually taken (the perturbed clock adds a few: ask 1950)
    ri, vi, period = R.interball_orbit(200000.0)
    ref = R.reference(ri, vi, period, FORCES)
    for method, key in (("dp54", "tail_rev"), ("rk4", "tail_rev_rk4")):
        x, st = R.run_cli(ri, vi, period, period / 1950, method, FORCES, True)
        res[f"orbit.err_m.{key}"], res[f"orbit.steps.{key}"] = err_m(x, ref), steps_of(st)
        assert res[f"orbit.steps.{key}"] <= 2000


def sundman_powers(res, table):
    """Tail revolution at 2000 requested steps for each Sundman exponent p."""
    r0, v0, dur = R.interball_orbit(200000.0)
    ref = R.reference(r0, v0, dur, FORCES)
    rows = []
    for p in ("1", "1.5", "2"):
        for method in ("rk4", "dp54"):
            x, st = R.run_cli(r0, v0, dur, dur / 2000, method, FORCES, True, extra=["--sundman", p])
            rows.append(dict(p=p, method=method, steps=steps_of(st), err_m=err_m(x, ref)))
            res[f"orbit.err_m.tail_rev_{method}_p{p.replace('.', '_')}"] = rows[-1]["err_m"]
    table["tail_rev_sundman"] = rows


def invariants(res):
    """Energy with the J2 potential and h_z after 10 revolutions (RK4, 10 s)."""
    r, v = R.scd_orbit()
    a = np.linalg.norm(r)
    n = int(10 * 2 * math.pi * math.sqrt(a**3 / R.MU) / 10.0)
    x, _ = R.run_cli(r, v, n * 10.0, 10.0, "rk4", ("twobody", "j2"))

    def energy(rr, vv):
        rn = np.linalg.norm(rr)
        u = rr[2] / rn
        return 0.5 * vv @ vv - R.MU / rn * (1 - R.J[2] * (R.RE / rn) ** 2 * (1.5 * u * u - 0.5))

    e0, e1 = energy(r, v), energy(x[:3], x[3:])
    hz0, hz1 = r[0] * v[1] - r[1] * v[0], x[0] * x[4] - x[1] * x[3]
    res["orbit.j2_energy_rel_10rev"] = abs((e1 - e0) / e0)
    res["orbit.j2_hz_rel_10rev"] = abs((hz1 - hz0) / hz0)


def markdown(table):
    out = []
    for name, t in table.items():
        if name == "tail_rev_sundman":
            out.append("\n### tail_rev, 2000 requested regularised steps, by Sundman exponent p\n")
            out.append("| p | method | steps | error (m) |\n|---|---|---|---|")
            out += [f"| {w['p']} | {w['method']} | {w['steps']} | {w['err_m']:.3g} |" for w in t]
            continue
        out.append(f"\n### {name} ({t['duration_s']:.0f} s), J2 + Sun + Moon, error (m) vs DOP853\n")
        counts = sorted({w["requested"] for w in t["rows"]})
        out.append("| method | " + " | ".join(f"N={n}" for n in counts) + " |")
        out.append("|---|" + "---|" * len(counts))
        for method, reg in VARIANTS:
            cells = []
            for n in counts:
                w = next(w for w in t["rows"] if (w["method"], w["regularized"], w["requested"])
                         == (method, reg, n))
                extra = f" ({w['steps']})" if w["steps"] != n else ""
                cells.append(f"{w['err_m']:.3g}{extra}")
            out.append(f"| {method}{' regularised' if reg else ''} | " + " | ".join(cells) + " |")
    out.append("\nN = requested steps; (k) = steps actually taken when the regularised clock "
               "needed more or fewer.")
    return "\n".join(out) + "\n"


def main(build):
    build = Path(build)
    res, table = {}, {}
    cost(res)
    accuracy(res, table)
    sundman_powers(res, table)
    invariants(res)
    bench = build / "bench"
    (bench / "parts").mkdir(parents=True, exist_ok=True)
    (bench / "orbit_table.json").write_text(json.dumps(table, indent=1))
    (bench / "orbit_table.md").write_text(markdown(table))
    (bench / "parts" / "orbit.json").write_text(json.dumps(res, indent=1, sort_keys=True))
    subprocess.run([sys.executable, str(Path(__file__).parent / "plot_orbit.py"),
                    str(bench / "orbit_table.json"), str(bench / "orbit_err_vs_steps.png")],
                   check=True, timeout=120)
    for k in sorted(res):
        print(f"{k} = {res[k]}")


if __name__ == "__main__":
    main(sys.argv[1])
