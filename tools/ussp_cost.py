#!/usr/bin/env python3
"""USSP on the one plant (issue 14), make bench part ggacs_sim.json:

- the paper comparison (Ovchinnikov & Dyachenko: alpha_max = 3 deg at k_d = 0.0026 N m s) on
  topspin-sim, sim/scenarios/ussp_paper_sim.ini (env.field_model = dipole_axial,
  orbit.model = twobody, ussp.start = gg), beside the fast loop's ussp_paper.ini;
- what a USSP campaign run costs on topspin-sim (ussp_sim.ini) against the fast loop
  topspin-ussp (ussp.ini), as CPU seconds per simulated day and runs of 48 h per CPU-hour.

Usage: ussp_cost.py --build BUILD [--bench FILE] [--day-s S]"""
import argparse
import json
import resource
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def timed(cmd):
    """Run cmd; return (stdout, CPU seconds of the child)."""
    r0 = resource.getrusage(resource.RUSAGE_CHILDREN)
    p = subprocess.run(cmd, capture_output=True, text=True, timeout=3600, cwd=ROOT)
    r1 = resource.getrusage(resource.RUSAGE_CHILDREN)
    if p.returncode != 0:
        raise SystemExit(f"ussp-cost: {' '.join(cmd)} failed:\n{p.stderr}")
    return p.stdout, (r1.ru_utime - r0.ru_utime) + (r1.ru_stime - r0.ru_stime)


def sim(build, scen, out, *extra):
    _, cpu = timed([str(Path(build) / "host/bin/topspin-sim"), scen, "--out", str(out), "--quiet",
                    *extra])
    return json.loads((Path(out) / "summary.json").read_text()), cpu


def fast(build, scen, *extra):
    out, cpu = timed([str(Path(build) / "host/bin/topspin-ussp"), scen, "--quiet", *extra])
    return json.loads(out)["ggacs"], cpu


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--build", default="build")
    ap.add_argument("--bench")
    ap.add_argument("--day-s", type=float, default=86400.0, help="length of the cost runs")
    a = ap.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        paper, paper_cpu = sim(a.build, "sim/scenarios/ussp_paper_sim.ini", Path(tmp) / "paper")
        fpaper, fpaper_cpu = fast(a.build, "sim/scenarios/ussp_paper.ini")
        _, sep_cpu = sim(a.build, "sim/scenarios/ussp_sim.ini", Path(tmp) / "sep", "--duration",
                         str(a.day_s))
        _, fsep_cpu = fast(a.build, "sim/scenarios/ussp.ini", "--duration", str(a.day_s))
    per_day = {"sim": sep_cpu * 86400.0 / a.day_s, "fast": fsep_cpu * 86400.0 / a.day_s}
    part = {
        "ggacs.sim.alpha_max_deg": paper["ggacs.alpha_max_deg"],
        "ggacs.sim.paper_cpu_s": paper_cpu,
        "ggacs.fast.alpha_max_deg": fpaper["alpha_max_deg"],
        "ggacs.fast.paper_cpu_s": fpaper_cpu,
        "ggacs.sim.cpu_s_per_day": per_day["sim"],
        "ggacs.fast.cpu_s_per_day": per_day["fast"],
        # a campaign run is 48 h (sim/scenarios/ussp.ini)
        "ggacs.sim.runs_per_cpu_hour": 3600.0 / (2 * per_day["sim"]),
        "ggacs.fast.runs_per_cpu_hour": 3600.0 / (2 * per_day["fast"]),
        "ggacs.sim.cost_ratio_vs_fast": per_day["sim"] / per_day["fast"],
    }
    print(json.dumps(part, indent=1))
    ok = abs(part["ggacs.sim.alpha_max_deg"] - 3.0) <= 1.0  # the paper's 3 deg, +/- 1 (issue 10)
    print(f"  {'PASS' if ok else 'FAIL'}  topspin-sim paper model alpha_max "
          f"{part['ggacs.sim.alpha_max_deg']:.2f} deg within 3 +/- 1 deg")
    if a.bench:
        Path(a.bench).parent.mkdir(parents=True, exist_ok=True)
        Path(a.bench).write_text(json.dumps(part, indent=1, sort_keys=True) + "\n")
    print(f"ussp-cost: {int(ok)} passed, {int(not ok)} failed")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
