#!/usr/bin/env python3
"""Monte Carlo of USSP separations (issue 10) and the nominal-scenario check of `make test`.

Every run is an independent job: one shell command line of `topspin-ussp SCENARIO --seed K
--out DIR/run_K`, seed K = base seed + run index, so any subset can be re-run alone and the
whole set is reproducible from the base seed. The job list can be spread:

  python3 tools/mc_ussp.py jobs --runs 100 --seed 10 --out MC      # writes MC/jobs.txt, MC/slurm.sh
  parallel -j 8 < MC/jobs.txt                                      # one host
  parallel --sshloginfile hosts.txt --workdir $PWD < MC/jobs.txt   # several hosts over ssh
  sbatch MC/slurm.sh                                               # Slurm job array, one run a task
  python3 tools/mc_ussp.py aggregate --out MC [--bench FILE]

`run` does all of it on the local cores (a process pool of os.cpu_count() workers by default).
Results: MC/mc_summary.json and, with --bench, a flat JSON of the issue's result keys
(ggacs.unique_fraction, ggacs.settle_time_h_p95, ggacs.alpha_max_deg from the paper scenario).
"""
import argparse
import csv
import json
import math
import os
import shlex
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor

SCEN = "sim/scenarios/ussp.ini"
PHASES = ["CAGED", "MAG_ACQ", "MAG_MODE", "DEPLOY", "GG_ACQ", "GG_MODE", "HOLD"]


def job_line(binary, scenario, out, seed, extra):
    d = os.path.join(out, f"run_{seed}")
    args = [binary, scenario, "--seed", str(seed), "--out", d, "--quiet"] + extra
    return " ".join(shlex.quote(a) for a in args) + f" > {shlex.quote(d)}.log 2>&1"


def write_jobs(a):
    os.makedirs(a.out, exist_ok=True)
    extra = []
    for s in a.set or []:
        extra += ["--set", s]
    if a.duration:
        extra += ["--duration", str(a.duration)]
    lines = [job_line(a.bin, a.scenario, a.out, a.seed + i, extra) for i in range(a.runs)]
    with open(os.path.join(a.out, "jobs.txt"), "w") as f:
        f.write("\n".join(lines) + "\n")
    with open(os.path.join(a.out, "slurm.sh"), "w") as f:
        f.write("#!/bin/bash\n#SBATCH --job-name=ussp-mc\n"
                f"#SBATCH --array=0-{a.runs - 1}\n#SBATCH --ntasks=1\n#SBATCH --time=00:30:00\n"
                f"cd {shlex.quote(os.getcwd())}\n"
                f"sed -n \"$((SLURM_ARRAY_TASK_ID + 1))p\" {shlex.quote(a.out)}/jobs.txt | bash\n")
    return lines


def percentile(xs, p):
    """Linear interpolation between closest ranks (numpy's default 'linear' method)."""
    if not xs:
        return float("nan")
    s = sorted(xs)
    k = (len(s) - 1) * p / 100.0
    f = math.floor(k)
    c = min(f + 1, len(s) - 1)
    return s[f] + (s[c] - s[f]) * (k - f)


def aggregate(out, runs=None):
    rows = []
    for name in sorted(os.listdir(out)):
        p = os.path.join(out, name, "summary.json")
        if name.startswith("run_") and os.path.isfile(p):
            with open(p) as f:
                rows.append(json.load(f))
    if runs is not None and len(rows) != runs:
        print(f"mc_ussp: {runs - len(rows)} of {runs} runs missing", file=sys.stderr)
    n = len(rows)
    g = [r["ggacs"] for r in rows]
    unique = sum(1 for x in g if x["unique"])
    # a run that never settles counts with its full duration (censored), flagged by the count
    settle = [x["settle_time_h"] if x["settle_time_h"] >= 0 else r["duration_s"] / 3600
              for x, r in zip(g, rows)]
    not_settled = sum(1 for x in g if x["settle_time_h"] < 0)
    amax = [x["alpha_max_deg"] for x in g]
    s = {
        "runs": n,
        "unique_fraction": unique / n if n else 0.0,
        "not_unique_seeds": [r["seed"] for r, x in zip(rows, g) if not x["unique"]],
        "not_settled": not_settled,
        "settle_time_h_p50": percentile(settle, 50),
        "settle_time_h_p95": percentile(settle, 95),
        "settle_time_h_max": max(settle) if settle else float("nan"),
        "alpha_max_deg_p50": percentile(amax, 50),
        "alpha_max_deg_p95": percentile(amax, 95),
        "deploy_time_h_p95": percentile([x["deploy_time_h"] for x in g if x["deploy_time_h"] >= 0], 95),
        "final_phase_gg_mode": sum(1 for x in g if x["final_phase"] == 5),
        "settle_time_h": settle,
    }
    with open(os.path.join(out, "mc_summary.json"), "w") as f:
        json.dump(s, f, indent=1)
    return s


def run_all(a):
    lines = write_jobs(a)
    jobs = a.jobs or os.cpu_count() or 1

    def one(line):
        return subprocess.run(line, shell=True, timeout=a.timeout).returncode

    with ThreadPoolExecutor(max_workers=jobs) as ex:
        rcs = list(ex.map(one, lines))
    bad = sum(1 for rc in rcs if rc != 0)
    s = aggregate(a.out, a.runs)
    print(f"mc_ussp: {s['runs']} runs on {jobs} workers, {bad} failed; unique fraction "
          f"{s['unique_fraction']:.3f}; settle time p50 {s['settle_time_h_p50']:.1f} h, "
          f"p95 {s['settle_time_h_p95']:.1f} h; alpha_max p50 {s['alpha_max_deg_p50']:.2f} deg")
    if a.bench:
        paper = run_one(a.bin, "sim/scenarios/ussp_paper.ini", None)
        aero = run_one(a.bin, "sim/scenarios/ussp_aero.ini", None)
        bench = {
            "ggacs.unique_fraction": s["unique_fraction"],
            "ggacs.settle_time_h_p95": s["settle_time_h_p95"],
            "ggacs.settle_time_h_p50": s["settle_time_h_p50"],
            "ggacs.mc_runs": s["runs"],
            "ggacs.mc_alpha_max_deg_p95": s["alpha_max_deg_p95"],
            "ggacs.alpha_max_deg": paper["ggacs"]["alpha_max_deg"],
            "ggacs.alpha_max_aero_deg": aero["ggacs"]["alpha_max_deg"],
        }
        if a.target_build:
            bench.update(target_figures(a.target_build))
        os.makedirs(os.path.dirname(a.bench), exist_ok=True)
        with open(a.bench, "w") as f:
            json.dump(bench, f, indent=1)
        print(json.dumps(bench, indent=1))
    return 0 if bad == 0 else 1


def target_figures(build):
    """Instructions (QEMU -icount) of the sequencer step and of the USSP app frames, stack and
    state size, from the test/target/ggacs.c image on both cores."""
    sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
    from qemu import parse_kv, run_image
    res = {}
    for core, short in (("cortex-m7", "m7"), ("cortex-m4f", "m4f")):
        rc, out = run_image(core, os.path.join(build, core, "ggacs.elf"), timeout_s=300)
        kv = parse_kv(out)
        if rc != 0 or kv.get("final_phase") != "2":
            raise RuntimeError(f"ggacs target image on {core}: exit {rc}\n{out}")
        for k in ("step_instr_mean", "step_instr_max", "frame_instr_mean", "frame_instr_max"):
            res[f"ggacs.instr.{short}.{k.replace('_instr', '')}"] = int(kv[k])
        res[f"ggacs.stack_measured.{short}_bytes"] = int(kv["stack_bytes"])
    res["ggacs.app_state_bytes"] = int(kv["state_bytes"])
    return res


def run_one(binary, scenario, out, extra=()):
    cmd = [binary, scenario, "--quiet"] + list(extra) + (["--out", out] if out else [])
    p = subprocess.run(cmd, capture_output=True, text=True, timeout=600)
    if p.returncode != 0:
        raise RuntimeError(f"{' '.join(cmd)}: {p.stderr.strip()}")
    return json.loads(p.stdout)


def check_nominal(a):
    """Shortened nominal scenarios (make test): the whole sequence happens in order and ends in
    GG mode with the boom to the Earth; each check prints and counts."""
    passed = failed = 0

    def check(what, ok):
        nonlocal passed, failed
        print(f"  {'ok  ' if ok else 'FAIL'} {what}")
        passed, failed = passed + ok, failed + (not ok)

    for scen, dur in (("sim/scenarios/ussp.ini", 50400), ("sim/scenarios/ussp_900.ini", 50400)):
        out = os.path.join(a.out, os.path.basename(scen)[:-4])
        os.makedirs(out, exist_ok=True)
        s = run_one(a.bin, scen, out, ["--duration", str(dur)])["ggacs"]
        seq = [(t[1], t[2]) for t in s["transitions"]]
        want = [(0, 1), (1, 2), (2, 3), (3, 4), (4, 5)]
        check(f"{scen}: phases {seq} = CAGED..GG_MODE in order", seq == want)
        check(f"{scen}: deployed within 20 deg of nadir ({s['alpha_at_deploy_deg']:.1f})",
              0 <= s["alpha_at_deploy_deg"] < 20)
        check(f"{scen}: boom to the Earth at the end (alpha_max {s['alpha_max_deg']:.1f} deg)",
              s["unique"])
        check(f"{scen}: onboard reports Earth pointing", s["onboard_earth_pointing"])
        # the onboard estimate is a lower bound of the truth deviation (within noise)
        check(f"{scen}: onboard libration {s['onboard_lib_window_deg']:.1f} <= truth "
              f"{s['alpha_max_deg']:.1f} + 1 deg", s["onboard_lib_window_deg"] <= s["alpha_max_deg"] + 1)
        for f in ("truth.csv", "fsw.csv", "events.csv", "summary.json"):
            check(f"{scen}: wrote {f}", os.path.getsize(os.path.join(out, f)) > 0)
        if scen == SCEN:  # the plots of the libration angle and of the sequence timeline
            sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
            import plot_ussp
            plot_ussp.plot_run(out)
            for f in ("ussp_libration.png", "ussp_timeline.png"):
                check(f"{scen}: plotted {f}", os.path.getsize(os.path.join(out, f)) > 10000)
    # the same devices as a model inside topspin-sim (IGRF-13 truth, RKF7(8) orbit)
    if a.sim_bin and os.path.exists(a.sim_bin):
        out = os.path.join(a.out, "ussp_sim")
        p = subprocess.run([a.sim_bin, "sim/scenarios/ussp_sim.ini", "--out", out, "--duration",
                            "64800"], capture_output=True, text=True, timeout=900)
        check("topspin-sim ussp_sim.ini ran", p.returncode == 0)
        if p.returncode == 0:
            with open(os.path.join(out, "summary.json")) as f:
                sj = json.load(f)
            with open(os.path.join(out, "fsw.csv")) as f:
                phases = [int(float(r["ggacs.phase"])) for r in csv.DictReader(f)]
            seq = [ph for i, ph in enumerate(phases) if i == 0 or ph != phases[i - 1]]
            check(f"topspin-sim: phases {seq} = 0..5", seq == [0, 1, 2, 3, 4, 5])
            check(f"topspin-sim: boom to the Earth (alpha_max {sj['ggacs.alpha_max_deg']:.1f} deg)",
                  sj["ggacs.unique"] == 1)
    # reproducible from the seed: two runs with seed 7, identical summaries except run time
    r1 = run_one(a.bin, SCEN, None, ["--duration", "3600", "--seed", "7"])
    r2 = run_one(a.bin, SCEN, None, ["--duration", "3600", "--seed", "7"])
    r1.pop("run_time_s"), r2.pop("run_time_s")
    check("same seed, same result", r1 == r2)
    print(f"ggacs-nominal: {passed} passed, {failed} failed")
    return 1 if failed else 0


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="cmd", required=True)
    for name in ("jobs", "run"):
        p = sub.add_parser(name)
        p.add_argument("--bin", default="build/host/bin/topspin-ussp")
        p.add_argument("--scenario", default=SCEN)
        p.add_argument("--runs", type=int, default=100)
        p.add_argument("--seed", type=int, default=10)
        p.add_argument("--out", required=True)
        p.add_argument("--duration", type=float)
        p.add_argument("--set", action="append", help="sec.key=value, passed to every run")
        if name == "run":
            p.add_argument("--jobs", type=int, help="workers (default: all local cores)")
            p.add_argument("--timeout", type=float, default=1800)
            p.add_argument("--bench", help="write the flat result-key JSON here")
            p.add_argument("--target-build", help="BUILD dir: add the QEMU instruction counts")
    p = sub.add_parser("aggregate")
    p.add_argument("--out", required=True)
    p = sub.add_parser("check-nominal")
    p.add_argument("--bin", default="build/host/bin/topspin-ussp")
    p.add_argument("--sim-bin", default="build/host/bin/topspin-sim")
    p.add_argument("--out", required=True)
    a = ap.parse_args()
    if a.cmd == "jobs":
        lines = write_jobs(a)
        print(f"mc_ussp: {len(lines)} jobs in {a.out}/jobs.txt (GNU parallel) and {a.out}/slurm.sh")
        return 0
    if a.cmd == "run":
        return run_all(a)
    if a.cmd == "aggregate":
        print(json.dumps(aggregate(a.out), indent=1))
        return 0
    return check_nominal(a)


if __name__ == "__main__":
    sys.exit(main())
